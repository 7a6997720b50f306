"""raster.gl's many-small-draws path: what reaches ``raster.pipeline.draw`` when a scene
pushes, transforms and draws one small mesh many times.

The front end keeps client arrays and index lists converted while their bytes
are unchanged, reuses its draw key while only matrices and draws happen, shares
matrices between stack levels instead of copying them, and takes a batch with
many modelviews to eye space in one kernel (``kernels.matrix``).  Each test
here fails if one of those shortcuts changes what GL would draw.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import raster.gl as gl
from kernels import matrix as matrix_kernel
from raster import shapes, transform

# The ``ctx`` and ``drawn`` fixtures are in tests/conftest.py.


def _cube():
    pos, tris, normals = shapes.cube(0.5)
    return (np.ascontiguousarray(pos, np.float32), np.ascontiguousarray(tris.ravel(), np.uint32),
            np.ascontiguousarray(shapes.normal_colors(normals), np.float32))


def _arrays(pos, colors):
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, colors)


def _placements(n):
    rng = np.random.default_rng(3)
    return [(float(x), float(y), float(z), float(a)) for x, y, z, a in
            zip(*rng.uniform(-2, 2, (3, n)), rng.uniform(0, 360, n))]


def _object_rows(pos):
    return np.concatenate([pos.astype(np.float64), np.ones((len(pos), 1))], axis=1)


def test_many_cube_draws_become_one_batch_in_eye_space(ctx, drawn):
    pos, idx, colors = _cube()
    _arrays(pos, colors)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslated(0.0, 0.0, -6.0)
    expected = []
    for x, y, z, a in _placements(40):
        gl.glPushMatrix()
        gl.glTranslatef(x, y, z)
        gl.glRotatef(a, 1.0, 1.0, 0.0)
        gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
        gl.glPopMatrix()
        x, y, z, a = np.array((x, y, z, a), np.float32).tolist()  # glTranslatef, glRotatef: GLfloat
        expected.append(transform.translate(0, 0, -6) @ transform.translate(x, y, z) @ transform.rotate(a, 1, 1, 0))
    gl.glFinish()
    assert len(drawn) == 1 and ctx.segments_drawn == 40
    d = drawn[0]
    np.testing.assert_array_equal(d["state"].eye_from_object, np.eye(4))
    rows = _object_rows(pos)
    want = np.concatenate([rows @ m.T for m in expected])
    np.testing.assert_allclose(d["positions"], want, rtol=1e-12, atol=1e-12)
    n = len(pos)
    want_tris = np.concatenate([idx.reshape(-1, 3).astype(np.int64) + k * n for k in range(40)])
    np.testing.assert_array_equal(d["triangles"], want_tris)
    np.testing.assert_array_equal(d["colors"], np.tile(colors, (40, 1)))


def test_push_shares_and_the_matrix_below_is_unchanged(ctx):
    gl.glTranslated(1.0, 2.0, 3.0)
    below = gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX).copy()
    gl.glPushMatrix()
    gl.glRotated(30.0, 0.0, 0.0, 1.0)
    gl.glScaled(2.0, 3.0, 4.0)
    gl.glTranslated(-1.0, 0.5, 0.25)
    gl.glPopMatrix()
    np.testing.assert_array_equal(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), below)


def test_client_arrays_and_indices_are_read_at_each_draw(ctx, drawn):
    # The converted copies are reused only while the caller's bytes are the same.
    pos = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], dtype=np.float32)
    colors = np.array([[1, 0, 0, 1]] * 4, dtype=np.float32)
    idx = np.array([0, 1, 2], dtype=np.uint32)
    _arrays(pos, colors)
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, idx)
    pos[0, 0] = -1.0
    colors[1] = (0, 0, 1, 1)
    idx[:] = (1, 3, 2)
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, idx)
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, idx)  # unchanged: the kept copies
    pos[3, 1] = 5.0  # after the draws: changes none of them
    gl.glFlush()
    d = drawn[0]
    p, t, c = d["positions"], d["triangles"], d["colors"]
    assert len(t) == 3
    np.testing.assert_array_equal(p[t[0], :2], [[0, 0], [1, 0], [0, 1]])
    np.testing.assert_array_equal(p[t[1], :2], [[1, 0], [1, 1], [0, 1]])
    np.testing.assert_array_equal(p[t[2], :2], p[t[1], :2])
    assert p[t[0][0], 0] == 0.0 and p[t[1][0] - 1, 0] == -1.0  # segment 2 has the changed vertex 0
    np.testing.assert_array_equal(c[t[0][1]], [1, 0, 0, 1])
    np.testing.assert_array_equal(c[t[1][0]], [0, 0, 1, 1])


def test_pointers_set_again_each_frame_keep_the_copy_only_while_the_bytes_match(ctx, drawn):
    # A program sets its pointers every frame: the kept copy moves to the new pointer and is
    # used while the bytes are the same, whatever array object holds them.
    pos = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float32)
    colors = np.array([[1, 0, 0, 1]] * 3, dtype=np.float32)
    idx = np.array([0, 1, 2], dtype=np.uint32)
    frames = [pos, pos.copy(), pos + np.float32(2.0), pos.copy()]  # same, same bytes, changed, back
    for p in frames:
        _arrays(p, colors)
        gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, idx)
        gl.glFlush()
    got = [d["positions"][d["triangles"][0], :3] for d in drawn]
    for p, g in zip(frames, got):
        np.testing.assert_array_equal(g, p.astype(np.float64))
    # A big index list of GL_TRIANGLES keeps its own type and is copied at the draw.
    n = 3000
    big = np.ascontiguousarray(np.random.default_rng(0).uniform(-1, 1, (n, 3)), dtype=np.float32)
    order = np.arange(n, dtype=np.uint32)[::-1].copy()
    _arrays(big, np.ones((n, 4), np.float32))
    gl.glDrawElements(gl.GL_TRIANGLES, n, gl.GL_UNSIGNED_INT, order)
    order[:] = 0  # after the draw: changes nothing
    gl.glFlush()
    t = drawn[-1]["triangles"]
    np.testing.assert_array_equal(t.ravel(), np.arange(n)[::-1])


def test_the_same_indices_under_another_mode_are_not_confused(ctx, drawn):
    pos = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], dtype=np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    idx = np.array([0, 1, 2, 3], dtype=np.uint16)
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_SHORT, idx)
    gl.glDrawElements(gl.GL_TRIANGLE_STRIP, 4, gl.GL_UNSIGNED_SHORT, idx)
    gl.glDrawElements(gl.GL_TRIANGLE_FAN, 4, gl.GL_UNSIGNED_SHORT, idx)
    gl.glFlush()
    t = drawn[0]["triangles"]
    # segments of 3, 4 and 4 vertices (a draw reads the vertices its indices reach)
    assert t.tolist() == [[0, 1, 2], [3, 4, 5], [5, 4, 6], [7, 8, 9], [7, 9, 10]]


def test_projection_changes_between_draws_split_the_batch(ctx, drawn):
    pos, idx, colors = _cube()
    _arrays(pos, colors)
    gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glScaled(0.5, 0.5, 0.5)  # a matrix call only: the draw key must still see it
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    gl.glPopMatrix()  # the same matrix on top again: same batch
    gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
    gl.glFlush()
    assert len(drawn) == 2
    np.testing.assert_array_equal(drawn[0]["state"].clip_from_eye, np.eye(4))
    np.testing.assert_array_equal(drawn[1]["state"].clip_from_eye, np.diag([0.5, 0.5, 0.5, 1.0]))
    assert len(drawn[1]["triangles"]) == 2 * len(drawn[0]["triangles"])


def test_state_calls_between_cached_draws_split_the_batch(ctx, drawn):
    pos, idx, colors = _cube()
    _arrays(pos, colors)
    for cap in (None, gl.GL_DEPTH_TEST, gl.GL_CULL_FACE):
        if cap is not None:
            gl.glEnable(cap)
        gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
    gl.glEnable(gl.GL_BLEND)
    with pytest.raises(NotImplementedError):
        gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
    gl.glDisable(gl.GL_BLEND)
    gl.glFlush()
    assert [(d["state"].depth_test, d["state"].cull_face) for d in drawn] == [
        (False, None), (True, None), (True, "back")]


def test_non_finite_modelviews_drop_only_their_draws(ctx, drawn):
    pos, idx, colors = _cube()
    _arrays(pos, colors)
    for k in range(5):
        gl.glPushMatrix()
        gl.glTranslated(np.nan if k in (1, 3) else float(k), 0.0, 0.0)
        gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
        gl.glPopMatrix()
    gl.glFlush()
    assert len(drawn) == 1
    x = drawn[0]["positions"][:, 0].reshape(3, -1)
    np.testing.assert_allclose(x - pos[:, 0], np.repeat([[0.0], [2.0], [4.0]], len(pos), axis=1))
    gl.glPushMatrix()
    gl.glTranslated(np.inf, 0.0, 0.0)
    gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
    gl.glPopMatrix()
    gl.glFlush()
    assert len(drawn) == 1  # all dropped: no pipeline call


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(st.floats(-360, 360), *[st.floats(-10, 10)] * 3), min_size=1, max_size=8))
def test_eye_positions_match_numpy(steps):
    rng = np.random.default_rng(len(steps))
    mats = [np.eye(4)]
    for angle, x, y, z in steps:
        m = mats[-1] @ transform.translate(x, y, z)
        if (x, y, z) != (0, 0, 0):
            m = m @ transform.rotate(angle, x, y, z)
        mats.append(m)
    mats = np.ascontiguousarray(np.stack(mats))
    counts = rng.integers(0, 5, len(mats))
    pos = rng.normal(size=(int(counts.sum()), 4))
    which = np.repeat(np.arange(len(mats), dtype=np.int64), counts)
    out = np.empty_like(pos)
    matrix_kernel.eye_positions(pos, which, mats, out)
    want = np.einsum("nij,nj->ni", mats[which], pos)
    np.testing.assert_allclose(out, want, rtol=1e-12, atol=1e-12 * (1 + np.abs(want).max(initial=0)))


def test_one_mesh_with_a_colour_per_draw(ctx, drawn):
    # The same arrays in every draw but glColor changing between them: the colours are per segment.
    pos, idx, _ = _cube()
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    shades = [(1.0, 0.0, 0.0), (0.0, 2.0, 0.0), (0.0, 0.0, 0.5)]
    for k, rgb in enumerate(shades):
        gl.glColor3f(*rgb)
        gl.glPushMatrix()
        gl.glTranslated(float(k), 0.0, 0.0)
        gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
        gl.glPopMatrix()
    gl.glFlush()
    assert len(drawn) == 1
    c = drawn[0]["colors"].reshape(3, len(pos), 4)
    np.testing.assert_array_equal(c[:, 0, :3], [(1, 0, 0), (0, 1, 0), (0, 0, 0.5)])  # clamped
    assert (c == c[:, :1]).all()


@pytest.mark.parametrize("load", ["glLoadMatrixd", "glLoadMatrixf", "glMultMatrixd"])
def test_loaded_matrices_take_the_per_object_calls(ctx, load):
    # glLoadMatrix reads column-major memory; what it puts on the stack must still take the
    # closed-form calls (kernels.matrix wants C-order float64).
    m = transform.look_at((1.0, 2.0, 3.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    getattr(gl, load)(np.ascontiguousarray(m.T, dtype=np.float32 if load.endswith("f") else np.float64))
    gl.glTranslated(1.0, -2.0, 0.5)
    gl.glRotated(33.0, 0.0, 1.0, 1.0)
    gl.glScaled(2.0, 1.0, 0.5)
    base = np.asarray(m.T, dtype=np.float32).astype(np.float64).T if load.endswith("f") else m
    want = base @ transform.translate(1.0, -2.0, 0.5) @ transform.rotate(33.0, 0.0, 1.0, 1.0) @ transform.scale(2.0, 1.0, 0.5)
    np.testing.assert_allclose(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX).T, want, rtol=1e-12, atol=1e-12)


def _big_lit_mesh(n):
    rng = np.random.default_rng(11)
    pos = np.ascontiguousarray(rng.uniform(-1, 1, (n, 3)), dtype=np.float32)
    normals = np.ascontiguousarray(rng.normal(size=(n, 3)), dtype=np.float32)
    colors = np.ascontiguousarray(rng.uniform(0, 1, (n, 4)), dtype=np.float32)
    return pos, normals, colors


@pytest.mark.parametrize("memcmp", [True, False], ids=["memcmp", "numpy"])
@pytest.mark.parametrize("mode, index_type", [(gl.GL_TRIANGLES, np.uint32), (gl.GL_TRIANGLES, np.uint16),
                                               (gl.GL_TRIANGLE_STRIP, np.uint32)])
def test_big_arrays_redrawn_each_frame_draw_their_new_contents(ctx, drawn, monkeypatch, memcmp, mode, index_type):
    # Arrays beyond geometry.MEMCMP_BYTES and index lists beyond ELEMENTS_CACHED are compared
    # in place (libc's memcmp, or NumPy without it) with the copies kept from the last draw.
    from raster.gl import geometry

    if not memcmp:
        monkeypatch.setattr(geometry, "_memcmp", None)
    n = 9000  # 108 KB of positions, 18k-27k indices
    pos, normals, colors = _big_lit_mesh(n)
    rng = np.random.default_rng(12)
    idx = np.ascontiguousarray(rng.integers(0, n, 3 * n), dtype=index_type)
    assert pos.nbytes > geometry.MEMCMP_BYTES and idx.size > geometry.ELEMENTS_CACHED
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl_type = {np.uint32: gl.GL_UNSIGNED_INT, np.uint16: gl.GL_UNSIGNED_SHORT}[index_type]

    def frame():
        _arrays(pos, colors)
        gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
        gl.glDrawElements(mode, idx.size, gl_type, idx)
        gl.glFlush()
        d = drawn[-1]
        return d["positions"][:, :3], d["triangles"], d["normals"], d["colors"]

    def check(got):
        p, t, nrm, col = got
        np.testing.assert_array_equal(p, pos.astype(np.float64))
        np.testing.assert_array_equal(nrm, normals.astype(np.float64))
        np.testing.assert_array_equal(col, colors)
        if mode == gl.GL_TRIANGLES:
            np.testing.assert_array_equal(t.ravel(), idx)
        else:
            np.testing.assert_array_equal(t[:2], [[idx[0], idx[1], idx[2]], [idx[2], idx[1], idx[3]]])
            np.testing.assert_array_equal(t[-1, 2], idx[-1])

    check(frame())
    check(frame())  # unchanged: the kept copies
    pos[-1, 2] = 7.0  # the last byte of each array: a comparison that stops short misses it
    normals[-1, 2] = -3.0
    colors[-1, 3] = 0.25
    idx[-1] = 5
    check(frame())
    pos[0, 0] = -7.0
    idx[0] = 6
    check(frame())
    check(frame())


def test_the_pipeline_gets_the_kept_copies_without_copying_and_leaves_them_unchanged(ctx):
    # One big draw per batch: the flush hands the pipeline the writeable base of the kept
    # read-only arrays; a real draw (clipped: the mesh crosses the near plane) must not write them.
    from raster.gl import geometry

    n = 9000
    pos, normals, colors = _big_lit_mesh(n)
    pos[:, 2] *= 4.0
    idx = np.arange(3 * (n // 3), dtype=np.uint32)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-1, 1, -1, 1, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslated(0.0, 0.0, -2.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    seen = []
    real = geometry.pipeline.draw

    def spy(fb, state, positions, triangles, colors=None, normals=None, texcoords=None):
        seen.append((positions, triangles, normals))
        real(fb, state, positions, triangles, colors, normals=normals, texcoords=texcoords)

    geometry.pipeline.draw = spy
    try:
        for _ in range(2):
            _arrays(pos, colors)
            gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
            gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
            gl.glFinish()
    finally:
        geometry.pipeline.draw = real
    (p0, t0, n0), (p1, t1, n1) = seen
    assert p0 is p1 and t0 is t1 and n0 is n1  # the same kept arrays, no copy per frame
    assert all(a.flags.writeable for a in (p1, t1, n1))
    np.testing.assert_array_equal(p1[:, :3], pos.astype(np.float64))
    np.testing.assert_array_equal(p1[:, 3], 1.0)
    np.testing.assert_array_equal(t1.ravel(), idx)
    np.testing.assert_array_equal(n1, normals.astype(np.float64))


def test_repeated_draws_see_every_change_between_them(ctx, drawn):
    # Draws of one mesh under different modelviews join one run (a segment with a list of
    # modelviews; from its second draw on, a shortcut for the same call again); anything GL
    # reads at the draw that changes between two of them must still reach the picture.
    # Each change comes after three draws, so that the shortcut is armed.
    pos, idx, colors = _cube()
    original = colors.copy()
    _arrays(pos, colors)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    normals = np.ascontiguousarray(np.tile([[0.0, 0.0, 1.0]], (len(pos), 1)), dtype=np.float32)
    gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
    n = idx.size
    at = iter(range(100))

    def draws():
        for _ in range(3):
            gl.glPushMatrix()
            gl.glTranslated(float(next(at)), 0.0, 0.0)
            gl.glDrawElements(gl.GL_TRIANGLES, n, gl.GL_UNSIGNED_INT, idx)
            gl.glPopMatrix()

    draws()
    colors[0] = (0.0, 0.0, 0.0, 1.0)  # in place
    draws()
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glColor3f(0.5, 0.25, 1.0)
    draws()
    gl.glColor3f(1.0, 0.0, 0.0)  # glColor does not count as a state change (no serial)
    draws()
    gl.glEnable(gl.GL_CULL_FACE)  # a state change alone: another batch
    draws()
    gl.glDisable(gl.GL_CULL_FACE)  # and back: a third
    draws()
    idx_before = idx.copy()
    idx[:3] = idx[3:6]  # the indices in place
    draws()
    idx[:] = idx_before
    gl.glFlush()
    draws()  # after a flush: a new batch, not the flushed run
    gl.glEnable(gl.GL_LIGHTING)
    draws()
    gl.glNormal3f(1.0, 0.0, 0.0)  # not read: the normal array is on
    draws()
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    draws()
    gl.glNormal3f(0.0, 1.0, 0.0)  # read now: the current normal
    draws()
    gl.glFlush()
    first, culled, third, second, lit = drawn
    v = len(pos)
    x = first["positions"][:, 0].reshape(-1, v) - pos[:, 0].astype(np.float64)
    np.testing.assert_allclose(x[:, 0], np.arange(12), atol=1e-12)
    c = first["colors"].reshape(-1, v, 4)[:, 0]
    np.testing.assert_array_equal(c[:3], np.tile(original[0], (3, 1)))
    np.testing.assert_array_equal(c[3:6], [(0, 0, 0, 1)] * 3)
    np.testing.assert_array_equal(c[6:9], [(0.5, 0.25, 1.0, 1.0)] * 3)
    np.testing.assert_array_equal(c[9:12], [(1.0, 0.0, 0.0, 1.0)] * 3)
    assert first["state"].cull_face is None and culled["state"].cull_face == "back"
    assert third["state"].cull_face is None
    assert len(culled["positions"]) == 3 * v and len(third["positions"]) == 6 * v
    t = third["triangles"].reshape(6, -1, 3) - (np.arange(6) * v)[:, None, None]
    np.testing.assert_array_equal(t[:3].reshape(3, -1), np.tile(idx_before, (3, 1)))
    np.testing.assert_array_equal(t[3:, 0], np.tile(idx_before[3:6], (3, 1)))
    assert second["state"].lighting is None and len(second["positions"]) == 3 * v
    assert lit["state"].lighting is not None
    nrm = lit["normals"].reshape(-1, v, 3)[:, 0]
    np.testing.assert_allclose(nrm, [(0, 0, 1)] * 6 + [(1, 0, 0)] * 3 + [(0, 1, 0)] * 3, atol=1e-12)
    assert ctx.segments_drawn == 36
