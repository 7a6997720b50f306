"""The GLU calls of the subset: gluLookAt, gluPerspective, gluOrtho2D, gluErrorString.

They change the current matrix as GLU does, including on degenerate input,
where GLU neither fails nor reports: gluLookAt with ``eye == center`` or
``up`` parallel to the view direction multiplies by the (singular) matrix
GLU's own arithmetic gives; gluPerspective returns without a change when
``far == near``, ``sin(fovy / 2) == 0`` or ``aspect == 0``, and otherwise
applies GLU's formula even for ``near <= 0``.  As with PyOpenGL, no error
is raised after a GLU call: an error it records (gluOrtho2D with ``left ==
right`` records GL_INVALID_VALUE through glOrtho) is raised by the next GL
call, or returned by glGetError.
"""

from __future__ import annotations

import math

import numpy as np

from .. import transform
from .entry import gl_function
from .errors import gluErrorString
from .matrices import _multiply, ortho_impl

__all__ = ["gluLookAt", "gluPerspective", "gluOrtho2D", "gluErrorString"]


def _glu_normalize(v: np.ndarray) -> np.ndarray:
    r = math.sqrt(float(v @ v))
    return v if r == 0.0 else v / r  # GLU leaves a zero vector as it is


def _glu_look_at(eye, center, up) -> np.ndarray:
    """GLU's own construction (project.c), kept for the inputs transform.look_at refuses."""
    forward = _glu_normalize(center - eye)
    side = _glu_normalize(np.cross(forward, up))
    up = np.cross(side, forward)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = side, up, -forward
    t = np.eye(4)
    t[:3, 3] = -eye
    return m @ t


@gl_function(check=False)
def gluLookAt(ctx, eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ):
    eye = np.array([eyeX, eyeY, eyeZ], dtype=np.float64)
    center = np.array([centerX, centerY, centerZ], dtype=np.float64)
    up = np.array([upX, upY, upZ], dtype=np.float64)
    try:
        m = transform.look_at(eye, center, up)
    except ValueError:
        with np.errstate(all="ignore"):
            m = _glu_look_at(eye, center, up)
    _multiply(ctx, m)


@gl_function(check=False)
def gluPerspective(ctx, fovy, aspect, zNear, zFar):
    fovy, aspect, near, far = float(fovy), float(aspect), float(zNear), float(zFar)
    if not all(math.isfinite(v) for v in (fovy, aspect, near, far)):
        _multiply(ctx, np.full((4, 4), np.nan))
        return
    half = math.radians(fovy / 2)
    sine = math.sin(half)
    if far - near == 0 or sine == 0 or aspect == 0:
        return  # GLU returns without touching the matrix
    try:
        m = transform.perspective(fovy, aspect, near, far)
    except ValueError:
        # near <= 0, far <= 0, negative aspect, fovy outside (0, 180): GLU's formula regardless.
        cot = math.cos(half) / sine
        m = np.zeros((4, 4))
        m[0, 0], m[1, 1] = cot / aspect, cot
        m[2, 2], m[2, 3] = -(far + near) / (far - near), -2 * near * far / (far - near)
        m[3, 2] = -1.0
    _multiply(ctx, m)


@gl_function(check=False)
def gluOrtho2D(ctx, left, right, bottom, top):
    ortho_impl(ctx, left, right, bottom, top, -1.0, 1.0)
