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
from .stack import stack_empty, stack_empty_2d

SUBPIXEL_BITS = 8
ONE = 1 << SUBPIXEL_BITS
HALF = ONE >> 1

CULL_NONE, CULL_BACK, CULL_FRONT, CULL_BOTH = 0, 1, 2, 3
# A row's ``front`` bits: the triangle faces the viewer; its pixel box was cut by the draw rectangle (the
# raster kernel's stamps test no box, so it sends those rows to the blocks, which do).
FRONT_FACING, BOX_CUT = 1, 2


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
def _plane(v0, v1, v2, x0, y0, x1, y1, x2, y2, inv_area):
    """Plane v(x, y) = a x + b y + c through three values at pixel-space points: (a, b, c).

    Stored for evaluation at integer pixel coordinates (the centre offset is
    folded into c).  float64 so that extreme depth ranges keep what float32
    storage allows.
    """
    d1 = v1 - v0
    d2 = v2 - v0
    a = (d1 * (y2 - y0) - d2 * (y1 - y0)) * inv_area
    b = (d2 * (x1 - x0) - d1 * (x2 - x0)) * inv_area
    return a, b, v0 - a * (x0 - 0.5) - b * (y0 - 0.5)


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


# Setup runs a chunk BLOCK triangles at a time, in two phases: the block's triangles side by side
# into scratch (``_set_up_block``, a loop LLVM vectorises: 8 triangles a step in 512-bit registers),
# then for the kept ones only, in order, their rows copied out (``_copy_row``), their tiles counted
# and their flat colours.  128 was no faster; 64 keeps the scratch (9 KB) in L1.
BLOCK = 64

# Scratch rows of a block (stack arrays, ``kernels.stack``), a row's three entries in consecutive rows: int64 ...
S_I0, S_I1, S_I2, S_BB0, S_BB1, S_AB0, S_AB1, S_AB2, S_C0, S_C1, S_C2, S_FRONT, S_KEEP = range(13)
S_INTS = 13
# ... and float64.
S_Z0, S_Z1, S_Z2, S_INV = range(4)
S_FLOATS = 4


@njit(forceinline=True, error_model="numpy")
def _set_up_block(first, nb, triangles, skip, xy_fixed, pos_window, lo_bias, hi_bias, rx0, ry0, rx1, ry1, cull,
                  front_ccw, test_cover, si, sf):
    """Triangles ``first`` .. ``first + nb - 1`` of the chunk set up side by side into columns 0 .. nb - 1 of
    the scratch ``si`` (int64) and ``sf`` (float64), whether kept or not (``S_KEEP``: 1 for a row).

    Every triangle does all the work, and each test becomes a choice
    between values, so that the loop has no branch and LLVM vectorises it
    (the scalar loop with an early exit per rejected triangle did about 500
    instructions a kept triangle, a third of them spills).  The scratch is
    on the stack, so its stores alias none of the arrays gathered from.
    A rejected triangle's values are garbage, never read.  Skipped
    triangles read vertex 0 (their indices need not be valid).  The float
    expressions are those of the scalar kernel, operation for operation
    (no fastmath, no contraction): the same bits, eight lanes at a time.
    """
    for j in range(nb):
        t = first + np.uint64(j)
        t3 = np.uint64(3) * t
        skipped = skip[t] != 0
        # Unsigned, for the indices were checked (kernels.vertex.classify): no code at each
        # gather for a negative index counting from the end.
        i0 = np.uint64(triangles[t3])
        i1 = np.uint64(triangles[t3 + np.uint64(1)])
        i2 = np.uint64(triangles[t3 + np.uint64(2)])
        i0 = np.uint64(0) if skipped else i0
        i1 = np.uint64(0) if skipped else i1
        i2 = np.uint64(0) if skipped else i2
        x0, y0 = _unpair(xy_fixed[i0])
        x1, y1 = _unpair(xy_fixed[i1])
        x2, y2 = _unpair(xy_fixed[i2])
        x_max = max(x0, x1, x2)
        y_max = max(y0, y1, y2)
        finite = max(x_max, y_max) < FIXED_LIMIT  # else a window position that is none
        # Pixels whose centres (or samples, within reach of them) may be inside:
        # ceil((min - 128 - reach) / 256) .. floor((max - 128 + reach) / 256).
        nx0 = (min(x0, x1, x2) + lo_bias) >> SUBPIXEL_BITS
        ny0 = (min(y0, y1, y2) + lo_bias) >> SUBPIXEL_BITS
        nx1 = (x_max + hi_bias) >> SUBPIXEL_BITS
        ny1 = (y_max + hi_bias) >> SUBPIXEL_BITS
        bx0 = max(nx0, rx0)
        by0 = max(ny0, ry0)
        bx1 = min(nx1, rx1)
        by1 = min(ny1, ry1)
        cut = (nx0 < rx0) | (ny0 < ry0) | (nx1 > rx1) | (ny1 > ry1)
        # An empty box (no pixel centre in reach) is where most triangles of a dense mesh end.
        in_reach = (bx0 <= bx1) & (by0 <= by1)
        area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
        is_front = (area > 0) == front_ccw
        # CULL_BACK and CULL_FRONT are bits (CULL_BOTH both): the face's bit.
        culled = ((cull >> np.int64(is_front)) & 1) != 0
        # Counter-clockwise: attributes follow the vertices.
        cw = area < 0
        i1, i2 = (i2, i1) if cw else (i1, i2)
        x1, x2 = (x2, x1) if cw else (x1, x2)
        y1, y2 = (y2, y1) if cw else (y1, y2)
        area = abs(area)
        a0, b0, c0 = _edge_coefficients(x1, y1, x2, y2)  # opposite vertex 0: lambda_0
        a1, b1, c1 = _edge_coefficients(x2, y2, x0, y0)  # opposite vertex 1: lambda_1
        a2, b2, c2 = _edge_coefficients(x0, y0, x1, y1)  # opposite vertex 2: lambda_2
        covers = True
        if test_cover:  # the same way for the whole draw: without samples off the centre (reach)
            covers = (((bx1 - bx0 + 1) * (by1 - by0 + 1) > COVER_TEST_PIXELS)
                      | _covers_a_centre(a0, b0, c0, a1, b1, c1, a2, b2, c2, bx0, by0, bx1, by1))
        si[S_KEEP, j] = np.int64((not skipped) & finite & in_reach & (area != 0) & (not culled) & covers)
        si[S_I0, j] = i0
        si[S_I1, j] = i1
        si[S_I2, j] = i2
        si[S_BB0, j] = _pair(bx0, by0)
        si[S_BB1, j] = _pair(bx1, by1)
        si[S_AB0, j] = _pair(a0, b0)
        si[S_AB1, j] = _pair(a1, b1)
        si[S_AB2, j] = _pair(a2, b2)
        si[S_C0, j] = c0
        si[S_C1, j] = c1
        si[S_C2, j] = c2
        si[S_FRONT, j] = np.int64(is_front) * FRONT_FACING | np.int64(cut) * BOX_CUT
        sf[S_INV, j] = 1.0 / area
        # The depth plane goes through the unsnapped positions, as llvmpipe's does: snapping moves a
        # vertex by up to 1/512 pixel, which on a steep plane is many steps of a 24-bit depth buffer.
        # A sliver that snapping widened keeps the snapped positions: its unsnapped plane is ill-conditioned.
        p0, p1, p2 = i0 * np.uint64(4), i1 * np.uint64(4), i2 * np.uint64(4)  # x, y, z, 1/w a vertex
        fx0 = pos_window[p0]
        fy0 = pos_window[p0 + np.uint64(1)]
        fx1 = pos_window[p1]
        fy1 = pos_window[p1 + np.uint64(1)]
        fx2 = pos_window[p2]
        fy2 = pos_window[p2 + np.uint64(1)]
        fa = (fx1 - fx0) * (fy2 - fy0) - (fx2 - fx0) * (fy1 - fy0)
        sliver = abs(fa) * (ONE * ONE) < 0.5 * area
        fx0 = x0 / ONE if sliver else fx0
        fy0 = y0 / ONE if sliver else fy0
        fx1 = x1 / ONE if sliver else fx1
        fy1 = y1 / ONE if sliver else fy1
        fx2 = x2 / ONE if sliver else fx2
        fy2 = y2 / ONE if sliver else fy2
        fa = area / (ONE * ONE) if sliver else fa
        z = np.uint64(2)
        za, zb, zc = _plane(pos_window[p0 + z], pos_window[p1 + z], pos_window[p2 + z], fx0, fy0, fx1, fy1, fx2,
                            fy2, 1.0 / fa)
        sf[S_Z0, j] = za
        sf[S_Z1, j] = zb
        sf[S_Z2, j] = zc


@njit(forceinline=True, error_model="numpy")
def _kept(si, nb, kept):
    """The block's kept columns in order into ``kept``; returns how many.  Without a branch: each column is
    written at the next place, which advances only if it is kept."""
    m = np.uint64(0)
    for j in range(nb):
        kept[m] = j
        m += np.uint64(si[S_KEEP, j])
    return m


@njit(forceinline=True, error_model="numpy")
def _put3(out, r3, s, rows, j):
    """Scratch rows ``rows`` .. ``rows + 2`` of column ``j`` into the row's three entries from ``out[r3]`` on."""
    out[r3] = s[rows, j]
    out[r3 + np.uint64(1)] = s[rows + 1, j]
    out[r3 + np.uint64(2)] = s[rows + 2, j]


@njit(forceinline=True, error_model="numpy")
def _copy_row(si, sf, j, rk, front, bbox, edge_ab, edge_c, zplane, inv_area, verts):
    """Scratch column ``j`` into row ``rk`` of the outputs (setup's flat views)."""
    front[rk] = si[S_FRONT, j]
    inv_area[rk] = sf[S_INV, j]
    bbox[np.uint64(2) * rk] = si[S_BB0, j]
    bbox[np.uint64(2) * rk + np.uint64(1)] = si[S_BB1, j]
    r3 = np.uint64(3) * rk
    _put3(verts, r3, si, S_I0, j)
    _put3(edge_ab, r3, si, S_AB0, j)
    _put3(edge_c, r3, si, S_C0, j)
    _put3(zplane, r3, sf, S_Z0, j)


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
    if xy_fixed.shape[0] == 0:
        return np.int64(0)  # no vertex: every triangle is skipped
    n = skip.shape[0]
    si = stack_empty_2d(S_INTS, BLOCK, np.int64)
    sf = stack_empty_2d(S_FLOATS, BLOCK, np.float64)
    kept = stack_empty(BLOCK, np.uint64)
    lo_bias = ONE - 1 - HALF - reach
    hi_bias = reach - HALF
    rx0, ry0, rx1, ry1 = np.int64(rect[0]), np.int64(rect[1]), np.int64(rect[2]) - 1, np.int64(rect[3]) - 1
    cull64 = np.int64(cull)
    width = attrs.shape[1] // 2 if two_side else attrs.shape[1]
    r = np.uint64(0)  # unsigned, as the vertex indices: no code at each store for an index counting from the end
    for first in range(0, n, BLOCK):
        nb = min(BLOCK, n - first)
        if reach == 0:
            _set_up_block(np.uint64(first), nb, triangles, skip, xy_fixed, pos_window, lo_bias, hi_bias, rx0, ry0,
                          rx1, ry1, cull64, front_ccw, True, si, sf)
        else:
            _set_up_block(np.uint64(first), nb, triangles, skip, xy_fixed, pos_window, lo_bias, hi_bias, rx0, ry0,
                          rx1, ry1, cull64, front_ccw, False, si, sf)
        m = _kept(si, nb, kept)
        # Scalar: one loop over the kept rows with all their stores was faster than one vectorised loop
        # per output array (gathers from the scratch, scatters into the rows).
        for k in range(m):
            j = kept[k]
            _copy_row(si, sf, j, r + k, front, bbox, edge_ab, edge_c, zplane, inv_area, verts)
            bx0, by0 = _unpair(si[S_BB0, j])
            bx1, by1 = _unpair(si[S_BB1, j])
            count_tiles(bx0, by0, bx1, by1, tiles_x, counts, 1)
            if flat:
                off = width if (two_side and not (si[S_FRONT, j] & FRONT_FACING)) else 0
                flat_color[r + k] = _flat_color(attrs, provoking[np.uint64(first) + j], off, width, secondary)
        r += m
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
