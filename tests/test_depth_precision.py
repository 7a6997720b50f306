"""Depth precision: the reversed mapping's gain, the default mapping unchanged, measurement against its bound.

``bench/depth_precision.py`` measures the smallest separation of two
camera-facing planes that the depth test resolves; these tests hold the
mapping to its formula and the measurement to the bound derived from float32
spacing (see docs/accuracy.md).
"""

import numpy as np
import pytest

import raster
from bench import depth_precision as dp
from raster import shapes, transform

NEAR, FAR = 1e-3, 1e6  # near/far = 1e-9


def test_reversed_z_resolves_what_the_default_mapping_cannot():
    # At 1000 units with near 1e-3 the default float32 step is about 60 units (bound_float32);
    # reversed, about 1e-4.  A separation of 1 unit (0.1 %) is inside one step of the default.
    d, delta = 1000.0, 1.0
    assert dp.bound_float32(d, NEAR, FAR) > 10 * delta
    assert dp.bound_float32(d, NEAR, FAR, reversed_z=True) < delta / 1000
    assert not dp.resolved(d, delta, NEAR, FAR)
    assert dp.resolved(d, delta, NEAR, FAR, reversed_z=True)


def _plane_depth(d, reversed_z=None):
    kw = {} if reversed_z is None else dict(reversed_z=reversed_z)
    cam = raster.Camera(np.eye(4), transform.perspective(dp.FOVY, 1.0, NEAR, FAR))
    return raster.render(dp._plane(d, dp.GREEN), cam, 4, 4, **kw).depth


@pytest.mark.parametrize("d", [2e-3, 0.37, 10.0, 1234.5, 9e5])
def test_stored_depth_is_the_mapping_rounded_to_float32(d):
    """Default: GL's window depth; reversed: one minus it; each within one float32 step.

    Reversed, the float64 evaluation's rounding (dp.FLOAT64_FLOOR) adds to
    the step where float32's is finer (d = 9e5: 1e-16 against 7e-18).
    """
    for reversed_z in (False, True):
        stored = _plane_depth(d, reversed_z).astype(np.float64)
        exact = dp.window_depth(d, NEAR, FAR, reversed_z)
        step = dp.float32_spacing(exact) + (dp.FLOAT64_FLOOR if reversed_z else 0.0)
        assert np.all(np.abs(stored - exact) <= step), (reversed_z, stored[0, 0], exact)


def _lit_scene():
    pos, tris, nrm = shapes.torus(1.0, 0.35, 48, 24)
    torus = raster.Mesh(pos, tris, normals=nrm, material=raster.Material(diffuse=(0.8, 0.5, 0.2, 1.0)))
    cpos, ctris, cnrm = shapes.cube(0.9, (0.3, 0.2, 0.0))
    cube = raster.Mesh(cpos, ctris, normals=cnrm, material=raster.Material(diffuse=(0.2, 0.3, 0.9, 1.0)))
    scene = raster.Scene([torus, cube], lights=[raster.Light(position=(2, 3, 4, 1))])
    cam = raster.Camera(transform.look_at((0, 1.5, 3.5), (0, 0, 0), (0, 1, 0)),
                        transform.perspective(45, 4 / 3, 0.5, 20))
    return scene, cam


def test_default_path_unchanged_and_reversed_keeps_the_picture():
    scene, cam = _lit_scene()
    default = raster.render(scene, cam, 96, 72)
    explicit = raster.render(scene, cam, 96, 72, reversed_z=False)
    assert np.array_equal(default.color, explicit.color) and np.array_equal(default.depth, explicit.depth)
    assert default.depth.max() == 1.0  # cleared to GL's default

    rev = raster.render(scene, cam, 96, 72, reversed_z=True)
    covered = default.depth < 1.0
    assert covered.mean() > 0.2
    assert np.array_equal(rev.depth[~covered], np.zeros((~covered).sum(), np.float32))
    assert np.allclose(rev.depth[covered], 1.0 - default.depth[covered], atol=1e-6)
    # The same surfaces win: colours equal except where two surfaces are within a float32 step.
    assert (np.abs(rev.color.astype(int) - default.color).max(axis=2) > 0).sum() <= 3


def test_reversed_z_with_supersampling():
    scene, cam = _lit_scene()
    default = raster.render(scene, cam, 48, 36, samples=4, antialias="ssaa")
    rev = raster.render(scene, cam, 48, 36, samples=4, antialias="ssaa", reversed_z=True)
    covered = default.depth < 1.0
    assert np.allclose(rev.depth[covered], 1.0 - default.depth[covered], atol=1e-6)
    assert np.all(rev.depth[~covered] == 0.0)
    assert (np.abs(rev.color.astype(int) - default.color).max(axis=2) > 1).sum() <= 3


def test_reversed_z_keeps_the_id_outputs():
    scene, cam = _lit_scene()
    names = ("object_id", "triangle_id", "linear_depth")
    default = raster.render(scene, cam, 48, 36, outputs=names)
    rev = raster.render(scene, cam, 48, 36, outputs=names, reversed_z=True)
    assert (default.object_id >= 0).mean() > 0.2 and set(np.unique(default.object_id)) == {-1, 0, 1}
    for name in names:
        assert np.array_equal(getattr(rev, name), getattr(default, name)), name


def test_reversed_z_is_checked():
    scene, cam = _lit_scene()
    with pytest.raises(TypeError, match="reversed_z"):
        raster.render(scene, cam, 8, 8, reversed_z="yes")
    with pytest.raises(ValueError, match="depth_func"):
        raster.render(scene, cam, 8, 8, depth_func="bigger", reversed_z=True)


@pytest.mark.parametrize("reversed_z", [False, True])
@pytest.mark.parametrize("d", [0.01, 1.0, 100.0])
def test_measured_separation_is_within_a_factor_of_the_float32_bound(d, reversed_z):
    """The worst separation over probe positions against float32 spacing / slope.

    It cannot exceed the bound by more than the bisection's 1 % unless
    depth loses precision before float32 storage; it falls below the bound by
    at most 2 where the value sits just under a power of two (the step below
    is half the step above) and by a quarter for probes that miss the worst
    position within a step: a factor of 3 covers both.
    """
    bound = float(dp.bound_float32(d, NEAR, FAR, reversed_z))
    assert bound < 0.01 * d  # the linearised bound holds
    measured = dp.worst_separation(d, NEAR, FAR, reversed_z)
    assert bound / 3 <= measured <= 1.1 * bound, (measured, bound)


def test_reversed_gain_grows_with_distance():
    gains = [dp.worst_separation(d, NEAR, FAR) / dp.worst_separation(d, NEAR, FAR, True) for d in (0.01, 1.0, 100.0)]
    assert gains[0] > 4 and gains[1] > 100 and gains[2] > 10_000, gains


def _gl_planes(gl, d, delta, reversed_z):
    """raster.gl: the plane at d (green), then one at d + delta (red), LEQUAL or, reversed, GEQUAL."""
    gl.glViewport(0, 0, 4, 4)
    gl.glClearDepth(0.0 if reversed_z else 1.0)
    gl.glDepthRange(1.0, 0.0) if reversed_z else gl.glDepthRange(0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_GEQUAL if reversed_z else gl.GL_LEQUAL)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(dp.FOVY, 1.0, NEAR, FAR)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    for z, rgb in ((d, (0, 1, 0)), (d + delta, (1, 0, 0))):
        h = 2.0 * z * np.tan(np.radians(dp.FOVY) / 2.0)
        gl.glColor3f(*rgb)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((-h, -h), (h, -h), (h, h), (-h, -h), (h, h), (-h, h)):
            gl.glVertex3d(x, y, -z)
        gl.glEnd()
    img = np.frombuffer(gl.glReadPixels(0, 0, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8).reshape(4, 4, 4)
    return bool(np.all(img[..., 1] == 255) and np.all(img[..., 0] == 0))


def test_raster_gl_gets_the_same_gain_from_gl_depth_range():
    """glDepthRange(1, 0) + glClearDepth(0) + GL_GEQUAL is reversed_z in GL's own names."""
    import raster.gl as gl

    with gl.Context(4, 4):
        assert not _gl_planes(gl, 1000.0, 1.0, reversed_z=False)
        assert _gl_planes(gl, 1000.0, 1.0, reversed_z=True)
