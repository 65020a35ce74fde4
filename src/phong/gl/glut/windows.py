"""GLUT's windows, callbacks, timers, menus and text, headless.

There is no window system: a GLUT window is a `phong.gl.Context` of glutInitWindowSize
(300 x 300 by default, as freeglut), made current by glutCreateWindow and glutSetWindow.
Callbacks are kept per window (the idle callback and timers, as GLUT's, for the program).

Under `phong run` (`phong.run`), glutMainLoop runs GLUT's event loop (`STATE.loop`, a
`phong.run.loop.Loop`) on a virtual clock: reshape, then display, scripted keys and mouse
events between frames, timers and the idle callback; glutSwapBuffers (or, single-buffered,
the end of a display callback) captures a frame, and glutGet(GLUT_ELAPSED_TIME) reads the
virtual clock. Without it, glutMainLoop (and glutMainLoopEvent, glutCheckLoop) draws each
window once, its reshape callback (or GLUT's default, glViewport of the whole window) then
its display callback, and returns, so the program goes on after it (a warning says so,
once); input, timer and idle callbacks are then never called. Text is drawn by
`phong.gl.glut.fonts`. Menus, overlays, game mode and colour maps draw nothing; window
placement, titles and cursors change nothing in the image and are accepted in silence.
GLUT's warnings are once per command and process (there may be no context yet when GLUT is
called).
"""

from __future__ import annotations

import heapq
import inspect
import re
import time
import warnings
from dataclasses import dataclass, field
from typing import Any

from phong.errors import PhongWarning
from phong.gl import constants as C
from phong.gl import context
from phong.gl.api.command import int32
from phong.gl.api.signatures import C_SIGNATURES, _is_integer, checker
from phong.gl.context import GLArgumentError

_WARNED: set[str] = set()


@dataclass
class Window:
    ctx: object
    title: str
    callbacks: dict = field(default_factory=dict)
    data: object = None
    parent: int = 0  # the window a subwindow was made in, 0 for a top-level window
    redisplay: bool = True  # glutPostRedisplay (and a new window's first expose)
    reshaped: bool = False  # its reshape callback has run (a new window's first map)
    double: bool = False  # GLUT_DOUBLE when it was made: frames at glutSwapBuffers


@dataclass
class _Glut:
    init_size: tuple[int, int] = (300, 300)
    init_position: tuple[int, int] = (-1, -1)
    display_mode: int = 0
    started: float = field(default_factory=time.monotonic)
    windows: dict[int, Window] = field(default_factory=dict)
    window: int = 0  # the current window's id, 0 for none
    menus: int = 0
    menu: int = 0
    menu_data: dict = field(default_factory=dict)
    idle: Any = None  # glutIdleFunc's, for the program
    timers: list = field(default_factory=list)  # heap of (due ms, order, function, value)
    timer_count: int = 0
    clock_ms: float = 0.0  # the virtual clock of `phong run`'s loop
    last_window: int = 0  # the last window id given
    modifiers: int = 0  # GLUT_ACTIVE_* of the input event being delivered
    size: tuple[int, int] | None = None  # `phong run --size`: every window's size
    loop: Any = None  # `phong run`'s running loop (`phong.run.loop.Loop`), or None


STATE = _Glut()


def _warn(call: str, what: str) -> None:
    if call not in _WARNED:
        _WARNED.add(call)
        warnings.warn(f"{call}: {what}", PhongWarning, stacklevel=4)


def _glut(doc: str, lost: str | None = None):
    """A GLUT function checked as PyOpenGL's ctypes layer checks it, with the one-line `doc`;
    `lost`: the warning it gives, once."""
    def wrap(f):
        name = f.__name__
        params = C_SIGNATURES[name][0]
        check = checker(name, params)

        def call(*args):
            if check is not None:
                check(args)
            if lost is not None:
                _warn(name, lost)
            return f(*args)

        call.__name__ = call.__qualname__ = name
        call.__doc__ = f"{name}({', '.join(params)}): {doc}" + (f"; {lost}" if lost else "")
        call.__signature__ = inspect.Signature(
            [inspect.Parameter(p, inspect.Parameter.POSITIONAL_OR_KEYWORD) for p in params])
        return call
    return wrap


def _current() -> Window | None:
    return STATE.windows.get(STATE.window)


# --------------------------------------------------------------------------- set-up
def glutInit(*args):
    """glutInit(argv): start GLUT; returns the arguments as a list of str (PyOpenGL's)."""
    STATE.started = time.monotonic()
    if len(args) == 1 and isinstance(args[0], (list, tuple)):
        args = tuple(args[0])
    return [a.decode() if isinstance(a, bytes) else str(a) for a in args]


@_glut("set the initial display mode (GLUT_RGBA, GLUT_DOUBLE, GLUT_DEPTH, ...)")
def glutInitDisplayMode(displayMode):
    STATE.display_mode = int(displayMode)


@_glut("set the size of the windows created next")
def glutInitWindowSize(width, height):
    STATE.init_size = (int(width), int(height))


@_glut("set the position of the windows created next")
def glutInitWindowPosition(x, y):
    STATE.init_position = (int(x), int(y))


def _create_window(title, size: tuple[int, int], parent: int = 0) -> int:
    if STATE.size is not None and not parent:
        size = STATE.size
    ctx = context.Context(max(size[0], 1), max(size[1], 1))
    STATE.last_window += 1  # freeglut's ids only grow: a destroyed window's is not reused
    wid = STATE.last_window
    STATE.windows[wid] = Window(ctx, title.decode() if isinstance(title, bytes) else str(title),
                                parent=parent,
                                double=bool(STATE.display_mode & int(C.GLUT_DOUBLE)))
    STATE.window = wid
    return wid


@_glut("create a window: here an offscreen phong.gl.Context of glutInitWindowSize, made "
       "current; returns its id")
def glutCreateWindow(title):
    return _create_window(title, STATE.init_size)


@_glut("create a subwindow: here another offscreen context, made current; returns its id",
       "subwindows are separate offscreen framebuffers; they are not composed into their "
       "parent")
def glutCreateSubWindow(window, x, y, width, height):
    parent = int32(window)
    return _create_window("subwindow", (int(width), int(height)),
                          parent if parent in STATE.windows else 0)


def glutDestroyWindow(window=None):
    """glutDestroyWindow(window): destroy a window and its subwindows (their contexts are
    dropped); an id that is no window is ignored, as freeglut ignores it.

    As freeglut's fgAddToWindowDestroyList and fgDestroyWindow: a destroyed current window
    leaves no current window (glutGetWindow() is 0) and no current GL context, so GL calls
    then raise "no current phong.gl context" rather than draw into a dropped framebuffer;
    destroying another window leaves the current one current."""
    if window is not None and not _is_integer(window):
        raise GLArgumentError(f"glutDestroyWindow: window is {window!r:.40} "
                              f"({type(window).__name__}); expected an integer (a window id)")
    wid = STATE.window if window is None else int32(window)
    w = STATE.windows.get(wid)
    if w is None:
        return
    for child in [k for k, c in STATE.windows.items() if c.parent == wid]:
        glutDestroyWindow(child)
    del STATE.windows[wid]
    if STATE.window == wid:
        STATE.window = 0
    if context._current is w.ctx:
        context._current = None


@_glut("the current window's id, 0 if none")
def glutGetWindow():
    return STATE.window


@_glut("make a window (its context) current")
def glutSetWindow(window):
    w = STATE.windows.get(int(window))
    if w is not None:
        STATE.window = int(window)
        w.ctx.make_current()


# --------------------------------------------------------------------------- the loop
def reshape_window(wid: int) -> None:
    """Call window wid's reshape callback with its size, or GLUT's default (glViewport of
    the whole window), with the window current."""
    w = STATE.windows[wid]
    glutSetWindow(wid)
    ctx = w.ctx
    w.reshaped = True
    reshape = w.callbacks.get("glutReshapeFunc")
    if reshape is not None:
        reshape(ctx.width, ctx.height)  # type: ignore[attr-defined]
    else:  # GLUT's default reshape
        from phong.gl.api.modes import glViewport

        glViewport(0, 0, ctx.width, ctx.height)  # type: ignore[attr-defined]


def display_window(wid: int) -> bool:
    """Call window wid's display callback, current; False when it has none."""
    w = STATE.windows[wid]
    w.redisplay = False
    display = w.callbacks.get("glutDisplayFunc")
    glutSetWindow(wid)
    if display is None:
        return False
    display()
    return True


def _draw_all() -> None:
    for wid in list(STATE.windows):
        if wid not in STATE.windows:  # destroyed by an earlier window's callback
            continue
        reshape_window(wid)
        if wid in STATE.windows and display_window(wid) and wid in STATE.windows:
            STATE.windows[wid].ctx.flush()  # type: ignore[attr-defined]


_ONCE = ("there is no event loop in phong.gl: each window is drawn once (reshape, then "
         "display) and the call returns; `phong run PROGRAM` runs GLUT's loop")


def _main_loop(name: str) -> None:
    if STATE.loop is not None:
        STATE.loop.run()
    else:
        _warn(name, _ONCE)
        _draw_all()


@_glut("run GLUT's event loop (under `phong run`: until the frames asked for are drawn)")
def glutMainLoop():
    _main_loop("glutMainLoop")


@_glut("run one pass of GLUT's event loop (freeglut)")
def glutMainLoopEvent():
    if STATE.loop is not None:
        STATE.loop.event()
    else:
        _main_loop("glutMainLoopEvent")


@_glut("run one pass of GLUT's event loop (PyOpenGL's name for glutMainLoopEvent)")
def glutCheckLoop():
    glutMainLoopEvent()


@_glut("leave GLUT's event loop (freeglut)")
def glutLeaveMainLoop():
    if STATE.loop is not None:
        STATE.loop.leave()


@_glut("swap the window's buffers: finish drawing (under `phong run`, a frame)")
def glutSwapBuffers():
    w = _current()
    if w is not None:
        w.ctx.flush()
        if STATE.loop is not None:
            STATE.loop.swapped(STATE.window)


@_glut("mark the current window for redisplay (its display callback runs in the loop)")
def glutPostRedisplay():
    w = _current()
    if w is not None:
        w.redisplay = True


@_glut("mark a window for redisplay (its display callback runs in the loop)")
def glutPostWindowRedisplay(window):
    w = STATE.windows.get(int32(window))
    if w is not None:
        w.redisplay = True


# --------------------------------------------------------------------------- callbacks
# the callbacks `phong run`'s loop calls; without it only display and reshape are
_DELIVERED = {"glutDisplayFunc", "glutReshapeFunc", "glutKeyboardFunc", "glutKeyboardUpFunc",
              "glutSpecialFunc", "glutSpecialUpFunc", "glutMouseFunc", "glutMotionFunc",
              "glutPassiveMotionFunc", "glutVisibilityFunc", "glutEntryFunc",
              "glutWindowStatusFunc", "glutIdleFunc"}


def _callback(name: str, does: str):
    def f(function, *rest):
        if name != "glutDisplayFunc" and name != "glutReshapeFunc" and STATE.loop is None:
            _warn(name, _NEVER)
        elif name not in _DELIVERED and STATE.loop is not None:
            _warn(name, "`phong run` never delivers this event; the callback is kept")
        if name == "glutIdleFunc":
            STATE.idle = function
            return
        w = _current()
        if w is not None:
            w.callbacks[name] = function

    f.__name__ = name
    return _glut(does)(f)


_NEVER = ("phong.gl has no window events outside `phong run`; the callback is kept and never "
          "called")
for _name in C_SIGNATURES:
    if _name.endswith("Func") and _name.startswith("glut") and _name not in (
            "glutTimerFunc", "glutForceJoystickFunc"):
        _event = re.sub(r"^glut|Func$", "", _name)
        _used = _name in ("glutDisplayFunc", "glutReshapeFunc")
        globals()[_name] = _callback(
            _name, f"set the current window's {_event.lower()} callback"
            + (" (called by glutMainLoop)" if _used else " (called under `phong run`)"))


@_glut("call function(value) once, milliseconds from now (under `phong run`, on its "
       "virtual clock)")
def glutTimerFunc(milliseconds, function, value):
    if STATE.loop is None:
        _warn("glutTimerFunc", "phong.gl has no event loop outside `phong run`; timers "
              "never fire")
        return
    STATE.timer_count += 1
    heapq.heappush(STATE.timers, (STATE.clock_ms + max(int(milliseconds), 0),
                                  STATE.timer_count, function, value))


# --------------------------------------------------------------------------- state
_SIZES = {"GLUT_WINDOW_DEPTH_SIZE": 24, "GLUT_WINDOW_RED_SIZE": 8, "GLUT_WINDOW_GREEN_SIZE": 8,
          "GLUT_WINDOW_BLUE_SIZE": 8, "GLUT_WINDOW_ALPHA_SIZE": 8,
          "GLUT_WINDOW_BUFFER_SIZE": 32, "GLUT_WINDOW_RGBA": 1, "GLUT_DISPLAY_MODE_POSSIBLE": 1}


@_glut("a GLUT state value (GLUT_WINDOW_WIDTH, GLUT_ELAPSED_TIME, ...), from the current "
       "window; -1 for an unknown query, as freeglut")
def glutGet(query):
    q, w = int(query), _current()
    width, height = (w.ctx.width, w.ctx.height) if w is not None else (0, 0)
    values = {"GLUT_WINDOW_WIDTH": width, "GLUT_WINDOW_HEIGHT": height,
              "GLUT_SCREEN_WIDTH": width, "GLUT_SCREEN_HEIGHT": height,
              "GLUT_WINDOW_X": max(STATE.init_position[0], 0),
              "GLUT_WINDOW_Y": max(STATE.init_position[1], 0),
              "GLUT_INIT_WINDOW_WIDTH": STATE.init_size[0],
              "GLUT_INIT_WINDOW_HEIGHT": STATE.init_size[1],
              "GLUT_INIT_WINDOW_X": STATE.init_position[0],
              "GLUT_INIT_WINDOW_Y": STATE.init_position[1],
              "GLUT_INIT_DISPLAY_MODE": STATE.display_mode,
              "GLUT_ELAPSED_TIME": (int(STATE.clock_ms) if STATE.loop is not None else
                                    int((time.monotonic() - STATE.started) * 1000)),
              "GLUT_WINDOW_DOUBLEBUFFER": int(bool(STATE.display_mode & int(C.GLUT_DOUBLE))),
              "GLUT_WINDOW_STENCIL_SIZE": 0, "GLUT_WINDOW_PARENT": 0,
              "GLUT_WINDOW_NUM_CHILDREN": 0, "GLUT_WINDOW_COLORMAP_SIZE": 0,
              "GLUT_WINDOW_NUM_SAMPLES": 0, "GLUT_WINDOW_STEREO": 0,
              "GLUT_WINDOW_CURSOR": 0, "GLUT_MENU_NUM_ITEMS": 0, **_SIZES}
    for k, v in values.items():
        if hasattr(C, k) and int(getattr(C, k)) == q:
            return int(v)
    return -1


@_glut("an input device's property: 0, there are none headless")
def glutDeviceGet(query):
    return 0


@_glut("the modifier keys (GLUT_ACTIVE_SHIFT, _CTRL, _ALT) of the input event being "
       "delivered (`phong run`'s scripted events), 0 otherwise")
def glutGetModifiers():
    return STATE.modifiers


@_glut("an overlay layer's property: 0, there are no overlays headless")
def glutLayerGet(query):
    return 0


@_glut("whether the GL extension is supported: 0 (phong.gl implements none)")
def glutExtensionSupported(extension):
    return 0


@_glut("the address of a GL function: None, phong.gl has no C entry points")
def glutGetProcAddress(procName=None):
    return None


@_glut("keep a pointer with the current window (freeglut)")
def glutSetWindowData(data):
    w = _current()
    if w is not None:
        w.data = data


@_glut("the pointer kept with the current window (freeglut)")
def glutGetWindowData():
    w = _current()
    return None if w is None else w.data


# --------------------------------------------------------------------------- menus
@_glut("create a menu with a callback; returns its id",
       "menus do not exist headless; menu callbacks are never called")
def glutCreateMenu(func):
    STATE.menus += 1
    STATE.menu = STATE.menus
    return STATE.menu


@_glut("the current menu's id")
def glutGetMenu():
    return STATE.menu


@_glut("make a menu current")
def glutSetMenu(menu):
    STATE.menu = int(menu)


@_glut("keep a pointer with the current menu (freeglut)")
def glutSetMenuData(data):
    STATE.menu_data[STATE.menu] = data


@_glut("the pointer kept with the current menu (freeglut)")
def glutGetMenuData():
    return STATE.menu_data.get(STATE.menu)


# --------------------------------------------------------------------------- the rest
def _accept(name: str, does: str, lost: str | None, result=None):
    def f(*args):
        return result

    f.__name__ = name
    return _glut(does, lost)(f)


_MENUS = "menus do not exist headless; menu callbacks are never called"
_NO_WINDOW = "there is no window system headless; the framebuffer keeps its size"
_NOT_HERE = "not available headless (no window system); nothing changes"
_REST: dict[str, tuple[str, str | None, object]] = {
    "glutDestroyMenu": ("destroy a menu", _MENUS, None),
    "glutAddMenuEntry": ("add an entry to the current menu", _MENUS, None),
    "glutAddSubMenu": ("add a submenu to the current menu", _MENUS, None),
    "glutChangeToMenuEntry": ("change a menu item to an entry", _MENUS, None),
    "glutChangeToSubMenu": ("change a menu item to a submenu", _MENUS, None),
    "glutRemoveMenuItem": ("remove a menu item", _MENUS, None),
    "glutAttachMenu": ("attach the current menu to a mouse button", _MENUS, None),
    "glutDetachMenu": ("detach the menu of a mouse button", _MENUS, None),
    "glutReshapeWindow": ("ask for a new window size", _NO_WINDOW, None),
    "glutFullScreen": ("make the window full screen", _NO_WINDOW, None),
    "glutFullScreenToggle": ("toggle full screen (freeglut)", _NO_WINDOW, None),
    "glutPositionWindow": ("move the window", None, None),
    "glutShowWindow": ("show the window", None, None),
    "glutHideWindow": ("hide the window", None, None),
    "glutIconifyWindow": ("iconify the window", None, None),
    "glutPushWindow": ("push the window below others", None, None),
    "glutPopWindow": ("pop the window above others", None, None),
    "glutSetWindowTitle": ("set the window's title", None, None),
    "glutSetIconTitle": ("set the window's icon title", None, None),
    "glutSetCursor": ("set the window's cursor", None, None),
    "glutWarpPointer": ("move the mouse pointer", None, None),
    "glutInitDisplayString": ("set the initial display mode from a string", None, None),
    "glutInitContextVersion": ("ask for a GL context version (freeglut)", None, None),
    "glutInitContextFlags": ("ask for GL context flags (freeglut)", None, None),
    "glutInitContextProfile": ("ask for a GL context profile (freeglut)", None, None),
    "glutSetOption": ("set a freeglut option", None, None),
    "glutIgnoreKeyRepeat": ("ignore key repeats in the current window", None, None),
    "glutSetKeyRepeat": ("set the key repeat mode", None, None),
    "glutForceJoystickFunc": ("poll the joystick now", None, None),
    "glutReportErrors": ("report GL errors (for debugging)", None, None),
    "glutGetModeValues": ("the values a display mode allows (freeglut): none", None, None),
    "glutUseLayer": ("choose the normal or overlay layer", _NOT_HERE, None),
    "glutEstablishOverlay": ("make an overlay for the window", _NOT_HERE, None),
    "glutRemoveOverlay": ("remove the window's overlay", _NOT_HERE, None),
    "glutShowOverlay": ("show the window's overlay", _NOT_HERE, None),
    "glutHideOverlay": ("hide the window's overlay", _NOT_HERE, None),
    "glutPostOverlayRedisplay": ("mark the overlay for redisplay", _NOT_HERE, None),
    "glutPostWindowOverlayRedisplay": ("mark a window's overlay for redisplay", _NOT_HERE,
                                       None),
    "glutSetColor": ("set a colour-index map entry", _NOT_HERE, None),
    "glutGetColor": ("a colour-index map entry's component: 0.0", _NOT_HERE, 0.0),
    "glutCopyColormap": ("copy a window's colour map", _NOT_HERE, None),
    "glutGameModeString": ("set the game mode's display settings", _NOT_HERE, None),
    "glutEnterGameMode": ("enter game mode: returns 0, there is no screen", _NOT_HERE, 0),
    "glutLeaveGameMode": ("leave game mode", _NOT_HERE, None),
    "glutGameModeGet": ("a game mode property: 0", _NOT_HERE, 0),
    "glutVideoResizeGet": ("a video resize property: 0", _NOT_HERE, 0),
    "glutSetupVideoResizing": ("set up video resizing", _NOT_HERE, None),
    "glutStopVideoResizing": ("stop video resizing", _NOT_HERE, None),
    "glutVideoResize": ("resize the video output", _NOT_HERE, None),
    "glutVideoPan": ("pan the video output", _NOT_HERE, None),
}
for _name, (_does, _lost, _result) in _REST.items():
    globals()[_name] = _accept(_name, _does, _lost, _result)
