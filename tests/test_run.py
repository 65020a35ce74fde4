"""`phong run` (phong.run): unmodified PyOpenGL + GLUT programs, headless.

Small programs written here exercise each part: the OpenGL modules phong.gl serves, GLUT's
loop on its virtual clock (reshape, display, input between frames, timers, idle), the frames
it captures, the outputs, the errors, and the process left as it was. Real programs by
others, compared with Mesa and freeglut frame by frame, are in tests/test_glut_programs.py.
"""

from __future__ import annotations

import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from phong.errors import InputError
from phong.run import ProgramError, parse_keys, parse_mouse, run_program
from phong.run.output import save_frames

HEADER = """
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
LOG = []
"""


def program(tmp_path: Path, body: str, name: str = "prog.py") -> Path:
    path = tmp_path / name
    path.write_text(HEADER + textwrap.dedent(body))
    return path


ANIMATED = """
angle = [0.0]
def display():
    LOG.append(("display", glutGet(GLUT_ELAPSED_TIME)))
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glRotatef(angle[0], 0, 0, 1)
    glColor3f(1.0, 0.5, 0.0)
    glRectf(-0.5, -0.5, 0.5, 0.5)
    glutSwapBuffers()
def reshape(w, h):
    LOG.append(("reshape", w, h))
    glViewport(0, 0, w, h)
def idle():
    angle[0] += 10.0
    glutPostRedisplay()
glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(64, 48)
glutCreateWindow(b"animated")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
LOG.append("after the loop")  # real GLUT never returns: this must not run
"""


def test_an_animated_program_draws_its_frames_on_the_virtual_clock(tmp_path):
    import phong.gl.glut.windows as W

    before = W.STATE
    path = program(tmp_path, ANIMATED + "\nimport builtins; builtins._phong_log = LOG\n")
    result = run_program(path, frames=4, fps=25.0)
    assert result.ended == "frames" and len(result.frames) == 4
    assert all(f.shape == (48, 64, 3) and f.dtype == np.uint8 for f in result.frames)
    # each frame the square turned by 10 degrees: every frame differs from the last
    assert all(not np.array_equal(a, b)
               for a, b in zip(result.frames, result.frames[1:], strict=False))
    assert (result.frames[0][24, 32] == (255, 128, 0)).all()  # the square's centre
    assert W.STATE is before  # GLUT's state put back


def test_reshape_comes_first_and_the_clock_advances_per_frame(tmp_path):
    body = ANIMATED.replace("glutMainLoop()",
                            "import builtins\nbuiltins._log = LOG\nglutMainLoop()")
    path = program(tmp_path, body)
    run_program(path, frames=3, fps=25.0)
    import builtins

    log = builtins._log  # type: ignore[attr-defined]
    del builtins._log  # type: ignore[attr-defined]
    assert log[0] == ("reshape", 64, 48)
    times = [t for kind, *rest in log if kind == "display" for t in rest]
    assert times == [0, 40, 80]  # 1000/25 ms per frame
    assert "after the loop" not in log


def test_size_overrides_the_window_size(tmp_path):
    result = run_program(program(tmp_path, ANIMATED), frames=1, size=(30, 20))
    assert result.frames[0].shape == (20, 30, 3)


def test_python_clocks_follow_the_virtual_clock_and_are_put_back(tmp_path):
    body = """
    import time
    t0 = time.time()
    seen = []
    def display():
        seen.append(round(time.time() - t0, 6))
        time.sleep(0.5)  # advances the virtual clock, returns at once
        glClear(GL_COLOR_BUFFER_BIT)
        glFlush()
        glutPostRedisplay()
    glutInit()
    glutCreateWindow("clock")
    glutDisplayFunc(display)
    import builtins; builtins._seen = seen
    glutMainLoop()
    """
    start = time.perf_counter()
    run_program(program(tmp_path, body), frames=3, fps=10.0)
    assert time.perf_counter() - start < 60  # the sleeps did not wait
    import builtins

    seen = builtins._seen  # type: ignore[attr-defined]
    del builtins._seen  # type: ignore[attr-defined]
    assert seen == [0.0, 0.6, 1.2]  # 0.5 s of sleep + 0.1 s per frame
    assert abs(time.time() - __import__("datetime").datetime.now().timestamp()) < 5


def test_timers_fire_in_order_on_the_virtual_clock(tmp_path):
    body = """
    fired = []
    def on_timer(value):
        fired.append((value, glutGet(GLUT_ELAPSED_TIME)))
        if value < 3:
            glutTimerFunc(100, on_timer, value + 1)
        glutPostRedisplay()
    def display():
        glClear(GL_COLOR_BUFFER_BIT)
        glutSwapBuffers()
    glutInit()
    glutInitDisplayMode(GLUT_DOUBLE)
    glutCreateWindow("timers")
    glutDisplayFunc(display)
    glutTimerFunc(250, on_timer, 1)
    glutTimerFunc(50, lambda v: fired.append(("early", glutGet(GLUT_ELAPSED_TIME))), 0)
    import builtins; builtins._fired = fired
    glutMainLoop()
    """
    result = run_program(program(tmp_path, body), frames=10)
    import builtins

    fired = builtins._fired  # type: ignore[attr-defined]
    del builtins._fired  # type: ignore[attr-defined]
    assert fired[0][0] == "early" and 50 <= fired[0][1] < 100
    assert [v for v, _ in fired[1:]] == [1, 2, 3]
    assert [t for _, t in fired[1:]] == sorted(t for _, t in fired[1:])
    assert fired[1][1] >= 250 and fired[2][1] - fired[1][1] >= 100
    assert result.ended == "waiting" and len(result.frames) == 4  # the first, then 3 timers


def test_keys_and_mouse_are_delivered_between_frames(tmp_path):
    body = """
    got = []
    def display():
        glClear(GL_COLOR_BUFFER_BIT)
        glFlush()
    def keyboard(key, x, y):
        got.append(("key", key, x, y, glutGetModifiers()))
        glutPostRedisplay()
    def special(key, x, y):
        got.append(("special", key))
        glutPostRedisplay()
    def mouse(button, state, x, y):
        got.append(("mouse", button, state, x, y))
        glutPostRedisplay()
    def motion(x, y):
        got.append(("motion", x, y))
    glutInit()
    glutCreateWindow("input")
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutSpecialFunc(special)
    glutMouseFunc(mouse)
    glutMotionFunc(motion)
    import builtins; builtins._got = got
    glutMainLoop()
    """
    events = parse_mouse("left,10,20,down drag,12,22 left,12,22,up") + parse_keys("a ctrl+b Up")
    result = run_program(program(tmp_path, body), frames=10, events=events)
    import builtins

    got = builtins._got  # type: ignore[attr-defined]
    del builtins._got  # type: ignore[attr-defined]
    assert got == [("mouse", 0, 0, 10, 20), ("motion", 12, 22), ("mouse", 0, 1, 12, 22),
                   ("key", b"a", 12, 22, 0), ("key", b"\x02", 12, 22, 2), ("special", 101)]
    # a frame, then one event per gap: the drag posts no redisplay, so it shares a gap
    assert len(result.frames) == 6 and result.ended == "waiting"


def test_sys_exit_and_leave_main_loop_end_the_run(tmp_path):
    body = """
    def display():
        glClear(GL_COLOR_BUFFER_BIT)
        glFlush()
    def keyboard(key, x, y):
        if key == b"\\x1b":
            sys.exit(0)
        glutLeaveMainLoop()
    glutInit()
    glutCreateWindow("bye")
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()
    """
    path = program(tmp_path, body)
    out = run_program(path, frames=5, events=parse_keys("Esc"))
    assert out.ended == "exit" and out.exit_code == 0 and len(out.frames) == 1
    assert run_program(path, frames=5, events=parse_keys("q")).ended == "left"


def test_a_program_running_its_own_loop_ends_with_its_frames(tmp_path):
    body = """
    def display():
        glClear(GL_COLOR_BUFFER_BIT)
        glutSwapBuffers()
        glutPostRedisplay()
    glutInit()
    glutInitDisplayMode(GLUT_DOUBLE)
    glutCreateWindow("own loop")
    glutDisplayFunc(display)
    while True:  # as programs that drive freeglut themselves do
        glutMainLoopEvent()
    """
    result = run_program(program(tmp_path, body), frames=5, timeout=120)
    assert len(result.frames) == 5 and result.ended == "frames"


def test_the_openGL_modules_are_phong_gl_and_are_put_back(tmp_path):
    body = """
    import OpenGL, OpenGL.GL as gl_module
    from OpenGL.GL.ARB.vertex_buffer_object import *
    from OpenGL.constants import GLfloat
    from OpenGL.raw.GL.VERSION.GL_1_0 import glClear as raw_clear
    from OpenGL.GLUT.freeglut import glutLeaveMainLoop
    import builtins
    builtins._modules = (gl_module.__phong__, GLfloat, raw_clear is glClear, OpenGL.__version__)
    """
    before = {k: v for k, v in sys.modules.items() if k.startswith("OpenGL")}
    run_program(program(tmp_path, body))
    import builtins

    served, glfloat, same, version = builtins._modules  # type: ignore[attr-defined]
    del builtins._modules  # type: ignore[attr-defined]
    assert served and glfloat.__name__ == "c_float" and same and "phong" in version
    assert {k: v for k, v in sys.modules.items() if k.startswith("OpenGL")} == before


def test_a_program_error_names_its_file_and_line(tmp_path):
    path = program(tmp_path, "glutInit()\nglutCreateWindow('x')\nglFrobnicate()\n")
    with pytest.raises(ProgramError, match=r"prog\.py:9: NameError: name 'glFrobnicate'"):
        run_program(path)
    path = program(tmp_path, "from OpenGL.GL.shaders import compileShader\n", "shaders.py")
    with pytest.raises(ProgramError, match="shaders.py:7: ImportError: OpenGL.GL.shaders: GLSL"):
        run_program(path)


def test_a_program_that_never_draws_is_stopped_by_the_timeout(tmp_path):
    path = program(tmp_path, "while True:\n    pass\n")
    with pytest.raises(ProgramError, match=r"stopped after 1 s .*never drew a frame"):
        run_program(path, timeout=1.0)


@pytest.mark.parametrize("kwargs,match", [
    ({"frames": 0}, "frames"), ({"fps": 0.0}, "fps"), ({"size": (0, 10)}, "size"),
    ({"timeout": -1.0}, "timeout"), ({"seed": -2}, "seed"), ({"events": ["a"]}, "events"),
    ({"argv": [1]}, "argv"), ({"keep": "first"}, "keep"), ({"size": (10.5, 3)}, "size")])
def test_bad_arguments_are_input_errors(tmp_path, kwargs, match):
    with pytest.raises(InputError, match=match):
        run_program(program(tmp_path, ANIMATED), **kwargs)
    with pytest.raises(InputError, match="no such program"):
        run_program(tmp_path / "missing.py")


@pytest.mark.parametrize("text,where", [("ctrl+", "--keys"), ("abc", "--keys"),
                                        ("hyper+a", "--keys")])
def test_bad_keys_say_what_is_expected(text, where):
    with pytest.raises(InputError, match="expected"):
        parse_keys(text)


@pytest.mark.parametrize("text", ["left,1", "left,a,b", "middle,1,2,sideways", "jump,1,2",
                                  "drag,1"])
def test_bad_mouse_events_say_what_is_expected(text):
    with pytest.raises(InputError, match="expected|whole numbers"):
        parse_mouse(text)


# -------------------------------------------------------------------- outputs
def frames(n: int) -> list[np.ndarray]:
    return [np.full((6, 8, 3), 20 * k, np.uint8) for k in range(1, n + 1)]


def test_one_png_is_the_last_frame_or_the_one_asked_for(tmp_path):
    save_frames(frames(3), tmp_path / "last.png")
    assert np.asarray(Image.open(tmp_path / "last.png"))[0, 0, 0] == 60
    save_frames(frames(3), tmp_path / "second.png", frame=2)
    assert np.asarray(Image.open(tmp_path / "second.png"))[0, 0, 0] == 40
    with pytest.raises(InputError, match="frame 4 asked for"):
        save_frames(frames(3), tmp_path / "x.png", frame=4)


def test_numbered_pngs_gif_and_npy(tmp_path):
    written = save_frames(frames(3), tmp_path / "f_%03d.png")
    assert [p.name for p in written] == ["f_001.png", "f_002.png", "f_003.png"]
    save_frames(frames(3), tmp_path / "g_{}.png")
    assert (tmp_path / "g_3.png").exists()
    save_frames(frames(4), tmp_path / "a.gif", fps=20)
    gif = Image.open(tmp_path / "a.gif")
    assert gif.n_frames == 4 and gif.info["duration"] == 50
    save_frames(frames(2), tmp_path / "a.npy")
    assert np.load(tmp_path / "a.npy").shape == (2, 6, 8, 3)
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporaries


def test_a_video(tmp_path):
    pytest.importorskip("imageio_ffmpeg", reason="the video extra (imageio-ffmpeg)")
    save_frames(frames(5) * 2, tmp_path / "v.mp4", fps=10)
    assert (tmp_path / "v.mp4").stat().st_size > 100


def test_bad_outputs_are_refused_before_anything_runs(tmp_path):
    for bad, match in ((tmp_path / "x.jpg", "unknown kind"), (tmp_path / "x_%d.gif", "PNG"),
                       (tmp_path / "nofolder" / "x.png", "does not exist")):
        with pytest.raises(InputError, match=match):
            save_frames(frames(1), bad)
    with pytest.raises(InputError, match="drew no frame"):
        save_frames([], tmp_path / "x.png")


# -------------------------------------------------------------------- the command
def test_the_command_runs_a_program_and_writes_its_frames(tmp_path):
    path = program(tmp_path, ANIMATED)
    run = subprocess.run([sys.executable, "-m", "phong", "run", str(path), "-o",
                          str(tmp_path / "anim.gif"), "--frames", "3", "--keys", "x"],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    assert "3 frame(s)" in run.stderr and Image.open(tmp_path / "anim.gif").n_frames == 3
    module = subprocess.run([sys.executable, "-m", "phong.run", str(path), "-o",
                             str(tmp_path / "one.png"), "--size", "20x10"],
                            capture_output=True, text=True, timeout=600)
    assert module.returncode == 0, module.stderr
    assert Image.open(tmp_path / "one.png").size == (20, 10)


@pytest.mark.parametrize("args,match", [
    (["--keys", "abc"], "key 'abc'"), (["--size", "big"], "WIDTHxHEIGHT"),
    (["-o", "out.bmp"], "unknown kind"), (["--frame", "3", "--frames", "2"], "past --frames")])
def test_the_command_reports_bad_input_in_one_line(tmp_path, args, match):
    path = program(tmp_path, ANIMATED)
    out = ["-o", str(tmp_path / "o.png")] if "-o" not in args else []
    run = subprocess.run([sys.executable, "-m", "phong", "run", str(path), *out, *args],
                         capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert run.returncode == 2
    assert match in run.stderr and len(run.stderr.strip().splitlines()) == 1
    assert "Traceback" not in run.stderr


# -------------------------------------------------------------------- what a review found
def test_bad_arguments_leave_the_process_as_it_was(tmp_path):
    import phong.gl.glut.windows as W

    state, argv, path = W.STATE, list(sys.argv), list(sys.path)
    for kwargs in ({"timeout": -1.0}, {"seed": -3}, {"keep": 0}, {"fps": 1e9}):
        with pytest.raises(InputError):
            run_program(program(tmp_path, ANIMATED), **kwargs)
    assert W.STATE is state and sys.argv == argv and sys.path == path


def test_the_timeout_stops_a_program_that_keeps_its_own_handlers(tmp_path):
    body = """
    import signal
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    def display():
        glClear(GL_COLOR_BUFFER_BIT)  # never swaps: no frame
    def idle():
        try:
            glutPostRedisplay()
        except:  # noqa: E722 - the program swallows everything
            pass
    glutInit()
    glutInitDisplayMode(GLUT_DOUBLE)
    glutCreateWindow("stubborn")
    glutDisplayFunc(display)
    glutIdleFunc(idle)
    try:
        glutMainLoop()
    except KeyboardInterrupt:
        sys.exit(0)
    """
    start = time.perf_counter()
    with pytest.raises(ProgramError, match="stopped after 2 s"):
        run_program(program(tmp_path, body), timeout=2.0)
    assert time.perf_counter() - start < 60


def test_a_programs_own_modules_do_not_outlive_its_run(tmp_path):
    for name, colour in (("a", "1.0, 0.0, 0.0"), ("b", "0.0, 0.0, 1.0")):
        folder = tmp_path / name
        folder.mkdir()
        (folder / "common.py").write_text(f"COLOUR = ({colour})\n")
        program(folder, """
        import common
        def display():
            glClearColor(*common.COLOUR, 1.0)
            glClear(GL_COLOR_BUFFER_BIT)
            glFlush()
        glutInit()
        glutCreateWindow("sibling")
        glutDisplayFunc(display)
        glutMainLoop()
        """)
    red = run_program(tmp_path / "a" / "prog.py").frames[0][0, 0]
    blue = run_program(tmp_path / "b" / "prog.py").frames[0][0, 0]
    assert tuple(red) == (255, 0, 0) and tuple(blue) == (0, 0, 255)
    assert "common" not in sys.modules


def test_a_name_phong_gl_lacks_is_an_import_error_not_a_module(tmp_path):
    body = """
    try:
        from OpenGL.GL import glCreateShader
        got = "imported"
    except ImportError as e:
        got = str(e)
    import builtins; builtins._got = got
    """
    run_program(program(tmp_path, body))
    import builtins

    got = builtins._got  # type: ignore[attr-defined]
    del builtins._got  # type: ignore[attr-defined]
    assert "cannot import name 'glCreateShader'" in got


def test_a_program_that_draws_between_its_own_loop_events(tmp_path):
    body = """
    glutInit()
    glutInitDisplayMode(GLUT_DOUBLE)
    glutCreateWindow("own loop")
    glutDisplayFunc(lambda: None)
    k = 0
    while True:
        glutMainLoopEvent()
        k += 1
        glClearColor(k / 10.0, 0.0, 0.0, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glutSwapBuffers()
    """
    result = run_program(program(tmp_path, body), frames=4, timeout=120)
    assert result.drawn == 4 and len({int(f[0, 0, 0]) for f in result.frames}) == 4


def test_the_command_passes_arguments_and_exit_status_and_scripted_frames(tmp_path):
    path = program(tmp_path, """
    def display():
        glClearColor(float(sys.argv[1]), 0.0, 0.0, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glFlush()
    def keyboard(key, x, y):
        if key == b"q":
            sys.exit(3)
        glClearColor(0.0, 1.0, 0.0, 1.0)
        glutPostRedisplay()
    glutInit(sys.argv)
    glutCreateWindow("args")
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()
    """)
    cmd = [sys.executable, "-m", "phong", "run", str(path), "-o", str(tmp_path / "o.png")]
    run = subprocess.run([*cmd, "--", "1.0"], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    assert tuple(np.asarray(Image.open(tmp_path / "o.png"))[0, 0]) == (255, 0, 0)
    # --keys without --frames: a frame after each key
    run = subprocess.run([*cmd, "--keys", "x", "--", "1.0"], capture_output=True, text=True,
                         timeout=600)
    assert run.returncode == 0 and "2 frame(s)" in run.stderr, run.stderr
    run = subprocess.run([*cmd, "--keys", "q", "--", "0.0"], capture_output=True, text=True,
                         timeout=600)
    assert run.returncode == 3, run.stderr
