"""Whitted ray tracing: ``I = I_local + kr·C_r·I_reflected + kt·C_t·I_transmitted``.

    camera rays ─┬─ hit ─ hit records ─ shadow rays (S_i) ─ shade_point + spawn ─┐
                 └─ escaped: background / environment             ◄── children ─┘

All rays of a bounce are traced as arrays (`phong.trace.embree`), shaded by compiled
kernels (`phong._kernels.trace`) with the rasterizer's one lighting equation, and the
reflected and transmitted rays they spawn are the next bounce's, until `max_depth` or until
every ray's weight is below the cut-off. Geometry, materials, lights and the viewer are
the rasterizer's (`vertex_stage`, view space), so a scene without global terms or shadows
renders as Phong shading does.
"""

from __future__ import annotations

import warnings

import numpy as np

from phong._kernels import trace as k
from phong._kernels import trace_maps as tm
from phong.errors import PhongWarning
from phong.lighting.layout import pack_lights, pack_materials, pack_model
from phong.lighting.terms import Term
from phong.raster.texturing import surface_maps
from phong.raster.vertex import FrameGeometry, vertex_stage
from phong.scene.scene import Scene
from phong.scene.tracing import FRESNEL_MODES, TraceSettings
from phong.trace.area import pack_area
from phong.trace.embree import EmbreeIntersector
from phong.trace.rays import Hits, Intersector

MAX_SHADOW_LAYERS = 16  # transmissive occluders a shadow ray passes before it is stopped
MAX_CUT_LAYERS = 16  # cut-out (alpha-mapped) samples a ray passes before it is stopped
MAX_SHADOW_BATCH = 1 << 22  # shadow rays made at once (area lights' many per hit)
CHUNK_RAYS = 1 << 19  # camera rays followed through their bounces together


def pack_optics(materials: list) -> np.ndarray:
    """(M, OPT_SIZE) float32 rows: reflective rgb (kr·C_r), transmissive rgb (kt·C_t), ior,
    1 where the material asks for Fresnel weighting itself (an MTL's illum 5 or 7), and its
    medium's absorption sigma_a rgb."""
    from phong.io.mtl import FRESNEL
    from phong.scene.materials import DEFAULT_MATERIAL

    rows = [(*m.reflective, *m.transmissive, m.ior, float(m.extra.get("illum") in FRESNEL),
             *m.absorption)
            for m in (materials or [DEFAULT_MATERIAL])]
    return np.ascontiguousarray(np.array(rows, dtype=np.float32).reshape(-1, k.OPT_SIZE))


def jitter(grid: int, ordered: bool = False) -> np.ndarray:
    """(grid², 2) sample offsets (x, y) in a pixel, sample k = j·grid + i in cell (i, j):
    the centre for grid 1; otherwise one point per cell of a grid x grid stratification,
    placed by a fixed seed (the output is the same from run to run), or at the cells'
    centres (`ordered`: the rasterizer's supersampling grid)."""
    cells = (np.stack(np.meshgrid(np.arange(grid), np.arange(grid)), -1).reshape(-1, 2)
             .astype(np.float64))
    if grid == 1 or ordered:
        return (cells + 0.5) / grid
    return (cells + np.random.default_rng(1980).random(cells.shape)) / grid


def raster_hits(scene: Scene, geo: FrameGeometry, width: int, height: int, grid: int
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """What each camera ray hits, from the rasterizer's visibility buffer at the ordered
    grid's samples (no culling): face (N,) int32 (-1 for none) and barycentrics u, v of
    vertices 1 and 2 (N,) float32, in the tracer's sample order."""
    from phong.raster.bin import bin_stage
    from phong.raster.clip import clip_stage
    from phong.raster.state import CULL, raster_state
    from phong.raster.targets import draw_stage, visibility_target

    w, h = width * grid, height * grid
    state = raster_state(w, h, cull=CULL["none"], two_side=scene.light_model.two_side)
    setup = clip_stage(geo.vertices.clip, geo.faces, state)
    target = visibility_target(w, h)
    draw_stage(setup, bin_stage(setup, w, h), state, None, target)

    def order(a: np.ndarray) -> np.ndarray:  # (H·g, W·g) -> per pixel, per sample j·g + i
        return np.ascontiguousarray(a.reshape(height, grid, width, grid).transpose(0, 2, 1, 3)
                                    .reshape(-1))

    return (order(target.face_id), order(target.bary[..., 1]), order(target.bary[..., 2]))


def casting(scene: Scene, shadows: bool | None) -> np.ndarray:
    """(L,) bool: the lights whose S_i is traced; `shadows` as `phong.render`'s argument.
    A traced light casts shadows unless it says it does not (`Light.shadows` False)."""
    if shadows is False:
        return np.zeros(len(scene.lights), dtype=bool)
    return np.array([True if shadows else li.shadows is not False for li in scene.lights],
                    dtype=bool)


class _Frame:
    """What every bounce reads: the geometry, the packed rows and the intersector."""

    def __init__(self, scene: Scene, geo: FrameGeometry, specular: str, settings: TraceSettings,
                 shadows: bool | None, intersector: Intersector | None, srgb: bool):
        self.geo = geo
        view = scene.camera.view_from_world()
        # the material maps, as Phong shading applies them (the level of detail: ray cones)
        self.maps = surface_maps(scene, geo, "phong", 1, view, srgb=srgb)
        self.cutting = self.maps is not None and self.maps.mat_alpha.shape[0] > 0
        self.lights = pack_lights(scene.lights, view)
        self.area = pack_area(scene.lights, view)
        self.model = pack_model(scene.light_model, specular)
        self.mats = pack_materials(geo.materials)
        self.opt = pack_optics(geo.materials)
        self.casting = casting(scene, shadows)
        self.two_side = bool(scene.light_model.two_side)
        self.fresnel = FRESNEL_MODES.index(settings.fresnel)
        self.cutoff = np.float32(settings.cutoff)
        pos = geo.vertices.view_pos
        self.scale = np.float32(np.linalg.norm(np.ptp(pos, axis=0)) if pos.shape[0] else 1.0)
        self.isect = intersector or EmbreeIntersector(pos, geo.faces)
        # the front material's kt·C_t per face: what a shadow ray passes through
        kt = self.opt[geo.obj_mat[geo.face_obj, 0], k.OPT_TRANSMISSIVE:k.OPT_TRANSMISSIVE + 3]
        self.face_kt = kt.mean(axis=1, dtype=np.float32)
        self.clear_faces = bool((self.face_kt > 0).any())
        # and the mean sigma_a of its medium, with the winding's normal (which side is in)
        self.face_sigma = self.opt[geo.obj_mat[geo.face_obj, 0],
                                   k.OPT_ABSORPTION:k.OPT_ABSORPTION + 3].mean(axis=1)
        self.absorbing = bool((self.face_sigma > 0).any())
        self.face_normal = np.zeros((0, 3), np.float32)
        if self.absorbing or self.cutting:  # the winding's normals, for which side a ray meets
            p = pos[geo.faces]
            g = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
            g[geo.obj_mirror[geo.face_obj]] *= -1.0
            self.face_normal = g
        self.no_tc = np.zeros((1, tm.TC_SIZE), np.float32)

    def texcoords(self, dirs, hits, cone) -> np.ndarray:
        """The hits' texture coordinates and level of detail (`hit_texcoords`), when the
        frame has maps."""
        if self.maps is None:
            return self.no_tc
        tc = np.empty((hits.face.shape[0], tm.TC_SIZE), np.float32)
        tm.hit_texcoords(dirs, hits.t, hits.face, hits.u, hits.v, cone, self.maps.uvs,
                         self.geo.vertices.view_pos, self.geo.faces, tc)
        return tc

    def cut(self, dirs, hits, tc) -> np.ndarray:
        """(N,) bool: the hits an alpha map cuts out, from their texture coordinates tc
        (`texcoords`; the material of the side the ray meets: the back material where a
        two-sided model lights a back face)."""
        face = np.maximum(hits.face, 0)
        rows = self.geo.obj_mat[self.geo.face_obj[face], 0]
        if self.two_side:
            back = np.einsum("ij,ij->i", self.face_normal[face], dirs) > 0
            rows = np.where(back, self.geo.obj_mat[self.geo.face_obj[face], 1], rows)
        out = np.empty(face.shape[0], np.uint8)
        tm.cut_hits(self.maps, hits.face, np.ascontiguousarray(rows, np.int32), tc, out)
        return out.view(bool)

    def solid_hits(self, org, dirs, tmax, cone, hits: Hits | None = None
                   ) -> tuple[Hits, np.ndarray]:
        """The nearest hit of each ray that no alpha map cuts out, and its texture
        coordinates (`texcoords`): rays through a cut-out sample go on from beyond it, up to
        MAX_CUT_LAYERS times (then they escape)."""
        if hits is None:
            hits = self.isect.hit(org, dirs, tmax)
        tc = self.texcoords(dirs, hits, cone)
        if not self.cutting:
            return hits, tc
        live = np.flatnonzero(self.cut(dirs, hits, tc))
        t, face, u, v = (a.copy() for a in hits)
        for _ in range(MAX_CUT_LAYERS):
            if live.size == 0:
                break
            step = t[live] * np.float32(1.0 + 1e-5) + np.float32(1e-5) * self.scale
            far = step >= tmax[live]
            face[live[far]], t[live[far]] = -1, np.inf
            live, step = live[~far], step[~far]
            more = self.isect.hit(org[live] + dirs[live] * step[:, None], dirs[live],
                                  tmax[live] - step)
            t[live] = more.t + step
            face[live], u[live], v[live] = more.face, more.u, more.v
            again = Hits(t[live], face[live], u[live], v[live])
            tc[live] = self.texcoords(dirs[live], again, cone[live])
            live = live[self.cut(dirs[live], again, tc[live])]
        face[live], t[live] = -1, np.inf  # still cut out after that many layers
        return Hits(t, face, u, v), tc

    def records(self, org, dirs, hits):
        """The hit records and the spawned rays' offsets (`hit_records`)."""
        g = self.geo
        n = hits.face.shape[0]
        rec = np.empty((n, k.REC_SIZE), dtype=np.float32)
        eps = np.empty(n, dtype=np.float32)
        k.hit_records(org, dirs, hits.t, hits.face, hits.u, hits.v, g.vertices.view_pos,
                      g.vertices.view_nrm, g.faces, g.face_obj, g.obj_mat, g.obj_mirror,
                      g.colors, self.two_side, self.scale, rec, eps)
        return rec, eps

    def visibility(self, rec, face, eps, seed) -> tuple[np.ndarray, int]:
        """(K, L) float32 S_i at each hit, and the number of shadow rays traced; seed (K,)
        int64: each hit's sample, which picks its area lights' points."""
        n, n_l = face.shape[0], self.lights.shape[0]
        vis = np.ones((n, max(n_l, 1)), dtype=np.float32)
        if n_l == 0 or not self.casting.any() or n == 0:
            return vis, 0
        counts = np.empty(n, np.int64)
        k.count_shadow_rays(rec, face, self.lights, self.area, self.casting, eps, counts)
        ends = np.cumsum(counts)
        traced = 0
        first = 0
        while first < n:  # hits in groups of at most MAX_SHADOW_BATCH rays (area lights)
            base = ends[first - 1] if first else 0
            last = max(int(np.searchsorted(ends, base + MAX_SHADOW_BATCH, side="right")),
                       first + 1)
            part = slice(first, last)
            traced += self._shadow_batch(rec[part], face[part], eps[part], seed[part],
                                         counts[part], vis[part])
            first = last
        return vis, traced

    def _shadow_batch(self, rec, face, eps, seed, counts, vis) -> int:
        """S_i of a group of hits into vis (their rows), from their shadow rays; the rays
        traced."""
        n, n_l = face.shape[0], self.lights.shape[0]
        start = np.zeros(n + 1, np.int64)
        np.cumsum(counts, out=start[1:])
        m = int(start[-1])
        if m == 0:
            return 0
        org = np.empty((m, 3), np.float32)
        dirs = np.empty((m, 3), np.float32)
        tmax = np.empty(m, np.float32)
        rows = np.empty(m, np.int64)
        share = np.empty(m, np.float32)
        k.shadow_rays(rec, face, self.lights, self.area, self.casting, eps, seed, start, org,
                      dirs, tmax, rows, share)
        blocked = self.isect.occluded(org, dirs, tmax)
        passed = (~blocked).astype(np.float32)
        traced = m
        if (self.clear_faces or self.cutting) and blocked.any():
            # a blocked ray may be blocked by transmissive or cut-out occluders only
            through, more = self._through_layers(org[blocked], dirs[blocked], tmax[blocked],
                                                 eps[rows[blocked] // n_l])
            passed[blocked] = through
            traced += more
        k.set_visibility(vis, rows, share, passed)
        return traced

    def _through_layers(self, org, dirs, tmax, eps) -> tuple[np.ndarray, int]:
        """What blocked shadow rays let through, followed layer by layer up to
        MAX_SHADOW_LAYERS: each transmissive occluder's kt·C_t (its mean over the
        channels), and inside an absorbing medium exp(-sigma_a·d) (sigma_a's mean) over the
        distance d from where the ray entered it (its origin when it started inside) to where
        it leaves; and the rays traced."""
        share = np.ones(org.shape[0], np.float32)
        live = np.arange(org.shape[0])
        travelled = np.zeros(org.shape[0], np.float32)
        entered = np.zeros(org.shape[0], np.float32)
        traced = 0
        for _ in range(MAX_SHADOW_LAYERS):
            if live.size == 0:
                break
            hits = self.isect.hit(org[live], dirs[live], tmax[live])
            traced += live.size
            hit = hits.face >= 0
            f = np.maximum(hits.face, 0)
            kt = np.where(hit, self.face_kt[f], 1.0)
            if self.cutting:  # an alpha map's cut-out sample lets everything through
                through = self.cut(dirs[live], hits, self.texcoords(
                    dirs[live], hits, np.zeros((live.size, 2), np.float32)))
                kt[through] = 1.0
                hit &= ~through
            if self.absorbing:
                at = travelled[live] + np.where(hit, hits.t, 0.0)
                leaving = hit & (np.einsum("ij,ij->i", self.face_normal[f], dirs[live]) > 0)
                kt = kt * np.where(leaving, np.exp(-self.face_sigma[f] * (at - entered[live])),
                                   1.0)
                entered[live] = np.where(hit & ~leaving, at, entered[live])
            share[live] *= kt
            go = (hits.face >= 0) & (kt > 0)
            live, t = live[go], hits.t[go]
            step = t + 2.0 * eps[live]
            org[live] += dirs[live] * step[:, None]
            tmax[live] -= step
            travelled[live] += step
            keep = tmax[live] > 0
            live = live[keep]
        share[live] = 0.0  # still blocked after that many layers
        return share, traced


def _bounces(frame: _Frame, settings: TraceSettings, org, dirs, tmax, cone, sample, acc, depth,
             stats, env, sky, world_from_view, bg, clip_from_view, clamp,
             first_hits: Hits | None = None, term: Term | None = None,
             log: list | None = None, base: int = 0) -> None:
    """Follow camera rays (org, dirs, tmax, ray cones; the frame's samples `sample`) and the
    rays they spawn, adding each one's light to acc[sample]; depth: the camera rays' window depth;
    first_hits: what the camera rays hit, when the rasterizer gave it (hybrid).

    term: one term at the camera rays' hits (`phong.lighting.terms`): the local terms of the
    first hit alone (no rays spawned), its reflected or its transmitted rays' whole light
    (the first hit unlit), or the background the camera rays see; None: all of them.
    log: a list that receives each bounce's rays, hits and colours (`PixelTracer`); base:
    acc's row 0 is sample `base` (acc holds samples base, base + 1, ...)."""
    zero = np.zeros(3, np.float32)
    weight = np.ones((sample.size, 3), np.float32)
    medium = np.full(sample.size, k.AIR, np.int32)  # the camera is outside every mesh
    geo = frame.geo
    lights, model = frame.lights, frame.model
    for bounce in range(settings.max_depth + 1):
        if sample.size == 0:
            break
        first = term if bounce == 0 else None  # the term applies at the camera rays' hits
        if first is not None:
            lights, model = first.lights(frame.lights), first.model(frame.model)
        elif bounce == 1:
            lights, model = frame.lights, frame.model
        hits, tc = frame.solid_hits(org, dirs, tmax, cone, first_hits if bounce == 0 else None)
        looked_up = env is not None and (sky or bounce > 0)
        seen = bg
        if first is not None and not first.background:  # escaped camera rays: background
            looked_up, seen = False, zero
        rec, eps = frame.records(org, dirs, hits)
        if bounce == 0:
            k.window_depth(rec, hits.face, clip_from_view, depth)
        vis, traced = frame.visibility(rec, hits.face, eps, sample * (settings.max_depth + 1)
                                       + bounce)
        stats["shadow"] += traced
        m = sample.size
        color = np.empty((m, 3), np.float32)
        child_org = np.empty((2 * m, 3), np.float32)
        child_dir = np.empty((2 * m, 3), np.float32)
        child_weight = np.empty((2 * m, 3), np.float32)
        child_medium = np.empty(2 * m, np.int32)
        child_cone = np.empty((2 * m, 2), np.float32)
        child_ok = np.empty(2 * m, np.uint8)
        k.shade_hits(rec, hits.face, hits.t, hits.u, hits.v, dirs, weight, medium, cone, vis,
                     frame.mats, frame.opt, lights, model, geo.obj_track,
                     geo.face_obj, frame.maps, tc, bounce == 0, frame.fresnel, frame.cutoff, eps,
                     clamp, zero if looked_up else seen, color, child_org, child_dir,
                     child_weight, child_medium, child_cone, child_ok)
        if looked_up:  # escaped rays see the environment
            miss = np.flatnonzero(hits.face < 0)
            color[miss] = weight[miss] * env.sample(dirs[miss] @ world_from_view.T)
        k.accumulate(acc, sample - base if base else sample, color)
        if log is not None:
            log.append({"sample": sample.copy(), "origin": org.copy(), "direction": dirs.copy(),
                        "weight": weight.copy(), "face": hits.face.copy(), "t": hits.t.copy(),
                        "color": color.copy(), "children": np.zeros(0, np.int64)})
        if bounce == settings.max_depth:
            break
        if first is not None:  # children 2k reflected, 2k + 1 transmitted
            if not first.reflected:
                child_ok[0::2] = 0
            if not first.transmitted:
                child_ok[1::2] = 0
        if log is not None:  # child row r is hit r // 2's reflected (r even) or transmitted ray
            log[-1]["children"] = np.flatnonzero(child_ok)
        org, dirs, weight, medium, cone, sample = k.compact_children(
            child_ok, child_org, child_dir, child_weight, child_medium, child_cone, sample)
        tmax = np.full(sample.size, k.FAR, np.float32)
        stats["secondary"] += sample.size


def _frame(scene: Scene, width: int, height: int, specular: str, shadows: bool | None,
           intersector: Intersector | None, geo: FrameGeometry | None, srgb: bool):
    """What a traced frame's bounces read: the `_Frame`, its geometry, the environment, the
    environment's rotation (world from view) and the projection."""
    view_from_world = scene.camera.view_from_world()
    clip_from_view = scene.camera.clip_from_view(width / height)
    if geo is None:
        geo = vertex_stage(scene, view_from_world, clip_from_view)
    frame = _Frame(scene, geo, specular, scene.trace, shadows, intersector, srgb)
    env = scene.environment
    world_from_view = (np.eye(3) if env is None or env.kind == "sphere_map"
                       else np.linalg.inv(view_from_world)[:3, :3])
    return frame, geo, env, world_from_view, clip_from_view


class PixelTracer:
    """Pixel (x, y) (top-left origin) of `trace`'s frame, traced alone and unclamped, as
    often as asked (`phong.probe`: once per term): the frame's set-up (geometry, the
    intersector, the camera rays and, in the hybrid mode, their rasterized first hits) made
    once; `trace` gives the pixel's rgb as `trace` computes it (the same rays, seeds and
    sums) and the bounces' log (`_bounces`)."""

    def __init__(self, scene: Scene, width: int, height: int, grid: int, specular: str,
                 background, sky: bool, x: int, y: int, srgb: bool = False):
        self.scene, self.specular, self.srgb, self.sky = scene, specular, srgb, sky
        self.background = np.asarray(background, np.float32)
        self._frames: dict = {}
        frame, self.geo, self.env, self.world_from_view, self.clip_from_view = _frame(
            scene, width, height, specular, None, None, None, srgb)
        self._frames[None] = frame
        per = grid * grid
        self.per, self.first = per, (y * width + x) * per
        self.rays = (np.empty((per, 3), np.float32), np.empty((per, 3), np.float32),
                     np.empty(per, np.float32), np.empty((per, 2), np.float32))
        hybrid = scene.trace.primary == "raster"
        k.camera_rays(np.linalg.inv(self.clip_from_view), width, height, grid,
                      jitter(grid, ordered=hybrid), self.first, *self.rays)
        self.first_hits = None
        if hybrid:
            face0, u0, v0 = raster_hits(scene, self.geo, width, height, grid)
            part = slice(self.first, self.first + per)
            org, dirs = self.rays[0], self.rays[1]
            self.first_hits = Hits(np.empty(per, np.float32), face0[part], u0[part], v0[part])
            k.ray_distances(org, dirs, self.first_hits.face, self.first_hits.u,
                            self.first_hits.v, self.geo.vertices.view_pos, self.geo.faces,
                            self.first_hits.t)

    def trace(self, shadows: bool | None = None, term: Term | None = None
              ) -> tuple[np.ndarray, list[dict]]:
        """The pixel's rgb (3,) float32 and the bounces' log, with `shadows` as `trace`'s
        argument and one `term` of the equation (None: all of them)."""
        frame = self._frames.get(shadows)
        if frame is None:  # another set of casting lights: the same intersector
            frame = _Frame(self.scene, self.geo, self.specular, self.scene.trace, shadows,
                           self._frames[None].isect, self.srgb)
            self._frames[shadows] = frame
        per, first = self.per, self.first
        acc = np.zeros((per, 3), np.float32)
        depth = np.ones(per, np.float32)
        log: list[dict] = []
        stats = {"camera": per, "shadow": 0, "secondary": 0}
        org, dirs, tmax, cone = (a.copy() for a in self.rays)  # each trace its own rays
        hits = None if self.first_hits is None else Hits(*(a.copy() for a in self.first_hits))
        _bounces(frame, self.scene.trace, org, dirs, tmax, cone, np.arange(first, first + per),
                 acc, depth, stats, self.env, self.sky, self.world_from_view, self.background,
                 self.clip_from_view, False, hits, term, log, first)
        rgb = acc.reshape(1, 1, per, 3).mean(axis=2)[0, 0]
        return rgb.astype(np.float32), log


def trace(scene: Scene, width: int, height: int, grid: int, specular: str, background,
          sky: bool, clamp: bool, shadows: bool | None, progress=None,
          intersector: Intersector | None = None, geo: FrameGeometry | None = None,
          srgb: bool = False, term: Term | None = None
          ) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict]:
    """Trace `scene`: rgb (H, W, 3) float32 linear, depth (H, W) float32 window depth of
    the nearest camera-ray hit (1 where none), coverage (H, W) float32 (the share of the
    pixel's camera rays that hit), and the rays traced by kind.

    grid : samples per axis; background : (3,) float32 where rays escape (camera rays:
    the environment instead when `sky`; other rays: the environment when there is one);
    geo : the frame's `vertex_stage` output, when the caller has it
    srgb : colour maps are decoded from sRGB (`phong.render`'s srgb)
    term : one term of the equation alone (`_bounces`), for `phong.terms`
    """
    settings = scene.trace
    frame, geo, env, world_from_view, clip_from_view = _frame(
        scene, width, height, specular, shadows, intersector, geo, srgb)
    bg = np.asarray(background, np.float32)

    per = grid * grid
    n = width * height * per
    acc = np.zeros((n, 3), np.float32)
    depth = np.ones(n, np.float32)
    stats = {"camera": n, "shadow": 0, "secondary": 0}
    view_from_clip = np.linalg.inv(clip_from_view)
    hybrid = settings.primary == "raster"
    offsets = jitter(grid, ordered=hybrid)
    if hybrid:
        face0, u0, v0 = raster_hits(scene, geo, width, height, grid)
        stats["camera"] = 0  # none cast
    chunks = range(0, n, CHUNK_RAYS)
    for first in chunks:
        count = min(CHUNK_RAYS, n - first)
        org = np.empty((count, 3), np.float32)
        dirs = np.empty((count, 3), np.float32)
        tmax = np.empty(count, np.float32)
        cone = np.empty((count, 2), np.float32)
        k.camera_rays(view_from_clip, width, height, grid, offsets, first, org, dirs, tmax, cone)
        sample = np.arange(first, first + count, dtype=np.int64)
        first_hits = None
        if hybrid:
            part = slice(first, first + count)
            first_hits = Hits(np.empty(count, np.float32), face0[part], u0[part], v0[part])
            k.ray_distances(org, dirs, first_hits.face, first_hits.u, first_hits.v,
                            geo.vertices.view_pos, geo.faces, first_hits.t)
        _bounces(frame, settings, org, dirs, tmax, cone, sample, acc, depth[first:first + count],
                 stats, env, sky, world_from_view, bg, clip_from_view, clamp, first_hits,
                 term)
        if progress is not None:
            progress(first // CHUNK_RAYS + 1, len(chunks))
    rgb = acc.reshape(height, width, per, 3).mean(axis=2)
    if clamp:
        np.clip(rgb, 0.0, 1.0, out=rgb)
    per_sample = depth.reshape(height, width, per)
    coverage = (per_sample < 1.0).mean(axis=2, dtype=np.float32)
    return (np.ascontiguousarray(rgb, dtype=np.float32), per_sample.min(axis=2), coverage,
            stats)


def warn_untraced(scene: Scene, cull: bool) -> None:
    """Say what method = 'trace' does not draw in this version."""
    materials = [m for o in scene.objects for m in (o.material, o.back_material) if m]
    over = sorted({m.name for m in materials
                   if any(r + t > 1.0 for r, t in zip(m.reflective, m.transmissive, strict=True))})
    if over:
        warnings.warn(f"material(s) {', '.join(over)}: reflective + transmissive exceeds 1 in a "
                      "channel, so a hit sends back more light than reaches it",
                      PhongWarning, stacklevel=3)
    if cull:
        warnings.warn("cull has no effect with method = 'trace': rays see back faces",
                      PhongWarning, stacklevel=3)
