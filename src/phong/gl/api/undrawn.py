"""The GL 1.x commands whose effect phong.gl does not draw: fog, stencil, clip planes,
textures, the accumulation buffer, selection and feedback, evaluators, pixel drawing, the
imaging subset, buffer objects and queries.

Each exists with GL's parameters (PyOpenGL's names, `phong.gl.api.names`), checks its
arguments' types and, where its first enum argument has a fixed set of values, GL's
GL_INVALID_ENUM; it changes nothing that is drawn, returns a value of the type GL returns
(0, GL_FALSE, zeros, names), and warns once per command and context (a PhongWarning) with
what the image loses. Commands that change nothing in GL either in phong.gl's RGBA,
single-buffered context (glIndex*, glDrawBuffer, glReadBuffer) are accepted in silence.
"""

from __future__ import annotations

import inspect
import re

import numpy as np

from phong.gl import constants as C
from phong.gl.api.command import _bad_enum, command, warn_once
from phong.gl.api.geometry import client_memory
from phong.gl.api.signatures import C_SIGNATURES
from phong.gl.context import GLArgumentError

_TEX = "textures are not applied by phong.gl; surfaces keep their untextured colour"
_PIXELS = "pixel rectangles are not drawn by phong.gl; the framebuffer is unchanged"
_IMAGING = "the imaging subset is not implemented by phong.gl; pixel transfers are unchanged"
_SELECT = ("selection and feedback are not implemented by phong.gl; glRenderMode reports "
           "no hits")
_BUFFERS = ("buffer objects are not implemented by phong.gl; arrays read from them are not "
            "drawn")
# (name pattern, what the command does in GL, what phong.gl loses or None, allowed between
# glBegin and glEnd)
GROUPS: list[tuple[str, str, str | None, bool]] = [
    (r"glFog[fi]v?$", "set a fog parameter (GL 2.1 §3.11)",
     "fog is not drawn by phong.gl; the image has no fog", False),
    (r"glFogCoord", "set the current fog coordinate (GL 2.1 §2.7)",
     "fog is not drawn by phong.gl; the image has no fog", True),
    (r"glFogCoordPointer", "define the fog coordinate array (GL 2.1 §2.8)",
     "fog is not drawn by phong.gl; the image has no fog", False),
    (r"glStencil|glClearStencil", "set the stencil test, its writes or its clear value "
     "(GL 2.1 §4.1.5)", "the stencil buffer is not kept by phong.gl; nothing is masked", False),
    (r"glAlphaFunc", "set the alpha test's function and reference (GL 2.1 §4.1.4)",
     "the alpha test is not implemented by phong.gl; no fragment is discarded", False),
    (r"glLogicOp", "set the colour logic operation (GL 2.1 §4.1.10)",
     "logic ops are not implemented by phong.gl; colours are written as they are", False),
    (r"glBlend(Color|Equation|FuncSeparate)", "set the blend colour, equation or factors "
     "(GL 2.1 §4.1.8)", "blending is not implemented by phong.gl; fragments replace the "
     "framebuffer's colour", False),
    (r"glClipPlane", "set user clip plane GL_CLIP_PLANEi, in eye coordinates (GL 2.1 "
     "§2.12)", "user clip planes are not applied by phong.gl; nothing is clipped by them",
     False),
    (r"glGetClipPlane", "the equation of user clip plane GL_CLIP_PLANEi, in eye "
     "coordinates (GL 2.1 §6.1.11)", None, False),
    (r"glLineStipple", "set the line stipple pattern (GL 2.1 §3.4.2)",
     "lines are not rasterized by phong.gl", False),
    (r"gl(Get)?PolygonStipple", "set or read the polygon stipple pattern (GL 2.1 §3.5.6)",
     "polygon stippling is not implemented by phong.gl; polygons are solid", False),
    (r"glPointParameter", "set a point parameter (GL 2.1 §3.3)",
     "points are not rasterized by phong.gl", False),
    (r"glSampleCoverage", "set the multisample coverage value (GL 2.1 §4.1.3)",
     "multisampling is not implemented by phong.gl; coverage is per pixel centre", False),
    (r"glSecondaryColor\d", "set the current secondary colour (GL 2.1 §2.7)",
     "the secondary colour is not applied by phong.gl (GL_COLOR_SUM)", True),
    (r"glSecondaryColorPointer", "define the secondary colour array (GL 2.1 §2.8)",
     "the secondary colour is not applied by phong.gl (GL_COLOR_SUM)", False),
    (r"glAccum|glClearAccum", "operate on the accumulation buffer or set its clear value "
     "(GL 2.1 §4.2.4)", "the accumulation buffer is not kept by phong.gl; the framebuffer is "
     "unchanged", False),
    (r"glRenderMode|glSelectBuffer|glFeedbackBuffer|glInitNames|glLoadName|glPushName"
     r"|glPopName|glPassThrough", "select, feed back or name primitives (GL 2.1 §5.2, §5.3)",
     _SELECT, False),
    (r"gl(Map|MapGrid)[12][fd]$|glGetMap", "define, or read, an evaluator's map or grid "
     "(GL 2.1 §5.1)", "evaluators are not drawn by phong.gl; the curve or surface is missing",
     False),
    (r"glEval(Coord|Point|Mesh)", "evaluate the enabled maps (GL 2.1 §5.1)",
     "evaluators are not drawn by phong.gl; the curve or surface is missing", True),
    (r"glDrawPixels|glBitmap|glCopyPixels", "draw or copy a pixel rectangle at the raster "
     "position (GL 2.1 §3.6, §3.7, §4.3.3)", _PIXELS, False),
    (r"glRasterPos|glWindowPos", "set the current raster position (GL 2.1 §2.13)",
     "the raster position serves only pixel rectangles, which phong.gl does not draw", False),
    (r"glPixel(Zoom|Transfer|Map)|glGetPixelMap", "set or read pixel zoom, transfer or maps "
     "(GL 2.1 §3.6.3)", _PIXELS, False),
    (r"gl(Get)?(ColorTable|ColorSubTable|CopyColorTable|CopyColorSubTable|Convolution"
     r"|CopyConvolution|SeparableFilter|Histogram|Minmax|ResetHistogram|ResetMinmax)"
     r"|glGetColorTable|glGetSeparableFilter|glInitImagingARB",
     "the imaging subset: colour tables, convolution, histogram, minmax (GL 2.1 §3.6.3)",
     _IMAGING, False),
    (r"gl(Compressed|Copy)?Tex(Sub)?Image|glGetTexImage|glGetCompressedTexImage",
     "specify, copy or read a texture image (GL 2.1 §3.8)", _TEX, False),
    (r"gl(Get)?Tex(Parameter|Env|Gen|LevelParameter)", "set or read a texture parameter, "
     "environment or coordinate generation (GL 2.1 §3.8, §2.11.4)", _TEX, False),
    (r"gl(Active|ClientActive)Texture|glPrioritizeTextures|glAreTexturesResident",
     "select a texture unit, or set or read textures' residence (GL 2.1 §3.8)", _TEX, False),
    (r"glMultiTexCoord", "set the current texture coordinates of a unit (GL 2.1 §2.7)",
     None, True),
    (r"glTexCoordPointer", "define the texture coordinate array (GL 2.1 §2.8)", _TEX, False),
    (r"gl(Gen|Delete|Is|Bind)Textures?$", "make, delete, test or bind texture names "
     "(GL 2.1 §3.8.12)", None, False),
    (r"gl(Gen|Delete|Is|Bind)Buffers?$|gl(Get)?Buffer|gl(Map|Unmap)Buffer",
     "make, bind, fill or read buffer objects (GL 2.1 §2.9)", _BUFFERS, False),
    (r"gl(Gen|Delete|Is|Begin|End)Quer(y|ies)|glGetQuery", "make, run or read occlusion "
     "queries (GL 2.1 §4.1.7)", "occlusion queries are not implemented by phong.gl; they "
     "count no samples", False),
    (r"glIndex(d|f|i|s|ub)v?$|glIndexMask|glClearIndex|glIndexPointer", "colour-index mode's "
     "current index, mask, clear value or array (GL 2.1 §2.7)", None, True),
    (r"gl(Draw|Read)Buffer$", "select the colour buffer drawn into or read from (GL 2.1 "
     "§4.2.1, §4.3.2); phong.gl's single buffer is front and back", None, False),
    (r"glEdgeFlagPointer", "define the edge flag array (GL 2.1 §2.8); edge flags only matter "
     "to polygons drawn as lines", None, False),
    (r"gluNurbs|gluNewNurbs|gluDeleteNurbs|gluBegin(Curve|Surface|Trim)"
     r"|gluEnd(Curve|Surface|Trim)|gluPwlCurve|gluLoadSamplingMatrices|gluGetNurbsProperty",
     "GLU NURBS curves and surfaces (GLU 1.3 §7)", "NURBS are not drawn by phong.gl; the "
     "curve or surface is missing", False),
    (r"gluTess|gluNewTess|gluDeleteTess|gluBeginPolygon|gluEndPolygon|gluNextContour"
     r"|gluGetTessProperty", "GLU polygon tessellation (GLU 1.3 §5)", "the tessellator is "
     "not implemented by phong.gl; tessellated polygons are not drawn", False),
    (r"gluBuild[123]DMipmap|gluScaleImage", "GLU image scaling and mipmap building (GLU 1.3 "
     "§3)", _TEX, False),
]
# the first enum argument's values, where GL checks them (GL_INVALID_ENUM otherwise)
_FUNCS = tuple(range(int(C.GL_NEVER), int(C.GL_ALWAYS) + 1))
_TARGETS = (int(C.GL_TEXTURE_1D), int(C.GL_TEXTURE_2D), int(C.GL_TEXTURE_3D),
            int(C.GL_TEXTURE_CUBE_MAP))
ENUMS: list[tuple[str, str, tuple[int, ...]]] = [
    (r"glFog[fi]v?$", "pname", tuple(int(getattr(C, n)) for n in (
        "GL_FOG_MODE", "GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END", "GL_FOG_INDEX",
        "GL_FOG_COLOR", "GL_FOG_COORD_SRC"))),
    (r"glStencilFunc|glAlphaFunc", "func", _FUNCS),
    (r"glStencilOp", "fail", tuple(int(getattr(C, n)) for n in (
        "GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT", "GL_INCR_WRAP",
        "GL_DECR_WRAP"))),
    (r"gl(Get)?ClipPlane", "plane", tuple(int(C.GL_CLIP_PLANE0) + i for i in range(6))),
    (r"glLogicOp", "opcode", tuple(range(int(C.GL_CLEAR), int(C.GL_SET) + 1))),
    (r"glAccum$", "op", tuple(int(getattr(C, n)) for n in (
        "GL_ACCUM", "GL_LOAD", "GL_RETURN", "GL_MULT", "GL_ADD"))),
    (r"glRenderMode", "mode", (int(C.GL_RENDER), int(C.GL_SELECT), int(C.GL_FEEDBACK))),
    (r"gl(Get)?TexParameter|glBindTexture", "target", _TARGETS),
    (r"gl(Get)?TexEnv", "target", (int(C.GL_TEXTURE_ENV), int(C.GL_TEXTURE_FILTER_CONTROL))),
    (r"gl(Get)?TexGen", "coord", (int(C.GL_S), int(C.GL_T), int(C.GL_R), int(C.GL_Q))),
]


def _group(name: str) -> tuple[str, str | None, bool] | None:
    for pattern, does, lost, in_begin in GROUPS:
        if re.match(pattern, name):
            return does, lost, in_begin
    return None


def _enums(name: str) -> tuple[str, tuple[int, ...]] | None:
    for pattern, what, values in ENUMS:
        if re.match(pattern, name):
            return what, values
    return None


def _names(ctx, kind: str, n) -> object:
    """glGen{Textures,Buffers,Queries}(n): n unused names, one as an int (PyOpenGL's)."""
    count = int(n)
    if count < 0:
        ctx.error(C.GL_INVALID_VALUE, f"glGen{kind}", f"n {count} < 0")
        return None
    used = ctx.other.setdefault(kind, set())
    first = max(used, default=0) + 1
    names = np.arange(first, first + count, dtype=np.uint32)
    used.update(int(k) for k in names)
    return names[0] if count == 1 else names


def _result(ctx, name: str, args: tuple):
    """What the command returns in GL, for the state phong.gl keeps (names) or zeros."""
    kind = re.sub(r"^gl(Gen|Delete|Is|Bind)", "", name)
    kind = {"Texture": "Textures", "Buffer": "Buffers", "Query": "Queries"}.get(kind, kind)
    if name.startswith("glGen") and kind in ("Textures", "Buffers", "Queries"):
        return _names(ctx, kind, args[0])
    if name.startswith("glIs"):
        used = ctx.other.get(kind, set())
        return C.GL_TRUE if int(args[0]) in used else C.GL_FALSE
    if name.startswith("glDelete") and kind in ("Textures", "Buffers", "Queries"):
        doomed = args[-1] if len(args) > 1 else args[0]
        ctx.other.get(kind, set()).difference_update(
            int(k) for k in np.asarray(doomed).reshape(-1))
        return None
    if name == "glClipPlane":
        eq = np.asarray(client_memory(args[1], np.float64, name, "equation"), np.float64)
        if eq.size < 4:
            raise GLArgumentError(f"{name}: equation holds {eq.size} numbers; expected 4")
        # stored in eye coordinates: p_eye = p · M^-1, M the modelview (GL 2.1 §2.12)
        with np.errstate(all="ignore"):
            m = ctx.modelview
            inv = np.linalg.inv(m) if np.isfinite(m).all() and np.linalg.det(m) != 0 else m
            ctx.other[int(args[0])] = tuple(float(c) for c in eq[:4] @ inv)
        return None
    if name == "glGetClipPlane":
        return np.array(ctx.other.get(int(args[0]), (0.0, 0.0, 0.0, 0.0)), dtype=np.float64)
    if name in ("glRenderMode",):
        return 0
    if name == "glGetPolygonStipple":
        return b"\xff" * 128
    if name in ("glAreTexturesResident", "glUnmapBuffer"):
        return C.GL_TRUE
    if name.startswith(("gluBuild", "gluScaleImage")):
        return 0  # GLU's success
    if name in ("gluNewTess", "gluNewNurbsRenderer"):
        return GLUobject(name[6:])
    if re.match(r"gl(u)?Get.*(iv|uiv|usv)$", name):
        return np.int32(0)
    if re.match(r"gl(u)?Get.*(fv|Property)$", name):
        return np.float32(0.0)
    if re.match(r"glGet.*dv$", name):
        return np.float64(0.0)
    return None


class GLUobject:
    """gluNewTess's or gluNewNurbsRenderer's object: kept, drawn nothing."""

    def __init__(self, kind: str):
        self.kind = kind


def _make(name: str) -> object:
    does, lost, in_begin = _group(name)  # type: ignore[misc]
    params, _ = C_SIGNATURES[name]
    enums = _enums(name)

    def f(ctx, *args):
        if enums is not None and args and int(args[0]) not in enums[1]:
            return _bad_enum(ctx, name, enums[0], args[0])
        if lost is not None:
            warn_once(ctx, name, lost)
        return _result(ctx, name, args)

    f.__name__ = f.__qualname__ = name
    shown = ", ".join(p for p in params)
    f.__doc__ = f"{name}({shown}): {does}" + (f"; {lost}" if lost else "")
    f.__signature__ = inspect.Signature(  # type: ignore[attr-defined]
        [inspect.Parameter(p, inspect.Parameter.POSITIONAL_OR_KEYWORD)
         for p in ["ctx", *params]])
    queries = name.startswith(("glGet", "glIs", "glGen", "glRenderMode", "gluGet", "gluNew"))
    return command(f, listable=not queries, in_begin=in_begin)


FUNCTIONS = {n: _make(n) for n in C_SIGNATURES if _group(n) is not None}
globals().update(FUNCTIONS)
