"""What shadows, textures and reflection maps cost: each scene with and without them.

    python benchmarks/bench_maps.py            # 7 repeats per row
    python benchmarks/bench_maps.py --quick    # 3

Rows, at 1920x1080, 1 sample, median ms of warm renders:
- the Stanford bunny (examples/meshes/stanford-bunny.ply.gz) on a floor, 2 lights, Gouraud and
  Phong shading: no shadows against both lights shadow-mapped (2048² maps, 3x3 PCF); the
  issue's bar is a ratio <= 2;
- Spot the cow (examples/meshes/spot.glb.gz) untextured against its 1024² texture, trilinear;
- the mirror example's teapot and sphere without and with the environment map;
- textured Spot as a GL program (client arrays, gluBuild2DMipmaps, GL_LINEAR_MIPMAP_LINEAR,
  GL_MODULATE, one light) on phong.gl and on Mesa's llvmpipe through PyOpenGL; the issue's
  bar is phong.gl / Mesa <= 1.5.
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
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT / "benchmarks"))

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


def spot_program(w: int, h: int):
    """setup(g), frame(g) of a GL program drawing textured Spot (either GL namespace)."""
    from phong.scene.mesh import with_normals

    (spot,) = phong.load_mesh(ROOT / "examples" / "meshes" / "spot.glb.gz")
    mesh = with_normals(spot.mesh)
    pos = np.ascontiguousarray(mesh.positions, np.float32)
    nrm = np.ascontiguousarray(mesh.normals, np.float32)
    uv = np.ascontiguousarray(mesh.uvs, np.float32)
    idx = np.ascontiguousarray(mesh.faces.reshape(-1), np.uint32)
    tex = spot.material.texture
    rgb = np.ascontiguousarray((tex.texels[::-1, :, :3] * 255 + 0.5).astype(np.uint8))

    def setup(g):
        g.glViewport(0, 0, w, h)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
        g.glMatrixMode(g.GL_PROJECTION)
        g.glLoadIdentity()
        g.gluPerspective(40.0, w / h, 0.1, 20.0)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glLoadIdentity()
        g.gluLookAt(-1.9, 1.1, -2.1, 0.0, 0.1, 0.0, 0, 1, 0)
        g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
        texture = g.glGenTextures(1)
        g.glBindTexture(g.GL_TEXTURE_2D, texture)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.gluBuild2DMipmaps(g.GL_TEXTURE_2D, g.GL_RGB, rgb.shape[1], rgb.shape[0], g.GL_RGB,
                            g.GL_UNSIGNED_BYTE, rgb)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR_MIPMAP_LINEAR)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_LINEAR)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_MODULATE)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_NORMAL_ARRAY)
        g.glEnableClientState(g.GL_TEXTURE_COORD_ARRAY)
        g.glVertexPointer(3, g.GL_FLOAT, 0, pos)
        g.glNormalPointer(g.GL_FLOAT, 0, nrm)
        g.glTexCoordPointer(2, g.GL_FLOAT, 0, uv)

    def frame(g):
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        g.glDrawElements(g.GL_TRIANGLES, idx.size, g.GL_UNSIGNED_INT, idx)
        g.glFinish()

    return setup, frame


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
    from bench_gl import time_mesa, time_phong

    setup, frame = spot_program(1920, 1080)
    ours = time_phong(setup, frame, 1920, 1080, repeats)
    theirs = time_mesa(setup, frame, 1920, 1080, repeats)
    print("\n| GL program, 1920x1080 | phong.gl ms | Mesa ms | ratio |\n|---|---|---|---|")
    print(f"| Spot 5.9k, 1024² texture, GL_LINEAR_MIPMAP_LINEAR, 1 light | {ours:.1f} | "
          f"{theirs and f'{theirs:.1f}' or '-'} | {theirs and f'{ours / theirs:.2f}' or '-'} |")


if __name__ == "__main__":
    main()
