"""The plumbing of the GL commands: the `command` decorator and argument helpers.

Each GL function acts on the current `Context` (phong.gl.Context makes itself current), checks
its arguments as GL does, and records GL's error in the context (GL_INVALID_ENUM,
GL_INVALID_VALUE, GL_INVALID_OPERATION, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW) for
glGetError; nothing is raised, unless the context is strict.
"""

from __future__ import annotations

import functools
import inspect
import warnings

import numpy as np

from phong.errors import PhongWarning
from phong.gl import constants as C
from phong.gl.api.signatures import checker, pointers, positional
from phong.gl.context import Context, current

MAX_LIST_NESTING = 64
LIGHTS = tuple(int(C.GL_LIGHT0) + i for i in range(8))
FACES = (int(C.GL_FRONT), int(C.GL_BACK), int(C.GL_FRONT_AND_BACK))
INT_SCALE = 1.0 / 2147483647.0  # glLightiv/glMaterialiv colours: [-2^31, 2^31-1] -> [-1, 1]

def command(fn=None, *, listable: bool = True, in_begin: bool = False,
            attribute: bool = False):
    """Make `fn(ctx, *args)` a GL command on the current context.

    listable : recorded into a display list being compiled (glNewList)
    in_begin : allowed between glBegin and glEnd (else GL_INVALID_OPERATION)
    attribute : a current vertex attribute (glColor, glNormal, glTexCoord): between glBegin
        and glEnd of a list compiled with GL_COMPILE it is applied as well, so that the
        block's vertices keep it; glEnd then puts the attributes of glBegin's moment back
        (GL_COMPILE changes no state)
    """

    def wrap(f):
        name = f.__name__
        check = checker(name, positional(f, skip=1))
        if check is None:
            raise TypeError(f"{name} has no signature in phong.gl.api.signatures")
        copied = pointers(name) if listable else ()

        @functools.wraps(f)
        def call(*args):
            check(args)
            ctx = current()
            if listable and ctx.compiling is not None:
                # GL reads a pointer when it compiles the call: later edits of the caller's
                # array do not reach the list
                entries = ctx.lists[ctx.compiling[0]]
                entries.append((f, _snapshot(args, copied) if copied else args))
                if not attribute and ctx.begin_data is not None and \
                        ctx.begin_list_mark is not None:
                    # a glMaterial or glCallList between a compiled block's vertices: the
                    # block replays it before the vertex it came before (`_replay_block`)
                    ctx.begin_list_calls[len(entries) - 1] = len(ctx.begin_data)
                if ctx.compiling[1] == int(C.GL_COMPILE) and not (
                        attribute and ctx.begin_mode is not None):
                    return None
            if ctx.begin_mode is not None and not in_begin:
                ctx.error(C.GL_INVALID_OPERATION, name, "not allowed between glBegin and glEnd")
                return None
            return f(ctx, *args)

        call.gl_impl = f
        f.gl_attribute = attribute  # what a list records is f: glEnd reads this there
        # help() and inspect show GL's signature: the context is implicit, as in C
        sig = inspect.signature(f)
        call.__signature__ = sig.replace(parameters=list(sig.parameters.values())[1:])
        return call

    return wrap(fn) if fn is not None else wrap


def _snapshot(args: tuple, copied: tuple[tuple[int, int], ...]) -> tuple:
    """`args` with each pointer argument replaced by a copy of the numbers the command
    reads (at most n of them, in their own type), as a display list keeps them."""
    out = list(args)
    for i, n in copied:
        if i >= len(out):
            continue
        a = out[i]
        if type(a) is tuple and all(type(x) in (int, float) for x in a):
            continue  # immutable already
        try:
            v = a if isinstance(a, np.ndarray) else np.asarray(a)
        except (TypeError, ValueError, OverflowError, MemoryError):
            continue  # refused when the list runs, as by the call itself
        flat = v.reshape(-1) if v.flags.c_contiguous else v.flat
        out[i] = np.array(flat[:n]) if v.size > n else np.array(v)
    return tuple(out)


def uint32(v) -> int:
    """A GLuint/GLenum as the C side receives it from ctypes (which wraps, modulo 2^32)."""
    return int(v) & 0xFFFFFFFF


def int32(v) -> int:
    """A GLint/GLsizei as the C side receives it from ctypes (wrapped to [-2^31, 2^31))."""
    return (int(v) + 2**31) % 2**32 - 2**31


def leading(values, n: int) -> np.ndarray:
    """The first n numbers (or fewer, if it holds fewer) of a checked pointer argument, flat,
    as float64. Only those are converted, as C reads a pointer only as far as the command
    needs: a broadcast or strided view of billions of numbers costs nothing."""
    if isinstance(values, np.ndarray):
        if values.dtype.kind not in "biuf":  # complex, strings, objects: not GL's numbers
            raise TypeError(f"{values.dtype} data; expected real numbers")
        if values.size > n:
            values = values.reshape(-1)[:n] if values.flags.c_contiguous else values.flat[:n]
        return np.asarray(values, dtype=np.float64).reshape(-1)
    return np.asarray(values, dtype=np.float64).reshape(-1)[:n]


def real(v) -> float:
    """A checked GLfloat argument as a Python float (a one-element array, a NumPy scalar or
    an __index__ type is accepted as ctypes accepts it)."""
    return float(np.asarray(v).reshape(-1)[0]) if isinstance(v, np.ndarray) else float(v)


def _floats(values, n: int = 16) -> np.ndarray:
    """A parameter vector (glLightfv's params): its first n numbers, at most 16 by default
    (the most any GL 1.x parameter holds)."""
    return leading(values, n)


def _matrix(m) -> np.ndarray:
    """A GL matrix argument (16 values, column-major) as a 4x4 math matrix."""
    return leading(m, 16).reshape(4, 4).T.copy()


def _bad_enum(ctx: Context, call: str, what: str, value) -> None:
    shown = C.name_of(value) if isinstance(value, int) else repr(value)
    ctx.error(C.GL_INVALID_ENUM, call, f"{what} {shown}")



def warn_once(ctx: Context, call: str, what: str, key: str | None = None,
              stacklevel: int = 4) -> None:
    """A PhongWarning "call: what" saying what the image loses, once per command (or `key`,
    e.g. "glEnable(GL_FOG)") and context: a program that calls glFogf every frame hears it
    once, and every new Context (a new program, a test) hears it again.

    stacklevel : 4 points at the program's line when the command's implementation calls this
    """
    key = call if key is None else key
    if key in ctx.warned:
        return
    ctx.warned.add(key)
    warnings.warn(f"{call}: {what}", PhongWarning, stacklevel=stacklevel)
