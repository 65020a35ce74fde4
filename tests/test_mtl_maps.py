"""Material image maps and texture settings, from MTL files and from scene files.

MTL: each map statement sets its `Material` field (docs/scene-files.md, "MTL material
libraries"), -bm the bump_scale, -clamp the wrap mode; every map's file must exist, and
the error names the MTL file, the line, the statement and the path looked for. Scene files:
the keys of the same names, checked as every key is. Both leave a key they do not give at
the Python default.
"""

from __future__ import annotations

import dataclasses
import json
import os
from pathlib import Path

import numpy as np
import pytest

from phong.errors import InputError
from phong.io import load_mesh_file
from phong.io.mtl import read_mtl
from phong.io.scenefile import load_scene
from phong.scene.materials import MAP_KEYS, TEXTURE_CHOICES, Material
from phong.scene.scene import COLOR_MATERIAL_CHOICES

TRIANGLE = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n"
# Fields a file supplies itself rather than by default
SUPPLIED = {"name", "extra"}


def png(path: Path, grey: bool = False) -> Path:
    """A 2x1 image: red and green, or two greys."""
    from PIL import Image

    if grey:
        Image.fromarray(np.array([[64, 192]], dtype=np.uint8), "L").save(path)
    else:
        pixels = np.array([[[255, 0, 0], [0, 255, 0]]], dtype=np.uint8)
        Image.fromarray(pixels, "RGB").save(path)
    return path


def mtl_material(tmp_path: Path, statements: str, name: str = "m") -> Material:
    """The one material of an OBJ whose MTL holds `statements` after "newmtl m"."""
    (tmp_path / "lib.mtl").write_text(f"newmtl {name}\n{statements}")
    (tmp_path / "model.obj").write_text(f"mtllib lib.mtl\nusemtl {name}\n{TRIANGLE}")
    parts = load_mesh_file(tmp_path / "model.obj")
    assert len(parts) == 1
    return parts[0].material


def mtl_error(tmp_path: Path, statements: str) -> InputError:
    (tmp_path / "lib.mtl").write_text(statements)
    (tmp_path / "model.obj").write_text(f"mtllib lib.mtl\nusemtl m\n{TRIANGLE}")
    with pytest.raises(InputError) as info:
        load_mesh_file(tmp_path / "model.obj")
    e = info.value
    assert e.source == str(tmp_path / "lib.mtl"), str(e)
    assert "\n" not in str(e) and "expected" in e.message, str(e)
    return e


def differences(actual: Material, expected: Material, skip: set[str]) -> list[str]:
    return [f"{f.name}: {getattr(actual, f.name)!r} != {getattr(expected, f.name)!r}"
            for f in dataclasses.fields(Material)
            if f.name not in SUPPLIED | skip and getattr(actual, f.name) != getattr(expected,
                                                                                     f.name)]


# --------------------------------------------------------------------------- MTL


MTL_MAPS = [  # (statement as exporters write it, the field it sets, its key in extra)
    ("map_Kd", "texture", "map_Kd"),
    ("map_Ks", "specular_map", "map_Ks"),
    ("map_Ns", "shininess_map", "map_Ns"),
    ("map_d", "alpha_map", "map_d"),
    ("map_Ke", "emission_map", "map_Ke"),
    ("norm", "normal_map", "norm"),
    ("bump", "bump_map", "bump"),
    ("map_Bump", "bump_map", "map_bump"),
    ("map_bump", "bump_map", "map_bump"),
    ("MAP_KS", "specular_map", "map_Ks"),  # statements are matched without regard to case
]


@pytest.mark.parametrize("statement, field, extra_key", MTL_MAPS)
def test_each_map_statement_sets_its_field_and_only_it(tmp_path, statement, field, extra_key):
    image = png(tmp_path / "map image.png")
    m = mtl_material(tmp_path, f"Kd 1 1 1\n{statement} map image.png\n")
    assert getattr(m, field) == str(image.resolve()) and os.path.isabs(getattr(m, field))
    assert m.maps() == {field: getattr(m, field)}
    assert differences(m, Material(diffuse=(1, 1, 1)), {field}) == []  # nothing else moves
    entry = m.extra[extra_key]  # kept as parsed, with the name as written
    assert entry["file"] == "map image.png" and entry["options"] == {}


def test_every_map_field_from_one_material(tmp_path):
    for name in ("kd", "ks", "ns", "d", "ke", "norm", "bump"):
        png(tmp_path / f"{name}.png", grey=name in ("ns", "d", "bump"))
    m = mtl_material(tmp_path, "map_Kd kd.png\nmap_Ks ks.png\nmap_Ns ns.png\nmap_d d.png\n"
                               "map_Ke ke.png\nnorm norm.png\nbump -bm 0.25 bump.png\n")
    expected = dict(zip(MAP_KEYS, ("kd", "ks", "ns", "d", "ke", "norm", "bump"), strict=True))
    assert {k: Path(v).stem for k, v in m.maps().items()} == expected
    assert m.bump_scale == 0.25
    # MTL has no statements for these: the defaults
    assert (m.texture_env, m.texture_filter, m.texture_wrap) == ("modulate", "trilinear",
                                                                 "repeat")


def test_a_material_without_maps_has_the_python_defaults(tmp_path):
    m = mtl_material(tmp_path, "")
    assert differences(m, Material(), set()) == [] and m.maps() == {}
    assert m.name == "m" and m.extra == {}


@pytest.mark.parametrize("options, scale", [("", 1.0), ("-bm 2.5 ", 2.5), ("-bm -1 ", -1.0),
                                            ("-BM 0.5 -clamp off ", 0.5)])
def test_bump_multiplier_is_the_bump_scale(tmp_path, options, scale):
    png(tmp_path / "h.png", grey=True)
    m = mtl_material(tmp_path, f"bump {options}h.png\n")
    assert m.bump_scale == scale and m.bump_map == str((tmp_path / "h.png").resolve())


def test_blenders_normal_map_through_map_bump_stays_a_bump_map(tmp_path):
    """Blender's OBJ exporter writes a normal map as map_Bump with -bm; the renderer tells a
    colour image from a grey one when it loads it."""
    normal = png(tmp_path / "normal.png")
    m = mtl_material(tmp_path, "Kd 0.8 0.8 0.8\nmap_Bump -bm 1.000000 normal.png\n")
    assert m.bump_map == str(normal.resolve()) and m.normal_map is None
    assert m.bump_scale == 1.0 and m.extra["map_bump"]["options"] == {"bm": 1.0}


def test_of_bump_and_map_bump_the_later_wins(tmp_path):
    png(tmp_path / "a.png", grey=True)
    png(tmp_path / "b.png", grey=True)
    m = mtl_material(tmp_path, "map_Bump -bm 2 a.png\nbump -bm 3 b.png\n")
    assert Path(m.bump_map).name == "b.png" and m.bump_scale == 3.0
    m = mtl_material(tmp_path, "bump -bm 3 b.png\nmap_Bump a.png\n")
    assert Path(m.bump_map).name == "a.png" and m.bump_scale == 1.0
    m = mtl_material(tmp_path, "bump b.png\nmap_Bump a.png\nbump -bm 4 b.png\n")
    assert Path(m.bump_map).name == "b.png" and m.bump_scale == 4.0


@pytest.mark.parametrize("statements, wrap", [
    ("map_Kd t.png\n", "repeat"),  # MTL's default, -clamp off
    ("map_Kd -clamp on t.png\n", "clamp"),
    ("map_Kd -clamp OFF t.png\n", "repeat"),
    ("map_Ks -clamp on t.png\n", "clamp"),  # no diffuse map: the first map that says
    ("map_Ks -clamp on t.png\nmap_Kd t.png\n", "repeat"),  # the diffuse map decides
    ("map_Kd -clamp off t.png\nmap_Ks -clamp on t.png\n", "repeat"),
    ("map_Ks -clamp off t.png\nnorm -clamp on t.png\n", "repeat"),
    ("map_Ka -clamp on t.png\n", "repeat"),  # a map that sets no field
])
def test_clamp_sets_the_wrap_mode(tmp_path, statements, wrap):
    png(tmp_path / "t.png")
    assert mtl_material(tmp_path, statements).texture_wrap == wrap


def test_map_ka_is_kept_in_extra_only(tmp_path):
    png(tmp_path / "ka.png")
    m = mtl_material(tmp_path, "map_Ka ka.png\n")
    assert m.maps() == {} and m.texture is None
    assert m.extra["map_Ka"]["path"] == str((tmp_path / "ka.png").resolve())


def test_offset_and_scale_are_kept_in_extra(tmp_path):
    png(tmp_path / "t.png")
    m = mtl_material(tmp_path, "map_Kd -o 0.5 0.25 -s 2 2 1 -mm 0 1 -imfchan R t.png\n")
    assert m.extra["map_Kd"]["options"] == {"o": (0.5, 0.25), "s": (2.0, 2.0, 1.0),
                                            "mm": (0.0, 1.0), "imfchan": "r"}
    assert m.texture == str((tmp_path / "t.png").resolve())


def test_a_windows_path_is_tried_with_slashes(tmp_path):
    (tmp_path / "maps").mkdir()
    png(tmp_path / "maps" / "spec.png")
    m = mtl_material(tmp_path, "map_Ks maps\\spec.png\n")
    assert m.specular_map == str((tmp_path / "maps" / "spec.png").resolve())


@pytest.mark.parametrize("statement", ["map_Kd", "map_Ks", "map_Ns", "map_d", "map_Ke", "norm",
                                       "bump", "map_Bump", "map_Ka", "disp", "decal", "refl",
                                       "map_Pr"])
def test_a_missing_map_names_the_file_line_statement_and_path(tmp_path, statement):
    png(tmp_path / "here.png")
    e = mtl_error(tmp_path, f"newmtl m\nKd 1 1 1\nmap_Kd here.png\n\n"
                            f"{statement} -bm 1 no such.png\n")
    assert e.where == "line 5"
    assert f'from {statement} "no such.png"' in e.message
    assert str((tmp_path / "no such.png").resolve()) in e.message
    assert "not found" in e.message


def test_a_map_that_is_a_folder_is_refused(tmp_path):
    (tmp_path / "tex").mkdir()
    e = mtl_error(tmp_path, "newmtl m\nnorm tex\n")
    assert e.where == "line 2" and "is a directory" in e.message
    assert str((tmp_path / "tex").resolve()) in e.message


@pytest.mark.parametrize("statement, fragment", [
    ("map_Ks -zz 1 t.png", 'unknown option "-zz"'),
    ("bump -bm t.png", 'expected a finite number after "-bm" in "bump"'),
    ("bump -bm on t.png", 'expected a finite number after "-bm"'),
    ("bump -bm inf t.png", 'expected a finite number after "-bm"'),
    ("map_Kd -clamp 1 t.png", 'expected on or off after "-clamp" in "map_Kd"'),
    ("map_Kd -blendu yes t.png", 'expected on or off after "-blendu"'),
    ("map_Ns -imfchan q t.png", 'expected one of r, g, b, m, l, z after "-imfchan"'),
    ("norm -clamp", '"-clamp"'),
    ("map_d -o 1 2", 'expected a file name after "map_d"'),
])
def test_bad_map_options_name_the_line(tmp_path, statement, fragment):
    png(tmp_path / "t.png")
    e = mtl_error(tmp_path, f"newmtl m\n{statement}\n")
    assert e.where == "line 2" and fragment in e.message, str(e)


def test_read_mtl_directly(tmp_path):
    png(tmp_path / "n.png")
    (tmp_path / "a.mtl").write_text("newmtl a\nnorm n.png\nnewmtl b\nKd 1 0 0\n")
    materials = read_mtl(tmp_path / "a.mtl")
    assert materials["a"].normal_map == str((tmp_path / "n.png").resolve())
    assert materials["b"].maps() == {}


# --------------------------------------------------------------------------- scene files


SCENE = """
[materials.full]
texture = "tex/kd.png"
specular_map = "tex/ks.png"
shininess_map = "tex/ns.png"
alpha_map = "tex/d.png"
emission_map = "tex/ke.png"
normal_map = "tex/norm.png"
bump_map = "tex/bump.png"
bump_scale = -0.5
texture_env = "decal"
texture_filter = "nearest"
texture_wrap = "mirror"

[materials.plain]

[[objects]]
mesh = "plane"
material = "full"

[[objects]]
mesh = "plane"
material = { texture = "tex/kd.png", texture_wrap = "clamp", texture_filter = "bilinear" }
"""


@pytest.fixture(params=["toml", "json"])
def scene(tmp_path, request):
    import tomllib

    (tmp_path / "tex").mkdir()
    for name in ("kd", "ks", "ns", "d", "ke", "norm", "bump"):
        png(tmp_path / "tex" / f"{name}.png")
    path = tmp_path / f"scene.{request.param}"
    text = SCENE if request.param == "toml" else json.dumps(tomllib.loads(SCENE))
    path.write_text(text)
    return tmp_path, load_scene(path)


def test_scene_file_map_keys_are_read(scene):
    root, s = scene
    full, inline = s.objects[0].material, s.objects[1].material
    names = ("kd", "ks", "ns", "d", "ke", "norm", "bump")
    assert full.maps() == {k: str((root / "tex" / f"{n}.png").resolve())
                           for k, n in zip(MAP_KEYS, names, strict=True)}
    assert full.bump_scale == -0.5
    assert (full.texture_env, full.texture_filter, full.texture_wrap) == ("decal", "nearest",
                                                                          "mirror")
    assert inline.texture == full.texture and inline.maps() == {"texture": full.texture}
    assert (inline.texture_env, inline.texture_filter, inline.texture_wrap) == (
        "modulate", "bilinear", "clamp")


def test_scene_file_material_left_empty_has_the_python_defaults(tmp_path):
    (tmp_path / "s.toml").write_text("[materials.m]\n[[objects]]\nmesh = \"cube\"\n"
                                     "material = \"m\"\n")
    m = load_scene(tmp_path / "s.toml").objects[0].material
    assert differences(m, Material(), set()) == []


@pytest.mark.parametrize("key", sorted(TEXTURE_CHOICES))
def test_each_texture_choice_is_accepted_and_others_listed(tmp_path, key):
    for choice in TEXTURE_CHOICES[key]:
        (tmp_path / "s.toml").write_text(f"[materials.m]\n{key} = \"{choice}\"\n"
                                         "[[objects]]\nmesh = \"cube\"\nmaterial = \"m\"\n")
        assert getattr(load_scene(tmp_path / "s.toml").objects[0].material, key) == choice
    path = tmp_path / "s.toml"
    path.write_text(f"[materials.m]\n{key} = \"Nearest\"\n")
    with pytest.raises(InputError) as info:
        load_scene(path)
    e = info.value
    assert e.source == str(path) and e.where == f"key materials.m.{key}"
    assert ", ".join(TEXTURE_CHOICES[key]) in e.message


@pytest.mark.parametrize("key", MAP_KEYS)
def test_each_scene_file_map_must_be_an_image(tmp_path, key):
    path = tmp_path / "s.toml"
    path.write_text(f"[materials.m]\n{key} = \"gone.png\"\n")
    with pytest.raises(InputError) as info:
        load_scene(path)
    e = info.value
    assert e.source == str(path) and e.where == f"key materials.m.{key}"
    assert str((tmp_path / "gone.png").resolve()) in e.message
    (tmp_path / "gone.png").write_text("not an image")
    with pytest.raises(InputError, match="cannot read image"):
        load_scene(path)


def test_unknown_material_key_lists_the_new_keys(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text("[materials.m]\nmap_Ks = \"x.png\"\n")
    with pytest.raises(InputError) as info:
        load_scene(path)
    for key in (*MAP_KEYS, "bump_scale", *TEXTURE_CHOICES):
        assert key in info.value.message


def test_a_texture_on_a_mesh_without_uvs_is_left_to_the_renderer(tmp_path):
    png(tmp_path / "t.png")
    (tmp_path / "tri.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    (tmp_path / "s.toml").write_text("[[objects]]\nmesh = \"tri.obj\"\n"
                                     "material = { texture = \"t.png\" }\n")
    obj = load_scene(tmp_path / "s.toml").objects[0]
    assert obj.material.texture == str((tmp_path / "t.png").resolve())


@pytest.mark.parametrize("mode", COLOR_MATERIAL_CHOICES)
def test_object_color_material_is_read(tmp_path, mode):
    path = tmp_path / "s.toml"
    path.write_text(f"[[objects]]\nmesh = \"cube\"\ncolor_material = \"{mode}\"\n")
    assert load_scene(path).objects[0].color_material == mode


def test_object_color_material_left_out_is_the_python_default(tmp_path):
    from phong import Object
    from phong.scene.shapes import cube

    path = tmp_path / "s.toml"
    path.write_text("[[objects]]\nmesh = \"cube\"\n")
    assert load_scene(path).objects[0].color_material == Object(cube()).color_material
