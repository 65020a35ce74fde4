"""Environment (reflection) mapping of a frame: what the fragment stage reads
(`phong._kernels.reflection`) and the background the environment paints behind the objects.
"""

from __future__ import annotations

import numpy as np

from phong._kernels.reflection import EnvironmentLighting, paint_sky
from phong.raster.vertex import FrameGeometry
from phong.scene.camera import Camera
from phong.texture.environment import Environment


def environment_lighting(env: Environment | None, geo: FrameGeometry, camera: Camera,
                         view_from_world: np.ndarray) -> EnvironmentLighting | None:
    """The frame's `EnvironmentLighting`; None without an environment or a material whose
    `reflective` colour is not black."""
    if env is None:
        return None
    reflect = np.array([m.reflective for m in geo.materials] or [(0.0, 0.0, 0.0)],
                       dtype=np.float32)
    if not reflect.any():
        return None
    view = np.zeros((4, 3), dtype=np.float32)
    view[:3] = np.asarray(view_from_world, np.float64)[:3, :3].T  # world_from_view rotation
    view[3, 0] = 1.0 if camera.projection == "perspective" else 0.0
    v = geo.vertices
    return EnvironmentLighting(geo.faces, v.view_pos, v.view_nrm, geo.face_obj, geo.obj_mat,
                               reflect, view, *env.data)


def paint_background(rgb: np.ndarray, coverage: np.ndarray, env: Environment,
                     camera: Camera) -> None:
    """Where a pixel's samples show no object, the environment along its ray: rgb +=
    (1 - coverage)·env(d), in place (the image was drawn over a black background). A sphere
    map, an eye-space map, shows along the eye-space ray."""
    h, w = coverage.shape
    world_from_view = (np.eye(3) if env.kind == "sphere_map"
                       else np.linalg.inv(camera.view_from_world())[:3, :3])
    m = np.linalg.inv(camera.clip_from_view(w / h))
    ray = np.stack([m[:, 0], m[:, 1], m[:, 2] + m[:, 3]], axis=1)  # (4, 3): x, y, const
    paint_sky(rgb, coverage, env.data, np.ascontiguousarray(ray),
              np.ascontiguousarray(world_from_view), camera.projection == "perspective")
