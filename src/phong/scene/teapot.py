"""The Utah teapot as a procedural mesh: Newell's 32 bicubic Bezier patches (data in
`phong.scene._teapot_data`, from Steve Baker's ``teaset.tgz`` as transcribed in Mark Kilgard's
``opengl4_examples``), evaluated exactly with their analytic partial derivatives. `teapot` is
registered in `phong.scene.shapes.SHAPES` and importable from there.
"""

from __future__ import annotations

import numpy as np

from phong.scene._meshbuild import _count, _finish, _grid_faces, _positive
from phong.scene._teapot_data import PATCHES, VERTICES
from phong.scene.mesh import Mesh

__all__ = ["teapot"]


def _bernstein(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cubic Bernstein basis and its derivative at ``t``, each (len(t), 4)."""
    s = 1.0 - t
    b = np.stack([s**3, 3.0 * t * s**2, 3.0 * t**2 * s, t**3], axis=-1)
    db = np.stack([-3.0 * s**2, 3.0 * s**2 - 6.0 * t * s, 6.0 * t * s - 3.0 * t**2,
                   3.0 * t**2], axis=-1)
    return b, db


def teapot(subdivision: int = 8, size: float = 1.0) -> Mesh:
    """Utah teapot from Newell's 32 bicubic Bezier patches, y up, spout towards +x.

    Each patch is evaluated on a ``(subdivision + 1)^2`` grid; normals are the normalised
    cross product of the exact Bezier partial derivatives. Where that vanishes (the collapsed
    patch rows at the lid knob and the bottom centre) the first-order limit
    ``S_u x S_uv + S_uv x S_v`` is used, which is the normal approached from inside the patch.
    Zero-area triangles (the collapsed rows) are dropped; patches are not welded, so
    vertices along patch borders are repeated (with per-patch uvs).

    Parameters
    ----------
    subdivision : int >= 1, quads along each patch edge.
    size : float > 0, half the largest bounding-box extent (the box is centred on the origin
        and its largest side is ``2 * size``).

    Returns
    -------
    Mesh
        ``32 * (subdivision + 1)^2 - 8`` vertices, ``64 * subdivision^2 - 8 * subdivision``
        triangles (at subdivision 1 the two spout-tip patches collapse too and lose more);
        uvs are each patch's own (v, 1 - u) parameters.
    """
    n = _count("subdivision", subdivision, 1)
    size = _positive("size", size)
    cp = np.asarray(VERTICES, dtype=np.float64)[np.asarray(PATCHES)].reshape(-1, 4, 4, 3)
    # raw data is z up: (x, y, z) -> (x, z, -y), a proper rotation (keeps the winding).
    rot = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    cp = cp @ rot
    n_patch = cp.shape[0]

    t = np.arange(n + 1) / n
    b, db = _bernstein(t)
    pos = np.einsum("ai,bj,pijk->pabk", b, b, cp)
    su = np.einsum("ai,bj,pijk->pabk", db, b, cp)
    sv = np.einsum("ai,bj,pijk->pabk", b, db, cp)
    nrm = np.cross(su, sv)
    length = np.linalg.norm(nrm, axis=-1)
    scale2 = float(np.ptp(cp.reshape(-1, 3), axis=0).max()) ** 2
    bad = length <= 1e-10 * scale2
    if bad.any():
        suv = np.einsum("ai,bj,pijk->pabk", db, db, cp)
        nrm[bad] = np.cross(su[bad], suv[bad]) + np.cross(suv[bad], sv[bad])
        length = np.linalg.norm(nrm, axis=-1)
        still = length <= 1e-10 * scale2
        if still.any():  # not reached with the Newell data
            centre_y = 0.5 * (pos[..., 1].max() + pos[..., 1].min())
            fallback = np.where(pos[still][:, 1] >= centre_y, 1.0, -1.0)
            nrm[still] = 0.0
            nrm[still, 1] = fallback
            length = np.linalg.norm(nrm, axis=-1)
    # With the data's row/column order S_u x S_v points into the teapot: flip both.
    nrm = -nrm / length[..., None]

    uvs = np.empty((n + 1, n + 1, 2))
    uvs[..., 0] = t[None, :]
    uvs[..., 1] = (1.0 - t)[:, None]
    uvs = np.broadcast_to(uvs, (n_patch, n + 1, n + 1, 2))

    per = (n + 1) ** 2
    grid = _grid_faces(n, n, flip=True)
    faces = (grid[None, :, :] + per * np.arange(n_patch, dtype=np.int64)[:, None, None])
    faces = faces.reshape(-1, 3)

    pos = pos.reshape(-1, 3)
    lo, hi = pos.min(axis=0), pos.max(axis=0)
    pos = (pos - 0.5 * (lo + hi)) * (2.0 * size / float((hi - lo).max()))
    pos32 = pos.astype(np.float32)
    # drop zero-area triangles, judged on the float32 positions actually returned
    p = pos32.astype(np.float64)
    area2 = np.linalg.norm(
        np.cross(p[faces[:, 1]] - p[faces[:, 0]], p[faces[:, 2]] - p[faces[:, 0]]), axis=-1
    )
    faces = faces[area2 > 1e-12 * size * size]
    # drop the vertices only the dropped triangles used (one per collapsed patch row)
    used = np.zeros(len(pos32), dtype=bool)
    used[faces] = True
    remap = np.cumsum(used) - 1
    return _finish(pos32[used], remap[faces], nrm.reshape(-1, 3)[used],
                   uvs.reshape(-1, 2)[used])
