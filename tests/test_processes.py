"""Rendering in processes and threads (issue 8): after a render in the parent, children of
every multiprocessing start method render (fork is what PyTorch's DataLoader workers use;
GNU OpenMP's threading layer hangs them), and four threads render at once, each image
identical to the parent's."""

from __future__ import annotations

import os
import platform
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
@pytest.mark.skipif(platform.machine() not in ("x86_64", "AMD64"),
                    reason="the tbb wheel (numba's fork-safe layer) is built for x86-64 only")
def test_renders_in_forked_spawned_and_forkserver_children_and_threads():
    lines = run_pool("fork", "spawn", "forkserver")
    assert lines[0] == "layer tbb", lines  # the fork-safe, thread-safe layer (pyproject)
    assert lines[1:] == ["fork identical", "spawn identical", "forkserver identical",
                         "threads identical"], lines


def test_omp_fork_is_announced_before_it_hangs():
    """Where TBB is missing numba falls back to GNU OpenMP: a fork after a render then
    warns (the child would hang; this test does not fork into it)."""
    code = ("import os, warnings, phong\n"
            "from phong import Light, Object, Scene\n"
            "from phong.scene.shapes import sphere\n"
            "phong.render(Scene(lights=[Light()], objects=[Object(sphere())]), 16, 16)\n"
            "from phong._jit import _before_fork\n"
            "with warnings.catch_warnings(record=True) as w:\n"
            "    warnings.simplefilter('always')\n"
            "    _before_fork()\n"
            "print([str(x.message) for x in w])\n")
    env = dict(os.environ, NUMBA_THREADING_LAYER="omp")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=300, env=env)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "OpenMP threading layer" in done.stdout and "spawn" in done.stdout
