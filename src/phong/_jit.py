"""The one JIT policy of the project: every compiled kernel is decorated with `kernel`.

All kernels are cached on disk (``cache=True``) so a second process starts warm, and share
one fastmath setting. Set ``NUMBA_DISABLE_JIT=1`` to run them as plain Python (readable
tracebacks, coverage).
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import numba
from numba.core.caching import (
    CacheImpl,
    InTreeCacheLocator,
    UserProvidedCacheLocator,
    UserWideCacheLocator,
)

_PACKAGE = Path(__file__).resolve().parent
# numba checks a cached kernel against its own file only; a kernel inlines helpers from
# other kernel files, so the stamp here covers all of them: any edit recompiles them all.
_STAMP = hashlib.sha1(b"".join(
    p.read_bytes() for p in sorted((_PACKAGE / "_kernels").glob("*.py")) + [Path(__file__)]
)).hexdigest()


class _KernelStamp:
    def get_source_stamp(self):
        return _STAMP

    @classmethod
    def from_function(cls, py_func, py_file):
        if not Path(py_file).resolve().is_relative_to(_PACKAGE):
            return None
        return super().from_function(py_func, py_file)


class _UserProvided(_KernelStamp, UserProvidedCacheLocator):
    pass


class _InTree(_KernelStamp, InTreeCacheLocator):
    pass


class _UserWide(_KernelStamp, UserWideCacheLocator):
    pass


def _marker() -> Path:
    return _PACKAGE / "_kernels" / "__pycache__" / f"compiled-{_STAMP[:16]}"


def compiled_before() -> bool:
    """Whether this installation has compiled its kernels already (a render succeeded)."""
    return _marker().exists()


def mark_compiled() -> None:
    """Remember that the kernels are in the cache (best effort: read-only installs skip)."""
    try:
        _marker().parent.mkdir(parents=True, exist_ok=True)
        _marker().touch()
    except OSError:
        pass


if _InTree not in CacheImpl._locator_classes:
    CacheImpl._locator_classes[0:0] = [_UserProvided, _InTree, _UserWide]

# Reassociation and contraction speed up the lighting sums; no-NaN/no-inf flags are left
# out so that invalid input cannot silently change control flow inside a kernel.
FASTMATH = {"contract", "arcp", "reassoc", "afn", "nsz"}


def kernel(fn=None, *, parallel: bool = False, inline: bool = False):
    """Compile `fn` with the project's numba settings (``cache=True``, one fastmath policy).

    inline : inline into callers at the IR level; used for the per-sample helpers, so that
        numba can prune the reference counting of the arrays they touch (atomic updates that
        threads would otherwise contend on).
    """

    def wrap(f):
        return numba.njit(cache=True, nogil=True, fastmath=FASTMATH, parallel=parallel,
                          inline="always" if inline else "never")(f)

    return wrap(fn) if fn is not None else wrap


prange = numba.prange
