"""The raster state of a draw: viewport, culling, depth test, face colours, clamping."""

from __future__ import annotations

import numpy as np

from phong._kernels.state import CULL_BACK, CULL_FRONT, DEPTH_LESS, RasterState

MAX_SAMPLE_EXTENT = 32768  # samples along one axis, so snapped coordinates stay exact
DEPTH_BITS_24 = float(2**24 - 1)  # GL's 24-bit depth buffer (phong.gl)
CULL = {"none": 0, "back": CULL_BACK, "front": CULL_FRONT,
        "front_and_back": CULL_BACK | CULL_FRONT}


def raster_state(width: int, height: int, *, viewport: tuple[int, int, int, int] | None = None,
                 cull: int = 0, front_ccw: bool = True, depth_func: int = DEPTH_LESS,
                 depth_write: bool = True, depth_quant: float = 0.0, two_side: bool = False,
                 clamp: bool = False) -> RasterState:
    """The `RasterState` for a width x height sample grid.

    viewport : (x, y, width, height) in samples, as glViewport; the whole grid by default
    cull : CULL_BACK | CULL_FRONT bits; depth_func : DEPTH_* (GL_NEVER .. GL_ALWAYS as 0..7)
    depth_quant : DEPTH_BITS_24 to store depth as a 24-bit buffer does, 0.0 for float depth
    """
    vx, vy, vw, vh = viewport if viewport is not None else (0, 0, width, height)
    # offsets beyond this put everything off the grid; bounding them keeps snapped window
    # coordinates (x 256) inside int32
    vx, vy = (min(max(int(v), -(1 << 20)), 1 << 20) for v in (vx, vy))
    vp = np.array([vx, vy, vw, vh, max(vx, 0), min(vx + vw, width) - 1, max(vy, 0),
                   min(vy + vh, height) - 1], dtype=np.int64)
    # the guard band keeps snapped coordinates well inside the int64 edge functions' range
    guard = float(max(2.0, 2.0 * MAX_SAMPLE_EXTENT / max(vw, vh, 1)))
    return RasterState(viewport=vp, guard=guard, cull=int(cull), front_ccw=bool(front_ccw),
                       depth_func=int(depth_func), depth_write=bool(depth_write),
                       depth_quant=float(depth_quant), two_side=bool(two_side),
                       clamp=bool(clamp))
