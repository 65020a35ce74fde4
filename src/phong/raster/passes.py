"""Render passes: per-pixel surface data beside the colour, for datasets and for teaching.

    depth         (H, W) float32  window depth in [0, 1], 1.0 where nothing was drawn
    linear_depth  (H, W) float32  distance in front of the eye along the view axis (-z_eye),
                                  in scene units; 0.0 where nothing was drawn
    normals       (H, W, 3) float32  unit world-space normal the shading model lights:
                                  the interpolated, renormalised vertex normal (gouraud,
                                  phong) or the face normal (flat, constant), as the mesh
                                  orients it (not flipped on back faces); 0 where nothing
    albedo        (H, W, 3) float32  the diffuse colour d_cm of the material lighting the
                                  pixel (the back material on back faces when two-sided)
    object_id     (H, W) int32    index into scene.objects, -1 where nothing was drawn
    material_id   (H, W) int32    index into scene.materials(), -1 where nothing was drawn
    mask          (H, W) float32  the fraction of the pixel's samples a surface covers
                                  (0 or 1 with samples=1; the colour's own edge coverage)

Every pass but depth and mask is point-sampled once at each pixel centre (by the
rasterizer of the colour, same clipping, culling and depth test), so an id is never a
blend of two objects; with samples=1 they describe exactly the sample the colour shows.
"""

from __future__ import annotations

import numpy as np

from phong.errors import InputError
from phong.raster.bin import bin_stage
from phong.raster.clip import clip_stage
from phong.raster.state import raster_state
from phong.raster.targets import draw_stage, visibility_target
from phong.raster.vertex import FrameGeometry
from phong.scene.scene import Scene
from phong.shading.models import face_normals

PASSES = ("depth", "linear_depth", "normals", "albedo", "object_id", "material_id", "mask")
ID_PASSES = ("object_id", "material_id")


def check_passes(passes) -> tuple[str, ...]:
    """The requested pass names as a tuple (a single name may be given as a string)."""
    if isinstance(passes, str):
        passes = (passes,)
    try:
        names = tuple(passes)
    except TypeError:
        raise InputError(f"passes = {passes!r}; expected a sequence of names from "
                         f"{', '.join(PASSES)}", where="argument passes") from None
    for name in names:
        if name not in PASSES:
            raise InputError(f"unknown pass {name!r}; expected names from {', '.join(PASSES)}",
                             where="argument passes")
    return tuple(dict.fromkeys(names))


def compute_passes(names: tuple[str, ...], scene: Scene, geo: FrameGeometry, shading: str,
                   view_from_world: np.ndarray, width: int, height: int, cull: int,
                   two_side: bool) -> dict[str, np.ndarray]:
    """The point-sampled passes among `names` (not depth or mask, which the colour's
    resolve gives), from a visibility buffer at pixel centres over the frame's geometry."""
    wanted = [n for n in names if n not in ("depth", "mask")]
    if not wanted:
        return {}
    state = raster_state(width, height, cull=cull, two_side=two_side)
    setup = clip_stage(geo.vertices.clip, geo.faces, state)
    target = visibility_target(width, height)
    draw_stage(setup, bin_stage(setup, width, height), state, None, target)
    hit = target.face_id >= 0
    face = target.face_id[hit]
    tri = geo.faces[face]
    bary = target.bary[hit].astype(np.float64)
    out: dict[str, np.ndarray] = {}
    view_pos = geo.vertices.view_pos
    obj = geo.face_obj[face]

    def plane(values: np.ndarray, fill, dtype, channels: int = 0) -> np.ndarray:
        shape = (height, width, channels) if channels else (height, width)
        a = np.full(shape, fill, dtype=dtype)
        a[hit] = values
        return a

    if "linear_depth" in wanted:
        z = np.einsum("nk,nk->n", view_pos[tri, 2].astype(np.float64), bary)
        out["linear_depth"] = plane(-z, 0.0, np.float32)
    if "normals" in wanted:
        if shading in ("flat", "constant"):
            n = face_normals(view_pos, geo.faces[face]).astype(np.float64)
        else:
            n = np.einsum("nkc,nk->nc", geo.vertices.view_nrm[tri].astype(np.float64), bary)
            length = np.sqrt(np.einsum("nc,nc->n", n, n))[:, None]
            n = np.divide(n, length, out=np.zeros_like(n), where=length > 0)
        # view_from_world is rigid (a look-at): its rotation's transpose is its inverse
        out["normals"] = plane(n @ view_from_world[:3, :3], 0.0, np.float32, 3)
    if "albedo" in wanted or "material_id" in wanted:
        side = _back_facing(view_pos, tri, scene.camera.projection) if two_side else \
            np.zeros(face.shape[0], dtype=bool)
        row = geo.obj_mat[obj, side.astype(np.int64)]  # rows of geo.materials
        if "albedo" in wanted:
            diffuse = np.array([m.diffuse for m in geo.materials], dtype=np.float32)
            out["albedo"] = plane(diffuse.reshape(-1, 3)[row], 0.0, np.float32, 3)
        if "material_id" in wanted:
            table = scene.materials()
            index = {m: i for i, m in enumerate(table)}
            to_id = np.array([index[m] for m in geo.materials], dtype=np.int32)
            out["material_id"] = plane(to_id[row], -1, np.int32)
    if "object_id" in wanted:
        out["object_id"] = plane(obj, -1, np.int32)
    return out


def _back_facing(view_pos: np.ndarray, tri: np.ndarray, projection: str) -> np.ndarray:
    """Whether each triangle is seen from its back: clockwise in the window, as GL decides,
    told in eye space (the eye at the origin; an orthographic one looking down -z)."""
    p = view_pos[tri].astype(np.float64)
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    if projection == "ortho":
        return n[:, 2] < 0.0
    return np.einsum("nc,nc->n", n, p[:, 0]) > 0.0
