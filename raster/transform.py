"""The matrices of the fixed-function pipeline: modelling, view, projection, window.

Every function returns a fresh ``(4, 4)`` ``float64`` array acting on column
vectors (``p_eye = eye_from_world @ p_world``), so products read right to
left: ``clip_from_object = clip_from_eye @ eye_from_world @ world_from_object``.
The frames are GL's:

- *object/world*: wherever the modelling matrices say.
- *eye*: right-handed, the viewer at the origin looking down ``-z`` with
  ``+y`` up.  View matrices (``look_at``, ``view_from_vrp``) are
  ``eye_from_world``.
- *clip*: homogeneous; the view volume is ``-w <= x, y, z <= w``.  Projection
  matrices (``frustum``, ``ortho``, ``perspective``, ``oblique``) are
  ``clip_from_eye``.  ``near``/``far`` are distances along ``-z`` as in
  ``glFrustum``/``glOrtho``; near maps to NDC ``z = -1``, far to ``+1``.
- *NDC*: clip after the divide by ``w``, the cube ``[-1, 1]^3``.
- *window*: pixels from GL's bottom-left origin, depth in the depth range.
  ``viewport`` is ``window_from_ndc``.

Angles are in degrees, as in GL.  Bad input raises ``ValueError`` (or
``TypeError`` for non-numbers) naming the argument, because these matrices
feed kernels that check nothing.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

__all__ = [
    "frustum",
    "invert",
    "look_at",
    "normal_matrix",
    "oblique",
    "ortho",
    "perspective",
    "rotate",
    "scale",
    "translate",
    "view_from_vrp",
    "viewport",
]

# A view direction and an up vector closer than this (sine of their angle)
# leave the camera's roll to rounding: the side axis comes from a cross
# product whose relative error is about eps / sine.  At 1e-6 that is 2e-10,
# well inside what anyone downstream assumes of an orthonormal frame.
_MIN_SINE = 1e-6

# A linear map whose unit-length columns span a volume below this is treated
# as singular: its inverse would be wrong in more than the 4th digit.  The
# test is on normalised columns so that a plain scale by 1e-9 still passes.
_MIN_VOLUME = 1e-12


# --- argument checks ------------------------------------------------------


def _real(name: str, value) -> float:
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    if isinstance(value, numbers.Real):
        x = float(value)
    elif isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
        x = float(value)
    else:
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite, got {x}")
    return x


def _array(name: str, value, shape: tuple[int, ...]) -> np.ndarray:
    try:
        a = np.asarray(value)
    except (ValueError, TypeError) as e:  # ragged nesting
        raise ValueError(f"{name} must have shape {shape}: {e}") from None
    if a.dtype.kind not in "iuf":
        raise TypeError(f"{name} must be real numbers, got dtype {a.dtype}")
    if a.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got {a.shape}")
    a = a.astype(np.float64)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite, got {a.tolist()}")
    return a


def _vec3(name: str, value) -> np.ndarray:
    return _array(name, value, (3,))


def _xyz(name: str, x, y, z) -> np.ndarray:
    """Three scalars, or one sequence of three passed as ``x``."""
    if y is None and z is None:
        return _vec3(name, x)
    if y is None or z is None:
        raise TypeError(f"{name}: give x, y and z, or one sequence of three")
    return np.array([_real(f"{name} x", x), _real(f"{name} y", y), _real(f"{name} z", z)])


def _unit(name: str, v: np.ndarray) -> np.ndarray:
    # Dividing by the largest component first keeps the norm from
    # underflowing or overflowing for vectors of extreme magnitude.
    big = np.max(np.abs(v))
    if not math.isfinite(big):
        raise ValueError(f"{name} overflows: {v.tolist()}")
    if big == 0.0:
        raise ValueError(f"{name} must not have zero length")
    v = v / big
    return v / np.linalg.norm(v)


def _finite(name: str, m: np.ndarray) -> np.ndarray:
    if not np.all(np.isfinite(m)):
        raise ValueError(f"{name}: the arguments give a matrix with non-finite entries "
                         "(a range too small or values too large)")
    return m


def _linear(m3: np.ndarray) -> np.ndarray:
    m = np.eye(4)
    m[:3, :3] = m3
    return m


# --- view: eye_from_world --------------------------------------------------


def look_at(eye, at, up) -> np.ndarray:
    """``eye_from_world`` for a camera at ``eye`` looking at ``at``: gluLookAt.

    ``f = normalize(at - eye)``, ``s = normalize(f x up)``, ``u = s x f``; the
    matrix has rows ``s, u, -f`` (eye x, y, z in world coordinates) and then
    translates by ``-eye``.  ``up`` need not be unit or perpendicular to
    ``f``; only its projection on the image plane matters, and it maps into
    the eye's y-z plane with positive y.
    """
    eye, at, up = _vec3("eye", eye), _vec3("at", at), _vec3("up", up)
    if np.array_equal(eye, at):
        raise ValueError(f"eye and at must differ, both are {eye.tolist()}")
    with np.errstate(over="ignore"):  # _unit reports the overflow
        f = _unit("at - eye", at - eye)
    side = np.cross(f, _unit("up", up))
    if np.linalg.norm(side) < _MIN_SINE:
        raise ValueError(f"up {up.tolist()} is parallel to the view direction at - eye")
    s = side / np.linalg.norm(side)
    u = np.cross(s, f)
    return _rows_then_translate("look_at", np.array([s, u, -f]), eye)


def view_from_vrp(vrp, vpn, vup) -> np.ndarray:
    """``eye_from_world`` from a view reference point, plane normal and up vector.

    The course's formulation: ``n = VPN / |VPN|``, ``u = (VUP x VPN) /
    |VUP x VPN|``, ``v = n x u``, ``V = R @ T(-VRP)`` with R's rows ``u, v,
    n``.  VPN points from the scene toward the viewer (eye ``+z``), so
    ``look_at(eye, at, up) == view_from_vrp(eye, eye - at, up)``.
    """
    vrp, vpn, vup = _vec3("vrp", vrp), _vec3("vpn", vpn), _vec3("vup", vup)
    n = _unit("vpn", vpn)
    across = np.cross(_unit("vup", vup), n)
    if np.linalg.norm(across) < _MIN_SINE:
        raise ValueError(f"vup {vup.tolist()} is parallel to vpn {vpn.tolist()}")
    u = across / np.linalg.norm(across)
    v = np.cross(n, u)
    return _rows_then_translate("view_from_vrp", np.array([u, v, n]), vrp)


def _rows_then_translate(func: str, eye_axes_in_world: np.ndarray,
                         origin: np.ndarray) -> np.ndarray:
    # R @ T(-origin), written out so the translation column is -R @ origin
    # computed once rather than through a 4x4 product.
    m = _linear(eye_axes_in_world)
    with np.errstate(over="ignore"):  # _finite reports it
        m[:3, 3] = -eye_axes_in_world @ origin
    return _finite(func, m)


# --- projection: clip_from_eye ----------------------------------------------


def _check_ranges(func: str, left, right, bottom, top, near, far):
    names = ("left", "right", "bottom", "top", "near", "far")
    vals = [_real(n, v) for n, v in zip(names, (left, right, bottom, top, near, far))]
    l, r, b, t, n, f = vals
    if l == r:
        raise ValueError(f"{func}: left and right must differ, both are {l}")
    if b == t:
        raise ValueError(f"{func}: bottom and top must differ, both are {b}")
    if n == f:
        raise ValueError(f"{func}: near and far must differ, both are {n}")
    return vals


def frustum(left, right, bottom, top, near, far) -> np.ndarray:
    """``clip_from_eye`` for a perspective view volume: glFrustum's matrix.

    ``left``..``top`` bound the window on the near plane ``z = -near``;
    ``near`` and ``far`` must be positive (GL_INVALID_VALUE otherwise).
    """
    l, r, b, t, n, f = _check_ranges("frustum", left, right, bottom, top, near, far)
    if n <= 0.0:
        raise ValueError(f"frustum: near must be positive, got {n}")
    if f <= 0.0:
        raise ValueError(f"frustum: far must be positive, got {f}")
    m = np.array([
        [2 * n / (r - l), 0.0, (r + l) / (r - l), 0.0],
        [0.0, 2 * n / (t - b), (t + b) / (t - b), 0.0],
        [0.0, 0.0, -(f + n) / (f - n), -2 * f * n / (f - n)],
        [0.0, 0.0, -1.0, 0.0],
    ])
    return _finite("frustum", m)


def ortho(left, right, bottom, top, near, far) -> np.ndarray:
    """``clip_from_eye`` for a box ``[left, right] x [bottom, top] x [-far, -near]``: glOrtho.

    ``near``/``far`` are distances along ``-z`` and may be negative (behind
    the eye) or in either order.
    """
    l, r, b, t, n, f = _check_ranges("ortho", left, right, bottom, top, near, far)
    m = np.array([
        [2 / (r - l), 0.0, 0.0, -(r + l) / (r - l)],
        [0.0, 2 / (t - b), 0.0, -(t + b) / (t - b)],
        [0.0, 0.0, -2 / (f - n), -(f + n) / (f - n)],
        [0.0, 0.0, 0.0, 1.0],
    ])
    return _finite("ortho", m)


def perspective(fovy, aspect, near, far) -> np.ndarray:
    """``clip_from_eye`` for a symmetric frustum: gluPerspective.

    ``fovy`` is the full vertical field of view in degrees, in (0, 180);
    ``aspect`` is width / height.  Equal to ``frustum(-t * aspect, t *
    aspect, -t, t, near, far)`` with ``t = near * tan(fovy / 2)``.
    """
    fovy, aspect = _real("fovy", fovy), _real("aspect", aspect)
    n, f = _real("near", near), _real("far", far)
    if not 0.0 < fovy < 180.0:
        raise ValueError(f"perspective: fovy must be in (0, 180) degrees, got {fovy}")
    if aspect <= 0.0:
        raise ValueError(f"perspective: aspect must be positive, got {aspect}")
    if n <= 0.0:
        raise ValueError(f"perspective: near must be positive, got {n}")
    if f <= 0.0:
        raise ValueError(f"perspective: far must be positive, got {f}")
    if n == f:
        raise ValueError(f"perspective: near and far must differ, both are {n}")
    half = math.radians(fovy) / 2
    if math.sin(half) == 0.0:
        raise ValueError(f"perspective: fovy is too small to build a matrix, got {fovy}")
    cot = math.cos(half) / math.sin(half)  # as GLU computes it
    m = np.array([
        [cot / aspect, 0.0, 0.0, 0.0],
        [0.0, cot, 0.0, 0.0],
        [0.0, 0.0, (f + n) / (n - f), 2 * f * n / (n - f)],
        [0.0, 0.0, -1.0, 0.0],
    ])
    return _finite("perspective", m)


def oblique(angle, factor, left=-1.0, right=1.0, bottom=-1.0, top=1.0,
            near=-1.0, far=1.0) -> np.ndarray:
    """``clip_from_eye`` for an oblique parallel projection: ``ortho(...) @ shear``.

    The receding axis (eye ``-z``, into the screen) is drawn at ``angle``
    degrees counterclockwise from the eye ``+x`` axis, and lengths along it
    are scaled by ``factor``: a point at depth ``d = -z`` in front of the
    eye is sheared to ``x + factor * cos(angle) * d``, ``y + factor *
    sin(angle) * d`` (z unchanged).  Points in the plane ``z = 0`` stay put;
    with ``0 < angle < 90`` farther points move up and to the right, as in
    the usual drawing of a box.  This is Angel's ``H(theta, phi)`` with
    ``cot(theta) = factor * cos(angle)``, ``cot(phi) = factor * sin(angle)``.

    The shear is followed by ``ortho(left, right, bottom, top, near, far)``
    (``near``/``far`` distances along ``-z``, as in glOrtho).  The default
    volume is the cube ``[-1, 1]^3`` in eye space (``near=-1``, ``far=1``), so
    by default NDC x and y are the sheared eye x and y.  ``factor=0`` gives
    exactly ``ortho`` of the volume; ``factor`` must not be negative (turn
    ``angle`` by 180 instead).

    - cavalier, true lengths along the receding axis: ``oblique(45, 1)``
    - cabinet, half lengths: ``oblique(63.4, 0.5)`` (the receding axis at
      arctan 2, the classic drafting angle) or ``oblique(45, 0.5)``
    """
    a, k = _real("angle", angle), _real("factor", factor)
    if k < 0.0:
        raise ValueError(f"oblique: factor must not be negative, got {k}")
    clip_from_sheared = ortho(left, right, bottom, top, near, far)
    sheared_from_eye = np.eye(4)
    # The shear multiplies -z (depth in front of the eye), hence the signs.
    sheared_from_eye[0, 2] = -k * math.cos(math.radians(a))
    sheared_from_eye[1, 2] = -k * math.sin(math.radians(a))
    with np.errstate(over="ignore", invalid="ignore"):  # _finite reports it
        return _finite("oblique", clip_from_sheared @ sheared_from_eye)


# --- modelling: parent_from_child -------------------------------------------


def translate(x, y=None, z=None) -> np.ndarray:
    """glTranslate's matrix, ``parent_from_child`` (e.g. ``world_from_object``).

    ``translate(x, y, z)`` or ``translate(v)`` with ``v`` a sequence of three.
    """
    m = np.eye(4)
    m[:3, 3] = _xyz("translate", x, y, z)
    return m


def scale(x, y=None, z=None) -> np.ndarray:
    """glScale's matrix; ``scale(x, y, z)`` or ``scale(v)``.  Zero factors are allowed."""
    return _linear(np.diag(_xyz("scale", x, y, z)))


def rotate(angle, x, y=None, z=None) -> np.ndarray:
    """glRotate's matrix: ``angle`` degrees about the axis ``(x, y, z)`` through the origin.

    Counterclockwise when the axis points toward the viewer (right-handed).
    The axis is normalised; ``rotate(angle, axis)`` with a sequence of three
    works too.  A zero axis is a ValueError, where Mesa silently leaves the
    matrix unchanged: a rotation about nothing is almost surely a bug.
    """
    a = _real("angle", angle)
    ax, ay, az = _unit("rotate axis (x, y, z)", _xyz("rotate axis", x, y, z))
    c, s = math.cos(math.radians(a)), math.sin(math.radians(a))
    t = 1.0 - c
    return _linear([
        [ax * ax * t + c, ax * ay * t - az * s, ax * az * t + ay * s],
        [ay * ax * t + az * s, ay * ay * t + c, ay * az * t - ax * s],
        [az * ax * t - ay * s, az * ay * t + ax * s, az * az * t + c],
    ])


# --- window: window_from_ndc --------------------------------------------------


def viewport(x, y, width, height, near=0.0, far=1.0) -> np.ndarray:
    """``window_from_ndc``: glViewport plus glDepthRange.

    ``x_w = x + (x_ndc + 1) * width / 2`` (likewise y), ``z_w = near +
    (z_ndc + 1) * (far - near) / 2``.  Window coordinates are pixels from the
    bottom-left corner, pixel centres at half-integers.  As glDepthRange
    does, ``near`` and ``far`` are clamped to [0, 1] and ``near > far`` is
    allowed (a reversed depth range).
    """
    x, y = _real("x", x), _real("y", y)
    w, h = _real("width", width), _real("height", height)
    if w <= 0.0:
        raise ValueError(f"viewport: width must be positive, got {w}")
    if h <= 0.0:
        raise ValueError(f"viewport: height must be positive, got {h}")
    n = min(max(_real("near", near), 0.0), 1.0)
    f = min(max(_real("far", far), 0.0), 1.0)
    return _finite("viewport", np.array([
        [w / 2, 0.0, 0.0, x + w / 2],
        [0.0, h / 2, 0.0, y + h / 2],
        [0.0, 0.0, (f - n) / 2, (f + n) / 2],
        [0.0, 0.0, 0.0, 1.0],
    ]))


# --- normals and inverses -----------------------------------------------------


def normal_matrix(eye_from_object) -> np.ndarray:
    """The ``(3, 3)`` matrix that takes object-space normals to eye space.

    The inverse transpose of the upper-left 3x3 of ``eye_from_object``
    (a ``(4, 4)`` or ``(3, 3)`` matrix), so normals stay perpendicular to
    transformed surfaces under non-uniform scale and shear.  Not normalised:
    that is GL_NORMALIZE's business.  A singular linear part is a ValueError.
    """
    try:
        given = np.shape(eye_from_object)
    except ValueError:  # ragged: let _array say so
        given = None
    shape = (3, 3) if given == (3, 3) else (4, 4)
    linear = _array("eye_from_object", eye_from_object, shape)[:3, :3]
    # Columns scaled to unit length (by their largest entry first, so that the
    # norm of a column of 1e-200s does not underflow to zero).
    biggest = np.max(np.abs(linear), axis=0)
    if np.any(biggest == 0.0):
        raise ValueError("eye_from_object: its upper-left 3x3 is singular "
                         "(a zero column), normals cannot be transformed")
    columns = linear / biggest
    columns /= np.linalg.norm(columns, axis=0)
    if abs(np.linalg.det(columns)) < _MIN_VOLUME:
        raise ValueError("eye_from_object: its upper-left 3x3 is singular, "
                         "normals cannot be transformed")
    return _finite("eye_from_object", np.linalg.inv(linear).T)


def invert(m) -> np.ndarray:
    """The inverse of a ``(4, 4)`` matrix, e.g. ``world_from_eye = invert(eye_from_world)``.

    Raises ValueError if ``m`` is singular.  No conditioning threshold is
    applied: an affine map far from the origin is badly conditioned yet
    inverts fine.
    """
    a = _array("m", m, (4, 4))
    try:
        inv = np.linalg.inv(a)
    except np.linalg.LinAlgError:
        raise ValueError("m is singular") from None
    if not np.all(np.isfinite(inv)):
        raise ValueError("m is singular")
    return inv
