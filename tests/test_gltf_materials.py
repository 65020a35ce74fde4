"""glTF metallic-roughness materials as GL materials (`phong.io.gltf`'s rule), their
textures, COLOR_0 and the flip of glTF's texture coordinates to GL's."""

from __future__ import annotations

import base64
import json

import numpy as np
import pytest
import trimesh
from PIL import Image
from trimesh.visual.material import PBRMaterial

from phong.io.gltf import _texture_type
from phong.io.meshfiles import load_mesh_file

# glTF uvs: (0, 0) is the image's top left
POSITIONS = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float32)
GLTF_UV = np.array([[0, 1], [1, 1], [0, 0]], dtype=np.float32)


def _box_glb(tmp_path, **pbr):
    box = trimesh.creation.box()
    box.visual = trimesh.visual.TextureVisuals(uv=np.zeros((8, 2)), material=PBRMaterial(**pbr))
    box.export(tmp_path / "b.glb")
    return load_mesh_file(tmp_path / "b.glb")[0].material


def test_factors_follow_the_documented_rule(tmp_path):
    m = _box_glb(tmp_path, baseColorFactor=[255, 51, 0, 255], metallicFactor=0.25,
                 roughnessFactor=0.5, emissiveFactor=[0.1, 0.2, 0.3])
    b = np.array([1.0, 0.2, 0.0])
    np.testing.assert_allclose(m.diffuse, b * 0.75, atol=1e-6)
    np.testing.assert_allclose(m.ambient, b, atol=1e-6)
    np.testing.assert_allclose(m.specular, 0.04 * 0.75 + b * 0.25, atol=1e-6)
    assert m.shininess == pytest.approx(2 / 0.25**2 - 2)  # alpha = roughness² = 0.25: 30
    np.testing.assert_allclose(m.emission, (0.1, 0.2, 0.3), atol=1e-6)
    assert m.extra["metallicFactor"] == 0.25 and m.extra["roughnessFactor"] == 0.5


def test_defaults_are_gltf_s_a_rough_metal(tmp_path):
    m = _box_glb(tmp_path, baseColorFactor=[255, 0, 0, 255])  # metallic, roughness: 1
    assert m.diffuse == (0.0, 0.0, 0.0) and m.specular == (1.0, 0.0, 0.0)
    assert m.ambient == (1.0, 0.0, 0.0) and m.shininess == 0.0
    m = _box_glb(tmp_path, metallicFactor=0.0, roughnessFactor=0.0)
    assert m.diffuse == (1.0, 1.0, 1.0) and m.specular == pytest.approx((0.04,) * 3)
    assert m.shininess == 128.0  # a mirror: GL's largest exponent
    m = _box_glb(tmp_path, metallicFactor=0.0, roughnessFactor=0.2)
    assert m.shininess == 128.0  # 2 / 0.04² - 2 = 1248, clamped


def _gltf(tmp_path, attributes: dict, material: dict | None = None, images=None,
          textures=None) -> str:
    """A .gltf of one triangle, its buffer a data: URI; attributes: name -> (array,
    componentType, type, normalized)."""
    blob = b""
    views, accessors, attrs = [], [], {}
    for name, (a, component, kind, normalized) in attributes.items():
        data = np.ascontiguousarray(a).tobytes()
        blob += b"\0" * (-len(blob) % 4)
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
        accessor = {"bufferView": len(views) - 1, "componentType": component,
                    "count": len(a), "type": kind}
        if normalized:
            accessor["normalized"] = True
        if name == "POSITION":
            accessor["min"], accessor["max"] = a.min(0).tolist(), a.max(0).tolist()
        accessors.append(accessor)
        attrs[name] = len(accessors) - 1
        blob += data
    primitive: dict = {"attributes": attrs}
    tree: dict = {"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "scene": 0,
                  "nodes": [{"mesh": 0}], "meshes": [{"primitives": [primitive]}],
                  "accessors": accessors, "bufferViews": views,
                  "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;"
                               "base64," + base64.b64encode(blob).decode()}]}
    if material is not None:
        primitive["material"] = 0
        tree["materials"] = [material]
    if images is not None:
        tree["images"], tree["textures"] = images, textures
    path = tmp_path / "t.gltf"
    path.write_text(json.dumps(tree))
    return path


def _top_red(path, size=4):
    """An image whose top row is red and the rest blue."""
    a = np.zeros((size, size, 3), dtype=np.uint8)
    a[:, :, 2] = 255
    a[0] = (255, 0, 0)
    Image.fromarray(a).save(path)
    return a


def test_uvs_are_flipped_to_gl_and_external_images_are_paths(tmp_path):
    _top_red(tmp_path / "base.png")
    _top_red(tmp_path / "glow.png")
    material = {"pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                         "metallicFactor": 0.0},
                "emissiveTexture": {"index": 1}, "emissiveFactor": [1, 1, 1],
                "normalTexture": {"index": 0, "scale": 0.5}}
    path = _gltf(tmp_path, {"POSITION": (POSITIONS, 5126, "VEC3", False),
                            "TEXCOORD_0": (GLTF_UV, 5126, "VEC2", False)}, material,
                 images=[{"uri": "base.png"}, {"uri": "glow.png"}],
                 textures=[{"source": 0}, {"source": 1}])
    part = load_mesh_file(path)[0]
    # glTF v = 0 is the image's top row: GL's v = 1
    np.testing.assert_array_equal(part.mesh.uvs, [[0, 0], [1, 0], [0, 1]])
    m = part.material
    assert m.texture == str(tmp_path / "base.png") and m.normal_map == m.texture
    assert m.emission_map == str(tmp_path / "glow.png") and m.emission == (1.0, 1.0, 1.0)
    assert m.extra["normalTexture.scale"] == 0.5


def test_embedded_images_become_textures_or_are_kept(tmp_path):
    texels = _top_red(tmp_path / "img.png")
    box = trimesh.creation.box()
    image = Image.open(tmp_path / "img.png")
    box.visual = trimesh.visual.TextureVisuals(
        uv=np.zeros((8, 2)), material=PBRMaterial(baseColorTexture=image))
    box.export(tmp_path / "e.glb")
    m = load_mesh_file(tmp_path / "e.glb")[0].material
    if _texture_type() is None:  # Material's maps take paths only: kept, not drawn
        assert m.texture is None
        np.testing.assert_array_equal(np.asarray(m.extra["baseColorTexture"]), texels)
    else:
        assert m.texture.name == "e.glb: image 0"
        np.testing.assert_array_equal(m.texture.texels[0, :, :3], 1.0 * (texels[0] == 255))


@pytest.mark.parametrize("component, scale", [(5126, 1.0), (5121, 255), (5123, 65535)])
def test_color_0_is_read_exactly_beside_a_material(tmp_path, component, scale):
    dtype = {5126: np.float32, 5121: np.uint8, 5123: np.uint16}[component]
    rgb = np.array([[1.0, 0.1, 0.0], [0.0, 1.0, 0.5], [0.3, 0.0, 1.0]])
    stored = rgb.astype(dtype) if scale == 1.0 else np.round(rgb * scale).astype(dtype)
    path = _gltf(tmp_path, {"POSITION": (POSITIONS, 5126, "VEC3", False),
                            "COLOR_0": (stored, component, "VEC3", scale != 1.0)},
                 {"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1]}})
    part = load_mesh_file(path)[0]
    expected = stored.astype(np.float64) / scale
    np.testing.assert_array_equal(part.mesh.colors[:, :3], expected.astype(np.float32))
    # the material's base colour is the material's, not the vertices'
    assert part.material.extra["baseColorFactor"] == (0.5, 0.5, 0.5, 1.0)
    plain = _gltf(tmp_path, {"POSITION": (POSITIONS, 5126, "VEC3", False)},
                  {"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1]}})
    assert load_mesh_file(plain)[0].mesh.colors is None  # none invented from baseColor


def test_color_0_without_a_material_is_kept_to_8_bits(tmp_path):
    rgba = np.array([[1.0, 0.1, 0.0, 1.0], [0.0, 1.0, 0.5, 0.5], [0.3, 0.0, 1.0, 1.0]],
                    dtype=np.float32)
    path = _gltf(tmp_path, {"POSITION": (POSITIONS, 5126, "VEC3", False),
                            "COLOR_0": (rgba, 5126, "VEC4", False)})
    part = load_mesh_file(path)[0]
    assert part.material is None
    np.testing.assert_allclose(part.mesh.colors, rgba, atol=0.5 / 255 + 1e-7)
