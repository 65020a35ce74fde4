"""Shadow settings: the S_i term of ``I = ka·Ia + Σ_i S_i·att_i·spot_i·(kd·Id_i + ks·Is_i)``.

A light casts shadows when its `Light.shadows` is True, or when it is None (not given) and
the scene's `ShadowSettings.enabled` is; the rasterizer then looks S_i up in shadow maps
(`phong.raster.shadows`), per sample under Phong shading, per vertex under Gouraud, per face
under flat; constant shading (one colour per object) is never shadowed.
"""

from __future__ import annotations

import numbers
from dataclasses import dataclass

from phong.errors import InputError
from phong.scene._checks import flag, number
from phong.scene._frozen import Replaceable

MAX_RESOLUTION = 16384
MAX_PCF = 15


@dataclass(frozen=True)
class ShadowSettings(Replaceable):
    """How shadow maps are made and read (a scene file's [shadows] table).

    enabled : whether lights that do not say (`Light.shadows` None) cast shadows
    resolution : texels along a map's side (each of a cube's six faces for point lights)
    pcf : percentage-closer filtering box, in texels: 0 one nearest texel (hard edges),
        1 a bilinear 2x2, 3, 5, ... wider (softer) boxes
    bias : constant depth bias, in texels (the world size of one map texel at the point)
    slope_bias : slope-scaled depth offset of the maps' triangles (glPolygonOffset's factor),
        per texel of the PCF box's reach, against acne on surfaces the light grazes
    normal_bias : the point looked up is moved this many texels along its normal, scaled
        by sin(θ)
    """

    enabled: bool = False
    resolution: int = 2048
    pcf: int = 3
    bias: float = 1.0
    slope_bias: float = 1.5
    normal_bias: float = 1.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "enabled", flag("enabled", self.enabled))
        for key, lo, hi in (("resolution", 16, MAX_RESOLUTION), ("pcf", 0, MAX_PCF)):
            v = getattr(self, key)
            if (isinstance(v, bool) or not isinstance(v, numbers.Integral)
                    or not lo <= int(v) <= hi):
                raise InputError(f"{key} = {v!r}; expected an integer in {lo}..{hi}",
                                 where=f"key {key}")
            object.__setattr__(self, key, int(v))
        if self.pcf > 0 and self.pcf % 2 == 0:
            raise InputError(f"pcf = {self.pcf}; expected 0 (hard) or an odd box width "
                             "(1, 3, 5, ...)", where="key pcf")
        need = 2 * (max(self.pcf - 1, 0) // 2 + 3) + 8  # the maps keep a PCF margin free
        if self.resolution < need:
            raise InputError(f"resolution = {self.resolution} leaves no room for a pcf = "
                             f"{self.pcf} box at the maps' edges; expected >= {need}",
                             where="key resolution")
        for key in ("bias", "slope_bias", "normal_bias"):
            object.__setattr__(self, key, number(key, getattr(self, key), lo=0.0, hi=1e6))

    def casts(self, light_shadows: bool | None) -> bool:
        """Whether a light whose `shadows` is `light_shadows` casts shadows."""
        return self.enabled if light_shadows is None else bool(light_shadows)
