"""Texture mapping in phong.render: GL's texel centres, perspective-correct coordinates,
mipmaps against aliasing, texture environments, per-sample maps, and real data (Spot)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import phong
from phong.errors import InputError, PhongWarning
from phong.scene import shapes
from phong.scene.camera import look_at
from phong.texture import Texture

ROOT = Path(__file__).resolve().parents[1]
QUAD = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], dtype=np.float32)
FACES = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int32)
UVS = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float32)
# emission 1, no lights: the primary colour is 1, so modulate shows the texel itself
SHOW = phong.Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), emission=(1, 1, 1))


def _quad_scene(texture, filt="nearest", wrap="repeat", env="modulate", uvs=UVS,
                material=SHOW):
    mat = material.replace(texture=texture, texture_filter=filt, texture_wrap=wrap,
                           texture_env=env)
    mesh = phong.Mesh(QUAD, FACES, uvs=uvs)
    cam = phong.Camera(eye=(0, 0, 5), projection="ortho", height=2.0)
    return phong.Scene(camera=cam, objects=[phong.Object(mesh, mat)],
                       light_model=phong.LightModel(ambient=(0, 0, 0)))


def test_a_2x2_texture_lands_where_gl_puts_it():
    """Texel (i, j) covers [i/2, (i+1)/2] x [j/2, (j+1)/2] of the quad, row 0 of the texture
    (the image's bottom row) at v = 0; bilinear filtering is exact at texel centres."""
    texels = np.array([[[0, 0, 255], [255, 255, 0]],  # the image's top row: v = 1
                       [[255, 0, 0], [0, 255, 0]]], dtype=np.uint8)
    n = 64
    img = phong.render(_quad_scene(Texture(texels)), n, n)
    top, bottom = img.rgb[: n // 2], img.rgb[n // 2:]
    np.testing.assert_array_equal(top[:, : n // 2], np.broadcast_to([0, 0, 1], (32, 32, 3)))
    np.testing.assert_array_equal(top[:, n // 2:], np.broadcast_to([1, 1, 0], (32, 32, 3)))
    np.testing.assert_array_equal(bottom[:, : n // 2], np.broadcast_to([1, 0, 0], (32, 32, 3)))
    np.testing.assert_array_equal(bottom[:, n // 2:], np.broadcast_to([0, 1, 0], (32, 32, 3)))
    lin = phong.render(_quad_scene(Texture(texels), "bilinear", "clamp"), n, n).rgb
    # GL's linear weights at each pixel centre (u, v): texel column 1's is clamp(2u - 1/2)
    c = (np.arange(n) + 0.5) / n
    wu = np.clip(2 * c - 0.5, 0, 1)[None, :, None]
    wv = np.clip(2 * (1 - c) - 0.5, 0, 1)[:, None, None]  # row 0 of the image is v = 1
    t00, t10, t01, t11 = (np.array(v, float) for v in ((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)))
    expected = ((1 - wu) * (1 - wv) * t00 + wu * (1 - wv) * t10 + (1 - wu) * wv * t01
                + wu * wv * t11)
    np.testing.assert_allclose(lin, expected, atol=2e-6)


@pytest.mark.parametrize("wrap, expected", [("repeat", [0, 1, 0, 1]), ("clamp", [0, 1, 1, 1]),
                                            ("mirror", [0, 1, 1, 0])])
def test_wrap_modes(wrap, expected):
    """A 2x1 texture (black, white) over u in [0, 2]: four texel widths."""
    texels = np.array([[[0, 0, 0], [255, 255, 255]]], dtype=np.uint8)
    uvs = UVS * np.array([2, 1], np.float32)
    img = phong.render(_quad_scene(Texture(texels), "nearest", wrap, uvs=uvs), 64, 64)
    np.testing.assert_array_equal(img.rgb[32, 8::16, 0], expected)


def test_coordinates_are_perspective_correct():
    """A horizontal ramp (texel i holds (i + 1/2) / 256, so bilinear filtering returns u) on
    a quad seen at a slant: each pixel shows the u of the point its ray meets."""
    ramp = ((np.arange(256) + 0.5) / 256).astype(np.float32)
    tex = Texture(np.tile(ramp, (4, 1)))
    n = 64
    cam = phong.Camera(eye=(0.0, -2.5, 1.2), target=(0, 0.3, 0), up=(0, 0, 1), fov_y=60)
    scene = _quad_scene(tex, "bilinear", "clamp").replace(camera=cam)
    img = phong.render(scene, n, n, passes=["object_id"])
    m = look_at(cam.eye, cam.target, cam.up)
    c = ((np.arange(n) + 0.5) / n * 2 - 1) * np.tan(np.radians(30))
    d = -m[2, :3] + c[None, :, None] * m[0, :3] - c[:, None, None] * m[1, :3]
    hit = np.asarray(cam.eye) + (-cam.eye[2] / d[..., 2])[..., None] * d
    u = (hit[..., 0] + 1) / 2
    inner = (img.object_id == 0) & (u > 0.01) & (u < 0.99)
    assert inner.sum() > 600
    np.testing.assert_allclose(img.rgb[inner, 0], u[inner], atol=1e-3)


def test_mipmapping_removes_aliasing_on_a_receding_checkerboard(tmp_path):
    """A checkerboard plane to the horizon: its far half flickers between black and white
    under nearest filtering; trilinear mipmapping averages it towards grey."""
    n = 256
    board = ((np.indices((n, n)) // 16).sum(0) % 2 * 255).astype(np.uint8)
    Image.fromarray(board).save(tmp_path / "checker.png")
    plane = shapes.plane(size=(8, 80))
    mesh = phong.Mesh(plane.positions, plane.faces, normals=plane.normals,
                      uvs=plane.uvs * np.array([4, 40], np.float32))
    cam = phong.Camera(eye=(0, 1, 40), target=(0, 0.6, 0), fov_y=40)
    variances = {}
    for filt in ("nearest", "bilinear", "trilinear"):
        mat = SHOW.replace(texture=str(tmp_path / "checker.png"), texture_filter=filt)
        scene = phong.Scene(camera=cam, objects=[phong.Object(mesh, mat)],
                            light_model=phong.LightModel(ambient=(0, 0, 0)))
        img = phong.render(scene, 320, 240, passes=["object_id"])
        covered = img.object_id == 0
        rows = np.flatnonzero(covered.any(axis=1))
        far = covered.copy()
        far[rows[0] + (rows[-1] - rows[0]) // 2:] = False  # the upper (far) half of the plane
        variances[filt] = float(img.rgb[far, 0].var())
    assert variances["nearest"] > 0.15  # aliased: black and white
    assert variances["trilinear"] < 0.25 * variances["nearest"]
    assert variances["trilinear"] < variances["bilinear"]


@pytest.mark.parametrize("env", ["modulate", "decal", "replace"])
def test_texture_environments(env):
    """GL's table 3.22 for RGBA textures, with the lit colour Cf = 0.5 grey (alpha 1)."""
    rgba = np.array([[[200, 100, 50, 128]]], dtype=np.uint8)
    t = rgba[0, 0] / 255.0
    mat = phong.Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), emission=(0.5, 0.5, 0.5))
    img = phong.render(_quad_scene(Texture(rgba), env=env, material=mat), 8, 8)
    cf = np.array([0.5, 0.5, 0.5])
    expected = {"modulate": cf * t[:3], "decal": cf * (1 - t[3]) + t[:3] * t[3],
                "replace": t[:3]}[env]
    np.testing.assert_allclose(img.rgb[4, 4], expected, atol=1e-6)


def test_separate_specular_is_added_after_texturing():
    """GL_SEPARATE_SPECULAR_COLOR: the highlight is not modulated by a black texture."""
    black = Texture(np.zeros((2, 2, 3), np.uint8))
    mat = phong.Material(diffuse=(1, 1, 1), specular=(1, 1, 1), shininess=1)
    light = phong.Light(type="directional", direction=(0, 0, 1))
    scene = _quad_scene(black, material=mat).replace(lights=[light])
    together = phong.render(scene, 8, 8, shading="phong").rgb[4, 4]
    apart = phong.render(scene.replace(light_model=phong.LightModel(
        ambient=(0, 0, 0), separate_specular=True)), 8, 8, shading="phong").rgb[4, 4]
    np.testing.assert_allclose(together, 0.0, atol=1e-6)
    np.testing.assert_allclose(apart, 1.0, atol=1e-5)  # (n·h)^1 = 1 at the centre


def test_specular_and_emission_maps_act_per_sample_under_phong_shading():
    half = np.zeros((2, 2, 3), np.uint8)
    half[:, 1] = 255  # the right half of the quad (u > 1/2) white, the left black
    mat = phong.Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), specular=(1, 1, 1),
                         shininess=1, emission=(0.25, 0.25, 0.25))
    mat = mat.replace(specular_map=Texture(half), emission_map=Texture(half),
                      texture_filter="nearest")
    light = phong.Light(type="directional", direction=(0, 0, 1))
    scene = _quad_scene(None, material=mat).replace(lights=[light])
    img = phong.render(scene, 16, 16, shading="phong").rgb
    np.testing.assert_allclose(img[8, 2], 0.0, atol=1e-6)
    np.testing.assert_allclose(img[8, 13], 1.25, atol=1e-5)
    with pytest.warns(PhongWarning, match="under Phong shading only"):
        g = phong.render(scene, 16, 16, shading="gouraud").rgb
    np.testing.assert_allclose(g[8, 2], 1.25, atol=1e-5)  # left out: the material's values


def test_spot_the_cow_is_textured_from_its_gltf():
    """The example's Spot (a GLB with its embedded 1024² texture): the render shows the
    texture's black patches and white hide where the mesh's UVs put them."""
    scene = phong.load_scene(ROOT / "examples" / "spot_cow.toml")
    (spot,) = [o for o in scene.objects if o.mesh.uvs is not None and o.material.texture]
    assert spot.mesh.faces.shape == (5856, 3)
    img = phong.render(scene, 200, 150, samples=1, passes=["object_id"])
    plain = phong.render(scene.replace(objects=[scene.objects[0], spot.replace(
        material=spot.material.replace(texture=None))]), 200, 150, samples=1)
    cow = (img.object_id == 1) & (plain.rgb[..., 0] > 0.2)
    texel = img.rgb[cow, 0] / plain.rgb[cow, 0]  # modulate: the lit colour times the texel
    assert (texel < 0.35).mean() > 0.05  # the dark patches (texels of 0.25)
    assert (texel > 0.7).mean() > 0.3  # white hide


def test_a_missing_or_broken_texture_is_one_clear_error(tmp_path):
    scene = _quad_scene(str(tmp_path / "nowhere.png"))
    with pytest.raises(InputError, match="nowhere.png"):
        phong.render(scene, 8, 8)
    (tmp_path / "bad.png").write_bytes(b"not a png")
    with pytest.raises(InputError, match="bad.png"):
        phong.render(_quad_scene(str(tmp_path / "bad.png")), 8, 8)


def test_an_object_with_a_texture_and_no_uvs_says_so():
    scene = _quad_scene(Texture(np.full((2, 2, 3), 255, np.uint8)))
    bare = scene.objects[0].replace(mesh=phong.Mesh(QUAD, FACES))
    with pytest.warns(PhongWarning, match="no texture coordinates"):
        phong.render(scene.replace(objects=[bare]), 8, 8)


def _encode(n) -> np.ndarray:
    n = np.asarray(n, float) / np.linalg.norm(n)
    return np.round((n * 0.5 + 0.5) * 255).astype(np.uint8)


def test_a_normal_mapped_plane_is_shaded_by_the_map():
    """Left half of the map tilts the normal towards +x (tangent), right half towards -x:
    a light from +x lights only the left half, by n·L = sin 45° (kd = 1)."""
    texels = np.zeros((2, 2, 3), np.uint8)
    texels[:, 0] = _encode((1, 0, 1))
    texels[:, 1] = _encode((-1, 0, 1))
    mat = phong.Material(ambient=(0, 0, 0), diffuse=(1, 1, 1), normal_map=Texture(texels),
                         texture_filter="nearest")
    light = phong.Light(type="directional", direction=(1, 0, 0))
    scene = _quad_scene(None, material=mat).replace(lights=[light])
    img = phong.render(scene, 32, 32, shading="phong").rgb[..., 0]
    np.testing.assert_allclose(img[16, :16], np.sqrt(0.5), atol=4e-3)  # 8-bit texels
    np.testing.assert_allclose(img[16, 16:], 0.0, atol=1e-6)
    plain = phong.render(scene.replace(objects=[scene.objects[0].replace(
        material=mat.replace(normal_map=None))]), 32, 32, shading="phong").rgb
    np.testing.assert_allclose(plain, 0.0, atol=1e-6)  # n·L = 0 without the map
    # mirrored UVs (u decreasing along x): the tangent follows u, so the left half (u > 1/2,
    # the texel tilted towards -T = +x) is lit again: the same world-space normals
    mirrored = scene.objects[0].replace(mesh=phong.Mesh(QUAD, FACES, uvs=UVS * [-1, 1] + [1, 0]))
    flip = phong.render(scene.replace(objects=[mirrored]), 32, 32, shading="phong").rgb[..., 0]
    np.testing.assert_allclose(flip, img, atol=1e-6)


def test_a_bump_map_tilts_the_normal_down_its_slope():
    """A height ramp rising along u tilts the normal towards -x: a light from -x lights it."""
    ramp = np.tile(np.linspace(0, 255, 64).astype(np.uint8), (64, 1))
    mat = phong.Material(ambient=(0, 0, 0), diffuse=(1, 1, 1), bump_map=Texture(ramp),
                         bump_scale=20.0, texture_filter="bilinear", texture_wrap="clamp")
    left = phong.Light(type="directional", direction=(-1, 0, 1))
    right = phong.Light(type="directional", direction=(1, 0, 1))
    scene = _quad_scene(None, material=mat)
    a = phong.render(scene.replace(lights=[left]), 32, 32, shading="phong").rgb[16, 8:24, 0]
    b = phong.render(scene.replace(lights=[right]), 32, 32, shading="phong").rgb[16, 8:24, 0]
    flat = np.sqrt(0.5)  # n·L of the unbumped plane
    assert (a > flat + 0.05).all() and (b < flat - 0.05).all()


def test_srgb_output_decodes_8_bit_textures_and_linear_keeps_them(tmp_path):
    """GL uses texels as stored; an sRGB-encoded output asks for linear texels first."""
    from phong.texture import srgb_to_linear

    grey = np.full((2, 2, 3), 128, np.uint8)
    Image.fromarray(grey).save(tmp_path / "grey.png")
    for texture in (str(tmp_path / "grey.png"), Texture(grey)):
        scene = _quad_scene(texture)
        kept = phong.render(scene, 8, 8).rgb[4, 4]
        decoded = phong.render(scene, 8, 8, srgb=True).rgb[4, 4]
        np.testing.assert_allclose(kept, 128 / 255, atol=1e-6)
        np.testing.assert_allclose(decoded, srgb_to_linear(128 / 255), atol=1e-6)
        on = scene.replace(settings=phong.RenderSettings(srgb=True))
        np.testing.assert_allclose(phong.render(on, 8, 8).rgb[4, 4], decoded, atol=0)


@pytest.mark.parametrize("wrap", ["repeat", "clamp", "mirror"])
def test_huge_texture_coordinates_sample_inside_the_texture(wrap):
    """UVs up to float32's limit (their texel index beyond int64) give finite texels of the
    texture, under every filter and map, never a read outside it."""
    rng = np.random.default_rng(0)
    tex = Texture(rng.integers(0, 255, (16, 16, 4)).astype(np.uint8))
    light = phong.Light(type="directional", direction=(0, 0, 1))
    for big in (1e30, -3e38, 5e6):
        uvs = np.array([[0, 0], [big, 0], [big, big], [0, big]], np.float32)
        for filt in ("nearest", "bilinear", "trilinear"):
            mat = phong.Material(texture=tex, texture_filter=filt, texture_wrap=wrap,
                                 specular_map=tex, normal_map=tex, alpha_map=tex)
            scene = _quad_scene(tex, uvs=uvs, material=mat).replace(lights=[light])
            for shading in ("phong", "gouraud"):
                rgb = phong.render(scene, 16, 16, shading=shading).rgb
                assert np.isfinite(rgb).all() and rgb.min() >= 0 and rgb.max() <= 2.5
