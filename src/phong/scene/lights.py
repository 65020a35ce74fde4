"""Light sources and the light model, with OpenGL's defaults (glLight, glLightModel).

Positions and directions are given in world space and moved into view space when packed
for the kernels (lighting happens in eye space, as in GL).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from phong._kernels.lighting import LIGHT_SIZE, MODEL_SIZE
from phong.errors import InputError
from phong.scene.materials import RGB, _rgb

LIGHT_TYPES = ("directional", "point", "spot")


@dataclass(frozen=True)
class Light:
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
        for key in ("ambient", "diffuse", "specular"):
            object.__setattr__(self, key, _rgb(getattr(self, key)))
        if self.type not in LIGHT_TYPES:
            raise InputError(f"light type {self.type!r}; expected one of {', '.join(LIGHT_TYPES)}",
                             where="key type")
        att = tuple(float(a) for a in self.attenuation)
        if len(att) != 3 or min(att) < 0.0 or not all(map(math.isfinite, att)):
            raise InputError(f"attenuation {list(self.attenuation)}; expected 3 values >= 0",
                             where="key attenuation")
        if sum(att) == 0.0:
            raise InputError("attenuation [0, 0, 0] divides by zero; expected a term > 0",
                             where="key attenuation")
        object.__setattr__(self, "attenuation", att)
        c = float(self.spot_cutoff)
        if not (0.0 <= c <= 90.0 or c == 180.0):
            raise InputError(f"spot_cutoff = {c}; expected degrees in [0, 90] or 180",
                             where="key spot_cutoff")
        e = float(self.spot_exponent)
        if not 0.0 <= e <= 128.0:
            raise InputError(f"spot_exponent = {e}; expected a value in [0, 128]",
                             where="key spot_exponent")
        if self.type == "directional" and not np.any(self.direction):
            raise InputError("direction [0, 0, 0]; expected a non-zero vector",
                             where="key direction")
        if self.type == "spot" and not np.any(self.spot_direction):
            raise InputError("spot_direction [0, 0, 0]; expected a non-zero vector",
                             where="key spot_direction")

    def position4(self) -> np.ndarray:
        """GL's homogeneous position: (direction, 0) or (position, 1), world space."""
        if self.type == "directional":
            return np.array([*self.direction, 0.0])
        return np.array([*self.position, 1.0])


@dataclass(frozen=True)
class LightModel:
    """glLightModel: global ambient a_cs, local viewer, two-sided lighting, separate specular."""

    ambient: RGB = (0.2, 0.2, 0.2)
    local_viewer: bool = False
    two_side: bool = False
    separate_specular: bool = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "ambient", _rgb(self.ambient))


def pack_light(light: Light, view_from_world: np.ndarray) -> np.ndarray:
    """One kernel light row (see `phong._kernels.lighting`), in view space."""
    row = np.zeros(LIGHT_SIZE, dtype=np.float64)
    row[0:3], row[3:6], row[6:9] = light.ambient, light.diffuse, light.specular
    p = view_from_world @ light.position4()
    if p[3] != 0.0:
        row[9:12], row[12] = p[:3] / p[3], 1.0
    else:
        n = np.linalg.norm(p[:3])
        row[9:12], row[12] = (p[:3] / n if n > 0 else p[:3]), 0.0
    is_spot = light.type == "spot" and light.spot_cutoff != 180.0
    d = view_from_world[:3, :3] @ np.asarray(light.spot_direction, dtype=np.float64)
    n = np.linalg.norm(d)
    row[13:16] = d / n if n > 0 else d
    row[16] = light.spot_exponent
    row[17] = math.cos(math.radians(light.spot_cutoff)) if is_spot else -1.0
    row[18] = 1.0 if is_spot else 0.0
    row[19:22] = light.attenuation
    if light.type == "directional":
        row[19:22] = (1.0, 0.0, 0.0)
    return row


def pack_lights(lights: list[Light], view_from_world: np.ndarray) -> np.ndarray:
    """(L, LIGHT_SIZE) float32 rows in view space."""
    rows = [pack_light(li, view_from_world) for li in lights]
    if not rows:
        return np.zeros((0, LIGHT_SIZE), dtype=np.float32)
    return np.ascontiguousarray(np.array(rows, dtype=np.float32))


SPECULAR_FORMS = {"blinn": 0.0, "phong": 1.0}


def pack_model(model: LightModel, specular: str, clamp: bool) -> np.ndarray:
    """(MODEL_SIZE,) float32 light-model row."""
    row = np.zeros(MODEL_SIZE, dtype=np.float32)
    row[0:3] = model.ambient
    row[3] = float(model.local_viewer)
    row[4] = float(model.two_side)
    row[5] = float(model.separate_specular)
    row[6] = SPECULAR_FORMS[specular]
    row[7] = float(clamp)
    row[8] = 1.0  # normalise interpolated / transformed normals
    return row
