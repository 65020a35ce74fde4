"""A plain NumPy reference rasterizer, the twin of `phong.raster.rasterize`.

Written from the conventions (not from the kernels), deliberately simple: clip each triangle
in Python, then loop over triangles and vectorise over the samples of each bounding box.

Conventions (the ones `phong.raster.rasterize` documents):

* clip-space (x, y, z, w); viewport maps NDC [-1, 1]^2 to window [0, W] x [0, H], y up;
  the output arrays are top row first (output row r = window row H - 1 - r);
* window x = (x/w + 1)/2 * W (y likewise), z = (z/w + 1)/2 clamped to [0, 1] (float32);
* vertices snap to 1/256 sample: X = floor(x_window * 256 + 0.5) (integers);
* sample (i, j) is centred at (i + 0.5, j + 0.5), i.e. at i*256 + 128 in snapped units;
* exact integer edge functions; zero snapped area: skipped; negative area (clockwise) is a
  back face (unless front_ccw is False), re-ordered counter-clockwise; culled on request;
* top-left rule of image space (top row first) on the counter-clockwise triangle in y-up
  window space: edge a->b is included if dy < 0 or (dy == 0 and dx > 0); a sample with
  edge value exactly 0 is inside only on such edges;
* depth z0 + w1 (z1 - z0) + w2 (z2 - z0), w_k = E_k / area (float64), stored as float32,
  GL_LESS against 1.0, triangles in face order;
* perspective-correct barycentrics of the face's original three vertices;
* Sutherland-Hodgman clipping in homogeneous coordinates against near (z >= -w), far
  (z <= w) and the guard band |x|, |y| <= g w, the clipped polygon drawn as a fan.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SUB = 256
HALF = SUB // 2
CULL_BITS = {"none": 0, "back": 1, "front": 2, "front_and_back": 3}


def default_guard(width: int, height: int) -> float:
    """The guard band phong uses (far off screen; only matters for huge triangles)."""
    from phong.raster.state import MAX_SAMPLE_EXTENT

    return float(max(2.0, 2.0 * MAX_SAMPLE_EXTENT / max(width, height)))


def plane_distances(p: np.ndarray, guard: float) -> np.ndarray:
    """Signed distances (inside >= 0) of clip-space points p (N, 4) to the 6 planes: (N, 6)."""
    x, y, z, w = p[:, 0], p[:, 1], p[:, 2], p[:, 3]
    return np.stack([w + z, w - z, guard * w + x, guard * w - x, guard * w + y,
                     guard * w - y], axis=1)


def clip_polygon(verts: np.ndarray, guard: float, planes=range(6)):
    """Sutherland-Hodgman of a triangle (3, 4) in homogeneous coordinates.

    Returns (poly (n, 4), weights (n, 3)): the clipped polygon and, per vertex, its weights
    with respect to the three input vertices; n == 0 when nothing is left.
    """
    poly = [np.asarray(v, dtype=np.float64) for v in verts]
    wts = [np.eye(3)[k] for k in range(3)]
    for p in planes:
        if not poly:
            break
        d = plane_distances(np.array(poly), guard)[:, p]
        if (d >= 0).all():
            continue
        out_p, out_w = [], []
        n = len(poly)
        for k in range(n):
            k2 = (k + 1) % n
            if d[k] >= 0:
                out_p.append(poly[k])
                out_w.append(wts[k])
            if (d[k] >= 0) != (d[k2] >= 0):
                t = d[k] / (d[k] - d[k2])
                out_p.append(poly[k] + t * (poly[k2] - poly[k]))
                out_w.append(wts[k] + t * (wts[k2] - wts[k]))
        poly, wts = out_p, out_w
        if len(poly) < 3:
            poly, wts = [], []
    if not poly:
        return np.zeros((0, 4)), np.zeros((0, 3))
    return np.array(poly), np.array(wts)


def to_window(p: np.ndarray, width: int, height: int):
    """Window coordinates (float x, y in samples; z clamped) of clip-space points (N, 4)."""
    x = (p[:, 0] / p[:, 3] + 1.0) / 2.0 * width
    y = (p[:, 1] / p[:, 3] + 1.0) / 2.0 * height
    z = np.clip((p[:, 2] / p[:, 3] + 1.0) / 2.0, 0.0, 1.0)
    return x, y, z


@dataclass
class Tri:
    """One set-up triangle, counter-clockwise in window space."""

    face: int
    X: np.ndarray  # (3,) int64 snapped x
    Y: np.ndarray  # (3,) int64 snapped y
    z: np.ndarray  # (3,) float32 window depth
    invw: np.ndarray  # (3,) float64 1 / w_clip
    B: np.ndarray  # (3, 3) weights of the original face's vertices, row per vertex
    back: bool
    area: int


def setup(clip, faces, width, height, cull="none", front_ccw=True, guard=None, clip_all=False):
    """Clip, project, snap every face; returns the list of surviving `Tri`s in draw order.

    clip_all : run Sutherland-Hodgman on every face (by default only on faces that cross a
    plane; those fully inside are set up from their own three vertices).
    """
    clip = np.asarray(clip, dtype=np.float64)
    faces = np.asarray(faces, dtype=np.int64)
    if guard is None:
        guard = default_guard(width, height)
    bits = CULL_BITS[cull]
    tris = []
    for f, idx in enumerate(faces):
        c = clip[idx]
        d = plane_distances(c, guard)
        if (d < 0).all(axis=0).any():
            continue
        if (d >= 0).all() and not clip_all:
            poly, wts = c, np.eye(3)
        else:
            poly, wts = clip_polygon(c, guard)
        for k in range(1, len(poly) - 1):
            sel = [0, k, k + 1]
            p = poly[sel]
            xw, yw, zw = to_window(p, width, height)
            X = np.floor(xw * SUB + 0.5).astype(np.int64)
            Y = np.floor(yw * SUB + 0.5).astype(np.int64)
            area = int((X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]))
            if area == 0:
                continue
            cw = area < 0
            back = cw if front_ccw else not cw
            if (back and bits & 1) or (not back and bits & 2):
                continue
            order = [0, 2, 1] if cw else [0, 1, 2]
            tris.append(Tri(face=f, X=X[order], Y=Y[order], z=zw[order].astype(np.float32),
                            invw=1.0 / p[order, 3], B=wts[sel][order], back=back,
                            area=abs(area)))
    return tris


def _top_left(dx, dy) -> bool:
    return dy < 0 or (dy == 0 and dx > 0)


def coverage(tri: Tri, width: int, height: int):
    """Samples of `tri` in window order: (jj, ii, E0, E1, E2) for covered samples only.

    jj, ii : window row (y up) and column of each covered sample; E_k : int64 edge values.
    """
    X, Y = tri.X, tri.Y
    # first sample centre >= min, last <= max, within the screen
    i0 = max(int(np.ceil((X.min() - HALF) / SUB)), 0)
    i1 = min(int(np.floor((X.max() - HALF) / SUB)), width - 1)
    j0 = max(int(np.ceil((Y.min() - HALF) / SUB)), 0)
    j1 = min(int(np.floor((Y.max() - HALF) / SUB)), height - 1)
    if i0 > i1 or j0 > j1:
        e = np.zeros(0, dtype=np.int64)
        return e, e, e, e, e
    jj, ii = np.meshgrid(np.arange(j0, j1 + 1, dtype=np.int64),
                         np.arange(i0, i1 + 1, dtype=np.int64), indexing="ij")
    px = ii * SUB + HALF
    py = jj * SUB + HALF
    inside = np.ones(px.shape, dtype=bool)
    es = []
    for k in range(3):
        a, b = (k + 1) % 3, (k + 2) % 3  # the edge opposite vertex k, a -> b
        dx, dy = int(X[b] - X[a]), int(Y[b] - Y[a])
        e = dx * (py - Y[a]) - dy * (px - X[a])
        inside &= (e > 0) | ((e == 0) & _top_left(dx, dy))
        es.append(e)
    return jj[inside], ii[inside], es[0][inside], es[1][inside], es[2][inside]


def weights_and_depth(tri: Tri, e1: np.ndarray, e2: np.ndarray):
    """(w1, w2, z): screen-space barycentrics of vertices 1 and 2 from their edge values,
    and the window depth z0 + w1 (z1 - z0) + w2 (z2 - z0) as float32."""
    w1 = e1.astype(np.float64) / tri.area
    w2 = e2.astype(np.float64) / tri.area
    z = tri.z.astype(np.float64)
    return w1, w2, (z[0] + w1 * (z[1] - z[0]) + w2 * (z[2] - z[0])).astype(np.float32)


def coverage_mask(tri: Tri, width: int, height: int) -> np.ndarray:
    """(H, W) bool, top row first: the samples `tri` covers (ignoring depth)."""
    jj, ii = coverage(tri, width, height)[:2]
    m = np.zeros((height, width), dtype=bool)
    m[height - 1 - jj, ii] = True
    return m


def rasterize(clip, faces, width, height, cull="none", front_ccw=True, guard=None,
              clip_all=False):
    """Reference (face_id, depth, bary), top row first, like `phong.raster.rasterize`."""
    face_id = np.full((height, width), -1, dtype=np.int32)
    depth = np.ones((height, width), dtype=np.float32)
    bary = np.zeros((height, width, 3), dtype=np.float32)
    for tri in setup(clip, faces, width, height, cull, front_ccw, guard, clip_all):
        jj, ii, _e0, e1, e2 = coverage(tri, width, height)
        if jj.size == 0:
            continue
        w1, w2, zz = weights_and_depth(tri, e1, e2)
        rows = height - 1 - jj
        win = zz < depth[rows, ii]
        rows, cols, w1, w2, zz = rows[win], ii[win], w1[win], w2[win], zz[win]
        depth[rows, cols] = zz
        face_id[rows, cols] = tri.face
        q = np.stack([(1.0 - w1 - w2) * tri.invw[0], w1 * tri.invw[1], w2 * tri.invw[2]], 1)
        q /= q.sum(axis=1, keepdims=True)
        bary[rows, cols] = (q @ tri.B).astype(np.float32)
    return face_id, depth, bary


def clipped_window_polygons(clip, faces, width, height, guard=None):
    """Per face, its clipped polygon in float window coordinates (n, 2) (for tolerances)."""
    clip = np.asarray(clip, dtype=np.float64)
    if guard is None:
        guard = default_guard(width, height)
    out = []
    for idx in np.asarray(faces, dtype=np.int64):
        poly, _ = clip_polygon(clip[idx], guard)
        if len(poly) == 0:
            out.append(np.zeros((0, 2)))
            continue
        x, y, _ = to_window(poly, width, height)
        out.append(np.stack([x, y], axis=1))
    return out


def distance_to_polygon_edges(poly: np.ndarray, px: np.ndarray, py: np.ndarray) -> np.ndarray:
    """Distance (samples) from points (px, py) to the nearest edge segment of poly (n, 2)."""
    best = np.full(np.shape(px), np.inf)
    n = len(poly)
    for k in range(n):
        a, b = poly[k], poly[(k + 1) % n]
        d = b - a
        ll = float(d @ d)
        t = np.zeros_like(best) if ll == 0 else np.clip(
            ((px - a[0]) * d[0] + (py - a[1]) * d[1]) / ll, 0.0, 1.0)
        best = np.minimum(best, np.hypot(px - a[0] - t * d[0], py - a[1] - t * d[1]))
    return best
