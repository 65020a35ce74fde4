"""Run a PyOpenGL + GLUT program on real Mesa and freeglut, on `phong run`'s virtual clock.

    xvfb-run -a env LIBGL_ALWAYS_SOFTWARE=1 python tests/glut/mesa_run.py PROGRAM OUT.npy \
        FRAMES SCRIPT_JSON

SCRIPT_JSON: [["keys", "m m"], ["mouse", "left,10,10"], ...], `phong run`'s --keys and
--mouse scripts in order.

The program runs as it is, with PyOpenGL's OpenGL.GL, OpenGL.GLU and OpenGL.GLUT: Mesa's
llvmpipe through GLX on a virtual X server (Debian's xvfb), freeglut's windows, solids and
teapot. Only GLUT's event loop is replaced, by the one `phong run` uses
(`phong.run.loop.Loop`): glutMainLoop, the callback setters, glutTimerFunc,
glutPostRedisplay, glutSwapBuffers (which reads the back buffer before it swaps), and
glutGet(GLUT_ELAPSED_TIME) go to it, so that frame K here is frame K of `phong run` (same
reshape, display, input, timer and idle order; same clock). Frames are saved as one
(N, H, W, 3) uint8 array, top row first.
"""

from __future__ import annotations

import json
import runpy
import sys
from pathlib import Path

import numpy as np


class _Framebuffer:
    """A freeglut window seen as the loop sees a phong.gl context: size, flush, colour."""

    def __init__(self, GL, width: int, height: int, double: bool):
        self.GL, self.width, self.height, self.double = GL, width, height, double

    def flush(self) -> None:
        self.GL.glFlush()

    @property
    def color(self) -> np.ndarray:
        GL = self.GL
        GL.glReadBuffer(GL.GL_BACK if self.double else GL.GL_FRONT)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        data = GL.glReadPixels(0, 0, self.width, self.height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        return np.frombuffer(bytes(data), np.uint8).reshape(self.height, self.width, 4)


def main(program: str, out: str, frames: int, script_json: str) -> int:
    from OpenGL import GL, GLUT

    from phong.gl.api import modes
    from phong.gl.glut import windows as W
    from phong.run.events import parse_keys, parse_mouse
    from phong.run.loop import Loop, LoopEnded

    events = []
    for kind, text in json.loads(script_json):
        events += parse_keys(text) if kind == "keys" else parse_mouse(text)
    loop = Loop(frames=frames, events=events)
    W.STATE = W._Glut(loop=loop)
    real = {name: getattr(GLUT, name) for name in dir(GLUT) if name.startswith("glut")}
    modes.glViewport = GL.glViewport  # GLUT's default reshape, on Mesa

    def init_display_mode(mode):
        W.STATE.display_mode = int(mode)
        real["glutInitDisplayMode"](mode)

    def init_window_size(w, h):
        W.STATE.init_size = (int(w), int(h))
        real["glutInitWindowSize"](w, h)

    def create_window(title):
        wid = int(real["glutCreateWindow"](title))
        w, h = W.STATE.init_size
        double = bool(W.STATE.display_mode & GLUT.GLUT_DOUBLE)
        W.STATE.windows[wid] = W.Window(_Framebuffer(GL, w, h, double), str(title),
                                        double=double)
        W.STATE.window = wid
        real["glutDisplayFunc"](lambda: None)  # freeglut wants one; the loop calls the program's
        return wid

    def set_window(wid):
        real["glutSetWindow"](int(wid))
        W.STATE.window = int(wid)

    def destroy_window(wid):
        real["glutDestroyWindow"](int(wid))
        W.STATE.windows.pop(int(wid), None)
        if W.STATE.window == int(wid):
            W.STATE.window = 0

    def setter(name):
        def f(function, *rest):
            if name == "glutIdleFunc":
                W.STATE.idle = function
                return
            w = W.STATE.windows.get(W.STATE.window)
            if w is not None:
                w.callbacks[name] = function
        return f

    def swap_buffers():
        loop.swapped(W.STATE.window)
        real["glutSwapBuffers"]()

    def get(query):
        if int(query) == int(GLUT.GLUT_ELAPSED_TIME):
            return int(W.STATE.clock_ms)
        return real["glutGet"](query)

    def main_loop():
        for _ in range(20):  # let freeglut map the windows (Xvfb's events), with no callbacks
            real["glutMainLoopEvent"]()
        loop.run()

    patches = {
        "glutInitDisplayMode": init_display_mode, "glutInitWindowSize": init_window_size,
        "glutCreateWindow": create_window, "glutSetWindow": set_window,
        "glutDestroyWindow": destroy_window, "glutSwapBuffers": swap_buffers, "glutGet": get,
        "glutMainLoop": main_loop, "glutMainLoopEvent": loop.event, "glutCheckLoop": loop.event,
        "glutLeaveMainLoop": loop.leave, "glutTimerFunc": W.glutTimerFunc,
        "glutPostRedisplay": W.glutPostRedisplay,
        "glutPostWindowRedisplay": W.glutPostWindowRedisplay,
        "glutGetModifiers": lambda: W.STATE.modifiers,
        **{name: setter(name) for name in real if name.endswith("Func")
           and name not in ("glutTimerFunc", "glutForceJoystickFunc")},
    }
    for name, f in patches.items():
        setattr(GLUT, name, f)
    W.glutSetWindow = set_window  # the loop makes windows current through it
    from phong.run import seed_generators

    seed_generators(0)  # as the test's phong side: programs that draw random numbers
    sys.argv = [program]
    sys.path.insert(0, str(Path(program).resolve().parent))
    from phong.run.clock import virtual_time

    def advance(ms: float) -> None:
        W.STATE.clock_ms += ms

    try:
        with virtual_time(lambda: W.STATE.clock_ms, advance):  # as phong run's
            runpy.run_path(program, run_name="__main__")
    except (LoopEnded, SystemExit):
        pass
    np.save(out, np.stack(loop.captured) if loop.captured else np.zeros((0, 1, 1, 3), np.uint8))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]))
