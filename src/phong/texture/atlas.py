"""Sampler state and the one packer of a frame's textures into a `TextureData`."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from phong._kernels.texture import (
    FILTER_LINEAR,
    FILTER_LINEAR_MIPMAP_LINEAR,
    FILTER_LINEAR_MIPMAP_NEAREST,
    FILTER_NEAREST,
    FILTER_NEAREST_MIPMAP_LINEAR,
    FILTER_NEAREST_MIPMAP_NEAREST,
    WRAP_CLAMP_TO_EDGE,
    WRAP_MIRRORED_REPEAT,
    WRAP_REPEAT,
    TextureData,
)
from phong.errors import InputError
from phong.texture.images import Texture

__all__ = ["FILTERS", "WRAPS", "Sampler", "TextureData", "pack_textures"]

FILTERS = {"nearest": FILTER_NEAREST, "linear": FILTER_LINEAR,
           "nearest_mipmap_nearest": FILTER_NEAREST_MIPMAP_NEAREST,
           "linear_mipmap_nearest": FILTER_LINEAR_MIPMAP_NEAREST,
           "nearest_mipmap_linear": FILTER_NEAREST_MIPMAP_LINEAR,
           "linear_mipmap_linear": FILTER_LINEAR_MIPMAP_LINEAR}
WRAPS = {"repeat": WRAP_REPEAT, "clamp_to_edge": WRAP_CLAMP_TO_EDGE,
         "mirrored_repeat": WRAP_MIRRORED_REPEAT}
# Material.texture_filter / texture_wrap -> GL's names
MATERIAL_FILTERS = {"nearest": ("nearest", "nearest"), "bilinear": ("linear", "linear"),
                    "trilinear": ("linear_mipmap_linear", "linear")}
MATERIAL_WRAPS = {"repeat": "repeat", "clamp": "clamp_to_edge", "mirror": "mirrored_repeat"}


@dataclass(frozen=True)
class Sampler:
    """How a texture is filtered and wrapped, in GL's words (glTexParameter); the defaults
    are GL's.

    min_filter : one of FILTERS ('nearest', 'linear', 'nearest_mipmap_nearest',
        'linear_mipmap_nearest', 'nearest_mipmap_linear' (GL's default),
        'linear_mipmap_linear')
    mag_filter : 'nearest' or 'linear' (GL's default)
    wrap_s, wrap_t : 'repeat' (GL's default), 'clamp_to_edge' or 'mirrored_repeat'
    """

    min_filter: str = "nearest_mipmap_linear"
    mag_filter: str = "linear"
    wrap_s: str = "repeat"
    wrap_t: str = "repeat"

    def __post_init__(self) -> None:
        for key, allowed in (("min_filter", FILTERS), ("mag_filter", ("nearest", "linear")),
                             ("wrap_s", WRAPS), ("wrap_t", WRAPS)):
            if getattr(self, key) not in allowed:
                raise InputError(f"{key} = {getattr(self, key)!r}; expected one of "
                                 f"{', '.join(allowed)}", source="argument", where=key)

    @classmethod
    def for_material(cls, texture_filter: str = "trilinear",
                     texture_wrap: str = "repeat") -> Sampler:
        """The sampler of a `Material`'s texture_filter ('nearest', 'bilinear',
        'trilinear': LINEAR_MIPMAP_LINEAR minified, LINEAR magnified) and texture_wrap
        ('repeat', 'clamp', 'mirror'), on both axes."""
        if texture_filter not in MATERIAL_FILTERS or texture_wrap not in MATERIAL_WRAPS:
            raise InputError(f"texture_filter = {texture_filter!r}, texture_wrap = "
                             f"{texture_wrap!r}; expected one of {', '.join(MATERIAL_FILTERS)}"
                             f" and one of {', '.join(MATERIAL_WRAPS)}", source="argument")
        minf, magf = MATERIAL_FILTERS[texture_filter]
        wrap = MATERIAL_WRAPS[texture_wrap]
        return cls(minf, magf, wrap, wrap)


def _gl_rows(texture: Texture) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The texture's levels flat in GL's row order (v = 0 first), with their widths and
    heights: built once per texture and kept on it. The kernels only read it (it stays
    writeable: numba compiles read-only arrays as another type, a second set of kernels);
    a frame of one texture samples it in place (`pack_textures`), with no copy."""
    cached = texture.__dict__.get("_gl_rows")
    if cached is None:
        levels = texture.levels
        flat = np.ascontiguousarray(np.concatenate([lv[::-1].reshape(-1, 4) for lv in levels]),
                                    dtype=np.float32)
        cached = (flat, np.array([lv.shape[1] for lv in levels], np.int32),
                  np.array([lv.shape[0] for lv in levels], np.int32))
        texture.__dict__["_gl_rows"] = cached  # frozen: a cache beside the fields
    return cached


def pack_textures(entries: Sequence[Texture | tuple[Texture, Sampler]]) -> TextureData:
    """One `TextureData` of every entry (a texture with its sampler, or a texture alone with
    GL's default `Sampler`); entry k of the list is texture index k in the kernels. Entries
    that share a `Texture` share its levels in the arrays."""
    images: dict[int, int] = {}  # id(texture) -> its first level row
    parts: list[np.ndarray] = []
    widths: list[int] = []
    heights: list[int] = []
    offsets: list[int] = []
    first, count, codes = [], [], []
    rows = 0
    for entry in entries:
        texture, sampler = entry if isinstance(entry, tuple) else (entry, Sampler())
        if not isinstance(texture, Texture) or not isinstance(sampler, Sampler):
            raise InputError(f"a {type(entry).__name__} in the textures; expected a Texture "
                             "or a (Texture, Sampler) pair", source="argument")
        flat, w, h = _gl_rows(texture)
        if id(texture) not in images:
            images[id(texture)] = len(widths)
            sizes = w.astype(np.int64) * h
            offsets.extend(rows + np.concatenate([[0], np.cumsum(sizes)[:-1]]))
            widths.extend(w)
            heights.extend(h)
            parts.append(flat)
            rows += flat.shape[0]
        first.append(images[id(texture)])
        count.append(len(w))
        codes.append((WRAPS[sampler.wrap_s], WRAPS[sampler.wrap_t],
                      FILTERS[sampler.min_filter], FILTERS[sampler.mag_filter]))
    c = np.array(codes, np.int32).reshape(-1, 4)
    if len(parts) == 1:  # one image (phong.gl's usual draw): its levels as they are kept
        texels = parts[0]
    else:
        texels = np.concatenate(parts) if parts else np.zeros((0, 4), np.float32)
    return TextureData(texels=np.ascontiguousarray(texels, np.float32),
                       level_offset=np.array(offsets, np.int64),
                       level_w=np.array(widths, np.int32), level_h=np.array(heights, np.int32),
                       first_level=np.array(first, np.int32),
                       num_levels=np.array(count, np.int32),
                       wrap_s=np.ascontiguousarray(c[:, 0]),
                       wrap_t=np.ascontiguousarray(c[:, 1]),
                       min_filter=np.ascontiguousarray(c[:, 2]),
                       mag_filter=np.ascontiguousarray(c[:, 3]))
