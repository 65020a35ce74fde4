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

from phong.gl import api as _api
from phong.gl import geometry as _geometry
from phong.gl import glu as _glu
from phong.gl import lighting as _lighting
from phong.gl import matrices as _matrices
from phong.gl import misc as _misc
from phong.gl.constants import *  # noqa: F403
from phong.gl.constants import NAMES as _NAMES
from phong.gl.context import Context, GLError, current

_FUNCTIONS = {}
for _module in (_api, _lighting, _matrices, _geometry, _glu, _misc):
    for _name in dir(_module):
        if _name.startswith(("gl", "glu", "glut")) and callable(getattr(_module, _name)):
            _FUNCTIONS[_name] = getattr(_module, _name)
globals().update(_FUNCTIONS)
GLUquadric = _glu.GLUquadric

__all__ = ["Context", "GLError", "current", "GLUquadric", *_NAMES, *_FUNCTIONS]
