"""The scene model: camera, lights and light model, materials, meshes and the objects that
place them, and the built-in shapes."""

from phong.scene.camera import Camera
from phong.scene.lights import Light, LightModel
from phong.scene.materials import Material
from phong.scene.mesh import Mesh
from phong.scene.scene import Object, RenderSettings, Scene, transform_matrix
from phong.scene.shadowing import ShadowSettings

__all__ = ["Camera", "Light", "LightModel", "Material", "Mesh", "Object", "RenderSettings",
           "Scene", "ShadowSettings", "transform_matrix"]
