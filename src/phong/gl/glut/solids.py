"""GLUT's solid shapes, drawn with freeglut's geometry (`phong.gl.glut.shapes`)."""

from __future__ import annotations

from phong.errors import InputError
from phong.gl.api.command import command
from phong.gl.glut import shapes
from phong.gl.shapes import draw_shape


def _refuse_negative(call: str, slices, stacks, least: int) -> None:
    """freeglut sizes its arrays as slices * (stacks + k): a negative slices count (with
    stacks that draw) makes that negative, and fgError ends the program ("Failed to allocate
    memory"). Here it is an InputError."""
    if int(slices) < 0 and int(stacks) >= least:
        raise InputError(f"{call}: slices is {int(slices)}; expected a count >= 0 (freeglut "
                         "stops the program with 'Failed to allocate memory')")


@command
def glutSolidSphere(ctx, radius, slices, stacks):
    _refuse_negative("glutSolidSphere", slices, stacks, 2)
    draw_shape(ctx, "glutSolidSphere", (slices, stacks), shapes.glut_solid_sphere,
               float(radius), int(slices), int(stacks))


@command
def glutSolidCube(ctx, size):
    draw_shape(ctx, "glutSolidCube", (), shapes.glut_solid_cube, float(size))


@command
def glutSolidTorus(ctx, innerRadius, outerRadius, sides, rings):
    draw_shape(ctx, "glutSolidTorus", (sides, rings), shapes.glut_solid_torus,
               float(innerRadius), float(outerRadius), int(sides), int(rings))


@command
def glutSolidCone(ctx, base, height, slices, stacks):
    _refuse_negative("glutSolidCone", slices, stacks, 1)
    draw_shape(ctx, "glutSolidCone", (slices, stacks), shapes.glut_solid_cone,
               float(base), float(height), int(slices), int(stacks))


@command
def glutSolidTeapot(ctx, size):
    draw_shape(ctx, "glutSolidTeapot", (), shapes.glut_solid_teapot, float(size))
