"""Tiled framebuffer to row-major images and back (clears of a rectangle).

Takes the ``(tiles_y, tiles_x, 4096)`` arrays of ``kernels.layout`` and gives
``(height, width)`` images with row 0 at the bottom (GL's window origin).
"""

import numpy as np
from numba import njit, prange

from .layout import BLOCK, BLOCKS_PER_TILE, TILE


@njit(forceinline=True, error_model="numpy")
def _offset(x, y):
    """Index inside a tile of pixel (x, y) given relative to the tile's corner."""
    return ((y // BLOCK) * BLOCKS_PER_TILE + x // BLOCK) * (BLOCK * BLOCK) + (y % BLOCK) * BLOCK + x % BLOCK


@njit(cache=True, parallel=True)
def _untile(tiled, out):
    height, width = out.shape
    for y in prange(height):
        ty = y // TILE
        yy = y % TILE
        for x in range(width):
            out[y, x] = tiled[ty, x // TILE, _offset(x % TILE, yy)]


def untile_u32(tiled, width, height):
    out = np.empty((height, width), dtype=np.uint32)
    _untile(tiled, out)
    return out


def untile_f32(tiled, width, height):
    out = np.empty((height, width), dtype=np.float32)
    _untile(tiled, out)
    return out


@njit(cache=True, parallel=True)
def _fill_rect(tiled, x0, y0, x1, y1, value):
    for y in prange(y0, y1):
        ty = y // TILE
        yy = y % TILE
        for x in range(x0, x1):
            tiled[ty, x // TILE, _offset(x % TILE, yy)] = value


def fill_rect_u32(tiled, x0, y0, x1, y1, value):
    _fill_rect(tiled, x0, y0, x1, y1, np.uint32(value))


def fill_rect_f32(tiled, x0, y0, x1, y1, value):
    _fill_rect(tiled, x0, y0, x1, y1, np.float32(value))
