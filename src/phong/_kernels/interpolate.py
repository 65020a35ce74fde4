"""Perspective-correct interpolation: the weights of a face's vertices at a sample."""

from __future__ import annotations

from phong._jit import kernel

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
def face_uv(faces, uvs, setup, t, w1, w2):
    """Perspective-correct (u, v) of set-up triangle t at screen barycentrics (w1, w2), from
    the per-vertex `uvs` (V, 2) of its face's vertices (`faces` (F, 3))."""
    f = setup.face[t]
    i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
    o0, o1, o2 = interpolation_weights(setup, t, w1, w2)
    return (o0 * uvs[i0, 0] + o1 * uvs[i1, 0] + o2 * uvs[i2, 0],
            o0 * uvs[i0, 1] + o1 * uvs[i1, 1] + o2 * uvs[i2, 1])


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
