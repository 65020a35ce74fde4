"""The draw calls of the GLU quadrics and freeglut solids: the pieces both ports share.

This module holds :class:`DrawCall` (one ``glBegin``/``glEnd`` block or one draw call, as
positions and the normal current at each vertex), `draw` (submits them to a context), the GL
mode constants, ``triangulate`` (the triangles GL makes of each mode, in the vertex order Mesa
uses: the provoking vertex, whose normal/colour a flat-shaded triangle takes, last) and the
float32 helpers both ports use. The shapes themselves live in :mod:`phong.gl.glu.shapes` (Mesa
libGLU 9.0.2, ``src/libutil/quad.c``) and :mod:`phong.gl.glut.shapes` (freeglut 3.4,
``src/fg_geometry.c``, ``src/fg_teapot.c``, ``src/fg_teapot_data.h``).

Both ports return exactly what the C libraries send to OpenGL: the same primitive modes, in
the same order, with the same vertices and normals. Their arithmetic is mirrored where it is
single precision: ``np.float32`` reproduces the C roundings operation by operation, so positions
and normals match bit for bit (checked against Debian's Mesa libGLU and freeglut 3.4.0 through
an OSMesa context in ``tests/test_gl_shapes.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from phong.raster.request import SMALL_BYTES, require_memory

__all__ = [
    "GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP",
    "GL_POLYGON", "DrawCall", "draw", "triangulate",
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
class DrawCall:
    """One ``glBegin``/``glEnd`` block or one draw call.

    ``positions`` and ``normals`` are (n, 3) float64 arrays (read-only) in emission order;
    ``normals[k]`` is the normal current when vertex k was emitted, or ``normals`` is None when
    the shape sets no normals (``GLU_NONE``). The values are the float32 values GL receives.
    ``texcoords`` : (n, 2) float64 (s, t) of each vertex (gluQuadricTexture), or None when the
    shape sets none (its vertices take the current texture coordinates).
    """

    mode: int
    positions: np.ndarray
    normals: np.ndarray | None
    texcoords: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.positions)


def triangulate(mode: int, n: int) -> np.ndarray:
    """(m, 3) vertex indices of the triangles GL draws for ``n`` vertices of ``mode``, each
    rotated so that its provoking vertex is last, as Mesa's feedback mode reports them (the
    split is `phong.gl.assembly.triangulate`'s for several quads)."""
    if mode not in (GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP,
                    GL_POLYGON):
        raise ValueError(f"not a polygon mode: {mode:#06x}")
    from phong.gl.assembly import triangulate as _triangulate

    faces, pv = _triangulate(mode, n, split_13=True)
    shift = np.argmax(faces == pv[:, None], axis=1)  # where the provoking vertex sits
    rows = np.arange(faces.shape[0])[:, None]
    cols = (np.arange(3)[None, :] + shift[:, None] + 1) % 3
    return faces[rows, cols].astype(np.intp)


def _prim(mode: int, positions, normals) -> DrawCall:
    p = np.array(positions, dtype=np.float64).reshape(-1, 3)
    p.flags.writeable = False
    nn = None
    if normals is not None:
        nn = np.array(normals, dtype=np.float64).reshape(-1, 3)
        nn.flags.writeable = False
    return DrawCall(int(mode), p, nn)


def _xyz(x, y, z) -> np.ndarray:
    """float32 (..., 3) rows from broadcast x, y, z; (1, 3) for scalars."""
    x, y, z = np.broadcast_arrays(np.asarray(x, _F), np.asarray(y, _F), np.asarray(z, _F))
    out = np.stack([x, y, z], axis=-1).astype(_F)
    return out.reshape(1, 3) if out.ndim == 1 else out


def draw_shape(ctx, call: str, counts: tuple, make, *args, **kwargs) -> None:
    """Draw the shape `make(*args, **kwargs)` (a list of DrawCall) after `check_size` of its
    tessellation `counts`; non-finite sizes draw as C computes them, without NumPy's
    warnings."""
    check_size(call, *counts)
    with np.errstate(all="ignore"):
        draw(ctx, make(*args, **kwargs))


# a shape's peak memory per (slices + 1)(stacks + 1) through the pipeline (measured: 750 B
# for glutSolidSphere and glutSolidTorus, whose strips repeat each ring vertex): positions,
# normals, lit colours, clip coordinates and their share of the triangles
SHAPE_BYTES_PER_VERTEX = 1024


def check_size(call: str, *counts: int) -> None:
    """Refuse a tessellation (slices, stacks, ...) whose vertices, about the product of
    (count + 1), would not fit in the memory available: ResourceError, not MemoryError."""
    n = 1
    for c in counts:
        n *= abs(int(c)) + 1
    require_memory(n * SHAPE_BYTES_PER_VERTEX,
                   f"{call}{tuple(int(c) for c in counts)} ({n} vertices)", floor=SMALL_BYTES)


def draw(ctx, calls: list[DrawCall]) -> None:
    """Submit a shape's draw calls with the current colour; the normals they carry become
    current, as the C libraries' glNormal calls make them."""
    for call in calls:
        n = call.positions.shape[0]
        p = np.ones((n, 4))
        p[:, :3] = call.positions
        if call.normals is not None:
            normals = call.normals
            ctx.current_normal = tuple(float(x) for x in call.normals[-1])
        else:
            normals = np.array([ctx.current_normal])  # one row, shared
        texcoords = None
        if call.texcoords is not None:
            texcoords = np.zeros((n, 4))
            texcoords[:, :2] = call.texcoords
            texcoords[:, 3] = 1.0
            ctx.current_texcoord = (*(float(x) for x in call.texcoords[-1]), 0.0, 1.0)
        ctx.submit(int(call.mode), p, normals, np.array([ctx.current_color]),
                   texcoords=texcoords)
