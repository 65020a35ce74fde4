"""Lighting many points at once: vertices, face centroids, object centres.

`light_points` is the Python face of `phong._kernels.lighting.light_vertices`, the one loop
that evaluates the illumination equation per point, for `phong.render`'s constant, flat and
Gouraud shading and for `phong.gl`'s per-vertex lighting.
"""

from __future__ import annotations

import numpy as np

from phong._kernels.lighting import VertexSurfaces, light_vertices
from phong._kernels.shadows import ShadowMaps

__all__ = ["VertexSurfaces", "light_points"]

def light_points(points: np.ndarray, normals: np.ndarray, surfaces: VertexSurfaces,
                 lights: np.ndarray, model: np.ndarray, *, two_sided: bool, normalize: bool,
                 clamp: bool, visibility: np.ndarray | ShadowMaps | None = None,
                 out: np.ndarray | None = None) -> np.ndarray:
    """(N, 2, 8) float32 lit colours of N points, front and back (see `light_vertices`).

    points, normals : (N, 3) float32 view space; two_sided : also light the back (negated
    normal, back material), else side 1 is left unwritten; visibility : (N, L) or (1, L)
    float32 S_i, or `ShadowMaps` (S_i looked up at each point); None: no shadows (every
    S_i = 1, at no cost).
    """
    if out is None:
        out = np.empty((points.shape[0], 2, 8), dtype=np.float32)
    vis = visibility
    if isinstance(visibility, np.ndarray):
        vis = np.ascontiguousarray(visibility, dtype=np.float32)
    light_vertices(np.ascontiguousarray(points), np.ascontiguousarray(normals), surfaces, lights,
                   model, vis, 2 if two_sided else 1, normalize, clamp, out)
    return out
