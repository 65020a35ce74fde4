"""How a triangle's vertex values vary across it: GL's perspective-correct interpolation, or
the lecture's screen-space one.

perspective (GL 2.1 §3.5.1, eq. 3.6): at a sample with window barycentrics (a, b, c), a
    vertex value f is (a·f_1/w_1 + b·f_2/w_2 + c·f_3/w_3) / (a/w_1 + b/w_2 + c/w_3), which
    is linear in the triangle's own plane (a texture does not swim).
screen: linear in window x and y, the lecture's scanline formulas: along the edges through
    scanline y_s, I_a = I_1·(y_s - y_2)/(y_1 - y_2) + I_2·(y_1 - y_s)/(y_1 - y_2) (and I_b
    likewise on the other edge), then I_p = I_a·(x_b - x_p)/(x_b - x_a)
    + I_b·(x_p - x_a)/(x_b - x_a) along the span. Over a triangle this is the one affine
    function of (x, y) through its three vertex values, so it is the window barycentrics
    themselves: the perspective weights with every 1/w set to 1. On an edge ΔI/Δy is then
    constant, and a receding textured floor shows the affine warp.

Either applies to everything interpolated (Gouraud colours, Phong shading's normals and
points, texture coordinates); depth is linear in window coordinates under both.
"""

from __future__ import annotations

from phong.errors import InputError

INTERPOLATIONS = ("perspective", "screen")


def check_interpolation(value) -> str:
    """`value` if it names an interpolation, else InputError."""
    if not isinstance(value, str) or value not in INTERPOLATIONS:
        raise InputError(f"interpolation = {value!r}; expected one of "
                         f"{', '.join(INTERPOLATIONS)}", where="argument interpolation")
    return value


def apply_interpolation(setup, interpolation: str) -> None:
    """Make set-up triangles (`phong._kernels.clip.SetupTriangles`) interpolate as asked: for
    "screen", each vertex's 1/w is 1, so the raster's weights are the window barycentrics."""
    if interpolation == "screen":
        setup.invw[...] = 1.0
