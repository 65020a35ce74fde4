"""Shading models, by name: where the illumination equation is evaluated.

constant : once per object (at its centre, normal facing the viewer): no depth cues, and
           no shadows
flat     : once per triangle, at its centroid with its face normal (the winding's, negated
           for an object whose transform mirrors, as the normal matrix turns vertex normals);
           shadows (S_i) looked up at the centroid
gouraud  : once per vertex, S_i looked up at the vertex; colour interpolated across the
           triangle (GL_SMOOTH)
phong    : per pixel (sample), from the interpolated, renormalised normal and position,
           S_i looked up at the sample

A model is its `prepare` step (the lighting done before rasterization, if any) and the
fragment inputs it returns, whose class picks the fragment code in
`phong._kernels.fragment`. `phong.render`, the CLI and the scene files look models up here.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from phong._arena import scratch
from phong._kernels.fragment import (
    FaceColors,
    PerSampleLighting,
    ShadowedSampleLighting,
    VertexColors,
    shadowed_inputs,
)
from phong._kernels.shadows import ShadowMaps
from phong.lighting.points import VertexSurfaces, light_points
from phong.raster.vertex import FrameGeometry


@dataclass(frozen=True)
class FrameLighting:
    """A frame's packed lighting: lights (L, LIGHT_SIZE), the light model (MODEL_SIZE,) and
    the materials (M, MAT_SIZE) in `FrameGeometry.obj_mat` row order, all float32; whether
    back faces are lit with the back material (two-sided) and colours clamped (GL mode);
    the frame's `ShadowMaps`, or None without shadows."""

    lights: np.ndarray
    model: np.ndarray
    mats: np.ndarray
    two_sided: bool
    clamp: bool
    shadows: ShadowMaps | None = None


@dataclass(frozen=True)
class ShadingModel:
    """name : as the CLI and scene files say it; inputs : the fragment-inputs class that
    `prepare(geo, lighting)` returns, whose fragment code draws the model."""

    name: str
    description: str
    inputs: type
    prepare: Callable[[FrameGeometry, FrameLighting], tuple]


SHADING_MODELS: dict[str, ShadingModel] = {}


def register_shading(name: str, description: str, inputs: type):
    """Register the decorated `prepare(geo, lighting)` as shading model `name`."""

    def add(prepare):
        SHADING_MODELS[name] = ShadingModel(name, description, inputs, prepare)
        return prepare

    return add


def face_normals(pos: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(F, 3) float32 unit geometric normals from the counter-clockwise winding, (b - a) x
    (c - a) normalised in float64 (its length overflows float32 for coordinates from
    ~1e19); zero for a degenerate face."""
    p = pos.astype(np.float64)
    a, b, c = p[faces[:, 0]], p[faces[:, 1]], p[faces[:, 2]]
    n = np.cross(b - a, c - a)
    length = np.sqrt(np.einsum("ij,ij->i", n, n))[:, None]
    return np.divide(n, length, out=np.zeros_like(n), where=length > 0).astype(np.float32)


def _light(points, normals, objects, geo: FrameGeometry, lit: FrameLighting,
           colors: np.ndarray, shadowed: bool = True) -> np.ndarray:
    """(N, 2, 8) float32 colours of N points of the given objects, their materials' rows and
    vertex colours `colors` ((N, 4), or (1, 4) unused), with the frame's shadows when
    `shadowed`."""
    track = geo.obj_track[objects] if geo.obj_track.any() else geo.obj_track[:1]
    surfaces = VertexSurfaces(mats=lit.mats,
                              rows=np.ascontiguousarray(geo.obj_mat[objects].T),
                              colors=np.ascontiguousarray(colors, dtype=np.float32),
                              tracking=np.ascontiguousarray(np.stack([track, track])))
    out = scratch("prelight.colors", (points.shape[0], 2, 8), np.float32)
    return light_points(points, normals, surfaces, lit.lights, lit.model,
                        two_sided=lit.two_sided, normalize=True, clamp=lit.clamp,
                        visibility=lit.shadows if shadowed else None, out=out)


def _mean_colors(geo: FrameGeometry, groups: np.ndarray, n: int) -> np.ndarray:
    """(n, 4) mean vertex colour of each group of vertices (groups: (V,) its group), or
    the frame's (1, 4) placeholder when no object has colours."""
    if not geo.obj_track.any():
        return geo.colors
    count = np.bincount(groups, minlength=n).astype(np.float64)
    sums = np.stack([np.bincount(groups, geo.colors[:, k], minlength=n) for k in range(4)], 1)
    return (sums / np.maximum(count, 1.0)[:, None]).astype(np.float32)


@register_shading("constant", "one colour per object, lit once, no depth cues", FaceColors)
def _constant(geo: FrameGeometry, lit: FrameLighting) -> FaceColors:
    points = geo.obj_centre.astype(np.float32)
    normals = np.tile(np.array([0.0, 0.0, 1.0], dtype=np.float32), (points.shape[0], 1))
    colors = _light(points, normals, np.arange(points.shape[0]), geo, lit,
                    _mean_colors(geo, geo.vert_obj, points.shape[0]), shadowed=False)
    return FaceColors(key=geo.face_obj, colors=colors)


@register_shading("flat", "one colour per triangle, from its face normal", FaceColors)
def _flat(geo: FrameGeometry, lit: FrameLighting) -> FaceColors:
    f, pos = geo.faces, geo.vertices.view_pos
    p = pos.astype(np.float64)  # the centroid's sum overflows float32 from ~1e38
    points = ((p[f[:, 0]] + p[f[:, 1]] + p[f[:, 2]]) / 3.0).astype(np.float32)
    normals = face_normals(pos, f)
    if geo.obj_mirror.any():  # a mirroring transform reverses the winding: point outward again
        normals[geo.obj_mirror[geo.face_obj]] *= -1.0
    vc = geo.colors
    if geo.obj_track.any():  # the colour at the centroid, where the face is lit
        vc = ((vc[f[:, 0]] + vc[f[:, 1]] + vc[f[:, 2]]) / np.float32(3.0)).astype(np.float32)
    colors = _light(points, normals, geo.face_obj, geo, lit, vc)
    return FaceColors(key=np.arange(f.shape[0], dtype=np.int32), colors=colors)


@register_shading("gouraud", "lit per vertex, colour interpolated (GL_SMOOTH)", VertexColors)
def _gouraud(geo: FrameGeometry, lit: FrameLighting) -> VertexColors:
    v = geo.vertices
    return VertexColors(faces=geo.faces,
                        colors=_light(v.view_pos, v.view_nrm, geo.vert_obj, geo, lit,
                                      geo.colors))


@register_shading("phong", "normal interpolated, renormalised and lit per pixel",
                  PerSampleLighting)
def _phong(geo: FrameGeometry,
           lit: FrameLighting) -> PerSampleLighting | ShadowedSampleLighting:
    v = geo.vertices
    inputs = PerSampleLighting(faces=geo.faces, view_pos=v.view_pos, view_nrm=v.view_nrm,
                               face_obj=geo.face_obj, obj_mat=geo.obj_mat, mats=lit.mats,
                               lights=lit.lights, model=lit.model, colors=geo.colors,
                               obj_track=geo.obj_track, visibility=None)
    return inputs if lit.shadows is None else shadowed_inputs(inputs, lit.shadows)
