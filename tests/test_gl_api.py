"""phong.gl as an API: PyOpenGL's names, return types and GL's error semantics, checked
against Mesa where it can be (the same calls on both), and on their own otherwise."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from gl.mesa import run_mesa
from test_gl_conformance import require_mesa

from phong import gl

CLASSIC = Path(__file__).resolve().parent / "gl" / "classic.py"


def on_both(program, width=32, height=24):
    """program(g) -> value, run on Mesa and on phong.gl: (mesa value, phong value)."""
    require_mesa()
    box = {}

    def mesa_side(g):
        box["mesa"] = program(g)

    run_mesa(mesa_side, width, height)
    gl.Context(width, height)
    return box["mesa"], program(gl)


# --------------------------------------------------------------------------- unchanged programs
def test_a_classic_pyopengl_program_runs_with_only_its_imports_changed():
    require_mesa()
    source = CLASSIC.read_text()
    box = {}

    def mesa_side(g):
        env: dict = {}
        exec(compile(source, str(CLASSIC), "exec"), env)
        box["mesa"] = env["main"]()

    run_mesa(mesa_side, 200, 150)
    ours = re.sub(r"^from OpenGL\.GLU? import \*$", "from phong.gl import *", source, flags=re.M)
    assert ours != source and "OpenGL" not in ours.split('"""')[-1]
    gl.Context(200, 150)
    env: dict = {}
    exec(compile(ours, "classic_on_phong.py", "exec"), env)
    ours_rgb = env["main"]()
    assert isinstance(ours_rgb, bytes) and isinstance(box["mesa"], bytes)
    a = np.frombuffer(box["mesa"], np.uint8).reshape(150, 200, 3).astype(int)
    b = np.frombuffer(ours_rgb, np.uint8).reshape(150, 200, 3).astype(int)
    diff = np.abs(a - b).max(axis=2)
    assert (diff > 2).mean() < 0.005 and diff.max() <= 16


# --------------------------------------------------------------------------- errors, as GL
def _errors(steps):
    def program(g):
        codes = []
        for step in steps:
            step(g)
            codes.append(int(g.glGetError()))
        return codes
    return program


ERROR_CASES = {
    "spot cutoff 100": lambda g: g.glLightf(g.GL_LIGHT0, g.GL_SPOT_CUTOFF, 100.0),
    "spot cutoff 180": lambda g: g.glLightf(g.GL_LIGHT0, g.GL_SPOT_CUTOFF, 180.0),
    "spot exponent 129": lambda g: g.glLightf(g.GL_LIGHT0, g.GL_SPOT_EXPONENT, 129.0),
    "negative attenuation": lambda g: g.glLightf(g.GL_LIGHT0, g.GL_LINEAR_ATTENUATION, -1.0),
    "shininess 200": lambda g: g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 200.0),
    "shininess 128": lambda g: g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 128.0),
    "light 8": lambda g: g.glLightfv(g.GL_LIGHT0 + 8, g.GL_DIFFUSE, (1, 1, 1, 1)),
    "bad light pname": lambda g: g.glLightf(g.GL_LIGHT0, g.GL_SHININESS, 1.0),
    "glLightf with a vector pname": lambda g: g.glLightf(g.GL_LIGHT0, g.GL_POSITION, 1.0),
    "bad material face": lambda g: g.glMaterialf(g.GL_LIGHT0, g.GL_SHININESS, 1.0),
    "glMaterialf with a colour": lambda g: g.glMaterialf(g.GL_FRONT, g.GL_DIFFUSE, 0.5),
    "glLightModelf with the ambient": lambda g: g.glLightModelf(g.GL_LIGHT_MODEL_AMBIENT, 0.5),
    "bad enable": lambda g: g.glEnable(0x1234),
    "bad shade model": lambda g: g.glShadeModel(g.GL_LIGHTING),
    "negative viewport": lambda g: g.glViewport(0, 0, -1, 10),
    "pop the only matrix": lambda g: g.glPopMatrix(),
    "bad matrix mode": lambda g: g.glMatrixMode(g.GL_LIGHT0),
    "begin in begin": lambda g: (g.glBegin(g.GL_TRIANGLES), g.glBegin(g.GL_TRIANGLES),
                                 g.glEnd()),
    "light inside begin": lambda g: (g.glBegin(g.GL_TRIANGLES),
                                     g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0, 0, 1, 0)),
                                     g.glEnd()),
    "material inside begin is fine": lambda g: (g.glBegin(g.GL_TRIANGLES),
                                                g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 9),
                                                g.glEnd()),
    "end without begin": lambda g: g.glEnd(),
    "bad begin mode": lambda g: g.glBegin(0x20),
    "bad light model": lambda g: g.glLightModeli(g.GL_LIGHT_MODEL_COLOR_CONTROL, 7),
    "frustum near 0": lambda g: g.glFrustum(-1, 1, -1, 1, 0.0, 10.0),
    "new list 0": lambda g: g.glNewList(0, g.GL_COMPILE),
    "end list without new": lambda g: g.glEndList(),
    "bad depth func": lambda g: g.glDepthFunc(g.GL_LIGHTING),
    "bad cull face": lambda g: g.glCullFace(g.GL_CCW),
    "bad fog pname": lambda g: g.glFogf(g.GL_LIGHTING, 1.0),
    "bad stencil func": lambda g: g.glStencilFunc(g.GL_LIGHTING, 0, 255),
    "bad alpha func": lambda g: g.glAlphaFunc(g.GL_FRONT, 0.5),
    "bad clip plane": lambda g: g.glClipPlane(g.GL_LIGHT0, (0.0, 0.0, 1.0, 0.0)),
    "bad render mode": lambda g: g.glRenderMode(g.GL_LIGHTING),
    "bad texture target": lambda g: g.glBindTexture(g.GL_LIGHTING, 1),
    "negative scissor": lambda g: g.glScissor(0, 0, -1, 4),
    "pop an empty attribute stack": lambda g: g.glPopAttrib(),
    "bad interleaved format": lambda g: g.glInterleavedArrays(g.GL_LIGHTING, 0,
                                                                         np.zeros(6, np.float32)),
}


@pytest.mark.parametrize("case", list(ERROR_CASES))
def test_errors_are_those_of_mesa(case):
    mesa, ours = on_both(_errors([ERROR_CASES[case]]))
    assert ours == mesa


def test_stack_overflow_and_underflow_like_mesa():
    def program(g):
        codes = []
        for mode in (g.GL_MODELVIEW, g.GL_PROJECTION):
            g.glMatrixMode(mode)
            for _ in range(40):
                g.glPushMatrix()
            codes.append(int(g.glGetError()))
            for _ in range(45):
                g.glPopMatrix()
            codes.append(int(g.glGetError()))
            codes.append(int(g.glGetError()))
        return codes
    mesa, ours = on_both(program)
    assert ours == mesa == [gl.GL_STACK_OVERFLOW, gl.GL_STACK_UNDERFLOW, 0] * 2


def test_the_first_error_sticks_until_read():
    gl.Context(8, 8)
    gl.glEnable(0x1234)
    gl.glViewport(0, 0, -1, -1)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_strict_mode_raises_at_the_call_naming_it():
    gl.Context(8, 8, strict=True)
    with pytest.raises(gl.GLError, match=r"glMaterialf: GL_INVALID_VALUE: shininess 200"):
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 200.0)
    with pytest.raises(gl.GLError, match="glPopMatrix: GL_STACK_UNDERFLOW"):
        gl.glPopMatrix()
    gl.glBegin(gl.GL_TRIANGLES)
    with pytest.raises(gl.GLError, match="glEnable: GL_INVALID_OPERATION"):
        gl.glEnable(gl.GL_LIGHTING)


def test_no_context_is_a_clear_error():
    import phong.gl.context as context

    saved, context._current = context._current, None
    try:
        with pytest.raises(gl.PhongError if hasattr(gl, "PhongError") else Exception,
                           match="no current phong.gl context"):
            gl.glEnable(gl.GL_LIGHTING)
    finally:
        context._current = saved


# --------------------------------------------------------------------------- queries, as PyOpenGL
def test_queries_return_what_pyopengl_returns():
    def program(g):
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glLoadIdentity()
        g.glTranslatef(1.0, 2.0, 3.0)
        g.glRotatef(90.0, 0.0, 0.0, 1.0)
        g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 0.0, 0.0, 0.0))
        g.glLightfv(g.GL_LIGHT0, g.GL_SPOT_DIRECTION, (1.0, 0.0, 0.0))
        g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE, (0.1, 0.2, 0.3, 0.4))
        g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 17.0)
        g.glViewport(1, 2, 30, 20)
        g.glEnable(g.GL_LIGHTING)
        return [g.glGetFloatv(g.GL_MODELVIEW_MATRIX), g.glGetDoublev(g.GL_PROJECTION_MATRIX),
                g.glGetIntegerv(g.GL_VIEWPORT), g.glGetIntegerv(g.GL_MAX_LIGHTS),
                g.glGetIntegerv(g.GL_MODELVIEW_STACK_DEPTH),
                g.glGetIntegerv(g.GL_MAX_MODELVIEW_STACK_DEPTH),
                g.glGetBooleanv(g.GL_LIGHTING), g.glIsEnabled(g.GL_LIGHTING),
                g.glIsEnabled(g.GL_DEPTH_TEST),
                g.glGetLightfv(g.GL_LIGHT0, g.GL_POSITION),
                g.glGetLightfv(g.GL_LIGHT0, g.GL_SPOT_DIRECTION),
                g.glGetLightfv(g.GL_LIGHT0, g.GL_DIFFUSE),
                g.glGetMaterialfv(g.GL_FRONT, g.GL_DIFFUSE),
                g.glGetMaterialfv(g.GL_FRONT, g.GL_SHININESS),
                g.glGetFloatv(g.GL_LIGHT_MODEL_AMBIENT), g.glGetIntegerv(g.GL_SHADE_MODEL),
                g.glGetError()]
    mesa, ours = on_both(program)
    for m, o in zip(mesa, ours, strict=True):
        assert np.allclose(np.asarray(m, dtype=float), np.asarray(o, dtype=float), atol=1e-6)
        assert np.asarray(m).shape == np.asarray(o).shape


def test_read_pixels_returns_what_pyopengl_returns():
    def program(g):
        g.glClearColor(0.2, 0.4, 0.6, 0.8)
        g.glClearDepth(0.3)
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        return [g.glReadPixels(0, 0, 5, 3, g.GL_RGB, g.GL_UNSIGNED_BYTE),
                g.glReadPixels(0, 0, 5, 3, g.GL_RGBA, g.GL_UNSIGNED_BYTE),
                g.glReadPixels(0, 0, 5, 3, g.GL_DEPTH_COMPONENT, g.GL_FLOAT),
                g.glReadPixels(1, 1, 4, 2, g.GL_RGBA, g.GL_FLOAT)]
    mesa, ours = on_both(program)
    for m, o in zip(mesa, ours, strict=True):
        assert type(m) is type(o)
        if isinstance(m, bytes):
            assert m == o
        else:
            assert m.shape == o.shape and m.dtype == o.dtype
            assert np.allclose(m, o, atol=1e-7)


def test_get_string_names_the_renderer():
    gl.Context(4, 4)
    assert b"phong" in gl.glGetString(gl.GL_RENDERER)
    assert isinstance(gl.glGetString(gl.GL_VERSION), bytes)


# --------------------------------------------------------------------------- lists and arrays
def test_display_lists_nest_compile_and_execute_and_delete():
    ctx = gl.Context(16, 16)
    base = gl.glGenLists(3)
    assert base >= 1 and all(gl.glIsList(base + k) for k in range(3))
    gl.glNewList(base, gl.GL_COMPILE)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1, 0, 0)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glEndList()
    assert (ctx.color == 0).all()  # GL_COMPILE draws nothing
    gl.glNewList(base + 1, gl.GL_COMPILE_AND_EXECUTE)
    gl.glColor3f(0, 1, 0)  # recorded and executed
    gl.glEndList()
    assert (gl.glGetFloatv(gl.GL_CURRENT_COLOR) == (0, 1, 0, 1)).all()
    gl.glNewList(base + 2, gl.GL_COMPILE)
    gl.glCallList(base)
    gl.glEndList()
    gl.glCallList(base + 2)
    gl.glFinish()
    assert (ctx.color[..., 0] == 255).all()  # the inner list drew its red quad
    gl.glDeleteLists(base, 3)
    assert not gl.glIsList(base)


def test_client_arrays_are_read_at_draw_time():
    ctx = gl.Context(8, 8)
    p = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], dtype=np.float32)
    c = np.zeros((4, 3), dtype=np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, p)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, c)
    c[:] = (0.0, 0.0, 1.0)  # changed after the pointer call, before the draw
    gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_INT, [0, 1, 2, 0, 2, 3])
    gl.glFinish()
    assert (ctx.color[..., 2] == 255).all() and (ctx.color[..., 0] == 0).all()


def test_interleaved_arrays_with_a_stride():
    ctx = gl.Context(8, 8)
    data = np.zeros((4, 6), dtype=np.float32)
    data[:, :3] = [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]
    data[:, 3:] = (1.0, 0.5, 0.0)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 24, data)
    gl.glColorPointer(3, gl.GL_FLOAT, 24, data.reshape(-1)[3:])  # the same memory, offset
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)
    gl.glFinish()
    assert (ctx.color[..., :3] == (255, 128, 0)).all()


def test_image_is_top_row_first():
    ctx = gl.Context(4, 2)
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.gluOrtho2D(0, 4, 0, 2)
    gl.glColor3f(1, 1, 1)
    gl.glBegin(gl.GL_QUADS)  # the bottom row only
    for x, y in ((0, 0), (4, 0), (4, 1), (0, 1)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    img = ctx.image()
    assert (img.rgb[1] == 1.0).all() and (img.rgb[0] == 0.0).all()


def test_the_oracle_is_mesa_llvmpipe_and_we_are_not():
    mesa, ours = on_both(lambda g: g.glGetString(g.GL_RENDERER))
    assert b"llvmpipe" in mesa and b"phong" in ours


def test_matrix_functions_match_mesa():
    def program(g):
        out = []
        g.glMatrixMode(g.GL_PROJECTION)
        for setup in (lambda: g.gluPerspective(50.0, 1.5, 0.3, 40.0),
                      lambda: g.glFrustum(-1.0, 2.0, -0.5, 0.7, 0.8, 30.0),
                      lambda: g.glOrtho(-3.0, 1.0, -2.0, 4.0, -5.0, 9.0),
                      lambda: g.gluOrtho2D(0.0, 640.0, 0.0, 480.0)):
            g.glLoadIdentity()
            setup()
            out.append(g.glGetDoublev(g.GL_PROJECTION_MATRIX))
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glLoadIdentity()
        g.gluLookAt(3.0, 2.0, 5.0, 0.5, 0.0, -1.0, 0.1, 1.0, 0.0)
        g.glRotatef(33.0, 0.3, -1.0, 0.5)
        g.glScalef(1.5, 0.5, 2.0)
        g.glTranslated(-1.0, 2.0, 0.25)
        m = g.glGetDoublev(g.GL_MODELVIEW_MATRIX)
        g.glMultMatrixd(m)
        g.glPushMatrix()
        g.glLoadMatrixf(m)
        out += [m, g.glGetDoublev(g.GL_MODELVIEW_MATRIX)]
        g.glPopMatrix()
        out.append(g.glGetDoublev(g.GL_MODELVIEW_MATRIX))
        return out
    mesa, ours = on_both(program)
    for m, o in zip(mesa, ours, strict=True):
        assert np.allclose(m, o, rtol=1e-5, atol=1e-6)


def test_short_vectors_are_completed():
    gl.Context(4, 4)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [0.5, 0.5, 0.5])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, np.array([0.1, 0.2, 0.3]))
    assert np.allclose(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_POSITION), (1, 2, 3, 1))
    assert np.allclose(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE), (0.5, 0.5, 0.5, 1))
    assert np.allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE), (0.1, 0.2, 0.3, 1))


@pytest.mark.parametrize("name,shown", [
    ("glLightfv", "(light, pname, params)"), ("glTranslatef", "(x, y, z)"),
    ("glColor3f", "(red, green, blue)"), ("glColor4ub", "(red, green, blue, alpha)"),
    ("glVertex3f", "(x, y, z)"), ("glNormal3f", "(nx, ny, nz)"),
    ("gluSphere", "(quad, radius, slices, stacks)"), ("glutSolidTeapot", "(size)"),
])
def test_help_shows_gls_signature_without_the_context(name, shown):
    import inspect

    assert str(inspect.signature(getattr(gl, name))) == shown


def test_a_display_list_keeps_the_values_its_pointers_held_when_compiled():
    """GL copies a pointer argument when it compiles the call: editing the caller's arrays
    after glEndList changes nothing the list does (lights, materials, matrices, vertices)."""

    def program(g):
        pos = np.array([0.0, 0.0, 1.0, 0.0], dtype=np.float32)
        diffuse = [0.9, 0.2, 0.1, 1.0]
        matrix = np.eye(4, dtype=np.float64)
        normal = [0.0, 0.0, 1.0]
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        g.glNewList(1, g.GL_COMPILE)
        g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, pos)
        g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_DIFFUSE, diffuse)
        g.glLoadMatrixd(matrix)
        g.glBegin(g.GL_QUADS)
        g.glNormal3fv(normal)
        for x, y in ((-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8)):
            g.glVertex3fv([x, y, 0.0])
        g.glEnd()
        g.glEndList()
        pos[:] = (0.0, 0.0, -1.0, 0.0)  # would light the back: black
        diffuse[0] = 0.0
        matrix[0, 0] = 0.1
        normal[2] = -1.0
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        g.glCallList(1)
        g.glFinish()
        data = g.glReadPixels(0, 0, 32, 24, g.GL_RGB, g.GL_UNSIGNED_BYTE)
        raw = np.frombuffer(data, np.uint8) if isinstance(data, bytes) else np.asarray(data)
        return raw.astype(np.uint8).reshape(24, 32, 3)

    mesa, ours = on_both(program)
    assert mesa[12, 16, 0] > 150 and mesa[12, 3].any()  # compiled values: lit red, wide
    assert np.abs(mesa.astype(int) - ours.astype(int)).max() <= 1


def test_draw_elements_lights_only_the_vertices_its_indices_reach():
    """A strip of 64 indices into a 4096-vertex array (a height field's row) goes through
    the vertex stage with its own vertices only: the pixels are those of the same strip
    drawn from an array of just those vertices (flat and smooth, lit, colour arrays)."""
    from phong import gl

    rng = np.random.default_rng(3)
    n = 64
    x = np.linspace(-1, 1, n)
    gx, gy = np.meshgrid(x, x)
    p = np.stack([gx, gy, 0.2 * np.sin(3 * gx)], -1).reshape(-1, 3).astype(np.float32)
    nrm = rng.normal(size=(n * n, 3)).astype(np.float32) + [0, 0, 2]
    col = rng.uniform(0, 1, (n * n, 4)).astype(np.float32)
    rows = [np.stack([np.arange(n) + r * n, np.arange(n) + (r + 1) * n], 1).reshape(-1)
            .astype(np.uint32) for r in range(0, n - 1, 7)]

    def frame(shade, compact):
        ctx = gl.Context(48, 48)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glShadeModel(shade)
        for kind in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_COLOR_ARRAY):
            gl.glEnableClientState(kind)
        for idx in rows:
            if compact:  # the strip's own vertices, in an array of their own
                used, remap = np.unique(idx, return_inverse=True)
                vp, vn, vc, vi = p[used], nrm[used], col[used], remap.astype(np.uint32)
            else:
                vp, vn, vc, vi = p, nrm, col, idx
            gl.glVertexPointer(3, gl.GL_FLOAT, 0, vp)
            gl.glNormalPointer(gl.GL_FLOAT, 0, vn)
            gl.glColorPointer(4, gl.GL_FLOAT, 0, vc)
            gl.glDrawElements(gl.GL_TRIANGLE_STRIP, vi.size, gl.GL_UNSIGNED_INT, vi)
        gl.glFinish()
        return ctx.image().rgb.copy()

    for shade in (gl.GL_SMOOTH, gl.GL_FLAT):
        whole = frame(shade, compact=False)
        assert (whole > 0).any()
        np.testing.assert_array_equal(whole, frame(shade, compact=True))
