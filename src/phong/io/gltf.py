"""glTF 2.0 metallic-roughness materials as GL materials (`phong.io.meshfiles` reads the
meshes with trimesh; this module reads each primitive's material from the file's JSON,
where the factors are exact and the images say whether they are files or embedded).

Notes
-----
The rule (`gl_material`; an approximation: the two models differ), with baseColorFactor b
(default 1), metallicFactor m and roughnessFactor r (default 1 each) and emissiveFactor e
(default 0):

- diffuse = b.rgb · (1 - m): metals have no diffuse reflection;
- specular = mix(0.04, b.rgb, m) = 0.04 · (1 - m) + b.rgb · m, the metal-roughness model's
  reflectance at normal incidence F0 (glTF 2.0 specification, appendix B);
- ambient = b.rgb: under uniform light a surface returns about its diffuse albedo plus its
  F0, b·(1 - m) + b·m (the dielectric's 0.04 left out), and GL scenes set ambient with
  diffuse (GL_AMBIENT_AND_DIFFUSE);
- shininess = 2 / alpha**2 - 2 with alpha = r**2, clamped to [0, 128] (GL's range): the
  Blinn-Phong exponent whose lobe matches a microfacet lobe of width alpha at its peak
  (Walter et al. 2007, eq. 33; alpha = roughness**2 as Karis 2013); r = 0 gives 128;
- emission = e, times KHR_materials_emissive_strength's emissiveStrength;
- baseColorTexture -> texture, emissiveTexture -> emission_map, normalTexture ->
  normal_map: an image beside the file (a uri) as its path; an image inside the file (a
  GLB buffer view, a data: URI) as a `phong.texture.images.Texture` named
  "<file name>: image <i>" where that type exists, else only in `Material.extra`
  (the PIL image, under the glTF key);
- the metallicRoughness and occlusion textures are not drawn.

A primitive without a material gets phong's default material (GL's), not glTF's default
(a white metal). The factors as the file gives them, alphaMode, alphaCutoff and
doubleSided are kept in `Material.extra`.

Primitives are matched to the meshes trimesh made of them by replaying how trimesh 4-5
names them (`trimesh.exchange.gltf`: one geometry per primitive, named after its mesh and
made unique by `trimesh.util.unique_name`), each match checked by its vertex count; a mesh
that does not match takes trimesh's copy of its material instead (base colour rounded to
8 bits, every image as embedded).
"""

from __future__ import annotations

import functools
import warnings
from pathlib import Path
from typing import Any
from urllib.parse import unquote

import numpy as np

from phong.errors import InputError, PhongWarning
from phong.scene.materials import Material

# glTF texture slots: (key in the material or its pbrMetallicRoughness, Material field)
_MAPS = (("baseColorTexture", "texture"), ("emissiveTexture", "emission_map"),
         ("normalTexture", "normal_map"))
_DRAWN_MODES = (0, 1, 4, 5)  # points, lines, triangles, strips: trimesh names these


def gl_material(base: Any, metallic: float, roughness: float, emissive: Any,
                **kwargs: Any) -> Material:
    """The GL material of glTF factors by the module's rule.

    base : RGB or RGBA baseColorFactor in [0, 1]; metallic, roughness : in [0, 1];
    emissive : RGB emissiveFactor (already times its strength); kwargs : other Material
    fields (name, extra, maps).
    """
    b = np.asarray(base, dtype=np.float64).reshape(-1)[:3]
    m = float(np.clip(metallic, 0.0, 1.0))
    r = float(np.clip(roughness, 0.0, 1.0))
    alpha = r * r
    shininess = 128.0 if alpha <= 0 else float(np.clip(2.0 / alpha**2 - 2.0, 0.0, 128.0))
    e = np.asarray(emissive, dtype=np.float64).reshape(-1)[:3]

    def rgb(a: np.ndarray) -> tuple[float, float, float]:
        return (float(a[0]), float(a[1]), float(a[2]))

    return Material(ambient=rgb(b), diffuse=rgb(b * (1.0 - m)),
                    specular=rgb(0.04 * (1.0 - m) + b * m), emission=rgb(e),
                    shininess=shininess, **kwargs)


@functools.cache
def _texture_type() -> Any:
    """`phong.texture.images.Texture` where it exists and a Material's maps take it, else
    None (the embedded images are then kept in `Material.extra` only)."""
    try:
        from phong.texture.images import Texture

        Material(texture=Texture(np.ones((1, 1, 4), np.float32), name="probe"))
    except (ImportError, InputError):
        return None
    return Texture


def _array(image: Any) -> np.ndarray:
    """A PIL image's texels, (H, W), (H, W, 3) or (H, W, 4) uint8, top row first (as
    stored: glTF's colour images are sRGB-encoded, and GL 1.x filters the codes)."""
    if image.mode not in ("L", "RGB", "RGBA"):
        image = image.convert("RGBA")
    return np.asarray(image)


class GltfMaterials:
    """The materials of one glTF file's primitives, looked up by trimesh geometry name.

    tree : the file's JSON (`phong.io.meshchecks.check_file`); path : the file;
    loaded : what trimesh.load made of it (a Scene or a Trimesh).
    """

    def __init__(self, tree: dict, path: Path, loaded: Any) -> None:
        self.tree = tree
        self.path = path
        self.primitives = _primitives(tree, loaded)
        self.cache: dict[int, Material] = {}

    def material(self, geometry_name: str, geometry: Any) -> Material | None:
        """The GL material of the primitive trimesh named `geometry_name`; None where it
        has none."""
        primitive = self.primitives.get(geometry_name)
        if primitive is None:
            return trimesh_material(geometry, self.path)
        index = primitive.get("material")
        materials = self.tree.get("materials", [])
        if not isinstance(index, int) or not 0 <= index < len(materials):
            return None
        if index not in self.cache:
            trimesh_pbr = getattr(getattr(geometry, "visual", None), "material", None)
            self.cache[index] = self._convert(index, materials[index], trimesh_pbr)
        return self.cache[index]

    def _convert(self, index: int, mat: dict, trimesh_pbr: Any) -> Material:
        pbr = mat.get("pbrMetallicRoughness", {})
        base = _floats(pbr.get("baseColorFactor"), (1.0, 1.0, 1.0, 1.0))
        metallic = _floats(pbr.get("metallicFactor"), (1.0,))[0]
        roughness = _floats(pbr.get("roughnessFactor"), (1.0,))[0]
        emissive = _floats(mat.get("emissiveFactor"), (0.0, 0.0, 0.0))
        strength = mat.get("extensions", {}).get("KHR_materials_emissive_strength", {})
        emissive = emissive * _floats(strength.get("emissiveStrength"), (1.0,))[0]
        extra: dict[str, Any] = {
            "source": f"glTF materials[{index}]",
            "baseColorFactor": tuple(float(x) for x in base),
            "emissiveFactor": tuple(float(x) for x in emissive),
            "metallicFactor": float(metallic),
            "roughnessFactor": float(roughness),
        }
        for key in ("alphaMode", "alphaCutoff", "doubleSided"):
            if key in mat:
                extra[key] = mat[key]
        maps: dict[str, Any] = {}
        for key, field in _MAPS:
            info = pbr.get(key) if key == "baseColorTexture" else mat.get(key)
            if isinstance(info, dict):
                pil = getattr(trimesh_pbr, key, None)
                value = self._image(info, pil, key, extra)
                if value is not None:
                    maps[field] = value
                if key == "normalTexture" and "scale" in info:
                    extra["normalTexture.scale"] = info["scale"]
        for key in ("metallicRoughnessTexture", "occlusionTexture"):
            if key in pbr or key in mat:
                extra[key] = "not drawn"
        return gl_material(base, metallic, roughness, emissive,
                           name=mat.get("name") or f"gltf {index}", extra=extra, **maps)

    def _image(self, info: dict, pil: Any, key: str, extra: dict) -> Any:
        """A texture's image: a path for a file beside the glTF, a Texture for an embedded
        one (or None, the PIL image kept in `extra[key]`)."""
        textures, images = self.tree.get("textures", []), self.tree.get("images", [])
        t = info.get("index")
        source = textures[t].get("source") if isinstance(t, int) and 0 <= t < len(textures) \
            else None
        if not isinstance(source, int) or not 0 <= source < len(images):
            return None
        uri = images[source].get("uri")
        if isinstance(uri, str) and not uri.startswith("data:"):
            file = self.path.parent / unquote(uri)
            if not file.resolve().is_relative_to(self.path.parent.resolve()):
                warnings.warn(f"{self.path}: image {source} is outside the glTF's folder "
                              f"({uri!r}); its {key} is not drawn", PhongWarning, stacklevel=6)
                return None
            return str(file)
        return _embedded(pil, f"{self.path.name}: image {source}", key, extra)


def _embedded(pil: Any, name: str, key: str, extra: dict) -> Any:
    texture = _texture_type()
    if pil is None:
        return None
    if texture is None:
        extra[key] = pil
        return None
    return texture(_array(pil), name=name)


def _floats(value: Any, default: tuple[float, ...]) -> np.ndarray:
    """A JSON number or list as float64, `default` where it is absent or malformed."""
    try:
        a = np.asarray(default if value is None else value, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        a = np.asarray(default, dtype=np.float64)
    if a.shape != (len(default),) or not np.isfinite(a).all():
        a = np.asarray(default, dtype=np.float64)
    return a


def _primitives(tree: dict, loaded: Any) -> dict[str, dict]:
    """trimesh's geometry name -> the glTF primitive it was made of, where the vertex
    counts agree (see the module's notes)."""
    from trimesh.util import unique_name

    names: dict[str, dict] = {}
    counts: dict = {}
    meshes = tree.get("meshes", [])
    for m in meshes if isinstance(meshes, list) else []:
        primitives = m.get("primitives", []) if isinstance(m, dict) else []
        for p in primitives if isinstance(primitives, list) else []:
            name = unique_name(m.get("name", "GLTF"), names, counts=counts)
            if isinstance(p, dict) and p.get("mode", 4) in _DRAWN_MODES:
                names[name] = p
    geometry = getattr(loaded, "geometry", None)
    if not isinstance(geometry, dict):  # one Trimesh: nothing to match by name
        return {}
    accessors = tree.get("accessors", [])
    matched = {}
    for name, p in names.items():
        g = geometry.get(name)
        position = p.get("attributes", {}).get("POSITION")
        if g is None or not isinstance(position, int) or position >= len(accessors):
            continue
        if accessors[position].get("count") == len(g.vertices):
            matched[name] = p
    return matched


def trimesh_material(geometry: Any, path: Path) -> Material | None:
    """The GL material of trimesh's copy of a glTF material (its PBRMaterial), for a mesh
    not matched to its primitive; None where it has none."""
    from trimesh.visual.material import PBRMaterial

    material = getattr(getattr(geometry, "visual", None), "material", None)
    if not isinstance(material, PBRMaterial):
        return None
    base = _floats(material.baseColorFactor, (255, 255, 255, 255)) / 255.0  # kept as uint8
    metallic = _floats(material.metallicFactor, (1.0,))[0]
    roughness = _floats(material.roughnessFactor, (1.0,))[0]
    emissive = _floats(material.emissiveFactor, (0.0, 0.0, 0.0))
    extra: dict[str, Any] = {
        "source": "trimesh PBRMaterial",
        "baseColorFactor": tuple(float(x) for x in base),
        "emissiveFactor": tuple(float(x) for x in emissive),
        "metallicFactor": float(metallic),
        "roughnessFactor": float(roughness),
    }
    for key in ("alphaMode", "alphaCutoff", "doubleSided"):
        if getattr(material, key, None) is not None:
            extra[key] = getattr(material, key)
    maps = {}
    for key, field in _MAPS:
        value = _embedded(getattr(material, key, None), f"{path.name}: {key}", key, extra)
        if value is not None:
            maps[field] = value
    return gl_material(base, metallic, roughness, emissive,
                       name=material.name or "gltf", extra=extra, **maps)
