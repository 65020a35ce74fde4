"""Texture sampling in plain Python, written from the OpenGL spec, not from the kernels.

Texel addressing, filters and level selection: OpenGL 2.1 §3.8.8-3.8.9. The wrap modes are
written as OpenGL 4.6 §8.14.2 (table 8.20) states them, on integer texel indices
(MIRRORED_REPEAT included), where the kernels follow GL 2.1's mirrored coordinate: the two
agree everywhere but at exact ties, so a match is a check of both. Levels are (h, w, 4)
arrays, the image's top row first (v = 1), as `phong.texture.Texture.levels` gives them.
"""

from __future__ import annotations

import math

import numpy as np

BORDER = -1  # an index that reads the border colour


def wrap_index(i: int, n: int, mode: str) -> int:
    """GL 4.6 table 8.20: the texel index i of an axis of n texels, wrapped; BORDER outside
    the image for the border modes."""
    if mode in ("clamp_to_border", "clamp"):
        return i if 0 <= i < n else BORDER
    if mode == "repeat":
        return i % n
    if mode == "clamp_to_edge":
        return min(max(i, 0), n - 1)
    assert mode == "mirrored_repeat"

    def mirror(a):
        return a if a >= 0 else -(1 + a)

    return min(max((n - 1) - mirror((i % (2 * n)) - n), 0), n - 1)


def texel(level: np.ndarray, i: int, j: int, border=(0.0, 0.0, 0.0, 0.0)) -> np.ndarray:
    """Texel (i, j) of a level, j counted from v = 0 (the image's bottom row); the border
    colour where i or j is BORDER."""
    if i == BORDER or j == BORDER:
        return np.array(border, dtype=np.float64)
    return level[level.shape[0] - 1 - j, i].astype(np.float64)


def _clamped(u: float, n: int, mode: str, linear: bool) -> float:
    """u = s·n after GL 2.1 §3.8.8's clamps: CLAMP clamps s to [0, 1] (nearest: the last
    texel at s = 1), CLAMP_TO_BORDER clamps s to [-1/2n, 1 + 1/2n]."""
    if mode == "clamp":
        u = min(max(u, 0.0), float(n))
        if not linear and u == n:
            u = n - 0.5
    elif mode == "clamp_to_border":
        u = min(max(u, -0.5), n + 0.5)
    return u


def nearest(level, u, v, wrap_s, wrap_t, border=(0.0, 0.0, 0.0, 0.0)):
    h, w = level.shape[:2]
    i = wrap_index(math.floor(_clamped(u * w, w, wrap_s, False)), w, wrap_s)
    j = wrap_index(math.floor(_clamped(v * h, h, wrap_t, False)), h, wrap_t)
    return texel(level, i, j, border)


def linear(level, u, v, wrap_s, wrap_t, border=(0.0, 0.0, 0.0, 0.0)):
    h, w = level.shape[:2]
    x = _clamped(u * w, w, wrap_s, True) - 0.5
    y = _clamped(v * h, h, wrap_t, True) - 0.5
    i0, j0 = math.floor(x), math.floor(y)
    a, b = x - i0, y - j0
    i1, j1 = wrap_index(i0 + 1, w, wrap_s), wrap_index(j0 + 1, h, wrap_t)
    i0, j0 = wrap_index(i0, w, wrap_s), wrap_index(j0, h, wrap_t)
    return ((1 - a) * (1 - b) * texel(level, i0, j0, border)
            + a * (1 - b) * texel(level, i1, j0, border)
            + (1 - a) * b * texel(level, i0, j1, border) + a * b * texel(level, i1, j1, border))


def sample(levels, min_filter, mag_filter, wrap_s, wrap_t, u, v, lod,
           border=(0.0, 0.0, 0.0, 0.0)):
    """RGBA (float64) of a texture with these GL sampler settings (names as
    `phong.texture.Sampler`'s) at (u, v) with lambda = lod."""
    c = 0.5 if mag_filter == "linear" and min_filter in (
        "nearest_mipmap_nearest", "nearest_mipmap_linear") else 0.0
    if lod <= c:
        f = linear if mag_filter == "linear" else nearest
        return f(levels[0], u, v, wrap_s, wrap_t, border)
    if min_filter in ("nearest", "linear"):
        f = linear if min_filter == "linear" else nearest
        return f(levels[0], u, v, wrap_s, wrap_t, border)
    f = linear if min_filter.startswith("linear") else nearest
    q = len(levels) - 1
    if min_filter.endswith("mipmap_nearest"):
        if lod <= 0.5:
            d = 0
        elif lod <= q + 0.5:
            d = math.ceil(lod + 0.5) - 1
        else:
            d = q
        return f(levels[d], u, v, wrap_s, wrap_t, border)
    if lod >= q:
        return f(levels[q], u, v, wrap_s, wrap_t, border)
    d1 = math.floor(lod)
    frac = lod - d1
    return ((1 - frac) * f(levels[d1], u, v, wrap_s, wrap_t, border)
            + frac * f(levels[d1 + 1], u, v, wrap_s, wrap_t, border))


def lod(dudx, dvdx, dudy, dvdy, w, h):
    """GL 2.1 eq. 3.18 with the maximum of the two lengths: log2(rho)."""
    rho = max(math.hypot(dudx * w, dvdx * h), math.hypot(dudy * w, dvdy * h))
    return math.log2(rho)


# GL 2.1 table 3.19: face -> (sc, tc, ma) of r
CUBE_TABLE = {"+x": lambda r: (-r[2], -r[1], r[0]), "-x": lambda r: (r[2], -r[1], r[0]),
              "+y": lambda r: (r[0], r[2], r[1]), "-y": lambda r: (r[0], -r[2], r[1]),
              "+z": lambda r: (r[0], -r[1], r[2]), "-z": lambda r: (-r[0], -r[1], r[2])}


def cube_direction(face: str, s: float, t: float) -> np.ndarray:
    """The unit direction whose cube-map coordinates are (s, t) on `face`: table 3.19 solved
    for the two minor components (sc and tc are linear in them; |ma| = 1)."""
    axis, sign = "xyz".index(face[1]), (1.0 if face[0] == "+" else -1.0)
    r0 = np.zeros(3)
    r0[axis] = sign
    others = [k for k in range(3) if k != axis]
    base = np.array(CUBE_TABLE[face](r0)[:2])
    cols = [np.array(CUBE_TABLE[face](r0 + np.eye(3)[k])[:2]) - base for k in others]
    x = np.linalg.solve(np.column_stack(cols), np.array([2 * s - 1, 2 * t - 1]) - base)
    r = r0.copy()
    r[others] = x
    return r / np.linalg.norm(r)


def equirect_direction(u: float, v_top: float) -> np.ndarray:
    """Mitsuba 3's latitude-longitude map: u = atan2(x, -z)/2pi, v_top = acos(y)/pi (from the
    image's top row)."""
    phi, theta = 2 * math.pi * u, math.pi * v_top
    return np.array([math.sin(phi) * math.sin(theta), math.cos(theta),
                     -math.cos(phi) * math.sin(theta)])


def sphere_map_st(r) -> tuple[float, float]:
    """GL 2.1 §2.11.4."""
    m = 2 * math.sqrt(r[0] ** 2 + r[1] ** 2 + (r[2] + 1) ** 2)
    return r[0] / m + 0.5, r[1] / m + 0.5
