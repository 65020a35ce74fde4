"""Texture sampling: GL's texel addressing, filters and mipmap levels, and environment maps.

Per-sample helpers (`kernel(inline=True)`) that the fragment stage calls, and two loops over
many samples (`sample_texture_many`, `sample_environment_many`) for the Python side and tests.
The images of a frame are packed into one `TextureData` (`phong.texture.pack_textures`).

Notes
-----
OpenGL 2.1 spec, section 3.8.8: with u = s·w_l, nearest takes texel i = floor(u); linear
takes i0 = floor(u - 1/2), i1 = i0 + 1 blended by alpha = frac(u - 1/2); REPEAT wraps the
integer indices mod w, CLAMP_TO_EDGE clamps them to [0, w - 1] (the same texels as clamping
s to [1/2w, 1 - 1/2w]); MIRRORED_REPEAT (section 3.8.7) mirrors s first, as Mesa's
s_texfilter.c does. CLAMP_TO_BORDER clamps u = s·w to [-1/2, w + 1/2] and CLAMP clamps s to
[0, 1] (nearest: the edge texel at s = 1); an index then outside [0, w - 1] takes the
entry's border colour (GL 2.1 §3.8.8: a texture without a border image uses
TEXTURE_BORDER_COLOR), so linear filtering blends it in at the edges. Mipmap levels:
lambda <= c magnifies (c = 1/2 when the mag filter is LINEAR and the min filter
NEAREST_MIPMAP_*, else 0, section 3.8.9); MIPMAP_NEAREST takes
level ceil(lambda + 1/2) - 1, MIPMAP_LINEAR blends floor(lambda) and floor(lambda) + 1 by
frac(lambda), both clamped to the last level.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from phong._jit import claim, kernel, run_parallel

# wrap modes, per axis
WRAP_REPEAT, WRAP_CLAMP_TO_EDGE, WRAP_MIRRORED_REPEAT, WRAP_CLAMP_TO_BORDER, WRAP_CLAMP = range(5)
# filters: GL's six minification filters in GL's order; a mag filter is NEAREST or LINEAR
(FILTER_NEAREST, FILTER_LINEAR, FILTER_NEAREST_MIPMAP_NEAREST, FILTER_LINEAR_MIPMAP_NEAREST,
 FILTER_NEAREST_MIPMAP_LINEAR, FILTER_LINEAR_MIPMAP_LINEAR) = range(6)
# environment kinds
ENV_CUBE, ENV_EQUIRECT, ENV_SPHERE = 0, 1, 2
# cube faces, GL's order of targets (TEXTURE_CUBE_MAP_POSITIVE_X + face)
FACE_PX, FACE_NX, FACE_PY, FACE_NY, FACE_PZ, FACE_NZ = range(6)

LOD_FLOOR = -1000.0  # GL's default TEXTURE_MIN_LOD: the lod of a zero footprint
F0, F1 = np.float32(0.0), np.float32(1.0)


class TextureData(NamedTuple):
    """The textures of a frame (or of one environment), packed for the kernels.

    Entry ``tex`` (0 <= tex < T) is an image with its sampler state; entries may share one
    image's levels. Level ``l`` (0 <= l < L, all entries' levels in one list) is a w x h
    image stored row after row from v = 0 (GL's row order: the image file's bottom row
    first): texel (i, j) is ``texels[level_offset[l] + j * level_w[l] + i]``.

    texels : (N, 4) float32, RGBA of the levels stored as floats
    level_offset : (L,) int64, the row of `texels` (or of `texels8`) where level l starts
    level_w, level_h : (L,) int32, the level's width and height (GL: floor(size / 2^l), >= 1)
    first_level : (T,) int32, the row in the level arrays of entry tex's level 0
    num_levels : (T,) int32, its number of levels (1 + floor(log2(max(w, h))))
    wrap_s, wrap_t : (T,) int32, WRAP_* codes
    min_filter : (T,) int32, FILTER_* code (any of the six)
    mag_filter : (T,) int32, FILTER_NEAREST or FILTER_LINEAR
    texels8 : (M, 4) uint8, RGBA·255 of the levels stored as bytes: those whose every value
        is a whole number of 255ths (8-bit images, as GL's unsigned-byte uploads are), a
        quarter of the memory, so a quarter of the cache lines a sample waits for
    level_u8 : (L,) uint8, 1 where level l is in `texels8`, 0 where in `texels`
    border : (T, 4) float32, entry tex's border colour (RGBA in [0, 1]), which
        WRAP_CLAMP_TO_BORDER and WRAP_CLAMP read outside the image
    """

    texels: np.ndarray
    level_offset: np.ndarray
    level_w: np.ndarray
    level_h: np.ndarray
    first_level: np.ndarray
    num_levels: np.ndarray
    wrap_s: np.ndarray
    wrap_t: np.ndarray
    min_filter: np.ndarray
    mag_filter: np.ndarray
    texels8: np.ndarray
    level_u8: np.ndarray
    border: np.ndarray


class EnvironmentData(NamedTuple):
    """An environment map for the kernels: a `TextureData`'s fields (flat, not nested: numba's
    parallel loops take no tuple inside a tuple), with the map's kind first.

    kind : (1,) int32, ENV_CUBE, ENV_EQUIRECT or ENV_SPHERE
    texels ... level_u8 : as `TextureData`; a cube's six faces are entries 0-5 in GL's
        order (+X, -X, +Y, -Y, +Z, -Z), an equirectangular or sphere map is entry 0
    """

    kind: np.ndarray
    texels: np.ndarray
    level_offset: np.ndarray
    level_w: np.ndarray
    level_h: np.ndarray
    first_level: np.ndarray
    num_levels: np.ndarray
    wrap_s: np.ndarray
    wrap_t: np.ndarray
    min_filter: np.ndarray
    mag_filter: np.ndarray
    texels8: np.ndarray
    level_u8: np.ndarray
    border: np.ndarray


@kernel(inline=True)
def texture_lod(dudx, dvdx, dudy, dvdy, w, h):
    """lambda = log2(rho), rho = max(|d(u·w, v·h)/dx|, |d(u·w, v·h)/dy|): GL 2.1 §3.8.8
    (eq. 3.18, the maximum of the two lengths); w, h of level 0. LOD_FLOOR when rho = 0."""
    ax, ay = dudx * w, dvdx * h
    bx, by = dudy * w, dvdy * h
    rho = max(math.sqrt(ax * ax + ay * ay), math.sqrt(bx * bx + by * by))
    if not rho > 0.0:  # zero (or NaN) footprint
        return np.float32(LOD_FLOOR)
    return np.float32(max(math.log2(rho), LOD_FLOOR))


@kernel(inline=True)
def texture_size(atlas, tex):
    """Width and height of level 0 of entry tex (for `texture_lod`)."""
    lvl = atlas.first_level[tex]
    return atlas.level_w[lvl], atlas.level_h[lvl]


BIG = 1048576.0  # 2^20: beyond it a coordinate is first reduced (its index fits int64)


@kernel(inline=True)
def _finite(s, wrap):
    """s, or 0 where it is NaN or infinite (its texel index would be undefined); a |s| beyond
    2^20 reduced first to what its wrap makes of it (mod 1 for repeat, mod 2 for mirrored
    repeat, to [-1, 2] for clamp), so that s·n stays far inside int64."""
    if not (abs(s) < np.inf):
        return 0.0
    if abs(s) <= BIG:
        return s
    if wrap == WRAP_REPEAT:  # np.floor: numba's math.floor returns an int64, which overflows
        return s - np.floor(s)
    if wrap == WRAP_MIRRORED_REPEAT:
        return s - 2.0 * np.floor(0.5 * s)
    return min(max(s, -1.0), 2.0)


@kernel(inline=True)
def _mirror(s):
    """GL 2.1 §3.8.7 MIRRORED_REPEAT: frac(s) where floor(s) is even, 1 - frac(s) where odd."""
    f = math.floor(s)
    if np.int64(f) & 1:
        return 1.0 - (s - f)
    return s - f


@kernel(inline=True)
def _clamp_index(i, n):
    return min(max(i, 0), n - 1)


@kernel(inline=True)
def _coordinate(s, wrap):
    """s made ready for `_axis`, once per sample for every level: finite (`_finite`), and
    mirrored for MIRRORED_REPEAT (`_mirror`)."""
    s = _finite(np.float64(s), wrap)
    if wrap == WRAP_MIRRORED_REPEAT:
        s = _mirror(s)
    elif wrap == WRAP_CLAMP:
        s = min(max(s, 0.0), 1.0)
    return s


@kernel(inline=True)
def _axis(s, n, wrap, linear):
    """Along one axis of n texels, s from `_coordinate`: the texels i0, i1 to blend and the
    weight alpha of i1 (float32). Nearest: i0 = i1 = floor(u), u = s·n; linear:
    i0 = floor(u - 1/2), i1 = i0 + 1."""
    x = s * n
    if wrap == WRAP_CLAMP_TO_BORDER:
        x = min(max(x, -0.5), n + 0.5)
    x = x - 0.5 if linear else x
    f = np.floor(x)  # a float: alpha = x - f needs no conversion back from int64
    i0 = np.int64(f)
    alpha = np.float32(x - f) if linear else F0
    i1 = i0 + 1 if linear else i0
    if wrap == WRAP_REPEAT:
        # i mod n (never negative), by a division only where i is off the texture: integer
        # division costs tens of cycles, four of them per bilinear lookup
        if i0 < 0 or i0 >= n:
            i0 = i0 % n
            i1 = i0 + 1 if linear else i0
        if i1 >= n:
            i1 = i1 - n
        return i0, i1, alpha
    if wrap == WRAP_CLAMP_TO_BORDER or (wrap == WRAP_CLAMP and linear):
        return i0, i1, alpha  # -1 or n: the border (`_filter_border`)
    # clamp to edge; a mirrored s = 1 lands on the last texel
    return _clamp_index(i0, n), _clamp_index(i1, n), alpha


@kernel(inline=True)
def _blend(atlas, k00, k10, k01, k11, w00, w10, w01, w11, c):
    # float32 weights times float32 texels: no conversion per texel and channel (32 per
    # trilinear sample, measured). Texels read through the tuple (`_jit`'s rule 2: no array
    # bound to a local name), at unsigned rows: numba checks a signed index for negative
    # wraparound at every read
    return (w00 * atlas.texels[k00, c] + w10 * atlas.texels[k10, c]
            + w01 * atlas.texels[k01, c] + w11 * atlas.texels[k11, c])


@kernel(inline=True)
def _blend8(atlas, k00, k10, k01, k11, w00, w10, w01, w11, c):
    # bytes weighted, then scaled to [0, 1] once (to a rounding of the float texels' blend)
    return (w00 * np.float32(atlas.texels8[k00, c]) + w10 * np.float32(atlas.texels8[k10, c])
            + w01 * np.float32(atlas.texels8[k01, c])
            + w11 * np.float32(atlas.texels8[k11, c])) * np.float32(1.0 / 255.0)


@kernel(inline=True)
def _texel(atlas, lvl, k, c):
    """Channel c of row k of level lvl, in [0, 1] (float32)."""
    if atlas.level_u8[lvl]:
        return np.float32(atlas.texels8[k, c]) * np.float32(1.0 / 255.0)
    return atlas.texels[k, c]


@kernel(inline=True)
def _border_texel(atlas, tex, lvl, base, w, h, i, j, c):
    """Channel c of texel (i, j) of level lvl (w x h, from row base), or of the entry's
    border colour where (i, j) is outside the level."""
    if 0 <= i < w and 0 <= j < h:
        return _texel(atlas, lvl, np.uint64(base + j * w + i), c)
    return atlas.border[tex, c]


@kernel(inline=True)
def _border_blend(atlas, tex, lvl, base, w, h, i0, i1, j0, j1, a, b, c):
    return ((F1 - a) * (F1 - b) * _border_texel(atlas, tex, lvl, base, w, h, i0, j0, c)
            + a * (F1 - b) * _border_texel(atlas, tex, lvl, base, w, h, i1, j0, c)
            + (F1 - a) * b * _border_texel(atlas, tex, lvl, base, w, h, i0, j1, c)
            + a * b * _border_texel(atlas, tex, lvl, base, w, h, i1, j1, c))


@kernel(counted=False)  # the border modes' path, apart: the others' stays small
def _filter_border(atlas, tex, lvl, i0, i1, j0, j1, a, b):
    """RGBA (float32) of the four texels (i, j) of level lvl weighted by a, b, each the
    entry's border colour where i or j is outside the level."""
    w, h = np.int64(atlas.level_w[lvl]), np.int64(atlas.level_h[lvl])
    base = atlas.level_offset[lvl]
    r = g = bl = al = F1
    for c in range(4):  # a loop over the channels: one inlined copy of the blend to compile
        x = np.float32(_border_blend(atlas, tex, lvl, base, w, h, i0, i1, j0, j1, a, b, c))
        r, g, bl, al = (x, g, bl, al) if c == 0 else (r, x, bl, al) if c == 1 else (
            (r, g, x, al) if c == 2 else (r, g, bl, x))
    return r, g, bl, al


# compiled once and inlined by LLVM at sample_texture's two calls (see sample_texture)
@kernel(counted=False, llvm_inline=True)
def _filter_level(atlas, tex, lvl, s, t, wrap_s, wrap_t, linear):
    """RGBA (float32) of level lvl at (s, t) (`_coordinate`'s): bilinear, or nearest (one
    texel four times, weight 1: one code path, so that inlining stays small)."""
    w, h = atlas.level_w[lvl], atlas.level_h[lvl]
    i0, i1, a = _axis(s, w, wrap_s, linear)
    j0, j1, b = _axis(t, h, wrap_t, linear)
    if wrap_s >= WRAP_CLAMP_TO_BORDER or wrap_t >= WRAP_CLAMP_TO_BORDER:
        return _filter_border(atlas, tex, lvl, i0, i1, j0, j1, a, b)
    base = atlas.level_offset[lvl]
    k00, k10 = np.uint64(base + j0 * w + i0), np.uint64(base + j0 * w + i1)
    k01, k11 = np.uint64(base + j1 * w + i0), np.uint64(base + j1 * w + i1)
    w00, w10, w01, w11 = (F1 - a) * (F1 - b), a * (F1 - b), (F1 - a) * b, a * b
    u8 = atlas.level_u8[lvl]
    r = g = bl = al = F1
    for c in range(4):  # a loop over the channels: one inlined copy of each blend to compile
        if u8:
            x = np.float32(_blend8(atlas, k00, k10, k01, k11, w00, w10, w01, w11, c))
        else:
            x = np.float32(_blend(atlas, k00, k10, k01, k11, w00, w10, w01, w11, c))
        r, g, bl, al = (x, g, bl, al) if c == 0 else (r, x, bl, al) if c == 1 else (
            (r, g, x, al) if c == 2 else (r, g, bl, x))
    return r, g, bl, al


@kernel(inline=True)
def _levels(atlas, tex, lod):
    """GL's choice of levels for lambda = lod: (d1, d2, frac, linear): blend level d1 and d2
    (of entry tex) by frac, each filtered bilinearly if linear, else nearest."""
    minf, magf = atlas.min_filter[tex], atlas.mag_filter[tex]
    lam = np.float64(lod)
    if not abs(lam) < 1000.0:  # NaN, infinite or past GL's default MIN/MAX_LOD
        lam = LOD_FLOOR if lam < 0.0 else (1000.0 if lam > 0.0 else 0.0)
    c = 0.0
    if magf == FILTER_LINEAR and (minf == FILTER_NEAREST_MIPMAP_NEAREST
                                  or minf == FILTER_NEAREST_MIPMAP_LINEAR):
        c = 0.5  # a minified texture must not look sharper than a magnified one (§3.8.9)
    if lam <= c:  # magnified
        return 0, 0, 0.0, magf == FILTER_LINEAR
    if minf == FILTER_NEAREST or minf == FILTER_LINEAR:
        return 0, 0, 0.0, minf == FILTER_LINEAR
    q = np.int64(atlas.num_levels[tex] - 1)
    linear = minf == FILTER_LINEAR_MIPMAP_NEAREST or minf == FILTER_LINEAR_MIPMAP_LINEAR
    if minf == FILTER_NEAREST_MIPMAP_NEAREST or minf == FILTER_LINEAR_MIPMAP_NEAREST:
        d = np.int64(0) if lam <= 0.5 else min(np.int64(math.ceil(lam + 0.5)) - 1, q)
        return d, d, 0.0, linear
    if lam >= q:
        return q, q, 0.0, linear
    d1 = np.int64(math.floor(lam))
    return d1, d1 + 1, lam - d1, linear


# compiled once per atlas type, uncounted, and inlined by LLVM where it is called: inlined
# by numba (a copy typed at each of its ten calls, each with two levels of eight blends), it
# was most of a textured scene's first compile (Spot: 243 s, a bump-mapped normal's four
# samples alone 116 s, measured)
@kernel(counted=False, llvm_inline=True)
def sample_texture(atlas, tex, u, v, lod):
    """RGBA (float32) of entry tex of `atlas` (a `TextureData`) at texture coordinates (u, v)
    with level of detail lod (lambda: `texture_lod`, or a constant), filtered by the entry's
    min filter when minified and its mag filter when magnified (GL 2.1 §3.8.8-3.8.9)."""
    d1, d2, fr, linear = _levels(atlas, tex, lod)
    first = np.int64(atlas.first_level[tex])
    wrap_s, wrap_t = atlas.wrap_s[tex], atlas.wrap_t[tex]
    s, t = _coordinate(u, wrap_s), _coordinate(v, wrap_t)
    r, g, b, a = _filter_level(atlas, tex, first + d1, s, t, wrap_s, wrap_t, linear)
    if fr > 0.0:
        r2, g2, b2, a2 = _filter_level(atlas, tex, first + d2, s, t, wrap_s, wrap_t, linear)
        f = np.float32(fr)
        r, g = (F1 - f) * r + f * r2, (F1 - f) * g + f * g2
        b, a = (F1 - f) * b + f * b2, (F1 - f) * a + f * a2
    return np.float32(r), np.float32(g), np.float32(b), np.float32(a)


@kernel(inline=True)
def cube_face_coords(rx, ry, rz):
    """GL 2.1 §3.8.6, table 3.19: the face (FACE_*) of direction r and its (s, t) in [0, 1],
    s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2. Ties go to X, then Y, as in Mesa."""
    ax, ay, az = abs(rx), abs(ry), abs(rz)
    if ax >= ay and ax >= az:
        face, sc, tc, ma = (FACE_PX, -rz, -ry, ax) if rx >= 0.0 else (FACE_NX, rz, -ry, ax)
    elif ay >= az:
        face, sc, tc, ma = (FACE_PY, rx, rz, ay) if ry >= 0.0 else (FACE_NY, rx, -rz, ay)
    else:
        face, sc, tc, ma = (FACE_PZ, rx, -ry, az) if rz >= 0.0 else (FACE_NZ, -rx, -ry, az)
    if not ma > 0.0:  # the zero vector: GL leaves it undefined; the centre of +X
        return FACE_PX, 0.5, 0.5
    return face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0)


@kernel(inline=True)
def equirect_coords(dx, dy, dz):
    """(u, v) of a unit direction in a latitude-longitude map, Mitsuba 3's convention: +Y up,
    u = atan2(x, -z)/2pi mod 1 (0 at -Z, 1/4 at +X, 1/2 at +Z), v = 1 - acos(y)/pi (the
    image's top row, v = 1, is +Y)."""
    u = math.atan2(dx, -dz) * (0.5 / math.pi)
    if u < 0.0:
        u += 1.0
    n = math.sqrt(dx * dx + dy * dy + dz * dz)
    y = dy / n if n > 0.0 else 1.0
    return u, 1.0 - math.acos(min(max(y, -1.0), 1.0)) / math.pi


@kernel(inline=True)
def sphere_map_coords(rx, ry, rz):
    """GL 2.1 §2.11.4 GL_SPHERE_MAP: m = 2 sqrt(rx² + ry² + (rz + 1)²), s = rx/m + 1/2,
    t = ry/m + 1/2, r the unit reflection vector in eye space. For r = (0, 0, -1), where
    m = 0 and GL divides by zero, this gives (1/2, 0), a point of the map's rim."""
    m = 2.0 * math.sqrt(rx * rx + ry * ry + (rz + 1.0) * (rz + 1.0))
    if not m > 0.0:
        return 0.5, 0.0
    return rx / m + 0.5, ry / m + 0.5


@kernel(inline=True)
def sample_environment_lod(env, dx, dy, dz, lod):
    """RGB (float32) of `env` (an `EnvironmentData`) along direction d (need not be unit),
    with level of detail lod (<= 0: bilinear on level 0). d is in world space for cube and
    equirectangular maps (as GL's cube maps, no rotation is applied), the eye-space
    reflection vector for a sphere map."""
    tex, s, t = 0, 0.5, 0.5
    kind = env.kind[0]
    if kind == ENV_CUBE:
        tex, s, t = cube_face_coords(dx, dy, dz)
        # a face's rows are stored as a 2D texture's (image top row at v = 1): GL's t = 0
        # is the face image's top row, so v = 1 - t
        t = 1.0 - t
    elif kind == ENV_EQUIRECT:
        s, t = equirect_coords(dx, dy, dz)
    else:
        n = math.sqrt(dx * dx + dy * dy + dz * dz)
        if n > 0.0:
            s, t = sphere_map_coords(dx / n, dy / n, dz / n)
        else:
            s, t = sphere_map_coords(0.0, 0.0, 1.0)
    r, g, b, _a = sample_texture(env, tex, s, t, lod)  # env has TextureData's fields
    return r, g, b


@kernel(inline=True)
def sample_environment(env, dx, dy, dz):
    """RGB (float32) of `env` along direction d, bilinear on mipmap level 0."""
    return sample_environment_lod(env, dx, dy, dz, LOD_FLOOR)


CHUNK = 4096  # samples a thread takes at a time


def sample_texture_many(atlas, tex, uv, lod) -> np.ndarray:
    """(N, 4) float32 RGBA of entry tex at each row of uv (N, 2) with lod (N,)."""
    out = np.empty((uv.shape[0], 4), np.float32)
    run_parallel(_texture_chunks, -(-uv.shape[0] // CHUNK), atlas, tex, uv, lod, out)
    return out


@kernel(counted=False)
def _texture_chunks(atlas, tex, uv, lod, out, work):
    """The chunks of `sample_texture_many` that this thread claims from `work`."""
    while True:
        lo = claim(work) * CHUNK
        if lo >= uv.shape[0]:
            break
        for k in range(lo, min(uv.shape[0], lo + CHUNK)):
            r, g, b, a = sample_texture(atlas, tex, uv[k, 0], uv[k, 1], lod[k])
            out[k, 0], out[k, 1], out[k, 2], out[k, 3] = r, g, b, a


def sample_environment_many(env, directions, lod) -> np.ndarray:
    """(N, 3) float32 RGB of `env` along each row of directions (N, 3) with lod (N,)."""
    out = np.empty((directions.shape[0], 3), np.float32)
    run_parallel(_environment_chunks, -(-directions.shape[0] // CHUNK), env, directions, lod,
                 out)
    return out


@kernel(counted=False)
def _environment_chunks(env, directions, lod, out, work):
    """The chunks of `sample_environment_many` that this thread claims from `work`."""
    while True:
        lo = claim(work) * CHUNK
        if lo >= directions.shape[0]:
            break
        for k in range(lo, min(directions.shape[0], lo + CHUNK)):
            r, g, b = sample_environment_lod(env, directions[k, 0], directions[k, 1],
                                             directions[k, 2], lod[k])
            out[k, 0], out[k, 1], out[k, 2] = r, g, b
