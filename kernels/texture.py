"""Texture sampling: wrap modes, nearest and bilinear filters, mip levels, level of detail.

The pyramid is built and packed by ``raster.texture``; this module samples it.
A packed texture is three arrays:

- ``texels``: (N,) uint32 RGBA8, red in the low byte (as ``kernels.shade.pack``),
  or (N, 4) float32 RGBA; every level one after the other.  Within a level
  texel (i, j) is at ``offset + j * width + i``: rows in GL's order, row
  j = 0 at t = 0 (the first row glTexImage2D reads, the bottom of a picture).
- ``levels``: (L, 3) int32 rows ``(offset, width, height)``, indexed by the
  absolute level number (GL's ``level``).  Rows outside ``[base, q]`` may be
  placeholders; nothing here reads them.
- ``params``: (PARAMS_WIDTH,) float32, laid out by the ``P_*`` indices below.

Each function is a small piece for the fragment kernel: scalars in, float32
scalars or tuples out, no allocation, usable in a ``prange`` body.  Filters and
wraps are the integer codes below; passed as constants (from the kernel's
literal feature key) their branches fold away.

Conventions, from the GL 2.1 specification (3.8.7-3.8.9):

- Texel centres are at half-integers: ``u = s * width`` and texel i covers
  ``[i, i + 1)``; nearest takes ``floor(u)``, bilinear the four texels around
  ``u - 1/2``, weighted by its fraction.
- ``lambda = log2(rho) + bias``, clamped to ``[min_lod, max_lod]``; ``rho`` is
  the larger Euclidean length of the two screen derivatives of ``(u, v)``, in
  texels of the base level.
- lambda <= c magnifies (``params[P_SWITCH]``); above c the minification
  filter chooses one level, or two to blend, between base and q.

Why the pieces look as they do (measured on the 2-core AVX-512 machine, see
PERF.md): they are ``forceinline`` (LLVM's alwaysinline), not Numba's
``inline="always"``: the same code, but ``sample`` compiled in 4 s instead of
110 s, because Numba re-types the caller at every IR-level inline.  Texel
indices, wraps and level rows stay 32-bit: a trilinear loop over an 8x8 block
then vectorises 8 lanes wide instead of 4 and ran 1.7x faster than with int64;
indices are unsigned, so Numba adds no negative-index wraparound.  A block
loop only vectorises when it stores into memory LLVM can prove separate from
the texel arrays (a stack buffer), because gathers have unknown bounds.
"""

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic, overload

from .stack import stack_empty

# Filters, in GL's order: GL_NEAREST_MIPMAP_NEAREST + i is code 2 + i.
NEAREST, LINEAR = 0, 1
NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST = 2, 3
NEAREST_MIPMAP_LINEAR, LINEAR_MIPMAP_LINEAR = 4, 5
FILTERS = (
    "nearest",
    "linear",
    "nearest_mipmap_nearest",
    "linear_mipmap_nearest",
    "nearest_mipmap_linear",
    "linear_mipmap_linear",
)
MAG_FILTERS = FILTERS[:2]

# Wrap modes.  CLAMP is GL_CLAMP: s is clamped to [0, 1] and a bilinear
# footprint reaching past the edge blends with the border colour.
REPEAT, CLAMP, CLAMP_TO_EDGE, MIRRORED_REPEAT = 0, 1, 2, 3
WRAPS = ("repeat", "clamp", "clamp_to_edge", "mirrored_repeat")

# params, float32
P_BORDER = 0  # 4 values: the border colour, rgba
P_MIN_LOD = 4  # GL_TEXTURE_MIN_LOD
P_MAX_LOD = 5  # GL_TEXTURE_MAX_LOD
P_LOD_BIAS = 6  # GL_TEXTURE_LOD_BIAS (object plus unit)
P_BASE_LEVEL = 7  # GL_TEXTURE_BASE_LEVEL
P_MAX_LEVEL = 8  # q: the last level sampled, min(max_level, base + floor(log2(larger side of base)))
P_SWITCH = 9  # c: lambda <= c magnifies
P_BASE_WIDTH = 10  # size of the base level, as float: the texel units of rho
P_BASE_HEIGHT = 11
PARAMS_WIDTH = 12

_PIECE = dict(forceinline=True, error_model="numpy")

_INV255 = np.float32(1.0 / 255.0)
_HALF = np.float32(0.5)
_ONE = np.float32(1.0)
_ZERO = np.float32(0.0)
_TWO = np.float32(2.0)
_INF = np.float32(np.inf)
# Above any lambda a level count can use (at most 15 levels), small enough to convert to int32.
_LAMBDA_CAP = np.float32(1024.0)


def is_mipmapped(min_filter: int) -> bool:
    return min_filter >= NEAREST_MIPMAP_NEAREST


def switch_over(min_filter: int, mag_filter: int) -> float:
    """c of GL 2.1 3.8.9: 0.5 for a LINEAR magnification with a NEAREST_MIPMAP_* minification, else 0.

    GL 3.1 and later allow c = 0 always, and Mesa (llvmpipe and softpipe) takes
    that; the kernel reads c from ``params[P_SWITCH]``, so the choice is the
    packer's (``raster.texture.Texture.packed``).
    """
    if mag_filter == LINEAR and min_filter in (NEAREST_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR):
        return 0.5
    return 0.0


# ---------------------------------------------------------------------------
# Texel fetch, RGBA8 or float32 rows, chosen when the kernel is typed.  The
# plain-Python bodies run under NUMBA_DISABLE_JIT.


def texel(texels, k):
    """RGBA of texel k (an unsigned index) as four float32."""
    if texels.ndim == 2:
        return texels[k, 0], texels[k, 1], texels[k, 2], texels[k, 3]
    v = int(texels[k])
    return tuple(np.float32((v >> (8 * c)) & 0xFF) * _INV255 for c in range(4))


@overload(texel, jit_options=_PIECE)
def _texel_jit(texels, k):
    if texels.ndim == 2:

        def rows(texels, k):
            return texels[k, 0], texels[k, 1], texels[k, 2], texels[k, 3]

        return rows

    # Each byte through int32: a uint32 converts to float32 by way of int64, which took
    # the vectorised loop to 64-bit lanes (vpmovzxdq + vcvtqq2ps) for every channel.
    def rgba8(texels, k):
        v = texels[k]
        return (
            np.float32(np.int32(v & np.uint32(0xFF))) * _INV255,
            np.float32(np.int32((v >> np.uint32(8)) & np.uint32(0xFF))) * _INV255,
            np.float32(np.int32((v >> np.uint32(16)) & np.uint32(0xFF))) * _INV255,
            np.float32(np.int32(v >> np.uint32(24))) * _INV255,
        )

    return rgba8


def float_bits(x):
    """The bits of a float32 as an int32."""
    return np.int32(np.float32(x).view(np.int32))


def bits_float(b):
    """The float32 with the bits of an int32."""
    return np.int32(b).view(np.float32)


@intrinsic
def _bitcast_f32_i32(typingctx, x):
    if x != types.float32:
        return None

    def codegen(context, builder, sig, args):
        return builder.bitcast(args[0], ir.IntType(32))

    return types.int32(types.float32), codegen


@intrinsic
def _bitcast_i32_f32(typingctx, b):
    if b != types.int32:
        return None

    def codegen(context, builder, sig, args):
        return builder.bitcast(args[0], ir.FloatType())

    return types.float32(types.int32), codegen


@overload(float_bits, jit_options=_PIECE)
def _float_bits_jit(x):
    return lambda x: _bitcast_f32_i32(np.float32(x))


@overload(bits_float, jit_options=_PIECE)
def _bits_float_jit(b):
    return lambda b: _bitcast_i32_f32(np.int32(b))


@njit(**_PIECE)
def texel_index(offset, width, i, j):
    """Where texel (i, j) of the level at ``offset`` is; unsigned, so no wraparound code."""
    return np.uint32(offset + j * width + i)


# ---------------------------------------------------------------------------
# Wrapping of integer texel coordinates (GL 2.1 3.8.8, table 3.19), in int32.
# The samplers first bring s into [0, 1] (or [0, 2] for mirrored repeat), so
# the coordinates reaching these lie within a period of the texture; each
# docstring gives the domain it handles.


@njit(**_PIECE)
def wrap_repeat(i, size):
    """i mod size, for i in [-size, 2 size)."""
    if i < 0:
        return np.int32(i + size)
    if i >= size:
        return np.int32(i - size)
    return np.int32(i)


@njit(**_PIECE)
def wrap_mirrored_repeat(i, size):
    """GL's mirror, (size - 1) - mirror((i mod 2 size) - size), for i in [-2 size, 4 size)."""
    period = np.int32(size + size)
    if i < 0:
        i = np.int32(i + period)
    elif i >= period:
        i = np.int32(i - period)
    if i >= size:
        return np.int32(period - 1 - i)
    return np.int32(i)


@njit(**_PIECE)
def wrap_clamp_to_edge(i, size):
    """clamp(i, 0, size - 1), for any i."""
    return np.int32(min(max(i, 0), size - 1))


@njit(**_PIECE)
def wrap_border(i, size):
    """i inside the texture, else -1 for the border colour (GL_CLAMP under a bilinear filter)."""
    if (i >= 0) & (i < size):
        return np.int32(i)
    return np.int32(-1)


@njit(**_PIECE)
def wrap(i, size, mode):
    """The integer wrap of ``mode``; GL_CLAMP as the bilinear filter needs it (index or -1)."""
    if mode == REPEAT:
        return wrap_repeat(i, size)
    if mode == MIRRORED_REPEAT:
        return wrap_mirrored_repeat(i, size)
    if mode == CLAMP_TO_EDGE:
        return wrap_clamp_to_edge(i, size)
    return wrap_border(i, size)


@njit(**_PIECE)
def reduce_coord(s, mode):
    """s brought into the period the integer wraps expect, NaN to 0.

    Repeat takes the fraction, mirrored repeat s mod 2, the clamps clamp to
    [0, 1], which changes no result: any s <= 0 gives the texel (or border)
    of s = 0, any s >= 1 that of s = 1.  It also keeps ``s * size`` small
    enough to convert to int32 whatever the interpolation produced.
    """
    if mode == REPEAT:
        s = s - np.floor(s)
    elif mode == MIRRORED_REPEAT:
        s = s - _TWO * np.floor(s * _HALF)
    hi = _TWO if mode == MIRRORED_REPEAT else _ONE
    s = s if s >= _ZERO else _ZERO  # NaN fails every comparison and goes to 0 here
    return s if s <= hi else hi


@njit(**_PIECE)
def nearest_index(s, size, mode):
    """The texel under s (GL 2.1 3.8.8): floor(s * size), wrapped.  GL_CLAMP acts as CLAMP_TO_EDGE."""
    s = reduce_coord(s, mode)
    i = np.int32(s * np.float32(size))  # s >= 0: truncation is floor
    if mode == REPEAT:
        return wrap_repeat(i, size)
    if mode == MIRRORED_REPEAT:
        return wrap_mirrored_repeat(i, size)
    return wrap_clamp_to_edge(i, size)


@njit(**_PIECE)
def linear_indices(s, size, mode):
    """(i0, i1, alpha) of the bilinear footprint: i0 = floor(s * size - 1/2), alpha its fraction.

    Under GL_CLAMP an index past the edge comes back as -1, the border.
    """
    s = reduce_coord(s, mode)
    u = s * np.float32(size) - _HALF
    fu = np.floor(u)
    alpha = u - fu
    i0 = np.int32(fu)
    return wrap(i0, size, mode), wrap(np.int32(i0 + 1), size, mode), alpha


# ---------------------------------------------------------------------------
# Filters on one level.


@njit(**_PIECE)
def _fetch_border(texels, offset, width, i, j, params):
    """Texel (i, j), or the border colour where i or j is -1."""
    inside = (i >= 0) & (j >= 0)
    r, g, b, a = texel(texels, texel_index(offset, width, max(i, 0), max(j, 0)))
    if inside:
        return r, g, b, a
    return params[P_BORDER], params[P_BORDER + 1], params[P_BORDER + 2], params[P_BORDER + 3]


@njit(**_PIECE)
def sample_nearest(texels, offset, width, height, s, t, wrap_s, wrap_t, params):
    """GL_NEAREST on the level at ``offset`` of ``width`` x ``height`` texels: rgba float32."""
    i = nearest_index(s, width, wrap_s)
    j = nearest_index(t, height, wrap_t)
    return texel(texels, texel_index(offset, width, i, j))


@njit(**_PIECE)
def sample_bilinear(texels, offset, width, height, s, t, wrap_s, wrap_t, params):
    """GL_LINEAR on one level (GL 2.1 eq. 3.26): rgba float32.

    tau = (1-a)(1-b) T[i0,j0] + a(1-b) T[i1,j0] + (1-a)b T[i0,j1] + ab T[i1,j1],
    a texel of index -1 (GL_CLAMP past the edge) being the border colour.
    """
    i0, i1, a = linear_indices(s, width, wrap_s)
    j0, j1, b = linear_indices(t, height, wrap_t)
    if wrap_s == CLAMP or wrap_t == CLAMP:
        r00, g00, b00, a00 = _fetch_border(texels, offset, width, i0, j0, params)
        r10, g10, b10, a10 = _fetch_border(texels, offset, width, i1, j0, params)
        r01, g01, b01, a01 = _fetch_border(texels, offset, width, i0, j1, params)
        r11, g11, b11, a11 = _fetch_border(texels, offset, width, i1, j1, params)
    else:
        r00, g00, b00, a00 = texel(texels, texel_index(offset, width, i0, j0))
        r10, g10, b10, a10 = texel(texels, texel_index(offset, width, i1, j0))
        r01, g01, b01, a01 = texel(texels, texel_index(offset, width, i0, j1))
        r11, g11, b11, a11 = texel(texels, texel_index(offset, width, i1, j1))
    a1 = _ONE - a
    b1 = _ONE - b
    w00 = a1 * b1
    w10 = a * b1
    w01 = a1 * b
    w11 = a * b
    return (
        w00 * r00 + w10 * r10 + w01 * r01 + w11 * r11,
        w00 * g00 + w10 * g10 + w01 * g01 + w11 * g11,
        w00 * b00 + w10 * b10 + w01 * b01 + w11 * b11,
        w00 * a00 + w10 * a10 + w01 * a01 + w11 * a11,
    )


@njit(**_PIECE)
def sample_level(texels, levels, params, level, s, t, linear, wrap_s, wrap_t):
    """Nearest (``linear`` false) or bilinear filtering of mip level ``level``."""
    row = np.uint32(level)
    offset = levels[row, 0]
    width = levels[row, 1]
    height = levels[row, 2]
    if linear:
        return sample_bilinear(texels, offset, width, height, s, t, wrap_s, wrap_t, params)
    return sample_nearest(texels, offset, width, height, s, t, wrap_s, wrap_t, params)


# ---------------------------------------------------------------------------
# Level of detail.


@njit(**_PIECE)
def fast_log2(x):
    """llvmpipe's lp_build_fast_log2: floor(log2 x) - 1 + x / 2**floor(log2 x).

    Piecewise linear between powers of two, exact at them, up to 0.086 below
    log2 in between.  For normal, positive, finite x; bit arithmetic only, so
    it vectorises where log2 (a libm call here) does not.
    """
    bits = float_bits(x)
    exponent = np.float32(((bits >> 23) & 0xFF) - 128)  # floor(log2 x) - 1
    mantissa = bits_float(np.int32((bits & 0x007FFFFF) | 0x3F800000))  # in [1, 2)
    return exponent + mantissa


@njit(**_PIECE)
def lod_from_rho2(rho2, params, approx):
    """lambda from rho squared: 0.5 log2(rho2) + bias, clamped to [min_lod, max_lod].

    ``approx`` takes llvmpipe's piecewise-linear ``fast_log2`` for log2.  A
    rho2 of zero (or NaN) gives min_lod, an infinite one (derivatives that
    overflow float32) max_lod: log2's limits, and what llvmpipe draws (the
    last level for infinite derivatives, measured in tests/test_stiff.py).
    """
    lo = params[P_MIN_LOD]
    hi = params[P_MAX_LOD]
    if (rho2 > _ZERO) & (rho2 < _INF):
        if approx:
            lam = _HALF * fast_log2(rho2) + params[P_LOD_BIAS]
        else:
            lam = _HALF * np.log2(rho2) + params[P_LOD_BIAS]
    elif rho2 == _INF:
        lam = hi
    else:
        lam = lo
    lam = lam if lam <= hi else hi
    return lam if lam >= lo else lo


@njit(**_PIECE)
def lod(dudx, dvdx, dudy, dvdy, params):
    """lambda of GL 2.1 eq. 3.18-3.21 from the derivatives of (u, v), in texels of the base level.

    rho = max(sqrt(dudx^2 + dvdx^2), sqrt(dudy^2 + dvdy^2)), exact log2.
    """
    rho2 = max(dudx * dudx + dvdx * dvdx, dudy * dudy + dvdy * dvdy)
    return lod_from_rho2(rho2, params, False)


@njit(**_PIECE)
def quad_rho2(s00, t00, s10, t10, s01, t01, width, height):
    """rho squared of a 2x2 quad by llvmpipe's rule (lp_build_rho without rho_approx).

    Forward differences from the quad's first pixel (00) to its x neighbour
    (10) and its y neighbour (01), in normalised coordinates, scaled to texels
    of the base level: max(dsdx^2 + dtdx^2, dsdy^2 + dtdy^2).  llvmpipe's
    first pixel is the top-left one of a quad aligned in its top-down
    framebuffer, the y neighbour the pixel below it on screen.
    """
    dudx = (s10 - s00) * width
    dvdx = (t10 - t00) * height
    dudy = (s01 - s00) * width
    dvdy = (t01 - t00) * height
    return max(dudx * dudx + dvdx * dvdx, dudy * dudy + dvdy * dvdy)


@njit(**_PIECE)
def quad_lod(s00, t00, s10, t10, s01, t01, params, approx):
    """One lambda for a whole 2x2 quad (``quad_rho2``); ``approx`` as in ``lod_from_rho2``.

    llvmpipe (GALLIVM_PERF unset) blends two levels with the fraction of
    0.5 * fast_log2(rho2): ``approx=True`` matches it.  Its nearest level and
    its magnification test come out the same either way, fast_log2 being
    exact at powers of two.
    """
    rho2 = quad_rho2(s00, t00, s10, t10, s01, t01, params[P_BASE_WIDTH], params[P_BASE_HEIGHT])
    return lod_from_rho2(rho2, params, approx)


# ---------------------------------------------------------------------------
# Level selection (GL 2.1 3.8.8, "Mipmapping").


@njit(**_PIECE)
def level_nearest(lam, base, q):
    """*_MIPMAP_NEAREST: base for lambda <= 1/2, else base + ceil(lambda + 1/2) - 1, at most q."""
    if not lam > _HALF:  # NaN too
        return np.int32(base)
    lam = lam if lam <= _LAMBDA_CAP else _LAMBDA_CAP
    d = np.int32(base + np.int32(np.ceil(lam + _HALF)) - 1)
    return d if d <= q else np.int32(q)


@njit(**_PIECE)
def levels_linear(lam, base, q):
    """*_MIPMAP_LINEAR: (d1, d2, f), d1 = base + floor(lambda), d2 = d1 + 1, f = frac(lambda).

    Both levels are q, and f is 0, once base + lambda reaches q.
    """
    lam = lam if lam >= _ZERO else _ZERO  # NaN too
    lam = lam if lam <= _LAMBDA_CAP else _LAMBDA_CAP
    fl = np.floor(lam)
    d1 = np.int32(base + np.int32(fl))
    if d1 >= q:
        return np.int32(q), np.int32(q), _ZERO
    return d1, np.int32(d1 + 1), lam - fl


# Which side of the switch-over a lambda is known to be on.  EITHER decides per
# lambda; the raster kernel passes MINIFIED or MAGNIFIED for a block whose quads
# all fall on one side, so that a filter pair with a nearest and a linear member
# runs one filter there instead of both (a branch-free loop computes both).
EITHER, MINIFIED, MAGNIFIED = 0, 1, 2


@njit(**_PIECE)
def filter_linear(min_filter):
    """Whether a minification filter filters bilinearly within a level."""
    return min_filter == LINEAR or min_filter == LINEAR_MIPMAP_NEAREST or min_filter == LINEAR_MIPMAP_LINEAR


@njit(**_PIECE)
def is_magnified(lam, params):
    """lambda <= c: the magnification filter (NaN is minified)."""
    return lam <= params[P_SWITCH]


@njit(**_PIECE)
def select_levels_on(lam, params, min_filter, mag_filter, side):
    """``select_levels`` with ``side`` (EITHER, MINIFIED, MAGNIFIED) known beforehand."""
    base = np.int32(params[P_BASE_LEVEL])
    if side == MINIFIED:
        mag = False
    elif side == MAGNIFIED:
        mag = True
    else:
        mag = is_magnified(lam, params)
    linear = (mag_filter == LINEAR) if mag else filter_linear(min_filter)
    if min_filter == NEAREST_MIPMAP_NEAREST or min_filter == LINEAR_MIPMAP_NEAREST:
        d = level_nearest(lam, base, np.int32(params[P_MAX_LEVEL]))
        d1 = base if mag else d
        return d1, d1, _ZERO, linear
    if min_filter == NEAREST_MIPMAP_LINEAR or min_filter == LINEAR_MIPMAP_LINEAR:
        d1, d2, f = levels_linear(lam, base, np.int32(params[P_MAX_LEVEL]))
        if mag:
            return base, base, _ZERO, linear
        return d1, d2, f, linear
    return base, base, _ZERO, linear


@njit(**_PIECE)
def select_levels(lam, params, min_filter, mag_filter):
    """What lambda asks of a filter pair: (d1, d2, f, linear), without branching on lambda.

    Sample level d1 (and d2, blended by f, for the *_MIPMAP_LINEAR filters)
    with bilinear filtering if ``linear``, else nearest.  Magnification
    (lambda <= c) is level base, weight 0, the magnification filter.  One
    call per quad serves all four pixels of a quad.
    """
    return select_levels_on(lam, params, min_filter, mag_filter, EITHER)


@njit(**_PIECE)
def sample_on(texels, levels, params, s, t, lam, min_filter, mag_filter, wrap_s, wrap_t, side):
    """``sample`` with ``side`` (EITHER, MINIFIED, MAGNIFIED) known beforehand."""
    d1, d2, f, linear = select_levels_on(lam, params, min_filter, mag_filter, side)
    r1, g1, b1, a1 = sample_level(texels, levels, params, d1, s, t, linear, wrap_s, wrap_t)
    if min_filter == NEAREST_MIPMAP_LINEAR or min_filter == LINEAR_MIPMAP_LINEAR:
        r2, g2, b2, a2 = sample_level(texels, levels, params, d2, s, t, linear, wrap_s, wrap_t)
        f1 = _ONE - f
        return f1 * r1 + f * r2, f1 * g1 + f * g2, f1 * b1 + f * b2, f1 * a1 + f * a2
    return r1, g1, b1, a1


@njit(**_PIECE)
def sample(texels, levels, params, s, t, lam, min_filter, mag_filter, wrap_s, wrap_t):
    """The texture's colour at (s, t) for a given lambda: rgba float32 (GL 2.1 3.8.8-3.8.9)."""
    return sample_on(texels, levels, params, s, t, lam, min_filter, mag_filter, wrap_s, wrap_t, EITHER)


# ---------------------------------------------------------------------------
# RGBA8 filtering in 8.8 fixed point, llvmpipe's way (its AoS sampler, used for
# 8-bit formats under GL_REPEAT and GL_CLAMP_TO_EDGE): texel coordinates with 8
# fractional bits, rounded to nearest; weights of 8 bits; bilinear as three 1-D
# lerps, trilinear one more between the levels with weight trunc(256 f); each lerp
# rounds to 8 bits as llvmpipe's pmulhrsw does.  The bench's textured scenes then
# come out bit-identical to llvmpipe's (the float sampler was 1 LSB off on a third
# of their pixels).  Two channels share a 32-bit lane (0x00FF00FF), so a lerp of
# all four is two multiply-adds per weight instead of sixteen float operations.

_LOW = np.uint32(0x00FF00FF)
_HIGH = np.uint32(0xFF00FF00)
_ROUND = np.uint32(0x00800080)  # 128 in each 16-bit field


def packed_fixed(texels, wrap_s, wrap_t):
    """Whether ``sample_packed_on`` serves this texture and wrap pair (RGBA8, REPEAT or CLAMP_TO_EDGE)."""
    simple = (REPEAT, CLAMP_TO_EDGE)
    return texels.ndim == 1 and wrap_s in simple and wrap_t in simple


@overload(packed_fixed, jit_options=_PIECE)
def _packed_fixed_jit(texels, wrap_s, wrap_t):
    if texels.ndim != 1:
        return lambda texels, wrap_s, wrap_t: False

    def rgba8(texels, wrap_s, wrap_t):
        return ((wrap_s == REPEAT or wrap_s == CLAMP_TO_EDGE)
                and (wrap_t == REPEAT or wrap_t == CLAMP_TO_EDGE))

    return rgba8


@intrinsic
def _load_sext(typingctx, arr, k):
    """``arr[k]`` of a C-contiguous 1-D array at an int32 index known to be in range, addressed as
    data + sext(k): a vectorised loop of these becomes a gather with 32-bit indices (vpgatherdd).

    Numba's own indexing widens the index to int64 first (zero-extending an
    unsigned one), and the loop then did its index arithmetic in 64-bit lanes
    and gathered with 64-bit indices (vpmovzxdq, vpmuldq, vpgatherqd).
    """
    if not (isinstance(arr, types.Array) and arr.ndim == 1 and arr.layout == "C" and k == types.int32):
        return None

    def codegen(context, builder, sig, args):
        data = context.make_array(sig.args[0])(context, builder, args[0]).data
        return builder.load(builder.gep(data, [builder.sext(args[1], ir.IntType(64))], inbounds=True))

    return arr.dtype(arr, k), codegen


@njit(**_PIECE)
def texel_index32(offset, width, i, j):
    """``texel_index`` as an int32: every texel index fits (MAX_SIZE 16384 with its pyramid is 358 M texels)."""
    return np.int32(offset + j * width + i)


def texel_packed(texels, k):
    """Texel k (an int32 from ``texel_index32``) as packed RGBA8 (only RGBA8 textures are sampled packed)."""
    return np.uint32(texels[k])


@overload(texel_packed, jit_options=_PIECE)
def _texel_packed_jit(texels, k):
    if texels.ndim != 1:
        return lambda texels, k: np.uint32(0)  # never called: packed_fixed is False
    if texels.layout == "C":
        return lambda texels, k: np.uint32(_load_sext(texels, np.int32(k)))
    return lambda texels, k: np.uint32(texels[k])


@njit(**_PIECE)
def lerp_packed(p0, p1, w):
    """p0 + (p1 - p0) w / 256 per 8-bit channel of two packed RGBA8, w in [0, 255], rounded.

    As (p0 (256 - w) + p1 w + 128) >> 8, which is llvmpipe's
    p0 + (((p1 - p0) w + 128) >> 8); each 16-bit field holds at most
    255 * 256 + 128, so channels never carry into each other, and each sum
    fits 32 bits.  Numba computes uint32 arithmetic in 64 bits; the sums are
    truncated to 32 before the shift so that LLVM keeps the vectorised lerps
    in 32-bit lanes (in 64-bit ones they took twice the instructions).
    """
    w = np.uint32(w)
    iw = np.uint32(np.uint32(256) - w)
    rb = np.uint32(np.uint32(p0 & _LOW) * iw + np.uint32(p1 & _LOW) * w + _ROUND)
    ag = np.uint32(np.uint32((p0 >> np.uint32(8)) & _LOW) * iw + np.uint32((p1 >> np.uint32(8)) & _LOW) * w + _ROUND)
    return np.uint32((np.uint32(rb >> np.uint32(8)) & _LOW) | (ag & _HIGH))


@njit(**_PIECE)
def linear_fixed(s, size, mode):
    """(i0, i1, weight) of llvmpipe's fixed-point bilinear footprint: u = round(256 s size) - 128,
    i0 = u >> 8 and the weight u & 255, wrapped (REPEAT or CLAMP_TO_EDGE)."""
    s = reduce_coord(s, mode)
    # int32 throughout (Numba widens int32 arithmetic to 64 bits, and the vectorised loop with it).
    u = np.int32(np.int32(np.rint(s * np.float32(np.int32(size) * np.int32(256)))) - np.int32(128))
    i0 = np.int32(u >> np.int32(8))
    w = np.int32(u & np.int32(255))
    if mode == REPEAT:
        return wrap_repeat(i0, size), wrap_repeat(np.int32(i0 + 1), size), w
    return wrap_clamp_to_edge(i0, size), wrap_clamp_to_edge(np.int32(i0 + 1), size), w


@njit(**_PIECE)
def level_packed(texels, offset, width, height, s, t, linear, wrap_s, wrap_t):
    """Nearest or fixed-point bilinear filtering of the level at ``offset``: packed RGBA8."""
    if linear:
        i0, i1, ws = linear_fixed(s, width, wrap_s)
        j0, j1, wt = linear_fixed(t, height, wrap_t)
        p00 = texel_packed(texels, texel_index32(offset, width, i0, j0))
        p10 = texel_packed(texels, texel_index32(offset, width, i1, j0))
        p01 = texel_packed(texels, texel_index32(offset, width, i0, j1))
        p11 = texel_packed(texels, texel_index32(offset, width, i1, j1))
        return lerp_packed(lerp_packed(p00, p10, ws), lerp_packed(p01, p11, ws), wt)
    i = nearest_index(s, width, wrap_s)
    j = nearest_index(t, height, wrap_t)
    return texel_packed(texels, texel_index32(offset, width, i, j))


@njit(**_PIECE)
def sample_level_packed(texels, levels, level, s, t, linear, wrap_s, wrap_t):
    """``level_packed`` of mip level ``level``."""
    row = np.uint32(level)
    return level_packed(texels, levels[row, 0], levels[row, 1], levels[row, 2], s, t, linear, wrap_s, wrap_t)


@njit(**_PIECE)
def sample_packed_on(texels, levels, params, s, t, lam, min_filter, mag_filter, wrap_s, wrap_t, side):
    """``sample_on`` for RGBA8 in llvmpipe's fixed point: packed RGBA8 (see ``packed_fixed``)."""
    d1, d2, f, linear = select_levels_on(lam, params, min_filter, mag_filter, side)
    p1 = sample_level_packed(texels, levels, d1, s, t, linear, wrap_s, wrap_t)
    if min_filter == NEAREST_MIPMAP_LINEAR or min_filter == LINEAR_MIPMAP_LINEAR:
        p2 = sample_level_packed(texels, levels, d2, s, t, linear, wrap_s, wrap_t)
        return lerp_packed(p1, p2, mip_weight(f))
    return p1


@njit(**_PIECE)
def mip_weight(f):
    """llvmpipe's 8-bit weight of the second level: trunc(256 f)."""
    return np.int32(f * np.float32(256.0))


@njit(**_PIECE)
def unorm8(p, shift):
    """Channel ``shift`` // 8 of packed RGBA8 as a float32 in [0, 1]."""
    return np.float32(np.int32((p >> np.uint32(shift)) & np.uint32(0xFF))) * _INV255


# ---------------------------------------------------------------------------
# A block of 8x8 pixels, one lambda per 2x2 quad.


@njit(**_PIECE)
def quad_of(k):
    """The 2x2 quad (0..15, row-major over the block) of pixel k of an 8x8 block."""
    return ((k >> 4) << 2) | ((k & 7) >> 1)


@njit(**_PIECE)
def sample_block_one_level(texels, levels, params, ts, tt, lam, tr, tg, tb, ta, min_filter, mag_filter, wrap_s,
                           wrap_t, side):
    """``sample_block`` of a mipmapped RGBA8 texture whose 16 quads all take the same levels (most blocks):
    the level rows are read once, and a pixel gathers only its quad's weight.  False (nothing written)
    where the quads differ.

    Per-pixel level selection and level-row gathers cost about as much as the
    bilinear filter itself (LINEAR_MIPMAP_NEAREST against LINEAR).
    """
    e1, e2, g, lin = select_levels_on(lam[0], params, min_filter, mag_filter, side)
    same = True
    blend = False
    wq = stack_empty(16, np.int32)
    for q in range(16):
        d1, d2, f, linear = select_levels_on(lam[q], params, min_filter, mag_filter, side)
        same &= (d1 == e1) & (d2 == e2) & (linear == lin)
        wq[q] = mip_weight(f)
        blend |= wq[q] != 0
    if not same:
        return False
    r1 = np.uint32(e1)
    o1, w1, h1 = levels[r1, 0], levels[r1, 1], levels[r1, 2]
    if (min_filter == NEAREST_MIPMAP_LINEAR or min_filter == LINEAR_MIPMAP_LINEAR) and blend:
        r2 = np.uint32(e2)
        o2, w2, h2 = levels[r2, 0], levels[r2, 1], levels[r2, 2]
        for k in range(64):
            p = level_packed(texels, o1, w1, h1, ts[k], tt[k], lin, wrap_s, wrap_t)
            p = lerp_packed(p, level_packed(texels, o2, w2, h2, ts[k], tt[k], lin, wrap_s, wrap_t), wq[quad_of(k)])
            tr[k] = unorm8(p, 0)
            tg[k] = unorm8(p, 8)
            tb[k] = unorm8(p, 16)
            ta[k] = unorm8(p, 24)
        return True
    # No quad blends (every weight trunc(256 f) is 0, as for a lambda that is a whole number): the
    # second level's lerp would give the first level's texel exactly, and llvmpipe skips it too
    # (lp_build_sample_mipmap's need_lerp).
    for k in range(64):
        p = level_packed(texels, o1, w1, h1, ts[k], tt[k], lin, wrap_s, wrap_t)
        tr[k] = unorm8(p, 0)
        tg[k] = unorm8(p, 8)
        tb[k] = unorm8(p, 16)
        ta[k] = unorm8(p, 24)
    return True


@njit(**_PIECE)
def sample_block(texels, levels, params, ts, tt, lam, tr, tg, tb, ta, min_filter, mag_filter, wrap_s, wrap_t,
                 side):
    """Sample 64 pixels at (ts, tt) with their quads' lambdas into (tr, tg, tb, ta).

    A branch-free loop over every pixel; the outputs must be stack buffers
    (``kernels.stack``) for it to vectorise.  RGBA8 under REPEAT and
    CLAMP_TO_EDGE filters in llvmpipe's fixed point (``sample_packed_on``),
    everything else with the float sampler (``sample_on``); the choice folds
    away at compile time.
    """
    if packed_fixed(texels, wrap_s, wrap_t) and min_filter >= NEAREST_MIPMAP_NEAREST:
        if sample_block_one_level(texels, levels, params, ts, tt, lam, tr, tg, tb, ta, min_filter, mag_filter,
                                  wrap_s, wrap_t, side):
            return
    if packed_fixed(texels, wrap_s, wrap_t):
        for k in range(64):
            p = sample_packed_on(texels, levels, params, ts[k], tt[k], lam[quad_of(k)], min_filter, mag_filter,
                                 wrap_s, wrap_t, side)
            tr[k] = unorm8(p, 0)
            tg[k] = unorm8(p, 8)
            tb[k] = unorm8(p, 16)
            ta[k] = unorm8(p, 24)
        return
    for k in range(64):
        r, g, b, a = sample_on(texels, levels, params, ts[k], tt[k], lam[quad_of(k)], min_filter, mag_filter,
                               wrap_s, wrap_t, side)
        tr[k] = r
        tg[k] = g
        tb[k] = b
        ta[k] = a


@njit(**_PIECE)
def sample_block_split(texels, levels, params, ts, tt, lam, tr, tg, tb, ta, min_filter, mag_filter, wrap_s,
                       wrap_t):
    """``sample_block``, but where one filter of the pair is nearest and the other linear, a block whose
    quads are all minified (or all magnified) runs that one filter only.

    Without the split the vectorised loop computes both filters for every
    pixel and selects; a full-screen minified plane under GL_NEAREST (and a
    bilinear magnification filter, GL's default) paid for bilinear filtering.
    """
    if filter_linear(min_filter) == (mag_filter == LINEAR):
        sample_block(texels, levels, params, ts, tt, lam, tr, tg, tb, ta, min_filter, mag_filter, wrap_s, wrap_t,
                     EITHER)
        return
    magnified = 0
    for q in range(16):
        magnified += np.int32(is_magnified(lam[q], params))
    if magnified == 0:
        sample_block(texels, levels, params, ts, tt, lam, tr, tg, tb, ta, min_filter, mag_filter, wrap_s, wrap_t,
                     MINIFIED)
    elif magnified == 16:
        sample_block(texels, levels, params, ts, tt, lam, tr, tg, tb, ta, min_filter, mag_filter, wrap_s, wrap_t,
                     MAGNIFIED)
    else:
        sample_block(texels, levels, params, ts, tt, lam, tr, tg, tb, ta, min_filter, mag_filter, wrap_s, wrap_t,
                     EITHER)
