"""One pipeline, two front ends: a scene rendered by `phong.render` (Gouraud, clamped as GL
does) and the same scene drawn by a `phong.gl` program agree within 1/255 on every pixel
both cover, and cover the same pixels."""

from __future__ import annotations

import numpy as np
import pytest

import phong
from phong import Camera, Light, LightModel, Material, Object, Scene, gl, transform_matrix
from phong.scene.mesh import mesh_with_normals
from phong.scene.shapes import cube, plane, sphere

pytestmark = pytest.mark.nojit  # fast enough for CI's NUMBA_DISABLE_JIT=1 run


def parity_scene(two_side: bool, local_viewer: bool, separate_specular: bool) -> Scene:
    gold = Material(ambient=(0.25, 0.2, 0.07), diffuse=(0.75, 0.6, 0.23),
                    specular=(0.63, 0.56, 0.37), emission=(0.02, 0.0, 0.03), shininess=51.2)
    teal = Material(ambient=(0.0, 0.1, 0.1), diffuse=(0.1, 0.6, 0.6), specular=(0.5, 0.5, 0.5),
                    shininess=12)
    return Scene(
        camera=Camera(eye=(0.5, 1.2, 4.0), fov_y=50.0),
        lights=[Light(direction=(0.4, 1.0, 0.6), diffuse=(0.6, 0.6, 0.6)),
                Light(type="point", position=(-2.0, 1.5, 1.5), diffuse=(0.5, 0.3, 0.2),
                      ambient=(0.05, 0.05, 0.05), attenuation=(0.5, 0.1, 0.05)),
                Light(type="spot", position=(1.5, 2.5, 1.0), spot_direction=(-0.4, -1.0, -0.3),
                      spot_cutoff=40.0, spot_exponent=8.0, specular=(0.8, 0.8, 0.8))],
        light_model=LightModel(ambient=(0.15, 0.15, 0.2), two_side=two_side,
                               local_viewer=local_viewer, separate_specular=separate_specular),
        objects=[Object(sphere(slices=40, stacks=20), gold, back_material=teal,
                        transform=transform_matrix(translate=(-0.6, 0.1, 0.0))),
                 Object(cube(0.9), teal, transform=transform_matrix(translate=(0.9, -0.2, 0.2),
                                                                    rotate=(15, 35, 0))),
                 Object(plane(3.0), gold, back_material=teal,
                        transform=transform_matrix(translate=(0.0, -0.8, 0.0), rotate=(8, 0, 0)))],
    )


def gl_draw(scene: Scene, width: int, height: int):
    """The scene as a classic fixed-function GL program: ((H, W, 3) uint8, (H, W) depth),
    top row first."""
    ctx = gl.Context(width, height)
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glShadeModel(gl.GL_SMOOTH)
    lm = scene.light_model
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (*lm.ambient, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(lm.two_side))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, int(lm.local_viewer))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR
                     if lm.separate_specular else gl.GL_SINGLE_COLOR)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadMatrixf(scene.camera.clip_from_view(width / height).T.reshape(-1))
    gl.glMatrixMode(gl.GL_MODELVIEW)
    view = scene.camera.view_from_world()
    for i, light in enumerate(scene.lights):
        # world-space lights through the view matrix; view-space ones (headlights) as given
        frame = view if light.space == "world" else np.eye(4)
        gl.glLoadMatrixf(frame.T.reshape(-1))
        n = gl.GL_LIGHT0 + i
        gl.glEnable(n)
        for pname, value in ((gl.GL_AMBIENT, light.ambient), (gl.GL_DIFFUSE, light.diffuse),
                             (gl.GL_SPECULAR, light.specular)):
            gl.glLightfv(n, pname, (*value, 1.0))
        gl.glLightfv(n, gl.GL_POSITION, tuple(light.position4()))
        k0, k1, k2 = light.attenuation
        gl.glLightf(n, gl.GL_CONSTANT_ATTENUATION, k0)
        gl.glLightf(n, gl.GL_LINEAR_ATTENUATION, k1)
        gl.glLightf(n, gl.GL_QUADRATIC_ATTENUATION, k2)
        if light.type == "spot":
            gl.glLightfv(n, gl.GL_SPOT_DIRECTION, light.spot_direction)
            gl.glLightf(n, gl.GL_SPOT_CUTOFF, light.spot_cutoff)
            gl.glLightf(n, gl.GL_SPOT_EXPONENT, light.spot_exponent)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    for obj in scene.objects:
        back = obj.back_material or obj.material
        for face, m in ((gl.GL_FRONT, obj.material), (gl.GL_BACK, back)):
            gl.glMaterialfv(face, gl.GL_AMBIENT, (*m.ambient, 1.0))
            gl.glMaterialfv(face, gl.GL_DIFFUSE, (*m.diffuse, 1.0))
            gl.glMaterialfv(face, gl.GL_SPECULAR, (*m.specular, 1.0))
            gl.glMaterialfv(face, gl.GL_EMISSION, (*m.emission, 1.0))
            gl.glMaterialf(face, gl.GL_SHININESS, m.shininess)
        mesh = mesh_with_normals(obj.mesh, obj.crease_angle)
        gl.glPushMatrix()
        gl.glMultMatrixf(obj.transform.T.reshape(-1))
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, mesh.positions)
        gl.glNormalPointer(gl.GL_FLOAT, 0, mesh.normals)
        idx = mesh.faces.astype(np.uint32).reshape(-1)
        gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
        gl.glPopMatrix()
    img = ctx.image()
    return (img.rgb * 255.0 + 0.5).astype(np.uint8), img.depth


@pytest.mark.parametrize("two_side,local_viewer,separate_specular",
                         [(False, False, False), (True, True, True), (True, False, True)])
def test_render_and_gl_agree_within_one_step(two_side, local_viewer, separate_specular):
    scene = parity_scene(two_side, local_viewer, separate_specular)
    w, h = 160, 120
    image = phong.render(scene, w, h, shading="gouraud", clamp=True)
    rendered = image.to_uint8()
    drawn, depth = gl_draw(scene, w, h)
    covered_r, covered_g = image.depth < 1.0, depth < 1.0
    assert covered_r.mean() > 0.3 and rendered[covered_r].mean() > 20
    assert (covered_r != covered_g).mean() < 0.002  # depth ties at a few silhouette samples
    both = covered_r & covered_g
    diff = np.abs(rendered.astype(int) - drawn.astype(int))[both]
    assert diff.max() <= 1, f"{(diff.max(axis=1) > 1).sum()} pixels differ by more than 1/255"


def test_headlights_agree_with_gl_lights_given_under_an_identity_modelview():
    """space="view" lights are GL lights specified with the identity modelview: a point
    light near the eye and a spot along the view axis, whichever way the camera looks."""
    base = parity_scene(True, True, False)
    lights = [Light(type="point", position=(0.3, 0.4, 0.0), diffuse=(0.7, 0.7, 0.6),
                    attenuation=(0.6, 0.05, 0.02), space="view"),
              Light(type="spot", position=(0.0, 0.0, 0.0), spot_direction=(0.0, 0.0, -1.0),
                    spot_cutoff=20.0, spot_exponent=4.0, diffuse=(0.3, 0.3, 0.5), space="view"),
              base.lights[0]]
    for eye in ((0.5, 1.2, 4.0), (-3.0, 2.0, 2.0)):
        scene = base.replace(lights=lights, camera=base.camera.replace(eye=eye))
        image = phong.render(scene, 160, 120, shading="gouraud", clamp=True)
        drawn, depth = gl_draw(scene, 160, 120)
        both = (image.depth < 1.0) & (depth < 1.0)
        diff = np.abs(image.to_uint8().astype(int) - drawn.astype(int))[both]
        assert both.mean() > 0.3 and diff.max() <= 1
