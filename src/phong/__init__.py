"""phong: the classic shading system of computer graphics, as a headless Python renderer.

    scene = phong.load_scene("examples/teapot.toml")
    img = phong.render(scene, width=800, height=600, shading="phong", samples=4)
    img.save("teapot.png")
"""

from phong.errors import InputError, PhongError, ResourceError
from phong.image import Image
from phong.raster.pipeline import render
from phong.scene.camera import Camera
from phong.scene.lights import Light, LightModel
from phong.scene.materials import Material
from phong.scene.mesh import Mesh
from phong.scene.scene import Object, RenderSettings, Scene, transform_matrix
from phong.shading.models import SHADING_MODELS

__version__ = "0.1.0"

__all__ = [
    "Camera", "Image", "InputError", "Light", "LightModel", "Material", "Mesh", "Object",
    "PhongError", "RenderSettings", "ResourceError", "SHADING_MODELS", "Scene", "render",
    "transform_matrix", "load_scene", "__version__",
]


def load_scene(path):
    """Load a TOML or JSON scene file (see DESIGN.md's keys); paths are relative to it."""
    from phong.io.scenefile import load_scene as _load

    return _load(path)
