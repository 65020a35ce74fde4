"""Render passes from a visibility buffer: per pixel, the visible face's data.

`fill_passes` reads the face and perspective-correct barycentrics of each pixel centre
(`VisibilityTarget`) and writes the passes whose arrays are not empty (a pass not wanted is
given as a (0, 0[, 3]) array and costs one test per pixel):

    linear_depth  -z_eye = -(b0·z0 + b1·z1 + b2·z2), the view-space depth interpolated
    normals       world_from_view · normalize(b0·n0 + b1·n1 + b2·n2), or · the face normal
                  normalize((p1 - p0) x (p2 - p0)) for flat shading (negated for an object
                  whose transform mirrors); zero where undefined
    albedo        the diffuse colour of the material row lighting the pixel
    object_id     the face's object;  material_id: the row's material id

The row is the object's front row, or its back row where lighting is two-sided and the
face is seen from behind: clockwise in the window, which in eye space is
(p1 - p0) x (p2 - p0) · p0 > 0 (the eye at the origin), or its z < 0 for an orthographic eye.
"""

from __future__ import annotations

import math

import numpy as np

from phong._jit import claim, kernel, run_parallel

_FILL_PASSES_CHUNK = 4  # items a thread takes at a time


def fill_passes(face_id, bary, faces, view_pos, view_nrm, face_obj, obj_mat, obj_mirror,
                row_diffuse, row_id, world_from_view, flat, two_side, ortho, linear_depth,
                normals, albedo, object_id, material_id) -> None:
    """face_id (H, W) int32, -1 where empty; bary (H, W, 3) float32; faces (F, 3) int32;
    view_pos, view_nrm (V, 3) float32; face_obj (F,) int32; obj_mat (O, 2) int32 rows;
    obj_mirror (O,) bool, the face normal negated (a mirroring transform);
    row_diffuse (M, 3) float32 and row_id (M,) int32 per row; world_from_view (3, 3) float64.
    Outputs (H, W[, 3]) float32 / int32, or empty when not wanted."""
    run_parallel(_fill_passes_chunks, -(-face_id.shape[0] // _FILL_PASSES_CHUNK), face_id, bary,
                 faces, view_pos, view_nrm, face_obj, obj_mat, obj_mirror, row_diffuse, row_id,
                 world_from_view, flat, two_side, ortho, linear_depth, normals, albedo, object_id,
                 material_id)


@kernel(counted=False)
def _fill_passes_chunks(face_id, bary, faces, view_pos, view_nrm, face_obj, obj_mat, obj_mirror,
                        row_diffuse, row_id, world_from_view, flat, two_side, ortho, linear_depth,
                        normals, albedo, object_id, material_id, work):
    """The chunks of `fill_passes` that this thread claims from `work`."""
    height, width = face_id.shape
    want_z = linear_depth.shape[0] > 0
    want_n = normals.shape[0] > 0
    want_a = albedo.shape[0] > 0
    want_o = object_id.shape[0] > 0
    want_m = material_id.shape[0] > 0
    n_items = height
    while True:
        lo = claim(work) * _FILL_PASSES_CHUNK
        if lo >= n_items:
            break
        for y in range(lo, min(n_items, lo + _FILL_PASSES_CHUNK)):
            for x in range(width):
                f = face_id[y, x]
                if f < 0:
                    if want_z:
                        linear_depth[y, x] = 0.0
                    if want_n:
                        normals[y, x, 0] = 0.0
                        normals[y, x, 1] = 0.0
                        normals[y, x, 2] = 0.0
                    if want_a:
                        albedo[y, x, 0] = 0.0
                        albedo[y, x, 1] = 0.0
                        albedo[y, x, 2] = 0.0
                    if want_o:
                        object_id[y, x] = -1
                    if want_m:
                        material_id[y, x] = -1
                    continue
                i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
                b0 = np.float64(bary[y, x, 0])
                b1 = np.float64(bary[y, x, 1])
                b2 = np.float64(bary[y, x, 2])
                if want_z:
                    z = (b0 * view_pos[i0, 2] + b1 * view_pos[i1, 2]) + b2 * view_pos[i2, 2]
                    linear_depth[y, x] = -z
                o = face_obj[f]
                if want_o:
                    object_id[y, x] = o
                need_face = (want_n and flat) or ((want_a or want_m) and two_side)
                gx = gy = gz = 0.0
                if need_face:  # the geometric normal, from the CCW winding, in float64
                    ax, ay, az = (np.float64(view_pos[i0, 0]), np.float64(view_pos[i0, 1]),
                                  np.float64(view_pos[i0, 2]))
                    ux, uy, uz = view_pos[i1, 0] - ax, view_pos[i1, 1] - ay, view_pos[i1, 2] - az
                    vx, vy, vz = view_pos[i2, 0] - ax, view_pos[i2, 1] - ay, view_pos[i2, 2] - az
                    gx = uy * vz - uz * vy
                    gy = uz * vx - ux * vz
                    gz = ux * vy - uy * vx
                if want_n:
                    if flat:
                        nx, ny, nz = gx, gy, gz
                        if obj_mirror[o]:
                            nx, ny, nz = -gx, -gy, -gz
                    else:
                        nx = (b0 * view_nrm[i0, 0] + b1 * view_nrm[i1, 0]) + b2 * view_nrm[i2, 0]
                        ny = (b0 * view_nrm[i0, 1] + b1 * view_nrm[i1, 1]) + b2 * view_nrm[i2, 1]
                        nz = (b0 * view_nrm[i0, 2] + b1 * view_nrm[i1, 2]) + b2 * view_nrm[i2, 2]
                    length = math.sqrt(nx * nx + ny * ny + nz * nz)
                    if length > 0.0:
                        nx, ny, nz = nx / length, ny / length, nz / length
                    else:
                        nx = ny = nz = 0.0
                    for c in range(3):
                        normals[y, x, c] = (world_from_view[c, 0] * nx + world_from_view[c, 1] * ny
                                            + world_from_view[c, 2] * nz)
                if want_a or want_m:
                    side = 0
                    if two_side:
                        if ortho:
                            back = gz < 0.0
                        else:
                            back = (gx * view_pos[i0, 0] + gy * view_pos[i0, 1]
                                    + gz * view_pos[i0, 2]) > 0.0
                        side = 1 if back else 0
                    row = obj_mat[o, side]
                    if want_a:
                        albedo[y, x, 0] = row_diffuse[row, 0]
                        albedo[y, x, 1] = row_diffuse[row, 1]
                        albedo[y, x, 2] = row_diffuse[row, 2]
                    if want_m:
                        material_id[y, x] = row_id[row]
