"""Textures: images with their mip pyramids, sampler state, the packer that hands a frame's
textures to the kernels, and environment maps. The sampling kernels are in
`phong._kernels.texture`."""

from phong.texture.atlas import Sampler, TextureData, pack_textures
from phong.texture.environment import Environment, EnvironmentData
from phong.texture.images import Texture, mip_levels, srgb_to_linear

__all__ = ["Environment", "EnvironmentData", "Sampler", "Texture", "TextureData", "mip_levels",
           "pack_textures", "srgb_to_linear"]
