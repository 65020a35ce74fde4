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
as bytes with NumPy (`_fast_chunk`); any other chunk, and any chunk in which the fast path
meets anything it does not expect, is read line by line with its numbers converted in bulk
(`_slow_chunk`), which names the line of each error. Both give the same arrays
(tests/test_io_hostile.py compares them).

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

import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from phong.errors import InputError, ResourceError
from phong.io._text import (
    WHITESPACE,
    _strip_comment,
    line_numbers,
    line_starts,
    logical_lines,
    parse_numbers,
    quote,
    tokens_per_line,
)
from phong.io.mtl import read_library_names, read_mtl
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

# Statements a polygon renderer may skip without changing what it draws: names, smoothing
# groups, points, lines, and the free-form curve/surface statements.
_IGNORED_OBJ = frozenset(
    "o g s mg l p vp cstype deg bmat step curv curv2 surf parm trim hole scrv sp end con "
    "bevel c_interp d_interp lod shadow_obj trace_obj ctech stech maplib usemap csh".split()
)
_GEOMETRY = frozenset(("v", "vt", "vn", "f", "fo"))

_INT = r"[+-]?\d+"
# Face vertex forms, by kind: 0 "v", 1 "v/vt", 2 "v//vn", 3 "v/vt/vn".
_FACE_FORMS = ("v", "v/vt", "v//vn", "v/vt/vn")
_FACE_TOKEN = (
    re.compile(_INT),
    re.compile(rf"{_INT}/{_INT}"),
    re.compile(rf"{_INT}//{_INT}"),
    re.compile(rf"{_INT}/{_INT}/{_INT}"),
)
_FACE_BLOCK = tuple(re.compile(rf"\s*(?:{t.pattern}(?:\s+|\Z))*") for t in _FACE_TOKEN)
_FACE_WIDTH = np.array([1, 2, 2, 3])
# Bytes of a chunk the fast path leaves to the slow one: continuations, and line breaks other
# than LF and CRLF (str.splitlines' VT, FF, FS, GS, RS, NEL, LS, PS; lone CRs are counted).
_SLOW_BYTES = (b"\\", b"\x0b", b"\x0c", b"\x1c", b"\x1d", b"\x1e", b"\x85", b"\xe2\x80\xa8",
               b"\xe2\x80\xa9")
_FACE_BYTES = np.zeros(256, dtype=bool)
_FACE_BYTES[list(b"0123456789+-/ \t\r\n")] = True
_DIGIT = np.zeros(256, dtype=bool)
_DIGIT[list(b"0123456789")] = True


@dataclass
class _Chunk:
    """What one chunk of the file adds; indices are 0-based and resolved, -1 where absent."""

    positions: np.ndarray  # (V, 3) float32, finite
    uvs: np.ndarray  # (VT, 2) float32
    normals: np.ndarray  # (VN, 3) float32, unit, or 0 where normal_ok is False
    normal_ok: np.ndarray  # (VN,) bool
    corners: tuple[np.ndarray | None, ...]  # v, vt, vn: (C,) int64 each; None: all absent
    face_n: np.ndarray  # (F,) int64 corners per face
    face_line: np.ndarray  # (F,) int64 line numbers


class _Blocks:
    """Arrays kept from chunk to chunk, copied into blocks of `BYTES`, which the allocator
    maps apart from its heap (glibc does so from 32 MB), so that a block's memory goes back
    to the system with its last array. Held in the heap between the chunks' temporaries,
    they kept its free space from the arrays made at the end: 200 MB more for 10M triangles.
    Untouched pages of a block cost no memory."""

    BYTES = 64 << 20

    def __init__(self, dtype: type, width: int) -> None:
        self.dtype = np.dtype(dtype)
        self.width = width
        self.blocks: list[np.ndarray] = []
        self.used = 0

    def keep(self, a: np.ndarray) -> np.ndarray:
        """A copy of `a` ((N, width) or (N,) if width is 0) in a block."""
        n = len(a)
        if not self.blocks or self.used + n > len(self.blocks[-1]):
            rows = max(n, self.BYTES // (self.dtype.itemsize * max(self.width, 1)))
            self.blocks.append(np.empty((rows, self.width) if self.width else rows, self.dtype))
            self.used = 0
        view = self.blocks[-1][self.used : self.used + n]
        view[...] = a
        self.used += n
        return view

    def array(self, arrays: list[np.ndarray]) -> np.ndarray:
        """`arrays`, kept in order, as one; a view of the block if they fill only one."""
        if len(self.blocks) == 1 and self.used == sum(len(a) for a in arrays):
            out = self.blocks[0][: self.used]
        elif arrays:
            out = np.concatenate(arrays)
        else:
            out = np.zeros((0, self.width) if self.width else 0, self.dtype)
        arrays.clear()
        self.blocks.clear()
        return out


class _Reader:
    """What the chunks read so far add up to, and the statements' state between them."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.src = str(path)
        self.count = [0, 0, 0]  # v, vt, vn lines read
        self.faces = 0
        self.positions: list[np.ndarray] = []
        self.uvs: list[np.ndarray] = []
        self.normals: list[np.ndarray] = []
        self.normal_ok: list[np.ndarray] = []
        self.blocks = {
            "positions": _Blocks(np.float32, 3),
            "uvs": _Blocks(np.float32, 2),
            "normals": _Blocks(np.float32, 3),
            "normal_ok": _Blocks(np.bool_, 0),
            "corners": _Blocks(np.int32, 0),
        }
        # Per chunk with faces: (C,) int32 v, vt, vn corner ids (None: all absent), and the
        # corners of each face ((F,) int32), or the number of faces if all are triangles.
        self.corners: list[tuple[np.ndarray | None, ...]] = []
        self.face_n: list[np.ndarray | int] = []
        self.forward: tuple[list, list, list] = ([], [], [])  # (line, value) past the count
        self.material = -1
        self.group = ""
        # (first face, material slot, group name) from that face on
        self.runs: list[tuple[int, int, str]] = [(0, -1, "")]
        self.slots: dict[str, int] = {}
        self.usemtl: list[tuple[str, int]] = []  # (name, line) per material slot
        self.libraries: dict[str, Material] = {}
        self.first_statement = 0  # its line, once known: an unknown one quotes nothing there

    def statement(self, kw: str, rest: str, line: int, face: int) -> None:
        """Apply a statement other than v, vt, vn, f, with `face` faces before it."""
        if kw == "usemtl":
            name = rest.strip()
            if not name:
                raise InputError('expected a material name after "usemtl"', self.src,
                                 f"line {line}")
            if name not in self.slots:
                self.slots[name] = len(self.usemtl)
                self.usemtl.append((name, line))
            self.material = self.slots[name]
        elif kw == "mtllib":
            self.libraries.update(read_library_names(rest, self.path, line))
            return
        elif kw in ("o", "g"):
            self.group = rest.strip()
        elif kw in _IGNORED_OBJ:
            return
        elif line == self.first_statement:  # perhaps not an OBJ at all: quote nothing
            raise InputError("not an OBJ file: its first statement is not an OBJ keyword (v, "
                             "vt, vn, f, usemtl, mtllib, o, g, s, ...)", self.src, f"line {line}")
        else:
            raise InputError(
                f"unknown OBJ statement {quote(kw)}; expected v, vt, vn, f, usemtl, mtllib, o, "
                "g, s, l, p or a free-form statement",
                self.src,
                f"line {line}",
            )
        run = (face, self.material, self.group)
        if self.runs[-1][0] == face:
            self.runs[-1] = run
        elif self.runs[-1][1:] != run[1:]:
            self.runs.append(run)

    def add(self, chunk: _Chunk) -> None:
        counts = (len(chunk.positions), len(chunk.uvs), len(chunk.normals))
        corners: list[np.ndarray | None] = []
        for k in range(3):
            self.count[k] += counts[k]
            idx = chunk.corners[k]
            if idx is None:
                corners.append(None)
                continue
            past = idx >= self.count[k]  # a vertex defined later, or none: known at the end
            if past.any():
                face = np.repeat(np.arange(len(chunk.face_n)), chunk.face_n)[past]
                self.forward[k].append((chunk.face_line[face], idx[past] + 1))
                idx = np.minimum(idx, np.iinfo(np.int32).max)
            corners.append(self.blocks["corners"].keep(idx))
        if len(chunk.face_n):
            self.corners.append(tuple(corners))
            triangles = bool((chunk.face_n == 3).all())
            self.face_n.append(len(chunk.face_n) if triangles else chunk.face_n.astype(np.int32))
        self.faces += len(chunk.face_n)
        for key in ("positions", "uvs", "normals", "normal_ok"):
            getattr(self, key).append(self.blocks[key].keep(getattr(chunk, key)))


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
    from phong.raster.request import available_bytes

    rd = _Reader(path)
    try:
        size = path.stat().st_size
        f = path.open("rb")
    except OSError as e:
        raise InputError(f"cannot read file: {e.strerror or e}", rd.src) from None
    need = int(size * MEMORY_PER_FILE_BYTE)
    if need > available_bytes():
        f.close()
        raise ResourceError(
            f"{rd.src}: reading {size / 2**20:.0f} MB of OBJ needs about {need / 2**30:.1f} "
            f"GiB; {available_bytes() / 2**30:.1f} GiB free"
        )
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


def _decode(data: bytes) -> str:
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return data.decode("latin-1")


# --------------------------------------------------------------------------- fast path


def _fast_chunk(data: bytes, line0: int, rd: _Reader) -> _Chunk | None:
    """The chunk parsed as bytes, or None where it needs the line-by-line reader."""
    if any(b in data for b in _SLOW_BYTES) or data.count(b"\r") != data.count(b"\r\n"):
        return None
    buf = np.frombuffer(data, dtype=np.uint8)
    starts = line_starts(buf)
    n = len(buf)
    b0 = buf[starts]
    b1 = buf[np.minimum(starts + 1, n - 1)]
    b2 = buf[np.minimum(starts + 2, n - 1)]
    is_v = b0 == ord("v")
    cls = np.zeros(len(starts), dtype=np.int8)  # 0 other, 1 v, 2 vt, 3 vn, 4 f
    cls[is_v & WHITESPACE[b1] & (b1 != 10)] = 1
    cls[is_v & (b1 == ord("t")) & WHITESPACE[b2] & (b2 != 10)] = 2
    cls[is_v & (b1 == ord("n")) & WHITESPACE[b2] & (b2 != 10)] = 3
    cls[(b0 == ord("f")) & WHITESPACE[b1] & (b1 != 10)] = 4
    hashes = np.flatnonzero(buf == ord("#"))
    if len(hashes) and (cls[np.searchsorted(starts, hashes, "right") - 1] != 0).any():
        return None  # a comment after a statement
    tokens = tokens_per_line(buf, starts)
    others = np.flatnonzero((cls == 0) & (tokens > 0))
    statements = []
    for i in others.tolist():
        end = int(starts[i + 1]) if i + 1 < len(starts) else n
        parts = _strip_comment(_decode(data[int(starts[i]) : end])).split(None, 1)
        if not parts:
            continue
        if parts[0] in _GEOMETRY:
            return None
        statements.append((i, parts[0], parts[1] if len(parts) > 1 else ""))

    lengths = np.diff(np.append(starts, n))
    work = buf.copy()
    work[starts[cls > 0]] = 32  # the keywords' letters become spaces
    work[starts[(cls == 2) | (cls == 3)] + 1] = 32
    vertices: list[np.ndarray] = []
    for c, widths, finite in ((1, (3, 4, 6, 7), False), (2, (1, 2, 3), True), (3, (3,), True)):
        lines = cls == c
        if not lines.any():
            vertices.append(np.zeros((0, 3 if c != 2 else 2)))
            continue
        t = int(tokens[lines][0]) - 1
        if t not in widths or (tokens[lines] != t + 1).any():
            return None  # e.g. some "v" with colours: the slow path takes any mixture
        values = parse_numbers(work[np.repeat(lines, lengths)].tobytes(), np.float64)
        if values is None or values.size != t * int(lines.sum()):
            return None
        values = values.reshape(-1, t)
        if finite and not np.isfinite(values).all():
            return None
        width = 2 if c == 2 else 3
        if t != width:
            values = np.pad(values[:, :width], ((0, 0), (0, max(0, width - t))))
        vertices.append(values)
    positions, bad = float32_positions(vertices[0])
    if bad is not None:
        return None
    faces = _fast_faces(work, starts, lengths, tokens, cls, rd)
    if faces is None:
        return None
    corners, face_n, face_lines = faces

    f_lines = np.flatnonzero(cls == 4)
    if not rd.first_statement:
        geometry = np.flatnonzero(cls > 0)
        first = [int(geometry[0])] if len(geometry) else []
        first += [statements[0][0]] if statements else []
        rd.first_statement = line0 + min(first) if first else 0
    for i, kw, rest in statements:
        face = rd.faces + int(np.searchsorted(f_lines, i))
        rd.statement(kw, rest, line0 + i, face)
    normals, ok = _unit(vertices[2])
    return _Chunk(positions, vertices[1].astype(np.float32), normals, ok, corners, face_n,
                  line0 + face_lines)


def _fast_faces(work, starts, lengths, tokens, cls, rd: _Reader):
    """((v, vt, vn) corner indices, corners per face, face line indices) or None."""
    f_lines = np.flatnonzero(cls == 4)
    if len(f_lines) == 0:
        return (None, None, None), np.zeros(0, np.int64), f_lines
    face_n = tokens[f_lines] - 1
    if (face_n < 3).any():
        return None
    x = work[np.repeat(cls == 4, lengths)]
    if not _FACE_BYTES[x].all():
        return None
    signs = np.flatnonzero((x == ord("-")) | (x == ord("+")))
    if len(signs):
        before, after = x[signs - 1], x[np.minimum(signs + 1, len(x) - 1)]
        if not ((WHITESPACE[before] | (before == ord("/"))) & _DIGIT[after]).all():
            return None  # "1-2" or "- 2": fromstring would read these, int() would not
    slashes = np.flatnonzero(x == ord("/"))
    n_corners = int(face_n.sum())
    if len(slashes) == 0:
        kind = np.zeros(n_corners, dtype=np.int64)
    else:
        space = WHITESPACE[x]
        first = ~space
        first[1:] &= space[:-1]
        token = np.cumsum(first, dtype=np.int32) - 1
        per_token = np.bincount(token[slashes], minlength=n_corners)
        double = slashes[:-1][np.diff(slashes) == 1]
        doubles = np.bincount(token[double], minlength=n_corners)
        # (slashes, doubles) -> kind: (0, 0) v, (1, 0) v/vt, (2, 1) v//vn, (2, 0) v/vt/vn
        code = per_token * 2 + doubles
        kind = np.select([code == 0, code == 2, code == 5, code == 4], [0, 1, 2, 3], -1)
        first_of_face = np.repeat(np.cumsum(face_n) - face_n, face_n)
        if (kind < 0).any() or (kind != kind[first_of_face]).any():
            return None
        x[slashes] = 32
    values = parse_numbers(x.tobytes(), np.int64)
    width = _FACE_WIDTH[kind]
    if values is None or values.size != int(width.sum()):
        return None
    offset = np.cumsum(width) - width
    raws: list[np.ndarray | None] = [values[offset], None, None]
    if len(slashes):
        last = len(values) - 1
        has_vt, has_vn = (kind == 1) | (kind == 3), kind >= 2
        if has_vt.any():
            raws[1] = np.where(has_vt, values[np.minimum(offset + 1, last)], 0)
        if has_vn.any():
            raws[2] = np.where(has_vn, values[np.minimum(offset + width - 1, last)], 0)
    corners: list[np.ndarray | None] = []
    for k, raw in enumerate(raws):
        if raw is None:
            corners.append(None)
            continue
        present = np.ones(len(raw), bool) if k == 0 else (kind == 1) | (kind == 3) if k == 1 \
            else kind >= 2
        if (raw[present] == 0).any():
            return None  # an index 0: the slow path says where
        idx = raw - 1
        negative = raw < 0
        if negative.any():
            before = rd.count[k] + np.searchsorted(np.flatnonzero(cls == k + 1), f_lines)
            idx = np.where(negative, raw + np.repeat(before, face_n), idx)
            if (idx[negative] < 0).any():
                return None
        corners.append(np.where(present, idx, -1))
    return tuple(corners), face_n, f_lines


def _unit(normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    length = np.linalg.norm(normals, axis=1)
    ok = length > 0
    return (normals / np.where(ok, length, 1.0)[:, None]).astype(np.float32), ok


# --------------------------------------------------------------------------- slow path


class _Statements:
    """What one pass over a chunk's lines collects, before any number is converted."""

    def __init__(self) -> None:
        self.v: list[str] = []
        self.v_line: list[int] = []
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

    positions = attempt(_positions, st, rd.count[0], src)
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
    chunk = _Chunk(positions, uvs.astype(np.float32), normals, ok, corners,
                   np.asarray(st.f_n, dtype=np.int64), np.asarray(st.f_line, dtype=np.int64))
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
            if len(rest.split()) != 3:
                st.irregular.add("v")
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


def _positions(st: _Statements, before: int, src: str) -> np.ndarray:
    """(V, 3) float32 positions, all finite, else InputError naming the first bad vertex."""
    positions = _numbers(st.v, st.v_line, "v", 3, "v" not in st.irregular, src)
    positions32, i = float32_positions(positions)
    if i is not None:
        bad = next((t for t, x in zip(st.v[i].split(), positions32[i], strict=False)
                    if not np.isfinite(x)), st.v[i])
        raise InputError(
            f"vertex {before + i + 1} has a non-finite coordinate ({quote(bad)}); expected "
            "finite numbers within float32 range",
            src,
            f"line {st.v_line[i]}",
        )
    return positions32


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


def _line_of(error: InputError) -> int:
    where = error.where or ""
    return int(where.split()[1]) if where.startswith("line ") else 1 << 62


# --------------------------------------------------------------------------- the parts


def _check_at_end(rd: _Reader) -> None:
    """Indices past the last vertex and unknown materials; the first by line."""
    errors = []
    names = (("vertex", "v"), ("texture coordinate", "vt"), ("normal", "vn"))
    for k in range(3):
        for lines, values in rd.forward[k]:
            bad = values > rd.count[k]
            if bad.any():
                i = int(np.argmax(bad))
                what, keyword = names[k]
                errors.append(InputError(
                    f"{what} index {int(values[i])} in a face points past the {rd.count[k]} "
                    f'"{keyword}" lines defined',
                    rd.src,
                    f"line {int(lines[i])}",
                ))
                break
    for name, line in rd.usemtl:
        if name not in rd.libraries:
            known = ", ".join(quote(k) for k in rd.libraries) or "none (no mtllib read)"
            errors.append(InputError(
                f"unknown material {quote(name)} in usemtl; known materials: {known}",
                rd.src,
                f"line {line}",
            ))
            break
    if errors:
        raise min(errors, key=_line_of)
    if not rd.faces:
        raise InputError('no faces: expected at least one "f" line', rd.src)


@dataclass
class _Piece:
    """One chunk's triangles that are kept: (T, 3) v, vt, vn ids (vt, vn None where no
    corner gives one), and their faces."""

    ids: list[Any]
    face0: int  # the file's faces before the chunk's
    local: np.ndarray | None  # (T,) each triangle's face in the chunk; None: triangle i's is i
    slot: np.ndarray | None = None  # (T,) material slot, if the file has several

    def faces(self) -> np.ndarray:
        """(T,) int64 each triangle's face, counting from the file's first."""
        return self.face0 + (np.arange(len(self.ids[0])) if self.local is None else self.local)

    def face(self, t: int) -> int:
        return self.face0 + (t if self.local is None else int(self.local[t]))


def _triangles(corners: tuple, face_n: np.ndarray | int, face0: int) -> _Piece | None:
    """A chunk's faces fan-triangulated, triangles that repeat a vertex dropped."""
    face = None
    ids: list[Any]
    if isinstance(face_n, int):  # triangles: the corners are already rows of three
        ids = [None if c is None else c.reshape(-1, 3) for c in corners]
    else:
        # Fan triangulation: face (c0, c1, ..., c_{n-1}) -> (c0, c_j, c_{j+1}), j = 1..n-2.
        n = face_n.astype(np.int64)
        tris_per_face = n - 2
        face = np.repeat(np.arange(len(n)), tris_per_face)
        first_tri = np.cumsum(tris_per_face) - tris_per_face
        j = np.arange(len(face)) - first_tri[face] + 1
        c0 = (np.cumsum(n) - n)[face]
        rows = np.stack([c0, c0 + j, c0 + j + 1], axis=1)
        ids = [None if c is None else c[rows] for c in corners]
    tv = ids[0]
    keep = (tv[:, 0] != tv[:, 1]) & (tv[:, 1] != tv[:, 2]) & (tv[:, 0] != tv[:, 2])
    if not keep.all():
        ids = [None if t is None else t[keep] for t in ids]
        face = np.flatnonzero(keep) if face is None else face[keep]
    return _Piece(ids, face0, face) if len(ids[0]) else None


def _assemble(rd: _Reader) -> list[tuple[Mesh, Material | None, str]]:
    positions, uvs, normals, normal_ok = (
        rd.blocks[key].array(getattr(rd, key))
        for key in ("positions", "uvs", "normals", "normal_ok")
    )
    rd.blocks["corners"].blocks.clear()  # the pieces hold them now
    run_start = np.asarray([r[0] for r in rd.runs], dtype=np.int64)
    slot_of_run = np.asarray([r[1] for r in rd.runs], dtype=np.int64)
    several = len(set(slot_of_run.tolist())) > 1
    pieces = []
    first_of_slot: dict[int, tuple[int, int]] = {}  # slot: (its first triangle, its face)
    face0 = 0
    n_tris = 0
    for i in range(len(rd.corners)):
        corners, face_n = rd.corners[i], rd.face_n[i]
        rd.corners[i] = ()  # the piece replaces them
        piece = _triangles(corners, face_n, face0)
        del corners
        face0 += face_n if isinstance(face_n, int) else len(face_n)
        if piece is None:
            continue
        if several:
            piece.slot = slot_of_run[np.searchsorted(run_start, piece.faces(), "right") - 1]
            values, first = np.unique(piece.slot, return_index=True)
            for slot, t in zip(values.tolist(), first.tolist(), strict=True):
                first_of_slot.setdefault(slot, (n_tris + t, piece.face(t)))
        else:
            first_of_slot.setdefault(int(slot_of_run[0]), (0, piece.face(0)))
        n_tris += len(piece.ids[0])
        pieces.append(piece)
    if not pieces:
        raise InputError("no faces: every triangle repeats a vertex index", rd.src)

    parts = []
    for slot, (_, face) in sorted(first_of_slot.items(), key=lambda item: item[1]):
        material: Material | None = None
        if slot >= 0:
            material = rd.libraries[rd.usemtl[slot][0]]
            name = material.name
        else:
            name = rd.runs[int(np.searchsorted(run_start, face, "right")) - 1][2] or rd.path.stem
        part = pieces
        if several:
            part = []
            for p in pieces:
                sel = np.asarray(p.slot == slot)
                if sel.any():
                    part.append(_Piece([None if t is None else t[sel] for t in p.ids], 0, None))
        mesh = _part_mesh(part, positions, uvs, normals, normal_ok, consume=not several)
        parts.append((mesh, material, name))
    return parts


def _part_mesh(pieces: list[_Piece], positions, uvs, normals, normal_ok, consume: bool) -> Mesh:
    """One self-contained mesh from triangles' (v, vt, vn) ids: a vertex per distinct triple,
    in the order of the triples (v fastest, then vt, then vn), as np.unique orders them.
    With `consume`, each piece's ids are let go once read, so that the faces can take their
    memory."""
    use_vt = all(p.ids[1] is not None and bool((p.ids[1] >= 0).all()) for p in pieces)
    use_vn = all(p.ids[2] is not None and bool((p.ids[2] >= 0).all())
                 and bool(normal_ok[p.ids[2]].all()) for p in pieces)
    columns = [0] + [1] * use_vt + [2] * use_vn
    sizes = [max(len(a), 1) for a, k in ((positions, 0), (uvs, 1), (normals, 2)) if k in columns]
    scale = math.prod(sizes)
    n_corners = sum(p.ids[0].size for p in pieces)

    def key(p: _Piece) -> np.ndarray:
        out = p.ids[0].reshape(-1)
        step = sizes[0]
        for k, size in zip(columns[1:], sizes[1:], strict=True):
            out = out + p.ids[k].reshape(-1).astype(np.int64) * step
            step *= size
        return out

    faces = np.empty(n_corners, dtype=np.int32)
    ids: list[Any]
    if scale <= 8 * n_corners + (1 << 16):
        # Few possible keys: mark those used, in O(keys), where np.unique would sort.
        used = np.zeros(scale, dtype=bool)
        for p in pieces:
            used[key(p)] = True
        unique = None if len(columns) == 1 and used.all() else np.flatnonzero(used)
        rank = np.cumsum(used, dtype=np.int32) - 1
        del used
        o = 0
        for p in pieces:
            k = key(p)
            faces[o : o + len(k)] = rank[k]
            o += len(k)
            if consume:
                p.ids = [None, None, None]
        del rank
    elif scale < 2**62:
        unique, inverse = np.unique(np.concatenate([key(p) for p in pieces]), return_inverse=True)
        faces[:] = inverse
    else:  # no room in one int64: sort the rows instead
        rows = np.concatenate(
            [np.stack([p.ids[k].reshape(-1) for k in columns], 1) for p in pieces]
        )
        rows, inverse = np.unique(rows, axis=0, return_inverse=True)
        faces[:] = inverse.reshape(-1)
        unique = None
        ids = [rows[:, i] for i in range(rows.shape[1])]
    if scale < 2**62:
        if unique is None:
            ids = [None]  # every vertex, in order
        elif len(columns) == 1:
            ids = [unique]
        else:
            ids = []
            for size in sizes:
                ids.append(unique % size)
                unique = unique // size
    arrays = {
        "positions": positions if ids[0] is None else positions[ids[0]],
        "faces": faces.reshape(-1, 3),
        "normals": normals[ids[-1]] if use_vn else None,
        "uvs": uvs[ids[1]] if use_vt else None,
    }
    for a in arrays.values():
        if a is not None:
            a.flags.writeable = False  # no one else holds them: Mesh need not copy
    return Mesh(**arrays)
