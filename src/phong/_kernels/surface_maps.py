"""Material maps at a sample: texture coordinates, level of detail, and what each map changes.

`SurfaceMaps` holds a frame's UVs, which map each material uses, and the frame's textures
(a `TextureData`'s fields side by side: numba's parallel loops take no tuple in a tuple).
Two steps use it, both compiled away when a frame has no maps (None):

    mapped_surface  Phong shading, before the equation: map_Ks scales s_cm, map_Ns s_rm,
                    map_Ke e_cm (each texel times the material's value, as the MTL spec says)
    cutout_texture, cut_out
                    the rasterizer, every shading model: a sample of a material with an alpha
                    map (map_d) whose value there is below 1/2 is not drawn (GL's alpha test,
                    GL_GEQUAL 0.5), so what lies behind it shows, and it casts no shadow
    mapped_normal   Phong shading: a tangent-space normal map (OpenGL's convention, +Y up:
                    n = normalize(x·T + y·B + z·N), (x, y, z) = 2·texel - 1, x and y times
                    the material's bump_scale) or a height map (Blinn's bump mapping:
                    n = normalize(N - bump_scale·(Δh_u·T + Δh_v·B)), Δh the height change
                    over one texel along u and v), T and B from the UVs (`scene.tangents`)
    textured        every shading model, after it: the diffuse map (map_Kd) combines with the
                    primary colour by GL's texture environment (GL 2.1 §3.8.13, table 3.22,
                    for RGBA textures: modulate C = Cf·Ct, A = Af·At; decal
                    C = Cf·(1 - At) + Ct·At, A = Af; replace C = Ct, A = At; and for
                    phong.gl add and blend, each base format's rows: the ENV_* codes); the
                    secondary (separate specular) colour is added after texturing, in
                    `color_sum`

Texture coordinates are interpolated perspective-correct; the level of detail is GL's
lambda = log2(rho) from the coordinates' change over one pixel, taken by finite differences
of the interpolation one sample right and one sample up (a GPU's 2x2 quad), scaled from
samples to pixels.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from phong._jit import by_type, kernel
from phong._kernels.cube_texture import sample_cube
from phong._kernels.interpolate import (
    TRI_STEPS,
    TRI_UV_SIZE,
    interpolation_weights,
    triangle_uv,
)
from phong._kernels.lighting import Surface
from phong._kernels.quad_lod import quad_lod, quad_lod_from, quad_top_left
from phong._kernels.texture import TextureData, sample_texture, texture_lod, texture_size

# the kinds of map, columns of SurfaceMaps.mat_maps (the order of Material's MAP_KEYS)
MAP_DIFFUSE, MAP_SPECULAR, MAP_SHININESS, MAP_ALPHA, MAP_EMISSION, MAP_NORMAL, MAP_BUMP = (
    range(7))
MAP_KINDS = 7
# texture environments (glTexEnv GL_TEXTURE_ENV_MODE, GL 2.1 table 3.22 on the texels as
# phong.gl stores them: L (L, L, L, 1), LA (L, L, L, A), I (I, I, I, I), A (1, 1, 1, A));
# `phong.gl.textures.environment` picks one per mode and base format:
#   ENV_MODULATE         C = Cf·Ct, A = Af·At
#   ENV_DECAL            C = Cf·(1 - At) + Ct·At, A = Af
#   ENV_REPLACE          C = Ct, A = At
#   ENV_REPLACE_ALPHA    C = Cf, A = At (GL_REPLACE on an alpha texture)
#   ENV_ADD              C = Cf + Ct, A = Af·At
#   ENV_ADD_INTENSITY    C = Cf + Ct, A = Af + At
#   ENV_BLEND            C = Cf·(1 - Ct) + Cc·Ct, A = Af·At (Cc: mat_env_color)
#   ENV_BLEND_INTENSITY  C as ENV_BLEND, A = Af·(1 - At) + Ac·At
# ENV_CUBE_MAP OR-ed in marks a cube map (phong.gl), whose six faces are the row's entry and
# the five after it
ENV_MODULATE, ENV_DECAL, ENV_REPLACE, ENV_REPLACE_ALPHA = 0, 1, 2, 3
ENV_ADD, ENV_ADD_INTENSITY, ENV_BLEND, ENV_BLEND_INTENSITY = 4, 5, 6, 7
ENV_CUBE_MAP = 8


class SurfaceMaps(NamedTuple):
    """The frame's material maps (`phong.raster.texturing`).

    faces : (F, 3) int32; uvs : (V, 2) float32 per vertex (zeros for meshes without)
    face_obj : (F,) int32; obj_mat : (O, 2) int32 front and back material row per object
    mat_maps : (M, MAP_KINDS) int32 per material row and kind of map the texture entry, -1
    mat_env : (M,) int32 ENV_* per material row
    lod_bias : (1,) float32 log2(samples per pixel along an axis): per-sample steps to pixels
        (phong.render, GL's formula per sample); or (2,) [0, H] for phong.gl: llvmpipe's
        level of detail per 2x2 pixel quad of an H-row framebuffer (`_kernels/quad_lod.py`)
    texels ... border : the frame's `TextureData`, field by field
    tangents : (V, 4) float32 view-space tangent and handedness per vertex, or (0, 4) when no
        material has a normal or bump map; mat_bump : (M,) float32 bump_scale per row
    mat_alpha : (M,) int32 the channel of the alpha map that cuts out (3: its alpha, 0: its
        first channel, for grey maps), or (0,) when no material has an alpha map
    tri_uv : (T, TRI_UV_SIZE) float64 per set-up triangle of the draw its vertices' (u, v) and
        barycentric steps (`interpolate.triangle_uvs`), filled in by `draw_stage` (`for_draw`)
    mat_env_color : (M, 4) float32 GL_TEXTURE_ENV_COLOR (Cc, Ac) per material row, read by
        ENV_BLEND and ENV_BLEND_INTENSITY rows only; (0, 4) when no row blends
    """

    faces: np.ndarray
    uvs: np.ndarray
    face_obj: np.ndarray
    obj_mat: np.ndarray
    mat_maps: np.ndarray
    mat_env: np.ndarray
    lod_bias: np.ndarray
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
    tangents: np.ndarray = np.zeros((0, 4), dtype=np.float32)
    mat_bump: np.ndarray = np.zeros(0, dtype=np.float32)
    mat_alpha: np.ndarray = np.zeros(0, dtype=np.int32)
    tri_uv: np.ndarray = np.zeros((0, TRI_UV_SIZE), dtype=np.float64)
    mat_env_color: np.ndarray = np.zeros((0, 4), dtype=np.float32)


@kernel(inline=True)
def _atlas(maps):
    return TextureData(maps.texels, maps.level_offset, maps.level_w, maps.level_h,
                       maps.first_level, maps.num_levels, maps.wrap_s, maps.wrap_t,
                       maps.min_filter, maps.mag_filter, maps.texels8, maps.level_u8,
                       maps.border)


@kernel(inline=True)
def _uv_lod(atlas, tri_uv, lod_bias, setup, t, w1, w2, tex):
    """(u, v) at the sample of set-up triangle t at screen barycentrics (w1, w2)
    (perspective-correct, from the draw's `tri_uv` rows) and GL's level of detail of texture
    entry tex there: GL's per-sample lambda, or llvmpipe's per-quad one (`quad_lod`) where
    lod_bias has a second element, not zero (phong.gl's: the framebuffer's height)."""
    w1 = np.float64(w1)
    w2 = np.float64(w2)
    u, v = triangle_uv(tri_uv, setup, t, w1, w2)
    a1x, a1y = tri_uv[t, TRI_STEPS], tri_uv[t, TRI_STEPS + 1]
    a2x, a2y = tri_uv[t, TRI_STEPS + 2], tri_uv[t, TRI_STEPS + 3]
    w, h = texture_size(atlas, tex)
    if lod_bias.shape[0] > 1 and lod_bias[1] != 0:
        # phong.gl: llvmpipe's per-quad LOD (lod_bias[1]: the framebuffer's height)
        lod = quad_lod(tri_uv, setup, t, w1, w2, a1x, a1y, a2x, a2y, atlas.min_filter[tex],
                       w, h, lod_bias[1]) + lod_bias[0]
    else:
        ux, vx = triangle_uv(tri_uv, setup, t, w1 + a1x, w2 + a2x)
        uy, vy = triangle_uv(tri_uv, setup, t, w1 + a1y, w2 + a2y)
        lod = texture_lod(ux - u, vx - v, uy - u, vy - v, w, h) + lod_bias[0]
    return u, v, lod


@kernel(counted=False)  # not inlined: compiled once, not into every fragment variant
def _sample(maps, setup, t, w1, w2, tex):
    """RGBA of texture entry tex at the sample of set-up triangle t at (w1, w2), filtered at
    GL's level of detail. `maps` is passed whole: a tuple built at the call (`_atlas`) would
    count a reference to each of its arrays per call, atomics the threads contend on."""
    u, v, lod = _uv_lod(_atlas(maps), maps.tri_uv, maps.lod_bias, setup, t, w1, w2, tex)
    return sample_texture(_atlas(maps), tex, u, v, lod)


@by_type
def tile_texels(maps, setup, tri, bw, x0, y0, x1, y1, two_side, out, quads):
    """The diffuse-map texel (RGBA) of every sample of the rasterized tile [x0, x1) x
    [y0, y1) whose material has a diffuse map, written to out (TILE, TILE, 4) float32 indexed
    as the tile's `TileVisibility` and returned; None without maps. quads : (TILE // 2 + 1,
    3) float64 scratch. Sampled tile by tile, in one compiled loop, so that the fragment
    code reads a texel instead of calling the sampler per sample."""


@tile_texels.register(type(None))
@kernel(inline=True)
def _no_tile_texels(maps, setup, tri, bw, x0, y0, x1, y1, two_side, out, quads):
    return None


@tile_texels.register(SurfaceMaps)
@kernel(inline=True)
def _tile_texels(maps, setup, tri, bw, x0, y0, x1, y1, two_side, out, quads):
    _diffuse_texels(maps, setup, tri, bw, x0, y0, x1, y1, two_side, out, quads)
    return out


@kernel(counted=False)  # once per tile: the sampler is inlined here, in one compiled copy
def _diffuse_texels(maps, setup, tri, bw, x0, y0, x1, y1, two_side, out, quads):
    """`tile_texels`' loop. phong.gl's level of detail is llvmpipe's, one per 2x2 quad and
    triangle: kept per quad column in `quads` (triangle, quad's top row, lambda), so that
    a quad's other samples reuse it."""
    atlas = _atlas(maps)
    quad = maps.lod_bias.shape[0] > 1 and maps.lod_bias[1] != 0
    for k in range(quads.shape[0]):
        quads[k, 0] = -1.0
    for ly in range(y1 - y0):
        for lx in range(x1 - x0):
            t = tri[ly, lx]
            if t < 0:
                continue
            side = 1 if (two_side and setup.back[t] != 0) else 0
            m = maps.obj_mat[maps.face_obj[setup.face[t]], side]
            tex = maps.mat_maps[m, MAP_DIFFUSE]
            if tex < 0:
                continue
            w1, w2 = np.float64(bw[ly, lx, 0]), np.float64(bw[ly, lx, 1])
            if maps.mat_env[m] & ENV_CUBE_MAP:
                r, g, b, a = sample_cube(maps, setup, t, w1, w2, tex)
            elif quad:
                u, v = triangle_uv(maps.tri_uv, setup, t, w1, w2)
                dx, dy = quad_top_left(np.int64(x0 + lx), np.int64(y0 + ly), maps.lod_bias[1])
                q = lx >> 1
                top = np.float64(y0 + ly + dy)
                if quads[q, 0] != t or quads[q, 1] != top:
                    tw, th = texture_size(atlas, tex)
                    rows = maps.tri_uv
                    quads[q, 0] = t
                    quads[q, 1] = top
                    quads[q, 2] = quad_lod_from(
                        rows, setup, t, w1, w2, dx, dy, rows[t, TRI_STEPS],
                        rows[t, TRI_STEPS + 1], rows[t, TRI_STEPS + 2], rows[t, TRI_STEPS + 3],
                        atlas.min_filter[tex], tw, th) + maps.lod_bias[0]
                r, g, b, a = sample_texture(atlas, tex, u, v, quads[q, 2])
            else:
                u, v, lod = _uv_lod(atlas, maps.tri_uv, maps.lod_bias, setup, t, w1, w2, tex)
                r, g, b, a = sample_texture(atlas, tex, u, v, lod)
            out[ly, lx, 0] = r
            out[ly, lx, 1] = g
            out[ly, lx, 2] = b
            out[ly, lx, 3] = a


@by_type
def textured(maps, texels, ly, lx, setup, t, side, c):
    """The fragment colour `c` (primary RGBA, secondary RGB) after the diffuse map's texture
    environment, with the sample's texel from the tile's `tile_texels` (at [ly, lx]);
    unchanged where `maps` is None or the material has no diffuse map."""


@textured.register(type(None))
@kernel(inline=True)
def _untextured(maps, texels, ly, lx, setup, t, side, c):
    return c


@textured.register(SurfaceMaps)
@kernel(inline=True)
def _texture_env(maps, texels, ly, lx, setup, t, side, c):
    m = maps.obj_mat[maps.face_obj[setup.face[t]], side]
    if maps.mat_maps[m, MAP_DIFFUSE] < 0:
        return c
    return texture_env(maps, m, texels[ly, lx, 0], texels[ly, lx, 1], texels[ly, lx, 2],
                       texels[ly, lx, 3], c)


@kernel(inline=True)
def texture_env(maps, m, tr, tg, tb, ta, c):
    """c (primary RGBA, secondary RGB) after material row m's texture environment with the
    texel (tr, tg, tb, ta); the rasterizer's and the tracer's."""
    env = maps.mat_env[m] & ~ENV_CUBE_MAP
    if env == ENV_MODULATE:
        return c[0] * tr, c[1] * tg, c[2] * tb, c[3] * ta, c[4], c[5], c[6]
    if env == ENV_DECAL:
        k = 1.0 - ta
        return (c[0] * k + tr * ta, c[1] * k + tg * ta, c[2] * k + tb * ta, c[3],
                c[4], c[5], c[6])
    if env == ENV_REPLACE_ALPHA:
        return c[0], c[1], c[2], ta, c[4], c[5], c[6]
    if env == ENV_ADD or env == ENV_ADD_INTENSITY:
        # GL clamps the sums to [0, 1] (§3.8.13); the colour sum would clamp them too
        a = min(c[3] + ta, 1.0) if env == ENV_ADD_INTENSITY else c[3] * ta
        return (min(c[0] + tr, 1.0), min(c[1] + tg, 1.0), min(c[2] + tb, 1.0), a,
                c[4], c[5], c[6])
    if env == ENV_BLEND or env == ENV_BLEND_INTENSITY:
        cr, cg, cb = maps.mat_env_color[m, 0], maps.mat_env_color[m, 1], maps.mat_env_color[m, 2]
        a = (c[3] * (1.0 - ta) + maps.mat_env_color[m, 3] * ta
             if env == ENV_BLEND_INTENSITY else c[3] * ta)
        return (c[0] * (1.0 - tr) + cr * tr, c[1] * (1.0 - tg) + cg * tg,
                c[2] * (1.0 - tb) + cb * tb, a, c[4], c[5], c[6])
    return tr, tg, tb, ta, c[4], c[5], c[6]


@by_type
def mapped_surface(maps, setup, t, w1, w2, m, s):
    """`Surface` s of material row m with its specular, shininess and emission maps applied
    at the sample (each texel scales the material's value); s itself without maps."""


@mapped_surface.register(type(None))
@kernel(inline=True)
def _unmapped(maps, setup, t, w1, w2, m, s):
    return s


@mapped_surface.register(SurfaceMaps)
@kernel(inline=True)
def _mapped(maps, setup, t, w1, w2, m, s):
    spr, spg, spb = s.specular
    er, eg, eb = s.emission
    shin = s.shininess
    for kind in (MAP_SPECULAR, MAP_SHININESS, MAP_EMISSION):  # one sampling call site
        tex = maps.mat_maps[m, kind]
        if tex < 0:
            continue
        r, g, b, _ = _sample(maps, setup, t, w1, w2, tex)
        spr, spg, spb, shin, er, eg, eb = scaled_by(kind, r, g, b, spr, spg, spb, shin,
                                                    er, eg, eb)
    return Surface(s.ambient, s.diffuse, (spr, spg, spb), (er, eg, eb), shin)


@kernel(inline=True)
def scaled_by(kind, r, g, b, spr, spg, spb, shin, er, eg, eb):
    """The specular colour, shininess and emission after a texel (r, g, b) of a map of
    `kind` (MAP_SPECULAR, MAP_SHININESS: its first channel, MAP_EMISSION) scaled them."""
    if kind == MAP_SPECULAR:
        spr, spg, spb = spr * r, spg * g, spb * b
    elif kind == MAP_SHININESS:
        shin = shin * r  # a scalar map: its first channel (grey images: all equal)
    else:
        er, eg, eb = er * r, eg * g, eb * b
    return spr, spg, spb, shin, er, eg, eb


@by_type
def mapped_normal(maps, setup, t, w1, w2, m, n):
    """The unit normal n at the sample, perturbed by material row m's normal or bump map
    (Phong shading); n itself without maps."""


@mapped_normal.register(type(None))
@kernel(inline=True)
def _plain_normal(maps, setup, t, w1, w2, m, n):
    return n


@mapped_normal.register(SurfaceMaps)
@kernel(inline=True)
def _mapped_normal(maps, setup, t, w1, w2, m, n):
    if maps.mat_maps[m, MAP_NORMAL] < 0 and maps.mat_maps[m, MAP_BUMP] < 0:
        return n
    return _perturbed(maps, setup, t, w1, w2, m, n[0], n[1], n[2])


@kernel(counted=False)  # not inlined, as `_sample`
def _perturbed(maps, setup, t, w1, w2, m, nx, ny, nz):
    o0, o1, o2 = interpolation_weights(setup, t, w1, w2)
    tex = maps.mat_maps[m, MAP_NORMAL]
    if tex < 0:
        tex = maps.mat_maps[m, MAP_BUMP]
    u, v, lod = _uv_lod(_atlas(maps), maps.tri_uv, maps.lod_bias, setup, t, w1, w2, tex)
    return perturbed_normal(maps, setup.face[t], o0, o1, o2, m, u, v, lod, nx, ny, nz)


@kernel(inline=True)
def perturbed_normal(maps, f, o0, o1, o2, m, u, v, lod, nx, ny, nz):
    """The unit normal (nx, ny, nz) of face f at interpolation weights (o0, o1, o2),
    perturbed by material row m's normal map, or else its bump map, sampled at (u, v) and
    level of detail lod (that map's); the rasterizer's and the tracer's."""
    i0, i1, i2 = maps.faces[f, 0], maps.faces[f, 1], maps.faces[f, 2]
    g = maps.tangents
    tx = o0 * g[i0, 0] + o1 * g[i1, 0] + o2 * g[i2, 0]
    ty = o0 * g[i0, 1] + o1 * g[i1, 1] + o2 * g[i2, 1]
    tz = o0 * g[i0, 2] + o1 * g[i1, 2] + o2 * g[i2, 2]
    d = tx * nx + ty * ny + tz * nz  # Gram-Schmidt against the shading normal
    tx, ty, tz = tx - d * nx, ty - d * ny, tz - d * nz
    tl = math.sqrt(tx * tx + ty * ty + tz * tz)
    if not tl > 0.0:
        return nx, ny, nz
    tx, ty, tz = tx / tl, ty / tl, tz / tl
    w = g[i0, 3]
    bx, by, bz = w * (ny * tz - nz * ty), w * (nz * tx - nx * tz), w * (nx * ty - ny * tx)
    s = maps.mat_bump[m]
    atlas = _atlas(maps)
    tex = maps.mat_maps[m, MAP_NORMAL]
    if tex >= 0:
        r, gg, b, _ = sample_texture(atlas, tex, u, v, lod)
        x, y, z = (2.0 * r - 1.0) * s, (2.0 * gg - 1.0) * s, 2.0 * b - 1.0
        px, py, pz = x * tx + y * bx + z * nx, x * ty + y * by + z * ny, x * tz + y * bz + z * nz
    else:
        tex = maps.mat_maps[m, MAP_BUMP]
        tw, th = texture_size(atlas, tex)
        h0 = sample_texture(atlas, tex, u, v, lod)[0]
        hu = sample_texture(atlas, tex, u + 1.0 / tw, v, lod)[0] - h0
        hv = sample_texture(atlas, tex, u, v + 1.0 / th, lod)[0] - h0
        px = nx - s * (hu * tx + hv * bx)
        py = ny - s * (hu * ty + hv * by)
        pz = nz - s * (hu * tz + hv * bz)
    pl = math.sqrt(px * px + py * py + pz * pz)
    if not pl > 0.0:
        return nx, ny, nz
    return px / pl, py / pl, pz / pl


@by_type
def cutout_texture(maps, setup, t, two_side):
    """The texture entry whose value cuts out samples of set-up triangle t (the alpha map of
    the material of the side it shows), -1 for none; always -1 without maps."""


@cutout_texture.register(type(None))
@kernel(inline=True)
def _no_cutout(maps, setup, t, two_side):
    return np.int64(-1)


@cutout_texture.register(SurfaceMaps)
@kernel(inline=True)
def _cutout(maps, setup, t, two_side):
    return _alpha_entry(maps, setup, t, two_side)


@kernel(counted=False)  # once per triangle, not inlined: branches in inlined callees upset numba
def _alpha_entry(maps, setup, t, two_side):
    if maps.mat_alpha.shape[0] == 0:
        return np.int64(-1)
    side = 1 if (two_side and setup.back[t] != 0) else 0
    return np.int64(maps.mat_maps[maps.obj_mat[maps.face_obj[setup.face[t]], side], MAP_ALPHA])


@by_type
def cut_out(maps, setup, t, w1, w2, tex, two_side):
    """Whether the sample at (w1, w2) of triangle t is cut out: the value of its alpha map
    (texture entry tex) there is below 1/2; never without maps."""


@cut_out.register(type(None))
@kernel(inline=True)
def _never_cut(maps, setup, t, w1, w2, tex, two_side):
    return False


@cut_out.register(SurfaceMaps)
@kernel(inline=True)
def _maybe_cut(maps, setup, t, w1, w2, tex, two_side):
    return _cut(maps, setup, t, w1, w2, tex, two_side)


@kernel(counted=False)  # not inlined, as `_sample`
def _cut(maps, setup, t, w1, w2, tex, two_side):
    side = 1 if (two_side and setup.back[t] != 0) else 0
    m = maps.obj_mat[maps.face_obj[setup.face[t]], side]
    return alpha_cuts(maps, m, _sample(maps, setup, t, np.float32(w1), np.float32(w2), tex))


@kernel(inline=True)
def alpha_cuts(maps, m, c):
    """Whether alpha-map texel c (RGBA) of material row m cuts its sample out: its alpha, or
    its first channel for a grey map, below 1/2 (GL's alpha test, GL_GEQUAL 0.5)."""
    return c[3] < 0.5 if maps.mat_alpha[m] == 3 else c[0] < 0.5
