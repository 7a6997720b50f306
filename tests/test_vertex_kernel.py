"""``kernels.vertex.transform`` against NumPy doing the same arithmetic, bit for bit.

The transform runs as one vectorised loop per block of
``TRANSFORM_BLOCK`` vertices; every vertex must still get exactly the
scalar formulas' bits: the clipper (``clip_positions``) and the outcodes of
``raster.clip`` rely on it, and setup reads the snapped x, y.  NumPy's
element-wise float64 operations are IEEE operations one at a time, so the
reference below sums in the kernel's order without fused multiply-adds.
"""

import numpy as np
import pytest

from kernels import vertex
from raster import clip, transform

WINDOW = np.array([320.0, 320.0, 240.0, 240.0, 0.5, 0.5])  # a 640x480 viewport, depth range [0, 1]
GUARD = np.array([64.0, 48.0])


def _times(m, x, y, z, w):
    return tuple(m[r, 0] * x + m[r, 1] * y + m[r, 2] * z + m[r, 3] * w for r in range(4))


def _snap(v):
    s = v * 256.0 + 0.5
    valid = np.abs(s) < 2.0 ** 30
    return np.where(valid, np.floor(np.where(valid, s, 0.0)), 2 ** 30).astype(np.int32)


def _outcodes(x, y, z, w, gx, gy):
    bits = ((vertex.LEFT, x < -w), (vertex.RIGHT, x > w), (vertex.BOTTOM, y < -w), (vertex.TOP, y > w),
            (vertex.NEAR, z < -w), (vertex.FAR, z > w), (vertex.GUARD_LEFT, x < -(gx * w)),
            (vertex.GUARD_RIGHT, x > gx * w), (vertex.GUARD_BOTTOM, y < -(gy * w)), (vertex.GUARD_TOP, y > gy * w),
            (vertex.W_MIN, ~(w >= vertex.W_EPSILON)),
            (vertex.NONFINITE, ~(np.isfinite(x) & np.isfinite(y) & np.isfinite(z) & np.isfinite(w))))
    codes = np.zeros(len(x), np.uint16)
    for bit, outside in bits:
        codes |= np.where(outside, np.uint16(bit), np.uint16(0))
    return codes


def _reference(pos, eye_from_object, clip_from_eye):
    with np.errstate(all="ignore"):
        x, y, z, w = _times(clip_from_eye, *_times(eye_from_object, *pos.T))
        ok = w >= vertex.W_EPSILON
        q = 1.0 / w
        window = np.stack([WINDOW[0] + WINDOW[1] * (x * q), WINDOW[2] + WINDOW[3] * (y * q),
                           WINDOW[4] + WINDOW[5] * (z * q), q], axis=1)
        window[~ok] = 0.0
        return (np.stack([x, y, z, w], axis=1), window, np.stack([_snap(window[:, 0]), _snap(window[:, 1])], axis=1),
                _outcodes(x, y, z, w, *GUARD))


def _hostile_positions(rng, n):
    """Positions from 1e-3 to 1e6 units, some behind the eye, and some NaN, infinite, huge or signed zeros."""
    pos = rng.normal(size=(n, 4)) * 10.0 ** rng.uniform(-3, 6, size=(n, 1))
    pos[rng.random(n) < 0.5, 3] = 1.0
    bad = rng.random((n, 4)) < 0.02
    pos[bad] = rng.choice([np.nan, np.inf, -np.inf, 0.0, -0.0, 1e308, -1e308], size=bad.sum())
    return np.ascontiguousarray(pos)


B = vertex.TRANSFORM_BLOCK


@pytest.mark.parametrize("n", [1, 7, B - 1, B, B + 1, 3 * B + 5])
@pytest.mark.parametrize("projection", ["perspective", "ortho"])
def test_transform_gives_the_scalar_arithmetic_bits_for_every_vertex(n, projection):
    rng = np.random.default_rng(n)
    pos = _hostile_positions(rng, n)
    eye_from_object = np.asarray(transform.look_at((2.0, 3.0, 6.0), (0.1, -0.2, 0.0), (0.0, 1.0, 0.0)), np.float64)
    clip_from_eye = np.asarray(transform.perspective(50.0, 4 / 3, 0.1, 100.0) if projection == "perspective"
                               else transform.ortho(-4.0, 4.0, -3.0, 3.0, 0.5, 50.0), np.float64)
    pos_window = np.full((n, 4), 7.0)
    xy_fixed = np.full((n, 2), 7, np.int32)
    codes = np.full(n, 7, np.uint16)
    vertex.transform(pos, eye_from_object, clip_from_eye, WINDOW, GUARD, pos_window, xy_fixed, codes)

    pos_clip, window, fixed, expected_codes = _reference(pos, eye_from_object, clip_from_eye)
    assert pos_window.tobytes() == window.tobytes()
    np.testing.assert_array_equal(xy_fixed, fixed)
    np.testing.assert_array_equal(codes, expected_codes)
    # The clipper's positions and outcodes are the transform's.
    kernel_clip = np.empty((n, 4))
    vertex.clip_positions(pos, eye_from_object, clip_from_eye, kernel_clip)
    assert kernel_clip.tobytes() == pos_clip.tobytes()
    finite = np.isfinite(pos_clip).all(axis=1)
    with np.errstate(over="ignore"):  # guard * w overflows to inf for the huge positions, as in the kernel
        np.testing.assert_array_equal(codes[finite], clip.outcodes(pos_clip[finite], GUARD))
    assert (codes[~finite] & vertex.NONFINITE).all()


def test_transform_refuses_arrays_of_the_wrong_shape():
    pos = np.zeros((4, 4))
    m = np.eye(4)
    with pytest.raises(ValueError, match="pos_object"):
        vertex.transform(np.zeros((4, 3)), m, m, WINDOW, GUARD, np.zeros((4, 4)), np.zeros((4, 2), np.int32),
                         np.zeros(4, np.uint16))
    with pytest.raises(ValueError, match="xy_fixed"):
        vertex.transform(pos, m, m, WINDOW, GUARD, np.zeros((4, 4)), np.zeros((4, 3), np.int32),
                         np.zeros(4, np.uint16))
