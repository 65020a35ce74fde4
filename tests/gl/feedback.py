"""The start of the scripts that draw shapes with the real libraries (Debian's Mesa libGLU
and freeglut) into an OSMesa context in GL feedback mode (tests/test_gl_shapes.py,
tests/test_gl_wires.py, tests/test_glu_wires.py): the context, an orthographic view of
[-8, 8]^3, a white 1x1 texture whose object-linear texgen planes report each vertex's object
position, and the feedback buffer `fb`. A script exits with status 3 when OSMesa is missing.
"""

OSMESA_SETUP = r'''
try:
    import numpy as np
    from OpenGL import GL, GLU, osmesa
    from OpenGL.raw.GL.VERSION import GL_1_0 as R
    W = H = @SIZE@
    ctx = osmesa.OSMesaCreateContextAttribs(
        [osmesa.OSMESA_FORMAT, GL.GL_RGBA, osmesa.OSMESA_DEPTH_BITS, 24,
         osmesa.OSMESA_PROFILE, osmesa.OSMESA_COMPAT_PROFILE, 0], None)
    buf = (GL.GLubyte * (W * H * 4))()
    if not ctx or not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, W, H):
        raise RuntimeError("no OSMesa context")
except Exception as exc:
    print("unavailable:", type(exc).__name__, exc)
    sys.exit(3)

GL.glMatrixMode(GL.GL_PROJECTION)
GL.glLoadIdentity()
GL.glOrtho(-8, 8, -8, 8, -8, 8)
GL.glMatrixMode(GL.GL_MODELVIEW)
GL.glLoadIdentity()
GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 1, 1, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                b"\xff\xff\xff\xff")
GL.glTexGenfv(GL.GL_S, GL.GL_OBJECT_PLANE, (1, 0, 0, 0))
GL.glTexGenfv(GL.GL_T, GL.GL_OBJECT_PLANE, (0, 1, 0, 0))
GL.glTexGenfv(GL.GL_R, GL.GL_OBJECT_PLANE, (0, 0, 1, 0))
NBUF = @NBUF@
fb = (ctypes.c_float * NBUF)()
'''


def osmesa_setup(size: int, nbuf: str) -> str:
    """The set-up of a size x size context with a feedback buffer of nbuf floats (a Python
    expression, e.g. "1 << 22")."""
    return OSMESA_SETUP.replace("@SIZE@", str(size)).replace("@NBUF@", nbuf)
