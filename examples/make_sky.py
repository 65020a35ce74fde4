"""Write examples/meshes/sky.png, the latitude-longitude environment of examples/mirror.toml:
a procedural sky (blue gradient, a sun, a horizon band) over a checkered ground, 1024x512
(each texel the mean of 3x3 samples),
Mitsuba 3's convention (+Y up, the image's edges along -Z). Run: python examples/make_sky.py
"""

from pathlib import Path

import numpy as np
from PIL import Image

W, H, K = 1024, 512, 3
u = (np.arange(W * K) + 0.5) / (W * K)
v = 1.0 - (np.arange(H * K) + 0.5) / (H * K)
phi, theta = np.meshgrid(u * 2 * np.pi, (1 - v) * np.pi)
d = np.stack([np.sin(theta) * np.sin(phi), np.cos(theta), -np.sin(theta) * np.cos(phi)], -1)
up = d[..., 1:2]
sky = np.array([0.25, 0.45, 0.85]) * (1 - up) + np.array([0.05, 0.15, 0.5]) * up
sun = np.array([0.5, 0.6, 0.62])
sky = sky + np.clip((d @ (sun / np.linalg.norm(sun)) - 0.985) * 60, 0, 1)[..., None]
horizon = np.exp(-(up / 0.06) ** 2) * np.array([0.9, 0.7, 0.5]) * 0.6
t = -1.0 / np.minimum(up[..., 0], -1e-3)  # the ground plane y = -1, seen from the origin
gx, gz = d[..., 0] * t, d[..., 2] * t
checks = ((np.floor(gx) + np.floor(gz)) % 2)[..., None]
ground = (0.25 + 0.35 * checks) * np.array([1.0, 0.95, 0.85]) / (1 + 0.02 * t[..., None])
rgb = np.where(up > 0, sky, ground) + horizon
rgb = rgb.reshape(H, K, W, K, 3).mean(axis=(1, 3))
out = Path(__file__).parent / "meshes" / "sky.png"
Image.fromarray((np.clip(rgb, 0, 1) * 255 + 0.5).astype(np.uint8)).save(out, optimize=True)
print(out)
