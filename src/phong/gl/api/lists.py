"""Display lists: glNewList ... glEndList record commands, glCallList replays them.

A glBegin/glEnd block or a draw call is kept as arrays (client arrays are dereferenced when
the list is compiled), so replaying it costs one submission per block.
"""

from __future__ import annotations

import numpy as np

from phong.gl import constants as C
from phong.gl.api.command import MAX_LIST_NESTING, _bad_enum, command


@command(listable=False)
def glGenLists(ctx, range):
    if range < 0:
        ctx.error(C.GL_INVALID_VALUE, "glGenLists", f"range {range} < 0")
        return 0
    if range == 0:
        return 0
    first = 1
    while any(first + k in ctx.lists for k in np.arange(range)):
        first += 1
    for k in np.arange(range):
        ctx.lists[int(first + k)] = []
    return first


@command(listable=False)
def glNewList(ctx, list, mode):
    if list == 0:
        return ctx.error(C.GL_INVALID_VALUE, "glNewList", "list 0")
    if int(mode) not in (int(C.GL_COMPILE), int(C.GL_COMPILE_AND_EXECUTE)):
        return _bad_enum(ctx, "glNewList", "mode", mode)
    if ctx.compiling is not None:
        return ctx.error(C.GL_INVALID_OPERATION, "glNewList", "already compiling a list")
    ctx.compiling = (int(list), int(mode))
    ctx.lists[int(list)] = []


@command(listable=False)
def glEndList(ctx):
    if ctx.compiling is None:
        return ctx.error(C.GL_INVALID_OPERATION, "glEndList", "no glNewList before it")
    ctx.compiling = None


def _call_list(ctx, list) -> None:
    commands = ctx.lists.get(int(list))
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
    _call_list(ctx, list)


@command(in_begin=True)
def glCallLists(ctx, n, type, lists):
    for k in np.asarray(lists).reshape(-1)[:int(n)]:
        _call_list(ctx, int(k))


@command(listable=False)
def glDeleteLists(ctx, list, range):
    if range < 0:
        return ctx.error(C.GL_INVALID_VALUE, "glDeleteLists", f"range {range} < 0")
    for k in np.arange(range):
        ctx.lists.pop(int(list + k), None)


@command(listable=False)
def glIsList(ctx, list):
    return C.GL_TRUE if int(list) in ctx.lists else C.GL_FALSE
