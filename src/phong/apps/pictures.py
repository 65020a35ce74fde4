"""The `phong` commands that make the lecture's pictures (`phong.pictures`).

    phong compare SCENE -o sheet.png [--shading LIST --specular LIST --method LIST
                                      --interpolation LIST]
    phong profile SCENE (--row Y | --column X | --line X0,Y0,X1,Y1) -o profile.png
                        [--csv profile.csv --shading LIST]
    phong terms SCENE -o terms.png [--shading S --method M --per-light --terms LIST]
    phong probe SCENE X Y [--shading S --json]

Options shared with `phong render`: --width, --height, --samples, --specular, --srgb, -q.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

from phong.errors import InputError, PhongError


def _common(p: argparse.ArgumentParser, outputs: str = "-o") -> None:
    p.add_argument("scene", metavar="SCENE", help="scene file (.toml or .json)")
    p.add_argument("--width", type=int, metavar="W", help="width of each image in pixels")
    p.add_argument("--height", type=int, metavar="H", help="height of each image in pixels")
    p.add_argument("--samples", type=int, choices=[1, 4, 16], help="supersamples per pixel")
    p.add_argument("--srgb", action="store_true",
                   help="sRGB-encode the pictures and decode 8-bit textures from sRGB")
    p.add_argument("-q", "--quiet", action="store_true", help="print nothing on success")


def add_commands(sub) -> None:
    """The compare, profile and terms subcommands of `phong`."""
    from phong.shading.models import SHADING_MODELS

    names = ", ".join(SHADING_MODELS)
    c = sub.add_parser("compare", help="a labelled sheet of the scene under several shading "
                                       "models, specular forms, interpolations, methods",
                       description="Render SCENE once per combination and lay the images "
                                   "out in a labelled grid: columns the shading models (then "
                                   "trace), rows the specular forms x interpolations.")
    _common(c)
    c.add_argument("-o", "--output", required=True, metavar="OUT", help="the sheet, .png")
    c.add_argument("--shading", metavar="LIST", help=f"comma-separated, of {names} "
                                                     "(default: all four)")
    c.add_argument("--specular", metavar="LIST", help="comma-separated, of blinn, phong "
                                                      "(default: the scene's)")
    c.add_argument("--method", metavar="LIST", help="comma-separated, of raster, trace "
                                                    "(default: raster)")
    c.add_argument("--interpolation", metavar="LIST",
                   help="comma-separated, of perspective, screen (default: the scene's)")
    c.add_argument("--title", help="a title over the sheet")

    p = sub.add_parser("profile", help="the intensity along a row, column or line, for "
                                       "several shading models (Mach bands)",
                       description="Render SCENE under each shading model and plot the "
                                   "pixels' intensity along one line, under the image with "
                                   "the line marked (matplotlib: pip install 'phong[plots]'); "
                                   "--csv writes the numbers.")
    _common(p)
    where = p.add_mutually_exclusive_group(required=True)
    where.add_argument("--row", type=int, metavar="Y", help="pixel row, 0 at the top")
    where.add_argument("--column", type=int, metavar="X", help="pixel column, 0 at the left")
    where.add_argument("--line", metavar="X0,Y0,X1,Y1", type=_line,
                       help="a line between two pixels (top-left origin)")
    p.add_argument("-o", "--output", metavar="OUT", help="the picture, .png")
    p.add_argument("--csv", metavar="CSV", help="the numbers: one row per pixel")
    p.add_argument("--shading", metavar="LIST",
                   help=f"comma-separated, of {names}, trace (default: flat,gouraud,phong)")
    p.add_argument("--specular", choices=["blinn", "phong"], help="the specular form")
    p.add_argument("--interpolation", choices=["perspective", "screen"],
                   help="perspective (GL's) or screen (the lecture's)")

    q = sub.add_parser("probe", help="one pixel: its surface, each light's quantities and "
                                     "terms, the value written",
                       description="Probe pixel X Y (0, 0 at the top left) of SCENE: the "
                                   "object and triangle there, the barycentric weights, the "
                                   "interpolated point and normal, per light L, V, H, R, d, "
                                   "att, spot, N·L and its ambient, diffuse and specular "
                                   "colours, then emission, global ambient and the sum.")
    q.add_argument("scene", metavar="SCENE", help="scene file (.toml or .json)")
    q.add_argument("x", metavar="X", type=int, help="pixel column, 0 at the left")
    q.add_argument("y", metavar="Y", type=int, help="pixel row, 0 at the top")
    q.add_argument("--width", type=int, metavar="W", help="image width in pixels")
    q.add_argument("--height", type=int, metavar="H", help="image height in pixels")
    q.add_argument("--samples", type=int, choices=[1, 4, 16], help="supersamples per pixel")
    q.add_argument("--shading", choices=list(SHADING_MODELS), help="the shading model")
    q.add_argument("--specular", choices=["blinn", "phong"], help="the specular form")
    q.add_argument("--interpolation", choices=["perspective", "screen"],
                   help="perspective (GL's) or screen (the lecture's)")
    q.add_argument("--srgb", action="store_true", help="the 8-bit value sRGB-encoded")
    q.add_argument("--method", choices=["raster", "trace"],
                   help="raster, or trace: the pixel's tree of rays (default: the scene's)")
    q.add_argument("--json", action="store_true", help="print JSON instead of text")

    t = sub.add_parser("terms", help="the terms of the illumination equation as images, "
                                     "beside their sum and the render",
                       description="Render each term of the equation alone (emission, "
                                   "global ambient, the lights' ambient, diffuse, specular, "
                                   "reflected, transmitted, background) and lay them out "
                                   "beside their sum and the render (unclamped, they add up "
                                   "to it).")
    _common(t)
    t.add_argument("-o", "--output", required=True, metavar="OUT", help="the sheet, .png")
    t.add_argument("--shading", choices=list(SHADING_MODELS), help="the shading model")
    t.add_argument("--specular", choices=["blinn", "phong"], help="the specular form")
    t.add_argument("--method", choices=["raster", "trace"], help="raster or trace")
    t.add_argument("--interpolation", choices=["perspective", "screen"],
                   help="perspective (GL's) or screen (the lecture's)")
    t.add_argument("--per-light", action="store_true",
                   help="each light's ambient, diffuse and specular apart")
    t.add_argument("--terms", metavar="LIST",
                   help="comma-separated, of emission, global_ambient, ambient, diffuse, "
                        "specular, reflected, transmitted, background (default: all the frame "
                        "has)")


def _line(text: str) -> tuple[float, ...]:
    parts = [s.strip() for s in text.split(",")]
    try:
        values = tuple(float(s) for s in parts)
    except ValueError:
        values = ()
    if len(values) != 4:
        raise argparse.ArgumentTypeError(f"{text!r}: expected four numbers X0,Y0,X1,Y1")
    return values


def _png_output(args, path: str | None, what: str) -> Path | None:
    """`path` checked before any work: a .png (or .csv) that can be written, not the scene."""
    if path is None:
        return None
    from phong.image import check_output_path
    from phong.io.atomic import target
    from phong.scene._checks import file_path

    out = file_path("path", path)
    want = ".csv" if what == "csv" else ".png"
    if out.suffix.lower() != want:
        raise InputError(f"the {what} is written as {want}; got "
                         f"{out.suffix or '(no extension)'!r}", source=str(out))
    if os.path.realpath(out) == os.path.realpath(args.scene):
        raise InputError("the output would overwrite the scene file; expected another "
                         "output path", source=str(out))
    if want == ".png":
        check_output_path(out)
    elif not os.access(target(out).parent, os.W_OK | os.X_OK):
        raise InputError(f"folder {str(target(out).parent)!r} is not writable; expected a "
                         "folder you can write to", source=str(out))
    return out


def _sizes(args) -> None:
    for name in ("width", "height"):
        v = getattr(args, name)
        if v is not None and v < 1:
            raise InputError(f"{v} is out of range; expected a whole number of pixels >= 1",
                             source=f"argument --{name}")


def _named(scene_path: str, call):
    """`call()`, its errors naming the scene file where they name no other source."""
    try:
        return call()
    except InputError as e:
        if e.source:
            raise
        raise InputError(e.message, source=scene_path, where=e.where) from None
    except PhongError as e:
        raise type(e)(f"{scene_path}: {e}") from None


def run(args) -> int:
    """Run a compare, profile or terms command (bad input raises PhongError)."""
    import phong

    t0 = time.perf_counter()
    _sizes(args)
    if args.command == "probe":
        scene = phong.load_scene(args.scene)
        result = _named(args.scene, lambda: phong.probe(
            scene, args.x, args.y, width=args.width, height=args.height, shading=args.shading,
            specular=args.specular, samples=args.samples, interpolation=args.interpolation,
            srgb=bool(args.srgb or scene.settings.srgb), method=args.method))
        print(result.to_json() if args.json else result.report())
        return 0
    if args.command == "profile":
        out = _png_output(args, args.output, "picture")
        csv = _png_output(args, args.csv, "csv")
        if out is None and csv is None:
            raise InputError("nothing to write; expected -o OUT.png, --csv OUT.csv or both",
                             source="argument -o")
        if out is not None:
            from phong.pictures.profile import require_matplotlib

            require_matplotlib()
    else:
        out = _png_output(args, args.output, "sheet")
    scene = phong.load_scene(args.scene)
    import phong._jit

    phong._jit.ANNOUNCE = not args.quiet
    srgb = bool(args.srgb or scene.settings.srgb)
    size = dict(width=args.width, height=args.height, samples=args.samples, srgb=srgb)
    if args.command == "compare":
        sheet = _named(args.scene, lambda: phong.compare(
            scene, shading=args.shading, specular=args.specular, method=args.method,
            interpolation=args.interpolation, title=args.title, **size))
        sheet.save(out)
        written = [out]
    elif args.command == "terms":
        parts = _named(args.scene, lambda: phong.terms(
            scene, shading=args.shading, specular=args.specular, method=args.method,
            interpolation=args.interpolation, per_light=args.per_light, only=args.terms,
            **size))
        parts.sheet(srgb=srgb).save(out)
        written = [out]
    else:
        prof = _named(args.scene, lambda: phong.profile(
            scene, row=args.row, column=args.column, line=args.line, shading=args.shading,
            specular=args.specular, interpolation=args.interpolation, **size))
        written = []
        if out is not None:  # the picture first: it is the step that may lack matplotlib
            prof.save(out)
            written.append(out)
        if csv is not None:
            prof.save_csv(csv)
            written.append(csv)
    if not args.quiet:
        print(f"{', '.join(map(str, written))}: {time.perf_counter() - t0:.2f} s")
    return 0
