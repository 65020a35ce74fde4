"""NumPy twin of the vertex stage (`phong._kernels.vertex`), in float64.

OpenGL 2.1 spec, section 2.11: eye = M·v with v = (x, y, z, w) (z = 0, w = 1 where not
given), clip = P·eye, lighting's eye-space point eye.xyz (Mesa does not divide by eye.w);
normals n' = (M^-T n)·f, normalised under GL_NORMALIZE.
"""

from __future__ import annotations

import numpy as np


def transform(positions, normals, view_from_object, clip_from_view, normal_scale=1.0,
              normalize=False):
    """(view_pos (N, 3), view_nrm (N, 3), clip (N, 4)) float64."""
    p = np.asarray(positions, np.float64)
    v = np.zeros((len(p), 4))
    v[:, 3] = 1.0
    v[:, :p.shape[1]] = p
    eye = v @ np.asarray(view_from_object, np.float64).T
    clip = eye @ np.asarray(clip_from_view, np.float64).T
    view_pos = eye[:, :3]  # undivided, as Mesa's fixed-function lighting reads it
    q = np.linalg.inv(np.asarray(view_from_object, np.float64)[:3, :3]).T
    n = np.broadcast_to(np.asarray(normals, np.float64), (len(p), 3))
    view_nrm = (n @ q.T) * normal_scale
    if normalize:
        length = np.linalg.norm(view_nrm, axis=1, keepdims=True)
        view_nrm = np.where(length > 0, view_nrm / np.where(length > 0, length, 1.0), view_nrm)
    return view_pos, view_nrm, clip
