"""Matrix stacks and transforms: glMatrixMode ... glFrustum, and GLU's view helpers.

Matrices are kept as 4x4 float64 "math" matrices (column vectors); GL's column-major
arrays are transposed on the way in and out. Formulas: OpenGL 2.1 spec §2.11.2, GLU 1.3.
"""

from __future__ import annotations

import math

import numpy as np

from phong._kernels.matrix import mul4, mul_rotate, mul_scale, mul_translate
from phong.gl import constants as C
from phong.gl.api.command import _bad_enum, _matrix, command, leading

MODES = (int(C.GL_MODELVIEW), int(C.GL_PROJECTION), int(C.GL_TEXTURE))


@command
def glMatrixMode(ctx, mode):
    if int(mode) not in MODES:
        return _bad_enum(ctx, "glMatrixMode", "mode", mode)
    ctx.matrix_mode = int(mode)


@command
def glLoadIdentity(ctx):
    ctx.matrix = np.eye(4)


@command
def glLoadMatrixf(ctx, m):
    ctx.matrix = _matrix(m)


glLoadMatrixd = glLoadMatrixf


@command
def glMultMatrixf(ctx, m):
    multiply(ctx, _matrix(m))


glMultMatrixd = glMultMatrixf


def multiply(ctx, m: np.ndarray) -> None:
    """current = current · m (GL 2.1 §2.11.2), in IEEE arithmetic without NumPy's warnings
    (a matrix of inf or nan draws nothing, as in GL, and says nothing)."""
    ctx.matrix = mul4(ctx.matrix, np.ascontiguousarray(m, dtype=np.float64))


def _cos_sin(degrees: float) -> tuple[float, float]:
    """cos and sin of an angle in degrees; nan for an infinite one, as C's libm gives."""
    if not math.isfinite(degrees):
        return math.nan, math.nan
    r = math.radians(degrees)
    return math.cos(r), math.sin(r)


@command
def glTranslatef(ctx, x, y, z):
    ctx.matrix = mul_translate(ctx.matrix, float(x), float(y), float(z))


glTranslated = glTranslatef


@command
def glRotatef(ctx, angle, x, y, z):
    """angle degrees counter-clockwise about (x, y, z), looking down the axis."""
    c, s = _cos_sin(float(angle))
    ctx.matrix = mul_rotate(ctx.matrix, c, s, float(x), float(y), float(z))


glRotated = glRotatef


@command
def glScalef(ctx, x, y, z):
    ctx.matrix = mul_scale(ctx.matrix, float(x), float(y), float(z))


glScaled = glScalef


@command
def glPushMatrix(ctx):
    stack = ctx.stacks[ctx.matrix_mode]
    if len(stack) >= ctx.stack_limits[ctx.matrix_mode]:
        return ctx.error(C.GL_STACK_OVERFLOW, "glPushMatrix",
                         f"the {C.name_of(ctx.matrix_mode)} stack holds "
                         f"{ctx.stack_limits[ctx.matrix_mode]} matrices")
    stack.append(stack[-1])  # matrices change by replacement, never in place: no copy


@command
def glPopMatrix(ctx):
    stack = ctx.stacks[ctx.matrix_mode]
    if len(stack) <= 1:
        return ctx.error(C.GL_STACK_UNDERFLOW, "glPopMatrix",
                         f"the {C.name_of(ctx.matrix_mode)} stack has only one matrix")
    stack.pop()


@command
def glFrustum(ctx, left, right, bottom, top, near, far):
    l, r, b, t, n, f = (float(v) for v in (left, right, bottom, top, near, far))
    if n <= 0 or f <= 0 or l == r or b == t or n == f:
        return ctx.error(C.GL_INVALID_VALUE, "glFrustum",
                         "needs near, far > 0, left != right, bottom != top, near != far")
    m = np.zeros((4, 4))
    m[0, 0], m[0, 2] = 2 * n / (r - l), (r + l) / (r - l)
    m[1, 1], m[1, 2] = 2 * n / (t - b), (t + b) / (t - b)
    m[2, 2], m[2, 3] = -(f + n) / (f - n), -2 * f * n / (f - n)
    m[3, 2] = -1.0
    multiply(ctx, m)


@command
def glOrtho(ctx, left, right, bottom, top, near, far):
    l, r, b, t, n, f = (float(v) for v in (left, right, bottom, top, near, far))
    if l == r or b == t or n == f:
        return ctx.error(C.GL_INVALID_VALUE, "glOrtho",
                         "needs left != right, bottom != top, near != far")
    m = np.eye(4)
    m[0, 0], m[0, 3] = 2 / (r - l), -(r + l) / (r - l)
    m[1, 1], m[1, 3] = 2 / (t - b), -(t + b) / (t - b)
    m[2, 2], m[2, 3] = -2 / (f - n), -(f + n) / (f - n)
    multiply(ctx, m)


@command
def glLoadTransposeMatrixf(ctx, m):
    """glLoadMatrixf of the transpose: m is given row-major (GL 1.3)."""
    ctx.matrix = leading(m, 16).reshape(4, 4).copy()


glLoadTransposeMatrixd = glLoadTransposeMatrixf


@command
def glMultTransposeMatrixf(ctx, m):
    """glMultMatrixf of the transpose: m is given row-major (GL 1.3)."""
    multiply(ctx, leading(m, 16).reshape(4, 4))


glMultTransposeMatrixd = glMultTransposeMatrixf
