"""freeglut's polyhedra as GL primitive streams: ports of glutSolidTetrahedron,
glutSolidOctahedron, glutSolidIcosahedron, glutSolidDodecahedron,
glutSolidRhombicDodecahedron and glutSolidSierpinskiSponge from freeglut 3.4
(``src/fg_geometry.c``), with its tables copied as ``GLfloat`` literals.

freeglut 3 draws every polyhedron flat, from client vertex arrays: each face's corners are
copied out with the face's normal (``fghGenerateGeometryWithIndexArray``), so that no vertex
is shared between faces, then one draw call sends them all. Triangle faces (tetrahedron,
octahedron, icosahedron, sponge) go out as ``glDrawArrays(GL_TRIANGLES)``; quads and pentagons
(rhombic dodecahedron, dodecahedron) as one ``glDrawElements(GL_TRIANGLES)`` over the face
corners split as ``0-1-2, 0-2-3`` and ``0-1-2, 0-2-4, 4-2-3``. Each becomes one
:class:`~phong.gl.shapes.DrawCall` with the indices expanded. The faces wind counter-clockwise
seen from outside; each vertex carries its face's normal, so GL_FLAT and GL_SMOOTH light the
same normal and differ only where the lit colour varies over a face (a positional light, a
local viewer).

The normals are freeglut's table entries, outward and exact in direction but not all of unit
length: the icosahedron's are 0.9575 long (each is a cross product of two edges, left
unnormalised) and the rhombic dodecahedron's eight slanted faces' 0.7071 (x and y of
sqrt(1/8) with z of 1/2). Without GL_NORMALIZE those faces light darker, in Mesa as here.
"""

from __future__ import annotations

import numpy as np

from phong.gl.shapes import _F, GL_TRIANGLES, DrawCall, _prim

__all__ = [
    "glut_solid_tetrahedron", "glut_solid_octahedron", "glut_solid_icosahedron",
    "glut_solid_dodecahedron", "glut_solid_rhombic_dodecahedron",
    "glut_solid_sierpinski_sponge", "SPONGE_LEVELS_DRAWN", "sponge_vertex_count",
]


def _table(values) -> np.ndarray:
    return np.asarray(values, dtype=_F).reshape(-1, 3)


# -- the tables of fg_geometry.c (vertices, one normal per face, each face's corners) --------

_X, _Z = 0.61803398875, 1.61803398875       # (sqrt(5) -+ 1) / 2: a cube's corners plus these
_DODECAHEDRON_V = _table([
    0.0, _Z, _X, -1.0, 1.0, 1.0, -_X, 0.0, _Z, _X, 0.0, _Z, 1.0, 1.0, 1.0,
    0.0, _Z, -_X, 1.0, 1.0, -1.0, _X, 0.0, -_Z, -_X, 0.0, -_Z, -1.0, 1.0, -1.0,
    0.0, -_Z, _X, 1.0, -1.0, 1.0, -1.0, -1.0, 1.0, 0.0, -_Z, -_X, -1.0, -1.0, -1.0,
    1.0, -1.0, -1.0, _Z, -_X, 0.0, _Z, _X, 0.0, -_Z, _X, 0.0, -_Z, -_X, 0.0])
_A, _B = 0.525731112119, 0.850650808354
_DODECAHEDRON_N = _table([
    0.0, _A, _B, 0.0, _A, -_B, 0.0, -_A, _B, 0.0, -_A, -_B,
    _B, 0.0, _A, -_B, 0.0, _A, _B, 0.0, -_A, -_B, 0.0, -_A,
    _A, _B, 0.0, _A, -_B, 0.0, -_A, _B, 0.0, -_A, -_B, 0.0])
_DODECAHEDRON_VI = np.array([
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 3, 2, 12, 13, 14, 8, 7, 15,
    3, 11, 16, 17, 4, 2, 1, 18, 19, 12, 7, 6, 17, 16, 15, 8, 14, 19, 18, 9,
    17, 6, 5, 0, 4, 16, 11, 10, 13, 15, 18, 1, 0, 5, 9, 19, 14, 13, 10, 12]).reshape(12, 5)

_ICOSAHEDRON_V = _table([
    1.0, 0.0, 0.0,
    0.447213595500, 0.894427191000, 0.0,
    0.447213595500, 0.276393202252, 0.850650808354,
    0.447213595500, -0.723606797748, 0.525731112119,
    0.447213595500, -0.723606797748, -0.525731112119,
    0.447213595500, 0.276393202252, -0.850650808354,
    -0.447213595500, -0.894427191000, 0.0,
    -0.447213595500, -0.276393202252, 0.850650808354,
    -0.447213595500, 0.723606797748, 0.525731112119,
    -0.447213595500, 0.723606797748, -0.525731112119,
    -0.447213595500, -0.276393202252, -0.850650808354,
    -1.0, 0.0, 0.0])
# freeglut's normals: edge cross products, 0.9575 long, each printed with its own last digits
_ICOSAHEDRON_N = _table([
    0.760845213037948, 0.470228201835026, 0.341640786498800,
    0.760845213036861, -0.179611190632978, 0.552786404500000,
    0.760845213033849, -0.581234022404097, 0.0,
    0.760845213036861, -0.179611190632978, -0.552786404500000,
    0.760845213037948, 0.470228201835026, -0.341640786498800,
    0.179611190628666, 0.760845213037948, 0.552786404498399,
    0.179611190634277, -0.290617011204044, 0.894427191000000,
    0.179611190633958, -0.940456403667806, 0.0,
    0.179611190634278, -0.290617011204044, -0.894427191000000,
    0.179611190628666, 0.760845213037948, -0.552786404498399,
    -0.179611190633958, 0.940456403667806, 0.0,
    -0.179611190634277, 0.290617011204044, 0.894427191000000,
    -0.179611190628666, -0.760845213037948, 0.552786404498399,
    -0.179611190628666, -0.760845213037948, -0.552786404498399,
    -0.179611190634277, 0.290617011204044, -0.894427191000000,
    -0.760845213036861, 0.179611190632978, -0.552786404500000,
    -0.760845213033849, 0.581234022404097, 0.0,
    -0.760845213036861, 0.179611190632978, 0.552786404500000,
    -0.760845213037948, -0.470228201835026, 0.341640786498800,
    -0.760845213037948, -0.470228201835026, -0.341640786498800])
_ICOSAHEDRON_VI = np.array([
    0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 1, 1, 8, 2, 2, 7, 3, 3, 6, 4, 4, 10, 5, 5, 9, 1,
    1, 9, 8, 2, 8, 7, 3, 7, 6, 4, 6, 10, 5, 10, 9, 11, 9, 10, 11, 8, 9, 11, 7, 8, 11, 6, 7,
    11, 10, 6]).reshape(20, 3)

_OCTAHEDRON_V = _table([1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1])
_S = 0.577350269189                            # sqrt(1/3)
_OCTAHEDRON_N = _table([
    _S, _S, _S, _S, _S, -_S, _S, -_S, _S, _S, -_S, -_S,
    -_S, _S, _S, -_S, _S, -_S, -_S, -_S, _S, -_S, -_S, -_S])
_OCTAHEDRON_VI = np.array([0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5, 3, 2, 1, 3, 1, 5, 3, 4, 2,
                           3, 5, 4]).reshape(8, 3)

_R, _H = 0.707106781187, 0.353553390594        # sqrt(1/2), sqrt(1/8): (_H, _H, 0.5) is 0.7071 long
_RHOMBIC_V = _table([
    0.0, 0.0, 1.0, _R, 0.0, 0.5, 0.0, _R, 0.5, -_R, 0.0, 0.5, 0.0, -_R, 0.5,
    _R, _R, 0.0, -_R, _R, 0.0, -_R, -_R, 0.0, _R, -_R, 0.0,
    _R, 0.0, -0.5, 0.0, _R, -0.5, -_R, 0.0, -0.5, 0.0, -_R, -0.5, 0.0, 0.0, -1.0])
_RHOMBIC_N = _table([
    _H, _H, 0.5, -_H, _H, 0.5, -_H, -_H, 0.5, _H, -_H, 0.5,
    0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 0.0,
    _H, _H, -0.5, -_H, _H, -0.5, -_H, -_H, -0.5, _H, -_H, -0.5])
_RHOMBIC_VI = np.array([
    0, 1, 5, 2, 0, 2, 6, 3, 0, 3, 7, 4, 0, 4, 8, 1, 5, 10, 6, 2, 6, 11, 7, 3,
    7, 12, 8, 4, 8, 9, 5, 1, 5, 9, 13, 10, 6, 10, 13, 11, 7, 11, 13, 12, 8, 12, 13, 9]
).reshape(12, 4)

# r0 = (1, 0, 0), the others at x = -1/3: unit length, edges 2 sqrt(6) / 3; a face's normal
# is minus the vertex it leaves out
_TETRAHEDRON_V = _table([
    1.0, 0.0, 0.0,
    -0.333333333333, 0.942809041582, 0.0,
    -0.333333333333, -0.471404520791, 0.816496580928,
    -0.333333333333, -0.471404520791, -0.816496580928])
_TETRAHEDRON_N = _table([
    -1.0, 0.0, 0.0,
    0.333333333333, -0.942809041582, 0.0,
    0.333333333333, 0.471404520791, -0.816496580928,
    0.333333333333, 0.471404520791, 0.816496580928])
_TETRAHEDRON_VI = np.array([1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2]).reshape(4, 3)

# how freeglut splits a face of 3, 4 or 5 corners into triangles (vert4Decomp, vert5Decomp)
_SPLIT = {3: (0, 1, 2), 4: (0, 1, 2, 0, 2, 3), 5: (0, 1, 2, 0, 2, 4, 4, 2, 3)}


def _flat(verts: np.ndarray, norms: np.ndarray, faces: np.ndarray) -> list[DrawCall]:
    """``fghGenerateGeometryWithIndexArray`` and the draw: each face's corners with its normal,
    as one GL_TRIANGLES draw in face order."""
    nfaces, corners = faces.shape
    split = np.asarray(_SPLIT[corners])
    return [_prim(GL_TRIANGLES, verts[faces][:, split].reshape(-1, 3),
                  np.repeat(norms, len(split), axis=0))]


def glut_solid_tetrahedron() -> list[DrawCall]:
    """``glutSolidTetrahedron``: 4 triangles, vertices on the unit sphere, one at +x; the
    first face is the one opposite it (normal -x)."""
    return _flat(_TETRAHEDRON_V, _TETRAHEDRON_N, _TETRAHEDRON_VI)


def glut_solid_octahedron() -> list[DrawCall]:
    """``glutSolidOctahedron``: 8 triangles, vertices at +-1 on the axes; the faces +x+y+z,
    +x+y-z, +x-y+z, +x-y-z, then the four -x faces in the same order."""
    return _flat(_OCTAHEDRON_V, _OCTAHEDRON_N, _OCTAHEDRON_VI)


def glut_solid_icosahedron() -> list[DrawCall]:
    """``glutSolidIcosahedron``: 20 triangles, vertices on the unit sphere, at +x and -x the
    two poles; the five faces round +x first, the five round -x last."""
    return _flat(_ICOSAHEDRON_V, _ICOSAHEDRON_N, _ICOSAHEDRON_VI)


def glut_solid_dodecahedron() -> list[DrawCall]:
    """``glutSolidDodecahedron``: 12 pentagons (36 triangles), vertices on the sphere of
    radius sqrt(3) (a cube of side 2 and twelve more); each pentagon split 0-1-2, 0-2-4,
    4-2-3."""
    return _flat(_DODECAHEDRON_V, _DODECAHEDRON_N, _DODECAHEDRON_VI)


def glut_solid_rhombic_dodecahedron() -> list[DrawCall]:
    """``glutSolidRhombicDodecahedron``: 12 rhombi (24 triangles), between z = -1 and +1;
    each rhombus split 0-1-2, 0-2-3."""
    return _flat(_RHOMBIC_V, _RHOMBIC_N, _RHOMBIC_VI)


# freeglut counts the sponge's 4^levels tetrahedra in a 32-bit unsigned: from 16 levels on the
# count wraps to 0 and nothing is drawn
SPONGE_LEVELS_DRAWN = range(0, 16)


def sponge_vertex_count(num_levels: int) -> int:
    """The vertices glutSolidSierpinskiSponge(num_levels, ...) sends: 12 per tetrahedron."""
    return 12 * 4 ** num_levels if num_levels in SPONGE_LEVELS_DRAWN else 0


def glut_solid_sierpinski_sponge(num_levels: int, offset, scale) -> list[DrawCall]:
    """``glutSolidSierpinskiSponge(num_levels, offset, scale)``: 4^num_levels tetrahedra, one
    GL_TRIANGLES draw of 12 vertices each (the tetrahedron's faces and normals).

    Port of ``fghSierpinskiSpongeGenerate``: level 0 is the tetrahedron scaled by ``scale``
    about ``offset``; each further level halves the scale and recurses into four
    half-size copies, moved towards the tetrahedron's four vertices, depth first. The
    arithmetic is freeglut's: offsets in double, ``scale`` and the vertex table in float
    (``offset + (double)(scale * v)``), and the last step in float
    (``(float)offset + scale * v``). Nothing is drawn for a negative ``num_levels``, or
    for 16 or more (see `SPONGE_LEVELS_DRAWN`).

    offset : 3 numbers (doubles); scale : the GLfloat freeglut makes of its double
    """
    levels = int(num_levels)
    if levels not in SPONGE_LEVELS_DRAWN:
        return []
    s = _F(scale)
    offsets = np.asarray(offset, dtype=np.float64).reshape(1, 3)
    for _ in range(levels):
        s = _F(s / _F(2.0))
        # the children of each tetrahedron follow it, in vertex order (depth first)
        step = (s * _TETRAHEDRON_V).astype(np.float64)
        offsets = (offsets[:, None, :] + step[None, :, :]).reshape(-1, 3)
    corners = _TETRAHEDRON_V[_TETRAHEDRON_VI.reshape(-1)]                      # (12, 3)
    verts = offsets.astype(_F)[:, None, :] + s * corners[None, :, :]
    norms = np.broadcast_to(np.repeat(_TETRAHEDRON_N, 3, axis=0)[None], verts.shape)
    return [_prim(GL_TRIANGLES, verts.reshape(-1, 3), norms.reshape(-1, 3))]
