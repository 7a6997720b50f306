"""The front end's pieces on their own: dense setup rows per chunk, one-pass binning, index types, bad input.

Setup keeps a row only for a triangle that may cover a pixel centre, densely
per chunk of triangles, and counts the tiles each row touches; binning lists
row numbers per tile in submission order.  These tests rebuild what that
must give from first principles (NumPy on the same snapped coordinates) and
compare, with chunks small enough that a batch has many of them.
"""

import numpy as np
import pytest

from kernels import key as K
from kernels.layout import TILE
from kernels.setup import COVER_TEST_PIXELS, HALF, ONE, SUBPIXEL_BITS
from raster import pipeline, shapes, transform
from raster.framebuffer import Framebuffer
from raster.state import DrawState


def _soup(n, seed, size=0.08):
    """n separate triangles (vertices 3k..3k+2 belong to triangle k) in NDC, some tiny, some large."""
    rng = np.random.default_rng(seed)
    centres = rng.uniform(-1.1, 1.1, (n, 1, 2))
    scale = size * rng.choice([0.02, 0.2, 1.0, 6.0], size=(n, 1, 1), p=[0.4, 0.3, 0.25, 0.05])
    xy = (centres + scale * rng.normal(size=(n, 3, 2))).reshape(-1, 2)
    z = rng.uniform(-0.9, 0.9, (3 * n, 1))
    pos = np.concatenate([xy, z, np.ones((3 * n, 1))], axis=1)
    tris = np.arange(3 * n, dtype=np.int64).reshape(n, 3)
    return pos, tris


def _expected(pos_window, tris, rect, cull, front_ccw):
    """(triangle numbers that get a row, in order; their pixel boxes), from the snapped vertices."""
    fixed = np.floor(pos_window[:, :2] * ONE + 0.5).astype(np.int64)
    x, y = fixed[tris, 0], fixed[tris, 1]
    bx0 = np.maximum((x.min(axis=1) - HALF + ONE - 1) >> SUBPIXEL_BITS, rect[0])
    by0 = np.maximum((y.min(axis=1) - HALF + ONE - 1) >> SUBPIXEL_BITS, rect[1])
    bx1 = np.minimum((x.max(axis=1) - HALF) >> SUBPIXEL_BITS, rect[2] - 1)
    by1 = np.minimum((y.max(axis=1) - HALF) >> SUBPIXEL_BITS, rect[3] - 1)
    area = (x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0])
    front = (area > 0) == front_ccw
    keep = (bx0 <= bx1) & (by0 <= by1) & (area != 0)
    if cull == "back":
        keep &= front
    elif cull == "front":
        keep &= ~front
    # A box of a few pixels with no pixel centre inside the triangle gets no row either.
    small = keep & ((bx1 - bx0 + 1) * (by1 - by0 + 1) <= COVER_TEST_PIXELS)
    for t in np.flatnonzero(small):
        keep[t] = _covers_a_centre(x[t], y[t], bx0[t], by0[t], bx1[t], by1[t])
    idx = np.flatnonzero(keep)
    return idx, np.stack([bx0, by0, bx1, by1], axis=1)[idx]


def _covers_a_centre(x, y, bx0, by0, bx1, by1):
    """Whether a pixel centre of the box is inside the triangle (fixed point), by GL's fill rule.

    A centre exactly on an edge counts for the left and bottom edges of the
    counter-clockwise triangle only (kernels.setup's convention).
    """
    if (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]) < 0:
        x, y = x[[0, 2, 1]], y[[0, 2, 1]]
    for py in range(by0, by1 + 1):
        for px in range(bx0, bx1 + 1):
            cx, cy = px * ONE + HALF, py * ONE + HALF
            inside = True
            for k in range(3):
                xa, ya, xb, yb = x[k], y[k], x[(k + 1) % 3], y[(k + 1) % 3]
                e = (xb - xa) * (cy - ya) - (yb - ya) * (cx - xa)  # > 0: left of a->b, inside
                owns = (yb - ya) < 0 or ((yb - ya) == 0 and (xb - xa) > 0)
                inside &= e > 0 or (e == 0 and owns)
            if inside:
                return True
    return False


@pytest.mark.parametrize("cull", [None, "back", "front"])
def test_rows_dense_per_chunk_and_bins_in_submission_order(monkeypatch, cull):
    monkeypatch.setattr(pipeline, "SETUP_CHUNK_TRIANGLES", 64)  # many chunks of a few hundred triangles
    n = 6000
    pos, tris = _soup(n, seed=3)
    fb = Framebuffer(200, 150)
    state = DrawState(viewport=(0, 0, 200, 150), cull_face=cull)
    rect = pipeline.draw_rect(fb, state)
    vertices = pipeline.transform_vertices(pos, state)
    tris, provoking, skip, vertices, _ = pipeline.clip_stage(tris, pos, state, vertices,
                                                             np.zeros((len(pos), 4), np.float32))
    shading = pipeline.Shading(np.zeros((len(pos), 4), np.float32), 4, False, False, *pipeline._NO_LIGHTS)
    tiles = fb.tiles_x * fb.tiles_y
    s = pipeline.setup_triangles(tris, provoking, skip, vertices, shading, rect, state, fb.tiles_x, tiles)
    chunks = len(s.chunk_rows)
    assert chunks == pipeline.SETUP_CHUNKS

    want, want_box = _expected(vertices.pos_window, tris, rect, cull, True)
    # Every chunk's rows are dense from its first triangle's number; together, the survivors in order.
    rows = np.concatenate([np.arange(n * c // chunks, n * c // chunks + s.chunk_rows[c]) for c in range(chunks)])
    got = s.verts[rows].min(axis=1) // 3  # triangle k owns vertices 3k..3k+2
    np.testing.assert_array_equal(got, want)
    np.testing.assert_array_equal(s.bbox[rows], want_box)
    # Counter-clockwise (positive area) rows, and the facing they came with.
    fixed = vertices.xy_fixed.astype(np.int64)
    v = s.verts[rows]
    x, y = fixed[v, 0], fixed[v, 1]
    assert np.all((x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0]) > 0)

    tile_start, tile_tris = pipeline.bin_rows(s, fb.tiles_x)
    row_of = {int(r): i for i, r in enumerate(rows)}
    for k in range(tiles):
        ty, tx = divmod(k, fb.tiles_x)
        touches = ((want_box[:, 0] // TILE <= tx) & (want_box[:, 2] // TILE >= tx)
                   & (want_box[:, 1] // TILE <= ty) & (want_box[:, 3] // TILE >= ty))
        listed = [row_of[int(r)] for r in tile_tris[tile_start[k]:tile_start[k + 1]]]
        assert listed == list(np.flatnonzero(touches)), f"tile {k}"


def test_one_chunk_or_many_draw_the_same_image(monkeypatch):
    pos, tris = _soup(3000, seed=5, size=0.3)
    colors = np.random.default_rng(1).random((len(pos), 4)).astype(np.float32)
    fb = Framebuffer(300, 260)
    img = {}
    for chunk in (64, 100_000):
        monkeypatch.setattr(pipeline, "SETUP_CHUNK_TRIANGLES", chunk)
        fb.clear(color=(0, 0, 0, 1), depth=1.0)
        pipeline.draw(fb, DrawState(viewport=(0, 0, 300, 260), depth_test=True), pos, tris, colors)
        img[chunk] = fb.read_color()
    # One chunk or many: the same picture (submission order kept across chunks).
    np.testing.assert_array_equal(img[64], img[100_000])
    assert img[64].any()


@pytest.mark.parametrize("near_far", [(0.5, 20.0), (2.9, 3.6)], ids=["inside", "far-clipped"])
@pytest.mark.parametrize("shade_model", ["smooth", "flat"])
def test_index_types_draw_the_same_image(near_far, shade_model):
    pos, tris, normals = shapes.torus_with_triangles(4000, 1.0, 0.4)
    pos = np.concatenate([pos, np.ones((len(pos), 1))], axis=1)
    colors = shapes.normal_colors(normals)
    state = DrawState(eye_from_object=transform.look_at((0.0, 1.6, 3.2), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
                      clip_from_eye=transform.perspective(45.0, 96 / 80, *near_far), viewport=(0, 0, 96, 80),
                      depth_test=True, shade_model=shade_model)
    fb = Framebuffer(96, 80)
    wide = np.zeros((len(tris), 6), np.int64)
    wide[:, ::2] = tris
    images = []
    # Kernels take int32, uint32 and int64 as they are; others, and a non-contiguous view, are converted.
    for t in (tris.astype(np.int64), tris.astype(np.int32), tris.astype(np.uint32), tris.astype(np.uint16),
              tris.astype(np.int16), wide[:, ::2]):
        fb.clear(color=(0.1, 0.1, 0.1, 1.0), depth=1.0)
        pipeline.draw(fb, state, pos, t, colors)
        images.append(fb.read_color())
    assert (images[0] != images[0][0, 0]).any(axis=2).mean() > 0.2
    for img in images[1:]:
        np.testing.assert_array_equal(img, images[0])


@pytest.mark.parametrize("dtype", [np.int64, np.int32, np.uint32, np.uint16])
@pytest.mark.parametrize("viewport", [(0, 0, 16, 16), (0, 0, 0, 0)], ids=["drawn", "empty viewport"])
def test_an_index_out_of_range_names_its_row(dtype, viewport):
    pos = np.array([[0, 0, 0, 1], [1, 0, 0, 1], [0, 1, 0, 1.0]])
    tris = np.array([[0, 1, 2], [2, 1, 0], [0, 1, 7], [0, 1, 2]], dtype=dtype)
    fb = Framebuffer(16, 16)
    with pytest.raises(ValueError, match=r"triangles row 2 has an index outside \[0, 3\)"):
        pipeline.draw(fb, DrawState(viewport=viewport), pos, tris)
    if np.dtype(dtype).kind == "i":
        tris[2, 2] = -1
        with pytest.raises(ValueError, match="triangles row 2"):
            pipeline.draw(fb, DrawState(viewport=viewport), pos, tris)
    assert not fb.read_color().any()  # nothing drawn before the error


def test_a_non_finite_vertex_drops_its_triangles_only():
    pos, tris = _soup(50, seed=9, size=0.4)
    colors = np.random.default_rng(2).random((len(pos), 4)).astype(np.float32)
    fb = Framebuffer(64, 64)
    state = DrawState(viewport=(0, 0, 64, 64), depth_test=True)
    bad = pos.copy()
    bad[3 * 7 + 1, 0] = np.nan
    bad[3 * 20, 3] = np.inf
    fb.clear(color=(0, 0, 0, 1), depth=1.0)
    pipeline.draw(fb, state, bad, tris, colors)
    got = fb.read_color()
    fb.clear(color=(0, 0, 0, 1), depth=1.0)
    pipeline.draw(fb, state, pos, np.delete(tris, [7, 20], axis=0), colors)
    np.testing.assert_array_equal(got, fb.read_color())


@pytest.mark.parametrize("bits, needed", [(K.INTERP_COLOR, False), (K.PHONG, False), (K.PHONG | K.TEXTURE, False),
                                          (0, True), (K.TEXTURE, True), (K.DEPTH_TEST, True)])
def test_flat_colour_is_set_up_for_the_keys_that_read_it(bits, needed):
    assert pipeline.flat_color_needed(bits) is needed


def test_edge_rows_follow_the_fill_rule_on_far_and_axis_aligned_edges():
    """Each row's edges A, B, C (and box, area, vertex order) against first principles, in Python integers.

    The vertices lie on a coarse grid (many horizontal and vertical edges, the
    fill rule's cases), a little off it, or as far from the window as the
    guard band lets them be (2**16 pixels), where A and B have 26 bits.
    """
    from kernels import setup as setup_kernel

    rng = np.random.default_rng(11)
    v = 3000
    xy = (rng.integers(-3, 12, (v, 2)) * 64 * ONE // 8).astype(np.int32)  # steps of 8 pixels, window 64x64
    xy[rng.random(v) < 0.1] += rng.integers(-ONE, ONE, (2,)).astype(np.int32)  # off the grid
    far = rng.random(v) < 0.15
    xy[far] = rng.choice([-(2**24) + 1, 2**24 - 1, -(2**23), 2**23 + 77], (far.sum(), 2))
    pos = np.zeros((v, 4))
    pos[:, :2] = xy / ONE
    pos[:, 3] = 1.0
    n = 20000
    tris = rng.integers(0, v, (n, 3)).astype(np.int64)
    chunks = 4
    tiles_x, tiles = 1, 1
    out = dict(chunk_rows=np.zeros(chunks, np.int64), tile_counts=np.zeros((chunks, tiles), np.int64),
               front=np.zeros(n, np.uint8), bbox=np.zeros((n, 4), np.int32), edge_ab=np.zeros((n, 6), np.int32),
               edge_c=np.zeros((n, 3), np.int64), zplane=np.zeros((n, 3)), inv_area=np.zeros(n),
               verts=np.zeros((n, 3), np.int32), flat_color=np.zeros(n, np.uint32))
    rect = np.array([0, 0, 64, 64], np.int64)
    setup_kernel.setup(tris, tris[:, 0].copy(), np.zeros(n, np.uint8), xy, pos, np.zeros((v, 4), np.float32),
                       False, False, rect, 0, setup_kernel.CULL_NONE, True, False, tiles_x, *out.values())
    checked = 0
    for c in range(chunks):
        lo = n * c // chunks
        for r in range(lo, lo + int(out["chunk_rows"][c])):
            p = [(int(xy[i, 0]), int(xy[i, 1])) for i in out["verts"][r]]
            area = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1])
            assert area > 0  # counter-clockwise
            assert out["inv_area"][r] == 1.0 / area
            for k in range(3):
                (xa, ya), (xb, yb) = p[(k + 1) % 3], p[(k + 2) % 3]
                a, b = ya - yb, xb - xa
                owns = yb - ya < 0 or (yb == ya and xb - xa > 0)
                want = -(a * xa + b * ya) + (a + b) * HALF - (0 if owns else 1)
                assert (int(out["edge_ab"][r, 2 * k]), int(out["edge_ab"][r, 2 * k + 1])) == (a, b), (r, k)
                assert int(out["edge_c"][r, k]) == want, (r, k)
            x, y = [q[0] for q in p], [q[1] for q in p]
            box = [max((min(x) - HALF + ONE - 1) >> SUBPIXEL_BITS, 0), max((min(y) - HALF + ONE - 1) >> SUBPIXEL_BITS, 0),
                   min((max(x) - HALF) >> SUBPIXEL_BITS, 63), min((max(y) - HALF) >> SUBPIXEL_BITS, 63)]
            assert list(out["bbox"][r]) == box, r
            checked += 1
    owned = sum(int(out["chunk_rows"][c]) for c in range(chunks))
    assert checked == owned > 2000
    assert out["tile_counts"].sum() == owned
    # The kernel reads its inputs as flat rows of 3, 2 and 4 entries: other widths are refused, not misread.
    with pytest.raises(ValueError, match=r"pos_window \(V, 4\)"):
        setup_kernel.setup(tris, tris[:, 0].copy(), np.zeros(n, np.uint8), xy, pos[:, :3].copy(),
                           np.zeros((v, 4), np.float32), False, False, rect, 0, setup_kernel.CULL_NONE, True, False,
                           tiles_x, *out.values())


def test_setup_blocks_all_kept_all_dropped_and_partial_give_the_rows_in_order():
    """Setup works BLOCK triangles at a time: a block it keeps whole, one it drops whole (outside the
    rect, no area, no centre covered, skipped with an index that must not be read), one of each in turn,
    and a last block cut short, in one chunk and in chunks that start inside blocks: the rows are those
    first principles give, dense and in submission order, and the tiles counted are theirs."""
    from kernels import setup as setup_kernel

    block = setup_kernel.BLOCK
    rng = np.random.default_rng(21)

    def triangles(kind, n):
        """n triangles (3 vertices each) in window coordinates of a 64x64 rect: 'kept' or 'dropped'."""
        c = rng.uniform(8, 56, (n, 1, 2))
        if kind == "kept":  # a few pixels wide, either winding
            kept = c + np.array([[-5.0, -4.0], [6.0, -3.0], [0.0, 6.0]]) + rng.uniform(-1, 1, (n, 3, 2))
            flip = rng.random(n) < 0.5
            kept[flip] = kept[flip][:, ::-1]
            return kept
        way = np.arange(n) % 3
        out = c + rng.uniform(-6, 6, (n, 3, 2))
        out[way == 0] += 200.0  # outside the rect
        out[way == 1, 2] = out[way == 1, 0]  # no area
        # inside one pixel, away from its centre: covers no centre
        out[way == 2] = np.floor(c[way == 2]) + np.array([[0.05, 0.05], [0.3, 0.05], [0.05, 0.3]])
        return out

    parts = [triangles("kept", block), triangles("dropped", block)]
    both = np.empty((block, 3, 2))
    both[0::2], both[1::2] = triangles("kept", block // 2), triangles("dropped", block // 2)
    parts.append(both)
    tail = block // 2 + 5
    parts.append(np.where(rng.random((tail, 1, 1)) < 0.5, triangles("kept", tail), triangles("dropped", tail)))
    xy_window = np.concatenate(parts)
    n = len(xy_window)
    pos = np.zeros((3 * n, 4))
    pos[:, :2] = xy_window.reshape(-1, 2)
    pos[:, 2] = rng.uniform(0, 1, 3 * n)
    pos[:, 3] = 1.0
    xy = np.empty((3 * n, 2), np.int32)
    setup_kernel.snap(pos, xy)
    tris = np.arange(3 * n, dtype=np.int64).reshape(n, 3)
    skip = np.zeros(n, np.uint8)
    skipped = np.r_[block + 3:block + 9, 2 * block + 1:3 * block:8]  # in the dropped block and the mixed one
    skip[skipped] = 1
    given = tris.copy()
    given[skipped] = 10**9  # a skipped triangle's indices are never read
    rect = np.array([0, 0, 64, 64], np.int64)
    want, want_box = _expected(pos, tris, rect, None, True)
    want_rows = np.flatnonzero(~np.isin(want, skipped))
    want, want_box = want[want_rows], want_box[want_rows]
    assert block <= len(want) < n - block  # the dropped block dropped, the kept one kept
    assert set(range(block)) <= set(want) and not set(range(block, 2 * block)) & set(want)
    tiles_x = 2
    for chunks in (1, 3):
        out = dict(chunk_rows=np.zeros(chunks, np.int64), tile_counts=np.zeros((chunks, 4), np.int64),
                   front=np.zeros(n, np.uint8), bbox=np.zeros((n, 4), np.int32), edge_ab=np.zeros((n, 6), np.int32),
                   edge_c=np.zeros((n, 3), np.int64), zplane=np.zeros((n, 3)), inv_area=np.zeros(n),
                   verts=np.zeros((n, 3), np.int32), flat_color=np.zeros(n, np.uint32))
        setup_kernel.setup(given, given[:, 0].copy(), skip, xy, pos, np.zeros((3 * n, 4), np.float32), False, False,
                           rect, 0, setup_kernel.CULL_NONE, True, False, tiles_x, *out.values())
        rows = np.concatenate([np.arange(n * c // chunks, n * c // chunks + out["chunk_rows"][c])
                               for c in range(chunks)])
        np.testing.assert_array_equal(out["verts"][rows].min(axis=1) // 3, want)
        np.testing.assert_array_equal(out["bbox"][rows], want_box)
        tile = (want_box[:, 1] // TILE) * tiles_x + want_box[:, 0] // TILE  # boxes of a few pixels: mostly one tile
        one = (want_box[:, 0] // TILE == want_box[:, 2] // TILE) & (want_box[:, 1] // TILE == want_box[:, 3] // TILE)
        assert one.all()
        np.testing.assert_array_equal(out["tile_counts"].sum(axis=0), np.bincount(tile, minlength=4))
    # No vertex at all: every triangle is skipped, and none gets a row.
    out["chunk_rows"][:] = 7
    setup_kernel.setup(given, given[:, 0].copy(), np.ones(n, np.uint8), np.zeros((0, 2), np.int32), np.zeros((0, 4)),
                       np.zeros((0, 4), np.float32), False, False, rect, 0, setup_kernel.CULL_NONE, True, False,
                       tiles_x, *out.values())
    assert not out["chunk_rows"].any() and not out["tile_counts"].any()
