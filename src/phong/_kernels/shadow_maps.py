"""Making the shadow maps: each map's vertices, the triangles it draws, and their set-up.

`phong.raster.shadows` draws every map with the frame's bin and draw stages; what comes
before them is done here once per vertex rather than once per triangle corner, as a map
draws the frame's triangles unclipped, all but a few:

    clip_coordinates  the frame's view-space vertices in the map's clip space
    project_vertices  each vertex divided, mapped to the viewport and snapped, with its
                      outcode: which view-volume planes it lies outside, and whether the
                      clip stage would clip a triangle at it
    classify_faces    per face: outside the view volume (drawn by no sample), set up here,
                      or clipped by the clip stage (`phong._kernels.clip`)
    setup_faces       `SetupTriangles` rows of the faces set up here, as the clip stage's
                      `_emit` writes an unclipped face: the same snapped corners, depth,
                      polygon offset, winding and sample rectangle

A cube face's map so draws only the triangles towards its face, and a triangle shared by
no map costs one outcode test.
"""

from __future__ import annotations

import math

import numpy as np

from phong._jit import claim, kernel, run_parallel
from phong._kernels.clip import HALF, SUBPIXEL
from phong._kernels.interpolate import IDENTITY, SWAPPED
from phong._kernels.state import CULL_BACK, CULL_FRONT

# outcode bits: outside the view volume's planes (x < -w, x > w, ... the viewport's, not
# the guard band's), then CLIPPED: outside one of the clip stage's planes (near, far, the
# guard band), or w <= 0
OUT_PLANES = 63
CLIPPED = 64
FACE_CULLED, FACE_SET_UP, FACE_CLIPPED = 0, 1, 2


_CLIP_COORDINATES_CHUNK = 4096  # items a thread takes at a time


def clip_coordinates(view_pos, clip_from_view, out) -> None:
    """out[v] = clip_from_view·(p_v, 1): a map's clip coordinates of the frame's view-space
    vertices. view_pos : (V, 3) float32; clip_from_view : (4, 4) float64; out : (V, 4)
    float64."""
    run_parallel(_clip_coordinates_chunks, -(-view_pos.shape[0] // _CLIP_COORDINATES_CHUNK),
                 view_pos, clip_from_view, out)


@kernel(counted=False)
def _clip_coordinates_chunks(view_pos, clip_from_view, out, work):
    """The chunks of `clip_coordinates` that this thread claims from `work`."""
    m = clip_from_view
    n_items = view_pos.shape[0]
    while True:
        lo = claim(work) * _CLIP_COORDINATES_CHUNK
        if lo >= n_items:
            break
        for v in range(lo, min(n_items, lo + _CLIP_COORDINATES_CHUNK)):
            x = np.float64(view_pos[v, 0])
            y = np.float64(view_pos[v, 1])
            z = np.float64(view_pos[v, 2])
            for k in range(4):
                out[v, k] = m[k, 0] * x + m[k, 1] * y + m[k, 2] * z + m[k, 3]


@kernel
def bounds(view_pos):
    """The (3,) float64 lower and upper corners of the points' box."""
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    for v in range(view_pos.shape[0]):
        for k in range(3):
            lo[k] = min(lo[k], np.float64(view_pos[v, k]))
            hi[k] = max(hi[k], np.float64(view_pos[v, k]))
    return lo, hi


_PROJECT_VERTICES_CHUNK = 4096  # items a thread takes at a time


def project_vertices(clip, state, xy, z, invw, code) -> None:
    """Per vertex, as the clip stage's `_emit` computes a corner: window x, y snapped to
    1/SUBPIXEL (xy (V, 2) int32), depth in [0, 1] (z (V,) float32), 1 / w (invw (V,)
    float32); and its outcode (code (V,) uint8, the OUT_PLANES bits and CLIPPED).

    clip : (V, 4) float64; state : `RasterState` (viewport, depth range, guard band)
    """
    run_parallel(_project_vertices_chunks, -(-clip.shape[0] // _PROJECT_VERTICES_CHUNK), clip,
                 state, xy, z, invw, code)


@kernel(counted=False)
def _project_vertices_chunks(clip, state, xy, z, invw, code, work):
    """The chunks of `project_vertices` that this thread claims from `work`."""
    vp = state.viewport
    g = state.guard
    n_items = clip.shape[0]
    while True:
        lo = claim(work) * _PROJECT_VERTICES_CHUNK
        if lo >= n_items:
            break
        for v in range(lo, min(n_items, lo + _PROJECT_VERTICES_CHUNK)):
            x, y, zc, w = clip[v, 0], clip[v, 1], clip[v, 2], clip[v, 3]
            c = ((1 if x < -w else 0) | (2 if x > w else 0) | (4 if y < -w else 0)
                 | (8 if y > w else 0) | (16 if zc < -w else 0) | (32 if zc > w else 0))
            # the clip stage's planes (`clip._plane_distance`: inside when >= 0)
            if (not w > 0.0 or w + zc < 0.0 or w - zc < 0.0 or g * w + x < 0.0
                    or g * w - x < 0.0 or g * w + y < 0.0 or g * w - y < 0.0):
                c |= CLIPPED
            code[v] = c
            if w > 0.0:
                iw = 1.0 / w
                xw = (x * iw + 1.0) * 0.5 * vp[2] + vp[0]
                yw = (y * iw + 1.0) * 0.5 * vp[3] + vp[1]
                zw = (zc * iw + 1.0) * 0.5 * (state.depth_far - state.depth_near) \
                    + state.depth_near
                xy[v, 0] = np.int32(math.floor(xw * SUBPIXEL + 0.5))
                xy[v, 1] = np.int32(math.floor(yw * SUBPIXEL + 0.5))
                z[v] = min(max(zw, 0.0), 1.0)
                invw[v] = iw


@kernel
def classify_faces(faces, code, kind, rows):
    """kind[f] (int8): FACE_CULLED where the face's three corners lie outside one plane of
    the view volume (it covers no sample), FACE_SET_UP where none is CLIPPED, else
    FACE_CLIPPED (the clip stage clips it); rows[f] (int64): a FACE_SET_UP face's row among
    them, in face order. Returns the numbers of FACE_SET_UP and FACE_CLIPPED faces (one
    pass: cheaper than a parallel loop and the prefix sum after it, measured)."""
    n_set_up = 0
    n_clipped = 0
    for f in range(faces.shape[0]):
        a, b, c = code[faces[f, 0]], code[faces[f, 1]], code[faces[f, 2]]
        k = FACE_SET_UP
        if (a & b & c & OUT_PLANES) != 0:
            k = FACE_CULLED
        elif ((a | b | c) & CLIPPED) != 0:
            k = FACE_CLIPPED
        kind[f] = k
        rows[f] = n_set_up
        n_set_up += 1 if k == FACE_SET_UP else 0
        n_clipped += 1 if k == FACE_CLIPPED else 0
    return n_set_up, n_clipped


CHUNK = 1024  # faces a thread takes at a time


def setup_faces(faces, kind, rows, xy, z, invw, state, out) -> None:
    """Set up each FACE_SET_UP face f at row rows[f] of `out` (`SetupTriangles`), from its
    corners' `project_vertices`: what the clip stage writes for a face it need not clip."""
    run_parallel(_setup_faces_chunks, -(-faces.shape[0] // CHUNK), faces, kind, rows, xy, z, invw,
                 state, out)


@kernel(counted=False)
def _setup_faces_chunks(faces, kind, rows, xy, z, invw, state, out, work):
    """The chunks of `setup_faces` that this thread claims from `work`."""
    n = faces.shape[0]
    while True:
        lo = claim(work) * CHUNK
        if lo >= n:
            break
        _setup_chunk(faces, kind, rows, xy, z, invw, state, out, lo, min(n, lo + CHUNK))


@kernel
def _setup_chunk(faces, kind, rows, pxy, pz, pinvw, state, out, lo, hi):
    """Rows of faces lo .. hi - 1, as `clip._emit` writes a face it need not clip. Written
    in this loop as ``out.xy[t, k]``: `out` handed to an inlined helper, or an array of it
    bound to a name, is reference-counted per face (`phong._jit`, rule 2), which costs as
    much as the set-up (measured)."""
    for f in range(lo, hi):
        if kind[f] != FACE_SET_UP:
            continue
        t = rows[f]
        i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
        x0, y0 = np.int64(pxy[i0, 0]), np.int64(pxy[i0, 1])
        x1, y1 = np.int64(pxy[i1, 0]), np.int64(pxy[i1, 1])
        x2, y2 = np.int64(pxy[i2, 0]), np.int64(pxy[i2, 1])
        area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
        o = 0.0
        if area != 0 and (state.offset_factor != 0.0 or state.offset_units != 0.0):
            o = _polygon_offset(pz[i0], pz[i1], pz[i2], x0, y0, x1, y1, x2, y2, area, state)
        is_back = (area < 0) != (not state.front_ccw)
        # degenerate after snapping, or culled: not drawn
        drawn = area != 0 and (state.cull & (CULL_BACK if is_back else CULL_FRONT)) == 0
        swap = drawn and area < 0  # to counter-clockwise: edge functions positive inside
        j1, j2 = (i2, i1) if swap else (i1, i2)
        out.xy[t, 0] = pxy[i0, 0]
        out.xy[t, 1] = pxy[i0, 1]
        out.xy[t, 2] = pxy[j1, 0]
        out.xy[t, 3] = pxy[j1, 1]
        out.xy[t, 4] = pxy[j2, 0]
        out.xy[t, 5] = pxy[j2, 1]
        out.z[t, 0] = np.float32(np.float64(pz[i0]) + o)
        out.z[t, 1] = np.float32(np.float64(pz[j1]) + o)
        out.z[t, 2] = np.float32(np.float64(pz[j2]) + o)
        out.invw[t, 0] = pinvw[i0]
        out.invw[t, 1] = pinvw[j1]
        out.invw[t, 2] = pinvw[j2]
        out.bary[t, 0] = SWAPPED if swap else IDENTITY  # the face's own vertices
        out.back[t] = 1 if is_back else 0
        out.face[t] = -1
        if drawn:
            # samples sit at i·256 + 128: the first centre >= min, the last <= max, on the
            # viewport's part of the grid
            sx0 = max(-((HALF - min(x0, min(x1, x2))) // SUBPIXEL), state.viewport[4])
            sx1 = min((max(x0, max(x1, x2)) - HALF) // SUBPIXEL, state.viewport[5])
            sy0 = max(-((HALF - min(y0, min(y1, y2))) // SUBPIXEL), state.viewport[6])
            sy1 = min((max(y0, max(y1, y2)) - HALF) // SUBPIXEL, state.viewport[7])
            if sx0 <= sx1 and sy0 <= sy1:
                out.bbox[t, 0] = sx0
                out.bbox[t, 1] = sx1
                out.bbox[t, 2] = sy0
                out.bbox[t, 3] = sy1
                out.face[t] = f


@kernel(inline=True)
def _polygon_offset(za, zb, zc, x0, y0, x1, y1, x2, y2, area, state):
    """glPolygonOffset's o for corners of depth za, zb, zc, as `clip._offset_depth` computes
    it (GL 2.1 §3.5.5): m·factor + r·units, m = max(|dz/dx|, |dz/dy|) in window pixels."""
    z0 = np.float64(za)
    dz1 = np.float64(zb) - z0
    dz2 = np.float64(zc) - z0
    inv = SUBPIXEL / np.float64(area)
    dzdx = (dz1 * (y2 - y0) - dz2 * (y1 - y0)) * inv
    dzdy = (dz2 * (x1 - x0) - dz1 * (x2 - x0)) * inv
    return max(abs(dzdx), abs(dzdy)) * state.offset_factor + state.offset_units
