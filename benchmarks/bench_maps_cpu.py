"""bench_maps' shadow and texturing rows as single-threaded CPU time: steadier than wall time
on a shared machine, for A/B runs of two revisions.

    python benchmarks/bench_maps_cpu.py [--repeats 9]
    PYTHONPATH=/path/to/other/src python benchmarks/bench_maps_cpu.py   # another revision

Each figure is the fastest of --repeats frames' `time.process_time` with one numba thread
(NUMBA_NUM_THREADS=1, set here before numba loads), after a warm-up frame.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ["NUMBA_NUM_THREADS"] = "1"
sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_maps import bunny_scene, spot_program  # noqa: E402

import phong  # noqa: E402


def fastest_ms(fn, repeats: int) -> float:
    fn()  # compile, caches
    best = float("inf")
    for _ in range(repeats):
        t = time.process_time()
        fn()
        best = min(best, time.process_time() - t)
    return 1000.0 * best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=9)
    repeats = ap.parse_args().repeats
    print(f"# {phong.__file__}: 1 thread, CPU ms, fastest of {repeats}")
    scene = bunny_scene()
    for shading in ("gouraud", "phong"):
        a, b = (fastest_ms(lambda s=s, m=shading: phong.render(scene, 1920, 1080, shading=m,
                                                               shadows=s), repeats)
                for s in (False, True))
        print(f"bunny + floor, 2 shadowed lights, {shading}: {a:.1f} / {b:.1f} "
              f"(ratio {b / a:.2f})", flush=True)
    from phong import gl

    setup, frame = spot_program(1920, 1080)
    gl.Context(1920, 1080)
    setup(gl)
    textured = fastest_ms(lambda: frame(gl), repeats)
    gl.glDisable(gl.GL_TEXTURE_2D)
    plain = fastest_ms(lambda: frame(gl), repeats)
    print(f"textured Spot GL frame: {textured:.1f} (untextured {plain:.1f}, texturing "
          f"{textured - plain:.1f})")


if __name__ == "__main__":
    main()
