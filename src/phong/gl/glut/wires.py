"""The freeglut wire solids as GL primitive streams: ports of glutWireSphere, glutWireCone,
glutWireCylinder, glutWireTorus, glutWireCube, glutWireTeapot, glutWireTetrahedron,
glutWireOctahedron, glutWireIcosahedron, glutWireDodecahedron, glutWireRhombicDodecahedron and
glutWireSierpinskiSponge from freeglut 3.4 (``src/fg_geometry.c``: ``fghSphere``, ``fghCone``,
``fghCylinder``, ``fghTorus``, ``fghCube``, the polyhedra's ``fgh<Name>`` and
``fghSierpinskiSponge`` with ``useWireMode`` true, drawn by ``fghDrawGeometryWire`` /
``fghDrawGeometryWire11``; ``src/fg_teapot.c``: ``fghTeaset`` in wire mode), vertex for vertex,
in freeglut's ``GLfloat`` arithmetic.

freeglut builds the same vertex and normal arrays for a wire shape as for the solid one (the
``fghGenerate*`` functions, ported in :mod:`phong.gl.glut.shapes` and
:mod:`phong.gl.glut.polyhedra`; the teapot is sampled 10 x 10 per patch instead of 8 x 8) and
draws lines from them with client vertex arrays, a normal per vertex from the normal array:

* the sphere, cone, cylinder and torus: ``glDrawElements`` of ``GLushort`` indices, first one
  call per part of the first index list (the sphere's slices as ``GL_LINE_STRIP`` s from pole
  to pole, the cone's and cylinder's slices as one ``GL_LINES`` call, the torus's rings as
  ``GL_LINE_LOOP`` s), then one ``GL_LINE_LOOP`` per part of the second (the stacks, the
  torus's sides). Indices are ``GLushort``: past 65535 vertices they wrap, as in freeglut (which
  only warns);
* the cube, the polyhedra and the sponge: one ``glDrawArrays(GL_LINE_LOOP)`` per face over the
  face corners (each face's corners copied out with the face's normal);
* the teapot: 32 patches x 10 x 10 samples, drawn as ``GL_LINE_STRIP`` s of 10: first, patch
  by patch, the strips of constant v (along u), then, patch by patch, those of constant u.

Each draw call becomes one :class:`~phong.gl.shapes.DrawCall` with its indices expanded.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from phong.errors import InputError
from phong.gl.glut import polyhedra as _P
from phong.gl.glut import shapes as _S
from phong.gl.glut._teapot_data import _TEAPOT_PATCHES, _TEAPOT_POINTS
from phong.gl.shapes import _F, DrawCall, _xyz

__all__ = [
    "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP",
    "glut_wire_sphere", "glut_wire_cone", "glut_wire_cylinder", "glut_wire_torus",
    "glut_wire_cube", "glut_wire_teapot", "glut_wire_tetrahedron", "glut_wire_octahedron",
    "glut_wire_icosahedron", "glut_wire_dodecahedron", "glut_wire_rhombic_dodecahedron",
    "glut_wire_sierpinski_sponge",
]

GL_LINES = 0x0001
GL_LINE_LOOP = 0x0002
GL_LINE_STRIP = 0x0003

_USHORT = 0xFFFF            # freeglut's index arrays are GLushort: larger indices wrap
_TEAPOT_WIRE_SUBDIV = 10    # GLUT_WIRE_N_SUBDIV


def _calls(mode: int, verts: np.ndarray, norms: np.ndarray, parts: np.ndarray) -> list[DrawCall]:
    """One DrawCall of ``mode`` per row of ``parts`` (vertex indices into verts / norms), the
    rows' positions and normals as read-only float64 views of one array each."""
    parts = np.asarray(parts, dtype=np.intp)
    if parts.size == 0:
        return []
    p = np.asarray(verts, dtype=_F)[parts].astype(np.float64)
    n = np.asarray(norms, dtype=_F)[parts].astype(np.float64)
    p.flags.writeable = False
    n.flags.writeable = False
    return [DrawCall(int(mode), p[k], n[k]) for k in range(parts.shape[0])]


def _wire(verts, norms, mode: int, idx, idx2=None) -> list[DrawCall]:
    """``fghDrawGeometryWire11`` with index arrays: a ``glDrawElements(mode)`` per row of
    ``idx``, then a ``glDrawElements(GL_LINE_LOOP)`` per row of ``idx2``; the indices are
    truncated to GLushort as freeglut stores them."""
    out = _calls(mode, verts, norms, np.asarray(idx, dtype=np.int64) & _USHORT)
    if idx2 is not None:
        out += _calls(GL_LINE_LOOP, verts, norms, np.asarray(idx2, dtype=np.int64) & _USHORT)
    return out


def _face_loops(verts, norms, per_face: int) -> list[DrawCall]:
    """``fghDrawGeometryWire11`` without indices: ``glDrawArrays(GL_LINE_LOOP, i * per_face,
    per_face)`` for each face i of the face-corner arrays."""
    count = len(verts) // per_face
    return _calls(GL_LINE_LOOP, verts, norms, np.arange(count * per_face).reshape(-1, per_face))


def _fatal(call: str, slices: int) -> InputError:
    return InputError(f"{call}: slices is {slices}; freeglut sizes its arrays from it and stops "
                      "the program ('Failed to allocate memory')")


# --------------------------------------------------------------------------------------------
# the shapes with a circular cross-section (fghGenerateSphere/Cone/Cylinder/Torus)
# --------------------------------------------------------------------------------------------

def glut_wire_sphere(radius: float, slices: int, stacks: int) -> list[DrawCall]:
    """``glutWireSphere``: ``slices`` ``GL_LINE_STRIP`` s of ``stacks + 1`` vertices from the +z
    pole to the -z pole (the meridians, clockwise seen from +z), then the ``stacks - 1``
    parallels, +z to -z, as ``GL_LINE_LOOP`` s of ``slices`` vertices. Nothing for
    ``slices == 0`` or ``stacks < 2``. A negative ``slices`` makes freeglut's vertex count
    ``slices (stacks - 1) + 2`` negative or leaves its index arrays negative-sized: it ends the
    program (here an InputError), except where that count is 0, which draws nothing."""
    slices, stacks = int(slices), int(stacks)
    if slices == 0 or stacks < 2:
        return []
    nvert = slices * (stacks - 1) + 2
    if nvert == 0:
        return []
    if slices < 0:
        raise _fatal("glutWireSphere", slices)
    r = _F(radius)
    sint1, cost1 = _S._circle_table(-slices, False)
    sint2, cost2 = _S._circle_table(stacks, True)
    x = cost1[None, :slices] * sint2[1:stacks, None]
    y = sint1[None, :slices] * sint2[1:stacks, None]
    z = np.broadcast_to(cost2[1:stacks, None], x.shape)
    ring_n = _xyz(x, y, z).reshape(-1, 3)
    verts = np.concatenate([_xyz(0, 0, r), ring_n * r, _xyz(0, 0, -r)])
    norms = np.concatenate([_xyz(0, 0, 1), ring_n, _xyz(0, 0, -1)])
    # slice i: the top, the ring vertices 1 + i + j * slices, the bottom
    j = np.arange(stacks - 1)
    meridians = np.empty((slices, stacks + 1), dtype=np.int64)
    meridians[:, 0] = 0
    meridians[:, 1:-1] = 1 + np.arange(slices)[:, None] + j[None, :] * slices
    meridians[:, -1] = nvert - 1
    parallels = 1 + np.arange(slices * (stacks - 1)).reshape(stacks - 1, slices)
    return _wire(verts, norms, GL_LINE_STRIP, meridians, parallels)


def _slice_lines(slices: int, stacks: int) -> np.ndarray:
    """The cone's and cylinder's slice lines: (1, 2 slices) indices, for each slice the side
    vertex at z = 0 and the one ``stacks`` rings up."""
    offset = 1 + np.arange(slices)
    return np.stack([offset + slices, offset + (stacks + 1) * slices], axis=1).reshape(1, -1)


def _side_rings(slices: int, count: int) -> np.ndarray:
    """The first ``count`` side rings, (count, slices) indices (ring i at 1 + (i + 1) slices)."""
    return 1 + slices + np.arange(count * slices).reshape(count, slices)


def glut_wire_cone(base: float, height: float, slices: int, stacks: int) -> list[DrawCall]:
    """``glutWireCone``: one ``GL_LINES`` call of ``2 slices`` vertices (each slice from the base
    circle to the apex), then ``stacks`` ``GL_LINE_LOOP`` s of ``slices`` vertices, the circles
    at z = 0, height / stacks, ... below the apex; every vertex with its side normal. Nothing
    for ``slices == 0`` or ``stacks < 1``; a negative ``slices`` ends freeglut's program
    (InputError)."""
    slices, stacks = int(slices), int(stacks)
    if slices == 0 or stacks < 1:
        return []
    if slices < 0:
        raise _fatal("glutWireCone", slices)
    verts, norms = _S.cone_arrays(base, height, slices, stacks)
    return _wire(verts, norms, GL_LINES, _slice_lines(slices, stacks),
                 _side_rings(slices, stacks))


def glut_wire_cylinder(radius: float, height: float, slices: int,
                       stacks: int) -> list[DrawCall]:
    """``glutWireCylinder`` (freeglut extension): one ``GL_LINES`` call of ``2 slices`` vertices
    (each slice from z = 0 to z = height), then ``stacks + 1`` ``GL_LINE_LOOP`` s of ``slices``
    vertices, the circles from z = 0 up to z = height; all with the side (radial) normals. The
    caps are not drawn. Nothing for ``slices == 0`` or ``stacks < 1``; a negative ``slices``
    ends freeglut's program (InputError)."""
    slices, stacks = int(slices), int(stacks)
    if slices == 0 or stacks < 1:
        return []
    if slices < 0:
        raise _fatal("glutWireCylinder", slices)
    verts, norms = _S.cylinder_arrays(radius, height, slices, stacks)
    return _wire(verts, norms, GL_LINES, _slice_lines(slices, stacks),
                 _side_rings(slices, stacks + 1))


def glut_wire_torus(inner_radius: float, outer_radius: float, sides: int,
                    rings: int) -> list[DrawCall]:
    """``glutWireTorus(inner, outer, sides, rings)`` around the z axis: ``rings``
    ``GL_LINE_LOOP`` s of ``sides`` vertices (the tube's cross-sections, going once round the
    tube), then ``sides`` ``GL_LINE_LOOP`` s of ``rings`` vertices (going once round the z
    axis). Nothing for ``sides < 2`` or ``rings < 2``. Port of ``fghGenerateTorus`` /
    ``fghTorus``."""
    sides, rings = int(sides), int(rings)
    if sides < 2 or rings < 2:
        return []
    irad, orad = _F(inner_radius), _F(outer_radius)
    spsi, cpsi = _S._circle_table(rings, False)
    sphi, cphi = _S._circle_table(-sides, False)
    spsi, cpsi = spsi[:rings, None], cpsi[:rings, None]
    sphi, cphi = sphi[None, :sides], cphi[None, :sides]
    ring = orad + cphi * irad
    verts = _xyz(cpsi * ring, spsi * ring, sphi * irad).reshape(-1, 3)
    norms = _xyz(cpsi * cphi, spsi * cphi, np.broadcast_to(sphi, (rings, sides))).reshape(-1, 3)
    grid = np.arange(rings * sides).reshape(rings, sides)      # vertex j * sides + i
    return _wire(verts, norms, GL_LINE_LOOP, grid, grid.T)


# --------------------------------------------------------------------------------------------
# the cube and the polyhedra (face-corner arrays, one GL_LINE_LOOP per face)
# --------------------------------------------------------------------------------------------

def _corners(verts: np.ndarray, norms: np.ndarray, faces: np.ndarray):
    """``fghGenerateGeometry``: each face's corners, and the face's normal at each."""
    faces = np.asarray(faces)
    return verts[faces].reshape(-1, 3), np.repeat(norms, faces.shape[1], axis=0)


def _polyhedron(verts: np.ndarray, norms: np.ndarray, faces: np.ndarray) -> list[DrawCall]:
    """A polyhedron's wire: one GL_LINE_LOOP per face of its tables."""
    corners, normals = _corners(verts, norms, faces)
    return _face_loops(corners, normals, faces.shape[1])


def glut_wire_cube(size: float) -> list[DrawCall]:
    """``glutWireCube(size)``: 6 ``GL_LINE_LOOP`` s of 4 vertices, the faces +z, +x, +y, -x, -y,
    -z, each corner with its face's normal (so every edge is drawn twice, once per face)."""
    verts, norms = _corners(np.asarray(_S._CUBE_V, dtype=_F), np.asarray(_S._CUBE_N, dtype=_F),
                            np.asarray(_S._CUBE_VI))
    s = _F(size)
    if s != 1.0:
        with np.errstate(all="ignore"):
            verts = s * verts
    return _face_loops(verts, norms, 4)


def glut_wire_tetrahedron() -> list[DrawCall]:
    """``glutWireTetrahedron``: 4 ``GL_LINE_LOOP`` s of 3 vertices, in the solid's face order."""
    return _polyhedron(_P._TETRAHEDRON_V, _P._TETRAHEDRON_N, _P._TETRAHEDRON_VI)


def glut_wire_octahedron() -> list[DrawCall]:
    """``glutWireOctahedron``: 8 ``GL_LINE_LOOP`` s of 3 vertices."""
    return _polyhedron(_P._OCTAHEDRON_V, _P._OCTAHEDRON_N, _P._OCTAHEDRON_VI)


def glut_wire_icosahedron() -> list[DrawCall]:
    """``glutWireIcosahedron``: 20 ``GL_LINE_LOOP`` s of 3 vertices (freeglut's unnormalised
    face normals, 0.9575 long)."""
    return _polyhedron(_P._ICOSAHEDRON_V, _P._ICOSAHEDRON_N, _P._ICOSAHEDRON_VI)


def glut_wire_dodecahedron() -> list[DrawCall]:
    """``glutWireDodecahedron``: 12 ``GL_LINE_LOOP`` s of 5 vertices (radius sqrt(3))."""
    return _polyhedron(_P._DODECAHEDRON_V, _P._DODECAHEDRON_N, _P._DODECAHEDRON_VI)


def glut_wire_rhombic_dodecahedron() -> list[DrawCall]:
    """``glutWireRhombicDodecahedron``: 12 ``GL_LINE_LOOP`` s of 4 vertices."""
    return _polyhedron(_P._RHOMBIC_V, _P._RHOMBIC_N, _P._RHOMBIC_VI)


def glut_wire_sierpinski_sponge(num_levels: int, offset: Sequence[float],
                                scale: float) -> list[DrawCall]:
    """``glutWireSierpinskiSponge(num_levels, offset, scale)``: ``4 * 4^num_levels``
    ``GL_LINE_LOOP`` s of 3 vertices, the faces of the 4^num_levels tetrahedra of
    ``fghSierpinskiSpongeGenerate`` (the vertex array of
    :func:`~phong.gl.glut.polyhedra.glut_solid_sierpinski_sponge`), in the same order. Nothing
    for a negative ``num_levels`` or for 16 or more (freeglut's 32-bit count wraps to 0)."""
    solid = _P.glut_solid_sierpinski_sponge(num_levels, offset, scale)
    if not solid:
        return []
    return _face_loops(solid[0].positions, solid[0].normals, 3)


# --------------------------------------------------------------------------------------------
# the teapot (src/fg_teapot.c, fghTeaset in wire mode)
# --------------------------------------------------------------------------------------------

def glut_wire_teapot(size: float) -> list[DrawCall]:
    """``glutWireTeapot(size)``: 640 ``GL_LINE_STRIP`` s of 10 vertices over the 32 Bezier
    patches sampled 10 x 10 (y up, lid at +y, spout towards +x, as the solid teapot): first the
    32 x 10 strips along u (constant v), patch by patch, then the 32 x 10 along v.

    freeglut keeps the normals of its first wire teapot and only re-evaluates the positions for
    a later size; normals do not depend on the size, so this stateless port differs from such a
    later call by float rounding (< 1e-5)."""
    n = _TEAPOT_WIRE_SUBDIV
    scale = _F(size)
    b0, b1 = _S._bernstein(n)
    pts = np.asarray(_TEAPOT_POINTS, dtype=_F)
    half = _F(2.0)
    zoff = _F(_S._TEAPOT_ZOFFSET)
    verts, norms = [], []
    with np.errstate(all="ignore"):
        for p, patch in enumerate(_TEAPOT_PATCHES):
            c = pts[np.asarray(patch)]
            cp = _xyz(c[:, 0] * scale / half, (c[:, 2] - zoff) * scale / half,
                      -c[:, 1] * scale / half).reshape(4, 4, 3)
            v, nn = _S._eval_patch(cp, b0, b1)
            if p in (3, 5):        # lid top and bottom centre: the first row's normals
                nn[:n] = (0.0, 1.0 if p == 3 else -1.0, 0.0)
            flag = 4 if p < 6 else 2
            verts.append(_S._rot_or_reflect(flag, v, n))
            norms.append(_S._rot_or_reflect(flag, nn, n))
    all_verts, all_norms = np.concatenate(verts), np.concatenate(norms)
    npatch = len(all_verts) // (n * n)
    grid = np.arange(n * n).reshape(n, n)                   # r * n + c within a patch
    base = (np.arange(npatch) * n * n)[:, None, None]
    along_u = (base + grid.T[None]).reshape(-1, n)          # for c: for r: r * n + c
    along_v = (base + grid[None]).reshape(-1, n)            # for r: for c: r * n + c
    return _calls(GL_LINE_STRIP, all_verts, all_norms, np.concatenate([along_u, along_v]))
