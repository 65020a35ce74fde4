"""Shadows: S_i from shadow maps, checked against analytic shadows and the unshadowed render.

Geometry of the checks: an orthographic camera looks straight at a plane, so each pixel
centre is a known point of it; that point is in shadow exactly when the ray from it towards
the light meets an occluder (a sphere, or a box), computed here in closed form.
"""

from __future__ import annotations

import numpy as np
import pytest

import phong
from phong.errors import InputError
from phong.scene import shapes
from phong.scene.camera import look_at

LIT = phong.Material(ambient=(0, 0, 0), diffuse=(1, 1, 1), specular=(0, 0, 0))
NO_AMBIENT = phong.LightModel(ambient=(0.0, 0.0, 0.0))


def _pixel_points(camera: phong.Camera, n: int, plane_offset: float) -> np.ndarray:
    """(n, n, 3) world points where the pixel centres of an n x n orthographic `camera`
    meet the plane `plane_offset` in front of the eye (top row first)."""
    m = look_at(camera.eye, camera.target, camera.up)
    right, up, back = m[0, :3], m[1, :3], m[2, :3]
    ndc = (np.arange(n) + 0.5) / n * 2.0 - 1.0
    x = ndc[None, :, None] * camera.height / 2
    y = -ndc[:, None, None] * camera.height / 2
    return np.asarray(camera.eye) - back * plane_offset + x * right + y * up


def _floor_scene(direction, resolution=1024, pcf=3, shading="phong"):
    sphere_c, radius = np.array([0.3, 1.2, -0.2]), 0.8
    sphere = phong.Object(shapes.sphere(radius=radius, slices=96, stacks=48), LIT,
                          transform=phong.transform_matrix(translate=sphere_c))
    floor = phong.Object(shapes.plane(size=8.0, divisions=64), LIT)
    cam = phong.Camera(eye=(0, 10, 0), target=(0, 0, 0), up=(0, 0, -1),
                       projection="ortho", height=8.0, near=1.0, far=20.0)
    light = phong.Light(type="directional", direction=direction, shadows=True)
    scene = phong.Scene(camera=cam, lights=[light], objects=[sphere, floor],
                        light_model=NO_AMBIENT,
                        shadows=phong.ShadowSettings(resolution=resolution, pcf=pcf))
    return scene, sphere_c, radius


@pytest.mark.parametrize("direction", [(1.0, 2.0, 0.5), (-0.5, 1.0, -1.0)])
def test_a_spheres_shadow_on_the_floor_is_its_analytic_projection(direction):
    n = 256
    scene, c, r = _floor_scene(direction)
    img = phong.render(scene, n, n, shading="phong", passes=["object_id"])
    q = _pixel_points(scene.camera, n, 10.0)  # the floor, y = 0
    L = np.asarray(direction) / np.linalg.norm(direction)
    to_c = c - q
    along = to_c @ L
    miss = np.linalg.norm(to_c - along[..., None] * L, axis=-1) - r  # < 0: the ray meets it
    expected = (miss < 0) & (along > 0)
    floor = img.object_id == 1
    lit_value = max(L[1], 0.0)  # n = +y, kd = 1, light diffuse 1
    shadowed = img.rgb[..., 0] < 0.5 * lit_value
    wrong = (shadowed != expected) & floor
    # a texel of the fitted orthographic map, and a pixel, in world units (upper bounds)
    lo, hi = scene.bounds()
    texel = np.linalg.norm(hi - lo) / scene.shadows.resolution
    assert expected[floor].sum() > 500  # the shadow is on the floor, in view
    assert np.abs(miss[wrong]).max(initial=0.0) < 2.0 * texel + 8.0 / n
    lit = floor & ~expected & (np.abs(miss) > 3.0 * texel + 8.0 / n)
    np.testing.assert_allclose(img.rgb[lit, 0], lit_value, atol=2e-6)  # lit: exactly kd·n·L


@pytest.mark.parametrize("shading", ["phong", "gouraud", "flat"])
@pytest.mark.parametrize("pcf", [0, 1, 3, 7])
def test_a_lit_sphere_has_no_acne(shading, pcf):
    """Every pixel of a sphere whose normal faces the light (n·L > 0.05) equals the
    unshadowed render: the biases keep the surface from shadowing itself."""
    light = phong.Light(type="directional", direction=(0.3, 1.0, 0.6), shadows=True,
                        specular=(1, 1, 1))
    mat = phong.Material(diffuse=(0.7, 0.7, 0.7), specular=(0.5, 0.5, 0.5), shininess=30)
    sphere = phong.Object(shapes.sphere(radius=1.0, slices=64, stacks=32), mat)
    scene = phong.Scene(camera=phong.Camera(eye=(2.0, 1.0, 4.0)), lights=[light],
                        objects=[sphere], shadows=phong.ShadowSettings(pcf=pcf))
    on = phong.render(scene, 160, 160, shading=shading, passes=["normals"])
    off = phong.render(scene, 160, 160, shading=shading, shadows=False)
    view = scene.camera.view_from_world()[:3, :3]
    L = view @ (np.asarray(light.direction) / np.linalg.norm(light.direction))
    facing = (on.normals @ L) > 0.05
    assert facing.sum() > 5000
    np.testing.assert_array_equal(on.rgb[facing], off.rgb[facing])


def _box_scene(resolution=512):
    """A point light at the centre of a closed box of six inward-facing walls, with a small
    cube between the light and each wall, off the axis."""
    half = 5.0
    room = shapes.cube(size=2 * half)
    inward = phong.Mesh(room.positions, room.faces[:, ::-1], normals=-room.normals)
    walls = phong.Object(inward, LIT, name="walls")
    blockers, boxes = [], []
    for k, axis in enumerate(np.vstack([np.eye(3), -np.eye(3)])):
        centre = 2.0 * axis + 0.6 * np.roll(axis, 1) + 0.3 * np.roll(axis, 2) * (1 + k % 2)
        blockers.append(phong.Object(shapes.cube(size=1.0), LIT, name=f"blocker{k}",
                                     transform=phong.transform_matrix(translate=centre)))
        boxes.append((centre - 0.5, centre + 0.5))
    light = phong.Light(type="point", position=(0.0, 0.0, 0.0), shadows=True)
    scene = phong.Scene(lights=[light], objects=[walls, *blockers], light_model=NO_AMBIENT,
                        shadows=phong.ShadowSettings(resolution=resolution, pcf=1))
    return scene, half, boxes


def _segment_hits_box(p, lo, hi):
    """(N,) bool: whether the segment from the origin to each point p meets the box."""
    with np.errstate(divide="ignore", invalid="ignore"):
        t0, t1 = lo / p, hi / p
    tmin = np.nanmax(np.minimum(t0, t1), axis=-1)
    tmax = np.nanmin(np.maximum(t0, t1), axis=-1)
    return (tmax >= np.maximum(tmin, 0.0)) & (tmin <= 1.0)


@pytest.mark.parametrize("wall", range(6))
def test_a_point_light_in_a_box_shadows_each_wall_behind_its_blocker(wall):
    """All six faces of the cube map: each wall is seen from outside (the near wall culled,
    its front faces point inwards) by an orthographic camera along its axis."""
    scene, half, boxes = _box_scene()
    axis = np.vstack([np.eye(3), -np.eye(3)])[wall]
    up = np.roll(axis, 1)
    cam = phong.Camera(eye=tuple(-20.0 * axis), target=(0, 0, 0), up=tuple(up),
                       projection="ortho", height=2 * half, near=1.0, far=40.0)
    n = 200
    img = phong.render(scene.replace(camera=cam), n, n, shading="phong", cull=True,
                       passes=["object_id"])
    points = _pixel_points(cam, n, 20.0 + half)  # on the wall at +half·axis
    expected = np.zeros((n, n), dtype=bool)
    for lo, hi in boxes:
        expected |= _segment_hits_box(points, lo, hi)
    on_wall = img.object_id == 0
    shadowed = img.rgb[..., 0] < 1e-3
    # away from the shadow's outline by more than a texel of the cube face there (the face
    # spans 2·half at distance half: its texel is 2·half / 512 at most, times 1.5 at corners)
    ring = np.zeros((n, n), dtype=bool)
    for dy in range(-2, 3):
        for dx in range(-2, 3):
            ring |= np.roll(np.roll(expected, dy, 0), dx, 1) != expected
    check = on_wall & ~ring
    assert expected[check].sum() > 200, "the blocker's shadow lies on the wall"
    assert (~expected[check]).sum() > 10000
    np.testing.assert_array_equal(shadowed[check], expected[check])


def test_shadows_off_gives_the_unshadowed_image_exactly():
    scene, _, _ = _floor_scene((1.0, 2.0, 0.5))
    plain = scene.replace(lights=[li.replace(shadows=False) for li in scene.lights])
    for shading in ("constant", "flat", "gouraud", "phong"):
        a = phong.render(scene, 64, 64, shading=shading, shadows=False)
        b = phong.render(plain, 64, 64, shading=shading)
        np.testing.assert_array_equal(a.rgb, b.rgb)
    # the scene-wide default: lights that do not say follow ShadowSettings.enabled
    unset = scene.replace(lights=[li.replace(shadows=None) for li in scene.lights])
    np.testing.assert_array_equal(phong.render(unset, 64, 64).rgb,
                                  phong.render(plain, 64, 64).rgb)
    on = unset.replace(shadows=unset.shadows.replace(enabled=True))
    np.testing.assert_array_equal(phong.render(on, 64, 64).rgb,
                                  phong.render(scene, 64, 64).rgb)
    np.testing.assert_array_equal(phong.render(unset, 64, 64, shadows=True).rgb,
                                  phong.render(scene, 64, 64).rgb)


def test_shadows_dim_only_diffuse_and_specular():
    """In full shadow a point keeps its emission, the global ambient and each light's
    ambient term: the lecture's I = ka·Ia + Σ S_i·(kd·Id_i + ks·Is_i)."""
    scene, _, _ = _floor_scene((1.0, 1.0, 0.0))
    mat = phong.Material(ambient=(0.5, 0.5, 0.5), diffuse=(1, 1, 1), specular=(1, 1, 1),
                         shininess=10, emission=(0.05, 0.0, 0.0))
    light = scene.lights[0].replace(ambient=(0.2, 0.2, 0.2))
    scene = scene.replace(lights=[light], light_model=phong.LightModel(ambient=(0.1, 0.1, 0.1)),
                          objects=[o.replace(material=mat) for o in scene.objects])
    img = phong.render(scene, 128, 128, shading="phong", passes=["object_id"])
    # the middle of the shadow, (-0.9, 0, -0.2) (the sphere's centre (0.3, 1.2, -0.2) moved
    # along -L to the floor), beside the sphere as the camera sees it from above
    col, row = int((-0.9 + 4) / 8 * 128), int((-0.2 + 4) / 8 * 128)
    assert img.object_id[row, col] == 1
    expected = 0.05 + 0.5 * 0.1 + 0.5 * 0.2
    np.testing.assert_allclose(img.rgb[row, col], [expected, 0.5 * 0.3, 0.5 * 0.3], atol=1e-5)


@pytest.mark.parametrize("kind", ["spot", "wide_spot"])
def test_spot_lights_cast_the_same_shadow_as_a_point_light(kind):
    """A spot's single perspective map (or, for a cone wider than 60°, a cube) gives the
    shadow a point light at the same place gives, inside the cone."""
    scene, _, _ = _floor_scene((0, 1, 0))
    cutoff = 40.0 if kind == "spot" else 80.0
    spot = phong.Light(type="spot", position=(1.0, 4.0, 0.5), spot_direction=(-0.2, -1, -0.1),
                       spot_cutoff=cutoff, shadows=True)
    point = phong.Light(type="point", position=(1.0, 4.0, 0.5), shadows=True)
    a = phong.render(scene.replace(lights=[spot]), 128, 128, shading="phong")
    b = phong.render(scene.replace(lights=[point]), 128, 128, shading="phong")
    inside = a.rgb[..., 0] > 0
    assert (b.rgb[..., 0] < 1e-3).sum() > 300  # the point light's shadow is in view
    close = np.abs(a.rgb[inside] - b.rgb[inside]) < 0.02
    assert close.mean() > 0.995


def test_gouraud_shadows_are_per_vertex():
    """Under Gouraud shading S_i is looked up at the vertices and interpolated with the
    colour: a finely divided floor shows the shadow, a two-triangle floor does not."""
    scene, _, _ = _floor_scene((1.0, 2.0, 0.5))
    fine = phong.render(scene, 128, 128, shading="gouraud", passes=["object_id"])
    coarse_floor = phong.Object(shapes.plane(size=8.0, divisions=1), LIT)
    coarse = phong.render(scene.replace(objects=[scene.objects[0], coarse_floor]), 128, 128,
                          shading="gouraud", passes=["object_id"])
    floor_fine, floor_coarse = fine.object_id == 1, coarse.object_id == 1
    assert (fine.rgb[floor_fine, 0] < 0.2).sum() > 200
    assert (coarse.rgb[floor_coarse, 0] < 0.2).sum() == 0


def test_shadow_settings_are_checked():
    for kw, where in [({"resolution": 8}, "resolution"), ({"resolution": 2.5}, "resolution"),
                      ({"pcf": 2}, "pcf"), ({"pcf": -1}, "pcf"), ({"bias": -1.0}, "bias"),
                      ({"slope_bias": float("nan")}, "slope_bias"),
                      ({"enabled": "yes"}, "enabled"), ({"normal_bias": "1"}, "normal_bias"),
                      ({"resolution": 16, "pcf": 11}, "no room"),
                      ({"resolution": 20, "pcf": 15}, "no room")]:
        with pytest.raises(InputError, match=where):
            phong.ShadowSettings(**kw)
    with pytest.raises(InputError, match="Scene.shadows"):
        phong.Scene(shadows={"resolution": 512})
    with pytest.raises(InputError, match="argument shadows"):
        phong.render(phong.Scene(), 8, 8, shadows="on")


def _frame_maps(scene):
    """The `ShadowMaps` phong.render makes for `scene` (copied: they are kept for the next
    frame)."""
    from phong.lighting.layout import pack_lights
    from phong.raster.shadows import casting_lights, shadow_maps
    from phong.raster.vertex import vertex_stage

    view = scene.camera.view_from_world()
    geo = vertex_stage(scene, view, scene.camera.clip_from_view(1.0))
    maps = shadow_maps(geo.vertices.view_pos, geo.faces, pack_lights(scene.lights, view),
                       casting_lights(scene), scene.shadows)
    return maps._replace(depth=maps.depth.copy())


def test_a_map_kept_from_the_last_frame_holds_nothing_of_it():
    """The maps are kept from frame to frame, with a flag per tile for what it holds: maps
    made after others (a blocker moved, more lights, another box) equal maps made afresh,
    texel for texel, and so do the frames."""
    from phong.raster import shadows

    scene, _, _ = _floor_scene((1.0, 2.0, 0.5), resolution=256)
    point = phong.Light(type="point", position=(1.0, 4.0, 0.5), shadows=True)
    scene = scene.replace(lights=[*scene.lights, point])
    moved = scene.replace(objects=[scene.objects[0].replace(
        transform=phong.transform_matrix(translate=(-2.0, 1.0, 1.5))), scene.objects[1]])
    # a ceiling over the point light: its cube's +y face is drawn, which the scene leaves
    # empty
    ceiling = phong.Object(shapes.plane(size=3.0), LIT,
                           transform=phong.transform_matrix(translate=(1.0, 5.0, 0.5)))
    shadows._kept.stack = None
    fresh = _frame_maps(scene)
    first = phong.render(scene, 96, 96, shading="phong")
    for other in (moved.replace(objects=[*moved.objects, ceiling]), moved.replace(
            lights=moved.lights[:1]), scene.replace(objects=scene.objects[:1])):
        _frame_maps(other)
        again = _frame_maps(scene)
        np.testing.assert_array_equal(again.depth, fresh.depth)
        phong.render(other, 96, 96, shading="phong")
        np.testing.assert_array_equal(phong.render(scene, 96, 96, shading="phong").rgb,
                                      first.rgb)
    assert np.isinf(fresh.depth).any() and np.isfinite(fresh.depth).any()


def test_a_cube_face_that_looks_away_from_the_scene_is_left_empty(monkeypatch):
    """A point light above the scene: the cube faces whose view volume misses the scene's
    box are not drawn (each a map of +inf), and the maps equal those drawn face by face."""
    from phong.raster import shadows

    scene, _, _ = _floor_scene((1.0, 2.0, 0.5), resolution=128)
    point = phong.Light(type="point", position=(1.0, 4.0, 0.5), shadows=True)
    scene = scene.replace(lights=[point])
    clipped = []  # the maps drawn: their vertices' clip coordinates computed
    clip = shadows._Maps._clip
    monkeypatch.setattr(shadows._Maps, "_clip",
                        lambda m, *a: (clipped.append(len(m.eye)), clip(m, *a))[1])
    skipped = _frame_maps(scene)
    empty = sorted(set(range(6)) - set(clipped))
    assert empty and all(np.isinf(skipped.depth[k]).all() for k in empty)
    # a box around everything: each face is drawn
    perspective = shadows._Maps.perspective
    monkeypatch.setattr(shadows._Maps, "perspective", lambda m, *a, corners: perspective(
        m, *a, corners=shadows._corners(corners.min(0) - 100.0, corners.max(0) + 100.0)))
    clipped.clear()
    drawn = _frame_maps(scene)
    assert len(clipped) == 6
    np.testing.assert_array_equal(skipped.depth, drawn.depth)


def _pcf_twin(depth, u, v, ref, pcf):
    """The module docstring's S for one map: the box's taps with bilinear weights at its
    edges, texel indices clamped to the map (NumPy, one point at a time)."""
    n = depth.shape[0]
    if pcf == 0:
        i, j = min(max(int(np.floor(u)), 0), n - 1), min(max(int(np.floor(v)), 0), n - 1)
        return 1.0 if ref <= depth[j, i] else 0.0
    r = (pcf - 1) // 2
    x, y = u - 0.5, v - 0.5
    i0, j0 = int(np.floor(x)), int(np.floor(y))
    fx, fy = x - i0, y - j0
    w = np.ones(2 * r + 2)
    lit, total = 0.0, 0
    for b, jj in enumerate(range(j0 - r, j0 + r + 2)):
        for a, ii in enumerate(range(i0 - r, i0 + r + 2)):
            wx = 1 - fx if a == 0 else (fx if a == 2 * r + 1 else w[a])
            wy = 1 - fy if b == 0 else (fy if b == 2 * r + 1 else w[b])
            passed = ref <= depth[min(max(jj, 0), n - 1), min(max(ii, 0), n - 1)]
            lit += wx * wy * passed
            total += passed
    return 1.0 if total == (2 * r + 2) ** 2 else lit / (2 * r + 1) ** 2


@pytest.mark.parametrize("pcf", [0, 1, 3, 5])
def test_the_lookup_is_its_twins_percentage_closer_filter(pcf):
    """`shadow_factor` on a map of random depths (an orthographic map whose texel
    coordinates are view x, y and its depth view -z, no normal offset) against the formula
    the module states, at points inside, on the edges of and outside the map."""
    from phong._kernels.shadows import PROJ_SIZE, PROJ_TEXEL, PROJ_ZA, ShadowMaps, shadow_factor

    rng = np.random.default_rng(pcf)
    n = 24
    depth = rng.uniform(1.0, 2.0, (n, n)).astype(np.float32)
    depth[rng.random((n, n)) < 0.2] = np.inf  # texels left clear
    eye = np.zeros((1, 3, 4), dtype=np.float32)
    eye[0, 0, 0] = eye[0, 1, 1] = 1.0
    eye[0, 2, 2] = -1.0
    proj = np.zeros((1, PROJ_SIZE), dtype=np.float32)
    proj[0, PROJ_TEXEL] = 0.01
    proj[0, PROJ_ZA] = 1.0  # window depth = linear depth: the map holds d
    maps = ShadowMaps(depth=depth[None], eye=eye, proj=proj, first=np.zeros(1, np.int32),
                      per_light=np.ones(1, np.int32), center=np.zeros((1, 3), np.float32),
                      params=np.array([pcf, 1.0, 1.5, 0.0], dtype=np.float32))
    normal = (np.float32(0.0), np.float32(0.0), np.float32(1.0))
    for _ in range(400):
        u, v = (np.float32(c) for c in rng.uniform(-3.0, n + 3.0, 2))
        d = np.float32(rng.uniform(0.9, 2.1))
        s = shadow_factor(maps, 0, (u, v, -d), normal, np.float32(1.0))
        ref = np.float32(d - np.float32(0.01))  # bias: one texel
        assert s == pytest.approx(_pcf_twin(depth, float(u), float(v), ref, pcf), abs=2e-6)


def _random_clip_scene(rng, n_tri):
    """Clip coordinates of random triangles around a map's view volume: most inside, some
    across its edges, the near plane (w <= 0) and the guard band."""
    pos = rng.normal(scale=(0.8, 0.8, 0.6), size=(3 * n_tri, 3)) + (0.0, 0.0, -2.0)
    pos[: n_tri // 4] *= (30.0, 30.0, 1.0)  # far out: across the guard band
    pos[n_tri // 4: n_tri // 3, 2] = rng.uniform(-1.0, 1.0, n_tri // 3 - n_tri // 4)
    clip = np.empty((pos.shape[0], 4))
    near, far = 0.1, 6.0
    clip[:, :2] = pos[:, :2]
    clip[:, 2] = -(far + near) / (far - near) * pos[:, 2] - 2 * far * near / (far - near)
    clip[:, 3] = -pos[:, 2]
    faces = rng.permutation(pos.shape[0]).reshape(-1, 3).astype(np.int32)
    return clip, faces


@pytest.mark.nojit
@pytest.mark.parametrize("seed", range(3))
def test_the_maps_set_up_and_depth_raster_draw_what_clip_and_raster_draw(seed):
    """A map drawn by its own set-up (corners projected once, the clip stage for the faces
    it clips) and depth-only raster equals, texel for texel, the frame's clip stage and
    raster (`rasterize_tile`) as the maps' state draws, with and without a polygon offset."""
    from phong._kernels.bin import TILE, tile_rect
    from phong._kernels.depth_raster import rasterize_depth_tile
    from phong._kernels.rasterize import TileVisibility, rasterize_tile
    from phong._kernels.targets import DepthTarget
    from phong.raster.bin import bin_stage
    from phong.raster.clip import clip_stage
    from phong.raster.shadows import _Maps
    from phong.raster.targets import draw_stage

    rng = np.random.default_rng(seed)
    clip, faces = _random_clip_scene(rng, 60)
    r = 96
    for slope in (0.0, 3.0):
        maps = _Maps(np.zeros((clip.shape[0], 3), np.float32), faces, r, 4, 1, slope)
        state = maps.state
        fast = maps._setup(clip)
        fast = fast._replace(**{k: getattr(fast, k).copy() for k in fast._fields})
        slow = clip_stage(clip, faces, state)
        drawn = []
        for setup in (fast, slow):
            target = DepthTarget(np.empty((r, r), np.float32), np.ones(4, np.uint8))
            draw_stage(setup, bin_stage(setup, r, r), state, None, target)
            drawn.append(target.depth)
        assert np.isfinite(drawn[1]).sum() > 500  # something was drawn
        np.testing.assert_array_equal(drawn[0], drawn[1])
        # tile by tile, the depth-only raster against the frame's
        bins = bin_stage(slow, r, r)
        clamp = slope != 0.0
        for tile in range(bins.start.shape[0] - 1):
            x0, y0, x1, y1 = tile_rect(bins, tile)
            a = np.ones((TILE, TILE), np.float32)
            b = np.ones((TILE, TILE), np.float32)
            rasterize_depth_tile(slow, bins, tile, x0, y0, x1, y1, a, clamp)
            vis = TileVisibility(np.full((TILE, TILE), -1, np.int32),
                                 np.empty((TILE, TILE, 2), np.float32))
            rasterize_tile(slow, bins, tile, x0, y0, x1, y1, state, b, vis, None)
            np.testing.assert_array_equal(a, b)
