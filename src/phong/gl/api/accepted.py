"""Calls classic programs make that change nothing that phong.gl draws.

They are accepted with GL's argument checks so that programs run unchanged. Where a call
asks for something phong.gl does not draw (blending, colour masks), a
PhongWarning says so. (Line widths, point sizes and polygon modes are drawn:
`phong.gl.api.rasterization`.)
"""

from __future__ import annotations

from phong.gl import constants as C
from phong.gl.api.command import command, warn_once

GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT = int(C.GL_PACK_ALIGNMENT), int(C.GL_UNPACK_ALIGNMENT)


def _ignored(name: str, in_begin: bool = False):
    def f(ctx, *args):
        return None

    f.__name__ = name
    return command(f, in_begin=in_begin)


# edge flags: accepted (they only matter to polygons drawn as lines)
glEdgeFlag = _ignored("glEdgeFlag", True)
glEdgeFlagv = _ignored("glEdgeFlagv", True)


@command
def glBlendFunc(ctx, sfactor, dfactor):
    return None  # blending itself warns when enabled


@command
def glColorMask(ctx, red, green, blue, alpha):
    ctx.other[int(C.GL_COLOR_WRITEMASK)] = tuple(int(bool(c)) for c in (red, green, blue, alpha))
    if not (red and green and blue and alpha):
        warn_once(ctx, "glColorMask", "colour masks are not implemented by phong.gl; all "
                  "channels are written")


@command(listable=False)
def glPixelStorei(ctx, pname, param):
    """Alignment, row length and skips of unpacking are kept for glTexImage2D and
    glTexSubImage2D; the rest is accepted."""
    if int(pname) in (GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT) and int(param) not in (1, 2, 4, 8):
        return ctx.error(C.GL_INVALID_VALUE, "glPixelStorei", f"alignment {param}")
    if int(pname) in ctx.unpack:
        if int(param) < 0:
            return ctx.error(C.GL_INVALID_VALUE, "glPixelStorei", f"{C.name_of(pname)} "
                             f"{param} < 0")
        ctx.unpack[int(pname)] = int(param)


glPixelStoref = glPixelStorei
