"""The illumination equation, written once: per vertex, per pixel and per ray hit.

Packed layouts (float32 rows), documented once here:

light row (LIGHT_SIZE):
    0:3 ambient a_cli, 3:6 diffuse d_cli, 6:9 specular s_cli,
    9:13 position P_pli in view space, divided by w (w = 0: unit direction towards the
         light, 12 stays 0),
    13:16 spot direction s_dli (view space, unit), 16 spot exponent s_rli,
    17 cos(spot cutoff c_rli), 18 1.0 if the light is a spot (c_rli != 180),
    19:22 constant, linear, quadratic attenuation k0, k1, k2
model row (MODEL_SIZE):
    0:3 global ambient a_cs, 3 local viewer, 4 two-sided, 5 separate specular,
    6 specular form (0 = Blinn-Phong (N·H)^n, GL's; 1 = Phong (R·V)^n), 7 clamp (GL mode),
    8 normalise the normals given to `light_points` (GL only without GL_NORMALIZE: 0)
material row: see `phong.scene.materials.pack_materials` (ambient, diffuse, specular, emission,
shininess).
"""

from __future__ import annotations

import math

import numpy as np

from phong._jit import kernel, prange

LIGHT_SIZE = 22
F0, F1, F2 = np.float32(0.0), np.float32(1.0), np.float32(2.0)
MODEL_SIZE = 9


@kernel(inline=True)
def shade_point(px, py, pz, nx, ny, nz, mats, m, lights, model):
    """Lit colour at view-space point p with unit normal n: (primary rgb, secondary rgb).

    Notes
    -----
    OpenGL 2.1 spec, section 2.14.1::

        c = e_cm + a_cm·a_cs + Σ_i att_i·spot_i·[a_cm·a_cli + max(n·VP_i, 0)·d_cm·d_cli
                                                 + f_i·max(n·h_i, 0)^s_rm·s_cm·s_cli]

    with h_i = normalize(VP_i + VP_e), or the lecture's Phong term (R·V)^n, R = 2(n·L)n - L,
    when model[6] == 1; `m` is the material's row in `mats`. att_i = 1/(k0 + k1·d + k2·d²)
    applies to positional lights (w != 0) only; the spot factor to any light whose cutoff is
    not 180, directional ones included, as Mesa's ffvertex_prog.c does. The specular
    sum is returned apart (secondary) when the light model asks for a separate specular
    colour, else it is folded into primary.
    """
    # float32 throughout, as GL implementations light (and twice the sqrt/div throughput)
    px, py, pz = np.float32(px), np.float32(py), np.float32(pz)
    nx, ny, nz = np.float32(nx), np.float32(ny), np.float32(nz)
    r = mats[m, 9] + mats[m, 0] * model[0]
    g = mats[m, 10] + mats[m, 1] * model[1]
    b = mats[m, 11] + mats[m, 2] * model[2]
    sr = F0
    sg = F0
    sb = F0
    if model[3] != 0.0:  # local viewer: VP_e = normalize(-p)
        el = np.sqrt(px * px + py * py + pz * pz)
        if el > F0:
            ex, ey, ez = -px / el, -py / el, -pz / el
        else:
            ex, ey, ez = F0, F0, F1
    else:
        ex, ey, ez = F0, F0, F1
    phong_form = model[6] != 0.0
    shin = mats[m, 12]
    for i in range(lights.shape[0]):
        factor = F1
        lx, ly, lz = lights[i, 9], lights[i, 10], lights[i, 11]
        if lights[i, 12] != 0.0:  # positional (stored divided by w)
            lx -= px
            ly -= py
            lz -= pz
            d2 = lx * lx + ly * ly + lz * lz
            inv_d = F1 / np.sqrt(d2) if d2 > F0 else F0
            d = d2 * inv_d
            lx *= inv_d
            ly *= inv_d
            lz *= inv_d
            den = lights[i, 19] + lights[i, 20] * d + lights[i, 21] * d2
            factor = F1 / den if den > F0 else F0
        # (directional lights are stored as unit vectors, without attenuation)
        if lights[i, 18] != 0.0:  # the spot cone, for directional lights too (as Mesa)
            cos_a = -(lx * lights[i, 13] + ly * lights[i, 14] + lz * lights[i, 15])
            if cos_a < lights[i, 17]:
                factor = F0
            elif lights[i, 16] != 0.0:
                factor *= max(cos_a, F0) ** lights[i, 16]
        if factor == 0.0:
            continue
        ndl = nx * lx + ny * ly + nz * lz
        cr = mats[m, 0] * lights[i, 0]
        cg = mats[m, 1] * lights[i, 1]
        cb = mats[m, 2] * lights[i, 2]
        if ndl > 0.0:
            cr += ndl * mats[m, 3] * lights[i, 3]
            cg += ndl * mats[m, 4] * lights[i, 4]
            cb += ndl * mats[m, 5] * lights[i, 5]
            if phong_form:  # R = 2(n·L)n - L, term (R·V)^n
                rx = F2 * ndl * nx - lx
                ry = F2 * ndl * ny - ly
                rz = F2 * ndl * nz - lz
                s = rx * ex + ry * ey + rz * ez
            else:  # h = normalize(L + V), term (n·h)^n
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
            if model[5] != 0.0:
                sr += factor * s * mats[m, 6] * lights[i, 6]
                sg += factor * s * mats[m, 7] * lights[i, 7]
                sb += factor * s * mats[m, 8] * lights[i, 8]
            else:
                cr += s * mats[m, 6] * lights[i, 6]
                cg += s * mats[m, 7] * lights[i, 7]
                cb += s * mats[m, 8] * lights[i, 8]
        r += factor * cr
        g += factor * cg
        b += factor * cb
    return r, g, b, sr, sg, sb


@kernel(parallel=True)
def light_points(points, normals, mat_index, flip, mats, lights, model, out):
    """Light many points: out[i] = shade_point(points[i], ±normals[i]) as 6 floats.

    points : (N, 3) float32 view space; normals : (N, 3) float32 (normalised if model[8])
    mat_index : (N,) int32 rows of `mats`; flip : negate the normal (back faces)
    out : (N, 6) float32 primary rgb, secondary rgb; clamped to [0, 1] in GL mode (model[7]).
    """
    sign = -1.0 if flip else 1.0
    clamp = model[7] != 0.0
    for i in prange(points.shape[0]):
        nx, ny, nz = normals[i, 0], normals[i, 1], normals[i, 2]
        nl = sign
        if model[8] != 0.0:
            nl = math.sqrt(nx * nx + ny * ny + nz * nz)
            nl = sign / nl if nl > 0.0 else sign
        nx, ny, nz = nx * nl, ny * nl, nz * nl
        c = shade_point(points[i, 0], points[i, 1], points[i, 2], nx, ny, nz,
                        mats, mat_index[i], lights, model)
        for k in range(6):
            v = c[k]
            if clamp:
                v = min(max(v, 0.0), 1.0)
            out[i, k] = v

