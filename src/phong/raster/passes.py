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

from phong._kernels.passes import fill_passes
from phong.errors import InputError
from phong.raster.bin import bin_stage
from phong.raster.clip import clip_stage
from phong.raster.state import raster_state
from phong.raster.targets import draw_stage, visibility_target
from phong.raster.vertex import FrameGeometry
from phong.scene.scene import Scene
from phong.shading.interpolation import apply_interpolation

PASSES = ("depth", "linear_depth", "normals", "albedo", "object_id", "material_id", "mask")
ID_PASSES = ("object_id", "material_id")


def check_passes(passes) -> tuple[str, ...]:
    """The requested pass names as a tuple, each once (a single name may be given as a
    string; "all" is every pass; None is none)."""
    if passes is None:
        return ()
    if isinstance(passes, str):
        passes = (passes,)
    try:
        names = tuple(passes)
    except TypeError:
        raise InputError(f"passes = {passes!r}; expected a sequence of names from "
                         f"{', '.join(PASSES)}", where="argument passes") from None
    if "all" in names:
        names = PASSES + tuple(n for n in names if n != "all")
    for name in names:
        if name not in PASSES:
            raise InputError(f"unknown pass {name!r}; expected names from {', '.join(PASSES)}"
                             " (or all)",
                             where="argument passes")
    return tuple(dict.fromkeys(names))


def compute_passes(names: tuple[str, ...], scene: Scene, geo: FrameGeometry, shading: str,
                   view_from_world: np.ndarray, width: int, height: int, cull: int,
                   two_side: bool, maps=None, interpolation: str = "perspective"
                   ) -> dict[str, np.ndarray]:
    """The point-sampled passes among `names` (not depth or mask, which the colour's
    resolve gives), from a visibility buffer at pixel centres over the frame's geometry
    (`phong._kernels.passes.fill_passes`), with the holes the frame's alpha maps (`maps`)
    cut."""
    wanted = [n for n in names if n not in ("depth", "mask")]
    if not wanted:
        return {}
    state = raster_state(width, height, cull=cull, two_side=two_side)
    setup = clip_stage(geo.vertices.clip, geo.faces, state)
    apply_interpolation(setup, interpolation)
    target = visibility_target(width, height)
    draw_stage(setup, bin_stage(setup, width, height), state, None, target, maps=maps)

    def plane(name: str, dtype, channels: int = 0) -> np.ndarray:
        shape = (height, width) if name in wanted else (0, 0)
        return np.empty(shape + ((channels,) if channels else ()), dtype=dtype)

    out = {"linear_depth": plane("linear_depth", np.float32),
           "normals": plane("normals", np.float32, 3), "albedo": plane("albedo", np.float32, 3),
           "object_id": plane("object_id", np.int32),
           "material_id": plane("material_id", np.int32)}
    rows = geo.materials
    row_diffuse = np.array([m.diffuse for m in rows], dtype=np.float32).reshape(-1, 3)
    index = {m: i for i, m in enumerate(scene.materials())}
    row_id = np.array([index[m] for m in rows], dtype=np.int32)
    # view_from_world is rigid (a look-at): its rotation's transpose is its inverse
    world_from_view = np.ascontiguousarray(view_from_world[:3, :3].T, dtype=np.float64)
    fill_passes(target.face_id, target.bary, geo.faces, geo.vertices.view_pos,
                geo.vertices.view_nrm, geo.face_obj, geo.obj_mat, geo.obj_mirror, row_diffuse,
                row_id,
                world_from_view, shading in ("flat", "constant"), bool(two_side),
                scene.camera.projection == "ortho", out["linear_depth"], out["normals"],
                out["albedo"], out["object_id"], out["material_id"])
    return {k: v for k, v in out.items() if k in wanted}
