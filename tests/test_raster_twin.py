"""`phong.raster.rasterize` against its plain NumPy twin, `tests/reference/raster.py`.

The twin implements the documented conventions independently (viewport, 1/256 snapping,
integer edge functions, top-left rule, GL_LESS in draw order, perspective-correct
barycentrics, Sutherland-Hodgman clipping); triangles fully inside the frustum must match
it exactly (face id) or to float rounding (depth, barycentrics). Clipped triangles are also
checked against analytic ray casts, with a tolerance of one sample around the clipped edges.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from reference import raster as ref

from phong.errors import InputError
from phong.raster import Fragments, rasterize

pytestmark = pytest.mark.nojit  # fast enough for CI's NUMBA_DISABLE_JIT=1 run

CULLS = ("none", "back", "front", "front_and_back")
SIZES = [(17, 13), (64, 64), (100, 37), (130, 70), (1, 1), (1, 29), (65, 2)]
F32_ULP1 = float(np.spacing(np.float32(1.0)))


# ----------------------------------------------------------------------------- helpers


def window_to_clip(xw, yw, z_ndc, w, width, height):
    """Clip coordinates of window positions (samples, y up), NDC depth, clip w."""
    xw, yw, z_ndc, w = (np.broadcast_to(np.asarray(a, dtype=np.float64), np.shape(xw))
                        for a in (xw, yw, z_ndc, w))
    x = (xw / width * 2.0 - 1.0) * w
    y = (yw / height * 2.0 - 1.0) * w
    return np.stack([x, y, z_ndc * w, w], axis=-1)


def random_scene(rng, n, width, height, w_range=(0.5, 3.0), margin=0.3, shared=False):
    """n random triangles fully inside the frustum (perspective: random w per vertex)."""
    nv = 3 * n
    xy = rng.uniform(-1.0 - margin, 1.0 + margin, (nv, 2))
    z = rng.uniform(-0.99, 0.99, nv)
    w = rng.uniform(*w_range, nv)
    clip = np.column_stack([xy[:, 0] * w, xy[:, 1] * w, z * w, w])
    faces = np.arange(nv).reshape(n, 3)
    if shared:  # reuse vertices (shared edges, repeated indices, both windings)
        faces = rng.integers(0, nv, (n, 3))
    return clip, faces


def lattice_scene(rng, n, width, height):
    """Vertices on the half-sample lattice (sample centres and pixel edges), exact w."""
    nv = 3 * n
    xw = rng.integers(-4, 2 * width + 5, nv) / 2.0
    yw = rng.integers(-4, 2 * height + 5, nv) / 2.0
    z = rng.choice(np.linspace(-0.9, 0.9, 7), nv)  # many exact depth ties
    w = rng.choice([0.5, 1.0, 2.0, 4.0], nv)
    clip = window_to_clip(xw, yw, z, w, width, height)
    faces = rng.integers(0, nv, (n, 3))
    return clip, faces


def mismatch_report(k: Fragments, f):
    bad = k.face_id != f
    where = list(zip(*np.nonzero(bad), strict=True))[:5]
    return (f"{int(bad.sum())} face_id mismatches at (row, col) {where}; "
            f"kernel {k.face_id[bad][:5]}, ref {f[bad][:5]}")


def assert_twin(clip, faces, width, height, cull="none", front_ccw=True, depth_tol=1e-6,
                bary_tol=1e-4):
    """Kernel == reference: face id everywhere, depth and barycentrics where covered.

    A face-id difference is accepted only where it is a float rounding tie: the two faces'
    reference depths at that sample within 2 float32 ulps (the kernel may contract/reassociate
    the depth sum); none has been seen, the count is returned.
    """
    k = rasterize(clip, faces, width, height, cull=cull, front_ccw=front_ccw)
    f, d, b = ref.rasterize(clip, faces, width, height, cull=cull, front_ccw=front_ccw)
    assert k.face_id.shape == (height, width) and k.face_id.dtype == np.int32
    assert k.depth.shape == (height, width) and k.depth.dtype == np.float32
    assert k.bary.shape == (height, width, 3) and k.bary.dtype == np.float32
    bad = k.face_id != f
    if bad.any():
        faces = np.asarray(faces)
        for r, c in zip(*np.nonzero(bad), strict=True):
            depths = []
            for face in (k.face_id[r, c], f[r, c]):
                if face < 0:
                    depths.append(1.0)
                    continue
                _, dd, _ = ref.rasterize(clip, faces[face:face + 1], width, height, cull,
                                         front_ccw)
                depths.append(float(dd[r, c]))
            assert abs(depths[0] - depths[1]) <= 2 * F32_ULP1, mismatch_report(k, f)
    same = ~bad
    cov = same & (f >= 0)
    np.testing.assert_allclose(k.depth[same], d[same], rtol=0, atol=depth_tol)
    assert (k.depth[f < 0] == 1.0).all() or bad.any()
    np.testing.assert_allclose(k.bary[cov], b[cov], rtol=0, atol=bary_tol)
    return k, (f, d, b), int(bad.sum())


def sample_centres(width, height):
    """Window x, y of every sample, arrays (H, W) in output order (top row first)."""
    xs = np.arange(width) + 0.5
    ys = (np.arange(height) + 0.5)[::-1]
    return np.meshgrid(xs, ys)


def ray_cast(clip_tri, width, height):
    """Analytic visibility of one triangle (3, 4) at every sample centre.

    Solves sum t_k V_k = P with P projecting onto the sample (x = xs w, y = ys w) and
    sum t_k = 1. Covered: all t_k >= 0 and P inside near/far (so w > 0, in front of the eye).
    Returns (covered (H, W) bool, t (H, W, 3), window depth (H, W)).
    """
    V = np.asarray(clip_tri, dtype=np.float64)
    gx, gy = sample_centres(width, height)
    xs = gx / width * 2 - 1
    ys = gy / height * 2 - 1
    A = np.empty(xs.shape + (3, 3))
    A[..., 0, :] = V[:, 0] - xs[..., None] * V[:, 3]
    A[..., 1, :] = V[:, 1] - ys[..., None] * V[:, 3]
    A[..., 2, :] = 1.0
    # a ray parallel to the triangle's plane (its horizon) never hits it
    ok = np.abs(np.linalg.det(A)) > 1e-12 * np.abs(V).max() ** 2
    A[~ok] = np.eye(3)
    rhs = np.broadcast_to(np.array([0.0, 0.0, 1.0]), xs.shape + (3,))
    t = np.linalg.solve(A, rhs[..., None])[..., 0]
    P = t @ V
    covered = (t >= 0).all(axis=-1) & (P[..., 2] >= -P[..., 3]) & (P[..., 2] <= P[..., 3])
    covered &= ok
    covered &= P[..., 3] > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        z = (P[..., 2] / P[..., 3] + 1) / 2
    return covered, t, z


def near_edges(poly_list, width, height, mask, dist=1.0):
    """Of the samples in `mask`, those within `dist` samples of an edge of a polygon."""
    gx, gy = sample_centres(width, height)
    near = np.zeros(mask.shape, dtype=bool)
    for poly in poly_list:
        if len(poly):
            near |= ref.distance_to_polygon_edges(poly, gx, gy) <= dist
    return mask & near


def snap_depth_tol(z, mask):
    """Depth tolerance against an exact (unsnapped) plane z over the samples in `mask`.

    Snapping moves each vertex by up to 1/512 sample per axis, which tilts the interpolated
    plane by up to (|dz/dx| + |dz/dy|) / 512 inside the triangle; twice that, plus float32.
    """
    gx, gy = sample_centres(*z.shape[::-1])
    A = np.column_stack([gx[mask], gy[mask], np.ones(int(mask.sum()))])
    (a, b, _), *_ = np.linalg.lstsq(A, z[mask], rcond=None)
    return 2e-6 + (abs(a) + abs(b)) / 256


def perspective(fov_y, aspect, near, far):
    f = 1.0 / math.tan(math.radians(fov_y) / 2.0)
    m = np.zeros((4, 4))
    m[0, 0] = f / aspect
    m[1, 1] = f
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2.0 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def eye_to_clip(eye_pts, proj):
    p = np.asarray(eye_pts, dtype=np.float64)
    return np.column_stack([p, np.ones(len(p))]) @ proj.T


# ------------------------------------------------------------- the reference, by hand


def test_reference_itself_on_hand_computed_cases():
    W, H = 8, 6
    # a square with edges on pixel edges covers exactly its pixels
    sq = window_to_clip(np.array([2, 5, 5, 2.0]), np.array([1, 1, 4, 4.0]), 0.0, 1.0, W, H)
    f, _, _ = ref.rasterize(sq, [[0, 1, 2], [0, 2, 3]], W, H)
    expect = np.full((H, W), -1)
    expect[H - 4:H - 1, 2:5] = 0
    assert ((f >= 0) == (expect >= 0)).all()
    # through sample centres: in window space (y up) left and bottom edges are in, right
    # and top ones out (the image's top-left rule, and Mesa's)
    sq = window_to_clip(np.array([2.5, 5.5, 5.5, 2.5]), np.array([1.5, 1.5, 4.5, 4.5]), 0.0,
                        1.0, W, H)
    f, _, _ = ref.rasterize(sq, [[0, 1, 2], [0, 2, 3]], W, H)
    cols = np.nonzero((f >= 0).any(axis=0))[0]
    rows_up = H - 1 - np.nonzero((f >= 0).any(axis=1))[0]
    assert list(cols) == [2, 3, 4] and sorted(rows_up) == [1, 2, 3]
    assert (f >= 0).sum() == 9
    # the diagonal x = y through sample centres belongs to exactly one of the two halves
    assert (f == 0).sum() + (f == 1).sum() == 9
    # depth is the plane, barycentrics the affine ones for w = 1
    tri = window_to_clip(np.array([0.0, 8, 0]), np.array([0.0, 0, 6]),
                         np.array([-0.5, 0.5, 0.25]), 1.0, W, H)
    f, d, b = ref.rasterize(tri, [[0, 1, 2]], W, H)
    gx, gy = sample_centres(W, H)
    b1, b2 = gx / 8, gy / 6
    cov = f == 0
    assert cov.sum() > 0
    np.testing.assert_allclose(b[cov][:, 1], b1[cov], atol=1e-6)
    np.testing.assert_allclose(b[cov][:, 2], b2[cov], atol=1e-6)
    z_ndc = -0.5 + b1 * 1.0 + b2 * 0.75
    np.testing.assert_allclose(d[cov], ((z_ndc + 1) / 2)[cov], atol=1e-6)


# --------------------------------------------------------------- 1. random scenes


@pytest.mark.parametrize("width,height", SIZES)
@pytest.mark.parametrize("seed", range(25))
def test_random_scenes_match_reference(seed, width, height):
    rng = np.random.default_rng(1000 * seed + width * 7 + height)
    n = int(rng.integers(1, 41))
    clip, faces = random_scene(rng, n, width, height, shared=seed % 3 == 2)
    assert_twin(clip, faces, width, height)


@pytest.mark.parametrize("width,height", [(16, 8), (64, 64), (100, 37), (129, 65), (1, 40)])
@pytest.mark.parametrize("seed", range(15))
def test_lattice_scenes_match_reference_exactly(seed, width, height):
    """Vertices on sample centres / pixel edges: edge values of exactly 0 and depth ties."""
    rng = np.random.default_rng(seed * 31 + width)
    clip, faces = lattice_scene(rng, int(rng.integers(1, 60)), width, height)
    assert_twin(clip, faces, width, height)


@settings(max_examples=150, deadline=None)
@given(data=st.data())
def test_hypothesis_triangles_match_reference(data):
    width, height = data.draw(st.sampled_from([(17, 13), (64, 64), (100, 37), (70, 130)]))
    n = data.draw(st.integers(1, 8))
    coord = st.one_of(st.floats(-1.5, 1.5, allow_nan=False),
                      st.integers(-8, 8).map(lambda k: k / 4.0))
    verts = data.draw(st.lists(st.tuples(coord, coord, st.floats(-0.99, 0.99),
                                         st.sampled_from([0.5, 1.0, 1.7, 3.0])),
                               min_size=3 * n, max_size=3 * n))
    v = np.array(verts, dtype=np.float64)
    clip = np.column_stack([v[:, 0] * v[:, 3], v[:, 1] * v[:, 3], v[:, 2] * v[:, 3], v[:, 3]])
    cull = data.draw(st.sampled_from(CULLS))
    front_ccw = data.draw(st.booleans())
    assert_twin(clip, np.arange(3 * n).reshape(n, 3), width, height, cull, front_ccw)


def test_many_triangles_equal_depth_first_drawn_wins():
    """Hundreds of overlapping triangles at one depth across tiles and binning chunks."""
    rng = np.random.default_rng(7)
    width, height = 200, 150
    n = 600
    xw = rng.uniform(-20, width + 20, (n, 1)) + rng.uniform(-40, 40, (n, 3))
    yw = rng.uniform(-20, height + 20, (n, 1)) + rng.uniform(-40, 40, (n, 3))
    clip = window_to_clip(xw.ravel(), yw.ravel(), 0.25, 1.0, width, height)
    faces = np.arange(3 * n).reshape(n, 3)
    k, (f, _, _), _ = assert_twin(clip, faces, width, height)
    assert (k.face_id == f).all()
    # the winner at every sample is the lowest-numbered face covering it
    first = np.full((height, width), n)
    for tri in ref.setup(clip, faces, width, height):
        first = np.where(ref.coverage_mask(tri, width, height), np.minimum(first, tri.face),
                         first)
    assert (k.face_id == np.where(first == n, -1, first)).all()


# ------------------------------------------------------- 2. shared edges: watertight


def grid_mesh(rng, width, height, nx, ny, mode, mixed_winding=False):
    """A triangulated grid covering the screen (and beyond); vertices per `mode`."""
    xs = np.linspace(-1.5, width + 1.5, nx + 1)
    ys = np.linspace(-1.5, height + 1.5, ny + 1)
    X, Y = np.meshgrid(xs, ys)
    inner = np.zeros(X.shape, dtype=bool)
    inner[1:-1, 1:-1] = True
    if mode == "centres":
        X = np.where(inner, np.floor(X) + 0.5, X)
        Y = np.where(inner, np.floor(Y) + 0.5, Y)
    elif mode == "edges":
        X = np.where(inner, np.round(X), X)
        Y = np.where(inner, np.round(Y), Y)
    elif mode == "random":
        X = X + np.where(inner, rng.uniform(-0.3, 0.3, X.shape), 0) * (xs[1] - xs[0])
        Y = Y + np.where(inner, rng.uniform(-0.3, 0.3, Y.shape), 0) * (ys[1] - ys[0])
    elif mode == "subsample":  # on the 1/256 lattice, so many snapped edges hit centres
        X = np.where(inner, np.round(X * 4) / 4, X)
        Y = np.where(inner, np.round(Y * 4) / 4, Y)
    idx = np.arange((nx + 1) * (ny + 1)).reshape(ny + 1, nx + 1)
    faces = []
    for j in range(ny):
        for i in range(nx):
            a, b, c, d = idx[j, i], idx[j, i + 1], idx[j + 1, i + 1], idx[j + 1, i]
            tris = [(a, b, c), (a, c, d)] if rng.random() < 0.5 else [(a, b, d), (b, c, d)]
            for t in tris:
                faces.append(t[::-1] if mixed_winding and rng.random() < 0.5 else t)
    return X.ravel(), Y.ravel(), np.array(faces)


def fan_mesh(cx, cy, radius, n, phase=0.0):
    """A fan of n triangles around (cx, cy) (window samples): vertex 0 is the centre."""
    ang = phase + 2 * np.pi * np.arange(n) / n
    xw = np.concatenate([[cx], cx + radius * np.cos(ang)])
    yw = np.concatenate([[cy], cy + radius * np.sin(ang)])
    faces = np.array([[0, 1 + k, 1 + (k + 1) % n] for k in range(n)])
    return xw, yw, faces


def check_watertight(xw, yw, faces, width, height, region=None, w=1.0):
    """Each triangle alone (reference and kernel): disjoint sets whose union is `region`
    (everything by default); all drawn at once with distinct depths: the owner everywhere."""
    faces = np.asarray(faces)
    n = len(faces)
    owner = np.full((height, width), -1)
    count = np.zeros((height, width), dtype=int)
    clip0 = window_to_clip(xw, yw, 0.0, w, width, height)
    for i in range(n):
        mref = ref.rasterize(clip0, faces[i:i + 1], width, height)[0] == 0
        mker = rasterize(clip0, faces[i:i + 1], width, height).face_id == 0
        assert (mref == mker).all(), f"face {i}: kernel and reference coverage differ"
        count += mref
        owner[mref] = i
    assert count.max() <= 1, f"{int((count > 1).sum())} samples drawn twice"
    union = count == 1
    if region is None:
        region = np.ones((height, width), dtype=bool)
    assert (union == region).all(), f"{int((region & ~union).sum())} gaps"
    # all at once, distinct constant depths rising and falling with draw order: over-draw
    # (a sample drawn by two triangles) would show the nearer one instead of the owner
    for order in (1, -1):
        z = order * np.linspace(-0.9, 0.9, n)
        clip = np.concatenate([window_to_clip(xw[faces[i]], yw[faces[i]], z[i], w, width,
                                              height) for i in range(n)])
        flat = np.arange(3 * n).reshape(n, 3)
        k = rasterize(clip, flat, width, height)
        assert (k.face_id == owner).all()
        f, d, _ = ref.rasterize(clip, flat, width, height)
        assert (f == owner).all()
        np.testing.assert_allclose(k.depth, d, atol=1e-6)


@pytest.mark.parametrize("mode", ["centres", "edges", "random", "subsample"])
@pytest.mark.parametrize("width,height,nx,ny", [(16, 16, 4, 4), (32, 20, 8, 5),
                                                 (70, 66, 5, 7)])
@pytest.mark.parametrize("mixed", [False, True])
def test_grid_mesh_covers_every_sample_once(mode, width, height, nx, ny, mixed):
    rng = np.random.default_rng(nx * 100 + ny + width)
    xw, yw, faces = grid_mesh(rng, width, height, nx, ny, mode, mixed_winding=mixed)
    check_watertight(xw, yw, faces, width, height)


@pytest.mark.parametrize("cx,cy", [(8.5, 8.5), (8.0, 8.0), (7.25, 9.75), (0.5, 15.5)])
@pytest.mark.parametrize("n,phase", [(8, 0.0), (12, 0.0), (7, 0.3), (16, np.pi / 16)])
def test_fan_covers_every_sample_once(cx, cy, n, phase):
    """Spokes from a centre on a sample centre / pixel corner at 0, 45, 90 degrees pass
    through rows, columns and diagonals of sample centres exactly."""
    xw, yw, faces = fan_mesh(cx, cy, 60.0, n, phase)
    check_watertight(xw, yw, faces, 16, 16)


@pytest.mark.parametrize("shift", [0.0, 0.5, 0.25])
def test_polygon_fan_equals_other_triangulation(shift):
    """A convex octagon on the lattice, fanned around an inner vertex and from a corner:
    the covered set is the polygon's (set by its boundary edges), whatever the triangulation."""
    W = H = 14
    ox = np.array([4, 8, 11, 11, 8, 4, 1, 1], dtype=float) + shift
    oy = np.array([1, 1, 4, 8, 11, 11, 8, 4], dtype=float) + shift
    xw = np.concatenate([[6.0 + shift], ox])
    yw = np.concatenate([[6.0 + shift], oy])
    around = np.array([[0, 1 + k, 1 + (k + 1) % 8] for k in range(8)])
    corner = np.array([[1, 1 + k, 2 + k] for k in range(1, 7)])
    region = np.zeros((H, W), dtype=bool)
    clip = window_to_clip(xw, yw, 0.0, 1.0, W, H)
    for i in range(len(corner)):
        m = ref.rasterize(clip, corner[i:i + 1], W, H)[0] == 0
        assert not (region & m).any()
        region |= m
    assert 60 < region.sum() < 120
    check_watertight(xw, yw, around, W, H, region=region)
    check_watertight(xw, yw, corner, W, H, region=region)


def test_shared_edges_with_perspective_w():
    """Watertight also with per-vertex w (the same window positions, different w)."""
    rng = np.random.default_rng(3)
    W, H = 40, 30
    xw, yw, faces = grid_mesh(rng, W, H, 6, 5, "random", mixed_winding=True)
    w = rng.uniform(0.5, 3.0, xw.shape)
    clip = window_to_clip(xw, yw, rng.uniform(-0.9, 0.9, xw.shape), w, W, H)
    count = np.zeros((H, W), dtype=int)
    for i in range(len(faces)):
        count += rasterize(clip, faces[i:i + 1], W, H).face_id == 0
    assert (count == 1).all()
    assert_twin(clip, faces, W, H)


# ------------------------------------------------------------------- 3. culling


@pytest.mark.parametrize("front_ccw", [True, False])
@pytest.mark.parametrize("cull", CULLS)
def test_cull_modes_single_triangle(cull, front_ccw):
    W, H = 16, 12
    ccw = window_to_clip(np.array([2.0, 14, 3]), np.array([1.0, 2, 11]), 0.1, 1.0, W, H)
    cw = ccw[[0, 2, 1]]
    for verts, is_ccw in ((ccw, True), (cw, False)):
        front = is_ccw == front_ccw
        drawn = {"none": True, "back": front, "front": not front, "front_and_back": False}
        k = rasterize(verts, [[0, 1, 2]], W, H, cull=cull, front_ccw=front_ccw)
        assert ((k.face_id == 0).any()) == drawn[cull]
        assert ((k.face_id == -1) | (k.face_id == 0)).all()
        if not drawn[cull]:
            assert (k.depth == 1.0).all()
    # winding does not change coverage or barycentrics of the original vertices
    a = rasterize(ccw, [[0, 1, 2]], W, H)
    b = rasterize(cw, [[0, 1, 2]], W, H)
    assert (a.face_id == b.face_id).all()
    np.testing.assert_allclose(a.bary, b.bary[..., [0, 2, 1]], atol=1e-6)


@pytest.mark.parametrize("front_ccw", [True, False])
@pytest.mark.parametrize("cull", CULLS)
@pytest.mark.parametrize("seed", range(3))
def test_cull_modes_random_scenes(cull, front_ccw, seed):
    rng = np.random.default_rng(seed + 77)
    width, height = [(17, 13), (100, 37), (64, 64)][seed]
    clip, faces = random_scene(rng, 40, width, height, shared=True)
    assert_twin(clip, faces, width, height, cull, front_ccw)
    clip, faces = lattice_scene(rng, 40, width, height)
    assert_twin(clip, faces, width, height, cull, front_ccw)


def test_cull_front_and_back_union_is_none():
    rng = np.random.default_rng(5)
    clip, faces = random_scene(rng, 30, 64, 48)
    none = rasterize(clip, faces, 64, 48).face_id >= 0
    back = rasterize(clip, faces, 64, 48, cull="back").face_id >= 0
    front = rasterize(clip, faces, 64, 48, cull="front").face_id >= 0
    assert (none == (back | front)).all()
    assert not (rasterize(clip, faces, 64, 48, cull="front_and_back").face_id >= 0).any()
    flipped = rasterize(clip, faces, 64, 48, cull="back", front_ccw=False)
    assert (flipped.face_id == rasterize(clip, faces, 64, 48, cull="front").face_id).all()


# ----------------------------------------------------- 4. crossing the near plane

NEAR_CASES = {
    # eye-space triangles (camera looks down -z), at least one vertex behind the eye
    "one_behind": [[-2.0, -1.0, -4.0], [2.5, -0.5, -6.0], [0.3, 1.0, 2.0]],
    "two_behind": [[-1.0, -0.8, -3.0], [3.0, 0.5, 1.0], [-2.0, 1.5, 4.0]],
    "ground_plane": [[-30.0, -1.0, 20.0], [30.0, -1.0, 20.0], [0.0, -1.0, -40.0]],
    "through_near_only": [[-1.0, -1.0, -0.2], [1.0, -1.0, -3.0], [0.0, 1.0, -0.05]],
    "crosses_far_too": [[-3.0, -1.0, 1.0], [4.0, -1.5, -40.0], [0.0, 2.0, -8.0]],
}


CLIP_CASES = {
    # given in clip space: a vertex at infinity (w = 0) in the +y direction
    "vertex_at_infinity": [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.6, 0.2, 1.0], [0.1, 0.3, 0.0, 0.0]],
    # w = 0 with z < 0: outside the near plane, the triangle is clipped short of it
    "w_zero_outside_near": [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.6, 0.2, 1.0], [0.1, 0.3, -0.2, 0.0]],
}


@pytest.mark.parametrize("case", list(NEAR_CASES) + list(CLIP_CASES))
@pytest.mark.parametrize("width,height", [(64, 48), (100, 37)])
def test_near_plane_crossing(case, width, height):
    if case in NEAR_CASES:
        proj = perspective(60.0, width / height, 0.5, 20.0)
        clip = eye_to_clip(np.array(NEAR_CASES[case]), proj)
        assert (clip[:, 3] < 0).any() or (clip[:, 2] < -clip[:, 3]).any()
    else:
        clip = np.array(CLIP_CASES[case])
    faces = [[0, 1, 2]]
    k = rasterize(clip, faces, width, height)
    f, d, b = ref.rasterize(clip, faces, width, height)
    drawn = k.face_id == 0
    assert drawn.sum() > 0 and ((k.face_id == 0) | (k.face_id == -1)).all()
    # nothing from behind the eye: the interpolated point lies between near and far planes
    P = k.bary[drawn].astype(np.float64) @ clip
    assert (P[:, 3] > 0).all()
    assert (P[:, 2] >= -P[:, 3] * (1 + 1e-4)).all() and (P[:, 2] <= P[:, 3] * (1 + 1e-4)).all()
    np.testing.assert_allclose(k.bary[drawn].sum(axis=1), 1.0, atol=1e-5)
    assert (k.bary[drawn] >= -1e-4).all()
    assert ((k.depth >= 0) & (k.depth <= 1)).all()
    # coverage: the reference and an analytic ray cast, except within a sample of an edge
    polys = ref.clipped_window_polygons(clip, faces, width, height)
    vs_ref = drawn != (f == 0)
    cast, t, z = ray_cast(clip[faces[0]], width, height)
    vs_cast = drawn != cast
    for name, diff in (("reference", vs_ref), ("ray cast", vs_cast)):
        far_from_edge = diff & ~near_edges(polys, width, height, diff)
        assert not far_from_edge.any(), f"{name}: {int(far_from_edge.sum())} samples differ"
    both = drawn & (f == 0)
    np.testing.assert_allclose(k.depth[both], d[both], atol=1e-6)
    np.testing.assert_allclose(k.bary[both], b[both], atol=1e-4)
    agree = drawn & cast
    np.testing.assert_allclose(k.depth[agree], z[agree], atol=snap_depth_tol(z, agree))
    np.testing.assert_allclose(k.bary[agree], t[agree], atol=2e-3)
    print(f"near[{case} {width}x{height}]: {int(drawn.sum())} drawn; differ from reference "
          f"{int(vs_ref.sum())}, from ray cast {int(vs_cast.sum())} (all within 1 sample of "
          "a clipped edge)")


def test_triangle_behind_the_eye_draws_nothing():
    """The mirror image (-V) of an on-screen triangle lies behind the eye: x/w, y/w are
    on screen but w < 0, so dividing without clipping would draw it; nothing must be drawn."""
    rng = np.random.default_rng(2)
    clip, faces = random_scene(rng, 20, 48, 32, margin=0.0)
    assert (rasterize(clip, faces, 48, 32).face_id >= 0).any()
    for cull in CULLS:
        k = rasterize(-clip, faces, 48, 32, cull=cull)
        assert (k.face_id == -1).all() and (k.depth == 1.0).all()
        assert (ref.rasterize(-clip, faces, 48, 32, cull=cull)[0] == -1).all()


def test_near_plane_clipped_scene_matches_reference():
    """Random triangles across the near and far planes, through a perspective projection."""
    rng = np.random.default_rng(11)
    width, height = 80, 60
    proj = perspective(70.0, width / height, 0.5, 30.0)
    n = 40
    centre = rng.uniform([-3, -3, -12], [3, 3, 1], (n, 1, 3))
    eye = (centre + rng.uniform(-4, 4, (n, 3, 3))).reshape(-1, 3)
    clip = eye_to_clip(eye, proj)
    faces = np.arange(3 * n).reshape(n, 3)
    k = rasterize(clip, faces, width, height)
    f, d, b = ref.rasterize(clip, faces, width, height)
    diff = k.face_id != f
    polys = ref.clipped_window_polygons(clip, faces, width, height)
    assert not (diff & ~near_edges(polys, width, height, diff)).any()
    same = ~diff & (f >= 0)
    np.testing.assert_allclose(k.depth[same], d[same], atol=1e-6)
    np.testing.assert_allclose(k.bary[same], b[same], atol=1e-3)
    P = np.einsum("hwk,hwkc->hwc", k.bary.astype(np.float64),
                  clip[faces[np.maximum(k.face_id, 0)]])
    assert (P[k.face_id >= 0][:, 3] > 0).all()


# -------------------------------------------------- 5. far larger than the screen


@pytest.mark.parametrize("size", [1e4, 1e7])
@pytest.mark.parametrize("width,height", [(64, 64), (100, 37), (17, 13), (300, 200)])
@pytest.mark.parametrize("gradient", ["gentle", "steep"])
def test_huge_triangle_covers_everything_with_plane_depth(size, width, height, gradient):
    """Vertices at NDC +-size (w = 1): guard-band (and, steep, near/far) clipping."""
    ndc = np.array([[-size, -size], [size, -size], [0.0, size]])
    if gradient == "gentle":  # the vertices stay inside near/far: only the guard band clips
        a, b, c = 0.3 / size, -0.2 / size, 0.1
        tol = 1e-6
    else:  # depth leaves [-1, 1] a few NDC units off screen: near/far clip as well
        a, b, c = 0.3, -0.2, 0.1
        tol = 5e-5
    clip = np.column_stack([ndc, a * ndc[:, 0] + b * ndc[:, 1] + c, np.ones(3)])
    for faces in ([[0, 1, 2]], [[0, 2, 1]]):
        k = rasterize(clip, faces, width, height)
        assert (k.face_id == 0).all()
        gx, gy = sample_centres(width, height)
        xs, ys = gx / width * 2 - 1, gy / height * 2 - 1
        z = (a * xs + b * ys + c + 1) / 2
        np.testing.assert_allclose(k.depth, z, rtol=0, atol=tol)
        f, d, _ = ref.rasterize(clip, faces, width, height)
        assert (f == 0).all()
        np.testing.assert_allclose(k.depth, d, rtol=0, atol=1e-6)
        # barycentrics: affine (w = 1), x = sum b_k x_k
        np.testing.assert_allclose(k.bary.sum(axis=2), 1.0, atol=1e-5)


@pytest.mark.parametrize("width,height", [(32768, 1), (1, 32768), (1, 1)])
def test_extreme_sizes(width, height):
    """The largest grids (guard band 2) and a single sample, small and huge triangles."""
    rng = np.random.default_rng(width)
    clip, faces = random_scene(rng, 30, width, height)
    assert_twin(clip, faces, width, height)
    for size in (1e4, 1e7):
        ndc = np.array([[-size, -size], [size, -size], [0.0, size]])
        clip = np.column_stack([ndc, 0.3 * ndc[:, 0] / size, np.ones(3)])
        k, _, _ = assert_twin(clip, [[0, 1, 2]], width, height)
        assert (k.face_id == 0).all()


def test_huge_ground_plane_perspective():
    """A ground triangle 2e4 wide under a perspective camera (through the eye's plane)."""
    width, height = 96, 64
    near, far = 0.5, 1e3
    proj = perspective(60.0, width / height, near, far)
    eye = np.array([[-1e4, -1.0, 1e4], [1e4, -1.0, 1e4], [0.0, -1.0, -1e4]])
    clip = eye_to_clip(eye, proj)
    faces = [[0, 1, 2]]
    k = rasterize(clip, faces, width, height)
    cast, t, z = ray_cast(clip[0:3], width, height)
    polys = ref.clipped_window_polygons(clip, faces, width, height)
    drawn = k.face_id == 0
    diff = drawn != cast
    assert cast.sum() > width * height // 3
    assert not (diff & ~near_edges(polys, width, height, diff)).any()
    agree = drawn & cast
    np.testing.assert_allclose(k.depth[agree], z[agree], atol=1e-4)
    assert_twin(clip, faces, width, height, bary_tol=1e-3)


# ------------------------------------------------------------------- 6. degenerate


def test_degenerate_triangles_draw_nothing():
    W, H = 32, 24

    def c(x, y, z=0.0):
        return window_to_clip(np.array(x, float), np.array(y, float), z, 1.0, W, H)

    cases = {
        "repeated_index": (c([3, 20, 10], [3, 5, 18]), [[0, 0, 1]]),
        "repeated_vertex": (c([3, 3, 10], [3, 3, 18]), [[0, 1, 2]]),
        "all_same": (c([5.5, 5.5, 5.5], [5.5, 5.5, 5.5]), [[0, 1, 2]]),
        "collinear": (c([1, 10, 25], [1, 7, 17]), [[0, 1, 2]]),
        "collinear_centres": (c([0.5, 10.5, 20.5], [2.5, 12.5, 22.5]), [[0, 1, 2]]),
        "collinear_horizontal": (c([0.5, 12.5, 30.5], [4.5, 4.5, 4.5]), [[0, 1, 2]]),
        "snaps_to_zero_area": (c([2.0, 30.0, 16.0], [3.0, 3.0, 3.0 + 1e-3]), [[0, 1, 2]]),
        "snaps_to_line": (c([2.0, 30.0, 16.0 + 4e-4], [3.0, 17.0, 10.0]), [[0, 1, 2]]),
    }
    for name, (clip, faces) in cases.items():
        for cull in CULLS:
            k = rasterize(clip, faces, W, H, cull=cull)
            assert (k.face_id == -1).all(), name
            assert (k.depth == 1.0).all(), name
            f, _, _ = ref.rasterize(clip, faces, W, H, cull=cull)
            assert (f == -1).all(), name
    # mixed with a real triangle, which is drawn exactly as if alone
    real = c([2, 30, 8], [1, 4, 22], 0.2)
    clip = np.concatenate([real] + [cl for cl, _ in cases.values()])
    faces, base = [[0, 1, 2]], 3
    for cl, fc in cases.values():
        faces.append(list(np.asarray(fc[0]) + base))
        base += len(cl)
    k = rasterize(clip, faces, W, H)
    alone = rasterize(real, [[0, 1, 2]], W, H)
    assert (k.face_id == alone.face_id).all() and (k.depth == alone.depth).all()
    assert_twin(clip, faces, W, H)


def test_vertex_at_clip_origin_draws_nothing():
    """w = 0 at (0, 0, 0, 0) passes every clip plane; the triangle projects onto a segment
    (any homogeneous point s V1 + t V2 projects onto the line V1 V2), so nothing is drawn."""
    W = H = 16
    for clip in (np.array([[0, 0, 0, 0], [1, 0, 0.5, 1], [0, 1, 0.5, 1.0]]),
                 np.array([[0.2, 0.1, 0.3, 1.0], [-0.2, -0.1, -0.3, -1.0],
                           [0.5, -0.5, 0.2, 1.0]])):  # an edge through the clip origin
        k = rasterize(clip, [[0, 1, 2]], W, H)
        assert (k.face_id == -1).all()
        assert np.isfinite(k.depth).all() and np.isfinite(k.bary).all()


@pytest.mark.parametrize("angle", [0.0, 90.0, 45.0, 30.0, 1.0, 179.5, 60.0, 12.3])
@pytest.mark.parametrize("thickness", [1e-2, 0.2, 0.7])
def test_slivers_match_reference(angle, thickness):
    """Long triangles thinner than a sample, at many angles and offsets."""
    W, H = 40, 30
    rng = np.random.default_rng(int(angle * 10 + thickness * 1000))
    tris = []
    for _ in range(12):
        cx, cy = rng.uniform(5, 35), rng.uniform(5, 25)
        if rng.random() < 0.5:  # through sample centres
            cx, cy = math.floor(cx) + 0.5, math.floor(cy) + 0.5
        d = np.array([math.cos(math.radians(angle)), math.sin(math.radians(angle))])
        nrm = np.array([-d[1], d[0]])
        L = rng.uniform(5, 30)
        p0 = np.array([cx, cy]) - L * d
        p1 = np.array([cx, cy]) + L * d
        p2 = np.array([cx, cy]) + thickness * nrm * rng.choice([-1, 1])
        tris.append([p0, p1, p2])
    xy = np.array(tris).reshape(-1, 2)
    clip = window_to_clip(xy[:, 0], xy[:, 1], rng.uniform(-0.5, 0.5, len(xy)), 1.0, W, H)
    faces = np.arange(len(xy)).reshape(-1, 3)
    assert_twin(clip, faces, W, H)
    for i in range(len(faces)):
        assert_twin(clip, faces[i:i + 1], W, H)


def test_slivers_on_a_row_of_centres_follow_top_left():
    """A horizontal sliver whose edge runs along sample centres: in window space (y up) its
    bottom edge is in and its top edge out; in the image (top row first) that is top-left."""
    W, H = 16, 8
    below_top = window_to_clip(np.array([0.0, 16.0, 16.0]), np.array([4.5, 4.49, 4.5]), 0.0,
                               1.0, W, H)  # its top edge lies on row 4 of centres
    above_bottom = window_to_clip(np.array([0.0, 16.0, 16.0]), np.array([4.5, 4.5, 4.51]),
                                  0.0, 1.0, W, H)  # its bottom edge lies on row 4
    for clip, expect in ((below_top, False), (above_bottom, True)):
        k = rasterize(clip, [[0, 1, 2]], W, H)
        row = H - 1 - 4
        drawn = k.face_id == 0
        assert not np.delete(drawn, row, axis=0).any()
        if expect:  # every centre strictly inside the x-span of the edge: x in [0.5, 15.5]
            assert drawn[row].all()
        else:
            assert not drawn.any()
        assert_twin(clip, [[0, 1, 2]], W, H)


# ------------------------------------------------------------------- 7. bad input


GOOD_CLIP = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [0, 1, 0, 1.0]])


@pytest.mark.parametrize("clip,faces,size,kw", [
    (GOOD_CLIP[:, :3], [[0, 1, 2]], (8, 8), {}),
    (GOOD_CLIP.ravel(), [[0, 1, 2]], (8, 8), {}),
    (GOOD_CLIP[None], [[0, 1, 2]], (8, 8), {}),
    (GOOD_CLIP, [0, 1, 2], (8, 8), {}),
    (GOOD_CLIP, [[0, 1]], (8, 8), {}),
    (GOOD_CLIP, [[0, 1, 2, 0]], (8, 8), {}),
    (GOOD_CLIP, [[0, 1, 3]], (8, 8), {}),
    (GOOD_CLIP, [[-1, 1, 2]], (8, 8), {}),
    (np.where(np.eye(3, 4) > 0, np.nan, GOOD_CLIP), [[0, 1, 2]], (8, 8), {}),
    (np.where(np.eye(3, 4) > 0, np.inf, GOOD_CLIP), [[0, 1, 2]], (8, 8), {}),
    (np.where(np.eye(3, 4) > 0, -np.inf, GOOD_CLIP), [[0, 1, 2]], (8, 8), {}),
    (GOOD_CLIP, [[0, 1, 2]], (0, 8), {}),
    (GOOD_CLIP, [[0, 1, 2]], (8, -3), {}),
    (GOOD_CLIP, [[0, 1, 2]], (40000, 8), {}),
    (GOOD_CLIP, [[0, 1, 2]], (8, 8), {"cull": "sideways"}),
    (GOOD_CLIP, [[0, 1, 2]], (8, 8), {"cull": "BACK"}),
], ids=["clip_3_columns", "clip_1d", "clip_3d", "faces_1d", "faces_2_columns",
        "faces_4_columns", "index_too_big", "index_negative", "nan", "inf", "minus_inf",
        "width_0", "height_negative", "too_wide", "cull_unknown", "cull_case"])
def test_bad_input_raises_input_error(clip, faces, size, kw):
    with pytest.raises(InputError):
        rasterize(clip, faces, *size, **kw)


def test_empty_inputs():
    for clip, faces in ((np.zeros((0, 4)), np.zeros((0, 3), dtype=int)),
                        (GOOD_CLIP, np.zeros((0, 3), dtype=int))):
        k = rasterize(clip, faces, 9, 5)
        assert (k.face_id == -1).all() and (k.depth == 1.0).all() and (k.bary == 0).all()


@pytest.mark.parametrize("index", [2**32, 2**32 + 1, -(2**32) + 2])
def test_face_index_beyond_int32_raises(index):
    with pytest.raises(InputError):
        rasterize(GOOD_CLIP, np.array([[index, 1, 2]], dtype=np.int64), 8, 8)


def test_fractional_face_index_raises():
    with pytest.raises(InputError):
        rasterize(GOOD_CLIP, np.array([[0.7, 1.2, 2.9]]), 8, 8)


@pytest.mark.parametrize("size", [8.5, True, "8"])
def test_non_integer_size_raises(size):
    with pytest.raises(InputError):
        rasterize(GOOD_CLIP, np.array([[0, 1, 2]]), size, 8)
