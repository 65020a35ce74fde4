"""Material maps at a ray's hit: texture coordinates, the ray cone's level of detail, and the
rasterizer's map steps (`surface_maps`) applied there.

A hit's (s, t) is the vertices' UVs at its barycentrics (exact: no perspective to correct).
Its level of detail is the ray cone's (Akenine-Möller et al. 2019, "Texture Level of Detail
Strategies for Real-Time Ray Tracing", Ray Tracing Gems ch. 20): a ray's footprint grows
as W(t) = W_0 + γ·t from its origin (a camera ray's W_0 and γ: one pixel's height on the
near and far planes), and

    lambda = log2(W / |n_g·d|) + 1/2·log2(A_uv / A) + 1/2·log2(w·h)

with A_uv and A the triangle's areas in UV and in view space, w x h the texture's size:
for a surface facing the camera this is GL's lambda = log2(rho) of the pixel, and the
1/|n_g·d| stretch follows a receding surface as GL's larger axis does. A reflected or
refracted ray's cone goes on from the hit's width with its parent's spread (the surface's
curvature is not added: a curved mirror's image is sampled as a flat one's).

Each step is compiled away when the frame has no maps (None), as in the rasterizer.
"""

from __future__ import annotations

import math

import numpy as np

from phong._jit import by_type, claim, kernel, run_parallel
from phong._kernels.lighting import Surface
from phong._kernels.surface_maps import (
    MAP_ALPHA,
    MAP_BUMP,
    MAP_DIFFUSE,
    MAP_EMISSION,
    MAP_NORMAL,
    MAP_SHININESS,
    MAP_SPECULAR,
    SurfaceMaps,
    _atlas,
    alpha_cuts,
    perturbed_normal,
    scaled_by,
    texture_env,
)
from phong._kernels.texture import LOD_FLOOR, sample_texture, texture_size

# texture-coordinate rows per hit: s, t and the texture-independent part of lambda
TC_S, TC_T, TC_LOD = 0, 1, 2
TC_SIZE = 3


_HIT_TEXCOORDS_CHUNK = 1024  # items a thread takes at a time


def hit_texcoords(directions, t, face, u, v, cone, uvs, view_pos, faces, tc) -> None:
    """tc (K, TC_SIZE) float32 at each hit (face >= 0): (s, t) at barycentrics (u, v) of
    vertices 1 and 2, and log2(W / |n_g·d|) + 1/2·log2(A_uv / A) (LOD_FLOOR where the
    footprint or the UV area is zero); cone (K, 2) float32: W_0 and γ of each ray."""
    run_parallel(_hit_texcoords_chunks, -(-face.shape[0] // _HIT_TEXCOORDS_CHUNK), directions, t,
                 face, u, v, cone, uvs, view_pos, faces, tc)


@kernel(counted=False)
def _hit_texcoords_chunks(directions, t, face, u, v, cone, uvs, view_pos, faces, tc, work):
    """The chunks of `hit_texcoords` that this thread claims from `work`."""
    n_items = face.shape[0]
    while True:
        lo = claim(work) * _HIT_TEXCOORDS_CHUNK
        if lo >= n_items:
            break
        for k in range(lo, min(n_items, lo + _HIT_TEXCOORDS_CHUNK)):
            f = face[k]
            if f < 0:
                continue
            i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
            b1, b2 = u[k], v[k]
            b0 = np.float32(1.0) - b1 - b2
            tc[k, TC_S] = b0 * uvs[i0, 0] + b1 * uvs[i1, 0] + b2 * uvs[i2, 0]
            tc[k, TC_T] = b0 * uvs[i0, 1] + b1 * uvs[i1, 1] + b2 * uvs[i2, 1]
            us, vs = uvs[i1, 0] - uvs[i0, 0], uvs[i1, 1] - uvs[i0, 1]
            ut, vt = uvs[i2, 0] - uvs[i0, 0], uvs[i2, 1] - uvs[i0, 1]
            a_uv = abs(np.float64(us) * vt - np.float64(vs) * ut)
            ax = np.float64(view_pos[i1, 0]) - view_pos[i0, 0]
            ay = np.float64(view_pos[i1, 1]) - view_pos[i0, 1]
            az = np.float64(view_pos[i1, 2]) - view_pos[i0, 2]
            bx = np.float64(view_pos[i2, 0]) - view_pos[i0, 0]
            by = np.float64(view_pos[i2, 1]) - view_pos[i0, 1]
            bz = np.float64(view_pos[i2, 2]) - view_pos[i0, 2]
            gx, gy, gz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
            a = math.sqrt(gx * gx + gy * gy + gz * gz)
            width = np.float64(cone[k, 0]) + np.float64(cone[k, 1]) * t[k]
            cos = abs(gx * directions[k, 0] + gy * directions[k, 1] + gz * directions[k, 2])
            if a_uv > 0.0 and width > 0.0 and cos > 0.0 and a > 0.0:
                cos = max(cos / a, 1e-6)
                tc[k, TC_LOD] = np.float32(max(math.log2(width / cos) + 0.5 * math.log2(a_uv / a),
                                               LOD_FLOOR))
            else:
                tc[k, TC_LOD] = np.float32(LOD_FLOOR)


@kernel(inline=True)
def _lod(atlas, tex, lod0):
    w, h = texture_size(atlas, tex)
    return lod0 + np.float32(0.5) * np.float32(math.log2(np.float64(w) * h))


@kernel(counted=False)  # not inlined: one compiled copy
def _texel(maps, tc, k, tex):
    """RGBA of texture entry tex at hit k."""
    atlas = _atlas(maps)
    return sample_texture(atlas, tex, np.float64(tc[k, TC_S]), np.float64(tc[k, TC_T]),
                          _lod(atlas, tex, tc[k, TC_LOD]))


@by_type
def hit_surface(maps, tc, k, f, b1, b2, m, s, n):
    """(Surface, unit normal) of material row m at hit k (face f, barycentrics b1, b2):
    the specular, shininess and emission maps scale s, the normal or bump map perturbs n;
    s and n themselves without maps."""


@hit_surface.register(type(None))
@kernel(inline=True)
def _bare_surface(maps, tc, k, f, b1, b2, m, s, n):
    return s, n


@hit_surface.register(SurfaceMaps)
@kernel(inline=True)
def _mapped_surface(maps, tc, k, f, b1, b2, m, s, n):
    return _mapped_hit(maps, tc, k, f, b1, b2, m, s, n[0], n[1], n[2])


@kernel(counted=False)  # not inlined, as `_texel`
def _mapped_hit(maps, tc, k, f, b1, b2, m, s, nx, ny, nz):
    spr, spg, spb = s.specular
    er, eg, eb = s.emission
    shin = s.shininess
    for kind in (MAP_SPECULAR, MAP_SHININESS, MAP_EMISSION):
        tex = maps.mat_maps[m, kind]
        if tex < 0:
            continue
        r, g, b, _ = _texel(maps, tc, k, tex)
        spr, spg, spb, shin, er, eg, eb = scaled_by(kind, r, g, b, spr, spg, spb, shin,
                                                    er, eg, eb)
    out = Surface(s.ambient, s.diffuse, (spr, spg, spb), (er, eg, eb), shin)
    tex = maps.mat_maps[m, MAP_NORMAL]
    if tex < 0:
        tex = maps.mat_maps[m, MAP_BUMP]
    if tex < 0 or maps.tangents.shape[0] == 0:
        return out, (nx, ny, nz)
    b1, b2 = np.float64(b1), np.float64(b2)
    lod = _lod(_atlas(maps), tex, tc[k, TC_LOD])
    return out, perturbed_normal(maps, f, 1.0 - b1 - b2, b1, b2, m, np.float64(tc[k, TC_S]),
                                 np.float64(tc[k, TC_T]), lod, nx, ny, nz)


@by_type
def hit_textured(maps, tc, k, m, c):
    """The hit's colour c (primary RGBA, secondary RGB) after material row m's diffuse map
    by its texture environment (`surface_maps.texture_env`); c without maps."""


@hit_textured.register(type(None))
@kernel(inline=True)
def _bare_color(maps, tc, k, m, c):
    return c


@hit_textured.register(SurfaceMaps)
@kernel(inline=True)
def _textured_color(maps, tc, k, m, c):
    tex = maps.mat_maps[m, MAP_DIFFUSE]
    if tex < 0:
        return c
    r, g, b, a = _texel(maps, tc, k, tex)
    return texture_env(maps, m, r, g, b, a, c)


_CUT_HITS_CHUNK = 1024  # items a thread takes at a time


def cut_hits(maps, face, rows, tc, out) -> None:
    """out[k] = 1 where hit k (face >= 0, material row rows[k]) is cut out by its
    material's alpha map (`surface_maps.alpha_cuts`): the ray goes on through it."""
    run_parallel(_cut_hits_chunks, -(-face.shape[0] // _CUT_HITS_CHUNK), maps, face, rows, tc,
                 out)


@kernel(counted=False)
def _cut_hits_chunks(maps, face, rows, tc, out, work):
    """The chunks of `cut_hits` that this thread claims from `work`."""
    n_items = face.shape[0]
    while True:
        lo = claim(work) * _CUT_HITS_CHUNK
        if lo >= n_items:
            break
        for k in range(lo, min(n_items, lo + _CUT_HITS_CHUNK)):
            out[k] = 0
            if face[k] < 0:
                continue
            m = rows[k]
            tex = maps.mat_maps[m, MAP_ALPHA]
            if tex >= 0 and alpha_cuts(maps, m, _texel(maps, tc, k, tex)):
                out[k] = 1
