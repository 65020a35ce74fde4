"""Vertex normals: angle-weighted face normals, split across creases."""

from __future__ import annotations

import math

import numpy as np

from phong._jit import claim, kernel, run_parallel

CHUNK = 1024  # faces or vertices a thread takes at a time


def face_normals_angles(pos, faces) -> tuple[np.ndarray, np.ndarray]:
    """Unit face normals (F, 3) and corner angles (F, 3); zero normal for degenerate faces."""
    fn = np.zeros((faces.shape[0], 3), dtype=np.float64)
    ang = np.zeros((faces.shape[0], 3), dtype=np.float64)
    run_parallel(_face_chunks, -(-faces.shape[0] // CHUNK), pos, faces, fn, ang)
    return fn, ang


@kernel(counted=False)
def _face_chunks(pos, faces, fn, ang, work):
    """The chunks of `face_normals_angles` that this thread claims from `work`."""
    n_faces = faces.shape[0]
    while True:
        lo = claim(work) * CHUNK
        if lo >= n_faces:
            break
        for f in range(lo, min(n_faces, lo + CHUNK)):
            a = pos[faces[f, 0]]
            b = pos[faces[f, 1]]
            c = pos[faces[f, 2]]
            e1 = (np.float64(b[0]) - a[0], np.float64(b[1]) - a[1], np.float64(b[2]) - a[2])
            e2 = (np.float64(c[0]) - a[0], np.float64(c[1]) - a[1], np.float64(c[2]) - a[2])
            nx = e1[1] * e2[2] - e1[2] * e2[1]
            ny = e1[2] * e2[0] - e1[0] * e2[2]
            nz = e1[0] * e2[1] - e1[1] * e2[0]
            nl = math.sqrt(nx * nx + ny * ny + nz * nz)
            if nl == 0.0:
                continue
            fn[f, 0], fn[f, 1], fn[f, 2] = nx / nl, ny / nl, nz / nl
            for k in range(3):
                p = pos[faces[f, k]]
                q = pos[faces[f, (k + 1) % 3]]
                r = pos[faces[f, (k + 2) % 3]]
                # in float64, as the face normal: float32 squares overflow from |x| ~ 1e19
                ux, uy, uz = (np.float64(q[0]) - p[0], np.float64(q[1]) - p[1],
                              np.float64(q[2]) - p[2])
                vx, vy, vz = (np.float64(r[0]) - p[0], np.float64(r[1]) - p[1],
                              np.float64(r[2]) - p[2])
                lu = math.sqrt(ux * ux + uy * uy + uz * uz)
                lv = math.sqrt(vx * vx + vy * vy + vz * vz)
                if lu > 0.0 and lv > 0.0:
                    cosv = (ux * vx + uy * vy + uz * vz) / (lu * lv)
                    ang[f, k] = math.acos(min(max(cosv, -1.0), 1.0))


def corner_normals(fn, ang, corner_start, corner_list, cos_crease, n_corners) -> np.ndarray:
    """Per-corner normals: the angle-weighted sum of the face normals around the corner's
    vertex whose face normal lies within the crease angle of the corner's own face.

    corner_start, corner_list : CSR of vertex -> corners (corner = 3·face + k)
    returns (3F, 3) float64 unit normals (the face normal where the sum vanishes)
    """
    out = np.zeros((n_corners, 3), dtype=np.float64)
    run_parallel(_corner_chunks, -(-(corner_start.shape[0] - 1) // CHUNK), fn, ang, corner_start,
                 corner_list, cos_crease, out)
    return out


@kernel(counted=False)
def _corner_chunks(fn, ang, corner_start, corner_list, cos_crease, out, work):
    """The chunks of `corner_normals` that this thread claims from `work`."""
    n_vertices = corner_start.shape[0] - 1
    while True:
        lo = claim(work) * CHUNK
        if lo >= n_vertices:
            break
        for v in range(lo, min(n_vertices, lo + CHUNK)):
            lo = corner_start[v]
            hi = corner_start[v + 1]
            for i in range(lo, hi):
                ci = corner_list[i]
                fi = ci // 3
                sx = 0.0
                sy = 0.0
                sz = 0.0
                for j in range(lo, hi):
                    cj = corner_list[j]
                    fj = cj // 3
                    d = fn[fi, 0] * fn[fj, 0] + fn[fi, 1] * fn[fj, 1] + fn[fi, 2] * fn[fj, 2]
                    if d >= cos_crease:
                        w = ang[fj, cj - 3 * fj]
                        sx += w * fn[fj, 0]
                        sy += w * fn[fj, 1]
                        sz += w * fn[fj, 2]
                sl = math.sqrt(sx * sx + sy * sy + sz * sz)
                if sl > 0.0:
                    out[ci, 0], out[ci, 1], out[ci, 2] = sx / sl, sy / sl, sz / sl
                else:
                    out[ci, 0], out[ci, 1], out[ci, 2] = fn[fi, 0], fn[fi, 1], fn[fi, 2]
