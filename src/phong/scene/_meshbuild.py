"""Argument checks and mesh assembly shared by the procedural mesh builders
(`phong.scene.shapes`, `phong.scene.teapot`): counts, positive sizes, scalar-or-pair arguments (all
raising `phong.errors.InputError`), the cast to `phong.scene.mesh.Mesh` dtypes and grid triangles.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Sequence

import numpy as np

from phong.errors import InputError
from phong.scene.mesh import Mesh

# --------------------------------------------------------------------------- validation


def _count(name: str, value: object, minimum: int) -> int:
    """Return ``value`` as an int >= ``minimum`` or raise InputError."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise InputError(f"{name} must be an integer >= {minimum}, got {value!r}")
    value = int(value)
    if value < minimum:
        raise InputError(f"{name} must be an integer >= {minimum}, got {value}")
    return value


def _positive(name: str, value: object) -> float:
    """Return ``value`` as a finite float > 0 or raise InputError."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise InputError(f"{name} must be a positive number, got {value!r}")
    value = float(value)
    if not math.isfinite(value) or value <= 0.0:
        raise InputError(f"{name} must be a positive finite number, got {value!r}")
    return value


def _pair(name: str, value: object, check: Callable[[str, object], object]) -> tuple:
    """A scalar (used twice) or a 2-sequence, each element passed through ``check``."""
    if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)):
        v = check(name, value)
        return v, v
    items = list(value)
    if len(items) != 2:
        raise InputError(f"{name} must be a number or a pair [a, b], got {value!r}")
    return check(f"{name}[0]", items[0]), check(f"{name}[1]", items[1])


# --------------------------------------------------------------------------- helpers


def _finish(positions: np.ndarray, faces: np.ndarray, normals: np.ndarray,
            uvs: np.ndarray) -> Mesh:
    """Cast to the Mesh dtypes (float32 / int32, C-contiguous) and wrap."""
    return Mesh(
        positions=np.ascontiguousarray(positions, dtype=np.float32).reshape(-1, 3),
        faces=np.ascontiguousarray(faces, dtype=np.int32).reshape(-1, 3),
        normals=np.ascontiguousarray(normals, dtype=np.float32).reshape(-1, 3),
        uvs=np.ascontiguousarray(uvs, dtype=np.float32).reshape(-1, 2),
    )


def _grid_faces(rows: int, cols: int, offset: int = 0, flip: bool = False) -> np.ndarray:
    """Triangles of a row-major grid of ``(rows + 1) x (cols + 1)`` vertices.

    Quad (i, j) has corners a = (i, j), b = (i+1, j), c = (i+1, j+1), d = (i, j+1) and is
    split into (a, b, c) and (a, c, d), whose winding normal is dP/drow x dP/dcol;
    ``flip`` reverses the winding.

    Returns
    -------
    (2 * rows * cols, 3) int64
    """
    stride = cols + 1
    i = np.arange(rows, dtype=np.int64)[:, None]
    j = np.arange(cols, dtype=np.int64)[None, :]
    a = offset + i * stride + j
    b = a + stride
    c = b + 1
    d = a + 1
    if flip:
        quads = (a, c, b, a, d, c)
    else:
        quads = (a, b, c, a, c, d)
    return np.stack(np.broadcast_arrays(*quads), axis=-1).reshape(-1, 3)
