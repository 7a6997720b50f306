"""The framebuffer's tiled layout, shared by every kernel that touches pixels.

A tile is 64x64 pixels, owned by one thread during rasterization; it is 8x8
blocks of 8x8 pixels, stored block-major so that one block is 64 contiguous
values: a loop over a block has no remainder and vectorises.
"""

TILE = 64
BLOCK = 8
BLOCKS_PER_TILE = TILE // BLOCK  # 8 blocks along each side of a tile
BLOCK_PIXELS = BLOCK * BLOCK  # 64
TILE_PIXELS = TILE * TILE  # 4096
