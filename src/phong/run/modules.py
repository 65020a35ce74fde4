"""PyOpenGL's modules, served by phong.gl while `phong run` runs a program.

`import OpenGL`, `from OpenGL.GL import *`, `from OpenGL.GLU import *`,
`from OpenGL.GLUT import *`, `import OpenGL.GL as gl`, and the submodules programs commonly
import (`OpenGL.GL.ARB.*`, `OpenGL.GL.VERSION.*`, `OpenGL.raw.GL.*`, `OpenGL.GLUT.freeglut`,
`OpenGL.constants`, `OpenGL.error`, `OpenGL._bytes`) resolve to modules holding phong.gl's
functions and constants, whatever PyOpenGL is installed or not: a finder first on
`sys.meta_path`, and the `OpenGL` entries of `sys.modules` set aside for the run and put
back after it. Each GL module also holds PyOpenGL's ctypes type names (GLfloat, GLint, ...),
for `(GLfloat * 4)(...)`, and the helpers its `import *` gives (as_8_bit...). What phong.gl
cannot serve (GLSL shaders, buffer objects through OpenGL.arrays.vbo, platform modules) is
an ImportError that says so.
"""

from __future__ import annotations

import contextlib
import ctypes
import importlib.abc
import importlib.machinery
import re
import sys
import types
from collections.abc import Iterator

CTYPES = {"GLfloat": ctypes.c_float, "GLclampf": ctypes.c_float, "GLdouble": ctypes.c_double,
          "GLclampd": ctypes.c_double, "GLint": ctypes.c_int, "GLuint": ctypes.c_uint,
          "GLsizei": ctypes.c_int, "GLenum": ctypes.c_uint, "GLbitfield": ctypes.c_uint,
          "GLshort": ctypes.c_short, "GLushort": ctypes.c_ushort, "GLbyte": ctypes.c_byte,
          "GLubyte": ctypes.c_ubyte, "GLboolean": ctypes.c_ubyte, "GLchar": ctypes.c_char,
          "GLvoid": None, "GLint64": ctypes.c_int64, "GLuint64": ctypes.c_uint64,
          "GLfloat_2": ctypes.c_float * 2, "GLfloat_3": ctypes.c_float * 3,
          "GLfloat_4": ctypes.c_float * 4, "GLdouble_2": ctypes.c_double * 2,
          "GLdouble_3": ctypes.c_double * 3, "GLdouble_4": ctypes.c_double * 4,
          "GLubyte_3": ctypes.c_ubyte * 3, "GLvoidp": ctypes.c_void_p}
NOT_SERVED = {
    "OpenGL.GL.shaders": "GLSL shaders need a GL 2.0 driver; phong.gl is fixed-function GL 1.x",
    "OpenGL.arrays.vbo": "buffer objects are not implemented by phong.gl; draw from client "
                         "arrays (glVertexPointer, glDrawArrays)",
    "OpenGL.GL.framebufferobjects": "framebuffer objects are not implemented by phong.gl",
    "OpenGL.osmesa": "phong run is the offscreen context; OSMesa is not used",
    "OpenGL.platform": "phong run needs no GL platform",
    "OpenGL.GLX": "phong run has no window system (GLX)",
    "OpenGL.WGL": "phong run has no window system (WGL)",
    "OpenGL.EGL": "phong run has no window system (EGL)",
    "OpenGL.GLE": "the GLE extrusion library is not implemented by phong.gl",
}


def _names(prefixes: tuple[str, ...], exclude: tuple[str, ...] = ()) -> dict:
    from phong import gl

    return {k: getattr(gl, k) for k in vars(gl)["__all__"]
            if k.startswith(prefixes) and not k.startswith(exclude)}


def _module(name: str, values: dict, doc: str) -> types.ModuleType:
    m = types.ModuleType(name, doc)
    m.__dict__.update(values)
    m.__all__ = [k for k in values if not k.startswith("_")]  # type: ignore[attr-defined]
    m.__path__ = []  # a package: its submodules import too
    m.__phong__ = True  # type: ignore[attr-defined]
    return m


def modules() -> dict[str, types.ModuleType]:
    """The modules a PyOpenGL program imports, by name, made of phong.gl's names."""
    from phong import __version__, gl

    errors = {"GLError": gl.GLError, "Error": gl.GLError, "GLerror": gl.GLError,
              "ArgumentError": gl.GLArgumentError, "GLUError": gl.GLError,
              "GLUerror": gl.GLError, "GLUTError": gl.GLError, "GLUTerror": gl.GLError,
              "NullFunctionError": gl.GLError}
    # the helpers PyOpenGL's modules export to `import *` (OpenGL._bytes and the like)
    extras = {**errors, "ctypes": ctypes, "sizeof": ctypes.sizeof, "as_8_bit": _as_8_bit,
              "bytes": bytes, "unicode": str, "long": int, "integer_types": (int,)}
    gl_names = {**_names(("gl", "GL_"), ("glu", "glut", "GLU_", "GLUT_")), **CTYPES, **extras}
    glu_names = {**_names(("glu", "GLU_")), "GLUquadric": gl.GLUquadric,
                 "GLUquadricObj": gl.GLUquadric, **extras}
    glut_names = {**_names(("glut", "GLUT_")), "HAVE_FREEGLUT": True, **extras}
    made = {
        "OpenGL.GL": _module("OpenGL.GL", gl_names, "phong.gl's GL 1.x, as OpenGL.GL"),
        "OpenGL.GLU": _module("OpenGL.GLU", glu_names, "phong.gl's GLU, as OpenGL.GLU"),
        "OpenGL.GLUT": _module("OpenGL.GLUT", glut_names, "phong.gl's GLUT, as OpenGL.GLUT"),
        "OpenGL.constants": _module("OpenGL.constants", {
            **CTYPES, **_names(("GL_", "GLU_", "GLUT_"))}, "PyOpenGL's constants and ctypes "
            "types, from phong.gl"),
        "OpenGL.error": _module("OpenGL.error", errors, "phong.gl's errors"),
        "OpenGL._bytes": _module("OpenGL._bytes", {k: extras[k] for k in (
            "as_8_bit", "bytes", "unicode", "long", "integer_types")}, "PyOpenGL's helpers"),
        "OpenGL.raw": _module("OpenGL.raw", {}, "the raw modules' package"),
        "OpenGL.arrays": _module("OpenGL.arrays", {}, "PyOpenGL's array package (phong.gl "
                                 "takes NumPy arrays, sequences and ctypes arrays itself)"),
    }
    root = _module("OpenGL", {
        "__version__": f"3.1.7 (phong {__version__})", "version": types.SimpleNamespace(
            __version__="3.1.7"), "ERROR_CHECKING": True, "ERROR_LOGGING": False,
        "ERROR_ON_COPY": False, "FULL_LOGGING": False, "ALLOW_NUMPY_SCALARS": True,
        "CONTEXT_CHECKING": False, "STORE_POINTERS": True, "UNSIGNED_BYTE_IMAGES_AS_STRING":
        True, "GL": made["OpenGL.GL"], "GLU": made["OpenGL.GLU"], "GLUT": made["OpenGL.GLUT"],
        "error": made["OpenGL.error"]}, "phong.gl standing in for PyOpenGL (phong run)")
    made["OpenGL"] = root
    return made


def _as_8_bit(x, encoding: str = "utf-8") -> bytes:
    """PyOpenGL's as_8_bit: str encoded, bytes as they are."""
    return x.encode(encoding) if isinstance(x, str) else bytes(x)


def _family(name: str) -> str | None:
    """The served module a submodule name stands for: OpenGL.GL.ARB.x -> OpenGL.GL."""
    parts = name.split(".")
    if parts[:2] == ["OpenGL", "raw"] and len(parts) > 2:
        parts = ["OpenGL", *parts[2:]]
    for head in ("GLUT", "GLU", "GL"):
        if len(parts) >= 2 and parts[1] == head:
            return f"OpenGL.{head}"
    return None


class _Finder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    def __init__(self, served: dict[str, types.ModuleType]):
        self.served = served

    def find_spec(self, fullname, path=None, target=None):
        if fullname != "OpenGL" and not fullname.startswith("OpenGL."):
            return None
        return importlib.machinery.ModuleSpec(fullname, self, is_package=True)

    def create_module(self, spec):
        name = spec.name
        for prefix, why in NOT_SERVED.items():
            if name == prefix or name.startswith(prefix + "."):
                raise ImportError(f"{name}: {why} (phong run serves OpenGL.GL, OpenGL.GLU "
                                  "and OpenGL.GLUT from phong.gl)", name=name)
        if name in self.served:
            return self.served[name]
        parent, _, last = name.rpartition(".")
        if re.match(r"(gl|GL_|glu|GLU_|glut|GLUT_)", last) and not re.match(
                r"GL_\d", last):  # `from OpenGL.GL import glNothing`: a name, not a module
            raise ImportError(f"cannot import name {last!r} from {parent!r}: phong.gl has no "
                              f"{last} (it serves GL 1.x, GLU and GLUT)", name=name)
        family = _family(name)
        if family is None:
            raise ImportError(f"{name} is not served by phong run (it serves OpenGL.GL, "
                              "OpenGL.GLU, OpenGL.GLUT and their submodules from phong.gl)",
                              name=name)
        return _alias(name, self.served[family])

    def exec_module(self, module):
        return None


def _alias(name: str, of: types.ModuleType) -> types.ModuleType:
    values = {k: v for k, v in of.__dict__.items() if not k.startswith("__")}
    return _module(name, values, f"{of.__name__}'s names, as {name}")


@contextlib.contextmanager
def served() -> Iterator[dict[str, types.ModuleType]]:
    """While active, `import OpenGL...` gives phong.gl's modules; then sys.modules and
    sys.meta_path are as they were."""
    made = modules()
    finder = _Finder(made)
    saved = {k: v for k, v in sys.modules.items() if k == "OpenGL" or k.startswith("OpenGL.")}
    for k in saved:
        del sys.modules[k]
    sys.meta_path.insert(0, finder)
    try:
        yield made
    finally:
        with contextlib.suppress(ValueError):
            sys.meta_path.remove(finder)
        for k in [k for k in sys.modules if k == "OpenGL" or k.startswith("OpenGL.")]:
            del sys.modules[k]
        sys.modules.update(saved)
