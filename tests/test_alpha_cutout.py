"""Alpha maps (MTL map_d) cut out: a sample whose alpha is below 1/2 is not drawn, so what is
behind it shows, and it casts no shadow."""

from __future__ import annotations

import numpy as np
import pytest

import phong
from phong.scene import shapes
from phong.texture import Texture

QUAD = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], dtype=np.float32)
FACES = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int32)
UVS = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float32)
GLOW = phong.Material(ambient=(0, 0, 0), diffuse=(0, 0, 0))


def _halves(alpha_channel: bool) -> Texture:
    """Left half cut out (0), right half kept (1): as alpha or as grey."""
    if alpha_channel:
        t = np.full((2, 2, 4), 255, np.uint8)
        t[:, 0, 3] = 0
    else:
        t = np.full((2, 2), 255, np.uint8)
        t[:, 0] = 0
    return Texture(t)


@pytest.mark.parametrize("alpha_channel", [False, True])
@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_what_is_behind_a_cut_out_shows(alpha_channel, shading):
    front = phong.Object(phong.Mesh(QUAD, FACES, uvs=UVS),
                         GLOW.replace(emission=(0, 0, 1), alpha_map=_halves(alpha_channel),
                                      texture_filter="nearest"))
    back = phong.Object(phong.Mesh(QUAD * 2, FACES), GLOW.replace(emission=(1, 0, 0)),
                        transform=phong.transform_matrix(translate=(0, 0, -1)))
    cam = phong.Camera(eye=(0, 0, 5), projection="ortho", height=2.0)
    scene = phong.Scene(camera=cam, objects=[front, back],
                        light_model=phong.LightModel(ambient=(0, 0, 0)))
    img = phong.render(scene, 32, 32, shading=shading, passes=["object_id"])
    np.testing.assert_array_equal(img.rgb[:, :16], np.broadcast_to([1, 0, 0], (32, 16, 3)))
    np.testing.assert_array_equal(img.rgb[:, 16:], np.broadcast_to([0, 0, 1], (32, 16, 3)))
    assert (img.object_id[:, :16] == 1).all() and (img.object_id[:, 16:] == 0).all()


def test_a_cut_out_casts_no_shadow_where_it_is_cut():
    """A board over a floor, its left half cut out: the floor under the left half is lit,
    under the right half in shadow (a directional light straight down)."""
    board = phong.Object(shapes.plane(size=2.0), GLOW.replace(alpha_map=_halves(False),
                                                              texture_filter="nearest"),
                         transform=phong.transform_matrix(translate=(0, 1, 0)))
    floor = phong.Object(shapes.plane(size=8.0), phong.Material(ambient=(0, 0, 0),
                                                                diffuse=(1, 1, 1)))
    light = phong.Light(type="directional", direction=(0, 1, 0), shadows=True)
    cam = phong.Camera(eye=(0, 5, 0), target=(0, 0, 0), up=(0, 0, -1), projection="ortho",
                       height=4.0)
    scene = phong.Scene(camera=cam, lights=[light], objects=[floor, board],
                        light_model=phong.LightModel(ambient=(0, 0, 0)),
                        shadows=phong.ShadowSettings(resolution=512, pcf=1))
    # from above, the floor shows through the cut-out half
    seen = phong.render(scene, 64, 64, shading="phong", passes=["object_id"])
    assert (seen.object_id[16:48, 18:30] == 0).all() and (seen.object_id[18:46, 34:46] == 1).all()
    # from between the board and the floor: the kept half's shadow, none under the cut half
    cam_up = phong.Camera(eye=(0, 0.5, 0), target=(0, 0, 0), up=(0, 0, -1),
                          projection="ortho", height=4.0)
    below = phong.render(scene.replace(camera=cam_up), 64, 64, shading="phong")
    assert below.rgb[20:44, 36:44].max() < 1e-6  # in the kept half's shadow
    assert below.rgb[20:44, 20:28].min() > 0.99  # under the cut-out half: lit
