"""gluBuild2DMipmaps as Mesa's libGLU 9.0 builds the levels (``src/libutil/mipmap.c``).

GLU first scales the image to a power of two on each axis (``nearestPower``: the largest
power of two not above n, or the next one up when n's two leading bits are both set, so
100 -> 128, 80 -> 64), by ``scale_internal_ubyte``'s box filter (ported here with its float
arithmetic and its clamping at the right and bottom edges); then each level halves the
one before: (a + b + c + d + 2) / 4 over 2x2 texels, (a + b) / 2 along a single row or
column, in integers (``halveImage_ubyte``, ``halve1Dimage_ubyte``), down to 1x1. Each level
goes to glTexImage2D. Only GL_UNSIGNED_BYTE data takes this exact path; other types are
box-filtered in floating point (a warning says so).
"""

from __future__ import annotations

import math

import numpy as np

from phong.gl import constants as C
from phong.gl.api.command import command, int32, warn_once
from phong.gl.api.textures import FORMATS, INTERNAL_FORMATS, PIXEL_TYPES, glTexImage2D, unpack
from phong.texture.images import mip_levels

_F = np.float32


def nearest_power(value: int) -> int:
    """libGLU's ``nearestPower``: the power of two GLU scales a size of `value` to."""
    i = 1
    while True:
        if value == 1:
            return i
        if value == 3:
            return i * 4
        value >>= 1
        i *= 2


def halve(a: np.ndarray) -> np.ndarray:
    """One level down from (h, w, c) uint8, as ``halveImage_ubyte`` (or its 1D variant)."""
    h, w = a.shape[:2]
    b = a.astype(np.int32)
    if h == 1 or w == 1:
        line = b.reshape(-1, b.shape[2])
        half = (line[0:line.shape[0] // 2 * 2:2] + line[1::2][:line.shape[0] // 2]) // 2
        return half.reshape(max(h // 2, 1), max(w // 2, 1), -1).astype(np.uint8)
    b = b[:h // 2 * 2, :w // 2 * 2]
    return ((b[0::2, 0::2] + b[0::2, 1::2] + b[1::2, 0::2] + b[1::2, 1::2] + 2) // 4).astype(
        np.uint8)


def scale_ubyte(a: np.ndarray, wout: int, hout: int) -> np.ndarray:
    """(hout, wout, c) uint8 from (hin, win, c): libGLU's ``scale_internal_ubyte``, in its
    float (float32) arithmetic, with its edge clamps."""
    hin, win, comps = a.shape
    if win == wout * 2 and hin == hout * 2:
        return halve(a)
    data = a.astype(_F)
    out = np.zeros((hout, wout, comps), np.uint8)
    convy, convx = _F(hin) / _F(hout), _F(win) / _F(wout)
    convy_int, convx_int = math.floor(convy), math.floor(convx)
    convy_float, convx_float = _F(convy - _F(convy_int)), _F(convx - _F(convx_int))
    area = _F(convx * convy)
    one = _F(1.0)
    lowy_int, lowy_float = 0, _F(0.0)
    highy_int, highy_float = convy_int, convy_float
    for i in range(hout):
        highy_int = min(highy_int, hin - 1)
        lowx_int, lowx_float = 0, _F(0.0)
        highx_int, highx_float = convx_int, convx_float
        for j in range(wout):
            tot = np.zeros(comps, _F)
            if highy_int > lowy_int and highx_int > lowx_int:
                y_percent = _F(one - lowy_float)
                tot += data[lowy_int, lowx_int] * _F(y_percent * (one - lowx_float))
                for l in range(lowx_int + 1, highx_int):
                    tot += data[lowy_int, l] * y_percent
                tot += data[lowy_int, highx_int] * _F(y_percent * highx_float)
                y_percent = highy_float
                tot += data[highy_int, lowx_int] * _F(y_percent * (one - lowx_float))
                for l in range(lowx_int + 1, highx_int):
                    tot += data[highy_int, l] * y_percent
                tot += data[highy_int, highx_int] * _F(y_percent * highx_float)
                for m in range(lowy_int + 1, highy_int):
                    tot += (data[m, lowx_int] * _F(one - lowx_float)
                            + data[m, highx_int] * highx_float)
            elif highy_int > lowy_int:
                x_percent = _F(highx_float - lowx_float)
                tot += data[lowy_int, lowx_int] * _F((one - lowy_float) * x_percent)
                for m in range(lowy_int + 1, highy_int):
                    tot += data[m, lowx_int] * x_percent
                tot += data[highy_int, lowx_int] * _F(x_percent * highy_float)
            elif highx_int > lowx_int:
                y_percent = _F(highy_float - lowy_float)
                tot += data[lowy_int, lowx_int] * _F((one - lowx_float) * y_percent)
                for l in range(lowx_int + 1, highx_int):
                    tot += data[lowy_int, l] * y_percent
                tot += data[lowy_int, highx_int] * _F(y_percent * highx_float)
            else:
                percent = _F((highy_float - lowy_float) * (highx_float - lowx_float))
                tot += data[lowy_int, lowx_int] * percent
            for m in range(lowy_int + 1, highy_int):  # the body
                for l in range(lowx_int + 1, highx_int):
                    tot += data[m, l]
            out[i, j] = (tot / area).astype(np.int64)  # (GLubyte) truncates
            lowx_int, lowx_float = highx_int, highx_float
            highx_int += convx_int
            highx_float = _F(highx_float + convx_float)
            if highx_float > 1:
                highx_float = _F(highx_float - one)
                highx_int += 1
            if highx_int > win - 1:  # libGLU's clamp: the box moves left
                delta = highx_int - win + 1
                lowx_int -= delta
                highx_int -= delta
        lowy_int, lowy_float = highy_int, highy_float
        highy_int += convy_int
        highy_float = _F(highy_float + convy_float)
        if highy_float > 1:
            highy_float = _F(highy_float - one)
            highy_int += 1
    return out


def mipmap_chain(image: np.ndarray) -> list[np.ndarray]:
    """GLU's levels of (h, w, c) uint8 client pixels (row 0 first, as GL reads them)."""
    h, w = image.shape[:2]
    wp, hp = nearest_power(w), nearest_power(h)
    level = image if (wp, hp) == (w, h) else scale_ubyte(image, wp, hp)
    chain = [level]
    while level.shape[0] > 1 or level.shape[1] > 1:
        level = halve(level)
        chain.append(level)
    return chain


@command
def gluBuild2DMipmaps(ctx, target, internalFormat, width, height, format, type, data):
    """Build and specify every mipmap level of the bound 2D texture (or, with a face target
    GL_TEXTURE_CUBE_MAP_POSITIVE_X ... NEGATIVE_Z, of that face of the bound cube map: a
    square image, as a face's levels must be) from one image; returns 0, or
    GLU_INVALID_VALUE / GLU_INVALID_ENUM (GLU 1.3 §3.2), as libGLU does."""
    w, h = int32(width), int32(height)
    if w < 1 or h < 1:
        return int(C.GLU_INVALID_VALUE)
    if int(format) not in FORMATS or int(type) not in PIXEL_TYPES:
        return int(C.GLU_INVALID_ENUM)
    if int32(internalFormat) not in INTERNAL_FORMATS:
        return int(C.GLU_INVALID_VALUE)  # libGLU checks it through glTexImage2D's proxy
    rgba = unpack(ctx, "gluBuild2DMipmaps", w, h, int(format), int(type), data)
    if rgba is None:
        return 0
    comps = FORMATS[int(format)]
    if int(type) == int(C.GL_UNSIGNED_BYTE):
        pixels = _components(rgba, comps)
        chain = [lv.astype(np.float32) / np.float32(255.0)
                 for lv in mipmap_chain(np.rint(pixels * 255.0).astype(np.uint8))]
    else:
        warn_once(ctx, "gluBuild2DMipmaps", "data other than GL_UNSIGNED_BYTE is box-filtered "
                  "in floating point, not in libGLU's integer steps")
        pixels = _components(rgba, comps)
        wp, hp = nearest_power(w), nearest_power(h)
        if (wp, hp) != (w, h):
            scaled = scale_ubyte(np.rint(pixels * 255.0).astype(np.uint8), wp, hp)
            pixels = scaled.astype(np.float32) / np.float32(255.0)
        chain = mip_levels(pixels)
    saved = dict(ctx.unpack)
    ctx.unpack.update({int(C.GL_UNPACK_ALIGNMENT): 1, int(C.GL_UNPACK_ROW_LENGTH): 0,
                       int(C.GL_UNPACK_SKIP_PIXELS): 0, int(C.GL_UNPACK_SKIP_ROWS): 0})
    try:
        for level, lv in enumerate(chain):
            glTexImage2D.gl_impl(ctx, target, level, internalFormat, lv.shape[1], lv.shape[0], 0,
                                 format, C.GL_FLOAT, np.ascontiguousarray(lv, np.float32))
    finally:
        ctx.unpack = saved
    return 0


def _components(rgba: np.ndarray, comps: tuple) -> np.ndarray:
    """The format's components (h, w, len(comps)) back from unpack's RGBA."""
    return np.stack([rgba[..., max(c, 0)] for c in comps], axis=-1)
