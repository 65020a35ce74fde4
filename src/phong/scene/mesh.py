"""Triangle meshes and their vertex normals.

A `Mesh` is positions, triangles (counter-clockwise seen from the front, as GL's
default glFrontFace(GL_CCW)), and optional per-vertex normals, texture coordinates and
colours.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from phong.errors import InputError

if TYPE_CHECKING:
    import trimesh


@dataclass(frozen=True, eq=False)
class Mesh:
    """An indexed triangle mesh.

    positions : (V, 3) float32, object space
    faces : (F, 3) int32, indices into positions, counter-clockwise front faces
    normals : (V, 3) float32 per-vertex normals (renormalised where used), or None
        (computed on use)
    uvs : (V, 2) float32 texture coordinates, or None
    colors : (V, 4) float32 linear RGBA in [0, 1] per vertex (GL's glColor), or None. Given
        as (V, 3) (alpha 1) or (V, 4): floats are taken as they are, uint8 divided by 255 and
        uint16 by 65535 (other integers are taken as numbers: 0 or 1). Which material colours
        they replace is the Object's `color_material` (GL's glColorMaterial).

    Checked once, on construction: any array of numbers of those shapes is taken, finite
    values and face indices within 0 .. V - 1, else `phong.errors.InputError` names the
    argument. The kernels read a Mesh's arrays without checking them again, so the Mesh
    keeps its own read-only copies: editing the arrays it was given changes nothing, and
    its own cannot be edited (build a new Mesh instead).

    Meshes compare and hash by identity, so derived data (normals) can be cached per mesh.
    """

    positions: np.ndarray
    faces: np.ndarray
    normals: np.ndarray | None = None
    uvs: np.ndarray | None = None
    colors: np.ndarray | None = None

    def __post_init__(self) -> None:
        positions = _numbers("positions", self.positions, 3, np.float32)
        n = positions.shape[0]
        faces = np.asarray(self.faces)
        if faces.size == 0 and faces.dtype.kind == "f":
            faces = np.zeros((0, 3), np.int32)  # an empty list is a mesh without faces
        if faces.dtype.kind not in "iu" or faces.ndim != 2 or faces.shape[1] != 3:
            raise InputError(f"faces has shape {faces.shape} and dtype {faces.dtype}; expected "
                             "(F, 3) integers", where="argument Mesh.faces")
        if faces.size and (faces.min() < 0 or faces.max() >= n):
            raise InputError(f"faces hold indices {faces.min()}..{faces.max()}, but there are "
                             f"{n} vertices; expected indices 0..{n - 1}",
                             where="argument Mesh.faces")
        object.__setattr__(self, "positions", _frozen(positions, self.positions))
        object.__setattr__(self, "faces",
                           _frozen(np.ascontiguousarray(faces, dtype=np.int32), self.faces))
        for key, width in (("normals", 3), ("uvs", 2)):
            value = getattr(self, key)
            if value is not None:
                a = _numbers(key, value, width, np.float32)
                if a.shape[0] != n:
                    raise InputError(f"{key} has {a.shape[0]} rows for {n} vertices; expected "
                                     f"one per vertex", where=f"argument Mesh.{key}")
                object.__setattr__(self, key, _frozen(a, value))
        if self.colors is not None:
            colors = _colors(self.colors, n)
            object.__setattr__(self, "colors", _frozen(colors, self.colors))

    def __repr__(self) -> str:
        """One line: counts and which optional arrays the mesh holds."""
        extra = [k for k in ("normals", "uvs", "colors") if getattr(self, k) is not None]
        held = ", ".join(extra[:-1]) + " and " + extra[-1] if len(extra) > 1 else "".join(extra)
        return (f"Mesh({self.positions.shape[0]} vertices, {self.faces.shape[0]} triangles"
                f"{', ' + held if extra else ''})")

    @classmethod
    def from_trimesh(cls, tm: trimesh.Trimesh | trimesh.Scene, normals: bool = False) -> Mesh:
        """The Mesh of a trimesh.Trimesh (or a flattened trimesh.Scene), vertex for vertex:
        its vertices, faces, UVs and vertex colours, and `tm.vertex_normals` when `normals`
        (else phong computes normals that keep creases) (`phong.io.trimeshes`)."""
        from phong.io.trimeshes import from_trimesh

        return from_trimesh(tm, normals)

    def to_trimesh(self) -> trimesh.Trimesh:
        """This mesh as a trimesh.Trimesh (vertices and faces in order, process=False),
        with its normals, UVs and colours (as uint8 vertex_colors)."""
        from phong.io.trimeshes import to_trimesh

        return to_trimesh(self)

    @property
    def bounds(self) -> np.ndarray:
        """(2, 3) float64 min and max corners of the positions (trimesh's `bounds`)."""
        if self.positions.shape[0] == 0:
            return np.zeros((2, 3))
        return np.array([self.positions.min(axis=0), self.positions.max(axis=0)],
                        dtype=np.float64)


def _frozen(a: np.ndarray, given) -> np.ndarray:
    """`a` read-only, copied first where it may share memory with what the caller gave."""
    if a.flags.writeable and (a is given or not a.flags.owndata or
                              (isinstance(given, np.ndarray) and np.may_share_memory(a, given))):
        a = a.copy()
    a.flags.writeable = False
    return a


def _numbers(key: str, value, width: int, dtype) -> np.ndarray:
    """`value` as a C-contiguous (N, width) array of `dtype`, finite, or InputError."""
    a = np.asarray(value)
    if a.dtype.kind not in "iuf" or a.ndim != 2 or a.shape[1] != width:
        if a.size == 0 and a.dtype.kind in "iuf":  # an empty list: no vertices
            return np.zeros((0, width), dtype=dtype)
        raise InputError(f"{key} has shape {a.shape} and dtype {a.dtype}; expected (N, {width}) "
                         "numbers", where=f"argument Mesh.{key}")
    with np.errstate(over="ignore"):
        a = np.ascontiguousarray(a, dtype=dtype)  # beyond float32's range becomes inf
    finite = np.isfinite(a).all(axis=1)
    if not finite.all():
        row = int(np.argmin(finite))
        raise InputError(f"{key} row {row} is {a[row].tolist()}; expected finite "
                         f"{dtype.__name__} values", where=f"argument Mesh.{key}")
    return a


_COLOR_SCALE = {np.dtype(np.uint8): 255.0, np.dtype(np.uint16): 65535.0}


def _colors(value, n: int) -> np.ndarray:
    """`value` ((n, 3) or (n, 4) numbers) as (n, 4) float32 RGBA in [0, 1], or InputError."""
    where = "argument Mesh.colors"
    a = np.asarray(value)
    if a.dtype.kind not in "iuf" or a.ndim != 2 or a.shape[1] not in (3, 4):
        if not (a.size == 0 and a.dtype.kind in "iuf" and n == 0):
            raise InputError(f"colors has shape {a.shape} and dtype {a.dtype}; expected (N, 3) "
                             "or (N, 4) numbers (RGB or RGBA)", where=where)
        a = np.zeros((0, 4), np.float32)
    if a.shape[0] != n:
        raise InputError(f"colors has {a.shape[0]} rows for {n} vertices; expected one per "
                         "vertex", where=where)
    scale = _COLOR_SCALE.get(a.dtype)
    with np.errstate(over="ignore", invalid="ignore"):
        rgba = (a / scale if scale else a).astype(np.float32)
    if rgba.shape[1] == 3:
        rgba = np.concatenate([rgba, np.ones((n, 1), np.float32)], axis=1)
    ok = ((rgba >= 0) & (rgba <= 1)).all(axis=1)  # False for NaN too
    if not ok.all():
        row = int(np.argmin(ok))
        hint = " (give uint8 for 0..255)" if a.dtype.kind in "iu" else ""
        raise InputError(f"colors row {row} is {a[row].tolist()}; expected finite values in "
                         f"[0, 1]{hint}", where=where)
    return np.ascontiguousarray(rgba)


def float32_positions(positions: np.ndarray) -> tuple[np.ndarray, int | None]:
    """(positions as float32, index of the first vertex not finite in float32 or None).

    Coordinates beyond float32's range become inf here, so they are caught with NaN and inf.
    """
    with np.errstate(over="ignore"):
        positions32 = np.asarray(positions).astype(np.float32)
    finite = np.isfinite(positions32).all(axis=1)
    return positions32, (None if finite.all() else int(np.argmin(finite)))


DEFAULT_CREASE_ANGLE = 30.0


def with_normals(mesh: Mesh, crease_angle: float | None = None) -> Mesh:
    """`mesh` with vertex normals: its own if it has them and no crease angle is given (None),
    else computed with `crease_angle` degrees (30 by default).

    Computed normals are the angle-weighted average of the face normals around a vertex
    (Thürmer & Wüthrich 1998), taken only over faces within `crease_angle` degrees of the
    corner's own face; a vertex whose corners disagree is split, so creases stay sharp
    (a cube stays faceted, a sphere smooth).
    """
    if mesh.normals is not None and crease_angle is None:
        return mesh
    crease_angle = DEFAULT_CREASE_ANGLE if crease_angle is None else crease_angle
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
    colors = mesh.colors[src] if mesh.colors is not None else None
    return Mesh(
        positions=np.ascontiguousarray(pos[src]),
        faces=np.ascontiguousarray(inverse.reshape(-1, 3).astype(np.int32)),
        normals=np.ascontiguousarray(normals),
        uvs=uvs,
        colors=colors,
    )


_normals_cache: weakref.WeakKeyDictionary[Mesh, dict[float | None, Mesh]] = \
    weakref.WeakKeyDictionary()


def mesh_with_normals(mesh: Mesh, crease_angle: float | None) -> Mesh:
    """`with_normals`, cached per mesh and crease angle (steady-state renders skip it)."""
    per_mesh = _normals_cache.setdefault(mesh, {})
    if crease_angle not in per_mesh:
        per_mesh[crease_angle] = with_normals(mesh, crease_angle)
    return per_mesh[crease_angle]
