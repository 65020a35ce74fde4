"""Rendering in processes and threads (issue 8): after a render in the parent, children of
every multiprocessing start method render (fork is what PyTorch's DataLoader workers use;
the kernels' thread pool is made again in the child), and four threads render at once, each
image identical to the parent's."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parent / "processes" / "render_pool.py"


def run_pool(*methods: str) -> list[str]:
    try:
        done = subprocess.run([sys.executable, str(SCRIPT), *methods], capture_output=True,
                              text=True, timeout=300)
    except subprocess.TimeoutExpired as e:
        pytest.fail(f"a render hung: {e.stdout!r} {e.stderr!r}"[-2000:])
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout.splitlines()


@pytest.mark.skipif(sys.platform == "win32", reason="fork and forkserver are POSIX")
def test_renders_in_forked_spawned_and_forkserver_children_and_threads():
    """The kernels' threads are phong's own (`phong._jit.run_parallel`): a forked child,
    whose copy of the pool has no threads, makes its own and renders."""
    lines = run_pool("fork", "spawn", "forkserver")
    assert lines[0].startswith("threads "), lines
    assert lines[1:] == ["fork identical", "spawn identical", "forkserver identical",
                         "threads identical"], lines
