"""phong against Mesa llvmpipe, side by side in one process: ms per frame and the ratio.

    python benchmarks/bench_render.py            # all rows (a few minutes on 2 cores)
    python benchmarks/bench_render.py --quick    # fewer repeats

Rows: the Stanford bunny (../shared/models) at 1920x1080 with 1 and 8 lights, Gouraud
(Mesa: fixed-function GL_SMOOTH) and Phong shading (Mesa: per-pixel GLSL); spheres of 20k
and 1M triangles; a 4K render with 16 samples (time and peak memory, in a subprocess); and
whole-process `phong render` of the teapot example, cold (empty compile cache) and warm, and
after `phong warmup`.
Ratio = phong / Mesa: below 1.0 phong is faster.
"""

from __future__ import annotations

import argparse
import os
import platform
import resource
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

import mesa  # noqa: E402

import phong  # noqa: E402
from phong import Camera, Light, Material, Object, Scene  # noqa: E402
from phong.scene.shapes import sphere  # noqa: E402

MODELS = ROOT.parent / "shared" / "models"


def lights(n: int) -> list[Light]:
    if n == 1:
        return [Light(direction=(1.0, 1.0, 1.0))]
    return [Light(type="point", position=(3 * np.cos(a), 2.0, 3 * np.sin(a) + 1.0),
                  diffuse=(0.25, 0.25, 0.25), specular=(0.3, 0.3, 0.3))
            for a in np.linspace(0, 2 * np.pi, n, endpoint=False)]


MATERIAL = Material(diffuse=(0.8, 0.7, 0.6), specular=(0.4, 0.4, 0.4), shininess=30.0)


def bunny_scene(n_lights: int) -> Scene:
    from phong.io import load_mesh_file

    mesh = load_mesh_file(MODELS / "stanford-bunny.obj")[0].mesh
    cam = Camera(eye=(-0.02, 0.11, 0.24), target=(-0.02, 0.1, 0.0), near=0.01, far=10.0)
    return Scene(camera=cam, lights=lights(n_lights), objects=[Object(mesh, MATERIAL)])


def sphere_scene(n_triangles: int, n_lights: int) -> Scene:
    slices = int(round(np.sqrt(n_triangles)))
    stacks = n_triangles // (2 * slices) + 1
    cam = Camera(eye=(0.0, 0.0, 3.0))
    return Scene(camera=cam, lights=lights(n_lights),
                 objects=[Object(sphere(slices=slices, stacks=stacks), MATERIAL)])


def time_phong(scene: Scene, w: int, h: int, shading: str, repeats: int, samples=1) -> float:
    phong.render(scene, w, h, shading=shading, samples=samples)  # compile, cache normals
    ts = []
    for _ in range(repeats):
        t = time.perf_counter()
        phong.render(scene, w, h, shading=shading, samples=samples)
        ts.append(time.perf_counter() - t)
    return 1000.0 * float(np.median(ts))


def time_mesa(scene: Scene, w: int, h: int, shading: str, repeats: int) -> float | None:
    if mesa.available() is not None:
        return None
    r = mesa.MesaRenderer(w, h)
    try:
        r.setup(scene, shading)
        return r.time(repeats)
    finally:
        r.close()


def process_time(args: list[str], env=None) -> float:
    t = time.perf_counter()
    subprocess.run(args, check=True, env=env, stdout=subprocess.DEVNULL)
    return time.perf_counter() - t


def peak_4k(samples: int) -> tuple[float, float]:
    """(seconds, peak RSS GiB) of a 3840x2160 teapot render in a fresh process."""
    code = (
        "import time, resource, phong\n"
        f"s = phong.load_scene({str(ROOT / 'examples' / 'teapot.toml')!r})\n"
        f"phong.render(s, 64, 64, samples={samples})\n"
        "t = time.perf_counter()\n"
        f"phong.render(s, 3840, 2160, samples={samples})\n"
        "print(time.perf_counter() - t, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True,
                         text=True).stdout.split()
    return float(out[0]), float(out[1]) / 2**20


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="3 repeats instead of 7")
    args = ap.parse_args()
    repeats = 3 if args.quick else 7
    why = mesa.available()
    peer = "Mesa unavailable: " + why if why else "Mesa " + mesa.MesaRenderer(8, 8).renderer
    print(f"# {time.strftime('%Y-%m-%d')}, {platform.processor() or platform.machine()}, "
          f"{os.cpu_count()} cores, {peer}")
    print("| scene | size | lights | shading | phong ms | Mesa ms | ratio |")
    print("|---|---|---|---|---|---|---|")
    rows = []
    if (MODELS / "stanford-bunny.obj").exists():
        for n in (1, 8):
            for shading in ("gouraud", "phong"):
                rows.append(("bunny 69k", bunny_scene(n), 1920, 1080, n, shading))
    for n_tri, n in ((20_000, 1), (20_000, 8), (1_000_000, 8)):
        for shading in ("gouraud", "phong"):
            rows.append((f"sphere {n_tri // 1000}k", sphere_scene(n_tri, n), 1920, 1080, n,
                         shading))
    # all phong rows first, then all Mesa rows: llvmpipe's worker threads outlive its
    # contexts and would otherwise share the cores with phong's
    ours = [time_phong(scene, w, h, shading, repeats) for _, scene, w, h, _, shading in rows]
    theirs = [time_mesa(scene, w, h, shading, repeats) for _, scene, w, h, _, shading in rows]
    for (name, _, w, h, n, shading), a, b in zip(rows, ours, theirs, strict=True):
        mesa_txt = f"{b:.1f}" if b else "-"
        ratio = f"{a / b:.2f}" if b else "-"
        mesa_kind = " (GLSL)" if shading == "phong" else ""
        print(f"| {name} | {w}x{h} | {n} | {shading}{mesa_kind} | {a:.1f} | {mesa_txt} | "
              f"{ratio} |", flush=True)

    secs, gib = peak_4k(16)
    print(f"\n4K (3840x2160) teapot, phong shading, 16 samples: {secs * 1000:.0f} ms, "
          f"peak RSS {gib:.2f} GiB")
    secs1, gib1 = peak_4k(1)
    print(f"4K (3840x2160) teapot, phong shading, 1 sample: {secs1 * 1000:.0f} ms, "
          f"peak RSS {gib1:.2f} GiB")

    cli = shutil.which("phong")
    if cli:
        out = "/tmp/phong_bench_out.png"
        env = dict(os.environ, NUMBA_CACHE_DIR=f"/tmp/phong_bench_cache_{os.getpid()}")
        runs = [("teapot.toml", [])]
        if (MODELS / "stanford-bunny.obj").exists():
            runs += [("bunny.toml", ["--width", "1920", "--height", "1080", "--samples", "1",
                                     "--shading", shading]) for shading in ("gouraud", "phong")]
        runs.append(("teapot.toml", ["--width", "3840", "--height", "2160", "--samples", "16"]))
        print("\n| whole process `phong render` | cold cache s | warm cache s |\n|---|---|---|")
        for name, extra in runs:
            cmd = [cli, "render", str(ROOT / "examples" / name), "-o", out, "-q", *extra]
            shutil.rmtree(env["NUMBA_CACHE_DIR"], ignore_errors=True)
            cold = process_time(cmd, env)
            warm = min(process_time(cmd, env) for _ in range(3))
            print(f"| examples/{name} {' '.join(extra) or '(800x600, 4 samples)'} | "
                  f"{cold:.2f} | {warm:.2f} |", flush=True)
        shutil.rmtree(env["NUMBA_CACHE_DIR"], ignore_errors=True)
        ahead = process_time([cli, "warmup"], env)  # issue 12, target 7: compiled ahead
        first = process_time([cli, "render", str(ROOT / "examples" / "teapot.toml"), "-o", out,
                              "-q"], env)
        print(f"\n`phong warmup` (render, gl) in an empty cache: {ahead:.1f} s; the teapot's "
              f"first render after it: {first:.2f} s", flush=True)
        shutil.rmtree(env["NUMBA_CACHE_DIR"], ignore_errors=True)
    print(f"peak RSS of this process: "
          f"{resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 2**20:.2f} GiB")


if __name__ == "__main__":
    main()
