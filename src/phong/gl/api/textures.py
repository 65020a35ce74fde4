"""Texturing commands: texture objects, glTexImage2D / glTexSubImage2D, glTexParameter,
glTexEnv, glTexGen and their queries (GL 2.1 §3.8, §2.11.4, §6.1.3), with GL's errors.

Images are unpacked as GL reads client memory (glPixelStore's alignment, row length and
skips; GL 2.1 §3.6.4), converted to the internal format's components (table 3.15) and kept
as RGBA in [0, 1], quantized to 8 bits as Mesa stores them. GL_TEXTURE_2D and
GL_TEXTURE_CUBE_MAP are drawn: a cube map's faces are given by glTexImage2D with the six
face targets (square images, §3.8.1), its parameters set with the GL_TEXTURE_CUBE_MAP
target. 1D and 3D textures are accepted with their enum checks and a warning.
"""

from __future__ import annotations

import numpy as np

from phong.gl import constants as C
from phong.gl.api.command import _bad_enum, command, int32, leading, uint32, warn_once
from phong.gl.api.geometry import client_memory
from phong.gl.api.undrawn import _delete, _gen
from phong.gl.context import GLArgumentError
from phong.gl.texcoords import eye_plane
from phong.gl.textures import (
    CUBE_FACES,
    CUBE_MAP,
    FILTER_NAMES,
    MAX_TEXTURE_LEVELS,
    MAX_TEXTURE_SIZE,
    WRAP_NAMES,
    with_param,
)
from phong.raster.request import require_memory

TEXTURE_2D = int(C.GL_TEXTURE_2D)
TARGETS = (int(C.GL_TEXTURE_1D), TEXTURE_2D, int(C.GL_TEXTURE_3D), CUBE_MAP)
# pixel formats: the RGBA channel each component goes to (-1: L, copied to R, G, B)
FORMATS = {int(C.GL_RGB): (0, 1, 2), int(C.GL_RGBA): (0, 1, 2, 3), int(C.GL_BGR): (2, 1, 0),
           int(C.GL_BGRA): (2, 1, 0, 3), int(C.GL_LUMINANCE): (-1,),
           int(C.GL_LUMINANCE_ALPHA): (-1, 3), int(C.GL_ALPHA): (3,), int(C.GL_RED): (0,),
           int(C.GL_GREEN): (1,), int(C.GL_BLUE): (2,)}
# pixel types: (dtype, the value that maps to 1; 0 for floats)
PIXEL_TYPES = {int(C.GL_UNSIGNED_BYTE): (np.uint8, 255.0), int(C.GL_BYTE): (np.int8, 127.0),
               int(C.GL_UNSIGNED_SHORT): (np.uint16, 65535.0),
               int(C.GL_SHORT): (np.int16, 32767.0),
               int(C.GL_UNSIGNED_INT): (np.uint32, 4294967295.0),
               int(C.GL_INT): (np.int32, 2147483647.0), int(C.GL_FLOAT): (np.float32, 0.0)}
_L, _LA, _A, _I = (int(C.GL_LUMINANCE), int(C.GL_LUMINANCE_ALPHA), int(C.GL_ALPHA),
                   int(C.GL_INTENSITY))
_RGB, _RGBA = int(C.GL_RGB), int(C.GL_RGBA)


def _internal_formats() -> dict[int, int]:
    """Internal format -> base format (GL 2.1 tables 3.16, 3.17; 1-4 as GL 1.0's counts)."""
    out = {1: _L, 2: _LA, 3: _RGB, 4: _RGBA}
    for base, sized in ((_A, ("", "4", "8", "12", "16")), (_L, ("", "4", "8", "12", "16")),
                        (_I, ("", "4", "8", "12", "16")),
                        (_RGB, ("", "4", "5", "8", "10", "12", "16")),
                        (_RGBA, ("", "2", "4", "8", "12", "16"))):
        name = C.name_of(base)
        for s in sized:
            out[int(getattr(C, name + s))] = base
    for name in ("GL_LUMINANCE_ALPHA", "GL_LUMINANCE4_ALPHA4", "GL_LUMINANCE6_ALPHA2",
                 "GL_LUMINANCE8_ALPHA8", "GL_LUMINANCE12_ALPHA4", "GL_LUMINANCE12_ALPHA12",
                 "GL_LUMINANCE16_ALPHA16"):
        out[int(getattr(C, name))] = _LA
    out[int(C.GL_R3_G3_B2)] = _RGB
    out[int(C.GL_RGB5_A1)] = _RGBA
    out[int(C.GL_RGB10_A2)] = _RGBA
    return out


INTERNAL_FORMATS = _internal_formats()


def _texels(rgba: np.ndarray, base: int) -> np.ndarray:
    """RGBA (h, w, 4) from the pixel transfer -> the texels `phong.gl.textures` keeps for an
    internal format of `base` (table 3.15: L = R, I = R; an alpha texture is (1, 1, 1, A), so
    that GL_MODULATE's C = Cf, A = Af·At holds), quantized to 8 bits as Mesa stores them."""
    out = np.empty_like(rgba)
    if base in (_L, _LA, _I):
        out[..., :3] = rgba[..., :1]
        out[..., 3] = rgba[..., 0] if base == _I else (rgba[..., 3] if base == _LA else 1.0)
    elif base == _A:
        out[..., :3] = 1.0
        out[..., 3] = rgba[..., 3]
    else:
        out[..., :3] = rgba[..., :3]
        out[..., 3] = rgba[..., 3] if base == _RGBA else 1.0
    out = np.nan_to_num(out, nan=0.0)  # NaN is stored as 0, as Mesa does
    return (np.rint(np.clip(out, 0.0, 1.0) * 255.0) / 255.0).astype(np.float32)


def unpack(ctx, call: str, width: int, height: int, fmt: int, type_: int, pixels):
    """(height, width, 4) float32 RGBA of client memory `pixels` read as GL reads it
    (GL 2.1 §3.6.4: alignment, row length, skipped pixels and rows), or None after recording
    GL_INVALID_OPERATION when it holds fewer numbers than that reads (C would read past
    it). Missing components are 0, alpha 1 (§3.6.4's conversion to RGBA)."""
    dtype, one = PIXEL_TYPES[type_]
    comps = len(FORMATS[fmt])
    size = np.dtype(dtype).itemsize
    align = ctx.unpack[int(C.GL_UNPACK_ALIGNMENT)]
    row = ctx.unpack[int(C.GL_UNPACK_ROW_LENGTH)] or width
    skip_px, skip_rows = (ctx.unpack[int(C.GL_UNPACK_SKIP_PIXELS)],
                          ctx.unpack[int(C.GL_UNPACK_SKIP_ROWS)])
    stride = row * comps  # in elements (eq. 3.13)
    if size < align:
        stride = align // size * -(-(size * row * comps) // align)
    need = (skip_rows + height - 1) * stride + (skip_px + width) * comps
    require_memory(need * 8 + width * height * 32, f"{call} ({width}x{height})")
    raw = client_memory(pixels, dtype, call, "pixels", need)
    if raw.size < need:
        ctx.error(C.GL_INVALID_OPERATION, call, f"pixels holds {raw.size} numbers; a "
                  f"{width}x{height} image of {C.name_of(fmt)} reads {need}")
        return None
    with np.errstate(all="ignore"):
        raw = np.asarray(raw[:need]).astype(dtype)
    rows = np.lib.stride_tricks.as_strided(
        raw[skip_rows * stride + skip_px * comps:], shape=(height, width, comps),
        strides=(stride * size, comps * size, size)) if height and width else \
        np.zeros((height, width, comps), dtype)
    values = rows.astype(np.float64)
    if one:
        values = np.maximum(values / one, 0.0 if np.dtype(dtype).kind == "u" else -1.0)
    rgba = np.zeros((height, width, 4), np.float64)
    rgba[..., 3] = 1.0
    for k, channel in enumerate(FORMATS[fmt]):
        if channel < 0:
            rgba[..., :3] = values[..., k:k + 1]
        else:
            rgba[..., channel] = values[..., k]
    return rgba.astype(np.float32)


def _bound(ctx, cube: bool = False):
    """The texture object bound to GL_TEXTURE_2D (or, cube, GL_TEXTURE_CUBE_MAP)."""
    return ctx.textures.bound(ctx.texture_unit, cube)


def _other_target(ctx, call: str, target) -> bool:
    """True (after GL_INVALID_ENUM or a warning) where `target` is neither GL_TEXTURE_2D
    nor GL_TEXTURE_CUBE_MAP."""
    if int(target) in (TEXTURE_2D, CUBE_MAP):
        return False
    if int(target) not in TARGETS:
        _bad_enum(ctx, call, "target", target)
    else:
        warn_once(ctx, call, f"{C.name_of(int(target))} textures are not applied by phong.gl "
                  "(GL_TEXTURE_2D and GL_TEXTURE_CUBE_MAP are); the call changes nothing drawn",
                  key=f"{call}({int(target)})", stacklevel=5)
    return True


# --------------------------------------------------------------------------- objects
@command(listable=False)
def glGenTextures(ctx, n, textures=None):
    """n unused texture names (one as an int, more as an array, as PyOpenGL returns them)."""
    return _gen(ctx, "Textures", n)


def _names(args: tuple) -> np.ndarray:
    """The GLuint names glDeleteTextures(n, names) or (names) reads, as int64."""
    data = args[-1]
    if not isinstance(data, (bytes, bytearray, np.ndarray)):
        data = np.asarray(data)
    size = len(data) // 4 if isinstance(data, (bytes, bytearray)) else data.size
    count = int32(args[0]) if len(args) > 1 else int32(size)
    raw = client_memory(data, np.uint32, "glDeleteTextures", "textures", max(count, 0))
    raw = raw[:max(count, 0)]
    with np.errstate(all="ignore"):
        if raw.dtype.kind == "f":
            raw = np.trunc(raw[np.isfinite(raw) & (np.abs(raw) < 2.0**63)])
        return raw.astype(np.int64) & 0xFFFFFFFF


@command(listable=False)
def glDeleteTextures(ctx, *args):
    """Delete texture objects; a deleted bound texture leaves texture 0 bound (GL 2.1
    §3.8.12). Unused names and 0 are ignored."""
    if not 1 <= len(args) <= 2:
        raise GLArgumentError(f"glDeleteTextures takes 1 or 2 arguments (n, textures), "
                              f"{len(args)} given")
    before = ctx.error_flag
    _delete(ctx, "Textures", args)  # the argument checks and glGenTextures' names
    if ctx.error_flag != before or (len(args) > 1 and int32(args[0]) < 0):
        return
    if len(ctx.textures.objects) == 1:
        return
    unit = ctx.texture_unit
    for name in set(_names(args).tolist()):
        if name and name in ctx.textures.objects:
            ctx.textures.delete(name)
            if unit.binding == name:
                unit.binding = 0
            if unit.cube_binding == name:
                unit.cube_binding = 0


@command(listable=False)
def glIsTexture(ctx, texture):
    """GL_TRUE for a name that names a texture object: one bound at least once (a name
    glGenTextures made but never bound is not one yet, as in Mesa)."""
    obj = ctx.textures.objects.get(uint32(texture))
    return C.GL_TRUE if uint32(texture) and obj is not None and obj.target else C.GL_FALSE


@command
def glBindTexture(ctx, target, texture):
    """Bind texture object `texture` (made on first bind, as GL 2.1's compatibility rules
    allow, even for a name glGenTextures did not make) to `target`; GL_TEXTURE_2D and
    GL_TEXTURE_CUBE_MAP have a binding each (texture 0 of each is its default texture)."""
    if int(target) not in TARGETS:
        return _bad_enum(ctx, "glBindTexture", "target", target)
    name = uint32(texture)
    obj = ctx.textures.objects.get(name)
    if name and obj is not None and obj.target and obj.target != int(target):
        return ctx.error(C.GL_INVALID_OPERATION, "glBindTexture",
                         f"texture {name} is a {C.name_of(obj.target)} texture")
    if _other_target(ctx, "glBindTexture", target):
        ctx.other[("texture binding", int(target))] = name
        if name:
            ctx.textures.get(name).target = int(target)
        return
    if int(target) == CUBE_MAP:
        if name:
            ctx.textures.get(name).target = CUBE_MAP
        ctx.texture_unit.cube_binding = name
        return
    obj = ctx.textures.get(name)
    obj.target = int(target)
    ctx.texture_unit.binding = name


# --------------------------------------------------------------------------- images
def _image_target(ctx, call: str, target) -> int | None:
    """-1 for GL_TEXTURE_2D, k for cube face target TEXTURE_CUBE_MAP_POSITIVE_X + k; None
    after GL_INVALID_ENUM for any other (GL_TEXTURE_CUBE_MAP itself, 1D and 3D included:
    glTexImage2D and glTexSubImage2D take none of them, GL 2.1 §3.8.1)."""
    t = int(target)
    if t == TEXTURE_2D:
        return -1
    if t in CUBE_FACES:
        return CUBE_FACES.index(t)
    _bad_enum(ctx, call, "target", target)
    return None


def _image_args(ctx, call, level, fmt, type_) -> bool:
    if int(fmt) not in FORMATS:
        _bad_enum(ctx, call, "format", fmt)
        return False
    if int(type_) not in PIXEL_TYPES:
        _bad_enum(ctx, call, "type", type_)
        return False
    if not 0 <= int32(level) < MAX_TEXTURE_LEVELS:
        ctx.error(C.GL_INVALID_VALUE, call, f"level {int32(level)}; expected 0 .. "
                  f"{MAX_TEXTURE_LEVELS - 1}")
        return False
    return True


@command
def glTexImage2D(ctx, target, level, internalformat, width, height, border, format, type,
                 pixels):
    """Specify level `level` of the bound 2D texture, or of a face of the bound cube map
    (target GL_TEXTURE_CUBE_MAP_POSITIVE_X ... NEGATIVE_Z: square images), from client
    memory (None: texels of undefined value, zeros here). A border of 1 is stripped, as
    Mesa does."""
    call = "glTexImage2D"
    face = _image_target(ctx, call, target)
    if face is None:
        return
    if not _image_args(ctx, call, level, format, type):
        return
    base = INTERNAL_FORMATS.get(int32(internalformat))
    if base is None:
        return ctx.error(C.GL_INVALID_VALUE, call, f"internalformat {internalformat!r}")
    w, h, b = int32(width), int32(height), int32(border)
    if b not in (0, 1):
        return ctx.error(C.GL_INVALID_VALUE, call, f"border {b}; expected 0 or 1")
    if not (2 * b <= w <= MAX_TEXTURE_SIZE + 2 * b and 2 * b <= h <= MAX_TEXTURE_SIZE + 2 * b):
        return ctx.error(C.GL_INVALID_VALUE, call, f"size {w}x{h}; expected 0 .. "
                         f"{MAX_TEXTURE_SIZE} (GL_MAX_TEXTURE_SIZE) on each axis")
    if face >= 0 and w != h:
        return ctx.error(C.GL_INVALID_VALUE, call, f"size {w}x{h}; a cube map's faces are "
                         "square (GL 2.1 §3.8.1)")
    if pixels is None:
        rgba = np.zeros((h, w, 4), np.float32)
        rgba[..., 3] = 1.0
    else:
        rgba = unpack(ctx, call, w, h, int(format), int(type), pixels)
        if rgba is None:
            return
    if b:
        rgba = rgba[1:-1, 1:-1]
    # draws queued before keep the image they saw: their Texture was built at submission
    _bound(ctx, face >= 0).set_level(int32(level), np.ascontiguousarray(_texels(rgba, base)),
                                     base, face)


@command
def glTexSubImage2D(ctx, target, level, xoffset, yoffset, width, height, format, type,
                    pixels):
    """Replace a rectangle of level `level` of the bound 2D texture (or of a face of the
    bound cube map)."""
    call = "glTexSubImage2D"
    face = _image_target(ctx, call, target)
    if face is None:
        return
    if not _image_args(ctx, call, level, format, type):
        return
    obj = _bound(ctx, face >= 0)
    levels, formats = obj.images(face)
    lv = levels.get(int32(level))
    if lv is None:
        return ctx.error(C.GL_INVALID_OPERATION, call, f"level {int32(level)} has no image "
                         "(glTexImage2D first)")
    x, y, w, h = int32(xoffset), int32(yoffset), int32(width), int32(height)
    if w < 0 or h < 0 or x < 0 or y < 0 or x + w > lv.shape[1] or y + h > lv.shape[0]:
        return ctx.error(C.GL_INVALID_VALUE, call, f"the rectangle {w}x{h} at ({x}, {y}) is "
                         f"not inside the {lv.shape[1]}x{lv.shape[0]} level")
    if pixels is None or w == 0 or h == 0:
        return
    rgba = unpack(ctx, call, w, h, int(format), int(type), pixels)
    if rgba is None:
        return
    new = lv.copy()
    base = formats[int32(level)]
    new[y:y + h, x:x + w] = _texels(rgba, base)
    obj.set_level(int32(level), new, base, face)


# --------------------------------------------------------------------------- parameters
_ENUM_PARAMS = {int(C.GL_TEXTURE_MIN_FILTER): ("min_filter", tuple(FILTER_NAMES)),
                int(C.GL_TEXTURE_MAG_FILTER): ("mag_filter", (int(C.GL_NEAREST),
                                                              int(C.GL_LINEAR))),
                int(C.GL_TEXTURE_WRAP_S): ("wrap_s", tuple(WRAP_NAMES)),
                int(C.GL_TEXTURE_WRAP_T): ("wrap_t", tuple(WRAP_NAMES))}
_LEVEL_PARAMS = {int(C.GL_TEXTURE_BASE_LEVEL): "base_level",
                 int(C.GL_TEXTURE_MAX_LEVEL): "max_level"}
# kept for glGetTexParameter (the border colour is applied by GL_CLAMP and GL_CLAMP_TO_BORDER;
# the others are not: a warning says so where they would change pixels)
_KEPT = {int(C.GL_TEXTURE_WRAP_R): (int(C.GL_REPEAT),), int(C.GL_TEXTURE_PRIORITY): (1.0,),
         int(C.GL_TEXTURE_MIN_LOD): (-1000.0,), int(C.GL_TEXTURE_MAX_LOD): (1000.0,),
         int(C.GL_TEXTURE_LOD_BIAS): (0.0,), int(C.GL_GENERATE_MIPMAP): (0,),
         int(C.GL_TEXTURE_BORDER_COLOR): (0.0, 0.0, 0.0, 0.0)}
_UNAPPLIED = {int(C.GL_TEXTURE_MIN_LOD): -1000.0, int(C.GL_TEXTURE_MAX_LOD): 1000.0,
              int(C.GL_TEXTURE_LOD_BIAS): 0.0, int(C.GL_GENERATE_MIPMAP): 0}


def _tex_parameter(ctx, call: str, target, pname, values) -> None:
    if _other_target(ctx, call, target):
        return
    p = int(pname)
    cube = int(target) == CUBE_MAP
    obj = _bound(ctx, cube)
    params = obj.params
    if p in _ENUM_PARAMS:
        field, allowed = _ENUM_PARAMS[p]
        v = int(values[0])
        if v not in allowed:
            return _bad_enum(ctx, call, f"{C.name_of(p)} value", v)
        params = with_param(params, **{field: v})
    elif p in _LEVEL_PARAMS:
        v = int(values[0])
        if v < 0:
            return ctx.error(C.GL_INVALID_VALUE, call, f"{C.name_of(p)} {v} < 0")
        params = with_param(params, **{_LEVEL_PARAMS[p]: v})
    elif p in _KEPT:
        n = len(_KEPT[p])
        if len(values) < n:
            return _bad_enum(ctx, call, "pname", pname)  # the border colour needs the v form
        kept = dict(params.other)
        kept[p] = tuple(float(x) for x in values[:n])
        if p == int(C.GL_TEXTURE_BORDER_COLOR) and call == "glTexParameteriv":
            kept[p] = tuple(x / 2147483647.0 for x in kept[p])  # integers map to [-1, 1]
        if p in _UNAPPLIED and kept[p][0] != _UNAPPLIED[p]:
            warn_once(ctx, call, f"{C.name_of(p)} is not applied by phong.gl",
                      key=f"{call}({p})", stacklevel=6)
        params = with_param(params, other=tuple(sorted(kept.items())))
    else:
        return _bad_enum(ctx, call, "pname", pname)
    obj.params = params
    obj.changed()


def _scalar(param) -> tuple:
    return (float(np.asarray(param).reshape(-1)[0]),)


@command
def glTexParameteri(ctx, target, pname, param):
    _tex_parameter(ctx, "glTexParameteri", target, pname, _scalar(param))


@command
def glTexParameterf(ctx, target, pname, param):
    _tex_parameter(ctx, "glTexParameterf", target, pname, _scalar(param))


@command
def glTexParameteriv(ctx, target, pname, params):
    _tex_parameter(ctx, "glTexParameteriv", target, pname, tuple(leading(params, 4)))


@command
def glTexParameterfv(ctx, target, pname, params):
    _tex_parameter(ctx, "glTexParameterfv", target, pname, tuple(leading(params, 4)))


def _get_tex_parameter(ctx, call, target, pname):
    if int(target) not in TARGETS:
        return _bad_enum(ctx, call, "target", target)
    p = int(pname)
    params = _bound(ctx, int(target) == CUBE_MAP).params
    if p in _ENUM_PARAMS:
        return (getattr(params, _ENUM_PARAMS[p][0]),)
    if p in _LEVEL_PARAMS:
        return (getattr(params, _LEVEL_PARAMS[p]),)
    if p in _KEPT:
        return dict(params.other).get(p, _KEPT[p])
    if p == int(C.GL_TEXTURE_RESIDENT):
        return (1,)
    return _bad_enum(ctx, call, "pname", pname)


def _shaped(values, dtype):
    if values is None:
        return None
    a = np.array(values, dtype=np.float64)
    return dtype(a[0]) if a.size == 1 else a.astype(dtype)


@command(listable=False)
def glGetTexParameteriv(ctx, target, pname, params=None):
    v = _get_tex_parameter(ctx, "glGetTexParameteriv", target, pname)
    if v is not None and int(pname) == int(C.GL_TEXTURE_BORDER_COLOR):
        v = tuple(np.floor(np.array(v) * 2147483647.0))  # colours map [0, 1] to integers
    return _shaped(v, np.int32)


@command(listable=False)
def glGetTexParameterfv(ctx, target, pname, params=None):
    return _shaped(_get_tex_parameter(ctx, "glGetTexParameterfv", target, pname), np.float32)


# --------------------------------------------------------------------------- environment
ENV_MODES = (int(C.GL_MODULATE), int(C.GL_DECAL), int(C.GL_REPLACE), int(C.GL_BLEND),
             int(C.GL_ADD), int(C.GL_COMBINE))
DRAWN_ENV_MODES = ENV_MODES[:5]  # GL 2.1 table 3.22, each base format; not GL_COMBINE


def _tex_env(ctx, call: str, target, pname, values) -> None:
    t, p = int(target), int(pname)
    unit = ctx.texture_unit
    if t == int(C.GL_TEXTURE_FILTER_CONTROL) and p == int(C.GL_TEXTURE_LOD_BIAS):
        ctx.other["texture lod bias"] = float(values[0])
        if float(values[0]) != 0.0:
            warn_once(ctx, call, "GL_TEXTURE_LOD_BIAS is not applied by phong.gl",
                      stacklevel=6)
        return
    if t != int(C.GL_TEXTURE_ENV):
        return _bad_enum(ctx, call, "target", target)
    if p == int(C.GL_TEXTURE_ENV_MODE):
        mode = int(values[0])
        if mode not in ENV_MODES:
            return _bad_enum(ctx, call, "GL_TEXTURE_ENV_MODE value", mode)
        if mode not in DRAWN_ENV_MODES:
            warn_once(ctx, call, f"{C.name_of(mode)} is drawn as GL_MODULATE by phong.gl "
                      "(GL_MODULATE, GL_DECAL, GL_REPLACE, GL_BLEND and GL_ADD are drawn; "
                      "GL_COMBINE's sources and operands are not)", key=f"{call}({mode})",
                      stacklevel=6)
        unit.env_mode = mode
    elif p == int(C.GL_TEXTURE_ENV_COLOR) and len(values) >= 4:
        unit.env_color = tuple(float(min(max(x, 0.0), 1.0)) for x in values[:4])
    else:
        return _bad_enum(ctx, call, "pname", pname)


@command
def glTexEnvi(ctx, target, pname, param):
    _tex_env(ctx, "glTexEnvi", target, pname, _scalar(param))


@command
def glTexEnvf(ctx, target, pname, param):
    _tex_env(ctx, "glTexEnvf", target, pname, _scalar(param))


@command
def glTexEnviv(ctx, target, pname, params):
    values = leading(params, 4)
    if int(pname) == int(C.GL_TEXTURE_ENV_COLOR):
        values = values / 2147483647.0  # integer colours map to [-1, 1]
    _tex_env(ctx, "glTexEnviv", target, pname, tuple(values))


@command
def glTexEnvfv(ctx, target, pname, params):
    _tex_env(ctx, "glTexEnvfv", target, pname, tuple(leading(params, 4)))


def _get_tex_env(ctx, call, target, pname):
    t, p = int(target), int(pname)
    if t == int(C.GL_TEXTURE_FILTER_CONTROL) and p == int(C.GL_TEXTURE_LOD_BIAS):
        return (ctx.other.get("texture lod bias", 0.0),)
    if t != int(C.GL_TEXTURE_ENV):
        return _bad_enum(ctx, call, "target", target)
    if p == int(C.GL_TEXTURE_ENV_MODE):
        return (ctx.texture_unit.env_mode,)
    if p == int(C.GL_TEXTURE_ENV_COLOR):
        return ctx.texture_unit.env_color
    return _bad_enum(ctx, call, "pname", pname)


@command(listable=False)
def glGetTexEnviv(ctx, target, pname, params=None):
    v = _get_tex_env(ctx, "glGetTexEnviv", target, pname)
    if v is not None and int(pname) == int(C.GL_TEXTURE_ENV_COLOR):
        v = tuple(np.floor(np.array(v) * 2147483647.0))
    return _shaped(v, np.int32)


@command(listable=False)
def glGetTexEnvfv(ctx, target, pname, params=None):
    return _shaped(_get_tex_env(ctx, "glGetTexEnvfv", target, pname), np.float32)


# --------------------------------------------------------------------------- coordinate generation
COORDS = (int(C.GL_S), int(C.GL_T), int(C.GL_R), int(C.GL_Q))
_GEN_MODES = {int(C.GL_OBJECT_LINEAR): COORDS, int(C.GL_EYE_LINEAR): COORDS,
              int(C.GL_SPHERE_MAP): COORDS[:2], int(C.GL_REFLECTION_MAP): COORDS[:3],
              int(C.GL_NORMAL_MAP): COORDS[:3]}


def _tex_gen(ctx, call: str, coord, pname, values) -> None:
    c, p = int(coord), int(pname)
    if c not in COORDS:
        return _bad_enum(ctx, call, "coord", coord)
    gen = ctx.texture_unit.texgen[c]
    if p == int(C.GL_TEXTURE_GEN_MODE):
        mode = int(values[0])
        if c not in _GEN_MODES.get(mode, ()):
            return _bad_enum(ctx, call, f"GL_TEXTURE_GEN_MODE value for {C.name_of(c)}", mode)
        gen.mode = mode
    elif p in (int(C.GL_OBJECT_PLANE), int(C.GL_EYE_PLANE)) and len(values) >= 4:
        if p == int(C.GL_OBJECT_PLANE):
            gen.object_plane = tuple(float(x) for x in values[:4])
        else:
            gen.eye_plane = eye_plane(ctx, values[:4])
    else:
        return _bad_enum(ctx, call, "pname", pname)


def _gen_commands(t: str) -> tuple:
    """glTexGen{t} and glTexGen{t}v."""
    def scalar(ctx, coord, pname, param):
        _tex_gen(ctx, f"glTexGen{t}", coord, pname, _scalar(param))

    def vector(ctx, coord, pname, params):
        _tex_gen(ctx, f"glTexGen{t}v", coord, pname, tuple(leading(params, 4)))

    scalar.__name__, vector.__name__ = f"glTexGen{t}", f"glTexGen{t}v"
    return command(scalar), command(vector)


glTexGeni, glTexGeniv = _gen_commands("i")
glTexGenf, glTexGenfv = _gen_commands("f")
glTexGend, glTexGendv = _gen_commands("d")


def _get_tex_gen(ctx, call, coord, pname):
    c, p = int(coord), int(pname)
    if c not in COORDS:
        return _bad_enum(ctx, call, "coord", coord)
    gen = ctx.texture_unit.texgen[c]
    if p == int(C.GL_TEXTURE_GEN_MODE):
        return (gen.mode,)
    if p == int(C.GL_OBJECT_PLANE):
        return gen.object_plane
    if p == int(C.GL_EYE_PLANE):
        return gen.eye_plane
    return _bad_enum(ctx, call, "pname", pname)


@command(listable=False)
def glGetTexGeniv(ctx, coord, pname, params=None):
    return _shaped(_get_tex_gen(ctx, "glGetTexGeniv", coord, pname), np.int32)


@command(listable=False)
def glGetTexGenfv(ctx, coord, pname, params=None):
    return _shaped(_get_tex_gen(ctx, "glGetTexGenfv", coord, pname), np.float32)


@command(listable=False)
def glGetTexGendv(ctx, coord, pname, params=None):
    return _shaped(_get_tex_gen(ctx, "glGetTexGendv", coord, pname), np.float64)


def texture_query(ctx, pname: int):
    """glGet's texturing values (GL 2.1 tables 6.15-6.21), or None for another pname."""
    table = {int(C.GL_TEXTURE_BINDING_2D): (ctx.texture_unit.binding,),
             int(C.GL_TEXTURE_BINDING_CUBE_MAP): (ctx.texture_unit.cube_binding,),
             int(C.GL_MAX_TEXTURE_SIZE): (MAX_TEXTURE_SIZE,),
             int(C.GL_MAX_CUBE_MAP_TEXTURE_SIZE): (MAX_TEXTURE_SIZE,),
             int(C.GL_MAX_TEXTURE_UNITS): (1,),
             int(C.GL_CURRENT_TEXTURE_COORDS): ctx.current_texcoord,
             int(C.GL_TEXTURE_COORD_ARRAY_SIZE): (ctx.arrays[int(C.GL_TEXTURE_COORD_ARRAY)].size,),
             int(C.GL_TEXTURE_COORD_ARRAY_TYPE): (ctx.arrays[int(C.GL_TEXTURE_COORD_ARRAY)].type,),
             int(C.GL_TEXTURE_COORD_ARRAY_STRIDE): (
                 ctx.arrays[int(C.GL_TEXTURE_COORD_ARRAY)].stride,),
             int(C.GL_TEXTURE_COORD_ARRAY): (
                 int(ctx.arrays[int(C.GL_TEXTURE_COORD_ARRAY)].enabled),)}
    table.update({k: (v,) for k, v in ctx.unpack.items()})
    for target, binding in ((int(C.GL_TEXTURE_1D), C.GL_TEXTURE_BINDING_1D),
                            (int(C.GL_TEXTURE_3D), C.GL_TEXTURE_BINDING_3D)):
        table[int(binding)] = (ctx.other.get(("texture binding", target), 0),)
    return table.get(int(pname))
