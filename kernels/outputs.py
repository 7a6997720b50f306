"""Per-pixel attributes from an id image: linear depth and eye-space normals.

Takes the id pass's image ``gid`` (H, W) uint32, top-down (0 = nothing
drawn, else a triangle index + 1 into ``tris`` (T, 3) int64 vertex indices),
each vertex's clip-space ``(x, y, w)`` ``clip_xyw`` (V, 3) float64, its
eye-space ``(z, w)`` ``eye_zw`` (V, 2) and ``eye_xyz`` (V, 3) (dehomogenised)
and unit eye-space normals (V, 3); writes ``depth`` (H, W) and ``normal``
(H, W, 3) float32 at the drawn pixels only (the caller fills the background).

Barycentrics are Olano and Greer's 2D homogeneous ones: the point
``sum b_i V_i`` (V_i a vertex's clip (x, y, w)) is on the ray of the pixel
centre with NDC (x, y) when it is a multiple of (x, y, 1), so ``b`` is
proportional to ``[V0 V1 V2]^-1 (x, y, 1)``, whose rows are the cross
products ``V1 x V2``, ``V2 x V0``, ``V0 x V1`` up to the determinant, which
normalising ``b`` to sum 1 removes.  These are the perspective-correct
barycentrics, for any projection matrix and for vertices behind the eye.
An edge-on triangle (its plane through the eye) has no such point; its
pixels take the centroid.
"""

import numpy as np
from numba import njit, prange


@njit(forceinline=True, error_model="numpy")
def _row(ax, ay, aw, bx, by, bw, x, y):
    """(a x b) . (x, y, 1)."""
    return (ay * bw - aw * by) * x + (aw * bx - ax * bw) * y + (ax * by - ay * bx)


@njit(cache=True, parallel=True, error_model="numpy")
def pixel_attributes(gid, tris, clip_xyw, eye_zw, eye_xyz, normals, flat, flip, want_depth, want_normal,
                     depth, normal):
    height, width = gid.shape
    for row in prange(height):
        y = 1.0 - (row + 0.5) * (2.0 / height)  # row 0 is the top
        for col in range(width):
            g = gid[row, col]
            if g == 0:
                continue
            t = g - 1
            i0 = tris[t, 0]
            i1 = tris[t, 1]
            i2 = tris[t, 2]
            x = (col + 0.5) * (2.0 / width) - 1.0
            x0, y0, w0 = clip_xyw[i0, 0], clip_xyw[i0, 1], clip_xyw[i0, 2]
            x1, y1, w1 = clip_xyw[i1, 0], clip_xyw[i1, 1], clip_xyw[i1, 2]
            x2, y2, w2 = clip_xyw[i2, 0], clip_xyw[i2, 1], clip_xyw[i2, 2]
            b0 = _row(x1, y1, w1, x2, y2, w2, x, y)
            b1 = _row(x2, y2, w2, x0, y0, w0, x, y)
            b2 = _row(x0, y0, w0, x1, y1, w1, x, y)
            total = b0 + b1 + b2
            b0 /= total
            b1 /= total
            b2 /= total
            if not (np.isfinite(b0) and np.isfinite(b1) and np.isfinite(b2)):
                b0 = b1 = b2 = 1.0 / 3.0
            if want_depth:
                z = b0 * eye_zw[i0, 0] + b1 * eye_zw[i1, 0] + b2 * eye_zw[i2, 0]
                w = b0 * eye_zw[i0, 1] + b1 * eye_zw[i1, 1] + b2 * eye_zw[i2, 1]
                depth[row, col] = -z / w
            if want_normal:
                if flat:
                    ux = eye_xyz[i1, 0] - eye_xyz[i0, 0]
                    uy = eye_xyz[i1, 1] - eye_xyz[i0, 1]
                    uz = eye_xyz[i1, 2] - eye_xyz[i0, 2]
                    vx = eye_xyz[i2, 0] - eye_xyz[i0, 0]
                    vy = eye_xyz[i2, 1] - eye_xyz[i0, 1]
                    vz = eye_xyz[i2, 2] - eye_xyz[i0, 2]
                    nx = uy * vz - uz * vy
                    ny = uz * vx - ux * vz
                    nz = ux * vy - uy * vx
                    if flip:
                        nx, ny, nz = -nx, -ny, -nz
                else:
                    nx = b0 * normals[i0, 0] + b1 * normals[i1, 0] + b2 * normals[i2, 0]
                    ny = b0 * normals[i0, 1] + b1 * normals[i1, 1] + b2 * normals[i2, 1]
                    nz = b0 * normals[i0, 2] + b1 * normals[i1, 2] + b2 * normals[i2, 2]
                length = np.sqrt(nx * nx + ny * ny + nz * nz)
                if length > 0.0:
                    normal[row, col, 0] = nx / length
                    normal[row, col, 1] = ny / length
                    normal[row, col, 2] = nz / length
