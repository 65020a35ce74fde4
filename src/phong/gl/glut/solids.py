"""GLUT's solid and wire shapes, drawn with freeglut's geometry (`phong.gl.glut.shapes`, the
polyhedra in `phong.gl.glut.polyhedra`, the wire streams in `phong.gl.glut.wires`)."""

from __future__ import annotations

import functools

import numpy as np

from phong.errors import InputError
from phong.gl.api.command import command, int32
from phong.gl.api.geometry import client_memory
from phong.gl.context import GLArgumentError
from phong.gl.glut import polyhedra, shapes, wires
from phong.gl.shapes import SHAPE_BYTES_PER_VERTEX, draw_shape
from phong.raster.request import SMALL_BYTES, require_memory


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


@command
def glutSolidTetrahedron(ctx):
    draw_shape(ctx, "glutSolidTetrahedron", (), polyhedra.glut_solid_tetrahedron)


@command
def glutSolidOctahedron(ctx):
    draw_shape(ctx, "glutSolidOctahedron", (), polyhedra.glut_solid_octahedron)


@command
def glutSolidIcosahedron(ctx):
    draw_shape(ctx, "glutSolidIcosahedron", (), polyhedra.glut_solid_icosahedron)


@command
def glutSolidDodecahedron(ctx):
    draw_shape(ctx, "glutSolidDodecahedron", (), polyhedra.glut_solid_dodecahedron)


@command
def glutSolidRhombicDodecahedron(ctx):
    draw_shape(ctx, "glutSolidRhombicDodecahedron", (),
               polyhedra.glut_solid_rhombic_dodecahedron)


@command
def glutSolidSierpinskiSponge(ctx, num_levels, offset, scale):
    """offset: 3 numbers (freeglut reads a double[3]; fewer is a GLArgumentError, where C
    would read past them). freeglut draws 12 * 4^num_levels vertices: a count that would not
    fit in memory is a ResourceError (freeglut ends the program, "Failed to allocate memory"),
    and 16 levels or more draw nothing, as freeglut's wrapped count does."""
    name = "glutSolidSierpinskiSponge"
    levels = int32(num_levels)
    where = _sponge_offset(name, offset)
    n = polyhedra.sponge_vertex_count(levels)
    require_memory(n * SHAPE_BYTES_PER_VERTEX, f"{name}({levels}) ({n} vertices)",
                   floor=SMALL_BYTES)
    draw_shape(ctx, name, (), polyhedra.glut_solid_sierpinski_sponge, levels,
               tuple(float(v) for v in where), float(scale))


def _sponge_offset(name: str, offset) -> np.ndarray:
    """The sponge's offset, a double[3] in C: its first 3 numbers as float64, copied (a
    display list keeps the values of the call); a GLArgumentError if it holds fewer."""
    try:
        where = client_memory(offset, np.float64, name, "offset", 3)
    except MemoryError:  # a sequence whose len() is larger than memory
        raise GLArgumentError(f"{name}: offset is {type(offset).__name__}, longer than "
                              "memory; expected 3 numbers") from None
    if where.size < 3:
        raise GLArgumentError(f"{name}: offset holds {where.size} numbers; expected 3")
    with np.errstate(all="ignore"):  # as C converts: out of range gives inf
        return where[:3].astype(np.float64)


def _offset_first(sponge):
    """The public sponge command: its offset checked and copied before the command runs, so
    that a bad one is refused before anything changes (compiled into a list, drawn, warned)."""
    name = sponge.__name__

    @functools.wraps(sponge)
    def call(*args):
        if len(args) == 3:  # another count: the command's checker says so
            args = (args[0], _sponge_offset(name, args[1]), args[2])
        return sponge(*args)

    call.gl_impl = sponge.gl_impl
    return call


glutSolidSierpinskiSponge = _offset_first(glutSolidSierpinskiSponge)


@command
def glutWireSphere(ctx, radius, slices, stacks):
    _refuse_negative("glutWireSphere", slices, stacks, 2)
    draw_shape(ctx, "glutWireSphere", (slices, stacks), wires.glut_wire_sphere,
               float(radius), int(slices), int(stacks))


@command
def glutWireCube(ctx, size):
    draw_shape(ctx, "glutWireCube", (), wires.glut_wire_cube, float(size))


@command
def glutWireTorus(ctx, innerRadius, outerRadius, sides, rings):
    draw_shape(ctx, "glutWireTorus", (sides, rings), wires.glut_wire_torus,
               float(innerRadius), float(outerRadius), int(sides), int(rings))


@command
def glutWireCone(ctx, base, height, slices, stacks):
    _refuse_negative("glutWireCone", slices, stacks, 1)
    draw_shape(ctx, "glutWireCone", (slices, stacks), wires.glut_wire_cone,
               float(base), float(height), int(slices), int(stacks))


@command
def glutWireCylinder(ctx, radius, height, slices, stacks):
    _refuse_negative("glutWireCylinder", slices, stacks, 1)
    draw_shape(ctx, "glutWireCylinder", (slices, stacks), wires.glut_wire_cylinder,
               float(radius), float(height), int(slices), int(stacks))


@command
def glutWireTeapot(ctx, size):
    draw_shape(ctx, "glutWireTeapot", (), wires.glut_wire_teapot, float(size))


@command
def glutWireTetrahedron(ctx):
    draw_shape(ctx, "glutWireTetrahedron", (), wires.glut_wire_tetrahedron)


@command
def glutWireOctahedron(ctx):
    draw_shape(ctx, "glutWireOctahedron", (), wires.glut_wire_octahedron)


@command
def glutWireIcosahedron(ctx):
    draw_shape(ctx, "glutWireIcosahedron", (), wires.glut_wire_icosahedron)


@command
def glutWireDodecahedron(ctx):
    draw_shape(ctx, "glutWireDodecahedron", (), wires.glut_wire_dodecahedron)


@command
def glutWireRhombicDodecahedron(ctx):
    draw_shape(ctx, "glutWireRhombicDodecahedron", (),
               wires.glut_wire_rhombic_dodecahedron)


@command
def glutWireSierpinskiSponge(ctx, num_levels, offset, scale):
    """As glutSolidSierpinskiSponge, drawn as the faces' outlines (line loops)."""
    name = "glutWireSierpinskiSponge"
    levels = int32(num_levels)
    where = _sponge_offset(name, offset)
    n = polyhedra.sponge_vertex_count(levels)
    require_memory(n * SHAPE_BYTES_PER_VERTEX, f"{name}({levels}) ({n} vertices)",
                   floor=SMALL_BYTES)
    draw_shape(ctx, name, (), wires.glut_wire_sierpinski_sponge, levels,
               tuple(float(v) for v in where), float(scale))


glutWireSierpinskiSponge = _offset_first(glutWireSierpinskiSponge)
