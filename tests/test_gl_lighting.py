"""raster.gl's lighting through the GL names: state, errors, batching, and Mesa's pictures.

(1) State and errors, no pixels: GL's defaults, what glGetLight/glGetMaterial
    read back (lights in eye space, colour material tracking), the errors GL
    and Mesa record, integer conversions, and what reaches the pipeline
    (``drawn`` records ``raster.pipeline.draw``).  Values said to be "as on
    Mesa" were observed with Mesa 22.3 (llvmpipe) through PyOpenGL 3.1.10.
(2) Conformance: each scene of tests/gl_lighting_scenes.py drawn by raster.gl
    and by Mesa's llvmpipe, compared within ``LIT_GL``.  Every case has a
    *control*: the same scene with the feature under test changed, which
    raster must draw visibly differently from Mesa's picture of the case, so
    a scene that does not exercise its feature cannot pass.
(3) Batching with lighting: the picture is the one drawing every object at
    once gives, with far fewer pipeline calls.
(4) The Phong extension (``glShadeModel(GL_PHONG_RASTER)``), which Mesa does
    not have: close to Gouraud on a fine mesh, different on a coarse one.

tests/test_lighting.py holds the pipeline-level lighting tests (the lighting
model itself, analytically and against Mesa); these do not repeat them.

``python tests/test_gl_lighting.py`` prints, for every case, llvmpipe against
softpipe and raster against llvmpipe (the measurement behind ``LIT_GL``).
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
if __name__ == "__main__":  # run as a script: make raster and the test helpers importable
    sys.path[:0] = [str(HERE.parent), str(HERE)]

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import gl_lighting_scenes as S  # noqa: E402
import imagecmp  # noqa: E402
import raster.gl as gl  # noqa: E402

W, H = 200, 160

# llvmpipe against softpipe over CASES at 200x160 (``python tests/test_gl_lighting.py``
# prints the table): interiors agree within 1 LSB, and at most 3 edge pixels of
# flat-shaded triangles differ by more, 1 of them not explained by a one-pixel shift.
# That is within tests/test_lighting.py's LIT (measured the same way on its scenes),
# which is the bound used here too.  Raster against llvmpipe: within 1 LSB everywhere.
LIT_GL = imagecmp.Tolerance(lsb=1, max_bad_pixels=6, shift=True, max_unexplained=1)

# A control counts as visibly different from Mesa's picture with at least this many bad pixels.
CONTROL_MIN_BAD = 20


def render_raster(scene, args=(), w=W, h=H):
    with gl.Context(w, h) as ctx:
        scene(gl, gl, w, h, *args)
        return ctx.read_color(), ctx.pipeline_draws


def mesa_image(scene, args=(), w=W, h=H, driver="llvmpipe"):
    from raster.gl import mesa

    return mesa.render(scene, w, h, driver=driver, args=args).color


# ---------------------------------------------------------------------------
# (1) State and errors


# The ``ctx`` and ``drawn`` fixtures are in tests/conftest.py.


def _triangle(normals=None):
    gl.glBegin(gl.GL_TRIANGLES)
    for i, v in enumerate([(0, 0, 0), (1, 0, 0), (0, 1, 0)]):
        if normals is not None:
            gl.glNormal3f(*normals[i])
        gl.glVertex3f(*v)
    gl.glEnd()


def test_light_defaults_are_gls(ctx):
    for i in range(8):
        L = gl.GL_LIGHT0 + i
        white = [1, 1, 1, 1] if i == 0 else [0, 0, 0, 1]
        assert gl.glGetLightfv(L, gl.GL_AMBIENT).tolist() == [0, 0, 0, 1]
        assert gl.glGetLightfv(L, gl.GL_DIFFUSE).tolist() == white
        assert gl.glGetLightfv(L, gl.GL_SPECULAR).tolist() == white
        assert gl.glGetLightfv(L, gl.GL_POSITION).tolist() == [0, 0, 1, 0]
        assert gl.glGetLightfv(L, gl.GL_SPOT_DIRECTION).tolist() == [0, 0, -1]
        assert gl.glGetLightfv(L, gl.GL_SPOT_EXPONENT) == 0 and gl.glGetLightfv(L, gl.GL_SPOT_CUTOFF) == 180
        assert [gl.glGetLightfv(L, p) for p in (gl.GL_CONSTANT_ATTENUATION, gl.GL_LINEAR_ATTENUATION,
                                                 gl.GL_QUADRATIC_ATTENUATION)] == [1, 0, 0]
        assert gl.glIsEnabled(L) == 0
    for face in (gl.GL_FRONT, gl.GL_BACK):
        np.testing.assert_allclose(gl.glGetMaterialfv(face, gl.GL_AMBIENT), [0.2, 0.2, 0.2, 1], rtol=1e-7)
        np.testing.assert_allclose(gl.glGetMaterialfv(face, gl.GL_DIFFUSE), [0.8, 0.8, 0.8, 1], rtol=1e-7)
        assert gl.glGetMaterialfv(face, gl.GL_SPECULAR).tolist() == [0, 0, 0, 1]
        assert gl.glGetMaterialfv(face, gl.GL_EMISSION).tolist() == [0, 0, 0, 1]
        assert gl.glGetMaterialfv(face, gl.GL_SHININESS) == 0
        assert gl.glGetMaterialfv(face, gl.GL_COLOR_INDEXES).tolist() == [0, 1, 1]
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT), [0.2, 0.2, 0.2, 1], rtol=1e-7)
    assert gl.glGetIntegerv(gl.GL_LIGHT_MODEL_LOCAL_VIEWER) == 0
    assert gl.glGetIntegerv(gl.GL_LIGHT_MODEL_TWO_SIDE) == 0
    assert gl.glGetIntegerv(gl.GL_LIGHT_MODEL_COLOR_CONTROL) == gl.GL_SINGLE_COLOR
    assert gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_FACE) == gl.GL_FRONT_AND_BACK
    assert gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_PARAMETER) == gl.GL_AMBIENT_AND_DIFFUSE
    assert gl.glGetIntegerv(gl.GL_MAX_LIGHTS) == 8
    assert gl.glGetFloatv(gl.GL_CURRENT_NORMAL).tolist() == [0, 0, 1]
    assert gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_TYPE) == gl.GL_FLOAT
    for cap in (gl.GL_LIGHTING, gl.GL_COLOR_MATERIAL, gl.GL_NORMALIZE, gl.GL_RESCALE_NORMAL):
        assert gl.glIsEnabled(cap) == 0
    # Mesa's integer reading of 0.2 (stored as float32): 429496735, not 429496729.
    assert gl.glGetIntegerv(gl.GL_LIGHT_MODEL_AMBIENT).tolist() == [429496735] * 3 + [2147483647]
    assert gl.glGetMaterialiv(gl.GL_FRONT, gl.GL_AMBIENT).tolist() == [429496735] * 3 + [2147483647]


def test_query_types_are_pyopengls(ctx):
    assert type(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT)) is np.float32
    assert type(gl.glGetLightiv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF)) is np.int32
    assert type(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS)) is np.float32
    p = gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_POSITION)
    assert p.dtype == np.float32 and p.shape == (4,)
    m = gl.glGetMaterialiv(gl.GL_FRONT, gl.GL_AMBIENT)
    assert m.dtype == np.int32 and m.shape == (4,)
    n = gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    assert n.dtype == np.float32 and n.shape == (3,)


def test_positions_and_spot_directions_go_to_eye_space_when_set(ctx):
    gl.glTranslatef(1, 2, 3)
    gl.glScalef(2, 2, 2)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, [1, 1, 1, 1])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, [1, 0, 0])
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_POSITION, [1, 0, 0, 0])  # a direction: no translation
    assert gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_POSITION).tolist() == [3, 4, 5, 1]  # as on Mesa
    assert gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION).tolist() == [2, 0, 0]  # upper 3x3, as on Mesa
    assert gl.glGetLightfv(gl.GL_LIGHT2, gl.GL_POSITION).tolist() == [2, 0, 0, 0]
    gl.glLoadIdentity()  # a later modelview does not move a light
    assert gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_POSITION).tolist() == [3, 4, 5, 1]
    # The modelview is used whatever the matrix mode.
    gl.glRotatef(90, 0, 0, 1)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLightfv(gl.GL_LIGHT3, gl.GL_POSITION, [1, 0, 0, 1])
    np.testing.assert_allclose(gl.glGetLightfv(gl.GL_LIGHT3, gl.GL_POSITION), [0, 1, 0, 1], atol=1e-7)


def test_light_parameters_and_their_integer_forms(ctx):
    L = gl.GL_LIGHT0
    gl.glLighti(L, gl.GL_SPOT_CUTOFF, 45)
    assert gl.glGetLightfv(L, gl.GL_SPOT_CUTOFF) == 45
    gl.glLightiv(L, gl.GL_AMBIENT, [2147483647, 0, 0, 2147483647])
    # GL's signed mapping (2c + 1) / (2^32 - 1): 0 is not quite 0 (as on Mesa).
    np.testing.assert_allclose(gl.glGetLightfv(L, gl.GL_AMBIENT), [1, 2.3283064e-10, 2.3283064e-10, 1], rtol=1e-6)
    assert gl.glGetLightiv(L, gl.GL_AMBIENT).tolist() == [2147483647, 0, 0, 2147483647]
    gl.glLightiv(L, gl.GL_POSITION, [1, 2, 3, 0])  # positions are not mapped
    assert gl.glGetLightfv(L, gl.GL_POSITION).tolist() == [1, 2, 3, 0]
    # glGetLightiv truncates positions, directions and spot values (as on Mesa).
    gl.glLightfv(L, gl.GL_POSITION, [1.6, -1.6, 2.5, 1])
    gl.glLightf(L, gl.GL_SPOT_CUTOFF, 45.7)
    gl.glLightf(L, gl.GL_SPOT_EXPONENT, 2.5)
    gl.glLightfv(L, gl.GL_SPOT_DIRECTION, [0.6, -0.6, 2.5])
    assert gl.glGetLightiv(L, gl.GL_POSITION).tolist() == [1, -1, 2, 1]
    assert gl.glGetLightiv(L, gl.GL_SPOT_CUTOFF) == 45 and gl.glGetLightiv(L, gl.GL_SPOT_EXPONENT) == 2
    assert gl.glGetLightiv(L, gl.GL_SPOT_DIRECTION).tolist() == [0, 0, 2]
    # A scalar call of a vector parameter, or too few values, pads with 0 as Mesa does.
    gl.glLightf(L, gl.GL_DIFFUSE, 0.5)
    assert gl.glGetLightfv(L, gl.GL_DIFFUSE).tolist() == [0.5, 0, 0, 0]
    gl.glLightfv(L, gl.GL_SPECULAR, [0.25, 0.5, 0.75])
    assert gl.glGetLightfv(L, gl.GL_SPECULAR).tolist() == [0.25, 0.5, 0.75, 0]
    gl.glLight(L, gl.GL_LINEAR_ATTENUATION, [0.5])  # PyOpenGL's alias of glLightfv
    assert gl.glGetLightfv(L, gl.GL_LINEAR_ATTENUATION) == 0.5
    # The f calls round to float32.
    gl.glLightf(L, gl.GL_QUADRATIC_ATTENUATION, 0.1)
    assert gl.glGetLightfv(L, gl.GL_QUADRATIC_ATTENUATION) == np.float32(0.1)


def test_light_model_and_colour_material_parameters(ctx):
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    assert gl.glGetIntegerv(gl.GL_LIGHT_MODEL_COLOR_CONTROL) == gl.GL_SEPARATE_SPECULAR_COLOR
    gl.glLightModelf(gl.GL_LIGHT_MODEL_COLOR_CONTROL, float(gl.GL_SINGLE_COLOR))
    assert gl.glGetIntegerv(gl.GL_LIGHT_MODEL_COLOR_CONTROL) == gl.GL_SINGLE_COLOR
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 5)  # any non-zero is true
    assert gl.glGetIntegerv(gl.GL_LIGHT_MODEL_LOCAL_VIEWER) == 1
    gl.glLightModelf(gl.GL_LIGHT_MODEL_TWO_SIDE, 0.5)
    assert gl.glGetBooleanv(gl.GL_LIGHT_MODEL_TWO_SIDE) == 1
    gl.glLightModeliv(gl.GL_LIGHT_MODEL_AMBIENT, [2147483647, 0, 0, 0])
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT), [1, 2.3283064e-10, 2.3283064e-10, 2.3283064e-10],
                               rtol=1e-6)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.1, 0.2, 0.3])  # padded with 0, as Mesa reads it
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT), [0.1, 0.2, 0.3, 0], rtol=1e-7)
    gl.glColorMaterial(gl.GL_BACK, gl.GL_SPECULAR)
    assert gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_FACE) == gl.GL_BACK
    assert gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_PARAMETER) == gl.GL_SPECULAR


def test_material_parameters(ctx):
    gl.glMaterial(gl.GL_FRONT, gl.GL_SHININESS, 5.0)  # PyOpenGL's dispatcher
    gl.glMaterial(gl.GL_FRONT, gl.GL_DIFFUSE, (0.1, 0.2, 0.3, 1.0))
    np.testing.assert_allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE), [0.1, 0.2, 0.3, 1], rtol=1e-7)
    assert gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS) == 5
    assert gl.glGetMaterialfv(gl.GL_BACK, gl.GL_SHININESS) == 0
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.4, 0.5, 0.6, 0.7))
    for face in (gl.GL_FRONT, gl.GL_BACK):
        for pname in (gl.GL_AMBIENT, gl.GL_DIFFUSE):
            np.testing.assert_allclose(gl.glGetMaterialfv(face, pname), [0.4, 0.5, 0.6, 0.7], rtol=1e-7)
    gl.glMateriali(gl.GL_BACK, gl.GL_SHININESS, 7)
    assert gl.glGetMaterialfv(gl.GL_BACK, gl.GL_SHININESS) == 7
    gl.glMaterialiv(gl.GL_BACK, gl.GL_EMISSION, [2147483647, 0, -2147483647, 2147483647])
    np.testing.assert_allclose(gl.glGetMaterialfv(gl.GL_BACK, gl.GL_EMISSION), [1, 2.3283064e-10, -1, 1], rtol=1e-6)
    # glGetMaterialiv rounds the shininess (as on Mesa).
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 2.5)
    assert gl.glGetMaterialiv(gl.GL_FRONT, gl.GL_SHININESS) == 3
    gl.glMaterialf(gl.GL_FRONT, gl.GL_AMBIENT, 0.5)  # padded, as on Mesa
    assert gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT).tolist() == [0.5, 0, 0, 0]
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_COLOR_INDEXES, (1, 2, 3))  # kept, no effect in RGBA
    assert gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_COLOR_INDEXES).tolist() == [1, 2, 3]


def test_colour_material_tracks_the_current_colour_into_the_material(ctx):
    """What glGetMaterial reads, as on Mesa: GL_COLOR_MATERIAL copies the current colour in at
    glEnable, at each glColor, and at glColorMaterial; glMaterial of a tracked colour is ignored."""
    get = gl.glGetMaterialfv
    gl.glColor4f(0.1, 0.2, 0.3, 0.4)
    np.testing.assert_allclose(get(gl.GL_FRONT, gl.GL_DIFFUSE), [0.8, 0.8, 0.8, 1], rtol=1e-7)  # not yet
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    for face in (gl.GL_FRONT, gl.GL_BACK):  # GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE by default
        for pname in (gl.GL_AMBIENT, gl.GL_DIFFUSE):
            np.testing.assert_allclose(get(face, pname), [0.1, 0.2, 0.3, 0.4], rtol=1e-7)
    gl.glColor4f(0.5, 0.6, 0.7, 0.8)
    np.testing.assert_allclose(get(gl.GL_FRONT, gl.GL_AMBIENT), [0.5, 0.6, 0.7, 0.8], rtol=1e-7)
    assert get(gl.GL_FRONT, gl.GL_SPECULAR).tolist() == [0, 0, 0, 1]
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, [0.9, 0.9, 0.9, 1])  # tracked: ignored
    np.testing.assert_allclose(get(gl.GL_FRONT, gl.GL_DIFFUSE), [0.5, 0.6, 0.7, 0.8], rtol=1e-7)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, [0.9, 0.9, 0.9, 1])  # not tracked: set
    np.testing.assert_allclose(get(gl.GL_FRONT, gl.GL_SPECULAR), [0.9, 0.9, 0.9, 1], rtol=1e-7)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_SPECULAR)  # takes the current colour at once
    np.testing.assert_allclose(get(gl.GL_FRONT, gl.GL_SPECULAR), [0.5, 0.6, 0.7, 0.8], rtol=1e-7)
    gl.glColor4f(0.25, 0.25, 0.25, 1)
    assert get(gl.GL_FRONT, gl.GL_SPECULAR).tolist() == [0.25, 0.25, 0.25, 1]
    np.testing.assert_allclose(get(gl.GL_FRONT, gl.GL_DIFFUSE), [0.5, 0.6, 0.7, 0.8], rtol=1e-7)  # no longer tracked
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glColor4f(0.75, 0.75, 0.75, 1)
    assert get(gl.GL_FRONT, gl.GL_SPECULAR).tolist() == [0.25, 0.25, 0.25, 1]  # kept at the disable
    # Inside glBegin/glEnd: the last colour sticks, unclamped.
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColorMaterial(gl.GL_BACK, gl.GL_EMISSION)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(1.5, -0.5, 0.5, 1)
    gl.glVertex3f(0, 0, 0)
    gl.glEnd()
    assert get(gl.GL_BACK, gl.GL_EMISSION).tolist() == [1.5, -0.5, 0.5, 1]


def test_normals(ctx):
    gl.glNormal3f(2, 3, 4)  # kept as given
    assert gl.glGetFloatv(gl.GL_CURRENT_NORMAL).tolist() == [2, 3, 4]
    gl.glNormal3dv([0.5, 0.25, 1])
    assert gl.glGetFloatv(gl.GL_CURRENT_NORMAL).tolist() == [0.5, 0.25, 1]
    gl.glNormal(1, 2, 3)  # PyOpenGL's alias of glNormal3d
    assert gl.glGetDoublev(gl.GL_CURRENT_NORMAL).tolist() == [1, 2, 3]
    # Integer normals: GL's (2c + 1) / (2^b - 1), as on Mesa.
    gl.glNormal3b(127, -128, 0)
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_NORMAL), [1, -1, 1 / 255], rtol=1e-6)
    gl.glNormal3s(32767, -32768, 1)
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_NORMAL), [1, -1, 3 / 65535], rtol=1e-6)
    gl.glNormal3iv([2147483647, -2147483648, 1])
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_NORMAL), [1, -1, 3 / 4294967295], rtol=1e-6)
    gl.glNormal3bv([0, 1, -1])
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_NORMAL), [1 / 255, 3 / 255, -1 / 255], rtol=1e-6)
    gl.glNormal3b(255, 0, 0)  # a GLbyte argument wraps, as the C call's does
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_NORMAL)[0], -1 / 255, rtol=1e-6)


@pytest.mark.parametrize("call,code", [
    (lambda: gl.glLightf(gl.GL_LIGHT0 + 8, gl.GL_SPOT_CUTOFF, 10.0), gl.GL_INVALID_ENUM),
    (lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_SHININESS, 1.0), gl.GL_INVALID_ENUM),
    (lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 91.0), gl.GL_INVALID_VALUE),
    (lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, -1.0), gl.GL_INVALID_VALUE),
    (lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 179.0), gl.GL_INVALID_VALUE),
    (lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, float("nan")), gl.GL_INVALID_VALUE),
    (lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 129.0), gl.GL_INVALID_VALUE),
    (lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, -0.5), gl.GL_INVALID_VALUE),
    (lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, -1.0), gl.GL_INVALID_VALUE),
    (lambda: gl.glLighti(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, -1), gl.GL_INVALID_VALUE),
    (lambda: gl.glLightfv(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, [-1.0]), gl.GL_INVALID_VALUE),
    (lambda: gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SHININESS), gl.GL_INVALID_ENUM),
    (lambda: gl.glGetLightiv(gl.GL_FRONT, gl.GL_AMBIENT), gl.GL_INVALID_ENUM),
    (lambda: gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_FLAT), gl.GL_INVALID_ENUM),
    (lambda: gl.glLightModeli(gl.GL_SHININESS, 1), gl.GL_INVALID_ENUM),
    (lambda: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 129.0), gl.GL_INVALID_VALUE),
    (lambda: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, -1.0), gl.GL_INVALID_VALUE),
    (lambda: gl.glMateriali(gl.GL_FRONT, gl.GL_SHININESS, 200), gl.GL_INVALID_VALUE),
    (lambda: gl.glMaterialf(gl.GL_CCW, gl.GL_SHININESS, 1.0), gl.GL_INVALID_ENUM),
    (lambda: gl.glMaterialfv(gl.GL_FRONT, gl.GL_POSITION, [1, 1, 1, 1]), gl.GL_INVALID_ENUM),
    (lambda: gl.glGetMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT), gl.GL_INVALID_ENUM),
    (lambda: gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE), gl.GL_INVALID_ENUM),
    (lambda: gl.glColorMaterial(gl.GL_FRONT, gl.GL_SHININESS), gl.GL_INVALID_ENUM),
    (lambda: gl.glColorMaterial(gl.GL_CCW, gl.GL_AMBIENT), gl.GL_INVALID_ENUM),
    (lambda: gl.glNormalPointer(gl.GL_UNSIGNED_BYTE, 0, np.zeros(3, np.uint8)), gl.GL_INVALID_ENUM),
    (lambda: gl.glNormalPointer(gl.GL_FLOAT, -4, np.zeros(3, np.float32)), gl.GL_INVALID_VALUE),
    (lambda: gl.glShadeModel(gl.GL_PHONG_RASTER + 1), gl.GL_INVALID_ENUM),
])
def test_misuse_records_gls_error_and_changes_nothing(ctx, call, code):
    def snapshot():
        lights = [gl.glGetLightfv(gl.GL_LIGHT0, p).tobytes() for p in (
            gl.GL_POSITION, gl.GL_SPOT_CUTOFF, gl.GL_SPOT_EXPONENT, gl.GL_CONSTANT_ATTENUATION,
            gl.GL_LINEAR_ATTENUATION, gl.GL_QUADRATIC_ATTENUATION)]
        mats = [gl.glGetMaterialfv(f, gl.GL_SHININESS).tobytes() for f in (gl.GL_FRONT, gl.GL_BACK)]
        model = [gl.glGetIntegerv(p).tobytes() for p in (
            gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_COLOR_MATERIAL_FACE, gl.GL_COLOR_MATERIAL_PARAMETER,
            gl.GL_NORMAL_ARRAY_TYPE, gl.GL_SHADE_MODEL)]
        return lights + mats + model

    before = snapshot()
    with pytest.raises(gl.GLError) as e:
        call()
    assert e.value.err == code
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert snapshot() == before


@pytest.mark.parametrize("inside", [
    lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 10.0),
    lambda: gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1),
    lambda: gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE),
    lambda: gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE),
    lambda: gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_POSITION),
    lambda: gl.glNormalPointer(gl.GL_FLOAT, 0, np.zeros(3, np.float32)),
    lambda: gl.glShadeModel(gl.GL_FLAT),
])
def test_calls_not_allowed_between_begin_and_end(ctx, drawn, inside):
    gl.glBegin(gl.GL_TRIANGLES)
    inside()
    with pytest.raises(gl.GLError) as e:  # recorded inside, raised at glEnd (as on Mesa)
        gl.glEnd()
    assert e.value.err == gl.GL_INVALID_OPERATION
    assert gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF) == 180
    assert gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_PARAMETER) == gl.GL_AMBIENT_AND_DIFFUSE


def test_material_and_normal_are_allowed_between_begin_and_end(ctx, drawn):
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0, 1, 0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SHININESS, [5.0])
    gl.glVertex3f(0, 0, 0)
    gl.glEnd()
    assert gl.glGetError() == 0
    assert gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS) == 5
    assert gl.glGetFloatv(gl.GL_CURRENT_NORMAL).tolist() == [0, 1, 0]
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 200.0)  # a bad value inside: raised at glEnd
    with pytest.raises(gl.GLError) as e:
        gl.glEnd()
    assert e.value.err == gl.GL_INVALID_VALUE
    assert gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS) == 5


def test_phong_is_a_shade_model(ctx, drawn):
    assert "GL_PHONG_RASTER" not in gl.__all__  # `from raster.gl import *` gives PyOpenGL's names only
    gl.glShadeModel(gl.GL_PHONG_RASTER)
    assert gl.glGetIntegerv(gl.GL_SHADE_MODEL) == gl.GL_PHONG_RASTER
    _triangle()  # unlit: smooth colours
    gl.glEnable(gl.GL_LIGHTING)
    _triangle()  # lit: per pixel
    gl.glFlush()
    assert [d["state"].shade_model for d in drawn] == ["smooth", "smooth"]
    assert drawn[0]["state"].lighting is None
    assert drawn[1]["state"].lighting.per_pixel


# -- what reaches the pipeline ------------------------------------------------------------------


def test_a_lit_draw_carries_the_lighting_state(ctx, drawn):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT3)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, [0.5, 0.25, 0.125, 1])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_EMISSION, [0.1, 0.2, 0.3, 1])
    gl.glEnable(gl.GL_RESCALE_NORMAL)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_SPECULAR)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    _triangle()
    gl.glFlush()
    lit = drawn[0]["state"].lighting
    assert [light.diffuse for light in lit.lights] == [(0.5, 0.25, 0.125, 1.0), (0.0, 0.0, 0.0, 1.0)]  # 1, then 3
    assert lit.two_side and lit.local_viewer and lit.separate_specular
    assert lit.back.emission == pytest.approx((0.1, 0.2, 0.3, 1.0))
    assert lit.color_material == ("front", "specular")
    assert lit.normals == "rescale"
    assert not lit.per_pixel
    gl.glEnable(gl.GL_NORMALIZE)  # GL_NORMALIZE wins over GL_RESCALE_NORMAL
    _triangle()
    gl.glFlush()
    assert drawn[1]["state"].lighting.normals == "normalize"


def test_lighting_off_draws_as_before(ctx, drawn):
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glNormal3f(1, 0, 0)
    _triangle()
    gl.glFlush()
    assert drawn[0]["state"].lighting is None and drawn[0]["normals"] is None


def test_immediate_normals_per_vertex_and_current(ctx, drawn):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glNormal3f(0, 0, 1)
    _triangle()  # no glNormal inside: the current normal for all
    _triangle([(1, 0, 0), (0, 1, 0), (0, 0, 1)])
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(0, 0, 0)
    gl.glNormal3f(0, 1, 0)  # from the second vertex on
    gl.glVertex3f(1, 0, 0)
    gl.glVertex3f(0, 1, 0)
    gl.glEnd()
    gl.glFlush()
    assert len(drawn) == 1
    n = drawn[0]["normals"]
    np.testing.assert_array_equal(n, [[0, 0, 1]] * 3 + [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
                                  + [[0, 0, 1], [0, 1, 0], [0, 1, 0]])
    assert gl.glGetFloatv(gl.GL_CURRENT_NORMAL).tolist() == [0, 1, 0]


def test_immediate_normals_given_twice_before_a_vertex(ctx, drawn):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(1, 0, 0)
    gl.glNormal3f(0, 1, 0)  # the last one before a vertex counts
    gl.glVertex3f(0, 0, 0)
    gl.glNormal3f(0, 0, 1)
    gl.glVertex3f(1, 0, 0)
    gl.glVertex3f(0, 1, 0)
    gl.glEnd()
    gl.glFlush()
    np.testing.assert_array_equal(drawn[0]["normals"], [[0, 1, 0], [0, 0, 1], [0, 0, 1]])


def test_a_singular_modelview_in_a_lit_batch_gives_zero_normals(ctx, drawn):
    """As the pipeline does for a singular modelview (raster.lighting.normal_transform)."""
    gl.glEnable(gl.GL_LIGHTING)
    _triangle([(0, 0, 1)] * 3)
    gl.glScalef(1, 0, 1)
    _triangle([(0, 0, 1)] * 3)
    gl.glFlush()
    assert len(drawn) == 1
    np.testing.assert_array_equal(drawn[0]["normals"], [[0, 0, 1]] * 3 + [[0, 0, 0]] * 3)


def test_normal_arrays_of_every_type(ctx, drawn):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.eye(3, dtype=np.float32))
    values = np.array([[0, 64, -128], [127, 0, 0], [1, -1, 32]])
    for gl_type, dtype, scale in ((gl.GL_BYTE, np.int8, 127), (gl.GL_SHORT, np.int16, 32767),
                                  (gl.GL_INT, np.int32, 2147483647), (gl.GL_FLOAT, np.float32, None),
                                  (gl.GL_DOUBLE, np.float64, None)):
        gl.glNormalPointer(gl_type, 0, values.astype(dtype))
        assert gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_TYPE) == gl_type
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        gl.glFlush()
        # Arrays map integers as max(c / (2^(b-1) - 1), -1), as Mesa's arrays do (0 stays 0).
        expect = values if scale is None else np.maximum(values / scale, -1.0)
        np.testing.assert_allclose(drawn[-1]["normals"], expect, rtol=1e-12)
    # Strides in bytes, and PyOpenGL's typed forms.
    packed = np.zeros((3, 4), np.float32)
    packed[:, :3] = values
    gl.glNormalPointer(gl.GL_FLOAT, 16, packed)
    assert gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_STRIDE) == 16
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glNormalPointerd(values.astype(np.float64) * 0.5)
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, [2, 1, 0])
    gl.glFlush()
    np.testing.assert_array_equal(drawn[-1]["normals"], np.concatenate([values, values * 0.5]))
    # Disabled normal array: the current normal.
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glNormal3f(0, 1, 0)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glFlush()
    assert drawn[-1]["normals"] is None and drawn[-1]["state"].normal == (0.0, 1.0, 0.0)
    # Reading past the end of a normal array is refused, as for the other arrays.
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glNormalPointer(gl.GL_FLOAT, 0, np.zeros(6, np.float32))
    with pytest.raises(gl.GLError) as e:
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    assert e.value.err == gl.GL_INVALID_OPERATION


def test_lit_segments_under_different_modelviews_get_eye_normals(ctx, drawn):
    """The batcher's normal transform equals the pipeline's, per segment (and its rescale factor)."""
    from raster import lighting as lowering

    gl.glEnable(gl.GL_LIGHTING)
    given = np.array([[0.3, -0.5, 0.8], [1.0, 0.0, 0.0], [0.0, 2.0, 0.5]])
    mvs = []
    for mode in ("as_given", "normalize", "rescale"):
        with gl.Context(8, 6):
            gl.glEnable(gl.GL_LIGHTING)
            if mode == "normalize":
                gl.glEnable(gl.GL_NORMALIZE)
            if mode == "rescale":
                gl.glEnable(gl.GL_RESCALE_NORMAL)
            mvs = []
            for k in range(3):
                gl.glLoadIdentity()
                gl.glRotatef(20.0 * k + 5.0, 1, 2, 3)
                gl.glScalef(0.5 + k, 0.5 + k, 0.5 + k) if mode != "normalize" else gl.glScalef(1 + k, 0.5, 2.0)
                mvs.append(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX).T)
                _triangle(given)
            gl.glFlush()
        call = drawn[-1]
        assert call["state"].lighting.normals == "as_given"
        np.testing.assert_array_equal(call["state"].eye_from_object, np.eye(4))
        for k, mv in enumerate(mvs):
            nm, _, rescale = lowering.normal_transform(mv, mode)
            expect = given @ nm.T
            if mode == "normalize":
                expect /= np.linalg.norm(expect, axis=1, keepdims=True)
            elif mode == "rescale":
                expect *= rescale
            np.testing.assert_allclose(call["normals"][3 * k:3 * k + 3], expect, rtol=1e-14, atol=1e-15)
            np.testing.assert_allclose(call["positions"][3 * k:3 * k + 3],
                                       np.array([[0, 0, 0, 1], [1, 0, 0, 1], [0, 1, 0, 1.0]]) @ mv.T, rtol=1e-14,
                                       atol=1e-15)


def test_lighting_changes_split_batches_and_colours_under_colour_material_do_not(ctx, drawn):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    _triangle()
    gl.glTranslatef(1, 0, 0)  # a modelview change: same batch
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.8, 0.8, 0.8, 1.0])  # the value it had: same batch
    _triangle()
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.5, 0.8, 0.8, 1.0])  # a new material: new batch
    _triangle()
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0, 1, 0, 0])  # a light moved: new batch
    _triangle()
    gl.glLightfv(gl.GL_LIGHT5, gl.GL_DIFFUSE, [1, 0, 0, 1])  # a disabled light: same batch
    _triangle()
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    for k in range(4):  # glColor per object under colour material: one batch
        gl.glColor3f(0.2 * k, 0.5, 0.5)
        _triangle()
    gl.glDisable(gl.GL_LIGHTING)
    _triangle()
    gl.glFlush()
    assert [len(d["triangles"]) for d in drawn] == [2, 1, 2, 4, 1]
    cm = drawn[3]
    np.testing.assert_allclose(cm["colors"][::3, 0], [0.0, 0.2, 0.4, 0.6], rtol=1e-6)
    assert cm["state"].lighting.color_material == ("front_and_back", "ambient_and_diffuse")
    assert drawn[4]["state"].lighting is None


def test_material_changes_inside_begin_end_split_the_primitive(ctx, drawn):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glBegin(gl.GL_QUADS)
    for k in range(3):
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.1 * (k + 1), 0, 0, 1])
        for v in [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]:
            gl.glVertex3f(v[0] + 2 * k, v[1], v[2])
    gl.glEnd()
    gl.glFlush()
    # At primitive boundaries: one lit draw per material, in order.
    assert len(drawn) == 3
    for k, d in enumerate(drawn):
        assert d["state"].lighting.front.diffuse == pytest.approx((0.1 * (k + 1), 0, 0, 1))
        assert d["positions"][:, 0].min() == 2 * k
    np.testing.assert_allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE), [0.3, 0, 0, 1], rtol=1e-6)


def test_material_changes_inside_a_triangle_light_each_vertex_with_its_own(ctx):
    """A strip with a material per vertex: the mixed triangles are lit per vertex by the pipeline's
    vertex stage and drawn unlit; their colours equal each vertex lit alone with its material."""
    with gl.Context(64, 64) as c:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0, 0, 0, 1])
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-1, 1, -1, 1, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        reds = [0.0, 1.0, 0.5, 0.25]
        for r, v in zip(reds, [(-1, -1), (-1, 1), (1, -1), (1, 1)]):
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [r, 0.5, 0, 1])
            gl.glVertex3f(v[0], v[1], 0)
        gl.glEnd()
        img = c.read_color().astype(int)
    # Light 0 along +z on a plane facing it: each vertex's colour is its diffuse material.
    corners = {(-1, -1): 0.0, (-1, 1): 1.0, (1, -1): 0.5, (1, 1): 0.25}
    for (x, y), r in corners.items():
        px = img[0 if y > 0 else -1, 0 if x < 0 else -1]
        assert abs(px[0] - 255 * r) <= 6 and abs(px[1] - 128) <= 1


def test_material_changes_inside_a_triangle_with_two_sided_lighting_are_refused(ctx, drawn):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(0, 0, 0)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 10.0)
    gl.glVertex3f(1, 0, 0)
    gl.glVertex3f(0, 1, 0)
    with pytest.raises(NotImplementedError, match="different materials"):
        gl.glEnd()
    assert gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS) == 10  # the state is GL's anyway
    assert not gl.current_context().in_begin


# ---------------------------------------------------------------------------
# (2) Conformance with Mesa


def _cases():
    """(id, scene, args, control args)."""
    yield "one-light-positional", S.one_light, ("positional",), ("directional",)
    yield "one-light-directional", S.one_light, ("directional",), ("positional",)
    yield "one-light-gl-default", S.one_light, ("default",), ("directional",)
    yield "one-light-flat", S.one_light, ("positional", "GL_FLAT"), ("positional", "GL_SMOOTH")
    yield "eight-lights", S.eight_lights, (8,), (7,)
    yield "seven-lights", S.eight_lights, (7,), (6,)
    yield "attenuation-constant", S.attenuation, ((2.0, 0.0, 0.0),), ((1.0, 0.0, 0.0),)
    yield "attenuation-linear", S.attenuation, ((0.5, 1.0, 0.0),), ((0.5, 0.0, 0.0),)
    yield "attenuation-quadratic", S.attenuation, ((0.5, 0.0, 1.5),), ((0.5, 0.0, 0.0),)
    yield "spot-cutoff", S.spot, (30.0, 0.0), (180.0, 0.0)
    yield "spot-exponent", S.spot, (60.0, 20.0), (60.0, 0.0)
    yield "spot-cutoff-90", S.spot, (90.0, 2.0, (0.6, 0.0, -1.0)), (180.0, 2.0, (0.6, 0.0, -1.0))
    yield "viewer-infinite", S.viewer, (False,), (True,)
    yield "viewer-local", S.viewer, (True,), (False,)
    yield "two-sided", S.two_sided, (True,), (False,)
    yield "one-sided", S.two_sided, (False,), (True,)
    yield "two-sided-cw", S.two_sided, (True, "GL_CW"), (True, "GL_CCW")
    for face in S.CM_FACES:
        for mode in S.CM_MODES:
            name = f"color-material-{face[3:].lower()}-{mode[3:].lower()}"
            two_side = face != "GL_FRONT"
            if (face, two_side) == ("GL_BACK", True) and mode != "GL_EMISSION":
                continue  # Mesa is no reference there (see test_mesa_back_color_material)
            yield name, S.color_material, (face, mode, two_side), (face, mode, two_side, False)
    yield "color-material-per-object", S.color_material_per_object, (True,), (False,)
    yield "separate-specular", S.separate_specular, (True,), (False,)
    yield "single-color", S.separate_specular, (False,), (True,)
    yield "normals-as-given-scaled", S.normal_scaling, (None,), ("normalize",)
    yield "normals-normalize-scaled", S.normal_scaling, ("normalize",), (None,)
    yield "normals-rescale-scaled", S.normal_scaling, ("rescale",), (None,)
    yield "lights-fixed-to-eye", S.light_frames, ("eye",), ("world",)
    yield "lights-fixed-to-world", S.light_frames, ("world",), ("object",)
    yield "lights-fixed-to-object", S.light_frames, ("object",), ("eye",)
    for kind in ("GL_BYTE", "GL_SHORT", "GL_INT", "GL_FLOAT", "GL_DOUBLE"):
        yield f"normals-{kind[3:].lower()}", S.normal_types, (kind,), None
    yield "material-in-begin-faces", S.material_in_begin, ("faces",), ("outside",)
    yield "material-in-begin-vertices", S.material_in_begin, ("vertices",), ("outside",)
    yield "material-in-begin-vertices-flat", S.material_in_begin, ("vertices", "GL_FLAT"), ("vertices",)
    yield "lit-rects", S.lit_rects, ((0.0, 0.0, 1.0),), ((0.0, 0.6, 0.8),)


CASES = {name: (scene, args, control) for name, scene, args, control in _cases()}


@pytest.mark.mesa
@pytest.mark.parametrize("name", list(CASES))
def test_matches_mesa(name):
    imagecmp.mesa_or_skip()
    scene, args, control = CASES[name]
    expected = mesa_image(scene, args)
    actual, _ = render_raster(scene, args)
    imagecmp.compare(actual, expected, tol=LIT_GL, name=f"gl_lighting_{name}")
    assert (actual[..., :3] != actual[0, 0, :3]).any(-1).sum() > 500, "the scene draws almost nothing"
    if control is not None:
        other, _ = render_raster(scene, control)
        bad = imagecmp.diff_images(other, expected).n_bad
        assert bad >= CONTROL_MIN_BAD, f"the control {control} looks like the case ({bad} pixels differ)"


@pytest.mark.mesa
def test_mesa_back_color_material():
    """glColorMaterial(GL_BACK, mode) with two-sided lighting: llvmpipe and softpipe disagree with
    each other (but for GL_EMISSION), so CASES leaves it out; raster draws the front faces as Mesa."""
    imagecmp.mesa_or_skip()
    imagecmp.mesa_or_skip("softpipe")
    for mode in S.CM_MODES:
        args = ("GL_BACK", mode, True)
        llvm = mesa_image(S.color_material, args)
        soft = mesa_image(S.color_material, args, driver="softpipe")
        if mode == "GL_EMISSION":
            continue
        assert imagecmp.diff_images(llvm, soft).n_bad > 100, mode
        # The sphere (front faces only: the left half) is drawn as Mesa draws it.
        actual, _ = render_raster(S.color_material, args)
        imagecmp.compare(actual[:, : W // 2], llvm[:, : W // 2], tol=LIT_GL, name=f"gl_lighting_cm_back_{mode}")


# ---------------------------------------------------------------------------
# (3) Batching


def _flushing(scene):
    """``scene`` with a glFlush after every draw call (each reaches the pipeline on its own)."""

    class Flushing:
        def __getattr__(self, name):
            f = getattr(gl, name)
            if name in ("glEnd", "glDrawElements", "glDrawArrays", "glRectf"):
                def flushed(*a, **k):
                    out = f(*a, **k)
                    gl.glFlush()
                    return out
                return flushed
            return f

    def run(GL, GLU, w, h, *args):
        return scene(Flushing(), GLU, w, h, *args)

    return run


@pytest.mark.parametrize("scene,args", [
    (S.color_material_per_object, (True,)), (S.normal_scaling, ("rescale",)), (S.normal_scaling, (None,)),
    (S.light_frames, ("object",)), (S.material_in_begin, ("vertices",)),
])
def test_batching_draws_the_same_picture_as_drawing_each_at_once(scene, args):
    batched, n_batched = render_raster(scene, args)
    each, n_each = render_raster(_flushing(scene), args)
    diff = np.abs(batched.astype(int) - each.astype(int)).max(-1)
    assert (diff > 1).sum() == 0 and (diff > 0).sum() <= 3  # float64 rounding may move a pixel by 1 LSB
    assert n_batched < n_each


def test_a_lit_frame_of_many_objects_is_few_pipeline_trips():
    # 20 spheres, each with its own modelview and glColor under colour material: one trip.
    _, draws = render_raster(S.color_material_per_object, (True,))
    assert draws == 1
    # 5 spheres of 12 quad strips each under five scaled modelviews with GL_RESCALE_NORMAL: one trip.
    _, draws = render_raster(S.normal_scaling, ("rescale",))
    assert draws == 1


# ---------------------------------------------------------------------------
# (4) Phong (raster only)


def _lit_pixels(img):
    return (img[..., :3] != img[0, 0, :3]).any(-1)


def _phong_minus_gouraud(nu):
    phong, _ = render_raster(S.phong, (nu, "GL_PHONG_RASTER"))
    gouraud, _ = render_raster(S.phong, (nu, "GL_SMOOTH"))
    mask = _lit_pixels(gouraud)
    assert mask.sum() > 5000 and (mask == _lit_pixels(phong)).all()
    return np.abs(phong.astype(int) - gouraud.astype(int)).max(-1)[mask], phong, gouraud


def test_phong_is_close_to_gouraud_on_a_fine_mesh():
    """Gouraud converges to Phong as the mesh is refined (measured: mean |difference| 0.76,
    0.26, 0.08 LSB at 96, 192, 384 cells around; the worst pixels are in the highlight)."""
    d96, _, _ = _phong_minus_gouraud(96)
    d192, _, _ = _phong_minus_gouraud(192)
    assert d192.mean() < 0.5 and np.percentile(d192, 99) <= 6 and d192.max() <= 16
    assert d192.mean() < d96.mean() / 2


def test_phong_differs_from_gouraud_on_a_coarse_mesh():
    d, phong, gouraud = _phong_minus_gouraud(10)
    assert (d > 8).mean() > 0.4
    fine, _ = render_raster(S.phong, (192, "GL_PHONG_RASTER"))
    # Per-pixel lighting finds the highlight that the coarse mesh's vertices miss.
    assert phong[..., 1].max() >= fine[..., 1].max() - 3 > gouraud[..., 1].max() + 10


def test_phong_without_lighting_is_smooth_shading():
    def scene(GL, GLU, w, h, shade):
        GL.glShadeModel(shade)
        GL.glBegin(GL.GL_TRIANGLES)
        for col, v in (((1, 0, 0), (-1, -1)), ((0, 1, 0), (1, -1)), ((0, 0, 1), (0, 1))):
            GL.glColor3f(*col)
            GL.glVertex2f(*v)
        GL.glEnd()

    np.testing.assert_array_equal(render_raster(scene, (gl.GL_PHONG_RASTER,))[0],
                                  render_raster(scene, (gl.GL_SMOOTH,))[0])


# ---------------------------------------------------------------------------
# The measurement behind LIT_GL


def measured() -> list:
    """[(case, llvmpipe vs softpipe ImageDiff, raster vs llvmpipe ImageDiff)] over CASES."""
    rows = []
    for name, (scene, args, _) in CASES.items():
        llvm = mesa_image(scene, args)
        soft = mesa_image(scene, args, driver="softpipe")
        actual, _ = render_raster(scene, args)
        rows.append((name, imagecmp.diff_images(soft, llvm), imagecmp.diff_images(actual, llvm)))
    return rows


def main():
    print(f"| case | softpipe: max | > 1 LSB | unexplained | raster: max | > 1 LSB | unexplained |")
    print("|---|---|---|---|---|---|---|")
    worst = [0] * 6
    for name, s, r in measured():
        vals = (s.max_diff, s.n_bad, s.n_unexplained, r.max_diff, r.n_bad, r.n_unexplained)
        worst = [max(a, b) for a, b in zip(worst, vals)]
        print(f"| {name} | " + " | ".join(str(v) for v in vals) + " |")
    print("| **maximum** | " + " | ".join(f"**{v}**" for v in worst) + " |")


if __name__ == "__main__":
    main()


@pytest.mark.parametrize("params", [(0.4, 0.8, 1.0, 0.0), [1, 2, 3, 4, 5], (1e39, -1e39, float("nan"), float("inf")),
                                    (3, 0.1, 1e-46, 7), (2**63 - 1,), [0.1, 0.2, 0.3], (True, 0.5, 1, 2),
                                    (-0.0, 5e-324, 1.5e-45, 3.4e38), np.array([0.1, 0.7, 2.0, 3.0]), 0.25, 7, 1e39,
                                    np.float32(0.3)])
@pytest.mark.parametrize("count", [1, 3, 4])
def test_float_parameters_round_to_float32_on_every_path(params, count):
    """glLightfv's and glMaterialfv's values: the quick path for Python numbers rounds as NumPy's float32 does."""
    from raster.gl import lighting, lightstate

    got = lighting._floats(params, count)
    with np.errstate(over="ignore"):
        want = lightstate.f32(np.asarray(lighting._values(params, count), dtype=np.float64))
    assert len(got) == count
    assert [repr(v) for v in got] == [repr(v) for v in want]
