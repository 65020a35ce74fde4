"""A frame's material maps: the images each material names, loaded once and packed for the
fragment stage (`phong._kernels.surface_maps`).

Which maps act where: the diffuse map (`Material.texture`) under every shading model, by
the material's texture environment after lighting (GL's order); the alpha map (map_d) in
the rasterizer, under every model: a sample whose value is below 1/2 is not drawn (and
casts no shadow); the specular, shininess and
emission maps and the normal and bump maps under Phong shading, per sample, before the
equation (Gouraud, flat and constant shading light before any texel is known: there they
are left out, with a warning). A bump map whose image is not grey (its channels differ) is
read as a tangent-space normal map, as exporters (Blender) write normal maps as map_Bump.
"""

from __future__ import annotations

import math
import warnings
import weakref

import numpy as np

from phong._kernels.surface_maps import (
    ENV_DECAL,
    ENV_MODULATE,
    ENV_REPLACE,
    MAP_ALPHA,
    MAP_BUMP,
    MAP_DIFFUSE,
    MAP_KINDS,
    MAP_NORMAL,
    SurfaceMaps,
)
from phong.errors import PhongWarning
from phong.raster.vertex import FrameGeometry
from phong.scene.materials import MAP_KEYS
from phong.scene.mesh import mesh_with_normals
from phong.scene.scene import Scene
from phong.scene.tangents import mesh_tangents
from phong.texture.atlas import Sampler, pack_textures
from phong.texture.images import Texture

ENVS = {"modulate": ENV_MODULATE, "decal": ENV_DECAL, "replace": ENV_REPLACE}
PER_SAMPLE_ONLY = ("specular_map", "shininess_map", "emission_map", "normal_map", "bump_map")


def _texture(value, srgb: bool) -> Texture:
    """The Texture of a map's path (loaded once per file and srgb) or Texture (decoded from
    sRGB into a copy kept beside it, when srgb)."""
    if not isinstance(value, Texture):
        return Texture.load(value, srgb=srgb)
    if not srgb:
        return value
    if value not in _DECODED:
        _DECODED[value] = Texture.from_srgb(value.texels, value.name)
    return _DECODED[value]


_DECODED: weakref.WeakKeyDictionary[Texture, Texture] = weakref.WeakKeyDictionary()


def _warn(scene: Scene, geo: FrameGeometry, shading: str, drawn_rows: set[int]) -> None:
    used = {key for m in geo.materials for key in MAP_KEYS if getattr(m, key) is not None}
    per_sample = sorted(used & set(PER_SAMPLE_ONLY))
    if per_sample and shading != "phong":
        warnings.warn(f"{', '.join(per_sample)} act per sample, under Phong shading only; "
                      f"{shading} shading leaves them out", PhongWarning, stacklevel=4)
    bare = [o.name for i, o in enumerate(scene.objects)
            if o.mesh.uvs is None and set(geo.obj_mat[i].tolist()) & drawn_rows]
    if bare:
        warnings.warn(f"object{'s' if len(bare) > 1 else ''} {', '.join(map(repr, bare[:5]))} "
                      "have textures but no texture coordinates (uvs): they take the texel at "
                      "(0, 0) everywhere, as GL does", PhongWarning, stacklevel=4)


def surface_maps(scene: Scene, geo: FrameGeometry, shading: str, samples: int,
                 view_from_world: np.ndarray, srgb: bool = False) -> SurfaceMaps | None:
    """The frame's `SurfaceMaps`, None when no material has a map it draws.

    samples : samples per pixel along an axis (the level of detail is per pixel)
    srgb : decode 8-bit images from sRGB to linear (when the output is sRGB-encoded)
    """
    rows = len(geo.materials)
    mat_maps = np.full((max(rows, 1), MAP_KINDS), -1, dtype=np.int32)
    mat_env = np.zeros(max(rows, 1), dtype=np.int32)
    mat_alpha = np.zeros(max(rows, 1), dtype=np.int32)
    entries: list[tuple[Texture, Sampler]] = []
    index: dict[tuple, int] = {}
    kinds = [MAP_DIFFUSE, MAP_ALPHA] + ([MAP_KEYS.index(k) for k in PER_SAMPLE_ONLY]
                             if shading == "phong" else [])  # normal maps before bump maps
    drawn_rows: set[int] = set()
    for row, mat in enumerate(geo.materials):
        mat_env[row] = ENVS[mat.texture_env]
        sampler = Sampler.for_material(mat.texture_filter, mat.texture_wrap)
        for kind in kinds:
            value = getattr(mat, MAP_KEYS[kind])
            if value is None:
                continue
            data = kind in (MAP_KEYS.index("shininess_map"), MAP_ALPHA, MAP_NORMAL, MAP_BUMP)
            tex = _texture(value, srgb and not data)  # values, not colours: never decoded
            key = (id(tex), sampler)
            if key not in index:
                index[key] = len(entries)
                entries.append((tex, sampler))
            if kind == MAP_ALPHA and float(tex.texels[..., 3].min()) < 1.0:
                mat_alpha[row] = 3  # an image with alpha cuts by its alpha, else its grey
            if kind == MAP_BUMP and _coloured(tex):
                kind = MAP_NORMAL if mat_maps[row, MAP_NORMAL] < 0 else MAP_BUMP
            mat_maps[row, kind] = index[key]
            drawn_rows.add(row)
    _warn(scene, geo, shading, drawn_rows)
    if not entries:
        return None
    atlas = pack_textures(entries)
    bumpy = (mat_maps[:, MAP_NORMAL] >= 0) | (mat_maps[:, MAP_BUMP] >= 0)
    tangents = (_view_tangents(scene, geo, view_from_world, bumpy) if bumpy.any()
                else np.zeros((0, 4), dtype=np.float32))
    bump = np.array([m.bump_scale for m in geo.materials] or [1.0], dtype=np.float32)
    return SurfaceMaps(geo.faces, _uvs(geo), geo.face_obj, geo.obj_mat, mat_maps, mat_env,
                       np.array([math.log2(samples)], dtype=np.float32), *atlas,
                       tangents=tangents, mat_bump=bump,
                       mat_alpha=mat_alpha if (mat_maps[:, MAP_ALPHA] >= 0).any()
                       else np.zeros(0, dtype=np.int32))


def _coloured(tex: Texture) -> bool:
    """Whether an image's colour channels differ somewhere (a normal map, not a height)."""
    rgb = tex.texels[..., :3]
    return bool(np.abs(rgb - rgb[..., :1]).max() > 1.0 / 255.0)


def _view_tangents(scene: Scene, geo: FrameGeometry, view_from_world: np.ndarray,
                   bumpy: np.ndarray) -> np.ndarray:
    """(V, 4) float32 view-space tangents and handedness of the objects whose materials have
    a normal or bump map (zeros elsewhere): T moves with the object (view_from_object), w
    flips where that mirrors (B = w·(N × T) must stay M·B)."""
    out = np.zeros((geo.vertices.view_pos.shape[0], 4), dtype=np.float32)
    base = 0
    for i, obj in enumerate(scene.objects):
        mesh = mesh_with_normals(obj.mesh, obj.crease_angle)
        n = mesh.positions.shape[0]
        if mesh.uvs is not None and bumpy[geo.obj_mat[i]].any():
            frames = mesh_tangents(mesh)
            m = (np.asarray(view_from_world) @ obj.transform)[:3, :3]
            out[base:base + n, :3] = frames[:, :3] @ m.T
            out[base:base + n, 3] = frames[:, 3] * np.sign(np.linalg.det(m) or 1.0)
        base += n
    return out


def _uvs(geo: FrameGeometry) -> np.ndarray:
    if geo.uvs.shape[0] == geo.vertices.view_pos.shape[0]:
        return geo.uvs
    return np.zeros((geo.vertices.view_pos.shape[0], 2), dtype=np.float32)
