"""The type stubs that ship with the package (py.typed) match the names made at import time;
mypy itself runs in .ci/run over src/phong and tests/typing/public_api.py."""

from __future__ import annotations

from pathlib import Path

import phong.gl
import phong.gl.constants

GL = Path(phong.gl.__file__).resolve().parent


def test_constants_stub_is_current():
    assert (GL / "constants.pyi").read_text() == phong.gl.constants._stub(), (
        "regenerate: python -m phong.gl.constants > src/phong/gl/constants.pyi")


def test_gl_stub_is_current():
    assert (GL / "__init__.pyi").read_text() == phong.gl._stub(), (
        "regenerate: python -c 'import phong.gl as g; print(g._stub(), end=\"\")' "
        "> src/phong/gl/__init__.pyi")


def test_gl_stub_declares_every_exported_name():
    stub = (GL / "__init__.pyi").read_text()
    constants = (GL / "constants.pyi").read_text()
    missing = [n for n in phong.gl.__all__
               if f"def {n}(" not in stub and f"\n{n}: GLenum" not in constants
               and f" as {n}\n" not in stub]
    assert missing == []
