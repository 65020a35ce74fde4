"""Binning: the set-up triangles that touch each screen tile, in submission order.

A tile is TILE x TILE samples, numbered row by row from the bottom left (window space). The
stage's contract, `TileBins`, is what the tile loop (`phong._kernels.targets`) reads. Lists
keep submission order so depth ties resolve as in GL: the first drawn wins under GL_LESS.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from phong._jit import claim, kernel, run_parallel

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


def bin_triangles(face, bbox, tiles_x, tiles_y, n_chunks) -> tuple[np.ndarray, np.ndarray]:
    """Per-tile triangle lists: (start (tiles+1,) int64, items (N,) int32).

    face, bbox : `SetupTriangles` columns (face -1: nothing to draw). Triangles are split
    into n_chunks contiguous chunks counted in parallel; the prefix sum over (tile, chunk)
    keeps each tile's list in submission order.
    """
    n_tiles = tiles_x * tiles_y
    counts = np.zeros((n_chunks, n_tiles), dtype=np.int64)
    run_parallel(_count_chunks, n_chunks, face, bbox, tiles_x, counts)
    # where chunk c's triangles start in tile k's list: a prefix sum in (tile, chunk) order
    ends = np.cumsum(counts.T.ravel())
    cursor = (ends - counts.T.ravel()).reshape(n_tiles, n_chunks).T.copy()
    start = np.empty(n_tiles + 1, dtype=np.int64)
    start[:n_tiles] = cursor[0]
    start[n_tiles] = ends[-1] if ends.size else 0
    items = np.empty(start[n_tiles], dtype=np.int32)
    run_parallel(_fill_chunks, n_chunks, face, bbox, tiles_x, cursor, items)
    return start, items


@kernel(counted=False)
def _count_chunks(face, bbox, tiles_x, counts, work):
    """counts[c, tile]: how many of chunk c's triangles touch the tile, for the chunks c
    that this thread claims from `work`."""
    n = face.shape[0]
    n_chunks = counts.shape[0]
    step = (n + n_chunks - 1) // n_chunks
    c = claim(work)
    while c < n_chunks:
        for t in range(c * step, min(n, (c + 1) * step)):
            if face[t] < 0:
                continue
            for ty in range(bbox[t, 2] // TILE, bbox[t, 3] // TILE + 1):
                for tx in range(bbox[t, 0] // TILE, bbox[t, 1] // TILE + 1):
                    counts[c, ty * tiles_x + tx] += 1
        c = claim(work)


@kernel(counted=False)
def _fill_chunks(face, bbox, tiles_x, cursor, items, work):
    """Chunk c's triangles into the lists from cursor[c, tile] on, for the chunks c that this
    thread claims from `work`."""
    n = face.shape[0]
    n_chunks = cursor.shape[0]
    step = (n + n_chunks - 1) // n_chunks
    c = claim(work)
    while c < n_chunks:
        for t in range(c * step, min(n, (c + 1) * step)):
            if face[t] < 0:
                continue
            for ty in range(bbox[t, 2] // TILE, bbox[t, 3] // TILE + 1):
                for tx in range(bbox[t, 0] // TILE, bbox[t, 1] // TILE + 1):
                    k = ty * tiles_x + tx
                    items[cursor[c, k]] = t
                    cursor[c, k] += 1
        c = claim(work)
