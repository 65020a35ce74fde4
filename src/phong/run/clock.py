"""The program's time under `phong run`: Python's clocks read GLUT's virtual clock.

Animations read the time in two ways: glutGet(GLUT_ELAPSED_TIME), and Python's `time.time()`,
`time.monotonic()`, `time.perf_counter()` (and their `_ns` forms). While a program runs, all
of them follow the loop's virtual clock (`phong.run.loop`), so that frame K shows the same
moment on every run and on every machine; `time.time()` counts from a fixed epoch
(2000-01-01 00:00 UTC) plus the virtual time, and `time.sleep(s)` advances the virtual clock
by s instead of waiting. `phong run --real-time` leaves the clocks alone.
"""

from __future__ import annotations

import contextlib
import time
from collections.abc import Callable, Iterator

EPOCH = 946684800.0  # 2000-01-01T00:00:00Z: time.time() at virtual time 0


@contextlib.contextmanager
def virtual_time(now_ms: Callable[[], float], advance_ms: Callable[[float], None]
                 ) -> Iterator[None]:
    """Python's clocks read `now_ms()` (virtual milliseconds) while active; time.sleep(s)
    calls `advance_ms(1000 s)`."""
    names = ("time", "time_ns", "monotonic", "monotonic_ns", "perf_counter",
             "perf_counter_ns", "sleep")
    saved = {n: getattr(time, n) for n in names}

    def seconds() -> float:
        return now_ms() / 1000.0

    def sleep(s) -> None:
        s = float(s)
        if s != s:
            raise ValueError("Invalid value NaN (not a number)")
        if s < 0:
            raise ValueError("sleep length must be non-negative")
        if s == float("inf"):
            raise OverflowError("sleep length is too large")
        advance_ms(s * 1000.0)

    patched = {
        "time": lambda: EPOCH + seconds(),
        "time_ns": lambda: int((EPOCH + seconds()) * 1e9),
        "monotonic": seconds, "monotonic_ns": lambda: int(seconds() * 1e9),
        "perf_counter": seconds, "perf_counter_ns": lambda: int(seconds() * 1e9),
        "sleep": sleep,
    }
    for n, f in patched.items():
        setattr(time, n, f)
    try:
        yield
    finally:
        for n, f in saved.items():
            setattr(time, n, f)
