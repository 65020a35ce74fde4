"""Atomic output files: written beside their path under a temporary name, then renamed.

The temporary name says whose it is: ``.OUT.phong-HOST-PID-XXXX.tmp``. An interrupt that
Python sees (SIGINT; SIGTERM and SIGHUP where the CLI turns them into an exception) removes
the file; one that it cannot (SIGKILL, a power cut) leaves it, and the next write to the
same output removes every such file whose process is gone. Nothing else is touched: a file
whose writer still runs, or that another host wrote, stays.
"""

from __future__ import annotations

import os
import re
import socket
import stat
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import BinaryIO

from phong.errors import InputError

_HOST = re.sub(r"[^A-Za-z0-9_]", "_", socket.gethostname())[:32] or "host"


def _umask() -> int:
    mask = os.umask(0o022)  # no portable way to read it without setting it
    os.umask(mask)
    return mask


def _prefix(path: Path) -> str:
    return f".{path.name}.phong-{_HOST}-"


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OSError):
        return True  # someone else's process: leave its file alone
    return True


def remove_stale(path: Path) -> list[Path]:
    """Remove the temporary files of earlier writes to `path` whose process is gone (killed
    mid-write); return them."""
    prefix = _prefix(path)
    pattern = re.compile(re.escape(prefix) + r"(\d+)-[A-Za-z0-9_]+\.tmp$")
    removed: list[Path] = []
    for name in _listdir(path.parent):
        m = pattern.match(name)
        if m and int(m.group(1)) != os.getpid() and not _alive(int(m.group(1))):
            try:
                os.unlink(path.parent / name)
                removed.append(path.parent / name)
            except OSError:
                pass
    return removed


def target(path: str | os.PathLike) -> Path:
    """The file a write to `path` replaces: `path`, or the file its symbolic link names.
    InputError for a folder, a missing folder, a broken or looping link, or a name the
    system refuses (too long)."""
    path = Path(path)
    try:
        if path.is_symlink():
            if not path.exists():
                raise InputError("is a broken symbolic link (or a loop of links); expected a "
                                 "file name or a link to a file", source=str(path))
            path = Path(os.path.realpath(path))
        if path.is_dir():
            raise InputError("is a folder; expected an output file name", source=str(path))
        directory = path.parent
        if not directory.is_dir():
            raise InputError(f"folder {str(directory)!r} does not exist; expected an existing "
                             "folder", source=str(path))
        os.stat(directory)
        if path.exists():
            os.stat(path)
    except OSError as e:  # ENAMETOOLONG, ELOOP in a folder's name, EACCES
        raise InputError(f"cannot use this path: {e.strerror or e}", source=_short(path)) from None
    return path


def _short(path: Path, limit: int = 120) -> str:
    text = str(path)
    return text if len(text) <= limit else text[:limit // 2] + "..." + text[-limit // 2:]


def write_atomic(path: str | os.PathLike, data: bytes | Callable[[BinaryIO], None]) -> None:
    """Write `data` to a temporary file beside `path`, then rename it into place.

    `data` is the bytes, or a function that writes them to the open file (so large images
    need not be held in memory twice). A failure or an exception (KeyboardInterrupt
    included) leaves any existing file at `path` untouched and no temporary file behind; an
    OSError becomes an InputError naming `path`. The file gets the permissions of the file
    it replaces, else those of a new file; a symbolic link is written through.
    """
    path = target(path)
    directory = path.parent
    remove_stale(path)
    mine = f"{_prefix(path)}{os.getpid()}-"
    tmp: str | None = None
    try:
        try:
            mode = stat.S_IMODE(os.stat(path).st_mode) if path.is_file() else 0o666 & ~_umask()
            fd, tmp = tempfile.mkstemp(prefix=mine, suffix=".tmp", dir=directory)
        except OSError as e:
            raise InputError(f"cannot create a file in {str(directory)!r}: {e.strerror or e}",
                             source=str(path)) from None
        with os.fdopen(fd, "wb") as f:
            if callable(data):
                data(f)
            else:
                f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, mode)  # mkstemp makes files private (0600)
        os.replace(tmp, path)
    except BaseException as e:
        # an interrupt inside mkstemp, after it made the file and before it returned the
        # name, leaves tmp unset: the file is then found by this process's prefix
        for name in ([tmp] if tmp else
                     [str(directory / n) for n in _listdir(directory) if n.startswith(mine)]):
            try:
                os.unlink(name)
            except FileNotFoundError:
                pass
        if isinstance(e, OSError):
            raise InputError(f"cannot write the file: {e.strerror or e}",
                             source=str(path)) from None
        raise


def _listdir(directory: Path) -> list[str]:
    try:
        return os.listdir(directory)
    except OSError:
        return []
