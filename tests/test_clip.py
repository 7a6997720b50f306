"""Clipping: outcodes, classification and Sutherland-Hodgman on the straddlers."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from raster import clip
from raster.clip import (
    BOTTOM,
    CLIP,
    CLIP_MASK,
    FAR,
    GUARD_BOTTOM,
    GUARD_LEFT,
    GUARD_RIGHT,
    GUARD_TOP,
    INSIDE,
    LEFT,
    NEAR,
    REJECT,
    REJECT_MASK,
    RIGHT,
    TOP,
    W_EPSILON,
    W_MIN,
    classify,
    clip_triangles,
    outcodes,
)

SETTINGS = settings(max_examples=100, deadline=None)

# Coordinates with the awkward values mixed in: zero, the w plane itself,
# values on the unit planes, tiny and negative w.
special = st.sampled_from([0.0, 1.0, -1.0, 2.0, -2.0, W_EPSILON, -W_EPSILON, 1e-9, 0.5])
coordinate = st.one_of(special, st.floats(-10.0, 10.0, allow_nan=False, width=64))
guards = st.tuples(st.sampled_from([1.0, 1.5, 2.0]), st.sampled_from([1.0, 1.25, 3.0]))


def batch(max_tri=12, elements=coordinate):
    """(S, 3, 4) clip-space corners of S triangles."""
    return st.integers(1, max_tri).flatmap(
        lambda n: arrays(np.float64, (n, 3, 4), elements=elements)
    )


def run(corners, attrs=None, guard=(1.0, 1.0)):
    """Clip triangles given by their corners (S, 3, 4), each with its own vertices."""
    corners = np.asarray(corners, dtype=np.float64)
    pos = corners.reshape(-1, 4)
    triangles = np.arange(len(pos), dtype=np.int64).reshape(-1, 3)
    if attrs is not None:
        attrs = np.asarray(attrs).reshape(len(pos), -1)
    return clip_triangles(pos, attrs, triangles, guard)


def scale_of(corners, guard):
    """Per-triangle magnitude that rounding errors are relative to."""
    gx, gy = guard
    c = np.abs(np.asarray(corners))
    m = np.maximum(c[..., :3].max(axis=-1), max(gx, gy) * c[..., 3])
    return np.maximum(m.max(axis=-1), 1e-300)


def signed_area_xy(p):
    """Signed area of triangles p (..., 3, >=2) in their first two coordinates."""
    a, b, c = p[..., 0, :2], p[..., 1, :2], p[..., 2, :2]
    return 0.5 * ((b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (c[..., 0] - a[..., 0]))


def reference_box_clip(points, lo, hi):
    """Scalar Sutherland-Hodgman of a 3-D polygon against the box lo <= p <= hi."""
    poly = [np.asarray(p, dtype=np.float64) for p in points]
    for axis in range(3):
        for sign, bound in ((1.0, lo[axis]), (-1.0, hi[axis])):
            out = []
            for i, cur in enumerate(poly):
                nxt = poly[(i + 1) % len(poly)]
                dc = sign * (cur[axis] - bound)
                dn = sign * (nxt[axis] - bound)
                if dc >= 0:
                    out.append(cur)
                if (dc >= 0) != (dn >= 0):
                    out.append(cur + dc / (dc - dn) * (nxt - cur))
            poly = out
            if not poly:
                return []
    return poly


def polygon_area_xy(poly):
    if len(poly) < 3:
        return 0.0
    p = np.array(poly)
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def area_by_source(result, n_tri, ndc=False):
    p = result.positions
    if ndc:
        p = p[:, :3] / p[:, 3:4]
    areas = signed_area_xy(p[result.triangles])
    return np.bincount(result.source, weights=areas, minlength=n_tri), areas


# --- outcodes and classify ---------------------------------------------------


def direct_code(v, gx, gy):
    x, y, z, w = (float(c) for c in v)
    code = 0
    code |= LEFT if x < -w else 0
    code |= RIGHT if x > w else 0
    code |= BOTTOM if y < -w else 0
    code |= TOP if y > w else 0
    code |= NEAR if z < -w else 0
    code |= FAR if z > w else 0
    code |= GUARD_LEFT if x < -(gx * w) else 0
    code |= GUARD_RIGHT if x > gx * w else 0
    code |= GUARD_BOTTOM if y < -(gy * w) else 0
    code |= GUARD_TOP if y > gy * w else 0
    code |= W_MIN if w < W_EPSILON else 0
    return code


def test_bit_values_are_the_contract():
    assert (LEFT, RIGHT, BOTTOM, TOP, NEAR, FAR) == (1, 2, 4, 8, 16, 32)
    assert (GUARD_LEFT, GUARD_RIGHT, GUARD_BOTTOM, GUARD_TOP, W_MIN) == (64, 128, 256, 512, 1024)
    assert REJECT_MASK == 63
    assert CLIP_MASK == NEAR | FAR | 64 | 128 | 256 | 512 | 1024
    assert 0.0 < W_EPSILON < 1e-12 and np.float32(W_EPSILON) == W_EPSILON


@SETTINGS
@given(arrays(np.float64, st.tuples(st.integers(0, 30), st.just(4)), elements=coordinate), guards)
def test_outcodes_match_a_direct_check(pos, guard):
    codes = outcodes(pos, guard)
    assert codes.dtype == np.uint16 and codes.shape == (len(pos),)
    assert [int(c) for c in codes] == [direct_code(v, *guard) for v in pos]


@SETTINGS
@given(batch(20), guards)
def test_classify_matches_a_direct_check(corners, guard):
    pos = corners.reshape(-1, 4)
    triangles = np.arange(len(pos)).reshape(-1, 3)
    got = classify(triangles, outcodes(pos, guard))
    assert got.dtype == np.uint8
    gx, gy = guard
    for tri, cls in zip(corners, got):
        outside_real = [
            all(x < -w for x, y, z, w in tri),
            all(x > w for x, y, z, w in tri),
            all(y < -w for x, y, z, w in tri),
            all(y > w for x, y, z, w in tri),
            all(z < -w for x, y, z, w in tri),
            all(z > w for x, y, z, w in tri),
        ]
        needs_clip = any(
            z < -w or z > w or x < -(gx * w) or x > gx * w or y < -(gy * w) or y > gy * w or w < W_EPSILON
            for x, y, z, w in tri
        )
        expected = REJECT if any(outside_real) else CLIP if needs_clip else INSIDE
        assert cls == expected


# --- clip_triangles ----------------------------------------------------------


inside_coordinate = st.floats(-1.0, 1.0, allow_nan=False)


@SETTINGS
@given(
    st.integers(1, 8).flatmap(lambda n: arrays(np.float64, (n, 3, 3), elements=inside_coordinate)),
    st.lists(st.floats(0.01, 100.0), min_size=1, max_size=1),
    guards,
    st.sampled_from([np.float32, np.float64]),
)
def test_triangles_wholly_inside_come_out_unchanged(xyz, w, guard, dtype):
    # Corners within [-w, w]^3 and w > 0: inside the clip volume for any guard.
    w = w[0]
    corners = np.concatenate([xyz * w, np.full(xyz.shape[:2] + (1,), w)], axis=-1)
    pos = corners.reshape(-1, 4)
    triangles = np.arange(len(pos)).reshape(-1, 3)
    assert np.all(classify(triangles, outcodes(pos, guard)) == INSIDE)
    attrs = np.arange(len(pos) * 2, dtype=dtype).reshape(-1, 2)
    result = clip_triangles(pos, attrs, triangles, guard)
    assert result.positions.tobytes() == pos.tobytes()
    assert result.attrs.dtype == dtype and np.array_equal(result.attrs, attrs)
    assert result.triangles.tolist() == triangles.tolist()
    assert result.source.tolist() == list(range(len(triangles)))


@SETTINGS
@given(batch(), guards)
def test_every_output_vertex_is_inside_the_clip_volume(corners, guard):
    gx, gy = guard
    result = run(corners, guard=guard)
    x, y, z, w = result.positions.T
    tol = 1e-12 * scale_of(corners, guard)[result.source]
    # Vertices by triangle: each output triangle's three corners.
    for corner in range(3):
        v = result.triangles[:, corner]
        assert np.all(w[v] > 0.0)
        assert np.all(w[v] >= W_EPSILON * (1 - 1e-12))
        assert np.all(z[v] >= -w[v] - tol) and np.all(z[v] <= w[v] + tol)
        assert np.all(x[v] >= -gx * w[v] - tol) and np.all(x[v] <= gx * w[v] + tol)
        assert np.all(y[v] >= -gy * w[v] - tol) and np.all(y[v] <= gy * w[v] + tol)
    # No vertex is emitted that no triangle uses.
    assert set(np.unique(result.triangles).tolist()) == set(range(len(result.positions)))


ortho_coordinate = st.one_of(st.sampled_from([0.0, 1.0, -1.0, 2.0, -3.0]), st.floats(-4.0, 4.0))


@SETTINGS
@given(batch(8, ortho_coordinate), guards)
def test_orthographic_area_is_exactly_the_inside_part_and_keeps_its_sign(corners, guard):
    # With w = 1 the clip volume is the box [-gx, gx] x [-gy, gy] x [-1, 1].
    corners[..., 3] = 1.0
    gx, gy = guard
    result = run(corners, guard=guard)
    got, fan_areas = area_by_source(result, len(corners))
    original = signed_area_xy(corners)
    for i, tri in enumerate(corners):
        expected = polygon_area_xy(reference_box_clip(tri[:, :3], (-gx, -gy, -1.0), (gx, gy, 1.0)))
        tol = 1e-9 * (abs(original[i]) + 1e-3)
        assert got[i] == pytest.approx(expected, abs=tol)
        assert abs(got[i]) <= abs(original[i]) + tol  # never grows
    # Every fan triangle winds the way its source did (or is a sliver).
    orig = original[result.source]
    sliver = np.abs(fan_areas) <= 1e-9 * (np.abs(orig) + 1e-3)
    assert np.all(sliver | (np.sign(fan_areas) == np.sign(orig)))


perspective_w = st.floats(0.1, 10.0)


@SETTINGS
@given(st.integers(1, 6).flatmap(lambda n: st.tuples(
    arrays(np.float64, (n, 3, 3), elements=st.floats(-3.0, 3.0)),
    arrays(np.float64, (n, 3, 1), elements=perspective_w),
)), guards)
def test_perspective_area_in_ndc_is_exactly_the_inside_part(ndc_and_w, guard):
    # All w > 0, so each triangle is a triangle in NDC too and clipping it in
    # clip space must give its intersection with the NDC box.
    ndc, w = ndc_and_w
    corners = np.concatenate([ndc * w, w], axis=-1)
    gx, gy = guard
    result = run(corners, guard=guard)
    got, fan_areas = area_by_source(result, len(corners), ndc=True)
    original = signed_area_xy(ndc)
    for i in range(len(corners)):
        expected = polygon_area_xy(reference_box_clip(ndc[i], (-gx, -gy, -1.0), (gx, gy, 1.0)))
        tol = 1e-8 * (abs(original[i]) + 1e-3)
        assert got[i] == pytest.approx(expected, abs=tol)
        assert abs(got[i]) <= abs(original[i]) + tol
    orig = original[result.source]
    sliver = np.abs(fan_areas) <= 1e-8 * (np.abs(orig) + 1e-3)
    assert np.all(sliver | (np.sign(fan_areas) == np.sign(orig)))


def test_a_triangle_half_over_the_far_plane_loses_the_right_fraction():
    # z rises from 0 on the base to 3 at the apex; z > 1 is the top third of
    # the height, a similar triangle scaled by 2/3: 4/9 of the area goes.
    corners = np.array([[[-1.0, -1.0, 0.0, 1.0], [1.0, -1.0, 0.0, 1.0], [0.0, 1.0, 3.0, 1.0]]])
    got, _ = area_by_source(run(corners), 1)
    assert got[0] == pytest.approx(2.0 * 5.0 / 9.0, rel=1e-14)


def test_a_triangle_over_the_guard_band_loses_the_right_fraction():
    # x <= 2 w keeps all of the right triangle (0,0) (4,0) (0,4) but its
    # corner x > 2, a triangle of area 2 out of 8.
    corners = np.array([[[0.0, 0.0, 0.0, 1.0], [4.0, 0.0, 0.0, 1.0], [0.0, 4.0, 0.0, 1.0]]])
    got, _ = area_by_source(run(corners, guard=(2.0, 5.0)), 1)
    assert got[0] == pytest.approx(6.0, rel=1e-14)


def test_a_triangle_crossing_near_and_far_at_once():
    # z = -3 at the base, 3 at the apex: only -1/3 <= y <= 1/3 is kept, where
    # the width is 1 - y: an area of 2/3 out of 2.
    corners = np.array([[[-1.0, -1.0, -3.0, 1.0], [1.0, -1.0, -3.0, 1.0], [0.0, 1.0, 3.0, 1.0]]])
    result = run(corners)
    got, _ = area_by_source(result, 1)
    assert got[0] == pytest.approx(2.0 / 3.0, rel=1e-14)
    z, w = result.positions[:, 2], result.positions[:, 3]
    assert np.all(np.abs(z) <= w)
    assert np.sum(z == -w) == 2 and np.sum(z == w) == 2  # on the planes exactly


def test_a_frustum_with_a_1e9_depth_ratio_clips_at_its_near_plane():
    near, far = 1e-3, 1e6
    clip_from_eye = np.array([
        [near, 0.0, 0.0, 0.0],
        [0.0, near, 0.0, 0.0],
        [0.0, 0.0, -(far + near) / (far - near), -2.0 * far * near / (far - near)],
        [0.0, 0.0, -1.0, 0.0],
    ])  # glFrustum(-near, near, -near, near, near, far)
    eye = np.array([[-1.0, -1.0, -5.0, 1.0], [1.0, -1.0, -5.0, 1.0], [0.0, 1.0, 3.0, 1.0]])  # apex behind the eye
    corners = (eye @ clip_from_eye.T)[None]
    result = run(corners, guard=(1e6, 1e6))
    assert len(result.triangles) >= 1
    w = result.positions[:, 3]
    assert np.all(w >= near * (1 - 1e-9))  # nothing between the eye and the near plane
    z_ndc = result.positions[:, 2] / w
    assert np.all(np.abs(z_ndc) <= 1 + 1e-9)


affine_map = arrays(np.float64, (4, 3), elements=st.floats(-5.0, 5.0))


@SETTINGS
@given(batch(), affine_map, arrays(np.float64, (3,), elements=st.floats(-5.0, 5.0)), guards)
def test_attributes_interpolate_linearly_in_clip_space(corners, m, c, guard):
    pos = corners.reshape(-1, 4)
    attrs = pos @ m + c
    result = run(corners, attrs=attrs, guard=guard)
    assert result.attrs.dtype == np.float64
    expected = result.positions @ m + c
    scale = scale_of(corners, guard)[np.repeat(result.source, 3)]
    v = result.triangles.ravel()
    tol = 1e-11 * (scale * np.abs(m).sum() + np.abs(c).sum() + 1.0)
    assert np.all(np.abs(result.attrs[v] - expected[v]) <= tol[:, None])


@SETTINGS
@given(batch(), guards)
def test_float32_attributes_stay_float32_and_linear(corners, guard):
    pos = corners.reshape(-1, 4)
    m = np.array([[1.0, 0.0], [0.0, 2.0], [0.5, 0.0], [0.0, -1.0]])
    attrs = (pos @ m).astype(np.float32)
    result = run(corners, attrs=attrs, guard=guard)
    assert result.attrs.dtype == np.float32
    v = result.triangles.ravel()
    scale = scale_of(corners, guard)[np.repeat(result.source, 3)]
    err = np.abs(result.attrs[v] - result.positions[v] @ m)
    assert np.all(err <= 1e-5 * scale[:, None] + 1e-30)


@SETTINGS
@given(batch(), guards, st.sampled_from([(0, 1, 2), (1, 2, 0), (2, 1, 0), (0, 2, 1)]))
def test_each_edge_gives_the_same_vertices_whichever_way_it_is_walked(corners, guard, order):
    # Reversing a triangle walks every edge the other way, as a neighbour
    # sharing the edge does; rotating it changes where its fan starts.
    attrs = np.arange(corners.size // 4 * 3, dtype=np.float64).reshape(corners.shape[:2] + (3,))
    a = run(corners, attrs, guard)
    b = run(corners[:, order], attrs[:, order], guard)
    for i in range(len(corners)):
        rows_a = {(p.tobytes(), q.tobytes()) for p, q in zip(a.positions[a.triangles[a.source == i]].reshape(-1, 4), a.attrs[a.triangles[a.source == i]].reshape(-1, 3))}
        rows_b = {(p.tobytes(), q.tobytes()) for p, q in zip(b.positions[b.triangles[b.source == i]].reshape(-1, 4), b.attrs[b.triangles[b.source == i]].reshape(-1, 3))}
        assert rows_a == rows_b
    if order in ((2, 1, 0), (0, 2, 1)):  # reversed: every fan triangle flips
        got_a, _ = area_by_source(a, len(corners))
        got_b, _ = area_by_source(b, len(corners))
        assert np.allclose(got_a, -got_b, rtol=1e-9, atol=1e-12 * scale_of(corners, guard).max() ** 2)


@SETTINGS
@given(
    arrays(np.float64, (4, 2), elements=st.floats(-0.9, 0.9)),
    arrays(np.float64, (4,), elements=st.floats(0.5, 3.0)),
    arrays(np.float64, (4,), elements=st.floats(0.1, 0.9)),
    st.floats(-3.0, -1.1),
)
def test_neighbours_sharing_an_edge_across_the_near_plane_share_its_new_vertex(xy, w, depth, z_behind):
    # A, C, D in front of the near plane, B behind it; triangles ABC and BAD.
    z = depth * w  # inside: -w < z < w
    z[1] = z_behind * w[1]  # B: z < -w
    pts = np.concatenate([xy * w[:, None], z[:, None], w[:, None]], axis=1)
    a, b, c, d = pts
    assume(abs(np.cross(b[:3] - a[:3], c[:3] - a[:3])).max() > 1e-3)
    assume(abs(np.cross(b[:3] - a[:3], d[:3] - a[:3])).max() > 1e-3)
    pos = pts.copy()
    triangles = np.array([[0, 1, 2], [1, 0, 3]])
    result = clip_triangles(pos, np.zeros((4, 0)), triangles)
    ab = b - a

    def new_points_on_ab(i):
        used = result.positions[np.unique(result.triangles[result.source == i])]
        t = (used - a) @ ab / (ab @ ab)
        on = np.linalg.norm(used - (a + t[:, None] * ab), axis=1) <= 1e-9
        return {p.tobytes() for p in used[on & (t > 0)]}

    on_first, on_second = new_points_on_ab(0), new_points_on_ab(1)
    assert len(on_first) == 1  # where AB meets the near plane
    assert on_first == on_second  # bit for bit
    p = np.frombuffer(on_first.pop())
    assert p[2] == -p[3]


def test_vertices_behind_the_eye_and_at_w_zero_never_reach_the_output():
    corners = np.array([
        [[0.0, 0.0, 0.0, 1.0], [0.5, 0.0, 0.0, 0.0], [0.0, 0.5, 0.0, -1.0]],  # w = 1, 0, -1
        [[0.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 2.0]],  # two at w = 0
        [[0.0, 0.0, 0.0, -1.0], [1.0, 0.0, 0.0, -2.0], [0.0, 1.0, 0.0, 0.0]],  # none in front
        [[0.0, 0.0, 0.0, W_EPSILON], [1e-30, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]],
    ])
    result = run(corners, guard=(1e30, 1e30))
    assert np.all(result.positions[:, 3] >= W_EPSILON)
    assert 2 not in result.source.tolist()
    assert {0, 1} <= set(result.source.tolist())


def test_an_intersection_next_to_a_vertex_at_w_epsilon_keeps_w_positive():
    # B sits on the w plane just behind near, A far away: t rounds to 1, and
    # a + t (b - a) would give w = 1e10 - 1e10 = 0 where (1 - t) a + t b
    # gives B's w.
    big = 1e10
    corners = np.array([[[0.0, 0.0, 0.0, big], [0.0, 0.0, -2 * W_EPSILON, W_EPSILON], [0.5 * big, 0.0, 0.0, big]]])
    result = run(corners)
    assert len(result.triangles) >= 1
    assert np.all(result.positions[:, 3] >= W_EPSILON)


def test_triangles_wholly_outside_produce_nothing():
    corners = np.array([
        [[0.0, 0.0, 0.0, -1.0], [1.0, 0.0, 0.0, -1.0], [0.0, 1.0, 0.0, -1.0]],  # behind the eye
        [[-5.0, 0.0, 0.0, 1.0], [-6.0, 0.0, 0.0, 1.0], [-5.0, 1.0, 0.0, 1.0]],  # left of the guard band
        [[0.0, 0.0, 2.0, 1.0], [1.0, 0.0, 3.0, 1.0], [0.0, 1.0, 2.0, 1.0]],  # beyond far
        [[0.0, 0.0, -1.0, 1.0], [1.0, 0.0, -2.0, 1.0], [0.0, 1.0, -2.0, 1.0]],  # touches near at a point
    ])
    result = run(corners, np.ones((4, 3, 2), np.float32), guard=(2.0, 2.0))
    assert result.positions.shape == (0, 4) and result.attrs.shape == (0, 2)
    assert result.triangles.shape == (0, 3) and result.source.shape == (0,)
    assert result.attrs.dtype == np.float32


def test_vertices_on_a_plane_are_not_duplicated():
    # Two corners exactly on near, one in front: unchanged, no sliver.
    on = np.array([[[0.0, 0.0, -1.0, 1.0], [1.0, 0.0, -1.0, 1.0], [0.0, 1.0, 0.0, 1.0]]])
    result = run(on)
    assert result.positions.tobytes() == on.tobytes() and len(result.triangles) == 1
    # One corner on near, one in front, one behind: a triangle, no repeated vertex.
    mixed = np.array([[[0.0, 0.0, -1.0, 1.0], [1.0, 0.0, 0.0, 1.0], [0.0, 1.0, -3.0, 1.0]]])
    result = run(mixed)
    assert len(result.positions) == 3 and len(result.triangles) == 1
    assert len({r.tobytes() for r in result.positions}) == 3


def test_sources_ascend_and_each_fan_is_contiguous_and_starts_at_its_first_vertex():
    rng = np.random.default_rng(7)
    corners = rng.uniform(-3.0, 3.0, (300, 3, 4))
    corners[..., 3] = rng.uniform(-1.0, 3.0, (300, 3))
    result = run(corners, guard=(1.5, 1.5))
    src = result.source
    assert src.dtype == np.int64 and result.triangles.dtype == np.int64
    assert np.all(np.diff(src) >= 0)
    for i in np.unique(src):
        fan = result.triangles[src == i]
        assert np.all(fan[:, 0] == fan[0, 0])
        assert np.all(fan[1:, 1] == fan[:-1, 2])  # (0, j-1, j)
        assert fan[0, 1] == fan[0, 0] + 1
    # Vertices follow the fans: each source's vertices are one contiguous run.
    first = result.triangles[:, 0]
    assert np.all(np.diff(first) >= 0)


def test_indices_into_shared_vertex_arrays_and_inside_triangles_mixed_in():
    pos = np.array([
        [0.0, 0.0, 0.0, 1.0],
        [0.5, 0.0, 0.0, 1.0],
        [0.0, 0.5, 0.0, 1.0],
        [0.0, 0.0, -3.0, 1.0],
    ])
    attrs = np.arange(8, dtype=np.float32).reshape(4, 2)
    triangles = np.array([[0, 1, 2], [0, 1, 3], [3, 2, 1]])
    result = clip_triangles(pos, attrs, triangles)
    assert result.source.tolist()[0] == 0 and sorted(set(result.source.tolist())) == [0, 1, 2]
    assert result.positions[result.triangles[0]].tobytes() == pos[[0, 1, 2]].tobytes()
    assert np.array_equal(result.attrs[result.triangles[0]], attrs[[0, 1, 2]])


def test_empty_input():
    result = clip_triangles(np.zeros((0, 4)), np.zeros((0, 3), np.float32), np.zeros((0, 3), np.int64))
    assert result.positions.shape == (0, 4) and result.positions.dtype == np.float64
    assert result.attrs.shape == (0, 3) and result.attrs.dtype == np.float32
    assert result.triangles.shape == (0, 3) and result.source.shape == (0,)
    assert classify(np.zeros((0, 3), np.int64), np.zeros(0, np.uint16)).shape == (0,)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(pos_clip=np.zeros((3, 3))), "pos_clip"),
        (dict(pos_clip=np.zeros((3, 4), np.float32)), "pos_clip"),
        (dict(pos_clip=np.array([[0.0, 0.0, 0.0, np.nan]] * 3)), "pos_clip"),
        (dict(attrs=np.zeros((2, 1))), "attrs"),
        (dict(attrs=np.zeros((3, 1), np.int32)), "attrs"),
        (dict(triangles=np.zeros((1, 4), np.int64)), "triangles"),
        (dict(triangles=np.zeros((1, 3))), "triangles"),
        (dict(triangles=np.array([[0, 1, 3]])), "triangles"),
        (dict(triangles=np.array([[0, -1, 2]])), "triangles"),
        (dict(guard=(0.5, 1.0)), "guard"),
        (dict(guard=(1.0,)), "guard"),
        (dict(guard=(np.inf, 1.0)), "guard"),
    ],
)
def test_bad_input_is_refused_by_name(kwargs, name):
    args = dict(
        pos_clip=np.array([[0.0, 0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 1.0], [0.0, 1.0, -3.0, 1.0]]),
        attrs=np.zeros((3, 1)),
        triangles=np.array([[0, 1, 2]]),
        guard=(1.0, 1.0),
    )
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        clip_triangles(**args)


def test_outcodes_and_classify_refuse_bad_input():
    with pytest.raises(ValueError, match="pos_clip"):
        outcodes(np.zeros((2, 3)))
    with pytest.raises(ValueError, match="guard"):
        outcodes(np.zeros((2, 4)), guard=(0.0, 1.0))
    with pytest.raises(ValueError, match="codes"):
        classify(np.zeros((1, 3), np.int64), np.zeros(3))
    with pytest.raises(ValueError, match="triangles"):
        classify(np.array([[0, 1, 5]]), np.zeros(3, np.uint16))


def test_module_exports():
    for name in ("outcodes", "classify", "clip_triangles", "Clipped", "W_EPSILON", "PLANE_ORDER"):
        assert hasattr(clip, name)
