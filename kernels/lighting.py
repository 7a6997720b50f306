"""The lighting model of GL 1.x (section 2.14.1): one function for vertices and pixels.

``shade`` evaluates the colour of one point from its eye-space position and
normal, the enabled lights and one side's material; the vertex stage calls it
per vertex (Gouraud, flat) and the raster kernel per pixel (Phong), so the two
cannot drift apart.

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

L_POS, L_AMB, L_DIF, L_SPE, L_SDIR, L_SEXP, L_SCOS, L_ATT = 0, 4, 7, 10, 13, 16, 17, 18
LIGHT_WIDTH = 21
NO_SPOT = -2.0  # below any cosine: the cutoff of 180 degrees, no spot factor at all

M_EMI, M_AMB, M_DIF, M_SPE, M_SHI = 0, 4, 8, 12, 16
MATERIAL_WIDTH = 17
MODEL_AMBIENT, MODEL_LOCAL_VIEWER = 0, 4
MODEL_WIDTH = 5

# Which material colours the current colour replaces (glColorMaterial).
CM_EMISSION, CM_AMBIENT, CM_DIFFUSE, CM_SPECULAR = 1, 2, 4, 8


@njit(forceinline=True, error_model="numpy")
def _mat(material, side, base, k, cm, bit, color):
    if cm & bit:
        return color[k]
    return material[side, base + k]


@njit(forceinline=True, error_model="numpy")
def shade(nx, ny, nz, px, py, pz, side, lights, material, model, cm, color, out):
    """Light one point; writes primary rgba to out[0:4] and secondary (specular) rgb to out[4:7].

    ``side`` 0 lights the front with the normal as given, 1 the back with the
    normal reversed.  ``cm`` is the colour-material mask for this side and
    ``color`` the current (vertex) colour it takes values from.  The normal is
    used as it is: GL leaves a non-unit normal non-unit unless asked.
    """
    if side == 1:
        nx = -nx
        ny = -ny
        nz = -nz
    local = model[MODEL_LOCAL_VIEWER] != 0.0
    ex = 0.0
    ey = 0.0
    ez = 1.0
    if local:
        d = np.sqrt(px * px + py * py + pz * pz)
        if d > 0.0:
            ex = -px / d
            ey = -py / d
            ez = -pz / d
    shininess = material[side, M_SHI]
    for k in range(3):
        out[k] = (_mat(material, side, M_EMI, k, cm, CM_EMISSION, color)
                  + _mat(material, side, M_AMB, k, cm, CM_AMBIENT, color) * model[MODEL_AMBIENT + k])
        out[4 + k] = 0.0
    out[3] = _mat(material, side, M_DIF, 3, cm, CM_DIFFUSE, color)
    for i in range(lights.shape[0]):
        lw = lights[i, L_POS + 3]
        if lw != 0.0:
            vx = lights[i, L_POS + 0] / lw - px
            vy = lights[i, L_POS + 1] / lw - py
            vz = lights[i, L_POS + 2] / lw - pz
            dist = np.sqrt(vx * vx + vy * vy + vz * vz)
            if dist > 0.0:
                vx /= dist
                vy /= dist
                vz /= dist
            att = 1.0 / (lights[i, L_ATT] + lights[i, L_ATT + 1] * dist + lights[i, L_ATT + 2] * dist * dist)
        else:
            vx = lights[i, L_POS + 0]
            vy = lights[i, L_POS + 1]
            vz = lights[i, L_POS + 2]
            norm = np.sqrt(vx * vx + vy * vy + vz * vz)
            if norm > 0.0:
                vx /= norm
                vy /= norm
                vz /= norm
            att = 1.0
        cos_cut = lights[i, L_SCOS]
        if cos_cut > NO_SPOT:
            # Spot: compare the direction from the light to the point with the spot axis.
            c = -(vx * lights[i, L_SDIR] + vy * lights[i, L_SDIR + 1] + vz * lights[i, L_SDIR + 2])
            if c < cos_cut:
                continue
            att *= max(c, 0.0) ** lights[i, L_SEXP]
        ndotl = nx * vx + ny * vy + nz * vz
        diffuse = max(ndotl, 0.0)
        spec = 0.0
        if ndotl > 0.0:
            hx = vx + ex
            hy = vy + ey
            hz = vz + ez
            hn = np.sqrt(hx * hx + hy * hy + hz * hz)
            if hn > 0.0:
                ndoth = max((nx * hx + ny * hy + nz * hz) / hn, 0.0)
                spec = ndoth ** shininess
        for k in range(3):
            out[k] += att * (_mat(material, side, M_AMB, k, cm, CM_AMBIENT, color) * lights[i, L_AMB + k]
                             + diffuse * _mat(material, side, M_DIF, k, cm, CM_DIFFUSE, color) * lights[i, L_DIF + k])
            out[4 + k] += att * spec * _mat(material, side, M_SPE, k, cm, CM_SPECULAR, color) * lights[i, L_SPE + k]
