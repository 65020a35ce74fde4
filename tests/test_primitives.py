"""Tests of phong.scene.shapes on the built meshes themselves (no renderer involved)."""

from __future__ import annotations

import numpy as np
import pytest

from phong.errors import InputError
from phong.scene.mesh import Mesh
from phong.scene.shapes import (
    SHAPES,
    cone,
    cube,
    cylinder,
    make_shape,
    plane,
    sphere,
    teapot,
    torus,
)

CASES = {
    "sphere": lambda: sphere(),
    "sphere_small": lambda: sphere(radius=2.5, slices=3, stacks=2),
    "sphere_odd": lambda: sphere(radius=0.5, slices=7, stacks=5),
    "cube": lambda: cube(),
    "cube_3": lambda: cube(3.0),
    "plane": lambda: plane(),
    "plane_rect": lambda: plane(size=(4.0, 1.0), divisions=(5, 3)),
    "torus": lambda: torus(),
    "torus_coarse": lambda: torus(2.0, 0.5, segments=(3, 3)),
    "cylinder": lambda: cylinder(),
    "cylinder_open": lambda: cylinder(0.5, 3.0, slices=5, stacks=4, caps=False),
    "cone": lambda: cone(),
    "cone_stacks": lambda: cone(1.5, 0.5, slices=6, stacks=3),
    "cone_open": lambda: cone(caps=False),
    "teapot": lambda: teapot(),
    "teapot_2": lambda: teapot(2, size=3.0),
}

CONVEX = [
    "sphere", "sphere_small", "sphere_odd", "cube", "cube_3", "cylinder", "cone", "cone_stacks",
]


def face_normals(m: Mesh) -> np.ndarray:
    p = m.positions.astype(np.float64)
    a, b, c = (p[m.faces[:, k]] for k in range(3))
    return np.cross(b - a, c - a)


def scale(m: Mesh) -> float:
    return float(np.ptp(m.positions, axis=0).max())


@pytest.fixture(params=sorted(CASES))
def case(request):
    return request.param, CASES[request.param]()


def test_arrays(case):
    _, m = case
    V = m.positions.shape[0]
    assert m.positions.dtype == np.float32 and m.positions.shape == (V, 3)
    assert m.faces.dtype == np.int32 and m.faces.ndim == 2 and m.faces.shape[1] == 3
    assert m.normals.dtype == np.float32 and m.normals.shape == (V, 3)
    assert m.uvs.dtype == np.float32 and m.uvs.shape == (V, 2)
    for arr in (m.positions, m.faces, m.normals, m.uvs):
        assert arr.flags["C_CONTIGUOUS"]
        assert np.isfinite(arr).all()
    assert m.faces.min() >= 0 and m.faces.max() < V
    # every vertex is used by some triangle
    assert np.unique(m.faces).size == V
    assert m.uvs.min() >= 0.0 and m.uvs.max() <= 1.0


def test_normals_unit(case):
    _, m = case
    np.testing.assert_allclose(np.linalg.norm(m.normals.astype(np.float64), axis=1), 1.0,
                               atol=1e-6)


def test_no_zero_area_triangles(case):
    _, m = case
    area2 = np.linalg.norm(face_normals(m), axis=1)
    assert area2.min() > 1e-9 * scale(m) ** 2


def test_vertex_normals_agree_with_winding(case):
    name, m = case
    fn = face_normals(m)
    fn /= np.linalg.norm(fn, axis=1, keepdims=True)
    for k in range(3):
        dots = np.einsum("ij,ij->i", fn, m.normals[m.faces[:, k]].astype(np.float64))
        if name == "teapot":
            assert (dots > 0).mean() > 0.99
        elif name.startswith("teapot"):  # subdivision 2: coarse faces vs exact normals
            assert (dots > 0).mean() > 0.9
        else:
            assert dots.min() > 0.0, name


@pytest.mark.parametrize("name", CONVEX)
def test_convex_faces_point_away_from_centre(name):
    m = CASES[name]()
    fn = face_normals(m)
    p = m.positions.astype(np.float64)
    # the origin is strictly inside: it lies behind every face's plane
    for k in range(3):
        assert (np.einsum("ij,ij->i", fn, p[m.faces[:, k]]) > 0).all()


def test_open_cylinder_faces_point_outwards():
    m = CASES["cylinder_open"]()
    p = m.positions.astype(np.float64)
    centroid = p[m.faces].mean(axis=1)
    radial = centroid * [1.0, 0.0, 1.0]
    assert (np.einsum("ij,ij->i", face_normals(m), radial) > 0).all()


@pytest.mark.parametrize("name", ["torus", "torus_coarse"])
def test_torus_faces_point_away_from_tube_centre(name):
    m = CASES[name]()
    major = 1.0 if name == "torus" else 2.0
    p = m.positions.astype(np.float64)
    horiz = p * [1.0, 0.0, 1.0]
    on_circle = major * horiz / np.linalg.norm(horiz, axis=1, keepdims=True)
    away = p - on_circle  # from the nearest point of the tube's centre circle
    away_face = away[m.faces].sum(axis=1)
    assert (np.einsum("ij,ij->i", face_normals(m), away_face) > 0).all()


def test_torus_geometry():
    m = torus(1.5, 0.4, segments=(40, 20))
    p = m.positions.astype(np.float64)
    ring = np.hypot(p[:, 0], p[:, 2])
    centre = 1.5 * np.stack([p[:, 0] / ring, np.zeros_like(ring), p[:, 2] / ring], axis=1)
    np.testing.assert_allclose(np.linalg.norm(p - centre, axis=1), 0.4, atol=1e-5)
    np.testing.assert_allclose(m.normals, (p - centre) / 0.4, atol=1e-5)
    assert len(m.faces) == 2 * 40 * 20
    assert len(p) == 41 * 21


@pytest.mark.parametrize(("slices", "stacks"), [(3, 2), (4, 3), (64, 32), (17, 9)])
def test_sphere_counts_and_normals(slices, stacks):
    r = 1.7
    m = sphere(radius=r, slices=slices, stacks=stacks)
    assert len(m.faces) == 2 * slices * (stacks - 1)
    assert len(m.positions) == (stacks - 1) * (slices + 1) + 2 * slices
    np.testing.assert_allclose(np.linalg.norm(m.positions, axis=1), r, rtol=1e-6)
    np.testing.assert_allclose(m.normals, m.positions / r, atol=1e-6)
    assert m.positions[:, 1].max() == pytest.approx(r)
    assert m.positions[:, 1].min() == pytest.approx(-r)


def test_sphere_seam_duplicated_for_uvs():
    m = sphere(slices=8, stacks=4)
    p, uv = m.positions, m.uvs
    seam0 = np.flatnonzero(uv[:, 0] == 0.0)
    seam1 = np.flatnonzero(uv[:, 0] == 1.0)
    assert len(seam0) == len(seam1) == 3  # one per ring
    np.testing.assert_array_equal(p[seam0], p[seam1])
    # v runs from 0 (bottom) to 1 (top)
    top = p[:, 1] > 0.99
    assert (uv[top, 1] == 1.0).all()


def test_sphere_million_triangles():
    m = sphere(slices=1000, stacks=501)
    assert len(m.faces) == 1_000_000
    assert np.isfinite(m.positions).all()


def test_cube():
    m = cube(3.0)
    assert m.positions.shape == (24, 3) and m.faces.shape == (12, 3)
    np.testing.assert_allclose(np.abs(m.positions), 1.5)
    # each vertex's normal is its face's axis, and the vertex lies on that face
    axis = np.argmax(np.abs(m.normals), axis=1)
    np.testing.assert_allclose(np.abs(m.normals).max(axis=1), 1.0)
    np.testing.assert_allclose(
        m.positions[np.arange(24), axis], 1.5 * m.normals[np.arange(24), axis]
    )
    assert sorted(map(tuple, np.unique(m.normals, axis=0).astype(int))) == sorted(
        [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    )


def test_plane():
    m = plane(size=(4.0, 1.0), divisions=(5, 3))
    assert len(m.positions) == 6 * 4 and len(m.faces) == 2 * 5 * 3
    assert (m.positions[:, 1] == 0).all()
    np.testing.assert_allclose(m.positions.min(axis=0), [-2.0, 0.0, -0.5])
    np.testing.assert_allclose(m.positions.max(axis=0), [2.0, 0.0, 0.5])
    assert (m.normals == [0.0, 1.0, 0.0]).all()
    assert (face_normals(m)[:, 1] > 0).all()
    assert len(plane(divisions=4).faces) == 32


def test_cylinder():
    m = cylinder(radius=0.5, height=3.0, slices=12, stacks=2)
    p, n = m.positions, m.normals
    side = np.abs(n[:, 1]) < 0.5
    np.testing.assert_allclose(np.hypot(p[side, 0], p[side, 2]), 0.5, rtol=1e-6)
    np.testing.assert_allclose(n[side], p[side] * [2.0, 0.0, 2.0], atol=1e-6)
    assert side.sum() == 3 * 13
    caps = ~side
    assert caps.sum() == 2 * 13
    np.testing.assert_allclose(np.abs(p[caps, 1]), 1.5)
    np.testing.assert_array_equal(np.sign(p[caps, 1]), n[caps, 1])
    assert len(m.faces) == 2 * 12 * 2 + 2 * 12
    assert len(cylinder(slices=12, caps=False).faces) == 24


def test_cone_normals_are_true_cone_normals():
    r, h = 1.5, 0.5
    m = cone(radius=r, height=h, slices=6, stacks=3)
    p, n = m.positions.astype(np.float64), m.normals.astype(np.float64)
    side = n[:, 1] > -0.5
    apex = np.array([0.0, h / 2, 0.0])
    k = np.hypot(r, h)
    np.testing.assert_allclose(n[side, 1], r / k, atol=1e-6)
    # perpendicular to the generator line through the vertex (not to radial)
    gen = p[side] - apex
    ok = np.linalg.norm(gen, axis=1) > 1e-6
    np.testing.assert_allclose(np.einsum("ij,ij->i", n[side][ok], gen[ok]), 0.0, atol=1e-6)
    # the side surface: radius grows linearly from apex to base
    np.testing.assert_allclose(np.hypot(p[side, 0], p[side, 2]), r * (h / 2 - p[side, 1]) / h,
                               atol=1e-6)
    assert len(m.faces) == 6 * (2 * 3 - 1) + 6
    assert len(cone(slices=6, caps=False).faces) == 6
    # per-slice apex vertices
    at_apex = np.all(np.isclose(p, apex), axis=1)
    assert at_apex.sum() == 6
    assert len(np.unique(np.round(n[at_apex], 5), axis=0)) == 6


@pytest.mark.parametrize("n", [2, 4, 8, 16])
def test_teapot_counts(n):
    m = teapot(n)
    # 32 patches x n x n quads x 2, minus the n collapsed triangles of the 4 lid-knob and the
    # 4 bottom patches
    assert len(m.faces) == 32 * n * n * 2 - 8 * n
    assert len(m.positions) == 32 * (n + 1) ** 2 - 8


@pytest.mark.parametrize("size", [1.0, 2.5])
def test_teapot_bounds(size):
    m = teapot(8, size=size)
    lo, hi = m.positions.min(axis=0), m.positions.max(axis=0)
    assert float((hi - lo).max()) == pytest.approx(2 * size, rel=1e-6)
    np.testing.assert_allclose((lo + hi) / 2, 0.0, atol=1e-6 * size)
    # y up, spout along x: x is the longest side, the teapot is mirror-symmetric in z and its
    # height (3.15 in the raw data) over its body diameter (4) is 0.7875
    ext = hi - lo
    assert np.argmax(ext) == 0
    assert ext[1] / ext[2] == pytest.approx(3.15 / 4.0, rel=1e-3)
    assert hi[2] == pytest.approx(-lo[2], abs=1e-6)


def test_teapot_closed_orientation():
    m = teapot(8)
    p = m.positions.astype(np.float64)
    a, b, c = (p[m.faces[:, k]] for k in range(3))
    volume = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0
    assert volume > 0.5  # the box is 2 x ~0.98 x ~1.24; a negative volume = inside-out
    # lid top and bottom centre (the degenerate patch points) get +-y normals
    top = p[:, 1] >= p[:, 1].max() - 1e-6
    bottom = p[:, 1] <= p[:, 1].min() + 1e-6
    np.testing.assert_allclose(m.normals[top], np.tile([0.0, 1.0, 0.0], (top.sum(), 1)),
                               atol=1e-5)
    np.testing.assert_allclose(m.normals[bottom],
                               np.tile([0.0, -1.0, 0.0], (bottom.sum(), 1)), atol=1e-5)


def test_teapot_normals_match_finite_differences():
    # analytic Bezier normals vs the area-weighted average of the adjacent face normals
    m = teapot(16)
    p = m.positions.astype(np.float64)
    fn = face_normals(m)
    acc = np.zeros_like(p)
    for k in range(3):
        np.add.at(acc, m.faces[:, k], fn)
    acc /= np.linalg.norm(acc, axis=1, keepdims=True)
    cos = np.einsum("ij,ij->i", acc, m.normals)
    assert np.median(cos) > 0.999
    assert (cos > 0.9).mean() > 0.99


def test_registry():
    assert set(SHAPES) == {"sphere", "cube", "plane", "torus", "cylinder", "cone", "teapot"}
    for name, fn in SHAPES.items():
        m = make_shape(name)
        assert isinstance(m, Mesh)
        assert len(m.faces) == len(fn().faces)


def test_make_primitive_segments():
    m = make_shape("sphere", segments=[64, 32], radius=1)
    assert len(m.faces) == 2 * 64 * 31
    assert len(make_shape("sphere", segments=[10]).faces) == 2 * 10 * 31
    assert len(make_shape("torus", segments=[10, 6]).faces) == 2 * 10 * 6
    assert len(make_shape("cylinder", segments=[10, 3], caps=False).faces) == 60
    assert len(make_shape("cone", segments=[10, 2], caps=False).faces) == 30
    assert len(make_shape("plane", segments=[3]).faces) == 18
    assert len(make_shape("plane", segments=[3, 2]).faces) == 12
    assert len(make_shape("teapot", segments=[4]).faces) == 992
    assert len(make_shape("Teapot", subdivision=4, size=2).faces) == 992


@pytest.mark.parametrize(
    ("name", "params", "match"),
    [
        ("dodecahedron", {}, "expected one of: cone, cube, cylinder, plane, sphere, teapot"),
        ("sphere", {"slices": 2}, "slices must be an integer >= 3"),
        ("sphere", {"stacks": 1}, "stacks must be an integer >= 2"),
        ("sphere", {"slices": 3.5}, "slices must be an integer"),
        ("sphere", {"slices": "8"}, "slices must be an integer"),
        ("sphere", {"slices": True}, "slices must be an integer"),
        ("sphere", {"radius": 0}, "radius must be a positive"),
        ("sphere", {"radius": -1.0}, "radius must be a positive"),
        ("sphere", {"radius": float("nan")}, "radius must be a positive"),
        ("sphere", {"radius": "big"}, "radius must be a positive"),
        ("sphere", {"segments": [8, 4, 2]}, r"segments must be \[slices, stacks\]"),
        ("sphere", {"segments": [8], "slices": 8}, "either 'segments' or 'slices'"),
        ("sphere", {"colour": "red"}, "unknown parameter"),
        ("cylinder", {"stacks": 0}, "stacks must be an integer >= 1"),
        ("cylinder", {"height": 0}, "height must be a positive"),
        ("cone", {"slices": 2}, "slices must be an integer >= 3"),
        ("cone", {"segments": [8, 0]}, "stacks must be an integer >= 1"),
        ("torus", {"minor_radius": 1.0}, "minor_radius must be smaller"),
        ("torus", {"segments": [2, 8]}, "segments"),
        ("torus", {"segments": [8, 8, 8]}, r"\[major, minor\]"),
        ("plane", {"divisions": 0}, "divisions must be an integer >= 1"),
        ("plane", {"size": (1.0, -1.0)}, "size"),
        ("cube", {"size": -2}, "size must be a positive"),
        ("cube", {"segments": [2]}, "cube takes no 'segments'"),
        ("teapot", {"subdivision": 0}, "subdivision must be an integer >= 1"),
        ("teapot", {"segments": [4, 4]}, "teapot segments must be"),
        ("teapot", {"size": 0}, "size must be a positive"),
    ],
)
def test_make_primitive_errors(name, params, match):
    with pytest.raises(InputError, match=match):
        make_shape(name, **params)


def test_direct_calls_validate_too():
    with pytest.raises(InputError):
        sphere(slices=2)
    with pytest.raises(InputError):
        teapot(subdivision=1.5)
