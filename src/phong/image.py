"""Rendered images: linear float RGB + depth, saved atomically as PNG (8/16-bit) or .npy."""

from __future__ import annotations

import io
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from phong.errors import InputError

FORMATS = (".png", ".npy")


def srgb_encode(linear: np.ndarray) -> np.ndarray:
    """IEC 61966-2-1 sRGB transfer function of values in [0, 1]."""
    c = np.clip(linear, 0.0, 1.0)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.power(c, 1.0 / 2.4) - 0.055)


def write_atomic(path: str | os.PathLike, data: bytes) -> None:
    """Write `data` to a temporary file beside `path`, then rename it into place.

    A failure leaves any existing file at `path` untouched and no partial file behind.
    """
    path = Path(path)
    directory = path.parent if str(path.parent) else Path(".")
    if not directory.is_dir():
        raise InputError(f"folder {str(directory)!r} does not exist", source=str(path))
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=directory)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


@dataclass(frozen=True)
class Image:
    """A rendered frame.

    rgb : (H, W, 3) float32 linear colour, top row first (unclamped outside GL mode)
    depth : (H, W) float32 window depth in [0, 1], 1.0 where nothing was drawn
    """

    rgb: np.ndarray
    depth: np.ndarray

    @property
    def width(self) -> int:
        return int(self.rgb.shape[1])

    @property
    def height(self) -> int:
        return int(self.rgb.shape[0])

    def to_uint8(self, srgb: bool = False) -> np.ndarray:
        """(H, W, 3) uint8, clamped to [0, 1] and rounded to nearest (GL's conversion)."""
        c = srgb_encode(self.rgb) if srgb else np.clip(self.rgb, 0.0, 1.0)
        return np.floor(c * 255.0 + 0.5).astype(np.uint8)

    def to_uint16(self, srgb: bool = False) -> np.ndarray:
        c = srgb_encode(self.rgb) if srgb else np.clip(self.rgb, 0.0, 1.0)
        return np.floor(c * 65535.0 + 0.5).astype(np.uint16)

    def png_bytes(self, bits: int = 8, srgb: bool = False) -> bytes:
        from PIL import Image as PILImage

        buf = io.BytesIO()
        if bits == 8:
            PILImage.fromarray(self.to_uint8(srgb), "RGB").save(buf, format="PNG")
        elif bits == 16:
            _save_png16(self.to_uint16(srgb), buf)
        else:
            raise InputError(f"bits = {bits}; expected 8 or 16", where="argument bits")
        return buf.getvalue()

    def save(self, path: str | os.PathLike, bits: int = 8, srgb: bool = False) -> Path:
        """Write .png (8/16-bit RGB) or .npy (float32 (H, W, 4): rgb + depth), atomically."""
        path = Path(path)
        ext = path.suffix.lower()
        if ext == ".png":
            data = self.png_bytes(bits, srgb)
        elif ext == ".npy":
            buf = io.BytesIO()
            np.save(buf, np.dstack([self.rgb, self.depth]).astype(np.float32))
            data = buf.getvalue()
        else:
            raise InputError(f"unknown output format {ext or '(none)'!r}; expected one of "
                             f"{', '.join(FORMATS)}", source=str(path))
        write_atomic(path, data)
        return path

    def _repr_png_(self) -> bytes:
        return self.png_bytes()


def _save_png16(rgb16: np.ndarray, buf) -> None:
    """16-bit RGB PNG (Pillow has no 16-bit RGB mode): written with zlib directly."""
    import struct
    import zlib

    h, w, _ = rgb16.shape
    raw = np.zeros((h, 1 + w * 6), dtype=np.uint8)
    raw[:, 1:] = rgb16.astype(">u2").view(np.uint8).reshape(h, w * 6)

    def chunk(tag: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + tag + data
                + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF))

    buf.write(b"\x89PNG\r\n\x1a\n")
    buf.write(chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 16, 2, 0, 0, 0)))
    buf.write(chunk(b"IDAT", zlib.compress(raw.tobytes(), 6)))
    buf.write(chunk(b"IEND", b""))
