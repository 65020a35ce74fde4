"""Text-file helpers shared by the mesh readers (`phong.io.obj` and its modules,
`phong.io.mtl`, `phong.io.meshchecks`): reading a file as UTF-8 or Latin-1, joining
backslash-continued lines, stripping comments, quoting a file's token in a message, and the
byte-level line and token counts the NumPy parsers use.

Messages quote at most the offending token of a file, cut to `QUOTE_LIMIT` characters, never
a whole line: a file named by another (an OBJ's mtllib) may be any file on the machine.

Notes
-----
Formats: "Object Files (.obj)" and "Material Library File (.mtl)", Wavefront Advanced
Visualizer manual, appendices B1 and B2 (as mirrored by Paul Bourke).
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np

from phong.errors import InputError

__all__ = ["Rows", "line_starts", "logical_lines", "parse_numbers", "quote", "read_text",
           "tokens_per_line"]

QUOTE_LIMIT = 32
# Bytes that separate tokens: space, tab, CR (of CRLF), LF.
WHITESPACE = np.zeros(256, dtype=bool)
WHITESPACE[[9, 10, 13, 32]] = True


def quote(token: str, limit: int = QUOTE_LIMIT) -> str:
    """`token` in double quotes for a message: control characters escaped, cut to `limit`."""
    text = token.encode("unicode_escape").decode("ascii") if not token.isprintable() else token
    text = text.replace('"', '\\"')
    return f'"{text[:limit]}..."' if len(text) > limit else f'"{text}"'


def parse_numbers(data: bytes, dtype: type) -> np.ndarray | None:
    """All the white-space separated numbers of `data`, or None if one does not parse."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", DeprecationWarning)  # NumPy 1.x: warns, stops early
        try:
            return np.fromstring(data, dtype=dtype, sep=" ")
        except (ValueError, DeprecationWarning):
            return None


def line_starts(buf: np.ndarray) -> np.ndarray:
    """(L,) int64 offsets of the lines of `buf` ((N,) uint8 ending in LF), one per LF."""
    ends = np.flatnonzero(buf == 10)
    starts = np.empty(len(ends), dtype=np.int64)
    if len(ends):
        starts[0] = 0
        starts[1:] = ends[:-1] + 1
    return starts


def tokens_per_line(buf: np.ndarray, starts: np.ndarray) -> np.ndarray:
    """(L,) int64 white-space separated tokens on each line of `buf` (see `line_starts`)."""
    if len(starts) == 0:
        return np.zeros(0, dtype=np.int64)
    space = WHITESPACE[buf]
    first = ~space
    first[1:] &= space[:-1]  # a token starts where a non-space follows a space
    begins = np.flatnonzero(first)
    del space, first
    return np.diff(np.searchsorted(begins, np.append(starts, len(buf))))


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
    values = []
    for t in tokens:
        try:
            values.append(float(t))
        except ValueError:
            raise InputError(
                f'expected {what} after "{keyword}", got {quote(t)}', src, f"line {line}"
            ) from None
        if finite and not math.isfinite(values[-1]):
            raise InputError(
                f'expected finite numbers after "{keyword}", got {quote(t)}', src, f"line {line}"
            )
    if len(values) not in counts:
        raise InputError(
            f'expected {what} after "{keyword}", got {len(values)}', src, f"line {line}"
        )
    return values


class Rows:
    """The lines of a text body as NumPy arrays, for checking counts without a Python loop.

    buf : (N,) uint8, the text with an LF added at the end if missing (and '#' comments
        blanked, if asked)
    starts : (L,) int64 offset of each line; tokens : (L,) int64 tokens on each line
    """

    def __init__(self, data: bytes, comments: bool = False) -> None:
        if b"\n" not in data and b"\r" in data:
            data = data.replace(b"\r", b"\n")  # CR line ends
        if not data.endswith(b"\n"):
            data += b"\n"
        buf = np.frombuffer(data, dtype=np.uint8)
        self.starts = line_starts(buf)
        if comments and b"#" in data:
            # blank from each '#' to its line's end
            buf = buf.copy()
            mark = np.zeros(len(buf) + 1, dtype=np.int32)
            hashes = np.flatnonzero(buf == ord("#"))
            line = np.searchsorted(self.starts, hashes, "right") - 1
            first = np.unique(line, return_index=True)[1]
            mark[hashes[first]] += 1
            mark[np.append(self.starts, len(buf))[line[first] + 1] - 1] -= 1
            buf[np.cumsum(mark[:-1]) > 0] = 32
        self.buf = buf
        self.tokens = tokens_per_line(buf, self.starts)

    def text(self, first: int, stop: int) -> bytes:
        """The bytes of lines first .. stop - 1."""
        ends = np.append(self.starts, len(self.buf))
        return self.buf[ends[first] : ends[stop]].tobytes()

    def line(self, i: int) -> str:
        return self.text(i, i + 1).decode("latin-1")
