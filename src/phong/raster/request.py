"""Checks a render request before any work: its arguments, and the memory it will need."""

from __future__ import annotations

import os

import numpy as np

from phong._jit import threads
from phong._kernels.bin import TILE
from phong.errors import InputError, ResourceError
from phong.lighting.layout import SPECULAR_FORMS
from phong.raster.state import MAX_SAMPLE_EXTENT
from phong.shading.models import SHADING_MODELS

SAMPLES = {1: 1, 4: 2, 16: 4}  # samples per pixel -> samples per axis (ordered grid)


def estimate_bytes(n_faces: int, n_vertices: int, width: int, height: int) -> int:
    """Peak working memory of a render, roughly: output, geometry, set-up triangles, bins."""
    return (width * height * 16 + n_vertices * (12 + 12 + 32 + 4 + 64) + n_faces * (12 + 4)
            + int(n_faces * 1.3) * (129 + 8 * 2) + threads() * TILE * TILE * 16)


# below this, a hot path (a GLUT shape, a glReadPixels) goes on without reading free memory,
# which costs 10 us
SMALL_BYTES = 64 << 20


def require_memory(need: int, what: str, floor: int = 0) -> None:
    """ResourceError unless `need` bytes are free ("WHAT needs about X GiB; Y GiB free"),
    refused before anything is allocated; a need up to `floor` is not checked."""
    if need <= floor:
        return
    have = available_bytes()
    if need > have:
        raise ResourceError(f"{what} needs about {need / 2**30:.1f} GiB; "
                            f"{have / 2**30:.1f} GiB free")


def available_bytes() -> int:
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def check_request(width: int, height: int, samples: int, shading: str, specular: str) -> int:
    """Validate the render arguments; returns samples per axis."""
    for key, v in (("width", width), ("height", height)):
        if not isinstance(v, (int, np.integer)) or isinstance(v, bool) or v < 1:
            raise InputError(f"{key} = {v!r}; expected a whole number of pixels >= 1",
                             where=f"key render.{key}")
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or \
            samples not in SAMPLES:
        raise InputError(f"samples = {samples!r}; expected one of 1, 4, 16",
                         where="key render.samples")
    if not isinstance(shading, str) or shading not in SHADING_MODELS:
        raise InputError(f"shading {shading!r}; expected one of {', '.join(SHADING_MODELS)}",
                         where="key render.shading")
    if not isinstance(specular, str) or specular not in SPECULAR_FORMS:
        raise InputError(f"specular {specular!r}; expected one of {', '.join(SPECULAR_FORMS)}",
                         where="key render.specular")
    s = SAMPLES[int(samples)]
    if max(width, height) * s > MAX_SAMPLE_EXTENT:
        raise ResourceError(f"{width}x{height} with {samples} samples is {width * s}x{height * s}"
                            f" samples; at most {MAX_SAMPLE_EXTENT} along an axis")
    return s


def check_options(background, cull, clamp, progress) -> np.ndarray:
    """The background as (3,) float32; InputError for an argument of the wrong kind."""
    bg = np.asarray(background)
    if bg.dtype.kind not in "iuf" or bg.shape not in ((3,), ()) or not np.isfinite(bg).all():
        raise InputError(f"background = {background!r}; expected 3 finite numbers (linear RGB)",
                         where="argument background")
    for key, value in (("cull", cull), ("clamp", clamp)):
        if not isinstance(value, (bool, np.bool_)):
            raise InputError(f"{key} = {value!r}; expected True or False",
                             where=f"argument {key}")
    if progress is not None and not callable(progress):
        raise InputError(f"progress = {progress!r}; expected a function of (done, total) or "
                         "None", where="argument progress")
    return np.broadcast_to(bg.astype(np.float32), (3,)).copy()


# bytes per pixel of each pass's plane; any point-sampled pass adds the visibility buffer's 20
PASS_BYTES = {"depth": 0, "mask": 4, "linear_depth": 4, "normals": 12, "albedo": 12,
              "object_id": 4, "material_id": 4}


def check_memory(n_faces: int, n_vertices: int, width: int, height: int,
                 passes: tuple[str, ...] = ()) -> None:
    """Raise ResourceError when a render would need more memory than is free."""
    per_pixel = sum(PASS_BYTES[p] for p in passes)
    if any(p not in ("depth", "mask") for p in passes):
        per_pixel += 20
    need = estimate_bytes(n_faces, n_vertices, width, height) + width * height * per_pixel
    have = available_bytes()
    if need > have:
        raise ResourceError(f"a {width}x{height} render of {n_faces} triangles needs about "
                            f"{need / 2**30:.1f} GiB; {have / 2**30:.1f} GiB free")
