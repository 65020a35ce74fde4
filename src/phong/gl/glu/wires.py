"""The GLU quadrics drawn as lines and points: ports of the ``GLU_LINE``, ``GLU_SILHOUETTE``
and ``GLU_POINT`` branches (``qobj->drawStyle``) of gluCylinder, gluDisk, gluPartialDisk and
gluSphere in Mesa's libGLU 9.0.x (``src/libutil/quad.c``), vertex for vertex.

Each function returns the ``glBegin``/``glEnd`` blocks libGLU sends to GL, one
:class:`~phong.gl.shapes.DrawCall` per block, in its order: ``GL_LINE_STRIP`` rings and
meridians for the line styles, one ``GL_POINTS`` block for the point style, with the normals
(``glNormal3f``, latched per vertex) and texture coordinates (gluQuadricTexture) libGLU gives.
The fill style is :mod:`phong.gl.glu.shapes`. As there, libGLU's ``GLfloat`` caches and
roundings are mirrored with ``np.float32`` (``sin``/``cos`` in double; where quad.c mixes a
``GLdouble`` into a ``GLfloat`` expression the sum is formed in double and rounded once), the
slices (and the sphere's stacks) clamp to ``CACHE_SIZE - 1 = 239``, and arguments libGLU
rejects with GLU_INVALID_VALUE draw nothing.

quad.c's behaviours kept, as C has them:

* ``GLU_SILHOUETTE`` on a sphere is ``GLU_LINE`` (quad.c shares the case);
* a cylinder's ``GLU_LINE`` is its inner rings, then the ``GLU_SILHOUETTE`` (the C case falls
  through): the bottom and top rings and the meridians; the meridians' normal, set once per
  meridian, has z = 0 (not the slant's ``zNormal``);
* a disk's ``GLU_LINE`` with ``inner == outer`` is one ring at ``inner`` (a ``GLdouble``
  times the float sine, rounded once), its ``GLU_SILHOUETTE`` one ring; a partial disk's
  silhouette adds the two radial edges only when ``sweep < 360``;
* a disk sets its normal (0, 0, +-1) once, before every block.

One case is defined here where C is not: for ``GLU_FLAT`` with ``GLU_POINT`` (all four
shapes' point branches) and with a cylinder's or sphere's ``GLU_SILHOUETTE``, quad.c reads its
vertex-normal caches (``sinCache2``...) without filling them (``needCache2`` is only set for
``GLU_SMOOTH``, or ``GLU_FLAT`` with ``GLU_LINE``): stale stack memory. These ports use the
values those caches hold for ``GLU_SMOOTH`` (the normals the code means), so there the flat
normals are libGLU's smooth ones.

No vertex here inherits GL's current normal: with normals on, libGLU sets one before every
vertex or block. ``current_normal`` is accepted, and unused, so that the fill functions'
keyword arguments can be passed through unchanged.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from phong.gl.glu.shapes import _normals_kind, _outside
from phong.gl.shapes import _F, _PI, DrawCall

__all__ = [
    "GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GLU_POINT", "GLU_LINE",
    "GLU_SILHOUETTE", "glu_cylinder_lines", "glu_disk_lines", "glu_partial_disk_lines",
    "glu_sphere_lines",
]

GL_POINTS = 0x0000
GL_LINES = 0x0001
GL_LINE_LOOP = 0x0002
GL_LINE_STRIP = 0x0003

GLU_POINT = 100010
GLU_LINE = 100011
GLU_SILHOUETTE = 100013

_CACHE_SIZE = 240                       # quad.c: slices (and sphere stacks) clamp to 239
_STYLES = {"point": GLU_POINT, "line": GLU_LINE, "silhouette": GLU_SILHOUETTE}

Vec3 = Sequence[float]


def _style(style) -> int:
    """GLU_POINT, GLU_LINE or GLU_SILHOUETTE from the GLU enumerant (or its name)."""
    if isinstance(style, str):
        key = style.lower().removeprefix("glu_")
        if key in _STYLES:
            return _STYLES[key]
    elif isinstance(style, int) and not isinstance(style, bool) and style in _STYLES.values():
        return int(style)
    raise ValueError("style must be GLU_POINT, GLU_LINE or GLU_SILHOUETTE (GLU_FILL is "
                     f"phong.gl.glu.shapes), not {style!r}")


def _sin(angle) -> float:
    """C's ``sin`` of a (float) angle, in double: NaN for infinities as C gives."""
    a = float(angle)
    return math.sin(a) if math.isfinite(a) else math.nan


def _cos(angle) -> float:
    a = float(angle)
    return math.cos(a) if math.isfinite(a) else math.nan


def _table(values, wrap: bool = True) -> np.ndarray:
    """A quad.c cache: float32 of each double, plus entry [n] = [0] (``wrap``)."""
    out = np.array(list(values), dtype=_F)
    return np.append(out, out[:1]) if wrap else out


def _plus_half(x) -> np.ndarray:
    """``glTexCoord2f(x + 0.5)`` for float x: the sum in double (0.5 is a double), one rounding."""
    return (np.asarray(x, _F).astype(np.float64) + 0.5).astype(_F)


def _blocks(mode: int, pos, nrm=None, st=None) -> list[DrawCall]:
    """One DrawCall per block of the (b, n, 3) float32 positions, with the (b, n, 3) normals
    and (b, n, 2) texture coordinates (broadcast; None: not set), read-only float64."""
    pos = np.asarray(pos, _F)

    def ro(a, width):
        if a is None:
            return None
        a = np.array(np.broadcast_to(np.asarray(a, _F), pos.shape[:2] + (width,)),
                     dtype=np.float64)
        a.flags.writeable = False
        return a

    p, n, t = ro(pos, 3), ro(nrm, 3), ro(st, 2)
    return [DrawCall(int(mode), p[k], None if n is None else n[k], None if t is None else t[k])
            for k in range(p.shape[0])]


def _xyz(x, y, z) -> np.ndarray:
    """float32 (..., 3) rows from broadcast x, y, z."""
    x, y, z = np.broadcast_arrays(np.asarray(x, _F), np.asarray(y, _F), np.asarray(z, _F))
    return np.stack([x, y, z], axis=-1).astype(_F)


def _st(s, t) -> np.ndarray:
    s, t = np.broadcast_arrays(np.asarray(s, _F), np.asarray(t, _F))
    return np.stack([s, t], axis=-1).astype(_F)


def _fractions(n: int) -> np.ndarray:
    """``(float) j / n`` for j = 0 .. n, in float (C converts j and n to float)."""
    return np.arange(n + 1).astype(_F) / _F(n)


def glu_cylinder_lines(base: float, top: float, height: float, slices: int, stacks: int, *,
                       style: int | str, normals: str = "smooth",
                       orientation: str = "outside",
                       current_normal: Vec3 = (0.0, 0.0, 1.0),
                       texture: bool = False) -> list[DrawCall]:
    """``gluCylinder`` in ``style``: GLU_POINT is one ``GL_POINTS`` block, slice by slice
    (from +y), each slice's ``stacks + 1`` points from z = 0 up; GLU_LINE the rings at
    j = 1 .. stacks - 1, then the silhouette; GLU_SILHOUETTE the bottom and top rings
    (``GL_LINE_STRIP`` of ``slices + 1``) and ``slices`` meridians (``stacks + 1`` each).
    Keywords as `phong.gl.glu.shapes.glu_cylinder`."""
    style = _style(style)
    kind = _normals_kind(normals)
    outside = _outside(orientation)
    slices = min(int(slices), _CACHE_SIZE - 1)
    stacks = int(stacks)
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        return []
    base, top, height = float(base), float(top), float(height)
    delta = _F(base - top)
    length = _F(math.sqrt(float(delta * delta) + height * height))
    if length == 0.0:
        return []
    znormal = _F(delta / length)
    ratio = float(_F(height / float(length)))
    if not outside:
        ratio = -ratio
    ang = [_F(2 * _PI * i / slices) for i in range(slices)]
    sc, cc = _table(_sin(a) for a in ang), _table(_cos(a) for a in ang)
    s2 = _table(ratio * _sin(a) for a in ang)            # vertex normals (sinCache2)
    c2 = _table(ratio * _cos(a) for a in ang)
    ang3 = [_F(2 * _PI * (i - 0.5) / slices) for i in range(slices)]
    s3 = _table(ratio * _sin(a) for a in ang3)           # face normals (sinCache3)
    c3 = _table(ratio * _cos(a) for a in ang3)

    # rows j = 0 .. stacks: z, radius and t as quad.c rounds them
    z = (np.arange(stacks + 1, dtype=np.float64) * height / stacks).astype(_F)
    frac = _fractions(stacks)
    radius = (base - (delta * frac).astype(np.float64)).astype(_F)
    s_tex = (_F(1.0) - np.arange(slices + 1).astype(_F) / _F(slices)).astype(_F)
    with_n = kind != "none"

    if style == GLU_POINT:
        i = np.arange(slices)[:, None]                      # (slices, stacks + 1)
        pos = _xyz(radius * sc[i], radius * cc[i], z)
        nrm = np.broadcast_to(_xyz(s2[i], c2[i], znormal), pos.shape) if with_n else None
        st = _st(s_tex[i], frac) if texture else None
        return _blocks(GL_POINTS, *(None if a is None else a.reshape(1, -1, a.shape[-1])
                                    for a in (pos, nrm, st)))

    rings = [0, stacks] if style == GLU_SILHOUETTE else [*range(1, stacks), 0, stacks]
    j = np.array(rings)[:, None]                            # (rings, slices + 1)
    pos = _xyz(radius[j] * sc, radius[j] * cc, z[j])
    nrm = None
    if with_n:
        nrm = _xyz(s3, c3, znormal) if kind == "flat" else _xyz(s2, c2, znormal)
    st = _st(s_tex, frac[j]) if texture else None
    calls = _blocks(GL_LINE_STRIP, pos, nrm, st)
    # meridians i = 0 .. slices - 1, j = 0 .. stacks, the normal set once before each
    i = np.arange(slices)[:, None]
    pos = _xyz(radius * sc[i], radius * cc[i], z)
    nrm = _xyz(s2[i], c2[i], 0.0) if with_n else None
    st = _st(s_tex[i], frac) if texture else None
    return calls + _blocks(GL_LINE_STRIP, pos, nrm, st)


def glu_partial_disk_lines(inner: float, outer: float, slices: int, loops: int, start: float,
                           sweep: float, *, style: int | str, normals: str = "smooth",
                           orientation: str = "outside",
                           current_normal: Vec3 = (0.0, 0.0, 1.0),
                           texture: bool = False) -> list[DrawCall]:
    """``gluPartialDisk`` in ``style`` (angles in degrees clockwise from +y, as GLU).
    GLU_POINT: one ``GL_POINTS`` block, spoke by spoke, each from the outer edge in;
    GLU_LINE: the ``loops + 1`` rings from the outer edge in, then the spokes (``slices`` of
    them for a full disk, ``slices + 1`` otherwise), all ``GL_LINE_STRIP``; GLU_SILHOUETTE:
    the first and last spokes when ``sweep < 360``, then the outer and inner rings. With
    ``inner == outer`` GLU_LINE and GLU_SILHOUETTE draw one ring. Keywords as
    `phong.gl.glu.shapes.glu_partial_disk`."""
    style = _style(style)
    kind = _normals_kind(normals)
    outside = _outside(orientation)
    slices = min(int(slices), _CACHE_SIZE - 1)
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
    spokes = slices if sweep == 360.0 else slices + 1      # quad.c's slices2
    delta = _F(outer - inner)
    offset = float(_F(start / 180.0 * _PI))
    ang = [_F(offset + ((_PI * sweep) / 180.0) * i / slices) for i in range(slices + 1)]
    sc, cc = _table((_sin(a) for a in ang), False), _table((_cos(a) for a in ang), False)
    if sweep == 360.0:
        sc[slices], cc[slices] = sc[0], cc[0]
    nrm = _xyz(0.0, 0.0, 1.0 if outside else -1.0) if kind != "none" else None

    # rows j = 0 .. loops from the outer edge: radius and texture radius as quad.c rounds them
    radius = (outer - (delta * _fractions(loops)).astype(np.float64)).astype(_F)
    tex = (radius.astype(np.float64) / outer / 2.0).astype(_F)

    def grid(j, i):
        """Vertices (and texture coordinates) at rows j, columns i (broadcast)."""
        pos = _xyz(radius[j] * sc[i], radius[j] * cc[i], 0.0)
        st = _st(_plus_half(tex[j] * sc[i]), _plus_half(tex[j] * cc[i])) if texture else None
        return pos, st

    if style == GLU_POINT:
        pos, st = grid(np.arange(loops + 1)[None, :], np.arange(spokes)[:, None])
        return _blocks(GL_POINTS, pos.reshape(1, -1, 3), nrm,
                       None if st is None else st.reshape(1, -1, 2))
    if style == GLU_LINE and inner == outer:               # one ring at innerRadius
        x = (inner * sc.astype(np.float64)).astype(_F)
        y = (inner * cc.astype(np.float64)).astype(_F)
        st = _st(_plus_half(sc / _F(2)), _plus_half(cc / _F(2))) if texture else None
        return _blocks(GL_LINE_STRIP, _xyz(x, y, 0.0)[None], nrm,
                       None if st is None else st[None])
    rows, columns = np.arange(loops + 1), np.arange(slices + 1)
    calls: list[DrawCall] = []
    if style == GLU_SILHOUETTE and sweep < 360.0:          # the two straight edges first
        pos, st = grid(rows[None, :], np.array([[0], [slices]]))
        calls += _blocks(GL_LINE_STRIP, pos, nrm, st)
    if style == GLU_LINE:
        rings = rows
    else:
        rings = np.array([0] if inner == outer else [0, loops])
    pos, st = grid(rings[:, None], columns[None, :])
    calls += _blocks(GL_LINE_STRIP, pos, nrm, st)
    if style == GLU_LINE:                                   # then the spokes
        pos, st = grid(rows[None, :], np.arange(spokes)[:, None])
        calls += _blocks(GL_LINE_STRIP, pos, nrm, st)
    return calls


def glu_disk_lines(inner: float, outer: float, slices: int, loops: int, *, style: int | str,
                   normals: str = "smooth", orientation: str = "outside",
                   current_normal: Vec3 = (0.0, 0.0, 1.0),
                   texture: bool = False) -> list[DrawCall]:
    """``gluDisk`` in ``style``: `glu_partial_disk_lines` over 0 .. 360 degrees, as GLU."""
    return glu_partial_disk_lines(inner, outer, slices, loops, 0.0, 360.0, style=style,
                                  normals=normals, orientation=orientation,
                                  current_normal=current_normal, texture=texture)


def glu_sphere_lines(radius: float, slices: int, stacks: int, *, style: int | str,
                     normals: str = "smooth", orientation: str = "outside",
                     current_normal: Vec3 = (0.0, 0.0, 1.0),
                     texture: bool = False) -> list[DrawCall]:
    """``gluSphere`` in ``style``: GLU_POINT is one ``GL_POINTS`` block, stack by stack from
    +z (both poles included, ``slices`` times each), each stack's ``slices`` points from +y;
    GLU_LINE and GLU_SILHOUETTE (the same in quad.c) the ``stacks - 1`` parallels
    (``GL_LINE_STRIP`` of ``slices + 1``) from +z down, then the ``slices`` meridians from +z
    to -z (``stacks + 1`` each). Keywords as `phong.gl.glu.shapes.glu_sphere`."""
    style = _style(style)
    kind = _normals_kind(normals)
    outside = _outside(orientation)
    slices = min(int(slices), _CACHE_SIZE - 1)
    stacks = min(int(stacks), _CACHE_SIZE - 1)
    if slices < 2 or stacks < 1 or radius < 0.0:
        return []
    radius = float(radius)
    sign = 1.0 if outside else -1.0
    a1 = [_F(2 * _PI * i / slices) for i in range(slices)]
    s1a, c1a = _table(_sin(a) for a in a1), _table(_cos(a) for a in a1)
    s2a, c2a = s1a, c1a                                     # sinCache2a copies sinCache1a
    ab = [_F(_PI * j / stacks) for j in range(stacks + 1)]
    s1b = _table((radius * _sin(a) for a in ab), False)
    c1b = _table((radius * _cos(a) for a in ab), False)
    s1b[0] = s1b[stacks] = 0.0                              # "make sure it comes to a point"
    s2b = _table((sign * _sin(a) for a in ab), False)
    c2b = _table((sign * _cos(a) for a in ab), False)
    a3 = [_F(2 * _PI * (i - 0.5) / slices) for i in range(slices)]
    s3a, c3a = _table(_sin(a) for a in a3), _table(_cos(a) for a in a3)
    a3b = [_F(_PI * (j - 0.5) / stacks) for j in range(stacks + 1)]
    s3b = _table((sign * _sin(a) for a in a3b), False)
    c3b = _table((sign * _cos(a) for a in a3b), False)
    s_tex = (_F(1.0) - np.arange(slices + 1).astype(_F) / _F(slices)).astype(_F)
    t_tex = (_F(1.0) - _fractions(stacks)).astype(_F)
    with_n = kind != "none"

    def grid(j, i, flat_a: bool, flat_b: bool):
        """Vertices, normals and texture coordinates at stacks j, slices i (broadcast);
        the normals take the face caches 3a (``flat_a``) and 3b (``flat_b``)."""
        pos = _xyz(s1b[j] * s1a[i], s1b[j] * c1a[i], c1b[j])
        nrm = None
        if with_n:
            sa, ca = (s3a, c3a) if flat_a else (s2a, c2a)
            sb, cb = (s3b, c3b) if flat_b else (s2b, c2b)
            nrm = _xyz(sa[i] * sb[j], ca[i] * sb[j], cb[j])
        st = _st(s_tex[i], t_tex[j]) if texture else None
        return pos, nrm, st

    flat = kind == "flat"
    if style == GLU_POINT:
        pos, nrm, st = grid(np.arange(stacks + 1)[:, None], np.arange(slices)[None, :],
                            False, False)
        return _blocks(GL_POINTS, *(None if a is None else a.reshape(1, -1, a.shape[-1])
                                    for a in (pos, nrm, st)))
    # parallels j = 1 .. stacks - 1 (flat: face 3a, vertex 2b), then meridians i < slices
    # (flat: vertex 2a, face 3b)
    calls = _blocks(GL_LINE_STRIP, *grid(np.arange(1, stacks)[:, None],
                                         np.arange(slices + 1)[None, :], flat, False))
    return calls + _blocks(GL_LINE_STRIP, *grid(np.arange(stacks + 1)[None, :],
                                                np.arange(slices)[:, None], False, flat))
