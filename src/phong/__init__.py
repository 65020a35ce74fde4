"""phong: the classic shading system of computer graphics, as a headless Python renderer.

    scene = phong.load_scene("examples/teapot.toml")
    img = phong.render(scene, width=800, height=600, shading="phong", samples=4)
    img.save("teapot.png")
"""

import os
from collections.abc import Callable, Iterable

from phong.errors import InputError, PhongError, ResourceError
from phong.image import Image
from phong.io.meshfiles import load_mesh
from phong.pictures import compare, overlay, probe, profile, show, terms
from phong.raster.pipeline import render
from phong.scene.camera import Camera
from phong.scene.lights import Light, LightModel
from phong.scene.materials import Material
from phong.scene.mesh import Mesh
from phong.scene.scene import Object, RenderSettings, Scene, transform_matrix
from phong.scene.shadowing import ShadowSettings
from phong.scene.tracing import TraceSettings
from phong.shading.models import SHADING_MODELS
from phong.texture.environment import Environment
from phong.texture.images import Texture

__version__ = "0.1.0"

__all__ = [
    "Camera", "Environment", "Image", "InputError", "Light", "LightModel", "Material", "Mesh",
    "Object", "PhongError", "RenderSettings", "ResourceError", "SHADING_MODELS", "Scene",
    "ShadowSettings", "Texture", "TraceSettings", "render", "transform_matrix", "load_mesh",
    "load_scene", "compare", "overlay", "probe", "profile", "show", "terms", "warmup",
    "__version__",
]


def warmup(parts: Iterable[str] = ("render", "gl"),
           report: Callable[[str, float], None] | None = None) -> dict[str, float]:
    """Compile the kernels of `parts` into numba's cache now (`phong.precompile.warmup`):
    'render', 'gl', 'textures', 'shadows', 'trace', or 'all'; the seconds each took."""
    from phong.precompile import warmup as _warmup

    return _warmup(parts, report)


def load_scene(path: str | os.PathLike) -> Scene:
    """A Scene from a TOML or JSON scene file (its keys: docs/scene-files.md); mesh and
    texture paths in it are relative to the file. InputError names the file and key."""
    from phong.io.scenefile import load_scene as _load

    return _load(path)
