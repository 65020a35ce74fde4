"""Run a GL program on real OpenGL: Mesa's llvmpipe through PyOpenGL and OSMesa.

The programs take one argument, a namespace with the GL, GLU and GLUT names (PyOpenGL's
for Mesa, `phong.gl` for phong), so the same code runs on both.
"""

from __future__ import annotations

import os
import types

import numpy as np

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

_namespace = None
_why = None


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
        try:
            from OpenGL import GLUT

            for k in dir(GLUT):
                if k.startswith("glut"):
                    setattr(ns, k, getattr(GLUT, k))
        except Exception:  # noqa: BLE001 - GLUT is optional
            pass
        ns._osmesa = osmesa
        ns._GL = GL
        _namespace = ns
    except Exception as e:  # noqa: BLE001 - any failure means "no Mesa here"
        _why = f"PyOpenGL with OSMesa is not available ({type(e).__name__}: {e})"
    return _namespace, _why


def run_mesa(program, width: int, height: int):
    """(rgb (H, W, 3) uint8, depth (H, W) float32), top row first, from Mesa."""
    ns, why = mesa_namespace()
    if ns is None:
        raise RuntimeError(why)
    GL, osmesa = ns._GL, ns._osmesa
    ctx = osmesa.OSMesaCreateContextAttribs(
        [osmesa.OSMESA_FORMAT, GL.GL_RGBA, osmesa.OSMESA_DEPTH_BITS, 24,
         osmesa.OSMESA_PROFILE, osmesa.OSMESA_COMPAT_PROFILE, 0], None)
    buf = (GL.GLubyte * (width * height * 4))()
    if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, width, height):
        raise RuntimeError("OSMesaMakeCurrent failed")
    try:
        program(ns)
        GL.glFinish()
        rgb = np.asarray(GL.glReadPixels(0, 0, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE))
        rgb = np.frombuffer(rgb.tobytes(), dtype=np.uint8).reshape(height, width, 3)
        depth = np.asarray(GL.glReadPixels(0, 0, width, height, GL.GL_DEPTH_COMPONENT,
                                           GL.GL_FLOAT), dtype=np.float32)
        depth = np.frombuffer(depth.tobytes(), dtype=np.float32).reshape(height, width)
        return rgb[::-1].copy(), depth[::-1].copy()
    finally:
        osmesa.OSMesaDestroyContext(ctx)


def run_phong(program, width: int, height: int):
    """(rgb, depth) top row first, from phong.gl."""
    from phong import gl

    ctx = gl.Context(width, height)
    program(gl)
    rgb = gl.glReadPixels(0, 0, width, height, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
    depth = gl.glReadPixels(0, 0, width, height, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
    del ctx
    return np.asarray(rgb)[::-1].copy(), np.asarray(depth)[::-1].copy()


def edge_mask(depth_a: np.ndarray, depth_b: np.ndarray, jump: float = 1e-3) -> np.ndarray:
    """Pixels within one pixel of a silhouette or depth edge in either image."""
    edges = np.zeros(depth_a.shape, dtype=bool)
    for d in (depth_a, depth_b):
        lo = d.copy()
        hi = d.copy()
        for dy in (-1, 0, 1):
            for dx in (-1, 0, 1):
                s = np.roll(np.roll(d, dy, axis=0), dx, axis=1)
                lo = np.minimum(lo, s)
                hi = np.maximum(hi, s)
        edges |= (hi - lo) > jump
        covered = d < 1.0
        for dy in (-1, 0, 1):
            for dx in (-1, 0, 1):
                edges |= covered != np.roll(np.roll(covered, dy, axis=0), dx, axis=1)
    return edges
