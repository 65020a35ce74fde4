"""phong.gl: OpenGL 1.x fixed-function programs, headless, with PyOpenGL's names.

    from phong import gl
    ctx = gl.Context(640, 480)        # offscreen RGBA8 + 24-bit depth, made current
    from phong.gl import *            # glEnable, glLightfv, gluPerspective, glutSolidTeapot...
    ...
    rgb = glReadPixels(0, 0, 640, 480, GL_RGB, GL_UNSIGNED_BYTE)   # bottom row first
    ctx.image().save("out.png")

Errors are recorded for glGetError as GL does; `gl.Context(..., strict=True)` raises
`gl.GLError` at the call instead.
"""

from phong.gl.api import accepted as _accepted
from phong.gl.api import framebuffer as _framebuffer
from phong.gl.api import geometry as _geometry
from phong.gl.api import lighting as _lighting
from phong.gl.api import lists as _lists
from phong.gl.api import matrices as _matrices
from phong.gl.api import modes as _modes
from phong.gl.api import queries as _queries
from phong.gl.constants import *  # noqa: F403
from phong.gl.constants import NAMES as _NAMES
from phong.gl.context import Context, GLError, current
from phong.gl.glu import errors as _glu_errors
from phong.gl.glu import matrices as _glu_matrices
from phong.gl.glu import quadrics as _glu_quadrics
from phong.gl.glut import solids as _glut_solids

_FUNCTIONS = {}
for _module in (_modes, _framebuffer, _queries, _lighting, _matrices, _geometry, _lists,
                _accepted, _glu_errors, _glu_matrices, _glu_quadrics, _glut_solids):
    for _name in dir(_module):
        if _name.startswith(("gl", "glu", "glut")) and callable(getattr(_module, _name)):
            _FUNCTIONS[_name] = getattr(_module, _name)
globals().update(_FUNCTIONS)
GLUquadric = _glu_quadrics.GLUquadric

__all__ = ["Context", "GLError", "current", "GLUquadric", *_NAMES, *_FUNCTIONS]
