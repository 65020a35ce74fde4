"""Area lights (the ray tracer's soft shadows): `phong.Light`'s area keys and their checks,
in Python and in scene files; the points `area_point` puts on a rectangle or a sphere
(in the area, stratified, deterministic); `pack_area`'s view-space rows."""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

from phong import InputError, Light
from phong._kernels.area_lights import (
    AREA_KIND,
    AREA_NONE,
    AREA_RADIUS,
    AREA_RECTANGLE,
    AREA_SAMPLES,
    AREA_SIZE,
    AREA_SPHERE,
    AREA_U,
    AREA_V,
    area_point,
    lattice_point,
    seed_offsets,
)
from phong.io.scenefile import load_scene
from phong.trace.area import pack_area, shadow_samples

RECT = dict(position=(0.0, 2.0, 0.0), area="rectangle", area_u=(1.0, 0.0, 0.0),
            area_v=(0.0, 0.0, 0.5))
BALL = dict(position=(1.0, 1.0, -3.0), area="sphere", area_radius=0.5)


# ---------------------------------------------------------------- the Light's checks

BAD = [  # (keys, the key `where` names, a fragment of the message)
    ({"direction": (0, 1, 0), "area": "sphere", "area_radius": 1.0}, "area", "directional"),
    ({"area": "rectangle", "area_u": (1, 0, 0), "area_v": (0, 1, 0)}, "area", "directional"),
    ({**BALL, "area": "disc"}, "area", "rectangle, sphere"),
    ({**BALL, "area": 1}, "area", "rectangle, sphere"),
    ({"position": (0, 1, 0), "area_u": (1, 0, 0)}, "area_u", "no area"),
    ({"position": (0, 1, 0), "area_v": (1, 0, 0)}, "area_v", "no area"),
    ({"position": (0, 1, 0), "area_radius": 0.5}, "area_radius", "no area"),
    ({"position": (0, 1, 0), "area_samples": 4}, "area_samples", "no area"),
    ({"direction": (0, 1, 0), "area_samples": 4}, "area_samples", "no area"),
    ({**RECT, "area_radius": 0.5}, "area_radius", "sphere"),
    ({**BALL, "area_u": (1, 0, 0)}, "area_u", "rectangle"),
    ({**BALL, "area_v": (1, 0, 0)}, "area_v", "rectangle"),
    ({"position": (0, 1, 0), "area": "rectangle", "area_v": (1, 0, 0)}, "area_u", "missing"),
    ({"position": (0, 1, 0), "area": "rectangle", "area_u": (1, 0, 0)}, "area_v", "missing"),
    ({**RECT, "area_u": (0, 0, 0)}, "area_u", "non-zero"),
    ({**RECT, "area_v": (0, 0, 0)}, "area_v", "non-zero"),
    ({**RECT, "area_v": (-2.0, 0.0, 0.0)}, "area_v", "parallel"),
    ({**RECT, "area_v": (1.0, 1e-9, 0.0)}, "area_v", "parallel"),
    ({**RECT, "area_u": (1, 0)}, "area_u", "3 finite numbers"),
    ({**RECT, "area_v": (0, np.nan, 1)}, "area_v", "3 finite numbers"),
    ({"position": (0, 1, 0), "area": "sphere"}, "area_radius", "missing"),
    ({**BALL, "area_radius": 0.0}, "area_radius", "> 0"),
    ({**BALL, "area_radius": -1.0}, "area_radius", "> 0"),
    ({**BALL, "area_radius": math.inf}, "area_radius", "finite"),
    ({**BALL, "area_radius": "1"}, "area_radius", "expected a number"),
    ({**BALL, "area_samples": 0}, "area_samples", "1..4096"),
    ({**BALL, "area_samples": 4097}, "area_samples", "1..4096"),
    ({**BALL, "area_samples": 16.0}, "area_samples", "whole number"),
    ({**BALL, "area_samples": True}, "area_samples", "whole number"),
    ({**BALL, "area_samples": np.bool_(True)}, "area_samples", "whole number"),
]


@pytest.mark.parametrize("keys,key,fragment", BAD)
def test_bad_area_keys_are_refused_naming_the_key(keys, key, fragment):
    with pytest.raises(InputError) as info:
        Light(**keys)
    assert info.value.where == f"key {key}"
    assert fragment in info.value.message
    assert key in info.value.message  # the message names the key too, not only `where`


def test_good_area_lights_keep_their_values():
    rect = Light(**RECT, area_samples=np.int64(9))
    assert rect.type == "point" and rect.area == "rectangle"
    assert rect.area_u == (1.0, 0.0, 0.0) and rect.area_v == (0.0, 0.0, 0.5)
    assert rect.area_samples == 9 and type(rect.area_samples) is int
    ball = Light(type="spot", spot_cutoff=40.0, **BALL)
    assert ball.area == "sphere" and ball.area_radius == 0.5 and ball.area_samples == 16
    assert Light().area == "" and Light(position=(1, 2, 3)).area_samples == 16
    # a slanted (non-orthogonal) rectangle, a parallelogram, is fine
    assert Light(**{**RECT, "area_v": (1.0, 0.0, 1.0)}).area_v == (1.0, 0.0, 1.0)
    assert Light(**BALL, area_samples=1).area_samples == 1
    assert Light(**BALL, area_samples=4096).area_samples == 4096


@pytest.mark.parametrize("light", [Light(**RECT), Light(**BALL, area_samples=64),
                                   Light(type="spot", space="view", **BALL),
                                   Light(position=(0, 1, 0)), Light()])
def test_asdict_makes_the_same_light_again(light):
    assert Light(**dataclasses.asdict(light)) == light
    through_json = json.loads(json.dumps(dataclasses.asdict(light)))
    assert Light(**through_json) == light


def test_replace_keeps_checks_and_drops_another_shapes_keys():
    rect = Light(**RECT)
    assert rect.replace(area_samples=4).area_samples == 4
    assert rect.replace(area_samples=4).area_u == rect.area_u
    ball = rect.replace(area="sphere", area_radius=0.25)  # the edges are dropped
    assert ball == Light(position=RECT["position"], area="sphere", area_radius=0.25)
    back = ball.replace(area="rectangle", area_u=(2, 0, 0), area_v=(0, 2, 0))
    assert back.area_radius == 0.0 and back.area_u == (2.0, 0.0, 0.0)
    assert rect.replace(area="") == Light(position=RECT["position"])
    assert rect.replace(type="directional") == Light()  # a directional light has no area
    with pytest.raises(InputError, match="area_radius"):
        rect.replace(area="sphere")  # a sphere needs its radius
    with pytest.raises(InputError) as info:
        rect.replace(area_v=(3.0, 0.0, 0.0))
    assert info.value.where == "key area_v"


# ---------------------------------------------------------------- scene files

def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "scene.toml"
    path.write_text(text, encoding="utf-8")
    return path


def test_a_scene_file_reads_area_lights(tmp_path):
    scene = load_scene(_write(tmp_path, """
[[lights]]
position = [0.0, 2.0, 0.0]
area = "rectangle"
area_u = [1.0, 0.0, 0.0]
area_v = [0.0, 0.0, 0.5]
[[lights]]
type = "spot"
position = [1.0, 1.0, -3.0]
spot_cutoff = 40.0
area = "sphere"
area_radius = 0.5
area_samples = 64
space = "view"
[[lights]]
position = [0.0, 5.0, 0.0]
area = ""
"""))
    rect, ball, point = scene.lights
    assert rect == Light(**RECT)
    assert ball == Light(type="spot", spot_cutoff=40.0, area_samples=64, space="view", **BALL)
    assert point == Light(position=(0.0, 5.0, 0.0)) and point.area == ""
    # what Python writes (asdict, JSON) a file reads back as the same light
    lines = "\n".join(f"{k} = {json.dumps(v)}" for k, v in
                      json.loads(json.dumps(dataclasses.asdict(ball))).items() if v is not None)
    again = load_scene(_write(tmp_path, f"[[lights]]\n{lines}\n")).lights[0]
    assert again == ball


FILE_BAD = [  # (the [[lights]] table's lines, the key `where` names, a fragment)
    ('direction = [0, 1, 0]\narea = "sphere"\narea_radius = 1.0', "area", "directional"),
    ('position = [0, 1, 0]\narea = "disc"', "area", "rectangle, sphere"),
    ('position = [0, 1, 0]\narea = 2', "area", "a string"),
    ('position = [0, 1, 0]\narea_radius = 0.5', "area_radius", "no area"),
    ('position = [0, 1, 0]\narea = "sphere"\narea_radius = -0.5', "area_radius", "> 0"),
    ('position = [0, 1, 0]\narea = "sphere"\narea_radius = "big"', "area_radius", "a number"),
    ('position = [0, 1, 0]\narea = "sphere"\narea_radius = 1.0\narea_u = [1, 0, 0]',
     "area_u", "rectangle"),
    ('position = [0, 1, 0]\narea = "rectangle"\narea_u = [1, 0, 0]\narea_v = [2, 0, 0]',
     "area_v", "parallel"),
    ('position = [0, 1, 0]\narea = "rectangle"\narea_u = [1, 0]\narea_v = [0, 1, 0]',
     "area_u", "list of 3 numbers"),
    ('position = [0, 1, 0]\narea = "sphere"\narea_radius = 1.0\narea_samples = 2.5',
     "area_samples", "whole number"),
    ('position = [0, 1, 0]\narea = "sphere"\narea_radius = 1.0\narea_samples = 5000',
     "area_samples", "1..4096"),
    ('position = [0, 1, 0]\narea = "sphere"\narea_size = 1.0', "area_size", "unknown key"),
]


@pytest.mark.parametrize("lines,key,fragment", FILE_BAD)
def test_bad_area_keys_in_a_file_name_the_file_and_key(tmp_path, lines, key, fragment):
    path = _write(tmp_path, f"[[lights]]\nposition = [0, 9, 0]\n[[lights]]\n{lines}\n")
    with pytest.raises(InputError) as info:
        load_scene(path)
    e = info.value
    assert e.source == str(path) and e.where == f"key lights[1].{key}"
    assert fragment in e.message and "\n" not in str(e)


# ---------------------------------------------------------------- the sampler

def _area(*lights: Light) -> np.ndarray:
    return pack_area(list(lights), np.eye(4))


def _points(area, i, center, p, n, seed):
    c = np.asarray(center, dtype=np.float32)
    q = np.asarray(p, dtype=np.float32)
    return np.array([area_point(area, i, c[0], c[1], c[2], q[0], q[1], q[2], s, seed)
                     for s in range(n)], dtype=np.float64)


@pytest.mark.nojit
@pytest.mark.parametrize("n", [1, 2, 3, 7, 16, 100, 257])
def test_the_lattice_has_one_point_in_each_of_n_slabs(n):
    """The rank-1 lattice's first coordinate, rotated, is one point per slab [k/n, (k+1)/n);
    its second, frac(s/φ + o2), leaves no gap wider than 2/n on the circle (three-distance
    theorem: the gaps take at most three lengths; measured up to 1.73/n)."""
    for seed in (0, 1, 12345, -7, 2**40 + 3):
        pts = np.array([lattice_point(s, n, seed) for s in range(n)])
        assert pts.min() >= 0.0 and pts.max() < 1.0
        assert sorted(np.floor(pts[:, 0] * n).astype(int)) == list(range(n))
        b = np.sort(pts[:, 1])
        gaps = np.diff(np.r_[b, b[0] + 1.0])
        assert gaps.max() < 2.0 / n + 1e-12


@pytest.mark.nojit
def test_seeds_give_deterministic_distinct_uniform_rotations():
    offsets = np.array([seed_offsets(seed) for seed in range(2000)])
    assert np.array_equal(offsets, np.array([seed_offsets(seed) for seed in range(2000)]))
    assert len({tuple(o) for o in offsets}) == 2000  # every seed its own rotation
    assert offsets.min() >= 0.0 and offsets.max() < 1.0
    for col in offsets.T:  # 10 bins of 200 expected each: far from 200 would be a bias
        counts = np.histogram(col, bins=10, range=(0, 1))[0]
        assert counts.min() > 140 and counts.max() < 260, counts
    # neighbouring seeds (neighbouring hits) are uncorrelated, and so are the two offsets
    assert abs(np.corrcoef(offsets[:-1, 0], offsets[1:, 0])[0, 1]) < 0.1
    assert abs(np.corrcoef(offsets[:, 0], offsets[:, 1])[0, 1]) < 0.1
    assert seed_offsets(2**40) != seed_offsets(0)  # the high half counts


@pytest.mark.nojit
@pytest.mark.parametrize("v", [(0.0, 0.0, 0.5), (0.6, 0.3, 0.8)])  # square-on, slanted
def test_rectangle_samples_lie_in_it_spread_over_it(v):
    light = Light(**{**RECT, "area_v": v}, area_samples=64)
    area = _area(light)
    c, u, w = np.array(light.position), np.array(light.area_u), np.array(v)
    normal = np.cross(u, w)
    for seed in (0, 3, 99):
        pts = _points(area, 0, c, (0.3, -1.0, 0.2), 64, seed)
        assert np.abs((pts - c) @ normal).max() < 1e-6  # in the plane
        ab = np.linalg.lstsq(np.stack([u, w], 1), (pts - c).T, rcond=None)[0].T
        assert np.abs(ab).max() <= 0.5 + 1e-6  # inside: centre + a·u + b·v, |a|, |b| <= 1/2
        assert np.abs(ab.mean(0)).max() < 0.05  # mean near the centre
        quadrants = {(a > 0, b > 0) for a, b in ab}
        assert len(quadrants) == 4
        # the first lattice axis: one point per slab of u
        assert sorted(np.floor((ab[:, 0] + 0.5) * 64).astype(int)) == list(range(64))
    # the same seed, the same points; another seed, other points
    p = (0.3, -1.0, 0.2)
    assert np.array_equal(_points(area, 0, c, p, 16, 5), _points(area, 0, c, p, 16, 5))
    assert not np.allclose(_points(area, 0, c, p, 16, 5), _points(area, 0, c, p, 16, 6))


@pytest.mark.nojit
@pytest.mark.parametrize("center,radius,p", [
    ((1.0, 1.0, -3.0), 0.5, (0.2, 0.1, 0.3)),
    ((0.0, 0.0, 0.0), 1.0, (0.0, 0.0, 1.5)),  # close: a wide cone
    ((0.0, 3.0, 0.0), 0.01, (0.0, -5.0, 0.0)),  # small and far: a narrow one, along -y
    ((0.0, 0.0, -2.0), 0.3, (0.0, 0.0, 8.0)),  # along -z, the frame's other branch
])
def test_sphere_samples_lie_on_the_cap_facing_p_inside_the_cone(center, radius, p):
    light = Light(position=center, area="sphere", area_radius=radius, area_samples=64)
    area = _area(light)
    c, q = np.array(center), np.array(p)
    d = np.linalg.norm(c - q)
    cos_max = math.sqrt(1.0 - (radius / d) ** 2)
    for seed in (0, 17, -4):
        pts = _points(area, 0, c, q, 64, seed)
        r = np.linalg.norm(pts - c, axis=1)
        # 1e-5 of the radius, and the float32 rounding of a point far from the origin
        assert np.abs(r - radius).max() <= 1e-5 * radius + 4e-7 * np.abs(c).max()
        assert ((pts - c) @ (q - c)).min() >= 0.0  # the side facing p
        # the nearest intersection: the outward normal there faces p
        assert np.einsum("ij,ij->i", pts - c, q - pts).min() >= -1e-6
        to = (pts - q) / np.linalg.norm(pts - q, axis=1)[:, None]
        cos_t = to @ ((c - q) / d)
        assert cos_t.min() >= cos_max - 1e-6  # inside the cone of the visible cap
        # uniform in solid angle: cos θ = 1 - a·(1 - cos θ_max), a the lattice's first
        # coordinate (one per slab: cos θ uniform on [cos θ_max, 1], stratified)
        a = np.array([lattice_point(s, 64, seed)[0] for s in range(64)])
        np.testing.assert_allclose(cos_t, 1.0 - a * (1.0 - cos_max), rtol=0, atol=1e-6)
    assert np.array_equal(_points(area, 0, c, q, 8, 1), _points(area, 0, c, q, 8, 1))
    assert not np.allclose(_points(area, 0, c, q, 8, 1), _points(area, 0, c, q, 8, 2))


@pytest.mark.nojit
def test_the_centre_inside_a_sphere_for_one_sample_and_for_a_point():
    ball = Light(**BALL, area_samples=8)
    rect = Light(**RECT, area_samples=1)
    area = _area(ball, rect, Light(position=(4.0, 5.0, 6.0)))
    c = np.array(BALL["position"])
    for p in (c, c + (0.2, -0.1, 0.3), c + (0.5, 0.0, 0.0)):  # centre, inside, on it
        pts = _points(area, 0, c, p, 8, 11)
        np.testing.assert_array_equal(pts, np.tile(c, (8, 1)))
    np.testing.assert_array_equal(_points(area, 1, RECT["position"], (0, 0, 0), 1, 3),
                                  [RECT["position"]])
    np.testing.assert_array_equal(_points(area, 2, (4, 5, 6), (0, 0, 0), 1, 3), [(4, 5, 6)])


@pytest.mark.nojit
def test_a_radius_below_float32s_range_is_the_centre():
    """area_radius = 1e-300 is valid but packs to 0 in float32: its points are the centre
    (finite), not the NaN of a zero-sized cone."""
    tiny = Light(position=(0.0, 3.0, 0.0), area="sphere", area_radius=1e-300, area_samples=8)
    area = _area(tiny)
    assert area[0, AREA_RADIUS] == 0.0
    np.testing.assert_array_equal(_points(area, 0, (0.0, 3.0, 0.0), (1.0, 0.0, 0.0), 8, 5),
                                  np.tile((0.0, 3.0, 0.0), (8, 1)))


# ---------------------------------------------------------------- packing

@pytest.mark.nojit
def test_pack_area_turns_world_edges_into_view_space():
    a = math.radians(30.0)
    rot = np.array([[math.cos(a), 0.0, math.sin(a)], [0.0, 1.0, 0.0],
                    [-math.sin(a), 0.0, math.cos(a)]])
    view_from_world = np.eye(4)
    view_from_world[:3, :3] = rot
    view_from_world[:3, 3] = (0.5, -2.0, -7.0)  # a translation moves no edge
    lights = [Light(**RECT), Light(**RECT, space="view", area_samples=4),
              Light(**BALL, area_samples=32), Light(position=(0, 1, 0)), Light()]
    rows = pack_area(lights, view_from_world)
    assert rows.shape == (5, AREA_SIZE) and rows.dtype == np.float32
    assert rows.flags.c_contiguous
    np.testing.assert_allclose(rows[0, AREA_U:AREA_U + 3], rot @ RECT["area_u"], atol=1e-7)
    np.testing.assert_allclose(rows[0, AREA_V:AREA_V + 3], rot @ RECT["area_v"], atol=1e-7)
    np.testing.assert_array_equal(rows[1, AREA_U:AREA_U + 3], RECT["area_u"])  # view space
    np.testing.assert_array_equal(rows[1, AREA_V:AREA_V + 3], RECT["area_v"])
    assert rows[2, AREA_KIND] == AREA_SPHERE and rows[2, AREA_RADIUS] == 0.5
    assert [rows[i, AREA_KIND] for i in range(5)] == [AREA_RECTANGLE, AREA_RECTANGLE,
                                                      AREA_SPHERE, AREA_NONE, AREA_NONE]
    assert rows[:, AREA_SAMPLES].tolist() == [16, 4, 32, 1, 1]
    assert shadow_samples(lights).tolist() == [16, 4, 32, 1, 1]
    assert shadow_samples(lights).dtype == np.int64
    assert pack_area([], view_from_world).shape == (0, AREA_SIZE)
    assert shadow_samples([]).shape == (0,)
    # the rotated rectangle's samples lie in the rotated plane, about the moved centre
    centre = (view_from_world @ [*RECT["position"], 1.0])[:3]
    pts = _points(rows, 0, centre, (0, 0, 0), 16, 2)
    normal = rot @ np.cross(RECT["area_u"], RECT["area_v"])
    assert np.abs((pts - centre) @ normal).max() < 1e-5
