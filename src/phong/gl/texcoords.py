"""Texture coordinates per vertex: GL's coordinate generation, then the texture matrix.

GL 2.1 §2.11.4 (glTexGen), per enabled coordinate of (s, t, r, q):

    GL_OBJECT_LINEAR   g = p_o · plane_o                  (object coordinates)
    GL_EYE_LINEAR      g = p_e · (plane_e M^-1)           (stored at glTexGen's moment)
    GL_SPHERE_MAP      r = u - 2 n (n·u), m = 2 sqrt(rx² + ry² + (rz + 1)²),
                       s = rx/m + 1/2, t = ry/m + 1/2     (u the unit eye-space position,
                                                           n the eye-space normal)
    GL_REFLECTION_MAP  (s, t, r) = r                      (GL 1.3)
    GL_NORMAL_MAP      (s, t, r) = n                      (GL 1.3)

then (s, t, r, q) is multiplied by the texture matrix (§2.11.2). For a 2D texture the
rasterizer interpolates two coordinates, so s/q and t/q are taken per vertex: exact for
q = 1 (every texture matrix without a projective row); a projective texture matrix
interpolates differently from GL's per-fragment division. A cube map looks up the direction
(s, t, r) (§3.8.6), which q only scales; Mesa still divides by q per fragment (a projective
lookup), which turns the direction round where q < 0, so (s, t, r) are taken times the sign
of q: as Mesa wherever q keeps one sign over a triangle.
"""

from __future__ import annotations

import numpy as np

from phong.gl import constants as C

_COORDS = ((int(C.GL_S), int(C.GL_TEXTURE_GEN_S)), (int(C.GL_T), int(C.GL_TEXTURE_GEN_T)),
           (int(C.GL_R), int(C.GL_TEXTURE_GEN_R)), (int(C.GL_Q), int(C.GL_TEXTURE_GEN_Q)))
SPHERE_MAP, REFLECTION_MAP, NORMAL_MAP = (int(C.GL_SPHERE_MAP), int(C.GL_REFLECTION_MAP),
                                          int(C.GL_NORMAL_MAP))


def _reflection(view_pos: np.ndarray, view_nrm: np.ndarray) -> np.ndarray:
    """r = u - 2 n (n·u), u the unit vector from the eye to each vertex (n, 3)."""
    u = view_pos[:, :3].astype(np.float64)
    with np.errstate(all="ignore"):
        u = u / np.linalg.norm(u, axis=1, keepdims=True)
        n = np.broadcast_to(view_nrm, u.shape).astype(np.float64)
        return u - 2.0 * n * np.sum(n * u, axis=1, keepdims=True)


def texture_coords(ctx, positions: np.ndarray, view_nrm: np.ndarray,
                   texcoords: np.ndarray, cube: bool = False) -> np.ndarray:
    """(n, 2) float32 (s/q, t/q) of a primitive's vertices; for a cube map (cube) (n, 3)
    float32 (s, t, r) times the sign of q.

    positions : (n, 2..4) object coordinates (z = 0, w = 1 where not given);
    view_nrm : (n, 3) or (1, 3) eye-space normals (normalized as GL_NORMALIZE says);
    texcoords : (n, 4) or (1, 4) the vertices' glTexCoord (s, t, r, q)
    """
    n = positions.shape[0]
    positions = _homogeneous(np.asarray(positions, np.float64))
    view_pos = None
    stq = np.array(np.broadcast_to(np.asarray(texcoords, np.float64), (n, 4)))
    unit = ctx.texture_unit
    reflected = None
    with np.errstate(all="ignore"):
        for k, (coord, cap) in enumerate(_COORDS):
            if not ctx.is_enabled(cap):
                continue
            gen = unit.texgen[coord]
            if gen.mode == int(C.GL_OBJECT_LINEAR):
                stq[:, k] = positions @ np.asarray(gen.object_plane)
            elif gen.mode == int(C.GL_EYE_LINEAR):
                view_pos = positions @ ctx.modelview.T if view_pos is None else view_pos
                stq[:, k] = view_pos @ np.asarray(gen.eye_plane)
            elif gen.mode == NORMAL_MAP and k < 3:
                stq[:, k] = np.broadcast_to(view_nrm, (n, 3))[:, k]
            elif gen.mode in (SPHERE_MAP, REFLECTION_MAP) and k < 3:
                if reflected is None:
                    view_pos = positions @ ctx.modelview.T if view_pos is None else view_pos
                    reflected = _reflection(view_pos, view_nrm)
                if gen.mode == REFLECTION_MAP:
                    stq[:, k] = reflected[:, k]
                elif k < 2:
                    rx, ry, rz = reflected[:, 0], reflected[:, 1], reflected[:, 2]
                    m = 2.0 * np.sqrt(rx * rx + ry * ry + (rz + 1.0) ** 2)
                    stq[:, k] = reflected[:, k] / m + 0.5
        matrix = ctx.stacks[int(C.GL_TEXTURE)][-1]
        if not _is_identity(matrix):
            stq = stq @ matrix.T
        if cube:
            sign = np.where(stq[:, 3:4] < 0.0, -1.0, 1.0)
            return np.ascontiguousarray(stq[:, :3] * sign, dtype=np.float32)
        q = stq[:, 3:4]
        st = stq[:, :2] if np.all(q == 1.0) else stq[:, :2] / q
    return np.ascontiguousarray(st, dtype=np.float32)


def _homogeneous(p: np.ndarray) -> np.ndarray:
    """(n, 4) of (n, 2..4) coordinates: z = 0, w = 1 where not given (GL 2.1 §2.7)."""
    if p.shape[1] == 4:
        return p
    out = np.zeros((p.shape[0], 4))
    out[:, 3] = 1.0
    out[:, :p.shape[1]] = p
    return out


def _is_identity(m: np.ndarray) -> bool:
    return bool(np.array_equal(m, np.eye(4)))


def eye_plane(ctx, plane) -> tuple:
    """glTexGen's GL_EYE_PLANE as stored: plane · M^-1, M the modelview now (§2.11.4)."""
    p = np.asarray(plane, np.float64)[:4]
    m = ctx.modelview
    with np.errstate(all="ignore"):
        inv = np.linalg.inv(m) if np.isfinite(m).all() and np.linalg.det(m) != 0 else m
    return tuple(float(x) for x in p @ inv)
