"""Writing `phong run`'s frames: one PNG, numbered PNGs, a GIF or a video, atomically.

- `out.png`: one frame, the last drawn or `frame` (1-based);
- `out_%03d.png` (or `out_{:03d}.png`, `out_{}.png`): every frame, numbered from 1;
- `out.gif`: an animation at `fps`, looping (Pillow; a palette per frame);
- `out.mp4`, `.webm`, `.mkv`, `.mov`, `.avi`: a video at `fps` (the `video` extra: imageio-ffmpeg,
  which brings its own ffmpeg);
- `out.npy`: the frames as one (N, H, W, 3) uint8 array.
Each file is written beside its path under a temporary name and renamed into place
(`phong.io.atomic`): an interrupted write leaves no partial file and replaces nothing.
"""

from __future__ import annotations

import io
import os
import re
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image

from phong.errors import InputError
from phong.io.atomic import target, write_atomic

VIDEO = (".mp4", ".webm", ".mkv", ".mov", ".avi")
KINDS = (".png", ".gif", ".npy", *VIDEO)
_NUMBERED = re.compile(r"%0?\d*d|\{(:0?\d*d)?\}")


def numbered(path: str | os.PathLike) -> bool:
    """Whether `path` names numbered files (a %d or {} field)."""
    return bool(_NUMBERED.search(str(path)))


def _name(path: str, k: int) -> str:
    return _NUMBERED.sub(lambda m: (m.group(0) % k if m.group(0).startswith("%")
                                    else ("{" + (m.group(1) or "") + "}").format(k)), path, 1)


def check_output(path: str | os.PathLike) -> str:
    """The output's kind (its suffix), or an InputError naming what is expected; the folder
    must exist (`phong.io.atomic.target`)."""
    suffix = Path(str(path)).suffix.lower()
    if suffix not in KINDS:
        raise InputError(f"output {str(path)!r}: unknown kind {suffix or '(none)'}; expected "
                         ".png (one frame, or numbered with %03d or {}), .gif, .npy, or a video "
                         f"({', '.join(VIDEO)})", where="phong run")
    if numbered(path) and suffix != ".png":
        raise InputError(f"output {str(path)!r}: numbered outputs are PNG files (name.%03d.png)",
                         where="phong run")
    target(_name(str(path), 1) if numbered(path) else path)
    if suffix in VIDEO:
        _ffmpeg()
    return suffix


def _ffmpeg():
    try:
        import imageio_ffmpeg
    except ImportError:
        raise InputError("a video output needs the video extra: pip install 'phong[video]' "
                         "(imageio-ffmpeg); or write .gif or numbered PNGs",
                         where="phong run") from None
    return imageio_ffmpeg


def save_frames(frames: list[np.ndarray], path: str | os.PathLike, *, frame: int | None = None,
                fps: float = 30.0) -> list[Path]:
    """Write `frames` ((H, W, 3) uint8, top row first) to `path` (module docstring); returns
    the files written."""
    if not frames:
        raise InputError("the program drew no frame: nothing to write (does it call "
                         "glutMainLoop, and its display callback glutSwapBuffers or glFlush?)",
                         where="phong run")
    suffix = check_output(path)
    path = str(path)
    if numbered(path):
        written = []
        for k, rgb in enumerate(frames, start=1):
            out = _name(path, k)
            write_atomic(out, _png(rgb))
            written.append(Path(out))
        return written
    if suffix == ".png":
        k = len(frames) if frame is None else frame
        if not 1 <= k <= len(frames):
            raise InputError(f"frame {k} asked for; the program drew {len(frames)}",
                             where="phong run")
        write_atomic(path, _png(frames[k - 1]))
    elif suffix == ".npy":
        write_atomic(path, lambda f: np.save(f, np.stack(frames)))
    elif suffix == ".gif":
        images = [Image.fromarray(rgb) for rgb in frames]
        duration = max(int(round(1000.0 / fps)), 10)

        def gif(f) -> None:
            images[0].save(f, format="GIF", save_all=True, append_images=images[1:],
                           duration=duration, loop=0)

        write_atomic(path, gif)
    else:
        write_atomic(path, _video(frames, suffix, fps))
    return [Path(path)]


def _png(rgb: np.ndarray) -> bytes:
    buf = io.BytesIO()
    Image.fromarray(rgb).save(buf, format="PNG")
    return buf.getvalue()


def _video(frames: list[np.ndarray], suffix: str, fps: float) -> bytes:
    """The encoded video's bytes (ffmpeg writes a file: a private temporary one)."""
    ffmpeg = _ffmpeg()
    h, w = frames[0].shape[:2]
    with tempfile.TemporaryDirectory(prefix="phong-run-") as tmp:
        out = os.path.join(tmp, "video" + suffix)
        codec = {".webm": "libvpx-vp9"}.get(suffix, "libx264")
        writer = ffmpeg.write_frames(out, (w + w % 2, h + h % 2), fps=fps, codec=codec,
                                     pix_fmt_out="yuv420p", macro_block_size=2)
        writer.send(None)
        for rgb in frames:
            if w % 2 or h % 2:  # yuv420p wants even sides: repeat the last row, column
                rgb = np.pad(rgb, ((0, h % 2), (0, w % 2), (0, 0)), mode="edge")
            writer.send(np.ascontiguousarray(rgb))
        writer.close()
        return Path(out).read_bytes()
