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
from phong.errors import PhongError, PhongWarning, ResourceError
from phong.gl import GLArgumentError, context
from phong.gl.glut import windows
from phong.raster import request

# the calls under test include undrawn commands, which warn once per context by design
pytestmark = pytest.mark.filterwarnings(
    "ignore:.*not implemented by phong.gl:phong.errors.PhongWarning")

HOSTILE = Path(__file__).resolve().parent / "hostile"
DRIVER = HOSTILE / "driver.py"
# the commands whose fixes the sweep found, and a spread of the rest: every 23rd function
REGRESSIONS = ["glEnable", "glLightfv", "glLoadMatrixf", "glLoadTransposeMatrixf",
               "glMultTransposeMatrixd", "glVertex3fv", "glNormal3bv", "glColor4ubv",
               "glRectfv", "glMultiDrawArrays", "glGetLightiv", "glGetMaterialiv",
               "gluPickMatrix", "gluUnProject4", "gluProject", "gluQuadricCallback",
               "glPopAttrib", "glPopClientAttrib", "glLineWidth", "glPointSize",
               "glDeleteTextures", "glDeleteBuffers", "glDeleteQueries", "glGenTextures",
               "glGenBuffers", "glGenQueries", "glutDestroyWindow", "glutSolidSierpinskiSponge",
               "glutWireSierpinskiSponge", "glCallLists", "glInterleavedArrays", "gluDisk",
               "gluPartialDisk"]


# defects the sweep found that are not fixed yet: the full sweep reports them; the CI sample
# leaves them out until they are fixed
KNOWN: dict[str, str] = {}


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


# ------------------------------------------------- names, windows, sponges, lists, disks
def _state(ctx) -> dict:
    return {k: repr(v) for k, v in vars(ctx).items() if k not in ("warned", "error_flag")}


@pytest.mark.parametrize("call", ["glDeleteTextures", "glDeleteBuffers", "glDeleteQueries"])
@pytest.mark.parametrize("names", [None, [None], ["a"], np.array(["1"]), 1j, [1j],
                                   np.ones(2, np.complex64), np.zeros(2, "M8[s]"), object(),
                                   _LongSequence(), [[1, 2], [3]]])
def test_deleting_names_that_are_not_numbers_is_refused_before_anything_changes(call, names):
    ctx = gl.Context(4, 4)
    gen = getattr(gl, call.replace("Delete", "Gen"))
    gen(3)
    gl.glNewList(1, gl.GL_COMPILE_AND_EXECUTE)
    before = _state(ctx)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no NumPy warning (ComplexWarning, casts) either
        warnings.simplefilter("ignore", PhongWarning)
        with pytest.raises(GLArgumentError, match=call):
            getattr(gl, call)(names)
        with pytest.raises(GLArgumentError, match=call):
            getattr(gl, call)(1, names)
    assert _state(ctx) == before  # nothing deleted, nothing compiled


NAME_CALLS = {"Textures": ("glGenTextures", "glDeleteTextures", "glIsTexture"),
              "Buffers": ("glGenBuffers", "glDeleteBuffers", "glIsBuffer"),
              "Queries": ("glGenQueries", "glDeleteQueries", "glIsQuery")}


@pytest.mark.parametrize("kind", list(NAME_CALLS))
def test_deleting_names_reads_n_glsizei_then_n_gluints(kind, monkeypatch):
    ctx = gl.Context(4, 4)
    gen, delete, is_ = (getattr(gl, c) for c in NAME_CALLS[kind])
    gen(6)
    if kind == "Textures":  # a texture name names a texture once bound (as in Mesa)
        for k in range(1, 7):
            gl.glBindTexture(gl.GL_TEXTURE_2D, k)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 0)
    delete([2.9, float("inf"), float("nan"), -1e300])  # 2.9 is name 2; the rest are none
    assert [int(is_(k)) for k in range(1, 8)] == [1, 0, 1, 1, 1, 1, 0]
    delete(1, np.array([3, 4], np.uint8))  # only the first n
    assert int(is_(3)) == 0 and int(is_(4)) == 1
    t = time.perf_counter()
    delete(np.broadcast_to(np.uint32(4), (2**33,)))  # its size wraps to n = 0: nothing
    delete(2**20, np.broadcast_to(np.uint32(5), (2**33,)))  # the first 2^20 only
    assert time.perf_counter() - t < 1.0 and int(is_(4)) == 1 and int(is_(5)) == 0
    before = _state(ctx)
    delete(-1, [4])
    assert gl.glGetError() == gl.GL_INVALID_VALUE and _state(ctx) == before
    with pytest.raises(GLArgumentError, match="holds 1 names; n is 2"):
        delete(2, [4])
    with pytest.raises(GLArgumentError, match="n is 1.5"):
        delete(1.5, [4])
    monkeypatch.setattr(request, "available_bytes", lambda: 1 << 30)
    with pytest.raises(ResourceError, match=r"\(2147483647\) needs about 64.0 GiB"):
        delete(2**31 - 1, np.broadcast_to(np.uint32(4), (2**33,)))
    assert _state(ctx) == before and int(is_(4)) == 1
    delete(np.uint32(4))
    assert int(is_(4)) == 0


@pytest.mark.parametrize("call", ["glDeleteTextures", "glGenTextures", "glIsTexture"])
def test_name_commands_are_executed_not_compiled(call):
    """GL 2.1 §5.4: glGen*, glDelete*, glIs* run at once inside glNewList."""
    ctx = gl.Context(4, 4)
    gl.glNewList(1, gl.GL_COMPILE)
    getattr(gl, call)(1)
    gl.glEndList()
    assert ctx.lists[1] == []


@pytest.mark.parametrize("kind", list(NAME_CALLS))
def test_generating_names_wraps_n_to_a_glsizei_and_keeps_names_as_blocks(kind, monkeypatch):
    ctx = gl.Context(4, 4)
    call = NAME_CALLS[kind][0]
    gen, delete = getattr(gl, call), getattr(gl, NAME_CALLS[kind][1])
    assert gen(4294967295) is None and gl.glGetError() == gl.GL_INVALID_VALUE  # n is -1
    t = time.perf_counter()
    names = gen(2**24)
    assert time.perf_counter() - t < 1.0
    assert names.dtype == np.uint32 and names[0] == 1 and names[-1] == 2**24
    assert ctx.other[kind].starts.size == 1  # one block, not a set of 2^24 names
    delete(np.arange(1, 2**20, 2))  # every odd name of the first 2^20
    assert ctx.other[kind].starts.size == 2**19  # [2, 3), [4, 5), ..., [2^20, 2^24 + 1)
    assert int(gen(1)) == 2**24 + 1  # past the largest name made, as Mesa
    monkeypatch.setattr(request, "available_bytes", lambda: 1 << 30)
    before = _state(ctx)
    with pytest.raises(ResourceError, match=rf"{call}\(2147483647\) needs about 8.0 GiB"):
        gen(2**31 - 1)
    assert _state(ctx) == before


def test_generating_names_when_none_are_left_is_gl_out_of_memory():
    """Past the largest name, then the first gap that holds n names, as Mesa's
    _mesa_HashFindFreeKeyBlock; none: GL_OUT_OF_MEMORY, nothing changed."""
    ctx = gl.Context(4, 4)
    gl.glGenTextures(5)
    names = ctx.other["Textures"]
    names.add(100, 2**32 - 2 - 3 - 100)  # in use up to 3 before the last name
    assert list(gl.glGenTextures(50)[[0, -1]]) == [6, 55]
    before = _state(ctx)
    assert gl.glGenTextures(45) is None
    assert gl.glGetError() == gl.GL_OUT_OF_MEMORY and _state(ctx) == before
    assert list(gl.glGenTextures(44)[[0, -1]]) == [56, 99]


@pytest.fixture
def glut_windows():
    saved = context._current
    yield
    for wid in list(windows.STATE.windows):
        gl.glutDestroyWindow(wid)
    context._current = saved


@pytest.mark.parametrize("bad", [1j, "1", "1.0", b"\x01", [1], [], {},
                                 np.array([1, 2]), float("inf"), 1.5, object(), 2**70])
def test_destroy_window_refuses_what_is_no_window_id(bad, glut_windows):
    wid = gl.glutCreateWindow(b"w")
    with pytest.raises(GLArgumentError, match="glutDestroyWindow: window is"):
        gl.glutDestroyWindow(bad)
    assert gl.glutGetWindow() == wid and wid in windows.STATE.windows


@pytest.mark.filterwarnings("ignore:glutCreateSubWindow")
def test_destroying_the_current_window_leaves_no_current_context(glut_windows):
    """freeglut's fgAddToWindowDestroyList: the current window becomes none (glutGetWindow()
    is 0) and its context is no longer current, so GL calls say there is none."""
    first = gl.glutCreateWindow(b"first")
    second = gl.glutCreateWindow(b"second")
    child = gl.glutCreateSubWindow(second, 0, 0, 8, 8)
    gl.glutSetWindow(first)
    gl.glutDestroyWindow(second)  # another window: the current one stays, its children go
    assert gl.glutGetWindow() == first and gl.current() is windows.STATE.windows[first].ctx
    assert second not in windows.STATE.windows and child not in windows.STATE.windows
    gl.glutDestroyWindow(2**32 + first)  # wrapped to the int ctypes passes: the first window
    assert gl.glutGetWindow() == 0 and not windows.STATE.windows
    with pytest.raises(PhongError, match="no current phong.gl context"):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    with pytest.raises(PhongError, match="no current phong.gl context"):
        gl.glutSolidCube(1.0)
    gl.glutDestroyWindow(first)  # no such window any more: ignored, as freeglut does


@pytest.mark.parametrize("call", ["glutSolidSierpinskiSponge", "glutWireSierpinskiSponge"])
@pytest.mark.parametrize("offset", ["abc", b"\x00\x01\x02", [1.0, 2.0], np.array([]), None,
                                    _LongSequence(), np.ones(3, np.complex64)])
def test_a_bad_sponge_offset_is_refused_before_anything_changes(call, offset):
    ctx = gl.Context(4, 4)
    for mode in (gl.GL_COMPILE, gl.GL_COMPILE_AND_EXECUTE):
        gl.glNewList(1, mode)
        before = _state(ctx)
        with pytest.raises(GLArgumentError, match=f"{call}: offset"):
            getattr(gl, call)(1, offset, 1.0)
        assert _state(ctx) == before
        gl.glEndList()


def test_a_compiled_sponge_keeps_the_offset_it_was_given():
    ctx = gl.Context(4, 4)
    offset = [0.0, 0.0, 0.0]
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glutSolidSierpinskiSponge(0, offset, 1.0)
    gl.glEndList()
    offset[0] = 5.0
    assert list(ctx.lists[1][0][1][1]) == [0.0, 0.0, 0.0]


def test_call_lists_of_billions_of_names_that_are_no_lists_is_quick():
    gl.Context(4, 4, strict=True)
    gl.glNewList(3, gl.GL_COMPILE)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glEndList()
    t = time.perf_counter()
    gl.glCallLists(np.broadcast_to(np.uint32(3), (2**33,)))  # its size wraps to 0: nothing
    gl.glCallLists(np.broadcast_to(np.uint32(9), (2**22, 3)))  # 3 * 2^22 names, no list
    gl.glDeleteLists(3, 1)
    gl.glCallLists(np.broadcast_to(np.uint32(3), (2**31 - 1,)))  # no lists: nothing to read
    assert time.perf_counter() - t < 3.0
    assert gl.glGetFloatv(gl.GL_CURRENT_COLOR)[1] == 1.0


def test_call_lists_too_large_for_memory_is_refused(monkeypatch):
    gl.Context(4, 4)
    gl.glNewList(3, gl.GL_COMPILE)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glEndList()
    monkeypatch.setattr(request, "available_bytes", lambda: 1 << 30)
    with pytest.raises(ResourceError, match=r"glCallLists\(2147483647\) needs about"):
        gl.glCallLists(np.broadcast_to(np.uint32(3), (2**31 - 1,)))
    assert gl.glGetFloatv(gl.GL_CURRENT_COLOR)[1] == 1.0


def test_call_lists_reads_the_base_once_as_mesa():
    """Mesa 22's _mesa_CallLists adds the base it read before the first list ran."""
    gl.Context(4, 4)
    for name, body in ((1, lambda: gl.glListBase(10)), (2, lambda: gl.glColor3f(1, 0, 0)),
                       (12, lambda: gl.glColor3f(0, 1, 0))):
        gl.glNewList(name, gl.GL_COMPILE)
        body()
        gl.glEndList()
    gl.glCallLists(np.array([1, 2], np.uint32))
    assert list(gl.glGetFloatv(gl.GL_CURRENT_COLOR)) == [1.0, 0.0, 0.0, 1.0]
    gl.glCallLists([2])  # the next call adds the new base: list 12
    assert list(gl.glGetFloatv(gl.GL_CURRENT_COLOR)) == [0.0, 1.0, 0.0, 1.0]


def test_interleaved_arrays_keep_a_view_of_the_pointer():
    gl.Context(8, 8, strict=True)
    block = np.zeros((2**24, 6), np.float32)  # GL_C3F_V3F: 384 MiB, not copied
    t = time.perf_counter()
    gl.glInterleavedArrays(gl.GL_C3F_V3F, 0, block)
    assert time.perf_counter() - t < 0.05
    block[:3] = [[1, 0, 0, -1, -1, 0], [1, 0, 0, 3, -1, 0], [1, 0, 0, -1, 3, 0]]
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)  # drawn from the edited block, as GL reads it
    pixels = np.frombuffer(gl.glReadPixels(0, 0, 8, 8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE), np.uint8)
    assert (pixels.reshape(-1, 3) == (255, 0, 0)).all()


def test_interleaved_arrays_copy_a_strided_pointer_only_if_it_fits(monkeypatch):
    gl.Context(4, 4)
    monkeypatch.setattr(request, "available_bytes", lambda: 1 << 30)
    before = _state(gl.current())
    with pytest.raises(ResourceError, match="glInterleavedArrays"):
        gl.glInterleavedArrays(gl.GL_V3F, 0, GIANT)
    assert _state(gl.current()) == before
    gl.glInterleavedArrays(gl.GL_V3F, 0, np.arange(18.0, dtype=np.float32)[::2])
    assert gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER)[1] == 2.0


@pytest.mark.parametrize("call", [lambda q: gl.gluDisk(q, 0.0, 1.0, 2, 10**5),
                                  lambda q: gl.gluPartialDisk(q, 0.5, 1.0, 3, 10**5, 0, 90)])
def test_a_disk_of_many_loops_is_drawn_in_one_submission(call):
    """One draw call per loop took ~120 us a loop (12 s for 10^5 loops)."""
    gl.Context(8, 8, strict=True)
    q = gl.gluNewQuadric()
    gl.gluDisk(q, 0.0, 1.0, 2, 3)  # compiled once
    t = time.perf_counter()
    call(q)
    gl.glFinish()
    assert time.perf_counter() - t < 4.0
