"""Vertex normals: faceted where creased, smooth elsewhere."""

from __future__ import annotations

import numpy as np

from phong.scene.mesh import Mesh, with_normals
from phong.scene.shapes import cube, sphere


def strip(mesh: Mesh) -> Mesh:
    """Weld coincident vertices and drop normals: what a bare positions-only file gives."""
    key, inverse = np.unique(np.round(mesh.positions, 5), axis=0, return_inverse=True)
    return Mesh(key.astype(np.float32), inverse.reshape(-1)[mesh.faces].astype(np.int32))


def test_cube_stays_faceted():
    bare = strip(cube())
    assert bare.positions.shape[0] == 8
    m = with_normals(bare, 30.0)
    assert m.positions.shape[0] == 24
    n = m.normals
    assert np.allclose(np.abs(n).max(axis=1), 1.0, atol=1e-6)  # each an axis
    assert np.allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-6)


def test_cube_smooth_with_a_large_crease_angle():
    m = with_normals(strip(cube()), 180.0)
    assert m.positions.shape[0] == 8
    p = m.positions / np.linalg.norm(m.positions, axis=1, keepdims=True)
    assert np.allclose(m.normals, p, atol=1e-5)  # corner normals point along the diagonal


def test_sphere_is_smooth():
    bare = strip(sphere(slices=48, stacks=24))
    m = with_normals(bare, 30.0)
    assert m.positions.shape[0] == bare.positions.shape[0]  # nothing split
    p = m.positions / np.linalg.norm(m.positions, axis=1, keepdims=True)
    assert np.abs(m.normals - p).max() < 0.01


def roof(angle_deg: float) -> Mesh:
    """Two quads meeting along the x axis, each tilted by angle/2 from the horizontal."""
    a = np.radians(angle_deg / 2)
    c, s = np.cos(a), np.sin(a)
    p = np.array([[0, 0, 0], [1, 0, 0], [0, -s, c], [1, -s, c], [0, -s, -c], [1, -s, -c]],
                 dtype=np.float32)
    f = np.array([[0, 2, 3], [0, 3, 1], [0, 1, 5], [0, 5, 4]], dtype=np.int32)
    return Mesh(p, f)


def test_creases_kept_at_the_crease_angle():
    smooth = with_normals(roof(20.0), 30.0)  # 20 degrees between the face normals
    sharp = with_normals(roof(40.0), 30.0)
    assert smooth.positions.shape[0] == 6
    ridge = smooth.normals[np.abs(smooth.positions[:, 2]) < 1e-6]
    assert np.allclose(ridge, [0, 1, 0], atol=1e-6)
    assert sharp.positions.shape[0] == 8  # the two ridge vertices split in two
    ridge = sharp.normals[np.abs(sharp.positions[:, 2]) < 1e-6]
    assert np.allclose(np.abs(ridge[:, 1]), np.cos(np.radians(20)), atol=1e-6)
    assert np.allclose(np.abs(ridge[:, 2]), np.sin(np.radians(20)), atol=1e-6)


def test_normals_from_file_are_kept():
    m = sphere(slices=8, stacks=4)
    assert with_normals(m) is m


def test_angle_weighting():
    # a vertex shared by one big-angle face and two small-angle faces of another plane
    p = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0.0, 0], [0, 0, 1], [0, 0.5, 1]],
                 dtype=np.float32)
    f = np.array([[0, 1, 2], [0, 2, 3], [0, 4, 5]], dtype=np.int32)
    m = with_normals(Mesh(p, f), 180.0)
    n0 = m.normals[np.argmin(np.linalg.norm(m.positions, axis=1))]
    # faces 0 and 1 (normal +z) span 90° each at vertex 0; face 2 (normal -x) a small angle
    assert n0[2] > 0.9 and n0[0] < 0


def test_fandisk_keeps_creases(real_model):
    from phong.io import load_mesh_file

    mesh = load_mesh_file(real_model("fandisk.obj"))[0].mesh
    m = with_normals(Mesh(mesh.positions, mesh.faces), 30.0)
    assert m.positions.shape[0] > mesh.positions.shape[0] * 1.05  # crease vertices split
    assert np.allclose(np.linalg.norm(m.normals, axis=1), 1.0, atol=1e-5)


def test_an_explicit_crease_angle_recomputes_a_primitives_normals():
    """Primitives carry their own normals; an explicit crease angle replaces them: a sphere
    at 0 degrees is faceted (Gouraud then equals flat shading for a directional light and
    no specular), at 30 it stays smooth; a cube at 180 is smoothed across its edges."""
    import phong
    from phong import Camera, Light, LightModel, Material, Object, Scene
    from phong.scene.shapes import cube, sphere

    matte = Material(ambient=(0, 0, 0), diffuse=(1, 1, 1))

    def image(mesh, crease, shading="gouraud"):
        scene = Scene(camera=Camera(eye=(1.5, 2.0, 4.0)), light_model=LightModel(ambient=(0,) * 3),
                      lights=[Light(direction=(0.3, 0.5, 1.0))],
                      objects=[Object(mesh, matte, crease_angle=crease)])
        return phong.render(scene, 96, 96, shading=shading).rgb

    ball = sphere(slices=16, stacks=8)
    own, smooth, faceted = image(ball, None), image(ball, 30.0), image(ball, 0.0)
    flat = image(ball, None, "flat")
    # 22.5-degree steps, within 30: smooth, the angle-weighted normals close to the analytic
    assert np.abs(own - smooth).mean() < 0.01 and np.abs(smooth - flat).max() > 0.1
    assert np.abs(faceted - flat).max() < 1e-5  # at 0 degrees: each face its own normal
    box = cube()
    assert np.abs(image(box, None) - image(box, 30.0)).max() < 1e-5  # its own are flat
    assert np.abs(image(box, 180.0) - image(box, None)).max() > 0.1  # rounded across edges
