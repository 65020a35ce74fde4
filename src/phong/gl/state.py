"""The fixed-function state a GL context holds: lights, materials, light model, matrices.

Values and defaults are those of the OpenGL 2.1 specification, tables 6.9-6.11.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from phong.lighting.layout import light_row, material_row

MAX_LIGHTS = 8
MAX_MODELVIEW_STACK_DEPTH = 32
MAX_PROJECTION_STACK_DEPTH = 32
MAX_TEXTURE_STACK_DEPTH = 10
MAX_VIEWPORT_DIMS = 16384  # Mesa's MAX_VIEWPORT_WIDTH and HEIGHT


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
        """The kernel's light row (`phong.lighting.layout.light_row`), eye space."""
        return light_row(self.ambient, self.diffuse, self.specular, self.position,
                         self.spot_direction, self.spot_exponent, self.spot_cutoff,
                         self.attenuation)


@dataclass
class MaterialState:
    """glMaterial parameters of one face (RGBA colours, shininess)."""

    ambient: np.ndarray = field(default_factory=lambda: _v4(0.2, 0.2, 0.2, 1))
    diffuse: np.ndarray = field(default_factory=lambda: _v4(0.8, 0.8, 0.8, 1))
    specular: np.ndarray = field(default_factory=lambda: _v4(0, 0, 0, 1))
    emission: np.ndarray = field(default_factory=lambda: _v4(0, 0, 0, 1))
    shininess: float = 0.0
    _row: np.ndarray | None = field(default=None, repr=False, compare=False)

    def pack(self) -> np.ndarray:
        """The kernel's material row (`phong.lighting.layout.material_row`); its alpha is
        the diffuse alpha, GL's lit alpha. Packed once: the context changes a material by
        installing a changed copy (queued vertices keep the one they saw), never in place."""
        if self._row is None:
            self._row = material_row(self.ambient, self.diffuse, self.specular, self.emission,
                                     self.shininess, self.diffuse[3])
        return self._row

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
