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


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    scene = phong.load_scene(ROOT / "examples" / "sphere.toml")
    models = list(phong.SHADING_MODELS)
    imgs = [phong.render(scene, 256, 256, shading=m, samples=4).to_uint8() for m in models]
    save(side_by_side(imgs, models), "sphere_shading.png")
    for name in ("teapot", "three_lights", "spot", "bunny"):
        try:
            s = phong.load_scene(ROOT / "examples" / f"{name}.toml")
        except phong.InputError as e:  # the bunny needs ../shared/models
            print(f"skipped {name}: {e}")
            continue
        save(Image.fromarray(phong.render(s).to_uint8()), f"{name}.png")


if __name__ == "__main__":
    main()
