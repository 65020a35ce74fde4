"""The lecture's points about shading models, shown on pixels."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import NO_AMBIENT, ortho_camera, render_wall

import phong
from phong import Light, Material, Object, Scene
from phong.raster import rasterize
from phong.raster.vertex import vertex_stage
from phong.scene.shapes import cube, sphere

pytestmark = pytest.mark.nojit  # fast enough for CI's NUMBA_DISABLE_JIT=1 run

SHINY = Material(ambient=(0, 0, 0), diffuse=(0.3, 0.3, 0.3), specular=(1, 1, 1), shininess=80)


def test_gouraud_misses_a_highlight_inside_a_large_triangle_phong_catches_it():
    light = [Light(type="point", position=(0.0, 0.0, 1.0))]
    g = render_wall(light, SHINY, divisions=1, shading="gouraud")
    p = render_wall(light, SHINY, divisions=1, shading="phong")
    centre = (60, 60)
    # the highlight sits at the centre; the wall's only vertices are its far corners
    assert p.rgb[centre][0] > 1.0
    assert g.rgb[centre][0] < 0.2
    assert p.rgb[..., 0].max() - g.rgb[..., 0].max() > 0.8


def test_gouraud_and_phong_agree_on_a_finely_tessellated_diffuse_surface():
    light = [Light(type="point", position=(0.5, 0.3, 1.5))]
    mat = Material(ambient=(0, 0, 0), diffuse=(0.9, 0.9, 0.9))
    g = render_wall(light, mat, divisions=64, shading="gouraud")
    p = render_wall(light, mat, divisions=64, shading="phong")
    assert np.abs(g.rgb - p.rgb).max() < 2.0 / 255


def _faces_and_image(shading, mesh, n=96):
    scene = Scene(camera=ortho_camera(), lights=[Light(direction=(1.0, 2.0, 3.0))],
                  light_model=NO_AMBIENT,
                  objects=[Object(mesh, Material(ambient=(0, 0, 0), specular=(0.5, 0.5, 0.5),
                                                 shininess=10))])
    img = phong.render(scene, n, n, shading=shading)
    view = scene.camera.view_from_world()
    geo = vertex_stage(scene, view, scene.camera.clip_from_view(1.0))
    frags = rasterize(geo.vertices.clip, geo.faces, n, n)
    return frags.face_id, img.rgb


def test_flat_gives_one_colour_per_triangle():
    face_id, rgb = _faces_and_image("flat", sphere(slices=12, stacks=6))
    faces = np.unique(face_id[face_id >= 0])
    assert len(faces) > 30
    for f in faces:
        colours = np.unique(rgb[face_id == f].reshape(-1, 3), axis=0)
        assert len(colours) == 1
    # the colour comes from the face normal: the two (coplanar) triangles of a UV-sphere
    # quad share it, other neighbours differ
    assert len(np.unique(rgb[face_id >= 0].reshape(-1, 3), axis=0)) > 0.35 * len(faces)


def test_gouraud_varies_inside_a_triangle():
    face_id, rgb = _faces_and_image("gouraud", sphere(slices=12, stacks=6))
    big = np.bincount(face_id[face_id >= 0]).argmax()
    assert len(np.unique(rgb[face_id == big].reshape(-1, 3), axis=0)) > 5


def test_constant_gives_one_colour_per_object():
    mats = [Material(ambient=(0, 0, 0), diffuse=c) for c in ((1, 0, 0), (0, 0.5, 1))]
    scene = Scene(camera=ortho_camera(height=5.0), lights=[Light(direction=(1.0, 1.0, 1.0))],
                  light_model=NO_AMBIENT,
                  objects=[Object(sphere(), mats[0],
                                  transform=phong.transform_matrix(translate=(-1.2, 0, 0))),
                           Object(cube(1.5), mats[1],
                                  transform=phong.transform_matrix(translate=(1.2, 0, 0),
                                                                   rotate=(30, 40, 0)))])
    img = phong.render(scene, 128, 128, shading="constant")
    covered = img.depth < 1.0
    colours = np.unique(img.rgb[covered].reshape(-1, 3), axis=0)
    assert len(colours) == 2
    left, right = img.rgb[64, 30], img.rgb[64, 98]
    assert left[0] > 0 and left[2] == 0 and right[0] == 0 and right[2] > 0


def test_supersampling_smooths_the_silhouette_and_keeps_the_interior():
    light = [Light(direction=(0.0, 0.0, 1.0))]
    mat = Material(ambient=(0, 0, 0), diffuse=(1, 1, 1))
    scene = Scene(camera=ortho_camera(), lights=light, light_model=NO_AMBIENT,
                  objects=[Object(sphere(slices=96, stacks=48), mat)])
    one = phong.render(scene, 64, 64, shading="phong", samples=1).rgb[..., 0]
    many = phong.render(scene, 64, 64, shading="phong", samples=16).rgb[..., 0]
    edge_levels = np.unique(np.round(many[(many > 0.02) & (many < 0.3)], 3))
    assert len(edge_levels) > 5  # partial coverage gives intermediate values
    assert len(np.unique(one[one < 0.3])) < len(np.unique(many[many < 0.3]))
    assert abs(one[32, 32] - many[32, 32]) < 0.01
