"""Issue 4 (lit torus: 1 or 8 lights, Gouraud or per-pixel Phong) and issue 5 (the textured,
lit overdraw plane for each minification filter), raster.gl against llvmpipe.

GL scenes (``scenes.lights_mesh_frame``, ``scenes.filtered_frame``) run unchanged on
PyOpenGL + llvmpipe and on ``raster.gl``.  Phong rows use raster's
``GL_PHONG_RASTER``; Mesa has no per-pixel fixed-function lighting and draws
the same scene with ``GL_SMOOTH`` (Gouraud), the fair comparison: those rows
have no image check (the images differ by design).
"""

import pytest

from bench import scenes
from bench.test_lit import LAYERS, _unsupported

TRIANGLES = 100_000
LIGHTS_GL = scenes.LIT_GL + ("glShadeModel",)


def _light_cases():
    for lights in (1, 8):
        for shading in ("gouraud", "phong"):
            marks = [pytest.mark.quick] if (lights, shading) == (8, "phong") else []
            yield pytest.param(lights, shading, marks=marks, id=f"{lights}light-{shading}")


@pytest.mark.parametrize("lights, shading", list(_light_cases()))
def test_lights_torus(compare, lights, shading):
    w, h = 512, 512
    args = (TRIANGLES, lights, shading)
    name = (f"lit torus 100k tris, {w}x{h}, {lights} light{'s' if lights > 1 else ''}, "
            f"{'Phong (per pixel)' if shading == 'phong' else 'Gouraud'}")
    mesa_kwargs = dict(scene=scenes.lights_mesh_frame, setup=scenes.lights_mesh_setup, width=w, height=h, args=args)
    note = "llvmpipe draws Gouraud (GL_SMOOTH: Mesa has no per-pixel fixed-function lighting); no image check" \
        if shading == "phong" else ""
    reason = _unsupported(LIGHTS_GL, scenes.LIT_API, scenes.lights_mesh_frame, scenes.lights_mesh_setup,
                          (1000, lights, shading))
    if reason:
        compare(name, None, mesa_kwargs, rounds=20, group="lit", note="; ".join(filter(None, [note, "raster: " + reason])))
        pytest.skip(reason)
    ours = scenes.RasterGL(scenes.lights_mesh_frame, scenes.lights_mesh_setup, w, h, args)
    check = None if shading == "phong" else (
        ours.image, dict(scene=scenes.gl_image, width=w, height=h,
                         args=(scenes.lights_mesh_frame, scenes.lights_mesh_setup, *args)))
    compare(name, ours.frame, mesa_kwargs, rounds=20, group="lit", budget=30.0, check=check, note=note)


def _filter_cases():
    for f in scenes.MIN_FILTERS:
        for size in ((512, 512), (1920, 1080)):
            marks = [pytest.mark.quick] if (f, size) == ("GL_NEAREST", (512, 512)) else []
            yield pytest.param(f, size, marks=marks, id=f"{f.removeprefix('GL_').lower()}-{size[0]}x{size[1]}")


@pytest.mark.parametrize("min_filter, size", list(_filter_cases()))
def test_filtered_overdraw(compare, min_filter, size):
    w, h = size
    args = (LAYERS, min_filter)
    name = f"{LAYERS} layers of a full-screen lit textured plane, {min_filter}, {w}x{h}"
    mesa_kwargs = dict(scene=scenes.filtered_frame, setup=scenes.filtered_setup, width=w, height=h, args=args)
    reason = _unsupported(scenes.TEXTURED_GL, scenes.TEXTURED_API, scenes.filtered_frame, scenes.filtered_setup,
                          (LAYERS, min_filter))
    if reason:
        compare(name, None, mesa_kwargs, rounds=10, group="textured", pixels=LAYERS * w * h, note="raster: " + reason)
        pytest.skip(reason)
    ours = scenes.RasterGL(scenes.filtered_frame, scenes.filtered_setup, w, h, args)
    compare(name, ours.frame, mesa_kwargs, rounds=10, group="textured", pixels=LAYERS * w * h, budget=30.0,
            check=(ours.image, dict(scene=scenes.gl_image, width=w, height=h,
                                    args=(scenes.filtered_frame, scenes.filtered_setup, *args))))
