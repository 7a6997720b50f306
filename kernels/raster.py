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


@njit(inline="always")
def _perspective(l1, l2, q0, dq1, dq2, q1, q2):
    """Screen-space barycentrics to perspective-correct ones: (l_i / w_i) / sum_j (l_j / w_j)."""
    inv = np.float32(1.0) / (q0 + l1 * dq1 + l2 * dq2)
    return l1 * q1 * inv, l2 * q2 * inv


@njit(cache=True, error_model="numpy")
def _cover_block(key, dtile, base, e0, e1, e2, a0, a1, a2, b0, b1, b2, lo_x, hi_x, lo_y, hi_y,
                 z0, zx, zy, l10, l1x, l1y, l20, l2x, l2y, q0, dq1, dq2, q1, q2, mask, w1, w2):
    """Coverage, depth test and write, barycentrics: returns how many pixels passed.

    One loop of 64 iterations with no remainder, so that LLVM vectorises it.
    """
    func = (key >> K.DEPTH_FUNC_SHIFT) & 7
    passed = 0
    # Index a view of the block, not the tile at base + k: an index LLVM cannot prove
    # non-negative carries Numba's wraparound select, which stops vectorisation.
    dblock = dtile[base:base + BLOCK_PIXELS]
    for k in range(BLOCK_PIXELS):
        i = k & (BLOCK - 1)
        j = k >> 3
        fi = np.float32(i)
        fj = np.float32(j)
        inside = ((e0 + a0 * i + b0 * j) | (e1 + a1 * i + b1 * j) | (e2 + a2 * i + b2 * j)) >= 0
        inside = inside & (i >= lo_x) & (i <= hi_x) & (j >= lo_y) & (j <= hi_y)
        z = min(max(z0 + zx * fi + zy * fj, np.float32(0.0)), np.float32(1.0))
        stored = dblock[k]
        if key & K.DEPTH_TEST:
            ok = inside & depth_pass(func, z, stored)
        else:
            ok = inside
        if key & K.DEPTH_WRITE:
            dblock[k] = z if ok else stored
        mask[k] = ok
        passed += ok
        if key & (K.INTERP_COLOR | K.PHONG):
            v1 = l10 + l1x * fi + l1y * fj
            v2 = l20 + l2x * fi + l2y * fj
            if key & K.PERSPECTIVE:
                v1, v2 = _perspective(v1, v2, q0, dq1, dq2, q1, q2)
            w1[k] = v1
            w2[k] = v2
    return passed


@njit(inline="always")
def _color_at(key, attr, v1, v2, flat):
    """Gouraud colour at barycentrics (v1, v2), packed; the flat colour otherwise."""
    if key & K.INTERP_COLOR:
        r = attr[0, 0] + v1 * attr[1, 0] + v2 * attr[2, 0]
        g = attr[0, 1] + v1 * attr[1, 1] + v2 * attr[2, 1]
        b = attr[0, 2] + v1 * attr[1, 2] + v2 * attr[2, 2]
        if key & K.SECONDARY:
            # Primary and secondary were clamped per vertex; their sum is clamped in pack.
            r += attr[0, 4] + v1 * attr[1, 4] + v2 * attr[2, 4]
            g += attr[0, 5] + v1 * attr[1, 5] + v2 * attr[2, 5]
            b += attr[0, 6] + v1 * attr[1, 6] + v2 * attr[2, 6]
        return pack(r, g, b, attr[0, 3] + v1 * attr[1, 3] + v2 * attr[2, 3])
    return flat


@njit(inline="always")
def _phong_at(key, attr, v1, v2, side, lights, material, model, cm, point, color, lit):
    """Per-pixel lighting at barycentrics (v1, v2): the vertex stage's ``shade``, per pixel."""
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
    return pack(np.float32(r), np.float32(g), np.float32(b), np.float32(lit[3]))


@njit(cache=True, error_model="numpy")
def _color_block(key, ctile, base, mask, w1, w2, attr, flat):
    """Gouraud or flat colour of the pixels that passed (a second, vectorisable loop)."""
    cblock = ctile[base:base + BLOCK_PIXELS]
    for k in range(BLOCK_PIXELS):
        col = _color_at(key, attr, w1[k], w2[k], flat)
        cblock[k] = col if mask[k] else cblock[k]


@njit(cache=True, error_model="numpy")
def _phong_block(key, ctile, base, mask, w1, w2, attr, side, lights, material, model, cm, point, color, lit):
    for k in range(BLOCK_PIXELS):
        if mask[k]:
            ctile[base + k] = _phong_at(key, attr, w1[k], w2[k], side, lights, material, model, cm,
                                        point, color, lit)


@njit(inline="always")
def _pixel_offset(x, y):
    """Index inside a tile of pixel (x, y) relative to the tile's corner (kernels.layout)."""
    return ((y >> 3) * BLOCKS_PER_TILE + (x >> 3)) * BLOCK_PIXELS + (y & 7) * BLOCK + (x & 7)


@njit(cache=True, error_model="numpy")
def _small_triangle(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                    za, zb, zc, inv_area, q0, dq1, dq2, q1, q2, attr, flat,
                    side, lights, material, model, cm, point, color, lit):
    """A triangle whose box is a few pixels: visit just those pixels, one by one.

    Most triangles of a dense mesh cover a pixel or none; a whole 8x8 block
    per triangle would cost far more than the triangle does.
    """
    func = (key >> K.DEPTH_FUNC_SHIFT) & 7
    for y in range(y0, y1 + 1):
        py = oy + y
        for x in range(x0, x1 + 1):
            px = ox + x
            e0 = a0 * px + b0 * py + c0
            e1 = a1 * px + b1 * py + c1
            e2 = a2 * px + b2 * py + c2
            if (e0 | e1 | e2) < 0:
                continue
            p = _pixel_offset(x, y)
            z = min(max(np.float32(za * px + zb * py + zc), np.float32(0.0)), np.float32(1.0))
            if key & K.DEPTH_TEST:
                if not depth_pass(func, z, dtile[p]):
                    continue
            if key & K.DEPTH_WRITE:
                dtile[p] = z
            v1 = np.float32(0.0)
            v2 = np.float32(0.0)
            if key & (K.INTERP_COLOR | K.PHONG):
                v1 = np.float32(e1 * inv_area)
                v2 = np.float32(e2 * inv_area)
                if key & K.PERSPECTIVE:
                    v1, v2 = _perspective(v1, v2, q0, dq1, dq2, q1, q2)
            if key & K.PHONG:
                ctile[p] = _phong_at(key, attr, v1, v2, side, lights, material, model, cm, point, color, lit)
            else:
                ctile[p] = _color_at(key, attr, v1, v2, flat)


SMALL_TRIANGLE_PIXELS = 16  # boxes up to this many pixels take the pixel-by-pixel path


@njit(inline="always")
def _gather_attributes(attrs, v0, v1, v2, off, out):
    """One side's attributes of a triangle: the value at vertex 0 and the differences to 1 and 2."""
    for c in range(out.shape[1]):
        a = attrs[v0, off + c]
        out[0, c] = a
        out[1, c] = attrs[v1, off + c] - a
        out[2, c] = attrs[v2, off + c] - a


@njit(cache=True, parallel=True, error_model="numpy")
def raster_tiles(key, tiles, tile_start, tile_tris, tiles_x, bbox, edge_ab, edge_c, zplane, inv_area, verts,
                 flat_color, front, pos_window, attrs, width, two_side, lights, material, model, cm, color, depth):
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
        attr_t = np.zeros((3, width), dtype=np.float32)
        point = np.empty(6)
        vcolor = np.ones(4)
        lit = np.empty(7)
        for n in range(tile_start[tile], tile_start[tile + 1]):
            t = tile_tris[n]
            x0 = max(bbox[t, 0] - ox, 0)
            y0 = max(bbox[t, 1] - oy, 0)
            x1 = min(bbox[t, 2] - ox, TILE - 1)
            y1 = min(bbox[t, 3] - oy, TILE - 1)
            # Edge steps per pixel (kernels.setup: 256 A, 256 B).
            a0 = np.int64(edge_ab[t, 0]) << 8
            b0 = np.int64(edge_ab[t, 1]) << 8
            a1 = np.int64(edge_ab[t, 2]) << 8
            b1 = np.int64(edge_ab[t, 3]) << 8
            a2 = np.int64(edge_ab[t, 4]) << 8
            b2 = np.int64(edge_ab[t, 5]) << 8
            c0 = edge_c[t, 0]
            c1 = edge_c[t, 1]
            c2 = edge_c[t, 2]
            za = zplane[t, 0]
            zb = zplane[t, 1]
            zc = zplane[t, 2]
            ia = inv_area[t]
            v0 = verts[t, 0]
            v1 = verts[t, 1]
            v2 = verts[t, 2]
            side = 1 if (two_side and not front[t]) else 0
            if key & (K.INTERP_COLOR | K.PHONG):
                # Gouraud attributes are per side in attrs; Phong's are shared and the side is per pixel.
                _gather_attributes(attrs, v0, v1, v2, side * width if not (key & K.PHONG) else 0, attr_t)
            q0 = np.float32(1.0)
            q1 = np.float32(1.0)
            q2 = np.float32(1.0)
            if key & K.PERSPECTIVE:
                q0 = np.float32(pos_window[v0, 3])
                q1 = np.float32(pos_window[v1, 3])
                q2 = np.float32(pos_window[v2, 3])
            dq1 = q1 - q0
            dq2 = q2 - q0
            flat = flat_color[t]
            if (x1 - x0 + 1) * (y1 - y0 + 1) <= SMALL_TRIANGLE_PIXELS:
                _small_triangle(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                                za, zb, zc, ia, q0, dq1, dq2, q1, q2, attr_t, flat,
                                side, lights, material, model, cm, point, vcolor, lit)
                continue
            # An edge's largest value over a block is at the corner its gradient points to.
            m0 = max(a0, 0) * (BLOCK - 1) + max(b0, 0) * (BLOCK - 1)
            m1 = max(a1, 0) * (BLOCK - 1) + max(b1, 0) * (BLOCK - 1)
            m2 = max(a2, 0) * (BLOCK - 1) + max(b2, 0) * (BLOCK - 1)
            l1x = np.float32(a1 * ia)
            l1y = np.float32(b1 * ia)
            l2x = np.float32(a2 * ia)
            l2y = np.float32(b2 * ia)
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
                        np.float32(e1 * ia), l1x, l1y, np.float32(e2 * ia), l2x, l2y,
                        q0, dq1, dq2, q1, q2, mask, w1, w2)
                    if passed == 0:
                        continue
                    if key & K.PHONG:
                        _phong_block(key, ctile, base, mask, w1, w2, attr_t, side, lights, material,
                                     model, cm, point, vcolor, lit)
                    else:
                        _color_block(key, ctile, base, mask, w1, w2, attr_t, flat)


@njit(cache=True)
def _entry(key, tiles, tile_start, tile_tris, tiles_x, bbox, edge_ab, edge_c, zplane, inv_area, verts,
           flat_color, front, pos_window, attrs, width, two_side, lights, material, model, cm, color, depth):
    """Hands ``key`` on as a literal, so each key is its own variant, cached on disk."""
    raster_tiles(literally(key), tiles, tile_start, tile_tris, tiles_x, bbox, edge_ab, edge_c, zplane, inv_area,
                 verts, flat_color, front, pos_window, attrs, width, two_side, lights, material, model, cm,
                 color, depth)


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
