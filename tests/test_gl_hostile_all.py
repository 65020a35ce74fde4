"""Every phong.gl function with hostile arguments (tests/hostile/gl_all.py), and the defects
its sweep found, one regression test each.

CI runs a deterministic sample of the functions; `PHONG_HOSTILE_ALL=N` runs every function
with N calls of each kind per setup (`PHONG_HOSTILE_SEEDS=1,2,3` picks the seeds), in
subprocesses that survive a crash or a hang and report the call that caused it.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pytest

from phong import gl
from phong.errors import PhongError
from phong.gl import GLArgumentError, context

HOSTILE = Path(__file__).resolve().parent / "hostile"
DRIVER = HOSTILE / "driver.py"
# the commands whose fixes the sweep found, and a spread of the rest: every 23rd function
REGRESSIONS = ["glEnable", "glLightfv", "glLoadMatrixf", "glLoadTransposeMatrixf",
               "glMultTransposeMatrixd", "glVertex3fv", "glNormal3bv", "glColor4ubv",
               "glRectfv", "glMultiDrawArrays", "glGetLightiv", "glGetMaterialiv",
               "gluPickMatrix", "gluUnProject4", "gluProject", "gluQuadricCallback",
               "glPopAttrib", "glPopClientAttrib", "glLineWidth", "glPointSize"]


# defects the sweep found in files another change owns (undrawn.py, glut/): the full sweep
# reports them; the CI sample leaves them out until they are fixed
KNOWN = {
    "glDeleteTextures": "int() of each name unchecked: TypeError/ValueError/OverflowError "
                        "from undrawn.py; a broadcast array of 2^33 names hangs",
    "glDeleteBuffers": "as glDeleteTextures", "glDeleteQueries": "as glDeleteTextures",
    "glGenTextures": "n not wrapped to GLsizei: 4294967295 allocates 16 GiB (MemoryError)",
    "glGenBuffers": "as glGenTextures", "glGenQueries": "as glGenTextures",
    "glutDestroyWindow": "int(window) unchecked: TypeError/ValueError/OverflowError",
    "glutSolidSierpinskiSponge": "a bad offset is refused after the state changed",
    "glutWireSierpinskiSponge": "as glutSolidSierpinskiSponge",
}


def _sample() -> list[str]:
    sys.path.insert(0, str(HOSTILE))
    try:
        import gl_all
    finally:
        sys.path.remove(str(HOSTILE))
    names = gl_all.functions()
    return sorted((set(REGRESSIONS) | set(names[::23])) - set(KNOWN))


def test_a_sample_of_every_function_takes_hostile_arguments():
    """The driver in a subprocess (a segfault ends it with a signal): each failure is a JSON
    line naming the function, the setup, the arguments and what went wrong."""
    t = time.perf_counter()
    run = subprocess.run([sys.executable, str(DRIVER), "gl_all", "2", "5", ",".join(_sample())],
                         capture_output=True, text=True, timeout=300)
    failures = [line for line in run.stdout.splitlines() if line.startswith("{")]
    assert run.returncode == 0, "\n".join(failures[:20]) or run.stderr[-3000:]
    assert "gl_all:" in run.stdout
    assert time.perf_counter() - t < 60


@pytest.mark.skipif("PHONG_HOSTILE_ALL" not in os.environ,
                    reason="the full sweep: PHONG_HOSTILE_ALL=N (calls per kind and setup)")
def test_every_function_takes_hostile_arguments():
    run = subprocess.run([sys.executable, str(HOSTILE / "gl_all.py"),
                          os.environ["PHONG_HOSTILE_ALL"],
                          *os.environ.get("PHONG_HOSTILE_SEEDS", "1").split(",")],
                         capture_output=True, text=True, timeout=6 * 3600)
    assert run.returncode == 0, run.stdout[-8000:]


# --------------------------------------------------------------------------- regressions
class _Index:
    """An integer type (it has __index__), as ctypes takes for GLfloat too."""

    def __index__(self):
        return 2


class _LongSequence:
    def __len__(self):
        return 2**40

    def __getitem__(self, i):
        return 1.0


GIANT = np.broadcast_to(np.float32(0.5), (2**33,))  # 32 GiB of float32, 4 bytes held


@pytest.mark.parametrize("value", [np.array([1, 2]), np.zeros((2, 2), np.int32),
                                   np.array([], np.int64)])
def test_an_integer_argument_of_several_numbers_is_refused_clearly(value):
    gl.Context(4, 4)
    with pytest.raises(GLArgumentError, match=r"glEnable: cap is .*expected an integer"):
        gl.glEnable(value)


def test_a_sequence_longer_than_memory_is_refused_not_allocated():
    gl.Context(4, 4)
    with pytest.raises(GLArgumentError, match="glLightfv: params is"):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, _LongSequence())


@pytest.mark.parametrize("call", [
    lambda: gl.glLoadMatrixf(GIANT), lambda: gl.glMultMatrixd(GIANT),
    lambda: gl.glLoadTransposeMatrixf(GIANT), lambda: gl.glVertex3fv(GIANT),
    lambda: gl.glNormal3fv(GIANT), lambda: gl.glNormal3bv(GIANT[:2**31]),
    lambda: gl.glColor4fv(GIANT), lambda: gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, GIANT),
    lambda: gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, GIANT),
    lambda: gl.glRectfv(GIANT, GIANT), lambda: gl.gluProject(0.0, 0.0, 0.0, GIANT),
    lambda: gl.gluPickMatrix(1.0, 1.0, 2.0, 2.0, GIANT)])
def test_a_pointer_to_billions_of_numbers_is_read_only_as_far_as_needed(call):
    gl.Context(4, 4)
    t = time.perf_counter()
    call()
    assert time.perf_counter() - t < 1.0


def test_the_matrix_read_from_a_broadcast_array_is_its_first_sixteen_numbers():
    gl.Context(4, 4)
    gl.glLoadMatrixf(np.broadcast_to(np.arange(16.0), (2**20, 16)))
    assert (gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX).reshape(-1) == np.arange(16.0)).all()
    gl.glLoadMatrixf(np.arange(32.0)[::2])  # strided
    assert (gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX).reshape(-1) == np.arange(0, 32, 2)).all()


def test_multi_draw_arrays_takes_glmultidrawarrays_four_arguments():
    gl.Context(4, 4, strict=True)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.zeros((6, 3), np.float32))
    gl.glMultiDrawArrays(gl.GL_TRIANGLES, [0, 3], [3, 3], 2)
    with pytest.raises(GLArgumentError, match=r"takes 4 arguments \(mode, first, count, "
                                              r"drawcount\), 3 given"):
        gl.glMultiDrawArrays([0, 3], [3, 3], 2)


@pytest.mark.parametrize("call", ["glGetLightiv", "glGetMaterialiv"])
def test_integer_getters_refuse_a_third_argument_as_their_float_twins(call):
    gl.Context(4, 4)
    first = gl.GL_LIGHT0 if call == "glGetLightiv" else gl.GL_FRONT
    assert getattr(gl, call)(first, gl.GL_DIFFUSE).shape == (4,)
    with pytest.raises(GLArgumentError, match=rf"{call} takes 2 arguments"):
        getattr(gl, call)(first, gl.GL_DIFFUSE, None)


@pytest.mark.parametrize("call", ["glLoadTransposeMatrixf", "glLoadTransposeMatrixd",
                                  "glMultTransposeMatrixf", "glMultTransposeMatrixd"])
@pytest.mark.parametrize("m,match", [("abc", "m is 'abc'"), (None, "m is None"),
                                     (list(range(15)), "holds 15 numbers; expected at least 16"),
                                     ({}, "m is {}")])
def test_transposed_matrices_are_checked_as_glloadmatrix(call, m, match):
    gl.Context(4, 4)
    with pytest.raises(GLArgumentError, match=match):
        getattr(gl, call)(m)


def test_a_bad_pick_viewport_is_refused_at_the_call_and_not_compiled():
    gl.Context(4, 4)
    gl.glNewList(1, gl.GL_COMPILE)
    with pytest.raises(GLArgumentError, match="gluPickMatrix: viewport"):
        gl.gluPickMatrix(1.0, 1.0, 2.0, 2.0, 2.0)
    gl.glEndList()
    assert gl.current().lists[1] == []


@pytest.mark.parametrize("bad", ["a", None, [1.0]])
def test_unproject4_near_and_far_are_numbers(bad):
    gl.Context(4, 4)
    with pytest.raises(GLArgumentError, match="gluUnProject4"):
        gl.gluUnProject4(1.0, 1.0, 0.5, 1.0, None, None, None, bad, 1.0)
    assert gl.gluUnProject4(1.0, 1.0, 0.5, 1.0, None, None, None, 0.0, 1.0) is not None


@pytest.mark.parametrize("bad", [None, [], "quadric", 3])
def test_quadric_callback_checks_its_quadric(bad):
    with pytest.raises(GLArgumentError, match="gluQuadricCallback: quadric is"):
        gl.gluQuadricCallback(bad, gl.GLU_ERROR, None)
    gl.gluQuadricCallback(gl.gluNewQuadric(), gl.GLU_ERROR, None)


@pytest.mark.parametrize("pop", ["glPopAttrib", "glPopClientAttrib"])
def test_an_attribute_stack_underflow_changes_nothing(pop):
    ctx = gl.Context(4, 4)
    other = dict(ctx.other)
    getattr(gl, pop)()
    assert gl.glGetError() == gl.GL_STACK_UNDERFLOW
    assert ctx.other == other


@pytest.mark.parametrize("call", ["glLineWidth", "glPointSize"])
def test_sizes_of_any_number_type_are_compared_as_floats(call):
    gl.Context(4, 4)
    getattr(gl, call)(_Index())
    getattr(gl, call)(np.array([0.0]))
    assert gl.glGetError() == gl.GL_INVALID_VALUE


def test_with_no_current_context_every_command_says_so():
    """A command before any gl.Context (the driver's "none" setup, for every function)."""
    saved = context._current
    context._current = None
    try:
        for call in (lambda: gl.glVertex3f(0.0, 0.0, 0.0), lambda: gl.glColor3f(1.0, 0, 0),
                     lambda: gl.glNormal3f(0.0, 0.0, 1.0), lambda: gl.glEnable(gl.GL_LIGHTING)):
            with pytest.raises(PhongError, match="no current phong.gl context"):
                call()
    finally:
        context._current = saved


def test_client_arrays_of_billions_of_numbers_are_read_only_as_far_as_drawn():
    gl.Context(4, 4, strict=True)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.broadcast_to(np.float32(0.25), (2**31, 3)))
    t = time.perf_counter()
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT,
                      np.broadcast_to(np.uint32(0), (2**33,)))
    gl.glMultiDrawArrays(gl.GL_TRIANGLES, np.broadcast_to(np.int32(0), (2**33,)),
                         np.broadcast_to(np.int32(3), (2**33,)), 2)
    gl.glCallLists(2, gl.GL_UNSIGNED_INT, np.broadcast_to(np.uint32(5), (2**33,)))
    gl.glFinish()
    assert time.perf_counter() - t < 2.0


@pytest.mark.parametrize("depth", [np.array([0.25]), np.array([[0.25]]), np.float32(0.25)])
def test_clear_depth_of_a_one_number_array(depth):
    ctx = gl.Context(4, 4)
    gl.glClearDepthf(depth)
    assert ctx.clear_depth == 0.25


def test_unproject_refuses_a_matrix_longer_than_memory():
    gl.Context(4, 4)
    with pytest.raises(GLArgumentError, match="gluUnProject4: model is"):
        gl.gluUnProject4(0.0, 0.0, 0.5, 1.0, _LongSequence(), None, None)


@pytest.mark.parametrize("matrix", [np.ones(16, np.complex64), np.array(["a"] * 16)])
def test_unproject_refuses_a_matrix_of_complex_or_text_without_a_numpy_warning(matrix):
    gl.Context(4, 4)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(GLArgumentError, match="gluUnProject4: model is"):
            gl.gluUnProject4(0.0, 0.0, 0.5, 1.0, matrix, None, None)
