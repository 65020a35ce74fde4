"""Shading models, by name: where the illumination equation is evaluated.

constant : once per object (at its centre, normal facing the viewer): no depth cues
flat     : once per triangle, at its centroid with its face normal
gouraud  : once per vertex; colour interpolated across the triangle (GL_SMOOTH)
phong    : per pixel (sample), from the interpolated, renormalised normal and position
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from phong._arena import scratch
from phong._kernels.lighting import light_points
from phong._kernels.shade import CONSTANT, FLAT, GOURAUD, PHONG


@dataclass(frozen=True)
class ShadingModel:
    name: str
    code: int
    description: str


SHADING_MODELS: dict[str, ShadingModel] = {}


def register_shading(name: str, code: int, description: str) -> None:
    SHADING_MODELS[name] = ShadingModel(name, code, description)


register_shading("constant", CONSTANT, "one colour per object, lit once, no depth cues")
register_shading("flat", FLAT, "one colour per triangle, from its face normal")
register_shading("gouraud", GOURAUD, "lit per vertex, colour interpolated (GL_SMOOTH)")
register_shading("phong", PHONG, "normal interpolated, renormalised and lit per pixel")


def face_normals(pos: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(F, 3) float32 geometric normals from the counter-clockwise winding (not normalised)."""
    p = pos.astype(np.float64)
    a, b, c = p[faces[:, 0]], p[faces[:, 1]], p[faces[:, 2]]
    return np.cross(b - a, c - a).astype(np.float32)


def prelight(code: int, geo, lights: np.ndarray, model: np.ndarray) -> np.ndarray:
    """Colours lit before rasterization: (K, 2, 6) float32, front and back, per object
    (constant), face (flat) or vertex (Gouraud); a (1, 2, 6) placeholder for Phong shading.
    """
    if code == CONSTANT:
        points = geo.obj_centre.astype(np.float32)
        normals = np.tile(np.float32([0.0, 0.0, 1.0]), (points.shape[0], 1))
        obj = np.arange(points.shape[0])
    elif code == FLAT:
        f = geo.faces
        points = ((geo.pos[f[:, 0]] + geo.pos[f[:, 1]] + geo.pos[f[:, 2]]) / 3.0).astype(np.float32)
        normals = face_normals(geo.pos, f)
        obj = geo.face_obj
    elif code == GOURAUD:
        points, normals, obj = geo.pos, geo.nrm, geo.vert_obj
    else:
        return np.zeros((1, 2, 6), dtype=np.float32)
    out = scratch("prelight.colors", (points.shape[0], 2, 6), np.float32)
    points = np.ascontiguousarray(points)
    normals = np.ascontiguousarray(normals)
    for side in (0, 1) if model[4] != 0.0 else (0,):  # two-sided: back material and -n
        light_points(points, normals, np.ascontiguousarray(geo.obj_mat[obj, side]), side == 1,
                     geo.mats, lights, model, out[:, side])
    return out
