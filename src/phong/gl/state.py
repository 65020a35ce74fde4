"""The fixed-function state a GL context holds: lights, materials, light model, matrices.

Values and defaults are those of the OpenGL 2.1 specification, tables 6.9-6.11.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from phong._kernels.lighting import LIGHT_SIZE
from phong.scene.materials import MAT_SIZE

MAX_LIGHTS = 8
MAX_MODELVIEW_STACK_DEPTH = 32
MAX_PROJECTION_STACK_DEPTH = 32
MAX_TEXTURE_STACK_DEPTH = 10


def _v4(*x: float) -> np.ndarray:
    return np.array(x, dtype=np.float64)


@dataclass
class LightState:
    """glLight parameters; position and spot direction are stored in eye coordinates."""

    ambient: np.ndarray = field(default_factory=lambda: _v4(0, 0, 0, 1))
    diffuse: np.ndarray = field(default_factory=lambda: _v4(0, 0, 0, 1))
    specular: np.ndarray = field(default_factory=lambda: _v4(0, 0, 0, 1))
    position: np.ndarray = field(default_factory=lambda: _v4(0, 0, 1, 0))
    spot_direction: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, -1.0]))
    spot_exponent: float = 0.0
    spot_cutoff: float = 180.0
    attenuation: np.ndarray = field(default_factory=lambda: np.array([1.0, 0.0, 0.0]))
    enabled: bool = False

    @classmethod
    def default(cls, index: int) -> LightState:
        light = cls()
        if index == 0:  # GL: only light 0 is white
            light.diffuse = _v4(1, 1, 1, 1)
            light.specular = _v4(1, 1, 1, 1)
        return light

    def pack(self) -> np.ndarray:
        """The kernel's light row (see `phong._kernels.lighting`)."""
        row = np.zeros(LIGHT_SIZE, dtype=np.float64)
        row[0:3], row[3:6], row[6:9] = self.ambient[:3], self.diffuse[:3], self.specular[:3]
        p = self.position
        if p[3] != 0.0:
            row[9:12], row[12] = p[:3] / p[3], 1.0
            row[19:22] = self.attenuation
        else:  # directional: no attenuation
            n = np.linalg.norm(p[:3])
            row[9:12] = p[:3] / n if n > 0 else p[:3]
            row[19:22] = (1.0, 0.0, 0.0)
        is_spot = self.spot_cutoff != 180.0  # the cone applies to directional lights too
        d = self.spot_direction
        n = np.linalg.norm(d)
        row[13:16] = d / n if n > 0 else d
        row[16] = self.spot_exponent
        row[17] = math.cos(math.radians(self.spot_cutoff)) if is_spot else -1.0
        row[18] = 1.0 if is_spot else 0.0
        return row


@dataclass
class MaterialState:
    """glMaterial parameters of one face (RGBA colours, shininess)."""

    ambient: np.ndarray = field(default_factory=lambda: _v4(0.2, 0.2, 0.2, 1))
    diffuse: np.ndarray = field(default_factory=lambda: _v4(0.8, 0.8, 0.8, 1))
    specular: np.ndarray = field(default_factory=lambda: _v4(0, 0, 0, 1))
    emission: np.ndarray = field(default_factory=lambda: _v4(0, 0, 0, 1))
    shininess: float = 0.0

    def pack(self) -> np.ndarray:
        """The kernel's material row (see `phong.scene.materials.pack_materials`)."""
        row = np.empty(MAT_SIZE, dtype=np.float32)
        row[0:3], row[3:6] = self.ambient[:3], self.diffuse[:3]
        row[6:9], row[9:12] = self.specular[:3], self.emission[:3]
        row[12] = self.shininess
        return row

    def copy(self) -> MaterialState:
        return MaterialState(self.ambient.copy(), self.diffuse.copy(), self.specular.copy(),
                             self.emission.copy(), self.shininess)


@dataclass
class LightModelState:
    ambient: np.ndarray = field(default_factory=lambda: _v4(0.2, 0.2, 0.2, 1))
    local_viewer: bool = False
    two_side: bool = False
    separate_specular: bool = False


@dataclass
class ClientArray:
    """A glXxxPointer binding: the data as an (n, size) array once resolved."""

    size: int = 4
    type: int = 0x1406
    stride: int = 0
    data: object = None
    enabled: bool = False
