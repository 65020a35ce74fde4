"""glLight, glMaterial, glLightModel, glColorMaterial and their queries (GL 2.1 §2.14)."""

from __future__ import annotations

import math

import numpy as np

from phong.gl import constants as C
from phong.gl.api.command import FACES, INT_SCALE, LIGHTS, _bad_enum, _floats, command

COLOR_PNAMES = (int(C.GL_AMBIENT), int(C.GL_DIFFUSE), int(C.GL_SPECULAR))
SCALAR_PNAMES = (int(C.GL_SPOT_EXPONENT), int(C.GL_SPOT_CUTOFF), int(C.GL_CONSTANT_ATTENUATION),
                 int(C.GL_LINEAR_ATTENUATION), int(C.GL_QUADRATIC_ATTENUATION))
ATTENUATION = {int(C.GL_CONSTANT_ATTENUATION): 0, int(C.GL_LINEAR_ATTENUATION): 1,
               int(C.GL_QUADRATIC_ATTENUATION): 2}


def _light(ctx, light, pname, values: np.ndarray, call: str, vector: bool) -> None:
    ctx.lighting_changed()
    light, pname = int(light), int(pname)
    if light not in LIGHTS:
        return _bad_enum(ctx, call, "light", light)
    li = ctx.lights[light - LIGHTS[0]]
    if pname in COLOR_PNAMES or pname in (int(C.GL_POSITION), int(C.GL_SPOT_DIRECTION)):
        if not vector:  # Mesa takes the scalar form as (param, 0, 0, 0)
            values = np.array([values[0], 0.0, 0.0, 0.0])
    elif pname not in SCALAR_PNAMES:
        return _bad_enum(ctx, call, "pname", pname)
    if pname in COLOR_PNAMES:
        setattr(li, {int(C.GL_AMBIENT): "ambient", int(C.GL_DIFFUSE): "diffuse",
                     int(C.GL_SPECULAR): "specular"}[pname], _vec4(values))
    elif pname == int(C.GL_POSITION):
        with np.errstate(all="ignore"):  # IEEE arithmetic: inf or nan lights nothing
            li.position = ctx.modelview @ _vec4(values)  # eye coordinates, at the call
    elif pname == int(C.GL_SPOT_DIRECTION):
        with np.errstate(all="ignore"):
            li.spot_direction = ctx.modelview[:3, :3] @ _vec4(values, 0.0)[:3]
    else:
        v = float(values[0])
        if pname == int(C.GL_SPOT_EXPONENT):
            if not 0.0 <= v <= 128.0:
                return ctx.error(C.GL_INVALID_VALUE, call, f"spot exponent {v} not in [0, 128]")
            li.spot_exponent = v
        elif pname == int(C.GL_SPOT_CUTOFF):
            if not (0.0 <= v <= 90.0 or v == 180.0):
                return ctx.error(C.GL_INVALID_VALUE, call,
                                 f"spot cutoff {v} not in [0, 90] and not 180")
            li.spot_cutoff = v
        else:
            if v < 0.0:
                return ctx.error(C.GL_INVALID_VALUE, call, f"negative attenuation {v}")
            li.attenuation = li.attenuation.copy()
            li.attenuation[ATTENUATION[pname]] = v


def _vec4(values, fill: float = 1.0) -> np.ndarray:
    """Four floats: a colour or position given with fewer values (GL would read past the
    array) is completed as (r, g, b, 1) or (x, y, z, 1); zeros before that."""
    v = _floats(values)[:4]
    if v.size < 4:
        v = np.concatenate([v, np.zeros(3 - min(v.size, 3)), [fill]])[:4]
    return v.copy()


def _enum_value(x) -> int:
    """An enum passed as a float, (GLenum)(GLint) x as C converts it; NaN, inf and values out
    of GLint's range become -1, which names no enum."""
    x = float(x)
    return int(x) if math.isfinite(x) and abs(x) < 2.0**31 else -1


def _ints(params, pname) -> np.ndarray:
    v = _floats(params)
    return v * INT_SCALE if int(pname) in COLOR_PNAMES else v


@command
def glLightf(ctx, light, pname, param):
    _light(ctx, light, pname, _floats([param]), "glLightf", False)


@command
def glLighti(ctx, light, pname, param):
    _light(ctx, light, pname, _floats([param]), "glLighti", False)


@command
def glLightfv(ctx, light, pname, params):
    _light(ctx, light, pname, _floats(params), "glLightfv", True)


@command
def glLightiv(ctx, light, pname, params):
    _light(ctx, light, pname, _ints(params, pname), "glLightiv", True)


@command(listable=False)
def glGetLightfv(ctx, light, pname):
    light, pname = int(light), int(pname)
    if light not in LIGHTS:
        return _bad_enum(ctx, "glGetLightfv", "light", light)
    li = ctx.lights[light - LIGHTS[0]]
    values = {int(C.GL_AMBIENT): li.ambient, int(C.GL_DIFFUSE): li.diffuse,
              int(C.GL_SPECULAR): li.specular, int(C.GL_POSITION): li.position,
              int(C.GL_SPOT_DIRECTION): li.spot_direction,
              int(C.GL_SPOT_EXPONENT): [li.spot_exponent],
              int(C.GL_SPOT_CUTOFF): [li.spot_cutoff],
              int(C.GL_CONSTANT_ATTENUATION): [li.attenuation[0]],
              int(C.GL_LINEAR_ATTENUATION): [li.attenuation[1]],
              int(C.GL_QUADRATIC_ATTENUATION): [li.attenuation[2]]}
    if pname not in values:
        return _bad_enum(ctx, "glGetLightfv", "pname", pname)
    return np.array(values[pname], dtype=np.float32)


MATERIAL_FIELDS = {int(C.GL_AMBIENT): ("ambient",), int(C.GL_DIFFUSE): ("diffuse",),
                   int(C.GL_SPECULAR): ("specular",), int(C.GL_EMISSION): ("emission",),
                   int(C.GL_AMBIENT_AND_DIFFUSE): ("ambient", "diffuse")}


def _material(ctx, face, pname, values: np.ndarray, call: str, vector: bool) -> None:
    face, pname = int(face), int(pname)
    if face not in FACES:
        return _bad_enum(ctx, call, "face", face)
    sides = {int(C.GL_FRONT): (0,), int(C.GL_BACK): (1,), int(C.GL_FRONT_AND_BACK): (0, 1)}[face]
    if pname == int(C.GL_SHININESS):
        v = float(values[0])
        if not 0.0 <= v <= 128.0:
            return ctx.error(C.GL_INVALID_VALUE, call, f"shininess {v} not in [0, 128]")
        for s in sides:
            m = ctx.material[s].copy()  # copy on write: queued vertices keep what they saw
            m.shininess = v
            ctx.material[s] = m
        return _mark(ctx)
    if pname not in MATERIAL_FIELDS:
        if pname == int(C.GL_COLOR_INDEXES):
            return  # colour-index mode: nothing to do in RGBA
        return _bad_enum(ctx, call, "pname", pname)
    if not vector:  # Mesa takes the scalar form as (param, 0, 0, 0)
        values = np.array([values[0], 0.0, 0.0, 0.0])
    for s in sides:
        m = ctx.material[s].copy()
        for f in MATERIAL_FIELDS[pname]:
            setattr(m, f, _vec4(values))
        ctx.material[s] = m
    _mark(ctx)


def _mark(ctx) -> None:
    """Between glBegin and glEnd, the vertices from here on take the new material (a
    compiled block replays its glMaterial calls in place: `geometry._replay_block`)."""
    if ctx.begin_data is not None:
        ctx.begin_marks.append((len(ctx.begin_data), ctx.material[0], ctx.material[1]))


@command(in_begin=True)
def glMaterialf(ctx, face, pname, param):
    _material(ctx, face, pname, _floats([param]), "glMaterialf", False)


@command(in_begin=True)
def glMateriali(ctx, face, pname, param):
    _material(ctx, face, pname, _floats([param]), "glMateriali", False)


@command(in_begin=True)
def glMaterialfv(ctx, face, pname, params):
    _material(ctx, face, pname, _floats(params), "glMaterialfv", True)


@command(in_begin=True)
def glMaterialiv(ctx, face, pname, params):
    v = _floats(params)
    if int(pname) != int(C.GL_SHININESS):
        v = v * INT_SCALE
    _material(ctx, face, pname, v, "glMaterialiv", True)


@command(listable=False)
def glGetMaterialfv(ctx, face, pname):
    face, pname = int(face), int(pname)
    if face not in (int(C.GL_FRONT), int(C.GL_BACK)):
        return _bad_enum(ctx, "glGetMaterialfv", "face", face)
    m = ctx.material[0 if face == int(C.GL_FRONT) else 1]
    if pname == int(C.GL_SHININESS):
        return np.float32(m.shininess)
    if pname not in MATERIAL_FIELDS or pname == int(C.GL_AMBIENT_AND_DIFFUSE):
        return _bad_enum(ctx, "glGetMaterialfv", "pname", pname)
    return getattr(m, MATERIAL_FIELDS[pname][0]).astype(np.float32)


def _light_model(ctx, pname, values: np.ndarray, call: str, vector: bool) -> None:
    ctx.lighting_changed()
    pname = int(pname)
    lm = ctx.light_model
    if pname == int(C.GL_LIGHT_MODEL_AMBIENT):
        if not vector:  # Mesa takes the scalar form as (param, 0, 0, 0)
            values = np.array([values[0], 0.0, 0.0, 0.0])
        lm.ambient = _vec4(values)
    elif pname == int(C.GL_LIGHT_MODEL_LOCAL_VIEWER):
        lm.local_viewer = bool(values[0])
    elif pname == int(C.GL_LIGHT_MODEL_TWO_SIDE):
        lm.two_side = bool(values[0])
    elif pname == int(C.GL_LIGHT_MODEL_COLOR_CONTROL):
        v = _enum_value(values[0])
        if v not in (int(C.GL_SINGLE_COLOR), int(C.GL_SEPARATE_SPECULAR_COLOR)):
            return _bad_enum(ctx, call, "colour control", v)
        lm.separate_specular = v == int(C.GL_SEPARATE_SPECULAR_COLOR)
    else:
        _bad_enum(ctx, call, "pname", pname)


@command
def glLightModelf(ctx, pname, param):
    _light_model(ctx, pname, _floats([param]), "glLightModelf", False)


@command
def glLightModeli(ctx, pname, param):
    _light_model(ctx, pname, _floats([param]), "glLightModeli", False)


@command
def glLightModelfv(ctx, pname, params):
    _light_model(ctx, pname, _floats(params), "glLightModelfv", True)


@command
def glLightModeliv(ctx, pname, params):
    v = _floats(params)
    if int(pname) == int(C.GL_LIGHT_MODEL_AMBIENT):
        v = v * INT_SCALE
    _light_model(ctx, pname, v, "glLightModeliv", True)


@command
def glColorMaterial(ctx, face, mode):
    if int(face) not in FACES:
        return _bad_enum(ctx, "glColorMaterial", "face", face)
    if int(mode) not in MATERIAL_FIELDS:
        return _bad_enum(ctx, "glColorMaterial", "mode", mode)
    ctx.color_material_face, ctx.color_material_mode = int(face), int(mode)
    ctx.track_color(ctx.current_color)  # GL: the material follows the colour at once


def _as_ints(values, pname: int):
    """glGet*iv of a colour maps [-1, 1] to [-2^31, 2^31 - 1] (GL 2.1 §6.1.2), others round."""
    if values is None:
        return None
    v = np.asarray(values, dtype=np.float64)
    colours = (int(C.GL_AMBIENT), int(C.GL_DIFFUSE), int(C.GL_SPECULAR), int(C.GL_EMISSION))
    v = np.floor(v / INT_SCALE) if int(pname) in colours else np.round(v)
    return v.astype(np.int32) if v.ndim else np.int32(v)


@command(listable=False)
def glGetLightiv(ctx, light, pname):
    return _as_ints(glGetLightfv.gl_impl(ctx, light, pname), pname)


@command(listable=False)
def glGetMaterialiv(ctx, face, pname):
    return _as_ints(glGetMaterialfv.gl_impl(ctx, face, pname), pname)
