"""Shadow maps of a frame: each shadowed light's depth as seen from the light.

    directional : one orthographic map, fitted to the frame's geometry as the light sees it
    spot        : one perspective map over the cone (cutoff <= SPOT_MAP_MAX_CUTOFF degrees)
    point       : a cube of six perspective maps (and a spot with a wider cone)

Each map is drawn by the frame's own raster (clip, bin, a `DepthTarget`) from the view-space
vertices, without culling (a closed mesh's back faces cast its shadow too), with a
slope-scaled depth offset (glPolygonOffset's factor) against self-shadowing; the constant
and normal biases are applied where the maps are read (`phong._kernels.shadows`), in units
of the map's texel at the receiver. The maps are stored as linear depth along their axis.
"""

from __future__ import annotations

import math

import numpy as np

from phong._kernels.shadows import (
    PROJ_OX,
    PROJ_OY,
    PROJ_PERSPECTIVE,
    PROJ_SIZE,
    PROJ_SX,
    PROJ_SY,
    PROJ_TEXEL,
    ShadowMaps,
    linearize_depth,
)
from phong._kernels.targets import DepthTarget
from phong.errors import ResourceError
from phong.lighting.layout import (
    LIGHT_IS_SPOT,
    LIGHT_POSITION,
    LIGHT_POSITIONAL,
    LIGHT_SPOT_COS_CUTOFF,
    LIGHT_SPOT_DIRECTION,
)
from phong.raster.bin import bin_stage
from phong.raster.clip import clip_stage
from phong.raster.request import available_bytes
from phong.raster.state import raster_state
from phong.raster.targets import draw_stage
from phong.scene.scene import Scene
from phong.scene.shadowing import ShadowSettings

SPOT_MAP_MAX_CUTOFF = 60.0  # wider cones take a cube: a perspective map's texels stretch
NEAR_FRACTION = 1e-3  # a perspective map's near plane, at least far x this
# the six cube faces: the axis each looks along and an up vector, in view space
_CUBE = ((( 1, 0, 0), (0, -1, 0)), ((-1, 0, 0), (0, -1, 0)), ((0, 1, 0), (0, 0, 1)),
         ((0, -1, 0), (0, 0, -1)), ((0, 0, 1), (0, -1, 0)), ((0, 0, -1), (0, -1, 0)))


def _basis(forward: np.ndarray, up: np.ndarray | None = None) -> np.ndarray:
    """(3, 3) rows right, up, back of a camera looking along unit `forward`."""
    if up is None:
        up = np.array([0.0, 1.0, 0.0]) if abs(forward[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    return np.array([right, np.cross(right, forward), -forward])


def _eye(rot: np.ndarray, origin: np.ndarray) -> np.ndarray:
    """(3, 4) light eye space from view space: q = rot·(p - origin)."""
    return np.hstack([rot, (-rot @ origin)[:, None]])


def _corners(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    return np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                     for z in (lo[2], hi[2])])


class _Maps:
    """The maps being made: per map its eye matrix, projection row and (R, R) depth."""

    def __init__(self, pos: np.ndarray, faces: np.ndarray, resolution: int, margin: int,
                 n_maps: int, slope: float, surface_maps=None):
        self.pos = np.column_stack([pos.astype(np.float64), np.ones(pos.shape[0])])
        self.faces = faces
        self.res = resolution
        self.margin = margin  # texels kept free at the edges for the PCF box
        self.eye: list[np.ndarray] = []
        self.proj: list[np.ndarray] = []
        self.depth = np.empty((n_maps, resolution, resolution), dtype=np.float32)
        self.window = np.empty((resolution, resolution), dtype=np.float32)
        self.slope = slope  # polygon offset factor of the map's triangles
        self.surface_maps = surface_maps  # alpha maps cut holes in the maps too

    def _draw(self, clip: np.ndarray, near: float, far: float, perspective: bool) -> None:
        r = self.res
        state = raster_state(r, r, polygon_offset=(self.slope, 0.0))
        setup = clip_stage(clip, self.faces, state)
        draw_stage(setup, bin_stage(setup, r, r), state, None, DepthTarget(self.window),
                   maps=self.surface_maps)
        linearize_depth(self.window, np.float32(near), np.float32(far), perspective,
                        self.depth[len(self.eye) - 1])

    def orthographic(self, eye: np.ndarray, corners: np.ndarray) -> None:
        q = corners @ eye[:, :3].T + eye[:, 3]
        lo, hi = q.min(axis=0), q.max(axis=0)
        centre = (lo[:2] + hi[:2]) * 0.5
        half = max(float((hi[:2] - lo[:2]).max()) * 0.5, 1e-30)
        half *= self.res / (self.res - 2.0 * self.margin)
        span = max(float(hi[2] - lo[2]), half * 1e-6)
        near, far = -hi[2] - 0.01 * span, -lo[2] + 0.01 * span
        row = np.zeros(PROJ_SIZE)
        row[PROJ_SX] = row[PROJ_SY] = 1.0 / half
        row[PROJ_OX], row[PROJ_OY] = -centre / half
        row[PROJ_TEXEL] = 2.0 * half / self.res
        qv = self.pos @ eye.T
        clip = np.empty((qv.shape[0], 4))
        clip[:, 0] = qv[:, 0] * row[PROJ_SX] + row[PROJ_OX]
        clip[:, 1] = qv[:, 1] * row[PROJ_SY] + row[PROJ_OY]
        clip[:, 2] = 2.0 * (-qv[:, 2] - near) / (far - near) - 1.0
        clip[:, 3] = 1.0
        self._add(eye, row, clip, near, far, False)

    def perspective(self, eye: np.ndarray, half_angle: float, near: float, far: float) -> None:
        tan_half = math.tan(half_angle) * self.res / (self.res - 2.0 * self.margin)
        row = np.zeros(PROJ_SIZE)
        row[PROJ_PERSPECTIVE] = 1.0
        row[PROJ_SX] = row[PROJ_SY] = 1.0 / tan_half
        row[PROJ_TEXEL] = 2.0 * tan_half / self.res
        qv = self.pos @ eye.T
        clip = np.empty((qv.shape[0], 4))
        clip[:, 0] = qv[:, 0] * row[PROJ_SX]
        clip[:, 1] = qv[:, 1] * row[PROJ_SY]
        clip[:, 2] = -(far + near) / (far - near) * qv[:, 2] - 2.0 * far * near / (far - near)
        clip[:, 3] = -qv[:, 2]
        self._add(eye, row, clip, near, far, True)

    def _add(self, eye, row, clip, near, far, perspective) -> None:
        self.eye.append(eye)
        self.proj.append(row)
        self._draw(clip, near, far, perspective)


def _near_far(centre: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> tuple[float, float]:
    """Near and far distances from a light at `centre` that hold the box lo..hi."""
    far = float(np.linalg.norm(_corners(lo, hi) - centre, axis=1).max()) * 1.01
    gap = float(np.linalg.norm(np.maximum(np.maximum(lo - centre, centre - hi), 0.0)))
    far = max(far, 1e-30)
    return max(gap * 0.99, far * NEAR_FRACTION), far


def casting_lights(scene: Scene, shadows: bool | None = None) -> np.ndarray:
    """(L,) bool: which of the scene's lights cast shadows; `shadows` as `phong.render`'s
    argument (None as the lights and scene say, True on where lights do not say, False off)."""
    if shadows is False:
        return np.zeros(len(scene.lights), dtype=bool)
    settings = scene.shadows.replace(enabled=True) if shadows else scene.shadows
    return np.array([settings.casts(li.shadows) for li in scene.lights], dtype=bool)


def map_count(rows: np.ndarray, shadowed: np.ndarray) -> int:
    """The number of maps the shadowed lights need (6 for a cube)."""
    n = 0
    for i in np.flatnonzero(shadowed):
        light = rows[i]
        if light[LIGHT_POSITIONAL] == 0.0:
            n += 1
        elif light[LIGHT_IS_SPOT] != 0.0 and (
                light[LIGHT_SPOT_COS_CUTOFF] >= math.cos(math.radians(SPOT_MAP_MAX_CUTOFF))):
            n += 1
        else:
            n += 6
    return n


def check_shadow_memory(rows: np.ndarray, shadowed: np.ndarray,
                        settings: ShadowSettings) -> None:
    """Raise ResourceError when the maps would not fit in the memory that is free."""
    need = (map_count(rows, shadowed) + 1) * settings.resolution**2 * 4  # + one window
    have = available_bytes()
    if need > have:
        raise ResourceError(f"{map_count(rows, shadowed)} shadow maps of "
                            f"{settings.resolution}x{settings.resolution} need about "
                            f"{need / 2**30:.1f} GiB; {have / 2**30:.1f} GiB free (lower "
                            "shadows.resolution)")


def shadow_maps(view_pos: np.ndarray, faces: np.ndarray, rows: np.ndarray,
                shadowed: np.ndarray, settings: ShadowSettings,
                surface_maps=None) -> ShadowMaps | None:
    """The `ShadowMaps` of the lights whose `shadowed` flag is set, None when none is.

    view_pos : (V, 3) float32 view-space vertices; faces : (F, 3) int32 (every object's)
    rows : (L, LIGHT_SIZE) float32 packed lights (view space); shadowed : (L,) bool
    surface_maps : the frame's `SurfaceMaps` (its alpha maps cut holes in the maps), or None
    """
    n_lights = rows.shape[0]
    if not shadowed.any() or faces.shape[0] == 0:
        return None
    check_shadow_memory(rows, shadowed, settings)
    pcf = settings.pcf
    radius = (pcf - 1) // 2 if pcf > 0 else 0
    maps = _Maps(view_pos, faces, settings.resolution, radius + 3, map_count(rows, shadowed),
                 2.0 * settings.slope_bias * (radius + 1.5), surface_maps)
    lo = view_pos.min(axis=0).astype(np.float64)
    hi = view_pos.max(axis=0).astype(np.float64)
    corners = _corners(lo, hi)
    first = np.full(n_lights, -1, dtype=np.int32)
    count = np.ones(n_lights, dtype=np.int32)
    center = np.zeros((n_lights, 3), dtype=np.float32)
    for i in np.flatnonzero(shadowed):
        light = rows[i].astype(np.float64)
        first[i] = len(maps.eye)
        p = light[LIGHT_POSITION:LIGHT_POSITION + 3]
        if light[LIGHT_POSITIONAL] == 0.0:  # p: the unit direction towards the light
            rot = _basis(-p)
            maps.orthographic(_eye(rot, (lo + hi) * 0.5), corners)
            continue
        center[i] = p
        near, far = _near_far(p, lo, hi)
        cutoff = math.degrees(math.acos(min(max(light[LIGHT_SPOT_COS_CUTOFF], -1.0), 1.0)))
        if light[LIGHT_IS_SPOT] != 0.0 and cutoff <= SPOT_MAP_MAX_CUTOFF:
            axis = light[LIGHT_SPOT_DIRECTION:LIGHT_SPOT_DIRECTION + 3]
            maps.perspective(_eye(_basis(axis), p), math.radians(max(cutoff, 0.5)), near, far)
            continue
        count[i] = 6
        for forward, up in _CUBE:
            rot = _basis(np.array(forward, dtype=np.float64), np.array(up, dtype=np.float64))
            maps.perspective(_eye(rot, p), math.radians(45.0), near, far)
    params = np.array([pcf, settings.bias, settings.slope_bias, settings.normal_bias],
                      dtype=np.float32)
    return ShadowMaps(depth=maps.depth, eye=np.array(maps.eye, dtype=np.float32),
                      proj=np.array(maps.proj, dtype=np.float32), first=first, per_light=count,
                      center=center, params=params)
