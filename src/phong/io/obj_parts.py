"""The end of an OBJ read (`phong.io.obj`): the checks that need the whole file (indices
past the last vertex, unknown materials, no faces; `_check_at_end`), then the assembly of
the chunks' faces into one self-contained mesh per material used (`_assemble`): polygons
fan-triangulated, triangles that repeat a vertex dropped, a vertex per distinct (v, vt, vn)
triple.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np

from phong.errors import InputError, PhongWarning
from phong.io._text import quote
from phong.io.obj_state import _line_of, _Reader
from phong.scene.materials import Material
from phong.scene.mesh import Mesh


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
    colors = colored = None
    if rd.colors:  # white where a "v" line gives no colour
        colors = np.ones((len(positions), 3), dtype=np.float32)
        colored = np.zeros(len(positions), dtype=bool)
        for first, c, m in rd.colors:
            colors[first : first + len(c)] = c
            colored[first : first + len(c)] = m
        rd.colors.clear()
        rd.blocks["colors"].blocks.clear()
        rd.blocks["colored"].blocks.clear()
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
            values, firsts = np.unique(piece.slot, return_index=True)
            for slot, t in zip(values.tolist(), firsts.tolist(), strict=True):
                first_of_slot.setdefault(slot, (n_tris + t, piece.face(t)))
        else:
            first_of_slot.setdefault(int(slot_of_run[0]), (0, piece.face(0)))
        n_tris += len(piece.ids[0])
        pieces.append(piece)
    if not pieces:
        raise InputError("no faces: every triangle repeats a vertex index", rd.src)

    parts = []
    warned = False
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
        mesh, uncolored = _part_mesh(part, positions, uvs, normals, normal_ok, colors, colored,
                                     consume=not several)
        if uncolored and not warned:
            warnings.warn(f'{rd.src}: {uncolored} of the {len(mesh.positions)} vertices of part '
                          f'"{name}" have no colour ("v x y z" among "v x y z r g b" lines); '
                          "they are drawn white", PhongWarning, stacklevel=5)
            warned = True
        parts.append((mesh, material, name))
    return parts


def _part_mesh(pieces: list[_Piece], positions, uvs, normals, normal_ok, colors, colored,
               consume: bool) -> tuple[Mesh, int]:
    """One self-contained mesh from triangles' (v, vt, vn) ids: a vertex per distinct triple,
    in the order of the triples (v fastest, then vt, then vn), as np.unique orders them;
    and the number of its vertices without a colour where others have one (0 if all or none
    have). With `consume`, each piece's ids are let go once read, so that the faces can take
    their memory."""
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
    uncolored = 0
    part_colors = None
    if colors is not None and colored is not None:
        has = colored if ids[0] is None else colored[ids[0]]
        if has.any():
            part_colors = colors if ids[0] is None else colors[ids[0]]
            uncolored = int(len(has) - np.count_nonzero(has))
    arrays = {
        "positions": positions if ids[0] is None else positions[ids[0]],
        "faces": faces.reshape(-1, 3),
        "normals": normals[ids[-1]] if use_vn else None,
        "uvs": uvs[ids[1]] if use_vt else None,
        "colors": part_colors,
    }
    for a in arrays.values():
        if a is not None:
            a.flags.writeable = False  # no one else holds them: Mesh need not copy
    return Mesh(**arrays), uncolored
