"""Lit scenes: the lit Gouraud torus meshes and the textured, lit, trilinear plane with overdraw.

Written as GL scenes (``scenes.lit_mesh_frame``, ``scenes.textured_frame``)
that run unchanged on PyOpenGL + llvmpipe and on ``raster.gl``.  Until raster
has lighting (``raster.Light``, ``glLightfv``...) and textures
(``raster.Texture``, ``gluBuild2DMipmaps``...), llvmpipe's figures are
recorded alone and raster's side is skipped with the reason; the day the
features land these rows fill in with no change here.
"""

import pytest

from bench import scenes
from bench.test_meshes import COUNTS, SIZES

LAYERS = 8


def _unsupported(gl_names, api_names, frame, setup, args) -> str:
    """Why raster cannot draw this GL scene yet ('' if it can); ``args`` small ones, for a quick try."""
    missing = scenes.missing_gl(gl_names, api_names)
    if missing:
        return f"not in raster yet: {', '.join(missing)}"
    try:
        scenes.RasterGL(frame, setup, 8, 8, args).frame()  # a feature raster.gl refuses?
    except NotImplementedError as e:
        return f"raster.gl: {e}"
    return ""


def _run(compare, name, group, frame, setup, w, h, args, gl_names, api_names, rounds, pixels=None, try_args=None):
    reason = _unsupported(gl_names, api_names, frame, setup, try_args or args)
    mesa_kwargs = dict(scene=frame, setup=setup, width=w, height=h, args=args)
    if reason:
        compare(name, None, mesa_kwargs, rounds=rounds, group=group, pixels=pixels, note="raster: " + reason)
        pytest.skip(reason)
    ours = scenes.RasterGL(frame, setup, w, h, args)
    compare(name, ours.frame, mesa_kwargs, rounds=rounds, group=group, pixels=pixels, budget=30.0,
            check=(ours.image, dict(scene=scenes.gl_image, width=w, height=h, args=(frame, setup, *args))))


def _mesh_cases():
    for n in COUNTS:
        for size in SIZES:
            marks = [pytest.mark.quick] if (n, size) == (100_000, (512, 512)) else []
            yield pytest.param(n, size, marks=marks, id=f"{scenes.count_label(n)}-{size[0]}x{size[1]}")


@pytest.mark.parametrize("triangles, size", list(_mesh_cases()))
def test_lit_torus(compare, triangles, size):
    w, h = size
    _run(compare, f"lit torus {scenes.count_label(triangles)} tris, {w}x{h}", "lit", scenes.lit_mesh_frame,
         scenes.lit_mesh_setup, w, h, (triangles,), scenes.LIT_GL, scenes.LIT_API,
         rounds=10 if triangles >= 1_000_000 else 20, try_args=(1000,))


@pytest.mark.parametrize("size", [pytest.param((512, 512), marks=pytest.mark.quick, id="512x512"),
                                  pytest.param((1920, 1080), id="1920x1080")])
def test_textured_overdraw(compare, size):
    w, h = size
    _run(compare, f"{LAYERS} layers of a full-screen lit trilinear-textured plane, {w}x{h}", "textured",
         scenes.textured_frame, scenes.textured_setup, w, h, (LAYERS,), scenes.TEXTURED_GL,
         scenes.TEXTURED_API, rounds=10, pixels=LAYERS * w * h)
