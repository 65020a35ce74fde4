"""GL primitives to triangles, with the provoking vertex GL_FLAT takes its colour from.

OpenGL 2.1 spec, section 2.6.1 and table 2.12: the provoking vertex is the last vertex of
a triangle (strip, fan) or quad (strip), and the first vertex of a polygon.
"""

from __future__ import annotations

import functools

import numpy as np

from phong.gl import constants as C

TRIANGLE_MODES = (C.GL_TRIANGLES, C.GL_TRIANGLE_STRIP, C.GL_TRIANGLE_FAN, C.GL_QUADS,
                  C.GL_QUAD_STRIP, C.GL_POLYGON)
OTHER_MODES = (C.GL_POINTS, C.GL_LINES, C.GL_LINE_LOOP, C.GL_LINE_STRIP)


# primitives of fewer vertices keep their triangulation (`triangulate`)
CACHED_BELOW = 4096


def triangulate(mode: int, n: int, split_13: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """(faces (F, 3) int32, provoking (F,) int32) for n vertices drawn as `mode`, new arrays
    (the caller's to keep or change).

    A program draws the same sizes again and again (a height field's rows, a sphere's
    strips): small primitives' triangles are made once (`_triangles`) and copied.
    """
    if n < CACHED_BELOW:
        faces, provoking = _triangles(int(mode), int(n), bool(split_13))
        return faces.copy(), provoking.copy()
    return _triangulate(mode, n, split_13)


@functools.lru_cache(maxsize=256)
def _triangles(mode: int, n: int, split_13: bool) -> tuple[np.ndarray, np.ndarray]:
    return _triangulate(mode, n, split_13)


def _triangulate(mode: int, n: int, split_13: bool) -> tuple[np.ndarray, np.ndarray]:
    """`triangulate`'s arrays, made.

    Incomplete trailing primitives are dropped, as GL does. Strip triangles keep one
    winding (odd ones swap their first two vertices). Points and lines draw no triangles.
    Quads split as llvmpipe splits them, which depends on the path (it matters for smooth
    colours across a quad): v0-v2 for a single quad drawn by glBegin/glDrawArrays with
    GL_SMOOTH, v1-v3 for more quads at once, and always for GL_FLAT, glDrawElements and
    display lists (split_13; lp_setup_vbuf.c, measured against llvmpipe). A quad strip's
    quads split along s0-s3, a polygon is a fan around v0.
    """
    i = np.arange(n, dtype=np.int32)
    if mode == C.GL_TRIANGLES:
        m = n // 3 * 3
        faces = i[:m].reshape(-1, 3)
        return faces, faces[:, 2].copy()
    if mode == C.GL_TRIANGLE_STRIP:
        k = np.arange(max(n - 2, 0), dtype=np.int32)
        odd = (k & 1).astype(bool)
        faces = np.stack([np.where(odd, k + 1, k), np.where(odd, k, k + 1), k + 2], axis=1)
        return faces.reshape(-1, 3), (k + 2).astype(np.int32)
    if mode in (C.GL_TRIANGLE_FAN, C.GL_POLYGON):
        k = np.arange(1, max(n - 1, 1), dtype=np.int32)
        faces = np.stack([np.zeros_like(k), k, k + 1], axis=1).reshape(-1, 3)
        pv = k + 1 if mode == C.GL_TRIANGLE_FAN else np.zeros_like(k)
        return faces, pv.astype(np.int32)
    if mode == C.GL_QUADS:
        a = np.arange(n // 4, dtype=np.int32) * 4
        b, c, d = a + 1, a + 2, a + 3
        if split_13 or n // 4 > 1:
            return _pairs((a, b, d), (b, c, d), d)
        return _pairs((a, b, c), (a, c, d), d)
    if mode == C.GL_QUAD_STRIP:
        s0 = np.arange(max(n // 2 - 1, 0), dtype=np.int32) * 2
        s1, s2, s3 = s0 + 1, s0 + 2, s0 + 3
        return _pairs((s2, s0, s3), (s0, s1, s3), s3)
    return np.zeros((0, 3), dtype=np.int32), np.zeros(0, dtype=np.int32)


def _pairs(first, second, pv):
    """Two triangles per quad, interleaved, both with the quad's provoking vertex."""
    faces = np.stack([np.stack(first, axis=1), np.stack(second, axis=1)], axis=1)
    return (faces.reshape(-1, 3).astype(np.int32),
            np.stack([pv, pv], axis=1).reshape(-1).astype(np.int32))


def edge_flags(mode: int, n: int, split_13: bool = False) -> np.ndarray:
    """(F, 3) bool: which edges (v0-v1, v1-v2, v2-v0) of each triangle `triangulate` makes
    are edges of the primitive's polygons (GL 2.1 §2.6.2: the boundary edges that
    glPolygonMode's GL_LINE draws, the vertices GL_POINT draws), not the diagonals that split
    a quadrilateral or a polygon. glEdgeFlag is not kept: every boundary edge is flagged."""
    faces, _ = triangulate(mode, n, split_13)
    flags = np.ones(faces.shape, dtype=bool)
    if mode == C.GL_QUADS:
        pattern = ([[1, 0, 1], [1, 1, 0]] if split_13 or n // 4 > 1 else
                   [[1, 1, 0], [0, 1, 1]])
        flags = np.tile(np.array(pattern, dtype=bool), (faces.shape[0] // 2, 1))
    elif mode == C.GL_QUAD_STRIP:
        flags = np.tile(np.array([[1, 0, 1], [1, 1, 0]], dtype=bool), (faces.shape[0] // 2, 1))
    elif mode == C.GL_POLYGON:
        k = np.arange(1, faces.shape[0] + 1)
        flags[:, 0] = k == 1
        flags[:, 2] = k + 1 == n - 1
    return flags
