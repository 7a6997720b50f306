"""The vertex stage: object to eye to clip space, outcodes, window coordinates.

Takes (N, 4) float64 object-space positions and the (4, 4) float64 matrices
``eye_from_object`` and ``clip_from_eye``; gives per vertex the (N, 4) float64
window position ``(x, y, z, 1/w)``, its x, y snapped to setup's fixed point
(``kernels.setup``) and a uint16 outcode, in one parallel pass over the
vertices.  Clip positions are only needed to clip the triangles that cross
the guard band or the near or far plane, so they are not stored then:
``clip_positions`` makes them, with the same arithmetic, when there are.

Outcode bits (the same values as ``raster.clip``): the six planes of the view
volume (for trivial rejection), the four planes of the guard band (x and y
beyond ``guard * w``), and ``w < W_EPSILON``; only triangles touching the
latter seven are clipped, the viewport edges are left to the rasterizer's
bounding boxes.  One more bit, ``NONFINITE`` (this module's own), marks a
clip position with a NaN or infinite coordinate: its triangles are dropped,
as Mesa drops them.
"""

import numpy as np
from numba import njit, prange

from .lighting import (COLOR_BUFFER, COLOR_PLANES, L_POS, MODEL_LOCAL_VIEWER, OUT_BUFFER, P_NX, P_NY, P_NZ, P_PX,
                       P_PY, P_PZ, POINT_BUFFER, POINTS, shade_points)
from .prefetch import prefetch
from .setup import _pair, snap_to_fixed
from .stack import stack_empty

LEFT, RIGHT, BOTTOM, TOP, NEAR, FAR = 1, 2, 4, 8, 16, 32
GUARD_LEFT, GUARD_RIGHT, GUARD_BOTTOM, GUARD_TOP, W_MIN = 64, 128, 256, 512, 1024
NONFINITE = 2048
REJECT_MASK = LEFT | RIGHT | BOTTOM | TOP | NEAR | FAR
CLIP_MASK = NEAR | FAR | GUARD_LEFT | GUARD_RIGHT | GUARD_BOTTOM | GUARD_TOP | W_MIN
W_EPSILON = 2.0 ** -64  # see raster.clip: only w == 0 needs guarding; the near plane keeps w > 0

INSIDE, REJECT, CLIP = 0, 1, 2


@njit(forceinline=True, error_model="numpy")
def outcode(x, y, z, w, gx, gy):
    c = 0
    if x < -w:
        c |= LEFT
    if x > w:
        c |= RIGHT
    if y < -w:
        c |= BOTTOM
    if y > w:
        c |= TOP
    if z < -w:
        c |= NEAR
    if z > w:
        c |= FAR
    # The same expressions as raster.clip, so INSIDE triangles pass its planes bit for bit.
    gxw = gx * w
    gyw = gy * w
    if x < -gxw:
        c |= GUARD_LEFT
    if x > gxw:
        c |= GUARD_RIGHT
    if y < -gyw:
        c |= GUARD_BOTTOM
    if y > gyw:
        c |= GUARD_TOP
    if not w >= W_EPSILON:  # also catches NaN
        c |= W_MIN
    if not (abs(x) < np.inf and abs(y) < np.inf and abs(z) < np.inf and abs(w) < np.inf):
        c |= NONFINITE
    return c


@njit(forceinline=True, error_model="numpy")
def window_of(x, y, z, w, window):
    """Perspective divide, viewport and depth range: window (x, y, z, 1/w); zeros for w below W_EPSILON.

    Chosen, not branched: the transform's loop over vertices vectorises.
    """
    ok = w >= W_EPSILON
    q = 1.0 / w
    wx = window[0] + window[1] * (x * q)
    wy = window[2] + window[3] * (y * q)
    wz = window[4] + window[5] * (z * q)
    return wx if ok else 0.0, wy if ok else 0.0, wz if ok else 0.0, q if ok else 0.0


@njit(forceinline=True, error_model="numpy")
def _entries(m):
    """A (4, 4) matrix's 16 entries, row by row, read once: locals rather than loads at each vertex."""
    return (m[0, 0], m[0, 1], m[0, 2], m[0, 3], m[1, 0], m[1, 1], m[1, 2], m[1, 3],
            m[2, 0], m[2, 1], m[2, 2], m[2, 3], m[3, 0], m[3, 1], m[3, 2], m[3, 3])


@njit(forceinline=True, error_model="numpy")
def _times(e, x, y, z, w):
    """The matrix of entries ``e`` (``_entries``) times (x, y, z, w): the one order every path sums in."""
    return (e[0] * x + e[1] * y + e[2] * z + e[3] * w,
            e[4] * x + e[5] * y + e[6] * z + e[7] * w,
            e[8] * x + e[9] * y + e[10] * z + e[11] * w,
            e[12] * x + e[13] * y + e[14] * z + e[15] * w)


@njit(forceinline=True, error_model="numpy")
def _eye_homogeneous(pos_object, i, m):
    """Vertex i's homogeneous eye position (ex, ey, ez, ew) under ``m``, eye_from_object."""
    return _times(_entries(m), pos_object[i, 0], pos_object[i, 1], pos_object[i, 2], pos_object[i, 3])


@njit(forceinline=True, error_model="numpy")
def _clip_position(pos_object, i, eye_from_object, clip_from_eye):
    """Vertex i's clip position (x, y, z, w): object to eye to clip space."""
    ex, ey, ez, ew = _eye_homogeneous(pos_object, i, eye_from_object)
    return _times(_entries(clip_from_eye), ex, ey, ez, ew)


# How far ahead classify asks for the triangles it reads (kernels.prefetch): read in order, but
# last touched a frame ago (docs/benchmarks.md, session 6).  The transform's vectorised loop gains
# nothing from asking (500k vertices, one thread: 4.1 ms without, 5.6 ms asking 128 ahead).
PREFETCH_TRIANGLES = 32

# Vertices per iteration of the transform's parallel loop, each a loop over its vertices that LLVM
# vectorises (eight float64 lanes).
TRANSFORM_BLOCK = 1024


@njit(error_model="numpy")
def _transform_block(src, eye, clip, window, gx, gy, dst, xy, codes):
    """``transform`` for one block: ``src`` and ``dst`` four entries a vertex, ``xy`` one int64 a vertex.

    Flat arrays, matrices in locals and no branch but those LLVM turns into
    selects: the loop vectorises (a vertex loop over the (N, 4) arrays,
    with a prefetch in it, stayed scalar: 50k vertices on one thread,
    1.35 against 0.34 ms).  Each vertex's arithmetic is the scalar paths'
    (``_clip_position``), so the bits are theirs.
    """
    m = _entries(eye)
    p = _entries(clip)
    for i in range(codes.shape[0]):
        k = np.uint64(4 * i)
        x, y, z, w = _times(p, *_times(m, src[k], src[k + np.uint64(1)], src[k + np.uint64(2)], src[k + np.uint64(3)]))
        codes[i] = outcode(x, y, z, w, gx, gy)
        wx, wy, wz, q = window_of(x, y, z, w, window)
        dst[k] = wx
        dst[k + np.uint64(1)] = wy
        dst[k + np.uint64(2)] = wz
        dst[k + np.uint64(3)] = q
        xy[i] = _pair(np.int64(snap_to_fixed(wx)), np.int64(snap_to_fixed(wy)))  # setup's int32 pair as one int64


@njit(forceinline=True, error_model="numpy")
def _window_and_fixed(x, y, z, w, window, pos_window, xy_fixed, i):
    wx, wy, wz, q = window_of(x, y, z, w, window)
    pos_window[i, 0] = wx
    pos_window[i, 1] = wy
    pos_window[i, 2] = wz
    pos_window[i, 3] = q
    xy_fixed[i, 0] = snap_to_fixed(wx)
    xy_fixed[i, 1] = snap_to_fixed(wy)


@njit(cache=True, parallel=True, error_model="numpy")
def transform(pos_object, eye_from_object, clip_from_eye, window, guard, pos_window, xy_fixed, codes):
    """``window`` is (x0, sx, y0, sy, z0, sz): x_w = x0 + sx * x_ndc, etc.

    ``pos_object``, ``pos_window`` and ``xy_fixed`` must be C-contiguous.
    """
    if pos_object.shape[1] != 4 or pos_window.shape[1] != 4 or xy_fixed.shape[1] != 2:
        raise ValueError("transform takes pos_object (N, 4), pos_window (N, 4) and xy_fixed (N, 2)")
    n = pos_object.shape[0]
    src = pos_object.reshape(4 * n)
    dst = pos_window.reshape(4 * n)
    xy = xy_fixed.view(np.int64).reshape(n)
    gx = guard[0]
    gy = guard[1]
    for b in prange((n + TRANSFORM_BLOCK - 1) // TRANSFORM_BLOCK):
        lo = b * TRANSFORM_BLOCK
        hi = min(lo + TRANSFORM_BLOCK, n)
        _transform_block(src[4 * lo:4 * hi], eye_from_object, clip_from_eye, window, gx, gy, dst[4 * lo:4 * hi],
                         xy[lo:hi], codes[lo:hi])


@njit(cache=True, parallel=True, error_model="numpy")
def clip_positions(pos_object, eye_from_object, clip_from_eye, pos_clip):
    """(N, 4) clip positions, the same bits as ``transform`` derives its outputs from (for the clipper)."""
    for i in prange(pos_object.shape[0]):
        x, y, z, w = _clip_position(pos_object, i, eye_from_object, clip_from_eye)
        pos_clip[i, 0] = x
        pos_clip[i, 1] = y
        pos_clip[i, 2] = z
        pos_clip[i, 3] = w


@njit(cache=True, parallel=True, error_model="numpy")
def window_from_clip(pos_clip, window, pos_window, xy_fixed):
    for i in prange(pos_clip.shape[0]):
        _window_and_fixed(pos_clip[i, 0], pos_clip[i, 1], pos_clip[i, 2], pos_clip[i, 3], window, pos_window,
                          xy_fixed, i)


@njit(cache=True, parallel=True, error_model="numpy")
def classify(triangles, codes, out):
    """Per triangle: INSIDE, REJECT (all vertices outside one plane, or one not finite) or CLIP.

    ``triangles`` (T, 3) of any integer type; an index outside
    ``[0, len(codes))`` is not read: its triangle is marked REJECT and
    counted.  Returns (triangles to clip, triangles with a bad index), so
    the caller needs no pass of its own over either.
    """
    n = codes.shape[0]
    clips = 0
    bad = 0
    nt = triangles.shape[0]
    for t in prange(nt):
        if t + PREFETCH_TRIANGLES < nt:
            # Read in order, but last touched a frame ago: 1M torus, in the frame, 3.6 -> 2.1 ms.
            prefetch(triangles, t + PREFETCH_TRIANGLES)
        i0 = triangles[t, 0]
        i1 = triangles[t, 1]
        i2 = triangles[t, 2]
        if i0 < 0 or i0 >= n or i1 < 0 or i1 >= n or i2 < 0 or i2 >= n:
            out[t] = REJECT
            bad += 1
            continue
        c0 = codes[i0]
        c1 = codes[i1]
        c2 = codes[i2]
        if ((c0 & c1 & c2) & (REJECT_MASK | W_MIN)) or ((c0 | c1 | c2) & NONFINITE):
            out[t] = REJECT
        elif (c0 | c1 | c2) & CLIP_MASK:
            out[t] = CLIP
            clips += 1
        else:
            out[t] = INSIDE
    return clips, bad


NORMALS_AS_GIVEN, NORMALS_NORMALIZE, NORMALS_RESCALE = 0, 1, 2


@njit(forceinline=True, error_model="numpy")
def _eye_normal(normals, i, nm, mode, rescale):
    ax = normals[i, 0]
    ay = normals[i, 1]
    az = normals[i, 2]
    nx = nm[0, 0] * ax + nm[0, 1] * ay + nm[0, 2] * az
    ny = nm[1, 0] * ax + nm[1, 1] * ay + nm[1, 2] * az
    nz = nm[2, 0] * ax + nm[2, 1] * ay + nm[2, 2] * az
    if mode == NORMALS_NORMALIZE:
        length = np.sqrt(nx * nx + ny * ny + nz * nz)
        if length > 0.0:
            nx /= length
            ny /= length
            nz /= length
    elif mode == NORMALS_RESCALE:
        nx *= rescale
        ny *= rescale
        nz *= rescale
    return nx, ny, nz


@njit(forceinline=True, error_model="numpy")
def _eye_position(pos_object, i, m):
    ex, ey, ez, ew = _eye_homogeneous(pos_object, i, m)
    if ew != 0.0 and ew != 1.0:
        ex /= ew
        ey /= ew
        ez /= ew
    return ex, ey, ez


@njit(forceinline=True, error_model="numpy")
def _light_chunk(pos_object, normals, colors, eye_from_object, normal_matrix, normal_mode, rescale,
                 lights, material, model, cm, sides, separate, flags, out, pts, col, lit):
    """One chunk of at most POINTS vertices lit together: gathered into plane buffers, shaded, clamped.

    Every array is this chunk's slice (indices from 0, so no wraparound
    code on the accesses).  Only what varies is gathered (``flags``): eye
    positions when a light is positional or the viewer local, normals and
    colours when they are per vertex (colours only when colour material
    reads them); ``_light_chunks`` filled the planes of the others once.
    """
    n = out.shape[0]
    if flags & _NEED_POSITIONS:
        for k in range(n):
            px, py, pz = _eye_position(pos_object, k, eye_from_object)
            pts[P_PX * POINTS + k] = px
            pts[P_PY * POINTS + k] = py
            pts[P_PZ * POINTS + k] = pz
    if flags & _VARYING_NORMALS:
        for k in range(n):
            nx, ny, nz = _eye_normal(normals, k, normal_matrix, normal_mode, rescale)
            pts[P_NX * POINTS + k] = nx
            pts[P_NY * POINTS + k] = ny
            pts[P_NZ * POINTS + k] = nz
    if flags & _VARYING_COLORS:
        for k in range(n):
            for c in range(COLOR_PLANES):
                col[c * POINTS + k] = colors[k, c]
    for side in range(sides):
        # All POINTS points, also those of a short last chunk (their planes hold earlier or zero
        # points, whose colours are not written): a literal count unrolls and vectorises better.
        # Without colour material (a literal 0) the material's terms are constants LLVM hoists.
        if cm[side] == 0:
            shade_points(POINTS, pts, col, side, lights, material, model, 0, lit)
        else:
            shade_points(POINTS, pts, col, side, lights, material, model, cm[side], lit)
        base = side * (7 if separate else 4)
        if separate:
            for k in range(n):
                for c in range(7):
                    out[k, base + c] = min(max(lit[c * POINTS + k], 0.0), 1.0)
        else:
            for k in range(n):
                for c in range(3):
                    # Without separate specular GL adds it before clamping.
                    out[k, base + c] = min(max(lit[c * POINTS + k] + lit[(4 + c) * POINTS + k], 0.0), 1.0)
                out[k, base + 3] = min(max(lit[3 * POINTS + k], 0.0), 1.0)


# What _light_chunk gathers per vertex (the rest is the same for every vertex of the batch).
_NEED_POSITIONS, _VARYING_NORMALS, _VARYING_COLORS = 1, 2, 4


@njit(forceinline=True, error_model="numpy")
def _fill_constant_planes(normals, colors, normal_matrix, normal_mode, rescale, flags, pts, col):
    """The planes ``_light_chunk`` does not gather: zero positions, the one normal, the one colour.

    The gathered planes start at zero too: a short chunk shades all POINTS
    points, and those past its end must be finite numbers, not stack garbage.
    """
    for k in range(POINT_BUFFER):
        pts[k] = 0.0
    for k in range(COLOR_BUFFER):
        col[k] = 0.0
    if not flags & _VARYING_NORMALS:
        nx, ny, nz = _eye_normal(normals, 0, normal_matrix, normal_mode, rescale)
        for k in range(POINTS):
            pts[P_NX * POINTS + k] = nx
            pts[P_NY * POINTS + k] = ny
            pts[P_NZ * POINTS + k] = nz
    if not flags & _VARYING_COLORS:
        for c in range(COLOR_PLANES):
            v = colors[0, c]
            for k in range(POINTS):
                col[c * POINTS + k] = v


_GROUPS = 64  # prange iterations: each body call costs far more than a chunk of 64 vertices


@njit(error_model="numpy")
def _light_chunks(first, last, pos_object, normals, colors, eye_from_object, normal_matrix, normal_mode, rescale,
                  lights, material, model, cm, sides, separate, flags, out):
    """Chunks first..last-1 of POINTS vertices, with their buffers on this function's stack."""
    if first >= last:
        return  # a small batch leaves most of the groups empty
    pts = stack_empty(POINT_BUFFER, np.float64)
    col = stack_empty(COLOR_BUFFER, np.float64)
    lit = stack_empty(OUT_BUFFER, np.float64)
    _fill_constant_planes(normals, colors, normal_matrix, normal_mode, rescale, flags, pts, col)
    n = out.shape[0]
    for c in range(first, last):
        lo = c * POINTS
        hi = min(n, lo + POINTS)
        # Slices of the constant arrays would be empty: they are not read (flags).
        nrm = normals[lo:hi] if flags & _VARYING_NORMALS else normals
        cols = colors[lo:hi] if flags & _VARYING_COLORS else colors
        _light_chunk(pos_object[lo:hi], nrm, cols, eye_from_object, normal_matrix, normal_mode, rescale,
                     lights, material, model, cm, sides, separate, flags, out[lo:hi], pts, col, lit)


@njit(forceinline=True, error_model="numpy")
def _light_flags(n, normals, colors, lights, model, cm):
    """Which per-vertex inputs the lighting reads (see ``_light_chunk``)."""
    flags = 0
    if model[MODEL_LOCAL_VIEWER] != 0.0:
        flags |= _NEED_POSITIONS
    for i in range(lights.shape[0]):
        if lights[i, L_POS + 3] != 0.0:
            flags |= _NEED_POSITIONS
    if normals.shape[0] == n and n > 1:
        flags |= _VARYING_NORMALS
    if colors.shape[0] == n and n > 1 and (cm[0] | cm[1]) != 0:
        flags |= _VARYING_COLORS
    return flags


@njit(forceinline=True, error_model="numpy")
def _clamp01(v):
    """``v`` clamped to [0, 1] as ``np.clip`` does it (NaN stays NaN, -0.0 stays -0.0), as selects."""
    r = np.float32(0.0) if v < 0.0 else v
    return np.float32(1.0) if v > 1.0 else r


@njit(cache=True, error_model="numpy")
def clamp_colors(colors, out):
    """``out`` (N, 4) float32: the vertex colours ``colors`` (N, 4) float32 clamped to [0, 1].

    GL clamps unlit vertex colours before rasterization.  Returns how many
    vertices' alpha differs from the first one's: 0 when all share it, which
    lets the raster kernel take it as it is (``kernels.key.ONE_ALPHA``).
    One pass over the flat values, in vector lanes, on the calling thread
    (500k vertices: 1.28 ms against 1.83 ms for ``np.clip`` alone); two
    threads gained nothing and paid the second thread's wake-up (0.09 against
    0.03 ms at 50k).
    """
    src = colors.reshape(-1)
    dst = out.reshape(-1)
    if src.shape[0] == 0:
        return 0
    first = _clamp01(src[3])
    differ = 0
    for k in range(src.shape[0]):
        v = _clamp01(src[k])
        dst[k] = v
        differ += ((k & 3) == 3) & (v != first)
    return differ


@njit(cache=True, parallel=True, error_model="numpy")
def light(pos_object, normals, colors, eye_from_object, normal_matrix, normal_mode, rescale,
          lights, material, model, cm, two_side, separate, out):
    """Per-vertex lighting (Gouraud, flat): colours clamped to [0, 1] as GL does per vertex.

    ``normals`` (N, 3) or (1, 3) for one normal of every vertex, ``colors``
    (N, 4) or (1, 4) likewise (any float type: float32 as the pipeline has
    them).  ``out`` (N, K) float32: per lit side, rgba (plus specular rgb
    when ``separate``); the back side follows the front when ``two_side``.
    ``cm`` (2,) holds the colour-material masks of front and back.  Vertices
    are lit POINTS at a time (``kernels.lighting.shade_points``); positions
    are read only when a light is positional or the viewer local.
    """
    n = pos_object.shape[0]
    if n == 0:
        return
    sides = 2 if two_side else 1
    flags = _light_flags(n, normals, colors, lights, model, cm)
    chunks = (n + POINTS - 1) // POINTS
    for g in prange(_GROUPS):
        _light_chunks(chunks * g // _GROUPS, chunks * (g + 1) // _GROUPS, pos_object, normals, colors,
                      eye_from_object, normal_matrix, normal_mode, rescale, lights, material, model, cm, sides,
                      separate, flags, out)


@njit(cache=True, parallel=True, error_model="numpy")
def phong_attributes(pos_object, normals, colors, eye_from_object, normal_matrix, normal_mode, rescale,
                     with_color, out):
    """Per-vertex inputs of per-pixel lighting: eye normal, eye position, normal length (and the colour).

    The length lets the pixel stage keep a non-unit normal's length where GL
    would (normals "as given" or rescaled) while it renormalises the direction.
    ``normals`` and ``colors`` are (N, k) or one (1, k) row for every vertex.
    """
    n = pos_object.shape[0]
    ns = 1 if normals.shape[0] == n else 0
    cs = 1 if colors.shape[0] == n else 0
    for i in prange(n):
        px, py, pz = _eye_position(pos_object, i, eye_from_object)
        nx, ny, nz = _eye_normal(normals, i * ns, normal_matrix, normal_mode, rescale)
        out[i, 0] = nx
        out[i, 1] = ny
        out[i, 2] = nz
        out[i, 3] = px
        out[i, 4] = py
        out[i, 5] = pz
        out[i, 6] = np.sqrt(nx * nx + ny * ny + nz * nz)
        if with_color:
            for k in range(4):
                out[i, 7 + k] = colors[i * cs, k]
