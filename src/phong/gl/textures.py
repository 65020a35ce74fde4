"""GL texture objects and the texture unit: their state, and what a draw samples.

A texture object (glGenTextures, glBindTexture) holds its levels as glTexImage2D left them
(RGBA float32, GL's row order: row 0 is t = 0) and its sampler state (glTexParameter). When
a primitive is drawn with GL_TEXTURE_2D on, `TextureUnit.draw_state` gives what it samples:
a `phong.texture.Texture` (level 0 and, for a mipmapped min filter, the chain GL's
completeness rule asks for), a `Sampler` and the texture environment, or None. The texture
is built once per change of the object's images and shared by every draw until then.

GL 2.1 §3.8.10: an incomplete texture (the classic mistake: the default mipmapped min
filter with only level 0 given) disables texturing of its unit, as in Mesa (checked by the
conformance suite); phong.gl warns once, naming the cause. Texture coordinates per vertex
(texgen, the texture matrix) are `phong.gl.texcoords`'.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from phong._kernels.surface_maps import ENV_DECAL, ENV_MODULATE, ENV_REPLACE
from phong.gl import constants as C
from phong.texture.atlas import Sampler
from phong.texture.images import Texture

MAX_TEXTURE_SIZE = 16384  # llvmpipe's GL_MAX_TEXTURE_SIZE (15 levels)
MAX_TEXTURE_LEVELS = 15
FILTER_NAMES = {int(C.GL_NEAREST): "nearest", int(C.GL_LINEAR): "linear",
                int(C.GL_NEAREST_MIPMAP_NEAREST): "nearest_mipmap_nearest",
                int(C.GL_LINEAR_MIPMAP_NEAREST): "linear_mipmap_nearest",
                int(C.GL_NEAREST_MIPMAP_LINEAR): "nearest_mipmap_linear",
                int(C.GL_LINEAR_MIPMAP_LINEAR): "linear_mipmap_linear"}
MIPMAPPED = {int(C.GL_NEAREST_MIPMAP_NEAREST), int(C.GL_LINEAR_MIPMAP_NEAREST),
             int(C.GL_NEAREST_MIPMAP_LINEAR), int(C.GL_LINEAR_MIPMAP_LINEAR)}
# GL_CLAMP and GL_CLAMP_TO_BORDER sample as clamp-to-edge (a warning says so at glTexParameter)
WRAP_NAMES = {int(C.GL_REPEAT): "repeat", int(C.GL_CLAMP_TO_EDGE): "clamp_to_edge",
              int(C.GL_MIRRORED_REPEAT): "mirrored_repeat", int(C.GL_CLAMP): "clamp_to_edge",
              int(C.GL_CLAMP_TO_BORDER): "clamp_to_edge"}
# the kernels' texture environment of each glTexEnv mode, by the texture's base format:
# GL 2.1 table 3.22. An RGB or luminance texture's alpha is 1 in the texels, so REPLACE on
# it (C = Ct, A = Af) is DECAL's C = Cf(1 - At) + Ct·At, A = Af; GL_BLEND and GL_ADD, which
# the kernels do not have, draw as GL_MODULATE (with a warning at glTexEnv)
_RGB_LIKE = (int(C.GL_RGB), int(C.GL_LUMINANCE))


def environment(mode: int, base_format: int) -> int:
    """The ENV_* code that draws glTexEnv mode `mode` on a texture of `base_format`."""
    if mode == int(C.GL_REPLACE):
        return ENV_DECAL if base_format in _RGB_LIKE else ENV_REPLACE
    if mode == int(C.GL_DECAL):
        return ENV_DECAL
    return ENV_MODULATE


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

    def sampler(self) -> Sampler:
        return Sampler(FILTER_NAMES[self.min_filter], FILTER_NAMES[self.mag_filter],
                       WRAP_NAMES[self.wrap_s], WRAP_NAMES[self.wrap_t])


@dataclass(eq=False)
class TextureObject:
    """One texture object: its images by level and its parameters.

    levels : level -> (h, w, 4) float32 RGBA texels, GL's row order (row 0 at t = 0)
    formats : level -> the base internal format (GL_RGB, GL_RGBA, GL_LUMINANCE, ...)
    """

    name: int
    levels: dict[int, np.ndarray] = field(default_factory=dict)
    formats: dict[int, int] = field(default_factory=dict)
    params: TextureParams = field(default_factory=TextureParams)
    target: int = 0  # 0 until first bound
    _built: tuple | None = None  # (Texture or None, base format), until the images change

    def set_level(self, level: int, texels: np.ndarray, base_format: int) -> None:
        self.levels[level] = texels
        self.formats[level] = base_format
        self._built = None

    def changed(self) -> None:
        self._built = None

    def texture(self) -> tuple[Texture | None, int]:
        """(the `Texture` a draw samples, its base format); None where it is incomplete."""
        if self._built is None:
            self._built = self._build()
        return self._built

    def _build(self) -> tuple[Texture | None, int]:
        p = self.params
        base = p.base_level
        first = self.levels.get(base)
        if first is None or first.size == 0 or base > p.max_level:
            return None, int(C.GL_RGBA)
        fmt = self.formats[base]
        top = first[::-1]  # Texture keeps the image's order: top row (t = 1) first
        if p.min_filter not in MIPMAPPED:
            return Texture(np.ascontiguousarray(top), f"texture {self.name}"), fmt
        chain = [top]
        h, w = first.shape[:2]
        level = base
        while (h > 1 or w > 1) and level < p.max_level:  # GL 2.1 §3.8.10's complete chain
            level += 1
            h, w = max(h // 2, 1), max(w // 2, 1)
            lv = self.levels.get(level)
            if lv is None or lv.shape[:2] != (h, w) or self.formats[level] != fmt:
                return None, fmt
            chain.append(lv[::-1])
        return Texture.from_levels([np.ascontiguousarray(a) for a in chain],
                                   f"texture {self.name}"), fmt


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
    binding, the texture environment and coordinate generation. glPushAttrib(GL_TEXTURE_BIT)
    saves a copy, with the bound object's parameters (`bound_params`)."""

    binding: int = 0
    env_mode: int = int(C.GL_MODULATE)
    env_color: tuple = (0.0, 0.0, 0.0, 0.0)
    texgen: dict[int, TexGen] = field(default_factory=_texgens)
    bound_params: TextureParams | None = None


class TextureNames:
    """The texture objects of a context: object 0 (the default texture) and those made by
    glBindTexture of a name glGenTextures made (or any unused name, as GL 2.1 allows)."""

    def __init__(self) -> None:
        self.objects: dict[int, TextureObject] = {0: TextureObject(0)}

    def get(self, name: int) -> TextureObject:
        obj = self.objects.get(name)
        if obj is None:
            obj = self.objects[name] = TextureObject(name)
        return obj

    def delete(self, name: int) -> None:
        if name != 0:
            self.objects.pop(name, None)


def draw_state(ctx) -> tuple | None:
    """What a primitive drawn now samples: (Texture, Sampler, ENV_*), or None when
    GL_TEXTURE_2D is off or the bound texture is incomplete."""
    if not ctx.is_enabled(C.GL_TEXTURE_2D):
        return None
    unit = ctx.texture_unit
    obj = ctx.textures.get(unit.binding)
    texture, fmt = obj.texture()
    if texture is None:
        from phong.gl.api.command import warn_once

        warn_once(ctx, "texturing", f"texture {unit.binding} is incomplete (a mip level its "
                  "min filter needs is missing or of the wrong size: set GL_TEXTURE_MIN_FILTER "
                  "to GL_LINEAR or give every level); GL draws without it",
                  key="incomplete texture", stacklevel=6)
        return None
    return texture, obj.params.sampler(), environment(unit.env_mode, fmt)


def with_param(params: TextureParams, **changes) -> TextureParams:
    return replace(params, **changes)
