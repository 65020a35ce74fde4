"""The illumination equation against its formulas, pixel by pixel (analytic references)."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import NO_AMBIENT, pixel_grid, render_sphere, render_wall

import phong
from phong import Light, LightModel, Material

TOL = 2.0 / 255.0


def unit(v):
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v)


def sphere_normals(n, height=2.2, inner=0.97):
    x, y = pixel_grid(n, height)
    r2 = x * x + y * y
    inside = r2 < inner**2
    z = np.sqrt(np.clip(1.0 - r2, 0.0, None))
    return np.dstack([x, y, z]), inside


def test_lambert_on_a_sphere_every_interior_pixel(diffuse_only):
    light = unit([1.0, 2.0, 3.0])
    img = render_sphere([Light(direction=tuple(light))], diffuse_only)
    N, inside = sphere_normals(img.width)
    expect = np.clip(N @ light, 0.0, None)[..., None] * np.array(diffuse_only.diffuse)
    err = np.abs(img.rgb - expect)[inside]
    assert inside.sum() > 15000
    assert err.max() <= TOL, err.max()


@pytest.mark.parametrize("angle", [0.0, 45.0, 90.0])
def test_lambert_at_0_45_90_degrees(angle, diffuse_only):
    a = np.radians(angle)
    img = render_wall([Light(direction=(np.sin(a), 0.0, np.cos(a)))], diffuse_only)
    assert np.allclose(img.rgb[60, 60], np.array(diffuse_only.diffuse) * max(np.cos(a), 0.0),
                       atol=1e-5)


@pytest.mark.parametrize("form", ["blinn", "phong"])
def test_specular_follows_its_formula(form):
    light = unit([-1.0, 1.0, 2.0])
    mat = Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), specular=(1, 1, 1), shininess=40.0)
    img = render_sphere([Light(direction=tuple(light))], mat, specular=form)
    N, inside = sphere_normals(img.width)
    V = np.array([0.0, 0.0, 1.0])
    ndl = N @ light
    if form == "blinn":
        s = N @ unit(light + V)
    else:
        R = 2.0 * ndl[..., None] * N - light
        s = R @ V
    expect = np.where(ndl > 0, np.clip(s, 0, None) ** 40.0, 0.0)
    err = np.abs(img.rgb[..., 0] - expect)[inside]
    assert err.max() <= 4 * TOL, err.max()
    # the highlight peaks where N = H (both forms), i.e. at H's projection on the image
    H = unit(light + V)
    row, col = np.unravel_index(np.argmax(img.rgb[..., 0]), img.rgb.shape[:2])
    x, y = pixel_grid(img.width)
    assert abs(x[row, col] - H[0]) < 0.03 and abs(y[row, col] - H[1]) < 0.03


def test_blinn_and_phong_highlights_differ_in_width():
    light = unit([-1.0, 1.0, 2.0])
    mat = Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), specular=(1, 1, 1), shininess=40.0)
    blinn = render_sphere([Light(direction=tuple(light))], mat, specular="blinn").rgb[..., 0]
    phong_ = render_sphere([Light(direction=tuple(light))], mat, specular="phong").rgb[..., 0]
    # (R·V) = cos 2θ falls faster than (N·H) = cos θ: the Phong lobe is narrower
    assert (phong_ > 0.5).sum() < 0.5 * (blinn > 0.5).sum()


@pytest.mark.parametrize("att", [(1.0, 0.0, 0.0), (0.0, 0.0, 1.0), (0.5, 0.3, 0.0),
                                 (0.2, 0.1, 0.4)])
def test_attenuation_follows_formula(att, diffuse_only):
    h = 1.5
    img = render_wall([Light(type="point", position=(0.0, 0.0, h), attenuation=att)],
                      diffuse_only)
    x, y = pixel_grid(img.width, 4.0)
    d = np.sqrt(x * x + y * y + h * h)
    expect = (h / d) / (att[0] + att[1] * d + att[2] * d * d)
    got = img.rgb[..., 0] / diffuse_only.diffuse[0]
    assert np.abs(got - expect).max() <= TOL


def test_inverse_square_law():
    mat = Material(ambient=(0, 0, 0), diffuse=(1, 1, 1))
    near = render_wall([Light(type="point", position=(0, 0, 1.0), attenuation=(0, 0, 1))], mat)
    far = render_wall([Light(type="point", position=(0, 0, 2.0), attenuation=(0, 0, 1))], mat)
    assert near.rgb[60, 60, 0] == pytest.approx(1.0, abs=1e-5)
    assert far.rgb[60, 60, 0] == pytest.approx(0.25, abs=1e-5)


@pytest.mark.parametrize("cutoff,exponent", [(30.0, 0.0), (30.0, 10.0), (60.0, 64.0)])
def test_spot_cone_edge_and_exponent(cutoff, exponent, diffuse_only):
    h = 1.0
    light = Light(type="spot", position=(0.0, 0.0, h), spot_direction=(0.0, 0.0, -1.0),
                  spot_cutoff=cutoff, spot_exponent=exponent)
    img = render_wall([light], diffuse_only)
    x, y = pixel_grid(img.width, 4.0)
    r = np.sqrt(x * x + y * y)
    d = np.sqrt(r * r + h * h)
    cos_a = h / d
    inside = cos_a >= np.cos(np.radians(cutoff))
    expect = np.where(inside, (h / d) * cos_a**exponent, 0.0)
    got = img.rgb[..., 0] / diffuse_only.diffuse[0]
    edge = np.abs(np.degrees(np.arctan2(r, h)) - cutoff) < 1.5  # pixels at the cone's rim
    assert np.abs(got - expect)[~edge].max() <= TOL
    assert (got[~edge & ~inside] == 0.0).all() and (got[~edge & inside] > 0.0).all()


def test_local_versus_infinite_viewer():
    mat = Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), specular=(1, 1, 1), shininess=30.0)
    L = unit([1.0, 0.0, 1.0])
    x, y = pixel_grid(121, 4.0)
    p = np.dstack([x, y, np.full_like(x, -5.0)])  # view space: the wall is 5 in front of the eye
    out = {}
    for local in (False, True):
        model = LightModel(ambient=(0, 0, 0), local_viewer=local)
        img = render_wall([Light(direction=tuple(L))], mat, model=model)
        V = -p / np.linalg.norm(p, axis=-1, keepdims=True) if local else np.array([0, 0, 1.0])
        H = L + V
        H = H / np.linalg.norm(H, axis=-1, keepdims=True)
        expect = np.clip(H[..., 2], 0, None) ** 30.0
        assert np.abs(img.rgb[..., 0] - expect).max() <= TOL
        out[local] = img.rgb[..., 0]
    assert np.abs(out[True] - out[False]).max() > 0.1


def test_two_sided_lighting_uses_back_material_and_negated_normal():
    front = Material(ambient=(0, 0, 0), diffuse=(1.0, 0.0, 0.0))
    back = Material(ambient=(0, 0, 0), diffuse=(0.0, 0.5, 0.0))
    light = [Light(direction=(0.0, 0.0, 1.0))]
    one = render_wall(light, front, flip=True, back_material=back)
    two = render_wall(light, front, flip=True, back_material=back,
                      model=LightModel(ambient=(0, 0, 0), two_side=True))
    # one-sided: the back face is lit with the front material and its own normal (away: dark)
    assert np.allclose(one.rgb[60, 60], 0.0)
    assert np.allclose(two.rgb[60, 60], (0.0, 0.5, 0.0), atol=1e-6)
    # the front face is unaffected by two-sided lighting
    f2 = render_wall(light, front, back_material=back,
                     model=LightModel(ambient=(0, 0, 0), two_side=True))
    assert np.allclose(f2.rgb[60, 60], (1.0, 0.0, 0.0), atol=1e-6)


def test_emission_alone():
    mat = Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), emission=(0.3, 0.5, 0.7))
    for shading in ("constant", "flat", "gouraud", "phong"):
        img = render_sphere([], mat, shading=shading)
        covered = img.depth < 1.0
        assert covered.sum() > 15000
        assert np.allclose(img.rgb[covered], (0.3, 0.5, 0.7), atol=1e-6)
        assert np.allclose(img.rgb[~covered], 0.0)


def test_global_and_light_ambient():
    mat = Material(ambient=(0.5, 0.4, 0.2), diffuse=(0, 0, 0))
    model = LightModel(ambient=(0.2, 0.2, 0.2))
    img = render_wall([Light(direction=(0, 0, 1), ambient=(0.1, 0.3, 0.5))], mat, model=model)
    assert np.allclose(img.rgb[60, 60], np.array(mat.ambient) * (0.2 + np.array([0.1, 0.3, 0.5])),
                       atol=1e-6)


@pytest.mark.parametrize("n", [8, 64])
def test_lights_add_linearly_before_clamping(n, diffuse_only):
    L = unit([0.3, 0.2, 1.0])
    one = render_sphere([Light(direction=tuple(L))], diffuse_only)
    many = render_sphere([Light(direction=tuple(L), diffuse=(0.25, 0.25, 0.25))
                          for _ in range(n)], diffuse_only)
    assert np.allclose(many.rgb, one.rgb * 0.25 * n, rtol=1e-4, atol=1e-5)
    assert many.rgb.max() > 1.0  # unclamped inside the pipeline
    clamped = render_sphere([Light(direction=tuple(L), diffuse=(0.25, 0.25, 0.25))
                             for _ in range(n)], diffuse_only, clamp=True)
    assert np.allclose(clamped.rgb, np.minimum(many.rgb, 1.0), atol=1e-6)


def test_lights_of_different_kinds_sum():
    mat = Material(ambient=(0, 0, 0), diffuse=(1, 1, 1))
    a = Light(direction=(0, 0, 1), diffuse=(0.2, 0, 0))
    b = Light(type="point", position=(0, 0, 2), diffuse=(0, 0.3, 0))
    c = Light(type="spot", position=(0, 0, 2), diffuse=(0, 0, 0.4), spot_cutoff=45.0)
    both = render_wall([a, b, c], mat).rgb
    parts = sum(render_wall([li], mat).rgb for li in (a, b, c))
    assert np.allclose(both, parts, atol=1e-6)


def test_separate_specular_matches_single_colour_unclamped():
    mat = Material(ambient=(0, 0, 0), diffuse=(0.5, 0.2, 0.1), specular=(1, 1, 1), shininess=20)
    L = [Light(direction=tuple(unit([1, 1, 2])))]
    a = render_sphere(L, mat).rgb
    b = render_sphere(L, mat, model=LightModel(ambient=(0, 0, 0), separate_specular=True)).rgb
    assert np.allclose(a, b, atol=1e-5)


def test_no_lights_no_diffuse_is_ambient_only():
    img = render_sphere([], Material(), model=LightModel())
    covered = img.depth < 1.0
    assert np.allclose(img.rgb[covered], 0.2 * 0.2, atol=1e-6)


def test_shininess_zero_gives_full_specular_where_lit():
    mat = Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), specular=(0.5, 0.5, 0.5), shininess=0)
    img = render_wall([Light(direction=(0, 0, 1))], mat, model=NO_AMBIENT)
    assert np.allclose(img.rgb, 0.5, atol=1e-6)


def test_render_is_deterministic(diffuse_only):
    a = render_sphere([Light(direction=(1, 1, 1))], diffuse_only).rgb
    b = render_sphere([Light(direction=(1, 1, 1))], diffuse_only).rgb
    assert np.array_equal(a, b)


def test_gl_mode_clamps_per_vertex_for_gouraud():
    mat = Material(ambient=(0, 0, 0), diffuse=(1, 1, 1))
    lights = [Light(direction=(0, 0, 1), diffuse=(3, 3, 3))]
    img = phong.render(phong.Scene(camera=__import__("conftest").ortho_camera(), lights=lights,
                                   objects=[phong.Object(phong.scene.shapes.sphere(), mat)]),
                       64, 64, shading="gouraud", clamp=True)
    assert img.rgb.max() <= 1.0


HEADLIGHTS = [Light(type="point", position=(0.0, 0.0, 0.0), space="view"),
              Light(type="spot", position=(0.0, 0.0, 0.0), spot_direction=(0.0, 0.0, -1.0),
                    spot_cutoff=10.0, space="view"),
              Light(direction=(0.0, 0.0, 1.0), space="view")]
EYES = [(0.0, 0.0, 4.0), (4.0, 0.0, 0.0), (0.0, 0.0, -4.0), (-1.5, 2.0, -3.0), (0.5, -3.9, 0.3)]


def facing_pixel(lights, eye, diffuse_only, n=33):
    """The centre pixel (the optical axis) of a unit sphere at the origin seen from `eye`:
    the sphere's point nearest the eye, whose normal points at the eye."""
    up = (0.0, 0.0, 1.0) if abs(eye[1]) > 3.0 else (0.0, 1.0, 0.0)
    scene = phong.Scene(camera=phong.Camera.look_at(eye, (0.0, 0.0, 0.0), up, fov_y=40.0),
                        lights=lights, light_model=NO_AMBIENT,
                        objects=[phong.Object(phong.scene.shapes.sphere(slices=96, stacks=48),
                                              diffuse_only)])
    return phong.render(scene, n, n, shading="phong").rgb[n // 2, n // 2]


@pytest.mark.parametrize("light", HEADLIGHTS, ids=["point", "spot", "directional"])
def test_a_view_space_light_moves_with_the_camera(light, diffuse_only):
    """A headlight lights the facing point head-on (n·L = 1, no attenuation) from any eye."""
    for eye in EYES:
        np.testing.assert_allclose(facing_pixel([light], eye, diffuse_only),
                                   diffuse_only.diffuse, atol=TOL, err_msg=str(eye))


def test_a_world_space_light_stays_put(diffuse_only):
    light = Light(type="point", position=(0.0, 0.0, 4.0))  # at the first eye, in the world
    seen = [facing_pixel([light], eye, diffuse_only) for eye in EYES]
    np.testing.assert_allclose(seen[0], diffuse_only.diffuse, atol=TOL)
    assert (seen[1] < 0.5 * seen[0]).all() and (seen[2] == 0.0).all()  # side-on, behind


def test_pack_lights_moves_world_lights_only():
    from phong.lighting.layout import LIGHT_POSITION, LIGHT_SPOT_DIRECTION, pack_lights

    view = phong.Camera(eye=(3.0, 1.0, 2.0), target=(0.0, 0.5, 0.0)).view_from_world()
    spot = dict(type="spot", position=(1.0, 2.0, 3.0), spot_direction=(0.0, -1.0, 0.0),
                spot_cutoff=30.0)
    world, eye = pack_lights([Light(**spot), Light(**spot, space="view")], view)
    np.testing.assert_allclose(world[LIGHT_POSITION:LIGHT_POSITION + 3],
                               (view @ (1.0, 2.0, 3.0, 1.0))[:3], atol=1e-5)
    np.testing.assert_allclose(eye[LIGHT_POSITION:LIGHT_POSITION + 3], (1.0, 2.0, 3.0))
    np.testing.assert_allclose(eye[LIGHT_SPOT_DIRECTION:LIGHT_SPOT_DIRECTION + 3],
                               (0.0, -1.0, 0.0))
    with pytest.raises(phong.InputError, match="space"):
        Light(space="camera")
