"""The terms of the illumination equation as images, beside their sum and the render.

    t = phong.terms(scene, shading="phong")
    t["diffuse"].rgb            # one term, (H, W, 3) float32 linear, unclamped
    t.sum()                     # equals t.render.rgb to float32 rounding
    t.sheet().save("terms.png")

Each term is rendered alone by the one lighting kernel, the others' colours zeroed
(`phong.lighting.terms`); the render is unclamped, so the terms add up to it.
"""

from __future__ import annotations

import dataclasses
import warnings
from collections.abc import Iterator, Mapping, Sequence
from typing import Any

import numpy as np

from phong.image import Image
from phong.lighting.terms import LIGHT_TERMS, Term
from phong.pictures.sheet import Sheet, grid
from phong.scene.scene import Scene


class Terms(Mapping):
    """The term images of one frame by label ("emission", "global ambient", "ambient",
    "diffuse", "specular", "reflected", "transmitted", "background", "texture"; with
    per_light, "diffuse (light 0)", ...), in the equation's order, and `render`, the frame
    itself."""

    def __init__(self, images: dict[str, Image], terms: dict[str, Term], render: Image):
        self._images = images
        self.terms = terms
        self.render = render

    def __getitem__(self, label: str) -> Image:
        return self._images[label]

    def __iter__(self) -> Iterator[str]:
        return iter(self._images)

    def __len__(self) -> int:
        return len(self._images)

    def __repr__(self) -> str:
        return f"Terms({', '.join(self._images)}; {self.render.width}x{self.render.height})"

    def sum(self) -> np.ndarray:
        """(H, W, 3) float32: the terms added up (the render's rgb, unclamped)."""
        total = np.zeros_like(self.render.rgb)
        for img in self._images.values():
            total += img.rgb
        return total

    def sheet(self, srgb: bool = False, columns: int = 4) -> Sheet:
        """The terms, their sum and the render, labelled, `columns` to a row (each term as
        its image shows it: clamped to [0, 1], so a bright term saturates as it would)."""
        from phong.errors import InputError

        if isinstance(columns, bool) or not isinstance(columns, int) or columns < 1:
            raise InputError(f"columns = {columns!r}; expected a whole number >= 1",
                             where="argument columns")
        cells = [*self._images.values(), self.sum(), self.render]
        labels = [name if img.rgb.any() else f"{name}: 0"  # a term this scene lacks
                  for name, img in self._images.items()] + ["sum of the terms", "render"]
        rows = [cells[i:i + columns] for i in range(0, len(cells), columns)]
        names = [labels[i:i + columns] for i in range(0, len(labels), columns)]
        blocks = [[grid([[c]], columns=[n], srgb=srgb).image for c, n in zip(r, ns, strict=True)]
                  for r, ns in zip(rows, names, strict=True)]
        return grid(blocks)

    def _repr_png_(self) -> bytes:
        return self.sheet().png_bytes()


def frame_terms(scene: Scene, method: str, per_light: bool) -> list[Term]:
    """The terms a frame of `scene` has under `method`: the local ones always, "reflected"
    where something reflects (an environment map for the rasterizer), "transmitted" where
    something transmits (traced), "background" always (it is what camera rays that hit
    nothing see)."""
    out = [Term("emission"), Term("global_ambient")]
    for name in LIGHT_TERMS:
        if per_light:
            out += [Term(name, i) for i in range(len(scene.lights))]
        else:
            out.append(Term(name))
    out += global_terms(scene, method)
    return out


def global_terms(scene: Scene, method: str) -> list[Term]:
    """The terms beyond the local ones that a frame of `scene` has: "reflected" where
    something reflects (an environment map for the rasterizer; traced, a transmissive
    material reflects too: Fresnel's share, total internal reflection), "transmitted"
    (traced), "background" always, and "texture" where a decal or replace texture puts its
    texels in place of the lit colour."""
    materials = [m for o in scene.objects for m in (o.material, o.back_material) if m]
    out = []
    reflects = any(any(m.reflective) for m in materials)
    transmits = any(any(m.transmissive) for m in materials)
    if (reflects and scene.environment is not None) or (method == "trace"
                                                        and (reflects or transmits)):
        out.append(Term("reflected"))
    if method == "trace" and transmits:
        out.append(Term("transmitted"))
    out.append(Term("background"))
    if any(m.texture is not None and m.texture_env in ("decal", "replace") for m in materials):
        out.append(Term("texture"))
    return out


def terms(scene: Scene, width: int | None = None, height: int | None = None,
          shading: str | None = None, specular: str | None = None, samples: int | None = None,
          method: str | None = None, shadows: bool | None = None, srgb: bool | None = None,
          interpolation: str | None = None, per_light: bool = False,
          only: Sequence[str] | str | None = None) -> Terms:
    """The terms of `scene`'s frame (`phong.render`'s arguments, unclamped), each alone:
    emission e_cm, global ambient a_cm·a_cs, the lights' ambient Σ att·spot·a_cm·a_cli,
    diffuse and specular (per light with `per_light`), "reflected" (kr·C_r times the
    environment, or the traced reflected rays' light) and "transmitted" (traced), and the
    background. Under `method="trace"` the local terms are the camera rays' first hits';
    their reflected and transmitted rays carry everything further. `only`: the names of
    `phong.lighting.terms.TERMS` to render (default: every term the frame has; then the
    sum is the render's only when nothing is left out)."""
    from phong.errors import InputError, PhongWarning
    from phong.raster.pipeline import render, render_term

    if not isinstance(per_light, bool):
        raise InputError(f"per_light = {per_light!r}; expected True or False",
                         where="argument per_light")
    kw: dict[str, Any] = dict(width=width, height=height, shading=shading, specular=specular,
                              samples=samples, shadows=shadows, srgb=srgb, method=method,
                              interpolation=interpolation)
    full = render(scene, **kw)  # checks every argument first, and is the sum's reference
    every = frame_terms(scene, method or scene.settings.method, per_light)
    from phong.raster.request import require_memory

    require_memory((len(every) + 2) * full.rgb.nbytes, f"{len(every)} term images")
    chosen = every
    if only is not None:
        from phong.lighting.terms import TERMS
        from phong.pictures.names import choices

        names = choices(only, TERMS, "term", TERMS)
        chosen = [t for t in every if t.name in names]
        if not chosen:
            have = ", ".join(dict.fromkeys(t.name for t in every))
            raise InputError(f"none of the terms {', '.join(names)} is in this frame; "
                             f"expected some of {have}", where="argument only")
    with warnings.catch_warnings():  # the full render said it once
        warnings.simplefilter("ignore", PhongWarning)
        images = {t.label: render_term(scene, t, **kw) for t in chosen}
        if any(t.name == "texture" for t in every):  # every render holds the texels once
            z = (images["texture"] if "texture" in images
                 else render_term(scene, Term("texture"), **kw)).rgb
            for t in chosen:
                if t.name != "texture":
                    images[t.label] = dataclasses.replace(images[t.label],
                                                          rgb=images[t.label].rgb - z)
    return Terms(images, {t.label: t for t in chosen}, full)
