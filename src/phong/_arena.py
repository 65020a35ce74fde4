"""Scratch buffers reused from one render to the next (per thread).

A frame's intermediate arrays (view-space vertices, set-up triangles, bins) are large and
short-lived; allocating them fresh costs a page fault per 4 KiB on first touch, which at a
million triangles is a sizeable part of the frame. `scratch` hands out views of buffers
kept per thread and grown as needed. Never return a scratch array to the caller: the next
render on the same thread overwrites it.
"""

from __future__ import annotations

import threading

import numpy as np

_local = threading.local()


def scratch(name: str, shape: tuple[int, ...] | int, dtype) -> np.ndarray:
    """An uninitialised C-contiguous array of `shape`, valid until this thread's next call
    with the same name."""
    shape = (shape,) if isinstance(shape, int) else tuple(shape)
    dtype = np.dtype(dtype)
    n = int(np.prod(shape, dtype=np.int64)) * dtype.itemsize
    pool = getattr(_local, "pool", None)
    if pool is None:
        pool = _local.pool = {}
    buf = pool.get(name)
    if buf is None or buf.size < n:
        buf = np.empty(max(n + n // 4, 64), dtype=np.uint8)
        pool[name] = buf
    return buf[:n].view(dtype).reshape(shape)

