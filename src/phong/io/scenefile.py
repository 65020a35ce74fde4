"""Scene files: TOML, or JSON with the same keys (DESIGN.md, "Scene files").

Every key is checked: an unknown key, a wrong type or an out-of-range value raises an
`InputError` naming the file and the key (``lights[1].spot_cutoff``), and what was expected.
Paths are relative to the scene file.
"""

from __future__ import annotations

import json
import os
import re
import tomllib
from pathlib import Path
from typing import Any, NoReturn

from phong.errors import InputError, ResourceError
from phong.scene import _checks as checks
from phong.scene.camera import Camera
from phong.scene.lights import LIGHT_TYPES, Light, LightModel
from phong.scene.materials import Material
from phong.scene.scene import Object, RenderSettings, Scene, transform_matrix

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
MESH_EXTENSIONS = (".obj", ".ply", ".stl", ".off", ".glb", ".gltf")
# Default counts of the primitives that take `segments` (for the size check before building).
_DEFAULT_COUNTS = {"sphere": (64, 32), "cylinder": (64, 1), "cone": (64, 1), "torus": (64, 32),
                   "plane": (1, 1), "teapot": (8,)}
_BYTES_PER_VERTEX = 512  # building a primitive (float64 temporaries) and rendering it, roughly


class _Table(dict):
    """A JSON object that remembers the keys it was given more than once."""

    duplicates: tuple[str, ...] = ()


def _json_object(pairs: list[tuple[str, Any]]) -> _Table:
    table = _Table()
    dups = []
    for key, value in pairs:
        if key in table:
            dups.append(key)
        table[key] = value
    table.duplicates = tuple(dups)
    return table


def _show(value, limit: int = 60) -> str:
    """repr(value), shortened for a one-line message."""
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _qualify(e: InputError, source: str, prefix: str) -> InputError:
    """`e`, from a constructor that knows no file, with the file and the full key path."""
    where = e.where
    if where and where.startswith("key ") and not where.startswith(f"key {prefix}."):
        where = f"key {prefix}.{where.removeprefix('key ').split('.')[-1]}"
    return InputError(e.message, source=e.source or source, where=where)


class _Reader:
    """Typed access to one table, with the file and key path for messages."""

    def __init__(self, source: str, path: str, table: Any, allowed: set[str]):
        self.source, self.path = source, path
        if not isinstance(table, dict):
            self.fail(f"expected a table, got {type(table).__name__}")
        self.table = table
        for key in getattr(table, "duplicates", ()):
            self.fail(f"duplicate key {key!r}; expected each key once per table", key)
        for key in table:
            if key not in allowed:
                self.fail(f"unknown key {key!r}; expected one of {', '.join(sorted(allowed))}",
                          key)

    def where(self, key: str | None = None) -> str:
        full = f"{self.path}.{key}" if self.path and key else (key or self.path)
        return f"key {full}"

    def fail(self, message: str, key: str | None = None) -> NoReturn:
        raise InputError(message, source=self.source, where=self.where(key))

    def has(self, key: str) -> bool:
        return key in self.table

    def number(self, key: str, default=None, lo=None, hi=None, lo_open=False) -> float:
        """The types' rule (`phong.scene._checks.number`), with this file's key path."""
        if key not in self.table:
            return default
        try:
            return checks.number(key, self.table[key], lo=lo, hi=hi, lo_open=lo_open)
        except InputError as e:
            self.fail(e.message, key)

    def integer(self, key: str, default=None, lo=None) -> int:
        if key not in self.table:
            return default
        v = self.table[key]
        if isinstance(v, bool) or not isinstance(v, int):
            self.fail(f"expected a whole number, got {_show(v)}", key)
        if lo is not None and v < lo:
            self.fail(f"{_show(v)} is out of range; expected a whole number >= {lo}", key)
        return v

    def boolean(self, key: str, default=None) -> bool:
        if key not in self.table:
            return default
        v = self.table[key]
        if not isinstance(v, bool):
            self.fail(f"expected true or false, got {_show(v)}", key)
        return v

    def string(self, key: str, default=None, choices=None) -> str:
        if key not in self.table:
            return default
        v = self.table[key]
        if not isinstance(v, str):
            self.fail(f"expected a string, got {_show(v)}", key)
        if choices is not None and v not in choices:
            self.fail(f"unknown {key} {_show(v)}; expected one of {', '.join(choices)}", key)
        return v

    def vector(self, key: str, default=None, lo=None) -> tuple[float, float, float]:
        """A list of 3 numbers, then the types' rule (`phong.scene._checks.vector3`)."""
        if key not in self.table:
            return default
        v = self.table[key]
        if not (isinstance(v, list) and len(v) == 3 and all(_is_number(x) for x in v)):
            self.fail(f"expected a list of 3 numbers, got {_show(v)}", key)
        try:
            return checks.vector3(key, v, lo=lo)
        except InputError as e:
            self.fail(e.message, key)

    def image(self, key: str, base: Path) -> str | None:
        """An image file's resolved path; it must exist and be readable as an image."""
        name = self.string(key)
        if name is None:
            return None
        if not name.strip():
            self.fail("empty file name; expected an image file path", key)
        p = (base / name).resolve()
        if not p.exists():
            self.fail(f"image file {name!r} not found (looked for {p}); expected a path "
                      "relative to the scene file", key)
        if not p.is_file():
            self.fail(f"{name!r} is not a file (looked at {p}); expected an image file", key)
        try:
            from PIL import Image as PILImage

            with PILImage.open(p) as im:
                im.verify()
        except Exception as e:  # Pillow raises many types; the user needs the file and reason
            reason = getattr(e, "strerror", None) or str(e) or type(e).__name__
            self.fail(f"cannot read image file {name!r}: {reason}; expected a PNG, JPEG or "
                      "other image Pillow reads", key)
        return str(p)


_MUST_BE = re.compile(r"(.+?) must be (.+), got (.+)")
_TOML_POSITION = re.compile(r"\s*\(at line (\d+), column (\d+)\)\s*$")


SCENE_FORMATS = (".toml", ".json")


def _one_line_error(e: Exception) -> str:
    return str(e).split(";")[0].splitlines()[0][:120]


def _read(path: Path) -> dict:
    src = str(path)
    ext = path.suffix.lower()
    if ext not in SCENE_FORMATS:
        raise InputError(f"unknown scene format {ext or '(no extension)'!r}; expected a .toml "
                         "or .json file (the extension says which)", source=src)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except FileNotFoundError:
        raise InputError("scene file not found; expected a .toml or .json file",
                         source=src) from None
    except IsADirectoryError:
        raise InputError("is a folder; expected a .toml or .json scene file", source=src) from None
    except UnicodeDecodeError as e:
        raise InputError(f"not UTF-8 text (byte {e.start}); expected a TOML or JSON text file",
                         source=src) from None
    except OSError as e:
        raise InputError(f"cannot read scene file: {e.strerror or e}", source=src) from None
    if path.suffix.lower() == ".json":
        try:
            data = json.loads(text, object_pairs_hook=_json_object)
        except json.JSONDecodeError as e:
            raise InputError(f"invalid JSON: {e.msg} (column {e.colno}); expected JSON syntax",
                             source=src, where=f"line {e.lineno}") from None
        except RecursionError:
            raise InputError("invalid JSON: nested too deeply", source=src) from None
        except ValueError as e:  # an integer of more than 4300 digits (sys.int_info)
            raise InputError(f"invalid JSON: {_one_line_error(e)}; expected numbers of at most "
                             "4300 digits", source=src) from None
    else:
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            message = str(e)
            m = _TOML_POSITION.search(message)
            if m:
                message = f"{message[:m.start()]} (column {m.group(2)})"
                where = f"line {m.group(1)}"
            else:  # "(at end of document)"
                message = message.replace("(at end of document)", "(at the end of the file)")
                where = f"line {max(1, len(text.splitlines()))}"
            raise InputError(f"invalid TOML: {message}; expected TOML syntax (toml.io)",
                             source=src, where=where) from None
        except RecursionError:
            raise InputError("invalid TOML: nested too deeply", source=src) from None
        except ValueError as e:  # an integer of more than 4300 digits (sys.int_info)
            raise InputError(f"invalid TOML: {_one_line_error(e)}; expected numbers of at most "
                             "4300 digits", source=src) from None
    if not isinstance(data, dict):
        raise InputError(f"expected an object of sections at the top level, got "
                         f"{type(data).__name__}", source=src)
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
        texture=r.image("texture", base),
        name=name,
    )


def _light(r: _Reader, index: int) -> Light:
    kind = r.string("type", None, LIGHT_TYPES)
    if kind is None:
        kind = ("spot" if r.has("spot_direction") or r.has("spot_cutoff")
                else "point" if r.has("position") else "directional")
    on = (1.0, 1.0, 1.0) if index == 0 else (0.0, 0.0, 0.0)  # GL: only light 0 is white
    if kind == "directional" and r.has("position"):
        r.fail("a directional light has a direction (towards the light), not a position; "
               "expected direction = [x, y, z] or type = \"point\"", "position")
    if kind != "directional" and r.has("direction"):
        r.fail(f"a {kind} light has a position, not a direction; expected position = "
               "[x, y, z] or type = \"directional\"", "direction")
    if kind != "spot":
        for key in ("spot_direction", "spot_cutoff", "spot_exponent"):
            if r.has(key):
                r.fail(f"{key} belongs to spot lights, but this light is {kind}; expected "
                       "type = \"spot\" or no spot keys", key)
    cutoff = r.number("spot_cutoff", 180.0)  # GL's default, for spots too
    if not (0.0 <= cutoff <= 90.0 or cutoff == 180.0):
        r.fail(f"{cutoff} is out of range; expected degrees in [0, 90] or 180", "spot_cutoff")
    att = r.vector("attenuation", (1.0, 0.0, 0.0), lo=0.0)
    if sum(att) == 0.0:
        r.fail("[0, 0, 0] divides by zero; expected at least one term > 0", "attenuation")
    direction = r.vector("direction", (0.0, 0.0, 1.0))
    if not any(direction):
        r.fail("[0, 0, 0] has no direction; expected a non-zero vector", "direction")
    spot_direction = r.vector("spot_direction", (0.0, 0.0, -1.0))
    if not any(spot_direction):
        r.fail("[0, 0, 0] has no direction; expected a non-zero vector", "spot_direction")
    try:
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
    except InputError as e:
        raise _qualify(e, r.source, r.path) from None


def _counts(value) -> list[int] | None:
    """The whole numbers in a `segments` value (a number or a list), or None if any is not."""
    items = value if isinstance(value, list) else [value]
    if not items or not all(isinstance(x, int) and not isinstance(x, bool) for x in items):
        return None
    return [max(int(x), 0) for x in items]


def _shape_vertices(name: str, params: dict) -> tuple[str, int] | None:
    """(key, vertices) roughly, for the count key that sizes primitive `name`, if given."""
    key = "subdivision" if name == "teapot" and "subdivision" in params else "segments"
    if key not in params:
        return None
    counts = _counts(params[key])
    if counts is None or len(counts) > 2:
        return None  # make_shape says what is wrong
    if name == "teapot":
        return key, 32 * (counts[0] + 1) ** 2
    if name == "plane" and len(counts) == 1:
        counts = counts * 2
    default = _DEFAULT_COUNTS.get(name, (1, 1))
    counts = counts + list(default[len(counts):])
    return key, (counts[0] + 1) * (counts[-1] + 1) + 2 * (counts[0] + 1)


def _shape(r: _Reader, name: str, params: dict):
    """make_shape, refusing sizes beyond memory and naming the key of a bad parameter."""
    from phong.raster.request import available_bytes
    from phong.scene.shapes import make_shape

    if "caps" in params:
        r.boolean("caps")
    sized = _shape_vertices(name, params)
    if sized is not None:
        key, vertices = sized
        need, have = vertices * _BYTES_PER_VERTEX, available_bytes()
        if need > have:
            raise ResourceError(
                f"{r.source}: {r.where(key)}: {params[key]} makes a {name} of about "
                f"{vertices:,} vertices, which needs about {need / 2**30:.1f} GiB; "
                f"{have / 2**30:.1f} GiB free; expected fewer segments")
    try:
        return make_shape(name, **params)
    except InputError as e:
        m = re.search(r"unknown parameter\(s\) (\w+)", e.message)
        word = m.group(1) if m else (re.match(r"\w+", e.message) or [""])[0]
        if word in params:
            key = word
        elif "segments" in params and (word in ("slices", "stacks", "divisions", "subdivision")
                                       or "segments" in e.message):
            key = "segments"
        else:
            key = next(iter(params)) if len(params) == 1 else "mesh"
        m = _MUST_BE.fullmatch(e.message)  # primitives say "x must be ..., got v"
        message = f"{m[3]} is not valid for {m[1]}; expected {m[2]}" if m else e.message
        if "expected" not in message:
            message += f"; expected the parameters of a {name} (see DESIGN.md)"
        r.fail(message, key)
    except MemoryError:
        raise ResourceError(f"{r.source}: {r.where('mesh')}: not enough memory to build the "
                            f"{name}; expected fewer segments") from None


def _objects(r: _Reader, base: Path, materials: dict[str, Material], index: int) -> list[Object]:
    from phong.io import load_mesh_file
    from phong.scene.shapes import SHAPES

    mesh_name = r.string("mesh")
    if mesh_name is None:
        r.fail("missing key 'mesh'; expected a primitive name or a mesh file path", "mesh")
    if not mesh_name.strip():
        r.fail("empty mesh name; expected a primitive name or a mesh file path", "mesh")

    def pick(key: str) -> Material | None:
        if not r.has(key):
            return None
        v = r.table[key]
        if isinstance(v, str):
            if v not in materials:
                r.fail(f"unknown material {v!r}; expected one of the [materials] tables: "
                       f"{', '.join(materials) or 'none defined'}", key)
            return materials[v]
        path = f"{r.path}.{key}"
        return _material(_Reader(r.source, path, v, MATERIAL_KEYS), base, path)

    front, back = pick("material"), pick("back_material")
    scale = r.table.get("scale", 1.0)
    scale = (r.vector("scale") if isinstance(scale, list) else (r.number("scale", 1.0),) * 3)
    if min(abs(s) for s in scale) == 0.0:
        r.fail("a zero scale flattens the object; expected non-zero factors", "scale")
    transform = transform_matrix(r.vector("translate", (0.0, 0.0, 0.0)),
                                 r.vector("rotate", (0.0, 0.0, 0.0)), scale)
    crease = r.number("crease_angle", None, lo=0.0, hi=180.0)  # given: recompute normals
    name = r.string("name", f"objects[{index}]")
    params = {k: r.table[k] for k in PRIMITIVE_PARAMS if k in r.table}
    shape = mesh_name.strip().lower()
    if shape in SHAPES:
        mesh = _shape(r, shape, params)
        return [Object(mesh, front or Material(), back, transform, crease, name)]
    if params:
        verb = "applies" if len(params) == 1 else "apply"
        r.fail(f"{', '.join(params)} {verb} to built-in primitives only, and {mesh_name!r} is a "
               "file; expected no primitive parameters", next(iter(params)))
    p = base / mesh_name
    if not p.exists():
        r.fail(f"mesh file {mesh_name!r} not found (looked for {p.resolve()}); expected a file "
               f"or a primitive: {', '.join(SHAPES)}", "mesh")
    if not p.is_file():
        r.fail(f"{mesh_name!r} is not a file (looked at {p.resolve()}); expected a mesh file",
               "mesh")
    if p.suffix.lower() not in MESH_EXTENSIONS:
        ext = repr(p.suffix) if p.suffix else "(none)"
        r.fail(f"unsupported mesh file extension {ext}; expected one of "
               f"{', '.join(MESH_EXTENSIONS)} or a primitive: {', '.join(SHAPES)}", "mesh")
    if not os.access(p, os.R_OK):
        r.fail(f"mesh file {mesh_name!r} is not readable (permission denied)", "mesh")
    try:
        parts = load_mesh_file(p)
    except MemoryError:
        raise ResourceError(f"{p}: not enough memory to load this mesh file") from None
    return [Object(part.mesh, front or part.material or Material(), back, transform, crease,
                   f"{name}:{part.name}") for part in parts]


def _section(src: str, data: dict, key: str, kind: type, expected: str):
    value = data.get(key, kind())
    if not isinstance(value, kind):
        raise InputError(f"expected {expected}, got {type(value).__name__}", source=src,
                         where=f"key {key}")
    return value


def load_scene(path) -> Scene:
    """Read a scene file into a `Scene` (its [render] table becomes `scene.settings`).

    Raises
    ------
    InputError : a bad file, key or value; `.source` is the file, `.where` the key
        (``key lights[1].spot_cutoff``) or the line (``line 12``).
    ResourceError : a primitive too large for the memory available.
    """
    path = Path(path)
    src = str(path)
    base = path.parent
    data = _read(path)
    _Reader(src, "", data, TOP_KEYS)

    rr = _Reader(src, "render", _section(src, data, "render", dict, "a table [render]"),
                 RENDER_KEYS)
    method = rr.string("method", "raster", ("raster", "trace"))
    if method == "trace":
        rr.fail("method 'trace' (ray tracing) is not available in this version; "
                "expected 'raster'", "method")
    from phong.raster.request import SAMPLES
    from phong.shading.models import SHADING_MODELS

    samples = rr.integer("samples", 1)
    if samples not in SAMPLES:
        rr.fail(f"{samples} samples per pixel is not supported; expected one of "
                f"{', '.join(map(str, SAMPLES))}", "samples")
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

    cr = _Reader(src, "camera", _section(src, data, "camera", dict, "a table [camera]"),
                 CAMERA_KEYS)
    projection = cr.string("projection", "perspective", ("perspective", "ortho"))
    near, far = cr.number("near", 0.1), cr.number("far", 100.0)
    if not near < far:
        cr.fail(f"near ({near}) is not less than far ({far}); expected near < far", "near")
    if projection == "perspective" and near <= 0.0:
        cr.fail(f"{near} is out of range; expected near > 0 for a perspective camera", "near")
    fov_y = cr.number("fov_y", 45.0)
    if not 0.0 < fov_y < 180.0:
        cr.fail(f"{fov_y} is out of range; expected degrees in (0, 180)", "fov_y")
    try:
        camera = Camera(eye=cr.vector("eye", (0.0, 0.0, 5.0)),
                        target=cr.vector("target", (0.0, 0.0, 0.0)),
                        up=cr.vector("up", (0.0, 1.0, 0.0)),
                        fov_y=fov_y, near=near, far=far, projection=projection,
                        height=cr.number("height", 2.0, lo=0.0, lo_open=True))
    except InputError as e:
        raise _qualify(e, src, "camera") from None

    mr = _Reader(src, "light_model",
                 _section(src, data, "light_model", dict, "a table [light_model]"), MODEL_KEYS)
    model = LightModel(ambient=mr.vector("ambient", (0.2, 0.2, 0.2)),
                       local_viewer=mr.boolean("local_viewer", False),
                       two_side=mr.boolean("two_side", False),
                       separate_specular=mr.boolean("separate_specular", False))

    lights_data = _section(src, data, "lights", list, "an array of tables [[lights]]")
    lights = [_light(_Reader(src, f"lights[{i}]", t, LIGHT_KEYS), i)
              for i, t in enumerate(lights_data)]

    mats_data = _section(src, data, "materials", dict, "a table of named materials "
                         "[materials.NAME]")
    _Reader(src, "materials", mats_data, set(mats_data))  # duplicate names in JSON
    materials = {name: _material(_Reader(src, f"materials.{name}", t, MATERIAL_KEYS), base, name)
                 for name, t in mats_data.items()}

    objs_data = _section(src, data, "objects", list, "an array of tables [[objects]]")
    objects: list[Object] = []
    for i, t in enumerate(objs_data):
        objects += _objects(_Reader(src, f"objects[{i}]", t, OBJECT_KEYS), base, materials, i)
    return Scene(camera=camera, lights=lights, objects=objects, light_model=model,
                 settings=settings, source=src)
