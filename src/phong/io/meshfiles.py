"""Mesh files in, `MeshPart`s out: OBJ (+MTL) by hand, PLY, STL, OFF, glTF via trimesh.

This module holds the loader (`load_mesh_file`) and the conversion of what trimesh reads
into meshes and GL materials. trimesh reads what it is given as best it can: a truncated
binary STL it retries as text, a PLY face list longer than its line it pads from the next,
an OFF with fewer faces than its header declares it loads. So before trimesh sees a file,
`check_file` (in `phong.io.meshchecks`) checks that it holds what its header declares (and,
for glTF, that its JSON parses and its buffers exist and are as long as it says), and the
error says what is missing. Messages quote at most a token of the file.

Vertex colours are kept where the file has them: PLY ``red green blue [alpha]`` vertex
properties (integers divided by their type's largest value, 255 for uchar; floats as they
are), glTF's COLOR_0 (float, or normalized unsigned byte or short; VEC3 or VEC4); a
value outside [0, 1] is refused. Face colours are not kept (a PhongWarning says so).
trimesh keeps a glTF primitive's COLOR_0 exactly when the primitive has a material, and
rounds it to 8 bits when it has none.

glTF materials become GL materials by the rule in `phong.io.gltf` (diffuse = baseColor ·
(1 - metallic), specular = mix(0.04, baseColor, metallic), ambient = baseColor, shininess
from roughness, emission; base colour, emissive and normal textures). glTF's texture
coordinates start at the image's top left; trimesh flips them on reading (v -> 1 - v), so
a Mesh's uvs follow GL's (the image's top row at v = 1), as an OBJ's do.
"""

from __future__ import annotations

import os
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from phong.errors import InputError, PhongWarning
from phong.io.compressed import inner_extension, read_gzip
from phong.io.meshchecks import check_file
from phong.scene._checks import file_path
from phong.scene.materials import Material
from phong.scene.mesh import Mesh, float32_positions

if TYPE_CHECKING:
    from phong.scene.scene import Object

SUPPORTED_EXTENSIONS: tuple[str, ...] = (".obj", ".ply", ".stl", ".off", ".glb", ".gltf")


@dataclass(frozen=True)
class MeshPart:
    """The faces of a mesh file that share one material.

    mesh : the part's own vertices (only those its faces use) and CCW triangles
    material : the file's material for these faces, or None if it gave none
    name : object, group or material name, for messages
    """

    mesh: Mesh
    material: Material | None
    name: str


def load_mesh_file(path: str | os.PathLike) -> list[MeshPart]:
    """Read a mesh file into one part per material (OBJ) or per geometry (others).

    Parameters
    ----------
    path : a .obj (with its .mtl files), .ply, .stl, .off, .glb or .gltf file, or a
        gzip-compressed .ply.gz, .stl.gz, .off.gz or .glb.gz (`phong.io.compressed`).

    Returns
    -------
    parts : list of MeshPart, at least one, each with at least one triangle. Normals are
        kept only where the file gives them; triangles repeating a vertex are dropped.

    Raises
    ------
    InputError : unknown extension, missing or unreadable file, malformed content, face
        indices out of range, non-finite coordinates, or no faces; naming the file and,
        for OBJ/MTL, the line.
    """
    p = file_path("path", path)
    src = str(p)
    ext = p.suffix.lower()
    if ext == ".gz":
        inner_extension(p)  # before the file is opened: the name says what it holds
    elif ext not in SUPPORTED_EXTENSIONS:
        raise InputError(
            f'unsupported mesh file extension "{p.suffix}"; expected one of '
            + ", ".join(SUPPORTED_EXTENSIONS),
            source=src,
        )
    if not p.exists():
        raise InputError("file not found", source=src)
    if p.is_dir():
        raise InputError("is a directory, expected a mesh file", source=src)
    if not p.is_file():
        raise InputError("is not a regular file (a device, pipe or socket), expected a mesh "
                         "file", source=src)
    if not os.access(p, os.R_OK):
        raise InputError("cannot read file: permission denied", source=src)
    if ext == ".gz":
        return read_gzip(p, load_mesh_file)
    if ext == ".obj":
        from phong.io.obj import read_obj

        return [MeshPart(mesh, material, name) for mesh, material, name in read_obj(p)]
    tree = check_file(p, ext)
    return _load_with_trimesh(p, ext, tree)


def _load_with_trimesh(path: Path, ext: str, tree: dict | None) -> list[MeshPart]:
    import trimesh

    from phong.io.gltf import GltfMaterials

    src = str(path)
    try:
        loaded = trimesh.load(src, force=None, process=False)
    except Exception as e:  # trimesh raises many types; the user needs the file and reason
        reason = f"{type(e).__name__}: {e}" if isinstance(e, KeyError | OSError) else str(e)
        raise InputError(f"could not read as {ext[1:].upper()}: {reason}", source=src) from e
    items: list[tuple[str, Any, np.ndarray | None, str | None, str]] = []
    if isinstance(loaded, trimesh.Scene):
        for node in loaded.graph.nodes_geometry:
            transform, geometry_name = loaded.graph[node]
            geometry = loaded.geometry.get(geometry_name)
            if isinstance(geometry, trimesh.Trimesh):
                items.append((str(node), geometry, np.asarray(transform, dtype=np.float64),
                              f'node "{node}"', str(geometry_name)))
    elif isinstance(loaded, trimesh.Trimesh):
        items.append((path.stem, loaded, None, None, ""))
    if any(getattr(getattr(g, "visual", None), "kind", None) == "face" for _, g, *_ in items):
        warnings.warn(f"{src}: its face colours are not kept (a phong Mesh has per-vertex "
                      "colours only; the material's colours are drawn)", PhongWarning,
                      stacklevel=4)
    gltf = GltfMaterials(tree, path, loaded) if tree is not None else None
    parts = []
    for name, geometry, placement, where, geometry_name in items:
        colors = _file_colors(geometry, src, where)
        mesh = _part_mesh(geometry, placement, colors, merge=ext == ".stl", src=src,
                          where=where)
        if mesh is not None:
            material = gltf.material(geometry_name, geometry) if gltf else _material(geometry)
            parts.append(MeshPart(mesh, material, name))
    if not parts:
        raise InputError("no faces: expected at least one triangle", source=src)
    return parts


def _file_normals(geometry: Any) -> np.ndarray | None:
    """Vertex normals the file gave; trimesh computes them lazily, so look in its cache."""
    try:
        normals = geometry._cache.cache.get("vertex_normals")
    except AttributeError:
        return None
    if normals is None:
        return None
    normals = np.asarray(normals, dtype=np.float64)
    return normals if normals.shape == (len(geometry.vertices), 3) else None


def _file_colors(geometry: Any, src: str, where: str | None) -> np.ndarray | None:
    """(V, 3 or 4) float64 vertex colours in [0, 1] the file gave, or None; InputError for
    a value outside [0, 1]. A PLY's are read from its vertex properties as the file stores
    them (trimesh's own colours are rounded to 8 bits, and made up where a file has none)."""
    from phong.io.trimeshes import vertex_colors_of

    n = len(geometry.vertices)
    colors: np.ndarray | None = None
    ply = getattr(geometry, "metadata", {}).get("_ply_raw", {}).get("vertex")
    if isinstance(ply, dict) and "properties" in ply and "data" in ply:
        names = [k for k in ("red", "green", "blue", "alpha") if k in ply["properties"]]
        if names[:3] == ["red", "green", "blue"]:
            columns = [np.asarray(ply["data"][k]).reshape(-1) for k in names]
            if all(len(c) == n for c in columns):
                colors = np.stack([c.astype(np.float64) / (
                    np.iinfo(c.dtype).max if c.dtype.kind in "iu" else 1.0) for c in columns],
                    axis=1)
    else:
        raw = vertex_colors_of(geometry)
        if raw is not None:
            scale = np.iinfo(raw.dtype).max if raw.dtype.kind in "iu" else 1.0
            colors = raw.astype(np.float64) / scale
    if colors is None:
        return None
    ok = ((colors >= 0) & (colors <= 1)).all(axis=1)
    if not ok.all():
        i = int(np.argmin(ok))
        raise InputError(f"vertex {i} (counting from 0) has the colour {colors[i].tolist()}; "
                         "expected values in [0, 1]", source=src, where=where)
    return colors


def _part_mesh(
    geometry: Any, transform: np.ndarray | None, colors: np.ndarray | None, merge: bool,
    src: str, where: str | None
):
    positions = np.asarray(geometry.vertices, dtype=np.float64).reshape(-1, 3)
    faces = np.asarray(geometry.faces, dtype=np.int64).reshape(-1, 3)
    if len(faces) == 0:
        return None
    bad = (faces < 0) | (faces >= len(positions))
    if bad.any():
        f = int(np.argmax(bad.any(axis=1)))
        raise InputError(
            f"face {f} (counting from 0) refers to vertex {int(faces[f][bad[f]][0])}, but the "
            f"file defines {len(positions)} vertices (indices 0..{len(positions) - 1})",
            source=src,
            where=where,
        )
    normals = _file_normals(geometry)
    uvs = None
    visual = getattr(geometry, "visual", None)
    uv_source = getattr(visual, "uv", None) if getattr(visual, "kind", None) == "texture" else None
    if uv_source is not None:
        uv = np.asarray(uv_source, dtype=np.float64)
        if uv.shape == (len(positions), 2):
            uvs = uv
    if transform is not None and not np.allclose(transform, np.eye(4)):
        linear = transform[:3, :3]
        positions = positions @ linear.T + transform[:3, 3]
        if normals is not None:
            normals = normals @ np.linalg.inv(linear)  # the inverse transpose, for rows
        if np.linalg.det(linear) < 0:  # a mirror turns CCW into CW: restore the winding
            faces = faces[:, [0, 2, 1]]
    positions32, i = float32_positions(positions)
    if i is not None:
        raise InputError(
            f"vertex {i} (counting from 0) has a non-finite coordinate {positions[i].tolist()}; "
            "expected finite numbers within float32 range",
            source=src,
            where=where,
        )
    if merge and normals is None and uvs is None and colors is None:
        # STL stores each triangle's corners apart: share equal positions so that
        # computed vertex normals can be smooth across edges.
        positions32, inverse = np.unique(positions32, axis=0, return_inverse=True)
        faces = inverse.reshape(-1)[faces]
    keep = (
        (faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2]) & (faces[:, 0] != faces[:, 2])
    )
    faces = faces[keep]
    if len(faces) == 0:
        return None
    used, inverse = np.unique(faces, return_inverse=True)
    if normals is not None:
        length = np.linalg.norm(normals[used], axis=1)
        if np.isfinite(length).all() and (length > 0).all():
            normals = (normals[used] / length[:, None]).astype(np.float32)
        else:
            normals = None  # the renderer computes them
    return Mesh(
        positions=np.ascontiguousarray(positions32[used]),
        faces=inverse.reshape(-1, 3).astype(np.int32),
        normals=normals,
        uvs=None if uvs is None else np.ascontiguousarray(uvs[used], dtype=np.float32),
        colors=None if colors is None else np.ascontiguousarray(colors[used], dtype=np.float32),
    )


def _material(geometry: Any) -> Material | None:
    """A GL material from a trimesh PBR (glTF) or simple material; None if there is none."""
    from trimesh.visual.material import PBRMaterial, SimpleMaterial

    from phong.io.gltf import trimesh_material

    material = getattr(getattr(geometry, "visual", None), "material", None)
    if isinstance(material, PBRMaterial):
        return trimesh_material(geometry, Path("mesh"))
    if isinstance(material, SimpleMaterial):

        def rgb(c: Any) -> tuple[float, float, float]:
            a = np.asarray(c, dtype=np.float64).reshape(-1)[:3] / 255.0  # uint8 RGBA
            return (float(a[0]), float(a[1]), float(a[2]))

        return Material(
            ambient=rgb(material.ambient),
            diffuse=rgb(material.diffuse),
            specular=rgb(material.specular),
            shininess=float(material.glossiness or 0.0),
            name=material.name or "material",
            extra={"source": "trimesh SimpleMaterial"},
        )
    return None


def load_mesh(path: str | os.PathLike, transform: np.ndarray | None = None,
              crease_angle: float | None = None) -> list[Object]:
    """The objects of a mesh file, as a scene file's ``mesh = "path"`` makes them.

    One `Object` per material (OBJ: the faces under each ``usemtl``) or per geometry (PLY,
    STL, OFF, glTF/GLB nodes, their node transforms applied), each with the file's material
    or the default one (GL's: ambient 0.2, diffuse 0.8), named ``"<stem or node>:<part>"``.

    transform : (4, 4) world_from_object for every part (`phong.transform_matrix`), or None
    crease_angle : degrees, as `phong.Object`'s: recompute vertex normals; None keeps the
        file's normals (computed with 30 degrees where it has none)

    Raises `phong.InputError` naming the file (and, for OBJ/MTL, the line) when the file
    is missing, unreadable, malformed or has no faces.
    """
    from phong.scene.materials import DEFAULT_MATERIAL
    from phong.scene.scene import Object

    kw: dict[str, Any] = {} if transform is None else {"transform": transform}
    return [Object(part.mesh, part.material or DEFAULT_MATERIAL, None,
                   crease_angle=crease_angle, name=part.name, **kw)
            for part in load_mesh_file(path)]
