"""Run a GL program on real OpenGL: Mesa's llvmpipe through PyOpenGL and OSMesa.

The programs take one argument, a namespace with the GL, GLU and GLUT names (PyOpenGL's
for Mesa, `phong.gl` for phong), so the same code runs on both.
"""

from __future__ import annotations

import contextlib
import os
import types

import numpy as np

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

_namespace = None
_why = None


def _unlock_freeglut() -> bool:
    """Let freeglut's solids draw into an OSMesa context without glutInit (which wants an X
    display): its state struct starts {Position {-1, -1, 0}, Size {300, 300, 1},
    DisplayMode, Initialised}; recognise that layout, then mark it initialised (drawing
    needs no window since freeglut 3.2). False where freeglut is absent or unrecognised."""
    import ctypes
    import ctypes.util

    try:
        from OpenGL.platform import PLATFORM

        lib = PLATFORM.GLUT
    except Exception:  # noqa: BLE001 - no GLUT library
        name = ctypes.util.find_library("glut")
        if not name:
            return False
        lib = ctypes.CDLL(name)
    try:
        state = (ctypes.c_int32 * 8).in_dll(lib, "fgState")
    except (ValueError, AttributeError):
        return False
    raw = (ctypes.c_uint8 * 32).from_address(ctypes.addressof(state))
    if raw[28] == 1:
        return True
    if not (list(state[:2]) == [-1, -1] and list(state[3:5]) == [300, 300] and raw[28] == 0):
        return False
    raw[28] = 1
    return True


def glut_available() -> bool:
    ns, _ = mesa_namespace()
    return ns is not None and hasattr(ns, "glutSolidTeapot")


def mesa_namespace():
    """(namespace, None) or (None, the reason Mesa cannot be used)."""
    global _namespace, _why
    if _namespace is not None or _why is not None:
        return _namespace, _why
    try:
        import OpenGL

        OpenGL.ERROR_CHECKING = False  # return errors through glGetError, as GL does
        from OpenGL import GL, GLU, osmesa

        ns = types.SimpleNamespace()
        for mod in (GL, GLU):
            for k in dir(mod):
                if k.startswith(("gl", "GL")):
                    setattr(ns, k, getattr(mod, k))
        if _unlock_freeglut():
            from OpenGL import GLUT

            for k in dir(GLUT):
                if k.startswith(("glutSolid", "glutWire")):
                    setattr(ns, k, getattr(GLUT, k))
        ns._osmesa = osmesa
        ns._GL = GL
        _namespace = ns
    except Exception as e:  # noqa: BLE001 - any failure means "no Mesa here"
        _why = f"PyOpenGL with OSMesa is not available ({type(e).__name__}: {e})"
    return _namespace, _why


@contextlib.contextmanager
def mesa_context(width: int, height: int):
    """A current width x height OSMesa context (RGBA8, 24-bit depth, compatibility
    profile) for the block; yields the Mesa namespace (`mesa_namespace`)."""
    ns, why = mesa_namespace()
    if ns is None:
        raise RuntimeError(why)
    GL, osmesa = ns._GL, ns._osmesa
    ctx = osmesa.OSMesaCreateContextAttribs(
        [osmesa.OSMESA_FORMAT, GL.GL_RGBA, osmesa.OSMESA_DEPTH_BITS, 24,
         osmesa.OSMESA_PROFILE, osmesa.OSMESA_COMPAT_PROFILE, 0], None)
    buf = (GL.GLubyte * (width * height * 4))()
    try:
        if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, width, height):
            raise RuntimeError("OSMesaMakeCurrent failed")
        yield ns
    finally:
        osmesa.OSMesaDestroyContext(ctx)


def run_mesa(program, width: int, height: int):
    """(rgb (H, W, 3) uint8, depth (H, W) float32), top row first, from Mesa."""
    with mesa_context(width, height) as ns:
        program(ns)
        ns._GL.glFinish()
        return read_back(ns._GL, width, height)


def read_back(g, width: int, height: int):
    """(rgb (H, W, 3) uint8, depth (H, W) float32), top row first, through glReadPixels as
    PyOpenGL returns it (the same code for Mesa and for phong.gl)."""
    rgb = g.glReadPixels(0, 0, width, height, g.GL_RGB, g.GL_UNSIGNED_BYTE)
    rgb = np.frombuffer(bytes(rgb), dtype=np.uint8).reshape(height, width, 3)
    depth = g.glReadPixels(0, 0, width, height, g.GL_DEPTH_COMPONENT, g.GL_FLOAT)
    depth = np.asarray(depth, dtype=np.float32).reshape(height, width)
    return rgb[::-1].copy(), depth[::-1].copy()


def run_phong(program, width: int, height: int):
    """(rgb, depth) top row first, from phong.gl."""
    from phong import gl

    gl.Context(width, height)
    program(gl)
    gl.glFinish()
    return read_back(gl, width, height)


def edge_mask(depth_a: np.ndarray, depth_b: np.ndarray, crease: float = 1e-3) -> np.ndarray:
    """Pixels within one pixel of a silhouette or depth edge in either image.

    Window depth is affine in screen space across a triangle, so its second difference is
    zero inside a plane: a silhouette (coverage changes) or a depth edge (the second
    difference of depth exceeds `crease`) marks a pixel, then the mark grows by one pixel.
    """
    edges = np.zeros(depth_a.shape, dtype=bool)
    for d in (depth_a.astype(np.float64), depth_b.astype(np.float64)):
        covered = d < 1.0
        p = np.pad(d, 1, mode="edge")
        c = np.pad(covered, 1, mode="edge")
        ddx = np.abs(p[1:-1, 2:] - 2 * p[1:-1, 1:-1] + p[1:-1, :-2])
        ddy = np.abs(p[2:, 1:-1] - 2 * p[1:-1, 1:-1] + p[:-2, 1:-1])
        edges |= (ddx > crease) | (ddy > crease)
        edges |= (c[1:-1, 2:] != covered) | (c[1:-1, :-2] != covered)
        edges |= (c[2:, 1:-1] != covered) | (c[:-2, 1:-1] != covered)
    grown = np.pad(edges, 1)
    out = np.zeros_like(edges)
    for dy in (0, 1, 2):
        for dx in (0, 1, 2):
            out |= grown[dy:dy + edges.shape[0], dx:dx + edges.shape[1]]
    return out
