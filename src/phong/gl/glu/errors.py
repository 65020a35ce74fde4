"""GLU's strings: gluErrorString, gluGetString, gluCheckExtension."""

from __future__ import annotations

from phong.gl.api.signatures import checked

ERROR_STRINGS = {0: b"no error", 0x0500: b"invalid enumerant", 0x0501: b"invalid value",
                 0x0502: b"invalid operation", 0x0503: b"stack overflow",
                 0x0504: b"stack underflow", 0x0505: b"out of memory"}


@checked
def gluErrorString(error) -> bytes:
    """GLU's message for a GL error code, as bytes (PyOpenGL returns bytes)."""
    return ERROR_STRINGS.get(int(error), b"unknown error")


@checked
def gluGetString(name) -> bytes | None:
    """GLU_VERSION (1.3, Mesa's libGLU) or GLU_EXTENSIONS (none), as bytes; None otherwise."""
    return {100800: b"1.3", 100801: b""}.get(int(name))


@checked
def gluCheckExtension(extName, extString) -> bool:
    """Whether extName is one of the space-separated names of extString."""
    def text(s):
        return s.decode("latin-1") if isinstance(s, (bytes, bytearray)) else str(s)

    return text(extName) in text(extString).split()
