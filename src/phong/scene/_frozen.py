"""`replace`: a changed copy of a frozen scene type (checked again, as a new one is)."""

from __future__ import annotations

import dataclasses
from typing import Any, TypeVar

T = TypeVar("T", bound="Replaceable")


class Replaceable:
    """Scene types are frozen (a Mesh's checks and caches rely on it): change one by making
    a copy, ``scene.replace(camera=Camera(eye=(0, 1, 5)))``."""

    def replace(self: T, **changes: Any) -> T:
        """A copy with `changes` (field=value) applied and checked."""
        return dataclasses.replace(self, **changes)  # type: ignore[type-var]
