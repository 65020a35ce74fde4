"""The per-pixel probe: what one pixel shows and how its colour is made.

    p = phong.probe(scene, 200, 150, shading="phong")
    print(p.report())          # or p.as_dict() (JSON-ready), `phong probe SCENE X Y --json`

For pixel (x, y) (top-left origin, as in the image): the object and triangle at the pixel
centre, the barycentric weights there, the interpolated point and normal (before and after
renormalisation), and per light L, V, H (and R), the distance d, att_i, spot_i, N·L, f_i
and the ambient, diffuse and specular colours it adds; then the emission, the global
ambient, the sum before and after clamping and the value written (8-bit and float).

The colours are the renderer's own: each term is drawn alone by the one lighting kernel at
this pixel only (`render_term` with a one-pixel window), so they add up to the pixel exactly
as `phong.terms` adds up the image; the value is the rendered pixel's (with supersampling,
the mean of its samples, and each term likewise). S_i is the share of light i's diffuse
term that its shadows leave (the term with shadows over the term without; 1 for a light
that casts none). The geometric quantities (L, H, d, att_i, ...) are computed here, in
float64, at the pixel centre. Under Phong shading (and traced) the equation is evaluated
there, so they reproduce the colours (per sample: at the samples); under Gouraud shading it
is evaluated at the triangle's vertices (their lit colours are listed, and interpolated),
under flat shading at the face's centroid, under constant shading at the object's centre,
so there the quantities at the pixel centre are for reference only and need not give its
colours.

Traced (method "trace"), the pixel's own camera rays are followed (`PixelTracer`: the same
rays, seeds and sums as the traced frame's) and each sample's tree of rays is listed: per
ray its kind, origin, direction, weight, what it hits and the light it adds; the terms are
the first hits' local terms, "reflected", "transmitted" and the background.
"""

from __future__ import annotations

import json
import math
import warnings
from typing import Any

import numpy as np

from phong.errors import InputError, PhongWarning
from phong.lighting import layout as L
from phong.lighting.terms import LIGHT_TERMS, Term
from phong.scene.scene import Scene


def _vec(a) -> list[float]:
    return [float(v) for v in np.asarray(a, dtype=np.float64).reshape(-1)]


def _unit(v: np.ndarray) -> tuple[np.ndarray, float]:
    n = float(np.linalg.norm(v))
    return (v / n if n > 0.0 else v * 0.0), n


class Probe:
    """One pixel's probe (`probe`): `info` holds every value by name (`as_dict`)."""

    def __init__(self, info: dict[str, Any]):
        self.info = info

    def as_dict(self) -> dict[str, Any]:
        """The probe's values (floats, lists, strings): what `--json` prints."""
        return self.info

    def to_json(self) -> str:
        """`as_dict()` as indented JSON."""
        return json.dumps(self.info, indent=2)

    @property
    def value(self) -> list[float]:
        """The pixel's rgb as rendered (linear, unclamped)."""
        return self.info["value"]["unclamped"]

    def __repr__(self) -> str:
        i = self.info
        what = i["object"]["name"] if i.get("object") else "background"
        return f"Probe(pixel ({i['pixel'][0]}, {i['pixel'][1]}): {what})"

    def report(self) -> str:
        """A readable account of the pixel, one quantity per line."""
        i = self.info
        f3 = _fmt
        lines = [f"pixel ({i['pixel'][0]}, {i['pixel'][1]}) of {i['size'][0]}x{i['size'][1]}, "
                 f"{i['method']}, {i['shading']} shading, {i['specular']} specular, "
                 f"{i['samples']} sample(s) per pixel, {i['interpolation']} interpolation"]
        if i.get("object") is None:
            lines.append("shows the background (no surface at the pixel centre)")
        else:
            o, g = i["object"], i["geometry"]
            lines += [f"object     [{o['index']}] {o['name']}, triangle {o['triangle']} "
                      f"(vertices {', '.join(map(str, o['vertices']))}), "
                      f"{'back' if o['back_face'] else 'front'} face, material "
                      f"{o['material']}",
                      f"weights    {f3(g['barycentric'])} (perspective-correct"
                      if i["interpolation"] == "perspective" else
                      f"weights    {f3(g['barycentric'])} (screen-space",
                      ]
            lines[-1] += " barycentrics of the three vertices at the pixel centre)"
            lines += [f"point      view {f3(g['point_view'])}, world {f3(g['point_world'])}, "
                      f"window depth {g['depth']:.6f}",
                      f"normal     interpolated {f3(g['normal_interpolated'])} (length "
                      f"{g['normal_length']:.6f}), renormalised {f3(g['normal'])}",
                      f"face       normal {f3(g['face_normal'])}; the model lights with "
                      f"N = {f3(g['lit_normal'])}",
                      f"viewer     V = {f3(g['viewer'])}"]
            for k, li in enumerate(i["lights"]):
                lines.append(f"light {k}    {li['type']}: L = {f3(li['L'])}"
                             + (f", d = {li['d']:.6g}" if li["d"] is not None else "")
                             + f", att = {li['att']:.6g}, spot = {li['spot']:.6g}, "
                             f"N·L = {li['NdotL']:.6f}, f = {li['f']:g}, S = "
                             + ("-" if li["S"] is None else f"{li['S']:.4g}"))
                lines.append(f"           H = {f3(li['H'])}, N·H = {li['NdotH']:.6f}; R = "
                             f"{f3(li['R'])}, R·V = {li['RdotV']:.6f}; "
                             f"{li['specular_form']}^n = {li['specular_factor']:.6g}")
                lines.append(f"           ambient {f3(li['ambient'])}  diffuse "
                             f"{f3(li['diffuse'])}  specular {f3(li['specular'])}")
            if "vertex_colors" in i:
                lines.append("vertices   lit colours " + "; ".join(
                    f3(c) for c in i["vertex_colors"]) + f"; interpolated "
                    f"{f3(i['interpolated_color'])}")
            if "face_color" in i:
                lines.append(f"face       lit colour {f3(i['face_color'])}")
        if i.get("rays"):
            lines.append(f"rays       sample 0 of {len(i['rays'])} (--json has every "
                         "sample's tree); each ray: its weight, what it hits, the light it adds")
            stack = [(i["rays"][0], 1)]
            while stack:
                node, depth = stack.pop()
                hit = node["hit"]
                where = (f"hits [{hit['object']}] {hit['name']} triangle {hit['triangle']} at "
                         f"t = {hit['t']:.4g}" if hit else "escapes")
                lines.append(f"{'  ' * depth}{node['kind']:<11} weight {f3(node['weight'])} "
                             f"{where}, adds {f3(node['adds'])}")
                stack += [(c, depth + 1) for c in reversed(node["rays"])]
        t = i["terms"]
        for name in ("emission", "global_ambient", "reflected", "transmitted", "background"):
            if name in t:
                lines.append(f"{name.replace('_', ' '):<15}{f3(t[name])}")
        v = i["value"]
        lines += [f"sum            {f3(v['sum_of_terms'])} (of the terms above)",
                  f"value          {f3(v['unclamped'])} unclamped, {f3(v['clamped'])} "
                  f"clamped, {v['uint8']} in 8 bits"]
        return "\n".join(lines)


def _fmt(v) -> str:
    return "(" + ", ".join(f"{x:.6f}" for x in v) + ")"


def probe(scene: Scene, x: int, y: int, width: int | None = None, height: int | None = None,
          shading: str | None = None, specular: str | None = None, samples: int | None = None,
          shadows: bool | None = None, srgb: bool | None = None,
          interpolation: str | None = None, method: str | None = None) -> Probe:
    """Probe pixel (x, y), top-left origin, of `scene` rendered with these arguments (as
    `phong.render`'s): a `Probe` (the module's docstring says what). With method "trace"
    the pixel's rays are traced alone and `info["rays"]` lists each sample's tree of rays."""
    from phong.raster.pipeline import render_term
    from phong.raster.request import check_request

    if not isinstance(scene, Scene):
        raise InputError(f"scene is {type(scene).__name__}; expected a phong.Scene",
                         where="argument scene")
    st = scene.settings
    w = st.width if width is None else width
    h = st.height if height is None else height
    shading = shading or st.shading
    specular = specular or st.specular
    check_request(w, h, st.samples if samples is None else samples, shading, specular)
    for name, v, n in (("x", x, w), ("y", y, h)):
        if isinstance(v, bool) or not isinstance(v, int | np.integer):
            raise InputError(f"{name} = {v!r}; expected a whole number of pixels",
                             where=f"argument {name}")
        if not 0 <= v < n:
            raise InputError(f"pixel {name} = {v} is outside the {w}x{h} image (0..{n - 1}); "
                             "expected a pixel inside it", where=f"argument {name}")
    x, y = int(x), int(y)
    method = st.method if method is None else method
    if method not in ("raster", "trace"):
        raise InputError(f"method = {method!r}; expected raster or trace", where="argument method")
    for key, flag in (("shadows", shadows), ("srgb", srgb)):
        if flag is not None and not isinstance(flag, bool):
            raise InputError(f"{key} = {flag!r}; expected None, True or False",
                             where=f"argument {key}")
    from phong.pictures.terms import frame_terms

    chosen = frame_terms(scene, method, per_light=True)
    info: dict[str, Any] = {"object": None}
    if method == "trace":
        value, pixel_term, frame = _traced(scene, x, y, w, h, specular, samples, shadows, srgb,
                                           interpolation, info)
    else:
        kw: dict[str, Any] = dict(width=w, height=h, shading=shading, specular=specular,
                                  samples=samples, shadows=shadows, srgb=srgb, method="raster",
                                  interpolation=interpolation, window=(x, y))
        frame = {}
        full = render_term(scene, None, frame=frame, **kw)
        value = full.rgb[y, x].astype(np.float64)

        def pixel_term(t: Term, **over) -> np.ndarray:
            return render_term(scene, t, **{**kw, **over}).rgb[y, x].astype(np.float64)

    # the frame's arrays live in reused scratch memory: read them before the next render
    _geometry(info, scene, frame, x, y, w, h, specular, method)
    terms: dict[str, list[float]] = {}
    per_light: list[dict[str, Any]] = [{} for _ in scene.lights]
    total = np.zeros(3)
    with warnings.catch_warnings():  # the full render said it once
        warnings.simplefilter("ignore", PhongWarning)
        # decal and replace textures put their texels in every term's render: taken out of
        # the others, they are the "texture" term (`phong.lighting.terms`)
        z: np.ndarray = (pixel_term(Term("texture")) if chosen[-1].name == "texture"
                         else np.zeros(3))
        for t in chosen:
            part = z if t.name == "texture" else pixel_term(t) - z
            total += part
            if t.light is not None:
                per_light[t.light][t.name] = _vec(part)
            else:
                terms[t.name] = _vec(part)
        shadowed = _shadowed(scene, shadows, method)
        for i, li in enumerate(per_light):  # S_i: the diffuse term's share left by shadows
            d = np.asarray(li.get("diffuse", np.zeros(3)))
            if not shadowed[i]:
                li["S"] = 1.0
                continue
            free = pixel_term(Term("diffuse", i), shadows=False) - z
            li["S"] = float(d.max() / free.max()) if free.max() > 0.0 else None
    clamped = np.clip(value, 0.0, 1.0)
    from phong.image import _encode

    eight = _encode(value.astype(np.float32)[None, None], 255.0, np.uint8,
                    bool(st.srgb if srgb is None else srgb))[0, 0]
    info.update({
        "pixel": [x, y], "size": [w, h], "method": method,
        "shading": "phong (per hit)" if method == "trace" else shading, "specular": specular,
        "samples": int(frame["samples"]) ** 2, "interpolation": frame["interpolation"],
        "terms": terms,
        "value": {"unclamped": _vec(value), "clamped": _vec(clamped),
                  "uint8": [int(v) for v in eight],
                  "sum_of_terms": _vec(total)}})
    for li, colours in zip(info.get("lights", []), per_light, strict=False):
        for name in LIGHT_TERMS:
            li[name] = colours.get(name, [0.0] * 3)
        li["S"] = colours["S"]
    return Probe(dict(sorted(info.items(), key=lambda kv: ORDER.index(kv[0]))))


ORDER = ("pixel", "size", "method", "shading", "specular", "samples", "interpolation",
         "object", "geometry", "lights", "vertex_colors", "interpolated_color", "face_color",
         "rays", "terms", "value")


def _traced(scene: Scene, x: int, y: int, w: int, h: int, specular: str, samples, shadows,
            srgb, interpolation, info: dict):
    """A traced pixel: its value, a function giving one term's value there, and the frame
    `_geometry` reads; info["rays"] receives each sample's tree of rays."""
    from types import SimpleNamespace

    from phong.lighting.layout import pack_lights, pack_model
    from phong.raster.request import SAMPLES
    from phong.raster.state import CULL, raster_state
    from phong.trace.whitted import PixelTracer

    st = scene.settings
    n = st.samples if samples is None else samples
    grid = SAMPLES[n]
    env = scene.environment
    sky = env is not None and env.background
    bg = np.asarray(st.background, np.float32)
    use_srgb = bool(st.srgb if srgb is None else srgb)
    if interpolation not in (None, "perspective"):
        raise InputError(f"interpolation = {interpolation!r} applies to the rasterizer; a traced "
                         "pixel is interpolated on the triangle its ray hits",
                         where="argument interpolation")
    from phong.raster.request import check_memory

    check_memory(scene.triangle_count(), sum(o.mesh.positions.shape[0] for o in scene.objects),
                 w * grid, h * grid, ())  # the camera rays' visibility, for the hybrid mode
    tracer = PixelTracer(scene, w, h, grid, specular, bg, sky, x, y, use_srgb)
    rgb, log = tracer.trace(shadows)
    geo = tracer.geo
    view = scene.camera.view_from_world()
    frame = {"geo": geo, "maps": None, "interpolation": "perspective", "shading": "phong",
             "samples": grid, "view_from_world": view, "inputs": None,
             "state": raster_state(w, h, cull=CULL["none"], two_side=scene.light_model.two_side),
             "lighting": SimpleNamespace(lights=pack_lights(scene.lights, view),
                                         model=pack_model(scene.light_model, specular))}
    info["rays"] = _ray_trees(scene, geo, log, grid * grid)

    def pixel_term(t: Term, **over) -> np.ndarray:
        return tracer.trace(over.get("shadows", shadows), t)[0].astype(np.float64)

    return rgb.astype(np.float64), pixel_term, frame


def _ray_trees(scene: Scene, geo, log: list[dict], per: int) -> list[dict]:
    """Each sample's tree of rays from the bounces' log: per ray its kind (camera, reflected,
    transmitted), origin and direction (view space), weight, what it hit (object, triangle,
    t) or that it escaped, the light it adds (weight times what it found), and its rays."""
    nodes: list[list[dict]] = []
    for b, entry in enumerate(log):
        row = []
        for i in range(entry["sample"].shape[0]):
            f = int(entry["face"][i])
            node: dict[str, Any] = {
                "kind": "camera", "origin": _vec(entry["origin"][i]),
                "direction": _vec(entry["direction"][i]), "weight": _vec(entry["weight"][i]),
                "adds": _vec(entry["color"][i]), "rays": []}
            if f >= 0:
                o = int(geo.face_obj[f])
                node["hit"] = {"object": o, "name": scene.objects[o].name,
                               "triangle": f - int(np.searchsorted(geo.face_obj, o)),
                               "t": float(entry["t"][i])}
            else:
                node["hit"] = None
            if b == 0:
                node["sample"] = int(entry["sample"][i] - log[0]["sample"][0])
            row.append(node)
        if b > 0:
            for j, r in enumerate(log[b - 1]["children"]):
                parent = nodes[b - 1][int(r) // 2]
                row[j]["kind"] = "reflected" if r % 2 == 0 else "transmitted"
                parent["rays"].append(row[j])
        nodes.append(row)
    return nodes[0] if nodes else []


def _visible(frame: dict, w: int, h: int, x: int, y: int) -> tuple[int, np.ndarray]:
    """The face at the pixel centre and its three weights there (-1 for none)."""
    from phong.raster.bin import bin_stage
    from phong.raster.clip import clip_stage
    from phong.raster.pipeline import _one_sample
    from phong.raster.state import raster_state
    from phong.raster.targets import draw_stage, visibility_target
    from phong.shading.interpolation import apply_interpolation

    geo, st = frame["geo"], frame["state"]
    state = raster_state(w, h, cull=st.cull, two_side=st.two_side, scissor=(x, h - 1 - y, 1, 1))
    setup = clip_stage(geo.vertices.clip, geo.faces, state)
    apply_interpolation(setup, frame["interpolation"])
    target = visibility_target(w, h)
    target.face_id[...] = -1
    draw_stage(setup, bin_stage(setup, w, h), state, None, target,
               maps=_one_sample(frame["maps"]))
    return int(target.face_id[y, x]), target.bary[y, x].astype(np.float64)


def _shadowed(scene: Scene, shadows: bool | None, method: str) -> list[bool]:
    """Which lights cast shadows in this frame: the rasterizer's shadow maps or the tracer's
    shadow rays (each method's rule for `shadows`)."""
    if method == "trace":
        from phong.trace.whitted import casting

        return [bool(v) for v in casting(scene, shadows)]
    from phong.raster.shadows import casting_lights

    return [bool(v) for v in casting_lights(scene, shadows)]


def _geometry(info: dict, scene: Scene, frame: dict, x: int, y: int, w: int, h: int,
              specular: str, method: str) -> None:
    """Fill info's object, geometry and lights: the surface at the pixel centre, and the
    equation's quantities there."""
    face, bary = _visible(frame, w, h, x, y)
    if face < 0:
        return
    geo, lit = frame["geo"], frame["lighting"]
    o = int(geo.face_obj[face])
    first_face = int(np.searchsorted(geo.face_obj, o))
    idx = [int(i) for i in geo.faces[face]]
    vp = geo.vertices.view_pos[idx].astype(np.float64)
    vn = geo.vertices.view_nrm[idx].astype(np.float64)
    p = bary @ vp
    n_raw = bary @ vn
    n_unit, n_len = _unit(n_raw)
    g = np.cross(vp[1] - vp[0], vp[2] - vp[0])
    if geo.obj_mirror[o]:
        g = -g
    g_unit, _ = _unit(g)
    ortho = scene.camera.projection != "perspective"
    back = bool(g @ (np.array([0.0, 0.0, 1.0]) if ortho else -vp[0]) < 0.0)
    if geo.obj_mirror[o] and method == "raster":  # the raster's rule: the window winding;
        back = not back  # a ray's: the (corrected) face normal against the ray
    two_side = bool(frame["state"].two_side)
    side = 1 if (back and two_side) else 0
    shading = frame["shading"]
    lit_n = g_unit if shading in ("flat", "constant") else n_unit
    if side == 1:
        lit_n = -lit_n
    row = int(geo.obj_mat[o, side])
    material = geo.materials[row] if row < len(geo.materials) else None
    world_from_view = np.linalg.inv(frame["view_from_world"])
    model = lit.model
    local = model[L.MODEL_LOCAL_VIEWER] != 0.0
    v_dir = _unit(-p)[0] if local else np.array([0.0, 0.0, 1.0])
    obj = scene.objects[o]
    info["object"] = {"index": o, "name": obj.name, "triangle": face - first_face,
                      "vertices": [i - int(np.searchsorted(geo.vert_obj, o)) for i in idx],
                      "back_face": back, "material": getattr(material, "name", "default")}
    clip = geo.vertices.clip[idx]
    zw = clip[:, 2] / clip[:, 3]
    info["geometry"] = {
        "barycentric": _vec(bary), "point_view": _vec(p),
        "point_world": _vec(world_from_view[:3, :3] @ p + world_from_view[:3, 3]),
        "depth": float(0.5 * (bary @ zw) + 0.5) if frame["interpolation"] == "screen"
        else float(0.5 * (bary @ (clip[:, 2])) / (bary @ clip[:, 3]) + 0.5),
        "normal_interpolated": _vec(n_raw), "normal_length": n_len, "normal": _vec(n_unit),
        "face_normal": _vec(g_unit), "lit_normal": _vec(lit_n), "viewer": _vec(v_dir)}
    shin = float(material.shininess) if material is not None else 0.0
    lights = []
    for i, light in enumerate(scene.lights):
        r = lit.lights[i].astype(np.float64)
        pos = r[L.LIGHT_POSITION:L.LIGHT_POSITION + 3]
        positional = r[L.LIGHT_POSITIONAL] != 0.0
        d = None
        att = 1.0
        if positional:
            ldir, d = _unit(pos - p)
            k0, k1, k2 = r[L.LIGHT_ATTENUATION:L.LIGHT_ATTENUATION + 3]
            den = k0 + k1 * d + k2 * d * d
            att = 1.0 / den if den > 0.0 else 0.0
        else:
            ldir = pos
        spot = 1.0
        if r[L.LIGHT_IS_SPOT] != 0.0:
            cos_a = -float(ldir @ r[L.LIGHT_SPOT_DIRECTION:L.LIGHT_SPOT_DIRECTION + 3])
            if cos_a < r[L.LIGHT_SPOT_COS_CUTOFF]:
                spot = 0.0
            elif r[L.LIGHT_SPOT_EXPONENT] != 0.0:
                spot = max(cos_a, 0.0) ** float(r[L.LIGHT_SPOT_EXPONENT])
        ndl = float(lit_n @ ldir)
        hv, _ = _unit(ldir + v_dir)
        rv = 2.0 * ndl * lit_n - ldir
        ndh = float(lit_n @ hv)
        rdv = float(rv @ v_dir)
        base = max(rdv if specular == "phong" else ndh, 0.0)
        factor = base ** shin if shin != 0.0 else 1.0
        lights.append({
            "type": light.type, "L": _vec(ldir), "d": d, "att": att, "spot": spot,
            "NdotL": ndl, "f": 1.0 if ndl > 0.0 else 0.0, "H": _vec(hv), "NdotH": ndh,
            "R": _vec(rv), "RdotV": rdv, "specular_form": "(R·V)" if specular == "phong"
            else "(N·H)", "specular_factor": factor if ndl > 0.0 else 0.0})
    info["lights"] = lights
    inputs = frame["inputs"]
    kind = type(inputs).__name__
    if kind == "VertexColors":
        c = inputs.colors[idx, side].astype(np.float64)
        rgb = c[:, :3] + c[:, 4:7]  # primary + secondary
        info["vertex_colors"] = [_vec(v) for v in rgb]
        info["interpolated_color"] = _vec(bary @ rgb)
    elif kind == "FaceColors":
        c = inputs.colors[int(inputs.key[face]), side].astype(np.float64)
        info["face_color"] = _vec(c[:3] + c[4:7])
    if not math.isfinite(n_len):
        info["geometry"]["normal_length"] = None
