"""Binning: which set-up triangles each screen tile draws (`phong._kernels.bin`)."""

from __future__ import annotations

from phong._jit import threads
from phong._kernels.bin import TILE, TileBins, bin_triangles
from phong._kernels.clip import SetupTriangles


def bin_stage(setup: SetupTriangles, width: int, height: int) -> TileBins:
    """Per-tile triangle lists over a width x height sample grid, in draw order."""
    tiles_x = (width + TILE - 1) // TILE
    tiles_y = (height + TILE - 1) // TILE
    start, items = bin_triangles(setup.face, setup.bbox, tiles_x, tiles_y,
                                 threads() * 4)
    return TileBins(start=start, items=items, tiles_x=tiles_x, width=width, height=height)


def tile_count(bins: TileBins) -> int:
    return bins.start.shape[0] - 1
