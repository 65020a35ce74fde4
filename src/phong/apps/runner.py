"""`phong run PROGRAM -o OUT`: the command line of `phong.run` (also `python -m phong.run`).

    phong run teapots.py -o teapots.png
    phong run gears.py --frames 120 -o gears.gif
    phong run movelight.py --size 800x600 --keys "m m m" --mouse "left,200,150" -o move.png
    phong run prog.py -o frames_%03d.png --frames 10 -- --program-option 3
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from phong.errors import InputError


class _Events(argparse.Action):
    """--keys and --mouse in command-line order, into one list of (kind, text)."""

    def __call__(self, parser, namespace, values, option_string=None):
        events = list(getattr(namespace, "events", None) or [])
        events.append((self.dest, values))
        namespace.events = events


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size {text!r}; expected WIDTHxHEIGHT, e.g. "
                                         "800x600") from None
    if w < 1 or h < 1 or max(w, h) > 16384:
        raise argparse.ArgumentTypeError(f"size {text!r}; expected sides of 1 to 16384 pixels")
    return w, h


def _positive(kind, most: float | None = None):
    def parse(text: str):
        expected = "a number > 0" + (f" and <= {most:g}" if most is not None else "")
        try:
            v = kind(text)
        except (ValueError, OverflowError):
            raise argparse.ArgumentTypeError(f"{text!r}; expected {expected}") from None
        if not v > 0 or (most is not None and not v <= most) or v != v or v == float("inf"):
            raise argparse.ArgumentTypeError(f"{text!r}; expected {expected}")
        return v
    return parse


def add_command(sub) -> None:
    r = sub.add_parser(
        "run", help="run a PyOpenGL + GLUT program headless, frame by frame",
        description="Run PROGRAM, an unmodified PyOpenGL + GLUT program, with OpenGL.GL, "
                    "OpenGL.GLU and OpenGL.GLUT served by phong.gl: no display, GPU or GL "
                    "library. glutMainLoop runs on a virtual clock (1000/fps ms per frame); "
                    "frames are captured at glutSwapBuffers (or, single-buffered, after each "
                    "display callback). Arguments after -- go to the program.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="keys: one character or a name (Esc Enter Space Tab Backspace Delete Up Down "
               "Left Right PageUp PageDown Home End Insert F1-F12), with shift+ ctrl+ alt+\n"
               "mouse: BUTTON,X,Y (a click), BUTTON,X,Y,down|up, drag,X,Y, move,X,Y; BUTTON "
               "left middle right wheelup wheeldown; X, Y from the window's top left")
    r.add_argument("program", metavar="PROGRAM",
                   help="the program (.py); its own arguments go after --")
    r.add_argument("-o", "--output", required=True, metavar="OUT",
                   help="out.png (the last frame, or --frame K), frames_%%03d.png (each), "
                        "out.gif, out.mp4 (the video extra) or out.npy")
    r.add_argument("--frames", type=_positive(int), default=None, metavar="N",
                   help="frames to run (default: 1, or --frame K)")
    r.add_argument("--frame", type=_positive(int), metavar="K",
                   help="the frame a single PNG shows (1-based; default: the last)")
    r.add_argument("--size", type=_size, metavar="WxH",
                   help="every window's size, whatever glutInitWindowSize asks")
    r.add_argument("--keys", action=_Events, metavar="KEYS",
                   help="keys pressed between frames, one per gap, e.g. \"m m Up Esc\"")
    r.add_argument("--mouse", action=_Events, metavar="EVENTS",
                   help="mouse events between frames, e.g. \"left,200,150 drag,220,160\"")
    r.add_argument("--fps", type=_positive(float, 1000.0), default=30.0, metavar="F",
                   help="frames per second of the virtual clock and the animation (default "
                        "30, at most 1000)")
    r.add_argument("--seed", type=int, metavar="N",
                   help="seed Python's random and NumPy's generator first (the same frames "
                        "every run for a program that draws random numbers)")
    r.add_argument("--real-time", action="store_true",
                   help="leave Python's clocks alone (by default time.time(), monotonic(), "
                        "perf_counter() and sleep() follow the virtual clock)")
    r.add_argument("--timeout", type=_positive(float), default=600.0, metavar="S",
                   help="stop the program after S seconds of wall clock (default 600; the "
                        "first run after install also compiles phong's kernels)")


def run(args) -> int:
    from phong.run import parse_keys, parse_mouse, run_program
    from phong.run.output import check_output, numbered, save_frames

    check_output(args.output)
    events = []
    for kind, text in getattr(args, "events", None) or []:
        events += parse_keys(text) if kind == "keys" else parse_mouse(text)
    # without --frames: the first frame, or one after each scripted event
    frames = args.frames if args.frames is not None else max(args.frame or 1,
                                                             len(events) + 1)
    if args.frame is not None and args.frame > frames:
        raise InputError(f"--frame {args.frame} is past --frames {frames}", where="phong run")
    single = Path(args.output).suffix.lower() == ".png" and not numbered(args.output)
    keep = (args.frame if args.frame is not None else "last") if single else "all"
    result = run_program(args.program, argv=getattr(args, "args", []), frames=frames,
                         size=args.size, events=events, fps=args.fps, timeout=args.timeout,
                         seed=args.seed, real_time=args.real_time, keep=keep)
    code = result.exit_code
    if isinstance(code, str):  # sys.exit("message"), as Python prints it
        print(code, file=sys.stderr)
    if result.undelivered:
        print(f"phong: warning: the run ended before {result.undelivered} scripted event(s) "
              f"(after {frames} frame(s); --frames N for more)", file=sys.stderr)
    if not result.frames and result.ended == "exit":
        return 1 if isinstance(code, str) else int(code or 0)
    if isinstance(keep, int) and result.drawn < keep:
        raise InputError(f"frame {keep} asked for; the program drew {result.drawn}",
                         where="phong run")
    written = save_frames(result.frames, args.output, frame=1 if keep != "all" else args.frame,
                          fps=args.fps)
    ended = {"frames": "", "left": " (glutLeaveMainLoop)", "closed": " (its last window closed)",
             "exit": f" (it exited, status {result.exit_code})",
             "waiting": " (then it waited for input that never came)",
             "returned": " (it ended without glutMainLoop)"}[result.ended]
    print(f"{args.program}: {result.drawn} frame(s)"
          f"{ended}; wrote "
          + (str(written[0]) if len(written) == 1 else f"{written[0]} .. {written[-1]}"),
          file=sys.stderr)
    if isinstance(code, str):
        return 1
    return int(code or 0) if result.ended == "exit" else 0
