"""The Python API checks what it is given: every bad value raises InputError naming the
argument, before anything reaches a kernel (issue 7, the scene model and render)."""

from __future__ import annotations

import subprocess
import sys
import textwrap

import numpy as np
import pytest

import phong
from phong import Camera, InputError, Light, LightModel, Material, Mesh, Object, Scene
from phong.scene.shapes import sphere

TRI = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float32)


@pytest.mark.parametrize("faces,match", [
    (np.array([[0, 1, 3]]), "indices 0..2"),
    (np.array([[0, -1, 2]]), "indices 0..2"),
    (np.array([[0, 1, 2, 0]]), r"\(F, 3\) integers"),
    (np.array([[0.0, 1.0, 2.0]]), r"\(F, 3\) integers"),
    (np.array([0, 1, 2]), r"\(F, 3\) integers"),
    (np.array([[True, False, True]]), r"\(F, 3\) integers"),
])
def test_mesh_refuses_faces_that_would_read_past_the_vertices(faces, match):
    with pytest.raises(InputError, match=match) as e:
        Mesh(TRI, faces)
    assert e.value.where == "argument Mesh.faces"


@pytest.mark.parametrize("positions,match", [
    (np.zeros((3, 2)), r"\(N, 3\) numbers"),
    (np.array([[0, 0, 0], [1, np.nan, 0], [0, 1, 0]]), "row 1"),
    (np.array([[0, 0, 0], [1e39, 0, 0], [0, 1, 0]]), "row 1"),  # beyond float32
    (np.array([["a", "b", "c"]] * 3), "numbers"),
])
def test_mesh_refuses_positions_of_the_wrong_shape_or_not_finite(positions, match):
    with pytest.raises(InputError, match=match):
        Mesh(positions, np.array([[0, 1, 2]]))


def test_mesh_checks_normals_and_uvs_per_vertex():
    with pytest.raises(InputError, match="2 rows for 3 vertices"):
        Mesh(TRI, [[0, 1, 2]], normals=np.ones((2, 3)))
    with pytest.raises(InputError, match="uvs row 0"):
        Mesh(TRI, [[0, 1, 2]], uvs=np.full((3, 2), np.inf))


def test_mesh_converts_good_input_once():
    m = Mesh(TRI.astype(np.float64), np.array([[0, 1, 2]], dtype=np.int64))
    assert m.positions.dtype == np.float32 and m.faces.dtype == np.int32
    assert m.positions.flags.c_contiguous and m.faces.flags.c_contiguous
    same = Mesh(m.positions, m.faces)
    assert same.positions is m.positions and same.faces is m.faces  # no copy when right


@pytest.mark.parametrize("make,where", [
    (lambda: Material(shininess=-1), "key shininess"),
    (lambda: Material(diffuse=(np.nan, 0, 0)), "key diffuse"),
    (lambda: Material(ior=0), "key ior"),
    (lambda: Material(diffuse=(1, 1)), "key diffuse"),
    (lambda: Light(diffuse=(1, 1)), "key diffuse"),
    (lambda: Light(direction=(np.nan, 1, 0)), "key direction"),
    (lambda: Light(type="point", position=(0, np.inf, 0)), "key position"),
    (lambda: Light(spot_exponent=float("nan")), "key spot_exponent"),
    (lambda: Light(shadows="yes"), "key shadows"),
    (lambda: LightModel(ambient=(np.nan,) * 3), "key ambient"),
    (lambda: LightModel(two_side="yes"), "key two_side"),
    (lambda: Camera(eye=(np.nan, 0, 5)), "key camera.eye"),
    (lambda: Camera(near=float("nan")), "key camera.near"),
    (lambda: Object(np.zeros((3, 3))), "argument Object.mesh"),
    (lambda: Object(sphere(8, 4), "plastic"), "argument Object.material"),
    (lambda: Object(sphere(8, 4), transform=np.eye(3)), "argument Object.transform"),
    (lambda: Object(sphere(8, 4), transform=np.full((4, 4), np.nan)),
     "argument Object.transform"),
    (lambda: Object(sphere(8, 4), crease_angle=200), "argument Object.crease_angle"),
    (lambda: Scene(objects=[sphere(8, 4)]), "argument Scene.objects[0]"),
    (lambda: Scene(lights=Light()), "argument Scene.lights"),
    (lambda: Scene(camera="front"), "argument Scene.camera"),
])
def test_scene_model_refuses_bad_values_naming_them(make, where):
    with pytest.raises(InputError) as e:
        make()
    assert e.value.where == where


SCENE = Scene(lights=[Light()], objects=[Object(sphere(8, 4))])


@pytest.mark.parametrize("kwargs,where", [
    (dict(samples=True), "key render.samples"),
    (dict(samples=4.0), "key render.samples"),
    (dict(cull="yes"), "argument cull"),
    (dict(clamp=1), "argument clamp"),
    (dict(background=(1, 2)), "argument background"),
    (dict(background=(0, np.nan, 0)), "argument background"),
    (dict(progress="yes"), "argument progress"),
])
def test_render_refuses_arguments_of_the_wrong_kind(kwargs, where):
    with pytest.raises(InputError) as e:
        phong.render(SCENE, 8, 8, **kwargs)
    assert e.value.where == where


def test_render_refuses_what_is_not_a_scene():
    with pytest.raises(InputError, match="expected a phong.Scene"):
        phong.render([Object(sphere(8, 4))], 8, 8)


def test_bad_meshes_never_reach_a_kernel_in_a_fresh_process():
    """What used to segfault (exit 139) or abort (134) now raises InputError: run where a
    crash would be seen."""
    code = textwrap.dedent("""
        import numpy as np, phong
        from phong import InputError, Mesh
        p = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float32)
        for faces in ([[0, 1, 10**9]], [[0, -5, 2]], [[-2**31, 0, 1]]):
            try:
                Mesh(p, np.array(faces, dtype=np.int32))
            except InputError:
                continue
            raise SystemExit("accepted " + str(faces))
        print("ok")
    """)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0 and r.stdout.strip() == "ok", (r.returncode, r.stderr[-500:])


@pytest.mark.parametrize("name,kw,match", [
    ("x.npy", {"srgb": True}, "srgb=True applies to PNG"),
    ("x.npy", {"bits": 16}, "bits=16 applies to PNG"),
    ("x.png", {"bits": 12}, "expected 8 or 16"),
    ("x.png", {"bits": 8.0}, "expected 8 or 16"),
    ("x.png", {"srgb": "yes"}, "expected True or False"),
])
def test_image_save_refuses_options_that_do_not_apply(tmp_path, name, kw, match):
    img = phong.render(Scene(objects=[Object(sphere(slices=8, stacks=4))]), 8, 6)
    with pytest.raises(InputError, match=match):
        img.save(tmp_path / name, **kw)
    assert list(tmp_path.iterdir()) == []  # refused before anything is written


def test_a_mesh_keeps_read_only_copies_so_later_edits_cannot_reach_the_kernels():
    """The kernels trust a Mesh's indices: editing the caller's arrays afterwards (a numpy
    habit) must not make them read out of bounds, and the Mesh's own cannot be edited."""
    positions = TRI.copy()
    faces = np.array([[0, 1, 2]], dtype=np.int32)
    mesh = Mesh(positions, faces)
    faces[0, 0] = 10**6
    positions[0, 0] = np.nan
    assert mesh.faces.tolist() == [[0, 1, 2]] and np.isfinite(mesh.positions).all()
    with pytest.raises(ValueError, match="read-only"):
        mesh.faces[0, 0] = 10**6
    img = phong.render(Scene(lights=[Light()], objects=[Object(mesh)]), 8, 6)
    assert np.isfinite(img.rgb).all()


@pytest.mark.parametrize("shading", ["flat", "constant", "gouraud", "phong"])
def test_coordinates_near_float32s_limit_render_without_numpy_warnings(shading):
    """A sphere of radius 1e37 seen from 1e38 away: every intermediate that float32 cannot
    hold (centroid sums, cross products) is computed in float64."""
    m = sphere(slices=12, stacks=6)
    big = Mesh(m.positions.astype(np.float64) * 1e37, m.faces)
    scene = Scene(camera=Camera(eye=(0.0, 0.0, 1e38), near=1e36, far=3e38), lights=[Light()],
                  objects=[Object(big)])
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        img = phong.render(scene, 16, 16, shading=shading)
    assert np.isfinite(img.rgb).all() and (img.depth < 1.0).any()


def test_an_image_repr_is_one_line_with_its_size_range_and_coverage():
    img = phong.render(Scene(lights=[Light()], objects=[Object(sphere(slices=16, stacks=8))]),
                       40, 30)
    text = repr(img)
    assert "\n" not in text and len(text) < 120, text
    assert text.startswith("Image(40x30, rgb float32 in [0, ")
    assert f"{int((img.depth < 1.0).sum())} of 1200 pixels drawn" in text


def test_an_object_without_a_material_takes_the_default():
    """A PLY or STL part comes without a material: Object(mesh, None) renders with GL's."""
    from phong.scene.materials import DEFAULT_MATERIAL

    obj = Object(sphere(8, 4), None)
    assert obj.material is DEFAULT_MATERIAL
    img = phong.render(Scene(lights=[Light()], objects=[obj]), 16, 12)
    assert np.isfinite(img.rgb).all() and (img.depth < 1.0).any()


def test_frozen_types_make_checked_changed_copies_with_replace():
    scene = Scene(lights=[Light()], objects=[Object(sphere(8, 4))])
    moved = scene.replace(camera=scene.camera.replace(eye=(0.0, 1.0, 6.0)))
    assert moved.camera.eye == (0.0, 1.0, 6.0) and scene.camera.eye == (0.0, 0.0, 5.0)
    assert moved.objects == scene.objects
    brighter = Material().replace(diffuse=(1.0, 1.0, 1.0))
    assert brighter.diffuse == (1.0, 1.0, 1.0) and Material().diffuse == (0.8, 0.8, 0.8)
    with pytest.raises(InputError, match="near"):
        scene.camera.replace(near=-1.0)  # checked as a new one is
    assert Light().replace(type="point").type == "point"
    assert LightModel().replace(two_side=True).two_side
