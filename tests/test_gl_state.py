"""raster.gl without pixels: names and values, state, matrix stacks, errors, gathering.

Draws are checked by recording what reaches ``raster.pipeline.draw`` (the
``drawn`` fixture replaces it), so these tests say what the front end hands
the pipeline, not what the pipeline makes of it.  Values said to be "as on
Mesa" were observed with Mesa 22.3 (llvmpipe) through PyOpenGL 3.1.10.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

import raster.gl as gl
from raster.gl import assembly


def _pyopengl():
    os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
    try:
        from OpenGL import GL, GLU
    except Exception as e:  # no PyOpenGL, or no libOSMesa to bind to
        pytest.skip(f"PyOpenGL is not importable here: {e}")
    return GL, GLU


# The ``ctx`` and ``drawn`` fixtures are in tests/conftest.py.


def _tri(mode, verts, colors=None):
    gl.glBegin(mode)
    for i, v in enumerate(verts):
        if colors is not None:
            gl.glColor3f(*colors[i])
        gl.glVertex3f(*v)
    gl.glEnd()


# -- names and values --------------------------------------------------------------


def test_constants_have_pyopengls_values():
    GL, _ = _pyopengl()
    names = [n for n in gl.__all__ if n.startswith("GL_")]
    assert len(names) > 100
    wrong = {n: (getattr(gl, n), int(getattr(GL, n))) for n in names if getattr(gl, n) != int(getattr(GL, n))}
    assert not wrong


def test_every_function_is_spelled_as_in_pyopengl():
    GL, GLU = _pyopengl()
    funcs = [n for n in gl.__all__ if n.startswith(("gl", "glu"))]
    missing = [n for n in funcs if not (hasattr(GL, n) or hasattr(GLU, n))]
    assert not missing


def test_raster_gl_does_not_import_pyopengl():
    import subprocess
    import sys

    code = "import sys, raster.gl; print(any(m == 'OpenGL' or m.startswith('OpenGL.') for m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


# -- contexts ----------------------------------------------------------------------


def test_no_current_context_is_an_error():
    assert gl.context._current is None
    with pytest.raises(gl.NoContext):
        gl.glEnable(gl.GL_DEPTH_TEST)
    with pytest.raises(gl.NoContext):
        gl.glVertex3f(0, 0, 0)


def test_contexts_nest_and_restore():
    with gl.Context(4, 4) as a:
        gl.glClearColor(1, 0, 0, 1)
        with gl.Context(2, 2) as b:
            assert gl.current_context() is b
            assert tuple(gl.glGetIntegerv(gl.GL_VIEWPORT)) == (0, 0, 2, 2)
        assert gl.current_context() is a
        assert tuple(gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE)) == (1, 0, 0, 1)
    assert gl.context._current is None


# -- state and queries ---------------------------------------------------------------


def test_initial_state_is_gls(ctx):
    assert tuple(gl.glGetIntegerv(gl.GL_VIEWPORT)) == (0, 0, 8, 6)
    assert tuple(gl.glGetIntegerv(gl.GL_SCISSOR_BOX)) == (0, 0, 8, 6)
    assert gl.glGetIntegerv(gl.GL_MATRIX_MODE) == gl.GL_MODELVIEW
    for pname in (gl.GL_MODELVIEW_MATRIX, gl.GL_PROJECTION_MATRIX, gl.GL_TEXTURE_MATRIX):
        np.testing.assert_array_equal(gl.glGetDoublev(pname), np.eye(4))
    assert gl.glGetIntegerv(gl.GL_DEPTH_FUNC) == gl.GL_LESS
    assert gl.glGetIntegerv(gl.GL_CULL_FACE_MODE) == gl.GL_BACK
    assert gl.glGetIntegerv(gl.GL_FRONT_FACE) == gl.GL_CCW
    assert gl.glGetIntegerv(gl.GL_SHADE_MODEL) == gl.GL_SMOOTH
    assert gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK) == 1
    assert tuple(gl.glGetFloatv(gl.GL_CURRENT_COLOR)) == (1, 1, 1, 1)
    assert tuple(gl.glGetFloatv(gl.GL_DEPTH_RANGE)) == (0, 1)
    assert gl.glGetFloatv(gl.GL_DEPTH_CLEAR_VALUE) == 1.0
    assert gl.glIsEnabled(gl.GL_DITHER) == 1 and gl.glIsEnabled(gl.GL_DEPTH_TEST) == 0
    # Mesa's stack limits
    assert [int(gl.glGetIntegerv(p)) for p in (gl.GL_MAX_MODELVIEW_STACK_DEPTH, gl.GL_MAX_PROJECTION_STACK_DEPTH,
                                               gl.GL_MAX_TEXTURE_STACK_DEPTH)] == [32, 32, 10]


def test_query_types_are_pyopengls(ctx):
    assert type(gl.glGetIntegerv(gl.GL_DEPTH_FUNC)) is np.int32
    assert type(gl.glGetFloatv(gl.GL_DEPTH_CLEAR_VALUE)) is np.float32
    assert type(gl.glGetDoublev(gl.GL_DEPTH_CLEAR_VALUE)) is np.float64
    assert type(gl.glGetBooleanv(gl.GL_DEPTH_TEST)) is np.uint8
    v = gl.glGetIntegerv(gl.GL_VIEWPORT)
    assert v.dtype == np.int32 and v.shape == (4,)
    m = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    assert m.dtype == np.float32 and m.shape == (4, 4)
    assert type(gl.glIsEnabled(gl.GL_DEPTH_TEST)) is int
    assert type(gl.glGetError()) is int


def test_state_calls_set_what_glget_reads(ctx):
    gl.glViewport(-5, -7, 10, 100000)
    assert tuple(gl.glGetIntegerv(gl.GL_VIEWPORT)) == (-5, -7, 10, 16384)  # clamped as on Mesa
    gl.glDepthRange(-1, 2)
    assert tuple(gl.glGetFloatv(gl.GL_DEPTH_RANGE)) == (0, 1)
    gl.glDepthRange(0.25, 0.5)
    assert tuple(gl.glGetIntegerv(gl.GL_DEPTH_RANGE)) == (536870911, 1073741823)  # as on Mesa
    gl.glClearColor(0.5, -0.5, 2, 1)
    assert tuple(gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE)) == (0.5, 0, 1, 1)
    assert tuple(gl.glGetIntegerv(gl.GL_COLOR_CLEAR_VALUE)) == (1073741823, 0, 2147483647, 2147483647)
    gl.glClearDepth(3)
    assert gl.glGetFloatv(gl.GL_DEPTH_CLEAR_VALUE) == 1.0
    gl.glColor3f(0.5, 2, -1)  # the current colour is kept unclamped
    assert tuple(gl.glGetFloatv(gl.GL_CURRENT_COLOR)) == (0.5, 2, -1, 1)
    gl.glColor4ub(255, 128, 0, 1)
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_COLOR), [1, 128 / 255, 0, 1 / 255], rtol=1e-6)
    gl.glColor((0.1, 0.2, 0.3, 0.4))
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_COLOR), [0.1, 0.2, 0.3, 0.4], rtol=1e-6)
    for setter, pname, value in [(gl.glDepthFunc, gl.GL_DEPTH_FUNC, gl.GL_GEQUAL),
                                 (gl.glCullFace, gl.GL_CULL_FACE_MODE, gl.GL_FRONT_AND_BACK),
                                 (gl.glFrontFace, gl.GL_FRONT_FACE, gl.GL_CW),
                                 (gl.glShadeModel, gl.GL_SHADE_MODEL, gl.GL_FLAT)]:
        setter(value)
        assert gl.glGetIntegerv(pname) == value
    gl.glDepthMask(gl.GL_FALSE)
    assert gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK) == 0
    gl.glScissor(1, 2, 3, 4)
    assert tuple(gl.glGetIntegerv(gl.GL_SCISSOR_BOX)) == (1, 2, 3, 4)
    for cap in (gl.GL_DEPTH_TEST, gl.GL_CULL_FACE, gl.GL_SCISSOR_TEST, gl.GL_LIGHTING):
        gl.glEnable(cap)
        assert gl.glIsEnabled(cap) == 1 and gl.glGetBooleanv(cap) == 1
        gl.glDisable(cap)
        assert gl.glIsEnabled(cap) == 0
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    assert gl.glIsEnabled(gl.GL_VERTEX_ARRAY) == 1
    gl.glDisable(gl.GL_VERTEX_ARRAY)  # the compatibility profile allows this, as Mesa does
    assert gl.glIsEnabled(gl.GL_VERTEX_ARRAY) == 0
    assert gl.glGetString(gl.GL_VENDOR) == b"raster"


# -- matrices ---------------------------------------------------------------------------


def _top(pname=gl.GL_MODELVIEW_MATRIX):
    return gl.glGetDoublev(pname).T  # memory order -> column-vector matrix


def test_matrix_calls_compose_on_the_right(ctx):
    gl.glTranslated(1, 2, 3)
    gl.glScaled(2, 3, 4)
    gl.glRotated(90, 0, 0, 1)
    t = np.eye(4)
    t[:3, 3] = [1, 2, 3]
    s = np.diag([2.0, 3.0, 4.0, 1.0])
    r = np.array([[0.0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    np.testing.assert_allclose(_top(), t @ s @ r, atol=1e-15)
    # Memory order: glGetFloatv gives the transpose, the translation in the last row.
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)[3, :3], [1, 2, 3])


def test_load_and_mult_matrix_read_column_major(ctx):
    m = np.arange(16.0).reshape(4, 4)
    gl.glLoadMatrixd(m)  # as PyOpenGL: the 16 values in memory order
    np.testing.assert_array_equal(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), m)
    gl.glLoadMatrixf(m.ravel().tolist())
    np.testing.assert_array_equal(_top(), m.T)
    gl.glLoadIdentity()
    a = np.array([[1.0, 2, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]])
    gl.glMultMatrixd(a.T)
    gl.glMultMatrixf(a.T.ravel())
    np.testing.assert_allclose(_top(), a @ a)
    with pytest.raises(ValueError):
        gl.glLoadMatrixf([1, 2, 3])


def test_projection_calls(ctx):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-1, 1, -2, 2, 1, 10)
    f = np.array([[1.0, 0, 0, 0], [0, 0.5, 0, 0], [0, 0, -11 / 9, -20 / 9], [0, 0, -1, 0]])
    np.testing.assert_allclose(_top(gl.GL_PROJECTION_MATRIX), f)
    gl.glLoadIdentity()
    gl.glOrtho(0, 4, 0, 2, -1, 1)
    o = np.array([[0.5, 0, 0, -1], [0, 1, 0, -1], [0, 0, -1, 0], [0, 0, 0, 1]])
    np.testing.assert_allclose(_top(gl.GL_PROJECTION_MATRIX), o)
    gl.glLoadIdentity()
    gl.gluOrtho2D(0, 1, 0, 1)  # observed on Mesa: diag(2, 2, -1), translation (-1, -1, 0)
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_PROJECTION_MATRIX),
                               [[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, -1, 0], [-1, -1, 0, 1]])
    gl.glLoadIdentity()
    gl.gluPerspective(90, 2, 1, 3)
    p = np.array([[0.5, 0, 0, 0], [0, 1, 0, 0], [0, 0, -2, -3], [0, 0, -1, 0]])
    np.testing.assert_allclose(_top(gl.GL_PROJECTION_MATRIX), p, atol=1e-15)
    assert gl.glGetIntegerv(gl.GL_MATRIX_MODE) == gl.GL_PROJECTION
    np.testing.assert_array_equal(_top(), np.eye(4))  # the modelview untouched


def test_look_at_and_gluperspective_degenerate_cases_as_glu(ctx):
    gl.gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0)
    expect = np.eye(4)
    expect[2, 3] = -5
    np.testing.assert_allclose(_top(), expect, atol=1e-15)
    gl.glLoadIdentity()
    gl.gluLookAt(1, 1, 1, 1, 1, 1, 0, 1, 0)  # eye == center: GLU's matrix, as observed on Mesa
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX),
                               [[0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1]], atol=1e-7)
    gl.glLoadIdentity()
    gl.gluLookAt(0, 0, 0, 0, 1, 0, 0, 1, 0)  # up parallel to the view direction
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX),
                               [[0, 0, 0, 0], [0, 0, -1, 0], [0, 0, 0, 0], [0, 0, 0, 1]], atol=1e-7)
    gl.glLoadIdentity()
    for args in [(0, 1, 1, 10), (45, 0, 1, 10), (45, 1, 1, 1)]:
        gl.gluPerspective(*args)  # GLU returns without a change
        np.testing.assert_array_equal(_top(), np.eye(4))
    gl.gluPerspective(90, 1, 0, 10)  # near = 0: applied, singular, as on Mesa
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX),
                               [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, -1], [0, 0, 0, 0]], atol=1e-7)
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_rotate_about_zero_axis_changes_nothing(ctx):
    gl.glTranslatef(1, 2, 3)
    before = _top()
    gl.glRotatef(30, 0, 0, 0)
    np.testing.assert_array_equal(_top(), before)


@pytest.mark.parametrize("mode,limit", [(gl.GL_MODELVIEW, 32), (gl.GL_PROJECTION, 32), (gl.GL_TEXTURE, 10)])
def test_stack_limits(ctx, mode, limit):
    depth_name = {gl.GL_MODELVIEW: gl.GL_MODELVIEW_STACK_DEPTH, gl.GL_PROJECTION: gl.GL_PROJECTION_STACK_DEPTH,
                  gl.GL_TEXTURE: gl.GL_TEXTURE_STACK_DEPTH}[mode]
    gl.glMatrixMode(mode)
    for i in range(limit - 1):
        gl.glTranslated(i, 0, 0)
        gl.glPushMatrix()
    assert gl.glGetIntegerv(depth_name) == limit
    top = _top(mode + 0x0BA6 - gl.GL_MODELVIEW)
    with pytest.raises(gl.GLError) as e:
        gl.glPushMatrix()
    assert e.value.err == gl.GL_STACK_OVERFLOW
    assert e.value.description == b"stack overflow"
    assert gl.glGetIntegerv(depth_name) == limit
    np.testing.assert_array_equal(_top(mode + 0x0BA6 - gl.GL_MODELVIEW), top)
    for _ in range(limit - 1):
        gl.glPopMatrix()
    with pytest.raises(gl.GLError) as e:
        gl.glPopMatrix()
    assert e.value.err == gl.GL_STACK_UNDERFLOW
    assert gl.glGetIntegerv(depth_name) == 1


def test_push_pop_restores_the_matrix(ctx):
    gl.glTranslated(1, 0, 0)
    gl.glPushMatrix()
    gl.glScaled(5, 5, 5)
    gl.glPopMatrix()
    expect = np.eye(4)
    expect[0, 3] = 1
    np.testing.assert_array_equal(_top(), expect)


# -- errors ---------------------------------------------------------------------------------


@pytest.mark.parametrize("call,code", [
    (lambda: gl.glEnable(12345), gl.GL_INVALID_ENUM),
    (lambda: gl.glDisable(gl.GL_LESS), gl.GL_INVALID_ENUM),
    (lambda: gl.glIsEnabled(12345), gl.GL_INVALID_ENUM),
    (lambda: gl.glDepthFunc(gl.GL_BACK), gl.GL_INVALID_ENUM),
    (lambda: gl.glCullFace(gl.GL_LESS), gl.GL_INVALID_ENUM),
    (lambda: gl.glFrontFace(gl.GL_BACK), gl.GL_INVALID_ENUM),
    (lambda: gl.glShadeModel(gl.GL_BACK), gl.GL_INVALID_ENUM),
    (lambda: gl.glMatrixMode(12345), gl.GL_INVALID_ENUM),
    (lambda: gl.glGetIntegerv(12345), gl.GL_INVALID_ENUM),
    (lambda: gl.glEnableClientState(gl.GL_DEPTH_TEST), gl.GL_INVALID_ENUM),
    (lambda: gl.glClear(0x1), gl.GL_INVALID_VALUE),
    (lambda: gl.glViewport(0, 0, -1, 5), gl.GL_INVALID_VALUE),
    (lambda: gl.glScissor(0, 0, 1, -1), gl.GL_INVALID_VALUE),
    (lambda: gl.glFrustum(1, 1, -1, 1, 1, 5), gl.GL_INVALID_VALUE),
    (lambda: gl.glFrustum(-1, 1, -1, 1, 0, 5), gl.GL_INVALID_VALUE),
    (lambda: gl.glFrustum(-1, 1, -1, 1, 1, -1), gl.GL_INVALID_VALUE),
    (lambda: gl.glFrustum(-1, 1, -1, 1, 1, 1), gl.GL_INVALID_VALUE),
    (lambda: gl.glOrtho(-1, 1, -1, 1, 1, 1), gl.GL_INVALID_VALUE),
    (lambda: gl.glVertexPointer(5, gl.GL_FLOAT, 0, np.zeros(15)), gl.GL_INVALID_VALUE),
    (lambda: gl.glVertexPointer(3, gl.GL_FLOAT, -4, np.zeros(9)), gl.GL_INVALID_VALUE),
    (lambda: gl.glVertexPointer(3, gl.GL_UNSIGNED_BYTE, 0, np.zeros(9)), gl.GL_INVALID_ENUM),
    (lambda: gl.glColorPointer(2, gl.GL_FLOAT, 0, np.zeros(6)), gl.GL_INVALID_VALUE),
    (lambda: gl.glDrawArrays(99, 0, 3), gl.GL_INVALID_ENUM),
    (lambda: gl.glDrawArrays(gl.GL_TRIANGLES, 0, -3), gl.GL_INVALID_VALUE),
    (lambda: gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_FLOAT, [0, 1, 2]), gl.GL_INVALID_ENUM),
    (lambda: gl.glDrawElements(gl.GL_TRIANGLES, -1, gl.GL_UNSIGNED_INT, [0, 1, 2]), gl.GL_INVALID_VALUE),
    (lambda: gl.glReadPixels(0, 0, 1, 1, 12345, gl.GL_FLOAT), gl.GL_INVALID_ENUM),
    (lambda: gl.glEnd(), gl.GL_INVALID_OPERATION),
    (lambda: gl.glPopMatrix(), gl.GL_STACK_UNDERFLOW),
])
def test_misuse_raises_glerror_and_changes_nothing(ctx, call, code):
    before = _snapshot()
    with pytest.raises(gl.GLError) as e:
        call()
    assert e.value.err == code
    assert e.value.description == gl.gluErrorString(code)
    assert e.value.baseOperation.__name__.startswith("gl")
    assert gl.glGetError() == gl.GL_NO_ERROR  # PyOpenGL's check took it, as on Mesa
    assert _snapshot() == before


def _snapshot():
    return tuple(np.asarray(gl.glGetDoublev(p)).tobytes() for p in (
        gl.GL_MODELVIEW_MATRIX, gl.GL_PROJECTION_MATRIX, gl.GL_VIEWPORT, gl.GL_SCISSOR_BOX,
        gl.GL_DEPTH_FUNC, gl.GL_CULL_FACE_MODE, gl.GL_FRONT_FACE, gl.GL_SHADE_MODEL,
        gl.GL_MATRIX_MODE, gl.GL_MODELVIEW_STACK_DEPTH, gl.GL_DEPTH_TEST))


def test_glerror_looks_like_pyopengls(ctx):
    with pytest.raises(gl.GLError) as e:
        gl.glEnable(12345)
    err = e.value
    assert isinstance(err, gl.Error)
    assert repr(err) == "GLError( err=1280, description = b'invalid enumerant', baseOperation = glEnable )"
    assert err.cArguments == (12345,) and err.result is None
    assert "err = 1280" in str(err)


def test_without_error_checking_the_first_error_sticks():
    with gl.Context(4, 4, error_checking=False):
        gl.glEnable(12345)  # GL_INVALID_ENUM, no exception
        gl.glPopMatrix()  # GL_STACK_UNDERFLOW, not recorded: the first error sticks
        gl.glViewport(0, 0, 2, 2)  # valid calls still work
        assert tuple(gl.glGetIntegerv(gl.GL_VIEWPORT)) == (0, 0, 2, 2)
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        assert gl.glGetError() == gl.GL_NO_ERROR


def test_errors_between_begin_and_end_surface_at_glend(ctx, drawn):
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glEnable(gl.GL_DEPTH_TEST)  # not allowed here: recorded, ignored, not raised yet
    assert gl.glGetError() == 0  # also not allowed: returns 0, as on Mesa
    gl.glVertex3f(0, 0, 0)
    gl.glVertex3f(1, 0, 0)
    gl.glVertex3f(0, 1, 0)
    with pytest.raises(gl.GLError) as e:
        gl.glEnd()
    assert e.value.err == gl.GL_INVALID_OPERATION
    assert e.value.baseOperation.__name__ == "glEnd"
    assert gl.glIsEnabled(gl.GL_DEPTH_TEST) == 0
    gl.glFlush()
    assert len(drawn) == 1  # the primitive itself is still drawn


@pytest.mark.parametrize("inside", [
    lambda: gl.glPushMatrix(), lambda: gl.glMatrixMode(gl.GL_PROJECTION), lambda: gl.glFinish(),
    lambda: gl.glClear(gl.GL_COLOR_BUFFER_BIT), lambda: gl.glBegin(gl.GL_TRIANGLES),
    lambda: gl.glGetFloatv(gl.GL_CURRENT_COLOR), lambda: gl.glEnableClientState(gl.GL_VERTEX_ARRAY),
    lambda: gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3), lambda: gl.gluLookAt(0, 0, 1, 0, 0, 0, 0, 1, 0),
])
def test_calls_not_allowed_between_begin_and_end(ctx, drawn, inside):
    before = _snapshot()
    gl.glBegin(gl.GL_TRIANGLES)
    inside()
    with pytest.raises(gl.GLError) as e:
        gl.glEnd()
    assert e.value.err == gl.GL_INVALID_OPERATION
    assert _snapshot() == before
    assert not gl.current_context().in_begin


def test_a_bad_glbegin_is_reported_at_glend(ctx):
    gl.glBegin(99)  # PyOpenGL stops checking at glBegin, so no raise here
    gl.glVertex3f(0, 0, 0)
    with pytest.raises(gl.GLError) as e:
        gl.glEnd()
    assert e.value.err == gl.GL_INVALID_ENUM  # the first error sticks over glEnd's own


def test_glu_errors_surface_at_the_next_gl_call(ctx):
    gl.gluOrtho2D(0, 0, 0, 1)  # glOrtho with left == right: recorded, not raised (as PyOpenGL)
    with pytest.raises(gl.GLError) as e:
        gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    assert e.value.err == gl.GL_INVALID_VALUE
    gl.gluOrtho2D(0, 0, 0, 1)
    assert gl.glGetError() == gl.GL_INVALID_VALUE


def test_unimplemented_features_say_so(ctx, drawn):
    with pytest.raises(NotImplementedError, match="GL_LINES"):
        gl.glBegin(gl.GL_LINES)
    with pytest.raises(gl.GLError):  # error checking still on: the failed glBegin changed nothing
        gl.glEnable(12345)
    gl.glEnable(gl.GL_FOG)
    with pytest.raises(NotImplementedError, match="GL_FOG"):
        _tri(gl.GL_TRIANGLES, [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    gl.glDisable(gl.GL_FOG)
    _tri(gl.GL_TRIANGLES, [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    gl.glFlush()
    assert len(drawn) == 1


# -- primitive assembly ------------------------------------------------------------------


def _signed_areas(xy, tris):
    a, b, c = xy[tris[:, 0]], xy[tris[:, 1]], xy[tris[:, 2]]
    return (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])


def _strip_xy(n):  # a zig-zag strip, counter-clockwise as GL orders it
    return np.array([[i // 2, i % 2] for i in range(n)], dtype=float)


def test_assembly_counts_and_provoking_vertices():
    t = assembly.triangles
    assert t(gl.GL_TRIANGLES, 7).tolist() == [[0, 1, 2], [3, 4, 5]]
    assert t(gl.GL_TRIANGLE_STRIP, 5).tolist() == [[0, 1, 2], [2, 1, 3], [2, 3, 4]]
    assert t(gl.GL_TRIANGLE_FAN, 5).tolist() == [[0, 1, 2], [0, 2, 3], [0, 3, 4]]
    assert t(gl.GL_QUADS, 9).tolist() == [[0, 1, 3], [1, 2, 3], [4, 5, 7], [5, 6, 7]]
    # Mesa's diagonal for smooth quads drawn without indices
    assert t(gl.GL_QUADS, 4, True).tolist() == [[0, 1, 2], [0, 2, 3]]
    assert assembly.quad_split(indexed=False, flat=False)
    assert not assembly.quad_split(indexed=True, flat=False) and not assembly.quad_split(False, True)
    assert t(gl.GL_QUAD_STRIP, 7).tolist() == [[2, 0, 3], [0, 1, 3], [4, 2, 5], [2, 3, 5]]
    assert t(gl.GL_POLYGON, 5).tolist() == [[1, 2, 0], [2, 3, 0], [3, 4, 0]]
    for mode, short in [(gl.GL_TRIANGLES, 2), (gl.GL_TRIANGLE_STRIP, 2), (gl.GL_TRIANGLE_FAN, 2),
                        (gl.GL_QUADS, 3), (gl.GL_QUAD_STRIP, 3), (gl.GL_POLYGON, 2)]:
        assert t(mode, short).shape == (0, 3)
        assert t(mode, 0).shape == (0, 3)


def test_assembly_keeps_the_primitives_winding():
    strip = _strip_xy(9)
    strip[:, 1] *= -1  # 0 (0,0) 1 (0,-1) 2 (1,0) ...: counter-clockwise first triangle
    assert (_signed_areas(strip, assembly.triangles(gl.GL_TRIANGLE_STRIP, 9)) > 0).all()
    qs = _strip_xy(8)  # quad strip: quad 2i, 2i+1, 2i+3, 2i+2 is counter-clockwise for this layout
    qs[:, 1] *= -1
    assert (_signed_areas(qs, assembly.triangles(gl.GL_QUAD_STRIP, 8)) > 0).all()
    ring = np.stack([np.cos(np.linspace(0, 2 * np.pi, 7)[:-1]), np.sin(np.linspace(0, 2 * np.pi, 7)[:-1])], 1)
    for mode in (gl.GL_TRIANGLE_FAN, gl.GL_POLYGON):
        assert (_signed_areas(ring, assembly.triangles(mode, 6)) > 0).all()
    quads = np.array([[0, 0], [1, 0], [1, 1], [0, 1]] * 2, dtype=float)
    for diagonal in (False, True):
        assert (_signed_areas(quads, assembly.triangles(gl.GL_QUADS, 8, diagonal)) > 0).all()


# -- gathering into the pipeline -------------------------------------------------------------


def test_immediate_mode_becomes_one_draw(ctx, drawn):
    gl.glShadeModel(gl.GL_FLAT)
    for i in range(3):
        gl.glPushMatrix()
        gl.glTranslated(i, 0, 0)
        _tri(gl.GL_TRIANGLES, [(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(1, 0, 0), (0, 1, 0), (0, 0, 1)])
        gl.glPopMatrix()
    assert drawn == []  # deferred
    img = gl.current_context().read_color()
    assert img.shape == (6, 8, 4)
    assert len(drawn) == 1
    d = drawn[0]
    assert d["state"].shade_model == "flat"
    # three modelviews in one batch: positions arrive in eye space with an identity modelview
    np.testing.assert_array_equal(d["state"].eye_from_object, np.eye(4))
    np.testing.assert_array_equal(d["positions"][:, 0], [0, 1, 0, 1, 2, 1, 2, 3, 2])
    assert d["triangles"].tolist() == [[0, 1, 2], [3, 4, 5], [6, 7, 8]]
    assert d["colors"].dtype == np.float32 and d["colors"].shape == (9, 4)


def test_one_modelview_is_passed_to_the_pipeline(ctx, drawn):
    gl.glTranslated(5, 0, 0)
    gl.glColor3f(0.25, 0.5, 2.0)
    _tri(gl.GL_TRIANGLES, [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    _tri(gl.GL_TRIANGLE_FAN, [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)])
    gl.glFinish()
    assert len(drawn) == 1
    d = drawn[0]
    assert d["state"].eye_from_object[0, 3] == 5
    assert d["positions"].shape == (7, 4) and (d["positions"][:, 3] == 1).all()
    assert d["colors"] is None and d["state"].color == (0.25, 0.5, 1.0, 1.0)  # clamped
    assert d["triangles"].tolist() == [[0, 1, 2], [3, 4, 5], [3, 5, 6]]


def test_state_changes_split_batches(ctx, drawn):
    tri = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
    _tri(gl.GL_TRIANGLES, tri)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _tri(gl.GL_TRIANGLES, tri)
    gl.glDepthFunc(gl.GL_LESS)  # no change: same batch
    _tri(gl.GL_TRIANGLES, tri)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    _tri(gl.GL_TRIANGLES, tri)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)  # flushes
    assert [len(d["triangles"]) for d in drawn] == [1, 2, 1]
    assert [d["state"].depth_test for d in drawn] == [False, True, True]
    _tri(gl.GL_TRIANGLES, tri)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(1, 1, 2, 2)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glCullFace(gl.GL_FRONT)
    gl.glFrontFace(gl.GL_CW)
    gl.glDepthMask(False)
    gl.glViewport(1, 2, 3, 4)
    gl.glDepthRange(0.5, 0.25)
    _tri(gl.GL_TRIANGLES, tri)
    gl.glFlush()
    s = drawn[-1]["state"]
    assert (s.scissor, s.cull_face, s.front_face, s.depth_write, s.viewport, s.depth_range) == (
        (1, 1, 2, 2), "front", "cw", False, (1, 2, 3, 4), (0.5, 0.25))
    assert drawn[-2]["state"].scissor is None and drawn[-2]["state"].cull_face is None


def test_vertex_variants_and_colours(ctx, drawn):
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    gl.glColor3ub(255, 0, 0)
    gl.glVertex2f(0, 0)
    gl.glColor4f(0, 1, 0, 0.5)
    gl.glVertex3dv(np.array([1.0, 0, 0]))
    gl.glColor3fv([0, 0, 1])
    gl.glVertex4f(0, 2, 0, 2)
    gl.glColor4ubv((0, 255, 0, 255))
    gl.glVertex((1, 1, 0))
    gl.glEnd()
    gl.glFlush()
    d = drawn[0]
    np.testing.assert_array_equal(d["positions"], [[0, 0, 0, 1], [1, 0, 0, 1], [0, 2, 0, 2], [1, 1, 0, 1]])
    np.testing.assert_array_equal(d["colors"], [[1, 0, 0, 1], [0, 1, 0, 0.5], [0, 0, 1, 1], [0, 1, 0, 1]])
    assert d["triangles"].tolist() == [[0, 1, 2], [2, 1, 3]]


def test_non_finite_vertices_drop_their_primitives(ctx, drawn):
    # As Mesa does: a triangle with a NaN or infinite vertex draws nothing, its neighbours draw.
    _tri(gl.GL_TRIANGLE_STRIP, [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (np.nan, 2, 0), (1, 2, 0), (0, 3, 0)])
    gl.glFlush()
    assert drawn[0]["triangles"].tolist() == [[0, 1, 2], [2, 1, 3]]
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex4f(0, 0, 0, np.inf)
    gl.glVertex3f(1, 0, 0)
    gl.glVertex3f(0, 1, 0)
    gl.glEnd()
    gl.glFlush()
    assert len(drawn) == 1


def test_nan_and_out_of_range_colours_are_clamped(ctx, drawn):
    _tri(gl.GL_TRIANGLES, [(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(np.nan, 2, -1), (0, 0, 0), (1, 1, 1)])
    gl.glFlush()
    np.testing.assert_array_equal(drawn[0]["colors"][0], [1, 1, 0, 1])  # NaN -> 1 as llvmpipe shows


def test_empty_viewport_or_scissor_draws_nothing(ctx, drawn):
    gl.glViewport(0, 0, 0, 5)
    _tri(gl.GL_TRIANGLES, [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    gl.glViewport(0, 0, 5, 5)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(0, 0, 0, 0)
    _tri(gl.GL_TRIANGLES, [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    gl.glFlush()
    assert drawn == []


def test_client_arrays(ctx, drawn):
    # interleaved x, y, z, pad as float32 with a 16-byte stride; colours as bytes
    verts = np.array([[0, 0, 0, 9], [1, 0, 0, 9], [0, 1, 0, 9], [1, 1, 0, 9]], dtype=np.float32)
    cols = np.array([[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 255]], dtype=np.uint8)
    gl.glVertexPointer(3, gl.GL_FLOAT, 16, verts)
    gl.glColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, cols)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)  # not enabled: nothing, no error (as Mesa)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, 1, 3)
    verts[3, 0] = 7  # read at draw time, as GL reads client memory
    gl.glDrawElements(gl.GL_QUADS, 4, gl.GL_UNSIGNED_SHORT, [0, 1, 3, 2])
    gl.glDrawElementsui(gl.GL_TRIANGLES, np.array([3, 2, 1]))
    gl.glFlush()
    assert len(drawn) == 1
    d = drawn[0]
    pos, col, tri = d["positions"], d["colors"], d["triangles"]
    assert len(tri) == 4  # 1 from the strip, 2 from the quad, 1 triangle
    np.testing.assert_array_equal(pos[tri[0], 0], [1, 0, 1])  # vertices 1, 2, 3 (x before the change)
    # the quad 0, 1, 3, 2 as (0, 1, 2) and (1, 3, 2), with vertex 3's new x
    np.testing.assert_array_equal(pos[tri[1:3], 0], [[0, 1, 0], [1, 7, 0]])
    np.testing.assert_array_equal(pos[tri[3], 0], [7, 0, 1])
    np.testing.assert_allclose(col[tri[0]][:, :3], [[0, 1, 0], [0, 0, 1], [1, 1, 1]])
    assert (col[:, 3] == 1).all()
    assert (pos[:, 3] == 1).all()


def test_client_array_reads_past_the_end_are_refused(ctx, drawn):
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_DOUBLE, 0, np.zeros((3, 3)))
    with pytest.raises(gl.GLError) as e:
        gl.glDrawArrays(gl.GL_TRIANGLES, 1, 3)
    assert e.value.err == gl.GL_INVALID_OPERATION
    with pytest.raises(gl.GLError):
        gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, [0, 1, 5])
    with pytest.raises(gl.GLError):
        gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_INT, [0, 1, 2])
    gl.glFlush()
    assert drawn == []


def test_vertex_pointer_variants(ctx, drawn):
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointerd([[0, 0], [1, 0], [0, 1]])  # size 2 from the shape: z = 0, w = 1
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glFlush()
    np.testing.assert_array_equal(drawn[0]["positions"], [[0, 0, 0, 1], [1, 0, 0, 1], [0, 1, 0, 1]])


# -- pixels without the pipeline ----------------------------------------------------------------


def test_clear_and_read_pixels_shapes(ctx):
    gl.glClearColor(1, 0, 0, 1)
    gl.glClearDepth(0.5)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(1, 0, 1, 1)
    gl.glClearColor(0, 1, 0, 1)
    gl.glDepthMask(False)  # glClear honours the depth mask
    gl.glClearDepth(0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    rgba = gl.glReadPixels(0, 0, 8, 6, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    assert isinstance(rgba, bytes) and len(rgba) == 8 * 6 * 4
    img = np.frombuffer(rgba, np.uint8).reshape(6, 8, 4)  # bottom-up rows
    assert img[0, 1].tolist() == [0, 255, 0, 255] and img[0, 0].tolist() == [255, 0, 0, 255]
    assert img[1, 1].tolist() == [255, 0, 0, 255]
    assert len(gl.glReadPixels(0, 0, 5, 3, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)) == 45  # tightly packed
    f = gl.glReadPixels(0, 0, 8, 6, gl.GL_RGBA, gl.GL_FLOAT)
    assert f.dtype == np.float32 and f.shape == (8, 6, 4)  # PyOpenGL's (width, height) shape
    np.testing.assert_array_equal(f.reshape(6, 8, 4), img / np.float32(255))
    d = gl.glReadPixels(0, 0, 8, 6, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
    assert d.shape == (8, 6) and (d == 0.5).all()
    out = np.frombuffer(gl.glReadPixels(6, 4, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8).reshape(4, 4, 4)
    assert (out[2:, :] == 0).all() and (out[:, 2:] == 0).all() and (out[:2, :2, 0] == 255).all()
    top_down = gl.current_context().read_color()
    np.testing.assert_array_equal(top_down, img[::-1])
    assert gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT) == 1  # PyOpenGL sets it for the read


# -- batching does not change the picture (real pipeline) ----------------------------------------

from hypothesis import given, settings, strategies as st  # noqa: E402

_draw = st.fixed_dictionaries({
    "mode": st.sampled_from(["GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_POLYGON"]),
    "verts": st.lists(st.tuples(*[st.floats(-1.2, 1.2)] * 3), min_size=3, max_size=8),
    "colour": st.tuples(*[st.floats(0, 1)] * 3),
    "angle": st.floats(-180, 180),
    "shift": st.tuples(*[st.floats(-0.5, 0.5)] * 3),
    "depth_func": st.sampled_from(["GL_LESS", "GL_LEQUAL", "GL_ALWAYS"]),
    "cull": st.booleans(),
    "flat": st.booleans(),
    "arrays": st.booleans(),
})


def _batching_scene(draws, flush_each):
    with gl.Context(48, 40) as ctx:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-1.5, 1.5, -1.5, 1.5, -2, 2)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        for d in draws:
            gl.glDepthFunc(getattr(gl, d["depth_func"]))
            (gl.glEnable if d["cull"] else gl.glDisable)(gl.GL_CULL_FACE)
            gl.glShadeModel(gl.GL_FLAT if d["flat"] else gl.GL_SMOOTH)
            gl.glPushMatrix()
            gl.glTranslated(*d["shift"])
            gl.glRotated(d["angle"], 0.3, 0.5, 1.0)
            mode = getattr(gl, d["mode"])
            if d["arrays"]:
                gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
                gl.glColor3d(*d["colour"])
                gl.glVertexPointer(3, gl.GL_DOUBLE, 0, np.array(d["verts"]))
                gl.glDrawArrays(mode, 0, len(d["verts"]))
                gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
            else:
                gl.glBegin(mode)
                for i, v in enumerate(d["verts"]):
                    gl.glColor3d(*(np.roll(d["colour"], i)))
                    gl.glVertex3d(*v)
                gl.glEnd()
            gl.glPopMatrix()
            if flush_each:
                gl.glFlush()
        return ctx.read_color(), ctx.read_depth(), ctx.pipeline_draws


@settings(max_examples=30, deadline=None)
@given(st.lists(_draw, min_size=1, max_size=6))
def test_batching_draws_the_same_picture_as_drawing_each_at_once(draws):
    batched = _batching_scene(draws, flush_each=False)
    one_by_one = _batching_scene(draws, flush_each=True)
    np.testing.assert_array_equal(batched[0], one_by_one[0])
    np.testing.assert_array_equal(batched[1], one_by_one[1])
    assert batched[2] <= one_by_one[2]


@settings(max_examples=200, deadline=None)
@given(st.floats(-720, 720), st.tuples(*[st.floats(-1e3, 1e3)] * 3), st.tuples(*[st.floats(-1e3, 1e3)] * 3))
def test_translate_rotate_scale_equal_raster_transform(angle, axis, v):
    from raster import transform

    with gl.Context(2, 2):
        gl.glTranslated(*v)
        gl.glRotated(angle, *axis)
        gl.glScaled(*v)
        got = _top()
    expect = transform.translate(*v)
    if any(a != 0 for a in axis):  # GL and raster.transform agree but for the zero axis
        expect = expect @ transform.rotate(angle, *axis)
    expect = expect @ transform.scale(*v)
    np.testing.assert_allclose(got, expect, rtol=1e-12, atol=1e-12 * (1 + np.abs(expect).max()))


def test_non_finite_matrix_arguments_give_non_finite_matrices(ctx, drawn):
    gl.glPushMatrix()
    gl.glTranslated(np.inf, 0, 0)
    assert np.isinf(_top()[0, 3])
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glRotated(np.nan, 0, 0, 1)
    assert np.isnan(_top()).any()
    _tri(gl.GL_TRIANGLES, [(0, 0, 0), (1, 0, 0), (0, 1, 0)])  # draws nothing, raises nothing
    gl.glPopMatrix()
    gl.glFlush()
    assert drawn == []
