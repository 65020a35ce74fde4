"""4x4 matrix products of phong.gl's matrix stacks: current · T, current · R, current · S,
current · M (OpenGL 2.1 §2.11.2), each into a new float64 array.

Compiled, a call costs well under a microsecond (numpy's matmul with its warnings silenced
costs two), and IEEE arithmetic runs as in C: an infinite or NaN argument gives infinite or
NaN entries without a warning, and draws nothing, as in GL.
"""

from __future__ import annotations

import math

import numpy as np

from phong._jit import kernel


@kernel
def mul4(a, b):
    """a · b for 4x4 float64 arrays."""
    out = np.empty((4, 4), dtype=np.float64)
    for i in range(4):
        for j in range(4):
            out[i, j] = (a[i, 0] * b[0, j] + a[i, 1] * b[1, j] + a[i, 2] * b[2, j]
                         + a[i, 3] * b[3, j])
    return out


@kernel
def mul_translate(a, x, y, z):
    """a · T(x, y, z): the last column becomes a · (x, y, z, 1) (glTranslate)."""
    out = a.copy()
    for i in range(4):
        out[i, 3] = a[i, 0] * x + a[i, 1] * y + a[i, 2] * z + a[i, 3]
    return out


@kernel
def mul_scale(a, x, y, z):
    """a · diag(x, y, z, 1) (glScale)."""
    out = a.copy()
    for i in range(4):
        out[i, 0] = a[i, 0] * x
        out[i, 1] = a[i, 1] * y
        out[i, 2] = a[i, 2] * z
    return out


@kernel
def mul_rotate(a, c, s, x, y, z):
    """a · R, R the rotation by the angle of cosine c and sine s about the axis (x, y, z),
    normalised here (glRotate, GL 2.1 §2.11.2); a zero axis leaves `a` as it is."""
    n = math.sqrt(x * x + y * y + z * z)
    if n == 0.0:
        return a.copy()
    x, y, z = x / n, y / n, z / n
    t = 1.0 - c
    r = np.empty((3, 3), dtype=np.float64)
    r[0, 0], r[0, 1], r[0, 2] = x * x * t + c, x * y * t - z * s, x * z * t + y * s
    r[1, 0], r[1, 1], r[1, 2] = y * x * t + z * s, y * y * t + c, y * z * t - x * s
    r[2, 0], r[2, 1], r[2, 2] = x * z * t - y * s, y * z * t + x * s, z * z * t + c
    out = a.copy()
    for i in range(4):
        for j in range(3):
            out[i, j] = a[i, 0] * r[0, j] + a[i, 1] * r[1, j] + a[i, 2] * r[2, j]
    return out
