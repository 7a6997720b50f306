"""Properties of raster.transform: the algebra of view, projection and modelling matrices.

Hypothesis draws cameras, volumes and points from bounded ranges and skips
near-degenerate draws with ``assume``; tolerances scale with the magnitudes
involved.  The course exercise is checked against hand-derived literals, and
the GL matrices optionally against Mesa (marker ``mesa``).
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st

from raster.transform import (
    frustum,
    invert,
    look_at,
    normal_matrix,
    oblique,
    ortho,
    perspective,
    rotate,
    scale,
    translate,
    view_from_vrp,
    viewport,
)

# Per test rather than a loaded profile, which would change every module's settings.
fast = settings(deadline=None, max_examples=60)

coord = st.floats(-100.0, 100.0, allow_nan=False, allow_infinity=False)
vec3 = st.tuples(coord, coord, coord).map(lambda t: np.array(t, dtype=np.float64))
positive = st.floats(1e-3, 1e3)
angle = st.floats(-720.0, 720.0)


def point(p) -> np.ndarray:
    return np.append(np.asarray(p, dtype=np.float64), 1.0)


def direction(d) -> np.ndarray:
    return np.append(np.asarray(d, dtype=np.float64), 0.0)


def sine(a, b) -> float:
    return np.linalg.norm(np.cross(a, b)) / (np.linalg.norm(a) * np.linalg.norm(b))


def close(actual, expected, scale_=1.0, tol=1e-9):
    np.testing.assert_allclose(actual, expected, rtol=0.0, atol=tol * scale_)


def divide(p_clip: np.ndarray) -> np.ndarray:
    return p_clip[:3] / p_clip[3]


# --- view ---------------------------------------------------------------------


def camera(eye, at, up):
    assume(np.linalg.norm(at - eye) > 1e-2 and np.linalg.norm(up) > 1e-2)
    assume(sine(at - eye, up) > 1e-3)


@fast
@given(vec3, vec3, vec3)
def test_look_at_axes_orthonormal_right_handed(eye, at, up):
    camera(eye, at, up)
    eye_from_world = look_at(eye, at, up)
    r = eye_from_world[:3, :3]
    close(r @ r.T, np.eye(3))
    close(np.cross(r[0], r[1]), r[2])  # x cross y = z: right-handed
    np.testing.assert_array_equal(eye_from_world[3], [0.0, 0.0, 0.0, 1.0])


@fast
@given(vec3, vec3, vec3)
def test_look_at_maps_eye_at_and_up(eye, at, up):
    camera(eye, at, up)
    eye_from_world = look_at(eye, at, up)
    size = 1.0 + np.linalg.norm(eye) + np.linalg.norm(at)
    close(eye_from_world @ point(eye), [0, 0, 0, 1], size)
    close(eye_from_world @ point(at), [0, 0, -np.linalg.norm(at - eye), 1], size)
    up_eye = eye_from_world @ direction(up)
    close(up_eye[0], 0.0, np.linalg.norm(up))
    assert up_eye[1] > 0.0
    assert up_eye[3] == 0.0


def course_view(vrp, vpn, vup):
    """The course's V = R T(-VRP), built with nothing from the module under test."""
    n = vpn / np.linalg.norm(vpn)
    c = np.cross(vup, vpn)
    u = c / np.linalg.norm(c)
    v = np.cross(n, u)
    rot = np.eye(4)
    rot[:3, :3] = [u, v, n]
    move = np.eye(4)
    move[:3, 3] = -vrp
    return rot @ move


@fast
@given(vec3, vec3, vec3)
def test_view_from_vrp_is_the_course_formula(vrp, vpn, vup):
    assume(np.linalg.norm(vpn) > 1e-2 and np.linalg.norm(vup) > 1e-2)
    assume(sine(vpn, vup) > 1e-3)
    close(view_from_vrp(vrp, vpn, vup), course_view(vrp, vpn, vup), 1.0 + np.linalg.norm(vrp))


@fast
@given(vec3, vec3, vec3)
def test_look_at_equals_view_from_vrp(eye, at, up):
    camera(eye, at, up)
    # VPN points from the scene toward the viewer.
    close(look_at(eye, at, up), view_from_vrp(eye, eye - at, up), 1.0 + np.linalg.norm(eye))


CUBE = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=np.float64)
R2, R3, R6 = math.sqrt(2), math.sqrt(3), math.sqrt(6)

# The course exercise: the unit cube {0,1}^3 in view coordinates, derived by
# hand.  Rows follow CUBE's order (x, y, z each over 0, 1; z fastest):
# 000, 001, 010, 011, 100, 101, 110, 111.
#
# (a) VRP (1,1,1), VPN (1,1,1), VUP (0,1,0).
#     n = (1,1,1)/sqrt3.  VUP x VPN = (0,1,0)x(1,1,1) = (1*1-0*1, 0*1-0*1, 0*1-1*1)
#     = (1,0,-1), so u = (1,0,-1)/sqrt2.  v = n x u = (1,1,1)x(1,0,-1)/sqrt6
#     = (1*-1-1*0, 1*1-1*-1, 1*0-1*1)/sqrt6 = (-1,2,-1)/sqrt6.
#     With d = P - VRP in {-1,0}^3: x = (dx - dz)/sqrt2,
#     y = (-dx + 2dy - dz)/sqrt6, z = (dx + dy + dz)/sqrt3.
#     e.g. P = 000: d = (-1,-1,-1): x = 0, y = (1-2+1)/sqrt6 = 0, z = -3/sqrt3 = -sqrt3.
#          P = 100: d = (0,-1,-1):  x = 1/sqrt2, y = (0-2+1)/sqrt6 = -1/sqrt6, z = -2/sqrt3.
CUBE_A = np.array([
    [0.0, 0.0, -R3],              # 000
    [-1 / R2, -1 / R6, -2 / R3],  # 001: d = (-1,-1,0)
    [0.0, 2 / R6, -2 / R3],       # 010: d = (-1,0,-1)
    [-1 / R2, 1 / R6, -1 / R3],   # 011: d = (-1,0,0)
    [1 / R2, -1 / R6, -2 / R3],   # 100: d = (0,-1,-1)
    [0.0, -2 / R6, -1 / R3],      # 101: d = (0,-1,0)
    [1 / R2, 1 / R6, -1 / R3],    # 110: d = (0,0,-1)
    [0.0, 0.0, 0.0],              # 111: the VRP itself
])
# (b) VRP (-2,0,0), VPN (-1,0,0), VUP (0,-1,0).
#     n = (-1,0,0).  u = VUP x VPN = (0,-1,0)x(-1,0,0)
#     = ((-1)*0-0*0, 0*(-1)-0*0, 0*0-(-1)(-1)) = (0,0,-1).
#     v = n x u = (-1,0,0)x(0,0,-1) = (0*(-1)-0*0, 0*0-(-1)(-1), 0) = (0,-1,0).
#     (u x v = (0,0,-1)x(0,-1,0) = (-1,0,0) = n: right-handed.)
#     d = P - VRP = (px+2, py, pz): x = -pz, y = -py, z = -(px+2).
CUBE_B = np.array([
    [0, 0, -2], [-1, 0, -2], [0, -1, -2], [-1, -1, -2],
    [0, 0, -3], [-1, 0, -3], [0, -1, -3], [-1, -1, -3],
], dtype=np.float64)
# (c) VRP (0,10,0), VPN (0,1,0), VUP (0,0,1).
#     n = (0,1,0).  u = VUP x VPN = (0,0,1)x(0,1,0) = (0*0-1*1, 1*0-0*0, 0*1-0*0)
#     = (-1,0,0).  v = n x u = (0,1,0)x(-1,0,0) = (1*0-0*0, 0*(-1)-0*0, 0*0-1*(-1))
#     = (0,0,1) = VUP.
#     d = (px, py-10, pz): x = -px, y = pz, z = py - 10.
CUBE_C = np.array([
    [0, 0, -10], [0, 1, -10], [0, 0, -9], [0, 1, -9],
    [-1, 0, -10], [-1, 1, -10], [-1, 0, -9], [-1, 1, -9],
], dtype=np.float64)


@pytest.mark.parametrize("vrp, vpn, vup, expected", [
    ((1, 1, 1), (1, 1, 1), (0, 1, 0), CUBE_A),
    ((-2, 0, 0), (-1, 0, 0), (0, -1, 0), CUBE_B),
    ((0, 10, 0), (0, 1, 0), (0, 0, 1), CUBE_C),
], ids=["a", "b", "c"])
def test_course_exercise_cube_in_view_coordinates(vrp, vpn, vup, expected):
    eye_from_world = view_from_vrp(vrp, vpn, vup)
    cube_h = np.hstack([CUBE, np.ones((8, 1))])
    cube_eye = (eye_from_world @ cube_h.T).T
    close(cube_eye[:, :3], expected, tol=1e-12)
    np.testing.assert_array_equal(cube_eye[:, 3], 1.0)


# --- projection -----------------------------------------------------------------


def gap(a, b, rel=1e-3) -> bool:
    return abs(a - b) > rel * max(abs(a), abs(b), 1e-3)


def volume(draw, near_min):
    l, r, b, t = (draw(st.floats(-100.0, 100.0)) for _ in range(4))
    n = draw(st.floats(near_min, 100.0))
    f = draw(st.floats(near_min, 1e4))
    assume(gap(l, r) and gap(b, t) and gap(n, f))
    return l, r, b, t, n, f


@st.composite
def frustums(draw):
    return volume(draw, 1e-3)


@st.composite
def boxes(draw):
    return volume(draw, -100.0)


def corners(l, r, b, t, zs):
    return [(x, y, z) for x in (l, r) for y in (b, t) for z in zs]


@fast
@given(frustums())
def test_frustum_corners_to_ndc_cube(vol):
    l, r, b, t, n, f = vol
    clip_from_eye = frustum(*vol)
    for z_eye, z_ndc in ((-n, -1.0), (-f, 1.0)):
        k = -z_eye / n  # the far window is the near one scaled out along the rays
        for (x, y, _), (xn, yn) in zip(corners(l * k, r * k, b * k, t * k, [z_eye]),
                                       [(-1, -1), (-1, 1), (1, -1), (1, 1)]):
            close(divide(clip_from_eye @ point((x, y, z_eye))), [xn, yn, z_ndc], tol=1e-8)


@fast
@given(boxes())
def test_ortho_corners_to_ndc_cube(vol):
    l, r, b, t, n, f = vol
    clip_from_eye = ortho(*vol)
    for x, y, z in corners(l, r, b, t, (-n, -f)):
        expected = [-1 if x == l else 1, -1 if y == b else 1, -1 if z == -n else 1]
        p_clip = clip_from_eye @ point((x, y, z))
        assert p_clip[3] == 1.0
        close(p_clip[:3], expected, tol=1e-8)


@fast
@given(st.floats(0.1, 179.9), st.floats(1e-2, 1e2), st.floats(1e-3, 100.0), st.floats(1e-3, 1e4))
def test_perspective_is_a_symmetric_frustum(fovy, aspect, n, f):
    assume(gap(n, f))
    t = n * math.tan(math.radians(fovy) / 2)
    expected = frustum(-t * aspect, t * aspect, -t, t, n, f)
    np.testing.assert_allclose(perspective(fovy, aspect, n, f), expected, rtol=1e-12, atol=1e-300)


def test_perspective_known_matrix():
    # fovy 90: cot(45) = 1; near 1, far 3: (f+n)/(n-f) = -2, 2fn/(n-f) = -3.
    expected = [[0.5, 0, 0, 0], [0, 1, 0, 0], [0, 0, -2, -3], [0, 0, -1, 0]]
    close(perspective(90, 2, 1, 3), expected, tol=1e-15)


# --- oblique --------------------------------------------------------------------


@fast
@given(angle, boxes())
def test_oblique_factor_zero_is_ortho(a, vol):
    np.testing.assert_array_equal(oblique(a, 0.0, *vol), ortho(*vol))


@fast
@given(angle, st.floats(0.0, 10.0), boxes(), vec3, st.floats(0.1, 10.0))
def test_oblique_receding_axis(a, k, vol, p, depth):
    l, r, b, t, n, f = vol
    clip_from_eye = oblique(a, k, *vol)
    # Moving a point `depth` further away along -z moves its image by
    # depth * k along the direction `a`, in eye units.
    step = clip_from_eye @ point(p - [0, 0, depth]) - clip_from_eye @ point(p)
    step_eye = step[:2] * [(r - l) / 2, (t - b) / 2]
    expected = depth * k * np.array([math.cos(math.radians(a)), math.sin(math.radians(a))])
    close(step_eye, expected, 1.0 + depth * k + abs(l) + abs(r) + abs(b) + abs(t))
    # The plane z = 0 is not sheared, and depth is ortho's.
    q = point((p[0], p[1], 0.0))
    close(clip_from_eye @ q, ortho(*vol) @ q, 1.0 + np.linalg.norm(p))
    close(clip_from_eye[2], ortho(*vol)[2], 1.0)


def receding_image(clip_from_eye):
    # The default volume is [-1, 1]^3, so NDC xy are the sheared eye xy.
    return (clip_from_eye @ point((0, 0, -1)) - clip_from_eye @ point((0, 0, 0)))[:2]


def test_cavalier_keeps_receding_lengths():
    image = receding_image(oblique(45, 1))
    close(image, [math.sqrt(0.5), math.sqrt(0.5)], tol=1e-15)
    close(np.linalg.norm(image), 1.0, tol=1e-15)


@pytest.mark.parametrize("a", [45.0, 63.4])
def test_cabinet_halves_receding_lengths(a):
    image = receding_image(oblique(a, 0.5))
    close(np.linalg.norm(image), 0.5, tol=1e-15)
    close(math.degrees(math.atan2(image[1], image[0])), a, tol=1e-12)


# --- modelling --------------------------------------------------------------------


def nonzero(v):
    assume(np.linalg.norm(v) > 1e-2)


@fast
@given(vec3)
def test_translate_inverse_and_forms(v):
    close(translate(v) @ translate(-v), np.eye(4))
    np.testing.assert_array_equal(translate(*v), translate(v))
    np.testing.assert_array_equal(translate(list(v)), translate(tuple(v)))
    close(translate(v) @ point((1, 2, 3)), point(v + [1, 2, 3]), 1.0 + np.linalg.norm(v))


@fast
@given(angle, vec3)
def test_rotate_is_a_rotation_about_its_axis(a, axis):
    nonzero(axis)
    m = rotate(a, *axis)
    np.testing.assert_array_equal(m, rotate(a, axis))
    rot = m[:3, :3]
    close(rot @ rot.T, np.eye(3))
    close(np.linalg.det(rot), 1.0)
    close(rot @ axis, axis, np.linalg.norm(axis))
    close(np.trace(rot), 1 + 2 * math.cos(math.radians(a)))
    close(rotate(a, axis) @ rotate(-a, axis), np.eye(4))
    np.testing.assert_array_equal(m[3], [0, 0, 0, 1])
    np.testing.assert_array_equal(m[:3, 3], 0)


@fast
@given(angle, angle, vec3)
def test_rotations_about_one_axis_add(a, b, axis):
    nonzero(axis)
    close(rotate(a, axis) @ rotate(b, axis), rotate(a + b, axis), tol=1e-8)


def test_rotate_is_counterclockwise():
    close(rotate(90, 0, 0, 1) @ point((1, 0, 0)), point((0, 1, 0)), tol=1e-15)
    close(rotate(90, 1, 0, 0) @ point((0, 1, 0)), point((0, 0, 1)), tol=1e-15)
    close(rotate(90, 0, 5, 0) @ point((0, 0, 1)), point((1, 0, 0)), tol=1e-15)


def test_scale():
    np.testing.assert_array_equal(scale(2, 3, 4) @ point((1, 1, 1)), [2, 3, 4, 1])
    np.testing.assert_array_equal(scale((2, 3, 4)), scale(2, 3, 4))


@st.composite
def invertible_3x3(draw):
    m = np.array(draw(st.lists(st.floats(-10.0, 10.0), min_size=9, max_size=9))).reshape(3, 3)
    assume(np.linalg.cond(m) < 1e4)
    return m


@fast
@given(invertible_3x3(), vec3, vec3, vec3)
def test_normal_matrix_keeps_normals_perpendicular(linear, offset, n, d):
    eye_from_object = translate(offset)
    eye_from_object[:3, :3] = linear
    nonzero(n)
    tangent = np.cross(n, d)  # any vector perpendicular to n
    nonzero(tangent)
    n_eye = normal_matrix(eye_from_object) @ n
    t_eye = (eye_from_object @ direction(tangent))[:3]
    close(n_eye @ t_eye, 0.0, np.linalg.norm(n_eye) * np.linalg.norm(t_eye))
    np.testing.assert_array_equal(normal_matrix(linear), normal_matrix(eye_from_object))


def test_normal_matrix_of_tiny_and_huge_scales():
    # Invertible however small: the singularity test is on unit columns.
    close(normal_matrix(scale(1e-200, 1e-200, 1e-200)), np.eye(3) * 1e200, 1e200, tol=1e-15)
    close(normal_matrix(scale(1e100, 1, 1e-100)), np.diag([1e-100, 1, 1e100]), 1e100, tol=1e-15)


@fast
@given(angle, vec3, vec3)
def test_normal_matrix_of_a_rigid_motion_is_its_rotation(a, axis, offset):
    nonzero(axis)
    eye_from_object = translate(offset) @ rotate(a, axis)
    close(normal_matrix(eye_from_object), eye_from_object[:3, :3])


@fast
@given(angle, vec3, vec3)
def test_invert_rigid_motion(a, axis, offset):
    nonzero(axis)
    world_from_object = translate(offset) @ rotate(a, axis)
    close(invert(world_from_object) @ world_from_object, np.eye(4), 1.0 + np.linalg.norm(offset))


# --- viewport ---------------------------------------------------------------------


@fast
@given(st.integers(-100, 100), st.integers(-100, 100), st.integers(1, 4096),
       st.integers(1, 4096), st.floats(-1.0, 2.0), st.floats(-1.0, 2.0))
def test_viewport_maps_ndc_cube_to_window(x, y, w, h, near, far):
    window_from_ndc = viewport(x, y, w, h, near, far)
    zn, zf = np.clip([near, far], 0.0, 1.0)  # glDepthRange clamps
    for xn, yn, z in corners(-1, 1, -1, 1, (-1, 1)):
        expected = [x if xn < 0 else x + w, y if yn < 0 else y + h, zn if z < 0 else zf, 1]
        close(window_from_ndc @ point((xn, yn, z)), expected, 1.0 + w + h + abs(x) + abs(y))
    # NDC (0, 0) is the centre of the viewport; pixels are between integers.
    close((window_from_ndc @ point((0, 0, 0)))[:2], [x + w / 2, y + h / 2], tol=1e-12)


def test_viewport_reversed_depth_range():
    window_from_ndc = viewport(0, 0, 4, 4, 1.0, 0.0)
    assert (window_from_ndc @ point((0, 0, -1)))[2] == 1.0
    assert (window_from_ndc @ point((0, 0, 1)))[2] == 0.0


# --- validation -------------------------------------------------------------------

NAN, INF = float("nan"), float("inf")
E, A, U = (0, 0, 5), (0, 0, 0), (0, 1, 0)

BAD_VALUES = [
    ("up parallel", lambda: look_at(E, A, (0, 0, 3)), "up"),
    ("up zero", lambda: look_at(E, A, (0, 0, 0)), "up"),
    ("eye == at", lambda: look_at(A, A, U), "eye and at"),
    ("eye nan", lambda: look_at((NAN, 0, 0), A, U), "eye"),
    ("at inf", lambda: look_at(E, (0, INF, 0), U), "at"),
    ("eye - at overflows", lambda: look_at((1e308, 0, 0), (-1e308, 0, 0), U), "at - eye"),
    ("eye 2 long", lambda: look_at((0, 0), A, U), "eye"),
    ("at 4 long", lambda: look_at(E, (0, 0, 0, 1), U), "at"),
    ("up ragged", lambda: look_at(E, A, [0, [1, 2], 0]), "up"),
    ("vpn zero", lambda: view_from_vrp(A, (0, 0, 0), U), "vpn"),
    ("vup zero", lambda: view_from_vrp(A, E, (0, 0, 0)), "vup"),
    ("vup parallel", lambda: view_from_vrp(A, (1, 1, 1), (-2, -2, -2)), "vup"),
    ("vrp huge", lambda: view_from_vrp((1.7e308,) * 3, (1, 1, 1), U), "view_from_vrp"),
    ("vrp nan", lambda: view_from_vrp((0, 0, NAN), E, U), "vrp"),
    ("frustum near 0", lambda: frustum(-1, 1, -1, 1, 0, 10), "near"),
    ("frustum near < 0", lambda: frustum(-1, 1, -1, 1, -1, 10), "near"),
    ("frustum far < 0", lambda: frustum(-1, 1, -1, 1, 1, -10), "far"),
    ("frustum near == far", lambda: frustum(-1, 1, -1, 1, 2, 2), "near and far"),
    ("frustum left == right", lambda: frustum(1, 1, -1, 1, 1, 2), "left and right"),
    ("frustum bottom == top", lambda: frustum(-1, 1, 3, 3, 1, 2), "bottom and top"),
    ("frustum top inf", lambda: frustum(-1, 1, -1, INF, 1, 2), "top"),
    ("frustum too thin", lambda: frustum(0, 5e-324, -1, 1, 1, 2), "frustum"),
    ("ortho left == right", lambda: ortho(2, 2, -1, 1, -1, 1), "left and right"),
    ("ortho bottom == top", lambda: ortho(-1, 1, 0, 0, -1, 1), "bottom and top"),
    ("ortho near == far", lambda: ortho(-1, 1, -1, 1, -1, -1), "near and far"),
    ("ortho right nan", lambda: ortho(-1, NAN, -1, 1, -1, 1), "right"),
    ("fovy 0", lambda: perspective(0, 1, 1, 2), "fovy"),
    ("fovy 180", lambda: perspective(180, 1, 1, 2), "fovy"),
    ("fovy subnormal", lambda: perspective(5e-324, 1, 1, 2), "fovy"),
    ("fovy negative", lambda: perspective(-30, 1, 1, 2), "fovy"),
    ("aspect 0", lambda: perspective(60, 0, 1, 2), "aspect"),
    ("aspect negative", lambda: perspective(60, -1, 1, 2), "aspect"),
    ("perspective near 0", lambda: perspective(60, 1, 0, 2), "near"),
    ("perspective far < 0", lambda: perspective(60, 1, 1, -2), "far"),
    ("perspective near == far", lambda: perspective(60, 1, 2, 2), "near and far"),
    ("perspective far inf", lambda: perspective(60, 1, 1, INF), "far"),
    ("oblique angle nan", lambda: oblique(NAN, 1), "angle"),
    ("oblique factor < 0", lambda: oblique(45, -1), "factor"),
    ("oblique near == far", lambda: oblique(45, 1, near=1, far=1), "near and far"),
    ("rotate zero axis", lambda: rotate(30, 0, 0, 0), "axis"),
    ("rotate angle inf", lambda: rotate(INF, 0, 0, 1), "angle"),
    ("rotate axis nan", lambda: rotate(30, (0, NAN, 1)), "axis"),
    ("translate nan", lambda: translate(0, NAN, 0), "translate"),
    ("translate 2 long", lambda: translate((1, 2)), "translate"),
    ("scale inf", lambda: scale((1, 1, INF)), "scale"),
    ("viewport width 0", lambda: viewport(0, 0, 0, 10), "width"),
    ("viewport height < 0", lambda: viewport(0, 0, 10, -1), "height"),
    ("viewport x nan", lambda: viewport(NAN, 0, 10, 10), "x must"),
    ("viewport overflows", lambda: viewport(1.7e308, 0, 1.7e308, 1), "viewport"),
    ("viewport far nan", lambda: viewport(0, 0, 10, 10, 0, NAN), "far"),
    ("normal singular", lambda: normal_matrix(scale(1, 0, 1)), "singular"),
    ("normal rank 2", lambda: normal_matrix([[1, 0, 0.3], [0, 1, 0.7], [0.1, 0.2, 0.17]]),
     "singular"),
    ("normal too small", lambda: normal_matrix(scale(1e-310, 1, 1)), "eye_from_object"),
    ("normal shape", lambda: normal_matrix(np.eye(2)), "eye_from_object"),
    ("normal nan", lambda: normal_matrix(np.full((4, 4), NAN)), "eye_from_object"),
    ("invert singular", lambda: invert(np.zeros((4, 4))), "singular"),
    ("invert shape", lambda: invert(np.eye(3)), "m must"),
]

BAD_TYPES = [
    ("eye str", lambda: look_at("abc", A, U), "eye"),
    ("at None", lambda: look_at(E, None, U), "at"),
    ("up strings", lambda: look_at(E, A, ["0", "1", "0"]), "up"),
    ("vpn complex", lambda: view_from_vrp(A, (1j, 0, 1), U), "vpn"),
    ("near str", lambda: frustum(-1, 1, -1, 1, "1", 2), "near"),
    ("left None", lambda: ortho(None, 1, -1, 1, -1, 1), "left"),
    ("fovy bool", lambda: perspective(True, 1, 1, 2), "fovy"),
    ("factor str", lambda: oblique(45, "half"), "factor"),
    ("rotate axis str", lambda: rotate(30, "x", "y", "z"), "axis"),
    ("rotate angle None", lambda: rotate(None, 0, 0, 1), "angle"),
    ("translate two args", lambda: translate(1, 2), "translate"),
    ("scale object", lambda: scale(object(), 1, 1), "scale"),
    ("viewport width str", lambda: viewport(0, 0, "10", 10), "width"),
    ("normal str", lambda: normal_matrix("eye"), "eye_from_object"),
]


@pytest.mark.parametrize("call, name", [c[1:] for c in BAD_VALUES], ids=[c[0] for c in BAD_VALUES])
def test_bad_values_raise_value_error(call, name):
    with pytest.raises(ValueError, match=name):
        call()


@pytest.mark.parametrize("call, name", [c[1:] for c in BAD_TYPES], ids=[c[0] for c in BAD_TYPES])
def test_bad_types_raise_type_error(call, name):
    with pytest.raises(TypeError, match=name):
        call()


def test_results_are_fresh_float64():
    for m in (look_at(E, A, U), frustum(-1, 1, -1, 1, 1, 2), ortho(-1, 1, -1, 1, -1, 1),
              perspective(60, 1, 1, 2), oblique(45, 1), translate(1, 2, 3), rotate(30, 0, 0, 1),
              scale(1, 2, 3), viewport(0, 0, 8, 8)):
        assert m.shape == (4, 4) and m.dtype == np.float64 and m.flags.c_contiguous
    assert normal_matrix(np.eye(4)).shape == (3, 3)


# --- against Mesa -------------------------------------------------------------------


@pytest.fixture(scope="module")
def gl(tmp_path_factory):
    """A current OSMesa context, or a skip when Mesa or PyOpenGL is missing."""
    import sys

    if "OpenGL" in sys.modules and os.environ.get("PYOPENGL_PLATFORM") != "osmesa":
        pytest.skip("OpenGL was imported for another platform in this process")
    os.environ["PYOPENGL_PLATFORM"] = "osmesa"
    os.environ.setdefault("MESA_SHADER_CACHE_DIR", str(tmp_path_factory.mktemp("mesa-cache")))
    try:
        from OpenGL import GL, GLU, osmesa

        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
        buf = np.zeros((4, 4, 4), np.uint8)
        if not ctx or not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, 4, 4):
            pytest.skip("no OSMesa context")
    except Exception as e:  # ImportError, missing libOSMesa, ...
        pytest.skip(f"Mesa unavailable: {e}")
    yield GL, GLU
    osmesa.OSMesaDestroyContext(ctx)


def mesa_matrix(gl, build):
    GL, GLU = gl
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    build(GL, GLU)
    # GL hands back column-major memory: transpose to act on column vectors.
    return np.array(GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX), dtype=np.float64).reshape(4, 4).T


@pytest.mark.mesa
def test_matches_mesa(gl):
    cases = [
        (frustum(-1, 2, -3, 4, 0.5, 10), lambda GL, GLU: GL.glFrustum(-1, 2, -3, 4, 0.5, 10)),
        (ortho(-1, 3, -2, 5, -4, 7), lambda GL, GLU: GL.glOrtho(-1, 3, -2, 5, -4, 7)),
        (perspective(50, 1.5, 0.1, 100), lambda GL, GLU: GLU.gluPerspective(50, 1.5, 0.1, 100)),
        (look_at((1, 2, 3), (-4, 0.5, 1), (0.2, 1, 0.1)),
         lambda GL, GLU: GLU.gluLookAt(1, 2, 3, -4, 0.5, 1, 0.2, 1, 0.1)),
        (rotate(37, 1, -2, 3), lambda GL, GLU: GL.glRotated(37, 1, -2, 3)),
        (translate(1, -2, 3) @ scale(2, 0.5, -1),
         lambda GL, GLU: (GL.glTranslated(1, -2, 3), GL.glScaled(2, 0.5, -1))),
    ]
    for ours, build in cases:
        theirs = mesa_matrix(gl, build)
        # Mesa keeps float32: relative 1e-6 of the matrix's size.
        close(theirs, ours, np.max(np.abs(ours)), tol=1e-6)
