"""Clipping: outcodes, trivial accept/reject, Sutherland-Hodgman on the straddlers.

Takes clip-space positions ``pos_clip`` (N, 4) float64 and gives, for the few
triangles that cross a clip plane, new vertices and triangles that lie inside
the clip volume:

- ``outcodes(pos_clip, guard)`` -> (N,) uint16 plane bits per vertex (the
  NumPy reference; the vertex kernel computes the same bits);
- ``classify(triangles, codes)`` -> (M,) uint8 ``INSIDE``/``REJECT``/``CLIP``;
- ``clip_triangles(pos_clip, attrs, triangles, guard)`` -> ``Clipped``.

x and y are clipped against a guard band ``|x| <= gx * w``, ``|y| <= gy * w``
(``gx, gy >= 1``), not the viewport: the rasterizer's bounding boxes take care
of the viewport edges, so a triangle that only pokes out of the viewport is
drawn whole.  z is clipped against the real near and far planes
(``-w <= z <= w``), and every triangle against ``w >= W_EPSILON``.

Trivial rejection uses the six real planes (``REJECT_MASK``); whether a
triangle needs clipping is decided by the planes the clipper actually clips
against (``CLIP_MASK``).  A vertex's bit for a plane is set exactly when the
clipper's signed distance to that plane is negative (same float64
expressions, see ``_distance``), so a triangle classified ``INSIDE`` would
come through the clipper unchanged.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

# Outcode bits.  The six real planes, for trivial rejection:
LEFT = 1  # x < -w
RIGHT = 2  # x > w
BOTTOM = 4  # y < -w
TOP = 8  # y > w
NEAR = 16  # z < -w
FAR = 32  # z > w
# The guard band and the w plane, for deciding who needs clipping:
GUARD_LEFT = 64  # x < -gx * w
GUARD_RIGHT = 128  # x > gx * w
GUARD_BOTTOM = 256  # y < -gy * w
GUARD_TOP = 512  # y > gy * w
W_MIN = 1024  # w < W_EPSILON

REJECT_MASK = LEFT | RIGHT | BOTTOM | TOP | NEAR | FAR
CLIP_MASK = NEAR | FAR | GUARD_LEFT | GUARD_RIGHT | GUARD_BOTTOM | GUARD_TOP | W_MIN

# classify() results.
INSIDE = 0
REJECT = 1
CLIP = 2

# The w >= W_EPSILON plane.  With a projection whose near plane is > 0 the near
# plane already keeps w >= near > 0 and this plane never cuts anything; it is
# there for user matrices (glLoadMatrix, an infinite or degenerate frustum)
# that would otherwise let w reach 0 or go negative, where the divide blows up
# or the triangle wraps through infinity.  2**-64 (about 5.4e-20) because:
# - it is tiny: far below any near plane a scene would use (in eye units), so
#   it only ever cuts what is at, or behind, the eye plane;
# - it is a power of two, exact in float64 and float32, so a vertex placed on
#   the plane (w = W_EPSILON exactly) keeps w > 0 when window mapping
#   narrows it to float32, and 1/w = 2**64 is exact too;
# - it is far from float32's smallest normal (2**-126), so w, 1/w and a/w stay
#   normal and finite in float32 for attributes up to about 2**60.
# Clipped vertices never get w <= 0: on this plane w is set to W_EPSILON
# exactly, and later intersections are convex combinations (1 - t) * a + t * b
# of vertices with w >= W_EPSILON, which in floating point stay > 0.
W_EPSILON = 2.0**-64

# The order the clipper visits the planes in.  Fixed, so that an edge shared
# by two triangles is cut by the same planes in the same order in both.
PLANE_ORDER = (W_MIN, NEAR, FAR, GUARD_LEFT, GUARD_RIGHT, GUARD_BOTTOM, GUARD_TOP)

# A triangle has 3 vertices and each plane adds at most one, so no clipped
# polygon has more than this many.
MAX_VERTS = 3 + len(PLANE_ORDER)


class Clipped(NamedTuple):
    """What clipping gives back, to be appended after the original vertices.

    positions: (P, 4) float64 clip-space positions of every output vertex
        (surviving corners are copied, so indices never point into the input);
    attrs: (P, K) attributes, same dtype as the input ``attrs``;
    triangles: (F, 3) int64 indices into ``positions``;
    source: (F,) int64 row of the input ``triangles`` each triangle came from,
        ascending, with the fan of one source contiguous.
    """

    positions: np.ndarray
    attrs: np.ndarray
    triangles: np.ndarray
    source: np.ndarray


# --- validation --------------------------------------------------------------


def _check_pos(pos_clip) -> np.ndarray:
    pos_clip = np.asarray(pos_clip)
    if pos_clip.ndim != 2 or pos_clip.shape[1] != 4:
        raise ValueError(f"pos_clip must have shape (N, 4), got {pos_clip.shape}")
    if pos_clip.dtype != np.float64:
        raise ValueError(f"pos_clip must be float64, got {pos_clip.dtype}")
    return pos_clip


def _check_guard(guard) -> tuple[float, float]:
    try:
        gx, gy = (float(g) for g in guard)
    except (TypeError, ValueError):
        raise ValueError(f"guard must be a pair of numbers (gx, gy), got {guard!r}") from None
    if not (np.isfinite(gx) and np.isfinite(gy) and gx >= 1.0 and gy >= 1.0):
        raise ValueError(f"guard must be finite and >= 1 in both axes, got {guard!r}")
    return gx, gy


def _check_triangles(triangles, n_vertices: int) -> np.ndarray:
    triangles = np.asarray(triangles)
    if triangles.ndim != 2 or triangles.shape[1] != 3:
        raise ValueError(f"triangles must have shape (M, 3), got {triangles.shape}")
    if triangles.dtype.kind not in "iu":
        raise ValueError(f"triangles must be an integer array, got {triangles.dtype}")
    triangles = triangles.astype(np.int64, copy=False)
    if triangles.size and (triangles.min() < 0 or triangles.max() >= n_vertices):
        raise ValueError(f"triangles has indices outside [0, {n_vertices})")
    return triangles


def _check_attrs(attrs, n_vertices: int) -> np.ndarray:
    if attrs is None:
        return np.empty((n_vertices, 0), dtype=np.float64)
    attrs = np.asarray(attrs)
    if attrs.ndim != 2 or attrs.shape[0] != n_vertices:
        raise ValueError(f"attrs must have shape ({n_vertices}, K), got {attrs.shape}")
    if attrs.dtype not in (np.float32, np.float64):
        raise ValueError(f"attrs must be float32 or float64, got {attrs.dtype}")
    return attrs


# --- outcodes and classification ---------------------------------------------


def outcodes(pos_clip, guard=(1.0, 1.0)) -> np.ndarray:
    """(N,) uint16 outcode bits of clip-space positions (N, 4) float64.

    The guard comparisons are ``x < -(gx * w)`` and ``x > gx * w`` with the
    product in float64, the same expression the clipper's plane distance uses;
    a kernel computing these bits must do the same to agree with it.
    """
    pos_clip = _check_pos(pos_clip)
    gx, gy = _check_guard(guard)
    if not np.all(np.isfinite(pos_clip)):
        raise ValueError("pos_clip has non-finite entries")
    x, y, z, w = pos_clip.T
    gxw = gx * w
    gyw = gy * w
    codes = np.zeros(len(pos_clip), dtype=np.uint16)
    for bit, outside in (
        (LEFT, x < -w),
        (RIGHT, x > w),
        (BOTTOM, y < -w),
        (TOP, y > w),
        (NEAR, z < -w),
        (FAR, z > w),
        (GUARD_LEFT, x < -gxw),
        (GUARD_RIGHT, x > gxw),
        (GUARD_BOTTOM, y < -gyw),
        (GUARD_TOP, y > gyw),
        (W_MIN, w < W_EPSILON),
    ):
        codes |= np.where(outside, np.uint16(bit), np.uint16(0))
    return codes


def classify(triangles, codes) -> np.ndarray:
    """(M,) uint8 ``INSIDE``, ``REJECT`` or ``CLIP`` for triangles (M, 3).

    REJECT when all three vertices are outside one of the six real planes (the
    AND of their codes has a ``REJECT_MASK`` bit); otherwise CLIP when any
    vertex is outside a plane the clipper clips against (the OR has a
    ``CLIP_MASK`` bit); otherwise INSIDE.
    """
    codes = np.asarray(codes)
    if codes.ndim != 1 or codes.dtype.kind not in "iu":
        raise ValueError(f"codes must be a 1-D integer array, got {codes.dtype} {codes.shape}")
    triangles = _check_triangles(triangles, len(codes))
    c = codes[triangles].astype(np.uint16)
    all_out = c[:, 0] & c[:, 1] & c[:, 2]
    any_out = c[:, 0] | c[:, 1] | c[:, 2]
    result = np.where((any_out & CLIP_MASK) != 0, np.uint8(CLIP), np.uint8(INSIDE))
    result[(all_out & REJECT_MASK) != 0] = REJECT
    return result


# --- Sutherland-Hodgman ------------------------------------------------------


def _distance(plane: int, p: np.ndarray, gx: float, gy: float) -> np.ndarray:
    """Signed distance to ``plane`` of positions p (..., 4); inside is >= 0.

    Each expression's sign is that of the matching outcode comparison
    (floating-point addition gives the sign of the exact sum).
    """
    x, y, z, w = p[..., 0], p[..., 1], p[..., 2], p[..., 3]
    if plane == W_MIN:
        return w - W_EPSILON
    if plane == NEAR:
        return z + w
    if plane == FAR:
        return w - z
    if plane == GUARD_LEFT:
        return x + gx * w
    if plane == GUARD_RIGHT:
        return gx * w - x
    if plane == GUARD_BOTTOM:
        return y + gy * w
    return gy * w - y  # GUARD_TOP


def _snap(plane: int, p: np.ndarray, gx: float, gy: float) -> None:
    """Put intersection points p (m, 4) exactly on ``plane``, in place.

    Rounding leaves a computed intersection a few ulps either side; setting
    the plane's coordinate makes ``_distance`` exactly 0 there, so later
    planes see the point as inside this one, and puts w exactly on
    W_EPSILON.  It only depends on the point, so shared edges stay identical.
    """
    if plane == W_MIN:
        p[:, 3] = W_EPSILON
    elif plane == NEAR:
        p[:, 2] = -p[:, 3]
    elif plane == FAR:
        p[:, 2] = p[:, 3]
    elif plane == GUARD_LEFT:
        p[:, 0] = -(gx * p[:, 3])
    elif plane == GUARD_RIGHT:
        p[:, 0] = gx * p[:, 3]
    elif plane == GUARD_BOTTOM:
        p[:, 1] = -(gy * p[:, 3])
    else:
        p[:, 1] = gy * p[:, 3]


def _clip_plane(pos, attrs, start, count, dist, plane: int, gx: float, gy: float):
    """One Sutherland-Hodgman pass of every polygon against ``plane``.

    Polygons are stored back to back: pos (V, 4) float64 and attrs (V, K),
    polygon i being rows ``start[i] : start[i] + count[i]`` in order; dist
    (V,) the vertices' signed distances to the plane.  Returns the clipped
    polygons in the same layout and order: ``pos, attrs, start, count``.

    Vertex j emits itself if inside, then the intersection of edge (j, j + 1)
    if that edge crosses; so polygons keep their winding and, where their
    first vertex is inside, their first vertex.  A polygon wholly inside
    comes out bit for bit as it went in; one wholly outside gets count 0.
    """
    n_verts = len(pos)
    # Next vertex round each polygon.
    nxt = np.arange(1, n_verts + 1)
    nonempty = count > 0
    nxt[(start + count - 1)[nonempty]] = start[nonempty]
    inside = dist >= 0.0
    dist_next = dist[nxt]
    # An edge whose inside end lies exactly on the plane would give that end
    # again (t = 0): emit nothing, which avoids a duplicate vertex and its
    # zero-area fan triangle.
    emit_cross = np.where(inside, (dist > 0.0) & (dist_next < 0.0), dist_next > 0.0)
    n_emit = inside.astype(np.int64) + emit_cross
    # end[j]: output rows before vertex j's emissions.
    end = np.zeros(n_verts + 1, dtype=np.int64)
    np.cumsum(n_emit, out=end[1:])
    new_start = end[start]
    new_count = end[start + count] - new_start

    # Each vertex repeated once per row it emits: inside vertices land on
    # their rows, and the rows meant for intersections are overwritten below.
    pos_out = np.repeat(pos, n_emit, axis=0)
    attrs_out = np.repeat(attrs, n_emit, axis=0)

    cross = np.flatnonzero(emit_cross)
    if cross.size:
        cross_next = nxt[cross]
        cur_in = inside[cross]
        rows = end[cross] + cur_in
        # Always interpolate from the inside end a to the outside end b: an
        # edge shared by two triangles is walked in opposite directions by
        # them, and this makes both compute the same bits.
        ia = np.where(cur_in, cross, cross_next)
        ib = np.where(cur_in, cross_next, cross)
        d_a = dist[ia]  # > 0
        d_b = dist[ib]  # < 0
        t = d_a / (d_a - d_b)  # in [0, 1]: d_a - d_b >= d_a after rounding
        s = (1.0 - t)[:, None]
        t = t[:, None]
        # s a + t b, not a + t (b - a): a convex combination of two positive
        # w stays positive whatever the rounding.
        p = pos.take(ia, axis=0)
        p *= s
        p += t * pos.take(ib, axis=0)
        _snap(plane, p, gx, gy)
        pos_out[rows] = p
        if attrs.shape[1]:
            # In float64 whatever the storage, with the position's t.
            attrs_out[rows] = s * attrs.take(ia, axis=0) + t * attrs.take(ib, axis=0)
    return pos_out, attrs_out, new_start, new_count


def clip_triangles(pos_clip, attrs, triangles, guard=(1.0, 1.0)) -> Clipped:
    """Clip the straddling triangles against the w, near, far and guard planes.

    pos_clip: (N, 4) float64 clip-space positions.
    attrs: (N, K) float32 or float64 per-vertex attributes (K may be 0; None
        means K = 0, float64), interpolated linearly in clip space with the
        same parameter as the position.
    triangles: (S, 3) integer vertex indices of the triangles to clip.
    guard: (gx, gy), both >= 1, the guard band half-widths in units of w.

    Each triangle is clipped in turn by ``w >= W_EPSILON``, ``z >= -w``,
    ``z <= w``, ``x >= -gx w``, ``x <= gx w``, ``y >= -gy w``, ``y <= gy w``
    (``PLANE_ORDER``), all triangles at once one plane at a time, and each
    resulting polygon is fanned from its first vertex, keeping the winding.
    Polygons clipped away, or reduced to fewer than 3 vertices, give no
    triangles.  Zero-area fan triangles (from degenerate input, or clipped
    vertices that are collinear) are kept; setup's area test drops them.
    Intersections that would coincide with a vertex lying exactly on the plane
    are not made, so no fan triangle repeats a vertex for that reason.
    """
    pos_clip = _check_pos(pos_clip)
    n_vertices = len(pos_clip)
    attrs = _check_attrs(attrs, n_vertices)
    triangles = _check_triangles(triangles, n_vertices)
    gx, gy = _check_guard(guard)
    n_tri = len(triangles)

    # The polygons, back to back: polygon i at rows start[i] : start[i] +
    # count[i] of pos (V, 4) float64 and attrs (V, K), K kept apart so that
    # the plane tests read positions only.
    flat_index = triangles.ravel()
    pos = pos_clip.take(flat_index, axis=0)
    if not np.all(np.isfinite(pos)):
        raise ValueError("pos_clip has non-finite entries in the triangles to clip")
    attrs = attrs.take(flat_index, axis=0)
    start = np.arange(0, 3 * n_tri, 3, dtype=np.int64)
    count = np.full(n_tri, 3, dtype=np.int64)

    for plane in PLANE_ORDER:
        dist = _distance(plane, pos, gx, gy)
        if dist.size == 0 or dist.min() >= 0.0:
            continue  # the plane cuts nothing
        pos, attrs, start, count = _clip_plane(pos, attrs, start, count, dist, plane, gx, gy)

    # Fan each polygon with >= 3 vertices from its first vertex, (0, j - 1, j)
    # for j >= 2; the rest (points and segments left by clipping) have no
    # area and are dropped.
    fanned = count >= 3
    if not fanned.all():
        keep = np.repeat(fanned, count)  # polygons lie back to back
        pos, attrs = pos[keep], attrs[keep]
        count = np.where(fanned, count, 0)
    first = np.cumsum(count) - count
    poly = np.repeat(np.arange(n_tri, dtype=np.int64), count)
    row = np.flatnonzero(np.arange(len(pos)) - first[poly] >= 2)
    source = poly[row]
    out_triangles = np.stack([first[source], row - 1, row], axis=1)
    return Clipped(pos, attrs, out_triangles, source)
