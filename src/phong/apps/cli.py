"""The `phong` command: render scene files, describe them.

    phong render SCENE -o OUT [--width W --height H --shading S --specular F --samples N
                               --srgb --bits 8|16 --cull --overlay NAMES -q]
    phong info SCENE
    phong compare | profile | terms | probe SCENE ...   (the lecture's pictures: pictures.py)
    phong run PROGRAM -o OUT [--frames N ...]          (a PyOpenGL + GLUT program: runner.py)

Bad input prints one line on stderr (file, line or key, what was expected) and exits 2;
the output file is written only when the render succeeded (atomically).
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
import threading
import time
import warnings
from pathlib import Path

from phong.errors import InputError, PhongError

EXIT_BAD_INPUT = 2
# what `timeout`, Docker, systemd and a closed terminal send: handled as SIGINT is, so the
# output is left as it was and no temporary file stays behind
STOP_SIGNALS = tuple(getattr(signal, n) for n in ("SIGTERM", "SIGHUP") if hasattr(signal, n))


class _Stopped(BaseException):
    """Raised by the handler of a STOP_SIGNALS signal, unwinding as KeyboardInterrupt does."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


def _stop(signum, frame) -> None:
    raise _Stopped(signum)


class _Parser(argparse.ArgumentParser):
    """argparse with its usage errors in one line, as every other error (exit 2)."""

    def error(self, message: str):
        print(f"{self.prog}: error: {_one_line(message)} (see '{self.prog} --help')",
              file=sys.stderr)
        sys.exit(EXIT_BAD_INPUT)


def _parser() -> argparse.ArgumentParser:
    from phong.shading.models import SHADING_MODELS

    p = _Parser(
        prog="phong",
        description="Render scenes with the classic local illumination model "
                    "(Phong / OpenGL fixed-function), headless, on the CPU.",
        epilog="Examples:\n  phong render examples/teapot.toml -o teapot.png\n"
               "  phong render examples/sphere.toml -o s.png --shading phong --samples 4\n"
               "  phong info examples/bunny.toml\n"
               "  phong compare examples/sphere.toml -o sheet.png\n"
               "  phong profile examples/cylinder.toml --row 200 -o profile.png\n"
               "  phong terms examples/teapot.toml -o terms.png\n"
               "  phong probe examples/teapot.toml 400 300 --shading gouraud\n"
               "  phong run examples/glut/teapots.py -o teapots.png\n"
               "  phong warmup all",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    from phong import __version__

    p.add_argument("--version", action="version", version=f"phong {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", required=True)
    r = sub.add_parser("render", help="render a scene file to an image",
                       description="Render SCENE (TOML or JSON) to OUT: .png (8- or 16-bit) "
                                   "or .npy (float32 H x W x 4: linear rgb + depth). "
                                   "Options override the scene's [render] table.")
    r.add_argument("scene", metavar="SCENE", help="scene file (.toml or .json)")
    r.add_argument("-o", "--output", required=True, metavar="OUT",
                   help="output file, .png or .npy (its folder must exist)")
    r.add_argument("--width", type=int, metavar="W", help="image width in pixels")
    r.add_argument("--height", type=int, metavar="H", help="image height in pixels")
    r.add_argument("--shading", choices=list(SHADING_MODELS),
                   help="; ".join(f"{k}: {v.description}" for k, v in SHADING_MODELS.items()))
    r.add_argument("--specular", choices=["blinn", "phong"],
                   help="blinn: (N·H)^n as OpenGL; phong: (R·V)^n as the lecture")
    r.add_argument("--samples", type=int, choices=[1, 4, 16], help="supersamples per pixel")
    r.add_argument("--method", choices=["raster", "trace"],
                   help="raster: the rasterizer (the default); trace: Whitted ray tracing "
                        "(shadow rays, reflection, refraction; the scene's [trace] table)")
    r.add_argument("--interpolation", choices=["perspective", "screen"],
                   help="perspective: GL's perspective-correct interpolation (the default); "
                        "screen: linear in window x, y, the lecture's scanline formulas")
    r.add_argument("--srgb", action="store_true",
                   help="sRGB-encode a PNG, and decode 8-bit textures from sRGB (GL applies "
                        "neither; [render] srgb = true in the scene does the same)")
    r.add_argument("--bits", type=int, choices=[8, 16], default=8,
                   help="PNG bit depth (default: 8)")
    r.add_argument("--cull", action="store_true", default=None, help="cull back faces")
    r.add_argument("--passes", metavar="NAMES", type=_pass_names, default=(),
                   help="comma-separated passes to write beside OUT as OUT_STEM.NAME.npy "
                        "(ids and mask: .png, 16-bit grey, id + 1): depth, linear_depth, "
                        "normals, albedo, object_id, material_id, mask, or all")
    r.add_argument("--overlay", metavar="NAMES", type=_overlay_names, default=(),
                   help="comma-separated overlays drawn over the image: wireframe, normals "
                        "(vertex and face normals), lights; depth-tested")
    r.add_argument("--overlay-on-top", action="store_true",
                   help="draw the overlays over everything (no depth test)")
    r.add_argument("--normal-length", type=float, metavar="L",
                   help="the normals' length in scene units (default: 4%% of the scene's size)")
    r.add_argument("-q", "--quiet", action="store_true", help="no progress display")
    i = sub.add_parser("info", help="describe a scene: triangles, lights, materials, bounds",
                       description="Describe SCENE: its render settings, camera, objects, "
                                   "triangles, bounds, lights and materials.")
    i.add_argument("scene", metavar="SCENE", help="scene file (.toml or .json)")
    from phong.precompile import DEFAULT_PARTS, PARTS

    w = sub.add_parser("warmup", help="compile the kernels now, so that first renders are fast",
                       description="Compile the renderer's kernels into numba's cache (once "
                                   "per installation; a container image or CI job runs it "
                                   "after pip install): PART is " + ", ".join(PARTS)
                                   + " or all (default: " + " ".join(DEFAULT_PARTS) + ").")
    # checked by warmup, not by argparse's choices, which refuse an empty list of PARTs
    w.add_argument("parts", nargs="*", metavar="PART", help="what to compile")
    from phong.apps.pictures import add_commands
    from phong.apps.runner import add_command

    add_commands(sub)
    add_command(sub)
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


def _pass_names(text: str) -> tuple[str, ...]:
    from phong.raster.passes import check_passes

    names = [n.strip() for n in text.split(",") if n.strip()]
    try:
        return check_passes(names)
    except InputError as e:
        raise argparse.ArgumentTypeError(e.message) from None


def _overlay_names(text: str) -> tuple[str, ...]:
    from phong.pictures.overlays import check_overlays

    try:
        return check_overlays(text)
    except InputError as e:
        raise argparse.ArgumentTypeError(e.message) from None


def pass_path(out: Path, name: str) -> Path:
    """Where `phong render -o OUT --passes` writes pass `name`: OUT_STEM.NAME.npy, or .png
    for the ids and the mask."""
    from phong.raster.passes import ID_PASSES

    ext = ".png" if name in (*ID_PASSES, "mask") else ".npy"
    return out.with_name(f"{out.stem}.{name}{ext}")


def _check_arguments(args) -> Path:
    """Refuse bad options and an unwritable output before any work is done."""
    from phong.image import check_output_path

    out = Path(args.output)
    if os.path.realpath(out) == os.path.realpath(args.scene):  # never raises, loops included
        raise InputError("the output would overwrite the scene file; expected another "
                         "output path", source=str(out))
    check_output_path(out)
    for name in args.passes:
        if os.path.realpath(pass_path(out, name)) == os.path.realpath(args.scene):
            raise InputError(f"the {name} pass would overwrite the scene file; expected "
                             "another output path", source=str(pass_path(out, name)))
    for name in ("width", "height"):
        v = getattr(args, name)
        if v is not None and v < 1:
            raise InputError(f"{v} is out of range; expected a whole number of pixels >= 1",
                             source=f"argument --{name}")
    n = args.normal_length
    if n is not None and not (n > 0 and n < float("inf")):
        raise InputError(f"{n} is out of range; expected a positive length in scene units",
                         source="argument --normal-length")
    if out.suffix.lower() == ".npy":
        if args.srgb:
            raise InputError("--srgb applies to PNG output; a .npy file holds linear values, "
                             "expected no --srgb or a .png output", source=str(out))
        if args.bits != 8:
            raise InputError(f"--bits {args.bits} applies to PNG output; a .npy file holds "
                             "float32, expected no --bits or a .png output", source=str(out))
    return out


def _check_memory(args, scene, out: Path) -> None:
    """Refuse a render whose image, with its encoded copy, would not fit in memory."""
    from phong.errors import ResourceError
    from phong.raster.request import available_bytes, estimate_bytes

    st = scene.settings
    width = st.width if args.width is None else args.width
    height = st.height if args.height is None else args.height
    encoded = 0 if out.suffix.lower() == ".npy" else 6 * args.bits // 8  # uint + encoder copy
    need = (estimate_bytes(scene.triangle_count(),
                           sum(o.mesh.positions.shape[0] for o in scene.objects), width, height)
            + width * height * encoded)
    have = available_bytes()
    if need > have:
        raise ResourceError(f"{args.scene}: a {width}x{height} render saved as {out.suffix} "
                            f"needs about {need / 2**30:.1f} GiB; {have / 2**30:.1f} GiB free; "
                            "expected a smaller size")


def _render(args) -> int:
    import phong

    out = _check_arguments(args)
    t0 = time.perf_counter()
    scene = phong.load_scene(args.scene)
    _check_memory(args, scene, out)
    import phong._jit

    phong._jit.ANNOUNCE = not args.quiet  # render() says so on the first compile
    progress = _Progress(not args.quiet)
    try:
        srgb = bool(args.srgb or (scene.settings.srgb and out.suffix.lower() != ".npy"))
        img = phong.render(scene, width=args.width, height=args.height, shading=args.shading,
                           specular=args.specular, samples=args.samples, cull=args.cull,
                           progress=progress, passes=args.passes, srgb=srgb,
                           method=args.method, interpolation=args.interpolation)
    except InputError as e:
        if e.source:
            raise
        raise InputError(e.message, source=args.scene, where=e.where) from None
    except PhongError as e:  # a ResourceError: name the scene it was asked for
        raise type(e)(f"{args.scene}: {e}") from None
    except MemoryError:
        raise phong.ResourceError(f"{args.scene}: not enough memory for this render; expected "
                                  "a smaller size or fewer samples") from None
    finally:
        progress.close()
    if args.overlay:
        from phong.pictures.overlays import overlay

        img = overlay(img, scene, args.overlay, on_top=args.overlay_on_top,
                      length=args.normal_length)
    img.save(out, bits=args.bits, srgb=srgb)
    for name in args.passes:
        img.save_pass(name, pass_path(out, name))
    if not args.quiet:
        print(f"{out}: {img.width}x{img.height}, {scene.triangle_count()} triangles, "
              f"{time.perf_counter() - t0:.2f} s")
    return 0


def _vec(v) -> str:
    return "[" + ", ".join(f"{x:.4g}" for x in v) + "]"


def _info(args) -> int:
    import phong

    scene = phong.load_scene(args.scene)
    st, cam = scene.settings, scene.camera
    print(f"scene      {args.scene}")
    print(f"render     {st.width}x{st.height}, shading {st.shading}, specular {st.specular}, "
          f"samples {st.samples}")
    lens = (f"fov_y {cam.fov_y:.4g}" if cam.projection == "perspective"
            else f"ortho, height {cam.height:.4g}")
    if cam.aspect is not None:
        lens += f", aspect {cam.aspect:.6g}"
    if any(cam.center):
        lens += f", center {_vec(cam.center)}"
    print(f"camera     eye {_vec(cam.eye)}, target {_vec(cam.target)}, {lens}, "
          f"near {cam.near:.4g}, far {cam.far:.4g}")
    print(f"objects    {len(scene.objects)}")
    print(f"triangles  {scene.triangle_count()}")
    print(f"vertices   {sum(o.mesh.positions.shape[0] for o in scene.objects)}")
    if scene.triangle_count():
        lo, hi = scene.bounds()
        print(f"bounds     {_vec(lo)} .. {_vec(hi)}")
    else:
        print("bounds     none (no geometry)")
    print(f"lights     {len(scene.lights)}")
    for i, li in enumerate(scene.lights):
        where = (f"direction {_vec(li.direction)}" if li.type == "directional"
                 else f"position {_vec(li.position)}")
        extra = (f", cutoff {li.spot_cutoff:.4g}, exponent {li.spot_exponent:.4g}"
                 if li.type == "spot" else "")
        att = f", attenuation {_vec(li.attenuation)}" if li.type != "directional" else ""
        space = ", in view space" if li.space == "view" else ""
        print(f"  [{i}] {li.type}, {where}{space}, diffuse {_vec(li.diffuse)}{att}{extra}")
    mats = scene.materials()
    print(f"materials  {len(mats)}")
    for m in mats:
        print(f"  {m.name}: diffuse {_vec(m.diffuse)}, specular {_vec(m.specular)}, "
              f"shininess {m.shininess:.4g}")
    return 0


def _warmup(args) -> int:
    from phong.precompile import DEFAULT_PARTS, part_names, warmup

    parts = part_names(args.parts or DEFAULT_PARTS)

    def report(part: str, seconds: float) -> None:
        print(f"phong: {part}: {seconds:.1f} s", file=sys.stderr, flush=True)

    print("phong: compiling the kernels into the cache (a minute or a few, once)",
          file=sys.stderr, flush=True)
    warmup(parts, report)
    return 0


def _one_line(text: str) -> str:
    """`text` with line breaks and other control characters escaped: one line on stderr."""
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    print(f"phong: warning: {_one_line(str(message))}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    program_args: list[str] = []
    if argv[:1] == ["run"] and "--" in argv:  # `phong run PROG -o OUT -- ARGS`: the program's
        cut = argv.index("--")
        argv, program_args = argv[:cut], argv[cut + 1:]
    args = _parser().parse_args(argv)
    if args.command == "run":
        args.args = program_args
    warnings.showwarning = _show_warning
    previous = ({s: signal.signal(s, _stop) for s in STOP_SIGNALS}
                if threading.current_thread() is threading.main_thread() else {})
    try:
        return _run(args)
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


def _run(args) -> int:
    try:
        if args.command in ("compare", "profile", "terms", "probe"):
            from phong.apps import pictures

            return pictures.run(args)
        if args.command == "run":
            from phong.apps import runner

            return runner.run(args)
        if args.command == "warmup":
            return _warmup(args)
        return _render(args) if args.command == "render" else _info(args)
    except PhongError as e:
        print(f"phong: error: {_one_line(str(e))}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except MemoryError:
        what = getattr(args, "scene", None) or getattr(args, "program", "")
        print(f"phong: error: {what}: out of memory; expected a smaller scene or image",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("phong: interrupted", file=sys.stderr)
        return 130
    except _Stopped as e:
        print(f"phong: stopped by {signal.Signals(e.signum).name}", file=sys.stderr)
        return 128 + e.signum
    except BrokenPipeError:  # `phong info SCENE | head -1`
        sys.stdout = None  # nothing more to flush at exit
        return 141


if __name__ == "__main__":
    sys.exit(main())
