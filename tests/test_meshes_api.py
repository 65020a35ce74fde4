"""Meshes in from Python: phong.load_mesh (every mesh format, with its materials) and the
trimesh bridge (Mesh.from_trimesh / Mesh.to_trimesh), checked against the scene files'
objects and against trimesh's own arrays."""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np
import pytest
import trimesh

import phong
from phong.errors import InputError

DATA = Path(__file__).parent / "data" / "io"


def test_load_mesh_obj_keeps_its_materials():
    objs = phong.load_mesh(DATA / "cube.obj")
    assert [o.material.name for o in objs] == ["red", "wood"]
    red = objs[0].material
    assert red.diffuse == (0.8, 0.1, 0.1) and red.shininess == 32.0
    assert sum(o.mesh.faces.shape[0] for o in objs) == 12  # 6 quads as triangles
    assert all(isinstance(o, phong.Object) for o in objs)


@pytest.mark.parametrize("name", ["quad.ply", "quad_normals.ply", "tetra.off"])
def test_load_mesh_other_formats_take_the_default_material(name):
    objs = phong.load_mesh(DATA / name)
    assert objs and all(o.material == phong.Material() for o in objs)
    assert all(o.mesh.faces.shape[0] > 0 for o in objs)


@pytest.mark.filterwarnings("ignore:textures")
def test_load_mesh_equals_the_scene_files_objects(tmp_path):
    (tmp_path / "s.toml").write_text(textwrap.dedent(f"""
        [[objects]]
        mesh = "{(DATA / 'cube.obj').as_posix()}"
        translate = [1, 2, 3]
        crease_angle = 10
        """))
    from_file = phong.load_scene(tmp_path / "s.toml").objects
    xf = phong.transform_matrix(translate=(1, 2, 3))
    from_python = phong.load_mesh(DATA / "cube.obj", transform=xf, crease_angle=10)
    assert len(from_file) == len(from_python) == 2
    for a, b in zip(from_file, from_python, strict=True):
        assert np.array_equal(a.mesh.positions, b.mesh.positions)
        assert np.array_equal(a.mesh.faces, b.mesh.faces)
        assert a.material == b.material and a.crease_angle == b.crease_angle
        assert np.array_equal(a.transform, b.transform)
    scene = phong.Scene(objects=from_python)
    img = phong.render(scene, width=32, height=24)
    ref = phong.render(phong.Scene(objects=from_file), width=32, height=24)
    assert np.array_equal(img.rgb, ref.rgb)


def test_load_mesh_errors_name_the_file(tmp_path):
    with pytest.raises(InputError, match="file not found"):
        phong.load_mesh(tmp_path / "missing.obj")
    bad = tmp_path / "bad.off"
    bad.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")
    with pytest.raises(InputError) as e:
        phong.load_mesh(bad)
    assert "bad.off" in str(e.value)


def test_trimesh_round_trip_is_vertex_for_vertex():
    tm = trimesh.creation.icosphere(subdivisions=2)
    assert phong.Mesh.from_trimesh(tm).normals is None  # phong computes them, with creases
    mesh = phong.Mesh.from_trimesh(tm, normals=True)  # trimesh's
    assert np.array_equal(mesh.positions, tm.vertices.astype(np.float32))
    assert np.array_equal(mesh.faces, tm.faces)
    np.testing.assert_allclose(mesh.normals, tm.vertex_normals, atol=1e-6)
    back = mesh.to_trimesh()
    assert isinstance(back, trimesh.Trimesh)
    assert np.array_equal(back.faces, tm.faces)
    np.testing.assert_allclose(back.vertices, tm.vertices, atol=1e-6)
    np.testing.assert_allclose(back.vertex_normals, tm.vertex_normals, atol=1e-6)
    np.testing.assert_allclose(mesh.bounds, tm.bounds, atol=1e-6)


def test_trimesh_without_normals_and_with_uvs():
    box = trimesh.creation.box()
    mesh = phong.Mesh.from_trimesh(box)
    assert mesh.normals is None and mesh.faces.shape == (12, 3)
    box.vertex_normals  # noqa: B018 (trimesh caches them: nothing changes for phong)
    assert phong.Mesh.from_trimesh(box).normals is None
    ico = trimesh.creation.icosphere(1)
    ico.vertex_normals  # noqa: B018
    ico.vertices[:, 0] *= -1  # an edit after the cache: trimesh recomputes, so does phong
    np.testing.assert_allclose(phong.Mesh.from_trimesh(ico, normals=True).normals,
                               ico.vertex_normals, atol=1e-6)
    spot_like = phong.load_mesh(DATA / "cube.obj")[0].mesh
    assert spot_like.uvs is not None
    tm = spot_like.to_trimesh()
    np.testing.assert_allclose(tm.visual.uv, spot_like.uvs)
    assert np.array_equal(phong.Mesh.from_trimesh(tm).uvs, spot_like.uvs)


def test_trimesh_scene_is_flattened_with_its_transforms():
    scene = trimesh.Scene()
    scene.add_geometry(trimesh.creation.box(), transform=trimesh.transformations.
                       translation_matrix([10, 0, 0]))
    scene.add_geometry(trimesh.creation.box())
    mesh = phong.Mesh.from_trimesh(scene)
    assert mesh.faces.shape == (24, 3)
    np.testing.assert_allclose(mesh.bounds, [[-0.5, -0.5, -0.5], [10.5, 0.5, 0.5]])


def test_from_trimesh_refuses_what_has_no_triangles():
    with pytest.raises(InputError, match="expected a trimesh.Trimesh"):
        phong.Mesh.from_trimesh(trimesh.PointCloud(np.zeros((3, 3))))
    with pytest.raises(InputError, match="no triangle mesh"):
        phong.Mesh.from_trimesh(trimesh.Scene())
    with pytest.raises(InputError, match="expected a trimesh"):
        phong.Mesh.from_trimesh("bunny.obj")


def test_repr_of_meshes_and_objects_is_one_line():
    obj = phong.load_mesh(DATA / "cube.obj")[0]
    assert "\n" not in repr(obj) and "\n" not in repr(obj.mesh)
    assert repr(obj.mesh).startswith("Mesh(") and "triangles" in repr(obj.mesh)


def test_trimesh_vertex_colours_are_kept():
    box = trimesh.creation.box()
    box.visual.vertex_colors = [255, 0, 0, 255]
    mesh = phong.Mesh.from_trimesh(box)
    np.testing.assert_array_equal(mesh.colors, np.tile([1.0, 0.0, 0.0, 1.0], (8, 1)))
    with pytest.raises(InputError, match="normals"):
        phong.Mesh.from_trimesh(box, normals="yes")


def test_a_ply_with_vertex_colours_keeps_them(tmp_path):
    box = trimesh.creation.box()
    box.visual.vertex_colors = [255, 0, 0, 255]
    box.export(tmp_path / "red.ply")
    objs = phong.load_mesh(tmp_path / "red.ply")
    assert objs[0].mesh.faces.shape == (12, 3)
    np.testing.assert_array_equal(objs[0].mesh.colors[:, :3], np.tile([1.0, 0, 0], (8, 1)))


def _gzip(path, data: bytes):
    import gzip

    with gzip.open(path, "wb") as f:
        f.write(data)
    return path


def test_gzip_compressed_meshes_read_as_the_plain_file(tmp_path):
    import tempfile

    plain = DATA / "quad_normals.ply"
    gz = _gzip(tmp_path / "quad.ply.gz", plain.read_bytes())
    before = set(Path(tempfile.gettempdir()).glob("phong-mesh-*"))
    a, b = phong.load_mesh(plain)[0].mesh, phong.load_mesh(gz)[0].mesh
    assert np.array_equal(a.positions, b.positions) and np.array_equal(a.faces, b.faces)
    assert np.array_equal(a.normals, b.normals)
    assert set(Path(tempfile.gettempdir()).glob("phong-mesh-*")) == before  # no debris
    (tmp_path / "s.toml").write_text('[[objects]]\nmesh = "quad.ply.gz"\n')
    assert phong.load_scene(tmp_path / "s.toml").objects[0].mesh.faces.shape == a.faces.shape


def test_bad_gzip_meshes_are_named_with_the_reason(tmp_path):
    data = (DATA / "tetra.off").read_bytes()
    whole = _gzip(tmp_path / "t.off.gz", data).read_bytes()
    (tmp_path / "cut.off.gz").write_bytes(whole[: len(whole) // 2])
    with pytest.raises(InputError, match="cut off") as e:
        phong.load_mesh(tmp_path / "cut.off.gz")
    assert e.value.source == str(tmp_path / "cut.off.gz")
    (tmp_path / "plain.off.gz").write_bytes(data)
    with pytest.raises(InputError, match="not valid gzip"):
        phong.load_mesh(tmp_path / "plain.off.gz")
    _gzip(tmp_path / "broken.off.gz", b"OFF\n3 1 0\n0 0 0\n1 0 0\n")
    with pytest.raises(InputError) as e:
        phong.load_mesh(tmp_path / "broken.off.gz")
    assert e.value.source == str(tmp_path / "broken.off.gz")
    assert "phong-mesh-" not in str(e.value)
    _gzip(tmp_path / "m.obj.gz", (DATA / "cube.obj").read_bytes())
    with pytest.raises(InputError, match="keep those uncompressed"):
        phong.load_mesh(tmp_path / "m.obj.gz")


@pytest.mark.filterwarnings("ignore::phong.errors.PhongWarning")
@pytest.mark.parametrize("bad", [None, 3, b"x.ply", ["x.ply"]])
def test_a_path_that_is_no_path_is_named(bad):
    img = phong.render(phong.Scene(), 4, 4, passes=("mask",))
    for call in (lambda: phong.load_mesh(bad), lambda: phong.load_scene(bad),
                 lambda: img.save(bad), lambda: img.save_pass("mask", bad)):
        with pytest.raises(InputError, match="expected a file path") as e:
            call()
        assert e.value.where == "argument path"
