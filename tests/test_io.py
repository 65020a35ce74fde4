"""Tests of phong.io: OBJ/MTL by hand, PLY/STL/OFF/glTF via trimesh, and the errors."""

from __future__ import annotations

import os
import time
from pathlib import Path

import numpy as np
import pytest

from phong.errors import InputError
from phong.io import SUPPORTED_EXTENSIONS, MeshPart, load_mesh_file
from phong.scene.mesh import Mesh

DATA = Path(__file__).parent / "data" / "io"


def write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def only(parts: list[MeshPart]) -> Mesh:
    assert len(parts) == 1
    return parts[0].mesh


def triangles(mesh: Mesh) -> np.ndarray:
    """(F, 3, 3) corner positions, to compare meshes independently of vertex order."""
    return mesh.positions[mesh.faces]


def geometric_normals(mesh: Mesh) -> np.ndarray:
    p = triangles(mesh).astype(np.float64)
    return np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])


def assert_error(path: Path, *fragments: str) -> InputError:
    with pytest.raises(InputError) as info:
        load_mesh_file(path)
    text = str(info.value)
    for fragment in (path.name, *fragments):
        assert fragment in text, f"{fragment!r} not in {text!r}"
    return info.value


# --------------------------------------------------------------------------- OBJ + MTL


def test_cube_two_materials():
    parts = load_mesh_file(DATA / "cube.obj")
    assert [p.name for p in parts] == ["red", "wood"]
    for part in parts:
        mesh = part.mesh
        assert mesh.positions.dtype == np.float32 and mesh.positions.shape == (12, 3)
        assert mesh.faces.dtype == np.int32 and mesh.faces.shape == (6, 3)
        assert mesh.normals.dtype == np.float32 and mesh.uvs.dtype == np.float32
        # CCW seen from outside: geometric normals agree with the file's vertex normals
        assert (
            np.einsum("ij,ij->i", geometric_normals(mesh), mesh.normals[mesh.faces[:, 0]]) > 0
        ).all()
        assert (np.einsum("ij,ij->i", mesh.positions, mesh.normals) > 0).all()
    red, wood = parts[0].material, parts[1].material
    assert red.name == "red"
    assert red.ambient == (0.1, 0.0, 0.0) and red.diffuse == (0.8, 0.1, 0.1)
    assert red.specular == (0.5, 0.5, 0.5) and red.shininess == 32.0 and red.ior == 1.5
    assert red.reflective == (0.5, 0.5, 0.5)  # illum 3: ray-traced reflection
    assert red.texture is None and red.transmissive == (0.0, 0.0, 0.0)
    assert red.extra["Ni"] == 1.5 and red.extra["d"] == 0.9 and red.extra["illum"] == 3
    assert wood.ambient == (0.2, 0.2, 0.2)  # GL's default: MTL gave no Ka
    assert wood.emission == (0.05, 0.05, 0.05) and wood.reflective == (0.0, 0.0, 0.0)
    # illum 2 is opaque: Tf is kept in extra but is not a transmission filter
    assert wood.transmissive == (0.0, 0.0, 0.0) and wood.extra["Tf"] == (0.1, 0.2, 0.3)
    assert wood.extra["Tr"] == 0.25 and wood.extra["d"] == 0.75 and wood.extra["illum"] == 2
    texture = str((DATA / "checker 2x2.png").resolve())
    assert os.path.samefile(wood.texture, texture) and os.path.isabs(wood.texture)
    kd = wood.extra["map_Kd"]
    assert kd["file"] == "checker 2x2.png" and os.path.samefile(kd["path"], texture)
    assert kd["options"] == {"o": (0.5, 0.5, 0.0), "s": (2.0, 2.0, 1.0), "clamp": True}
    assert wood.extra["map_bump"]["options"] == {"bm": 0.5}
    assert wood.extra["map_bump"]["file"] == "bump.png"  # every map file must exist


def test_negative_indices_are_relative(tmp_path):
    positive = write(tmp_path, "p.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n")
    negative = write(
        tmp_path, "n.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf -4 -3 -2\nf -4 -2 -1\n"
    )
    np.testing.assert_array_equal(
        triangles(only(load_mesh_file(positive))), triangles(only(load_mesh_file(negative)))
    )
    # relative to the vertices defined so far, not to the file's last one
    later = write(
        tmp_path,
        "l.obj",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 0 0\nv 6 0 0\nv 5 1 0\nf -3 -2 -1\n",
    )
    tris = triangles(only(load_mesh_file(later)))
    np.testing.assert_array_equal(tris[1], [[5, 0, 0], [6, 0, 0], [5, 1, 0]])
    vtvn = write(
        tmp_path,
        "r.obj",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
        "f -3/-3/-1 -2/-2/-1 -1/-1/-1\n",
    )
    mesh = only(load_mesh_file(vtvn))
    np.testing.assert_array_equal(mesh.uvs[mesh.faces[0]], [[0, 0], [1, 0], [0, 1]])


def test_vertex_forms(tmp_path):
    base = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 2\n"
    mesh = only(load_mesh_file(write(tmp_path, "a.obj", base + "f 1//1 2//1 3//1\n")))
    assert mesh.uvs is None
    np.testing.assert_allclose(mesh.normals, [[0, 0, 1]] * 3)  # made unit
    mesh = only(load_mesh_file(write(tmp_path, "b.obj", base + "f 1/1/1 2/2/1 3/3/1\n")))
    np.testing.assert_array_equal(mesh.uvs[mesh.faces[0]], [[0, 0], [1, 0], [0, 1]])
    assert mesh.normals is not None
    mesh = only(load_mesh_file(write(tmp_path, "c.obj", base + "f 1/3 2/2 3/1\n")))
    np.testing.assert_array_equal(mesh.uvs[mesh.faces[0]], [[0, 1], [1, 0], [0, 0]])
    assert mesh.normals is None


def test_polygons_fan_triangulated(tmp_path):
    path = write(tmp_path, "pent.obj", "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n")
    mesh = only(load_mesh_file(path))
    p = [[0, 0, 0], [1, 0, 0], [2, 1, 0], [1, 2, 0], [0, 1, 0]]
    np.testing.assert_array_equal(
        triangles(mesh), [[p[0], p[1], p[2]], [p[0], p[2], p[3]], [p[0], p[3], p[4]]]
    )
    assert (geometric_normals(mesh)[:, 2] > 0).all()


def test_continuation_crlf_comments_and_harmless_statements(tmp_path):
    text = (
        "# comment\r\nmg 1\r\no thing\r\ng part\r\ns 1\r\nv 0 0 0 1.0\r\nv 1 0 0 0.5 0.5 0.5\r\n"
        "v 0 1 0   # inline comment\r\n\r\nv 9 9 9\r\ncstype bspline\r\ndeg 3\r\nl 1 2\r\np 1\r\n"
        "f 1 \\\r\n 2 \\\r\n 3\r\n"
    )
    path = tmp_path / "c.obj"
    path.write_bytes(text.encode())
    parts = load_mesh_file(path)
    assert parts[0].material is None and parts[0].name == "part"
    mesh = only(parts)
    assert mesh.positions.shape == (3, 3)  # v 9 9 9 is unused: not kept
    np.testing.assert_array_equal(triangles(mesh)[0], [[0, 0, 0], [1, 0, 0], [0, 1, 0]])


def test_vertices_unique_per_index_triple_and_normals_dropped_when_mixed(tmp_path):
    head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvn 0 0 -1\n"
    shared = only(
        load_mesh_file(write(tmp_path, "s.obj", head + "f 1//1 2//1 3//1\nf 2//1 4//1 3//1\n"))
    )
    assert shared.positions.shape == (4, 3)
    split = only(
        load_mesh_file(write(tmp_path, "t.obj", head + "f 1//1 2//1 3//1\nf 2//2 4//2 3//2\n"))
    )
    assert split.positions.shape == (6, 3) and split.normals.shape == (6, 3)
    mixed = only(load_mesh_file(write(tmp_path, "m.obj", head + "f 1//1 2//1 3//1\nf 2 4 3\n")))
    assert mixed.normals is None and mixed.positions.shape == (4, 3)  # no split for normals


def test_degenerate_triangles(tmp_path):
    path = write(
        tmp_path, "d.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 2\nf 1 2 3\nf 1 2 4\n"
    )
    mesh = only(load_mesh_file(path))
    assert mesh.faces.shape == (2, 3)  # the repeated-index one dropped, zero-area kept


def test_mtllib_with_spaces_and_several_libraries(tmp_path):
    write(tmp_path, "my lib.mtl", "newmtl a\nKd 1 0 0\n")
    write(tmp_path, "b.mtl", "newmtl b\nKd 0 1 0\n")
    write(tmp_path, "c.mtl", "newmtl c\nKd 0 0 1\n")
    path = write(
        tmp_path,
        "m.obj",
        "mtllib my lib.mtl\nmtllib b.mtl c.mtl\nv 0 0 0\nv 1 0 0\n"
        "v 0 1 0\nf 1 2 3\nusemtl c\nf 1 3 2\nusemtl a\nf 1 2 3\n"
        "usemtl c\nf 3 2 1\n",
    )
    parts = load_mesh_file(path)
    assert [p.name for p in parts] == ["m", "c", "a"]
    assert parts[0].material is None
    assert parts[1].material.diffuse == (0.0, 0.0, 1.0) and parts[1].mesh.faces.shape == (2, 3)
    assert parts[2].material.diffuse == (1.0, 0.0, 0.0)


# --------------------------------------------------------------------------- errors


def test_unknown_extension_and_missing_file(tmp_path):
    error = assert_error(write(tmp_path, "x.dae", ""), ".dae")
    assert all(ext in str(error) for ext in SUPPORTED_EXTENSIONS)
    assert_error(tmp_path / "missing.obj", "not found")
    assert_error(tmp_path / "missing.ply", "not found")
    (tmp_path / "dir.obj").mkdir()
    assert_error(tmp_path / "dir.obj", "directory")


OBJ_HEAD = "# test\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"  # v lines are lines 2..4


@pytest.mark.parametrize(
    "body, fragments",
    [
        (
            "vt 0 0\nv 1 1 1\nv 1.0 abc 2.0\nf 1 2 3\n",
            ['line 7: expected 3 numbers after "v", got "abc"'],  # the token, not the line
        ),
        ("v 1 2\nf 1 2 3\n", ['line 5: expected 3 numbers after "v"']),
        ("vn 0 0\nf 1 2 3\n", ['line 5: expected 3 numbers after "vn"']),
        ("vt 0 x\nf 1 2 3\n", ['line 5: expected 1 to 3 numbers after "vt"']),
        ("f 1 2\n", ["line 5: expected at least 3 vertices", "got 2"]),
        ("\nf 0 1 2\n", ["line 6", "index 0"]),
        ("f 1 2 3\nf 1 2 4\n", ["line 6", "vertex index 4", "past the 3"]),
        ("f -1 -2 -4\n", ["line 5", "vertex index -4"]),
        ("f 1/1 2/1 3/1\n", ["line 5", "texture coordinate index 1", "past the 0"]),
        ("vn 0 0 1\nf 1//1 2//2 3//1\n", ["line 6", "normal index 2"]),
        ("f 1/1 2 3\n", ["line 5", "v/vt", '"2"']),
        ("f 1 2 x\n", ["line 5", 'expected vertex indices after "f"', '"x"']),
        ("f 1.0 2 3\n", ["line 5", '"1.0"']),
        ("v 1 nan 0\nf 1 2 3\n", ["line 5", "vertex 4", "non-finite"]),
        ("v 1 0 1e39\nf 1 2 3\n", ["line 5", "vertex 4", "non-finite"]),
        ("vn 0 inf 0\nf 1 2 3\n", ["line 5", "finite"]),
        ("bogus 1 2\nf 1 2 3\n", ["line 5", 'unknown OBJ statement "bogus"']),
        ("usemtl nothing\nf 1 2 3\n", ["line 5", '"nothing"', "known materials"]),
        ("mtllib nope.mtl\nf 1 2 3\n", ["line 5", "nope.mtl", "not found"]),
        ("l 1 2\np 3\n", ["no faces"]),
        ("f 1 1 2\n", ["no faces"]),
    ],
)
def test_obj_errors(tmp_path, body, fragments):
    assert_error(write(tmp_path, "bad.obj", OBJ_HEAD + body), *fragments)


def test_obj_error_line_after_continuation(tmp_path):
    path = write(tmp_path, "bad.obj", "v 0 0 \\\n 0\nv 1 0 0\nv 0 1 0\nf 1 2 \\\n 3 9\n")
    assert_error(path, "line 5", "index 9")


@pytest.mark.parametrize(
    "mtl, fragments",
    [
        (
            "newmtl a\nKd 1 x 2\n",
            ["line 2", 'expected 1 or 3 numbers (r [g b]) after "Kd"', 'got "x"'],
        ),
        ("Kd 1 1 1\n", ["line 1", 'expected "newmtl" before "Kd"']),
        ("newmtl a\n\nNs -1\n", ["line 3", ">= 0"]),
        ("newmtl a\nillum 2.5\n", ["line 2", "illum"]),
        ("newmtl a\nfoo 1\n", ["line 2", 'unknown MTL statement "foo"']),
        ("newmtl a\nmap_Kd -clamp\n", ["line 2", '"-clamp"']),
        ("newmtl a\nmap_Kd -zz 1 t.png\n", ["line 2", 'unknown option "-zz"']),
        ("newmtl a\nmap_Kd -s 1 1 1\n", ["line 2", 'expected a file name after "map_Kd"']),
        (
            "newmtl a\nKd 1 1 1\nmap_Kd -o 0 0 lost texture.png\n",
            ["line 3", "texture file not found", "lost texture.png"],
        ),
    ],
)
def test_mtl_errors(tmp_path, mtl, fragments):
    write(tmp_path, "lib.mtl", mtl)
    obj = write(tmp_path, "m.obj", "mtllib lib.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n")
    with pytest.raises(InputError) as info:
        load_mesh_file(obj)
    assert info.value.source.endswith("lib.mtl")
    for fragment in ("lib.mtl", *fragments):
        assert fragment in str(info.value)


def test_mtl_options_and_case(tmp_path):
    write(tmp_path, "t.png", "")
    write(
        tmp_path,
        "lib.mtl",
        "newmtl a b\nkd 0.5\nKS 1 1 1\nillum 5\nd -halo 0.5\n"
        "map_Kd -blendu off -mm 0 1 -imfchan r -s 2 t.png\n",
    )
    obj = write(
        tmp_path, "m.obj", "mtllib lib.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a b\nf 1 2 3\n"
    )
    material = load_mesh_file(obj)[0].material
    assert material.name == "a b" and material.diffuse == (0.5, 0.5, 0.5)
    assert material.reflective == (1.0, 1.0, 1.0)
    assert material.extra["d"] == 0.5 and material.extra["d_halo"] is True
    assert material.extra["map_Kd"]["options"] == {
        "blendu": False,
        "mm": (0.0, 1.0),
        "imfchan": "r",
        "s": (2.0,),
    }


# --------------------------------------------------------------------------- trimesh formats


def test_ply_with_and_without_normals():
    mesh = only(load_mesh_file(DATA / "quad_normals.ply"))
    assert mesh.faces.shape == (2, 3) and mesh.positions.shape == (4, 3)
    np.testing.assert_allclose(mesh.normals, [[0, 0, 1]] * 4)
    assert mesh.normals.dtype == np.float32 and mesh.faces.dtype == np.int32
    mesh = only(load_mesh_file(DATA / "quad.ply"))
    assert mesh.normals is None and mesh.uvs is None
    assert mesh.faces.shape == (2, 3)  # the 4-gon triangulated
    assert (geometric_normals(mesh)[:, 2] > 0).all()


def test_off():
    parts = load_mesh_file(DATA / "tetra.off")
    mesh = only(parts)
    assert parts[0].material is None
    assert mesh.faces.shape == (4, 3) and mesh.normals is None
    centre = mesh.positions.mean(axis=0)
    outward = triangles(mesh).mean(axis=1) - centre
    assert (np.einsum("ij,ij->i", geometric_normals(mesh), outward) > 0).all()


def test_stl(tmp_path):
    import trimesh

    trimesh.creation.box().export(tmp_path / "b.stl")
    mesh = only(load_mesh_file(tmp_path / "b.stl"))
    assert mesh.faces.shape == (12, 3) and mesh.normals is None
    assert mesh.positions.shape == (8, 3)  # corners shared, so normals can be smoothed


def test_glb(tmp_path):
    import trimesh
    from trimesh.visual.material import PBRMaterial

    trimesh.creation.box().export(tmp_path / "b.glb")
    parts = load_mesh_file(tmp_path / "b.glb")
    mesh = only(parts)
    assert mesh.faces.shape == (12, 3) and mesh.positions.shape == (8, 3)
    assert mesh.normals is None  # trimesh wrote no NORMAL: none invented

    box = trimesh.creation.box()
    _ = box.vertex_normals  # computed now, so exported as NORMAL
    box.visual = trimesh.visual.TextureVisuals(
        uv=np.zeros((8, 2)),
        material=PBRMaterial(
            baseColorFactor=[255, 0, 0, 255], metallicFactor=0.0, roughnessFactor=0.5,
            emissiveFactor=[0.1, 0.2, 0.3],
        ),
    )
    scene = trimesh.Scene()
    scene.add_geometry(
        box, node_name="moved", transform=trimesh.transformations.translation_matrix([5, 0, 0])
    )
    scene.add_geometry(box, node_name="mirrored", transform=np.diag([-1.0, 1, 1, 1]))
    scene.export(tmp_path / "s.glb")
    parts = {p.name: p for p in load_mesh_file(tmp_path / "s.glb")}
    assert set(parts) == {"moved", "mirrored"}
    moved, mirrored = parts["moved"], parts["mirrored"]
    np.testing.assert_allclose(moved.mesh.positions.mean(axis=0), [5, 0, 0], atol=1e-6)
    m = moved.material
    assert m.diffuse == (1.0, 0.0, 0.0) and m.ambient == m.diffuse
    assert m.specular == (0.04, 0.04, 0.04) and m.shininess == pytest.approx(30.0)
    assert m.emission == pytest.approx((0.1, 0.2, 0.3))
    assert m.extra["roughnessFactor"] == 0.5 and m.extra["metallicFactor"] == 0.0
    for part in (moved, mirrored):
        mesh = part.mesh
        assert mesh.uvs.shape == (len(mesh.positions), 2)
        centre = mesh.positions.mean(axis=0)
        outward = triangles(mesh).mean(axis=1) - centre
        assert (np.einsum("ij,ij->i", geometric_normals(mesh), outward) > 0).all()  # still CCW
        assert (np.einsum("ij,ij->i", mesh.normals, mesh.positions - centre) > 0).all()


def test_trimesh_format_errors(tmp_path):
    assert_error(write(tmp_path, "g.ply", "garbage\n"), "not a PLY file")
    assert_error(write(tmp_path, "e.stl", "solid x\nendsolid x\n"), "no faces")
    quad = (DATA / "quad_normals.ply").read_text()
    assert_error(write(tmp_path, "i.ply", quad.replace("3 0 2 3", "3 0 2 9")), "face 1", "vertex 9")
    assert_error(
        write(tmp_path, "n.ply", quad.replace("1 1 0 0 0 1", "1 nan 0 0 0 1")),
        "vertex 2",
        "non-finite",
    )
    off = (DATA / "tetra.off").read_text()
    assert_error(write(tmp_path, "i.off", off.replace("3 1 2 3", "3 1 2 7")), "OFF")


# --------------------------------------------------------------------------- real data


def test_stanford_bunny(real_model):
    path = real_model("stanford-bunny.obj")
    start = time.perf_counter()
    parts = load_mesh_file(path)
    seconds = time.perf_counter() - start
    print(f"\nstanford-bunny.obj loaded in {seconds:.3f} s")
    mesh = only(parts)
    assert mesh.faces.shape == (69451, 3)
    # The file defines 35,947 vertices; 1,113 of them no face uses, and a part keeps
    # only the vertices its faces use.
    assert mesh.positions.shape == (35947 - 1113, 3)
    assert mesh.normals is None and mesh.uvs is None
    assert mesh.faces.max() == len(mesh.positions) - 1


def test_spot_has_uvs(real_model):
    mesh = only(load_mesh_file(real_model("spot.obj")))
    assert mesh.faces.shape == (5856, 3) and mesh.uvs is not None and mesh.normals is None
