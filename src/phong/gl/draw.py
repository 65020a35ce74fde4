"""phong.gl's way into the raster pipeline: a vertex stage per draw, the shared back end per
batch.

A primitive is transformed and lit with the state of the moment it is submitted (GL lights
per vertex): at once (`vertex_stage`), or, for a small untextured draw, when its batch draws,
together with the draws lit alike beside it (`VertexJob`, `vertex_jobs`: bit for bit the same
colours, one kernel call for many draws); a batch of primitives drawn under the
same raster state goes through the clip, bin and draw stages of `phong.render`
(`phong.raster`) into the context's framebuffer (`draw_batch`): GL_SMOOTH as Gouraud's
`VertexColors`, GL_FLAT as `FaceColors` keyed by each triangle's provoking vertex. A
textured draw carries its texture coordinates and what it samples (`phong.gl.textures`);
a batch with any becomes one `SurfaceMaps` (`batch_maps`), one material row per texture
state, for the fragment stage's GL texture environment (a cube map's row marked by
ENV_CUBE_MAP, its six faces six texture entries, `_kernels/cube_texture.py`).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from phong._kernels.fragment import FaceColors, VertexColors
from phong._kernels.lighting import TRACK_AMBIENT, TRACK_DIFFUSE, TRACK_EMISSION, TRACK_SPECULAR
from phong._kernels.state import CULL_BACK, CULL_FRONT, DEPTH_ALWAYS
from phong._kernels.surface_maps import ENV_CUBE_MAP, MAP_DIFFUSE, MAP_KINDS, SurfaceMaps
from phong.gl import constants as C
from phong.gl.texcoords import texture_coords
from phong.gl.textures import draw_state
from phong.lighting.points import VertexSurfaces, light_points
from phong.raster.bin import bin_stage
from phong.raster.clip import clip_stage
from phong.raster.state import DEPTH_BITS_24, raster_state
from phong.raster.targets import FramebufferTarget, draw_stage
from phong.raster.vertex import (
    VertexOutput,
    VertexTransform,
    inverse_upper3,
    transform,
    transform_into,
)
from phong.texture.atlas import pack_textures

TRACKING = {int(C.GL_AMBIENT): TRACK_AMBIENT, int(C.GL_DIFFUSE): TRACK_DIFFUSE,
            int(C.GL_AMBIENT_AND_DIFFUSE): TRACK_AMBIENT | TRACK_DIFFUSE,
            int(C.GL_SPECULAR): TRACK_SPECULAR, int(C.GL_EMISSION): TRACK_EMISSION}
CULL = {int(C.GL_BACK): CULL_BACK, int(C.GL_FRONT): CULL_FRONT,
        int(C.GL_FRONT_AND_BACK): CULL_BACK | CULL_FRONT}


def _floats(a) -> np.ndarray:
    """A C-contiguous float32 or float64 array, converting only what needs it."""
    a = np.asarray(a)
    if a.dtype not in (np.float32, np.float64):
        a = a.astype(np.float64)
    return np.ascontiguousarray(a)


class VertexLighting(NamedTuple):
    """What GL's per-vertex lighting reads from the context at a draw (`vertex_lighting`):
    the enabled lights and the light-model row (`Context.lighting_rows`), two-sided
    lighting, and GL_COLOR_MATERIAL's (2, 1) TRACK_* bits per side."""

    lights: np.ndarray
    model: np.ndarray
    two_side: bool
    tracking: np.ndarray


class VertexJob(NamedTuple):
    """One draw's vertices with the state they are transformed and lit with, kept until its
    batch draws (`vertex_jobs`): consecutive draws lit alike are lit by one kernel call.

    positions : (n, 2..4), normals : (n or 1, 3), colors : (n or 1, 4), float32 or float64,
        C-contiguous, the context's own (copies of client memory)
    xf : `VertexTransform` (`vertex_transform`); front, back : the `MaterialState`s of the
        draw; materials : per-vertex (front rows, back rows) (glMaterial between glBegin and
        glEnd) or None
    """

    positions: np.ndarray
    normals: np.ndarray
    colors: np.ndarray
    xf: VertexTransform
    front: object
    back: object
    materials: tuple | None


def vertex_transform(ctx) -> VertexTransform:
    """The modelview and projection of a draw as a `VertexTransform` (normals by the inverse
    transpose, GL_RESCALE_NORMAL's factor, GL_NORMALIZE), made again only when one of them
    changed: matrices change by replacement, never in place (`phong.gl.api.matrices`)."""
    mv, proj = ctx.modelview, ctx.projection
    rescale = ctx.is_enabled(C.GL_RESCALE_NORMAL)
    normalize = ctx.is_enabled(C.GL_NORMALIZE)
    cached = ctx._vertex_transform
    if cached is not None and cached[0] is mv and cached[1] is proj and \
            cached[2] == (rescale, normalize):
        return cached[3]
    inv = inverse_upper3(mv)
    scale = 1.0
    if rescale and not normalize:
        row = float(np.linalg.norm(inv[2, :]))  # GL 2.1 §2.11.3: row 3 of M^-1
        scale = 1.0 / row if row > 0.0 else 1.0
    xf = VertexTransform(view_from_object=mv, normal_matrix=np.ascontiguousarray(inv.T),
                         clip_from_view=proj, normal_scale=scale, normalize=normalize)
    ctx._vertex_transform = (mv, proj, (rescale, normalize), xf)
    return xf


def vertex_lighting(ctx) -> VertexLighting | None:
    """The `VertexLighting` of a draw, None when GL_LIGHTING is off: the same object while
    nothing it holds changed, which is what lets draws share one lighting call."""
    if not ctx.is_enabled(C.GL_LIGHTING):
        return None
    rows = ctx.lighting_rows()
    tracked = ctx.is_enabled(C.GL_COLOR_MATERIAL)
    key = (ctx.light_model.two_side, tracked, ctx.color_material_mode, ctx.color_material_face)
    cached = ctx._vertex_lighting
    if cached is not None and cached[0] is rows and cached[1] == key:
        return cached[2]
    tracking = np.zeros((2, 1), dtype=np.int32)
    if tracked:
        bits = TRACKING[ctx.color_material_mode]
        face = ctx.color_material_face
        tracking[0, 0] = bits if face in (int(C.GL_FRONT), int(C.GL_FRONT_AND_BACK)) else 0
        tracking[1, 0] = bits if face in (int(C.GL_BACK), int(C.GL_FRONT_AND_BACK)) else 0
    light = VertexLighting(rows[0], rows[1], bool(ctx.light_model.two_side), tracking)
    ctx._vertex_lighting = (rows, key, light)
    return light


def vertex_stage(ctx, positions: np.ndarray, normals: np.ndarray, colors: np.ndarray,
                 materials: tuple | None, texcoords: np.ndarray | None = None) -> tuple:
    """Clip coordinates (n, 4) float64, colours (n, 2, 8) float32 (front/back: primary
    RGBA, secondary RGB, clamped per vertex as GL does) and texturing of one primitive's
    vertices: (n, 2) float32 texture coordinates and (Texture, Sampler, ENV_*), or for a
    cube map (n, 3) (s, t, r) and (CubeFaces, Sampler, ENV_* | ENV_CUBE_MAP); None and None
    when texturing is off (`phong.gl.textures.draw_state`).

    positions : (n, 2..4); normals : (n, 3) or (1, 3); colors : (n, 4) or (1, 4), glColor
    materials : (front rows, back rows), (n, MAT_SIZE) each, where glMaterial changed
        between glBegin and glEnd; None: the context's current materials
    texcoords : (n, 4) or (1, 4) glTexCoord's (s, t, r, q); None: the current ones
    """
    job = vertex_job(ctx, positions, normals, colors, materials)
    v = transform(job.positions, job.normals, job.xf)
    tex = draw_state(ctx)
    uv = None
    if tex is not None:
        stqr = np.array([ctx.current_texcoord]) if texcoords is None else texcoords
        uv = texture_coords(ctx, job.positions, v.view_nrm, stqr,
                            cube=bool(tex[2] & ENV_CUBE_MAP))
    return v.clip, _light_jobs(vertex_lighting(ctx), [job], v), uv, tex


def vertex_job(ctx, positions: np.ndarray, normals: np.ndarray, colors: np.ndarray,
               materials: tuple | None) -> VertexJob:
    """A draw's `VertexJob` with the context's transform and materials now."""
    return VertexJob(_floats(positions), _floats(normals).reshape(-1, 3),
                     _floats(colors).reshape(-1, 4), vertex_transform(ctx),
                     ctx.material[0], ctx.material[1], materials)


def vertex_jobs(light: VertexLighting | None, jobs: list) -> tuple[np.ndarray, np.ndarray]:
    """(clip (N, 4) float64, colours (N, 2, 8) float32) of the jobs' vertices one after the
    other, as `vertex_stage` gives them one draw at a time (bit for bit: each vertex is
    transformed and lit alone): one transform call per job, into one output, and one
    lighting call for all (the materials as rows of one table)."""
    n = sum(j.positions.shape[0] for j in jobs)
    out = VertexOutput(view_pos=np.empty((n, 3), dtype=np.float32),
                       view_nrm=np.empty((n, 3), dtype=np.float32),
                       clip=np.empty((n, 4), dtype=np.float64))
    base = 0
    with np.errstate(all="ignore"):  # as compiled: IEEE results, overflow to inf, no warning
        for j in jobs:
            transform_into(j.positions, j.normals, j.xf, out, base)
            base += j.positions.shape[0]
    return out.clip, _light_jobs(light, jobs, out)


def vertex_job_runs(items: list) -> tuple[np.ndarray, np.ndarray]:
    """`vertex_jobs` for [(VertexLighting or None, VertexJob), ...] in order: each run of
    consecutive jobs with the same lighting state (the same object) lit by one call, the
    outputs one after the other."""
    clips, lits = [], []
    start = 0
    while start < len(items):
        light = items[start][0]
        end = start + 1
        while end < len(items) and items[end][0] is light:
            end += 1
        clip, lit = vertex_jobs(light, [job for _, job in items[start:end]])
        clips.append(clip)
        lits.append(lit)
        start = end
    if len(clips) == 1:
        return clips[0], lits[0]
    return np.concatenate(clips), np.concatenate(lits)


def _per_vertex(arrays: list, counts: list, width: int) -> np.ndarray:
    """(N, width) float32: each job's rows, a single row repeated for its vertices."""
    if len(arrays) == 1:
        return np.ascontiguousarray(arrays[0], dtype=np.float32)
    out = np.empty((sum(counts), width), dtype=np.float32)
    base = 0
    for a, k in zip(arrays, counts, strict=True):
        out[base:base + k] = a
        base += k
    return out


def _light_jobs(light: VertexLighting | None, jobs: list, v: VertexOutput) -> np.ndarray:
    """The (N, 2, 8) colours of the jobs' transformed vertices `v`: GL's lighting with the
    material and colour each draw had, or with lighting off the colour, clamped, on both
    sides."""
    counts = [j.positions.shape[0] for j in jobs]
    if light is None:
        lit = np.zeros((sum(counts), 2, 8), dtype=np.float32)
        lit[:, :, :4] = np.clip(_per_vertex([j.colors for j in jobs], counts, 4),
                                0.0, 1.0)[:, None, :]
        return lit
    # one-sided lighting leaves the back colours unwritten: the batch key's two_side is off,
    # so the fragment stage never reads them
    colors = (_per_vertex([j.colors for j in jobs], counts, 4) if light.tracking.any() else
              np.ones((1, 4), dtype=np.float32))  # read only where colour material tracks
    first = jobs[0]
    if first.materials is None and all(j.materials is None and j.front is first.front
                                       and j.back is first.back for j in jobs):
        mats = np.stack([first.front.pack(), first.back.pack()])
        rows = np.array([[0], [1]], dtype=np.int32)
    else:  # a table of the jobs' materials, each vertex pointing at its own rows
        index: dict = {}
        pairs: list = []  # (row, front, back) of each distinct pair of material states
        own = []  # (first vertex, first row, rows (front, back)) of per-vertex materials
        size = 0
        job_rows = np.empty((2, len(jobs)), dtype=np.int32)
        vertex = 0
        for i, (j, k) in enumerate(zip(jobs, counts, strict=True)):
            if j.materials is None:
                pair = (id(j.front), id(j.back))
                at = index.get(pair)
                if at is None:
                    at = index[pair] = size
                    pairs.append((at, j.front, j.back))
                    size += 2
                job_rows[0, i] = at
                job_rows[1, i] = at + 1
            else:
                own.append((vertex, size, j.materials))
                size += 2 * k
            vertex += k
        mats = np.empty((size, first.front.pack().shape[0]), dtype=np.float32)
        for at, front, back in pairs:
            mats[at] = front.pack()
            mats[at + 1] = back.pack()
        rows = np.repeat(job_rows, counts, axis=1)
        for start, at, (front_rows, back_rows) in own:
            k = front_rows.shape[0]
            mats[at:at + k] = front_rows
            mats[at + k:at + 2 * k] = back_rows
            rows[0, start:start + k] = np.arange(at, at + k, dtype=np.int32)
            rows[1, start:start + k] = np.arange(at + k, at + 2 * k, dtype=np.int32)
    surf = VertexSurfaces(mats=np.ascontiguousarray(mats, dtype=np.float32), rows=rows,
                          colors=colors, tracking=light.tracking)
    return light_points(v.view_pos, v.view_nrm, surf, light.lights, light.model,
                        two_sided=light.two_side, normalize=False, clamp=True)


def batch_key(ctx, primitive: bool = False) -> tuple:
    """The state a batch of primitives shares: what the raster state and fragment code are
    made of. A change of key flushes the batch. primitive: the quadrilaterals of points and
    lines (`phong.gl.lines`), which are never culled, take the front colours (GL 2.1
    §2.14.1), carry their colours per corner (smooth, their GL_FLAT colour already chosen)
    and their polygon offset in their depth."""
    depth = (ctx.is_enabled(C.GL_DEPTH_TEST), ctx.depth_func, ctx.depth_mask, ctx.viewport)
    scissor = ctx.scissor if ctx.is_enabled(C.GL_SCISSOR_TEST) else None
    if primitive:
        return (0, ctx.front_face, *depth, False, False, scissor, ctx.depth_range, (0.0, 0.0))
    return (ctx.is_enabled(C.GL_CULL_FACE) and ctx.cull_face_mode, ctx.front_face, *depth,
            ctx.is_enabled(C.GL_LIGHTING) and ctx.light_model.two_side,
            ctx.shade_model == int(C.GL_FLAT), scissor, ctx.depth_range,
            ctx.polygon_offset if ctx.is_enabled(C.GL_POLYGON_OFFSET_FILL) else (0.0, 0.0))


def batch_maps(parts: list, faces: np.ndarray, height: int = 1) -> SurfaceMaps | None:
    """The `SurfaceMaps` of a batch's textured parts, None when no part is textured.

    Each part is one "object" of the maps; each distinct (Texture, Sampler, ENV_*, env
    colour) one material row (row 0: untextured, no map), on both sides; the env colour
    (GL_TEXTURE_ENV_COLOR, None but for GL_BLEND's rows) goes to mat_env_color, which is
    (0, 4) when no row blends. A cube map's six faces are six consecutive texture entries
    (+X, -X, +Y, -Y, +Z, -Z), the row's entry the first. The
    uvs are (V, 2), or (V, 3) when a part samples a cube map (its (s, t, r); the third
    column 0 for the others), so that 2D sampling reads them as before. faces : (F, 3)
    int32 the batch's triangles, indexing its vertices as the parts follow one another.
    height: the framebuffer's rows; lod_bias is [0, height], its second element asking for
    llvmpipe's level of detail per 2x2 quad (`phong._kernels.quad_lod`: quads align to
    llvmpipe's top-down rows, so the framebuffer's height places them).
    """
    if all(p[5] is None for p in parts):
        return None
    columns = 3 if any(p[5] is not None and p[5][2] & ENV_CUBE_MAP for p in parts) else 2
    entries: list = []  # (Texture, Sampler) per texture entry
    entry_of: dict = {}
    rows: dict = {None: 0}
    row_entry, row_env, row_color = [-1], [0], [(0.0, 0.0, 0.0, 0.0)]
    uvs, obj_row, counts = [], [], []
    for clip, _, part_faces, _, uv, tex in parts:
        n = clip.shape[0]
        if uv is None or uv.shape[1] != columns:
            padded = np.zeros((n, columns), np.float32)
            if uv is not None:
                padded[:, :uv.shape[1]] = uv
            uv = padded
        uvs.append(uv)
        counts.append(part_faces.shape[0])
        env_color = tex[3] if tex is not None and len(tex) > 3 else None
        key = None if tex is None else (id(tex[0]), tex[1], tex[2], env_color)
        if key not in rows:
            pair = (id(tex[0]), tex[1])
            if pair not in entry_of:
                entry_of[pair] = len(entries)
                faces_of = tex[0].faces if tex[2] & ENV_CUBE_MAP else (tex[0],)
                entries.extend((face, tex[1]) for face in faces_of)
            rows[key] = len(row_entry)
            row_entry.append(entry_of[pair])
            row_env.append(tex[2])
            row_color.append((0.0, 0.0, 0.0, 0.0) if env_color is None else env_color)
        obj_row.append(rows[key])
    blending = any(key is not None and key[3] is not None for key in rows)
    env_colors = np.array(row_color if blending else [], dtype=np.float32).reshape(-1, 4)
    mat_maps = np.full((len(row_entry), MAP_KINDS), -1, dtype=np.int32)
    mat_maps[:, MAP_DIFFUSE] = row_entry
    obj = np.array(obj_row, dtype=np.int32)
    face_obj = np.repeat(np.arange(len(parts), dtype=np.int32), counts)
    return SurfaceMaps(faces, np.ascontiguousarray(np.concatenate(uvs), dtype=np.float32),
                       face_obj, np.ascontiguousarray(np.stack([obj, obj], axis=1)),
                       mat_maps, np.array(row_env, dtype=np.int32),
                       np.array([0.0, max(int(height), 1)], dtype=np.float32),
                       *pack_textures(entries), mat_env_color=env_colors)


def draw_batch(ctx, parts: list, key: tuple) -> None:
    """Rasterize queued primitives [(clip, colors, faces, provoking, uv, texture), ...]
    drawn under `key` into the context's framebuffer."""
    (cull_mode, front_face, depth_test, depth_func, depth_mask, viewport, two_side, flat,
     scissor, depth_range, offset) = key
    if len(parts) == 1:
        clip, colors, faces, provoking = parts[0][:4]
    else:
        offsets = np.cumsum([0] + [p[0].shape[0] for p in parts])[:-1]
        clip = np.concatenate([p[0] for p in parts])
        colors = np.concatenate([p[1] for p in parts])
        faces = np.concatenate([p[2] + o for p, o in zip(parts, offsets, strict=True)])
        provoking = np.concatenate([p[3] + o for p, o in zip(parts, offsets, strict=True)])
    clip = np.ascontiguousarray(clip, dtype=np.float64)
    colors = np.ascontiguousarray(colors, dtype=np.float32)
    faces = np.ascontiguousarray(faces, dtype=np.int32)
    state = raster_state(ctx.width, ctx.height, viewport=viewport,
                         cull=CULL[cull_mode] if cull_mode else 0,
                         front_ccw=front_face == int(C.GL_CCW),
                         depth_func=(depth_func - int(C.GL_NEVER)) if depth_test else DEPTH_ALWAYS,
                         depth_write=bool(depth_test and depth_mask), depth_quant=DEPTH_BITS_24,
                         two_side=bool(two_side), clamp=True, scissor=scissor,
                         depth_range=depth_range, polygon_offset=offset)
    inputs = (FaceColors(key=np.ascontiguousarray(provoking, dtype=np.int32), colors=colors)
              if flat else VertexColors(faces=faces, colors=colors))
    setup = clip_stage(clip, faces, state)
    draw_stage(setup, bin_stage(setup, ctx.width, ctx.height), state, inputs,
               FramebufferTarget(color=ctx.color, depth=ctx.depth),
               maps=batch_maps(parts, faces, ctx.height))
