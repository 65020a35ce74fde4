"""The GL 1.x commands whose effect phong.gl does not draw: fog, stencil, clip planes,
textures other than 2D ones and cube maps (1D, 3D, copied and compressed images, multitexture),
the accumulation buffer, selection and feedback, evaluators, pixel drawing, the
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
from dataclasses import dataclass, field

import numpy as np

from phong.gl import constants as C
from phong.gl.api.command import _bad_enum, command, int32, uint32, warn_once
from phong.gl.api.geometry import client_memory
from phong.gl.api.signatures import C_SIGNATURES, _is_integer
from phong.gl.context import GLArgumentError
from phong.raster.request import SMALL_BYTES, require_memory

_TEX = ("phong.gl applies only GL_TEXTURE_2D and GL_TEXTURE_CUBE_MAP images of texture unit 0 "
        "given by glTexImage2D, glTexSubImage2D or gluBuild2DMipmaps; this call changes nothing "
        "drawn")
_PIXELS = ("pixel transfer and pixel maps are not implemented by phong.gl; pixels are drawn "
           "as they are")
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
    (r"gl(Get)?PolygonStipple", "set or read the polygon stipple pattern (GL 2.1 §3.5.6)",
     "polygon stippling is not implemented by phong.gl; polygons are solid", False),
    (r"glPointParameter", "set a point parameter (GL 2.1 §3.3)",
     "point parameters (attenuation, fade, sprites) are not implemented by phong.gl; "
     "points keep glPointSize's size", False),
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
    (r"glPixel(Transfer|Map)|glGetPixelMap", "set or read pixel transfer or maps "
     "(GL 2.1 §3.6.3)", _PIXELS, False),
    (r"gl(Get)?(ColorTable|ColorSubTable|CopyColorTable|CopyColorSubTable|Convolution"
     r"|CopyConvolution|SeparableFilter|Histogram|Minmax|ResetHistogram|ResetMinmax)"
     r"|glGetColorTable|glGetSeparableFilter|glInitImagingARB",
     "the imaging subset: colour tables, convolution, histogram, minmax (GL 2.1 §3.6.3)",
     _IMAGING, False),
    (r"gl(Compressed|Copy)Tex(Sub)?Image|glTex(Sub)?Image[13]D|glGetTexImage"
     r"|glGetCompressedTexImage", "specify, copy or read a texture image other than "
     "glTexImage2D's (GL 2.1 §3.8)", _TEX, False),
    (r"glGetTexLevelParameter", "read a texture level's parameter (GL 2.1 §6.1.3)", None,
     False),
    (r"gl(Active|ClientActive)Texture|glPrioritizeTextures|glAreTexturesResident",
     "select a texture unit, or set or read textures' residence (GL 2.1 §3.8)", _TEX, False),
    (r"glMultiTexCoord", "set the current texture coordinates of a unit (GL 2.1 §2.7)",
     None, True),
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
    (r"gluBuild[13]DMipmap|gluBuild2DMipmapLevels|gluScaleImage", "GLU image scaling and "
     "mipmap building other than gluBuild2DMipmaps' (GLU 1.3 §3)", _TEX, False),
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
    (r"glGetTexLevelParameter", "target", _TARGETS),
]


# executed at once, never compiled into a display list (GL 2.1 §5.4): queries, names, client
# state, buffer objects, selection and feedback; and GLU's queries and constructors
IMMEDIATE = re.compile(r"glGet|glIs|glGen|glDelete|glAreTexturesResident|glRenderMode"
                       r"|glSelectBuffer|glFeedbackBuffer|gl(Bind|Map|Unmap)Buffer"
                       r"|glBuffer(Sub)?Data|gl\w+Pointer$|glClientActiveTexture|gluGet|gluNew")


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


MAX_NAME = 2**32 - 2  # as glGenLists' (lists.MAX_KEY): Mesa's hash keys stop before ~0
# bytes per name while glGen returns them (a GLuint) or glDelete reads them (the pointer's
# number, its GLuint as int64, the sort that finds each name's block)
GEN_BYTES_PER_NAME = 4
DELETE_BYTES_PER_NAME = 32


@dataclass
class ObjectNames:
    """The texture, buffer or query names glGen* made and glDelete* has not deleted.

    starts, ends : (B,) int64, the sorted, disjoint [first, end) blocks of names in use
    top : the largest name ever made; new names come past it while there is room, as Mesa's
        _mesa_HashFindFreeKeyBlock finds them, so making or deleting two billion names costs
        a few numbers, not a set of two billion
    """

    starts: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    ends: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    top: int = 0

    def __contains__(self, name: int) -> bool:
        i = int(np.searchsorted(self.starts, name, side="right")) - 1
        return i >= 0 and name < int(self.ends[i])

    def free_block(self, count: int) -> int:
        """The first of `count` unused consecutive names (count >= 1), 0 if there is none."""
        if MAX_NAME - count > self.top:
            return self.top + 1
        lo = np.concatenate([[1], self.ends])  # the gaps between the blocks in use
        hi = np.concatenate([self.starts, [MAX_NAME]])
        fits = np.flatnonzero(hi - lo >= count)
        return int(lo[fits[0]]) if fits.size else 0

    def add(self, first: int, count: int) -> None:
        i = int(np.searchsorted(self.starts, first))
        starts = np.insert(self.starts, i, first)
        ends = np.insert(self.ends, i, first + count)
        apart = starts[1:] != ends[:-1]  # merge blocks that touch
        self.starts = starts[np.concatenate([[True], apart])]
        self.ends = ends[np.concatenate([apart, [True]])]
        self.top = max(self.top, first + count - 1)

    def remove(self, names: np.ndarray) -> None:
        """Delete `names` (int64 GLuints; unused names and 0 are ignored, as GL does)."""
        doomed = np.sort(names)  # unique by sorting: NumPy 2's hashing unique is slower
        doomed = doomed[np.concatenate([[True], doomed[1:] != doomed[:-1]])]
        block = np.searchsorted(self.starts, doomed, side="right") - 1
        inside = (block >= 0) & (doomed < self.ends[np.maximum(block, 0)])
        doomed = doomed[inside]
        if doomed.size == 0:
            return
        # a deleted name p in [a, b) leaves [a, p) and [p + 1, b): the blocks' starts and the
        # p + 1, sorted, pair with their ends and the p, sorted; empty blocks are dropped
        starts = np.sort(np.concatenate([self.starts, doomed + 1]))
        ends = np.sort(np.concatenate([self.ends, doomed]))
        kept = starts < ends
        self.starts, self.ends = starts[kept], ends[kept]


def _object_names(ctx, kind: str) -> ObjectNames:
    return ctx.other.setdefault(kind, ObjectNames())


def _gen(ctx, kind: str, n) -> object:
    """glGen{Textures,Buffers,Queries}(n): n unused names, one as an int (PyOpenGL's).

    n is a GLsizei (wrapped to 32 bits, as ctypes passes it); more names than memory holds is
    a ResourceError before anything changes, as glReadPixels refuses a rectangle (GL would
    record GL_OUT_OF_MEMORY); no block of n unused names left is GL_OUT_OF_MEMORY, as Mesa
    records it."""
    call = f"glGen{kind}"
    count = int32(n)
    if count < 0:
        return ctx.error(C.GL_INVALID_VALUE, call, f"n {count} < 0")
    require_memory(count * GEN_BYTES_PER_NAME, f"{call}({count})", floor=SMALL_BYTES)
    names = _object_names(ctx, kind)
    first = names.free_block(count) if count else 0
    if count and not first:
        return ctx.error(C.GL_OUT_OF_MEMORY, call, f"no {count} consecutive unused names left")
    if count:
        names.add(first, count)
    made = np.arange(first, first + count, dtype=np.uint32)
    return made[0] if count == 1 else made


def _delete(ctx, kind: str, args: tuple) -> None:
    """glDelete{Textures,Buffers,Queries}(n, names), or PyOpenGL's (names), n then their size.

    As GL's C signature reads them: n a GLsizei (n < 0: GL_INVALID_VALUE), then the first n
    GLuints of the pointer, no further (a broadcast view of billions of names costs what is
    read; in the one-argument form its size wraps to a GLsizei, as ctypes passes it). Names
    that are not numbers, or fewer than n of them, are a GLArgumentError before anything
    changes."""
    call = f"glDelete{kind}"
    what = {"Textures": "textures", "Buffers": "buffers", "Queries": "ids"}[kind]
    data = args[-1]
    if len(args) > 1 and not _is_integer(args[0]):
        raise GLArgumentError(f"{call}: n is {args[0]!r:.40} ({type(args[0]).__name__}); "
                              "expected an integer (GLsizei)")
    if not isinstance(data, (bytes, bytearray, np.ndarray)):
        try:  # a sequence, a typed buffer, a number: PyOpenGL makes a GLuint array of it
            data = np.asarray(data)
        except (TypeError, ValueError, OverflowError, MemoryError):
            raise GLArgumentError(f"{call}: {what} is {type(args[-1]).__name__}; expected "
                                  "names (GLuint)") from None
    size = len(data) // 4 if isinstance(data, (bytes, bytearray)) else data.size
    if isinstance(data, np.ndarray) and data.dtype.kind not in "biuf":
        raise GLArgumentError(f"{call}: {what} is {type(args[-1]).__name__} data of "
                              f"{data.dtype}; expected names (GLuint)")
    count = int32(args[0] if len(args) > 1 else size)
    if count < 0:
        return ctx.error(C.GL_INVALID_VALUE, call, f"n {count} < 0")
    if size < count:
        raise GLArgumentError(f"{call}: {what} holds {size} names; n is {count}")
    names = ctx.other.get(kind)
    if count == 0 or names is None or names.starts.size == 0:
        return None  # no name is in use: there is nothing to read
    require_memory(count * DELETE_BYTES_PER_NAME, f"{call}({count})", floor=SMALL_BYTES)
    raw = client_memory(data, np.uint32, call, what, count)[:count]
    with np.errstate(all="ignore"):
        if raw.dtype.kind == "f":  # (GLuint) of a float truncates; nan, inf or huge: none
            raw = np.trunc(raw[np.isfinite(raw) & (np.abs(raw) < 2.0**63)])
        names.remove(raw.astype(np.int64) & 0xFFFFFFFF)
    return None


def _result(ctx, name: str, args: tuple):
    """What the command returns in GL, for the state phong.gl keeps (names) or zeros."""
    kind = re.sub(r"^gl(Gen|Delete|Is|Bind)", "", name)
    kind = {"Texture": "Textures", "Buffer": "Buffers", "Query": "Queries"}.get(kind, kind)
    if name.startswith("glGen") and kind in ("Textures", "Buffers", "Queries"):
        return _gen(ctx, kind, args[0])
    if name.startswith("glIs") and kind in ("Textures", "Buffers", "Queries"):
        used = ctx.other.get(kind)
        return C.GL_TRUE if used is not None and uint32(args[0]) in used else C.GL_FALSE
    if name.startswith("glDelete") and kind in ("Textures", "Buffers", "Queries"):
        return _delete(ctx, kind, args)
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
    return command(f, listable=not IMMEDIATE.match(name), in_begin=in_begin)


FUNCTIONS = {n: _make(n) for n in C_SIGNATURES if _group(n) is not None}
globals().update(FUNCTIONS)
