"""The raster state: GL's per-primitive and per-fragment settings, as the kernels read them.

One `RasterState` travels from clipping (viewport, culling, winding) through rasterization
(depth test) to the fragment stage (which colour a back face takes, clamping).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

# depth functions numbered as GL's, from GL_NEVER (0x200) = 0 to GL_ALWAYS (0x207) = 7
DEPTH_NEVER, DEPTH_LESS, DEPTH_EQUAL, DEPTH_LEQUAL = 0, 1, 2, 3
DEPTH_GREATER, DEPTH_NOTEQUAL, DEPTH_GEQUAL, DEPTH_ALWAYS = 4, 5, 6, 7
CULL_BACK, CULL_FRONT = 1, 2  # bits of RasterState.cull


class RasterState(NamedTuple):
    """How triangles become coloured samples.

    viewport : (8,) int64, x, y, width, height in samples (glViewport), then the sample
        rectangle x0, x1, y0, y1 (inclusive) it covers on the grid
    guard : float64, the guard band: |x|, |y| <= guard·w in clip space is kept unclipped
    cull : int64, CULL_BACK | CULL_FRONT bits; front_ccw : bool, counter-clockwise is front
    depth_func : int64, DEPTH_*; depth_write : bool (GL's depth mask with the test enabled)
    depth_quant : float64, 2^24 - 1 to round fragment depth as a 24-bit buffer stores it, 0
    two_side : bool, back faces take the back colour (two-sided lighting)
    clamp : bool, clamp colours to [0, 1] in the colour sum, as GL does
    depth_near, depth_far : float64, glDepthRange: window z = near + (far - near)(z_ndc + 1)/2
    offset_factor : float64, glPolygonOffset's factor, times the triangle's max |dz/dx|, |dz/dy|
    offset_units : float64, glPolygonOffset's units times r, the depth buffer's resolvable
        difference; with either non-zero each fragment's depth is offset, then clamped to [0, 1]
    """

    viewport: np.ndarray
    guard: float
    cull: int
    front_ccw: bool
    depth_func: int
    depth_write: bool
    depth_quant: float
    two_side: bool
    clamp: bool
    depth_near: float
    depth_far: float
    offset_factor: float
    offset_units: float
