"""Environment maps: what a direction sees, from a cube map, a cross, a latitude-longitude
map or GL's sphere map.

Conventions
-----------
cube : GL's cube map (GL 2.1 §3.8.6, table 3.19): direction r picks the face of its major
    axis, s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2 (e.g. +Z: sc = rx, tc = -ry). A face
    image's top row is t = 0 and its left column s = 0: the layout GL's glTexImage2D gives
    an image file uploaded as it is read, top row first, which is what skybox files are made
    for (and GL's row 0 of a face is t = 0 too, so phong.gl can pass its rows as they come).
cross : one image of the six faces unfolded, each face oriented as in `cube`: horizontal
    (4 x 3 faces) ``. +Y . . / -X +Z +X -Z / . -Y . .``; vertical (3 x 4 faces)
    ``. +Y . / -X +Z +X / . -Y . / . -Z .``, where -Z is turned by 180 degrees (it hangs
    below -Y), as HDRShop and CubeMapGen write them.
equirect : latitude-longitude, Mitsuba 3's convention: +Y up, the top row looks along +Y;
    u = atan2(x, -z)/2pi mod 1, so the image's left and right edges look along -Z (GL's
    default view direction), u = 1/4 along +X, 1/2 along +Z, 3/4 along -X.
sphere_map : GL's GL_SPHERE_MAP image (GL 2.1 §2.11.4), looked up by the eye-space
    reflection vector r: m = 2 sqrt(rx² + ry² + (rz + 1)²), (s, t) = (rx/m, ry/m) + 1/2; a 2D
    texture (its top row is t = 1).
Cube and equirectangular maps are looked up by world-space directions, without rotation.
Images are filtered bilinearly (clamp to edge within each cube face, GL 2.1's non-seamless
cube maps), with trilinear mipmapping when the kernels are given a level of detail.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from phong._kernels.texture import (
    ENV_CUBE,
    ENV_EQUIRECT,
    ENV_SPHERE,
    LOD_FLOOR,
    EnvironmentData,
    sample_environment_many,
)
from phong.errors import InputError
from phong.texture.atlas import Sampler, pack_textures
from phong.texture.images import Texture

__all__ = ["FACE_NAMES", "Environment", "EnvironmentData"]

ImageLike = str | os.PathLike | np.ndarray | Texture
FACE_NAMES = ("+x", "-x", "+y", "-y", "+z", "-z")  # GL's order of cube map targets
KINDS = {"cube": ENV_CUBE, "equirect": ENV_EQUIRECT, "sphere_map": ENV_SPHERE}
# (column, row) of each face in the crosses, in faces; GL's order
HORIZONTAL_CROSS = ((2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (3, 1))
VERTICAL_CROSS = ((2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (1, 3))
SAMPLERS = {"cube": Sampler("linear_mipmap_linear", "linear", "clamp_to_edge", "clamp_to_edge"),
            "equirect": Sampler("linear_mipmap_linear", "linear", "repeat", "clamp_to_edge"),
            "sphere_map": Sampler("linear_mipmap_linear", "linear", "clamp_to_edge",
                                  "clamp_to_edge")}


def _texture(image: ImageLike, srgb: bool, name: str) -> Texture:
    """A Texture of a path (loaded, cached), an array (decoded from sRGB if srgb) or itself."""
    if isinstance(image, Texture):
        return image
    if isinstance(image, np.ndarray):
        return Texture.from_srgb(image, name) if srgb else Texture(image, name)
    if isinstance(image, str | os.PathLike):
        return Texture.load(image, srgb=srgb)
    raise InputError(f"{name} is a {type(image).__name__}; expected a file path, an array "
                     "or a Texture", source="argument")


@dataclass(frozen=True, eq=False)
class Environment:
    """An environment map; build one with `cube`, `cross`, `equirect` or `sphere_map`.

    kind : 'cube', 'equirect' or 'sphere_map'
    images : six face textures in GL's order (+X, -X, +Y, -Y, +Z, -Z) for a cube, else one
    name : the file(s), for messages
    background : whether a scene's background shows the environment (behind every object)

    Conventions of each kind: this module's docstring.
    """

    kind: str
    images: tuple[Texture, ...]
    name: str = "environment"
    background: bool = True

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise InputError(f"kind = {self.kind!r}; expected one of {', '.join(KINDS)}",
                             source="argument", where="kind")
        images = tuple(self.images)
        if len(images) != (6 if self.kind == "cube" else 1) or not all(
                isinstance(t, Texture) for t in images):
            raise InputError(f"{len(images)} images for a {self.kind} map; expected "
                             f"{6 if self.kind == 'cube' else 1} Texture(s)", source=self.name)
        if self.kind == "cube":
            _check_faces(images)
        object.__setattr__(self, "images", images)
        if not isinstance(self.background, bool):
            raise InputError(f"background = {self.background!r}; expected True or False",
                             source="argument", where="background")

    @classmethod
    def cube(cls, px: ImageLike, nx: ImageLike, py: ImageLike, ny: ImageLike, pz: ImageLike,
             nz: ImageLike, srgb: bool = False) -> Environment:
        """A cube map of six square images of one size (paths, arrays or Textures), facing
        +X, -X, +Y, -Y, +Z, -Z; srgb: decode paths and arrays from sRGB."""
        faces = tuple(_texture(img, srgb, f"face {n}")
                      for img, n in zip((px, nx, py, ny, pz, nz), FACE_NAMES, strict=True))
        return cls("cube", faces, ", ".join(t.name for t in faces))

    @classmethod
    def cross(cls, image: ImageLike, srgb: bool = False) -> Environment:
        """A cube map from one image of its faces unfolded as a horizontal (4:3) or vertical
        (3:4) cross of square faces (layouts: the module's docstring)."""
        t = _texture(image, srgb, "cross")
        h, w = t.height, t.width
        if 3 * w == 4 * h and w % 4 == 0:
            size, layout = w // 4, HORIZONTAL_CROSS
        elif 4 * w == 3 * h and w % 3 == 0:
            size, layout = w // 3, VERTICAL_CROSS
        else:
            raise InputError(f"a cross image of {w}x{h}; expected a horizontal cross of 4x3 "
                             "square faces (width:height 4:3) or a vertical one of 3x4 (3:4), "
                             "with a whole number of texels per face", source=t.name)
        faces = []
        for face, (col, row) in zip(FACE_NAMES, layout, strict=True):
            texels = t.texels[row * size:(row + 1) * size, col * size:(col + 1) * size]
            if layout is VERTICAL_CROSS and face == "-z":
                texels = texels[::-1, ::-1]  # hung upside down below -Y
            faces.append(Texture(np.ascontiguousarray(texels), f"{t.name} [{face}]"))
        return cls("cube", tuple(faces), t.name)

    @classmethod
    def equirect(cls, image: ImageLike, srgb: bool = False) -> Environment:
        """A latitude-longitude map (usually 2:1), Mitsuba 3's convention: +Y up, the image's
        edges along -Z, its centre along +Z (the module's docstring)."""
        t = _texture(image, srgb, "equirect")
        return cls("equirect", (t,), t.name)

    @classmethod
    def sphere_map(cls, image: ImageLike, srgb: bool = False) -> Environment:
        """GL's GL_SPHERE_MAP image, looked up by the eye-space reflection vector."""
        t = _texture(image, srgb, "sphere_map")
        return cls("sphere_map", (t,), t.name)

    @cached_property
    def data(self) -> EnvironmentData:
        """The map packed for the kernels (`sample_environment`), built once."""
        sampler = SAMPLERS[self.kind]
        packed = pack_textures([(t, sampler) for t in self.images])
        return EnvironmentData(np.array([KINDS[self.kind]], np.int32), *packed)

    def sample(self, directions: np.ndarray, lod: float | np.ndarray | None = None
               ) -> np.ndarray:
        """(N, 3) float32 RGB along each row of `directions` (N, 3): world space for cube and
        equirectangular maps, the eye-space reflection vector for a sphere map; lod: level of
        detail per direction or for all (None: bilinear on level 0)."""
        d = np.ascontiguousarray(np.asarray(directions, np.float64).reshape(-1, 3))
        lam = np.full(d.shape[0], LOD_FLOOR) if lod is None else np.broadcast_to(
            np.asarray(lod, np.float64), d.shape[:1])
        return sample_environment_many(self.data, d, np.ascontiguousarray(lam))


def _check_faces(faces: tuple[Texture, ...]) -> None:
    sizes = [(t.width, t.height) for t in faces]
    listing = ", ".join(f"{n} {w}x{h}" for n, (w, h) in zip(FACE_NAMES, sizes, strict=True))
    names = ", ".join(t.name for t in faces)
    if any(w != h for w, h in sizes):
        bad = [f"{t.name} ({t.width}x{t.height})" for t in faces if t.width != t.height]
        raise InputError(f"cube faces must be square: {', '.join(bad)}; expected six square "
                         f"faces of one size ({listing})", source=names)
    if len(set(sizes)) > 1:
        raise InputError(f"cube faces differ in size ({listing}); expected six square faces "
                         "of one size", source=names)
