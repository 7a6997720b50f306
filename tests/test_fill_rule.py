"""Coverage is decided in integers with a top-left rule: exact small images and watertightness."""

import numpy as np
from hypothesis import given, settings, strategies as st

from raster import pipeline
from raster.framebuffer import Framebuffer
from tests.render_helpers import coverage, window_state


def _img(text):
    """An expected mask written top row first, as it looks."""
    rows = [r.strip() for r in text.strip().splitlines()]
    return np.array([[int(c) for c in r] for r in rows])[::-1]


def test_right_triangle_on_pixel_centres():
    # Legs along the centres of row 0 and column 0: the left and bottom edges are drawn, the
    # hypotenuse (a right edge) is not: llvmpipe's rule (tests/data/mesa_tolerance.md).
    got = coverage(8, 6, [(0.5, 0.5), (4.5, 0.5), (0.5, 4.5)], [[0, 1, 2]])
    want = _img("""
        00000000
        00000000
        10000000
        11000000
        11100000
        11110000
    """)
    np.testing.assert_array_equal(got, want)


def test_winding_does_not_change_coverage():
    a = coverage(8, 6, [(0.5, 0.5), (4.5, 0.5), (0.5, 4.5)], [[0, 1, 2]])
    b = coverage(8, 6, [(0.5, 0.5), (4.5, 0.5), (0.5, 4.5)], [[0, 2, 1]])
    np.testing.assert_array_equal(a, b)


def test_square_of_two_triangles_covers_each_pixel_once():
    # A 4x4 square with corners on pixel corners: exactly its 16 pixels, whichever diagonal.
    for tris in ([[0, 1, 2], [0, 2, 3]], [[0, 1, 3], [1, 2, 3]]):
        got = coverage(6, 6, [(1, 1), (5, 1), (5, 5), (1, 5)], tris)
        want = np.zeros((6, 6), int)
        want[1:5, 1:5] = 1
        np.testing.assert_array_equal(got, want)


def test_subpixel_triangle_between_centres_draws_nothing():
    got = coverage(4, 4, [(1.1, 1.1), (1.4, 1.1), (1.1, 1.4)], [[0, 1, 2]])
    assert got.sum() == 0


def test_snapping_is_eight_subpixel_bits():
    # A vertex 1/1024 pixel left of a centre snaps onto it; 1/256 pixel left stays off it.
    on = coverage(4, 3, [(0.5 - 1 / 1024, 0.0), (3.0, 0.0), (0.5 - 1 / 1024, 3.0)], [[0, 1, 2]])
    off = coverage(4, 3, [(0.5 + 1 / 256, 0.0), (3.0, 0.0), (0.5 + 1 / 256, 3.0)], [[0, 1, 2]])
    assert on[:, 0].all() and not off[:, 0].any()


def _counts(width, height, positions, triangles):
    """How many triangles covered each pixel centre, drawing each one on its own."""
    total = np.zeros((height, width), int)
    for tri in triangles:
        total += coverage(width, height, positions, [tri])
    return total


@st.composite
def square_triangulations(draw):
    """A jittered n x n grid over [0, S]^2 with a random diagonal per cell (a valid triangulation)."""
    n = draw(st.integers(2, 5))
    size = draw(st.integers(4, 20))
    cell = size / (n - 1)
    # Jitter in units of 1/256 pixel so vertices often land exactly on centres and edges on ties.
    steps = draw(st.lists(st.integers(-40, 40), min_size=2 * n * n, max_size=2 * n * n))
    pos = []
    for i in range(n):
        for j in range(n):
            x, y = i * cell, j * cell
            k = 2 * (i * n + j)
            if 0 < i < n - 1:
                x += steps[k] * cell / 256 * 0.9
            if 0 < j < n - 1:
                y += steps[k + 1] * cell / 256 * 0.9
            pos.append((round(x * 2) / 2 if draw(st.booleans()) else x, round(y * 2) / 2 if draw(st.booleans()) else y))
    tris = []
    for i in range(n - 1):
        for j in range(n - 1):
            a, b, c, d = i * n + j, (i + 1) * n + j, (i + 1) * n + j + 1, i * n + j + 1
            if draw(st.booleans()):
                tris += [[a, b, c], [a, c, d]]
            else:
                tris += [[a, b, d], [b, c, d]]
    return size, np.array(pos), np.array(tris)


@settings(max_examples=40, deadline=None)
@given(square_triangulations())
def test_triangulated_square_is_watertight(case):
    size, pos, tris = case
    # Snapped jittered vertices may fold a cell only if jitter exceeded half a cell; it cannot here.
    counts = _counts(size + 2, size + 2, pos + 1.0, tris)
    inside = np.zeros_like(counts)
    inside[1:size + 1, 1:size + 1] = 1
    np.testing.assert_array_equal(counts, inside)


def test_one_draw_equals_separate_draws():
    # Drawing the same mesh in one batch covers the same pixels as drawing its triangles one by one.
    pos = np.array([(0.3, 0.2), (7.7, 0.9), (4.1, 7.6), (0.2, 6.0)])
    tris = np.array([[0, 1, 2], [0, 2, 3]])
    np.testing.assert_array_equal(coverage(8, 8, pos, tris), np.minimum(_counts(8, 8, pos, tris), 1))
