"""The GL 1.0-1.5, GLU and GLUT names PyOpenGL exports, read from PyOpenGL itself.

phong.gl commits them (`phong.gl.api.names`, `phong.gl.enumerants`) so that it does not need
PyOpenGL at run time; `tests/test_gl_names.py` checks the committed lists against these.
Regenerate both modules with

    PYOPENGL_PLATFORM=osmesa python tests/gl/pyopengl_names.py

Each function is written `name(param,...;kinds)`: the C parameters' names and one letter
each (`phong.gl.api.signatures`: i an integer, f a number, * anything, optional ones after
"|"). Pointers are `*`: PyOpenGL takes arrays, sequences, bytes, None or an offset there.
"""

from __future__ import annotations

import ctypes
import importlib
import inspect
import os
import re
import sys
import textwrap
from pathlib import Path

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

VERSIONS = ("GL_1_0", "GL_1_1", "GL_1_2", "GL_1_3", "GL_1_4", "GL_1_5")
ROOT = Path(__file__).resolve().parents[2] / "src" / "phong" / "gl"
_INTS = (ctypes.c_int, ctypes.c_uint, ctypes.c_ubyte, ctypes.c_byte, ctypes.c_short,
         ctypes.c_ushort, ctypes.c_long, ctypes.c_ulong, ctypes.c_longlong,
         ctypes.c_ulonglong, ctypes.c_int8, ctypes.c_uint8, ctypes.c_int16, ctypes.c_uint16,
         ctypes.c_int32, ctypes.c_uint32, ctypes.c_int64, ctypes.c_uint64, ctypes.c_size_t,
         ctypes.c_ssize_t)
_REALS = (ctypes.c_float, ctypes.c_double)
# PyOpenGL computes the count from the array in these: the first argument is either
_EITHER = {"glDeleteTextures": "*|*", "glDeleteBuffers": "*|*", "glDeleteQueries": "*|*",
           "glAreTexturesResident": "*|**", "glPrioritizeTextures": "*|**",
           "glGenQueries": "i|*", "glBufferData": "i*|**", "glBufferSubData": "i*|**",
           "glutInit": "|*"}
# the C form and PyOpenGL's shorter one (the output array made and returned)
_OUTPUT = re.compile(r"^(glGet|gluGet|glGen|glSelectBuffer|glFeedbackBuffer|glReadPixels"
                     r"|glutGet)")


def _kind(t) -> str:
    if t in _INTS or (isinstance(t, type) and issubclass(t, _INTS)):
        return "i"
    if t in _REALS or (isinstance(t, type) and issubclass(t, _REALS)):
        return "f"
    return "*"


def _raw(f):
    """(argument names, argument types) of the C function under PyOpenGL's wrappers."""
    for g in (f, getattr(f, "wrappedOperation", None), getattr(f, "__wrapped__", None)):
        if g is not None and getattr(g, "argNames", None) is not None \
                and getattr(g, "argtypes", None) is not None:
            return list(g.argNames), list(g.argtypes)
    return None, None


def describe(name: str, f) -> str:
    """`name(param,...;kinds)` for one PyOpenGL function."""
    names, types = _raw(f)
    try:
        sig = inspect.signature(f)
        params = [p for p in sig.parameters.values()
                  if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
        real = not any(p.kind == p.VAR_POSITIONAL for p in sig.parameters.values()) \
            or bool(params)
    except (TypeError, ValueError):
        params, real = [], False
    if real and params and names is None:  # a Python function of PyOpenGL's
        kinds = "".join("*" for _ in params)
        first_opt = next((i for i, p in enumerate(params) if p.default is not p.empty),
                         len(params))
        kinds = kinds[:first_opt] + "|" + kinds[first_opt:] if first_opt < len(params) \
            else kinds
        return f"{name}({','.join(p.name for p in params)};{kinds})"
    if names is None:
        names, types = [p.name for p in params] or [], []
    kinds = [_kind(t) for t in types] if types else ["*"] * len(names)
    if name in _EITHER:
        k = _EITHER[name]
        width = len(k.replace("|", ""))
        names = (names + [f"arg{i}" for i in range(len(names), width)])[:width] if width \
            else ["args"]
        return f"{name}({','.join(names)};{k})"
    if real and params and [p.name for p in params] != names:  # PyOpenGL's own form
        names = [p.name for p in params]
        kinds = ["*"] * len(names)
        opt = next((i for i, p in enumerate(params) if p.default is not p.empty), len(params))
        return f"{name}({','.join(names)};{''.join(kinds[:opt])}|{''.join(kinds[opt:])})"
    text = "".join(kinds)
    if _OUTPUT.match(name):  # trailing output pointers may be left out
        n = len(text.rstrip("*"))
        if n < len(text):
            text = text[:n] + "|" + text[n:]
    return f"{name}({','.join(names)};{text})"


def gl_functions() -> dict[str, list[str]]:
    out = {}
    for v in VERSIONS:
        m = importlib.import_module(f"OpenGL.GL.VERSION.{v}")
        out[v] = sorted(describe(k, getattr(m, k)) for k in dir(m)
                        if k.startswith("gl") and callable(getattr(m, k))
                        and not re.match(r"glInit.*VERSION$", k))
    seen: set[str] = set()
    for v in VERSIONS:  # each name once, in the first version that has it
        out[v] = [e for e in out[v] if e.split("(")[0] not in seen]
        seen |= {e.split("(")[0] for e in out[v]}
    return out


def glu_glut_functions() -> dict[str, list[str]]:
    from OpenGL import GLU, GLUT

    return {"GLU": sorted(describe(k, getattr(GLU, k)) for k in dir(GLU)
                          if k.startswith("glu") and callable(getattr(GLU, k))),
            "GLUT": sorted(describe(k, getattr(GLUT, k)) for k in dir(GLUT)
                           if k.startswith("glut") and callable(getattr(GLUT, k)))}


def functions() -> dict[str, list[str]]:
    return {**gl_functions(), **glu_glut_functions()}


# freeglut's font handles on Windows (elsewhere they are addresses of its font tables)
FONTS = {"GLUT_STROKE_ROMAN": 0, "GLUT_STROKE_MONO_ROMAN": 1, "GLUT_BITMAP_9_BY_15": 2,
         "GLUT_BITMAP_8_BY_13": 3, "GLUT_BITMAP_TIMES_ROMAN_10": 4,
         "GLUT_BITMAP_TIMES_ROMAN_24": 5, "GLUT_BITMAP_HELVETICA_10": 6,
         "GLUT_BITMAP_HELVETICA_12": 7, "GLUT_BITMAP_HELVETICA_18": 8}


def constants() -> dict[str, dict[str, int]]:
    from OpenGL import GLU, GLUT

    gl: dict[str, int] = {}
    for v in VERSIONS:
        m = importlib.import_module(f"OpenGL.raw.GL.VERSION.{v}")
        gl.update({k: int(getattr(m, k)) for k in dir(m)
                   if k.startswith("GL_") and isinstance(getattr(m, k), int)})
    glu = {k: int(getattr(GLU, k)) for k in dir(GLU)
           if k.startswith("GLU_") and isinstance(getattr(GLU, k), int)}
    glut = {k: int(getattr(GLUT, k)) for k in dir(GLUT)
            if k.startswith("GLUT_") and isinstance(getattr(GLUT, k), int)}
    glut.update(FONTS)
    return {"GL": dict(sorted(gl.items())), "GLU": dict(sorted(glu.items())),
            "GLUT": dict(sorted(glut.items()))}


def _block(name: str, items: list[str]) -> str:
    body = textwrap.fill(" ".join(items), width=96, break_long_words=False,
                         break_on_hyphens=False)
    return f'{name} = """\n{body}\n"""\n'


HEAD = '''"""{what}

Generated from PyOpenGL {version} by `tests/gl/pyopengl_names.py` (which
`tests/test_gl_names.py` compares with PyOpenGL, where it is installed); not edited by hand.
{how}"""

'''


def write() -> None:
    import OpenGL

    fns = functions()
    text = HEAD.format(
        what="The functions of GL 1.0-1.5, GLU and GLUT that PyOpenGL exports, with their C "
             "parameters.", version=OpenGL.__version__,
        how="Each is `name(param,...;kinds)`, one kind letter per parameter "
            "(`phong.gl.api.signatures`;\noptional ones after \"|\"). `phong.gl` defines "
            "every one (tests/test_gl_names.py).\n")
    text += "".join(_block(k, v) + "\n" for k, v in fns.items())
    text += "GROUPS = (" + ", ".join(f'"{k}"' for k in fns) + ")\n"
    (ROOT / "api" / "names.py").write_text(text)
    consts = constants()
    text = HEAD.format(what="The enumerants of GL 1.0-1.5, GLU and GLUT that PyOpenGL exports, "
                            "as NAME=value.", version=OpenGL.__version__,
                       how="`phong.gl.constants` makes them GLenums, after its own table.\n")
    for k, v in consts.items():
        text += _block(k, [f"{n}={hex(x)}" for n, x in v.items()]) + "\n"
    (ROOT / "enumerants.py").write_text(text.rstrip("\n") + "\n")


if __name__ == "__main__":
    write()
    sys.exit(0)
