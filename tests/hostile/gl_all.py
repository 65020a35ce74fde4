"""Every phong.gl function with hostile arguments: `python tests/hostile/driver.py gl_all N SEED
[NAMES]`, or the sweep that survives crashes and hangs: `python tests/hostile/gl_all.py N SEED...`.

For each callable of `phong.gl.__all__` (or the comma-separated NAMES) and each setup (a fresh
context; inside glBegin/glEnd; inside glNewList with GL_COMPILE and GL_COMPILE_AND_EXECUTE; a
glBegin inside a list; no current context), strict and not, the driver makes N calls with
random arguments of the right kinds (the command's signature, `phong.gl.api.signatures`), N
with one or all arguments hostile (wrong types, NaN, inf, huge and negative numbers, huge
integers, NumPy arrays of the wrong dtype, shape or size, buffers, ctypes objects), and three
with the wrong number of arguments. A call may return, record a GL error, or raise a PhongError
(GLError, GLArgumentError, InputError, ResourceError) and warn PhongWarnings; anything else
fails: another exception (or a TypeError/ValueError that phong.gl did not raise itself), a
non-PhongWarning, a call slower than SLOW_S, a MemoryError (the driver limits its address
space to ADDRESS_SPACE and tells require_memory so: a huge size must be refused first), a
call that sets a GL error or raises and yet changes the context's state, a
context that can no longer draw a lit triangle afterwards, or one that, after calls which all
failed, draws it differently from a fresh context.

A random.Random seeded by (SEED, name) draws each function's calls, so that a run of one
function repeats the calls it makes in the full sweep, and the sweep reports every failure, not
the first. Each call is written to stderr before it runs: a crash leaves its input last.
"""

from __future__ import annotations

import array
import ctypes
import dataclasses
import json
import random
import re
import resource
import struct
import subprocess
import sys
import time
import traceback
import warnings
from collections import Counter
from pathlib import Path

import numpy as np

SLOW_S = 30.0  # seconds: millions of vertices take seconds (glutSolidTorus: 3M in 10 s)
# the driver's address space: an allocation past it that require_memory did not refuse
# (the driver tells it the limit) is a MemoryError, reported, not the OOM killer's
ADDRESS_SPACE = 6 << 30
SIZE = (8, 6)
SETUPS = ("plain", "begin", "list", "list_exec", "list_begin", "none")
LIST_NAME = 7
SRC = str(Path(__file__).resolve().parents[2] / "src" / "phong")
_TOKEN = re.compile(r"([ifvpq*])(\d*)")


# ------------------------------------------------------------------------- arguments
def kinds_of(name: str, fn) -> tuple[list[str], list[str]]:
    """(required, optional) argument kinds of `name`, as its checker reads them."""
    from phong.gl.api.signatures import C_SIGNATURES, SIGNATURES

    sig = SIGNATURES.get(name) or (C_SIGNATURES[name][1] if name in C_SIGNATURES else None)
    if sig is None:
        import inspect

        try:
            ps = [p for p in inspect.signature(fn).parameters.values()
                  if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
        except (TypeError, ValueError):
            ps = []
        return (["*" for p in ps if p.default is p.empty],
                ["*" for p in ps if p.default is not p.empty])
    required, _, optional = sig.partition("|")
    return ([k for k, _ in _TOKEN.findall(required)], [k for k, _ in _TOKEN.findall(optional)])


COMMON_ENUMS = ["GL_TRIANGLES", "GL_QUADS", "GL_POLYGON", "GL_LINES", "GL_POINTS",
                "GL_LIGHT0", "GL_LIGHT7", "GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK",
                "GL_POSITION", "GL_DIFFUSE", "GL_AMBIENT", "GL_SPECULAR", "GL_SHININESS",
                "GL_EMISSION", "GL_SPOT_CUTOFF", "GL_SPOT_DIRECTION", "GL_COMPILE",
                "GL_COMPILE_AND_EXECUTE", "GL_FLOAT", "GL_DOUBLE", "GL_INT", "GL_UNSIGNED_BYTE",
                "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT", "GL_BYTE", "GL_SHORT", "GL_RGBA",
                "GL_RGB", "GL_DEPTH_COMPONENT", "GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE",
                "GL_TEXTURE_2D", "GL_COLOR_BUFFER_BIT", "GL_DEPTH_BUFFER_BIT", "GL_LIGHTING",
                "GL_DEPTH_TEST", "GL_CULL_FACE", "GL_COLOR_MATERIAL", "GL_NORMALIZE",
                "GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY", "GL_MODELVIEW_MATRIX",
                "GL_VIEWPORT", "GL_LINE", "GL_FILL", "GL_SMOOTH", "GL_FLAT", "GL_CCW", "GL_CW",
                "GL_LESS", "GL_ALL_ATTRIB_BITS", "GL_CLIENT_ALL_ATTRIB_BITS", "GL_V3F",
                "GL_C4F_N3F_V3F", "GL_PACK_ALIGNMENT", "GL_UNPACK_ALIGNMENT", "GL_SCISSOR_TEST",
                "GL_RENDER", "GL_SELECT", "GL_FEEDBACK", "GL_MAP1_VERTEX_3", "GL_ARRAY_BUFFER",
                "GL_STATIC_DRAW", "GL_LIGHT_MODEL_AMBIENT", "GL_LIGHT_MODEL_TWO_SIDE",
                "GLU_FILL", "GLU_LINE", "GLU_SMOOTH", "GLU_OUTSIDE", "GLU_INSIDE",
                "GLUT_WINDOW_WIDTH", "GLUT_RGBA", "GLUT_DEPTH", "GL_VERSION", "GL_EXTENSIONS"]


class Hostile:
    """Values that test the argument layer; a fresh set per call (some are mutable)."""

    @staticmethod
    def values() -> list:
        class Index:  # an "integer" whose __index__ is huge
            def __index__(self):
                return 2**70

        class Floaty:  # a "number" whose __float__ raises
            def __float__(self):
                raise ArithmeticError("no float")

        class LongSeq:  # a sequence that claims to be enormous
            def __len__(self):
                return 2**40

            def __getitem__(self, i):
                return 1.0

        class BadArray:  # an array-like whose __array__ raises
            def __array__(self, *a, **k):
                raise RuntimeError("no array")

        recursive: list = []
        recursive.append(recursive)
        floats16 = (ctypes.c_float * 16)(*range(16))
        return [
            "a", "", "1.0", None, [], {}, {"a": 1}, object(), (1, 2), [1, "a"], [[1, 2], [3]],
            [[1.0] * 4] * 4, recursive, 1j, float("nan"), float("inf"), float("-inf"), 1e308,
            -1e308, 1e39, 5e-324, -1, -2**31 - 1, 2**31, 2**32, 2**63, -2**63 - 1, 2**64,
            10**400, True, False, np.float64("nan"), np.float32("inf"), np.int64(-1),
            np.uint64(2**64 - 1), np.array(5.0), np.array(7), np.array([]),
            np.zeros((0, 3)), np.zeros((2, 2, 2, 2)), np.ones(16, np.complex64),
            np.array(["a", "b"]), np.array([None, 1], dtype=object), np.zeros(3, "M8[s]"),
            np.zeros(4, dtype=[("a", "f4")]), np.ones(16, np.float16), np.ones(16, np.bool_),
            np.full(16, np.nan), np.full(16, np.inf, np.float32), np.full(4, 2**62, np.int64),
            np.full(8, 255, np.uint8), np.arange(20, dtype=np.int8) - 10,
            np.ones((16, 1))[::2], np.ones(40)[::-3],
            np.broadcast_to(np.float32(1.0), (2**33,)),  # 32 GiB as float32, 4 bytes held
            np.broadcast_to(np.uint32(1), (2**31, 3)),
            b"", b"\x00\x01\x02", bytes(64), bytearray(b"\xff" * 33), memoryview(b"abcdefgh"),
            array.array("f", [1.0, 2.0, 3.0]), array.array("d", [float("nan")] * 16),
            floats16, ctypes.pointer(ctypes.c_float(1.0)), ctypes.c_void_p(0),
            ctypes.c_void_p(16), ctypes.c_int(3), ctypes.c_char_p(b"abc"),
            (x for x in range(3)), range(16), Index(), Floaty(), LongSeq(), BadArray(),
            print, lambda *a: None, type, Ellipsis, NotImplemented,
        ]


def _enum(rng: random.Random, gl) -> object:
    pick = rng.random()
    if pick < 0.45:
        return getattr(gl, rng.choice(COMMON_ENUMS), 0)
    if pick < 0.65:
        return rng.choice(ENUMS)
    if pick < 0.9:
        return rng.choice([0, 1, 2, 3, 4, 5, 8, 16, 32, -1, True, np.int32(3)])
    return rng.choice([100, 255, 1000, 2**16, 2**20, 2**24, 2**31 - 1, -2**31, 2**32 - 1])


def _real(rng: random.Random) -> object:
    pick = rng.random()
    if pick < 0.6:
        return rng.uniform(-4.0, 4.0)
    if pick < 0.8:
        return rng.choice([0.0, 1.0, -1.0, 0.5, 2.0, 45.0, 90.0, 180.0, 128.0, 0.01, 100.0])
    return rng.choice([3, -2, 0, np.float32(1.5), np.float64(2.0), np.int64(4)])


def _pointer(rng: random.Random, kind: str, quadric) -> object:
    n = rng.choice([1, 2, 3, 4, 4, 9, 16, 16, 17, 64])
    pick = rng.random()
    if pick < 0.3:
        return [rng.uniform(-2.0, 2.0) for _ in range(n)]
    if pick < 0.5:
        dtype = rng.choice([np.float32, np.float64, np.int32, np.uint8, np.uint16, np.uint32])
        return (np.arange(n) % 3).astype(dtype)
    if pick < 0.6:
        return bytes(rng.randrange(4) for _ in range(4 * n))
    if pick < 0.7:
        return [rng.randrange(4) for _ in range(n)]
    if kind != "*":
        return np.linspace(-1.0, 1.0, n, dtype=np.float32)
    return rng.choice(["abc", "", None, lambda *a: None, quadric, 0, 1, 2.0,
                       np.linspace(0, 1, 16), "GL_VERSION", b"name"])


def valid_argument(rng: random.Random, kind: str, gl, quadric) -> object:
    if kind == "i":
        return _enum(rng, gl)
    if kind == "f":
        return _real(rng)
    if kind == "q":
        return quadric
    return _pointer(rng, kind, quadric)


ENUMS: list[int] = []


# ------------------------------------------------------------------------- outcomes
@dataclasses.dataclass
class Outcome:
    status: str  # "ok", "error" (a GL error recorded), "refused" (a PhongError), "bad"
    detail: str = ""
    where: str = ""


def _origin(exc: BaseException) -> tuple[str, bool]:
    """(file:line of the innermost frame, whether it is a `raise` in phong's source)."""
    frames = traceback.extract_tb(exc.__traceback__)
    if not frames:
        return "?", False
    last = frames[-1]
    short = last.filename.replace(SRC, "phong")
    explicit = last.filename.startswith(SRC) and (last.line or "").lstrip().startswith("raise")
    return f"{short}:{last.lineno}", explicit


def _available() -> int:
    """Bytes left under the driver's address-space limit (what require_memory may grant)."""
    with open("/proc/self/status") as f:
        used = next(int(line.split()[1]) * 1024 for line in f if line.startswith("VmSize:"))
    return max(ADDRESS_SPACE - used, 0)


def run_call(fn, args: tuple, ctx) -> Outcome:
    from phong.errors import PhongError, PhongWarning

    if ctx is not None:
        ctx.error_flag = 0
    t = time.perf_counter()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            fn(*args)
            out = Outcome("ok")
        except PhongError as e:
            out = Outcome("refused", f"{type(e).__name__}: {e}"[:300])
        except Exception as e:  # noqa: BLE001 (anything else escaping is the finding)
            where, explicit = _origin(e)
            own = where.startswith(__file__)  # a binding error, or a hostile value's own
            ok = own or explicit and isinstance(e, (TypeError, ValueError))
            out = Outcome("refused" if ok else "bad", f"{type(e).__name__}: {e}"[:300], where)
            if own:
                out.detail = "own " + out.detail
    elapsed = time.perf_counter() - t
    others = [w for w in caught if not issubclass(w.category, PhongWarning)]
    if out.status != "bad" and others:
        w = others[0]
        out = Outcome("bad", f"{w.category.__name__}: {w.message}"[:300],
                      f"{w.filename.replace(SRC, 'phong')}:{w.lineno}")
    if out.status != "bad" and elapsed > SLOW_S:
        out = Outcome("bad", f"slow: {elapsed:.1f} s")
    if out.status == "ok" and ctx is not None and ctx.error_flag:
        out = Outcome("error")
    return out


# ------------------------------------------------------------------------- state
_SKIP = {"error_flag", "warned", "_lighting", "_batch", "_batch_key", "_batch_vertices"}


def _freeze(v, depth: int = 0):
    """A comparable, NaN-safe image of a state value."""
    if depth > 12:
        return "..."
    if isinstance(v, np.ndarray):
        return ("nd", v.dtype.str, v.shape, v.tobytes() if v.size < 1 << 16 else id(v))
    if isinstance(v, float):
        return ("f", struct.pack("d", v))
    if isinstance(v, dict):
        return ("d", tuple(sorted((repr(k), _freeze(x, depth + 1)) for k, x in v.items())))
    if isinstance(v, (list, tuple)):
        return (type(v).__name__, tuple(_freeze(x, depth + 1) for x in v))
    if isinstance(v, (set, frozenset)):
        return ("s", len(v), hash(frozenset(v)))
    if dataclasses.is_dataclass(v) and not isinstance(v, type):
        return (type(v).__name__, _freeze(vars(v), depth + 1))
    if hasattr(v, "__dict__") and not callable(v) and type(v).__module__.startswith("phong"):
        return (type(v).__name__, _freeze(vars(v), depth + 1))
    return ("r", type(v).__name__, id(v) if not isinstance(v, (int, str, bytes)) else v)


def fingerprint(ctx, quadric, compiled: bool = True) -> object:
    """The context's state and the quadric's; without the list being compiled unless
    `compiled` (a command with a GL error is compiled: GL reports it when the list runs)."""
    if ctx is None:
        return None
    ctx.flush()
    state = {k: v for k, v in vars(ctx).items() if k not in _SKIP}
    if not compiled:
        state["lists"] = {k: v for k, v in ctx.lists.items() if k != LIST_NAME}
    return _freeze((state, quadric))


def differences(a, b, path: str = "") -> str:
    """The first path at which two fingerprints differ."""
    if type(a) is not type(b) or not isinstance(a, tuple):
        return path if a != b else ""
    if len(a) != len(b):
        return path
    if a and a[0] == "d" and len(a) == 2:
        keys = dict(a[1]), dict(b[1])
        for k in sorted(set(keys[0]) | set(keys[1])):
            if keys[0].get(k) != keys[1].get(k):
                return differences(keys[0].get(k), keys[1].get(k), f"{path}.{k.strip(chr(39))}")
        return ""
    for i, (x, y) in enumerate(zip(a, b, strict=True)):
        if x != y:
            return differences(x, y, f"{path}[{i}]")
    return ""


def probe(gl) -> bytes:
    """The simple valid program: clear, a lit triangle, read the pixels back."""
    gl.glViewport(0, 0, *SIZE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glVertex3f(-1.0, -1.0, 0.0)
    gl.glVertex3f(1.0, -1.0, 0.0)
    gl.glVertex3f(0.0, 1.0, 0.0)
    gl.glEnd()
    pixels = gl.glReadPixels(0, 0, *SIZE, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return bytes(pixels)


# ------------------------------------------------------------------------- the driver
def _setup(gl, setup: str, strict: bool):
    from phong.gl import context

    if setup == "none":
        context._current = None
        return None
    ctx = gl.Context(*SIZE, strict=strict)
    if setup in ("list", "list_begin"):
        gl.glNewList(LIST_NAME, gl.GL_COMPILE)
    if setup == "list_exec":
        gl.glNewList(LIST_NAME, gl.GL_COMPILE_AND_EXECUTE)
    if setup in ("begin", "list_begin"):
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex3f(0.0, 0.0, 0.0)
    return ctx


def _close(gl, ctx) -> None:
    from phong.errors import PhongError

    if ctx is None:
        return
    ctx.make_current()
    strict, ctx.strict = ctx.strict, False
    for _ in range(70):
        if ctx.begin_mode is None and ctx.compiling is None:
            break
        try:
            gl.glEnd() if ctx.begin_mode is not None else gl.glEndList()
        except PhongError:
            break
    ctx.strict = strict


def _shown(args) -> str:
    return repr(args)[:300]


def _calls(rng: random.Random, required, optional, gl, quadric, n: int) -> list:
    """(what, args) for n valid, n hostile and 3 wrong-count calls."""
    calls = []
    for _ in range(n):
        kinds = required + optional[:rng.randrange(len(optional) + 1)]
        calls.append(("valid", tuple(valid_argument(rng, k, gl, quadric) for k in kinds)))
    for _ in range(n):
        kinds = required + optional[:rng.randrange(len(optional) + 1)]
        args = [valid_argument(rng, k, gl, quadric) for k in kinds]
        hostile = Hostile.values()
        if args and rng.random() < 0.8:
            args[rng.randrange(len(args))] = rng.choice(hostile)
        else:
            args = [rng.choice(hostile) for _ in kinds] or [rng.choice(hostile)]
        calls.append(("hostile", tuple(args)))
    full = [valid_argument(rng, k, gl, quadric) for k in required + optional]
    for count in {len(required) - 1, len(required) + len(optional) + 1, 0,
                  len(required) + len(optional) + 3}:
        if count >= 0 and not len(required) <= count <= len(required) + len(optional):
            args = (full + [valid_argument(rng, "f", gl, quadric) for _ in range(count)])[:count]
            calls.append(("count", tuple(args)))
    return calls


def check_function(name: str, seed: int, n: int, report, fresh: dict) -> int:
    """All setups of one function; report(dict) for each failure. Returns the calls made."""
    from phong import gl
    from phong.errors import PhongError

    fn = getattr(gl, name)
    required, optional = kinds_of(name, fn)
    rng = random.Random(f"{seed}:{name}")
    made = 0
    for setup in SETUPS:
        for strict in ((False,) if setup == "none" else (False, True)):
            where = {"fn": name, "setup": setup, "strict": strict, "seed": seed}
            try:
                ctx = _setup(gl, setup, strict)
                quadric = gl.gluNewQuadric()
            except Exception as e:  # noqa: BLE001
                report({**where, "problem": f"setup failed: {type(e).__name__}: {e}"})
                continue
            changed = False
            for what, args in _calls(rng, required, optional, gl, quadric, n):
                print(f"call: {name}{_shown(args)} [{setup}, strict={strict}, {what}]",
                      file=sys.stderr, flush=True)
                compiling = setup.startswith("list")
                before = fingerprint(ctx, quadric), compiling and fingerprint(ctx, quadric, False)
                out = run_call(fn, args, ctx)
                made += 1
                if out.status == "bad":
                    report({**where, "args": _shown(args), "kind": what,
                            "problem": out.detail, "at": out.where})
                elif out.status in ("error", "refused") and ctx is not None:
                    if setup != "none" and gl.current() is not ctx:
                        ctx.make_current()
                    # refused by the argument layer, nothing is compiled; else it may be
                    compiled = not compiling or "GLArgumentError" in out.detail \
                        or out.detail.startswith(("TypeError", "ValueError", "own"))
                    after = fingerprint(ctx, quadric, compiled)
                    before = before[0] if compiled else before[1]
                    if after != before:
                        report({**where, "args": _shown(args), "kind": what,
                                "problem": f"{out.status} ({out.detail[:120]}) but the state "
                                           f"changed at {differences(before, after)}"})
                        changed = True
                else:
                    changed = True
                if ctx is not None and setup != "none":
                    ctx.make_current()  # a glut call may have made its own window current
            _close(gl, ctx)
            if ctx is None:
                continue
            try:
                if setup in ("list", "list_exec", "list_begin"):
                    print(f"call: glCallList({LIST_NAME}) [{name} {setup}]", file=sys.stderr,
                          flush=True)
                    out = run_call(gl.glCallList, (LIST_NAME,), ctx)
                    if out.status == "bad":
                        report({**where, "args": "glCallList of the compiled calls",
                                "problem": out.detail, "at": out.where})
                    changed = True
                _close(gl, ctx)
                ctx.strict = False
                ctx.error_flag = 0
                image = probe(gl)
                if not changed and image != fresh[strict]:
                    report({**where, "problem": "after calls that all failed, the probe "
                                                "draws differently from a fresh context"})
            except PhongError as e:
                report({**where, "problem": f"probe refused: {type(e).__name__}: {e}"[:300]})
            except Exception as e:  # noqa: BLE001
                at, _ = _origin(e)
                report({**where, "problem": f"probe failed: {type(e).__name__}: {e}"[:300],
                         "at": at})
    return made


def functions() -> list[str]:
    from phong import gl

    return [n for n in gl.__all__ if callable(getattr(gl, n))
            and not isinstance(getattr(gl, n), type)]


def main(n: int, seed: int, only: str | None = None) -> int:
    from phong import gl
    from phong.gl import constants as C

    resource.setrlimit(resource.RLIMIT_AS, (ADDRESS_SPACE, resource.RLIM_INFINITY))
    from phong.raster import request

    request.available_bytes = _available  # require_memory sees the limit as the machine
    ENUMS.extend(int(getattr(C, k)) for k in C.NAMES if isinstance(getattr(C, k), int))
    names = functions() if not only else only.split(",")
    failures: list[dict] = []

    def report(f: dict) -> None:
        failures.append(f)
        print(json.dumps(f), flush=True)

    fresh = {}
    for strict in (False, True):
        gl.Context(*SIZE, strict=strict)
        fresh[strict] = probe(gl)
    calls = sum(check_function(name, seed, n, report, fresh) for name in names)
    print(f"gl_all: {len(names)} functions, {calls} calls, {len(failures)} failures")
    return 1 if failures else 0


# ------------------------------------------------------------------------- the sweep
def sweep(n: int, seeds: list[int], chunk: int = 40, jobs: int = 2,
          timeout: float = 600.0) -> list[dict]:
    """The driver over every function and seed in subprocesses of `chunk` functions: a crash
    or hang is reported with the call it was making, and the chunk goes on after it."""
    from concurrent.futures import ThreadPoolExecutor

    driver = Path(__file__).resolve().parent / "driver.py"
    names = functions()
    failures: list[dict] = []

    def run(seed: int, todo: list[str]) -> list[dict]:
        found = []
        while todo:
            cmd = [sys.executable, str(driver), "gl_all", str(n), str(seed), ",".join(todo)]
            try:
                p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
                rc, out, err = p.returncode, p.stdout, p.stderr
            except subprocess.TimeoutExpired as e:
                rc, out, err = "timeout", _text(e.stdout), _text(e.stderr)
            found += [json.loads(line) for line in out.splitlines() if line.startswith("{")]
            if rc in (0, 1) and "gl_all:" in out:
                return found
            last = [x for x in err.splitlines() if x.startswith("call: ")][-1:] or ["?"]
            culprit = last[0][6:].split("(")[0].split(" ")[0]
            found.append({"fn": culprit, "seed": seed, "problem": f"process ended: {rc}",
                          "args": last[0][:300]})
            todo = todo[todo.index(culprit) + 1:] if culprit in todo else []
        return found

    with ThreadPoolExecutor(jobs) as pool:
        jobs_ = [pool.submit(run, s, names[i:i + chunk]) for s in seeds
                 for i in range(0, len(names), chunk)]
        for j in jobs_:
            failures += j.result()
    return failures


def _text(b) -> str:
    return b.decode(errors="replace") if isinstance(b, bytes) else (b or "")


def summary(failures: list[dict]) -> str:
    """One line per (function, problem, place), with how often and one example's input."""
    def key(f: dict) -> tuple:
        return f["fn"], re.sub(r"\d+", "#", f["problem"])[:100], f.get("at", "")

    keys = Counter(key(f) for f in failures)
    example = {key(f): f for f in reversed(failures)}
    def line(k: tuple, c: int) -> str:
        e = example[k]
        return f"{c:5d}  {k[0]}: {k[1]} {k[2]}\n       e.g. {e.get('args', '')[:200]} " \
               f"[{e.get('setup')}, strict={e.get('strict')}]"

    return "\n".join(line(k, c)
                     for k, c in sorted(keys.items()))


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    found = sweep(int(sys.argv[1]), [int(s) for s in sys.argv[2:]])
    print(summary(found))
    print(f"{len(found)} failures")
    sys.exit(1 if found else 0)
