"""Texture images: loaded once per file, converted to RGBA float32, with their mip pyramid.

Orientation, as in OpenGL: texture coordinate v = 0 is the image's bottom row and v = 1
its top row (glTexImage2D's row 0 is t = 0, and image files are stored top row first, so an
image file's top row lands at v = 1). `Texture.texels` keeps the image's own order, top row
first; `phong.texture.pack_textures` writes GL's order for the kernels.
"""

from __future__ import annotations

import os
import struct
import threading
import weakref
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from phong.errors import InputError

__all__ = ["Texture", "mip_levels", "srgb_to_linear"]

EXPECTED = "expected a PNG, JPEG, TGA or BMP image"


def srgb_to_linear(values: np.ndarray) -> np.ndarray:
    """The sRGB EOTF (IEC 61966-2-1), exact: c/12.92 for c <= 0.04045, else
    ((c + 0.055)/1.055)^2.4; `values` in [0, 1], float64 result."""
    c = np.asarray(values, np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def _rgba(array: np.ndarray, source: str) -> np.ndarray:
    """(H, W, 4) float32 in [0, 1] of a (H, W), (H, W, 1-4) uint8, uint16 or float array:
    grey is copied to R, G and B, a missing alpha is 1."""
    a = np.asarray(array)
    if a.ndim == 2:
        a = a[..., None]
    if a.ndim != 3 or a.shape[2] not in (1, 2, 3, 4):
        raise InputError(f"an image of shape {np.shape(array)}; expected (H, W), (H, W, 3) "
                         "or (H, W, 4)", source=source)
    if a.shape[0] == 0 or a.shape[1] == 0:
        raise InputError(f"an image of size {a.shape[1]}x{a.shape[0]}; expected at least one "
                         "texel", source=source)
    if a.dtype == np.uint8:
        f = a.astype(np.float32) / np.float32(255.0)
    elif a.dtype == np.uint16:
        f = a.astype(np.float32) / np.float32(65535.0)
    elif a.dtype.kind == "f":
        f = a.astype(np.float32)
        if not np.all((f >= 0.0) & (f <= 1.0)):  # NaN fails too
            raise InputError("texel values outside [0, 1] (or NaN); expected floats in "
                             "[0, 1], or uint8", source=source)
    else:
        raise InputError(f"texels of dtype {a.dtype}; expected uint8, uint16 or float in "
                         "[0, 1]", source=source)
    n = f.shape[2]
    out = np.ones(f.shape[:2] + (4,), np.float32)
    if n <= 2:
        out[..., :3] = f[..., :1]
        if n == 2:
            out[..., 3] = f[..., 1]
    else:
        out[..., :n] = f
    return out


def _downsample(a: np.ndarray, axis: int) -> np.ndarray:
    """Halve axis `axis` (GL: floor(n/2), at least 1) with a box filter over the texels each
    new texel covers: new texel i averages source [i·r, (i+1)·r), r = n/m, weighting the
    texels cut at its ends by the part covered, so the mean is kept for odd sizes too."""
    n = a.shape[axis]
    m = max(n // 2, 1)
    if n == 2 * m:  # even: pairs
        b = np.moveaxis(a, axis, 0)
        return np.moveaxis(0.5 * (b[0::2] + b[1::2]), 0, axis)
    r = n / m
    begin = np.arange(m) * r
    end = begin + r
    shape_out = list(a.shape)
    shape_out[axis] = m
    out = np.zeros(shape_out, dtype=np.result_type(a.dtype, np.float32))
    for k in range(4):  # r < 3: a new texel covers at most 4 source texels
        idx = np.floor(begin).astype(np.int64) + k
        weight = np.clip(np.minimum(idx + 1, end) - np.maximum(idx, begin), 0.0, None) / r
        shape = [1] * a.ndim
        shape[axis] = m
        out = out + np.take(a, np.minimum(idx, n - 1), axis=axis) * weight.reshape(shape)
    return out


def mip_levels(texels: np.ndarray) -> list[np.ndarray]:
    """The mipmap chain of (H, W, C) texels, level 0 first, each level floor(size/2) (at
    least 1) of the one before, down to 1x1 (GL 2.1 §3.8.8), each box-filtered from the level
    before (`_downsample`), computed in float64, float32 results."""
    levels = [np.ascontiguousarray(texels, np.float32)]
    a = np.asarray(texels, np.float64)
    while a.shape[0] > 1 or a.shape[1] > 1:
        a = _downsample(_downsample(a, 0), 1)
        levels.append(np.ascontiguousarray(a, np.float32))
    return levels


@dataclass(frozen=True, eq=False)
class Texture:
    """An RGBA image to texture with.

    texels : (H, W, 4) float32 in [0, 1], the image's top row first (v = 1); built from a
        (H, W), (H, W, 3) or (H, W, 4) array of uint8, uint16 or float in [0, 1] (grey goes to
        R, G and B; a missing alpha is 1). Read-only: one texture is shared by every material
        that names its file.
    name : the file, or what the array is, for messages

    `Texture.load` reads a file (cached: one object per file); values are stored as given
    (encoded) unless the file or array is decoded from sRGB (`load(srgb=True)`,
    `from_srgb`). The mip pyramid (`levels`) is built once, on first use.
    """

    texels: np.ndarray
    name: str = "array"

    def __post_init__(self) -> None:
        t = self.texels
        if isinstance(t, str | os.PathLike | bytes) or t is None:
            raise InputError(f"texels = {t!r}; expected an array of texels (for an image file, "
                             "Texture.load(path))", source=self.name)
        if not (isinstance(t, np.ndarray) and t.dtype == np.float32 and t.ndim == 3
                and t.shape[2] == 4 and t.flags.c_contiguous and not t.flags.writeable
                and t.size > 0):
            t = _rgba(t, self.name)  # a fresh array: the caller's is left as it was
            t.flags.writeable = False
        object.__setattr__(self, "texels", t)

    def __repr__(self) -> str:
        return f"Texture({self.name!r}, {self.width}x{self.height})"

    @property
    def width(self) -> int:
        """Width of level 0, in texels."""
        return int(self.texels.shape[1])

    @property
    def height(self) -> int:
        """Height of level 0, in texels."""
        return int(self.texels.shape[0])

    @cached_property
    def levels(self) -> tuple[np.ndarray, ...]:
        """The mip pyramid, level 0 (`texels`) first, down to 1x1: (h_l, w_l, 4) float32,
        top row first, h_l = max(floor(H / 2^l), 1), likewise w_l (`mip_levels`)."""
        out = mip_levels(self.texels)
        for level in out:
            level.flags.writeable = False
        return tuple(out)

    @classmethod
    def from_levels(cls, levels: Sequence[np.ndarray], name: str = "array") -> Texture:
        """A texture whose mip levels are given (glTexImage2D level by level), top row first
        as `texels`: level l + 1 must be max(floor(size_l / 2), 1) on each axis; a chain
        that stops before 1x1 samples as GL's TEXTURE_MAX_LEVEL at its last level."""
        if not levels:
            raise InputError("no mip levels; expected level 0 at least", source=name)
        texture = cls(levels[0], name)
        out = [texture.texels]
        for lv, array in enumerate(levels[1:], start=1):
            t = _rgba(array, f"{name} level {lv}")
            h, w = out[-1].shape[:2]
            if t.shape[:2] != (max(h // 2, 1), max(w // 2, 1)):
                raise InputError(f"level {lv} is {t.shape[1]}x{t.shape[0]}; expected "
                                 f"{max(w // 2, 1)}x{max(h // 2, 1)} (half of level {lv - 1})",
                                 source=name)
            t.flags.writeable = False
            out.append(t)
        texture.__dict__["levels"] = tuple(out)  # what `levels` would have computed
        return texture

    @classmethod
    def from_srgb(cls, texels: np.ndarray, name: str = "array") -> Texture:
        """A texture of sRGB-encoded `texels` (as `Texture`'s), decoded to linear values
        (colour channels only: alpha is linear already)."""
        rgba = _rgba(texels, name)
        rgba[..., :3] = srgb_to_linear(rgba[..., :3])
        return cls(rgba, name)

    @classmethod
    def load(cls, path: str | os.PathLike, srgb: bool = False) -> Texture:
        """The texture of an image file (PNG, JPEG, TGA, BMP; anything Pillow reads), any mode
        converted to RGBA, 16-bit PNGs at full precision; srgb: decode the colour channels
        from sRGB to linear. One object per file: a second call with the same file (unchanged
        since: same modification time and size) and srgb returns the first one's texture."""
        if not isinstance(path, str | os.PathLike):
            raise InputError(f"{path!r} ({type(path).__name__}) is no file path; expected a str "
                             "or os.PathLike",
                             source="argument")
        try:
            resolved = Path(path).resolve()
            st = resolved.stat()
        except ValueError as e:  # a NUL in the name
            raise InputError(f"not a usable file name ({e}); {EXPECTED}",
                             source=repr(path)) from None
        except FileNotFoundError:
            raise InputError(f"no such file; {EXPECTED}", source=str(path)) from None
        except OSError as e:
            raise InputError(f"cannot read the file ({e.strerror}); {EXPECTED}",
                             source=str(path)) from None
        if resolved.is_dir():
            raise InputError(f"is a directory; {EXPECTED}", source=str(path))
        key = (str(resolved), st.st_mtime_ns, st.st_size, bool(srgb))
        with _CACHE_LOCK:
            cached = _CACHE.get(key)
        if cached is not None:
            return cached
        array = _read_image(resolved, str(path))
        texture = cls.from_srgb(array, str(path)) if srgb else cls(array, str(path))
        with _CACHE_LOCK:
            return _CACHE.setdefault(key, texture)


# loaded textures, kept while something (a material, a scene) holds them
_CACHE: weakref.WeakValueDictionary[tuple, Texture] = weakref.WeakValueDictionary()
_CACHE_LOCK = threading.Lock()


def _read_image(path: Path, source: str) -> np.ndarray:
    """(H, W, 1-4) uint8 or uint16 samples of an image file, the top row first; any problem
    with the file is one `InputError` naming it (Pillow's own exceptions do not leak)."""
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(path) as im:
            im.load()
            if im.width == 0 or im.height == 0:
                raise InputError(f"an image of size {im.width}x{im.height}; expected at least "
                                 "one texel", source=source)
            if im.mode in ("I;16", "I;16B", "I;16L", "I"):  # 16-bit grey
                return np.clip(np.asarray(im, np.int64), 0, 65535).astype(np.uint16)
            if im.mode not in ("L", "LA", "RGB", "RGBA"):
                return np.asarray(im.convert("RGBA"), np.uint8)  # palettes, 1-bit, CMYK ...
            return np.asarray(im, np.uint8)
    except InputError:
        raise
    except UnidentifiedImageError:
        raise InputError(f"not an image file Pillow can read; {EXPECTED}",
                         source=source) from None
    except Image.DecompressionBombError as e:
        raise InputError(f"too large an image ({e}); {EXPECTED}", source=source) from None
    except (OSError, SyntaxError, ValueError, EOFError, struct.error) as e:
        reason = getattr(e, "strerror", None) or str(e) or type(e).__name__
        raise InputError(f"unreadable or corrupt image ({reason}); {EXPECTED}",
                         source=source) from None

