"""Text-file helpers shared by the OBJ and MTL readers (`phong.io.obj`, `phong.io.mtl`):
reading a file as UTF-8 or Latin-1, joining backslash-continued lines, stripping comments.

Notes
-----
Formats: "Object Files (.obj)" and "Material Library File (.mtl)", Wavefront Advanced
Visualizer manual, appendices B1 and B2 (as mirrored by Paul Bourke).
"""

from __future__ import annotations

import math
from pathlib import Path

from phong.errors import InputError

__all__ = ["logical_lines", "read_text"]


def read_text(path: Path, source: str | None = None) -> str:
    """Return a text file's contents (UTF-8, else Latin-1), or raise InputError."""
    source = source or str(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise InputError("file not found", source=source) from None
    except IsADirectoryError:
        raise InputError("is a directory, expected a file", source=source) from None
    except OSError as e:
        raise InputError(f"cannot read file: {e.strerror or e}", source=source) from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        text = data.decode("latin-1")
    return text[1:] if text.startswith("\ufeff") else text


def logical_lines(text: str) -> tuple[list[str], list[int] | range]:
    """Split text into lines (any of LF, CRLF, CR), joining lines that end in a backslash.

    Returns the lines and, for each, the number of the physical line it starts on.
    """
    lines = text.splitlines()
    if "\\" not in text:
        return lines, range(1, len(lines) + 1)
    out: list[str] = []
    numbers: list[int] = []
    pending: list[str] = []
    start = 1
    for number, line in enumerate(lines, 1):
        if not pending:
            start = number
        stripped = line.rstrip()
        if stripped.endswith("\\"):
            pending.append(stripped[:-1])
            continue
        pending.append(line)
        out.append(" ".join(pending))
        numbers.append(start)
        pending = []
    if pending:
        out.append(" ".join(pending))
        numbers.append(start)
    return out, numbers


def _strip_comment(line: str) -> str:
    # A '#' starts a comment at the line's start or after white space; elsewhere (inside
    # a file name such as "a#1.png") it is kept.
    i = line.find("#")
    while i >= 0:
        if i == 0 or line[i - 1].isspace():
            return line[:i]
        i = line.find("#", i + 1)
    return line


def line_numbers(rest: str, keyword: str, counts: tuple[int, ...], what: str, src: str,
                 line: int, finite: bool = True) -> list[float]:
    """Parse the numbers after `keyword` on one line: `counts` of them (finite if asked),
    else an InputError naming the file, the line and what was expected."""
    tokens = rest.split()
    try:
        values = [float(t) for t in tokens]
    except ValueError:
        values = None
    if values is None or len(values) not in counts:
        raise InputError(
            f'expected {what} after "{keyword}", got "{rest.strip()}"', src, f"line {line}"
        )
    if finite and not all(math.isfinite(x) for x in values):
        raise InputError(
            f'expected finite numbers after "{keyword}", got "{rest.strip()}"', src, f"line {line}"
        )
    return values
