"""Rendered images: linear float RGB + depth, saved atomically as PNG (8/16-bit) or .npy."""

from __future__ import annotations

import io
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO

import numpy as np

from phong.errors import InputError
from phong.io.atomic import target, write_atomic
from phong.scene._checks import file_path

FORMATS = (".png", ".npy")
PASS_FIELDS = ("linear_depth", "normals", "albedo", "object_id", "material_id", "mask")


def srgb_encode(linear: np.ndarray) -> np.ndarray:
    """IEC 61966-2-1 sRGB transfer function of values in [0, 1]."""
    c = np.clip(linear, 0.0, 1.0)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.power(c, 1.0 / 2.4) - 0.055)


def _unknown_format(ext: str) -> str:
    return (f"unknown output format {repr(ext) if ext else '(no extension)'}; expected one of "
            f"{', '.join(FORMATS)}")


def check_output_path(path: str | os.PathLike) -> Path:
    """Raise InputError unless `path` names a .png/.npy file that can be written.

    Checks the extension, that the path is not a folder, and that its folder exists and is
    writable, so a render can be refused before it starts.
    """
    path = file_path("path", path)
    ext = path.suffix.lower()
    if ext not in FORMATS:
        raise InputError(_unknown_format(ext), source=str(path))
    directory = target(path).parent
    if not os.access(directory, os.W_OK | os.X_OK):
        raise InputError(f"folder {str(directory)!r} is not writable; expected a folder you can "
                         "write to", source=str(path))
    return path


def _encode(rgb: np.ndarray, scale: float, dtype, srgb: bool, rows: int = 256) -> np.ndarray:
    """Clamp to [0, 1] (sRGB-encode), scale and round to nearest, a block of rows at a time
    (so a large image needs no full-size float temporaries)."""
    out = np.empty(rgb.shape, dtype=dtype)
    for r0 in range(0, rgb.shape[0], rows):
        block = rgb[r0:r0 + rows]
        c = srgb_encode(block) if srgb else np.clip(block, 0.0, 1.0)
        out[r0:r0 + rows] = np.floor(c * scale + 0.5)
    return out


@dataclass(frozen=True)
class Image:
    """A rendered frame, every plane top row first.

    rgb : (H, W, 3) float32 linear colour (unclamped outside GL mode)
    depth : (H, W) float32 window depth in [0, 1], 1.0 where nothing was drawn

    The passes `render(..., passes=...)` was asked for (`phong.raster.passes`), else None:
    linear_depth (H, W) float32 eye distance along the view axis, 0 where nothing was drawn;
    normals, albedo (H, W, 3) float32; object_id, material_id (H, W) int32, -1 where nothing;
    mask (H, W) float32 coverage in [0, 1].
    """

    rgb: np.ndarray
    depth: np.ndarray
    linear_depth: np.ndarray | None = None
    normals: np.ndarray | None = None
    albedo: np.ndarray | None = None
    object_id: np.ndarray | None = None
    material_id: np.ndarray | None = None
    mask: np.ndarray | None = None

    @property
    def passes(self) -> tuple[str, ...]:
        """The names of the planes this image holds besides rgb, in `PASSES` order."""
        return ("depth", *(k for k in PASS_FIELDS if getattr(self, k) is not None))

    def __repr__(self) -> str:
        """One line: size, the planes held, the range of the colours and what was drawn."""
        drawn = self.depth < 1.0
        lo, hi = (float(self.rgb.min()), float(self.rgb.max())) if self.rgb.size else (0, 0)
        return (f"Image({self.width}x{self.height}, rgb float32 in [{lo:.3g}, {hi:.3g}], "
                f"{', '.join(self.passes)}, {int(drawn.sum())} of {drawn.size} pixels drawn)")

    @property
    def width(self) -> int:
        """W, pixels."""
        return int(self.rgb.shape[1])

    @property
    def height(self) -> int:
        """H, pixels."""
        return int(self.rgb.shape[0])

    def to_uint8(self, srgb: bool = False) -> np.ndarray:
        """(H, W, 3) uint8, clamped to [0, 1] and rounded to nearest (GL's conversion)."""
        return _encode(self.rgb, 255.0, np.uint8, srgb)

    def to_uint16(self, srgb: bool = False) -> np.ndarray:
        """(H, W, 3) uint16, clamped to [0, 1] and rounded to nearest."""
        return _encode(self.rgb, 65535.0, np.uint16, srgb)

    def _writer(self, ext: str, bits: int, srgb: bool) -> Callable[[BinaryIO], None]:
        """A function writing this image as `ext` to an open binary file."""
        if type(bits) is not int or bits not in (8, 16):
            raise InputError(f"bits = {bits!r}; expected 8 or 16", where="argument bits")
        if not isinstance(srgb, (bool, np.bool_)):
            raise InputError(f"srgb = {srgb!r}; expected True or False", where="argument srgb")
        if ext == ".npy":
            if srgb or bits != 8:
                raise InputError(f"{'srgb=True' if srgb else f'bits={bits}'} applies to PNG "
                                 "output; a .npy file holds the linear float32 values",
                                 where="argument srgb" if srgb else "argument bits")
            return self._write_npy
        if ext != ".png":
            raise InputError(_unknown_format(ext))
        if bits == 8:
            def write(f: BinaryIO) -> None:
                from PIL import Image as PILImage

                PILImage.fromarray(self.to_uint8(srgb), "RGB").save(f, format="PNG")
            return write
        return lambda f: _save_png16(self.to_uint16(srgb), f)

    def _write_npy(self, f: BinaryIO, rows: int = 256) -> None:
        """float32 (H, W, 4): linear rgb + depth, in .npy format, a block of rows at a time."""
        h, w = self.height, self.width
        np.lib.format.write_array_header_1_0(
            f, {"descr": "<f4", "fortran_order": False, "shape": (h, w, 4)})
        for r0 in range(0, h, rows):
            block = np.empty((min(rows, h - r0), w, 4), dtype="<f4")
            block[..., :3] = self.rgb[r0:r0 + rows]
            block[..., 3] = self.depth[r0:r0 + rows]
            f.write(block.tobytes())

    def png_bytes(self, bits: int = 8, srgb: bool = False) -> bytes:
        """The colour as the bytes of a PNG file (8- or 16-bit RGB, sRGB-encoded or not)."""
        buf = io.BytesIO()
        self._writer(".png", bits, srgb)(buf)
        return buf.getvalue()

    def save(self, path: str | os.PathLike, bits: int = 8, srgb: bool = False) -> Path:
        """Write .png (8/16-bit RGB) or .npy (float32 (H, W, 4): rgb + depth), atomically.

        `srgb` and `bits` apply to PNG only: a .npy file holds the linear values.
        """
        path = file_path("path", path)
        ext = path.suffix.lower()
        if ext not in FORMATS:
            raise InputError(_unknown_format(ext), source=str(path))
        write_atomic(path, self._writer(ext, bits, srgb))
        return path

    def save_pass(self, name: str, path: str | os.PathLike) -> Path:
        """Write one pass atomically: .npy holds its array as it is (float32 or int32);
        .png is for ids (16-bit grey, id + 1 so that 0 is nothing drawn) and the mask
        (16-bit grey, coverage x 65535). depth is the window depth plane."""
        from phong.raster.passes import ID_PASSES, PASSES

        if name not in PASSES:
            raise InputError(f"unknown pass {name!r}; expected one of {', '.join(PASSES)}",
                             where="argument name")
        plane = getattr(self, name)
        if plane is None:
            raise InputError(f"this image has no {name} pass; expected one of "
                             f"{', '.join(self.passes)} (render(..., passes=[{name!r}]))",
                             where="argument name")
        path = file_path("path", path)
        ext = path.suffix.lower()
        if ext == ".npy":
            write_atomic(path, lambda f: np.save(f, np.ascontiguousarray(plane)))
            return path
        if ext != ".png" or name not in (*ID_PASSES, "mask"):
            raise InputError(f"the {name} pass is saved as .npy"
                             f"{' or .png' if name in (*ID_PASSES, 'mask') else ''}, not "
                             f"{ext or '(no extension)'}", source=str(path))
        if name == "mask":
            grey = np.floor(np.clip(plane, 0.0, 1.0) * 65535.0 + 0.5).astype(np.uint16)
        else:
            if plane.size and int(plane.max()) >= 65535:
                raise InputError(f"{name} reaches {int(plane.max())}; a 16-bit PNG holds ids "
                                 "up to 65534: save it as .npy", source=str(path))
            grey = (plane + 1).astype(np.uint16)

        def write(f: BinaryIO) -> None:
            from PIL import Image as PILImage

            PILImage.fromarray(grey).save(f, format="PNG")

        write_atomic(path, write)
        return path

    def _repr_png_(self) -> bytes:
        return self.png_bytes()


def _save_png16(rgb16: np.ndarray, f: BinaryIO, rows: int = 256) -> None:
    """16-bit RGB PNG (Pillow has no 16-bit RGB mode): written with zlib, a block of rows
    per IDAT chunk."""
    import struct
    import zlib

    h, w, _ = rgb16.shape

    def chunk(tag: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + tag + data
                + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF))

    f.write(b"\x89PNG\r\n\x1a\n")
    f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 16, 2, 0, 0, 0)))
    z = zlib.compressobj(6)
    for r0 in range(0, h, rows):
        block = rgb16[r0:r0 + rows]
        raw = np.zeros((block.shape[0], 1 + w * 6), dtype=np.uint8)  # filter byte 0: none
        raw[:, 1:] = block.astype(">u2").view(np.uint8).reshape(block.shape[0], w * 6)
        data = z.compress(raw.tobytes())
        if data:
            f.write(chunk(b"IDAT", data))
    f.write(chunk(b"IDAT", z.flush()))
    f.write(chunk(b"IEND", b""))
