"""The three matrix stacks and the calls that change them.

``glMatrixMode`` picks GL_MODELVIEW (``eye_from_object``), GL_PROJECTION
(``clip_from_eye``) or GL_TEXTURE; every other call acts on the top of that
stack.  Matrices are (4, 4) ``float64`` acting on column vectors, and kept in
``float64`` (Mesa keeps ``float32``); ``glLoadMatrix``/``glMultMatrix`` read
16 values in GL's column-major memory order (so a C-order numpy ``M`` must
be passed as ``M.T``, as on PyOpenGL).  The ``f`` variants round their
arguments to ``float32``, as the C calls do; the ``d`` and suffixless ones
do not.  The matrices themselves come from ``raster.transform``.

Errors follow GL and Mesa: a stack push beyond GL_MAX_*_STACK_DEPTH is
GL_STACK_OVERFLOW, a pop of the last matrix GL_STACK_UNDERFLOW, glFrustum
with ``near <= 0``, ``far <= 0``, ``left == right``, ``bottom == top`` or
``near == far`` and glOrtho with equal bounds GL_INVALID_VALUE; glRotate
about a zero axis leaves the matrix unchanged.  Arguments that are not
finite make NaN or infinite entries, as on Mesa, and so does a frustum or
ortho box whose matrix overflows (a matrix of NaN); either draws nothing.

glTranslate, glScale and glRotate are the calls a scene makes per object,
so they are applied here in closed form (a column update, a column scale,
GL's rotation matrix) by the small serial kernels of ``kernels.matrix``
(one call of about 0.3 us each) rather than through ``raster.transform``,
whose argument checks cost tens of microseconds a call and refuse the
non-finite values GL accepts; ``tests/test_gl_state.py`` checks them
against ``raster.transform``.

A stacked matrix is never changed in place: every call puts a new array on
top, so glPushMatrix shares the matrix below instead of copying it, and a
queued draw keeps the modelview it was given by reference.
"""

from __future__ import annotations

import math
import struct

import numpy as np

from kernels import matrix as matrix_kernel

from .. import transform
from . import constants as c
from .context import MAX_STACK_DEPTH
from .entry import Invalid, gl_function, lookup

__all__ = [
    "glMatrixMode", "glLoadIdentity", "glLoadMatrixf", "glLoadMatrixd", "glMultMatrixf",
    "glMultMatrixd", "glPushMatrix", "glPopMatrix", "glTranslatef", "glTranslated",
    "glTranslate", "glRotatef", "glRotated", "glRotate", "glScalef", "glScaled", "glScale",
    "glFrustum", "glOrtho",
]

_NAN = np.full((4, 4), np.nan)


def _safely(build, *args) -> np.ndarray:
    """``build(*args)`` from raster.transform, or NaN where its arguments are not finite."""
    try:
        return build(*args)
    except ValueError:
        return _NAN.copy()


_F32X3 = struct.Struct("3f")
_F32X4 = struct.Struct("4f")
_pack3, _unpack3, _pack4, _unpack4 = _F32X3.pack, _F32X3.unpack, _F32X4.pack, _F32X4.unpack


def _f32(values):
    """Rounded to float32 as the C calls' GLfloat arguments are (the same rounding as NumPy's)."""
    packer = _F32X3 if len(values) == 3 else _F32X4
    try:
        return packer.unpack(packer.pack(*values))
    except (struct.error, OverflowError):  # not a Python number, or beyond float32's range
        return np.array(values, dtype=np.float32).tolist()


def _matrix_arg(m, dtype) -> np.ndarray:
    """16 values in column-major order (flat or (4, 4) in memory order) as a column-vector matrix."""
    a = np.asarray(m, dtype=dtype)
    if a.size != 16:
        raise ValueError(f"expected 16 matrix values, got an array of shape {a.shape}")
    return a.reshape(4, 4).T.astype(np.float64)


def _multiply(ctx, m: np.ndarray) -> None:
    top = ctx.stack[-1]
    if np.isfinite(m).all():
        ctx.set_matrix(top @ m)
    else:
        with np.errstate(all="ignore"):
            ctx.set_matrix(top @ m)


@gl_function(keeps_draw_state=True)
def glMatrixMode(ctx, mode):
    ctx.set_matrix_mode(lookup(MAX_STACK_DEPTH, mode))


@gl_function(keeps_draw_state=True)
def glLoadIdentity(ctx):
    ctx.set_matrix(np.eye(4))


@gl_function(keeps_draw_state=True)
def glLoadMatrixf(ctx, m):
    ctx.set_matrix(_matrix_arg(m, np.float32))


@gl_function(keeps_draw_state=True)
def glLoadMatrixd(ctx, m):
    ctx.set_matrix(_matrix_arg(m, np.float64))


@gl_function(keeps_draw_state=True)
def glMultMatrixf(ctx, m):
    _multiply(ctx, _matrix_arg(m, np.float32))


@gl_function(keeps_draw_state=True)
def glMultMatrixd(ctx, m):
    _multiply(ctx, _matrix_arg(m, np.float64))


@gl_function(keeps_draw_state=True)
def glPushMatrix(ctx):
    stack = ctx.stack
    if len(stack) >= ctx.stack_depth:
        raise Invalid(c.GL_STACK_OVERFLOW)
    stack.append(stack[-1])  # shared: stacked matrices are never changed in place


@gl_function(keeps_draw_state=True)
def glPopMatrix(ctx):
    stack = ctx.stack
    if len(stack) <= 1:
        raise Invalid(c.GL_STACK_UNDERFLOW)
    stack.pop()


_empty = np.empty
_translate_kernel, _rotate_kernel = matrix_kernel.translate, matrix_kernel.rotate


def _translate(ctx, x, y, z):
    stack = ctx.stack
    out = _empty((4, 4))
    _translate_kernel(out, stack[-1], x, y, z)
    stack[-1] = out


def _scale(ctx, x, y, z):
    stack = ctx.stack
    out = np.empty((4, 4))
    matrix_kernel.scale(out, stack[-1], x, y, z)
    stack[-1] = out


def _rotate(ctx, angle, x, y, z):
    """GL's rotation by ``angle`` degrees about the normalised axis (x, y, z)."""
    if x == 0 and y == 0 and z == 0:
        return  # Mesa leaves the matrix as it is
    # One test for the usual case: the sum is finite only if every term is (a finite sum that
    # overflows takes the four tests).
    if not _isfinite(angle + x + y + z) and not all(map(_isfinite, (angle, x, y, z))):
        _multiply(ctx, _NAN)
        return
    norm = _hypot(x, y, z)
    a = _radians(angle)
    stack = ctx.stack
    out = _empty((4, 4))
    _rotate_kernel(out, stack[-1], x / norm, y / norm, z / norm, _cos(a), _sin(a))
    stack[-1] = out


_hypot, _radians, _cos, _sin, _isfinite = math.hypot, math.radians, math.cos, math.sin, math.isfinite


@gl_function(keeps_draw_state=True)
def glTranslatef(ctx, x, y, z):
    try:  # _f32 and _translate, inline: the call a scene makes per object
        x, y, z = _unpack3(_pack3(x, y, z))
    except (struct.error, OverflowError):
        x, y, z = _f32((x, y, z))
    stack = ctx.stack
    out = _empty((4, 4))
    _translate_kernel(out, stack[-1], x, y, z)
    stack[-1] = out


@gl_function(keeps_draw_state=True)
def glTranslated(ctx, x, y, z):
    _translate(ctx, float(x), float(y), float(z))


@gl_function(keeps_draw_state=True)
def glScalef(ctx, x, y, z):
    _scale(ctx, *_f32((x, y, z)))


@gl_function(keeps_draw_state=True)
def glScaled(ctx, x, y, z):
    _scale(ctx, float(x), float(y), float(z))


@gl_function(keeps_draw_state=True)
def glRotatef(ctx, angle, x, y, z):
    try:  # _f32, inline
        angle, x, y, z = _unpack4(_pack4(angle, x, y, z))
    except (struct.error, OverflowError):
        angle, x, y, z = _f32((angle, x, y, z))
    _rotate(ctx, angle, x, y, z)


@gl_function(keeps_draw_state=True)
def glRotated(ctx, angle, x, y, z):
    _rotate(ctx, float(angle), float(x), float(y), float(z))


glTranslate = glTranslated
glScale = glScaled
glRotate = glRotated


def frustum_impl(ctx, left, right, bottom, top, near, far):
    l, r, b, t, n, f = (float(v) for v in (left, right, bottom, top, near, far))
    if n <= 0 or f <= 0 or l == r or b == t or n == f:
        raise Invalid(c.GL_INVALID_VALUE)
    _multiply(ctx, _safely(transform.frustum, l, r, b, t, n, f))


def ortho_impl(ctx, left, right, bottom, top, near, far):
    l, r, b, t, n, f = (float(v) for v in (left, right, bottom, top, near, far))
    if l == r or b == t or n == f:
        raise Invalid(c.GL_INVALID_VALUE)
    _multiply(ctx, _safely(transform.ortho, l, r, b, t, n, f))


@gl_function(keeps_draw_state=True)
def glFrustum(ctx, left, right, bottom, top, near, far):
    frustum_impl(ctx, left, right, bottom, top, near, far)


@gl_function(keeps_draw_state=True)
def glOrtho(ctx, left, right, bottom, top, near, far):
    ortho_impl(ctx, left, right, bottom, top, near, far)


