"""Hostile inputs, run where a crash is seen: `python tests/hostile/driver.py TARGET N SEED`.

Each target draws N examples with hypothesis (seeded: the same SEED gives the same inputs)
and feeds them to phong: random shapes, dtypes and values into Mesh, Material, Light,
Camera and render ("scene"); random sequences of GL calls with hostile arguments ("gl");
random client arrays into glVertexPointer/glDrawElements/glCallLists ("gl_arrays"); the
lecture's picture functions with hostile arguments ("pictures"). Each
example must end in a PhongError (InputError, ResourceError, GLArgumentError, GLError) or a
finite image; any other exception, a NumPy warning, or a crash (seen by the test that runs
this file in a subprocess: a segfault ends the process) fails. Before each example the driver
writes it to stderr, so that a crash leaves the input that caused it as the last line.
"""

from __future__ import annotations

import sys
import warnings

import numpy as np
from hypothesis import HealthCheck, given, seed, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import phong
import phong.scene.shapes
from phong import Camera, Light, LightModel, Material, Mesh, Object, Scene
from phong.errors import PhongError, PhongWarning

HOSTILE_FLOATS = [0.0, -0.0, 1.0, -1.0, 0.5, 1e-8, 1e-320, 1e20, 3.5e38, 1e308, -1e308,
                  float("nan"), float("inf"), float("-inf"), 128.0, 129.0, 180.0, 90.0]
HOSTILE_INTS = [0, 1, -1, 2, 3, 2**31 - 1, 2**31, 2**32, 2**63 - 1, -2**63, 2**64 - 1]
ODD = ["a", None, b"ab", 1j, object(), {}, [], 10**400, "1.0"]

reals = st.one_of(st.sampled_from(HOSTILE_FLOATS),
                  st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False))
numbers = st.one_of(reals, st.sampled_from(HOSTILE_INTS), st.booleans())
anything = st.one_of(numbers, st.sampled_from(ODD))
DTYPES = [np.float32, np.float64, np.float16, np.int8, np.uint8, np.int16, np.uint16,
          np.int32, np.uint32, np.int64, np.uint64, np.bool_, np.complex64]


def hostile_triple(draw) -> object:
    """(x, y, z) of hostile numbers, sometimes of the wrong length or not a sequence."""
    k = draw(st.sampled_from([3, 3, 3, 4, 2, 0]))
    if draw(st.integers(0, 5)) == 0:
        return draw(anything)
    return tuple(draw(numbers if draw(st.integers(0, 9)) else anything) for _ in range(k))


def hostile_scalar(draw) -> object:
    return draw(numbers if draw(st.integers(0, 5)) else anything)


def unit(lo: float = 0.0, hi: float = 1.0):
    return st.floats(lo, hi)


def rgb(draw) -> tuple:
    return tuple(draw(unit()) for _ in range(3))


def xyz(draw, lo: float = -4.0, hi: float = 4.0) -> tuple:
    return tuple(draw(unit(lo, hi)) for _ in range(3))


@st.composite
def arrays(draw, rows: int, cols: list[int], values) -> object:
    dtype = draw(st.sampled_from(DTYPES))
    shape = draw(st.sampled_from([(rows, c) for c in cols] + [(rows,), (rows, 3, 1), ()]))
    raw = draw(hnp.arrays(np.float64, shape, elements=values))
    with np.errstate(all="ignore"):
        a = raw.astype(dtype)
    if draw(st.booleans()) and a.ndim == 2 and a.shape[0] > 1:
        a = a[::-1]  # not contiguous
    return a


@st.composite
def hostile_meshes(draw) -> tuple:
    """positions, faces, normals, uvs of random shapes, dtypes and values."""
    n = draw(st.integers(0, 9))
    positions = draw(arrays(n, [3, 3, 3, 2, 4], reals))
    m = draw(st.integers(0, 6))
    index_values = st.one_of(st.integers(-2, n + 2), st.sampled_from([2**31, 2**40, -2**40]))
    faces = draw(arrays(m, [3, 3, 3, 4, 2], index_values.map(float)))
    normals = draw(st.one_of(st.none(), arrays(n, [3, 2], reals)))
    uvs = draw(st.one_of(st.none(), arrays(n, [2, 3], reals)))
    return positions, faces, normals, uvs


@st.composite
def valid_meshes(draw) -> tuple:
    """A small sphere, scaled from tiny to huge, or a few random (possibly degenerate)
    triangles."""
    from phong.scene.shapes import sphere

    if draw(st.booleans()):
        m = sphere(slices=6, stacks=4)
        scale = draw(st.sampled_from([1.0, 1.0, 1e-30, 1e-8, 1e8, 1e30, 1e38]))
        return m.positions.astype(np.float64) * scale, m.faces, None, None
    n = draw(st.integers(3, 8))
    positions = draw(hnp.arrays(np.float64, (n, 3), elements=unit(-2.0, 2.0)))
    faces = draw(hnp.arrays(np.int64, (draw(st.integers(0, 5)), 3), elements=st.integers(0, n - 1)))
    return positions, faces, None, None


def fields(draw, valid: dict, hostile: dict) -> dict:
    """The valid values, each kept or dropped (its default), with `hostile` replacing some."""
    kw = {k: v for k, v in valid.items() if draw(st.booleans())}
    return kw | hostile


SPOTS = ["mesh", "material", "light", "model", "camera", "transform", "render"]


@st.composite
def scenes(draw) -> dict:
    """A valid scene and render call with up to two hostile spots (none a tenth of the time):
    the hostile values reach whatever the valid rest lets them reach."""
    spots = set() if draw(st.integers(0, 9)) == 0 else set(
        draw(st.lists(st.sampled_from(SPOTS), min_size=1, max_size=2)))

    def bad(spot: str, names: list[str], kind) -> dict:
        if spot not in spots:
            return {}
        name = draw(st.sampled_from(names))
        return {name: kind(draw)}

    material = fields(draw, {"ambient": rgb(draw), "diffuse": rgb(draw), "specular": rgb(draw),
                             "emission": rgb(draw), "shininess": draw(unit(0.0, 128.0)),
                             "reflective": rgb(draw), "transmissive": rgb(draw),
                             "ior": draw(unit(1.0, 2.5))},
                      bad("material", ["ambient", "diffuse", "specular", "emission",
                                       "reflective", "transmissive"], hostile_triple)
                      | bad("material", ["shininess", "ior"], hostile_scalar))
    light = fields(draw, {"type": draw(st.sampled_from(["directional", "point", "spot"])),
                          "position": xyz(draw), "direction": xyz(draw), "ambient": rgb(draw),
                          "diffuse": rgb(draw), "specular": rgb(draw),
                          "attenuation": (draw(unit(0.1, 2.0)), draw(unit()), draw(unit())),
                          "spot_direction": xyz(draw), "spot_cutoff": draw(unit(0.0, 90.0)),
                          "spot_exponent": draw(unit(0.0, 128.0))},
                   bad("light", ["position", "direction", "ambient", "diffuse", "specular",
                                 "attenuation", "spot_direction"], hostile_triple)
                   | bad("light", ["spot_cutoff", "spot_exponent"], hostile_scalar)
                   | bad("light", ["type"], lambda d: d(st.sampled_from(["sun", 3, None]))))
    camera = fields(draw, {"eye": (0.0, 0.0, 5.0) if draw(st.booleans()) else xyz(draw, 3, 9),
                           "up": (0.0, 1.0, 0.0), "fov_y": draw(unit(10.0, 120.0)),
                           "near": draw(unit(0.01, 1.0)), "far": draw(unit(10.0, 1000.0)),
                           "projection": draw(st.sampled_from(["perspective", "ortho"])),
                           "height": draw(unit(0.5, 5.0))},
                    bad("camera", ["eye", "target", "up"], hostile_triple)
                    | bad("camera", ["fov_y", "near", "far", "height"], hostile_scalar)
                    | bad("camera", ["projection"], lambda d: d(st.sampled_from(["fish", 1]))))
    render = fields(draw, {"shading": draw(st.sampled_from(["phong", "gouraud", "flat",
                                                             "constant"])),
                           "samples": draw(st.sampled_from([1, 4])),
                           "background": rgb(draw), "cull": draw(st.booleans()),
                           "specular": draw(st.sampled_from(["phong", "blinn"]))},
                    bad("render", ["shading", "samples", "cull", "specular"],
                        lambda d: d(st.sampled_from(["toon", 0, -1, 3, 2.0, True, "yes", None,
                                                     2**40])))
                    | bad("render", ["background"], hostile_triple)
                    | bad("render", ["width", "height"], lambda d: d(st.sampled_from(
                        [0, -3, 2.5, 2**40, 2**31, True, "8", 16385]))))
    model = fields(draw, {"ambient": rgb(draw), "two_side": draw(st.booleans()),
                          "local_viewer": draw(st.booleans())},
                   bad("model", ["ambient"], hostile_triple))
    transform = None
    if "transform" in spots:
        transform = draw(arrays(4, [4, 4, 3], reals))
    elif draw(st.booleans()):
        transform = phong.transform_matrix(translate=xyz(draw, -1, 1),
                                           rotate=xyz(draw, -180, 180),
                                           scale=draw(st.sampled_from([1.0, 0.5, 2.0, 0.0])))
    return {"mesh": draw(hostile_meshes() if "mesh" in spots else valid_meshes()),
            "material": material, "light": light, "model": model, "camera": camera,
            "transform": transform, "render": render}


def run_scene(example: dict) -> None:
    """Build and render one example: InputError/ResourceError, or a finite image (not
    clamped: render's default keeps values above 1)."""
    try:
        mesh = Mesh(*example["mesh"])
        obj = Object(mesh, Material(**example["material"]),
                     **({} if example["transform"] is None
                        else {"transform": example["transform"]}))
        scene = Scene(camera=Camera(**example["camera"]), lights=[Light(**example["light"])],
                      light_model=LightModel(**example["model"]), objects=[obj])
        kw = dict(example["render"])
        width, height = kw.pop("width", 8), kw.pop("height", 6)
        img = phong.render(scene, width, height, **kw)
    except PhongError:
        return
    RENDERED[0] += 1
    rgb = np.asarray(img.rgb)
    assert np.isfinite(rgb).all(), "non-finite pixels"
    assert np.isfinite(np.asarray(img.depth)).all(), "non-finite depth"


# ----------------------------------------------------------------------------------- GL
def _gl_argument(draw, kind: str):
    if kind == "i":
        return draw(st.one_of(st.sampled_from(GL_ENUMS), st.sampled_from(HOSTILE_INTS),
                              st.integers(-3, 40), st.booleans(),
                              st.sampled_from(HOSTILE_FLOATS[:4] + ODD[:3])))
    if kind == "f":
        return draw(st.one_of(reals, reals, st.sampled_from(HOSTILE_INTS + ODD[:4])))
    if kind in "vp":
        n = draw(st.sampled_from([0, 1, 2, 3, 4, 9, 16, 17, 36]))
        how = draw(st.integers(0, 5))
        if how == 0:
            return [draw(anything) for _ in range(n)]
        if how == 1:
            return bytes(draw(st.binary(min_size=n * 4, max_size=n * 4)))
        if how == 2:
            return draw(anything)
        return draw(arrays(n, [1, 3, 4], st.one_of(reals, st.integers(-4, 40).map(float))))
    if kind == "q":
        return draw(st.sampled_from(["quadric", "quadric", None, 1]))
    return draw(st.sampled_from([None, 1, "a"]))


@st.composite
def gl_programs(draw) -> list:
    from phong.gl.api.signatures import SIGNATURES

    names = sorted(SIGNATURES)
    calls = []
    for _ in range(draw(st.integers(1, 30))):
        if draw(st.integers(0, 5)) == 0:
            name = draw(st.sampled_from(["glBegin", "glEnd", "glVertex3f", "glNormal3f",
                                         "glColor3f", "glDrawArrays", "glDrawElements",
                                         "glEnableClientState", "glVertexPointer"]))
        else:
            name = draw(st.sampled_from(names))
        required, _, optional = SIGNATURES[name].partition("|")
        kinds = [k for k in required if not k.isdigit()]
        if optional and draw(st.booleans()):
            kinds += [k for k in optional if not k.isdigit()]
        calls.append((name, [_gl_argument(draw, k) for k in kinds]))
    return calls


@st.composite
def gl_array_programs(draw) -> list:
    """Client arrays into the array draw calls: the pointers, then a draw."""
    from phong.gl import constants as C

    n = draw(st.integers(0, 12))
    calls: list = [("glEnableClientState", [C.GL_VERTEX_ARRAY])]
    for name, enum in (("glNormalPointer", C.GL_NORMAL_ARRAY),
                       ("glColorPointer", C.GL_COLOR_ARRAY)):
        if draw(st.booleans()):
            calls.append(("glEnableClientState", [enum]))
            args = [draw(st.sampled_from([C.GL_FLOAT, C.GL_DOUBLE, C.GL_UNSIGNED_BYTE,
                                          C.GL_INT, C.GL_SHORT, 7])),
                    draw(st.sampled_from([0, 0, 4, 12, 16, 1, -4])),
                    _gl_argument(draw, "p")]
            if name == "glColorPointer":
                args.insert(0, draw(st.sampled_from([3, 4, 2, 0])))
            calls.append((name, args))
    calls.append(("glVertexPointer", [
        draw(st.sampled_from([3, 2, 4, 1, 5])),
        draw(st.sampled_from([C.GL_FLOAT, C.GL_DOUBLE, C.GL_INT, C.GL_SHORT, C.GL_BYTE])),
        draw(st.sampled_from([0, 0, 12, 24, 8, -1, 2**31])),
        draw(arrays(n, [3, 2, 4], reals))]))
    mode = draw(st.sampled_from([C.GL_TRIANGLES, C.GL_TRIANGLE_STRIP, C.GL_QUADS,
                                 C.GL_POLYGON, C.GL_TRIANGLE_FAN, C.GL_QUAD_STRIP, 99]))
    if draw(st.booleans()):
        calls.append(("glDrawArrays", [mode, draw(st.integers(-2, 4)),
                                       draw(st.sampled_from([0, 3, n, n + 1, -1, 2**31]))]))
    else:
        itype = draw(st.sampled_from([C.GL_UNSIGNED_INT, C.GL_UNSIGNED_SHORT,
                                      C.GL_UNSIGNED_BYTE, C.GL_INT, C.GL_FLOAT]))
        index_array = hnp.arrays(np.float64, draw(st.integers(0, 12)),
                                 elements=st.integers(-3, n + 3).map(float))
        index_dtype = draw(st.sampled_from([np.int32, np.uint32, np.int64, np.uint8, np.int16,
                                            np.float32]))
        indices = draw(st.one_of(
            index_array.map(lambda a: a.astype(index_dtype)),
            st.binary(max_size=48), st.lists(st.integers(-(2**40), 2**40), max_size=9)))
        calls.append(("glDrawElements", [mode, draw(st.sampled_from([0, 3, 6, 9, -1, 2**31])),
                                         itype, indices]))
    return calls


GL_ENUMS: list[int] = []
RENDERED = [0]


def run_gl(calls: list) -> None:
    """Run a GL program on a fresh context, then read the framebuffer back."""
    from phong import gl
    from phong.gl import constants as C

    ctx = gl.Context(8, 6)
    quadric = gl.gluNewQuadric()
    for name, args in calls:
        args = [quadric if isinstance(a, str) and a == "quadric" else a for a in args]
        try:
            getattr(gl, name)(*args)
        except PhongError:
            pass
    for end in (gl.glEnd, gl.glEndList, gl.glFinish):  # close what the program left open
        try:
            end()
        except PhongError:
            pass
    pixels = gl.glReadPixels(0, 0, 8, 6, C.GL_RGBA, C.GL_UNSIGNED_BYTE)
    assert isinstance(pixels, bytes) and len(pixels) == 8 * 6 * 4
    assert ctx.width == 8


PICTURE_CALLS = ("compare", "profile", "terms", "probe", "overlay", "show", "sheet")
_PICTURE_SCENE: list = []


@st.composite
def picture_calls(draw) -> tuple:
    """One of the lecture's picture functions with valid arguments and up to two hostile
    ones, on a small lit sphere scene."""
    name = draw(st.sampled_from(PICTURE_CALLS))
    size = {"width": draw(st.sampled_from([8, 12, 16])), "height": draw(st.sampled_from([8, 12]))}
    valid = {
        "compare": {"shading": "flat,phong", "specular": "blinn", "interpolation": None,
                    "method": None, "title": "t", **size},
        "profile": {"row": 3, "shading": ("gouraud",), **size},
        "terms": {"per_light": False, "only": None, "shading": "phong", **size},
        "probe": {"x": 4, "y": 4, "shading": "phong", "method": None, **size},
        "overlay": {"kinds": "wireframe,normals,lights", "on_top": False, "length": None,
                    "colors": None},
        "show": {"labels": None, "columns": None, "title": None},
        "sheet": {"columns": 4},
    }[name]
    spots = draw(st.lists(st.sampled_from(list(valid)), max_size=2, unique=True))
    hostile = {k: draw(st.one_of(anything, st.sampled_from(
        [(0, 0, 1e9, 1), (1, 2, 3), [1.0, 2.0], {"wireframe": (1e300, 0, 0)}, "glossy", -1,
         10**6, "flat,glossy", {"x": 1}, ("diffuse", 5)]))) for k in spots}
    chosen = fields(draw, valid, hostile)
    if name == "profile" and not any(k in chosen for k in ("row", "column", "line")):
        chosen["row"] = 1
    return name, chosen


def run_pictures(example: tuple) -> None:
    """A picture call: a PhongError, or a result whose pixels are finite."""
    name, kw = example
    if not _PICTURE_SCENE:
        mat = Material(diffuse=(0.6, 0.5, 0.4), specular=(0.5, 0.5, 0.5), shininess=20.0)
        _PICTURE_SCENE.append(Scene(
            camera=Camera(eye=(0, 0, 4)), objects=[Object(phong.scene.shapes.sphere(1, 12, 6),
                                                          mat)],
            lights=[Light(type="point", position=(2, 2, 3))]))
    scene = _PICTURE_SCENE[0]
    try:
        if name == "overlay":
            out = phong.overlay(phong.render(scene, 12, 8), scene, **kw).rgb
        elif name == "show":
            out = phong.show([np.zeros((4, 5, 3)), phong.render(scene, 6, 6)], **kw).image
        elif name == "sheet":
            out = phong.terms(scene, 8, 8).sheet(**kw).image
        elif name == "profile":
            prof = phong.profile(scene, **kw)
            prof.csv()
            out = np.concatenate([v.reshape(-1) for v in prof.values.values()])
        elif name == "probe":
            x, y = kw.pop("x", 1), kw.pop("y", 1)
            p = phong.probe(scene, x, y, **kw)
            p.report()
            p.to_json()
            out = np.asarray(p.value)
        elif name == "terms":
            out = phong.terms(scene, **kw).sum()
        else:
            out = phong.compare(scene, **kw).image
    except PhongError:
        return
    assert np.isfinite(np.asarray(out, dtype=np.float64)).all()
    RENDERED[0] += 1


TARGETS = {"scene": (scenes, run_scene), "gl": (gl_programs, run_gl),
           "gl_arrays": (gl_array_programs, run_gl), "pictures": (picture_calls, run_pictures)}


def main(target: str, examples: int, seed_value: int) -> None:
    from phong.gl import constants as C

    GL_ENUMS.extend(int(getattr(C, n)) for n in C.NAMES if isinstance(getattr(C, n), int))
    strategy, run = TARGETS[target]
    warnings.simplefilter("error")  # a NumPy warning leaking to the user fails
    warnings.simplefilter("ignore", PhongWarning)  # phong's own warnings are the product

    @seed(seed_value)
    @settings(max_examples=examples, deadline=None, database=None, derandomize=False,
              suppress_health_check=list(HealthCheck), print_blob=False)
    @given(strategy())
    def check(example):
        print(f"example: {example!r}"[:2000], file=sys.stderr, flush=True)
        run(example)

    check()
    print(f"{target}: {examples} examples passed ({RENDERED[0]} rendered)")


if __name__ == "__main__":
    if sys.argv[1] == "gl_all":  # every phong.gl function, not random programs: gl_all.py
        import gl_all

        sys.exit(gl_all.main(int(sys.argv[2]), int(sys.argv[3]), (sys.argv[4:] or [None])[0]))
    main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]))
