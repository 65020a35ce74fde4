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
    # cube maps
    lambda g: g.glBindTexture(g.GL_TEXTURE_CUBE_MAP, 5),  # 5 is a 2D texture
    lambda g: g.glBindTexture(g.GL_TEXTURE_CUBE_MAP, 6),
    lambda g: g.glTexImage2D(g.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, g.GL_RGB, 4, 4, 0, g.GL_RGB,
                             g.GL_UNSIGNED_BYTE, RGB8),
    lambda g: g.glTexImage2D(g.GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, g.GL_RGB, 4, 2, 0, g.GL_RGB,
                             g.GL_UNSIGNED_BYTE, RGB8),  # faces are square
    lambda g: g.glTexImage2D(g.GL_TEXTURE_CUBE_MAP, 0, g.GL_RGB, 4, 4, 0, g.GL_RGB,
                             g.GL_UNSIGNED_BYTE, RGB8),
    lambda g: g.glTexImage2D(g.GL_TEXTURE_1D, 0, g.GL_RGB, 4, 4, 0, g.GL_RGB,
                             g.GL_UNSIGNED_BYTE, RGB8),
    lambda g: g.glTexSubImage2D(g.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, 1, 1, 2, 2, g.GL_RGB,
                                g.GL_UNSIGNED_BYTE, RGB8),
    lambda g: g.glTexSubImage2D(g.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, 0, 0, 1, 1, g.GL_RGB,
                                g.GL_UNSIGNED_BYTE, RGB8),  # that face has no image
    lambda g: g.glTexSubImage2D(g.GL_TEXTURE_CUBE_MAP, 0, 0, 0, 1, 1, g.GL_RGB,
                                g.GL_UNSIGNED_BYTE, RGB8),
    lambda g: g.glTexParameteri(g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR),
    lambda g: g.glTexParameteri(g.GL_TEXTURE_CUBE_MAP_POSITIVE_X, g.GL_TEXTURE_MIN_FILTER,
                                g.GL_LINEAR),
    lambda g: g.glGetTexParameteriv(g.GL_TEXTURE_CUBE_MAP_POSITIVE_X, g.GL_TEXTURE_MIN_FILTER),
    lambda g: g.glTexParameteri(g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_MAG_FILTER,
                                g.GL_LINEAR_MIPMAP_LINEAR),
]
EXPECTED = ["GL_NO_ERROR", "GL_NO_ERROR", "GL_NO_ERROR", "GL_INVALID_ENUM", "GL_INVALID_VALUE",
            "GL_INVALID_VALUE", "GL_INVALID_VALUE", "GL_INVALID_ENUM", "GL_INVALID_ENUM",
            "GL_INVALID_VALUE", "GL_NO_ERROR", "GL_INVALID_VALUE", "GL_INVALID_OPERATION",
            "GL_INVALID_ENUM", "GL_INVALID_ENUM", "GL_INVALID_ENUM", "GL_INVALID_VALUE",
            "GL_INVALID_ENUM", "GL_INVALID_ENUM", "GL_INVALID_ENUM", "GL_INVALID_ENUM",
            "GL_INVALID_ENUM", "GL_INVALID_ENUM", "GL_INVALID_VALUE",
            "GL_INVALID_OPERATION", "GL_NO_ERROR", "GL_NO_ERROR", "GL_INVALID_VALUE",
            "GL_INVALID_ENUM", "GL_INVALID_ENUM", "GL_NO_ERROR", "GL_INVALID_OPERATION",
            "GL_INVALID_ENUM", "GL_NO_ERROR", "GL_INVALID_ENUM", "GL_INVALID_ENUM",
            "GL_INVALID_ENUM"]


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


def _offset_quad(offset: float) -> None:
    """A quad over the whole viewport whose texture coordinates run offset .. offset + 1."""
    gl.glBegin(gl.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glTexCoord2f(offset + s, offset + t)
        gl.glVertex2f(2 * s - 1, 2 * t - 1)
    gl.glEnd()


@pytest.mark.parametrize("call", ["glTexParameterfv", "glTexParameteriv"])
def test_any_border_colour_draws_clamped(call):
    """GL_TEXTURE_BORDER_COLOR with NaN, infinities and values out of [0, 1] (and integers,
    which map to [-1, 1]) draws: each channel clamped to [0, 1], NaN as 0; the values are
    kept as given for glGetTexParameter."""
    gl.Context(8, 8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    bytes([128] * 16))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_BORDER)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP_TO_BORDER)
    if call == "glTexParameterfv":
        border = (math.nan, math.inf, -3.0, 0.5)
    else:
        border = (2**31 - 1, 0, -(2**31 - 1), 2**31 - 1)
    getattr(gl, call)(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, border)
    gl.glEnable(gl.GL_TEXTURE_2D)
    _offset_quad(1.0)  # coordinates 1 .. 2: every pixel shows the border
    rgb = _pixels()
    assert gl.glGetError() == 0
    want = (0, 255, 0) if call == "glTexParameterfv" else (255, 0, 0)
    assert (rgb == want).all(), rgb[0, 0]


def test_an_alpha_textures_border_leaves_the_colour():
    """A GL_ALPHA texture under GL_MODULATE keeps the fragment's colour (C = Cf, GL 2.1 table
    3.22), in its border as well: GL_CLAMP_TO_BORDER outside the image shows the current
    colour, not black."""
    gl.Context(8, 8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_ALPHA, 2, 2, 0, gl.GL_ALPHA, gl.GL_UNSIGNED_BYTE,
                    bytes([200] * 4))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    for wrap in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, wrap, gl.GL_CLAMP_TO_BORDER)
    gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (0.0, 0.0, 0.0, 0.5))
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glColor3f(0.8, 0.4, 0.2)
    _offset_quad(1.5)
    rgb = _pixels()
    assert (rgb == (204, 102, 51)).all(), rgb[0, 0]


# --------------------------------------------------------------------------- cube maps
FACE_COLOURS = [(200, 30, 30), (30, 200, 30), (30, 30, 200), (200, 200, 30), (30, 200, 200),
                (200, 30, 200)]


def _cube(name=1, colours=FACE_COLOURS, size=4, skip=(), min_filter=None):
    """Bind cube map `name` with solid faces of `colours` (faces in `skip` left out)."""
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, name)
    for k, c in enumerate(colours):
        if k not in skip:
            gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, 0, gl.GL_RGB, size, size, 0,
                            gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes(c) * (size * size))
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER,
                       gl.GL_NEAREST if min_filter is None else min_filter)


def _direction_quad(r, x0=-1.0, x1=1.0, q=1.0):
    """A quad over the viewport's columns x0..x1 (NDC) whose texture coordinates are r."""
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, -1), (x1, -1), (x1, 1), (x0, 1)):
        gl.glTexCoord4f(*r, q)
        gl.glVertex2f(x, y)
    gl.glEnd()


def _pixels(n=8) -> np.ndarray:
    return np.frombuffer(bytes(gl.glReadPixels(0, 0, n, n, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)),
                         np.uint8).reshape(n, n, 3)


def test_cube_faces_and_orientation_are_table_3_19():
    """Each direction samples the face and texel GL 2.1 table 3.19 gives: a 4x4 face whose
    texel (i, j) is (40 face + 20, 60 i, 60 j), glTexImage2D's row 0 at t = 0."""
    gl.Context(8, 8)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 1)
    i, j = np.meshgrid(np.arange(4), np.arange(4))
    for k in range(6):
        img = np.stack([np.full((4, 4), 40 * k + 20), 60 * i, 60 * j], -1).astype(np.uint8)
        gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB,
                        gl.GL_UNSIGNED_BYTE, img.tobytes())
    for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, pname, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    table = [lambda r: (-r[2], -r[1], r[0]), lambda r: (r[2], -r[1], -r[0]),
             lambda r: (r[0], r[2], r[1]), lambda r: (r[0], -r[2], -r[1]),
             lambda r: (r[0], -r[1], r[2]), lambda r: (-r[0], -r[1], -r[2])]
    rng = np.random.default_rng(4)
    for face, (sc_tc_ma) in enumerate(table):
        for _ in range(3):
            r = rng.uniform(-0.9, 0.9, 3)
            r[face // 2] = 1.0 if face % 2 == 0 else -1.0
            sc, tc, ma = sc_tc_ma(r)
            s, t = (sc / ma + 1) / 2, (tc / ma + 1) / 2
            _direction_quad(r)
            got = _pixels()[4, 4]
            assert tuple(got) == (40 * face + 20, 60 * int(s * 4), 60 * int(t * 4)), (face, r)


def test_cube_map_takes_precedence_over_2d():
    gl.Context(8, 8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 2)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 1, 1, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    bytes([7, 100, 9]))
    gl.glEnable(gl.GL_TEXTURE_2D)
    _cube()
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == 2  # a binding per target
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_CUBE_MAP) == 1
    _direction_quad((0.2, 1.0, -0.3))  # +Y
    assert tuple(_pixels()[4, 4]) == FACE_COLOURS[2]
    gl.glDisable(gl.GL_TEXTURE_CUBE_MAP)
    _direction_quad((0.2, 1.0, -0.3))
    assert tuple(_pixels()[4, 4]) == (7, 100, 9)


def test_cube_and_2d_parts_share_a_batch():
    """A 2D and a cube-mapped quad queued in one batch: (V, 3) coordinates, the cube's six
    faces six consecutive entries, each part sampling its own; a 2D-only batch keeps (V, 2)."""
    from phong.gl import draw

    seen = []
    original = draw.batch_maps
    gl.Context(8, 8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 2)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 1, 1, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    bytes([7, 100, 9]))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    _cube()
    try:
        draw.batch_maps = lambda *a: seen.append(original(*a)) or seen[-1]
        _direction_quad((0.0, 0.0, 0.0), -1.0, 0.0)
        gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
        _direction_quad((0.1, -0.2, -1.0), 0.0, 1.0)  # -Z
        gl.glFinish()
        gl.glDisable(gl.GL_TEXTURE_CUBE_MAP)
        _direction_quad((0.5, 0.5, 0.0))
        gl.glFinish()
    finally:
        draw.batch_maps = original
    mixed, plain = seen
    assert mixed.uvs.shape[1] == 3 and plain.uvs.shape[1] == 2
    assert mixed.first_level.shape[0] == 7  # one 2D entry, six faces
    assert not mixed.uvs[:4, 2].any()  # the 2D part's third column
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    gl.glDisable(gl.GL_TEXTURE_2D)
    _direction_quad((0.1, -0.2, -1.0), 0.0, 1.0)
    gl.glDisable(gl.GL_TEXTURE_CUBE_MAP)
    gl.glEnable(gl.GL_TEXTURE_2D)
    _direction_quad((0.0, 0.0, 0.0), -1.0, 0.0)
    rgb = _pixels()
    assert tuple(rgb[4, 1]) == (7, 100, 9) and tuple(rgb[4, 6]) == FACE_COLOURS[5]


@pytest.mark.parametrize("case", ["missing face", "sizes differ", "formats differ",
                                  "mipmaps missing"])
def test_incomplete_cube_map_draws_untextured_with_a_warning(case):
    """GL 2.1 §3.8.10's cube completeness: six square base faces of one size and format (and
    every level a mipmapped min filter needs); otherwise texturing is off, as in Mesa."""
    gl.Context(8, 8)
    if case == "missing face":
        _cube(skip=(3,))
    elif case == "sizes differ":
        _cube()
        gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB,
                        gl.GL_UNSIGNED_BYTE, bytes(16))  # rows padded to 4 bytes
    elif case == "formats differ":
        _cube()
        gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, gl.GL_LUMINANCE, 4, 4, 0,
                        gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, bytes(16))
    else:
        _cube(min_filter=gl.GL_LINEAR_MIPMAP_LINEAR)
    assert gl.glGetError() == 0
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    gl.glColor3f(1.0, 0.5, 0.25)
    with pytest.warns(PhongWarning, match="cube map texture 1 is incomplete"):
        _direction_quad((1.0, 0.1, 0.1))
    assert tuple(_pixels()[4, 4]) == (255, 128, 64)
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    if case == "mipmaps missing":  # complete again: drawn
        _direction_quad((1.0, 0.1, 0.1))
        assert tuple(_pixels()[4, 4]) == tuple(round(c * k / 255) for c, k in
                                               zip(FACE_COLOURS[0], (255, 128, 64), strict=True))


def test_cube_queries_push_pop_and_delete():
    gl.Context(8, 8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 3)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 4)
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    assert gl.glGetTexParameteriv(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MAG_FILTER) == \
        gl.GL_NEAREST
    assert gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER) == gl.GL_LINEAR
    assert gl.glIsTexture(4)
    gl.glPushAttrib(gl.GL_TEXTURE_BIT)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 5)
    gl.glPopAttrib()
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_CUBE_MAP) == 4
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == 3
    assert not gl.glIsEnabled(gl.GL_TEXTURE_CUBE_MAP)
    assert gl.glGetTexParameteriv(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MAG_FILTER) == \
        gl.GL_NEAREST
    gl.glDeleteTextures([4])
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_CUBE_MAP) == 0
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == 3
    # the default cube map (texture 0 of that target) is not the default 2D texture
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 0)
    assert gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER) == \
        gl.GL_NEAREST_MIPMAP_LINEAR
    assert gl.glGetError() == 0


def test_glu_build_mipmaps_on_a_face():
    """gluBuild2DMipmaps with a face target gives that face its chain: a mipmapped cube map
    built face by face is complete."""
    gl.Context(8, 8)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 1)
    for k in range(6):
        assert gl.gluBuild2DMipmaps(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, gl.GL_RGB, 8, 8,
                                    gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes([k * 40] * 192)) == 0
    obj = gl.current().textures.get(1)
    assert [sorted(levels) for levels, _ in obj.faces] == [[0, 1, 2, 3]] * 6
    assert not obj.levels  # nothing on the 2D image
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER,
                       gl.GL_LINEAR_MIPMAP_LINEAR)
    texture, _ = obj.texture()
    assert texture is not None and [len(f.levels) for f in texture.faces] == [4] * 6


@pytest.mark.parametrize("min_filter", ["GL_NEAREST", "GL_LINEAR_MIPMAP_LINEAR"])
def test_non_finite_cube_coordinates_draw_defined_pixels(min_filter):
    gl.Context(16, 16)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 1)
    for k in range(6):
        gl.gluBuild2DMipmaps(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, gl.GL_RGB, 4, 4, gl.GL_RGB,
                             gl.GL_UNSIGNED_BYTE, RGB8)
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER,
                       getattr(gl, min_filter))
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    gl.glBegin(gl.GL_TRIANGLES)
    for strq, v in (((math.nan, 0.0, 1.0, 1.0), (-1, -1)), ((math.inf, 1e30, -1.0, 0.0), (1, -1)),
                    ((0.0, 0.0, 0.0, 1.0), (0, 1)), ((0.0, 0.0, 0.0, 1.0), (-1, -1)),
                    ((1e-30, -1e30, 3.0, -1.0), (1, 1)), ((-math.inf, 2.0, 0.5, 1.0), (-1, 1))):
        gl.glTexCoord4f(*strq)
        gl.glVertex2f(*v)
    gl.glEnd()
    gl.glFinish()
    assert gl.glGetError() == 0 and _pixels(16).size == 16 * 16 * 3


@pytest.mark.parametrize("wrap", ["GL_REPEAT", "GL_MIRRORED_REPEAT", "GL_CLAMP"])
def test_cube_faces_clamp_to_edge_in_any_wrap_mode(wrap):
    """GL_LINEAR at s = 0.995 on +X reads the last column alone, as llvmpipe does whatever
    the wrap mode (GL_REPEAT would blend in the first column: 94 where 180 is drawn)."""
    gl.Context(8, 8)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 1)
    img = np.zeros((4, 4, 3), np.uint8)
    img[..., 1] = 60 * np.arange(4)[None, :]
    for k in range(6):
        gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB,
                        gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    for pname in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T):
        gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, pname, getattr(gl, wrap))
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    _direction_quad((1.0, -0.3, -0.99))  # s = (0.99 + 1) / 2
    assert _pixels()[4, 4, 1] == 180


# GL 2.1 §3.8.13, table 3.22: each base format's texel (8-bit values as given) and each mode
ENV_TEXELS = {"GL_RGB": ((204, 64, 128), "GL_RGB"), "GL_RGBA": ((204, 64, 128, 96), "GL_RGBA"),
              "GL_LUMINANCE": ((160,), "GL_LUMINANCE"),
              "GL_LUMINANCE_ALPHA": ((160, 80), "GL_LUMINANCE_ALPHA"),
              "GL_INTENSITY": ((160,), "GL_LUMINANCE"), "GL_ALPHA": ((80,), "GL_ALPHA")}
ENV_MODE_NAMES = ("GL_MODULATE", "GL_DECAL", "GL_REPLACE", "GL_ADD", "GL_BLEND")
FRAGMENT = (0.7, 0.3, 0.9, 0.6)  # Cf, Af: glColor4f
ENV_RGBA = (0.2, 0.9, 0.5, 0.3)  # Cc, Ac: GL_TEXTURE_ENV_COLOR
ENV_GRID = (8 * len(ENV_MODE_NAMES), 8 * len(ENV_TEXELS))  # _env_grid's framebuffer


def _table_3_22(fmt: str, mode: str) -> tuple:
    """(R, G, B, A) of table 3.22 computed by hand (GL_DECAL off RGB and RGBA: the fragment
    as it is, Mesa's choice for what GL leaves undefined); clamped to [0, 1] as GL does."""
    v = [x / 255 for x in ENV_TEXELS[fmt][0]]
    cf, af = np.array(FRAGMENT[:3]), FRAGMENT[3]
    cc, ac = np.array(ENV_RGBA[:3]), ENV_RGBA[3]
    ct = None if fmt == "GL_ALPHA" else np.array(v[:3] if fmt.startswith("GL_RGB")
                                                 else [v[0]] * 3)
    at = {"GL_RGBA": 3, "GL_LUMINANCE_ALPHA": 1, "GL_INTENSITY": 0, "GL_ALPHA": 0}.get(fmt)
    at = None if at is None else v[at]  # None: the format has no alpha
    if mode == "GL_REPLACE":
        c, a = (cf if ct is None else ct), (af if at is None else at)
    elif mode == "GL_MODULATE":
        c, a = (cf if ct is None else cf * ct), (af if at is None else af * at)
    elif mode == "GL_DECAL":
        c, a = cf, af
        if fmt == "GL_RGB":
            c = ct
        elif fmt == "GL_RGBA":
            c = cf * (1 - at) + ct * at
    elif mode == "GL_ADD":
        c = cf if ct is None else cf + ct
        a = af if at is None else (af + at if fmt == "GL_INTENSITY" else af * at)
    else:  # GL_BLEND
        c = cf if ct is None else cf * (1 - ct) + cc * ct
        a = af if at is None else (af * (1 - at) + ac * at if fmt == "GL_INTENSITY"
                                   else af * at)
    return tuple(np.clip([*c, a], 0.0, 1.0))


def _env_grid(g, env_rgba=ENV_RGBA):
    """An 8 x 8 pixel quad per (format, mode) of 1x1 textures, (rows, columns, 4) uint8 RGBA
    at their centres."""
    w, h = ENV_GRID
    g.glViewport(0, 0, w, h)
    g.glClearColor(0.0, 0.0, 0.0, 0.0)
    g.glClear(g.GL_COLOR_BUFFER_BIT)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0, w, 0, h, -1, 1)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, env_rgba)
    for j, (internal, (texel, fmt)) in enumerate(ENV_TEXELS.items()):
        g.glBindTexture(g.GL_TEXTURE_2D, j + 1)
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, getattr(g, internal), 1, 1, 0, getattr(g, fmt),
                       g.GL_UNSIGNED_BYTE, bytes(texel))
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
        for i, mode in enumerate(ENV_MODE_NAMES):
            g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, getattr(g, mode))
            g.glColor4f(*FRAGMENT)
            g.glBegin(g.GL_QUADS)
            for x, y in ((0, 0), (8, 0), (8, 8), (0, 8)):
                g.glTexCoord2f(0.5, 0.5)
                g.glVertex2f(i * 8 + x, j * 8 + y)
            g.glEnd()
    g.glFinish()
    px = np.frombuffer(bytes(g.glReadPixels(0, 0, w, h, g.GL_RGBA, g.GL_UNSIGNED_BYTE)),
                       np.uint8).reshape(h, w, 4)
    return px[4::8, 4::8].copy()


@pytest.mark.nojit
def test_texture_environments_are_table_3_22():
    """Every mode on every base format, alpha included (glReadPixels GL_RGBA), against table
    3.22 by hand: GL_REPLACE on GL_ALPHA keeps Cf (it drew white), GL_ADD saturates and on
    GL_INTENSITY adds alpha, GL_BLEND mixes in GL_TEXTURE_ENV_COLOR (its alpha on
    GL_INTENSITY), and neither changes the colour of a GL_ALPHA texture."""
    gl.Context(*ENV_GRID)
    got = _env_grid(gl)
    for j, fmt in enumerate(ENV_TEXELS):
        for i, mode in enumerate(ENV_MODE_NAMES):
            want = np.rint(np.array(_table_3_22(fmt, mode)) * 255)
            assert np.abs(got[j, i] - want).max() <= 1, (fmt, mode, got[j, i], want)


def test_texture_environments_match_mesa_rgba():
    """The same grid on Mesa: every channel, alpha included, within 1/255."""
    ns, why = mesa_namespace()
    if ns is None:
        pytest.skip(why)
    from gl.mesa import run_mesa

    seen = {}
    run_mesa(lambda g: seen.setdefault("rgba", _env_grid(g)), *ENV_GRID)
    gl.Context(*ENV_GRID)
    diff = np.abs(seen["rgba"].astype(int) - _env_grid(gl).astype(int))
    assert diff.max() <= 1, np.argwhere(diff > 1)


@pytest.mark.nojit
def test_blend_rows_keep_their_env_colour_in_one_batch(monkeypatch):
    """Two GL_BLEND quads with different GL_TEXTURE_ENV_COLORs queued in one batch: two
    material rows, each with its colour; GL_MODULATE rows carry none."""
    from phong.gl import draw

    seen = []
    original = draw.batch_maps
    monkeypatch.setattr(draw, "batch_maps", lambda *a: seen.append(original(*a)) or seen[-1])
    gl.Context(16, 8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE, 1, 1, 0, gl.GL_LUMINANCE,
                    gl.GL_UNSIGNED_BYTE, bytes([255]))  # Ct = 1: C = Cc
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_BLEND)
    for x, env in ((-1.0, (1.0, 0.0, 0.0, 1.0)), (0.0, (0.0, 0.0, 1.0, 1.0))):
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, env)
        gl.glRectf(x, -1.0, x + 1.0, 1.0)
    gl.glFinish()
    (maps,) = seen
    assert maps.mat_env_color.shape == (3, 4)  # row 0 (untextured) and the two BLEND rows
    px = np.frombuffer(bytes(gl.glReadPixels(0, 0, 16, 8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)),
                       np.uint8).reshape(8, 16, 3)
    assert px[4, 4].tolist() == [255, 0, 0] and px[4, 12].tolist() == [0, 0, 255]
    seen.clear()
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glRectf(-1.0, -1.0, 1.0, 1.0)
    gl.glFinish()
    assert seen[0].mat_env_color.shape == (0, 4)


def test_only_combine_warns_at_tex_env():
    gl.Context(8, 8)
    with warnings.catch_warnings():
        warnings.simplefilter("error", PhongWarning)
        for mode in (gl.GL_MODULATE, gl.GL_DECAL, gl.GL_REPLACE, gl.GL_ADD, gl.GL_BLEND):
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, mode)
    with pytest.warns(PhongWarning, match="GL_COMBINE is drawn as GL_MODULATE"):
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
    assert gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE) == gl.GL_COMBINE
