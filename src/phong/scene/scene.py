"""The scene: camera, lights, light model, objects (mesh + materials + transform)."""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from phong.errors import InputError
from phong.scene._checks import FLOAT32_MAX, vector3
from phong.scene._frozen import Replaceable
from phong.scene.camera import Camera
from phong.scene.lights import Light, LightModel
from phong.scene.materials import DEFAULT_MATERIAL, Material
from phong.scene.mesh import Mesh
from phong.scene.shadowing import ShadowSettings
from phong.scene.tracing import TraceSettings
from phong.texture.environment import Environment


def _show(value, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[:limit] + "..."


def _check_type(key: str, value, kind: type, expected: str) -> None:
    if not isinstance(value, kind):
        raise InputError(f"{key} is {type(value).__name__} {_show(value)}; expected {expected}",
                         where=f"argument {key}")


def transform_matrix(translate: Sequence[float] = (0.0, 0.0, 0.0),
                     rotate: Sequence[float] = (0.0, 0.0, 0.0),
                     scale: float | Sequence[float] = 1.0) -> np.ndarray:
    """world_from_object = T · Rz · Ry · Rx · S (rotations in degrees about x, then y, then z).

    Each argument is checked as the scene files' keys are: 3 finite numbers (scale: one, or
    3), else InputError."""
    translate = vector3("translate", translate)
    rotate = vector3("rotate", rotate)
    s = np.asarray(vector3("scale", scale), dtype=np.float64)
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


# glColorMaterial's modes, as `Object.color_material` names them
COLOR_MATERIAL_CHOICES = ("ambient_and_diffuse", "diffuse", "ambient", "specular", "emission",
                          "none")


@dataclass(frozen=True)
class Object(Replaceable):
    """A mesh placed in the world with a front and a back material.

    material : the front material; None takes the default (GL's: ambient 0.2, diffuse 0.8)
    transform : (4, 4) world_from_object; back_material defaults to the front one
    crease_angle : degrees: vertex normals are recomputed from the faces, averaged only over
        faces within this angle of each other (0: faceted; 180: all smooth), even where the
        mesh has its own (a primitive's); None (the default): the mesh's own normals, or 30
    color_material : which material colours the mesh's vertex colours replace, as GL's
        glColorMaterial(GL_FRONT_AND_BACK, mode) with GL_COLOR_MATERIAL enabled:
        "ambient_and_diffuse" (the default, GL's), "diffuse", "ambient", "specular",
        "emission", or "none" (the colours are not drawn); for front and back material
        alike. It matters only for a mesh with `colors`.
    """

    mesh: Mesh
    material: Material = DEFAULT_MATERIAL  # None is taken as the default too
    back_material: Material | None = None
    transform: np.ndarray = field(default_factory=lambda: np.eye(4))
    crease_angle: float | None = None
    name: str = "object"
    color_material: str = "ambient_and_diffuse"

    def __post_init__(self) -> None:
        _check_type("Object.mesh", self.mesh, Mesh, "a phong.Mesh")
        if not isinstance(self.color_material, str) or \
                self.color_material not in COLOR_MATERIAL_CHOICES:
            raise InputError(f"color_material = {_show(self.color_material)}; expected one of "
                             f"{', '.join(COLOR_MATERIAL_CHOICES)}", where="key color_material")
        if self.material is None:  # a mesh file's part without a material (PLY, STL)
            object.__setattr__(self, "material", DEFAULT_MATERIAL)
        _check_type("Object.material", self.material, Material, "a phong.Material or None")
        if self.back_material is not None:
            _check_type("Object.back_material", self.back_material, Material,
                        "a phong.Material or None")
        m = np.asarray(self.transform)
        if m.shape != (4, 4) or m.dtype.kind not in "iuf" or not np.isfinite(m).all() or \
                float(np.abs(m).max()) > FLOAT32_MAX:
            raise InputError(f"transform {_show(self.transform)}; expected a (4, 4) matrix of "
                             "finite numbers, |x| <= 3.4e38 (world_from_object)",
                             where="argument Object.transform")
        object.__setattr__(self, "transform", m.astype(np.float64))
        c = self.crease_angle
        if c is not None:
            if isinstance(c, bool) or not isinstance(c, numbers.Real) or not 0.0 <= c <= 180.0:
                raise InputError(f"crease_angle = {c!r}; expected degrees in [0, 180] or None",
                                 where="argument Object.crease_angle")
            object.__setattr__(self, "crease_angle", float(c))

    def bounds(self) -> tuple[np.ndarray, np.ndarray] | None:
        """World-space axis-aligned bounds (lo, hi) of the transformed positions, float64;
        None for a mesh without vertices."""
        t = self.transform
        p = self.mesh.positions.astype(np.float64) @ t[:3, :3].T + t[:3, 3]
        return (p.min(axis=0), p.max(axis=0)) if p.size else None

    def __repr__(self) -> str:
        """One line: name, mesh, material names, whether it is moved."""
        back = f", back {self.back_material.name!r}" if self.back_material else ""
        moved = "" if np.array_equal(self.transform, np.eye(4)) else ", transformed"
        return (f"Object({self.name!r}, {self.mesh!r}, material {self.material.name!r}{back}"
                f"{moved})")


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
    srgb: bool = False  # sRGB output: textures decoded from sRGB to linear, PNGs encoded
    # perspective-correct (GL's), or "screen": linear in window x, y, the lecture's formulas
    interpolation: str = "perspective"


@dataclass(frozen=True)
class Scene(Replaceable):
    """Everything `phong.render` needs."""

    camera: Camera = field(default_factory=Camera)
    lights: list[Light] = field(default_factory=list)
    objects: list[Object] = field(default_factory=list)
    light_model: LightModel = field(default_factory=LightModel)
    settings: RenderSettings = field(default_factory=RenderSettings)
    shadows: ShadowSettings = field(default_factory=ShadowSettings)
    trace: TraceSettings = field(default_factory=TraceSettings)
    environment: Environment | None = None
    source: str | None = None

    def __post_init__(self) -> None:
        _check_type("Scene.camera", self.camera, Camera, "a phong.Camera")
        _check_type("Scene.light_model", self.light_model, LightModel, "a phong.LightModel")
        _check_type("Scene.settings", self.settings, RenderSettings, "a phong.RenderSettings")
        _check_type("Scene.shadows", self.shadows, ShadowSettings, "a phong.ShadowSettings")
        _check_type("Scene.trace", self.trace, TraceSettings, "a phong.TraceSettings")
        if self.environment is not None:
            _check_type("Scene.environment", self.environment, Environment,
                        "a phong.Environment or None")
        for key, kind in (("lights", Light), ("objects", Object)):
            given = getattr(self, key)
            if isinstance(given, (str, bytes)) or not hasattr(given, "__iter__"):
                raise InputError(f"{key} = {_show(given)}; expected a list of "
                                 f"phong.{kind.__name__}", where=f"argument Scene.{key}")
            items = list(given)
            for i, item in enumerate(items):
                _check_type(f"Scene.{key}[{i}]", item, kind, f"a phong.{kind.__name__}")
            object.__setattr__(self, key, items)

    def triangle_count(self) -> int:
        """The number of triangles of all objects."""
        return sum(int(o.mesh.faces.shape[0]) for o in self.objects)

    def materials(self) -> list[Material]:
        """The distinct materials of the objects (equal ones once), in order of first use:
        each object's material, then its back material; the table `material_id` indexes."""
        seen: dict[Material, None] = {}
        for o in self.objects:
            seen.setdefault(o.material)
            if o.back_material is not None:
                seen.setdefault(o.back_material)
        return list(seen)

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """World-space axis-aligned bounds (lo, hi) of all objects."""
        lo = np.full(3, np.inf)
        hi = np.full(3, -np.inf)
        for o in self.objects:
            b = o.bounds()
            if b is not None:
                lo, hi = np.minimum(lo, b[0]), np.maximum(hi, b[1])
        return lo, hi
