"""The targets a frame is drawn into, and the tile loop of each: one back end for every
front end.

`draw_tiles(target, ...)` runs the loop of the target's class, parallel over screen tiles
(each tile owns its pixels, so threads never write the same pixel). Per tile: the target's
depth is loaded, the tile's bin rasterized (`rasterize_tile` gives the `TileVisibility`),
and every visible sample shaded once (`shade_sample`) and stored:

    ResolveTarget      phong.render: s x s samples box-filtered into float pixels
    FramebufferTarget  phong.gl: a persistent RGBA8 + 24-bit depth framebuffer
    VisibilityTarget   phong.raster.rasterize: the visible face and its barycentrics
    DepthTarget        shadow maps: the nearest depth only

Each loop is run on every thread at once (`phong._jit.run_parallel`), each thread taking
the next tile that none has claimed, and allocates the tile's buffers inside it, where
their shape is known. Points and
lines, when they come, rasterize into the same `TileVisibility` and reach the same targets.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from phong._jit import claim, kernel, per_thread, run_parallel
from phong._kernels.bin import TILE, tile_rect
from phong._kernels.depth_raster import rasterize_depth_tile
from phong._kernels.fragment import shade_sample
from phong._kernels.interpolate import interpolation_weights
from phong._kernels.rasterize import TileVisibility, rasterize_tile
from phong._kernels.surface_maps import tile_texels


class TileBuffers(NamedTuple):
    """A thread's tile buffers, allocated once per draw and reused tile after tile: the tile
    loops allocate nothing, so that they run uncounted (``kernel(counted=False)``: compiled
    counted, reference counting per sample made the Gouraud sphere's tile loop 1.8x slower on
    one thread, measured).

    zbuf : (TILE, TILE) float32 depth; tri, bw : the tile's `TileVisibility`
    texels : (TILE, TILE, 4) float32 and quads : (TILE // 2 + 1, 3) float64, `tile_texels`'
    """

    zbuf: np.ndarray
    tri: np.ndarray
    bw: np.ndarray
    texels: np.ndarray
    quads: np.ndarray


def tile_buffers() -> TileBuffers:
    """Every thread's `TileBuffers`, stacked (a row per thread: `phong._jit.per_thread`)."""
    return TileBuffers(per_thread((TILE, TILE), np.float32), per_thread((TILE, TILE), np.int32),
                       per_thread((TILE, TILE, 2), np.float32),
                       per_thread((TILE, TILE, 4), np.float32),
                       per_thread((TILE // 2 + 1, 3), np.float64))


@kernel(inline=True)
def _clear(buf, z):
    """The tile's depth to z, its samples to none covered."""
    for ly in range(TILE):
        for lx in range(TILE):
            buf.zbuf[ly, lx] = z
            buf.tri[ly, lx] = -1


class ResolveTarget(NamedTuple):
    """phong.render's image, top row first.

    rgb : (H, W, 3) float32, the mean of each pixel's s x s samples
    depth : (H, W) float32, the nearest sample's window depth (1.0 where none is covered)
    coverage : (H, W) float32, the fraction of the pixel's samples a triangle covers, or
        (0, 0) when not wanted (the render pass `mask`; not allocating it saves its page faults)
    samples : int, s, samples per pixel along each axis (an ordered grid)
    background : (3,) float32, the colour of uncovered samples
    """

    rgb: np.ndarray
    depth: np.ndarray
    coverage: np.ndarray
    samples: int
    background: np.ndarray


class FramebufferTarget(NamedTuple):
    """phong.gl's framebuffer, bottom row first (GL's window coordinates), kept between draws.

    color : (H, W, 4) uint8 RGBA; depth : (H, W) float32 in [0, 1], 24-bit values
    """

    color: np.ndarray
    depth: np.ndarray


class VisibilityTarget(NamedTuple):
    """The visibility buffer at sample resolution, top row first (phong.raster.rasterize).

    face_id : (H, W) int32 original face, -1 where empty; depth : (H, W) float32
    bary : (H, W, 3) float32 perspective-correct barycentrics of the original face
    """

    face_id: np.ndarray
    depth: np.ndarray
    bary: np.ndarray


class DepthTarget(NamedTuple):
    """A shadow map, bottom row first (window coordinates) (`phong.raster.shadows`).

    depth : (H, W) float32, the nearest fragment's window depth z in [0, 1], +inf where
        nothing is drawn; the raster draws into it in place
    drawn : (tiles,) uint8, per tile 1 where `depth` may hold drawn texels, 0 where it is
        all +inf; read and updated, so that a map kept from frame to frame writes a tile
        that stays empty only once
    """

    depth: np.ndarray
    drawn: np.ndarray


@kernel(inline=True)
def _unorm8(c):
    c = min(max(c, 0.0), 1.0)
    return np.uint8(np.rint(np.float32(c) * np.float32(255.0)))  # nearest, ties to even


# --------------------------------------------------------------------------- ResolveTarget
@kernel(inline=True)
def _resolve_tile(rgb, depth, coverage, s, bg, x0, y0, x1, y1, zbuf, tri, bw, setup, inputs,
                  maps, texels, env, two_side, clamp):
    """Shade a rasterized tile's samples and average each pixel's s x s of them."""
    height = rgb.shape[0]
    keep_coverage = coverage.shape[0] > 0
    inv_n = 1.0 / (s * s)
    for py in range(y0 // s, y1 // s):
        for px in range(x0 // s, x1 // s):
            r = 0.0
            g = 0.0
            b = 0.0
            dmin = np.float32(1.0)
            covered = 0
            for sy in range(py * s - y0, py * s - y0 + s):
                for sx in range(px * s - x0, px * s - x0 + s):
                    t = tri[sy, sx]
                    if t < 0:
                        r += bg[0]
                        g += bg[1]
                        b += bg[2]
                        continue
                    c = shade_sample(inputs, maps, texels, sy, sx, env, setup, two_side, clamp,
                                     t, bw[sy, sx, 0], bw[sy, sx, 1])
                    r += c[0]
                    g += c[1]
                    b += c[2]
                    dmin = min(dmin, zbuf[sy, sx])
                    covered += 1
            row = height - 1 - py
            rgb[row, px, 0] = r * inv_n
            rgb[row, px, 1] = g * inv_n
            rgb[row, px, 2] = b * inv_n
            depth[row, px] = dmin
            if keep_coverage:
                coverage[row, px] = covered * inv_n


@kernel(inline=True)
def _resolve_tiles(target, tile_lo, tile_hi, setup, bins, state, inputs, maps, env,
                   two_side, work, buf):
    rgb, depth, coverage, s, bg = target
    height = rgb.shape[0]
    per = tiles_per_claim(bins, tile_lo, tile_hi)
    while True:
        first = tile_lo + claim(work) * per
        if first >= tile_hi:
            break
        for tile in range(first, min(tile_hi, first + per)):
            x0, y0, x1, y1 = tile_rect(bins, tile)
            if bins.start[tile] == bins.start[tile + 1]:  # nothing binned: background only
                for py in range(y0 // s, y1 // s):
                    row = height - 1 - py
                    for px in range(x0 // s, x1 // s):
                        rgb[row, px, 0] = bg[0]
                        rgb[row, px, 1] = bg[1]
                        rgb[row, px, 2] = bg[2]
                        depth[row, px] = 1.0
                        if coverage.shape[0] > 0:
                            coverage[row, px] = 0.0
                continue
            _clear(buf, np.float32(1.0))  # a render starts cleared
            rasterize_tile(setup, bins, tile, x0, y0, x1, y1, state, buf.zbuf,
                           TileVisibility(buf.tri, buf.bw), maps)
            texels = tile_texels(maps, setup, buf.tri, buf.bw, x0, y0, x1, y1, two_side,
                                 buf.texels, buf.quads)
            _resolve_tile(rgb, depth, coverage, s, bg, x0, y0, x1, y1, buf.zbuf, buf.tri, buf.bw,
                          setup, inputs, maps, texels, env, two_side, state.clamp)


@kernel(inline=True)
def tiles_per_claim(bins, tile_lo, tile_hi):
    """How many consecutive tiles a thread takes at a time: a row of tiles, or fewer where
    the frame has few rows (about 16 claims a draw, so that threads finish together).
    Consecutive tiles, because two threads drawing neighbouring tiles write the same cache
    lines of the image (a 64-sample row of float RGB is 12 cache lines but for an image
    that is 64-byte aligned): tile by tile, 1.4x slower, measured."""
    return max(1, min(bins.tiles_x, (tile_hi - tile_lo + 15) // 16))


@kernel(counted=False)
def _resolve_one_sided(target, tile_lo, tile_hi, setup, bins, state, inputs, maps, env, buf,
                      work):
    _resolve_tiles(target, tile_lo, tile_hi, setup, bins, state, inputs, maps, env, False, work,
                   buf)


@kernel(counted=False)
def _resolve_two_sided(target, tile_lo, tile_hi, setup, bins, state, inputs, maps, env, buf,
                      work):
    _resolve_tiles(target, tile_lo, tile_hi, setup, bins, state, inputs, maps, env, True, work,
                   buf)


# --------------------------------------------------------------------------- FramebufferTarget
@kernel(inline=True)
def _store_tile(fb_color, fb_depth, x0, y0, x1, y1, zbuf, tri, bw, setup, inputs, maps,
                texels, env, depth_write, two_side):
    """Write a rasterized tile's passing fragments: depth (where the mask allows), RGBA8."""
    for sy in range(y0, y1):
        for sx in range(x0, x1):
            t = tri[sy - y0, sx - x0]
            if t < 0:
                continue
            if depth_write:
                fb_depth[sy, sx] = zbuf[sy - y0, sx - x0]
            # GL clamps: colours are clamped per vertex and in the colour sum
            c = shade_sample(inputs, maps, texels, sy - y0, sx - x0, env, setup, two_side,
                             True, t, bw[sy - y0, sx - x0, 0], bw[sy - y0, sx - x0, 1])
            fb_color[sy, sx, 0] = _unorm8(c[0])
            fb_color[sy, sx, 1] = _unorm8(c[1])
            fb_color[sy, sx, 2] = _unorm8(c[2])
            fb_color[sy, sx, 3] = _unorm8(c[3])


@kernel(inline=True)
def _framebuffer_tiles(target, tile_lo, tile_hi, setup, bins, state, inputs, maps, env,
                       two_side, work, buf):
    fb_color, fb_depth = target
    per = tiles_per_claim(bins, tile_lo, tile_hi)
    while True:
        first = tile_lo + claim(work) * per
        if first >= tile_hi:
            break
        for tile in range(first, min(tile_hi, first + per)):
            x0, y0, x1, y1 = tile_rect(bins, tile)
            if bins.start[tile] == bins.start[tile + 1]:
                continue
            _clear(buf, np.float32(1.0))
            for sy in range(y0, y1):  # fragments are tested against the framebuffer's depth
                for sx in range(x0, x1):
                    buf.zbuf[sy - y0, sx - x0] = fb_depth[sy, sx]
            rasterize_tile(setup, bins, tile, x0, y0, x1, y1, state, buf.zbuf,
                           TileVisibility(buf.tri, buf.bw), maps)
            texels = tile_texels(maps, setup, buf.tri, buf.bw, x0, y0, x1, y1, two_side,
                                 buf.texels, buf.quads)
            _store_tile(fb_color, fb_depth, x0, y0, x1, y1, buf.zbuf, buf.tri, buf.bw, setup,
                        inputs, maps, texels, env, state.depth_write, two_side)


@kernel(counted=False)
def _framebuffer_one_sided(target, tile_lo, tile_hi, setup, bins, state, inputs, maps, env, buf,
                          work):
    _framebuffer_tiles(target, tile_lo, tile_hi, setup, bins, state, inputs, maps, env, False,
                       work, buf)


@kernel(counted=False)
def _framebuffer_two_sided(target, tile_lo, tile_hi, setup, bins, state, inputs, maps, env, buf,
                          work):
    _framebuffer_tiles(target, tile_lo, tile_hi, setup, bins, state, inputs, maps, env, True,
                       work, buf)


# --------------------------------------------------------------------------- VisibilityTarget
@kernel(counted=False)
def _visibility_tiles(target, tile_lo, tile_hi, setup, bins, state, inputs, maps, env, buf,
                      work):
    face_id, depth, bary = target
    zbuf, tri, bw = buf.zbuf, buf.tri, buf.bw
    hs = face_id.shape[0]
    per = tiles_per_claim(bins, tile_lo, tile_hi)
    while True:
        first = tile_lo + claim(work) * per
        if first >= tile_hi:
            break
        for tile in range(first, min(tile_hi, first + per)):
            x0, y0, x1, y1 = tile_rect(bins, tile)
            _clear(buf, np.float32(1.0))
            rasterize_tile(setup, bins, tile, x0, y0, x1, y1, state, zbuf, TileVisibility(tri, bw),
                           maps)
            for sy in range(y0, y1):
                row = hs - 1 - sy
                for sx in range(x0, x1):
                    t = tri[sy - y0, sx - x0]
                    depth[row, sx] = zbuf[sy - y0, sx - x0]
                    if t < 0:
                        face_id[row, sx] = -1
                        continue
                    face_id[row, sx] = setup.face[t]
                    o0, o1, o2 = interpolation_weights(setup, t, bw[sy - y0, sx - x0, 0],
                                                       bw[sy - y0, sx - x0, 1])
                    bary[row, sx, 0] = o0
                    bary[row, sx, 1] = o1
                    bary[row, sx, 2] = o2


# --------------------------------------------------------------------------- DepthTarget
@kernel(inline=True)
def _fill(view, value):
    for ly in range(view.shape[0]):
        for lx in range(view.shape[1]):
            view[ly, lx] = value


@kernel(counted=False)
def _depth_tiles(target, tile_lo, tile_hi, setup, bins, state, inputs, maps, env, buf,
                 work):
    """Each tile drawn in place, in the map's own texels: emptied to +inf where it held
    depth, then rasterized (GL_LESS), with no tile buffer, copy or conversion after (a
    buffer only for alpha-mapped materials)."""
    depth = target.depth
    drawn = target.drawn
    inf = np.float32(np.inf)
    # as `rasterize_tile`: a polygon offset can take depth out of [0, 1], which is clamped
    clamp = state.offset_factor != 0.0 or state.offset_units != 0.0
    per = tiles_per_claim(bins, tile_lo, tile_hi)
    while True:
        first = tile_lo + claim(work) * per
        if first >= tile_hi:
            break
        for tile in range(first, min(tile_hi, first + per)):
            x0, y0, x1, y1 = tile_rect(bins, tile)
            view = depth[y0:y1, x0:x1]
            if drawn[tile] != 0:  # what the last frame drew goes
                _fill(view, inf)
            covered = False
            if bins.start[tile] < bins.start[tile + 1]:
                if maps is None:  # no alpha maps (compiled apart): depth only
                    covered = rasterize_depth_tile(setup, bins, tile, x0, y0, x1, y1, view, clamp)
                else:
                    _clear(buf, inf)
                    rasterize_tile(setup, bins, tile, x0, y0, x1, y1, state, buf.zbuf,
                                   TileVisibility(buf.tri, buf.bw), maps)
                    for ly in range(y1 - y0):
                        for lx in range(x1 - x0):
                            view[ly, lx] = buf.zbuf[ly, lx]
                            covered = covered or buf.tri[ly, lx] >= 0
            drawn[tile] = 1 if covered else 0


# one tile loop per target, compiled apart for one- and two-sided faces, so that the per-sample
# code of one-sided lighting indexes one side (a tenth faster on Gouraud shading, measured)
_TILE_LOOPS = {
    (ResolveTarget, False): _resolve_one_sided,
    (ResolveTarget, True): _resolve_two_sided,
    (FramebufferTarget, False): _framebuffer_one_sided,
    (FramebufferTarget, True): _framebuffer_two_sided,
    (VisibilityTarget, False): _visibility_tiles,
    (VisibilityTarget, True): _visibility_tiles,
    (DepthTarget, False): _depth_tiles,
    (DepthTarget, True): _depth_tiles,
}


def draw_tiles(target, tile_lo, tile_hi, setup, bins, state, inputs, maps=None,
               env=None) -> None:
    """Draw tiles tile_lo .. tile_hi - 1 into `target`, by the tile loop of its class.

    setup : `SetupTriangles`; bins : `TileBins`; state : `RasterState`
    inputs : the shading model's fragment inputs (`phong._kernels.fragment`); None for a
        `VisibilityTarget` or a `DepthTarget`, which shade nothing
    maps : the frame's `SurfaceMaps` (`phong._kernels.surface_maps`), or None
    env : the frame's `EnvironmentLighting` (`phong._kernels.reflection`), or None
    """
    claims = -(-(tile_hi - tile_lo) // tiles_per_claim(bins, tile_lo, tile_hi))
    run_parallel(_TILE_LOOPS[type(target), bool(state.two_side)], claims, target, tile_lo,
                 tile_hi, setup, bins, state, inputs, maps, env, rows=tile_buffers())
