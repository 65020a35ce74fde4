"""`phong.Mesh` to and from `trimesh.Trimesh`, vertex for vertex.

A Trimesh's vertices, faces and UV coordinates become a Mesh's, with the Mesh's checks, and
its vertex normals when asked for (trimesh's `vertex_normals`: the file's, or computed by
trimesh, smooth across every edge); without them phong computes normals that keep creases.
A `trimesh.Scene` is flattened with its node transforms first. Colours are not kept.
"""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np

from phong.errors import InputError, PhongWarning
from phong.scene.mesh import Mesh


def from_trimesh(tm: Any, normals: bool = False) -> Mesh:
    """A Mesh of `tm` (a trimesh.Trimesh, or a trimesh.Scene flattened in world space).

    Vertex i and face j of `tm` are vertex i and face j of the Mesh (nothing merged or
    dropped). normals : take `tm.vertex_normals`; False (the default): none, computed on
    use with the object's crease angle.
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
    if not isinstance(normals, bool | np.bool_):
        raise InputError(f"normals = {normals!r}; expected True or False",
                         where="argument normals")
    positions = np.asarray(tm.vertices)
    kept = np.asarray(tm.vertex_normals) if normals and len(tm.faces) else None
    visual: Any = getattr(tm, "visual", None)
    if getattr(visual, "kind", None) in ("vertex", "face"):
        warnings.warn("Mesh.from_trimesh: the trimesh's vertex or face colours are not kept "
                      "(phong's meshes have none; give the Object a Material)", PhongWarning,
                      stacklevel=3)
    uvs = None
    if getattr(visual, "kind", None) == "texture" and getattr(visual, "uv", None) is not None:
        uv = np.asarray(visual.uv)
        uvs = uv if uv.shape == (positions.shape[0], 2) else None
    return Mesh(positions=positions, faces=np.asarray(tm.faces), normals=kept, uvs=uvs)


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
