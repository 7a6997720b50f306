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
from numba import get_num_threads, literally, njit, prange, types
from numba.extending import overload

from . import key as K
from .depth import depth_pass
from .layout import BLOCK, BLOCKS_PER_TILE, TILE, TILE_PIXELS
from . import texture as T
from .lighting import (COLOR_BUFFER, COLOR_PLANES, OUT_BUFFER, P_NX, P_NY, P_NZ, P_PX, P_PY, P_PZ, POINT_BUFFER,
                       POINTS, shade_points)
from .prefetch import prefetch
from .setup import BOX_CUT, FRONT_FACING
from .shade import pack
from .stack import borrowed, stack_empty, stack_empty_2d

BLOCK_PIXELS = BLOCK * BLOCK
ATTR_COLUMNS = 11  # the most attributes a vertex side has (raster.pipeline: Phong with colour material)


def _only_if(bit, fn, inline=False):
    """``fn`` called with the key when the literal key has ``bit``; otherwise nothing, not even typed.

    Numba types and compiles every branch of a function, also those a literal
    key makes dead, and compiles each callee once per key; a guard made by
    ``overload`` decides at typing time, so a variant without texturing never
    compiles the texture block (a third of a variant's compile time).
    ``inline`` inlines the guard in LLVM (``fn`` must be ``forceinline`` too):
    a jitted function increfs each array argument on entry and decrefs it on
    return, an atomic operation apiece, and the texture block, called for
    every 8x8 block, has thirteen.
    """
    def guard(key, *args):
        raise NotImplementedError("only callable from jitted code")

    @overload(guard, jit_options=dict(error_model="numpy", forceinline=inline), prefer_literal=True)
    def _guard(key, *args):
        if isinstance(key, types.Literal) and not (key.literal_value & bit):
            def skip(key, *args):
                return None
            return skip

        if isinstance(key, types.Literal):
            # A call through *args hands the callee the key's plain type (int64), and
            # ``fn`` would be compiled once for all keys with every branch kept:
            # unpack the arguments and pass the value on as a constant instead.
            names = ", ".join(f"a{i}" for i in range(len(args)))
            source = f"def run_literal(key, *args):\n    {names}, = args\n    fn(literal_key, {names})\n"
            scope = {"fn": fn, "literal_key": key.literal_value}
            exec(source, scope)
            return scope["run_literal"]

        def run(key, *args):
            fn(key, *args)
        return run

    return guard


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
    """Whether any pixel of the block passed (a separate loop: a count inside the block loop halved its speed).

    An OR of bytes, which LLVM reduces in vector lanes: an OR of booleans it
    unrolled into 64 scalar ORs, a sixth of the raster kernel's time in the
    fill scene.
    """
    r = np.uint8(0)
    for k in range(BLOCK_PIXELS):
        r |= np.uint8(mask[k])
    return r != 0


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
        a = attr[0, 3] if key & K.ONE_ALPHA else attr[0, 3] + v1 * attr[1, 3] + v2 * attr[2, 3]
        return pack(r, g, b, a)
    return flat


@njit(forceinline=True, error_model="numpy")
def _phong_point(key, attr, v1, v2, k, pts, col):
    """Point k of the plane buffers: the normal, position (and colour) interpolated at barycentrics (v1, v2).

    Phong shading renormalises the interpolated direction; its length is the
    vertex normals' interpolated length, which is 1 under GL_NORMALIZE and
    what GL would light with otherwise, so per-pixel and per-vertex lighting
    agree on scaled normals.
    """
    # Interpolated in float32 (the attributes' type), lit in float64.
    nx = np.float64(attr[0, 0] + v1 * attr[1, 0] + v2 * attr[2, 0])
    ny = np.float64(attr[0, 1] + v1 * attr[1, 1] + v2 * attr[2, 1])
    nz = np.float64(attr[0, 2] + v1 * attr[1, 2] + v2 * attr[2, 2])
    target = np.float64(attr[0, 6] + v1 * attr[1, 6] + v2 * attr[2, 6])
    length = np.sqrt(nx * nx + ny * ny + nz * nz)
    scale = target / length if length > 0.0 else 1.0
    pts[P_NX * POINTS + k] = nx * scale
    pts[P_NY * POINTS + k] = ny * scale
    pts[P_NZ * POINTS + k] = nz * scale
    pts[P_PX * POINTS + k] = attr[0, 3] + v1 * attr[1, 3] + v2 * attr[2, 3]
    pts[P_PY * POINTS + k] = attr[0, 4] + v1 * attr[1, 4] + v2 * attr[2, 4]
    pts[P_PZ * POINTS + k] = attr[0, 5] + v1 * attr[1, 5] + v2 * attr[2, 5]
    for c in range(COLOR_PLANES):
        if key & K.PHONG_COLOR:
            col[c * POINTS + k] = attr[0, 7 + c] + v1 * attr[1, 7 + c] + v2 * attr[2, 7 + c]
        else:
            col[c * POINTS + k] = 1.0


@njit(forceinline=True, error_model="numpy")
def _phong_points(key, attr, w1, w2, side, lights, material, model, cm, pts, col, lit):
    """Per-pixel lighting of a whole block at barycentrics (w1, w2) into the planes of ``lit``."""
    for k in range(BLOCK_PIXELS):
        _phong_point(key, attr, w1[k], w2[k], k, pts, col)
    shade_points(BLOCK_PIXELS, pts, col, side, lights, material, model, cm[side], lit)


@njit(forceinline=True, error_model="numpy")
def _phong_color(key, lit, k):
    """Point k of the lit planes, packed: primary plus secondary, each clamped first under separate specular."""
    r = lit[k]
    g = lit[POINTS + k]
    b = lit[2 * POINTS + k]
    sr = lit[4 * POINTS + k]
    sg = lit[5 * POINTS + k]
    sb = lit[6 * POINTS + k]
    if key & K.PHONG_SEPARATE:
        r = min(max(r, 0.0), 1.0) + min(max(sr, 0.0), 1.0)
        g = min(max(g, 0.0), 1.0) + min(max(sg, 0.0), 1.0)
        b = min(max(b, 0.0), 1.0) + min(max(sb, 0.0), 1.0)
    else:
        r += sr
        g += sg
        b += sb
    return pack(np.float32(r), np.float32(g), np.float32(b), np.float32(lit[3 * POINTS + k]))


@njit(forceinline=True, error_model="numpy")
def _color_block(key, cblock, mask, w1, w2, attr, flat):
    """Gouraud or flat colour of the pixels that passed (a second, vectorisable loop)."""
    for k in range(BLOCK_PIXELS):
        col = _color_at(key, attr, w1[k], w2[k], flat)
        cblock[k] = col if mask[k] else cblock[k]


@njit(cache=True, error_model="numpy")
def _phong_block(key, cblock, mask, w1, w2, attr, side, lights, material, model, cm):
    """Per-pixel lighting of a whole block into stack buffers, then the pixels that passed (multisampling)."""
    pts = stack_empty(POINT_BUFFER, np.float64)
    col = stack_empty(COLOR_BUFFER, np.float64)
    lit = stack_empty(OUT_BUFFER, np.float64)
    _phong_points(key, attr, w1, w2, side, lights, material, model, cm, pts, col, lit)
    for k in range(BLOCK_PIXELS):
        c = _phong_color(key, lit, k)
        cblock[k] = c if mask[k] else cblock[k]


@njit(forceinline=True, error_model="numpy")
def _phong_pixel(key, attr, v1, v2, side, lights, material, model, cm, pts, col, lit):
    """Per-pixel lighting of one fragment at barycentrics (v1, v2), packed (multisampling's small triangles)."""
    _phong_point(key, attr, v1, v2, 0, pts, col)
    shade_points(1, pts, col, side, lights, material, model, cm[side], lit)
    return _phong_color(key, lit, 0)


_phong_stage = _only_if(K.PHONG, _phong_block)


# Phong fragments wait in a per-tile queue of POINTS (``queue`` holds their count and
# side, ``qpix`` their pixels, ``pts``/``col`` their planes) and are lit together when it
# is full, when the side changes and at the end of the tile: most triangles of a dense
# mesh cover a pixel or two, and lit one at a time they ran scalar.  The depth test is
# done before a fragment is queued and colours are written in queue order, so the
# picture is the one immediate shading gives.


@njit(cache=True, error_model="numpy")
def _flush_phong(key, ctile, queue, qpix, pts, col, lights, material, model, cm):
    """Light the queued fragments together and write their colours."""
    n = queue[0]
    side = queue[1]
    lit = stack_empty(OUT_BUFFER, np.float64)
    shade_points(n, pts, col, side, lights, material, model, cm[side], lit)
    for k in range(n):
        ctile[qpix[k]] = _phong_color(key, lit, k)
    queue[0] = 0


_flush_stage = _only_if(K.PHONG, _flush_phong)


@njit(forceinline=True, error_model="numpy")
def _enqueue_phong(key, attr, v1, v2, p, side, queue, qpix, pts, col, ctile, lights, material, model, cm):
    """Queue the Phong fragment of tile pixel ``p`` at barycentrics (v1, v2)."""
    if queue[0] == POINTS or (queue[0] > 0 and queue[1] != side):
        _flush_stage(key, ctile, queue, qpix, pts, col, lights, material, model, cm)
    n = queue[0]
    queue[1] = side
    qpix[n] = p
    _phong_point(key, attr, v1, v2, n, pts, col)
    queue[0] = n + 1


# Phong fragments are lit once per pixel, the visible one: a fragment that passes the depth test
# records its triangle's row in the tile's ``vis_tri`` and its barycentrics in ``vis_bary``, over
# whatever an earlier one recorded there, and at the end of the tile each recorded pixel is
# queued and lit.  There is no blending, so the last fragment to pass is the pixel's colour, as
# when each was lit at once, and each is lit by the same arithmetic from the same inputs: the
# bits are the same.  A fragment hidden by a later one is no longer lit.
NO_TRIANGLE = -1


@njit(forceinline=True, error_model="numpy")
def _keep_visible(vis_tri, vis_bary, p, t, v1, v2):
    """Record tile pixel ``p``'s fragment of setup row ``t`` at barycentrics (v1, v2)."""
    vis_tri[p] = t
    vis_bary[0, p] = v1
    vis_bary[1, p] = v2


@njit(forceinline=True, error_model="numpy")
def _shade_visible(key, ctile, vis_tri, vis_bary, verts, front, two_side, attrs, width, attr, queue, qpix, pts,
                   col, lights, material, model, cm):
    """Light the tile's recorded fragments, one per pixel, a side at a time (a change of side flushes)."""
    for s in range(2 if two_side else 1):
        last = NO_TRIANGLE
        for p in range(TILE_PIXELS):
            t = vis_tri[p]
            if t == NO_TRIANGLE:
                continue
            side = 1 if (two_side and not (front[t] & FRONT_FACING)) else 0
            if side != s:
                continue
            if t != last:
                _gather_attributes(attrs, verts[t, 0], verts[t, 1], verts[t, 2], 0, width, attr)
                last = t
            _enqueue_phong(key, attr, vis_bary[0, p], vis_bary[1, p], p, side, queue, qpix, pts, col, ctile,
                           lights, material, model, cm)
    if queue[0] > 0:
        _flush_stage(key, ctile, queue, qpix, pts, col, lights, material, model, cm)


@njit(forceinline=True, error_model="numpy")
def _clamp01(v):
    return min(max(v, np.float32(0.0)), np.float32(1.0))


@njit(forceinline=True, error_model="numpy")
def _environment(env, tex_alpha, tr, tg, tb, ta, fr, fg, fb, fa, env_color):
    """GL's texture environment (GL 2.1 table 3.22) on a fragment colour and a texel: rgba."""
    if not tex_alpha:
        ta = np.float32(1.0)
    if env == K.REPLACE:
        return tr, tg, tb, (ta if tex_alpha else fa)
    if env == K.DECAL:
        return (fr * (np.float32(1.0) - ta) + tr * ta, fg * (np.float32(1.0) - ta) + tg * ta,
                fb * (np.float32(1.0) - ta) + tb * ta, fa)
    if env == K.BLEND:
        return (fr * (np.float32(1.0) - tr) + env_color[0] * tr, fg * (np.float32(1.0) - tg) + env_color[1] * tg,
                fb * (np.float32(1.0) - tb) + env_color[2] * tb, fa * ta)
    return fr * tr, fg * tg, fb * tb, fa * ta  # MODULATE


@njit(cache=True, error_model="numpy", forceinline=True)
def _texture_block(key, cblock, mask, w1, w2, attr, tex, flat, side, lights, material, model, cm,
                   texels, levels, tparams, env_color, tex_alpha):
    """Textured colour of the pixels that passed: texture coordinates, one level of detail per
    2x2 quad (llvmpipe's rule), the sample, the fragment colour, the texture environment.

    ``tex`` (3, 3) holds s, t, q at vertex 0 and the differences to vertices 1 and 2.  Each
    step is its own 64-pixel loop over stack buffers (``kernels.stack``): the sampling loop
    gathers from the texels, and only stores that LLVM can prove private let it vectorise.
    Coordinates and samples are computed for every pixel, covered or not (a quad's
    derivatives need all four, and a loop without a branch vectorises); the samplers take
    any coordinate, NaN and infinities included, to a texel inside the texture.
    """
    # Views without a reference count: each call of a piece with an array would incref and decref it.
    texels = borrowed(texels)
    levels = borrowed(levels)
    tparams = borrowed(tparams)
    env_color = borrowed(env_color)
    min_filter = (key >> K.TEX_MIN_SHIFT) & 7
    mag_filter = 1 if key & K.TEX_MAG_LINEAR else 0
    wrap_s = (key >> K.TEX_WRAP_S_SHIFT) & 3
    wrap_t = (key >> K.TEX_WRAP_T_SHIFT) & 3
    env = (key >> K.TEX_ENV_SHIFT) & 3
    # Lambda only chooses between filters that differ.
    needs_lod = min_filter >= T.NEAREST_MIPMAP_NEAREST or min_filter != mag_filter
    ts = stack_empty(64, np.float32)
    tt = stack_empty(64, np.float32)
    for k in range(BLOCK_PIXELS):
        v1 = w1[k]
        v2 = w2[k]
        inv_q = np.float32(1.0) / (tex[0, 2] + v1 * tex[1, 2] + v2 * tex[2, 2])
        ts[k] = (tex[0, 0] + v1 * tex[1, 0] + v2 * tex[2, 0]) * inv_q
        tt[k] = (tex[0, 1] + v1 * tex[1, 1] + v2 * tex[2, 1]) * inv_q
    # One lambda per 2x2 quad, llvmpipe's: from the quad's first pixel, the top-left one
    # (GL rows run upward), to its right and lower neighbours.
    lam = stack_empty(16, np.float32)
    for q in range(16):
        k01 = (q >> 2) * 2 * BLOCK + (q & 3) * 2
        k00 = k01 + BLOCK
        lam[q] = (T.quad_lod(ts[k00], tt[k00], ts[k00 + 1], tt[k00 + 1], ts[k01], tt[k01], tparams, True)
                  if needs_lod else np.float32(0.0))
    tr = stack_empty(64, np.float32)
    tg = stack_empty(64, np.float32)
    tb = stack_empty(64, np.float32)
    ta = stack_empty(64, np.float32)
    T.sample_block_split(texels, levels, tparams, ts, tt, lam, tr, tg, tb, ta, min_filter, mag_filter, wrap_s,
                         wrap_t)
    # The fragment's own colour: per-pixel lighting, interpolated, or the flat colour.
    fr = stack_empty(64, np.float32)
    fg = stack_empty(64, np.float32)
    fb = stack_empty(64, np.float32)
    fa = stack_empty(64, np.float32)
    sr = stack_empty(64, np.float32)
    sg = stack_empty(64, np.float32)
    sb = stack_empty(64, np.float32)
    if key & K.PHONG:
        pts = stack_empty(POINT_BUFFER, np.float64)
        col = stack_empty(COLOR_BUFFER, np.float64)
        lit = stack_empty(OUT_BUFFER, np.float64)
        _phong_points(key, attr, w1, w2, side, lights, material, model, cm, pts, col, lit)
        for k in range(BLOCK_PIXELS):
            if key & K.PHONG_SEPARATE:
                fr[k] = _clamp01(np.float32(lit[k]))
                fg[k] = _clamp01(np.float32(lit[POINTS + k]))
                fb[k] = _clamp01(np.float32(lit[2 * POINTS + k]))
                sr[k] = _clamp01(np.float32(lit[4 * POINTS + k]))
                sg[k] = _clamp01(np.float32(lit[5 * POINTS + k]))
                sb[k] = _clamp01(np.float32(lit[6 * POINTS + k]))
            else:
                fr[k] = _clamp01(np.float32(lit[k] + lit[4 * POINTS + k]))
                fg[k] = _clamp01(np.float32(lit[POINTS + k] + lit[5 * POINTS + k]))
                fb[k] = _clamp01(np.float32(lit[2 * POINTS + k] + lit[6 * POINTS + k]))
            fa[k] = _clamp01(np.float32(lit[3 * POINTS + k]))
    flat_r = np.float32(flat & np.uint32(255)) / np.float32(255.0)
    flat_g = np.float32((flat >> np.uint32(8)) & np.uint32(255)) / np.float32(255.0)
    flat_b = np.float32((flat >> np.uint32(16)) & np.uint32(255)) / np.float32(255.0)
    flat_a = np.float32(flat >> np.uint32(24)) / np.float32(255.0)
    # The secondary (specular) colour is added after texturing (GL_SEPARATE_SPECULAR_COLOR).
    separate = (key & K.PHONG_SEPARATE) if key & K.PHONG else (key & K.TEX_SEPARATE)
    for k in range(BLOCK_PIXELS):
        v1 = w1[k]
        v2 = w2[k]
        s_r = np.float32(0.0)
        s_g = np.float32(0.0)
        s_b = np.float32(0.0)
        if key & K.PHONG:
            c_r, c_g, c_b, c_a = fr[k], fg[k], fb[k], fa[k]
            if separate:
                s_r, s_g, s_b = sr[k], sg[k], sb[k]
        elif key & K.INTERP_COLOR:
            c_r = attr[0, 0] + v1 * attr[1, 0] + v2 * attr[2, 0]
            c_g = attr[0, 1] + v1 * attr[1, 1] + v2 * attr[2, 1]
            c_b = attr[0, 2] + v1 * attr[1, 2] + v2 * attr[2, 2]
            c_a = attr[0, 3] if key & K.ONE_ALPHA else attr[0, 3] + v1 * attr[1, 3] + v2 * attr[2, 3]
            if separate:
                s_r = attr[0, 4] + v1 * attr[1, 4] + v2 * attr[2, 4]
                s_g = attr[0, 5] + v1 * attr[1, 5] + v2 * attr[2, 5]
                s_b = attr[0, 6] + v1 * attr[1, 6] + v2 * attr[2, 6]
        else:
            c_r, c_g, c_b, c_a = flat_r, flat_g, flat_b, flat_a
        r, g, b, a = _environment(env, tex_alpha, tr[k], tg[k], tb[k], ta[k], c_r, c_g, c_b, c_a, env_color)
        col = pack(r + s_r, g + s_g, b + s_b, a)
        cblock[k] = col if mask[k] else cblock[k]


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


# Inlined: left to LLVM, the walk stopped being inlined into the Gouraud kernels when its arguments
# changed (session 8: the 100k torus at 512x512 took 1.12 times as long).
@njit(cache=True, error_model="numpy", forceinline=True)
def _small_triangle(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                    za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr, flat,
                    t, vis_tri, vis_bary):
    """A triangle whose box is a few pixels (or a small Phong one): visit just those pixels, one by one.

    Most triangles of a dense mesh cover a pixel or none; a whole 8x8 block,
    or even a stamp, per triangle would cost more than the triangle does.  A row ends
    where the triangle's span on it ends: a triangle is convex.
    """
    func = (key >> K.DEPTH_FUNC_SHIFT) & 7
    for y in range(y0, y1 + 1):
        py = oy + y
        entered = False
        for x in range(x0, x1 + 1):
            px = ox + x
            e0 = a0 * px + b0 * py + c0
            e1 = a1 * px + b1 * py + c1
            e2 = a2 * px + b2 * py + c2
            if (e0 | e1 | e2) < 0:
                if entered:
                    break  # a triangle is convex: past its span, the row has no more of it
                continue
            entered = True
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
                _keep_visible(vis_tri, vis_bary, p, t, v1, v2)
            else:
                ctile[p] = _color_at(key, attr, v1, v2, flat)


# A stamp is two rows of a block: 16 pixels, contiguous in the tile (kernels.layout), one
# 512-bit vector of colours or depths.
STAMP_ROWS = 2
STAMP = STAMP_ROWS * BLOCK


@njit(forceinline=True, error_model="numpy")
def _stamp_steps(a0, a1, a2, b0, b1, b2, za, zb, la1, lb1, la2, lb2):
    """A stamp's per-pixel steps: the edges' in float64 (exact), depth's and the barycentrics' in float32.

    The blocks' types (``_cover_block``), shared by the stamps here and in
    kernels.multisample so that every path steps a plane the same way.
    """
    return (np.float64(a0), np.float64(a1), np.float64(a2), np.float64(b0), np.float64(b1), np.float64(b2),
            np.float32(za), np.float32(zb), np.float32(la1), np.float32(lb1), np.float32(la2), np.float32(lb2))


@njit(forceinline=True, error_model="numpy")
def _small_stamps(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                  za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr, flat):
    """A small triangle drawn in 2x8 stamps: each pixel of its box in vector lanes, without a branch.

    The arithmetic of a pixel is the block path's (``_cover_block``,
    ``_color_block``), operation for operation: edges exact in float64 from
    the block's corner, depth and barycentrics as float32 planes from it,
    so a triangle gives the same bits whichever path draws it.  A stamp's 16
    lanes are tested, depth-tested, coloured and written back with selects.
    Its lanes outside the box are not tested against the box: the stamps take
    only triangles whose box is whole (not cut by the draw rect, ``BOX_CUT``),
    and no pixel centre outside that box is inside the triangle (without the
    test the raster kernel alone took 0.95-0.96 of its time: 100k torus at
    1920x1080, one thread).
    """
    func = (key >> K.DEPTH_FUNC_SHIFT) & 7
    fa0, fa1, fa2, fb0, fb1, fb2, zx, zy, l1x, l1y, l2x, l2y = _stamp_steps(a0, a1, a2, b0, b1, b2, za, zb, la1, lb1,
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
            fe0 = np.float64(e0)
            fe1 = np.float64(e1)
            fe2 = np.float64(e2)
            # Each edge's largest value over the box's columns of a stamp, from its value at
            # the stamp's corner pixel.
            cx0 = max(lo_x, 0)
            cx1 = min(hi_x, BLOCK - 1)
            m0 = max(a0 * cx0, a0 * cx1) + max(b0, 0) * (STAMP_ROWS - 1)
            m1 = max(a1 * cx0, a1 * cx1) + max(b1, 0) * (STAMP_ROWS - 1)
            m2 = max(a2 * cx0, a2 * cx1) + max(b2, 0) * (STAMP_ROWS - 1)
            z0 = np.float32(za * px + zb * py + zc)
            l10 = np.float32(la1 * px + lb1 * py + lc1)
            l20 = np.float32(la2 * px + lb2 * py + lc2)
            base = (by * BLOCKS_PER_TILE + bx) * BLOCK_PIXELS
            for sy in range(max(lo_y, 0) // STAMP_ROWS, min(hi_y, BLOCK - 1) // STAMP_ROWS + 1):
                # A stamp that one edge keeps wholly out holds no pixel of the triangle: 30 % of
                # the stamps of the 100k torus at 1920x1080 (36 % hold none).
                dy = sy * STAMP_ROWS
                if e0 + b0 * dy + m0 < 0 or e1 + b1 * dy + m1 < 0 or e2 + b2 * dy + m2 < 0:
                    continue
                off = base + sy * STAMP
                cst = ctile[off:off + STAMP]
                dst = dtile[off:off + STAMP]
                for k in range(STAMP):
                    i = k & (BLOCK - 1)
                    j = sy * STAMP_ROWS + (k >> 3)
                    fi = np.float32(i)
                    fj = np.float32(j)
                    di = np.float64(i)
                    dj = np.float64(j)
                    inside = ((fe0 + fa0 * di + fb0 * dj >= 0.0) & (fe1 + fa1 * di + fb1 * dj >= 0.0)
                              & (fe2 + fa2 * di + fb2 * dj >= 0.0))
                    z = min(max(z0 + zx * fi + zy * fj, np.float32(0.0)), np.float32(1.0))
                    stored = dst[k]
                    ok = inside & depth_pass(func, z, stored) if key & K.DEPTH_TEST else inside
                    if key & K.DEPTH_WRITE:
                        dst[k] = z if ok else stored
                    v1 = np.float32(0.0)
                    v2 = np.float32(0.0)
                    if key & K.INTERP_COLOR:
                        v1 = l10 + l1x * fi + l1y * fj
                        v2 = l20 + l2x * fi + l2y * fj
                        if key & K.PERSPECTIVE:
                            v1, v2 = _perspective(v1, v2, q0, dq1, dq2, q1, q2)
                    c = _color_at(key, attr, v1, v2, flat)
                    cst[k] = c if ok else cst[k]


# Untextured boxes up to this many pixels take a small-triangle path (stamps or the pixel walk),
# larger ones the 8x8 blocks.  A dense mesh's triangles cover a few pixels each: the blocks around
# one of a 30-pixel box evaluate about 140 (chosen with the pixel walk alone, 100k torus at
# 1920x1080, one thread: 31.3 ms of raster at 16 pixels, 23.8 ms at 128, 23.6 at 256; the 1k
# torus, whose boxes are larger, 1.47 ms at 16, 1.48 at 128, 1.65 at 256; with the stamps, 256
# was no better than 128).
SMALL_TRIANGLE_PIXELS = 128
# Boxes of more pixels than this (and up to SMALL_TRIANGLE_PIXELS) take the stamps unless lit per pixel:
# raster kernel alone, one thread, least of 30-40, alternated with the pixel-by-pixel path in one process:
# 100k torus at 1920x1080 0.80-0.83 of its time with 8, 0.83-0.84 with 4, 0.82-0.84 with 16; the 1M
# torus (boxes of 4 pixels) 0.97 with 8, 1.02-1.04 with 4.
STAMP_PIXELS = 8


@njit(forceinline=True, error_model="numpy")
def _gather_attributes(attrs, v0, v1, v2, off, count, out):
    """One side's ``count`` attributes of a triangle: the value at vertex 0 and the differences to 1 and 2."""
    for c in range(count):
        a = attrs[v0, off + c]
        out[0, c] = a
        out[1, c] = attrs[v1, off + c] - a
        out[2, c] = attrs[v2, off + c] - a


# How many entries of a tile's list ahead the raster loop asks for a triangle's row, and (half as
# far) for its vertices' attributes, whose numbers are in the row (kernels.prefetch).
PREFETCH_ROWS = 16
PREFETCH_VERTICES = PREFETCH_ROWS // 2


@njit(forceinline=True, error_model="numpy")
def _prefetch_row(tile_tris, n, end, bbox, edge_ab, edge_c, zplane, inv_area, verts, flat_color, front):
    """Ask for the row of entry n of the tile's list (entries up to ``end``) before it is drawn."""
    if n < end:
        t = tile_tris[n]
        prefetch(bbox, t)
        prefetch(edge_ab, t)
        prefetch(edge_c, t)
        prefetch(zplane, t)
        prefetch(inv_area, t)
        prefetch(verts, t)
        prefetch(flat_color, t)
        prefetch(front, t)


@njit(forceinline=True, error_model="numpy")
def _prefetch_vertices(key, tile_tris, n, end, verts, pos_window, attrs):
    """Ask for what entry n's triangle reads of its vertices (its row was asked for earlier)."""
    if n < end and key & (K.INTERP_COLOR | K.PHONG | K.TEXTURE | K.PERSPECTIVE):
        t = tile_tris[n]
        for k in range(3):
            v = verts[t, k]
            prefetch(pos_window, v)
            if key & (K.INTERP_COLOR | K.PHONG | K.TEXTURE):
                prefetch(attrs, v)


_texture_stage = _only_if(K.TEXTURE, _texture_block, inline=True)

from .multisample import multisample_triangle  # noqa: E402  (multisample builds on the pieces above)

_multisample_stage = _only_if(K.SAMPLES_MASK, multisample_triangle, inline=True)


@njit(cache=True, parallel=True, error_model="numpy")
def raster_tiles(key, tiles, tile_start, tile_tris, tiles_x, bbox, edge_ab, edge_c, zplane, inv_area, verts,
                 flat_color, front, pos_window, attrs, width, two_side, lights, material, model, cm,
                 tex_col, texels, levels, tparams, env_color, tex_alpha, clear_bits, clear_color, clear_depth,
                 color, depth):
    width = min(width, ATTR_COLUMNS)  # the stack's attribute rows (rasterize refuses more)
    for n_tile in prange(tiles.shape[0]):
        tile = tiles[n_tile]
        ty = tile // tiles_x
        tx = tile - ty * tiles_x
        ctile = borrowed(color[ty, tx])
        dtile = borrowed(depth[ty, tx])
        # The lighting arrays without a reference count, once a tile: a piece not inlined (the Phong
        # flush) would incref and decref each at every call.
        lights_t, material_t, model_t, cm_t = borrowed(lights), borrowed(material), borrowed(model), borrowed(cm)
        # A pending clear (raster.framebuffer.take_clear), applied while the tile is in cache.
        if clear_bits & 1:
            ctile[:] = clear_color
        if clear_bits & 2:
            dtile[:] = clear_depth
        if tile_start[tile] == tile_start[tile + 1]:
            continue
        ox = tx * TILE
        oy = ty * TILE
        # Per-thread scratch on the stack (kernels.stack: allocated once per thread, in the
        # entry block, with no reference count to pass to the pieces).
        mask = stack_empty(BLOCK_PIXELS, np.bool_)
        w1 = stack_empty(BLOCK_PIXELS, np.float32)
        w2 = stack_empty(BLOCK_PIXELS, np.float32)
        attr_t = stack_empty_2d(3, ATTR_COLUMNS, np.float32)
        attr_t[:] = 0.0
        queue = stack_empty(2, np.int64)
        queue[:] = 0
        vis_tri = stack_empty(TILE_PIXELS, np.int32)
        vis_bary = stack_empty_2d(2, TILE_PIXELS, np.float32)
        # Phong fragments lit once per pixel, at the end of the tile (_shade_visible); the textured
        # and multisampled ones are lit where they are drawn.
        deferred = key & K.PHONG and not (key & (K.TEXTURE | K.SAMPLES_MASK))
        if deferred:
            vis_tri[:] = NO_TRIANGLE
        qpix = stack_empty(POINTS, np.int64)
        pts = stack_empty(POINT_BUFFER, np.float64)
        col = stack_empty(COLOR_BUFFER, np.float64)
        lit = stack_empty(OUT_BUFFER, np.float64)
        pe = stack_empty(PE_WIDTH, np.float64)
        pf = stack_empty(PF_WIDTH, np.float32)
        tex = stack_empty_2d(3, 3, np.float32)
        tex[:] = 0.0
        end = tile_start[tile + 1]
        for n in range(tile_start[tile], end):
            _prefetch_row(tile_tris, n + PREFETCH_ROWS, end, bbox, edge_ab, edge_c, zplane, inv_area, verts, flat_color,
                          front)
            _prefetch_vertices(key, tile_tris, n + PREFETCH_VERTICES, end, verts, pos_window, attrs)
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
            side = 1 if (two_side and not (front[t] & FRONT_FACING)) else 0
            if key & (K.INTERP_COLOR | K.PHONG) and not deferred:
                # Gouraud attributes are per side in attrs; Phong's are shared and the side is per pixel.
                _gather_attributes(attrs, v0, v1, v2, side * width if not (key & K.PHONG) else 0, width, attr_t)
            if key & K.TEXTURE:
                _gather_attributes(attrs, v0, v1, v2, tex_col, 3, tex)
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
                # The arguments' arrays borrowed: this call is not inlined, and each array with a
                # reference count cost an atomic incref and decref per triangle (a third of the
                # 4-sample kernel's time on the 100k torus).
                _multisample_stage(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                                   za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr_t, tex, flat,
                                   side, borrowed(lights), borrowed(material), borrowed(model), borrowed(cm), pts,
                                   col, lit, borrowed(texels), borrowed(levels), borrowed(tparams),
                                   borrowed(env_color), tex_alpha, w1, w2, pe, pf)
                continue
            # The paths: pixel by pixel for a triangle of a few pixels (its whole box, so that the
            # choice does not depend on where the tiles cut it: this path rounds depth otherwise), and
            # for every small Phong triangle; 2x8 stamps for the other small ones; 8x8 blocks for the
            # rest, and for every textured triangle.  Stamps and blocks give the same bits.
            box = (x1 - x0 + 1) * (y1 - y0 + 1)
            if not (key & K.TEXTURE) and box <= SMALL_TRIANGLE_PIXELS:
                whole = (bbox[t, 2] - bbox[t, 0] + 1) * (bbox[t, 3] - bbox[t, 1] + 1)
                if key & K.PHONG or whole <= STAMP_PIXELS:
                    _small_triangle(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                                    za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr_t, flat,
                                    t, vis_tri, vis_bary)
                    continue
                if not (front[t] & BOX_CUT):  # the stamps test no box: one the draw rect cut takes the blocks
                    _small_stamps(key, ctile, dtile, ox, oy, x0, y0, x1, y1, a0, b0, c0, a1, b1, c1, a2, b2, c2,
                                  za, zb, zc, la1, lb1, lc1, la2, lb2, lc2, q0, dq1, dq2, q1, q2, attr_t, flat)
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
                                       lights_t, material_t, model_t, cm_t, texels, levels, tparams, env_color,
                                       tex_alpha)
                    elif key & K.PHONG:
                        for k in range(BLOCK_PIXELS):
                            if mask[k]:
                                _keep_visible(vis_tri, vis_bary, base + k, t, w1[k], w2[k])
                    else:
                        _color_block(key, ctile[base:base + BLOCK_PIXELS], mask, w1, w2, attr_t, flat)
        if deferred:
            _shade_visible(key, ctile, vis_tri, vis_bary, verts, front, two_side, attrs, width, attr_t, queue, qpix,
                           pts, col, lights_t, material_t, model_t, cm_t)


@njit(cache=True)
def _entry(key, tiles, tile_start, tile_tris, tiles_x, bbox, edge_ab, edge_c, zplane, inv_area, verts,
           flat_color, front, pos_window, attrs, width, two_side, lights, material, model, cm,
           tex_col, texels, levels, tparams, env_color, tex_alpha, clear_bits, clear_color, clear_depth, color, depth):
    """Hands ``key`` on as a literal, so each key is its own variant, cached on disk."""
    raster_tiles(literally(key), tiles, tile_start, tile_tris, tiles_x, bbox, edge_ab, edge_c, zplane, inv_area,
                 verts, flat_color, front, pos_window, attrs, width, two_side, lights, material, model, cm,
                 tex_col, texels, levels, tparams, env_color, tex_alpha, clear_bits, clear_color, clear_depth,
                 color, depth)


_variants = {}
ARG_WIDTH = 13  # where ``width`` is among rasterize's arguments after ``tiles``


def _balanced(tiles):
    """The tiles dealt out in turn to the threads: each gets a thread's share of every region.

    ``prange`` gives each thread one contiguous run of the list, and the
    tiles of a run are one band of the screen; a mesh is seldom spread
    evenly over the bands (the 100k torus at 512x512: 41 % and 59 % of its
    covered pixels in the two halves).  Neighbouring tiles cost about the
    same, so every k-th tile to a thread evens the runs (50 / 50 there).
    """
    n = get_num_threads()
    if n == 1 or len(tiles) <= n:
        return tiles
    return np.concatenate([tiles[k::n] for k in range(n)])


def rasterize(key, tiles, *args):
    """Run the variant for ``key`` (``tiles`` in any order: each is drawn by one thread).

    Calling ``_entry`` from Python makes Numba retry the call with the key as
    a literal every time (about 10 ms); so the first call per key goes through
    it, and later calls go straight to that variant's compiled entry point.
    The arguments' types never change (``raster.pipeline`` fixes them).
    """
    width = args[ARG_WIDTH]
    if not 0 <= width <= ATTR_COLUMNS:
        raise ValueError(f"width must be 0..{ATTR_COLUMNS} attributes per vertex side, got {width}")
    tiles = _balanced(tiles)
    fn = _variants.get(key)
    if fn is not None:
        return fn(key, tiles, *args)
    _entry(key, tiles, *args)
    for sig, cres in _entry.overloads.items():
        if getattr(sig[0], "literal_value", None) == key:
            _variants[key] = cres.entry_point
    return None


def rasterize_generic(key, tiles, *args):
    """The same kernel with ``key`` an ordinary int64: every feature compiled in, chosen at run time.

    Only for measuring what specialisation buys (bench); results are identical.
    """
    raster_tiles(key, _balanced(tiles), *args)
