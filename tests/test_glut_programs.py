"""Real GLUT programs, unmodified, under `phong run` and on Mesa with freeglut.

The programs are other people's: the Red Book examples ported to PyOpenGL by Jason Petrone
(SGI's free licence, in each file), NeHe's lessons and the others of PyOpenGL-Demo 3.1.1
(BSD), installed from the package registry with the test extra (`PyOpenGL-Demo`); nothing of
them is copied into this project. Each runs twice from its own folder, as written:

- under `phong run` (`phong.run.run_program`): phong.gl serves OpenGL.GL, OpenGL.GLU and
  OpenGL.GLUT, no display or GL library;
- on Mesa: PyOpenGL with GLX on a virtual X server (Debian's xvfb and freeglut,
  LIBGL_ALWAYS_SOFTWARE=1: llvmpipe), GLUT's loop replaced by the same deterministic loop
  (`tests/glut/mesa_run.py`), so that frame K is frame K on both (same input, timers, idle
  calls and virtual clock; `random` seeded with 0 on both).

The bar, per frame, as the `phong.gl` conformance suite's: on pixels not within one pixel of
an edge (a colour step over 12/255 between neighbours in either image: silhouettes, lines,
flat-shaded faces' borders, text), every channel within 2/255, and at most 0.5% of all
pixels over it.
"""

from __future__ import annotations

import importlib.util
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

HERE = Path(__file__).resolve().parent
OUTPUT = HERE / "output" / "glut"
INTERIOR_TOLERANCE = 2
OUTLIER_BUDGET = 0.005
EDGE_STEP = 12

# (program in PyOpenGL-Demo's OpenGL_Demo package, frames, scripted input as phong run's
# --keys / --mouse, in order)
PROGRAMS = {
    "redbook_teapots": ("redbook/teapots.py", 1, []),
    "redbook_scene": ("redbook/scene.py", 1, []),
    "redbook_smooth": ("redbook/smooth.py", 1, []),
    "redbook_hello": ("redbook/hello.py", 1, []),
    "redbook_cube": ("redbook/cube.py", 1, []),
    "redbook_movelight": ("redbook/movelight.py", 3, [["mouse", "left,100,100 left,100,100"]]),
    "redbook_double": ("redbook/double.py", 4, [["mouse", "left,10,10"]]),
    "redbook_drawf": ("redbook/drawf.py", 1, []),
    "redbook_lines": ("redbook/lines.py", 1, []),
    "glut_gears": ("GLUT/gears.py", 3, [["keys", "z Up"]]),
    "nehe_lesson2": ("NeHe/lesson2.py", 1, []),
    "nehe_lesson4": ("NeHe/lesson4.py", 3, []),
    "nehe_lesson5": ("NeHe/lesson5.py", 3, []),
    "nehe_lesson6": ("NeHe/lesson6.py", 2, []),
    "proesch_color_cube": ("proesch/colorCube/colorCube.py", 2, []),
    "proesch_simple_animation": ("proesch/simple/simpleAnimation.py", 3, []),
    "proesch_textured_quad": ("proesch/simpleTexture/texturedQuad.py", 1, []),
    "tom_checker": ("GLUT/tom/checker.py", 2, []),
    "tom_cone": ("GLUT/tom/cone.py", 2, []),
    "tom_conechecker": ("GLUT/tom/conechecker.py", 2, []),
    "tom_lorentz": ("GLUT/tom/lorentz.py", 2, []),
    "proesch_interaction_pot": ("proesch/interactionMatrix/interactionPot.py", 2,
                                [["mouse", "left,150,150,down drag,180,170 left,180,170,up"]]),
}


def demo_root() -> Path | None:
    spec = importlib.util.find_spec("OpenGL_Demo")
    if spec is None or not spec.submodule_search_locations:
        return None
    return Path(list(spec.submodule_search_locations)[0])


def _need(what: bool, why: str) -> None:
    if not what:
        if os.environ.get("CI") == "true":
            pytest.fail(f"CI needs {why}")
        pytest.skip(why)


def run_phong(path: Path, frames: int, script: list) -> np.ndarray:
    from phong.run import parse_keys, parse_mouse, run_program

    events = []
    for kind, text in script:
        events += parse_keys(text) if kind == "keys" else parse_mouse(text)
    cwd = os.getcwd()
    os.chdir(path.parent)
    try:
        result = run_program(path, frames=frames, events=events, timeout=600, seed=0)
    finally:
        os.chdir(cwd)
    return np.stack(result.frames)


def run_mesa(path: Path, frames: int, script: list, out: Path) -> np.ndarray:
    env = {k: v for k, v in os.environ.items() if k not in ("PYOPENGL_PLATFORM", "DISPLAY")}
    env["LIBGL_ALWAYS_SOFTWARE"] = "1"
    src = str(HERE.parent / "src")
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    run = subprocess.run(["xvfb-run", "-a", sys.executable, str(HERE / "glut" / "mesa_run.py"),
                          str(path), str(out), str(frames), json.dumps(script)],
                         cwd=path.parent, env=env, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr[-3000:]
    return np.load(out)


def edges(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Pixels within one pixel of a colour step over EDGE_STEP in either image."""
    mask = np.zeros(a.shape[:2], dtype=bool)
    for img in (a.astype(np.int16), b.astype(np.int16)):
        dx = np.abs(np.diff(img, axis=1)).max(axis=2) > EDGE_STEP
        dy = np.abs(np.diff(img, axis=0)).max(axis=2) > EDGE_STEP
        mask[:, 1:] |= dx
        mask[:, :-1] |= dx
        mask[1:, :] |= dy
        mask[:-1, :] |= dy
    grown = mask.copy()
    grown[1:, :] |= mask[:-1, :]
    grown[:-1, :] |= mask[1:, :]
    grown[:, 1:] |= mask[:, :-1]
    grown[:, :-1] |= mask[:, 1:]
    return grown


@pytest.mark.parametrize("name", list(PROGRAMS))
def test_glut_program_matches_mesa_frame_by_frame(name, tmp_path):
    root = demo_root()
    _need(root is not None, "PyOpenGL-Demo (the test extra) for the GLUT programs")
    _need(shutil.which("xvfb-run") is not None, "xvfb-run (Debian's xvfb) for Mesa's GLUT side")
    rel, frames, script = PROGRAMS[name]
    path = root / rel
    expected = run_mesa(path, frames, script, tmp_path / "mesa.npy")
    actual = run_phong(path, frames, script)
    assert expected.shape == actual.shape, (expected.shape, actual.shape)
    for k in range(frames):
        e, a = expected[k], actual[k]
        diff = np.abs(e.astype(np.int16) - a.astype(np.int16)).max(axis=2)
        edge = edges(e, a)
        interior = int(diff[~edge].max()) if (~edge).any() else 0
        outliers = float((diff > INTERIOR_TOLERANCE).mean())
        print(f"\n{name} frame {k + 1}: worst interior {interior}/255, {outliers:.3%} over "
              f"{INTERIOR_TOLERANCE}/255, edges {edge.mean():.1%}")
        if interior > INTERIOR_TOLERANCE or outliers > OUTLIER_BUDGET:
            OUTPUT.mkdir(parents=True, exist_ok=True)
            Image.fromarray(e).save(OUTPUT / f"{name}_{k + 1}_mesa.png")
            Image.fromarray(a).save(OUTPUT / f"{name}_{k + 1}_phong.png")
            pytest.fail(f"{name} frame {k + 1}: worst interior difference {interior}/255, "
                        f"{outliers:.2%} of pixels over {INTERIOR_TOLERANCE}/255; images in "
                        f"{OUTPUT}")


def test_the_programs_animate_and_draw():
    """The comparison is of pictures that change: the animated programs' frames differ."""
    root = demo_root()
    _need(root is not None, "PyOpenGL-Demo (the test extra) for the GLUT programs")
    for name in ("redbook_double", "glut_gears", "nehe_lesson4", "redbook_movelight"):
        rel, frames, script = PROGRAMS[name]
        got = run_phong(root / rel, frames, script)
        assert (got[0] != got[0][0, 0]).any(axis=2).mean() > 0.01, name
        assert not np.array_equal(got[0], got[-1]), f"{name}: its frames do not change"
