"""Hostile mesh files: truncated, lying and unrelated files for every reader.

Each must raise InputError naming the real cause, and quote at most a token of the file:
never a line of a file that is not of the expected format (an OBJ's mtllib may name any
file). The OBJ reader's fast (NumPy, bytes) path is compared with its line-by-line one and
with a plain reference reader written here.
"""

from __future__ import annotations

import json
import random
import struct
from pathlib import Path

import numpy as np
import pytest

import phong.io.obj as obj
from phong.errors import InputError, ResourceError
from phong.io import load_mesh_file

SECRET = "TOPSECRET-hunter2:x:0:0:root:/root:/bin/bash"
TRI = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"


def write(path: Path, data: str | bytes) -> Path:
    path.write_bytes(data.encode() if isinstance(data, str) else data)
    return path


def error(path: Path, *fragments: str) -> str:
    """The message of the InputError reading `path` raises; it holds every fragment."""
    with pytest.raises(InputError) as info:
        load_mesh_file(path)
    text = str(info.value)
    for fragment in fragments:
        assert fragment in text, f"{fragment!r} not in {text!r}"
    assert "TOPSECRET" not in text and "hunter2" not in text, text
    return text


@pytest.fixture
def secret(tmp_path: Path) -> Path:
    """A file that is not a mesh, outside the folder of the meshes."""
    (tmp_path / "meshes").mkdir()
    return write(tmp_path / "passwd", SECRET + "\nsecond line\n")


# --------------------------------------------------------------------------- OBJ and MTL


def test_mtllib_naming_another_file_quotes_nothing_of_it(tmp_path, secret):
    meshes = tmp_path / "meshes"
    path = write(meshes / "a.obj", "mtllib ../passwd\n" + TRI + "f 1 2 3\n")
    text = error(path, "passwd", "line 1", "not an MTL material library",
                 "named by mtllib on line 1 of a.obj")
    assert "second line" not in text
    write(meshes / "bin.mtl", b"newmtl a\x00\x01\x02")
    error(write(meshes / "b.obj", "mtllib bin.mtl\n" + TRI + "f 1 2 3\n"), "binary data")
    write(meshes / "long.mtl", "newmtl a\n" + "x" * 500 + " 1\n")
    text = error(write(meshes / "c.obj", "mtllib long.mtl\n" + TRI + "f 1 2 3\n"),
                 "line 2", "unknown MTL statement", '..."')
    assert "x" * 40 not in text  # the token, shortened


def test_mtllib_outside_the_folder_is_read(tmp_path):
    (tmp_path / "common").mkdir()  # a library beside the model's folder, in the test's own
    write(tmp_path / "common" / "lib.mtl", "newmtl red\nKd 1 0 0\n")
    (tmp_path / "model").mkdir()
    path = write(tmp_path / "model" / "m.obj",
                 "mtllib ../common/lib.mtl\n" + TRI + "usemtl red\nf 1 2 3\n")
    assert load_mesh_file(path)[0].material.diffuse == (1.0, 0.0, 0.0)


def test_mtllib_naming_a_folder_or_a_device(tmp_path):
    (tmp_path / "libs").mkdir()
    error(write(tmp_path / "a.obj", "mtllib libs\n" + TRI + "f 1 2 3\n"),
          "line 1", "material library is a directory", "libs")
    error(write(tmp_path / "b.obj", "mtllib /dev/null\n" + TRI + "f 1 2 3\n"),
          "line 1", "not a regular file")


def test_obj_that_is_not_an_obj_quotes_nothing(tmp_path):
    error(write(tmp_path / "s.obj", "\n# x\n" + SECRET + "\n"), "line 3", "not an OBJ file")
    error(write(tmp_path / "b.obj", TRI + "f 1 2\x00 3\n"), "line 4", "binary data")
    text = error(write(tmp_path / "l.obj", TRI + "f 1 2 3\n" + "y" * 300 + "\n"),
                 "line 5", "unknown OBJ statement")
    assert "y" * 40 not in text


@pytest.mark.parametrize(
    "tail, fragments",
    [
        ("f 1 2", ["line 4", "expected at least 3 vertices", "got 2", "truncated"]),
        ("v 1.0 2.", ["line 4", 'expected 3 numbers after "v"', "got 2", "truncated"]),
        ("f 1 2 3/", ["line 4", '"3/"', "truncated"]),
        ("f 1 2 9", ["line 4", "vertex index 9", "past the 3", "truncated"]),
    ],
)
def test_obj_cut_off_mid_line(tmp_path, tail, fragments):
    error(write(tmp_path / "t.obj", TRI + tail), *fragments)


def test_obj_without_a_final_line_end_is_read(tmp_path):
    parts = load_mesh_file(write(tmp_path / "n.obj", TRI + "f 1 2 3"))
    assert parts[0].mesh.faces.tolist() == [[0, 1, 2]]


def test_obj_faces_may_use_vertices_defined_after_them(tmp_path):
    assert len(load_mesh_file(write(tmp_path / "f.obj", "f 1 2 3\n" + TRI))[0].mesh.faces) == 1
    error(write(tmp_path / "g.obj", "f 1 2 4\n" + TRI), "line 1", "vertex index 4",
          'past the 3 "v" lines')


def test_obj_errors_name_their_line_across_chunks(tmp_path, monkeypatch):
    monkeypatch.setattr(obj, "CHUNK_BYTES", 64)
    body = TRI * 40 + "f 1 2 3\n" * 40
    for bad, where in (("f 1 2 0\n", "index 0"), ("v 1 x 3\n", '"x"'), ("f -999 1 2\n", "-999"),
                       ("usemtl none\n", '"none"')):
        for fast in (True, False):
            monkeypatch.setattr(obj, "FAST", fast)
            error(write(tmp_path / "e.obj", body + bad + TRI), "line 161", where)


def test_obj_refused_when_memory_is_short(tmp_path, monkeypatch):
    import phong.raster.request

    monkeypatch.setattr(phong.raster.request, "available_bytes", lambda: 10)
    with pytest.raises(ResourceError, match="needs about"):
        load_mesh_file(write(tmp_path / "m.obj", TRI + "f 1 2 3\n"))


def _random_obj(rng: random.Random) -> str:
    """Plain statements in every form the fast path reads, and some it leaves to the other."""
    lines, counts = ["mtllib lib.mtl"], [0, 0, 0]
    plain = rng.random() < 0.5  # only forms the fast path reads
    for _ in range(rng.randint(10, 80)):
        r = rng.random()
        if r < 0.3 or counts[0] < 3:
            w = rng.choice(["", " 1", " 0.5 0.5 0.5"]) if not plain else ""
            lines.append(f"v {rng.uniform(-1, 1):.3f} {rng.uniform(-1, 1):.3f} "
                         f"{rng.randint(-3, 3)}{w}")
            counts[0] += 1
        elif r < 0.38:
            lines.append(f"vt {rng.random():.2f} {rng.random():.2f}")
            counts[1] += 1
        elif r < 0.45:
            lines.append(f"vn {rng.randint(-1, 1)} {rng.randint(-1, 1)} {rng.randint(0, 1)}")
            counts[2] += 1
        elif r < 0.5:
            lines.append(rng.choice(["usemtl a", "usemtl b", "g part", "o thing", "s 1", "",
                                     "# note"]))
        else:
            kinds = [0] + [1] * bool(counts[1]) + [2] * bool(counts[2]) + \
                [3] * bool(counts[1] and counts[2])
            kind = rng.choice(kinds)

            def index(k: int) -> str:
                i = rng.randint(1, counts[k])
                return str(i - counts[k] - 1) if rng.random() < 0.25 else str(i)

            corners = []
            for _ in range(rng.choice([3, 3, 4, 5])):
                v = index(0)
                corners.append([v, f"{v}/{index(1) if kind in (1, 3) else ''}",
                                f"{v}//{index(2) if kind == 2 else ''}",
                                f"{v}/{index(1) if kind == 3 else ''}/"
                                f"{index(2) if kind == 3 else ''}"][kind])
            tail = "" if plain else rng.choice(["", "", " # tail"])
            lines.append("f " + " ".join(corners) + tail)
    return rng.choice(["\n", "\r\n"]).join(lines) + rng.choice(["\n", ""])


def _same(a, b) -> None:
    assert [(p.name, p.material) for p in a] == [(p.name, p.material) for p in b]
    for p, q in zip(a, b, strict=True):
        for key in ("positions", "faces", "normals", "uvs"):
            x, y = getattr(p.mesh, key), getattr(q.mesh, key)
            assert (x is None) == (y is None), key
            if x is not None:
                assert x.dtype == y.dtype and np.array_equal(x, y), key


def _reference(path: Path):
    """The OBJ semantics in plain Python: [(material name, positions, faces, uvs, normals)]."""
    v, vt, vn, faces = [], [], [], []  # faces: (material, [(v, vt, vn)])
    material = None
    for line in path.read_text().splitlines():
        words = line.split("#")[0].split()
        if not words:
            continue
        if words[0] in ("v", "vn"):
            (v if words[0] == "v" else vn).append([float(x) for x in words[1:4]])
        elif words[0] == "vt":
            vt.append([float(x) for x in words[1:3]])
        elif words[0] == "usemtl":
            material = words[1]
        elif words[0] == "f":
            corners = []
            for token in words[1:]:
                ids = (token.split("/") + ["", ""])[:3]
                counts = (len(v), len(vt), len(vn))
                corners.append(tuple(-1 if not s else int(s) - 1 if int(s) > 0
                                     else int(s) + n for s, n in zip(ids, counts, strict=True)))
            faces.append((material, corners))
    triangles = [(m, (c[0], c[j], c[j + 1])) for m, c in faces for j in range(1, len(c) - 1)]
    triangles = [(m, t) for m, t in triangles if len({c[0] for c in t}) == 3]
    out = []
    for m in dict.fromkeys(m for m, _ in triangles):
        corners = np.array([t for mm, t in triangles if mm == m]).reshape(-1, 3)
        use_vt = bool((corners[:, 1] >= 0).all())
        use_vn = bool((corners[:, 2] >= 0).all()) and all(
            np.linalg.norm(vn[i]) > 0 for i in corners[:, 2])
        key = corners[:, 0].astype(np.int64)
        if use_vt:
            key = key + corners[:, 1] * max(len(v), 1)
        if use_vn:
            key = key + corners[:, 2] * max(len(v), 1) * (max(len(vt), 1) if use_vt else 1)
        _, first, inverse = np.unique(key, return_index=True, return_inverse=True)
        unit = np.asarray(vn, dtype=np.float64).reshape(-1, 3)
        unit = unit / np.maximum(np.linalg.norm(unit, axis=1), 1e-300)[:, None]
        out.append((m, np.float32(v)[corners[first, 0]], inverse.reshape(-1, 3),
                    np.float32(vt)[corners[first, 1]] if use_vt else None,
                    unit[corners[first, 2]].astype(np.float32) if use_vn else None))
    return out


def test_obj_fast_path_equals_the_line_reader_and_the_reference(tmp_path, monkeypatch):
    write(tmp_path / "lib.mtl", "newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 1 0\n")
    rng = random.Random(7)
    fast_chunks = 0
    original = obj._fast_chunk

    def counting(*args):
        nonlocal fast_chunks
        chunk = original(*args)
        fast_chunks += chunk is not None
        return chunk

    monkeypatch.setattr(obj, "_fast_chunk", counting)
    for case in range(60):
        path = write(tmp_path / f"r{case}.obj", _random_obj(rng))
        results = []
        for fast, chunk in ((True, 1 << 20), (False, 1 << 20), (True, 61)):
            monkeypatch.setattr(obj, "FAST", fast)
            monkeypatch.setattr(obj, "CHUNK_BYTES", chunk)
            try:
                results.append(load_mesh_file(path))
            except InputError as e:  # every triangle degenerate: the same error each way
                results.append(str(e))
        if isinstance(results[0], str):
            assert results[0] == results[1] == results[2]
            continue
        _same(results[0], results[1])
        _same(results[0], results[2])
        for part, (m, positions, faces, uvs, normals) in zip(results[0], _reference(path),
                                                             strict=True):
            assert (part.material.name if part.material else None) == m
            np.testing.assert_array_equal(part.mesh.positions, positions)
            np.testing.assert_array_equal(part.mesh.faces, faces)
            for got, want in ((part.mesh.uvs, uvs), (part.mesh.normals, normals)):
                assert (got is None) == (want is None)
                if got is not None:
                    np.testing.assert_allclose(got, want, atol=1e-7)
    assert fast_chunks > 100  # the fast path did read most chunks


def test_obj_line_ends_and_continuations_across_chunks(tmp_path, monkeypatch):
    text = ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\ng one\nf 1 2 3\nf 1 \\\n 2 \\\n 4\n"
            "g two\nf -1 -2 -3\n")
    monkeypatch.setattr(obj, "CHUNK_BYTES", 1 << 20)
    want = load_mesh_file(write(tmp_path / "lf.obj", text))
    for chunk in (7, 16, 33):
        monkeypatch.setattr(obj, "CHUNK_BYTES", chunk)
        for name, variant in (("lf", text), ("crlf", text.replace("\n", "\r\n")),
                              ("cr", text.replace("\n", "\r"))):
            _same(load_mesh_file(write(tmp_path / f"{name}.obj", variant)), want)
    error(write(tmp_path / "e.obj", text.replace("f -1 -2 -3", "f -1 -2 -9")), "line 11", "-9")


# --------------------------------------------------------------------------- STL


def _binary_stl(triangles: int, header: bytes = b"binary") -> bytes:
    body = np.zeros(triangles, dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    body["v"] = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    return header.ljust(80, b" ") + struct.pack("<I", triangles) + body.tobytes()


def test_stl_binary_truncated_or_lying(tmp_path):
    assert len(load_mesh_file(write(tmp_path / "ok.stl", _binary_stl(2)))[0].mesh.faces) == 2
    data = _binary_stl(4)
    for name, blob in (("t.stl", data[:-20]), ("s.stl", b"solid" + data[5:-20])):
        text = error(write(tmp_path / name, blob),
                     "binary STL header declares 4 triangles, file holds 3", "truncated")
        assert "charset" not in text
    error(write(tmp_path / "more.stl", data + b"\0" * 50),
          "header declares 4 triangles, file holds 5")
    error(write(tmp_path / "short.stl", data[:60]), "binary STL of 60 bytes", "at least 84")


def test_stl_ascii_truncated(tmp_path):
    facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n" \
            "endloop\nendfacet\n"
    text = "solid x\n" + facet * 2 + "endsolid x\n"
    assert len(load_mesh_file(write(tmp_path / "ok.stl", text))[0].mesh.faces) == 2
    error(write(tmp_path / "t.stl", text[: text.index("endloop", 100)]),
          "ASCII STL truncated", '2 "facet" begun, 1 ended, no "endsolid"')
    error(write(tmp_path / "v.stl", text.replace("vertex 0 1 0\n", "", 1)),
          '5 "vertex" lines for 2 facets')


# --------------------------------------------------------------------------- PLY

PLY = ("ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 4\nproperty float x\n"
       "property float y\nproperty float z\nelement face 2\n"
       "property list uchar int vertex_indices\nend_header\n"
       "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n")  # the body starts on line 11


def test_ply_ascii_truncated_or_lying(tmp_path):
    assert len(load_mesh_file(write(tmp_path / "ok.ply", PLY))[0].mesh.faces) == 2
    error(write(tmp_path / "f.ply", PLY[: PLY.index("3 0 2 3")]), "ASCII PLY truncated",
          "header declares 4 vertex and 2 face rows, the body holds 4 and 1")
    error(write(tmp_path / "v.ply", PLY[: PLY.index("0 1 0\n")]),
          "the body holds 3 and 0")
    error(write(tmp_path / "l.ply", PLY.replace("3 0 2 3", "255 0 2 3")), "line 16",
          'face 1 (counting from 0) declares 255 items in its list "vertex_indices", its line '
          "gives 3")
    error(write(tmp_path / "r.ply", PLY.replace("1 1 0\n", "1 1\n")), "line 13",
          "vertex 2 (counting from 0) has 2 values on its line; its properties declare 3")
    error(write(tmp_path / "n.ply", PLY.replace("3 0 2 3", "3 0 2 x")), "line 16",
          'expected numbers, got "x"')


def test_ply_header_lies(tmp_path):
    error(write(tmp_path / "s.ply", SECRET + "\n" + PLY), "not a PLY file")
    error(write(tmp_path / "e.ply", PLY.replace("end_header", "end_head")),
          'no "end_header" line')
    error(write(tmp_path / "t.ply", PLY.replace("float z", "quad z")), "line 7", '"quad"')


def _binary_ply(counts: list[int], order: str = "<") -> bytes:
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
              "property float y\nproperty float z\nelement face 2\n"
              "property list uchar int vertex_indices\nend_header\n")
    vertices = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], order + "f4").tobytes()
    faces = b"".join(bytes([n]) + np.arange(n, dtype=order + "i4").tobytes() for n in counts)
    return header.encode() + vertices + faces


def test_ply_binary_truncated_or_lying(tmp_path):
    data = _binary_ply([3, 3])
    assert len(load_mesh_file(write(tmp_path / "ok.ply", data))[0].mesh.faces) == 2
    error(write(tmp_path / "t.ply", data[:-5]), "binary PLY truncated",
          "header declares 4 vertex and 2 face rows, the body holds 4 and 1")
    error(write(tmp_path / "v.ply", data[: len(data) - 26 - 20]), "the body holds 2 and 0")
    error(write(tmp_path / "m.ply", _binary_ply([3, 4])), "face 1", "has 4 items",
          "different lengths")
    error(write(tmp_path / "x.ply", data + b"\0" * 7), "7 bytes more")
    error(write(tmp_path / "c.ply", data[: data.index(b"end_header") + 11 + 48]),
          "body ends in the first face row")


# --------------------------------------------------------------------------- OFF

OFF = "OFF\n# a tetrahedron\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n" \
      "3 1 2 3\n"  # faces on lines 8..11


def test_off_truncated_or_lying(tmp_path):
    assert len(load_mesh_file(write(tmp_path / "ok.off", OFF))[0].mesh.faces) == 4
    error(write(tmp_path / "f.off", OFF.replace("4 4 6", "4 9 6")),
          "OFF header declares 9 faces, file holds 4")
    error(write(tmp_path / "t.off", OFF[: OFF.index("3 0 3 2")]),
          "OFF header declares 4 faces, file holds 2")
    error(write(tmp_path / "v.off", OFF.replace("4 4 6", "9 4 6")),
          "OFF header declares 9 vertices, file holds 8")
    error(write(tmp_path / "n.off", OFF.replace("3 0 1 3", "4 0 1 3")), "line 9",
          "OFF face 1 (counting from 0) declares 4 vertices, gives 3")
    error(write(tmp_path / "s.off", SECRET + "\n" + OFF), "not an OFF file")
    error(write(tmp_path / "c.off", "OFF\nfour 4 6\n"), "line 2", "counts")


# --------------------------------------------------------------------------- glTF and GLB


@pytest.fixture
def box_gltf(tmp_path: Path) -> dict:
    import trimesh

    files = trimesh.creation.box().export(file_type="gltf")
    for name, data in files.items():
        write(tmp_path / name, data)
    return json.loads(files["model.gltf"])


def test_gltf_invalid_json_and_missing_buffers(tmp_path, box_gltf):
    assert len(load_mesh_file(tmp_path / "model.gltf")[0].mesh.faces) == 12
    text = json.dumps(box_gltf, indent=1)
    error(write(tmp_path / "j.gltf", text[:200]), "not valid JSON", "line ", "column")
    error(write(tmp_path / "s.gltf", SECRET), "not valid JSON: Expecting value at line 1")

    def variant(name: str, change) -> Path:
        tree = json.loads(text)
        change(tree)
        return write(tmp_path / name, json.dumps(tree))

    uri = box_gltf["buffers"][0]["uri"]
    error(variant("m.gltf", lambda t: t["buffers"][0].update(uri="missing.bin")),
          "key buffers[0].uri", "buffer file not found", "missing.bin")
    error(variant("d.gltf", lambda t: t["buffers"][0].update(uri=".")), "is a directory")
    error(variant("o.gltf", lambda t: t["buffers"][0].update(uri="../../passwd")),
          "outside the glTF's folder")
    error(variant("l.gltf", lambda t: t["buffers"][0].update(byteLength=10**6)),
          "buffer declares 1000000 bytes, its file holds", uri)
    error(variant("v.gltf", lambda t: t["bufferViews"][0].update(byteLength=10**6)),
          "key bufferViews[0]", "past the")
    error(variant("a.gltf", lambda t: t["accessors"][0].update(count=10**6)),
          "key accessors[0]", "needs")


def test_glb_truncated_or_lying(tmp_path):
    import trimesh

    data = trimesh.creation.box().export(file_type="glb")
    assert len(load_mesh_file(write(tmp_path / "ok.glb", data))[0].mesh.faces) == 12
    error(write(tmp_path / "t.glb", data[:-20]),
          f"GLB header declares {len(data)} bytes, file holds {len(data) - 20}")
    error(write(tmp_path / "s.glb", SECRET.encode() + data), "not a GLB file")
    n = struct.unpack("<I", data[12:16])[0]
    lie = bytearray(data)
    lie[20 + n : 24 + n] = struct.pack("<I", 10**6)
    error(write(tmp_path / "c.glb", bytes(lie)), "chunk 1", "declares 1000000 bytes")
    bad = bytearray(data)
    bad[20] = ord("#")
    error(write(tmp_path / "j.glb", bytes(bad)), "JSON chunk is not valid JSON")
    tree = json.loads(data[20 : 20 + n])
    binary = data[28 + n :]
    assert len(load_mesh_file(write(tmp_path / "re.glb", _glb(tree, binary)))[0].mesh.faces) == 12
    tree["buffers"][0]["byteLength"] = len(binary) + 8
    error(write(tmp_path / "b.glb", _glb(tree, binary)),
          f"buffer declares {len(binary) + 8} bytes, the BIN chunk holds {len(binary)}")


def _glb(tree: dict, binary: bytes) -> bytes:
    """A GLB 2 file of this JSON and BIN chunk."""
    text = json.dumps(tree).encode()
    text += b" " * (-len(text) % 4)
    chunks = struct.pack("<I4s", len(text), b"JSON") + text + \
        struct.pack("<I4s", len(binary), b"BIN\0") + binary
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks
