"""Vertex stage: every object's vertices to view and clip space (`phong._kernels.vertex`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from phong._arena import scratch
from phong._kernels.vertex import VertexOutput, VertexTransform, transform_vertices
from phong.errors import InputError
from phong.scene.mesh import mesh_with_normals
from phong.scene.scene import Scene

__all__ = ["FrameGeometry", "VertexOutput", "VertexTransform", "inverse_upper3", "transform",
           "vertex_stage"]


@dataclass(frozen=True)
class FrameGeometry:
    """All objects of a frame concatenated, after the vertex stage.

    vertices : `VertexOutput` (view_pos, view_nrm (V, 3) float32, clip (V, 4) float64)
    faces : (F, 3) int32; face_obj : (F,) int32 and vert_obj : (V,) int32, the object of
        each face and vertex; obj_mat : (O, 2) int32 front/back rows of `materials`
    materials : the scene's materials in row order (`phong.lighting.layout.pack_materials`)
    obj_centre : (O, 3) float64 view-space centre of each object
    """

    vertices: VertexOutput
    faces: np.ndarray
    face_obj: np.ndarray
    vert_obj: np.ndarray
    obj_mat: np.ndarray
    materials: list
    obj_centre: np.ndarray


def inverse_upper3(m: np.ndarray) -> np.ndarray:
    """The upper 3x3 of m's inverse, (3, 3) float64, as Mesa computes it for normals; the
    identity where Mesa finds m singular (m_matrix.c: a singular matrix gets the identity
    as its inverse), so that a flattening or projective shadow matrix draws as in GL.

    Mesa's test depends on the matrix's kind: an affine matrix whose 3x3 part keeps angles
    (a rotation times one scale) is singular only at scale 0; another affine one when its
    determinant squared is below 1e-25; a projective one when elimination meets a zero pivot.
    """
    with np.errstate(all="ignore"):  # a matrix of inf or nan (GL draws nothing) warns nothing
        return _inverse_upper3(np.asarray(m, dtype=np.float64))


def _inverse_upper3(m: np.ndarray) -> np.ndarray:
    a = m[:3, :3]
    if np.array_equal(m[3], [0.0, 0.0, 0.0, 1.0]):
        gram = a.T @ a
        scale = gram[0, 0]
        if np.allclose(gram, scale * np.eye(3), rtol=1e-6, atol=0.0):  # angle-preserving
            return a.T / scale if scale > 0.0 else np.eye(3)
        det = float(np.linalg.det(a))
        return np.linalg.inv(a) if det * det >= 1e-25 else np.eye(3)
    try:
        return np.linalg.inv(m)[:3, :3]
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
        transform_vertices(positions, normals, xf, out, 0)
    return out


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
    obj_mat, centre = [], []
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
        centre.append(out.view_pos[base:base + n].mean(axis=0, dtype=np.float64) if n
                      else np.zeros(3))
        base += n
        fbase += nf
    if not scene.objects:
        obj_mat, centre = [(0, 0)], [np.zeros(3)]
    return FrameGeometry(
        vertices=out,
        faces=faces,
        face_obj=face_obj,
        vert_obj=vert_obj,
        obj_mat=np.asarray(obj_mat, dtype=np.int32).reshape(-1, 2),
        materials=materials,
        obj_centre=np.asarray(centre, dtype=np.float64).reshape(-1, 3),
    )
