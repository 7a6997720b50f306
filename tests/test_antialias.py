"""Anti-aliasing: coverage against the analytic area per pixel, MSAA against SSAA, shading once,
watertightness and depth per sample, the one-sample image unchanged, bad arguments.

Scenes are drawn in window coordinates (an orthographic camera whose units
are pixels, GL's bottom-left origin), with vertices on multiples of 1/256
pixel so that snapping moves nothing and the analytic area is the area of
exactly the triangle the rasterizer covers.
"""

import numpy as np
import pytest

import raster
from kernels.multisample import sample_offsets

SAMPLES = (4, 8, 16)
MODES = ("msaa", "ssaa")


def _window_camera(width, height):
    return raster.Camera(np.eye(4), raster.ortho(0, width, 0, height, -1, 1))


def _mesh(positions, triangles, color=(1.0, 1.0, 1.0, 1.0), z=0.0):
    pos = np.asarray(positions, dtype=np.float64)
    if pos.shape[1] == 2:
        pos = np.column_stack([pos, np.full(len(pos), z)])
    colors = np.broadcast_to(np.asarray(color, dtype=np.float64), (len(pos), 4))
    return raster.Mesh(pos, np.asarray(triangles), colors=colors)


def _render(meshes, width, height, **kw):
    """Colour (H, W, 4) uint8 bottom-up (row 0 is window row 0), unlit."""
    frame = raster.render(raster.Scene(meshes, lit=False), _window_camera(width, height), width, height,
                          background=(0, 0, 0, 1), **kw)
    return frame.color[::-1]


# -- the analytic covered area of a polygon in each pixel ------------------------------------------

def _clip_half(poly, axis, bound, keep_above):
    """Sutherland-Hodgman of a polygon (list of (x, y)) against x or y >= / <= bound."""
    out = []
    for i in range(len(poly)):
        a, b = poly[i], poly[(i + 1) % len(poly)]
        ina = (a[axis] >= bound) if keep_above else (a[axis] <= bound)
        inb = (b[axis] >= bound) if keep_above else (b[axis] <= bound)
        if ina:
            out.append(a)
        if ina != inb:
            t = (bound - a[axis]) / (b[axis] - a[axis])
            out.append((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
    return out


def _area(poly):
    if len(poly) < 3:
        return 0.0
    x = np.array([p[0] for p in poly])
    y = np.array([p[1] for p in poly])
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def analytic_coverage(triangle, width, height):
    """(H, W) covered fraction of each pixel by a triangle in window coordinates, bottom-up."""
    out = np.zeros((height, width))
    xs = [p[0] for p in triangle]
    ys = [p[1] for p in triangle]
    for y in range(max(int(np.floor(min(ys))), 0), min(int(np.ceil(max(ys))), height)):
        row = _clip_half(_clip_half(list(triangle), 1, y, True), 1, y + 1, False)
        for x in range(max(int(np.floor(min(xs))), 0), min(int(np.ceil(max(xs))), width)):
            out[y, x] = _area(_clip_half(_clip_half(row, 0, x, True), 0, x + 1, False))
    return out


def test_analytic_coverage_helper():
    # Half of a 2x2 square offset by half a pixel: below the diagonal y = x, right of x = 0.5, above y = 0.5.
    sq = [(0.5, 0.5), (2.5, 0.5), (2.5, 2.5)]
    got = analytic_coverage(sq, 3, 3)
    np.testing.assert_allclose(got.sum(), 2.0)
    np.testing.assert_allclose(got[0], [0.125, 0.5, 0.25])
    np.testing.assert_allclose(got[1], [0.0, 0.5, 0.5])


def _fixed(v):
    """Round to a multiple of 1/256 pixel: snapping then moves nothing."""
    return np.round(np.asarray(v, dtype=np.float64) * 256.0) / 256.0


def _half_plane(width, height, angle):
    """A triangle whose one edge crosses the image through its centre at ``angle``; the others far outside."""
    c = np.array([width / 2.0, height / 2.0]) + 0.123
    d = np.array([np.cos(angle), np.sin(angle)])
    n = np.array([-d[1], d[0]])
    far = 4.0 * (width + height)
    return [tuple(_fixed(p)) for p in (c - far * d, c + far * d, c + far * d + far * n)]


# With N samples on an n-rooks pattern (one per row and per column of the 1/N grid), an edge along
# either axis is estimated to within 1/N of the area: the count of samples past a line x = c differs
# from N (1 - c) by less than one.  Edges at any angle: 1/sqrt(N) (the patterns' worst over every line
# through a pixel measures 0.61 to 0.68 / sqrt(N)).  Plus 1/255 for the 8-bit resolve.
LSB = 1.0 / 255.0


def _coverage_error(samples, antialias, triangle, width, height):
    img = _render([_mesh(triangle, [[0, 1, 2]])], width, height, samples=samples, antialias=antialias)
    return img[..., 0] / 255.0 - analytic_coverage(triangle, width, height)


@pytest.mark.parametrize("antialias", MODES)
@pytest.mark.parametrize("samples", SAMPLES)
def test_axis_aligned_edge_within_one_over_n(samples, antialias):
    w, h = 12, 10
    for x in (3.1, 4.37, 5.5, 6.9):
        vertical = [(_fixed(x), -50.0), (60.0, -50.0), (60.0, 60.0)]  # left edge vertical at x
        horizontal = [(-50.0, _fixed(x)), (60.0, _fixed(x)), (60.0, 60.0)]  # bottom edge horizontal at y = x
        for tri in (vertical, horizontal):
            err = _coverage_error(samples, antialias, tri, w, h)
            assert np.abs(err).max() <= 1.0 / samples + LSB, (x, tri, np.abs(err).max())


@pytest.mark.parametrize("antialias", MODES)
def test_edge_error_shrinks_with_samples(antialias):
    w, h = 24, 24
    angles = np.deg2rad([7.0, 23.0, 38.0, 52.0, 66.0, 81.0, 97.0, 133.0, 171.0, 212.0, 256.0, 301.0])
    rms = {}
    for n in (1,) + SAMPLES:
        errs = []
        for a in angles:
            err = _coverage_error(n, antialias, _half_plane(w, h, a), w, h)
            bound = 1.0 if n == 1 else 1.0 / np.sqrt(n) + LSB
            assert np.abs(err).max() <= bound, (n, np.rad2deg(a), np.abs(err).max())
            errs.append(err[np.abs(err) > 0])
        rms[n] = float(np.sqrt(np.mean(np.concatenate(errs) ** 2)))
    assert rms[1] > rms[4] > rms[8] > rms[16], rms


def sample_coverage(triangle, width, height, samples):
    """(H, W) fraction of each pixel's samples inside a triangle (``sample_coverage_planes``)."""
    return sample_coverage_planes(triangle, width, height, samples).mean(axis=0)


def test_triangle_coverage_counts_the_samples_inside():
    # A small triangle: corner pixels see two or three edges.  The resolved value is exactly the
    # fraction of samples inside (rounded to 8 bits), and that is near the covered area.
    tri = [tuple(_fixed(p)) for p in ((2.3, 1.7), (13.6, 4.1), (6.2, 11.8))]
    area = analytic_coverage(tri, 16, 14)
    for n in SAMPLES:
        want = np.floor(sample_coverage(tri, 16, 14, n) * 255 + 0.5)
        for mode in MODES:
            got = _render([_mesh(tri, [[0, 1, 2]])], 16, 14, samples=n, antialias=mode)[..., 0]
            np.testing.assert_array_equal(got, want, err_msg=f"{n} {mode}")
            assert np.abs(got / 255.0 - area).max() <= 3.0 / np.sqrt(n) + LSB


# -- one sample, bad arguments ---------------------------------------------------------------------

def _lit_torus():
    from raster import shapes

    pos, tris, normals = shapes.torus(1.0, 0.35, 24, 12)
    torus = raster.Mesh(pos, tris, normals=normals,
                        material=raster.Material(diffuse=(0.85, 0.6, 0.2), specular=(1, 1, 1), shininess=60))
    scene = raster.Scene([torus], lights=[raster.Light(position=(3, 5, 4, 1))])
    camera = raster.Camera(raster.look_at(eye=(0, 2, 4), at=(0, 0, 0), up=(0, 1, 0)),
                           raster.perspective(fovy=40, aspect=4 / 3, near=0.5, far=20))
    return scene, camera


@pytest.mark.parametrize("antialias", MODES)
def test_one_sample_is_the_plain_image(antialias):
    scene, camera = _lit_torus()
    plain = raster.render(scene, camera, 64, 48)
    one = raster.render(scene, camera, 64, 48, samples=1, antialias=antialias)
    np.testing.assert_array_equal(one.color, plain.color)
    np.testing.assert_array_equal(one.depth, plain.depth)


@pytest.mark.parametrize("bad", [0, 2, 3, 5, 32, -4, 4.0, "4", None, True])
def test_bad_samples(bad):
    scene, camera = _lit_torus()
    with pytest.raises(ValueError, match="samples"):
        raster.render(scene, camera, 8, 8, samples=bad)


@pytest.mark.parametrize("bad", ["fxaa", "MSAA", None, 4])
def test_bad_antialias(bad):
    scene, camera = _lit_torus()
    with pytest.raises(ValueError, match="antialias"):
        raster.render(scene, camera, 8, 8, samples=4, antialias=bad)


def test_sample_patterns():
    # Rotated grid for 4, n-rooks for 8 and 16: one sample per row and column of the 1/N grid,
    # all inside the pixel, distinct, and on the 1/256 fixed-point grid.
    for n in SAMPLES:
        off = sample_offsets(n)
        assert off.shape == (n, 2) and np.abs(off).max() <= 128
        cells = (off + 128) * n // 256
        for axis in (0, 1):
            assert sorted(cells[:, axis].tolist()) == list(range(n)), (n, axis)
    np.testing.assert_array_equal(sample_offsets(1), [[0, 0]])


# -- multisampling against supersampling ------------------------------------------------------------

def _flat_patchwork(seed, width, height, layers=2):
    """Layers of jittered grids of flat-coloured triangles at different depths, small and large ones."""
    rng = np.random.default_rng(seed)
    meshes = []
    for layer in range(layers):
        n = 6 + 5 * layer  # a coarse layer (block path) and a fine one (pixel-by-pixel path)
        gx, gy = np.meshgrid(np.linspace(-2, width + 2, n), np.linspace(-2, height + 2, n))
        pts = np.column_stack([gx.ravel(), gy.ravel()])
        pts += rng.uniform(-0.3, 0.3, pts.shape) * (width / n)
        pts = _fixed(pts)
        tris = []
        for j in range(n - 1):
            for i in range(n - 1):
                a, b, c, d = j * n + i, j * n + i + 1, (j + 1) * n + i, (j + 1) * n + i + 1
                tris += [[a, b, d], [a, d, c]]
        tris = np.array(tris)
        keep = rng.random(len(tris)) < 0.7  # holes, so the layer below shows through
        pos = np.column_stack([pts, np.full(len(pts), -0.5 + 0.4 * layer)])  # later layers nearer
        colors = rng.random((len(pts), 4))
        colors[:, 3] = 1.0
        meshes.append(raster.Mesh(pos, tris[keep], colors=colors))
    return meshes


@pytest.mark.parametrize("samples", SAMPLES)
def test_msaa_and_ssaa_agree_on_flat_geometry(samples):
    # Every sample of a triangle has the triangle's one colour, so shading once or per sample is the
    # same: the two must give the same image, bit for bit (coverage is the same integer test).
    w, h = 40, 32
    meshes = _flat_patchwork(samples, w, h)
    scene = raster.Scene(meshes, lit=False)
    cam = _window_camera(w, h)
    for reversed_z in (False, True) if samples == 4 else (False,):
        kw = dict(shading="flat", reversed_z=reversed_z)
        ms = raster.render(scene, cam, w, h, samples=samples, antialias="msaa", **kw)
        ss = raster.render(scene, cam, w, h, samples=samples, antialias="ssaa", **kw)
        plain = raster.render(scene, cam, w, h, **kw)
        np.testing.assert_array_equal(ms.color, ss.color)
        np.testing.assert_array_equal(ms.depth, ss.depth)  # both the nearest sample's, reversed or not
        assert (ms.color != plain.color).any(axis=-1).mean() > 0.2  # the edges did change


def _stripes(width, height):
    """A quad textured with vertical stripes half a pixel wide, nearest filtering, placed so that each
    pixel centre is in the middle of a white stripe and the black ones lie between the centres."""
    img = np.zeros((height, 2 * width, 4), dtype=np.uint8)
    img[..., 3] = 255
    img[:, 0::2, :3] = 255
    tex = raster.Texture(img, min_filter="nearest", mag_filter="nearest")
    # Texel 2x spans [x + 0.28125, x + 0.78125): pixel x's centre is inside it, and no sample position
    # (multiples of 1/16 pixel) is on a stripe's border, where nearest filtering could go either way.
    x0, x1 = 0.28125, width + 0.28125
    pos = np.array([[x0, 0, 0], [x1, 0, 0], [x1, height, 0], [x0, height, 0]], dtype=float)
    uvs = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float)
    return raster.Mesh(pos, [[0, 1, 2], [0, 2, 3]], uvs=uvs, texture=tex)


@pytest.mark.parametrize("samples", SAMPLES)
def test_msaa_shades_once_per_pixel(samples):
    # MSAA samples the texture once, at the pixel centre: every pixel is white.  SSAA samples it at each
    # sample, and half of them (one per column of the 1/N grid: N/2 columns are white) see black.
    # (Edge rows and columns are left out: 16x has samples on the pixel boundary, outside the quad.)
    w, h = 16, 12
    scene = raster.Scene([_stripes(w, h)], lit=False)
    cam = _window_camera(w, h)
    ms = raster.render(scene, cam, w, h, samples=samples, antialias="msaa").color[1:-1, 1:, :3]
    ss = raster.render(scene, cam, w, h, samples=samples, antialias="ssaa").color[1:-1, 1:, :3]
    assert (ms == 255).all()
    assert (ss == 128).all()  # (N/2 * 255 + N/2) // N


@pytest.mark.parametrize("samples", SAMPLES)
def test_watertight_per_sample(samples):
    # Triangles sharing edges (a fan around a point and a strip, edges at many angles): drawn one at a
    # time into a multisample buffer, every sample inside the union is covered exactly once.
    from raster import pipeline
    from raster.framebuffer import Framebuffer
    from tests.render_helpers import window_state

    w, h = 20, 20
    rng = np.random.default_rng(samples)
    centre = _fixed([10.3, 9.7])
    ring = np.stack([centre + r * np.array([np.cos(t), np.sin(t)])
                     for t, r in zip(np.sort(rng.uniform(0, 2 * np.pi, 9)), rng.uniform(4, 12, 9))])
    pos = _fixed(np.vstack([centre, ring]))
    tris = [[0, 1 + i, 1 + (i + 1) % 9] for i in range(9)]
    total = np.zeros((samples, h, w), dtype=int)
    for tri in tris:
        fb = Framebuffer(w, h, samples=samples)
        fb.clear(color=(0, 0, 0, 0), depth=1.0)
        pipeline.draw(fb, window_state(w, h), pos, [tri])
        color, _ = fb.read_samples(bottom_up=True)
        total += color[..., 0] > 0
    assert total.max() == 1, "a sample covered twice"
    # Inside the fan's polygon (every sample of pixels well inside it) nothing is missing.
    union = np.zeros((samples, h, w), dtype=bool)
    for tri in tris:
        union |= sample_coverage_planes([tuple(p) for p in pos[tri]], w, h, samples)
    np.testing.assert_array_equal(total, union.astype(int))


def sample_coverage_planes(triangle, width, height, samples):
    """(S, H, W) whether each sample is strictly inside a triangle (exact integers; no ties asserted)."""
    v = np.round(np.asarray(triangle, dtype=np.float64) * 256).astype(np.int64)
    if (v[1, 0] - v[0, 0]) * (v[2, 1] - v[0, 1]) - (v[2, 0] - v[0, 0]) * (v[1, 1] - v[0, 1]) < 0:
        v = v[[0, 2, 1]]
    ys, xs = np.mgrid[0:height, 0:width]
    out = []
    for ox, oy in sample_offsets(samples):
        px = xs * 256 + 128 + ox
        py = ys * 256 + 128 + oy
        inside = np.ones((height, width), dtype=bool)
        for a, b in ((0, 1), (1, 2), (2, 0)):
            e = (v[b, 0] - v[a, 0]) * (py - v[a, 1]) - (v[b, 1] - v[a, 1]) * (px - v[a, 0])
            assert not (e == 0).any(), "a sample on an edge: choose other vertices"
            inside &= e > 0
        out.append(inside)
    return np.stack(out)


@pytest.mark.parametrize("antialias", MODES)
@pytest.mark.parametrize("samples", SAMPLES)
def test_depth_per_sample(samples, antialias):
    # Two planes crossing along a slanted line: red in front on one side, green on the other.  With a
    # depth per sample, each pixel on the line mixes them by the fraction of samples each wins, near
    # the analytic area; a depth per pixel would make every pixel all red or all green.
    w, h = 24, 20
    quad = [[0, 1, 2], [0, 2, 3]]
    corners = np.array([[-4, -4], [w + 4, -4], [w + 4, h + 4], [-4, h + 4]], dtype=float)
    # z = 0.05 (x - x0(y)) for red and minus that for green, crossing where x = x0(y) = 9.3 + 0.37 y.
    zr = 0.05 * (corners[:, 0] - 9.3 - 0.37 * corners[:, 1])
    red = raster.Mesh(np.column_stack([corners, zr]), quad, colors=np.tile([1.0, 0, 0, 1], (4, 1)))
    green = raster.Mesh(np.column_stack([corners, -zr]), quad, colors=np.tile([0, 1.0, 0, 1], (4, 1)))
    cam = _window_camera(w, h)
    frame = raster.render(raster.Scene([red, green], lit=False), cam, w, h, samples=samples, antialias=antialias)
    img = frame.color[::-1]
    # Depth is -z in window space here (ortho looks down -z): red is nearer where zr > 0, i.e. right of the line.
    line = [(9.3 + 0.37 * -100, -100.0), (9.3 + 0.37 * 100, 100.0), (200.0, 100.0), (200.0, -100.0)]
    want = analytic_coverage(line[:3], w, h) + analytic_coverage([line[0], line[2], line[3]], w, h)
    got_red = img[..., 0] / 255.0
    np.testing.assert_allclose(img[..., 0].astype(int) + img[..., 1], 255, atol=1)  # only red and green
    mixed = (want > 0.05) & (want < 0.95)
    assert mixed.sum() >= h
    assert ((got_red[mixed] > 0.02) & (got_red[mixed] < 0.98)).mean() > 0.5
    assert np.abs(got_red - want).max() <= 1.0 / np.sqrt(samples) + 2 * LSB


# -- against Mesa: llvmpipe's 4x multisampling through a multisample framebuffer object -------------

def msaa_scene(GL, GLU, width, height, samples):
    """Smooth-coloured and interpenetrating triangles with the depth test, multisampled.

    On raster.gl the context was made with ``samples``.  OSMesa offers no
    multisample visual (its GL_SAMPLE_BUFFERS is 0), so on Mesa the scene
    draws into a multisample framebuffer object and blits (resolves) it to
    the window at the end, as an application would.
    """
    from raster.gl.mesa import multisample_target

    target = multisample_target(GL, width, height, samples)
    GL.glViewport(0, 0, width, height)
    GL.glClearColor(0.1, 0.1, 0.2, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, width, 0, height, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glBegin(GL.GL_TRIANGLES)
    # A large smooth-coloured triangle, behind.
    GL.glColor3f(1.0, 0.2, 0.1)
    GL.glVertex3f(2.3, 3.1, 0.5)
    GL.glColor3f(0.1, 0.9, 0.3)
    GL.glVertex3f(width - 4.6, 9.7, 0.5)
    GL.glColor3f(0.2, 0.3, 1.0)
    GL.glVertex3f(width * 0.4, height - 2.2, 0.5)
    # Two triangles crossing each other in depth.
    GL.glColor3f(1.0, 1.0, 0.0)
    GL.glVertex3f(5.2, height * 0.5, -0.9)
    GL.glVertex3f(width - 3.3, height * 0.3, 0.9)
    GL.glVertex3f(width - 7.1, height * 0.8, 0.9)
    GL.glColor3f(0.0, 1.0, 1.0)
    GL.glVertex3f(width - 2.4, height * 0.55, -0.9)
    GL.glVertex3f(4.1, height * 0.2, 0.9)
    GL.glVertex3f(9.8, height * 0.9, 0.9)
    # Slivers and a tiny triangle.
    GL.glColor3f(1.0, 1.0, 1.0)
    for i in range(6):
        x = 6.0 + 9.37 * i
        GL.glVertex3f(x, 1.2, -0.95)
        GL.glVertex3f(x + 0.45, 1.2, -0.95)
        GL.glVertex3f(x + 3.1, height - 1.7, -0.95)
    GL.glVertex3f(30.2, 30.1, -0.99)
    GL.glVertex3f(30.9, 30.3, -0.99)
    GL.glVertex3f(30.4, 30.8, -0.99)
    GL.glEnd()
    from raster.gl.mesa import resolve_target

    resolve_target(GL, target, width, height)


def _gl_image(scene, width, height, samples, args=()):
    import raster.gl as gl

    with gl.Context(width, height, samples=samples):
        scene(gl, gl, width, height, *args)
        data = gl.glReadPixels(0, 0, width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(height, width, 4)[::-1]


def test_gl_msaa_matches_llvmpipe():
    from tests import imagecmp

    imagecmp.mesa_or_skip()
    from raster.gl import mesa

    w, h = 64, 48
    ref = mesa.render(msaa_scene, w, h, args=(4,)).color
    got = _gl_image(msaa_scene, w, h, 4, (4,))
    one = _gl_image(msaa_scene, w, h, 1, (4,))
    imagecmp.compare(got, ref, imagecmp.Tolerance(lsb=1, max_bad_pixels=0, shift=False, max_unexplained=0),
                     name="gl_msaa4")
    assert (one != ref).any(axis=-1).sum() > 100  # the one-sample image is far from it


def _msaa_disabled_scene(GL, GLU, width, height, samples):
    GL.glDisable(GL.GL_MULTISAMPLE)
    msaa_scene(GL, GLU, width, height, samples)


def test_gl_multisample_disabled_is_the_one_sample_image():
    # GL_MULTISAMPLE off in a multisample context: coverage and depth at the pixel centre, written to
    # every sample, so the resolved image is the one-sample image exactly.
    w, h = 64, 48
    one = _gl_image(msaa_scene, w, h, 1, (4,))
    for n in SAMPLES:
        np.testing.assert_array_equal(_gl_image(_msaa_disabled_scene, w, h, n, (n,)), one)


def test_gl_sample_queries():
    import raster.gl as gl

    for n in (1,) + SAMPLES:
        with gl.Context(8, 8, samples=n):
            assert gl.glGetIntegerv(gl.GL_SAMPLES) == (n if n > 1 else 0)
            assert gl.glGetIntegerv(gl.GL_SAMPLE_BUFFERS) == (1 if n > 1 else 0)
            assert gl.glIsEnabled(gl.GL_MULTISAMPLE)
    for bad in (0, 2, 32, 4.0, True):
        with pytest.raises(ValueError, match="samples"):
            gl.Context(8, 8, samples=bad)


def test_gl_clear_and_read_back_resolve():
    # glClear fills every sample (also inside a scissor box); glReadPixels reads the resolved image.
    import raster.gl as gl

    with gl.Context(16, 8, samples=8) as ctx:
        gl.glClearColor(1.0, 0.0, 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(4, 2, 5, 3)
        gl.glClearColor(0.0, 0.0, 1.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        img = np.frombuffer(gl.glReadPixels(0, 0, 16, 8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE), np.uint8).reshape(8, 16, 3)
        color, _ = ctx.framebuffer.read_samples(bottom_up=True)
    want = np.zeros((8, 16, 3), np.uint8)
    want[..., 0] = 255
    want[2:5, 4:9] = (0, 0, 255)
    np.testing.assert_array_equal(img, want)
    for s in range(8):
        np.testing.assert_array_equal(color[s, ..., :3], want)
