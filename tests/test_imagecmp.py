"""tests/imagecmp.py can fail, says why, and writes the pictures (no Mesa needed)."""

from __future__ import annotations

import numpy as np
import pytest

import imagecmp
from imagecmp import Tolerance


@pytest.fixture(autouse=True)
def _output_in_tmp(tmp_path, monkeypatch):
    monkeypatch.setenv("RASTER_TEST_OUTPUT", str(tmp_path))
    return tmp_path


def _square(x0=10, x1=30, size=40, colour=(200, 50, 20, 255)):
    im = np.zeros((size, size, 4), np.uint8)
    im[..., 3] = 255
    im[10:30, x0:x1] = colour
    return im


def test_identical_and_within_lsb_pass():
    a = _square()
    imagecmp.compare(a, a.copy(), imagecmp.EXACT)
    b = a.copy()
    b[..., :3] = np.clip(b[..., :3].astype(int) + 1, 0, 255)
    r = imagecmp.compare(a, b, Tolerance(lsb=1))
    assert r.n_bad == 0 and r.max_diff == 1
    with pytest.raises(AssertionError):
        imagecmp.compare(a, b, imagecmp.EXACT)


def test_fails_and_writes_pictures(_output_in_tmp):
    a = _square()
    b = a.copy()
    b[12, 15] = (0, 0, 255, 255)  # one wrong pixel inside the square
    b[20, 20, 0] = 203  # 3 LSB off
    with pytest.raises(AssertionError) as e:
        imagecmp.compare(a, b, Tolerance(lsb=1, max_bad_pixels=1), name="two_bad")
    msg = str(e.value)
    assert "2 pixels differ by more than 1 LSB (allowed 1)" in msg
    assert "max channel difference 235" in msg
    assert "(15, 12)" in msg and "(20, 20)" in msg  # (x, row from top)
    for suffix in ("actual", "expected", "diff"):
        p = _output_in_tmp / f"two_bad_{suffix}.png"
        assert p.exists() and str(p) in msg
    import imageio.v3 as iio

    diff = iio.imread(_output_in_tmp / "two_bad_diff.png")
    assert diff.shape == (40, 40, 3) and diff[12, 15].max() == 255 and diff[0, 0].max() == 0


def test_one_pixel_shift_is_explained_a_missing_dot_is_not():
    a = _square(10, 30)
    shifted = _square(11, 31)  # the square moved right by one pixel: 40 bad pixels
    r = imagecmp.diff_images(a, shifted)
    assert r.n_bad == 40 and r.n_unexplained == 0
    imagecmp.compare(a, shifted, Tolerance(max_bad_pixels=40, max_unexplained=0))
    with pytest.raises(AssertionError, match="40 pixels differ"):
        imagecmp.compare(a, shifted, Tolerance(max_bad_pixels=39, max_unexplained=40))
    # Without the shift excuse only the bad-pixel budget counts.
    imagecmp.compare(a, shifted, Tolerance(max_bad_pixels=40, shift=False))

    dot = a.copy()
    dot[5, 5] = (255, 255, 255, 255)  # an isolated feature only one image has
    r = imagecmp.diff_images(dot, a)
    assert r.n_bad == 1 and r.n_unexplained == 1
    with pytest.raises(AssertionError, match="1 of them not explained") as e:
        imagecmp.compare(dot, a, Tolerance(max_bad_pixels=10, max_unexplained=0), name="dot")
    assert "(5, 5)" in str(e.value)
    # The test is symmetric.
    assert imagecmp.diff_images(a, dot).n_unexplained == 1


def test_wrong_colour_everywhere_is_not_a_shift():
    a = _square()
    b = _square(colour=(100, 50, 20, 255))
    r = imagecmp.diff_images(a, b)
    assert r.n_bad == 400 and r.n_unexplained == 400
    with pytest.raises(AssertionError):
        imagecmp.compare(a, b)


def test_default_tolerance_rejects_a_missing_triangle():
    a = np.zeros((512, 512, 4), np.uint8)
    b = a.copy()
    yy, xx = np.mgrid[:512, :512]
    b[(xx > 100) & (yy > 100) & (xx - 100 + yy - 100 < 25)] = (255, 0, 0, 255)  # ~300 px
    with pytest.raises(AssertionError):
        imagecmp.compare(a, b)


def test_shape_and_dtype_are_checked():
    a = _square()
    with pytest.raises(AssertionError, match="shapes differ"):
        imagecmp.compare(a, a[:-1])
    with pytest.raises(TypeError):
        imagecmp.compare(a.astype(np.float32), a)


def test_compare_depth(_output_in_tmp):
    d = np.full((16, 16), 0.5, np.float32)
    e = d + np.float32(1e-7)
    assert imagecmp.compare_depth(d, e, atol=1e-6, max_bad_pixels=0) == 0
    e[3, 4] = 0.9
    e[7, 1] = np.nan
    assert imagecmp.compare_depth(d, e, atol=1e-6, max_bad_pixels=2) == 2
    with pytest.raises(AssertionError) as err:
        imagecmp.compare_depth(d, e, atol=1e-6, max_bad_pixels=1, name="z")
    msg = str(err.value)
    assert "2 depths differ" in msg and "(4, 3)" in msg and "(1, 7)" in msg
    assert (_output_in_tmp / "z_diff.png").exists() and (_output_in_tmp / "z_actual.png").exists()
