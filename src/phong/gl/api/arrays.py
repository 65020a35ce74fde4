"""Draws built on glDrawArrays and glDrawElements: glDrawRangeElements, glMultiDrawArrays,
glMultiDrawElements (GL 1.2, 1.4), and the other ways into the client arrays:
glArrayElement, glInterleavedArrays, glGetPointerv (GL 2.1 §2.8)."""

from __future__ import annotations

import numpy as np

from phong.gl import constants as C
from phong.gl.api.command import _bad_enum, command, int32
from phong.gl.api.geometry import (
    TYPES,
    _resolve,
    _vertex,
    client_memory,
    glColorPointer,
    glDrawArrays,
    glDrawElements,
    glNormalPointer,
    glTexCoordPointer,
    glVertexPointer,
    stqr,
)
from phong.gl.context import GLArgumentError
from phong.raster.request import SMALL_BYTES, require_memory


@command(listable=False)
def glDrawRangeElements(ctx, mode, start, end, count, type, indices):
    """glDrawElements whose indices the program promises lie in [start, end]."""
    if int(end) < int(start):
        return ctx.error(C.GL_INVALID_VALUE, "glDrawRangeElements", f"end {end} < start {start}")
    glDrawElements.gl_impl(ctx, mode, count, type, indices)


def _counts(value, call: str, what: str, drawcount) -> np.ndarray:
    """The first drawcount numbers of a GLint/GLsizei array argument as int64 (integers
    only, as ctypes' GLint arrays)."""
    a = client_memory(value, np.int32, call, what, max(int32(drawcount), 0))
    if a.dtype.kind not in "iub":
        raise GLArgumentError(f"{call}: {what} holds {a.dtype} numbers; expected integers")
    with np.errstate(all="ignore"):
        return a.astype(np.int32).astype(np.int64)


@command(listable=False)
def glMultiDrawArrays(ctx, mode, first, count, drawcount):
    """glDrawArrays(mode, first[i], count[i]) for i < drawcount."""
    firsts = _counts(first, "glMultiDrawArrays", "first", drawcount)
    counts = _counts(count, "glMultiDrawArrays", "count", drawcount)
    if int(drawcount) < 0:
        return ctx.error(C.GL_INVALID_VALUE, "glMultiDrawArrays", f"drawcount {drawcount} < 0")
    for i in range(min(int(drawcount), firsts.size, counts.size)):
        glDrawArrays.gl_impl(ctx, mode, int(firsts[i]), int(counts[i]))


@command(listable=False)
def glMultiDrawElements(ctx, mode, count, type, indices, drawcount):
    """glDrawElements(mode, count[i], type, indices[i]) for i < drawcount."""
    counts = _counts(count, "glMultiDrawElements", "count", drawcount)
    if not isinstance(indices, (list, tuple)):
        raise GLArgumentError("glMultiDrawElements: indices is not a sequence of index arrays")
    if int(drawcount) < 0:
        return ctx.error(C.GL_INVALID_VALUE, "glMultiDrawElements",
                         f"drawcount {drawcount} < 0")
    for i in range(min(int(drawcount), counts.size, len(indices))):
        glDrawElements.gl_impl(ctx, mode, int(counts[i]), type, indices[i])


@command(listable=False, in_begin=True)
def glArrayElement(ctx, i):
    """Vertex i of the enabled arrays, as glColor, glNormal and glVertex calls would give it
    between glBegin and glEnd (GL 2.1 §2.8)."""
    i = int32(i)
    if i < 0:
        return ctx.error(C.GL_INVALID_VALUE, "glArrayElement", f"index {i} < 0")
    try:
        ca = ctx.arrays[int(C.GL_COLOR_ARRAY)]
        if ca.enabled:
            c = _resolve(ca, i + 1)[i].astype(np.float64)
            kind = np.dtype(TYPES[ca.type])
            if kind.kind in "iu":  # normalised integers
                c = c / float(np.iinfo(kind.name).max)
            ctx.current_color = (*(float(x) for x in c), 1.0)[:4] if ca.size == 3 else \
                tuple(float(x) for x in c)
            ctx.track_color(ctx.current_color)
        na = ctx.arrays[int(C.GL_NORMAL_ARRAY)]
        if na.enabled:
            ctx.current_normal = tuple(float(x) for x in _resolve(na, i + 1)[i])
        ta = ctx.arrays[int(C.GL_TEXTURE_COORD_ARRAY)]
        if ta.enabled:
            ctx.current_texcoord = tuple(float(x) for x in stqr(_resolve(ta, i + 1)[i:i + 1])[0])
        va = ctx.arrays[int(C.GL_VERTEX_ARRAY)]
        if va.enabled:
            _vertex(ctx, *(float(x) for x in _resolve(va, i + 1)[i]))
    except (IndexError, ValueError):
        return ctx.error(C.GL_INVALID_OPERATION, "glArrayElement",
                         f"an enabled array holds fewer than {i + 1} elements")


# glInterleavedArrays' formats (GL 2.1 table 2.5): (texture coordinate size, colour size,
# colour is bytes, normal, vertex size)
_F = 4  # sizeof(GLfloat)
INTERLEAVED = {"GL_V2F": (0, 0, 0, 0, 2), "GL_V3F": (0, 0, 0, 0, 3),
               "GL_C4UB_V2F": (0, 4, 1, 0, 2), "GL_C4UB_V3F": (0, 4, 1, 0, 3),
               "GL_C3F_V3F": (0, 3, 0, 0, 3), "GL_N3F_V3F": (0, 0, 0, 1, 3),
               "GL_C4F_N3F_V3F": (0, 4, 0, 1, 3), "GL_T2F_V3F": (2, 0, 0, 0, 3),
               "GL_T4F_V4F": (4, 0, 0, 0, 4), "GL_T2F_C4UB_V3F": (2, 4, 1, 0, 3),
               "GL_T2F_C3F_V3F": (2, 3, 0, 0, 3), "GL_T2F_N3F_V3F": (2, 0, 0, 1, 3),
               "GL_T2F_C4F_N3F_V3F": (2, 4, 0, 1, 3),
               "GL_T4F_C4F_N3F_V4F": (4, 4, 0, 1, 4)}
_INTERLEAVED = {int(getattr(C, k)): v for k, v in INTERLEAVED.items()}


@command(listable=False)
def glInterleavedArrays(ctx, format, stride, pointer):
    """Bind and enable the vertex, normal and colour arrays of one interleaved block: each a
    view of `pointer`'s bytes at its offset, read at draw time as glVertexPointer's array is
    (later edits of `pointer` are seen, and a draw reads only the vertices it draws)."""
    if int(format) not in _INTERLEAVED:
        return _bad_enum(ctx, "glInterleavedArrays", "format", format)
    if int(stride) < 0:
        return ctx.error(C.GL_INVALID_VALUE, "glInterleavedArrays", f"stride {stride} < 0")
    tex, colors, ubyte, normal, vsize = _INTERLEAVED[int(format)]
    csize = (1 if ubyte else colors * _F) if colors else 0
    size = tex * _F + csize + normal * 3 * _F + vsize * _F
    stride = int(stride) or size
    block = _block_bytes(pointer)
    offset = tex * _F
    for array, on in ((C.GL_COLOR_ARRAY, colors), (C.GL_NORMAL_ARRAY, normal),
                      (C.GL_TEXTURE_COORD_ARRAY, tex)):
        ctx.arrays[int(array)].enabled = bool(on)
    ctx.arrays[int(C.GL_VERTEX_ARRAY)].enabled = True
    if tex:
        glTexCoordPointer.gl_impl(ctx, tex, C.GL_FLOAT, stride, _at(block, 0, np.float32))
    if colors:
        glColorPointer.gl_impl(ctx, colors, C.GL_UNSIGNED_BYTE if ubyte else C.GL_FLOAT,
                               stride, _at(block, offset, np.uint8 if ubyte else np.float32))
        offset += csize
    if normal:
        glNormalPointer.gl_impl(ctx, C.GL_FLOAT, stride, _at(block, offset, np.float32))
        offset += 3 * _F
    glVertexPointer.gl_impl(ctx, vsize, C.GL_FLOAT, stride, _at(block, offset, np.float32))


def _block_bytes(pointer) -> np.ndarray:
    """The interleaved block as (n,) uint8: a view of the pointer's memory (bytes, an array,
    any buffer), as C is given its address. PyOpenGL passes an array that is not contiguous
    (a strided or broadcast view) as a contiguous copy: that copy is made here, refused
    (ResourceError) before it is allocated when it would not fit in memory."""
    if isinstance(pointer, (bytes, bytearray)):
        return np.frombuffer(pointer, np.uint8)
    if isinstance(pointer, np.ndarray):
        a = pointer
        if a.dtype.kind not in "biuf":
            raise GLArgumentError(f"glInterleavedArrays: pointer is {a.dtype} data; expected "
                                  "numbers")
        if not a.flags.c_contiguous:
            require_memory(a.size * a.itemsize, f"glInterleavedArrays (a contiguous copy of "
                           f"{a.size} numbers)", floor=SMALL_BYTES)
            a = np.ascontiguousarray(a)
    else:
        try:
            a = np.ascontiguousarray(client_memory(pointer, np.float32, "glInterleavedArrays",
                                                   "pointer"))
        except MemoryError:  # a sequence whose len() is larger than memory
            raise GLArgumentError(f"glInterleavedArrays: pointer is {type(pointer).__name__}, "
                                  "longer than memory") from None
    return a.reshape(-1).view(np.uint8)


def _at(block: np.ndarray, offset: int, dtype) -> np.ndarray:
    """The block's bytes from `offset` as `dtype` numbers, a view (whole numbers only)."""
    part = block[offset:]
    size = np.dtype(dtype).itemsize
    return part[:part.size // size * size].view(dtype)


_POINTERS = {int(C.GL_VERTEX_ARRAY_POINTER): int(C.GL_VERTEX_ARRAY),
             int(C.GL_NORMAL_ARRAY_POINTER): int(C.GL_NORMAL_ARRAY),
             int(C.GL_COLOR_ARRAY_POINTER): int(C.GL_COLOR_ARRAY),
             int(C.GL_TEXTURE_COORD_ARRAY_POINTER): int(C.GL_TEXTURE_COORD_ARRAY)}


@command(listable=False)
def glGetPointerv(ctx, pname, params=None):
    """The data bound by glVertexPointer, glNormalPointer, glColorPointer or
    glTexCoordPointer (None if none)."""
    if int(pname) not in _POINTERS:
        return None  # index, edge flag, fog, secondary colour: never kept
    return ctx.arrays[_POINTERS[int(pname)]].data
