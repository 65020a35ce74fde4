"""Perspective-correct interpolation: the weights of a face's vertices at a sample, and a
draw's texture coordinates per set-up triangle (`triangle_uvs`, `triangle_uv`)."""

from __future__ import annotations

import numpy as np

from phong._jit import claim, kernel, run_parallel

# setup.bary[t, 0] below zero marks an unclipped triangle: its vertices are the face's own,
# in order (IDENTITY) or with the last two swapped to counter-clockwise (SWAPPED)
IDENTITY = -1.0
SWAPPED = -2.0


@kernel(inline=True)
def interpolation_weights(setup, t, w1, w2):
    """Weights of the original face's vertices at a sample of set-up triangle t with
    screen-space barycentrics (1 - w1 - w2, w1, w2): each divided by its vertex's w and
    renormalised (GL 2.1 spec, eq. 3.6), then mapped through the clip."""
    q0 = (1.0 - w1 - w2) * setup.invw[t, 0]
    q1 = w1 * setup.invw[t, 1]
    q2 = w2 * setup.invw[t, 2]
    qs = q0 + q1 + q2
    return face_weights(setup, t, q0 / qs, q1 / qs, q2 / qs)


@kernel(inline=True)
def face_weights(setup, t, q0, q1, q2):
    """Weights of the original face's vertices from those of set-up triangle t's vertices.

    Per-sample code reads arrays as ``setup.bary[...]``, never through a local name held
    across a branch: numba would count a reference per sample (atomics the threads share).
    """
    tag = setup.bary[t, 0]
    if tag == IDENTITY:
        o0, o1, o2 = q0, q1, q2
    elif tag == SWAPPED:
        o0, o1, o2 = q0, q2, q1
    else:
        b = setup.bary
        o0 = q0 * b[t, 0] + q1 * b[t, 3] + q2 * b[t, 6]
        o1 = q0 * b[t, 1] + q1 * b[t, 4] + q2 * b[t, 7]
        o2 = q0 * b[t, 2] + q1 * b[t, 5] + q2 * b[t, 8]
    return o0, o1, o2  # one exit: numba's inliner keeps its IR in SSA form


# a set-up triangle's row of `triangle_uvs`: (u, v) at its three vertices, then the change
# of the screen barycentrics (w1, w2) per sample step in x and in y
TRI_U, TRI_V, TRI_STEPS = 0, 3, 6
TRI_UV_SIZE = 10


CHUNK = 1024  # triangles a thread takes at a time


def triangle_uvs(faces, uvs, setup, out) -> None:
    """out[t] = set-up triangle t's texture-coordinate row (`TRI_*` columns): the vertices'
    (u, v), mapped through the clip from the face's (U_k = sum_j bary[k, j]·uv_j), and
    d(w1, w2)/dx, d(w1, w2)/dy per sample (w1 = ((x - x0)(y2 - y0) - (y - y0)(x2 - x0)) / A,
    w2 likewise, window xy in 1/256 sample units). Set up once per draw, so that a sample's
    (u, v) costs one perspective division (`triangle_uv`)."""
    run_parallel(_triangle_uv_chunks, -(-setup.face.shape[0] // CHUNK), faces, uvs, setup, out)


@kernel(counted=False)
def _triangle_uv_chunks(faces, uvs, setup, out, work):
    """The chunks of `triangle_uvs` that this thread claims from `work`."""
    n = setup.face.shape[0]
    while True:
        chunk = claim(work)
        if chunk * CHUNK >= n:
            break
        for t in range(chunk * CHUNK, min(n, (chunk + 1) * CHUNK)):
            f = setup.face[t]
            if f < 0:
                continue
            i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
            for k in range(3):
                o0, o1, o2 = face_weights(setup, t, 1.0 if k == 0 else 0.0,
                                          1.0 if k == 1 else 0.0, 1.0 if k == 2 else 0.0)
                out[t, TRI_U + k] = o0 * uvs[i0, 0] + o1 * uvs[i1, 0] + o2 * uvs[i2, 0]
                out[t, TRI_V + k] = o0 * uvs[i0, 1] + o1 * uvs[i1, 1] + o2 * uvs[i2, 1]
            x0, y0 = np.float64(setup.xy[t, 0]), np.float64(setup.xy[t, 1])
            x1, y1 = np.float64(setup.xy[t, 2]), np.float64(setup.xy[t, 3])
            x2, y2 = np.float64(setup.xy[t, 4]), np.float64(setup.xy[t, 5])
            a = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
            s = 256.0 / a if a != 0.0 else 0.0
            out[t, TRI_STEPS] = (y2 - y0) * s
            out[t, TRI_STEPS + 1] = -(x2 - x0) * s
            out[t, TRI_STEPS + 2] = -(y1 - y0) * s
            out[t, TRI_STEPS + 3] = (x1 - x0) * s


@kernel(inline=True)
def triangle_uv(tri, setup, t, w1, w2):
    """Perspective-correct (u, v) of set-up triangle t at screen barycentrics (w1, w2), from
    its `triangle_uvs` row: sum_k q_k·U_k / sum_k q_k, q_k = b_k / w_k (GL 2.1 eq. 3.6)."""
    q0 = (1.0 - w1 - w2) * setup.invw[t, 0]
    q1 = w1 * setup.invw[t, 1]
    q2 = w2 * setup.invw[t, 2]
    r = 1.0 / (q0 + q1 + q2)
    return ((q0 * tri[t, TRI_U] + q1 * tri[t, TRI_U + 1] + q2 * tri[t, TRI_U + 2]) * r,
            (q0 * tri[t, TRI_V] + q1 * tri[t, TRI_V + 1] + q2 * tri[t, TRI_V + 2]) * r)
