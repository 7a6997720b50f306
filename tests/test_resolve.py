"""The multisample resolve against a plain NumPy reading of its rule.

``kernels.resolve.resolve_u32`` gives each pixel the mean of its samples' 8-bit channels rounded
half up (it sums two channels to a word and divides with a shift); ``resolve_f32`` the nearest
sample's depth.  Random sample planes, whole and partial tiles, every sample count.
"""

import numpy as np
import pytest

from kernels import resolve
from kernels.layout import BLOCK, BLOCKS_PER_TILE, TILE, TILE_PIXELS


def _planes(tiled, width, height):
    """(samples, height, width) from the tiled layout, by the layout's own index rule."""
    samples = tiled.shape[2] // TILE_PIXELS
    y, x = np.mgrid[0:height, 0:width]
    xx, yy = x % TILE, y % TILE
    o = ((yy // BLOCK) * BLOCKS_PER_TILE + xx // BLOCK) * BLOCK * BLOCK + (yy % BLOCK) * BLOCK + xx % BLOCK
    return np.stack([tiled[y // TILE, x // TILE, s * TILE_PIXELS + o] for s in range(samples)])


@pytest.mark.parametrize("samples", [4, 8, 16])
@pytest.mark.parametrize("size", [(128, 64), (130, 71)], ids=["whole", "partial"])
def test_resolve_is_the_rounded_mean(samples, size):
    width, height = size
    rng = np.random.default_rng(samples)
    shape = (-(-height // TILE), -(-width // TILE), samples * TILE_PIXELS)
    color = rng.integers(0, 2**32, shape, dtype=np.uint64).astype(np.uint32)
    color[..., :TILE_PIXELS] = 0xFFFFFFFF  # sample 0 white: the largest sums
    depth = rng.uniform(0.0, 1.0, shape).astype(np.float32)
    planes = _planes(color, width, height)
    channels = np.stack([(planes >> (8 * c)) & 255 for c in range(4)], axis=-1).astype(np.int64)
    mean = (channels.sum(axis=0) + samples // 2) // samples  # half up
    want = (mean[..., 0] | mean[..., 1] << 8 | mean[..., 2] << 16 | mean[..., 3] << 24).astype(np.uint32)
    np.testing.assert_array_equal(resolve.resolve_u32(color, width, height), want)
    d = _planes(depth, width, height)
    np.testing.assert_array_equal(resolve.resolve_f32(depth, width, height), d.min(axis=0))
    np.testing.assert_array_equal(resolve.resolve_f32(depth, width, height, largest=True), d.max(axis=0))
