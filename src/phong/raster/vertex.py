"""Vertex stage: every object's vertices to view and clip space (`phong._kernels.vertex`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from phong._arena import scratch
from phong._kernels.lighting import TRACK_AMBIENT, TRACK_DIFFUSE, TRACK_EMISSION, TRACK_SPECULAR
from phong._kernels.vertex import (
    VertexOutput,
    VertexTransform,
    transform_vertices,
)
from phong.errors import InputError
from phong.scene.mesh import mesh_with_normals
from phong.scene.scene import Scene

__all__ = ["FrameGeometry", "VertexOutput", "VertexTransform", "inverse_upper3", "transform",
           "transform_into", "vertex_stage"]


@dataclass(frozen=True)
class FrameGeometry:
    """All objects of a frame concatenated, after the vertex stage.

    vertices : `VertexOutput` (view_pos, view_nrm (V, 3) float32, clip (V, 4) float64)
    faces : (F, 3) int32; face_obj : (F,) int32 and vert_obj : (V,) int32, the object of
        each face and vertex; obj_mat : (O, 2) int32 front/back rows of `materials`
    materials : the scene's materials in row order (`phong.lighting.layout.pack_materials`)
    obj_centre : (O, 3) float64 view-space centre of each object
    obj_mirror : (O,) bool, whether the object's view_from_object mirrors (det < 0): its
        triangles' winding is reversed in view space, so a face normal from the winding
        points inward and is negated (the normal matrix keeps vertex normals outward)
    uvs : (V, 2) float32 texture coordinates (zeros for meshes without), or (1, 2) when no
        mesh has any
    colors : (V, 4) float32 vertex colours (white for objects without), or (1, 4) when no
        object has any; obj_track : (O,) int32 the TRACK_* bits of the material colours each
        object's vertex colours replace (`Object.color_material`), 0 without colours
    """

    vertices: VertexOutput
    faces: np.ndarray
    face_obj: np.ndarray
    vert_obj: np.ndarray
    obj_mat: np.ndarray
    materials: list
    obj_centre: np.ndarray
    obj_mirror: np.ndarray
    uvs: np.ndarray
    colors: np.ndarray
    obj_track: np.ndarray


def _frame_uvs(meshes: list, n_vertices: int) -> np.ndarray:
    """The frame's texture coordinates, zeros for meshes without ((1, 2) for none)."""
    if all(m.uvs is None for m in meshes):
        return np.zeros((1, 2), dtype=np.float32)
    uvs = np.zeros((n_vertices, 2), dtype=np.float32)
    base = 0
    for m in meshes:
        n = m.positions.shape[0]
        if m.uvs is not None:
            uvs[base:base + n] = m.uvs
        base += n
    return uvs


# `Object.color_material` as colour-material bits (GL's glColorMaterial modes)
COLOR_MATERIAL_BITS = {"ambient_and_diffuse": TRACK_AMBIENT | TRACK_DIFFUSE,
                       "diffuse": TRACK_DIFFUSE, "ambient": TRACK_AMBIENT,
                       "specular": TRACK_SPECULAR, "emission": TRACK_EMISSION, "none": 0}


def _frame_colors(scene: Scene, meshes: list, n_vertices: int) -> tuple[np.ndarray, np.ndarray]:
    """The frame's vertex colours and each object's colour-material bits."""
    track = np.array([COLOR_MATERIAL_BITS[o.color_material] if m.colors is not None else 0
                      for o, m in zip(scene.objects, meshes, strict=True)] or [0],
                     dtype=np.int32)
    if not track.any():
        return np.ones((1, 4), dtype=np.float32), track
    colors = np.ones((n_vertices, 4), dtype=np.float32)
    base = 0
    for m in meshes:
        n = m.positions.shape[0]
        if m.colors is not None:
            colors[base:base + n] = m.colors
        base += n
    return colors, track


def inverse_upper3(m: np.ndarray) -> np.ndarray:
    """The upper 3x3 of m's inverse, (3, 3) float64, as Mesa computes it for normals; the
    identity where Mesa finds m singular (m_matrix.c: a singular matrix gets the identity
    as its inverse), so that a flattening or projective shadow matrix draws as in GL.

    Mesa's test depends on the matrix's kind: an affine matrix whose 3x3 part keeps angles
    (a rotation times one scale) is singular only at scale 0; another affine one when its
    determinant squared is below 1e-25; a projective one when elimination meets a zero pivot.
    """
    (a00, a01, a02, _), (a10, a11, a12, _), (a20, a21, a22, _), last = \
        np.asarray(m, dtype=np.float64).tolist()
    # in Python floats: a few microseconds a draw, and IEEE results (inf, nan) without warnings
    if last == [0.0, 0.0, 0.0, 1.0]:
        g00 = a00 * a00 + a10 * a10 + a20 * a20  # the Gram matrix a^T a
        g11 = a01 * a01 + a11 * a11 + a21 * a21
        g22 = a02 * a02 + a12 * a12 + a22 * a22
        g01 = a00 * a01 + a10 * a11 + a20 * a21
        g02 = a00 * a02 + a10 * a12 + a20 * a22
        g12 = a01 * a02 + a11 * a12 + a21 * a22
        tol = 1e-6 * abs(g00)
        if g01 == 0.0 and g02 == 0.0 and g12 == 0.0 and abs(g11 - g00) <= tol and \
                abs(g22 - g00) <= tol:  # angle-preserving: the inverse is a^T / scale
            if not g00 > 0.0:
                return np.eye(3)
            k = 1.0 / g00
            return np.array([[a00 * k, a10 * k, a20 * k], [a01 * k, a11 * k, a21 * k],
                             [a02 * k, a12 * k, a22 * k]])
        c00, c01, c02 = a11 * a22 - a12 * a21, a02 * a21 - a01 * a22, a01 * a12 - a02 * a11
        c10, c11, c12 = a12 * a20 - a10 * a22, a00 * a22 - a02 * a20, a02 * a10 - a00 * a12
        c20, c21, c22 = a10 * a21 - a11 * a20, a01 * a20 - a00 * a21, a00 * a11 - a01 * a10
        det = a00 * c00 + a01 * c10 + a02 * c20
        if not det * det >= 1e-25:  # nan included
            return np.eye(3)
        k = 1.0 / det
        return np.array([[c00 * k, c01 * k, c02 * k], [c10 * k, c11 * k, c12 * k],
                         [c20 * k, c21 * k, c22 * k]])
    try:
        with np.errstate(all="ignore"):
            return np.linalg.inv(np.asarray(m, dtype=np.float64))[:3, :3]
    except np.linalg.LinAlgError:
        return np.eye(3)


def transform(positions: np.ndarray, normals: np.ndarray, xf: VertexTransform) -> VertexOutput:
    """One batch of vertices through `xf`, into new arrays.

    positions : (n, 2..4) object coordinates; normals : (n, 3), or (1, 3) for all vertices
    """
    n = positions.shape[0]
    out = VertexOutput(view_pos=np.empty((n, 3), dtype=np.float32),
                       view_nrm=np.empty((n, 3), dtype=np.float32),
                       clip=np.empty((n, 4), dtype=np.float64))
    with np.errstate(all="ignore"):  # as compiled: IEEE results, overflow to inf, no warning
        transform_into(positions, normals, xf, out, 0)
    return out


def transform_into(positions: np.ndarray, normals: np.ndarray, xf: VertexTransform,
                   out: VertexOutput, base: int) -> None:
    """Rows base .. base + n of `out` for n vertices through `xf` (on one thread below
    `phong._kernels.vertex.CHUNK` vertices); floating-point errors give IEEE values under
    the caller's np.errstate."""
    transform_vertices(positions, normals, xf, out, base)


def _check_finite(obj, out: VertexOutput, base: int, n: int) -> None:
    """Refuse an object whose transformed positions overflow float32 (|x| > 3.4e38 in view
    space: a huge mesh, transform or camera distance): it would draw as nothing, silently."""
    if n and not (np.isfinite(out.view_pos[base:base + n]).all()
                  and np.isfinite(out.clip[base:base + n]).all()):
        raise InputError(f"object {obj.name!r}: its positions in view space overflow float32 "
                         "(beyond 3.4e38): scale the mesh, its transform or the scene down",
                         where=f"object {obj.name}")


def vertex_stage(scene: Scene, view_from_world: np.ndarray,
                 clip_from_view: np.ndarray) -> FrameGeometry:
    """Object -> view -> clip space for every object; normals by the inverse transpose.

    The arrays are this thread's scratch buffers (`phong._arena`), valid until its next render.
    """
    materials: list = []
    index: dict[int, int] = {}

    def mat_row(m) -> int:
        if id(m) not in index:
            index[id(m)] = len(materials)
            materials.append(m)
        return index[id(m)]

    meshes = [mesh_with_normals(o.mesh, o.crease_angle) for o in scene.objects]
    n_vertices = sum(m.positions.shape[0] for m in meshes)
    n_faces = sum(m.faces.shape[0] for m in meshes)
    out = VertexOutput(view_pos=scratch("geo.pos", (n_vertices, 3), np.float32),
                       view_nrm=scratch("geo.nrm", (n_vertices, 3), np.float32),
                       clip=scratch("geo.clip", (n_vertices, 4), np.float64))
    faces = scratch("geo.faces", (n_faces, 3), np.int32)
    face_obj = scratch("geo.face_obj", n_faces, np.int32)
    vert_obj = scratch("geo.vert_obj", n_vertices, np.int32)
    obj_mat, centre, mirror = [], [], []
    base = fbase = 0
    for i, (obj, mesh) in enumerate(zip(scene.objects, meshes, strict=True)):
        m = view_from_world @ obj.transform
        n, nf = mesh.positions.shape[0], mesh.faces.shape[0]
        xf = VertexTransform(view_from_object=m, normal_matrix=inverse_upper3(m).T,
                             clip_from_view=clip_from_view, normal_scale=1.0, normalize=False)
        with np.errstate(all="ignore"):  # as compiled (NUMBA_DISABLE_JIT runs numpy)
            transform_vertices(mesh.positions, mesh.normals, xf, out, base)
        _check_finite(obj, out, base, n)
        np.add(mesh.faces, base, out=faces[fbase:fbase + nf])
        face_obj[fbase:fbase + nf] = i
        vert_obj[base:base + n] = i
        obj_mat.append((mat_row(obj.material), mat_row(obj.back_material or obj.material)))
        mirror.append(bool(np.linalg.det(m[:3, :3]) < 0.0))
        centre.append(out.view_pos[base:base + n].mean(axis=0, dtype=np.float64) if n
                      else np.zeros(3))
        base += n
        fbase += nf
    if not scene.objects:
        obj_mat, centre, mirror = [(0, 0)], [np.zeros(3)], [False]
    colors, obj_track = _frame_colors(scene, meshes, n_vertices)
    return FrameGeometry(
        vertices=out,
        faces=faces,
        face_obj=face_obj,
        vert_obj=vert_obj,
        obj_mat=np.asarray(obj_mat, dtype=np.int32).reshape(-1, 2),
        materials=materials,
        obj_centre=np.asarray(centre, dtype=np.float64).reshape(-1, 3),
        obj_mirror=np.asarray(mirror, dtype=bool),
        uvs=_frame_uvs(meshes, n_vertices),
        colors=colors,
        obj_track=obj_track,
    )
