"""Comparison sheets: one scene under several shading models, specular forms, interpolations
and methods, the same camera and lights, in one labelled grid.

    phong.compare(scene, shading=("flat", "gouraud", "phong"), specular=("blinn", "phong"))

Columns are the shading models (then "trace" when the methods include it: rays do not use a
shading model); rows are the combinations of the other choices.
"""

from __future__ import annotations

import itertools
import warnings
from collections.abc import Sequence
from typing import Any

from phong.errors import InputError, PhongWarning
from phong.pictures.names import choices
from phong.pictures.sheet import Sheet, grid
from phong.scene.scene import Scene
from phong.shading.interpolation import INTERPOLATIONS
from phong.shading.models import SHADING_MODELS

SPECULAR_FORMS = ("blinn", "phong")
METHODS = ("raster", "trace")


def compare(scene: Scene, shading: Sequence[str] | str | None = None,
            specular: Sequence[str] | str | None = None,
            method: Sequence[str] | str | None = None,
            interpolation: Sequence[str] | str | None = None,
            width: int | None = None, height: int | None = None, samples: int | None = None,
            shadows: bool | None = None, srgb: bool | None = None,
            title: str | None = None) -> Sheet:
    """A labelled grid of `scene` rendered once per combination: columns the shading models
    (default all four: constant, flat, gouraud, phong), then "trace" if `method` includes it;
    rows the combinations of `specular` forms and `interpolation`s (each default: the
    scene's). Cells are clamped to [0, 1] (sRGB-encoded with `srgb`), as the PNG of a render."""
    from phong.raster.pipeline import render

    if not isinstance(scene, Scene):
        raise InputError(f"scene is {type(scene).__name__}; expected a phong.Scene",
                         where="argument scene")
    st = scene.settings
    shadings = choices(shading, tuple(SHADING_MODELS), "shading", tuple(SHADING_MODELS))
    forms = choices(specular, SPECULAR_FORMS, "specular", (st.specular,))
    methods = choices(method, METHODS, "method", ("raster",))
    interps = choices(interpolation, INTERPOLATIONS, "interpolation", (st.interpolation,))
    columns = [s for s in shadings] if "raster" in methods else []
    if "trace" in methods:
        columns.append("trace")
    rows = list(itertools.product(forms, interps))
    if title is not None and not isinstance(title, str):
        raise InputError(f"title = {title!r}; expected a string", where="argument title")
    from phong.raster.request import require_memory

    w = st.width if width is None else width
    h = st.height if height is None else height
    if isinstance(w, int) and isinstance(h, int):  # (render checks them)
        require_memory(len(rows) * len(columns) * w * h * 16,
                       f"a sheet of {len(rows) * len(columns)} {w}x{h} renders")
    srgb = st.srgb if srgb is None else srgb
    kw: dict[str, Any] = dict(width=width, height=height, samples=samples, shadows=shadows,
                              srgb=srgb)
    cells = []
    seen: set = set()
    for form, interp in rows:
        row = []
        for col in columns:
            key = (col, form, interp)
            with warnings.catch_warnings():
                if key[:2] in seen:  # a scene's warning once per column, not once per cell
                    warnings.simplefilter("ignore", PhongWarning)
                if col == "trace":
                    with warnings.catch_warnings():  # rays do not interpolate in the window
                        warnings.filterwarnings("ignore", "interpolation", PhongWarning)
                        img = render(scene, specular=form, method="trace",
                                     interpolation=interp, **kw)
                else:
                    img = render(scene, shading=col, specular=form, method="raster",
                                 interpolation=interp, **kw)
            seen.add(key[:2])
            row.append(img)
        cells.append(row)
    names = []
    for form, interp in rows:
        parts = []
        if len(forms) > 1 or specular is not None:
            parts.append({"blinn": "Blinn (N·H)^n", "phong": "Phong (R·V)^n"}[form])
        if len(interps) > 1 or interpolation is not None:
            parts.append(f"{interp} interpolation")
        names.append(", ".join(parts))
    if not any(names):
        names = []
    return grid(cells, rows=names, columns=columns, title=title, srgb=srgb)
