"""Shared helpers: small analytic scenes rendered through the public API."""

from __future__ import annotations

import numpy as np
import pytest

import phong
from phong import Camera, LightModel, Material, Object, Scene
from phong.scene.shapes import plane, sphere

NO_AMBIENT = LightModel(ambient=(0.0, 0.0, 0.0))


def ortho_camera(height: float = 2.2, eye=(0.0, 0.0, 5.0)) -> Camera:
    return Camera(eye=eye, target=(0.0, 0.0, 0.0), projection="ortho", height=height,
                  near=0.1, far=20.0)


def pixel_grid(n: int, height: float = 2.2):
    """World x, y of the pixel centres of an n x n orthographic view, top row first."""
    c = (np.arange(n) + 0.5) / n * height - height / 2
    x, y = np.meshgrid(c, -c)
    return x, y


def render_sphere(lights, material, n=161, shading="phong", model=NO_AMBIENT, **kw):
    scene = Scene(camera=ortho_camera(), lights=lights, light_model=model,
                  objects=[Object(sphere(slices=192, stacks=96), material)])
    return phong.render(scene, n, n, shading=shading, **kw)


def render_wall(lights, material, n=121, size=4.0, shading="phong", model=NO_AMBIENT,
                divisions=32, flip=False, **kw):
    """A plane facing the camera (+z), or facing away from it (flip), at z = 0."""
    rot = (-90.0, 0.0, 0.0) if flip else (90.0, 0.0, 0.0)
    obj = Object(plane(size=size, divisions=divisions), material,
                 transform=phong.transform_matrix(rotate=rot),
                 back_material=kw.pop("back_material", None))
    scene = Scene(camera=ortho_camera(height=size), lights=lights, light_model=model,
                  objects=[obj])
    return phong.render(scene, n, n, shading=shading, **kw)


@pytest.fixture
def diffuse_only():
    return Material(ambient=(0, 0, 0), diffuse=(0.8, 0.6, 0.4), specular=(0, 0, 0))


def pytest_addoption(parser):
    parser.addoption("--update-golden", action="store_true", default=False,
                     help="rewrite tests/data/golden/*.png from the current renderer")


@pytest.fixture
def update_golden(request) -> bool:
    return bool(request.config.getoption("--update-golden"))


MODELS = __import__("pathlib").Path(__file__).parent / "data" / "models"


@pytest.fixture
def real_model(tmp_path):
    """real_model("spot.obj") -> the path of a plain copy of tests/data/models/spot.obj.gz
    (real meshes kept gzip-compressed in the repository; OBJ is read uncompressed)."""
    import gzip
    import shutil

    def plain(name: str):
        out = tmp_path / name
        with gzip.open(MODELS / f"{name}.gz", "rb") as f, open(out, "wb") as g:
            shutil.copyfileobj(f, g)
        return out

    return plain
