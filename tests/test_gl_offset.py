"""glPolygonOffset as GL's (GL 2.1 §3.5.5): o = m·factor + r·units added to each fragment's
depth of filled polygons with GL_POLYGON_OFFSET_FILL on, against Mesa. The decal programs
themselves are in tests/gl/programs.py (the conformance suite compares them pixel by
pixel); here: that without the offset they z-fight (so those comparisons can fail), the
offset's exact size on a flat quad, and the state."""

from __future__ import annotations

import numpy as np
from gl.mesa import run_mesa, run_phong
from gl.programs import H, W, _decal
from test_gl_api import on_both
from test_gl_conformance import require_mesa

from phong import gl
from phong.raster.state import DEPTH_BITS_24, OFFSET_R_STEPS


def _red(rgb: np.ndarray) -> np.ndarray:
    return (rgb[..., 0] > 200) & (rgb[..., 1] < 60)


def test_without_offset_the_decal_z_fights_on_both():
    require_mesa()
    mesa_off, _ = run_mesa(lambda g: _decal(g, False), W, H)
    mesa_on, _ = run_mesa(lambda g: _decal(g, True, -1.0, -1.0), W, H)
    ours_off, _ = run_phong(lambda g: _decal(g, False), W, H)
    ours_on, _ = run_phong(lambda g: _decal(g, True, -1.0, -1.0), W, H)
    decal = _red(mesa_on).sum()
    assert decal > 2000 and _red(ours_on).sum() == decal  # the whole decal, on both
    # without the offset part of the decal is lost to the quad (z-fighting), on both
    assert _red(mesa_off).sum() < 0.9 * decal and _red(ours_off).sum() < 0.99 * decal
    # ... so the conformance comparison of the offset programs can fail
    diff = np.abs(ours_off.astype(int) - mesa_on.astype(int)).max(axis=2)
    assert (diff > 2).mean() > 0.01


def test_a_positive_offset_hides_the_decal():
    rgb, _ = run_phong(lambda g: _decal(g, True, 1.0, 1.0), W, H)
    assert _red(rgb).sum() == 0


def _flat_quad_depth(g, units):
    """The depth of a quad facing the viewer (m = 0) under glPolygonOffset(0, units)."""
    g.glClear(g.GL_DEPTH_BUFFER_BIT)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glDepthFunc(g.GL_ALWAYS)
    if units:
        g.glEnable(g.GL_POLYGON_OFFSET_FILL)
        g.glPolygonOffset(0.0, units)
    g.glBegin(g.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        g.glVertex3f(x, y, 0.25)
    g.glEnd()
    g.glDisable(g.GL_POLYGON_OFFSET_FILL)
    return np.asarray(g.glReadPixels(0, 0, 4, 4, g.GL_DEPTH_COMPONENT, g.GL_FLOAT),
                      dtype=np.float64)


def test_units_move_depth_by_r_per_unit_like_mesa():
    def program(g):
        base = _flat_quad_depth(g, 0.0)
        return [(_flat_quad_depth(g, u) - base).mean() for u in (1.0, -3.0, 10.0)]

    mesa, ours = on_both(program, 4, 4)
    r = OFFSET_R_STEPS / DEPTH_BITS_24  # llvmpipe's r: two steps of the 24-bit buffer
    assert np.allclose(ours, [r, -3 * r, 10 * r], atol=0.5 / DEPTH_BITS_24)
    assert np.allclose(ours, mesa, atol=0.5 / DEPTH_BITS_24)


def test_offset_depth_is_clamped_to_0_1():
    gl.Context(4, 4)
    d = _flat_quad_depth(gl, -1e9)
    assert (d == 0.0).all()


def test_offset_state_is_stored_and_queried_like_mesa():
    def program(g):
        out = [g.glGetFloatv(g.GL_POLYGON_OFFSET_FACTOR), g.glIsEnabled(g.GL_POLYGON_OFFSET_FILL)]
        g.glPolygonOffset(-1.5, 2.0)
        for cap in (g.GL_POLYGON_OFFSET_FILL, g.GL_POLYGON_OFFSET_LINE,
                    g.GL_POLYGON_OFFSET_POINT):
            g.glEnable(cap)
            out.append(g.glIsEnabled(cap))
        out += [g.glGetFloatv(g.GL_POLYGON_OFFSET_FACTOR),
                g.glGetFloatv(g.GL_POLYGON_OFFSET_UNITS), g.glGetError()]
        return out

    mesa, ours = on_both(program)
    assert [float(x) for x in ours] == [float(x) for x in mesa]
