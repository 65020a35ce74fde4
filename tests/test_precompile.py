"""`phong warmup` / `phong.warmup()` (issue 12, target 7): the kernels compiled ahead, so
that a later process's first render loads them from the cache instead of compiling."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import pytest

import phong
from phong import _jit
from phong.apps.cli import main
from phong.precompile import PARTS, part_names


def test_an_unknown_part_is_refused_by_name():
    with pytest.raises(phong.InputError, match="'shading'.*render, gl, textures"):
        phong.warmup(["shading"])
    with pytest.raises(phong.InputError, match="part 3; expected"):
        phong.warmup([3])
    with pytest.raises(phong.InputError, match="parts = 5; expected names"):
        phong.warmup(5)  # type: ignore[arg-type]
    assert part_names("gl") == ["gl"] and part_names(["gl", "all"]) == list(PARTS)


def test_the_cli_refuses_an_unknown_part(capsys):
    assert main(["warmup", "everything"]) == 2
    assert capsys.readouterr().err.endswith(
        "phong: error: unknown warm-up part 'everything'; expected one of render, gl, "
        "textures, shadows, trace or all\n")


def test_each_part_is_reported_and_the_notice_restored(capsys):
    seen = []
    before = _jit.ANNOUNCE
    seconds = phong.warmup(["gl", "gl"], report=lambda part, s: seen.append((part, s)))
    assert list(seconds) == ["gl"] and [p for p, _ in seen] == ["gl"]  # once each
    assert seconds["gl"] >= 0.0 and _jit.ANNOUNCE == before
    assert main(["warmup", "gl"]) == 0
    assert "phong: gl: " in capsys.readouterr().err
    assert main(["warmup"]) == 0  # the default parts
    err = capsys.readouterr().err
    assert "phong: render: " in err and "phong: gl: " in err


@pytest.mark.skipif(not _jit.STAMPED_CACHE or _jit.numba.config.DISABLE_JIT,
                    reason="needs numba's on-disk cache, as phong stamps it")
def test_after_a_warmup_a_new_process_compiles_nothing_for_its_gl_frame(tmp_path):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    done = subprocess.run([sys.executable, "-m", "phong", "warmup", "gl"], env=env,
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "phong: gl: " in done.stderr
    frame = textwrap.dedent("""
        from phong import gl
        from phong._jit import KERNELS
        from phong.precompile import _gl
        _gl()
        print(sum(sum(k.stats.cache_misses.values()) for k in KERNELS),
              sum(sum(k.stats.cache_hits.values()) for k in KERNELS))
    """)
    done = subprocess.run([sys.executable, "-c", frame], env=env, capture_output=True,
                          text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-2000:]
    misses, hits = map(int, done.stdout.split())
    assert misses == 0 and hits > 0, (misses, hits)  # every kernel it ran came from the cache
