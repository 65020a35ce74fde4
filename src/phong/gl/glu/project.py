"""GLU's projections between object and window coordinates: gluProject, gluUnProject,
gluUnProject4, and gluPickMatrix (GLU 1.3 §4.1-4.2, as libGLU computes them).

The matrices and viewport default to the current context's (PyOpenGL's optional
arguments); matrices are GL's column-major 16 values. gluProject and gluUnProject return
(x, y, z) as PyOpenGL does, gluUnProject4 (x, y, z, w); a singular matrix gives None
(GLU_FALSE in C).
"""

from __future__ import annotations

import numpy as np

from phong.gl.api.command import command, leading
from phong.gl.api.matrices import multiply
from phong.gl.context import GLArgumentError


def _numbers(value, n: int, call: str, what: str) -> np.ndarray:
    """At least n numbers from `value`, as float64, or GLArgumentError (ctypes' refusal)."""
    try:
        a = leading(value, n)
    except (TypeError, ValueError, OverflowError, MemoryError):  # a len() past memory
        a = np.zeros(0)
    if a.size < n:
        raise GLArgumentError(f"{call}: {what} is {value!r:.40}; expected {n} numbers")
    return a[:n]


def _inputs(ctx, model, proj, view, call: str):
    m = ctx.modelview if model is None else \
        _numbers(model, 16, call, "model").reshape(4, 4).T
    p = ctx.projection if proj is None else _numbers(proj, 16, call, "proj").reshape(4, 4).T
    v = ctx.viewport if view is None else tuple(_numbers(view, 4, call, "view"))
    return m, p, v


@command(listable=False)
def gluProject(ctx, objX, objY, objZ, model=None, proj=None, view=None):
    m, p, v = _inputs(ctx, model, proj, view, "gluProject")
    with np.errstate(all="ignore"):  # IEEE arithmetic, as C's
        clip = p @ (m @ np.array([objX, objY, objZ, 1.0], dtype=np.float64))
        if clip[3] == 0.0:
            return None
        ndc = clip[:3] / clip[3]
        return (float(v[0] + v[2] * (ndc[0] + 1) / 2), float(v[1] + v[3] * (ndc[1] + 1) / 2),
                float((ndc[2] + 1) / 2))


def _unproject(ctx, win, model, proj, view, call: str, near=0.0, far=1.0):
    m, p, v = _inputs(ctx, model, proj, view, call)
    with np.errstate(all="ignore"):  # IEEE arithmetic, as C's
        pm = p @ m
        if not np.isfinite(pm).all():
            return None
        try:
            inv = np.linalg.inv(pm)
        except np.linalg.LinAlgError:
            return None  # singular: GLU_FALSE
        x, y, z, w = (float(c) for c in win)
        ndc = np.array([(x - v[0]) / v[2] * 2 - 1, (y - v[1]) / v[3] * 2 - 1,
                        (z - near) / (far - near) * 2 - 1, w])
        return inv @ ndc


@command(listable=False)
def gluUnProject(ctx, winX, winY, winZ, model=None, proj=None, view=None):
    obj = _unproject(ctx, (winX, winY, winZ, 1.0), model, proj, view, "gluUnProject")
    if obj is None or obj[3] == 0.0:
        return None
    with np.errstate(all="ignore"):
        return tuple(float(c) for c in obj[:3] / obj[3])


@command(listable=False)
def gluUnProject4(ctx, winX, winY, winZ, clipW, model=None, proj=None, view=None,
                  nearVal=0.0, farVal=1.0):
    obj = _unproject(ctx, (winX, winY, winZ, clipW), model, proj, view, "gluUnProject4",
                     float(nearVal), float(farVal))
    return None if obj is None else tuple(float(c) for c in obj)


@command
def gluPickMatrix(ctx, x, y, delX, delY, viewport=None):
    """Restrict drawing to a delX x delY region centred on window (x, y): translate, then
    scale (libGLU's project.c); nothing for a non-positive region."""
    v = ctx.viewport if viewport is None else tuple(_numbers(viewport, 4, "gluPickMatrix",
                                                             "viewport"))
    x, y, dx, dy = (float(a) for a in (x, y, delX, delY))
    if not dx > 0 or not dy > 0:
        return
    m = np.eye(4)
    with np.errstate(all="ignore"):
        m[0, 3] = (v[2] - 2 * (x - v[0])) / dx
        m[1, 3] = (v[3] - 2 * (y - v[1])) / dy
        m[0, 0], m[1, 1] = v[2] / dx, v[3] / dy
    multiply(ctx, m)
