"""Materials: the coefficients of the Phong / OpenGL lighting equation.

Defaults are OpenGL's (glMaterial): ambient (0.2, 0.2, 0.2), diffuse (0.8, 0.8, 0.8),
specular (0, 0, 0), emission (0, 0, 0), shininess 0.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any

from phong.errors import InputError
from phong.scene._checks import RGB, number, vector3
from phong.scene._frozen import Replaceable
from phong.texture.images import Texture

__all__ = ["DEFAULT_MATERIAL", "MAP_KEYS", "RGB", "TEXTURE_CHOICES", "Material"]

# the material's image maps, in the order the MTL spec lists them
MAP_KEYS = ("texture", "specular_map", "shininess_map", "alpha_map", "emission_map",
            "normal_map", "bump_map")
TEXTURE_CHOICES = {"texture_env": ("modulate", "decal", "replace"),
                   "texture_filter": ("nearest", "bilinear", "trilinear"),
                   "texture_wrap": ("repeat", "clamp", "mirror")}


@dataclass(frozen=True)
class Material(Replaceable):
    """Material colours (linear RGB) and exponents.

    ambient, diffuse, specular, emission : RGB, the a_cm, d_cm, s_cm, e_cm of GL 2.1 §2.14.1
    shininess : s_rm, the specular exponent n (any value >= 0)
    reflective, transmissive : kr·C_r and kt·C_t of the global model (ray tracing)
    ior : index of refraction for transmission
    absorption : Beer-Lambert's sigma_a per channel, per scene unit (>= 0): light that
        travels a distance d inside the medium this material bounds keeps exp(-sigma_a·d)
        (ray tracing; sigma_a = -ln(f) keeps the fraction f over one unit)
    Each map is a file path (str or os.PathLike, kept as a str), a `phong.texture.Texture`
    (how glTF's embedded images and NumPy arrays arrive), or None.
    texture : the diffuse colour map (MTL map_Kd, glTF baseColorTexture), or None; its
        alpha channel is the fragment's alpha
    specular_map, shininess_map, alpha_map, emission_map : the map_Ks, map_Ns, map_d (cut
        out below 0.5) and map_Ke images, or None
    normal_map : a tangent-space normal map (MTL norm, glTF normalTexture), or None
    bump_map : a height map (MTL bump / map_Bump), or None; bump_scale : its -bm strength
    texture_env : how the texel combines with the lit colour, GL's texture environment:
        'modulate' (default), 'decal' or 'replace'
    texture_filter : 'nearest', 'bilinear' or 'trilinear' (mipmapped, the default)
    texture_wrap : 'repeat' (default), 'clamp' (to edge) or 'mirror' (mirrored repeat)
    name : for messages and `phong info`
    extra : every other key a file gave (MTL's Ni, d, Tr, Tf, illum, map_*), kept as read
    """

    ambient: RGB = (0.2, 0.2, 0.2)
    diffuse: RGB = (0.8, 0.8, 0.8)
    specular: RGB = (0.0, 0.0, 0.0)
    emission: RGB = (0.0, 0.0, 0.0)
    shininess: float = 0.0
    reflective: RGB = (0.0, 0.0, 0.0)
    transmissive: RGB = (0.0, 0.0, 0.0)
    ior: float = 1.0
    absorption: RGB = (0.0, 0.0, 0.0)
    texture: str | Texture | None = None
    specular_map: str | Texture | None = None
    shininess_map: str | Texture | None = None
    alpha_map: str | Texture | None = None
    emission_map: str | Texture | None = None
    normal_map: str | Texture | None = None
    bump_map: str | Texture | None = None
    bump_scale: float = 1.0
    texture_env: str = "modulate"
    texture_filter: str = "trilinear"
    texture_wrap: str = "repeat"
    name: str = "default"
    extra: dict[str, Any] = field(default_factory=dict, compare=False)

    def __post_init__(self) -> None:
        for key in ("ambient", "diffuse", "specular", "emission"):
            object.__setattr__(self, key, vector3(key, getattr(self, key)))
        for key in ("reflective", "transmissive", "absorption"):
            object.__setattr__(self, key, vector3(key, getattr(self, key), lo=0.0))
        object.__setattr__(self, "shininess", number("shininess", self.shininess, lo=0.0))
        object.__setattr__(self, "ior", number("ior", self.ior, lo=0.0, lo_open=True))
        for key in MAP_KEYS:
            value = getattr(self, key)
            if isinstance(value, os.PathLike):
                object.__setattr__(self, key, value := os.fspath(value))
            if value is not None and not isinstance(value, str | Texture):
                raise InputError(f"{key} = {value!r}; expected a file path, a Texture or None",
                                 where=f"key {key}")
        object.__setattr__(self, "bump_scale", number("bump_scale", self.bump_scale))
        for key, allowed in TEXTURE_CHOICES.items():
            if getattr(self, key) not in allowed:
                raise InputError(f"{key} = {getattr(self, key)!r}; expected one of "
                                 f"{', '.join(allowed)}", where=f"key {key}")

    def maps(self) -> dict[str, str | Texture]:
        """{field: path or Texture} of the image maps this material names."""
        return {k: getattr(self, k) for k in MAP_KEYS if getattr(self, k) is not None}


DEFAULT_MATERIAL = Material()
