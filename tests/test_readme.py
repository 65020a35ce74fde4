"""The README's "From Python" section runs as written: its code blocks, in order, as one
script (in a scratch folder beside a link to examples/), on a fork-based pool too."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _section(title: str, text: str) -> str:
    start = text.index(f"## {title}")
    end = text.find("\n## ", start + 1)
    return text[start:end if end >= 0 else None]


def test_from_python_runs_as_written(tmp_path):
    blocks = re.findall(r"```python\n(.*?)```",
                        _section("From Python", (ROOT / "README.md").read_text()), re.S)
    assert len(blocks) >= 4
    script = "\n".join(blocks)
    for needed in ("load_mesh", "from_intrinsics", "passes=", "Pool(", "from_trimesh",
                   "framing", 'space="view"'):
        assert needed in script, needed
    # every picture shows something: the scene in view, each pool view drawn
    checks = ("\nassert (img.object_id >= 0).mean() > 0.05, 'the calibrated camera sees nothing'"
              "\nassert all((im > 0).any() for im in images), 'a pool view drew nothing'"
              "\nprint('ran', len(images))\n")
    (tmp_path / "readme.py").write_text(script + checks)
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    # a PhongWarning (nothing in view, something not drawn) fails the README
    run = subprocess.run([sys.executable, "-W", "error::phong.errors.PhongWarning", "readme.py"],
                         cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr[-3000:]
    assert "ran 16" in run.stdout
    for name in ("out.png", "sphere.png", "closer.png", "ids.png", "framed.png"):
        assert (tmp_path / name).stat().st_size > 0, name


def test_pictures_section_runs_as_written(tmp_path):
    blocks = re.findall(r"```python\n(.*?)```",
                        _section("Pictures that teach", (ROOT / "README.md").read_text()), re.S)
    assert len(blocks) == 1
    (tmp_path / "pictures.py").write_text(blocks[0])
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    run = subprocess.run([sys.executable, "-W", "error::phong.errors.PhongWarning",
                          "pictures.py"], cwd=tmp_path, capture_output=True, text=True,
                         timeout=600)
    assert run.returncode == 0, run.stderr[-3000:]
    for name in ("profile.csv", "ds.png"):
        assert (tmp_path / name).stat().st_size > 0, name
    for image in ("compare_teapot", "profile_cylinder", "terms_teapot", "floor_interpolation",
                  "overlay_sphere"):
        assert (ROOT / "docs" / "images" / f"{image}.png").is_file(), image
