"""The framebuffer: clearing it, finishing drawing, reading pixels back (glReadPixels)."""

from __future__ import annotations

import numpy as np

from phong.gl import constants as C
from phong.gl.api.command import _bad_enum, command, int32, real
from phong.raster.request import SMALL_BYTES, require_memory


def clamp01(values) -> np.ndarray:
    """Mesa's CLAMP(x, 0, 1), x > 0 ? (x > 1 ? 1 : x) : 0: NaN clamps to 0."""
    a = np.asarray(values, dtype=np.float64)
    return np.where(a > 0.0, np.where(a > 1.0, 1.0, a), 0.0)


@command
def glClearColor(ctx, red, green, blue, alpha):
    ctx.clear_color = clamp01([red, green, blue, alpha])


@command
def glClearDepth(ctx, depth):
    ctx.clear_depth = float(clamp01(real(depth)))


glClearDepthf = glClearDepth


@command
def glClear(ctx, mask):
    allowed = (int(C.GL_COLOR_BUFFER_BIT) | int(C.GL_DEPTH_BUFFER_BIT)
               | int(C.GL_STENCIL_BUFFER_BIT) | int(C.GL_ACCUM_BUFFER_BIT))
    if int(mask) & ~allowed:
        ctx.error(C.GL_INVALID_VALUE, "glClear", f"mask {int(mask):#x} has unknown bits")
        return
    ctx.clear(int(mask))


@command(listable=False)
def glFinish(ctx):
    ctx.flush()


@command(listable=False)
def glFlush(ctx):
    ctx.flush()


@command(listable=False)
def glReadPixels(ctx, x, y, width, height, format, type, array=None, outputType=bytes):
    """The framebuffer rectangle, bottom row first, as PyOpenGL returns it.

    GL_UNSIGNED_BYTE colour comes back as `bytes` (outputType=None: an (h, w, c) uint8
    array); floats and depth as a float32 array of PyOpenGL's shape (w, h[, c]) holding the
    rows in GL's order (reshape to (h, w) to index [y, x]).
    """
    format, type = int(format), int(type)
    x, y, width, height = int32(x), int32(y), int32(width), int32(height)
    if width < 0 or height < 0:
        return ctx.error(C.GL_INVALID_VALUE, "glReadPixels", f"negative size {width}x{height}")
    channels = {int(C.GL_RGB): [0, 1, 2], int(C.GL_RGBA): [0, 1, 2, 3], int(C.GL_RED): [0],
                int(C.GL_GREEN): [1], int(C.GL_BLUE): [2], int(C.GL_ALPHA): [3],
                int(C.GL_BGR): [2, 1, 0], int(C.GL_BGRA): [2, 1, 0, 3]}
    if format != int(C.GL_DEPTH_COMPONENT) and format not in channels:
        return _bad_enum(ctx, "glReadPixels", "format", format)
    if type not in (int(C.GL_UNSIGNED_BYTE), int(C.GL_FLOAT)):
        return _bad_enum(ctx, "glReadPixels", "type", type)
    need = width * height * (4 if type == int(C.GL_FLOAT) else 1) * (
        1 if format == int(C.GL_DEPTH_COMPONENT) else len(channels[format]))
    require_memory(need, f"glReadPixels({width}x{height} pixels)", floor=SMALL_BYTES)
    ctx.flush()
    x0, y0 = min(max(x, 0), ctx.width), min(max(y, 0), ctx.height)  # the part inside
    x1, y1 = max(min(x + width, ctx.width), x0), max(min(y + height, ctx.height), y0)
    if format == int(C.GL_DEPTH_COMPONENT):
        out = np.zeros((height, width), dtype=np.float32)
        out[y0 - y:y1 - y, x0 - x:x1 - x] = ctx.depth[y0:y1, x0:x1]
        if type == int(C.GL_UNSIGNED_BYTE):
            out = np.rint(out * np.float32(255.0)).astype(np.uint8)
    else:
        out = np.zeros((height, width, len(channels[format])), dtype=np.uint8)
        out[y0 - y:y1 - y, x0 - x:x1 - x] = ctx.color[y0:y1, x0:x1][..., channels[format]]
        if type == int(C.GL_FLOAT):
            out = out.astype(np.float32) / np.float32(255.0)
        if out.shape[2] == 1:
            out = out[..., 0]
    if type == int(C.GL_UNSIGNED_BYTE) and outputType is bytes:
        return out.tobytes()
    if type == int(C.GL_UNSIGNED_BYTE):
        return out
    return out.reshape((width, height) + out.shape[2:])
