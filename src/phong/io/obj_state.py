"""The state of an OBJ read, shared by the reader (`phong.io.obj`), its fast path
(`phong.io.obj_fast`) and the assembly of parts (`phong.io.obj_parts`): what one chunk of
the file adds (`_Chunk`), the arrays kept from chunk to chunk (`_Blocks`), and what the
chunks read so far add up to with the statements' state between them (`_Reader`); with the
face vertex forms both paths parse and the small helpers they share.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from phong.errors import InputError
from phong.io._text import quote
from phong.io.mtl import read_library_names
from phong.scene.materials import Material

# Statements a polygon renderer may skip without changing what it draws: names, smoothing
# groups, points, lines, and the free-form curve/surface statements.
_IGNORED_OBJ = frozenset(
    "o g s mg l p vp cstype deg bmat step curv curv2 surf parm trim hole scrv sp end con "
    "bevel c_interp d_interp lod shadow_obj trace_obj ctech stech maplib usemap csh".split()
)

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
    # (V, 3) float32 colours in [0, 1] of "v x y z r g b" lines, 1 (white) on the others, and
    # (V,) bool which vertices have one; both None where no vertex of the chunk has
    colors: np.ndarray | None = None
    colored: np.ndarray | None = None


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
            "colors": _Blocks(np.float32, 3),
            "colored": _Blocks(np.bool_, 0),
        }
        # (first vertex, colours, which have one) per chunk with a coloured vertex
        self.colors: list[tuple[int, np.ndarray, np.ndarray]] = []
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
        if chunk.colors is not None and chunk.colored is not None:
            self.colors.append((self.count[0], self.blocks["colors"].keep(chunk.colors),
                                self.blocks["colored"].keep(chunk.colored)))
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


def _decode(data: bytes) -> str:
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return data.decode("latin-1")


def _vertex_colors(rgb: np.ndarray, colored: np.ndarray) -> tuple[np.ndarray, int | None]:
    """(rgb as float32 with white where `colored` is False, index of the first coloured
    vertex whose colour is not finite in [0, 1], or None)."""
    colors = np.where(colored[:, None], rgb, 1.0).astype(np.float32)
    ok = ((colors >= 0) & (colors <= 1)).all(axis=1)  # False for NaN
    return colors, (None if ok.all() else int(np.argmin(ok)))


def _unit(normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    length = np.linalg.norm(normals, axis=1)
    ok = length > 0
    return (normals / np.where(ok, length, 1.0)[:, None]).astype(np.float32), ok


def _line_of(error: InputError) -> int:
    where = error.where or ""
    return int(where.split()[1]) if where.startswith("line ") else 1 << 62
