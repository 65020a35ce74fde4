"""GLUT's solid shapes, drawn with freeglut's geometry (`phong.gl.glut.shapes`)."""

from __future__ import annotations

from phong.gl.api.command import command
from phong.gl.glut import shapes
from phong.gl.shapes import draw


@command
def glutSolidSphere(ctx, radius, slices, stacks):
    draw(ctx, shapes.glut_solid_sphere(float(radius), int(slices), int(stacks)))


@command
def glutSolidCube(ctx, size):
    draw(ctx, shapes.glut_solid_cube(float(size)))


@command
def glutSolidTorus(ctx, innerRadius, outerRadius, sides, rings):
    draw(ctx, shapes.glut_solid_torus(float(innerRadius), float(outerRadius), int(sides),
                                      int(rings)))


@command
def glutSolidCone(ctx, base, height, slices, stacks):
    draw(ctx, shapes.glut_solid_cone(float(base), float(height), int(slices), int(stacks)))


@command
def glutSolidTeapot(ctx, size):
    draw(ctx, shapes.glut_solid_teapot(float(size)))
