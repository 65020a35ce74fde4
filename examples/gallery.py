"""Render the README's pictures into docs/images/ (run from the repository root).

    python examples/gallery.py

The sphere is rendered under each shading model and laid side by side, labelled.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

import phong
from phong.image import write_atomic

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "docs" / "images"


def save(img: Image.Image, name: str) -> None:
    buf = io.BytesIO()
    img.save(buf, format="PNG")
    write_atomic(OUT / name, buf.getvalue())
    print(OUT / name)


def side_by_side(images: list[np.ndarray], labels: list[str]) -> Image.Image:
    h, w = images[0].shape[:2]
    strip = Image.new("RGB", (w * len(images), h + 24), (255, 255, 255))
    draw = ImageDraw.Draw(strip)
    for i, (a, label) in enumerate(zip(images, labels, strict=True)):
        strip.paste(Image.fromarray(a), (i * w, 24))
        draw.text((i * w + 8, 6), label, fill=(0, 0, 0))
    return strip


def passes_strip(scene: phong.Scene, size: int = 256) -> Image.Image:
    """The colour and each render pass of `scene`, shown as pictures: linear depth as grey
    (near light), world normals as (n + 1) / 2, albedo, object ids in a palette, the mask."""
    img = phong.render(scene, size, size, samples=4,
                       passes=("linear_depth", "normals", "albedo", "object_id", "mask"))
    drawn = img.object_id >= 0
    z = img.linear_depth
    lo, hi = (z[drawn].min(), z[drawn].max()) if drawn.any() else (0.0, 1.0)
    depth = np.where(drawn, 1.0 - (z - lo) / max(hi - lo, 1e-9), 0.0)
    palette = np.array([[0.9, 0.6, 0.2], [0.3, 0.6, 0.9], [0.5, 0.8, 0.4], [0.8, 0.4, 0.7]])
    ids = np.where(drawn[..., None], palette[img.object_id % len(palette)], 0.0)
    pictures = [img.to_uint8(), depth[..., None].repeat(3, -1),
                np.where(drawn[..., None], (img.normals + 1.0) / 2.0, 0.0), img.albedo, ids,
                img.mask[..., None].repeat(3, -1)]
    as8 = [p if p.dtype == np.uint8 else np.floor(np.clip(p, 0, 1) * 255 + 0.5).astype(np.uint8)
           for p in pictures]
    return side_by_side(as8, ["rgb", "linear_depth", "normals", "albedo", "object_id", "mask"])


def pictures() -> None:
    """The lecture's pictures (`phong.pictures`), as `phong compare | profile | terms` make
    them."""
    ex = ROOT / "examples"
    teapot = phong.load_scene(ex / "teapot.toml")
    phong.compare(teapot, width=240, height=180, samples=4).save(OUT / "compare_teapot.png")
    cylinder = phong.load_scene(ex / "cylinder.toml")
    phong.profile(cylinder, row=200, shading=("flat", "gouraud")).save(
        OUT / "profile_cylinder.png")
    phong.terms(teapot, 240, 180, shading="phong", samples=4).sheet().save(
        OUT / "terms_teapot.png")
    floor = phong.load_scene(ex / "floor.toml")
    phong.compare(floor, shading=("gouraud", "phong"), interpolation=("perspective", "screen"),
                  width=300, height=200, samples=4).save(OUT / "floor_interpolation.png")
    sphere = phong.load_scene(ex / "sphere.toml")
    flat = phong.render(sphere, 320, 320, shading="gouraud", samples=4)
    phong.show([phong.overlay(flat, sphere, "wireframe"),
                phong.overlay(flat, sphere, ("normals", "lights"), length=0.25)],
               labels=["--overlay wireframe", "--overlay normals,lights"]).save(
        OUT / "overlay_sphere.png")
    for name in ("compare_teapot", "profile_cylinder", "terms_teapot", "floor_interpolation",
                 "overlay_sphere"):
        print(OUT / f"{name}.png")


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    scene = phong.load_scene(ROOT / "examples" / "sphere.toml")
    models = list(phong.SHADING_MODELS)
    imgs = [phong.render(scene, 256, 256, shading=m, samples=4).to_uint8() for m in models]
    save(side_by_side(imgs, models), "sphere_shading.png")
    teapot = phong.load_scene(ROOT / "examples" / "teapot.toml")
    save(passes_strip(teapot), "passes.png")
    pictures()
    for name in ("teapot", "three_lights", "spot", "bunny", "spot_cow", "mirror"):
        s = phong.load_scene(ROOT / "examples" / f"{name}.toml")
        save(Image.fromarray(phong.render(s).to_uint8()), f"{name}.png")


if __name__ == "__main__":
    main()
