"""The rasterization pipeline of `phong.render`, one function per stage.

    scene ─ vertex_stage ─ prepare (shading model) ─ clip_stage ─ bin_stage ─ draw_stage ─ Image

`render` reads top to bottom as that list. `phong.gl` runs the same clip, bin and draw
stages into its framebuffer (`phong.gl.draw`).
"""

from __future__ import annotations

import dataclasses
import warnings
from collections.abc import Sequence

import numpy as np

from phong import _jit
from phong.errors import InputError, PhongWarning
from phong.image import Image
from phong.lighting.layout import pack_lights, pack_materials, pack_model
from phong.lighting.terms import Term
from phong.raster.bin import bin_stage
from phong.raster.clip import clip_stage
from phong.raster.environment import environment_lighting, paint_background
from phong.raster.passes import check_passes, compute_passes
from phong.raster.request import check_memory, check_options, check_request
from phong.raster.shadows import casting_lights, shadow_maps
from phong.raster.state import CULL, raster_state
from phong.raster.targets import Progress, draw_stage, resolve_target
from phong.raster.texturing import surface_maps
from phong.raster.vertex import vertex_stage
from phong.scene.scene import Scene
from phong.shading.interpolation import apply_interpolation, check_interpolation
from phong.shading.models import SHADING_MODELS, FrameLighting


def _warn_unsupported(scene: Scene) -> None:
    """Say so when the scene asks for what this version does not draw yet."""
    unused = []
    materials = [m for o in scene.objects for m in (o.material, o.back_material) if m]
    if any(any(m.transmissive) for m in materials):
        unused.append("transmission (ray tracing)")
    if scene.environment is None and any(any(m.reflective) for m in materials):
        unused.append("reflection without an environment map (ray tracing)")
    if unused:
        warnings.warn(f"{', '.join(unused)} are not drawn by the rasterizer; the image "
                      "shows local illumination only (method = 'trace' draws them)",
                      PhongWarning, stacklevel=3)


# beyond this far/near ratio, float32 depth may round geometry in front of the far plane to
# it (1 - depth ~ near/z for z << far): `_warn_depth_precision` then looks at the vertices
DEPTH_RATIO_CHECKED = 4e6


def _warn_empty(scene: Scene) -> None:
    if scene.triangle_count() == 0:
        what = "no objects" if not scene.objects else "no triangles (its meshes have no faces)"
        warnings.warn(f"the scene has {what}: the image is the background only", PhongWarning,
                      stacklevel=3)


def _warn_depth_precision(scene: Scene, clip: np.ndarray) -> None:
    """Say so when float32 window depth rounds vertices inside the view volume to the far
    plane, where the depth test (less than the cleared 1.0) drops them: a near plane too
    small for the distance of the geometry (near = 1e-8 with a sphere 5 away draws nothing)."""
    cam = scene.camera
    if cam.projection != "perspective" or cam.far / cam.near <= DEPTH_RATIO_CHECKED:
        return
    w = clip[:, 3]
    inside = (w > 0) & (np.abs(clip[:, :3]) <= w[:, None]).all(axis=1)
    if not inside.any():
        return
    z = (clip[inside, 2] / w[inside] + 1.0) * 0.5
    lost = (z.astype(np.float32) >= np.float32(1.0)) & (w[inside] < cam.far * 0.5)
    if lost.any():
        dist = float(w[inside][lost].max())
        warnings.warn(f"near = {cam.near:g} is too small for geometry {dist:.3g} away: float32 "
                      f"depth puts {int(lost.sum())} of the {int(inside.sum())} vertices in view "
                      f"on the far plane, where they are not drawn; set near >= "
                      f"{dist * 1e-6:.3g}", PhongWarning, stacklevel=3)


def _warn_nothing_in_view(scene: Scene, face) -> None:
    """Say so when the scene has triangles and none covers a pixel sample."""
    n = scene.triangle_count()
    if n and not (face >= 0).any():
        warnings.warn(f"none of the scene's {n} triangles covers a pixel: they lie outside "
                      "the camera's view volume (eye, target, fov, near and far), are culled "
                      "back faces, or are smaller than a pixel; the image is the background "
                      "only", PhongWarning, stacklevel=3)


def _one_sample(maps):
    """`maps` for a draw at one sample per pixel (passes, shadow maps): no level-of-detail
    bias from supersampling."""
    return None if maps is None else maps._replace(lod_bias=np.zeros(1, dtype=np.float32))


METHODS = ("raster", "trace")


def _traced(scene: Scene, width: int, height: int, s: int, specular: str, bg: np.ndarray,
            background_given: bool, cull: bool, clamp: bool, progress, passes,
            shadows: bool | None, srgb: bool, term: Term | None) -> Image:
    """`render` by ray tracing: the colour traced, the passes rasterized (the camera rays'
    visibility is the rasterizer's)."""
    from phong.trace.whitted import trace, warn_untraced

    warn_untraced(scene, cull)
    _warn_empty(scene)
    first = _jit.first_use()
    env = scene.environment
    sky = env is not None and env.background and not background_given
    view_from_world = scene.camera.view_from_world()
    geo = vertex_stage(scene, view_from_world, scene.camera.clip_from_view(width / height))
    rgb, depth, coverage, _ = trace(scene, width, height, s, specular, bg, sky, clamp, shadows,
                                    progress, geo=geo, srgb=srgb, term=term)
    n = scene.triangle_count()
    if n and not coverage.any():
        warnings.warn(f"no camera ray hits any of the scene's {n} triangles: they lie outside "
                      "the camera's view (eye, target, fov, near and far); the image is the "
                      "background only", PhongWarning, stacklevel=3)
    planes = compute_passes(passes, scene, geo, "phong", view_from_world, width, height,
                            CULL["none"], scene.light_model.two_side, None)
    if "mask" in passes:
        planes["mask"] = coverage
    if first:
        _jit.mark_compiled()
    return Image(rgb=rgb, depth=depth, **planes)


def render(scene: Scene, width: int | None = None, height: int | None = None,
           shading: str | None = None, specular: str | None = None, samples: int | None = None,
           background: Sequence[float] | None = None, cull: bool | None = None,
           clamp: bool = False,
           progress: Progress | None = None, passes: Sequence[str] = (),
           shadows: bool | None = None, srgb: bool | None = None,
           method: str | None = None, interpolation: str | None = None) -> Image:
    """Render `scene` by rasterization or ray tracing; arguments left None come from the
    scene's settings.

    Parameters
    ----------
    shading : 'constant' | 'flat' | 'gouraud' | 'phong'
    specular : 'blinn' ((N·H)^n, GL's) | 'phong' ((R·V)^n, the lecture's)
    samples : 1, 4 or 16 supersamples per pixel (ordered grid, box filter)
    background : RGB behind the objects; None: the scene's, or its environment map where
        `Environment.background` is set
    cull : drop back faces; clamp : clamp lit colours to [0, 1] as GL does
    progress : called with (tiles done, tiles) after each batch of tiles
    passes : names from `phong.raster.passes.PASSES` ("depth", "linear_depth", "normals",
        "albedo", "object_id", "material_id", "mask"): planes to fill besides the colour
    shadows : None: each light casts shadows as it says (`Light.shadows`, else the scene's
        `ShadowSettings.enabled`); True: lights that do not say cast them too; False: none
    srgb : the image will be sRGB-encoded (`Image.save(srgb=True)`): colour maps (not the
        alpha, shininess, normal and bump maps, which hold values) are decoded from sRGB to
        linear first; None: the scene's `RenderSettings.srgb`. Off (GL's behaviour), texels
        are used as stored
    method : 'raster' (the pipeline below) or 'trace' (Whitted ray tracing,
        `phong.trace.whitted`: shadow rays, reflection and refraction to `Scene.trace`'s
        depth; `shading` does not apply, every hit is lit as Phong shading lights a pixel)
    interpolation : 'perspective' (GL's perspective-correct weights) or 'screen' (linear in
        window x, y: the lecture's scanline formulas; `phong.shading.interpolation`); None:
        the scene's `RenderSettings.interpolation`. The rasterizer only

    Returns
    -------
    Image with rgb (H, W, 3) float32 linear and depth (H, W) float32, top row first, and
    the passes asked for (the others None).
    """
    return _render(scene, width, height, shading, specular, samples, background, cull, clamp,
                   progress, passes, shadows, srgb, method, interpolation, None)


def render_term(scene: Scene, term: Term | None, width: int | None = None,
                height: int | None = None, shading: str | None = None,
                specular: str | None = None, samples: int | None = None,
                background: Sequence[float] | None = None, cull: bool | None = None,
                shadows: bool | None = None, srgb: bool | None = None,
                method: str | None = None, interpolation: str | None = None,
                window: tuple[int, int] | None = None, frame: dict | None = None) -> Image:
    """`render` of one term of the equation alone (`phong.lighting.terms`; None: all of
    them), unclamped: the terms of a frame add up to its unclamped render.

    window : (x, y), one pixel (top-left origin) to draw, the rest left as the background
        (the rasterizer only: `phong.probe`); frame : a dict that receives the frame's
        geometry ("geo"), packed lighting ("lighting") and shading inputs ("inputs")
    """
    if term is not None:
        from phong.lighting.terms import check_term

        check_term(term, len(scene.lights) if isinstance(scene, Scene) else 0)
    return _render(scene, width, height, shading, specular, samples, background, cull, False,
                   None, (), shadows, srgb, method, interpolation, term, window, frame)


def _render(scene, width, height, shading, specular, samples, background, cull, clamp,
            progress, passes, shadows, srgb, method, interpolation, term: Term | None,
            window: tuple[int, int] | None = None, frame: dict | None = None) -> Image:
    if not isinstance(scene, Scene):
        raise InputError(f"scene is {type(scene).__name__}; expected a phong.Scene (build one, "
                         "or phong.load_scene(path))", where="argument scene")
    for key, value in (("shadows", shadows), ("srgb", srgb)):
        if value is not None and not isinstance(value, bool):
            raise InputError(f"{key} = {value!r}; expected None, True or False",
                             where=f"argument {key}")
    st = scene.settings
    width = st.width if width is None else width
    height = st.height if height is None else height
    shading = shading or st.shading
    specular = specular or st.specular
    samples = st.samples if samples is None else samples
    background_given = background is not None  # the argument paints over an environment
    background = st.background if background is None else background
    cull = st.cull if cull is None else cull
    s = check_request(width, height, samples, shading, specular)
    bg = check_options(background, cull, clamp, progress)
    passes = check_passes(passes)
    interpolation = check_interpolation(st.interpolation if interpolation is None
                                        else interpolation)
    method = st.method if method is None else method
    if method not in METHODS:
        raise InputError(f"method = {method!r}; expected one of {', '.join(METHODS)}",
                         where="argument method")
    check_memory(scene.triangle_count(), sum(o.mesh.positions.shape[0] for o in scene.objects),
                 width, height, passes)
    if method == "trace" and (window is not None or frame is not None):
        raise InputError("a probe of a traced frame is not supported yet; expected "
                         "method = 'raster'", where="argument method")
    if method == "trace":
        if interpolation != "perspective":
            warnings.warn(f"interpolation = {interpolation!r} applies to the rasterizer; rays "
                          "interpolate on the triangle they hit (perspective-correct)",
                          PhongWarning, stacklevel=3)
        return _traced(scene, width, height, s, specular, bg, background_given, cull, clamp,
                       progress, passes, shadows, st.srgb if srgb is None else srgb, term)
    _warn_unsupported(scene)
    _warn_empty(scene)
    first = _jit.first_use()
    view_from_world = scene.camera.view_from_world()
    clip_from_view = scene.camera.clip_from_view(width / height)
    two_side = scene.light_model.two_side
    scissor = None
    if window is not None:  # the pixel's samples, in window coordinates (y up)
        scissor = (window[0] * s, (height - 1 - window[1]) * s, s, s)
    state = raster_state(width * s, height * s, cull=CULL["back" if cull else "none"],
                         two_side=two_side, clamp=clamp, scissor=scissor)

    geo = vertex_stage(scene, view_from_world, clip_from_view)
    _warn_depth_precision(scene, geo.vertices.clip)
    lights = pack_lights(scene.lights, view_from_world)
    model = pack_model(scene.light_model, specular)
    if term is not None:
        lights, model = term.lights(lights), term.model(model)
    lighting = FrameLighting(lights=lights, model=model, mats=pack_materials(geo.materials),
                             two_sided=two_side, clamp=clamp)
    maps = surface_maps(scene, geo, shading, s, view_from_world,
                        srgb=st.srgb if srgb is None else srgb)
    shadowed = casting_lights(scene, shadows)
    if shadowed.any() and shading != "constant":
        lighting = dataclasses.replace(lighting, shadows=shadow_maps(
            geo.vertices.view_pos, geo.faces, lighting.lights, shadowed, scene.shadows,
            _one_sample(maps)))
    inputs = SHADING_MODELS[shading].prepare(geo, lighting)
    env = environment_lighting(scene.environment, geo, scene.camera, view_from_world)
    sky = scene.environment if (scene.environment is not None and scene.environment.background
                                and not background_given) else None
    if term is not None:  # one term: the reflection's, the background's, or neither
        env = env if term.reflected else None
        if not term.background:
            sky, bg = None, np.zeros(3, np.float32)
    setup = clip_stage(geo.vertices.clip, geo.faces, state)
    apply_interpolation(setup, interpolation)
    if window is None:  # (a probe's one pixel may well show no triangle)
        _warn_nothing_in_view(scene, setup.face)
    bins = bin_stage(setup, width * s, height * s)
    target = resolve_target(width, height, s, (0.0, 0.0, 0.0) if sky else bg,
                            coverage="mask" in passes or sky is not None)
    draw_stage(setup, bins, state, inputs, target, progress, maps, env)
    if frame is not None:
        frame.update(geo=geo, lighting=lighting, inputs=inputs, maps=maps, setup=setup,
                     state=state, view_from_world=view_from_world, shading=shading,
                     interpolation=interpolation, samples=s)
    if sky is not None:
        paint_background(target.rgb, target.coverage, sky, scene.camera)
    planes = compute_passes(passes, scene, geo, shading, view_from_world, width, height,
                            state.cull, two_side, _one_sample(maps), interpolation)
    if "mask" in passes:
        planes["mask"] = target.coverage
    if first:
        _jit.mark_compiled()
    return Image(rgb=target.rgb, depth=target.depth, **planes)
