"""The rasterization pipeline, one function per stage.

    scene ─ vertex_stage ─ prelight ─ clip_stage ─ bin_stage ─ tile_stage ─ Image

`render` reads top to bottom as that list; each stage is a thin layer that validates and
packs arrays, then makes one call into a compiled kernel (`phong._kernels`).
"""

from __future__ import annotations

import os
import warnings
import weakref
from collections.abc import Callable
from dataclasses import dataclass

import numba
import numpy as np

from phong._arena import scratch
from phong._kernels.clip import allocate_setup, clip_and_setup, count_clipped
from phong._kernels.raster import TILE, bin_triangles
from phong._kernels.shade import render_tiles
from phong._kernels.vertex import transform_vertices
from phong.errors import InputError, PhongWarning, ResourceError
from phong.image import Image
from phong.scene.lights import SPECULAR_FORMS, pack_lights, pack_model
from phong.scene.materials import pack_materials
from phong.scene.mesh import Mesh, with_normals
from phong.scene.scene import Scene
from phong.shading.models import SHADING_MODELS, prelight

SAMPLES = {1: 1, 4: 2, 16: 4}  # samples per pixel -> samples per axis (ordered grid)
MAX_SAMPLE_EXTENT = 32768  # samples along one axis, so snapped coordinates stay exact

Progress = Callable[[int, int], None]


@dataclass(frozen=True)
class ViewGeometry:
    """All objects concatenated, in view space (the vertex stage's output).

    pos (V, 3) float32, nrm (V, 3) float32 (not normalised), clip (V, 4) float64
    faces (F, 3) int32, face_obj (F,) int32, vert_obj (V,) int32
    obj_mat (O, 2) int32 front/back rows of mats (M, 13) float32; obj_centre (O, 3) view space
    """

    pos: np.ndarray
    nrm: np.ndarray
    clip: np.ndarray
    faces: np.ndarray
    face_obj: np.ndarray
    vert_obj: np.ndarray
    obj_mat: np.ndarray
    mats: np.ndarray
    obj_centre: np.ndarray


_normals_cache: weakref.WeakKeyDictionary[Mesh, dict[float, Mesh]] = weakref.WeakKeyDictionary()


def mesh_with_normals(mesh: Mesh, crease_angle: float) -> Mesh:
    """`with_normals`, cached per mesh and crease angle (steady-state renders skip it)."""
    per_mesh = _normals_cache.setdefault(mesh, {})
    if crease_angle not in per_mesh:
        per_mesh[crease_angle] = with_normals(mesh, crease_angle)
    return per_mesh[crease_angle]


def vertex_stage(scene: Scene, view_from_world: np.ndarray, clip_from_view: np.ndarray):
    """Object -> view -> clip space for every object; normals by the inverse transpose.

    The arrays are this thread's scratch buffers (`phong._arena`), valid until its next render.
    """
    materials: list = []
    index: dict[int, int] = {}

    def mat_row(m) -> int:
        if id(m) not in index:
            index[id(m)] = len(materials)
            materials.append(m)
        return index[id(m)]

    meshes = [mesh_with_normals(o.mesh, o.crease_angle) for o in scene.objects]
    n_vertices = sum(m.positions.shape[0] for m in meshes)
    n_faces = sum(m.faces.shape[0] for m in meshes)
    pos = scratch("geo.pos", (n_vertices, 3), np.float32)
    nrm = scratch("geo.nrm", (n_vertices, 3), np.float32)
    clip = scratch("geo.clip", (n_vertices, 4), np.float64)
    faces = scratch("geo.faces", (n_faces, 3), np.int32)
    face_obj = scratch("geo.face_obj", n_faces, np.int32)
    vert_obj = scratch("geo.vert_obj", n_vertices, np.int32)
    obj_mat, centre = [], []
    base = fbase = 0
    for i, (obj, mesh) in enumerate(zip(scene.objects, meshes, strict=True)):
        m = view_from_world @ obj.transform
        n, nf = mesh.positions.shape[0], mesh.faces.shape[0]
        transform_vertices(mesh.positions, mesh.normals, m, np.linalg.inv(m[:3, :3]).T,
                           clip_from_view, base, pos, nrm, clip)
        np.add(mesh.faces, base, out=faces[fbase:fbase + nf])
        face_obj[fbase:fbase + nf] = i
        vert_obj[base:base + n] = i
        obj_mat.append((mat_row(obj.material), mat_row(obj.back_material or obj.material)))
        centre.append(pos[base:base + n].mean(axis=0, dtype=np.float64) if n else np.zeros(3))
        base += n
        fbase += nf
    if not scene.objects:
        obj_mat, centre = [(mat_row(None), 0)], [np.zeros(3)]
    return ViewGeometry(
        pos=pos,
        nrm=nrm,
        clip=clip,
        faces=faces,
        face_obj=face_obj,
        vert_obj=vert_obj,
        obj_mat=np.asarray(obj_mat, dtype=np.int32).reshape(-1, 2),
        mats=pack_materials([m for m in materials if m is not None]),
        obj_centre=np.asarray(centre, dtype=np.float64).reshape(-1, 3),
    )


def clip_stage(clip: np.ndarray, faces: np.ndarray, ws: int, hs: int, cull: int,
               front_ccw: bool = True, viewport: tuple[int, int, int, int] | None = None):
    """Clip against the frustum (guard band in x, y), project, snap, set up triangles.

    clip : (V, 4) float64 clip coordinates; faces : (F, 3) int32; ws, hs : sample grid;
    viewport : (x, y, width, height) in samples, as glViewport; the whole grid by default.
    """
    vx, vy, vw, vh = viewport if viewport is not None else (0, 0, ws, hs)
    # offsets beyond this put everything off the grid; bounding them keeps snapped window
    # coordinates (x 256) inside int32
    vx, vy = (min(max(int(v), -(1 << 20)), 1 << 20) for v in (vx, vy))
    vp = np.array([vx, vy, vw, vh, max(vx, 0), min(vx + vw, ws) - 1, max(vy, 0),
                   min(vy + vh, hs) - 1], dtype=np.int64)
    guard = float(max(2.0, 2.0 * MAX_SAMPLE_EXTENT / max(vw, vh, 1)))
    counts = count_clipped(clip, faces, guard)
    offsets = np.zeros(counts.shape[0] + 1, dtype=np.int64)
    np.cumsum(counts, out=offsets[1:])
    setup = allocate_setup(int(offsets[-1]), scratch)
    clip_and_setup(clip, faces, offsets, guard, vp, cull, front_ccw, setup)
    return setup


def tile_stage(setup, surface, code: int, ws: int, hs: int, s: int, width: int, height: int,
               progress: Progress | None = None):
    """Bin, then rasterize + shade + resolve tile by tile (a few batches, for progress)."""
    tiles_x = (ws + TILE - 1) // TILE
    tiles_y = (hs + TILE - 1) // TILE
    n_tiles = tiles_x * tiles_y
    start, items = bin_triangles(setup[4], setup[6], tiles_x, tiles_y,
                                 max(1, numba.get_num_threads() * 4))
    rgb = np.empty((height, width, 3), dtype=np.float32)
    depth = np.empty((height, width), dtype=np.float32)
    frame = np.array([ws, hs, s, tiles_x], dtype=np.int64)
    batches = 1 if progress is None else min(n_tiles, 20)
    edges = np.linspace(0, n_tiles, batches + 1).astype(np.int64)
    with numba.parallel_chunksize(2):
        for b in range(batches):
            render_tiles(edges[b], edges[b + 1], setup, start, items, surface, code, frame,
                         rgb, depth)
            if progress is not None:
                progress(int(edges[b + 1]), n_tiles)
    return rgb, depth


def estimate_bytes(n_faces: int, n_vertices: int, width: int, height: int) -> int:
    """Peak working memory of a render, roughly: output, geometry, set-up triangles, bins."""
    return (width * height * 16 + n_vertices * (12 + 12 + 32 + 4 + 48) + n_faces * (12 + 4)
            + int(n_faces * 1.3) * (129 + 8 * 2) + numba.get_num_threads() * TILE * TILE * 16)


def available_bytes() -> int:
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def check_request(width: int, height: int, samples: int, shading: str, specular: str) -> int:
    """Validate the render arguments; returns samples per axis."""
    for key, v in (("width", width), ("height", height)):
        if not isinstance(v, (int, np.integer)) or isinstance(v, bool) or v < 1:
            raise InputError(f"{key} = {v!r}; expected a whole number of pixels >= 1",
                             where=f"key render.{key}")
    if samples not in SAMPLES:
        raise InputError(f"samples = {samples!r}; expected one of 1, 4, 16",
                         where="key render.samples")
    if shading not in SHADING_MODELS:
        raise InputError(f"shading {shading!r}; expected one of {', '.join(SHADING_MODELS)}",
                         where="key render.shading")
    if specular not in SPECULAR_FORMS:
        raise InputError(f"specular {specular!r}; expected one of {', '.join(SPECULAR_FORMS)}",
                         where="key render.specular")
    s = SAMPLES[samples]
    if max(width, height) * s > MAX_SAMPLE_EXTENT:
        raise ResourceError(f"{width}x{height} with {samples} samples is {width * s}x{height * s}"
                            f" samples; at most {MAX_SAMPLE_EXTENT} along an axis")
    return s


def _warn_unsupported(scene: Scene) -> None:
    """Say so when the scene asks for what this version does not draw yet."""
    unused = []
    if any(o.material.texture or (o.back_material and o.back_material.texture)
           for o in scene.objects):
        unused.append("textures")
    if any(li.shadows for li in scene.lights):
        unused.append("shadows")
    if any(any(m.reflective) or any(m.transmissive) for o in scene.objects
           for m in (o.material, o.back_material) if m):
        unused.append("reflection/transmission (ray tracing)")
    if unused:
        warnings.warn(f"{', '.join(unused)} are not drawn by this version's rasterizer; "
                      "the image shows local illumination only", PhongWarning, stacklevel=3)


def render(scene: Scene, width: int | None = None, height: int | None = None,
           shading: str | None = None, specular: str | None = None, samples: int | None = None,
           background=None, cull: bool | None = None, clamp: bool = False,
           progress: Progress | None = None) -> Image:
    """Render `scene` by rasterization; arguments left None come from the scene's settings.

    Parameters
    ----------
    shading : 'constant' | 'flat' | 'gouraud' | 'phong'
    specular : 'blinn' ((N·H)^n, GL's) | 'phong' ((R·V)^n, the lecture's)
    samples : 1, 4 or 16 supersamples per pixel (ordered grid, box filter)
    cull : drop back faces; clamp : clamp lit colours to [0, 1] as GL does
    progress : called with (tiles done, tiles) after each batch of tiles

    Returns
    -------
    Image with rgb (H, W, 3) float32 linear and depth (H, W) float32, top row first.
    """
    st = scene.settings
    width = st.width if width is None else width
    height = st.height if height is None else height
    shading = shading or st.shading
    specular = specular or st.specular
    samples = st.samples if samples is None else samples
    background = st.background if background is None else background
    cull = st.cull if cull is None else cull
    s = check_request(width, height, samples, shading, specular)
    need = estimate_bytes(scene.triangle_count(),
                          sum(o.mesh.positions.shape[0] for o in scene.objects),
                          width, height)
    have = available_bytes()
    if need > have:
        raise ResourceError(f"a {width}x{height} render of {scene.triangle_count()} triangles "
                            f"needs about {need / 2**30:.1f} GiB; {have / 2**30:.1f} GiB free")
    _warn_unsupported(scene)
    ws, hs = width * s, height * s
    view_from_world = scene.camera.view_from_world()
    clip_from_view = scene.camera.clip_from_view(width / height)
    lights = pack_lights(scene.lights, view_from_world)
    model = pack_model(scene.light_model, specular, clamp)
    code = SHADING_MODELS[shading].code

    geo = vertex_stage(scene, view_from_world, clip_from_view)
    colors = prelight(code, geo, lights, model)
    setup = clip_stage(geo.clip, geo.faces, ws, hs, cull=1 if cull else 0)
    bg = np.asarray(background, dtype=np.float32).reshape(3)
    surface = (geo.pos, geo.nrm, geo.faces, geo.face_obj, geo.obj_mat, colors, geo.mats,
               lights, model, bg)
    rgb, depth = tile_stage(setup, surface, code, ws, hs, s, width, height, progress)
    return Image(rgb=rgb, depth=depth)
