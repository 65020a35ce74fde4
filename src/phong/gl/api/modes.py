"""glEnable / glDisable and the calls that set how primitives are drawn: glShadeModel,
glCullFace, glFrontFace, glDepthFunc, glDepthMask, glViewport, glHint."""

from __future__ import annotations

import warnings

from phong.errors import PhongWarning
from phong.gl import constants as C
from phong.gl.api.command import FACES, LIGHTS, _bad_enum, command
from phong.gl.context import Context
from phong.gl.state import MAX_VIEWPORT_DIMS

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
        ctx.lighting_changed()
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
def glViewport(ctx, x, y, width, height):
    if width < 0 or height < 0:
        ctx.error(C.GL_INVALID_VALUE, "glViewport", f"negative size {width}x{height}")
        return
    # GL 2.1 §2.11.1: width and height are clamped to GL_MAX_VIEWPORT_DIMS; Mesa clamps x
    # and y to its viewport bounds range as well (llvmpipe: [-32768, 32767])
    m = MAX_VIEWPORT_DIMS
    ctx.viewport = (min(max(int(x), -32768), 32767), min(max(int(y), -32768), 32767),
                    min(int(width), m), min(int(height), m))


@command
def glHint(ctx, target, mode):
    if int(mode) not in (int(C.GL_DONT_CARE), int(C.GL_FASTEST), int(C.GL_NICEST)):
        _bad_enum(ctx, "glHint", "mode", mode)

