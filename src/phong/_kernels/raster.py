"""Binning into screen tiles and the visibility rasterizer of one tile.

A tile is TILE x TILE samples. `bin_triangles` lists, per tile, the set-up triangles whose
sample rectangle touches it, in submission order (so depth ties resolve as in GL: the first
drawn wins under GL_LESS). `rasterize_tile` fills a tile's visibility buffer: nearest
triangle, its two screen-space barycentrics and its depth per sample.
"""

from __future__ import annotations

import numpy as np

from phong._jit import kernel, prange
from phong._kernels.clip import HALF, SUBPIXEL

TILE = 64


@kernel(parallel=True)
def bin_triangles(face, bbox, tiles_x, tiles_y, n_chunks):
    """Per-tile triangle lists: (start (tiles+1,) int64, items (N,) int32).

    Triangles are split into n_chunks contiguous chunks counted in parallel; the prefix sum
    over (tile, chunk) keeps each tile's list in submission order.
    """
    n = face.shape[0]
    n_tiles = tiles_x * tiles_y
    counts = np.zeros((n_chunks, n_tiles), dtype=np.int64)
    step = (n + n_chunks - 1) // n_chunks
    for c in prange(n_chunks):
        for t in range(c * step, min(n, (c + 1) * step)):
            if face[t] < 0:
                continue
            for ty in range(bbox[t, 2] // TILE, bbox[t, 3] // TILE + 1):
                for tx in range(bbox[t, 0] // TILE, bbox[t, 1] // TILE + 1):
                    counts[c, ty * tiles_x + tx] += 1
    start = np.zeros(n_tiles + 1, dtype=np.int64)
    cursor = np.zeros((n_chunks, n_tiles), dtype=np.int64)
    total = 0
    for tile in range(n_tiles):
        start[tile] = total
        for c in range(n_chunks):
            cursor[c, tile] = total
            total += counts[c, tile]
    start[n_tiles] = total
    items = np.empty(total, dtype=np.int32)
    for c in prange(n_chunks):
        for t in range(c * step, min(n, (c + 1) * step)):
            if face[t] < 0:
                continue
            for ty in range(bbox[t, 2] // TILE, bbox[t, 3] // TILE + 1):
                for tx in range(bbox[t, 0] // TILE, bbox[t, 1] // TILE + 1):
                    k = ty * tiles_x + tx
                    items[cursor[c, k]] = t
                    cursor[c, k] += 1
    return start, items


@kernel(inline=True)
def tile_rect(tile, tiles_x, width, height):
    """Sample rectangle [x0, x1) x [y0, y1) of tile number `tile` (row-major tiles)."""
    ty = tile // tiles_x
    tx = tile - ty * tiles_x
    x0 = tx * TILE
    y0 = ty * TILE
    return x0, y0, min(x0 + TILE, width), min(y0 + TILE, height)


@kernel(inline=True)
def _is_top_left(dx, dy):
    # The top-left rule of image space (rows top first), which is GL's window space (y up)
    # with left and bottom edges included, as Mesa's llvmpipe draws: for a counter-clockwise
    # triangle in y-up window space a left edge runs downwards, a bottom edge is horizontal
    # and runs towards +x; samples exactly on such edges belong to the triangle
    return dy < 0 or (dy == 0 and dx > 0)


DEPTH_LESS = 1  # depth functions numbered as GL's, from GL_NEVER (0x200) = 0


@kernel(inline=True)
def _depth_pass(func, z, d):
    if func == 1:
        return z < d
    if func == 3:
        return z <= d
    if func == 7:
        return True
    if func == 0:
        return False
    if func == 2:
        return z == d
    if func == 4:
        return z > d
    if func == 5:
        return z != d
    return z >= d


@kernel
def rasterize_tile(setup, items, lo, hi, x0, y0, x1, y1, depth, tri, bw, depth_func=DEPTH_LESS,
                   write_depth=True, zquant=0.0):
    """Rasterize triangles items[lo:hi] into the tile [x0, x1) x [y0, y1) (samples).

    depth : (TILE, TILE) float32 window depth, cleared to 1.0 (or loaded from a framebuffer)
    depth_func : GL's depth function as 0..7 (GL_NEVER .. GL_ALWAYS), GL_LESS by default;
        write_depth False leaves depth as it is (GL with the depth test disabled)
    zquant : 2^24 - 1 to quantise fragment depth as a 24-bit depth buffer does, 0 for none
    tri : (TILE, TILE) int32 set-up triangle per sample, -1 where empty
    bw : (TILE, TILE, 2) float32 screen-space barycentrics of vertices 1 and 2
    Edge functions are exact int64 on snapped coordinates, with the top-left fill rule (in
    image space; see `_is_top_left`), so
    a sample on an edge shared by two triangles is drawn exactly once.
    """
    xy, z, _invw, _bary, _face, _back, bbox = setup
    for it in range(lo, hi):
        t = items[it]
        bx0 = max(bbox[t, 0], x0)
        bx1 = min(bbox[t, 1], x1 - 1)
        by0 = max(bbox[t, 2], y0)
        by1 = min(bbox[t, 3], y1 - 1)
        if bx0 > bx1 or by0 > by1:
            continue
        # int64 from here: products of coordinates reach 2^48
        X0, Y0 = np.int64(xy[t, 0]), np.int64(xy[t, 1])
        X1, Y1 = np.int64(xy[t, 2]), np.int64(xy[t, 3])
        X2, Y2 = np.int64(xy[t, 4]), np.int64(xy[t, 5])
        area = (X1 - X0) * (Y2 - Y0) - (X2 - X0) * (Y1 - Y0)
        inv_area = 1.0 / np.float64(area)
        # E_k(P) for the edge opposite vertex k, positive inside; minus one off top-left
        # edges turns "E > 0" into "E >= 0" on integers
        b0 = 0 if _is_top_left(X2 - X1, Y2 - Y1) else 1
        b1 = 0 if _is_top_left(X0 - X2, Y0 - Y2) else 1
        b2 = 0 if _is_top_left(X1 - X0, Y1 - Y0) else 1
        px = bx0 * SUBPIXEL + HALF
        py = by0 * SUBPIXEL + HALF
        # biased edge values: inside <=> all three >= 0 <=> (e0 | e1 | e2) >= 0
        e0_row = (X2 - X1) * (py - Y1) - (Y2 - Y1) * (px - X1) - b0
        e1_row = (X0 - X2) * (py - Y2) - (Y0 - Y2) * (px - X2) - b1
        e2_row = (X1 - X0) * (py - Y0) - (Y1 - Y0) * (px - X0) - b2
        e0_dx = -(Y2 - Y1) * SUBPIXEL
        e1_dx = -(Y0 - Y2) * SUBPIXEL
        e2_dx = -(Y1 - Y0) * SUBPIXEL
        e0_dy = (X2 - X1) * SUBPIXEL
        e1_dy = (X0 - X2) * SUBPIXEL
        e2_dy = (X1 - X0) * SUBPIXEL
        z0 = np.float64(z[t, 0])
        dz1 = np.float64(z[t, 1]) - z0
        dz2 = np.float64(z[t, 2]) - z0
        for sy in range(by0, by1 + 1):
            e0 = e0_row
            e1 = e1_row
            e2 = e2_row
            ly = sy - y0
            for sx in range(bx0, bx1 + 1):
                if (e0 | e1 | e2) >= 0:
                    w1 = (e1 + b1) * inv_area
                    w2 = (e2 + b2) * inv_area
                    zz = np.float32(z0 + w1 * dz1 + w2 * dz2)
                    if zquant != 0.0:
                        zz = np.float32(np.floor(zz * zquant + 0.5) / zquant)
                    lx = sx - x0
                    if _depth_pass(depth_func, zz, depth[ly, lx]):
                        if write_depth:
                            depth[ly, lx] = zz
                        tri[ly, lx] = t
                        bw[ly, lx, 0] = w1
                        bw[ly, lx, 1] = w2
                e0 += e0_dx
                e1 += e1_dx
                e2 += e2_dx
            e0_row += e0_dy
            e1_row += e1_dy
            e2_row += e2_dy
