"""Shadow maps: S_i, the share of light i that reaches a point, looked up per point.

`phong.raster.shadows` renders each shadowed light's depth map(s) with the same raster as
the frame (an orthographic map for a directional light, a perspective one over a spot's
cone, a cube of six for a point light or a wide spot) and packs them as `ShadowMaps`;
`shadow_factor` is what the illumination equation calls for S_i (`light_visibility` in
`phong._kernels.lighting`), per vertex under Gouraud shading, per face under flat, per
sample under Phong shading.

The maps are drawn with a slope-scaled depth offset (glPolygonOffset's factor, per
triangle: 2·slope_bias·(r + 3/2)·max|dz/dx, dz/dy|, which bounds the depth change of the
plane out to the PCF box's corners, (|dz/dx| + |dz/dy|)·(r + 3/2)), so a surface's own
triangles do not shadow it; the lookup, with t the world size of one map texel
at the point, adds a constant bias and a normal offset:

    p' = p + normal_bias·t·sin(θ)·n                 normal offset (θ: angle of n to L)
    d  = depth of p' along the map's axis,  (u, v) its texel coordinates
    S  = mean over the PCF box of [z(d - bias·t) <= map(u + i, v + j)]

The maps hold window depth z, as the raster draws it (no conversion per texel); the
reference depth is taken to window depth instead, once per lookup: z(d) = (d - n)/(f - n)
for an orthographic map, f/(f - n) - fn/((f - n)·d) for a perspective one (GL's depth of
its projection, monotonic in d: the same comparisons as in linear depth).

percentage-closer filtering over a (2r + 1)-texel box with bilinear weights at its edges
(pcf = 2r + 1 texels; pcf = 0 is one nearest texel: hard edges).

`shadow_factor` is inlined into its callers and reads every array through the tuple
(``maps.depth[f, j, i]``), so that no array's reference count is updated per lookup (see
`phong._jit`; a call per lookup cost 14 atomic updates that the threads contend on, as much
as the lookup itself). The 4 x 4 taps of the default box (pcf = 3) are unrolled, branch-free;
they and the general box are compiled apart (uncounted, not inlined): most lookups pass the
box's nearest-depth test and need neither, and the shading kernels stay smaller (lookups 4%
faster, measured).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from phong._jit import kernel

F0, F1 = np.float32(0.0), np.float32(1.0)

# proj columns
PROJ_PERSPECTIVE, PROJ_TEXEL, PROJ_ZA, PROJ_ZB = 0, 1, 2, 3
PROJ_SIZE = 4
# params entries
PARAM_PCF, PARAM_BIAS, PARAM_SLOPE_BIAS, PARAM_NORMAL_BIAS = 0, 1, 2, 3


class ShadowMaps(NamedTuple):
    """The frame's shadow maps, in view space (`phong.raster.shadows`).

    depth : (T, R, R) float32 per map texel the nearest surface's window depth z in
        [0, 1], +inf where nothing was drawn; rows bottom first
    eye : (T, 3, 4) float32, the map's texel coordinates and depth from view space (affine
        rows): (x, y, d) = eye·(p, 1), d the linear depth of p along the map's axis, and
        texel coordinates (u, v) = (x, y) / d for a perspective map, (x, y) for an
        orthographic one (texel (i, j) spans [i, i + 1) x [j, j + 1))
    proj : (T, PROJ_SIZE) float32: perspective (1) or orthographic (0); the world size of
        one texel (at depth 1 for perspective maps); za, zb, window depth from linear depth
        d: z = za·d + zb (orthographic: za = 1/(f - n), zb = -n/(f - n)), z = za - zb/d
        (perspective: za = f/(f - n), zb = fn/(f - n))
    first : (L,) int32, the first map of each light, -1 for an unshadowed light
    per_light : (L,) int32 maps per light: 1, or 6 for a cube (faces +x, -x, +y, -y, +z,
        -z of view space)
    center : (L, 3) float32, the light's view-space position (picks a cube's face)
    params : (4,) float32: pcf box width, bias, slope_bias, normal_bias (in texels)
    """

    depth: np.ndarray
    eye: np.ndarray
    proj: np.ndarray
    first: np.ndarray
    per_light: np.ndarray
    center: np.ndarray
    params: np.ndarray


@kernel(inline=True)
def _cube_face(maps, i, px, py, pz):
    """The cube face (0..5: +x, -x, +y, -y, +z, -z) the direction from light i to p hits."""
    dx = px - maps.center[i, 0]
    dy = py - maps.center[i, 1]
    dz = pz - maps.center[i, 2]
    ax, ay, az = abs(dx), abs(dy), abs(dz)
    if ax >= ay and ax >= az:
        return 0 if dx >= 0.0 else 1
    if ay >= az:
        return 2 if dy >= 0.0 else 3
    return 4 if dz >= 0.0 else 5


@kernel(inline=True)
def _eye_row(maps, f, k, x, y, z):
    """Row k of map f's `eye` applied to the direction (x, y, z) (its linear part)."""
    return maps.eye[f, k, 0] * x + maps.eye[f, k, 1] * y + maps.eye[f, k, 2] * z


@kernel(inline=True)
def _passes(maps, f, j, i, ref):
    return F1 if ref <= maps.depth[f, j, i] else F0


@kernel(inline=True)
def _row4(maps, f, j, i, ref, fx):
    """Along row j, texels i .. i + 3 of the 4 x 4 box: Σ wx·[ref <= map], wx = 1 - fx, 1, 1,
    fx."""
    return ((F1 - fx) * _passes(maps, f, j, i, ref) + _passes(maps, f, j, i + 1, ref)
            + _passes(maps, f, j, i + 2, ref) + fx * _passes(maps, f, j, i + 3, ref))


@kernel(inline=True)
def _row_min(maps, f, j, i):
    return min(min(maps.depth[f, j, i], maps.depth[f, j, i + 1]),
               min(maps.depth[f, j, i + 2], maps.depth[f, j, i + 3]))


@kernel(inline=True)
def _pcf_4x4(maps, f, i, j, fx, fy, ref):
    """The pcf = 3 box (r = 1) of texels i .. i + 3, j .. j + 3, all inside the map, as
    `_pcf_box` computes it: 1 where ref <= the nearest of its 16 texels (most points: a
    minimum taken as a tree, which costs less than the taps), else the taps unrolled,
    without a branch per tap."""
    nearest = min(min(_row_min(maps, f, j, i), _row_min(maps, f, j + 1, i)),
                  min(_row_min(maps, f, j + 2, i), _row_min(maps, f, j + 3, i)))
    s = F1
    if ref > nearest:
        s = _taps_4x4(maps, f, i, j, fx, fy, ref)
    return s


@kernel(counted=False)
def _taps_4x4(maps, f, i, j, fx, fy, ref):
    """The pcf = 3 box's taps, unrolled, without a branch per tap (a tap fails: the
    weighted sum, never rounded to 1)."""
    return ((F1 - fy) * _row4(maps, f, j, i, ref, fx) + _row4(maps, f, j + 1, i, ref, fx)
            + _row4(maps, f, j + 2, i, ref, fx) + fy * _row4(maps, f, j + 3, i, ref, fx)
            ) / np.float32(9.0)


@kernel(counted=False)
def _pcf_box(maps, f, i0, j0, fx, fy, r, ref):
    """The (2r + 1)-texel box of texels i0 - r .. i0 + r + 1 (and j), weighted 1 - fx at its
    first column, fx at its last (and fy on rows), clamped to the map's edge."""
    n = maps.depth.shape[1]
    lit = F0
    hidden = 0  # taps in shadow: all lit gives exactly 1, not a sum of weights rounded
    for jj in range(j0 - r, j0 + r + 2):
        wy = F1
        if jj == j0 - r:
            wy = F1 - fy
        elif jj == j0 + r + 1:
            wy = fy
        row = min(max(jj, 0), n - 1)
        for ii in range(i0 - r, i0 + r + 2):
            if ref <= maps.depth[f, row, min(max(ii, 0), n - 1)]:
                wx = F1
                if ii == i0 - r:
                    wx = F1 - fx
                elif ii == i0 + r + 1:
                    wx = fx
                lit += wx * wy
            else:
                hidden += 1
    return F1 if hidden == 0 else lit / np.float32((2 * r + 1) * (2 * r + 1))


@kernel(inline=True)
def _pcf(maps, f, u, v, ref):
    """S at texel coordinates (u, v) of map f with reference depth ref: the PCF box of the
    module's docstring (pcf = params[PARAM_PCF]), or one nearest texel for pcf = 0."""
    n = maps.depth.shape[1]
    width = np.int64(maps.params[PARAM_PCF])
    s = F1
    if width <= 0:  # one nearest texel: hard edges
        i = min(max(np.int64(np.floor(u)), 0), n - 1)
        j = min(max(np.int64(np.floor(v)), 0), n - 1)
        s = F1 if ref <= maps.depth[f, j, i] else F0
    else:
        r = (width - 1) // 2
        x = u - np.float32(0.5)  # texel centres sit at half-integers
        y = v - np.float32(0.5)
        fl_x = np.floor(x)
        fl_y = np.floor(y)
        i0 = np.int64(fl_x)
        j0 = np.int64(fl_y)
        fx = np.float32(x - fl_x)
        fy = np.float32(y - fl_y)
        if r == 1 and i0 >= 1 and j0 >= 1 and i0 + 2 < n and j0 + 2 < n:
            s = _pcf_4x4(maps, f, i0 - 1, j0 - 1, fx, fy, ref)
        else:
            s = _pcf_box(maps, f, i0, j0, fx, fy, r, ref)
    return s


@kernel(inline=True)
def shadow_factor(maps, i, p, n, ndl):
    """S_i at view-space point p with unit normal n, ndl = n·L_i > 0: 1 lit, 0 in shadow.

    One exit (the result is assigned on every path): numba's inliner needs it."""
    s = F1
    f = maps.first[i]
    if f >= 0:
        px, py, pz = np.float32(p[0]), np.float32(p[1]), np.float32(p[2])
        if maps.per_light[i] == 6:
            f += _cube_face(maps, i, px, py, pz)
        persp = maps.proj[f, PROJ_PERSPECTIVE] != 0.0
        # (x, y, d) at p and along n, apart: the offset point's are x + off·x_n, ... (the
        # map's eye is affine), and the offset, which waits on d, is then one step
        d0 = _eye_row(maps, f, 2, px, py, pz) + maps.eye[f, 2, 3]
        x0 = _eye_row(maps, f, 0, px, py, pz) + maps.eye[f, 0, 3]
        y0 = _eye_row(maps, f, 1, px, py, pz) + maps.eye[f, 1, 3]
        nx, ny, nz = np.float32(n[0]), np.float32(n[1]), np.float32(n[2])
        c = min(max(np.float32(ndl), F0), F1)
        sin_t = np.float32(math.sqrt(max(F1 - c * c, F0)))
        if d0 > 0.0 or not persp:  # behind a perspective map (outside its cone): lit
            texel = maps.proj[f, PROJ_TEXEL] * (d0 if persp else F1)
            off = maps.params[PARAM_NORMAL_BIAS] * texel * sin_t
            d = d0 + off * _eye_row(maps, f, 2, nx, ny, nz)
            u = x0 + off * _eye_row(maps, f, 0, nx, ny, nz)
            v = y0 + off * _eye_row(maps, f, 1, nx, ny, nz)
            ref = d - texel * maps.params[PARAM_BIAS]  # the reference's linear depth
            za = maps.proj[f, PROJ_ZA]
            zb = maps.proj[f, PROJ_ZB]
            inside = True
            if persp:
                # 1/d (for u, v) and 1/ref (for z) from one division: r = 1/(d·ref); a ref
                # at or behind the light (a bias past the point) is lit, as in linear depth
                inside = d > 0.0
                dr = d * ref
                r = F1 / dr if inside and dr > 0.0 else F0
                inv = ref * r
                u *= inv
                v *= inv
                z = za - zb * (d * r) if r > 0.0 else -np.float32(np.inf)
            else:
                z = za * ref + zb
            res = np.float32(maps.depth.shape[1])
            # far outside the map (a point beside a perspective map's plane): lit, no index
            if inside and abs(u) < 4.0 * res and abs(v) < 4.0 * res:
                s = _pcf(maps, f, u, v, z)
    return s

