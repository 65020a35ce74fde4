"""The visibility rasterizer of one tile: nearest triangle, barycentrics and depth per sample.

The stage's contract, `TileVisibility` (with the tile's depth, which the target owns), is
what a target's tile loop reads: every sample of the tile knows which set-up triangle
covers it, after the depth test, and where.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from phong._jit import kernel
from phong._kernels.clip import HALF, SUBPIXEL
from phong._kernels.state import (
    DEPTH_ALWAYS,
    DEPTH_EQUAL,
    DEPTH_GREATER,
    DEPTH_LEQUAL,
    DEPTH_LESS,
    DEPTH_NEVER,
    DEPTH_NOTEQUAL,
)
from phong._kernels.surface_maps import cut_out, cutout_texture


class TileVisibility(NamedTuple):
    """The visibility buffer of one tile, indexed [y - y0, x - x0] (window space, y up).
    The tile loops allocate its arrays in their parallel loop body, where the compiler knows
    their shape, and read them there by name: per-sample reads then cost a fixed-stride load
    (a tenth faster than arrays of unknown shape, measured on Phong shading).

    tri : (TILE, TILE) int32 set-up triangle per sample, -1 where none passed
    bw : (TILE, TILE, 2) float32 screen-space barycentrics of vertices 1 and 2 there
    """

    tri: np.ndarray
    bw: np.ndarray


@kernel(inline=True)
def _is_top_left(dx, dy):
    # The top-left rule of image space (rows top first), which is GL's window space (y up)
    # with left and bottom edges included, as Mesa's llvmpipe draws: for a counter-clockwise
    # triangle in y-up window space a left edge runs downwards, a bottom edge is horizontal
    # and runs towards +x; samples exactly on such edges belong to the triangle
    return dy < 0 or (dy == 0 and dx > 0)


@kernel(inline=True)
def _depth_pass(func, z, d):
    if func == DEPTH_LESS:
        return z < d
    if func == DEPTH_LEQUAL:
        return z <= d
    if func == DEPTH_ALWAYS:
        return True
    if func == DEPTH_NEVER:
        return False
    if func == DEPTH_EQUAL:
        return z == d
    if func == DEPTH_GREATER:
        return z > d
    if func == DEPTH_NOTEQUAL:
        return z != d
    return z >= d


@kernel(counted=False)
def rasterize_tile(setup, bins, tile, x0, y0, x1, y1, state, depth, vis, maps):
    """Rasterize tile `tile`, the samples [x0, x1) x [y0, y1), of `bins` into `vis`.

    setup : `SetupTriangles`; bins : `TileBins`; state : `RasterState` (depth function,
    depth mask, 24-bit quantisation, whether a polygon offset is on); depth : (TILE, TILE)
    float32, the target's depth on entry, the nearest passing fragment's on return
    (unchanged where the mask is off); vis : the tile's `TileVisibility`, its `tri` all -1
    on entry; maps : the frame's `SurfaceMaps` or None: samples an alpha map cuts out
    (`surface_maps.cut_out`) are not drawn.

    Edge functions are exact int64 on snapped coordinates, with the top-left fill rule (in
    image space; see `_is_top_left`), so a sample on an edge shared by two triangles is
    drawn exactly once.
    """
    tri, bw = vis
    lo, hi = bins.start[tile], bins.start[tile + 1]
    f, w, q = state.depth_func, state.depth_write, state.depth_quant
    # a polygon offset can take depth out of [0, 1]: each fragment's is clamped back (GL 2.1
    # §3.5.5); without one, interpolation stays inside (to rounding) and needs no clamp
    offset = state.offset_factor != 0.0 or state.offset_units != 0.0
    # the common depth state (phong.render's, phong.gl's usual) is compiled apart, so that
    # its samples test one comparison; zquant is loop-invariant: its test is hoisted
    if f == DEPTH_LESS and w and not offset:
        _rasterize(setup, bins.items, lo, hi, x0, y0, x1, y1, depth, tri, bw, DEPTH_LESS,
                   True, q, False, maps, state.two_side)
    else:
        _rasterize(setup, bins.items, lo, hi, x0, y0, x1, y1, depth, tri, bw, f, w, q, offset,
                   maps, state.two_side)


@kernel(inline=True)
def triangle_edges(xy, t, bx0, by0):
    """Triangle t's edge functions, set up at sample (bx0, by0): (1/area, the top-left
    biases b1, b2, the biased edge values e0, e1, e2 there, their steps per sample along x
    and along y). E_k is the edge opposite vertex k, positive inside, on the snapped
    (SUBPIXEL) integer coordinates; minus one off edges that are not top or left turns
    "E > 0" into "E >= 0", so inside <=> (e0 | e1 | e2) >= 0, and the barycentrics are
    w_k = (e_k + b_k)·(1/area)."""
    # int64 from here: products of coordinates reach 2^48
    X0, Y0 = np.int64(xy[t, 0]), np.int64(xy[t, 1])
    X1, Y1 = np.int64(xy[t, 2]), np.int64(xy[t, 3])
    X2, Y2 = np.int64(xy[t, 4]), np.int64(xy[t, 5])
    inv_area = 1.0 / np.float64((X1 - X0) * (Y2 - Y0) - (X2 - X0) * (Y1 - Y0))
    b0 = 0 if _is_top_left(X2 - X1, Y2 - Y1) else 1
    b1 = 0 if _is_top_left(X0 - X2, Y0 - Y2) else 1
    b2 = 0 if _is_top_left(X1 - X0, Y1 - Y0) else 1
    px = bx0 * SUBPIXEL + HALF
    py = by0 * SUBPIXEL + HALF
    return (inv_area, b1, b2,
            (X2 - X1) * (py - Y1) - (Y2 - Y1) * (px - X1) - b0,
            (X0 - X2) * (py - Y2) - (Y0 - Y2) * (px - X2) - b1,
            (X1 - X0) * (py - Y0) - (Y1 - Y0) * (px - X0) - b2,
            -(Y2 - Y1) * SUBPIXEL, -(Y0 - Y2) * SUBPIXEL, -(Y1 - Y0) * SUBPIXEL,
            (X2 - X1) * SUBPIXEL, (X0 - X2) * SUBPIXEL, (X1 - X0) * SUBPIXEL)


# compiled once and inlined by LLVM at both of rasterize_tile's calls, where the constant
# depth state folds (an IR inline typed the loop twice: 1.5 s of the first render's compile)
# compiled once and inlined by LLVM at both of rasterize_tile's calls, where the constant
# depth state folds (an IR inline typed the loop twice: 1.5 s of the first render's compile)
@kernel(counted=False, llvm_inline=True)
def _rasterize(setup, items, lo, hi, x0, y0, x1, y1, depth, tri, bw, depth_func, write_depth,
               zquant, clamp_depth, maps, two_side):
    xy, z, bbox = setup.xy, setup.z, setup.bbox
    for it in range(lo, hi):
        t = items[it]
        bx0 = max(bbox[t, 0], x0)
        bx1 = min(bbox[t, 1], x1 - 1)
        by0 = max(bbox[t, 2], y0)
        by1 = min(bbox[t, 3], y1 - 1)
        if bx0 > bx1 or by0 > by1:
            continue
        (inv_area, b1, b2, e0_row, e1_row, e2_row, e0_dx, e1_dx, e2_dx, e0_dy, e1_dy,
         e2_dy) = triangle_edges(xy, t, bx0, by0)
        cut = cutout_texture(maps, setup, t, two_side)  # -1, compiled away, without maps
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
                    if clamp_depth:
                        zz = min(max(zz, np.float32(0.0)), np.float32(1.0))
                    if zquant != 0.0:
                        zz = np.float32(np.floor(zz * zquant + 0.5) / zquant)
                    lx = sx - x0
                    if _depth_pass(depth_func, zz, depth[ly, lx]) and (
                            cut < 0 or not cut_out(maps, setup, t, w1, w2, cut, two_side)):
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
