"""Small helpers shared by the raster tests: draw in window coordinates."""

import numpy as np

from raster import pipeline, transform
from raster.framebuffer import Framebuffer
from raster.state import DrawState


def window_state(width, height, **kw) -> DrawState:
    """A state whose object coordinates are window pixels (glOrtho(0, w, 0, h, -1, 1))."""
    return DrawState(clip_from_eye=transform.ortho(0, width, 0, height, -1, 1),
                     viewport=(0, 0, width, height), **kw)


def coverage(width, height, positions, triangles, **kw) -> np.ndarray:
    """(H, W) 0/1 mask, row 0 = bottom (GL window y), of pixels drawn."""
    fb = Framebuffer(width, height)
    fb.clear(color=(0, 0, 0, 0), depth=1.0)
    pipeline.draw(fb, window_state(width, height, **kw), np.asarray(positions, float), triangles)
    return (fb.read_color(bottom_up=True)[..., 0] > 0).astype(int)
