"""The scene: camera, lights, light model, objects (mesh + materials + transform)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from phong.scene.camera import Camera
from phong.scene.lights import Light, LightModel
from phong.scene.materials import DEFAULT_MATERIAL, Material
from phong.scene.mesh import Mesh


def transform_matrix(translate=(0.0, 0.0, 0.0), rotate=(0.0, 0.0, 0.0), scale=1.0) -> np.ndarray:
    """world_from_object = T · Rz · Ry · Rx · S (rotations in degrees about x, then y, then z)."""
    s = np.broadcast_to(np.asarray(scale, dtype=np.float64), (3,))
    ax, ay, az = (math.radians(a) for a in rotate)
    cx, sx, cy, sy, cz, sz = (math.cos(ax), math.sin(ax), math.cos(ay), math.sin(ay),
                              math.cos(az), math.sin(az))
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    m = np.eye(4)
    m[:3, :3] = rz @ ry @ rx @ np.diag(s)
    m[:3, 3] = translate
    return m


@dataclass(frozen=True)
class Object:
    """A mesh placed in the world with a front and a back material.

    transform : (4, 4) world_from_object; back_material defaults to the front one
    crease_angle : degrees, for computed vertex normals
    """

    mesh: Mesh
    material: Material = DEFAULT_MATERIAL
    back_material: Material | None = None
    transform: np.ndarray = field(default_factory=lambda: np.eye(4))
    crease_angle: float = 30.0
    name: str = "object"


@dataclass(frozen=True)
class RenderSettings:
    """Defaults a scene file's [render] table gives; arguments of `render` override them."""

    width: int = 800
    height: int = 600
    shading: str = "gouraud"
    specular: str = "blinn"
    background: tuple[float, float, float] = (0.0, 0.0, 0.0)
    samples: int = 1
    cull: bool = False
    method: str = "raster"


@dataclass(frozen=True)
class Scene:
    """Everything `phong.render` needs."""

    camera: Camera = field(default_factory=Camera)
    lights: list[Light] = field(default_factory=list)
    objects: list[Object] = field(default_factory=list)
    light_model: LightModel = field(default_factory=LightModel)
    settings: RenderSettings = field(default_factory=RenderSettings)
    source: str | None = None

    def triangle_count(self) -> int:
        return sum(int(o.mesh.faces.shape[0]) for o in self.objects)

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """World-space axis-aligned bounds (lo, hi) of all objects."""
        lo = np.full(3, np.inf)
        hi = np.full(3, -np.inf)
        for o in self.objects:
            p = o.mesh.positions.astype(np.float64) @ o.transform[:3, :3].T + o.transform[:3, 3]
            if p.size:
                lo = np.minimum(lo, p.min(axis=0))
                hi = np.maximum(hi, p.max(axis=0))
        return lo, hi
