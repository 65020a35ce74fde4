"""Vertex stage: object space to view and clip space."""

from __future__ import annotations

from phong._jit import kernel, prange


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
