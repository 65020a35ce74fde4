"""Drawing into a persistent framebuffer, as OpenGL does (phong.gl).

Triangles arrive lit per vertex (GL's fixed-function lighting is per vertex). Each tile
loads its part of the depth buffer, rasterizes its bin with the GL depth function, then
writes the interpolated (GL_SMOOTH) or provoking-vertex (GL_FLAT) colour of every passing
fragment as 8-bit RGBA. Buffers are bottom row first, as GL's window coordinates.

colors (V, 2, 8) float32: per vertex, front and back side: primary RGBA, secondary RGB
    (separate specular colour), clamped to [0, 1] per vertex as GL does.
provoking (F,) int32: the vertex whose colour a GL_FLAT triangle takes, -1 for GL_SMOOTH.
state (4,) int64: depth function 0..7, write depth 0/1, two-sided selection 0/1, unused.
"""

from __future__ import annotations

import numpy as np

from phong._jit import kernel, prange
from phong._kernels.clip import interpolation_weights
from phong._kernels.raster import TILE, rasterize_tile, tile_rect

DEPTH_QUANT = float(2**24 - 1)  # a 24-bit depth buffer


@kernel(inline=True)
def _unorm8(c):
    c = min(max(c, 0.0), 1.0)
    return np.uint8(np.rint(np.float32(c) * np.float32(255.0)))  # nearest, ties to even


@kernel(inline=True)
def _mix(colors, i0, i1, i2, side, k, o0, o1, o2):
    return o0 * colors[i0, side, k] + o1 * colors[i1, side, k] + o2 * colors[i2, side, k]


@kernel(parallel=True)
def draw_tiles(setup, start, items, faces, colors, provoking, state, tiles_x, n_tiles,
               fb_color, fb_depth):
    """Draw the binned triangles into fb_color (H, W, 4) uint8 and fb_depth (H, W) float32."""
    _xy, _z, invw, bary, face, back, _bbox = setup
    hs, ws = fb_depth.shape[0], fb_depth.shape[1]
    depth_func = state[0]
    write_depth = state[1] != 0
    two_side = state[2] != 0
    for tile in prange(n_tiles):
        if start[tile] == start[tile + 1]:
            continue
        x0, y0, x1, y1 = tile_rect(tile, tiles_x, ws, hs)
        zbuf = np.empty((TILE, TILE), dtype=np.float32)
        for sy in range(y0, y1):
            for sx in range(x0, x1):
                zbuf[sy - y0, sx - x0] = fb_depth[sy, sx]
        tri = np.full((TILE, TILE), -1, dtype=np.int32)
        bw = np.empty((TILE, TILE, 2), dtype=np.float32)
        rasterize_tile(setup, items, start[tile], start[tile + 1], x0, y0, x1, y1, zbuf, tri,
                       bw, depth_func, write_depth, DEPTH_QUANT)
        for sy in range(y0, y1):
            for sx in range(x0, x1):
                t = tri[sy - y0, sx - x0]
                if t < 0:
                    continue
                if write_depth:
                    fb_depth[sy, sx] = zbuf[sy - y0, sx - x0]
                f = face[t]
                side = 1 if (two_side and back[t] != 0) else 0
                pv = provoking[f]
                if pv >= 0:  # GL_FLAT: the provoking vertex's colour
                    i0 = i1 = i2 = pv
                    o0, o1, o2 = 1.0, 0.0, 0.0
                else:  # GL_SMOOTH: perspective-correct weights of the face's vertices
                    o0, o1, o2 = interpolation_weights(invw, bary, t, bw[sy - y0, sx - x0, 0],
                                                       bw[sy - y0, sx - x0, 1])
                    i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
                r = _mix(colors, i0, i1, i2, side, 0, o0, o1, o2)
                g = _mix(colors, i0, i1, i2, side, 1, o0, o1, o2)
                b = _mix(colors, i0, i1, i2, side, 2, o0, o1, o2)
                a = _mix(colors, i0, i1, i2, side, 3, o0, o1, o2)
                sr = _mix(colors, i0, i1, i2, side, 4, o0, o1, o2)
                sg = _mix(colors, i0, i1, i2, side, 5, o0, o1, o2)
                sb = _mix(colors, i0, i1, i2, side, 6, o0, o1, o2)
                # primary + secondary, each already clamped per vertex, summed and clamped
                fb_color[sy, sx, 0] = _unorm8(r + sr)
                fb_color[sy, sx, 1] = _unorm8(g + sg)
                fb_color[sy, sx, 2] = _unorm8(b + sb)
                fb_color[sy, sx, 3] = _unorm8(a)
