"""Reflection (environment) mapping: a mirror sphere shows the environment along
R = 2(N·V)N - V, cube and latitude-longitude forms of one sky agree, the background shows it."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

import phong
from phong.errors import InputError
from phong.scene import shapes

COLORS = {  # the six faces of the test environment: +X, -X, +Y, -Y, +Z, -Z
    0: (1.0, 0.0, 0.0), 1: (0.0, 1.0, 1.0), 2: (0.0, 1.0, 0.0), 3: (1.0, 0.0, 1.0),
    4: (0.0, 0.0, 1.0), 5: (1.0, 1.0, 0.0)}
MIRROR = phong.Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), specular=(0, 0, 0),
                        reflective=(1.0, 1.0, 1.0))
N = 128


def _six_colours(size=8) -> phong.Environment:
    faces = [np.broadcast_to(np.array(COLORS[k]) * 255, (size, size, 3)).astype(np.uint8)
             for k in range(6)]
    return phong.Environment.cube(*faces)


def _mirror_scene(env, **kw):
    ball = phong.Object(shapes.sphere(radius=1.0, slices=256, stacks=128), MIRROR)
    return phong.Scene(camera=phong.Camera(eye=(0, 0, 4), fov_y=40, **kw), objects=[ball],
                       environment=env, light_model=phong.LightModel(ambient=(0, 0, 0)))


def _analytic_reflections(camera: phong.Camera, n: int):
    """Per pixel centre: whether its ray meets the unit sphere, and the world-space
    reflection R = 2(N·V)N - V there (V towards the eye)."""
    from phong.scene.camera import look_at

    m = look_at(camera.eye, camera.target, camera.up)
    c = ((np.arange(n) + 0.5) / n * 2 - 1) * np.tan(np.radians(camera.fov_y / 2))
    d = -m[2, :3] + c[None, :, None] * m[0, :3] - c[:, None, None] * m[1, :3]
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    e = np.asarray(camera.eye, float)
    b = d @ e
    disc = b * b - (e @ e - 1.0)
    hit = disc > 0
    t = -b - np.sqrt(np.maximum(disc, 0))
    normal = e + t[..., None] * d
    v = -d
    r = 2 * (normal * v).sum(-1, keepdims=True) * normal - v
    return hit, r


def test_a_mirror_sphere_shows_each_face_where_the_reflection_formula_puts_it():
    scene = _mirror_scene(_six_colours())
    img = phong.render(scene, N, N, shading="phong", passes=["object_id"])
    hit, r = _analytic_reflections(scene.camera, N)
    a = np.abs(r)
    order = np.sort(a, axis=-1)
    clear = hit & (img.object_id == 0) & (order[..., 2] - order[..., 1] > 0.08)
    axis = a.argmax(-1)
    face = 2 * axis + (np.take_along_axis(r, axis[..., None], -1)[..., 0] < 0)
    expected = np.array([COLORS[k] for k in range(6)])[face]
    assert clear.sum() > 4000
    for k in range(6):
        if k != 4:  # +Z is behind the camera's view of the sphere (R never points at it)
            assert (face[clear] == k).sum() > 20, f"face {k} is seen in the mirror"
    np.testing.assert_allclose(img.rgb[clear], expected[clear], atol=1e-6)


def _sky(d: np.ndarray) -> np.ndarray:
    """A smooth sky: the colour of each direction is 0.5 + 0.4·d (and a band near y = 0)."""
    return np.clip(0.5 + 0.4 * d + 0.1 * np.cos(6 * d[..., 1:2]), 0, 1)


def _cube_of(fn, size=64) -> phong.Environment:
    from phong._kernels.texture import cube_face_coords  # noqa: F401  (conventions)

    s = (np.arange(size) + 0.5) / size * 2 - 1
    sc, tc = np.meshgrid(s, s)  # rows: t from 0 (the image's top row) down
    one = np.ones_like(sc)
    # GL 2.1 table 3.19 inverted: the direction of (face, sc, tc)
    dirs = [np.stack([one, -tc, -sc], -1), np.stack([-one, -tc, sc], -1),
            np.stack([sc, one, tc], -1), np.stack([sc, -one, -tc], -1),
            np.stack([sc, -tc, one], -1), np.stack([-sc, -tc, -one], -1)]
    faces = [fn(d / np.linalg.norm(d, axis=-1, keepdims=True)).astype(np.float32)
             for d in dirs]
    return phong.Environment.cube(*faces)


def _equirect_of(fn, width=256) -> phong.Environment:
    h = width // 2
    u = (np.arange(width) + 0.5) / width
    v = 1 - (np.arange(h) + 0.5) / h  # the image's top row is v = 1 (+Y)
    phi = u * 2 * np.pi
    theta = (1 - v) * np.pi
    uu, tt = np.meshgrid(phi, theta)
    d = np.stack([np.sin(tt) * np.sin(uu), np.cos(tt), -np.sin(tt) * np.cos(uu)], -1)
    return phong.Environment.equirect(fn(d).astype(np.float32))


def test_cube_and_latitude_longitude_forms_of_one_sky_render_the_same_mirror_sphere():
    cube = phong.render(_mirror_scene(_cube_of(_sky)), N, N, shading="phong",
                        passes=["object_id"])
    latlong = phong.render(_mirror_scene(_equirect_of(_sky)), N, N, shading="phong")
    hit, r = _analytic_reflections(_mirror_scene(None).camera, N)
    inside = cube.object_id == 0
    diff = np.abs(cube.rgb - latlong.rgb)[inside]
    assert diff.mean() < 0.004 and np.percentile(diff, 99) < 0.03
    # and both equal the sky along the analytic reflections, where the sphere is smooth
    r /= np.linalg.norm(r, axis=-1, keepdims=True)
    ok = hit & inside
    assert np.abs(cube.rgb[ok] - _sky(r[ok])).mean() < 0.005


def test_the_background_shows_the_environment_unless_told_otherwise():
    scene = _mirror_scene(_six_colours())
    img = phong.render(scene, 64, 64)
    np.testing.assert_allclose(img.rgb[0, 32], COLORS[5], atol=1e-6)  # looking down -Z
    plain = phong.render(scene, 64, 64, background=(0.1, 0.2, 0.3))
    np.testing.assert_allclose(plain.rgb[0, 32], (0.1, 0.2, 0.3), atol=1e-6)
    hidden = scene.replace(environment=phong.Environment(
        "cube", scene.environment.images, background=False))
    np.testing.assert_allclose(phong.render(hidden, 64, 64).rgb[0, 32], 0.0)


@pytest.mark.parametrize("shading", ["gouraud", "flat"])
def test_reflection_is_per_pixel_under_every_shading_model(shading):
    scene = _mirror_scene(_six_colours())
    a = phong.render(scene, 64, 64, shading="phong").rgb
    b = phong.render(scene, 64, 64, shading=shading).rgb
    np.testing.assert_array_equal(a, b)  # no lights: only the reflection, per pixel in each


def test_scene_files_read_environments_and_refuse_bad_cubes(tmp_path):
    for k in range(6):
        Image.fromarray(np.full((4, 4, 3), k * 40, np.uint8)).save(tmp_path / f"f{k}.png")
    Image.fromarray(np.zeros((4, 5, 3), np.uint8)).save(tmp_path / "wide.png")
    Image.fromarray(np.zeros((8, 8, 3), np.uint8)).save(tmp_path / "big.png")
    (tmp_path / "s.toml").write_text(
        '[environment]\ncube = ["f0.png", "f1.png", "f2.png", "f3.png", "f4.png", "f5.png"]\n'
        'background = false\n')
    scene = phong.load_scene(tmp_path / "s.toml")
    assert scene.environment.kind == "cube" and not scene.environment.background
    (tmp_path / "b.toml").write_text(
        '[environment]\ncube = ["f0.png", "f1.png", "f2.png", "f3.png", "f4.png", "big.png"]\n')
    with pytest.raises(InputError, match="differ in size"):
        phong.load_scene(tmp_path / "b.toml")
    (tmp_path / "w.toml").write_text(
        '[environment]\ncube = ["f0.png", "f1.png", "f2.png", "f3.png", "f4.png", "wide.png"]\n')
    with pytest.raises(InputError, match="square"):
        phong.load_scene(tmp_path / "w.toml")
    (tmp_path / "two.toml").write_text('[environment]\nequirect = "f0.png"\ncross = "f1.png"\n')
    with pytest.raises(InputError, match="exactly one"):
        phong.load_scene(tmp_path / "two.toml")
    (tmp_path / "m.toml").write_text('[environment]\nequirect = "nowhere.png"\n')
    with pytest.raises(InputError, match="nowhere.png"):
        phong.load_scene(tmp_path / "m.toml")
