"""The scene-file reader's typed access to one table: each value checked by the scene
types' rules (`phong.scene._checks`), each error naming the file and the key path.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, NoReturn

from phong.errors import InputError
from phong.scene import _checks as checks


class Table(dict):
    """A JSON object that remembers the keys it was given more than once."""

    duplicates: tuple[str, ...] = ()


def json_object(pairs: list[tuple[str, Any]]) -> Table:
    table = Table()
    dups = []
    for key, value in pairs:
        if key in table:
            dups.append(key)
        table[key] = value
    table.duplicates = tuple(dups)
    return table


def show(value, limit: int = 60) -> str:
    """repr(value), shortened for a one-line message."""
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def qualify(e: InputError, source: str, prefix: str) -> InputError:
    """`e`, from a constructor that knows no file, with the file and the full key path."""
    where = e.where
    if where and where.startswith("key ") and not where.startswith(f"key {prefix}."):
        where = f"key {prefix}.{where.removeprefix('key ').split('.')[-1]}"
    return InputError(e.message, source=e.source or source, where=where)


class TableReader:
    """Typed access to one table, with the file and key path for messages."""

    def __init__(self, source: str, path: str, table: Any, allowed: set[str]):
        self.source, self.path = source, path
        if not isinstance(table, dict):
            self.fail(f"expected a table, got {type(table).__name__}")
        self.table = table
        for key in getattr(table, "duplicates", ()):
            self.fail(f"duplicate key {key!r}; expected each key once per table", key)
        for key in table:
            if key not in allowed:
                self.fail(f"unknown key {key!r}; expected one of {', '.join(sorted(allowed))}",
                          key)

    def where(self, key: str | None = None) -> str:
        full = f"{self.path}.{key}" if self.path and key else (key or self.path)
        return f"key {full}"

    def fail(self, message: str, key: str | None = None) -> NoReturn:
        raise InputError(message, source=self.source, where=self.where(key))

    def has(self, key: str) -> bool:
        return key in self.table

    def number(self, key: str, default=None, lo=None, hi=None, lo_open=False) -> float:
        """The types' rule (`phong.scene._checks.number`), with this file's key path."""
        if key not in self.table:
            return default
        try:
            return checks.number(key, self.table[key], lo=lo, hi=hi, lo_open=lo_open)
        except InputError as e:
            self.fail(e.message, key)

    def integer(self, key: str, default=None, lo=None) -> int:
        if key not in self.table:
            return default
        v = self.table[key]
        if isinstance(v, bool) or not isinstance(v, int):
            self.fail(f"expected a whole number, got {show(v)}", key)
        if lo is not None and v < lo:
            self.fail(f"{show(v)} is out of range; expected a whole number >= {lo}", key)
        return v

    def boolean(self, key: str, default=None) -> bool:
        if key not in self.table:
            return default
        v = self.table[key]
        if not isinstance(v, bool):
            self.fail(f"expected true or false, got {show(v)}", key)
        return v

    def string(self, key: str, default=None, choices=None) -> str:
        if key not in self.table:
            return default
        v = self.table[key]
        if not isinstance(v, str):
            self.fail(f"expected a string, got {show(v)}", key)
        if choices is not None and v not in choices:
            self.fail(f"unknown {key} {show(v)}; expected one of {', '.join(choices)}", key)
        return v

    def vector(self, key: str, default=None, lo=None) -> tuple[float, float, float]:
        """A list of 3 numbers, then the types' rule (`phong.scene._checks.vector3`)."""
        if key not in self.table:
            return default
        v = self.table[key]
        if not (isinstance(v, list) and len(v) == 3 and all(is_number(x) for x in v)):
            self.fail(f"expected a list of 3 numbers, got {show(v)}", key)
        try:
            return checks.vector3(key, v, lo=lo)
        except InputError as e:
            self.fail(e.message, key)

    def numbers(self, key: str, count: int, default=None, whole: bool = False) -> list:
        """A list of `count` numbers (whole numbers >= 1 where `whole`), finite."""
        if key not in self.table:
            return default
        v = self.table[key]
        kind = "whole numbers" if whole else "numbers"
        if not (isinstance(v, list) and len(v) == count and all(is_number(x) for x in v)):
            self.fail(f"expected a list of {count} {kind}, got {show(v)}", key)
        if whole and not all(isinstance(x, int) and x >= 1 for x in v):
            self.fail(f"expected a list of {count} whole numbers >= 1, got {show(v)}", key)
        self._finite(key, v)
        return v

    def matrix(self, key: str, shapes: tuple[tuple[int, int], ...]) -> list[list] | None:
        """A list of rows, each a list of numbers, of one of `shapes` (rows, columns)."""
        if key not in self.table:
            return None
        v = self.table[key]
        names = " or ".join(f"{r}x{c}" for r, c in shapes)
        if not (isinstance(v, list) and all(isinstance(row, list) for row in v)
                and all(is_number(x) for row in v for x in row)
                and (len(v), len(v[0]) if v else 0) in shapes
                and all(len(row) == len(v[0]) for row in v)):
            self.fail(f"expected a {names} matrix (a list of rows of numbers), got {show(v)}",
                      key)
        self._finite(key, [x for row in v for x in row])
        return v

    def _finite(self, key: str, values: list) -> None:
        """Each of `values` a finite number within float32's range (the types' own rule)."""
        for x in values:
            try:
                checks.number(key, x)
            except InputError as e:
                self.fail(e.message, key)

    def image(self, key: str, base: Path) -> str | None:
        """An image file's resolved path; it must exist and be readable as an image."""
        name = self.string(key)
        if name is None:
            return None
        if not name.strip():
            self.fail("empty file name; expected an image file path", key)
        p = (base / name).resolve()
        if not p.exists():
            self.fail(f"image file {name!r} not found (looked for {p}); expected a path "
                      "relative to the scene file", key)
        if not p.is_file():
            self.fail(f"{name!r} is not a file (looked at {p}); expected an image file", key)
        try:
            from PIL import Image as PILImage

            with PILImage.open(p) as im:
                im.verify()
        except Exception as e:  # Pillow raises many types; the user needs the file and reason
            reason = getattr(e, "strerror", None) or str(e) or type(e).__name__
            self.fail(f"cannot read image file {name!r}: {reason}; expected a PNG, JPEG or "
                      "other image Pillow reads", key)
        return str(p)
