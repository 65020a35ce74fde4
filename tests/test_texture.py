"""Textures: loading, mip pyramids, GL's sampling against a twin written from the spec, and
environment maps."""

from __future__ import annotations

import math

import numpy as np
import pytest
from PIL import Image
from reference import texture as ref

from phong._kernels.texture import (
    sample_texture_many,
    sphere_map_coords,
    texture_lod,
)
from phong.errors import InputError
from phong.texture import (
    Environment,
    Sampler,
    Texture,
    mip_levels,
    pack_textures,
    srgb_to_linear,
)
from phong.texture.atlas import FILTERS, WRAPS

MAG = ("nearest", "linear")


def sample(texture, sampler, uv, lod):
    data = pack_textures([texture, (texture, sampler)])  # entry 1: levels shared with entry 0
    return sample_texture_many(data, 1, np.ascontiguousarray(uv, np.float64),
                               np.ascontiguousarray(lod, np.float64))


def twin(texture, sampler, uv, lod):
    return np.array([ref.sample(texture.levels, sampler.min_filter, sampler.mag_filter,
                                sampler.wrap_s, sampler.wrap_t, u, v, lam)
                     for (u, v), lam in zip(uv, lod, strict=True)])


@pytest.fixture(scope="module")
def random_texture():
    rng = np.random.default_rng(7)
    return Texture(rng.random((13, 22, 4)), "random 22x13")


# kernels against the twin --------------------------------------------------------------

@pytest.mark.nojit
@pytest.mark.parametrize("min_filter", list(FILTERS))
@pytest.mark.parametrize("wrap", list(WRAPS))
def test_sampling_matches_the_spec_twin(random_texture, min_filter, wrap):
    rng = np.random.default_rng(hash((min_filter, wrap)) % 2**32)
    n = 300
    uv = rng.uniform(-2.5, 3.5, (n, 2))
    lod = rng.uniform(-2.0, 6.0, n)  # magnified, minified and past the last level (4)
    for mag in MAG:
        other = "clamp_to_edge" if wrap == "repeat" else "repeat"  # s and t apart
        sampler = Sampler(min_filter, mag, wrap, other)
        np.testing.assert_allclose(sample(random_texture, sampler, uv, lod),
                                   twin(random_texture, sampler, uv, lod), atol=1e-6)


@pytest.mark.nojit
@pytest.mark.parametrize("min_filter", ["linear_mipmap_linear", "nearest_mipmap_nearest"])
def test_8_bit_levels_are_kept_as_bytes_and_sample_as_their_floats(min_filter):
    """An 8-bit image's level 0 is stored as bytes (a quarter of the memory); its box-filtered
    levels, not whole 255ths, as floats; GL's byte uploads (every level 8-bit) all as bytes.
    Either way the samples are the float twin's."""
    rng = np.random.default_rng(11)
    image = Texture(rng.integers(0, 256, (37, 20, 4), dtype=np.uint8), "bytes 20x37")
    data = pack_textures([image])
    assert data.level_u8[0] == 1 and not data.level_u8[1:].any()
    assert data.texels8.shape == (20 * 37, 4) and data.texels8.dtype == np.uint8
    levels = [np.rint(lv * 255) / 255 for lv in mip_levels(image.texels)]
    gl_like = Texture.from_levels([lv.astype(np.float32) for lv in levels], "gl levels")
    assert pack_textures([gl_like]).level_u8.all() and pack_textures([gl_like]).texels.size == 0
    n = 400
    uv = rng.uniform(-1.5, 2.5, (n, 2))
    lod = rng.uniform(-1.0, 6.0, n)
    for t in (image, gl_like):
        sampler = Sampler(min_filter, "linear", "repeat", "mirrored_repeat")
        np.testing.assert_allclose(sample(t, sampler, uv, lod), twin(t, sampler, uv, lod),
                                   atol=1e-6)


@pytest.mark.nojit
@pytest.mark.parametrize("wrap", ["clamp_to_border", "clamp"])
@pytest.mark.parametrize("min_filter", ["nearest", "linear", "linear_mipmap_linear"])
def test_border_modes_blend_the_border_colour_as_the_spec_twin(random_texture, wrap,
                                                              min_filter):
    """GL_CLAMP_TO_BORDER and GL 1.x's GL_CLAMP read TEXTURE_BORDER_COLOR outside the
    image (GL 2.1 §3.8.8), on 8-bit and float levels, against the spec twin."""
    rng = np.random.default_rng(5)
    border = (0.2, 0.9, 0.4, 0.6)
    uv = np.concatenate([rng.uniform(-0.6, 1.6, (300, 2)),
                         [[0.0, 0.0], [1.0, 1.0], [1.0, 0.5], [-0.01, 1.01]]])
    lod = rng.uniform(-2.0, 5.0, uv.shape[0])
    bytes_texture = Texture(rng.integers(0, 256, (9, 14, 4), dtype=np.uint8), "bytes 14x9")
    for t in (random_texture, bytes_texture):
        for mag in MAG:
            sampler = Sampler(min_filter, mag, wrap, "repeat" if mag == "linear" else wrap,
                              border=border)
            got = sample(t, sampler, uv, lod)
            want = np.array([ref.sample(t.levels, min_filter, mag, sampler.wrap_s,
                                        sampler.wrap_t, u, v, lam, border)
                             for (u, v), lam in zip(uv, lod, strict=True)])
            np.testing.assert_allclose(got, want, atol=1e-6)
    with pytest.raises(InputError, match="border"):
        Sampler(border=(0.0, 0.0, 2.0, 1.0))
    with pytest.raises(InputError, match="border"):
        Sampler(border=(0.0, 0.0))


@pytest.mark.nojit
@pytest.mark.parametrize("min_filter", ["nearest_mipmap_nearest", "nearest_mipmap_linear"])
def test_magnification_extends_to_half_with_linear_mag_and_nearest_mipmaps(min_filter):
    """GL 2.1 §3.8.9: c = 1/2, so lambda = 0.4 magnifies (bilinear on level 0)."""
    t = Texture(np.random.default_rng(1).random((8, 8, 4)))
    uv = np.random.default_rng(2).random((50, 2))
    got = sample(t, Sampler(min_filter, "linear"), uv, np.full(50, 0.4))
    level0 = sample(t, Sampler("linear", "linear"), uv, np.zeros(50))
    np.testing.assert_allclose(got, level0, atol=1e-7)


@pytest.mark.nojit
def test_texel_centres_of_a_2x2_texture_give_its_texels():
    image = np.array([[[255, 0, 0, 255], [0, 255, 0, 255]],      # top row: v = 3/4
                      [[0, 0, 255, 255], [255, 255, 255, 0]]], np.uint8)
    t = Texture(image)
    uv = np.array([[0.25, 0.75], [0.75, 0.75], [0.25, 0.25], [0.75, 0.25]])
    expected = image.reshape(4, 4) / 255.0
    for f in ("nearest", "linear"):
        for wrap in WRAPS:
            got = sample(t, Sampler(f, f, wrap, wrap), uv, np.zeros(4))
            np.testing.assert_array_equal(got, expected.astype(np.float32))


@pytest.mark.nojit
def test_nearest_at_texel_edges_follows_floor():
    """GL: i = floor(u·w): an edge belongs to the texel right of (above) it."""
    image = np.arange(4, dtype=np.uint8)[None, :].repeat(1, 0) * 60  # one row, 4 texels
    t = Texture(image)
    s = np.array([0.0, 0.25, 0.5, 0.75, 0.25 - 1e-7, 1.0, -0.25])
    uv = np.stack([s, np.full_like(s, 0.5)], axis=1)
    got = sample(t, Sampler("nearest", "nearest"), uv, np.zeros(len(s)))[:, 0] * 255 / 60
    np.testing.assert_allclose(got, [0, 1, 2, 3, 0, 0, 3], atol=1e-5)  # repeat: 1.0 -> 0
    clamp = sample(t, Sampler("nearest", "nearest", "clamp_to_edge"), uv, np.zeros(len(s)))
    np.testing.assert_allclose(clamp[:, 0] * 255 / 60, [0, 1, 2, 3, 0, 3, 0], atol=1e-5)


@pytest.mark.nojit
def test_texture_lod_is_log2_of_the_longer_footprint():
    assert texture_lod(1 / 64, 0.0, 0.0, 1 / 64, 64, 64) == pytest.approx(0.0, abs=1e-6)
    assert texture_lod(4 / 64, 0.0, 0.0, 1 / 64, 64, 64) == pytest.approx(2.0, abs=1e-6)
    assert texture_lod(3 / 128, 4 / 64, 0.0, 0.0, 128, 64) == pytest.approx(
        ref.lod(3 / 128, 4 / 64, 0, 0, 128, 64), abs=1e-6)
    assert texture_lod(0.0, 0.0, 0.0, 0.0, 64, 64) <= -1000.0


def test_a_nan_coordinate_reads_inside_the_texture(random_texture):
    uv = np.array([[np.nan, 0.5], [np.inf, -np.inf], [1e300, 0.3]])
    for f in FILTERS:
        got = sample(random_texture, Sampler(f, "linear", "mirrored_repeat"), uv,
                     np.array([np.nan, 2.0, np.inf]))
        assert np.all(np.isfinite(got))


# mip pyramid -----------------------------------------------------------------------------

def test_mip_pyramid_keeps_the_mean_on_odd_sizes():
    rng = np.random.default_rng(3)
    for shape in [(3, 5), (8, 8), (7, 1), (1, 9), (6, 10)]:
        image = rng.random(shape + (4,))
        levels = mip_levels(image)
        sizes = [lv.shape[:2] for lv in levels]
        h, w = shape
        expected = [(max(h >> k, 1), max(w >> k, 1)) for k in range(len(sizes))]
        assert sizes == expected and sizes[-1] == (1, 1)
        for lv in levels:
            np.testing.assert_allclose(lv.mean(axis=(0, 1)), image.mean(axis=(0, 1)), atol=1e-6)


def test_mip_level_of_a_3x5_image_is_the_covered_texels_average():
    image = np.arange(15, dtype=np.float64).reshape(3, 5, 1) / 14.0
    level1 = mip_levels(image)[1][..., 0]  # 1x2: rows [0, 3), columns [0, 2.5) and [2.5, 5)
    w = np.array([1, 1, 0.5, 0, 0]) / 2.5
    np.testing.assert_allclose(level1[0], [image[..., 0].mean(0) @ w,
                                           image[..., 0].mean(0) @ w[::-1]], atol=1e-6)


def test_even_levels_are_2x2_boxes_of_a_known_image():
    image = np.zeros((4, 4, 4))
    image[:2, :2] = 1.0  # top-left quarter white
    levels = Texture(image).levels
    np.testing.assert_array_equal(levels[1][..., 0], [[1, 0], [0, 0]])
    np.testing.assert_allclose(levels[2][..., 0], [[0.25]])
    assert not levels[1].flags.writeable


def test_given_levels_are_used_and_checked():
    t = Texture.from_levels([np.zeros((4, 4)), np.ones((2, 2))])
    assert len(t.levels) == 2 and t.levels[1][0, 0, 0] == 1.0
    got = sample(t, Sampler("nearest_mipmap_nearest", "nearest"), np.array([[0.5, 0.5]]),
                 np.array([5.0]))
    assert got[0, 0] == 1.0  # lambda past the chain: its last level
    with pytest.raises(InputError, match="level 1 is 3x3; expected 2x2"):
        Texture.from_levels([np.zeros((4, 4)), np.ones((3, 3))], "t")


# images ------------------------------------------------------------------------------------

def test_srgb_decode_is_the_exact_eotf():
    assert srgb_to_linear(np.array(0.5)) == pytest.approx(0.21404114048223255, abs=1e-12)
    assert srgb_to_linear(np.array(0.04045)) == pytest.approx(0.04045 / 12.92)
    image = np.array([[[128, 128, 128, 128], [0, 255, 10, 255]]], np.uint8)
    t = Texture.from_srgb(image)
    np.testing.assert_allclose(t.texels[0, 0], [0.21586050] * 3 + [128 / 255], atol=1e-6)
    np.testing.assert_allclose(t.texels[0, 1], [0, 1, 10 / 255 / 12.92, 1], atol=1e-7)


@pytest.mark.parametrize("ext", ["png", "jpg", "tga", "bmp"])
def test_loads_each_format_as_rgba_top_row_at_v1(tmp_path, ext):
    image = np.zeros((4, 6, 3), np.uint8)
    image[:2] = (250, 10, 10)  # top half red, bottom half blue
    image[2:] = (10, 10, 250)
    path = tmp_path / f"image.{ext}"
    Image.fromarray(image).save(path)
    t = Texture.load(path)
    assert t.texels.shape == (4, 6, 4) and t.texels.dtype == np.float32
    assert np.all(t.texels[..., 3] == 1.0)
    top = sample(t, Sampler("nearest", "nearest"), np.array([[0.5, 0.9], [0.5, 0.1]]),
                 np.zeros(2))
    tol = 0.1 if ext == "jpg" else 1e-6
    np.testing.assert_allclose(top[0, :3], np.array([250, 10, 10]) / 255, atol=tol)
    np.testing.assert_allclose(top[1, :3], np.array([10, 10, 250]) / 255, atol=tol)


@pytest.mark.parametrize("mode", ["L", "LA", "P", "RGBA", "1"])
def test_any_mode_becomes_rgba(tmp_path, mode):
    rgba = np.random.default_rng(4).integers(0, 256, (5, 3, 4), dtype=np.uint8)
    im = Image.fromarray(rgba).convert(mode)
    path = tmp_path / f"{mode}.png"
    im.save(path)
    expected = np.asarray(im.convert("RGBA"), np.float32) / 255
    np.testing.assert_allclose(Texture.load(path).texels, expected, atol=1e-6)


def test_16_bit_grey_pngs_keep_every_bit(tmp_path):
    """Pillow reads 16-bit grey PNGs at full depth (colour ones it reads at 8 bits)."""
    samples = np.random.default_rng(1).integers(0, 65536, (9, 7), dtype=np.uint16)
    path = tmp_path / "deep.png"
    Image.fromarray(samples).save(path)
    t = Texture.load(path)
    np.testing.assert_allclose(t.texels[..., 0], samples / 65535, atol=1e-7)
    np.testing.assert_allclose(t.texels[..., 3], 1.0)


def test_the_cache_shares_one_texture_per_file(tmp_path):
    path = tmp_path / "a.png"
    Image.fromarray(np.zeros((2, 2, 3), np.uint8)).save(path)
    first = Texture.load(path)
    assert Texture.load(str(path)) is first
    assert Texture.load(tmp_path / "." / "a.png") is first
    assert Texture.load(path, srgb=True) is not first
    assert not first.texels.flags.writeable


def _message(call) -> str:
    with pytest.raises(InputError) as info:
        call()
    e = info.value  # no chained traceback from Pillow
    assert e.__cause__ is None and (e.__context__ is None or e.__suppress_context__)
    return str(info.value)


def test_bad_files_are_one_input_error_each(tmp_path):
    missing = tmp_path / "missing.png"
    assert str(missing) in _message(lambda: Texture.load(missing))
    assert "no such file" in _message(lambda: Texture.load(missing))
    assert "is a directory" in _message(lambda: Texture.load(tmp_path))
    text = tmp_path / "notes.png"
    text.write_text("not an image")
    assert "not an image file" in _message(lambda: Texture.load(text))
    good = tmp_path / "good.png"
    Image.fromarray(np.zeros((64, 64, 3), np.uint8) + 7).save(good)
    cut = tmp_path / "cut.png"
    cut.write_bytes(good.read_bytes()[:60])
    msg = _message(lambda: Texture.load(cut))
    assert str(cut) in msg and "expected a PNG, JPEG, TGA or BMP image" in msg
    jpeg = tmp_path / "cut.jpg"
    Image.fromarray(np.zeros((64, 64, 3), np.uint8) + 7).save(jpeg)
    jpeg.write_bytes(jpeg.read_bytes()[:200])
    assert str(jpeg) in _message(lambda: Texture.load(jpeg))
    assert "no file path" in _message(lambda: Texture.load(3))
    assert "file name" in _message(lambda: Texture.load("a\x00b.png"))


def test_bad_arrays_are_input_errors():
    assert "at least one texel" in _message(lambda: Texture(np.zeros((0, 4, 3))))
    assert "expected (H, W)" in _message(lambda: Texture(np.zeros((2, 2, 5))))
    assert "outside [0, 1]" in _message(lambda: Texture(np.full((2, 2), 1.5)))
    assert "outside [0, 1]" in _message(lambda: Texture(np.full((2, 2), np.nan)))
    assert "dtype" in _message(lambda: Texture(np.zeros((2, 2), np.int64)))


# environment maps -------------------------------------------------------------------------

COLORS = np.array([[1, 0, 0], [0, 1, 1], [0, 1, 0], [1, 0, 1], [0, 0, 1], [1, 1, 0]], float)
AXES = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)


def test_a_cube_of_solid_faces_gives_each_colour_along_its_axis():
    faces = [np.broadcast_to(c, (4, 4, 3)).copy() for c in COLORS]
    env = Environment.cube(*faces)
    np.testing.assert_allclose(env.sample(AXES), COLORS, atol=1e-6)
    np.testing.assert_allclose(env.sample(AXES * 3.0 + 0.2 * (1 - np.abs(AXES))), COLORS,
                               atol=1e-6)


def sky(d):
    """A smooth sky: colour from the direction."""
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    return np.stack([0.5 + 0.5 * d[..., 0], 0.5 + 0.4 * d[..., 1] * d[..., 2],
                     0.5 + 0.5 * np.sin(2 * d[..., 2] + d[..., 1])], axis=-1)


def cube_faces(n):
    c = (np.arange(n) + 0.5) / n  # a face image's row r is t = (r + 1/2)/n: top row t = 0
    return [np.array([[sky(ref.cube_direction(f, s, t)) for s in c] for t in c])
            for f in ("+x", "-x", "+y", "-y", "+z", "-z")]


def test_cube_cross_and_equirect_of_one_sky_agree(tmp_path):
    n = 48
    faces = cube_faces(n)
    cube = Environment.cube(*faces)
    cross = np.zeros((3 * n, 4 * n, 3))
    for f, (col, row) in zip(faces, [(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (3, 1)],
                             strict=True):
        cross[row * n:(row + 1) * n, col * n:(col + 1) * n] = f
    vertical = np.zeros((4 * n, 3 * n, 3))
    vertical[:3 * n] = cross[:, :3 * n]
    vertical[3 * n:, n:2 * n] = faces[5][::-1, ::-1]
    path = tmp_path / "cross.png"
    Image.fromarray(np.round(cross * 65535).astype(np.uint16)[..., 0]).save(path)  # grey
    h, w = 2 * n, 4 * n
    eq = np.array([[sky(ref.equirect_direction((i + 0.5) / w, (j + 0.5) / h))
                    for i in range(w)] for j in range(h)])
    d = np.random.default_rng(5).normal(size=(400, 3))
    truth = sky(d)
    for env, tol in [(cube, 0.02), (Environment.cross(cross), 0.02),
                     (Environment.cross(vertical), 0.02), (Environment.equirect(eq), 0.03)]:
        err = np.abs(env.sample(d) - truth)
        assert err.max() < tol, (env.kind, env.name, err.max())
    np.testing.assert_allclose(Environment.cross(vertical).sample(d), cube.sample(d),
                               atol=1e-6)
    grey = Environment.cross(path).sample(d)[:, 0]
    np.testing.assert_allclose(grey, cube.sample(d)[:, 0], atol=1e-4)


def test_equirect_convention_is_mitsubas():
    h, w = 8, 16
    image = np.zeros((h, w, 3))
    image[:, :, 0] = ((np.arange(w) + 0.5) / w)[None, :]  # red = u
    image[:, :, 1] = (1 - (np.arange(h) + 0.5) / h)[:, None]  # green = v (top row v = 1)
    env = Environment.equirect(image)
    d = np.array([[1, 0, 0], [0, 0, 1], [-1, 0, 0], [0, 0.5, -1], [0, -0.5, -1]], float)
    got = env.sample(d)
    np.testing.assert_allclose(got[:3, 0], [0.25, 0.5, 0.75], atol=1e-6)
    np.testing.assert_allclose(got[:3, 1], [0.5] * 3, atol=1e-6)
    assert got[3, 1] > 0.6 and got[4, 1] < 0.4  # up is the top row


@pytest.mark.nojit
def test_sphere_map_formula_at_known_directions():
    r2 = 1 / (2 * math.sqrt(2))
    cases = {(0, 0, 1): (0.5, 0.5), (1, 0, 0): (0.5 + r2, 0.5), (0, 1, 0): (0.5, 0.5 + r2),
             (0, -1, 0): (0.5, 0.5 - r2)}
    for r, st in cases.items():
        assert sphere_map_coords(*map(float, r)) == pytest.approx(st, abs=1e-12)
        assert ref.sphere_map_st(r) == pytest.approx(st, abs=1e-12)
    n = 32
    c = (np.arange(n) + 0.5) / n
    image = np.zeros((n, n, 3))
    image[..., 0] = c[None, :]
    image[..., 1] = c[::-1, None]  # top row t = 1
    env = Environment.sphere_map(image)
    rng = np.random.default_rng(6)
    r = rng.normal(size=(200, 3))
    r[:, 2] = np.abs(r[:, 2])  # the front half: (s, t) well inside the clamped border
    r /= np.linalg.norm(r, axis=1, keepdims=True)
    st = np.array([ref.sphere_map_st(x) for x in r])
    np.testing.assert_allclose(env.sample(r)[:, :2], st, atol=1e-6)


def test_bad_environments_name_the_files(tmp_path):
    def save(name, size):
        p = tmp_path / name
        Image.fromarray(np.zeros(size[::-1] + (3,), np.uint8)).save(p)
        return p

    faces = [save(f"{k}.png", (8, 8)) for k in "abcdef"]
    small = save("small.png", (4, 4))
    msg = _message(lambda: Environment.cube(*faces[:5], small))
    assert "differ in size" in msg and str(small) in msg and "-z 4x4" in msg
    wide = save("wide.png", (8, 4))
    msg = _message(lambda: Environment.cube(wide, *faces[1:]))
    assert "square" in msg and str(wide) in msg
    odd = save("odd.png", (40, 20))
    msg = _message(lambda: Environment.cross(odd))
    assert str(odd) in msg and "4:3" in msg and "3:4" in msg
    assert "no such file" in _message(lambda: Environment.equirect(tmp_path / "nope.png"))
    assert str(tmp_path / "gone.png") in _message(
        lambda: Environment.cube(*faces[:5], tmp_path / "gone.png"))
