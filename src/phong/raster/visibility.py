"""The rasterizer on its own: clip-space triangles in, a visibility buffer out.

`rasterize` runs the clip, bin and draw stages of `phong.render` (the same kernels) into a
`VisibilityTarget`, for users who want fragments rather than colours, and for tests.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from phong.errors import InputError
from phong.raster.bin import bin_stage
from phong.raster.clip import clip_stage
from phong.raster.state import CULL, MAX_SAMPLE_EXTENT, raster_state
from phong.raster.targets import draw_stage, visibility_target


@dataclass(frozen=True)
class Fragments:
    """What the shader reads from the rasterizer, one entry per sample, top row first.

    face_id : (H, W) int32 index of the visible face, -1 where empty
    depth : (H, W) float32 window depth in [0, 1] (1.0 where empty)
    bary : (H, W, 3) float32 perspective-correct barycentrics of the visible face
    """

    face_id: np.ndarray
    depth: np.ndarray
    bary: np.ndarray


def rasterize(clip: np.ndarray, faces: np.ndarray, width: int, height: int,
              cull: str = "none", front_ccw: bool = True) -> Fragments:
    """Clip, set up and rasterize triangles given in clip coordinates.

    Parameters
    ----------
    clip : (V, 4) float clip-space vertices (x, y, z, w), as after the projection matrix
    faces : (F, 3) int vertex indices, drawn in order (GL_LESS: the first drawn wins ties)
    width, height : the sample grid (viewport covering NDC [-1, 1]^2)
    cull : 'none' | 'back' | 'front' | 'front_and_back'; front faces are CCW in window space
        unless front_ccw is False

    Notes
    -----
    Vertices snap to 1/256 of a sample; pixel centres sit at half-integers; coverage uses
    exact integer edge functions with the top-left rule, so a shared edge is drawn once.
    """
    clip = np.asarray(clip)
    faces = np.asarray(faces)
    if clip.ndim != 2 or clip.shape[1] != 4 or not np.issubdtype(clip.dtype, np.number):
        raise InputError(f"clip has shape {clip.shape}, dtype {clip.dtype}; expected (V, 4) "
                         "numbers", where="argument clip")
    if faces.ndim != 2 or faces.shape[1] != 3 or not (
            np.issubdtype(faces.dtype, np.integer) or faces.size == 0):
        raise InputError(f"faces has shape {faces.shape}, dtype {faces.dtype}; expected (F, 3) "
                         "integers", where="argument faces")
    if faces.size and (faces.min() < 0 or faces.max() >= clip.shape[0]):
        raise InputError(f"faces index missing vertices (indices {faces.min()}..{faces.max()}, "
                         f"{clip.shape[0]} vertices)", where="argument faces")
    clip = np.ascontiguousarray(clip, dtype=np.float64)
    faces = np.ascontiguousarray(faces, dtype=np.int32)
    if not np.isfinite(clip).all():
        raise InputError("clip has NaN or infinite coordinates", where="argument clip")
    for key, v in (("width", width), ("height", height)):
        if not isinstance(v, (int, np.integer)) or isinstance(v, bool):
            raise InputError(f"{key} = {v!r}; expected a whole number", where=f"argument {key}")
    if not (1 <= width <= MAX_SAMPLE_EXTENT and 1 <= height <= MAX_SAMPLE_EXTENT):
        raise InputError(f"size {width}x{height}; expected 1..{MAX_SAMPLE_EXTENT} per axis")
    if cull not in CULL:
        raise InputError(f"cull {cull!r}; expected one of {', '.join(CULL)}", where="argument cull")

    state = raster_state(width, height, cull=CULL[cull], front_ccw=front_ccw)
    setup = clip_stage(clip, faces, state)
    target = visibility_target(width, height)
    draw_stage(setup, bin_stage(setup, width, height), state, None, target)
    return Fragments(target.face_id, target.depth, target.bary)
