"""NumPy twin of `phong.render`'s shading (one sample per pixel): the reference rasterizer's
visible face and barycentrics per pixel, the reference vertex stage, the reference
illumination equation, and the four shading models as the lecture defines them:

constant : once per object, at the mean of its view-space vertices, normal towards the eye
flat     : once per face, at its centroid, with its geometric (winding) normal
gouraud  : once per vertex, colours interpolated perspective-correct
phong    : normal and position interpolated, the normal renormalised, lit per pixel

Back faces (window-space winding) take the back material and the negated normal under
two-sided lighting. Colours are primary + secondary; clamped (each, then the sum) on request.
"""

from __future__ import annotations

import numpy as np

from phong.lighting.layout import pack_lights, pack_materials, pack_model
from phong.scene.mesh import mesh_with_normals
from reference import lighting as light_ref
from reference import raster as raster_ref
from reference import vertex as vertex_ref


def _frame(scene, width, height):
    view = scene.camera.view_from_world()
    proj = scene.camera.clip_from_view(width / height)
    pos, nrm, clip, faces, obj, vobj = [], [], [], [], [], []
    base = 0
    for i, o in enumerate(scene.objects):
        m = mesh_with_normals(o.mesh, o.crease_angle)
        vp, vn, c = vertex_ref.transform(m.positions, m.normals, view @ o.transform, proj)
        pos.append(vp), nrm.append(vn), clip.append(c)
        faces.append(m.faces.astype(np.int64) + base)
        obj.append(np.full(len(m.faces), i))
        vobj.append(np.full(len(m.positions), i))
        base += len(m.positions)
    return (view, np.concatenate(pos), np.concatenate(nrm), np.concatenate(clip),
            np.concatenate(faces), np.concatenate(obj), np.concatenate(vobj))


def render(scene, width, height, shading, specular="blinn", clamp=False):
    """(H, W, 3) float64, top row first, black background."""
    view, pos, nrm, clip, faces, face_obj, vert_obj = _frame(scene, width, height)
    materials, rows = [], {}
    for o in scene.objects:
        for m in (o.material, o.back_material or o.material):
            rows.setdefault(id(m), len(materials))
            if rows[id(m)] == len(materials):
                materials.append(m)
    mats = pack_materials(materials)
    obj_mat = np.array([[rows[id(o.material)], rows[id(o.back_material or o.material)]]
                        for o in scene.objects])
    lights = pack_lights(scene.lights, view)
    model = pack_model(scene.light_model, specular)
    two_side = scene.light_model.two_side

    face_id, _depth, bary = raster_ref.rasterize(clip, faces, width, height)
    covered = face_id >= 0
    f = face_id[covered]
    w = bary[covered].astype(np.float64)
    xw = clip[:, :2] / clip[:, 3:4]
    a, b, c = (xw[faces[:, k]] for k in range(3))
    area = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
    side = ((area < 0) & two_side).astype(int)[f]

    def lit(points, normals, objects, sides):
        sign = np.where(sides == 1, -1.0, 1.0)[:, None]
        n = light_ref._unit(normals) * sign
        surface = light_ref.material_surface(mats, obj_mat[objects, sides])
        vis = np.ones((len(points), len(lights)))
        p, s = light_ref.shade(points, n, light_ref.eye_directions(points, model), surface,
                               lights, model, vis)
        return (np.clip(p, 0, 1), np.clip(s, 0, 1)) if clamp else (p, s)

    corners = faces[f]
    if shading == "gouraud":
        out = np.zeros((len(f), 3))
        for s in (0, 1):
            pv, sv = lit(pos, nrm, vert_obj, np.full(len(pos), s))
            prim = np.einsum("ij,ijk->ik", w, pv[corners])
            sec = np.einsum("ij,ijk->ik", w, sv[corners])
            col = np.minimum(prim + sec, 1.0) if clamp else prim + sec
            out = np.where((side == s)[:, None], col, out)
    elif shading == "phong":
        p = np.einsum("ij,ijk->ik", w, pos[corners])
        n = np.einsum("ij,ijk->ik", w, nrm[corners])
        pv, sv = lit(p, n, face_obj[f], side)
        out = np.minimum(pv + sv, 1.0) if clamp else pv + sv
    elif shading == "flat":
        centroid = pos[faces].mean(axis=1)
        normal = np.cross(pos[faces[:, 1]] - pos[faces[:, 0]], pos[faces[:, 2]] - pos[faces[:, 0]])
        out = np.zeros((len(f), 3))
        for s in (0, 1):
            pv, sv = lit(centroid, normal, face_obj, np.full(len(faces), s))
            col = np.minimum(pv + sv, 1.0) if clamp else pv + sv
            out = np.where((side == s)[:, None], col[f], out)
    elif shading == "constant":
        n_obj = len(scene.objects)
        centre = np.array([pos[vert_obj == i].mean(axis=0) for i in range(n_obj)])
        out = np.zeros((len(f), 3))
        for s in (0, 1):
            pv, sv = lit(centre, np.tile([0.0, 0.0, 1.0], (n_obj, 1)), np.arange(n_obj),
                         np.full(n_obj, s))
            col = np.minimum(pv + sv, 1.0) if clamp else pv + sv
            out = np.where((side == s)[:, None], col[face_obj[f]], out)
    else:
        raise ValueError(shading)
    image = np.zeros((height, width, 3))
    image[covered] = out
    return image
