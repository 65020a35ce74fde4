"""Display lists: glNewList ... glEndList record commands, glCallList replays them.

A glBegin/glEnd block or a draw call is kept as arrays (client arrays are dereferenced when
the list is compiled), so replaying it costs one submission per block. Names are GLuints
(wrapped modulo 2^32 as ctypes passes them); the names glGenLists reserves are kept as
[first, end) blocks, so reserving or deleting two billion names costs no memory and no time.
"""

from __future__ import annotations

import numpy as np

from phong.gl import constants as C
from phong.gl.api.command import MAX_LIST_NESTING, _bad_enum, command, int32, uint32
from phong.gl.api.geometry import client_memory
from phong.gl.context import GLArgumentError
from phong.raster.request import SMALL_BYTES, require_memory

# bytes per name glCallLists reads: the pointer's number, its type's, its int64 and key
CALL_BYTES_PER_NAME = 32
MAX_KEY = 2**32 - 2  # Mesa's hash: ~0 - 1; its search for a free block stops before it
# glCallLists' types (GL 2.1 §5.4): how the names are read from client memory
CALL_TYPES = {int(C.GL_BYTE): (np.int8, 1), int(C.GL_UNSIGNED_BYTE): (np.uint8, 1),
              int(C.GL_SHORT): (np.int16, 1), int(C.GL_UNSIGNED_SHORT): (np.uint16, 1),
              int(C.GL_INT): (np.int32, 1), int(C.GL_UNSIGNED_INT): (np.uint32, 1),
              int(C.GL_FLOAT): (np.float32, 1), int(C.GL_2_BYTES): (np.uint8, 2),
              int(C.GL_3_BYTES): (np.uint8, 3), int(C.GL_4_BYTES): (np.uint8, 4)}


def _is_list(ctx, name: int) -> bool:
    return name in ctx.lists or any(a <= name < b for a, b in ctx.reserved_lists)


def _free_block(ctx, count: int) -> int:
    """The first of `count` unused consecutive names, or 0 if there is none, as Mesa's
    _mesa_HashFindFreeKeyBlock finds it: past the largest name ever used while there is
    room, else the lowest free block below its largest key."""
    if MAX_KEY - count > ctx.max_list_name:
        return ctx.max_list_name + 1
    used = sorted([(k, k + 1) for k in ctx.lists] + ctx.reserved_lists)
    first = 1
    for a, b in used:
        if a - first >= count:
            break
        first = max(first, b)
    return first if first + count <= MAX_KEY else 0


def _used(ctx, last: int) -> None:
    ctx.max_list_name = max(ctx.max_list_name, last)


@command(listable=False)
def glGenLists(ctx, range):
    """`range` consecutive unused names, reserved (glIsList is true for them); 0 if none."""
    count = int32(range)
    if count < 0:
        ctx.error(C.GL_INVALID_VALUE, "glGenLists", f"range {count} < 0")
        return 0
    if count == 0:
        return 0
    first = _free_block(ctx, count)
    if first:
        ctx.reserved_lists.append((first, first + count))
        _used(ctx, first + count - 1)
    return first


@command(listable=False)
def glNewList(ctx, list, mode):
    name = uint32(list)
    if name == 0:
        return ctx.error(C.GL_INVALID_VALUE, "glNewList", "list 0")
    if uint32(mode) not in (int(C.GL_COMPILE), int(C.GL_COMPILE_AND_EXECUTE)):
        return _bad_enum(ctx, "glNewList", "mode", mode)
    if ctx.compiling is not None:
        return ctx.error(C.GL_INVALID_OPERATION, "glNewList", "already compiling a list")
    ctx.compiling = (name, uint32(mode))
    ctx.lists[name] = []
    _used(ctx, name)


@command(listable=False)
def glEndList(ctx):
    if ctx.compiling is None:
        return ctx.error(C.GL_INVALID_OPERATION, "glEndList", "no glNewList before it")
    ctx.compiling = None


def _call_list(ctx, name: int) -> None:
    commands = ctx.lists.get(name)
    if not commands or ctx.list_depth >= MAX_LIST_NESTING:
        return
    ctx.list_depth += 1
    try:
        for f, args in commands:
            f(ctx, *args)
    finally:
        ctx.list_depth -= 1


@command(in_begin=True)
def glCallList(ctx, list):
    _call_list(ctx, uint32(list))


@command(in_begin=True)
def glCallLists(ctx, n, type, lists):  # the C form; the public glCallLists is below
    """Call n lists, their names read from `lists` as `type` (GL_2_BYTES: big-endian pairs
    of unsigned bytes, ...) plus glListBase's offset, as Mesa's translate_id reads them.
    Fewer than n names given: GL_INVALID_OPERATION, nothing called (C would read past the
    array).

    The base is read once, before the first list runs, as Mesa's _mesa_CallLists (dlist.c)
    reads it: a called list's glListBase sets the base of the next glCallLists. GL calls
    every name; those that are no list (or an empty one) do nothing, so they are dropped at
    once, vectorised: a broadcast array of two billion names that are not lists costs what
    reading them costs. Names that would not fit in memory are a ResourceError first."""
    count = int32(n)
    if count < 0:
        return ctx.error(C.GL_INVALID_VALUE, "glCallLists", f"n {count} < 0")
    if count == 0 or lists is None:
        return
    kind = CALL_TYPES.get(uint32(type))
    if kind is None:
        return _bad_enum(ctx, "glCallLists", "type", type)
    dtype, width = kind
    live = np.fromiter((k for k, v in ctx.lists.items() if v), np.int64)
    if live.size == 0 and isinstance(lists, np.ndarray) and lists.dtype.kind in "biuf":
        held = lists.size  # nothing to call: the array's size is all GL's check needs
    else:
        require_memory(count * width * CALL_BYTES_PER_NAME, f"glCallLists({count})",
                       floor=SMALL_BYTES)
        try:
            raw = client_memory(lists, dtype, "glCallLists", "lists", count * width)
        except MemoryError:  # a sequence whose len() is larger than memory
            raise _longer_than_memory(lists) from None
        held = raw.size
    if held < count * width:
        return ctx.error(C.GL_INVALID_OPERATION, "glCallLists",
                         f"lists holds {held // width} names; n is {count}")
    if live.size == 0:
        return
    with np.errstate(all="ignore"):
        values = raw[:count * width].astype(dtype, copy=False)
        if width > 1:
            digits = values.astype(np.int64).reshape(count, width)
            names = digits @ (256 ** np.arange(width - 1, -1, -1, dtype=np.int64))
        elif values.dtype.kind == "f":  # (GLint) of a float truncates; nan or inf: none
            values = values.astype(np.float64)
            names = np.trunc(values[np.isfinite(values) & (np.abs(values) < 2.0**31)])
            names = names.astype(np.int64)
        else:
            names = values
        # base + name in GLuint arithmetic (modulo 2^32), as C adds them
        keys = names.astype(np.uint32) + np.uint32(ctx.list_base)
    for k in keys[np.isin(keys, live.astype(np.uint32))].tolist():
        _call_list(ctx, k)


def _longer_than_memory(lists) -> GLArgumentError:
    return GLArgumentError(f"glCallLists: lists is {type(lists).__name__}, longer than memory")


_call_lists = glCallLists


def glCallLists(*args):  # type: ignore[no-redef]  # noqa: F811 (PyOpenGL's forms, over C's)
    """glCallLists(n, type, lists), or PyOpenGL's glCallLists(lists): bytes are
    GL_UNSIGNED_BYTE names, anything else an array of GLuint names, as many as it holds
    (wrapped to a GLsizei, as PyOpenGL passes its size through ctypes)."""
    if len(args) != 1:
        return _call_lists(*args)
    lists = args[0]
    if isinstance(lists, (bytes, bytearray)):
        return _call_lists(len(lists), C.GL_UNSIGNED_BYTE, lists)
    if not isinstance(lists, np.ndarray):
        try:
            lists = client_memory(lists, np.uint32, "glCallLists", "lists")
        except MemoryError:  # a sequence whose len() is larger than memory
            raise _longer_than_memory(lists) from None
    return _call_lists(int32(lists.size), C.GL_UNSIGNED_INT, lists)


glCallLists.gl_impl = _call_lists.gl_impl


@command
def glListBase(ctx, base):
    ctx.list_base = uint32(base)


@command(listable=False)
def glDeleteLists(ctx, list, range):
    count = int32(range)
    if count < 0:
        return ctx.error(C.GL_INVALID_VALUE, "glDeleteLists", f"range {count} < 0")
    first = uint32(list)
    end = first + count
    for k in [k for k in ctx.lists if first <= k < end]:
        del ctx.lists[k]
    kept = []
    for a, b in ctx.reserved_lists:  # cut [first, end) out of each reserved block
        if a < first:
            kept.append((a, min(b, first)))
        if b > end:
            kept.append((max(a, end), b))
    ctx.reserved_lists = [(a, b) for a, b in kept if a < b]


@command(listable=False)
def glIsList(ctx, list):
    name = uint32(list)
    return C.GL_TRUE if name and _is_list(ctx, name) else C.GL_FALSE
