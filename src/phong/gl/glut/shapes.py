"""The freeglut solids as GL primitive streams: ports of glutSolidSphere, glutSolidCone,
glutSolidCylinder, glutSolidTorus, glutSolidCube and glutSolidTeapot from freeglut 3.4
(``src/fg_geometry.c``, ``src/fg_teapot.c``; teapot data from ``src/fg_teapot_data.h``, in
:mod:`phong.gl.glut._teapot_data`), vertex for vertex, in freeglut's ``GLfloat`` arithmetic.

freeglut 3.x draws its solids from vertex arrays: one ``glDrawElements(GL_TRIANGLE_STRIP)`` per
stack / ring for the sphere, cone, cylinder and torus, and a single ``GL_TRIANGLES`` draw for the
cube and the teapot (a 32-patch Bezier tessellation evaluated by freeglut's own code, 8 x 8
samples per patch). Each draw call becomes one :class:`~phong.gl.shapes.DrawCall` with the
index lists expanded.
"""

from __future__ import annotations

import math

import numpy as np

from phong.gl.glut._teapot_data import _TEAPOT_PATCHES, _TEAPOT_POINTS
from phong.gl.shapes import _F, _PI, GL_TRIANGLE_STRIP, GL_TRIANGLES, DrawCall, _prim, _xyz

__all__ = [
    "glut_solid_sphere", "glut_solid_cube", "glut_solid_torus", "glut_solid_cone",
    "glut_solid_cylinder", "glut_solid_teapot",
]


# --------------------------------------------------------------------------------------------
# freeglut 3.4 solids (src/fg_geometry.c, fghDrawGeometrySolid11: client vertex arrays)
# --------------------------------------------------------------------------------------------

def _circle_table(n: int, half: bool) -> tuple[np.ndarray, np.ndarray]:
    """``fghCircleTable``: |n| + 1 float32 sines/cosines; a negative n runs clockwise."""
    size = abs(n)
    angle = _F((1 if half else 2) * _F(_PI)) / _F(1 if n == 0 else n)
    sint = np.zeros(size + 1, dtype=_F)
    cost = np.zeros(size + 1, dtype=_F)
    cost[0] = 1.0
    for i in range(1, size):
        a = float(angle * _F(i))              # GLfloat angle * int, in float
        sint[i] = math.sin(a)
        cost[i] = math.cos(a)
    if half:
        sint[size], cost[size] = 0.0, -1.0
    else:
        sint[size], cost[size] = sint[0], cost[0]
    return sint, cost


def _strips(verts, norms, idx, nparts: int) -> list[DrawCall]:
    """``fghDrawGeometrySolid`` with an index array: one GL_TRIANGLE_STRIP per part (or one
    GL_TRIANGLES draw when there is a single part)."""
    idx = np.asarray(idx, dtype=np.intp).reshape(nparts, -1)
    mode = GL_TRIANGLE_STRIP if nparts > 1 else GL_TRIANGLES
    return [_prim(mode, verts[k], norms[k]) for k in idx]


def glut_solid_sphere(radius, slices, stacks) -> list[DrawCall]:
    """``glutSolidSphere``: ``stacks`` ``GL_TRIANGLE_STRIP`` s from +z to -z, each of
    ``2 (slices + 1)`` vertices, going clockwise seen from +z (freeglut's tables use -slices).
    Port of ``fghGenerateSphere`` / ``fghSphere``."""
    slices, stacks = int(slices), int(stacks)
    if slices == 0 or stacks < 2:
        return []
    r = _F(radius)
    sint1, cost1 = _circle_table(-slices, False)
    sint2, cost2 = _circle_table(stacks, True)
    nvert = slices * (stacks - 1) + 2
    x = cost1[None, :slices] * sint2[1:stacks, None]
    y = sint1[None, :slices] * sint2[1:stacks, None]
    z = np.broadcast_to(cost2[1:stacks, None], x.shape)
    ring_n = _xyz(x, y, z).reshape(-1, 3)
    verts = np.concatenate([_xyz(0, 0, r), ring_n * r, _xyz(0, 0, -r)])
    norms = np.concatenate([_xyz(0, 0, 1), ring_n, _xyz(0, 0, -1)])
    j = np.arange(slices)
    idx = [np.stack([np.append(j + 1, 1), np.zeros(slices + 1, int)], 1)]
    for i in range(stacks - 2):
        off = 1 + i * slices
        idx.append(np.stack([np.append(off + j + slices, off + slices), np.append(off + j, off)],
                            1))
    off = 1 + (stacks - 2) * slices
    idx.append(np.stack([np.full(slices + 1, nvert - 1), np.append(off + j, off)], 1))
    return _strips(verts, norms, np.concatenate([a.reshape(-1) for a in idx]), stacks)


def cone_arrays(base, height, slices: int, stacks: int) -> tuple[np.ndarray, np.ndarray]:
    """``fghGenerateCone``'s vertex and normal arrays, shared by the solid and the wire cone:
    the base centre, the base ring (normal -z), then ``stacks + 1`` side rings from z = 0 to
    the apex (the side normals)."""
    base, height = _F(base), _F(height)
    zstep = height / _F(stacks)
    rstep = base / _F(stacks)
    hyp = np.float64(math.sqrt(float(height * height + base * base)))   # in double
    with np.errstate(all="ignore"):  # x / 0 as C computes it: inf or nan
        cosn = _F(np.float64(height) / hyp)
        sinn = _F(np.float64(base) / hyp)
    sint, cost = _circle_table(-slices, False)
    sint, cost = sint[:slices], cost[:slices]
    z, r = _F(0.0), base
    verts = [_xyz(0, 0, z), _xyz(cost * r, sint * r, z)]
    norms = [_xyz(0, 0, -1), np.tile(_xyz(0, 0, -1), (slices, 1))]
    side_n = _xyz(cost * cosn, sint * cosn, sinn)
    for _ in range(stacks + 1):
        verts.append(_xyz(cost * r, sint * r, z))
        norms.append(side_n)
        z = _F(z + zstep)
        r = _F(r - rstep)
    return np.concatenate(verts), np.concatenate(norms)


def glut_solid_cone(base, height, slices, stacks) -> list[DrawCall]:
    """``glutSolidCone``: the base disk (z = 0, normal -z) as one ``GL_TRIANGLE_STRIP`` around
    the centre, then ``stacks`` side strips up to the apex at z = ``height`` (the apex ring is
    ``slices`` coincident vertices with the side normals). Port of ``fghGenerateCone`` /
    ``fghCone``."""
    slices, stacks = int(slices), int(stacks)
    if slices == 0 or stacks < 1:
        return []
    verts, norms = cone_arrays(base, height, slices, stacks)
    idx = _base_and_side_strips(slices, stacks)
    return _strips(verts, norms, np.concatenate([a.reshape(-1) for a in idx]), stacks + 1)


def _base_and_side_strips(slices: int, stacks: int) -> list[np.ndarray]:
    """Index pairs of the base fan (as a strip around vertex 0) and the ``stacks`` side
    strips, as freeglut's ``fghCone`` and ``fghCylinder`` both lay them out."""
    j = np.arange(slices)
    idx = [np.stack([np.zeros(slices + 1, int), np.append(j + 1, 1)], 1)]
    for i in range(stacks):
        off = 1 + (i + 1) * slices
        idx.append(np.stack([np.append(off + j, off), np.append(off + j + slices, off + slices)],
                            1))
    return idx


def cylinder_arrays(radius, height, slices: int, stacks: int
                    ) -> tuple[np.ndarray, np.ndarray]:
    """``fghGenerateCylinder``'s vertex and normal arrays, shared by the solid and the wire
    cylinder: the z = 0 centre and ring (normal -z), ``stacks + 1`` side rings (radial
    normals), the top ring (normal +z) and the top centre."""
    radf, height = _F(radius), _F(height)
    zstep = height / _F(stacks)
    sint, cost = _circle_table(-slices, False)
    sint, cost = sint[:slices], cost[:slices]
    z = _F(0.0)
    verts = [_xyz(0, 0, 0), _xyz(cost * radf, sint * radf, z)]
    norms = [_xyz(0, 0, -1), np.tile(_xyz(0, 0, -1), (slices, 1))]
    side_n = _xyz(cost, sint, 0)
    for _ in range(stacks + 1):
        verts.append(_xyz(cost * radf, sint * radf, z))
        norms.append(side_n)
        z = _F(z + zstep)
    z = _F(z - zstep)
    verts += [_xyz(cost * radf, sint * radf, z), _xyz(0, 0, height)]
    norms += [np.tile(_xyz(0, 0, 1), (slices, 1)), _xyz(0, 0, 1)]
    return np.concatenate(verts), np.concatenate(norms)


def glut_solid_cylinder(radius, height, slices, stacks) -> list[DrawCall]:
    """``glutSolidCylinder`` (freeglut extension): the z = 0 cap, ``stacks`` side strips and the
    z = ``height`` cap, each one ``GL_TRIANGLE_STRIP``. Port of ``fghGenerateCylinder`` /
    ``fghCylinder``."""
    slices, stacks = int(slices), int(stacks)
    if slices == 0 or stacks < 1:
        return []
    verts, norms = cylinder_arrays(radius, height, slices, stacks)
    nvert = slices * (stacks + 3) + 2
    j = np.arange(slices)
    idx = _base_and_side_strips(slices, stacks)
    off = 1 + (stacks + 2) * slices
    idx.append(np.stack([np.append(off + j, off), np.full(slices + 1, nvert - 1)], 1))
    return _strips(verts, norms, np.concatenate([a.reshape(-1) for a in idx]), stacks + 2)


def glut_solid_torus(inner_radius, outer_radius, sides, rings) -> list[DrawCall]:
    """``glutSolidTorus(inner, outer, sides, rings)`` around the z axis: ``sides`` strips, each
    going once round the ring between two neighbouring tube angles. Port of
    ``fghGenerateTorus`` / ``fghTorus``."""
    sides, rings = int(sides), int(rings)
    if sides < 2 or rings < 2:
        return []
    irad, orad = _F(inner_radius), _F(outer_radius)
    spsi, cpsi = _circle_table(rings, False)
    sphi, cphi = _circle_table(-sides, False)
    spsi, cpsi = spsi[:rings, None], cpsi[:rings, None]
    sphi, cphi = sphi[None, :sides], cphi[None, :sides]
    ring = orad + cphi * irad
    verts = _xyz(cpsi * ring, spsi * ring, sphi * irad).reshape(-1, 3)
    norms = _xyz(cpsi * cphi, spsi * cphi, np.broadcast_to(sphi, (rings, sides)))
    norms = norms.reshape(-1, 3)
    idx = []
    jr = np.arange(rings)
    for i in range(sides):
        ioff = -i if i == sides - 1 else 1
        off = np.append(jr * sides + i, i)
        idx.append(np.stack([off, off + ioff], 1).reshape(-1))
    return _strips(verts, norms, np.concatenate(idx), sides)


_CUBE_V = ((.5, .5, .5), (-.5, .5, .5), (-.5, -.5, .5), (.5, -.5, .5),
           (.5, -.5, -.5), (.5, .5, -.5), (-.5, .5, -.5), (-.5, -.5, -.5))
_CUBE_N = ((0, 0, 1), (1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0), (0, 0, -1))
_CUBE_VI = ((0, 1, 2, 3), (0, 3, 4, 5), (0, 5, 6, 1), (1, 6, 7, 2), (7, 4, 3, 2), (4, 7, 6, 5))


def glut_solid_cube(size) -> list[DrawCall]:
    """``glutSolidCube(size)``: one ``GL_TRIANGLES`` draw of 12 triangles (each quad face split
    as 0-1-2, 0-2-3), faces +z, +x, +y, -x, -y, -z. Port of the cube tables in fg_geometry.c
    (``fghGenerateGeometryWithIndexArray``, ``fghCube``)."""
    size = _F(size)
    quads = np.asarray(_CUBE_V, dtype=_F)[np.asarray(_CUBE_VI)]        # (6, 4, 3)
    if size != 1.0:
        quads = size * quads
    norms = np.repeat(np.asarray(_CUBE_N, dtype=_F), 4, axis=0)
    idx = (np.arange(6)[:, None] * 4 + np.array([0, 1, 2, 0, 2, 3])).reshape(-1)
    return [_prim(GL_TRIANGLES, quads.reshape(-1, 3)[idx], norms[idx])]


# --------------------------------------------------------------------------------------------
# freeglut teapot (src/fg_teapot.c, data from src/fg_teapot_data.h)
# --------------------------------------------------------------------------------------------

_TEAPOT_SUBDIV = 8          # GLUT_SOLID_N_SUBDIV
_TEAPOT_ZOFFSET = 1.575     # glutSolidTeapot's zOffset (1.575f)


def _bernstein(n: int) -> tuple[np.ndarray, np.ndarray]:
    """``pregenBernstein``: cubic Bernstein weights and their derivatives at n samples."""
    b0 = np.zeros((n, 4), dtype=_F)
    b1 = np.zeros((n, 4), dtype=_F)
    for s in range(n):
        x = _F(s) / _F(n - 1.0)
        inv = _F(1.0) - x
        t = inv * inv
        b0[s, 0], b1[s, 0] = inv * t, _F(-3) * t
        b0[s, 1], b1[s, 1] = _F(3) * x * t, _F(3) * t - _F(6) * x * inv
        t = x * x
        b0[s, 2], b1[s, 2] = _F(3) * t * inv, _F(6) * x * inv - _F(3) * t
        b0[s, 3], b1[s, 3] = x * t, _F(3) * t
    return b0, b1


def _eval_patch(cp: np.ndarray, b0: np.ndarray, b1: np.ndarray):
    """``evalBezierWithNorm`` for one patch: (n*n, 3) vertices and unit normals, u-major."""
    n = len(b0)
    verts: np.ndarray = np.zeros((n, n, 3), dtype=_F)
    tan1: np.ndarray = np.zeros((n, n, 3), dtype=_F)
    tan2: np.ndarray = np.zeros((n, n, 3), dtype=_F)
    for i in range(4):
        v0 = np.zeros((n, 3), dtype=_F)        # indexed by v
        v1 = np.zeros((n, 3), dtype=_F)
        for j in range(4):
            v0 = v0 + b0[:, j, None] * cp[i, j][None, :]
            v1 = v1 + b1[:, j, None] * cp[i, j][None, :]
        verts = verts + b0[:, i, None, None] * v0[None]
        tan1 = tan1 + b0[:, i, None, None] * v1[None]
        tan2 = tan2 + b1[:, i, None, None] * v0[None]
    nx = tan1[..., 1] * tan2[..., 2] - tan1[..., 2] * tan2[..., 1]
    ny = tan1[..., 2] * tan2[..., 0] - tan1[..., 0] * tan2[..., 2]
    nz = tan1[..., 0] * tan2[..., 1] - tan1[..., 1] * tan2[..., 0]
    length = np.sqrt(nx * nx + ny * ny + nz * nz)          # float32 sqrt == (float)sqrt(double)
    with np.errstate(invalid="ignore", divide="ignore"):
        norms = np.stack([nx / length, ny / length, nz / length], axis=-1)
    return verts.reshape(-1, 3), norms.reshape(-1, 3)


def _rot_or_reflect(flag: int, vals: np.ndarray, n: int) -> np.ndarray:
    """``rotOrReflect``: 4 copies rotated about y by 0/90/180/270 degrees, or the patch and its
    mirror in z = 0 (rows reversed to keep the winding)."""
    x, y, z = vals[:, 0], vals[:, 1], vals[:, 2]
    if flag == 4:
        return np.concatenate([vals, _xyz(z, y, -x), _xyz(-x, y, -z), _xyz(-z, y, x)])
    if flag == 2:
        mirror = vals.reshape(n, n, 3)[::-1].reshape(-1, 3) * np.array([1, 1, -1], dtype=_F)
        return np.concatenate([vals, mirror])
    return vals


def glut_solid_teapot(size) -> list[DrawCall]:
    """``glutSolidTeapot(size)``: one ``GL_TRIANGLES`` draw of 32 Bezier patches x 7 x 7 quads x
    2 triangles (3136), evaluated the way freeglut 3 does it (``fghTeaset``, 8 x 8 samples per
    patch, y up, lid at +y, spout towards +x, centred on the origin; texture coordinates are not
    returned). Like GLUT's teapot always was, its triangles wind clockwise seen from the side
    the normals point to: with ``GL_CULL_FACE`` draw it under ``glFrontFace(GL_CW)``.

    freeglut caches the normals of its first call and only re-evaluates positions for a new
    size; normals are scale-invariant, so this stateless port differs from such a later call by
    float rounding (< 1e-5).
    """
    n = _TEAPOT_SUBDIV
    scale = _F(size)
    b0, b1 = _bernstein(n)
    pts = np.asarray(_TEAPOT_POINTS, dtype=_F)
    half = _F(2.0)
    zoff = _F(_TEAPOT_ZOFFSET)
    verts, norms = [], []
    for p, patch in enumerate(_TEAPOT_PATCHES):
        c = pts[np.asarray(patch)]
        # glRotated(270, 1, 0, 0), glScaled(scale / 2), glTranslated(0, 0, -zOffset), folded in
        cp = _xyz(c[:, 0] * scale / half, (c[:, 2] - zoff) * scale / half,
                  -c[:, 1] * scale / half).reshape(4, 4, 3)
        v, nn = _eval_patch(cp, b0, b1)
        if p in (3, 5):        # lid top and bottom centre: the first row's normals are broken
            nn[:n] = (0.0, 1.0 if p == 3 else -1.0, 0.0)
        flag = 4 if p < 6 else 2
        verts.append(_rot_or_reflect(flag, v, n))
        norms.append(_rot_or_reflect(flag, nn, n))
    all_verts, all_norms = np.concatenate(verts), np.concatenate(norms)
    npatch = len(all_verts) // (n * n)
    r, c = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    row1 = (r * n + c).reshape(-1)
    row2 = row1 + n
    quad = np.stack([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1], axis=1).reshape(-1)
    idx = (np.arange(npatch)[:, None] * n * n + quad[None, :]).reshape(-1)
    return [_prim(GL_TRIANGLES, all_verts[idx], all_norms[idx])]

