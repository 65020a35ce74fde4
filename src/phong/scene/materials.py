"""Materials: the coefficients of the Phong / OpenGL lighting equation.

Defaults are OpenGL's (glMaterial): ambient (0.2, 0.2, 0.2), diffuse (0.8, 0.8, 0.8),
specular (0, 0, 0), emission (0, 0, 0), shininess 0.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from phong.errors import InputError
from phong.scene._checks import RGB, number, vector3
from phong.scene._frozen import Replaceable

__all__ = ["DEFAULT_MATERIAL", "RGB", "Material"]


@dataclass(frozen=True)
class Material(Replaceable):
    """Material colours (linear RGB) and exponents.

    ambient, diffuse, specular, emission : RGB, the a_cm, d_cm, s_cm, e_cm of GL 2.1 §2.14.1
    shininess : s_rm, the specular exponent n (any value >= 0)
    reflective, transmissive : kr·C_r and kt·C_t of the global model (ray tracing)
    ior : index of refraction for transmission
    texture : path of a diffuse texture image, or None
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
    texture: str | None = None
    name: str = "default"
    extra: dict[str, Any] = field(default_factory=dict, compare=False)

    def __post_init__(self) -> None:
        for key in ("ambient", "diffuse", "specular", "emission"):
            object.__setattr__(self, key, vector3(key, getattr(self, key)))
        for key in ("reflective", "transmissive"):
            object.__setattr__(self, key, vector3(key, getattr(self, key), lo=0.0))
        object.__setattr__(self, "shininess", number("shininess", self.shininess, lo=0.0))
        object.__setattr__(self, "ior", number("ior", self.ior, lo=0.0, lo_open=True))
        if self.texture is not None and not isinstance(self.texture, str):
            raise InputError(f"texture = {self.texture!r}; expected a file path or None",
                             where="key texture")


DEFAULT_MATERIAL = Material()
