"""The attribute stacks: glPushAttrib / glPopAttrib save and restore groups of the state
phong.gl keeps, glPushClientAttrib / glPopClientAttrib the client arrays (GL 2.1 §6.1.14).

State phong.gl does not keep (fog, stencil...) has nothing to save. GL_TEXTURE_BIT saves the
texture unit (its 2D and cube-map bindings, environment, coordinate generation) with the
bound texture objects' parameters, which glPopAttrib puts back on those objects if they
still exist.
"""

from __future__ import annotations

import copy

from phong.gl import constants as C
from phong.gl.api.command import LIGHTS, command
from phong.gl.api.modes import CAPS, CLIP_PLANES

MAX_ATTRIB_STACK_DEPTH = 16  # Mesa's MAX_ATTRIB_STACK_DEPTH and MAX_CLIENT_ATTRIB_STACK_DEPTH
# the context's fields in each group of glPushAttrib's mask, and the capabilities whose
# enables the group saves (GL 2.1 tables 6.5-6.45, "attribute" column)
GROUPS = {
    int(C.GL_CURRENT_BIT): ("current_color", "current_normal", "current_texcoord"),
    int(C.GL_TEXTURE_BIT): ("texture_unit",),
    int(C.GL_LIGHTING_BIT): ("lights", "material", "light_model", "shade_model",
                             "color_material_face", "color_material_mode"),
    int(C.GL_POLYGON_BIT): ("cull_face_mode", "front_face", "polygon_offset", "polygon_mode"),
    int(C.GL_LINE_BIT): ("line_width", "line_stipple"),
    int(C.GL_POINT_BIT): ("point_size",),
    int(C.GL_DEPTH_BUFFER_BIT): ("depth_func", "depth_mask", "clear_depth"),
    int(C.GL_COLOR_BUFFER_BIT): ("clear_color",),
    int(C.GL_VIEWPORT_BIT): ("viewport", "depth_range"),
    int(C.GL_TRANSFORM_BIT): ("matrix_mode",),
    int(C.GL_SCISSOR_BIT): ("scissor",),
}
CAP_GROUPS = {
    int(C.GL_ENABLE_BIT): CAPS,
    int(C.GL_LIGHTING_BIT): {int(C.GL_LIGHTING), int(C.GL_COLOR_MATERIAL), *LIGHTS},
    int(C.GL_POLYGON_BIT): {int(C.GL_CULL_FACE), int(C.GL_POLYGON_OFFSET_FILL),
                            int(C.GL_POLYGON_OFFSET_LINE), int(C.GL_POLYGON_OFFSET_POINT),
                            int(C.GL_POLYGON_SMOOTH), int(C.GL_POLYGON_STIPPLE)},
    int(C.GL_DEPTH_BUFFER_BIT): {int(C.GL_DEPTH_TEST)},
    int(C.GL_COLOR_BUFFER_BIT): {int(C.GL_BLEND), int(C.GL_DITHER), int(C.GL_ALPHA_TEST),
                                 int(C.GL_COLOR_LOGIC_OP)},
    int(C.GL_TRANSFORM_BIT): {int(C.GL_NORMALIZE), int(C.GL_RESCALE_NORMAL), *CLIP_PLANES},
    int(C.GL_SCISSOR_BIT): {int(C.GL_SCISSOR_TEST)},
    int(C.GL_LINE_BIT): {int(C.GL_LINE_SMOOTH), int(C.GL_LINE_STIPPLE)},
    int(C.GL_POINT_BIT): {int(C.GL_POINT_SMOOTH)},
    int(C.GL_FOG_BIT): {int(C.GL_FOG)},
    int(C.GL_TEXTURE_BIT): {int(C.GL_TEXTURE_1D), int(C.GL_TEXTURE_2D), int(C.GL_TEXTURE_3D),
                            int(C.GL_TEXTURE_CUBE_MAP), int(C.GL_TEXTURE_GEN_S),
                            int(C.GL_TEXTURE_GEN_T), int(C.GL_TEXTURE_GEN_R),
                            int(C.GL_TEXTURE_GEN_Q)},
}


def _stack(ctx, name: str) -> list:
    """The attribute stack `name`, made on the first push (a pop of none changes nothing)."""
    return ctx.other.get(name, [])


@command
def glPushAttrib(ctx, mask):
    stack = _stack(ctx, "attrib stack")
    if len(stack) >= MAX_ATTRIB_STACK_DEPTH:
        return ctx.error(C.GL_STACK_OVERFLOW, "glPushAttrib",
                         f"the attribute stack holds {MAX_ATTRIB_STACK_DEPTH} entries")
    fields = {f for bit, names in GROUPS.items() if int(mask) & bit for f in names}
    caps = {c for bit, group in CAP_GROUPS.items() if int(mask) & bit for c in group}
    if "texture_unit" in fields:  # the bound objects' parameters travel with the unit
        unit = ctx.texture_unit
        unit.bound_params = ctx.textures.bound(unit).params
        unit.bound_cube_params = ctx.textures.bound(unit, cube=True).params
    stack.append(({f: copy.deepcopy(getattr(ctx, f)) for f in fields},
                  {c: c in ctx.enabled for c in caps}))
    ctx.other["attrib stack"] = stack


@command
def glPopAttrib(ctx):
    stack = _stack(ctx, "attrib stack")
    if not stack:
        return ctx.error(C.GL_STACK_UNDERFLOW, "glPopAttrib", "the attribute stack is empty")
    fields, caps = stack.pop()
    for f, v in fields.items():
        setattr(ctx, f, v)
    unit = fields.get("texture_unit")
    if unit is not None:
        cube = unit.cube_binding
        for obj, params in ((ctx.textures.objects.get(unit.binding), unit.bound_params),
                            (ctx.textures.objects.get(cube) if cube else
                             ctx.textures.default_cube, unit.bound_cube_params)):
            if obj is not None and params is not None and obj.params != params:
                obj.params = params
                obj.changed()
    for c, on in caps.items():
        (ctx.enabled.add if on else ctx.enabled.discard)(c)
    for i, light in enumerate(ctx.lights):  # a light's enable lives in both places
        light.enabled = LIGHTS[i] in ctx.enabled
    ctx.lighting_changed()


@command(listable=False)
def glPushClientAttrib(ctx, mask):
    stack = _stack(ctx, "client attrib stack")
    if len(stack) >= MAX_ATTRIB_STACK_DEPTH:
        return ctx.error(C.GL_STACK_OVERFLOW, "glPushClientAttrib",
                         f"the client attribute stack holds {MAX_ATTRIB_STACK_DEPTH} entries")
    saved = {}
    if int(mask) & int(C.GL_CLIENT_VERTEX_ARRAY_BIT):
        saved["arrays"] = {k: copy.copy(a) for k, a in ctx.arrays.items()}
    stack.append(saved)
    ctx.other["client attrib stack"] = stack


@command(listable=False)
def glPopClientAttrib(ctx):
    stack = _stack(ctx, "client attrib stack")
    if not stack:
        return ctx.error(C.GL_STACK_UNDERFLOW, "glPopClientAttrib",
                         "the client attribute stack is empty")
    for f, v in stack.pop().items():
        setattr(ctx, f, v)
