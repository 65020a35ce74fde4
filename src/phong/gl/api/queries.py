"""State queries: glGetError, glGetString, glIsEnabled, glGet{Float,Double,Integer,Boolean}v."""

from __future__ import annotations

import numpy as np

from phong.gl import constants as C
from phong.gl.api.attrib import MAX_ATTRIB_STACK_DEPTH
from phong.gl.api.command import INT_SCALE, MAX_LIST_NESTING, _bad_enum, command
from phong.gl.api.modes import CAPS
from phong.gl.api.pixels import raster
from phong.gl.context import Context
from phong.gl.lines import MAX_WIDTH
from phong.gl.state import MAX_VIEWPORT_DIMS


@command(listable=False)
def glIsEnabled(ctx, cap):
    if int(cap) not in CAPS:
        _bad_enum(ctx, "glIsEnabled", "capability", cap)
        return C.GL_FALSE
    return C.GL_TRUE if ctx.is_enabled(cap) else C.GL_FALSE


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
        int(C.GL_MAX_VIEWPORT_DIMS): (MAX_VIEWPORT_DIMS, MAX_VIEWPORT_DIMS),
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
        int(C.GL_LIST_BASE): (ctx.list_base,),
        int(C.GL_POLYGON_OFFSET_FACTOR): (ctx.polygon_offset[0],),
        int(C.GL_POLYGON_OFFSET_UNITS): (ctx.polygon_offset[1],),
        int(C.GL_DEPTH_RANGE): ctx.depth_range,
        int(C.GL_SCISSOR_BOX): ctx.scissor,
        int(C.GL_POLYGON_MODE): ctx.polygon_mode,
        int(C.GL_CURRENT_RASTER_POSITION): (raster(ctx).x, raster(ctx).y, raster(ctx).z, 1.0),
        int(C.GL_CURRENT_RASTER_POSITION_VALID): (int(raster(ctx).valid),),
        int(C.GL_CURRENT_RASTER_COLOR): raster(ctx).color,
        int(C.GL_LINE_WIDTH): (ctx.line_width,),
        int(C.GL_LINE_STIPPLE_REPEAT): (ctx.line_stipple[0],),
        int(C.GL_LINE_STIPPLE_PATTERN): (ctx.line_stipple[1],),
        int(C.GL_POINT_SIZE): (ctx.point_size,),
        int(C.GL_ALIASED_LINE_WIDTH_RANGE): (1.0, MAX_WIDTH),
        int(C.GL_ALIASED_POINT_SIZE_RANGE): (1.0, MAX_WIDTH),
        int(C.GL_COLOR_WRITEMASK): ctx.other.get(int(C.GL_COLOR_WRITEMASK), (1, 1, 1, 1)),
        int(C.GL_ATTRIB_STACK_DEPTH): (len(ctx.other.get("attrib stack", ())),),
        int(C.GL_CLIENT_ATTRIB_STACK_DEPTH): (len(ctx.other.get("client attrib stack", ())),),
        int(C.GL_MAX_ATTRIB_STACK_DEPTH): (MAX_ATTRIB_STACK_DEPTH,),
        int(C.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH): (MAX_ATTRIB_STACK_DEPTH,),
        int(C.GL_MAX_CLIP_PLANES): (8,),  # Mesa's (phong.gl applies none)
        int(C.GL_RED_BITS): (8,), int(C.GL_GREEN_BITS): (8,), int(C.GL_BLUE_BITS): (8,),
        int(C.GL_ALPHA_BITS): (8,), int(C.GL_DEPTH_BITS): (24,), int(C.GL_STENCIL_BITS): (0,),
        int(C.GL_DOUBLEBUFFER): (0,), int(C.GL_RGBA_MODE): (1,),
        int(C.GL_RENDER_MODE): (int(C.GL_RENDER),),
    }
    if p in table:
        return np.array(table[p], dtype=np.float64)
    if p in CAPS:
        return np.array([float(ctx.is_enabled(p))])
    from phong.gl.api.textures import texture_query

    texturing = texture_query(ctx, p)
    if texturing is not None:
        return np.array(texturing, dtype=np.float64)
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
