"""The Whitted ray tracer's kernels: camera rays, hit records, shadow rays, shading and the
rays each hit spawns (`phong.trace.whitted` runs them a bounce at a time over all rays).

Everything is in view space, as the rasterizer lights: the eye at the origin looking down
-Z. At a hit the local model is `shade_point`, the rasterizer's equation, with S_i from a
shadow ray per light; the global terms add the rays that carry

    I = I_local + kr·C_r·I_reflected + kt·C_t·I_transmitted

as a weight (rgb) per ray: a child's weight is its parent's times kr·C_r (the mirror ray
R = D - 2(D·N)N) or kt·C_t (the refracted ray of Snell's law n1·sin θ1 = n2·sin θ2;
under total internal reflection the transmitted weight goes to the reflected ray). With
Fresnel weighting, a transmissive material's weights become F·C_r and (1 - F)·C_t, F the
dielectric reflectance at the hit (exact, or Schlick's F0 + (1 - F0)(1 - cos θ)^5).
A ray inside a medium (a transmitted ray that entered a mesh, until it leaves) is absorbed
by Beer-Lambert's law: what reaches the next hit, a distance t on, is exp(-sigma_a·t) of it.
"""

from __future__ import annotations

import math

import numpy as np

from phong._jit import claim, kernel, run_parallel
from phong._kernels.area_lights import AREA_SAMPLES, area_point
from phong._kernels.lighting import (
    eye_direction,
    material_surface,
    shade_point,
    tracked_surface,
)
from phong._kernels.trace_maps import hit_surface, hit_textured
from phong.lighting.layout import (
    LIGHT_ATTENUATION,
    LIGHT_IS_SPOT,
    LIGHT_POSITION,
    LIGHT_POSITIONAL,
    LIGHT_SPOT_COS_CUTOFF,
    LIGHT_SPOT_DIRECTION,
)

F0, F1 = np.float32(0.0), np.float32(1.0)

# optics rows (per material): the global model's colours and the medium (its Beer-Lambert
# sigma_a per channel)
OPT_REFLECTIVE, OPT_TRANSMISSIVE, OPT_IOR, OPT_FRESNEL, OPT_ABSORPTION = 0, 3, 6, 7, 8
OPT_SIZE = 11
AIR = -1  # the medium of a ray outside every mesh
# Fresnel weighting
FRESNEL_NONE, FRESNEL_SCHLICK, FRESNEL_EXACT = 0, 1, 2
# hit record columns: p (3), lighting normal (3), facing geometric normal (3), entering,
# material row, vertex colour (4), facing interpolated normal (3), shadow rays' origin (3)
REC_P, REC_N, REC_NG, REC_ENTER, REC_MAT, REC_COLOR, REC_NS, REC_PS = 0, 3, 6, 9, 10, 11, 15, 18
REC_SIZE = 21
FAR = np.float32(1e30)  # the end of a ray that has none (a directional light's shadow ray)


_CAMERA_RAYS_CHUNK = 1024  # items a thread takes at a time


def camera_rays(view_from_clip, width, height, grid, jitter, first, origins, directions, tmax,
                cone) -> None:
    """Camera rays first .. first + N - 1 of the frame's, grid x grid samples per pixel
    (sample k of pixel r·W + c is ray (r·W + c)·grid² + k), pixel rows top first.

    view_from_clip : (4, 4) float64, the inverse projection; each ray runs from the near
        plane's point to the far plane's (an orthographic camera's rays are parallel)
    jitter : (grid², 2) float64 offsets of the samples inside the pixel, in [0, 1)
    origins, directions (unit) : (N, 3) float32; tmax : (N,) float32, the far plane's t
    cone : (N, 2) float32, the ray cone's width W_0 at the origin and spread γ (W(t) =
        W_0 + γ·t): a pixel's height on the near plane and its growth to the far plane's
        (`trace_maps`' level of detail; γ = 0 for an orthographic camera)
    """
    run_parallel(_camera_rays_chunks, -(-origins.shape[0] // _CAMERA_RAYS_CHUNK), view_from_clip,
                 width, height, grid, jitter, first, origins, directions, tmax, cone)


@kernel(counted=False)
def _camera_rays_chunks(view_from_clip, width, height, grid, jitter, first, origins, directions,
                        tmax, cone, work):
    """The chunks of `camera_rays` that this thread claims from `work`."""
    m = view_from_clip
    per = grid * grid
    n_items = origins.shape[0]
    while True:
        lo = claim(work) * _CAMERA_RAYS_CHUNK
        if lo >= n_items:
            break
        for row in range(lo, min(n_items, lo + _CAMERA_RAYS_CHUNK)):
            ray = first + row
            pixel = ray // per
            k = ray - pixel * per
            r = pixel // width
            c = pixel - r * width
            x = (c + jitter[k, 0]) / width * 2.0 - 1.0
            y = 1.0 - (r + jitter[k, 1]) / height * 2.0
            near = _unproject(m, x, y, -1.0)
            far = _unproject(m, x, y, 1.0)
            dx, dy, dz = far[0] - near[0], far[1] - near[1], far[2] - near[2]
            length = math.sqrt(dx * dx + dy * dy + dz * dz)
            origins[row, 0] = near[0]
            origins[row, 1] = near[1]
            origins[row, 2] = near[2]
            directions[row, 0] = dx / length
            directions[row, 1] = dy / length
            directions[row, 2] = dz / length
            tmax[row] = length
            dy = 2.0 / height
            a = _unproject(m, x, y + dy, -1.0)
            b = _unproject(m, x, y + dy, 1.0)
            w_near = math.sqrt((a[0] - near[0]) ** 2 + (a[1] - near[1]) ** 2
                               + (a[2] - near[2]) ** 2)
            w_far = math.sqrt((b[0] - far[0]) ** 2 + (b[1] - far[1]) ** 2 + (b[2] - far[2]) ** 2)
            cone[row, 0] = w_near
            cone[row, 1] = (w_far - w_near) / length


_RAY_DISTANCES_CHUNK = 1024  # items a thread takes at a time


def ray_distances(origins, directions, face, u, v, view_pos, faces, t) -> None:
    """t[k]: the distance along ray k to the point of `face` at barycentrics (u, v) (p =
    (1 - u - v)·p0 + u·p1 + v·p2), (p - o)·d; inf where face < 0."""
    run_parallel(_ray_distances_chunks, -(-face.shape[0] // _RAY_DISTANCES_CHUNK), origins,
                 directions, face, u, v, view_pos, faces, t)


@kernel(counted=False)
def _ray_distances_chunks(origins, directions, face, u, v, view_pos, faces, t, work):
    """The chunks of `ray_distances` that this thread claims from `work`."""
    n_items = face.shape[0]
    while True:
        lo = claim(work) * _RAY_DISTANCES_CHUNK
        if lo >= n_items:
            break
        for k in range(lo, min(n_items, lo + _RAY_DISTANCES_CHUNK)):
            f = face[k]
            if f < 0:
                t[k] = np.inf
                continue
            b1, b2 = np.float64(u[k]), np.float64(v[k])
            b0 = 1.0 - b1 - b2
            s = 0.0
            for j in range(3):
                p = (b0 * view_pos[faces[f, 0], j] + b1 * view_pos[faces[f, 1], j]
                     + b2 * view_pos[faces[f, 2], j])
                s += (p - origins[k, j]) * directions[k, j]
            t[k] = np.float32(s)


@kernel(inline=True)
def _unproject(m, x, y, z):
    w = m[3, 0] * x + m[3, 1] * y + m[3, 2] * z + m[3, 3]
    return ((m[0, 0] * x + m[0, 1] * y + m[0, 2] * z + m[0, 3]) / w,
            (m[1, 0] * x + m[1, 1] * y + m[1, 2] * z + m[1, 3]) / w,
            (m[2, 0] * x + m[2, 1] * y + m[2, 2] * z + m[2, 3]) / w)


_HIT_RECORDS_CHUNK = 1024  # items a thread takes at a time


def hit_records(origins, directions, t, face, u, v, view_pos, view_nrm, faces, face_obj,
                obj_mat, obj_mirror, colors, two_side, scale, rec, eps) -> None:
    """The surface at each hit (face >= 0): rec (K, REC_SIZE) float32, and eps[k], how far
    the rays it spawns start off the surface: 1e-5 of the scene's size `scale` and of the
    hit's distance from the origin, so that float32 rounding of p cannot put a spawned
    ray's origin behind its own triangle.

    t, face, u, v : the intersector's distance, face and barycentrics (p = (1-u-v)·p0 +
        u·p1 + v·p2); the lighting normal is the vertex normals interpolated and
        renormalised (Phong shading's), negated on a back face under two-sided lighting,
        where the back material is used (GL 2.1 §2.14.1; a face is a back face when the ray
        meets its winding's normal from behind); the facing geometric normal points back
        along the ray; entering = 1 where the ray meets the winding's front (into a closed
        mesh's medium), 0 where it leaves
    colors : (V, 4) or (1, 4) vertex colours, interpolated
    """
    run_parallel(_hit_records_chunks, -(-face.shape[0] // _HIT_RECORDS_CHUNK), origins,
                 directions, t, face, u, v, view_pos, view_nrm, faces, face_obj, obj_mat,
                 obj_mirror, colors, two_side, scale, rec, eps)


@kernel(counted=False)
def _hit_records_chunks(origins, directions, t, face, u, v, view_pos, view_nrm, faces, face_obj,
                        obj_mat, obj_mirror, colors, two_side, scale, rec, eps, work):
    """The chunks of `hit_records` that this thread claims from `work`."""
    n_colors = colors.shape[0]
    n_items = face.shape[0]
    while True:
        lo = claim(work) * _HIT_RECORDS_CHUNK
        if lo >= n_items:
            break
        for k in range(lo, min(n_items, lo + _HIT_RECORDS_CHUNK)):
            f = face[k]
            if f < 0:
                continue
            i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
            b1 = np.float32(u[k])
            b2 = np.float32(v[k])
            b0 = F1 - b1 - b2
            for j in range(3):
                rec[k, REC_P + j] = origins[k, j] + t[k] * directions[k, j]
            a = max(abs(rec[k, REC_P]), abs(rec[k, REC_P + 1]), abs(rec[k, REC_P + 2]))
            eps[k] = np.float32(1e-5) * scale + np.float32(1e-5) * a
            ax = view_pos[i1, 0] - view_pos[i0, 0]
            ay = view_pos[i1, 1] - view_pos[i0, 1]
            az = view_pos[i1, 2] - view_pos[i0, 2]
            bx = view_pos[i2, 0] - view_pos[i0, 0]
            by = view_pos[i2, 1] - view_pos[i0, 1]
            bz = view_pos[i2, 2] - view_pos[i0, 2]
            gx, gy, gz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
            o = face_obj[f]
            if obj_mirror[o]:  # a mirroring transform reverses the winding
                gx, gy, gz = -gx, -gy, -gz
            gl = math.sqrt(gx * gx + gy * gy + gz * gz)
            if gl > 0.0:
                gx, gy, gz = gx / gl, gy / gl, gz / gl
            front = (gx * directions[k, 0] + gy * directions[k, 1] + gz * directions[k, 2]) <= 0.0
            sign = F1 if front else -F1
            rec[k, REC_NG] = sign * gx
            rec[k, REC_NG + 1] = sign * gy
            rec[k, REC_NG + 2] = sign * gz
            rec[k, REC_ENTER] = F1 if front else F0
            nx = b0 * view_nrm[i0, 0] + b1 * view_nrm[i1, 0] + b2 * view_nrm[i2, 0]
            ny = b0 * view_nrm[i0, 1] + b1 * view_nrm[i1, 1] + b2 * view_nrm[i2, 1]
            nz = b0 * view_nrm[i0, 2] + b1 * view_nrm[i1, 2] + b2 * view_nrm[i2, 2]
            nl = math.sqrt(nx * nx + ny * ny + nz * nz)
            nl = F1 / nl if nl > 0.0 else F1
            rec[k, REC_NS] = sign * nx * nl
            rec[k, REC_NS + 1] = sign * ny * nl
            rec[k, REC_NS + 2] = sign * nz * nl
            _lifted(rec, k, view_pos, view_nrm, i0, i1, i2, b0, b1, b2, sign)
            side = 0
            if two_side and not front:
                side = 1
                nl = -nl
            rec[k, REC_N] = nx * nl
            rec[k, REC_N + 1] = ny * nl
            rec[k, REC_N + 2] = nz * nl
            rec[k, REC_MAT] = obj_mat[o, side]
            for j in range(4):
                if n_colors == 1:
                    rec[k, REC_COLOR + j] = colors[0, j]
                else:
                    rec[k, REC_COLOR + j] = (b0 * colors[i0, j] + b1 * colors[i1, j]
                                             + b2 * colors[i2, j])


@kernel(inline=True)
def _lifted(rec, k, view_pos, view_nrm, i0, i1, i2, b0, b1, b2, sign):
    """The shadow rays' origin: p lifted onto the curved surface the vertex normals
    describe, p' = p - Σ_i b_i·min((p - v_i)·n_i, 0)·n_i (Hanika 2021, "Hacking the shadow
    terminator"), so that a smooth-shaded, coarse mesh does not shadow itself along its
    terminator (p' = p on a flat face)."""
    for j in range(3):
        rec[k, REC_PS + j] = rec[k, REC_P + j]
    for i, b in ((i0, b0), (i1, b1), (i2, b2)):
        nx, ny, nz = view_nrm[i, 0] * sign, view_nrm[i, 1] * sign, view_nrm[i, 2] * sign
        nl = math.sqrt(nx * nx + ny * ny + nz * nz)
        if not nl > 0.0:
            continue
        nx, ny, nz = nx / nl, ny / nl, nz / nl
        d = ((rec[k, REC_P] - view_pos[i, 0]) * nx + (rec[k, REC_P + 1] - view_pos[i, 1]) * ny
             + (rec[k, REC_P + 2] - view_pos[i, 2]) * nz)
        if d < 0.0:
            rec[k, REC_PS] -= b * d * nx
            rec[k, REC_PS + 1] -= b * d * ny
            rec[k, REC_PS + 2] -= b * d * nz


@kernel(inline=True)
def _towards_light(lights, i, px, py, pz):
    """(unit L, distance, factor) from point p to light i: factor 0 where its spot cone or
    attenuation leaves no light (then no shadow ray is needed)."""
    lx = lights[i, LIGHT_POSITION]
    ly = lights[i, LIGHT_POSITION + 1]
    lz = lights[i, LIGHT_POSITION + 2]
    dist = FAR
    factor = F1
    if lights[i, LIGHT_POSITIONAL] != 0.0:
        lx -= px
        ly -= py
        lz -= pz
        d2 = lx * lx + ly * ly + lz * lz
        dist = np.float32(math.sqrt(d2))
        inv = F1 / dist if dist > 0.0 else F0
        lx, ly, lz = lx * inv, ly * inv, lz * inv
        den = (lights[i, LIGHT_ATTENUATION] + lights[i, LIGHT_ATTENUATION + 1] * dist
               + lights[i, LIGHT_ATTENUATION + 2] * d2)
        if not den > 0.0:
            factor = F0
    if lights[i, LIGHT_IS_SPOT] != 0.0:
        cos_a = -(lx * lights[i, LIGHT_SPOT_DIRECTION] + ly * lights[i, LIGHT_SPOT_DIRECTION + 1]
                  + lz * lights[i, LIGHT_SPOT_DIRECTION + 2])
        if cos_a < lights[i, LIGHT_SPOT_COS_CUTOFF]:
            factor = F0
    return lx, ly, lz, dist, factor


@kernel(inline=True)
def _shadow_ray(rec, k, lights, i, eps):
    """The shadow ray from hit k to light i: (needed, origin x, y, z, unit direction x, y,
    z, tmax). Needed where the light can reach the point (n·L > 0, inside its cone); it runs
    from p' (`_lifted`) moved eps[k] off the surface towards the light's side, to the light
    (its distance less the offsets; FAR for a directional light)."""
    lx, ly, lz, dist, factor = _towards_light(lights, i, rec[k, REC_P], rec[k, REC_P + 1],
                                              rec[k, REC_P + 2])
    ndl = rec[k, REC_N] * lx + rec[k, REC_N + 1] * ly + rec[k, REC_N + 2] * lz
    side = rec[k, REC_NG] * lx + rec[k, REC_NG + 1] * ly + rec[k, REC_NG + 2] * lz
    s = eps[k] if side >= 0.0 else -eps[k]
    return (factor != 0.0 and ndl > 0.0,
            rec[k, REC_PS] + s * rec[k, REC_NG], rec[k, REC_PS + 1] + s * rec[k, REC_NG + 1],
            rec[k, REC_PS + 2] + s * rec[k, REC_NG + 2], lx, ly, lz,
            dist - np.float32(2.0) * eps[k] if dist < FAR else FAR)


_COUNT_SHADOW_RAYS_CHUNK = 1024  # items a thread takes at a time


def count_shadow_rays(rec, face, lights, area, casting, eps, counts) -> None:
    """counts[k]: the shadow rays hit k needs (`_shadow_ray`): per casting light, one, or
    an area light's n (area[i, AREA_SAMPLES])."""
    run_parallel(_count_shadow_rays_chunks, -(-face.shape[0] // _COUNT_SHADOW_RAYS_CHUNK), rec,
                 face, lights, area, casting, eps, counts)


@kernel(counted=False)
def _count_shadow_rays_chunks(rec, face, lights, area, casting, eps, counts, work):
    """The chunks of `count_shadow_rays` that this thread claims from `work`."""
    n_items = face.shape[0]
    while True:
        lo = claim(work) * _COUNT_SHADOW_RAYS_CHUNK
        if lo >= n_items:
            break
        for k in range(lo, min(n_items, lo + _COUNT_SHADOW_RAYS_CHUNK)):
            c = 0
            if face[k] >= 0:
                for i in range(lights.shape[0]):
                    if casting[i] and _shadow_ray(rec, k, lights, i, eps)[0]:
                        c += np.int64(area[i, AREA_SAMPLES])
            counts[k] = c


_SHADOW_RAYS_CHUNK = 1024  # items a thread takes at a time


def shadow_rays(rec, face, lights, area, casting, eps, seed, start, origins, directions, tmax,
                target, share) -> None:
    """The shadow rays `count_shadow_rays` counted, hit k's from row start[k]: origin, unit
    direction, tmax, target = k·L + i, the entry of the (K, L) visibility it decides, and
    share = 1/n, its part of S_i. An area light's n rays run to the points
    `area_point(..., s, seed)` of its area (s = 0 .. n-1; the seed from seed[k], the hit's
    sample, and i: the same points for the same sample on every render), each moved off the
    surface to its own side; the lighting direction stays the light's position's."""
    run_parallel(_shadow_rays_chunks, -(-face.shape[0] // _SHADOW_RAYS_CHUNK), rec, face, lights,
                 area, casting, eps, seed, start, origins, directions, tmax, target, share)


@kernel(counted=False)
def _shadow_rays_chunks(rec, face, lights, area, casting, eps, seed, start, origins, directions,
                        tmax, target, share, work):
    """The chunks of `shadow_rays` that this thread claims from `work`."""
    n_l = lights.shape[0]
    n_items = face.shape[0]
    while True:
        lo = claim(work) * _SHADOW_RAYS_CHUNK
        if lo >= n_items:
            break
        for k in range(lo, min(n_items, lo + _SHADOW_RAYS_CHUNK)):
            if face[k] < 0:
                continue
            row = start[k]
            for i in range(n_l):
                if not casting[i]:
                    continue
                ray = _shadow_ray(rec, k, lights, i, eps)
                if not ray[0]:
                    continue
                n = np.int64(area[i, AREA_SAMPLES])
                for smp in range(n):
                    if n == 1:  # to the light's position
                        origins[row, 0], origins[row, 1], origins[row, 2] = ray[1], ray[2], ray[3]
                        directions[row, 0], directions[row, 1], directions[row, 2] = (
                            ray[4], ray[5], ray[6])
                        tmax[row] = ray[7]
                    else:
                        _area_ray(rec, k, lights, area, i, eps, smp, seed[k] * n_l + i, origins,
                                  directions, tmax, row)
                    target[row] = k * n_l + i
                    share[row] = F1 / np.float32(n)
                    row += 1


@kernel(inline=True)
def _area_ray(rec, k, lights, area, i, eps, smp, seed, origins, directions, tmax, row):
    """Shadow ray `row`: from hit k's p' (`_lifted`), moved eps[k] off the surface to the
    side of the point, to point smp of light i's area."""
    px, py, pz = rec[k, REC_PS], rec[k, REC_PS + 1], rec[k, REC_PS + 2]
    x, y, z = area_point(area, i, lights[i, LIGHT_POSITION], lights[i, LIGHT_POSITION + 1],
                         lights[i, LIGHT_POSITION + 2], px, py, pz, smp, seed)
    dx, dy, dz = x - px, y - py, z - pz
    dist = np.float32(math.sqrt(dx * dx + dy * dy + dz * dz))
    inv = F1 / dist if dist > 0.0 else F0
    dx, dy, dz = dx * inv, dy * inv, dz * inv
    side = rec[k, REC_NG] * dx + rec[k, REC_NG + 1] * dy + rec[k, REC_NG + 2] * dz
    e = eps[k] if side >= 0.0 else -eps[k]
    origins[row, 0] = px + e * rec[k, REC_NG]
    origins[row, 1] = py + e * rec[k, REC_NG + 1]
    origins[row, 2] = pz + e * rec[k, REC_NG + 2]
    directions[row, 0], directions[row, 1], directions[row, 2] = dx, dy, dz
    tmax[row] = max(dist - np.float32(2.0) * eps[k], F0)


@kernel
def set_visibility(vis, target, share, passed):
    """vis.flat[t] = Σ share[r]·passed[r] over the rays r with target[r] = t (serial: an
    area light's rays share a target); other entries are left."""
    flat = vis.reshape(-1)
    for r in range(target.shape[0]):
        flat[target[r]] = F0
    for r in range(target.shape[0]):
        flat[target[r]] += share[r] * passed[r]


_WINDOW_DEPTH_CHUNK = 1024  # items a thread takes at a time


def window_depth(rec, face, clip_from_view, depth) -> None:
    """depth[k]: the window depth of hit k, (z_clip / w_clip + 1) / 2; left where none."""
    run_parallel(_window_depth_chunks, -(-face.shape[0] // _WINDOW_DEPTH_CHUNK), rec, face,
                 clip_from_view, depth)


@kernel(counted=False)
def _window_depth_chunks(rec, face, clip_from_view, depth, work):
    """The chunks of `window_depth` that this thread claims from `work`."""
    m = clip_from_view
    n_items = face.shape[0]
    while True:
        lo = claim(work) * _WINDOW_DEPTH_CHUNK
        if lo >= n_items:
            break
        for k in range(lo, min(n_items, lo + _WINDOW_DEPTH_CHUNK)):
            if face[k] < 0:
                continue
            x, y, z = rec[k, REC_P], rec[k, REC_P + 1], rec[k, REC_P + 2]
            zc = m[2, 0] * x + m[2, 1] * y + m[2, 2] * z + m[2, 3]
            wc = m[3, 0] * x + m[3, 1] * y + m[3, 2] * z + m[3, 3]
            depth[k] = np.float32((zc / wc + 1.0) * 0.5)


@kernel
def compact_children(child_ok, child_org, child_dir, child_weight, child_medium, child_cone,
                     sample):
    """The children to trace (child_ok set) packed: origins, directions, weights, media,
    cones and the sample each adds to (its parent's: row 2k and 2k + 1 are hit k's)."""
    n = 0
    for r in range(child_ok.shape[0]):
        n += child_ok[r] != 0
    org = np.empty((n, 3), np.float32)
    dirs = np.empty((n, 3), np.float32)
    weight = np.empty((n, 3), np.float32)
    media = np.empty(n, np.int32)
    cones = np.empty((n, 2), np.float32)
    out = np.empty(n, np.int64)
    j = 0
    for r in range(child_ok.shape[0]):
        if child_ok[r] == 0:
            continue
        for c in range(3):
            org[j, c] = child_org[r, c]
            dirs[j, c] = child_dir[r, c]
            weight[j, c] = child_weight[r, c]
        media[j] = child_medium[r]
        cones[j, 0] = child_cone[r, 0]
        cones[j, 1] = child_cone[r, 1]
        out[j] = sample[r // 2]
        j += 1
    return org, dirs, weight, media, cones, out


@kernel(inline=True)
def fresnel(cos_i, eta, mode):
    """The dielectric reflectance F for a ray meeting the surface at cos θ1 = cos_i, eta =
    n1 / n2: exact (the mean of the s and p polarisations' Fresnel equations) or Schlick's
    F0 + (1 - F0)(1 - cos θ)^5, F0 = ((n1 - n2) / (n1 + n2))², θ the angle in the denser
    medium; 1 under total internal reflection."""
    sin2_t = eta * eta * (1.0 - cos_i * cos_i)
    if sin2_t >= 1.0:
        return 1.0
    cos_t = math.sqrt(1.0 - sin2_t)
    if mode == FRESNEL_SCHLICK:
        f0 = ((eta - 1.0) / (eta + 1.0)) ** 2
        c = cos_i if eta <= 1.0 else cos_t
        return f0 + (1.0 - f0) * (1.0 - c) ** 5
    rs = (eta * cos_i - cos_t) / (eta * cos_i + cos_t)
    rp = (cos_i - eta * cos_t) / (cos_i + eta * cos_t)
    return 0.5 * (rs * rs + rp * rp)


_SHADE_HITS_CHUNK = 256  # items a thread takes at a time


def shade_hits(rec, face, t, bary_u, bary_v, directions, weight, medium, cone, visibility,
               mats, opt, lights, model, track, face_obj, maps, tc, primary, fresnel_mode,
               cutoff, eps, clamp, background, color, child_org, child_dir, child_weight,
               child_medium, child_cone, child_ok) -> None:
    """The light each hit sends back along its ray, and the rays it spawns.

    color : (K, 3) float32, weight·I_local (the `shade_point` of the hit: primary and
        secondary colour summed; clamped to [0, 1] first when `clamp`); where the ray hit
        nothing, weight·background ((3,) float32: zeros where an environment is looked up)
    child rows 2k (reflected) and 2k + 1 (transmitted): origin, unit direction, weight and
        child_ok = 1 where the child's weight reaches `cutoff` in some channel
    primary : the rays are the camera's: the viewer vector is the rasterizer's
        (`eye_direction`: GL's infinite viewer unless the light model asks for a local
        one); otherwise it is -D
    t : (K,) the hits' distances; medium : (K,) int32 the material row whose medium the ray
        crossed (AIR for none): its weight is times exp(-sigma_a·t) at the hit (an escaped
        ray is not absorbed: an open mesh has no far side to measure to); child_medium: the
        reflected child's is its parent's, the transmitted child's the hit's material row
        where it enters, AIR where it leaves (media are not nested)
    visibility : (K, L) float32 S_i; track : (O,) colour-material bits per object
    maps, tc : the frame's `SurfaceMaps` (None for none) and the hits' texture coordinates
        (`trace_maps.hit_texcoords`): the material maps act as in the rasterizer's Phong
        shading; bary_u, bary_v : the hits' barycentrics of vertices 1 and 2
    cone, child_cone : (K, 2) and (2K, 2) float32 ray cones (W_0, γ): a child's starts at
        its parent's width at the hit, with its parent's spread
    """
    run_parallel(_shade_hits_chunks, -(-face.shape[0] // _SHADE_HITS_CHUNK), rec, face, t, bary_u,
                 bary_v, directions, weight, medium, cone, visibility, mats, opt, lights, model,
                 track, face_obj, maps, tc, primary, fresnel_mode, cutoff, eps, clamp, background,
                 color, child_org, child_dir, child_weight, child_medium, child_cone, child_ok)


@kernel(counted=False)
def _shade_hits_chunks(rec, face, t, bary_u, bary_v, directions, weight, medium, cone, visibility,
                       mats, opt, lights, model, track, face_obj, maps, tc, primary, fresnel_mode,
                       cutoff, eps, clamp, background, color, child_org, child_dir, child_weight,
                       child_medium, child_cone, child_ok, work):
    """The chunks of `shade_hits` that this thread claims from `work`."""
    n_items = face.shape[0]
    while True:
        lo = claim(work) * _SHADE_HITS_CHUNK
        if lo >= n_items:
            break
        for k in range(lo, min(n_items, lo + _SHADE_HITS_CHUNK)):
            child_ok[2 * k] = 0
            child_ok[2 * k + 1] = 0
            f = face[k]
            if f < 0:
                for j in range(3):
                    color[k, j] = weight[k, j] * background[j]
                continue
            inside = medium[k]
            w0, w1, w2 = weight[k, 0], weight[k, 1], weight[k, 2]
            if inside != AIR:
                w0 *= np.float32(math.exp(-opt[inside, OPT_ABSORPTION] * t[k]))
                w1 *= np.float32(math.exp(-opt[inside, OPT_ABSORPTION + 1] * t[k]))
                w2 *= np.float32(math.exp(-opt[inside, OPT_ABSORPTION + 2] * t[k]))
            w = (w0, w1, w2)
            p = (rec[k, REC_P], rec[k, REC_P + 1], rec[k, REC_P + 2])
            n = (rec[k, REC_N], rec[k, REC_N + 1], rec[k, REC_N + 2])
            dx, dy, dz = directions[k, 0], directions[k, 1], directions[k, 2]
            v = eye_direction(p, model) if primary else (-dx, -dy, -dz)
            m = np.int64(rec[k, REC_MAT])
            surface = material_surface(mats, m)
            bits = track[face_obj[f]]
            if bits != 0:
                surface = tracked_surface(surface, (rec[k, REC_COLOR], rec[k, REC_COLOR + 1],
                                                    rec[k, REC_COLOR + 2]), bits)
            surface, n = hit_surface(maps, tc, k, f, bary_u[k], bary_v[k], m, surface, n)
            c = shade_point(p, n, v, surface, lights, model, visibility, k)
            c = hit_textured(maps, tc, k, m, (c[0], c[1], c[2], F1, c[3], c[4], c[5]))
            lit3 = (np.float32(c[0] + c[4]), np.float32(c[1] + c[5]), np.float32(c[2] + c[6]))
            for j in range(3):
                lit = lit3[j]
                if clamp:
                    lit = min(max(lit, F0), F1)
                color[k, j] = w[j] * lit
            # the global terms
            # R and T about the interpolated normal on the ray's side (the geometric one where
            # the interpolation turns it away from the ray); origins moved off along the
            # geometric normal, to the side the child leaves to
            ngx, ngy, ngz = rec[k, REC_NG], rec[k, REC_NG + 1], rec[k, REC_NG + 2]
            nsx, nsy, nsz = rec[k, REC_NS], rec[k, REC_NS + 1], rec[k, REC_NS + 2]
            # the lighting normal (a normal or bump map's), facing the ray as REC_NS does
            flip = F1 if (n[0] * nsx + n[1] * nsy + n[2] * nsz) >= 0.0 else -F1
            nsx, nsy, nsz = flip * n[0], flip * n[1], flip * n[2]
            cos_i = -(dx * nsx + dy * nsy + dz * nsz)
            if not cos_i > 0.0:
                nsx, nsy, nsz = ngx, ngy, ngz
                cos_i = -(dx * nsx + dy * nsy + dz * nsz)
            cos_i = min(max(cos_i, 0.0), 1.0)
            ior = opt[m, OPT_IOR]
            eta = 1.0 / ior if rec[k, REC_ENTER] != 0.0 else ior  # n1 / n2
            sin2_t = eta * eta * (1.0 - cos_i * cos_i)
            tir = sin2_t >= 1.0
            kt_any = (opt[m, OPT_TRANSMISSIVE] > 0.0 or opt[m, OPT_TRANSMISSIVE + 1] > 0.0
                      or opt[m, OPT_TRANSMISSIVE + 2] > 0.0)
            mode = fresnel_mode
            if mode == FRESNEL_NONE and opt[m, OPT_FRESNEL] != 0.0:
                mode = FRESNEL_EXACT  # the material asks for it
            weighted = mode != FRESNEL_NONE and (kt_any or opt[m, OPT_FRESNEL] != 0.0)
            fr = 1.0
            if weighted:
                fr = fresnel(cos_i, eta, mode)
            ok_r = False
            ok_t = False
            for j in range(3):
                kr = opt[m, OPT_REFLECTIVE + j]
                kt = opt[m, OPT_TRANSMISSIVE + j]
                if weighted:
                    kr = fr * (kr if kr > 0.0 else kt)  # a glass's reflection: F·C_r, C_t if none
                    kt = (1.0 - fr) * kt
                if tir:  # all of the transmitted light is reflected
                    kr += kt
                    kt = 0.0
                wr = w[j] * kr
                wt = w[j] * kt
                child_weight[2 * k, j] = wr
                child_weight[2 * k + 1, j] = wt
                ok_r = ok_r or wr >= cutoff
                ok_t = ok_t or wt >= cutoff
            e = eps[k]
            child_medium[2 * k] = inside
            child_medium[2 * k + 1] = m if rec[k, REC_ENTER] != 0.0 else AIR
            width = cone[k, 0] + cone[k, 1] * t[k]
            for row in (2 * k, 2 * k + 1):
                child_cone[row, 0] = width
                child_cone[row, 1] = cone[k, 1]
            if ok_r:  # R = D + 2 cos θ1 N (N facing the ray)
                s = 2.0 * cos_i
                _child(child_org, child_dir, 2 * k, p, dx + s * nsx, dy + s * nsy, dz + s * nsz,
                       ngx, ngy, ngz, e)
                child_ok[2 * k] = 1
            if ok_t:  # T = eta·D + (eta cos θ1 - cos θ2) N
                cos_t = math.sqrt(1.0 - sin2_t)
                s = eta * cos_i - cos_t
                _child(child_org, child_dir, 2 * k + 1, p, eta * dx + s * nsx, eta * dy + s * nsy,
                       eta * dz + s * nsz, ngx, ngy, ngz, e)
                child_ok[2 * k + 1] = 1


@kernel(inline=True)
def _child(child_org, child_dir, row, p, x, y, z, ngx, ngy, ngz, e):
    """Child ray `row` along (x, y, z) (normalised here) from p, moved e along the
    geometric normal to the side it leaves to."""
    length = math.sqrt(x * x + y * y + z * z)
    x, y, z = x / length, y / length, z / length
    if x * ngx + y * ngy + z * ngz < 0.0:
        e = -e
    child_dir[row, 0] = x
    child_dir[row, 1] = y
    child_dir[row, 2] = z
    child_org[row, 0] = p[0] + e * ngx
    child_org[row, 1] = p[1] + e * ngy
    child_org[row, 2] = p[2] + e * ngz


@kernel
def accumulate(acc, sample, color):
    """acc[sample[k]] += color[k] (serial: two rays of one sample may meet in a bounce)."""
    for k in range(sample.shape[0]):
        s = sample[k]
        acc[s, 0] += color[k, 0]
        acc[s, 1] += color[k, 1]
        acc[s, 2] += color[k, 2]
