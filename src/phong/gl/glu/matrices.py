"""GLU's view helpers: gluPerspective, gluOrtho2D, gluLookAt (GLU 1.3)."""

from __future__ import annotations

import numpy as np

from phong._kernels.matrix import mul_translate
from phong.gl.api.command import _floats, command
from phong.gl.api.matrices import _cos_sin, glOrtho, multiply


@command
def gluPerspective(ctx, fovy, aspect, zNear, zFar):
    """GLU 1.3 gluPerspective (does nothing for a degenerate frustum, as libGLU)."""
    fovy, aspect, n, f = float(fovy), float(aspect), float(zNear), float(zFar)
    c, s = _cos_sin(fovy / 2)  # Python floats: inf and nan go through as in C, quietly
    if f == n or s == 0 or aspect == 0:
        return
    cot = c / s
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = cot / aspect, cot
    m[2, 2], m[2, 3] = -(f + n) / (f - n), -2 * n * f / (f - n)
    m[3, 2] = -1.0
    multiply(ctx, m)


@command
def gluOrtho2D(ctx, left, right, bottom, top):
    glOrtho.gl_impl(ctx, left, right, bottom, top, -1.0, 1.0)


@command
def gluLookAt(ctx, eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ):
    """GLU 1.3 gluLookAt: forward = centre - eye, side = forward x up, up' = side x forward."""
    with np.errstate(all="ignore"):
        eye = _floats([eyeX, eyeY, eyeZ])
        forward = _floats([centerX, centerY, centerZ]) - eye
        up = _floats([upX, upY, upZ])
        fn = np.linalg.norm(forward)
        forward = forward / fn if fn > 0 else forward
        side = np.cross(forward, up)
        sn = np.linalg.norm(side)
        side = side / sn if sn > 0 else side
        up = np.cross(side, forward)
        m = np.eye(4)
        m[0, :3], m[1, :3], m[2, :3] = side, up, -forward
    multiply(ctx, m)
    ctx.matrix = mul_translate(ctx.matrix, -eye[0], -eye[1], -eye[2])
