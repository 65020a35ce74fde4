"""Primitive streams of the GLU quadrics and the freeglut solids, vertex for vertex.

The functions here return, as a list of :class:`Primitive`, exactly what Mesa's libGLU 9.0.2
(``src/libutil/quad.c``) and freeglut 3.4 (``src/fg_geometry.c``, ``src/fg_teapot.c``,
``src/fg_teapot_data.h``) send to OpenGL: the same primitive modes, in the same order, with the
same vertices and the normal that is current at each vertex. The C code is ported loop for
loop, and its arithmetic is mirrored where it is single precision: GLU keeps its sine/cosine
tables, radii and heights in ``GLfloat`` (``sin``/``cos`` themselves in double) and freeglut
builds everything in ``GLfloat``; ``np.float32`` reproduces those roundings operation by
operation, so positions and normals match the C libraries bit for bit (checked against Debian's
Mesa libGLU and freeglut 3.4.0 through an OSMesa context in ``tests/test_gl_shapes.py``).

GLU draws in immediate mode: ``glBegin(GL_QUAD_STRIP)`` stacks, ``GL_TRIANGLE_FAN`` caps and
``glNormal3f`` before vertices. Where it emits a vertex without setting a normal first (the
``GLU_FLAT`` caps and the first vertex of each flat strip, whose normal only the next faces'
provoking vertices carry) the vertex gets the normal then current in GL; pass that state as
``current_normal`` (GL's initial normal is (0, 0, 1)). ``normals="none"`` (``GLU_NONE``) sets no
normals at all, and the primitives carry ``normals=None``.

freeglut 3.x draws its solids from vertex arrays: one ``glDrawElements(GL_TRIANGLE_STRIP)`` per
stack / ring for the sphere, cone, cylinder and torus, and a single ``GL_TRIANGLES`` draw for the
cube and the teapot (a 32-patch Bezier tessellation evaluated by freeglut's own code, 8 x 8
samples per patch). Each draw call becomes one :class:`Primitive` with the index lists expanded.

``triangulate`` gives the triangles GL makes of each mode, in the vertex order Mesa uses (the
provoking vertex, whose normal/colour a flat-shaded triangle takes, last).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP",
    "GL_POLYGON", "Primitive", "triangulate", "glu_sphere", "glu_cylinder", "glu_disk",
    "glu_partial_disk", "glut_solid_sphere", "glut_solid_cube", "glut_solid_torus",
    "glut_solid_cone", "glut_solid_cylinder", "glut_solid_teapot",
]

GL_TRIANGLES = 0x0004
GL_TRIANGLE_STRIP = 0x0005
GL_TRIANGLE_FAN = 0x0006
GL_QUADS = 0x0007
GL_QUAD_STRIP = 0x0008
GL_POLYGON = 0x0009

_F = np.float32
_PI = 3.14159265358979323846          # quad.c's PI (== math.pi)
_GLU_CACHE_SIZE = 240                 # quad.c: slices (and sphere stacks) clamp to 239


@dataclass(frozen=True, eq=False)
class Primitive:
    """One ``glBegin``/``glEnd`` block or one draw call.

    ``positions`` and ``normals`` are (n, 3) float64 arrays (read-only) in emission order;
    ``normals[k]`` is the normal current when vertex k was emitted, or ``normals`` is None when
    the shape sets no normals (``GLU_NONE``). The values are the float32 values GL receives.
    """

    mode: int
    positions: np.ndarray
    normals: np.ndarray | None

    def __len__(self) -> int:
        return len(self.positions)


def triangulate(mode: int, n: int) -> np.ndarray:
    """(m, 3) vertex indices of the triangles GL draws for ``n`` vertices of ``mode``, each
    rotated so that its provoking vertex is last, as Mesa's feedback mode reports them (the
    split is `phong.gl.primitives.triangulate`'s for several quads)."""
    if mode not in (GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP,
                    GL_POLYGON):
        raise ValueError(f"not a polygon mode: {mode:#06x}")
    from phong.gl.primitives import triangulate as _triangulate

    faces, pv = _triangulate(mode, n, split_13=True)
    shift = np.argmax(faces == pv[:, None], axis=1)  # where the provoking vertex sits
    rows = np.arange(faces.shape[0])[:, None]
    cols = (np.arange(3)[None, :] + shift[:, None] + 1) % 3
    return faces[rows, cols].astype(np.intp)


def _prim(mode: int, positions, normals) -> Primitive:
    p = np.array(positions, dtype=np.float64).reshape(-1, 3)
    p.flags.writeable = False
    nn = None
    if normals is not None:
        nn = np.array(normals, dtype=np.float64).reshape(-1, 3)
        nn.flags.writeable = False
    return Primitive(int(mode), p, nn)


class _Immediate:
    """Records glBegin/glNormal3f/glVertex3f the way GL latches the current normal.

    ``emit`` takes float32 (n, 3) positions and (n, 3) normals in which a NaN row means "no
    glNormal before this vertex": it inherits the current normal.
    """

    def __init__(self, normals: bool, current_normal):
        self.use_normals = normals
        self.current = np.asarray(current_normal, dtype=_F).reshape(3)
        self.prims: list[Primitive] = []

    def emit(self, mode: int, pos, nrm=None) -> None:
        pos = np.asarray(pos, dtype=_F).reshape(-1, 3)
        if not self.use_normals:
            self.prims.append(_prim(mode, pos, None))
            return
        nrm = np.array(nrm, dtype=_F).reshape(-1, 3)
        table = np.concatenate([self.current[None], nrm])       # row 0: the current normal
        given = np.concatenate([[True], ~np.isnan(nrm[:, 0])])
        last = np.maximum.accumulate(np.where(given, np.arange(len(table)), 0))
        out = table[last[1:]]                                   # forward fill
        self.current = table[last[-1]].copy()
        self.prims.append(_prim(mode, pos, out))


def _normals_kind(normals) -> str:
    key = "none" if normals is None else str(normals).lower()
    key = {"glu_smooth": "smooth", "glu_flat": "flat", "glu_none": "none",      # GLU enums too
           "100000": "smooth", "100001": "flat", "100002": "none"}.get(key, key)
    if key not in ("smooth", "flat", "none"):
        raise ValueError(f"normals must be 'smooth', 'flat' or 'none', not {normals!r}")
    return key


def _outside(orientation) -> bool:
    key = str(orientation).lower()
    key = {"glu_outside": "outside", "glu_inside": "inside", "100020": "outside",
           "100021": "inside"}.get(key, key)
    if key not in ("outside", "inside"):
        raise ValueError(f"orientation must be 'outside' or 'inside', not {orientation!r}")
    return key == "outside"


def _sin32(angle) -> _F:
    """quad.c's ``SIN(angle)`` for a GLfloat angle, stored back into a GLfloat."""
    return _F(math.sin(float(angle)))


def _cos32(angle) -> _F:
    return _F(math.cos(float(angle)))


def _nan_rows(n: int) -> np.ndarray:
    return np.full((n, 3), np.nan, dtype=_F)


def _xyz(x, y, z) -> np.ndarray:
    """float32 (..., 3) rows from broadcast x, y, z; (1, 3) for scalars."""
    x, y, z = np.broadcast_arrays(np.asarray(x, _F), np.asarray(y, _F), np.asarray(z, _F))
    out = np.stack([x, y, z], axis=-1).astype(_F)
    return out.reshape(1, 3) if out.ndim == 1 else out


def _interleave(a, b) -> np.ndarray:
    """Rows a0, b0, a1, b1, ... (the vertex pairs of a quad strip)."""
    out = np.empty((2 * len(a), 3), dtype=_F)
    out[0::2] = a
    out[1::2] = b
    return out


# --------------------------------------------------------------------------------------------
# GLU quadrics (Mesa libGLU 9.0.2, src/libutil/quad.c; GLU_FILL, no texture coordinates)
# --------------------------------------------------------------------------------------------

def glu_sphere(radius, slices, stacks, normals="smooth", orientation="outside",
               current_normal=(0.0, 0.0, 1.0)) -> list[Primitive]:
    """``gluSphere(quad, radius, slices, stacks)``: two ``GL_TRIANGLE_FAN`` caps (+z first,
    then -z) and ``stacks - 2`` ``GL_QUAD_STRIP`` bands from +z down, each with ``slices + 1``
    vertex pairs starting at +y (GLU puts ``x = r sin(angle)``, ``y = r cos(angle)``).

    ``normals``: "smooth" (``GLU_SMOOTH``), "flat" (``GLU_FLAT``) or "none" (``GLU_NONE``);
    ``orientation``: "outside" or "inside". ``current_normal`` is GL's current normal before the
    call, which the flat caps' first vertices inherit. Invalid arguments (GLU_INVALID_VALUE)
    draw nothing. Port of ``gluSphere`` in quad.c, with its float32 sine/cosine tables.

    One quirk is kept deliberately: for the smooth -z apex, quad.c reads its slice cache at
    index ``stacks``; when ``stacks > slices`` that is stale memory in C, multiplied by
    sin(pi) ~ -8.7e-8. This port uses 0 there (the apex normal is (0, 0, -1) to 1e-7).
    """
    kind = _normals_kind(normals)
    outside = _outside(orientation)
    slices = min(int(slices), _GLU_CACHE_SIZE - 1)
    stacks = min(int(stacks), _GLU_CACHE_SIZE - 1)
    if slices < 2 or stacks < 1 or radius < 0.0:
        return []
    radius = float(radius)
    sign = 1.0 if outside else -1.0

    a1 = [_F(2 * _PI * i / slices) for i in range(slices)]
    s1a = np.array([_sin32(a) for a in a1] + [0.0], dtype=_F)
    c1a = np.array([_cos32(a) for a in a1] + [0.0], dtype=_F)
    s1a[slices], c1a[slices] = s1a[0], c1a[0]
    s2a, c2a = s1a, c1a                       # sinCache2a is a copy of sinCache1a
    ab = [_F(_PI * j / stacks) for j in range(stacks + 1)]
    s2b = np.array([_F(sign * math.sin(float(a))) for a in ab], dtype=_F)
    c2b = np.array([_F(sign * math.cos(float(a))) for a in ab], dtype=_F)
    s1b = np.array([_F(radius * math.sin(float(a))) for a in ab], dtype=_F)
    c1b = np.array([_F(radius * math.cos(float(a))) for a in ab], dtype=_F)
    s1b[0] = 0.0                              # "make sure it comes to a point"
    s1b[stacks] = 0.0
    a3 = [_F(2 * _PI * (i - 0.5) / slices) for i in range(slices)]
    s3a = np.array([_sin32(a) for a in a3] + [0.0], dtype=_F)
    c3a = np.array([_cos32(a) for a in a3] + [0.0], dtype=_F)
    s3a[slices], c3a[slices] = s3a[0], c3a[0]
    a3b = [_F(_PI * (j - 0.5) / stacks) for j in range(stacks + 1)]
    s3b = np.array([_F(sign * math.sin(float(a))) for a in a3b], dtype=_F)
    c3b = np.array([_F(sign * math.cos(float(a))) for a in a3b], dtype=_F)

    rec = _Immediate(kind != "none", current_normal)
    up = np.arange(slices + 1)
    down = up[::-1]
    r32 = _F(radius)

    def cap(apex_z, st2, zhigh, order, apex_normal, st3, ct3, flat_shift):
        pos = np.concatenate([_xyz(0.0, 0.0, apex_z), _xyz(st2 * s1a[order], st2 * c1a[order],
                                                            zhigh)])
        nrm = _nan_rows(len(pos))
        if kind == "smooth":
            nrm[0] = apex_normal
            nrm[1:] = _xyz(s2a[order] * st3, c2a[order] * st3, ct3)
        elif kind == "flat":
            if flat_shift:                    # normal i+1 before vertex i, none at i == slices
                keep = order != slices
                o = order[keep] + 1
                nrm[1:][keep] = _xyz(s3a[o] * st3, c3a[o] * st3, ct3)
            else:
                nrm[1:] = _xyz(s3a[order] * st3, c3a[order] * st3, ct3)
        rec.emit(GL_TRIANGLE_FAN, pos, nrm)

    # +z cap (the j == 0 band)
    if kind == "flat":
        st3, ct3, apex_n = s3b[1], c3b[1], None
    else:
        st3, ct3 = s2b[1], c2b[1]
        apex_n = _xyz(s2a[0] * s2b[0], c2a[0] * s2b[0], c2b[0])
    cap(r32, s1b[1], c1b[1], down if outside else up, apex_n, st3, ct3, outside)
    # -z cap (the j == stacks - 1 band)
    if kind == "flat":
        st3, ct3, apex_n = s3b[stacks], c3b[stacks], None
    else:
        st3, ct3 = s2b[stacks - 1], c2b[stacks - 1]
        sa, ca = (s2a[stacks], c2a[stacks]) if stacks <= slices else (_F(0.0), _F(0.0))
        apex_n = _xyz(sa * s2b[stacks], ca * s2b[stacks], c2b[stacks])
    cap(-r32, s1b[stacks - 1], c1b[stacks - 1], up if outside else down, apex_n, st3, ct3,
        not outside)

    for j in range(1, stacks - 1):
        high = _xyz(s1b[j + 1] * s1a, s1b[j + 1] * c1a, c1b[j + 1])
        low = _xyz(s1b[j] * s1a, s1b[j] * c1a, c1b[j])
        first, second = (high, low) if outside else (low, high)
        n_first = _nan_rows(slices + 1)
        n_second = _nan_rows(slices + 1)
        if kind == "smooth":
            j3, j4 = (j + 1, j) if outside else (j, j + 1)
            n_first = _xyz(s2a * s2b[j3], c2a * s2b[j3], c2b[j3])
            n_second = _xyz(s2a * s2b[j4], c2a * s2b[j4], c2b[j4])
        elif kind == "flat":
            n_second = _xyz(s3a * s3b[j + 1], c3a * s3b[j + 1], c3b[j + 1])
        rec.emit(GL_QUAD_STRIP, _interleave(first, second), _interleave(n_first, n_second))
    return rec.prims


def glu_cylinder(base, top, height, slices, stacks, normals="smooth", orientation="outside",
                 current_normal=(0.0, 0.0, 1.0)) -> list[Primitive]:
    """``gluCylinder(quad, base, top, height, slices, stacks)``: ``stacks`` ``GL_QUAD_STRIP``
    bands from z = 0 (radius ``base``) up to z = ``height`` (radius ``top``), each with
    ``slices + 1`` vertex pairs from +y, no caps. Flat normals are the face normals of the
    half-slice angles, set before each vertex pair (so a quad's provoking vertex carries its
    face's normal). Port of ``gluCylinder`` in quad.c. ``current_normal`` is unused (every
    vertex gets a normal) and accepted for symmetry.

    Kept quirk: for ``GLU_INSIDE`` quad.c negates only the x and y of the normals; their z,
    ``(base - top) / length``, keeps its outside sign (so inside normals of a cone are not unit
    opposites of the outside ones in z).
    """
    kind = _normals_kind(normals)
    outside = _outside(orientation)
    slices = min(int(slices), _GLU_CACHE_SIZE - 1)
    stacks = int(stacks)
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        return []
    base, top, height = float(base), float(top), float(height)
    delta = _F(base - top)
    length = _F(math.sqrt(float(delta * delta) + height * height))
    if length == 0.0:
        return []
    znormal = delta / length
    xy = float(_F(height / float(length)))
    if not outside:
        xy = -xy
    ang = [_F(2 * _PI * i / slices) for i in range(slices)]
    sc = np.array([_sin32(a) for a in ang] + [0.0], dtype=_F)
    cc = np.array([_cos32(a) for a in ang] + [0.0], dtype=_F)
    sc[slices], cc[slices] = sc[0], cc[0]
    if kind == "flat":
        ang = [_F(2 * _PI * (i - 0.5) / slices) for i in range(slices)]
    sn = np.array([_F(xy * math.sin(float(a))) for a in ang] + [0.0], dtype=_F)
    cn = np.array([_F(xy * math.cos(float(a))) for a in ang] + [0.0], dtype=_F)
    sn[slices], cn[slices] = sn[0], cn[0]
    nrm = _xyz(sn, cn, znormal)

    rec = _Immediate(kind != "none", current_normal)
    fstacks = _F(stacks)
    for j in range(stacks):
        zlow = _F(j * height / stacks)
        zhigh = _F((j + 1) * height / stacks)
        rlow = _F(base - float(delta * (_F(j) / fstacks)))
        rhigh = _F(base - float(delta * (_F(j + 1) / fstacks)))
        low = _xyz(rlow * sc, rlow * cc, zlow)
        high = _xyz(rhigh * sc, rhigh * cc, zhigh)
        first, second = (low, high) if outside else (high, low)
        rec.emit(GL_QUAD_STRIP, _interleave(first, second), _interleave(nrm, nrm))
    return rec.prims


def glu_partial_disk(inner, outer, slices, loops, start, sweep, normals="smooth",
                     orientation="outside", current_normal=(0.0, 0.0, 1.0)) -> list[Primitive]:
    """``gluPartialDisk(quad, inner, outer, slices, loops, start, sweep)`` in the z = 0 plane:
    if ``inner == 0`` a ``GL_TRIANGLE_FAN`` around the centre for the innermost loop, then one
    ``GL_QUAD_STRIP`` per loop from the outer edge inwards. Angles are in degrees clockwise
    from +y (GLU's ``x = r sin``, ``y = r cos``). The normal (0, 0, +-1) is set once before the
    first vertex. Port of ``gluPartialDisk`` in quad.c.
    """
    kind = _normals_kind(normals)
    outside = _outside(orientation)
    slices = min(int(slices), _GLU_CACHE_SIZE - 1)
    loops = int(loops)
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        return []
    inner, outer, start, sweep = float(inner), float(outer), float(start), float(sweep)
    if sweep < -360.0:
        sweep = 360.0
    if sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start += sweep
        sweep = -sweep
    delta = _F(outer - inner)
    offset = float(_F(start / 180.0 * _PI))
    ang = [_F(offset + ((_PI * sweep) / 180.0) * i / slices) for i in range(slices + 1)]
    sc = np.array([_sin32(a) for a in ang], dtype=_F)
    cc = np.array([_cos32(a) for a in ang], dtype=_F)
    if sweep == 360.0:
        sc[slices], cc[slices] = sc[0], cc[0]

    rec = _Immediate(kind != "none", current_normal)
    first_normal = _xyz(0.0, 0.0, 1.0 if outside else -1.0)
    floops = _F(loops)

    def emit(mode, pos):
        nrm = _nan_rows(len(pos))
        if not rec.prims:
            nrm[0] = first_normal             # glNormal3f once, before everything
        rec.emit(mode, pos, nrm)

    if inner == 0.0:
        finish = loops - 1
        rlow = _F(outer - float(delta * (_F(loops - 1) / floops)))
        order = np.arange(slices, -1, -1) if outside else np.arange(slices + 1)
        emit(GL_TRIANGLE_FAN, np.concatenate([_xyz(0.0, 0.0, 0.0),
                                              _xyz(rlow * sc[order], rlow * cc[order], 0.0)]))
    else:
        finish = loops
    for j in range(finish):
        rlow = _F(outer - float(delta * (_F(j) / floops)))
        rhigh = _F(outer - float(delta * (_F(j + 1) / floops)))
        low = _xyz(rlow * sc, rlow * cc, 0.0)
        high = _xyz(rhigh * sc, rhigh * cc, 0.0)
        first, second = (low, high) if outside else (high, low)
        emit(GL_QUAD_STRIP, _interleave(first, second))
    return rec.prims


def glu_disk(inner, outer, slices, loops, normals="smooth", orientation="outside",
             current_normal=(0.0, 0.0, 1.0)) -> list[Primitive]:
    """``gluDisk(quad, inner, outer, slices, loops)``: ``gluPartialDisk`` over 0..360 degrees."""
    return glu_partial_disk(inner, outer, slices, loops, 0.0, 360.0, normals, orientation,
                            current_normal)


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


def _strips(verts, norms, idx, nparts: int) -> list[Primitive]:
    """``fghDrawGeometrySolid`` with an index array: one GL_TRIANGLE_STRIP per part (or one
    GL_TRIANGLES draw when there is a single part)."""
    idx = np.asarray(idx, dtype=np.intp).reshape(nparts, -1)
    mode = GL_TRIANGLE_STRIP if nparts > 1 else GL_TRIANGLES
    return [_prim(mode, verts[k], norms[k]) for k in idx]


def glut_solid_sphere(radius, slices, stacks) -> list[Primitive]:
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


def glut_solid_cone(base, height, slices, stacks) -> list[Primitive]:
    """``glutSolidCone``: the base disk (z = 0, normal -z) as one ``GL_TRIANGLE_STRIP`` around
    the centre, then ``stacks`` side strips up to the apex at z = ``height`` (the apex ring is
    ``slices`` coincident vertices with the side normals). Port of ``fghGenerateCone`` /
    ``fghCone``."""
    slices, stacks = int(slices), int(stacks)
    if slices == 0 or stacks < 1:
        return []
    base, height = _F(base), _F(height)
    zstep = height / _F(stacks)
    rstep = base / _F(stacks)
    hyp = math.sqrt(float(height * height + base * base))
    cosn = _F(float(height) / hyp)
    sinn = _F(float(base) / hyp)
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
    verts, norms = np.concatenate(verts), np.concatenate(norms)
    j = np.arange(slices)
    idx = [np.stack([np.zeros(slices + 1, int), np.append(j + 1, 1)], 1)]
    for i in range(stacks):
        off = 1 + (i + 1) * slices
        idx.append(np.stack([np.append(off + j, off), np.append(off + j + slices, off + slices)],
                            1))
    return _strips(verts, norms, np.concatenate([a.reshape(-1) for a in idx]), stacks + 1)


def glut_solid_cylinder(radius, height, slices, stacks) -> list[Primitive]:
    """``glutSolidCylinder`` (freeglut extension): the z = 0 cap, ``stacks`` side strips and the
    z = ``height`` cap, each one ``GL_TRIANGLE_STRIP``. Port of ``fghGenerateCylinder`` /
    ``fghCylinder``."""
    slices, stacks = int(slices), int(stacks)
    if slices == 0 or stacks < 1:
        return []
    radf, height = _F(radius), _F(height)
    zstep = height / _F(stacks)
    sint, cost = _circle_table(-slices, False)
    sint, cost = sint[:slices], cost[:slices]
    nvert = slices * (stacks + 3) + 2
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
    verts, norms = np.concatenate(verts), np.concatenate(norms)
    j = np.arange(slices)
    idx = [np.stack([np.zeros(slices + 1, int), np.append(j + 1, 1)], 1)]
    for i in range(stacks):
        off = 1 + (i + 1) * slices
        idx.append(np.stack([np.append(off + j, off), np.append(off + j + slices, off + slices)],
                            1))
    off = 1 + (stacks + 2) * slices
    idx.append(np.stack([np.append(off + j, off), np.full(slices + 1, nvert - 1)], 1))
    return _strips(verts, norms, np.concatenate([a.reshape(-1) for a in idx]), stacks + 2)


def glut_solid_torus(inner_radius, outer_radius, sides, rings) -> list[Primitive]:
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


def glut_solid_cube(size) -> list[Primitive]:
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
    verts = np.zeros((n, n, 3), dtype=_F)
    tan1 = np.zeros((n, n, 3), dtype=_F)
    tan2 = np.zeros((n, n, 3), dtype=_F)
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


def glut_solid_teapot(size) -> list[Primitive]:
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
    verts, norms = np.concatenate(verts), np.concatenate(norms)
    npatch = len(verts) // (n * n)
    r, c = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    row1 = (r * n + c).reshape(-1)
    row2 = row1 + n
    quad = np.stack([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1], axis=1).reshape(-1)
    idx = (np.arange(npatch)[:, None] * n * n + quad[None, :]).reshape(-1)
    return [_prim(GL_TRIANGLES, verts[idx], norms[idx])]


# Newell's teapot as freeglut stores it (fg_teapot_data.h): 10 input patches of 16 indices
# into 129 control points (z up); the first six are repeated in four quadrants, the handle and
# spout patches mirrored. Public-domain data.
# fmt: off
_TEAPOT_PATCHES = (
    (0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
    (12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27),
    (24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39),
    (40, 41, 42, 40, 43, 44, 45, 46, 47, 47, 47, 47, 48, 49, 50, 51),
    (48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63),
    (64, 64, 64, 64, 65, 66, 67, 68, 69, 70, 71, 72, 39, 38, 37, 36),
    (73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88),
    (85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100),
    (101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116),
    (113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128),
)
_TEAPOT_POINTS = (
    (1.4, 0.0, 2.4), (1.4, -0.784, 2.4), (0.784, -1.4, 2.4),
    (0.0, -1.4, 2.4), (1.3375, 0.0, 2.53125), (1.3375, -0.749, 2.53125),
    (0.749, -1.3375, 2.53125), (0.0, -1.3375, 2.53125), (1.4375, 0.0, 2.53125),
    (1.4375, -0.805, 2.53125), (0.805, -1.4375, 2.53125), (0.0, -1.4375, 2.53125),
    (1.5, 0.0, 2.4), (1.5, -0.84, 2.4), (0.84, -1.5, 2.4),
    (0.0, -1.5, 2.4), (1.75, 0.0, 1.875), (1.75, -0.98, 1.875),
    (0.98, -1.75, 1.875), (0.0, -1.75, 1.875), (2.0, 0.0, 1.35),
    (2.0, -1.12, 1.35), (1.12, -2.0, 1.35), (0.0, -2.0, 1.35),
    (2.0, 0.0, 0.9), (2.0, -1.12, 0.9), (1.12, -2.0, 0.9),
    (0.0, -2.0, 0.9), (2.0, 0.0, 0.45), (2.0, -1.12, 0.45),
    (1.12, -2.0, 0.45), (0.0, -2.0, 0.45), (1.5, 0.0, 0.225),
    (1.5, -0.84, 0.225), (0.84, -1.5, 0.225), (0.0, -1.5, 0.225),
    (1.5, 0.0, 0.15), (1.5, -0.84, 0.15), (0.84, -1.5, 0.15),
    (0.0, -1.5, 0.15), (0.0, 0.0, 3.15), (0.0, -0.002, 3.15),
    (0.002, 0.0, 3.15), (0.8, 0.0, 3.15), (0.8, -0.45, 3.15),
    (0.45, -0.8, 3.15), (0.0, -0.8, 3.15), (0.0, 0.0, 2.85),
    (0.2, 0.0, 2.7), (0.2, -0.112, 2.7), (0.112, -0.2, 2.7),
    (0.0, -0.2, 2.7), (0.4, 0.0, 2.55), (0.4, -0.224, 2.55),
    (0.224, -0.4, 2.55), (0.0, -0.4, 2.55), (1.3, 0.0, 2.55),
    (1.3, -0.728, 2.55), (0.728, -1.3, 2.55), (0.0, -1.3, 2.55),
    (1.3, 0.0, 2.4), (1.3, -0.728, 2.4), (0.728, -1.3, 2.4),
    (0.0, -1.3, 2.4), (0.0, 0.0, 0.0), (0.0, -1.425, 0.0),
    (0.798, -1.425, 0.0), (1.425, -0.798, 0.0), (1.425, 0.0, 0.0),
    (0.0, -1.5, 0.075), (0.84, -1.5, 0.075), (1.5, -0.84, 0.075),
    (1.5, 0.0, 0.075), (-1.6, 0.0, 2.025), (-1.6, -0.3, 2.025),
    (-1.5, -0.3, 2.25), (-1.5, 0.0, 2.25), (-2.3, 0.0, 2.025),
    (-2.3, -0.3, 2.025), (-2.5, -0.3, 2.25), (-2.5, 0.0, 2.25),
    (-2.7, 0.0, 2.025), (-2.7, -0.3, 2.025), (-3.0, -0.3, 2.25),
    (-3.0, 0.0, 2.25), (-2.7, 0.0, 1.8), (-2.7, -0.3, 1.8),
    (-3.0, -0.3, 1.8), (-3.0, 0.0, 1.8), (-2.7, 0.0, 1.575),
    (-2.7, -0.3, 1.575), (-3.0, -0.3, 1.35), (-3.0, 0.0, 1.35),
    (-2.5, 0.0, 1.125), (-2.5, -0.3, 1.125), (-2.65, -0.3, 0.9375),
    (-2.65, 0.0, 0.9375), (-2.0, 0.0, 0.9), (-2.0, -0.3, 0.9),
    (-1.9, -0.3, 0.6), (-1.9, 0.0, 0.6), (1.7, 0.0, 1.425),
    (1.7, -0.66, 1.425), (1.7, -0.66, 0.6), (1.7, 0.0, 0.6),
    (2.6, 0.0, 1.425), (2.6, -0.66, 1.425), (3.1, -0.66, 0.825),
    (3.1, 0.0, 0.825), (2.3, 0.0, 2.1), (2.3, -0.25, 2.1),
    (2.4, -0.25, 2.025), (2.4, 0.0, 2.025), (2.7, 0.0, 2.4),
    (2.7, -0.25, 2.4), (3.3, -0.25, 2.4), (3.3, 0.0, 2.4),
    (2.8, 0.0, 2.475), (2.8, -0.25, 2.475), (3.525, -0.25, 2.49375),
    (3.525, 0.0, 2.49375), (2.9, 0.0, 2.475), (2.9, -0.15, 2.475),
    (3.45, -0.15, 2.5125), (3.45, 0.0, 2.5125), (2.8, 0.0, 2.4),
    (2.8, -0.15, 2.4), (3.2, -0.15, 2.4), (3.2, 0.0, 2.4),
)
# fmt: on
