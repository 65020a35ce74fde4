"""Compile the kernels ahead of the first render: `phong warmup`, `phong.warmup()`.

The kernels are compiled on first use and kept in numba's cache (once per installation and
machine). A container image or a CI job that runs `phong warmup` once, after `pip install`,
gives every later process a warm first render (about a second for the teapot, against 15 s
cold on 2 cores). Each part renders small images through the code paths it names, so that
every specialisation those paths compile is in the cache afterwards.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable

import numpy as np

PARTS = ("render", "gl", "textures", "shadows", "trace")
DEFAULT_PARTS = ("render", "gl")


def _render() -> None:
    """phong.render: every shading model, Blinn and Phong specular, 1 and 4 samples, one-
    and two-sided lighting, screen-space interpolation, back-face culling."""
    import phong
    from phong.scene.shapes import sphere

    obj = phong.Object(sphere(slices=12, stacks=6))
    lights = [phong.Light(), phong.Light(type="point", position=(2.0, 2.0, 3.0)),
              phong.Light(type="spot", position=(0.0, 3.0, 2.0),
                          spot_direction=(0.0, -1.0, -0.6), spot_cutoff=40.0)]
    scene = phong.Scene(lights=lights, objects=[obj])
    two_sided = scene.replace(light_model=phong.LightModel(two_side=True))
    for shading in phong.SHADING_MODELS:
        for s in (scene, two_sided):
            phong.render(s, 24, 16, shading=shading)
    phong.render(scene, 24, 16, shading="phong", specular="phong", samples=4, cull=True)
    phong.render(scene, 24, 16, shading="gouraud", interpolation="screen")


def _gl() -> None:
    """phong.gl: a lit, smooth- and flat-shaded frame of triangles, quads, lines and points,
    with colour material and two-sided lighting, read back."""
    from phong import gl

    gl.Context(32, 24)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    for model, two in ((gl.GL_SMOOTH, False), (gl.GL_FLAT, True)):
        gl.glShadeModel(model)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(two))
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((-0.8, -0.8), (0.8, -0.8), (0.0, 0.8)):
            gl.glColor3f(0.8, 0.4, 0.2)
            gl.glNormal3f(0.0, 0.0, 1.0)
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)):
            gl.glVertex3f(x, y, -0.2)
        gl.glEnd()
        gl.glDisable(gl.GL_LIGHTING)
        gl.glBegin(gl.GL_LINES)
        gl.glVertex3f(-1.0, 0.0, 0.0)
        gl.glVertex3f(1.0, 0.0, 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex3f(0.0, 0.0, 0.0)
        gl.glEnd()
        gl.glEnable(gl.GL_LIGHTING)
        gl.glFinish()
    gl.glReadPixels(0, 0, 32, 24, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)


def _checker() -> np.ndarray:
    return np.kron((np.indices((4, 4)).sum(axis=0) % 2)[..., None] * np.ones(3),
                   np.ones((4, 4, 1))).astype(np.float32)


def _textures() -> None:
    """Diffuse maps (trilinear, Gouraud and Phong shading) in phong.render and phong.gl."""
    import phong
    from phong import gl
    from phong.scene.shapes import plane

    mat = phong.Material(texture=phong.Texture(_checker(), "warm-up checker"))
    scene = phong.Scene(lights=[phong.Light()],
                        objects=[phong.Object(plane(), mat,
                                              transform=phong.transform_matrix(
                                                  rotate=(60.0, 0.0, 0.0)))])
    for shading in ("gouraud", "phong"):
        phong.render(scene, 24, 16, shading=shading)
    gl.Context(16, 16)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
    texels = (np.dstack([_checker(), np.ones((16, 16))]) * 255).astype(np.uint8)
    for level in range(5):  # RGBA: rows of 4-byte texels meet GL_UNPACK_ALIGNMENT at 1x1
        size = 16 >> level
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, size, size, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(texels[::1 << level,
                                                                         ::1 << level]))
    gl.glBegin(gl.GL_QUADS)
    for u, v in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glTexCoord2f(u, v)
        gl.glVertex3f(2 * u - 1.0, 2 * v - 1.0, 0.0)
    gl.glEnd()
    gl.glFinish()


def _shadows() -> None:
    """Shadow maps of directional, spot and point lights, Gouraud and Phong shading."""
    import phong
    from phong.scene.shapes import plane, sphere

    lights = [phong.Light(direction=(0.3, 1.0, 0.2), shadows=True),
              phong.Light(type="spot", position=(0.0, 3.0, 1.0),
                          spot_direction=(0.0, -1.0, -0.3), spot_cutoff=40.0, shadows=True),
              phong.Light(type="point", position=(1.0, 2.0, 1.0), shadows=True)]
    scene = phong.Scene(lights=lights, objects=[
        phong.Object(sphere(slices=12, stacks=6)),
        phong.Object(plane(size=6.0), transform=phong.transform_matrix(translate=(0, -1, 0)))],
        shadows=phong.ShadowSettings(resolution=64))
    for shading in ("gouraud", "phong"):
        phong.render(scene, 24, 16, shading=shading)


def _trace() -> None:
    """The Whitted ray tracer: shadow rays, a mirror and a glass sphere."""
    import phong
    from phong.scene.shapes import plane, sphere

    glass = phong.Material(diffuse=(0.1, 0.1, 0.1), transmissive=(0.9, 0.9, 0.9), ior=1.5)
    mirror = phong.Material(diffuse=(0.1, 0.1, 0.1), reflective=(0.8, 0.8, 0.8))
    scene = phong.Scene(lights=[phong.Light(type="point", position=(1.0, 3.0, 2.0))], objects=[
        phong.Object(sphere(slices=12, stacks=6), glass),
        phong.Object(sphere(slices=12, stacks=6), mirror,
                     transform=phong.transform_matrix(translate=(1.5, 0.0, -1.0))),
        phong.Object(plane(size=6.0), transform=phong.transform_matrix(translate=(0, -1, 0)))])
    phong.render(scene, 24, 16, method="trace")


_PARTS: dict[str, Callable[[], None]] = {"render": _render, "gl": _gl, "textures": _textures,
                                         "shadows": _shadows, "trace": _trace}


def part_names(parts: Iterable[str]) -> list[str]:
    """The parts named, 'all' expanded, each once; InputError for an unknown name."""
    from phong.errors import InputError

    if isinstance(parts, str):
        parts = [parts]
    try:
        names = list(parts)
    except TypeError:
        raise InputError(f"parts = {parts!r}; expected names from {', '.join(PARTS)} or "
                         "all") from None
    unknown = [n for n in names if not isinstance(n, str) or (n not in _PARTS and n != "all")]
    if unknown:
        raise InputError(f"unknown warm-up part {unknown[0]!r}; expected one of "
                         f"{', '.join(PARTS)} or all")
    return list(PARTS) if "all" in names else list(dict.fromkeys(names))


def warmup(parts: Iterable[str] = DEFAULT_PARTS,
           report: Callable[[str, float], None] | None = None) -> dict[str, float]:
    """Compile the kernels of `parts` into numba's cache; returns the seconds each took.

    parts : names from PARTS ('render', 'gl', 'textures', 'shadows', 'trace'); 'all' for
        every one. report(part, seconds) is called as each part finishes.
    Parts already compiled take well under a second. Raises InputError for an unknown name.
    """
    from phong import _jit

    names = part_names(parts)
    announce = _jit.ANNOUNCE
    _jit.ANNOUNCE = False  # the warm-up is the announced wait
    seconds: dict[str, float] = {}
    try:
        for name in names:
            t = time.perf_counter()
            _PARTS[name]()
            seconds[name] = time.perf_counter() - t
            if report is not None:
                report(name, seconds[name])
    finally:
        _jit.ANNOUNCE = announce
    _jit.mark_compiled()
    return seconds
