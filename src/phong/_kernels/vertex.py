"""Vertex stage: object space to view (eye) and clip space, for `phong.render` and `phong.gl`.

The stage's contract, `VertexOutput`, is what clipping (clip) and lighting (view_pos,
view_nrm) read.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from phong._jit import claim, kernel, run_parallel


class VertexTransform(NamedTuple):
    """The matrices of one batch of vertices.

    view_from_object : (4, 4) float64, GL's modelview
    normal_matrix : (3, 3) float64, the inverse transpose of view_from_object's upper 3x3
    clip_from_view : (4, 4) float64, GL's projection
    normal_scale : float, GL_RESCALE_NORMAL's factor (1.0 otherwise)
    normalize : bool, make view-space normals unit length (GL_NORMALIZE)
    """

    view_from_object: np.ndarray
    normal_matrix: np.ndarray
    clip_from_view: np.ndarray
    normal_scale: float
    normalize: bool


class VertexOutput(NamedTuple):
    """The vertex stage's output, one row per vertex.

    view_pos : (V, 3) float32 view-space positions x, y, z (w, 1 but for a projective
        modelview, is left out, as Mesa's fixed-function lighting leaves it)
    view_nrm : (V, 3) float32 view-space normals (unit only where the transform normalised)
    clip : (V, 4) float64 clip coordinates, clip_from_view · view_from_object · (x, y, z, w)
    """

    view_pos: np.ndarray
    view_nrm: np.ndarray
    clip: np.ndarray


CHUNK = 4096  # vertices a thread takes at a time: a GL draw call's few run on one thread


def transform_vertices(positions, normals, xf, out, base) -> None:
    """Write rows base .. base + n of `out` (a `VertexOutput`) for n object-space vertices.

    positions : (n, 2..4) object coordinates (z = 0 and w = 1 where absent)
    normals : (n, 3) object-space normals, or (1, 3): one normal for every vertex
    xf : `VertexTransform`

    Notes
    -----
    OpenGL 2.1 spec, section 2.11: eye = M·v, clip = P·eye (w kept), the eye-space normal
    n' = (M^-T n)·f, normalised under GL_NORMALIZE (section 2.11.3). Lighting takes eye's
    x, y, z undivided, as Mesa does (the spec divides by w; only projective modelviews, such
    as the planar-shadow matrix, tell the two apart).
    """
    run_parallel(_transform_chunks, -(-positions.shape[0] // CHUNK), positions, normals, xf,
                 out, base)


@kernel(counted=False)
def _transform_chunks(positions, normals, xf, out, base, work):
    """The chunks of `transform_vertices` that this thread claims from `work`."""
    m, q, c, scale, normalize = xf
    view_pos, view_nrm, clip = out
    n = positions.shape[0]
    chunk = claim(work)
    while chunk * CHUNK < n:
        for i in range(chunk * CHUNK, min(n, (chunk + 1) * CHUNK)):
            _transform_vertex(i, positions, normals, m, q, c, scale, normalize, view_pos,
                              view_nrm, clip, base)
        chunk = claim(work)


@kernel(inline=True)
def _transform_vertex(i, positions, normals, m, q, c, scale, normalize, view_pos, view_nrm,
                      clip, base):
    """Vertex i of `transform_vertices`, written to row base + i."""
    size = positions.shape[1]
    n_normals = normals.shape[0]
    x, y = positions[i, 0], positions[i, 1]
    z = positions[i, 2] if size > 2 else 0.0
    w = positions[i, 3] if size > 3 else 1.0
    ex = m[0, 0] * x + m[0, 1] * y + m[0, 2] * z + m[0, 3] * w
    ey = m[1, 0] * x + m[1, 1] * y + m[1, 2] * z + m[1, 3] * w
    ez = m[2, 0] * x + m[2, 1] * y + m[2, 2] * z + m[2, 3] * w
    ew = m[3, 0] * x + m[3, 1] * y + m[3, 2] * z + m[3, 3] * w
    r = base + i
    for k in range(4):
        clip[r, k] = c[k, 0] * ex + c[k, 1] * ey + c[k, 2] * ez + c[k, 3] * ew
    # lighting reads the eye-space point's x, y, z as they are, not divided by its w
    # (Mesa's ffvertex_prog.c does so; it matters only for projective modelviews)
    view_pos[r, 0] = ex
    view_pos[r, 1] = ey
    view_pos[r, 2] = ez
    j = min(np.int64(i), n_normals - 1)  # one shared normal, or one per vertex
    a, b, d = normals[j, 0], normals[j, 1], normals[j, 2]
    nx = (q[0, 0] * a + q[0, 1] * b + q[0, 2] * d) * scale
    ny = (q[1, 0] * a + q[1, 1] * b + q[1, 2] * d) * scale
    nz = (q[2, 0] * a + q[2, 1] * b + q[2, 2] * d) * scale
    if normalize:
        nl = math.sqrt(nx * nx + ny * ny + nz * nz)
        if nl > 0.0:
            nx, ny, nz = nx / nl, ny / nl, nz / nl
    view_nrm[r, 0] = nx
    view_nrm[r, 1] = ny
    view_nrm[r, 2] = nz
