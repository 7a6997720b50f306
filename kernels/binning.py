"""Binning: each set-up triangle into the list of every tile its box touches.

Setup (``kernels.setup``) writes its rows chunk by chunk: chunk ``c`` of
``C`` covers the triangles ``T c // C`` to ``T (c + 1) // C - 1`` and keeps
its surviving rows densely from the first of them, ``chunk_rows[c]`` rows,
counting as it goes how many rows touch each tile (``tile_counts[c]``, with
``count_tiles``).  So binning is one write pass: a scan of the counts gives
each (chunk, tile) its offset, and each chunk writes its rows' numbers at its
own offsets.  It gives ``tile_start`` (tiles + 1) int64 and ``tile_tris``
int32 such that tile ``k`` holds ``tile_tris[tile_start[k]:tile_start[k + 1]]``,
setup row numbers in submission order (chunk by chunk, row by row), without
atomics.
"""

import numpy as np
from numba import njit, prange

from .layout import TILE
from .prefetch import prefetch


TILE_SHIFT = 6  # log2(TILE); boxes are clamped to the framebuffer, never negative
assert 1 << TILE_SHIFT == TILE


@njit(forceinline=True, error_model="numpy")
def chunk_start(triangles, chunks, c):
    """The first triangle (and setup row) of chunk c of ``chunks`` over ``triangles``."""
    return triangles * c // chunks


@njit(forceinline=True, error_model="numpy")
def count_tiles(bx0, by0, bx1, by1, tiles_x, counts, rows):
    """``rows`` (0 or 1) more rows in each tile that the pixel box (inclusive) touches."""
    for ty in range(by0 >> TILE_SHIFT, (by1 >> TILE_SHIFT) + 1):
        for tx in range(bx0 >> TILE_SHIFT, (bx1 >> TILE_SHIFT) + 1):
            counts[ty * tiles_x + tx] += rows


# How many rows ahead the write pass asks for a box (kernels.prefetch).  Read in order, but
# written by setup long before: the 1M torus, in the frame, 2.14 -> 1.44 ms at 512x512.
PREFETCH_ROWS = 32


@njit(error_model="numpy")
def _write_chunk(bbox, first, tiles_x, at, tile_tris):
    """Rows ``first + r`` (boxes ``bbox[r]``, a slice: indices from 0, no wraparound) into the lists at ``at``."""
    nr = bbox.shape[0]
    for r in range(nr):
        if r + PREFETCH_ROWS < nr:
            prefetch(bbox, r + PREFETCH_ROWS)
        for ty in range(bbox[r, 1] >> TILE_SHIFT, (bbox[r, 3] >> TILE_SHIFT) + 1):
            for tx in range(bbox[r, 0] >> TILE_SHIFT, (bbox[r, 2] >> TILE_SHIFT) + 1):
                k = ty * tiles_x + tx
                tile_tris[at[k]] = first + r
                at[k] += 1


@njit(cache=True, parallel=True, error_model="numpy")
def _write(bbox, chunk_rows, tiles_x, offsets, tile_tris):
    t = bbox.shape[0]
    chunks = chunk_rows.shape[0]
    for c in prange(chunks):
        lo = chunk_start(t, chunks, c)
        _write_chunk(bbox[lo:lo + chunk_rows[c]], lo, tiles_x, offsets[c], tile_tris)


def bin_triangles(chunk_rows, tile_counts, bbox, tiles_x, tile_tris=None):
    """Return (tile_start, tile_tris) for setup's rows.

    ``chunk_rows`` (C,) int64 and ``tile_counts`` (C, tiles) int64 are what
    setup counted; ``bbox`` (T, 4) int32 its pixel boxes.  ``tile_tris``, if
    given (the caller's reused memory), is the 1-D int32 array to write the
    lists into, as long as the counts' sum; else a fresh one is made.
    """
    if tile_counts.ndim != 2 or tile_counts.shape[0] != chunk_rows.shape[0]:
        raise ValueError(f"tile_counts must have shape ({chunk_rows.shape[0]}, tiles), got {tile_counts.shape}")
    # Chunk c of tile k starts after the tile's start and the earlier chunks' counts.
    offsets = np.cumsum(tile_counts, axis=0)
    tile_start = np.zeros(tile_counts.shape[1] + 1, dtype=np.int64)
    np.cumsum(offsets[-1], out=tile_start[1:])
    offsets -= tile_counts
    offsets += tile_start[:-1]
    total = int(tile_start[-1])
    if tile_tris is None:
        tile_tris = np.empty(total, dtype=np.int32)
    if tile_tris.dtype != np.int32 or tile_tris.shape != (total,):
        raise ValueError(f"tile_tris must be a 1-D int32 array of {total} entries, got {tile_tris.dtype} "
                         f"{tile_tris.shape}")
    _write(bbox, chunk_rows, tiles_x, offsets, tile_tris)
    return tile_start, tile_tris
