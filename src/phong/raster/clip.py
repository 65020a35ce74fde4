"""Clipping and set-up: clip-space triangles to `SetupTriangles` (`phong._kernels.clip`)."""

from __future__ import annotations

import numpy as np

from phong._arena import scratch
from phong._kernels.clip import SetupTriangles, allocate_setup, clip_and_setup, count_clipped
from phong._kernels.state import RasterState


def clip_stage(clip: np.ndarray, faces: np.ndarray, state: RasterState) -> SetupTriangles:
    """Clip against the frustum (a guard band in x, y), divide, map to the viewport, snap,
    and set up each triangle (a face may become several, or none).

    clip : (V, 4) float64 clip coordinates; faces : (F, 3) int32, in draw order.
    The arrays are this thread's scratch buffers (`phong._arena`), valid until its next draw.
    """
    counts = count_clipped(clip, faces, state.guard)
    offsets = np.zeros(counts.shape[0] + 1, dtype=np.int64)
    np.cumsum(counts, out=offsets[1:])
    setup = allocate_setup(int(offsets[-1]), scratch)
    clip_and_setup(clip, faces, offsets, state, setup)
    return setup
