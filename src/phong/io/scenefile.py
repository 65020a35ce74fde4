"""Scene files: TOML, or JSON with the same keys (DESIGN.md, "Scene files").

Every key is checked: an unknown key, a wrong type or an out-of-range value raises an
`InputError` naming the file and the key (``lights[1].spot_cutoff``), and what was expected.
Paths are relative to the scene file. A key left out takes the default of the Python type
it sets (`Camera()`, `Light()`, `Material()`, `RenderSettings()`, ...): one set of defaults.
The [camera] table is read in `scenefile_camera`, [[lights]] and [light_model] in
`scenefile_lights`, each value through `scenefile_tables.TableReader`.
"""

from __future__ import annotations

import json
import os
import re
import tomllib
from pathlib import Path
from typing import Any

from phong.errors import InputError, ResourceError
from phong.io.compressed import COMPRESSED_EXTENSIONS
from phong.io.scenefile_camera import CAMERA_KEYS as CAMERA_KEYS
from phong.io.scenefile_camera import read_camera
from phong.io.scenefile_environment import ENVIRONMENT_KEYS, read_environment
from phong.io.scenefile_lights import LIGHT_KEYS as LIGHT_KEYS
from phong.io.scenefile_lights import MODEL_KEYS as MODEL_KEYS
from phong.io.scenefile_lights import SHADOW_KEYS as SHADOW_KEYS
from phong.io.scenefile_lights import read_light, read_light_model, read_shadows
from phong.io.scenefile_tables import TableReader, json_object, qualify
from phong.scene._checks import file_path
from phong.scene.materials import MAP_KEYS, TEXTURE_CHOICES, Material
from phong.scene.scene import (
    COLOR_MATERIAL_CHOICES,
    Object,
    RenderSettings,
    Scene,
    transform_matrix,
)
from phong.scene.tracing import FRESNEL_MODES, PRIMARY_MODES, TraceSettings
from phong.shading.interpolation import INTERPOLATIONS

RENDER_KEYS = {"width", "height", "shading", "specular", "background", "method", "samples", "cull",
               "srgb", "interpolation"}
MATERIAL_KEYS = {"ambient", "diffuse", "specular", "emission", "shininess", "reflective",
                 "transmissive", "ior", "absorption", *MAP_KEYS, "bump_scale", *TEXTURE_CHOICES}
OBJECT_KEYS = {"mesh", "segments", "material", "back_material", "translate", "rotate", "scale",
               "crease_angle", "name", "color_material", "radius", "size", "height",
               "major_radius", "minor_radius", "subdivision", "caps"}
PRIMITIVE_PARAMS = {"segments", "radius", "size", "height", "major_radius", "minor_radius",
                    "subdivision", "caps"}
TOP_KEYS = {"render", "camera", "light_model", "lights", "shadows", "trace", "environment",
            "materials", "objects"}
TRACE_KEYS = {"max_depth", "cutoff", "fresnel", "primary"}
MESH_EXTENSIONS = (".obj", ".ply", ".stl", ".off", ".glb", ".gltf")
# Default counts of the primitives that take `segments` (for the size check before building).
_DEFAULT_COUNTS = {"sphere": (64, 32), "cylinder": (64, 1), "cone": (64, 1), "torus": (64, 32),
                   "plane": (1, 1), "teapot": (8,)}
_BYTES_PER_VERTEX = 512  # building a primitive (float64 temporaries) and rendering it, roughly
_MATERIAL, _SETTINGS = Material(), RenderSettings()  # the defaults of every key left out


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
            data = json.loads(text, object_pairs_hook=json_object)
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


def _material(r: TableReader, base: Path, name: str) -> Material:
    maps: dict[str, Any] = {key: r.image(key, base) for key in MAP_KEYS}  # absent: None
    maps.update({key: r.string(key, getattr(_MATERIAL, key), choices)
                 for key, choices in TEXTURE_CHOICES.items()})
    return Material(
        ambient=r.vector("ambient", _MATERIAL.ambient),
        diffuse=r.vector("diffuse", _MATERIAL.diffuse),
        specular=r.vector("specular", _MATERIAL.specular),
        emission=r.vector("emission", _MATERIAL.emission),
        shininess=r.number("shininess", _MATERIAL.shininess, lo=0.0),
        reflective=r.vector("reflective", _MATERIAL.reflective, lo=0.0),
        transmissive=r.vector("transmissive", _MATERIAL.transmissive, lo=0.0),
        ior=r.number("ior", _MATERIAL.ior, lo=0.0, lo_open=True),
        absorption=r.vector("absorption", _MATERIAL.absorption, lo=0.0),
        bump_scale=r.number("bump_scale", _MATERIAL.bump_scale),
        name=name,
        **maps,
    )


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


def _shape(r: TableReader, name: str, params: dict):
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


def _objects(r: TableReader, base: Path, materials: dict[str, Material],
             index: int) -> list[Object]:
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
        return _material(TableReader(r.source, path, v, MATERIAL_KEYS), base, path)

    front, back = pick("material"), pick("back_material")
    scale = r.table.get("scale", 1.0)
    scale = (r.vector("scale") if isinstance(scale, list) else (r.number("scale", 1.0),) * 3)
    if min(abs(s) for s in scale) == 0.0:
        r.fail("a zero scale flattens the object; expected non-zero factors", "scale")
    transform = transform_matrix(r.vector("translate", (0.0, 0.0, 0.0)),
                                 r.vector("rotate", (0.0, 0.0, 0.0)), scale)
    crease = r.number("crease_angle", None, lo=0.0, hi=180.0)  # given: recompute normals
    name = r.string("name", f"objects[{index}]")
    # left out, Object's own default applies (one set of defaults)
    given = ({"color_material": r.string("color_material", None, COLOR_MATERIAL_CHOICES)}
             if r.has("color_material") else {})
    params = {k: r.table[k] for k in PRIMITIVE_PARAMS if k in r.table}
    shape = mesh_name.strip().lower()
    if shape in SHAPES:
        mesh = _shape(r, shape, params)
        return [Object(mesh, front or Material(), back, transform, crease, name, **given)]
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
    if p.suffix.lower() not in MESH_EXTENSIONS and not (
            p.suffix.lower() == ".gz" and Path(p.stem).suffix.lower() in COMPRESSED_EXTENSIONS):
        ext = repr(p.suffix) if p.suffix else "(none)"
        r.fail(f"unsupported mesh file extension {ext}; expected one of "
               f"{', '.join(MESH_EXTENSIONS)} (.ply, .stl, .off and .glb also gzip-compressed, "
               f"NAME.ply.gz) or a primitive: {', '.join(SHAPES)}", "mesh")
    if not os.access(p, os.R_OK):
        r.fail(f"mesh file {mesh_name!r} is not readable (permission denied)", "mesh")
    try:
        parts = load_mesh_file(p)
    except MemoryError:
        raise ResourceError(f"{p}: not enough memory to load this mesh file") from None
    return [Object(part.mesh, front or part.material or Material(), back, transform, crease,
                   f"{name}:{part.name}", **given) for part in parts]


def _section(src: str, data: dict, key: str, kind: type, expected: str):
    value = data.get(key, kind())
    if not isinstance(value, kind):
        raise InputError(f"expected {expected}, got {type(value).__name__}", source=src,
                         where=f"key {key}")
    return value


def _read_trace(r: TableReader) -> TraceSettings:
    """The [trace] table: how far `method = "trace"` follows rays (`TraceSettings`)."""
    d = TraceSettings()
    try:
        return TraceSettings(max_depth=r.integer("max_depth", d.max_depth, lo=0),
                             cutoff=r.number("cutoff", d.cutoff, lo=0.0),
                             fresnel=r.string("fresnel", d.fresnel, FRESNEL_MODES),
                             primary=r.string("primary", d.primary, PRIMARY_MODES))
    except InputError as e:
        raise qualify(e, r.source, r.path) from None


def load_scene(path) -> Scene:
    """Read a scene file into a `Scene` (its [render] table becomes `scene.settings`).

    Raises
    ------
    InputError : a bad file, key or value; `.source` is the file, `.where` the key
        (``key lights[1].spot_cutoff``) or the line (``line 12``).
    ResourceError : a primitive too large for the memory available.
    """
    path = file_path("path", path)
    src = str(path)
    base = path.parent
    data = _read(path)
    TableReader(src, "", data, TOP_KEYS)

    rr = TableReader(src, "render", _section(src, data, "render", dict, "a table [render]"),
                     RENDER_KEYS)
    method = rr.string("method", _SETTINGS.method, ("raster", "trace"))
    from phong.raster.request import SAMPLES
    from phong.shading.models import SHADING_MODELS

    samples = rr.integer("samples", _SETTINGS.samples)
    if samples not in SAMPLES:
        rr.fail(f"{samples} samples per pixel is not supported; expected one of "
                f"{', '.join(map(str, SAMPLES))}", "samples")
    settings = RenderSettings(
        width=rr.integer("width", _SETTINGS.width, lo=1),
        height=rr.integer("height", _SETTINGS.height, lo=1),
        shading=rr.string("shading", _SETTINGS.shading, tuple(SHADING_MODELS)),
        specular=rr.string("specular", _SETTINGS.specular, ("blinn", "phong")),
        background=rr.vector("background", _SETTINGS.background),
        samples=samples,
        cull=rr.boolean("cull", _SETTINGS.cull),
        method=method,
        srgb=rr.boolean("srgb", _SETTINGS.srgb),
        interpolation=rr.string("interpolation", _SETTINGS.interpolation, INTERPOLATIONS),
    )
    camera = read_camera(TableReader(src, "camera", _section(src, data, "camera", dict,
                                                             "a table [camera]"), CAMERA_KEYS),
                         (settings.width, settings.height))
    model = read_light_model(TableReader(src, "light_model", _section(
        src, data, "light_model", dict, "a table [light_model]"), MODEL_KEYS))
    lights_data = _section(src, data, "lights", list, "an array of tables [[lights]]")
    lights = [read_light(TableReader(src, f"lights[{i}]", t, LIGHT_KEYS))
              for i, t in enumerate(lights_data)]
    shadows = read_shadows(TableReader(src, "shadows", _section(
        src, data, "shadows", dict, "a table [shadows]"), SHADOW_KEYS))
    trace = _read_trace(TableReader(src, "trace", _section(src, data, "trace", dict,
                                                          "a table [trace]"), TRACE_KEYS))
    environment = read_environment(TableReader(src, "environment", _section(
        src, data, "environment", dict, "a table [environment]"), ENVIRONMENT_KEYS), base)

    mats_data = _section(src, data, "materials", dict, "a table of named materials "
                         "[materials.NAME]")
    TableReader(src, "materials", mats_data, set(mats_data))  # duplicate names in JSON
    materials = {name: _material(TableReader(src, f"materials.{name}", t, MATERIAL_KEYS), base,
                                 name) for name, t in mats_data.items()}

    objs_data = _section(src, data, "objects", list, "an array of tables [[objects]]")
    objects: list[Object] = []
    for i, t in enumerate(objs_data):
        objects += _objects(TableReader(src, f"objects[{i}]", t, OBJECT_KEYS), base, materials, i)
    return Scene(camera=camera, lights=lights, objects=objects, light_model=model,
                 settings=settings, shadows=shadows, trace=trace, environment=environment,
                 source=src)
