"""Cameras: view and projection matrices with OpenGL's conventions, and OpenCV's pinhole K.

The eye looks down -Z in view space; clip_from_view maps the view volume to GL's clip
space (NDC in [-1, 1]^3 after division), as gluPerspective / glOrtho do, with the optical
axis allowed off the image centre (`center`) and a view volume of its own aspect (`aspect`),
so that any OpenCV intrinsic matrix without skew is one `Camera` exactly.

Conventions, GL then OpenCV:

- view space: x right, y up, looking down -Z; window pixel centres at half integers,
  row 0 at the bottom: x_w = (x_ndc + 1)·w/2, y_w = (y_ndc + 1)·h/2.
- OpenCV's camera: x right, y down, z forward (x_cam = R·x_world + t); pixels u right,
  v down, (0, 0) the centre of the top-left pixel: u = x_w - 1/2, v = h - 1/2 - y_w.

With P = clip_from_view (P[0,0] = f/aspect, P[1,1] = f, P[0,2] = -center_x,
P[1,2] = -center_y, P[3,2] = -1) and x_cam = (X, -Y, -Z) of a view-space point:

    x_ndc = P00·x/z + center_x,  y_ndc = -P11·y/z + center_y
    fx = P00·w/2,  fy = P11·h/2,  cx = (1 + center_x)·w/2 - 1/2,  cy = (1 - center_y)·h/2 - 1/2
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from phong.errors import InputError
from phong.scene._checks import number, vector3
from phong.scene._frozen import Replaceable

# OpenCV's camera axes (x right, y down, z forward) against GL's view axes (x, y up, -z)
_CV_FROM_GL = np.diag([1.0, -1.0, -1.0])
ROTATION_TOLERANCE = 1e-6  # |RᵀR - I| and |det R - 1|: calibration output, float32 included
SKEW_TOLERANCE = 1e-9  # |s| / max(fx, fy) below it counts as no skew


def look_at(eye, target, up) -> np.ndarray:
    """view_from_world (4x4 float64), as gluLookAt."""
    eye = np.asarray(eye, dtype=np.float64)
    f = np.asarray(target, dtype=np.float64) - eye
    fn = np.linalg.norm(f)
    if fn == 0.0:
        raise InputError("camera eye and target coincide; expected distinct points",
                         where="key camera.target")
    f /= fn
    s = np.cross(f, np.asarray(up, dtype=np.float64))
    sn = np.linalg.norm(s)
    if sn == 0.0:
        raise InputError("camera up is parallel to the view direction; expected another up",
                         where="key camera.up")
    s /= sn
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def perspective(fov_y: float, aspect: float, near: float, far: float) -> np.ndarray:
    """clip_from_view (4x4 float64), as gluPerspective(fov_y degrees, aspect, near, far)."""
    f = 1.0 / math.tan(math.radians(fov_y) / 2.0)
    m = np.zeros((4, 4))
    m[0, 0] = f / aspect
    m[1, 1] = f
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2.0 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def ortho(left: float, right: float, bottom: float, top: float, near: float, far: float):
    """clip_from_view (4x4 float64), as glOrtho."""
    m = np.eye(4)
    m[0, 0] = 2.0 / (right - left)
    m[1, 1] = 2.0 / (top - bottom)
    m[2, 2] = -2.0 / (far - near)
    m[0, 3] = -(right + left) / (right - left)
    m[1, 3] = -(top + bottom) / (top - bottom)
    m[2, 3] = -(far + near) / (far - near)
    return m


def _matrix(key: str, value: Any, shapes: tuple[tuple[int, int], ...]) -> np.ndarray:
    """`value` (nested lists or an array) as a float64 matrix of one of `shapes`, finite."""
    try:
        a = np.asarray(value)
    except (TypeError, ValueError, OverflowError):  # ragged lists, huge ints
        a = np.zeros(0, dtype=object)
    names = " or ".join(f"{r}x{c}" for r, c in shapes)
    what = (f"has shape {a.shape}" if a.dtype.kind in "iuf" and a.shape not in shapes
            else f"= {_show(value)}")
    if a.dtype.kind not in "iuf" or a.shape not in shapes or not np.isfinite(a).all():
        raise InputError(f"{key} {what}; expected a {names} matrix of finite numbers "
                         "(nested lists or a numpy array)", where=f"argument {key}")
    return a.astype(np.float64)


def _show(value: Any, limit: int = 60) -> str:
    text = repr(value).replace("\n", "")
    return text if len(text) <= limit else text[:limit] + "..."


def _image_size(width: Any, height: Any) -> tuple[int, int]:
    for key, v in (("width", width), ("height", height)):
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Integral) or v < 1:
            raise InputError(f"{key} = {v!r}; expected a whole number of pixels >= 1",
                             where=f"argument {key}")
    return int(width), int(height)


def pose_from_extrinsics(extrinsics: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """eye, target, up (world space) of OpenCV's world-to-camera [R|t] (3x4, or 4x4 with a
    last row (0, 0, 0, 1)): x_cam = R·x_world + t, camera x right, y down, z forward.

    eye = -Rᵀt, forward = Rᵀ(0, 0, 1) (the third row of R), up = -Rᵀ(0, 1, 0); R must be a
    rotation (orthonormal, det +1) within ROTATION_TOLERANCE."""
    m = _matrix("extrinsics", extrinsics, ((3, 4), (4, 4)))
    if m.shape == (4, 4) and np.abs(m[3] - (0.0, 0.0, 0.0, 1.0)).max() > ROTATION_TOLERANCE:
        raise InputError(f"extrinsics' last row is {m[3].tolist()}; expected [0, 0, 0, 1]",
                         where="argument extrinsics")
    r, t = m[:3, :3], m[:3, 3]
    off = np.abs(r.T @ r - np.eye(3)).max()
    det = float(np.linalg.det(r))
    if off > ROTATION_TOLERANCE or abs(det - 1.0) > ROTATION_TOLERANCE:
        what = ("a reflection (det -1)" if det < 0.0 and off <= ROTATION_TOLERANCE
                else f"not orthonormal (|RᵀR - I| = {off:.3g})")
        raise InputError(f"extrinsics' R is {what}; expected a rotation (orthonormal, "
                         f"det +1, within {ROTATION_TOLERANCE:g})", where="argument extrinsics")
    eye = -r.T @ t
    return eye, eye + r[2], -r[1]


def _bounds_of(bounds: Any) -> tuple[np.ndarray, np.ndarray]:
    """World-space (lo, hi) of a (2, 3) array, a Mesh, an Object (transformed), a Scene or
    anything with `.bounds` (a trimesh)."""
    from phong.scene.mesh import Mesh
    from phong.scene.scene import Object, Scene

    b: Any
    if isinstance(bounds, Object | Scene):
        b = bounds.bounds()
    elif isinstance(bounds, Mesh):
        b = bounds.bounds if bounds.positions.shape[0] else None
    else:
        b = getattr(bounds, "bounds", bounds)
    try:
        a = np.asarray(b, dtype=np.float64)
    except (TypeError, ValueError):
        a = np.zeros(0)
    if a.shape != (2, 3) or not np.isfinite(a).all() or (a[0] > a[1]).any():
        raise InputError(f"bounds {type(bounds).__name__} gives no finite (min, max) corners; "
                         "expected a (2, 3) array, a Mesh, an Object or a Scene with geometry",
                         where="argument bounds")
    return a[0], a[1]


@dataclass(frozen=True)
class Camera(Replaceable):
    """A look-at camera, perspective (fov_y degrees) or orthographic (view `height` units tall).

    aspect : the view volume's width / height; None (the default) follows the image's.
        A pinhole with fx != fy is an aspect other than the image's.
    center : (x, y) in NDC (+y up) where the optical axis meets the image; (0, 0) is the
        image centre (an off-centre principal point otherwise).
    """

    eye: tuple[float, float, float] = (0.0, 0.0, 5.0)
    target: tuple[float, float, float] = (0.0, 0.0, 0.0)
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    fov_y: float = 45.0
    near: float = 0.1
    far: float = 100.0
    projection: str = "perspective"
    height: float = 2.0
    aspect: float | None = None
    center: tuple[float, float] = (0.0, 0.0)

    def __post_init__(self) -> None:
        for key in ("eye", "target", "up"):
            object.__setattr__(self, key, vector3(f"camera.{key}", getattr(self, key)))
        for key in ("fov_y", "near", "far", "height"):
            object.__setattr__(self, key, number(f"camera.{key}", getattr(self, key)))
        if self.projection not in ("perspective", "ortho"):
            raise InputError(f"projection {self.projection!r}; expected 'perspective' or 'ortho'",
                             where="key camera.projection")
        if not (self.near < self.far):
            raise InputError(f"near ({self.near}) must be less than far ({self.far})",
                             where="key camera.near")
        if self.projection == "perspective":
            if not self.near > 0.0:
                raise InputError(f"near = {self.near}; expected > 0 for a perspective camera",
                                 where="key camera.near")
            if not 0.0 < self.fov_y < 180.0:
                raise InputError(f"fov_y = {self.fov_y}; expected degrees in (0, 180)",
                                 where="key camera.fov_y")
        elif not self.height > 0.0:
            raise InputError(f"height = {self.height}; expected > 0", where="key camera.height")
        if self.aspect is not None:
            object.__setattr__(self, "aspect", number("camera.aspect", self.aspect, lo=0.0,
                                                      lo_open=True))
        c = np.asarray(self.center, dtype=object).reshape(-1)
        if c.size != 2:
            raise InputError(f"center = {self.center!r}; expected 2 numbers (x, y in NDC)",
                             where="key camera.center")
        object.__setattr__(self, "center", tuple(number("camera.center", v) for v in c))
        look_at(self.eye, self.target, self.up)  # validates eye/target/up

    @classmethod
    def look_at(cls, eye: Sequence[float], target: Sequence[float],
                up: Sequence[float] = (0.0, 1.0, 0.0), **kw: Any) -> Camera:
        """A camera at `eye` looking at `target` (other fields as keywords: fov_y, near, ...)."""
        pose: dict[str, Any] = {"eye": eye, "target": target, "up": up}  # checked there
        return cls(**pose, **kw)

    @classmethod
    def from_intrinsics(cls, K: ArrayLike, width: int, height: int, near: float = 0.1,
                        far: float = 100.0, extrinsics: ArrayLike | None = None) -> Camera:
        """The camera of OpenCV's pinhole K = [[fx, s, cx], [0, fy, cy], [0, 0, 1]] (pixels)
        for a `width` x `height` image, placed by OpenCV's [R|t] `extrinsics` (3x4 or 4x4,
        x_cam = R·x_world + t; None: the identity, the eye at the origin looking down +z
        with y down).

        Rendered at width x height it projects a world point onto the pixel K·[R|t] gives
        (u right, v down, integer pixel centres); rendered at s·width x s·height its K is
        `intrinsics(s·width, s·height)`: fx, fy and cx + 1/2, cy + 1/2 times s. K is
        normalised by K[2, 2]; fx, fy > 0; skew is refused.

        Notes
        -----
        fov_y = 2·atan(h / (2·fy)), aspect = (w·fy) / (h·fx),
        center = (2·(cx + 1/2)/w - 1, 1 - 2·(cy + 1/2)/h); see the module's derivation.
        """
        w, h = _image_size(width, height)
        k = _matrix("K", K, ((3, 3),))
        if not k[2, 2] > 0.0:
            raise InputError(f"K[2, 2] = {k[2, 2]}; expected > 0 (usually 1)", where="argument K")
        k = k / k[2, 2]
        fx, s, cx, fy, cy = k[0, 0], k[0, 1], k[0, 2], k[1, 1], k[1, 2]
        if not (fx > 0.0 and fy > 0.0):
            raise InputError(f"K has fx = {fx}, fy = {fy}; expected focal lengths > 0 (pixels)",
                             where="argument K")
        if k[1, 0] != 0.0 or k[2, 0] != 0.0 or k[2, 1] != 0.0:
            raise InputError(f"K = {k.tolist()} is not upper triangular; expected "
                             "[[fx, 0, cx], [0, fy, cy], [0, 0, 1]]", where="argument K")
        if abs(s) > SKEW_TOLERANCE * max(fx, fy):
            raise InputError(f"K has skew s = K[0, 1] = {s}; expected 0 (skewed pixels are not "
                             "supported)", where="argument K")
        pose: dict[str, Any] = {"eye": (0.0, 0.0, 0.0), "target": (0.0, 0.0, 1.0),
                                "up": (0.0, -1.0, 0.0)}
        if extrinsics is not None:
            pose = dict(zip(("eye", "target", "up"), pose_from_extrinsics(extrinsics),
                            strict=True))
        return cls(**pose, fov_y=math.degrees(2.0 * math.atan(h / (2.0 * fy))), near=near,
                   far=far, aspect=(w * fy) / (h * fx),
                   center=(2.0 * (cx + 0.5) / w - 1.0, 1.0 - 2.0 * (cy + 0.5) / h))

    @classmethod
    def framing(cls, bounds: Any, direction: Sequence[float] = (0.0, 0.0, 1.0),
                fov_y: float = 45.0, up: Sequence[float] = (0.0, 1.0, 0.0),
                aspect: float = 1.0, margin: float = 1.05,
                projection: str = "perspective") -> Camera:
        """A camera that sees all of `bounds` from `direction` in an image of `aspect`.

        bounds : (2, 3) min and max corners, a Mesh, an Object (its transform applied), a
            Scene (all objects) or anything with `.bounds` (a trimesh), world space
        direction : from the bounds' centre towards the eye
        up : the image's up; along `direction` (a top view), -z from above (+z from below)
        margin : >= 1, the box is scaled by it about its centre before fitting

        The camera looks at the box's centre from `direction`, as close as the eight
        corners allow: each fits the vertical and the horizontal field of view (ortho: the
        view height and width), so the box touches the frustum, and near and far enclose it.
        """
        lo, hi = _bounds_of(bounds)
        d = np.asarray(vector3("direction", direction), dtype=np.float64)
        if not np.linalg.norm(d) > 0.0:
            raise InputError("direction [0, 0, 0]; expected a non-zero vector",
                             where="argument direction")
        d /= np.linalg.norm(d)
        u = np.asarray(vector3("up", up), dtype=np.float64)
        if not np.linalg.norm(np.cross(d, u)) > 1e-9 * np.linalg.norm(u):
            # seen along `up` (a top view): the image's up is -z from above, +z from below
            # (the default camera's side at the bottom), else y
            u = np.array([0.0, 0.0, -np.sign(d[1])]) if abs(d[1]) > 0.5 else \
                np.array([0.0, 1.0, 0.0])
        aspect = number("aspect", aspect, lo=0.0, lo_open=True)
        m = number("margin", margin, lo=1.0)
        center = 0.5 * (lo + hi)
        r = 0.5 * float(np.linalg.norm(hi - lo)) * m
        if not r > 0.0:
            raise InputError("bounds are a single point; expected an extent to frame",
                             where="argument bounds")
        right = np.cross(-d, u)
        right /= np.linalg.norm(right)
        image_up = np.cross(right, -d)
        corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                            for z in (lo[2], hi[2])])
        q = (corners - center) * m
        x, y, z = np.abs(q @ right), np.abs(q @ image_up), q @ d  # z: towards the eye
        up3 = (float(u[0]), float(u[1]), float(u[2]))
        if projection == "ortho":
            dist = 2.0 * r
            return cls.look_at(center + dist * d, center, up3, projection="ortho",
                               height=2.0 * max(float(y.max()), float(x.max()) / aspect),
                               near=dist - 1.01 * r, far=dist + 1.01 * r)
        if projection != "perspective":
            raise InputError(f"projection {projection!r}; expected 'perspective' or 'ortho'",
                             where="argument projection")
        fov_y = number("fov_y", fov_y, lo=0.0, lo_open=True, hi=179.9)
        tan_y = math.tan(math.radians(fov_y) / 2.0)
        tan_x = aspect * tan_y
        # corner k is inside when |x_k| <= (dist - z_k)·tan_x and |y_k| <= (dist - z_k)·tan_y
        dist = float(max((z + x / tan_x).max(), (z + y / tan_y).max(), z.max() + 0.01 * r))
        return cls.look_at(center + dist * d, center, up3, fov_y=fov_y,
                           near=0.99 * (dist - float(z.max())),
                           far=1.01 * (dist - float(z.min())))

    def view_from_world(self) -> np.ndarray:
        """The view matrix (4x4 float64, world to eye space), as gluLookAt(eye, target, up)."""
        return look_at(self.eye, self.target, self.up)

    def clip_from_view(self, aspect: float) -> np.ndarray:
        """GL's projection for an image of width / height `aspect` (this camera's own
        `aspect` instead where it has one), the optical axis at `center` in NDC."""
        a = aspect if self.aspect is None else self.aspect
        cx, cy = self.center
        if self.projection == "ortho":
            h = self.height / 2.0
            m = ortho(-h * a, h * a, -h, h, self.near, self.far)
            m[0, 3], m[1, 3] = cx, cy  # the axis (x = y = 0) lands at the centre
            return m
        m = perspective(self.fov_y, a, self.near, self.far)
        m[0, 2], m[1, 2] = -cx, -cy  # x_ndc = P00·x/(-z) + cx: an off-centre frustum
        return m

    def intrinsics(self, width: int, height: int) -> np.ndarray:
        """OpenCV's K (3x3 float64, pixels, v down, integer pixel centres) of this camera
        rendered at `width` x `height`: fx = P00·w/2, fy = P11·h/2,
        cx = (1 + center_x)·w/2 - 1/2, cy = (1 - center_y)·h/2 - 1/2."""
        w, h = _image_size(width, height)
        if self.projection != "perspective":
            raise InputError("an orthographic camera has no pinhole intrinsics; expected "
                             "projection 'perspective'", where="key camera.projection")
        p = self.clip_from_view(w / h)
        cx, cy = self.center
        return np.array([[p[0, 0] * w / 2.0, 0.0, (1.0 + cx) * w / 2.0 - 0.5],
                         [0.0, p[1, 1] * h / 2.0, (1.0 - cy) * h / 2.0 - 0.5],
                         [0.0, 0.0, 1.0]])

    def extrinsics(self) -> np.ndarray:
        """OpenCV's world-to-camera [R|t] (3x4 float64): x_cam = R·x_world + t, camera x
        right, y down, z forward (GL's view_from_world with y and z negated)."""
        return _CV_FROM_GL @ self.view_from_world()[:3]
