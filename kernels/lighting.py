"""The lighting model of GL 1.x (section 2.14.1): one function for vertices and pixels.

``shade_points`` evaluates the colour of up to 64 points from their eye-space
positions and normals, the enabled lights and one side's material; the vertex
stage calls it on 64 vertices at a time (Gouraud, flat) and the raster kernel
on the 64 pixels of a block (Phong), so the two cannot drift apart.

Packed arrays (float64):

- ``lights`` (L, LIGHT_WIDTH): one row per enabled light, in eye space:
  position xyzw, ambient, diffuse, specular rgb, spot direction xyz (unit),
  spot exponent, cosine of the spot cutoff (``NO_SPOT`` for 180 degrees),
  constant, linear and quadratic attenuation.
- ``material`` (2, MATERIAL_WIDTH): front and back rows of emission, ambient,
  diffuse, specular rgba and shininess.
- ``model`` (MODEL_WIDTH,): the scene ambient rgba, then 1.0 for a local
  viewer (else 0.0).
"""

import numpy as np
from numba import njit

from .mathfn import WHOLE_POWER_MAX, pow_nonneg, pow_whole

L_POS, L_AMB, L_DIF, L_SPE, L_SDIR, L_SEXP, L_SCOS, L_ATT = 0, 4, 7, 10, 13, 16, 17, 18
LIGHT_WIDTH = 21
NO_SPOT = -2.0  # below any cosine: the cutoff of 180 degrees, no spot factor at all

M_EMI, M_AMB, M_DIF, M_SPE, M_SHI = 0, 4, 8, 12, 16
MATERIAL_WIDTH = 17
MODEL_AMBIENT, MODEL_LOCAL_VIEWER = 0, 4
MODEL_WIDTH = 5

# Which material colours the current colour replaces (glColorMaterial).
CM_EMISSION, CM_AMBIENT, CM_DIFFUSE, CM_SPECULAR = 1, 2, 4, 8


POINTS = 64  # points lit together: one 8x8 block of pixels, or 64 vertices
# Planes of the point buffers, each POINTS long: pts holds the eye normal and position,
# col the current colour (for colour material), out the primary rgba and secondary rgb.
P_NX, P_NY, P_NZ, P_PX, P_PY, P_PZ = 0, 1, 2, 3, 4, 5
POINT_PLANES = 6
COLOR_PLANES = 4
OUT_PLANES = 7
# Their sizes, as literals (stack buffers need them).
POINT_BUFFER = POINTS * POINT_PLANES
COLOR_BUFFER = POINTS * COLOR_PLANES
OUT_BUFFER = POINTS * OUT_PLANES


@njit(forceinline=True, error_model="numpy")
def _mat(material, side, base, c, cm, bit, col, k):
    """Material colour ``c`` of one point: the current colour where colour material takes it.

    Both are loaded and one is selected: a load under a branch keeps the
    point loop from vectorising.
    """
    current = col[c * POINTS + k]
    fixed = material[side, base + c]
    return current if cm & bit else fixed


@njit(forceinline=True, error_model="numpy")
def _directional(n, pts, col, sign, i, dx, dy, dz, side, lights, material, cm, m, out):
    """Light ``i``, directional and seen by a viewer at infinity, without a spot cone, on points 0..n-1.

    Its direction and half vector are the same for every point; the point
    loop reads only the normals.  The same arithmetic as the general loop of
    ``shade_points`` (attenuation 1, eye vector (0, 0, 1)), so the result is
    the same to the bit but for the specular power: the shininess is a whole
    number ``m``, raised by squaring (a fractional one takes the general loop).
    """
    hx = dx + 0.0
    hy = dy + 0.0
    hz = dz + 1.0
    hn = np.sqrt(hx * hx + hy * hy + hz * hz)
    for k in range(n):
        nx = sign * pts[P_NX * POINTS + k]
        ny = sign * pts[P_NY * POINTS + k]
        nz = sign * pts[P_NZ * POINTS + k]
        ndotl = nx * dx + ny * dy + nz * dz
        diffuse = max(ndotl, 0.0)
        ndoth = max((nx * hx + ny * hy + nz * hz) / hn, 0.0) if hn > 0.0 else 0.0
        power = pow_whole(ndoth, m)
        spec = power if (ndotl > 0.0) & (hn > 0.0) else 0.0
        for c in range(3):
            out[c * POINTS + k] += (
                _mat(material, side, M_AMB, c, cm, CM_AMBIENT, col, k) * lights[i, L_AMB + c]
                + diffuse * _mat(material, side, M_DIF, c, cm, CM_DIFFUSE, col, k) * lights[i, L_DIF + c])
            out[(4 + c) * POINTS + k] += (spec * _mat(material, side, M_SPE, c, cm, CM_SPECULAR, col, k)
                                          * lights[i, L_SPE + c])


@njit(forceinline=True, error_model="numpy")
def shade_points(n, pts, col, side, lights, material, model, cm, out):
    """Light points 0..n-1 (n <= POINTS) of the plane buffers ``pts`` and ``col`` into ``out``.

    GL's lighting equation (GL 2.1 section 2.14.1): out planes 0-3 the
    primary rgba, 4-6 the secondary (specular) rgb, unclamped.  ``side`` 0
    lights the front with the normal as given, 1 the back with the normal
    reversed; ``cm`` is that side's colour-material mask.  The normal is used
    as it is: GL leaves a non-unit normal non-unit unless asked.

    The loops run over the points inside a loop over the lights, without
    branches on the points (a light a spot cone excludes gets a factor 0),
    so that LLVM vectorises them; ``pow_nonneg`` and ``pow_whole`` stand in
    for ``**``.  A directional light under a viewer at infinity with no spot
    cone and a whole-number shininess (the common case) takes a loop of its
    own (``_directional``), which reads neither positions nor any per-point
    direction.  Called with a literal ``cm`` of 0 (no colour material), the
    material terms become constants that LLVM moves out of the point loops.
    """
    sign = -1.0 if side == 1 else 1.0
    local = model[MODEL_LOCAL_VIEWER] != 0.0
    shininess = material[side, M_SHI]
    whole = shininess >= 0.0 and shininess <= WHOLE_POWER_MAX and shininess == np.floor(shininess)
    m = np.int64(shininess) if whole else np.int64(0)
    for k in range(n):
        for c in range(3):
            out[c * POINTS + k] = (_mat(material, side, M_EMI, c, cm, CM_EMISSION, col, k)
                                   + _mat(material, side, M_AMB, c, cm, CM_AMBIENT, col, k) * model[MODEL_AMBIENT + c])
            out[(4 + c) * POINTS + k] = 0.0
        out[3 * POINTS + k] = _mat(material, side, M_DIF, 3, cm, CM_DIFFUSE, col, k)
    for i in range(lights.shape[0]):
        lw = lights[i, L_POS + 3]
        positional = lw != 0.0
        # A directional light's unit vector is the same for every point.
        dx = lights[i, L_POS + 0]
        dy = lights[i, L_POS + 1]
        dz = lights[i, L_POS + 2]
        norm = np.sqrt(dx * dx + dy * dy + dz * dz)
        if not positional and norm > 0.0:
            dx /= norm
            dy /= norm
            dz /= norm
        cos_cut = lights[i, L_SCOS]
        spot = cos_cut > NO_SPOT
        if not positional and not local and not spot and whole:
            _directional(n, pts, col, sign, i, dx, dy, dz, side, lights, material, cm, m, out)
            continue
        lx = lights[i, L_POS + 0] / lw if positional else 0.0
        ly = lights[i, L_POS + 1] / lw if positional else 0.0
        lz = lights[i, L_POS + 2] / lw if positional else 0.0
        k0 = lights[i, L_ATT]
        k1 = lights[i, L_ATT + 1]
        k2 = lights[i, L_ATT + 2]
        sx = lights[i, L_SDIR]
        sy = lights[i, L_SDIR + 1]
        sz = lights[i, L_SDIR + 2]
        s_exp = lights[i, L_SEXP]
        for k in range(n):
            nx = sign * pts[P_NX * POINTS + k]
            ny = sign * pts[P_NY * POINTS + k]
            nz = sign * pts[P_NZ * POINTS + k]
            px = pts[P_PX * POINTS + k]
            py = pts[P_PY * POINTS + k]
            pz = pts[P_PZ * POINTS + k]
            if positional:
                vx = lx - px
                vy = ly - py
                vz = lz - pz
                dist = np.sqrt(vx * vx + vy * vy + vz * vz)
                inv = 1.0 / dist if dist > 0.0 else 1.0
                vx *= inv
                vy *= inv
                vz *= inv
                att = 1.0 / (k0 + k1 * dist + k2 * dist * dist)
            else:
                vx = dx
                vy = dy
                vz = dz
                att = 1.0
            if spot:
                # The direction from the light to the point against the spot axis.
                c = -(vx * sx + vy * sy + vz * sz)
                cone = pow_nonneg(max(c, 0.0), s_exp)
                att = att * cone if c >= cos_cut else 0.0
            ex = 0.0
            ey = 0.0
            ez = 1.0
            if local:
                d = np.sqrt(px * px + py * py + pz * pz)
                inv_d = 1.0 / d if d > 0.0 else 0.0
                ex = -px * inv_d if d > 0.0 else 0.0
                ey = -py * inv_d if d > 0.0 else 0.0
                ez = -pz * inv_d if d > 0.0 else 1.0
            ndotl = nx * vx + ny * vy + nz * vz
            diffuse = max(ndotl, 0.0)
            hx = vx + ex
            hy = vy + ey
            hz = vz + ez
            hn = np.sqrt(hx * hx + hy * hy + hz * hz)
            ndoth = max((nx * hx + ny * hy + nz * hz) / hn, 0.0) if hn > 0.0 else 0.0
            power = pow_nonneg(ndoth, shininess)
            spec = power if (ndotl > 0.0) & (hn > 0.0) else 0.0
            for c in range(3):
                out[c * POINTS + k] += att * (
                    _mat(material, side, M_AMB, c, cm, CM_AMBIENT, col, k) * lights[i, L_AMB + c]
                    + diffuse * _mat(material, side, M_DIF, c, cm, CM_DIFFUSE, col, k) * lights[i, L_DIF + c])
                out[(4 + c) * POINTS + k] += (att * spec * _mat(material, side, M_SPE, c, cm, CM_SPECULAR, col, k)
                                              * lights[i, L_SPE + c])
