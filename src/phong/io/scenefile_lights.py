"""Scene files' [[lights]], [light_model] and [shadows] tables, read into `Light`,
`LightModel` and `ShadowSettings`.

A key left out takes the Python type's default (one set of defaults: every light is white,
GL's light 0, unless it says otherwise; `phong.gl` alone keeps GL_LIGHT1..7 black).
"""

from __future__ import annotations

from phong.errors import InputError
from phong.io.scenefile_tables import TableReader, qualify
from phong.scene.lights import LIGHT_SPACES, LIGHT_TYPES, Light, LightModel
from phong.scene.shadowing import ShadowSettings

MODEL_KEYS = {"ambient", "local_viewer", "two_side", "separate_specular"}
LIGHT_KEYS = {"type", "position", "direction", "ambient", "diffuse", "specular", "attenuation",
              "spot_direction", "spot_cutoff", "spot_exponent", "shadows", "space",
              "area", "area_u", "area_v", "area_radius", "area_samples"}
SHADOW_KEYS = {"enabled", "resolution", "pcf", "bias", "slope_bias", "normal_bias"}
_MODEL = LightModel()
_SHADOWS = ShadowSettings()

def read_light(r: TableReader) -> Light:
    """One [[lights]] table: the keys it gives, read by their kind, then `Light`'s own rules
    (its type, when not given, follows from its keys: spot keys make a spot light, a
    position a point light, else directional; keys of another type are refused; an area's
    keys are checked there too, so that a file and Python give one message)."""
    kw: dict = {}
    if r.has("type"):
        kw["type"] = r.string("type", None, LIGHT_TYPES)
    for key in ("position", "direction", "ambient", "diffuse", "specular", "spot_direction",
                "area_u", "area_v"):
        if r.has(key):
            kw[key] = r.vector(key)
    if r.has("attenuation"):
        kw["attenuation"] = r.vector("attenuation", lo=0.0)
    if r.has("spot_cutoff"):
        kw["spot_cutoff"] = r.number("spot_cutoff")
    if r.has("spot_exponent"):
        kw["spot_exponent"] = r.number("spot_exponent", lo=0.0, hi=128.0)
    if r.has("shadows"):
        kw["shadows"] = r.boolean("shadows")
    if r.has("space"):
        kw["space"] = r.string("space", None, LIGHT_SPACES)
    if r.has("area"):
        kw["area"] = r.string("area")  # its shapes, and "" for none, checked by `Light`
    if r.has("area_radius"):
        kw["area_radius"] = r.number("area_radius")
    if r.has("area_samples"):
        kw["area_samples"] = r.integer("area_samples")
    try:
        return Light(**kw)
    except InputError as e:
        raise qualify(e, r.source, r.path) from None

def read_light_model(r: TableReader) -> LightModel:
    """The [light_model] table."""
    return LightModel(ambient=r.vector("ambient", _MODEL.ambient),
                      local_viewer=r.boolean("local_viewer", _MODEL.local_viewer),
                      two_side=r.boolean("two_side", _MODEL.two_side),
                      separate_specular=r.boolean("separate_specular", _MODEL.separate_specular))

def read_shadows(r: TableReader) -> ShadowSettings:
    """The [shadows] table: the scene-wide default of lights that do not say (`enabled`)
    and how the maps are made and read."""
    try:
        return ShadowSettings(
            enabled=r.boolean("enabled", _SHADOWS.enabled),
            resolution=r.integer("resolution", _SHADOWS.resolution, lo=16),
            pcf=r.integer("pcf", _SHADOWS.pcf, lo=0),
            bias=r.number("bias", _SHADOWS.bias, lo=0.0),
            slope_bias=r.number("slope_bias", _SHADOWS.slope_bias, lo=0.0),
            normal_bias=r.number("normal_bias", _SHADOWS.normal_bias, lo=0.0))
    except InputError as e:
        raise qualify(e, r.source, r.path) from None
