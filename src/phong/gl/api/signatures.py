"""Each GL command's argument types, from gl.h, checked at the call as PyOpenGL checks them.

PyOpenGL hands arguments to the C functions through ctypes, which refuses what the C type
cannot take: a GLenum, GLint, GLsizei or GLboolean takes an integer (an int, a bool, a NumPy
integer: anything with __index__; not a float, not a str); a GLfloat or GLdouble takes a
real number (anything with __float__ or __index__; not a str); a `const GLfloat *` takes a
sequence or array of numbers. phong.gl checks the same at the call and raises
`GLArgumentError` (a TypeError) naming the command, the argument and what it expected,
instead of storing a bad value that fails later, far from the line that passed it.

A signature is a string of one letter per argument, optional ones after "|":

    i  an integer type (GLenum, GLint, GLuint, GLsizei, GLboolean, GLbitfield)
    f  a floating-point type (GLfloat, GLdouble, GLclampf, GLclampd)
    v  a pointer to numbers; vN: at least N of them (the command reads N; without N, at
       least one, and the command sees to how many its parameter needs)
    p  client memory read at draw time (glVertexPointer, glDrawElements, glCallLists)
    q  a GLUquadric
    *  anything (PyOpenGL's own optional arguments)
"""

from __future__ import annotations

import functools
import inspect
import numbers
import operator
import re

import numpy as np

from phong.gl.api import names as _names
from phong.gl.constants import GLenum
from phong.gl.context import GLArgumentError

EXPECTED = {"i": "an integer (GLenum, GLint, GLsizei)", "f": "a number (GLfloat)",
            "v": "a sequence or array of numbers", "p": "an array, a sequence or a buffer",
            "q": "a GLUquadric from gluNewQuadric()", "*": "anything"}

SIGNATURES: dict[str, str] = {
    "glBegin": "i", "glEnd": "", "glBlendFunc": "ii", "glCallList": "i", "glCallLists": "iip",
    "glClear": "i", "glClearColor": "ffff", "glClearDepth": "f", "glColorMask": "iiii",
    "glColorMaterial": "ii", "glColorPointer": "iiip", "glCullFace": "i",
    "glDeleteLists": "ii", "glDepthFunc": "i", "glDepthMask": "i", "glDisable": "i",
    "glDisableClientState": "i", "glDrawArrays": "iii", "glDrawElements": "iiip",
    "glEdgeFlag": "i", "glEdgeFlagv": "v", "glEnable": "i", "glEnableClientState": "i",
    "glEndList": "", "glFinish": "", "glFlush": "", "glFrontFace": "i", "glFrustum": "ffffff",
    "glGenLists": "i", "glGetBooleanv": "i", "glGetDoublev": "i", "glGetFloatv": "i",
    "glGetIntegerv": "i", "glGetError": "", "glGetLightfv": "ii", "glGetMaterialfv": "ii",
    "glGetString": "i", "glHint": "ii", "glIsEnabled": "i", "glIsList": "i",
    "glLightModelf": "if", "glLightModelfv": "iv", "glLightModeli": "ii",
    "glLightModeliv": "iv", "glLightf": "iif", "glLightfv": "iiv", "glLighti": "iii",
    "glLightiv": "iiv", "glLineWidth": "f", "glListBase": "i", "glLoadIdentity": "",
    "glLoadMatrixf": "v16",
    "glMaterialf": "iif", "glMaterialfv": "iiv", "glMateriali": "iii", "glMaterialiv": "iiv",
    "glMatrixMode": "i", "glMultMatrixf": "v16", "glNewList": "ii", "glNormal3f": "fff",
    "glNormal3fv": "v3", "glNormalPointer": "iip", "glOrtho": "ffffff", "glPixelStoref": "if",
    "glPixelStorei": "ii", "glPointSize": "f", "glPolygonMode": "ii", "glPolygonOffset": "ff",
    "glPopMatrix": "", "glPushMatrix": "", "glReadPixels": "iiiiii|**", "glRectf": "ffff",
    "glRecti": "iiii", "glRectfv": "v2v2", "glRotatef": "ffff", "glScalef": "fff",
    "glShadeModel": "i", "glTranslatef": "fff", "glVertexPointer": "iiip",
    "glViewport": "iiii",
    "gluCylinder": "qfffii", "gluDeleteQuadric": "q", "gluDisk": "qffii", "gluErrorString": "i",
    "gluLookAt": "fffffffff", "gluNewQuadric": "", "gluOrtho2D": "ffff",
    "gluPerspective": "ffff", "gluQuadricDrawStyle": "qi", "gluQuadricNormals": "qi",
    "gluQuadricOrientation": "qi", "gluSphere": "qfii",
    "glutSolidCone": "ffii", "glutSolidCube": "f", "glutSolidSphere": "fii",
    "glutSolidTeapot": "f", "glutSolidTorus": "ffii", "glutSolidCylinder": "ffii",
    "glNormal3bv": "v3", "glNormal3sv": "v3", "glNormal3iv": "v3",
    "gluProject": "fff|***", "gluUnProject": "fff|***",
"gluPartialDisk": "qffiiff", "gluQuadricTexture": "qi",
    "gluGetString": "i", "gluCheckExtension": "**", "glDrawRangeElements": "iiiiip",
    "glMultiDrawArrays": "ippi", "glMultiDrawElements": "ipi*i", "glArrayElement": "i",
    "glInterleavedArrays": "iip", "glGetPointerv": "i|*", "glPushAttrib": "i",
    "glPopAttrib": "", "glPushClientAttrib": "i", "glPopClientAttrib": "",
    "glGetLightiv": "ii", "glGetMaterialiv": "ii", "gluQuadricCallback": "q|**",
    "glLoadTransposeMatrixf": "v16", "glMultTransposeMatrixf": "v16",
    "gluPickMatrix": "ffff|v4", "gluUnProject4": "ffff|***ff",
    "glTexEnvfv": "iiv", "glTexEnviv": "iiv", "glTexParameterfv": "iiv",
    "glTexParameteriv": "iiv", "glTexGenfv": "iiv", "glTexGeniv": "iiv", "glTexGendv": "iiv",
    "glTexCoordPointer": "iiip", "gluBuild2DMipmaps": "iiiiiip",
}
for _n in (1, 2, 3, 4):  # glTexCoord, glVertex, glRasterPos, glWindowPos; glColor below
    for _t in "fdis":
        SIGNATURES[f"glTexCoord{_n}{_t}"] = ("f" if _t in "fd" else "i") * _n
        SIGNATURES[f"glTexCoord{_n}{_t}v"] = f"v{_n}"
        if _n > 1:
            SIGNATURES[f"glVertex{_n}{_t}"] = ("f" if _t in "fd" else "i") * _n
            SIGNATURES[f"glVertex{_n}{_t}v"] = f"v{_n}"
            SIGNATURES[f"glRasterPos{_n}{_t}"] = ("f" if _t in "fd" else "i") * _n
            SIGNATURES[f"glRasterPos{_n}{_t}v"] = f"v{_n}"
        if 1 < _n < 4:
            SIGNATURES[f"glWindowPos{_n}{_t}"] = ("f" if _t in "fd" else "i") * _n
            SIGNATURES[f"glWindowPos{_n}{_t}v"] = f"v{_n}"
for _n in (3, 4):
    for _t in ("f", "d", "ub", "us", "ui", "b", "s", "i"):
        SIGNATURES[f"glColor{_n}{_t}"] = ("f" if _t in "fd" else "i") * _n
        SIGNATURES[f"glColor{_n}{_t}v"] = f"v{_n}"

# every other GL 1.x, GLU and GLUT command: its C parameters as PyOpenGL names them
C_SIGNATURES: dict[str, tuple[list[str], str]] = {
    m[1]: (m[2].split(",") if m[2] else [], m[3])
    for group in _names.GROUPS
    for m in re.finditer(r"(\w+)\(([^;]*);([^)]*)\)", getattr(_names, group))}

# the parameters of commands implemented with *args, by name without size and type
PARAMETERS = {"glColor": ["red", "green", "blue", "alpha"], "glTexCoord": ["s", "t", "r", "q"],
              "glEdgeFlag": ["flag"]}

_REALS = (float, np.float64, np.float32)
# types that need no test (a plain int is tested: one too large for a C integer or a float
# is refused, where ctypes would raise OverflowError or keep only its low bits)
_FAST = {"i": (GLenum, bool, np.int32, np.int64, np.uint32), "f": _REALS, "p": (np.ndarray,)}


def _is_integer(a) -> bool:
    if isinstance(a, (str, bytes)) or not hasattr(type(a), "__index__"):
        return False
    try:
        i = operator.index(a)
    except TypeError:  # an array of more than one number (ndarray has __index__)
        return False
    return -2**63 <= i < 2**64  # a C integer of at most 64 bits


def _is_real(a) -> bool:
    if isinstance(a, (str, bytes, complex)) or isinstance(a, np.ndarray) and a.size != 1:
        return False
    if not (hasattr(type(a), "__float__") or hasattr(type(a), "__index__")):
        return False
    try:
        float(np.asarray(a).reshape(-1)[0]) if isinstance(a, np.ndarray) else float(a)
    except (OverflowError, TypeError, ValueError):
        return False  # 10**400: no float holds it
    return True


def _size(a) -> int:
    """How many numbers the array argument `a` holds; -1 if it is not numbers."""
    if type(a) in (tuple, list) and all(type(x) in _REALS for x in a):
        return len(a)  # the common case, without building an array
    if type(a) in (tuple, list) and all(type(x) is int for x in a):
        return len(a) if all(abs(x) < 2**63 for x in a) else -1
    if isinstance(a, (str, bytes, bytearray, memoryview)) or isinstance(a, numbers.Number):
        return -1
    try:
        v = np.asarray(a)
    except (TypeError, ValueError, OverflowError, MemoryError):  # MemoryError: a sequence
        return -1  # whose len() is larger than memory
    return v.size if v.dtype.kind in "biuf" else -1


def _is_memory(a) -> bool:
    return not isinstance(a, (str, numbers.Number)) and a is not None


def _is_quadric(a) -> bool:
    from phong.gl.glu.quadrics import GLUquadric

    return isinstance(a, GLUquadric)


_TESTS = {"i": _is_integer, "f": _is_real, "p": _is_memory, "q": _is_quadric,
          "*": lambda a: True}
_TOKEN = re.compile(r"([ifvpq*])(\d*)")


def checked(f):
    """A command that needs no context (gluNewQuadric, gluErrorString), checked as the rest."""
    check = checker(f.__name__, positional(f))

    @functools.wraps(f)
    def call(*args):
        check(args)
        return f(*args)

    return call


def positional(f, skip: int = 0) -> list[str]:
    """The names of f's positional parameters after the first `skip`."""
    kinds = (inspect.Parameter.POSITIONAL_ONLY, inspect.Parameter.POSITIONAL_OR_KEYWORD)
    return [p.name for p in inspect.signature(f).parameters.values() if p.kind in kinds][skip:]


def pointers(name: str) -> tuple[tuple[int, int], ...]:
    """(index, numbers the command reads at most) of each `v` argument of `name`: what a
    display list copies when it compiles the call (vN: N; v: up to LIST_POINTER_LIMIT)."""
    sig = SIGNATURES.get(name)
    if sig is None and name in C_SIGNATURES:
        sig = C_SIGNATURES[name][1]
    tokens = _TOKEN.findall((sig or "").replace("|", ""))
    return tuple((i, int(n) if n else LIST_POINTER_LIMIT)
                 for i, (k, n) in enumerate(tokens) if k == "v")


# the most numbers a `v` argument without a size is read to, where a list copies it (GL 1.x's
# longest are a 4x4 matrix and a 32x32 polygon stipple)
LIST_POINTER_LIMIT = 4096


def checker(name: str, params: list[str]):
    """check(args) for the command `name` with parameter names `params`, raising
    GLArgumentError for a wrong count or type; None for a command with no signature."""
    sig = SIGNATURES.get(name)
    if sig is None and name in C_SIGNATURES:
        sig = C_SIGNATURES[name][1]
    if sig is None:
        return None
    required, _, optional = sig.partition("|")
    tokens = _TOKEN.findall(required) + _TOKEN.findall(optional)
    kinds = [k for k, _ in tokens]
    least = [int(n or 1) for _, n in tokens]  # numbers a pointer argument must hold
    lo, hi = len(_TOKEN.findall(required)), len(tokens)
    fast = tuple(_FAST.get(k, ()) for k in kinds)  # types that need no test
    tests = tuple(_TESTS.get(k) for k in kinds)
    given = params or PARAMETERS.get(re.sub(r"\d(f|d|i|s|ub|us)v?$|v$", "", name), [])
    names = (list(given) + [f"argument {i + 1}" for i in range(hi)])[:hi]
    takes = f"{lo}" if lo == hi else f"{lo} to {hi}"

    def check(args: tuple) -> None:
        """The full check: the count, then each argument against its kind."""
        n = len(args)
        if n < lo or n > hi:
            raise GLArgumentError(f"{name} takes {takes} argument{'s' * (hi != 1)} "
                                  f"({', '.join(names)}), {n} given")
        for i in range(n):
            a = args[i]
            if type(a) in fast[i]:
                continue
            test = tests[i]
            if test is None:  # a pointer to numbers
                size = _size(a)
                if size >= least[i]:
                    continue
                if size >= 0:
                    raise GLArgumentError(f"{name}: {names[i]} holds {size} number"
                                          f"{'s' * (size != 1)}; expected at least {least[i]}")
            elif test(a):
                continue
            shown = " ".join(repr(a).split())  # an array's repr is on several lines
            shown = shown if len(shown) <= 40 else shown[:37] + "..."
            raise GLArgumentError(f"{name}: {names[i]} is {shown} ({type(a).__name__}); "
                                  f"expected {EXPECTED[kinds[i]]}")

    # the hot commands (glNormal3f, glColor3f, glTranslatef, glEnable) take 1 to 4 plain
    # numbers: test their types inline and run the full check only when one is not plain
    if lo != hi or hi > 4 or not all(fast):
        return check
    f0, f1, f2, f3 = (*fast, (), (), (), ())[:4]
    if hi == 0:
        def quick(args: tuple) -> None:
            if args:
                check(args)
    elif hi == 1:
        def quick(args: tuple) -> None:
            if len(args) != 1 or type(args[0]) not in f0:
                check(args)
    elif hi == 2:
        def quick(args: tuple) -> None:
            if len(args) != 2 or type(args[0]) not in f0 or type(args[1]) not in f1:
                check(args)
    elif hi == 3:
        def quick(args: tuple) -> None:
            if len(args) != 3:
                return check(args)
            a, b, c = args
            if type(a) not in f0 or type(b) not in f1 or type(c) not in f2:
                check(args)
    else:
        def quick(args: tuple) -> None:
            if len(args) != 4:
                return check(args)
            a, b, c, d = args
            if type(a) not in f0 or type(b) not in f1 or type(c) not in f2 or \
                    type(d) not in f3:
                check(args)

    return quick
