"""Multisampling: sample positions, and the raster path that covers, depth-tests and writes per sample.

Sample positions are the standard D3D / Vulkan patterns (the ones llvmpipe
uses for 4x): a rotated grid for 4 samples, sparse n-rooks patterns for 8
and 16 (every row and every column of the 1/N-pixel grid holds one sample,
so an edge along either axis is estimated to 1/N).  ``OFFSETS[code, s]`` is
sample ``s``'s offset from the pixel centre in fixed-point units (1/256
pixel, ``kernels.setup``), x right and y up (GL's window): the published
tables are y-down from the pixel's top-left corner, and are flipped so that
an image shown top-down shows the standard pattern.  Offsets are multiples
of 1/16 pixel, so an edge function at a sample is the integer value at the
centre plus ``A ox + B oy``: exact, and the fill rule holds per sample.
"""

import numpy as np

# Sample counts by the key's SAMPLES code (kernels.key): code 0 is single-sample rendering.
COUNTS = (1, 4, 8, 16)
MAX_SAMPLES = 16

# (x, y) in [0, 1) from the pixel's top-left corner, y down: D3D's standard patterns.
_STANDARD = {
    1: ((0.5, 0.5),),
    4: ((0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875)),
    8: ((0.5625, 0.3125), (0.4375, 0.6875), (0.8125, 0.5625), (0.3125, 0.1875),
        (0.1875, 0.8125), (0.0625, 0.4375), (0.6875, 0.9375), (0.9375, 0.0625)),
    16: ((0.5625, 0.5625), (0.4375, 0.3125), (0.3125, 0.625), (0.75, 0.4375),
         (0.1875, 0.375), (0.625, 0.8125), (0.8125, 0.6875), (0.6875, 0.1875),
         (0.375, 0.875), (0.5, 0.0625), (0.25, 0.125), (0.125, 0.75),
         (0.0, 0.5), (0.9375, 0.25), (0.875, 0.9375), (0.0625, 0.0)),
}


def _fixed_offsets(n: int) -> np.ndarray:
    """(MAX_SAMPLES, 2) int64: pattern ``n``'s offsets from the centre in 1/256 pixel, y up; zero-padded."""
    out = np.zeros((MAX_SAMPLES, 2), dtype=np.int64)
    for s, (x, y) in enumerate(_STANDARD[n]):
        out[s, 0] = round((x - 0.5) * 256)
        out[s, 1] = round((0.5 - y) * 256)
    return out


OFFSETS = np.stack([_fixed_offsets(n) for n in COUNTS])  # (4, 16, 2) int64, indexed by code
# How far (fixed-point units, per axis) a sample lies from its pixel centre at most: setup's box reach.
REACH = tuple(int(np.abs(OFFSETS[code]).max()) for code in range(len(COUNTS)))


def code_of(samples: int) -> int:
    """The key's SAMPLES code for a sample count (1, 4, 8 or 16)."""
    return COUNTS.index(samples)


def sample_offsets(samples: int) -> np.ndarray:
    """(samples, 2) int64 offsets from the pixel centre in 1/256 pixel, x right, y up."""
    return OFFSETS[code_of(samples), :samples].copy()
