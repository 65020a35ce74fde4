"""Cube-map texturing at a sample, for phong.gl's GL_TEXTURE_CUBE_MAP.

A cube map's material row in `SurfaceMaps` names six consecutive texture entries, its
faces in GL's order (+X, -X, +Y, -Y, +Z, -Z: entry tex + FACE_*), stored like 2D textures
(glTexImage2D's row 0 at t = 0), and the batch's uvs are (V, 3): each vertex's (s, t, r)
after texgen and the texture matrix (q only scales the direction, GL 2.1 §3.8.6: its sign
is applied per vertex, `phong.gl.texcoords`). `sample_cube` interpolates (s, t, r)
perspective-correct at the sample, picks the face by the major axis and its (s, t) by
table 3.19 (`texture.cube_face_coords`), and filters that face with the entry's filters
(phong.gl gives cube faces clamp-to-edge wraps, as llvmpipe samples them,
`phong.gl.textures`).

Level of detail, as llvmpipe's (Mesa 22.3: gallivm's `lp_build_cube_lookup` with
derivatives, then `lp_build_rho` and `lp_build_lod_selector`): the derivatives of the
direction are taken per 2x2 quad, as for 2D (`quad_lod`: d/dx = top right - top left,
d/dy = bottom left - top left, the interpolated (s, t, r) at those pixels), then pushed
through the sample's own face projection by the quotient rule,

    ds = (dsc - sc·dma/ma) / (2 ma),   dt = (dtc - tc·dma/ma) / (2 ma)

(sc, tc, ma of table 3.19 at the sample, dsc, dtc, dma the same linear functions of the
derivative), so the level of detail is per pixel, GL's rho^2 = size^2 · max(ds/dx^2 +
dt/dx^2, ds/dy^2 + dt/dy^2) on the face (size: the faces' level-0 side), and lambda is
llvmpipe's for that rho (`quad_lod.llvmpipe_lambda`). Measured: on a level-coloured plane
across five faces phong.gl's lambda is Mesa's within the 8-bit quantization of its
GL_LINEAR_MIPMAP_LINEAR blend. Without phong.gl's quad LOD (lod_bias of one element) the
derivatives are those one sample right and one sample up, and lambda GL's log2(rho).
"""

from __future__ import annotations

import numpy as np

from phong._jit import kernel
from phong._kernels.interpolate import TRI_STEPS, interpolation_weights
from phong._kernels.quad_lod import llvmpipe_lambda, quad_offsets
from phong._kernels.texture import (
    FACE_NX,
    FACE_NY,
    FACE_PX,
    FACE_PY,
    FACE_PZ,
    LOD_FLOOR,
    TextureData,
    cube_face_coords,
    sample_texture,
    texture_lod,
)


@kernel(inline=True)
def _direction(maps, setup, t, w1, w2):
    """Perspective-correct (s, t, r) of set-up triangle t at screen barycentrics (w1, w2),
    from the per-vertex maps.uvs (V, 3)."""
    f = setup.face[t]
    i0, i1, i2 = maps.faces[f, 0], maps.faces[f, 1], maps.faces[f, 2]
    o0, o1, o2 = interpolation_weights(setup, t, w1, w2)
    return (o0 * maps.uvs[i0, 0] + o1 * maps.uvs[i1, 0] + o2 * maps.uvs[i2, 0],
            o0 * maps.uvs[i0, 1] + o1 * maps.uvs[i1, 1] + o2 * maps.uvs[i2, 1],
            o0 * maps.uvs[i0, 2] + o1 * maps.uvs[i1, 2] + o2 * maps.uvs[i2, 2])


@kernel(inline=True)
def _face_axes(face, x, y, z):
    """(sc, tc, ma) of the vector (x, y, z) on cube face `face` (GL 2.1 table 3.19, ma the
    major-axis component with the sign that makes it positive on that face): linear in the
    vector, so that it maps a direction's derivatives as well."""
    if face == FACE_PX:
        sc, tc, ma = -z, -y, x
    elif face == FACE_NX:
        sc, tc, ma = z, -y, -x
    elif face == FACE_PY:
        sc, tc, ma = x, z, y
    elif face == FACE_NY:
        sc, tc, ma = x, -z, -y
    elif face == FACE_PZ:
        sc, tc, ma = x, -y, z
    else:
        sc, tc, ma = -x, -y, -z
    return sc, tc, ma


@kernel(inline=True)
def _face_derivative(face, sc, tc, ma, dx, dy, dz):
    """(ds, dt) on face `face` of a direction change (dx, dy, dz) at a direction whose
    (sc, tc, ma) are given: the quotient rule of s = (sc/ma + 1)/2, t = (tc/ma + 1)/2."""
    dsc, dtc, dma = _face_axes(face, dx, dy, dz)
    return 0.5 * (dsc - sc * dma / ma) / ma, 0.5 * (dtc - tc * dma / ma) / ma


@kernel(inline=True)
def _cube_lod(maps, setup, t, w1, w2, tex, face, rx, ry, rz):
    """llvmpipe's lambda (the module's notes) of the cube map whose faces are entries
    tex .. tex + 5, at the sample of direction r, which lies on face `face`."""
    g = maps.tri_uv  # the draw's per-triangle rows: d(w1, w2)/dx and /dy per sample
    a1x, a1y = g[t, TRI_STEPS], g[t, TRI_STEPS + 1]
    a2x, a2y = g[t, TRI_STEPS + 2], g[t, TRI_STEPS + 3]
    w1 = np.float64(w1)
    w2 = np.float64(w2)
    quad = maps.lod_bias.shape[0] > 1 and maps.lod_bias[1] != 0
    if quad:
        dx, dy = quad_offsets(setup, t, w1, w2, maps.lod_bias[1])
        b1 = w1 + dx * a1x + dy * a1y  # the quad's top-left pixel
        b2 = w2 + dx * a2x + dy * a2y
        y1, y2 = b1 - a1y, b2 - a2y  # its bottom left (GL's window y is up)
    else:
        b1, b2 = w1, w2
        y1, y2 = w1 + a1y, w2 + a2y
    px, py, pz = _direction(maps, setup, t, b1, b2)
    qx, qy, qz = _direction(maps, setup, t, b1 + a1x, b2 + a2x)  # one pixel right
    ux, uy, uz = _direction(maps, setup, t, y1, y2)
    sc, tc, ma = _face_axes(face, rx, ry, rz)
    if not ma > 0.0:  # the zero direction
        return np.float32(LOD_FLOOR)
    dsx, dtx = _face_derivative(face, sc, tc, ma, qx - px, qy - py, qz - pz)
    dsy, dty = _face_derivative(face, sc, tc, ma, ux - px, uy - py, uz - pz)
    n = np.float64(maps.level_w[maps.first_level[tex]])
    if quad:
        rho2 = n * n * max(dsx * dsx + dtx * dtx, dsy * dsy + dty * dty)
        return llvmpipe_lambda(rho2, maps.min_filter[tex]) + maps.lod_bias[0]
    return texture_lod(dsx, dtx, dsy, dty, n, n) + maps.lod_bias[0]


@kernel(counted=False)  # not inlined, as `surface_maps._sample`: compiled once
def sample_cube(maps, setup, t, w1, w2, tex):
    """RGBA (float32) of the cube map whose faces are texture entries tex .. tex + 5 of
    `maps` (a `SurfaceMaps`) at the sample of set-up triangle t at screen barycentrics
    (w1, w2): the face of the interpolated (s, t, r), filtered at llvmpipe's level of
    detail."""
    atlas = TextureData(maps.texels, maps.level_offset, maps.level_w, maps.level_h,
                        maps.first_level, maps.num_levels, maps.wrap_s, maps.wrap_t,
                        maps.min_filter, maps.mag_filter, maps.texels8, maps.level_u8,
                        maps.border)
    rx, ry, rz = _direction(maps, setup, t, w1, w2)
    face, s, tc = cube_face_coords(rx, ry, rz)
    lod = _cube_lod(maps, setup, t, w1, w2, tex, face, rx, ry, rz)
    return sample_texture(atlas, tex + face, s, tc, lod)
