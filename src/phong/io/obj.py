"""Wavefront OBJ meshes, read by hand; the MTL material libraries they name are read by
`phong.io.mtl` (`read_mtl`, re-exported here).

Written here rather than taken from trimesh because trimesh's OBJ loader drops MTL fields
(Ni, illum, Tf, map options) and cannot say on which line a file is wrong.

The OBJ reader makes one Python pass over the lines, keeping each statement's text; the
numbers are then converted in bulk with NumPy, and only when a bulk conversion fails is
the block walked again line by line to name the offending line.

Notes
-----
Formats: "Object Files (.obj)" and "Material Library File (.mtl)", Wavefront Advanced
Visualizer manual, appendices B1 and B2 (as mirrored by Paul Bourke).
"""

from __future__ import annotations

import os
import re
import warnings
from pathlib import Path

import numpy as np

from phong.errors import InputError
from phong.io._text import _strip_comment, line_numbers, logical_lines, read_text
from phong.io.mtl import read_mtl
from phong.scene.materials import Material
from phong.scene.mesh import Mesh, float32_positions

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
_FACE_WIDTH = (1, 2, 2, 3)


class _Statements:
    """What one pass over an OBJ file's lines collects, before any number is converted."""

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
        self.f_state: list[int] = []  # index into states
        # (len(v), len(vt), len(vn), material slot, group name) in force at a face
        self.states: list[tuple[int, int, int, int, str]] = []
        self.usemtl: list[tuple[str, int]] = []  # (name, line) per material slot
        self.irregular: set[str] = set()  # "v", "vt", "vn" if some line has another count


def _scan(lines: list[str], numbers, src: str, obj_dir: Path, libraries: dict[str, Material]):
    st = _Statements()
    v, v_line, vt, vt_line, vn, vn_line = st.v, st.v_line, st.vt, st.vt_line, st.vn, st.vn_line
    f_text, f_n, f_kind, f_line, f_state = st.f_text, st.f_n, st.f_kind, st.f_line, st.f_state
    slots: dict[str, int] = {}
    material = -1
    group = ""
    dirty = True
    for line_no, line in zip(numbers, lines, strict=True):
        if "#" in line:
            line = _strip_comment(line)
        parts = line.split(None, 1)
        if not parts:
            continue
        kw = parts[0]
        if kw == "v":
            rest = parts[1] if len(parts) > 1 else ""
            if len(rest.split()) != 3:
                st.irregular.add("v")
            v.append(rest)
            v_line.append(line_no)
            dirty = True
        elif kw == "f" or kw == "fo":
            tokens = parts[1].split() if len(parts) > 1 else []
            n = len(tokens)
            if n < 3:
                got = parts[1].strip() if len(parts) > 1 else ""
                raise InputError(
                    f'expected at least 3 vertices after "{kw}", got {n} ("{got}")',
                    src,
                    f"line {line_no}",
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
            f_text[kind].append(parts[1])
            f_n.append(n)
            f_kind.append(kind)
            f_line.append(line_no)
            if dirty:
                st.states.append((len(v), len(vt), len(vn), material, group))
                dirty = False
            f_state.append(len(st.states) - 1)
        elif kw == "vt":
            rest = parts[1] if len(parts) > 1 else ""
            if len(rest.split()) != 2:
                st.irregular.add("vt")
            vt.append(rest)
            vt_line.append(line_no)
            dirty = True
        elif kw == "vn":
            rest = parts[1] if len(parts) > 1 else ""
            if len(rest.split()) != 3:
                st.irregular.add("vn")
            vn.append(rest)
            vn_line.append(line_no)
            dirty = True
        elif kw == "usemtl":
            name = parts[1].strip() if len(parts) > 1 else ""
            if not name:
                raise InputError('expected a material name after "usemtl"', src, f"line {line_no}")
            if name not in slots:
                slots[name] = len(st.usemtl)
                st.usemtl.append((name, line_no))
            material = slots[name]
            dirty = True
        elif kw == "mtllib":
            _read_libraries(parts[1] if len(parts) > 1 else "", obj_dir, src, line_no, libraries)
        elif kw in ("o", "g"):
            group = parts[1].strip() if len(parts) > 1 else ""
            dirty = True
        elif kw in _IGNORED_OBJ:
            pass
        else:
            raise InputError(
                f'unknown OBJ statement "{kw}"; expected v, vt, vn, f, usemtl, mtllib, o, g, s, '
                "l, p or a free-form statement",
                src,
                f"line {line_no}",
            )
    return st


def _read_libraries(rest: str, obj_dir: Path, src: str, line: int, out: dict[str, Material]):
    rest = rest.strip()
    if not rest:
        raise InputError('expected a file name after "mtllib"', src, f"line {line}")
    # One name with spaces, if such a file exists; else white-space separated names.
    names = [rest] if (obj_dir / rest).is_file() else rest.split()
    for name in names:
        path = obj_dir / name
        if not path.is_file():
            raise InputError(
                f'material library not found: {os.path.abspath(path)} (mtllib "{name}")',
                src,
                f"line {line}",
            )
        out.update(read_mtl(path))


def _parse_block(text: str, dtype: type) -> np.ndarray | None:
    """All the white-space separated numbers of `text`, or None if one does not parse."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", DeprecationWarning)  # NumPy 1.x: warns, stops early
        try:
            return np.fromstring(text, dtype=dtype, sep=" ")
        except (ValueError, DeprecationWarning):
            return None


def _numbers(
    texts: list[str], lines: list[int], keyword: str, width: int, regular: bool, src: str
) -> np.ndarray:
    """(N, width) float64 from N statements' texts, in one conversion when each has `width`."""
    if not texts:
        return np.zeros((0, width))
    try:
        if not regular:
            raise ValueError(keyword)
        flat = _parse_block(" ".join(texts), np.float64)
        if flat is not None and flat.size == width * len(texts):
            out = flat.reshape(-1, width)
            if np.isfinite(out).all() or keyword == "v":  # "v" names its bad vertex later
                return out
    except ValueError:
        pass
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


def _face_indices(st: _Statements, src: str) -> tuple[np.ndarray, np.ndarray]:
    """Raw (C, 3) int64 corner indices (v, vt, vn; 0 where absent) and face offsets."""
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
            values = _parse_block(block if k == 0 else block.replace("/", " "), np.int64)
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
    return raw, offsets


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
                    f'first ("{tokens[0]}"), got "{t}"'
                )
            else:
                msg = f'expected vertex indices after "f" (v, v/vt, v//vn or v/vt/vn), got "{t}"'
            return InputError(msg, src, f"line {line}")
    return InputError(f"could not read the faces written as {_FACE_FORMS[k]}", src)  # unreachable


def _resolve(
    raw: np.ndarray,
    present: np.ndarray,
    defined_before: np.ndarray,
    total: int,
    what: str,
    keyword: str,
    st: _Statements,
    corner_face: np.ndarray,
    src: str,
) -> np.ndarray:
    """1-based or negative (relative) OBJ indices to 0-based ones; -1 where absent."""
    idx = np.where(raw > 0, raw - 1, raw + defined_before)
    bad = present & ((raw == 0) | (idx < 0) | (idx >= total))
    if bad.any():
        c = int(np.argmax(bad))
        line = st.f_line[int(corner_face[c])]
        value = int(raw[c])
        if value == 0:
            msg = f"{what} index 0 in a face; OBJ indices start at 1 (negative ones count back)"
        elif value < 0:
            msg = (
                f"{what} index {value} in a face points before the first {what}: only "
                f'{int(defined_before[c])} "{keyword}" lines precede it'
            )
        else:
            msg = (
                f'{what} index {value} in a face points past the {total} "{keyword}" lines defined'
            )
        raise InputError(msg, src, f"line {line}")
    return np.where(present, idx, -1)


def _line_of(error: InputError) -> int:
    where = error.where or ""
    return int(where.split()[1]) if where.startswith("line ") else 1 << 62


def _check_materials(st: _Statements, libraries: dict[str, Material], src: str) -> None:
    for name, line in st.usemtl:
        if name not in libraries:
            known = ", ".join(f'"{k}"' for k in libraries) or "none (no mtllib read)"
            raise InputError(
                f'unknown material "{name}" in usemtl; known materials: {known}',
                src,
                f"line {line}",
            )


def _positions(st: _Statements, src: str) -> np.ndarray:
    """(V, 3) float32 positions, all finite, else InputError naming the first bad vertex."""
    positions = _numbers(st.v, st.v_line, "v", 3, "v" not in st.irregular, src)
    positions32, i = float32_positions(positions)
    if i is not None:
        raise InputError(
            f"vertex {i + 1} has a non-finite coordinate ({st.v[i].strip()}); expected finite "
            "numbers within float32 range",
            src,
            f"line {st.v_line[i]}",
        )
    return positions32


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
    """
    src = str(path)
    lines, numbers = logical_lines(read_text(path))
    libraries: dict[str, Material] = {}
    st = _scan(lines, numbers, src, path.parent, libraries)

    # The checks below look at whole arrays; collect their errors to report the first line.
    errors: list[InputError] = []

    def attempt(function, *args):
        try:
            return function(*args)
        except InputError as e:
            errors.append(e)
            return None

    attempt(_check_materials, st, libraries, src)
    positions = attempt(_positions, st, src)
    uvs = attempt(_numbers, st.vt, st.vt_line, "vt", 2, "vt" not in st.irregular, src)
    normals = attempt(_numbers, st.vn, st.vn_line, "vn", 3, "vn" not in st.irregular, src)
    indices = attempt(_face_indices, st, src) if st.f_n else None
    if indices is not None:
        raw, offsets = indices
        n = np.diff(offsets)
        face_state = np.asarray(st.f_state, dtype=np.int64)
        states = np.asarray([s[:4] for s in st.states], dtype=np.int64).reshape(-1, 4)
        corner_face = np.repeat(np.arange(len(n)), n)
        corner_state = states[face_state[corner_face]]
        kind = np.asarray(st.f_kind, dtype=np.int8)[corner_face]
        present = (np.ones(len(raw), bool), (kind == 1) | (kind == 3), kind >= 2)
        names = (("vertex", "v"), ("texture coordinate", "vt"), ("normal", "vn"))
        totals = (len(st.v), len(st.vt), len(st.vn))
        v, vt, vn = (
            attempt(_resolve, raw[:, i], present[i], corner_state[:, i], totals[i], *names[i],
                    st, corner_face, src)
            for i in range(3)
        )  # fmt: skip
    if errors:
        raise min(errors, key=_line_of)
    if not st.f_n:
        raise InputError('no faces: expected at least one "f" line', src)
    uvs = uvs.astype(np.float32)
    length = np.linalg.norm(normals, axis=1)
    normal_ok = length > 0
    normals = (normals / np.where(normal_ok, length, 1.0)[:, None]).astype(np.float32)

    # Fan triangulation: face (c0, c1, ..., c_{n-1}) -> (c0, c_j, c_{j+1}), j = 1..n-2.
    tris_per_face = n - 2
    tri_face = np.repeat(np.arange(len(n)), tris_per_face)
    first_tri = np.cumsum(tris_per_face) - tris_per_face
    j = np.arange(len(tri_face)) - first_tri[tri_face] + 1
    c0 = offsets[:-1][tri_face]
    corners = np.stack([c0, c0 + j, c0 + j + 1], axis=1)
    tv = v[corners]
    keep = (tv[:, 0] != tv[:, 1]) & (tv[:, 1] != tv[:, 2]) & (tv[:, 0] != tv[:, 2])
    corners, tri_face = corners[keep], tri_face[keep]
    if len(corners) == 0:
        raise InputError("no faces: every triangle repeats a vertex index", src)

    tri_slot = states[face_state[tri_face], 3]
    slots, first = np.unique(tri_slot, return_index=True)
    parts = []
    for slot in slots[np.argsort(first)]:
        part_corners = corners[tri_slot == slot]
        first_face = int(tri_face[np.argmax(tri_slot == slot)])
        if slot >= 0:
            material = libraries[st.usemtl[slot][0]]
            name = material.name
        else:
            material = None
            name = st.states[int(face_state[first_face])][4] or path.stem
        parts.append(
            (
                _part_mesh(part_corners, v, vt, vn, positions, uvs, normals, normal_ok),
                material,
                name,
            )
        )
    return parts


def _part_mesh(corners, v, vt, vn, positions, uvs, normals, normal_ok) -> Mesh:
    """One self-contained mesh from (T, 3) corner ids: a vertex per distinct index triple."""
    flat = corners.reshape(-1)
    pv, pvt, pvn = v[flat], vt[flat], vn[flat]
    use_vt = bool((pvt >= 0).all())
    use_vn = bool((pvn >= 0).all()) and bool(normal_ok[pvn].all())
    key = pv.copy()
    scale = max(len(positions), 1)
    for use, ids, count in ((use_vt, pvt, len(uvs)), (use_vn, pvn, len(normals))):
        if use:
            if scale * max(count, 1) >= 2**62:  # no room in one int64: sort the rows instead
                key = None
                break
            key = key + ids * scale
            scale *= max(count, 1)
    if key is None:
        cols = [pv] + ([pvt] if use_vt else []) + ([pvn] if use_vn else [])
        _, first, inverse = np.unique(
            np.stack(cols, 1), axis=0, return_index=True, return_inverse=True
        )
    else:
        _, first, inverse = np.unique(key, return_index=True, return_inverse=True)
    return Mesh(
        positions=np.ascontiguousarray(positions[pv[first]]),
        faces=inverse.reshape(-1, 3).astype(np.int32),
        normals=np.ascontiguousarray(normals[pvn[first]]) if use_vn else None,
        uvs=np.ascontiguousarray(uvs[pvt[first]]) if use_vt else None,
    )
