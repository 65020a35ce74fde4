"""The draw calls of the GLU quadrics and freeglut solids: the pieces both ports share.

This module holds :class:`DrawCall` (one ``glBegin``/``glEnd`` block or one draw call, as
positions and the normal current at each vertex), `draw` (submits them to a context), the GL
mode constants, ``triangulate`` (the triangles GL makes of each mode, in the vertex order Mesa
uses: the provoking vertex, whose normal/colour a flat-shaded triangle takes, last) and the
float32 helpers both ports use. The shapes themselves live in :mod:`phong.gl.glu.shapes` (Mesa
libGLU 9.0.2, ``src/libutil/quad.c``) and :mod:`phong.gl.glut.shapes` (freeglut 3.4,
``src/fg_geometry.c``, ``src/fg_teapot.c``, ``src/fg_teapot_data.h``).

Both ports return exactly what the C libraries send to OpenGL: the same primitive modes, in
the same order, with the same vertices and normals. Their arithmetic is mirrored where it is
single precision: ``np.float32`` reproduces the C roundings operation by operation, so positions
and normals match bit for bit (checked against Debian's Mesa libGLU and freeglut 3.4.0 through
an OSMesa context in ``tests/test_gl_shapes.py``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from phong.gl.assembly import triangulate as _triangulate
from phong.raster.request import SMALL_BYTES, require_memory

__all__ = [
    "GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP",
    "GL_POLYGON", "DrawCall", "draw", "triangulate",
]

GL_TRIANGLES = 0x0004
GL_TRIANGLE_STRIP = 0x0005
GL_TRIANGLE_FAN = 0x0006
GL_QUADS = 0x0007
GL_QUAD_STRIP = 0x0008
GL_POLYGON = 0x0009
_GL_FLAT = 0x1D00
_GL_FILL = 0x1B02

_F = np.float32
_PI = 3.14159265358979323846          # quad.c's PI (== math.pi)


@dataclass(frozen=True, eq=False)
class DrawCall:
    """One ``glBegin``/``glEnd`` block or one draw call.

    ``positions`` and ``normals`` are (n, 3) float64 arrays (read-only) in emission order;
    ``normals[k]`` is the normal current when vertex k was emitted, or ``normals`` is None when
    the shape sets no normals (``GLU_NONE``). The values are the float32 values GL receives.
    ``texcoords`` : (n, 2) float64 (s, t) of each vertex (gluQuadricTexture), or None when the
    shape sets none (its vertices take the current texture coordinates).
    """

    mode: int
    positions: np.ndarray
    normals: np.ndarray | None
    texcoords: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.positions)


def triangulate(mode: int, n: int) -> np.ndarray:
    """(m, 3) vertex indices of the triangles GL draws for ``n`` vertices of ``mode``, each
    rotated so that its provoking vertex is last, as Mesa's feedback mode reports them (the
    split is `phong.gl.assembly.triangulate`'s for several quads)."""
    if mode not in (GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP,
                    GL_POLYGON):
        raise ValueError(f"not a polygon mode: {mode:#06x}")
    faces, pv = _triangulate(mode, n, split_13=True)
    shift = np.argmax(faces == pv[:, None], axis=1)  # where the provoking vertex sits
    rows = np.arange(faces.shape[0])[:, None]
    cols = (np.arange(3)[None, :] + shift[:, None] + 1) % 3
    return faces[rows, cols].astype(np.intp)


def _prim(mode: int, positions, normals) -> DrawCall:
    p = np.array(positions, dtype=np.float64).reshape(-1, 3)
    p.flags.writeable = False
    nn = None
    if normals is not None:
        nn = np.array(normals, dtype=np.float64).reshape(-1, 3)
        nn.flags.writeable = False
    return DrawCall(int(mode), p, nn)


def _xyz(x, y, z) -> np.ndarray:
    """float32 (..., 3) rows from broadcast x, y, z; (1, 3) for scalars."""
    x, y, z = np.broadcast_arrays(np.asarray(x, _F), np.asarray(y, _F), np.asarray(z, _F))
    out = np.stack([x, y, z], axis=-1).astype(_F)
    return out.reshape(1, 3) if out.ndim == 1 else out


def draw_shape(ctx, call: str, counts: tuple, make, *args, **kwargs) -> None:
    """Draw the shape `make(*args, **kwargs)` (a list of DrawCall) after `check_size` of its
    tessellation `counts`; non-finite sizes draw as C computes them, without NumPy's
    warnings. The shape is built once per distinct arguments (`_SHAPES`) and its draw calls
    submitted together (`draw`)."""
    check_size(call, *counts)
    key = (make, args, tuple(sorted(kwargs.items())))
    groups = _SHAPES.get(key)
    if groups is None:
        with np.errstate(all="ignore"):
            groups = _groups(make(*args, **kwargs))
        _SHAPES.put(key, groups)
    _submit_groups(ctx, groups)


class _ShapeCache:
    """The tessellations drawn recently, by their function and arguments (least recently
    used first out, within a byte budget): a classic program draws the same sphere every
    frame, and GLU and GLUT rebuild it on every call."""

    BUDGET = 64 << 20

    def __init__(self) -> None:
        from collections import OrderedDict
        from threading import Lock

        self._items: OrderedDict = OrderedDict()
        self._bytes = 0
        self._lock = Lock()

    def get(self, key):
        try:
            with self._lock:
                value = self._items.pop(key)
                self._items[key] = value
                return value[0]
        except (KeyError, TypeError):  # a new shape, or arguments that cannot be hashed
            return None

    def put(self, key, groups) -> None:
        size = sum(g.nbytes for g in groups)
        if size > self.BUDGET // 4:
            return
        try:
            with self._lock:
                if key in self._items:
                    return
                self._items[key] = (groups, size)
                self._bytes += size
                while self._bytes > self.BUDGET:
                    _, (_, dropped) = self._items.popitem(last=False)
                    self._bytes -= dropped
        except TypeError:
            return


_SHAPES = _ShapeCache()


@dataclass(frozen=True, eq=False)
class _Group:
    """Consecutive draw calls of a shape submitted as one primitive: their vertices end to
    end (positions (n, 4), normals (n, 3) or None, texcoords (n, 4) or None, read-only) and
    each call's (mode, first vertex, count); `single` for a call GL draws as no triangles
    (submitted alone, as it is)."""

    positions: np.ndarray
    normals: np.ndarray | None
    texcoords: np.ndarray | None
    calls: tuple
    single: bool
    triangles: dict = field(default_factory=dict)  # split_13 -> (faces, provoking), made once
    last: dict = field(default_factory=dict)  # the current normal and texcoord it leaves

    @property
    def nbytes(self) -> int:
        return sum(a.nbytes for a in (self.positions, self.normals, self.texcoords)
                   if a is not None)


_POLYGON_MODES = (GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP,
                  GL_POLYGON)
_LINE_MODES = (0x0001, 0x0002, 0x0003)  # GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP


def _groups(calls: list[DrawCall]) -> tuple[_Group, ...]:
    """The draw calls of a shape as `_Group`s: runs of polygon calls, or of line calls, that
    all carry normals (or all none) and all texture coordinates (or all none) become one
    group."""
    out: list[_Group] = []
    run: list[DrawCall] = []

    def close() -> None:
        if not run:
            return
        p = np.ones((sum(len(c) for c in run), 4))
        p[:, :3] = np.concatenate([c.positions for c in run])
        nn = (np.concatenate([c.normals for c in run]) if run[0].normals is not None
              else None)
        tc = None
        if run[0].texcoords is not None:
            tc = np.zeros((p.shape[0], 4))
            tc[:, :2] = np.concatenate([c.texcoords for c in run])
            tc[:, 3] = 1.0
        firsts = np.cumsum([0] + [len(c) for c in run])
        for a in (p, nn, tc):
            if a is not None:
                a.flags.writeable = False
        out.append(_Group(p, nn, tc, tuple((c.mode, int(f), len(c))
                                           for c, f in zip(run, firsts, strict=False)),
                          single=run[0].mode not in _POLYGON_MODES + _LINE_MODES))
        run.clear()

    for c in calls:
        joins = (run and any(c.mode in kind and run[0].mode in kind
                             for kind in (_POLYGON_MODES, _LINE_MODES))
                 and (c.normals is None) == (run[0].normals is None)
                 and (c.texcoords is None) == (run[0].texcoords is None))
        if not joins:
            close()
        run.append(c)
    close()
    return tuple(out)


def _submit_groups(ctx, groups: tuple[_Group, ...]) -> None:
    """Submit a shape's groups with the current colour: each group as one primitive whose
    triangles and provoking vertices are those GL makes of each of its calls (as separate
    submissions would make them), a group of line calls as one indexed GL_LINES of their
    segments in order, the normals they carry made current, as the C libraries' glNormal
    calls make them. Under a glPolygonMode other than GL_FILL, polygon calls go one by one:
    their edges are those of their own mode's polygons."""
    split_13 = ctx.shade_model == _GL_FLAT  # `GLContext.submit`'s rule, not indexed
    unfilled = ctx.polygon_mode != (_GL_FILL, _GL_FILL)
    color = np.array([ctx.current_color])
    for g in groups:
        normals = g.normals if g.normals is not None else np.array([ctx.current_normal])
        mode0 = g.calls[0][0]
        if g.single or (unfilled and mode0 in _POLYGON_MODES):
            for mode, first, n in g.calls:
                ctx.submit(int(mode), g.positions[first:first + n],
                           normals if g.normals is None else normals[first:first + n],
                           color, texcoords=None if g.texcoords is None
                           else g.texcoords[first:first + n])
        elif mode0 in _LINE_MODES:
            pairs = g.triangles.get("lines")
            if pairs is None:
                pairs = _line_pairs(g.calls)
                pairs.flags.writeable = False
                pairs = g.triangles.setdefault("lines", pairs)
            ctx.submit(0x0001, g.positions, normals, color, indices=pairs,
                       texcoords=g.texcoords)
        else:
            tri = g.triangles.get(split_13)
            if tri is None:
                parts = [_triangulate(mode, n, split_13) for mode, _, n in g.calls]
                faces = np.concatenate([f + first for (f, _), (_, first, _) in
                                        zip(parts, g.calls, strict=True)]).astype(np.int32)
                pv = np.concatenate([v + first for (_, v), (_, first, _) in
                                     zip(parts, g.calls, strict=True)]).astype(np.int32)
                faces.flags.writeable = False
                pv.flags.writeable = False
                tri = g.triangles.setdefault(split_13, (faces, pv))
            ctx.submit(GL_TRIANGLES, g.positions, normals, color, texcoords=g.texcoords,
                       triangles=tri)
        if g.normals is not None:
            if "normal" not in g.last:
                g.last["normal"] = tuple(float(x) for x in g.normals[-1])
            ctx.current_normal = g.last["normal"]
        if g.texcoords is not None:
            if "texcoord" not in g.last:
                g.last["texcoord"] = (*(float(x) for x in g.texcoords[-1, :2]), 0.0, 1.0)
            ctx.current_texcoord = g.last["texcoord"]


def _line_pairs(calls: tuple) -> np.ndarray:
    """(2S,) int32: the segments (`phong.gl.lines.segments`) of line calls (mode, first
    vertex, count), end to end in drawing order, as vertex pairs."""
    modes, firsts, counts = (np.array([c[k] for c in calls], dtype=np.int64) for k in range(3))
    lines = modes == 0x0001
    loop = modes == 0x0002
    m = np.where(lines, counts // 2, np.where(counts >= 2, counts - (~loop), 0))
    starts = np.repeat(np.cumsum(m) - m, m)
    j = np.arange(int(m.sum())) - starts  # the segment's index within its call
    first = np.repeat(firsts, m)
    a = first + np.where(np.repeat(lines, m), 2 * j, j)
    b = np.where(np.repeat(loop, m) & (j == np.repeat(counts, m) - 1), first, a + 1)
    return np.stack([a, b], axis=1).reshape(-1).astype(np.int32)


# a shape's peak memory per (slices + 1)(stacks + 1) through the pipeline (measured: 750 B
# for glutSolidSphere and glutSolidTorus, whose strips repeat each ring vertex): positions,
# normals, lit colours, clip coordinates and their share of the triangles
SHAPE_BYTES_PER_VERTEX = 1024


def check_size(call: str, *counts: int) -> None:
    """Refuse a tessellation (slices, stacks, ...) whose vertices, about the product of
    (count + 1), would not fit in the memory available: ResourceError, not MemoryError."""
    n = 1
    for c in counts:
        n *= abs(int(c)) + 1
    if n * SHAPE_BYTES_PER_VERTEX > SMALL_BYTES:  # (the message made only where it may be said)
        require_memory(n * SHAPE_BYTES_PER_VERTEX,
                       f"{call}{tuple(int(c) for c in counts)} ({n} vertices)", floor=SMALL_BYTES)


def draw(ctx, calls: list[DrawCall]) -> None:
    """Submit draw calls with the current colour, together where GL makes the same triangles
    of them (`_submit_groups`); the normals they carry become current, as the C libraries'
    glNormal calls make them."""
    _submit_groups(ctx, _groups(calls))
