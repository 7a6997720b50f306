"""Small triangles cut by the scissor or the frame's edge keep to the draw rect.

The raster kernel's 2x8 stamps do not test a lane against the triangle's
pixel box: a pixel centre outside the box of the whole triangle is outside
the triangle.  That holds only while the box is the triangle's own; where the
draw rect (scissor, viewport, framebuffer) cut it, setup marks the row
(``kernels.setup.BOX_CUT``) and the kernel draws it by a path that tests the
box.  Drawn with and without a scissor, the same triangles must give the
same pixels inside it and none outside.
"""

import numpy as np
import pytest

from kernels import setup as setup_kernel
from kernels.raster import SMALL_TRIANGLE_PIXELS, STAMP_PIXELS
from raster import pipeline
from raster.framebuffer import Framebuffer
from raster.state import DrawState

W, H = 200, 150
CLEAR = (0.0, 0.0, 0.0, 1.0)


def _small_triangles(rng, n):
    """``n`` triangles of 3 to 10 pixels across (the stamps' sizes), anywhere over the frame and past it."""
    centre = rng.uniform([-10.0, -10.0], [W + 10.0, H + 10.0], (n, 1, 2))
    corners = centre + rng.uniform(-5.0, 5.0, (n, 3, 2))
    pos = np.zeros((3 * n, 4))
    pos[:, :2] = corners.reshape(-1, 2) / (W / 2.0, H / 2.0) - 1.0  # window to NDC (viewport = frame)
    pos[:, 2] = rng.uniform(-0.9, 0.9, 3 * n)
    pos[:, 3] = 1.0
    tris = np.arange(3 * n, dtype=np.int64).reshape(n, 3)
    colors = rng.uniform(0.05, 1.0, (3 * n, 4)).astype(np.float32)
    return pos, tris, colors


def _draw(pos, tris, colors, scissor):
    fb = Framebuffer(W, H)
    fb.clear(color=CLEAR, depth=1.0)
    pipeline.draw(fb, DrawState(viewport=(0, 0, W, H), depth_test=True, scissor=scissor), pos, tris, colors)
    return fb.read_color()


@pytest.mark.parametrize("scissor", [(37, 29, 101, 77), (0, 0, 61, 150), (64, 64, 64, 64), (5, 140, 190, 10)],
                         ids=["odd", "left-strip", "one-tile", "thin-top"])
def test_scissored_small_triangles_draw_inside_the_scissor_only(scissor):
    pos, tris, colors = _small_triangles(np.random.default_rng(sum(scissor)), 3000)
    whole = _draw(pos, tris, colors, None)
    cut = _draw(pos, tris, colors, scissor)
    sx, sy, sw, sh = scissor
    inside = np.zeros((H, W), bool)
    inside[H - sy - sh:H - sy, sx:sx + sw] = True  # read_color's rows run top to bottom
    background = np.all(whole == whole[0, 0], axis=-1) & np.all(cut == whole[0, 0], axis=-1)
    assert not np.all(background[inside])  # the triangles reach inside the scissor ...
    assert not np.all(np.all(whole == whole[0, 0], axis=-1)[~inside])  # ... and outside it
    np.testing.assert_array_equal(cut[inside], whole[inside])
    np.testing.assert_array_equal(np.unique(cut[~inside].reshape(-1, 4), axis=0), [[0, 0, 0, 255]])


def test_setup_marks_the_rows_whose_box_the_draw_rect_cut():
    pos, tris, colors = _small_triangles(np.random.default_rng(3), 3000)
    fb = Framebuffer(W, H)
    state = DrawState(viewport=(0, 0, W, H), scissor=(37, 29, 101, 77))
    rect = pipeline.draw_rect(fb, state)
    vertices = pipeline.transform_vertices(pos, state)
    tris, provoking, skip, vertices, _ = pipeline.clip_stage(tris, pos, state, vertices, colors)
    shading = pipeline.Shading(colors, 4, False, False, *pipeline._NO_LIGHTS)
    s = pipeline.setup_triangles(tris, provoking, skip, vertices, shading, rect, state, fb.tiles_x,
                                 fb.tiles_x * fb.tiles_y)
    chunks = len(s.chunk_rows)
    n = len(tris)
    rows = np.concatenate([np.arange(n * c // chunks, n * c // chunks + s.chunk_rows[c]) for c in range(chunks)])
    fixed = vertices.xy_fixed.astype(np.int64)
    x, y = fixed[s.verts[rows], 0], fixed[s.verts[rows], 1]
    half, one, bits = setup_kernel.HALF, setup_kernel.ONE, setup_kernel.SUBPIXEL_BITS
    natural = np.stack([(x.min(1) - half + one - 1) >> bits, (y.min(1) - half + one - 1) >> bits,
                        (x.max(1) - half) >> bits, (y.max(1) - half) >> bits], axis=1)
    want_cut = ((natural[:, 0] < rect[0]) | (natural[:, 1] < rect[1])
                | (natural[:, 2] > rect[2] - 1) | (natural[:, 3] > rect[3] - 1))
    got_cut = (s.front[rows] & setup_kernel.BOX_CUT) != 0
    assert want_cut.any() and (~want_cut).any()
    np.testing.assert_array_equal(got_cut, want_cut)
    boxes = (natural[:, 2] - natural[:, 0] + 1) * (natural[:, 3] - natural[:, 1] + 1)
    assert ((boxes > STAMP_PIXELS) & (boxes <= SMALL_TRIANGLE_PIXELS) & want_cut).sum() > 20  # stamp-sized, cut
