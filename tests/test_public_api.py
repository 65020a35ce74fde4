"""The public API is discoverable: every public function, method and class of `phong`
(and of the modules the README names) has a docstring and type hints on every argument
and its result, so help(), IDEs and mypy show what goes in and what comes out."""

from __future__ import annotations

import inspect

import pytest

import phong
import phong.io
import phong.raster
import phong.scene.shapes

MODULES = [(phong, phong.__all__), (phong.scene.shapes, None), (phong.raster, None),
           (phong.io, None)]


def _public():
    seen = set()
    for module, names in MODULES:
        for name in names or getattr(module, "__all__", None) or dir(module):
            obj = getattr(module, name)
            if name.startswith("_") or not callable(obj) or id(obj) in seen:
                continue
            if getattr(obj, "__module__", "").split(".")[0] != "phong":
                continue
            seen.add(id(obj))
            yield f"{module.__name__}.{name}", obj
            if inspect.isclass(obj):
                for key, member in vars(obj).items():
                    if key.startswith("_"):
                        continue
                    if isinstance(member, classmethod | staticmethod):
                        member = member.__func__
                    if inspect.isfunction(member) or isinstance(member, property):
                        yield f"{module.__name__}.{name}.{key}", member


PUBLIC = list(_public())


@pytest.mark.parametrize("name,obj", PUBLIC, ids=[n for n, _ in PUBLIC])
def test_documented_and_typed(name, obj):
    fn = obj.fget if isinstance(obj, property) else obj
    assert (fn.__doc__ or "").strip(), f"{name} has no docstring"
    if inspect.isclass(fn) or not inspect.isfunction(fn):
        return
    sig = inspect.signature(fn)
    untyped = [p.name for p in sig.parameters.values()
               if p.name not in ("self", "cls") and p.annotation is inspect.Parameter.empty
               and p.kind not in (p.VAR_KEYWORD, p.VAR_POSITIONAL)]
    assert not untyped, f"{name}: arguments without type hints: {untyped}"
    assert sig.return_annotation is not inspect.Signature.empty, f"{name}: no return type"


def test_the_list_covers_the_api():
    names = {n for n, _ in PUBLIC}
    for expected in ("phong.render", "phong.load_mesh", "phong.load_scene", "phong.Camera",
                     "phong.Mesh.from_trimesh", "phong.Image.save_pass",
                     "phong.scene.shapes.sphere", "phong.raster.rasterize"):
        assert expected in names
