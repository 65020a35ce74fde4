"""Wavefront OBJ meshes, read by hand; the MTL material libraries they name are read by
`phong.io.mtl` (`read_mtl`, re-exported here).

Written here rather than taken from trimesh because trimesh's OBJ loader drops MTL fields
(Ni, illum, Tf, map options) and cannot say on which line a file is wrong.

The file is read in chunks of `CHUNK_BYTES` cut at line ends, and only each chunk's arrays
are kept, so a large file never sits in memory as text or as Python objects (a 400 MB OBJ
of 10M triangles took 9.9 GB and 37 s that way; 0.43 GB and 9 s now), and a file that
would need more memory than is free is refused before it is read. A chunk whose geometry
lines all have the plain forms exporters write ("v x y z", "vt u v", "vn x y z",
"f a b c", "f a/b/c ...", "f a//c ...", no comment after them, no continuation) is parsed
as bytes with NumPy (`_fast_chunk`, in `phong.io.obj_fast`); any other chunk, and any chunk
in which the fast path meets anything it does not expect, is read line by line with its
numbers converted in bulk (`_slow_chunk`, here), which names the line of each error. Both
give the same arrays (tests/test_io_hostile.py compares them).

This module holds the entry point `read_obj`, the cutting of the file into chunks and the
line-by-line reader. The state carried from chunk to chunk is in `phong.io.obj_state`; the
checks that need the whole file and the assembly of the parts into meshes are in
`phong.io.obj_parts`.

Errors are reported in file order, except an index past the last vertex and an unknown
material, which are only known at the end (a face may use vertices defined after it,
usemtl may come before its mtllib). An error on a last line that has no line end adds that
the file may be truncated. Messages quote at most the offending token
(`phong.io._text.quote`).

Notes
-----
Formats: "Object Files (.obj)" and "Material Library File (.mtl)", Wavefront Advanced
Visualizer manual, appendices B1 and B2 (as mirrored by Paul Bourke).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from phong.errors import InputError, ResourceError
from phong.io._text import _strip_comment, line_numbers, logical_lines, parse_numbers, quote
from phong.io.mtl import read_mtl
from phong.io.obj_fast import _fast_chunk
from phong.io.obj_parts import _assemble, _check_at_end
from phong.io.obj_state import (
    _FACE_BLOCK,
    _FACE_FORMS,
    _FACE_TOKEN,
    _FACE_WIDTH,
    _Chunk,
    _decode,
    _line_of,
    _Reader,
    _unit,
    _vertex_colors,
)
from phong.scene.materials import Material
from phong.scene.mesh import Mesh, float32_positions

__all__ = ["read_mtl", "read_obj"]

CHUNK_BYTES = 4 << 20
MAX_LINE_BYTES = 64 << 20  # longer than any polygon an exporter writes: not OBJ text
# Peak memory of a read beyond the interpreter's, per byte of the file: measured 0.8 for
# "v x y z" and "f a b c" (10M triangles), 2.3 to 2.7 for "f a/b/c" corners with vt and
# vn; a file whose estimate exceeds the free memory is refused before it is read.
MEMORY_PER_FILE_BYTE = 2.0
FAST = True  # tests set this False to compare the fast path with the slow one


def read_obj(path: Path) -> list[tuple[Mesh, Material | None, str]]:
    """Read an OBJ file (and the MTL files it names) into one mesh per material used.

    Parameters
    ----------
    path : the .obj file.

    Returns
    -------
    parts : (mesh, material or None, name) in the order the materials are first used.
        Each mesh holds only the vertices its faces use, one per distinct (v, vt, vn)
        triple; polygons are fan-triangulated, triangles that repeat a vertex dropped.
        A part keeps normals (uvs) only if all its faces give them and all are non-zero.

    Raises
    ------
    InputError : naming the file and line of the first problem.
    ResourceError : the file would need more memory than is free.
    """
    from phong.raster.request import require_memory

    rd = _Reader(path)
    try:
        size = path.stat().st_size
        f = path.open("rb")
    except OSError as e:
        raise InputError(f"cannot read file: {e.strerror or e}", rd.src) from None
    try:
        require_memory(int(size * MEMORY_PER_FILE_BYTE),
                       f"{rd.src}: reading {size / 2**20:.0f} MB of OBJ")
    except ResourceError:
        f.close()
        raise
    line0 = 1
    last_line = 0  # the number of a last line with no line end, once known
    try:
        with f:
            for n, (data, last) in enumerate(_chunks(f, rd.src)):
                if n == 0 and data.startswith(b"\xef\xbb\xbf"):
                    data = data[3:]  # a UTF-8 byte order mark
                if last and not data.endswith((b"\n", b"\r")):
                    last_line = line0 + len(_decode(data).splitlines()) - 1
                    data += b"\n"
                if b"\x00" in data:
                    line = line0 + data[: data.index(b"\x00")].count(b"\n")
                    raise InputError("binary data (a NUL byte); expected an OBJ text file",
                                     rd.src, f"line {line}")
                chunk = _fast_chunk(data, line0, rd) if FAST else None
                if chunk is None:
                    text = _decode(data)
                    chunk, lines = _slow_chunk(text, line0, rd)
                else:
                    lines = data.count(b"\n")
                rd.add(chunk)
                line0 += lines
        _check_at_end(rd)
    except InputError as e:
        if last_line and e.source == rd.src and e.where == f"line {last_line}":
            raise InputError(
                f"{e.message} (the last line, with no line end after it: the file may be "
                "truncated)",
                e.source,
                e.where,
            ) from None
        raise
    try:
        return _assemble(rd)
    except ResourceError:
        raise
    except MemoryError:  # the estimate above was short for this file
        raise ResourceError(f"{rd.src}: out of memory assembling {rd.faces} faces of "
                            f"{size / 2**20:.0f} MB of OBJ") from None


def _chunks(f, src: str):
    """(bytes ending at a line end, is it the file's last) of about CHUNK_BYTES each."""
    carry = b""
    while True:
        data = f.read(CHUNK_BYTES)
        if not data:
            if carry:
                yield carry, True
            return
        buf = carry + data if carry else data
        cut = _line_end(buf, len(buf))
        # A line continued with a backslash stays in one chunk with the line it continues.
        while cut >= 0 and _continued(buf, cut):
            cut = _line_end(buf, cut)
        if cut < 0:
            if len(buf) > MAX_LINE_BYTES:
                raise InputError(
                    f"a line longer than {MAX_LINE_BYTES >> 20} MB; expected OBJ text", src
                )
            carry = buf
            continue
        yield buf[: cut + 1], False
        carry = buf[cut + 1 :]


def _line_end(buf: bytes, end: int) -> int:
    """Index of the last LF, or lone CR, before `end` (a CR at the very end may be CRLF's)."""
    return max(buf.rfind(b"\n", 0, end), buf.rfind(b"\r", 0, min(end, len(buf) - 1)))


def _continued(buf: bytes, end: int) -> bool:
    """Does the line ending at `end` end in a backslash (before white space)?"""
    i = end - 1
    while i >= 0 and buf[i] in b" \t\r\x0b\x0c":
        i -= 1
    return i >= 0 and buf[i] == ord("\\")


# --------------------------------------------------------------------------- slow path


class _Statements:
    """What one pass over a chunk's lines collects, before any number is converted."""

    def __init__(self) -> None:
        self.v: list[str] = []
        self.v_line: list[int] = []
        self.v_n: list[int] = []  # numbers per "v" line (6: with a colour)
        self.vt: list[str] = []
        self.vt_line: list[int] = []
        self.vn: list[str] = []
        self.vn_line: list[int] = []
        self.f_text: tuple[list[str], ...] = ([], [], [], [])  # per face kind
        self.f_n: list[int] = []  # vertices per face
        self.f_kind: list[int] = []
        self.f_line: list[int] = []
        self.f_before: list[tuple[int, int, int]] = []  # v, vt, vn lines before, in the chunk
        self.irregular: set[str] = set()  # "v", "vt", "vn" if some line has another count


def _slow_chunk(text: str, line0: int, rd: _Reader) -> tuple[_Chunk, int]:
    """The chunk read line by line, and its number of lines; errors in file order."""
    lines, numbers = logical_lines(text)
    st = _Statements()
    pending = None
    try:
        _scan(lines, [line0 - 1 + n for n in numbers], st, rd)
    except InputError as e:
        pending = e  # the statements before it may hold an earlier error
    src = rd.src
    errors: list[InputError] = []

    def attempt(function, *args):
        try:
            return function(*args)
        except InputError as e:
            errors.append(e)
            return None

    vertices = attempt(_positions, st, rd.count[0], src)
    uvs = attempt(_numbers, st.vt, st.vt_line, "vt", 2, "vt" not in st.irregular, src)
    normals = attempt(_numbers, st.vn, st.vn_line, "vn", 3, "vn" not in st.irregular, src)
    corners: tuple[np.ndarray | None, ...] = (None, None, None)
    if st.f_n:
        indices = attempt(_face_indices, st, src)
        if indices is not None:
            raw, kind = indices
            n = np.asarray(st.f_n, dtype=np.int64)
            corner_face = np.repeat(np.arange(len(n)), n)
            before = np.asarray(st.f_before, dtype=np.int64).reshape(-1, 3)[corner_face]
            present = (np.ones(len(raw), bool), (kind == 1) | (kind == 3), kind >= 2)
            names = (("vertex", "v"), ("texture coordinate", "vt"), ("normal", "vn"))
            corners = tuple(
                attempt(_resolve, raw[:, k], present[k], before[:, k] + rd.count[k], *names[k],
                        st, corner_face, src) if present[k].any() or k == 0 else None
                for k in range(3)
            )  # fmt: skip
    if errors:
        raise min(errors, key=_line_of)
    if pending is not None:
        raise pending
    normals, ok = _unit(normals)
    positions, colors, colored = vertices
    chunk = _Chunk(positions, uvs.astype(np.float32), normals, ok, corners,
                   np.asarray(st.f_n, dtype=np.int64), np.asarray(st.f_line, dtype=np.int64),
                   colors, colored)
    return chunk, len(text.splitlines())


def _scan(lines: list[str], numbers: list[int], st: _Statements, rd: _Reader) -> None:
    v, v_line, vt, vt_line, vn, vn_line = st.v, st.v_line, st.vt, st.vt_line, st.vn, st.vn_line
    f_text, f_n, f_kind, f_line = st.f_text, st.f_n, st.f_kind, st.f_line
    src = rd.src
    for line_no, line in zip(numbers, lines, strict=True):
        if "#" in line:
            line = _strip_comment(line)
        parts = line.split(None, 1)
        if not parts:
            continue
        kw = parts[0]
        rest = parts[1] if len(parts) > 1 else ""
        rd.first_statement = rd.first_statement or line_no
        if kw == "v":
            n = len(rest.split())
            if n != 3:
                st.irregular.add("v")
            st.v_n.append(n)
            v.append(rest)
            v_line.append(line_no)
        elif kw == "f" or kw == "fo":
            tokens = rest.split()
            n = len(tokens)
            if n < 3:
                raise InputError(
                    f'expected at least 3 vertices after "{kw}", got {n}', src, f"line {line_no}"
                )
            t0 = tokens[0]
            if "/" not in t0:
                kind = 0
            elif "//" in t0:
                kind = 2
            elif t0.count("/") == 1:
                kind = 1
            else:
                kind = 3
            f_text[kind].append(rest)
            f_n.append(n)
            f_kind.append(kind)
            f_line.append(line_no)
            st.f_before.append((len(v), len(vt), len(vn)))
        elif kw == "vt":
            if len(rest.split()) != 2:
                st.irregular.add("vt")
            vt.append(rest)
            vt_line.append(line_no)
        elif kw == "vn":
            if len(rest.split()) != 3:
                st.irregular.add("vn")
            vn.append(rest)
            vn_line.append(line_no)
        else:
            rd.statement(kw, rest, line_no, rd.faces + len(f_n))


def _numbers(
    texts: list[str], lines: list[int], keyword: str, width: int, regular: bool, src: str
) -> np.ndarray:
    """(N, width) float64 from N statements' texts, in one conversion when each has `width`."""
    if not texts:
        return np.zeros((0, width))
    if regular:
        flat = parse_numbers(" ".join(texts).encode(), np.float64)
        if flat is not None and flat.size == width * len(texts):
            out = flat.reshape(-1, width)
            if np.isfinite(out).all() or keyword == "v":  # "v" names its bad vertex later
                return out
    # Slow path: optional components (v's w and colour, vt's v and w), or an error.
    counts: tuple[int, ...]
    if keyword == "v":
        counts, what = (3, 4, 6, 7), "3 numbers"
    elif keyword == "vt":
        counts, what = (1, 2, 3), "1 to 3 numbers"
    else:
        counts, what = (3,), "3 numbers"
    out = np.zeros((len(texts), width))
    for i, (text, line) in enumerate(zip(texts, lines, strict=True)):
        values = line_numbers(text, keyword, counts, what, src, line, finite=keyword != "v")
        m = min(width, len(values))
        out[i, :m] = values[:m]
    return out


def _positions(
    st: _Statements, before: int, src: str
) -> tuple[np.ndarray, np.ndarray | None, np.ndarray | None]:
    """(V, 3) float32 positions, all finite, and the colours of "v x y z r g b" lines with
    which vertices have one (`_Chunk`'s); else InputError naming the first bad vertex."""
    n = np.asarray(st.v_n, dtype=np.int64)
    colored = n == 6
    width = 6 if colored.any() else 3
    values = _numbers(st.v, st.v_line, "v", width, bool((n == width).all()), src)
    positions32, i = float32_positions(values[:, :3])
    colors, c = _vertex_colors(values[:, 3:], colored) if width == 6 else (None, None)
    if c is not None and colors is not None and (i is None or c < i):
        bad = next((t for t, x in zip(st.v[c].split()[3:], colors[c], strict=False)
                    if not 0 <= x <= 1), st.v[c])
        raise InputError(
            f"vertex {before + c + 1} has a colour component {quote(bad)}; expected "
            '"v x y z r g b" with r, g and b from 0 to 1',
            src,
            f"line {st.v_line[c]}",
        )
    if i is not None:
        bad = next((t for t, x in zip(st.v[i].split(), positions32[i], strict=False)
                    if not np.isfinite(x)), st.v[i])
        raise InputError(
            f"vertex {before + i + 1} has a non-finite coordinate ({quote(bad)}); expected "
            "finite numbers within float32 range",
            src,
            f"line {st.v_line[i]}",
        )
    return positions32, colors, None if colors is None else colored


def _face_indices(st: _Statements, src: str) -> tuple[np.ndarray, np.ndarray]:
    """Raw (C, 3) int64 corner indices (v, vt, vn; 0 where absent) and each corner's kind."""
    n = np.asarray(st.f_n, dtype=np.int64)
    kind = np.asarray(st.f_kind, dtype=np.int8)
    offsets = np.zeros(len(n) + 1, dtype=np.int64)
    np.cumsum(n, out=offsets[1:])
    raw = np.zeros((int(offsets[-1]), 3), dtype=np.int64)
    bad_lines = []
    for k in range(4):
        texts = st.f_text[k]
        if not texts:
            continue
        block = " ".join(texts)
        values = None
        if k == 0 or _FACE_BLOCK[k].fullmatch(block):
            text = block if k == 0 else block.replace("/", " ")
            values = parse_numbers(text.encode(), np.int64)
        sel = np.flatnonzero(kind == k)
        count = int(n[sel].sum())
        if values is None or values.size != count * _FACE_WIDTH[k]:
            bad_lines.append(_first_bad_face(st, k, src))
            continue
        values = values.reshape(count, _FACE_WIDTH[k])
        # corner rows of this kind's faces, in file order
        starts = np.repeat(offsets[sel] - np.cumsum(n[sel]) + n[sel], n[sel])
        rows = starts + np.arange(count)
        cols = {0: [0], 1: [0, 1], 2: [0, 2], 3: [0, 1, 2]}[k]
        raw[rows[:, None], cols] = values
    if bad_lines:
        raise min(bad_lines, key=_line_of)
    return raw, np.repeat(kind, n)


def _first_bad_face(st: _Statements, k: int, src: str) -> InputError:
    lines = [line for line, kind in zip(st.f_line, st.f_kind, strict=True) if kind == k]
    for text, line in zip(st.f_text[k], lines, strict=True):
        tokens = text.split()
        for t in tokens:
            if _FACE_TOKEN[k].fullmatch(t):
                continue
            if any(p.fullmatch(t) for p in _FACE_TOKEN):
                msg = (
                    f"expected every vertex of the face in the form {_FACE_FORMS[k]} like the "
                    f"first ({quote(tokens[0])}), got {quote(t)}"
                )
            else:
                msg = ('expected vertex indices after "f" (v, v/vt, v//vn or v/vt/vn), got '
                       + quote(t))
            return InputError(msg, src, f"line {line}")
    return InputError(f"could not read the faces written as {_FACE_FORMS[k]}", src)  # unreachable


def _resolve(
    raw: np.ndarray,
    present: np.ndarray,
    defined_before: np.ndarray,
    what: str,
    keyword: str,
    st: _Statements,
    corner_face: np.ndarray,
    src: str,
) -> np.ndarray:
    """1-based or negative (relative) OBJ indices to 0-based ones; -1 where absent. An index
    past the vertices read so far is left for the end (`_check_at_end`)."""
    idx = np.where(raw > 0, raw - 1, raw + defined_before)
    bad = present & ((raw == 0) | (idx < 0))
    if bad.any():
        c = int(np.argmax(bad))
        line = st.f_line[int(corner_face[c])]
        value = int(raw[c])
        if value == 0:
            msg = f"{what} index 0 in a face; OBJ indices start at 1 (negative ones count back)"
        else:
            msg = (
                f"{what} index {value} in a face points before the first {what}: only "
                f'{int(defined_before[c])} "{keyword}" lines precede it'
            )
        raise InputError(msg, src, f"line {line}")
    return np.where(present, idx, -1)
