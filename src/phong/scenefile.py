"""Scene files: TOML, or JSON with the same keys (DESIGN.md, "Scene files").

Every key is checked: an unknown key, a wrong type or an out-of-range value raises an
`InputError` naming the file and the key (``lights[1].spot_cutoff``), and what was expected.
Paths are relative to the scene file.
"""

from __future__ import annotations

import json
import math
import tomllib
from pathlib import Path
from typing import Any

from phong.camera import Camera
from phong.errors import InputError
from phong.lights import LIGHT_TYPES, Light, LightModel
from phong.materials import Material
from phong.scene import Object, RenderSettings, Scene, transform_matrix

RENDER_KEYS = {"width", "height", "shading", "specular", "background", "method", "samples", "cull"}
CAMERA_KEYS = {"eye", "target", "up", "fov_y", "near", "far", "projection", "height"}
MODEL_KEYS = {"ambient", "local_viewer", "two_side", "separate_specular"}
LIGHT_KEYS = {"type", "position", "direction", "ambient", "diffuse", "specular", "attenuation",
              "spot_direction", "spot_cutoff", "spot_exponent", "shadows"}
MATERIAL_KEYS = {"ambient", "diffuse", "specular", "emission", "shininess", "reflective",
                 "transmissive", "ior", "texture"}
OBJECT_KEYS = {"mesh", "segments", "material", "back_material", "translate", "rotate", "scale",
               "crease_angle", "name", "radius", "size", "height", "major_radius",
               "minor_radius", "subdivision", "caps"}
PRIMITIVE_PARAMS = {"segments", "radius", "size", "height", "major_radius", "minor_radius",
                    "subdivision", "caps"}
TOP_KEYS = {"render", "camera", "light_model", "lights", "materials", "objects"}


class _Reader:
    """Typed access to one table, with the file and key path for messages."""

    def __init__(self, source: str, path: str, table: Any, allowed: set[str]):
        self.source, self.path = source, path
        if not isinstance(table, dict):
            self.fail(f"expected a table, got {type(table).__name__}")
        self.table = table
        for key in table:
            if key not in allowed:
                self.fail(f"unknown key {key!r}; expected one of {', '.join(sorted(allowed))}",
                          key)

    def where(self, key: str | None = None) -> str:
        full = f"{self.path}.{key}" if self.path and key else (key or self.path)
        return f"key {full}"

    def fail(self, message: str, key: str | None = None):
        raise InputError(message, source=self.source, where=self.where(key))

    def has(self, key: str) -> bool:
        return key in self.table

    def number(self, key: str, default=None, lo=None, hi=None, lo_open=False) -> float:
        if key not in self.table:
            return default
        v = self.table[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            self.fail(f"expected a number, got {v!r}", key)
        v = float(v)
        if not math.isfinite(v):
            self.fail(f"expected a finite number, got {v}", key)
        if lo is not None and (v < lo or (lo_open and v == lo)):
            self.fail(f"{v} is out of range; expected {'>' if lo_open else '>='} {lo}", key)
        if hi is not None and v > hi:
            self.fail(f"{v} is out of range; expected <= {hi}", key)
        return v

    def integer(self, key: str, default=None, lo=None) -> int:
        if key not in self.table:
            return default
        v = self.table[key]
        if isinstance(v, bool) or not isinstance(v, int):
            self.fail(f"expected a whole number, got {v!r}", key)
        if lo is not None and v < lo:
            self.fail(f"{v} is out of range; expected >= {lo}", key)
        return v

    def boolean(self, key: str, default=None) -> bool:
        if key not in self.table:
            return default
        v = self.table[key]
        if not isinstance(v, bool):
            self.fail(f"expected true or false, got {v!r}", key)
        return v

    def string(self, key: str, default=None, choices=None) -> str:
        if key not in self.table:
            return default
        v = self.table[key]
        if not isinstance(v, str):
            self.fail(f"expected a string, got {v!r}", key)
        if choices is not None and v not in choices:
            self.fail(f"{v!r}; expected one of {', '.join(choices)}", key)
        return v

    def vector(self, key: str, default=None, n: int = 3, lo=None) -> tuple[float, ...]:
        if key not in self.table:
            return default
        v = self.table[key]
        if not (isinstance(v, list) and len(v) == n and all(
                isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)):
            self.fail(f"expected a list of {n} numbers, got {v!r}", key)
        if not all(math.isfinite(x) for x in v):
            self.fail(f"expected finite numbers, got {v!r}", key)
        if lo is not None and min(v) < lo:
            self.fail(f"{v} has a value below {lo}; expected values >= {lo}", key)
        return tuple(float(x) for x in v)

    def file(self, key: str, base: Path) -> str | None:
        name = self.string(key)
        if name is None:
            return None
        p = (base / name).resolve()
        if not p.is_file():
            self.fail(f"file {name!r} not found (looked for {p})", key)
        return str(p)


def _read(path: Path) -> dict:
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError("scene file not found", source=str(path)) from None
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"cannot read scene file: {e}", source=str(path)) from None
    if path.suffix.lower() == ".json":
        try:
            data = json.loads(text)
        except json.JSONDecodeError as e:
            raise InputError(f"invalid JSON: {e.msg}", source=str(path),
                             where=f"line {e.lineno}") from None
    else:
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            raise InputError(f"invalid TOML: {e}", source=str(path)) from None
    if not isinstance(data, dict):
        raise InputError("expected a table of sections at the top level", source=str(path))
    return data


def _material(r: _Reader, base: Path, name: str) -> Material:
    return Material(
        ambient=r.vector("ambient", (0.2, 0.2, 0.2)),
        diffuse=r.vector("diffuse", (0.8, 0.8, 0.8)),
        specular=r.vector("specular", (0.0, 0.0, 0.0)),
        emission=r.vector("emission", (0.0, 0.0, 0.0)),
        shininess=r.number("shininess", 0.0, lo=0.0),
        reflective=r.vector("reflective", (0.0, 0.0, 0.0), lo=0.0),
        transmissive=r.vector("transmissive", (0.0, 0.0, 0.0), lo=0.0),
        ior=r.number("ior", 1.0, lo=0.0, lo_open=True),
        texture=r.file("texture", base),
        name=name,
    )


def _light(r: _Reader, index: int) -> Light:
    kind = r.string("type", None, LIGHT_TYPES)
    if kind is None:
        kind = ("spot" if r.has("spot_direction") or r.has("spot_cutoff")
                else "point" if r.has("position") else "directional")
    on = (1.0, 1.0, 1.0) if index == 0 else (0.0, 0.0, 0.0)  # GL: only light 0 is white
    if kind == "directional" and r.has("position"):
        r.fail("a directional light has a direction (towards the light), not a position",
               "position")
    if kind != "directional" and r.has("direction"):
        r.fail(f"a {kind} light has a position, not a direction", "direction")
    if kind != "spot":
        for key in ("spot_direction", "spot_cutoff", "spot_exponent"):
            if r.has(key):
                r.fail(f"{key} belongs to spot lights; this light is {kind}", key)
    cutoff = r.number("spot_cutoff", 180.0 if kind != "spot" else 45.0)
    if not (0.0 <= cutoff <= 90.0 or cutoff == 180.0):
        r.fail(f"{cutoff} is out of range; expected degrees in [0, 90] or 180", "spot_cutoff")
    att = r.vector("attenuation", (1.0, 0.0, 0.0), lo=0.0)
    if sum(att) == 0.0:
        r.fail("[0, 0, 0] divides by zero; expected at least one term > 0", "attenuation")
    direction = r.vector("direction", (0.0, 0.0, 1.0))
    if not any(direction):
        r.fail("expected a non-zero vector", "direction")
    spot_direction = r.vector("spot_direction", (0.0, 0.0, -1.0))
    if not any(spot_direction):
        r.fail("expected a non-zero vector", "spot_direction")
    return Light(
        type=kind,
        position=r.vector("position", (0.0, 0.0, 1.0)),
        direction=direction,
        ambient=r.vector("ambient", (0.0, 0.0, 0.0)),
        diffuse=r.vector("diffuse", on),
        specular=r.vector("specular", on),
        attenuation=att,
        spot_direction=spot_direction,
        spot_cutoff=cutoff,
        spot_exponent=r.number("spot_exponent", 0.0, lo=0.0, hi=128.0),
        shadows=r.boolean("shadows", False),
    )


def _objects(r: _Reader, base: Path, materials: dict[str, Material], index: int) -> list[Object]:
    from phong.io import load_mesh_file
    from phong.primitives import PRIMITIVES, make_primitive

    mesh_name = r.string("mesh")
    if mesh_name is None:
        r.fail("missing key 'mesh'; expected a primitive name or a mesh file path", "mesh")

    def pick(key: str) -> Material | None:
        if not r.has(key):
            return None
        v = r.table[key]
        if isinstance(v, str):
            if v not in materials:
                r.fail(f"unknown material {v!r}; defined: {', '.join(materials) or 'none'}", key)
            return materials[v]
        return _material(_Reader(r.source, f"{r.path}.{key}", v, MATERIAL_KEYS), base, key)

    front, back = pick("material"), pick("back_material")
    scale = r.table.get("scale", 1.0)
    scale = (r.vector("scale") if isinstance(scale, list) else (r.number("scale", 1.0),) * 3)
    if min(abs(s) for s in scale) == 0.0:
        r.fail("a zero scale flattens the object; expected non-zero factors", "scale")
    transform = transform_matrix(r.vector("translate", (0.0, 0.0, 0.0)),
                                 r.vector("rotate", (0.0, 0.0, 0.0)), scale)
    crease = r.number("crease_angle", 30.0, lo=0.0, hi=180.0)
    name = r.string("name", f"objects[{index}]")
    params = {k: r.table[k] for k in PRIMITIVE_PARAMS if k in r.table}
    if mesh_name in PRIMITIVES:
        try:
            mesh = make_primitive(mesh_name, **params)
        except InputError as e:
            r.fail(e.message, e.where.removeprefix("key ") if e.where else "mesh")
        return [Object(mesh, front or Material(), back, transform, crease, name)]
    if params:
        r.fail(f"{', '.join(params)} apply to built-in primitives only; {mesh_name!r} is a file",
               next(iter(params)))
    p = base / mesh_name
    if not p.exists():
        r.fail(f"mesh file {mesh_name!r} not found (looked for {p.resolve()}); expected a file "
               f"or a primitive: {', '.join(PRIMITIVES)}", "mesh")
    parts = load_mesh_file(p)
    return [Object(part.mesh, front or part.material or Material(), back, transform, crease,
                   f"{name}:{part.name}") for part in parts]


def load_scene(path) -> Scene:
    """Read a scene file into a `Scene` (its [render] table becomes `scene.settings`)."""
    path = Path(path)
    src = str(path)
    base = path.parent
    data = _read(path)
    _Reader(src, "", data, TOP_KEYS)

    rr = _Reader(src, "render", data.get("render", {}), RENDER_KEYS)
    method = rr.string("method", "raster", ("raster", "trace"))
    if method == "trace":
        rr.fail("method 'trace' (ray tracing) is not available in this version; "
                "expected 'raster'", "method")
    from phong.pipeline import SAMPLES
    from phong.shading import SHADING_MODELS

    samples = rr.integer("samples", 1)
    if samples not in SAMPLES:
        rr.fail(f"{samples}; expected one of 1, 4, 16", "samples")
    settings = RenderSettings(
        width=rr.integer("width", 800, lo=1),
        height=rr.integer("height", 600, lo=1),
        shading=rr.string("shading", "gouraud", tuple(SHADING_MODELS)),
        specular=rr.string("specular", "blinn", ("blinn", "phong")),
        background=rr.vector("background", (0.0, 0.0, 0.0)),
        samples=samples,
        cull=rr.boolean("cull", False),
        method=method,
    )

    cr = _Reader(src, "camera", data.get("camera", {}), CAMERA_KEYS)
    near, far = cr.number("near", 0.1), cr.number("far", 100.0)
    if not near < far:
        cr.fail(f"near ({near}) must be less than far ({far})", "near")
    projection = cr.string("projection", "perspective", ("perspective", "ortho"))
    if projection == "perspective" and near <= 0.0:
        cr.fail(f"{near}; expected near > 0 for a perspective camera", "near")
    try:
        camera = Camera(eye=cr.vector("eye", (0.0, 0.0, 5.0)),
                        target=cr.vector("target", (0.0, 0.0, 0.0)),
                        up=cr.vector("up", (0.0, 1.0, 0.0)),
                        fov_y=cr.number("fov_y", 45.0, lo=0.0, hi=180.0, lo_open=True),
                        near=near, far=far, projection=projection,
                        height=cr.number("height", 2.0, lo=0.0, lo_open=True))
    except InputError as e:
        raise InputError(e.message, source=src, where=e.where) from None

    mr = _Reader(src, "light_model", data.get("light_model", {}), MODEL_KEYS)
    model = LightModel(ambient=mr.vector("ambient", (0.2, 0.2, 0.2)),
                       local_viewer=mr.boolean("local_viewer", False),
                       two_side=mr.boolean("two_side", False),
                       separate_specular=mr.boolean("separate_specular", False))

    lights_data = data.get("lights", [])
    if not isinstance(lights_data, list):
        raise InputError("expected an array of tables [[lights]]", source=src, where="key lights")
    lights = [_light(_Reader(src, f"lights[{i}]", t, LIGHT_KEYS), i)
              for i, t in enumerate(lights_data)]

    mats_data = data.get("materials", {})
    if not isinstance(mats_data, dict):
        raise InputError("expected a table of named materials", source=src, where="key materials")
    materials = {name: _material(_Reader(src, f"materials.{name}", t, MATERIAL_KEYS), base, name)
                 for name, t in mats_data.items()}

    objs_data = data.get("objects", [])
    if not isinstance(objs_data, list):
        raise InputError("expected an array of tables [[objects]]", source=src,
                         where="key objects")
    objects: list[Object] = []
    for i, t in enumerate(objs_data):
        objects += _objects(_Reader(src, f"objects[{i}]", t, OBJECT_KEYS), base, materials, i)
    return Scene(camera=camera, lights=lights, objects=objects, light_model=model,
                 settings=settings, source=src)
