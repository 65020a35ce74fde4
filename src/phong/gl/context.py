"""An offscreen OpenGL 1.x context: its state, its framebuffer, and the way to draw.

Geometry is lit per vertex (GL's fixed-function lighting is per vertex) with the state of
the moment it is submitted, transformed to clip space, and queued; a small untextured draw
keeps its vertices and that state until the batch draws, so that a frame's many small draws
are lit by a few kernel calls (`Context._defer`). The queue goes to the compiled rasterizer
as one batch when something that affects rasterization changes (culling, the depth test,
the viewport), when the framebuffer is cleared, or when pixels are read.
"""

from __future__ import annotations

import numbers

import numpy as np

from phong.errors import InputError, PhongError
from phong.gl import constants as C
from phong.gl import draw, lines
from phong.gl.assembly import edge_flags, triangulate
from phong.gl.state import (
    MAX_LIGHTS,
    MAX_MODELVIEW_STACK_DEPTH,
    MAX_PROJECTION_STACK_DEPTH,
    MAX_TEXTURE_STACK_DEPTH,
    MAX_VIEWPORT_DIMS,
    ClientArray,
    LightModelState,
    LightState,
    MaterialState,
)
from phong.gl.textures import TextureNames, TextureUnit
from phong.image import Image
from phong.lighting.layout import model_row, stack_lights
from phong.raster.request import require_memory

_current: Context | None = None
_LINE_OR_POINT = (*lines.LINE_MODES, int(C.GL_POINTS))
_FILLED = (int(C.GL_FILL), int(C.GL_FILL))
# colour and depth (4 + 4), the image read back (12) and a frame's working buffers (8)
CONTEXT_BYTES_PER_PIXEL = 28
# queued vertices that make a batch draw before the next glFlush: big enough that classic
# programs draw in a few batches, small enough that queueing is not what runs out of memory
BATCH_VERTICES = 1 << 20
# draws of fewer vertices are lit with the draws beside them when their batch draws
# (`Context._defer`); bigger ones fill the parallel kernels alone
DEFER_BELOW = 4096

# GL_COLOR_MATERIAL: glColorMaterial's face -> material sides, mode -> material colours
_TRACKED_SIDES = {int(C.GL_FRONT): (0,), int(C.GL_BACK): (1,), int(C.GL_FRONT_AND_BACK): (0, 1)}
_TRACKED_FIELDS = {int(C.GL_AMBIENT): ("ambient",), int(C.GL_DIFFUSE): ("diffuse",),
                   int(C.GL_AMBIENT_AND_DIFFUSE): ("ambient", "diffuse"),
                   int(C.GL_SPECULAR): ("specular",), int(C.GL_EMISSION): ("emission",)}


def _light_pending(pending: list) -> None:
    """Transform and light the pending primitives' deferred vertices (`Context._pend`'s
    job), each run of them lit alike at once, and give each its clip and lit arrays."""
    waiting = [r for r in pending if r[11] is not None]
    if not waiting:
        return
    clip, lit = draw.vertex_job_runs([r[11] for r in waiting])
    base = 0
    for r in waiting:
        n = r[11][1].positions.shape[0]
        r[1], r[2], r[11] = clip[base:base + n], lit[base:base + n], None
        base += n


class _Deferred:
    """A place in a batch holding draws whose vertices are not yet transformed and lit
    (`Context._defer`): [(VertexLighting, VertexJob, faces, provoking), ...]."""

    __slots__ = ("draws",)

    def __init__(self) -> None:
        self.draws: list = []


class GLError(PhongError):
    """Raised in strict mode at the call that set a GL error flag."""

    def __init__(self, code: int, call: str, why: str):
        self.code, self.call = code, call
        super().__init__(f"{call}: {C.name_of(code)}: {why}")


class GLArgumentError(PhongError, TypeError):
    """A GL command called with the wrong number or kind of arguments (where PyOpenGL's
    ctypes layer raises ArgumentError): raised at the call, strict or not."""


def current() -> Context:
    if _current is None:
        raise PhongError("no current phong.gl context; create one first: gl.Context(w, h)")
    return _current


class Context:
    """An offscreen RGBA8 colour buffer and 24-bit depth buffer with GL 1.x state.

    Parameters
    ----------
    width, height : framebuffer size in pixels
    strict : raise `GLError` at the call that sets a GL error, instead of only recording
        it for glGetError (for students who want the line)
    """

    def __init__(self, width: int, height: int, strict: bool = False):
        if not all(isinstance(v, numbers.Integral) and not isinstance(v, bool) and v > 0
                   for v in (width, height)):
            raise InputError(f"context size {width!r}x{height!r}; expected whole numbers >= 1",
                             where="gl.Context")
        width, height = int(width), int(height)
        if max(width, height) > MAX_VIEWPORT_DIMS:
            raise InputError(f"context size {width}x{height}; at most {MAX_VIEWPORT_DIMS} "
                             "pixels along an axis (GL_MAX_VIEWPORT_DIMS, as Mesa)",
                             where="gl.Context")
        require_memory(width * height * CONTEXT_BYTES_PER_PIXEL,
                       f"gl.Context({width}, {height})")
        self.width, self.height, self.strict = width, height, strict
        self.color = np.zeros((height, width, 4), dtype=np.uint8)  # bottom row first
        self.depth = np.ones((height, width), dtype=np.float32)
        self.error_flag = 0
        self.enabled: set[int] = {int(C.GL_DITHER), int(C.GL_MULTISAMPLE)}
        self.lights = [LightState.default(i) for i in range(MAX_LIGHTS)]
        self._material = [MaterialState(), MaterialState()]  # front, back (`material`)
        self._tracked: tuple | None = None  # a glColor's tracking not yet applied
        self.light_model = LightModelState()
        self._lighting: tuple | None = None  # packed lights and light model, until changed
        self.color_material_face = int(C.GL_FRONT_AND_BACK)
        self.color_material_mode = int(C.GL_AMBIENT_AND_DIFFUSE)
        self.shade_model = int(C.GL_SMOOTH)
        self.cull_face_mode = int(C.GL_BACK)
        self.front_face = int(C.GL_CCW)
        self.depth_func = int(C.GL_LESS)
        self.depth_mask = True
        self.clear_color = np.zeros(4)
        self.clear_depth = 1.0
        self.viewport = (0, 0, width, height)
        self.scissor = (0, 0, width, height)  # glScissor's box
        self.depth_range = (0.0, 1.0)  # glDepthRange's near, far
        self.polygon_offset = (0.0, 0.0)  # glPolygonOffset's factor, units
        self.polygon_mode = _FILLED  # glPolygonMode's front, back
        self.line_width = 1.0  # glLineWidth's (drawn clamped to llvmpipe's [1, 255])
        self.point_size = 1.0  # glPointSize's (likewise)
        self.line_stipple = (1, 0xFFFF)  # glLineStipple's factor (1..256), pattern
        self.other: dict = {}  # state kept for queries and stacks only (glClipPlane, names)
        self.warned: set[str] = set()  # the commands that warned in this context (once each)
        self.matrix_mode = int(C.GL_MODELVIEW)
        self.stacks = {int(C.GL_MODELVIEW): [np.eye(4)], int(C.GL_PROJECTION): [np.eye(4)],
                       int(C.GL_TEXTURE): [np.eye(4)]}
        self.stack_limits = {int(C.GL_MODELVIEW): MAX_MODELVIEW_STACK_DEPTH,
                             int(C.GL_PROJECTION): MAX_PROJECTION_STACK_DEPTH,
                             int(C.GL_TEXTURE): MAX_TEXTURE_STACK_DEPTH}
        self.current_color = (1.0, 1.0, 1.0, 1.0)  # tuples: glColor/glNormal stay cheap
        self.current_normal = (0.0, 0.0, 1.0)
        self.current_texcoord = (0.0, 0.0, 0.0, 1.0)  # (s, t, r, q)
        self.begin_attributes: tuple = ()  # glBegin's current attributes (GL_COMPILE lists)
        self.textures = TextureNames()
        self.texture_unit = TextureUnit()
        # glPixelStore's unpack state: alignment, row length, skip pixels, skip rows
        self.unpack = {int(C.GL_UNPACK_ALIGNMENT): 4, int(C.GL_UNPACK_ROW_LENGTH): 0,
                       int(C.GL_UNPACK_SKIP_PIXELS): 0, int(C.GL_UNPACK_SKIP_ROWS): 0}
        self.begin_mode: int | None = None
        self.begin_data: list | None = None  # one tuple per glVertex
        self.begin_marks: list = []  # (first vertex, front, back) material changes
        self.begin_list_mark: int | None = None  # the list's length at glBegin (compiling)
        self.begin_list_calls: dict[int, int] = {}  # list entry -> vertex (`command`)
        self.arrays = {int(C.GL_VERTEX_ARRAY): ClientArray(size=4),
                       int(C.GL_NORMAL_ARRAY): ClientArray(size=3),
                       int(C.GL_COLOR_ARRAY): ClientArray(size=4),
                       int(C.GL_TEXTURE_COORD_ARRAY): ClientArray(size=4)}
        self.lists: dict[int, list] = {}  # compiled display lists, by name
        self.reserved_lists: list[tuple[int, int]] = []  # glGenLists' [first, end) blocks
        self.list_base = 0
        self.max_list_name = 0  # the largest name ever used (glGenLists looks past it)
        self.compiling: tuple[int, int] | None = None  # (list, mode)
        self.list_depth = 0
        self._batch: list = []
        self._pending: list = []  # points and segments not yet made quadrilaterals (_pend)
        self._batch_key: tuple | None = None
        self._batch_vertices = 0
        self._deferred = False  # the batch holds `_Deferred` parts (`_defer`)
        self._vertex_transform: tuple | None = None  # draw.vertex_transform's last
        self._vertex_lighting: tuple | None = None  # draw.vertex_lighting's last
        self.make_current()

    # ------------------------------------------------------------------ basics
    def make_current(self) -> Context:
        global _current
        _current = self
        return self

    def error(self, code: int, call: str, why: str) -> None:
        """Record a GL error (the first one sticks until glGetError), or raise if strict."""
        if self.strict:
            raise GLError(code, call, why)
        if self.error_flag == 0:
            self.error_flag = int(code)

    @property
    def matrix(self) -> np.ndarray:
        return self.stacks[self.matrix_mode][-1]

    @matrix.setter
    def matrix(self, m: np.ndarray) -> None:
        self.stacks[self.matrix_mode][-1] = m

    @property
    def modelview(self) -> np.ndarray:
        return self.stacks[int(C.GL_MODELVIEW)][-1]

    @property
    def projection(self) -> np.ndarray:
        return self.stacks[int(C.GL_PROJECTION)][-1]

    def is_enabled(self, cap: int) -> bool:
        return int(cap) in self.enabled

    def lighting_rows(self) -> tuple[np.ndarray, np.ndarray]:
        """The enabled lights (L, LIGHT_SIZE) and the light-model row, packed once until a
        glLight, glLightModel or glEnable/glDisable of a light changes them."""
        if self._lighting is None:
            lm = self.light_model
            self._lighting = (stack_lights([li.pack() for li in self.lights if li.enabled]),
                              model_row(lm.ambient, lm.local_viewer, lm.separate_specular))
        return self._lighting

    def lighting_changed(self) -> None:
        self._lighting = None

    # ------------------------------------------------------------------ geometry
    def submit(self, mode: int, positions: np.ndarray, normals: np.ndarray,
               colors: np.ndarray, indices: np.ndarray | None = None,
               indexed: bool = False, materials: tuple | None = None,
               texcoords: np.ndarray | None = None,
               triangles: tuple[np.ndarray, np.ndarray] | None = None) -> None:
        """Light, transform and queue one primitive of `mode`. Primitives of fewer than
        DEFER_BELOW vertices keep the arrays until their batch draws (`_defer`): callers
        pass arrays that nothing changes (copies of client memory).

        positions : (n, 2..4) object coordinates; normals : (n, 3) and colors : (n, 4)
            (the current colour, glColor) per vertex, or one row for all
        indices : the vertex order (glDrawElements), or None for 0 .. n-1
        indexed : drawn through an index list (glDrawElements, display lists), which
            changes how llvmpipe splits quads
        materials : per-vertex material rows (glMaterial between glBegin and glEnd), see
            geometry._per_vertex_materials
        texcoords : (n, 4) or (1, 4) (s, t, r, q) per vertex; None: the current ones
        triangles : (faces (F, 3), provoking (F,)) int32, the triangles already made of several
            primitives' vertices (`phong.gl.shapes`' merged draw calls); mode is not used
        """
        split_13 = indexed or self.shade_model == int(C.GL_FLAT)
        if triangles is None and mode in _LINE_OR_POINT:
            return self._submit_lines(mode, positions, normals, colors, indices, materials,
                                      texcoords)
        unfilled = self.polygon_mode != _FILLED
        flags = None
        if triangles is not None:
            faces, provoking = triangles
            if unfilled:
                flags = np.ones(faces.shape, dtype=bool)
        elif indices is not None and mode == int(C.GL_TRIANGLES) and not unfilled:
            faces = indices[:indices.shape[0] // 3 * 3].reshape(-1, 3).astype(np.int32)
            provoking = faces[:, 2].copy()
        else:
            n = positions.shape[0] if indices is None else indices.shape[0]
            faces, provoking = triangulate(mode, n, split_13)
            if unfilled:
                flags = edge_flags(mode, n, split_13)
            if indices is not None:
                faces = indices[faces].astype(np.int32)
                provoking = indices[provoking].astype(np.int32)
        if faces.shape[0] == 0:
            return
        if flags is None and positions.shape[0] < DEFER_BELOW and draw.draw_state(self) is None:
            return self._defer(positions, normals, colors, materials, faces, provoking)
        clip, lit, uv, texture = draw.vertex_stage(self, positions, normals, colors, materials,
                                                   texcoords)
        if flags is not None:
            return self._submit_unfilled(faces, provoking, flags, clip, lit, uv, texture)
        self._queue(draw.batch_key(self), clip, lit, faces, provoking, uv, texture)

    def _defer(self, positions, normals, colors, materials, faces, provoking) -> None:
        """Queue a small untextured draw's triangles with its vertices as they are and the
        state they are lit with (`draw.VertexJob`): the batch's deferred draws go through
        the vertex stage together when it draws (`_resolve_deferred`), one lighting call
        for each run of draws lit alike (a frame's many small glDrawElements strips or
        glBegin/glEnd blocks, whatever their materials and matrices), not one each. The
        draw holds its place in the batch (a `_Deferred` part), so drawing order is kept."""
        key = draw.batch_key(self)
        if self._pending:
            self._resolve_pending()
        if key != self._batch_key:
            self.flush()
            self._batch_key = key
        job = draw.vertex_job(self, positions, normals, colors, materials)
        if not self._batch or not isinstance(self._batch[-1], _Deferred):
            self._batch.append(_Deferred())
        self._batch[-1].draws.append((draw.vertex_lighting(self), job, faces, provoking))
        self._deferred = True
        self._batch_vertices += positions.shape[0]
        if self._batch_vertices > BATCH_VERTICES:
            self.flush()

    def _resolve_deferred(self) -> None:
        """The batch's deferred draws (`_defer`) transformed and lit, each run of draws
        with the same lighting state at once (`draw.vertex_jobs`); each `_Deferred` part
        of the batch becomes the triangles of its draws."""
        self._deferred = False
        slots = [i for i, part in enumerate(self._batch) if isinstance(part, _Deferred)]
        clip, lit = draw.vertex_job_runs([d[:2] for i in slots for d in self._batch[i].draws])
        first = 0
        for i in slots:
            part = self._batch[i].draws
            counts = [d[1].positions.shape[0] for d in part]
            end = first + sum(counts)
            if len(part) == 1:
                faces, provoking = part[0][2], part[0][3]
            else:
                base = np.cumsum([0] + counts[:-1])
                faces = np.concatenate([d[2] + b for d, b in zip(part, base, strict=True)])
                provoking = np.concatenate([d[3] + b for d, b in zip(part, base, strict=True)])
            self._batch[i] = (clip[first:end], lit[first:end], faces, provoking, None, None)
            first = end

    def _queue(self, key: tuple, clip, lit, faces, provoking, uv, texture) -> None:
        """Queue triangles drawn under batch key `key`, flushing the batch before when the
        key changes and after when it is big. Points and lines queued before them are
        made quadrilaterals first: the batch keeps the drawing order."""
        if self._pending:
            self._resolve_pending()
        if key != self._batch_key:
            self.flush()
            self._batch_key = key
        self._batch.append((clip, lit, faces, provoking, uv, texture))
        self._batch_vertices += clip.shape[0]
        if self._batch_vertices > BATCH_VERTICES:  # bounded memory; drawing order is kept
            self.flush()

    def _pend(self, kind: str, clip, lit, uv, texture, index, provoking=None, side=None,
              offset=None, colors_from=None, reset=None, job=None) -> None:
        """Queue points ("points": `index` the vertices) or segments ("lines": `index` the
        (S, 2) pairs) of one primitive, made into `phong.gl.lines` quadrilaterals when the
        batch draws, together with the primitives queued with them (one set of NumPy
        operations for a frame's many small glBegin(GL_LINE_STRIP)s, not one per call).
        reset : (S,) where glLineStipple's counter starts again. job : (`VertexLighting`,
        `VertexJob`) for vertices not yet transformed and lit (clip and lit None), lit
        with the pending primitives beside them (one kernel call, not one per primitive)."""
        key = draw.batch_key(self, primitive=True)
        if key != self._batch_key:
            self.flush()
            self._batch_key = key
        flat = self.shade_model == int(C.GL_FLAT)
        size = self.point_size if kind == "points" else self.line_width
        stipple = (self.line_stipple if kind == "lines" and self.is_enabled(C.GL_LINE_STIPPLE)
                   else None)
        group = (kind, id(texture) if texture is not None else None, size, flat,
                 self.viewport, self.height, self.depth_range, side is None, offset is None,
                 colors_from is None, stipple)
        self._pending.append([group, clip, lit, uv, texture, index, provoking, side, offset,
                              colors_from, reset, job])
        self._batch_vertices += (clip if job is None else job[1].positions).shape[0]
        if self._batch_vertices > BATCH_VERTICES:
            self.flush()

    def _resolve_pending(self) -> None:
        """The pending points and segments (`_pend`) as quadrilaterals in the batch: each run
        of primitives drawn alike made at once."""
        pending, self._pending = self._pending, []
        _light_pending(pending)
        start = 0
        while start < len(pending):
            end = start + 1
            while end < len(pending) and pending[end][0] == pending[start][0]:
                end += 1
            run = pending[start:end]
            start = end
            kind, _, size, flat, viewport, height, depth_range = run[0][0][:7]
            texture = run[0][4]
            base = np.cumsum([0] + [r[1].shape[0] for r in run])[:-1]
            clip = np.concatenate([r[1] for r in run]) if len(run) > 1 else run[0][1]
            lit = np.concatenate([r[2] for r in run]) if len(run) > 1 else run[0][2]
            uv = None
            if run[0][3] is not None:
                uv = np.concatenate([r[3] for r in run]) if len(run) > 1 else run[0][3]
            index = np.concatenate([r[5] + o for r, o in zip(run, base, strict=True)])

            def joined(k: int, shift: bool, run=run, base=base):
                if run[0][k] is None:
                    return None
                return np.concatenate([r[k] + o if shift else r[k]
                                       for r, o in zip(run, base, strict=True)])

            if kind == "points":
                quads = lines.points(clip, lit, uv, index, size=size, viewport=viewport,
                                     height=height, side=joined(7, False),
                                     colors_from=joined(9, True), offset=joined(8, False),
                                     depth_range=depth_range)
            else:
                quads = lines.lines(clip, lit, uv, index, joined(6, True), width=size,
                                    flat=flat, viewport=viewport, height=height,
                                    side=joined(7, False), offset=joined(8, False),
                                    depth_range=depth_range, stipple=run[0][0][10],
                                    reset=joined(10, False))
            if quads is not None:
                qclip, qlit, faces, provoking, quv = quads
                self._batch.append((qclip, qlit, faces, provoking, quv, texture))

    def _submit_lines(self, mode, positions, normals, colors, indices, materials,
                      texcoords) -> None:
        """GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP: lit and transformed as any
        vertex, then drawn as `phong.gl.lines` quadrilaterals."""
        n = positions.shape[0] if indices is None else indices.shape[0]
        if mode == int(C.GL_POINTS):
            order = np.arange(n, dtype=np.int32)
            if indices is not None:
                order = indices.astype(np.int32)
            if order.shape[0] == 0:
                return
        else:
            pairs, pv = lines.segments(mode, n)
            if pairs.shape[0] == 0:
                return
            if indices is not None:
                pairs, pv = indices[pairs].astype(np.int32), indices[pv].astype(np.int32)
        job = None
        if positions.shape[0] < DEFER_BELOW and draw.draw_state(self) is None:
            # lit with the primitives pending beside it (`_resolve_pending`)
            job = (draw.vertex_lighting(self),
                   draw.vertex_job(self, positions, normals, colors, materials))
            clip = lit = uv = texture = None
        else:
            clip, lit, uv, texture = draw.vertex_stage(self, positions, normals, colors,
                                                       materials, texcoords)
        if mode == int(C.GL_POINTS):
            self._pend("points", clip, lit, uv, texture, order, job=job)
        else:  # the stipple counter starts again with the primitive, and each GL_LINES pair
            reset = np.full(pairs.shape[0], mode == int(C.GL_LINES))
            reset[0] = True
            self._pend("lines", clip, lit, uv, texture, pairs, pv, reset=reset, job=job)

    def _submit_unfilled(self, faces, provoking, flags, clip, lit, uv, texture) -> None:
        """glPolygonMode's GL_LINE and GL_POINT: each triangle's facing decides its mode
        (after culling); a GL_FILL one is queued as a triangle, the others draw their
        boundary edges (`flags`) as lines or their vertices as points, as Mesa's draw
        module (draw_pipe_unfilled.c, after its cull, flat-shade, offset and two-side stages)
        does: with the triangle's side's colours, its provoking colour under GL_FLAT, and
        its polygon offset (GL_POLYGON_OFFSET_LINE / _POINT)."""
        front = lines.front_facing(clip, faces, self.front_face == int(C.GL_CCW))
        keep = np.ones(faces.shape[0], dtype=bool)
        if self.is_enabled(C.GL_CULL_FACE):
            cull = self.cull_face_mode
            if cull in (int(C.GL_FRONT), int(C.GL_FRONT_AND_BACK)):
                keep &= ~front
            if cull in (int(C.GL_BACK), int(C.GL_FRONT_AND_BACK)):
                keep &= front
        face_mode = np.where(front, self.polygon_mode[0], self.polygon_mode[1])
        two_side = self.is_enabled(C.GL_LIGHTING) and self.light_model.two_side
        side = np.where(front | (not two_side), 0, 1).astype(np.int64)
        flat = self.shade_model == int(C.GL_FLAT)
        fill = keep & (face_mode == int(C.GL_FILL))
        if fill.any():
            self._queue(draw.batch_key(self), clip, lit, faces[fill], provoking[fill], uv,
                        texture)
        for kind, cap in ((int(C.GL_LINE), C.GL_POLYGON_OFFSET_LINE),
                          (int(C.GL_POINT), C.GL_POLYGON_OFFSET_POINT)):
            sel = keep & (face_mode == kind)
            if not sel.any():
                continue
            offset = (lines.face_offsets(clip, faces[sel], self.viewport, self.depth_range,
                                         self.polygon_offset)
                      if self.is_enabled(cap) else None)
            f, fl, pv, sd = faces[sel], flags[sel], provoking[sel], side[sel]
            if kind == int(C.GL_LINE):
                # draw_pipe_unfilled's order: edges v2-v0, v0-v1, v1-v2 where flagged
                ends = np.stack([f[:, [2, 0]], f[:, [0, 1]], f[:, [1, 2]]], axis=1)
                use = fl[:, [2, 0, 1]]
                pairs = ends[use]
                count = use.sum(axis=1)
                reset = np.zeros(pairs.shape[0], bool)  # again with each triangle's edges
                reset[(np.cumsum(count) - count)[count > 0]] = True
                self._pend("lines", clip, lit, uv, texture, pairs.astype(np.int32),
                           np.repeat(pv, count), np.repeat(sd, count),
                           None if offset is None else np.repeat(offset, count), reset=reset)
            else:
                order = f[fl]
                count = fl.sum(axis=1)
                self._pend("points", clip, lit, uv, texture, order.astype(np.int32),
                           side=np.repeat(sd, count),
                           offset=None if offset is None else np.repeat(offset, count),
                           colors_from=np.repeat(pv, count) if flat else None)

    @property
    def material(self) -> list[MaterialState]:
        """The front and back `MaterialState`, with the last glColor's tracking applied."""
        if self._tracked is not None:
            self._apply_tracking()
        return self._material

    @material.setter
    def material(self, value: list[MaterialState]) -> None:
        self._tracked = None  # replaced whole: a tracking before it is gone with it
        self._material = value

    def track_color(self, color: tuple) -> None:
        """glColor under GL_COLOR_MATERIAL also sets the tracked material (GL 2.1 §2.14.3).

        Applied when the material is next read (`material`): a run of glColor calls
        between glBegin and glEnd makes one new material, not one each (the vertices carry
        their colours; the material tracks the last)."""
        if int(C.GL_COLOR_MATERIAL) not in self.enabled:
            return
        how = (self.color_material_face, self.color_material_mode)
        if self._tracked is not None and self._tracked[1] != how:
            self._apply_tracking()
        self._tracked = (color, how)

    def _apply_tracking(self) -> None:
        tracked, self._tracked = self._tracked, None
        if tracked is None:
            return
        color, (face, mode) = tracked
        sides = _TRACKED_SIDES[face]
        fields = _TRACKED_FIELDS[mode]
        value = np.array(color, dtype=np.float64)
        material = self._material
        for s in sides:
            m = material[s]
            # a new state, sharing the untouched colours (materials change by a new state,
            # never in place: queued vertices keep the one they saw)
            material[s] = MaterialState(
                value if "ambient" in fields else m.ambient,
                value if "diffuse" in fields else m.diffuse,
                value if "specular" in fields else m.specular,
                value if "emission" in fields else m.emission, m.shininess)

    # ------------------------------------------------------------------ raster
    def flush(self) -> None:
        """Rasterize the queued triangles into the framebuffer (GL's glFlush/glFinish)."""
        if self._pending:
            self._resolve_pending()
        if self._deferred:
            try:
                self._resolve_deferred()
            except BaseException:  # (a MemoryError, an interrupt) the batch cannot draw
                self._batch, self._batch_vertices = [], 0
                raise
        if self._batch and self._batch_key is not None:
            parts, self._batch = self._batch, []
            self._batch_vertices = 0
            draw.draw_batch(self, parts, self._batch_key)

    def clear(self, mask: int) -> None:
        """glClear: the buffers of `mask`, inside the scissor box when its test is on."""
        self.flush()
        color, depth = self.color, self.depth
        if self.is_enabled(C.GL_SCISSOR_TEST):
            x, y, w, h = self.scissor
            x0, y0 = min(max(x, 0), self.width), min(max(y, 0), self.height)
            x1, y1 = min(max(x + w, x0), self.width), min(max(y + h, y0), self.height)
            color, depth = color[y0:y1, x0:x1], depth[y0:y1, x0:x1]
        if mask & int(C.GL_COLOR_BUFFER_BIT):
            c = np.clip(self.clear_color, 0.0, 1.0)
            rgba = np.rint(np.float32(c) * np.float32(255.0)).astype(np.uint8)
            if color is self.color:
                color.view(np.uint32).fill(rgba.view(np.uint32)[0])  # one word per pixel
            else:
                color[...] = rgba
        if mask & int(C.GL_DEPTH_BUFFER_BIT):
            q = float(2**24 - 1)
            # Mesa truncates the clear depth to 24 bits (fragments round to nearest)
            depth[...] = np.float32(np.floor(min(max(self.clear_depth, 0.0), 1.0) * q) / q)

    def image(self) -> Image:
        """The colour buffer as a phong `Image` (top row first; depth in [0, 1])."""
        self.flush()
        rgb = self.color[::-1, :, :3].astype(np.float32) / 255.0
        return Image(rgb=np.ascontiguousarray(rgb), depth=np.ascontiguousarray(self.depth[::-1]))
