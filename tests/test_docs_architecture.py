"""docs/architecture.md points at the file of each stage: every file it names exists."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "src" / "phong"


def test_every_file_the_architecture_names_exists():
    text = (ROOT / "docs" / "architecture.md").read_text()
    names = set(re.findall(r"(?<![\w/.])((?:[a-z_]+/)*[a-z_]+\.py)\b", text))
    assert len(names) > 20
    missing = [n for n in sorted(names)
               if not ((PACKAGE / n).exists() or (ROOT / n).exists())]
    assert missing == [], f"docs/architecture.md names files that do not exist: {missing}"
