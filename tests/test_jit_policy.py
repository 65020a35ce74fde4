"""The JIT policy (`phong._jit`): one decorator for every kernel, a cache stamp that covers
every file a kernel reads, and a cache that a second process loads instead of compiling."""

from __future__ import annotations

import ast
import importlib
import pkgutil
import subprocess
import sys
import textwrap
import threading
from pathlib import Path

import numba
import numpy as np
import pytest
from numba.core.registry import CPUDispatcher

import phong
from phong import _jit

PACKAGE = Path(phong.__file__).resolve().parent
JIT_MODULE = PACKAGE / "_jit.py"
NUMBA_COMPILERS = {"njit", "jit", "vectorize", "guvectorize", "cfunc", "stencil",
                   "generated_jit", "overload", "overload_method", "overload_attribute",
                   "intrinsic", "register_jitable"}


def _sources():
    return sorted(p for p in PACKAGE.rglob("*.py") if "__pycache__" not in p.parts)


def test_no_module_but_the_policy_calls_a_numba_compiler():
    offenders = []
    for path in _sources():
        if path == JIT_MODULE:
            continue
        tree = ast.parse(path.read_text(), str(path))
        for node in ast.walk(tree):
            name = None
            if isinstance(node, ast.Attribute) and node.attr in NUMBA_COMPILERS:
                name = node.attr
            elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("numba"):
                names = {a.name for a in node.names} & NUMBA_COMPILERS
                name = ", ".join(sorted(names)) or None
            if name:
                offenders.append(f"{path.relative_to(PACKAGE)}:{node.lineno} {name}")
    assert not offenders, "compile through phong._jit.kernel instead: " + "; ".join(offenders)


def test_every_compiled_function_in_the_package_is_a_policy_kernel():
    for info in pkgutil.walk_packages(phong.__path__, "phong."):
        if not info.name.endswith("__main__"):
            importlib.import_module(info.name)
    registered = {id(k) for k in _jit.KERNELS}
    found = []
    for name, module in list(sys.modules.items()):
        if name == "phong" or name.startswith("phong."):
            for attr, value in vars(module).items():
                if isinstance(value, CPUDispatcher):
                    found.append((name, attr, id(value) in registered))
    assert len(found) > 20
    assert [f"{m}.{a}" for m, a, ok in found if not ok] == []


def test_kernels_use_one_fastmath_setting_and_the_cache():
    for k in _jit.KERNELS:
        opts = k.targetoptions
        assert opts.get("cache") is True or k._cache is not None, k
        assert set(opts.get("fastmath")) == set(_jit.FASTMATH), k


def _phong_imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(), str(path))
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("phong"):
            out.add(node.module)
        elif isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.startswith("phong")}
    return out


def test_the_cache_stamp_covers_every_module_a_kernel_reads():
    stamped = set(_jit.kernel_source_files())
    kernel_files = sorted((PACKAGE / "_kernels").glob("*.py"))
    assert kernel_files and set(kernel_files) <= stamped
    missing = []
    for path in kernel_files:
        for module in _phong_imports(path):
            spec = importlib.util.find_spec(module)
            origin = Path(spec.origin).resolve()
            if origin not in stamped:
                missing.append(f"{path.name} imports {module} ({origin.name})")
    assert not missing, ("add these to phong._jit.KERNEL_SOURCES, or a change to them would "
                         "not recompile the cached kernels: " + "; ".join(missing))


@pytest.mark.skipif(not _jit.STAMPED_CACHE,
                    reason=f"numba {numba.__version__} is outside the versions whose cache "
                           f"locators phong._jit stamps ({_jit.LOCATOR_NUMBA_VERSIONS})")
def test_a_second_process_loads_the_kernels_from_the_cache():
    """Render every shading model and a GL frame in a fresh process, twice: the second
    compiles nothing (the stamped locators are installed and hit). The processes use the
    installation's cache, which this test session fills."""
    code = textwrap.dedent("""
        import json
        import numpy as np
        import phong
        from phong import gl
        from phong._jit import KERNELS
        from phong.scene.shapes import sphere
        scene = phong.Scene(lights=[phong.Light()], objects=[phong.Object(sphere(16, 8))])
        for shading in ("constant", "flat", "gouraud", "phong"):
            phong.render(scene, 24, 16, shading=shading, samples=4)
        gl.Context(16, 16)
        gl.glEnable(gl.GL_LIGHTING); gl.glEnable(gl.GL_LIGHT0); gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glBegin(gl.GL_TRIANGLES)
        for v in ((-1, -1, 0), (1, -1, 0), (0, 1, 0)):
            gl.glVertex3f(*v)
        gl.glEnd(); gl.glFinish()
        misses = sum(sum(k.stats.cache_misses.values()) for k in KERNELS)
        hits = sum(sum(k.stats.cache_hits.values()) for k in KERNELS)
        print(json.dumps({"misses": misses, "hits": hits}))
    """)
    runs = [subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           timeout=600) for _ in range(2)]
    for r in runs:
        assert r.returncode == 0, r.stderr
    import json

    second = json.loads(runs[1].stdout.strip().splitlines()[-1])
    assert second["misses"] == 0 and second["hits"] > 5, second


def test_by_type_picks_the_implementation_of_the_argument_class():
    from typing import NamedTuple

    import numpy as np

    class A(NamedTuple):
        x: np.ndarray

    class B(NamedTuple):
        x: np.ndarray
        k: float

    @_jit.by_type
    def value(inputs, i):
        """inputs.x[i], transformed by the class of inputs."""

    @value.register(A)
    @_jit.kernel(inline=True)
    def _a(inputs, i):
        return inputs.x[i] * 2.0

    @value.register(B)
    @_jit.kernel(inline=True)
    def _b(inputs, i):
        return inputs.x[i] + inputs.k

    @_jit.kernel
    def call(inputs, i):
        return value(inputs, i)

    x = np.arange(4.0)
    assert call(A(x), 3) == 6.0 and call(B(x, 10.0), 3) == 13.0
    assert value(A(x), 1) == 2.0  # from Python, dispatched on type()
    with pytest.raises(TypeError, match="must take the parameters"):
        @value.register(int)
        def _wrong(a, b):
            return a


def test_the_first_compile_is_announced_once_from_the_api(monkeypatch, capsys):
    """An installation's first render compiles the kernels for 30-60 s: render() says so on
    stderr, once per process, and marks them compiled afterwards."""
    import phong
    import phong._jit as jit
    from phong import Light, Object, Scene
    from phong.scene.shapes import sphere

    if jit.numba.config.DISABLE_JIT:
        pytest.skip("nothing compiles under NUMBA_DISABLE_JIT")
    marked = []
    monkeypatch.setattr(jit, "compiled_before", lambda: not marked == [] and marked[-1])
    monkeypatch.setattr(jit, "mark_compiled", lambda: marked.append(True))
    monkeypatch.setattr(jit, "_announced", False)
    monkeypatch.setattr(jit, "ANNOUNCE", True)  # a CLI test's -q may have turned it off
    scene = Scene(lights=[Light()], objects=[Object(sphere(8, 4))])
    phong.render(scene, 8, 8)
    assert "compiling the renderer's kernels on first use" in capsys.readouterr().err
    assert marked == [True]
    phong.render(scene, 8, 8)
    assert capsys.readouterr().err == "" and marked == [True]


def test_run_parallel_gives_each_chunk_to_one_thread_and_raises_a_threads_error():
    """`run_parallel`: every chunk done exactly once however the threads share them, and an
    error in a helper thread reaches the caller."""
    @_jit.kernel
    def count_chunks(done, work):
        while True:
            c = _jit.claim(work)
            if c >= done.shape[0]:
                break
            done[c] += 1

    done = np.zeros(5000, np.int64)
    _jit.run_parallel(count_chunks, done.shape[0], done)
    assert (done == 1).all()

    helper_ran = threading.Event()

    def fails_on_a_helper(work):
        if threading.current_thread() is threading.main_thread():
            assert helper_ran.wait(30)  # else the helper might be cancelled before it starts
        else:
            helper_ran.set()
            raise ValueError("in a helper")

    if _jit.threads() > 1:
        with pytest.raises(ValueError, match="in a helper"):
            _jit.run_parallel(fails_on_a_helper, 4)
