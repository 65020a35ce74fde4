"""Procedural meshes: sphere, cube, plane, torus, cylinder, cone and the Utah teapot.

Every builder returns a `phong.scene.mesh.Mesh` with float32 positions, int32 faces wound
counter-clockwise seen from outside (GL front faces), exact analytic unit normals pointing
outwards and texture coordinates; all arrays are C-contiguous. No builder emits a zero-area
triangle. The world is y up: spheres, tori, cylinders and cones are built around the y axis,
the plane lies in xz.

Angles around y run so that, seen from outside with y up, u grows to the right: the point at
angle ``phi`` is ``(-cos(phi), 0, sin(phi))`` (u = 0 at -x, u = 0.25 at +z), and v grows
upwards (v = 1 at the top), so textures are not mirrored.

`make_shape` builds one by name from scene-file parameters (also accepting the scene key
``segments``) and raises `phong.errors.InputError` on bad input. The teapot's Bezier patch
evaluation lives in `phong.scene.teapot`; it is imported and registered here.
"""

from __future__ import annotations

import inspect
import math
from collections.abc import Callable, Sequence

import numpy as np

from phong.errors import InputError
from phong.scene._meshbuild import _count, _finish, _grid_faces, _pair, _positive
from phong.scene.mesh import Mesh
from phong.scene.teapot import teapot

__all__ = [
    "SHAPES",
    "cone",
    "cube",
    "cylinder",
    "make_shape",
    "plane",
    "sphere",
    "teapot",
    "torus",
]


# --------------------------------------------------------------------------- helpers


def _ring(slices: int, half: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """cos/sin of the angles 2*pi*j/slices, j = 0..slices (seam column exactly repeated).

    With ``half`` the angles are 2*pi*(j + 0.5)/slices, j = 0..slices-1.
    """
    if half:
        phi = 2.0 * np.pi * (np.arange(slices) + 0.5) / slices
        return np.cos(phi), np.sin(phi)
    phi = 2.0 * np.pi * np.arange(slices + 1) / slices
    c, s = np.cos(phi), np.sin(phi)
    c[-1], s[-1] = c[0], s[0]
    return c, s


def _radial(c: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Unit horizontal directions (-cos, 0, sin) for the given angle cos/sin, shape (..., 3)."""
    return np.stack([-c, np.zeros_like(c), s], axis=-1)


def _disk(radius: float, y: float, slices: int, up: bool, offset: int):
    """A flat cap at height y: one centre vertex and ``slices`` rim vertices.

    Returns positions (slices+1, 3), normals, uvs (planar) and faces (slices, 3), CCW seen
    from +y when ``up`` and from -y otherwise.
    """
    c, s = _ring(slices)
    c, s = c[:-1], s[:-1]
    rim = _radial(c, s) * radius
    pos = np.concatenate([[[0.0, 0.0, 0.0]], rim])
    pos[:, 1] = y
    nrm = np.zeros_like(pos)
    nrm[:, 1] = 1.0 if up else -1.0
    x = pos[:, 0] / (2.0 * radius)
    z = pos[:, 2] / (2.0 * radius)
    uvs = np.stack([0.5 + x if up else 0.5 - x, 0.5 - z], axis=-1)
    j = np.arange(slices, dtype=np.int64)
    ctr = np.full(slices, offset, dtype=np.int64)
    p0 = offset + 1 + j
    p1 = offset + 1 + (j + 1) % slices
    faces = np.stack([ctr, p0, p1] if up else [ctr, p1, p0], axis=-1)
    return pos, nrm, uvs, faces


# --------------------------------------------------------------------------- shapes


def sphere(radius: float = 1.0, slices: int = 64, stacks: int = 32) -> Mesh:
    """UV sphere around the origin, poles at +-y (gluSphere topology, y up).

    Each pole is ``slices`` vertices (one per slice, at the slice's mid u) so the pole
    stacks are single triangles; the seam column is duplicated for the uvs.

    Parameters
    ----------
    radius : float > 0
    slices : int >= 3, divisions around y.
    stacks : int >= 2, divisions from pole to pole.

    Returns
    -------
    Mesh
        ``(stacks - 1) * (slices + 1)`` ring vertices plus ``2 * slices`` pole vertices;
        ``2 * slices * (stacks - 1)`` triangles. Normals equal positions / radius.
    """
    radius = _positive("radius", radius)
    slices = _count("slices", slices, 3)
    stacks = _count("stacks", stacks, 2)

    theta = np.pi * np.arange(1, stacks) / stacks  # ring polar angles, from +y
    st, ct = np.sin(theta), np.cos(theta)
    c, s = _ring(slices)
    ring_n = np.empty((stacks - 1, slices + 1, 3))
    ring_n[..., 0] = -st[:, None] * c[None, :]
    ring_n[..., 1] = ct[:, None]
    ring_n[..., 2] = st[:, None] * s[None, :]
    ring_uv = np.empty((stacks - 1, slices + 1, 2))
    ring_uv[..., 0] = (np.arange(slices + 1) / slices)[None, :]
    ring_uv[..., 1] = (1.0 - np.arange(1, stacks) / stacks)[:, None]

    pole_u = (np.arange(slices) + 0.5) / slices
    top_n = np.tile([0.0, 1.0, 0.0], (slices, 1))
    bot_n = -top_n
    top_uv = np.stack([pole_u, np.ones(slices)], axis=-1)
    bot_uv = np.stack([pole_u, np.zeros(slices)], axis=-1)

    normals = np.concatenate([top_n, ring_n.reshape(-1, 3), bot_n])
    uvs = np.concatenate([top_uv, ring_uv.reshape(-1, 2), bot_uv])

    stride = slices + 1
    j = np.arange(slices, dtype=np.int64)
    ring0 = slices  # index of the first ring vertex
    last = ring0 + (stacks - 2) * stride  # first vertex of the last ring
    bot0 = ring0 + (stacks - 1) * stride
    top_f = np.stack([j, ring0 + j, ring0 + j + 1], axis=-1)
    mid_f = _grid_faces(stacks - 2, slices, offset=ring0)
    bot_f = np.stack([last + j, bot0 + j, last + j + 1], axis=-1)
    faces = np.concatenate([top_f, mid_f, bot_f])
    return _finish(normals * radius, faces, normals, uvs)


def cube(size: float = 2.0) -> Mesh:
    """Axis-aligned cube centred on the origin with edge length ``size``.

    Parameters
    ----------
    size : float > 0, edge length (the default 2 spans [-1, 1]^3).

    Returns
    -------
    Mesh
        24 vertices (4 per face, face normals, uvs (0,0)..(1,1) per face, unmirrored seen
        from outside), 12 triangles.
    """
    size = _positive("size", size)
    # (normal, u axis, v axis) with u x v = normal: CCW seen from outside.
    frames = np.array([
        [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
        [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
        [[0, 1, 0], [1, 0, 0], [0, 0, -1]],
        [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
        [[0, 0, 1], [1, 0, 0], [0, 1, 0]],
        [[0, 0, -1], [-1, 0, 0], [0, 1, 0]],
    ], dtype=np.float64)
    corners = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    n, u, v = frames[:, 0], frames[:, 1], frames[:, 2]
    cu = (corners[:, 0] * 2.0 - 1.0)[None, :, None]
    cv = (corners[:, 1] * 2.0 - 1.0)[None, :, None]
    pos = 0.5 * size * (n[:, None, :] + cu * u[:, None, :] + cv * v[:, None, :])
    normals = np.repeat(n, 4, axis=0)
    uvs = np.tile(corners, (6, 1))
    base = 4 * np.arange(6, dtype=np.int64)[:, None, None]
    faces = (base + np.array([[0, 1, 2], [0, 2, 3]])).reshape(-1, 3)
    return _finish(pos, faces, normals, uvs)


def plane(size: float | tuple[float, float] = 2.0,
          divisions: int | tuple[int, int] = 1) -> Mesh:
    """Square (or rectangle) in the xz plane at y = 0, centred, facing +y.

    Parameters
    ----------
    size : float > 0 or (sx, sz), extent along x and z.
    divisions : int >= 1 or (nx, nz), quads along x and z (2 triangles each).

    Returns
    -------
    Mesh
        ``(nx + 1) * (nz + 1)`` vertices, ``2 * nx * nz`` triangles, normals +y,
        u along +x, v = 1 at z = -sz/2.
    """
    sx, sz = _pair("size", size, _positive)
    nx, nz = _pair("divisions", divisions, lambda name, v: _count(name, v, 1))
    tx = np.arange(nx + 1) / nx
    tz = np.arange(nz + 1) / nz
    pos = np.zeros((nz + 1, nx + 1, 3))
    pos[..., 0] = (tx * sx - 0.5 * sx)[None, :]
    pos[..., 2] = (tz * sz - 0.5 * sz)[:, None]
    normals = np.zeros_like(pos)
    normals[..., 1] = 1.0
    uvs = np.empty((nz + 1, nx + 1, 2))
    uvs[..., 0] = tx[None, :]
    uvs[..., 1] = (1.0 - tz)[:, None]
    return _finish(pos, _grid_faces(nz, nx), normals, uvs)


def torus(major_radius: float = 1.0, minor_radius: float = 0.25,
          segments: int | tuple[int, int] = (64, 32)) -> Mesh:
    """Ring torus around the y axis, centred on the origin.

    Parameters
    ----------
    major_radius : float > 0, distance from the axis to the tube's centre circle.
    minor_radius : float, 0 < minor_radius < major_radius, the tube radius.
    segments : (major, minor) ints >= 3 (or one int for both), divisions around the y
        axis and around the tube.

    Returns
    -------
    Mesh
        ``(major + 1) * (minor + 1)`` vertices (seams duplicated), ``2 * major * minor``
        triangles; u runs around y, v around the tube (v = 0 at the outer equator, upwards).
    """
    major_radius = _positive("major_radius", major_radius)
    minor_radius = _positive("minor_radius", minor_radius)
    if minor_radius >= major_radius:
        raise InputError(
            f"minor_radius must be smaller than major_radius ({major_radius!r}), "
            f"got {minor_radius!r}"
        )
    n_major, n_minor = _pair("segments", segments, lambda name, v: _count(name, v, 3))
    c, s = _ring(n_major)  # around y: columns
    cp, sp = _ring(n_minor)  # around the tube: rows
    cp, sp = -cp, -sp  # start at angle 0 on the outer equator (ring() starts at -x)
    radial = _radial(c, s)  # (major+1, 3)
    up = np.array([0.0, 1.0, 0.0])
    normals = cp[:, None, None] * radial[None, :, :] + sp[:, None, None] * up
    centre = major_radius * radial[None, :, :]
    pos = centre + minor_radius * normals
    uvs = np.empty((n_minor + 1, n_major + 1, 2))
    uvs[..., 0] = (np.arange(n_major + 1) / n_major)[None, :]
    uvs[..., 1] = (np.arange(n_minor + 1) / n_minor)[:, None]
    # d/drow points up at the outer equator, d/dcol to the right: flip to face outwards.
    faces = _grid_faces(n_minor, n_major, flip=True)
    return _finish(pos, faces, normals, uvs)


def cylinder(radius: float = 1.0, height: float = 2.0, slices: int = 64, stacks: int = 1,
             caps: bool = True) -> Mesh:
    """Cylinder along y, centred on the origin.

    Parameters
    ----------
    radius : float > 0
    height : float > 0, spans y in [-height/2, height/2].
    slices : int >= 3, divisions around y.
    stacks : int >= 1, divisions along y.
    caps : bool, add flat end caps (their own vertices, normals +-y).

    Returns
    -------
    Mesh
        side: ``(stacks + 1) * (slices + 1)`` vertices with radial normals, ``2 * slices *
        stacks`` triangles; each cap: ``slices + 1`` vertices, ``slices`` triangles.
    """
    radius = _positive("radius", radius)
    height = _positive("height", height)
    slices = _count("slices", slices, 3)
    stacks = _count("stacks", stacks, 1)
    c, s = _ring(slices)
    radial = _radial(c, s)
    t = np.arange(stacks + 1) / stacks
    y = 0.5 * height - height * t
    normals = np.broadcast_to(radial, (stacks + 1, slices + 1, 3)).copy()
    pos = radius * normals
    pos[..., 1] = y[:, None]
    uvs = np.empty((stacks + 1, slices + 1, 2))
    uvs[..., 0] = (np.arange(slices + 1) / slices)[None, :]
    uvs[..., 1] = (1.0 - t)[:, None]
    parts_p = [pos.reshape(-1, 3)]
    parts_n = [normals.reshape(-1, 3)]
    parts_uv = [uvs.reshape(-1, 2)]
    parts_f = [_grid_faces(stacks, slices)]
    if caps:
        n = parts_p[0].shape[0]
        for yc, is_up in ((0.5 * height, True), (-0.5 * height, False)):
            p, nn, uv, f = _disk(radius, yc, slices, is_up, n)
            parts_p.append(p)
            parts_n.append(nn)
            parts_uv.append(uv)
            parts_f.append(f)
            n += p.shape[0]
    return _finish(np.concatenate(parts_p), np.concatenate(parts_f),
                   np.concatenate(parts_n), np.concatenate(parts_uv))


def cone(radius: float = 1.0, height: float = 2.0, slices: int = 64, stacks: int = 1,
         caps: bool = True) -> Mesh:
    """Cone along y: base circle at y = -height/2, apex at y = +height/2.

    Side normals are the true cone normals ``(h * radial + r * y) / sqrt(h^2 + r^2)``. The
    apex is ``slices`` vertices, one per slice, at the slice's mid angle (normal and u), so
    the apex stack is one non-degenerate triangle per slice.

    Parameters
    ----------
    radius : float > 0, base radius.
    height : float > 0
    slices : int >= 3, divisions around y.
    stacks : int >= 1, divisions along y.
    caps : bool, add the flat base cap (own vertices, normal -y).

    Returns
    -------
    Mesh
        side: ``slices + stacks * (slices + 1)`` vertices, ``slices * (2 * stacks - 1)``
        triangles; base cap: ``slices + 1`` vertices, ``slices`` triangles.
    """
    radius = _positive("radius", radius)
    height = _positive("height", height)
    slices = _count("slices", slices, 3)
    stacks = _count("stacks", stacks, 1)
    k = 1.0 / math.hypot(height, radius)
    up = np.array([0.0, 1.0, 0.0])

    ca, sa = _ring(slices, half=True)
    apex_n = (height * k) * _radial(ca, sa) + (radius * k) * up
    apex_p = np.tile(0.5 * height * up, (slices, 1))
    apex_uv = np.stack([(np.arange(slices) + 0.5) / slices, np.ones(slices)], axis=-1)

    c, s = _ring(slices)
    radial = _radial(c, s)
    t = np.arange(1, stacks + 1) / stacks  # rows 1..stacks (row 0 is the apex)
    side_n = np.broadcast_to(height * k * radial + radius * k * up, (stacks, slices + 1, 3))
    side_p = (radius * t)[:, None, None] * radial[None, :, :]
    side_p[..., 1] = (0.5 * height - height * t)[:, None]
    side_uv = np.empty((stacks, slices + 1, 2))
    side_uv[..., 0] = (np.arange(slices + 1) / slices)[None, :]
    side_uv[..., 1] = (1.0 - t)[:, None]

    j = np.arange(slices, dtype=np.int64)
    row1 = slices
    apex_f = np.stack([j, row1 + j, row1 + j + 1], axis=-1)
    side_f = _grid_faces(stacks - 1, slices, offset=row1)

    parts_p = [apex_p, side_p.reshape(-1, 3)]
    parts_n = [apex_n, side_n.reshape(-1, 3)]
    parts_uv = [apex_uv, side_uv.reshape(-1, 2)]
    parts_f = [apex_f, side_f]
    if caps:
        n = slices + stacks * (slices + 1)
        p, nn, uv, f = _disk(radius, -0.5 * height, slices, False, n)
        parts_p.append(p)
        parts_n.append(nn)
        parts_uv.append(uv)
        parts_f.append(f)
    return _finish(np.concatenate(parts_p), np.concatenate(parts_f),
                   np.concatenate(parts_n), np.concatenate(parts_uv))


# --------------------------------------------------------------------------- registry

SHAPES: dict[str, Callable[..., Mesh]] = {
    "sphere": sphere,
    "cube": cube,
    "plane": plane,
    "torus": torus,
    "cylinder": cylinder,
    "cone": cone,
    "teapot": teapot,
}

# what the scene key ``segments = [a, b]`` sets, per primitive
_SEGMENT_KEYS: dict[str, tuple[str, ...]] = {
    "sphere": ("slices", "stacks"),
    "torus": ("segments",),  # native parameter, a pair
    "cylinder": ("slices", "stacks"),
    "cone": ("slices", "stacks"),
    "plane": ("divisions",),  # [n] or [nx, nz]
    "teapot": ("subdivision",),
}


def _map_segments(name: str, params: dict) -> dict:
    """Translate the scene key ``segments`` into the builder's own count parameters."""
    seg = params.pop("segments")
    keys = _SEGMENT_KEYS.get(name)
    if keys is None:
        raise InputError(f"{name} takes no 'segments'")
    if isinstance(seg, (str, bytes)) or not isinstance(seg, (Sequence, np.ndarray)):
        seg = [seg]
    seg = list(seg)
    if name == "torus":
        if len(seg) not in (1, 2):
            raise InputError(f"torus segments must be [major, minor], got {seg!r}")
        return {**params, "segments": (seg[0], 32) if len(seg) == 1 else tuple(seg)}
    if name == "plane":
        if len(seg) not in (1, 2):
            raise InputError(f"plane segments must be [n] or [nx, nz], got {seg!r}")
        if "divisions" in params:
            raise InputError("plane: give either 'segments' or 'divisions', not both")
        return {**params, "divisions": seg[0] if len(seg) == 1 else tuple(seg)}
    if not 1 <= len(seg) <= len(keys):
        want = "[" + ", ".join(keys) + "]"
        raise InputError(f"{name} segments must be {want}, got {seg!r}")
    out = dict(params)
    for key, value in zip(keys[: len(seg)], seg, strict=True):
        if key in out:
            raise InputError(f"{name}: give either 'segments' or '{key}', not both")
        out[key] = value
    return out


def make_shape(name: str, **params: object) -> Mesh:
    """Build the built-in shape called ``name`` from keyword parameters.

    Parameters
    ----------
    name : one of ``SHAPES`` (case-insensitive).
    **params : the builder's keyword arguments; ``segments=[a, b]`` is also accepted
        (sphere/cylinder/cone: slices, stacks; torus: major, minor; plane: divisions [n] or
        [nx, nz]; teapot: [subdivision]).

    Returns
    -------
    Mesh

    Raises
    ------
    phong.errors.InputError
        Unknown name, unknown parameter, or a bad parameter value.
    """
    key = name.strip().lower() if isinstance(name, str) else None
    if key not in SHAPES:
        valid = ", ".join(sorted(SHAPES))
        raise InputError(f"unknown primitive {name!r}; expected one of: {valid}")
    params = dict(params)
    if "segments" in params:
        params = _map_segments(key, params)
    builder = SHAPES[key]
    accepted = list(inspect.signature(builder).parameters)
    unknown = sorted(set(params) - set(accepted))
    if unknown:
        extra = ["segments"] if key in _SEGMENT_KEYS and key != "torus" else []
        raise InputError(
            f"{key}: unknown parameter(s) {', '.join(unknown)}; "
            f"expected some of: {', '.join(accepted + extra)}"
        )
    return builder(**params)
