"""The multisample kernel's stamps give the bits of the paths they replaced.

``kernels.multisample`` draws an untextured, not per-pixel-lit triangle whose box (its part in a
tile) is up to STAMP_TRIANGLE_PIXELS in 2x8 stamps, each sample one pass over a stamp's pixels
in vector lanes (``_sample_stamps``).  Before the stamps, boxes up to SMALL_TRIANGLE_PIXELS went
pixel by pixel (``_small_triangle``, which still draws small Phong triangles) and larger ones
through 8x8 blocks (``_sample_blocks``, which still draws the rest).  The stamps copy the
arithmetic of the one that drew their size, so the images must not change by a bit.

The test renders a scene once to capture the kernel's arguments (setup rows, bins, the tiled
buffers), then replays the triangles tile by tile in a jitted loop like ``raster_tiles``, once
with the stamps and once with the old paths, and compares every colour and depth bit of every
sample.  Depth-tested meshes through each other make the order of writes matter.
"""

import numpy as np
import pytest
from numba import literally, njit

import raster
from kernels import key as K
from kernels import multisample as M
from kernels import raster as R
from kernels.layout import TILE
from raster import pipeline, shapes

W, H = 192, 128


@njit(error_model="numpy")
def _replay(key, stamps, tiles, tile_start, tile_tris, tiles_x, bbox, edge_ab, edge_c, zplane, inv_area, verts,
            flat_color, pos_window, attrs, width, color, depth, counts):
    """Every triangle of every tile, as raster_tiles hands it on, through the stamps or the old paths.

    ``counts`` gets how many (triangle, tile) pairs took the small, middle and block paths.
    """
    attr = np.zeros((3, R.ATTR_COLUMNS), dtype=np.float32)
    tex = np.zeros((3, 3), dtype=np.float32)
    w1 = np.empty(R.BLOCK_PIXELS, dtype=np.float32)
    w2 = np.empty(R.BLOCK_PIXELS, dtype=np.float32)
    pe = np.empty(R.PE_WIDTH, dtype=np.float64)
    pf = np.empty(R.PF_WIDTH, dtype=np.float32)
    cst = np.empty(M.STAMP, dtype=np.uint32)
    none2 = np.zeros((1, 1), dtype=np.float64)
    none1 = np.zeros(1, dtype=np.float64)
    cm = np.zeros((2, 1), dtype=np.int64)
    texels = np.zeros(1, dtype=np.uint32)
    levels = np.zeros((1, 1), dtype=np.int32)
    tparams = np.zeros(1, dtype=np.float32)
    env = np.zeros(4, dtype=np.float32)
    for tile in tiles:
        ty = tile // tiles_x
        tx = tile - ty * tiles_x
        ctile = color[ty, tx]
        dtile = depth[ty, tx]
        ox = tx * TILE
        oy = ty * TILE
        for n in range(tile_start[tile], tile_start[tile + 1]):
            t = tile_tris[n]
            x0 = max(bbox[t, 0] - ox, 0)
            y0 = max(bbox[t, 1] - oy, 0)
            x1 = min(bbox[t, 2] - ox, TILE - 1)
            y1 = min(bbox[t, 3] - oy, TILE - 1)
            a0 = np.int64(edge_ab[t, 0]) << 8
            b0 = np.int64(edge_ab[t, 1]) << 8
            a1 = np.int64(edge_ab[t, 2]) << 8
            b1 = np.int64(edge_ab[t, 3]) << 8
            a2 = np.int64(edge_ab[t, 4]) << 8
            b2 = np.int64(edge_ab[t, 5]) << 8
            c0 = edge_c[t, 0]
            c1 = edge_c[t, 1]
            c2 = edge_c[t, 2]
            v0 = verts[t, 0]
            v1 = verts[t, 1]
            v2 = verts[t, 2]
            R._gather_attributes(attrs, v0, v1, v2, 0, width, attr)
            q0 = np.float32(1.0)
            q1 = np.float32(1.0)
            q2 = np.float32(1.0)
            if key & K.PERSPECTIVE:
                q0 = np.float32(pos_window[v0, 3])
                q1 = np.float32(pos_window[v1, 3])
                q2 = np.float32(pos_window[v2, 3])
            la1, lb1, lc1, la2, lb2, lc2 = R._bary_planes(pos_window, v0, v1, v2, a1, b1, c1, a2, b2, c2,
                                                          inv_area[t])
            za = zplane[t, 0]
            zb = zplane[t, 1]
            zc = zplane[t, 2]
            flat = flat_color[t]
            box = (x1 - x0 + 1) * (y1 - y0 + 1)
            if box <= M.SMALL_TRIANGLE_PIXELS:
                counts[0] += 1
                if stamps:
                    M._sample_stamps(key, True, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2,
                                     b2, c2, za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, q1 - q0, q2 - q0, q1,
                                     q2, attr, flat, cst)
                else:
                    M._small_triangle(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2,
                                      c2, za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, q1 - q0, q2 - q0, q1, q2,
                                      attr, flat, 0, none2, none2, none1, cm, none1, none1, none1)
            elif box <= M.STAMP_TRIANGLE_PIXELS and stamps:
                counts[1] += 1
                M._sample_stamps(key, False, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2,
                                 b2, c2, za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, q1 - q0, q2 - q0, q1, q2,
                                 attr, flat, cst)
            else:
                counts[1 if box <= M.STAMP_TRIANGLE_PIXELS else 2] += 1
                M._sample_blocks(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                                 za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, q1 - q0, q2 - q0, q1, q2, attr, tex,
                                 flat, 0, none2, none2, none1, cm, texels, levels, tparams, env, True, w1, w2, pe,
                                 pf)


@njit
def _replay_literal(key, *args):
    """``_replay`` with the key as a compile-time constant, as the kernel has it."""
    _replay(literally(key), *args)


def _captured(scene, camera, samples):
    """The raster kernel's arguments for one frame of ``scene`` (every call of it)."""
    calls = []
    real = pipeline.raster_kernel.rasterize

    def capture(key, tiles, *args):
        calls.append((key, tiles.copy(), [a.copy() if isinstance(a, np.ndarray) else a for a in args]))
        return real(key, tiles, *args)

    pipeline.raster_kernel.rasterize = capture
    try:
        raster.render(scene, camera, W, H, background=(0.1, 0.2, 0.3, 1.0), samples=samples)
    finally:
        pipeline.raster_kernel.rasterize = real
    return calls


def _draw(calls, stamps):
    """The captured frame redrawn through ``_replay``: (colour, depth bits, path counts)."""
    counts = np.zeros(3, dtype=np.int64)
    color = depth = None
    for key, tiles, args in calls:
        (tile_start, tile_tris, tiles_x, bbox, edge_ab, edge_c, zplane, inv_area, verts, flat_color, _front,
         pos_window, attrs, width) = args[:14]
        clear_bits, clear_color, clear_depth, color0, depth0 = args[-5:]
        assert key & K.SAMPLES_MASK and not key & (K.TEXTURE | K.PHONG)
        if color is None:
            color, depth = color0.copy(), depth0.copy()
        if clear_bits & 1:
            color[...] = clear_color
        if clear_bits & 2:
            depth[...] = clear_depth
        _replay_literal(key, stamps, tiles, tile_start, tile_tris, tiles_x, bbox, edge_ab, edge_c, zplane,
                        inv_area, verts, flat_color, pos_window, attrs, width, color, depth, counts)
    return color, depth.view(np.uint32), counts


def _tori():
    """Two dense tori through each other, random vertex colours: boxes of a few pixels to a few dozen."""
    rng = np.random.default_rng(7)
    meshes = []
    for (rings, sides), shift, turn in (((60, 30), (0.0, 0.0, 0.0), 0.0), ((24, 12), (0.4, 0.1, 0.2), 1.2)):
        pos, tris, _ = shapes.torus(1.0, 0.4, rings, sides)
        c, s = np.cos(turn), np.sin(turn)
        pos = pos @ np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]]) + shift
        colors = np.concatenate([rng.uniform(0.0, 1.0, (len(pos), 3)), np.ones((len(pos), 1))], axis=1)
        meshes.append(raster.Mesh(pos, tris, colors=colors))
    camera = raster.Camera(raster.look_at((0.3, 2.2, 2.4), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
                           raster.perspective(50.0, W / H, 0.5, 20.0))
    return raster.Scene(meshes, lit=False), camera


def _window_grid(cell, z, rng):
    """A grid of cells ``cell`` pixels wide over the frame in window coordinates, its vertices moved by
    multiples of 1/16 pixel (so that many edges pass exactly through samples, where the fill rule
    decides), at random depths around ``z``, with random colours."""
    nx, ny = int(W / cell) + 2, int(H / cell) + 2
    gx, gy = np.meshgrid(np.arange(nx) * cell - cell / 2, np.arange(ny) * cell - cell / 2)
    pos = np.column_stack([gx.ravel(), gy.ravel()]) + rng.integers(-4, 5, (nx * ny, 2)) / 16.0
    pos = np.column_stack([pos, z + rng.uniform(-0.2, 0.2, nx * ny)])
    k = np.arange(nx * ny).reshape(ny, nx)[:-1, :-1].ravel()
    tris = np.concatenate([np.column_stack([k, k + 1, k + nx + 1]), np.column_stack([k, k + nx + 1, k + nx])])
    colors = np.concatenate([rng.uniform(0.0, 1.0, (len(pos), 3)), np.ones((len(pos), 1))], axis=1)
    return raster.Mesh(pos, tris, colors=colors)


def _grids():
    """Grids of 2.5, 7 and 19-pixel cells through each other: all three paths, exact ties at samples."""
    rng = np.random.default_rng(11)
    meshes = [_window_grid(cell, z, rng) for cell, z in ((2.5, 0.0), (7.0, 0.1), (19.0, -0.1))]
    return raster.Scene(meshes, lit=False), raster.Camera(np.eye(4), raster.ortho(0, W, 0, H, -1, 1))


@pytest.mark.parametrize("samples", [4, 8, 16])
@pytest.mark.parametrize("make_scene", [_tori, _grids], ids=["tori", "grids"])
def test_stamps_give_the_old_paths_bits(make_scene, samples):
    scene, camera = make_scene()
    calls = _captured(scene, camera, samples)
    new_color, new_depth, counts = _draw(calls, True)
    old_color, old_depth, old_counts = _draw(calls, False)
    np.testing.assert_array_equal(counts, old_counts)
    assert counts.min() > 50, counts  # every path drew many triangles
    assert (new_depth != np.float32(1.0).view(np.uint32)).mean() > 0.3  # the tori cover much of the frame
    np.testing.assert_array_equal(new_color, old_color)
    np.testing.assert_array_equal(new_depth, old_depth)
    # The replay is the kernel's own frame.
    key, tiles, args = calls[-1]
    color, depth = args[-2].copy(), args[-1].copy()
    R.rasterize(key, tiles, *args[:-2], color, depth)
    np.testing.assert_array_equal(color, new_color)
    np.testing.assert_array_equal(depth.view(np.uint32), new_depth)
