"""The illumination equation, written once: per vertex, per pixel and per ray hit.

`shade_point` is the equation; its callers say where it is evaluated and with what: the
point, its unit normal, the unit vector towards the viewer, the `Surface` there (a
material row, a vertex colour under GL's colour material, later a texel), and the
visibility S_i of each light from that point. `light_vertices` is the one loop that lights
many points (vertices for Gouraud and GL, face centroids for flat, object centres for
constant shading). Row layouts: `phong.lighting.layout`.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from phong._jit import by_type, claim, kernel, run_parallel
from phong._kernels.shadows import ShadowMaps, shadow_factor
from phong.lighting.layout import (
    LIGHT_AMBIENT,
    LIGHT_ATTENUATION,
    LIGHT_DIFFUSE,
    LIGHT_IS_SPOT,
    LIGHT_POSITION,
    LIGHT_POSITIONAL,
    LIGHT_SPECULAR,
    LIGHT_SPOT_COS_CUTOFF,
    LIGHT_SPOT_DIRECTION,
    LIGHT_SPOT_EXPONENT,
    MAT_ALPHA,
    MAT_AMBIENT,
    MAT_DIFFUSE,
    MAT_EMISSION,
    MAT_SHININESS,
    MAT_SPECULAR,
    MODEL_AMBIENT,
    MODEL_EMISSION,
    MODEL_LOCAL_VIEWER,
    MODEL_SEPARATE_SPECULAR,
    MODEL_SPECULAR_FORM,
)

F0, F1, F2 = np.float32(0.0), np.float32(1.0), np.float32(2.0)

# colour-material bits: which material colours the vertex colour replaces (GL 2.1 §2.14.3)
TRACK_AMBIENT, TRACK_DIFFUSE, TRACK_SPECULAR, TRACK_EMISSION = 1, 2, 4, 8


class Surface(NamedTuple):
    """The material at one point as the equation reads it: a_cm, d_cm, s_cm, e_cm (float32
    rgb tuples) and s_rm (float32). A texel or a vertex colour replaces a field, not a row."""

    ambient: tuple
    diffuse: tuple
    specular: tuple
    emission: tuple
    shininess: float


@by_type
def light_visibility(visibility, k, i, p, n, ndl):
    """S_i, the share of light i that reaches point k (at p, unit normal n, n·L_i = ndl > 0):
    1 where `visibility` is None (no shadows; compiled apart, free); visibility[k, i] of a
    (K, L) float32 array (one row, K = 1, for every point); or looked up in `ShadowMaps`."""


@light_visibility.register(type(None))
@kernel(inline=True)
def _unshadowed(visibility, k, i, p, n, ndl):
    return F1


@light_visibility.register(np.ndarray)
@kernel(inline=True)
def _per_point(visibility, k, i, p, n, ndl):
    return np.float32(visibility[min(np.int64(k), visibility.shape[0] - 1), i])


@light_visibility.register(ShadowMaps)
@kernel(inline=True)
def _shadow_mapped(visibility, k, i, p, n, ndl):
    return shadow_factor(visibility, i, p, n, ndl)


class VertexSurfaces(NamedTuple):
    """Where each lit point's `Surface` comes from (`light_vertices`).

    mats : (M, MAT_SIZE) float32 material rows
    rows : (2, N) or (2, 1) int32, the front and back row of each point (or of all points)
    colors : (N, 4) or (1, 4) float32, the vertex colour (GL's current colour)
    tracking : (2, N) or (2, 1) int32, per side (and point) the TRACK_* bits of the material
        colours that the vertex colour replaces (GL_COLOR_MATERIAL), 0 for none
    """

    mats: np.ndarray
    rows: np.ndarray
    colors: np.ndarray
    tracking: np.ndarray


@kernel(inline=True)
def _rgb(a, i, k):
    return (np.float32(a[i, k]), np.float32(a[i, k + 1]), np.float32(a[i, k + 2]))


@kernel(inline=True)
def material_surface(mats, m):
    """The `Surface` of material row m."""
    return Surface(_rgb(mats, m, MAT_AMBIENT), _rgb(mats, m, MAT_DIFFUSE),
                   _rgb(mats, m, MAT_SPECULAR), _rgb(mats, m, MAT_EMISSION),
                   np.float32(mats[m, MAT_SHININESS]))


@kernel(inline=True)
def tracked_surface(s, color, bits):
    """`s` with the material colours named by `bits` (TRACK_*) replaced by `color` (rgb):
    GL's colour material."""
    return Surface(color if bits & TRACK_AMBIENT else s.ambient,
                   color if bits & TRACK_DIFFUSE else s.diffuse,
                   color if bits & TRACK_SPECULAR else s.specular,
                   color if bits & TRACK_EMISSION else s.emission, s.shininess)


@kernel(inline=True)
def eye_direction(p, model):
    """VP_e, the unit vector from view-space point p towards the eye: (0, 0, 1) for GL's
    infinite viewer, normalize(-p) for a local viewer (GL 2.1 §2.14.1)."""
    if model[MODEL_LOCAL_VIEWER] != 0.0:
        el = np.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2])
        if el > F0:
            return (-p[0] / el, -p[1] / el, -p[2] / el)
    return (F0, F0, F1)


@kernel(counted=False, llvm_inline=True)
def shade_point(p, n, v, surface, lights, model, visibility, k):
    """Lit colour at point p with unit normal n seen from unit direction v: (primary rgb,
    secondary rgb), float32.

    p, n, v : float32 (x, y, z) tuples in view space; v points towards the viewer
    surface : `Surface`; lights : (L, LIGHT_SIZE); model : (MODEL_SIZE,)
    visibility : None (no shadows), (K, L) float32 S_i of each light at point k, or
        `ShadowMaps` (S_i looked up at p)

    Notes
    -----
    OpenGL 2.1 spec, section 2.14.1, with the lecture's shadow factor S_i::

        c = w_e·e_cm + a_cm·a_cs + Σ_i att_i·spot_i·[a_cm·a_cli + S_i·(max(n·VP_i, 0)·d_cm·d_cli
                                                     + f_i·max(n·h_i, 0)^s_rm·s_cm·s_cli)]

    with h_i = normalize(VP_i + v), or the lecture's Phong term (r·v)^n, r = 2(n·L)n - L,
    when the model row asks for it; w_e = 1, the model row's MODEL_EMISSION (0 takes the
    emission apart). att_i = 1/(k0 + k1·d + k2·d²) applies to positional lights only; the
    spot factor to any light whose cutoff is not 180, directional ones included, as Mesa's
    ffvertex_prog.c does. The specular sum is returned apart (secondary) when the light
    model asks for a separate specular colour, else folded into primary.
    """
    # float32 throughout, as GL implementations light (and twice the sqrt/div throughput)
    px, py, pz = np.float32(p[0]), np.float32(p[1]), np.float32(p[2])
    nx, ny, nz = np.float32(n[0]), np.float32(n[1]), np.float32(n[2])
    ex, ey, ez = np.float32(v[0]), np.float32(v[1]), np.float32(v[2])
    ar, ag, ab = surface.ambient
    dr, dg, db = surface.diffuse
    spr, spg, spb = surface.specular
    w_e = model[MODEL_EMISSION]  # 1, or 0 to take emission apart (`phong.terms`)
    r = w_e * surface.emission[0] + ar * model[MODEL_AMBIENT]
    g = w_e * surface.emission[1] + ag * model[MODEL_AMBIENT + 1]
    b = w_e * surface.emission[2] + ab * model[MODEL_AMBIENT + 2]
    sr = F0
    sg = F0
    sb = F0
    phong_form = model[MODEL_SPECULAR_FORM] != 0.0
    separate = model[MODEL_SEPARATE_SPECULAR] != 0.0
    shin = surface.shininess
    for i in range(lights.shape[0]):
        factor = F1
        lx = lights[i, LIGHT_POSITION]
        ly = lights[i, LIGHT_POSITION + 1]
        lz = lights[i, LIGHT_POSITION + 2]
        if lights[i, LIGHT_POSITIONAL] != 0.0:  # stored divided by w
            lx -= px
            ly -= py
            lz -= pz
            d2 = lx * lx + ly * ly + lz * lz
            inv_d = F1 / np.sqrt(d2) if d2 > F0 else F0
            d = d2 * inv_d
            lx *= inv_d
            ly *= inv_d
            lz *= inv_d
            den = (lights[i, LIGHT_ATTENUATION] + lights[i, LIGHT_ATTENUATION + 1] * d
                   + lights[i, LIGHT_ATTENUATION + 2] * d2)
            factor = F1 / den if den > F0 else F0
        # (directional lights are stored as unit vectors, without attenuation)
        if lights[i, LIGHT_IS_SPOT] != 0.0:  # the spot cone, for directional lights too
            cos_a = -(lx * lights[i, LIGHT_SPOT_DIRECTION]
                      + ly * lights[i, LIGHT_SPOT_DIRECTION + 1]
                      + lz * lights[i, LIGHT_SPOT_DIRECTION + 2])
            if cos_a < lights[i, LIGHT_SPOT_COS_CUTOFF]:
                factor = F0
            elif lights[i, LIGHT_SPOT_EXPONENT] != 0.0:
                factor *= max(cos_a, F0) ** lights[i, LIGHT_SPOT_EXPONENT]
        if factor == 0.0:
            continue
        ndl = nx * lx + ny * ly + nz * lz
        cr = ar * lights[i, LIGHT_AMBIENT]
        cg = ag * lights[i, LIGHT_AMBIENT + 1]
        cb = ab * lights[i, LIGHT_AMBIENT + 2]
        vis = F0
        if ndl > 0.0:  # S_i dims diffuse and specular, not ambient
            vis = light_visibility(visibility, k, i, (px, py, pz), (nx, ny, nz), ndl)
        if vis != 0.0:
            dv = vis * ndl
            cr += dv * dr * lights[i, LIGHT_DIFFUSE]
            cg += dv * dg * lights[i, LIGHT_DIFFUSE + 1]
            cb += dv * db * lights[i, LIGHT_DIFFUSE + 2]
            if phong_form:  # r = 2(n·L)n - L, term (r·v)^n
                rx = F2 * ndl * nx - lx
                ry = F2 * ndl * ny - ly
                rz = F2 * ndl * nz - lz
                s = rx * ex + ry * ey + rz * ez
            else:  # h = normalize(L + v), term (n·h)^n
                hx = lx + ex
                hy = ly + ey
                hz = lz + ez
                hl = hx * hx + hy * hy + hz * hz
                s = (nx * hx + ny * hy + nz * hz) / np.sqrt(hl) if hl > F0 else F0
            s = max(s, F0)
            if shin != 0.0:
                s = s**shin
            else:
                s = F1  # GL: 0^0 = 1
            s *= vis
            if separate:
                sr += factor * s * spr * lights[i, LIGHT_SPECULAR]
                sg += factor * s * spg * lights[i, LIGHT_SPECULAR + 1]
                sb += factor * s * spb * lights[i, LIGHT_SPECULAR + 2]
            else:
                cr += s * spr * lights[i, LIGHT_SPECULAR]
                cg += s * spg * lights[i, LIGHT_SPECULAR + 1]
                cb += s * spb * lights[i, LIGHT_SPECULAR + 2]
        r += factor * cr
        g += factor * cg
        b += factor * cb
    return r, g, b, sr, sg, sb


@kernel(inline=True)
def clamp01(c):
    return min(max(c, F0), F1)


CHUNK = 512  # points a thread takes at a time: fewer than this are lit on the calling thread


def light_vertices(points, normals, surfaces, lights, model, visibility, sides, normalize,
                   clamp, out) -> None:
    """Light many points: out[i, side] = shade_point at points[i] with ±normals[i].

    points : (N, 3) float32 view space; normals : (N, 3) float32 view space
    surfaces : `VertexSurfaces`; visibility : None, (N, L) or (1, L) float32 S_i per point,
        or `ShadowMaps` (S_i looked up at each point)
    sides : 1 to light the front (normal as given), 2 to light the back too (negated
        normal, back material: two-sided lighting); side 1 is left unwritten for 1
    normalize : make the normals unit length first (GL without GL_NORMALIZE: False)
    clamp : clamp each colour to [0, 1], as GL does per vertex
    out : (N, 2, 8) float32 per side primary rgba (alpha: the material's diffuse alpha, or
        the vertex colour's where colour material tracks the diffuse colour), secondary rgb,
        and a zero.
    """
    run_parallel(_light_chunks, -(-points.shape[0] // CHUNK), points, normals, surfaces, lights,
                 model, visibility, sides, normalize, clamp, out)


@kernel(counted=False)
def _light_chunks(points, normals, surfaces, lights, model, visibility, sides, normalize,
                  clamp, out, work):
    """The chunks of `light_vertices` that this thread claims from `work`."""
    mats, rows, colors, tracking = surfaces
    n = points.shape[0]
    chunk = claim(work)
    while chunk * CHUNK < n:
        for i in range(chunk * CHUNK, min(n, (chunk + 1) * CHUNK)):
            _light_point(i, points, normals, mats, rows, colors, tracking, lights, model,
                         visibility, sides, normalize, clamp, out)
        chunk = claim(work)


# compiled once, uncounted, and called per point: inlined into the two loops there were, the
# lighting equation was typed and compiled twice (a GL program's first frame: 8.8 s, measured)
@kernel(counted=False)
def _light_point(i, points, normals, mats, rows, colors, tracking, lights, model, visibility,
                 sides, normalize, clamp, out):
    """Point i of `light_vertices`: out[i, side] for each side."""
    n_rows = rows.shape[1]
    n_colors = colors.shape[0]
    n_tracking = tracking.shape[1]
    p = (points[i, 0], points[i, 1], points[i, 2])
    nx, ny, nz = normals[i, 0], normals[i, 1], normals[i, 2]
    nl = 1.0
    if normalize:
        nl = math.sqrt(nx * nx + ny * ny + nz * nz)
        nl = 1.0 / nl if nl > 0.0 else 1.0
    v = eye_direction(p, model)
    c = min(np.int64(i), n_colors - 1)  # one shared row, or one per point
    color = (np.float32(colors[c, 0]), np.float32(colors[c, 1]), np.float32(colors[c, 2]))
    for side in range(sides):
        sign = -nl if side == 1 else nl
        m = rows[side, min(np.int64(i), n_rows - 1)]
        surface = material_surface(mats, m)
        alpha = mats[m, MAT_ALPHA]
        bits = tracking[side, min(np.int64(i), n_tracking - 1)]
        if bits != 0:
            surface = tracked_surface(surface, color, bits)
            if bits & TRACK_DIFFUSE:
                alpha = colors[c, 3]
        col = shade_point(p, (nx * sign, ny * sign, nz * sign), v, surface, lights, model,
                          visibility, i)
        for j in range(3):
            out[i, side, j] = clamp01(col[j]) if clamp else col[j]
            out[i, side, 4 + j] = clamp01(col[3 + j]) if clamp else col[3 + j]
        out[i, side, 3] = clamp01(alpha) if clamp else alpha
        out[i, side, 7] = 0.0
