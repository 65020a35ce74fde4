"""Cameras: OpenCV's pinhole K and [R|t] against GL's projection and viewport, proved on
numbers and on rendered pixels; the look-at and framing constructors.

OpenCV (the reference, written here in NumPy): x_cam = R·x_world + t, (u, v, 1) ~ K·x_cam,
u right, v down, (0, 0) the centre of the top-left pixel. GL: clip = P·V·x, NDC, window
x_w = (x_ndc + 1)·w/2, y_w = (y_ndc + 1)·h/2 with pixel centres at half integers, row 0 at
the bottom; so u = x_w - 1/2 and v = h - 1/2 - y_w.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import phong
from phong import Camera, InputError, Light, LightModel, Material, Object, Scene
from phong.scene.shapes import cube, plane, sphere, teapot

# (K, width, height): fx != fy, principal points off centre, odd and even sizes
LENSES = [
    ([[500.0, 0.0, 319.5], [0.0, 500.0, 239.5], [0.0, 0.0, 1.0]], 640, 480),
    ([[610.3, 0.0, 300.7], [0.0, 580.9, 260.2], [0.0, 0.0, 1.0]], 640, 480),
    ([[80.0, 0.0, 41.0], [0.0, 120.0, 22.5], [0.0, 0.0, 1.0]], 97, 61),
    ([[1.2e4, 0.0, 10.0], [0.0, 0.9e4, 3000.0], [0.0, 0.0, 1.0]], 4000, 3000),
]


def rotation(seed: int) -> np.ndarray:
    q, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    return q * np.sign(np.linalg.det(q))


def extrinsics_towards_origin(seed: int, distance: float = 6.0) -> np.ndarray:
    """An [R|t] whose camera sits `distance` from the world origin looking at it (roughly)."""
    r = rotation(seed)
    return np.c_[r, (0.1 * seed % 0.3, -0.2, distance)]


def scaled_k(K, s: float) -> np.ndarray:
    """K for an image `s` times as large: f scales, and so does c + 1/2 (pixel centres)."""
    k = np.array(K, dtype=np.float64)
    k[:2, :2] *= s
    k[:2, 2] = s * (k[:2, 2] + 0.5) - 0.5
    return k


def opencv_project(K, rt, points) -> np.ndarray:
    """(N, 2) pixel (u, v) of world points: OpenCV's pinhole, no distortion."""
    cam = points @ np.asarray(rt)[:3, :3].T + np.asarray(rt)[:3, 3]
    uvw = cam @ np.asarray(K, dtype=np.float64).T
    return uvw[:, :2] / uvw[:, 2:]


def gl_project(camera: Camera, points, width: int, height: int) -> np.ndarray:
    """(N, 2) (u, v) through GL: clip_from_view · view_from_world, divide, viewport, flip."""
    m = camera.clip_from_view(width / height) @ camera.view_from_world()
    clip = np.c_[points, np.ones(len(points))] @ m.T
    ndc = clip[:, :2] / clip[:, 3:]
    xw, yw = (ndc[:, 0] + 1.0) * width / 2.0, (ndc[:, 1] + 1.0) * height / 2.0
    return np.c_[xw - 0.5, height - 0.5 - yw]


def points_in_view(K, w, h, rt, n=200, seed=0) -> np.ndarray:
    """World points whose pixels fall inside the image, at depths 2..20 in front."""
    rng = np.random.default_rng(seed)
    uv1 = np.c_[rng.uniform(0, w - 1, n), rng.uniform(0, h - 1, n), np.ones(n)]
    cam = (uv1 @ np.linalg.inv(np.asarray(K)).T) * rng.uniform(2.0, 20.0, n)[:, None]
    r, t = np.asarray(rt)[:3, :3], np.asarray(rt)[:3, 3]
    return (cam - t) @ r  # R^T (x_cam - t)


@pytest.mark.parametrize("K,w,h", LENSES)
def test_intrinsics_round_trip(K, w, h):
    for given in (K, np.array(K), 2.0 * np.array(K)):  # nested lists, array, K[2, 2] = 2
        back = Camera.from_intrinsics(given, w, h).intrinsics(w, h)
        assert back.dtype == np.float64 and back.shape == (3, 3)
        np.testing.assert_allclose(back, K, rtol=1e-9, atol=1e-9 * np.abs(K).max())


@pytest.mark.parametrize("seed", range(5))
def test_extrinsics_round_trip(seed):
    rt = extrinsics_towards_origin(seed)
    for given in (rt, np.r_[rt, [[0.0, 0.0, 0.0, 1.0]]], rt.tolist()):
        cam = Camera.from_intrinsics(LENSES[1][0], 640, 480, extrinsics=given)
        np.testing.assert_allclose(cam.extrinsics(), rt, atol=1e-12)
        np.testing.assert_allclose(cam.eye, -rt[:, :3].T @ rt[:, 3], atol=1e-12)


def test_no_extrinsics_is_opencvs_identity_pose():
    cam = Camera.from_intrinsics(LENSES[0][0], 640, 480)
    np.testing.assert_allclose(cam.extrinsics(), np.eye(3, 4), atol=1e-15)
    assert cam.eye == (0.0, 0.0, 0.0) and cam.up == (0.0, -1.0, 0.0)


def test_off_centre_frustum_matrix():
    """P[0,0] = f/aspect, P[1,1] = f, P[0,2] = -center_x, P[1,2] = -center_y."""
    cam = Camera(fov_y=60.0, aspect=1.25, center=(0.2, -0.1))
    p = cam.clip_from_view(3.0)  # the camera's own aspect wins over the image's
    f = 1.0 / math.tan(math.radians(30.0))
    assert p[0, 0] == pytest.approx(f / 1.25) and p[1, 1] == pytest.approx(f)
    assert p[0, 2] == -0.2 and p[1, 2] == 0.1 and p[3, 2] == -1.0
    # the optical axis (view-space x = y = 0) lands on `center` in NDC, at any depth
    for z in (-0.5, -3.0, -50.0):
        c = p @ (0.0, 0.0, z, 1.0)
        np.testing.assert_allclose(c[:2] / c[3], (0.2, -0.1), atol=1e-15)
    assert Camera().clip_from_view(1.5)[0, 0] == pytest.approx(Camera().clip_from_view(1.0)[0, 0]
                                                               / 1.5)


@pytest.mark.parametrize("K,w,h", LENSES)
@pytest.mark.parametrize("seed", range(3))
def test_gl_projection_is_opencvs(K, w, h, seed):
    rt = extrinsics_towards_origin(seed)
    cam = Camera.from_intrinsics(K, w, h, near=0.5, far=50.0, extrinsics=rt)
    pts = points_in_view(K, w, h, rt, seed=seed)
    err = np.abs(gl_project(cam, pts, w, h) - opencv_project(K, rt, pts)).max()
    assert err < 1e-9 * max(w, h), err
    # at twice the size K scales with the image: f doubles, c + 1/2 doubles
    k2 = scaled_k(K, 2.0)
    np.testing.assert_allclose(cam.intrinsics(2 * w, 2 * h), k2, rtol=1e-9)
    err2 = np.abs(gl_project(cam, pts, 2 * w, 2 * h) - opencv_project(k2, rt, pts)).max()
    assert err2 < 2e-9 * max(w, h), err2


def test_cv2_agrees_if_installed():
    cv2 = pytest.importorskip("cv2")
    K, w, h = LENSES[1]
    rt = extrinsics_towards_origin(3)
    cam = Camera.from_intrinsics(K, w, h, extrinsics=rt)
    pts = points_in_view(K, w, h, rt)
    rvec, _ = cv2.Rodrigues(rt[:, :3])
    uv, _ = cv2.projectPoints(pts, rvec, rt[:, 3], np.array(K), None)
    np.testing.assert_allclose(gl_project(cam, pts, w, h), uv.reshape(-1, 2), atol=1e-6)


def blob_centroids(rgb: np.ndarray, predicted: np.ndarray, window: int = 5) -> np.ndarray:
    """Intensity-weighted (u, v) of the bright pixels near each predicted pixel (u = column,
    v = row of the top-first image)."""
    lum = rgb.sum(axis=2)
    out = []
    for u, v in predicted:
        c0, r0 = int(round(u)) - window, int(round(v)) - window
        patch = lum[max(r0, 0):r0 + 2 * window + 1, max(c0, 0):c0 + 2 * window + 1]
        rows, cols = np.mgrid[max(r0, 0):max(r0, 0) + patch.shape[0],
                              max(c0, 0):max(c0, 0) + patch.shape[1]]
        assert patch.sum() > 0, (u, v)
        out.append(((cols * patch).sum() / patch.sum(), (rows * patch).sum() / patch.sum()))
    return np.array(out)


@pytest.mark.parametrize("K,w,h,seed", [
    ([[90.0, 0.0, 50.3], [0.0, 70.0, 27.8], [0.0, 0.0, 1.0]], 96, 64, 1),  # fx != fy, off centre
    ([[60.0, 0.0, 20.0], [0.0, 60.0, 40.0], [0.0, 0.0, 1.0]], 80, 60, 2),
])
def test_a_rendered_point_lands_on_the_pixel_opencv_predicts(K, w, h, seed):
    """Small glowing spheres at known world points: the centroid of each one's pixels is
    where K·[R|t] puts its centre (to 0.5 px; a tiny sphere's image is centred on its
    centre's projection within about f·tanθ·(r/d)², 0.03 px here)."""
    rt = extrinsics_towards_origin(seed, distance=5.0)
    cam = Camera.from_intrinsics(K, w, h, near=0.5, far=50.0, extrinsics=rt)
    rng = np.random.default_rng(seed)
    uv = np.array([[12.0, 10.0], [w - 14.0, 12.0], [w / 2 + 3.3, h / 2 - 2.7],
                   [14.0, h - 12.0], [w - 12.0, h - 13.0]]) + rng.uniform(-0.5, 0.5, (5, 2))
    depth = rng.uniform(4.0, 6.0, 5)
    cam_pts = np.c_[uv, np.ones(5)] @ np.linalg.inv(np.array(K)).T * depth[:, None]
    world = (cam_pts - rt[:, 3]) @ rt[:, :3]
    glow = Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), emission=(1, 1, 1))
    ball = sphere(radius=1.0, slices=24, stacks=12)
    objects = [Object(ball, glow, transform=phong.transform_matrix(translate=p, scale=0.025 * d))
               for p, d in zip(world, depth, strict=True)]
    scene = Scene(camera=cam, objects=objects, light_model=LightModel(ambient=(0, 0, 0)))
    img = phong.render(scene, w, h, shading="constant", samples=16)
    predicted = opencv_project(K, rt, world)
    np.testing.assert_allclose(predicted, uv, atol=1e-9)
    err = np.abs(blob_centroids(img.rgb, predicted) - predicted).max()
    assert err < 0.5, f"max pixel error {err:.3f}"
    assert err < 0.1, f"max pixel error {err:.3f}"  # what it is: 0.04-0.06 px


BAD_LENSES = [
    ([[500, 3.0, 320], [0, 500, 240], [0, 0, 1]], "skew"),
    ([[-500, 0, 320], [0, 500, 240], [0, 0, 1]], "fx"),
    ([[500, 0, 320], [0, 0, 240], [0, 0, 1]], "fy"),
    ([[500, 0, 320], [0, 500, 240], [0, 0, 0]], "K[2, 2]"),
    ([[500, 0, 320], [0, 500, 240], [0.1, 0, 1]], "upper triangular"),
    ([[500, 0, np.nan], [0, 500, 240], [0, 0, 1]], "finite"),
    ([[500, 0, 320], [0, 500, 240]], "3x3"),
    ("K", "3x3"),
]


@pytest.mark.parametrize("K,fragment", BAD_LENSES)
def test_bad_intrinsics_are_named(K, fragment):
    with pytest.raises(InputError) as info:
        Camera.from_intrinsics(K, 640, 480)
    assert info.value.where == "argument K" and fragment in info.value.message
    assert "expected" in info.value.message


@pytest.mark.parametrize("rt,fragment", [
    (np.c_[np.diag([1.0, 1.0, -1.0]), (0, 0, 5)], "reflection"),
    (np.c_[2.0 * np.eye(3), (0, 0, 5)], "orthonormal"),
    (np.c_[rotation(0) + 1e-4, (0, 0, 5)], "orthonormal"),
    (np.r_[np.c_[np.eye(3), (0, 0, 5)], [[0, 0, 1, 1]]], "last row"),
    (np.eye(3), "3x4 or 4x4"),
])
def test_bad_extrinsics_are_named(rt, fragment):
    with pytest.raises(InputError) as info:
        Camera.from_intrinsics(LENSES[0][0], 640, 480, extrinsics=rt)
    assert info.value.where == "argument extrinsics" and fragment in info.value.message


def test_a_nearly_orthonormal_rotation_is_accepted():
    r = rotation(4).astype(np.float32)  # float32 round-off, about 1e-7
    Camera.from_intrinsics(LENSES[0][0], 640, 480, extrinsics=np.c_[r, (0, 0, 5)])


def test_intrinsics_of_an_ortho_camera_and_bad_sizes():
    with pytest.raises(InputError, match="orthographic"):
        Camera(projection="ortho").intrinsics(640, 480)
    for w, h in ((0, 480), (640, 4.5), (True, 480)):
        with pytest.raises(InputError, match="whole number"):
            Camera().intrinsics(w, h)
    with pytest.raises(InputError, match="camera.aspect"):
        Camera(aspect=0.0)
    with pytest.raises(InputError, match="camera.center"):
        Camera(center=(0.0, 0.0, 1.0))
    with pytest.raises(InputError, match="camera.center"):
        Camera(center=(0.0, float("nan")))


def test_a_plain_cameras_intrinsics():
    """fov_y 90 at 200x100: fy = h/2, fx = fy (square pixels), c at the image's middle."""
    k = Camera(fov_y=90.0).intrinsics(200, 100)
    np.testing.assert_allclose(k, [[50.0, 0, 99.5], [0, 50.0, 49.5], [0, 0, 1]], atol=1e-12)


def test_look_at_constructor():
    cam = Camera.look_at((1, 2, 3), (0, 0, 0), fov_y=30.0)
    assert cam == Camera(eye=(1, 2, 3), target=(0, 0, 0), up=(0, 1, 0), fov_y=30.0)
    assert Camera.look_at((0, 0, 5), (0, 0, 0), up=(1, 0, 0)).up == (1.0, 0.0, 0.0)


def ndc_of(cam: Camera, pts, aspect: float) -> np.ndarray:
    clip = np.c_[pts, np.ones(len(pts))] @ (cam.clip_from_view(aspect) @ cam.view_from_world()).T
    return clip[:, :3] / clip[:, 3:]


def box_corners(lo, hi, scale=1.0) -> np.ndarray:
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    c = (lo + hi) / 2
    pts = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                    for z in (lo[2], hi[2])])
    return c + (pts - c) * scale


@pytest.mark.parametrize("aspect", [0.5, 1.0, 2.0])
@pytest.mark.parametrize("direction", [(0, 0, 1), (1, 1, 1), (-2, 0.5, -1), (0, 1, 0)])
@pytest.mark.parametrize("margin", [1.0, 1.2])
def test_framing_fits_the_box_to_the_frustum(aspect, direction, margin):
    lo, hi = np.array([-1.0, -0.5, 2.0]), np.array([3.0, 1.0, 2.5])
    cam = Camera.framing(np.array([lo, hi]), direction=direction, fov_y=40.0, aspect=aspect,
                         margin=margin)
    ndc = ndc_of(cam, box_corners(lo, hi), aspect)
    assert np.abs(ndc).max() <= 1.0 + 1e-9  # every corner inside, depth included
    # the box scaled by the margin touches the frustum: as tight as the corners allow
    touching = ndc_of(cam, box_corners(lo, hi, margin), aspect)
    assert np.abs(touching[:, :2]).max() == pytest.approx(1.0, abs=1e-9)
    assert np.abs(ndc[:, :2]).max() <= 1.0 / margin + 1e-9
    d = np.array(cam.eye) - (lo + hi) / 2
    np.testing.assert_allclose(d / np.linalg.norm(d), np.array(direction) / np.linalg.norm(
        direction), atol=1e-12)
    assert 0.0 < cam.near < cam.far and cam.far / cam.near < 1000.0


def test_framing_a_plane_from_above_fills_the_picture():
    plane_scene = Scene(objects=[Object(plane(4.0))], lights=[Light()])
    cam = Camera.framing(plane_scene, direction=(0, 1, 0), margin=1.0)
    assert cam.up == (0.0, 0.0, -1.0)  # a top view: -z up, the +z side at the bottom
    img = phong.render(plane_scene.replace(camera=cam), 32, 32, passes=("mask",))
    assert (img.mask == 1.0).all()


def test_framing_takes_meshes_objects_scenes_and_trimeshes():
    mesh = cube(2.0)  # [-1, 1]^3
    moved = Object(mesh, transform=phong.transform_matrix(translate=(10, 0, 0), scale=2.0))
    box = np.array([[-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]])
    assert Camera.framing(mesh) == Camera.framing(box)
    assert Camera.framing(moved) == Camera.framing(box * 2.0 + (10, 0, 0))
    scene = Scene(objects=[Object(mesh), moved])
    assert Camera.framing(scene) == Camera.framing(np.array([[-1.0, -2, -2], [12.0, 2, 2]]))
    trimesh = pytest.importorskip("trimesh")
    assert Camera.framing(trimesh.creation.box((2, 2, 2))) == Camera.framing(box)


def test_framing_ortho():
    box = np.array([[-1.0, -1.0, -1.0], [1.0, 3.0, 1.0]])
    for aspect in (0.5, 2.0):
        cam = Camera.framing(box, direction=(1, 0, 0), aspect=aspect, projection="ortho")
        assert cam.projection == "ortho"
        ndc = ndc_of(cam, box_corners(*box), aspect)
        assert np.abs(ndc).max() < 1.0
        assert np.abs(ndc[:, :2]).max() == pytest.approx(1 / 1.05, abs=1e-9)


UNIT = np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]])


@pytest.mark.parametrize("bounds,kw,fragment", [
    (Scene(), {}, "argument bounds"),
    (np.zeros((2, 3)), {}, "single point"),
    (np.array([[1.0, 0, 0], [0.0, 1, 1]]), {}, "argument bounds"),
    ("box", {}, "argument bounds"),
    (UNIT, {"direction": (0, 0, 0)}, "non-zero"),
    (UNIT, {"margin": 0.9}, "margin"),
    (UNIT, {"aspect": 0.0}, "aspect"),
    (UNIT, {"projection": "fisheye"}, "projection"),
])
def test_framing_errors(bounds, kw, fragment):
    with pytest.raises(InputError, match=fragment):
        Camera.framing(bounds, **kw)


def test_a_framed_teapot_is_all_in_the_picture():
    obj = Object(teapot(4), transform=phong.transform_matrix(rotate=(0, 40, 0), scale=3.0))
    for aspect, direction in ((2.0, (1, 0.6, 1)), (0.5, (0, 1, 0.2))):
        w, h = int(64 * aspect), 64
        cam = Camera.framing(obj, direction=direction, aspect=aspect, margin=1.0)
        img = phong.render(Scene(camera=cam, objects=[obj]), w, h, shading="flat")
        lit = img.rgb.sum(axis=2) > 0
        assert not (lit[0].any() or lit[-1].any() or lit[:, 0].any() or lit[:, -1].any())
        rows, cols = np.nonzero(lit)
        assert max(np.ptp(rows) / h, np.ptp(cols) / w) > 0.4  # framed, not a dot


def write(tmp_path, text, name="scene.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_scene_file_intrinsics_and_extrinsics(tmp_path):
    K, w, h = LENSES[1]
    rt = extrinsics_towards_origin(2)
    rows = ", ".join("[" + ", ".join(repr(float(x)) for x in row) + "]" for row in rt)
    scene = phong.load_scene(write(tmp_path, f"""
[render]
width = 320
height = 240
[camera]
intrinsics = {K!r}
image_size = [{w}, {h}]
extrinsics = [{rows}]
near = 0.5
far = 40.0
"""))
    expect = Camera.from_intrinsics(K, w, h, near=0.5, far=40.0, extrinsics=rt)
    assert scene.camera == expect
    np.testing.assert_allclose(scene.camera.intrinsics(320, 240), scaled_k(K, 0.5), rtol=1e-9)
    # without image_size K is for [render]'s size; without extrinsics the pose keys stay
    scene = phong.load_scene(write(tmp_path, f"""
[render]
width = {w}
height = {h}
[camera]
intrinsics = {K!r}
eye = [0.0, 1.0, 4.0]
"""))
    np.testing.assert_allclose(scene.camera.intrinsics(w, h), K, rtol=1e-9)
    assert scene.camera.eye == (0.0, 1.0, 4.0) and scene.camera.target == Camera().target


def test_scene_file_aspect_and_center(tmp_path):
    scene = phong.load_scene(write(tmp_path, '{"camera": {"aspect": 1.5, "center": [0.25, -0.5]}}',
                                   "scene.json"))
    assert scene.camera == Camera(aspect=1.5, center=(0.25, -0.5))


K_TOML = "intrinsics = [[500.0, 0.0, 320.0], [0.0, 500.0, 240.0], [0.0, 0.0, 1.0]]\n"
BAD_CAMERAS = [
    (K_TOML + "fov_y = 30.0", "key camera.fov_y", "both set"),
    (K_TOML + "center = [0, 0]", "key camera.center", "both set"),
    (K_TOML + "projection = \"ortho\"", "key camera.projection", "pinhole"),
    ("image_size = [640, 480]", "key camera.image_size", "intrinsics"),
    (K_TOML + "image_size = [640, 0]", "key camera.image_size", "whole numbers >= 1"),
    (K_TOML + "image_size = [640]", "key camera.image_size", "2 whole numbers"),
    ("intrinsics = [[500.0, 0.0, 320.0], [0.0, 500.0, 240.0]]", "key camera.intrinsics",
     "3x3"),
    ("intrinsics = [[500.0, 1.0, 320.0], [0.0, 500.0, 240.0], [0, 0, 1]]",
     "key camera.intrinsics", "skew"),
    ("intrinsics = [[500.0, 0.0, nan], [0.0, 500.0, 240.0], [0, 0, 1]]",
     "key camera.intrinsics", "finite"),
    ("extrinsics = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 5]]", "key camera.extrinsics",
     "reflection"),
    ("extrinsics = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]", "key camera.extrinsics", "3x4 or 4x4"),
    ("extrinsics = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 5]]\neye = [0, 0, 1]",
     "key camera.eye", "both set"),
    ("aspect = 0.0", "key camera.aspect", "> 0"),
    ("center = [0.0, \"a\"]", "key camera.center", "2 numbers"),
    ("center = [0.0, inf]", "key camera.center", "finite"),
]


@pytest.mark.parametrize("snippet,where,fragment", BAD_CAMERAS)
def test_scene_file_camera_errors(tmp_path, snippet, where, fragment):
    path = write(tmp_path, "[camera]\n" + snippet + "\n")
    with pytest.raises(InputError) as info:
        phong.load_scene(path)
    e = info.value
    assert e.source == str(path) and e.where == where, str(e)
    assert fragment in e.message and "expected" in e.message, str(e)
