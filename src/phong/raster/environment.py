"""Environment (reflection) mapping of a frame: what the fragment stage reads
(`phong._kernels.reflection`) and the background the environment paints behind the objects.
"""

from __future__ import annotations

import numpy as np

from phong._kernels.reflection import EnvironmentLighting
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


def background_directions(camera: Camera, width: int, height: int) -> np.ndarray:
    """(H, W, 3) world-space unit directions of the camera's rays through the pixel centres
    (top row first); every pixel looks along the axis under an orthographic camera."""
    clip_from_view = camera.clip_from_view(width / height)
    view_from_clip = np.linalg.inv(clip_from_view)
    x = (np.arange(width) + 0.5) / width * 2.0 - 1.0
    y = 1.0 - (np.arange(height) + 0.5) / height * 2.0
    ndc = np.stack(np.broadcast_arrays(x[None, :], y[:, None], np.ones((height, width))), -1)
    far = np.concatenate([ndc, np.ones((height, width, 1))], -1) @ view_from_clip.T
    far = far[..., :3] / far[..., 3:]
    near = np.concatenate([ndc[..., :2], -np.ones((height, width, 1)),
                           np.ones((height, width, 1))], -1) @ view_from_clip.T
    near = near[..., :3] / near[..., 3:]
    d = far - near
    world_from_view = np.linalg.inv(camera.view_from_world())[:3, :3]
    d = d @ world_from_view.T
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def paint_background(rgb: np.ndarray, coverage: np.ndarray, env: Environment,
                     camera: Camera) -> None:
    """Where a pixel's samples show no object, the environment along its ray: rgb +=
    (1 - coverage)·env(d), in place (the image was drawn over a black background). A sphere
    map, an eye-space map, shows along the eye-space ray."""
    h, w = coverage.shape
    d = background_directions(camera, w, h)
    if env.kind == "sphere_map":
        d = d @ np.asarray(camera.view_from_world())[:3, :3].T
    sky = env.sample(d.reshape(-1, 3)).reshape(h, w, 3)
    rgb += (1.0 - coverage)[..., None] * sky
