"""The fragment stage: the colour of a visible sample, by shading model, then GL's colour sum.

Each shading model hands the tile loop its fragment inputs, a NamedTuple whose class picks
the fragment code at compile time (`phong._jit.by_type`):

    FaceColors        constant, flat (phong.render), GL_FLAT (phong.gl): one colour per face
    VertexColors      Gouraud (phong.render), GL_SMOOTH (phong.gl): colours interpolated
    PerSampleLighting Phong shading: normal interpolated, renormalised and lit per sample
    ShadowedSampleLighting  the same, with S_i from shadow maps per sample

`fragment` returns primary RGBA and secondary RGB; `shade_sample` picks the face's side and
adds them (`color_sum`), which is what every target stores.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from phong._jit import by_type, kernel
from phong._kernels.interpolate import interpolation_weights
from phong._kernels.lighting import (
    TRACK_DIFFUSE,
    clamp01,
    eye_direction,
    material_surface,
    shade_point,
    tracked_surface,
)
from phong._kernels.reflection import reflected
from phong._kernels.shadows import ShadowMaps
from phong._kernels.surface_maps import mapped_normal, mapped_surface, textured
from phong.lighting.layout import MAT_ALPHA


class FaceColors(NamedTuple):
    """One lit colour per face: constant and flat shading, GL_FLAT.

    key : (F,) int32, the row of `colors` each face takes (its object, the face itself, or
        its provoking vertex)
    colors : (K, 2, 8) float32, per row and side (front, back): primary RGBA, secondary RGB, 0
    """

    key: np.ndarray
    colors: np.ndarray


class VertexColors(NamedTuple):
    """Colours lit per vertex, interpolated perspective-correct: Gouraud, GL_SMOOTH.

    faces : (F, 3) int32; colors : (V, 2, 8) float32, as `FaceColors.colors` per vertex
    """

    faces: np.ndarray
    colors: np.ndarray


class PerSampleLighting(NamedTuple):
    """What Phong shading lights each sample with.

    faces : (F, 3) int32; view_pos, view_nrm : (V, 3) float32 (`VertexOutput`)
    face_obj : (F,) int32 object of each face; obj_mat : (O, 2) int32 front and back
        material row of each object; mats : (M, MAT_SIZE) float32
    lights : (L, LIGHT_SIZE) float32; model : (MODEL_SIZE,) float32
    colors : (V, 4) float32 vertex colours, or (1, 4) unused; obj_track : (O,) int32 the
        TRACK_* bits of the material colours each object's vertex colours replace
    visibility : None (no shadows), or (1, L) float32 S_i for every sample
    """

    faces: np.ndarray
    view_pos: np.ndarray
    view_nrm: np.ndarray
    face_obj: np.ndarray
    obj_mat: np.ndarray
    mats: np.ndarray
    lights: np.ndarray
    model: np.ndarray
    colors: np.ndarray
    obj_track: np.ndarray
    visibility: np.ndarray | None


class ShadowedSampleLighting(NamedTuple):
    """Phong shading with shadow maps: `PerSampleLighting`'s fields, then the `ShadowMaps`
    fields (prefixed shadow_) side by side, as numba's parallel loops take no tuple inside
    a tuple; S_i is looked up at each sample (`shadowed_inputs` makes one)."""

    faces: np.ndarray
    view_pos: np.ndarray
    view_nrm: np.ndarray
    face_obj: np.ndarray
    obj_mat: np.ndarray
    mats: np.ndarray
    lights: np.ndarray
    model: np.ndarray
    colors: np.ndarray
    obj_track: np.ndarray
    shadow_depth: np.ndarray
    shadow_eye: np.ndarray
    shadow_proj: np.ndarray
    shadow_first: np.ndarray
    shadow_per_light: np.ndarray
    shadow_center: np.ndarray
    shadow_params: np.ndarray


def shadowed_inputs(inputs: PerSampleLighting, maps: ShadowMaps) -> ShadowedSampleLighting:
    """`inputs` lit with S_i from `maps` per sample."""
    return ShadowedSampleLighting(*inputs[:-1], *maps)


@by_type
def fragment(inputs, maps, setup, t, w1, w2, side):
    """Primary RGBA and secondary RGB of set-up triangle t at screen-space barycentrics
    (1 - w1 - w2, w1, w2), for side 0 (front) or 1 (back), by the class of `inputs`; `maps`
    (`SurfaceMaps` or None) give Phong shading its per-sample material maps."""


@fragment.register(FaceColors)
@kernel(inline=True)
def _face_color(inputs, maps, setup, t, w1, w2, side):
    c = inputs.colors
    k = inputs.key[setup.face[t]]
    return (c[k, side, 0], c[k, side, 1], c[k, side, 2], c[k, side, 3],
            c[k, side, 4], c[k, side, 5], c[k, side, 6])


@kernel(inline=True)
def _corners(inputs, setup, t, w1, w2):
    """The face's vertices (rows of its `inputs.faces`) and their perspective-correct
    weights at the sample."""
    f = setup.face[t]
    i0, i1, i2 = inputs.faces[f, 0], inputs.faces[f, 1], inputs.faces[f, 2]
    o0, o1, o2 = interpolation_weights(setup, t, w1, w2)
    return i0, i1, i2, o0, o1, o2


@kernel(inline=True)
def _mix(c, i0, i1, i2, side, k, o0, o1, o2):
    return o0 * c[i0, side, k] + o1 * c[i1, side, k] + o2 * c[i2, side, k]


@fragment.register(VertexColors)
@kernel(inline=True)
def _vertex_color(inputs, maps, setup, t, w1, w2, side):
    i0, i1, i2, o0, o1, o2 = _corners(inputs, setup, t, w1, w2)
    c = inputs.colors
    return (_mix(c, i0, i1, i2, side, 0, o0, o1, o2), _mix(c, i0, i1, i2, side, 1, o0, o1, o2),
            _mix(c, i0, i1, i2, side, 2, o0, o1, o2), _mix(c, i0, i1, i2, side, 3, o0, o1, o2),
            _mix(c, i0, i1, i2, side, 4, o0, o1, o2), _mix(c, i0, i1, i2, side, 5, o0, o1, o2),
            _mix(c, i0, i1, i2, side, 6, o0, o1, o2))


@kernel(inline=True)
def _mix4(c, i0, i1, i2, k, o0, o1, o2):
    return o0 * c[i0, k] + o1 * c[i1, k] + o2 * c[i2, k]


@kernel(inline=True)
def _lerp3(a, i0, i1, i2, o0, o1, o2):
    return (o0 * a[i0, 0] + o1 * a[i1, 0] + o2 * a[i2, 0],
            o0 * a[i0, 1] + o1 * a[i1, 1] + o2 * a[i2, 1],
            o0 * a[i0, 2] + o1 * a[i1, 2] + o2 * a[i2, 2])


@kernel(counted=False, llvm_inline=True)
def _lit_sample(inputs, maps, setup, t, w1, w2, side, visibility):
    i0, i1, i2, o0, o1, o2 = _corners(inputs, setup, t, w1, w2)
    p = _lerp3(inputs.view_pos, i0, i1, i2, o0, o1, o2)
    nx, ny, nz = _lerp3(inputs.view_nrm, i0, i1, i2, o0, o1, o2)
    nl = math.sqrt(nx * nx + ny * ny + nz * nz)  # renormalise after interpolating
    if nl > 0.0:
        nl = 1.0 / nl
    if side == 1:
        nl = -nl
    obj = inputs.face_obj[setup.face[t]]
    m = inputs.obj_mat[obj, side]
    pf = (np.float32(p[0]), np.float32(p[1]), np.float32(p[2]))
    surface = mapped_surface(maps, setup, t, w1, w2, m, material_surface(inputs.mats, m))
    alpha = inputs.mats[m, MAT_ALPHA]
    bits = inputs.obj_track[obj]
    if bits != 0:  # the vertex colour, interpolated like Gouraud's, as GL's colour material
        c = inputs.colors
        color = (np.float32(_mix4(c, i0, i1, i2, 0, o0, o1, o2)),
                 np.float32(_mix4(c, i0, i1, i2, 1, o0, o1, o2)),
                 np.float32(_mix4(c, i0, i1, i2, 2, o0, o1, o2)))
        surface = tracked_surface(surface, color, bits)
        if bits & TRACK_DIFFUSE:
            alpha = np.float32(_mix4(c, i0, i1, i2, 3, o0, o1, o2))
    n = mapped_normal(maps, setup, t, w1, w2, m, (nx * nl, ny * nl, nz * nl))
    c = shade_point(pf, n, eye_direction(pf, inputs.model), surface, inputs.lights,
                    inputs.model, visibility, 0)
    return c[0], c[1], c[2], alpha, c[3], c[4], c[5]


@fragment.register(PerSampleLighting)
@kernel(inline=True)
def _phong_shading(inputs, maps, setup, t, w1, w2, side):
    return _lit_sample(inputs, maps, setup, t, w1, w2, side, inputs.visibility)


@fragment.register(ShadowedSampleLighting)
@kernel(inline=True)
def _phong_shadowed(inputs, maps, setup, t, w1, w2, side):
    shadows = ShadowMaps(inputs.shadow_depth, inputs.shadow_eye, inputs.shadow_proj,
                      inputs.shadow_first, inputs.shadow_per_light, inputs.shadow_center,
                      inputs.shadow_params)
    return _lit_sample(inputs, maps, setup, t, w1, w2, side, shadows)


@kernel(inline=True)
def color_sum(c, clamp):
    """RGBA = primary + secondary; GL clamps each, then the sum (GL 2.1 §3.9, §2.14.1)."""
    if clamp:
        return (min(clamp01(c[0]) + clamp01(c[4]), 1.0), min(clamp01(c[1]) + clamp01(c[5]), 1.0),
                min(clamp01(c[2]) + clamp01(c[6]), 1.0), clamp01(c[3]))
    return c[0] + c[4], c[1] + c[5], c[2] + c[6], c[3]


@kernel(inline=True)
def shade_sample(inputs, maps, texels, ly, lx, env, setup, two_side, clamp, t, w1, w2):
    """The RGBA a target stores for set-up triangle t at (w1, w2), the tile's sample [ly, lx]:
    the fragment of the side the triangle shows (back faces take the back colour under
    two-sided lighting), textured (`SurfaceMaps` and the tile's `tile_texels`, or None),
    with the environment's reflection (`EnvironmentLighting`, or None), summed. Tile loops
    pass two_side as a constant: per-sample code then indexes one side."""
    side = 1 if (two_side and setup.back[t] != 0) else 0
    c = textured(maps, texels, ly, lx, setup, t, side,
                 fragment(inputs, maps, setup, t, w1, w2, side))
    return color_sum(reflected(env, setup, t, w1, w2, side, c), clamp)
