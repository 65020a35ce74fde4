"""Per-vertex colours: `Mesh(colors=...)`, and the readers that keep them (PLY, glTF, OBJ's
"v x y z r g b", trimesh), each giving exactly the colours the file holds."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import trimesh

import phong
from phong.errors import InputError, PhongWarning
from phong.io import obj
from phong.io.meshfiles import load_mesh_file
from phong.scene.mesh import Mesh, with_normals

TRI = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], dtype=np.float32)
FACES = np.array([[0, 1, 2], [1, 3, 2]])
# colours that are whole multiples of 1/255, so 8-bit files hold them exactly
RGBA8 = np.array([[255, 0, 0, 255], [0, 255, 0, 128], [0, 0, 255, 0], [51, 102, 153, 204]],
                 dtype=np.uint8)


def quad(colors) -> Mesh:
    return Mesh(TRI, FACES, colors=colors)


# --------------------------------------------------------------------------- Mesh


def test_colors_are_float32_rgba_in_0_1():
    rgb = np.array([[1, 0, 0], [0, 0.5, 0], [0, 0, 1], [0.25, 0.25, 0.25]])
    m = quad(rgb)
    assert m.colors.dtype == np.float32 and m.colors.shape == (4, 4)
    np.testing.assert_array_equal(m.colors[:, :3], rgb.astype(np.float32))
    np.testing.assert_array_equal(m.colors[:, 3], 1.0)  # RGB: opaque
    np.testing.assert_array_equal(quad(RGBA8).colors, (RGBA8 / 255.0).astype(np.float32))
    sixteen = (RGBA8.astype(np.uint16) * 257)
    np.testing.assert_array_equal(quad(sixteen).colors, quad(RGBA8).colors)
    assert quad([[0, 0, 0]] * 4).colors.tolist() == [[0, 0, 0, 1]] * 4  # ints as numbers
    assert Mesh(np.zeros((0, 3)), [], colors=[]).colors.shape == (0, 4)


def test_colors_are_kept_read_only_and_apart():
    given = np.full((4, 4), 0.5, dtype=np.float32)
    m = quad(given)
    given[:] = 0
    assert (m.colors == 0.5).all() and not m.colors.flags.writeable
    assert "colors" in repr(m) and repr(Mesh(TRI, FACES)) == "Mesh(4 vertices, 2 triangles)"
    assert repr(Mesh(TRI, FACES, uvs=np.zeros((4, 2)), colors=given)).endswith(
        "uvs and colors)")


@pytest.mark.parametrize("bad, fragment", [
    (np.zeros((4, 2)), "expected (N, 3) or (N, 4)"),
    (np.zeros((3, 3)), "3 rows for 4 vertices"),
    (np.zeros((4, 5)), "shape (4, 5)"),
    (np.full((4, 3), True), "dtype bool"),
    (np.array([["r", "g", "b"]] * 4), "expected (N, 3)"),
    (np.array([[0, 0, 0], [1.5, 0, 0], [0, 0, 0], [0, 0, 0]]), "row 1 is [1.5, 0.0, 0.0]"),
    (np.array([[0, 0, 0], [0, 0, 0], [0, -0.1, 0], [0, 0, 0]]), "row 2"),
    (np.array([[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, np.nan, 0]]), "row 3"),
    (np.array([[0, 0, np.inf, 1]] * 4), "row 0"),
    (np.array([[255, 0, 0]] * 4), "give uint8 for 0..255"),
])
def test_bad_colors_are_refused_and_named(bad, fragment):
    with pytest.raises(InputError) as e:
        quad(bad)
    assert e.value.where == "argument Mesh.colors" and fragment in str(e.value)


def test_normals_split_at_creases_carry_colours():
    cube = phong.scene.shapes.cube()
    welded = np.unique(cube.positions, axis=0, return_inverse=True)[1].reshape(-1)
    corner_rgb = np.linspace(0, 1, 8 * 3).reshape(8, 3)[welded]
    colored = Mesh(cube.positions, cube.faces, colors=corner_rgb)
    split = with_normals(colored, 30.0)
    assert split.positions.shape[0] > 8
    # each vertex keeps the colour of its position
    key = {tuple(p): tuple(c) for p, c in zip(colored.positions.tolist(),
                                              colored.colors.tolist(), strict=True)}
    assert all(key[tuple(p)] == tuple(c) for p, c in zip(split.positions.tolist(),
                                                         split.colors.tolist(), strict=True))


def test_object_color_material_is_glcolormaterial_mode():
    mesh = quad(RGBA8)
    assert phong.Object(mesh).color_material == "ambient_and_diffuse"
    for mode in ("ambient_and_diffuse", "diffuse", "ambient", "specular", "emission", "none"):
        assert phong.Object(mesh, color_material=mode).color_material == mode
    for bad in ("AMBIENT", "front", 3, None):
        with pytest.raises(InputError, match="expected one of ambient_and_diffuse") as e:
            phong.Object(mesh, color_material=bad)
        assert e.value.where == "key color_material"


# --------------------------------------------------------------------------- trimesh


def test_trimesh_round_trip_keeps_colours():
    m = quad(RGBA8)
    tm = m.to_trimesh()
    np.testing.assert_array_equal(tm.visual.vertex_colors, RGBA8)
    back = Mesh.from_trimesh(tm)
    np.testing.assert_array_equal(back.colors, m.colors)
    textured = Mesh(TRI, FACES, uvs=TRI[:, :2], colors=RGBA8)
    back = Mesh.from_trimesh(textured.to_trimesh())  # beside UVs: the "color" attribute
    np.testing.assert_array_equal(back.colors, textured.colors)
    np.testing.assert_array_equal(back.uvs, textured.uvs)
    assert Mesh.from_trimesh(Mesh(TRI, FACES).to_trimesh()).colors is None


def test_trimesh_colours_made_up_are_not_taken():
    box = trimesh.creation.box()
    _ = box.visual.vertex_colors  # trimesh answers a default grey without having colours
    assert Mesh.from_trimesh(box).colors is None
    box.visual.face_colors = [255, 0, 0, 255]
    with pytest.warns(PhongWarning, match="face colours are not kept"):
        assert Mesh.from_trimesh(box).colors is None
    red = trimesh.creation.box()
    red.visual.vertex_colors = [255, 0, 0, 255]
    scene = trimesh.Scene([red, trimesh.creation.box()])  # one has none: not made up
    assert Mesh.from_trimesh(scene).colors is None
    both = Mesh.from_trimesh(trimesh.Scene([red, red.copy()]))
    np.testing.assert_array_equal(both.colors, np.tile([1, 0, 0, 1], (16, 1)))


# --------------------------------------------------------------------------- PLY


def _ply(path, fmt: str, props: list[tuple[str, str]], rows: list[tuple]) -> None:
    """A PLY of the quad with vertex properties `props` ((type, name)) after x y z."""
    head = [f"ply\nformat {fmt} 1.0\nelement vertex {len(rows)}\nproperty float x\n"
            "property float y\nproperty float z\n"]
    head += [f"property {t} {n}\n" for t, n in props]
    head.append("element face 2\nproperty list uchar int vertex_indices\nend_header\n")
    if fmt == "ascii":
        body = "".join(" ".join(str(v) for v in r) + "\n" for r in rows)
        body += "3 0 1 2\n3 1 3 2\n"
        path.write_text("".join(head) + body)
        return
    code = {"float": "f4", "uchar": "u1", "ushort": "u2", "double": "f8"}
    dtype = np.dtype([(n, "<" + c) for n, c in
                      [("x", "f4"), ("y", "f4"), ("z", "f4")] + [(n, code[t]) for t, n in props]])
    data = np.array(rows, dtype=dtype).tobytes()
    faces = b"".join(np.uint8(3).tobytes() + np.array(f, "<i4").tobytes() for f in FACES)
    path.write_bytes("".join(head).encode() + data + faces)


@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian"])
def test_ply_vertex_colours_are_kept_exactly(tmp_path, fmt):
    rgba = [("uchar", k) for k in ("red", "green", "blue", "alpha")]
    rows = [tuple(p) + tuple(int(x) for x in c) for p, c in zip(TRI.tolist(), RGBA8,
                                                               strict=True)]
    _ply(tmp_path / "a.ply", fmt, rgba, rows)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # nothing is said to be dropped
        mesh = load_mesh_file(tmp_path / "a.ply")[0].mesh
    np.testing.assert_array_equal(mesh.colors, (RGBA8 / 255.0).astype(np.float32))
    floats = np.array([[1, 0, 0], [0, 0.1, 0], [0, 0, 0.3], [0.123456, 0.5, 0.75]])
    rows = [tuple(p) + tuple(c) for p, c in zip(TRI.tolist(), floats.tolist(), strict=True)]
    _ply(tmp_path / "f.ply", fmt, [("float", k) for k in ("red", "green", "blue")], rows)
    mesh = load_mesh_file(tmp_path / "f.ply")[0].mesh
    np.testing.assert_array_equal(mesh.colors[:, :3], floats.astype(np.float32))
    np.testing.assert_array_equal(mesh.colors[:, 3], 1.0)
    rows = [tuple(p) + (65535, 0, 257) for p in TRI.tolist()]
    _ply(tmp_path / "s.ply", fmt, [("ushort", k) for k in ("red", "green", "blue")], rows)
    mesh = load_mesh_file(tmp_path / "s.ply")[0].mesh
    np.testing.assert_array_equal(mesh.colors, np.tile(np.float32([1, 0, 257 / 65535, 1]),
                                                       (4, 1)))
    _ply(tmp_path / "n.ply", fmt, [], [tuple(p) for p in TRI.tolist()])
    assert load_mesh_file(tmp_path / "n.ply")[0].mesh.colors is None


def test_ply_colour_out_of_range_is_named(tmp_path):
    rows = [tuple(p) + (0.5, 0.5, 0.5) for p in TRI.tolist()]
    rows[2] = tuple(TRI[2].tolist()) + (0.5, 255.0, 0.5)
    _ply(tmp_path / "b.ply", "ascii", [("float", k) for k in ("red", "green", "blue")], rows)
    with pytest.raises(InputError, match=r"vertex 2 .*expected values in \[0, 1\]") as e:
        load_mesh_file(tmp_path / "b.ply")
    assert e.value.source == str(tmp_path / "b.ply")


# --------------------------------------------------------------------------- OBJ and glTF


def _obj_text(colors: np.ndarray) -> str:
    lines = [f"v {x!r} {y!r} {z!r} " + " ".join(repr(float(c)) for c in rgb)
             for (x, y, z), rgb in zip(TRI.tolist(), colors, strict=True)]
    return "\n".join(lines) + "\nf 1 2 3\nf 2 4 3\n"


def test_the_same_coloured_mesh_through_obj_ply_and_gltf_is_the_same(tmp_path):
    rgb = RGBA8[:, :3] / 255.0
    (tmp_path / "q.obj").write_text(_obj_text(rgb))
    via_obj = load_mesh_file(tmp_path / "q.obj")[0].mesh
    colored = Mesh(TRI, FACES, colors=RGBA8[:, :3])
    colored.to_trimesh().export(tmp_path / "q.glb")
    colored.to_trimesh().export(tmp_path / "q.ply")
    for other in ("q.glb", "q.ply"):
        mesh = load_mesh_file(tmp_path / other)[0].mesh
        for key in ("positions", "faces", "colors"):
            np.testing.assert_array_equal(getattr(mesh, key), getattr(via_obj, key),
                                          err_msg=f"{other} {key}")
    np.testing.assert_array_equal(via_obj.colors, colored.colors)


def _read_both(path, monkeypatch) -> list[Mesh]:
    meshes = []
    for fast in (True, False):
        monkeypatch.setattr(obj, "FAST", fast)
        meshes.append([m for m, _, _ in obj.read_obj(path)])
    return meshes


def _same(a: list[Mesh], b: list[Mesh]) -> None:
    assert len(a) == len(b)
    for x, y in zip(a, b, strict=True):
        for key in ("positions", "faces", "normals", "uvs", "colors"):
            u, v = getattr(x, key), getattr(y, key)
            assert (u is None) == (v is None), key
            if u is not None:
                np.testing.assert_array_equal(u, v, err_msg=key)


def test_obj_colours_fast_and_slow_paths_agree(tmp_path, monkeypatch):
    rng = np.random.default_rng(1)
    rgb = rng.random((4, 3))
    path = tmp_path / "c.obj"
    path.write_text(_obj_text(rgb))
    fast, slow = _read_both(path, monkeypatch)
    _same(fast, slow)
    np.testing.assert_array_equal(fast[0].colors[:, :3], rgb.astype(np.float32))
    # a comment after a statement sends the chunk to the slow path, with colours all alike
    path.write_text(_obj_text(rgb).replace("f 1 2 3", "f 1 2 3 # first"))
    _same(fast, _read_both(path, monkeypatch)[0])
    # 7 numbers are not a colour (no exporter writes "v x y z r g b a"); 4 are x y z w
    path.write_text("v 0 0 0 1\nv 1 0 0 1\nv 0 1 0 1\nv 1 1 0 0.5 0.5 0.5 1\nf 1 2 3\n")
    for m in _read_both(path, monkeypatch):
        assert m[0].colors is None


def test_obj_colours_across_chunks_and_parts(tmp_path, monkeypatch):
    monkeypatch.setattr(obj, "CHUNK_BYTES", 64)
    colored = "".join(f"v {i} 0 0 0.5 0.25 1\nv {i} 1 0 0 0 0\nv {i} 0 1 1 1 1\n"
                      for i in range(10))
    plain = "".join(f"v {i} 0 5\nv {i} 1 5\nv {i} 0 6\n" for i in range(10))
    faces_a = "".join(f"f {3 * i + 1} {3 * i + 2} {3 * i + 3}\n" for i in range(10))
    faces_b = "".join(f"f {3 * i + 31} {3 * i + 32} {3 * i + 33}\n" for i in range(10))
    mtl = tmp_path / "m.mtl"
    mtl.write_text("newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 1 0\n")
    path = tmp_path / "p.obj"
    path.write_text(f"mtllib m.mtl\n{colored}{plain}usemtl a\n{faces_a}usemtl b\n{faces_b}")
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # each part is all coloured or not at all
        fast, slow = _read_both(path, monkeypatch)
    _same(fast, slow)
    assert fast[0].colors is not None and fast[1].colors is None
    np.testing.assert_array_equal(np.unique(fast[0].colors, axis=0),
                                  [[0, 0, 0, 1], [0.5, 0.25, 1, 1], [1, 1, 1, 1]])


def test_obj_mixing_coloured_and_plain_vertices_is_white_and_said(tmp_path, monkeypatch):
    path = tmp_path / "m.obj"
    path.write_text("v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0 0 0 1\nv 1 1 0\nf 1 2 3\nf 2 4 3\n")
    with pytest.warns(PhongWarning, match='2 of the 4 vertices of part "m" have no colour'):
        fast, slow = _read_both(path, monkeypatch)
    _same(fast, slow)
    np.testing.assert_array_equal(fast[0].colors, [[1, 0, 0, 1], [1, 1, 1, 1], [0, 0, 1, 1],
                                                   [1, 1, 1, 1]])


@pytest.mark.parametrize("bad, token", [("1.5", '"1.5"'), ("-0.1", '"-0.1"'), ("nan", '"nan"'),
                                        ("255", '"255"')])
def test_obj_colour_out_of_range_names_its_line(tmp_path, monkeypatch, bad, token):
    path = tmp_path / "b.obj"
    path.write_text(f"v 0 0 0 1 0 0\nv 1 0 0 0 {bad} 0\nv 0 1 0 0 0 1\nf 1 2 3\n")
    for fast in (True, False):
        monkeypatch.setattr(obj, "FAST", fast)
        with pytest.raises(InputError, match="vertex 2 has a colour component") as e:
            load_mesh_file(path)
        assert e.value.where == "line 2" and token in str(e.value)
