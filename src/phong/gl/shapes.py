"""GL primitive streams of the GLU quadrics and freeglut solids: the shared pieces.

This module holds :class:`Primitive` (one ``glBegin``/``glEnd`` block or one draw call, as
positions and the normal current at each vertex), the GL mode constants, ``triangulate`` (the
triangles GL makes of each mode, in the vertex order Mesa uses: the provoking vertex, whose
normal/colour a flat-shaded triangle takes, last) and the float32 helpers both ports use. The
shapes themselves live in :mod:`phong.gl.glu_shapes` (Mesa libGLU 9.0.2, ``src/libutil/quad.c``)
and :mod:`phong.gl.glut_shapes` (freeglut 3.4, ``src/fg_geometry.c``, ``src/fg_teapot.c``,
``src/fg_teapot_data.h``); they are re-exported here, so ``shapes.glu_sphere(...)`` works.

Both ports return exactly what the C libraries send to OpenGL: the same primitive modes, in
the same order, with the same vertices and normals. Their arithmetic is mirrored where it is
single precision: ``np.float32`` reproduces the C roundings operation by operation, so positions
and normals match bit for bit (checked against Debian's Mesa libGLU and freeglut 3.4.0 through
an OSMesa context in ``tests/test_gl_shapes.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP",
    "GL_POLYGON", "Primitive", "triangulate", "glu_sphere", "glu_cylinder", "glu_disk",
    "glu_partial_disk", "glut_solid_sphere", "glut_solid_cube", "glut_solid_torus",
    "glut_solid_cone", "glut_solid_cylinder", "glut_solid_teapot",
]

GL_TRIANGLES = 0x0004
GL_TRIANGLE_STRIP = 0x0005
GL_TRIANGLE_FAN = 0x0006
GL_QUADS = 0x0007
GL_QUAD_STRIP = 0x0008
GL_POLYGON = 0x0009

_F = np.float32
_PI = 3.14159265358979323846          # quad.c's PI (== math.pi)


@dataclass(frozen=True, eq=False)
class Primitive:
    """One ``glBegin``/``glEnd`` block or one draw call.

    ``positions`` and ``normals`` are (n, 3) float64 arrays (read-only) in emission order;
    ``normals[k]`` is the normal current when vertex k was emitted, or ``normals`` is None when
    the shape sets no normals (``GLU_NONE``). The values are the float32 values GL receives.
    """

    mode: int
    positions: np.ndarray
    normals: np.ndarray | None

    def __len__(self) -> int:
        return len(self.positions)


def triangulate(mode: int, n: int) -> np.ndarray:
    """(m, 3) vertex indices of the triangles GL draws for ``n`` vertices of ``mode``, each
    rotated so that its provoking vertex is last, as Mesa's feedback mode reports them (the
    split is `phong.gl.primitives.triangulate`'s for several quads)."""
    if mode not in (GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP,
                    GL_POLYGON):
        raise ValueError(f"not a polygon mode: {mode:#06x}")
    from phong.gl.primitives import triangulate as _triangulate

    faces, pv = _triangulate(mode, n, split_13=True)
    shift = np.argmax(faces == pv[:, None], axis=1)  # where the provoking vertex sits
    rows = np.arange(faces.shape[0])[:, None]
    cols = (np.arange(3)[None, :] + shift[:, None] + 1) % 3
    return faces[rows, cols].astype(np.intp)


def _prim(mode: int, positions, normals) -> Primitive:
    p = np.array(positions, dtype=np.float64).reshape(-1, 3)
    p.flags.writeable = False
    nn = None
    if normals is not None:
        nn = np.array(normals, dtype=np.float64).reshape(-1, 3)
        nn.flags.writeable = False
    return Primitive(int(mode), p, nn)


def _xyz(x, y, z) -> np.ndarray:
    """float32 (..., 3) rows from broadcast x, y, z; (1, 3) for scalars."""
    x, y, z = np.broadcast_arrays(np.asarray(x, _F), np.asarray(y, _F), np.asarray(z, _F))
    out = np.stack([x, y, z], axis=-1).astype(_F)
    return out.reshape(1, 3) if out.ndim == 1 else out


# The shape ports import the names above from this module, so they are imported last.
from phong.gl.glu_shapes import (  # noqa: E402
    glu_cylinder,
    glu_disk,
    glu_partial_disk,
    glu_sphere,
)
from phong.gl.glut_shapes import (  # noqa: E402
    glut_solid_cone,
    glut_solid_cube,
    glut_solid_cylinder,
    glut_solid_sphere,
    glut_solid_teapot,
    glut_solid_torus,
)
