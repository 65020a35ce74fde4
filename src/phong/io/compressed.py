"""Gzip-compressed mesh files (NAME.ply.gz, .stl.gz, .off.gz, .glb.gz): decompressed into a
private temporary folder, read as the plain file, and the folder removed, messages naming the
.gz file. OBJ and glTF name other files beside them (MTL libraries, buffers, textures), so
they are read uncompressed only."""

from __future__ import annotations

import gzip
import shutil
import tempfile
import zlib
from collections.abc import Callable
from pathlib import Path

from phong.errors import InputError, ResourceError

COMPRESSED_EXTENSIONS = (".ply", ".stl", ".off", ".glb")  # self-contained formats
CHUNK = 1 << 20


def inner_extension(path: Path) -> str:
    """The format of NAME.EXT.gz, EXT lower-case; InputError unless it is self-contained."""
    inner = Path(path.stem).suffix.lower()
    if inner not in COMPRESSED_EXTENSIONS:
        shown = f'"{Path(path.stem).suffix}"' if inner else "none"
        raise InputError(f"a gzip-compressed mesh is NAME.EXT.gz with EXT one of "
                         f"{', '.join(COMPRESSED_EXTENSIONS)}; this one's EXT is {shown} (OBJ "
                         "and glTF name files beside them: keep those uncompressed)",
                         source=str(path))
    return inner


def read_gzip(path: Path, read: Callable[[Path], list]) -> list:
    """`read` of the decompressed copy of `path` (a .gz file), in a temporary folder that is
    removed afterwards; errors name `path`."""
    src = str(path)
    with tempfile.TemporaryDirectory(prefix="phong-mesh-") as tmp:
        plain = Path(tmp) / path.stem
        free = shutil.disk_usage(tmp).free
        written = 0
        try:
            with gzip.open(path, "rb") as f, open(plain, "wb") as out:
                while block := f.read(CHUNK):
                    written += len(block)
                    if written > free - (64 << 20):
                        raise ResourceError(f"{src}: decompressed, it would not fit in the "
                                            f"{free / 2**30:.1f} GiB free in {tmp}")
                    out.write(block)
        except (gzip.BadGzipFile, zlib.error) as e:
            raise InputError(f"not valid gzip data ({e}); expected a file made by gzip",
                             source=src) from None
        except EOFError:
            raise InputError("the gzip data is cut off (the file is truncated); expected a "
                             "complete .gz file", source=src) from None
        try:
            return read(plain)
        except InputError as e:
            message = e.message.replace(str(plain), src)
            raise InputError(message, source=src, where=e.where) from None
