"""Small serial kernels for the GL front end's per-call work: matrix-stack updates and
taking a batch of segments, each with its own modelview, to eye space.

A scene that draws many small objects calls glTranslate, glRotate and glScale
once per object; in NumPy each is several array operations of a few
microseconds, here it is one call of well under a microsecond.  Matrices are
(4, 4) C-order float64 acting on column vectors, scalars Python floats (the
callers convert, so one compiled variant serves; compiled on first use, not
at import, and kept in Numba's cache); each matrix function writes
``top @ X`` into a new ``out`` (a returned array costs Numba twice the call),
so the front end never changes a stacked matrix in place and a push can share
it.  Nothing here runs in parallel: the inputs are a few hundred numbers, and
waking a second thread costs more than the work.

The arithmetic is written out in the order the callers relied on before (and,
for ``eye_positions``, in the order ``kernels.vertex.transform`` takes a
vertex to eye space), without fused multiply-adds, so results are bitwise
those of the NumPy expressions they replace.
"""

import numpy as np
from numba import njit


@njit(cache=True, error_model="numpy")
def translate(out, top, x, y, z):
    """``out = top @ T(x, y, z)``: only the last column changes."""
    for i in range(4):
        out[i, 0] = top[i, 0]
        out[i, 1] = top[i, 1]
        out[i, 2] = top[i, 2]
        out[i, 3] = top[i, 0] * x + top[i, 1] * y + top[i, 2] * z + top[i, 3]


@njit(cache=True, error_model="numpy")
def scale(out, top, x, y, z):
    """``out = top @ S(x, y, z)``: the first three columns scaled."""
    for i in range(4):
        out[i, 0] = top[i, 0] * x
        out[i, 1] = top[i, 1] * y
        out[i, 2] = top[i, 2] * z
        out[i, 3] = top[i, 3]


@njit(cache=True, error_model="numpy")
def rotate(out, top, x, y, z, c, s):
    """``out = top @ R``: GL's rotation about the unit axis (x, y, z) with cosine ``c`` and sine ``s``."""
    t = 1.0 - c
    r = np.empty((3, 3))
    r[0, 0] = x * x * t + c
    r[0, 1] = x * y * t - z * s
    r[0, 2] = x * z * t + y * s
    r[1, 0] = y * x * t + z * s
    r[1, 1] = y * y * t + c
    r[1, 2] = y * z * t - x * s
    r[2, 0] = z * x * t - y * s
    r[2, 1] = z * y * t + x * s
    r[2, 2] = z * z * t + c
    # The zero terms of the full 4x4 product are kept so that a non-finite entry spreads as it would.
    for i in range(4):
        for j in range(3):
            out[i, j] = top[i, 0] * r[0, j] + top[i, 1] * r[1, j] + top[i, 2] * r[2, j] + top[i, 3] * 0.0
        out[i, 3] = top[i, 0] * 0.0 + top[i, 1] * 0.0 + top[i, 2] * 0.0 + top[i, 3]


@njit(cache=True, error_model="numpy")
def eye_positions(pos_object, segment, eye_from_object, pos_eye):
    """``pos_eye[i] = eye_from_object[segment[i]] @ pos_object[i]`` for (N, 4) positions.

    ``segment`` (N,) indexes the (S, 4, 4) matrices; callers check it is in range.
    """
    for i in range(pos_object.shape[0]):
        m = eye_from_object[segment[i]]
        ox = pos_object[i, 0]
        oy = pos_object[i, 1]
        oz = pos_object[i, 2]
        ow = pos_object[i, 3]
        pos_eye[i, 0] = m[0, 0] * ox + m[0, 1] * oy + m[0, 2] * oz + m[0, 3] * ow
        pos_eye[i, 1] = m[1, 0] * ox + m[1, 1] * oy + m[1, 2] * oz + m[1, 3] * ow
        pos_eye[i, 2] = m[2, 0] * ox + m[2, 1] * oy + m[2, 2] * oz + m[2, 3] * ow
        pos_eye[i, 3] = m[3, 0] * ox + m[3, 1] * oy + m[3, 2] * oz + m[3, 3] * ow


@njit(cache=True, error_model="numpy")
def eye_instances(pos_object, eye_from_object, pos_eye):
    """``pos_eye[s * V + i] = eye_from_object[s] @ pos_object[i]``: one (V, 4) mesh under S modelviews.

    The arithmetic of ``eye_positions``; ``pos_eye`` is (S * V, 4).
    """
    v = pos_object.shape[0]
    for s in range(eye_from_object.shape[0]):
        m = eye_from_object[s]
        for i in range(v):
            ox = pos_object[i, 0]
            oy = pos_object[i, 1]
            oz = pos_object[i, 2]
            ow = pos_object[i, 3]
            k = s * v + i
            pos_eye[k, 0] = m[0, 0] * ox + m[0, 1] * oy + m[0, 2] * oz + m[0, 3] * ow
            pos_eye[k, 1] = m[1, 0] * ox + m[1, 1] * oy + m[1, 2] * oz + m[1, 3] * ow
            pos_eye[k, 2] = m[2, 0] * ox + m[2, 1] * oy + m[2, 2] * oz + m[2, 3] * ow
            pos_eye[k, 3] = m[3, 0] * ox + m[3, 1] * oy + m[3, 2] * oz + m[3, 3] * ow
