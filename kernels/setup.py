"""Triangle setup: fixed point, facing and culling, edge functions, planes.

Takes window positions (V, 4) float64 ``(x, y, z, 1/w)`` and their x, y
snapped once per vertex (``snap``), triangles (T, 3)
(any integer type), per-triangle provoking vertices and a skip flag; gives a
row per triangle that may cover a pixel, of the arrays in ``Setup`` (see
``raster.pipeline``), everything the raster kernel evaluates, so it never
rediscovers geometry, and per chunk of triangles the counts binning needs.

Conventions fixed here:

- Window coordinates snap to fixed point with ``SUBPIXEL_BITS = 8`` (1/256
  pixel), rounding to nearest.  The guard band keeps |x|, |y| below 2**16
  pixels, so fixed coordinates fit 25 bits, edge coefficients 26 and an edge
  value at a pixel 50: exact in int64 (and even in float64).
- Pixel centres are at half-integers: pixel (x, y) is sampled at fixed
  ``(256 x + 128, 256 y + 128)``.  The window origin is bottom-left (GL).
- Each triangle is put in counter-clockwise order (positive area, y up), so
  the inside is where all three edge functions are >= 0.
- Fill convention, llvmpipe's (measured, tests/data/mesa_tolerance.md): a
  centre exactly on an edge belongs to the triangle if the edge's inward
  normal (A, B) has A > 0, or A == 0 and B > 0: left edges and bottom edges
  in GL's y-up window (D3D's top-left rule read in y-down rows).  In
  counter-clockwise order a left edge runs downward (dy < 0) and a bottom
  edge rightward (dy == 0, dx > 0).  Other edges have their constant lowered
  by one, which turns ``>= 0`` into ``> 0`` on them.  Two triangles sharing
  an edge see it with opposite directions, so exactly one owns it.
"""

import numpy as np
from numba import njit, prange

from .binning import chunk_start, count_tiles

SUBPIXEL_BITS = 8
ONE = 1 << SUBPIXEL_BITS
HALF = ONE >> 1

CULL_NONE, CULL_BACK, CULL_FRONT, CULL_BOTH = 0, 1, 2, 3


# A snapped coordinate this large is no position (window coordinates stay within +-2**16 pixels,
# +-2**24 in fixed point): what a NaN, infinite or far-off window coordinate snaps to.
FIXED_LIMIT = 1 << 30


@njit(forceinline=True, error_model="numpy")
def snap_to_fixed(v):
    """Window coordinate to fixed point, rounding to nearest; FIXED_LIMIT for one that is no position."""
    s = v * ONE + 0.5
    if not abs(s) < FIXED_LIMIT:
        return np.int32(FIXED_LIMIT)
    return np.int32(np.floor(s))


@njit(cache=True, parallel=True, error_model="numpy")
def snap(pos_window, xy_fixed):
    """``xy_fixed`` (V, 2) int32: the window x, y of every vertex in fixed point, once per vertex.

    A vertex is shared by about six triangles of a mesh; snapping it once
    rather than in each of them, and reading 8 bytes a vertex in setup
    instead of 16, is a good part of setup's time.  The vertex stage snaps
    as it makes window positions (``kernels.vertex.transform``); this is for
    positions moved afterwards (supersampling's offsets).
    """
    for i in prange(pos_window.shape[0]):
        xy_fixed[i, 0] = snap_to_fixed(pos_window[i, 0])
        xy_fixed[i, 1] = snap_to_fixed(pos_window[i, 1])


@njit(forceinline=True, error_model="numpy")
def _edge_coefficients(xa, ya, xb, yb):
    """Edge a->b as E = A X + B Y + C over fixed-point X, Y: (A, B, C at the centre of pixel (0, 0)).

    The third value is A 128 + B 128 + C, lowered by one on edges that do
    not own the centres on them (the fill rule above), so that the edge at
    pixel (x, y) is ``256 A x + 256 B y + C0`` and the centre is inside
    where that is >= 0.
    """
    a = ya - yb
    b = xb - xa
    c = -(a * xa + b * ya) + (a + b) * HALF
    # The edge owns its centres if dy = yb - ya < 0, or dy == 0 and dx = xb - xa > 0: if
    # dy 2**32 - dx < 0, since |dx| < 2**31 (coordinates below FIXED_LIMIT = 2**30); its sign bit
    # is then -1 (>> 63), which cancels the lowering by one.  Arithmetic, fewer instructions than the tests.
    c += -1 - ((((yb - ya) << 32) - b) >> 63)
    return a, b, c


@njit(forceinline=True, error_model="numpy")
def _pair(lo, hi):
    """Two int32 values (given wider) as the int64 whose bytes they are side by side: ``lo`` first (little-endian).

    One store of it writes two int32 columns of a row (through an int64 view of
    the row array): LLVM does not merge the two stores itself.
    """
    return (lo & 0xFFFFFFFF) | (hi << 32)


@njit(forceinline=True, error_model="numpy")
def _unpair(v):
    """The two int32 values (as int64) whose bytes make the int64 ``v``: low half first (``_pair``'s inverse)."""
    return (v << 32) >> 32, v >> 32


@njit(forceinline=True, error_model="numpy")
def _store_edge(a, b, c, edge_ab, edge_c, t3, k):
    """Edge k of the row whose entries start at ``t3`` (three a row, ``_edge_coefficients``): ``edge_ab``
    keeps A and B (26 bits: int32, the pair written as one int64 of an int64 view, ``_pair``), ``edge_c``
    the value at the centre of pixel (0, 0) (50 bits at a pixel: int64)."""
    edge_ab[t3 + np.uint64(k)] = _pair(a, b)
    edge_c[t3 + np.uint64(k)] = c


# A box of at most this many pixels is tested at its pixel centres in setup, and a triangle
# that covers none of them gets no row: 59 % of the rows the 1M torus at 512x512 had reached the
# raster kernel (and binning) for nothing, their one or two box pixels outside the triangle.
COVER_TEST_PIXELS = 4


@njit(forceinline=True, error_model="numpy")
def _select(mask, if_set, if_clear):
    """``if_set`` where ``mask`` is all ones, ``if_clear`` where it is 0: a choice LLVM cannot turn into a branch."""
    return (if_set & mask) | (if_clear & ~mask)


@njit(forceinline=True, error_model="numpy")
def _covers_a_centre(a0, b0, c0, a1, b1, c1, a2, b2, c2, bx0, by0, bx1, by1):
    """Whether a pixel centre of the box (at most ``COVER_TEST_PIXELS``) is inside all three edges.

    The raster kernel's own test (kernels.raster: all three edges >= 0 at
    the centre, in exact integers), so a triangle that fails here would
    have drawn nothing.  Without a branch: such a box is a row or a column
    of up to four pixels or a 2x2 square, so from its corner pixel, with
    the edge's steps sx = 256 A, sy = 256 B per pixel, its other pixels are
    s1, s2 and s1 + s2 away, where s1 = sx (a row or the square) or sy (a
    column) and s2 = sy (the square) or 2 s1; pixels past the box's last
    count as outside.  A centre is inside where the OR of its three edge
    values is >= 0, so some centre is where the AND of the four ORs is.
    It replaces a loop over the box with an early exit, whose branches went
    either way with no pattern a predictor finds (1M torus at 1920x1080:
    73 % of the triangles have such boxes, 28 % of those cover no centre).
    """
    w = bx1 - bx0 + 1
    h = by1 - by0 + 1
    square = -np.int64((w == 2) & (h == 2))
    along_x = -np.int64(h == 1) | square
    last = w * h - 1
    x = bx0 << SUBPIXEL_BITS
    y = by0 << SUBPIXEL_BITS
    e0 = a0 * x + b0 * y + c0
    e1 = a1 * x + b1 * y + c1
    e2 = a2 * x + b2 * y + c2
    s10 = _select(along_x, a0 << SUBPIXEL_BITS, b0 << SUBPIXEL_BITS)
    s11 = _select(along_x, a1 << SUBPIXEL_BITS, b1 << SUBPIXEL_BITS)
    s12 = _select(along_x, a2 << SUBPIXEL_BITS, b2 << SUBPIXEL_BITS)
    s20 = _select(square, b0 << SUBPIXEL_BITS, s10 << 1)
    s21 = _select(square, b1 << SUBPIXEL_BITS, s11 << 1)
    s22 = _select(square, b2 << SUBPIXEL_BITS, s12 << 1)
    p0 = e0 | e1 | e2
    p1 = (e0 + s10) | (e1 + s11) | (e2 + s12) | -np.int64(last < 1)
    p2 = (e0 + s20) | (e1 + s21) | (e2 + s22) | -np.int64(last < 2)
    p3 = (e0 + s10 + s20) | (e1 + s11 + s21) | (e2 + s12 + s22) | -np.int64(last < 3)
    return (p0 & p1 & p2 & p3) >= 0


@njit(forceinline=True, error_model="numpy")
def _plane(v0, v1, v2, x0, y0, x1, y1, x2, y2, inv_area, out, t3):
    """Plane v(x, y) = a x + b y + c through three values at pixel-space points: a, b, c from ``out[t3]`` on.

    Stored for evaluation at integer pixel coordinates (the centre offset is
    folded into c).  float64 so that extreme depth ranges keep what float32
    storage allows.
    """
    d1 = v1 - v0
    d2 = v2 - v0
    a = (d1 * (y2 - y0) - d2 * (y1 - y0)) * inv_area
    b = (d2 * (x1 - x0) - d1 * (x2 - x0)) * inv_area
    out[t3] = a
    out[t3 + np.uint64(1)] = b
    out[t3 + np.uint64(2)] = v0 - a * (x0 - 0.5) - b * (y0 - 0.5)


@njit(forceinline=True, error_model="numpy")
def _flat_color(attrs, p, off, width, secondary):
    """The packed colour of vertex p's side starting at column ``off`` (plus its specular rgb if ``secondary``)."""
    packed = np.uint32(0)
    for c in range(min(width, 4)):
        v = attrs[p, off + c]
        if secondary and c < 3:
            v += attrs[p, off + 4 + c]
        packed |= np.uint32(np.floor(min(max(v, 0.0), 1.0) * 255.0 + 0.5)) << np.uint32(8 * c)
    return packed


@njit(error_model="numpy")
def _setup_chunk(triangles, provoking, skip, xy_fixed, pos_window, attrs, two_side, secondary, rect, reach, cull,
                 front_ccw, flat, tiles_x, counts, front, bbox, edge_ab, edge_c, zplane, inv_area, verts, flat_color):
    """One chunk's triangles into dense rows from row 0 of the (sliced) outputs; returns how many.

    A function of its own, called once per chunk on slices, so that every
    index is counted from 0: LLVM then knows no index is negative and drops
    the wraparound of each array access (the loop over ``range(lo, hi)`` of
    the whole arrays took 1.7 times as long).  The arrays are ``setup``'s
    flat views: ``triangles`` three entries a triangle, ``xy_fixed`` one
    int64 a vertex, ``pos_window`` four entries a vertex, ``bbox`` two int64
    a row, ``edge_ab``, ``edge_c``, ``zplane`` and ``verts`` three.
    """
    counts[:] = 0
    r = np.uint64(0)  # unsigned, as the vertex indices: no code at each store for an index counting from the end
    r2 = np.uint64(0)  # 2 r: the row's first entry in ``bbox``
    r3 = np.uint64(0)  # 3 r: in ``verts``, ``edge_ab``, ``edge_c`` and ``zplane``
    # Loop invariants read once: LLVM reloads rect each time (a store to the rows might change it).
    lo_bias = ONE - 1 - HALF - reach
    hi_bias = reach - HALF
    rx0, ry0, rx1, ry1 = np.int64(rect[0]), np.int64(rect[1]), np.int64(rect[2]) - 1, np.int64(rect[3]) - 1
    for t in range(skip.shape[0]):
        t3 = np.uint64(3 * t)
        if skip[t]:
            continue
        # Unsigned, for the indices were checked (kernels.vertex.classify): no code at each
        # gather for a negative index counting from the end (5 % of setup's time).
        i0 = np.uint64(triangles[t3])
        i1 = np.uint64(triangles[t3 + np.uint64(1)])
        i2 = np.uint64(triangles[t3 + np.uint64(2)])
        x0, y0 = _unpair(xy_fixed[i0])
        x1, y1 = _unpair(xy_fixed[i1])
        x2, y2 = _unpair(xy_fixed[i2])
        x_max = max(x0, x1, x2)
        y_max = max(y0, y1, y2)
        if max(x_max, y_max) >= FIXED_LIMIT:
            continue  # a window position that is none (not finite)
        # Pixels whose centres (or samples, within reach of them) may be inside:
        # ceil((min - 128 - reach) / 256) .. floor((max - 128 + reach) / 256).
        bx0 = max((min(x0, x1, x2) + lo_bias) >> SUBPIXEL_BITS, rx0)
        by0 = max((min(y0, y1, y2) + lo_bias) >> SUBPIXEL_BITS, ry0)
        bx1 = min((x_max + hi_bias) >> SUBPIXEL_BITS, rx1)
        by1 = min((y_max + hi_bias) >> SUBPIXEL_BITS, ry1)
        if bx0 > bx1 or by0 > by1:
            continue  # no pixel centre in reach: most triangles of a dense mesh end here
        area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
        if area == 0:
            continue
        is_front = (area > 0) == front_ccw
        if cull == CULL_BOTH or (cull == CULL_BACK and not is_front) or (cull == CULL_FRONT and is_front):
            continue
        if area < 0:  # make it counter-clockwise; attributes follow the vertices
            i1, i2 = i2, i1
            x1, x2 = x2, x1
            y1, y2 = y2, y1
            area = -area
        a0, b0, c0 = _edge_coefficients(x1, y1, x2, y2)  # opposite vertex 0: lambda_0
        a1, b1, c1 = _edge_coefficients(x2, y2, x0, y0)  # opposite vertex 1: lambda_1
        a2, b2, c2 = _edge_coefficients(x0, y0, x1, y1)  # opposite vertex 2: lambda_2
        # A small box whose centres the triangle misses gets no row, but without a branch: the
        # row is written anyway and r advances only if kept.  A branch here was mispredicted
        # often enough to cost more than writing the row (docs/benchmarks.md, session 5).
        # With samples off the centre (reach) every row is kept: the test is skipped, a branch the
        # same way for the whole draw.
        keep = np.int64(1)
        if reach == 0:
            keep = np.int64(((bx1 - bx0 + 1) * (by1 - by0 + 1) > COVER_TEST_PIXELS)
                            | _covers_a_centre(a0, b0, c0, a1, b1, c1, a2, b2, c2, bx0, by0, bx1, by1))
        front[r] = is_front
        bbox[r2] = _pair(bx0, by0)
        bbox[r2 + np.uint64(1)] = _pair(bx1, by1)
        count_tiles(bx0, by0, bx1, by1, tiles_x, counts, keep)
        verts[r3] = i0
        verts[r3 + np.uint64(1)] = i1
        verts[r3 + np.uint64(2)] = i2
        _store_edge(a0, b0, c0, edge_ab, edge_c, r3, 0)
        _store_edge(a1, b1, c1, edge_ab, edge_c, r3, 1)
        _store_edge(a2, b2, c2, edge_ab, edge_c, r3, 2)
        inv_area[r] = 1.0 / area
        # The depth plane goes through the unsnapped positions, as llvmpipe's does: snapping moves a
        # vertex by up to 1/512 pixel, which on a steep plane is many steps of a 24-bit depth buffer.
        # float64, so that extreme depth ranges keep what float32 storage allows.
        # A sliver that snapping widened keeps the snapped positions: its unsnapped plane is ill-conditioned.
        p0, p1, p2 = i0 * np.uint64(4), i1 * np.uint64(4), i2 * np.uint64(4)  # x, y, z, 1/w a vertex
        fx0 = pos_window[p0]
        fy0 = pos_window[p0 + np.uint64(1)]
        fx1 = pos_window[p1]
        fy1 = pos_window[p1 + np.uint64(1)]
        fx2 = pos_window[p2]
        fy2 = pos_window[p2 + np.uint64(1)]
        fa = (fx1 - fx0) * (fy2 - fy0) - (fx2 - fx0) * (fy1 - fy0)
        if abs(fa) * (ONE * ONE) < 0.5 * area:
            fx0, fy0, fx1, fy1, fx2, fy2 = x0 / ONE, y0 / ONE, x1 / ONE, y1 / ONE, x2 / ONE, y2 / ONE
            fa = area / (ONE * ONE)
        z = np.uint64(2)
        _plane(pos_window[p0 + z], pos_window[p1 + z], pos_window[p2 + z], fx0, fy0, fx1, fy1, fx2, fy2,
               1.0 / fa, zplane, r3)
        if flat:
            width = attrs.shape[1] // 2 if two_side else attrs.shape[1]
            off = width if (two_side and not is_front) else 0
            flat_color[r] = _flat_color(attrs, provoking[t], off, width, secondary)
        r += np.uint64(keep)
        r2 += np.uint64(2 * keep)
        r3 += np.uint64(3 * keep)
    return np.int64(r)


@njit(cache=True, parallel=True, error_model="numpy")
def setup(triangles, provoking, skip, xy_fixed, pos_window, attrs, two_side, secondary, rect, reach, cull, front_ccw,
          flat, tiles_x, chunk_rows, tile_counts, front, bbox, edge_ab, edge_c, zplane, inv_area, verts, flat_color):
    """Rows for the triangles that may cover a pixel: chunk by chunk, dense, with their tiles counted.

    Skipped, culled and empty triangles get no row.  The T triangles are
    cut into C = ``chunk_rows.shape[0]`` contiguous chunks
    (``kernels.binning.chunk_start``); chunk c writes its rows from its first
    triangle's number on, in submission order, sets ``chunk_rows[c]`` to how
    many, and ``tile_counts[c, k]`` to how many of them touch tile k
    (``tiles_x`` tiles a row), which is all binning needs to place them.
    The row past a chunk's count may hold a rejected triangle's values.

    ``rect`` = (x0, y0, x1, y1) pixel bounds (inclusive-exclusive) of what may
    be drawn: framebuffer, viewport and scissor intersected.  ``reach`` (fixed
    point, 0 without multisampling) is how far a sample lies from its pixel
    centre at most, per axis: the box holds every pixel with a sample that
    may be inside (``kernels.multisample``).  ``verts`` gets
    the vertex indices in counter-clockwise order, so the raster kernel reads
    attributes from ``attrs`` (V, Ka) itself and nothing per triangle is
    copied that a vertex already holds.  ``inv_area`` is 1 / (twice the
    area) in fixed-point units: an edge value times it is the barycentric
    of the opposite vertex.  ``flat_color``, written only when ``flat`` (the
    raster kernel reads it only for flat colours), is the packed colour of
    the provoking vertex: rgba in the first four columns of its side (the back
    side, columns K..2K, for back faces when ``two_side``, K = Ka / 2) plus,
    when ``secondary``, the specular rgb in the next three.

    Every array but ``provoking``, ``skip`` and ``attrs`` must be C-contiguous.
    """
    if triangles.shape[1] != 3 or xy_fixed.shape[1] != 2 or pos_window.shape[1] != 4:
        raise ValueError("setup takes triangles (T, 3), xy_fixed (V, 2) and pos_window (V, 4)")
    n = triangles.shape[0]
    chunks = chunk_rows.shape[0]
    # Inputs and rows flat (C-contiguous arrays, as raster.pipeline's are): an entry is then at a
    # row's number times a constant, plus a constant, rather than at the row times a stride kept
    # in memory, and the int32 pairs (a vertex's x, y; a box corner's; an edge's A, B) are each
    # one int64 (_pair, _unpair), one load or store instead of two.
    tris3 = triangles.reshape(3 * n)
    xy = xy_fixed.view(np.int64).reshape(xy_fixed.shape[0])
    pos4 = pos_window.reshape(4 * pos_window.shape[0])
    bbox2 = bbox.view(np.int64).reshape(2 * n)  # x0, y0 | x1, y1
    edge_ab3 = edge_ab.view(np.int64).reshape(3 * n)  # A, B of each edge
    edge_c3 = edge_c.reshape(3 * n)
    zplane3 = zplane.reshape(3 * n)
    verts3 = verts.reshape(3 * n)
    for c in prange(chunks):
        lo = chunk_start(n, chunks, c)
        hi = chunk_start(n, chunks, c + 1)
        chunk_rows[c] = _setup_chunk(tris3[3 * lo:3 * hi], provoking[lo:hi], skip[lo:hi], xy, pos4, attrs,
                                     two_side, secondary, rect, reach, cull, front_ccw, flat, tiles_x, tile_counts[c],
                                     front[lo:hi], bbox2[2 * lo:2 * hi], edge_ab3[3 * lo:3 * hi],
                                     edge_c3[3 * lo:3 * hi], zplane3[3 * lo:3 * hi], inv_area[lo:hi],
                                     verts3[3 * lo:3 * hi], flat_color[lo:hi])
