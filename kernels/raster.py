"""The raster kernel: a parallel loop over screen tiles, one thread per tile.

Takes the binned triangles (``kernels.binning``), the setup rows
(``kernels.setup``) and the tiled framebuffer (``kernels.layout``), and writes
colour and depth in place.  Each tile is walked in 8x8 blocks: blocks outside
a triangle are skipped by testing its edge functions at the block's corners,
the others are drawn by ``_draw_block`` in two passes over its 64 pixels:
coverage, depth test and barycentrics first (a loop LLVM vectorises), then
the colour of the pixels that passed.

The key (``kernels.key``) arrives as a compile-time literal: each branch on it
folds away, so a variant contains only the pieces its scene uses.
"""

import numpy as np
from numba import literally, njit, prange

from . import key as K
from .depth import depth_pass
from .layout import BLOCK, BLOCKS_PER_TILE, TILE
from .lighting import shade
from .shade import pack

BLOCK_PIXELS = BLOCK * BLOCK


@njit(cache=True, error_model="numpy")
def _cover_block(key, dtile, base, e0, e1, e2, a0, a1, a2, b0, b1, b2, lo_x, hi_x, lo_y, hi_y,
                 z0, zx, zy, q0, qx, qy, s0, sx, sy, u0, ux, uy, mask, w1, w2):
    """Coverage, depth test and write, barycentrics: returns how many pixels passed."""
    func = (key >> K.DEPTH_FUNC_SHIFT) & 7
    passed = 0
    for j in range(BLOCK):
        fj = np.float32(j)
        for i in range(BLOCK):
            fi = np.float32(i)
            k = j * BLOCK + i
            p = base + k
            inside = ((e0 + a0 * i + b0 * j) | (e1 + a1 * i + b1 * j) | (e2 + a2 * i + b2 * j)) >= 0
            inside = inside & (i >= lo_x) & (i <= hi_x) & (j >= lo_y) & (j <= hi_y)
            z = min(max(z0 + zx * fi + zy * fj, np.float32(0.0)), np.float32(1.0))
            stored = dtile[p]
            if key & K.DEPTH_TEST:
                ok = inside & depth_pass(func, z, stored)
            else:
                ok = inside
            if key & K.DEPTH_WRITE:
                dtile[p] = z if ok else stored
            mask[k] = ok
            passed += ok
            if key & (K.INTERP_COLOR | K.PHONG):
                v1 = s0 + sx * fi + sy * fj
                v2 = u0 + ux * fi + uy * fj
                if key & K.PERSPECTIVE:
                    inv_q = np.float32(1.0) / (q0 + qx * fi + qy * fj)
                    v1 *= inv_q
                    v2 *= inv_q
                w1[k] = v1
                w2[k] = v2
    return passed


@njit(cache=True, error_model="numpy")
def _color_block(key, ctile, base, mask, w1, w2, attr, flat):
    """Gouraud or flat colour of the pixels that passed."""
    if key & K.INTERP_COLOR:
        r0 = attr[0, 0]
        r1 = attr[1, 0]
        r2 = attr[2, 0]
        g0 = attr[0, 1]
        g1 = attr[1, 1]
        g2 = attr[2, 1]
        c0 = attr[0, 2]
        c1 = attr[1, 2]
        c2 = attr[2, 2]
        al0 = attr[0, 3]
        al1 = attr[1, 3]
        al2 = attr[2, 3]
        for k in range(BLOCK_PIXELS):
            v1 = w1[k]
            v2 = w2[k]
            r = r0 + v1 * r1 + v2 * r2
            g = g0 + v1 * g1 + v2 * g2
            b = c0 + v1 * c1 + v2 * c2
            if key & K.SECONDARY:
                # Primary and secondary were clamped per vertex; their sum is clamped in pack.
                r += attr[0, 4] + v1 * attr[1, 4] + v2 * attr[2, 4]
                g += attr[0, 5] + v1 * attr[1, 5] + v2 * attr[2, 5]
                b += attr[0, 6] + v1 * attr[1, 6] + v2 * attr[2, 6]
            col = pack(r, g, b, al0 + v1 * al1 + v2 * al2)
            ctile[base + k] = col if mask[k] else ctile[base + k]
    else:
        for k in range(BLOCK_PIXELS):
            ctile[base + k] = flat if mask[k] else ctile[base + k]


@njit(cache=True, error_model="numpy")
def _phong_block(key, ctile, base, mask, w1, w2, attr, side, lights, material, model, cm, point, color, lit):
    """Per-pixel lighting of the pixels that passed: the vertex stage's ``shade``, per pixel."""
    for k in range(BLOCK_PIXELS):
        if not mask[k]:
            continue
        v1 = w1[k]
        v2 = w2[k]
        for c in range(6):
            point[c] = attr[0, c] + v1 * attr[1, c] + v2 * attr[2, c]
        nx = point[0]
        ny = point[1]
        nz = point[2]
        # Phong shading renormalises the interpolated normal.
        length = np.sqrt(nx * nx + ny * ny + nz * nz)
        if length > 0.0:
            nx /= length
            ny /= length
            nz /= length
        if key & K.PHONG_COLOR:
            for c in range(4):
                color[c] = attr[0, 6 + c] + v1 * attr[1, 6 + c] + v2 * attr[2, 6 + c]
        shade(nx, ny, nz, point[3], point[4], point[5], side, lights, material, model, cm[side], color, lit)
        if key & K.PHONG_SEPARATE:
            r = min(max(lit[0], 0.0), 1.0) + min(max(lit[4], 0.0), 1.0)
            g = min(max(lit[1], 0.0), 1.0) + min(max(lit[5], 0.0), 1.0)
            b = min(max(lit[2], 0.0), 1.0) + min(max(lit[6], 0.0), 1.0)
        else:
            r = lit[0] + lit[4]
            g = lit[1] + lit[5]
            b = lit[2] + lit[6]
        ctile[base + k] = pack(np.float32(r), np.float32(g), np.float32(b), np.float32(lit[3]))


@njit(cache=True, parallel=True, error_model="numpy")
def raster_tiles(key, tiles, tile_start, tile_tris, tiles_x, bbox, edges, zplane, bary, attr,
                 flat_color, front, two_side, lights, material, model, cm, color, depth):
    for n_tile in prange(tiles.shape[0]):
        tile = tiles[n_tile]
        ty = tile // tiles_x
        tx = tile - ty * tiles_x
        ctile = color[ty, tx]
        dtile = depth[ty, tx]
        ox = tx * TILE
        oy = ty * TILE
        # Per-thread scratch, allocated once per tile, never per block.
        mask = np.empty(BLOCK_PIXELS, dtype=np.bool_)
        w1 = np.empty(BLOCK_PIXELS, dtype=np.float32)
        w2 = np.empty(BLOCK_PIXELS, dtype=np.float32)
        point = np.empty(6)
        vcolor = np.ones(4)
        lit = np.empty(7)
        for n in range(tile_start[tile], tile_start[tile + 1]):
            t = tile_tris[n]
            x0 = max(bbox[t, 0] - ox, 0)
            y0 = max(bbox[t, 1] - oy, 0)
            x1 = min(bbox[t, 2] - ox, TILE - 1)
            y1 = min(bbox[t, 3] - oy, TILE - 1)
            a0 = edges[t, 0]
            b0 = edges[t, 1]
            c0 = edges[t, 2]
            a1 = edges[t, 3]
            b1 = edges[t, 4]
            c1 = edges[t, 5]
            a2 = edges[t, 6]
            b2 = edges[t, 7]
            c2 = edges[t, 8]
            # An edge's largest value over a block is at the corner its gradient points to.
            m0 = max(a0, 0) * (BLOCK - 1) + max(b0, 0) * (BLOCK - 1)
            m1 = max(a1, 0) * (BLOCK - 1) + max(b1, 0) * (BLOCK - 1)
            m2 = max(a2, 0) * (BLOCK - 1) + max(b2, 0) * (BLOCK - 1)
            za = zplane[t, 0]
            zb = zplane[t, 1]
            zc = zplane[t, 2]
            attr_t = attr[t]
            side = 1 if (two_side and not front[t]) else 0
            for by in range(y0 // BLOCK, y1 // BLOCK + 1):
                py = oy + by * BLOCK
                for bx in range(x0 // BLOCK, x1 // BLOCK + 1):
                    px = ox + bx * BLOCK
                    e0 = a0 * px + b0 * py + c0
                    e1 = a1 * px + b1 * py + c1
                    e2 = a2 * px + b2 * py + c2
                    if e0 + m0 < 0 or e1 + m1 < 0 or e2 + m2 < 0:
                        continue
                    base = (by * BLOCKS_PER_TILE + bx) * BLOCK_PIXELS
                    passed = _cover_block(
                        key, dtile, base, e0, e1, e2, a0, a1, a2, b0, b1, b2,
                        x0 - bx * BLOCK, x1 - bx * BLOCK, y0 - by * BLOCK, y1 - by * BLOCK,
                        np.float32(za * px + zb * py + zc), np.float32(za), np.float32(zb),
                        np.float32(bary[t, 0] * px + bary[t, 1] * py + bary[t, 2]),
                        np.float32(bary[t, 0]), np.float32(bary[t, 1]),
                        np.float32(bary[t, 3] * px + bary[t, 4] * py + bary[t, 5]),
                        np.float32(bary[t, 3]), np.float32(bary[t, 4]),
                        np.float32(bary[t, 6] * px + bary[t, 7] * py + bary[t, 8]),
                        np.float32(bary[t, 6]), np.float32(bary[t, 7]),
                        mask, w1, w2)
                    if passed == 0:
                        continue
                    if key & K.PHONG:
                        _phong_block(key, ctile, base, mask, w1, w2, attr_t, side, lights, material,
                                     model, cm, point, vcolor, lit)
                    else:
                        _color_block(key, ctile, base, mask, w1, w2, attr_t, flat_color[t])


@njit(cache=True)
def _entry(key, tiles, tile_start, tile_tris, tiles_x, bbox, edges, zplane, bary, attr,
           flat_color, front, two_side, lights, material, model, cm, color, depth):
    """Hands ``key`` on as a literal, so each key is its own variant, cached on disk."""
    raster_tiles(literally(key), tiles, tile_start, tile_tris, tiles_x, bbox, edges, zplane, bary,
                 attr, flat_color, front, two_side, lights, material, model, cm, color, depth)


_variants = {}


def rasterize(key, *args):
    """Run the variant for ``key``.

    Calling ``_entry`` from Python makes Numba retry the call with the key as
    a literal every time (about 10 ms); so the first call per key goes through
    it, and later calls go straight to that variant's compiled entry point.
    The arguments' types never change (``raster.pipeline`` fixes them).
    """
    fn = _variants.get(key)
    if fn is not None:
        return fn(key, *args)
    _entry(key, *args)
    for sig, cres in _entry.overloads.items():
        if getattr(sig[0], "literal_value", None) == key:
            _variants[key] = cres.entry_point
    return None
