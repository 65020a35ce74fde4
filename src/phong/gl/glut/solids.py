"""GLUT's solid shapes, drawn with freeglut's geometry (`phong.gl.glut.shapes`)."""

from __future__ import annotations

import numpy as np

from phong.errors import InputError
from phong.gl.api.command import command
from phong.gl.glut import shapes
from phong.gl.shapes import check_size, draw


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
    check_size("glutSolidSphere", slices, stacks)
    with np.errstate(all="ignore"):  # non-finite sizes draw as C computes them, quietly
        draw(ctx, shapes.glut_solid_sphere(float(radius), int(slices), int(stacks)))


@command
def glutSolidCube(ctx, size):
    with np.errstate(all="ignore"):
        draw(ctx, shapes.glut_solid_cube(float(size)))


@command
def glutSolidTorus(ctx, innerRadius, outerRadius, sides, rings):
    check_size("glutSolidTorus", sides, rings)
    with np.errstate(all="ignore"):
        draw(ctx, shapes.glut_solid_torus(float(innerRadius), float(outerRadius), int(sides),
                                          int(rings)))


@command
def glutSolidCone(ctx, base, height, slices, stacks):
    _refuse_negative("glutSolidCone", slices, stacks, 1)
    check_size("glutSolidCone", slices, stacks)
    with np.errstate(all="ignore"):
        draw(ctx, shapes.glut_solid_cone(float(base), float(height), int(slices),
                                         int(stacks)))


@command
def glutSolidTeapot(ctx, size):
    with np.errstate(all="ignore"):
        draw(ctx, shapes.glut_solid_teapot(float(size)))
