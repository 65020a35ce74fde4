"""The terms of the illumination equation, one at a time: what a render of one term keeps.

    I = e_cm + a_cm·a_cs + Σ_i att_i·spot_i·[a_cm·a_cli + S_i·(diffuse_i + specular_i)]
          emission   global ambient   ambient_i           diffuse_i   specular_i
        + kr·C_r·I_reflected + kt·C_t·I_transmitted      (environment map or traced rays)
        + the background, where camera rays see no surface (blended by coverage)

Every term is linear in colours that only it reads: the emission weight and a_cs of the
light-model row, a_cli, d_cli, s_cli of the light rows (`phong.lighting.layout`), the
reflective colours, the background. A `Term` zeroes all the others in copies of the packed
rows, so the one lighting kernel renders that term alone; with no clamping (`phong.render`'s
default) the render is affine in the terms' colours. Modulate texturing (a map_Kd texel
replaces d_cm, GL's modulate multiplies the lit colour) and shadows (S_i) keep it linear;
the decal and replace texture environments add the texel itself (c·(1 - a) + t·a, t), which
no term holds: the "texture" term, a render with every term's colours zeroed (0 without
such textures). `phong.terms` subtracts it from the other terms' renders, so that the term
images add up to the render, to float32 rounding. The per-vertex clamp of GL mode would
not be affine, and is off here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from phong.errors import InputError
from phong.lighting.layout import (
    LIGHT_AMBIENT,
    LIGHT_DIFFUSE,
    LIGHT_SPECULAR,
    MODEL_AMBIENT,
    MODEL_EMISSION,
)

# the terms, in the order the equation writes them; "reflected" and "transmitted" are the
# global terms (the rasterizer draws "reflected" from an environment map, the tracer both)
TERMS = ("emission", "global_ambient", "ambient", "diffuse", "specular", "reflected",
         "transmitted", "background", "texture")
LIGHT_TERMS = ("ambient", "diffuse", "specular")  # per light i


@dataclass(frozen=True)
class Term:
    """One term of the equation (a name of TERMS); light: for ambient, diffuse and specular,
    the index of the one light kept (None: the sum over all lights)."""

    name: str
    light: int | None = None

    def __post_init__(self) -> None:
        if self.name not in TERMS:
            raise InputError(f"unknown term {self.name!r}; expected one of {', '.join(TERMS)}",
                             where="argument terms")
        if self.light is not None and self.name not in LIGHT_TERMS:
            raise InputError(f"term {self.name!r} belongs to no light; expected a light index "
                             f"only with {', '.join(LIGHT_TERMS)}", where="argument terms")
        if self.light is not None and (isinstance(self.light, bool) or not isinstance(
                self.light, int | np.integer) or self.light < 0):
            raise InputError(f"light index {self.light!r}; expected a whole number >= 0",
                             where="argument terms")

    @property
    def label(self) -> str:
        """The name as a picture labels it: "diffuse", "diffuse (light 1)"."""
        text = self.name.replace("_", " ")
        return text if self.light is None else f"{text} (light {self.light})"

    def model(self, row: np.ndarray) -> np.ndarray:
        """A copy of the light-model row keeping only this term's colours."""
        out = np.array(row, dtype=np.float32, copy=True)
        out[MODEL_EMISSION] = 1.0 if self.name == "emission" else 0.0
        if self.name != "global_ambient":
            out[MODEL_AMBIENT:MODEL_AMBIENT + 3] = 0.0
        return out

    def lights(self, rows: np.ndarray) -> np.ndarray:
        """A copy of the (L, LIGHT_SIZE) light rows keeping only this term's colours."""
        out = np.array(rows, dtype=np.float32, copy=True)
        for name, col in zip(LIGHT_TERMS, (LIGHT_AMBIENT, LIGHT_DIFFUSE, LIGHT_SPECULAR),
                             strict=True):
            if name != self.name:
                out[:, col:col + 3] = 0.0
            elif self.light is not None:
                keep = out[self.light, col:col + 3].copy()
                out[:, col:col + 3] = 0.0
                out[self.light, col:col + 3] = keep
        return np.ascontiguousarray(out)

    @property
    def reflected(self) -> bool:
        return self.name == "reflected"

    @property
    def transmitted(self) -> bool:
        return self.name == "transmitted"

    @property
    def background(self) -> bool:
        return self.name == "background"


def check_term(term, n_lights: int) -> Term:
    """`term` as a Term: a Term, a name, or (name, light index); the light must exist."""
    if isinstance(term, str):
        term = Term(term)
    elif isinstance(term, tuple) and len(term) == 2 and isinstance(term[0], str):
        term = Term(term[0], _light_index(term[1]))
    elif not isinstance(term, Term):
        raise InputError(f"term = {term!r}; expected a name from {', '.join(TERMS)} or a "
                         "(name, light index) pair", where="argument terms")
    if term.light is not None and not 0 <= term.light < n_lights:
        raise InputError(f"term {term.name!r} of light {term.light}: the scene has {n_lights} "
                         f"light(s); expected an index in 0..{n_lights - 1}"
                         if n_lights else f"term {term.name!r} of light {term.light}: the "
                         "scene has no lights", where="argument terms")
    return term


def _light_index(value) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise InputError(f"light index {value!r}; expected a whole number",
                         where="argument terms")
    return int(value)
