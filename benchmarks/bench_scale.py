"""Scale: time and peak memory against triangle count and against resolution, for
`phong.render`, `phong.gl` and Mesa llvmpipe (the same GL program through PyOpenGL).

    python benchmarks/bench_scale.py [--quick] [--rounds N] [--plot benchmarks/scaling.png]
        [--json benchmarks/scaling.json]

Each point runs in its own process (so that its peak resident memory, `ru_maxrss`, is its
own): a UV sphere of N triangles (`phong.scene.shapes.sphere`), one positional light,
smooth shading (Gouraud), the whole sphere in view. ms per frame is the median of the
timed frames after a warm-up frame (compiled kernels come from numba's cache: run any
render once first), the fastest of --rounds processes per peer, alternated (the machine's
noise is the rounds' spread); peak memory is the process's, Python, NumPy and the mesh
included.
The triangle sweep is at 1920x1080; the resolution sweep draws 100k triangles from 512x512
to 3840x2160. --quick stops the triangle sweep at 1M.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent
TRIANGLES = (10_000, 100_000, 1_000_000, 10_000_000)
RESOLUTIONS = ((512, 512), (1024, 1024), (1920, 1080), (3840, 2160))
PEERS = ("render", "gl", "mesa")


def sphere_arrays(n_triangles: int):
    from phong.scene.shapes import sphere

    slices = int(round(np.sqrt(n_triangles)))
    m = sphere(slices=slices, stacks=max(n_triangles // (2 * slices), 2))
    return m


def child(peer: str, n_triangles: int, w: int, h: int, repeats: int) -> dict:
    """One point, in this process: {"ms": median frame, "rss_gib": peak, "triangles": F}."""
    mesh = sphere_arrays(n_triangles)
    with contextlib.ExitStack() as stack:
        if peer == "render":
            import phong
            from phong import Camera, Light, Material, Object, Scene

            scene = Scene(camera=Camera(eye=(0.0, 0.0, 4.0), fov_y=40.0),
                          lights=[Light(type="point", position=(3.0, 2.0, 0.0))],
                          objects=[Object(mesh, Material(specular=(0.5, 0.5, 0.5),
                                                         shininess=30.0))])

            def run():
                phong.render(scene, w, h, shading="gouraud")
        else:
            sys.path.insert(0, str(ROOT))
            import bench_gl

            arrays = (mesh.positions.astype(np.float32), mesh.normals.astype(np.float32),
                      mesh.faces.astype(np.uint32).reshape(-1))
            setup, draw = bench_gl.make_program(arrays, w, h, 1, "smooth")
            if peer == "gl":
                from phong import gl as g

                g.Context(w, h)
            else:
                ns, why = bench_gl.mesa_namespace()
                if ns is None:
                    return {"error": why}
                g = stack.enter_context(bench_gl.mesa_context(w, h))
            setup(g)

            def run():
                draw(g)
        run()  # warm-up
        ts = []
        for _ in range(repeats):
            t = time.perf_counter()
            run()
            ts.append(time.perf_counter() - t)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 2**20  # KiB -> GiB
    return {"ms": 1000 * float(np.median(ts)), "rss_gib": peak,
            "triangles": int(mesh.faces.shape[0])}


def measure(n_triangles: int, w: int, h: int, repeats: int, rounds: int) -> dict:
    """Each peer's point, the peers alternated `rounds` times (a new process each): the
    fastest frame time of the rounds, the largest peak memory."""
    best: dict = {}
    for _ in range(rounds):
        for peer in PEERS:
            r = point(peer, n_triangles, w, h, repeats)
            old = best.get(peer)
            if old is None or "error" in old:
                best[peer] = r
            elif "error" not in r:
                best[peer] = {**old, "ms": min(old["ms"], r["ms"]),
                              "rss_gib": max(old["rss_gib"], r["rss_gib"])}
    return best


def point(peer: str, n_triangles: int, w: int, h: int, repeats: int) -> dict:
    """`child` in a new process; {"error": ...} when it fails (its last line of stderr)."""
    cmd = [sys.executable, __file__, "--child", peer, str(n_triangles), str(w), str(h),
           str(repeats)]
    done = subprocess.run(cmd, capture_output=True, text=True, env=os.environ.copy())
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or [f"exit status {done.returncode}"])[-1]
        return {"error": last}
    return json.loads(done.stdout.strip().splitlines()[-1])


def _cell(r: dict) -> tuple[str, str]:
    if "error" in r:
        return "failed", r["error"][:60]
    return f"{r['ms']:.1f}", f"{r['rss_gib']:.2f}"


def table(title: str, rows: list) -> None:
    print(f"\n{title}\n")
    print("| triangles | size | phong.render ms | GiB | phong.gl ms | GiB | Mesa ms | GiB | "
          "gl / Mesa |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n, (w, h), res in rows:
        cells = [c for peer in PEERS for c in _cell(res[peer])]
        ok = "error" not in res["gl"] and "error" not in res["mesa"]
        ratio = f"{res['gl']['ms'] / res['mesa']['ms']:.2f}" if ok else "-"
        tris = res["gl"].get("triangles", n)
        print(f"| {tris:,} | {w}x{h} | {' | '.join(cells)} | {ratio} |")


def plot(path: Path, by_count: list, by_size: list) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import NullLocator

    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    labels = {"render": "phong.render", "gl": "phong.gl", "mesa": "Mesa llvmpipe"}
    for col, (rows, xs, xlabel) in enumerate((
            (by_count, [r[0] for r in by_count], "triangles (1920x1080)"),
            (by_size, [r[1][0] * r[1][1] for r in by_size], "pixels (100k triangles)"))):
        for peer in PEERS:
            ok = [(x, r[2][peer]) for x, r in zip(xs, rows, strict=True)
                  if "error" not in r[2][peer]]
            for row, key in ((0, "ms"), (1, "rss_gib")):
                axes[row, col].plot([x for x, _ in ok], [v[key] for _, v in ok], "o-",
                                    label=labels[peer])
        for row, ylabel in ((0, "ms per frame"), (1, "peak memory (GiB)")):
            ax = axes[row, col]
            ax.set_xscale("log")
            ax.set_yscale("log" if row == 0 else "linear")
            ax.set_xticks(xs, [f"{x:,}" if col == 0 else f"{r[1][0]}x{r[1][1]}"
                               for x, r in zip(xs, rows, strict=True)], fontsize=8)
            ax.xaxis.set_minor_locator(NullLocator())
            ax.set_xlabel(xlabel)
            ax.set_ylabel(ylabel)
            ax.grid(True, alpha=0.3)
            ax.legend()
    fig.suptitle(f"phong and Mesa llvmpipe, a lit sphere, {time.strftime('%Y-%m-%d')}")
    fig.tight_layout()
    tmp = path.with_name(path.name + ".tmp.png")
    fig.savefig(tmp, dpi=90)
    os.replace(tmp, path)
    print(f"\nwrote {path}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="triangles up to 1M only")
    ap.add_argument("--plot", type=Path, default=None, help="write the plot (a PNG) here")
    ap.add_argument("--json", type=Path, default=None,
                    help="also write the measurements here (read back by --from-json)")
    ap.add_argument("--from-json", type=Path, default=None,
                    help="print (and --plot) measurements written by --json, measuring none")
    ap.add_argument("--rounds", type=int, default=2,
                    help="processes per point and peer, alternated (the fastest is kept)")
    ap.add_argument("--child", nargs=5, metavar=("PEER", "N", "W", "H", "REPEATS"),
                    help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        peer, n, w, h, repeats = args.child
        print(json.dumps(child(peer, int(n), int(w), int(h), int(repeats))))
        return
    if args.from_json is not None:
        saved = json.loads(args.from_json.read_text())
        by_count = [(n, tuple(size), res) for n, size, res in saved["by_count"]]
        by_size = [(n, tuple(size), res) for n, size, res in saved["by_size"]]
        print(f"# {saved['date']}, from {args.from_json}")
    else:
        counts = [n for n in TRIANGLES if not args.quick or n <= 1_000_000]
        print(f"# {time.strftime('%Y-%m-%d')}, each point its own process, the fastest of "
              f"{args.rounds} alternated")
        by_count = []
        for n in counts:
            repeats = 3 if n >= 1_000_000 else 7
            by_count.append((n, (1920, 1080), measure(n, 1920, 1080, repeats, args.rounds)))
        by_size = [(100_000, (w, h), measure(100_000, w, h, 5, args.rounds))
                   for w, h in RESOLUTIONS]
        if args.json is not None:
            tmp = args.json.with_name(args.json.name + ".tmp")
            tmp.write_text(json.dumps({"date": time.strftime("%Y-%m-%d"),
                                       "by_count": by_count, "by_size": by_size}, indent=1))
            os.replace(tmp, args.json)
    table("Against triangle count (1920x1080):", by_count)
    table("Against resolution (100k triangles):", by_size)
    if args.plot is not None:
        plot(args.plot, by_count, by_size)


if __name__ == "__main__":
    main()
