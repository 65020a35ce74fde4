"""Shadow maps of a frame: each shadowed light's depth as seen from the light.

    directional : one orthographic map, fitted to the frame's geometry as the light sees it
    spot        : one perspective map over the cone (cutoff <= SPOT_MAP_MAX_CUTOFF degrees)
    point       : a cube of six perspective maps (and a spot with a wider cone)

Each map is drawn by the frame's own raster (clip, bin, a `DepthTarget`) from the view-space
vertices, without culling (a closed mesh's back faces cast its shadow too), with a
slope-scaled depth offset (glPolygonOffset's factor) against self-shadowing; the constant
and normal biases are applied where the maps are read (`phong._kernels.shadows`), in units
of the map's texel at the receiver. The maps hold window depth, drawn in place by the
raster; a lookup takes its reference depth to window depth (one division), where storing
linear depth cost a conversion per texel and a tile buffer copied into the map.

What a frame's maps cost is kept in proportion to what they show:
- a perspective map (a cube's face) draws only the triangles not wholly outside its view
  volume (`faces_in_view`), so a cube clips and rasterizes each triangle about once, not
  six times;
- the maps are kept from one frame to the next (per thread, up to KEEP_BYTES), with a flag
  per tile that says whether it holds drawn depth: a tile that stays empty (most of a cube)
  is not written again, and the maps cost no page faults.
"""

from __future__ import annotations

import math
import threading

import numpy as np

from phong._arena import scratch
from phong._kernels.bin import TILE
from phong._kernels.clip import SetupTriangles, allocate_setup, clip_and_setup, count_clipped
from phong._kernels.shadow_maps import (
    FACE_CLIPPED,
    bounds,
    classify_faces,
    clip_coordinates,
    project_vertices,
    setup_faces,
)
from phong._kernels.shadows import (
    PROJ_PERSPECTIVE,
    PROJ_SIZE,
    PROJ_TEXEL,
    PROJ_ZA,
    PROJ_ZB,
    ShadowMaps,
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


KEEP_BYTES = 1 << 28  # maps up to this size are kept for the thread's next frame
_kept = threading.local()


def _map_stack(n_maps: int, res: int) -> tuple[np.ndarray, np.ndarray]:
    """(n_maps, res, res) float32 maps and their (n_maps, tiles) uint8 drawn flags (see
    `DepthTarget`): the thread's kept stack when it has room, valid until its next call."""
    tiles = ((res + TILE - 1) // TILE) ** 2
    kept = getattr(_kept, "stack", None)
    if kept is not None and kept[0].shape[0] >= n_maps and kept[0].shape[1:] == (res, res):
        return kept[0][:n_maps], kept[1][:n_maps]
    _kept.stack = None  # the old stack goes before the new one is allocated
    # fresh memory holds anything: every tile is written once (flagged drawn)
    stack = (np.empty((n_maps, res, res), dtype=np.float32),
             np.ones((n_maps, tiles), dtype=np.uint8))
    if stack[0].nbytes <= KEEP_BYTES:
        _kept.stack = stack
    return stack


class _Maps:
    """The maps being made: per map its `ShadowMaps.eye` and proj rows and (R, R) depth."""

    def __init__(self, pos: np.ndarray, faces: np.ndarray, resolution: int, margin: int,
                 n_maps: int, slope: float, surface_maps=None):
        self.pos = pos
        self.faces = faces
        self.res = resolution
        self.margin = margin  # texels kept free at the edges for the PCF box
        self.eye: list[np.ndarray] = []
        self.proj: list[np.ndarray] = []
        self.depth, self.drawn = _map_stack(n_maps, resolution)
        self.state = raster_state(resolution, resolution, polygon_offset=(slope, 0.0))
        self.surface_maps = surface_maps  # alpha maps cut holes in the maps too

    def _clip(self, clip_from_eye: np.ndarray, eye: np.ndarray) -> np.ndarray:
        """The vertices' clip coordinates (this thread's scratch) in a map's eye space."""
        clip = scratch("shadows.clip", (self.pos.shape[0], 4), np.float64)
        clip_coordinates(self.pos, clip_from_eye @ np.vstack([eye, [0.0, 0.0, 0.0, 1.0]]),
                         clip)
        return clip

    def _setup(self, clip: np.ndarray) -> SetupTriangles:
        """The map's set-up triangles (this thread's scratch, as `clip_stage`'s): the faces
        it need not clip set up from their projected corners (`setup_faces`), the few that
        cross the near plane or the guard band by the clip stage, after them."""
        faces, state = self.faces, self.state
        n_v, n_f = clip.shape[0], faces.shape[0]
        xy = scratch("shadows.xy", (n_v, 2), np.int32)
        z = scratch("shadows.z", n_v, np.float32)
        invw = scratch("shadows.invw", n_v, np.float32)
        code = scratch("shadows.code", n_v, np.uint8)
        project_vertices(clip, state, xy, z, invw, code)
        kind = scratch("shadows.kind", n_f, np.int8)
        rows = scratch("shadows.rows", n_f, np.int64)
        n_set_up, n_clipped = classify_faces(faces, code, kind, rows)
        clipped = np.flatnonzero(kind == FACE_CLIPPED) if n_clipped else np.empty(0, np.int64)
        offsets = np.full(clipped.size + 1, n_set_up, dtype=np.int64)
        if clipped.size:
            np.cumsum(count_clipped(clip, faces[clipped], state.guard), out=offsets[1:])
            offsets[1:] += n_set_up
        setup = allocate_setup(int(offsets[-1]), scratch)
        if n_set_up:
            setup_faces(faces, kind, rows, xy, z, invw, state, setup)
        if clipped.size:
            clip_and_setup(clip, faces[clipped], offsets, state, setup)
            face = setup.face[n_set_up:]  # rows name faces of faces[clipped]: the frame's
            np.copyto(face, np.where(face >= 0, clipped[face], -1))
        return setup

    def _draw(self, clip: np.ndarray) -> None:
        r, k = self.res, len(self.eye) - 1
        setup = self._setup(clip)
        if setup.face.shape[0] == 0:  # no triangle in view
            self._clear(k)
            return
        target = DepthTarget(self.depth[k], self.drawn[k])
        draw_stage(setup, bin_stage(setup, r, r), self.state, None, target,
                   maps=self.surface_maps)

    def _clear(self, k: int) -> None:
        """Map k with nothing drawn: the tiles that hold depth (flagged drawn) cleared."""
        tiles_x = (self.res + TILE - 1) // TILE
        for tile in np.flatnonzero(self.drawn[k]):
            y0, x0 = divmod(int(tile), tiles_x)
            self.depth[k, y0 * TILE:(y0 + 1) * TILE, x0 * TILE:(x0 + 1) * TILE] = np.inf
        self.drawn[k] = 0

    def orthographic(self, eye: np.ndarray, corners: np.ndarray) -> None:
        q = corners @ eye[:, :3].T + eye[:, 3]
        lo, hi = q.min(axis=0), q.max(axis=0)
        centre = (lo[:2] + hi[:2]) * 0.5
        half = max(float((hi[:2] - lo[:2]).max()) * 0.5, 1e-30)
        half *= self.res / (self.res - 2.0 * self.margin)
        span = max(float(hi[2] - lo[2]), half * 1e-6)
        near, far = -hi[2] - 0.01 * span, -lo[2] + 0.01 * span
        # ndc = (q_xy - centre) / half; texel coordinates (ndc + 1)·R/2; depth -q_z
        texels = np.zeros((3, 4))
        texels[:2] = eye[:2] * (0.5 * self.res / half)
        texels[:2, 3] += 0.5 * self.res * (1.0 - centre / half)
        texels[2] = -eye[2]
        clip_from_eye = np.array([[1.0 / half, 0.0, 0.0, -centre[0] / half],
                                  [0.0, 1.0 / half, 0.0, -centre[1] / half],
                                  [0.0, 0.0, -2.0 / (far - near), -(far + near) / (far - near)],
                                  [0.0, 0.0, 0.0, 1.0]])
        self._add(texels, 2.0 * half / self.res, False, self._clip(clip_from_eye, eye), near,
                  far)

    def perspective(self, eye: np.ndarray, half_angle: float, near: float, far: float,
                    corners: np.ndarray) -> None:
        """A perspective map; drawn only where the box of the frame's geometry (its
        `corners`) is not wholly outside one plane of its view volume (a cube's faces that
        look away from the scene: empty, they cost a few cleared tiles)."""
        tan_half = math.tan(half_angle) * self.res / (self.res - 2.0 * self.margin)
        # ndc = q_xy / (tan_half·d), d = -q_z; texel coordinates (ndc + 1)·R/2 = x / d with
        # x = (q_xy / tan_half + d)·R/2
        texels = np.empty((3, 4))
        texels[:2] = (eye[:2] / tan_half - eye[2]) * (0.5 * self.res)
        texels[2] = -eye[2]
        clip_from_eye = np.array([[1.0 / tan_half, 0.0, 0.0, 0.0],
                                  [0.0, 1.0 / tan_half, 0.0, 0.0],
                                  [0.0, 0.0, -(far + near) / (far - near),
                                   -2.0 * far * near / (far - near)],
                                  [0.0, 0.0, -1.0, 0.0]])
        q = corners @ eye[:, :3].T + eye[:, 3]
        d = -q[:, 2:3]
        # the view volume's planes by which `classify_faces` culls a face (its corners are
        # in the box): x = ±tan_half·d, y = ±tan_half·d, d = near, d = far (d = -q_z), with
        # a margin for the rounding of their clip coordinates
        inside = np.concatenate([q[:, :2] + tan_half * d, tan_half * d - q[:, :2], d - near,
                                 far - d], axis=1)
        margin = 1e-6 * (float(np.abs(q).max(initial=0.0)) * (1.0 + tan_half) + far)
        if (inside < -margin).all(axis=0).any():
            self._add(texels, 2.0 * tan_half / self.res, True)
            return
        self._add(texels, 2.0 * tan_half / self.res, True, self._clip(clip_from_eye, eye), near,
                  far)

    def _add(self, texels, texel_size, perspective, clip=None, near=0.0, far=0.0) -> None:
        """Append a map's rows and draw it (clip coordinates `clip`), or leave it empty
        (None)."""
        row = np.zeros(PROJ_SIZE)
        row[PROJ_PERSPECTIVE] = 1.0 if perspective else 0.0
        row[PROJ_TEXEL] = texel_size
        if clip is not None:  # the window depth of linear depth d (`ShadowMaps.proj`)
            if perspective:
                row[PROJ_ZA], row[PROJ_ZB] = far / (far - near), far * near / (far - near)
            else:
                row[PROJ_ZA], row[PROJ_ZB] = 1.0 / (far - near), -near / (far - near)
        self.eye.append(texels)
        self.proj.append(row)
        if clip is None:
            self._clear(len(self.eye) - 1)
        else:
            self._draw(clip)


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
    need = map_count(rows, shadowed) * settings.resolution**2 * 4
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
    lo, hi = bounds(view_pos)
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
            maps.perspective(_eye(_basis(axis), p), math.radians(max(cutoff, 0.5)), near, far,
                             corners=corners)
            continue
        count[i] = 6
        for forward, up in _CUBE:
            rot = _basis(np.array(forward, dtype=np.float64), np.array(up, dtype=np.float64))
            maps.perspective(_eye(rot, p), math.radians(45.0), near, far, corners=corners)
    params = np.array([pcf, settings.bias, settings.slope_bias, settings.normal_bias],
                      dtype=np.float32)
    return ShadowMaps(depth=maps.depth, eye=np.array(maps.eye, dtype=np.float32),
                      proj=np.array(maps.proj, dtype=np.float32), first=first, per_light=count,
                      center=center, params=params)
