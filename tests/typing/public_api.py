"""Code written as a user writes it against the public API; `mypy` (run by .ci/run) checks
it with the package's own annotations (py.typed). Not collected by pytest: it only has to
type-check."""

from __future__ import annotations

import numpy as np

import phong
from phong import Camera, Image, Light, LightModel, Material, Mesh, Object, Scene, gl
from phong.raster import Fragments, rasterize
from phong.scene.shapes import cube, sphere


def build() -> Scene:
    mat = Material(diffuse=(0.8, 0.2, 0.2), specular=(1.0, 1.0, 1.0), shininess=50.0)
    mesh: Mesh = sphere(radius=1.0, slices=32, stacks=16)
    return Scene(camera=Camera(eye=(0.0, 0.0, 4.0)),
                 lights=[Light(type="point", position=(2.0, 3.0, 4.0))],
                 light_model=LightModel(two_side=True),
                 objects=[Object(mesh, mat), Object(cube(1.0), mat,
                                                     transform=phong.transform_matrix(
                                                         translate=(1.0, 0.0, 0.0)))])


def use() -> None:
    img: Image = phong.render(build(), 64, 48, shading="phong", samples=4)
    rgb: np.ndarray = img.rgb
    img.save("/tmp/out.png")
    scene: Scene = phong.load_scene("examples/teapot.toml")
    frags: Fragments = rasterize(np.zeros((3, 4)), np.zeros((1, 3), dtype=np.int32), 8, 8)
    ctx = gl.Context(16, 16)
    gl.glEnable(gl.GL_LIGHTING)
    _ = (rgb, scene, frags, ctx.image().depth)
