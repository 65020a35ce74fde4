"""Light sources and the light model, with OpenGL's defaults (glLight, glLightModel).

Positions and directions are given in world space and moved into view space when packed
for the kernels (lighting happens in eye space, as in GL: `phong.lighting.layout`); a light
with ``space="view"`` is given in view space already and moves with the camera (a headlight).

Defaults are GL's light 0 for every light (white diffuse and specular), in Python and in
scene files alike; only `phong.gl` gives GL_LIGHT1..7 GL's black.
"""

from __future__ import annotations

import dataclasses
import numbers
from dataclasses import dataclass
from typing import Any

import numpy as np

from phong.errors import InputError
from phong.scene._checks import RGB, flag, number, vector3
from phong.scene._frozen import Replaceable

LIGHT_TYPES = ("directional", "point", "spot")
LIGHT_SPACES = ("world", "view")
AREA_SHAPES = ("rectangle", "sphere")  # and "", a point
AREA_SAMPLES_MAX = 4096
# the keys of each area shape (area_samples belongs to both)
_AREA_KEYS = {"rectangle": ("area_u", "area_v"), "sphere": ("area_radius",)}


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
    area : "" (the default, a point), "rectangle" or "sphere": a point or spot light's
        emitting area, centred on `position`, for the ray tracer's soft shadows: S_i is the
        fraction of `area_samples` shadow rays to points on the area that are unblocked
        (the lighting direction L and the attenuation distance stay those of `position`).
        The rasterizer and `phong.gl` light an area light as a point light at `position`,
        and its shadow maps are hard; refused on a directional light
    area_u, area_v : a rectangle's two edge vectors (both required, non-zero, not
        parallel), in `space` as position is: corners position ± area_u/2 ± area_v/2
    area_radius : a sphere's radius, > 0 (required for a sphere)
    area_samples : shadow rays per hit for an area light, a whole number in 1..4096
        (default 16), stratified over the area; keys of the other shape, or any area key
        without an area, are refused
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
    area: str = ""
    area_u: tuple[float, float, float] = _Unset((0.0, 0.0, 0.0))
    area_v: tuple[float, float, float] = _Unset((0.0, 0.0, 0.0))
    area_radius: float = _UnsetNumber(0.0)
    area_samples: int = 16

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
        self._check_area()

    def _check_area(self) -> None:
        """The area keys: each value by its kind, then the keys the shape has (a default
        value of another shape's key is no conflict, as for the type's keys)."""
        if not isinstance(self.area, str) or self.area not in ("", *AREA_SHAPES):
            raise InputError(f"light area {self.area!r}; expected one of "
                             f"{', '.join(AREA_SHAPES)} (or \"\", a point light)",
                             where="key area")
        for key in ("area_u", "area_v"):
            if _given(getattr(self, key)):
                object.__setattr__(self, key, vector3(key, getattr(self, key)))
        if _given(self.area_radius):
            object.__setattr__(self, "area_radius", number("area_radius", self.area_radius))
        n = self.area_samples
        if isinstance(n, (bool, np.bool_)) or not isinstance(n, numbers.Integral):
            raise InputError(f"area_samples = {n!r} is {type(n).__name__}; expected a whole "
                             f"number in 1..{AREA_SAMPLES_MAX}", where="key area_samples")
        if not 1 <= n <= AREA_SAMPLES_MAX:
            raise InputError(f"area_samples = {n} is out of range; expected a whole number in "
                             f"1..{AREA_SAMPLES_MAX}", where="key area_samples")
        object.__setattr__(self, "area_samples", int(n))
        if self.area == "":
            keys = [k for k in ("area_u", "area_v", "area_radius", "area_samples")
                    if self._conflicts(k)]
            if keys:
                raise InputError(f"{keys[0]} belongs to area lights, but this light has no "
                                 "area; expected area = \"rectangle\" or \"sphere\", or no "
                                 f"{keys[0]}", where=f"key {keys[0]}")
            return
        if self.type == "directional":
            raise InputError("a directional light has no area (it is infinitely far); "
                             "expected a point or spot light (position = [x, y, z]) or no area",
                             where="key area")
        other = next(s for s in AREA_SHAPES if s != self.area)
        for key in _AREA_KEYS[other]:
            if self._conflicts(key):
                raise InputError(f"{key} belongs to a {other} area, but this light's area is "
                                 f"a {self.area}; expected area = \"{other}\" or no {key}",
                                 where=f"key {key}")
        if self.area == "sphere":
            if not _given(self.area_radius):
                raise InputError("area_radius missing; a sphere area needs its radius, "
                                 "expected area_radius > 0", where="key area_radius")
            if not self.area_radius > 0.0:
                raise InputError(f"area_radius = {self.area_radius}; expected a radius > 0",
                                 where="key area_radius")
            return
        for key in ("area_u", "area_v"):
            if not _given(getattr(self, key)):
                raise InputError(f"{key} missing; a rectangle area needs its two edge vectors, "
                                 f"expected {key} = [x, y, z]", where=f"key {key}")
            if not any(getattr(self, key)):
                raise InputError(f"{key} [0, 0, 0]; expected a non-zero edge vector",
                                 where=f"key {key}")
        u, v = np.asarray(self.area_u), np.asarray(self.area_v)
        # relative to the edges' lengths (float32 rounding apart): a sliver is parallel
        if np.linalg.norm(np.cross(u, v)) <= 1e-6 * np.linalg.norm(u) * np.linalg.norm(v):
            raise InputError(f"area_u {list(self.area_u)} and area_v {list(self.area_v)} are "
                             "parallel; expected two edges that span a rectangle",
                             where="key area_v")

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
        area = changes.get("area", self.area)
        if area != self.area:  # likewise a new area shape drops the old one's keys
            keep = _AREA_KEYS.get(area, ()) + (("area_samples",) if area else ())
            for key in ("area_u", "area_v", "area_radius", "area_samples"):
                if key not in keep and key not in changes:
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
                  "spot_direction": {"spot"}, "spot_cutoff": {"spot"}, "spot_exponent": {"spot"},
                  **{k: {"point", "spot"} for k in ("area", "area_u", "area_v", "area_radius",
                                                    "area_samples")}}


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
