"""phong.gl's way into the raster pipeline: a vertex stage per draw, the shared back end per
batch.

A primitive is transformed and lit when it is submitted (GL lights per vertex, with the
state of that moment: `vertex_stage`) and queued; a batch of primitives drawn under the
same raster state goes through the clip, bin and draw stages of `phong.render`
(`phong.raster`) into the context's framebuffer (`draw_batch`): GL_SMOOTH as Gouraud's
`VertexColors`, GL_FLAT as `FaceColors` keyed by each triangle's provoking vertex.
"""

from __future__ import annotations

import numpy as np

from phong._kernels.fragment import FaceColors, VertexColors
from phong._kernels.lighting import TRACK_AMBIENT, TRACK_DIFFUSE, TRACK_EMISSION, TRACK_SPECULAR
from phong._kernels.state import CULL_BACK, CULL_FRONT, DEPTH_ALWAYS
from phong.gl import constants as C
from phong.lighting.points import VertexSurfaces, light_points
from phong.raster.bin import bin_stage
from phong.raster.clip import clip_stage
from phong.raster.state import DEPTH_BITS_24, raster_state
from phong.raster.targets import FramebufferTarget, draw_stage
from phong.raster.vertex import VertexTransform, inverse_upper3, transform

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


def vertex_stage(ctx, positions: np.ndarray, normals: np.ndarray, colors: np.ndarray,
                 materials: tuple | None) -> tuple[np.ndarray, np.ndarray]:
    """Clip coordinates (n, 4) float64 and colours (n, 2, 8) float32 (front/back: primary
    RGBA, secondary RGB, clamped per vertex as GL does) of one primitive's vertices.

    positions : (n, 2..4); normals : (n, 3) or (1, 3); colors : (n, 4) or (1, 4), glColor
    materials : (front rows, back rows), (n, MAT_SIZE) each, where glMaterial changed
        between glBegin and glEnd; None: the context's current materials
    """
    mv = ctx.modelview
    inv = inverse_upper3(mv)
    lighting = ctx.is_enabled(C.GL_LIGHTING)
    scale = 1.0
    if ctx.is_enabled(C.GL_RESCALE_NORMAL) and not ctx.is_enabled(C.GL_NORMALIZE):
        row = float(np.linalg.norm(inv[2, :]))  # GL 2.1 §2.11.3: row 3 of M^-1
        scale = 1.0 / row if row > 0.0 else 1.0
    xf = VertexTransform(view_from_object=mv, normal_matrix=np.ascontiguousarray(inv.T),
                         clip_from_view=ctx.projection, normal_scale=scale,
                         normalize=ctx.is_enabled(C.GL_NORMALIZE))
    colors = _floats(colors).reshape(-1, 4)
    v = transform(_floats(positions), _floats(normals).reshape(-1, 3), xf)
    n = positions.shape[0]
    if not lighting:  # the current colour, clamped, on both sides
        lit = np.zeros((n, 2, 8), dtype=np.float32)
        lit[:, :, :4] = np.clip(colors, 0.0, 1.0)[:, None, :]
        return v.clip, lit
    lm = ctx.light_model
    lights, model = ctx.lighting_rows()
    # one-sided lighting leaves the back colours unwritten: the batch key's two_side is off,
    # so the fragment stage never reads them
    lit = light_points(v.view_pos, v.view_nrm, surfaces(ctx, colors, n, materials), lights,
                       model, two_sided=lm.two_side, normalize=False, clamp=True)
    return v.clip, lit


def surfaces(ctx, colors: np.ndarray, n: int, materials: tuple | None) -> VertexSurfaces:
    """Each vertex's material rows (front, back) and GL_COLOR_MATERIAL's tracking."""
    if materials is None:
        mats = np.stack([ctx.material[0].pack(), ctx.material[1].pack()])
        rows = np.array([[0], [1]], dtype=np.int32)
    else:
        mats = np.concatenate(materials)
        rows = np.stack([np.arange(n, dtype=np.int32), np.arange(n, 2 * n, dtype=np.int32)])
    tracking = np.zeros(2, dtype=np.int32)
    if ctx.is_enabled(C.GL_COLOR_MATERIAL):
        bits = TRACKING[ctx.color_material_mode]
        face = ctx.color_material_face
        tracking[0] = bits if face in (int(C.GL_FRONT), int(C.GL_FRONT_AND_BACK)) else 0
        tracking[1] = bits if face in (int(C.GL_BACK), int(C.GL_FRONT_AND_BACK)) else 0
    return VertexSurfaces(mats=np.ascontiguousarray(mats, dtype=np.float32), rows=rows,
                          colors=np.ascontiguousarray(colors, dtype=np.float32),
                          tracking=tracking)


def batch_key(ctx) -> tuple:
    """The state a batch of primitives shares: what the raster state and fragment code are
    made of. A change of key flushes the batch."""
    return (ctx.is_enabled(C.GL_CULL_FACE) and ctx.cull_face_mode, ctx.front_face,
            ctx.is_enabled(C.GL_DEPTH_TEST), ctx.depth_func, ctx.depth_mask, ctx.viewport,
            ctx.is_enabled(C.GL_LIGHTING) and ctx.light_model.two_side,
            ctx.shade_model == int(C.GL_FLAT),
            ctx.scissor if ctx.is_enabled(C.GL_SCISSOR_TEST) else None, ctx.depth_range,
            # phong.gl fills every polygon (glPolygonMode warns), so GL_POLYGON_OFFSET_FILL
            # is the offset that applies
            ctx.polygon_offset if ctx.is_enabled(C.GL_POLYGON_OFFSET_FILL) else (0.0, 0.0))


def draw_batch(ctx, parts: list, key: tuple) -> None:
    """Rasterize queued primitives [(clip, colors, faces, provoking), ...] drawn under
    `key` into the context's framebuffer."""
    (cull_mode, front_face, depth_test, depth_func, depth_mask, viewport, two_side, flat,
     scissor, depth_range, offset) = key
    if len(parts) == 1:
        clip, colors, faces, provoking = parts[0]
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
               FramebufferTarget(color=ctx.color, depth=ctx.depth))
