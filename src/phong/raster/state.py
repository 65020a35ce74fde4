"""The raster state of a draw: viewport, scissor, culling, depth test and range, polygon
offset, face colours, clamping."""

from __future__ import annotations

import numpy as np

from phong._kernels.state import CULL_BACK, CULL_FRONT, DEPTH_LESS, RasterState

MAX_SAMPLE_EXTENT = 32768  # samples along one axis, so snapped coordinates stay exact
DEPTH_BITS_24 = float(2**24 - 1)  # GL's 24-bit depth buffer (phong.gl)
# polygon offset's r, "the smallest value guaranteed to produce a resolvable difference"
# (GL 2.1 §3.5.5), in units of the depth buffer's step 1 / (2^24 - 1): llvmpipe takes twice
# the step (lp_state_setup.c: offset_units * mrd * 2), and so does phong, to match Mesa
OFFSET_R_STEPS = 2.0
CULL = {"none": 0, "back": CULL_BACK, "front": CULL_FRONT,
        "front_and_back": CULL_BACK | CULL_FRONT}


def raster_state(width: int, height: int, *, viewport: tuple[int, int, int, int] | None = None,
                 cull: int = 0, front_ccw: bool = True, depth_func: int = DEPTH_LESS,
                 depth_write: bool = True, depth_quant: float = 0.0, two_side: bool = False,
                 clamp: bool = False, scissor: tuple[int, int, int, int] | None = None,
                 depth_range: tuple[float, float] = (0.0, 1.0),
                 polygon_offset: tuple[float, float] = (0.0, 0.0)) -> RasterState:
    """The `RasterState` for a width x height sample grid.

    viewport : (x, y, width, height) in samples, as glViewport; the whole grid by default
    cull : CULL_BACK | CULL_FRONT bits; depth_func : DEPTH_* (GL_NEVER .. GL_ALWAYS as 0..7)
    depth_quant : DEPTH_BITS_24 to store depth as a 24-bit buffer does, 0.0 for float depth
    scissor : (x, y, width, height), glScissor's box with GL_SCISSOR_TEST on; None: no test
    depth_range : glDepthRange's (near, far), each clamped to [0, 1]
    polygon_offset : glPolygonOffset's (factor, units) with GL_POLYGON_OFFSET_FILL on, else
        (0, 0); units count steps of r = OFFSET_R_STEPS / (2^24 - 1), as llvmpipe's
    """
    vx, vy, vw, vh = viewport if viewport is not None else (0, 0, width, height)
    # offsets beyond this put everything off the grid; bounding them keeps snapped window
    # coordinates (x 256) inside int64
    vx, vy = (min(max(int(v), -(1 << 20)), 1 << 20) for v in (vx, vy))
    x0, x1, y0, y1 = max(vx, 0), min(vx + vw, width) - 1, max(vy, 0), min(vy + vh, height) - 1
    if scissor is not None:  # the scissor test keeps the samples inside its box
        sx, sy, sw, sh = (int(v) for v in scissor)
        x0, x1, y0, y1 = max(x0, sx), min(x1, sx + sw - 1), max(y0, sy), min(y1, sy + sh - 1)
    vp = np.array([vx, vy, vw, vh, x0, x1, y0, y1], dtype=np.int64)
    # the guard band keeps snapped coordinates well inside the int64 edge functions' range
    guard = float(max(2.0, 2.0 * MAX_SAMPLE_EXTENT / max(vw, vh, 1)))
    near, far = (min(max(float(v), 0.0), 1.0) for v in depth_range)
    factor, units = (float(v) for v in polygon_offset)
    return RasterState(viewport=vp, guard=guard, cull=int(cull), front_ccw=bool(front_ccw),
                       depth_func=int(depth_func), depth_write=bool(depth_write),
                       depth_quant=float(depth_quant), two_side=bool(two_side),
                       clamp=bool(clamp), depth_near=near, depth_far=far,
                       offset_factor=factor,
                       offset_units=units * OFFSET_R_STEPS / DEPTH_BITS_24)
