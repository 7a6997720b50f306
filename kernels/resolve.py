"""Tiled framebuffer to row-major images and back (clears of a rectangle).

Takes the ``(tiles_y, tiles_x, S * 4096)`` arrays of ``kernels.layout`` (S
samples a pixel, 1 without multisampling) and gives ``(height, width)``
images with row 0 at the bottom (GL's window origin).  Multisample buffers
resolve: colour to the mean of the samples' 8-bit channels rounded to nearest
(half up), depth to the nearest (smallest) sample.
"""

import numpy as np
from numba import njit, prange

from .layout import BLOCK, BLOCKS_PER_TILE, TILE, TILE_PIXELS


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
def _resolve_color(tiled, out):
    """Mean of each pixel's samples, per 8-bit channel, rounded half up."""
    height, width = out.shape
    samples = tiled.shape[2] // TILE_PIXELS
    half = np.uint32(samples // 2)
    for y in prange(height):
        ty = y // TILE
        yy = y % TILE
        for x in range(width):
            tile = tiled[ty, x // TILE]
            o = _offset(x % TILE, yy)
            packed = np.uint32(0)
            for c in range(4):
                shift = np.uint32(8 * c)
                total = np.uint32(0)
                for s in range(samples):
                    total += (tile[s * TILE_PIXELS + o] >> shift) & np.uint32(255)
                packed |= ((total + half) // np.uint32(samples)) << shift
            out[y, x] = packed


@njit(cache=True, parallel=True)
def _resolve_depth(tiled, largest, out):
    """The nearest of each pixel's samples: the smallest depth, or the largest (a reversed depth range)."""
    height, width = out.shape
    samples = tiled.shape[2] // TILE_PIXELS
    for y in prange(height):
        ty = y // TILE
        yy = y % TILE
        for x in range(width):
            tile = tiled[ty, x // TILE]
            o = _offset(x % TILE, yy)
            d = tile[o]
            for s in range(1, samples):
                v = tile[s * TILE_PIXELS + o]
                d = max(d, v) if largest else min(d, v)
            out[y, x] = d


def resolve_u32(tiled, width, height):
    """RGBA8 colour of a multisample buffer, averaged over the samples."""
    out = np.empty((height, width), dtype=np.uint32)
    _resolve_color(tiled, out)
    return out


def resolve_f32(tiled, width, height, largest=False):
    """Depth of a multisample buffer, the nearest sample's (the largest value if ``largest``)."""
    out = np.empty((height, width), dtype=np.float32)
    _resolve_depth(tiled, bool(largest), out)
    return out


def untile_samples(tiled, width, height):
    """(samples, height, width) images of every sample plane, unresolved."""
    samples = tiled.shape[2] // TILE_PIXELS
    planes = tiled.reshape(tiled.shape[0], tiled.shape[1], samples, TILE_PIXELS)
    out = np.empty((samples, height, width), dtype=tiled.dtype)
    for s in range(samples):
        _untile(np.ascontiguousarray(planes[:, :, s]), out[s])
    return out


@njit(cache=True, parallel=True)
def _fill_rect(tiled, x0, y0, x1, y1, value):
    samples = tiled.shape[2] // TILE_PIXELS
    for y in prange(y0, y1):
        ty = y // TILE
        yy = y % TILE
        for x in range(x0, x1):
            o = _offset(x % TILE, yy)
            for s in range(samples):
                tiled[ty, x // TILE, s * TILE_PIXELS + o] = value


def fill_rect_u32(tiled, x0, y0, x1, y1, value):
    _fill_rect(tiled, x0, y0, x1, y1, np.uint32(value))


def fill_rect_f32(tiled, x0, y0, x1, y1, value):
    _fill_rect(tiled, x0, y0, x1, y1, np.float32(value))
