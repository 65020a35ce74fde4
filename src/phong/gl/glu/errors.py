"""gluErrorString."""

from __future__ import annotations

from phong.gl.api.signatures import checked

ERROR_STRINGS = {0: b"no error", 0x0500: b"invalid enumerant", 0x0501: b"invalid value",
                 0x0502: b"invalid operation", 0x0503: b"stack overflow",
                 0x0504: b"stack underflow", 0x0505: b"out of memory"}


@checked
def gluErrorString(error) -> bytes:
    """GLU's message for a GL error code, as bytes (PyOpenGL returns bytes)."""
    return ERROR_STRINGS.get(int(error), b"unknown error")
