"""The current raster position, bitmaps and pixel rectangles (GL 2.1 §2.13, §3.6, §3.7.7,
§4.3.3): glRasterPos, glWindowPos, glBitmap, glDrawPixels, glCopyPixels, glPixelZoom. GLUT's
bitmap characters are glBitmap calls (`phong.gl.glut.fonts`).

glRasterPos transforms its point as a vertex (modelview, projection, the view-volume test,
viewport and depth range) and takes the colour a vertex there would get (lit when lighting
is on, from the current normal and materials); glWindowPos sets window coordinates and the
current colour directly. glBitmap draws its set bits in the raster colour at
(floor(x_r - xorig) + i, floor(y_r - yorig) + j), through the scissor and depth tests, then
moves the raster position by (xmove, ymove); an invalid raster position draws nothing.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from phong.gl import constants as C
from phong.gl.api.command import command, leading
from phong.gl.api.geometry import client_memory
from phong.gl.api.signatures import _is_integer
from phong.raster.request import SMALL_BYTES, require_memory


@dataclass(frozen=True)
class RasterPos:
    """x, y, z: window coordinates (z in [0, 1]); valid: GL's raster position valid bit;
    color: RGBA in [0, 1]."""

    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    valid: bool = True
    color: tuple = (1.0, 1.0, 1.0, 1.0)


def raster(ctx) -> RasterPos:
    """The context's current raster position (GL's initial one: (0, 0, 0), valid, white)."""
    return ctx.other.get("raster position", RasterPos())


def _set(ctx, pos: RasterPos) -> None:
    ctx.other["raster position"] = pos


def _raster_pos(ctx, x, y, z=0.0, w=1.0) -> None:
    from phong.gl.draw import vertex_stage

    p = np.array([[float(x), float(y), float(z), float(w)]])
    with np.errstate(all="ignore"):
        clip, lit, _, _ = vertex_stage(ctx, p, np.array([ctx.current_normal]),
                                       np.array([ctx.current_color]), None)
        c = clip[0]
        valid = bool(c[3] > 0 and np.all(np.abs(c[:3]) <= c[3]) and np.all(np.isfinite(c)))
    if not valid:
        _set(ctx, RasterPos(valid=False))
        return
    vx, vy, vw, vh = ctx.viewport
    near, far = ctx.depth_range
    xw = (c[0] / c[3] + 1.0) * 0.5 * vw + vx
    yw = (c[1] / c[3] + 1.0) * 0.5 * vh + vy
    zw = (c[2] / c[3] + 1.0) * 0.5 * (far - near) + near
    # kept in float32, as Mesa keeps it: 9.999999999999998 from the transform is 10, whose
    # floor places the bitmap (GL 2.1 §3.7.7)
    x32, y32, z32 = (float(np.float32(v)) for v in (xw, yw, zw))
    _set(ctx, RasterPos(x32, y32, z32, True, tuple(float(v) for v in lit[0, 0, :4])))


def _window_pos(ctx, x, y, z=0.0) -> None:
    if not all(_whole(float(v)) for v in (x, y, z)):
        _set(ctx, RasterPos(valid=False))  # no window position: nothing draws from it
        return
    near, far = ctx.depth_range
    zc = min(max(float(z), 0.0), 1.0)
    _set(ctx, RasterPos(float(x), float(y), near + zc * (far - near), True,
                        tuple(float(min(max(v, 0.0), 1.0)) for v in ctx.current_color)))


def _family(name: str, size: int, vector: bool, window: bool):
    target: Any = _window_pos if window else _raster_pos

    def f(ctx, *args):
        target(ctx, *(leading(args[0], size) if vector else args))
    f.__name__ = f.__qualname__ = name
    f.__doc__ = ("set the current raster position in window coordinates (GL 1.4 §2.13)"
                 if window else "set the current raster position, transformed as a vertex "
                 "(GL 2.1 §2.13)")
    import inspect

    from phong.gl.api.signatures import C_SIGNATURES

    params = C_SIGNATURES[name][0]
    f.__signature__ = inspect.Signature(  # type: ignore[attr-defined]
        [inspect.Parameter(p, inspect.Parameter.POSITIONAL_OR_KEYWORD)
         for p in ["ctx", *params]])
    return command(f)


for _size in (2, 3, 4):
    for _t in "sifd":
        for _v in ("", "v"):
            globals()[f"glRasterPos{_size}{_t}{_v}"] = _family(
                f"glRasterPos{_size}{_t}{_v}", _size, bool(_v), False)
            if _size < 4:
                globals()[f"glWindowPos{_size}{_t}{_v}"] = _family(
                    f"glWindowPos{_size}{_t}{_v}", _size, bool(_v), True)


def row_bytes(width: int, alignment: int) -> int:
    """Bytes per row of a bitmap: ceil(width / 8), rounded up to GL_UNPACK_ALIGNMENT."""
    return ((width + 7) // 8 + alignment - 1) // alignment * alignment


def bitmap_mask(data: np.ndarray, width: int, height: int, alignment: int,
                lsb_first: bool = False) -> np.ndarray:
    """(height, width) bool, bottom row first, of a GL bitmap: rows of ceil(width / 8)
    bytes padded to `alignment`, most significant bit first (GL_UNPACK_LSB_FIRST off)."""
    row = row_bytes(width, alignment)
    need = row * height
    raw = np.zeros(need, np.uint8)
    raw[:min(need, data.size)] = data[:need]
    bits = np.unpackbits(raw.reshape(height, row), axis=1,
                         bitorder="little" if lsb_first else "big")
    return bits[:, :width].astype(bool)


def draw_bitmap(ctx, width: int, height: int, xorig: float, yorig: float, xmove: float,
                ymove: float, mask: np.ndarray | None) -> None:
    """glBitmap with its bits already unpacked (`bitmap_mask`), or None for no bits."""
    pos = raster(ctx)
    if not pos.valid:
        return
    ox, oy = pos.x - float(xorig), pos.y - float(yorig)
    if mask is not None and _whole(ox) and _whole(oy):
        x0, y0 = math.floor(ox), math.floor(oy)
        x_lo, y_lo, x_hi, y_hi = _box(ctx)
        # only the part of the bitmap over the framebuffer is looked at
        i0, i1 = max(x_lo - x0, 0), min(x_hi - x0, width)
        j0, j1 = max(y_lo - y0, 0), min(y_hi - y0, height)
        ys, xs = np.nonzero(mask[j0:max(j1, j0), i0:max(i1, i0)])
        rgba = np.clip(np.rint(np.array(pos.color) * 255.0), 0, 255).astype(np.uint8)
        _fragments(ctx, xs + x0 + i0, ys + y0 + j0, np.broadcast_to(rgba, (xs.size, 4)),
                   pos.z)
    nx, ny = pos.x + float(xmove), pos.y + float(ymove)
    ok = _whole(nx) and _whole(ny)
    _set(ctx, RasterPos(nx, ny, pos.z, True, pos.color) if ok else RasterPos(valid=False))


def _whole(v: float) -> bool:
    """Whether a window coordinate is finite and within int32, as GL's fixed point needs."""
    return math.isfinite(v) and abs(v) < 2.0**31


def _box(ctx) -> tuple[int, int, int, int]:
    """(x_lo, y_lo, x_hi, y_hi): the framebuffer's pixels inside the scissor box when its
    test is on."""
    x_lo, y_lo, x_hi, y_hi = 0, 0, ctx.width, ctx.height
    if ctx.is_enabled(C.GL_SCISSOR_TEST):
        sx, sy, sw, sh = ctx.scissor
        x_lo, y_lo = max(x_lo, sx), max(y_lo, sy)
        x_hi, y_hi = min(x_hi, sx + sw), min(y_hi, sy + sh)
    return x_lo, y_lo, x_hi, y_hi


_DEPTH_TESTS: dict[int, Any] = {
    int(C.GL_NEVER): lambda z, d: np.zeros(z.shape, bool), int(C.GL_LESS): np.less,
    int(C.GL_EQUAL): np.equal, int(C.GL_LEQUAL): np.less_equal, int(C.GL_GREATER): np.greater,
    int(C.GL_NOTEQUAL): np.not_equal, int(C.GL_GEQUAL): np.greater_equal,
    int(C.GL_ALWAYS): lambda z, d: np.ones(z.shape, bool)}


def _bitmap_first(cmd):
    """The public glBitmap: its bitmap checked (numbers, a size that fits in memory) before
    the command runs, so that a bad one is refused before anything changes (compiled into a
    list, drawn)."""
    @functools.wraps(cmd)
    def call(*args):
        if len(args) == 7 and _is_integer(args[0]) and _is_integer(args[1]):
            w, h = int(args[0]), int(args[1])
            if w > 0 and h > 0 and args[6] is not None:
                # the packed rows, their bits unpacked (a byte each), the mask
                require_memory(3 * row_bytes(w, 8) * 8 * h, f"glBitmap({w}, {h})",
                               floor=SMALL_BYTES)
                client_memory(args[6], np.uint8, "glBitmap", "bitmap", row_bytes(w, 8) * h)
        return cmd(*args)

    call.gl_impl = cmd.gl_impl
    return call


@command
def glBitmap(ctx, width, height, xorig, yorig, xmove, ymove, bitmap):
    """Draw a bitmap at the raster position and move it (GL 2.1 §3.7.7)."""
    w, h = int(width), int(height)
    if w < 0 or h < 0:
        return ctx.error(C.GL_INVALID_VALUE, "glBitmap", f"size {w}x{h}: negative")
    mask = None
    if w and h and bitmap is not None:
        alignment = ctx.unpack[int(C.GL_UNPACK_ALIGNMENT)]
        row = row_bytes(w, alignment)
        data = client_memory(bitmap, np.uint8, "glBitmap", "bitmap", row * h)
        mask = bitmap_mask(np.asarray(data, np.uint8).reshape(-1), w, h, alignment)
    draw_bitmap(ctx, w, h, float(xorig), float(yorig), float(xmove), float(ymove), mask)


glBitmap = _bitmap_first(glBitmap)


def _fragments(ctx, xs: np.ndarray, ys: np.ndarray, rgba: np.ndarray, z: float) -> None:
    """Write fragments at window pixels (xs, ys) of colours rgba (N, 4) uint8 at depth z,
    through the scissor and depth tests (the queued triangles drawn first)."""
    x_lo, y_lo, x_hi, y_hi = _box(ctx)
    keep = (xs >= x_lo) & (xs < x_hi) & (ys >= y_lo) & (ys < y_hi)
    xs, ys, rgba = xs[keep], ys[keep], rgba[keep]
    if not xs.size:
        return
    ctx.flush()
    zz = np.float32(min(max(z, 0.0), 1.0))
    if ctx.is_enabled(C.GL_DEPTH_TEST):
        d = ctx.depth[ys, xs]
        passes = _DEPTH_TESTS[ctx.depth_func](np.full_like(d, zz), d)
        xs, ys, rgba = xs[passes], ys[passes], rgba[passes]
        if ctx.depth_mask:
            ctx.depth[ys, xs] = zz
    ctx.color[ys, xs] = rgba


def _iround(v: float) -> int:
    """Mesa's IROUND: to the nearest whole number, halves away from zero."""
    return int(math.floor(v + 0.5)) if v >= 0 else -int(math.floor(-v + 0.5))


def _zoomed(origin: float, zoom: float, n: int, limit: int) -> tuple[np.ndarray, np.ndarray]:
    """(window pixels, source indices) along one axis: pixel i of n covers the window from
    origin + zoom i to origin + zoom (i + 1) (GL 2.1 §3.6.5); a window pixel takes it when
    its centre is inside, within [0, limit)."""
    a, b = origin, origin + zoom * n
    lo, hi = min(a, b), max(a, b)
    first = max(int(math.ceil(lo - 0.5)), 0)
    last = min(int(math.ceil(hi - 0.5)), limit)  # centres k + 0.5 in [lo, hi)
    k = np.arange(first, max(last, first))
    i = np.floor((k + 0.5 - origin) / zoom).astype(np.int64)
    ok = (i >= 0) & (i < n)
    return k[ok], i[ok]


def _rectangle(ctx, pos: RasterPos, src: np.ndarray) -> None:
    """Draw pixels src (h, w, 4) uint8, bottom row first, at raster position pos, zoomed by
    glPixelZoom (glDrawPixels, glCopyPixels); Mesa rounds the position to whole pixels first
    (IROUND), measured."""
    h, w = src.shape[:2]
    zx, zy = ctx.other.get("pixel zoom", (1.0, 1.0))
    if not (zx and zy and math.isfinite(zx) and math.isfinite(zy)):
        return
    cols, si = _zoomed(float(_iround(pos.x)), zx, w, ctx.width)
    rows, sj = _zoomed(float(_iround(pos.y)), zy, h, ctx.height)
    if not cols.size or not rows.size:
        return
    yy, xx = np.meshgrid(rows, cols, indexing="ij")
    jj, ii = np.meshgrid(sj, si, indexing="ij")
    _fragments(ctx, xx.reshape(-1), yy.reshape(-1), src[jj, ii].reshape(-1, 4), pos.z)


@command
def glCopyPixels(ctx, x, y, width, height, type):
    """Copy a rectangle of the framebuffer's colours to the raster position, zoomed by
    glPixelZoom, through the scissor and depth tests (GL 2.1 §4.3.3); pixels outside the
    framebuffer read as undefined in GL, here as black."""
    from phong.gl.api.command import _bad_enum, warn_once

    w, h = int(width), int(height)
    if w < 0 or h < 0:
        return ctx.error(C.GL_INVALID_VALUE, "glCopyPixels", f"size {w}x{h}: negative")
    kind = int(type)
    if kind in (int(C.GL_DEPTH), int(C.GL_STENCIL)):
        return warn_once(ctx, "glCopyPixels", f"{C.name_of(type)} copies are not drawn by "
                         "phong.gl (GL_COLOR ones are)")
    if kind != int(C.GL_COLOR):
        return _bad_enum(ctx, "glCopyPixels", "type", type)
    pos = raster(ctx)
    if not pos.valid or not w or not h:
        return None
    ctx.flush()
    x0, y0 = int(x), int(y)
    src = np.zeros((h, w, 4), np.uint8)
    i0, i1 = max(-x0, 0), min(ctx.width - x0, w)
    j0, j1 = max(-y0, 0), min(ctx.height - y0, h)
    if i1 > i0 and j1 > j0:
        src[j0:j1, i0:i1] = ctx.color[y0 + j0:y0 + j1, x0 + i0:x0 + i1]
    _rectangle(ctx, pos, src)


@command
def glPixelZoom(ctx, xfactor, yfactor):
    """The zoom of glDrawPixels (GL 2.1 §3.6.5)."""
    ctx.other["pixel zoom"] = (float(xfactor), float(yfactor))


@command
def glDrawPixels(ctx, width, height, format, type, pixels):
    """Draw a rectangle of pixels at the raster position, zoomed by glPixelZoom, through the
    scissor and depth tests (GL 2.1 §3.6.4-§3.6.5; colour formats; unpacked as
    glTexImage2D's, `textures.unpack`)."""
    from phong.gl.api.command import _bad_enum
    from phong.gl.api.textures import FORMATS, PIXEL_TYPES, unpack

    w, h = int(width), int(height)
    if w < 0 or h < 0:
        return ctx.error(C.GL_INVALID_VALUE, "glDrawPixels", f"size {w}x{h}: negative")
    if int(format) not in FORMATS:
        if int(format) in (int(C.GL_DEPTH_COMPONENT), int(C.GL_STENCIL_INDEX),
                           int(C.GL_COLOR_INDEX)):
            from phong.gl.api.command import warn_once

            return warn_once(ctx, "glDrawPixels", f"{C.name_of(format)} pixels are not drawn "
                             "by phong.gl (colour formats are)")
        return _bad_enum(ctx, "glDrawPixels", "format", format)
    if int(type) not in PIXEL_TYPES:
        return _bad_enum(ctx, "glDrawPixels", "type", type)
    pos = raster(ctx)
    if not pos.valid or not w or not h:
        return None
    rgba = unpack(ctx, "glDrawPixels", w, h, int(format), int(type), pixels)
    if rgba is None:
        return None
    _rectangle(ctx, pos, np.rint(np.clip(np.nan_to_num(rgba), 0.0, 1.0) * 255.0).astype(
        np.uint8))
