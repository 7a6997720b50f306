"""The accuracy report's references against hand-computed values, and its machinery on a tiny scene.

``bench/references.py`` is the yardstick of ``python -m bench.accuracy``; a
wrong reference would make every figure in the report wrong, so each one is
checked here against answers worked out by hand.
"""

import csv

import numpy as np
import pytest

from bench import accuracy as acc
from bench import references as ref


def test_half_pixel_triangle_covers_half_a_pixel():
    cover = ref.triangle_coverage([[[0, 0], [1, 0], [1, 1]]], 2, 2)
    assert cover == pytest.approx(np.array([[0.5, 0.0], [0.0, 0.0]]))


def test_coverage_of_a_right_triangle_over_four_pixels():
    # (0,0), (2,0), (0,2): the diagonal x + y = 2 halves pixel (1,0) and (0,1) and misses (1,1).
    cover = ref.triangle_coverage([[[0, 0], [0, 2], [2, 0]]], 2, 2)  # clockwise on purpose
    assert cover == pytest.approx(np.array([[1.0, 0.5], [0.5, 0.0]]))


def test_coverage_adds_up_to_the_area_and_two_halves_make_a_whole():
    tri = [[0.3, 0.2], [7.7, 1.1], [3.1, 6.9]]
    area = 0.5 * abs((7.7 - 0.3) * (6.9 - 0.2) - (3.1 - 0.3) * (1.1 - 0.2))
    assert ref.triangle_coverage([tri], 8, 8).sum() == pytest.approx(area, rel=1e-12)
    # A square 1.5 px across at (0.25, 0.25), cut along its diagonal: pixel (0, 0) is 0.75 x 0.75 covered.
    sq = [[[0.25, 0.25], [1.75, 0.25], [1.75, 1.75]], [[0.25, 0.25], [1.75, 1.75], [0.25, 1.75]]]
    cover = ref.triangle_coverage(sq, 2, 2)
    assert cover == pytest.approx(np.full((2, 2), 0.75 * 0.75))


def test_clip_convex_keeps_the_inside():
    square = np.array([[[0, 0], [1, 0], [1, 1], [0, 1]]], dtype=float)
    half = ref.clip_convex(square, np.array([[1.0, 0.0, 0.25]]))  # x <= 0.25
    assert ref.polygon_area(half)[0] == pytest.approx(0.25)
    corner = ref.clip_convex(square, np.array([[1.0, 1.0, 0.5]]))  # x + y <= 0.5
    assert ref.polygon_area(corner)[0] == pytest.approx(0.125)
    none = ref.clip_convex(square, np.array([[1.0, 0.0, -1.0]]))
    assert ref.polygon_area(none)[0] == 0.0


def test_checker_box_affine_against_hand_values():
    identity = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    # One texel per pixel, 1-texel cells: the checkerboard itself, white at (0, 0).
    assert ref.checker_box_affine(identity, 4, 4, 1.0) == pytest.approx((np.indices((4, 4)).sum(0) % 2 == 0).astype(float))
    # Shifted by half a cell: every pixel half white.
    shifted = np.array([[1.0, 0.0, 0.5], [0.0, 1.0, 0.0]])
    assert ref.checker_box_affine(shifted, 4, 2, 1.0) == pytest.approx(np.full((2, 4), 0.5))
    # Two cells across a pixel in s, one in t: half white whatever the phase.
    wide = np.array([[2.0, 0.0, 0.3], [0.0, 1.0, 0.0]])
    assert ref.checker_box_affine(wide, 3, 3, 1.0) == pytest.approx(np.full((3, 3), 0.5))


def test_exact_and_sampled_checker_agree_on_a_sheared_map():
    m = np.array([[1.2, 0.4, 0.1], [-0.3, 0.9, 0.3]])
    exact = ref.checker_box_affine(m, 12, 12, 2.0)

    def texel(x, y):
        return m[0, 0] * x + m[0, 1] * y + m[0, 2], m[1, 0] * x + m[1, 1] * y + m[1, 2], np.ones(x.shape, bool)

    sampled, frac = ref.checker_box_sampled(texel, 12, 12, 2.0, n=48)
    assert np.all(frac == 1.0)
    assert np.abs(exact - sampled).max() < 0.01
    assert 0.3 < exact.mean() < 0.7 and exact.std() > 0.2  # not trivially uniform


def test_sphere_lighting_at_the_centre_pixel():
    """At the image centre the normal faces the eye: N.L = 1 for a light on the axis, N.H = 1."""
    from raster import transform

    proj = transform.perspective(40.0, 1.0, 0.5, 10.0)
    material = dict(emission=(0.05, 0, 0, 1), ambient=(0.2, 0.2, 0.2, 1), diffuse=(0.5, 0.3, 0.1, 1),
                    specular=(0.25, 0.25, 0.25, 1), shininess=30.0)
    light = dict(ambient=(0.1, 0.1, 0.1, 1), diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1))
    rgba, hit = ref.sphere_lighting(proj, (0, 0, -3), 1.0, (0, 0, 1), material, light, (0.2, 0.2, 0.2, 1), 9, 9)
    expected = np.array([0.05 + 0.04 + 0.02 + 0.5 + 0.25, 0.04 + 0.02 + 0.3 + 0.25, 0.04 + 0.02 + 0.1 + 0.25, 1.0])
    assert rgba[4, 4] == pytest.approx(expected)
    assert hit[4, 4] and not hit[0, 0] and np.all(rgba[0, 0] == 0)
    # A light from behind: no diffuse and no specular, ambient and emission only.
    back, _ = ref.sphere_lighting(proj, (0, 0, -3), 1.0, (0, 0, -1), material, light, (0.2, 0.2, 0.2, 1), 9, 9)
    assert back[4, 4, :3] == pytest.approx([0.11, 0.06, 0.06])


def test_image_error_and_pareto():
    reference = np.full((2, 2, 1), 100.0)
    img = np.zeros((2, 2, 4), np.uint8)
    img[..., 0] = [[100, 104], [97, 100]]
    rmse, max_abs, n = acc.image_error(img, reference, (0,))
    assert (rmse, max_abs, n) == (pytest.approx(np.sqrt((16 + 9) / 4)), 4.0, 4)
    rmse, max_abs, n = acc.image_error(img, reference, (0,), mask=np.array([[True, False], [False, True]]))
    assert (rmse, max_abs, n) == (0.0, 0.0, 2)
    rows = [dict(study="a", median_ms=1.0, rmse=5.0), dict(study="a", median_ms=2.0, rmse=1.0),
            dict(study="a", median_ms=3.0, rmse=2.0), dict(study="a", median_ms=1.0, rmse=6.0),
            dict(study="b", median_ms=9.0, rmse=9.0)]
    acc.mark_pareto(rows)
    assert [r["front"] for r in rows] == [True, True, False, False, True]


def test_report_on_a_tiny_edge_scene(tmp_path):
    study = acc.edges_study(24, 16)
    assert study.reference.shape == (16, 24, 1)
    assert 0 < study.reference.mean() < 255
    rows = acc.measure(study, repeats=1, log=lambda *_: None)
    one = next(r for r in rows if r["setting"] == "1 sample")
    # One sample per pixel is 0 or 255 where the coverage is fractional: a real error, bounded by 255.
    assert 5 < one["rmse"] < 128 and one["max_abs"] <= 255 and one["pixels"] == 24 * 16
    if acc.antialias_available():
        ssaa16 = next((r for r in rows if r["setting"] == "ssaa 16x"), None)
        assert ssaa16 is not None and ssaa16["rmse"] < one["rmse"] / 2
    paths = acc.write_report(rows, [study], tmp_path, "test")
    assert paths["png"].stat().st_size > 1000 and paths["png"].read_bytes()[:4] == b"\x89PNG"
    with open(paths["csv"]) as fh:
        table = list(csv.DictReader(fh))
    assert [t["setting"] for t in table] == [r["setting"] for r in rows]
    assert "## edges" in paths["md"].read_text() and "1 sample" in paths["md"].read_text()
