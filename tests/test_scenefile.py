"""Scene files (DESIGN.md, "Scene files"): every key checked, errors that name file and key.

Bad snippets are written into tmp_path and must raise `InputError` whose `.source` is the
file and whose `.where` names the key (``key lights[0].spot_cutoff``) or the line
(``line 3``); good scenes must load with GL's defaults, from TOML and from JSON alike.
"""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

import numpy as np
import pytest

from phong.errors import InputError, PhongError, ResourceError
from phong.io.scenefile import load_scene
from phong.scene.lights import Light, LightModel
from phong.scene.materials import Material


def write(tmp_path: Path, text: str, name: str = "scene.toml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def tiny_png(path: Path) -> Path:
    from PIL import Image

    Image.fromarray(np.array([[[255, 0, 0], [0, 255, 0]]], dtype=np.uint8), "RGB").save(path)
    return path


def load_error(path: Path) -> InputError:
    with pytest.raises(InputError) as info:
        load_scene(path)
    e = info.value
    assert "\n" not in str(e)
    return e


OBJ = "[[objects]]\nmesh = \"sphere\"\nsegments = [8, 4]\n"

# (snippet, the key or line `where` must name, a fragment of the message)
BAD = [
    # unknown keys, at every level
    ("colour = 1", "key colour", "unknown key"),
    ("[render]\nwdth = 8", "key render.wdth", "expected one of"),
    ("[camera]\nfov = 40.0", "key camera.fov", "unknown key"),
    ("[light_model]\nambiant = [0, 0, 0]", "key light_model.ambiant", "unknown key"),
    ("[[lights]]\ntype = \"point\"\ncolor = [1, 1, 1]", "key lights[0].color", "unknown key"),
    ("[[lights]]\n[[lights]]\nintensity = 2.0", "key lights[1].intensity", "unknown key"),
    ("[materials.red]\nkd = [1, 0, 0]", "key materials.red.kd", "unknown key"),
    (OBJ + "colour = \"red\"", "key objects[0].colour", "unknown key"),
    (OBJ + "material = { diffuse = [1, 0, 0], gloss = 3 }", "key objects[0].material.gloss",
     "unknown key"),
    (OBJ + "back_material = { kd = 1 }", "key objects[0].back_material.kd", "unknown key"),
    # wrong types
    ("[render]\nwidth = \"800\"", "key render.width", "whole number"),
    ("[render]\nwidth = 800.0", "key render.width", "whole number"),
    ("[render]\nheight = 600.5", "key render.height", "whole number"),
    ("[render]\nwidth = true", "key render.width", "whole number"),
    ("[render]\nsamples = 4.0", "key render.samples", "whole number"),
    ("[render]\nbackground = 0.5", "key render.background", "list of 3 numbers"),
    ("[render]\nbackground = [0, 0]", "key render.background", "list of 3 numbers"),
    ("[render]\nbackground = [0, 0, 0, 1]", "key render.background", "list of 3 numbers"),
    ("[render]\nbackground = [0, \"0\", 0]", "key render.background", "list of 3 numbers"),
    ("[render]\ncull = 1", "key render.cull", "true or false"),
    ("[render]\nshading = 3", "key render.shading", "expected a string"),
    ("[camera]\nfov_y = \"45\"", "key camera.fov_y", "expected a number"),
    ("[camera]\nnear = true", "key camera.near", "expected a number"),
    ("[camera]\neye = [0, 0]", "key camera.eye", "list of 3 numbers"),
    ("[camera]\nup = 1.0", "key camera.up", "list of 3 numbers"),
    ("[light_model]\nlocal_viewer = 1", "key light_model.local_viewer", "true or false"),
    ("[light_model]\nambient = 0.2", "key light_model.ambient", "list of 3 numbers"),
    ("[[lights]]\ntype = \"point\"\nposition = [1, 2]", "key lights[0].position", "3 numbers"),
    ("[[lights]]\ndiffuse = \"white\"", "key lights[0].diffuse", "list of 3 numbers"),
    ("[[lights]]\ntype = \"spot\"\nspot_cutoff = \"30\"", "key lights[0].spot_cutoff",
     "a number"),
    ("[[lights]]\nshadows = \"yes\"", "key lights[0].shadows", "true or false"),
    ("[[lights]]\ntype = 1", "key lights[0].type", "a string"),
    ("[materials.m]\nshininess = [32]", "key materials.m.shininess", "a number"),
    ("[materials.m]\nshininess = true", "key materials.m.shininess", "a number"),
    ("[materials.m]\ndiffuse = [1, 0, 0, 1]", "key materials.m.diffuse", "3 numbers"),
    (OBJ + "scale = \"2\"", "key objects[0].scale", "a number"),
    (OBJ + "scale = [1, 2]", "key objects[0].scale", "3 numbers"),
    (OBJ + "translate = 1.0", "key objects[0].translate", "3 numbers"),
    (OBJ + "rotate = [0, 30]", "key objects[0].rotate", "3 numbers"),
    (OBJ + "material = 3", "key objects[0].material", "a table"),
    ("[[objects]]\nmesh = 3", "key objects[0].mesh", "a string"),
    ("[[objects]]\nmesh = \"cylinder\"\ncaps = 1", "key objects[0].caps", "true or false"),
    ("[[objects]]\nmesh = \"sphere\"\nradius = \"big\"", "key objects[0].radius", "radius"),
    ("[[objects]]\nmesh = \"sphere\"\nsegments = [8, 4, 2]", "key objects[0].segments",
     "segments"),
    ("[[objects]]\nmesh = \"sphere\"\nsegments = \"many\"", "key objects[0].segments",
     "integer"),
    ("render = 3", "key render", "expected a table"),
    ("[[render]]\nwidth = 8", "key render", "expected a table"),
    ("[lights]\ntype = \"point\"", "key lights", "array of tables"),
    ("lights = [1]", "key lights[0]", "expected a table"),
    ("materials = [1]", "key materials", "named materials"),
    ("[materials]\nred = 1", "key materials.red", "expected a table"),
    ("[objects]\nmesh = \"sphere\"", "key objects", "array of tables"),
    # out of range
    ("[[lights]]\ntype = \"point\"\nattenuation = [1, -0.1, 0]", "key lights[0].attenuation",
     ">= 0"),
    ("[[lights]]\ntype = \"point\"\nattenuation = [0, 0, 0]", "key lights[0].attenuation",
     "divides by zero"),
    ("[[lights]]\ntype = \"point\"\nattenuation = [1, 0]", "key lights[0].attenuation",
     "3 numbers"),
    ("[[lights]]\ntype = \"spot\"\nspot_cutoff = 90.5", "key lights[0].spot_cutoff",
     "[0, 90] or 180"),
    ("[[lights]]\ntype = \"spot\"\nspot_cutoff = -1.0", "key lights[0].spot_cutoff",
     "[0, 90] or 180"),
    ("[[lights]]\ntype = \"spot\"\nspot_cutoff = 179.0", "key lights[0].spot_cutoff",
     "[0, 90] or 180"),
    ("[[lights]]\ntype = \"spot\"\nspot_exponent = 128.5", "key lights[0].spot_exponent",
     "<= 128"),
    ("[[lights]]\ntype = \"spot\"\nspot_exponent = -0.5", "key lights[0].spot_exponent",
     ">= 0"),
    ("[[lights]]\ntype = \"spot\"\nspot_direction = [0, 0, 0]", "key lights[0].spot_direction",
     "non-zero"),
    ("[[lights]]\ntype = \"directional\"\ndirection = [0, 0, 0]", "key lights[0].direction",
     "non-zero"),
    ("[[lights]]\ntype = \"area\"", "key lights[0].type", "directional, point, spot"),
    ("[[lights]]\nspace = \"eye\"", "key lights[0].space", "world, view"),
    ("[[lights]]\nspace = 1", "key lights[0].space", "a string"),
    ("[[lights]]\ntype = \"directional\"\nposition = [0, 1, 0]", "key lights[0].position",
     "direction"),
    ("[[lights]]\ntype = \"point\"\ndirection = [0, 1, 0]", "key lights[0].direction",
     "position"),
    ("[[lights]]\ntype = \"point\"\nspot_cutoff = 30.0", "key lights[0].spot_cutoff",
     "spot lights"),
    ("[materials.m]\nshininess = -1.0", "key materials.m.shininess", ">= 0"),
    ("[materials.m]\nior = 0.0", "key materials.m.ior", "> 0"),
    ("[materials.m]\nreflective = [0, -1, 0]", "key materials.m.reflective", ">= 0"),
    ("[render]\nwidth = 0", "key render.width", ">= 1"),
    ("[render]\nheight = -4", "key render.height", ">= 1"),
    ("[render]\nsamples = 2", "key render.samples", "1, 4, 16"),
    ("[render]\nsamples = 0", "key render.samples", "1, 4, 16"),
    ("[render]\nshading = \"toon\"", "key render.shading", "constant, flat, gouraud, phong"),
    ("[render]\nspecular = \"cook\"", "key render.specular", "blinn, phong"),
    ("[render]\nmethod = \"radiosity\"", "key render.method", "raster, trace"),
    ("[trace]\nmax_depth = -1", "key trace.max_depth", ">= 0"),
    ("[trace]\nfresnel = \"fast\"", "key trace.fresnel", "none, schlick, exact"),
    ("[trace]\ndepth = 3", "key trace.depth", "max_depth"),
    ("[camera]\nnear = 10.0\nfar = 1.0", "key camera.near", "near < far"),
    ("[camera]\nnear = 1.0\nfar = 1.0", "key camera.near", "near < far"),
    ("[camera]\nnear = 0.0", "key camera.near", "near > 0"),
    ("[camera]\nnear = -1.0", "key camera.near", "near > 0"),
    ("[camera]\nfov_y = 0.0", "key camera.fov_y", "(0, 180)"),
    ("[camera]\nfov_y = 180.0", "key camera.fov_y", "(0, 180)"),
    ("[camera]\nfov_y = -10.0", "key camera.fov_y", "(0, 180)"),
    ("[camera]\nprojection = \"ortho\"\nheight = 0.0", "key camera.height", "> 0"),
    ("[camera]\nprojection = \"fisheye\"", "key camera.projection", "perspective, ortho"),
    ("[camera]\neye = [1, 2, 3]\ntarget = [1, 2, 3]", "key camera.target", "distinct"),
    ("[camera]\nup = [0, 0, 1]", "key camera.up", "parallel"),
    (OBJ + "scale = 0.0", "key objects[0].scale", "zero scale"),
    (OBJ + "scale = [1, 0, 1]", "key objects[0].scale", "zero scale"),
    (OBJ + "crease_angle = -5.0", "key objects[0].crease_angle", ">= 0"),
    (OBJ + "material = \"nope\"", "key objects[0].material", "unknown material"),
    ("[materials.red]\n" + OBJ + "material = \"blue\"", "key objects[0].material", "red"),
    ("[[objects]]\nmesh = \"sphere\"\nradius = -1.0", "key objects[0].radius", "positive"),
    ("[[objects]]\nmesh = \"sphere\"\nsegments = [2, 1]", "key objects[0].segments", ">= 3"),
    ("[[objects]]\nmesh = \"teapot\"\nsubdivision = 0", "key objects[0].subdivision", ">= 1"),
    ("[[objects]]\nmesh = \"torus\"\nsize = 2.0", "key objects[0].size", "unknown parameter"),
    ("[[objects]]\nmesh = \"cube\"\nsegments = [4]", "key objects[0].segments", "segments"),
    ("[[objects]]\nscale = 2.0", "key objects[0].mesh", "missing key 'mesh'"),
    ("[[objects]]\nmesh = \"\"", "key objects[0].mesh", "empty"),
    ("[[objects]]\nmesh = \"dodecahedron\"", "key objects[0].mesh", "not found"),
    ("[[objects]]\nmesh = \"missing.obj\"", "key objects[0].mesh", "not found"),
    ("[[objects]]\nmesh = \"model.obj\"\nradius = 2.0", "key objects[0].radius",
     "primitives only"),
    ("[[objects]]\nmesh = \".\"", "key objects[0].mesh", "not a file"),
    ("[materials.m]\ntexture = \"missing.png\"", "key materials.m.texture", "not found"),
    ("[materials.m]\ntexture = \".\"", "key materials.m.texture", "not a file"),
    ("[materials.m]\ntexture = 3", "key materials.m.texture", "a string"),
    # the image maps and texture settings (more in tests/test_mtl_maps.py)
    ("[materials.m]\nnormal_map = \"missing.png\"", "key materials.m.normal_map", "not found"),
    ("[materials.m]\nbump_map = \".\"", "key materials.m.bump_map", "not a file"),
    ("[materials.m]\nalpha_map = \"\"", "key materials.m.alpha_map", "empty file name"),
    ("[materials.m]\nbump_scale = \"2\"", "key materials.m.bump_scale", "number"),
    ("[materials.m]\nbump_scale = inf", "key materials.m.bump_scale", "finite"),
    ("[materials.m]\ntexture_wrap = \"wrap\"", "key materials.m.texture_wrap",
     "repeat, clamp, mirror"),
    ("[materials.m]\ntexture_env = \"add\"", "key materials.m.texture_env",
     "modulate, decal, replace"),
    ("[materials.m]\ntexture_filter = 1", "key materials.m.texture_filter", "a string"),
    ("[materials.m]\nmap_Kd = \"t.png\"", "key materials.m.map_Kd", "texture_wrap"),
    (OBJ + "material = { specular_map = \"no.png\" }", "key objects[0].material.specular_map",
     "not found"),
    (OBJ + "color_material = \"both\"", "key objects[0].color_material",
     "ambient_and_diffuse, diffuse, ambient, specular, emission, none"),
    (OBJ + "colour_material = \"diffuse\"", "key objects[0].colour_material", "color_material"),
    # NaN and infinity (TOML has the literals)
    ("[camera]\neye = [nan, 0, 5]", "key camera.eye", "finite"),
    ("[camera]\nfov_y = inf", "key camera.fov_y", "finite"),
    ("[camera]\nfar = +inf", "key camera.far", "finite"),
    ("[[lights]]\ntype = \"point\"\nposition = [0, -inf, 0]", "key lights[0].position",
     "finite"),
    ("[[lights]]\nspecular = [1, nan, 1]", "key lights[0].specular", "finite"),
    ("[materials.m]\nshininess = nan", "key materials.m.shininess", "finite"),
    (OBJ + "translate = [0, 0, inf]", "key objects[0].translate", "finite"),
    (OBJ + "scale = nan", "key objects[0].scale", "finite"),
    ("[render]\nbackground = [0, 0, -nan]", "key render.background", "finite"),
    # TOML syntax: the line
    ("[render]\nwidth = = 3", "line 2", "invalid TOML"),
    ("[render]\nwidth = 3\nwidth = 4", "line 3", "invalid TOML"),
    ("\n\n[render\nwidth = 3", "line 3", "invalid TOML"),
    ("[camera]\neye = [0, 0, 5", "line 2", "invalid TOML"),
    ("[render]\nshading = 'phong", "line 2", "invalid TOML"),
]


@pytest.mark.parametrize("snippet, where, fragment", BAD,
                         ids=[f"{i}:{w}" for i, (_, w, _) in enumerate(BAD)])
def test_bad_toml(tmp_path, snippet, where, fragment):
    (tmp_path / "model.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    path = write(tmp_path, snippet + "\n")
    e = load_error(path)
    assert e.source == str(path)
    assert e.where == where, str(e)
    assert fragment in e.message, str(e)
    assert "expected" in e.message, str(e)  # says what would have been right


BAD_JSON = [
    ('{"render": {"width": 32,}}', "line 1", "invalid JSON"),
    ('{\n  "render": {\n    "width": 32\n  }\n  "camera": {}\n}', "line 5", "invalid JSON"),
    ("", "line 1", "invalid JSON"),
    ('{"render": {"width": 3, "width": 4}}', "key render.width", "duplicate key"),
    ('{"render": {}, "render": {}}', "key render", "duplicate key"),
    ('{"materials": {"a": {}, "a": {}}}', "key materials.a", "duplicate key"),
    ('{"camera": {"fov_y": NaN}}', "key camera.fov_y", "finite"),
    ('{"camera": {"eye": [0, Infinity, 5]}}', "key camera.eye", "finite"),
    ('{"camera": {"fov_y": 1' + "0" * 400 + "}}", "key camera.fov_y", "finite"),
    ('{"camera": {"eye": [1' + "0" * 400 + ", 0, 5]}}", "key camera.eye", "finite"),
    ('{"render": {"width": null}}', "key render.width", "whole number"),
    ('{"render": {"width": 32.0}}', "key render.width", "whole number"),
    ('{"lights": [{"type": "spot", "spot_cutoff": 95}]}', "key lights[0].spot_cutoff",
     "[0, 90] or 180"),
    ('{"lights": {"type": "point"}}', "key lights", "array of tables"),
    ('{"objects": [{"mesh": "sphere", "wobble": 1}]}', "key objects[0].wobble", "unknown key"),
    ('{"objects": [{"mesh": "sphere", "material": {"shine": 1}}]}',
     "key objects[0].material.shine", "unknown key"),
    ('{"unknown": 1}', "key unknown", "unknown key"),
]


@pytest.mark.parametrize("text, where, fragment", BAD_JSON,
                         ids=[f"{i}:{w}" for i, (_, w, _) in enumerate(BAD_JSON)])
def test_bad_json(tmp_path, text, where, fragment):
    path = write(tmp_path, text, "scene.json")
    e = load_error(path)
    assert e.source == str(path)
    assert e.where == where, str(e)
    assert fragment in e.message, str(e)


def test_json_top_level_must_be_an_object(tmp_path):
    path = write(tmp_path, "[1, 2]", "scene.json")
    e = load_error(path)
    assert e.source == str(path) and "top level" in e.message


def test_scene_file_missing_folder_or_not_text(tmp_path):
    e = load_error(tmp_path / "nope.toml")
    assert e.source == str(tmp_path / "nope.toml") and "not found" in e.message
    (tmp_path / "dir.toml").mkdir()
    e = load_error(tmp_path / "dir.toml")
    assert "folder" in e.message
    (tmp_path / "bin.toml").write_bytes(b"\xff\xfe\x00garbage")
    e = load_error(tmp_path / "bin.toml")
    assert e.source == str(tmp_path / "bin.toml") and "UTF-8" in e.message


def test_byte_order_mark_is_accepted(tmp_path):
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf[render]\nwidth = 32\n")
    assert load_scene(path).settings.width == 32


def test_unreadable_texture_names_the_key(tmp_path):
    (tmp_path / "wood.png").write_bytes(b"this is not a PNG")
    path = write(tmp_path, "[materials.m]\ntexture = \"wood.png\"\n")
    e = load_error(path)
    assert e.source == str(path) and e.where == "key materials.m.texture"
    assert "cannot read image" in e.message


def test_huge_primitive_is_refused_with_the_memory_figure(tmp_path):
    path = write(tmp_path, "[[objects]]\nmesh = \"sphere\"\nsegments = [1000000, 1000000]\n")
    with pytest.raises(ResourceError) as info:
        load_scene(path)
    text = str(info.value)
    assert isinstance(info.value, PhongError)
    assert str(path) in text and "objects[0].segments" in text and "GiB" in text


# --------------------------------------------------------------------------- mesh files

TRI = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
BAD_OBJ = [
    ("v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n", "line 2"),
    ("v 0 0\n" + TRI + "f 2 3 4\n", "line 1"),
    ("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "line 2"),
    ("v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n", "line 3"),
    ("v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n", "line 2"),  # beyond float32
    (TRI + "f 1 2 4\n", "line 4"),  # a vertex that does not exist
    (TRI + "f 1 2 -4\n", "line 4"),
    (TRI + "f 0 1 2\n", "line 4"),
    (TRI + "f 1 2\n", "line 4"),
    (TRI + "f 1 2 x\n", "line 4"),
    (TRI + "vt 0 0\nf 1/1 2/2 3/3\n", "line 5"),  # a texture coordinate that does not exist
    (TRI + "vn 0 0 1\nf 1//1 2//1 3//2\n", "line 5"),
    (TRI + "bogus 1 2 3\nf 1 2 3\n", "line 4"),
    ("mtllib missing.mtl\n" + TRI + "f 1 2 3\n", "line 1"),
    ("mtllib m.mtl\nusemtl nope\n" + TRI + "f 1 2 3\n", "line 2"),
]


@pytest.mark.parametrize("obj, where", BAD_OBJ, ids=[str(i) for i in range(len(BAD_OBJ))])
def test_bad_obj_names_the_obj_file_and_line(tmp_path, obj, where):
    (tmp_path / "m.mtl").write_text("newmtl red\nKd 1 0 0\n")
    (tmp_path / "model.obj").write_text(obj)
    path = write(tmp_path, "[[objects]]\nmesh = \"model.obj\"\n")
    e = load_error(path)
    assert e.source == str(tmp_path / "model.obj")
    assert e.where == where, str(e)


def test_bad_mtl_names_the_mtl_file_and_line(tmp_path):
    (tmp_path / "m.mtl").write_text("newmtl red\nKd 1 0 0\nNs lots\n")
    (tmp_path / "model.obj").write_text("mtllib m.mtl\nusemtl red\n" + TRI + "f 1 2 3\n")
    e = load_error(write(tmp_path, "[[objects]]\nmesh = \"model.obj\"\n"))
    assert e.source == str(tmp_path / "m.mtl") and e.where == "line 3"


def test_obj_without_faces_and_other_formats(tmp_path):
    (tmp_path / "model.obj").write_text(TRI)
    e = load_error(write(tmp_path, "[[objects]]\nmesh = \"model.obj\"\n"))
    assert e.source == str(tmp_path / "model.obj") and "no faces" in e.message
    (tmp_path / "m.off").write_text("OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n")
    e = load_error(write(tmp_path, "[[objects]]\nmesh = \"m.off\"\n"))
    assert e.source == str(tmp_path / "m.off") and "non-finite" in e.message
    (tmp_path / "m.off").write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
    e = load_error(write(tmp_path, "[[objects]]\nmesh = \"m.off\"\n"))
    assert e.source == str(tmp_path / "m.off")
    (tmp_path / "m.xyz").write_text("1 2 3\n")
    e = load_error(write(tmp_path, "[[objects]]\nmesh = \"m.xyz\"\n"))
    assert e.where == "key objects[0].mesh" and ".obj" in e.message


def test_obj_mesh_loads_with_its_material(tmp_path):
    (tmp_path / "m.mtl").write_text("newmtl red\nKd 1 0 0\nNs 20\n")
    (tmp_path / "model.obj").write_text("mtllib m.mtl\nusemtl red\n" + TRI + "f 1 2 3\n")
    scene = load_scene(write(tmp_path, "[[objects]]\nmesh = \"model.obj\"\n"))
    assert scene.triangle_count() == 1
    assert scene.objects[0].material.diffuse == (1.0, 0.0, 0.0)
    assert scene.objects[0].material.shininess == 20.0


# --------------------------------------------------------------------------- good scenes

# DESIGN.md's example, key for key: `method = "trace"` is documented as not available yet
# (so "raster"), the light is a spot so that its spot keys apply, and the texture is a PNG
# made in tmp_path.
DESIGN_EXAMPLE = """
[render]
width = 800
height = 600
shading = "gouraud"
specular = "blinn"
background = [0.0, 0.0, 0.0]
method = "raster"

[camera]
eye = [0.0, 1.0, 5.0]
target = [0.0, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
fov_y = 45.0
near = 0.1
far = 100.0

[light_model]
ambient = [0.2, 0.2, 0.2]
local_viewer = false
two_side = false
separate_specular = false

[[lights]]
type = "spot"
position = [3.0, 4.0, 0.0]
ambient = [0.0, 0.0, 0.0]
diffuse = [1.0, 1.0, 1.0]
specular = [1.0, 1.0, 1.0]
attenuation = [1.0, 0.0, 0.0]
spot_direction = [0.0, -1.0, 0.0]
spot_cutoff = 30.0
spot_exponent = 10.0
shadows = true

[[lights]]
type = "directional"
direction = [0.0, 1.0, 1.0]

[materials.red_plastic]
ambient = [0.2, 0.0, 0.0]
diffuse = [0.8, 0.1, 0.1]
specular = [0.5, 0.5, 0.5]
emission = [0.0, 0.0, 0.0]
shininess = 32.0
reflective = [0.0, 0.0, 0.0]
transmissive = [0.0, 0.0, 0.0]
ior = 1.0
texture = "wood.png"

[[objects]]
mesh = "sphere"
segments = [64, 32]
material = "red_plastic"
translate = [0.0, 0.0, 0.0]
rotate = [0.0, 30.0, 0.0]
scale = 1.0
crease_angle = 30.0

[[objects]]
mesh = "cube"
size = 0.5
material = { diffuse = [0.1, 0.8, 0.1], shininess = 8.0 }
translate = [1.5, 0.0, 0.0]
scale = [1.0, 2.0, 1.0]
"""


def assert_same_scene(a, b):
    assert a.camera == b.camera
    assert a.lights == b.lights
    assert a.light_model == b.light_model
    assert a.settings == b.settings
    assert len(a.objects) == len(b.objects)
    for oa, ob in zip(a.objects, b.objects, strict=True):
        assert oa.material == ob.material and oa.back_material == ob.back_material
        assert oa.name == ob.name and oa.crease_angle == ob.crease_angle
        np.testing.assert_array_equal(oa.transform, ob.transform)
        np.testing.assert_array_equal(oa.mesh.positions, ob.mesh.positions)
        np.testing.assert_array_equal(oa.mesh.faces, ob.mesh.faces)


def test_design_example_loads(tmp_path):
    tiny_png(tmp_path / "wood.png")
    scene = load_scene(write(tmp_path, DESIGN_EXAMPLE))
    st = scene.settings
    assert (st.width, st.height, st.shading, st.specular, st.method) == (
        800, 600, "gouraud", "blinn", "raster")
    assert scene.camera.eye == (0.0, 1.0, 5.0) and scene.camera.fov_y == 45.0
    spot, sun = scene.lights
    assert spot.type == "spot" and spot.spot_cutoff == 30.0 and spot.spot_exponent == 10.0
    assert spot.shadows is True and spot.spot_direction == (0.0, -1.0, 0.0)
    assert sun.type == "directional" and sun.direction == (0.0, 1.0, 1.0)
    sphere, cube = scene.objects
    assert sphere.material.name == "red_plastic" and sphere.material.shininess == 32.0
    assert sphere.material.texture == str((tmp_path / "wood.png").resolve())
    assert sphere.mesh.faces.shape[0] == 2 * 64 * 31
    assert cube.material.diffuse == (0.1, 0.8, 0.1) and cube.material.shininess == 8.0
    assert cube.material.ambient == (0.2, 0.2, 0.2)  # GL's default where not given
    np.testing.assert_allclose(cube.transform[:3, :3], np.diag([1.0, 2.0, 1.0]))
    np.testing.assert_allclose(cube.transform[:3, 3], (1.5, 0.0, 0.0))
    assert scene.source == str(tmp_path / "scene.toml")


def test_json_with_the_same_keys_gives_the_same_scene(tmp_path):
    tiny_png(tmp_path / "wood.png")
    toml_path = write(tmp_path, DESIGN_EXAMPLE)
    json_path = write(tmp_path, json.dumps(tomllib.loads(DESIGN_EXAMPLE), indent=2),
                      "scene.json")
    assert_same_scene(load_scene(toml_path), load_scene(json_path))


@pytest.mark.parametrize("name", ["sphere.toml", "spot.toml", "teapot.toml",
                                  "three_lights.toml"])
def test_examples_load(name):
    scene = load_scene(Path(__file__).parent.parent / "examples" / name)
    assert scene.triangle_count() > 0 and scene.lights


def test_defaults_are_the_python_types_defaults(tmp_path):
    """Every light is white unless it says otherwise (GL's light 0; the Python default),
    the first and the others alike; tests/test_defaults.py checks every field."""
    scene = load_scene(write(tmp_path, """
[[lights]]
type = "point"
position = [0, 0, 5]
[[lights]]
type = "directional"
[[lights]]
diffuse = [0.5, 0.5, 0.5]
[[objects]]
mesh = "cube"
"""))
    l0, l1, l2 = scene.lights
    assert l0.diffuse == (1.0, 1.0, 1.0) and l0.specular == (1.0, 1.0, 1.0)
    assert l0.ambient == (0.0, 0.0, 0.0) and l0.attenuation == (1.0, 0.0, 0.0)
    assert l1.diffuse == (1.0, 1.0, 1.0) and l1.specular == (1.0, 1.0, 1.0)
    assert l1.direction == (0.0, 0.0, 1.0) and l1 == Light()
    assert l2.diffuse == (0.5, 0.5, 0.5) and l2.specular == (1.0, 1.0, 1.0)
    assert l2.type == "directional" and l2.space == "world"
    m = scene.objects[0].material
    assert m == Material()
    assert (m.ambient, m.diffuse, m.specular, m.emission, m.shininess) == (
        (0.2, 0.2, 0.2), (0.8, 0.8, 0.8), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), 0.0)
    assert scene.light_model == LightModel()
    assert scene.light_model.ambient == (0.2, 0.2, 0.2)
    assert not scene.light_model.local_viewer and not scene.light_model.two_side
    st = scene.settings
    assert (st.width, st.height, st.shading, st.specular, st.samples, st.cull) == (
        800, 600, "gouraud", "blinn", 1, False)


def test_empty_scene_and_light_type_inference(tmp_path):
    scene = load_scene(write(tmp_path, ""))
    assert scene.objects == [] and scene.lights == []
    scene = load_scene(write(tmp_path, """
[[lights]]
position = [0, 3, 0]
[[lights]]
spot_cutoff = 20.0
position = [0, 3, 0]
[[lights]]
direction = [0, 1, 0]
"""))
    assert [li.type for li in scene.lights] == ["point", "spot", "directional"]
    assert scene.lights[1] == Light(type="spot", position=(0, 3, 0), spot_cutoff=20.0)


def test_a_headlight(tmp_path):
    scene = load_scene(write(tmp_path, """
[[lights]]
position = [0, 0, 0]
space = "view"
"""))
    assert scene.lights == [Light(type="point", position=(0, 0, 0), space="view")]


def test_primitive_names_ignore_case_and_ortho_camera(tmp_path):
    scene = load_scene(write(tmp_path, """
[camera]
projection = "ortho"
height = 3.0
near = -1.0
[[objects]]
mesh = "Sphere"
segments = [8, 4]
"""))
    assert scene.camera.projection == "ortho" and scene.camera.height == 3.0
    assert scene.objects[0].mesh.faces.shape[0] == 2 * 8 * 3


def test_the_documented_keys_are_the_accepted_keys():
    """docs/scene-files.md lists every key: its example must use only accepted keys, all of them."""
    import re

    from phong.io import scenefile as S

    doc = (Path(__file__).resolve().parent.parent / "docs" / "scene-files.md").read_text()
    d = tomllib.loads(re.search(r"```toml\n(.*?)```", doc, re.S).group(1))
    assert set(d) == S.TOP_KEYS
    assert set(d["render"]) == S.RENDER_KEYS
    alternatives = {"intrinsics", "image_size", "extrinsics"}  # commented: they replace keys
    assert set(d["camera"]) | alternatives == S.CAMERA_KEYS
    assert all(f"# {key} = " in doc for key in alternatives)
    assert set(d["light_model"]) == S.MODEL_KEYS
    assert (set(d["lights"][0]) | {"direction", "area_radius"} == S.LIGHT_KEYS
            and "direction =" in doc and "area_radius =" in doc)
    assert set(next(iter(d["materials"].values()))) == S.MATERIAL_KEYS
    assert set(d["objects"][0]) == S.OBJECT_KEYS
