"""Sampler state and the one packer of a frame's textures into a `TextureData`."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from phong._kernels.texture import (
    FILTER_LINEAR,
    FILTER_LINEAR_MIPMAP_LINEAR,
    FILTER_LINEAR_MIPMAP_NEAREST,
    FILTER_NEAREST,
    FILTER_NEAREST_MIPMAP_LINEAR,
    FILTER_NEAREST_MIPMAP_NEAREST,
    WRAP_CLAMP,
    WRAP_CLAMP_TO_BORDER,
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
         "mirrored_repeat": WRAP_MIRRORED_REPEAT, "clamp_to_border": WRAP_CLAMP_TO_BORDER,
         "clamp": WRAP_CLAMP}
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
    wrap_s, wrap_t : 'repeat' (GL's default), 'clamp_to_edge', 'mirrored_repeat',
        'clamp_to_border' or GL 1.x's 'clamp' (both read `border` outside the image)
    border : the border colour (r, g, b, a), each in [0, 1] (GL's TEXTURE_BORDER_COLOR)
    """

    min_filter: str = "nearest_mipmap_linear"
    mag_filter: str = "linear"
    wrap_s: str = "repeat"
    wrap_t: str = "repeat"
    border: tuple = (0.0, 0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        for key, allowed in (("min_filter", FILTERS), ("mag_filter", ("nearest", "linear")),
                             ("wrap_s", WRAPS), ("wrap_t", WRAPS)):
            if getattr(self, key) not in allowed:
                raise InputError(f"{key} = {getattr(self, key)!r}; expected one of "
                                 f"{', '.join(allowed)}", source="argument", where=key)
        try:
            border = tuple(float(x) for x in self.border)
        except (TypeError, ValueError):
            border = ()
        if len(border) != 4 or not all(0.0 <= x <= 1.0 for x in border):
            raise InputError(f"border = {self.border!r}; expected 4 numbers in [0, 1]",
                             source="argument", where="border")
        object.__setattr__(self, "border", border)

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


def _as_bytes(level: np.ndarray) -> np.ndarray | None:
    """The level's texels as uint8 (RGBA·255) when every value is a whole number of 255ths
    (then exactly what an 8-bit image gives: q/255 in float32), else None."""
    q = np.rint(level * np.float32(255.0))
    if q.min(initial=0.0) < 0.0 or q.max(initial=0.0) > 255.0:
        return None
    if not np.array_equal(q.astype(np.float32) / np.float32(255.0), level):
        return None
    return q.astype(np.uint8)


class _Rows(NamedTuple):
    """A texture's levels flat in GL's row order (v = 0 first): those stored as bytes (8-bit
    data) in `bytes_`, the others as float32 in `floats`, each level at `offset` rows into
    its array (`TextureData`)."""

    floats: np.ndarray
    bytes_: np.ndarray
    width: np.ndarray
    height: np.ndarray
    u8: np.ndarray
    offset: np.ndarray


def _gl_rows(texture: Texture) -> _Rows:
    """The texture's `_Rows`: built once per texture and kept on it. The kernels only read
    them (they stay writeable: numba compiles read-only arrays as another type, a second set
    of kernels); a frame of one texture samples them in place (`pack_textures`), no copy."""
    cached = texture.__dict__.get("_gl_rows")
    if cached is None:
        floats: list[np.ndarray] = []
        bytes_: list[np.ndarray] = []
        u8, offset = [], []
        n_floats = n_bytes = 0
        for lv in texture.levels:
            rows = np.ascontiguousarray(lv[::-1].reshape(-1, 4), dtype=np.float32)
            b = _as_bytes(rows)
            if b is None:
                floats.append(rows)
                offset.append(n_floats)
                n_floats += rows.shape[0]
            else:
                bytes_.append(b)
                offset.append(n_bytes)
                n_bytes += b.shape[0]
            u8.append(b is not None)
        cached = _Rows(
            np.concatenate(floats) if floats else np.zeros((0, 4), np.float32),
            np.concatenate(bytes_) if bytes_ else np.zeros((0, 4), np.uint8),
            np.array([lv.shape[1] for lv in texture.levels], np.int32),
            np.array([lv.shape[0] for lv in texture.levels], np.int32),
            np.array(u8, np.uint8), np.array(offset, np.int64))
        texture.__dict__["_gl_rows"] = cached  # frozen: a cache beside the fields
    return cached


def pack_textures(entries: Sequence[Texture | tuple[Texture, Sampler]]) -> TextureData:
    """One `TextureData` of every entry (a texture with its sampler, or a texture alone with
    GL's default `Sampler`); entry k of the list is texture index k in the kernels. Entries
    that share a `Texture` share its levels in the arrays."""
    images: dict[int, int] = {}  # id(texture) -> its first level row
    floats: list[np.ndarray] = []
    bytes_: list[np.ndarray] = []
    widths: list[int] = []
    heights: list[int] = []
    offsets: list[int] = []
    u8: list[int] = []
    first, count, codes, borders = [], [], [], []
    n_floats = n_bytes = 0
    for entry in entries:
        texture, sampler = entry if isinstance(entry, tuple) else (entry, Sampler())
        if not isinstance(texture, Texture) or not isinstance(sampler, Sampler):
            raise InputError(f"a {type(entry).__name__} in the textures; expected a Texture "
                             "or a (Texture, Sampler) pair", source="argument")
        rows = _gl_rows(texture)
        if id(texture) not in images:
            images[id(texture)] = len(widths)
            offsets.extend(np.where(rows.u8 != 0, n_bytes, n_floats) + rows.offset)
            widths.extend(rows.width)
            heights.extend(rows.height)
            u8.extend(rows.u8)
            floats.append(rows.floats)
            bytes_.append(rows.bytes_)
            n_floats += rows.floats.shape[0]
            n_bytes += rows.bytes_.shape[0]
        first.append(images[id(texture)])
        count.append(len(rows.width))
        codes.append((WRAPS[sampler.wrap_s], WRAPS[sampler.wrap_t],
                      FILTERS[sampler.min_filter], FILTERS[sampler.mag_filter]))
        borders.append(sampler.border)
    c = np.array(codes, np.int32).reshape(-1, 4)
    # one image (phong.gl's usual draw): its levels as they are kept
    texels = floats[0] if len(floats) == 1 else (
        np.concatenate(floats) if floats else np.zeros((0, 4), np.float32))
    texels8 = bytes_[0] if len(bytes_) == 1 else (
        np.concatenate(bytes_) if bytes_ else np.zeros((0, 4), np.uint8))
    return TextureData(texels=np.ascontiguousarray(texels, np.float32),
                       level_offset=np.array(offsets, np.int64),
                       level_w=np.array(widths, np.int32), level_h=np.array(heights, np.int32),
                       first_level=np.array(first, np.int32),
                       num_levels=np.array(count, np.int32),
                       wrap_s=np.ascontiguousarray(c[:, 0]),
                       wrap_t=np.ascontiguousarray(c[:, 1]),
                       min_filter=np.ascontiguousarray(c[:, 2]),
                       mag_filter=np.ascontiguousarray(c[:, 3]),
                       texels8=np.ascontiguousarray(texels8, np.uint8),
                       level_u8=np.array(u8, np.uint8),
                       border=np.array(borders, np.float32).reshape(-1, 4))
