"""The Whitted ray tracer (`method = "trace"`) against geometry, optics and the rasterizer."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest

import phong
from phong._kernels import trace as k
from phong.errors import InputError
from phong.lighting.layout import model_row
from phong.scene import shapes
from phong.trace.embree import EmbreeIntersector
from phong.trace.whitted import trace
from tests.reference.intersect import BruteIntersector

ROOT = Path(__file__).resolve().parents[1]

BLACK = phong.LightModel(ambient=(0.0, 0.0, 0.0))
MATTE = phong.Material(diffuse=(0.8, 0.5, 0.3), specular=(0.5, 0.5, 0.5), shininess=30)
EMIT = phong.Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), emission=(1.0, 1.0, 1.0))
GLASS = phong.Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), transmissive=(1.0, 1.0, 1.0),
                       ior=1.5)


def _interior(mask: np.ndarray, r: int = 2) -> np.ndarray:
    """Pixels whose (2r + 1)² neighbourhood is all inside `mask`."""
    out = mask.copy()
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            out &= np.roll(np.roll(mask, dy, 0), dx, 1)
    out[:r], out[-r:], out[:, :r], out[:, -r:] = False, False, False, False
    return out


def test_without_global_terms_trace_renders_as_phong_shading():
    """One convex object (no shadows to cast), no kr or kt: every hit is lit by the
    rasterizer's equation at the same point, normal and viewer, so the images agree on
    interior pixels within 2/255 (the difference: the tracer's exact barycentrics against the
    raster's float32 interpolation); local and infinite viewer, Blinn and Phong specular, two
    lights (a spot)."""
    lights = [phong.Light(type="point", position=(2.0, 3.0, 4.0)),
              phong.Light(type="spot", position=(-2.0, 1.0, 3.0), spot_direction=(0.6, -0.2, -1.0),
                          spot_cutoff=30.0, spot_exponent=4.0, diffuse=(0.4, 0.6, 0.9))]
    obj = phong.Object(shapes.sphere(1.0, 96, 48), MATTE,
                       transform=phong.transform_matrix(rotate=(20.0, 30.0, 0.0)))
    for local in (False, True):
        for form in ("blinn", "phong"):
            scene = phong.Scene(camera=phong.Camera(eye=(0.3, 0.5, 4.0)), lights=lights,
                                objects=[obj], light_model=phong.LightModel(local_viewer=local))
            a = phong.render(scene, 160, 120, shading="phong", specular=form)
            b = phong.render(scene, 160, 120, specular=form, method="trace")
            inside = _interior(a.depth < 1.0) & _interior(b.depth < 1.0)
            assert inside.sum() > 2500
            assert np.abs(a.rgb - b.rgb)[inside].max() <= 2.0 / 255.0
            assert (b.depth < 1.0).sum() == pytest.approx((a.depth < 1.0).sum(), rel=0.02)


def test_a_mirror_plane_shows_the_mirror_image_of_the_scene():
    """A perfect mirror floor (kr = 1, no local light of its own) shows, pixel for pixel,
    what a camera sees of the scene reflected in the floor's plane (object and light
    mirrored, no floor): the reflected rays are the mirrored scene's camera rays."""
    light = phong.Light(type="point", position=(1.5, 3.0, 2.0))
    mirror = phong.Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), reflective=(1.0, 1.0, 1.0))
    ball = phong.Object(shapes.sphere(0.6, 64, 32), MATTE,
                        transform=phong.transform_matrix(translate=(0.0, 0.8, 0.0)))
    floor = phong.Object(shapes.plane(20.0), mirror)
    cam = phong.Camera(eye=(0.0, 1.2, 4.0), target=(0.0, 0.0, 0.0))
    model = phong.LightModel(ambient=(0.0, 0.0, 0.0), local_viewer=True)  # v = -D on both
    scene = phong.Scene(camera=cam, lights=[light], objects=[ball, floor], light_model=model)
    flip = np.diag([1.0, -1.0, 1.0, 1.0])
    twin = phong.Scene(camera=cam, objects=[ball.replace(transform=flip @ ball.transform)],
                       lights=[light.replace(position=(1.5, -3.0, 2.0))], light_model=model)
    a = phong.render(scene, 160, 120, method="trace", shadows=False)
    b = phong.render(twin, 160, 120, method="trace", shadows=False)
    h = a.rgb.shape[0]
    below = np.zeros(a.depth.shape, bool)
    below[h // 2 + 2:] = True  # the floor, below the horizon (the camera looks down)
    seen = _interior(b.depth < 1.0) & below
    assert seen.sum() > 300
    assert np.abs(a.rgb - b.rgb)[seen].max() <= 2.0 / 255.0


def _ortho(eye, target, height=4.0, up=(0.0, 1.0, 0.0)):
    return phong.Camera(eye=eye, target=target, projection="ortho", height=height, near=0.1,
                        far=50.0, up=up)


def _centroid(img: phong.Image) -> np.ndarray:
    w = img.rgb[..., 0]
    ys, xs = np.mgrid[0:w.shape[0], 0:w.shape[1]]
    return np.array([(xs * w).sum(), (ys * w).sum()]) / w.sum()


@pytest.mark.parametrize("angle", [20.0, 45.0])
def test_a_glass_slab_shifts_what_is_behind_it_as_snells_law_says(angle):
    """An orthographic camera at angle θ1 to a glass slab (thickness d, n = 1.5) over a
    glowing square: the square's image moves by d·sin(θ1 - θ2)/cos θ2, sin θ2 = sin θ1/n,
    perpendicular to the rays (the classic lateral displacement)."""
    d, n = 0.5, 1.5
    patch = phong.Object(shapes.plane(0.4), EMIT)
    slab = phong.Object(shapes.cube(1.0), GLASS, transform=phong.transform_matrix(
        translate=(0.0, 0.3 + d / 2, 0.0), scale=(6.0, d, 6.0)))
    t1 = math.radians(angle)
    eye = (0.0, 10.0 * math.cos(t1), 10.0 * math.sin(t1))
    cam = _ortho(eye, (0.0, 0.0, 0.0), height=2.0)
    w = 200
    plain = phong.render(phong.Scene(camera=cam, objects=[patch], light_model=BLACK), w, w,
                         method="trace")
    seen = phong.render(phong.Scene(camera=cam, objects=[patch, slab], light_model=BLACK), w, w,
                        method="trace")
    t2 = math.asin(math.sin(t1) / n)
    expect = d * math.sin(t1 - t2) / math.cos(t2)  # world units, perpendicular to the rays
    shift = (_centroid(seen) - _centroid(plain)) * (2.0 / w)  # pixels -> world units
    assert abs(shift[0]) < 0.01
    assert abs(shift[1]) == pytest.approx(expect, abs=0.01)
    # the image is shifted, not dimmed: kt = 1 and no Fresnel
    assert seen.rgb[..., 0].sum() == pytest.approx(plain.rgb[..., 0].sum(), rel=0.06)


def _shade_one(rec, d, mats, opt, mode):
    """shade_hits on one hit record rec (1, REC_SIZE) of a ray along d (1, 3) with material
    rows mats and optics rows opt: [color, child origins, directions, weights, media, cones,
    ok]."""
    out = [np.empty((1, 3), np.float32), np.empty((2, 3), np.float32),
           np.empty((2, 3), np.float32), np.empty((2, 3), np.float32), np.empty(2, np.int32),
           np.empty((2, 2), np.float32), np.empty(2, np.uint8)]
    zero1 = np.zeros(1, np.float32)
    k.shade_hits(rec, np.zeros(1, np.int32), np.ones(1, np.float32), zero1, zero1, d,
                 np.ones((1, 3), np.float32), np.full(1, k.AIR, np.int32),
                 np.zeros((1, 2), np.float32), np.ones((1, 1), np.float32), mats, opt,
                 np.zeros((0, 22), np.float32), model_row((0, 0, 0), False, False),
                 np.zeros(1, np.int32),
                 np.zeros(1, np.int32), None, np.zeros((1, 3), np.float32), False,
                 mode, np.float32(1.0 / 512), np.full(1, 1e-4, np.float32), False,
                 np.zeros(3, np.float32), *out)
    return out


def _one_hit(entering: bool, cos_i: float, ior: float, kr=0.0, kt=1.0, mode=k.FRESNEL_NONE):
    """shade_hits on one hit of a surface with normal +z, the ray coming in at cos_i."""
    s = math.sqrt(1.0 - cos_i * cos_i)
    d = np.array([[s, 0.0, -cos_i]], np.float32)
    rec = np.zeros((1, k.REC_SIZE), np.float32)
    rec[0, k.REC_N + 2] = rec[0, k.REC_NG + 2] = rec[0, k.REC_NS + 2] = 1.0
    rec[0, k.REC_ENTER] = 1.0 if entering else 0.0
    mats = phong.lighting.layout.pack_materials([phong.Material()])
    opt = np.array([[kr, kr, kr, kt, kt, kt, ior, 0.0, 0.0, 0.0, 0.0]], np.float32)
    out = _shade_one(rec, d, mats, opt, mode)
    _, _, child_dir, child_weight, _, _, ok = out
    return child_dir, child_weight, ok


@pytest.mark.nojit
def test_refraction_follows_snell_and_total_internal_reflection_sends_all_back():
    """Leaving glass (n = 1.5) just inside the critical angle (41.8°) the ray bends by
    n1 sin θ1 = n2 sin θ2; just beyond it nothing is transmitted and the reflected ray
    carries all of kt."""
    critical = math.asin(1.0 / 1.5)
    cos_in = math.cos(critical - 0.02)
    dirs, weights, ok = _one_hit(False, cos_in, 1.5)
    assert ok[1] == 1
    sin_t = math.hypot(dirs[1, 0], dirs[1, 1])
    assert sin_t == pytest.approx(1.5 * math.sin(critical - 0.02), abs=1e-5)
    assert dirs[1, 2] < 0.0  # onward, through the surface
    dirs, weights, ok = _one_hit(False, math.cos(critical + 0.02), 1.5)
    assert ok[1] == 0 and ok[0] == 1
    np.testing.assert_allclose(weights[0], 1.0)
    assert dirs[0, 2] > 0.0  # back into the glass
    # entering, at 60°: sin θ2 = sin 60° / 1.5
    dirs, _, ok = _one_hit(True, 0.5, 1.5)
    assert math.hypot(dirs[1, 0], dirs[1, 1]) == pytest.approx(math.sin(math.radians(60)) / 1.5,
                                                               abs=1e-5)


@pytest.mark.nojit
def test_fresnel_reflectance_at_normal_incidence_and_grazing():
    for mode in (k.FRESNEL_EXACT, k.FRESNEL_SCHLICK):
        assert k.fresnel(1.0, 1.0 / 1.5, mode) == pytest.approx(0.04, abs=1e-9)
        assert k.fresnel(1.0, 1.5, mode) == pytest.approx(0.04, abs=1e-9)
        assert k.fresnel(1e-6, 1.0 / 1.5, mode) == pytest.approx(1.0, abs=1e-4)
        values = [k.fresnel(math.cos(math.radians(a)), 1.0 / 1.5, mode) for a in range(0, 90, 5)]
        assert all(b >= a - 1e-12 for a, b in zip(values, values[1:], strict=False))
    assert k.fresnel(0.5, 1.5, k.FRESNEL_EXACT) == 1.0  # beyond the critical angle
    # exact against the s and p formulas at 45°, n = 1.5 (Hecht): Rs = 0.0920, Rp = 0.0085
    assert k.fresnel(math.cos(math.radians(45)), 1 / 1.5, k.FRESNEL_EXACT) == pytest.approx(
        (0.0920 + 0.0085) / 2, abs=2e-4)
    # with Fresnel on, a glass's weights split F and 1 - F
    _, weights, _ = _one_hit(True, 1.0 - 1e-7, 1.5, mode=k.FRESNEL_EXACT)
    np.testing.assert_allclose(weights[:, 0], [0.04, 0.96], atol=1e-4)


def test_no_acne_far_from_the_origin():
    """A sphere 1000 units from the eye, lit from the camera's side: shadow rays from its
    lit side never hit its own triangles (the image equals the unshadowed one), and a mirror
    plane there reflects only the background."""
    far = phong.transform_matrix(translate=(0.0, 0.0, -1000.0), scale=(50.0, 50.0, 50.0))
    scene = phong.Scene(camera=phong.Camera(eye=(0, 0, 0), target=(0, 0, -1), near=1.0,
                                            far=5000.0, fov_y=8.0),
                        lights=[phong.Light(type="point", position=(30.0, 40.0, 0.0))],
                        objects=[phong.Object(shapes.sphere(1.0, 64, 32), MATTE,
                                              transform=far)])
    a = phong.render(scene, 120, 120, method="trace")
    b = phong.render(scene, 120, 120, method="trace", shadows=False)
    assert (a.depth < 1.0).sum() > 3000
    np.testing.assert_array_equal(a.rgb, b.rgb)
    mirror = phong.Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), reflective=(1.0, 1.0, 1.0))
    plane = phong.Object(shapes.plane(2.0), mirror, transform=phong.transform_matrix(
        translate=(3.0, -2.0, -1000.0), rotate=(60.0, 0.0, 0.0), scale=(100.0, 1.0, 100.0)))
    img = phong.render(phong.Scene(camera=scene.camera, objects=[plane], light_model=BLACK),
                       120, 120, background=(0.25, 0.5, 0.75), method="trace")
    hit = img.depth < 1.0
    assert hit.sum() > 3000
    np.testing.assert_allclose(img.rgb[hit], np.broadcast_to((0.25, 0.5, 0.75), (hit.sum(), 3)),
                               atol=1e-6)


def _facing_mirrors(kr: float, depth: int):
    mirror = phong.Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), reflective=(kr, kr, kr))
    walls = [phong.Object(shapes.plane(4.0), mirror, transform=phong.transform_matrix(
        translate=(x, 0.0, 0.0), rotate=(0.0, 0.0, r))) for x, r in ((-1.0, -90.0), (1.0, 90.0))]
    scene = phong.Scene(camera=phong.Camera(eye=(0.0, 0.0, 0.0), target=(1.0, 0.0, 0.0),
                                            fov_y=10.0), objects=walls, light_model=BLACK,
                        trace=phong.TraceSettings(max_depth=depth))
    return scene


@pytest.mark.nojit
def test_recursion_stops_at_the_depth_and_at_the_cutoff():
    """Between two facing mirrors every ray bounces forever: it stops after max_depth
    bounces, or once its weight kr^n is below 1/512 (kr = 0.5: after 9)."""
    scene = _facing_mirrors(1.0, 7)
    _, _, _, stats = trace(scene, 16, 16, 1, "blinn", np.zeros(3, np.float32), False, False,
                           None)
    assert stats["secondary"] == 7 * 256
    scene = _facing_mirrors(0.5, 64)
    _, _, _, stats = trace(scene, 16, 16, 1, "blinn", np.zeros(3, np.float32), False, False,
                           None)
    assert stats["secondary"] == 9 * 256  # 0.5^9 = 1/512 is kept, 0.5^10 is not


def test_the_slow_twin_agrees_with_embree():
    """Random rays at small meshes: the same faces and distances from Embree and from the
    NumPy Möller-Trumbore twin (rays within 1e-4 of an edge, where either may win, aside)."""
    rng = np.random.default_rng(3)
    for mesh in (shapes.sphere(1.0, 12, 6), shapes.torus(1.0, 0.3, (12, 8)), shapes.cube(1.5)):
        pos, faces = mesh.positions.astype(np.float32), mesh.faces.astype(np.int32)
        n = 3000
        org = rng.uniform(-3, 3, (n, 3)).astype(np.float32)
        aim = rng.uniform(-1, 1, (n, 3))
        d = aim - org
        d = (d / np.linalg.norm(d, axis=1)[:, None]).astype(np.float32)
        tmax = rng.uniform(0.5, 8.0, n).astype(np.float32)
        a = EmbreeIntersector(pos, faces).hit(org, d, tmax)
        b = BruteIntersector(pos, faces).hit(org, d, tmax)
        edge = np.minimum.reduce([b.u, b.v, 1 - b.u - b.v]) < 1e-4
        same = ~edge | (b.face < 0)
        assert (a.face >= 0).sum() > 300
        np.testing.assert_array_equal(a.face[same], b.face[same])
        both = (a.face >= 0) & same
        np.testing.assert_allclose(a.t[both], b.t[both], rtol=1e-4, atol=1e-5)
        occ = EmbreeIntersector(pos, faces).occluded(org, d, tmax)
        np.testing.assert_array_equal(occ[same], (b.face >= 0)[same])


def test_a_render_through_the_twin_equals_embrees():
    scene = phong.Scene(camera=phong.Camera(eye=(0.0, 1.0, 4.0)),
                        lights=[phong.Light(type="point", position=(2.0, 3.0, 2.0))],
                        objects=[phong.Object(shapes.sphere(0.8, 16, 8), GLASS),
                                 phong.Object(shapes.plane(4.0), MATTE,
                                              transform=phong.transform_matrix(
                                                  translate=(0.0, -0.8, 0.0)))])
    from phong.raster.vertex import vertex_stage
    geo = vertex_stage(scene, scene.camera.view_from_world(),
                       scene.camera.clip_from_view(1.0))
    twin = BruteIntersector(geo.vertices.view_pos, geo.faces)
    args = (scene, 48, 48, 1, "blinn", np.zeros(3, np.float32), False, False, None)
    a = trace(*args)[0]
    b = trace(*args, intersector=twin)[0]
    close = np.abs(a - b).max(axis=2) <= 1e-4
    assert close.mean() > 0.98  # rays at an edge between two triangles may differ


def test_a_glass_sphere_turns_what_is_behind_it_upside_down():
    """A glass ball (n = 1.5, focal length 1.5 r from its centre) in front of a wall, red
    above and blue below, far behind it: the ball's middle shows blue above its centre and
    red below it."""
    red = phong.Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), emission=(1.0, 0.0, 0.0))
    blue = red.replace(emission=(0.0, 0.0, 1.0))
    walls = [phong.Object(shapes.plane((40.0, 20.0)), mat, transform=phong.transform_matrix(
        translate=(0.0, y, -20.0), rotate=(90.0, 0.0, 0.0))) for mat, y in ((red, 10.0),
                                                                            (blue, -10.0))]
    ball = phong.Object(shapes.sphere(1.0, 96, 48), GLASS)
    scene = phong.Scene(camera=phong.Camera(eye=(0.0, 0.0, 8.0), fov_y=20.0), light_model=BLACK,
                        objects=[*walls, ball])
    img = phong.render(scene, 101, 101, method="trace")
    plain = phong.render(scene.replace(objects=walls), 101, 101, method="trace")
    assert plain.rgb[40, 50, 0] > 0.9 and plain.rgb[60, 50, 2] > 0.9  # red above, blue below
    assert img.rgb[40, 50, 2] > 0.9 and img.rgb[40, 50, 0] < 0.1  # inverted
    assert img.rgb[60, 50, 0] > 0.9 and img.rgb[60, 50, 2] < 0.1


@pytest.mark.nojit
def test_transmissive_occluders_let_light_through():
    """A floor under a glass pane (kt·C_t = 0.5) lit straight down, seen from above through
    the pane: the floor there is in the pane's shadow, which lets half the light through,
    and is seen through the pane at half again: 0.25 of the lit floor (0.5 with shadows
    off); beside the pane the floor is lit as without shadows."""
    light = phong.Light(type="directional", direction=(0.0, 1.0, 0.0))
    floor = phong.Object(shapes.plane(6.0), phong.Material(ambient=(0, 0, 0)))
    pane = phong.Object(shapes.plane(1.0), GLASS.replace(transmissive=(0.5, 0.5, 0.5)),
                        transform=phong.transform_matrix(translate=(0.0, 1.0, 0.0)))
    cam = phong.Camera(eye=(0.0, 8.0, 0.01), target=(0.0, 0.0, 0.0), fov_y=20.0)
    scene = phong.Scene(camera=cam, lights=[light], objects=[floor, pane], light_model=BLACK)
    lit = 0.8  # the default diffuse, n·L = 1
    img = phong.render(scene, 64, 64, method="trace").rgb
    off = phong.render(scene, 64, 64, method="trace", shadows=False).rgb
    assert img[2, 2, 0] == pytest.approx(lit, abs=1e-5) and off[2, 2, 0] == img[2, 2, 0]
    assert img[32, 32, 0] == pytest.approx(0.25 * lit, abs=1e-5)
    assert off[32, 32, 0] == pytest.approx(0.5 * lit, abs=1e-5)
    opaque = phong.render(scene.replace(objects=[floor, pane.replace(
        material=GLASS.replace(transmissive=(0.0, 0.0, 0.0), reflective=(0.0, 0.0, 0.0)))]),
        64, 64, method="trace").rgb
    assert opaque[32, 32, 0] == 0.0


@pytest.mark.parametrize("angle", [0.0, 40.0])
def test_beer_lambert_absorption_inside_a_medium(angle):
    """A glowing patch seen through a glass slab (thickness d, n = 1.5, kt = 1) whose medium
    absorbs sigma_a = (ln 2, 0, 2 ln 2) per unit: the light crosses d / cos θ2 of it
    (sin θ2 = sin θ1 / n), so the patch is seen at exp(-sigma_a·d / cos θ2) of its emission;
    nothing is absorbed outside the slab."""
    d, n = 1.0, 1.5
    sigma = (math.log(2.0), 0.0, 2.0 * math.log(2.0))
    patch = phong.Object(shapes.plane(3.0), EMIT)
    slab = phong.Object(shapes.cube(1.0), GLASS.replace(absorption=sigma),
                        transform=phong.transform_matrix(translate=(0.0, 0.3 + d / 2, 0.0),
                                                         scale=(8.0, d, 8.0)))
    t1 = math.radians(angle)
    cam = _ortho((0.0, 10.0 * math.cos(t1), 10.0 * math.sin(t1)), (0.0, 0.0, 0.0), height=1.0,
                 up=(0.0, 0.0, -1.0))
    img = phong.render(phong.Scene(camera=cam, objects=[patch, slab], light_model=BLACK), 32, 32,
                       method="trace").rgb
    path = d / math.cos(math.asin(math.sin(t1) / n))
    expect = np.exp(-np.array(sigma) * path)
    assert np.abs(img[12:20, 12:20] - expect).max() < 2e-4
    clear = phong.render(phong.Scene(camera=cam, objects=[patch, slab.replace(material=GLASS)],
                                     light_model=BLACK), 32, 32, method="trace").rgb
    assert np.abs(clear[12:20, 12:20] - 1.0).max() < 2e-4


def test_shadow_rays_are_absorbed_across_a_medium():
    """A floor lit straight down through a clear, absorbing cube (sigma_a = ln(2)/2 in every
    channel, side 1, kt = 1) and seen straight down through it: the shadow ray crosses one
    unit of the medium (S = 2^-1/2) and the camera ray another, 0.5 of the lit floor in all;
    2^-1/2 without shadows."""
    s = 0.5 * math.log(2.0)
    light = phong.Light(type="directional", direction=(0.0, 1.0, 0.0))
    floor = phong.Object(shapes.plane(6.0), phong.Material(ambient=(0, 0, 0)))
    cube = phong.Object(shapes.cube(1.0), GLASS.replace(ior=1.0, absorption=(s, s, s)),
                        transform=phong.transform_matrix(translate=(0.0, 1.5, 0.0)))
    cam = _ortho((0.0, 8.0, 0.0), (0.0, 0.0, 0.0), height=4.0, up=(0.0, 0.0, -1.0))
    scene = phong.Scene(camera=cam, lights=[light], objects=[floor, cube], light_model=BLACK)
    lit = 0.8
    img = phong.render(scene, 64, 64, method="trace").rgb
    off = phong.render(scene, 64, 64, method="trace", shadows=False).rgb
    assert img[32, 32, 0] == pytest.approx(0.5 * lit, rel=1e-3)
    assert off[32, 32, 0] == pytest.approx(lit / math.sqrt(2.0), rel=1e-3)
    assert img[2, 2, 0] == pytest.approx(lit, rel=1e-5)


def _checker(n: int = 64, cells: int = 8) -> phong.texture.Texture:
    i = (np.arange(n) * cells // n)
    on = (i[:, None] + i[None, :]) % 2 == 0
    img = np.where(on[..., None], [0.9, 0.2, 0.1], [0.1, 0.3, 0.9]).astype(np.float32)
    return phong.texture.Texture(img, "checker")


def test_textured_surfaces_trace_as_the_rasterizer_textures_them():
    """Spot (its glTF's texture, trilinear) and a receding checkered floor (minified, the
    level of detail from the ray cones): traced at one sample per pixel, without shadows,
    the images agree with Phong shading's on interior pixels (mean < 0.5/255, 99% within
    3/255: the mip levels of a ray cone and of GL's pixel derivatives differ a little at
    steep angles)."""
    spot = phong.load_scene(ROOT / "examples" / "spot_cow.toml")
    floor = phong.Object(shapes.plane(40.0), phong.Material(texture=_checker(256, 32),
                                                             specular=(0.3, 0.3, 0.3),
                                                             shininess=20.0))
    lights = [phong.Light(type="directional", direction=(0.3, 1.0, 0.5))]
    far = phong.Scene(camera=phong.Camera(eye=(0.0, 1.5, 6.0), target=(0.0, 0.0, -6.0)),
                      lights=lights, objects=[floor])
    for scene in (spot, far):
        a = phong.render(scene, 240, 180, shading="phong", samples=1, shadows=False)
        b = phong.render(scene, 240, 180, method="trace", samples=1, shadows=False)
        inside = _interior(a.depth < 1.0) & _interior(b.depth < 1.0)
        assert inside.sum() > 8000
        d = np.abs(a.rgb - b.rgb)[inside]
        assert d.mean() < 0.5 / 255.0
        assert np.percentile(d, 99) < 3.0 / 255.0


def test_a_texture_shows_in_a_mirror_as_it_does_directly():
    """A textured ball over a mirror floor: the reflection equals the directly traced image
    of the mirrored scene (the reflected ray cone goes on from the mirror with the camera's
    spread, so the same mip levels are read): 99% of the pixels within 1/255."""
    light = phong.Light(type="point", position=(1.5, 3.0, 2.0))
    mirror = phong.Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), reflective=(1.0, 1.0, 1.0))
    ball = phong.Object(shapes.sphere(0.6, 64, 32), MATTE.replace(texture=_checker()),
                        transform=phong.transform_matrix(translate=(0.0, 0.8, 0.0)))
    cam = phong.Camera(eye=(0.0, 1.2, 4.0), target=(0.0, 0.0, 0.0))
    model = phong.LightModel(ambient=(0.0, 0.0, 0.0), local_viewer=True)
    scene = phong.Scene(camera=cam, lights=[light], light_model=model,
                        objects=[ball, phong.Object(shapes.plane(20.0), mirror)])
    flip = np.diag([1.0, -1.0, 1.0, 1.0])
    twin = phong.Scene(camera=cam, objects=[ball.replace(transform=flip @ ball.transform)],
                       lights=[light.replace(position=(1.5, -3.0, 2.0))], light_model=model)
    a = phong.render(scene, 160, 120, method="trace", shadows=False, samples=1)
    b = phong.render(twin, 160, 120, method="trace", shadows=False, samples=1)
    below = _interior(b.depth < 1.0) & (np.arange(120)[:, None] > 70)
    assert below.sum() > 400
    d = np.abs(a.rgb - b.rgb)[below]  # the checker's edges magnify float32 rounding
    assert np.percentile(d, 99) < 1.0 / 255.0 and d.max() < 4.0 / 255.0


def test_alpha_maps_cut_out_samples_for_every_ray():
    """A pane whose alpha map cuts out its left half, over a lit floor, lit and seen from
    straight above: through the cut-out half the floor shows, lit (the shadow rays pass
    too); under the solid half the floor is hidden and its shadow is full."""
    alpha = np.zeros((8, 8), np.float32)
    alpha[:, 4:] = 1.0  # u >= 1/2 solid (x > 0)
    pane = phong.Object(shapes.plane(2.0), phong.Material(
        ambient=(0, 0, 0), diffuse=(0.2, 0.9, 0.2), alpha_map=phong.texture.Texture(alpha),
        texture_filter="nearest"), transform=phong.transform_matrix(translate=(0.0, 1.0, 0.0)))
    floor = phong.Object(shapes.plane(6.0), phong.Material(ambient=(0, 0, 0)))
    light = phong.Light(type="directional", direction=(0.0, 1.0, 0.0))
    cam = _ortho((0.0, 8.0, 0.0), (0.0, 0.0, 0.0), height=4.0, up=(0.0, 0.0, -1.0))
    scene = phong.Scene(camera=cam, lights=[light], objects=[floor, pane], light_model=BLACK)
    img = phong.render(scene, 64, 64, method="trace", samples=1).rgb
    raster = phong.render(scene, 64, 64, shading="phong", samples=1, shadows=False).rgb
    assert img[32, 24] == pytest.approx([0.8, 0.8, 0.8], abs=1e-5)  # the floor, lit
    assert img[32, 40] == pytest.approx([0.2, 0.9, 0.2], abs=1e-5)  # the pane
    assert img[4, 4] == pytest.approx([0.8, 0.8, 0.8], abs=1e-5)
    assert np.abs(img[16:48, 18:30] - raster[16:48, 18:30]).max() < 1e-5
    # seen from the side, the floor under the solid half is in the pane's shadow
    side = scene.replace(camera=phong.Camera(eye=(3.0, 0.4, 0.0), target=(0.0, 0.0, 0.0),
                                             fov_y=60.0))
    under = phong.render(side, 96, 64, method="trace", samples=1)
    lit = phong.render(side, 96, 64, method="trace", samples=1, shadows=False)
    dark = (lit.rgb[..., 0] - under.rgb[..., 0]) > 0.5
    assert dark.any() and not (dark & (lit.depth == 1.0)).any()


@pytest.mark.parametrize("shape", ["rectangle", "sphere"])
def test_area_lights_cast_soft_shadows(shape):
    """A light of half-width 1/2 at height 4 over a floor, an opaque half-plane (x < 0) at
    height 2: by similar triangles the penumbra spans x in [-1/2, 1/2], the floor is dark
    beyond it and lit as without shadows before it, and S rises monotonically across it,
    through 1/2 at x = 0; for the square light S = x + 1/2 exactly as the visible strip
    grows (16 stratified samples: within 1/16)."""
    keys = (dict(area_u=(1.0, 0.0, 0.0), area_v=(0.0, 0.0, 1.0)) if shape == "rectangle"
            else dict(area_radius=0.5))
    light = phong.Light(type="point", position=(0.0, 4.0, 0.0), area=shape, area_samples=64,
                        **keys)
    floor = phong.Object(shapes.plane(8.0), phong.Material(ambient=(0, 0, 0)))
    wall = phong.Object(shapes.plane(20.0), EMIT, transform=phong.transform_matrix(
        translate=(-10.0, 2.0, 0.0)))
    w = 160  # x in [-2, 2] across the image (the view's height is 8 of its 160 pixels)
    cam = _ortho((0.0, 1.0, 0.0), (0.0, 0.0, 0.0), height=4.0 * 8 / w, up=(0.0, 0.0, -1.0))
    scene = phong.Scene(camera=cam, lights=[light], objects=[floor, wall], light_model=BLACK)
    img = phong.render(scene, w, 8, method="trace", samples=1)
    off = phong.render(scene, w, 8, method="trace", samples=1, shadows=False)
    s = img.rgb[4, :, 0] / off.rgb[4, :, 0]
    x = (np.arange(w) + 0.5) / w * 4.0 - 2.0
    assert np.all(s[x < -0.55] == 0.0) and np.all(s[x > 0.55] == pytest.approx(1.0, abs=1e-6))
    pen = (x > -0.45) & (x < 0.45)
    assert np.all(np.diff(s[pen]) >= -1.0 / 64) and 0.0 < s[pen].min() and s[pen].max() < 1.0
    assert np.interp(0.0, x, s) == pytest.approx(0.5, abs=0.06)
    if shape == "rectangle":
        assert np.abs(s[pen] - (x[pen] + 0.5)).max() <= 1.0 / 16
    # a point light (the same light without its area) gives the hard shadow
    hard = phong.render(scene.replace(lights=[phong.Light(type="point", position=(0.0, 4.0, 0.0))]),
                        w, 8, method="trace", samples=1).rgb[4, :, 0] / off.rgb[4, :, 0]
    assert set(np.unique(hard)) <= {0.0, 1.0}
    # the rasterizer lights it as the point light at its position
    raster = phong.render(scene, w, 8, shading="phong", samples=1, shadows=False)
    assert np.abs(raster.rgb - off.rgb).max() < 2.0 / 255.0
    again = phong.render(scene, w, 8, method="trace", samples=1)
    assert np.array_equal(again.rgb, img.rgb)  # the same points on every render


def test_shadow_rays_are_made_in_bounded_batches(monkeypatch):
    """Many shadow rays per hit (an area light's) are made and traced a batch of hits at a
    time: the image is the same whatever the batch size."""
    import phong.trace.whitted as whitted

    light = phong.Light(type="point", position=(0.0, 3.0, 1.0), area="sphere", area_radius=0.4,
                        area_samples=9)
    ball = phong.Object(shapes.sphere(0.5, 32, 16), MATTE,
                        transform=phong.transform_matrix(translate=(0.0, 0.6, 0.0)))
    scene = phong.Scene(camera=phong.Camera(eye=(0.0, 2.0, 4.0), target=(0.0, 0.3, 0.0)),
                        lights=[light], objects=[ball, phong.Object(shapes.plane(6.0))])
    whole = phong.render(scene, 48, 36, method="trace", samples=1).rgb
    monkeypatch.setattr(whitted, "MAX_SHADOW_BATCH", 50)
    assert np.array_equal(phong.render(scene, 48, 36, method="trace", samples=1).rgb, whole)


def test_scene_files_and_the_cli_reach_the_tracer(tmp_path):
    scene_file = tmp_path / "s.toml"
    scene_file.write_text("""
[render]
width = 32
height = 24
method = "trace"

[trace]
max_depth = 3
fresnel = "schlick"

[[lights]]
type = "point"
position = [2, 3, 4]

[[objects]]
mesh = "sphere"
material = { diffuse = [0.8, 0.2, 0.2], reflective = [0.3, 0.3, 0.3] }
""")
    scene = phong.load_scene(scene_file)
    assert scene.settings.method == "trace"
    assert scene.trace == phong.TraceSettings(max_depth=3, fresnel="schlick")
    img = phong.render(scene)
    raster = phong.render(scene, method="raster", shading="phong")
    assert img.rgb.shape == (24, 32, 3) and img.rgb.max() > 0.2
    assert not np.array_equal(img.rgb, raster.rgb)
    bad = scene_file.read_text().replace("max_depth = 3", "max_depth = -1")
    scene_file.write_text(bad)
    with pytest.raises(InputError, match="max_depth"):
        phong.load_scene(scene_file)
    from phong.apps.cli import main

    good = tmp_path / "g.toml"
    good.write_text(bad.replace("max_depth = -1", "max_depth = 2"))
    out = tmp_path / "out.png"
    assert main(["render", str(good), "-o", str(out), "--method", "trace", "-q"]) == 0
    assert out.exists()


def test_bad_trace_settings_are_refused():
    with pytest.raises(InputError, match="max_depth"):
        phong.TraceSettings(max_depth=-1)
    with pytest.raises(InputError, match="fresnel"):
        phong.TraceSettings(fresnel="fast")
    with pytest.raises(InputError, match="ior"):
        phong.Material(ior=0.0)
    with pytest.raises(InputError, match="method"):
        phong.render(phong.Scene(), 8, 8, method="path")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        phong.render(phong.Scene(objects=[phong.Object(shapes.sphere(1.0, 8, 4))]), 8, 8,
                     method="trace")


@pytest.mark.parametrize("samples", [1, 4])
def test_hybrid_primary_visibility_gives_the_traced_image(samples):
    """primary = 'raster': the camera rays' hits come from the rasterizer's visibility
    buffer; the image equals full tracing (at the same, ordered, sample positions) but for
    pixels at triangle edges, where the two may pick the neighbour."""
    scene = phong.load_scene(ROOT / "examples" / "whitted.toml")
    hybrid = scene.replace(trace=scene.trace.replace(primary="raster"))
    args = (64, 48, 2 if samples == 4 else 1, "blinn", np.asarray(scene.settings.background,
                                                                  np.float32), False, False,
            None)
    a, da, _, sa = trace(hybrid, *args)
    import phong.trace.whitted as w

    stratified = w.jitter
    try:  # full tracing through the ordered grid the hybrid uses
        w.jitter = lambda grid, ordered=False: stratified(grid, True)
        b, db, _, sb = trace(scene, *args)
    finally:
        w.jitter = stratified
    assert sa["camera"] == 0 and sb["camera"] == 64 * 48 * samples
    close = np.abs(a - b).max(axis=2) <= 2.0 / 255.0
    assert close.mean() > 0.97
    np.testing.assert_allclose(da[close], db[close], atol=1e-4)


@pytest.mark.nojit
def test_mtl_illumination_models_map_onto_the_terms(tmp_path):
    """illum 0 colour only, 1 no highlights, 2 highlights, 3 traced reflection (Ks), 4 glass
    (Tf and Ks), 5 Fresnel reflection, 6 refraction, 7 refraction with Fresnel; Tf is a
    filter only where the model transmits."""
    from phong.io.mtl import read_mtl
    from phong.trace.whitted import pack_optics

    text = "".join(f"newmtl m{i}\nKd 0.5 0.4 0.3\nKs 0.6 0.6 0.6\nTf 0.9 0.8 0.7\nNi 1.5\n"
                   f"illum {i}\n\n" for i in range(10))
    (tmp_path / "m.mtl").write_text(text)
    m = read_mtl(tmp_path / "m.mtl")
    assert m["m0"].emission == (0.5, 0.4, 0.3) and m["m0"].diffuse == (0.0, 0.0, 0.0)
    assert m["m1"].specular == (0.0, 0.0, 0.0) and m["m1"].diffuse == (0.5, 0.4, 0.3)
    assert m["m2"].specular == (0.6, 0.6, 0.6) and m["m2"].reflective == (0.0, 0.0, 0.0)
    for i in (3, 4, 5, 6, 7, 8, 9):
        assert m[f"m{i}"].reflective == (0.6, 0.6, 0.6), i
    for i in range(10):
        expect = (0.9, 0.8, 0.7) if i in (4, 6, 7, 9) else (0.0, 0.0, 0.0)
        assert m[f"m{i}"].transmissive == expect, i
    opt = pack_optics([m[f"m{i}"] for i in range(10)])
    assert list(np.flatnonzero(opt[:, k.OPT_FRESNEL])) == [5, 7]
    # illum 5 at normal incidence reflects F = 0.04 of Ks (Ni 1.5), at grazing nearly all
    weights = []
    for cos_i in (1.0 - 1e-7, 0.02):
        s = math.sqrt(1.0 - cos_i * cos_i)
        rec = np.zeros((1, k.REC_SIZE), np.float32)
        rec[0, k.REC_N + 2] = rec[0, k.REC_NG + 2] = rec[0, k.REC_NS + 2] = 1.0
        rec[0, k.REC_ENTER] = 1.0
        out = _shade_one(rec, np.array([[s, 0.0, -cos_i]], np.float32),
                         phong.lighting.layout.pack_materials([m["m5"]]), opt[5:6],
                         k.FRESNEL_NONE)
        weights.append(out[3][0, 0])
    assert weights[0] == pytest.approx(0.04 * 0.6, abs=1e-4)
    assert weights[1] > 0.5 * 0.6


def test_a_scene_out_of_view_says_so():
    scene = phong.Scene(camera=phong.Camera(eye=(0.0, 0.0, 5.0), target=(0.0, 0.0, 10.0)),
                        objects=[phong.Object(shapes.sphere(1.0, 8, 4))])
    with pytest.warns(phong.errors.PhongWarning, match="no camera ray hits"):
        img = phong.render(scene, 16, 16, method="trace")
    assert (img.depth == 1.0).all()
