"""raster.gl against Mesa: one scene function, two renderers, the same picture.

Each case runs a scene of tests/gl_conformance_scenes.py (and the GL scenes
of tests/gl_scenes.py) through raster.gl and through Mesa's llvmpipe
(``raster.gl.mesa.render``) and compares colour and depth:

- colour with ``imagecmp.DEFAULT``, the tolerance measured between llvmpipe
  and softpipe (tests/data/mesa_tolerance.md);
- depth within ``imagecmp.DEPTH_ATOL`` (the llvmpipe/softpipe measurement)
  at all but ``imagecmp.DEPTH_MAX_BAD`` pixels.  Both renderers snap
  vertices to 1/256 pixel for coverage and set the depth plane up from the
  unsnapped positions.  (``compare_depth_with_mesa(..., slack=True)`` also
  allows one sub-pixel step times the local depth gradient, the error of a
  plane through snapped positions, for scenes that need it.)

On failure the images (raster as "actual", Mesa as "expected", and their
difference) are written to tests/output/.
"""

from __future__ import annotations

import numpy as np
import pytest

import gl_conformance_scenes as S
import gl_scenes
import imagecmp
import raster.gl as gl

pytestmark = pytest.mark.mesa

# Not square, so that a swapped x and y cannot pass.
W, H = 200, 160


def _cases():
    for m in S.MODE_NAMES:
        short = m[3:].lower()
        for shade in ("GL_SMOOTH", "GL_FLAT"):
            s = shade[3:].lower()
            yield pytest.param(S.primitive_immediate, (m, shade), id=f"begin-{short}-{s}")
            yield pytest.param(S.primitive_arrays, (m, shade, False), id=f"drawarrays-{short}-{s}")
            yield pytest.param(S.primitive_arrays, (m, shade, True), id=f"drawelements-{short}-{s}")
    for kind in ("frustum", "ortho", "perspective", "ortho2d"):
        yield pytest.param(S.projection, (kind,), id=f"projection-{kind}")
    yield pytest.param(S.matrix_stack, (), id="matrix-stack")
    for f in S.DEPTH_FUNC_NAMES:
        for mask in (True, False):
            yield pytest.param(S.depth_function, (f, mask), id=f"depth-{f[3:].lower()}-{'write' if mask else 'nowrite'}")
    for cull in (None, "GL_BACK", "GL_FRONT", "GL_FRONT_AND_BACK"):
        for front in ("GL_CCW", "GL_CW"):
            name = "off" if cull is None else cull[3:].lower()
            yield pytest.param(S.culling, (cull, front), id=f"cull-{name}-{front[3:].lower()}")
    yield pytest.param(S.scissor_viewport_depth_range, (), id="scissor-viewport-depthrange")
    for kind in ("perspective", "ortho"):
        yield pytest.param(S.near_far_planes, (kind,), id=f"near-far-{kind}")
    for i in range(len(S.CAMERA_EXERCISES)):
        for kind in ("ortho", "perspective"):
            yield pytest.param(S.camera_exercise, (i, kind), id=f"camera-{i}-{kind}")
    yield pytest.param(S.clears_and_rects, (), id="clears-rects")
    yield pytest.param(S.non_finite_vertices, (), id="non-finite")
    for scene in gl_scenes.TOLERANCE_SCENES:
        yield pytest.param(scene, (), id=f"gl_scenes-{scene.__name__}")


def render_raster(scene, width, height, args=()):
    with gl.Context(width, height) as ctx:
        scene(gl, gl, width, height, *args)
        return ctx.read_color(), ctx.read_depth(), ctx.pipeline_draws


def _depth_slope(depth: np.ndarray) -> np.ndarray:
    """|dz/dx| + |dz/dy| per pixel, each the smaller one-sided difference, so that a
    pixel beside a depth discontinuity takes the gradient of its own surface."""
    d = depth.astype(np.float64)
    slope = np.zeros_like(d)
    for axis in (0, 1):
        step = np.abs(np.diff(d, axis=axis))
        fwd = np.full_like(d, np.inf)
        bwd = np.full_like(d, np.inf)
        if axis == 0:
            fwd[:-1], bwd[1:] = step, step
        else:
            fwd[:, :-1], bwd[:, 1:] = step, step
        one = np.minimum(fwd, bwd)
        slope += np.where(np.isfinite(one), one, 0.0)
    return slope


def compare_depth_with_mesa(actual, expected, name, slack=False):
    actual = np.asarray(actual, dtype=np.float64)
    allowed = imagecmp.DEPTH_ATOL + (_depth_slope(expected) / 256.0 if slack else 0.0)
    bad = ~(np.abs(actual - expected) <= allowed)
    if bad.sum() <= imagecmp.DEPTH_MAX_BAD:
        return
    try:  # writes the images and words the failure
        imagecmp.compare_depth(actual, expected, max_bad_pixels=-1, name=name)
    except AssertionError as e:
        raise AssertionError(
            f"{name}: {int(bad.sum())} depths beyond DEPTH_ATOL{' + gradient / 256' if slack else ''} "
            f"(allowed {imagecmp.DEPTH_MAX_BAD})\n{e}"
        ) from None


@pytest.mark.parametrize("scene,args", list(_cases()))
def test_matches_mesa(scene, args, request):
    imagecmp.mesa_or_skip()
    from raster.gl import mesa

    name = "gl_" + request.node.callspec.id
    color, depth, _ = render_raster(scene, W, H, args)
    ref = mesa.render(scene, W, H, args=args)
    imagecmp.compare(color, ref.color, name=name)
    compare_depth_with_mesa(depth, ref.depth, name + "_depth")


def test_the_scenes_draw_something():
    """Guard against a comparison of two empty pictures: each scene but the
    all-culled ones covers some pixels (raster alone, no Mesa needed)."""
    for p in _cases():
        scene, args = p.values
        if scene is S.culling and args[0] == "GL_FRONT_AND_BACK":
            continue
        color, _, _ = render_raster(scene, 40, 32, args)
        background = color[0, 0]
        assert (color != background).any(axis=-1).sum() > 20, p.id


def test_a_frame_is_one_trip_through_the_pipeline():
    # 14 cubes of 6 quads under 13 modelviews, immediate mode: one pipeline call.
    _, _, draws = render_raster(S.matrix_stack, 64, 48)
    assert draws == 1
