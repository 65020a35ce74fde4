"""This tree against an earlier revision of phong, in one process, frame by frame.

    python benchmarks/bench_ab.py b9e2503          # a commit, tag or branch
    python benchmarks/bench_ab.py HEAD~3 --repeats 21

The revision's package is extracted with `git archive` into a temporary folder and imported
under another name (phong_ab), beside this tree's `phong`; every row then alternates one
frame of each, so both see the same machine at the same moment (on a shared, noisy machine
this resolves differences of a few percent that separate runs cannot). Each figure is the
fastest of --repeats frames after a warm-up frame (the first run of a new revision compiles
its kernels into the temporary folder). Rows use the public API only (scene files,
`phong.render`, `phong.gl` programs), so any revision with that API can be compared.
Ratio = this tree / the revision: below 1.0 this tree is faster.
"""

from __future__ import annotations

import argparse
import importlib
import re
import subprocess
import sys
import tarfile
import tempfile
import time
from io import BytesIO
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MODELS = ROOT.parent / "shared" / "models"
sys.path.insert(0, str(ROOT / "tests"))


def import_revision(rev: str, folder: Path):
    """The package `phong` of revision `rev`, imported as `phong_ab`."""
    tar = subprocess.run(["git", "-C", str(ROOT), "archive", rev, "src/phong"],
                         check=True, capture_output=True).stdout
    with tarfile.open(fileobj=BytesIO(tar)) as t:
        t.extractall(folder, filter="data")
    package = folder / "phong_ab"
    (folder / "src" / "phong").rename(package)
    for path in package.rglob("*.py"):
        text = path.read_text()
        text = re.sub(r"\bphong\.", "phong_ab.", text)
        text = re.sub(r"^(\s*)(from|import) phong\b", r"\1\2 phong_ab", text, flags=re.M)
        path.write_text(text)
    sys.path.insert(0, str(folder))
    return importlib.import_module("phong_ab")


def render_rows():
    rows = []
    for example, shading, samples in [("sphere", "gouraud", 1), ("sphere", "phong", 1),
                                      ("sphere", "flat", 1), ("teapot", "phong", 4),
                                      ("teapot", "gouraud", 16), ("three_lights", "phong", 1),
                                      ("spot", "gouraud", 1)]:
        rows.append((f"{example} {shading} {samples} sample(s) 1920x1080", example, shading,
                     samples))
    if (MODELS / "stanford-bunny.obj").exists():
        rows += [("bunny gouraud 1920x1080", "bunny", "gouraud", 1),
                 ("bunny phong 1920x1080", "bunny", "phong", 1)]
    return rows


def best_of(fa, fb, repeats):
    fa(), fb()
    ta, tb = [], []
    for _ in range(repeats):
        t = time.perf_counter()
        fa()
        ta.append(time.perf_counter() - t)
        t = time.perf_counter()
        fb()
        tb.append(time.perf_counter() - t)
    return 1000 * min(ta), 1000 * min(tb)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("revision", help="the git revision to compare with, e.g. HEAD~1")
    ap.add_argument("--repeats", type=int, default=15)
    args = ap.parse_args()
    from gl.programs import PROGRAMS

    import phong
    from phong import gl

    with tempfile.TemporaryDirectory(prefix="phong_ab_") as tmp:
        other = import_revision(args.revision, Path(tmp))
        other_gl = importlib.import_module("phong_ab.gl")
        print(f"# {time.strftime('%Y-%m-%d')}: this tree (A) against {args.revision} (B), "
              f"fastest of {args.repeats} alternated frames")
        print("| row | A ms | B ms | A / B |\n|---|---|---|---|")
        for name, example, shading, samples in render_rows():
            path = ROOT / "examples" / f"{example}.toml"
            sa, sb = phong.load_scene(path), other.load_scene(path)
            kw = {"shading": shading, "samples": samples}
            a, b = best_of(lambda sa=sa, kw=kw: phong.render(sa, 1920, 1080, **kw),
                           lambda sb=sb, kw=kw: other.render(sb, 1920, 1080, **kw),
                           args.repeats)
            print(f"| {name} | {a:.1f} | {b:.1f} | {a / b:.3f} |", flush=True)
        for name in ("eight_lights", "quadrics", "glut_solids", "display_lists",
                     "client_arrays", "immediate_mode_smooth"):
            fn, w, h = PROGRAMS[name]
            ca, cb = gl.Context(w, h), other_gl.Context(w, h)

            def frame_a(fn=fn, ca=ca):
                ca.make_current()
                fn(gl)
                gl.glFinish()

            def frame_b(fn=fn, cb=cb):
                cb.make_current()
                fn(other_gl)
                other_gl.glFinish()

            a, b = best_of(frame_a, frame_b, args.repeats)
            print(f"| phong.gl program {name} {w}x{h} | {a:.2f} | {b:.2f} | {a / b:.3f} |",
                  flush=True)


if __name__ == "__main__":
    main()
