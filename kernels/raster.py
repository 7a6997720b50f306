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
from numba import literally, njit, prange, types
from numba.extending import overload

from . import key as K
from .depth import depth_pass
from .layout import BLOCK, BLOCKS_PER_TILE, TILE
from . import texture as T
from .lighting import shade
from .shade import pack

BLOCK_PIXELS = BLOCK * BLOCK


@njit(forceinline=True, error_model="numpy")
def _perspective(l1, l2, q0, dq1, dq2, q1, q2):
    """Screen-space barycentrics to perspective-correct ones: (l_i / w_i) / sum_j (l_j / w_j)."""
    inv = np.float32(1.0) / (q0 + l1 * dq1 + l2 * dq2)
    return l1 * q1 * inv, l2 * q2 * inv


# Per-block parameters travel in two small per-thread arrays (PE: float64 edges and
# bounds, PF: float32 planes): a call of more than 30 arguments is compiled by
# Python as f(*args), which Numba cannot inline, and scalars by the dozen cost
# more to pass than the block costs to draw.
PE_E, PE_A, PE_B, PE_LO_X, PE_HI_X, PE_LO_Y, PE_HI_Y = 0, 3, 6, 9, 10, 11, 12
PE_WIDTH = 13
PF_Z, PF_L1, PF_L2, PF_Q = 0, 3, 6, 9  # value at the block corner, step in x, step in y; q0, dq1, dq2, q1, q2
PF_WIDTH = 14


@njit(forceinline=True, error_model="numpy")
def _cover_block(key, edges, dblock, pe, pf, mask, w1, w2):
    """Coverage, depth test and write, barycentrics of one block, into ``mask``, ``w1``, ``w2``.

    One loop of 64 iterations with no remainder, so that LLVM vectorises it;
    ``edges`` is loop-invariant, so a block wholly inside the triangle runs an
    unswitched copy without edge tests.  The edge functions are evaluated in
    float64: their values stay below 2**51 (kernels.setup), where float64 is
    exact, and float64 lanes vectorise four times better than int64
    multiplies here (measured).
    """
    func = (key >> K.DEPTH_FUNC_SHIFT) & 7
    fe0 = pe[PE_E]
    fe1 = pe[PE_E + 1]
    fe2 = pe[PE_E + 2]
    fa0 = pe[PE_A]
    fa1 = pe[PE_A + 1]
    fa2 = pe[PE_A + 2]
    fb0 = pe[PE_B]
    fb1 = pe[PE_B + 1]
    fb2 = pe[PE_B + 2]
    lo_x = pe[PE_LO_X]
    hi_x = pe[PE_HI_X]
    lo_y = pe[PE_LO_Y]
    hi_y = pe[PE_HI_Y]
    z0 = pf[PF_Z]
    zx = pf[PF_Z + 1]
    zy = pf[PF_Z + 2]
    l10 = pf[PF_L1]
    l1x = pf[PF_L1 + 1]
    l1y = pf[PF_L1 + 2]
    l20 = pf[PF_L2]
    l2x = pf[PF_L2 + 1]
    l2y = pf[PF_L2 + 2]
    q0 = pf[PF_Q]
    dq1 = pf[PF_Q + 1]
    dq2 = pf[PF_Q + 2]
    q1 = pf[PF_Q + 3]
    q2 = pf[PF_Q + 4]
    for k in range(BLOCK_PIXELS):
        i = k & (BLOCK - 1)
        j = k >> 3
        fi = np.float32(i)
        fj = np.float32(j)
        di = np.float64(i)
        dj = np.float64(j)
        if edges:
            inside = ((fe0 + fa0 * di + fb0 * dj >= 0.0) & (fe1 + fa1 * di + fb1 * dj >= 0.0)
                      & (fe2 + fa2 * di + fb2 * dj >= 0.0))
            inside = inside & (di >= lo_x) & (di <= hi_x) & (dj >= lo_y) & (dj <= hi_y)
        else:
            inside = True
        z = min(max(z0 + zx * fi + zy * fj, np.float32(0.0)), np.float32(1.0))
        stored = dblock[k]
        if key & K.DEPTH_TEST:
            ok = inside & depth_pass(func, z, stored)
        else:
            ok = inside
        if key & K.DEPTH_WRITE:
            dblock[k] = z if ok else stored
        mask[k] = ok
        if key & (K.INTERP_COLOR | K.PHONG | K.TEXTURE):
            v1 = l10 + l1x * fi + l1y * fj
            v2 = l20 + l2x * fi + l2y * fj
            if key & K.PERSPECTIVE:
                v1, v2 = _perspective(v1, v2, q0, dq1, dq2, q1, q2)
            w1[k] = v1
            w2[k] = v2


@njit(forceinline=True, error_model="numpy")
def _any(mask):
    """Whether any pixel of the block passed (a separate loop: a count inside the block loop halved its speed)."""
    r = False
    for k in range(BLOCK_PIXELS):
        r |= mask[k]
    return r


@njit(forceinline=True, error_model="numpy")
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


@njit(forceinline=True, error_model="numpy")
def _phong_light(key, attr, v1, v2, side, lights, material, model, cm, point, color, lit):
    """Per-pixel lighting at barycentrics (v1, v2) into ``lit``: the vertex stage's ``shade``, per pixel."""
    for c in range(7):
        point[c] = attr[0, c] + v1 * attr[1, c] + v2 * attr[2, c]
    nx = point[0]
    ny = point[1]
    nz = point[2]
    # Phong shading renormalises the interpolated direction; its length is the vertex
    # normals' interpolated length, which is 1 under GL_NORMALIZE and what GL would
    # light with otherwise, so per-pixel and per-vertex lighting agree on scaled normals.
    length = np.sqrt(nx * nx + ny * ny + nz * nz)
    if length > 0.0:
        scale = point[6] / length
        nx *= scale
        ny *= scale
        nz *= scale
    if key & K.PHONG_COLOR:
        for c in range(4):
            color[c] = attr[0, 7 + c] + v1 * attr[1, 7 + c] + v2 * attr[2, 7 + c]
    shade(nx, ny, nz, point[3], point[4], point[5], side, lights, material, model, cm[side], color, lit)


@njit(forceinline=True, error_model="numpy")
def _phong_at(key, attr, v1, v2, side, lights, material, model, cm, point, color, lit):
    """Per-pixel lighting at barycentrics (v1, v2), packed."""
    _phong_light(key, attr, v1, v2, side, lights, material, model, cm, point, color, lit)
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
def _color_block(key, cblock, mask, w1, w2, attr, flat):
    """Gouraud or flat colour of the pixels that passed (a second, vectorisable loop)."""
    for k in range(BLOCK_PIXELS):
        col = _color_at(key, attr, w1[k], w2[k], flat)
        cblock[k] = col if mask[k] else cblock[k]


@njit(cache=True, error_model="numpy")
def _phong_block(key, ctile, base, mask, w1, w2, attr, side, lights, material, model, cm, point, color, lit):
    for k in range(BLOCK_PIXELS):
        if mask[k]:
            ctile[base + k] = _phong_at(key, attr, w1[k], w2[k], side, lights, material, model, cm,
                                        point, color, lit)


@njit(forceinline=True, error_model="numpy")
def _clamp01(v):
    return min(max(v, np.float32(0.0)), np.float32(1.0))


@njit(cache=True, error_model="numpy")
def _texture_block(key, cblock, mask, w1, w2, attr, tex, flat, side, lights, material, model, cm, point, vcolor,
                   lit, texels, levels, tparams, env_color, tex_alpha, frag, ts, tt):
    """Textured colour of the pixels that passed: fragment colour, then texture coordinates,
    one level of detail per 2x2 quad (llvmpipe's rule), the sample, the texture environment.

    ``tex`` (3, 3) holds s, t, q at vertex 0 and the differences to vertices 1 and 2; ``frag``
    (64, 7) receives the fragment's primary rgba and secondary rgb.
    """
    min_filter = (key >> K.TEX_MIN_SHIFT) & 7
    mag_filter = 1 if key & K.TEX_MAG_LINEAR else 0
    wrap_s = (key >> K.TEX_WRAP_S_SHIFT) & 3
    wrap_t = (key >> K.TEX_WRAP_T_SHIFT) & 3
    env = (key >> K.TEX_ENV_SHIFT) & 3
    for k in range(BLOCK_PIXELS):
        v1 = w1[k]
        v2 = w2[k]
        # Coordinates for every pixel, covered or not: a quad's derivatives need all four.
        q = tex[0, 2] + v1 * tex[1, 2] + v2 * tex[2, 2]
        inv_q = np.float32(1.0) / q
        ts[k] = (tex[0, 0] + v1 * tex[1, 0] + v2 * tex[2, 0]) * inv_q
        tt[k] = (tex[0, 1] + v1 * tex[1, 1] + v2 * tex[2, 1]) * inv_q
        for c in range(4, 7):
            frag[k, c] = np.float32(0.0)
        if not mask[k]:
            continue
        if key & K.PHONG:
            _phong_light(key, attr, v1, v2, side, lights, material, model, cm, point, vcolor, lit)
            if key & K.PHONG_SEPARATE:
                for c in range(3):
                    frag[k, c] = _clamp01(np.float32(lit[c]))
                    frag[k, 4 + c] = _clamp01(np.float32(lit[4 + c]))
            else:
                for c in range(3):
                    frag[k, c] = _clamp01(np.float32(lit[c] + lit[4 + c]))
            frag[k, 3] = _clamp01(np.float32(lit[3]))
        elif key & K.INTERP_COLOR:
            for c in range(4):
                frag[k, c] = attr[0, c] + v1 * attr[1, c] + v2 * attr[2, c]
            if key & K.TEX_SEPARATE:
                for c in range(3):
                    frag[k, 4 + c] = attr[0, 4 + c] + v1 * attr[1, 4 + c] + v2 * attr[2, 4 + c]
        else:
            for c in range(4):
                frag[k, c] = np.float32((flat >> np.uint32(8 * c)) & np.uint32(255)) / np.float32(255.0)
    for jq in range(0, BLOCK, 2):
        for iq in range(0, BLOCK, 2):
            # llvmpipe's quad: first pixel top-left (GL rows run upward), then its right and lower neighbours.
            k00 = (jq + 1) * BLOCK + iq
            k10 = k00 + 1
            k01 = jq * BLOCK + iq
            lam = T.quad_lod(ts[k00], tt[k00], ts[k10], tt[k10], ts[k01], tt[k01], tparams, True)
            for dj in range(2):
                for di in range(2):
                    k = (jq + dj) * BLOCK + iq + di
                    if not mask[k]:
                        continue
                    tr, tg, tb, ta = T.sample(texels, levels, tparams, ts[k], tt[k], lam, min_filter, mag_filter,
                                              wrap_s, wrap_t)
                    if not tex_alpha:
                        ta = np.float32(1.0)
                    fr = frag[k, 0]
                    fg = frag[k, 1]
                    fb = frag[k, 2]
                    fa = frag[k, 3]
                    if env == K.REPLACE:
                        r, g, b = tr, tg, tb
                        a = ta if tex_alpha else fa
                    elif env == K.DECAL:
                        r = fr * (np.float32(1.0) - ta) + tr * ta
                        g = fg * (np.float32(1.0) - ta) + tg * ta
                        b = fb * (np.float32(1.0) - ta) + tb * ta
                        a = fa
                    elif env == K.BLEND:
                        r = fr * (np.float32(1.0) - tr) + env_color[0] * tr
                        g = fg * (np.float32(1.0) - tg) + env_color[1] * tg
                        b = fb * (np.float32(1.0) - tb) + env_color[2] * tb
                        a = fa * ta
                    else:  # MODULATE
                        r = fr * tr
                        g = fg * tg
                        b = fb * tb
                        a = fa * ta
                    # The secondary (specular) colour is added after texturing (GL_SEPARATE_SPECULAR_COLOR).
                    cblock[k] = pack(r + frag[k, 4], g + frag[k, 5], b + frag[k, 6], a)


def _only_if(bit, fn):
    """``fn`` called with the key when the literal key has ``bit``; otherwise nothing, not even typed.

    Numba types and compiles every branch of a function, also those a literal
    key makes dead, and compiles each callee once per key; a guard made by
    ``overload`` decides at typing time, so a variant without texturing never
    compiles the texture block (a third of a variant's compile time).
    """
    def guard(key, *args):
        raise NotImplementedError("only callable from jitted code")

    @overload(guard, jit_options=dict(error_model="numpy"), prefer_literal=True)
    def _guard(key, *args):
        if isinstance(key, types.Literal) and not (key.literal_value & bit):
            def skip(key, *args):
                return None
            return skip

        def run(key, *args):
            fn(key, *args)
        return run

    return guard


@njit(forceinline=True, error_model="numpy")
def _bary_planes(pos_window, v0, v1, v2, a1, b1, c1, a2, b2, c2, ia):
    """Planes of lambda_1 and lambda_2 over integer pixel coordinates, through the unsnapped vertices.

    Coverage uses the snapped vertices; attributes follow the unsnapped ones,
    as llvmpipe's do: snapping moves a vertex by up to 1/512 pixel, which a
    texture with many texels per pixel turns into visible texel shifts.  A
    sliver that snapping widened keeps the planes of its snapped edges
    (lambda_i = E_i / area), whose conditioning is known.
    """
    x0 = pos_window[v0, 0] - 0.5  # pixel centres at half-integers: shift so integer (x, y) is a centre
    y0 = pos_window[v0, 1] - 0.5
    dx1 = pos_window[v1, 0] - 0.5 - x0
    dy1 = pos_window[v1, 1] - 0.5 - y0
    dx2 = pos_window[v2, 0] - 0.5 - x0
    dy2 = pos_window[v2, 1] - 0.5 - y0
    fa = dx1 * dy2 - dx2 * dy1
    if not abs(fa) * 65536.0 * ia >= 0.5:  # the unsnapped area against the snapped one (ia = 1 / area)
        return a1 * ia, b1 * ia, c1 * ia, a2 * ia, b2 * ia, c2 * ia
    inv = 1.0 / fa
    la1 = dy2 * inv
    lb1 = -dx2 * inv
    la2 = -dy1 * inv
    lb2 = dx1 * inv
    return la1, lb1, -(la1 * x0 + lb1 * y0), la2, lb2, -(la2 * x0 + lb2 * y0)


@njit(forceinline=True, error_model="numpy")
def _pixel_offset(x, y):
    """Index inside a tile of pixel (x, y) relative to the tile's corner (kernels.layout)."""
    return ((y >> 3) * BLOCKS_PER_TILE + (x >> 3)) * BLOCK_PIXELS + (y & 7) * BLOCK + (x & 7)


@njit(cache=True, error_model="numpy")
def _small_triangle(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                    za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr, flat,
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
                v1 = np.float32(la1 * px + lb1 * py + lc1)
                v2 = np.float32(la2 * px + lb2 * py + lc2)
                if key & K.PERSPECTIVE:
                    v1, v2 = _perspective(v1, v2, q0, dq1, dq2, q1, q2)
            if key & K.PHONG:
                ctile[p] = _phong_at(key, attr, v1, v2, side, lights, material, model, cm, point, color, lit)
            else:
                ctile[p] = _color_at(key, attr, v1, v2, flat)


SMALL_TRIANGLE_PIXELS = 16  # boxes up to this many pixels take the pixel-by-pixel path


@njit(forceinline=True, error_model="numpy")
def _gather_attributes(attrs, v0, v1, v2, off, out):
    """One side's attributes of a triangle: the value at vertex 0 and the differences to 1 and 2."""
    for c in range(out.shape[1]):
        a = attrs[v0, off + c]
        out[0, c] = a
        out[1, c] = attrs[v1, off + c] - a
        out[2, c] = attrs[v2, off + c] - a


_texture_stage = _only_if(K.TEXTURE, _texture_block)
_phong_stage = _only_if(K.PHONG, _phong_block)

from .multisample import multisample_triangle  # noqa: E402  (multisample builds on the pieces above)

_multisample_stage = _only_if(K.SAMPLES_MASK, multisample_triangle)


@njit(cache=True, parallel=True, error_model="numpy")
def raster_tiles(key, tiles, tile_start, tile_tris, tiles_x, bbox, edge_ab, edge_c, zplane, inv_area, verts,
                 flat_color, front, pos_window, attrs, width, two_side, lights, material, model, cm,
                 tex_col, texels, levels, tparams, env_color, tex_alpha, color, depth):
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
        point = np.empty(7)
        vcolor = np.ones(4)
        lit = np.empty(7)
        pe = np.empty(PE_WIDTH)
        pf = np.empty(PF_WIDTH, dtype=np.float32)
        tex = np.zeros((3, 3), dtype=np.float32)
        frag = np.empty((BLOCK_PIXELS, 7), dtype=np.float32)
        ts = np.empty(BLOCK_PIXELS, dtype=np.float32)
        tt = np.empty(BLOCK_PIXELS, dtype=np.float32)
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
            if key & K.TEXTURE:
                _gather_attributes(attrs, v0, v1, v2, tex_col, tex)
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
            # (A textured triangle needs whole quads for its level of detail: it takes the block path.)
            la1 = 0.0
            lb1 = 0.0
            lc1 = 0.0
            la2 = 0.0
            lb2 = 0.0
            lc2 = 0.0
            if key & (K.INTERP_COLOR | K.PHONG | K.TEXTURE):
                la1, lb1, lc1, la2, lb2, lc2 = _bary_planes(pos_window, v0, v1, v2, a1, b1, c1, a2, b2, c2, ia)
            if key & K.SAMPLES_MASK:
                _multisample_stage(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                                   za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr_t, tex, flat,
                                   side, lights, material, model, cm, point, vcolor, lit, texels, levels, tparams,
                                   env_color, tex_alpha, w1, w2, pe, pf, frag, ts, tt)
                continue
            if not (key & K.TEXTURE) and (x1 - x0 + 1) * (y1 - y0 + 1) <= SMALL_TRIANGLE_PIXELS:
                _small_triangle(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                                za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr_t, flat,
                                side, lights, material, model, cm, point, vcolor, lit)
                continue
            # An edge's largest and smallest values over a block are at the corners its gradient
            # points to and away from.
            m0 = max(a0, 0) * (BLOCK - 1) + max(b0, 0) * (BLOCK - 1)
            m1 = max(a1, 0) * (BLOCK - 1) + max(b1, 0) * (BLOCK - 1)
            m2 = max(a2, 0) * (BLOCK - 1) + max(b2, 0) * (BLOCK - 1)
            n0 = min(a0, 0) * (BLOCK - 1) + min(b0, 0) * (BLOCK - 1)
            n1 = min(a1, 0) * (BLOCK - 1) + min(b1, 0) * (BLOCK - 1)
            n2 = min(a2, 0) * (BLOCK - 1) + min(b2, 0) * (BLOCK - 1)
            pe[PE_A] = a0
            pe[PE_A + 1] = a1
            pe[PE_A + 2] = a2
            pe[PE_B] = b0
            pe[PE_B + 1] = b1
            pe[PE_B + 2] = b2
            pf[PF_Z + 1] = za
            pf[PF_Z + 2] = zb
            pf[PF_L1 + 1] = la1
            pf[PF_L1 + 2] = lb1
            pf[PF_L2 + 1] = la2
            pf[PF_L2 + 2] = lb2
            pf[PF_Q] = q0
            pf[PF_Q + 1] = dq1
            pf[PF_Q + 2] = dq2
            pf[PF_Q + 3] = q1
            pf[PF_Q + 4] = q2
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
                    lo_x = x0 - bx * BLOCK
                    hi_x = x1 - bx * BLOCK
                    lo_y = y0 - by * BLOCK
                    hi_y = y1 - by * BLOCK
                    full = (e0 + n0 >= 0 and e1 + n1 >= 0 and e2 + n2 >= 0 and lo_x <= 0 and lo_y <= 0
                            and hi_x >= BLOCK - 1 and hi_y >= BLOCK - 1)
                    pe[PE_E] = e0
                    pe[PE_E + 1] = e1
                    pe[PE_E + 2] = e2
                    pe[PE_LO_X] = lo_x
                    pe[PE_HI_X] = hi_x
                    pe[PE_LO_Y] = lo_y
                    pe[PE_HI_Y] = hi_y
                    pf[PF_Z] = za * px + zb * py + zc
                    pf[PF_L1] = la1 * px + lb1 * py + lc1
                    pf[PF_L2] = la2 * px + lb2 * py + lc2
                    _cover_block(key, not full, dtile[base:base + BLOCK_PIXELS], pe, pf, mask, w1, w2)
                    if not _any(mask):
                        continue
                    if key & K.TEXTURE:
                        _texture_stage(key, ctile[base:base + BLOCK_PIXELS], mask, w1, w2, attr_t, tex, flat, side,
                                       lights, material, model, cm, point, vcolor, lit, texels, levels, tparams,
                                       env_color, tex_alpha, frag, ts, tt)
                    elif key & K.PHONG:
                        _phong_stage(key, ctile, base, mask, w1, w2, attr_t, side, lights, material,
                                     model, cm, point, vcolor, lit)
                    else:
                        _color_block(key, ctile[base:base + BLOCK_PIXELS], mask, w1, w2, attr_t, flat)


@njit(cache=True)
def _entry(key, tiles, tile_start, tile_tris, tiles_x, bbox, edge_ab, edge_c, zplane, inv_area, verts,
           flat_color, front, pos_window, attrs, width, two_side, lights, material, model, cm,
           tex_col, texels, levels, tparams, env_color, tex_alpha, color, depth):
    """Hands ``key`` on as a literal, so each key is its own variant, cached on disk."""
    raster_tiles(literally(key), tiles, tile_start, tile_tris, tiles_x, bbox, edge_ab, edge_c, zplane, inv_area,
                 verts, flat_color, front, pos_window, attrs, width, two_side, lights, material, model, cm,
                 tex_col, texels, levels, tparams, env_color, tex_alpha, color, depth)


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


def rasterize_generic(key, *args):
    """The same kernel with ``key`` an ordinary int64: every feature compiled in, chosen at run time.

    Only for measuring what specialisation buys (bench); results are identical.
    """
    raster_tiles(key, *args)
