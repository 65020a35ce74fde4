"""Points on area lights for the ray tracer's soft shadows: S_i is the fraction of a light's
n shadow rays, one to each of n points on its area, that are unblocked.

area row (AREA_SIZE float32) per light, view space, written by `phong.trace.area.pack_area`:
    AREA_KIND : AREA_NONE (0, a point), AREA_RECTANGLE (1) or AREA_SPHERE (2)
    AREA_SAMPLES : n, the shadow rays per hit (1 for a point light)
    AREA_U, AREA_V : 3 each, a rectangle's edge vectors (corners centre ± u/2 ± v/2)
    AREA_RADIUS : a sphere's radius

The n points of a hit are a rank-1 lattice in [0, 1)², ((s + 1/2)/n, frac(s/φ)) for
s = 0 .. n-1, φ the golden ratio (the Fibonacci lattice: stratified for any n, one point in
each of n equal slabs along the first axis), Cranley-Patterson rotated by two offsets
hashed from the caller's seed (per hit and light), so that neighbouring hits see different
points and the noise is unstructured, yet every render is the same.

Notes
-----
Cranley and Patterson 1976 (the rotation); Keller, "Quasi-Monte Carlo image synthesis in a
nutshell" 2013 (rank-1 lattices); the sphere's cone sampling is pbrt-v4's
`Sphere::Sample(ctx, u)` (Pharr, Jakob, Humphreys, section 6.2.4).
"""

from __future__ import annotations

import math

import numpy as np

from phong._jit import kernel

AREA_NONE, AREA_RECTANGLE, AREA_SPHERE = 0, 1, 2
AREA_KIND = 0
AREA_SAMPLES = 1
AREA_U = 2
AREA_V = 5
AREA_RADIUS = 8
AREA_SIZE = 9

INV_PHI = 0.6180339887498949  # 1/φ = φ - 1: frac(s·φ) = frac(s/φ)
_M32 = np.uint64(0xFFFFFFFF)
_MUR1, _MUR2 = np.uint64(0x85EBCA6B), np.uint64(0xC2B2AE35)
_S13, _S16 = np.uint64(13), np.uint64(16)
_GOLDEN32 = np.uint64(0x9E3779B9)  # 2^32/φ, decorrelates the second offset from the first
_TO_UNIT = 1.0 / 4294967296.0  # 2^-32: a 32-bit hash to [0, 1)


@kernel(inline=True)
def _fmix32(h):
    """MurmurHash3's 32-bit finaliser of h (a uint64 below 2^32), in uint64 arithmetic
    masked to 32 bits (the products of two 32-bit numbers do not overflow 64)."""
    h ^= h >> _S16
    h = (h * _MUR1) & _M32
    h ^= h >> _S13
    h = (h * _MUR2) & _M32
    h ^= h >> _S16
    return h


@kernel(inline=True)
def seed_offsets(seed):
    """The two Cranley-Patterson offsets in [0, 1) of an integer seed (any sign, 64 bits:
    its high half is folded into the low one's hash)."""
    lo = np.uint64(seed & 0xFFFFFFFF)
    hi = np.uint64((seed >> 32) & 0xFFFFFFFF)
    h1 = _fmix32(lo ^ _fmix32((hi + _GOLDEN32) & _M32))
    h2 = _fmix32((h1 + _GOLDEN32) & _M32)
    return np.float64(h1) * _TO_UNIT, np.float64(h2) * _TO_UNIT


@kernel(inline=True)
def lattice_point(s, n, seed):
    """Point s of n of the rotated rank-1 lattice in [0, 1)²: (frac((s + 1/2)/n + o1),
    frac(s/φ + o2)), (o1, o2) = `seed_offsets(seed)`; float64."""
    o1, o2 = seed_offsets(seed)
    a = (s + 0.5) / n + o1
    b = s * INV_PHI + o2
    a -= math.floor(a)
    b -= math.floor(b)
    return a, b


@kernel(inline=True)
def _sphere_point(cx, cy, cz, r, px, py, pz, a, b):
    """The point of the sphere (centre c, radius r) seen from p in the direction (a, b) of
    the cone of the sphere's visible cap, uniform in solid angle: cos θ = 1 - a·(1 - cos
    θ_max), cos θ_max = sqrt(1 - r²/d²), φ = 2π·b about p→c; the sphere's centre when p
    is inside it or on it, or the radius is 0 (a radius below float32's range, packed).

    pbrt-v4 `Sphere::Sample(ctx, u)`: the point is c + r·n with n at the angle α from c→p,
    cos α = sin²θ / sin θ_max + cos θ·sqrt(1 - sin²θ / sin²θ_max) (the ray's nearest
    intersection, found without subtracting distances), so it lies on the sphere exactly.
    1 - cos θ_max is written sin²θ_max / (1 + cos θ_max), exact for small, far spheres.
    """
    wx, wy, wz = cx - px, cy - py, cz - pz
    d2 = wx * wx + wy * wy + wz * wz
    r2 = r * r
    if d2 <= r2 or not r2 > 0.0:
        return cx, cy, cz
    d = math.sqrt(d2)
    wx, wy, wz = wx / d, wy / d, wz / d
    sin2_max = r2 / d2
    cos_max = math.sqrt(max(0.0, 1.0 - sin2_max))
    k = a * (sin2_max / (1.0 + cos_max))  # 1 - cos θ
    cos_t = 1.0 - k
    sin2_t = k * (2.0 - k)
    cos_a = (sin2_t / math.sqrt(sin2_max)
             + cos_t * math.sqrt(max(0.0, 1.0 - sin2_t / sin2_max)))
    cos_a = min(cos_a, 1.0)
    sin_a = math.sqrt(max(0.0, 1.0 - cos_a * cos_a))
    phi = 2.0 * math.pi * b
    # an orthonormal frame (t1, t2, w): Duff et al. 2017, "Building an orthonormal basis,
    # revisited" (no branch on w but its sign)
    sign = math.copysign(1.0, wz)
    e = -1.0 / (sign + wz)
    f = wx * wy * e
    t1x, t1y, t1z = 1.0 + sign * wx * wx * e, sign * f, -sign * wx
    t2x, t2y, t2z = f, sign + wy * wy * e, -wy
    ca, sa = sin_a * math.cos(phi), sin_a * math.sin(phi)
    # n = -(sin α cos φ·t1 + sin α sin φ·t2 + cos α·w): towards p's side of the sphere
    nx = -(ca * t1x + sa * t2x + cos_a * wx)
    ny = -(ca * t1y + sa * t2y + cos_a * wy)
    nz = -(ca * t1z + sa * t2z + cos_a * wz)
    return cx + r * nx, cy + r * ny, cz + r * nz


@kernel(inline=True)
def area_point(area, i, center_x, center_y, center_z, px, py, pz, s, seed):
    """Point s (0 <= s < n, n = area[i, AREA_SAMPLES]) of light i's area, seen from the
    point p (the shaded point): (x, y, z) float32, view space.

    area : (L, AREA_SIZE) float32 rows; center : the light's position (its row's
        LIGHT_POSITION); seed : an integer per hit and light (the same seed, the same n
        points: the rotation of the lattice, `lattice_point`)
    Rectangle: centre + (a - 1/2)·u + (b - 1/2)·v, uniform in area. Sphere: a point of the
    cap visible from p, uniform in the solid angle it subtends (`_sphere_point`). A point
    light (AREA_NONE), n = 1, or p inside a sphere gives the centre.
    """
    kind = int(area[i, AREA_KIND])
    n = int(area[i, AREA_SAMPLES])
    if kind == AREA_NONE or n <= 1:
        return np.float32(center_x), np.float32(center_y), np.float32(center_z)
    a, b = lattice_point(s, n, seed)
    cx, cy, cz = np.float64(center_x), np.float64(center_y), np.float64(center_z)
    if kind == AREA_RECTANGLE:
        a -= 0.5
        b -= 0.5
        x = cx + a * area[i, AREA_U] + b * area[i, AREA_V]
        y = cy + a * area[i, AREA_U + 1] + b * area[i, AREA_V + 1]
        z = cz + a * area[i, AREA_U + 2] + b * area[i, AREA_V + 2]
        return np.float32(x), np.float32(y), np.float32(z)
    x, y, z = _sphere_point(cx, cy, cz, np.float64(area[i, AREA_RADIUS]), np.float64(px),
                            np.float64(py), np.float64(pz), a, b)
    return np.float32(x), np.float32(y), np.float32(z)
