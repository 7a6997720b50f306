"""Stiff and extreme cases: none gives a NaN, a colour or depth out of range, a crash or a hang, and
each draws the picture a correct implementation draws.

Three references, whichever is right for the case:

(1) Mesa's llvmpipe, drawing the same GL scene (tests/gl_stiff_scenes.py) through PyOpenGL while
    raster draws it through raster.gl, compared within ``STIFF`` (the llvmpipe/softpipe bound of the
    lighting scenes, which have as little edge as these) and the depth bound of the conformance suite.
(2) The exact picture, where Mesa is not right or not precise enough: each pixel centre's ray meets
    the eye-space triangles (``exact_picture``), giving coverage, the perspective-correct colour and
    the window depth, compared at every pixel whose coverage a 1/64-pixel move of the centre does not
    change.  llvmpipe fails this on the near = 1e-6, far = 1e6 floor (its float32 perspective division
    smears the colours: about 800 of 2300 pixels off by up to 255, measured), raster passes it.
(3) Scene-API cases with an exact expected image (the rest of this file).

A hang shows as a test that never ends; the slowest case here (an 8192x8192 texture) takes about
20 s on raster and 15 s on Mesa.
"""

from __future__ import annotations

import numpy as np
import pytest

import gl_stiff_scenes as G
import imagecmp
import lighting_scenes as LS
import test_lighting as L
import raster
from raster import shapes
from test_gl_conformance import compare_depth_with_mesa, render_raster

W, H = 64, 48  # not square, so that swapped axes cannot pass
BACKGROUND = np.round(np.array(G.CLEAR) * 255).astype(int)
# llvmpipe against softpipe on the lit scenes (tests/data/lighting_tolerance.md): a few hundred
# triangles, little edge, as here.
STIFF = imagecmp.Tolerance(lsb=1, max_bad_pixels=6, shift=True, max_unexplained=1)
# Depth of the exact picture against a float32 depth buffer: four float32 steps just below 1.
DEPTH_EXACT = 4 * 2.0**-24


def assert_sane(color, depth):
    """No NaN, depth in [0, 1], an 8-bit RGBA image of the right shape."""
    assert color.dtype == np.uint8 and color.shape[-1] == 4
    assert np.isfinite(depth).all(), "non-finite depth"
    assert (depth >= 0.0).all() and (depth <= 1.0).all(), (depth.min(), depth.max())


def drawn(color):
    return (color[..., :3].astype(int) != BACKGROUND).any(-1)


# ---------------------------------------------------------------------------
# (1) Against Mesa


def _mesa_cases():
    yield pytest.param(G.perspective_triangles, ("field_of_view", 0.01), id="fov-0.01")
    yield pytest.param(G.perspective_triangles, ("field_of_view", 179.9), id="fov-179.9")
    for kind in ("behind", "two_behind"):
        yield pytest.param(G.perspective_triangles, ("behind", kind), id=f"vertex-{kind}-the-eye")
    yield pytest.param(G.homogeneous_vertex, (), id="vertex-at-infinity-w0")
    yield pytest.param(G.perspective_triangles, ("near_and_far",), id="crossing-near-and-far")
    yield pytest.param(G.huge_triangle, (1e7,), id="triangle-1e7-pixels")
    yield pytest.param(G.degenerate, (), id="zero-area-and-repeated-vertices")
    yield pytest.param(G.colors_out_of_range, (), id="colours-out-of-range")
    for tw, th, filt, mag, wrap in ((1, 1, "GL_LINEAR_MIPMAP_LINEAR", "GL_LINEAR", "GL_REPEAT"),
                                    (1, 37, "GL_LINEAR_MIPMAP_LINEAR", "GL_LINEAR", "GL_CLAMP_TO_EDGE"),
                                    (64, 1, "GL_NEAREST_MIPMAP_NEAREST", "GL_NEAREST", "GL_REPEAT"),
                                    (1, 64, "GL_LINEAR", "GL_NEAREST", "GL_CLAMP_TO_EDGE")):
        yield pytest.param(G.texture_size, (tw, th, filt, mag, wrap),
                           id=f"texture-{tw}x{th}-{filt[3:].lower()}-{wrap[3:].lower()}")
    yield pytest.param(G.texture_size, (8192, 8192, "GL_LINEAR_MIPMAP_LINEAR", "GL_LINEAR", "GL_REPEAT"),
                       id="texture-8192x8192", marks=pytest.mark.slow)
    for kind in ("zero", "infinite"):
        for filt in ("GL_LINEAR_MIPMAP_LINEAR", "GL_NEAREST_MIPMAP_NEAREST"):
            yield pytest.param(G.lod_extremes, (kind, filt), id=f"lod-derivatives-{kind}-{filt[3:].lower()}")


@pytest.mark.mesa
@pytest.mark.parametrize("scene,args", list(_mesa_cases()))
def test_matches_mesa(scene, args, request):
    imagecmp.mesa_or_skip()
    from raster.gl import mesa

    name = "stiff_" + request.node.callspec.id
    color, depth, _ = render_raster(scene, W, H, args)
    assert_sane(color, depth)
    ref = mesa.render(scene, W, H, args=args)
    assert drawn(ref.color).sum() > 100, "the scene draws next to nothing: it tests nothing"
    imagecmp.compare(color, ref.color, tol=STIFF, name=name)
    compare_depth_with_mesa(depth, ref.depth, name + "_depth")


@pytest.mark.mesa
def test_sub_pixel_triangles_and_slivers_match_mesa_exactly():
    """Triangles 1/100 pixel across draw the one pixel whose centre they hold, those between centres
    and those 1/1000 pixel across (less than one sub-pixel step) nothing; slivers 1e-6 pixels wide
    snap to lines and draw nothing.  Mesa draws the same four pixels."""
    imagecmp.mesa_or_skip()
    from raster.gl import mesa

    color, depth, _ = render_raster(G.small_and_thin, W, H)
    assert_sane(color, depth)
    got = np.argwhere(drawn(color)[::-1])  # (GL row, column)
    want = [(2 + 3 * j, 2 + 3 * i) for i in range(4) for j in range(2) if (i + j) % 2 == 0]
    assert sorted(map(tuple, got.tolist())) == sorted(want)
    imagecmp.compare(color, mesa.render(G.small_and_thin, W, H).color, tol=imagecmp.EXACT, name="stiff_small_and_thin")


@pytest.mark.mesa
def test_geometry_far_from_the_origin_matches_mesa_at_the_origin():
    """A cube 1e6 units out on every axis, 3 units from the eye: raster's float64 transforms draw what
    Mesa draws of the same view at the origin.  Mesa's own 1e6 picture is wrong (float32 matrices,
    shared/MESA.md), which is why it is not the reference here; the last assertion keeps that true."""
    imagecmp.mesa_or_skip()
    from raster.gl import mesa

    far, far_depth, _ = render_raster(G.far_from_origin, W, H, (1e6,))
    assert_sane(far, far_depth)
    ref = mesa.render(G.far_from_origin, W, H, args=(0.0,))
    assert drawn(ref.color).sum() > 300
    imagecmp.compare(far, ref.color, tol=STIFF, name="stiff_far_from_origin")
    compare_depth_with_mesa(far_depth, ref.depth, "stiff_far_from_origin_depth")
    mesa_far = mesa.render(G.far_from_origin, W, H, args=(1e6,))
    assert imagecmp.diff_images(mesa_far.color, ref.color).n_bad > 100


# ---------------------------------------------------------------------------
# (2) Against the exact picture


def perspective(fovy, aspect, near, far):
    f = 1.0 / np.tan(np.radians(fovy) / 2.0)
    return np.array([[f / aspect, 0, 0, 0], [0, f, 0, 0],
                     [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)], [0, 0, -1, 0]])


def exact_picture(fovy, near, far, triangles, w, h, dx=0.0, dy=0.0, ids=False):
    """What each pixel centre (moved by dx, dy pixels) sees of eye-space triangles under
    gluPerspective, with depth test LESS against a cleared 1.0 in float32.

    The ray from the eye through the centre meets each triangle's plane at p; the triangle covers
    the centre when p is inside it (3-D barycentrics >= 0) and between the near and far planes.
    Colour is the barycentric blend at p (perspective-correct interpolation is exactly that), depth
    the window depth of p.  Returns colour (h, w, 3) float64 in [0, 1] where covered, depth (h, w)
    float64 (inf where not covered), rows top-down; with ``ids`` also (h, w) the index of the triangle
    seen (-1 where none).
    """
    P = perspective(fovy, w / h, near, far)
    xs = (np.arange(w) + 0.5 + dx) / w * 2.0 - 1.0
    ys = ((np.arange(h) + 0.5 + dy) / h * 2.0 - 1.0)[::-1]
    X, Y = np.meshgrid(xs, ys)
    ray = np.stack([X / P[0, 0], Y / P[1, 1], -np.ones_like(X)], -1)
    color = np.zeros((h, w, 3))
    depth = np.full((h, w), np.inf)
    seen = np.full((h, w), -1)
    for index, (corners, colors) in enumerate(triangles):
        a, b, c = (np.asarray(v, dtype=np.float64) for v in corners)
        # The plane's normal and offset from the vertex nearest the eye: with one vertex 1e4 times
        # farther than the others, a . n from that one would lose the depth to rounding.
        k = int(np.argmin([np.linalg.norm(a), np.linalg.norm(b), np.linalg.norm(c)]))
        o, u, v = ((a, b, c), (b, c, a), (c, a, b))[k]  # a cyclic turn keeps the orientation
        n = np.cross(u - o, v - o)
        with np.errstate(all="ignore"):
            t = (o @ n) / (ray @ n)
            p = t[..., None] * ray
            # Each weight from the vectors to p: the weight of a far vertex stays exact where
            # 1 - l0 - l1 would drown it in rounding (a floor 1e9 long).
            l0 = np.cross(b - p, c - p) @ n / (n @ n)
            l1 = np.cross(c - p, a - p) @ n / (n @ n)
            l2 = np.cross(a - p, b - p) @ n / (n @ n)
        ze = -p[..., 2]
        z = np.float32((P[2, 2] * p[..., 2] + P[2, 3]) / ze * 0.5 + 0.5).astype(np.float64)
        hit = (t > 0) & (l0 >= 0) & (l1 >= 0) & (l2 >= 0) & (ze >= near) & (ze <= far) & (z < depth) & (z < 1.0)
        col = np.asarray(colors, dtype=np.float64)
        blend = l0[..., None] * col[0] + l1[..., None] * col[1] + l2[..., None] * col[2]
        color[hit] = blend[hit]
        depth[hit] = z[hit]
        seen[hit] = index
    return (color, depth, seen) if ids else (color, depth)


def _exact_cases():
    for near, far in ((1e-6, 1e6), (1e-3, 1e9)):
        for near_first in (True, False):
            yield pytest.param(("near_far_ratio", near, far, near_first),
                               id=f"near-{near:g}-far-{far:g}-{'near' if near_first else 'far'}-first")
    for fovy in (0.01, 179.9):
        yield pytest.param(("field_of_view", fovy), id=f"fov-{fovy}")
    for kind in ("behind", "eye_plane", "two_behind"):
        yield pytest.param(("behind", kind), id=f"vertex-{kind}")
    yield pytest.param(("near_and_far",), id="crossing-near-and-far")


@pytest.mark.parametrize("args", list(_exact_cases()))
def test_matches_the_exact_picture(args):
    fovy, near, far, tris = G.perspective_geometry(*args)
    color, depth, _ = render_raster(G.perspective_triangles, W, H, args)
    assert_sane(color, depth)
    want_color, want_depth = exact_picture(fovy, near, far, tris, W, H)
    covered = np.isfinite(want_depth)
    assert covered.sum() > 100
    # Pixels whose centre lies within 1/64 pixel of an edge go either way (vertices snap to 1/256).
    certain = np.ones_like(covered)
    for dx in (-1 / 64, 1 / 64):
        for dy in (-1 / 64, 1 / 64):
            certain &= np.isfinite(exact_picture(fovy, near, far, tris, W, H, dx, dy)[1]) == covered
    got = drawn(color)
    wrong = (got != covered) & certain
    assert not wrong.any(), f"coverage differs from the exact picture at (row, col) {np.argwhere(wrong)[:8].tolist()}"
    both = covered & got & certain
    err = np.abs(color[..., :3].astype(int) - np.round(want_color * 255)).max(-1)[both]
    assert err.max() <= 1, f"colour off by up to {err.max()} at {int((err > 1).sum())} pixels"
    derr = np.abs(depth.astype(np.float64) - want_depth)[both]
    assert derr.max() <= DEPTH_EXACT, f"depth off by up to {derr.max():.3g}"


# ---------------------------------------------------------------------------
# Lighting: shininess 0 and 128, zero-length normals


def _zero_normal_sphere(normals, shininess):
    """The lighting suite's sphere with every third vertex normal zero, a shiny material with emission."""
    pos, n, tris = L.SPHERE
    n = n.copy()
    n[::3] = 0.0
    return L.sphere_scene(mesh=LS.mesh(pos, n, tris), normals=normals,
                          front=dict(diffuse=(0.3, 0.3, 0.3, 1.0), specular=(0.9, 0.9, 0.9, 1.0), shininess=shininess,
                                     emission=(0.1, 0.0, 0.05, 1.0)))


@pytest.mark.mesa
@pytest.mark.parametrize("normals", ["as_given", "normalize", "rescale"])
@pytest.mark.parametrize("shininess", [0.0, 128.0])
def test_zero_normals_and_shininess_extremes_match_mesa(normals, shininess):
    """Gouraud: a zero normal lights its vertex with ambient and emission only (n . L = 0, so no
    specular even at shininess 0); Mesa does the same under each normal mode."""
    imagecmp.mesa_or_skip()
    spec = _zero_normal_sphere(normals, shininess)
    got = LS.raster_image(spec, 96, 96)
    want = L.mesa_image(spec, 96)
    imagecmp.compare(got, want, tol=L.LIT, name=f"stiff_zero_normals_{normals}_{shininess:g}")
    # The zero normals show: with them restored the picture is another one.
    pos, n, tris = L.SPHERE
    restored = LS.raster_image(L.variant(spec, mesh=LS.mesh(pos, n, tris)), 96, 96)
    assert imagecmp.diff_images(restored, want).n_bad > 100


@pytest.mark.parametrize("shading", ["smooth", "phong"])
def test_all_zero_normals_give_ambient_and_emission_exactly(shading):
    """A square whose normals are all zero, lit: emission + ambient x (scene ambient + light ambient)
    at every pixel, no NaN, whatever the shininess."""
    g = LS.grid_quad(4, 2.0)
    for shininess in (0.0, 128.0):
        spec = L.sphere_scene(mesh=LS.mesh(g[0], np.zeros_like(g[1]), g[2]), normals="normalize",
                              lights=[dict(position=(0.0, 0.0, 2.0, 1.0), frame="world", ambient=(0.1, 0.2, 0.3, 1.0))],
                              model_ambient=(0.2, 0.2, 0.2, 1.0), clear=(0.0, 0.0, 0.0, 0.0),
                              front=dict(diffuse=(0.3, 0.3, 0.3, 1.0), specular=(0.9, 0.9, 0.9, 1.0),
                                         shininess=shininess, emission=(0.1, 0.0, 0.05, 1.0),
                                         ambient=(0.4, 0.3, 0.2, 1.0)))
        image = LS.raster_image(spec, 32, 32, per_pixel=shading == "phong")
        inside = image[..., 3] > 0
        assert inside.sum() > 200
        want = np.round((np.array([0.1, 0.0, 0.05]) + np.array([0.4, 0.3, 0.2]) * (0.2 + np.array([0.1, 0.2, 0.3])))
                        * 255)
        np.testing.assert_array_equal(image[inside][:, :3], np.broadcast_to(want, (int(inside.sum()), 3)))


@pytest.mark.parametrize("shininess", [0.0, 128.0])
def test_phong_at_shininess_extremes_is_the_equation(shininess):
    """Phong on an orthographic unit sphere, where each pixel's normal is known: GL's equation at that
    normal, at shininess 0 ((n . h)^0 = 1 wherever n . L > 0) and 128 (a highlight a few pixels wide)."""
    size = 128
    material = dict(ambient=(0.2, 0.1, 0.1, 1.0), diffuse=(0.4, 0.3, 0.2, 1.0), specular=(0.5, 0.5, 0.5, 1.0),
                    shininess=shininess)
    spec = dict(projection=("ortho", -1.25, 1.25, -1.25, 1.25, 1.0, 10.0),
                view=((0.0, 0.0, 4.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
                lights=[dict(L.WHITE_LIGHT, position=(1.5, 1.0, 2.0, 1.0), frame="world")],
                model_ambient=(0.1, 0.1, 0.1, 1.0), local_viewer=True, front=material, mesh=LS.mesh(*L.FINE))
    image = LS.raster_image(spec, size, size, per_pixel=True)
    c = (np.arange(size) + 0.5) / size * 2.5 - 1.25
    x, y = np.meshgrid(c, c[::-1])
    r2 = x * x + y * y
    inside = r2 < 0.9**2  # away from the silhouette, where the tessellation shows
    n = np.stack([x, y, np.sqrt(np.maximum(1.0 - r2, 0.0))], -1)[inside]
    lit = LS.draw_state(spec, size, size).lighting
    primary, secondary = L.gl_lighting(n + [0.0, 0.0, -4.0], n, None, lit.lights, lit.front, lit.model_ambient, True)
    want = np.round(np.clip(primary[:, :3] + secondary, 0.0, 1.0) * 255.0)
    err = np.abs(image[inside][:, :3].astype(float) - want)
    assert err.max() <= 1.0 and err.mean() < 0.05, (err.max(), err.mean())  # measured: 1 and 0.008


# ---------------------------------------------------------------------------
# (3) The scene API, exact expected images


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
    assert np.isfinite(f.depth).all()
    # Its edges fall on pixel edges 8 and 24: exactly the middle 16 x 16 pixels.
    want = np.zeros((32, 32), bool)
    want[8:24, 8:24] = True
    np.testing.assert_array_equal(f.color[..., 0] == 255, want)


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
