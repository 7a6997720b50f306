"""The framebuffer's tiled layout, shared by every kernel that touches pixels.

A tile is 64x64 pixels, owned by one thread during rasterization; it is 8x8
blocks of 8x8 pixels, stored block-major so that one block is 64 contiguous
values: a loop over a block has no remainder and vectorises.

A multisample framebuffer of S samples keeps S such planes per tile, one
after the other (sample s of tile offset p at ``s * TILE_PIXELS + p``): the
thread that owns a tile owns all its samples, and each sample's plane is
walked by the same block loops.
"""

TILE = 64
BLOCK = 8
BLOCKS_PER_TILE = TILE // BLOCK  # 8 blocks along each side of a tile
BLOCK_PIXELS = BLOCK * BLOCK  # 64
TILE_PIXELS = TILE * TILE  # 4096
