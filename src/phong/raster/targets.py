"""Targets and the tile loop that draws into them (`phong._kernels.targets`).

`draw_stage` is the back end both front ends share: `phong.render` draws into a
`ResolveTarget`, `phong.gl` into its `FramebufferTarget`, `phong.raster.rasterize` into a
`VisibilityTarget`.
"""

from __future__ import annotations

from collections.abc import Callable

import numba
import numpy as np

from phong._kernels.bin import TileBins
from phong._kernels.clip import SetupTriangles
from phong._kernels.interpolate import TRI_UV_SIZE, triangle_uvs
from phong._kernels.state import RasterState
from phong._kernels.targets import (
    DepthTarget,
    FramebufferTarget,
    ResolveTarget,
    VisibilityTarget,
    draw_tiles,
)
from phong.raster.bin import tile_count

Progress = Callable[[int, int], None]

__all__ = ["DepthTarget", "FramebufferTarget", "ResolveTarget", "VisibilityTarget", "draw_stage",
           "resolve_target", "visibility_target"]


def resolve_target(width: int, height: int, samples_per_axis: int,
                   background, coverage: bool = False) -> ResolveTarget:
    """A width x height float image resolved from s x s samples per pixel, with the
    covered fraction of each pixel when `coverage`."""
    return ResolveTarget(rgb=np.empty((height, width, 3), dtype=np.float32),
                         depth=np.empty((height, width), dtype=np.float32),
                         coverage=np.empty((height, width) if coverage else (0, 0),
                                           dtype=np.float32),
                         samples=int(samples_per_axis),
                         background=np.asarray(background, dtype=np.float32).reshape(3))


def visibility_target(width: int, height: int) -> VisibilityTarget:
    return VisibilityTarget(face_id=np.empty((height, width), dtype=np.int32),
                            depth=np.empty((height, width), dtype=np.float32),
                            bary=np.zeros((height, width, 3), dtype=np.float32))


def _for_draw(maps, setup: SetupTriangles):
    """`maps` with its per-triangle texture coordinates (`tri_uv`) for this draw's `setup`."""
    if maps is None:
        return None
    tri = np.empty((setup.face.shape[0], TRI_UV_SIZE), dtype=np.float64)
    triangle_uvs(maps.faces, maps.uvs, setup, tri)
    return maps._replace(tri_uv=tri)


def draw_stage(setup: SetupTriangles, bins: TileBins, state: RasterState, inputs, target,
               progress: Progress | None = None, maps=None, env=None) -> None:
    """Rasterize every tile, shade its visible samples with `inputs` (a shading model's
    fragment inputs), `maps` (the frame's `SurfaceMaps`, or None) and `env` (its
    `EnvironmentLighting`, or None), store them in `target`; in a few batches when
    `progress` is given, which is called with (tiles done, tiles)."""
    maps = _for_draw(maps, setup)
    n_tiles = tile_count(bins)
    batches = 1 if progress is None else min(n_tiles, 20)
    edges = np.linspace(0, n_tiles, batches + 1).astype(np.int64)
    with numba.parallel_chunksize(2):
        for b in range(batches):
            draw_tiles(target, edges[b], edges[b + 1], setup, bins, state, inputs, maps, env)
            if progress is not None:
                progress(int(edges[b + 1]), n_tiles)
