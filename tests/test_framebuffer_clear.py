"""A whole-buffer clear is kept pending and applied by the next draw's raster kernel, tile by tile.

Every way of looking at the buffer must see the clear as if it had been done at once: reading it
before any draw, a draw that covers a few tiles (the others still cleared), a draw whose triangles
all miss (nothing rasterized, the clear still there), a partial clear after a pending whole one,
a clear of colour alone or depth alone, two clears in a row (the last wins), and multisample
buffers, whose tiles hold every sample.  Each case is compared with the same steps done on a buffer
whose clear was applied at once (``fb.color``/``fb.depth`` read right after ``clear``).
"""

import numpy as np
import pytest

from raster import pipeline
from raster.framebuffer import Framebuffer
from raster.state import DrawState

W, H = 150, 130  # 3 x 3 tiles, the last row and column partly outside the window


def _triangle(x0, y0, size, z=0.0):
    """One triangle in NDC with its corner at (x0, y0), a per-vertex colour."""
    pos = np.array([[x0, y0, z, 1.0], [x0 + size, y0, z, 1.0], [x0, y0 + size, z, 1.0]])
    colors = np.array([[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0]], np.float32)
    return pos, np.array([[0, 1, 2]]), colors


STATE = DrawState(viewport=(0, 0, W, H), depth_test=True)


def _draw(fb, x0=-0.9, y0=-0.9, size=0.3, z=0.0):
    pos, tris, colors = _triangle(x0, y0, size, z)
    pipeline.draw(fb, STATE, pos, tris, colors)


def _eager(fb):
    """Apply any pending clear now (what reading the buffer does)."""
    fb.color
    fb.depth


def _same(a, b):
    np.testing.assert_array_equal(a.read_color(), b.read_color())
    np.testing.assert_array_equal(a.read_depth(), b.read_depth())


@pytest.mark.parametrize("samples", [1, 4])
def test_steps_match_an_eager_clear(samples):
    steps = [
        lambda fb: fb.clear(color=(0.2, 0.4, 0.6, 1.0), depth=0.75),
        _draw,                                                  # near the bottom-left corner: one tile
        lambda fb: _draw(fb, 0.5, 0.5, 0.2, z=0.9),             # behind the cleared depth 0.75 after the remap
        lambda fb: fb.clear(color=(1.0, 1.0, 0.0, 1.0)),        # colour alone: depth kept
        lambda fb: _draw(fb, -0.2, -0.2, 0.5),
        lambda fb: fb.clear(depth=1.0),                         # depth alone
        lambda fb: fb.clear(color=(0.0, 0.0, 0.0, 0.0), depth=0.5),
        lambda fb: fb.clear(color=(0.0, 0.5, 0.0, 1.0), depth=1.0),  # two in a row: the last wins
        lambda fb: fb.clear(color=(1.0, 0.0, 1.0, 1.0), rect=(10, 10, 40, 30)),  # partial, over a pending one
        lambda fb: _draw(fb, -0.95, 0.6, 0.3),
        lambda fb: _draw(fb, 5.0, 5.0, 0.5),                    # wholly outside: nothing reaches raster
    ]
    # Reading a buffer applies its pending clear, so each prefix of the steps is replayed on new
    # buffers and only read at its end.
    for n in range(1, len(steps) + 1):
        lazy = Framebuffer(W, H, samples=samples)
        eager = Framebuffer(W, H, samples=samples)
        for step in steps[:n]:
            step(lazy)
            step(eager)
            _eager(eager)
        _same(lazy, eager)
        if samples > 1:
            for x, y in zip(lazy.read_samples(), eager.read_samples()):
                np.testing.assert_array_equal(x, y)


def test_clear_is_seen_by_every_tile_after_a_small_draw():
    fb = Framebuffer(W, H)
    _draw(fb)
    fb.clear(color=(0.0, 0.0, 1.0, 1.0), depth=0.25)
    _draw(fb, 0.6, 0.6, 0.2, z=-0.9)  # one tile at the top right, in front of depth 0.25
    color, depth = fb.read_color(), fb.read_depth()
    drawn = depth < 0.25
    assert 0 < drawn.sum() < 0.05 * W * H
    assert (color[~drawn] == [0, 0, 255, 255]).all()
    assert (depth[~drawn] == np.float32(0.25)).all()


def test_pending_clear_is_taken_once():
    fb = Framebuffer(W, H)
    fb.clear(color=(1.0, 0.0, 0.0, 1.0), depth=1.0)
    bits, color_value, depth_value, _, _ = fb.take_clear()
    assert bits == 3 and color_value == np.uint32(0xFF0000FF) and depth_value == np.float32(1.0)
    assert fb.take_clear()[0] == 0
    fb.clear(depth=0.5)
    assert fb.take_clear()[0] == 2
