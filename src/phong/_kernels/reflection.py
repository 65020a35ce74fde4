"""Reflection (environment) mapping at a sample: kr·C_r times the environment seen along the
reflected view ray, the rasterizer's stand-in for the global model's kr·I_reflected.

Per sample, under every shading model: the interpolated, renormalised normal n and the unit
vector v towards the eye (normalize(-p), or (0, 0, 1) for an orthographic camera), then

    R = 2(n·v)n - v        (view space; world space for cube and latitude-longitude maps)
    c_secondary += kr·C_r·env(R)

added after texturing, as GL adds the secondary colour, so a texture does not tint it.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from phong._jit import by_type, claim, kernel, run_parallel
from phong._kernels.interpolate import interpolation_weights
from phong._kernels.texture import (
    ENV_SPHERE,
    EnvironmentData,
    sample_environment,
)


class EnvironmentLighting(NamedTuple):
    """What reflection mapping reads per sample (`phong.raster.environment`).

    faces : (F, 3) int32; view_pos, view_nrm : (V, 3) float32 (`VertexOutput`)
    face_obj : (F,) int32; obj_mat : (O, 2) int32 front and back material rows
    mat_reflect : (M, 3) float32 the `reflective` colour kr·C_r of each material row
    frame : (4, 3) float32: rows 0-2 world_from_view's rotation, row 3 (perspective, 0, 0)
    kind ... border : the `EnvironmentData`, field by field
    """

    faces: np.ndarray
    view_pos: np.ndarray
    view_nrm: np.ndarray
    face_obj: np.ndarray
    obj_mat: np.ndarray
    mat_reflect: np.ndarray
    frame: np.ndarray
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


@kernel(counted=False)
def _environment(env, setup, t, w1, w2, side, m):
    """kr·C_r·env(R) at the sample (not inlined: compiled once, not per fragment variant)."""
    f = setup.face[t]
    i0, i1, i2 = env.faces[f, 0], env.faces[f, 1], env.faces[f, 2]
    o0, o1, o2 = interpolation_weights(setup, t, w1, w2)
    p, q = env.view_pos, env.view_nrm
    nx = o0 * q[i0, 0] + o1 * q[i1, 0] + o2 * q[i2, 0]
    ny = o0 * q[i0, 1] + o1 * q[i1, 1] + o2 * q[i2, 1]
    nz = o0 * q[i0, 2] + o1 * q[i1, 2] + o2 * q[i2, 2]
    nl = math.sqrt(nx * nx + ny * ny + nz * nz)
    if nl > 0.0:
        nl = 1.0 / nl
    if side == 1:
        nl = -nl
    nx, ny, nz = nx * nl, ny * nl, nz * nl
    vx, vy, vz = 0.0, 0.0, 1.0
    if env.frame[3, 0] != 0.0:  # perspective: towards the eye at the origin
        px = o0 * p[i0, 0] + o1 * p[i1, 0] + o2 * p[i2, 0]
        py = o0 * p[i0, 1] + o1 * p[i1, 1] + o2 * p[i2, 1]
        pz = o0 * p[i0, 2] + o1 * p[i1, 2] + o2 * p[i2, 2]
        pl = math.sqrt(px * px + py * py + pz * pz)
        if pl > 0.0:
            vx, vy, vz = -px / pl, -py / pl, -pz / pl
    k = 2.0 * (nx * vx + ny * vy + nz * vz)
    rx, ry, rz = k * nx - vx, k * ny - vy, k * nz - vz
    data = EnvironmentData(env.kind, env.texels, env.level_offset, env.level_w, env.level_h,
                           env.first_level, env.num_levels, env.wrap_s, env.wrap_t,
                           env.min_filter, env.mag_filter, env.texels8, env.level_u8,
                           env.border)
    if env.kind[0] != ENV_SPHERE:  # to world space
        w = env.frame
        rx, ry, rz = (w[0, 0] * rx + w[0, 1] * ry + w[0, 2] * rz,
                      w[1, 0] * rx + w[1, 1] * ry + w[1, 2] * rz,
                      w[2, 0] * rx + w[2, 1] * ry + w[2, 2] * rz)
    r, g, b = sample_environment(data, rx, ry, rz)
    return (np.float32(r * env.mat_reflect[m, 0]), np.float32(g * env.mat_reflect[m, 1]),
            np.float32(b * env.mat_reflect[m, 2]))


@by_type
def reflected(env, setup, t, w1, w2, side, c):
    """The fragment colour `c` (primary RGBA, secondary RGB) with the environment's
    reflection added to the secondary colour; unchanged where `env` is None or the
    material is not reflective."""


@reflected.register(type(None))
@kernel(inline=True)
def _no_environment(env, setup, t, w1, w2, side, c):
    return c


@reflected.register(EnvironmentLighting)
@kernel(inline=True)
def _mirror(env, setup, t, w1, w2, side, c):
    m = env.obj_mat[env.face_obj[setup.face[t]], side]
    if env.mat_reflect[m, 0] == 0.0 and env.mat_reflect[m, 1] == 0.0 and \
            env.mat_reflect[m, 2] == 0.0:
        return c
    r, g, b = _environment(env, setup, t, w1, w2, side, m)
    return c[0], c[1], c[2], c[3], c[4] + r, c[5] + g, c[6] + b


_PAINT_SKY_CHUNK = 4  # items a thread takes at a time


def paint_sky(rgb, coverage, env, ray, world_from_view, perspective) -> None:
    """rgb[r, c] += (1 - coverage[r, c])·env(d) for each pixel's ray d (top row first).

    ray : (4, 3) float64: view_from_clip applied to NDC (x, y, 1, 1) is ray @ (x, y, 1), whose
        first three divided by the fourth are the far-plane point, the ray's direction from
        the eye at the origin (perspective); -Z for an orthographic camera
    world_from_view : (3, 3) float64; env : `EnvironmentData` (its directions in world space,
        or in view space for a sphere map: then pass the identity)
    """
    run_parallel(_paint_sky_chunks, -(-coverage.shape[0] // _PAINT_SKY_CHUNK), rgb, coverage, env,
                 ray, world_from_view, perspective)


@kernel(counted=False)
def _paint_sky_chunks(rgb, coverage, env, ray, world_from_view, perspective, work):
    """The chunks of `paint_sky` that this thread claims from `work`."""
    h, w = coverage.shape
    n_items = h
    while True:
        lo = claim(work) * _PAINT_SKY_CHUNK
        if lo >= n_items:
            break
        for r in range(lo, min(n_items, lo + _PAINT_SKY_CHUNK)):
            y = 1.0 - (r + 0.5) / h * 2.0
            for c in range(w):
                k = 1.0 - coverage[r, c]
                if k <= 0.0:
                    continue
                dx, dy, dz = 0.0, 0.0, -1.0
                if perspective:
                    x = (c + 0.5) / w * 2.0 - 1.0
                    q = ray[3, 0] * x + ray[3, 1] * y + ray[3, 2]
                    dx = (ray[0, 0] * x + ray[0, 1] * y + ray[0, 2]) / q
                    dy = (ray[1, 0] * x + ray[1, 1] * y + ray[1, 2]) / q
                    dz = (ray[2, 0] * x + ray[2, 1] * y + ray[2, 2]) / q
                m = world_from_view
                sx, sy, sz = sample_environment(env, m[0, 0] * dx + m[0, 1] * dy + m[0, 2] * dz,
                                                m[1, 0] * dx + m[1, 1] * dy + m[1, 2] * dz,
                                                m[2, 0] * dx + m[2, 1] * dy + m[2, 2] * dz)
                rgb[r, c, 0] += k * sx
                rgb[r, c, 1] += k * sy
                rgb[r, c, 2] += k * sz
