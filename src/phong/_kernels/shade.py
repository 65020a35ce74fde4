"""Fragment stage and resolve: shade each visible sample once, average into pixels.

`render_tiles` is the per-tile pipeline: rasterize the tile's bin (visibility), shade every
covered sample by the chosen shading model, box-filter s x s samples into each output pixel.
Only one tile's sample buffers exist per thread, so memory does not grow with `samples`.

surface tuple (documented once):
    pos (V, 3) float32 view-space positions; nrm (V, 3) float32 view-space normals
    faces (F, 3) int32; face_obj (F,) int32; obj_mat (O, 2) int32 front/back material rows
    colors (K, 2, 6) float32 pre-lit front/back colours per object (constant), face (flat)
        or vertex (Gouraud): primary rgb, secondary rgb
    mats (M, 13) float32; lights (L, 22) float32; model (8,) float32 (see lighting.py)
"""

from __future__ import annotations

import math

import numpy as np

from phong._jit import kernel, prange
from phong._kernels.clip import interpolation_weights
from phong._kernels.lighting import shade_point
from phong._kernels.raster import TILE, rasterize_tile, tile_rect

CONSTANT, FLAT, GOURAUD, PHONG = 0, 1, 2, 3


@kernel(inline=True)
def _final(c0, c1, c2, c3, c4, c5, clamp):
    """Primary + secondary colour; GL clamps each, then the sum (GL 2.1 §3.9, §2.14.1)."""
    if clamp:
        r = min(max(c0, 0.0), 1.0) + min(max(c3, 0.0), 1.0)
        g = min(max(c1, 0.0), 1.0) + min(max(c4, 0.0), 1.0)
        b = min(max(c2, 0.0), 1.0) + min(max(c5, 0.0), 1.0)
        return min(r, 1.0), min(g, 1.0), min(b, 1.0)
    return c0 + c3, c1 + c4, c2 + c5


@kernel(inline=True)
def shade_sample(invw, bary, face, back, pos, nrm, faces, face_obj, obj_mat, colors, mats,
                 lights, model, mode, t, w1, w2):
    """Colour of set-up triangle t at screen barycentrics (1 - w1 - w2, w1, w2).

    Takes the arrays one by one (callers unpack the setup and surface tuples once, outside
    their loops: unpacking per sample would update reference counts per sample).
    """
    f = face[t]
    two_side = model[4] != 0.0
    side = 1 if (two_side and back[t] != 0) else 0
    clamp = model[7] != 0.0
    if mode == CONSTANT or mode == FLAT:
        k = face_obj[f] if mode == CONSTANT else f
        return _final(colors[k, side, 0], colors[k, side, 1], colors[k, side, 2],
                      colors[k, side, 3], colors[k, side, 4], colors[k, side, 5], clamp)
    o0, o1, o2 = interpolation_weights(invw, bary, t, w1, w2)
    i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
    if mode == GOURAUD:
        c0 = o0 * colors[i0, side, 0] + o1 * colors[i1, side, 0] + o2 * colors[i2, side, 0]
        c1 = o0 * colors[i0, side, 1] + o1 * colors[i1, side, 1] + o2 * colors[i2, side, 1]
        c2 = o0 * colors[i0, side, 2] + o1 * colors[i1, side, 2] + o2 * colors[i2, side, 2]
        c3 = o0 * colors[i0, side, 3] + o1 * colors[i1, side, 3] + o2 * colors[i2, side, 3]
        c4 = o0 * colors[i0, side, 4] + o1 * colors[i1, side, 4] + o2 * colors[i2, side, 4]
        c5 = o0 * colors[i0, side, 5] + o1 * colors[i1, side, 5] + o2 * colors[i2, side, 5]
        return _final(c0, c1, c2, c3, c4, c5, clamp)
    # Phong shading: interpolate position and normal, renormalise, light per sample
    px = o0 * pos[i0, 0] + o1 * pos[i1, 0] + o2 * pos[i2, 0]
    py = o0 * pos[i0, 1] + o1 * pos[i1, 1] + o2 * pos[i2, 1]
    pz = o0 * pos[i0, 2] + o1 * pos[i1, 2] + o2 * pos[i2, 2]
    nx = o0 * nrm[i0, 0] + o1 * nrm[i1, 0] + o2 * nrm[i2, 0]
    ny = o0 * nrm[i0, 1] + o1 * nrm[i1, 1] + o2 * nrm[i2, 1]
    nz = o0 * nrm[i0, 2] + o1 * nrm[i1, 2] + o2 * nrm[i2, 2]
    nl = math.sqrt(nx * nx + ny * ny + nz * nz)
    if nl > 0.0:
        nl = 1.0 / nl
    if side == 1:
        nl = -nl
    c = shade_point(px, py, pz, nx * nl, ny * nl, nz * nl,
                    mats, obj_mat[face_obj[f], side], lights, model)
    return _final(c[0], c[1], c[2], c[3], c[4], c[5], clamp)


@kernel(parallel=True)
def render_tiles(tile_lo, tile_hi, setup, start, items, surface, mode, frame, rgb, depth):
    """Rasterize, shade and resolve tiles tile_lo .. tile_hi-1 into rgb and depth.

    frame : (width_samples, height_samples, samples_per_axis, tiles_x)
    rgb : (H, W, 3) float32 and depth : (H, W) float32, top row first; each tile owns its
    pixels, so threads never write the same pixel. A pixel's depth is its nearest sample's.
    background : (3,) float32 colour of uncovered samples (in `surface`'s units)
    """
    ws, hs, s, tiles_x = frame[0], frame[1], frame[2], frame[3]
    height = rgb.shape[0]
    inv_n = 1.0 / (s * s)
    _xy, _z, invw, bary, face, back, _bbox = setup
    pos, nrm, faces, face_obj, obj_mat, colors, mats, lights, model, bg = surface
    for tile in prange(tile_lo, tile_hi):
        x0, y0, x1, y1 = tile_rect(tile, tiles_x, ws, hs)
        if start[tile] == start[tile + 1]:  # nothing binned here: background only
            for py in range(y0 // s, y1 // s):
                row = height - 1 - py
                for px in range(x0 // s, x1 // s):
                    rgb[row, px, 0] = bg[0]
                    rgb[row, px, 1] = bg[1]
                    rgb[row, px, 2] = bg[2]
                    depth[row, px] = 1.0
            continue
        zbuf = np.ones((TILE, TILE), dtype=np.float32)
        tri = np.full((TILE, TILE), -1, dtype=np.int32)
        bw = np.empty((TILE, TILE, 2), dtype=np.float32)
        rasterize_tile(setup, items, start[tile], start[tile + 1], x0, y0, x1, y1, zbuf, tri, bw)
        for py in range(y0 // s, y1 // s):
            for px in range(x0 // s, x1 // s):
                r = 0.0
                g = 0.0
                b = 0.0
                dmin = np.float32(1.0)
                for sy in range(py * s - y0, py * s - y0 + s):
                    for sx in range(px * s - x0, px * s - x0 + s):
                        t = tri[sy, sx]
                        if t < 0:
                            r += bg[0]
                            g += bg[1]
                            b += bg[2]
                            continue
                        c = shade_sample(invw, bary, face, back, pos, nrm, faces, face_obj,
                                         obj_mat, colors, mats, lights, model, mode, t,
                                         bw[sy, sx, 0], bw[sy, sx, 1])
                        r += c[0]
                        g += c[1]
                        b += c[2]
                        dmin = min(dmin, zbuf[sy, sx])
                row = height - 1 - py
                rgb[row, px, 0] = r * inv_n
                rgb[row, px, 1] = g * inv_n
                rgb[row, px, 2] = b * inv_n
                depth[row, px] = dmin


@kernel(parallel=True)
def visibility_tiles(setup, start, items, frame, face_id, depth, bary):
    """Rasterize every tile and write the visibility buffer at sample resolution.

    face_id (Hs, Ws) int32 original face (-1 empty); depth (Hs, Ws) float32;
    bary (Hs, Ws, 3) float32 perspective-correct barycentrics of the original face; top row first.
    """
    ws, hs, tiles_x = frame[0], frame[1], frame[3]
    _xy, _z, invw, obary, face, _back, _bbox = setup
    n_tiles = tiles_x * ((hs + TILE - 1) // TILE)
    for tile in prange(n_tiles):
        x0, y0, x1, y1 = tile_rect(tile, tiles_x, ws, hs)
        zbuf = np.ones((TILE, TILE), dtype=np.float32)
        tri = np.full((TILE, TILE), -1, dtype=np.int32)
        bw = np.empty((TILE, TILE, 2), dtype=np.float32)
        rasterize_tile(setup, items, start[tile], start[tile + 1], x0, y0, x1, y1, zbuf, tri, bw)
        for sy in range(y0, y1):
            row = hs - 1 - sy
            for sx in range(x0, x1):
                t = tri[sy - y0, sx - x0]
                depth[row, sx] = zbuf[sy - y0, sx - x0]
                if t < 0:
                    face_id[row, sx] = -1
                    continue
                face_id[row, sx] = face[t]
                o0, o1, o2 = interpolation_weights(invw, obary, t, bw[sy - y0, sx - x0, 0],
                                                   bw[sy - y0, sx - x0, 1])
                bary[row, sx, 0] = o0
                bary[row, sx, 1] = o1
                bary[row, sx, 2] = o2
