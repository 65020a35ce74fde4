"""Vertex colours drawn as GL's colour material: they replace the material colours that
`Object.color_material` names, interpolated like Gouraud colours under every shading model."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

import phong

QUAD = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], dtype=np.float32)
FACES = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int32)
COLORS = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 0, 1]], dtype=np.float32)
N = 64


def _scene(mesh, color_material="ambient_and_diffuse", material=None):
    cam = phong.Camera(eye=(0, 0, 5), projection="ortho", height=2.0)
    light = phong.Light(type="directional", direction=(0, 0, 1), ambient=(0.1, 0.1, 0.1))
    obj = phong.Object(mesh, material or phong.Material(), color_material=color_material)
    return phong.Scene(camera=cam, lights=[light], objects=[obj])


def _interpolated() -> np.ndarray:
    """(N, N, 4) the vertex colours interpolated at each pixel centre (top row first)."""
    c = (np.arange(N) + 0.5) / N * 2 - 1
    x, y = np.meshgrid(c, -c)
    return _colors_at(np.stack([x, y], -1))


@pytest.mark.parametrize("shading", ["gouraud", "phong"])
def test_a_ply_with_vertex_colours_draws_them_lit(tmp_path, shading):
    tm = trimesh.Trimesh(QUAD, FACES, vertex_colors=(COLORS * 255).astype(np.uint8),
                         process=False)
    tm.export(tmp_path / "quad.ply")
    (obj,) = phong.load_mesh(tmp_path / "quad.ply")
    img = phong.render(_scene(obj.mesh), N, N, shading=shading)
    # c·(a_cs + a_cl) + c·d_cl·(n·L): a_cs = 0.2 (GL's global ambient), a_cl = 0.1, n·L = 1
    expected = _interpolated()[..., :3] * (0.2 + 0.1 + 1.0)
    np.testing.assert_allclose(img.rgb, expected, atol=2e-5)


def test_flat_and_constant_shading_take_the_centroid_and_object_mean():
    mesh = phong.Mesh(QUAD, FACES, colors=COLORS)
    flat = phong.render(_scene(mesh), N, N, shading="flat")
    const = phong.render(_scene(mesh), N, N, shading="constant")
    k = 0.2 + 0.1 + 1.0
    np.testing.assert_allclose(flat.rgb[N - 4, N - 8], COLORS[FACES[0], :3].mean(0) * k,
                               atol=2e-5)
    np.testing.assert_allclose(flat.rgb[4, 8], COLORS[FACES[1], :3].mean(0) * k, atol=2e-5)
    np.testing.assert_allclose(const.rgb[N // 2, N // 2], COLORS[:, :3].mean(0) * k, atol=2e-5)


def test_the_same_colours_through_gltf_obj_and_ply_give_the_same_image(tmp_path):
    colors8 = (COLORS * 255).astype(np.uint8)
    trimesh.Trimesh(QUAD, FACES, vertex_colors=colors8, process=False).export(tmp_path / "q.ply")
    trimesh.Trimesh(QUAD, FACES, vertex_colors=colors8, process=False).export(tmp_path / "q.glb")
    lines = [f"v {x:g} {y:g} {z:g} {r:g} {g:g} {b:g}"
             for (x, y, z), (r, g, b, _) in zip(QUAD, COLORS, strict=True)]
    (tmp_path / "q.obj").write_text("\n".join(lines) + "\nf 1 2 3\nf 1 3 4\n")
    images = []
    for name in ("q.ply", "q.glb", "q.obj"):
        parts = phong.load_mesh(tmp_path / name)
        assert len(parts) == 1 and parts[0].mesh.colors is not None, name
        images.append(phong.render(_scene(parts[0].mesh), N, N, shading="gouraud").rgb)
    np.testing.assert_allclose(images[0], images[1], atol=1e-6)
    np.testing.assert_allclose(images[0], images[2], atol=1e-6)


@pytest.mark.parametrize("shading", ["gouraud", "phong"])
def test_color_material_modes(shading):
    mesh = phong.Mesh(QUAD, FACES, colors=COLORS)
    mat = phong.Material(ambient=(0.0, 0.0, 0.0), diffuse=(0.5, 0.5, 0.5),
                         emission=(0.0, 0.0, 0.0))
    c = _interpolated()[..., :3]
    cases = {
        "none": np.full_like(c, 0.5),  # the material's diffuse only (ambient 0)
        "diffuse": c,
        "ambient": c * 0.3 + 0.5,  # ambient: the colour under a_cs + a_cl = 0.3
        "emission": c + 0.5,
    }
    covered = _interpolated()[..., 3] > 0
    for mode, expected in cases.items():
        img = phong.render(_scene(mesh, mode, mat), N, N, shading=shading)
        np.testing.assert_allclose(img.rgb[covered], expected[covered], atol=2e-5, err_msg=mode)
    plain = phong.render(_scene(phong.Mesh(QUAD, FACES), "ambient_and_diffuse", mat), N, N,
                         shading=shading)
    none = phong.render(_scene(mesh, "none", mat), N, N, shading=shading)
    np.testing.assert_array_equal(plain.rgb, none.rgb)


def _colors_at(points: np.ndarray) -> np.ndarray:
    """(..., 4) the vertex colours interpolated at points (..., 2) of the quad (0 outside)."""
    out = np.zeros(points.shape[:-1] + (4,))
    for f in FACES:
        a, b, d = QUAD[f, :2].astype(np.float64)
        w = (points - a) @ np.linalg.inv(np.array([b - a, d - a]))
        w0 = 1 - w[..., 0] - w[..., 1]
        inside = (w0 >= -1e-9) & (w >= -1e-9).all(-1)
        col = w0[..., None] * COLORS[f[0]] + w[..., :1] * COLORS[f[1]] + w[..., 1:] * COLORS[f[2]]
        out[inside] = col[inside]
    return out


@pytest.mark.parametrize("shading", ["gouraud", "phong"])
def test_vertex_colours_are_interpolated_perspective_correct(shading):
    """Under a perspective camera a pixel shows the colour of the surface point it sees
    (interpolated in 3-D, not in screen space): each pixel centre's ray is cut with the quad."""
    from phong.scene.camera import look_at

    mesh = phong.Mesh(QUAD, FACES, colors=COLORS)
    cam = phong.Camera(eye=(0.0, -2.5, 1.2), target=(0, 0.3, 0), up=(0, 0, 1), fov_y=60)
    img = phong.render(_scene(mesh).replace(camera=cam), N, N, shading=shading,
                       passes=["object_id"])
    m = look_at(cam.eye, cam.target, cam.up)
    right, up, back = m[0, :3], m[1, :3], m[2, :3]
    c = ((np.arange(N) + 0.5) / N * 2 - 1) * np.tan(np.radians(30))
    d = -back + c[None, :, None] * right - c[:, None, None] * up
    t = -cam.eye[2] / d[..., 2]
    hit = np.asarray(cam.eye) + t[..., None] * d
    expected = _colors_at(hit[..., :2])[..., :3] * (0.2 + 0.1 + 1.0)
    inner = img.object_id == 0
    inner &= np.roll(inner, 1, 0) & np.roll(inner, -1, 0) & np.roll(inner, 1, 1) & \
        np.roll(inner, -1, 1)
    assert inner.sum() > 600
    # within the vertices' snap to 1/256 pixel (screen-space interpolation is off by ~0.1)
    np.testing.assert_allclose(img.rgb[inner], expected[inner], atol=5e-4)
