"""A plain NumPy twin of `phong._kernels.passes.fill_passes`, written from the passes'
conventions (`phong.raster.passes`): gather the visible face's vertices at every covered
pixel, interpolate with the barycentrics, and scatter into full planes."""

from __future__ import annotations

import numpy as np


def passes(face_id, bary, faces, view_pos, view_nrm, face_obj, obj_mat, obj_mirror, row_diffuse,
           row_id, world_from_view, flat: bool, two_side: bool,
           ortho: bool) -> dict[str, np.ndarray]:
    height, width = face_id.shape
    hit = face_id >= 0
    face = face_id[hit]
    tri = faces[face]
    b = bary[hit].astype(np.float64)
    p = view_pos[tri].astype(np.float64)  # (n, 3 vertices, 3)

    def plane(values, fill, dtype, channels=0):
        a = np.full((height, width, channels) if channels else (height, width), fill, dtype)
        a[hit] = values
        return a

    geo = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    if flat:  # the winding's normal, negated where the object's transform mirrors
        n = np.where(obj_mirror[face_obj[face]][:, None], -geo, geo)
    else:
        n = np.einsum("nkc,nk->nc", view_nrm[tri].astype(np.float64), b)
    length = np.linalg.norm(n, axis=1)[:, None]
    n = np.divide(n, length, out=np.zeros_like(n), where=length > 0)
    if two_side:
        back = geo[:, 2] < 0 if ortho else np.einsum("nc,nc->n", geo, p[:, 0]) > 0
    else:
        back = np.zeros(face.shape[0], dtype=bool)
    obj = face_obj[face]
    row = obj_mat[obj, back.astype(np.int64)]
    return {"linear_depth": plane(-np.einsum("nk,nk->n", p[:, :, 2], b), 0.0, np.float32),
            "normals": plane(n @ world_from_view.T, 0.0, np.float32, 3),
            "albedo": plane(row_diffuse[row], 0.0, np.float32, 3),
            "object_id": plane(obj, -1, np.int32),
            "material_id": plane(row_id[row], -1, np.int32)}
