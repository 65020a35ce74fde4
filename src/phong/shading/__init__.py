"""Shading models by name: where the illumination equation is evaluated (see `models`)."""

from phong.shading.models import SHADING_MODELS, ShadingModel, register_shading

__all__ = ["SHADING_MODELS", "ShadingModel", "register_shading"]
