"""Sheets: images laid out in a labelled grid, for the lecture's pictures and for notebooks.

    sheet = phong.show([a, b, c], labels=["flat", "gouraud", "phong"])
    sheet.save("sheet.png")          # or, in a notebook, the sheet displays itself

A cell is a `phong.Image` (its colour, clamped and rounded as `Image.to_uint8` does, or
sRGB-encoded), an (H, W, 3) or (H, W) array (float in [0, 1] or uint8), or None (left empty).
"""

from __future__ import annotations

import io
import os
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from phong.errors import InputError

PAD = 6  # pixels between cells and around the sheet
BACKDROP = (255, 255, 255)
INK = (20, 20, 20)
FONT_SIZE = 15


def _font(size: int = FONT_SIZE):
    from PIL import ImageFont

    try:  # Pillow >= 10.1 with FreeType: a scalable default font
        return ImageFont.load_default(size=size)
    except (TypeError, OSError, ImportError):  # pragma: no cover - Pillow without FreeType
        return ImageFont.load_default()


def as_rgb8(cell, srgb: bool = False, where: str = "image") -> np.ndarray:
    """(H, W, 3) uint8 of a sheet cell: a phong.Image, or an (H, W[, 3 or 4]) array."""
    from phong.image import Image, srgb_encode

    if isinstance(cell, Image):
        return cell.to_uint8(srgb=srgb)
    try:
        a = np.asarray(cell)
    except (TypeError, ValueError):  # ragged nested lists
        raise InputError(f"a {type(cell).__name__} that is not an array of pixels; expected "
                         "(H, W), (H, W, 3) or (H, W, 4) pixels", where=where) from None
    if a.ndim == 2:
        a = np.repeat(a[:, :, None], 3, axis=2)
    if a.ndim != 3 or a.shape[2] not in (3, 4) or a.shape[0] < 1 or a.shape[1] < 1:
        raise InputError(f"an array of shape {a.shape}; expected (H, W), (H, W, 3) or "
                         "(H, W, 4) pixels", where=where)
    a = a[:, :, :3]
    if a.dtype == np.uint8:
        return np.ascontiguousarray(a)
    if a.dtype.kind not in "fiub":
        raise InputError(f"an array of {a.dtype}; expected float values in [0, 1] or uint8",
                         where=where)
    f = np.nan_to_num(a.astype(np.float64), nan=0.0, posinf=1.0, neginf=0.0)
    f = srgb_encode(f) if srgb else np.clip(f, 0.0, 1.0)
    return np.floor(f * 255.0 + 0.5).astype(np.uint8)


class Sheet:
    """A laid-out picture: `image` (H, W, 3) uint8; `boxes`, where each cell lies: (row,
    column) -> (x, y, width, height) in pixels, top-left origin; `save(path)` writes it as a
    PNG (atomically); a notebook shows it inline (`_repr_png_`)."""

    def __init__(self, image: np.ndarray,
                 boxes: dict[tuple[int, int], tuple[int, int, int, int]] | None = None):
        self.image = image
        self.boxes = boxes or {}

    @property
    def width(self) -> int:
        return int(self.image.shape[1])

    @property
    def height(self) -> int:
        return int(self.image.shape[0])

    def __repr__(self) -> str:
        return f"Sheet({self.width}x{self.height})"

    def png_bytes(self) -> bytes:
        from PIL import Image as PILImage

        buf = io.BytesIO()
        PILImage.fromarray(self.image).save(buf, format="PNG")
        return buf.getvalue()

    def save(self, path: str | os.PathLike) -> Path:
        """Write the sheet as a PNG at `path` (atomically: a failed write leaves no file)."""
        return save_png(path, self.png_bytes, "a sheet")

    def _repr_png_(self) -> bytes:
        return self.png_bytes()


def save_png(path: str | os.PathLike, png: Callable[[], bytes], what: str) -> Path:
    """Write the PNG that `png()` makes at `path` (a .png, checked before `png` runs),
    atomically: a failed write leaves no file."""
    from phong.io.atomic import write_atomic
    from phong.scene._checks import file_path

    path = file_path("path", path)
    if path.suffix.lower() != ".png":
        raise InputError(f"{what} is saved as .png; got {path.suffix or '(no extension)'!r}",
                         source=str(path))
    write_atomic(path, png())
    return path


def _text_size(draw, text: str, font) -> tuple[int, int]:
    x0, y0, x1, y1 = draw.textbbox((0, 0), text, font=font)
    return int(x1 - x0), int(y1 - y0)


def grid(cells: Sequence[Sequence], rows: Sequence[str] = (), columns: Sequence[str] = (),
         title: str | None = None, srgb: bool = False) -> Sheet:
    """A sheet of `cells` (a list of rows, each a list of cells), with the column names
    above the first row, the row names at the left of each row, and a title on top."""
    from PIL import Image as PILImage
    from PIL import ImageDraw

    for name, texts in (("rows", rows), ("columns", columns),
                        ("title", [] if title is None else [title])):
        if isinstance(texts, str) or not all(isinstance(t, str) for t in texts):
            raise InputError(f"{name} = {texts!r}; expected "
                             + ("a string" if name == "title" else "a list of strings"),
                             where=f"argument {name}")
    pixels = [[None if c is None else as_rgb8(c, srgb, f"cell ({i}, {j})")
               for j, c in enumerate(row)] for i, row in enumerate(cells)]
    n_rows = len(pixels)
    n_cols = max((len(r) for r in pixels), default=0)
    if n_rows == 0 or n_cols == 0:
        raise InputError("no images to lay out; expected at least one", where="argument images")
    col_w = [max((c.shape[1] for r in pixels for k, c in enumerate(r)
                  if k == j and c is not None), default=1) for j in range(n_cols)]
    row_h = [max((c.shape[0] for c in r if c is not None), default=1) for r in pixels]
    font = _font()
    probe = ImageDraw.Draw(PILImage.new("RGB", (1, 1)))
    line_h = _text_size(probe, "Ag", font)[1] + 4
    label_w = max((_text_size(probe, t, font)[0] for t in rows), default=0)
    left = PAD + (label_w + PAD if rows else 0)
    top = PAD + (line_h + PAD if title else 0) + (line_h if columns else 0)
    width = left + sum(col_w) + PAD * n_cols
    height = top + sum(row_h) + PAD * n_rows
    sheet = PILImage.new("RGB", (width, height), BACKDROP)
    draw = ImageDraw.Draw(sheet)
    if title:
        draw.text((PAD, PAD), title, fill=INK, font=font)
    x = left
    for j in range(n_cols):
        if j < len(columns):
            tw = _text_size(draw, columns[j], font)[0]
            draw.text((x + max((col_w[j] - tw) // 2, 0), top - line_h), columns[j], fill=INK,
                      font=font)
        x += col_w[j] + PAD
    y = top
    boxes = {}
    for i, r in enumerate(pixels):
        if i < len(rows):
            draw.text((PAD, y + max((row_h[i] - line_h) // 2, 0)), rows[i], fill=INK, font=font)
        x = left
        for j in range(n_cols):
            c = r[j] if j < len(r) else None
            if c is not None:
                sheet.paste(PILImage.fromarray(c), (x, y))
                boxes[(i, j)] = (x, y, int(c.shape[1]), int(c.shape[0]))
            x += col_w[j] + PAD
        y += row_h[i] + PAD
    return Sheet(np.asarray(sheet), boxes)


def show(images: Sequence, labels: Sequence[str] | None = None, columns: int | None = None,
         title: str | None = None, srgb: bool = False) -> Sheet:
    """`images` side by side (in rows of `columns`, default all in one row), each named by
    its label above it: a Sheet, which a notebook displays inline."""
    if isinstance(images, np.ndarray) or not isinstance(images, Sequence):
        images = [images]
    images = list(images)
    if labels is not None and (isinstance(labels, str) or not isinstance(labels, Sequence)):
        raise InputError(f"labels = {labels!r}; expected a list of strings, one per image",
                         where="argument labels")
    labels = [] if labels is None else [str(t) for t in labels]
    if labels and len(labels) != len(images):
        raise InputError(f"{len(labels)} labels for {len(images)} images; expected one each",
                         where="argument labels")
    if columns is None:
        columns = max(len(images), 1)
    if isinstance(columns, bool) or not isinstance(columns, int) or columns < 1:
        raise InputError(f"columns = {columns!r}; expected a whole number >= 1",
                         where="argument columns")
    if not labels:
        cells = [images[i:i + columns] for i in range(0, len(images), columns)]
        return grid(cells, title=title, srgb=srgb)
    # each row of images under its own row of labels: a grid of one-cell sheets
    blocks = []
    for i in range(0, len(images), columns):
        blocks.append([grid([[im]], columns=[lab], srgb=srgb).image
                       for im, lab in zip(images[i:i + columns], labels[i:i + columns],
                                          strict=True)])
    return grid(blocks, title=title)
