"""The freeglut wire solids as line streams (phong.gl.glut.wires).

Two kinds of tests:

* pure numpy checks of the streams (line modes, the draw counts of freeglut's formulas,
  vertices on the expected surfaces, unit normals, the vertex arrays shared with the solid
  ports, GLushort index wrap, negative counts), which always run;
* a comparison with the real freeglut: a subprocess draws each wire solid with Debian's
  freeglut into an OSMesa context in GL feedback mode, where texture-coordinate generation
  reports each line vertex's object position (GL_OBJECT_LINEAR) and normal (GL_NORMAL_MAP,
  identity modelview). Our streams, expanded into segments in order (GL_LINES pairs, strips and
  loops their consecutive vertices, a loop closed), must match the feedback's line segments
  vertex for vertex. These skip, with the reason, where PyOpenGL/OSMesa or freeglut is missing.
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

from phong.errors import InputError
from phong.gl.glut import wires as W
from phong.gl.glut.polyhedra import glut_solid_sierpinski_sponge
from phong.gl.glut.shapes import (
    glut_solid_cone,
    glut_solid_cylinder,
    glut_solid_sphere,
    glut_solid_teapot,
    glut_solid_torus,
)

LINES, LOOP, STRIP = W.GL_LINES, W.GL_LINE_LOOP, W.GL_LINE_STRIP
POLYHEDRA = {f.__name__: f for f in (W.glut_wire_tetrahedron, W.glut_wire_octahedron,
                                      W.glut_wire_icosahedron, W.glut_wire_dodecahedron,
                                      W.glut_wire_rhombic_dodecahedron)}
SHAPES = {f.__name__: f for f in (W.glut_wire_sphere, W.glut_wire_cone, W.glut_wire_cylinder,
                                   W.glut_wire_torus, W.glut_wire_cube, W.glut_wire_teapot,
                                   W.glut_wire_sierpinski_sponge, *POLYHEDRA.values())}


def segment_indices(mode: int, n: int) -> np.ndarray:
    """(m, 2) vertex indices of the segments GL draws for n vertices of a line mode."""
    k = np.arange(n)
    if mode == LINES:
        return k[: n // 2 * 2].reshape(-1, 2)
    if mode == STRIP:
        return np.stack([k[:-1], k[1:]], axis=1)
    if mode == LOOP:
        return np.stack([k, (k + 1) % n], axis=1) if n >= 2 else np.zeros((0, 2), int)
    raise ValueError(mode)


def segments(calls):
    """(m, 2, 3) positions and normals of the line segments of the calls, in order."""
    pos, nrm = [np.zeros((0, 2, 3))], [np.zeros((0, 2, 3))]
    for c in calls:
        s = segment_indices(c.mode, len(c))
        pos.append(c.positions[s])
        nrm.append(c.normals[s])
    return np.concatenate(pos), np.concatenate(nrm)


def stream(calls):
    return [(c.mode, len(c)) for c in calls]


def unit(n, tol=2e-7):
    return np.allclose(np.linalg.norm(n.reshape(-1, 3), axis=1), 1.0, atol=tol)


def pairs(calls):
    """Every (position, normal) a stream sends, as a set of 6-tuples."""
    return {tuple(r) for c in calls for r in np.hstack([c.positions, c.normals]).tolist()}


# -- pure numpy checks ---------------------------------------------------------------------------

@pytest.mark.parametrize("name", list(SHAPES))
def test_streams_are_read_only_lines_with_normals(name):
    args = {"glut_wire_sphere": (1.0, 6, 4), "glut_wire_cone": (1.0, 2.0, 6, 2),
            "glut_wire_cylinder": (1.0, 2.0, 6, 2), "glut_wire_torus": (0.2, 1.0, 5, 6),
            "glut_wire_cube": (1.0,), "glut_wire_teapot": (1.0,),
            "glut_wire_sierpinski_sponge": (1, (0.0, 0.0, 0.0), 1.0)}.get(name, ())
    calls = SHAPES[name](*args)
    assert calls and all(c.mode in (LINES, LOOP, STRIP) for c in calls)
    for c in calls:
        assert c.positions.dtype == np.float64 and c.positions.shape == (len(c), 3)
        assert c.normals.shape == (len(c), 3) and c.texcoords is None
        assert not c.positions.flags.writeable and not c.normals.flags.writeable
        # the values GL receives are GLfloats
        assert np.array_equal(c.positions, c.positions.astype(np.float32))


@pytest.mark.parametrize("r,slices,stacks", [(1.25, 10, 6), (0.5, 3, 2), (2.0, 1, 4)])
def test_sphere_stream(r, slices, stacks):
    calls = W.glut_wire_sphere(r, slices, stacks)
    assert stream(calls) == [(STRIP, stacks + 1)] * slices + [(LOOP, slices)] * (stacks - 1)
    pos, nrm = segments(calls)
    assert len(pos) == slices * stacks + (stacks - 1) * (slices if slices > 1 else 0)
    assert np.allclose(np.linalg.norm(pos, axis=2), r, atol=1e-6)
    assert unit(nrm) and np.allclose(nrm, pos / r, atol=1e-6)
    for m in calls[:slices]:                    # meridians: pole to pole, z going down
        assert m.positions[0].tolist() == [0, 0, r] and m.positions[-1].tolist() == [0, 0, -r]
        assert np.all(np.diff(m.positions[:, 2]) < 0)
    for ring in calls[slices:]:                 # parallels: constant z, clockwise seen from +z
        assert np.all(ring.positions[:, 2] == ring.positions[0, 2])
    # the vertex array is the solid sphere's, bit for bit
    assert pairs(calls) == pairs(glut_solid_sphere(r, slices, stacks))


@pytest.mark.parametrize("shape", ["cone", "cylinder"])
@pytest.mark.parametrize("slices,stacks", [(9, 3), (4, 1), (1, 2)])
def test_cone_and_cylinder_streams(shape, slices, stacks):
    base, h = 1.5, 2.0
    if shape == "cone":
        calls, solid = W.glut_wire_cone(base, h, slices, stacks), glut_solid_cone
        loops = stacks
    else:
        calls, solid = W.glut_wire_cylinder(base, h, slices, stacks), glut_solid_cylinder
        loops = stacks + 1
    assert stream(calls) == [(LINES, 2 * slices)] + [(LOOP, slices)] * loops
    pos, nrm = segments(calls)
    assert unit(nrm)
    z = pos[..., 2]
    rho = np.hypot(pos[..., 0], pos[..., 1])
    expect = base * (1 - z / h) if shape == "cone" else np.full_like(z, base)
    assert np.allclose(rho, expect, atol=1e-6)
    assert z.min() == 0.0 and np.isclose(z.max(), h, atol=1e-6)
    # the slice lines run from the base circle to the apex / the top circle
    lines = calls[0].positions.reshape(slices, 2, 3)
    assert np.all(lines[:, 0, 2] == 0.0) and np.allclose(lines[:, 1, 2], h, atol=1e-6)
    # circles from z = 0 up in steps of h / stacks (the cone's apex circle is left out)
    heights = [c.positions[0, 2] for c in calls[1:]]
    assert np.allclose(heights, np.arange(loops) * h / stacks, atol=1e-6)
    # every vertex carries the side normal: radial for the cylinder, across the slant for
    # the cone, never a cap normal
    assert np.all(np.abs(nrm[..., 2]) < 1.0)
    if shape == "cylinder":
        assert np.allclose(nrm[..., :2] * base, pos[..., :2], atol=1e-6)
        assert np.all(nrm[..., 2] == 0.0)
    else:
        slant = np.stack([-pos[..., 0], -pos[..., 1], h - pos[..., 2]], axis=-1)
        real = np.linalg.norm(slant, axis=-1) > 1e-3
        assert np.allclose(np.einsum("...i,...i", nrm, slant)[real], 0.0, atol=1e-6)
    # vertex and normal arrays are the solid's (its side rings), bit for bit
    assert pairs(calls) <= pairs(solid(base, h, slices, stacks))


@pytest.mark.parametrize("sides,rings", [(8, 12), (2, 2), (3, 7)])
def test_torus_stream(sides, rings):
    ri, ro = 0.25, 1.0
    calls = W.glut_wire_torus(ri, ro, sides, rings)
    assert stream(calls) == [(LOOP, sides)] * rings + [(LOOP, rings)] * sides
    pos, nrm = segments(calls)
    assert len(pos) == 2 * sides * rings
    centre = pos * (1, 1, 0)
    centre *= ro / np.linalg.norm(centre, axis=2, keepdims=True)
    tube = pos - centre
    assert np.allclose(np.linalg.norm(tube, axis=2), ri, atol=1e-6)
    assert unit(nrm) and np.allclose(nrm, tube / ri, atol=1e-6)
    # ring loops: one tube cross-section each (constant angle round z); side loops: constant z
    for c in calls[:rings]:
        ang = np.arctan2(c.positions[:, 1], c.positions[:, 0])
        assert np.allclose(ang, ang[0], atol=1e-6)
    for c in calls[rings:]:
        assert np.all(c.positions[:, 2] == c.positions[0, 2])
    assert pairs(calls) == pairs(glut_solid_torus(ri, ro, sides, rings))


def test_torus_indices_wrap_as_glushort():
    """Past 65535 vertices freeglut's GLushort indices wrap (it only warns): the last ring's
    loop starts at vertex 65535 and goes on with vertices 0, 1, ... of the first ring."""
    sides, rings = 257, 256                     # 65792 vertices
    calls = W.glut_wire_torus(0.05, 1.0, sides, rings)
    assert stream(calls) == [(LOOP, sides)] * rings + [(LOOP, rings)] * sides
    last = calls[rings - 1].positions
    assert np.array_equal(last[1:], calls[0].positions[:sides - 1])
    assert np.array_equal(last[0], calls[rings].positions[-1])     # vertex 255 * 257 + 0
    side = calls[rings + 1].positions                              # j * 257 + 1: 65536 -> 0
    assert np.array_equal(side[-1], calls[0].positions[0])


def test_cube_stream():
    calls = W.glut_wire_cube(3.0)
    assert stream(calls) == [(LOOP, 4)] * 6
    pos, nrm = segments(calls)
    assert np.all(np.abs(pos) == 1.5)
    # each face loop lies in its face plane, with that face's normal at each corner
    face_n = np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0], [0, 0, -1]])
    for c, n in zip(calls, face_n, strict=True):
        assert np.all(c.normals == n) and np.all(c.positions @ n == 1.5)
    assert np.array_equal(W.glut_wire_cube(1.0)[0].positions * 3.0, calls[0].positions)


def test_teapot_stream():
    calls = W.glut_wire_teapot(1.0)
    assert stream(calls) == [(STRIP, 10)] * 640
    pos, nrm = segments(calls)
    assert len(pos) == 640 * 9 and np.isfinite(pos).all()
    assert unit(nrm, tol=1e-6)
    # the patch corners (u, v in {0, 1}) are the solid teapot's, so its extent in y
    lo, hi = pos.reshape(-1, 3).min(0), pos.reshape(-1, 3).max(0)
    solid = glut_solid_teapot(1.0)[0].positions
    assert lo[1] == solid[:, 1].min() and hi[1] == solid[:, 1].max()
    assert np.isclose(lo[1], -0.7875) and np.isclose(hi[1], 0.7875)
    assert np.allclose(lo, solid.min(0), atol=2e-2) and np.allclose(hi, solid.max(0), atol=2e-2)
    # the first half goes along u (constant v), patch by patch; the second along v: the two
    # halves hold the same 32 x 10 x 10 vertices, transposed within each patch
    along_u = np.stack([c.positions for c in calls[:320]]).reshape(32, 10, 10, 3)
    along_v = np.stack([c.positions for c in calls[320:]]).reshape(32, 10, 10, 3)
    assert np.array_equal(along_u, along_v.transpose(0, 2, 1, 3))
    big = W.glut_wire_teapot(2.0)
    assert np.allclose(np.stack([c.positions for c in big]),
                       2 * np.stack([c.positions for c in calls]), atol=1e-6)


# (faces, corners per face, circumradius) of freeglut's polyhedra
POLYHEDRON_SIZES = {
    "glut_wire_tetrahedron": (4, 3, 1.0), "glut_wire_octahedron": (8, 3, 1.0),
    "glut_wire_icosahedron": (20, 3, 1.0), "glut_wire_dodecahedron": (12, 5, 3 ** 0.5),
    "glut_wire_rhombic_dodecahedron": (12, 4, 1.0)}


@pytest.mark.parametrize("name", list(POLYHEDRA))
def test_polyhedron_stream(name):
    nfaces, corners, radius = POLYHEDRON_SIZES[name]
    calls = POLYHEDRA[name]()
    assert stream(calls) == [(LOOP, corners)] * nfaces
    pos, nrm = segments(calls)
    assert np.isclose(np.linalg.norm(pos, axis=2).max(), radius, atol=1e-6)
    for c in calls:
        # one normal per face, outward, perpendicular to the face's plane
        assert np.all(c.normals == c.normals[0])
        n = c.normals[0] / np.linalg.norm(c.normals[0])
        d = c.positions @ n
        assert np.allclose(d, d[0], atol=1e-6) and d[0] > 0
        # the loop goes counter-clockwise seen from outside
        e = np.cross(c.positions[1] - c.positions[0], c.positions[2] - c.positions[1])
        assert e @ n > 0
    # a closed surface: every edge is drawn twice, once in each direction (by its two faces)
    pts = np.round(pos.reshape(-1, 3), 5) + 0.0
    _, ids = np.unique(pts, axis=0, return_inverse=True)
    edges = [tuple(e) for e in ids.reshape(-1, 2).tolist()]
    assert len(set(edges)) == len(edges) and all((b, a) in set(edges) for a, b in edges)


def test_sponge_stream():
    offset, scale = np.array([0.5, -0.25, 2.0]), 1.5
    tet = W.glut_wire_tetrahedron()
    for levels in range(4):
        calls = W.glut_wire_sierpinski_sponge(levels, offset, scale)
        assert stream(calls) == [(LOOP, 3)] * (4 * 4 ** levels)
        # the solid sponge's vertex array, face by face
        solid = glut_solid_sierpinski_sponge(levels, offset, scale)[0]
        assert np.array_equal(np.concatenate([c.positions for c in calls]), solid.positions)
        assert np.array_equal(np.concatenate([c.normals for c in calls]), solid.normals)
        # the tetrahedron's faces, normals and face order in each copy
        assert np.array_equal(np.concatenate([c.normals for c in calls]),
                              np.tile(np.concatenate([c.normals for c in tet]),
                                      (4 ** levels, 1)))
        pos, _ = segments(calls)
        assert np.isclose(np.linalg.norm(pos - offset, axis=2).max(), scale, atol=1e-5)
    assert W.glut_wire_sierpinski_sponge(-1, offset, scale) == []
    assert W.glut_wire_sierpinski_sponge(16, offset, scale) == []


def test_counts_that_draw_nothing():
    assert W.glut_wire_sphere(1.0, 0, 5) == [] and W.glut_wire_sphere(1.0, 5, 1) == []
    assert W.glut_wire_sphere(1.0, 5, -3) == []
    # negative slices with a vertex count slices * (stacks - 1) + 2 of 0
    assert W.glut_wire_sphere(1.0, -2, 2) == [] and W.glut_wire_sphere(1.0, -1, 3) == []
    assert W.glut_wire_cone(1, 1, 5, 0) == [] and W.glut_wire_cone(1, 1, -5, 0) == []
    assert W.glut_wire_cylinder(1, 1, 0, 3) == [] and W.glut_wire_cylinder(1, 1, 5, -1) == []
    assert W.glut_wire_torus(0.2, 1.0, 1, 5) == [] and W.glut_wire_torus(0.2, 1.0, 5, -5) == []
    assert W.glut_wire_torus(0.2, 1.0, -4, 5) == []


# negative slices that freeglut sizes a negative array with: fgError ends its program
FATAL = [("glut_wire_sphere", [1.0, -3, 4]), ("glut_wire_sphere", [1.0, -1, 2]),
         ("glut_wire_cone", [1.0, 1.0, -3, 2]), ("glut_wire_cylinder", [1.0, 1.0, -1, 1])]


@pytest.mark.parametrize("name,args", FATAL)
def test_negative_slices_that_end_freeglut_are_input_errors(name, args):
    with pytest.raises(InputError, match="slices"):
        SHAPES[name](*args)


def test_one_slice_loops_draw_no_segment():
    # slices == 1: parallels of one vertex, which a GL_LINE_LOOP draws nothing of
    calls = W.glut_wire_sphere(1.0, 1, 3)
    assert stream(calls) == [(STRIP, 4), (LOOP, 1), (LOOP, 1)]
    assert len(segments(calls)[0]) == 3


# -- against freeglut through OSMesa ------------------------------------------------------------

PRELUDE = r'''
import ctypes, ctypes.util, json, os, sys
os.environ["PYOPENGL_PLATFORM"] = "osmesa"

def load_glut():
    """freeglut, marked initialised (its draws need no window since 3.2), or (None, why)."""
    name = ctypes.util.find_library("glut")
    if not name:
        return None, "freeglut (libglut) not found"
    glut = ctypes.CDLL(name)
    # freeglut refuses to draw before glutInit, which wants an X display. Its state struct
    # starts {Position {-1, -1, 0}, Size {300, 300, 1}, DisplayMode, Initialised}: recognise
    # that layout, then mark it initialised.
    try:
        state = (ctypes.c_int32 * 8).in_dll(glut, "fgState")
        raw = (ctypes.c_uint8 * 32).from_address(ctypes.addressof(state))
        ok = list(state[:2]) == [-1, -1] and list(state[3:5]) == [300, 300] and raw[28] == 0
    except ValueError:
        ok = False
    if not ok:
        return None, "unrecognised freeglut state layout"
    raw[28] = 1
    d, i = ctypes.c_double, ctypes.c_int
    for fn, args in [("glutWireSphere", [d, i, i]), ("glutWireCube", [d]),
                     ("glutWireTorus", [d, d, i, i]), ("glutWireCone", [d, d, i, i]),
                     ("glutWireCylinder", [d, d, i, i]), ("glutWireTeapot", [d]),
                     ("glutWireTetrahedron", []), ("glutWireOctahedron", []),
                     ("glutWireIcosahedron", []), ("glutWireDodecahedron", []),
                     ("glutWireRhombicDodecahedron", []),
                     ("glutWireSierpinskiSponge", [i, ctypes.POINTER(d), d])]:
        getattr(glut, fn).argtypes = args
        getattr(glut, fn).restype = None
    return glut, ""


def draw(glut, case):
    kind, args = case["kind"], case["args"]
    if kind == "glut_wire_sierpinski_sponge":                    # offset: a double[3]
        glut.glutWireSierpinskiSponge(args[0], (ctypes.c_double * 3)(*args[1]), args[2])
    else:
        getattr(glut, "glutWire" + "".join(w.title() for w in kind.split("_")[2:]))(*args)
'''

REFERENCE = PRELUDE + r'''
''' + osmesa_setup(64, "1 << 22") + r'''
glut, glut_why = load_glut()


def feedback(case, texgen):
    """The (s, t, r) texture coordinates of each line segment's two vertices."""
    GL.glEnable(GL.GL_TEXTURE_2D)
    for c, on in ((GL.GL_S, GL.GL_TEXTURE_GEN_S), (GL.GL_T, GL.GL_TEXTURE_GEN_T),
                  (GL.GL_R, GL.GL_TEXTURE_GEN_R)):
        GL.glTexGeni(c, GL.GL_TEXTURE_GEN_MODE, texgen)
        GL.glEnable(on)
    GL.glTexCoord4f(0, 0, 0, 1)
    GL.glNormal3f(0.0, 0.0, 1.0)
    R.glFeedbackBuffer(NBUF, GL.GL_4D_COLOR_TEXTURE, fb)
    R.glRenderMode(GL.GL_FEEDBACK)
    draw(glut, case)
    k = R.glRenderMode(GL.GL_RENDER)
    assert k >= 0, "feedback buffer overflow"
    a = np.ctypeslib.as_array(fb)[:k].reshape(-1, 25)       # LINE_TOKEN, 2 x 12 values
    assert np.all((a[:, 0] == GL.GL_LINE_TOKEN) | (a[:, 0] == GL.GL_LINE_RESET_TOKEN))
    return a[:, 1:].reshape(-1, 2, 12)[..., 8:11].copy()


cases = json.load(open(sys.argv[1]))
out = {"glut_why": np.array(glut_why)}
if glut is not None:
    for n, case in enumerate(cases):
        out[f"pos{n}"] = feedback(case, GL.GL_OBJECT_LINEAR)
        out[f"nrm{n}"] = feedback(case, 0x8511)                  # GL_NORMAL_MAP
np.savez(sys.argv[2], **out)
'''

CASES = {
    # the first wire teapot sets the normals freeglut keeps for every later one
    "teapot": dict(kind="glut_wire_teapot", args=[1.0]),
    "teapot-second-size": dict(kind="glut_wire_teapot", args=[2.5], exact_normals=False),
    "teapot-small": dict(kind="glut_wire_teapot", args=[0.6], exact_normals=False),
    "sphere": dict(kind="glut_wire_sphere", args=[1.3, 16, 9]),
    "sphere-two-stacks": dict(kind="glut_wire_sphere", args=[0.8, 5, 2]),
    "sphere-one-slice": dict(kind="glut_wire_sphere", args=[1.0, 1, 4]),
    "sphere-two-slices": dict(kind="glut_wire_sphere", args=[1.0, 2, 3]),
    "sphere-no-slices": dict(kind="glut_wire_sphere", args=[1.0, 0, 5]),
    "sphere-one-stack": dict(kind="glut_wire_sphere", args=[1.0, 6, 1]),
    "sphere-negative-zero-vertices": dict(kind="glut_wire_sphere", args=[1.0, -2, 2]),
    "sphere-negative-zero-vertices-2": dict(kind="glut_wire_sphere", args=[1.0, -1, 3]),
    "sphere-negative-stacks": dict(kind="glut_wire_sphere", args=[1.0, 6, -4]),
    "cone": dict(kind="glut_wire_cone", args=[1.0, 2.0, 11, 3]),
    "cone-one-stack": dict(kind="glut_wire_cone", args=[0.5, 1.5, 3, 1]),
    "cone-negative-base": dict(kind="glut_wire_cone", args=[-1.0, 2.5, 7, 4]),
    "cone-one-slice": dict(kind="glut_wire_cone", args=[1.0, 1.0, 1, 2]),
    "cone-no-stacks": dict(kind="glut_wire_cone", args=[1.0, 1.0, -3, 0]),
    "cylinder": dict(kind="glut_wire_cylinder", args=[1.0, 2.0, 11, 3]),
    "cylinder-one-stack": dict(kind="glut_wire_cylinder", args=[0.7, 1.2, 4, 1]),
    "cylinder-two-slices": dict(kind="glut_wire_cylinder", args=[1.0, -1.0, 2, 2]),
    "cylinder-no-slices": dict(kind="glut_wire_cylinder", args=[1.0, 1.0, 0, 2]),
    "torus": dict(kind="glut_wire_torus", args=[0.3, 1.2, 9, 13]),
    "torus-two": dict(kind="glut_wire_torus", args=[0.2, 1.0, 2, 2]),
    "torus-one-side": dict(kind="glut_wire_torus", args=[0.3, 1.2, 1, 5]),
    "torus-negative": dict(kind="glut_wire_torus", args=[0.3, 1.2, -4, 5]),
    # 65792 vertices: freeglut's GLushort indices wrap
    "torus-wrapped-indices": dict(kind="glut_wire_torus", args=[0.05, 1.0, 257, 256]),
    "cube": dict(kind="glut_wire_cube", args=[1.0]),
    "cube-scaled": dict(kind="glut_wire_cube", args=[1.7]),
    "cube-negative": dict(kind="glut_wire_cube", args=[-0.3]),
    **{k.replace("glut_wire_", ""): dict(kind=k, args=[]) for k in POLYHEDRA},
    "sponge": dict(kind="glut_wire_sierpinski_sponge", args=[0, [0.0, 0.0, 0.0], 1.0]),
    "sponge-offset": dict(kind="glut_wire_sierpinski_sponge", args=[1, [0.3, -1.1, 1 / 3], 1.7]),
    "sponge-3": dict(kind="glut_wire_sierpinski_sponge", args=[3, [-0.7, 0.1, 2.3], 2.9]),
    # 4^16 tetrahedra wrap freeglut's 32-bit count to 0: nothing is drawn
    "sponge-16": dict(kind="glut_wire_sierpinski_sponge", args=[16, [0.0, 0.0, 0.0], 1.0]),
    "sponge-negative": dict(kind="glut_wire_sierpinski_sponge", args=[-1, [0.0, 0.0, 0.0], 1.0]),
}
ORDER = list(CASES)


def _needs_mesa():
    if importlib.util.find_spec("OpenGL") is None:
        pytest.skip("PyOpenGL is not installed")
    if not ctypes.util.find_library("OSMesa"):
        pytest.skip("Mesa's OSMesa library is not installed")
    if not ctypes.util.find_library("glut"):
        pytest.skip("freeglut (libglut) is not installed")


@pytest.fixture(scope="module")
def freeglut(tmp_path_factory):
    _needs_mesa()
    tmp = tmp_path_factory.mktemp("freeglut-wires")
    script, cases, result = tmp / "reference.py", tmp / "cases.json", tmp / "reference.npz"
    script.write_text(REFERENCE)
    cases.write_text(json.dumps([CASES[k] for k in ORDER]))
    run = subprocess.run([sys.executable, str(script), str(cases), str(result)],
                         capture_output=True, text=True, timeout=300)
    if run.returncode == 3:
        pytest.skip("OSMesa " + run.stdout.strip())
    assert run.returncode == 0, run.stderr[-3000:]
    with np.load(result) as ref:
        out = {k: ref[k] for k in ref.files}
    if "pos0" not in out:
        pytest.skip(str(out["glut_why"]))
    return out


@pytest.mark.parametrize("name", ORDER)
def test_matches_freeglut(freeglut, name):
    case, n = CASES[name], ORDER.index(name)
    ref_pos, ref_nrm = freeglut[f"pos{n}"], freeglut[f"nrm{n}"]
    pos, nrm = segments(SHAPES[case["kind"]](*case["args"]))
    assert pos.shape == ref_pos.shape, "different segment count"
    if not len(pos):
        return
    scale = max(1.0, float(np.abs(ref_pos).max()))
    dpos = np.abs(pos - ref_pos).max() / scale
    dnrm = np.abs(nrm - ref_nrm).max()
    assert dpos <= 1e-5 and dnrm <= 1e-5, (dpos, dnrm)
    # the float32 arithmetic is mirrored: the same bits as freeglut (its later wire teapots
    # keep the first one's normals)
    assert dpos == 0.0, dpos
    if case.get("exact_normals", True):
        assert dnrm == 0.0, dnrm


FATAL_SCRIPT = PRELUDE + r'''
glut, why = load_glut()
if glut is None:
    print("unavailable:", why)
    sys.exit(3)
draw(glut, json.loads(sys.argv[1]))
print("returned")
'''


@pytest.mark.parametrize("name,args", FATAL)
def test_freeglut_ends_the_program_for_those_negative_slices(tmp_path, name, args):
    """What the InputError stands for: freeglut sizes an array with the negative count,
    malloc fails and fgError ends the program (no GL call is made before, so no context)."""
    _needs_mesa()
    script = tmp_path / "fatal.py"
    script.write_text(FATAL_SCRIPT)
    run = subprocess.run([sys.executable, str(script), json.dumps(dict(kind=name, args=args))],
                         capture_output=True, text=True, timeout=60)
    if run.returncode == 3:
        pytest.skip(run.stdout.strip())
    assert run.returncode != 0 and "returned" not in run.stdout, (run.returncode, run.stdout)
    assert "Failed to allocate memory" in run.stderr, run.stderr[-2000:]
