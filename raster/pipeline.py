"""One draw, stage by stage: vertex, clip, window, setup, binning, raster.

``draw(fb, state, positions, triangles, colors=None)`` renders a batch of
triangles into a ``Framebuffer`` with a ``DrawState``:

- ``positions``: (N, 4) float64 object-space homogeneous positions
  (a (N, 3) array is taken as w = 1);
- ``triangles``: (M, 3) integer vertex indices, in submission order;
- ``colors``: (N, 4) float32 RGBA per vertex, or None for ``state.color``.
"""

from __future__ import annotations


def draw(fb, state, positions, triangles, colors=None):
    raise NotImplementedError("pipeline.draw lands with the kernels")
