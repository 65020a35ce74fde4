"""GLUT's solid shapes, drawn with freeglut's geometry (`phong.gl.glut.shapes`); the wire
shapes (lines) and the Platonic solids are accepted, drawn nothing, and warn."""

from __future__ import annotations

import inspect
import re

from phong.errors import InputError
from phong.gl.api.command import command, warn_once
from phong.gl.api.signatures import C_SIGNATURES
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


@command
def glutSolidCylinder(ctx, radius, height, slices, stacks):
    _refuse_negative("glutSolidCylinder", slices, stacks, 1)
    draw_shape(ctx, "glutSolidCylinder", (slices, stacks), shapes.glut_solid_cylinder,
               float(radius), float(height), int(slices), int(stacks))


def _undrawn_solid(name: str, lost: str):
    params = C_SIGNATURES[name][0]

    def f(ctx, *args):
        warn_once(ctx, name, lost)

    f.__name__ = f.__qualname__ = name
    shape = re.sub(r"glut(Wire|Solid)", "", name)
    kind = "wireframe" if "Wire" in name else "solid"
    f.__doc__ = f"{name}({', '.join(params)}): draw a {kind} {shape.lower()} (freeglut); {lost}"
    f.__signature__ = inspect.Signature(  # type: ignore[attr-defined]
        [inspect.Parameter(p, inspect.Parameter.POSITIONAL_OR_KEYWORD) for p in ["ctx", *params]])
    return command(f)


_WIRE = "wireframe solids are lines, which phong.gl does not rasterize; nothing is drawn"
_SOLID = "this solid is not implemented by phong.gl; nothing is drawn"
for _name in C_SIGNATURES:
    if _name.startswith("glutWire"):
        globals()[_name] = _undrawn_solid(_name, _WIRE)
    elif _name.startswith("glutSolid") and _name not in globals():
        globals()[_name] = _undrawn_solid(_name, _SOLID)
