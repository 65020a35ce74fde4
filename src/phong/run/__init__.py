"""`phong run`: an unmodified PyOpenGL + GLUT program, headless, frame by frame.

    phong run teapots.py -o teapots.png                 # the first frame
    phong run gears.py --frames 120 -o gears.gif        # an animation, idle/timer driven
    python -m phong.run movelight.py --mouse "left,200,150" --frames 2 -o move.png

    from phong.run import run_program
    result = run_program("gears.py", frames=30)         # result.frames: (H, W, 3) uint8 each

The program runs in this process as `__main__` (its folder first on sys.path, its arguments
in sys.argv) with `OpenGL`, `OpenGL.GL`, `OpenGL.GLU` and `OpenGL.GLUT` served by phong.gl
(`phong.run.modules`); its file is not touched. glutMainLoop runs `phong.run.loop.Loop`:
reshape and display, scripted keys and mouse events between frames (`phong.run.events`),
timers and the idle callback on a virtual clock; frames are captured at glutSwapBuffers
(double-buffered) or at the end of a display callback (single-buffered); Python's clocks
follow the virtual one (`phong.run.clock`). Afterwards the process is as before:
sys.modules, sys.argv, sys.path, the clocks and GLUT's state are put back.
"""

from __future__ import annotations

import _thread
import contextlib
import os
import runpy
import sys
import threading
import traceback
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from phong.errors import InputError, PhongError
from phong.gl import context as gl_context
from phong.gl.glut import windows
from phong.run.clock import virtual_time
from phong.run.events import Event, parse_keys, parse_mouse
from phong.run.loop import Loop, LoopEnded, TimedOut
from phong.run.loop import wall as _wall
from phong.run.modules import served

__all__ = ["run_program", "RunResult", "ProgramError", "Event", "parse_keys", "parse_mouse"]


class ProgramError(PhongError):
    """The program raised an exception, or was stopped: the message names its file and line."""


@dataclass
class RunResult:
    """frames : (H, W, 3) uint8 per captured frame, top row first; ended : why the run
    stopped ("frames": as many as asked; "left": glutLeaveMainLoop; "exit": sys.exit, with
    `exit_code`; "closed": the last window destroyed; "waiting": nothing more could happen;
    "returned": the program ended without entering glutMainLoop); clock_ms : the virtual
    clock at the end."""

    frames: list[np.ndarray] = field(default_factory=list)
    ended: str = "frames"
    exit_code: int | str | None = None
    clock_ms: float = 0.0
    undelivered: int = 0  # scripted events the run ended before
    drawn: int = 0  # frames drawn (`frames` holds those `keep` kept)


_RUNNING = threading.Lock()  # one program at a time: GLUT's state and the clocks are global
MAX_FPS = 1000.0


def run_program(program: str | os.PathLike, *, argv: Sequence[str] = (), frames: int = 1,
                size: tuple[int, int] | None = None, events: Sequence[Event] = (),
                fps: float = 30.0, timeout: float | None = None,
                seed: int | None = None, real_time: bool = False,
                keep: str | int = "all") -> RunResult:
    """Run `program` (a .py file) until it has drawn `frames` frames (or stops earlier).

    argv : the program's arguments (sys.argv[1:]); size : (width, height) for every window,
        whatever glutInitWindowSize asked; events : scripted input (`parse_keys`,
        `parse_mouse`), one event per gap between frames; fps : frames per second of the
        virtual clock (GLUT_ELAPSED_TIME, timers), up to 1000; timeout : seconds of wall
        clock after which the program is stopped (a ProgramError), None for no limit; seed :
        seeds Python's `random` and NumPy's global generator before the program starts (a
        program that draws random numbers then draws the same frames every run);
        real_time : leave Python's clocks alone (by default time.time(), monotonic(),
        perf_counter() and sleep() follow the virtual clock: `phong.run.clock`); keep :
        "all" frames, the "last" one only, or frame number K only (memory for long runs).

    One program runs at a time in a process (a second call waits): GLUT's state, the
    OpenGL modules and Python's clocks are the process's.
    """
    path = Path(program)
    if not path.is_file():
        raise InputError(f"{path}: no such program file; expected a Python file",
                         where="phong run")
    if not isinstance(frames, int) or isinstance(frames, bool) or frames < 1:
        raise InputError(f"frames is {frames!r}; expected a whole number >= 1",
                         where="phong run")
    if not isinstance(fps, (int, float)) or not 0 < fps <= MAX_FPS:
        raise InputError(f"fps is {fps!r}; expected a number > 0 and <= {MAX_FPS:g}",
                         where="phong run")
    if size is not None and (len(size) != 2 or not all(
            isinstance(v, int) and not isinstance(v, bool) and 1 <= v <= 16384 for v in size)):
        raise InputError(f"size is {size!r}; expected (width, height), whole numbers from 1 "
                         "to 16384", where="phong run")
    if timeout is not None and not (isinstance(timeout, (int, float)) and timeout > 0):
        raise InputError(f"timeout is {timeout!r}; expected seconds > 0", where="phong run")
    if seed is not None and (not isinstance(seed, int) or isinstance(seed, bool) or seed < 0):
        raise InputError(f"seed is {seed!r}; expected a whole number >= 0", where="phong run")
    try:
        events, argv = list(events), list(argv)
    except TypeError:
        raise InputError("events and argv must be sequences (of Event values, of str)",
                         where="phong run") from None
    if not all(isinstance(e, Event) for e in events):
        bad = next(e for e in events if not isinstance(e, Event))
        raise InputError(f"events holds {bad!r:.40}; expected phong.run.Event values "
                         "(parse_keys, parse_mouse)", where="phong run")
    if not all(isinstance(a, str) for a in argv):
        raise InputError("argv holds a value that is not a str; expected the program's "
                         "arguments as strings", where="phong run")
    if keep not in ("all", "last") and not (isinstance(keep, int) and not isinstance(
            keep, bool) and keep >= 1):
        raise InputError(f"keep is {keep!r}; expected 'all', 'last' or a frame number >= 1",
                         where="phong run")
    with _RUNNING:
        return _run(path, list(argv), frames, size, list(events), float(fps), timeout, seed,
                    real_time, keep)


def _run(path: Path, argv: list, frames: int, size, events: list, fps: float, timeout,
         seed, real_time: bool, keep) -> RunResult:
    loop = Loop(frames=frames, fps=fps, events=events, keep=keep)
    result = RunResult()
    saved_state, saved_current = windows.STATE, gl_context._current
    saved_argv, saved_path = sys.argv, list(sys.path)
    before = set(sys.modules)
    folder = path.resolve().parent
    timer, fired = None, threading.Event()
    try:
        windows.STATE = windows._Glut(size=(size[0], size[1]) if size is not None else None,
                                      loop=loop)
        sys.argv = [str(path), *argv]
        sys.path.insert(0, str(folder))
        if seed is not None:
            seed_generators(seed)
        timer, fired = _watchdog(timeout, loop)
        clocks = (contextlib.nullcontext() if real_time else
                  virtual_time(lambda: windows.STATE.clock_ms, _advance))
        with served(), clocks:
            try:
                runpy.run_path(str(path), run_name="__main__")
                result.ended = "returned"
            except LoopEnded:
                result.ended = _why(loop)
            except (SystemExit, KeyboardInterrupt, TimedOut) as e:
                if fired.is_set() or isinstance(e, TimedOut):
                    raise ProgramError(
                        f"{path}: stopped after {timeout:g} s (--timeout) with "
                        f"{loop.count} frame(s) drawn" + (
                            "; it never drew a frame: does it call glutMainLoop, and its "
                            "display callback glutSwapBuffers or glFlush?"
                            if not loop.count else "")) from None
                if isinstance(e, KeyboardInterrupt):
                    raise
                result.ended, result.exit_code = "exit", e.code
            except PhongError as e:
                raise ProgramError(f"{_where(e, path)}: {e}") from e
            except Exception as e:  # noqa: BLE001 - the program's own error, reported
                raise ProgramError(f"{_where(e, path)}: {type(e).__name__}: {e}") from e
            if result.ended == "returned" and not loop.captured:
                _capture_at_exit(loop)
    finally:
        try:
            if timer is not None:
                timer.cancel()
            result.clock_ms = windows.STATE.clock_ms
            result.undelivered = len(loop.events)
            result.drawn = loop.count
        finally:
            windows.STATE, gl_context._current = saved_state, saved_current
            sys.argv, sys.path[:] = saved_argv, saved_path
            _forget_modules(before, folder)
    result.frames = list(loop.captured)
    return result


def _forget_modules(before: set, folder: Path) -> None:
    """Drop the modules the program imported from its own folder (its siblings): the next
    program's `import common` finds its own."""
    for name in set(sys.modules) - before:
        f = getattr(sys.modules.get(name), "__file__", None)
        try:
            if f and Path(f).resolve().is_relative_to(folder) and \
                    not name.startswith("phong"):
                del sys.modules[name]
        except (OSError, ValueError):
            continue


def _advance(ms: float) -> None:
    windows.STATE.clock_ms += ms


def seed_generators(seed: int) -> None:
    """Seed `random` and NumPy's legacy global generator (what programs call)."""
    import random

    random.seed(seed)
    np.random.seed(seed % 2**32)


def _why(loop: Loop) -> str:
    if loop.count >= loop.frames:
        return "frames"
    if loop.left:
        return "left"
    if not any(not w.parent for w in windows.STATE.windows.values()):
        return "closed"
    return "waiting"


def _capture_at_exit(loop: Loop) -> None:
    """A program that draws into its window and ends without glutMainLoop: its first
    window's framebuffer as the one frame."""
    w = windows.STATE.windows.get(min(windows.STATE.windows, default=0))
    if w is not None:
        loop.capture_window(min(windows.STATE.windows))


def _where(e: BaseException, path: Path) -> str:
    """'prog.py:LINE' of the innermost frame of the traceback in the program's file."""
    target = str(path.resolve())
    line = None
    for frame in traceback.extract_tb(e.__traceback__):
        try:
            if str(Path(frame.filename).resolve()) == target:
                line = frame.lineno
        except (OSError, ValueError):
            continue
    return f"{path}:{line}" if line is not None else str(path)


def _watchdog(timeout: float | None, loop: Loop):
    """A timer that stops the program after `timeout` s: the loop raises TimedOut at its
    next pass (a program's own handlers cannot keep it), and the main thread is interrupted
    in case the program never returns to the loop."""
    fired = threading.Event()
    if timeout is None:
        return None, fired
    seconds = min(float(timeout), threading.TIMEOUT_MAX)
    loop.deadline = _wall() + seconds
    on_main = threading.current_thread() is threading.main_thread()

    def stop() -> None:
        fired.set()
        if on_main and _RUNNING.locked():  # a program stuck in its own code
            _thread.interrupt_main()

    timer = threading.Timer(seconds, stop)
    timer.daemon = True
    timer.start()
    return timer, fired
