"""Light sources and the light model, with OpenGL's defaults (glLight, glLightModel).

Positions and directions are given in world space and moved into view space when packed
for the kernels (lighting happens in eye space, as in GL: `phong.lighting.layout`); a light
with ``space="view"`` is given in view space already and moves with the camera (a headlight).

Defaults are GL's light 0 for every light (white diffuse and specular), in Python and in
scene files alike; only `phong.gl` gives GL_LIGHT1..7 GL's black.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

import numpy as np

from phong.errors import InputError
from phong.scene._checks import RGB, flag, number, vector3
from phong.scene._frozen import Replaceable

LIGHT_TYPES = ("directional", "point", "spot")
LIGHT_SPACES = ("world", "view")


class _Unset(tuple):
    """A default value not given by the caller (so `Light` can tell its type from what was)."""


class _UnsetNumber(float):
    """A default number not given by the caller."""


def _given(value) -> bool:
    return not isinstance(value, _Unset | _UnsetNumber)


@dataclass(frozen=True)
class Light(Replaceable):
    """One light: directional (towards the light), point, or spot.

    type : left out, it follows from what is given, as in a scene file: spot keys make a
        spot light, a position a point light, else directional; a directional light given
        a position, another a direction, or a non-spot light given spot keys is refused
    attenuation : (k0, k1, k2), att = 1 / (k0 + k1·d + k2·d²); (0, 0, 1) is the inverse square law
    spot_cutoff : degrees in [0, 90], or 180 for no cone; spot_exponent in [0, 128]
    shadows : True or False: whether the light casts shadows (S_i from a shadow map); None
        (the default): as the scene's `ShadowSettings.enabled` says
    space : "world" (the default) or "view": the frame of position, direction and
        spot_direction; a view-space light is attached to the camera (eye at the origin,
        looking down -Z), e.g. a headlight: Light(type="point", position=(0, 0, 0), space="view")
    """

    type: str = ""
    position: tuple[float, float, float] = _Unset((0.0, 0.0, 1.0))
    direction: tuple[float, float, float] = _Unset((0.0, 0.0, 1.0))
    ambient: RGB = (0.0, 0.0, 0.0)
    diffuse: RGB = (1.0, 1.0, 1.0)
    specular: RGB = (1.0, 1.0, 1.0)
    attenuation: tuple[float, float, float] = (1.0, 0.0, 0.0)
    spot_direction: tuple[float, float, float] = _Unset((0.0, 0.0, -1.0))
    spot_cutoff: float = _UnsetNumber(180.0)
    spot_exponent: float = _UnsetNumber(0.0)
    shadows: bool | None = None
    space: str = "world"

    def __post_init__(self) -> None:
        if self.type != "" and self.type not in LIGHT_TYPES:
            raise InputError(f"light type {self.type!r}; expected one of {', '.join(LIGHT_TYPES)}",
                             where="key type")
        if self.space not in LIGHT_SPACES:
            raise InputError(f"light space {self.space!r}; expected one of "
                             f"{', '.join(LIGHT_SPACES)}", where="key space")
        for key in ("ambient", "diffuse", "specular"):
            object.__setattr__(self, key, vector3(key, getattr(self, key)))
        for key in ("position", "direction", "spot_direction"):
            if _given(getattr(self, key)):  # a default stays marked as one (for replace)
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
        if _given(self.spot_cutoff):
            object.__setattr__(self, "spot_cutoff", c)
        if _given(self.spot_exponent):
            object.__setattr__(self, "spot_exponent",
                               number("spot_exponent", self.spot_exponent, lo=0.0, hi=128.0))
        if self.shadows is not None:
            object.__setattr__(self, "shadows", flag("shadows", self.shadows))
        self._infer_type()
        if self.type == "directional" and not any(self.direction):
            raise InputError("direction [0, 0, 0]; expected a non-zero vector",
                             where="key direction")
        if self.type == "spot" and not any(self.spot_direction):
            raise InputError("spot_direction [0, 0, 0]; expected a non-zero vector",
                             where="key spot_direction")

    def _infer_type(self) -> None:
        """The type from the keys given, when left out; refuse keys of another type given
        values other than their defaults (so that a light's full field list, as
        `dataclasses.asdict` writes it, makes the same light again)."""
        spot = ("spot_direction", "spot_cutoff", "spot_exponent")
        kind = self.type
        if kind == "":
            kind = ("spot" if any(_given(getattr(self, k)) for k in spot)
                    else "point" if _given(self.position) else "directional")
            object.__setattr__(self, "type", kind)
        spot_keys = [k for k in spot if self._conflicts(k)]
        if kind == "directional" and self._conflicts("position"):
            raise InputError("a directional light has a direction (towards the light), not a "
                             "position; expected direction = [x, y, z] or type = \"point\"",
                             where="key position")
        if kind != "directional" and self._conflicts("direction"):
            raise InputError(f"a {kind} light has a position, not a direction; expected "
                             "position = [x, y, z] or type = \"directional\"",
                             where="key direction")
        if kind != "spot" and spot_keys:
            raise InputError(f"{spot_keys[0]} belongs to spot lights, but this light is {kind}; "
                             "expected type = \"spot\" or no spot keys",
                             where=f"key {spot_keys[0]}")

    def _conflicts(self, key: str) -> bool:
        """Whether `key` was given a value other than its default."""
        return _given(getattr(self, key)) and getattr(self, key) != _DEFAULTS[key]

    def replace(self, **changes: Any) -> Light:
        """A copy with `changes` applied and checked; a new type drops the keys of the old
        one not given again (a point light's position when it becomes directional)."""
        kind = changes.get("type", self.type)
        if kind != self.type:
            for key, kinds in _KEYS_OF_TYPES.items():
                if kind not in kinds and key not in changes:
                    changes[key] = _DEFAULTS[key]
        return super().replace(**changes)

    def position4(self) -> np.ndarray:
        """GL's homogeneous position: (direction, 0) or (position, 1), in `space`."""
        if self.type == "directional":
            return np.array([*self.direction, 0.0])
        return np.array([*self.position, 1.0])


_DEFAULTS = {f.name: f.default for f in dataclasses.fields(Light)}
# which type each type-specific key belongs to ("spot" uses position as a point light does)
_KEYS_OF_TYPES = {"position": {"point", "spot"}, "direction": {"directional"},
                  "spot_direction": {"spot"}, "spot_cutoff": {"spot"}, "spot_exponent": {"spot"}}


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
