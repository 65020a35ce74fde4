"""The vertex, lighting, shading and framebuffer kernels against their NumPy twins
(`tests/reference/`), on random inputs that cover every branch of each: light types,
cones, attenuation, viewers, specular forms, two-sided lighting, colour material, S_i,
GL's depth functions and masks. Tolerances are float32's (the kernels light in float32);
the framebuffer may differ by one 8-bit step where float32 rounds across a half."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from reference import framebuffer as fb_ref
from reference import lighting as light_ref
from reference import shading as shading_ref
from reference import vertex as vertex_ref

import phong
from phong import Camera, Light, LightModel, Material, Object, Scene, transform_matrix
from phong._kernels.fragment import FaceColors, VertexColors
from phong.lighting import layout
from phong.lighting.points import VertexSurfaces, light_points
from phong.raster.bin import bin_stage
from phong.raster.clip import clip_stage
from phong.raster.state import DEPTH_BITS_24, raster_state
from phong.raster.targets import FramebufferTarget, draw_stage
from phong.raster.vertex import VertexTransform, transform
from phong.scene.shapes import cube, plane, sphere, torus

pytestmark = pytest.mark.nojit  # fast enough for CI's NUMBA_DISABLE_JIT=1 run


def random_rotation(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    return q * np.sign(np.diag(r))


# ----------------------------------------------------------------------------- vertex stage
@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("size", [2, 3, 4])
def test_vertex_stage_matches_its_twin(seed, size):
    rng = np.random.default_rng(seed)
    n = 50 if seed % 2 else 5000  # one thread, or chunks on every thread (CHUNK)
    m = np.eye(4)
    m[:3, :3] = random_rotation(rng) @ np.diag(rng.uniform(0.3, 3.0, 3))
    m[:3, 3] = rng.normal(size=3)
    if seed % 3 == 2:  # a projective modelview (the planar-shadow kind)
        m[3, :3] = rng.normal(scale=0.1, size=3)
    proj = phong.scene.camera.perspective(50.0, 1.3, 0.1, 30.0)
    positions = rng.normal(size=(n, size)).astype(np.float32 if seed % 2 else np.float64)
    if size == 4:
        positions[:, 3] = rng.uniform(0.5, 2.0, n)
    normals = rng.normal(size=(1 if seed % 2 else n, 3))
    scale, normalize = (0.7, False) if seed % 3 == 1 else (1.0, seed % 3 == 0)
    xf = VertexTransform(view_from_object=m, normal_matrix=np.linalg.inv(m[:3, :3]).T,
                         clip_from_view=proj, normal_scale=scale, normalize=normalize)
    out = transform(positions, normals, xf)
    pos, nrm, clip = vertex_ref.transform(positions, normals, m, proj, scale, normalize)
    np.testing.assert_allclose(out.clip, clip, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(out.view_pos, pos, rtol=2e-6, atol=2e-6)
    np.testing.assert_allclose(out.view_nrm, nrm, rtol=2e-6, atol=2e-6)


# ----------------------------------------------------------------------------- lighting
def random_lights(rng, n):
    rows = []
    for i in range(n):
        kind = i % 4  # directional, point, spot, directional with a cone (as Mesa)
        position = np.append(rng.normal(size=3) * 3, 0.0 if kind in (0, 3) else 1.0)
        cutoff = rng.uniform(10, 80) if kind in (2, 3) else 180.0
        rows.append(layout.light_row(rng.uniform(0, 0.3, 3), rng.uniform(0, 1, 3),
                                     rng.uniform(0, 1, 3), position, rng.normal(size=3),
                                     rng.uniform(0, 20), cutoff, rng.uniform(0.2, 1.0, 3)))
    return layout.stack_lights(rows)


@pytest.mark.parametrize("seed", range(12))
def test_light_points_matches_the_equation_twin(seed):
    rng = np.random.default_rng(seed)
    n, n_lights = (300 if seed % 2 else 1500), 1 + seed % 8  # one thread, or parallel
    lights = random_lights(rng, n_lights)
    model = layout.model_row(rng.uniform(0, 0.3, 3), local_viewer=seed % 2 == 1,
                             separate_specular=seed % 3 == 0,
                             specular="phong" if seed % 4 >= 2 else "blinn")
    mats = np.array([layout.material_row(*(rng.uniform(0, 1, (4, 3))),
                                         shininess=rng.choice([0.0, 1.0, 8.0, 60.0]),
                                         alpha=rng.uniform()) for _ in range(3)],
                    dtype=np.float32)
    points = (rng.normal(size=(n, 3)) + [0, 0, -4]).astype(np.float32)
    normals = rng.normal(size=(n, 3)).astype(np.float32)
    colors = rng.uniform(0, 1, (n, 4)).astype(np.float32)
    index = rng.integers(0, 3, (2, n)).astype(np.int32)
    tracking = (np.array([[seed % 16], [(seed * 5) % 16]], dtype=np.int32) if seed % 2 else
                rng.integers(0, 16, (2, n)).astype(np.int32))  # shared, or per point
    visibility = rng.choice([0.0, 0.3, 1.0], (n, n_lights)).astype(np.float32)
    clamp = seed % 5 == 0
    out = light_points(points, normals, VertexSurfaces(mats, index, colors, tracking), lights,
                       model, two_sided=True, normalize=True, clamp=clamp,
                       visibility=visibility)
    for side in (0, 1):
        unit = light_ref._unit(normals.astype(np.float64)) * (-1.0 if side else 1.0)
        surface = light_ref.material_surface(mats, index[side], colors, tracking[side])
        primary, secondary = light_ref.shade(points, unit, light_ref.eye_directions(points, model),
                                             surface, lights, model, visibility)
        alpha = np.where(tracking[side] & 2, colors[:, 3], surface["alpha"])
        if clamp:
            primary, secondary, alpha = (np.clip(x, 0, 1) for x in (primary, secondary, alpha))
        np.testing.assert_allclose(out[:, side, :3], primary, rtol=2e-4, atol=2e-5)
        np.testing.assert_allclose(out[:, side, 4:7], secondary, rtol=2e-4, atol=2e-5)
        np.testing.assert_allclose(out[:, side, 3], alpha, rtol=1e-6)


# ----------------------------------------------------------------------------- shading
def twin_scene(two_side, local_viewer):
    red = Material(ambient=(0.2, 0.05, 0.05), diffuse=(0.7, 0.2, 0.1), specular=(0.6, 0.6, 0.6),
                   emission=(0.02, 0.0, 0.05), shininess=25)
    blue = Material(diffuse=(0.1, 0.3, 0.8), specular=(0.3, 0.3, 0.9), shininess=5)
    return Scene(
        camera=Camera(eye=(0.3, 0.8, 4.5)),
        lights=[Light(type="spot", position=(1, 2, 3), spot_direction=(-1, -2, -3),
                      spot_cutoff=35, spot_exponent=4, attenuation=(1, 0.1, 0.02)),
                Light(type="point", position=(-2, 1, 2), diffuse=(0.3, 0.4, 0.9),
                      ambient=(0.1, 0.1, 0.1), attenuation=(0.2, 0, 0.2)),
                Light(direction=(0.3, 1, 0.2), diffuse=(0.5, 0.5, 0.4))],
        light_model=LightModel(two_side=two_side, local_viewer=local_viewer,
                               separate_specular=two_side),
        objects=[Object(sphere(slices=20, stacks=10), red, back_material=blue,
                        transform=transform_matrix(translate=(-0.6, 0, 0), scale=(1, 0.8, 1))),
                 Object(torus(0.6, 0.2, segments=(18, 10)), blue,
                        transform=transform_matrix(translate=(0.9, 0.2, 0), rotate=(70, 0, 20))),
                 Object(cube(0.7), red, transform=transform_matrix(translate=(0.2, -0.9, 0.5),
                                                                   rotate=(20, 30, 0))),
                 # a plane seen from below: its back faces show (the back material, two-sided)
                 Object(plane(1.2), red, back_material=blue,
                        transform=transform_matrix(translate=(0.2, 0.9, 0.6), rotate=(-60, 0, 0)))])


@pytest.mark.parametrize("shading", ["constant", "flat", "gouraud", "phong"])
@pytest.mark.parametrize("two_side,local_viewer,clamp,specular",
                         [(False, False, False, "blinn"), (True, True, True, "phong")])
def test_render_matches_the_shading_twin(shading, two_side, local_viewer, clamp, specular):
    scene = twin_scene(two_side, local_viewer)
    w, h = 96, 72
    got = phong.render(scene, w, h, shading=shading, specular=specular, clamp=clamp).rgb
    want = shading_ref.render(scene, w, h, shading, specular, clamp)
    assert (want.max(axis=2) > 0.05).mean() > 0.2  # the scene is in view and lit
    if two_side:  # back faces are in view and take the back material
        one_sided = replace(scene, light_model=replace(scene.light_model, two_side=False))
        flipped = shading_ref.render(one_sided, w, h, shading, specular, clamp)
        assert (np.abs(flipped - want).max(axis=2) > 0.05).mean() > 0.02
    np.testing.assert_allclose(got, want, rtol=1e-3, atol=1e-4)


# ----------------------------------------------------------------------------- framebuffer
@pytest.mark.parametrize("seed", range(8))
@pytest.mark.parametrize("depth_func", range(8))
def test_framebuffer_writes_match_their_twin(seed, depth_func):
    rng = np.random.default_rng(100 * depth_func + seed)
    w, h, n = 90, 70, 24
    xy = rng.uniform(-1.1, 1.1, (3 * n, 2))
    z = rng.uniform(-0.95, 0.95, 3 * n)
    wc = rng.uniform(0.5, 2.0, 3 * n)
    clip = np.column_stack([xy * wc[:, None], z * wc, wc])
    faces = np.arange(3 * n, dtype=np.int32).reshape(n, 3)
    colors = rng.uniform(-0.2, 1.2, (3 * n, 2, 8)).astype(np.float32)
    flat, write, two_side = seed % 2 == 1, seed % 4 != 3, seed % 3 == 0
    provoking = faces[:, 2].copy() if flat else None
    color0 = rng.integers(0, 256, (h, w, 4)).astype(np.uint8)
    depth0 = np.round(rng.uniform(0.3, 1.0, (h, w)) * DEPTH_BITS_24).astype(np.float32)
    depth0 = (depth0 / np.float32(DEPTH_BITS_24)).astype(np.float32)

    color, depth = color0.copy(), depth0.copy()
    state = raster_state(w, h, depth_func=depth_func, depth_write=write,
                         depth_quant=DEPTH_BITS_24, two_side=two_side, clamp=True)
    inputs = (FaceColors(key=provoking, colors=colors) if flat
              else VertexColors(faces=faces, colors=colors))
    setup = clip_stage(clip, faces, state)
    draw_stage(setup, bin_stage(setup, w, h), state, inputs, FramebufferTarget(color, depth))

    color_ref, depth_ref = color0.copy(), depth0.copy()
    fb_ref.draw(color_ref, depth_ref, clip, faces, colors, provoking, depth_func, write, two_side)
    assert np.abs(depth.astype(np.float64) - depth_ref).max() <= 1.0 / DEPTH_BITS_24
    diff = np.abs(color.astype(int) - color_ref.astype(int))
    assert diff.max() <= 1, f"{(diff > 1).sum()} samples differ by more than one step"
    assert (diff > 0).mean() < 0.01
    if depth_func not in (0, 2):  # GL_NEVER and GL_EQUAL draw (almost) nothing here
        assert (color != color0).any()


def test_chunks_on_one_thread_light_and_move_as_on_every_thread():
    """The lighting and vertex loops give the same bits whichever thread takes a chunk: all
    chunks on the calling thread (a GL draw call's few vertices run so) against the chunks
    shared by every thread (`phong._jit.run_parallel`)."""
    from phong._kernels.lighting import _light_chunks, light_vertices
    from phong._kernels.vertex import VertexOutput, _transform_chunks, transform_vertices

    rng = np.random.default_rng(5)
    n = 9000
    lights = random_lights(rng, 5)
    model = layout.model_row(rng.uniform(0, 0.3, 3), True, True, "phong")
    mats = np.array([layout.material_row(*(rng.uniform(0, 1, (4, 3))), shininess=30.0)],
                    dtype=np.float32)
    surf = VertexSurfaces(mats, np.zeros((2, 1), np.int32), np.ones((1, 4), np.float32),
                          np.zeros((2, 1), np.int32))
    points = (rng.normal(size=(n, 3)) + [0, 0, -4]).astype(np.float32)
    normals = rng.normal(size=(n, 3)).astype(np.float32)
    a, b = (np.zeros((n, 2, 8), np.float32) for _ in range(2))
    light_vertices(points, normals, surf, lights, model, None, 2, True, False, a)
    _light_chunks(points, normals, surf, lights, model, None, 2, True, False, b,
                  np.zeros(1, np.int64))
    np.testing.assert_array_equal(a, b)
    m = np.eye(4)
    m[:3, :3] = random_rotation(rng)
    xf = VertexTransform(view_from_object=m, normal_matrix=m[:3, :3].copy(),
                         clip_from_view=phong.scene.camera.perspective(50.0, 1.3, 0.1, 30.0),
                         normal_scale=1.0, normalize=True)
    outs = [VertexOutput(np.empty((n, 3), np.float32), np.empty((n, 3), np.float32),
                         np.empty((n, 4))) for _ in range(2)]
    transform_vertices(points.astype(np.float64), normals, xf, outs[0], 0)
    _transform_chunks(points.astype(np.float64), normals, xf, outs[1], 0, np.zeros(1, np.int64))
    for x, y in zip(outs[0], outs[1], strict=True):
        np.testing.assert_array_equal(x, y)
