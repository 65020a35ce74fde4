"""The packed rows the lighting kernels read, each layout written by one function here.

Kernels read the rows by the column names below (numba freezes module constants at compile
time, so a name costs nothing); `light_row`, `material_row` and `model_row` are the only
writers. `phong.render`, `phong.gl` and the ray tracer all pack through them.

light row (LIGHT_SIZE float32), view (eye) space:
    LIGHT_AMBIENT, LIGHT_DIFFUSE, LIGHT_SPECULAR : 3 each, a_cli, d_cli, s_cli
    LIGHT_POSITION : 3, P_pli divided by w, or for w = 0 the unit direction towards the light
    LIGHT_POSITIONAL : 1.0 for a positional light (w != 0), 0.0 for a directional one
    LIGHT_SPOT_DIRECTION : 3, s_dli, unit
    LIGHT_SPOT_EXPONENT : s_rli;  LIGHT_SPOT_COS_CUTOFF : cos(c_rli)
    LIGHT_IS_SPOT : 1.0 where the cone applies (c_rli != 180)
    LIGHT_ATTENUATION : 3, k0, k1, k2 ((1, 0, 0) for directional lights)
material row (MAT_SIZE float32):
    MAT_AMBIENT, MAT_DIFFUSE, MAT_SPECULAR, MAT_EMISSION : 3 each, a_cm, d_cm, s_cm, e_cm
    MAT_SHININESS : s_rm;  MAT_ALPHA : the diffuse alpha, GL's lit alpha
light-model row (MODEL_SIZE float32):
    MODEL_AMBIENT : 3, a_cs;  MODEL_LOCAL_VIEWER : 1.0 for a local viewer
    MODEL_SEPARATE_SPECULAR : 1.0 to return the specular sum apart (GL_SEPARATE_SPECULAR_COLOR)
    MODEL_SPECULAR_FORM : 0.0 Blinn-Phong (n·h)^s, GL's; 1.0 Phong (r·v)^s, the lecture's
    MODEL_EMISSION : the weight of e_cm, 1.0 (0.0 leaves emission out: `phong.terms`, which
        takes every other term apart by zeroing its colours in these rows)

Notes
-----
Names and defaults follow the OpenGL 2.1 specification, section 2.14.1 and tables 6.9-6.11.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from phong.scene.lights import Light, LightModel
    from phong.scene.materials import Material

LIGHT_AMBIENT = 0
LIGHT_DIFFUSE = 3
LIGHT_SPECULAR = 6
LIGHT_POSITION = 9
LIGHT_POSITIONAL = 12
LIGHT_SPOT_DIRECTION = 13
LIGHT_SPOT_EXPONENT = 16
LIGHT_SPOT_COS_CUTOFF = 17
LIGHT_IS_SPOT = 18
LIGHT_ATTENUATION = 19
LIGHT_SIZE = 22

MAT_AMBIENT = 0
MAT_DIFFUSE = 3
MAT_SPECULAR = 6
MAT_EMISSION = 9
MAT_SHININESS = 12
MAT_ALPHA = 13
MAT_SIZE = 14

MODEL_AMBIENT = 0
MODEL_LOCAL_VIEWER = 3
MODEL_SEPARATE_SPECULAR = 4
MODEL_SPECULAR_FORM = 5
MODEL_EMISSION = 6
MODEL_SIZE = 7

SPECULAR_FORMS = {"blinn": 0.0, "phong": 1.0}

Vector = Sequence[float] | np.ndarray


def light_row(ambient: Vector, diffuse: Vector, specular: Vector, position: Vector,
              spot_direction: Vector, spot_exponent: float, spot_cutoff: float,
              attenuation: Vector) -> np.ndarray:
    """One light row (LIGHT_SIZE,) float64, from eye-space values.

    position : (x, y, z, w) in eye space; w = 0 is a direction towards the light
    spot_direction : eye space; spot_cutoff : degrees, 180 for no cone (the cone applies to
        directional lights too, as in Mesa)
    """
    row = np.zeros(LIGHT_SIZE, dtype=np.float64)
    row[LIGHT_AMBIENT:LIGHT_AMBIENT + 3] = np.asarray(ambient, dtype=np.float64)[:3]
    row[LIGHT_DIFFUSE:LIGHT_DIFFUSE + 3] = np.asarray(diffuse, dtype=np.float64)[:3]
    row[LIGHT_SPECULAR:LIGHT_SPECULAR + 3] = np.asarray(specular, dtype=np.float64)[:3]
    p = np.asarray(position, dtype=np.float64)
    if p[3] != 0.0:
        row[LIGHT_POSITION:LIGHT_POSITION + 3] = p[:3] / p[3]
        row[LIGHT_POSITIONAL] = 1.0
        row[LIGHT_ATTENUATION:LIGHT_ATTENUATION + 3] = attenuation
    else:  # directional: a unit direction, no attenuation
        n = np.linalg.norm(p[:3])
        row[LIGHT_POSITION:LIGHT_POSITION + 3] = p[:3] / n if n > 0 else p[:3]
        row[LIGHT_ATTENUATION:LIGHT_ATTENUATION + 3] = (1.0, 0.0, 0.0)
    d = np.asarray(spot_direction, dtype=np.float64)[:3]
    n = np.linalg.norm(d)
    row[LIGHT_SPOT_DIRECTION:LIGHT_SPOT_DIRECTION + 3] = d / n if n > 0 else d
    row[LIGHT_SPOT_EXPONENT] = spot_exponent
    is_spot = spot_cutoff != 180.0
    row[LIGHT_SPOT_COS_CUTOFF] = math.cos(math.radians(spot_cutoff)) if is_spot else -1.0
    row[LIGHT_IS_SPOT] = 1.0 if is_spot else 0.0
    return row


def stack_lights(rows: list[np.ndarray]) -> np.ndarray:
    """(L, LIGHT_SIZE) float32, C-contiguous, from light rows ((0, LIGHT_SIZE) for none)."""
    if not rows:
        return np.zeros((0, LIGHT_SIZE), dtype=np.float32)
    return np.ascontiguousarray(np.array(rows, dtype=np.float32))


def pack_lights(lights: list[Light], view_from_world: np.ndarray) -> np.ndarray:
    """A scene's lights as (L, LIGHT_SIZE) float32 rows in view space: world-space lights
    moved by `view_from_world`, view-space ones (``space="view"``, headlights) as given."""
    rows = []
    for light in lights:
        spot = light.type == "spot"
        m = view_from_world if light.space == "world" else np.eye(4)
        rows.append(light_row(
            light.ambient, light.diffuse, light.specular,
            m @ light.position4(),
            m[:3, :3] @ np.asarray(light.spot_direction, dtype=np.float64),
            light.spot_exponent, light.spot_cutoff if spot else 180.0, light.attenuation))
    return stack_lights(rows)


def material_row(ambient: Vector, diffuse: Vector, specular: Vector, emission: Vector,
                 shininess: float, alpha: float = 1.0) -> np.ndarray:
    """One material row (MAT_SIZE,) float32."""
    row = np.empty(MAT_SIZE, dtype=np.float32)
    row[MAT_AMBIENT:MAT_AMBIENT + 3] = np.asarray(ambient)[:3]
    row[MAT_DIFFUSE:MAT_DIFFUSE + 3] = np.asarray(diffuse)[:3]
    row[MAT_SPECULAR:MAT_SPECULAR + 3] = np.asarray(specular)[:3]
    row[MAT_EMISSION:MAT_EMISSION + 3] = np.asarray(emission)[:3]
    row[MAT_SHININESS] = shininess
    row[MAT_ALPHA] = alpha
    return row


def pack_materials(materials: list[Material]) -> np.ndarray:
    """(M, MAT_SIZE) float32 rows of scene materials (one default-GL row for none)."""
    from phong.scene.materials import DEFAULT_MATERIAL

    return np.ascontiguousarray(np.array([
        material_row(m.ambient, m.diffuse, m.specular, m.emission, m.shininess)
        for m in (materials or [DEFAULT_MATERIAL])], dtype=np.float32))


def model_row(ambient: Vector, local_viewer: bool, separate_specular: bool,
              specular: str = "blinn") -> np.ndarray:
    """The light-model row (MODEL_SIZE,) float32; specular : 'blinn' | 'phong'."""
    row = np.zeros(MODEL_SIZE, dtype=np.float32)
    row[MODEL_AMBIENT:MODEL_AMBIENT + 3] = np.asarray(ambient)[:3]
    row[MODEL_LOCAL_VIEWER] = float(local_viewer)
    row[MODEL_SEPARATE_SPECULAR] = float(separate_specular)
    row[MODEL_SPECULAR_FORM] = SPECULAR_FORMS[specular]
    row[MODEL_EMISSION] = 1.0
    return row


def pack_model(model: LightModel, specular: str) -> np.ndarray:
    """A scene's light model as the (MODEL_SIZE,) float32 row."""
    return model_row(model.ambient, model.local_viewer, model.separate_specular, specular)
