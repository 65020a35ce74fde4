"""The GLU quadrics drawn as lines and points (phong.gl.glu.wires): GLU_LINE, GLU_SILHOUETTE
and GLU_POINT, ports of Mesa libGLU's quad.c.

Two kinds of tests:

* pure numpy checks of the streams (modes and counts from quad.c's loops, vertices on the
  surfaces, unit normals, orientation, clamps, invalid arguments), which always run;
* a comparison with the real libGLU: a subprocess draws each quadric in each style with
  Debian's libGLU into an OSMesa context in GL feedback mode, where texture-coordinate
  generation reports each vertex's object position (GL_OBJECT_LINEAR) and normal
  (GL_NORMAL_MAP, identity modelview). Our line strips, cut into segments as GL cuts them,
  must match the GL_LINE_TOKEN / GL_LINE_RESET_TOKEN segments vertex for vertex, our points
  the GL_POINT_TOKEN positions in order. It skips, with the reason, where PyOpenGL, OSMesa or
  libGLU is not installed.
"""

from __future__ import annotations

import ctypes.util
import importlib.util
import json
import subprocess
import sys

import numpy as np
import pytest
from gl.feedback import osmesa_setup

from phong.gl import constants as C
from phong.gl.glu import wires as W
from phong.gl.glu.wires import (
    GL_LINE_STRIP,
    GL_POINTS,
    GLU_LINE,
    GLU_POINT,
    GLU_SILHOUETTE,
    glu_cylinder_lines,
    glu_disk_lines,
    glu_partial_disk_lines,
    glu_sphere_lines,
)

STYLES = {"line": GLU_LINE, "silhouette": GLU_SILHOUETTE, "point": GLU_POINT}
SHAPES = {f.__name__: f for f in (glu_cylinder_lines, glu_disk_lines, glu_partial_disk_lines,
                                   glu_sphere_lines)}


def modes_lengths(calls):
    return [(c.mode, len(c)) for c in calls]


def stacked(calls, attr="positions"):
    return np.concatenate([getattr(c, attr) for c in calls])


def unit(n, tol=2e-7):
    return np.allclose(np.linalg.norm(n.reshape(-1, 3), axis=1), 1.0, atol=tol)


# -- the constants ---------------------------------------------------------------------------

def test_constants_are_gl_and_glu_values():
    assert (W.GL_POINTS, W.GL_LINES, W.GL_LINE_LOOP, W.GL_LINE_STRIP) == (0, 1, 2, 3)
    assert GLU_POINT == C.NAMES["GLU_POINT"] == 100010
    assert GLU_LINE == C.NAMES["GLU_LINE"] == 100011
    assert GLU_SILHOUETTE == C.NAMES["GLU_SILHOUETTE"] == 100013


def test_style_accepts_enums_and_names_and_refuses_the_rest():
    ref = modes_lengths(glu_sphere_lines(1.0, 6, 4, style=GLU_LINE))
    assert modes_lengths(glu_sphere_lines(1.0, 6, 4, style=C.NAMES["GLU_LINE"])) == ref
    assert modes_lengths(glu_sphere_lines(1.0, 6, 4, style="GLU_LINE")) == ref
    assert modes_lengths(glu_sphere_lines(1.0, 6, 4, style="line")) == ref
    for bad in (C.NAMES["GLU_FILL"], "fill", 0, True, 100011.0, None):
        with pytest.raises(ValueError):
            glu_sphere_lines(1.0, 6, 4, style=bad)
    with pytest.raises(ValueError):
        glu_sphere_lines(1.0, 6, 4, style=GLU_LINE, normals="phong")
    with pytest.raises(ValueError):
        glu_disk_lines(0.0, 1.0, 6, 4, style=GLU_LINE, orientation="up")


def test_draw_calls_are_read_only_float64():
    for c in glu_cylinder_lines(1.0, 0.5, 2.0, 7, 3, style=GLU_LINE, texture=True):
        for a in (c.positions, c.normals, c.texcoords):
            assert a.dtype == np.float64 and not a.flags.writeable
        assert c.positions.shape == c.normals.shape == (len(c), 3)
        assert c.texcoords.shape == (len(c), 2)
    c = glu_sphere_lines(1.0, 7, 3, style=GLU_POINT, normals="none")[0]
    assert c.normals is None and c.texcoords is None


# -- pure numpy checks: gluCylinder -----------------------------------------------------------

@pytest.mark.parametrize("orientation", ["outside", "inside"])
@pytest.mark.parametrize("normals", ["smooth", "flat", "none"])
@pytest.mark.parametrize("style", list(STYLES))
def test_cylinder_stream(style, normals, orientation):
    base, top, h, slices, stacks = 1.0, 0.4, 2.0, 9, 4
    calls = glu_cylinder_lines(base, top, h, slices, stacks, style=STYLES[style],
                               normals=normals, orientation=orientation)
    if style == "point":        # one block: slice by slice, stacks + 1 points each
        assert modes_lengths(calls) == [(GL_POINTS, slices * (stacks + 1))]
        z = calls[0].positions[:, 2].reshape(slices, stacks + 1)
        assert np.allclose(z, np.linspace(0.0, h, stacks + 1))
    else:                       # (inner rings,) bottom and top rings, meridians
        rings = (stacks - 1 if style == "line" else 0) + 2
        assert modes_lengths(calls) == ([(GL_LINE_STRIP, slices + 1)] * rings
                                        + [(GL_LINE_STRIP, stacks + 1)] * slices)
        ring_z = [c.positions[0, 2] for c in calls[:rings]]
        expect = [j * h / stacks for j in range(1, stacks)] if style == "line" else []
        assert np.allclose(ring_z, expect + [0.0, h])
        for c in calls[:rings]:                               # closed rings from +y
            assert np.array_equal(c.positions[0], c.positions[-1])
            assert np.isclose(c.positions[0, 0], 0.0) and c.positions[0, 1] > 0
    pos = stacked(calls)
    radius = np.hypot(pos[:, 0], pos[:, 1])
    assert np.allclose(radius, base + (top - base) * pos[:, 2] / h, atol=1e-6)
    if normals == "none":
        assert all(c.normals is None for c in calls)
        return
    nrm = stacked(calls, "normals")
    sign = 1.0 if orientation == "outside" else -1.0
    slant = (base - top) / np.hypot(base - top, h)
    radial = pos * (1, 1, 0) / np.maximum(radius, 1e-30)[:, None]
    assert np.all(sign * np.einsum("ij,ij->i", nrm, radial) > 0.9 * np.hypot(1, slant) ** -1)
    if style == "point":
        assert unit(nrm) and np.allclose(nrm[:, 2], slant)   # z keeps its sign (quad.c)
    else:
        rings = np.concatenate([c.normals for c in calls if len(c) == slices + 1])
        meridians = np.concatenate([c.normals for c in calls if len(c) == stacks + 1])
        assert unit(rings) and np.allclose(rings[:, 2], slant)
        # quad.c sets the meridians' normal with z = 0: (sin, cos) * height / length
        assert np.all(meridians[:, 2] == 0.0)
        assert np.allclose(np.linalg.norm(meridians, axis=1), h / np.hypot(base - top, h))
        for c in calls[-slices:]:                           # one normal per meridian
            assert np.all(c.normals == c.normals[0])


def test_cylinder_flat_rings_take_the_face_normals():
    slices = 8
    smooth = glu_cylinder_lines(1.0, 1.0, 1.0, slices, 1, style=GLU_SILHOUETTE)
    flat = glu_cylinder_lines(1.0, 1.0, 1.0, slices, 1, style=GLU_SILHOUETTE, normals="flat")
    # the rings' normals at half-slice angles (sinCache3): a half slice before each vertex
    angle = np.arctan2(flat[0].normals[:, 0], flat[0].normals[:, 1])
    vertex = np.arctan2(flat[0].positions[:, 0], flat[0].positions[:, 1])
    d = np.angle(np.exp(1j * (vertex - angle)))
    assert np.allclose(d, np.pi / slices, atol=1e-6)
    for a, b in zip(smooth[2:], flat[2:], strict=True):   # meridians: the vertex normals
        assert np.array_equal(a.normals, b.normals)


def test_cylinder_texture_coordinates():
    slices, stacks = 6, 3
    calls = glu_cylinder_lines(1.0, 0.5, 2.0, slices, stacks, style=GLU_LINE, texture=True)
    for c in calls:
        s, t = c.texcoords.T
        i = np.rint((1 - s) * slices)
        j = np.rint(t * stacks)
        assert np.allclose(c.positions[:, 2], 2.0 * j / stacks, atol=1e-6)
        ang = np.arctan2(c.positions[:, 0], c.positions[:, 1]) % (2 * np.pi)
        assert np.allclose(np.cos(ang), np.cos(2 * np.pi * i / slices), atol=1e-6)
    assert np.array_equal(calls[-1].texcoords[:, 1], np.float32(np.arange(4) / np.float32(3)))


def test_cylinder_invalid_arguments_and_clamp():
    for args in ((1.0, 1.0, 1.0, 1, 2), (1.0, 1.0, 1.0, 8, 0), (-1.0, 1.0, 1.0, 8, 2),
                 (1.0, -1.0, 1.0, 8, 2), (1.0, 1.0, -1.0, 8, 2), (1.0, 1.0, 0.0, 8, 2)):
        for style in STYLES.values():
            assert glu_cylinder_lines(*args, style=style) == []
    calls = glu_cylinder_lines(1.0, 1.0, 1.0, 500, 2, style=GLU_LINE)
    assert len(calls) == 3 + 239 and len(calls[0]) == 240
    assert len(glu_cylinder_lines(1.0, 1.0, 1.0, 500, 2, style=GLU_POINT)[0]) == 239 * 3
    # stacks are not clamped (quad.c keeps no per-stack cache)
    assert len(glu_cylinder_lines(1.0, 1.0, 1.0, 3, 600, style=GLU_LINE)) == 601 + 3


# -- pure numpy checks: gluDisk, gluPartialDisk ----------------------------------------------

@pytest.mark.parametrize("orientation", ["outside", "inside"])
@pytest.mark.parametrize("normals", ["smooth", "flat", "none"])
@pytest.mark.parametrize("style", list(STYLES))
@pytest.mark.parametrize("inner,start,sweep", [(0.0, 0.0, 360.0), (0.5, 0.0, 360.0),
                                               (0.5, 30.0, 135.0), (0.0, 30.0, -135.0)])
def test_disk_stream(inner, start, sweep, style, normals, orientation):
    outer, slices, loops = 2.0, 10, 3
    calls = glu_partial_disk_lines(inner, outer, slices, loops, start, sweep,
                                   style=STYLES[style], normals=normals,
                                   orientation=orientation)
    full = sweep == 360.0
    spokes = slices if full else slices + 1
    ring, spoke = (GL_LINE_STRIP, slices + 1), (GL_LINE_STRIP, loops + 1)
    if style == "point":
        assert modes_lengths(calls) == [(GL_POINTS, spokes * (loops + 1))]
    elif style == "line":
        assert modes_lengths(calls) == [ring] * (loops + 1) + [spoke] * spokes
    else:
        assert modes_lengths(calls) == [spoke] * (0 if full else 2) + [ring] * 2
    pos = stacked(calls)
    assert np.all(pos[:, 2] == 0.0)
    r = np.hypot(pos[:, 0], pos[:, 1])
    assert r.min() >= inner - 1e-6 and np.isclose(r.max(), outer)
    lo, hi = (start, start + sweep) if sweep > 0 else (start + sweep, start)
    ang = np.degrees(np.arctan2(pos[:, 0], pos[:, 1]))      # clockwise from +y
    off = (ang - lo) % 360.0
    on = r > 1e-6
    assert np.all((off[on] <= hi - lo + 1e-4) | (off[on] >= 360.0 - 1e-4))
    if normals == "none":
        assert all(c.normals is None for c in calls)
    else:
        z = 1.0 if orientation == "outside" else -1.0
        assert np.all(stacked(calls, "normals") == (0.0, 0.0, z))


def test_disk_rings_and_spokes_in_quad_c_order():
    slices, loops = 6, 2
    calls = glu_disk_lines(0.5, 2.0, slices, loops, style=GLU_LINE)
    r = [np.hypot(*c.positions[0, :2]) for c in calls[:loops + 1]]
    assert np.allclose(r, [2.0, 1.25, 0.5])                  # rings from the outer edge in
    for i, c in enumerate(calls[loops + 1:]):                # spokes from +y, outside in
        assert np.allclose(np.hypot(c.positions[:, 0], c.positions[:, 1]), [2.0, 1.25, 0.5])
        assert np.isclose(np.arctan2(*c.positions[0, :2]) % (2 * np.pi), 2 * np.pi * i / slices)
    sil = glu_partial_disk_lines(0.5, 2.0, slices, loops, 0.0, 90.0, style=GLU_SILHOUETTE)
    assert np.allclose(sil[0].positions[:, 0], 0.0, atol=1e-7)   # the start edge on +y
    assert np.allclose(sil[1].positions[:, 1], 0.0, atol=1e-6)   # the end edge on +x
    assert np.allclose(np.hypot(*sil[3].positions[:, :2].T), 0.5)   # the inner ring last


def test_disk_of_equal_radii():
    # GLU_LINE: one ring at innerRadius (and nothing else); GLU_SILHOUETTE: one ring
    for sweep in (360.0, 90.0):
        line = glu_partial_disk_lines(0.7, 0.7, 5, 3, 0.0, sweep, style=GLU_LINE)
        assert modes_lengths(line) == [(GL_LINE_STRIP, 6)]
        assert np.allclose(np.hypot(*line[0].positions[:, :2].T), 0.7)
        sil = glu_partial_disk_lines(0.7, 0.7, 5, 3, 0.0, sweep, style=GLU_SILHOUETTE)
        edges = [] if sweep == 360.0 else [(GL_LINE_STRIP, 4)] * 2
        assert modes_lengths(sil) == edges + [(GL_LINE_STRIP, 6)]
    pts = glu_disk_lines(0.7, 0.7, 5, 3, style=GLU_POINT)[0]
    assert len(pts) == 5 * 4 and np.allclose(np.hypot(*pts.positions[:, :2].T), 0.7)


def test_disk_sweep_clamps_and_negative_sweep():
    a = glu_partial_disk_lines(0.2, 1.0, 7, 2, 10.0, -90.0, style=GLU_LINE, texture=True)
    b = glu_partial_disk_lines(0.2, 1.0, 7, 2, -80.0, 90.0, style=GLU_LINE, texture=True)
    assert all(np.array_equal(x.positions, y.positions) and
               np.array_equal(x.texcoords, y.texcoords) for x, y in zip(a, b, strict=True))
    for sweep in (400.0, -400.0):           # over +-360: a full disk (from start)
        c = glu_partial_disk_lines(0.2, 1.0, 7, 2, 0.0, sweep, style=GLU_SILHOUETTE)
        assert modes_lengths(c) == [(GL_LINE_STRIP, 8)] * 2
        assert np.array_equal(c[0].positions[0], c[0].positions[-1])


def test_disk_texture_coordinates_map_the_inscribed_circle():
    outer = 2.0
    for style in STYLES.values():
        for c in glu_partial_disk_lines(0.5, outer, 9, 3, 20.0, 200.0, style=style,
                                        texture=True):
            assert np.allclose(c.texcoords, c.positions[:, :2] / outer / 2 + 0.5, atol=1e-6)
    ring = glu_disk_lines(0.7, 0.7, 9, 3, style=GLU_LINE, texture=True)[0]
    assert np.allclose(ring.texcoords, ring.positions[:, :2] / 0.7 / 2 + 0.5, atol=1e-6)


def test_disk_invalid_arguments_and_clamp():
    for args in ((0.0, 1.0, 1, 2), (0.0, 1.0, 8, 0), (0.0, 0.0, 8, 2), (-0.5, 1.0, 8, 2),
                 (2.0, 1.0, 8, 2)):
        for style in STYLES.values():
            assert glu_disk_lines(*args, style=style) == []
    calls = glu_disk_lines(0.0, 1.0, 500, 1, style=GLU_LINE)
    assert len(calls) == 2 + 239 and len(calls[0]) == 240


# -- pure numpy checks: gluSphere -------------------------------------------------------------

@pytest.mark.parametrize("orientation", ["outside", "inside"])
@pytest.mark.parametrize("normals", ["smooth", "flat", "none"])
@pytest.mark.parametrize("style", list(STYLES))
def test_sphere_stream(style, normals, orientation):
    r, slices, stacks = 1.5, 12, 7
    calls = glu_sphere_lines(r, slices, stacks, style=STYLES[style], normals=normals,
                             orientation=orientation)
    if style == "point":        # stack by stack from +z, both poles slices times
        assert modes_lengths(calls) == [(GL_POINTS, slices * (stacks + 1))]
        z = calls[0].positions[:, 2].reshape(stacks + 1, slices)
        assert np.allclose(z, r * np.cos(np.pi * np.arange(stacks + 1) / stacks)[:, None],
                           atol=1e-6)
    else:                       # parallels from +z down, then meridians from +z to -z
        assert modes_lengths(calls) == ([(GL_LINE_STRIP, slices + 1)] * (stacks - 1)
                                        + [(GL_LINE_STRIP, stacks + 1)] * slices)
        for c in calls[stacks - 1:]:
            assert np.allclose(c.positions[[0, -1]], [(0, 0, r), (0, 0, -r)], atol=1e-6)
    pos = stacked(calls)
    assert np.allclose(np.linalg.norm(pos, axis=1), r, atol=1e-6)
    if normals == "none":
        assert all(c.normals is None for c in calls)
        return
    nrm = stacked(calls, "normals")
    sign = 1.0 if orientation == "outside" else -1.0
    assert unit(nrm)
    if normals == "smooth" or style == "point":
        # smooth, or flat points, where quad.c reads its unset vertex-normal caches (the port
        # uses the smooth ones there)
        assert np.allclose(nrm, sign * pos / r, atol=1e-6)
    else:
        # flat lines (a silhouette is the same): the parallels' normals a half slice, the
        # meridians' a half stack off
        assert np.all(sign * np.einsum("ij,ij->i", nrm, pos / r) > np.cos(np.pi / slices) - 1e-6)
        assert not np.allclose(nrm, sign * pos / r, atol=1e-3)


def test_sphere_silhouette_is_line():
    for normals in ("smooth", "flat", "none"):
        a = glu_sphere_lines(1.0, 9, 5, style=GLU_LINE, normals=normals, texture=True)
        b = glu_sphere_lines(1.0, 9, 5, style=GLU_SILHOUETTE, normals=normals, texture=True)
        for x, y in zip(a, b, strict=True):
            for attr in ("positions", "normals", "texcoords"):
                u, v = getattr(x, attr), getattr(y, attr)
                assert (u is None and v is None) or np.array_equal(u, v)


def test_sphere_texture_coordinates():
    slices, stacks = 8, 4
    for style in STYLES.values():
        for c in glu_sphere_lines(1.0, slices, stacks, style=style, texture=True):
            s, t = c.texcoords.T
            z = np.cos(np.pi * (1 - t))
            assert np.allclose(c.positions[:, 2], z, atol=1e-6)
            ang = 2 * np.pi * (1 - s)
            on = np.hypot(c.positions[:, 0], c.positions[:, 1]) > 1e-6
            assert np.allclose(np.arctan2(c.positions[on, 0], c.positions[on, 1]) % (2 * np.pi),
                               ang[on] % (2 * np.pi), atol=1e-5)


def test_sphere_invalid_arguments_and_clamps():
    for args in ((1.0, 1, 4), (1.0, 8, 0), (-1.0, 8, 4)):
        for style in STYLES.values():
            assert glu_sphere_lines(*args, style=style) == []
    calls = glu_sphere_lines(1.0, 500, 500, style=GLU_LINE)
    assert len(calls) == 238 + 239 and len(calls[0]) == 240 and len(calls[-1]) == 240
    assert len(glu_sphere_lines(1.0, 500, 3, style=GLU_POINT)[0]) == 239 * 4
    one = glu_sphere_lines(1.0, 5, 1, style=GLU_LINE)          # one stack: meridians only
    assert modes_lengths(one) == [(GL_LINE_STRIP, 2)] * 5


def test_current_normal_is_never_inherited():
    for f, args in ((glu_cylinder_lines, (1.0, 0.5, 1.0, 5, 2)), (glu_sphere_lines, (1.0, 5, 3)),
                    (glu_partial_disk_lines, (0.0, 1.0, 5, 2, 0.0, 90.0))):
        for style in STYLES.values():
            a = f(*args, style=style, current_normal=(0.0, 0.0, 1.0))
            b = f(*args, style=style, current_normal=(0.3, 0.2, 0.1))
            assert all(np.array_equal(x.normals, y.normals) for x, y in zip(a, b, strict=True))


def test_non_finite_arguments_draw_as_c_computes_them():
    # NaN passes quad.c's checks (its comparisons are false) and C's sin(inf) is NaN: the
    # streams come out, no exception (draw_shape builds them under np.errstate)
    inf, nan = float("inf"), float("nan")
    with np.errstate(all="ignore"):
        for style in STYLES.values():
            calls = glu_partial_disk_lines(0.0, 1.0, 5, 2, inf, 90.0, style=style)
            assert calls and np.isnan(stacked(calls)).any()
            assert glu_disk_lines(nan, nan, 5, 2, style=style)
            assert glu_sphere_lines(nan, 5, 3, style=style)
            assert glu_cylinder_lines(1e300, 0.0, 1.0, 5, 2, style=style)


def test_big_disk_is_quick():
    import time

    t = time.perf_counter()
    calls = glu_disk_lines(0.0, 1.0, 239, 20000, style=GLU_LINE, texture=True)
    assert len(calls) == 20001 + 239
    assert time.perf_counter() - t < 10.0


# -- against Mesa's libGLU through OSMesa -------------------------------------------------------

REFERENCE = r'''
import ctypes, json, os, sys
os.environ["PYOPENGL_PLATFORM"] = "osmesa"
''' + osmesa_setup(64, "1 << 23") + r'''
GEN = (GL.GL_TEXTURE_GEN_S, GL.GL_TEXTURE_GEN_T, GL.GL_TEXTURE_GEN_R)
STYLE = {"line": GLU.GLU_LINE, "silhouette": GLU.GLU_SILHOUETTE, "point": GLU.GLU_POINT}
NORMALS = {"smooth": GLU.GLU_SMOOTH, "flat": GLU.GLU_FLAT, "none": GLU.GLU_NONE}


def draw(case):
    q = GLU.gluNewQuadric()
    GLU.gluQuadricDrawStyle(q, STYLE[case["style"]])
    GLU.gluQuadricNormals(q, NORMALS[case.get("normals", "smooth")])
    GLU.gluQuadricOrientation(q, GLU.GLU_INSIDE if case.get("orientation") == "inside"
                              else GLU.GLU_OUTSIDE)
    GLU.gluQuadricTexture(q, bool(case.get("texture")))
    name = {"glu_cylinder_lines": "gluCylinder", "glu_disk_lines": "gluDisk",
            "glu_partial_disk_lines": "gluPartialDisk", "glu_sphere_lines": "gluSphere"}
    getattr(GLU, name[case["kind"]])(q, *case["args"])
    GLU.gluDeleteQuadric(q)


def feedback(case, texgen):
    """Tokens and their vertices' (s, t, r): positions (GL_OBJECT_LINEAR), normals
    (GL_NORMAL_MAP) or, texgen None, the texture coordinates GLU sets."""
    GL.glEnable(GL.GL_TEXTURE_2D)
    for c, gen in zip((GL.GL_S, GL.GL_T, GL.GL_R), GEN):
        if texgen is None:
            GL.glDisable(gen)
        else:
            GL.glTexGeni(c, GL.GL_TEXTURE_GEN_MODE, texgen)
            GL.glEnable(gen)
    GL.glTexCoord4f(0.25, 0.75, 0, 1)
    GL.glNormal3f(*case.get("current_normal", (0.0, 0.0, 1.0)))
    R.glFeedbackBuffer(NBUF, GL.GL_4D_COLOR_TEXTURE, fb)
    R.glRenderMode(GL.GL_FEEDBACK)
    draw(case)
    k = R.glRenderMode(GL.GL_RENDER)
    assert k >= 0, "feedback buffer overflow"
    a = np.ctypeslib.as_array(fb)[:k].copy()
    tokens, verts, at = [], [], 0
    while at < k:
        token = int(a[at])
        at += 1
        if token == GL.GL_POINT_TOKEN:
            n = 1
        elif token in (GL.GL_LINE_TOKEN, GL.GL_LINE_RESET_TOKEN):
            n = 2
        elif token == GL.GL_POLYGON_TOKEN:
            n = int(a[at])
            at += 1
        else:
            raise AssertionError(f"unexpected feedback token {token:#x}")
        tokens.append(token)
        verts.append(a[at:at + 12 * n].reshape(n, 12)[:, 8:11])
        at += 12 * n
    width = max((len(v) for v in verts), default=1)
    if any(len(v) != width for v in verts):
        raise AssertionError("mixed primitives")
    return np.array(tokens, np.int32), np.array(verts, np.float32).reshape(-1, width, 3)


cases = json.load(open(sys.argv[1]))
out = {}
for n, case in enumerate(cases):
    out[f"tok{n}"], out[f"pos{n}"] = feedback(case, GL.GL_OBJECT_LINEAR)
    out[f"nrm{n}"] = feedback(case, 0x8511)[1]                # GL_NORMAL_MAP
    if case.get("texture"):
        out[f"tex{n}"] = feedback(case, None)[1][..., :2]
np.savez(sys.argv[2], **out)
'''

CN = [0.125, -0.25, 0.5]          # the current normal before each draw (GLU_NONE keeps it)
BASE = {
    "cylinder": dict(kind="glu_cylinder_lines", args=[1.0, 0.4, 2.5, 11, 3]),
    "cylinder-flat-inside": dict(kind="glu_cylinder_lines", args=[0.3, 1.7, 3.0, 7, 4],
                                 normals="flat", orientation="inside"),
    "cylinder-flat": dict(kind="glu_cylinder_lines", args=[1.0, 0.4, 2.5, 11, 3],
                          normals="flat"),
    "cylinder-cone-none": dict(kind="glu_cylinder_lines", args=[1.0, 0.0, 2.0, 7, 2],
                               normals="none", current_normal=CN),
    "cylinder-texture-inside": dict(kind="glu_cylinder_lines", args=[0.3, 1.7, 3.0, 7, 4],
                                    texture=True, orientation="inside"),
    "cylinder-one-stack": dict(kind="glu_cylinder_lines", args=[1.1, 1.1, 0.7, 5, 1]),
    "cylinder-clamped": dict(kind="glu_cylinder_lines", args=[1.0, 1.0, 1.0, 260, 2]),
    "cylinder-invalid": dict(kind="glu_cylinder_lines", args=[1.0, 1.0, 1.0, 1, 2]),
    "disk": dict(kind="glu_disk_lines", args=[0.0, 2.0, 13, 3]),
    "disk-annulus-inside-texture": dict(kind="glu_disk_lines", args=[0.5, 2.0, 13, 3],
                                        orientation="inside", texture=True),
    "disk-inexact-texture": dict(kind="glu_disk_lines", args=[0.1, 1.1, 9, 3],
                                 texture=True, normals="flat"),
    "disk-equal-radii-texture": dict(kind="glu_disk_lines", args=[0.7, 0.7, 9, 2],
                                     texture=True),
    "disk-equal-inexact-radii": dict(kind="glu_disk_lines", args=[0.3, 0.3, 7, 1],
                                     normals="none", current_normal=CN),
    "disk-clamped": dict(kind="glu_disk_lines", args=[0.0, 1.0, 300, 1]),
    "disk-invalid": dict(kind="glu_disk_lines", args=[2.0, 1.0, 8, 2]),
    "partial_disk": dict(kind="glu_partial_disk_lines", args=[0.5, 2.0, 9, 3, 30.0, 135.0]),
    "partial_disk-negative": dict(kind="glu_partial_disk_lines",
                                  args=[0.0, 2.0, 9, 2, 30.0, -135.0], normals="none",
                                  current_normal=CN),
    "partial_disk-texture-inside": dict(kind="glu_partial_disk_lines",
                                        args=[0.1, 1.9, 7, 3, -20.0, 250.0], texture=True,
                                        orientation="inside"),
    "partial_disk-over-360": dict(kind="glu_partial_disk_lines",
                                  args=[0.5, 1.5, 6, 2, 15.0, 400.0]),
    "partial_disk-equal-radii": dict(kind="glu_partial_disk_lines",
                                     args=[0.3, 0.3, 5, 2, 10.0, 90.0], texture=True),
    "sphere": dict(kind="glu_sphere_lines", args=[1.3, 16, 9]),
    "sphere-flat": dict(kind="glu_sphere_lines", args=[1.3, 16, 9], normals="flat"),
    "sphere-flat-inside": dict(kind="glu_sphere_lines", args=[1.3, 16, 9], normals="flat",
                               orientation="inside"),
    "sphere-none": dict(kind="glu_sphere_lines", args=[1.3, 16, 9], normals="none",
                        current_normal=CN),
    "sphere-texture-inside": dict(kind="glu_sphere_lines", args=[0.9, 10, 6], texture=True,
                                  orientation="inside"),
    "sphere-few-slices": dict(kind="glu_sphere_lines", args=[0.7, 3, 7]),
    "sphere-one-stack": dict(kind="glu_sphere_lines", args=[0.7, 7, 1]),
    "sphere-clamped": dict(kind="glu_sphere_lines", args=[2.0, 260, 250]),
    "sphere-invalid": dict(kind="glu_sphere_lines", args=[1.0, 1, 5]),
}
CASES = {f"{name}-{style}": dict(case, style=style) for name, case in BASE.items()
         for style in STYLES}
ORDER = list(CASES)


def normals_defined(case):
    """Whether libGLU's normals are defined: with GLU_FLAT, quad.c's point branches and the
    cylinder's and sphere's silhouettes read vertex-normal caches it never fills."""
    if case.get("normals") != "flat" or case["kind"] in ("glu_disk_lines",
                                                        "glu_partial_disk_lines"):
        return True
    return case["style"] == "line"


@pytest.fixture(scope="module")
def mesa(tmp_path_factory):
    if importlib.util.find_spec("OpenGL") is None:
        pytest.skip("PyOpenGL is not installed")
    if not ctypes.util.find_library("OSMesa"):
        pytest.skip("Mesa's OSMesa library is not installed")
    if not ctypes.util.find_library("GLU"):
        pytest.skip("libGLU is not installed")
    tmp = tmp_path_factory.mktemp("mesa-wires")
    script, cases, result = tmp / "reference.py", tmp / "cases.json", tmp / "reference.npz"
    script.write_text(REFERENCE)
    cases.write_text(json.dumps([CASES[k] for k in ORDER]))
    run = subprocess.run([sys.executable, str(script), str(cases), str(result)],
                         capture_output=True, text=True, timeout=300)
    if run.returncode == 3:
        pytest.skip("OSMesa " + run.stdout.strip())
    assert run.returncode == 0, run.stderr[-3000:]
    with np.load(result) as ref:
        return {k: ref[k] for k in ref.files}


def _ours(case):
    kw = {k: case[k] for k in ("normals", "orientation", "current_normal", "texture")
          if k in case}
    return SHAPES[case["kind"]](*case["args"], style=STYLES[case["style"]], **kw)


def primitives(calls, attr, current=None):
    """GL's primitives of the draw calls as feedback reports them: (m, 2, k) segments of the
    line modes (a strip's consecutive pairs, a loop closed, separate pairs) or (m, 1, k)
    points, of the vertices' ``attr`` (None: every vertex takes ``current``)."""
    out = []
    for c in calls:
        a = getattr(c, attr)
        if a is None:
            a = np.tile(np.asarray(current, np.float64), (len(c), 1))
        if c.mode == W.GL_POINTS:
            out.append(a[:, None])
        elif c.mode == W.GL_LINES:
            out.append(np.stack([a[0:len(a) // 2 * 2:2], a[1::2][:len(a) // 2]], axis=1))
        elif c.mode in (W.GL_LINE_STRIP, W.GL_LINE_LOOP):
            if c.mode == W.GL_LINE_LOOP and len(a) > 1:
                a = np.concatenate([a, a[:1]])
            out.append(np.stack([a[:-1], a[1:]], axis=1))
        else:
            raise AssertionError(f"not a line or point mode: {c.mode}")
    width = 1 if calls and calls[0].mode == W.GL_POINTS else 2
    return np.concatenate(out) if out else np.zeros((0, width, 3))


def _close(ours, ref, rel=1e-5):
    scale = max(1.0, float(np.abs(ref).max(initial=0.0)))
    return float(np.abs(ours - ref).max(initial=0.0)), rel * scale


@pytest.mark.parametrize("name", ORDER)
def test_matches_libglu(mesa, name):
    case, n = CASES[name], ORDER.index(name)
    calls = _ours(case)
    tokens, ref_pos, ref_nrm = mesa[f"tok{n}"], mesa[f"pos{n}"], mesa[f"nrm{n}"]
    pos = primitives(calls, "positions")
    assert len(pos) == len(tokens), "a different number of primitives"
    if not len(pos):
        assert calls == []
        return
    point = case["style"] == "point"
    allowed = {0x0701} if point else {0x0702, 0x0707}       # GL_POINT_TOKEN, GL_LINE(_RESET)
    assert set(tokens.tolist()) <= allowed
    assert pos.shape == ref_pos.shape
    dpos, tol = _close(pos, ref_pos)
    assert dpos <= tol, dpos
    # the float32 arithmetic is mirrored: the same bits as libGLU
    assert dpos == 0.0, dpos
    if normals_defined(case):
        nrm = primitives(calls, "normals", case.get("current_normal", (0.0, 0.0, 1.0)))
        dnrm, tol = _close(nrm, ref_nrm)
        assert dnrm <= tol and dnrm == 0.0, dnrm


@pytest.mark.parametrize("name", [k for k in ORDER if CASES[k].get("texture")])
def test_texture_coordinates_match_libglu(mesa, name):
    """gluQuadricTexture's (s, t) per vertex, as libGLU gives them (feedback, no texgen)."""
    case, n = CASES[name], ORDER.index(name)
    ours = primitives(_ours(case), "texcoords")
    ref = mesa[f"tex{n}"]
    assert ours.shape == ref.shape, "a different number of primitives"
    d, tol = _close(ours, ref)
    assert d <= tol and d == 0.0, d
