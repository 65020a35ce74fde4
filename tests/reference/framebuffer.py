"""NumPy twin of GL's fragment operations into a framebuffer (`FramebufferTarget`).

Triangles in draw order (reference set-up and coverage, `reference.raster`); per covered
sample: window depth quantised to 24 bits (round to nearest), GL's depth function against
the stored depth, the depth written where it passes and the mask allows, the colour of the
face's side (two-sided: back faces the back colour), flat (the provoking vertex's) or
smooth (perspective-correct), primary and secondary clamped and summed, rounded to 8 bits.
Buffers are bottom row first, as GL's window coordinates.
"""

from __future__ import annotations

import numpy as np

from reference import raster as raster_ref

QUANT = float(2**24 - 1)
PASSES = [np.less, np.equal, np.less_equal, np.greater, np.not_equal, np.greater_equal]


def depth_test(func, z, stored):
    """GL_NEVER .. GL_ALWAYS as 0..7."""
    if func == 0:
        return np.zeros(z.shape, bool)
    if func == 7:
        return np.ones(z.shape, bool)
    return PASSES[func - 1](z, stored)


def draw(color, depth, clip, faces, colors, provoking=None, depth_func=1, depth_write=True,
         two_side=False, cull="none", front_ccw=True):
    """Draw into color (H, W, 4) uint8 and depth (H, W) float32 in place.

    colors : (V, 2, 8) per vertex and side: primary RGBA, secondary RGB, 0
    provoking : (F,) the vertex whose colour a flat face takes, or None (smooth)
    """
    height, width = depth.shape
    for tri in raster_ref.setup(clip, faces, width, height, cull, front_ccw):
        jj, ii, _e0, e1, e2 = raster_ref.coverage(tri, width, height)
        if jj.size == 0:
            continue
        w1, w2, zz = raster_ref.weights_and_depth(tri, e1, e2)
        zz = (np.floor(zz.astype(np.float64) * QUANT + 0.5) / QUANT).astype(np.float32)
        ok = depth_test(depth_func, zz, depth[jj, ii])
        jj, ii, w1, w2, zz = jj[ok], ii[ok], w1[ok], w2[ok], zz[ok]
        if depth_write:
            depth[jj, ii] = zz
        side = 1 if (two_side and tri.back) else 0
        face = np.asarray(faces)[tri.face]
        if provoking is not None:
            c = np.broadcast_to(colors[provoking[tri.face], side, :7], (len(jj), 7))
        else:
            q = np.stack([(1.0 - w1 - w2) * tri.invw[0], w1 * tri.invw[1], w2 * tri.invw[2]], 1)
            q /= q.sum(axis=1, keepdims=True)
            c = (q @ tri.B) @ colors[face, side, :7].astype(np.float64)
        rgb = np.minimum(np.clip(c[:, :3], 0, 1) + np.clip(c[:, 4:7], 0, 1), 1.0)
        rgba = np.concatenate([rgb, np.clip(c[:, 3:4], 0, 1)], axis=1)
        color[jj, ii] = np.rint(rgba.astype(np.float32) * np.float32(255.0)).astype(np.uint8)
