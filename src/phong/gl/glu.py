"""GLU quadrics and GLUT's solid shapes, drawn with the geometry of libGLU and freeglut.

The vertex streams come from `phong.gl.shapes` (ported from Mesa's libGLU quad.c and
freeglut's fg_geometry.c / fg_teapot.c), so flat shading picks the same provoking vertices
and smooth shading interpolates the same triangles as real OpenGL.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from phong.errors import PhongWarning
from phong.gl import constants as C
from phong.gl import shapes
from phong.gl.api import _bad_enum, command


@dataclass
class GLUquadric:
    """gluNewQuadric's object: normals, orientation, draw style."""

    normals: int = int(C.GLU_SMOOTH)
    orientation: int = int(C.GLU_OUTSIDE)
    draw_style: int = int(C.GLU_FILL)


def gluNewQuadric() -> GLUquadric:
    return GLUquadric()


def gluDeleteQuadric(quad: GLUquadric) -> None:
    return None


@command
def gluQuadricNormals(ctx, quad, normal):
    if int(normal) not in (int(C.GLU_SMOOTH), int(C.GLU_FLAT), int(C.GLU_NONE)):
        return _bad_enum(ctx, "gluQuadricNormals", "normal", normal)
    quad.normals = int(normal)


@command
def gluQuadricOrientation(ctx, quad, orientation):
    if int(orientation) not in (int(C.GLU_OUTSIDE), int(C.GLU_INSIDE)):
        return _bad_enum(ctx, "gluQuadricOrientation", "orientation", orientation)
    quad.orientation = int(orientation)


@command
def gluQuadricDrawStyle(ctx, quad, draw):
    if int(draw) not in (int(C.GLU_FILL), int(C.GLU_LINE), int(C.GLU_POINT),
                         int(C.GLU_SILHOUETTE)):
        return _bad_enum(ctx, "gluQuadricDrawStyle", "draw", draw)
    quad.draw_style = int(draw)


def _emit(ctx, primitives: list, call: str) -> None:
    """Draw shape primitives with the current colour; normals they carry become current."""
    for prim in primitives:
        n = prim.positions.shape[0]
        p = np.ones((n, 4))
        p[:, :3] = prim.positions
        if prim.normals is not None:
            normals = prim.normals
            ctx.current_normal = tuple(float(x) for x in prim.normals[-1])
        else:
            normals = np.array([ctx.current_normal])  # one row, shared
        ctx.submit(int(prim.mode), p, normals, np.array([ctx.current_color]))


def _style(quad: GLUquadric) -> tuple[str, str]:
    normals = {int(C.GLU_SMOOTH): "smooth", int(C.GLU_FLAT): "flat",
               int(C.GLU_NONE): "none"}[quad.normals]
    orientation = "inside" if quad.orientation == int(C.GLU_INSIDE) else "outside"
    if quad.draw_style != int(C.GLU_FILL):
        warnings.warn("GLU_LINE / GLU_POINT / GLU_SILHOUETTE quadrics are drawn filled by "
                      "phong.gl", PhongWarning, stacklevel=4)
    return normals, orientation


@command
def gluSphere(ctx, quad, radius, slices, stacks):
    normals, orientation = _style(quad)
    _emit(ctx, shapes.glu_sphere(float(radius), int(slices), int(stacks), normals,
                                    orientation, current_normal=ctx.current_normal),
          "gluSphere")


@command
def gluCylinder(ctx, quad, base, top, height, slices, stacks):
    normals, orientation = _style(quad)
    _emit(ctx, shapes.glu_cylinder(float(base), float(top), float(height), int(slices),
                                      int(stacks), normals, orientation,
                                      current_normal=ctx.current_normal), "gluCylinder")


@command
def gluDisk(ctx, quad, inner, outer, slices, loops):
    normals, orientation = _style(quad)
    _emit(ctx, shapes.glu_disk(float(inner), float(outer), int(slices), int(loops),
                                  normals, orientation, current_normal=ctx.current_normal),
          "gluDisk")


@command
def glutSolidSphere(ctx, radius, slices, stacks):
    _emit(ctx, shapes.glut_solid_sphere(float(radius), int(slices), int(stacks)),
          "glutSolidSphere")


@command
def glutSolidCube(ctx, size):
    _emit(ctx, shapes.glut_solid_cube(float(size)), "glutSolidCube")


@command
def glutSolidTorus(ctx, innerRadius, outerRadius, sides, rings):
    _emit(ctx, shapes.glut_solid_torus(float(innerRadius), float(outerRadius), int(sides),
                                       int(rings)), "glutSolidTorus")


@command
def glutSolidCone(ctx, base, height, slices, stacks):
    _emit(ctx, shapes.glut_solid_cone(float(base), float(height), int(slices), int(stacks)),
          "glutSolidCone")


@command
def glutSolidTeapot(ctx, size):
    _emit(ctx, shapes.glut_solid_teapot(float(size)), "glutSolidTeapot")
