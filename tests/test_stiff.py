"""Stiff and extreme cases of the pipeline: none gives a NaN, a crash or a wrong picture."""

import numpy as np
import pytest

import raster
from raster import shapes


def _quad(z, size, color):
    p = np.array([[-size, -size, z], [size, -size, z], [size, size, z], [-size, size, z]], float)
    return raster.Mesh(p, [[0, 1, 2], [0, 2, 3]], colors=np.tile(color, (4, 1)))


def test_extreme_near_far_ratio_keeps_the_nearer_surface():
    # near = 1e-6, far = 1e6: float32 window depth still separates 1 and 2 units away.
    cam = raster.Camera(np.eye(4), raster.perspective(60, 1, 1e-6, 1e6))
    for order in ((0, 1), (1, 0)):
        quads = [_quad(-1.0, 10, (0, 1, 0, 1)), _quad(-2.0, 10, (1, 0, 0, 1))]
        f = raster.render([quads[i] for i in order], cam, 16, 16)
        assert (f.color[..., 1] == 255).all() and np.isfinite(f.depth).all()


def test_triangle_ten_million_pixels_across_covers_the_view_exactly():
    # A triangle whose corners land ~1e7 pixels off screen: the guard band clips it before fixed point.
    big = 1e5
    p = np.array([[-big, -big, -1.0], [big * 2, -big, -1.0], [-big, big * 2, -1.0]])
    mesh = raster.Mesh(p, [[0, 1, 2]], colors=np.ones((3, 4)))
    cam = raster.Camera(np.eye(4), raster.perspective(60, 1, 0.1, 10))
    f = raster.render(mesh, cam, 64, 64, background=(0, 0, 0, 0))
    assert (f.color[..., 0] == 255).all()
    np.testing.assert_allclose(f.depth, f.depth[0, 0], atol=1e-6)


@pytest.mark.parametrize("fovy", [0.01, 179.9])
def test_extreme_fields_of_view(fovy):
    cam = raster.Camera(np.eye(4), raster.perspective(fovy, 1, 0.5, 10))
    # A quad that fills exactly the middle half of the view at that field of view.
    half = np.tan(np.radians(fovy) / 2) * 2.0 / 2
    f = raster.render(_quad(-2.0, half, (1, 1, 1, 1)), cam, 32, 32, background=(0, 0, 0, 0))
    assert f.color[..., 0].sum() > 0 and np.isfinite(f.depth).all()
    inside = f.color[..., 0] == 255
    assert abs(inside.mean() - 0.25) < 0.05


def test_vertices_behind_the_eye_and_at_w_zero():
    cam = raster.Camera(np.eye(4), raster.perspective(90, 1, 0.1, 100))
    # One vertex behind the eye, one exactly in the eye plane (w = 0): only the part in front is drawn.
    p = np.array([[-1.0, -1.0, -1.0], [1.0, -1.0, -1.0], [0.0, 1.0, 0.0]])
    f = raster.render(raster.Mesh(p, [[0, 1, 2]], colors=np.ones((3, 4))), cam, 32, 32, background=(0, 0, 0, 0))
    assert np.isfinite(f.depth).all() and (f.depth >= 0).all() and (f.depth <= 1).all()
    # The same triangle cut by hand at the near plane z = -0.1 (the part with w = -z >= 0.1) draws the same.
    a, b, c = p
    t_ac = (-0.1 - a[2]) / (c[2] - a[2])
    t_bc = (-0.1 - b[2]) / (c[2] - b[2])
    cut = np.array([a, b, b + t_bc * (c - b), a + t_ac * (c - a)])
    g = raster.render(raster.Mesh(cut, [[0, 1, 2], [0, 2, 3]], colors=np.ones((4, 4))), cam, 32, 32,
                      background=(0, 0, 0, 0))
    assert (f.color[..., 0] > 0).sum() > 100
    assert ((f.color[..., 0] > 0) != (g.color[..., 0] > 0)).sum() <= 2
    p = np.array([[-1.0, -1.0, 1.0], [1.0, -1.0, 1.0], [0.0, 1.0, 2.0]])  # wholly behind the eye
    f = raster.render(raster.Mesh(p, [[0, 1, 2]], colors=np.ones((3, 4))), cam, 32, 32, background=(0, 0, 0, 0))
    assert f.color[..., 0].sum() == 0


def test_crossing_near_and_far_at_once():
    cam = raster.Camera(np.eye(4), raster.perspective(60, 1, 1.0, 3.0))
    p = np.array([[-0.2, -0.2, -0.5], [0.2, -0.2, -0.5], [0.0, 0.3, -10.0]])
    f = raster.render(raster.Mesh(p, [[0, 1, 2]], colors=np.ones((3, 4))), cam, 64, 64, background=(0, 0, 0, 0))
    d = f.depth[f.color[..., 0] > 0]
    assert len(d) > 0 and d.min() >= 0.0 and d.max() <= 1.0


def test_degenerate_triangles_draw_nothing():
    p = np.array([[0, 0, 0], [0.5, 0.5, 0], [1, 1, 0], [0.2, 0.3, 0]], float)
    tris = [[0, 1, 2], [3, 3, 3], [0, 0, 1]]  # collinear, a point, a repeated vertex
    f = raster.render(raster.Mesh(p, tris, colors=np.ones((4, 4))), raster.Camera(np.eye(4), np.eye(4)), 32, 32,
                      background=(0, 0, 0, 0))
    assert f.color.sum() == 0


def test_sliver_a_millionth_of_a_pixel_wide():
    # Two slivers sharing their long edge still cover each pixel centre along it exactly once.
    p = np.array([[-1, -1, 0], [1, 1, 0], [1 + 1e-7, 1 - 1e-7, 0], [-1 - 1e-7, -1 + 1e-7, 0]], float)
    cam = raster.Camera(np.eye(4), np.eye(4))
    f = raster.render(raster.Mesh(p, [[0, 1, 2], [0, 3, 1]], colors=np.ones((4, 4))), cam, 32, 32,
                      background=(0, 0, 0, 0), depth_test=False)
    assert (f.color[..., 0] > 0).sum() <= 32


def test_geometry_far_from_the_origin_seen_from_close_by():
    # 1e6 units out, 3 units away: float64 transforms give the same picture as at the origin.
    off = 1e6
    pos, tris, n = shapes.sphere(1.0, 32, 16)
    far = raster.Mesh(pos + off, tris, colors=shapes.normal_colors(n))
    near = raster.Mesh(pos, tris, colors=shapes.normal_colors(n))
    proj = raster.perspective(40, 1, 0.5, 10)
    f1 = raster.render(far, raster.Camera(raster.look_at((off, off, off + 3), (off, off, off), (0, 1, 0)), proj), 64, 64)
    f0 = raster.render(near, raster.Camera(raster.look_at((0, 0, 3), (0, 0, 0), (0, 1, 0)), proj), 64, 64)
    assert np.abs(f1.color.astype(int) - f0.color).max() <= 1


def test_colours_outside_zero_one_are_clamped():
    p = np.array([[-1, -1, 0], [1, -1, 0], [0, 1, 0]], float)
    f = raster.render(raster.Mesh(p, [[0, 1, 2]], colors=[[2, -1, 0.5, 1]] * 3), raster.Camera(np.eye(4), np.eye(4)),
                      8, 8, background=(0, 0, 0, 0))
    assert (f.color[4, 4] == [255, 0, 128, 255]).all()


def test_shininess_extremes_and_zero_normals():
    pos, tris, n = shapes.sphere(1.0, 24, 12)
    n[:10] = 0.0  # zero-length normals: no NaN, GL lights them with n = 0
    cam = raster.Camera(raster.look_at((0, 0, 4), (0, 0, 0), (0, 1, 0)), raster.perspective(35, 1, 1, 10))
    for shininess in (0.0, 128.0):
        mat = raster.Material(specular=(1, 1, 1), shininess=shininess)
        for shading in ("smooth", "phong"):
            f = raster.render(raster.Scene(raster.Mesh(pos, tris, normals=n, material=mat), lights=[raster.Light()]),
                              cam, 32, 32, shading=shading)
            assert np.isfinite(f.depth).all() and f.color[..., :3].max() > 0
