"""Triangle meshes and their vertex normals.

A `Mesh` is positions, triangles (counter-clockwise seen from the front, as GL's
default glFrontFace(GL_CCW)), and optional per-vertex normals and texture coordinates.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class Mesh:
    """An indexed triangle mesh.

    positions : (V, 3) float32, object space
    faces : (F, 3) int32, indices into positions, counter-clockwise front faces
    normals : (V, 3) float32 unit per-vertex normals, or None (computed on use)
    uvs : (V, 2) float32 texture coordinates, or None

    Meshes compare and hash by identity, so derived data (normals) can be cached per mesh.
    """

    positions: np.ndarray
    faces: np.ndarray
    normals: np.ndarray | None = None
    uvs: np.ndarray | None = None


def float32_positions(positions: np.ndarray) -> tuple[np.ndarray, int | None]:
    """(positions as float32, index of the first vertex not finite in float32 or None).

    Coordinates beyond float32's range become inf here, so they are caught with NaN and inf.
    """
    with np.errstate(over="ignore"):
        positions32 = np.asarray(positions).astype(np.float32)
    finite = np.isfinite(positions32).all(axis=1)
    return positions32, (None if finite.all() else int(np.argmin(finite)))


def with_normals(mesh: Mesh, crease_angle: float = 30.0) -> Mesh:
    """`mesh` with vertex normals: its own if it has them, else computed.

    Computed normals are the angle-weighted average of the face normals around a vertex
    (Thürmer & Wüthrich 1998), taken only over faces within `crease_angle` degrees of the
    corner's own face; a vertex whose corners disagree is split, so creases stay sharp
    (a cube stays faceted, a sphere smooth).
    """
    if mesh.normals is not None:
        return mesh
    from phong._kernels.normals import corner_normals, face_normals_angles

    pos, faces = mesh.positions, mesh.faces
    n_faces = faces.shape[0]
    fn, ang = face_normals_angles(pos, faces)
    corners = faces.reshape(-1).astype(np.int64)
    # faces meet where positions coincide, even across UV seams or repeated vertices
    _, welded = np.unique(pos, axis=0, return_inverse=True)
    welded = welded.reshape(-1)[corners]
    order = np.argsort(welded, kind="stable")
    start = np.zeros(pos.shape[0] + 1, dtype=np.int64)
    np.cumsum(np.bincount(welded, minlength=pos.shape[0]), out=start[1:])
    cos_crease = float(np.cos(np.radians(min(max(crease_angle, 0.0), 180.0))))
    cn = corner_normals(fn, ang, start, order, cos_crease - 1e-9, 3 * n_faces)
    # one output vertex per distinct (vertex, normal) pair
    key = np.empty((3 * n_faces, 4), dtype=np.float64)
    key[:, 0] = corners
    key[:, 1:] = np.round(cn, 6)
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    src = corners[first]
    normals = cn[first].astype(np.float32)
    uvs = mesh.uvs[src] if mesh.uvs is not None else None
    return Mesh(
        positions=np.ascontiguousarray(pos[src]),
        faces=np.ascontiguousarray(inverse.reshape(-1, 3).astype(np.int32)),
        normals=np.ascontiguousarray(normals),
        uvs=uvs,
    )


_normals_cache: weakref.WeakKeyDictionary[Mesh, dict[float, Mesh]] = weakref.WeakKeyDictionary()


def mesh_with_normals(mesh: Mesh, crease_angle: float) -> Mesh:
    """`with_normals`, cached per mesh and crease angle (steady-state renders skip it)."""
    per_mesh = _normals_cache.setdefault(mesh, {})
    if crease_angle not in per_mesh:
        per_mesh[crease_angle] = with_normals(mesh, crease_angle)
    return per_mesh[crease_angle]
