"""Homogeneous clipping, perspective division, viewport transform and triangle set-up.

The stage's contract is `SetupTriangles`: one row per rasterizable triangle, which binning,
rasterization and interpolation read.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from phong._jit import claim, kernel, per_thread, run_parallel
from phong._kernels.interpolate import IDENTITY, SWAPPED
from phong._kernels.state import CULL_BACK, CULL_FRONT

SUBPIXEL = 256  # 8 bits of sub-sample precision, as GL implementations snap vertices
HALF = SUBPIXEL // 2
MAX_POLY = 9  # a triangle clipped by 6 planes has at most 3 + 6 vertices


class SetupTriangles(NamedTuple):
    """Set-up triangles, one row each.

    xy : (T, 6) int32 window x, y of the 3 vertices in 1/256 sample units (snapped; the guard
        band keeps them below 2^24), counter-clockwise (back faces are re-ordered, flagged)
    z : (T, 3) float32 window depth in [0, 1] (glDepthRange), plus the triangle's polygon
        offset where the state has one (then the rasterizer clamps each fragment's depth)
    invw : (T, 3) float32 1 / w_clip, for perspective-correct interpolation
    bary : (T, 9) float32 row-major 3x3: row k = barycentrics of vertex k with respect to the
        original face's vertices; for an unclipped face only bary[t, 0] is written, as
        IDENTITY or SWAPPED (see `phong._kernels.interpolate.face_weights`)
    face : (T,) int32 original face, -1 for a triangle that covers no sample
    back : (T,) uint8 1 where the triangle is a back face (window-space winding)
    bbox : (T, 4) int32 covered sample rectangle x0, x1, y0, y1 (inclusive)
    """

    xy: np.ndarray
    z: np.ndarray
    invw: np.ndarray
    bary: np.ndarray
    face: np.ndarray
    back: np.ndarray
    bbox: np.ndarray


def allocate_setup(n: int, alloc=np.empty) -> SetupTriangles:
    """`SetupTriangles` for n triangles; `clip_and_setup` writes every row, so they need no
    initialisation. alloc(name, shape, dtype) -> array."""
    return SetupTriangles(
        xy=alloc("setup.xy", (n, 6), np.int32),
        z=alloc("setup.z", (n, 3), np.float32),
        invw=alloc("setup.invw", (n, 3), np.float32),
        bary=alloc("setup.bary", (n, 9), np.float32),
        face=alloc("setup.face", (n,), np.int32),
        back=alloc("setup.back", (n,), np.uint8),
        bbox=alloc("setup.bbox", (n, 4), np.int32),
    )


@kernel(inline=True)
def _plane_distance(p, x, y, z, w, guard):
    # Inside when >= 0: near z >= -w, far z <= w, then a guard band |x|, |y| <= guard·w
    # that keeps snapped coordinates well inside int64 edge-function range.
    if p == 0:
        return w + z
    if p == 1:
        return w - z
    if p == 2:
        return guard * w + x
    if p == 3:
        return guard * w - x
    if p == 4:
        return guard * w + y
    return guard * w - y


@kernel(inline=True)
def _classify(clip, faces, f, guard):
    """0 = outside one plane (culled), 1 = inside all (no clipping), 2 = needs clipping."""
    inside_all = True
    for p in range(6):
        n_out = 0
        for k in range(3):
            v = faces[f, k]
            if _plane_distance(p, clip[v, 0], clip[v, 1], clip[v, 2], clip[v, 3], guard) < 0.0:
                n_out += 1
        if n_out == 3:
            return 0
        if n_out > 0:
            inside_all = False
    return 1 if inside_all else 2


@kernel(counted=False)
def _clip_polygon(c, guard, poly, bary, tmp_poly, tmp_bary):
    """Sutherland-Hodgman against the 6 planes; returns the vertex count (0 if culled).

    poly : (MAX_POLY, 4) clip coordinates; bary : (MAX_POLY, 3) weights of the face's vertices.
    """
    n = 3
    for k in range(3):
        for j in range(4):
            poly[k, j] = c[k, j]
        for j in range(3):
            bary[k, j] = 1.0 if j == k else 0.0
    for p in range(6):
        m = 0
        for k in range(n):
            k2 = (k + 1) % n
            da = _plane_distance(p, poly[k, 0], poly[k, 1], poly[k, 2], poly[k, 3], guard)
            db = _plane_distance(p, poly[k2, 0], poly[k2, 1], poly[k2, 2], poly[k2, 3], guard)
            if da >= 0.0:
                for j in range(4):
                    tmp_poly[m, j] = poly[k, j]
                for j in range(3):
                    tmp_bary[m, j] = bary[k, j]
                m += 1
            if (da >= 0.0) != (db >= 0.0):
                t = da / (da - db)
                for j in range(4):
                    tmp_poly[m, j] = poly[k, j] + t * (poly[k2, j] - poly[k, j])
                for j in range(3):
                    tmp_bary[m, j] = bary[k, j] + t * (bary[k2, j] - bary[k, j])
                m += 1
        n = m
        if n < 3:
            return 0
        for k in range(n):
            for j in range(4):
                poly[k, j] = tmp_poly[k, j]
            for j in range(3):
                bary[k, j] = tmp_bary[k, j]
    return n


@kernel(counted=False)
def _gather(clip, faces, f, c):
    for k in range(3):
        v = faces[f, k]
        for j in range(4):
            c[k, j] = clip[v, j]


class ClipScratch(NamedTuple):
    """A thread's clipping buffers (allocated once per call of a loop, which then runs
    uncounted): the face's corners (3, 4), the polygon (MAX_POLY, 4) and its weights
    (MAX_POLY, 3), and the same two for Sutherland-Hodgman's other side."""

    corners: np.ndarray
    poly: np.ndarray
    bary: np.ndarray
    tmp_poly: np.ndarray
    tmp_bary: np.ndarray


def clip_scratch() -> ClipScratch:
    """Every thread's `ClipScratch`, stacked (a row per thread: `phong._jit.per_thread`)."""
    return ClipScratch(per_thread((3, 4), np.float64), per_thread((MAX_POLY, 4), np.float64),
                       per_thread((MAX_POLY, 3), np.float64),
                       per_thread((MAX_POLY, 4), np.float64),
                       per_thread((MAX_POLY, 3), np.float64))


@kernel(counted=False)
def _clip_face(clip, faces, f, guard, sc):
    """Face f clipped by the 6 planes into sc.poly (clip coordinates) and sc.bary (weights
    of the face's vertices): returns the vertex count, below 3 when nothing is left."""
    _gather(clip, faces, f, sc.corners)
    return _clip_polygon(sc.corners, guard, sc.poly, sc.bary, sc.tmp_poly, sc.tmp_bary)


CHUNK = 1024  # faces a thread takes at a time in the clip stage's loops


def count_clipped(clip, faces, guard) -> np.ndarray:
    """Number of triangles each face becomes after clipping: (F,) int64."""
    counts = np.empty(faces.shape[0], dtype=np.int64)
    run_parallel(_count_chunks, -(-faces.shape[0] // CHUNK), clip, faces, guard, counts,
                 rows=clip_scratch())
    return counts


@kernel(counted=False)
def _count_chunks(clip, faces, guard, counts, sc, work):
    """The chunks of `count_clipped` that this thread claims from `work` (sc: its
    `ClipScratch`)."""
    n_faces = faces.shape[0]
    chunk = claim(work)
    while chunk * CHUNK < n_faces:
        for f in range(chunk * CHUNK, min(n_faces, (chunk + 1) * CHUNK)):
            counts[f] = 0
            cls = _classify(clip, faces, f, guard)
            if cls == 1:
                counts[f] = 1
            elif cls == 2:
                counts[f] = max(_clip_face(clip, faces, f, guard, sc) - 2, 0)
        chunk = claim(work)


@kernel(inline=True)
def _emit(out, t, f, p, b, i0, i1, i2, state, identity):
    """Perspective divide, viewport, snap and set up triangle t of `out` from rows i0, i1, i2
    of p (clip coordinates) with barycentrics b (identity: the face's own vertices).
    Inlined into the loop; one exit, as numba's inliner needs. (Compiled apart and inlined
    by LLVM instead, it cost more to compile, 3.0 s against 2.5 s, measured.)"""
    xy, z, invw, bary, face, back, bbox = out
    vp = state.viewport
    face[t] = -1
    drawn = True
    for k in range(3):
        v = i0 if k == 0 else (i1 if k == 1 else i2)
        if not p[v, 3] > 0.0:
            drawn = False  # only the clip-space origin passes every plane with w <= 0
            continue
        iw = 1.0 / p[v, 3]
        xw = (p[v, 0] * iw + 1.0) * 0.5 * vp[2] + vp[0]
        yw = (p[v, 1] * iw + 1.0) * 0.5 * vp[3] + vp[1]
        zw = (p[v, 2] * iw + 1.0) * 0.5 * (state.depth_far - state.depth_near) \
            + state.depth_near
        xy[t, 2 * k] = np.int32(math.floor(xw * SUBPIXEL + 0.5))
        xy[t, 2 * k + 1] = np.int32(math.floor(yw * SUBPIXEL + 0.5))
        z[t, k] = min(max(zw, 0.0), 1.0)
        invw[t, k] = iw
        if not identity:
            for j in range(3):
                bary[t, 3 * k + j] = b[v, j]
    area = np.int64(0)
    if drawn:
        if identity:
            bary[t, 0] = IDENTITY  # the face's own vertices: nothing more to write or read
        x0, y0 = np.int64(xy[t, 0]), np.int64(xy[t, 1])
        x1, y1 = np.int64(xy[t, 2]), np.int64(xy[t, 3])
        x2, y2 = np.int64(xy[t, 4]), np.int64(xy[t, 5])
        area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
        drawn = area != 0  # degenerate after snapping: skipped, never fatal
        if drawn and (state.offset_factor != 0.0 or state.offset_units != 0.0):
            _offset_depth(z, t, x0, y0, x1, y1, x2, y2, area, state)
    if drawn:
        is_back = area < 0
        if not state.front_ccw:
            is_back = not is_back
        back[t] = 1 if is_back else 0
        drawn = (state.cull & (CULL_BACK if is_back else CULL_FRONT)) == 0
    if drawn and area < 0:  # re-order to counter-clockwise: edge functions positive inside
        for j in range(2):
            a = xy[t, 2 + j]
            xy[t, 2 + j] = xy[t, 4 + j]
            xy[t, 4 + j] = a
        a = z[t, 1]
        z[t, 1] = z[t, 2]
        z[t, 2] = a
        a = invw[t, 1]
        invw[t, 1] = invw[t, 2]
        invw[t, 2] = a
        if identity:
            bary[t, 0] = SWAPPED
        else:
            for j in range(3):
                a = bary[t, 3 + j]
                bary[t, 3 + j] = bary[t, 6 + j]
                bary[t, 6 + j] = a
    if drawn:
        xmin = np.int64(min(xy[t, 0], min(xy[t, 2], xy[t, 4])))
        xmax = np.int64(max(xy[t, 0], max(xy[t, 2], xy[t, 4])))
        ymin = np.int64(min(xy[t, 1], min(xy[t, 3], xy[t, 5])))
        ymax = np.int64(max(xy[t, 1], max(xy[t, 3], xy[t, 5])))
        # samples sit at i·256 + 128: the first centre >= min, the last <= max
        # ... and within the viewport's part of the sample grid (the guard band lets
        # triangles reach past the viewport, which GL's frustum clipping would not)
        sx0 = max(-((HALF - xmin) // SUBPIXEL), vp[4])
        sx1 = min((xmax - HALF) // SUBPIXEL, vp[5])
        sy0 = max(-((HALF - ymin) // SUBPIXEL), vp[6])
        sy1 = min((ymax - HALF) // SUBPIXEL, vp[7])
        if sx0 <= sx1 and sy0 <= sy1:
            bbox[t, 0] = sx0
            bbox[t, 1] = sx1
            bbox[t, 2] = sy0
            bbox[t, 3] = sy1
            face[t] = f


@kernel(inline=True)
def _offset_depth(z, t, x0, y0, x1, y1, x2, y2, area, state):
    """glPolygonOffset (GL 2.1 §3.5.5): o = m·factor + r·units, added to the depth of every
    fragment of triangle t (added here to its vertices: depth is affine in window space),
    m = max(|dz/dx|, |dz/dy|) in window pixels. The rasterizer clamps the fragment's depth to
    [0, 1] afterwards, as GL and llvmpipe do; r·units comes in state.offset_units."""
    z0 = np.float64(z[t, 0])
    dz1 = np.float64(z[t, 1]) - z0
    dz2 = np.float64(z[t, 2]) - z0
    # the plane's gradient from the snapped vertices (1/256 pixel units, so the area's
    # SUBPIXEL^2 and the differences' SUBPIXEL leave one SUBPIXEL)
    inv = SUBPIXEL / np.float64(area)
    dzdx = (dz1 * (y2 - y0) - dz2 * (y1 - y0)) * inv
    dzdy = (dz2 * (x1 - x0) - dz1 * (x2 - x0)) * inv
    o = max(abs(dzdx), abs(dzdy)) * state.offset_factor + state.offset_units
    for k in range(3):
        z[t, k] = np.float32(np.float64(z[t, k]) + o)


def clip_and_setup(clip, faces, offsets, state, out) -> None:
    """Clip every face and set up its triangles at `out` rows offsets[f] .. offsets[f+1]-1.

    clip : (V, 4) float64 clip coordinates; faces : (F, 3) int32; offsets : (F+1,) int64
    state : `RasterState` (viewport, guard band, culling, winding); out : `SetupTriangles`
    """
    run_parallel(_setup_chunks, -(-faces.shape[0] // CHUNK), clip, faces, offsets, state, out,
                 rows=clip_scratch())


@kernel(counted=False)
def _setup_chunks(clip, faces, offsets, state, out, sc, work):
    """The chunks of `clip_and_setup` that this thread claims from `work` (sc: its
    `ClipScratch`)."""
    guard = state.guard
    n = faces.shape[0]
    chunk = claim(work)
    while chunk * CHUNK < n:
        for f in range(chunk * CHUNK, min(n, (chunk + 1) * CHUNK)):
            t = offsets[f]
            if offsets[f + 1] == t:
                continue
            whole = offsets[f + 1] - t == 1 and _classify(clip, faces, f, guard) == 1
            n_tri = 1 if whole else _clip_face(clip, faces, f, guard, sc) - 2
            for k in range(n_tri):  # the face itself, or the clipped polygon's fan from vertex 0
                # one call of the inlined _emit (two cost 1.3 s more of the first compile)
                if whole:
                    p, b, i0, i1, i2 = clip, clip, faces[f, 0], faces[f, 1], faces[f, 2]
                else:
                    p, b, i0, i1, i2 = sc.poly, sc.bary, 0, k + 1, k + 2
                _emit(out, t + k, f, p, b, i0, i1, i2, state, whole)
        chunk = claim(work)
