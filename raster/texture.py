"""Texture objects and their mip pyramids: images in, packed arrays for ``kernels.texture`` out.

``Texture(image, ...)`` is the scene API's texture: ``image`` is any top-down
array imageio reads, (H, W) or (H, W, C) with C in 1..4 (luminance,
luminance-alpha, RGB, RGBA), uint8, uint16, bool or float in [0, 1].  It is
stored as GL stores a ``GL_RGBA8`` texture: four 8-bit channels (luminance
copied to RGB, a missing alpha set to 1, floats rounded to the nearest step,
as Mesa does), or as float32 with ``float_texels=True``.

Row order.  Texel rows are kept in GL's order, bottom-up: row 0 is at t = 0,
the first row glTexImage2D reads.  The constructor flips its top-down image
into that order; ``set_level`` (glTexImage2D) and ``glu_build_mipmaps``
(gluBuild2DMipmaps) take arrays already in it.

The pyramid.  ``mipmaps=True`` builds every level down to 1x1 for any size:
each level halves each side with floor, at least 1 (GL's rule for
non-power-of-two chains), by an exact box filter: an even side averages
pairs, an odd side 2m + 1 -> m weighs three texels (m - i, m, i + 1) / (2m + 1),
the area of each under the output texel, so the mean is kept.
``mipmaps="glu"`` builds instead what ``gluBuild2DMipmaps`` would (see
``glu_build_mipmaps``): GLU's rescale to powers of two, then halving.

Completeness (GL 2.1 3.8.10, as Mesa tests it): the base level must exist; a
mipmapping minification filter also needs every level from base to
q = min(max_level, base + floor(log2(larger side))) at exactly the halved
sizes, and max_level >= base.  An incomplete texture disables texturing
silently (``complete`` is False); ``packed()`` still gives safe arrays.

``packed()`` gives ``Packed``: the arrays and codes ``kernels.texture``
samples (its docstring has the layout).
"""

from __future__ import annotations

import math
import numbers
import sys
from typing import NamedTuple

import numpy as np

from kernels import texture as K

__all__ = ["Texture", "Packed", "glu_build_mipmaps", "level_sizes", "downsample", "MAX_SIZE", "MAX_LEVELS"]

MAX_SIZE = 16384  # GL_MAX_TEXTURE_SIZE, as llvmpipe reports it
MAX_LEVELS = 15  # log2(MAX_SIZE) + 1

# GL's defaults (glTexParameter) where the scene API does not choose its own.
GL_DEFAULT_MIN_FILTER = "nearest_mipmap_linear"

if sys.byteorder != "little":  # the RGBA8 view below puts red in the low byte only on little-endian
    raise ImportError("raster.texture packs RGBA8 texels for little-endian machines only")


class Packed(NamedTuple):
    """A texture as ``kernels.texture`` samples it."""

    texels: np.ndarray  # (N,) uint32 RGBA8, red in the low byte; or (N, 4) float32 RGBA
    levels: np.ndarray  # (L, 3) int32 rows (offset, width, height), by absolute level number
    params: np.ndarray  # (K.PARAMS_WIDTH,) float32, see kernels.texture.P_*
    min_filter: int  # kernels.texture filter code
    mag_filter: int
    wrap_s: int  # kernels.texture wrap code
    wrap_t: int
    complete: bool  # False: GL would not texture at all


# ---------------------------------------------------------------------------
# Images in


def _as_image(image, name: str, *, allow_empty: bool = False) -> np.ndarray:
    """(H, W, C) array, C in 1..4, uint8 or float32, validated; same row order as given."""
    if isinstance(image, (str, bytes)) or image is None:
        raise TypeError(f"{name} must be an array, got {type(image).__name__}")
    try:
        a = np.asarray(image)
    except Exception as e:  # noqa: BLE001 - ragged nested lists and the like
        raise TypeError(f"{name} must be an array: {e}") from None
    if a.ndim == 2:
        a = a[:, :, None]
    if a.ndim != 3 or not 1 <= a.shape[2] <= 4:
        raise ValueError(f"{name} must be (H, W) or (H, W, C) with C in 1..4, got shape {np.shape(image)}")
    if a.shape[0] == 0 or a.shape[1] == 0:
        if allow_empty:
            return a
        raise ValueError(f"{name} must not be empty, got shape {np.shape(image)}")
    if a.shape[0] > MAX_SIZE or a.shape[1] > MAX_SIZE:
        raise ValueError(f"{name} is {a.shape[1]}x{a.shape[0]}; the largest texture side is {MAX_SIZE}")
    if a.dtype == np.uint8:
        return a
    if a.dtype == np.bool_:
        return a.astype(np.uint8) * np.uint8(255)
    if a.dtype == np.uint16:
        return (a.astype(np.float32) / np.float32(65535.0)).astype(np.float32)
    if a.dtype.kind == "f":
        f = a.astype(np.float32)
        if not np.isfinite(f).all():
            raise ValueError(f"{name} has NaN or infinite values")
        # GL clamps colours going into a normalised texture format.
        return np.clip(f, 0.0, 1.0)
    raise TypeError(f"{name} must be uint8, uint16, bool or float, got dtype {a.dtype}")


def _to_rgba(a: np.ndarray, float_texels: bool) -> np.ndarray:
    """(H, W, C) uint8/float32 -> (H, W, 4) uint8 (float_texels False) or float32, C-contiguous."""
    if float_texels:
        f = a.astype(np.float32) / np.float32(255.0) if a.dtype == np.uint8 else a.astype(np.float32)
        one = np.float32(1.0)
    else:
        # GL's float to unorm8: round to nearest (Mesa: lrintf, halves to even).
        f = a if a.dtype == np.uint8 else np.rint(a * np.float32(255.0)).astype(np.uint8)
        one = np.uint8(255)
    h, w, c = f.shape
    out = np.empty((h, w, 4), f.dtype)
    if c <= 2:  # luminance (and alpha)
        out[..., 0:3] = f[..., 0:1]
        out[..., 3] = f[..., 1] if c == 2 else one
    else:
        out[..., 0:3] = f[..., 0:3]
        out[..., 3] = f[..., 3] if c == 4 else one
    return out


# ---------------------------------------------------------------------------
# The pyramid


def level_sizes(width: int, height: int) -> list[tuple[int, int]]:
    """GL's chain of (width, height) from a base level down to 1x1: floor halving, at least 1."""
    sizes = [(int(width), int(height))]
    while sizes[-1] != (1, 1):
        w, h = sizes[-1]
        sizes.append((max(1, w // 2), max(1, h // 2)))
    return sizes


def _halve_axis(a: np.ndarray, axis: int) -> np.ndarray:
    """Box filter of ``a`` (float32) to floor(n / 2) along ``axis`` (n = 1 is left alone)."""
    n = a.shape[axis]
    if n == 1:
        return a
    m = n // 2
    a = np.moveaxis(a, axis, 0)
    if n % 2 == 0:
        out = a[0::2] + a[1::2]
        out *= np.float32(0.5)
    else:
        # Output texel i covers input [i n / m, (i + 1) n / m): all of texel 2i + 1 and
        # parts of 2i and 2i + 2 whose areas are (m - i) / m and (i + 1) / m texels.
        i = np.arange(m, dtype=np.float32).reshape((m,) + (1,) * (a.ndim - 1))
        out = (m - i) * a[0 : 2 * m : 2]
        out += np.float32(m) * a[1 : 2 * m : 2]
        out += (i + 1) * a[2 : 2 * m + 1 : 2]
        out /= np.float32(n)
    return np.moveaxis(out, 0, axis)


def downsample(level: np.ndarray) -> np.ndarray:
    """The next level of a (H, W, 4) level: each side halved (floor, at least 1) by a box filter.

    Filtered in float32 (for 8-bit texels the weighted sums are exact
    integers); uint8 levels are rounded to nearest, float32 levels stay float32.
    """
    f = _halve_axis(_halve_axis(level.astype(np.float32), 0), 1)
    if level.dtype == np.uint8:
        return np.clip(np.rint(f), 0, 255).astype(np.uint8)
    return f.astype(np.float32, copy=False)


def _pyramid(base: np.ndarray) -> list[np.ndarray]:
    levels = [base]
    while levels[-1].shape[:2] != (1, 1):
        levels.append(np.ascontiguousarray(downsample(levels[-1])))
    return levels


# ---------------------------------------------------------------------------
# gluBuild2DMipmaps, as Mesa's GLU (libutil/mipmap.c) computes it


def _glu_nearest_power(value: int) -> int:
    """GLU's nearestPower: the power of two nearest value, halfway cases (3 * 2**k) rounding up."""
    i = 1
    while True:
        if value == 1:
            return i
        if value == 3:
            return i * 4
        value >>= 1
        i *= 2


def _glu_closest_fit(width: int, height: int, max_size: int) -> tuple[int, int]:
    """GLU's closestFit with GL >= 1.1: nearest powers, halved together until a proxy fits.

    The proxy is level 1 at half size, which fits when level 0 is at most max_size.
    """
    w, h = _glu_nearest_power(width), _glu_nearest_power(height)
    while (w > max_size or h > max_size) and (w, h) != (1, 1):
        w, h = max(1, w >> 1), max(1, h >> 1)
    return w, h


def _glu_spans(n_in: int, n_out: int, clamp: bool):
    """GLU's box edges per output texel along one axis: (low_int, low_float, high_int, high_float).

    The same float32 running sums as scale_internal_ubyte/float, including
    its clamp of the high row to the last input row (rows only, not columns).
    """
    f32 = np.float32
    conv = f32(f32(n_in) / f32(n_out))
    conv_int = int(math.floor(float(conv)))
    conv_float = f32(conv - f32(conv_int))
    low_i, low_f, high_i, high_f = 0, f32(0.0), conv_int, conv_float
    out = np.empty((n_out, 4), np.float64)
    for k in range(n_out):
        if clamp and high_i >= n_in:
            high_i = n_in - 1
        out[k] = low_i, low_f, high_i, high_f
        low_i, low_f = high_i, high_f
        high_i += conv_int
        high_f = f32(high_f + conv_float)
        if high_f > 1:
            high_f = f32(high_f - f32(1.0))
            high_i += 1
    return (out[:, 0].astype(np.int64), out[:, 1].astype(np.float32),
            out[:, 2].astype(np.int64), out[:, 3].astype(np.float32), conv)


def _glu_scale(a: np.ndarray, wout: int, hout: int) -> np.ndarray:
    """scale_internal_ubyte / scale_internal_float: GLU's box filter, in its float32 arithmetic.

    Each output texel sums its input texels in GLU's order (first row, last
    row, the columns between, the body), so the float32 roundings, and the
    truncation to 8 bits, are GLU's.  Vectorised over the output texels whose
    boxes span the same number of rows and of columns.
    """
    hin, win, comps = a.shape
    if win == 2 * wout and hin == 2 * hout:
        return _glu_halve(a)
    f32 = np.float32
    lx, lxf, hx, hxf, convx = _glu_spans(win, wout, clamp=False)
    ly, lyf, hy, hyf, convy = _glu_spans(hin, hout, clamp=True)
    area = f32(convx * convy)
    # One column and one row of padding: GLU reads column win with weight 0 when
    # the ratio is an integer (it does not clamp columns).
    v = np.zeros((hin + 1, win + 1, comps), np.float32)
    v[:hin, :win] = a
    out = np.empty((hout, wout, comps), np.float32)
    nx_all = hx - lx
    ny_all = hy - ly
    one = f32(1.0)
    for ny in np.unique(ny_all):
        rows = np.nonzero(ny_all == ny)[0]
        r_ly, r_hy = ly[rows], hy[rows]
        r_lyf, r_hyf = lyf[rows][:, None, None], hyf[rows][:, None, None]
        for nx in np.unique(nx_all):
            cols = np.nonzero(nx_all == nx)[0]
            c_lx, c_hx = lx[cols], hx[cols]
            c_lxf, c_hxf = lxf[cols][None, :, None], hxf[cols][None, :, None]

            def V(yi, xi):
                return v[yi[:, None], xi[None, :]]

            if ny > 0 and nx > 0:
                yp = one - r_lyf
                tot = V(r_ly, c_lx) * (yp * (one - c_lxf))
                for l in range(1, nx):
                    tot = tot + V(r_ly, c_lx + l) * yp
                tot = tot + V(r_ly, c_hx) * (yp * c_hxf)
                tot = tot + V(r_hy, c_lx) * (r_hyf * (one - c_lxf))
                for l in range(1, nx):
                    tot = tot + V(r_hy, c_lx + l) * r_hyf
                tot = tot + V(r_hy, c_hx) * (r_hyf * c_hxf)
                for m in range(1, ny):
                    tot = tot + (V(r_ly + m, c_lx) * (one - c_lxf) + V(r_ly + m, c_hx) * c_hxf)
            elif ny > 0:
                xp = c_hxf - c_lxf
                tot = V(r_ly, c_lx) * ((one - r_lyf) * xp)
                for m in range(1, ny):
                    tot = tot + V(r_ly + m, c_lx) * xp
                tot = tot + V(r_hy, c_lx) * (xp * r_hyf)
            elif nx > 0:
                yp = r_hyf - r_lyf
                tot = V(r_ly, c_lx) * ((one - c_lxf) * yp)
                for l in range(1, nx):
                    tot = tot + V(r_ly, c_lx + l) * yp
                tot = tot + V(r_ly, c_hx) * (yp * c_hxf)
            else:
                tot = V(r_ly, c_lx) * ((r_hyf - r_lyf) * (c_hxf - c_lxf))
            for m in range(1, ny):  # the body, after the rim, as GLU adds it
                for l in range(1, nx):
                    tot = tot + V(r_ly + m, c_lx + l)
            out[np.ix_(rows, cols)] = tot / area
    if a.dtype == np.uint8:
        return np.clip(np.trunc(out), 0, 255).astype(np.uint8)  # C's float to GLubyte truncates
    return out


def _glu_halve(a: np.ndarray) -> np.ndarray:
    """halveImage_ubyte / halveImage_float and their 1-D versions (power-of-two sides)."""
    h, w = a.shape[:2]
    if w == 1 or h == 1:
        p = a.reshape(-1, 2, a.shape[2])  # a single row or column, in memory order
        if a.dtype == np.uint8:
            r = ((p[:, 0].astype(np.int32) + p[:, 1]) // 2).astype(np.uint8)  # truncates, no rounding
        else:
            r = (p[:, 0] + p[:, 1]) / np.float32(2.0)
        return r.reshape(max(1, h // 2), max(1, w // 2), a.shape[2])
    t00, t01 = a[0::2, 0::2], a[0::2, 1::2]
    t10, t11 = a[1::2, 0::2], a[1::2, 1::2]
    if a.dtype == np.uint8:
        s = t00.astype(np.int32) + t01 + t10 + t11
        return ((s + 2) // 4).astype(np.uint8)
    return (((t00 + t01) + t10) + t11) / np.float32(4.0)


def glu_build_mipmaps(image, *, max_size: int = MAX_SIZE) -> list[np.ndarray]:
    """The levels gluBuild2DMipmaps uploads for ``image``, as Mesa's GLU 9 computes them.

    ``image``: (H, W) or (H, W, C) uint8 or float, rows in memory order (GL's,
    bottom-up) as glTexImage2D would read them.  Returns levels 0..n, each
    with the same channels and dtype (uint8, else float32), the last 1x1.

    GLU's rule (libutil/mipmap.c, gluBuild2DMipmaps -> closestFit ->
    gluBuild2DMipmapLevelsCore): each side goes to ``nearestPower``, the
    power of two nearest it with ties (3 * 2**k) going up, so 640 -> 512,
    480 -> 512, 5 -> 4, 6 -> 8; both are halved together while the texture
    exceeds ``max_size``.  An image of other size is rescaled to that by
    ``scale_internal_ubyte`` (a box filter in float32, truncated to 8 bits;
    its last output row takes weight only from the first input row of its
    box, as GLU's clamp makes it) and each further level halves the one
    before: (a + b + c + d + 2) // 4 in 2-D, (a + b) // 2 (truncating) once a
    side is 1; float data the same without the integer steps.
    """
    a = _as_image(image, "image")
    squeeze = np.ndim(image) == 2
    if a.dtype != np.uint8:
        a = a.astype(np.float32)
    h, w = a.shape[:2]
    wp, hp = _glu_closest_fit(w, h, int(max_size))
    n = max(wp.bit_length(), hp.bit_length()) - 1
    cur = a if (w, h) == (wp, hp) else _glu_scale(a, wp, hp)
    levels = [np.ascontiguousarray(cur)]
    for _ in range(n):
        cur = _glu_halve(cur)
        levels.append(np.ascontiguousarray(cur))
    if squeeze:
        levels = [lv[:, :, 0] for lv in levels]
    return levels


# ---------------------------------------------------------------------------
# Parameters


def _choice(value, name: str, allowed: tuple[str, ...]) -> int:
    if not isinstance(value, str):
        raise TypeError(f"{name} must be a string, one of {allowed}, got {type(value).__name__}")
    if value not in allowed:
        raise ValueError(f"{name} must be one of {allowed}, got {value!r}")
    return allowed.index(value)


def _real(value, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return v


def _level_number(value, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__}")
    if value < 0:
        raise ValueError(f"{name} must be non-negative, got {value}")
    return int(value)


def _color(value, name: str) -> tuple[float, float, float, float]:
    try:
        c = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be 4 numbers (r, g, b, a), got {value!r}") from None
    if c.shape != (4,):
        raise ValueError(f"{name} must be 4 numbers (r, g, b, a), got shape {c.shape}")
    if not np.isfinite(c).all():
        raise ValueError(f"{name} must be finite, got {value!r}")
    return tuple(float(x) for x in np.clip(c, 0.0, 1.0))  # GL clamps the border colour


class Texture:
    """A 2-D texture: mip levels plus GL's sampling parameters.

    ``Texture(image, ...)`` (scene API): ``image`` top-down, any size; see the
    module docstring for formats.  ``Texture.empty()`` (GL front end): no
    levels and GL's default parameters, for ``set_level`` to fill.

    Parameters are attributes, validated when set: ``min_filter`` (one of
    ``kernels.texture.FILTERS``), ``mag_filter`` ("nearest", "linear"),
    ``wrap_s``, ``wrap_t`` (``kernels.texture.WRAPS``), ``border_color``,
    ``min_lod``, ``max_lod``, ``lod_bias``, ``base_level``, ``max_level``.
    """

    def __init__(self, image=None, *, min_filter="linear_mipmap_linear", mag_filter="linear",
                 wrap_s="repeat", wrap_t="repeat", border_color=(0.0, 0.0, 0.0, 0.0), mipmaps=True,
                 min_lod=-1000.0, max_lod=1000.0, lod_bias=0.0, base_level=0, max_level=1000,
                 float_texels=False):
        if not isinstance(float_texels, (bool, np.bool_)):
            raise TypeError(f"float_texels must be True or False, got {type(float_texels).__name__}")
        self._float = bool(float_texels)
        self._levels: dict[int, np.ndarray] = {}
        self._packed_texels = None  # (texels, levels) for the current levels, or None
        # Whether the image has an alpha channel: GL's RGB and luminance textures leave the fragment's
        # alpha alone under GL_REPLACE and GL_DECAL (the raster.gl front end sets it per glTexImage2D).
        self.has_alpha = True
        self.min_filter = min_filter
        self.mag_filter = mag_filter
        self.wrap_s = wrap_s
        self.wrap_t = wrap_t
        self.border_color = border_color
        self.min_lod = min_lod
        self.max_lod = max_lod
        self.lod_bias = lod_bias
        self.base_level = base_level
        self.max_level = max_level
        if image is None:
            return
        if mipmaps not in (True, False, "glu"):
            raise ValueError(f"mipmaps must be True, False or 'glu', got {mipmaps!r}")
        if mipmaps is False and K.is_mipmapped(self._min):
            raise ValueError(f"min_filter {min_filter!r} needs mipmaps: pass mipmaps=True, or a min_filter "
                             "of 'nearest' or 'linear'")
        a = _as_image(image, "image")[::-1]  # top-down in, GL's bottom-up rows inside
        self.has_alpha = a.ndim == 3 and a.shape[2] in (2, 4)
        base = self.base_level
        if mipmaps == "glu":
            chain = [_to_rgba(lv, self._float) for lv in glu_build_mipmaps(a)]
        elif mipmaps:
            chain = _pyramid(_to_rgba(a, self._float))
        else:
            chain = [_to_rgba(a, self._float)]
        for i, lv in enumerate(chain):
            if base + i < MAX_LEVELS:
                self._levels[base + i] = np.ascontiguousarray(lv)

    @classmethod
    def empty(cls, *, float_texels=False) -> "Texture":
        """A texture object as glGenTextures/glBindTexture make it: no levels, GL's default parameters."""
        return cls(None, min_filter=GL_DEFAULT_MIN_FILTER, float_texels=float_texels)

    # -- levels -------------------------------------------------------------

    def set_level(self, level: int, image) -> None:
        """glTexImage2D: replace mip ``level`` with ``image``, rows bottom-up (GL's order).

        Any channel count and dtype the constructor takes; an empty image (or
        None) removes the level, as a zero-sized glTexImage2D does.
        """
        level = _level_number(level, "level")
        if level >= MAX_LEVELS:
            raise ValueError(f"level must be below {MAX_LEVELS}, got {level}")
        if image is None:
            a = None
        else:
            a = _as_image(image, "image", allow_empty=True)
            if a.shape[0] == 0 or a.shape[1] == 0:
                a = None
        if a is None:
            self._levels.pop(level, None)
        else:
            self._levels[level] = np.ascontiguousarray(_to_rgba(a, self._float))
        self._packed_texels = None

    def set_sub_image(self, level: int, x: int, y: int, image) -> None:
        """glTexSubImage2D: overwrite the texels from column x, row y (bottom-up rows) of ``level``."""
        level = _level_number(level, "level")
        x = _level_number(x, "x")
        y = _level_number(y, "y")
        if level not in self._levels:
            raise ValueError(f"level {level} has no image to update")
        dst = self._levels[level]
        a = _as_image(image, "image", allow_empty=True)
        h, w = a.shape[:2]
        if x + w > dst.shape[1] or y + h > dst.shape[0]:
            raise ValueError(f"a {w}x{h} image at ({x}, {y}) does not fit level {level} of "
                             f"{dst.shape[1]}x{dst.shape[0]}")
        if h and w:
            dst[y : y + h, x : x + w] = _to_rgba(a, self._float)
            self._packed_texels = None

    def level(self, level: int) -> np.ndarray | None:
        """Mip ``level`` as (H, W, 4), rows bottom-up (uint8, or float32 with float_texels), or None."""
        lv = self._levels.get(level)
        return None if lv is None else lv.copy()

    @property
    def float_texels(self) -> bool:
        return self._float

    @property
    def defined_levels(self) -> list[int]:
        return sorted(self._levels)

    @property
    def size(self) -> tuple[int, int] | None:
        """(width, height) of the base level, None when it has no image."""
        lv = self._levels.get(self.base_level)
        return None if lv is None else (lv.shape[1], lv.shape[0])

    # -- parameters ---------------------------------------------------------

    min_filter = property(lambda self: K.FILTERS[self._min])
    mag_filter = property(lambda self: K.MAG_FILTERS[self._mag])
    wrap_s = property(lambda self: K.WRAPS[self._wrap_s])
    wrap_t = property(lambda self: K.WRAPS[self._wrap_t])

    @min_filter.setter
    def min_filter(self, v):
        self._min = _choice(v, "min_filter", K.FILTERS)

    @mag_filter.setter
    def mag_filter(self, v):
        self._mag = _choice(v, "mag_filter", K.MAG_FILTERS)

    @wrap_s.setter
    def wrap_s(self, v):
        self._wrap_s = _choice(v, "wrap_s", K.WRAPS)

    @wrap_t.setter
    def wrap_t(self, v):
        self._wrap_t = _choice(v, "wrap_t", K.WRAPS)

    @property
    def border_color(self) -> tuple[float, float, float, float]:
        return self._border

    @border_color.setter
    def border_color(self, v):
        self._border = _color(v, "border_color")

    @property
    def min_lod(self) -> float:
        return self._min_lod

    @min_lod.setter
    def min_lod(self, v):
        self._min_lod = _real(v, "min_lod")

    @property
    def max_lod(self) -> float:
        return self._max_lod

    @max_lod.setter
    def max_lod(self, v):
        self._max_lod = _real(v, "max_lod")

    @property
    def lod_bias(self) -> float:
        return self._lod_bias

    @lod_bias.setter
    def lod_bias(self, v):
        self._lod_bias = _real(v, "lod_bias")

    @property
    def base_level(self) -> int:
        return self._base

    @base_level.setter
    def base_level(self, v):
        self._base = _level_number(v, "base_level")

    @property
    def max_level(self) -> int:
        return self._max_level

    @max_level.setter
    def max_level(self, v):
        self._max_level = _level_number(v, "max_level")

    # -- completeness and packing --------------------------------------------

    def _last_level(self) -> int | None:
        """q for a complete texture (base when not mipmapped), None when incomplete."""
        base = self._base
        lv = self._levels.get(base)
        if lv is None:
            return None
        if not K.is_mipmapped(self._min):
            return base
        if self._max_level < base:
            return None
        chain = level_sizes(lv.shape[1], lv.shape[0])
        q = min(base + len(chain) - 1, self._max_level)
        for i in range(base + 1, q + 1):
            got = self._levels.get(i)
            if got is None or (got.shape[1], got.shape[0]) != chain[i - base]:
                return None
        return q

    @property
    def complete(self) -> bool:
        """GL's completeness for the current filters; an incomplete texture does not texture."""
        return self._last_level() is not None

    def _texels(self):
        if self._packed_texels is None:
            top = max(self._levels, default=-1)
            rows = np.zeros((top + 1, 3), np.int64)
            rows[:, 1:] = 1  # placeholders: texel 0, 1x1
            parts, offset = [], 0
            for i in sorted(self._levels):
                lv = self._levels[i]
                h, w = lv.shape[:2]
                rows[i] = offset, w, h
                parts.append(lv.reshape(h * w, 4))
                offset += h * w
            if offset >= 2**31:
                raise ValueError("texture too large for 32-bit texel indices")
            dtype = np.float32 if self._float else np.uint8
            flat = np.ascontiguousarray(np.concatenate(parts) if parts else np.zeros((1, 4), dtype))
            texels = flat if self._float else flat.view(np.uint32).reshape(-1)
            levels = np.ascontiguousarray(rows if len(rows) else np.array([[0, 1, 1]]), dtype=np.int32)
            self._packed_texels = (texels, levels)
        return self._packed_texels

    def packed(self, switch_over="mesa") -> Packed:
        """The arrays and codes ``kernels.texture`` samples; see its docstring for the layout.

        ``switch_over`` is c, the lambda at or below which the texture is
        magnified: "mesa" is 0, what llvmpipe and softpipe both do (measured
        in tests/test_texture_units.py, and what GL 3.1 and later allow);
        "gl21" is GL 2.1's rule (``kernels.texture.switch_over``: 0.5 for a
        LINEAR magnification with a NEAREST_MIPMAP_* minification); or a
        number.  An incomplete texture packs safely (q = base, only existing
        levels) with ``complete`` False.
        """
        if isinstance(switch_over, str):
            if switch_over not in ("mesa", "gl21"):
                raise ValueError(f"switch_over must be 'mesa', 'gl21' or a number, got {switch_over!r}")
            c = 0.0 if switch_over == "mesa" else K.switch_over(self._min, self._mag)
        else:
            c = _real(switch_over, "switch_over")
        texels, levels = self._texels()
        q = self._last_level()
        complete = q is not None
        base = self._base
        if not complete:
            q = base
        if base >= len(levels):  # no base image: point at a placeholder, never sampled
            base = q = 0
        size = self._levels.get(base)
        params = np.zeros(K.PARAMS_WIDTH, np.float32)
        params[K.P_BORDER : K.P_BORDER + 4] = self._border
        params[K.P_MIN_LOD] = self._min_lod
        params[K.P_MAX_LOD] = self._max_lod
        params[K.P_LOD_BIAS] = self._lod_bias
        params[K.P_BASE_LEVEL] = base
        params[K.P_MAX_LEVEL] = q
        params[K.P_SWITCH] = c
        params[K.P_BASE_WIDTH] = 1 if size is None else size.shape[1]
        params[K.P_BASE_HEIGHT] = 1 if size is None else size.shape[0]
        return Packed(texels, levels, params, self._min, self._mag, self._wrap_s, self._wrap_t, complete)

    def __repr__(self) -> str:
        size = self.size
        dims = "no image" if size is None else f"{size[0]}x{size[1]}"
        return (f"Texture({dims}, levels {self.defined_levels}, min_filter={self.min_filter!r}, "
                f"mag_filter={self.mag_filter!r}, wrap=({self.wrap_s!r}, {self.wrap_t!r}))")
