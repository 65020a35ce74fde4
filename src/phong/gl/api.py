"""The OpenGL 1.x functions, with PyOpenGL's names and signatures.

Each function acts on the current `Context` (phong.gl.Context makes itself current), checks
its arguments as GL does, and records GL's error in the context (GL_INVALID_ENUM,
GL_INVALID_VALUE, GL_INVALID_OPERATION, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW) for
glGetError; nothing is raised, unless the context is strict.
"""

from __future__ import annotations

import functools
import warnings

import numpy as np

from phong.errors import PhongWarning
from phong.gl import constants as C
from phong.gl.context import Context, current

MAX_LIST_NESTING = 64
LIGHTS = tuple(int(C.GL_LIGHT0) + i for i in range(8))
FACES = (int(C.GL_FRONT), int(C.GL_BACK), int(C.GL_FRONT_AND_BACK))
INT_SCALE = 1.0 / 2147483647.0  # glLightiv/glMaterialiv colours: [-2^31, 2^31-1] -> [-1, 1]


# --------------------------------------------------------------------------- plumbing
def command(fn=None, *, listable: bool = True, in_begin: bool = False):
    """Make `fn(ctx, *args)` a GL command on the current context.

    listable : recorded into a display list being compiled (glNewList)
    in_begin : allowed between glBegin and glEnd (else GL_INVALID_OPERATION)
    """

    def wrap(f):
        name = f.__name__

        @functools.wraps(f)
        def call(*args):
            ctx = current()
            if listable and ctx.compiling is not None:
                ctx.lists[ctx.compiling[0]].append((f, args))
                if ctx.compiling[1] == int(C.GL_COMPILE):
                    return None
            if ctx.begin_mode is not None and not in_begin:
                ctx.error(C.GL_INVALID_OPERATION, name, "not allowed between glBegin and glEnd")
                return None
            return f(ctx, *args)

        call.gl_impl = f
        return call

    return wrap(fn) if fn is not None else wrap


def _floats(values, n: int | None = None) -> np.ndarray:
    a = np.asarray(values, dtype=np.float64).reshape(-1)
    return a if n is None else a[:n]


def _matrix(m) -> np.ndarray:
    """A GL matrix argument (16 values, column-major) as a 4x4 math matrix."""
    return np.asarray(m, dtype=np.float64).reshape(4, 4).T.copy()


def _bad_enum(ctx: Context, call: str, what: str, value) -> None:
    shown = C.name_of(value) if isinstance(value, int) else repr(value)
    ctx.error(C.GL_INVALID_ENUM, call, f"{what} {shown}")


# --------------------------------------------------------------------------- state
CAPS = {int(c) for c in (C.GL_LIGHTING, C.GL_DEPTH_TEST, C.GL_CULL_FACE, C.GL_NORMALIZE,
                         C.GL_RESCALE_NORMAL, C.GL_COLOR_MATERIAL, C.GL_BLEND, C.GL_TEXTURE_2D,
                         C.GL_FOG, C.GL_ALPHA_TEST, C.GL_SCISSOR_TEST, C.GL_STENCIL_TEST,
                         C.GL_DITHER, C.GL_LINE_SMOOTH, C.GL_POLYGON_SMOOTH, C.GL_POINT_SMOOTH,
                         C.GL_MULTISAMPLE, C.GL_POLYGON_OFFSET_FILL, C.GL_AUTO_NORMAL)}
CAPS |= set(LIGHTS)
UNDRAWN = {int(C.GL_BLEND): "blending", int(C.GL_TEXTURE_2D): "texturing", int(C.GL_FOG): "fog",
           int(C.GL_ALPHA_TEST): "the alpha test", int(C.GL_SCISSOR_TEST): "the scissor test",
           int(C.GL_STENCIL_TEST): "the stencil test",
           int(C.GL_POLYGON_OFFSET_FILL): "polygon offset"}


def _set_cap(ctx: Context, cap, on: bool, call: str) -> None:
    cap = int(cap)
    if cap not in CAPS:
        _bad_enum(ctx, call, "capability", cap)
        return
    if on and cap in UNDRAWN:
        warnings.warn(f"{call}({C.name_of(cap)}): {UNDRAWN[cap]} is not implemented by phong.gl "
                      "and is ignored", PhongWarning, stacklevel=3)
    if cap in LIGHTS:
        ctx.lights[cap - LIGHTS[0]].enabled = on
    if on:
        ctx.enabled.add(cap)
    else:
        ctx.enabled.discard(cap)


@command
def glEnable(ctx, cap):
    _set_cap(ctx, cap, True, "glEnable")


@command
def glDisable(ctx, cap):
    _set_cap(ctx, cap, False, "glDisable")


@command(listable=False)
def glIsEnabled(ctx, cap):
    if int(cap) not in CAPS:
        _bad_enum(ctx, "glIsEnabled", "capability", cap)
        return C.GL_FALSE
    return C.GL_TRUE if ctx.is_enabled(cap) else C.GL_FALSE


@command
def glShadeModel(ctx, mode):
    if int(mode) not in (int(C.GL_FLAT), int(C.GL_SMOOTH)):
        return _bad_enum(ctx, "glShadeModel", "mode", mode)
    ctx.shade_model = int(mode)


@command
def glCullFace(ctx, mode):
    if int(mode) not in FACES:
        return _bad_enum(ctx, "glCullFace", "mode", mode)
    ctx.cull_face_mode = int(mode)


@command
def glFrontFace(ctx, mode):
    if int(mode) not in (int(C.GL_CW), int(C.GL_CCW)):
        return _bad_enum(ctx, "glFrontFace", "mode", mode)
    ctx.front_face = int(mode)


@command
def glDepthFunc(ctx, func):
    if not int(C.GL_NEVER) <= int(func) <= int(C.GL_ALWAYS):
        return _bad_enum(ctx, "glDepthFunc", "func", func)
    ctx.depth_func = int(func)


@command
def glDepthMask(ctx, flag):
    ctx.depth_mask = bool(flag)


@command
def glClearColor(ctx, red, green, blue, alpha):
    ctx.clear_color = np.clip(np.array([red, green, blue, alpha], dtype=np.float64), 0.0, 1.0)


@command
def glClearDepth(ctx, depth):
    ctx.clear_depth = min(max(float(depth), 0.0), 1.0)


glClearDepthf = glClearDepth


@command
def glClear(ctx, mask):
    allowed = (int(C.GL_COLOR_BUFFER_BIT) | int(C.GL_DEPTH_BUFFER_BIT)
               | int(C.GL_STENCIL_BUFFER_BIT) | int(C.GL_ACCUM_BUFFER_BIT))
    if int(mask) & ~allowed:
        ctx.error(C.GL_INVALID_VALUE, "glClear", f"mask {int(mask):#x} has unknown bits")
        return
    ctx.clear(int(mask))


@command
def glViewport(ctx, x, y, width, height):
    if width < 0 or height < 0:
        ctx.error(C.GL_INVALID_VALUE, "glViewport", f"negative size {width}x{height}")
        return
    ctx.viewport = (int(x), int(y), int(width), int(height))


@command(listable=False, in_begin=True)
def glGetError(ctx):
    if ctx.begin_mode is not None:
        ctx.error(C.GL_INVALID_OPERATION, "glGetError", "not allowed between glBegin and glEnd")
    code, ctx.error_flag = ctx.error_flag, 0
    return int(code)


@command(listable=False)
def glGetString(ctx, name):
    strings = {int(C.GL_VENDOR): b"phong", int(C.GL_RENDERER): b"phong.gl (numba, CPU)",
               int(C.GL_VERSION): b"1.5 phong.gl", int(C.GL_EXTENSIONS): b""}
    if int(name) not in strings:
        return _bad_enum(ctx, "glGetString", "name", name)
    return strings[int(name)]


@command(listable=False)
def glFinish(ctx):
    ctx.flush()


@command(listable=False)
def glFlush(ctx):
    ctx.flush()


@command
def glHint(ctx, target, mode):
    if int(mode) not in (int(C.GL_DONT_CARE), int(C.GL_FASTEST), int(C.GL_NICEST)):
        _bad_enum(ctx, "glHint", "mode", mode)


def _get(ctx: Context, pname: int, call: str):
    """The value of a state variable as a float64 array (matrices column-major)."""
    p = int(pname)
    m = {int(C.GL_MODELVIEW_MATRIX): int(C.GL_MODELVIEW),
         int(C.GL_PROJECTION_MATRIX): int(C.GL_PROJECTION),
         int(C.GL_TEXTURE_MATRIX): int(C.GL_TEXTURE)}
    if p in m:
        return ctx.stacks[m[p]][-1].T.copy()  # column-major, as GL returns it
    depths = {int(C.GL_MODELVIEW_STACK_DEPTH): int(C.GL_MODELVIEW),
              int(C.GL_PROJECTION_STACK_DEPTH): int(C.GL_PROJECTION),
              int(C.GL_TEXTURE_STACK_DEPTH): int(C.GL_TEXTURE)}
    if p in depths:
        return np.array([len(ctx.stacks[depths[p]])], dtype=np.float64)
    limits = {int(C.GL_MAX_MODELVIEW_STACK_DEPTH): int(C.GL_MODELVIEW),
              int(C.GL_MAX_PROJECTION_STACK_DEPTH): int(C.GL_PROJECTION),
              int(C.GL_MAX_TEXTURE_STACK_DEPTH): int(C.GL_TEXTURE)}
    if p in limits:
        return np.array([ctx.stack_limits[limits[p]]], dtype=np.float64)
    lm = ctx.light_model
    table = {
        int(C.GL_VIEWPORT): ctx.viewport,
        int(C.GL_MAX_LIGHTS): (len(ctx.lights),),
        int(C.GL_MAX_LIST_NESTING): (MAX_LIST_NESTING,),
        int(C.GL_MAX_VIEWPORT_DIMS): (16384, 16384),
        int(C.GL_MATRIX_MODE): (ctx.matrix_mode,),
        int(C.GL_SHADE_MODEL): (ctx.shade_model,),
        int(C.GL_CULL_FACE_MODE): (ctx.cull_face_mode,),
        int(C.GL_FRONT_FACE): (ctx.front_face,),
        int(C.GL_DEPTH_FUNC): (ctx.depth_func,),
        int(C.GL_DEPTH_WRITEMASK): (int(ctx.depth_mask),),
        int(C.GL_DEPTH_CLEAR_VALUE): (ctx.clear_depth,),
        int(C.GL_COLOR_CLEAR_VALUE): tuple(ctx.clear_color),
        int(C.GL_CURRENT_COLOR): tuple(ctx.current_color),
        int(C.GL_CURRENT_NORMAL): tuple(ctx.current_normal),
        int(C.GL_LIGHT_MODEL_AMBIENT): tuple(lm.ambient),
        int(C.GL_LIGHT_MODEL_LOCAL_VIEWER): (int(lm.local_viewer),),
        int(C.GL_LIGHT_MODEL_TWO_SIDE): (int(lm.two_side),),
        int(C.GL_LIGHT_MODEL_COLOR_CONTROL): (int(C.GL_SEPARATE_SPECULAR_COLOR)
                                              if lm.separate_specular
                                              else int(C.GL_SINGLE_COLOR),),
        int(C.GL_COLOR_MATERIAL_FACE): (ctx.color_material_face,),
        int(C.GL_COLOR_MATERIAL_PARAMETER): (ctx.color_material_mode,),
        int(C.GL_LIST_INDEX): (ctx.compiling[0] if ctx.compiling else 0,),
        int(C.GL_LIST_MODE): (ctx.compiling[1] if ctx.compiling else 0,),
    }
    if p in table:
        return np.array(table[p], dtype=np.float64)
    if p in CAPS:
        return np.array([float(ctx.is_enabled(p))])
    _bad_enum(ctx, call, "pname", pname)
    return None


def _shaped(a: np.ndarray | None, dtype):
    """PyOpenGL's shapes: a 4x4 array for matrices, a numpy scalar for one value."""
    if a is None:
        return None
    if a.size == 16:
        return a.reshape(4, 4).astype(dtype)
    if a.size == 1:
        return dtype(a[0])
    return a.astype(dtype)


@command(listable=False)
def glGetFloatv(ctx, pname):
    return _shaped(_get(ctx, pname, "glGetFloatv"), np.float32)


@command(listable=False)
def glGetDoublev(ctx, pname):
    return _shaped(_get(ctx, pname, "glGetDoublev"), np.float64)


@command(listable=False)
def glGetIntegerv(ctx, pname):
    a = _get(ctx, pname, "glGetIntegerv")
    if a is not None and int(pname) in (int(C.GL_COLOR_CLEAR_VALUE),
                                        int(C.GL_LIGHT_MODEL_AMBIENT)):
        a = np.floor(a / INT_SCALE)  # colours map [0, 1] to [0, 2^31 - 1]
    return _shaped(None if a is None else np.round(a), np.int32)


@command(listable=False)
def glGetBooleanv(ctx, pname):
    a = _get(ctx, pname, "glGetBooleanv")
    return _shaped(None if a is None else (a != 0), np.uint8)


glGetFloat = glGetFloatv
glGetDouble = glGetDoublev
glGetInteger = glGetIntegerv
glGetBoolean = glGetBooleanv
