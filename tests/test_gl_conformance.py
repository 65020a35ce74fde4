"""Real OpenGL is the oracle: each program of tests/gl/programs.py runs on Mesa (llvmpipe,
through PyOpenGL and OSMesa) and on phong.gl, and the 8-bit images are compared.

The bar: on pixels not within one pixel of a silhouette or depth edge in either image,
every channel within 2/255; pixels differing by more than 2/255 at most 0.5% of the
image. Programs in TOLERANCES have their own bar instead: at most a share of the interior
pixels over their tolerance (none today: mipmapped textures needed one until phong.gl took
llvmpipe's level of detail, per 2x2 quad with its approximated log2, `quad_lod`). A
mismatch writes both images and their difference to tests/output/gl/. With
CI=true the Mesa side must run; elsewhere these tests skip when Mesa is missing.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
from gl.mesa import edge_mask, glut_available, mesa_namespace, run_mesa, run_phong
from gl.programs import PROGRAMS, TOLERANCES
from PIL import Image

pytestmark = pytest.mark.nojit  # fast enough for CI's NUMBA_DISABLE_JIT=1 run

OUTPUT = Path(__file__).resolve().parent / "output" / "gl"
INTERIOR_TOLERANCE = 2  # /255, per channel, away from edges
OUTLIER_BUDGET = 0.005  # share of pixels allowed to differ by more than that


def require_mesa(glut: bool = False) -> None:
    ns, why = mesa_namespace()
    if ns is None or (glut and not glut_available()):
        why = why or "freeglut (libglut) is not available for the GLUT programs"
        if os.environ.get("CI") == "true":
            pytest.fail(f"CI needs real OpenGL for the conformance suite: {why}")
        pytest.skip(why)


@pytest.mark.parametrize("name", list(PROGRAMS))
def test_program_matches_mesa(name):
    fn, w, h = PROGRAMS[name]
    require_mesa(glut="glut" in name)
    expected, depth_e = run_mesa(fn, w, h)
    actual, depth_a = run_phong(fn, w, h)
    diff = np.abs(expected.astype(np.int16) - actual.astype(np.int16)).max(axis=2)
    edges = edge_mask(depth_e, depth_a)
    interior = int(diff[~edges].max()) if (~edges).any() else 0
    tolerance, share = TOLERANCES.get(name, (INTERIOR_TOLERANCE, None))
    outliers = float((diff > tolerance).mean())
    over = float((diff[~edges] > tolerance).mean()) if (~edges).any() else 0.0
    drawn = float((depth_e < 1.0).mean())
    print(f"\n{name}: worst interior difference {interior}/255, {outliers:.3%} of pixels over "
          f"{tolerance}/255, edge pixels {edges.mean():.1%}, covered {drawn:.0%}")
    failed = (over > share or outliers > OUTLIER_BUDGET + share) if share is not None else \
        (interior > tolerance or outliers > OUTLIER_BUDGET)
    if failed:
        OUTPUT.mkdir(parents=True, exist_ok=True)
        Image.fromarray(expected).save(OUTPUT / f"{name}_mesa.png")
        Image.fromarray(actual).save(OUTPUT / f"{name}_phong.png")
        Image.fromarray(np.clip(diff * 16, 0, 255).astype(np.uint8)).save(
            OUTPUT / f"{name}_diff.png")
        pytest.fail(f"{name}: worst interior difference {interior}/255 (allowed "
                    f"{tolerance}), {outliers:.2%} of pixels over (allowed "
                    f"{OUTLIER_BUDGET:.1%}); images in {OUTPUT}")


@pytest.mark.parametrize("name", list(PROGRAMS))
def test_program_draws_something(name):
    """The suite compares pictures, not two blank frames."""
    fn, w, h = PROGRAMS[name]
    rgb, _ = run_phong(fn, w, h)
    background = rgb[0, 0]
    assert (rgb != background).any(axis=2).mean() > 0.02
