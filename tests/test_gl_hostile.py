"""phong.gl never crashes the process (issue 7): arguments are checked at the call as
PyOpenGL's ctypes checks them, every index a draw reads is range-checked, GL's limits are
kept, and random programs with hostile arguments end in a PhongError or an image."""

from __future__ import annotations

import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pytest
from gl.mesa import run_mesa
from test_gl_api import on_both
from test_gl_conformance import require_mesa

from phong import gl
from phong.errors import InputError, ResourceError
from phong.gl import GLArgumentError

DRIVER = Path(__file__).resolve().parent / "hostile" / "driver.py"

# (call, arguments, what the message says); PyOpenGL raises ctypes.ArgumentError or TypeError
# for each of the first ten too (checked on Mesa below)
WRONG = [
    ("glVertex3f", ("a", 0, 0), "x is 'a'"),
    ("glTranslatef", ("1", 0, 0), "x is '1' .str.; expected a number"),
    ("glColor3f", (None, 0, 0), "red is None"),
    ("glEnable", (1.5,), "cap is 1.5 .float.; expected an integer"),
    ("glRotatef", (10**400, 0, 0, 1), "angle is 1000"),
    ("glNormal3f", (1j, 0, 0), "nx is 1j"),
    ("glBegin", (), r"takes 1 argument \(mode\), 0 given"),
    ("glScalef", (1, 2), r"takes 3 arguments \(x, y, z\), 2 given"),
    ("glViewport", (0, 0, 1.5, 2), "width is 1.5"),
    ("glCallList", (1.0,), "list is 1.0"),
    # PyOpenGL passes these to C, which reads garbage or NULL
    ("glLightfv", (gl.GL_LIGHT0, gl.GL_POSITION, "abc"), "params is 'abc'"),
    ("glMaterialfv", (gl.GL_FRONT, gl.GL_DIFFUSE, None), "params is None"),
    ("glLoadMatrixf", (list(range(15)),), "m holds 15 numbers; expected at least 16"),
    ("gluSphere", (None, 1.0, 8, 8), "expected a GLUquadric"),
    ("glVertexPointer", (3, gl.GL_FLOAT, 0, "abc"), "pointer is 'abc'"),
    ("glDrawElements", (gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, None), "indices is None"),
]


@pytest.mark.parametrize("call,args,match", WRONG, ids=[w[0] + str(i) for i, w in
                                                          enumerate(WRONG)])
def test_wrong_arguments_raise_at_the_call_and_change_nothing(call, args, match):
    gl.Context(4, 4, strict=True)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glEnd()
    before = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX).copy()
    with pytest.raises(GLArgumentError, match=match) as e:
        getattr(gl, call)(*args)
    assert isinstance(e.value, TypeError)  # as PyOpenGL's ArgumentError is
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert (gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX) == before).all()


def test_pyopengl_refuses_the_same_arguments_at_the_call():
    require_mesa()
    outcomes = []

    def program(g):
        for call, args, _ in WRONG[:10]:
            try:
                getattr(g, call)(*args)
                outcomes.append((call, "accepted"))
            except (TypeError, ValueError) as e:  # ctypes.ArgumentError is an Exception
                outcomes.append((call, type(e).__name__))
            except Exception as e:  # noqa: BLE001 (ArgumentError)
                outcomes.append((call, type(e).__name__))

    run_mesa(program, 8, 8)
    assert all(o != "accepted" for _, o in outcomes), outcomes


def test_a_bad_vertex_inside_glbegin_adds_nothing():
    gl.Context(8, 8)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(-1.0, -1.0)
    with pytest.raises(GLArgumentError):
        gl.glVertex2f("1", 0.0)
    gl.glVertex2f(1.0, -1.0)
    gl.glVertex2f(0.0, 1.0)
    gl.glEnd()
    img = np.frombuffer(gl.glReadPixels(0, 0, 8, 8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE), np.uint8)
    assert img.max() == 255  # the three good vertices made the triangle


def test_numpy_scalars_and_bools_are_numbers_as_in_ctypes():
    gl.Context(8, 8, strict=True)
    gl.glTranslatef(np.float32(1.0), np.int64(2), True)
    gl.glEnable(np.uint32(gl.GL_LIGHTING))
    assert gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)[3, :3].tolist() == [1.0, 2.0, 1.0]
    assert gl.glIsEnabled(gl.GL_LIGHTING)


# --------------------------------------------------------------------------- indices
def _triangle_arrays():
    v = np.array([[-1, -1, 0], [1, -1, 0], [0, 1, 0]], dtype=np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    return v


@pytest.mark.parametrize("indices,code", [
    (np.array([0, 1, -1], dtype=np.int32), "GL_INVALID_OPERATION"),  # 4294967295 in C
    (np.array([0, 1, 2**31], dtype=np.uint32), "GL_INVALID_OPERATION"),
    (np.array([0, 1, 3], dtype=np.uint32), "GL_INVALID_OPERATION"),
    (np.array([0, 1], dtype=np.uint32), "GL_INVALID_OPERATION"),  # fewer than count
])
def test_draw_elements_never_reads_past_the_arrays(indices, code):
    ctx = gl.Context(16, 16)
    _triangle_arrays()
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, indices)
    assert gl.glGetError() == getattr(gl, code)
    gl.glFinish()
    assert ctx.color.max() == 0  # nothing drawn


def test_draw_elements_negative_count_and_float_indices():
    gl.Context(16, 16)
    _triangle_arrays()
    gl.glDrawElements(gl.GL_TRIANGLES, -3, gl.GL_UNSIGNED_INT, np.arange(3, dtype=np.uint32))
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    with pytest.raises(GLArgumentError, match="integers"):
        gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, np.arange(3.0))


def test_draw_elements_reads_indices_as_their_declared_type_as_mesa_does():
    """An int32 array passed as GL_UNSIGNED_BYTE is read byte by byte: (0, 0, 0, 0, 1, 0, ...)
    on a little-endian machine; bytes are read as they are."""
    def program(g):
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        v = np.array([[-1, -1, 0], [1, -1, 0], [0, 1, 0], [1, 1, 0]], dtype=np.float32)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glVertexPointer(3, g.GL_FLOAT, 0, v)
        g.glDrawElements(g.GL_TRIANGLES, 3, g.GL_UNSIGNED_SHORT, bytes([0, 0, 1, 0, 3, 0]))
        g.glDrawElements(g.GL_TRIANGLES, 3, g.GL_UNSIGNED_BYTE,
                         np.array([2, 1, 0], dtype=np.int32))  # bytes 2, 0, 0
        return np.frombuffer(g.glReadPixels(0, 0, 32, 24, g.GL_RGB, g.GL_UNSIGNED_BYTE),
                             np.uint8), int(g.glGetError())

    (mesa, mesa_err), (ours, our_err) = on_both(program)
    assert our_err == mesa_err == 0
    assert np.abs(mesa.astype(int) - ours).max() <= 1 and ours.max() == 255


# --------------------------------------------------------------------------- limits
def test_contexts_beyond_gl_max_viewport_are_refused():
    with pytest.raises(InputError, match="16384"):
        gl.Context(16385, 16)
    with pytest.raises(InputError):
        gl.Context(0, 16)


def test_a_context_that_would_not_fit_in_memory_is_a_resource_error(monkeypatch):
    import phong.raster.request as request

    monkeypatch.setattr(request, "available_bytes", lambda: 1 << 20)
    t = time.perf_counter()
    with pytest.raises(ResourceError, match="GiB"):
        gl.Context(4096, 4096)
    assert time.perf_counter() - t < 1.0  # refused up front, not after allocating


def test_viewport_is_clamped_to_gl_max_viewport_dims_as_in_mesa():
    def program(g):
        g.glViewport(-100000, 5, 10**6, 10**6)
        return [int(x) for x in g.glGetIntegerv(g.GL_VIEWPORT)], \
            [int(x) for x in g.glGetIntegerv(g.GL_MAX_VIEWPORT_DIMS)]

    mesa, ours = on_both(program)
    assert ours == mesa


def test_read_pixels_partly_outside_reads_the_inside_and_refuses_what_cannot_fit(monkeypatch):
    def program(g):
        g.glClearColor(0.2, 0.4, 0.6, 1.0)
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        a = np.frombuffer(g.glReadPixels(-3, 20, 8, 8, g.GL_RGBA, g.GL_UNSIGNED_BYTE),
                          np.uint8).reshape(8, 8, 4)
        return a[:4, 3:].copy()  # rows 20..23, columns 0..4: the part inside

    mesa, ours = on_both(program)
    assert (mesa == ours).all() and (ours[..., 0] == 51).all()
    import phong.raster.request as request

    monkeypatch.setattr(request, "available_bytes", lambda: 1 << 20)
    with pytest.raises(ResourceError, match="glReadPixels"):
        gl.glReadPixels(0, 0, 2**30, 2**30, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)


def test_nan_clear_colour_clamps_to_zero_as_in_mesa_and_warns_nothing():
    def program(g):
        g.glClearColor(float("nan"), 0.5, 2.0, -1.0)
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        return np.frombuffer(g.glReadPixels(0, 0, 1, 1, g.GL_RGBA, g.GL_UNSIGNED_BYTE),
                             np.uint8).tolist()

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        mesa, ours = on_both(program)
    assert ours == mesa == [0, 128, 255, 0]


def test_glut_solid_with_a_negative_count_is_an_input_error_not_a_crash():
    gl.Context(8, 8)
    with pytest.raises(InputError, match="slices is -2"):
        gl.glutSolidSphere(1.0, -2, 8)
    with pytest.raises(InputError, match="slices is -1"):
        gl.glutSolidCone(1.0, 1.0, -1, 3)
    gl.glutSolidTorus(0.2, 1.0, -3, 8)  # freeglut draws nothing for sides < 2: nor do we
    gl.glFinish()


# --------------------------------------------------------------------------- display lists
def test_display_lists_by_type_and_base_as_in_mesa():
    def program(g):
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        base = g.glGenLists(300)
        for k, (x, color) in enumerate([(-0.9, (1, 0, 0)), (-0.3, (0, 1, 0)),
                                        (0.3, (0, 0, 1))]):
            g.glNewList(base + 257 * k, g.GL_COMPILE)  # 257 = 0x0101: two bytes (1, 1)
            g.glColor3f(*color)
            g.glRectf(x, -0.5, x + 0.5, 0.5)
            g.glEndList()
        g.glListBase(base)
        g.glCallLists(2, g.GL_2_BYTES, bytes([0, 0, 1, 1]))        # lists base, base + 257
        g.glListBase(base + 514)
        g.glCallLists(1, g.GL_FLOAT, np.array([0.7], np.float32))  # (GLint) 0.7 = 0
        g.glListBase(0)
        state = [int(g.glIsList(base)), int(g.glIsList(base + 299)), int(g.glIsList(base + 300)),
                 int(g.glGetIntegerv(g.GL_LIST_BASE))]
        g.glDeleteLists(base + 1, 298)
        state += [int(g.glIsList(base)), int(g.glIsList(base + 1)), int(g.glIsList(base + 299)),
                  int(g.glGenLists(2)), int(g.glGetError())]
        pixels = np.frombuffer(g.glReadPixels(0, 0, 32, 24, g.GL_RGB, g.GL_UNSIGNED_BYTE),
                               np.uint8)
        return state, pixels

    (mesa_state, mesa), (state, ours) = on_both(program)
    assert state == mesa_state
    assert np.abs(mesa.astype(int) - ours).max() <= 1
    assert {tuple(p) for p in ours.reshape(-1, 3)} >= {(255, 0, 0), (0, 255, 0), (0, 0, 255)}


def test_huge_list_ranges_cost_nothing():
    gl.Context(4, 4)
    t = time.perf_counter()
    first = gl.glGenLists(2**31 - 1)
    assert first == 1 and gl.glIsList(2**31 - 1) and not gl.glIsList(2**31)
    assert gl.glGenLists(2**31 - 1) == 0  # Mesa's names end at 2^32 - 3: 0, and no error
    assert gl.glGenLists(2**30) == 2**31  # the lowest free block
    gl.glDeleteLists(1, 2**31 - 1)
    assert not gl.glIsList(5) and gl.glIsList(2**31)
    assert gl.glGenLists(10) == 3 * 2**30  # past the largest name used, as Mesa
    gl.glCallLists(3, gl.GL_UNSIGNED_INT, np.array([1, 2], np.uint32))
    assert gl.glGetError() == gl.GL_INVALID_OPERATION  # fewer names than n: none called
    gl.glCallLists(-1, gl.GL_UNSIGNED_INT, np.array([1], np.uint32))
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    gl.glCallLists(1, gl.GL_DOUBLE, np.array([1.0]))
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    gl.glCallLists([1, 2, 3])  # PyOpenGL's one-argument form
    gl.glCallLists(b"\x01\x02")
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert time.perf_counter() - t < 1.0


# --------------------------------------------------------------------------- random programs
@pytest.mark.parametrize("target,examples,seed", [("gl", 150, 11), ("gl_arrays", 150, 12),
                                                  ("scene", 200, 13), ("pictures", 200, 14)])
def test_random_hostile_programs_never_crash(target, examples, seed):
    """tests/hostile/driver.py in a subprocess: a segfault or an abort ends it with a signal,
    which fails here with the example it was running."""
    run = subprocess.run([sys.executable, str(DRIVER), target, str(examples), str(seed)],
                         capture_output=True, text=True, timeout=600)
    tail = run.stderr[-4000:]
    assert run.returncode == 0, f"exit {run.returncode}:\n{tail}"
    assert "examples passed" in run.stdout


def test_infinite_and_huge_matrices_draw_nothing_and_warn_nothing():
    gl.Context(8, 8)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for setup in (lambda: gl.glScalef(1e300, 1e300, 1e300),
                      lambda: gl.glTranslatef(float("inf"), 0.0, 0.0),
                      lambda: gl.glRotatef(float("nan"), 0.0, 0.0, 1.0),
                      lambda: gl.glMultMatrixf([float("inf")] * 16)):
            gl.glPushMatrix()
            setup()
            gl.glRectf(129.0, float("inf"), 2.7, 2.9)
            gl.glutSolidTeapot(1.0)
            gl.glPopMatrix()
        gl.glFinish()
