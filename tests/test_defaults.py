"""One set of defaults: a scene file that leaves a key out gets the Python type's default.

Each check walks `dataclasses.fields`, so a field added to a type later, or a default changed
on one side only, fails here. `phong.gl` is apart: it keeps GL's own defaults (GL_LIGHT1..7
black), which tests/gl/ checks against Mesa.
"""

from __future__ import annotations

import dataclasses
import json
import tomllib

import numpy as np
import pytest

from phong import Camera, Light, LightModel, Material, Object, RenderSettings
from phong.io import scenefile
from phong.io.scenefile import load_scene
from phong.scene.shapes import cube

MINIMAL = """
[render]
[camera]
[light_model]
[[lights]]
[[lights]]
[[lights]]
type = "point"
[[lights]]
type = "spot"
[materials.m]
[[objects]]
mesh = "cube"
[[objects]]
mesh = "cube"
material = "m"
"""
# Fields a file gives by itself, not by default: names come from the table or the position,
# the mesh from `mesh` (required); `extra` holds what a mesh file's materials bring.
SUPPLIED = {Material: {"name", "extra"}, Object: {"mesh", "name"}}


def same_fields(actual, expected, skip: set[str] | None = None) -> list[str]:
    """The fields (besides SUPPLIED and `skip`) where `actual` differs from `expected`."""
    skip = SUPPLIED.get(type(expected), set()) | (skip or set())
    diff = []
    for f in dataclasses.fields(expected):
        if f.name in skip:
            continue
        a, e = getattr(actual, f.name), getattr(expected, f.name)
        equal = (np.array_equal(a, e) if isinstance(e, np.ndarray) else
                 type(a) is type(e) and a == e)
        if not equal:
            diff.append(f"{type(expected).__name__}.{f.name}: file {a!r}, Python {e!r}")
    return diff


@pytest.fixture(params=["toml", "json"])
def minimal(tmp_path, request):
    path = tmp_path / f"scene.{request.param}"
    text = MINIMAL if request.param == "toml" else json.dumps(tomllib.loads(MINIMAL))
    path.write_text(text)
    return load_scene(path)


def test_a_key_left_out_is_the_python_default(minimal):
    s = minimal
    light_defaults = [Light(), Light(), Light(type="point"), Light(type="spot")]
    diff = (same_fields(s.settings, RenderSettings()) + same_fields(s.camera, Camera())
            + same_fields(s.light_model, LightModel()))
    for light, expected in zip(s.lights, light_defaults, strict=True):
        diff += same_fields(light, expected)
    for obj in s.objects:
        diff += same_fields(obj, Object(cube()), skip={"material"})
        diff += same_fields(obj.material, Material())  # field by field, its name apart
    assert diff == []


def test_every_light_is_white_the_second_as_the_first(minimal):
    for light in minimal.lights:
        assert light.diffuse == light.specular == (1.0, 1.0, 1.0) == Light().diffuse
        assert light.ambient == (0.0, 0.0, 0.0) and light.space == "world"


def test_every_python_field_has_a_scene_file_key():
    """What Python can set, a file can: each field is a key of the same name."""
    from phong.io.scenefile_camera import CAMERA_KEYS
    from phong.io.scenefile_lights import LIGHT_KEYS, MODEL_KEYS

    for kind, keys in ((RenderSettings, scenefile.RENDER_KEYS), (Camera, CAMERA_KEYS),
                       (LightModel, MODEL_KEYS), (Light, LIGHT_KEYS),
                       (Material, scenefile.MATERIAL_KEYS)):
        fields = {f.name for f in dataclasses.fields(kind)} - SUPPLIED.get(kind, set())
        assert fields - keys == set(), kind.__name__
    # an object's transform is given as translate, rotate and scale
    fields = {f.name for f in dataclasses.fields(Object)} - SUPPLIED[Object] - {"transform"}
    assert fields - scenefile.OBJECT_KEYS == set()


LIGHT_CASES = [  # (the keys given, the type both sides infer)
    ({}, "directional"),
    ({"position": [1, 2, 3]}, "point"),
    ({"direction": [0, 1, 0]}, "directional"),
    ({"spot_cutoff": 30}, "spot"),
    ({"position": [0, 0, 0], "spot_direction": [0, 0, -1]}, "spot"),
]


@pytest.mark.parametrize("keys,kind", LIGHT_CASES)
def test_a_lights_type_follows_from_its_keys_in_python_as_in_files(tmp_path, keys, kind):
    lines = "\n".join(f"{k} = {json.dumps(v)}" for k, v in keys.items())
    (tmp_path / "s.toml").write_text(f"[[lights]]\n{lines}\n")
    from_file = load_scene(tmp_path / "s.toml").lights[0]
    from_python = Light(**keys)
    assert from_python.type == from_file.type == kind
    assert from_python == from_file


@pytest.mark.parametrize("keys,key", [
    ({"type": "directional", "position": (0, 1, 0)}, "position"),
    ({"type": "point", "direction": (0, 1, 0)}, "direction"),
    ({"type": "point", "spot_exponent": 4}, "spot_exponent"),
])
def test_keys_of_another_light_type_are_refused_in_python_as_in_files(tmp_path, keys, key):
    from phong.errors import InputError

    with pytest.raises(InputError) as py:
        Light(**keys)
    assert py.value.where == f"key {key}"
    lines = "\n".join(f"{k} = {json.dumps(v)}" for k, v in keys.items())
    (tmp_path / "s.toml").write_text(f"[[lights]]\n{lines}\n")
    with pytest.raises(InputError) as f:
        load_scene(tmp_path / "s.toml")
    assert f.value.where == f"key lights[0].{key}" and f.value.message == py.value.message


def test_an_inferred_light_survives_replace_and_pickle():
    import pickle

    point = Light(position=(1, 2, 3))
    assert point.replace(diffuse=(1, 0, 0)).type == "point"
    directional = Light().replace(type="point")  # its direction was never given
    assert directional.type == "point"
    assert pickle.loads(pickle.dumps(point)) == point


def test_a_light_changes_type_by_replace_and_comes_back_from_its_fields():
    import json

    point = Light(position=(1, 1, 1))
    sun = point.replace(type="directional", direction=(0, 1, 0))  # the position is dropped
    assert sun.type == "directional" and sun == Light(direction=(0, 1, 0))
    spot = Light(type="spot", position=(0, 0, 0), spot_cutoff=30)
    assert spot.replace(type="point") == Light(position=(0, 0, 0))
    for light in (Light(direction=(1, 2, 3)), point, spot, Light(space="view")):
        fields = json.loads(json.dumps(dataclasses.asdict(light)))
        assert Light(**fields) == light  # a default value of another type's key is no conflict
