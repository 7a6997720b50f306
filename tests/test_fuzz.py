"""Fuzz: hypothesis draws random scenes and checks the invariants of tests/test_stiff.py and
tests/test_bad_input.py on them.

A scene is a random camera (perspective with near from 1e-6 to 1, far up to 1e12 times near and a
field of view from 0.01 to 179.9 degrees, or orthographic), a random mesh (a few vertices anywhere
from 1e-6 to 1e6 units, degenerate and repeated-vertex triangles, colours outside [0, 1], zero
normals, texture coordinates far outside [0, 1]) and random state (depth function, culling, front
face, shading, lights on or off, a small texture with random filters and wraps, the texture
environment, reversed depth, supersampling).  For each:

- ``render`` raises nothing: every input is valid (invalid ones are drawn on purpose and must be
  refused with ValueError or TypeError naming the argument when the mesh is made);
- depth is finite and in [0, 1], colours are RGBA8;
- a second render gives the same bits;
- culling front and back faces leaves the cleared picture;
- a convex polygon cut into random triangles (a fan from a random inner point, edges split at
  random points), drawn one triangle at a time through a perspective camera, covers each pixel
  centre inside it exactly once and none outside, also when it reaches past the guard band;
- random eye-space triangles crossing the near and far planes and the guard band are the exact
  ray-cast picture of tests/test_stiff.py (coverage, colour within 1 LSB, depth within float32
  rounding) at every pixel the exact picture does not leave to rounding (ties with an edge, the
  near or far plane or the cleared depth; triangles seen edge-on).

The raster kernel is the generic one (``pipeline.draw(..., specialised=False)``): one compiled
variant serves every feature key the fuzzer draws, where the specialised kernel would compile
hundreds; tests/test_determinism.py checks that the two give the same bits.  Runtime is bounded by
small images, few vertices and ``max_examples``.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings, strategies as st

import raster
from raster import pipeline, scene as scene_module, transform

SETTINGS = dict(deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])


@pytest.fixture
def generic_kernel(monkeypatch):
    """The scene API drawing through the generic raster kernel (see the module docstring)."""
    monkeypatch.setattr(scene_module, "draw", functools.partial(pipeline.draw, specialised=False))


finite = dict(allow_nan=False, allow_infinity=False)
magnitudes = st.sampled_from([1e-6, 1e-3, 1.0, 10.0, 1e3, 1e6])


@st.composite
def cameras(draw, scale=1.0):
    """Looking at the origin from 1 to 6 times ``scale`` away (mostly: near planes up to 1 and fields
    of view down to 0.01 degrees can still see nothing of a mesh that size)."""
    direction = np.array(draw(st.tuples(*[st.floats(-1, 1, **finite)] * 3)))
    assume(np.linalg.norm(direction) > 0.1)
    eye = direction / np.linalg.norm(direction) * draw(st.floats(1.0, 6.0)) * scale
    up = (0.0, 1.0, 0.0) if abs(direction[1]) < 0.9 * np.linalg.norm(direction) else (1.0, 0.0, 0.0)
    view = transform.look_at(tuple(eye), (0.0, 0.0, 0.0), up)
    if draw(st.booleans()):
        near = draw(st.sampled_from([1e-6, 1e-3, 0.1, 1.0])) * draw(st.sampled_from([1.0, scale]))
        far = near * draw(st.sampled_from([1e3, 1e6, 1e12]))
        fovy = draw(st.one_of(st.sampled_from([0.01, 179.9]), st.floats(1.0, 170.0)))
        projection = transform.perspective(fovy, draw(st.floats(0.2, 5.0)), near, far)
    else:
        s = scale * draw(st.floats(0.5, 3.0))
        projection = transform.ortho(-s, s, -s, s, -10.0 * scale, 10.0 * scale)
    return raster.Camera(view, projection)


@st.composite
def meshes(draw, n_max=9, scale=None):
    n = draw(st.integers(3, n_max))
    scale = draw(magnitudes) if scale is None else scale
    offset = draw(st.sampled_from([0.0, 0.0, 1.0, 1e6]))
    pos = np.array(draw(st.lists(st.tuples(*[st.floats(-1, 1, **finite)] * 3), min_size=n, max_size=n))) * scale
    pos = pos + offset
    if offset:  # far from the origin, seen from close by: bring it back with the transform
        model = transform.translate(-offset, -offset, -offset)
    else:
        model = np.eye(4)
    m = draw(st.integers(1, 8))
    tris = np.array(draw(st.lists(st.tuples(*[st.integers(0, n - 1)] * 3), min_size=m, max_size=m)))
    colors = np.array(draw(st.lists(st.tuples(*[st.floats(-1, 2, **finite)] * 4), min_size=n, max_size=n)))
    normals = np.array(draw(st.lists(st.tuples(*[st.sampled_from([-1.0, 0.0, 0.3, 1.0])] * 3), min_size=n, max_size=n)))
    uvs = np.array(draw(st.lists(st.tuples(*[st.floats(-3, 3, **finite)] * 2), min_size=n, max_size=n)))
    return pos, tris, colors, normals, uvs, model


FILTERS = ("nearest", "linear", "nearest_mipmap_nearest", "linear_mipmap_nearest", "nearest_mipmap_linear",
           "linear_mipmap_linear")
WRAPS = ("repeat", "clamp", "clamp_to_edge", "mirrored_repeat")


@st.composite
def textures(draw):
    w, h = draw(st.integers(1, 8)), draw(st.integers(1, 8))
    img = np.array(draw(st.lists(st.integers(0, 255), min_size=w * h * 4, max_size=w * h * 4)), np.uint8)
    return raster.Texture(img.reshape(h, w, 4), min_filter=draw(st.sampled_from(FILTERS)),
                          mag_filter=draw(st.sampled_from(FILTERS[:2])), wrap_s=draw(st.sampled_from(WRAPS)),
                          wrap_t=draw(st.sampled_from(WRAPS)), lod_bias=draw(st.sampled_from([0.0, -2.0, 3.0])))


@st.composite
def scenes(draw):
    scale = draw(magnitudes)
    pos, tris, colors, normals, uvs, model = draw(meshes(scale=scale))
    texture = draw(st.one_of(st.none(), textures()))
    material = raster.Material(diffuse=(0.7, 0.5, 0.3, 1.0), specular=(0.8, 0.8, 0.8, 1.0),
                               shininess=draw(st.sampled_from([0.0, 10.0, 128.0])))
    mesh = raster.Mesh(pos, tris, colors=colors if draw(st.booleans()) else None,
                       normals=normals if draw(st.booleans()) else None, material=material,
                       uvs=uvs if texture is not None else None, texture=texture, transform=model)
    lights = draw(st.sampled_from([(), (raster.Light(),), (raster.Light(position=(1, 2, 3, 1)), raster.Light())]))
    options = dict(
        depth_test=draw(st.booleans()),
        depth_func=draw(st.sampled_from(("never", "less", "equal", "lequal", "greater", "notequal", "gequal",
                                         "always"))),
        cull=draw(st.sampled_from((None, "back", "front"))),
        front_face=draw(st.sampled_from(("ccw", "cw"))),
        shading=draw(st.sampled_from(("smooth", "flat", "phong"))),
        texture_env=draw(st.sampled_from(("modulate", "replace", "decal", "blend"))),
        two_side=draw(st.booleans()),
        separate_specular=draw(st.booleans()),
        reversed_z=draw(st.booleans()),
        background=(0.1, 0.2, 0.3, 1.0),
    )
    if draw(st.booleans()):
        options.update(samples=4, antialias="ssaa")
    size = (draw(st.integers(1, 24)), draw(st.integers(1, 24)))
    return raster.Scene([mesh], lights=lights, lit=draw(st.booleans()) or bool(lights)), draw(cameras(scale)), size, options


@settings(max_examples=60, **SETTINGS)
@given(scenes())
def test_random_scenes_keep_the_invariants(generic_kernel, case):
    scene, camera, (w, h), options = case
    f = raster.render(scene, camera, w, h, **options)
    assert f.color.dtype == np.uint8 and f.color.shape == (h, w, 4)
    assert f.depth.dtype == np.float32 and f.depth.shape == (h, w)
    assert np.isfinite(f.depth).all() and (f.depth >= 0).all() and (f.depth <= 1).all()
    g = raster.render(scene, camera, w, h, **options)
    assert np.array_equal(f.color, g.color) and np.array_equal(f.depth.view(np.uint32), g.depth.view(np.uint32))
    # Culling both faces leaves the cleared picture (background colour, cleared depth).
    empty = raster.render(scene, camera, w, h, **dict(options, cull="front_and_back"))
    assert (empty.color == np.floor(np.array(options["background"]) * 255 + 0.5).astype(np.uint8)).all()
    assert (empty.depth == (0.0 if options["reversed_z"] else 1.0)).all()


@settings(max_examples=40, **SETTINGS)
@given(st.integers(0, 2), st.sampled_from(["positions", "colors", "normals", "uvs"]), st.data())
def test_non_finite_input_is_refused_naming_the_argument(kind, name, data):
    pos, tris, colors, normals, uvs, _ = data.draw(meshes())
    arrays = dict(positions=pos, colors=colors, normals=normals, uvs=uvs)
    row = data.draw(st.integers(0, len(pos) - 1))
    arrays[name] = arrays[name].copy()
    arrays[name][row, data.draw(st.integers(0, arrays[name].shape[1] - 1))] = (np.nan, np.inf, -np.inf)[kind]
    with pytest.raises(ValueError, match=f"{name} row {row} is not finite"):
        raster.Mesh(arrays["positions"], tris, colors=arrays["colors"], normals=arrays["normals"], uvs=arrays["uvs"])


# ---------------------------------------------------------------------------
# Watertightness through the whole pipeline


@st.composite
def split_polygons(draw):
    """A convex polygon (points on an ellipse at increasing angles) and its triangles: a fan from a
    random inner point, each boundary edge split at random points first (T-junction free: the split
    points are the fan's vertices too)."""
    k = draw(st.integers(3, 7))
    gaps = np.array(draw(st.lists(st.floats(0.2, 1.0), min_size=k, max_size=k)))
    angles = draw(st.floats(0, 2 * np.pi)) + 2 * np.pi * np.cumsum(gaps) / gaps.sum()
    rx, ry = draw(st.floats(0.2, 1.0)), draw(st.floats(0.2, 1.0))
    corners = np.stack([rx * np.cos(angles), ry * np.sin(angles)], 1)
    ring = []
    for i in range(k):
        a, b = corners[i], corners[(i + 1) % k]
        ring.append(a)
        for t in sorted(draw(st.lists(st.floats(0.05, 0.95), max_size=2))):
            ring.append(a + t * (b - a))
    ring = np.array(ring)
    weights = np.array(draw(st.lists(st.floats(0.1, 1.0), min_size=k, max_size=k)))
    centre = (weights[:, None] * corners).sum(0) / weights.sum()
    pts = np.concatenate([[centre], ring])
    tris = np.array([[0, 1 + i, 1 + (i + 1) % len(ring)] for i in range(len(ring))])
    return pts, tris


def _window(points_world, camera, w, h):
    clip = (camera.projection @ camera.view @ np.concatenate([points_world, np.ones((len(points_world), 1))], 1).T).T
    return np.stack([(clip[:, 0] / clip[:, 3] + 1) * w / 2, (clip[:, 1] / clip[:, 3] + 1) * h / 2], 1)


def _inside_margin(ring_window, w, h):
    """Signed distance (pixels) of each pixel centre inside the convex counter-clockwise ring, the
    smallest over its edges: > 0 inside.  Rows top-down."""
    x, y = np.meshgrid(np.arange(w) + 0.5, (np.arange(h) + 0.5)[::-1])
    d = np.full((h, w), np.inf)
    for i in range(len(ring_window)):
        a, b = ring_window[i], ring_window[(i + 1) % len(ring_window)]
        e = b - a
        d = np.minimum(d, (e[0] * (y - a[1]) - e[1] * (x - a[0])) / np.hypot(*e))
    return d


@settings(max_examples=40, **SETTINGS)
@given(split_polygons(), st.sampled_from([1.0, 30.0, 1e4, 1e6]), st.floats(-0.6, 0.6), st.floats(-0.6, 0.6),
       st.integers(8, 40), st.integers(8, 40))
def test_split_polygon_covers_each_pixel_once(generic_kernel, polygon, scale, tilt_x, tilt_y, w, h):
    pts2, tris = polygon
    # The polygon in a tilted plane 3 units in front of the camera, up to 1e6 across (past the guard band).
    pts = np.stack([pts2[:, 0] * scale, pts2[:, 1] * scale, -3.0 + tilt_x * pts2[:, 0] + tilt_y * pts2[:, 1]], 1)
    camera = raster.Camera(np.eye(4), transform.perspective(60.0, w / h, 0.5, 100.0))
    counts = np.zeros((h, w), int)
    for tri in tris:
        mesh = raster.Mesh(pts, [tri], colors=np.ones((len(pts), 4)))
        f = raster.render(mesh, camera, w, h, background=(0, 0, 0, 0), depth_test=False)
        counts += f.color[..., 0] > 0
    assert counts.max() <= 1, f"{int((counts > 1).sum())} pixels drawn twice"
    # The polygon's window image, where it lies in front of the camera: its ring projected.
    margin = _inside_margin(_window(pts[1:], camera, w, h), w, h)
    assume(np.isfinite(margin).all())
    sure_in, sure_out = margin > 1 / 64, margin < -1 / 64
    assert (counts[sure_in] == 1).all(), f"{int((counts[sure_in] == 0).sum())} pixels inside left out"
    assert (counts[sure_out] == 0).all()


# ---------------------------------------------------------------------------
# Random triangles against the exact picture


# The raster kernel evaluates depth in float32 from its value at an 8x8 block's corner plus two float32
# products.  The corner may lie up to 8 pixels outside the triangle, so its value reaches
# |z| + 8 (|dz/dx| + |dz/dy|): four roundings of 2**-24 of that size bound the error, the bound below
# times (1 + 8 slope) (slope: the largest exact depth change per pixel).
DEPTH_PLANE = 4 * 2.0**-24


@st.composite
def eye_triangles(draw):
    """1 to 3 triangles in eye space, vertices in front of the eye from half the near distance to past
    the far plane, and out to 1e4 times the view's width (past the guard band).  (Vertices behind the
    eye and at w = 0, and near/far ratios of 1e-6, are tests/test_stiff.py's fixed cases: at random,
    the exact picture is there mostly ties that rounding decides.)"""
    near = draw(st.sampled_from([0.1, 1.0]))
    far = near * draw(st.sampled_from([10.0, 100.0]))
    fovy = draw(st.floats(10.0, 150.0))
    tris = []
    for _ in range(draw(st.integers(1, 3))):
        corners = []
        for _ in range(3):
            z = -draw(st.one_of(st.floats(0.5 * near, 3.0 * near), st.floats(near, 1.5 * far)))
            spread = np.tan(np.radians(fovy) / 2) * max(abs(z), near) * draw(st.sampled_from([0.5, 1.5, 1e4]))
            # An irrational nudge of 1e-7 of the spread: hypothesis likes 0 and 1/2, which put vertices
            # and edges exactly on pixel centres, where only the fill rule decides.
            corners.append((draw(st.floats(-1, 1)) * spread + 1.4142135e-7 * spread,
                            draw(st.floats(-1, 1)) * spread + 1.7320508e-7 * spread, z))
        colors = tuple(tuple(draw(st.floats(0, 1)) for _ in range(3)) for _ in range(3))
        tris.append((tuple(corners), colors))
    return fovy, near, far, tris


# derandomize: the same examples every run, so that CI sees a pass or a failure, never a coin toss.
@settings(max_examples=80, derandomize=True, **SETTINGS)
@given(eye_triangles(), st.integers(8, 40), st.integers(8, 40))
def test_random_triangles_match_the_exact_picture(generic_kernel, case, w, h):
    """Clipping by near, far, w = 0 and the guard band, perspective-correct colour and depth, at the
    pixels where the exact ray-cast picture is well conditioned: a 1/64-pixel move of the centre
    changes neither which triangle it sees nor its colour by more than 1 LSB (an edge, two
    triangles crossing, a triangle seen almost edge-on are decided by rounding and the fill rule),
    and its depth is not within rounding of the near plane (0) or the cleared 1.0."""
    from test_stiff import exact_picture

    fovy, near, far, tris = case
    for corners, _ in tris:  # a plane through the eye is seen edge-on: where it projects is rounding
        a, b, c = (np.asarray(v) for v in corners)
        n = np.cross(b - a, c - a)
        assume(abs(a @ n) > 1e-5 * np.linalg.norm(n) * max(np.abs(corners).max(), near))
    pos = np.array([p for corners, _ in tris for p in corners])
    colors = np.array([c + (1.0,) for _, cs in tris for c in cs])
    mesh = raster.Mesh(pos, np.arange(len(pos)).reshape(-1, 3), colors=colors)
    camera = raster.Camera(np.eye(4), transform.perspective(fovy, w / h, near, far))
    f = raster.render(mesh, camera, w, h, background=(0, 0, 0, 0))
    want_color, want_depth, seen = exact_picture(fovy, near, far, tris, w, h, ids=True)
    covered = np.isfinite(want_depth)
    certain = np.ones_like(covered)
    slope = np.zeros(covered.shape)
    # Moves of 1/64 to 1/65536 pixel: vertices snap to 1/256, which moves an edge by up to
    # 1/512; the smaller moves catch centres by the edge of a sliver thinner than 1/64.
    for step in (1 / 64, 1 / 256, 1 / 1024, 1 / 65536):
        for dx, dy in ((-step, -step), (-step, step), (step, -step), (step, step), (step, 0), (-step, 0),
                       (0, step), (0, -step)):
            c, d, s = exact_picture(fovy, near, far, tris, w, h, dx, dy, ids=True)
            certain &= s == seen  # coverage and the triangle in front: an edge or a crossing in reach
            with np.errstate(invalid="ignore"):
                certain &= ~covered | (np.abs(c - want_color).max(-1) * 255 <= 1.0)
                if step == 1 / 64:
                    slope = np.maximum(slope, np.abs(d - want_depth) / (2 * step))
    # A triangle touching the near or far plane within rounding is clipped there or not by rounding.
    for n2, f2 in ((near * (1 - 1e-6), far * (1 + 1e-6)), (near * (1 + 1e-6), far * (1 - 1e-6))):
        certain &= exact_picture(fovy, n2, f2, tris, w, h, ids=True)[2] == seen
    # A depth within rounding of the cleared 1.0 passes or fails GL_LESS by that rounding; one within
    # rounding of 0 lies on the near plane, which clips it or not by rounding.
    with np.errstate(invalid="ignore"):
        tie = DEPTH_PLANE * (1.0 + 8.0 * slope)
        certain &= ~covered | ((1.0 - want_depth > tie) & (want_depth > tie))
    got = f.color[..., 3] > 0
    assert not ((got != covered) & certain).any()
    both = got & covered & certain
    err = np.abs(f.color[..., :3].astype(int) - np.round(want_color * 255))[both]
    assert err.size == 0 or err.max() <= 1, err.max()
    derr = (np.abs(f.depth.astype(np.float64) - want_depth) / (1.0 + 8.0 * slope))[both]
    assert derr.size == 0 or derr.max() <= DEPTH_PLANE, derr.max()
