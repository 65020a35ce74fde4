"""Errors a user can act on: each names the file, the line or key, and what was expected."""

from __future__ import annotations


class PhongError(Exception):
    """Base class of the errors phong raises on bad input (the CLI prints one line, exit 2)."""


class InputError(PhongError, ValueError):
    """Bad user input: a scene file, a mesh file, an argument.

    Parameters
    ----------
    message : what is wrong and what was expected.
    source : the file (or "argument"), if any.
    where : "line 12", "key lights[0].spot_cutoff", ... if known.
    """

    def __init__(self, message: str, source: str | None = None, where: str | None = None):
        self.message = message
        self.source = source
        self.where = where
        parts = [p for p in (source, where) if p]
        prefix = ": ".join(parts)
        super().__init__(f"{prefix}: {message}" if prefix else message)


class ResourceError(PhongError, MemoryError):
    """A request that would need more memory (or other resource) than the machine has."""


class PhongWarning(UserWarning):
    """Something in the input this version does not draw (it is kept, not silently dropped)."""
