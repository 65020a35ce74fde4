"""GL texture objects and the texture unit: their state, and what a draw samples.

A texture object (glGenTextures, glBindTexture) holds its levels as glTexImage2D left them
(RGBA float32, GL's row order: row 0 is t = 0), per face for a cube map, and its sampler
state (glTexParameter). When a primitive is drawn with GL_TEXTURE_CUBE_MAP or GL_TEXTURE_2D
on, `draw_state` gives what it samples: a `phong.texture.Texture` (level 0 and, for a
mipmapped min filter, the chain GL's completeness rule asks for) or a `CubeFaces` of six, a
`Sampler` and the texture environment (ENV_*, with ENV_CUBE_MAP set for a cube map), or
None. The textures are built once per change of the object's images and shared by every
draw until then.

GL 2.1 §3.8.15: a cube map takes precedence over a 2D texture. §3.8.10: an incomplete
texture (the classic mistake: the default mipmapped min filter with only level 0 given; for
a cube map also six base faces that are not square, of one size and one format) disables
texturing of its unit, as in Mesa (checked by the conformance suite); phong.gl warns once,
naming the cause. Where both targets are enabled and the cube map is incomplete, Mesa
(texstate.c, the highest-priority enabled target that is complete) draws with the 2D
texture, and so does phong.gl. Texture coordinates per vertex (texgen, the texture matrix)
are `phong.gl.texcoords`'.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from phong._kernels.surface_maps import (
    ENV_ADD,
    ENV_ADD_INTENSITY,
    ENV_BLEND,
    ENV_BLEND_INTENSITY,
    ENV_CUBE_MAP,
    ENV_DECAL,
    ENV_MODULATE,
    ENV_REPLACE,
    ENV_REPLACE_ALPHA,
)
from phong.gl import constants as C
from phong.texture.atlas import Sampler
from phong.texture.images import Texture

MAX_TEXTURE_SIZE = 16384  # llvmpipe's GL_MAX_TEXTURE_SIZE (15 levels)
MAX_TEXTURE_LEVELS = 15
CUBE_MAP = int(C.GL_TEXTURE_CUBE_MAP)
# the six face targets, in GL's order: face k of a cube is TEXTURE_CUBE_MAP_POSITIVE_X + k
# (+X, -X, +Y, -Y, +Z, -Z, the order of `_kernels.texture.cube_face_coords`)
CUBE_FACES = tuple(int(C.GL_TEXTURE_CUBE_MAP_POSITIVE_X) + k for k in range(6))
FILTER_NAMES = {int(C.GL_NEAREST): "nearest", int(C.GL_LINEAR): "linear",
                int(C.GL_NEAREST_MIPMAP_NEAREST): "nearest_mipmap_nearest",
                int(C.GL_LINEAR_MIPMAP_NEAREST): "linear_mipmap_nearest",
                int(C.GL_NEAREST_MIPMAP_LINEAR): "nearest_mipmap_linear",
                int(C.GL_LINEAR_MIPMAP_LINEAR): "linear_mipmap_linear"}
MIPMAPPED = {int(C.GL_NEAREST_MIPMAP_NEAREST), int(C.GL_LINEAR_MIPMAP_NEAREST),
             int(C.GL_NEAREST_MIPMAP_LINEAR), int(C.GL_LINEAR_MIPMAP_LINEAR)}
WRAP_NAMES = {int(C.GL_REPEAT): "repeat", int(C.GL_CLAMP_TO_EDGE): "clamp_to_edge",
              int(C.GL_MIRRORED_REPEAT): "mirrored_repeat", int(C.GL_CLAMP): "clamp",
              int(C.GL_CLAMP_TO_BORDER): "clamp_to_border"}
# the kernels' texture environment of each glTexEnv mode, by the texture's base format:
# GL 2.1 table 3.22 on the texels as phong.gl stores them (L (L, L, L, 1), LA (L, L, L, A),
# I (I, I, I, I), A (1, 1, 1, A), RGB (R, G, B, 1)). An RGB or luminance texture's alpha is 1,
# so REPLACE on it (C = Ct, A = Af) is DECAL's C = Cf(1 - At) + Ct·At, A = Af; MODULATE's
# C = Cf·Ct, A = Af·At is every format's row; ADD's C = Cf + Ct, A = Af·At and BLEND's
# C = Cf(1 - Ct) + Cc·Ct, A = Af·At are those of L, LA, RGB and RGBA (At = 1 gives their
# A = Af), INTENSITY's alpha (Af + It; Af(1 - It) + Ac·It) has codes of its own, and on an
# alpha texture (C = Cf, A = Af·At) both are MODULATE. DECAL is defined for RGB and RGBA
# only; on the other formats Mesa leaves the fragment as it is (C = Cf, A = Af, texstate.c:
# "matches the definition in NV_texture_shader"), and so does phong.gl: UNTEXTURED, drawn as
# without the texture. GL_COMBINE draws as GL_MODULATE (with a warning at glTexEnv).
_RGB_LIKE = (int(C.GL_RGB), int(C.GL_LUMINANCE))
_ALPHA = int(C.GL_ALPHA)
_INTENSITY = int(C.GL_INTENSITY)
UNTEXTURED = -1  # `environment`'s answer where the texture does not change the fragment


def environment(mode: int, base_format: int) -> int:
    """The ENV_* code that draws glTexEnv mode `mode` on a texture of `base_format`, or
    UNTEXTURED where the fragment is left as it is (GL_DECAL on L, LA, I and A textures)."""
    if mode == int(C.GL_REPLACE):
        if base_format == _ALPHA:
            return ENV_REPLACE_ALPHA
        return ENV_DECAL if base_format in _RGB_LIKE else ENV_REPLACE
    if mode == int(C.GL_DECAL):
        return ENV_DECAL if base_format in (int(C.GL_RGB), int(C.GL_RGBA)) else UNTEXTURED
    if mode in (int(C.GL_ADD), int(C.GL_BLEND)) and base_format != _ALPHA:
        add = mode == int(C.GL_ADD)
        if base_format == _INTENSITY:
            return ENV_ADD_INTENSITY if add else ENV_BLEND_INTENSITY
        return ENV_ADD if add else ENV_BLEND
    return ENV_MODULATE


def blends(env: int) -> bool:
    """Whether ENV_* code `env` (ENV_CUBE_MAP aside) reads GL_TEXTURE_ENV_COLOR."""
    return env & ~ENV_CUBE_MAP in (ENV_BLEND, ENV_BLEND_INTENSITY)


@dataclass(frozen=True)
class TextureParams:
    """glTexParameter's state of one texture object (GL 2.1 table 6.22, GL's defaults)."""

    min_filter: int = int(C.GL_NEAREST_MIPMAP_LINEAR)
    mag_filter: int = int(C.GL_LINEAR)
    wrap_s: int = int(C.GL_REPEAT)
    wrap_t: int = int(C.GL_REPEAT)
    base_level: int = 0
    max_level: int = 1000
    other: tuple = ()  # (pname, values) kept for glGetTexParameter only (border colour...)

    def border(self, base_format: int) -> tuple:
        """GL_TEXTURE_BORDER_COLOR clamped to [0, 1] and taken as the base format's
        components, as the texels are stored (Mesa's get_border_color, with phong.gl's
        storage): RGB (R, G, B, 1), L (R, R, R, 1), LA (R, R, R, A), I (R, R, R, R), A
        (1, 1, 1, A): an alpha texture's colour is 1, which modulate leaves as the
        fragment's, as GL does."""
        r, g, b, a = (min(max(x, 0.0), 1.0) if x == x else 0.0 for x in  # NaN: 0
                      dict(self.other).get(int(C.GL_TEXTURE_BORDER_COLOR), (0.0,) * 4))
        return {int(C.GL_RGB): (r, g, b, 1.0), int(C.GL_LUMINANCE): (r, r, r, 1.0),
                int(C.GL_LUMINANCE_ALPHA): (r, r, r, a), int(C.GL_INTENSITY): (r, r, r, r),
                int(C.GL_ALPHA): (1.0, 1.0, 1.0, a)}.get(int(base_format), (r, g, b, a))

    def sampler(self, cube: bool = False, base_format: int = int(C.GL_RGBA)) -> Sampler:
        """The object's `Sampler`; a cube map's faces clamp to their edges whatever the wrap
        modes, as llvmpipe samples them (checked against Mesa: GL_REPEAT, GL_MIRRORED_REPEAT
        and GL_CLAMP all give GL_CLAMP_TO_EDGE's texels there, with no seamless filtering
        across faces, GL 2.1's rule)."""
        if cube:
            return Sampler(FILTER_NAMES[self.min_filter], FILTER_NAMES[self.mag_filter],
                           "clamp_to_edge", "clamp_to_edge")
        return Sampler(FILTER_NAMES[self.min_filter], FILTER_NAMES[self.mag_filter],
                       WRAP_NAMES[self.wrap_s], WRAP_NAMES[self.wrap_t],
                       self.border(base_format))


@dataclass(frozen=True, eq=False)
class CubeFaces:
    """The six faces of a complete cube map, each a `Texture` (+X, -X, +Y, -Y, +Z, -Z)."""

    faces: tuple[Texture, ...]


@dataclass(eq=False)
class TextureObject:
    """One texture object: its images by level and its parameters.

    levels : level -> (h, w, 4) float32 RGBA texels, GL's row order (row 0 at t = 0)
    formats : level -> the base internal format (GL_RGB, GL_RGBA, GL_LUMINANCE, ...)
    faces : a cube map's (levels, formats) per face (+X, -X, +Y, -Y, +Z, -Z), as those
    """

    name: int
    levels: dict[int, np.ndarray] = field(default_factory=dict)
    formats: dict[int, int] = field(default_factory=dict)
    params: TextureParams = field(default_factory=TextureParams)
    target: int = 0  # 0 until first bound
    faces: tuple = field(default_factory=lambda: tuple(({}, {}) for _ in range(6)))
    # (the Texture, CubeFaces or None; its base format) until images or parameters change
    _built: tuple | None = None

    def images(self, face: int = -1) -> tuple[dict, dict]:
        """(levels, formats) of the 2D image (face -1) or of cube face `face` (0-5)."""
        return (self.levels, self.formats) if face < 0 else self.faces[face]

    def set_level(self, level: int, texels: np.ndarray, base_format: int,
                  face: int = -1) -> None:
        levels, formats = self.images(face)
        levels[level] = texels
        formats[level] = base_format
        self._built = None

    def changed(self) -> None:
        self._built = None

    def texture(self) -> tuple[Texture | CubeFaces | None, int]:
        """(the `Texture`, or for a cube map the `CubeFaces`, a draw samples, its base
        format); None where it is incomplete."""
        if self._built is None:
            self._built = self._build_cube() if self.target == CUBE_MAP else \
                _chain(self.levels, self.formats, self.params, f"texture {self.name}")
        return self._built

    def _build_cube(self) -> tuple[CubeFaces | None, int]:
        """GL 2.1 §3.8.10's cube completeness: the six base faces square, of one size and
        one format; for a mipmapped min filter each face's chain complete as well."""
        p = self.params
        bases = [levels.get(p.base_level) for levels, _ in self.faces]
        if any(b is None for b in bases):
            return None, int(C.GL_RGBA)
        fmts = {formats[p.base_level] for _, formats in self.faces}
        sizes = {b.shape[:2] for b in bases}
        size = next(iter(sizes))
        if len(fmts) != 1 or len(sizes) != 1 or size[0] != size[1]:
            return None, int(C.GL_RGBA)
        built = [_chain(levels, formats, p, f"texture {self.name} face {k}")
                 for k, (levels, formats) in enumerate(self.faces)]
        faces = tuple(texture for texture, _ in built if texture is not None)
        if len(faces) != 6:
            return None, built[0][1]
        return CubeFaces(faces), built[0][1]


def _chain(levels: dict, formats: dict, p: TextureParams,
           name: str) -> tuple[Texture | None, int]:
    """(the `Texture` of one image's levels under parameters p, its base format); None where
    GL 2.1 §3.8.10's mipmap chain is incomplete."""
    base = p.base_level
    first = levels.get(base)
    if first is None or first.size == 0 or base > p.max_level:
        return None, int(C.GL_RGBA)
    fmt = formats[base]
    top = first[::-1]  # Texture keeps the image's order: top row (t = 1) first
    if p.min_filter not in MIPMAPPED:
        return Texture(np.ascontiguousarray(top), name), fmt
    chain = [top]
    h, w = first.shape[:2]
    level = base
    while (h > 1 or w > 1) and level < p.max_level:  # GL 2.1 §3.8.10's complete chain
        level += 1
        h, w = max(h // 2, 1), max(w // 2, 1)
        lv = levels.get(level)
        if lv is None or lv.shape[:2] != (h, w) or formats[level] != fmt:
            return None, fmt
        chain.append(lv[::-1])
    return Texture.from_levels([np.ascontiguousarray(a) for a in chain], name), fmt


@dataclass
class TexGen:
    """glTexGen's state of one coordinate (GL 2.1 table 6.18): mode, object and eye planes
    (the eye plane stored times the inverse modelview of glTexGen's moment)."""

    mode: int = int(C.GL_EYE_LINEAR)
    object_plane: tuple = (0.0, 0.0, 0.0, 0.0)
    eye_plane: tuple = (0.0, 0.0, 0.0, 0.0)


def _texgens() -> dict[int, TexGen]:
    planes = {int(C.GL_S): (1.0, 0.0, 0.0, 0.0), int(C.GL_T): (0.0, 1.0, 0.0, 0.0),
              int(C.GL_R): (0.0, 0.0, 0.0, 0.0), int(C.GL_Q): (0.0, 0.0, 0.0, 0.0)}
    return {k: TexGen(object_plane=p, eye_plane=p) for k, p in planes.items()}


@dataclass
class TextureUnit:
    """The texture unit's state (one unit: GL_MAX_TEXTURE_UNITS is 1 in phong.gl): the
    bindings (GL_TEXTURE_2D's, GL_TEXTURE_CUBE_MAP's), the texture environment and
    coordinate generation. glPushAttrib(GL_TEXTURE_BIT) saves a copy, with the bound
    objects' parameters (`bound_params`, `bound_cube_params`)."""

    binding: int = 0
    env_mode: int = int(C.GL_MODULATE)
    env_color: tuple = (0.0, 0.0, 0.0, 0.0)
    texgen: dict[int, TexGen] = field(default_factory=_texgens)
    bound_params: TextureParams | None = None
    cube_binding: int = 0
    bound_cube_params: TextureParams | None = None


class TextureNames:
    """The texture objects of a context: object 0 (the default 2D texture), the default cube
    map (`default_cube`, GL's texture 0 of that target) and those made by glBindTexture of a
    name glGenTextures made (or any unused name, as GL 2.1 allows)."""

    def __init__(self) -> None:
        self.objects: dict[int, TextureObject] = {0: TextureObject(0)}
        self.default_cube = TextureObject(0, target=CUBE_MAP)

    def bound(self, unit: TextureUnit, cube: bool = False) -> TextureObject:
        """The object bound to the unit's GL_TEXTURE_2D (or GL_TEXTURE_CUBE_MAP)."""
        if cube:
            return self.get(unit.cube_binding) if unit.cube_binding else self.default_cube
        return self.get(unit.binding)

    def get(self, name: int) -> TextureObject:
        obj = self.objects.get(name)
        if obj is None:
            obj = self.objects[name] = TextureObject(name)
        return obj

    def delete(self, name: int) -> None:
        if name != 0:
            self.objects.pop(name, None)


def draw_state(ctx) -> tuple | None:
    """What a primitive drawn now samples: (Texture, Sampler, ENV_*, env colour) or, for a
    cube map, (CubeFaces, Sampler, ENV_* | ENV_CUBE_MAP, env colour); None when
    GL_TEXTURE_CUBE_MAP and GL_TEXTURE_2D are off or their bound textures incomplete. The
    env colour is GL_TEXTURE_ENV_COLOR's (r, g, b, a) where the environment reads it
    (`blends`), else None. None as well where the environment leaves the fragment as it is
    (`UNTEXTURED`)."""
    unit = ctx.texture_unit
    for cube in (True, False):  # GL 2.1 §3.8.15: the cube map first
        if not ctx.is_enabled(C.GL_TEXTURE_CUBE_MAP if cube else C.GL_TEXTURE_2D):
            continue
        obj = ctx.textures.bound(unit, cube)
        texture, fmt = obj.texture()
        if texture is None:
            _warn_incomplete(ctx, unit.cube_binding if cube else unit.binding, cube)
            continue
        env = environment(unit.env_mode, fmt)
        if env == UNTEXTURED:
            return None
        return (texture, obj.params.sampler(cube, fmt), (env | ENV_CUBE_MAP) if cube else env,
                tuple(unit.env_color) if blends(env) else None)
    return None


def _warn_incomplete(ctx, name: int, cube: bool) -> None:
    from phong.gl.api.command import warn_once

    if cube:
        warn_once(ctx, "texturing", f"cube map texture {name} is incomplete (its six faces "
                  "need square base images of one size and one format, and each face every "
                  "mip level its min filter needs); GL draws without it",
                  key="incomplete cube map", stacklevel=7)
    else:
        warn_once(ctx, "texturing", f"texture {name} is incomplete (a mip level its min "
                  "filter needs is missing or of the wrong size: set GL_TEXTURE_MIN_FILTER to "
                  "GL_LINEAR or give every level); GL draws without it",
                  key="incomplete texture", stacklevel=7)


def with_param(params: TextureParams, **changes) -> TextureParams:
    return replace(params, **changes)
