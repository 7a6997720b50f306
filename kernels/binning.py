"""Binning: each valid triangle into the list of every tile its box touches.

Takes the per-triangle ``valid`` flags and pixel boxes from setup; gives
``tile_start`` (tiles + 1) int64 and ``tile_tris`` int32 such that tile ``k``
holds ``tile_tris[tile_start[k]:tile_start[k + 1]]``, in submission order.
Parallel in two passes over contiguous chunks of triangles: count per
(chunk, tile), then write at offsets from a scan, so order is kept without
atomics.
"""

import numpy as np
from numba import njit, prange

from .layout import TILE


TILE_SHIFT = 6  # log2(TILE); boxes are clamped to the framebuffer, never negative
assert 1 << TILE_SHIFT == TILE


@njit(forceinline=True, error_model="numpy")
def _tiles_of(bbox, t):
    """The range of tiles (tx0, ty0, tx1, ty1), inclusive, that triangle t's pixel box touches."""
    return (bbox[t, 0] >> TILE_SHIFT, bbox[t, 1] >> TILE_SHIFT, bbox[t, 2] >> TILE_SHIFT,
            bbox[t, 3] >> TILE_SHIFT)


@njit(cache=True, parallel=True, error_model="numpy")
def _count(order, bbox, tiles_x, chunks, counts):
    n = order.shape[0]
    for c in prange(chunks):
        lo = n * c // chunks
        hi = n * (c + 1) // chunks
        row = counts[c]
        for m in range(lo, hi):
            tx0, ty0, tx1, ty1 = _tiles_of(bbox, order[m])
            for ty in range(ty0, ty1 + 1):
                for tx in range(tx0, tx1 + 1):
                    row[ty * tiles_x + tx] += 1


@njit(cache=True, parallel=True, error_model="numpy")
def _write(order, bbox, tiles_x, chunks, offsets, tile_tris):
    n = order.shape[0]
    for c in prange(chunks):
        lo = n * c // chunks
        hi = n * (c + 1) // chunks
        at = offsets[c]
        for m in range(lo, hi):
            t = order[m]
            tx0, ty0, tx1, ty1 = _tiles_of(bbox, t)
            for ty in range(ty0, ty1 + 1):
                for tx in range(tx0, tx1 + 1):
                    k = ty * tiles_x + tx
                    tile_tris[at[k]] = t
                    at[k] += 1


def bin_triangles(valid, bbox, tiles_x, tiles_y, chunks=8):
    """Return (tile_start, tile_tris) for the valid triangles.

    The valid ones are listed first (in order): a dense mesh has many
    triangles that cover no pixel centre, and testing each one in both passes
    cost more in mispredicted branches than the list costs to make.
    """
    ntiles = tiles_x * tiles_y
    order = np.flatnonzero(valid).astype(np.int32)
    chunks = max(1, min(chunks, order.shape[0]))
    counts = np.zeros((chunks, ntiles), dtype=np.int64)
    _count(order, bbox, tiles_x, chunks, counts)
    per_tile = counts.sum(axis=0)
    tile_start = np.zeros(ntiles + 1, dtype=np.int64)
    np.cumsum(per_tile, out=tile_start[1:])
    # Chunk c of tile k starts after the tile's start and the earlier chunks' counts.
    offsets = tile_start[:-1][None, :] + np.cumsum(counts, axis=0) - counts
    tile_tris = np.empty(int(tile_start[-1]), dtype=np.int32)
    _write(order, bbox, tiles_x, chunks, np.ascontiguousarray(offsets), tile_tris)
    return tile_start, tile_tris
