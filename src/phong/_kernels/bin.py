"""Binning: the set-up triangles that touch each screen tile, in submission order.

A tile is TILE x TILE samples, numbered row by row from the bottom left (window space). The
stage's contract, `TileBins`, is what the tile loop (`phong._kernels.targets`) reads. Lists
keep submission order so depth ties resolve as in GL: the first drawn wins under GL_LESS.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from phong._jit import kernel, prange

TILE = 64


class TileBins(NamedTuple):
    """Per-tile triangle lists, CSR.

    start : (tiles + 1,) int64; tile k's triangles are items[start[k]:start[k + 1]]
    items : (N,) int32 set-up triangle rows
    tiles_x : int, tiles per row; width, height : int, the sample grid
    """

    start: np.ndarray
    items: np.ndarray
    tiles_x: int
    width: int
    height: int


@kernel(inline=True)
def tile_rect(bins, tile):
    """Sample rectangle [x0, x1) x [y0, y1) of tile number `tile`."""
    ty = tile // bins.tiles_x
    tx = tile - ty * bins.tiles_x
    x0 = tx * TILE
    y0 = ty * TILE
    return x0, y0, min(x0 + TILE, bins.width), min(y0 + TILE, bins.height)


@kernel(parallel=True)
def bin_triangles(face, bbox, tiles_x, tiles_y, n_chunks):
    """Per-tile triangle lists: (start (tiles+1,) int64, items (N,) int32).

    face, bbox : `SetupTriangles` columns (face -1: nothing to draw). Triangles are split
    into n_chunks contiguous chunks counted in parallel; the prefix sum over (tile, chunk)
    keeps each tile's list in submission order.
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
