"""What shadows, textures and reflection maps cost: each scene with and without them.

    python benchmarks/bench_maps.py            # 7 repeats per row
    python benchmarks/bench_maps.py --quick    # 3

Rows, at 1920x1080, 1 sample, median ms of warm renders:
- the Stanford bunny (examples/meshes/stanford-bunny.ply.gz) on a floor, 2 lights, Gouraud and
  Phong shading: no shadows against both lights shadow-mapped (2048² maps, 3x3 PCF); the
  issue's bar is a ratio <= 2;
- Spot the cow (examples/meshes/spot.glb.gz) untextured against its 1024² texture, trilinear;
- the mirror example's teapot and sphere without and with the environment map.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

import phong  # noqa: E402
from phong.scene.shapes import plane  # noqa: E402


def timed(scene: phong.Scene, shading: str, repeats: int, **kw) -> float:
    phong.render(scene, 1920, 1080, shading=shading, samples=1, **kw)  # compile, caches
    ts = []
    for _ in range(repeats):
        t = time.perf_counter()
        phong.render(scene, 1920, 1080, shading=shading, samples=1, **kw)
        ts.append(time.perf_counter() - t)
    return 1000.0 * float(np.median(ts))


def bunny_scene() -> phong.Scene:
    (bunny,) = phong.load_mesh(ROOT / "examples" / "meshes" / "stanford-bunny.ply.gz")
    lo, hi = bunny.mesh.bounds
    floor = phong.Object(plane(size=0.5), phong.Material(diffuse=(0.7, 0.7, 0.7)),
                         transform=phong.transform_matrix(translate=(0.0, float(lo[1]), 0.0)))
    lights = [phong.Light(type="directional", direction=(0.5, 1.0, 0.4), shadows=True,
                          diffuse=(0.7, 0.7, 0.7)),
              phong.Light(type="point", position=(-0.15, 0.3, 0.2), shadows=True,
                          diffuse=(0.4, 0.4, 0.5))]
    cam = phong.Camera(eye=(-0.02, 0.14, 0.28), target=(-0.02, 0.09, 0.0), near=0.01, far=10)
    return phong.Scene(camera=cam, lights=lights, objects=[
        bunny.replace(material=phong.Material(diffuse=(0.8, 0.7, 0.6),
                                              specular=(0.4, 0.4, 0.4), shininess=30)),
        floor], shadows=phong.ShadowSettings(resolution=2048, pcf=3))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="3 repeats instead of 7")
    repeats = 3 if ap.parse_args().quick else 7
    print(f"# {time.strftime('%Y-%m-%d')}, {platform.processor() or platform.machine()}, "
          f"{os.cpu_count()} cores, 1920x1080, 1 sample, median of {repeats}")
    print("| scene | shading | without ms | with ms | ratio |")
    print("|---|---|---|---|---|")
    bunny = bunny_scene()
    for shading in ("gouraud", "phong"):
        a = timed(bunny, shading, repeats, shadows=False)
        b = timed(bunny, shading, repeats)
        print(f"| bunny 69k + floor, 2 lights: shadows (2 x 2048² maps, 1 of them a cube) | "
              f"{shading} | {a:.1f} | {b:.1f} | {b / a:.2f} |", flush=True)
    cow = phong.load_scene(ROOT / "examples" / "spot_cow.toml")
    cow = cow.replace(lights=[li.replace(shadows=False) for li in cow.lights])
    plain = cow.replace(objects=[o.replace(material=o.material.replace(texture=None))
                                 for o in cow.objects])
    for shading in ("gouraud", "phong"):
        a = timed(plain, shading, repeats)
        b = timed(cow, shading, repeats)
        print(f"| Spot 5.9k: its 1024² texture, trilinear | {shading} | {a:.1f} | {b:.1f} | "
              f"{b / a:.2f} |", flush=True)
    mirror = phong.load_scene(ROOT / "examples" / "mirror.toml")
    a = timed(mirror.replace(environment=None), "phong", repeats, background=(0, 0, 0))
    b = timed(mirror, "phong", repeats)
    print(f"| mirror: environment map (1024x512) and background | phong | {a:.1f} | {b:.1f} | "
          f"{b / a:.2f} |", flush=True)


if __name__ == "__main__":
    main()
