"""The machine's plain fill limit: the fastest a depth-tested write of one colour can go.

A plain Numba kernel, no rasterizer: a row-major 1920x1080 ``uint32`` colour
buffer and ``float32`` depth buffer, and ``layers`` passes over all of it,
each writing one colour at one depth wherever that depth is less than the
stored one (``GL_LESS``), in parallel over rows.  The depths decrease from
pass to pass, so every pixel passes every time (the back-to-front case).
The per-row loop is a function of its own with ``error_model="numpy"`` so
LLVM vectorises it (PERF.md).  The buffers (16 MB together) do not fit in
the caches, so this is about memory bandwidth: a tiled framebuffer whose
tiles stay in cache can beat it.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

import kernels  # noqa: F401  (before the first @njit: the same vector width as raster's kernels)

WIDTH, HEIGHT = 1920, 1080


@njit(cache=True, error_model="numpy")
def _row(color, depth, start, stop, z, c):
    for i in range(start, stop):
        d = depth[i]
        ok = z < d
        depth[i] = z if ok else d
        color[i] = c if ok else color[i]


@njit(cache=True, parallel=True, error_model="numpy")
def fill_layers(color, depth, width, height, zs, colors):
    """For each layer: every pixel with ``zs[k] < depth`` gets depth ``zs[k]`` and colour ``colors[k]``."""
    for k in range(zs.shape[0]):
        z = zs[k]
        c = colors[k]
        for y in prange(height):
            _row(color, depth, y * width, (y + 1) * width, z, c)


class PlainFill:
    """Buffers and layer values for one timing; ``reset`` (untimed) then ``frame``."""

    def __init__(self, width: int = WIDTH, height: int = HEIGHT, layers: int = 32):
        self.width, self.height, self.layers = width, height, layers
        self.color = np.zeros(width * height, np.uint32)
        self.depth = np.ones(width * height, np.float32)
        self.zs = np.linspace(0.95, 0.05, layers).astype(np.float32)
        self.colors = (np.arange(layers, dtype=np.uint32) * np.uint32(0x010203)) | np.uint32(0xFF000000)

    @property
    def pixels(self) -> int:
        return self.width * self.height * self.layers

    def reset(self):
        self.depth.fill(1.0)

    def frame(self):
        fill_layers(self.color, self.depth, self.width, self.height, self.zs, self.colors)

    def check(self) -> bool:
        """After a frame, every pixel holds the last layer."""
        return bool(np.all(self.depth == self.zs[-1]) and np.all(self.color == self.colors[-1]))
