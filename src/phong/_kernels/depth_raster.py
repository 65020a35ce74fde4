"""The depth-only rasterizer of one tile: the shadow maps' `DepthTarget` without alpha maps.

It draws the samples and depths `phong._kernels.rasterize.rasterize_tile` draws under the
maps' state (GL_LESS, depth written, float depth, the polygon offset's clamp), from the same
exact edge functions and the same interpolation, and keeps only the depth: no triangle or
barycentrics per sample, and one depth comparison compiled in. A map is mostly large
triangles (a floor spans hundreds of tiles), where those stores were most of the work.
"""

from __future__ import annotations

import numpy as np

from phong._jit import kernel
from phong._kernels.rasterize import triangle_edges

SPAN_MIN = 8  # a triangle this many samples wide in the tile is drawn by spans


@kernel
def rasterize_depth_tile(setup, bins, tile, x0, y0, x1, y1, depth, clamp_depth):
    """Rasterize tile `tile`, the samples [x0, x1) x [y0, y1), of `bins` into `depth`.

    setup : `SetupTriangles`; bins : `TileBins`; depth : (y1 - y0, x1 - x0) float32 window
    depth (the map's own texels), the target's on entry, the nearest fragment's (GL_LESS)
    on return, indexed [y - y0, x - x0]; clamp_depth : clamp each fragment's depth to
    [0, 1], as a polygon offset asks (GL 2.1 §3.5.5). Returns whether any sample of the
    tile is covered.
    """
    xy, z, bbox, items = setup.xy, setup.z, setup.bbox, bins.items
    covered = False
    for it in range(bins.start[tile], bins.start[tile + 1]):
        t = items[it]
        bx0 = max(bbox[t, 0], x0)
        bx1 = min(bbox[t, 1], x1 - 1)
        by0 = max(bbox[t, 2], y0)
        by1 = min(bbox[t, 3], y1 - 1)
        if bx0 > bx1 or by0 > by1:
            continue
        # as `rasterize_tile`: int64 edge functions on snapped coordinates, top-left rule
        (inv_area, b1, b2, e0_row, e1_row, e2_row, e0_dx, e1_dx, e2_dx, e0_dy, e1_dy,
         e2_dy) = triangle_edges(xy, t, bx0, by0)
        z0 = np.float64(z[t, 0])
        dz1 = np.float64(z[t, 1]) - z0
        dz2 = np.float64(z[t, 2]) - z0
        # indices into the tile are unsigned: numba then tests no negative index, and the
        # loops over a row vectorise
        wide = bx1 - bx0 >= SPAN_MIN
        for sy in range(by0, by1 + 1):
            ly = sy - y0
            if wide:  # the row's samples inside all three edges, [xa, xb], solved for
                xa, xb = _inside(e0_row, e0_dx, bx0, bx0, bx1)
                xa, xb = _inside(e1_row, e1_dx, bx0, xa, xb)
                xa, xb = _inside(e2_row, e2_dx, bx0, xa, xb)
                if xa <= xb:
                    covered = True
                    e1 = e1_row + (xa - bx0) * e1_dx
                    e2 = e2_row + (xa - bx0) * e2_dx
                    for lx in range(np.uint64(xa - x0), np.uint64(xb - x0 + 1)):
                        zz = _depth_at(z0, dz1, dz2, e1 + b1, e2 + b2, inv_area, clamp_depth)
                        depth[ly, lx] = min(depth[ly, lx], zz)  # GL_LESS, depth written
                        e1 += e1_dx
                        e2 += e2_dx
            else:  # narrow: each sample tested, without a branch (+inf leaves the texel)
                e0 = e0_row
                e1 = e1_row
                e2 = e2_row
                inside = np.int64(-1)  # >= 0 once a sample is inside all three edges
                for lx in range(np.uint64(bx0 - x0), np.uint64(bx1 - x0 + 1)):
                    zz = _depth_at(z0, dz1, dz2, e1 + b1, e2 + b2, inv_area, clamp_depth)
                    zz = zz if (e0 | e1 | e2) >= 0 else np.float32(np.inf)
                    inside = max(inside, e0 | e1 | e2)
                    depth[ly, lx] = min(depth[ly, lx], zz)
                    e0 += e0_dx
                    e1 += e1_dx
                    e2 += e2_dx
                if inside >= 0:
                    covered = True
            e0_row += e0_dy
            e1_row += e1_dy
            e2_row += e2_dy
    return covered


@kernel(inline=True)
def _depth_at(z0, dz1, dz2, e1, e2, inv_area, clamp_depth):
    """Window depth at a sample with edge values e1, e2 (top-left bias undone), as
    `rasterize_tile` interpolates it, clamped to [0, 1] when asked."""
    zz = np.float32(z0 + (e1 * inv_area) * dz1 + (e2 * inv_area) * dz2)
    if clamp_depth:
        zz = min(max(zz, np.float32(0.0)), np.float32(1.0))
    return zz



@kernel(inline=True)
def _inside(e, de, bx0, xa, xb):
    """[xa, xb] narrowed to the samples x where the edge value e + (x - bx0)·de >= 0 (exact
    integers: the same samples the per-sample test keeps)."""
    if de > 0:
        if e < 0:
            xa = max(xa, bx0 + (-e + de - 1) // de)
    elif de < 0:
        if e < 0:
            xb = xa - 1
        else:
            xb = min(xb, bx0 + e // -de)
    elif e < 0:
        xb = xa - 1
    return xa, xb
