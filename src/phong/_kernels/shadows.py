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
    S  = mean over the PCF box of [d - bias·t <= map(u + i, v + j)]

percentage-closer filtering over a (2r + 1)-texel box with bilinear weights at its edges
(pcf = 2r + 1 texels; pcf = 0 is one nearest texel: hard edges).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from phong._jit import kernel, prange

F0, F1 = np.float32(0.0), np.float32(1.0)

# proj columns
PROJ_PERSPECTIVE, PROJ_SX, PROJ_SY, PROJ_OX, PROJ_OY, PROJ_TEXEL = 0, 1, 2, 3, 4, 5
PROJ_SIZE = 6
# params entries
PARAM_PCF, PARAM_BIAS, PARAM_SLOPE_BIAS, PARAM_NORMAL_BIAS = 0, 1, 2, 3


class ShadowMaps(NamedTuple):
    """The frame's shadow maps, in view space (`phong.raster.shadows`).

    depth : (T, R, R) float32 per map texel the nearest surface's linear depth along the
        map's axis (light eye space -z), +inf where nothing was drawn; rows bottom first
    eye : (T, 3, 4) float32, light eye space from view space (affine rows)
    proj : (T, PROJ_SIZE) float32: perspective (1) or orthographic (0); sx, sy, ox, oy with
        ndc = s·q + o (orthographic) or s·q / -q_z (perspective); the world size of one
        texel (at depth 1 for perspective maps)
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
def _to_eye(maps, f, x, y, z):
    e = maps.eye
    return (e[f, 0, 0] * x + e[f, 0, 1] * y + e[f, 0, 2] * z + e[f, 0, 3],
            e[f, 1, 0] * x + e[f, 1, 1] * y + e[f, 1, 2] * z + e[f, 1, 3],
            e[f, 2, 0] * x + e[f, 2, 1] * y + e[f, 2, 2] * z + e[f, 2, 3])


@kernel(inline=True)
def _texel(depth, f, i, j):
    """map f's texel (column i, row j), clamped to the edge."""
    n = depth.shape[1]
    return depth[f, min(max(j, 0), n - 1), min(max(i, 0), n - 1)]


@kernel  # not inlined: compiled once, not into every shading variant (compile time)
def shadow_factor(maps, i, p, n, ndl):
    """S_i at view-space point p with unit normal n, ndl = n·L_i > 0: 1 lit, 0 in shadow."""
    f = maps.first[i]
    if f < 0:
        return F1
    px, py, pz = np.float32(p[0]), np.float32(p[1]), np.float32(p[2])
    if maps.per_light[i] == 6:
        f += _cube_face(maps, i, px, py, pz)
    persp = maps.proj[f, PROJ_PERSPECTIVE] != 0.0
    texel = maps.proj[f, PROJ_TEXEL]
    if persp:
        q = _to_eye(maps, f, px, py, pz)
        if q[2] >= 0.0:
            return F1  # behind the light's map: outside its cone
        texel *= -q[2]
    c = min(max(np.float32(ndl), F0), F1)
    sin_t = np.float32(math.sqrt(max(F1 - c * c, F0)))
    off = maps.params[PARAM_NORMAL_BIAS] * texel * sin_t
    qx, qy, qz = _to_eye(maps, f, px + off * n[0], py + off * n[1], pz + off * n[2])
    d = -qz
    res = maps.depth.shape[1]
    if persp:
        if d <= 0.0:
            return F1
        u = (maps.proj[f, PROJ_SX] * qx / d + 1.0) * 0.5 * res
        v = (maps.proj[f, PROJ_SY] * qy / d + 1.0) * 0.5 * res
    else:
        u = (maps.proj[f, PROJ_SX] * qx + maps.proj[f, PROJ_OX] + 1.0) * 0.5 * res
        v = (maps.proj[f, PROJ_SY] * qy + maps.proj[f, PROJ_OY] + 1.0) * 0.5 * res
    if not (abs(u) < 4.0 * res and abs(v) < 4.0 * res):
        return F1  # far outside the map (a point beside a perspective map's plane): no index
    width = np.int64(maps.params[PARAM_PCF])
    r = (width - 1) // 2 if width > 0 else 0
    ref = d - texel * maps.params[PARAM_BIAS]
    if width <= 0:  # one nearest texel: hard edges
        return F1 if ref <= _texel(maps.depth, f, np.int64(math.floor(u)),
                                   np.int64(math.floor(v))) else F0
    x = u - 0.5
    y = v - 0.5
    i0 = np.int64(math.floor(x))
    j0 = np.int64(math.floor(y))
    fx = np.float32(x - i0)
    fy = np.float32(y - j0)
    lit = F0
    hidden = 0  # taps in shadow: all lit gives exactly 1, not a sum of weights rounded
    for jj in range(j0 - r, j0 + r + 2):
        wy = F1
        if jj == j0 - r:
            wy = F1 - fy
        elif jj == j0 + r + 1:
            wy = fy
        for ii in range(i0 - r, i0 + r + 2):
            if ref <= _texel(maps.depth, f, ii, jj):
                wx = F1
                if ii == i0 - r:
                    wx = F1 - fx
                elif ii == i0 + r + 1:
                    wx = fx
                lit += wx * wy
            else:
                hidden += 1
    if hidden == 0:
        return F1
    return lit / np.float32((2 * r + 1) * (2 * r + 1))


@kernel(parallel=True)
def linearize_depth(window, near, far, perspective, out):
    """out = linear depth along the map's axis of window depths in [0, 1] (GL's depth
    range), +inf where the map was left clear (1.0): near + z·(far - near) for an
    orthographic map, 2fn / (f + n - (2z - 1)(f - n)) for a perspective one."""
    h, w = window.shape
    for j in prange(h):
        for i in range(w):
            z = window[j, i]
            if z >= 1.0:
                out[j, i] = np.inf
            elif perspective:
                out[j, i] = 2.0 * far * near / (far + near - (2.0 * z - 1.0) * (far - near))
            else:
                out[j, i] = near + z * (far - near)
