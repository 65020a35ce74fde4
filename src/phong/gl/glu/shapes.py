"""The GLU quadrics as GL primitive streams: ports of gluSphere, gluCylinder, gluDisk and
gluPartialDisk from Mesa's libGLU 9.0.2 (``src/libutil/quad.c``; GLU_FILL; with the texture
coordinates of gluQuadricTexture), vertex for vertex. GLU keeps its sine/cosine tables, radii
and heights in ``GLfloat`` (``sin``/``cos`` themselves in double); the ports mirror those roundings.

GLU draws in immediate mode: ``glBegin(GL_QUAD_STRIP)`` stacks, ``GL_TRIANGLE_FAN`` caps and
``glNormal3f`` before vertices. Where it emits a vertex without setting a normal first (the
``GLU_FLAT`` caps and the first vertex of each flat strip, whose normal only the next faces'
provoking vertices carry) the vertex gets the normal then current in GL; pass that state as
``current_normal`` (GL's initial normal is (0, 0, 1)). ``normals="none"`` (``GLU_NONE``) sets no
normals at all, and the primitives carry ``normals=None``.
"""

from __future__ import annotations

import math

import numpy as np

from phong.gl.shapes import (
    _F,
    _PI,
    GL_QUAD_STRIP,
    GL_TRIANGLE_FAN,
    GL_TRIANGLES,
    SHAPE_BYTES_PER_VERTEX,
    DrawCall,
    _prim,
    _xyz,
    triangulate,
)
from phong.raster.request import SMALL_BYTES, require_memory

__all__ = ["glu_sphere", "glu_cylinder", "glu_disk", "glu_partial_disk"]

_GLU_CACHE_SIZE = 240                 # quad.c: slices (and sphere stacks) clamp to 239


class _Immediate:
    """Records glBegin/glNormal3f/glVertex3f the way GL latches the current normal.

    ``emit`` takes float32 (n, 3) positions and (n, 3) normals in which a NaN row means "no
    glNormal before this vertex": it inherits the current normal.
    """

    def __init__(self, normals: bool, current_normal):
        self.use_normals = normals
        self.current = np.asarray(current_normal, dtype=_F).reshape(3)
        self.prims: list[DrawCall] = []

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


def _interleave(a, b) -> np.ndarray:
    """Rows a0, b0, a1, b1, ... (the vertex pairs of a quad strip)."""
    out = np.empty((2 * len(a), 3), dtype=_F)
    out[0::2] = a
    out[1::2] = b
    return out


def glu_sphere(radius, slices, stacks, normals="smooth", orientation="outside",
               current_normal=(0.0, 0.0, 1.0), texture=False) -> list[DrawCall]:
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

    ``texture`` (gluQuadricTexture): as quad.c, no caps; every stack is a ``GL_QUAD_STRIP``
    (the apex needs a texture coordinate per neighbour), vertex (i, j) at
    (s, t) = (1 - i/slices, 1 - j/stacks) in float.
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

    if texture:
        _textured_bands(rec, kind, outside, slices, stacks, s1a, c1a, s1b, c1b, s2a, c2a, s2b,
                        c2b, s3a, c3a, s3b, c3b)
        return rec.prims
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



def _textured_bands(rec, kind, outside, slices, stacks, s1a, c1a, s1b, c1b, s2a, c2a, s2b,
                    c2b, s3a, c3a, s3b, c3b) -> None:
    """gluSphere's stacks j = 0 .. stacks - 1 with texture coordinates (quad.c's
    ``textureCoords`` branch), each a GL_QUAD_STRIP of slices + 1 vertex pairs."""
    s = (_F(1.0) - np.arange(slices + 1, dtype=_F) / _F(slices)).astype(_F)
    for j in range(stacks):
        high = _xyz(s1b[j + 1] * s1a, s1b[j + 1] * c1a, c1b[j + 1])
        low = _xyz(s1b[j] * s1a, s1b[j] * c1a, c1b[j])
        t_high = np.full(slices + 1, _F(1.0) - _F(j + 1) / _F(stacks), _F)
        t_low = np.full(slices + 1, _F(1.0) - _F(j) / _F(stacks), _F)
        first, second = (high, low) if outside else (low, high)
        t_first, t_second = (t_high, t_low) if outside else (t_low, t_high)
        n_first = _nan_rows(slices + 1)
        n_second = _nan_rows(slices + 1)
        if kind == "smooth":
            j3, j4 = (j + 1, j) if outside else (j, j + 1)
            n_first = _xyz(s2a * s2b[j3], c2a * s2b[j3], c2b[j3])
            n_second = _xyz(s2a * s2b[j4], c2a * s2b[j4], c2b[j4])
        elif kind == "flat":
            n_second = _xyz(s3a * s3b[j + 1], c3a * s3b[j + 1], c3b[j + 1])
        rec.emit(GL_QUAD_STRIP, _interleave(first, second), _interleave(n_first, n_second))
        st = np.empty((2 * (slices + 1), 2), dtype=np.float64)
        st[0::2, 0], st[1::2, 0] = s, s
        st[0::2, 1], st[1::2, 1] = t_first, t_second
        _with_texcoords(rec, st)


def _with_texcoords(rec: _Immediate, st: np.ndarray) -> None:
    """Give the last recorded draw call the (n, 2) texture coordinates st."""
    st = np.array(st, dtype=np.float64).reshape(-1, 2)
    st.flags.writeable = False
    last = rec.prims[-1]
    rec.prims[-1] = DrawCall(last.mode, last.positions, last.normals, st)


def glu_cylinder(base, top, height, slices, stacks, normals="smooth", orientation="outside",
                 current_normal=(0.0, 0.0, 1.0), texture=False) -> list[DrawCall]:
    """``gluCylinder(quad, base, top, height, slices, stacks)``: ``stacks`` ``GL_QUAD_STRIP``
    bands from z = 0 (radius ``base``) up to z = ``height`` (radius ``top``), each with
    ``slices + 1`` vertex pairs from +y, no caps. Flat normals are the face normals of the
    half-slice angles, set before each vertex pair (so a quad's provoking vertex carries its
    face's normal). Port of ``gluCylinder`` in quad.c. ``current_normal`` is unused (every
    vertex gets a normal) and accepted for symmetry.

    Kept quirk: for ``GLU_INSIDE`` quad.c negates only the x and y of the normals; their z,
    ``(base - top) / length``, keeps its outside sign (so inside normals of a cone are not unit
    opposites of the outside ones in z).

    ``texture`` (gluQuadricTexture): vertex (i, j) at (s, t) = (1 - i/slices, j/stacks) in
    float, as quad.c.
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
    s = (_F(1.0) - np.arange(slices + 1, dtype=_F) / _F(slices)).astype(_F)
    for j in range(stacks):
        zlow = _F(j * height / stacks)
        zhigh = _F((j + 1) * height / stacks)
        rlow = _F(base - float(delta * (_F(j) / fstacks)))
        rhigh = _F(base - float(delta * (_F(j + 1) / fstacks)))
        low = _xyz(rlow * sc, rlow * cc, zlow)
        high = _xyz(rhigh * sc, rhigh * cc, zhigh)
        first, second = (low, high) if outside else (high, low)
        rec.emit(GL_QUAD_STRIP, _interleave(first, second), _interleave(nrm, nrm))
        if texture:
            t_low, t_high = _F(j) / fstacks, _F(j + 1) / fstacks
            t_first, t_second = (t_low, t_high) if outside else (t_high, t_low)
            st = np.empty((2 * (slices + 1), 2), dtype=_F)
            st[0::2, 0], st[1::2, 0] = s, s
            st[0::2, 1], st[1::2, 1] = t_first, t_second
            _with_texcoords(rec, st)
    return rec.prims


def glu_partial_disk(inner, outer, slices, loops, start, sweep, normals="smooth",
                     orientation="outside", current_normal=(0.0, 0.0, 1.0),
                     texture=False) -> list[DrawCall]:
    """``gluPartialDisk(quad, inner, outer, slices, loops, start, sweep)`` in the z = 0 plane:
    if ``inner == 0`` a ``GL_TRIANGLE_FAN`` around the centre for the innermost loop, then the
    ``GL_QUAD_STRIP`` of each loop from the outer edge inwards. Angles are in degrees clockwise
    from +y (GLU's ``x = r sin``, ``y = r cos``). The normal (0, 0, +-1) is set once before the
    first vertex. Port of ``gluPartialDisk`` in quad.c.

    The strips come as one ``GL_TRIANGLES`` call: the triangles GL makes of each strip
    (`phong.gl.shapes.triangulate`), strip after strip, each with its vertex order and its
    provoking vertex (last), so they draw pixel for pixel as the strips do, in one submission
    however many loops there are (``quad.c`` makes one ``glBegin`` per loop). Their vertices
    are computed for all loops at once, with quad.c's float32 roundings. A disk whose
    triangles' vertices would not fit in memory is a ResourceError.

    ``texture`` (gluQuadricTexture): the disk maps onto the texture's inscribed circle, as
    quad.c: (s, t) = (r/outer/2·sin + 1/2, r/outer/2·cos + 1/2) at radius r, (1/2, 1/2) at
    the centre, in float.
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

    strips = loops - 1 if inner == 0.0 else loops
    faces = triangulate(GL_QUAD_STRIP, 2 * (slices + 1))        # (2 slices, 3), the same each
    require_memory(strips * faces.size * SHAPE_BYTES_PER_VERTEX,
                   f"gluPartialDisk({slices}, {loops}) ({strips * faces.size} vertices)",
                   floor=SMALL_BYTES)
    rec = _Immediate(kind != "none", current_normal)
    first_normal = _xyz(0.0, 0.0, 1.0 if outside else -1.0)
    floops = _F(loops)

    def emit(mode, pos):
        nrm = _nan_rows(len(pos))
        if not rec.prims and len(pos):
            nrm[0] = first_normal             # glNormal3f once, before everything
        rec.emit(mode, pos, nrm)

    # each loop's radius, rows j = 0 .. loops: outer - delta * (j / loops), as quad.c rounds it
    # (the quotient and product in float, the difference in double, stored in a float)
    frac = np.arange(loops + 1).astype(_F) / floops
    radius = (outer - (delta * frac).astype(np.float64)).astype(_F)
    # texture coordinates: radius / outer / 2 (in double: outer is a GLdouble) stored in a
    # float, then tex·sin + 0.5
    tex = (radius.astype(np.float64) / outer / 2.0).astype(_F)
    half = _F(0.5)
    if inner == 0.0:
        rlow = radius[loops - 1]
        order = np.arange(slices, -1, -1) if outside else np.arange(slices + 1)
        emit(GL_TRIANGLE_FAN, np.concatenate([_xyz(0.0, 0.0, 0.0),
                                              _xyz(rlow * sc[order], rlow * cc[order], 0.0)]))
        if texture:
            t = tex[loops - 1]
            _with_texcoords(rec, np.concatenate([[[half, half]], np.stack(
                [t * sc[order] + half, t * cc[order] + half], axis=1)]).astype(_F))
    if strips:
        rlow, rhigh = radius[:strips, None], radius[1:strips + 1, None]
        low = _xyz(rlow * sc, rlow * cc, 0.0)                  # (strips, slices + 1, 3)
        high = _xyz(rhigh * sc, rhigh * cc, 0.0)
        first, second = (low, high) if outside else (high, low)
        pairs = np.empty((strips, 2 * (slices + 1), 3), dtype=_F)
        pairs[:, 0::2], pairs[:, 1::2] = first, second         # each loop's quad strip
        emit(GL_TRIANGLES, pairs[:, faces].reshape(-1, 3))
        if texture:
            tlow, thigh = tex[:strips, None], tex[1:strips + 1, None]
            st_low = np.stack([tlow * sc + half, tlow * cc + half], axis=-1).astype(_F)
            st_high = np.stack([thigh * sc + half, thigh * cc + half], axis=-1).astype(_F)
            st_first, st_second = (st_low, st_high) if outside else (st_high, st_low)
            st = np.empty((strips, 2 * (slices + 1), 2), dtype=_F)
            st[:, 0::2], st[:, 1::2] = st_first, st_second
            _with_texcoords(rec, st[:, faces].reshape(-1, 2))
    return rec.prims


def glu_disk(inner, outer, slices, loops, normals="smooth", orientation="outside",
             current_normal=(0.0, 0.0, 1.0), texture=False) -> list[DrawCall]:
    """``gluDisk(quad, inner, outer, slices, loops)``: ``gluPartialDisk`` over 0..360 degrees."""
    return glu_partial_disk(inner, outer, slices, loops, 0.0, 360.0, normals, orientation,
                            current_normal, texture)
