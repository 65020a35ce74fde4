"""The one JIT policy of the project: every compiled kernel is decorated with `kernel`.

All kernels are cached on disk (``cache=True``) so a second process starts warm, and share
one fastmath setting. `by_type` picks a helper's implementation by its argument's class at
compile time. Set ``NUMBA_DISABLE_JIT=1`` to run every kernel as plain Python (readable
tracebacks, coverage).

Parallel kernels run on phong's own threads, not on a numba threading layer: a kernel that
works in parallel is a plain (serial, nogil) kernel that claims chunks of its work from a
shared counter (`claim`), and `run_parallel` calls it at once on the calling thread and on
`threads() - 1` pool threads. numba's parallel=True costs 1-3 s of compile per kernel (its
parfor passes and a second, outlined copy of the loop body; the first render: 26 s of
compile with them, 16 s without, measured), and its fork-safe layer needed the tbb wheel;
the pool is simply made again in a forked child.
"""

from __future__ import annotations

import functools
import hashlib
import inspect
import os
import threading
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import numba
import numba.extending
import numpy as np
from numba import types
from numba.core.caching import (
    CacheImpl,
    InTreeCacheLocator,
    UserProvidedCacheLocator,
    UserWideCacheLocator,
)

_PACKAGE = Path(__file__).resolve().parent
# Kernels inline helpers and freeze module constants (the row columns) from other files, but
# numba checks a cached kernel against its own file only: the stamp covers every file a
# kernel reads, so that an edit to any of them recompiles them all (tests/test_jit_policy.py
# checks that this list holds every module the kernels import).
KERNEL_SOURCES = ("_jit.py", "_kernels/*.py", "lighting/layout.py")


def kernel_source_files() -> list[Path]:
    return sorted({p for pattern in KERNEL_SOURCES for p in _PACKAGE.glob(pattern)})


_STAMP = hashlib.sha1(b"".join(p.read_bytes() for p in kernel_source_files())).hexdigest()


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
    """The file that says the kernels are in the cache: beside them (NUMBA_CACHE_DIR when
    set, else the package's own __pycache__)."""
    cache_dir = os.environ.get("NUMBA_CACHE_DIR")
    if cache_dir:
        return Path(cache_dir) / f"phong-compiled-{_STAMP[:16]}"
    return _PACKAGE / "_kernels" / "__pycache__" / f"compiled-{_STAMP[:16]}"


ANNOUNCE = True  # the CLI's -q turns the first-compile notice off
_announced = False


def first_use() -> bool:
    """True when this installation has not compiled its kernels yet (the first render
    compiles them: 15-60 s); then says so once per process on stderr, so that the wait does
    not look like a hang. The caller marks them compiled after its render (`mark_compiled`).
    """
    global _announced
    if numba.config.DISABLE_JIT or compiled_before():  # type: ignore[attr-defined]
        return False
    if ANNOUNCE and not _announced:
        _announced = True
        import sys

        print("phong: compiling the renderer's kernels on first use (once per installation, "
              "15-60 s; `phong warmup` compiles them ahead; NUMBA_CACHE_DIR sets where they "
              "are kept)", file=sys.stderr, flush=True)
    return True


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


# numba takes cache locators from a private list; these versions are checked to keep it
# (tests/test_jit_policy.py: a second process loads the kernels from the cache). Outside
# them numba's own per-file stamp applies: right for an installed package, stale only while
# editing kernel files.
LOCATOR_NUMBA_VERSIONS = ((0, 59), (0, 70))  # [first, past the last)
_version = tuple(int(x) for x in numba.__version__.split(".")[:2])
STAMPED_CACHE = (LOCATOR_NUMBA_VERSIONS[0] <= _version < LOCATOR_NUMBA_VERSIONS[1]
                 and isinstance(getattr(CacheImpl, "_locator_classes", None), list))
if STAMPED_CACHE and _InTree not in CacheImpl._locator_classes:
    CacheImpl._locator_classes[0:0] = [_UserProvided, _InTree, _UserWide]

# Reassociation and contraction speed up the lighting sums; no-NaN/no-inf flags are left
# out so that invalid input cannot silently change control flow inside a kernel.
FASTMATH = {"contract", "arcp", "reassoc", "afn", "nsz"}


# Three rules for kernels that take NamedTuples of arrays (the stage contracts):
# 1. A loop writes to the arrays of a tuple it was handed as an argument (or unpacked into
#    names before the loop), never through a tuple it built itself: numba 0.68 loses such
#    writes without a word (a tile loop that made its buffers' tuple from per-thread rows
#    drew wrong images; prange loop bodies likewise, numba issues #5872, #7135). Build the
#    tuple in the caller and pass it (`run_parallel`'s rows).
# 2. In per-sample code, read arrays as ``inputs.colors[i, k]``; an array bound to a local
#    name across a branch is reference-counted per sample, atomics that the threads contend
#    on (a third slower, measured). Straight-line bindings are pruned by numba.
# 3. A helper called per sample that is not inlined takes its tuples whole (passing
#    `maps`, never a tuple built at the call, whose arrays each count a reference) and is
#    compiled uncounted (``kernel(counted=False)``: no reference counting inside, so none
#    of its arrays' counts change per call; it must not allocate). Textured Spot in
#    phong.gl: 383 ms with two threads counting on the same arrays, 113 ms uncounted. The
#    loops that run on every thread (`run_parallel`) are uncounted for the same reason,
#    their buffers made in Python (`per_thread`, `run_parallel`'s rows).


def _thread_count() -> int:
    if numba.config.DISABLE_JIT:  # type: ignore[attr-defined]
        return 1
    n = int(numba.config.NUMBA_NUM_THREADS)  # type: ignore[attr-defined]
    if hasattr(os, "sched_getaffinity"):
        n = min(n, len(os.sched_getaffinity(0)))
    return max(1, n)


_THREADS = _thread_count()


def threads() -> int:
    """How many threads a parallel kernel runs on: NUMBA_NUM_THREADS (numba's default: the
    machine's CPUs), at most the CPUs this process may use; 1 with NUMBA_DISABLE_JIT."""
    return _THREADS


_pool: ThreadPoolExecutor | None = None
_pool_lock = threading.Lock()


def _workers() -> ThreadPoolExecutor:
    global _pool
    with _pool_lock:
        if _pool is None:
            _pool = ThreadPoolExecutor(max_workers=max(1, threads() - 1),
                                       thread_name_prefix="phong-kernel")
        return _pool


def _forget_pool() -> None:
    """In a forked child the pool's threads are gone: the next parallel call makes a new one."""
    global _pool, _pool_lock
    _pool = None
    _pool_lock = threading.Lock()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget_pool)


def run_parallel(part: Callable, chunks: int, *args, rows: Any = None) -> None:
    """Run ``part(*args, work)`` on min(threads(), chunks) threads, the caller's among them.

    part : a kernel that takes chunk numbers from `work` with `claim` until they reach
        `chunks` (it computes the same count itself) and does each chunk's share; the
        threads share the chunks as they go (a thread that is slowed takes fewer), and a
        chunk's result does not depend on the thread that did it.
    rows : a NamedTuple of `per_thread` arrays, or None: thread i is called as
        ``part(*args, row_i, work)``, row_i the same NamedTuple of each array's row i (its
        buffers, handed as an argument: see rule 1 above).
    Errors raised in any thread are raised here, after every thread has stopped.
    """
    work = np.zeros(1, dtype=np.int64)  # the next chunk
    n = min(threads(), chunks)

    def own(i: int) -> tuple:
        return () if rows is None else (type(rows)(*(a[i] for a in rows)),)

    if n <= 1:
        part(*args, *own(0), work)
        return
    pool = _workers()
    helpers = [pool.submit(part, *args, *own(i), work) for i in range(1, n)]
    try:
        part(*args, *own(0), work)
    finally:
        for h in helpers:  # one still queued would find every chunk taken: not started
            h.cancel()
        for h in helpers:
            if not h.cancelled():
                h.result()


def per_thread(shape: tuple[int, ...], dtype) -> np.ndarray:
    """An uninitialised array of shape (threads(), *shape): a row for each thread of a
    `run_parallel` call (its `rows`)."""
    return np.empty((threads(), *shape), dtype=dtype)


def _fetch_add_python(work: np.ndarray, i: int) -> int:
    k = int(work[i])
    work[i] = k + 1
    return k


@numba.extending.intrinsic
def _fetch_add(typingctx, work, i):
    if not (isinstance(work, types.Array) and work.dtype == types.int64
            and isinstance(i, types.Integer)):
        return None
    sig = types.int64(work, i)

    def codegen(context, builder, signature, args):
        array = context.make_array(signature.args[0])(context, builder, args[0])
        index = context.cast(builder, args[1], signature.args[1], types.intp)
        one = context.get_constant(types.int64, 1)
        return builder.atomic_rmw("add", builder.gep(array.data, [index]), one, "monotonic")

    return sig, codegen


# Atomic fetch-and-adds on `run_parallel`'s work counters (plain Python without the JIT,
# where `threads()` is 1): the intrinsic itself, not an inlined overload of a Python
# function, which numba 0.68's IR inliner mixed up with `clip._emit` inlined after it in
# the same loop (measured: set-up rows left unwritten).
_add = _fetch_add_python if numba.config.DISABLE_JIT else _fetch_add  # type: ignore[attr-defined]


KERNELS: list = []
"""Every kernel compiled under this policy (a test checks that phong has no other)."""


def kernel(fn=None, *, inline: bool = False, counted: bool = True,
           llvm_inline: bool = False):
    """Compile `fn` with the project's numba settings (``cache=True``, one fastmath policy).

    inline : inline into callers at the IR level; used for the per-sample helpers, so that
        numba can prune the reference counting of the arrays they touch (atomic updates that
        threads would otherwise contend on).
    counted : False compiles `fn` without numba's reference counting (NRT off), for the
        per-sample helpers that are not inlined (rule 3 above): each call otherwise adds
        and drops a reference to every array of its tuples, atomically. Such a kernel reads
        and writes arrays its caller holds, and allocates none.
    llvm_inline : compile `fn` once per signature and let LLVM inline it into its callers
        (numba's forceinline): the same code as an IR inline at no per-call cost, where an
        IR inline copies and re-types the helper's body (its own inlines included) at every
        call site, most of the first render's compile. With counted=False for the
        per-sample helpers that take tuples of arrays (`shade_point`, Phong shading's
        sample).
    """

    def wrap(f):
        k = numba.njit(cache=True, nogil=True, fastmath=FASTMATH,
                       error_model="numpy",
                       inline="always" if inline else "never",
                       **({} if counted else {"_nrt": False}),
                       **({"forceinline": True} if llvm_inline else {}))(f)
        KERNELS.append(k)
        return k

    return wrap(fn) if fn is not None else wrap


def _python_class(numba_type) -> type | None:
    """The Python class a numba type stands for, where `by_type` can dispatch on it: a
    NamedTuple class, None's class, or numpy.ndarray."""
    if isinstance(numba_type, numba.types.NoneType):
        return type(None)
    if isinstance(numba_type, numba.types.Array):
        return np.ndarray
    return getattr(numba_type, "instance_class", None)


def by_type(generic: Callable) -> Any:
    """A kernel helper whose implementation is chosen, at compile time, by the class of its
    first argument (a NamedTuple class, None's class or numpy.ndarray): ``@by_type def
    store(target, ...)``, then ``@store.register(ResolveTarget)`` on each implementation (a
    `kernel(inline=True)` with the same parameter names). numba compiles one specialisation
    per class, so a stage swapped by type (a shading model's fragment code, shadows or
    none) costs no switch at run time. Called from Python (or with NUMBA_DISABLE_JIT=1) it
    dispatches on `type()`.
    """
    implementations: dict[type, object] = {}
    params = list(inspect.signature(generic).parameters)
    args = ", ".join(params)
    scope: dict = {"implementations": implementations}
    # numba matches an overload's parameters to its implementation's by name: both are
    # written with the generic's own
    exec(f"def dispatch({args}):\n"
         f"    return implementations[type({params[0]})]({args})\n"
         f"def choose({args}):\n"
         f"    impl = implementations.get(python_class({params[0]}))\n"
         f"    return getattr(impl, 'py_func', None)\n",
         {**scope, "python_class": _python_class}, scope)
    dispatch = scope["dispatch"]
    numba.extending.overload(dispatch, inline="always",
                             jit_options={"fastmath": FASTMATH, "nogil": True})(scope["choose"])

    def register(cls: type) -> Callable:
        def add(impl: Callable) -> Callable:
            names = list(inspect.signature(impl).parameters)
            if names != params:
                raise TypeError(f"{impl.__name__}{tuple(names)} must take the parameters of "
                                f"{generic.__name__}{tuple(params)}")
            implementations[cls] = impl
            return impl

        return add

    functools.update_wrapper(dispatch, generic)
    dispatch.register = register
    dispatch.implementations = implementations
    return dispatch


@kernel(counted=False)
def claim(work):
    """The next chunk number of a `run_parallel` call, for the calling thread."""
    return _add(work, 0)

