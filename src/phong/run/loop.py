"""GLUT's event loop, headless and deterministic: what glutMainLoop runs under `phong run`.

Each pass, in freeglut's order (glutMainLoopEvent, then glutMainLoop's idle call): window
events (a new window is mapped: its reshape callback; one scripted input event, `events`,
once a frame has been drawn since the last one), the timers that are due, the display
callback of each window marked for redisplay (a new window, or glutPostRedisplay), then the
idle callback.
A frame is captured at glutSwapBuffers of a double-buffered window, or when the display
callback of a single-buffered one returns (glFlush/glFinish have drawn by then). Frames come
from the first window created.

The clock is virtual: glutGet(GLUT_ELAPSED_TIME) starts at 0 and advances 1000/fps ms per
frame (1 ms per pass that drew none), and jumps to the next timer when nothing else can
happen, so a run is the same every time. The loop ends when the frames asked for are drawn,
at glutLeaveMainLoop, sys.exit or the last window's glutDestroyWindow, or when nothing can
happen any more (no redisplay, idle callback, timer or scripted event left: the program
would wait for input for ever).
"""

from __future__ import annotations

import heapq
from collections import deque
from dataclasses import dataclass, field
from time import monotonic as wall  # the real clock: `phong.run.clock` patches time's
from typing import Any

from phong.gl.glut import windows as W
from phong.run.events import Event


class LoopEnded(BaseException):  # noqa: N818 - a control-flow signal, not an error
    """Raised out of glutMainLoop when the loop is done: real GLUT never returns from it, so
    the program's code after it does not run."""


class TimedOut(BaseException):  # noqa: N818 - a control-flow signal, not an error
    """Raised at the loop's next pass once `phong run --timeout` has passed: a
    BaseException, so that the program's `except Exception` or `except KeyboardInterrupt`
    does not keep it running."""


@dataclass
class Loop:
    """The loop's state. frames : the number of frames to capture; fps : the virtual
    clock's frames per second; events : the scripted input (`phong.run.events`)."""

    frames: int = 1
    fps: float = 30.0
    events: Any = field(default_factory=deque)  # a sequence of Event, kept as a deque
    captured: list = field(default_factory=list)  # (H, W, 3) uint8 per frame, top row first
    keep: str | int = "all"  # "all" frames, the "last" only, or frame K only
    count: int = 0  # frames drawn (captured holds those `keep` keeps)
    deadline: float | None = None  # `wall()` time after which the run stops (TimedOut)
    ended: bool = False
    left: bool = False  # glutLeaveMainLoop
    window: int = 0  # the window frames come from (the first created)
    mouse: tuple[int, int] = (0, 0)
    buttons: set = field(default_factory=set)
    passes: int = 0
    seen: int = 0  # frames at the program's last glutMainLoopEvent
    fresh_frame: bool = False  # a frame was captured since the last scripted event
    entered: bool = False  # a scripted mouse event has brought the pointer in

    def __post_init__(self) -> None:
        self.events = deque(self.events)

    # ------------------------------------------------------------------ GLUT's side
    def leave(self) -> None:
        self.ended = self.left = True

    def swapped(self, wid: int) -> None:
        """glutSwapBuffers of window wid."""
        w = W.STATE.windows.get(wid)
        if w is not None and w.double:
            self._capture(wid)

    def run(self) -> None:
        """glutMainLoop: pass after pass until the loop ends, then unwind the program."""
        while not self._done():
            self.step()
        raise LoopEnded

    def event(self) -> None:
        """glutMainLoopEvent, called by a program that runs its own loop: one pass (frames it
        drew since the last call count as progress), then the end of the program once the
        loop is done (its `while True:` would not stop)."""
        if self.count > self.seen:
            self.fresh_frame = True
        self.step(outside=self.count > self.seen)
        self.seen = self.count
        if self._done():
            raise LoopEnded

    def step(self, outside: bool = False) -> None:
        """One pass of the loop (glutMainLoopEvent, and glutMainLoop's idle call); outside:
        the program drew a frame of its own since the last pass."""
        if self.deadline is not None and wall() > self.deadline:
            raise TimedOut
        self.passes += 1
        before = self.count
        progressed = self._map_windows() or outside
        if self.events and self.fresh_frame and not self._done():
            self._deliver(self.events.popleft())
            self.fresh_frame = False
            progressed = True
        if not self._done():
            progressed |= self._timers()
        if not self._done():
            progressed |= self._display()
        if W.STATE.idle is not None and not self._done():
            W.STATE.idle()
            progressed = True
        W.STATE.clock_ms += 1000.0 / self.fps if self.count > before else 1.0
        if not progressed and not self._done():
            if W.STATE.timers:
                W.STATE.clock_ms = max(W.STATE.clock_ms, W.STATE.timers[0][0])
            elif self.events:
                self.fresh_frame = True  # nothing else to wait for: the next event now
            else:
                self.ended = True  # nothing can happen any more

    # ------------------------------------------------------------------ the pass
    def _done(self) -> bool:
        return (self.ended or self.count >= self.frames
                or not any(not w.parent for w in W.STATE.windows.values()))

    def _map_windows(self) -> bool:
        """New windows' reshape callback (and visibility, window status), once each."""
        progressed = False
        for wid in list(W.STATE.windows):
            w = W.STATE.windows.get(wid)
            if w is None or w.reshaped:
                continue
            if not self.window and not w.parent:
                self.window = wid
            self._call(W.reshape_window, wid)
            for name, arg in (("glutVisibilityFunc", 1), ("glutWindowStatusFunc", 0)):
                f = w.callbacks.get(name)  # GLUT_VISIBLE, GLUT_FULLY_RETAINED
                if f is not None and wid in W.STATE.windows:
                    W.glutSetWindow(wid)
                    f(arg)
            progressed = True
        return progressed

    def _display(self) -> bool:
        """The display callback of each window marked for redisplay."""
        progressed = False
        for wid in list(W.STATE.windows):
            w = W.STATE.windows.get(wid)
            if w is None or not w.redisplay or not w.reshaped:
                continue
            drew = self._call(W.display_window, wid)
            progressed = True
            if drew and wid in W.STATE.windows and not w.double:
                w.ctx.flush()  # type: ignore[attr-defined]
                self._capture(wid)
            if self._done():
                break
        return progressed

    def _call(self, f, wid: int):
        return f(wid) if wid in W.STATE.windows else None

    def _timers(self) -> bool:
        fired = False
        due = []
        while W.STATE.timers and W.STATE.timers[0][0] <= W.STATE.clock_ms:
            due.append(heapq.heappop(W.STATE.timers))
        for _, _, function, value in due:  # timers set by these fire on a later pass
            if self._done():
                break
            function(value)
            fired = True
        return fired

    def _capture(self, wid: int) -> None:
        if wid != self.window or self.count >= self.frames:
            return
        self.capture_window(wid)

    def capture_window(self, wid: int) -> None:
        """Window wid's framebuffer as the next frame (kept as `keep` says)."""
        from phong.raster.request import SMALL_BYTES, require_memory

        ctx = W.STATE.windows[wid].ctx
        ctx.flush()  # type: ignore[attr-defined]
        self.count += 1
        self.fresh_frame = True
        wanted = self.keep == "all" or self.keep == "last" or self.keep == self.count
        if not wanted:
            return
        rgb = ctx.color[::-1, :, :3]  # type: ignore[attr-defined]
        if self.keep == "all":
            require_memory(rgb.nbytes, f"frame {self.count} of the run (--frames; keep "
                           "fewer, or write a single PNG)", floor=SMALL_BYTES)
        else:
            self.captured.clear()
        self.captured.append(rgb.copy())

    # ------------------------------------------------------------------ input
    def _deliver(self, e: Event) -> None:
        """Call the input callbacks of event e, the frames' window current."""
        w = W.STATE.windows.get(self.window)
        if w is None:
            return
        W.glutSetWindow(self.window)
        if e.x is not None and e.y is not None:
            moved = (e.x, e.y) != self.mouse
            self.mouse = (e.x, e.y)
        else:
            moved = False
        x, y = self.mouse
        cb = w.callbacks.get
        if e.kind not in ("key", "special") and not self.entered:
            self.entered = True  # the pointer comes into the window: GLUT_ENTERED
            f = cb("glutEntryFunc")
            if f is not None:
                f(1)
        W.STATE.modifiers = e.modifiers
        try:
            if e.kind in ("key", "special"):
                down, up = (("glutKeyboardFunc", "glutKeyboardUpFunc") if e.kind == "key"
                            else ("glutSpecialFunc", "glutSpecialUpFunc"))
                for name in (down, up):
                    f = cb(name)
                    if f is not None:
                        f(e.key, x, y)
            elif e.kind == "move":
                f = cb("glutMotionFunc" if self.buttons else "glutPassiveMotionFunc")
                if f is not None and moved:
                    f(x, y)
            elif e.kind == "drag":
                f = cb("glutMotionFunc")
                if f is not None:
                    f(x, y)
            else:
                if moved:
                    f = cb("glutMotionFunc" if self.buttons else "glutPassiveMotionFunc")
                    if f is not None:
                        f(x, y)
                states = {"click": (0, 1), "down": (0,), "up": (1,)}[e.kind]  # GLUT_DOWN, _UP
                for state in states:
                    (self.buttons.add if state == 0 else self.buttons.discard)(e.key)
                    f = cb("glutMouseFunc")
                    if f is not None:
                        f(e.key, state, x, y)
        finally:
            W.STATE.modifiers = 0

