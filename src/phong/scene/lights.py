"""Light sources and the light model, with OpenGL's defaults (glLight, glLightModel).

Positions and directions are given in world space and moved into view space when packed
for the kernels (lighting happens in eye space, as in GL: `phong.lighting.layout`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from phong.errors import InputError
from phong.scene._checks import RGB, flag, number, vector3
from phong.scene._frozen import Replaceable

LIGHT_TYPES = ("directional", "point", "spot")


@dataclass(frozen=True)
class Light(Replaceable):
    """One light: directional (towards the light), point, or spot.

    attenuation : (k0, k1, k2), att = 1 / (k0 + k1·d + k2·d²); (0, 0, 1) is the inverse square law
    spot_cutoff : degrees in [0, 90], or 180 for no cone; spot_exponent in [0, 128]
    """

    type: str = "directional"
    position: tuple[float, float, float] = (0.0, 0.0, 1.0)
    direction: tuple[float, float, float] = (0.0, 0.0, 1.0)
    ambient: RGB = (0.0, 0.0, 0.0)
    diffuse: RGB = (1.0, 1.0, 1.0)
    specular: RGB = (1.0, 1.0, 1.0)
    attenuation: tuple[float, float, float] = (1.0, 0.0, 0.0)
    spot_direction: tuple[float, float, float] = (0.0, 0.0, -1.0)
    spot_cutoff: float = 180.0
    spot_exponent: float = 0.0
    shadows: bool = False

    def __post_init__(self) -> None:
        if self.type not in LIGHT_TYPES:
            raise InputError(f"light type {self.type!r}; expected one of {', '.join(LIGHT_TYPES)}",
                             where="key type")
        for key in ("ambient", "diffuse", "specular"):
            object.__setattr__(self, key, vector3(key, getattr(self, key)))
        for key in ("position", "direction", "spot_direction"):
            object.__setattr__(self, key, vector3(key, getattr(self, key)))
        att = vector3("attenuation", self.attenuation, lo=0.0)
        if sum(att) == 0.0:
            raise InputError("attenuation [0, 0, 0] divides by zero; expected a term > 0",
                             where="key attenuation")
        object.__setattr__(self, "attenuation", att)
        c = number("spot_cutoff", self.spot_cutoff)
        if not (0.0 <= c <= 90.0 or c == 180.0):
            raise InputError(f"spot_cutoff = {c}; expected degrees in [0, 90] or 180",
                             where="key spot_cutoff")
        object.__setattr__(self, "spot_cutoff", c)
        object.__setattr__(self, "spot_exponent",
                           number("spot_exponent", self.spot_exponent, lo=0.0, hi=128.0))
        object.__setattr__(self, "shadows", flag("shadows", self.shadows))
        if self.type == "directional" and not any(self.direction):
            raise InputError("direction [0, 0, 0]; expected a non-zero vector",
                             where="key direction")
        if self.type == "spot" and not any(self.spot_direction):
            raise InputError("spot_direction [0, 0, 0]; expected a non-zero vector",
                             where="key spot_direction")

    def position4(self) -> np.ndarray:
        """GL's homogeneous position: (direction, 0) or (position, 1), world space."""
        if self.type == "directional":
            return np.array([*self.direction, 0.0])
        return np.array([*self.position, 1.0])


@dataclass(frozen=True)
class LightModel(Replaceable):
    """glLightModel: global ambient a_cs, local viewer, two-sided lighting, separate specular."""

    ambient: RGB = (0.2, 0.2, 0.2)
    local_viewer: bool = False
    two_side: bool = False
    separate_specular: bool = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "ambient", vector3("ambient", self.ambient))
        for key in ("local_viewer", "two_side", "separate_specular"):
            object.__setattr__(self, key, flag(key, getattr(self, key)))
