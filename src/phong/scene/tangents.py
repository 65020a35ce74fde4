"""Tangent frames from texture coordinates, for tangent-space normal maps and bump maps.

Per face (Lengyel 2001): with edges e1 = p1 - p0, e2 = p2 - p0 and their UV differences
(s1, t1), (s2, t2),

    T = (t2·e1 - t1·e2) / (s1·t2 - s2·t1)      the direction of increasing u
    B = (s1·e2 - s2·e1) / (s1·t2 - s2·t1)      the direction of increasing v

summed over the faces of each vertex (weighted by the face's area, as the unnormalised
cross products are), then T made orthogonal to the vertex normal (Gram-Schmidt) and unit;
w = ±1 says whether B = w·(N × T) (mirrored UVs give -1). A vertex whose faces give no
direction (no UV change) takes any unit vector orthogonal to its normal.
"""

from __future__ import annotations

import weakref

import numpy as np

from phong.scene.mesh import Mesh


def tangent_frames(mesh: Mesh) -> np.ndarray:
    """(V, 4) float32 per vertex: the unit tangent (x, y, z) and the handedness w = ±1, in
    object space; the mesh needs normals and uvs."""
    assert mesh.normals is not None and mesh.uvs is not None
    p = mesh.positions.astype(np.float64)
    uv = mesh.uvs.astype(np.float64)
    f = mesh.faces
    e1, e2 = p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]]
    d1, d2 = uv[f[:, 1]] - uv[f[:, 0]], uv[f[:, 2]] - uv[f[:, 0]]
    det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
    inv = np.divide(1.0, det, out=np.zeros_like(det), where=np.abs(det) > 1e-20)[:, None]
    t = (d2[:, 1:2] * e1 - d1[:, 1:2] * e2) * inv
    b = (d1[:, 0:1] * e2 - d2[:, 0:1] * e1) * inv
    n_v = p.shape[0]
    corners = f.reshape(-1)
    tv = np.stack([np.bincount(corners, np.repeat(t[:, k], 3), n_v) for k in range(3)], 1)
    bv = np.stack([np.bincount(corners, np.repeat(b[:, k], 3), n_v) for k in range(3)], 1)
    n = np.asarray(mesh.normals, dtype=np.float64)
    n = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
    tv -= n * np.einsum("ij,ij->i", n, tv)[:, None]
    length = np.linalg.norm(tv, axis=1)
    flat = ~(length > 0.0) | ~np.isfinite(length)  # any scale of UVs, however large
    if flat.any():  # any direction orthogonal to the normal
        other = np.where(np.abs(n[flat, 0:1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
        tv[flat] = np.cross(n[flat], other)
        length[flat] = np.linalg.norm(tv[flat], axis=1)
    tv = tv / np.maximum(length, 1e-30)[:, None]
    w = np.where(np.einsum("ij,ij->i", np.cross(n, tv), bv) < 0.0, -1.0, 1.0)
    return np.ascontiguousarray(np.column_stack([tv, w]).astype(np.float32))


_cache: weakref.WeakKeyDictionary[Mesh, np.ndarray] = weakref.WeakKeyDictionary()


def mesh_tangents(mesh: Mesh) -> np.ndarray:
    """`tangent_frames`, cached per mesh."""
    if mesh not in _cache:
        _cache[mesh] = tangent_frames(mesh)
    return _cache[mesh]
