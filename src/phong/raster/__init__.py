"""The raster pipeline: vertex stage, clipping and set-up, binning, rasterization,
fragment shading and the output targets (see `pipeline`)."""

from phong.raster.visibility import Fragments, rasterize

__all__ = ["Fragments", "rasterize"]
