"""The `phong` command: render scene files, describe them.

    phong render SCENE -o OUT [--width W --height H --shading S --specular F --samples N --srgb]
    phong info SCENE

Bad input prints one line on stderr (file, line or key, what was expected) and exits 2.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from phong.errors import PhongError

EXIT_BAD_INPUT = 2


def _parser() -> argparse.ArgumentParser:
    from phong.shading import SHADING_MODELS

    p = argparse.ArgumentParser(
        prog="phong",
        description="Render scenes with the classic local illumination model "
                    "(Phong / OpenGL fixed-function), headless, on the CPU.",
        epilog="Examples:\n  phong render examples/teapot.toml -o teapot.png\n"
               "  phong render examples/spheres.toml -o s.png --shading phong --samples 4\n"
               "  phong info examples/bunny.toml",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = p.add_subparsers(dest="command", metavar="COMMAND", required=True)
    r = sub.add_parser("render", help="render a scene file to an image",
                       description="Render SCENE (TOML or JSON) to OUT: .png (8- or 16-bit) "
                                   "or .npy (float32 H x W x 4: linear rgb + depth). "
                                   "Options override the scene's [render] table.")
    r.add_argument("scene", metavar="SCENE", help="scene file (.toml or .json)")
    r.add_argument("-o", "--output", required=True, metavar="OUT", help="output .png or .npy")
    r.add_argument("--width", type=int, metavar="W", help="image width in pixels")
    r.add_argument("--height", type=int, metavar="H", help="image height in pixels")
    r.add_argument("--shading", choices=list(SHADING_MODELS),
                   help="; ".join(f"{k}: {v.description}" for k, v in SHADING_MODELS.items()))
    r.add_argument("--specular", choices=["blinn", "phong"],
                   help="blinn: (N·H)^n as OpenGL; phong: (R·V)^n as the lecture")
    r.add_argument("--samples", type=int, choices=[1, 4, 16], help="supersamples per pixel")
    r.add_argument("--srgb", action="store_true", help="sRGB-encode the output (GL applies none)")
    r.add_argument("--bits", type=int, choices=[8, 16], default=8, help="PNG bit depth")
    r.add_argument("--cull", action="store_true", default=None, help="cull back faces")
    r.add_argument("-q", "--quiet", action="store_true", help="no progress display")
    i = sub.add_parser("info", help="describe a scene: triangles, lights, materials, bounds")
    i.add_argument("scene", metavar="SCENE")
    return p


class _Progress:
    """A one-line progress display on stderr, shown once a render has taken over a second."""

    def __init__(self, enabled: bool):
        self.enabled = enabled and sys.stderr.isatty()
        self.t0 = time.perf_counter()
        self.shown = False

    def __call__(self, done: int, total: int) -> None:
        if not self.enabled or time.perf_counter() - self.t0 < 1.0:
            return
        self.shown = True
        bar = "#" * int(30 * done / total)
        sys.stderr.write(f"\rrendering [{bar:<30}] {100 * done // total:3d}%")
        sys.stderr.flush()

    def close(self) -> None:
        if self.shown:
            sys.stderr.write("\n")


def _render(args) -> int:
    import phong

    out = Path(args.output)
    if out.suffix.lower() not in (".png", ".npy"):
        raise phong.InputError(f"unknown output format {out.suffix or '(none)'!r}; expected "
                               ".png or .npy", source=str(out))
    if out.resolve() == Path(args.scene).resolve():
        raise phong.InputError("the output would overwrite the scene file", source=str(out))
    t0 = time.perf_counter()
    scene = phong.load_scene(args.scene)
    progress = _Progress(not args.quiet)
    try:
        img = phong.render(scene, width=args.width, height=args.height, shading=args.shading,
                           specular=args.specular, samples=args.samples, cull=args.cull,
                           progress=progress)
    finally:
        progress.close()
    img.save(out, bits=args.bits, srgb=args.srgb)
    if not args.quiet:
        print(f"{out}: {img.width}x{img.height}, {scene.triangle_count()} triangles, "
              f"{time.perf_counter() - t0:.2f} s")
    return 0


def _info(args) -> int:
    import phong

    scene = phong.load_scene(args.scene)
    lo, hi = scene.bounds()
    st = scene.settings
    print(f"scene      {args.scene}")
    print(f"render     {st.width}x{st.height}, shading {st.shading}, specular {st.specular}, "
          f"samples {st.samples}")
    print(f"objects    {len(scene.objects)}")
    print(f"triangles  {scene.triangle_count()}")
    print(f"vertices   {sum(o.mesh.positions.shape[0] for o in scene.objects)}")
    print(f"bounds     [{lo[0]:.4g}, {lo[1]:.4g}, {lo[2]:.4g}] .. "
          f"[{hi[0]:.4g}, {hi[1]:.4g}, {hi[2]:.4g}]")
    print(f"lights     {len(scene.lights)}")
    for i, li in enumerate(scene.lights):
        where = (f"direction {li.direction}" if li.type == "directional"
                 else f"position {li.position}")
        extra = (f", cutoff {li.spot_cutoff}, exponent {li.spot_exponent}"
                 if li.type == "spot" else "")
        print(f"  [{i}] {li.type}, {where}, attenuation {li.attenuation}{extra}")
    mats = {id(m): m for o in scene.objects for m in (o.material, o.back_material) if m}
    print(f"materials  {len(mats)}")
    for m in mats.values():
        print(f"  {m.name}: diffuse {m.diffuse}, specular {m.specular}, shininess {m.shininess}")
    return 0


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        return _render(args) if args.command == "render" else _info(args)
    except PhongError as e:
        print(f"phong: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("phong: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
