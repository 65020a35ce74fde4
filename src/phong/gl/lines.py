"""Points and line segments (GL 2.1 §3.3-3.4) as llvmpipe rasterizes them: each one a
rectangle or parallelogram in window space, drawn as two triangles by the raster pipeline,
whose fill rule is llvmpipe's.

- **Segments** (`segments`): GL_LINES pairs vertices, GL_LINE_STRIP joins neighbours,
  GL_LINE_LOOP closes the strip; a segment's provoking vertex (GL_FLAT) is its second, the
  closing one's vertex 0 (table 2.12). Segments are clipped to the view volume in clip
  space (`clip_segments`, GL 2.1 §2.12: the clipped end's attributes interpolated).
- **Lines** (`line_quads`): the diamond-exit rule of §3.4.1 as lp_setup_line.c decides
  it for each end (whether the end pixel is drawn), then the segment widened along the minor
  axis by the width rounded to a whole number of pixels (§3.4.2, non-antialiased wide lines:
  for an x-major line, columns of w fragments), its ends moved along the line by at most half
  a pixel where the diamond rule asks. Attributes vary along the major axis only ("the
  preferred wide-lines formula"), perspective-correct: each corner carries the line's values
  at its own place on the line.
- **Points** (`point_quads`): §3.3.1's non-antialiased squares: size w = the size rounded
  (half down, at least 1); odd sizes centre on the pixel holding the point, even ones on the
  nearest pixel corner; one colour and depth.

Window y is GL's (rows from the bottom); llvmpipe's rules are stated for its top-down rows
(st/mesa flips a window-system buffer's y), so the decisions are taken in y' = H - y.
Clipping to the viewport and scissor is the raster's (it draws no sample outside them).
"""

from __future__ import annotations

import numpy as np

from phong.gl import constants as C
from phong.raster.state import DEPTH_BITS_24, OFFSET_R_STEPS

LINE_MODES = (int(C.GL_LINES), int(C.GL_LINE_STRIP), int(C.GL_LINE_LOOP))
MAX_WIDTH = 255.0  # llvmpipe's GL_ALIASED_LINE_WIDTH_RANGE and point size range: 1..255
FIXED = 256  # llvmpipe's sub-pixel grid (FIXED_ORDER 8), the raster's too


def segments(mode: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(pairs (S, 2) int32, provoking (S,) int32) of n vertices drawn as `mode`; an
    incomplete last pair of GL_LINES and a strip or loop of one vertex draw nothing."""
    i = np.arange(n, dtype=np.int32)
    if mode == int(C.GL_LINES):
        pairs = i[:n // 2 * 2].reshape(-1, 2)
        return pairs, pairs[:, 1].copy()
    if n < 2:
        return np.zeros((0, 2), np.int32), np.zeros(0, np.int32)
    pairs = np.stack([i[:-1], i[1:]], axis=1)
    if mode == int(C.GL_LINE_LOOP):
        pairs = np.concatenate([pairs, np.array([[n - 1, 0]], np.int32)])
    return pairs, pairs[:, 1].copy()


def clip_segments(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(t0, t1, kept) of segments from clip coordinates a to b (S, 4): the part of each
    inside -w <= x, y, z <= w is a + t (b - a) for t in [t0, t1] (Liang-Barsky)."""
    t0 = np.zeros(a.shape[0])
    t1 = np.ones(a.shape[0])
    kept = np.ones(a.shape[0], dtype=bool)
    with np.errstate(divide="ignore", invalid="ignore"):
        for axis in range(3):
            for sign in (1.0, -1.0):
                da = a[:, 3] + sign * a[:, axis]
                db = b[:, 3] + sign * b[:, axis]
                kept &= ~((da < 0) & (db < 0))
                t = da / (da - db)
                t0 = np.where((da < 0) & (db >= 0), np.maximum(t0, t), t0)
                t1 = np.where((db < 0) & (da >= 0), np.minimum(t1, t), t1)
    kept &= (t0 <= t1) & np.isfinite(t0) & np.isfinite(t1)
    kept &= np.isfinite(a).all(axis=1) & np.isfinite(b).all(axis=1)
    return t0, t1, kept


def window(clip: np.ndarray, viewport, height: int) -> tuple[np.ndarray, np.ndarray]:
    """(x, y') window coordinates of clip coordinates (S, 4), y' = H - y (llvmpipe's rows),
    in float32 as llvmpipe's set-up sees them."""
    vx, vy, vw, vh = viewport
    with np.errstate(all="ignore"):  # a point at w = 0 or beyond float32: dropped by callers
        iw = 1.0 / clip[:, 3]
        x = (clip[:, 0] * iw + 1.0) * 0.5 * vw + vx
        y = (clip[:, 1] * iw + 1.0) * 0.5 * vh + vy
        return x.astype(np.float32), (height - y).astype(np.float32)


def _snap(v) -> np.ndarray:
    """util_iround(FIXED_ONE * v): to the sub-pixel grid, halves to even (lrintf)."""
    return np.rint(np.asarray(v, np.float32) * np.float32(FIXED)).astype(np.int64)


def _positive(v) -> np.ndarray:
    return v >= 0


def _frac(v):
    return v - np.floor(v)


def line_corners(x1, y1, x2, y2, width: float) -> tuple[np.ndarray, ...]:
    """(X, Y) (S, 4) int64 corners on the sub-pixel grid (y' rows, samples at whole
    numbers), s (S, 4) and swap (S,) of segments (x1, y1)-(x2, y2) in float32 window
    coordinates (y' rows): corners 0 and 3 are at end 2 where swap, else at end 1 (the right
    end of an x-major segment, the upper of a y-major one); s is where each corner sits
    along the segment from that end (0) to the other (1).

    lp_setup_line.c's non-rectangular lines: each end's diamond-exit decision against what
    the parallelogram would draw there, the end moved along the line where they differ; the
    width rounded to whole pixels (util_iround, at least 1); llvmpipe's top-left branch of
    its end tests (its bottom-edge branch moves ends that Mesa 22.3's OSMesa draws unmoved,
    measured: tests/test_gl_lines.py)."""
    f32 = np.float32
    x1, y1, x2, y2 = (np.asarray(v, f32) for v in (x1, y1, x2, y2))
    half = f32(0.5)
    dx, dy = x1 - x2, y1 - y2
    x1d, y1d = x1 - np.floor(x1) - half, y1 - np.floor(y1) - half
    x2d, y2d = x2 - np.floor(x2) - half, y2 - np.floor(y2) - half
    fw = int(max(1, np.rint(f32(min(max(1.0, width), MAX_WIDTH))))) * FIXED
    xmajor = np.abs(dx) >= np.abs(dy)
    with np.errstate(divide="ignore", invalid="ignore"):
        dydx, dxdy = dy / dx, dx / dy
    # the other axis's slope is inf or nan where it is not used: zero keeps it finite
    dydx = np.where(xmajor, dydx, 0).astype(f32)
    dxdy = np.where(xmajor, 0, dxdy).astype(f32)
    n = x1.shape[0]
    xo, yo, xoe, yoe = (np.zeros(n, f32) for _ in range(4))
    swap = np.zeros(n, dtype=bool)

    # x-major
    y2dx = np.where((y2d == -half) & (dy < 0), half, y2d)
    start = np.where(np.abs(x1d) + np.abs(y1d) < half, True,
                     np.where(_positive(x1d) == _positive(-dx), False,
                              np.where(_positive(-y1d) != _positive(dy), True,
                                       _between(_frac(y1) + x1d * dydx, False))))
    end = np.where(np.abs(x2d) + np.abs(y2dx) < half, False,
                   np.where(_positive(x2d) != _positive(-dx), False,
                            np.where(_positive(-y2dx) == _positive(dy), True,
                                     _between(_frac(y2) + x2d * dydx, False))))
    left = dx < 0  # end 1 is the left one: the ends swap
    will_start = np.where(left, x1d <= 0, x1d > 0)
    will_end = np.where(left, x2d > 0, x2d <= 0)
    fix_start, fix_end = will_start != start, will_end != end
    off_start = np.where(left, -x1d - half, -x1d + half)
    off_end = np.where(left, -x2d - half, -x2d + half)
    m = xmajor
    # offsets of the (possibly swapped) first and second corners' end
    xo = np.where(m & fix_start & ~left, off_start, xo)
    xoe = np.where(m & fix_end & ~left, off_end, xoe)
    xoe = np.where(m & fix_start & left, off_start, xoe)
    xo = np.where(m & fix_end & left, off_end, xo)
    yo = np.where(m, xo * dydx, yo)
    yoe = np.where(m, xoe * dydx, yoe)
    swap |= m & left

    # y-major
    x2dy = np.where((x2d == -half) & (dx < 0), half, x2d)
    start = np.where(np.abs(x1d) + np.abs(y1d) < half, True,
                     np.where(_positive(-y1d) == _positive(dy), False,
                              np.where(_positive(x1d) != _positive(-dx), True,
                                       _between(_frac(x1) + y1d * dxdy, False))))
    end = np.where(np.abs(x2dy) + np.abs(y2d) < half, False,
                   np.where(_positive(-y2d) != _positive(dy), False,
                            np.where(_positive(x2dy) == _positive(-dx), True,
                                     _between(_frac(x2) + y2d * dxdy, True))))
    up = dy > 0  # end 1 is the lower one in y' rows: the ends swap
    will_start = np.where(up, y1d > 0, y1d <= 0)
    will_end = np.where(up, y2d <= 0, y2d > 0)
    fix_start, fix_end = will_start != start, will_end != end
    off_start = np.where(up, -y1d + half, -y1d - half)
    off_end = np.where(up, -y2d + half, -y2d - half)
    m = ~xmajor
    yo = np.where(m & fix_start & ~up, off_start, yo)
    yoe = np.where(m & fix_end & ~up, off_end, yoe)
    yoe = np.where(m & fix_start & up, off_start, yoe)
    yo = np.where(m & fix_end & up, off_end, yo)
    xo = np.where(m, yo * dxdy, xo)
    xoe = np.where(m, yoe * dxdy, xoe)
    swap |= m & up

    # the corners' ends: v1 (first) and v2 (second) after the swap
    ax, ay = np.where(swap, x2, x1), np.where(swap, y2, y1)
    bx, by = np.where(swap, x1, x2), np.where(swap, y1, y2)
    cax, cay = ax + xo, ay + yo  # float32, as lp_setup_line adds them
    cbx, cby = bx + xoe, by + yoe
    sax, say, sbx, sby = (_snap(v - half) for v in (cax, cay, cbx, cby))
    hw = fw // 2
    mx = xmajor[:, None]
    X = np.where(mx, np.stack([sax, sbx, sbx, sax], 1),
                 np.stack([sax - hw, sbx - hw, sbx + hw, sax + hw], 1))
    Y = np.where(mx, np.stack([say - hw, sby - hw, sby + hw, say + hw], 1),
                 np.stack([say, sby, sby, say], 1))
    # where each corner's end sits along the segment from its first corner's end (a) to its
    # second's (b): llvmpipe's order, the same whichever way the segment was given, so that
    # a segment drawn twice (an edge shared by two polygons) gets the same depths twice
    with np.errstate(divide="ignore", invalid="ignore"):
        sa = np.where(xmajor, (cax - ax) / (bx - ax), (cay - ay) / (by - ay))
        sb = np.where(xmajor, (cbx - ax) / (bx - ax), (cby - ay) / (by - ay))
    s = np.stack([sa, sb, sb, sa], axis=1).astype(np.float64)
    return X, Y, s, swap


def stippled(x1, y1, x2, y2, reset: np.ndarray, stipple: tuple[int, int]
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(segment, s0, s1) of each "on" run of glLineStipple's pattern along segments in
    window coordinates, as Mesa's draw module cuts them (draw_pipe_stipple.c): a segment's
    length is max(|dx|, |dy|) pixels; pixel i of it is on where bit ((counter + i) / factor)
    mod 16 of the pattern is set, counter the length drawn since the last reset (a
    primitive's first segment, each segment of GL_LINES), counted in whole pixels; a run is
    the part [s0, s1] of its segment (fractions of its length), drawn as a line of its own."""
    factor, pattern = stipple
    f32 = np.float32
    length = np.maximum(np.abs(x2 - x1), np.abs(y2 - y1)).astype(f32)
    length = np.where(np.isfinite(length), length, f32(0))
    n = np.ceil(length).astype(np.int64)
    # the counter advances by each segment's whole pixels, ceil(length): measured on
    # Mesa 22.3 (a strip's second segment continues the pattern at ceil(first length))
    group = np.cumsum(reset.astype(np.int64))
    total = np.cumsum(n)
    first = np.flatnonzero(np.r_[True, group[1:] != group[:-1]])
    before = np.repeat(total[first] - n[first], np.diff(np.r_[first, group.size]))
    counter = total - n - before  # the pixels drawn before it since the last reset
    from phong.raster.request import SMALL_BYTES, require_memory

    require_memory(int(n.sum()) * 48, "line stipple", floor=SMALL_BYTES)
    seg = np.repeat(np.arange(n.size), n)
    i = np.arange(seg.size) - np.repeat(np.cumsum(n) - n, n)
    on = (pattern >> (((counter[seg] + i) // factor) & 15)) & 1 == 1
    last = i == n[seg] - 1
    starts = on & ((i == 0) | ~np.r_[False, on[:-1]])
    ends = on & (last | ~np.r_[on[1:], False])
    s_seg = seg[starts]
    length64 = length.astype(np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        s0 = i[starts] / length64[s_seg]
        s1 = np.where(last[ends], 1.0, (i[ends] + 1) / length64[seg[ends]])
    return s_seg, s0, np.minimum(s1, 1.0)


def _between(v, closed_low: bool):
    """0 < v < 1 (0 <= v < 1 with closed_low): the diamond's intersection test."""
    return ((v >= 0) if closed_low else (v > 0)) & (v < 1)


def point_corners(x, y, size: float) -> tuple[np.ndarray, np.ndarray]:
    """(X, Y) (P, 4) int64 corners on the sub-pixel grid (y' rows) of GL 2.1's
    non-antialiased points (lp_setup_point.c's legacy points): w pixels a side, w the size
    rounded half down and at least 1, on the pixel holding the point (odd w) or around the
    nearest pixel corner (even w). Corners sit on pixel boundaries, half a pixel from the
    samples, so the fill rule never decides."""
    sx, sy = _snap(x), _snap(y) - 1  # llvmpipe's bottom-edge adjustment (adj), measured
    size = min(max(float(size), 1.0), MAX_WIDTH)
    w = max(1, ((int(np.rint(np.float32(size) * FIXED)) + FIXED // 2 - 1) & ~(FIXED - 1))
            // FIXED)
    if w & 1:
        bx, by = (sx >> 8) - (w - 1) // 2, (sy >> 8) - (w - 1) // 2
    else:
        bx, by = ((sx + FIXED // 2) >> 8) - w // 2, ((sy + FIXED // 2) >> 8) - w // 2
    # pixel boundaries in sample units (samples at whole numbers): bx - 1/2 .. bx + w - 1/2
    x0, x1 = bx * FIXED - FIXED // 2, (bx + w) * FIXED - FIXED // 2
    y0, y1 = by * FIXED - FIXED // 2, (by + w) * FIXED - FIXED // 2
    return np.stack([x0, x1, x1, x0], 1), np.stack([y0, y0, y1, y1], 1)


def to_clip(X: np.ndarray, Y: np.ndarray, clip: np.ndarray, viewport, height: int,
            in_place: bool = False) -> np.ndarray:
    """Clip coordinates (..., 4) whose window position is the grid corner (X, Y') and whose
    z and w are `clip`'s (..., 4): the raster snaps them back to exactly (X, Y'). in_place:
    written into `clip` (the caller's own array)."""
    vx, vy, vw, vh = viewport
    xw = X / FIXED + 0.5
    yw = height - (Y / FIXED + 0.5)
    out = clip if in_place else clip.copy()
    out[..., 0] = ((xw - vx) / (0.5 * vw) - 1.0) * clip[..., 3]
    out[..., 1] = ((yw - vy) / (0.5 * vh) - 1.0) * clip[..., 3]
    return out


QUAD = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int32)
_CORNER_END = np.array([0, 1, 1, 0])  # the end (first, second) each corner of a line sits at


def quad_faces(count: int) -> np.ndarray:
    """(2 count, 3) int32: two triangles per quadrilateral of 4 consecutive vertices."""
    return (QUAD[None, :, :] + 4 * np.arange(count, dtype=np.int32)[:, None, None]).reshape(-1, 3)


def lines(clip: np.ndarray, colors: np.ndarray, uv: np.ndarray | None, pairs: np.ndarray,
          provoking: np.ndarray, *, width: float, flat: bool, viewport, height: int,
          side: np.ndarray | None = None, offset: np.ndarray | None = None,
          depth_range=(0.0, 1.0), stipple: tuple[int, int] | None = None,
          reset: np.ndarray | None = None) -> tuple | None:
    """Segments `pairs` (S, 2) of vertices (clip (n, 4), colours (n, 2, 8), uv (n, k) or
    None) as quads: (clip (4Q, 4), colours (4Q, 2, 8), faces (2Q, 3), provoking (2Q,), uv
    or None), `Context._queue`'s order, or None when nothing is left after clipping.
    side : (S,) 1 where a segment takes its vertices' back colours (the edges of back-facing
    polygons); lines themselves always take the front ones (GL 2.1 §2.14.1).
    offset : (S,) window-depth offsets (a polygon's, glPolygonOffset with
    GL_POLYGON_OFFSET_LINE) added to each segment's depth.
    stipple : glLineStipple's (factor, pattern) when GL_LINE_STIPPLE is on; reset : (S,)
        where the stipple counter starts again (`stippled`)."""
    a, b = clip[pairs[:, 0]], clip[pairs[:, 1]]
    t0, t1, kept = clip_segments(a, b)
    if not kept.any():
        return None
    sel = np.flatnonzero(kept)
    t0, t1 = t0[kept], t1[kept]
    a, b = a[kept], b[kept]
    ca = a + t0[:, None] * (b - a)
    cb = a + t1[:, None] * (b - a)
    # each segment's end attributes: the clipped ends' interpolate in clip space (GL 2.1
    # §2.12), the colours of the segment's side
    ss = np.zeros(sel.size, np.int64) if side is None else side[sel]
    va, vb = colors[pairs[sel, 0], ss], colors[pairs[sel, 1], ss]
    f32 = np.float32
    col_a = va + t0[:, None].astype(f32) * (vb - va)
    col_b = va + t1[:, None].astype(f32) * (vb - va)
    uv_a = uv_b = None
    if uv is not None:
        ua, ub = uv[pairs[sel, 0]], uv[pairs[sel, 1]]
        uv_a = ua + t0[:, None].astype(f32) * (ub - ua)
        uv_b = ua + t1[:, None].astype(f32) * (ub - ua)
    x1, y1 = window(ca, viewport, height)
    x2, y2 = window(cb, viewport, height)
    if stipple is not None:
        rs = np.ones(sel.size, bool) if reset is None else reset[sel]
        seg, s0, s1 = stippled(x1, y1, x2, y2, rs, stipple)
        # the on-runs as segments of their own: their ends in place (the screen fraction's
        # clip parameter), their attributes linear in screen space, as draw_pipe_stipple's
        # screen_interp makes them
        wa, wb = ca[seg, 3], cb[seg, 3]
        with np.errstate(divide="ignore", invalid="ignore"):
            u0 = np.nan_to_num(s0 * wa / (s0 * wa + (1.0 - s0) * wb))[:, None]
            u1 = np.nan_to_num(s1 * wa / (s1 * wa + (1.0 - s1) * wb))[:, None]
        pa, pb = ca[seg], cb[seg]
        ca, cb = pa + u0 * (pb - pa), pa + u1 * (pb - pa)
        qa, qb = col_a[seg], col_b[seg]
        col_a = qa + s0[:, None].astype(f32) * (qb - qa)
        col_b = qa + s1[:, None].astype(f32) * (qb - qa)
        if uv_a is not None and uv_b is not None:
            qa, qb = uv_a[seg], uv_b[seg]
            uv_a = qa + s0[:, None].astype(f32) * (qb - qa)
            uv_b = qa + s1[:, None].astype(f32) * (qb - qa)
        sel, ss = sel[seg], ss[seg]
        x1, y1 = window(ca, viewport, height)
        x2, y2 = window(cb, viewport, height)
    drawn = ((x1 != x2) | (y1 != y2)) & np.isfinite(x1) & np.isfinite(y1) & \
        np.isfinite(x2) & np.isfinite(y2)
    if not drawn.any():
        return None
    X, Y, s, swap = line_corners(x1[drawn], y1[drawn], x2[drawn], y2[drawn], width)
    sel, ss = sel[drawn], ss[drawn]
    ca, cb, col_a, col_b = ca[drawn], cb[drawn], col_a[drawn], col_b[drawn]
    # llvmpipe's order of the ends (`line_corners`' swap): end a is the first corner's
    w = swap[:, None]
    ca, cb = np.where(w, cb, ca), np.where(w, ca, cb)
    col_a, col_b = np.where(w, col_b, col_a), np.where(w, col_a, col_b)
    # the clip-space parameter of each corner's place on the segment (perspective): corners
    # 0 and 3 sit at the first end's place, 1 and 2 at the second's (`line_corners`' s), so
    # each value is made once per end and repeated
    wa, wb = ca[:, 3:4], cb[:, 3:4]
    ends = s[:, :2]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.nan_to_num(ends * wa / (ends * wa + (1.0 - ends) * wb))
    tt = t[..., None]
    corners = to_clip(X, Y, (ca[:, None, :] + tt * (cb - ca)[:, None, :])[:, _CORNER_END],
                      viewport, height, in_place=True)
    if offset is not None:
        _add_depth(corners, offset[sel], depth_range)
    q = corners.shape[0]
    if flat:
        col = np.repeat(colors[provoking[sel], ss][:, None, :], 4, axis=1)
    else:
        col = (col_a[:, None, :] + tt.astype(f32) * (col_b - col_a)[:, None, :])[:, _CORNER_END]
    # side 1 is never read: points and lines draw under a one-sided batch key (their side's
    # colours are chosen here), so only the front colours are written (zeros beside them:
    # fresh pages, as cheap as np.empty, and no stray values through the clip stage)
    lit = np.zeros((q * 4, 2, colors.shape[2]), np.float32)
    lit[:, 0] = col.reshape(-1, colors.shape[2])
    out_uv = None
    if uv is not None and uv_a is not None and uv_b is not None:
        ua, ub = uv_a[drawn], uv_b[drawn]
        ua, ub = np.where(w, ub, ua), np.where(w, ua, ub)
        out_uv = (ua[:, None, :] + tt.astype(f32) * (ub - ua)[:, None, :])[:, _CORNER_END]
        out_uv = np.ascontiguousarray(out_uv.reshape(-1, uv.shape[1]), dtype=np.float32)
    faces = quad_faces(q)
    return corners.reshape(-1, 4), lit, faces, faces[:, 0].copy(), out_uv


def points(clip: np.ndarray, colors: np.ndarray, uv: np.ndarray | None, index: np.ndarray, *,
           size: float, viewport, height: int, side: np.ndarray | None = None,
           colors_from: np.ndarray | None = None, offset: np.ndarray | None = None,
           depth_range=(0.0, 1.0)) -> tuple | None:
    """Vertices `index` (P,) drawn as points: `lines`' tuple of quads, None when every point
    is outside the view volume (a point is kept or dropped whole, GL 2.1 §2.12).
    colors_from : (P,) the vertex whose colours each point takes (a flat-shaded polygon's
    provoking vertex), default its own; side, offset : as `lines`'."""
    p = clip[index]
    with np.errstate(invalid="ignore"):
        inside = np.all(np.abs(p[:, :3]) <= p[:, 3:4], axis=1) & (p[:, 3] > 0) & \
            np.isfinite(p).all(axis=1)
    sel = np.flatnonzero(inside)
    x, y = window(p[sel], viewport, height)
    finite = np.isfinite(x) & np.isfinite(y)
    sel, x, y = sel[finite], x[finite], y[finite]
    if sel.size == 0:
        return None
    index, p = index[sel], p[sel]
    X, Y = point_corners(x, y, size)
    corners = to_clip(X, Y, np.repeat(p[:, None, :], 4, axis=1), viewport, height)
    if offset is not None:
        _add_depth(corners, offset[sel], depth_range)
    ss = np.zeros(index.shape[0], np.int64) if side is None else side[sel]
    source = index if colors_from is None else colors_from[sel]
    col = colors[source, ss]
    lit = np.zeros((index.shape[0] * 4, 2, colors.shape[2]), np.float32)  # front only
    lit[:, 0] = np.repeat(col, 4, axis=0)
    out_uv = None if uv is None else np.ascontiguousarray(np.repeat(uv[index], 4, axis=0))
    faces = quad_faces(index.shape[0])
    return corners.reshape(-1, 4), lit, faces, faces[:, 0].copy(), out_uv


def _add_depth(corners: np.ndarray, offset: np.ndarray, depth_range) -> None:
    """Add window-depth offsets (Q,) to quadrilaterals' corners (Q, 4, 4) in clip
    coordinates (window z = (z/w + 1)/2 (far - near) + near), the result clamped to the depth
    range (a hair inside, so that clipping keeps it): an infinite offset (Mesa's for a
    degenerate triangle, `face_offsets`) puts the edges at the near or far end."""
    near, far = float(depth_range[0]), float(depth_range[1])
    span = far - near
    if span == 0.0:
        return
    w = corners[..., 3]
    with np.errstate(invalid="ignore", over="ignore"):
        zw = (corners[..., 2] / w + 1.0) * 0.5 * span + near + offset[:, None]
        lo, hi = min(near, far), max(near, far)
        zw = np.clip(zw, lo + 1e-9 * (hi - lo), hi - 1e-9 * (hi - lo))
        corners[..., 2] = ((zw - near) / span * 2.0 - 1.0) * w


def front_facing(clip: np.ndarray, faces: np.ndarray, ccw: bool) -> np.ndarray:
    """(F,) bool: which triangles face the viewer (GL 2.1 §2.14.1), from the sign of the
    determinant of their clip coordinates' (x, y, w): the sign of their window area where
    every w > 0, and that of the clipped polygon otherwise."""
    a, b, c = (clip[faces[:, k]][:, [0, 1, 3]] for k in range(3))
    det = np.einsum("ij,ij->i", a, np.cross(b, c))
    return det > 0 if ccw else det < 0


def face_offsets(clip: np.ndarray, faces: np.ndarray, viewport, depth_range,
                 polygon_offset) -> np.ndarray:
    """(F,) glPolygonOffset's o = m·factor + r·units in window depth (GL 2.1 §3.5.5), m the
    triangle's largest window-space depth slope, r llvmpipe's (`phong.raster.state`), as
    Mesa's draw module offsets a polygon drawn as lines or points (draw_pipe_offset.c), in
    its float arithmetic: a degenerate triangle's slope is infinite or NaN; its edges go to
    the near or far end of the depth range (NaN depth is llvmpipe's 0, measured)."""
    vx, vy, vw, vh = viewport
    near, far = depth_range
    f32 = np.float32
    p = clip[faces]  # (F, 3, 4)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        iw = 1.0 / p[..., 3]
        x = ((p[..., 0] * iw + 1.0) * 0.5 * vw + vx).astype(f32)
        y = ((p[..., 1] * iw + 1.0) * 0.5 * vh + vy).astype(f32)
        z = ((p[..., 2] * iw + 1.0) * 0.5 * (far - near) + near).astype(f32)
        ex, ey, ez = x[:, 0] - x[:, 2], y[:, 0] - y[:, 2], z[:, 0] - z[:, 2]
        fx, fy, fz = x[:, 1] - x[:, 2], y[:, 1] - y[:, 2], z[:, 1] - z[:, 2]
        inv = f32(1.0) / (ex * fy - ey * fx)
        a = np.abs((ey * fz - ez * fy) * inv)
        b = np.abs((ez * fx - ex * fz) * inv)
        m = np.where(a > b, a, b).astype(np.float64)  # MAX2: NaN > b is false
        factor, units = polygon_offset
        o = m * float(factor) + float(units) * OFFSET_R_STEPS / DEPTH_BITS_24
    return np.where(np.isnan(o), -np.inf, o)
