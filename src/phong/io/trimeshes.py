"""`phong.Mesh` to and from `trimesh.Trimesh`, vertex for vertex.

A Trimesh's vertices, faces, vertex normals (only those it holds already: ones a file gave
or a user set, not those trimesh would compute) and UV coordinates become a Mesh's, with
the Mesh's checks; a `trimesh.Scene` is flattened with its node transforms first.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from phong.errors import InputError
from phong.scene.mesh import Mesh


def from_trimesh(tm: Any) -> Mesh:
    """A Mesh of `tm` (a trimesh.Trimesh, or a trimesh.Scene flattened in world space).

    Vertex i and face j of `tm` are vertex i and face j of the Mesh (nothing merged or
    dropped); normals are kept where `tm` holds them already, else computed on use.
    """
    import trimesh

    if isinstance(tm, trimesh.Scene):
        geometry = tm.to_geometry() if tm.geometry else None
        if not isinstance(geometry, trimesh.Trimesh):
            raise InputError("the trimesh.Scene holds no triangle mesh; expected at least one "
                             "Trimesh in it", where="argument tm")
        tm = geometry
    if not isinstance(tm, trimesh.Trimesh):
        raise InputError(f"tm is {type(tm).__name__}; expected a trimesh.Trimesh or "
                         "trimesh.Scene (a point cloud or path has no triangles)",
                         where="argument tm")
    positions = np.asarray(tm.vertices)
    normals = None
    cached = tm._cache.cache.get("vertex_normals") if hasattr(tm, "_cache") else None
    if cached is not None and np.shape(cached) == positions.shape:
        normals = np.asarray(cached)
    uvs = None
    visual: Any = getattr(tm, "visual", None)
    if getattr(visual, "kind", None) == "texture" and getattr(visual, "uv", None) is not None:
        uv = np.asarray(visual.uv)
        uvs = uv if uv.shape == (positions.shape[0], 2) else None
    return Mesh(positions=positions, faces=np.asarray(tm.faces), normals=normals, uvs=uvs)


def to_trimesh(mesh: Mesh) -> Any:
    """A trimesh.Trimesh with `mesh`'s vertices and faces in order (process=False), its
    vertex normals when it has them and its UVs as a TextureVisuals."""
    import trimesh

    visual = None
    if mesh.uvs is not None:
        visual = trimesh.visual.TextureVisuals(uv=np.array(mesh.uvs, dtype=np.float64))
    tm = trimesh.Trimesh(vertices=np.array(mesh.positions, dtype=np.float64),
                         faces=np.array(mesh.faces, dtype=np.int64), visual=visual,
                         process=False, validate=False)
    if mesh.normals is not None:
        tm.vertex_normals = np.array(mesh.normals, dtype=np.float64)  # type: ignore[method-assign]
    return tm
