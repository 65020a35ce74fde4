"""phong.gl's texturing commands: GL's errors and queries (compared with Mesa where it runs),
gluBuild2DMipmaps' levels against libGLU's, and what texturing leaves alone."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from gl.mesa import mesa_namespace

from phong import gl
from phong.errors import PhongWarning
from phong.gl.glu.mipmaps import halve, mipmap_chain, nearest_power

RGB8 = bytes(range(48))  # a 4x4 RGB image


def _errors(g, calls) -> list[int]:
    """The glGetError code after each call(g)."""
    out = []
    for call in calls:
        call(g)
        out.append(int(g.glGetError()))
    return out


ERROR_CASES = [
    lambda g: g.glBindTexture(g.GL_TEXTURE_2D, 5),  # a name never made: fine in GL 2.1
    lambda g: g.glDeleteTextures([5]),
    lambda g: g.glBindTexture(g.GL_TEXTURE_2D, 5),  # a deleted name: a new object
    lambda g: g.glBindTexture(g.GL_LINES, 5),
    lambda g: g.glTexImage2D(g.GL_TEXTURE_2D, -1, g.GL_RGB, 4, 4, 0, g.GL_RGB,
                             g.GL_UNSIGNED_BYTE, RGB8),
    lambda g: g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, -4, 4, 0, g.GL_RGB,
                             g.GL_UNSIGNED_BYTE, RGB8),
    lambda g: g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 4, 4, 2, g.GL_RGB,
                             g.GL_UNSIGNED_BYTE, RGB8),
    lambda g: g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 4, 4, 0, g.GL_LINES,
                             g.GL_UNSIGNED_BYTE, RGB8),
    lambda g: g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 4, 4, 0, g.GL_RGB, g.GL_LINES,
                             RGB8),
    lambda g: g.glTexImage2D(g.GL_TEXTURE_2D, 0, 99, 4, 4, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE,
                             RGB8),
    lambda g: g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 4, 4, 0, g.GL_RGB,
                             g.GL_UNSIGNED_BYTE, None),  # null data: undefined texels, no error
    lambda g: g.glTexSubImage2D(g.GL_TEXTURE_2D, 0, 2, 2, 4, 4, g.GL_RGB, g.GL_UNSIGNED_BYTE,
                                RGB8),
    lambda g: g.glTexSubImage2D(g.GL_TEXTURE_2D, 3, 0, 0, 1, 1, g.GL_RGB, g.GL_UNSIGNED_BYTE,
                                RGB8),
    lambda g: g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_REPEAT),
    lambda g: g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER,
                                g.GL_LINEAR_MIPMAP_LINEAR),
    lambda g: g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_LINES, g.GL_LINEAR),
    lambda g: g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAX_LEVEL, -1),
    lambda g: g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_LINES),
    lambda g: g.glTexEnvi(g.GL_LINES, g.GL_TEXTURE_ENV_MODE, g.GL_MODULATE),
    lambda g: g.glTexGeni(g.GL_LINES, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP),
    lambda g: g.glTexGeni(g.GL_R, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP),
    lambda g: g.glTexGeni(g.GL_Q, g.GL_TEXTURE_GEN_MODE, g.GL_REFLECTION_MAP),
    lambda g: g.glTexCoordPointer(2, g.GL_UNSIGNED_BYTE, 0, [0, 0]),
    lambda g: g.glTexCoordPointer(5, g.GL_FLOAT, 0, [0.0] * 5),
]
EXPECTED = ["GL_NO_ERROR", "GL_NO_ERROR", "GL_NO_ERROR", "GL_INVALID_ENUM", "GL_INVALID_VALUE",
            "GL_INVALID_VALUE", "GL_INVALID_VALUE", "GL_INVALID_ENUM", "GL_INVALID_ENUM",
            "GL_INVALID_VALUE", "GL_NO_ERROR", "GL_INVALID_VALUE", "GL_INVALID_OPERATION",
            "GL_INVALID_ENUM", "GL_INVALID_ENUM", "GL_INVALID_ENUM", "GL_INVALID_VALUE",
            "GL_INVALID_ENUM", "GL_INVALID_ENUM", "GL_INVALID_ENUM", "GL_INVALID_ENUM",
            "GL_INVALID_ENUM", "GL_INVALID_ENUM", "GL_INVALID_VALUE"]


def test_errors_are_gls():
    gl.Context(8, 8)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PhongWarning)
        got = _errors(gl, ERROR_CASES)
    assert [gl.constants.name_of(c) if c else "GL_NO_ERROR" for c in got] == EXPECTED


# cases PyOpenGL itself refuses before Mesa sees them (it looks the pixel type up first)
PYOPENGL_REFUSES = {8}


def test_errors_match_mesa():
    ns, why = mesa_namespace()
    if ns is None:
        pytest.skip(why)
    from gl.mesa import run_mesa

    seen = {}

    def program(g):
        seen["codes"] = _errors(g, cases)
        g.glClear(g.GL_COLOR_BUFFER_BIT)

    cases = [c for k, c in enumerate(ERROR_CASES) if k not in PYOPENGL_REFUSES]
    run_mesa(program, 8, 8)
    gl.Context(8, 8)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PhongWarning)
        assert _errors(gl, cases) == seen["codes"]


def test_object_queries():
    gl.Context(8, 8)
    a, b = gl.glGenTextures(2)
    assert not gl.glIsTexture(a)  # made, never bound: not a texture yet (as Mesa)
    gl.glBindTexture(gl.GL_TEXTURE_2D, a)
    assert gl.glIsTexture(a) and gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == a
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_MIRRORED_REPEAT)
    assert gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S) == \
        gl.GL_MIRRORED_REPEAT
    assert gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER) == \
        gl.GL_NEAREST_MIPMAP_LINEAR
    gl.glBindTexture(gl.GL_TEXTURE_1D, a)
    assert gl.glGetError() == gl.GL_INVALID_OPERATION  # a is a 2D texture
    gl.glDeleteTextures([a, b])
    assert not gl.glIsTexture(a) and gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == 0
    gl.glEnable(gl.GL_TEXTURE_2D)
    assert gl.glIsEnabled(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
    assert gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE) == gl.GL_DECAL
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    assert gl.glGetTexGeniv(gl.GL_S, gl.GL_TEXTURE_GEN_MODE) == gl.GL_SPHERE_MAP
    gl.glTexCoord3f(0.25, 0.5, 0.75)
    assert np.allclose(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS), (0.25, 0.5, 0.75, 1.0))
    assert gl.glGetError() == 0


def test_push_pop_texture_bit():
    gl.Context(8, 8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 3)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glPushAttrib(gl.GL_TEXTURE_BIT)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 4)
    gl.glPopAttrib()
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == 3
    assert not gl.glIsEnabled(gl.GL_TEXTURE_2D)
    assert gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE) == gl.GL_MODULATE
    assert gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER) == gl.GL_NEAREST


def test_short_data_is_refused_and_nothing_changes():
    gl.Context(8, 8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    RGB8[:40])
    assert gl.glGetError() == gl.GL_INVALID_OPERATION  # C would read past the data
    assert 0 not in gl.current().textures.get(1).levels


def test_unpack_alignment():
    """3x2 RGB rows are 9 bytes, padded to 12 under the default alignment of 4."""
    gl.Context(8, 8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    row = [10, 20, 30, 40, 50, 60, 70, 80, 90]
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 3, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    bytes(row + [0, 0, 0] + row[::-1] + [0, 0, 0]))
    texels = gl.current().textures.get(1).levels[0]
    assert np.allclose(texels[1, 0, :3] * 255, row[::-1][:3])
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE, 3, 1, 0, gl.GL_LUMINANCE,
                    gl.GL_UNSIGNED_BYTE, np.array([0, 128, 255], np.uint8))
    texels = gl.current().textures.get(1).levels[0]
    assert np.allclose(texels[0, :, 0] * 255, [0, 128, 255]) and np.all(texels[..., 3] == 1)


def test_non_finite_texcoords_draw_defined_pixels():
    gl.Context(16, 16)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    RGB8)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBegin(gl.GL_TRIANGLES)
    for st, v in (((math.nan, 0.0), (-1, -1)), ((math.inf, 1e30), (1, -1)),
                  ((-math.inf, 2.0), (0, 1))):
        gl.glTexCoord2f(*st)
        gl.glVertex2f(*v)
    gl.glEnd()
    rgb = np.frombuffer(bytes(gl.glReadPixels(0, 0, 16, 16, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)),
                        np.uint8)
    assert gl.glGetError() == 0 and rgb.size == 16 * 16 * 3


def _draw_sphere(texture_bound: bool):
    gl.Context(48, 48)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    if texture_bound:  # bound, coordinates set, GL_TEXTURE_2D left off
        gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB,
                        gl.GL_UNSIGNED_BYTE, RGB8)
        gl.glTexCoord2f(0.3, 0.7)
    q = gl.gluNewQuadric()
    gl.gluQuadricTexture(q, gl.GL_TRUE)
    gl.gluSphere(q, 0.8, 16, 8)
    return np.frombuffer(bytes(gl.glReadPixels(0, 0, 48, 48, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)),
                         np.uint8)


def test_untextured_draws_as_before(monkeypatch):
    """With GL_TEXTURE_2D off the batch has no maps (the untextured fragment code) and the
    pixels do not depend on the texture state."""
    from phong.gl import draw

    seen = []
    original = draw.batch_maps
    monkeypatch.setattr(draw, "batch_maps", lambda parts, faces, *rest: seen.append(
        original(parts, faces, *rest)) or seen[-1])
    plain = _draw_sphere(False)
    bound = _draw_sphere(True)
    assert seen and all(m is None for m in seen)
    assert np.array_equal(plain, bound)


def test_glu_levels_match_libglu():
    """gluBuild2DMipmaps' levels against Mesa's libGLU, read back with glGetTexImage."""
    ns, why = mesa_namespace()
    if ns is None:
        pytest.skip(why)
    from gl.mesa import run_mesa

    rng = np.random.default_rng(1)
    cases = [(8, 8), (6, 10), (5, 3), (12, 7)]
    images = [rng.integers(0, 256, (h, w, 3), dtype=np.uint8) for w, h in cases]
    levels = {}

    def program(g):
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glPixelStorei(g.GL_PACK_ALIGNMENT, 1)
        for k, img in enumerate(images):
            g.glBindTexture(g.GL_TEXTURE_2D, k + 1)
            h, w = img.shape[:2]
            g.gluBuild2DMipmaps(g.GL_TEXTURE_2D, g.GL_RGB, w, h, g.GL_RGB, g.GL_UNSIGNED_BYTE,
                                img.tobytes())
            out = []
            for lv in range(8):
                lw = g.glGetTexLevelParameteriv(g.GL_TEXTURE_2D, lv, g.GL_TEXTURE_WIDTH)
                lh = g.glGetTexLevelParameteriv(g.GL_TEXTURE_2D, lv, g.GL_TEXTURE_HEIGHT)
                if not lw:
                    break
                data = g.glGetTexImage(g.GL_TEXTURE_2D, lv, g.GL_RGB, g.GL_UNSIGNED_BYTE)
                out.append(np.frombuffer(bytes(data), np.uint8).reshape(int(lh), int(lw), 3))
            levels[k] = out
        g.glClear(g.GL_COLOR_BUFFER_BIT)

    run_mesa(program, 8, 8)
    for k, img in enumerate(images):
        mine = mipmap_chain(img)
        assert [m.shape for m in mine] == [m.shape for m in levels[k]], cases[k]
        for lv, (a, b) in enumerate(zip(mine, levels[k], strict=True)):
            assert np.array_equal(a, b), (cases[k], lv, np.abs(a.astype(int) - b).max())


def test_nearest_power_and_halving():
    assert [nearest_power(n) for n in (1, 2, 3, 5, 6, 7, 100, 80, 64)] == \
        [1, 2, 4, 4, 8, 8, 128, 64, 64]
    a = np.array([[[0], [3]], [[1], [2]]], np.uint8)
    assert halve(a)[0, 0, 0] == (0 + 3 + 1 + 2 + 2) // 4


def test_nan_float_texels_are_stored_as_zero():
    """GL_FLOAT image data with NaN: stored as 0 (as Mesa does), and every draw still draws."""
    gl.Context(8, 8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    texels = np.full((2, 2, 3), 0.5, np.float32)
    texels[0, 0] = math.nan
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, gl.GL_FLOAT, texels)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    for _ in range(2):
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(2 * s - 1, 2 * t - 1)
        gl.glEnd()
        gl.glFinish()
    rgb = np.frombuffer(bytes(gl.glReadPixels(0, 0, 8, 8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)),
                        np.uint8).reshape(8, 8, 3)
    assert gl.glGetError() == 0
    assert (rgb[0, 0] == 0).all() and (rgb[7, 7] == 128).all()
