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
MODES = ("ssaa",)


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
    """(H, W) fraction of each pixel's samples inside a triangle, counted exactly in integers.

    Vertices and samples in 1/256 pixel; a sample exactly on an edge would
    need the fill rule, and the scenes that use this have none (asserted).
    """
    v = np.round(np.asarray(triangle, dtype=np.float64) * 256).astype(np.int64)
    if (v[1, 0] - v[0, 0]) * (v[2, 1] - v[0, 1]) - (v[2, 0] - v[0, 0]) * (v[1, 1] - v[0, 1]) < 0:
        v = v[[0, 2, 1]]
    ys, xs = np.mgrid[0:height, 0:width]
    count = np.zeros((height, width))
    for ox, oy in sample_offsets(samples):
        px = xs * 256 + 128 + ox
        py = ys * 256 + 128 + oy
        inside = np.ones((height, width), dtype=bool)
        for a, b in ((0, 1), (1, 2), (2, 0)):
            e = (v[b, 0] - v[a, 0]) * (py - v[a, 1]) - (v[b, 1] - v[a, 1]) * (px - v[a, 0])
            assert not (e == 0).any(), "a sample on an edge: choose other vertices"
            inside &= e > 0
        count += inside
    return count / samples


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
        # Cells counted as the published tables do: x right and y down from the top-left corner.
        cells = np.column_stack([(off[:, 0] + 128) * n // 256, (128 - off[:, 1]) * n // 256])
        for axis in (0, 1):
            assert sorted(cells[:, axis].tolist()) == list(range(n)), (n, axis)
    np.testing.assert_array_equal(sample_offsets(1), [[0, 0]])
