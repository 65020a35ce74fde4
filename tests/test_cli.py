"""The `phong` command: outputs, help, `info`, and bad input as one line on stderr, exit 2.

The CLI runs in-process (`phong.apps.cli.main`) for speed; one subprocess run proves the
entry point and the exit status end to end. Renders are tiny (32 x 24).
"""

from __future__ import annotations

import errno
import os
import struct
import subprocess
import sys
import zlib
from pathlib import Path

import numpy as np
import pytest

import phong
import phong.image
from phong.apps.cli import main

ROOT = Path(__file__).parent.parent

SCENE = """
[render]
width = 32
height = 24
shading = "phong"

[camera]
eye = [0.0, 0.0, 4.0]
fov_y = 40.0

[[lights]]
type = "directional"
direction = [1.0, 1.0, 1.0]

[materials.plastic]
diffuse = [0.2, 0.4, 0.9]
specular = [0.5, 0.5, 0.5]
shininess = 20.0

[[objects]]
mesh = "sphere"
segments = [16, 8]
material = "plastic"
"""


def write(folder: Path, text: str = SCENE, name: str = "scene.toml") -> Path:
    path = folder / name
    path.write_text(text)
    return path


def run(capsys, *args) -> tuple[int, str, str]:
    rc = main([str(a) for a in args])
    out, err = capsys.readouterr()
    return rc, out, err


def assert_one_error(err: str, *fragments: str) -> str:
    assert "Traceback" not in err
    lines = err.splitlines()
    assert len(lines) == 1 and err.endswith("\n"), err
    line = lines[0]
    assert line.startswith("phong: error: "), line
    for fragment in fragments:
        assert fragment in line, f"{fragment!r} not in {line!r}"
    return line


def png_chunks(data: bytes) -> list[tuple[bytes, bytes]]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    chunks, i = [], 8
    while i < len(data):
        (n,) = struct.unpack(">I", data[i:i + 4])
        tag, body = data[i + 4:i + 8], data[i + 8:i + 8 + n]
        (crc,) = struct.unpack(">I", data[i + 8 + n:i + 12 + n])
        assert crc == zlib.crc32(tag + body) & 0xFFFFFFFF
        chunks.append((tag, body))
        i += 12 + n
    return chunks


def read_png16(path: Path) -> np.ndarray:
    """(H, W, 3) uint16 of a filter-0, non-interlaced 16-bit RGB PNG."""
    chunks = png_chunks(path.read_bytes())
    tag, ihdr = chunks[0]
    assert tag == b"IHDR"
    w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", ihdr)
    assert (depth, colour, interlace) == (16, 2, 0)
    raw = zlib.decompress(b"".join(body for tag, body in chunks if tag == b"IDAT"))
    rows = np.frombuffer(raw, dtype=np.uint8).reshape(h, 1 + w * 6)
    assert (rows[:, 0] == 0).all()
    return rows[:, 1:].copy().view(">u2").reshape(h, w, 3).astype(np.uint16)


def listing(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


# --------------------------------------------------------------------------- outputs


def test_png_8_bit(tmp_path, capsys):
    scene, out = write(tmp_path), tmp_path / "out.png"
    rc, stdout, err = run(capsys, "render", scene, "-o", out)
    assert rc == 0 and err == ""
    assert stdout.startswith(f"{out}: 32x24, 224 triangles")
    from PIL import Image

    with Image.open(out) as im:
        assert im.mode == "RGB" and im.size == (32, 24) and im.format == "PNG"
        a = np.asarray(im)
    assert a[12, 16].sum() > 0 and (a[0, 0] == 0).all()  # lit sphere, black background
    assert listing(tmp_path) == ["out.png", "scene.toml"]  # no temporary left behind
    assert os.stat(out).st_mode & 0o777 == 0o666 & ~umask()  # not mkstemp's private 0600


def test_png_16_bit_matches_8_bit(tmp_path, capsys):
    scene = write(tmp_path)
    assert run(capsys, "render", scene, "-o", tmp_path / "a.png", "-q")[0] == 0
    assert run(capsys, "render", scene, "-o", tmp_path / "b.png", "-q", "--bits", "16")[0] == 0
    from PIL import Image

    with Image.open(tmp_path / "b.png") as im:
        assert im.size == (32, 24)
    c16 = read_png16(tmp_path / "b.png")
    c8 = np.asarray(Image.open(tmp_path / "a.png")).astype(np.int64)
    assert c16.shape == (24, 32, 3) and c16.max() > 255  # uses the 16 bits
    assert np.abs(np.round(c16 / 257.0) - c8).max() <= 1


def test_npy_holds_linear_rgb_and_depth(tmp_path, capsys):
    scene, out = write(tmp_path), tmp_path / "out.npy"
    assert run(capsys, "render", scene, "-o", out, "-q")[0] == 0
    a = np.load(out)
    assert a.shape == (24, 32, 4) and a.dtype == np.float32
    rgb, depth = a[..., :3], a[..., 3]
    assert np.isfinite(a).all()
    assert depth[0, 0] == 1.0 and 0.0 < depth[12, 16] < 1.0
    assert rgb[12, 16].sum() > 0 and (rgb[0, 0] == 0).all()
    from PIL import Image

    assert run(capsys, "render", scene, "-o", tmp_path / "out.png", "-q")[0] == 0
    c8 = np.asarray(Image.open(tmp_path / "out.png")).astype(np.int64)
    assert (np.floor(np.clip(rgb, 0, 1) * 255 + 0.5) == c8).all()


def test_srgb_brightens_mid_tones(tmp_path, capsys):
    from PIL import Image

    scene = write(tmp_path)
    assert run(capsys, "render", scene, "-o", tmp_path / "lin.png", "-q")[0] == 0
    assert run(capsys, "render", scene, "-o", tmp_path / "srgb.png", "-q", "--srgb")[0] == 0
    lin = np.asarray(Image.open(tmp_path / "lin.png")).astype(np.int64)
    srgb = np.asarray(Image.open(tmp_path / "srgb.png")).astype(np.int64)
    mid = (lin > 10) & (lin < 245)
    assert mid.sum() > 20
    assert (srgb[mid] > lin[mid]).all()
    assert (srgb[lin == 0] == 0).all()


def test_options_override_the_scene(tmp_path, capsys):
    scene = write(tmp_path)
    rc, stdout, _ = run(capsys, "render", scene, "-o", tmp_path / "o.png", "--width", 20,
                        "--height", 10, "--samples", 4, "--shading", "flat", "--specular",
                        "phong", "--cull")
    assert rc == 0 and "20x10" in stdout
    from PIL import Image

    assert Image.open(tmp_path / "o.png").size == (20, 10)


def test_replacing_an_existing_output_keeps_its_permissions(tmp_path, capsys):
    scene, out = write(tmp_path), tmp_path / "out.png"
    out.write_bytes(b"old")
    os.chmod(out, 0o640)
    assert run(capsys, "render", scene, "-o", out, "-q")[0] == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert os.stat(out).st_mode & 0o777 == 0o640
    assert listing(tmp_path) == ["out.png", "scene.toml"]


# --------------------------------------------------------------------------- bad input

TRI = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
OBJ = '[[objects]]\nmesh = "sphere"\nsegments = [8, 4]\n'
BAD_SCENES = [
    ("[render]\nwidht = 32\n", ["scene.toml", "key render.widht", "unknown key"]),
    ("[[lights]]\ntype = \"spot\"\nspot_cutoff = 95.0\n",
     ["scene.toml", "key lights[0].spot_cutoff", "[0, 90] or 180"]),
    ("[[lights]]\ntype = \"point\"\nattenuation = [0, 0, 0]\n",
     ["key lights[0].attenuation"]),
    ("[camera]\nnear = 5.0\nfar = 1.0\n", ["key camera.near", "near < far"]),
    ("[camera]\nfov_y = 180.0\n", ["key camera.fov_y"]),
    ("[camera]\neye = [nan, 0, 4]\n", ["key camera.eye", "finite"]),
    ("[render]\nwidth = 32.5\n", ["key render.width", "whole number"]),
    ("[render]\nsamples = 8\n", ["key render.samples", "1, 4, 16"]),
    ("[render]\nshading = \"toon\"\n", ["key render.shading"]),
    ("[materials.m]\nshininess = -3.0\n" + OBJ + "material = \"m\"\n",
     ["key materials.m.shininess"]),
    (OBJ + "material = \"nope\"\n", ["key objects[0].material", "unknown material"]),
    (OBJ + "material = { diffuse = [1, 0, 0], shine = 3 }\n",
     ["key objects[0].material.shine"]),
    (OBJ + "scale = 0.0\n", ["key objects[0].scale"]),
    ('[[objects]]\nmesh = "missing.obj"\n', ["key objects[0].mesh", "not found"]),
    ('[[objects]]\nmesh = "bad.obj"\n', ["bad.obj", "line 2"]),
    ('[[objects]]\nmesh = "holes.obj"\n', ["holes.obj", "line 4"]),
    ('[[objects]]\nmesh = "nan.obj"\n', ["nan.obj", "line 3", "finite"]),
    ('[materials.m]\ntexture = "missing.png"\n', ["key materials.m.texture", "not found"]),
    ('[materials.m]\ntexture = "junk.png"\n', ["key materials.m.texture", "cannot read"]),
    ("[render]\nwidth = = 3\n", ["scene.toml", "line 2", "invalid TOML"]),
    ('[[objects]]\nmesh = "sphere"\nsegments = [1000000, 1000000]\n',
     ["scene.toml", "objects[0].segments", "GiB"]),
]


def bad_files(folder: Path) -> None:
    (folder / "bad.obj").write_text("v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n")
    (folder / "holes.obj").write_text(TRI + "f 1 2 9\n")
    (folder / "nan.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n")
    (folder / "junk.png").write_bytes(b"not an image")


@pytest.mark.parametrize("command", ["render", "info"])
@pytest.mark.parametrize("text, fragments", BAD_SCENES,
                         ids=[str(i) for i in range(len(BAD_SCENES))])
def test_bad_scene_is_one_line_exit_2_and_output_untouched(tmp_path, capsys, command, text,
                                                           fragments):
    bad_files(tmp_path)
    scene, out = write(tmp_path, text), tmp_path / "out.png"
    out.write_bytes(b"known bytes")
    before = listing(tmp_path)
    args = ["render", scene, "-o", out] if command == "render" else ["info", scene]
    rc, stdout, err = run(capsys, *args)
    assert rc == 2 and stdout == ""
    assert_one_error(err, *fragments)
    assert out.read_bytes() == b"known bytes"
    assert listing(tmp_path) == before


def test_bad_json_scene(tmp_path, capsys):
    scene = write(tmp_path, '{\n  "render": {"width": 32}\n  "camera": {}\n}\n', "scene.json")
    rc, _, err = run(capsys, "render", scene, "-o", tmp_path / "o.png")
    assert rc == 2
    assert_one_error(err, "scene.json", "line 3", "invalid JSON")
    scene = write(tmp_path, '{"lights": [{"type": "spot", "spot_exponent": 200}]}',
                  "scene.json")
    rc, _, err = run(capsys, "info", scene)
    assert rc == 2
    assert_one_error(err, "scene.json", "key lights[0].spot_exponent")


def test_json_scene_renders_like_toml(tmp_path, capsys):
    import json
    import tomllib

    write(tmp_path, json.dumps(tomllib.loads(SCENE)), "scene.json")
    write(tmp_path)
    assert run(capsys, "render", tmp_path / "scene.json", "-o", tmp_path / "j.npy", "-q")[0] == 0
    assert run(capsys, "render", tmp_path / "scene.toml", "-o", tmp_path / "t.npy", "-q")[0] == 0
    assert (np.load(tmp_path / "j.npy") == np.load(tmp_path / "t.npy")).all()


BAD_ARGS = [
    (["-o", "{d}/out.jpg"], ["out.jpg", "unknown output format", ".png, .npy"]),
    (["-o", "{d}/out"], ["out", "unknown output format"]),
    (["-o", "{d}/nodir/out.png"], ["nodir", "does not exist"]),
    (["-o", "{d}/folder.png"], ["folder.png", "folder"]),
    (["-o", "{d}/out.npy", "--srgb"], ["out.npy", "--srgb"]),
    (["-o", "{d}/out.npy", "--bits", "16"], ["out.npy", "--bits 16"]),
    (["-o", "{d}/out.png", "--width", "0"], ["argument --width", ">= 1"]),
    (["-o", "{d}/out.png", "--height", "-3"], ["argument --height", ">= 1"]),
    (["-o", "{d}/out.png", "--width", "200000"], ["scene.toml", "200000"]),
]


@pytest.mark.parametrize("args, fragments", BAD_ARGS, ids=[str(i) for i in range(len(BAD_ARGS))])
def test_bad_arguments(tmp_path, capsys, args, fragments):
    scene = write(tmp_path)
    (tmp_path / "folder.png").mkdir()
    before = listing(tmp_path)
    rc, stdout, err = run(capsys, "render", scene, *[a.format(d=tmp_path) for a in args])
    assert rc == 2 and stdout == ""
    assert_one_error(err, *fragments)
    assert listing(tmp_path) == before


def test_output_equal_to_scene_file(tmp_path, capsys, monkeypatch):
    scene = write(tmp_path, SCENE, "scene.png")  # a TOML scene with a PNG's name
    rc, _, err = run(capsys, "render", scene, "-o", scene)
    assert rc == 2
    assert_one_error(err, "scene.png", "overwrite the scene file")
    assert scene.read_text() == SCENE
    monkeypatch.chdir(tmp_path)  # the same file by another spelling
    rc, _, err = run(capsys, "render", scene, "-o", "./scene.png")
    assert rc == 2 and scene.read_text() == SCENE


def test_missing_scene_file(tmp_path, capsys):
    rc, _, err = run(capsys, "render", tmp_path / "nope.toml", "-o", tmp_path / "o.png")
    assert rc == 2
    assert_one_error(err, "nope.toml", "not found")
    rc, _, err = run(capsys, "info", tmp_path / "nope.toml")
    assert rc == 2
    assert_one_error(err, "nope.toml", "not found")


def test_too_many_samples_is_refused(tmp_path, capsys):
    scene = write(tmp_path, SCENE.replace("width = 32\nheight = 24",
                                          "width = 30000\nheight = 30000\nsamples = 16"))
    out = tmp_path / "out.png"
    out.write_bytes(b"known bytes")
    rc, _, err = run(capsys, "render", scene, "-o", out)
    assert rc == 2
    assert_one_error(err, "scene.toml", "30000x30000", "16 samples")
    assert out.read_bytes() == b"known bytes" and listing(tmp_path) == ["out.png", "scene.toml"]
    assert run(capsys, "info", scene)[0] == 0  # a valid scene: info describes it


def test_not_enough_memory_is_refused_up_front_with_the_figure(tmp_path, capsys, monkeypatch):
    import phong.raster.request

    monkeypatch.setattr(phong.raster.request, "available_bytes", lambda: 2**30)
    scene, out = write(tmp_path), tmp_path / "out.png"
    out.write_bytes(b"known bytes")
    rc, _, err = run(capsys, "render", scene, "-o", out, "--width", 30000, "--height", 30000)
    assert rc == 2
    assert_one_error(err, "scene.toml", "GiB", "30000x30000")
    assert out.read_bytes() == b"known bytes" and listing(tmp_path) == ["out.png", "scene.toml"]


def test_huge_width_is_refused_with_the_limit(tmp_path, capsys):
    rc, _, err = run(capsys, "render", write(tmp_path), "-o", tmp_path / "o.png",
                     "--width", 200000)
    assert rc == 2
    assert_one_error(err, "200000", "32768")


def test_failed_write_leaves_the_old_file_and_no_temporary(tmp_path, capsys, monkeypatch):
    scene, out = write(tmp_path), tmp_path / "out.png"
    out.write_bytes(b"known bytes")

    def disk_full(rgb16, f, rows=256):
        f.write(b"\x89PNG partial")
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(phong.image, "_save_png16", disk_full)
    rc, _, err = run(capsys, "render", scene, "-o", out, "--bits", 16)
    assert rc == 2
    assert_one_error(err, "out.png", os.strerror(errno.ENOSPC))
    assert out.read_bytes() == b"known bytes"
    assert listing(tmp_path) == ["out.png", "scene.toml"]


def test_interrupted_write_leaves_no_temporary(tmp_path, capsys, monkeypatch):
    scene, out = write(tmp_path), tmp_path / "out.npy"

    def interrupted(self, f, rows=256):
        f.write(b"\x93NUMPY")
        raise KeyboardInterrupt

    monkeypatch.setattr(phong.image.Image, "_write_npy", interrupted)
    rc, _, err = run(capsys, "render", scene, "-o", out)
    assert rc == 130 and "interrupted" in err
    assert listing(tmp_path) == ["scene.toml"]


def test_control_characters_stay_on_one_line(tmp_path, capsys):
    scene = write(tmp_path, '{"materials": {"a\\nb": {"x\\u0000": 1}}}', "scene.json")
    rc, _, err = run(capsys, "info", scene)
    assert rc == 2
    assert_one_error(err, "scene.json", "materials.a\\nb")
    (tmp_path / "bin.obj").write_bytes(b"\x00\x01\x1b[31mv 1 2 3\n")
    write(tmp_path, '[[objects]]\nmesh = "bin.obj"\n')
    rc, _, err = run(capsys, "info", tmp_path / "scene.toml")
    assert rc == 2
    line = assert_one_error(err, "bin.obj", "line 1")
    assert "\x1b" not in line and "\x00" not in line


# --------------------------------------------------------------------------- help, info


def test_help(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--help"])
    assert info.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith("usage: phong")
    for word in ("render", "info", "Examples:"):
        assert word in out
    for line in out.splitlines():  # the examples name files that exist
        if line.strip().startswith("phong ") and line.split()[1] != "warmup":
            scene = line.split()[2]
            assert (ROOT / scene).is_file(), line


def test_render_help(capsys):
    with pytest.raises(SystemExit) as info:
        main(["render", "--help"])
    assert info.value.code == 0
    out = capsys.readouterr().out
    for word in ("SCENE", "-o OUT", "--width", "--height", "--shading", "--specular",
                 "--samples", "--srgb", "--bits", "--cull", ".npy", "gouraud"):
        assert word in out, word


@pytest.mark.parametrize("argv", [[], ["render"], ["render", "scene.toml"], ["info"],
                                  ["render", "s.toml", "-o", "o.png", "--samples", "2"],
                                  ["render", "s.toml", "-o", "o.png", "--width", "wide"],
                                  ["paint", "s.toml"]])
def test_usage_errors_are_one_line_exit_2(capsys, argv):
    with pytest.raises(SystemExit) as info:
        main(argv)
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert err.startswith("phong") and "error: " in err and "--help'" in err


def test_scene_files_are_read_by_their_extension(tmp_path, capsys):
    for name in ("scene.yaml", "scene", "scene.txt"):
        scene = write(tmp_path, SCENE, name)
        for command in (["info", scene], ["render", scene, "-o", tmp_path / "o.png"]):
            rc, _, err = run(capsys, *command)
            assert rc == 2
            assert_one_error(err, name, "unknown scene format", ".toml or .json")
    assert not (tmp_path / "o.png").exists()


def test_paths_the_system_refuses_are_one_line(tmp_path, capsys):
    scene = write(tmp_path)
    long = tmp_path / ("a" * 300 + ".png")
    (tmp_path / "loop1.png").symlink_to(tmp_path / "loop2.png")
    (tmp_path / "loop2.png").symlink_to(tmp_path / "loop1.png")
    (tmp_path / "loop.toml").symlink_to(tmp_path / "loop.toml")
    for args, fragment in [(["render", scene, "-o", long], "File name too long"),
                           (["render", scene, "-o", tmp_path / "loop1.png"], "loop of links"),
                           (["render", tmp_path / "loop.toml", "-o", tmp_path / "o.png"],
                            "symbolic links"),
                           (["info", tmp_path / ("b" * 300 + ".toml")], "File name too long")]:
        rc, _, err = run(capsys, *args)
        assert rc == 2
        assert_one_error(err, fragment)
    assert (tmp_path / "loop1.png").is_symlink()  # left as it was


def test_an_output_link_is_written_through(tmp_path, capsys):
    scene, real = write(tmp_path), tmp_path / "real.png"
    real.write_bytes(b"old")
    (tmp_path / "link.png").symlink_to(real)
    assert run(capsys, "render", scene, "-o", tmp_path / "link.png", "-q")[0] == 0
    assert (tmp_path / "link.png").is_symlink() and real.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize("name,text", [
    ("scene.json", '{"render": {"width": ' + "1" * 5000 + "}}"),
    ("scene.toml", "[render]\nwidth = " + "1" * 5000 + "\n"),
])
def test_numbers_of_thousands_of_digits_are_one_line(tmp_path, capsys, name, text):
    rc, _, err = run(capsys, "info", write(tmp_path, text, name))
    assert rc == 2
    assert_one_error(err, name, "4300 digits")


def test_info(tmp_path, capsys):
    scene = write(tmp_path, SCENE + """
[[lights]]
type = "spot"
position = [0.0, 3.0, 0.0]
spot_direction = [0.0, -1.0, 0.0]
spot_cutoff = 30.0

[[objects]]
mesh = "cube"
translate = [3.0, 0.0, 0.0]
material = { diffuse = [1.0, 0.0, 0.0] }
""")
    rc, out, err = run(capsys, "info", scene)
    assert rc == 0 and err == ""
    lines = {line.split()[0]: line for line in out.splitlines() if not line.startswith(" ")}
    assert lines["triangles"].split()[1] == str(2 * 16 * 7 + 12)
    assert lines["lights"].split()[1] == "2"
    assert lines["materials"].split()[1] == "2"
    assert lines["objects"].split()[1] == "2"
    assert lines["bounds"] == "bounds     [-1, -1, -1] .. [4, 1, 1]"
    assert "32x24" in lines["render"]
    assert "  [1] spot, position [0, 3, 0]" in out and "cutoff 30" in out
    assert "  plastic: diffuse [0.2, 0.4, 0.9]" in out
    assert "  objects[1].material: diffuse [1, 0, 0]" in out


def test_info_of_an_empty_scene(tmp_path, capsys):
    rc, out, _ = run(capsys, "info", write(tmp_path, ""))
    assert rc == 0
    assert "triangles  0" in out and "bounds     none" in out and "[inf" not in out


# --------------------------------------------------------------------------- end to end


def test_entry_point_subprocess(tmp_path):
    """`python -m phong render` on a bad scene: one line on stderr, exit status 2."""
    scene = write(tmp_path, SCENE.replace("shininess = 20.0", "shininess = -20.0"))
    out = tmp_path / "out.png"
    out.write_bytes(b"known bytes")
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        [str(ROOT / "src"), *filter(None, [env.get("PYTHONPATH")])])
    proc = subprocess.run([sys.executable, "-m", "phong", "render", str(scene), "-o", str(out)],
                          capture_output=True, text=True, env=env, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert proc.stdout == ""
    assert_one_error(proc.stderr, "scene.toml", "key materials.plastic.shininess", ">= 0")
    assert out.read_bytes() == b"known bytes"


def test_features_not_drawn_yet_are_announced(tmp_path, capsys):
    scene = tmp_path / "s.toml"
    scene.write_text('[[lights]]\n[materials.m]\nreflective = [0.5, 0.5, 0.5]\n'
                     '[[objects]]\nmesh = "sphere"\nmaterial = "m"\n')
    rc, _, err = run(capsys, "render", scene, "-o", tmp_path / "o.png", "--width", 16,
                     "--height", 16)
    assert rc == 0
    assert err.count("\n") == 1 and err.startswith("phong: warning:") and "reflect" in err


def test_version(capsys):
    with pytest.raises(SystemExit) as exc:
        phong.apps.cli.main(["--version"])
    assert exc.value.code == 0 and capsys.readouterr().out.startswith("phong ")
