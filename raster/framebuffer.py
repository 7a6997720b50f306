"""The framebuffer: colour and depth in tiles, resolved to images on read.

Storage is tiled so that one raster thread owns one tile and its pixels are
contiguous: ``color`` and ``depth`` have shape ``(tiles_y, tiles_x, 4096)``,
a 64x64 tile being 8x8 blocks of 8x8 pixels, block-major
(``index = (block_y * 8 + block_x) * 64 + pixel_y * 8 + pixel_x``).  Tile row
0 is the bottom of the window (GL's origin); ``read_color``/``read_depth``
give top-down images, ``read_color(bottom_up=True)`` GL's row order.

Colour is RGBA8 packed little-endian into ``uint32`` (viewed as bytes it reads
R, G, B, A).  Depth is ``float32`` window depth in [0, 1].

``samples`` > 1 makes a multisample buffer: each tile holds that many planes
of 4096 (``kernels.layout``), colour and depth per sample.  Reads resolve
(colour averaged, depth the nearest sample's, ``kernels.resolve``);
``read_samples`` gives the planes unresolved.
"""

from __future__ import annotations

import math

import numpy as np

from kernels.layout import BLOCK, TILE, TILE_PIXELS
from kernels import resolve as _resolve
from kernels.multisample import COUNTS as SAMPLE_COUNTS

MAX_SIZE = 16384


def _check_size(name: str, value) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__}")
    if not 1 <= value <= MAX_SIZE:
        raise ValueError(f"{name} must be between 1 and {MAX_SIZE}, got {value}")
    return int(value)


def pack_rgba8(rgba) -> np.uint32:
    """Pack a float RGBA colour to RGBA8 with GL's round(clamp(c) * 255); NaN packs as 0.

    Plain Python floats: four values, once a clear, where NumPy's calls cost
    more than the arithmetic.
    """
    packed = 0
    for k, c in enumerate(rgba):
        c = float(c)
        c = min(max(c, 0.0), 1.0) if c == c else 0.0
        packed |= int(math.floor(c * 255.0 + 0.5)) << (8 * k)
    return np.uint32(packed)


class Framebuffer:
    """An RGBA8 colour buffer and a float32 depth buffer of ``width`` x ``height``."""

    def __init__(self, width: int, height: int, samples: int = 1):
        self.width = _check_size("width", width)
        self.height = _check_size("height", height)
        if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples not in SAMPLE_COUNTS:
            raise ValueError(f"samples must be one of {SAMPLE_COUNTS}, got {samples!r}")
        self.samples = int(samples)
        self.tiles_x = -(-self.width // TILE)
        self.tiles_y = -(-self.height // TILE)
        shape = (self.tiles_y, self.tiles_x, self.samples * TILE_PIXELS)
        self._color = np.zeros(shape, dtype=np.uint32)
        self._depth = np.ones(shape, dtype=np.float32)
        # A whole-buffer clear is kept as a value until the buffer is next used: the raster
        # kernel then fills each tile just before it draws into it, while the tile is in cache
        # (``take_clear``), and any other use fills the buffer first (``color``, ``depth``).
        self._clear_color = None
        self._clear_depth = None

    @property
    def color(self) -> np.ndarray:
        """The tiled colour buffer (``uint32``), with any pending clear applied."""
        if self._clear_color is not None:
            self._color.fill(self._clear_color)
            self._clear_color = None
        return self._color

    @property
    def depth(self) -> np.ndarray:
        """The tiled depth buffer (``float32``), with any pending clear applied."""
        if self._clear_depth is not None:
            self._depth.fill(self._clear_depth)
            self._clear_depth = None
        return self._depth

    def take_clear(self):
        """The pending whole-buffer clear, handed to a kernel that will apply it to every tile.

        Returns ``(bits, color_value, depth_value, color, depth)``: bit 1 set
        when colour must be filled with ``color_value`` first, bit 2 for
        depth; then the raw buffers.  The clear is no longer pending after
        this call, so the caller must fill every tile it names.
        """
        bits = (1 if self._clear_color is not None else 0) | (2 if self._clear_depth is not None else 0)
        color_value = np.uint32(0 if self._clear_color is None else self._clear_color)
        depth_value = np.float32(1.0 if self._clear_depth is None else self._clear_depth)
        self._clear_color = None
        self._clear_depth = None
        return bits, color_value, depth_value, self._color, self._depth

    def clear(self, color=None, depth=None, rect=None) -> None:
        """Set colour (RGBA floats) and/or depth in ``rect`` (x, y, w, h; whole buffer if None)."""
        if rect is None:
            x0, y0, x1, y1 = 0, 0, self.width, self.height
        else:
            x, y, w, h = (int(v) for v in rect)
            x0, y0 = max(x, 0), max(y, 0)
            x1, y1 = min(x + w, self.width), min(y + h, self.height)
            if x1 <= x0 or y1 <= y0:
                return
        whole = (x0, y0, x1, y1) == (0, 0, self.width, self.height)
        if color is not None:
            value = pack_rgba8(color)
            if whole:
                self._clear_color = value  # replaces any earlier pending clear
            else:
                _resolve.fill_rect_u32(self.color, x0, y0, x1, y1, value)
        if depth is not None:
            d = np.float32(min(max(float(depth), 0.0), 1.0))
            if whole:
                self._clear_depth = d
            else:
                _resolve.fill_rect_f32(self.depth, x0, y0, x1, y1, d)

    def read_color(self, bottom_up: bool = False) -> np.ndarray:
        """Colour as an (H, W, 4) uint8 array, top-down unless ``bottom_up``; samples averaged."""
        if self.samples > 1:
            img = _resolve.resolve_u32(self.color, self.width, self.height)
        else:
            img = _resolve.untile_u32(self.color, self.width, self.height)
        img = img.view(np.uint8).reshape(self.height, self.width, 4)
        return img if bottom_up else img[::-1].copy()

    def read_depth(self, bottom_up: bool = False, near_is_one: bool = False) -> np.ndarray:
        """Window depth as an (H, W) float32 array, top-down unless ``bottom_up``.

        A multisample buffer gives the nearest sample's: the smallest depth,
        the largest when ``near_is_one`` (a reversed depth range).
        """
        if self.samples > 1:
            img = _resolve.resolve_f32(self.depth, self.width, self.height, near_is_one)
        else:
            img = _resolve.untile_f32(self.depth, self.width, self.height)
        return img if bottom_up else img[::-1].copy()

    def read_samples(self, bottom_up: bool = False):
        """Every sample unresolved: colour (S, H, W, 4) uint8 and depth (S, H, W) float32."""
        color = _resolve.untile_samples(self.color, self.width, self.height)
        color = color.view(np.uint8).reshape(self.samples, self.height, self.width, 4)
        depth = _resolve.untile_samples(self.depth, self.width, self.height)
        if not bottom_up:
            color, depth = color[:, ::-1].copy(), depth[:, ::-1].copy()
        return color, depth
