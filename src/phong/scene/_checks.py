"""Checks the scene model's types run on their arguments (one place for the rules).

Each raises `phong.errors.InputError` with ``where="key NAME"``, which the scene-file
reader qualifies with the file and the table (``key lights[0].diffuse``).
"""

from __future__ import annotations

import math
import numbers
import os
from pathlib import Path
from typing import Any

import numpy as np

from phong.errors import InputError

RGB = tuple[float, float, float]
# the kernels compute in float32: a number beyond its range would be inf there
FLOAT32_MAX = float(np.finfo(np.float32).max)


def _show(value: Any, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[:limit] + "..."


def file_path(key: str, value: Any) -> Path:
    """`value` (a str or os.PathLike) as a Path; InputError naming the argument otherwise."""
    if isinstance(value, str | os.PathLike) and not isinstance(value, bytes):
        try:
            return Path(value)
        except TypeError:  # an os.PathLike whose __fspath__ gives no str
            pass
    raise InputError(f"{key} = {_show(value)}; expected a file path (a str or pathlib.Path)",
                     where=f"argument {key}")


def number(key: str, value: Any, lo: float | None = None, hi: float | None = None,
           lo_open: bool = False) -> float:
    """A finite real number within [lo, hi] (lo excluded when lo_open) and within float32's
    range (|v| <= 3.4e38), where the kernels compute."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise InputError(f"{key} = {_show(value)} is {type(value).__name__}; expected a number",
                         where=f"key {key}")
    try:
        v = float(value)
    except OverflowError:  # an int of hundreds of digits
        v = math.inf
    if not (math.isfinite(v) and abs(v) <= FLOAT32_MAX):
        raise InputError(f"{key} = {_show(value)}; expected a finite number (|x| <= 3.4e38)",
                         where=f"key {key}")
    if lo is not None and (v < lo or (lo_open and v == lo)):
        raise InputError(f"{key} = {v} is out of range; expected {'>' if lo_open else '>='} {lo}",
                         where=f"key {key}")
    if hi is not None and v > hi:
        raise InputError(f"{key} = {v} is out of range; expected <= {hi}", where=f"key {key}")
    return v


def vector3(key: str, value: Any, lo: float | None = None) -> RGB:
    """Three finite numbers within float32's range (a colour given as one number is grey:
    r = g = b). Strings, booleans and complex numbers are refused, not converted."""
    try:
        a = np.asarray(value).reshape(-1)
    except (TypeError, ValueError, OverflowError):
        a = np.zeros(0)
    if a.dtype.kind not in "iuf":  # str, bytes, bool, complex, object (huge ints, None)
        a = np.zeros(0)
    a = a.astype(np.float64)
    if a.size == 1:
        a = np.repeat(a, 3)
    if a.size != 3 or not (np.isfinite(a).all() and np.abs(a).max() <= FLOAT32_MAX):
        raise InputError(f"{key} = {_show(value)}; expected 3 finite numbers (|x| <= 3.4e38)",
                         where=f"key {key}")
    if lo is not None and a.min() < lo:
        raise InputError(f"{key} = {a.tolist()} has a value below {lo}; expected values >= {lo}",
                         where=f"key {key}")
    return float(a[0]), float(a[1]), float(a[2])


def flag(key: str, value: Any) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise InputError(f"{key} = {_show(value)}; expected true or false", where=f"key {key}")
    return bool(value)
