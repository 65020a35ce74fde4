"""Cameras: view and projection matrices with OpenGL's conventions.

The eye looks down -Z in view space; clip_from_view maps the view volume to GL's clip
space (NDC in [-1, 1]^3 after division), as gluPerspective / glOrtho do.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from phong.errors import InputError
from phong.scene._checks import number, vector3
from phong.scene._frozen import Replaceable


def look_at(eye, target, up) -> np.ndarray:
    """view_from_world (4x4 float64), as gluLookAt."""
    eye = np.asarray(eye, dtype=np.float64)
    f = np.asarray(target, dtype=np.float64) - eye
    fn = np.linalg.norm(f)
    if fn == 0.0:
        raise InputError("camera eye and target coincide; expected distinct points",
                         where="key camera.target")
    f /= fn
    s = np.cross(f, np.asarray(up, dtype=np.float64))
    sn = np.linalg.norm(s)
    if sn == 0.0:
        raise InputError("camera up is parallel to the view direction; expected another up",
                         where="key camera.up")
    s /= sn
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def perspective(fov_y: float, aspect: float, near: float, far: float) -> np.ndarray:
    """clip_from_view (4x4 float64), as gluPerspective(fov_y degrees, aspect, near, far)."""
    f = 1.0 / math.tan(math.radians(fov_y) / 2.0)
    m = np.zeros((4, 4))
    m[0, 0] = f / aspect
    m[1, 1] = f
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2.0 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def ortho(left: float, right: float, bottom: float, top: float, near: float, far: float):
    """clip_from_view (4x4 float64), as glOrtho."""
    m = np.eye(4)
    m[0, 0] = 2.0 / (right - left)
    m[1, 1] = 2.0 / (top - bottom)
    m[2, 2] = -2.0 / (far - near)
    m[0, 3] = -(right + left) / (right - left)
    m[1, 3] = -(top + bottom) / (top - bottom)
    m[2, 3] = -(far + near) / (far - near)
    return m


@dataclass(frozen=True)
class Camera(Replaceable):
    """A look-at camera, perspective (fov_y degrees) or orthographic (view `height` units tall).

    The horizontal extent follows the image's aspect ratio.
    """

    eye: tuple[float, float, float] = (0.0, 0.0, 5.0)
    target: tuple[float, float, float] = (0.0, 0.0, 0.0)
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    fov_y: float = 45.0
    near: float = 0.1
    far: float = 100.0
    projection: str = "perspective"
    height: float = 2.0

    def __post_init__(self) -> None:
        for key in ("eye", "target", "up"):
            object.__setattr__(self, key, vector3(f"camera.{key}", getattr(self, key)))
        for key in ("fov_y", "near", "far", "height"):
            object.__setattr__(self, key, number(f"camera.{key}", getattr(self, key)))
        if self.projection not in ("perspective", "ortho"):
            raise InputError(f"projection {self.projection!r}; expected 'perspective' or 'ortho'",
                             where="key camera.projection")
        if not (self.near < self.far):
            raise InputError(f"near ({self.near}) must be less than far ({self.far})",
                             where="key camera.near")
        if self.projection == "perspective":
            if not self.near > 0.0:
                raise InputError(f"near = {self.near}; expected > 0 for a perspective camera",
                                 where="key camera.near")
            if not 0.0 < self.fov_y < 180.0:
                raise InputError(f"fov_y = {self.fov_y}; expected degrees in (0, 180)",
                                 where="key camera.fov_y")
        elif not self.height > 0.0:
            raise InputError(f"height = {self.height}; expected > 0", where="key camera.height")
        look_at(self.eye, self.target, self.up)  # validates eye/target/up

    def view_from_world(self) -> np.ndarray:
        return look_at(self.eye, self.target, self.up)

    def clip_from_view(self, aspect: float) -> np.ndarray:
        if self.projection == "ortho":
            h = self.height / 2.0
            return ortho(-h * aspect, h * aspect, -h, h, self.near, self.far)
        return perspective(self.fov_y, aspect, self.near, self.far)
