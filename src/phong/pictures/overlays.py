"""Overlays drawn over a render: the triangles' edges, the normals, the lights.

    img = phong.render(scene, 640, 480, shading="gouraud")
    phong.overlay(img, scene, ("wireframe", "normals")).save("wire.png")

They show why a coarse sphere has Mach bands (its facets) and where creases split normals
(two normals at one position). Every overlay is a set of 3D segments projected with the
render's camera and drawn antialiased: each segment is sampled every half pixel and each
sample spreads its share of a one-pixel-wide line over the four nearest pixels
(bilinearly), so a line's coverage per pixel is about its length in that pixel (segments are
cut to the near plane and to the image first; a segment
seen end-on, a normal facing the eye, is a dot of half a pixel). Depth-tested
(the default), a sample is kept where it is no further than the image's depth at its pixel
(window depth, with a tolerance of DEPTH_TOLERANCE·(1 - z) for the surface it lies on);
`on_top` draws everything.

    wireframe  every edge of every triangle, once
    normals    vertex normals (the normals the shading models interpolate: split at creases)
               from each vertex, and face normals from each face's centroid, `length` long
    lights     a point light's position (a cross), a spot light's cone (its axis and four
               lines along the cutoff), a directional light's direction (an arrow from the
               scene's centre towards the light); drawn on top (lights are not surfaces)
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping, Sequence

import numpy as np

from phong.errors import InputError
from phong.image import Image
from phong.scene._checks import FLOAT32_MAX
from phong.scene.scene import Scene

OVERLAYS = ("wireframe", "normals", "lights")
COLOURS = {"wireframe": (1.0, 0.85, 0.1), "vertex_normals": (0.1, 0.9, 1.0),
           "face_normals": (1.0, 0.3, 0.9), "lights": (1.0, 1.0, 1.0)}
DEPTH_TOLERANCE = 0.01  # of (1 - z): an edge on the surface passes, one behind it does not
NEAR_W = 1e-6  # segments are clipped to w >= NEAR_W (in front of the eye)


def check_overlays(kinds) -> tuple[str, ...]:
    """The overlay names asked for (a name, a comma-separated string, or a sequence; None:
    the wireframe)."""
    from phong.pictures.names import choices

    return choices(kinds, OVERLAYS, "overlay", ("wireframe",))


def _edges(faces: np.ndarray) -> np.ndarray:
    """(E, 2) the distinct edges of the triangles (by vertex index)."""
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    e.sort(axis=1)
    return np.unique(e, axis=0)


def _project(seg_a: np.ndarray, seg_b: np.ndarray, clip_from_view: np.ndarray, w: int,
             h: int) -> tuple[np.ndarray, np.ndarray]:
    """View-space segments (N, 3) x 2 clipped to the near plane (z_clip + w_clip >= 0, as
    GL clips) and projected: window (x, y_down, z) of both ends, (M, 3) each, M <= N."""
    ca = np.c_[seg_a, np.ones(len(seg_a))] @ clip_from_view.T
    cb = np.c_[seg_b, np.ones(len(seg_b))] @ clip_from_view.T
    da, db = ca[:, 2] + ca[:, 3], cb[:, 2] + cb[:, 3]  # >= 0 in front of the near plane
    keep = ((da >= 0) | (db >= 0)) & np.isfinite(ca).all(axis=1) & np.isfinite(cb).all(axis=1)
    ca, cb, da, db = ca[keep], cb[keep], da[keep], db[keep]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(da < 0, da / (da - db), 0.0)  # the end behind it moved onto it
        ca2 = ca + t[:, None] * (cb - ca)
        t = np.where(db < 0, db / (db - da), 0.0)
        cb = cb + t[:, None] * (ca - cb)
    ca = ca2

    def window(c: np.ndarray) -> np.ndarray:
        with np.errstate(divide="ignore", invalid="ignore"):
            ndc = c[:, :3] / c[:, 3:4]
        return np.c_[(ndc[:, 0] + 1.0) * 0.5 * w, (1.0 - ndc[:, 1]) * 0.5 * h,
                     (ndc[:, 2] + 1.0) * 0.5]

    a, b = window(ca), window(cb)
    ok = np.isfinite(a).all(axis=1) & np.isfinite(b).all(axis=1)
    return _clip_to_image(a[ok], b[ok], w, h)


def _clip_to_image(a: np.ndarray, b: np.ndarray, w: int, h: int
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Window segments cut to the image (with a pixel's margin), Liang-Barsky: depth is
    linear along a projected segment, so it is cut with x and y."""
    d = b - a
    t0 = np.zeros(len(a))
    t1 = np.ones(len(a))
    keep = np.ones(len(a), dtype=bool)
    for k, lo, hi in ((0, -1.0, w + 1.0), (1, -1.0, h + 1.0)):
        with np.errstate(divide="ignore", invalid="ignore"):
            for p, q in ((-d[:, k], a[:, k] - lo), (d[:, k], hi - a[:, k])):
                r = q / p
                parallel = p == 0
                keep &= ~(parallel & (q < 0))
                entering = (p < 0) & ~parallel
                leaving = (p > 0) & ~parallel
                t0 = np.where(entering, np.maximum(t0, r), t0)
                t1 = np.where(leaving, np.minimum(t1, r), t1)
    keep &= t0 <= t1
    a2 = a + t0[:, None] * d
    b2 = a + t1[:, None] * d
    return a2[keep], b2[keep]


def _splat(a: np.ndarray, b: np.ndarray, w: int, h: int, depth: np.ndarray | None
           ) -> np.ndarray:
    """(H, W) float32 coverage of the window-space segments a -> b (N, 3), inside the image
    (`_clip_to_image`): samples every half pixel, each adding its share of the line spread
    bilinearly over its four nearest pixels; samples behind the depth buffer (when given)
    dropped."""
    cover = np.zeros(h * w, np.float32)
    if len(a) == 0:
        return cover.reshape(h, w)
    length = np.hypot(b[:, 0] - a[:, 0], b[:, 1] - a[:, 1])
    steps = np.maximum(np.ceil(length * 2.0).astype(np.int64), 1)
    chunk = 1 << 21
    starts = np.concatenate([[0], np.cumsum(steps)])
    first = 0
    while first < len(a):  # bounded memory: about `chunk` samples at a time
        last = int(np.searchsorted(starts, starts[first] + chunk, side="right"))
        last = min(max(last - 1, first + 1), len(a))
        n = steps[first:last]
        seg = np.repeat(np.arange(first, last), n)
        k = np.arange(seg.size) - np.repeat(starts[first:last] - starts[first], n)
        t = (k + 0.5) / np.repeat(n, n)
        p = a[seg] + t[:, None] * (b[seg] - a[seg])
        # pixels of line per sample; a segment seen end-on (a normal facing the eye) a dot
        share = np.repeat(np.maximum(length[first:last], 0.5) / n, n)
        x, y, z = p[:, 0] - 0.5, p[:, 1] - 0.5, p[:, 2]
        ok = (x > -1.0) & (x < w) & (y > -1.0) & (y < h)
        if depth is not None:
            px = np.clip(np.floor(p[:, 0]).astype(np.int64), 0, w - 1)
            py = np.clip(np.floor(p[:, 1]).astype(np.int64), 0, h - 1)
            zb = depth[py, px].astype(np.float64)
            ok &= z <= zb + DEPTH_TOLERANCE * np.maximum(1.0 - zb, 0.0) + 1e-7
        x, y, share = x[ok], y[ok], share[ok]
        x0 = np.floor(x).astype(np.int64)
        y0 = np.floor(y).astype(np.int64)
        fx, fy = x - x0, y - y0
        idx, wts = [], []
        for dx, dy, wt in ((0, 0, (1 - fx) * (1 - fy)), (1, 0, fx * (1 - fy)),
                           (0, 1, (1 - fx) * fy), (1, 1, fx * fy)):
            xi, yi = x0 + dx, y0 + dy
            m = (xi >= 0) & (xi < w) & (yi >= 0) & (yi < h)
            idx.append(yi[m] * w + xi[m])
            wts.append((wt * share)[m])
        cover += np.bincount(np.concatenate(idx), weights=np.concatenate(wts),
                             minlength=h * w).astype(np.float32)
        first = last
    return np.minimum(cover, 1.0).reshape(h, w)


def _light_segments(scene: Scene, view: np.ndarray, size: float, centre: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray]:
    """View-space segments that draw the lights (see the module's docstring)."""
    a, b = [], []
    rot = view[:3, :3]
    for light in scene.lights:
        m = view if light.space == "world" else np.eye(4)
        if light.type == "directional":
            d = m[:3, :3] @ np.asarray(light.direction, np.float64)
            d = d / (np.linalg.norm(d) or 1.0)
            tip = centre + d * size
            a.append(centre)
            b.append(tip)
            side = np.cross(d, [0.0, 0.0, 1.0] if abs(d[2]) < 0.9 else [1.0, 0.0, 0.0])
            side = side / (np.linalg.norm(side) or 1.0)
            for s in (1.0, -1.0):  # the arrow's head, at the light's end
                a.append(tip)
                b.append(tip - 0.2 * size * d + s * 0.1 * size * side)
            continue
        p = (m @ np.append(np.asarray(light.position, np.float64), 1.0))[:3]
        r = 0.04 * size
        for axis in np.eye(3):  # a cross of three short lines at the position
            a.append(p - r * (rot @ axis if light.space == "world" else axis))
            b.append(p + r * (rot @ axis if light.space == "world" else axis))
        if light.type == "spot" and light.spot_cutoff < 90.0:
            ax = m[:3, :3] @ np.asarray(light.spot_direction, np.float64)
            ax = ax / (np.linalg.norm(ax) or 1.0)
            u = np.cross(ax, [0.0, 1.0, 0.0] if abs(ax[1]) < 0.9 else [1.0, 0.0, 0.0])
            u = u / np.linalg.norm(u)
            v = np.cross(ax, u)
            a.append(p)
            b.append(p + ax * size)
            tan = np.tan(np.radians(light.spot_cutoff))
            for dirn in (u, -u, v, -v):
                a.append(p)
                b.append(p + (ax + tan * dirn) / np.sqrt(1 + tan * tan) * size)
    if not a:
        return np.zeros((0, 3)), np.zeros((0, 3))
    return np.array(a, np.float64), np.array(b, np.float64)


def overlay(image: Image, scene: Scene, kinds: Sequence[str] | str = ("wireframe",),
            on_top: bool = False, length: float | None = None,
            colors: dict[str, Sequence[float]] | None = None) -> Image:
    """A copy of `image` (a render of `scene`, any size) with the overlays `kinds` drawn
    over its colour (names of OVERLAYS): depth-tested against its depth unless `on_top`.

    length : the normals' length in scene units (default 4% of the scene's bounding box
        diagonal); colors : overlay -> rgb, over COLOURS ("wireframe", "vertex_normals",
        "face_normals", "lights")
    """
    from phong.raster.vertex import vertex_stage

    if not isinstance(image, Image):
        raise InputError(f"image is {type(image).__name__}; expected the phong.Image of a "
                         "render", where="argument image")
    if not isinstance(scene, Scene):
        raise InputError(f"scene is {type(scene).__name__}; expected a phong.Scene",
                         where="argument scene")
    names = check_overlays(kinds)
    if not isinstance(on_top, bool):
        raise InputError(f"on_top = {on_top!r}; expected True or False",
                         where="argument on_top")
    palette: dict[str, tuple[float, ...]] = dict(COLOURS)
    if colors is not None and not isinstance(colors, Mapping):
        raise InputError(f"colors = {colors!r}; expected a dict of overlay -> rgb, keys from "
                         f"{', '.join(palette)}", where="argument colors")
    for key, c in (colors or {}).items():
        if key not in palette:
            raise InputError(f"colors has {key!r}; expected keys from {', '.join(palette)}",
                             where="argument colors")
        try:
            rgb = np.asarray(c, np.float64).reshape(-1)
        except (TypeError, ValueError):
            rgb = np.zeros(0)
        if rgb.size != 3 or not np.isfinite(rgb).all() or np.abs(rgb).max() > FLOAT32_MAX:
            raise InputError(f"colors[{key!r}] = {c!r}; expected 3 finite numbers "
                             "(|x| <= 3.4e38)", where="argument colors")
        palette[key] = tuple(float(v) for v in rgb)
    bounds = scene.bounds() if scene.triangle_count() else None
    diag = float(np.linalg.norm(bounds[1] - bounds[0])) if bounds is not None else 1.0
    diag = diag if diag > 0.0 else 1.0
    if length is None:
        length = 0.04 * diag
    try:
        size = float(length) if isinstance(length, numbers.Real) and \
            not isinstance(length, bool) else math.nan
    except OverflowError:
        size = math.inf
    if not 0.0 < size <= 1e6 * diag:
        raise InputError(f"length = {length!r}; expected a positive number of scene units, "
                         f"at most 1e6 times the scene's size ({1e6 * diag:.3g})",
                         where="argument length")
    length = size
    w, h = image.width, image.height
    view = scene.camera.view_from_world()
    clip_from_view = scene.camera.clip_from_view(w / h)
    geo = vertex_stage(scene, view, clip_from_view)
    pos = geo.vertices.view_pos.astype(np.float64)
    depth = None if on_top else image.depth
    layers: list[tuple[str, np.ndarray, np.ndarray]] = []
    if "wireframe" in names and len(geo.faces):
        e = _edges(geo.faces)
        layers.append(("wireframe", pos[e[:, 0]], pos[e[:, 1]]))
    if "normals" in names and len(geo.faces):
        used = np.unique(geo.faces)
        nrm = geo.vertices.view_nrm.astype(np.float64)[used]
        nrm /= np.maximum(np.linalg.norm(nrm, axis=1, keepdims=True), 1e-30)
        layers.append(("vertex_normals", pos[used], pos[used] + length * nrm))
        tri = pos[geo.faces]
        g = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        g[geo.obj_mirror[geo.face_obj]] *= -1.0
        gl = np.linalg.norm(g, axis=1)
        ok = gl > 0
        c = tri.mean(axis=1)[ok]
        layers.append(("face_normals", c, c + length * g[ok] / gl[ok, None]))
    if "lights" in names:
        centre = ((view @ np.append((bounds[0] + bounds[1]) / 2, 1.0))[:3]
                  if bounds is not None else np.array([0.0, 0.0, -1.0]))
        a, b = _light_segments(scene, view, 0.5 * diag, centre)
        layers.append(("lights", a, b))
    rgb = image.rgb.astype(np.float32, copy=True)
    for key, a, b in layers:
        wa, wb = _project(a, b, clip_from_view, w, h)
        cover = _splat(wa, wb, w, h, None if key == "lights" else depth)
        colour = np.asarray(palette[key], np.float32)
        for ch in range(3):  # rgb += cover·(colour - rgb), in place, a channel at a time
            plane = rgb[:, :, ch]
            plane += cover * (colour[ch] - plane)
    from dataclasses import replace

    return replace(image, rgb=rgb)
