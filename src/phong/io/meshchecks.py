"""Checks of STL, PLY, OFF, glTF and GLB files made before trimesh reads them
(`check_file`, called by `phong.io.meshfiles.load_mesh_file`).

trimesh reads what it is given as best it can: a truncated binary STL it retries as text,
a PLY face list longer than its line it pads from the next, an OFF with fewer faces than
its header declares it loads. So these checks find truncation and a header that disagrees
with the body (counts of triangles, rows, vertices and faces, list lengths, chunk and
buffer lengths; for glTF, that its JSON parses and its buffers exist and are as long as it
says), and the error says what is missing: the real cause, where trimesh would fail later
with another or read a different mesh. Messages quote at most a token of the file.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from phong.errors import InputError
from phong.io._text import Rows, parse_numbers, quote


def check_file(path: Path, ext: str) -> dict | None:
    """InputError unless the STL, PLY, OFF, glTF or GLB file holds what its header says.

    Returns the glTF's JSON tree (a .gltf's text, a .glb's JSON chunk), which the loader
    reads the materials from; None for the other formats."""
    src = str(path)
    try:
        if ext == ".stl":
            _check_stl(path, src)
            return None
        data = path.read_bytes()
    except OSError as e:
        raise InputError(f"cannot read file: {e.strerror or e}", source=src) from None
    checks = {".ply": _check_ply, ".off": _check_off, ".gltf": _check_gltf, ".glb": _check_glb}
    tree = checks[ext](data, path, src)
    return tree if isinstance(tree, dict) else None


def _check_stl(path: Path, src: str) -> None:
    """Binary STL: an 80-byte header, a uint32 triangle count, 50 bytes per triangle. ASCII
    STL: "solid", per triangle "facet normal", "outer loop", three "vertex", "endloop",
    "endfacet", then "endsolid". A file is taken as ASCII if it starts with "solid" and has
    no NUL byte in its first 4 kB (a binary header may start with "solid" too)."""
    size = path.stat().st_size
    with path.open("rb") as f:
        head = f.read(4096)
    count = int(np.frombuffer(head, "<u4", 1, 80)[0]) if size >= 84 else -1
    if count >= 0 and 84 + 50 * count == size:
        return  # binary, as long as its header says
    if head.lstrip()[:5].lower() == b"solid" and b"\x00" not in head:
        text = path.read_bytes().lower()
        n = {k: text.count(k) for k in (b"endsolid", b"facet", b"endfacet", b"vertex",
                                         b"endloop")}
        begun, ended = n[b"facet"] - n[b"endfacet"], n[b"endfacet"]
        if n[b"endsolid"] == 0 or begun != ended or n[b"endloop"] != ended:
            raise InputError(
                f'ASCII STL truncated: {begun} "facet" begun, {ended} ended, '
                f'{n[b"endsolid"] or "no"} "endsolid"',
                source=src,
            )
        if n[b"vertex"] != 3 * begun:
            raise InputError(f'ASCII STL has {n[b"vertex"]} "vertex" lines for {begun} facets; '
                             "expected 3 per facet", source=src)
        return
    if count < 0:
        raise InputError(f"binary STL of {size} bytes; expected at least 84 (an 80-byte header "
                         "and a triangle count)", source=src)
    whole, rest = divmod(size - 84, 50)
    raise InputError(
        f"binary STL header declares {count} triangles, file holds {whole}"
        f"{' and part of one more' if rest else ''} ({size} bytes; expected 84 + 50 x "
        f"{count} = {84 + 50 * count}){': truncated' if size < 84 + 50 * count else ''}",
        source=src,
    )


_PLY_TYPES = {
    "char": "i1", "uchar": "u1", "short": "i2", "ushort": "u2", "int": "i4", "uint": "u4",
    "float": "f4", "double": "f8", "int8": "i1", "uint8": "u1", "int16": "i2", "uint16": "u2",
    "int32": "i4", "uint32": "u4", "int64": "i8", "uint64": "u8", "float16": "f2",
    "float32": "f4", "float64": "f8",
}  # the names trimesh reads


@dataclass
class _PlyElement:
    name: str
    count: int
    # (name, type) for a scalar, (name, count type, item type) for a list
    properties: list[tuple[str, ...]]


def _ply_header(data: bytes, src: str) -> tuple[str, list[_PlyElement], int, int]:
    """(format, elements, offset of the body, the body's first line number)."""
    if not data.startswith(b"ply") or data[3:4] not in (b"\n", b"\r"):
        raise InputError('not a PLY file: its first line is not "ply"', source=src)
    end = data.find(b"end_header")
    if end < 0:
        raise InputError('PLY header has no "end_header" line: truncated, or not PLY',
                         source=src)
    eol = data.find(b"\n", end)
    body = len(data) if eol < 0 else eol + 1
    lines = data[:body].decode("latin-1").splitlines()
    fmt = ""
    elements: list[_PlyElement] = []
    for number, line in enumerate(lines[1:], 2):
        words = line.split()
        where = f"line {number}"
        if not words or words[0] in ("comment", "obj_info"):
            continue
        if words[0] == "end_header":
            break
        if words[0] == "format":
            fmt = words[1] if len(words) > 1 else ""
            if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
                raise InputError("expected ascii, binary_little_endian or binary_big_endian "
                                 f'after "format", got {quote(fmt)}', src, where)
        elif words[0] == "element":
            if len(words) != 3 or not words[2].isdigit():
                raise InputError('expected "element <name> <count>"', src, where)
            elements.append(_PlyElement(words[1], int(words[2]), []))
        elif words[0] == "property":
            if not elements:
                raise InputError('"property" before any "element"', src, where)
            is_list = words[1:2] == ["list"]
            types = words[2:4] if is_list else words[1:2]
            bad = [t for t in types if t not in _PLY_TYPES]
            if len(words) != (5 if is_list else 3) or bad:
                got = f", got type {quote(bad[0])}" if bad else ""
                raise InputError('expected "property <type> <name>" or "property list '
                                 f'<count type> <item type> <name>"{got}', src, where)
            elements[-1].properties.append((words[-1], *types))
        else:
            raise InputError(f"unknown PLY header line {quote(words[0])}; expected format, "
                             "element, property, comment or end_header", src, where)
    if not fmt:
        raise InputError('PLY header has no "format" line', source=src)
    return fmt, elements, body, len(lines) + 1


def _check_ply(data: bytes, path: Path, src: str) -> None:
    fmt, elements, body, first_line = _ply_header(data, src)
    if fmt == "ascii":
        _check_ascii_ply(data[body:], elements, first_line, src)
    else:
        _check_binary_ply(data[body:], elements, "<" if "little" in fmt else ">", src)


def _declared(elements: list[_PlyElement], held: int | None = None) -> str:
    """"header declares 4 vertex and 2 face rows", and what `held` rows of them hold."""
    declared = " and ".join(f"{e.count} {e.name}" for e in elements)
    if held is None:
        return f"header declares {declared} rows"
    holds = []
    for e in elements:
        holds.append(str(min(e.count, held)))
        held = max(held - e.count, 0)
    return f"header declares {declared} rows, the body holds {' and '.join(holds)}"


def _check_ascii_ply(body: bytes, elements: list[_PlyElement], first_line: int, src: str):
    """One row per line, as trimesh reads them, its list counts matching its values."""
    rows = Rows(body)
    n_lines = len(rows.starts) if body else 0
    row = 0
    for e in elements:
        if row + e.count > n_lines:
            raise InputError(f"ASCII PLY truncated: {_declared(elements, n_lines)}",
                             source=src)
        tokens = rows.tokens[row : row + e.count]
        lists = [i for i, prop in enumerate(e.properties) if len(prop) == 3]
        if lists and e.count:
            values = _row_values(rows, row, row + e.count, first_line, src)
            start = np.cumsum(tokens) - tokens
            if lists == [len(e.properties) - 1]:  # "property list uchar int vertex_indices"
                k = lists[0]
                declared = values[np.minimum(start + k, max(len(values) - 1, 0))]
                expected = np.where(tokens > k, k + 1 + declared, k + 1)
            else:
                expected = np.asarray([_list_row_length(values[o : o + t], e.properties)
                                       for o, t in zip(start.tolist(), tokens.tolist(),
                                                       strict=True)])
        else:
            expected = np.full(e.count, len(e.properties))
        bad = np.flatnonzero(tokens != expected)
        if len(bad):
            i = int(bad[0])
            have, want = int(tokens[i]), int(expected[i])
            if lists == [len(e.properties) - 1] and have > lists[0]:
                k = lists[0]
                msg = (f"{e.name} {i} (counting from 0) declares {want - k - 1} items in its "
                       f'list "{e.properties[k][0]}", its line gives {have - k - 1}')
            else:
                msg = (f"{e.name} {i} (counting from 0) has {have} values on its line; its "
                       f"properties{' and list counts' if lists else ''} declare {want}")
            raise InputError(msg, src, f"line {first_line + row + i}")
        row += e.count


def _row_values(rows: Rows, first: int, stop: int, first_line: int, src: str) -> np.ndarray:
    """All the numbers on lines first .. stop - 1, or InputError naming the first non-number."""
    values = parse_numbers(rows.text(first, stop), np.float64)
    if values is not None:
        return values
    for i in range(first, stop):
        for token in rows.line(i).split():
            try:
                float(token)
            except ValueError:
                raise InputError(f"expected numbers, got {quote(token)}", src,
                                 f"line {first_line + i}") from None
    raise AssertionError("unreachable")


def _list_row_length(values: np.ndarray, properties: list[tuple[str, ...]]) -> int:
    """The values a row of these properties holds, reading its list counts from `values`."""
    i = 0
    for prop in properties:
        if len(prop) == 3:
            i += 1 + (int(values[i]) if i < len(values) else 0)
        else:
            i += 1
    return i


def _check_binary_ply(body: bytes, elements: list[_PlyElement], order: str, src: str):
    """The body as long as the header declares. A list's length is read from the first row
    (as trimesh does: it reads lists of one length only) and checked on every row."""
    offset = 0
    for e in elements:
        sizes, lists = [], []
        row = 0
        for prop in e.properties:
            if len(prop) == 2:
                row += np.dtype(_PLY_TYPES[prop[1]]).itemsize
                continue
            count_type = np.dtype(order + _PLY_TYPES[prop[1]])
            if e.count and offset + row + count_type.itemsize > len(body):
                raise InputError(f"binary PLY truncated: {_declared(elements)}; the body ends "
                                 f"in the first {e.name} row", source=src)
            n = int(np.frombuffer(body, count_type, 1, offset + row)[0]) if e.count else 0
            lists.append((row, count_type, n, prop[0]))
            row += count_type.itemsize + n * np.dtype(_PLY_TYPES[prop[2]]).itemsize
        sizes.append(row)
        need = offset + e.count * row
        if need > len(body):
            before = sum(x.count for x in elements[: elements.index(e)])
            held = before + (len(body) - offset) // row
            raise InputError(
                f"binary PLY truncated: {_declared(elements, held)} ({e.name} rows of {row} "
                f"bytes: {need} bytes expected, {len(body)} held)",
                source=src,
            )
        for at, count_type, n, name in lists:
            counts = np.ndarray((e.count,), count_type, body, offset + at, (row,))
            other = np.flatnonzero(counts != n)
            if len(other):
                i = int(other[0])
                raise InputError(
                    f"binary PLY {e.name} {i} (counting from 0) has {int(counts[i])} items in "
                    f'"{name}", {e.name} 0 has {n}: lists of different lengths are not '
                    "supported in binary PLY",
                    source=src,
                )
        offset = need
    if offset != len(body):
        raise InputError(f"binary PLY has {len(body) - offset} bytes more than its "
                         f"{_declared(elements)} hold", source=src)


def _check_off(data: bytes, path: Path, src: str) -> None:
    """"OFF" (or "COFF"), "V F E", V lines of x y z [colour], F lines of n i1 .. in [colour];
    '#' starts a comment."""
    rows = Rows(data, comments=True)
    lines = np.flatnonzero(rows.tokens > 0)  # blank and comment lines apart
    if len(lines) == 0 or rows.line(int(lines[0])).split()[0].upper() not in ("OFF", "COFF"):
        raise InputError('not an OFF file: its first line is not "OFF" or "COFF"', source=src)
    head = rows.line(int(lines[0])).split()[1:]
    at = 1
    if len(head) < 3:  # the counts on their own line
        if len(lines) < 2:
            raise InputError("OFF file truncated: no vertex, face and edge counts", source=src)
        head, at = rows.line(int(lines[1])).split(), 2
    if head[:1] == ["BINARY"]:
        raise InputError("binary OFF is not supported; expected text", source=src)
    if len(head) < 2 or not all(t.isdigit() for t in head[:3]):
        raise InputError("expected the vertex, face and edge counts (whole numbers) after OFF",
                         src, f"line {int(lines[at - 1]) + 1}")
    nv, nf = int(head[0]), int(head[1])
    body = lines[at:]
    if len(body) < nv + nf:
        held_v = min(len(body), nv)
        held_f = max(len(body) - nv, 0)
        what = f"{nf} faces, file holds {held_f}" if held_v == nv else \
            f"{nv} vertices, file holds {held_v}"
        raise InputError(f"OFF header declares {what}: truncated", source=src)
    short = np.flatnonzero(rows.tokens[body[:nv]] < 3)
    if len(short):
        i = int(short[0])
        raise InputError(f"OFF vertex {i} (counting from 0) has {int(rows.tokens[body[i]])} "
                         "numbers; expected x y z", src, f"line {int(body[i]) + 1}")
    faces = body[nv : nv + nf]
    if nf:
        tokens = rows.tokens[faces]
        # the lines between hold no tokens (blank, or comments blanked)
        values = _row_values(rows, int(faces[0]), int(faces[-1]) + 1, 1, src)
        n = values[np.cumsum(tokens) - tokens]
        bad = np.flatnonzero((n < 3) | (n != np.round(n)) | (tokens < n + 1))
        if len(bad):
            i = int(bad[0])
            got = int(tokens[i]) - 1
            raise InputError(f"OFF face {i} (counting from 0) declares {n[i]:g} vertices, gives "
                             f"{got}; expected at least 3", src, f"line {int(faces[i]) + 1}")


_GLTF_COMPONENT = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
_GLTF_TYPE = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}


def _json(text: bytes, src: str, what: str) -> dict:
    try:
        tree = json.loads(text.decode("utf-8-sig"))
    except UnicodeDecodeError:
        raise InputError(f"{what} is not UTF-8 text", source=src) from None
    except json.JSONDecodeError as e:  # its message names no content, only the place
        raise InputError(f"{what} is not valid JSON: {e.msg} at line {e.lineno} column "
                         f"{e.colno}", source=src) from None
    if not isinstance(tree, dict):
        raise InputError(f"{what} is not a JSON object", source=src)
    return tree


def _check_gltf(data: bytes, path: Path, src: str) -> dict:
    """The JSON parses; each buffer's file exists and holds its byteLength."""
    from urllib.parse import unquote

    tree = _json(data, src, "glTF")
    lengths = []
    for i, buffer in enumerate(_list(tree, "buffers", src)):
        uri = buffer.get("uri") if isinstance(buffer, dict) else None
        length = _count(buffer, "byteLength", f"buffers[{i}]", src)
        if not isinstance(uri, str):
            raise InputError("expected a uri (a file name or data: URI)", src,
                             f"key buffers[{i}].uri")
        if not uri.startswith("data:"):
            file = path.parent / unquote(uri)
            shown = f"{os.path.abspath(file)} (uri {quote(uri, 200)})"
            if not file.resolve().is_relative_to(path.parent.resolve()):
                # as trimesh's resolver refuses it, and a glTF should not read other files
                raise InputError(f"buffer file outside the glTF's folder: {shown}", src,
                                 f"key buffers[{i}].uri")
            if not file.is_file():
                state = "is a directory" if file.is_dir() else "not found"
                raise InputError(f"buffer file {state}: {shown}", src, f"key buffers[{i}].uri")
            held = file.stat().st_size
            if held < length:
                raise InputError(f"buffer declares {length} bytes, its file holds {held}: "
                                 f"{shown}", src, f"key buffers[{i}].byteLength")
        lengths.append(length)
    _check_views(tree, lengths, src)
    return tree


def _check_glb(data: bytes, path: Path, src: str) -> dict:
    """GLB 2: a 12-byte header (magic "glTF", version 2, length), a JSON chunk, an optional
    BIN chunk; each chunk an 8-byte header (length, type) and its bytes."""
    size = len(data)
    if size < 20 or data[:4] != b"glTF":
        raise InputError('not a GLB file: it does not start with "glTF" and a 12-byte header',
                         source=src)
    version, length = (int(x) for x in np.frombuffer(data, "<u4", 2, 4))
    if version != 2:
        raise InputError(f"GLB version {version}; expected 2", source=src)
    if length > size:
        raise InputError(f"GLB header declares {length} bytes, file holds {size}: truncated",
                         source=src)
    chunks: list[tuple[int, bytes]] = []
    at = 12
    while at + 8 <= length:
        n, kind = (int(x) for x in np.frombuffer(data, "<u4", 2, at))
        if at + 8 + n > length:
            raise InputError(f"GLB chunk {len(chunks)} at byte {at} declares {n} bytes, the "
                             f"file holds {length - at - 8} after its header: truncated",
                             source=src)
        chunks.append((kind, data[at + 8 : at + 8 + n]))
        at += 8 + n
    if not chunks or chunks[0][0] != 0x4E4F534A:  # "JSON"
        raise InputError("GLB has no JSON chunk first", source=src)
    tree = _json(chunks[0][1], src, "GLB JSON chunk")
    binary = [c for kind, c in chunks[1:] if kind == 0x004E4942]  # "BIN\0"
    lengths = []
    for i, buffer in enumerate(_list(tree, "buffers", src)):
        length = _count(buffer, "byteLength", f"buffers[{i}]", src)
        if i == 0 and "uri" not in buffer:
            held = len(binary[0]) if binary else 0
            if held < length:
                raise InputError(f"buffer declares {length} bytes, the BIN chunk holds {held}",
                                 src, "key buffers[0].byteLength")
        lengths.append(length)
    _check_views(tree, lengths, src)
    return tree


def _list(tree: dict, key: str, src: str) -> list:
    value = tree.get(key, [])
    if not isinstance(value, list) or not all(isinstance(v, dict) for v in value):
        raise InputError("expected a list of objects", src, f"key {key}")
    return value


def _count(item: dict, key: str, where: str, src: str, default: int | None = None) -> int:
    value = item.get(key, default)
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise InputError(f"expected a whole number >= 0, got {quote(str(value))}", src,
                         f"key {where}.{key}")
    return value


def _check_views(tree: dict, buffers: list[int], src: str) -> None:
    """bufferViews inside their buffers, accessors inside their bufferViews."""
    views = _list(tree, "bufferViews", src)
    for i, view in enumerate(views):
        b = _count(view, "buffer", f"bufferViews[{i}]", src)
        if b >= len(buffers):
            raise InputError(f"buffer {b} does not exist ({len(buffers)} buffers)", src,
                             f"key bufferViews[{i}].buffer")
        end = _count(view, "byteOffset", f"bufferViews[{i}]", src, 0) + \
            _count(view, "byteLength", f"bufferViews[{i}]", src)
        if end > buffers[b]:
            raise InputError(f"bufferView ends at byte {end}, past the {buffers[b]} bytes of "
                             f"buffer {b}", src, f"key bufferViews[{i}]")
    for i, accessor in enumerate(_list(tree, "accessors", src)):
        where = f"accessors[{i}]"
        count = _count(accessor, "count", where, src)
        component = _GLTF_COMPONENT.get(accessor.get("componentType", 0))
        width = _GLTF_TYPE.get(accessor.get("type", ""))
        if component is None or width is None:
            raise InputError("expected a componentType of 5120..5126 and a type of SCALAR, "
                             "VEC2..4 or MAT2..4", src, f"key {where}")
        if "bufferView" not in accessor or count == 0:
            continue
        v = _count(accessor, "bufferView", where, src)
        if v >= len(views):
            raise InputError(f"bufferView {v} does not exist ({len(views)} bufferViews)", src,
                             f"key {where}.bufferView")
        stride = views[v].get("byteStride", component * width)
        need = _count(accessor, "byteOffset", where, src, 0) + \
            (count - 1) * (stride if isinstance(stride, int) else 0) + component * width
        if need > views[v]["byteLength"]:
            raise InputError(f"accessor of {count} x {width} values needs {need} bytes, "
                             f"bufferView {v} holds {views[v]['byteLength']}", src,
                             f"key {where}")
