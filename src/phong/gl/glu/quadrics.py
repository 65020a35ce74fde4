"""GLU quadrics: gluNewQuadric, its settings, gluSphere, gluCylinder, gluDisk.

The vertex streams come from `phong.gl.glu.shapes` (GLU_FILL) and `phong.gl.glu.wires`
(GLU_LINE, GLU_SILHOUETTE, GLU_POINT), both ported from Mesa's libGLU quad.c, so flat shading
picks the same provoking vertices and smooth shading interpolates the same triangles and
lines as real OpenGL.
"""

from __future__ import annotations

from dataclasses import dataclass

from phong.gl import constants as C
from phong.gl.api.command import _bad_enum, command
from phong.gl.api.signatures import checked
from phong.gl.glu import shapes, wires
from phong.gl.shapes import draw_shape


@dataclass
class GLUquadric:
    """gluNewQuadric's object: normals, orientation, draw style."""

    normals: int = int(C.GLU_SMOOTH)
    orientation: int = int(C.GLU_OUTSIDE)
    draw_style: int = int(C.GLU_FILL)
    texture: bool = False
    callback: object = None


@checked
def gluNewQuadric() -> GLUquadric:
    return GLUquadric()


@checked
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


def _style(quad: GLUquadric) -> tuple[str, str]:
    normals = {int(C.GLU_SMOOTH): "smooth", int(C.GLU_FLAT): "flat",
               int(C.GLU_NONE): "none"}[quad.normals]
    orientation = "inside" if quad.orientation == int(C.GLU_INSIDE) else "outside"
    return normals, orientation


def _draw(ctx, quad: GLUquadric, name: str, counts: tuple, fill, lines, *args) -> None:
    """Draw a quadric in its draw style: GLU_FILL's polygons (`phong.gl.glu.shapes`), or
    GLU_LINE's, GLU_SILHOUETTE's and GLU_POINT's lines and points (`phong.gl.glu.wires`)."""
    normals, orientation = _style(quad)
    kwargs = dict(current_normal=ctx.current_normal, texture=quad.texture)
    if quad.draw_style == int(C.GLU_FILL):
        draw_shape(ctx, name, counts, fill, *args, normals, orientation, **kwargs)
    else:
        draw_shape(ctx, name, counts, lines, *args, style=quad.draw_style, normals=normals,
                   orientation=orientation, **kwargs)


@command
def gluSphere(ctx, quad, radius, slices, stacks):
    _draw(ctx, quad, "gluSphere", (slices, stacks), shapes.glu_sphere, wires.glu_sphere_lines,
          float(radius), int(slices), int(stacks))


@command
def gluCylinder(ctx, quad, base, top, height, slices, stacks):
    _draw(ctx, quad, "gluCylinder", (slices, stacks), shapes.glu_cylinder,
          wires.glu_cylinder_lines, float(base), float(top), float(height), int(slices),
          int(stacks))


@command
def gluDisk(ctx, quad, inner, outer, slices, loops):
    _draw(ctx, quad, "gluDisk", (slices, loops), shapes.glu_disk, wires.glu_disk_lines,
          float(inner), float(outer), int(slices), int(loops))


@command
def gluPartialDisk(ctx, quad, inner, outer, slices, loops, start, sweep):
    _draw(ctx, quad, "gluPartialDisk", (slices, loops), shapes.glu_partial_disk,
          wires.glu_partial_disk_lines, float(inner), float(outer), int(slices), int(loops),
          float(start), float(sweep))


@command
def gluQuadricTexture(ctx, quad, texture):
    """Whether the quadric makes texture coordinates, GLU's (quad.c's) for every shape:
    gluSphere, gluCylinder, gluDisk and gluPartialDisk."""
    quad.texture = bool(texture)


@checked
def gluQuadricCallback(quadric, which=None, function=None):
    """gluQuadricCallback(quadric, which, function): set the quadric's error callback
    (GLU_ERROR); kept, never called: phong.gl's quadrics raise or warn instead."""
    quadric.callback = function
