"""PyOpenGL's suffix-less conveniences, which classic Python programs call: glVertex,
glColor, glRasterPos (the variant chosen by the number of arguments, or one sequence),
glNormal, glTexCoord, glRotate, glScale, glTranslate (the double variants), glLight,
glMaterial and glTexParameter (the scalar or vector variant chosen by the parameter).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from phong.gl.api import geometry, lighting, matrices, pixels, textures
from phong.gl.context import GLArgumentError


def _numbers(name: str, args: tuple, sizes: tuple[int, ...]) -> tuple:
    """The arguments, or the one sequence given, as a tuple whose length is in `sizes`."""
    if len(args) == 1 and not np.isscalar(args[0]):
        try:
            n = len(args[0])
            if n > 4:  # only 2 to 4 are ever read: no need to look at more
                raise GLArgumentError(f"{name} takes {' or '.join(map(str, sizes))} numbers "
                                      f"(or one sequence of them), a sequence of {n} given")
            a = np.asarray(args[0])
            if a.dtype.kind not in "biuf":
                raise TypeError(a.dtype)
            args = tuple(a.astype(np.float64).reshape(-1))
        except (TypeError, ValueError, OverflowError, MemoryError):
            raise GLArgumentError(f"{name}: {args[0]!r:.40} is not a sequence of numbers") \
                from None
    if len(args) not in sizes:
        raise GLArgumentError(f"{name} takes {' or '.join(map(str, sizes))} numbers (or one "
                              f"sequence of them), {len(args)} given")
    return args


def glVertex(*args):
    """glVertex(x, y[, z[, w]]) or glVertex(sequence): glVertex2d/3d/4d by the count (the
    values go on as given: the command checks them)."""
    v = _numbers("glVertex", args, (2, 3, 4))
    return vars(geometry)[f"glVertex{len(v)}d"](*v)


def glColor(*args):
    """glColor(r, g, b[, a]) or glColor(sequence): glColor3d or glColor4d by the count."""
    v = _numbers("glColor", args, (3, 4))
    return vars(geometry)[f"glColor{len(v)}d"](*v)


def glRasterPos(*args):
    """glRasterPos(x, y[, z[, w]]) or glRasterPos(sequence): glRasterPos2d/3d/4d."""
    v = _numbers("glRasterPos", args, (2, 3, 4))
    return vars(pixels)[f"glRasterPos{len(v)}d"](*v)


def _vector(param) -> bool:
    """Whether a parameter is an array (sequence, NumPy or ctypes array), not one number."""
    return not isinstance(param, (str, bytes)) and (
        isinstance(param, (Sequence, np.ndarray)) or hasattr(param, "__len__"))


def glMaterial(face, pname, param):
    """glMaterialfv for an array (as PyOpenGL, a ctypes one too), glMaterialf for one
    number."""
    if _vector(param):
        return lighting.glMaterialfv(face, pname, param)
    return lighting.glMaterialf(face, pname, param)


def glLight(light, pname, param):
    """glLightfv for an array, glLightf for one number (GL_SPOT_CUTOFF, 45.0)."""
    if _vector(param):
        return lighting.glLightfv(light, pname, param)
    return lighting.glLightf(light, pname, param)


def glTexParameter(target, pname, param):
    """glTexParameterfv for a sequence, glTexParameteri for an integer, glTexParameterf
    otherwise."""
    if _vector(param):
        return textures.glTexParameterfv(target, pname, param)
    if isinstance(param, (int, np.integer)):
        return textures.glTexParameteri(target, pname, param)
    return textures.glTexParameterf(target, pname, param)


glNormal = geometry.glNormal3d
glTexCoord = vars(geometry)["glTexCoord2d"]
glRotate = matrices.glRotated
glScale = matrices.glScaled
glTranslate = matrices.glTranslated
