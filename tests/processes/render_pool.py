"""Renders in a parent, then in a multiprocessing.Pool(2) of each start method, then from 4
threads at once: `python tests/processes/render_pool.py`. Prints one line per check; run
by tests/test_processes.py in a subprocess with a timeout, so that a hung child fails
the test instead of hanging it.
"""

from __future__ import annotations

import multiprocessing as mp
import sys
import threading

import numpy as np

import phong
from phong import Light, Object, Scene
from phong._jit import threads as kernel_threads
from phong.scene.shapes import sphere

SCENE = Scene(lights=[Light(), Light(type="point", position=(2.0, 2.0, 3.0))],
              objects=[Object(sphere(slices=64, stacks=32))])


def job(k: int) -> np.ndarray:
    return phong.render(SCENE, 96, 64, shading=("phong", "gouraud")[k % 2]).rgb


def main() -> None:
    parent = [job(0), job(1)]
    print(f"threads {kernel_threads()}", flush=True)
    for method in sys.argv[1:] or ("fork", "spawn", "forkserver"):
        with mp.get_context(method).Pool(2) as pool:
            images = pool.map_async(job, range(4)).get(timeout=180)
        same = all(np.array_equal(img, parent[k % 2]) for k, img in enumerate(images))
        print(f"{method} {'identical' if same else 'DIFFERENT'}", flush=True)
    out: list = [None] * 4

    def run(k: int) -> None:
        out[k] = job(k)

    threads = [threading.Thread(target=run, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    same = all(np.array_equal(img, parent[k % 2]) for k, img in enumerate(out))
    print(f"threads {'identical' if same else 'DIFFERENT'}", flush=True)


if __name__ == "__main__":
    main()
