"""Interrupts during a save (issue 7): SIGTERM and SIGHUP, as `timeout`, Docker, systemd and
a closed terminal send them, clean up as SIGINT does; SIGKILL leaves a temporary file named
for its process, which the next write to the same output removes.

Each test renders a large 16-bit PNG in a subprocess (`python -m phong render`), waits for
its temporary file to appear (the save has begun), then sends the signal.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image as PILImage
from test_cli import SCENE as CLI_SCENE

from phong.io.atomic import remove_stale, write_atomic

pytestmark = pytest.mark.skipif(sys.platform == "win32", reason="POSIX signals")

# test_cli's scene, large enough that its 16-bit PNG takes a while to encode
SCENE = CLI_SCENE.replace("width = 32", "width = 2400").replace("height = 24", "height = 2400")


def temporaries(folder: Path) -> list[Path]:
    return sorted(folder.glob(".out.png.phong-*.tmp"))


def render_and_signal(folder: Path, signum: int) -> subprocess.CompletedProcess:
    """Start a render to folder/out.png; send `signum` once its temporary file exists."""
    scene = folder / "big.toml"
    scene.write_text(SCENE)
    p = subprocess.Popen([sys.executable, "-m", "phong", "render", str(scene), "-o",
                          str(folder / "out.png"), "--bits", "16", "-q"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 240
    while p.poll() is None and not temporaries(folder) and time.monotonic() < deadline:
        time.sleep(0.001)
    sent = p.poll() is None
    if sent:
        p.send_signal(signum)
    out, err = p.communicate(timeout=240)
    if not sent:
        pytest.skip(f"the save ended before the signal could be sent (exit {p.returncode})")
    return subprocess.CompletedProcess(p.args, p.returncode, out, err)


@pytest.mark.parametrize("name", ["SIGTERM", "SIGHUP", "SIGINT"])
def test_a_stop_signal_mid_save_leaves_the_old_output_and_no_temporary(tmp_path, name):
    signum = getattr(signal, name)
    (tmp_path / "out.png").write_bytes(b"known bytes")
    run = render_and_signal(tmp_path, signum)
    assert run.returncode == (130 if name == "SIGINT" else 128 + signum), run.stderr
    assert len(run.stderr.splitlines()) == 1 and "Traceback" not in run.stderr, run.stderr
    assert run.stderr.startswith("phong: ")
    assert (tmp_path / "out.png").read_bytes() == b"known bytes"
    assert temporaries(tmp_path) == []


def test_sigkill_debris_is_removed_by_the_next_write_to_that_output(tmp_path):
    run = render_and_signal(tmp_path, signal.SIGKILL)
    assert run.returncode == -signal.SIGKILL
    left = temporaries(tmp_path)
    assert len(left) == 1  # SIGKILL cannot be caught: its temporary stays, named for it
    assert not (tmp_path / "out.png").exists()
    scene = tmp_path / "big.toml"
    scene.write_text(SCENE.replace("2400", "64"))
    done = subprocess.run([sys.executable, "-m", "phong", "render", str(scene), "-o",
                           str(tmp_path / "out.png"), "-q"], capture_output=True, text=True,
                          timeout=240)
    assert done.returncode == 0, done.stderr
    assert temporaries(tmp_path) == []
    assert np.asarray(PILImage.open(tmp_path / "out.png")).shape[:2] == (64, 64)


def test_only_dead_writers_files_are_removed(tmp_path):
    """A temporary of a process still running (another writer of the same output) stays;
    one of a finished process, or of another output, is judged on its own."""
    out = tmp_path / "out.png"
    live = tmp_path / f".out.png.phong-{_host()}-{os.getppid()}-abc123.tmp"
    other = tmp_path / ".other.png.phong-x-1-abc.tmp"
    dead_pid = _dead_pid()
    dead = tmp_path / f".out.png.phong-{_host()}-{dead_pid}-zz9.tmp"
    for p in (live, other, dead):
        p.write_bytes(b"partial")
    assert remove_stale(out) == [dead]
    write_atomic(out, b"new")
    assert out.read_bytes() == b"new"
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(["out.png", live.name,
                                                                 other.name])


def _host() -> str:
    from phong.io import atomic

    return atomic._HOST


def _dead_pid() -> int:
    p = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                       capture_output=True, text=True, check=True)
    return int(p.stdout)
