"""Area lights for the ray tracer: a scene's lights as the area rows `area_point` reads
(`phong._kernels.area_lights`, where the row layout is documented) and the shadow rays each
light takes per hit. The rasterizer and `phong.gl` read no area: they light an area light
as a point light at its position."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from phong._kernels.area_lights import (
    AREA_KIND,
    AREA_NONE,
    AREA_RADIUS,
    AREA_RECTANGLE,
    AREA_SAMPLES,
    AREA_SIZE,
    AREA_SPHERE,
    AREA_U,
    AREA_V,
)

if TYPE_CHECKING:
    from phong.scene.lights import Light

AREA_KINDS = {"": AREA_NONE, "rectangle": AREA_RECTANGLE, "sphere": AREA_SPHERE}


def pack_area(lights: list[Light], view_from_world: np.ndarray) -> np.ndarray:
    """The lights' areas as (L, AREA_SIZE) float32 rows in view space, one per light in the
    order of `lights` (and of `phong.lighting.layout.pack_lights`' rows).

    view_from_world : (4, 4), rigid (a camera's look-at): a world-space light's edge vectors
        are turned by its 3x3, as positions are moved by the whole matrix; a view-space
        light's (``space="view"``) are taken as given; a radius is a length, unchanged
    A point light, or a directional one, is AREA_NONE with AREA_SAMPLES 1 (one shadow ray,
    to the position).
    """
    rows = np.zeros((len(lights), AREA_SIZE), dtype=np.float32)
    m = np.asarray(view_from_world, dtype=np.float64)[:3, :3]
    for row, light in zip(rows, lights, strict=True):
        kind = AREA_KINDS[light.area] if light.type != "directional" else AREA_NONE
        row[AREA_KIND] = kind
        row[AREA_SAMPLES] = light.area_samples if kind != AREA_NONE else 1
        r = m if light.space == "world" else np.eye(3)
        if kind == AREA_RECTANGLE:
            row[AREA_U:AREA_U + 3] = r @ np.asarray(light.area_u, dtype=np.float64)
            row[AREA_V:AREA_V + 3] = r @ np.asarray(light.area_v, dtype=np.float64)
        elif kind == AREA_SPHERE:
            row[AREA_RADIUS] = light.area_radius
    return rows


def shadow_samples(lights: list[Light]) -> np.ndarray:
    """(L,) int64: the shadow rays per hit of each light, its area_samples for an area
    light, 1 for a point, spot or directional one (the column AREA_SAMPLES of `pack_area`)."""
    return np.array([light.area_samples if light.area and light.type != "directional" else 1
                     for light in lights], dtype=np.int64)
