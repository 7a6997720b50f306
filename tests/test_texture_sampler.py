"""The RGBA8 fixed-point sampler of kernels.texture (llvmpipe's arithmetic) and the raster block's choice of it.

The texture block filters RGBA8 textures under GL_REPEAT / GL_CLAMP_TO_EDGE in
8.8 fixed point with two channels per 32-bit lane (``sample_packed_on``),
every other texture with the float sampler (``sample_on``).  Checked here:
the lerp against llvmpipe's formula on every input, the fixed-point footprint
against its definition, the packed sampler against the exact float one within
the rounding the fixed point allows, and which textures take which path; the
pictures themselves are compared with llvmpipe in tests/test_texture.py.
"""

from __future__ import annotations

import numpy as np
import pytest
from numba import njit

from kernels import texture as K
from raster.texture import Texture

f32 = np.float32


# Not cached (no cache=True): Numba checks a cached function against its own file only,
# so after an edit of kernels/texture.py a cached driver would go on testing the old code.


@njit(error_model="numpy")
def _lerp_many(p0, p1, w, out):
    for k in range(p0.shape[0]):
        out[k] = K.lerp_packed(p0[k], p1[k], w[k])


@njit(error_model="numpy")
def _footprint_many(s, size, mode, out):
    for k in range(s.shape[0]):
        i0, i1, w = K.linear_fixed(s[k], np.int32(size), mode)
        out[k, 0] = i0
        out[k, 1] = i1
        out[k, 2] = w


@njit(error_model="numpy")
def _both_many(texels, levels, params, s, t, lam, min_filter, mag_filter, wrap_s, wrap_t, out):
    """Per point: the packed sample's four channels / 255, then the float sample's."""
    for k in range(s.shape[0]):
        p = K.sample_packed_on(texels, levels, params, s[k], t[k], lam[k], min_filter, mag_filter, wrap_s, wrap_t,
                               K.EITHER)
        out[k, 0] = K.unorm8(p, 0)
        out[k, 1] = K.unorm8(p, 8)
        out[k, 2] = K.unorm8(p, 16)
        out[k, 3] = K.unorm8(p, 24)
        r, g, b, a = K.sample_on(texels, levels, params, s[k], t[k], lam[k], min_filter, mag_filter, wrap_s, wrap_t,
                                 K.EITHER)
        out[k, 4] = r
        out[k, 5] = g
        out[k, 6] = b
        out[k, 7] = a


@njit(error_model="numpy")
def _packed_fixed(texels, wrap_s, wrap_t):
    return K.packed_fixed(texels, wrap_s, wrap_t)


def _pack(c):
    c = np.asarray(c, np.uint32)
    return c[..., 0] | (c[..., 1] << 8) | (c[..., 2] << 16) | (c[..., 3] << 24)


def test_lerp_is_llvmpipes_on_every_input():
    """v0 + ((v1 - v0) w + 128) >> 8 per channel (pmulhrsw in llvmpipe's 16-bit lanes), for all v0, v1, w."""
    v = np.arange(256, dtype=np.int64)
    v0, v1, w = (a.ravel() for a in np.meshgrid(v, v, v, indexing="ij"))
    want = v0 + (((v1 - v0) * w + 128) >> 8)
    # Each channel of the pair carries a different permutation, so a carry or a swap between channels shows.
    c0 = np.stack([v0, v1, 255 - v0, (v0 * 7) % 256], -1)
    c1 = np.stack([v1, v0, 255 - v1, (v1 * 7) % 256], -1)
    out = np.empty(v0.size, np.uint32)
    _lerp_many(_pack(c0), _pack(c1), w.astype(np.int32), out)
    got = np.stack([(out >> (8 * c)) & 0xFF for c in range(4)], -1).astype(np.int64)
    expect = c0 + (((c1 - c0) * w[:, None] + 128) >> 8)
    np.testing.assert_array_equal(expect[:, 0], want)
    np.testing.assert_array_equal(got, expect)
    assert want.min() >= 0 and want.max() <= 255


@pytest.mark.parametrize("mode, size", [(K.REPEAT, 8), (K.REPEAT, 5), (K.CLAMP_TO_EDGE, 8), (K.CLAMP_TO_EDGE, 6)])
def test_footprint_is_round_256_s_size(mode, size):
    """u = round(256 s size) - 128 (s reduced to its period), i0 = floor(u / 256), weight u mod 256, wrapped."""
    rng = np.random.default_rng(5)
    s = np.concatenate([rng.uniform(-3, 4, 4000), np.arange(-2 * size, 3 * size + 1) / (2.0 * size),
                        [np.nan, np.inf, -np.inf, 1e30]]).astype(f32)
    out = np.empty((s.size, 3), np.int32)
    _footprint_many(s, size, mode, out)
    r = np.nan_to_num(s, nan=0.0, posinf=1.0, neginf=0.0).astype(np.float64)
    r = r - np.floor(r) if mode == K.REPEAT else np.clip(r, 0.0, 1.0)
    u = np.rint(r.astype(f32) * f32(256 * size)).astype(np.int64) - 128
    i0, w = u >> 8, u & 255
    if mode == K.REPEAT:
        want0, want1 = i0 % size, (i0 + 1) % size
    else:
        want0, want1 = np.clip(i0, 0, size - 1), np.clip(i0 + 1, 0, size - 1)
    np.testing.assert_array_equal(out[:, 0], want0)
    np.testing.assert_array_equal(out[:, 1], want1)
    np.testing.assert_array_equal(out[:, 2], w)


def _noise_texture(size, **kw):
    rng = np.random.default_rng(11)
    img = rng.integers(0, 256, (size, size, 4), dtype=np.uint8)
    return Texture(img, **kw)


@pytest.mark.parametrize("min_filter, tol", [("linear", 2), ("linear_mipmap_nearest", 2),
                                             ("nearest_mipmap_linear", 2), ("linear_mipmap_linear", 3),
                                             ("nearest", 0), ("nearest_mipmap_nearest", 0)])
@pytest.mark.parametrize("wrap", ["repeat", "clamp_to_edge"])
def test_packed_sample_is_the_exact_sample_rounded(min_filter, tol, wrap):
    """Within ``tol`` LSB of the float sampler on random noise: each fixed-point lerp rounds its result and
    its weight (half an LSB each); nearest texels are the same bytes.  A wrong weight, level or channel
    order would be off by tens of LSB on noise."""
    mag = "linear" if tol else "nearest"  # a linear magnification would round too
    tex = _noise_texture(32, wrap_s=wrap, wrap_t=wrap, min_filter=min_filter, mag_filter=mag)
    p = tex.packed()
    rng = np.random.default_rng(3)
    n = 20000
    s = rng.uniform(-1.5, 2.5, n).astype(f32)
    t = rng.uniform(-1.5, 2.5, n).astype(f32)
    lam = rng.uniform(-1.0, 6.0, n).astype(f32)
    out = np.empty((n, 8), f32)
    _both_many(p.texels, p.levels, p.params, s, t, lam, p.min_filter, p.mag_filter, p.wrap_s, p.wrap_t, out)
    diff = np.abs(np.rint(out[:, :4] * 255.0) - out[:, 4:] * 255.0)
    assert diff.max() <= tol + 1e-3, f"packed sample off by {diff.max():.2f} LSB"
    if tol:
        assert (diff > 1e-3).mean() > 0.1, "the fixed point should round somewhere: is the packed path in use?"


def test_packed_path_is_for_rgba8_under_repeat_and_clamp_to_edge():
    rgba8 = np.zeros(4, np.uint32)
    floats = np.zeros((4, 4), f32)
    assert _packed_fixed(rgba8, K.REPEAT, K.REPEAT)
    assert _packed_fixed(rgba8, K.CLAMP_TO_EDGE, K.REPEAT)
    assert _packed_fixed(rgba8, K.REPEAT, K.CLAMP_TO_EDGE)
    assert not _packed_fixed(rgba8, K.MIRRORED_REPEAT, K.REPEAT)
    assert not _packed_fixed(rgba8, K.REPEAT, K.CLAMP)
    assert not _packed_fixed(floats, K.REPEAT, K.REPEAT)
    assert K.packed_fixed(rgba8, K.REPEAT, K.CLAMP_TO_EDGE) and not K.packed_fixed(floats, K.REPEAT, K.REPEAT)


# Not cached: a cached test function would keep the block code it was compiled with after an edit of
# kernels/texture.py (Numba checks a cached function against its own file only).
@njit(error_model="numpy")
def _blocks_both(texels, levels, params, s, t, lam, min_filter, mag_filter, wrap_s, wrap_t, out):
    """Per 8x8 block (rows of ``s``, ``t``; ``lam`` one per quad): the block sampler's texels, then the
    per-pixel packed sampler's, as packed RGBA8."""
    tr = np.empty(64, np.float32)
    tg = np.empty(64, np.float32)
    tb = np.empty(64, np.float32)
    ta = np.empty(64, np.float32)
    for n in range(s.shape[0]):
        K.sample_block_split(texels, levels, params, s[n], t[n], lam[n], tr, tg, tb, ta, min_filter, mag_filter,
                             wrap_s, wrap_t)
        for k in range(64):
            out[n, k, 0] = (np.uint32(tr[k] * 255.0 + 0.5) | (np.uint32(tg[k] * 255.0 + 0.5) << 8)
                            | (np.uint32(tb[k] * 255.0 + 0.5) << 16) | (np.uint32(ta[k] * 255.0 + 0.5) << 24))
            out[n, k, 1] = K.sample_packed_on(texels, levels, params, s[n, k], t[n, k], lam[n, K.quad_of(k)],
                                              min_filter, mag_filter, wrap_s, wrap_t, K.EITHER)


@pytest.mark.parametrize("min_filter", ["nearest_mipmap_linear", "linear_mipmap_linear", "linear_mipmap_nearest",
                                        "nearest", "linear"])
def test_block_shortcuts_give_the_per_pixel_samples(min_filter):
    """The block sampler's shortcuts (one level lookup for a block, the second level skipped where no quad
    blends, one filter for a block on one side of the switch-over) change no texel: on noise, for blocks
    whose quads share a whole-number lambda (weight 0), a fractional one (every quad blends), a mix of
    both on one level pair, lambdas on either side of the switch-over and random ones."""
    tex = _noise_texture(32, wrap_s="repeat", wrap_t="repeat", min_filter=min_filter, mag_filter="linear")
    p = tex.packed()
    rng = np.random.default_rng(7)
    lams = [np.full(16, v) for v in (0.0, 1.0, 2.0, 3.0, 1.25, 2.5, 0.75, -0.5)]
    lams.append(np.where(np.arange(16) % 3 == 0, 1.5, 1.0))  # levels 1 and 2 throughout, some quads blend
    lams.append(np.where(np.arange(16) % 2 == 0, 1.0, 1.0 + 1e-4))  # weights trunc(256 f) = 0 throughout
    lams.append(np.where(np.arange(16) < 8, -0.25, 0.25))  # both sides of the switch-over
    lams += [rng.uniform(-1.0, 5.0, 16) for _ in range(4)]
    lam = np.repeat(np.array(lams, f32), 20, axis=0)
    n = lam.shape[0]
    s = rng.uniform(-1.5, 2.5, (n, 64)).astype(f32)
    t = rng.uniform(-1.5, 2.5, (n, 64)).astype(f32)
    out = np.empty((n, 64, 2), np.uint32)
    _blocks_both(p.texels, p.levels, p.params, s, t, lam, p.min_filter, p.mag_filter, p.wrap_s, p.wrap_t, out)
    np.testing.assert_array_equal(out[..., 0], out[..., 1])
