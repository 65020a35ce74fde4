"""Vertex stage: object space to view and clip space."""

from __future__ import annotations

import math

import numpy as np

from phong._jit import kernel, prange
from phong._kernels.lighting import shade_point


@kernel(parallel=True)
def transform_vertices(pos, nrm, view_from_object, normal_matrix, clip_from_view, base,
                       out_pos, out_nrm, out_clip):
    """Write rows base .. base + V of the view-space positions, normals and clip coordinates.

    pos, nrm : (V, 3) float32 object space; view_from_object, clip_from_view : (4, 4) float64
    normal_matrix : (3, 3) float64, the inverse transpose of view_from_object's upper 3x3
    out_pos, out_nrm : (N, 3) float32; out_clip : (N, 4) float64
    """
    m = view_from_object
    c = clip_from_view
    q = normal_matrix
    for i in prange(pos.shape[0]):
        x, y, z = pos[i, 0], pos[i, 1], pos[i, 2]
        vx = m[0, 0] * x + m[0, 1] * y + m[0, 2] * z + m[0, 3]
        vy = m[1, 0] * x + m[1, 1] * y + m[1, 2] * z + m[1, 3]
        vz = m[2, 0] * x + m[2, 1] * y + m[2, 2] * z + m[2, 3]
        vw = m[3, 0] * x + m[3, 1] * y + m[3, 2] * z + m[3, 3]
        if vw != 1.0:
            vx /= vw
            vy /= vw
            vz /= vw
        r = base + i
        out_pos[r, 0] = vx
        out_pos[r, 1] = vy
        out_pos[r, 2] = vz
        for k in range(4):
            out_clip[r, k] = c[k, 0] * vx + c[k, 1] * vy + c[k, 2] * vz + c[k, 3]
        a, b, d = nrm[i, 0], nrm[i, 1], nrm[i, 2]
        for k in range(3):
            out_nrm[r, k] = q[k, 0] * a + q[k, 1] * b + q[k, 2] * d


@kernel(parallel=True)
def gl_vertex_stage(pos, nrm, col, mv, proj, nmat, flags, mats, mat_index, alpha, lights,
                    model, out_clip, out_col):
    """GL's per-vertex stage: transform, light (front and back) and clamp, in one pass.

    pos : (n, 2..4) object coordinates (z = 0, w = 1 where absent); nrm : (n, 3) and
        col : (n, 4) per vertex, or a single row shared by all vertices
    mv, proj : (4, 4) float64; nmat : (3, 3) the inverse transpose of mv's upper 3x3
    flags : (4,) float64 lighting on, two-sided, normal scale (GL_RESCALE_NORMAL's f, else 1),
        normalise (GL_NORMALIZE)
    mats : (M, 13) material rows; mat_index : (2, n) int32 front and back row per vertex
    alpha : (2, n) lit alpha per vertex (the diffuse alpha of the material used)
    out_clip : (n, 4) float64; out_col : (n, 2, 8) float32 primary RGBA, secondary RGB per side
    """
    lighting = flags[0] != 0.0
    two_side = flags[1] != 0.0
    scale = flags[2]
    normalize = flags[3] != 0.0
    size = pos.shape[1]
    for i in prange(pos.shape[0]):
        x, y = pos[i, 0], pos[i, 1]
        z = pos[i, 2] if size > 2 else 0.0
        w = pos[i, 3] if size > 3 else 1.0
        nrow = min(np.int64(i), nrm.shape[0] - 1)  # one shared row, or one per vertex
        crow = min(np.int64(i), col.shape[0] - 1)
        ex = mv[0, 0] * x + mv[0, 1] * y + mv[0, 2] * z + mv[0, 3] * w
        ey = mv[1, 0] * x + mv[1, 1] * y + mv[1, 2] * z + mv[1, 3] * w
        ez = mv[2, 0] * x + mv[2, 1] * y + mv[2, 2] * z + mv[2, 3] * w
        ew = mv[3, 0] * x + mv[3, 1] * y + mv[3, 2] * z + mv[3, 3] * w
        for k in range(4):
            out_clip[i, k] = proj[k, 0] * ex + proj[k, 1] * ey + proj[k, 2] * ez + proj[k, 3] * ew
        if not lighting:
            for s in range(2):
                for k in range(4):
                    out_col[i, s, k] = min(max(col[crow, k], 0.0), 1.0)
                for k in range(4, 8):
                    out_col[i, s, k] = 0.0
            continue
        if ew != 0.0 and ew != 1.0:
            ex, ey, ez = ex / ew, ey / ew, ez / ew
        n0, n1, n2 = nrm[nrow, 0], nrm[nrow, 1], nrm[nrow, 2]
        nx = (nmat[0, 0] * n0 + nmat[0, 1] * n1 + nmat[0, 2] * n2) * scale
        ny = (nmat[1, 0] * n0 + nmat[1, 1] * n1 + nmat[1, 2] * n2) * scale
        nz = (nmat[2, 0] * n0 + nmat[2, 1] * n1 + nmat[2, 2] * n2) * scale
        if normalize:
            nl = math.sqrt(nx * nx + ny * ny + nz * nz)
            if nl > 0.0:
                nx, ny, nz = nx / nl, ny / nl, nz / nl
        for s in range(2 if two_side else 1):
            sign = -1.0 if s == 1 else 1.0
            r = shade_point(ex, ey, ez, sign * nx, sign * ny, sign * nz, mats,
                            mat_index[s, i], lights, model)
            out_col[i, s, 0] = min(max(r[0], 0.0), 1.0)
            out_col[i, s, 1] = min(max(r[1], 0.0), 1.0)
            out_col[i, s, 2] = min(max(r[2], 0.0), 1.0)
            out_col[i, s, 3] = min(max(alpha[s, i], 0.0), 1.0)
            out_col[i, s, 4] = min(max(r[3], 0.0), 1.0)
            out_col[i, s, 5] = min(max(r[4], 0.0), 1.0)
            out_col[i, s, 6] = min(max(r[5], 0.0), 1.0)
            out_col[i, s, 7] = 0.0
        if not two_side:
            for k in range(8):
                out_col[i, 1, k] = out_col[i, 0, k]
