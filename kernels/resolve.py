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


@njit(forceinline=True, error_model="numpy")
def _mean_packed(rb, ga, half, shift):
    """Four channel sums, two to a word (red and blue in ``rb``, green and alpha in ``ga``), to their mean."""
    m16 = np.uint32(0xFFFF)
    r = ((rb & m16) + half) >> shift
    b = ((rb >> np.uint32(16)) + half) >> shift
    g = ((ga & m16) + half) >> shift
    a = ((ga >> np.uint32(16)) + half) >> shift
    return r | (g << np.uint32(8)) | (b << np.uint32(16)) | (a << np.uint32(24))


@njit(cache=True, parallel=True, error_model="numpy")
def _resolve_color(tiled, out):
    """Mean of each pixel's samples, per 8-bit channel, rounded half up.

    The channels are summed two to a 32-bit word (16 samples of 255 fit in 16 bits) and divided
    by the sample count, a power of two, with a shift: a quarter of the operations of a sum per
    channel and sample.
    """
    height, width = out.shape
    samples = tiled.shape[2] // TILE_PIXELS
    half = np.uint32(samples // 2)
    shift = np.uint32(0)
    while (1 << shift) < samples:
        shift += np.uint32(1)
    low = np.uint32(0x00FF00FF)
    for y in prange(height):
        ty = y // TILE
        yy = y % TILE
        for tx in range(tiled.shape[1]):
            tile = tiled[ty, tx]
            for xx in range(min(TILE, width - tx * TILE)):
                o = _offset(xx, yy)
                rb = np.uint32(0)
                ga = np.uint32(0)
                for s in range(samples):
                    v = tile[s * TILE_PIXELS + o]
                    rb += v & low
                    ga += (v >> np.uint32(8)) & low
                out[y, tx * TILE + xx] = _mean_packed(rb, ga, half, shift)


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
