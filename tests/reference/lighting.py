"""NumPy twin of the illumination equation (`phong._kernels.lighting`), in float64.

Written from the OpenGL 2.1 specification, section 2.14.1, with the lecture's shadow factor
S_i on each light's diffuse and specular terms, vectorised over points. It reads the packed
rows of `phong.lighting.layout` (the contract the kernels read), column by column.
"""

from __future__ import annotations

import numpy as np

from phong.lighting import layout as L

TRACK = {"ambient": 1, "diffuse": 2, "specular": 4, "emission": 8}


def _unit(v):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.where(n > 0, v / np.where(n > 0, n, 1.0), v)


def shade(points, normals, viewers, surface, lights, model, visibility):
    """(N, 3) primary and (N, 3) secondary colour.

    points, normals, viewers : (N, 3) view space; normals and viewers unit length
    surface : dict of (N, 3) ambient, diffuse, specular, emission and (N,) shininess
    lights : (L, LIGHT_SIZE); model : (MODEL_SIZE,); visibility : (N, L) S_i
    """
    p = np.asarray(points, np.float64)
    n = np.asarray(normals, np.float64)
    v = np.asarray(viewers, np.float64)
    a, d, s = surface["ambient"], surface["diffuse"], surface["specular"]
    primary = (model[L.MODEL_EMISSION] * surface["emission"]
               + a * model[L.MODEL_AMBIENT:L.MODEL_AMBIENT + 3])
    secondary = np.zeros_like(primary)
    for i, row in enumerate(np.asarray(lights, np.float64)):
        pos = row[L.LIGHT_POSITION:L.LIGHT_POSITION + 3]
        if row[L.LIGHT_POSITIONAL]:
            to_light = pos - p
            dist = np.linalg.norm(to_light, axis=1)
            k0, k1, k2 = row[L.LIGHT_ATTENUATION:L.LIGHT_ATTENUATION + 3]
            att = 1.0 / (k0 + k1 * dist + k2 * dist**2)
            vp = _unit(to_light)
        else:
            att = np.ones(len(p))
            vp = np.broadcast_to(pos, p.shape)
        if row[L.LIGHT_IS_SPOT]:
            cos_a = -(vp @ row[L.LIGHT_SPOT_DIRECTION:L.LIGHT_SPOT_DIRECTION + 3])
            inside = cos_a >= row[L.LIGHT_SPOT_COS_CUTOFF]
            spot = np.where(inside, np.maximum(cos_a, 0.0) ** row[L.LIGHT_SPOT_EXPONENT], 0.0)
        else:
            spot = np.ones(len(p))
        ndl = np.einsum("ij,ij->i", n, vp)
        lit = ndl > 0
        if model[L.MODEL_SPECULAR_FORM]:
            r = 2.0 * ndl[:, None] * n - vp
            base = np.einsum("ij,ij->i", r, v)
        else:
            base = np.einsum("ij,ij->i", n, _unit(vp + v))
        shin = surface["shininess"]
        spec = np.where(shin != 0, np.maximum(base, 0.0) ** shin, 1.0) * lit  # GL: 0^0 = 1
        sv = visibility[:, i]
        factor = (att * spot)[:, None]
        primary = primary + factor * (a * row[L.LIGHT_AMBIENT:L.LIGHT_AMBIENT + 3]
                                      + (sv * np.maximum(ndl, 0.0))[:, None] * d
                                      * row[L.LIGHT_DIFFUSE:L.LIGHT_DIFFUSE + 3])
        specular = factor * (sv * spec)[:, None] * s * row[L.LIGHT_SPECULAR:L.LIGHT_SPECULAR + 3]
        if model[L.MODEL_SEPARATE_SPECULAR]:
            secondary = secondary + specular
        else:
            primary = primary + specular
    return primary, secondary


def eye_directions(points, model):
    """VP_e per point: (0, 0, 1), or normalize(-p) for a local viewer."""
    if model[L.MODEL_LOCAL_VIEWER]:
        return _unit(-np.asarray(points, np.float64))
    return np.tile([0.0, 0.0, 1.0], (len(points), 1))


def material_surface(mats, rows, colors=None, tracking=0):
    """The surface dict of material rows `rows` ((N,) ints), with GL's colour material:
    the colours named by the TRACK bits in `tracking` (one int, or (N,) per point) replaced
    by colors (N, 3)."""
    m = np.asarray(mats, np.float64)[rows]
    out = {"ambient": m[:, L.MAT_AMBIENT:L.MAT_AMBIENT + 3],
           "diffuse": m[:, L.MAT_DIFFUSE:L.MAT_DIFFUSE + 3],
           "specular": m[:, L.MAT_SPECULAR:L.MAT_SPECULAR + 3],
           "emission": m[:, L.MAT_EMISSION:L.MAT_EMISSION + 3],
           "shininess": m[:, L.MAT_SHININESS], "alpha": m[:, L.MAT_ALPHA]}
    bits = np.broadcast_to(np.asarray(tracking), (len(m),))
    for name, bit in TRACK.items():
        if (bits & bit).any():
            out[name] = np.where((bits & bit)[:, None] != 0,
                                 np.asarray(colors, np.float64)[:, :3], out[name])
    return out
