"""The one JIT policy of the project: every compiled kernel is decorated with `kernel`.

All kernels are cached on disk (``cache=True``) so a second process starts warm, and share
one fastmath setting. Set ``NUMBA_DISABLE_JIT=1`` to run them as plain Python (readable
tracebacks, coverage).
"""

from __future__ import annotations

import numba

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
