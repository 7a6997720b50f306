"""Small kernel pieces checked on their own: the vectorisable powers and stack buffers."""

import numpy as np
import pytest
from numba import njit
from numba.core.errors import TypingError

from kernels.mathfn import WHOLE_POWER_MAX, exp2, log2_normal, pow_nonneg, pow_whole
from kernels.stack import stack_empty


@njit
def _pow_all(x, y, out):
    for i in range(x.size):
        out[i] = pow_nonneg(x[i], y[i])


def _pow(x, y):
    x = np.asarray(x, dtype=np.float64).ravel()
    y = np.broadcast_to(np.asarray(y, dtype=np.float64), x.shape).copy()
    out = np.empty_like(x)
    _pow_all(x, y, out)
    return out


def test_pow_matches_libm_where_lighting_uses_it():
    rng = np.random.default_rng(7)
    # Cosines in [0, 1] (and a little above, for normals longer than 1) to shininess and spot exponents.
    x = np.concatenate([rng.random(100_000), 1.0 + 0.5 * rng.random(1000), rng.random(1000) ** 40])
    y = np.concatenate([128.0 * rng.random(100_000), 128.0 * rng.random(1000), 3.0 * rng.random(1000)])
    got, want = _pow(x, y), x ** y
    normal = want > 1e-290  # below that the reference itself is subnormal
    assert np.max(np.abs(got[normal] - want[normal]) / want[normal]) < 1e-12
    assert np.all(got[~normal] < 1e-280)


@pytest.mark.parametrize("x, y, want", [
    (0.0, 0.0, 1.0),  # GL and C: 0 ** 0 = 1
    (0.0, 5.0, 0.0),
    (1e-320, 0.0, 1.0),  # subnormal x is 0
    (1e-320, 2.0, 0.0),
    (1.0, 128.0, 1.0),
    (0.5, 0.0, 1.0),
    (0.5, 1.0, 0.5),
    (0.25, 0.5, 0.5),
    (2.0, 10.0, 1024.0),
    (0.5, 2000.0, 0.0),  # below the float64 range
])
def test_pow_special_values(x, y, want):
    assert _pow([x], y)[0] == pytest.approx(want, rel=1e-14, abs=0.0)


@njit
def _pow_whole_all(x, m, out):
    for i in range(x.size):
        out[i] = pow_whole(x[i], m[i])


def test_pow_whole_matches_libm_for_every_whole_exponent():
    rng = np.random.default_rng(11)
    m = np.repeat(np.arange(int(WHOLE_POWER_MAX) + 1), 200)
    # Cosines in [0, 1], a little above 1 (normals longer than 1), exact 0 and 1.
    x = np.concatenate([rng.random(len(m) - 400), 1.0 + 0.5 * rng.random(200), np.zeros(100), np.ones(100)])
    got = np.empty_like(x)
    _pow_whole_all(x, m.astype(np.int64), got)
    want = x ** m.astype(np.float64)
    normal = want > 1e-290
    assert np.max(np.abs(got[normal] - want[normal]) / want[normal]) < 1e-14
    assert np.all(got[~normal] < 1e-280)
    few = np.empty(4)
    _pow_whole_all(np.array([0.0, 0.0, 0.5, 2.0]), np.array([0, 3, 0, 10]), few)
    assert few.tolist() == [1.0, 0.0, 1.0, 1024.0]  # 0 ** 0 = 1, as pow_nonneg and GL have it


@njit
def _log_exp(x):
    return log2_normal(x), exp2(-x)


def test_log2_and_exp2_pieces():
    for x in (1.0, 2.0, 0.75, 1e-300, 1e300, np.sqrt(2.0)):
        lg, ex = _log_exp(x)
        assert lg == pytest.approx(np.log2(x), rel=1e-14, abs=1e-15)
    assert _log_exp(1100.0)[1] == 0.0
    assert _log_exp(-1100.0)[1] == np.inf
    assert _log_exp(np.nan)[1] == 0.0  # NaN is taken as -inf


@njit
def _stack_roundtrip(values):
    buf = stack_empty(64, np.float32)
    for k in range(64):
        buf[k] = values[k] * np.float32(2.0)
    s = np.float32(0.0)
    for k in range(64):
        s += buf[k]
    return s, buf.shape[0]


def test_stack_buffer_holds_what_is_written():
    values = np.arange(64, dtype=np.float32)
    s, n = _stack_roundtrip(values)
    assert n == 64 and s == pytest.approx(2.0 * values.sum())


def test_stack_buffer_needs_a_literal_size():
    @njit
    def runtime_size(n):
        return stack_empty(n, np.float32).shape[0]

    with pytest.raises(TypingError):
        runtime_size(64)
    assert stack_empty(3, np.float32).shape == (3,)  # plain NumPy outside jitted code
