"""Geometry: immediate mode, client arrays, display lists, and reading pixels back.

Immediate-mode vertices collect in Python lists and go to the renderer at glEnd as one
primitive; glDrawArrays / glDrawElements hand whole arrays over; a display list keeps each
glBegin/glEnd block as arrays, so replaying it costs one submission per block.
"""

from __future__ import annotations

import inspect
from typing import Any

import numpy as np

from phong.gl import constants as C
from phong.gl import context as gl_context
from phong.gl.api.command import _bad_enum, command, leading
from phong.gl.api.signatures import checker
from phong.gl.assembly import OTHER_MODES, TRIANGLE_MODES
from phong.gl.context import GLArgumentError
from phong.lighting.layout import MAT_SIZE

ALL_MODES = {int(m) for m in TRIANGLE_MODES + OTHER_MODES}
TYPES = {int(C.GL_BYTE): np.int8, int(C.GL_UNSIGNED_BYTE): np.uint8, int(C.GL_SHORT): np.int16,
         int(C.GL_UNSIGNED_SHORT): np.uint16, int(C.GL_INT): np.int32,
         int(C.GL_UNSIGNED_INT): np.uint32, int(C.GL_FLOAT): np.float32,
         int(C.GL_DOUBLE): np.float64}
_REAL = (float,)  # stored as given; anything else is checked and converted first
_COLOR_MATERIAL = int(C.GL_COLOR_MATERIAL)
INDEX_TYPES = (int(C.GL_UNSIGNED_BYTE), int(C.GL_UNSIGNED_SHORT), int(C.GL_UNSIGNED_INT))


MODE_NAMES = {int(getattr(C, n)): n for n in (
    "GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES",
    "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON")}


def _draw(ctx, mode: int, positions, normals, colors, indices=None, call="glEnd",
          indexed=False, materials=None, texcoords=None) -> None:
    """Submit a primitive of any mode (points and lines: `phong.gl.lines`)."""
    ctx.submit(mode, positions, normals, colors, indices, indexed, materials, texcoords)


# --------------------------------------------------------------------------- immediate mode
@command(listable=False)
def glBegin(ctx, mode):
    if ctx.begin_mode is not None:
        return ctx.error(C.GL_INVALID_OPERATION, "glBegin", "already between glBegin and glEnd")
    if int(mode) not in ALL_MODES:
        return _bad_enum(ctx, "glBegin", "mode", mode)
    ctx.begin_mode = int(mode)
    ctx.begin_data = []
    ctx.begin_list_mark = (len(ctx.lists[ctx.compiling[0]]) if ctx.compiling is not None
                           else None)
    ctx.begin_list_calls = {}
    ctx.begin_marks = [(0, ctx.material[0], ctx.material[1])]  # materials from vertex k on
    # the current attributes, put back by glEnd of a GL_COMPILE list (`command`'s attribute)
    ctx.begin_attributes = (ctx.current_color, ctx.current_normal, ctx.current_texcoord,
                            list(ctx.material))


@command(listable=False, in_begin=True)
def glEnd(ctx):
    if ctx.begin_mode is None:
        return ctx.error(C.GL_INVALID_OPERATION, "glEnd", "no glBegin before it")
    mode, data, marks = ctx.begin_mode, ctx.begin_data, ctx.begin_marks
    ctx.begin_mode, ctx.begin_data = None, None
    if not data:  # no vertex: nothing to draw; the calls recorded in the block stay as they are
        ctx.begin_list_mark, ctx.begin_list_calls = None, {}
        if ctx.compiling is not None and ctx.compiling[1] == int(C.GL_COMPILE):
            (ctx.current_color, ctx.current_normal, ctx.current_texcoord,
             ctx.material) = ctx.begin_attributes
        return
    v = np.array(data, dtype=np.float64)  # (n, 15): x y z w, nx ny nz, r g b a, s t r q
    block = (mode, v[:, 0:4], v[:, 4:7], v[:, 7:11], None, "glEnd", False,
             _per_vertex_materials(marks, v.shape[0]), v[:, 11:15])
    if ctx.compiling is not None:
        entries = ctx.lists[ctx.compiling[0]]
        mark = ctx.begin_list_mark
        if ctx.begin_list_calls and mark is not None:
            # a glMaterial or glCallList between the vertices: the recorded calls replay inside,
            # in order, each material from the vertex it came before (`_replay_block`)
            calls = [(ctx.begin_list_calls.get(i), *entries[i])
                     for i in range(mark, len(entries))]
            del entries[mark:]
            entries.append((_replay_block, (block, tuple(calls))))
        else:
            _collapse_attributes(ctx, entries, mark)
            entries.append((_replay_block, (block,)))
        ctx.begin_list_mark, ctx.begin_list_calls = None, {}
        if ctx.compiling[1] == int(C.GL_COMPILE):
            (ctx.current_color, ctx.current_normal, ctx.current_texcoord,
             ctx.material) = ctx.begin_attributes
            return
    _draw(ctx, *block)


_ATTRIBUTE_KINDS = (("glNormal", "normal"), ("glColor", "color"), ("glTexCoord", "texcoord"))


def _collapse_attributes(ctx, entries: list, mark: int | None) -> None:
    """A compiled glBegin/glEnd block's recorded glNormal, glColor and glTexCoord calls (one
    per vertex, typically) as one entry that sets what they leave current: replaying them
    only sets the current attributes (the block's vertices carry their own), so the last
    value of each kind is their whole effect. Left as they are when anything else was
    recorded in the block (a glMaterial, a glCallList): there the order matters. mark: the
    block's first entry."""
    if mark is None or len(entries) - mark < 2:
        return
    kinds = set()
    for f, _ in entries[mark:]:
        name = getattr(f, "__name__", "")
        kind = next((k for prefix, k in _ATTRIBUTE_KINDS if name.startswith(prefix)), None)
        if kind is None or not getattr(f, "gl_attribute", False):
            return
        kinds.add(kind)
    entries[mark:] = [(_set_current, (
        ctx.current_normal if "normal" in kinds else None,
        ctx.current_color if "color" in kinds else None,
        ctx.current_texcoord if "texcoord" in kinds else None))]


def _set_current(ctx, normal, color, texcoord) -> None:
    """What a compiled block's attribute calls left current (`_collapse_attributes`)."""
    if normal is not None:
        ctx.current_normal = normal
    if texcoord is not None:
        ctx.current_texcoord = texcoord
    if color is not None:
        ctx.current_color = color
        ctx.track_color(color)


def _replay_block(ctx, block, calls: tuple = ()) -> None:
    """A compiled glBegin/glEnd block. calls : its recorded calls (vertex or None, f, args)
    when a glMaterial or a glCallList came between its vertices: run in order, before the
    draw, each such call marking the vertices from its own on with the material it leaves,
    so that the vertices before it take the material current at the call, as Mesa replays
    such a list."""
    mode, p, n, c, _, call, _, materials, t = block
    if calls:
        marks = [(0, ctx.material[0], ctx.material[1])]
        for first, f, args in calls:
            f(ctx, *args)
            if first is not None:
                marks.append((first, ctx.material[0], ctx.material[1]))
        materials = _per_vertex_materials(marks, p.shape[0])
    _draw(ctx, mode, p, n, c, None, call, True, materials, t)  # Mesa lists draw indexed


def _per_vertex_materials(marks: list, n: int):
    """None if no glMaterial came between glBegin and glEnd, else the material rows of
    each vertex: ((n, MAT_SIZE) front rows, (n, MAT_SIZE) back rows), float32.

    marks : [(first vertex, front, back), ...], the materials in force from that vertex on
    """
    if len(marks) == 1:
        return None
    starts = [k for k, _, _ in marks] + [n]
    out = []
    for side in (1, 2):
        rows = np.empty((n, MAT_SIZE), dtype=np.float32)
        for i, mark in enumerate(marks):
            rows[starts[i]:starts[i + 1]] = mark[side].pack()
        out.append(rows)
    return tuple(out)


def _vertex(ctx, x, y, z=0.0, w=1.0) -> None:
    data = ctx.begin_data
    if data is None:
        return  # GL: a vertex outside glBegin/glEnd is undefined; nothing is drawn
    data.append((x, y, z, w, *ctx.current_normal, *ctx.current_color,
                 *ctx.current_texcoord))


def _plain(values) -> tuple:
    """Checked scalar arguments as Python floats (a one-element array, a NumPy scalar or a
    Decimal is accepted as ctypes accepts it, and stored as a float)."""
    return tuple(float(np.asarray(v).reshape(-1)[0]) if isinstance(v, np.ndarray) else float(v)
                 for v in values)


def _fast_vertex(name: str, size: int):
    """glVertex{2,3,4}{f,d,i,s}: the hottest call of immediate mode, one append when its
    arguments are plain numbers (else checked, as PyOpenGL checks them, then converted).
    Allowed anywhere (outside glBegin/glEnd it draws nothing, as GL leaves undefined)."""
    from phong.gl import context

    check = checker(name, ["x", "y", "z", "w"][:size])
    ok = (float,) if name[-1] in "fd" else ()

    def slow(args: tuple) -> tuple:
        check(args)
        return _plain(args)

    call: Any
    if size == 3:
        def call(x, y, z):
            ctx = context._current
            if ctx is None:
                context.current()  # raises the clear error
            if type(x) not in ok or type(y) not in ok or type(z) not in ok:
                x, y, z = slow((x, y, z))
            data = ctx.begin_data
            if data is not None:
                data.append((x, y, z, 1.0, *ctx.current_normal, *ctx.current_color,
                             *ctx.current_texcoord))
    elif size == 2:
        def call(x, y):
            ctx = context._current
            if ctx is None:
                context.current()
            if type(x) not in ok or type(y) not in ok:
                x, y = slow((x, y))
            _vertex(ctx, x, y)
    else:
        def call(x, y, z, w):
            ctx = context._current
            if ctx is None:
                context.current()
            if type(x) not in ok or type(y) not in ok or type(z) not in ok or \
                    type(w) not in ok:
                x, y, z, w = slow((x, y, z, w))
            _vertex(ctx, x, y, z, w)

    call.__name__ = call.__qualname__ = name
    return call


def _vertex_command(name: str, size: int, vector: bool):
    if not vector:
        return _fast_vertex(name, size)

    def f(ctx, v):
        _vertex(ctx, *(float(x) for x in leading(v, size)))
    f.__name__ = name
    return command(f, listable=False, in_begin=True)


for _size in (2, 3, 4):
    for _t in ("f", "d", "i", "s"):
        globals()[f"glVertex{_size}{_t}"] = _vertex_command(f"glVertex{_size}{_t}", _size, False)
        globals()[f"glVertex{_size}{_t}v"] = _vertex_command(f"glVertex{_size}{_t}v", _size, True)


def _normal(ctx, nx, ny, nz):
    ctx.current_normal = _plain((nx, ny, nz))


_normal.__name__ = "glNormal3f"
_normal_command = command(_normal, in_begin=True, attribute=True)


def glNormal3f(nx, ny, nz):
    """The current normal; plain floats outside a display list take the short way."""
    from phong.gl import context

    ctx = context._current
    if ctx is None or ctx.compiling is not None or type(nx) not in _REAL or \
            type(ny) not in _REAL or type(nz) not in _REAL:
        return _normal_command(nx, ny, nz)
    ctx.current_normal = (nx, ny, nz)


glNormal3f.gl_impl = _normal  # type: ignore[attr-defined]
glNormal3d = glNormal3f


@command(in_begin=True, attribute=True)
def glNormal3fv(ctx, v):
    ctx.current_normal = tuple(float(x) for x in leading(v, 3))


glNormal3dv = glNormal3fv


def _signed_normal(name: str, bits: int, vector: bool):
    """glNormal3{b,s,i}[v]: a signed integer c maps to (2c + 1)/(2^bits - 1) (GL 2.1 table
    2.9, as Mesa converts it)."""
    a = 2.0 / (2.0**bits - 1.0)

    def f(ctx, *v):
        values = leading(v[0] if vector else v, 3)
        ctx.current_normal = tuple(float(x) * a + a / 2 for x in values)

    f.__name__ = name
    made = command(f, in_begin=True, attribute=True)
    made.__signature__ = inspect.Signature(
        [inspect.Parameter(p, inspect.Parameter.POSITIONAL_OR_KEYWORD)
         for p in (["v"] if vector else ["nx", "ny", "nz"])])
    return made


for _t, _bits in (("b", 8), ("s", 16), ("i", 32)):
    globals()[f"glNormal3{_t}"] = _signed_normal(f"glNormal3{_t}", _bits, False)
    globals()[f"glNormal3{_t}v"] = _signed_normal(f"glNormal3{_t}v", _bits, True)


def _set_color(ctx, rgba) -> None:
    ctx.current_color = tuple(float(x) for x in rgba)
    ctx.track_color(ctx.current_color)


def _color_command(name: str, size: int, scale: float, vector: bool, bias: float = 0.0):
    """glColor{3,4}{type}[v]: channel = c·scale + bias (GL 2.1 table 2.9)."""
    def from_array(ctx, v):
        c = [float(x) * scale + bias for x in leading(v, size)]
        _set_color(ctx, (*c, 1.0) if size == 3 else c)

    def from_values(ctx, *v):
        c = [x * scale + bias for x in _plain(v[:size])]
        _set_color(ctx, (*c, 1.0) if size == 3 else c)

    f = from_array if vector else from_values
    f.__name__ = name
    general = command(f, in_begin=True, attribute=True)
    channels = ["red", "green", "blue", "alpha"][:size]
    general.__signature__ = inspect.Signature(
        [inspect.Parameter("v" if vector else c, inspect.Parameter.POSITIONAL_OR_KEYWORD)
         for c in (["v"] if vector else channels)])
    if vector or scale != 1.0:
        return general
    from phong.gl import context

    if size == 3:
        def call(*v):
            """The current colour; plain floats outside a display list take the short way."""
            ctx = context._current
            if ctx is None or ctx.compiling is not None or len(v) != 3 or \
                    type(v[0]) not in _REAL or type(v[1]) not in _REAL or \
                    type(v[2]) not in _REAL:
                return general(*v)
            ctx.current_color = (v[0], v[1], v[2], 1.0)
            if _COLOR_MATERIAL in ctx.enabled:
                ctx.track_color(ctx.current_color)
    else:
        def call(*v):
            """The current colour; plain floats outside a display list take the short way."""
            ctx = context._current
            if ctx is None or ctx.compiling is not None or len(v) != 4 or \
                    type(v[0]) not in _REAL or type(v[1]) not in _REAL or \
                    type(v[2]) not in _REAL or type(v[3]) not in _REAL:
                return general(*v)
            ctx.current_color = v
            if _COLOR_MATERIAL in ctx.enabled:
                ctx.track_color(v)
    call.__name__ = call.__qualname__ = name
    call.gl_impl = f  # type: ignore[attr-defined]
    call.__signature__ = general.__signature__  # type: ignore[attr-defined]
    return call


# unsigned c maps to c/(2^b - 1), signed c to (2c + 1)/(2^b - 1), as Mesa converts them
_COLOR_TYPES = {"f": (1.0, 0.0), "d": (1.0, 0.0), "ub": (1 / 255.0, 0.0),
                "us": (1 / 65535.0, 0.0), "ui": (1 / 4294967295.0, 0.0),
                "b": (2 / 255.0, 1 / 255.0), "s": (2 / 65535.0, 1 / 65535.0),
                "i": (2 / 4294967295.0, 1 / 4294967295.0)}
for _size in (3, 4):
    for _t, (_scale, _bias) in _COLOR_TYPES.items():
        globals()[f"glColor{_size}{_t}"] = _color_command(f"glColor{_size}{_t}", _size, _scale,
                                                          False, _bias)
        globals()[f"glColor{_size}{_t}v"] = _color_command(f"glColor{_size}{_t}v", _size,
                                                           _scale, True, _bias)


def _texcoord_command(name: str, size: int, vector: bool):
    """glTexCoord{1,2,3,4}{f,d,i,s}[v]: the current (s, t, r, q), t = r = 0 and q = 1 where
    not given (GL 2.1 §2.7); integers are taken as they are."""
    def from_array(ctx, v):
        ctx.current_texcoord = _st(tuple(float(x) for x in leading(v, size)))

    def from_values(ctx, *v):
        ctx.current_texcoord = _st(_plain(v[:size]))

    f = from_array if vector else from_values
    f.__name__ = name
    made = command(f, in_begin=True, attribute=True)
    made.__signature__ = inspect.Signature(
        [inspect.Parameter(p, inspect.Parameter.POSITIONAL_OR_KEYWORD)
         for p in (["v"] if vector else ["s", "t", "r", "q"][:size])])
    return made


def _st(values: tuple) -> tuple:
    return values + (0.0, 0.0, 0.0, 1.0)[len(values):]


for _size in (1, 2, 3, 4):
    for _t in ("f", "d", "i", "s"):
        globals()[f"glTexCoord{_size}{_t}"] = _texcoord_command(f"glTexCoord{_size}{_t}", _size,
                                                                False)
        globals()[f"glTexCoord{_size}{_t}v"] = _texcoord_command(f"glTexCoord{_size}{_t}v",
                                                                 _size, True)


# --------------------------------------------------------------------------- client arrays
ARRAYS = (int(C.GL_VERTEX_ARRAY), int(C.GL_NORMAL_ARRAY), int(C.GL_COLOR_ARRAY),
          int(C.GL_TEXTURE_COORD_ARRAY))
# glTexCoordPointer's types (GL 2.1 table 2.4: no bytes)
TEXCOORD_TYPES = (int(C.GL_SHORT), int(C.GL_INT), int(C.GL_FLOAT), int(C.GL_DOUBLE))


@command(listable=False)
def glEnableClientState(ctx, array):
    if int(array) not in ARRAYS:
        return _bad_enum(ctx, "glEnableClientState", "array", array)
    ctx.arrays[int(array)].enabled = True


@command(listable=False)
def glDisableClientState(ctx, array):
    if int(array) not in ARRAYS:
        return _bad_enum(ctx, "glDisableClientState", "array", array)
    ctx.arrays[int(array)].enabled = False


def _pointer(ctx, which, size, type_, stride, pointer, call, sizes, types=None) -> None:
    if int(type_) not in (TYPES if types is None else types):
        return _bad_enum(ctx, call, "type", type_)
    if size not in sizes or stride < 0:
        return ctx.error(C.GL_INVALID_VALUE, call, f"size {size} or stride {stride}")
    client_memory(pointer, TYPES[int(type_)], call, "pointer", 1)  # numbers, or GLArgumentError
    a = ctx.arrays[int(which)]
    a.size, a.type, a.stride, a.data = int(size), int(type_), int(stride), pointer


@command(listable=False)
def glVertexPointer(ctx, size, type, stride, pointer):
    _pointer(ctx, C.GL_VERTEX_ARRAY, size, type, stride, pointer, "glVertexPointer", (2, 3, 4))


@command(listable=False)
def glNormalPointer(ctx, type, stride, pointer):
    _pointer(ctx, C.GL_NORMAL_ARRAY, 3, type, stride, pointer, "glNormalPointer", (3,))


@command(listable=False)
def glColorPointer(ctx, size, type, stride, pointer):
    _pointer(ctx, C.GL_COLOR_ARRAY, size, type, stride, pointer, "glColorPointer", (3, 4))


@command(listable=False)
def glTexCoordPointer(ctx, size, type, stride, pointer):
    """The texture coordinate array: size 1..4 of GL_SHORT, GL_INT, GL_FLOAT or GL_DOUBLE
    (integers as they are, not normalized), read at draw time."""
    _pointer(ctx, C.GL_TEXTURE_COORD_ARRAY, size, type, stride, pointer, "glTexCoordPointer",
             (1, 2, 3, 4), TEXCOORD_TYPES)


def client_memory(data, dtype, call: str, what: str, limit: int | None = None) -> np.ndarray:
    """Client memory as a flat array, as the C side reads it: a bytes-like object is
    reinterpreted as `dtype`; an array, a typed buffer (array.array, ctypes) or a sequence
    keeps its numbers (PyOpenGL converts them to the declared type at the call).

    limit : the most numbers the caller reads; an array is flattened no further (a broadcast
        or strided view of billions of numbers costs what is read, as C's pointer does)
    """
    if isinstance(data, (bytes, bytearray)):
        size = np.dtype(dtype).itemsize
        return np.frombuffer(data, dtype=dtype, count=len(data) // size)
    try:
        a = np.asarray(data)
    except (TypeError, ValueError):
        a = np.asarray([], dtype=object)
    if a.dtype.kind not in "biuf":
        raise GLArgumentError(f"{call}: {what} is {type(data).__name__} data of "
                              f"{a.dtype}; expected numbers")
    if limit is not None and a.size > limit and not a.flags.c_contiguous:
        return a.flat[:max(int(limit), 0)]
    return a.reshape(-1)


def _resolve(a, count: int, call: str = "draw") -> np.ndarray:
    """The bound array as (count, size), read through its type and stride now (GL reads
    client memory at draw time, so later edits to the array are seen). Float arrays come
    back without a copy where their layout allows."""
    dtype = np.dtype(TYPES[a.type])
    packed = a.stride in (0, a.size * dtype.itemsize)
    read = count * a.size if packed else -(-((count - 1) * a.stride + a.size * dtype.itemsize)
                                          // dtype.itemsize)  # the numbers C reads
    raw = client_memory(a.data, dtype, call, "a bound array", max(read, 0))
    if raw.dtype != dtype:
        with np.errstate(all="ignore"):  # as C converts: out of range gives inf or wraps
            raw = raw.astype(dtype)
    raw = np.ascontiguousarray(raw)
    if packed:
        out = raw.reshape(-1)[:count * a.size].reshape(-1, a.size)
    else:
        buf = raw.view(np.uint8).reshape(-1)
        need = (count - 1) * a.stride + a.size * dtype.itemsize
        if buf.size < need:
            raise IndexError
        out = np.lib.stride_tricks.as_strided(buf.view(dtype), shape=(count, a.size),
                                              strides=(a.stride, dtype.itemsize))
    if out.shape[0] < count:
        raise IndexError
    return out if dtype.kind == "f" else out.astype(np.float64)


def stqr(values: np.ndarray) -> np.ndarray:
    """(n, 4) (s, t, r, q) of (n, 1..4) texture coordinates: t = r = 0, q = 1 where not
    given (GL 2.1 §2.7)."""
    out = np.zeros((values.shape[0], 4))
    out[:, 3] = 1.0
    out[:, :values.shape[1]] = values
    return out


def _gather(ctx, count: int):
    """positions (count, 2..4), normals (count or 1, 3), colours (count or 1, 4), texture
    coordinates (count or 1, 4) from the enabled arrays, or the current normal, colour and
    texture coordinates as one row."""
    p = _resolve(ctx.arrays[int(C.GL_VERTEX_ARRAY)], count)
    na = ctx.arrays[int(C.GL_NORMAL_ARRAY)]
    n = _resolve(na, count) if na.enabled else np.array([ctx.current_normal])
    ca = ctx.arrays[int(C.GL_COLOR_ARRAY)]
    if ca.enabled:
        c = _resolve(ca, count).astype(np.float64)
        kind = np.dtype(TYPES[ca.type])
        if kind.kind in "iu":  # normalised integers
            c = c / float(np.iinfo(kind.name).max)
        if ca.size == 3:
            c = np.hstack([c, np.ones((count, 1))])
    else:
        c = np.array([ctx.current_color])
    ta = ctx.arrays[int(C.GL_TEXTURE_COORD_ARRAY)]
    t = stqr(_resolve(ta, count)) if ta.enabled else np.array([ctx.current_texcoord])
    return p, n, c, t


def _draw_arrays(ctx, mode, count: int, indices, call: str, first: int = 0):
    """Draw `count` vertices from the enabled arrays: from `first` on, or through `indices`."""
    if int(mode) not in ALL_MODES:
        return _bad_enum(ctx, call, "mode", mode)
    if count < 0:
        return ctx.error(C.GL_INVALID_VALUE, call, f"count {count} < 0")
    if not ctx.arrays[int(C.GL_VERTEX_ARRAY)].enabled or count == 0:
        return
    n_vertices = first + count if indices is None else int(indices.max()) + 1
    try:
        p, n, c, t = _gather(ctx, n_vertices)
    except (IndexError, ValueError):
        return ctx.error(C.GL_INVALID_OPERATION, call,
                         f"the vertex array holds fewer than {n_vertices} vertices")
    if first:
        p, n, c, t = (a[first:] if a.shape[0] > 1 else a for a in (p, n, c, t))
    if indices is not None and 2 * indices.size < n_vertices:
        # only the vertices the indices reach go through the vertex stage (a strip of a
        # height field reaches 128 of the array's thousands): each is lit as it would be
        if n_vertices <= 1 << 16:  # a mask of the array: cheaper than sorting the indices
            reached = np.zeros(n_vertices, dtype=bool)
            reached[indices] = True
            used = np.flatnonzero(reached)
            remap = np.empty(n_vertices, dtype=np.int64)
            remap[used] = np.arange(used.shape[0])
            indices = remap[indices]
        else:
            used, remap = np.unique(indices, return_inverse=True)
            indices = remap.reshape(-1).astype(np.int64)
        p, n, c, t = (a[used] if a.shape[0] > 1 else a for a in (p, n, c, t))
    elif p.shape[0] < gl_context.DEFER_BELOW:
        # kept until the batch draws (`Context._defer`): client memory may change after
        p, n, c, t = (a if a.flags.owndata else np.array(a) for a in (p, n, c, t))
    indexed = indices is not None  # glDrawElements: llvmpipe splits quads differently
    block = (int(mode), p, n, c, indices)
    if ctx.compiling is not None:  # arrays are dereferenced (copied) when the list is compiled
        saved = (int(mode), p.copy(), np.array(n), np.array(c),
                 None if indices is None else indices.copy(), np.array(t))
        ctx.lists[ctx.compiling[0]].append((_replay_arrays, (saved, call)))
        if ctx.compiling[1] == int(C.GL_COMPILE):
            return
    _draw(ctx, *block, call=call, indexed=indexed, texcoords=t)


def _replay_arrays(ctx, block: tuple, call) -> None:
    mode, p, n, c, indices, t = block
    _draw(ctx, mode, p, n, c, indices, call=call, indexed=True,  # Mesa lists draw indexed
          texcoords=t)


@command(listable=False)
def glDrawArrays(ctx, mode, first, count):
    if first < 0:
        return ctx.error(C.GL_INVALID_VALUE, "glDrawArrays", f"first {first} < 0")
    _draw_arrays(ctx, mode, int(count), None, "glDrawArrays", int(first))


@command(listable=False)
def glDrawElements(ctx, mode, count, type, indices):
    """Draw `count` vertices in the order of `indices`, read as the C side reads them: as
    `type` (an int32 array passed as GL_UNSIGNED_INT holds 4294967295 where it holds -1). An
    index past the enabled arrays draws nothing and sets GL_INVALID_OPERATION (GL leaves it
    undefined; C would read past the array)."""
    if int(type) not in INDEX_TYPES:
        return _bad_enum(ctx, "glDrawElements", "type", type)
    if count < 0:
        return ctx.error(C.GL_INVALID_VALUE, "glDrawElements", f"count {count} < 0")
    raw = client_memory(indices, TYPES[int(type)], "glDrawElements", "indices", int(count))
    if raw.dtype.kind not in "iub":
        raise GLArgumentError(f"glDrawElements: indices are {raw.dtype} numbers; expected "
                              "integers")
    with np.errstate(all="ignore"):
        idx = raw[:int(count)].astype(TYPES[int(type)], copy=False).astype(np.int64)
    if idx.size < count:
        return ctx.error(C.GL_INVALID_OPERATION, "glDrawElements",
                         f"{idx.size} indices given, count is {count}")
    if idx.size == 0:
        return
    _draw_arrays(ctx, mode, int(count), idx, "glDrawElements")


# --------------------------------------------------------------------------- rectangles
def _rect(ctx, x1, y1, x2, y2) -> None:
    """glRect: a polygon (x1,y1) (x2,y1) (x2,y2) (x1,y2) at z = 0 (GL 2.1 §2.10)."""
    glBegin.gl_impl(ctx, C.GL_POLYGON)
    for x, y in ((x1, y1), (x2, y1), (x2, y2), (x1, y2)):
        _vertex(ctx, float(x), float(y), 0.0, 1.0)
    glEnd.gl_impl(ctx)


@command
def glRectf(ctx, x1, y1, x2, y2):
    _rect(ctx, x1, y1, x2, y2)


glRectd = glRecti = glRects = glRectf


@command
def glRectfv(ctx, v1, v2):
    a, b = leading(v1, 2), leading(v2, 2)
    _rect(ctx, a[0], a[1], b[0], b[1])


glRectdv = glRectiv = glRectsv = glRectfv
