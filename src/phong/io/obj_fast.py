"""The fast path of the OBJ reader (`phong.io.obj`): a chunk whose geometry lines all have
the plain forms exporters write ("v x y z", "vt u v", "vn x y z", "f a b c", "f a/b/c ...",
"f a//c ...", no comment after them, no continuation) parsed as bytes with NumPy
(`_fast_chunk`). Anything it does not expect makes it return None, and the chunk is read line
by line instead (`phong.io.obj._slow_chunk`), which names the line of each error; both give
the same arrays (tests/test_io_hostile.py compares them).
"""

from __future__ import annotations

import numpy as np

from phong.io._text import WHITESPACE, _strip_comment, line_starts, parse_numbers, tokens_per_line
from phong.io.obj_state import _FACE_WIDTH, _Chunk, _decode, _Reader, _unit, _vertex_colors
from phong.scene.mesh import float32_positions

_GEOMETRY = frozenset(("v", "vt", "vn", "f", "fo"))
# Bytes of a chunk the fast path leaves to the slow one: continuations, and line breaks other
# than LF and CRLF (str.splitlines' VT, FF, FS, GS, RS, NEL, LS, PS; lone CRs are counted).
_SLOW_BYTES = (b"\\", b"\x0b", b"\x0c", b"\x1c", b"\x1d", b"\x1e", b"\x85", b"\xe2\x80\xa8",
               b"\xe2\x80\xa9")
_FACE_BYTES = np.zeros(256, dtype=bool)
_FACE_BYTES[list(b"0123456789+-/ \t\r\n")] = True
_DIGIT = np.zeros(256, dtype=bool)
_DIGIT[list(b"0123456789")] = True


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
    colors = None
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
        if c == 1 and t == 6:  # "v x y z r g b"
            colors, bad = _vertex_colors(values[:, 3:], np.ones(len(values), bool))
            if bad is not None:
                return None  # the slow path names the line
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
    colored = None if colors is None else np.ones(len(colors), bool)
    return _Chunk(positions, vertices[1].astype(np.float32), normals, ok, corners, face_n,
                  line0 + face_lines, colors, colored)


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
