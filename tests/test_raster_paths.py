"""The raster kernel's draw paths agree bit for bit where they are meant to.

An untextured Gouraud triangle whose box is 9 to 128 pixels is drawn in 2x8 stamps
(``kernels.raster._small_stamps``); a textured one always goes through 8x8 blocks
(``_cover_block`` and the texture block).  The stamps do the blocks' arithmetic operation
for operation, so the same triangles drawn untextured and modulated by a white texture
(colour times 1.0) must give the same colour and depth bits.  Triangles whose box is 8
pixels or fewer take the pixel-by-pixel path, whose depth is rounded otherwise; the grids
here keep every box above that, and the test checks that they do.
"""

from __future__ import annotations

import numpy as np
import pytest

import raster
from kernels import raster as raster_kernel
from raster import shapes

W, H = 160, 120


def _grid(cells, size, z, tilt, rng):
    """A plane of cells x cells quads, tilted about x, at depth z, with random vertex colours."""
    pos, tris, _ = shapes.plane(size, cells)
    c, s = np.cos(tilt), np.sin(tilt)
    pos = pos @ np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]]) + [0.0, 0.0, z]
    colors = np.concatenate([rng.uniform(0.0, 1.0, (len(pos), 3)), np.ones((len(pos), 1))], axis=1)
    return pos, tris, colors


def _scene(textured, rng):
    meshes = []
    for cells, size, z, tilt in ((14, 2.2, 0.0, 0.5), (11, 1.8, 0.3, -0.4)):  # two grids through each other
        pos, tris, colors = _grid(cells, size, z, tilt, rng)
        extra = {}
        if textured:
            white = np.full((4, 4, 3), 255, np.uint8)
            extra = dict(uvs=pos[:, :2] * 0.5 + 0.5, texture=raster.Texture(white, min_filter="nearest",
                                                                             mag_filter="nearest"))
        meshes.append(raster.Mesh(pos, tris, colors=colors, **extra))
    return raster.Scene(meshes)


def _boxes(scene, camera):
    """Pixel boxes (w * h) of every triangle, from its projected vertices."""
    out = []
    for mesh in scene.meshes:
        clip = np.c_[mesh.positions, np.ones(len(mesh.positions))] @ (camera.projection @ camera.view).T
        ndc = clip[:, :2] / clip[:, 3:4]
        win = (ndc * 0.5 + 0.5) * [W, H]
        t = win[mesh.indices]
        lo = np.ceil(t.min(axis=1) - 0.5)
        hi = np.floor(t.max(axis=1) - 0.5)
        out.append(np.prod(hi - lo + 1, axis=1))
    return np.concatenate(out)


@pytest.mark.parametrize("eye", [(0.0, 0.3, 3.2), (0.6, -0.4, 2.9)])
def test_stamps_give_the_blocks_bits(eye):
    camera = raster.Camera(raster.look_at(eye, (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
                           raster.perspective(45.0, W / H, 0.5, 20.0))
    plain = _scene(False, np.random.default_rng(3))
    boxes = _boxes(plain, camera)
    assert boxes.min() > raster_kernel.STAMP_PIXELS  # none pixel by pixel
    assert (boxes <= raster_kernel.SMALL_TRIANGLE_PIXELS).mean() > 0.9  # most in stamps, the rest in blocks
    a = raster.render(plain, camera, W, H)
    b = raster.render(_scene(True, np.random.default_rng(3)), camera, W, H)
    assert (a.depth < 1.0).mean() > 0.5  # the grids fill most of the frame
    np.testing.assert_array_equal(a.color, b.color)
    np.testing.assert_array_equal(a.depth.view(np.uint32), b.depth.view(np.uint32))
