"""``x ** y`` for the lighting equation, in a form LLVM vectorises.

``x ** y`` in Numba is a call of libm's ``pow``: about 20 ns, and a loop
that calls it is not vectorised (no vector library is linked), so per-pixel
and per-vertex lighting ran one point at a time.  The lighting equation only
raises non-negative numbers (a clamped cosine, above 1 only for a normal
longer than 1) to exponents in [0, 128] (shininess, spot exponent), where
``exp2(y * log2(x))`` with the two polynomials below is within 1e-13
(relative) of ``pow`` in float64 — far below the 8-bit colours it feeds — and
is straight-line arithmetic on bits that vectorises.
"""

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic

_PIECE = dict(forceinline=True, error_model="numpy")

_SQRT2 = np.sqrt(2.0)
_LOG2E = 1.0 / np.log(2.0)
_LN2 = np.log(2.0)
_MIN_NORMAL = np.finfo(np.float64).tiny
_EXP_LIMIT = 1100.0  # beyond the float64 range: exp2 is 0 below -1100 and inf above 1100
_MANTISSA = np.int64(0x000FFFFFFFFFFFFF)
_ONE_BITS = np.int64(0x3FF0000000000000)
# ln(m) = 2 s (1 + s^2/3 + s^4/5 + ...), s = (m - 1) / (m + 1), |s| <= 0.1716 for m in [sqrt(1/2), sqrt(2)):
# nine terms leave a relative error below 1e-16.
_LOG_TERMS = tuple(1.0 / (2 * k + 1) for k in range(9))
# e^g for |g| <= ln(2) / 2 by Taylor to g^14: the next term is below 4e-18.
_EXP_TERMS = tuple(1.0 / float(np.prod(np.arange(1, k + 1))) for k in range(15))


@intrinsic
def _f64_bits(typingctx, x):
    if x != types.float64:
        return None

    def codegen(context, builder, sig, args):
        return builder.bitcast(args[0], ir.IntType(64))

    return types.int64(types.float64), codegen


@intrinsic
def _bits_f64(typingctx, b):
    if b != types.int64:
        return None

    def codegen(context, builder, sig, args):
        return builder.bitcast(args[0], ir.DoubleType())

    return types.float64(types.int64), codegen


@njit(**_PIECE)
def _horner(terms, x):
    """sum(terms[k] * x**k), highest term first (a constant-length loop LLVM unrolls)."""
    p = terms[len(terms) - 1]
    for k in range(len(terms) - 2, -1, -1):
        p = p * x + terms[k]
    return p


@njit(**_PIECE)
def log2_normal(x):
    """log2 of a positive, normal, finite float64."""
    bits = _f64_bits(x)
    e = np.float64((bits >> 52) - 1023)
    m = _bits_f64((bits & _MANTISSA) | _ONE_BITS)  # in [1, 2)
    big = m > _SQRT2
    m = m * 0.5 if big else m
    e = e + 1.0 if big else e
    s = (m - 1.0) / (m + 1.0)
    s2 = s * s
    p = _horner(_LOG_TERMS, s2)
    return e + 2.0 * s * p * _LOG2E


@njit(**_PIECE)
def exp2(t):
    """2 ** t (NaN taken as -inf): 0 below the normal float64 range, inf above it."""
    t = t if t > -_EXP_LIMIT else -_EXP_LIMIT
    t = t if t < _EXP_LIMIT else _EXP_LIMIT
    k = np.floor(t + 0.5)
    g = (t - k) * _LN2  # |g| <= ln(2) / 2
    p = _horner(_EXP_TERMS, g)
    ki = np.int64(k)
    # 2 ** k from its exponent bits inside the normal range; 0 below it (no subnormals), inf above.
    scale = _bits_f64((min(max(ki, -1023), 1024) + 1023) << 52)
    return p * scale if ki >= -1022 else 0.0


@njit(**_PIECE)
def pow_nonneg(x, y):
    """x ** y for x >= 0 and y >= 0, with 0 ** 0 = 1 (as pow and GL have it).

    x below the smallest normal float64 is taken as 0, x above 1e308 as
    1e308.  Both results are computed and one is selected: a branch here
    kept the loops that call it from vectorising (points were lit one at a
    time, about 14 ns each for the power alone).
    """
    power = exp2(y * log2_normal(min(max(x, _MIN_NORMAL), 1e308)))
    small = 1.0 if y == 0.0 else 0.0
    return power if x >= _MIN_NORMAL else small


# The largest whole exponent ``pow_whole`` takes: GL's shininess and spot exponent are at most 128.
WHOLE_POWER_MAX = 128.0


@njit(**_PIECE)
def pow_whole(x, m):
    """x ** m for a whole number m in [0, 128] (``WHOLE_POWER_MAX``), by squaring: eight steps.

    Within a few units in the last place of ``pow`` (each step rounds once),
    about a third of the work of ``pow_nonneg``'s polynomials; 0 ** 0 = 1.
    The bits of m are the same for every point of a loop, so the selects
    vectorise.
    """
    result = 1.0
    square = x
    for bit in range(8):
        result = result * square if (m >> bit) & 1 else result
        square = square * square
    return result
