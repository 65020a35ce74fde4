"""A scene file's [environment] table, read into an `Environment` (reflection mapping and
the background): exactly one of

    cube = ["px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"]   (+X, -X, ... -Z)
    cross = "sky_cross.png"          a horizontal (4:3) or vertical (3:4) cross of faces
    equirect = "sky.png"             a latitude-longitude map
    sphere_map = "sphere.png"        GL's sphere map

with ``background = true`` (the background shows it) and ``srgb = false`` (decode the images
from sRGB to linear). Paths are relative to the scene file.
"""

from __future__ import annotations

from pathlib import Path

from phong.errors import InputError
from phong.io.scenefile_tables import TableReader, qualify
from phong.texture.environment import Environment

ENVIRONMENT_KINDS = ("cube", "cross", "equirect", "sphere_map")
ENVIRONMENT_KEYS = {*ENVIRONMENT_KINDS, "background", "srgb"}


def read_environment(r: TableReader, base: Path) -> Environment | None:
    """The [environment] table; None when the file has none."""
    if not r.table:
        return None
    given = [k for k in ENVIRONMENT_KINDS if r.has(k)]
    if len(given) != 1:
        r.fail(f"{'no image' if not given else ' and '.join(given)} given; expected exactly "
               f"one of {', '.join(ENVIRONMENT_KINDS)}")
    kind = given[0]
    srgb = r.boolean("srgb", False)
    background = r.boolean("background", True)
    try:
        if kind == "cube":
            faces = r.table["cube"]
            if not isinstance(faces, list) or len(faces) != 6:
                r.fail("expected a list of six image paths (+X, -X, +Y, -Y, +Z, -Z)", "cube")
            px, nx, py, ny, pz, nz = (_image(r, f"cube[{i}]", f, base)
                                      for i, f in enumerate(faces))
            env = Environment.cube(px, nx, py, ny, pz, nz, srgb=srgb)
        else:
            path = r.image(kind, base)
            env = getattr(Environment, kind)(path, srgb=srgb)
    except InputError as e:
        if e.where and e.where.startswith("key "):
            raise qualify(e, r.source, r.path) from None
        raise
    return Environment(env.kind, env.images, env.name, background)


def _image(r: TableReader, key: str, value, base: Path) -> str:
    if not isinstance(value, str):
        r.fail(f"{value!r} is {type(value).__name__}; expected an image file path", key)
    return TableReader(r.source, r.path, {key: value}, {key}).image(key, base) or ""
