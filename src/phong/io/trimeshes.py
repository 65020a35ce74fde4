"""`phong.Mesh` to and from `trimesh.Trimesh`, vertex for vertex.

A Trimesh's vertices, faces, UV coordinates and vertex colours become a Mesh's, with the
Mesh's checks, and its vertex normals when asked for (trimesh's `vertex_normals`: the
file's, or computed by trimesh, smooth across every edge); without them phong computes
normals that keep creases. A `trimesh.Scene` is flattened with its node transforms first.

Only colours the trimesh holds are taken, never ones trimesh would make up: a
`ColorVisuals` whose vertex colours were set (its `kind` is "vertex"; an unset one answers
a default grey), or the "color" vertex attribute of a `TextureVisuals` (where trimesh keeps
a glTF COLOR_0 beside a material), never `TextureVisuals.to_color()` (the material's
colour or texture sampled per vertex). Face colours are not kept (a Mesh has none): a
PhongWarning says so.
"""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np

from phong.errors import InputError, PhongWarning
from phong.scene.mesh import Mesh


def vertex_colors_of(geometry: Any) -> np.ndarray | None:
    """The (V, 3) or (V, 4) vertex colours `geometry` (a trimesh.Trimesh) holds, in the
    dtype trimesh keeps them (uint8 for `ColorVisuals`; a glTF accessor's own dtype for a
    `TextureVisuals`' "color" attribute: uint8, uint16 or float), or None."""
    visual: Any = getattr(geometry, "visual", None)
    n = len(geometry.vertices)
    colors = None
    kind = getattr(visual, "kind", None)
    if kind == "vertex":
        colors = visual.vertex_colors
    elif kind == "texture":
        attributes = getattr(visual, "vertex_attributes", None)
        colors = attributes.get("color") if attributes is not None else None
    if colors is None:
        return None
    colors = np.asarray(colors)
    if colors.ndim != 2 or colors.shape[0] != n or colors.shape[1] not in (3, 4):
        return None
    return colors


def from_trimesh(tm: Any, normals: bool = False) -> Mesh:
    """A Mesh of `tm` (a trimesh.Trimesh, or a trimesh.Scene flattened in world space).

    Vertex i and face j of `tm` are vertex i and face j of the Mesh (nothing merged or
    dropped). normals : take `tm.vertex_normals`; False (the default): none, computed on
    use with the object's crease angle. Vertex colours are kept (a Scene's only if each of
    its meshes has its own).
    """
    import trimesh

    scene_colored = True
    if isinstance(tm, trimesh.Scene):
        geometry = tm.to_geometry() if tm.geometry else None
        if not isinstance(geometry, trimesh.Trimesh):
            raise InputError("the trimesh.Scene holds no triangle mesh; expected at least one "
                             "Trimesh in it", where="argument tm")
        parts = [g for g in tm.geometry.values() if isinstance(g, trimesh.Trimesh)]
        # concatenating meshes of different visuals samples the others' materials
        scene_colored = all(vertex_colors_of(g) is not None for g in parts)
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
    if getattr(visual, "kind", None) == "face":
        warnings.warn("Mesh.from_trimesh: the trimesh's face colours are not kept (a phong "
                      "Mesh has per-vertex colours only)", PhongWarning, stacklevel=3)
    uvs = None
    if getattr(visual, "kind", None) == "texture" and getattr(visual, "uv", None) is not None:
        uv = np.asarray(visual.uv)
        uvs = uv if uv.shape == (positions.shape[0], 2) else None
    colors = vertex_colors_of(tm) if scene_colored else None
    return Mesh(positions=positions, faces=np.asarray(tm.faces), normals=kept, uvs=uvs,
                colors=colors)


def to_trimesh(mesh: Mesh) -> Any:
    """A trimesh.Trimesh with `mesh`'s vertices and faces in order (process=False), its
    vertex normals when it has them, its UVs as a TextureVisuals and its colours as uint8
    RGBA (the ColorVisuals' vertex_colors; beside UVs, the TextureVisuals' "color" vertex
    attribute, which trimesh's glTF export writes as COLOR_0)."""
    import trimesh

    visual = None
    colors = None
    if mesh.colors is not None:
        colors = np.round(mesh.colors.astype(np.float64) * 255.0).astype(np.uint8)
    if mesh.uvs is not None:
        visual = trimesh.visual.TextureVisuals(uv=np.array(mesh.uvs, dtype=np.float64))
        if colors is not None:
            visual.vertex_attributes["color"] = colors
    elif colors is not None:
        visual = trimesh.visual.ColorVisuals(vertex_colors=colors)  # type: ignore[assignment]
    tm = trimesh.Trimesh(vertices=np.array(mesh.positions, dtype=np.float64),
                         faces=np.array(mesh.faces, dtype=np.int64), visual=visual,
                         process=False, validate=False)
    if mesh.normals is not None:
        tm.vertex_normals = np.array(mesh.normals, dtype=np.float64)  # type: ignore[method-assign]
    return tm
