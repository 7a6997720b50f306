"""Multisampling: sample positions, and the raster path that covers, depth-tests and writes per sample.

Sample positions are the standard D3D / Vulkan patterns: a rotated grid for
4 samples, sparse n-rooks patterns for 8 and 16 (every row and every column
of the 1/N-pixel grid holds one sample, so an edge along either axis is
estimated to 1/N).  They are taken in GL's window coordinates, (0, 0) the
pixel's bottom-left corner and y up, as llvmpipe takes its 4x pattern (its
GL_SAMPLE_POSITION reports these numbers, and its 4x images match raster's:
tests/test_antialias.py).  ``OFFSETS[code, s]`` is sample ``s``'s offset
from the pixel centre in fixed-point units (1/256 pixel, ``kernels.setup``).
Offsets are multiples of 1/16 pixel, so an edge function at a sample is the
integer value at the centre plus ``A ox + B oy``: exact, and the fill rule
holds per sample.
"""

import numpy as np
from numba import njit

from . import key as K
from .depth import depth_pass
from .layout import BLOCK, BLOCK_PIXELS, BLOCKS_PER_TILE, TILE_PIXELS
from .stack import borrowed, stack_empty, stack_empty_2d

# Sample counts by the key's SAMPLES code (kernels.key): code 0 is single-sample rendering.
COUNTS = (1, 4, 8, 16)
MAX_SAMPLES = 16

# (x, y) in [0, 1) from the pixel's bottom-left corner, y up (GL's SAMPLE_POSITION): the standard patterns.
_STANDARD = {
    1: ((0.5, 0.5),),
    4: ((0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875)),
    8: ((0.5625, 0.3125), (0.4375, 0.6875), (0.8125, 0.5625), (0.3125, 0.1875),
        (0.1875, 0.8125), (0.0625, 0.4375), (0.6875, 0.9375), (0.9375, 0.0625)),
    16: ((0.5625, 0.5625), (0.4375, 0.3125), (0.3125, 0.625), (0.75, 0.4375),
         (0.1875, 0.375), (0.625, 0.8125), (0.8125, 0.6875), (0.6875, 0.1875),
         (0.375, 0.875), (0.5, 0.0625), (0.25, 0.125), (0.125, 0.75),
         (0.0, 0.5), (0.9375, 0.25), (0.875, 0.9375), (0.0625, 0.0)),
}


def _fixed_offsets(n: int) -> np.ndarray:
    """(MAX_SAMPLES, 2) int64: pattern ``n``'s offsets from the centre in 1/256 pixel; zero-padded."""
    out = np.zeros((MAX_SAMPLES, 2), dtype=np.int64)
    for s, (x, y) in enumerate(_STANDARD[n]):
        out[s, 0] = round((x - 0.5) * 256)
        out[s, 1] = round((y - 0.5) * 256)
    return out


OFFSETS = np.stack([_fixed_offsets(n) for n in COUNTS])  # (4, 16, 2) int64, indexed by code
# How far (fixed-point units, per axis) a sample lies from its pixel centre at most: setup's box reach.
REACH = tuple(int(np.abs(OFFSETS[code]).max()) for code in range(len(COUNTS)))
# Untextured boxes up to this many pixels (of the tile's part of the widened box) are drawn with
# the small-triangle arithmetic: per-sample depth and per-pixel barycentrics from float64 planes;
# larger ones with the blocks' (float32 planes from each block's corner).  The boundary is where
# the rounding changes, so moving it changes images by an LSB of depth here and there.
SMALL_TRIANGLE_PIXELS = 16
# Untextured, unlit-per-pixel boxes up to this many pixels are drawn in stamps (_sample_stamps), with
# the arithmetic their size calls for; Phong boxes up to SMALL_TRIANGLE_PIXELS pixel by pixel;
# the rest in 8x8 blocks.
STAMP_TRIANGLE_PIXELS = 128


def code_of(samples: int) -> int:
    """The key's SAMPLES code for a sample count (1, 4, 8 or 16)."""
    return COUNTS.index(samples)


def sample_offsets(samples: int) -> np.ndarray:
    """(samples, 2) int64 offsets from the pixel centre in 1/256 pixel, x right, y up."""
    return OFFSETS[code_of(samples), :samples].copy()


# -- the raster path ----------------------------------------------------------------------------
#
# Reached from kernels.raster.raster_tiles, per triangle and tile, when the key has a SAMPLES code.
# Coverage and depth are per sample: each sample's edge values are the centre's plus A ox + B oy
# (exact integers), its depth the depth plane at the sample; the colour is computed once per
# pixel, at the pixel centre (GL without centroid sampling), for the pixels where some sample
# passed, and written to each sample that passed.  The pieces are kernels.raster's, unchanged.

# The key bits _cover_block needs when it only covers and tests depth (no barycentrics).
_COVER_BITS = K.DEPTH_TEST | K.DEPTH_WRITE | K.DEPTH_FUNC_MASK
_CENTRE = np.zeros((MAX_SAMPLES, 2), dtype=np.int64)


@njit(forceinline=True, error_model="numpy")
def _offsets(key):
    """The sample offsets the key asks for (a compile-time constant table)."""
    if key & K.SAMPLES_AT_CENTRE:
        return _CENTRE
    return OFFSETS[(key >> K.SAMPLES_SHIFT) & 3]


@njit(forceinline=True, error_model="numpy")
def _centre_barycentrics(key, pf, w1, w2):
    """Barycentrics at the block's pixel centres (perspective-correct), where the colour is computed."""
    for k in range(BLOCK_PIXELS):
        fi = np.float32(k & (BLOCK - 1))
        fj = np.float32(k >> 3)
        v1 = pf[R.PF_L1] + pf[R.PF_L1 + 1] * fi + pf[R.PF_L1 + 2] * fj
        v2 = pf[R.PF_L2] + pf[R.PF_L2 + 1] * fi + pf[R.PF_L2 + 2] * fj
        if key & K.PERSPECTIVE:
            v1, v2 = R._perspective(v1, v2, pf[R.PF_Q], pf[R.PF_Q + 1], pf[R.PF_Q + 2], pf[R.PF_Q + 3],
                                    pf[R.PF_Q + 4])
        w1[k] = v1
        w2[k] = v2


@njit(cache=True, error_model="numpy")
def _small_triangle(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                    za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr, flat,
                    side, lights, material, model, cm, pts, col, lit):
    """A triangle whose box is a few pixels, pixel by pixel: samples covered and tested, one colour."""
    func = (key >> K.DEPTH_FUNC_SHIFT) & 7
    n = COUNTS[(key >> K.SAMPLES_SHIFT) & 3]
    offsets = _offsets(key)
    # How far an edge can rise from the centre to a sample: a pixel below that on some edge has no
    # sample inside (most pixels of the widened box of a small triangle), and is skipped at once.
    reach = 0 if key & K.SAMPLES_AT_CENTRE else REACH[(key >> K.SAMPLES_SHIFT) & 3]
    r0 = (abs(a0 >> 8) + abs(b0 >> 8)) * reach
    r1 = (abs(a1 >> 8) + abs(b1 >> 8)) * reach
    r2 = (abs(a2 >> 8) + abs(b2 >> 8)) * reach
    for y in range(y0, y1 + 1):
        py = oy + y
        for x in range(x0, x1 + 1):
            px = ox + x
            e0 = a0 * px + b0 * py + c0
            e1 = a1 * px + b1 * py + c1
            e2 = a2 * px + b2 * py + c2
            if e0 + r0 < 0 or e1 + r1 < 0 or e2 + r2 < 0:
                continue
            p = R._pixel_offset(x, y)
            passed = 0
            for s in range(n):
                sx = offsets[s, 0]
                sy = offsets[s, 1]
                # a0 = 256 A: the edge moves by A sx + B sy at a sample (sx, sy) in 1/256 pixel.
                if ((e0 + (a0 >> 8) * sx + (b0 >> 8) * sy) | (e1 + (a1 >> 8) * sx + (b1 >> 8) * sy)
                        | (e2 + (a2 >> 8) * sx + (b2 >> 8) * sy)) < 0:
                    continue
                fx = px + sx / 256.0
                fy = py + sy / 256.0
                z = min(max(np.float32(za * fx + zb * fy + zc), np.float32(0.0)), np.float32(1.0))
                q = s * TILE_PIXELS + p
                if key & K.DEPTH_TEST:
                    if not depth_pass(func, z, dtile[q]):
                        continue
                if key & K.DEPTH_WRITE:
                    dtile[q] = z
                passed |= 1 << s
            if passed == 0:
                continue
            v1 = np.float32(0.0)
            v2 = np.float32(0.0)
            if key & (K.INTERP_COLOR | K.PHONG):
                v1 = np.float32(la1 * px + lb1 * py + lc1)
                v2 = np.float32(la2 * px + lb2 * py + lc2)
                if key & K.PERSPECTIVE:
                    v1, v2 = R._perspective(v1, v2, q0, dq1, dq2, q1, q2)
            if key & K.PHONG:
                color = R._phong_pixel(key, attr, v1, v2, side, lights, material, model, cm, pts, col, lit)
            else:
                color = R._color_at(key, attr, v1, v2, flat)
            for s in range(n):
                if (passed >> s) & 1:
                    ctile[s * TILE_PIXELS + p] = color


# A stamp is two rows of a block, 16 pixels contiguous in each sample's plane (kernels.raster's
# stamps): its pixels are vector lanes, and each sample is one pass over them.
STAMP_ROWS = 2
STAMP = STAMP_ROWS * BLOCK


@njit(forceinline=True, error_model="numpy")
def _sample_stamps(key, exact, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                   za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr, flat, cst):
    """A small untextured triangle in 2x8 stamps: a stamp's colours once, then each sample's coverage,
    depth test and writes over its 16 pixels in vector lanes, with selects instead of branches.

    ``exact`` (a constant at each call) picks the arithmetic that gives the other paths' bits: that
    of ``_small_triangle`` (each sample's depth and each pixel's barycentrics from the float64
    planes at that point, rounded once) or that of the blocks (``_cover_samples``,
    ``_centre_barycentrics``: float32 planes stepped from the block's corner).  Edge values are exact
    either way (integers below 2**51 in float64).  The colour is computed at every pixel centre of
    the stamp and written to the samples that passed, as the other paths write it.
    """
    func = (key >> K.DEPTH_FUNC_SHIFT) & 7
    n = COUNTS[(key >> K.SAMPLES_SHIFT) & 3]
    offsets = _offsets(key)
    fa0, fa1, fa2, fb0, fb1, fb2, zx, zy, l1x, l1y, l2x, l2y = R._stamp_steps(a0, a1, a2, b0, b1, b2, za, zb, la1, lb1,
                                                                               la2, lb2)
    for by in range(y0 // BLOCK, y1 // BLOCK + 1):
        py = oy + by * BLOCK
        for bx in range(x0 // BLOCK, x1 // BLOCK + 1):
            px = ox + bx * BLOCK
            lo_x = x0 - bx * BLOCK
            hi_x = x1 - bx * BLOCK
            lo_y = y0 - by * BLOCK
            hi_y = y1 - by * BLOCK
            e0 = a0 * px + b0 * py + c0
            e1 = a1 * px + b1 * py + c1
            e2 = a2 * px + b2 * py + c2
            fpx = np.float64(px)
            fpy = np.float64(py)
            l10 = np.float32(la1 * px + lb1 * py + lc1)
            l20 = np.float32(la2 * px + lb2 * py + lc2)
            base = (by * BLOCKS_PER_TILE + bx) * BLOCK_PIXELS
            for sr in range(max(lo_y, 0) // STAMP_ROWS, min(hi_y, BLOCK - 1) // STAMP_ROWS + 1):
                off = base + sr * STAMP
                # Each edge's largest value over the stamp's part of the box: the samples that no
                # pixel of it can hold are skipped, and the stamp if none is left.
                i_lo = max(lo_x, 0)
                i_hi = min(hi_x, BLOCK - 1)
                j_lo = max(lo_y, sr * STAMP_ROWS)
                j_hi = min(hi_y, sr * STAMP_ROWS + STAMP_ROWS - 1)
                m0 = e0 + max(a0 * i_lo, a0 * i_hi) + max(b0 * j_lo, b0 * j_hi)
                m1 = e1 + max(a1 * i_lo, a1 * i_hi) + max(b1 * j_lo, b1 * j_hi)
                m2 = e2 + max(a2 * i_lo, a2 * i_hi) + max(b2 * j_lo, b2 * j_hi)
                hit = 0
                for s in range(n):
                    sx = offsets[s, 0]
                    sy = offsets[s, 1]
                    if (m0 + (a0 >> 8) * sx + (b0 >> 8) * sy >= 0 and m1 + (a1 >> 8) * sx + (b1 >> 8) * sy >= 0
                            and m2 + (a2 >> 8) * sx + (b2 >> 8) * sy >= 0):
                        hit |= 1 << s
                if hit == 0:
                    continue
                for k in range(STAMP):
                    i = k & (BLOCK - 1)
                    j = sr * STAMP_ROWS + (k >> 3)
                    if exact:
                        v1 = np.float32(la1 * (fpx + i) + lb1 * (fpy + j) + lc1)
                        v2 = np.float32(la2 * (fpx + i) + lb2 * (fpy + j) + lc2)
                    else:
                        v1 = l10 + l1x * np.float32(i) + l1y * np.float32(j)
                        v2 = l20 + l2x * np.float32(i) + l2y * np.float32(j)
                    if key & K.PERSPECTIVE:
                        v1, v2 = R._perspective(v1, v2, q0, dq1, dq2, q1, q2)
                    cst[k] = R._color_at(key, attr, v1, v2, flat)
                for s in range(n):
                    if not (hit >> s) & 1:
                        continue
                    sx = offsets[s, 0]
                    sy = offsets[s, 1]
                    # a0 = 256 A: an edge moves by A sx + B sy at a sample (sx, sy) in 1/256 pixel.
                    fe0 = np.float64(e0 + (a0 >> 8) * sx + (b0 >> 8) * sy)
                    fe1 = np.float64(e1 + (a1 >> 8) * sx + (b1 >> 8) * sy)
                    fe2 = np.float64(e2 + (a2 >> 8) * sx + (b2 >> 8) * sy)
                    fsx = fpx + sx / 256.0
                    fsy = fpy + sy / 256.0
                    z0 = np.float32(za * fsx + zb * fsy + zc)
                    at = s * TILE_PIXELS + off
                    cs = ctile[at:at + STAMP]
                    ds = dtile[at:at + STAMP]
                    for k in range(STAMP):
                        i = k & (BLOCK - 1)
                        j = sr * STAMP_ROWS + (k >> 3)
                        di = np.float64(i)
                        dj = np.float64(j)
                        inside = ((fe0 + fa0 * di + fb0 * dj >= 0.0) & (fe1 + fa1 * di + fb1 * dj >= 0.0)
                                  & (fe2 + fa2 * di + fb2 * dj >= 0.0))
                        inside = inside & (di >= lo_x) & (di <= hi_x) & (dj >= lo_y) & (dj <= hi_y)
                        if exact:
                            z = np.float32(za * (fsx + di) + zb * (fsy + dj) + zc)
                        else:
                            z = z0 + zx * np.float32(i) + zy * np.float32(j)
                        z = min(max(z, np.float32(0.0)), np.float32(1.0))
                        stored = ds[k]
                        ok = inside & depth_pass(func, z, stored) if key & K.DEPTH_TEST else inside
                        if key & K.DEPTH_WRITE:
                            ds[k] = z if ok else stored
                        # A masked store: as a select (``cst[k] if ok else cs[k]``) the two loads
                        # became one from a select of their addresses, which kept the loop scalar.
                        if ok:
                            cs[k] = cst[k]


@njit(forceinline=True, error_model="numpy")
def _cover_samples(key, dtile, base, px, py, e0, e1, e2, a0, b0, a1, b1, a2, b2, m, nn, za, zb, zc, pe, pf,
                   smask, live, anymask, w1, w2):
    """Coverage and depth of every sample of one block: ``smask[s]`` per sample, ``anymask`` their union.

    ``m`` and ``nn`` are the edges' largest and smallest steps over a block (as in kernels.raster);
    a sample whose edges miss the whole block is marked not ``live`` and costs nothing more.
    Returns whether any sample of the block passed.
    """
    n = COUNTS[(key >> K.SAMPLES_SHIFT) & 3]
    offsets = _offsets(key)
    for k in range(BLOCK_PIXELS):
        anymask[k] = False
    for s in range(n):
        sx = offsets[s, 0]
        sy = offsets[s, 1]
        es0 = e0 + (a0 >> 8) * sx + (b0 >> 8) * sy
        es1 = e1 + (a1 >> 8) * sx + (b1 >> 8) * sy
        es2 = e2 + (a2 >> 8) * sx + (b2 >> 8) * sy
        live[s] = not (es0 + m[0] < 0 or es1 + m[1] < 0 or es2 + m[2] < 0)
        if not live[s]:
            continue
        full = (es0 + nn[0] >= 0 and es1 + nn[1] >= 0 and es2 + nn[2] >= 0 and pe[R.PE_LO_X] <= 0
                and pe[R.PE_LO_Y] <= 0 and pe[R.PE_HI_X] >= BLOCK - 1 and pe[R.PE_HI_Y] >= BLOCK - 1)
        pe[R.PE_E] = es0
        pe[R.PE_E + 1] = es1
        pe[R.PE_E + 2] = es2
        pf[R.PF_Z] = za * (px + sx / 256.0) + zb * (py + sy / 256.0) + zc
        at = s * TILE_PIXELS + base
        mask = smask[s]
        R._cover_block(key & _COVER_BITS, not full, dtile[at:at + BLOCK_PIXELS], pe, pf, mask, w1, w2)
        for k in range(BLOCK_PIXELS):
            anymask[k] |= mask[k]
    return R._any(anymask)


@njit(forceinline=True, error_model="numpy")
def _extremes(a, b, m, nn, i):
    """An edge's largest and smallest change from a block's corner over the block (corners its gradient picks)."""
    m[i] = max(a, 0) * (BLOCK - 1) + max(b, 0) * (BLOCK - 1)
    nn[i] = min(a, 0) * (BLOCK - 1) + min(b, 0) * (BLOCK - 1)


@njit(cache=True, error_model="numpy")
def _sample_blocks(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2, za, zb, zc,
                   la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr, tex, flat, side, lights, material,
                   model, cm, texels, levels, tparams, env_color, tex_alpha, w1, w2, pe, pf):
    """A triangle in 8x8 blocks: each sample's coverage and depth over a block, then the block's colours."""
    n = COUNTS[(key >> K.SAMPLES_SHIFT) & 3]
    # Scratch on the stack (kernels.stack): allocated on the heap, it cost a malloc and free each.
    smask = stack_empty_2d(MAX_SAMPLES, BLOCK_PIXELS, np.bool_)
    live = stack_empty(MAX_SAMPLES, np.bool_)
    anymask = stack_empty(BLOCK_PIXELS, np.bool_)
    shaded = stack_empty(BLOCK_PIXELS, np.uint32)
    # Each edge's largest and smallest step over a block, tested per sample in _cover_samples.
    m = stack_empty(3, np.int64)
    nn = stack_empty(3, np.int64)
    _extremes(a0, b0, m, nn, 0)
    _extremes(a1, b1, m, nn, 1)
    _extremes(a2, b2, m, nn, 2)
    pe[R.PE_A] = a0
    pe[R.PE_A + 1] = a1
    pe[R.PE_A + 2] = a2
    pe[R.PE_B] = b0
    pe[R.PE_B + 1] = b1
    pe[R.PE_B + 2] = b2
    pf[R.PF_Z + 1] = za
    pf[R.PF_Z + 2] = zb
    pf[R.PF_L1 + 1] = la1
    pf[R.PF_L1 + 2] = lb1
    pf[R.PF_L2 + 1] = la2
    pf[R.PF_L2 + 2] = lb2
    pf[R.PF_Q] = q0
    pf[R.PF_Q + 1] = dq1
    pf[R.PF_Q + 2] = dq2
    pf[R.PF_Q + 3] = q1
    pf[R.PF_Q + 4] = q2
    for by in range(y0 // BLOCK, y1 // BLOCK + 1):
        py = oy + by * BLOCK
        for bx in range(x0 // BLOCK, x1 // BLOCK + 1):
            px = ox + bx * BLOCK
            e0 = a0 * px + b0 * py + c0
            e1 = a1 * px + b1 * py + c1
            e2 = a2 * px + b2 * py + c2
            base = (by * BLOCKS_PER_TILE + bx) * BLOCK_PIXELS
            pe[R.PE_LO_X] = x0 - bx * BLOCK
            pe[R.PE_HI_X] = x1 - bx * BLOCK
            pe[R.PE_LO_Y] = y0 - by * BLOCK
            pe[R.PE_HI_Y] = y1 - by * BLOCK
            if not _cover_samples(key, dtile, base, px, py, e0, e1, e2, a0, b0, a1, b1, a2, b2, m, nn,
                                  za, zb, zc, pe, pf, smask, live, anymask, w1, w2):
                continue
            if key & (K.INTERP_COLOR | K.PHONG | K.TEXTURE):
                pf[R.PF_L1] = la1 * px + lb1 * py + lc1
                pf[R.PF_L2] = la2 * px + lb2 * py + lc2
                _centre_barycentrics(key, pf, w1, w2)
            if key & K.TEXTURE:
                R._texture_stage(key, shaded, anymask, w1, w2, attr, tex, flat, side, lights, material, model,
                                 cm, texels, levels, tparams, env_color, tex_alpha)
            elif key & K.PHONG:
                R._phong_stage(key, shaded, anymask, w1, w2, attr, side, lights, material, model, cm)
            else:
                R._color_block(key, shaded, anymask, w1, w2, attr, flat)
            for s in range(n):
                if not live[s]:
                    continue
                at = s * TILE_PIXELS + base
                cs = ctile[at:at + BLOCK_PIXELS]  # a slice: indexing ctile[at + k] made the stores a scatter
                for k in range(BLOCK_PIXELS):
                    if smask[s, k]:
                        cs[k] = shaded[k]


@njit(forceinline=True, error_model="numpy")
def multisample_triangle(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                         za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr, tex, flat, side,
                         lights, material, model, cm, pts, col, lit, texels, levels, tparams, env_color,
                         tex_alpha, w1, w2, pe, pf):
    """One triangle over one tile of a multisample buffer (the arguments are kernels.raster's locals).

    Three paths, by the box of the triangle's part in this tile: stamps for untextured boxes up to
    STAMP_TRIANGLE_PIXELS (Phong ones up to SMALL_TRIANGLE_PIXELS pixel by pixel instead), 8x8
    blocks for the rest.  The stamps round as the path that drew a box of that size before them
    did (SMALL_TRIANGLE_PIXELS), so the images are those of the pixel walk and the blocks.
    """
    box = (x1 - x0 + 1) * (y1 - y0 + 1)
    if not (key & K.TEXTURE) and box <= STAMP_TRIANGLE_PIXELS:
        ctile = borrowed(ctile)
        dtile = borrowed(dtile)
        attr = borrowed(attr)
        if key & K.PHONG:
            if box <= SMALL_TRIANGLE_PIXELS:
                _small_triangle(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                                za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr, flat,
                                side, lights, material, model, cm, pts, col, lit)
                return
        else:
            cst = stack_empty(STAMP, np.uint32)
            if box <= SMALL_TRIANGLE_PIXELS:
                _sample_stamps(key, True, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                               za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr, flat, cst)
            else:
                _sample_stamps(key, False, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2,
                               c2, za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr, flat, cst)
            return
    _sample_blocks(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2, za, zb, zc,
                   la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr, tex, flat, side, lights, material,
                   model, cm, texels, levels, tparams, env_color, tex_alpha, w1, w2, pe, pf)


from . import raster as R  # noqa: E402  (at the end: kernels.raster imports this module, and its pieces are used only when compiled)
