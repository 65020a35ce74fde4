"""Homogeneous clipping, perspective division, viewport transform and triangle setup.

Output rows (one per rasterizable triangle, documented once):
    xy   : (T, 6) int32   window x, y of the 3 vertices in 1/256 sample units (snapped;
                           the guard band keeps them below 2^24),
                           counter-clockwise (back faces are re-ordered and flagged)
    z    : (T, 3) float32 window depth in [0, 1]
    invw : (T, 3) float32 1 / w_clip, for perspective-correct interpolation
    bary : (T, 9) float32 row-major 3x3: row k = barycentrics of vertex k with respect to
                           the original face's vertices; for an unclipped face only
                           bary[t, 0] is written, as IDENTITY or SWAPPED (see face_weights)
    face : (T,)   int32   original face, -1 for a triangle that covers no sample
    back : (T,)   uint8   1 where the triangle is a back face (window-space winding)
    bbox : (T, 4) int32   covered sample rectangle x0, x1, y0, y1 (inclusive)
"""

from __future__ import annotations

import math

import numpy as np

from phong._jit import kernel, prange

SUBPIXEL = 256  # 8 bits of sub-sample precision, as GL implementations snap vertices
HALF = SUBPIXEL // 2
MAX_POLY = 9  # a triangle clipped by 6 planes has at most 3 + 6 vertices
# bary[t, 0] below zero marks an unclipped triangle: its vertices are the face's own, in
# order (IDENTITY) or with the last two swapped to counter-clockwise (SWAPPED)
IDENTITY = -1.0
SWAPPED = -2.0


@kernel(inline=True)
def interpolation_weights(invw, bary, t, w1, w2):
    """Perspective-correct weights of the original face's vertices at a sample of set-up
    triangle t with screen-space barycentrics (1 - w1 - w2, w1, w2): each divided by its
    vertex's w and renormalised (GL 2.1 spec, eq. 3.6), then mapped through the clip."""
    q0 = (1.0 - w1 - w2) * invw[t, 0]
    q1 = w1 * invw[t, 1]
    q2 = w2 * invw[t, 2]
    qs = q0 + q1 + q2
    return face_weights(bary, t, q0 / qs, q1 / qs, q2 / qs)


@kernel(inline=True)
def face_weights(bary, t, q0, q1, q2):
    """Weights of the original face's vertices from those of set-up triangle t's vertices."""
    tag = bary[t, 0]
    if tag == IDENTITY:
        return q0, q1, q2
    if tag == SWAPPED:
        return q0, q2, q1
    return (q0 * bary[t, 0] + q1 * bary[t, 3] + q2 * bary[t, 6],
            q0 * bary[t, 1] + q1 * bary[t, 4] + q2 * bary[t, 7],
            q0 * bary[t, 2] + q1 * bary[t, 5] + q2 * bary[t, 8])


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


@kernel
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


@kernel
def _gather(clip, faces, f, c):
    for k in range(3):
        v = faces[f, k]
        for j in range(4):
            c[k, j] = clip[v, j]


@kernel(parallel=True)
def count_clipped(clip, faces, guard):
    """Number of triangles each face becomes after clipping: (F,) int64."""
    n_faces = faces.shape[0]
    counts = np.zeros(n_faces, dtype=np.int64)
    for f in prange(n_faces):
        cls = _classify(clip, faces, f, guard)
        if cls == 1:
            counts[f] = 1
        elif cls == 2:
            c = np.empty((3, 4), dtype=np.float64)
            _gather(clip, faces, f, c)
            poly = np.empty((MAX_POLY, 4), dtype=np.float64)
            bary = np.empty((MAX_POLY, 3), dtype=np.float64)
            tp = np.empty((MAX_POLY, 4), dtype=np.float64)
            tb = np.empty((MAX_POLY, 3), dtype=np.float64)
            n = _clip_polygon(c, guard, poly, bary, tp, tb)
            counts[f] = max(n - 2, 0)
    return counts


@kernel
def _emit(xy, z, invw, bary, face, back, bbox, t, f, p, b, i0, i1, i2, vp, cull,
          front_ccw, identity):
    """Perspective divide, viewport, snap and set up output triangle t from rows i0, i1, i2
    of p (clip coordinates) with barycentrics b (identity: the face's own vertices).
    The output arrays are passed one by one, not as a tuple: unpacking a tuple per
    triangle costs reference-count updates that the threads contend on."""
    face[t] = -1
    for k in range(3):
        v = i0 if k == 0 else (i1 if k == 1 else i2)
        if not p[v, 3] > 0.0:
            return  # only the clip-space origin passes every plane with w <= 0: no area
        iw = 1.0 / p[v, 3]
        xw = (p[v, 0] * iw + 1.0) * 0.5 * vp[2] + vp[0]
        yw = (p[v, 1] * iw + 1.0) * 0.5 * vp[3] + vp[1]
        zw = (p[v, 2] * iw + 1.0) * 0.5
        xy[t, 2 * k] = np.int32(math.floor(xw * SUBPIXEL + 0.5))
        xy[t, 2 * k + 1] = np.int32(math.floor(yw * SUBPIXEL + 0.5))
        z[t, k] = min(max(zw, 0.0), 1.0)
        invw[t, k] = iw
        if not identity:
            for j in range(3):
                bary[t, 3 * k + j] = b[v, j]
    if identity:
        bary[t, 0] = IDENTITY  # the face's own vertices: nothing more to write or read
    x0, y0 = np.int64(xy[t, 0]), np.int64(xy[t, 1])
    x1, y1 = np.int64(xy[t, 2]), np.int64(xy[t, 3])
    x2, y2 = np.int64(xy[t, 4]), np.int64(xy[t, 5])
    area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
    if area == 0:
        return  # degenerate after snapping: skipped, never fatal
    is_back = area < 0
    if not front_ccw:
        is_back = not is_back
    back[t] = 1 if is_back else 0
    if (is_back and (cull & 1) != 0) or ((not is_back) and (cull & 2) != 0):
        return
    if area < 0:  # re-order to counter-clockwise so the edge functions are positive inside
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
    if sx0 > sx1 or sy0 > sy1:
        return
    bbox[t, 0] = sx0
    bbox[t, 1] = sx1
    bbox[t, 2] = sy0
    bbox[t, 3] = sy1
    face[t] = f


@kernel(parallel=True)
def clip_and_setup(clip, faces, offsets, guard, vp, cull, front_ccw, out):
    """Clip every face and set up its triangles at out rows offsets[f] .. offsets[f+1]-1.

    clip : (V, 4) float64 clip coordinates; faces : (F, 3) int32; offsets : (F+1,) int64
    vp : (8,) int64 viewport x, y, width, height in samples, then the covered sample
        rectangle x0, x1, y0, y1 (inclusive: viewport ∩ grid); cull : bit 1 back faces,
        bit 2 front faces
    """
    xy, z, invw, bary, face, back, bbox = out
    for f in prange(faces.shape[0]):
        t = offsets[f]
        if offsets[f + 1] == t:
            continue
        if offsets[f + 1] - t == 1 and _classify(clip, faces, f, guard) == 1:
            _emit(xy, z, invw, bary, face, back, bbox, t, f, clip, clip, faces[f, 0],
                  faces[f, 1], faces[f, 2], vp, cull, front_ccw, True)
            continue
        c = np.empty((3, 4), dtype=np.float64)
        _gather(clip, faces, f, c)
        poly = np.empty((MAX_POLY, 4), dtype=np.float64)
        pbary = np.zeros((MAX_POLY, 3), dtype=np.float64)
        tp = np.empty((MAX_POLY, 4), dtype=np.float64)
        tb = np.empty((MAX_POLY, 3), dtype=np.float64)
        n = _clip_polygon(c, guard, poly, pbary, tp, tb)
        for k in range(1, n - 1):  # fan from vertex 0
            _emit(xy, z, invw, bary, face, back, bbox, t, f, poly, pbary, 0, k, k + 1, vp, cull,
                  front_ccw, False)
            t += 1


def allocate_setup(n: int, alloc=np.empty):
    """Setup arrays for n triangles (see the module docstring); every row gets written by
    `clip_and_setup`, so they need no initialisation. alloc(name, shape, dtype) -> array."""
    return (
        alloc("setup.xy", (n, 6), np.int32),
        alloc("setup.z", (n, 3), np.float32),
        alloc("setup.invw", (n, 3), np.float32),
        alloc("setup.bary", (n, 9), np.float32),
        alloc("setup.face", (n,), np.int32),
        alloc("setup.back", (n,), np.uint8),
        alloc("setup.bbox", (n, 4), np.int32),
    )
