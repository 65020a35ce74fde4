"""How points, lines and polygons are rasterized (GL 2.1 §3.3-3.5): glPointSize,
glLineWidth, glLineStipple, glPolygonMode. Points and lines are drawn by `phong.gl.lines`,
polygons drawn as lines or points by `Context._submit_unfilled`."""

from __future__ import annotations

from phong.gl import constants as C
from phong.gl.api.command import _bad_enum, command, real

GL_LINE, GL_POINT, GL_FILL = int(C.GL_LINE), int(C.GL_POINT), int(C.GL_FILL)


@command
def glLineWidth(ctx, width):
    """The width of lines (GL 2.1 §3.4.2), drawn clamped to llvmpipe's [1, 255] and rounded
    to whole pixels (`phong.gl.lines`)."""
    width = real(width)
    if not width > 0:
        return ctx.error(C.GL_INVALID_VALUE, "glLineWidth", f"width {width} <= 0")
    ctx.line_width = width


@command
def glPointSize(ctx, size):
    """The size of points (GL 2.1 §3.3.1), drawn clamped to llvmpipe's [1, 255]."""
    size = real(size)
    if not size > 0:
        return ctx.error(C.GL_INVALID_VALUE, "glPointSize", f"size {size} <= 0")
    ctx.point_size = size


@command
def glPolygonMode(ctx, face, mode):
    """How front and back polygons are drawn (GL 2.1 §3.5.4): filled, their boundary edges
    as lines, or their vertices as points."""
    if int(face) not in (int(C.GL_FRONT), int(C.GL_BACK), int(C.GL_FRONT_AND_BACK)):
        return _bad_enum(ctx, "glPolygonMode", "face", face)
    if int(mode) not in (GL_LINE, GL_POINT, GL_FILL):
        return _bad_enum(ctx, "glPolygonMode", "mode", mode)
    front, back = ctx.polygon_mode
    face = int(face)
    ctx.polygon_mode = (int(mode) if face != int(C.GL_BACK) else front,
                        int(mode) if face != int(C.GL_FRONT) else back)


@command
def glLineStipple(ctx, factor, pattern):
    """The line stipple (GL 2.1 §3.4.2): the factor clamped to [1, 256], the pattern's low
    16 bits; drawn where GL_LINE_STIPPLE is enabled (`phong.gl.lines.stippled`)."""
    ctx.line_stipple = (min(max(int(factor), 1), 256), int(pattern) & 0xFFFF)
