"""Clipping and robustness through the whole pipeline: the eye inside or next to geometry."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import phong
from phong import Camera, Light, LightModel, Material, Mesh, Object, Scene
from phong.scene.shapes import plane, sphere

pytestmark = pytest.mark.nojit  # fast enough for CI's NUMBA_DISABLE_JIT=1 run

LIT = Material(ambient=(0, 0, 0), diffuse=(1, 1, 1))


def test_camera_inside_a_sphere_sees_its_inside_everywhere():
    scene = Scene(camera=Camera(eye=(0.0, 0.0, 0.0), target=(0.0, 0.0, -1.0), near=0.05),
                  lights=[Light(type="point", position=(0.0, 0.0, 0.0))],
                  light_model=LightModel(ambient=(0, 0, 0), two_side=True),
                  objects=[Object(sphere(radius=2.0, slices=64, stacks=32), LIT)])
    img = phong.render(scene, 64, 48, shading="phong")
    assert (img.depth < 1.0).all()  # every pixel sees the inner wall
    # two-sided: the inner (back) faces are lit by the light at the eye, N·L = 1 at 1/(d=2)^0
    assert np.allclose(img.rgb, 1.0, atol=0.01)
    with pytest.warns(phong.errors.PhongWarning, match="culled back faces"):
        culled = phong.render(scene, 64, 48, shading="phong", cull=True)
    assert (culled.depth == 1.0).all()  # from inside, every face is a back face


def test_floor_through_the_near_plane_and_behind_the_eye():
    # a huge floor that extends behind the camera: only what is in front is drawn
    scene = Scene(camera=Camera(eye=(0.0, 0.5, 0.0), target=(0.0, 0.5, -1.0), near=0.1),
                  lights=[Light(direction=(0.0, 1.0, 0.0))],
                  light_model=LightModel(ambient=(0, 0, 0)),
                  objects=[Object(plane(size=1000.0, divisions=1), LIT)])
    img = phong.render(scene, 80, 60, shading="gouraud")
    covered = img.depth < 1.0
    assert covered[-1].all() and not covered[0].any()  # bottom half floor, top half sky
    assert covered[31:].all() and not covered[:29].any()  # horizon at the middle row
    assert np.allclose(img.rgb[covered], 1.0, atol=1e-5)
    # depth grows towards the horizon
    col = img.depth[31:, 40]
    assert (np.diff(col) <= 0).all()


def test_degenerate_and_non_finite_free_meshes_render():
    p = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0], [1e-9, 1, 0]], dtype=np.float32)
    f = np.array([[0, 1, 2], [0, 0, 3], [0, 1, 3], [3, 4, 3]], dtype=np.int32)
    n = np.tile(np.float32([0, 0, 1]), (5, 1))
    scene = Scene(camera=Camera(eye=(0.5, 0.5, 3.0), target=(0.5, 0.5, 0.0)),
                  lights=[Light()], objects=[Object(Mesh(p, f, n), LIT)])
    for shading in phong.SHADING_MODELS:
        img = phong.render(scene, 40, 40, shading=shading)
        assert np.isfinite(img.rgb).all()
        assert (img.depth < 1.0).sum() > 50  # the one good triangle


def test_empty_scene_is_background_and_says_so():
    with pytest.warns(phong.errors.PhongWarning, match="no objects: the image is the background"):
        img = phong.render(Scene(), 16, 8, background=(0.1, 0.2, 0.3))
    assert np.allclose(img.rgb, (0.1, 0.2, 0.3)) and (img.depth == 1.0).all()
    faceless = Object(Mesh(np.zeros((3, 3)), np.zeros((0, 3), np.int32)))
    with pytest.warns(phong.errors.PhongWarning, match="no triangles"):
        phong.render(Scene(objects=[faceless]), 16, 8)


@pytest.mark.parametrize("near,drawn", [(1e-5, True), (1e-7, False), (1e-8, False)])
def test_a_near_plane_float32_depth_cannot_resolve_is_named(near, drawn):
    """1 - depth ~ near / z: with near = 1e-7 a sphere 5 away rounds to the far plane and
    is dropped by the depth test; the warning says so and what near would do."""
    scene = Scene(camera=Camera(near=near, far=100.0), lights=[Light()],
                  objects=[Object(sphere(), LIT)])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        img = phong.render(scene, 32, 32)
    said = [str(w.message) for w in caught if issubclass(w.category, phong.errors.PhongWarning)]
    assert ((img.depth < 1.0).any()) == drawn
    assert bool(said) != drawn
    if said:
        assert f"near = {near:g} is too small" in said[0] and "set near >= 6e-06" in said[0]


@pytest.mark.parametrize("scale,transform", [(1e30, 1e20), (1e38, 10.0)])
def test_positions_that_overflow_float32_in_view_space_are_refused(scale, transform):
    m = sphere()
    big = Mesh(m.positions.astype(np.float64) * scale, m.faces)
    scene = Scene(lights=[Light()], objects=[Object(big, LIT, name="huge",
                                                    transform=np.diag([transform] * 3 + [1.0]))])
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # and no NumPy warning on the way
        with pytest.raises(phong.InputError, match="'huge': its positions in view space "
                                                   "overflow float32"):
            phong.render(scene, 16, 16)


def test_non_square_and_odd_sizes_cross_tile_borders():
    scene = Scene(camera=Camera(eye=(0, 0, 4)), lights=[Light()],
                  objects=[Object(sphere(), LIT)])
    for w, h in ((1, 1), (63, 65), (130, 7), (257, 129)):
        for samples in (1, 4, 16):
            with warnings.catch_warnings():  # at 1x1 with 4 samples, the sphere (0.3 pixel
                warnings.simplefilter("ignore")  # across) covers no sample: a warning says so
                img = phong.render(scene, w, h, samples=samples)
            assert img.rgb.shape == (h, w, 3) and img.depth.shape == (h, w)
            assert np.isfinite(img.rgb).all()


def test_a_scene_with_nothing_in_view_says_so():
    behind = Scene(camera=Camera(eye=(0.0, 0.0, -5.0), target=(0.0, 0.0, -10.0)),
                   lights=[Light()], objects=[Object(sphere(), LIT)])
    with pytest.warns(phong.errors.PhongWarning, match="triangles covers a pixel"):
        img = phong.render(behind, 16, 16)
    assert (img.depth == 1.0).all()
    front = Scene(lights=[Light()], objects=[Object(sphere(), LIT)])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        phong.render(front, 16, 16)  # something in view: no warning
