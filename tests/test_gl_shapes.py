"""The draw calls of the GLU quadrics and freeglut solids (phong.gl.glu.shapes, .glut.shapes).

Two kinds of tests:

* pure numpy checks of the streams (counts, modes, unit and outward normals, windings, closed
  meshes, the GL decomposition of each mode), which always run;
* a comparison with the real libraries: a subprocess draws each shape with Debian's Mesa libGLU
  and freeglut into an OSMesa context in GL feedback mode, where texture-coordinate generation
  reports each triangle vertex's object position (GL_OBJECT_LINEAR) and normal
  (GL_NORMAL_MAP, identity modelview), and flat-shaded renders show which vertex provokes each
  triangle. Our streams, triangulated with ``shapes.triangulate``, must match vertex for vertex.
  These skip, with the reason, where PyOpenGL/OSMesa (or freeglut) is not installed.
"""

from __future__ import annotations

import ctypes.util
import importlib.util
import json
import subprocess
import sys
import time

import numpy as np
import pytest
from gl.feedback import osmesa_setup

from phong.gl import shapes as S
from phong.gl.glu.shapes import glu_cylinder, glu_disk, glu_partial_disk, glu_sphere
from phong.gl.glut.polyhedra import (
    glut_solid_dodecahedron,
    glut_solid_icosahedron,
    glut_solid_octahedron,
    glut_solid_rhombic_dodecahedron,
    glut_solid_sierpinski_sponge,
    glut_solid_tetrahedron,
)
from phong.gl.glut.shapes import (
    glut_solid_cone,
    glut_solid_cube,
    glut_solid_cylinder,
    glut_solid_sphere,
    glut_solid_teapot,
    glut_solid_torus,
)

POLYHEDRA = {f.__name__: f for f in (glut_solid_tetrahedron, glut_solid_octahedron,
                                      glut_solid_icosahedron, glut_solid_dodecahedron,
                                      glut_solid_rhombic_dodecahedron)}
SHAPES = {f.__name__: f for f in (glu_sphere, glu_cylinder, glu_disk, glu_partial_disk,
                                   glut_solid_sphere, glut_solid_cube, glut_solid_torus,
                                   glut_solid_cone, glut_solid_cylinder, glut_solid_teapot,
                                   glut_solid_sierpinski_sponge, *POLYHEDRA.values())}
TRI, STRIP, FAN = S.GL_TRIANGLES, S.GL_TRIANGLE_STRIP, S.GL_TRIANGLE_FAN
QUADS, QSTRIP, POLY = S.GL_QUADS, S.GL_QUAD_STRIP, S.GL_POLYGON


def triangles(prims, current_normal=(0.0, 0.0, 1.0)):
    """(m, 3, 3) positions and normals of the triangles GL draws for the primitives."""
    pos, nrm = [np.zeros((0, 3, 3))], [np.zeros((0, 3, 3))]
    for p in prims:
        t = S.triangulate(p.mode, len(p))
        pos.append(p.positions[t])
        n = p.normals if p.normals is not None else np.tile(current_normal, (len(p), 1))
        nrm.append(n[t])
    return np.concatenate(pos), np.concatenate(nrm)


def face_normals(pos):
    """Unnormalised geometric normals (counter-clockwise front) and a mask of real triangles."""
    g = np.cross(pos[:, 1] - pos[:, 0], pos[:, 2] - pos[:, 0])
    area = np.linalg.norm(g, axis=1)
    return g, area > 1e-6 * max(area.max(), 1e-300)


def assert_closed(pos, decimals=5):
    """Every edge of the non-degenerate triangles is shared by exactly two triangles, once in
    each direction (a closed, consistently wound surface)."""
    pts = np.round(pos, decimals).reshape(-1, 3) + 0.0
    _, ids = np.unique(pts, axis=0, return_inverse=True)
    tri = ids.reshape(-1, 3)
    tri = tri[(tri[:, 0] != tri[:, 1]) & (tri[:, 1] != tri[:, 2]) & (tri[:, 2] != tri[:, 0])]
    edges = np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]])
    directed = {tuple(e) for e in edges.tolist()}
    assert len(directed) == len(edges), "an edge is used twice in the same direction"
    assert all((b, a) in directed for a, b in directed), "open edge"


def unit(n, tol=2e-7):
    return np.allclose(np.linalg.norm(n.reshape(-1, 3), axis=1), 1.0, atol=tol)


# -- the decomposition of each mode ------------------------------------------------------------

@pytest.mark.parametrize("mode,n,count", [(TRI, 9, 3), (TRI, 8, 2), (STRIP, 9, 7), (FAN, 9, 7),
                                          (QUADS, 9, 4), (QSTRIP, 9, 6), (POLY, 9, 7),
                                          (STRIP, 2, 0), (QSTRIP, 3, 0)])
def test_triangulate_counts(mode, n, count):
    t = S.triangulate(mode, n)
    assert t.shape == (count, 3)
    assert t.size == 0 or t.max() < n


def test_triangulate_provoking_vertex_last():
    # GL's provoking vertices: strip/fan triangle i -> i + 2, quad q -> 4q + 3,
    # quad strip quad q -> 2q + 3, polygon -> vertex 0
    assert S.triangulate(STRIP, 6)[:, 2].tolist() == [2, 3, 4, 5]
    assert S.triangulate(FAN, 5)[:, 2].tolist() == [2, 3, 4]
    assert S.triangulate(QUADS, 8)[:, 2].tolist() == [3, 3, 7, 7]
    assert S.triangulate(QSTRIP, 8)[:, 2].tolist() == [3, 3, 5, 5, 7, 7]
    assert S.triangulate(POLY, 5)[:, 2].tolist() == [0, 0, 0]
    # odd strip triangles swap their first two vertices to keep the winding
    assert S.triangulate(STRIP, 4).tolist() == [[0, 1, 2], [2, 1, 3]]


# -- pure numpy checks: GLU ----------------------------------------------------------------------

def test_primitive_arrays():
    p = glu_sphere(1.0, 6, 4)[0]
    assert p.positions.dtype == np.float64 and p.positions.shape == (8, 3)
    assert p.normals.shape == (8, 3)
    assert not p.positions.flags.writeable and not p.normals.flags.writeable


@pytest.mark.parametrize("orientation", ["outside", "inside"])
@pytest.mark.parametrize("normals", ["smooth", "flat", "none"])
def test_glu_sphere_stream(normals, orientation):
    r, slices, stacks = 1.5, 12, 7
    prims = glu_sphere(r, slices, stacks, normals, orientation, current_normal=(0, 0, 1))
    assert [p.mode for p in prims] == [FAN, FAN] + [QSTRIP] * (stacks - 2)
    assert [len(p) for p in prims] == [slices + 2] * 2 + [2 * (slices + 1)] * (stacks - 2)
    assert np.allclose(prims[0].positions[0], (0, 0, r)) and np.allclose(prims[1].positions[0],
                                                                          (0, 0, -r))
    pos, nrm = triangles(prims)
    assert np.allclose(np.linalg.norm(pos, axis=2), r, atol=1e-6)
    assert len(pos) == 2 * slices * (stacks - 1)
    assert_closed(pos)
    sign = 1.0 if orientation == "outside" else -1.0
    g, real = face_normals(pos)
    centre = pos.mean(axis=1)
    assert np.all(sign * np.einsum("ij,ij->i", g[real], centre[real]) > 0)     # winding
    if normals == "none":
        assert all(p.normals is None for p in prims)
    elif normals == "smooth":
        assert unit(nrm)
        assert np.allclose(nrm, sign * pos / r, atol=1e-6)
    else:  # flat: the provoking vertex carries the face normal (half-slice, half-stack angles)
        assert unit(nrm)
        prov = nrm[:, 2]
        gn = g[real] / np.linalg.norm(g[real], axis=1, keepdims=True)
        assert np.all(np.einsum("ij,ij->i", prov[real], gn) > 0.97)     # faces the front side


def test_glu_sphere_flat_inherits_current_normal():
    cur = (0.25, 0.5, 0.75)
    prims = glu_sphere(1.0, 6, 4, "flat", current_normal=cur)
    assert np.allclose(prims[0].normals[:2], cur)           # +z apex and first rim vertex
    assert not np.allclose(prims[0].normals[2], cur)
    assert np.allclose(prims[1].normals[0], prims[0].normals[-1])     # -z apex: left over
    assert np.allclose(prims[2].normals[0], prims[1].normals[-1])     # strip's first vertex


@pytest.mark.parametrize("orientation", ["outside", "inside"])
@pytest.mark.parametrize("normals", ["smooth", "flat"])
def test_glu_cylinder_stream(normals, orientation):
    base, top, h, slices, stacks = 1.0, 0.4, 2.0, 9, 4
    prims = glu_cylinder(base, top, h, slices, stacks, normals, orientation)
    assert [p.mode for p in prims] == [QSTRIP] * stacks
    assert all(len(p) == 2 * (slices + 1) for p in prims)
    pos, nrm = triangles(prims)
    z = pos[..., 2]
    radius = np.hypot(pos[..., 0], pos[..., 1])
    assert np.allclose(radius, base + (top - base) * z / h, atol=1e-6)
    assert z.min() == 0.0 and np.isclose(z.max(), h)
    assert unit(nrm)
    sign = 1.0 if orientation == "outside" else -1.0
    g, real = face_normals(pos)
    radial = pos.mean(axis=1) * (1, 1, 0)
    assert np.all(sign * np.einsum("ij,ij->i", g[real], radial[real]) > 0)
    # the slant normal's z, which GLU does not negate for GLU_INSIDE (a quad.c quirk)
    assert np.allclose(nrm[..., 2], (base - top) / np.hypot(base - top, h), atol=1e-6)


@pytest.mark.parametrize("inner", [0.0, 0.5])
@pytest.mark.parametrize("orientation", ["outside", "inside"])
def test_glu_disk_stream(inner, orientation):
    outer, slices, loops = 2.0, 10, 3
    prims = glu_disk(inner, outer, slices, loops, orientation=orientation)
    # the loops' quad strips come as one GL_TRIANGLES call (see test_glu_disk_strips_...)
    modes = ([FAN] if inner == 0.0 else []) + [TRI]
    assert [p.mode for p in prims] == modes
    pos, nrm = triangles(prims)
    assert np.all(pos[..., 2] == 0.0)
    sign = 1.0 if orientation == "outside" else -1.0
    assert np.all(nrm == (0.0, 0.0, sign))
    g, real = face_normals(pos)
    assert real.all() and np.all(sign * g[:, 2] > 0)
    r = np.hypot(pos[..., 0], pos[..., 1])
    assert np.isclose(r.max(), outer) and np.isclose(r.min(), inner, atol=1e-7)


def test_glu_partial_disk_sweep():
    prims = glu_partial_disk(0.5, 1.0, 6, 1, 0.0, 90.0)
    p = prims[0].positions      # the strip's triangles: (s2, s0, s3), (s0, s1, s3), ...
    assert np.allclose(p[1], (0.0, 1.0, 0.0)) and np.allclose(p[-1], (0.5, 0.0, 0.0), atol=1e-7)
    neg = glu_partial_disk(0.5, 1.0, 6, 1, 90.0, -90.0)         # same sweep, from 0 to 90
    assert np.array_equal(neg[0].positions, p)


def _disk_strips(inner, outer, slices, loops, start, sweep, outside):
    """The slow twin of glu_partial_disk's strips: quad.c's loop, one GL_QUAD_STRIP of
    float32 positions per loop (innermost loop a fan when inner == 0, left out here)."""
    f = np.float32
    if sweep < -360.0 or sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start, sweep = start + sweep, -sweep
    delta = f(outer - inner)
    offset = float(f(start / 180.0 * np.pi))
    ang = [f(offset + ((np.pi * sweep) / 180.0) * i / slices) for i in range(slices + 1)]
    sc = np.array([np.sin(float(a)) for a in ang], f)
    cc = np.array([np.cos(float(a)) for a in ang], f)
    if sweep == 360.0:
        sc[slices], cc[slices] = sc[0], cc[0]
    strips = []
    for j in range(loops - 1 if inner == 0.0 else loops):
        rlow = f(outer - float(delta * (f(j) / f(loops))))
        rhigh = f(outer - float(delta * (f(j + 1) / f(loops))))
        low = np.stack([rlow * sc, rlow * cc, np.zeros_like(sc)], 1)
        high = np.stack([rhigh * sc, rhigh * cc, np.zeros_like(sc)], 1)
        first, second = (low, high) if outside else (high, low)
        strip = np.empty((2 * (slices + 1), 3), f)
        strip[0::2], strip[1::2] = first, second
        strips.append(S.DrawCall(QSTRIP, strip.astype(np.float64), None))
    return strips


@pytest.mark.parametrize("inner,outer,slices,loops,start,sweep", [
    (0.0, 2.0, 13, 3, 0.0, 360.0), (0.5, 2.0, 9, 4, 30.0, 135.0), (0.0, 1.0, 2, 7, 10.0, -90.0),
    (0.3, 0.3, 5, 2, 0.0, 400.0), (0.25, 1.0, 239, 1, -45.0, 359.0), (0.0, 1.5, 5, 1, 0, 360)])
@pytest.mark.parametrize("orientation", ["outside", "inside"])
def test_glu_disk_strips_draw_as_one_triangle_list_of_the_same_triangles(
        inner, outer, slices, loops, start, sweep, orientation):
    """Every loop's quad strip, triangulated as GL draws it, is in the one GL_TRIANGLES call,
    bit for bit, in order, each triangle's vertex order and provoking vertex (last) kept."""
    prims = glu_partial_disk(inner, outer, slices, loops, start, sweep, normals="none",
                             orientation=orientation)
    twin = _disk_strips(inner, outer, slices, loops, start, sweep, orientation == "outside")
    got = [p for p in prims if p.mode == TRI]
    assert len(got) == (1 if twin else 0) and len(prims) == len(got) + (inner == 0.0)
    if twin:
        assert np.array_equal(triangles(got)[0], triangles(twin)[0])


def test_glu_disk_of_many_loops_is_one_submission():
    """One draw call per loop took ~120 us a loop (24 s for these); one submission ~2 s."""
    from phong import gl

    gl.Context(16, 16, strict=True)
    q = gl.gluNewQuadric()
    gl.gluDisk(q, 0.0, 1.0, 2, 10)  # compiled once
    t = time.perf_counter()
    gl.gluDisk(q, 0.0, 1.0, 2, 10**5)
    gl.gluPartialDisk(q, 0.5, 1.0, 3, 10**5, 0.0, 90.0)
    gl.glFinish()
    assert time.perf_counter() - t < 8.0


def test_glu_invalid_arguments_draw_nothing():
    assert glu_sphere(1.0, 1, 4) == [] and glu_sphere(-1.0, 8, 4) == []
    assert glu_cylinder(1.0, 1.0, 0.0, 8, 1) == [] and glu_cylinder(1, 1, 1, 8, 0) == []
    assert glu_disk(2.0, 1.0, 8, 1) == [] and glu_disk(0.0, 0.0, 8, 1) == []
    with pytest.raises(ValueError):
        glu_sphere(1.0, 8, 4, normals="phong")


def test_glu_slices_clamp_to_cache_size():
    assert len(glu_cylinder(1, 1, 1, 500, 1)[0]) == 2 * 240


# -- pure numpy checks: freeglut ----------------------------------------------------------------

def test_glut_sphere_stream():
    r, slices, stacks = 1.25, 10, 6
    prims = glut_solid_sphere(r, slices, stacks)
    assert [p.mode for p in prims] == [STRIP] * stacks
    assert all(len(p) == 2 * (slices + 1) for p in prims)
    pos, nrm = triangles(prims)
    assert np.allclose(np.linalg.norm(pos, axis=2), r, atol=1e-6)
    assert unit(nrm) and np.allclose(nrm, pos / r, atol=1e-6)
    assert_closed(pos)
    g, real = face_normals(pos)
    assert real.sum() == 2 * slices * (stacks - 1)        # the pole strips have degenerate ones
    assert np.all(np.einsum("ij,ij->i", g[real], pos.mean(axis=1)[real]) > 0)


def test_glut_cube_stream():
    prims = glut_solid_cube(3.0)
    assert len(prims) == 1 and prims[0].mode == TRI and len(prims[0]) == 36
    pos, nrm = triangles(prims)
    assert np.all(np.abs(pos) == 1.5)
    assert_closed(pos)
    g, _ = face_normals(pos)
    assert np.allclose(g / np.linalg.norm(g, axis=1, keepdims=True), nrm[:, 0])
    assert np.all(nrm == nrm[:, :1])


def test_glut_torus_stream():
    ri, ro, sides, rings = 0.25, 1.0, 8, 12
    prims = glut_solid_torus(ri, ro, sides, rings)
    assert [p.mode for p in prims] == [STRIP] * sides
    assert all(len(p) == 2 * (rings + 1) for p in prims)
    pos, nrm = triangles(prims)
    ring_centre = pos * (1, 1, 0)
    ring_centre *= ro / np.linalg.norm(ring_centre, axis=2, keepdims=True)
    tube = pos - ring_centre
    assert np.allclose(np.linalg.norm(tube, axis=2), ri, atol=1e-6)
    assert unit(nrm) and np.allclose(nrm, tube / ri, atol=1e-6)
    assert_closed(pos)
    g, real = face_normals(pos)
    assert real.all() and np.all(np.einsum("ij,ij->i", g, tube.mean(axis=1)) > 0)


@pytest.mark.parametrize("shape", ["cone", "cylinder"])
def test_glut_cone_cylinder_streams(shape):
    slices, stacks = 9, 3
    if shape == "cone":
        prims = glut_solid_cone(1.0, 2.0, slices, stacks)
        assert len(prims) == stacks + 1
    else:
        prims = glut_solid_cylinder(1.0, 2.0, slices, stacks)
        assert len(prims) == stacks + 2
    assert all(p.mode == STRIP and len(p) == 2 * (slices + 1) for p in prims)
    pos, nrm = triangles(prims)
    assert unit(nrm)
    assert_closed(pos)
    g, real = face_normals(pos)
    # outward: the geometric normal points away from the axis point at the same height
    centre = pos.mean(axis=1)
    axis_pt = centre * (0, 0, 1) + (0, 0, 0)
    axis_pt[:, 2] = np.clip(axis_pt[:, 2], 0.5, 1.5)
    assert np.all(np.einsum("ij,ij->i", g[real], (centre - axis_pt)[real]) > 0)
    bottom = np.all(pos[..., 2] == 0.0, axis=1) & real
    assert np.all(nrm[bottom] == (0.0, 0.0, -1.0))


def test_glut_teapot_stream():
    prims = glut_solid_teapot(1.0)
    assert len(prims) == 1 and prims[0].mode == TRI and len(prims[0]) == 32 * 49 * 6
    pos, nrm = triangles(prims)
    assert unit(nrm, tol=1e-6) and np.isfinite(pos).all()
    lo, hi = pos.reshape(-1, 3).min(0), pos.reshape(-1, 3).max(0)
    assert np.allclose(lo, (-1.5, -0.7875, -1.0), atol=1e-6)     # y up, centred on y
    assert np.allclose(hi, (1.7169093, 0.7875, 1.0), atol=1e-6)  # the spout towards +x
    g, real = face_normals(pos)
    agree = np.einsum("ij,ij->i", g[real], nrm[real].mean(axis=1)) > 0
    assert agree.mean() < 0.01                   # GLUT's teapot is wound clockwise
    big = glut_solid_teapot(2.0)[0]
    assert np.allclose(big.positions, 2 * prims[0].positions, atol=1e-6)


def test_glut_invalid_arguments_draw_nothing():
    assert glut_solid_sphere(1.0, 0, 5) == [] and glut_solid_sphere(1.0, 5, 1) == []
    assert glut_solid_torus(0.2, 1.0, 1, 5) == [] and glut_solid_cone(1, 1, 5, 0) == []


# (faces, triangles, circumradius, the lengths of the faces' normals) of freeglut's polyhedra:
# its icosahedron's normals are unnormalised cross products, its rhombic dodecahedron's slanted
# faces have (sqrt(1/8), sqrt(1/8), 1/2)
POLYHEDRON_SIZES = {
    "glut_solid_tetrahedron": (4, 4, 1.0, [1.0] * 4),
    "glut_solid_octahedron": (8, 8, 1.0, [1.0] * 8),
    "glut_solid_icosahedron": (20, 20, 1.0, [0.9574541] * 20),
    "glut_solid_dodecahedron": (12, 36, 3 ** 0.5, [1.0] * 12),
    "glut_solid_rhombic_dodecahedron": (12, 24, 1.0, [0.5 ** 0.5] * 4 + [1.0] * 4
                                        + [0.5 ** 0.5] * 4)}


@pytest.mark.parametrize("name", list(POLYHEDRA))
def test_glut_polyhedron_stream(name):
    nfaces, ntri, radius, lengths = POLYHEDRON_SIZES[name]
    prims = POLYHEDRA[name]()
    assert len(prims) == 1 and prims[0].mode == TRI and len(prims[0]) == 3 * ntri
    pos, nrm = triangles(prims)
    assert_closed(pos)
    assert np.isclose(np.linalg.norm(pos, axis=2).max(), radius, atol=1e-6)
    assert np.all(nrm == nrm[:, :1])                                   # flat: one per face
    per_face = ntri // nfaces
    length = np.linalg.norm(nrm[::per_face, 0], axis=1)
    assert np.allclose(length, lengths, atol=1e-6), length
    g, real = face_normals(pos)
    assert real.all()
    # each normal is its face's outward geometric normal: the faces wind counter-clockwise
    gn = g / np.linalg.norm(g, axis=1, keepdims=True)
    assert np.allclose(gn, nrm[:, 0] / np.linalg.norm(nrm[:, 0], axis=1, keepdims=True),
                       atol=1e-6)
    assert np.all(np.einsum("ij,ij->i", gn, pos.mean(axis=1)) > 0)
    assert len(np.unique(np.round(nrm[:, 0], 6), axis=0)) == nfaces
    # a face's triangles are consecutive, in freeglut's face order
    assert np.all(nrm[::per_face, 0].repeat(per_face, axis=0) == nrm[:, 0])


def test_glut_tetrahedron_face_order():
    pos, nrm = triangles(glut_solid_tetrahedron())
    assert np.array_equal(nrm[0, 0], np.float32([-1.0, 0.0, 0.0]))     # opposite (1, 0, 0)
    # normals are minus the vertex each face leaves out
    verts = np.unique(pos.reshape(-1, 3), axis=0)
    for tri, n in zip(pos, nrm[:, 0], strict=True):
        out = [v for v in verts if not np.any(np.all(np.isclose(tri, v), axis=1))]
        assert len(out) == 1 and np.allclose(n, -out[0], atol=1e-6)


def test_glut_sponge_stream():
    offset, scale = np.array([0.5, -0.25, 2.0]), 1.5
    for levels in range(4):
        prims = glut_solid_sierpinski_sponge(levels, offset, scale)
        assert len(prims) == 1 and prims[0].mode == TRI and len(prims[0]) == 12 * 4 ** levels
        pos, nrm = triangles(prims)
        tet_pos, tet_nrm = triangles(glut_solid_tetrahedron())
        assert np.array_equal(nrm, np.tile(tet_nrm, (4 ** levels, 1, 1)))
        # 4^levels copies of the tetrahedron scaled by 2^-levels: same winding, outward
        small = tet_pos * scale / 2 ** levels
        moved = pos.reshape(4 ** levels, 4, 3, 3) - small[None]
        assert np.allclose(moved, moved[:, :1, :1], atol=1e-5)
        # the outer corners are the scaled tetrahedron's
        assert np.allclose(pos.reshape(-1, 3).min(0), (offset + scale * tet_pos.reshape(-1, 3)
                                                       .min(0)), atol=1e-5)
        assert np.isclose(np.linalg.norm(pos - offset, axis=2).max(), scale, atol=1e-5)
    assert glut_solid_sierpinski_sponge(-1, offset, scale) == []
    assert glut_solid_sierpinski_sponge(16, offset, scale) == []


def test_glut_sponge_depth_first():
    # level 1: the copy towards vertex i comes i-th, as freeglut's recursion writes it
    tet_pos, _ = triangles(glut_solid_tetrahedron())
    corners = np.unique(tet_pos.reshape(-1, 3), axis=0)
    pos, _ = triangles(glut_solid_sierpinski_sponge(1, (0, 0, 0), 2.0))
    centres = pos.reshape(4, 12, 3).mean(axis=1)
    table = np.array([[1, 0, 0], [-1 / 3, 0.942809041582, 0], [-1 / 3, -0.471404520791,
                      0.816496580928], [-1 / 3, -0.471404520791, -0.816496580928]])
    assert np.allclose(centres, table, atol=1e-6) and len(corners) == 4


def test_glut_polyhedra_commands():
    import warnings

    from phong import gl
    from phong.errors import ResourceError

    gl.Context(32, 32)
    with warnings.catch_warnings():
        warnings.simplefilter("error")                  # the solids draw: no warning
        for name in ("Tetrahedron", "Octahedron", "Icosahedron", "Dodecahedron",
                     "RhombicDodecahedron"):
            getattr(gl, "glutSolid" + name)()
        gl.glutSolidSierpinskiSponge(2, (0.0, 0.0, 0.0), 1.0)
        gl.glutSolidSierpinskiSponge(2, np.zeros(4), 1.0)       # reads the first three
        gl.glutSolidSierpinskiSponge(-3, (0.0, 0.0, 0.0), 1.0)  # nothing, as freeglut
        gl.glutSolidSierpinskiSponge(16, (0.0, 0.0, 0.0), 1.0)  # its count wraps to 0
        gl.glutSolidSierpinskiSponge(2**31 - 1, (0.0, 0.0, 0.0), 1.0)
        gl.glutSolidSierpinskiSponge(2, (float("nan"), 0.0, 1e300), 1e300)
    assert gl.glGetError() == gl.GL_NO_ERROR
    for bad in ((0.0, 0.0), None, "abc", [[0.0], ["x"]]):
        with pytest.raises(gl.GLArgumentError):
            gl.glutSolidSierpinskiSponge(1, bad, 1.0)
    with pytest.raises(gl.GLArgumentError):
        gl.glutSolidSierpinskiSponge(1.5, (0.0, 0.0, 0.0), 1.0)
    with pytest.raises(gl.GLArgumentError):
        gl.glutSolidSierpinskiSponge(1, (0.0, 0.0, 0.0), "big")
    with pytest.raises(ResourceError):                  # 12 * 4^15 vertices: refused
        gl.glutSolidSierpinskiSponge(15, (0.0, 0.0, 0.0), 1.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")                  # the wire solids draw lines
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glutWireTetrahedron()
        gl.glutWireSierpinskiSponge(1, (0.0, 0.0, 0.0), 1.0)
        rgb = gl.glReadPixels(0, 0, 32, 32, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
    assert np.frombuffer(bytes(rgb), np.uint8).any()
    with pytest.raises(ResourceError):
        gl.glutWireSierpinskiSponge(15, (0.0, 0.0, 0.0), 1.0)


# -- against Mesa's libGLU and freeglut through OSMesa ------------------------------------------

REFERENCE = r'''
import ctypes, ctypes.util, json, os, sys
os.environ["PYOPENGL_PLATFORM"] = "osmesa"
''' + osmesa_setup(256, "1 << 21") + r'''
glut, glut_why = None, "freeglut (libglut) not found"
if ctypes.util.find_library("glut"):
    glut = ctypes.CDLL(ctypes.util.find_library("glut"))
    # freeglut refuses to draw before glutInit, which wants an X display. Its state struct
    # starts {Position {-1, -1, 0}, Size {300, 300, 1}, DisplayMode, Initialised}: recognise
    # that layout, then mark it initialised (drawing needs no window since freeglut 3.2).
    try:
        state = (ctypes.c_int32 * 8).in_dll(glut, "fgState")
        raw = (ctypes.c_uint8 * 32).from_address(ctypes.addressof(state))
        ok = list(state[:2]) == [-1, -1] and list(state[3:5]) == [300, 300] and raw[28] == 0
    except ValueError:
        ok = False
    if ok:
        raw[28] = 1
        d, i = ctypes.c_double, ctypes.c_int
        for fn, args in [("glutSolidSphere", [d, i, i]), ("glutSolidCube", [d]),
                         ("glutSolidTorus", [d, d, i, i]), ("glutSolidCone", [d, d, i, i]),
                         ("glutSolidCylinder", [d, d, i, i]), ("glutSolidTeapot", [d]),
                         ("glutSolidTetrahedron", []), ("glutSolidOctahedron", []),
                         ("glutSolidIcosahedron", []), ("glutSolidDodecahedron", []),
                         ("glutSolidRhombicDodecahedron", []),
                         ("glutSolidSierpinskiSponge", [i, ctypes.POINTER(d), d])]:
            getattr(glut, fn).argtypes = args
            getattr(glut, fn).restype = None
    else:
        glut, glut_why = None, "unrecognised freeglut state layout"

ENUM = {"smooth": GLU.GLU_SMOOTH, "flat": GLU.GLU_FLAT, "none": GLU.GLU_NONE,
        "outside": GLU.GLU_OUTSIDE, "inside": GLU.GLU_INSIDE}
GLU_FN = {"glu_sphere": GLU.gluSphere, "glu_cylinder": GLU.gluCylinder,
          "glu_disk": GLU.gluDisk, "glu_partial_disk": GLU.gluPartialDisk}


def layout(mode, n):
    k = np.arange(n)
    if mode in (GL.GL_TRIANGLE_STRIP, GL.GL_QUAD_STRIP):        # zig-zag band
        return np.stack([-7 + (k // 2) * 14.0 / ((n - 1) // 2), np.where(k % 2, 3.0, -3.0)], 1)
    a = 2 * np.pi * k / n
    if mode == GL.GL_TRIANGLE_FAN:                               # centre, then an arc
        a = 5.0 * (k - 1) / (n - 2)
    pts = 7 * np.stack([np.cos(a), np.sin(a)], 1)
    if mode == GL.GL_TRIANGLE_FAN:
        pts[0] = 0.0
    return pts


def draw(case):
    kind, args = case["kind"], case["args"]
    if kind in GLU_FN:
        q = GLU.gluNewQuadric()
        GLU.gluQuadricNormals(q, ENUM[case.get("normals", "smooth")])
        GLU.gluQuadricOrientation(q, ENUM[case.get("orientation", "outside")])
        GLU.gluQuadricTexture(q, GL.GL_TRUE if case.get("texture") else GL.GL_FALSE)
        GLU_FN[kind](q, *args)
        GLU.gluDeleteQuadric(q)
    elif kind == "glut_solid_sierpinski_sponge":                # offset: a double[3]
        glut.glutSolidSierpinskiSponge(args[0], (ctypes.c_double * 3)(*args[1]), args[2])
    elif kind.startswith("glut_"):
        getattr(glut, "glutSolid" + "".join(w.title() for w in kind.split("_")[2:]))(*args)
    else:                                                        # "begin": mode, n
        mode, n = args
        GL.glBegin(mode)
        for k, (x, y) in enumerate(layout(mode, n)):
            GL.glColor4f((k + 1) / 16.0, 0.0, 0.0, 1.0)
            GL.glVertex3f(x, y, k / 4.0)
        GL.glEnd()


def feedback(case, texgen):
    GL.glEnable(GL.GL_TEXTURE_2D)
    for c in (GL.GL_S, GL.GL_T, GL.GL_R):
        GL.glTexGeni(c, GL.GL_TEXTURE_GEN_MODE, texgen)
        GL.glEnable({GL.GL_S: GL.GL_TEXTURE_GEN_S, GL.GL_T: GL.GL_TEXTURE_GEN_T,
                     GL.GL_R: GL.GL_TEXTURE_GEN_R}[c])
    GL.glTexCoord4f(0, 0, 0, 1)
    GL.glNormal3f(*case.get("current_normal", (0.0, 0.0, 1.0)))
    R.glFeedbackBuffer(NBUF, GL.GL_4D_COLOR_TEXTURE, fb)
    R.glRenderMode(GL.GL_FEEDBACK)
    draw(case)
    k = R.glRenderMode(GL.GL_RENDER)
    assert k >= 0, "feedback buffer overflow"
    a = np.ctypeslib.as_array(fb)[:k].reshape(-1, 38)       # POLYGON_TOKEN, 3, 3 x 12 values
    assert np.all(a[:, 0] == GL.GL_POLYGON_TOKEN) and np.all(a[:, 1] == 3)
    return a[:, 2:].reshape(-1, 3, 12)[..., 8:11].copy()    # the (s, t, r) texture coordinates


def texcoords(case):
    """The (s, t) GLU gives each triangle vertex (no texgen), from feedback."""
    for c in (GL.GL_TEXTURE_GEN_S, GL.GL_TEXTURE_GEN_T, GL.GL_TEXTURE_GEN_R):
        GL.glDisable(c)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexCoord4f(0.25, 0.75, 0, 1)
    R.glFeedbackBuffer(NBUF, GL.GL_4D_COLOR_TEXTURE, fb)
    R.glRenderMode(GL.GL_FEEDBACK)
    draw(case)
    k = R.glRenderMode(GL.GL_RENDER)
    assert k >= 0, "feedback buffer overflow"
    a = np.ctypeslib.as_array(fb)[:k].reshape(-1, 38)
    return a[:, 2:].reshape(-1, 3, 12)[..., 8:10].copy()


def flat_render(case):
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glShadeModel(GL.GL_FLAT)
    GL.glClearColor(0, 0, 0, 0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    draw(case)
    GL.glFinish()
    GL.glShadeModel(GL.GL_SMOOTH)
    red = np.frombuffer(bytes(buf), np.uint8)[0::4]
    return np.unique(np.rint(red[red > 0] * 16.0 / 255.0).astype(int) - 1)


cases = json.load(open(sys.argv[1]))
out = {"glut_why": np.array("" if glut else glut_why)}
for n, case in enumerate(cases):
    if case["kind"].startswith("glut_") and glut is None:
        continue
    out[f"pos{n}"] = feedback(case, GL.GL_OBJECT_LINEAR)
    out[f"nrm{n}"] = feedback(case, 0x8511)                  # GL_NORMAL_MAP
    if case.get("texture"):
        out[f"tex{n}"] = texcoords(case)
    if case["kind"] == "begin":
        out[f"lit{n}"] = flat_render(case)
np.savez(sys.argv[2], **out)
'''

CN = [0.125, -0.25, 0.5]          # a current normal that GLU_FLAT caps inherit
CASES = {
    "glu_sphere": dict(kind="glu_sphere", args=[1.3, 16, 9]),
    "glu_sphere-flat": dict(kind="glu_sphere", args=[1.3, 16, 9], normals="flat",
                            current_normal=CN),
    "glu_sphere-flat-inside": dict(kind="glu_sphere", args=[1.3, 16, 9], normals="flat",
                                   orientation="inside", current_normal=CN),
    "glu_sphere-inside": dict(kind="glu_sphere", args=[1.3, 16, 9], orientation="inside"),
    "glu_sphere-none": dict(kind="glu_sphere", args=[1.3, 16, 9], normals="none",
                            current_normal=CN),
    # stacks > slices: quad.c reads stale memory for the -z apex normal (to ~1e-7 of -z)
    "glu_sphere-few-slices": dict(kind="glu_sphere", args=[0.7, 3, 7], exact=False),
    "glu_sphere-one-stack": dict(kind="glu_sphere", args=[0.7, 7, 1], normals="flat"),
    "glu_sphere-clamped": dict(kind="glu_sphere", args=[2.0, 260, 3]),
    "glu_sphere-invalid": dict(kind="glu_sphere", args=[1.0, 1, 5]),
    "glu_cylinder": dict(kind="glu_cylinder", args=[1.0, 0.4, 2.5, 11, 3]),
    "glu_cylinder-cone-flat": dict(kind="glu_cylinder", args=[1.0, 0.0, 2.5, 11, 3],
                                   normals="flat"),
    "glu_cylinder-inside": dict(kind="glu_cylinder", args=[0.3, 1.7, 3.0, 7, 4],
                                orientation="inside"),
    "glu_cylinder-flat-inside": dict(kind="glu_cylinder", args=[1.0, 1.0, 2.0, 7, 2],
                                     normals="flat", orientation="inside"),
    "glu_cylinder-none": dict(kind="glu_cylinder", args=[1.0, 1.0, 2.0, 7, 2], normals="none",
                              current_normal=CN),
    "glu_disk": dict(kind="glu_disk", args=[0.0, 2.0, 13, 3]),
    "glu_disk-annulus-inside": dict(kind="glu_disk", args=[0.5, 2.0, 13, 3],
                                    orientation="inside"),
    "glu_disk-flat-one-loop": dict(kind="glu_disk", args=[0.0, 1.5, 5, 1], normals="flat"),
    "glu_partial_disk": dict(kind="glu_partial_disk", args=[0.5, 2.0, 9, 3, 30.0, 135.0]),
    "glu_partial_disk-negative": dict(kind="glu_partial_disk",
                                      args=[0.0, 2.0, 9, 2, 30.0, -135.0], normals="none"),
    # gluQuadricTexture: quad.c's texture coordinates
    "glu_sphere-texture": dict(kind="glu_sphere", args=[1.3, 16, 9], texture=True),
    "glu_sphere-texture-inside": dict(kind="glu_sphere", args=[1.3, 16, 9], texture=True,
                                      orientation="inside"),
    "glu_cylinder-texture": dict(kind="glu_cylinder", args=[1.0, 0.4, 2.5, 11, 3],
                                 texture=True),
    "glu_cylinder-texture-inside": dict(kind="glu_cylinder", args=[0.3, 1.7, 3.0, 7, 4],
                                        texture=True, orientation="inside"),
    "glu_disk-texture": dict(kind="glu_disk", args=[0.0, 2.0, 13, 3], texture=True),
    "glu_disk-texture-inexact": dict(kind="glu_disk", args=[0.1, 1.1, 9, 3], texture=True),
    "glu_disk-texture-annulus-inside": dict(kind="glu_disk", args=[0.5, 2.0, 13, 3],
                                            texture=True, orientation="inside"),
    "glu_partial_disk-texture": dict(kind="glu_partial_disk",
                                     args=[0.0, 2.0, 9, 3, 30.0, -135.0], texture=True),
    "glut_solid_sphere": dict(kind="glut_solid_sphere", args=[1.3, 16, 9]),
    "glut_solid_sphere-two-stacks": dict(kind="glut_solid_sphere", args=[0.8, 5, 2]),
    "glut_solid_cube": dict(kind="glut_solid_cube", args=[1.0]),
    "glut_solid_cube-scaled": dict(kind="glut_solid_cube", args=[1.7]),
    "glut_solid_torus": dict(kind="glut_solid_torus", args=[0.3, 1.2, 9, 13]),
    "glut_solid_cone": dict(kind="glut_solid_cone", args=[1.0, 2.0, 11, 3]),
    "glut_solid_cylinder": dict(kind="glut_solid_cylinder", args=[1.0, 2.0, 11, 3]),
    "glut_solid_teapot": dict(kind="glut_solid_teapot", args=[1.0]),
    # freeglut keeps the teapot normals of its first call; a second size re-uses them
    "glut_solid_teapot-second-size": dict(kind="glut_solid_teapot", args=[2.5], exact=False),
    **{k: dict(kind=k, args=[]) for k in POLYHEDRA},
    "glut_solid_sierpinski_sponge": dict(kind="glut_solid_sierpinski_sponge",
                                         args=[0, [0.0, 0.0, 0.0], 1.0]),
    "glut_solid_sierpinski_sponge-offset": dict(kind="glut_solid_sierpinski_sponge",
                                                args=[1, [0.3, -1.1, 1 / 3], 1.7]),
    "glut_solid_sierpinski_sponge-4": dict(kind="glut_solid_sierpinski_sponge",
                                           args=[4, [-0.7, 0.1, 2.3], 2.9]),
    # the 4^16 tetrahedra wrap freeglut's 32-bit count to 0: nothing is drawn
    "glut_solid_sierpinski_sponge-16": dict(kind="glut_solid_sierpinski_sponge",
                                            args=[16, [0.0, 0.0, 0.0], 1.0]),
    "glut_solid_sierpinski_sponge-negative": dict(kind="glut_solid_sierpinski_sponge",
                                                  args=[-1, [0.0, 0.0, 0.0], 1.0]),
}
MODES = {"triangles": (TRI, 9), "triangle_strip": (STRIP, 9), "triangle_fan": (FAN, 9),
         "quads": (QUADS, 8), "quad_strip": (QSTRIP, 10), "polygon": (POLY, 9)}
for _name, (_mode, _n) in MODES.items():
    CASES["begin-" + _name] = dict(kind="begin", args=[_mode, _n])
ORDER = list(CASES)


@pytest.fixture(scope="module")
def mesa(tmp_path_factory):
    if importlib.util.find_spec("OpenGL") is None:
        pytest.skip("PyOpenGL is not installed")
    if not ctypes.util.find_library("OSMesa"):
        pytest.skip("Mesa's OSMesa library is not installed")
    if not ctypes.util.find_library("GLU"):
        pytest.skip("libGLU is not installed")
    tmp = tmp_path_factory.mktemp("mesa")
    script, cases, result = tmp / "reference.py", tmp / "cases.json", tmp / "reference.npz"
    script.write_text(REFERENCE)
    cases.write_text(json.dumps([CASES[k] for k in ORDER]))
    run = subprocess.run([sys.executable, str(script), str(cases), str(result)],
                         capture_output=True, text=True, timeout=120)
    if run.returncode == 3:
        pytest.skip("OSMesa " + run.stdout.strip())
    assert run.returncode == 0, run.stderr[-3000:]
    with np.load(result) as ref:
        return {k: ref[k] for k in ref.files}


def _ours(case):
    kw = {k: case[k] for k in ("normals", "orientation", "current_normal", "texture")
          if k in case}
    return SHAPES[case["kind"]](*case["args"], **kw)


@pytest.mark.parametrize("name", [k for k in ORDER if not k.startswith("begin")])
def test_matches_mesa_and_freeglut(mesa, name):
    case, n = CASES[name], ORDER.index(name)
    if f"pos{n}" not in mesa:
        pytest.skip(str(mesa["glut_why"]))
    ref_pos, ref_nrm = mesa[f"pos{n}"], mesa[f"nrm{n}"]
    pos, nrm = triangles(_ours(case), case.get("current_normal", (0.0, 0.0, 1.0)))
    assert pos.shape == ref_pos.shape, "different triangle count"
    if not len(pos):
        return
    dpos = np.abs(pos - ref_pos).max()
    dnrm = np.abs(nrm - ref_nrm).max()
    assert dpos <= 1e-5 and dnrm <= 1e-5, (dpos, dnrm)
    if case.get("exact", True):
        # the float32 arithmetic is mirrored: the same bits as the C libraries
        assert dpos == 0.0 and dnrm == 0.0, (dpos, dnrm)


@pytest.mark.parametrize("name", [k for k in ORDER if CASES[k].get("texture")])
def test_quadric_texture_coordinates_match_libglu(mesa, name):
    """gluQuadricTexture's (s, t) per triangle vertex, as libGLU gives them (feedback)."""
    case, n = CASES[name], ORDER.index(name)
    ref = mesa[f"tex{n}"]
    st = [p.texcoords[S.triangulate(p.mode, len(p))] for p in _ours(case)]
    ours = np.concatenate(st) if st else np.zeros((0, 3, 2))
    assert ours.shape == ref.shape, "different triangle count"
    assert np.abs(ours - ref).max() <= 1e-6


@pytest.mark.parametrize("name", list(MODES))
def test_triangulate_matches_mesa(mesa, name):
    case, n = CASES["begin-" + name], ORDER.index("begin-" + name)
    mode, count = case["args"]
    t = S.triangulate(mode, count)
    assert np.array_equal(np.rint(4 * mesa[f"pos{n}"][..., 2]).astype(int), t)   # z = index/4
    # flat shading: each triangle takes the colour of its last (provoking) vertex
    assert mesa[f"lit{n}"].tolist() == sorted(set(t[:, 2].tolist()))


def _shapes_frame(gl, separate: bool):
    """A lit frame of GLU quadrics and GLUT solids, smooth then flat, each shape twice (the
    second draw comes from the cache); `separate`: each draw call submitted alone, as GL
    receives them from the C libraries (the reference)."""
    from phong.gl import shapes

    ctx = gl.Context(96, 96)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-3, 3, -3, 3, -10, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    q = gl.gluNewQuadric()
    real_draw = shapes._submit_groups

    def one_by_one(c, groups):
        for g in groups:
            for mode, first, n in g.calls:
                part = slice(first, first + n)
                normals = (g.normals[part] if g.normals is not None
                           else np.array([c.current_normal]))
                c.submit(int(mode), g.positions[part], normals, np.array([c.current_color]),
                         texcoords=None if g.texcoords is None else g.texcoords[part])
                if g.normals is not None:
                    c.current_normal = tuple(float(x) for x in g.normals[first + n - 1])

    shapes._submit_groups = one_by_one if separate else real_draw
    try:
        for model in (gl.GL_SMOOTH, gl.GL_FLAT):
            gl.glShadeModel(model)
            for k in range(2):
                gl.glPushMatrix()
                gl.glTranslatef(-1.5 + 3 * k, 1.5 if model == gl.GL_SMOOTH else -1.5, 0.0)
                gl.glRotatef(30.0, 1.0, 1.0, 0.0)
                gl.gluSphere(q, 0.6, 12, 8)
                gl.gluCylinder(q, 0.4, 0.2, 0.8, 10, 3)
                gl.gluQuadricNormals(q, gl.GLU_NONE)
                gl.glNormal3f(0.0, 0.6, 0.8)
                gl.gluPartialDisk(q, 0.2, 0.7, 9, 3, 10.0, 200.0)
                gl.gluQuadricNormals(q, gl.GLU_SMOOTH)
                gl.glutSolidTorus(0.15, 0.5, 8, 12)
                gl.glutSolidCube(0.5)
                gl.glutSolidTeapot(0.4)
                gl.glPopMatrix()
        gl.glFinish()
        return ctx.image().rgb.copy(), tuple(ctx.current_normal)
    finally:
        shapes._submit_groups = real_draw


def test_shapes_drawn_together_and_cached_equal_their_calls_one_by_one():
    """A shape's draw calls go to GL as one submission of the triangles GL makes of each
    (built once per distinct arguments): the pixels and the current normal left behind are
    those of submitting every glBegin/glEnd block alone."""
    from phong import gl

    merged, n1 = _shapes_frame(gl, separate=False)
    alone, n2 = _shapes_frame(gl, separate=True)
    assert (merged > 0).any()
    np.testing.assert_array_equal(merged, alone)
    assert n1 == n2


def test_the_shape_cache_keys_on_every_argument_and_stays_in_budget():
    from phong.gl import shapes

    cache = shapes._ShapeCache()
    calls = glu_sphere(1.0, 8, 4, "smooth", "outside")
    groups = shapes._groups(calls)
    cache.BUDGET = 8 * sum(g.nbytes for g in groups)
    key = (glu_sphere, (1.0, 8, 4, "smooth", "outside"), ())
    cache.put(key, groups)
    assert cache.get(key) is groups
    assert cache.get((glu_sphere, (1.0, 8, 5, "smooth", "outside"), ())) is None
    assert cache.get((glu_sphere, ([1.0], 8), ())) is None  # unhashable: a miss, no error
    for r in range(200):  # many distinct shapes: the oldest go, the total stays bounded
        cache.put((glu_sphere, (float(r),), ()), groups)
    assert cache._bytes <= cache.BUDGET and cache.get(key) is None
    big = shapes._groups(glu_sphere(1.0, 64, 32, "smooth", "outside"))
    cache.put(("big",), big)  # over a quarter of the budget: drawn, not kept
    assert cache.get(("big",)) is None
