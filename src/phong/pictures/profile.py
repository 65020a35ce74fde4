"""Scanline profiles: the intensity along a row, a column or a line of pixels, for several
shading models overlaid, under the image with the line marked.

    p = phong.profile(scene, row=300, shading=("flat", "gouraud", "phong"))
    p.values["gouraud"]     # (N, 3) the pixels' values along the line
    p.save("profile.png")   # the picture (matplotlib); p.save_csv("profile.csv") the numbers

Flat shading shows steps at the facets' edges, Gouraud shading a slope that breaks at every
edge (a first-derivative discontinuity: where the eye sees Mach bands, bright and dark
stripes that are not in the image), Phong shading neither. The values are the image's
(linear, clamped to [0, 1] as the PNG stores them, before 8-bit rounding); the intensity
plotted is their luminance Y = 0.2126 R + 0.7152 G + 0.0722 B (Rec. 709).
"""

from __future__ import annotations

import io
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from phong.errors import InputError
from phong.image import Image
from phong.pictures.names import choices
from phong.scene.scene import Scene
from phong.shading.models import SHADING_MODELS

LUMINANCE = np.array([0.2126, 0.7152, 0.0722])
DEFAULT_SHADINGS = ("flat", "gouraud", "phong")
COLOURS = {"constant": "#7f7f7f", "flat": "#1f77b4", "gouraud": "#d62728", "phong": "#2ca02c",
           "trace": "#9467bd"}


def line_pixels(width: int, height: int, row: int | None = None, column: int | None = None,
                line: Sequence[float] | None = None) -> np.ndarray:
    """(N, 2) int64 pixel coordinates (x, y), top-left origin, of a row, a column, or the
    line x0, y0 -> x1, y1 (both ends inside the image; one pixel per step along its longer
    axis, rounded to the nearest pixel, the ends included). Exactly one of the three."""
    given = [n for n, v in (("row", row), ("column", column), ("line", line)) if v is not None]
    if len(given) != 1:
        raise InputError(f"{' and '.join(given) if given else 'no line'} given; expected "
                         "exactly one of row, column or line", where="argument row")
    if row is not None:
        y = _index("row", row, height)
        return np.stack([np.arange(width), np.full(width, y)], axis=1).astype(np.int64)
    if column is not None:
        x = _index("column", column, width)
        return np.stack([np.full(height, x), np.arange(height)], axis=1).astype(np.int64)
    try:
        ends = np.asarray(line, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError, OverflowError):
        ends = np.zeros(0)
    if ends.size != 4 or not np.isfinite(ends).all():
        raise InputError(f"line = {line!r}; expected four numbers x0, y0, x1, y1",
                         where="argument line")
    x0, y0, x1, y1 = ends
    for name, v, n in (("x0", x0, width), ("y0", y0, height), ("x1", x1, width),
                       ("y1", y1, height)):
        if not 0 <= v <= n - 1:
            raise InputError(f"line end {name} = {v:g} is outside the image (0..{n - 1}); "
                             "expected a line inside the image", where="argument line")
    steps = int(max(abs(x1 - x0), abs(y1 - y0))) + 1
    t = np.linspace(0.0, 1.0, steps) if steps > 1 else np.zeros(1)
    xs = np.floor(x0 + (x1 - x0) * t + 0.5).astype(np.int64)
    ys = np.floor(y0 + (y1 - y0) * t + 0.5).astype(np.int64)
    return np.stack([np.minimum(xs, width - 1), np.minimum(ys, height - 1)], axis=1)


def _index(name: str, value, n: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise InputError(f"{name} = {value!r}; expected a whole number of pixels",
                         where=f"argument {name}")
    if not 0 <= value < n:
        raise InputError(f"{name} {value} is outside the image (0..{n - 1}); expected a "
                         f"{name} inside it", where=f"argument {name}")
    return int(value)


def require_matplotlib() -> None:
    """InputError unless matplotlib, which draws a profile's plot, can be imported."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise InputError("a profile's plot is drawn with matplotlib, which is not installed; "
                         "expected pip install 'phong[plots]' (the numbers need none: "
                         "Profile.save_csv, phong profile --csv)", where="profile plot") from None


class Profile:
    """Pixels along one line of a frame under several shading models.

    pixels : (N, 2) int64 (x, y) of the line's pixels, top-left origin
    values : name -> (N, 3) float32, the pixels' rgb (clamped to [0, 1])
    images : name -> the `phong.Image` each came from
    """

    def __init__(self, pixels: np.ndarray, images: dict[str, Image], srgb: bool = False):
        self.pixels = pixels
        self.images = images
        self.srgb = srgb
        x, y = pixels[:, 0], pixels[:, 1]
        self.values = {name: np.clip(img.rgb[y, x], 0.0, 1.0) for name, img in images.items()}

    def __repr__(self) -> str:
        return f"Profile({len(self.pixels)} pixels, {', '.join(self.values)})"

    def intensity(self, name: str) -> np.ndarray:
        """(N,) float64 luminance of the values of shading `name` along the line."""
        return self.values[name].astype(np.float64) @ LUMINANCE

    def distance(self) -> np.ndarray:
        """(N,) float64 distance in pixels of each pixel from the line's start."""
        d = np.diff(self.pixels.astype(np.float64), axis=0)
        return np.concatenate([[0.0], np.cumsum(np.hypot(d[:, 0], d[:, 1]))])

    def csv(self) -> str:
        """The numbers, one row per pixel: i, x, y, then per shading model its r, g, b and
        intensity (linear values in [0, 1])."""
        head = ["i", "x", "y"]
        for name in self.values:
            head += [f"{name}_r", f"{name}_g", f"{name}_b", f"{name}_intensity"]
        lines = [",".join(head)]
        cols = [np.column_stack([v.astype(np.float64), self.intensity(n)])
                for n, v in self.values.items()]
        for i, (x, y) in enumerate(self.pixels):
            vals = ",".join(f"{c:.6f}" for block in cols for c in block[i])
            lines.append(f"{i},{x},{y},{vals}")
        return "\n".join(lines) + "\n"

    def save_csv(self, path: str | os.PathLike) -> Path:
        """Write `csv()` to `path` (atomically)."""
        from phong.io.atomic import write_atomic
        from phong.scene._checks import file_path

        path = file_path("path", path)
        write_atomic(path, self.csv().encode())
        return path

    def figure(self):
        """A matplotlib Figure: the first shading model's image with the line marked, and
        under it the intensity along the line for every shading model."""
        require_matplotlib()
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        first = list(self.images.values())[0]
        h, w = first.height, first.width
        fig = Figure(figsize=(7.0, 7.0 * (h / w) * 0.9 + 3.0), dpi=100, layout="constrained")
        FigureCanvasAgg(fig)
        top, bottom = fig.subplots(2, 1, height_ratios=[h / w * 2.2, 1.3])
        top.imshow(first.to_uint8(srgb=self.srgb), interpolation="nearest")
        top.plot(self.pixels[:, 0], self.pixels[:, 1], color="#ffd400", linewidth=1.0)
        top.set_title(f"{list(self.images)[0]}: the line of {len(self.pixels)} pixels",
                      fontsize=9)
        top.set_axis_off()
        d = self.distance()
        for name in self.values:
            bottom.plot(d, self.intensity(name), label=name,
                        color=COLOURS.get(name, None), linewidth=1.2,
                        drawstyle="steps-mid" if name in ("flat", "constant") else "default")
        bottom.set_xlabel("pixels along the line")
        bottom.set_ylabel("intensity (luminance, linear)")
        bottom.set_xlim(d[0], max(d[-1], 1.0))
        bottom.grid(True, alpha=0.3)
        bottom.legend(fontsize=8)
        return fig

    def png_bytes(self) -> bytes:
        buf = io.BytesIO()
        self.figure().savefig(buf, format="png")
        return buf.getvalue()

    def save(self, path: str | os.PathLike) -> Path:
        """Write the picture (`figure`) as a PNG at `path` (atomically)."""
        from phong.pictures.sheet import save_png

        return save_png(path, self.png_bytes, "a profile's picture")

    def _repr_png_(self) -> bytes:
        return self.png_bytes()


def profile(scene: Scene, row: int | None = None, column: int | None = None,
            line: Sequence[float] | None = None,
            shading: Sequence[str] | str | None = None, specular: str | None = None,
            width: int | None = None, height: int | None = None, samples: int | None = None,
            interpolation: str | None = None, shadows: bool | None = None,
            srgb: bool | None = None) -> Profile:
    """`scene` rendered under each of `shading` (default flat, gouraud, phong; "trace" for
    the ray tracer), and the pixels along a row, a column or a line (x0, y0, x1, y1) of it:
    exactly one of `row`, `column`, `line`, in pixels, top-left origin."""
    from phong.raster.pipeline import render

    if not isinstance(scene, Scene):
        raise InputError(f"scene is {type(scene).__name__}; expected a phong.Scene",
                         where="argument scene")
    names = choices(shading, (*SHADING_MODELS, "trace"), "shading", DEFAULT_SHADINGS)
    st = scene.settings
    w = st.width if width is None else width
    h = st.height if height is None else height
    from phong.raster.request import check_request

    check_request(w, h, st.samples if samples is None else samples, names[0] if names[0]
                  != "trace" else "phong", specular or st.specular)
    pixels = line_pixels(w, h, row, column, line)
    srgb = st.srgb if srgb is None else srgb
    kw: dict[str, Any] = dict(width=w, height=h, samples=samples, specular=specular,
                              shadows=shadows, srgb=srgb, interpolation=interpolation)
    images = {}
    for name in names:
        if name == "trace":
            images[name] = render(scene, method="trace", **kw)
        else:
            images[name] = render(scene, shading=name, method="raster", **kw)
    return Profile(pixels, images, srgb)
