"""Names asked for by the pictures' arguments: one name, a comma-separated string, or a
sequence of names, each checked against the names allowed."""

from __future__ import annotations

from collections.abc import Sequence

from phong.errors import InputError


def choices(value, allowed: Sequence[str], name: str, default: Sequence[str]) -> tuple[str, ...]:
    """`value` (None, a name, a comma-separated string or a sequence of names) as a tuple of
    names from `allowed`, each once, in the order given."""
    if value is None:
        return tuple(default)
    if isinstance(value, str):
        value = [v.strip() for v in value.split(",") if v.strip()]
    try:
        names = list(value)
    except TypeError:
        raise InputError(f"{name} = {value!r}; expected names from {', '.join(allowed)}",
                         where=f"argument {name}") from None
    if not names:
        raise InputError(f"{name} is empty; expected at least one of {', '.join(allowed)}",
                         where=f"argument {name}")
    for n in names:
        if n not in allowed:
            raise InputError(f"unknown {name} {n!r}; expected names from {', '.join(allowed)}",
                             where=f"argument {name}")
    return tuple(dict.fromkeys(names))
