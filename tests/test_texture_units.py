"""Texturing without the raster loop: the samplers of kernels.texture, the pyramids of raster.texture.

The kernel pieces are called from small jitted loops below (one compile per
argument types, cached on disk), so they are tested as the fragment kernel
uses them; the whole file also passes under NUMBA_DISABLE_JIT=1, where they
run as plain Python.  Expectations come from the GL 2.1 formulas worked by
hand (or by a few lines of float64 Python that spell the formula out), and
gluBuild2DMipmaps is checked bit for bit against Mesa's GLU on OSMesa.

    python tests/test_texture_units.py --glu-worker IN OUT

is the Mesa side of that check, run in a subprocess with
PYOPENGL_PLATFORM=osmesa.
"""

from __future__ import annotations

import math
import os
import pickle
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from numba import njit

HERE = Path(__file__).resolve().parent
if __name__ == "__main__":  # the GLU worker: make raster importable without installing it
    sys.path.insert(0, str(HERE.parent))

from kernels import texture as K  # noqa: E402
from raster.texture import (  # noqa: E402
    MAX_SIZE,
    Texture,
    _glu_closest_fit,
    _glu_nearest_power,
    downsample,
    glu_build_mipmaps,
    level_sizes,
)

f32 = np.float32


# ---------------------------------------------------------------------------
# Jitted drivers: each runs one kernel piece over arrays of inputs.
# Not cached (no cache=True): Numba checks a cached function against its own file only,
# so after an edit of kernels/texture.py a cached driver would go on testing the old code.


@njit(error_model="numpy")
def _wrap_many(i, size, mode, out):
    for k in range(i.shape[0]):
        out[k] = K.wrap(np.int32(i[k]), np.int32(size), mode)


@njit(error_model="numpy")
def _level_many(texels, levels, params, level, s, t, linear, wrap_s, wrap_t, out):
    for k in range(s.shape[0]):
        r, g, b, a = K.sample_level(texels, levels, params, level, s[k], t[k], linear, wrap_s, wrap_t)
        out[k, 0] = r
        out[k, 1] = g
        out[k, 2] = b
        out[k, 3] = a


@njit(error_model="numpy")
def _sample_many(texels, levels, params, s, t, lam, min_filter, mag_filter, wrap_s, wrap_t, out):
    for k in range(s.shape[0]):
        r, g, b, a = K.sample(texels, levels, params, s[k], t[k], lam[k], min_filter, mag_filter, wrap_s, wrap_t)
        out[k, 0] = r
        out[k, 1] = g
        out[k, 2] = b
        out[k, 3] = a


@njit(error_model="numpy")
def _lods(quads, params, approx, out):
    """quads: (n, 6) s00, t00, s10, t10, s01, t01."""
    for k in range(quads.shape[0]):
        q = quads[k]
        out[k] = K.quad_lod(q[0], q[1], q[2], q[3], q[4], q[5], params, approx)


@njit(error_model="numpy")
def _scalars(x, params, out):
    """Per x: fast_log2, lod_from_rho2 exact, lod with dudx = x, dvdy = x."""
    for k in range(x.shape[0]):
        out[k, 0] = K.fast_log2(x[k])
        out[k, 1] = K.lod_from_rho2(x[k], params, False)
        out[k, 2] = K.lod(x[k], f32(0.0), f32(0.0), x[k], params)


@njit(error_model="numpy")
def _levels(lam, base, q, min_filter, mag_filter, params, out):
    for k in range(lam.shape[0]):
        out[k, 0] = K.level_nearest(lam[k], np.int32(base), np.int32(q))
        d1, d2, f = K.levels_linear(lam[k], np.int32(base), np.int32(q))
        out[k, 1] = d1
        out[k, 2] = d2
        out[k, 3] = f
        e1, e2, g, linear = K.select_levels(lam[k], params, min_filter, mag_filter)
        out[k, 4] = e1
        out[k, 5] = e2
        out[k, 6] = g
        out[k, 7] = linear


def sample_level(tex: Texture, s, t, *, level=0, linear=True, **kw):
    p = tex.packed(**kw)
    s = np.atleast_1d(np.asarray(s, f32))
    t = np.broadcast_to(np.asarray(t, f32), s.shape).copy()
    out = np.empty((s.size, 4), f32)
    _level_many(p.texels, p.levels, p.params, level, s, t, linear, p.wrap_s, p.wrap_t, out)
    return out


def sample(tex: Texture, s, t, lam, **kw):
    p = tex.packed(**kw)
    s = np.atleast_1d(np.asarray(s, f32))
    t = np.broadcast_to(np.asarray(t, f32), s.shape).copy()
    lam = np.broadcast_to(np.asarray(lam, f32), s.shape).copy()
    out = np.empty((s.size, 4), f32)
    _sample_many(p.texels, p.levels, p.params, s, t, lam, p.min_filter, p.mag_filter, p.wrap_s, p.wrap_t, out)
    return out


def params(**kw) -> np.ndarray:
    p = np.zeros(K.PARAMS_WIDTH, f32)
    p[K.P_MIN_LOD], p[K.P_MAX_LOD] = -1000, 1000
    p[K.P_BASE_WIDTH] = p[K.P_BASE_HEIGHT] = 64
    for name, v in kw.items():
        p[getattr(K, "P_" + name.upper())] = v
    return p


def ramp_texture(n: int, **kw) -> Texture:
    """An n x 1 texture whose red channel is the texel index / 255 (float texels, exact)."""
    img = np.zeros((1, n, 4), f32)
    img[0, :, 0] = np.arange(n) / 255.0
    img[..., 3] = 1
    return Texture(img, mipmaps=False, min_filter="nearest", float_texels=True, **kw)


def constant_levels(size: int, colours, *, float_texels=True) -> Texture:
    """size x size texture whose level i is the constant colours[i] (set level by level, as glTexImage2D)."""
    tex = Texture.empty(float_texels=float_texels)
    for i, (w, h) in enumerate(level_sizes(size, size)):
        tex.set_level(i, np.broadcast_to(np.asarray(colours[i], f32), (h, w, 4)).copy())
    return tex


# ---------------------------------------------------------------------------
# Wrap modes


def _mirror(i, n):
    m = i % (2 * n)
    return m if m < n else 2 * n - 1 - m


def test_integer_wraps_by_hand():
    size = 4
    i = np.arange(-8, 16, dtype=np.int32)
    out = np.empty_like(i)
    expected = {  # over i in [-8, 16): the domain of the mirror; repeat's is [-4, 8), below
        K.MIRRORED_REPEAT: [0, 1, 2, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0],
        K.CLAMP_TO_EDGE: [0] * 9 + [1, 2, 3] + [3] * 12,
        K.CLAMP: [-1] * 8 + [0, 1, 2, 3] + [-1] * 12,
    }
    for mode, want in expected.items():
        _wrap_many(i, size, mode, out)
        assert out.tolist() == want, K.WRAPS[mode]
    j = np.arange(-4, 8, dtype=np.int32)
    out = np.empty_like(j)
    _wrap_many(j, size, K.REPEAT, out)
    assert out.tolist() == [0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3]


@pytest.mark.parametrize("wrap", K.WRAPS)
def test_nearest_wraps_from_minus_2_to_3(wrap):
    n = 4
    tex = ramp_texture(n, wrap_s=wrap, wrap_t="clamp_to_edge")
    s = np.arange(-2, 3 + 1 / 16, 1 / 16)  # exact binary fractions
    got = sample_level(tex, s, 0.5, linear=False)[:, 0] * 255
    i = np.floor(s * n).astype(int)
    want = {
        "repeat": i % n,
        "mirrored_repeat": np.array([_mirror(v, n) for v in i]),
        # GL_CLAMP under GL_NEAREST never reaches the border: s is clamped to [0, 1] first.
        "clamp": np.clip(i, 0, n - 1),
        "clamp_to_edge": np.clip(i, 0, n - 1),
    }[wrap]
    np.testing.assert_array_equal(np.rint(got), want)


@pytest.mark.parametrize("wrap", K.WRAPS)
def test_bilinear_wraps_from_minus_2_to_3(wrap):
    n = 4
    border = (0.2, 0.0, 0.0, 0.0)
    tex = ramp_texture(n, wrap_s=wrap, wrap_t="clamp_to_edge", border_color=border)
    s = np.arange(-2, 3 + 1 / 32, 1 / 32)
    got = sample_level(tex, s, 0.5, linear=True)[:, 0]
    texel = np.arange(n) / 255.0

    def value(i):
        if wrap == "repeat":
            return texel[i % n]
        if wrap == "mirrored_repeat":
            return texel[_mirror(i, n)]
        if wrap == "clamp_to_edge":
            return texel[min(max(i, 0), n - 1)]
        return texel[i] if 0 <= i < n else border[0]

    want = []
    for sv in s:
        if wrap == "clamp":
            sv = min(max(sv, 0.0), 1.0)
        u = sv * n - 0.5
        i0 = math.floor(u)
        a = u - i0
        want.append((1 - a) * value(i0) + a * value(i0 + 1))
    np.testing.assert_allclose(got, want, atol=1e-6)


def test_clamp_blends_with_the_border_and_clamp_to_edge_does_not():
    white = np.ones((2, 2, 4), f32)
    red = (1.0, 0.0, 0.0, 1.0)
    st = [(0.0, 0.5), (-1.0, 0.5), (1.0, 0.5), (0.0, 0.0), (0.5, 0.5)]
    s, t = np.array(st, f32).T
    clamp = Texture(white, wrap_s="clamp", wrap_t="clamp", border_color=red, mipmaps=False,
                    min_filter="linear", float_texels=True)
    got = sample_level(clamp, s, t)
    np.testing.assert_allclose(got[0], [1, 0.5, 0.5, 1], atol=1e-6)  # half border, half texel
    np.testing.assert_allclose(got[1], got[0], atol=1e-6)  # s < 0 is clamped to 0 first
    np.testing.assert_allclose(got[2], got[0], atol=1e-6)
    np.testing.assert_allclose(got[3], [1, 0.25, 0.25, 1], atol=1e-6)  # corner: 3/4 border
    np.testing.assert_allclose(got[4], [1, 1, 1, 1], atol=1e-6)
    # Nearest never shows the border, even under GL_CLAMP (Mesa, llvmpipe).
    np.testing.assert_allclose(sample_level(clamp, s, t, linear=False), np.ones((5, 4)), atol=0)
    edge = Texture(white, wrap_s="clamp_to_edge", wrap_t="clamp_to_edge", border_color=red,
                   mipmaps=False, min_filter="linear", float_texels=True)
    np.testing.assert_allclose(sample_level(edge, s, t), np.ones((5, 4)), atol=1e-6)


def test_non_finite_coordinates_stay_inside_the_texture():
    tex = ramp_texture(4)
    s = np.array([np.nan, np.inf, -np.inf, 1e30, -1e30], f32)
    for wrap in K.WRAPS:
        tex.wrap_s = tex.wrap_t = wrap
        for linear in (False, True):
            got = sample_level(tex, s, s, linear=linear)
            assert np.isfinite(got).all(), (wrap, linear)
            assert (got[:, 0] <= 3 / 255 + 1e-6).all()


# ---------------------------------------------------------------------------
# Filters on a 2x2 texture


A, B, C, D = (0.1, 0.2, 0.3, 0.4), (0.5, 0.6, 0.7, 0.8), (0.9, 0.0, 0.1, 1.0), (0.25, 0.5, 0.75, 1.0)


def two_by_two(wrap="repeat") -> Texture:
    # Top-down picture: C D over A B, so texel (0, 0) at s = t = 0 is A.
    img = np.array([[C, D], [A, B]], f32)
    return Texture(img, wrap_s=wrap, wrap_t=wrap, mipmaps=False, min_filter="linear", float_texels=True)


def test_nearest_on_2x2():
    tex = two_by_two()
    st = [(0.1, 0.1), (0.6, 0.1), (0.1, 0.6), (0.99, 0.99), (0.5, 0.25), (0.25, 0.5), (1.1, -0.9)]
    s, t = np.array(st, f32).T
    got = sample_level(tex, s, t, linear=False)
    # s = 0.5 is u = 1: texel 1 (texel i covers [i, i + 1)); (1.1, -0.9) repeats to (0.1, 0.1).
    np.testing.assert_array_equal(got, np.array([A, B, C, D, B, C, A], f32))


def test_bilinear_on_2x2():
    tex = two_by_two()
    a, b, c, d = (np.array(x, np.float64) for x in (A, B, C, D))
    st = [(0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75), (0.5, 0.25), (0.25, 0.5), (0.5, 0.5),
          (0.0, 0.25), (0.375, 0.25)]
    want = [a, b, c, d, (a + b) / 2, (a + c) / 2, (a + b + c + d) / 4,
            (a + b) / 2,  # u = -1/2 wraps: half texel 1, half texel 0
            0.75 * a + 0.25 * b]
    s, t = np.array(st, f32).T
    np.testing.assert_allclose(sample_level(tex, s, t), np.array(want), atol=1e-7)
    # texel centres are exact: weight 1 on one texel
    np.testing.assert_array_equal(sample_level(tex, s[:4], t[:4]), np.array([A, B, C, D], f32))


def test_rgba8_texels_and_channel_expansion():
    lum = np.array([[0, 255], [64, 128]], np.uint8)  # top-down
    tex = Texture(lum, mipmaps=False, min_filter="nearest")
    p = tex.packed()
    assert p.texels.dtype == np.uint32 and p.texels.shape == (4,)
    assert p.levels.dtype == np.int32 and p.levels.tolist() == [[0, 2, 2]]
    # bottom row first; luminance to rgb; alpha 1; red in the low byte
    assert [hex(v) for v in p.texels] == ["0xff404040", "0xff808080", "0xff000000", "0xffffffff"]
    got = sample_level(tex, [0.25, 0.75, 0.25, 0.75], [0.25, 0.25, 0.75, 0.75], linear=False)
    np.testing.assert_allclose(got[:, 0], np.array([64, 128, 0, 255]) / 255, atol=1e-7)
    np.testing.assert_array_equal(got[:, 3], 1)
    la = np.zeros((1, 1, 2), np.float32) + (0.5, 0.25)
    rgb = np.array([[[10, 20, 30]]], np.uint8)
    assert Texture(la, mipmaps=False, min_filter="linear").level(0).tolist() == [[[128, 128, 128, 64]]]
    assert Texture(rgb, mipmaps=False, min_filter="linear").level(0).tolist() == [[[10, 20, 30, 255]]]
    assert Texture(la, mipmaps=False, min_filter="linear", float_texels=True).level(0).tolist() == [
        [[0.5, 0.5, 0.5, 0.25]]]


# ---------------------------------------------------------------------------
# The pyramid


@pytest.mark.parametrize("size, chain", [
    ((5, 3), [(5, 3), (2, 1), (1, 1)]),
    ((1, 7), [(1, 7), (1, 3), (1, 1)]),
    ((1, 1), [(1, 1)]),
    ((640, 480), [(640, 480), (320, 240), (160, 120), (80, 60), (40, 30), (20, 15), (10, 7), (5, 3), (2, 1),
                  (1, 1)]),
    ((8192, 1), [(8192 >> i, 1) for i in range(14)]),
])
def test_pyramid_sizes(size, chain):
    assert level_sizes(*size) == chain
    w, h = size
    tex = Texture(np.zeros((h, w), np.uint8))
    assert [tex.level(i).shape[1::-1] for i in tex.defined_levels] == chain
    assert tex.complete
    p = tex.packed()
    assert p.levels[:, 1:].tolist() == [list(c) for c in chain]
    assert p.levels[:, 0].tolist() == np.cumsum([0] + [a * b for a, b in chain[:-1]]).tolist()
    assert p.texels.shape == (sum(a * b for a, b in chain),)
    assert p.params[K.P_MAX_LEVEL] == len(chain) - 1


def test_odd_sides_use_the_three_tap_box():
    x = np.array([1.0, 2.0, 4.0, 8.0, 16.0])
    level = np.zeros((1, 5, 4), np.float32)
    level[0, :, 0] = x
    got = downsample(level)[0, :, 0]
    # 5 -> 2: output texel 0 covers input [0, 2.5): texels 0, 1 and half of 2.
    np.testing.assert_allclose(got, [(2 * 1 + 2 * 2 + 4) / 5, (4 + 2 * 8 + 2 * 16) / 5], rtol=1e-6)
    seven = np.zeros((7, 1, 4), np.float32)
    seven[:, 0, 1] = np.arange(7)
    # 7 -> 3: weights (3, 3, 1), (2, 3, 2), (1, 3, 3) over 7
    want = [(0 * 3 + 1 * 3 + 2 * 1) / 7, (2 * 2 + 3 * 3 + 4 * 2) / 7, (4 * 1 + 5 * 3 + 6 * 3) / 7]
    np.testing.assert_allclose(downsample(seven)[:, 0, 1], want, rtol=1e-6)


@pytest.mark.parametrize("shape", [(3, 5), (7, 7), (9, 4), (1, 13), (480, 640), (15, 1)])
def test_box_filter_keeps_the_mean(shape):
    h, w = shape
    const = Texture(np.full((h, w, 3), 0.3, np.float32), float_texels=True)
    for i in const.defined_levels:
        np.testing.assert_allclose(const.level(i)[..., :3], 0.3, rtol=1e-6)
        np.testing.assert_array_equal(const.level(i)[..., 3], 1.0)
    yy, xx = np.mgrid[0:h, 0:w]
    board = ((xx + yy) % 2).astype(np.float32)
    tex = Texture(board, float_texels=True)
    for i in tex.defined_levels:
        np.testing.assert_allclose(tex.level(i)[..., 0].mean(), board.mean(), rtol=1e-5)
    # 8-bit texels: a constant stays exact, the mean within the rounding.
    c8 = Texture(np.full((h, w), 77, np.uint8))
    assert all((c8.level(i)[..., 0] == 77).all() for i in c8.defined_levels)
    b8 = Texture((board * 255).astype(np.uint8))
    for i in b8.defined_levels:
        assert abs(b8.level(i)[..., 0].mean() / 255 - board.mean()) <= 0.5 / 255 + 1e-9


def test_image_rows_are_flipped_to_gl_order():
    img = np.zeros((4, 2), np.uint8)
    img[0] = 255  # top row of the picture
    tex = Texture(img, mipmaps=False, min_filter="nearest")
    assert tex.level(0)[-1, :, 0].tolist() == [255, 255]  # last GL row, t near 1
    got = sample_level(tex, [0.5, 0.5], [0.95, 0.05], linear=False)
    assert got[:, 0].tolist() == [1.0, 0.0]


# ---------------------------------------------------------------------------
# Level of detail and level selection


def test_lambda_for_a_checkerboard_minified_by_4():
    n = 64
    tex = Texture(((np.indices((n, n)).sum(0) % 2) * 255).astype(np.uint8))
    p = tex.packed().params
    s00, t00 = 10.5 / n, 20.5 / n
    quads = np.array([
        [s00, t00, s00 + 4 / n, t00, s00, t00 - 4 / n],  # 4 texels per pixel along both axes
        [s00, t00, s00 + 4 / n, t00, s00, t00 - 1 / n],  # the larger derivative wins
        [s00, t00, s00 + 2 / n, t00 + 2 / n, s00 + 2 / n, t00 - 2 / n],  # 45 degrees: rho = |(2, 2)| = 2 sqrt 2
        [s00, t00, s00 + 1 / n, t00, s00, t00 - 1 / n],  # one texel per pixel
        [s00, t00, s00 + 0.5 / n, t00, s00, t00 - 0.5 / n],  # magnified
    ], f32)
    for approx in (False, True):
        out = np.empty(len(quads), f32)
        _lods(quads, p, approx, out)
        np.testing.assert_allclose(out[[0, 1, 3, 4]], [2.0, 2.0, 0.0, -1.0], atol=1e-6)
        np.testing.assert_allclose(out[2], 1.5, atol=1e-5)  # rho^2 = 8: fast_log2 is exact there too
    x = np.array([4.0, 1.0, 0.5, 0.0], f32)
    out = np.empty((4, 3), f32)
    _scalars(x, p, out)
    np.testing.assert_allclose(out[:3, 2], [2.0, 0.0, -1.0], atol=1e-6)
    assert out[3, 2] == -1000  # rho = 0: min_lod
    # lambda = 2 picks level 2 under nearest-mipmap-nearest: a constant colour per level shows which
    levels = constant_levels(n, [(i / 10, 0, 0, 1) for i in range(7)])
    levels.min_filter = "nearest_mipmap_nearest"
    np.testing.assert_allclose(sample(levels, [0.3], [0.3], [2.0])[0, 0], 0.2, atol=1e-6)


def test_fast_log2_is_llvmpipes():
    x = np.array([1, 2, 3, 4, 6, 1 / 1.4427, 1.4427, 0.25, 1024, 1.5], f32)
    out = np.empty((len(x), 3), f32)
    _scalars(x, params(), out)
    e = np.floor(np.log2(x.astype(np.float64)))
    np.testing.assert_allclose(out[:, 0], e - 1 + x / 2**e, atol=1e-6)
    assert (out[:, 0] <= np.log2(x.astype(np.float64)) + 1e-6).all()
    assert (np.log2(x.astype(np.float64)) - out[:, 0]).max() < 0.0861
    np.testing.assert_allclose(out[:, 1], 0.5 * np.log2(x.astype(np.float64)), atol=1e-6)


def test_trilinear_blend_of_constant_levels_is_exact():
    colours = [(0.0, 0.0, 0.0, 1.0), (0.8, 0.4, 0.2, 1.0), (0.4, 0.0, 1.0, 0.6), (0.2, 0.2, 0.2, 0.2),
               (0, 1, 0, 1), (0, 0, 1, 1), (1, 1, 1, 1)]
    c = np.array(colours, np.float64)
    for float_texels in (True, False):
        tex = constant_levels(32, colours, float_texels=float_texels)
        tex.min_filter = "linear_mipmap_linear"
        q = c if float_texels else np.rint(c * 255) / 255
        got = sample(tex, [0.3, 0.7, 0.1], [0.6, 0.2, 0.9], [1.25, 2.5, 0.75])
        want = [0.75 * q[1] + 0.25 * q[2], 0.5 * q[2] + 0.5 * q[3], 0.25 * q[0] + 0.75 * q[1]]
        np.testing.assert_allclose(got, want, atol=1e-6)
        # beyond the last level, and below base after the switch-over: single levels
        np.testing.assert_allclose(sample(tex, [0.5], [0.5], [9.0])[0], q[5], atol=1e-6)
        tex.min_filter = "nearest_mipmap_linear"
        np.testing.assert_allclose(sample(tex, [0.3], [0.6], [1.25])[0], 0.75 * q[1] + 0.25 * q[2], atol=1e-6)


def test_level_selection_rules():
    lam = np.array([-1, 0, 0.25, 0.5, 0.51, 1.0, 1.5, 1.51, 2.2, 4.9, 5.0, 7.0, np.nan], f32)
    out = np.empty((len(lam), 8), f32)
    _levels(lam, 0, 5, K.LINEAR_MIPMAP_LINEAR, K.LINEAR, params(max_level=5), out)
    # nearest: base up to 1/2, then ceil(lambda + 1/2) - 1, at most q
    assert out[:, 0].tolist() == [0, 0, 0, 0, 1, 1, 1, 2, 2, 5, 5, 5, 0]
    # linear: floor and floor + 1, the fraction; q and q once base + lambda reaches q
    assert out[:, 1].tolist() == [0, 0, 0, 0, 0, 1, 1, 1, 2, 4, 5, 5, 0]
    assert out[:, 2].tolist() == [1, 1, 1, 1, 1, 2, 2, 2, 3, 5, 5, 5, 1]
    np.testing.assert_allclose(out[:, 3], [0, 0, 0.25, 0.5, 0.51, 0, 0.5, 0.51, 0.2, 0.9, 0, 0, 0], atol=1e-6)
    # select_levels: magnified (lambda <= c = 0) is base and the mag filter
    assert out[:2, 4:6].tolist() == [[0, 0], [0, 0]] and out[:2, 6].tolist() == [0, 0]
    _levels(lam, 2, 4, K.NEAREST_MIPMAP_NEAREST, K.LINEAR, params(base_level=2, max_level=4, switch=0.5), out)
    assert out[:, 0].tolist() == [2, 2, 2, 2, 3, 3, 3, 4, 4, 4, 4, 4, 2]
    assert out[:, 4].tolist() == [2, 2, 2, 2, 3, 3, 3, 4, 4, 4, 4, 4, 2]  # nearest-mipmap: one level
    assert out[:, 7].tolist() == [1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]  # linear while magnified


def test_magnification_switch_over():
    assert K.switch_over(K.NEAREST_MIPMAP_NEAREST, K.LINEAR) == 0.5
    assert K.switch_over(K.NEAREST_MIPMAP_LINEAR, K.LINEAR) == 0.5
    for m in (K.NEAREST, K.LINEAR, K.LINEAR_MIPMAP_NEAREST, K.LINEAR_MIPMAP_LINEAR):
        assert K.switch_over(m, K.LINEAR) == 0.0
    for m in range(6):
        assert K.switch_over(m, K.NEAREST) == 0.0
    # base level: a 2x2 of distinct texels, so nearest and bilinear differ at (0.5, 0.5);
    # level 1 is a constant that shows when minification took a coarser level.
    tex = Texture.empty(float_texels=True)
    tex.set_level(0, np.array([[A, B], [C, D]], f32))
    tex.set_level(1, np.array([[(0.0, 1.0, 0.0, 1.0)]], f32))
    a, b, c, d = (np.array(x) for x in (A, B, C, D))
    mean = (a + b + c + d) / 4
    tex.mag_filter, tex.min_filter = "linear", "nearest_mipmap_nearest"
    assert tex.packed(switch_over="gl21").params[K.P_SWITCH] == 0.5
    assert tex.packed().params[K.P_SWITCH] == 0.0  # Mesa's c (see test_sampler_matches_mesa)
    assert tex.packed(switch_over=0.25).params[K.P_SWITCH] == 0.25
    got = sample(tex, [0.5] * 3, [0.5] * 3, [0.0, 0.4, 0.6], switch_over="gl21")
    np.testing.assert_allclose(got[0], mean, atol=1e-6)  # magnified: bilinear on the base
    np.testing.assert_allclose(got[1], mean, atol=1e-6)  # still magnified below c = 1/2
    np.testing.assert_allclose(got[2], [0, 1, 0, 1], atol=0)  # minified: nearest level ceil(1.1) - 1 = 1
    got = sample(tex, [0.5] * 2, [0.5] * 2, [0.0, 0.4])  # c = 0: 0.4 is minified, nearest on the base
    np.testing.assert_allclose(got[0], mean, atol=1e-6)
    np.testing.assert_array_equal(got[1], np.array(D, f32))
    tex.mag_filter, tex.min_filter = "nearest", "linear"
    got = sample(tex, [0.5] * 2, [0.5] * 2, [0.0, 0.01])
    np.testing.assert_array_equal(got[0], np.array(D, f32))  # lambda = 0 magnifies
    np.testing.assert_allclose(got[1], mean, atol=1e-6)


def test_lod_clamps_and_level_clamps():
    p = params(min_lod=1.5, max_lod=3.25, lod_bias=0.5)
    x = np.array([1.0, 4.0, 64.0, 1e30], f32)  # rho^2
    out = np.empty((4, 3), f32)
    _scalars(x, p, out)
    np.testing.assert_allclose(out[:, 1], [1.5, 1.5, 3.25, 3.25], atol=1e-6)  # 0+.5, 1+.5, 3+.5, huge
    colours = [(i / 10, 0, 0, 1) for i in range(6)]
    tex = constant_levels(32, colours)
    tex.min_filter = "linear_mipmap_linear"
    tex.base_level, tex.max_level = 1, 3
    p = tex.packed()
    assert (p.params[K.P_BASE_LEVEL], p.params[K.P_MAX_LEVEL]) == (1, 3)
    assert (p.params[K.P_BASE_WIDTH], p.params[K.P_BASE_HEIGHT]) == (16, 16)
    got = sample(tex, [0.4] * 4, [0.4] * 4, [-2.0, 0.5, 1.5, 9.0])[:, 0]
    # lambda counts from the base: 0.5 blends levels 1 and 2; never past max_level
    np.testing.assert_allclose(got, [0.1, 0.15, 0.25, 0.3], atol=1e-6)
    tex.min_lod, tex.max_lod = 0.5, 1.0
    assert tex.packed().params[K.P_MIN_LOD] == 0.5 and tex.packed().params[K.P_MAX_LOD] == 1.0


def test_completeness():
    colours = [(i / 10, 0, 0, 1) for i in range(4)]
    tex = constant_levels(8, colours)  # 8, 4, 2, 1
    assert tex.complete and tex.packed().complete
    tex.set_level(2, None)  # a hole in the chain
    assert not tex.complete and not tex.packed().complete
    tex.min_filter = "linear"  # without mipmaps only the base level matters
    assert tex.complete
    tex.min_filter = "nearest_mipmap_nearest"
    tex.max_level = 1  # the chain now ends before the hole
    assert tex.complete and tex.packed().params[K.P_MAX_LEVEL] == 1
    tex.max_level = 1000
    tex.set_level(2, np.zeros((2, 3, 4), f32))  # wrong size
    assert not tex.complete
    tex.set_level(2, np.zeros((2, 2, 4), f32))
    assert tex.complete
    tex.base_level, tex.max_level = 2, 1  # max below base
    assert not tex.complete
    tex.min_filter = "linear"
    assert tex.complete
    tex.base_level = 5  # no image there
    assert not tex.complete
    p = tex.packed()  # still safe to hand to a kernel
    assert not p.complete and p.params[K.P_BASE_LEVEL] < len(p.levels)
    empty = Texture.empty()
    assert empty.min_filter == "nearest_mipmap_linear" and empty.mag_filter == "linear"
    assert not empty.complete and not empty.packed().complete
    empty.set_level(0, np.zeros((4, 4), np.uint8))
    assert not empty.complete  # GL's default minification filter wants mipmaps
    empty.min_filter = "nearest"
    assert empty.complete


def test_sub_image_and_level_replacement():
    tex = Texture.empty()
    tex.min_filter = "nearest"
    tex.set_level(0, np.zeros((4, 4, 3), np.uint8))
    tex.set_sub_image(0, 1, 2, np.full((2, 3, 3), 200, np.uint8))
    lv = tex.level(0)[..., 0]
    assert lv.tolist() == [[0, 0, 0, 0], [0, 0, 0, 0], [0, 200, 200, 200], [0, 200, 200, 200]]
    p = tex.packed()
    got = sample_level(tex, [0.6], [0.6], linear=False)
    np.testing.assert_allclose(got[0], [200 / 255, 200 / 255, 200 / 255, 1], atol=1e-7)
    assert p.texels.shape == (16,)


# ---------------------------------------------------------------------------
# gluBuild2DMipmaps


def test_glu_nearest_power_and_closest_fit():
    table = {1: 1, 2: 2, 3: 4, 4: 4, 5: 4, 6: 8, 7: 8, 11: 8, 12: 16, 100: 128, 480: 512, 640: 512,
             767: 512, 768: 1024, 1000: 1024}
    assert {v: _glu_nearest_power(v) for v in table} == table
    assert _glu_closest_fit(640, 480, MAX_SIZE) == (512, 512)
    assert _glu_closest_fit(30000, 3, 16384) == (16384, 2)  # halved together until it fits
    assert _glu_closest_fit(1, 1, 1) == (1, 1)


def test_glu_rescale_by_hand():
    # float data: no truncation.  A 3-wide row scaled to 4 weighs (1), (1/4, 1/2), (1/2, 1/4), (1) / (3/4)
    row = np.array([0.0, 0.75, 0.3], np.float32)
    img = np.repeat(row[None, :, None], 3, axis=0)  # 3x3, every row the same
    levels = glu_build_mipmaps(img)
    assert [lv.shape for lv in levels] == [(4, 4, 1), (2, 2, 1), (1, 1, 1)]
    np.testing.assert_allclose(levels[0][..., 0], np.tile([0.0, 0.5, 0.6, 0.3], (4, 1)), atol=1e-6)
    np.testing.assert_allclose(levels[1][..., 0], np.tile([0.25, 0.45], (2, 1)), atol=1e-6)
    # uint8 halving rounds in 2-D, truncates in 1-D
    two = np.array([[0, 1], [1, 1]], np.uint8)
    assert glu_build_mipmaps(two)[1].tolist() == [[1]]  # (0 + 1 + 1 + 1 + 2) // 4
    line = np.array([[0, 1, 254, 255]], np.uint8)
    assert [lv.tolist() for lv in glu_build_mipmaps(line)] == [[[0, 1, 254, 255]], [[0, 254]], [[127]]]
    # GLU's clamp of the last row: a side that is already a power of two takes weight 0 there
    # (Mesa's GLU 9.0.2 does this; the Mesa test below confirms it bit for bit).
    assert glu_build_mipmaps(np.array([[10, 100, 200]], np.uint8))[0].tolist() == [[0, 0, 0, 0]]
    tall = glu_build_mipmaps(np.full((4, 3), 200, np.uint8))[0]
    assert tall[:3].tolist() == [[200] * 4] * 3 and tall[3].tolist() == [0] * 4


def test_texture_through_glu():
    img = np.zeros((3, 5, 3), np.uint8) + 90  # top-down
    tex = Texture(img, mipmaps="glu")
    assert [tex.level(i).shape[:2] for i in tex.defined_levels] == [(4, 4), (2, 2), (1, 1)]
    assert tex.complete
    np.testing.assert_array_equal(tex.level(0)[..., 3], 255)


def _glu_cases():
    rng = np.random.default_rng(5)
    cases = []
    for h, w, c in [(3, 5, 4), (5, 3, 3), (1, 7, 1), (7, 1, 2), (9, 17, 4), (12, 24, 3), (48, 64, 4),
                    (100, 60, 4), (300, 512, 1), (2, 8, 4), (6, 6, 3)]:
        shape = (h, w) if c == 1 else (h, w, c)
        cases.append(rng.integers(0, 256, shape, dtype=np.uint8))
    cases.append(np.full((40, 64, 4), 200, np.uint8))
    cases.append(rng.random((5, 3, 4), dtype=np.float32))
    cases.append(rng.random((20, 12, 3), dtype=np.float32))
    return cases


def _glu_worker(path_in: str, path_out: str) -> int:
    """The Mesa side: gluBuild2DMipmaps on each image, every level read back as RGBA."""
    from OpenGL import GL, GLU, osmesa

    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
    buf = np.zeros((1, 1, 4), np.uint8)
    if not ctx or not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, 1, 1):
        print("no OSMesa context", file=sys.stderr)
        return 3
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    formats = {1: GL.GL_LUMINANCE, 2: GL.GL_LUMINANCE_ALPHA, 3: GL.GL_RGB, 4: GL.GL_RGBA}
    results = []
    for img in pickle.loads(Path(path_in).read_bytes()):
        tex = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        h, w = img.shape[:2]
        is_byte = img.dtype == np.uint8
        internal = GL.GL_RGBA if is_byte else GL.GL_RGBA32F  # float: keep GLU's floats exact
        GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, internal, w, h, formats[1 if img.ndim == 2 else img.shape[2]],
                              GL.GL_UNSIGNED_BYTE if is_byte else GL.GL_FLOAT, np.ascontiguousarray(img))
        levels = []
        while True:
            lw = GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, len(levels), GL.GL_TEXTURE_WIDTH)
            lh = GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, len(levels), GL.GL_TEXTURE_HEIGHT)
            if not lw or not lh:
                break
            out = np.zeros((lh, lw, 4), np.uint8 if is_byte else np.float32)
            GL.glGetTexImage(GL.GL_TEXTURE_2D, len(levels), GL.GL_RGBA,
                             GL.GL_UNSIGNED_BYTE if is_byte else GL.GL_FLOAT, out)
            levels.append(out)
        GL.glDeleteTextures([tex])
        results.append(levels)
    osmesa.OSMesaDestroyContext(ctx)
    Path(path_out).write_bytes(pickle.dumps(results))
    return 0


@pytest.mark.mesa
def test_glu_build_mipmaps_matches_mesa(tmp_path):
    pytest.importorskip("OpenGL")
    cases = _glu_cases()
    path_in, path_out = tmp_path / "in.pkl", tmp_path / "out.pkl"
    path_in.write_bytes(pickle.dumps(cases))
    env = dict(os.environ, PYOPENGL_PLATFORM="osmesa", MESA_SHADER_CACHE_DIR=str(tmp_path))
    run = subprocess.run([sys.executable, __file__, "--glu-worker", str(path_in), str(path_out)],
                         env=env, capture_output=True, text=True, timeout=300)
    if run.returncode != 0:
        if run.returncode == 3 or "ImportError" in run.stderr or "OSMesa" in run.stderr:
            pytest.skip(f"OSMesa unavailable: {run.stderr.strip()[-300:]}")
        raise AssertionError(run.stderr)
    mesa = pickle.loads(path_out.read_bytes())
    for img, want in zip(cases, mesa):
        ours = glu_build_mipmaps(img)
        assert len(ours) == len(want), img.shape
        for i, (lv, m) in enumerate(zip(ours, want)):
            tex = Texture.empty(float_texels=img.dtype != np.uint8)
            tex.set_level(0, lv)  # GL's expansion of L, LA, RGB to RGBA
            np.testing.assert_array_equal(tex.level(0), m, err_msg=f"{img.shape} {img.dtype} level {i}")


# ---------------------------------------------------------------------------
# The samplers against Mesa: four screen-aligned quads, each at its own scale


MESA_SIZE = 256
MESA_TEX = 64
# (x0, y0, texels per pixel along s, along t) of four 128x128 quads: lambda about -1,
# 0.3 (between Mesa's c = 0 and GL 2.1's c = 1/2), 1.4 and 2.6.
MESA_QUADS = [(0, 0, 0.5, 0.5), (128, 0, 1.23, 1.1), (0, 128, 2.6, 1.3), (128, 128, 3.3, 6.1)]
MESA_BORDER = (0.2, 0.4, 0.6, 0.8)
_GL_ENUMS = {"nearest": 0x2600, "linear": 0x2601, "nearest_mipmap_nearest": 0x2700,
             "linear_mipmap_nearest": 0x2701, "nearest_mipmap_linear": 0x2702, "linear_mipmap_linear": 0x2703,
             "repeat": 0x2901, "clamp": 0x2900, "clamp_to_edge": 0x812F, "mirrored_repeat": 0x8370}


def _mesa_image() -> np.ndarray:
    """Random RGBA8 texels, rows in GL's order (as uploaded)."""
    return np.random.default_rng(7).integers(0, 256, (MESA_TEX, MESA_TEX, 4), dtype=np.uint8)


def _quad_st(x, y, quad):
    x0, y0, ks, kt = quad
    return (x - x0) * ks / MESA_TEX + 0.1, (y - y0) * kt / MESA_TEX + 0.2


def textured_quads_scene(GL, GLU, w, h, min_filter, mag_filter, wrap):
    """The four quads, textured with GL_REPLACE: the window shows the sampler's output."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, w, 0, h, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, GL.GL_RGBA, MESA_TEX, MESA_TEX, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                          _mesa_image())
    for pname, value in ((GL.GL_TEXTURE_MIN_FILTER, min_filter), (GL.GL_TEXTURE_MAG_FILTER, mag_filter),
                         (GL.GL_TEXTURE_WRAP_S, wrap), (GL.GL_TEXTURE_WRAP_T, wrap)):
        GL.glTexParameteri(GL.GL_TEXTURE_2D, pname, value)
    GL.glTexParameterfv(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BORDER_COLOR, MESA_BORDER)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glBegin(GL.GL_QUADS)
    for q in MESA_QUADS:
        x0, y0 = q[0], q[1]
        for x, y in ((x0, y0), (x0 + 128, y0), (x0 + 128, y0 + 128), (x0, y0 + 128)):
            GL.glTexCoord2f(*_quad_st(x, y, q))
            GL.glVertex2f(x, y)
    GL.glEnd()


def _our_quads(min_filter, mag_filter, wrap, approx) -> np.ndarray:
    """The same picture from kernels.texture: (H, W, 4) uint8, top-down.

    One lambda per aligned 2x2 quad by llvmpipe's rule: its first pixel is the
    upper-left one (GL row 2m + 1; the window height is even), the y
    neighbour the one below it.
    """
    tex = Texture(_mesa_image()[::-1], mipmaps="glu", min_filter=min_filter, mag_filter=mag_filter,
                  wrap_s=wrap, wrap_t=wrap, border_color=MESA_BORDER)
    p = tex.packed()
    img = np.zeros((MESA_SIZE, MESA_SIZE, 4), f32)
    for q in MESA_QUADS:
        x0, y0 = q[0], q[1]
        ys, xs = np.mgrid[y0 : y0 + 128, x0 : x0 + 128]
        s, t = (a.astype(f32) for a in _quad_st(xs + 0.5, ys + 0.5, q))  # pixel centres
        sq, tq = s.reshape(64, 2, 64, 2), t.reshape(64, 2, 64, 2)
        quads = np.stack([sq[:, 1, :, 0], tq[:, 1, :, 0], sq[:, 1, :, 1], tq[:, 1, :, 1],
                          sq[:, 0, :, 0], tq[:, 0, :, 0]], -1).reshape(-1, 6)
        lam = np.empty(len(quads), f32)
        _lods(np.ascontiguousarray(quads), p.params, approx, lam)
        lam = np.repeat(np.repeat(lam.reshape(64, 64), 2, 0), 2, 1)
        out = np.empty((128 * 128, 4), f32)
        _sample_many(p.texels, p.levels, p.params, s.ravel(), t.ravel(), lam.ravel(), p.min_filter,
                     p.mag_filter, p.wrap_s, p.wrap_t, out)
        img[y0 : y0 + 128, x0 : x0 + 128] = out.reshape(128, 128, 4)
    return np.rint(np.clip(img, 0, 1) * 255).astype(np.uint8)[::-1]


@pytest.mark.mesa
@pytest.mark.parametrize("min_filter, mag_filter, wrap", [
    ("linear_mipmap_linear", "linear", "repeat"),
    ("nearest_mipmap_nearest", "nearest", "repeat"),
    ("linear_mipmap_nearest", "linear", "mirrored_repeat"),
    ("nearest_mipmap_linear", "linear", "clamp_to_edge"),
    ("nearest_mipmap_nearest", "linear", "clamp"),
    ("linear_mipmap_linear", "linear", "clamp"),
    ("nearest", "linear", "repeat"),
])
def test_sampler_matches_mesa(min_filter, mag_filter, wrap):
    """Within 1 LSB but for a handful of pixels; nearest filtering bit for bit.

    Measured facts this rests on: llvmpipe and softpipe both magnify only at
    lambda <= 0 (c = 0, not GL 2.1's 1/2: lambda = 0.3 under a LINEAR
    magnification with NEAREST_MIPMAP_* is minified by both); llvmpipe
    blends two levels by the fraction of 0.5 fast_log2(rho^2) (with the
    exact log2, a quarter of the trilinear pixels are off by more than 1),
    softpipe by the exact log2; llvmpipe's 8-bit filtering makes the 1 LSB.
    """
    from raster.gl import mesa

    if not mesa.available("llvmpipe"):
        pytest.skip(mesa.unavailable_reason("llvmpipe"))
    args = (_GL_ENUMS[min_filter], _GL_ENUMS[mag_filter], _GL_ENUMS[wrap])
    for driver, approx in (("llvmpipe", True), ("softpipe", False)):
        theirs = mesa.render(textured_quads_scene, MESA_SIZE, MESA_SIZE, driver=driver, args=args).color
        diff = np.abs(_our_quads(min_filter, mag_filter, wrap, approx).astype(int) - theirs).max(-1)
        if "linear" not in min_filter + mag_filter:
            assert diff.max() == 0, driver
        assert diff.max() <= 2, driver
        assert (diff > 1).mean() < 1e-3, driver


# ---------------------------------------------------------------------------
# Validation


@pytest.mark.parametrize("kwargs, error, word", [
    (dict(min_filter="bilinear"), ValueError, "min_filter"),
    (dict(min_filter=1), TypeError, "min_filter"),
    (dict(mag_filter="linear_mipmap_linear"), ValueError, "mag_filter"),
    (dict(wrap_s="clamp_to_border"), ValueError, "wrap_s"),
    (dict(wrap_t=None), TypeError, "wrap_t"),
    (dict(border_color=(1, 0, 0)), ValueError, "border_color"),
    (dict(border_color=(1, 0, 0, np.nan)), ValueError, "border_color"),
    (dict(min_lod="0"), TypeError, "min_lod"),
    (dict(max_lod=np.inf), ValueError, "max_lod"),
    (dict(base_level=-1), ValueError, "base_level"),
    (dict(max_level=1.5), TypeError, "max_level"),
    (dict(mipmaps="yes"), ValueError, "mipmaps"),
    (dict(mipmaps=False), ValueError, "min_filter"),  # the default filter needs mipmaps
    (dict(float_texels="no"), TypeError, "float_texels"),
])
def test_parameter_errors_name_the_argument(kwargs, error, word):
    with pytest.raises(error, match=word):
        Texture(np.zeros((2, 2), np.uint8), **kwargs)


@pytest.mark.parametrize("image, error", [
    (np.zeros((2, 2, 5)), ValueError),
    (np.zeros(4), ValueError),
    (np.zeros((0, 3)), ValueError),
    (np.zeros((2, MAX_SIZE + 1), np.uint8), ValueError),
    (np.full((2, 2), np.nan), ValueError),
    (np.zeros((2, 2), np.int32), TypeError),
    ("texture.png", TypeError),
    (None, TypeError),
    ([[0, 1], [2]], TypeError),
])
def test_image_errors_name_the_argument(image, error):
    with pytest.raises(error, match="image"):
        glu_build_mipmaps(image)
    if image is not None:  # None is Texture's "no image yet"
        with pytest.raises(error, match="image"):
            Texture(image)


def test_level_errors():
    tex = Texture.empty()
    with pytest.raises(ValueError, match="level"):
        tex.set_level(15, np.zeros((1, 1), np.uint8))
    with pytest.raises(TypeError, match="level"):
        tex.set_level(0.5, np.zeros((1, 1), np.uint8))
    with pytest.raises(ValueError, match="level 0"):
        tex.set_sub_image(0, 0, 0, np.zeros((1, 1), np.uint8))
    tex.set_level(0, np.zeros((2, 2), np.uint8))
    with pytest.raises(ValueError, match="does not fit"):
        tex.set_sub_image(0, 1, 0, np.zeros((1, 2), np.uint8))
    with pytest.raises(ValueError, match="switch_over"):
        tex.packed(switch_over=np.nan)
    with pytest.raises(ValueError, match="switch_over"):
        tex.packed(switch_over="spec")
    tex.set_level(0, np.zeros((0, 2), np.uint8))  # empty: removes the level, as GL does
    assert tex.defined_levels == []


def test_float_input_is_clamped_and_rounded_as_gl_does():
    img = np.array([[-0.5, 0.5, 2.0, 0.25]], np.float32)
    assert Texture(img, mipmaps=False, min_filter="nearest").level(0)[0, :, 0].tolist() == [0, 128, 255, 64]
    u16 = np.array([[0, 65535, 32768]], np.uint16)
    assert Texture(u16, mipmaps=False, min_filter="nearest").level(0)[0, :, 0].tolist() == [0, 255, 128]


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "--glu-worker":
        sys.exit(_glu_worker(sys.argv[2], sys.argv[3]))
    sys.exit(pytest.main([__file__, *sys.argv[1:]]))


def test_lod_of_zero_infinite_and_nan_derivatives():
    # rho = 0: log2 -> -inf, min_lod; rho = inf (derivatives overflowing float32): max_lod, the last
    # level, as llvmpipe draws it (tests/test_stiff.py); NaN: min_lod.
    p = params(min_lod=-2.0, max_lod=7.5)
    x = np.array([0.0, np.inf, np.nan], f32)
    out = np.empty((3, 3), f32)
    _scalars(x, p, out)
    np.testing.assert_array_equal(out[:, 1], [-2.0, 7.5, -2.0])
