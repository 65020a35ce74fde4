"""No NameError for GL 1.x: every function of GL 1.0-1.5, GLU and GLUT that PyOpenGL
exports exists in phong.gl (the committed list, `phong.gl.api.names`, and PyOpenGL itself
where it is installed), so do the enumerants; each command shows GL's signature (no
context) and one line of what it does; the ones that draw nothing warn once, naming what
is lost."""

from __future__ import annotations

import inspect
import warnings

import pytest
from gl import pyopengl_names

from phong import gl
from phong.errors import PhongWarning
from phong.gl import enumerants
from phong.gl.api import names
from phong.gl.api.signatures import C_SIGNATURES


def _pyopengl():
    try:
        return pyopengl_names.functions(), pyopengl_names.constants()
    except Exception as e:  # noqa: BLE001 - no PyOpenGL (or no GL library) here
        pytest.skip(f"PyOpenGL is not available ({type(e).__name__}: {e})")


def test_the_committed_list_is_complete():
    assert len(C_SIGNATURES) > 650 and set(names.GROUPS) >= {"GL_1_0", "GL_1_5", "GLU", "GLUT"}
    assert sorted(n for n in C_SIGNATURES if not hasattr(gl, n)) == []


def test_every_name_pyopengl_exports_exists():
    functions, constants = _pyopengl()
    wanted = {e.split("(")[0] for entries in functions.values() for e in entries}
    assert sorted(wanted - set(C_SIGNATURES)) == [], "regenerate: tests/gl/pyopengl_names.py"
    assert sorted(n for n in wanted if not hasattr(gl, n)) == []
    for group in constants.values():
        for name, value in group.items():
            assert int(getattr(gl, name)) == value, name


def test_the_committed_constants_are_pyopengls():
    _, constants = _pyopengl()
    for group, values in constants.items():
        committed = dict(item.split("=") for item in getattr(enumerants, group).split())
        assert {k: int(v, 16) for k, v in committed.items()} == values


@pytest.mark.parametrize("name", ["GL_FOG", "GL_STENCIL_TEST", "GL_CLIP_PLANE0",
                                  "GL_TEXTURE_2D", "GL_POLYGON_OFFSET_LINE", "GL_ACCUM",
                                  "GL_SELECT", "GL_MAP1_VERTEX_3", "GLU_TESS_WINDING_RULE",
                                  "GLUT_DOUBLE", "GLUT_WINDOW_WIDTH", "GLUT_BITMAP_9_BY_15"])
def test_common_constants_exist(name):
    assert isinstance(getattr(gl, name), int)


def test_every_command_has_gls_signature_and_one_line_of_what_it_does():
    bad = []
    for name in gl.__all__:
        f = getattr(gl, name)
        if not name.startswith("gl") or not callable(f):
            continue
        doc = inspect.getdoc(f) or ""
        first = doc.splitlines()[0] if doc else ""
        try:
            params = list(inspect.signature(f).parameters)
        except (TypeError, ValueError):
            params = []
        if not first.strip() or first.strip() in (name, f"{name}()") or "ctx" in params \
                or len(first) < len(name) + 12:
            bad.append(name)
    assert bad == []


UNDRAWN = [("glFogf", ("GL_FOG_DENSITY", 0.5), "fog is not drawn"),
           ("glClipPlane", ("GL_CLIP_PLANE0", (0.0, 1.0, 0.0, 0.0)), "clip planes"),
           ("glStencilFunc", ("GL_ALWAYS", 1, 255), "stencil"),
           ("glTexImage1D", ("GL_TEXTURE_1D", 0, 3, 1, 0, "GL_RGB", "GL_UNSIGNED_BYTE",
                             b"\0\0\0"), "GL_TEXTURE_2D"),
           ("glAccum", ("GL_ACCUM", 0.5), "accumulation"),
           ("glPixelTransferf", ("GL_RED_SCALE", 2.0), "pixel transfer"),
           ("glMap1f", ("GL_MAP1_VERTEX_3", 0.0, 1.0, 3, 2, [0.0] * 6), "evaluators"),
           ("glSelectBuffer", (64,), "selection"),
           ("glPolygonStipple", (b"\xff" * 128,), "stippling")]


@pytest.mark.parametrize("name,args,lost", UNDRAWN)
def test_what_draws_nothing_warns_once_per_context_naming_the_loss(name, args, lost):
    gl.Context(4, 4)
    args = tuple(getattr(gl, a) if isinstance(a, str) and a.startswith("GL") else a
                 for a in args)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        getattr(gl, name)(*args)
        getattr(gl, name)(*args)
    said = [str(w.message) for w in caught if issubclass(w.category, PhongWarning)]
    assert len(said) == 1 and said[0].startswith(f"{name}: ") and lost in said[0]
    assert gl.glGetError() == 0


def test_queries_of_undrawn_state_return_gls_types():
    gl.Context(4, 4)
    one = gl.glGenTextures(1)
    assert int(one) >= 1 and gl.glIsTexture(one) == gl.GL_FALSE  # not bound yet, as Mesa
    gl.glBindTexture(gl.GL_TEXTURE_2D, one)
    assert gl.glIsTexture(one) == gl.GL_TRUE
    assert len(gl.glGenTextures(3)) == 3
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        gl.glClipPlane(gl.GL_CLIP_PLANE1, (1.0, 2.0, 3.0, 4.0))
        assert gl.glRenderMode(gl.GL_SELECT) == 0
    assert list(gl.glGetClipPlane(gl.GL_CLIP_PLANE1)) == [1.0, 2.0, 3.0, 4.0]
    assert gl.glIsEnabled(gl.GL_CLIP_PLANE1) == gl.GL_FALSE
    gl.glFogf(0x1234, 1.0)
    assert gl.glGetError() == gl.GL_INVALID_ENUM


def test_glut_windows_are_contexts_and_the_loop_draws_once():
    from phong.gl.glut import windows

    assert gl.glutInit(["prog", "-x"]) == ["prog", "-x"]
    gl.glutInitDisplayMode(gl.GLUT_RGB | gl.GLUT_DOUBLE | gl.GLUT_DEPTH)
    gl.glutInitWindowSize(40, 30)
    wid = gl.glutCreateWindow(b"test")
    assert wid == gl.glutGetWindow() and gl.glutGet(gl.GLUT_WINDOW_WIDTH) == 40
    assert gl.glutGet(gl.GLUT_WINDOW_DOUBLEBUFFER) == 1 and gl.glutGet(0x7FFF) == -1
    seen = []
    gl.glutReshapeFunc(lambda w, h: seen.append(("reshape", w, h)))
    gl.glutDisplayFunc(lambda: (seen.append("display"), gl.glClear(gl.GL_COLOR_BUFFER_BIT),
                                gl.glutSwapBuffers()))
    with pytest.warns(PhongWarning, match="no event loop"):
        gl.glutMainLoop()
    assert seen == [("reshape", 40, 30), "display"]
    assert gl.current().width == 40
    gl.glutDestroyWindow(wid)
    windows.STATE.windows.clear()
