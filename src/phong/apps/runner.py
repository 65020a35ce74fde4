"""`phong run PROGRAM -o OUT`: the command line of `phong.run` (also `python -m phong.run`).

    phong run teapots.py -o teapots.png
    phong run gears.py --frames 120 -o gears.gif
    phong run movelight.py --size 800x600 --keys "m m m" --mouse "left,200,150" -o move.png
    phong run prog.py -o frames_%03d.png --frames 10 -- --program-option 3
"""

from __future__ import annotations

import argparse
import sys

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


def _positive(kind):
    def parse(text: str):
        try:
            v = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r}; expected a number > 0") from None
        if not v > 0:
            raise argparse.ArgumentTypeError(f"{text!r}; expected a number > 0")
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
    r.add_argument("program", metavar="PROGRAM", help="the program (.py)")
    r.add_argument("args", nargs="*", metavar="ARG", help="the program's arguments (after --)")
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
    r.add_argument("--fps", type=_positive(float), default=30.0, metavar="F",
                   help="frames per second of the virtual clock and the animation (default 30)")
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
    from phong.run.output import check_output, save_frames

    check_output(args.output)
    events = []
    for kind, text in getattr(args, "events", None) or []:
        events += parse_keys(text) if kind == "keys" else parse_mouse(text)
    frames = args.frames if args.frames is not None else max(args.frame or 1, 1)
    if args.frame is not None and args.frame > frames:
        raise InputError(f"--frame {args.frame} is past --frames {frames}", where="phong run")
    result = run_program(args.program, argv=args.args, frames=frames, size=args.size,
                         events=events, fps=args.fps, timeout=args.timeout, seed=args.seed,
                         real_time=args.real_time)
    written = save_frames(result.frames, args.output, frame=args.frame, fps=args.fps)
    ended = {"frames": "", "left": " (glutLeaveMainLoop)", "closed": " (its last window closed)",
             "exit": f" (it exited, status {result.exit_code})",
             "waiting": " (then it waited for input that never came)",
             "returned": " (it ended without glutMainLoop)"}[result.ended]
    print(f"{args.program}: {len(result.frames)} frame(s){ended}; wrote "
          + (str(written[0]) if len(written) == 1 else f"{written[0]} .. {written[-1]}"),
          file=sys.stderr)
    return 0
