"""Render passes against geometry: linear depth of a tilted plane against the ray-plane
intersection at every pixel centre, normals of a sphere against the ray-sphere
intersection, ids and materials of several objects, the coverage mask, and the CLI."""

from __future__ import annotations

import math
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from PIL import Image as PILImage

import phong
from phong import Camera, Light, LightModel, Material, Mesh, Object, Scene
from phong.errors import InputError
from phong.raster.passes import PASSES
from phong.scene.shapes import cube, plane, sphere

W, H = 64, 48


def _rays(cam: Camera, width: int, height: int) -> np.ndarray:
    """(H, W, 3) view-space directions through the pixel centres (z = -1), top row first."""
    t = math.tan(math.radians(cam.fov_y) / 2.0)
    x = ((np.arange(width) + 0.5) / width * 2.0 - 1.0) * t * width / height
    y = (1.0 - (np.arange(height) + 0.5) / height * 2.0) * t
    d = np.empty((height, width, 3))
    d[..., 0], d[..., 1], d[..., 2] = x[None, :], y[:, None], -1.0
    return d


def _world_to_view(cam: Camera, p) -> np.ndarray:
    m = cam.view_from_world()
    return m[:3, :3] @ np.asarray(p, dtype=np.float64) + m[:3, 3]


def test_linear_depth_of_a_tilted_plane_is_the_ray_plane_distance():
    cam = Camera(eye=(0.5, 0.3, 6.0), target=(0.0, 0.0, 0.0))
    n = np.array([0.3, 0.2, 1.0]) / np.linalg.norm([0.3, 0.2, 1.0])
    u = np.cross(n, [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    corners = np.array([s * 20 * u + t * 20 * v for s, t in ((-1, -1), (1, -1), (1, 1),
                                                               (-1, 1))])
    quad = Mesh(corners, [[0, 1, 2], [0, 2, 3]])
    img = phong.render(Scene(camera=cam, objects=[Object(quad)]), W, H,
                       passes=("linear_depth", "mask"))
    d = _rays(cam, W, H)
    nv = cam.view_from_world()[:3, :3] @ n
    p0 = _world_to_view(cam, (0.0, 0.0, 0.0))
    t = (nv @ p0) / (d @ nv)  # distance along each ray in units of its z (d.z = -1)
    assert (img.mask == 1.0).all()
    np.testing.assert_allclose(img.linear_depth, t, rtol=2e-4)


def test_linear_depth_is_zero_where_nothing_is_drawn_and_agrees_with_window_depth():
    cam = Camera(eye=(0.0, 0.0, 5.0), near=0.5, far=50.0)
    img = phong.render(Scene(camera=cam, objects=[Object(sphere(slices=32, stacks=16))]), W, H,
                       passes=["linear_depth", "object_id"])
    hit = img.object_id >= 0
    assert hit.any() and (~hit).any()
    assert (img.linear_depth[~hit] == 0.0).all() and (img.depth[~hit] == 1.0).all()
    # window depth from the eye distance, as the perspective projection maps it
    z_ndc = (cam.far + cam.near) / (cam.far - cam.near) - \
        2.0 * cam.far * cam.near / ((cam.far - cam.near) * img.linear_depth[hit])
    np.testing.assert_allclose((z_ndc + 1.0) / 2.0, img.depth[hit], atol=2e-6)
    assert ((img.linear_depth[hit] > 4.0) & (img.linear_depth[hit] < 5.0)).all()


@pytest.mark.parametrize("shading", ["phong", "gouraud"])
def test_normals_of_a_sphere_are_the_ray_sphere_normals(shading):
    cam = Camera(eye=(1.0, 2.0, 4.0), target=(0.0, 0.0, 0.0), fov_y=40.0)
    mesh = sphere(radius=1.0, slices=256, stacks=128)
    img = phong.render(Scene(camera=cam, lights=[Light()], objects=[Object(mesh)]), W, H,
                       shading=shading, passes=("normals", "object_id"))
    d = _rays(cam, W, H)
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    c = _world_to_view(cam, (0.0, 0.0, 0.0))  # ray-sphere: |t d - c| = 1
    b = d @ c
    disc = b * b - (c @ c - 1.0)
    inside = disc > 0.05  # away from the silhouette, where the tessellation decides
    t = b - np.sqrt(np.where(inside, disc, 0.0))
    hit_view = t[..., None] * d
    rot = cam.view_from_world()[:3, :3]
    expected = (hit_view - c) @ rot  # view -> world: the rotation's transpose
    got = img.normals[inside]
    assert (img.object_id[inside] == 0).all()
    np.testing.assert_allclose(np.linalg.norm(got, axis=-1), 1.0, atol=1e-5)
    angle = np.degrees(np.arccos(np.clip((got * expected[inside]).sum(-1), -1, 1)))
    assert angle.max() < 0.5, angle.max()
    assert (img.normals[img.object_id < 0] == 0.0).all()


def test_flat_normals_of_a_cube_are_its_face_normals():
    cam = Camera(eye=(3.0, 2.5, 4.0))
    img = phong.render(Scene(camera=cam, objects=[Object(cube(),
                                                         transform=phong.transform_matrix(
                                                             rotate=(0, 0, 0)))]),
                       W, H, shading="flat", passes=("normals", "object_id"))
    n = img.normals[img.object_id == 0]
    axes = {tuple(r) for r in np.round(n, 5).tolist()}
    assert axes == {(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)}


def _two_spheres_and_a_shared_material():
    red = Material(diffuse=(0.9, 0.1, 0.1), name="red")
    blue = Material(diffuse=(0.1, 0.2, 0.9), name="blue")
    ball = sphere(radius=0.8, slices=32, stacks=16)
    objects = [Object(ball, red, transform=phong.transform_matrix(translate=(-1.5, 0, 0)),
                      name="left"),
               Object(ball, blue, transform=phong.transform_matrix(translate=(1.5, 0, 0)),
                      name="right"),
               Object(ball, Material(diffuse=(0.9, 0.1, 0.1), name="red"),
                      transform=phong.transform_matrix(translate=(0, 1.6, 0)), name="top")]
    return Scene(camera=Camera(eye=(0, 0, 6)), lights=[Light()], objects=objects)


def test_object_and_material_ids_of_three_objects():
    scene = _two_spheres_and_a_shared_material()
    assert scene.materials() == [scene.objects[0].material, scene.objects[1].material]
    img = phong.render(scene, W, H, passes=("object_id", "material_id", "albedo"))
    cam = scene.camera
    for i, centre in enumerate([(-1.5, 0, 0), (1.5, 0, 0), (0, 1.6, 0)]):
        clip = cam.clip_from_view(W / H) @ np.append(_world_to_view(cam, centre), 1.0)
        col = int((clip[0] / clip[3] + 1) / 2 * W)
        row = int((1 - clip[1] / clip[3]) / 2 * H)
        assert img.object_id[row, col] == i
        assert img.material_id[row, col] == [0, 1, 0][i]  # equal materials share an id
    assert set(np.unique(img.object_id)) == {-1, 0, 1, 2}
    for i, obj in enumerate(scene.objects):
        np.testing.assert_array_equal(img.albedo[img.object_id == i],
                                      np.float32(obj.material.diffuse)[None, :]
                                      .repeat((img.object_id == i).sum(), 0))
    assert (img.material_id[img.object_id < 0] == -1).all()
    assert (img.albedo[img.object_id < 0] == 0.0).all()
    # point-sampled at the pixel centres: with one sample the ids are the colour's pixels
    bg = (img.rgb == 0.0).all(axis=-1)
    assert np.array_equal(bg, img.object_id < 0)
    assert np.array_equal(img.depth < 1.0, img.object_id >= 0)


def test_two_sided_lighting_gives_the_back_material_on_back_faces():
    front = Material(diffuse=(1.0, 0.0, 0.0), name="front")
    back = Material(diffuse=(0.0, 0.0, 1.0), name="back")
    # the plane faces +y; seen from below, its back is towards the eye
    scene = Scene(camera=Camera(eye=(0.0, -4.0, 0.1)), lights=[Light()],
                  objects=[Object(plane(40.0), front, back)],
                  light_model=LightModel(two_side=True))
    img = phong.render(scene, W, H, passes=("material_id", "albedo"))
    drawn = img.material_id >= 0
    assert drawn.all()
    assert (img.material_id == 1).all() and np.allclose(img.albedo, (0.0, 0.0, 1.0))
    one_sided = phong.render(scene.replace(light_model=LightModel(two_side=False)), W, H,
                             passes=("material_id",))
    assert (one_sided.material_id == 0).all()
    # and from above, its front
    above = phong.render(scene.replace(camera=Camera(eye=(0.0, 4.0, 0.1))), W, H,
                         passes=("material_id",))
    assert (above.material_id == 0).all()


def test_the_mask_is_the_covered_fraction_of_each_pixel():
    scene = _two_spheres_and_a_shared_material()
    one = phong.render(scene, W, H, passes=("mask", "object_id"))
    assert np.array_equal(one.mask, (one.object_id >= 0).astype(np.float32))
    four = phong.render(scene, W, H, samples=4, passes=("mask",))
    assert set(np.unique(four.mask)) <= {0.0, 0.25, 0.5, 0.75, 1.0}
    edge = (four.mask > 0) & (four.mask < 1)
    assert edge.sum() > 20
    # the colour's edges: a pixel's colour is its covered fraction of the object's colour
    bg = phong.render(scene, W, H, samples=4, background=(1, 1, 1))
    np.testing.assert_allclose(bg.rgb - four.rgb, (1.0 - four.mask)[..., None]
                               .repeat(3, -1), atol=1e-6)


def test_passes_are_none_unless_asked_and_bad_names_are_refused():
    scene = _two_spheres_and_a_shared_material()
    img = phong.render(scene, 16, 12)
    assert img.passes == ("depth",) and img.normals is None and img.object_id is None
    every = phong.render(scene, 16, 12, passes=PASSES)
    assert every.passes == PASSES
    assert every.object_id.dtype == np.int32 and every.material_id.dtype == np.int32
    for name in ("linear_depth", "mask", "depth"):
        assert getattr(every, name).dtype == np.float32
    assert every.normals.shape == every.albedo.shape == (12, 16, 3)
    assert "object_id" in repr(every) and "\n" not in repr(every)
    assert phong.render(scene, 16, 12, passes="mask").passes == ("depth", "mask")
    for bad in (("depth", "color"), 3, ("Normals",)):
        with pytest.raises(InputError, match="passes"):
            phong.render(scene, 16, 12, passes=bad)


def test_save_pass_writes_npy_and_16_bit_png(tmp_path):
    scene = _two_spheres_and_a_shared_material()
    img = phong.render(scene, W, H, samples=4, passes=("object_id", "mask", "normals"))
    img.save_pass("object_id", tmp_path / "id.png")
    png = PILImage.open(tmp_path / "id.png")
    assert png.mode == "I;16"
    assert np.array_equal(np.array(png).astype(np.int32) - 1, img.object_id)
    img.save_pass("mask", tmp_path / "mask.png")
    np.testing.assert_allclose(np.array(PILImage.open(tmp_path / "mask.png")) / 65535.0,
                               img.mask, atol=1e-5)
    img.save_pass("normals", tmp_path / "n.npy")
    assert np.array_equal(np.load(tmp_path / "n.npy"), img.normals)
    with pytest.raises(InputError, match="saved as .npy"):
        img.save_pass("normals", tmp_path / "n.png")
    with pytest.raises(InputError, match="no albedo pass"):
        img.save_pass("albedo", tmp_path / "a.npy")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["id.png", "mask.png", "n.npy"]


def test_cli_writes_the_passes_beside_the_output(tmp_path):
    scene = tmp_path / "s.toml"
    scene.write_text(textwrap.dedent("""
        [render]
        width = 40
        height = 30
        [[lights]]
        type = "directional"
        direction = [0, 0, 1]
        [[objects]]
        mesh = "sphere"
        """))
    run = subprocess.run([sys.executable, "-m", "phong", "render", str(scene), "-o",
                          str(tmp_path / "out.png"), "-q", "--passes",
                          "object_id,linear_depth,mask,normals"],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["out.linear_depth.npy", "out.mask.png", "out.normals.npy",
                     "out.object_id.png", "out.png", "s.toml"]
    depth = np.load(tmp_path / "out.linear_depth.npy")
    ids = np.array(PILImage.open(tmp_path / "out.object_id.png")).astype(np.int32) - 1
    assert depth.shape == (30, 40) and ((depth > 0) == (ids == 0)).all()
    bad = subprocess.run([sys.executable, "-m", "phong", "render", str(scene), "-o",
                          str(tmp_path / "x.png"), "--passes", "depth,colour"],
                         capture_output=True, text=True, timeout=300)
    assert bad.returncode == 2 and "unknown pass 'colour'" in bad.stderr
    assert not (tmp_path / "x.png").exists()


@pytest.mark.nojit
@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("flat,two_side,ortho", [(False, False, False), (True, True, False),
                                                 (False, True, True), (True, False, True)])
def test_the_passes_kernel_equals_its_numpy_twin(seed, flat, two_side, ortho):
    from reference.passes import passes as twin

    from phong._kernels.passes import fill_passes

    rng = np.random.default_rng(seed)
    n_vert, n_face, h, w = 30, 40, 7, 9
    view_pos = rng.normal(size=(n_vert, 3)).astype(np.float32) - np.float32([0, 0, 5])
    view_nrm = rng.normal(size=(n_vert, 3)).astype(np.float32)
    view_nrm[0] = 0.0  # a zero normal: zero out
    faces = rng.integers(0, n_vert, size=(n_face, 3)).astype(np.int32)
    faces[0] = (1, 1, 2)  # degenerate: zero face normal
    face_obj = rng.integers(0, 3, size=n_face).astype(np.int32)
    obj_mat = rng.integers(0, 4, size=(3, 2)).astype(np.int32)
    obj_mirror = np.array([False, True, False])
    row_diffuse = rng.random((4, 3)).astype(np.float32)
    row_id = np.array([0, 1, 0, 2], dtype=np.int32)
    face_id = rng.integers(-1, n_face, size=(h, w)).astype(np.int32)
    bary = rng.random((h, w, 3)).astype(np.float32)
    bary /= bary.sum(axis=-1, keepdims=True)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    out = {"linear_depth": np.empty((h, w), np.float32),
           "normals": np.empty((h, w, 3), np.float32),
           "albedo": np.empty((h, w, 3), np.float32),
           "object_id": np.empty((h, w), np.int32), "material_id": np.empty((h, w), np.int32)}
    fill_passes(face_id, bary, faces, view_pos, view_nrm, face_obj, obj_mat, obj_mirror,
                row_diffuse, row_id, q, flat, two_side, ortho, out["linear_depth"],
                out["normals"], out["albedo"], out["object_id"], out["material_id"])
    ref = twin(face_id, bary, faces, view_pos, view_nrm, face_obj, obj_mat, obj_mirror,
               row_diffuse, row_id, q, flat, two_side, ortho)
    for name in out:
        np.testing.assert_allclose(out[name], ref[name], atol=1e-6, err_msg=name)
    # a pass not wanted is an empty array, left alone
    empty = np.empty((0, 0), np.float32)
    ids = np.empty((h, w), np.int32)
    fill_passes(face_id, bary, faces, view_pos, view_nrm, face_obj, obj_mat, obj_mirror,
                row_diffuse, row_id, q, flat, two_side, ortho, empty,
                np.empty((0, 0, 3), np.float32), np.empty((0, 0, 3), np.float32), ids,
                np.empty((0, 0), np.int32))
    assert np.array_equal(ids, ref["object_id"])


@pytest.mark.filterwarnings("ignore::phong.errors.PhongWarning")
def test_passes_of_an_empty_scene_say_nothing_was_drawn():
    img = phong.render(Scene(), 8, 6, passes=PASSES)
    assert (img.object_id == -1).all() and (img.material_id == -1).all()
    assert (img.mask == 0).all() and (img.linear_depth == 0).all() and (img.normals == 0).all()
    assert phong.render(Scene(), 8, 6, passes=None).passes == ("depth",)


def test_the_memory_check_counts_the_passes(monkeypatch):
    from phong.errors import ResourceError
    from phong.raster import request

    need = request.estimate_bytes(0, 0, 4000, 4000)
    monkeypatch.setattr(request, "available_bytes", lambda: need + 1000)
    request.check_memory(0, 0, 4000, 4000)
    with pytest.raises(ResourceError, match="GiB"):
        request.check_memory(0, 0, 4000, 4000, ("normals",))


@pytest.mark.parametrize("scale", [(-1, 1, 1), (1, -1, 0.5)])
def test_a_mirrored_object_keeps_its_normals_outward_in_every_shading_model(scale):
    """A mirroring transform reverses the winding; flat shading's face normal is turned
    back out, as the normal matrix turns the vertex normals Gouraud and Phong use."""
    cam = Camera(eye=(0.0, 0.0, 4.0))
    mesh = sphere(slices=48, stacks=24)
    light = Light(type="point", position=(0.0, 0.0, 4.0), space="world")
    plain = Scene(camera=cam, lights=[light], objects=[Object(mesh)])
    mirrored = plain.replace(objects=[Object(mesh, transform=phong.transform_matrix(
        scale=scale))])
    for shading in ("flat", "gouraud", "phong"):
        a = phong.render(plain, W, H, shading=shading, passes=("normals", "object_id"))
        b = phong.render(mirrored, W, H, shading=shading, passes=("normals", "object_id"))
        hit = b.object_id >= 0
        towards_eye = b.normals[hit] @ np.array([0.0, 0.0, 1.0])
        assert (towards_eye > 0).mean() > 0.99, shading
        centre = (H // 2, W // 2)
        np.testing.assert_allclose(b.rgb[centre], a.rgb[centre], atol=0.05)


def test_all_names_every_pass_in_python_and_on_the_command_line():
    from phong.apps.cli import _pass_names

    scene = _two_spheres_and_a_shared_material()
    assert phong.render(scene, 8, 6, passes="all").passes == PASSES
    assert _pass_names("all,mask") == PASSES
    assert _pass_names("mask, object_id") == ("mask", "object_id")


def test_any_passes_argument_is_a_list_of_names_or_a_clear_error():
    from hypothesis import given, settings
    from hypothesis import strategies as st

    from phong.raster.passes import check_passes

    anything = st.one_of(st.none(), st.integers(), st.floats(), st.text(max_size=12),
                         st.binary(max_size=4), st.sampled_from(PASSES + ("all",)))

    @settings(max_examples=300, deadline=None)
    @given(st.one_of(anything, st.lists(anything, max_size=5),
                     st.tuples(anything, anything), st.dictionaries(st.text(max_size=3),
                                                                    anything, max_size=2)))
    def run(value):
        try:
            names = check_passes(value)
        except InputError as e:
            assert e.where == "argument passes" and "expected" in e.message
            return
        assert isinstance(names, tuple) and set(names) <= set(PASSES)
        assert len(names) == len(set(names))

    run()
