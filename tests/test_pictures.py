"""The lecture's pictures: terms that add up to the render, comparison sheets whose cells are
the renders, profiles whose values are the pixels, and the lecture's screen-space
interpolation checked against its scanline formulas computed by hand."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import numpy as np
import pytest

import phong
from phong.apps.cli import main
from phong.errors import InputError
from phong.scene import shapes

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
W, H = 64, 48


def _sphere_scene(**light):
    cam = phong.Camera(eye=(0, 0, 5), projection="ortho", height=2.4)
    mat = phong.Material(ambient=(0.2, 0.3, 0.4), diffuse=(0.6, 0.5, 0.4),
                         specular=(0.5, 0.5, 0.5), emission=(0.05, 0.1, 0.0), shininess=20.0)
    lights = [phong.Light(type="directional", direction=(1, 1, 2), ambient=(0.1, 0.1, 0.1),
                          **light),
              phong.Light(type="point", position=(-2, 1, 3), diffuse=(0.3, 0.2, 0.6),
                          attenuation=(1.0, 0.1, 0.0))]
    obj = phong.Object(shapes.sphere(1.0, 48, 24), mat)
    return phong.Scene(camera=cam, lights=lights, objects=[obj],
                       light_model=phong.LightModel(ambient=(0.2, 0.2, 0.2)),
                       settings=phong.RenderSettings(background=(0.1, 0.2, 0.3)))


def _assert_sum(t, rtol=2e-6):
    total, ref = t.sum(), t.render.rgb
    np.testing.assert_allclose(total, ref, atol=rtol * max(1.0, float(np.abs(ref).max())))


@pytest.mark.parametrize("shading", ["constant", "flat", "gouraud", "phong"])
def test_the_terms_add_up_to_the_render_under_every_shading_model(shading):
    t = phong.terms(_sphere_scene(), W, H, shading=shading, samples=4)
    assert list(t) == ["emission", "global ambient", "ambient", "diffuse", "specular",
                       "background"]
    _assert_sum(t)
    assert all(np.abs(t[k].rgb).max() > 0.01 for k in t if not (shading == "constant"
                                                                and k == "specular"))


def test_each_term_is_its_formula_on_a_lambert_sphere():
    """Orthographic view of a unit sphere, pixel centre p: n = (x, y, sqrt(1 - x² - y²))."""
    scene = _sphere_scene()
    t = phong.terms(scene, W, H, shading="phong")
    m = scene.objects[0].material
    centre = (H // 2, W // 2)  # n ~ (0, 0, 1) to within half a pixel
    np.testing.assert_allclose(t["emission"].rgb[centre], m.emission, atol=1e-6)
    np.testing.assert_allclose(t["global ambient"].rgb[centre], np.multiply(m.ambient, 0.2),
                               atol=1e-6)
    # a_cm·a_cli, the directional light's (the point light's ambient is GL's default 0)
    np.testing.assert_allclose(t["ambient"].rgb[centre], np.multiply(m.ambient, 0.1), atol=1e-6)
    # diffuse at the centre pixel: d_cm·(N·L) for both lights, N from the pixel's position
    y_px, x_px = centre
    x = (x_px + 0.5 - W / 2) / (H / 2) * 1.2
    y = (H / 2 - y_px - 0.5) / (H / 2) * 1.2
    n = np.array([x, y, np.sqrt(1 - x * x - y * y)])
    l1 = np.array([1, 1, 2]) / np.sqrt(6)
    to_light = np.array([-2, 1, 3]) - n  # the sphere's surface point is n (unit sphere)
    d = np.linalg.norm(to_light)
    expected = (np.multiply(m.diffuse, max(n @ l1, 0))
                + np.multiply(m.diffuse, (0.3, 0.2, 0.6)) * max(n @ (to_light / d), 0)
                / (1 + 0.1 * d))
    np.testing.assert_allclose(t["diffuse"].rgb[centre], expected, rtol=2e-3)
    # the background term is the background where nothing is drawn, 0 on the sphere
    np.testing.assert_allclose(t["background"].rgb[0, 0], (0.1, 0.2, 0.3), atol=1e-7)
    assert not t["background"].rgb[centre].any()


def test_per_light_terms_split_the_sums():
    t = phong.terms(_sphere_scene(), W, H, shading="gouraud", per_light=True)
    assert "diffuse (light 0)" in t and "specular (light 1)" in t and "diffuse" not in t
    _assert_sum(t)
    whole = phong.terms(_sphere_scene(), W, H, shading="gouraud")
    np.testing.assert_allclose(t["diffuse (light 0)"].rgb + t["diffuse (light 1)"].rgb,
                               whole["diffuse"].rgb, atol=1e-6)


@pytest.mark.filterwarnings("ignore::phong.errors.PhongWarning")
def test_terms_of_shadows_textures_and_an_environment_add_up():
    """Shadow maps (S_i dims a light's terms), a texture and a reflective material in an
    environment map (the "reflected" term), two-sided lighting: the sum is still the render."""
    for name, size in (("spot.toml", (80, 60)), ("mirror.toml", (80, 60)),
                       ("spot_cow.toml", (80, 60))):
        scene = phong.load_scene(EXAMPLES / name)
        t = phong.terms(scene, *size, samples=4)
        _assert_sum(t, rtol=5e-6)
        if name == "mirror.toml":
            assert "reflected" in t and np.abs(t["reflected"].rgb).max() > 0.05


@pytest.mark.filterwarnings("ignore::phong.errors.PhongWarning")
def test_traced_terms_add_up_with_reflected_and_transmitted_rays():
    scene = phong.load_scene(EXAMPLES / "whitted.toml")
    t = phong.terms(scene, 64, 48, samples=1, method="trace")
    assert "reflected" in t and "transmitted" in t
    assert np.abs(t["reflected"].rgb).max() > 0.05 and np.abs(t["transmitted"].rgb).max() > 0.05
    _assert_sum(t, rtol=5e-6)


def test_bad_terms_arguments_are_one_clear_error():
    with pytest.raises(InputError, match="per_light"):
        phong.terms(_sphere_scene(), W, H, per_light="yes")
    with pytest.raises(InputError, match="shading"):
        phong.terms(_sphere_scene(), W, H, shading="glossy")
    from phong.lighting.terms import Term, check_term

    with pytest.raises(InputError, match="unknown term"):
        Term("glow")
    with pytest.raises(InputError, match="unknown term 'glow'"):
        phong.terms(_sphere_scene(), W, H, only="diffuse,glow")
    with pytest.raises(InputError, match="none of the terms transmitted"):
        phong.terms(_sphere_scene(), W, H, only="transmitted")
    t = phong.terms(_sphere_scene(), W, H, only=("diffuse", "specular"))
    assert list(t) == ["diffuse", "specular"]
    with pytest.raises(InputError, match="has 2 light"):
        check_term(("diffuse", 5), 2)


def test_compare_lays_out_each_render_in_its_labelled_cell():
    scene = _sphere_scene()
    sheet = phong.compare(scene, shading="flat,phong", specular=("blinn", "phong"),
                          width=W, height=H)
    assert set(sheet.boxes) == {(0, 0), (0, 1), (1, 0), (1, 1)}
    for (i, j), (x, y, w, h) in sheet.boxes.items():
        img = phong.render(scene, W, H, shading=("flat", "phong")[j],
                           specular=("blinn", "phong")[i])
        np.testing.assert_array_equal(sheet.image[y:y + h, x:x + w], img.to_uint8())
    # labels are drawn: the margin left of the cells and above them is not blank
    x0, y0 = sheet.boxes[(0, 0)][:2]
    assert (sheet.image[y0:, :x0] < 128).any() and (sheet.image[:y0, x0:] < 128).any()


def test_compare_with_trace_adds_a_column_and_screen_interpolation_a_row():
    scene = _sphere_scene()
    sheet = phong.compare(scene, shading="gouraud", method="raster,trace",
                          interpolation="perspective,screen", width=W, height=H)
    assert set(sheet.boxes) == {(0, 0), (0, 1), (1, 0), (1, 1)}
    with pytest.raises(InputError, match="unknown shading 'glossy'"):
        phong.compare(scene, shading="flat,glossy")
    with pytest.raises(InputError, match="interpolation"):
        phong.compare(scene, interpolation="affine")


def test_show_lays_images_side_by_side_with_labels(tmp_path):
    a = np.zeros((10, 20, 3), np.float32)
    b = np.full((12, 8), 255, np.uint8)
    sheet = phong.show([a, b], labels=["a", "b"])
    assert sheet.width > 28 and sheet.height > 12
    assert sheet._repr_png_().startswith(b"\x89PNG")
    sheet.save(tmp_path / "s.png")
    assert (tmp_path / "s.png").stat().st_size > 0
    with pytest.raises(InputError, match="2 labels for 1 images"):
        phong.show([a], labels=["a", "b"])
    with pytest.raises(InputError, match="shape"):
        phong.show([np.zeros((3, 4, 5))])
    with pytest.raises(InputError, match=".png"):
        sheet.save(tmp_path / "s.jpg")


def test_profile_values_are_the_pixels_along_the_line(tmp_path):
    scene = _sphere_scene()
    p = phong.profile(scene, row=H // 2, width=W, height=H)
    assert list(p.values) == ["flat", "gouraud", "phong"]
    for name, v in p.values.items():
        img = phong.render(scene, W, H, shading=name)
        np.testing.assert_array_equal(v, np.clip(img.rgb[H // 2], 0, 1))
    line = phong.profile(scene, line=(0, 0, W - 1, H - 1), shading="phong", width=W, height=H)
    assert tuple(line.pixels[0]) == (0, 0) and tuple(line.pixels[-1]) == (W - 1, H - 1)
    assert len(line.pixels) == W  # one pixel per step along the longer axis
    p.save_csv(tmp_path / "p.csv")
    rows = list(csv.DictReader(io.StringIO((tmp_path / "p.csv").read_text())))
    assert len(rows) == W and float(rows[10]["phong_g"]) == pytest.approx(
        float(p.values["phong"][10, 1]), abs=1e-6)
    p.save(tmp_path / "p.png")
    assert (tmp_path / "p.png").read_bytes().startswith(b"\x89PNG")


def test_a_flat_profile_steps_and_a_gouraud_one_breaks_its_slope_at_the_edges():
    """Mach bands' cause: flat shading is constant per facet (steps), Gouraud shading linear
    per facet (slope breaks), Phong shading smooth (neither)."""
    scene = phong.load_scene(EXAMPLES / "cylinder.toml")
    p = phong.profile(scene, row=200)
    # the lit side, away from the silhouette and from the terminator (max(N·L, 0) bends
    # every model's curve there)
    inside = np.flatnonzero(p.intensity("phong") > 0.3)[8:]
    flat, gouraud, ph = (p.intensity(n)[inside] for n in ("flat", "gouraud", "phong"))
    steps = np.abs(np.diff(flat))
    assert (steps > 0.02).sum() >= 2 and np.median(steps) < 1e-6  # a few jumps, else level
    bends = np.abs(np.diff(gouraud, 2))
    assert (bends > 4 * np.median(bends) + 1e-4).sum() >= 3  # slope breaks at the edges
    assert np.median(bends) < 1e-5  # straight between them
    assert np.abs(np.diff(ph, 2)).max() < bends.max() / 3  # Phong shading: no break


def test_profile_bad_lines_are_one_clear_error():
    scene = _sphere_scene()
    with pytest.raises(InputError, match="outside the image"):
        phong.profile(scene, row=H, width=W, height=H)
    with pytest.raises(InputError, match="outside the image"):
        phong.profile(scene, line=(0, 0, W, 3), width=W, height=H)
    with pytest.raises(InputError, match="exactly one"):
        phong.profile(scene, row=1, column=2, width=W, height=H)
    with pytest.raises(InputError, match="four numbers"):
        phong.profile(scene, line=(1, 2, 3), width=W, height=H)


# -- the lecture's screen-space interpolation --------------------------------------------

TRI = np.array([[-1.0, -0.8, -2.0], [1.2, -0.6, 1.0], [0.1, 1.0, -0.5]], np.float32)
TRI_COLORS = np.array([[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0]],
                      np.float32)
TW, TH = 64, 64


def _triangle_scene(interpolation: str):
    """One triangle whose vertex colours are its emission (no lights, no ambient): the
    image is the interpolated colour. Its vertices lie at different depths."""
    mesh = phong.Mesh(TRI, np.array([[0, 1, 2]], np.int32), colors=TRI_COLORS)
    obj = phong.Object(mesh, phong.Material(ambient=(0, 0, 0), diffuse=(0, 0, 0),
                                            specular=(0, 0, 0)), color_material="emission")
    return phong.Scene(camera=phong.Camera(eye=(0, 0, 4), fov_y=50.0),
                       objects=[obj], light_model=phong.LightModel(ambient=(0, 0, 0)),
                       settings=phong.RenderSettings(interpolation=interpolation))


def _window_vertices(scene) -> np.ndarray:
    """(3, 2) the vertices' window x, y in pixels, top-left origin (y down)."""
    cam = scene.camera
    m = cam.clip_from_view(TW / TH) @ cam.view_from_world()
    c = np.c_[TRI.astype(np.float64), np.ones(3)] @ m.T
    ndc = c[:, :2] / c[:, 3:4]
    return np.c_[(ndc[:, 0] + 1) * TW / 2, (1 - ndc[:, 1]) * TH / 2]


def _scanline_formula(xy: np.ndarray, values: np.ndarray, xp: float, ys: float):
    """The lecture's I_p at (xp, ys): I_a, I_b on the two edges the scanline crosses
    (I_a = I_1 (y_s - y_2)/(y_1 - y_2) + I_2 (y_1 - y_s)/(y_1 - y_2)), then along the span."""
    ends = []
    for i, j in ((0, 1), (1, 2), (2, 0)):
        (x1, y1), (x2, y2) = xy[i], xy[j]
        if (y1 - ys) * (y2 - ys) <= 0 and y1 != y2:
            a = (ys - y2) / (y1 - y2)
            b = (y1 - ys) / (y1 - y2)
            ends.append((x1 * a + x2 * b, values[i] * a + values[j] * b))
    (xa, ia), (xb, ib) = sorted(ends[:2], key=lambda e: e[0])
    return ia * (xb - xp) / (xb - xa) + ib * (xp - xa) / (xb - xa)


@pytest.mark.parametrize("shading", ["gouraud", "phong"])
def test_screen_interpolation_is_the_lectures_scanline_formula(shading):
    screen = _triangle_scene("screen")
    img = phong.render(screen, TW, TH, shading=shading)
    persp = phong.render(_triangle_scene("perspective"), TW, TH, shading=shading)
    xy = _window_vertices(screen)
    checked, apart = 0, 0.0
    for row in range(4, TH - 4, 3):
        for col in range(4, TW - 4, 3):
            if not img.depth[row, col] < 1.0:
                continue
            expected = _scanline_formula(xy, TRI_COLORS[:, :3].astype(np.float64),
                                         col + 0.5, row + 0.5)
            if expected.min() < 0.02:  # near an edge: the pixel may be the other side of it
                continue
            np.testing.assert_allclose(img.rgb[row, col], expected, atol=2e-4)
            apart = max(apart, float(np.abs(persp.rgb[row, col] - expected).max()))
            checked += 1
    assert checked >= 40
    assert apart > 0.02  # perspective-correct interpolation is not the screen formula here


def test_on_an_edge_the_change_of_intensity_per_scanline_is_constant():
    """ΔI/Δy down a column of pixels (and ΔI/Δx along a row) is constant under screen
    interpolation (I is affine in window x, y), not under perspective-correct interpolation
    (along the row, whose depth changes)."""
    second = {}
    for interp in ("screen", "perspective"):
        img = phong.render(_triangle_scene(interp), TW, TH, shading="gouraud")
        covered = img.depth < 1.0
        rows = np.flatnonzero(covered[:, TW // 2])[2:-2]
        cols = np.flatnonzero(covered[TH // 2])[2:-2]
        down = img.rgb[rows, TW // 2, 2].astype(np.float64)  # the top vertex's colour
        across = img.rgb[TH // 2, cols, 1].astype(np.float64)  # the right vertex's
        assert np.ptp(down) > 0.3 and np.ptp(across) > 0.3
        second[interp] = (np.abs(np.diff(down, 2)).max(), np.abs(np.diff(across, 2)).max())
    assert max(second["screen"]) < 1e-5
    assert second["perspective"][1] > 1e-4


def test_interpolation_from_scene_files_and_bad_values(tmp_path):
    scene = phong.load_scene(EXAMPLES / "floor.toml")
    assert scene.settings.interpolation == "perspective"
    bad = tmp_path / "bad.toml"
    bad.write_text('[render]\ninterpolation = "affine"\n')
    with pytest.raises(InputError, match="interpolation") as e:
        phong.load_scene(bad)
    assert e.value.source == str(bad)
    with pytest.raises(InputError, match="interpolation"):
        phong.render(scene, 8, 8, interpolation="affine")
    a = phong.render(scene, 96, 64, interpolation="screen")
    b = phong.render(scene, 96, 64)
    assert np.abs(a.rgb - b.rgb).max() > 0.1  # the floor's texture bends


# -- the commands --------------------------------------------------------------------------

def test_compare_profile_and_terms_commands_write_their_pictures(tmp_path, capsys):
    sphere = str(EXAMPLES / "sphere.toml")
    assert main(["compare", sphere, "-o", str(tmp_path / "c.png"), "--width", "40",
                 "--height", "40", "--shading", "flat,gouraud", "-q"]) == 0
    assert main(["profile", str(EXAMPLES / "cylinder.toml"), "--row", "20", "--width", "48",
                 "--height", "40", "-o", str(tmp_path / "p.png"), "--csv",
                 str(tmp_path / "p.csv"), "-q"]) == 0
    assert main(["terms", sphere, "-o", str(tmp_path / "t.png"), "--width", "40", "--height",
                 "40", "--shading", "phong", "--per-light", "-q"]) == 0
    for name in ("c.png", "p.png", "t.png"):
        assert (tmp_path / name).read_bytes().startswith(b"\x89PNG")
    assert (tmp_path / "p.csv").read_text().startswith("i,x,y,flat_r")
    assert capsys.readouterr().out == ""


@pytest.mark.parametrize("argv,message", [
    (["profile", "{sphere}", "--row", "999", "-o", "{tmp}/p.png"], "outside the image"),
    (["profile", "{sphere}", "--row", "2"], "nothing to write"),
    (["compare", "{sphere}", "-o", "{tmp}/c.png", "--shading", "flat,glossy"],
     "unknown shading 'glossy'"),
    (["terms", "{sphere}", "-o", "{tmp}/t.jpg"], "written as .png"),
    (["terms", "{sphere}", "-o", "{tmp}/t.png", "--terms", "diffuse,glow"], "unknown term 'glow'"),
    (["render", "{sphere}", "-o", "{tmp}/r.png", "--overlay", "grid"], "unknown overlay 'grid'"),
    (["compare", "{sphere}", "-o", "{sphere}"], "written as .png"),
    (["profile", "{sphere}", "--line", "1,2,3", "--csv", "{tmp}/p.csv"], "four numbers"),
])
def test_bad_picture_arguments_are_one_line_and_exit_2(tmp_path, capsys, argv, message):
    sphere = str(EXAMPLES / "sphere.toml")
    args = [a.format(sphere=sphere, tmp=tmp_path) for a in argv]
    try:
        code = main(args)
    except SystemExit as e:  # argparse's own checks
        code = e.code
    assert code == 2
    err = capsys.readouterr().err.strip()
    assert message in err and "\n" not in err and "Traceback" not in err
    assert not list(tmp_path.iterdir())


# -- the probe ---------------------------------------------------------------------------

PROBED = [("teapot.toml", 1), ("spot_cow.toml", 4), ("mirror.toml", 4), ("three_lights.toml", 1),
          ("spot.toml", 4)]


@pytest.mark.filterwarnings("ignore::phong.errors.PhongWarning")
@pytest.mark.parametrize("name,samples", PROBED)
def test_the_probe_reports_the_rendered_pixel(name, samples):
    """Random pixels of several scenes under every shading model: the probe's value is the
    render's pixel, its terms add up to it, and its object is the pixel's object id."""
    scene = phong.load_scene(EXAMPLES / name)
    w, h = 96, 72
    rng = np.random.default_rng(len(name))
    for shading in ("constant", "flat", "gouraud", "phong"):
        img = phong.render(scene, w, h, shading=shading, samples=samples,
                           passes=("object_id",))
        covered = np.argwhere(img.object_id >= 0)
        picks = [covered[k] for k in rng.choice(len(covered), 2, replace=False)]
        picks.append(np.array([0, 0]))  # a corner, often the background
        for y, x in picks:
            p = phong.probe(scene, int(x), int(y), w, h, shading=shading, samples=samples)
            np.testing.assert_array_equal(np.float32(p.value), img.rgb[y, x])
            np.testing.assert_allclose(p.info["value"]["sum_of_terms"], p.value, atol=2e-6)
            oid = int(img.object_id[y, x])
            if oid < 0:
                assert p.info["object"] is None
            else:
                assert p.info["object"]["index"] == oid
                assert sum(p.info["geometry"]["barycentric"]) == pytest.approx(1.0, abs=1e-5)
                assert np.linalg.norm(p.info["geometry"]["normal"]) == pytest.approx(1.0)
            if shading == "gouraud" and oid >= 0 and samples == 1:
                np.testing.assert_allclose(p.info["interpolated_color"], p.value, atol=2e-3)


def test_the_probes_quantities_explain_its_colours():
    """Phong shading, one sample: each light's diffuse colour is att·spot·(N·L)·d_cm·d_cl
    from the probe's own quantities, its specular f·att·spot·(N·H)^n·s_cm·s_cl."""
    scene = _sphere_scene()
    m = scene.objects[0].material
    p = phong.probe(scene, W // 2 + 5, H // 2 - 4, W, H, shading="phong")
    for li, light in zip(p.info["lights"], scene.lights, strict=True):
        k = li["att"] * li["spot"]
        np.testing.assert_allclose(li["diffuse"], k * max(li["NdotL"], 0) * np.multiply(
            m.diffuse, light.diffuse), rtol=1e-4, atol=1e-6)
        np.testing.assert_allclose(li["specular"], k * li["specular_factor"] * np.multiply(
            m.specular, light.specular), rtol=1e-3, atol=1e-6)
        np.testing.assert_allclose(li["ambient"], k * np.multiply(m.ambient, light.ambient),
                                   rtol=1e-5, atol=1e-7)
    assert "background" in p.report() and "light 1" in p.report()


def test_probe_bad_pixels_and_the_command():
    scene = _sphere_scene()
    with pytest.raises(InputError, match="outside the 64x48 image"):
        phong.probe(scene, W, 0, W, H)
    with pytest.raises(InputError, match="whole number"):
        phong.probe(scene, 1.5, 0, W, H)
    from phong.raster.pipeline import render_term

    with pytest.raises(InputError, match="not supported yet"):
        render_term(scene, None, W, H, method="trace", window=(1, 1))


def test_probe_command_prints_text_or_json(capsys):
    sphere = str(EXAMPLES / "sphere.toml")
    assert main(["probe", sphere, "200", "200", "--shading", "phong", "--json"]) == 0
    import json

    out = json.loads(capsys.readouterr().out)
    assert out["object"]["index"] == 0 and len(out["lights"]) == 1
    assert main(["probe", sphere, "2", "2"]) == 0
    assert "shows the background" in capsys.readouterr().out
    assert main(["probe", sphere, "400", "2"]) == 2
    assert "outside the 400x400 image" in capsys.readouterr().err
    whitted = str(EXAMPLES / "whitted.toml")
    assert main(["probe", whitted, "42", "33", "--width", "80", "--height", "60",
                 "--samples", "1"]) == 0
    out = capsys.readouterr().out
    assert "camera" in out and "reflected" in out and ", trace," in out


# -- overlays ------------------------------------------------------------------------------

def _quad_scene(z_back=None):
    cam = phong.Camera(eye=(0, 0, 5), projection="ortho", height=4.0)
    quad = phong.Mesh(np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], np.float32),
                      np.array([[0, 1, 2], [0, 2, 3]], np.int32))
    objs = [phong.Object(quad, phong.Material(diffuse=(0.2, 0.2, 0.2)))]
    if z_back is not None:  # a second quad, behind the first and wider
        objs.append(phong.Object(quad, phong.Material(diffuse=(0.1, 0.1, 0.1)),
                                 transform=phong.transform_matrix(
                                     scale=1.5, rotate=(0, 0, 90), translate=(0, 0, z_back))))
    lights = [phong.Light(type="point", position=(0.5, 0.5, 3.0))]
    return phong.Scene(camera=cam, lights=lights, objects=objs)


def test_the_wireframe_draws_every_edge_and_nothing_else():
    scene = _quad_scene()
    img = phong.render(scene, 80, 80)
    out = phong.overlay(img, scene, "wireframe").rgb
    changed = np.abs(out - img.rgb).max(axis=2) > 1e-6
    # the quad spans pixels 20..60; its edges are the four sides and the diagonal
    yellow = np.array(phong.pictures.overlays.COLOURS["wireframe"], np.float32)
    for y, x in ((20, 40), (40, 20), (59, 40), (40, 59), (40, 40), (30, 50)):
        assert changed[y, x], (y, x)
    # antialiased: along row 40 the diagonal's coverage adds up to its length in the row
    cover = (out[40, :, 0] - img.rgb[40, :, 0]) / (yellow[0] - img.rgb[40, :, 0])
    assert 1.0 < cover[36:45].sum() < 2.0 and cover[36:45].max() < 1.0
    assert not changed[30, 45] and not changed[50, 35] and not changed[5, 5]


def test_depth_tested_overlays_hide_edges_behind_surfaces():
    scene = _quad_scene(z_back=-1.0)
    img = phong.render(scene, 80, 80)
    tested = np.abs(phong.overlay(img, scene, "wireframe").rgb - img.rgb).max(axis=2) > 1e-6
    on_top = np.abs(phong.overlay(img, scene, "wireframe", on_top=True).rgb
                    - img.rgb).max(axis=2) > 1e-6
    # the back quad (turned 90°) has its diagonal from top left to bottom right, behind the
    # front quad between pixels 20 and 60: hidden there unless on top
    assert on_top[30, 30] and not tested[30, 30]
    assert tested[30, 50]  # the front quad's own diagonal
    assert tested[15, 15] and tested[65, 65]  # the back diagonal where nothing covers it
    assert tested.sum() < on_top.sum()


def test_normals_and_lights_are_drawn_where_they_project():
    scene = _quad_scene()
    img = phong.render(scene, 80, 80)
    out = phong.overlay(img, scene, ("normals", "lights"), length=1.0)
    changed = np.abs(out.rgb - img.rgb).max(axis=2) > 1e-6
    # normals point at the orthographic eye: each projects to a dot at its vertex / centroid
    assert changed[20, 20] and changed[59, 59]
    # the point light at (0.5, 0.5, 3): pixel (50, 30), a cross drawn on top
    assert changed[30, 50]


def test_bad_overlay_arguments():
    scene = _quad_scene()
    img = phong.render(scene, 16, 16)
    with pytest.raises(InputError, match="unknown overlay 'grid'"):
        phong.overlay(img, scene, "wireframe,grid")
    with pytest.raises(InputError, match="length"):
        phong.overlay(img, scene, "normals", length=-1.0)
    with pytest.raises(InputError, match="phong.Image"):
        phong.overlay(img.rgb, scene)
    with pytest.raises(InputError, match="colors"):
        phong.overlay(img, scene, colors={"wireframe": (1, 2)})


def _tree_sum(node) -> np.ndarray:
    return np.asarray(node["adds"]) + sum((_tree_sum(c) for c in node["rays"]), np.zeros(3))


@pytest.mark.filterwarnings("ignore::phong.errors.PhongWarning")
@pytest.mark.parametrize("name", ["whitted.toml", "cornell_box.toml"])
def test_a_traced_pixels_probe_is_its_tree_of_rays(name):
    """method = "trace": the value is the traced render's pixel, the terms (local ones of
    the first hit, reflected, transmitted, background) add up to it, and so does the light
    every ray of each sample's tree adds (averaged over the samples)."""
    scene = phong.load_scene(EXAMPLES / name)
    w, h = 80, 60
    img = phong.render(scene, w, h, samples=4, method="trace")
    rng = np.random.default_rng(7)
    spawned = 0
    ids = phong.render(scene, w, h, passes=("object_id",)).object_id
    shiny = [i for i, o in enumerate(scene.objects)
             if any(o.material.reflective) or any(o.material.transmissive)]
    on_shiny = np.argwhere(np.isin(ids, shiny))
    picks = [tuple(on_shiny[k][::-1]) for k in rng.choice(len(on_shiny), 2, replace=False)]
    picks += [(int(rng.integers(w)), int(rng.integers(h))) for _ in range(2)]
    for x, y in picks:
        p = phong.probe(scene, int(x), int(y), w, h, samples=4, method="trace")
        np.testing.assert_array_equal(np.float32(p.value), img.rgb[y, x])
        np.testing.assert_allclose(p.info["value"]["sum_of_terms"], p.value, atol=2e-6)
        trees = p.info["rays"]
        assert len(trees) == 4 and [t["sample"] for t in trees] == [0, 1, 2, 3]
        np.testing.assert_allclose(np.mean([_tree_sum(t) for t in trees], axis=0), p.value,
                                   atol=2e-6)
        for t in trees:
            for child in t["rays"]:
                spawned += 1
                assert child["kind"] in ("reflected", "transmitted")
                assert all(c <= pw + 1e-6 for c, pw in zip(child["weight"], t["weight"],
                                                           strict=True))
    assert "rays       sample 0 of 4" in p.report()
    assert spawned > 0


# -- the review's cases -----------------------------------------------------------------

@pytest.mark.filterwarnings("ignore::phong.errors.PhongWarning")
@pytest.mark.parametrize("env", ["decal", "replace"])
@pytest.mark.parametrize("method", ["raster", "trace"])
def test_decal_and_replace_textures_are_their_own_term(env, method):
    """c·(1 - a) + t·a and t hold the texel outside every term's colours: the "texture"
    term, taken out of the others, so that they still add up (render and probe)."""
    from dataclasses import replace

    scene = phong.load_scene(EXAMPLES / "floor.toml")
    o = scene.objects[0]
    scene = replace(scene, objects=[replace(o, material=replace(o.material, texture_env=env))])
    t = phong.terms(scene, 64, 48, method=method)
    assert "texture" in t and np.abs(t["texture"].rgb).max() > 0.1
    _assert_sum(t)
    p = phong.probe(scene, 32, 40, 64, 48, method=method)
    np.testing.assert_allclose(p.info["value"]["sum_of_terms"], p.value, atol=2e-6)
    assert "texture" in p.info["terms"]


@pytest.mark.filterwarnings("ignore::phong.errors.PhongWarning")
def test_traced_glass_reflects_into_the_reflected_term():
    """A transmissive material reflects too (Fresnel's share, total internal reflection):
    "reflected" is a term of a traced glass scene even where nothing is `reflective`."""
    t = phong.terms(phong.load_scene(EXAMPLES / "glass_bunny.toml"), 48, 36, method="trace")
    assert "reflected" in t and np.abs(t["reflected"].rgb).max() > 0.01
    _assert_sum(t)


def test_overlays_keep_long_edges_and_edges_through_the_near_plane():
    big = 3000.0
    mesh = phong.Mesh(np.array([[-big, 0, -5], [big, 0, -5], [0, big, -5]], np.float32),
                      np.array([[0, 1, 2]], np.int32))
    scene = phong.Scene(camera=phong.Camera(eye=(0, 0, 0), target=(0, 0, -1), fov_y=60,
                                            far=1e5), objects=[phong.Object(mesh)])
    img = phong.render(scene, 64, 48)
    changed = np.abs(phong.overlay(img, scene, on_top=True).rgb - img.rgb).max(axis=2) > 1e-6
    assert changed[24].sum() == 64  # the edge y = 0 crosses the whole image
    # an edge from far in front to just behind the eye: drawn up to the near plane
    floor = phong.Mesh(np.array([[0, -1, -20], [0.01, -1, 0.5], [0.02, -1, -20]], np.float32),
                       np.array([[0, 1, 2]], np.int32))
    scene = phong.Scene(camera=phong.Camera(eye=(0, 0, 0), target=(0, 0, -1), fov_y=60),
                        objects=[phong.Object(floor)])
    img = phong.render(scene, 64, 48)
    changed = np.abs(phong.overlay(img, scene, on_top=True).rgb - img.rgb).max(axis=2) > 1e-6
    assert changed[24:].any(axis=1).sum() >= 20  # down to the image's bottom rows


def test_a_traced_probe_of_a_mirrored_two_sided_plane_names_the_side_it_lit():
    cam = phong.Camera(eye=(0, 0, 3), projection="ortho", height=2.0)
    front = phong.Material(name="front", diffuse=(0.5, 0.6, 0.7))
    back = phong.Material(name="back", diffuse=(0.9, 0.1, 0.1))
    obj = phong.Object(shapes.plane(2.0), front, back_material=back,
                       transform=phong.transform_matrix(rotate=(90, 0, 0), scale=(-1, 1, 1)))
    scene = phong.Scene(camera=cam, objects=[obj],
                        lights=[phong.Light(type="directional", direction=(0.3, 0.2, 1.0))],
                        light_model=phong.LightModel(two_side=True, ambient=(0, 0, 0)))
    for method in ("raster", "trace"):
        p = phong.probe(scene, 8, 8, 16, 16, method=method, shading="phong")
        li = p.info["lights"][0]
        mat = {"front": front, "back": back}[p.info["object"]["material"]]
        np.testing.assert_allclose(li["diffuse"], max(li["NdotL"], 0.0) * np.asarray(
            mat.diffuse), rtol=1e-4, atol=1e-6)


def test_the_probe_reports_the_shadow_factor():
    scene = phong.load_scene(EXAMPLES / "spot_cow.toml")
    img = phong.render(scene, 64, 48, shading="phong", passes=("object_id",))
    seen = set()
    for y, x in np.argwhere(img.object_id >= 0)[::37]:
        li = phong.probe(scene, int(x), int(y), 64, 48, shading="phong").info["lights"][0]
        if li["S"] is None:
            continue
        seen.add(round(li["S"], 3))
        assert 0.0 <= li["S"] <= 1.0 + 1e-6
    assert 0.0 in seen and 1.0 in seen  # some pixels in the cow's shadow, some lit


def test_the_probes_8_bit_value_is_the_pngs():
    e = 0.6098039150238037  # rounds differently in float64 than in float32
    obj = phong.Object(shapes.sphere(1.0, 16, 8), phong.Material(
        ambient=(0, 0, 0), diffuse=(0, 0, 0), specular=(0, 0, 0), emission=(e, e, e)))
    scene = phong.Scene(camera=phong.Camera(eye=(0, 0, 4)), objects=[obj],
                        light_model=phong.LightModel(ambient=(0, 0, 0)))
    img = phong.render(scene, 16, 16)
    p = phong.probe(scene, 8, 8, 16, 16)
    assert p.info["value"]["uint8"] == [int(v) for v in img.to_uint8()[8, 8]]


@pytest.mark.parametrize("call", [
    lambda s, i: phong.compare(s, width=8, height=8, title=5),
    lambda s, i: phong.show([i], title=5),
    lambda s, i: phong.show([i], labels=5),
    lambda s, i: phong.show([[[1, 2], [3]]]),
    lambda s, i: phong.overlay(i, s, colors=5),
    lambda s, i: phong.overlay(i, s, colors={"wireframe": "red"}),
    lambda s, i: phong.overlay(i, s, colors={"wireframe": (1e300, 0, 0)}),
    lambda s, i: phong.overlay(i, s, "normals", length=10**400),
    lambda s, i: phong.overlay(i, s, "normals", length=1e308),
    lambda s, i: phong.profile(s, line=(0, 0, 10**400, 1), width=8, height=8),
    lambda s, i: phong.terms(s, 8, 8).sheet(columns=0),
    lambda s, i: phong.probe(s, 1, 1, 8, 8, shading=["phong"]),
    lambda s, i: phong.probe(s, 1, 1, 8, 8, method="trace", shadows="no"),
    lambda s, i: phong.render(s, 8, 8, shading=["phong"]),
])
def test_bad_picture_arguments_raise_input_error(call):
    scene = _sphere_scene()
    img = phong.render(scene, 8, 8)
    with pytest.raises(InputError):
        call(scene, img)
    from phong.lighting.terms import Term

    with pytest.raises(InputError):
        Term("diffuse", -1)
    assert phong.overlay(img, scene, "normals", length=np.float32(0.1)).rgb.shape == (8, 8, 3)
