"""glEnable / glDisable and the calls that set how primitives are drawn: glShadeModel,
glCullFace, glFrontFace, glDepthFunc, glDepthMask, glDepthRange, glViewport, glScissor,
glPolygonOffset, glHint."""

from __future__ import annotations

from phong.gl import constants as C
from phong.gl.api.command import FACES, LIGHTS, _bad_enum, command, warn_once
from phong.gl.context import Context
from phong.gl.state import MAX_VIEWPORT_DIMS

CAPS = {int(c) for c in (C.GL_LIGHTING, C.GL_DEPTH_TEST, C.GL_CULL_FACE, C.GL_NORMALIZE,
                         C.GL_RESCALE_NORMAL, C.GL_COLOR_MATERIAL, C.GL_BLEND, C.GL_TEXTURE_2D,
                         C.GL_FOG, C.GL_ALPHA_TEST, C.GL_SCISSOR_TEST, C.GL_STENCIL_TEST,
                         C.GL_DITHER, C.GL_LINE_SMOOTH, C.GL_POLYGON_SMOOTH, C.GL_POINT_SMOOTH,
                         C.GL_MULTISAMPLE, C.GL_POLYGON_OFFSET_FILL, C.GL_AUTO_NORMAL,
                         C.GL_POLYGON_OFFSET_LINE, C.GL_POLYGON_OFFSET_POINT, C.GL_TEXTURE_1D,
                         C.GL_TEXTURE_3D, C.GL_TEXTURE_CUBE_MAP, C.GL_LINE_STIPPLE,
                         C.GL_POLYGON_STIPPLE, C.GL_COLOR_LOGIC_OP, C.GL_INDEX_LOGIC_OP,
                         C.GL_TEXTURE_GEN_S, C.GL_TEXTURE_GEN_T, C.GL_TEXTURE_GEN_R,
                         C.GL_TEXTURE_GEN_Q, C.GL_SAMPLE_ALPHA_TO_COVERAGE,
                         C.GL_SAMPLE_ALPHA_TO_ONE, C.GL_SAMPLE_COVERAGE, C.GL_COLOR_SUM,
                         C.GL_MAP1_COLOR_4, C.GL_MAP1_INDEX, C.GL_MAP1_NORMAL,
                         C.GL_MAP1_TEXTURE_COORD_1, C.GL_MAP1_TEXTURE_COORD_2,
                         C.GL_MAP1_TEXTURE_COORD_3, C.GL_MAP1_TEXTURE_COORD_4,
                         C.GL_MAP1_VERTEX_3, C.GL_MAP1_VERTEX_4, C.GL_MAP2_COLOR_4,
                         C.GL_MAP2_INDEX, C.GL_MAP2_NORMAL, C.GL_MAP2_TEXTURE_COORD_1,
                         C.GL_MAP2_TEXTURE_COORD_2, C.GL_MAP2_TEXTURE_COORD_3,
                         C.GL_MAP2_TEXTURE_COORD_4, C.GL_MAP2_VERTEX_3, C.GL_MAP2_VERTEX_4)}
CAPS |= set(LIGHTS)
CLIP_PLANES = tuple(int(C.GL_CLIP_PLANE0) + i for i in range(6))
CAPS |= set(CLIP_PLANES)
_MAPS = "evaluators are not drawn by phong.gl; the curve or surface is missing"
UNDRAWN = {int(C.GL_BLEND): "blending", int(C.GL_FOG): "fog",
           int(C.GL_ALPHA_TEST): "the alpha test", int(C.GL_STENCIL_TEST): "the stencil test",
           int(C.GL_TEXTURE_1D): "1D texturing", int(C.GL_TEXTURE_3D): "3D texturing",
           int(C.GL_POLYGON_STIPPLE): "polygon stippling",
           int(C.GL_LINE_SMOOTH): "antialiased lines (they are drawn aliased)",
           int(C.GL_POINT_SMOOTH): "antialiased points (they are drawn as squares)",
           int(C.GL_COLOR_LOGIC_OP): "the logic op", int(C.GL_COLOR_SUM): "the colour sum",
           int(C.GL_SAMPLE_ALPHA_TO_COVERAGE): "multisample coverage",
           int(C.GL_SAMPLE_COVERAGE): "multisample coverage",
           **{p: "user clip planes" for p in CLIP_PLANES}}


def _set_cap(ctx: Context, cap, on: bool, call: str) -> None:
    cap = int(cap)
    if cap not in CAPS:
        _bad_enum(ctx, call, "capability", cap)
        return
    if on and cap in UNDRAWN:
        warn_once(ctx, f"{call}({C.name_of(cap)})", f"{UNDRAWN[cap]} is not implemented by "
                  "phong.gl and is ignored", stacklevel=5)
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



@command
def glDepthRange(ctx, n, f):
    """Window z = n + (f - n)(z_ndc + 1)/2 (GL 2.1 §2.11.1); n and f clamped to [0, 1]."""
    ctx.depth_range = (float(min(max(float(n), 0.0), 1.0)), float(min(max(float(f), 0.0), 1.0)))


@command
def glScissor(ctx, x, y, width, height):
    if width < 0 or height < 0:
        return ctx.error(C.GL_INVALID_VALUE, "glScissor", f"negative size {width}x{height}")
    ctx.scissor = (int(x), int(y), int(width), int(height))


@command
def glPolygonOffset(ctx, factor, units):
    """o = m·factor + r·units is added to each fragment's depth of polygons drawn with
    GL_POLYGON_OFFSET_FILL on (GL 2.1 §3.5.5; `phong.raster.state` says what r is)."""
    ctx.polygon_offset = (float(factor), float(units))
