"""Scene files' [camera] table, read into a `Camera`.

The lens is fov_y (and optionally aspect, center) or OpenCV's intrinsic matrix `intrinsics`
for an image of `image_size` pixels; the pose is eye/target/up or OpenCV's world-to-camera
`extrinsics` [R|t]. A key left out takes `Camera()`'s default.
"""

from __future__ import annotations

from typing import Any

from phong.errors import InputError
from phong.io.scenefile_tables import TableReader, qualify
from phong.scene.camera import Camera, pose_from_extrinsics

CAMERA_KEYS = {"eye", "target", "up", "fov_y", "near", "far", "projection", "height", "aspect",
               "center", "intrinsics", "image_size", "extrinsics"}
_CAMERA = Camera()  # the defaults of every key left out
# the Python argument an error names -> the key of the [camera] table
_ARGUMENT_KEYS = {"argument K": "intrinsics", "argument width": "image_size",
                  "argument height": "image_size", "argument extrinsics": "extrinsics"}


def _keyed(e: InputError, r: TableReader) -> InputError:
    """`e` from `Camera` or its converters, naming the file and the [camera] key."""
    key = _ARGUMENT_KEYS.get(e.where or "")
    if key is None:
        return qualify(e, r.source, r.path)
    return InputError(e.message, source=r.source, where=r.where(key))


def _only_one(r: TableReader, given: str, others: tuple[str, ...], what: str) -> None:
    for key in others:
        if r.has(key):
            r.fail(f"{key} and {given} both set the camera's {what}; expected one of them", key)


def read_camera(r: TableReader, image_size: tuple[int, int]) -> Camera:
    """The [camera] table; `image_size` ([render]'s width, height) is what `intrinsics` are
    for unless the table gives `image_size`."""
    projection = r.string("projection", _CAMERA.projection, ("perspective", "ortho"))
    near, far = r.number("near", _CAMERA.near), r.number("far", _CAMERA.far)
    if not near < far:
        r.fail(f"near ({near}) is not less than far ({far}); expected near < far", "near")
    if projection == "perspective" and near <= 0.0:
        r.fail(f"{near} is out of range; expected near > 0 for a perspective camera", "near")
    fov_y = r.number("fov_y", _CAMERA.fov_y)
    if not 0.0 < fov_y < 180.0:
        r.fail(f"{fov_y} is out of range; expected degrees in (0, 180)", "fov_y")
    center = r.numbers("center", 2, _CAMERA.center)
    lens: dict[str, Any] = {"fov_y": fov_y, "center": tuple(center),
                            "aspect": r.number("aspect", _CAMERA.aspect, lo=0.0, lo_open=True)}
    pose: dict[str, Any] = {key: r.vector(key, getattr(_CAMERA, key))
                            for key in ("eye", "target", "up")}
    try:
        if r.has("extrinsics"):
            _only_one(r, "extrinsics", ("eye", "target", "up"), "pose")
            rt = r.matrix("extrinsics", ((3, 4), (4, 4)))
            pose = dict(zip(("eye", "target", "up"), pose_from_extrinsics(rt), strict=True))
        if r.has("intrinsics"):
            _only_one(r, "intrinsics", ("fov_y", "aspect", "center", "height"), "lens")
            if projection != "perspective":
                r.fail("intrinsics describe a pinhole camera; expected projection = "
                       "\"perspective\" or no intrinsics", "projection")
            w, h = r.numbers("image_size", 2, list(image_size), whole=True)
            k = Camera.from_intrinsics(r.matrix("intrinsics", ((3, 3),)) or [], w, h)
            lens = {"fov_y": k.fov_y, "aspect": k.aspect, "center": k.center}
        elif r.has("image_size"):
            r.fail("image_size is the image the intrinsics are for; expected intrinsics "
                   "= [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] too, or no image_size",
                   "image_size")
        return Camera(**pose, **lens, near=near, far=far, projection=projection,
                      height=r.number("height", _CAMERA.height, lo=0.0, lo_open=True))
    except InputError as e:
        if e.source:  # a TableReader's own error, already keyed
            raise
        raise _keyed(e, r) from None
