"""1,000 small draws of a 12-triangle cube per frame through raster.gl, Mesa drawing the same calls.

One GL scene function (``scenes.cubes_frame``) issues, per cube,
glPushMatrix, glTranslatef, glRotatef, glDrawElements (36 indices) and
glPopMatrix, with depth test and back-face culling; it runs unchanged on
PyOpenGL + llvmpipe and on ``raster.gl``.  Both sides pay Python's call
overhead (PyOpenGL's wrappers on Mesa's side).
"""

import pytest

from bench import scenes

COUNT = 1000


@pytest.mark.parametrize("size", [pytest.param((512, 512), marks=pytest.mark.quick, id="512x512"),
                                  pytest.param((1920, 1080), id="1920x1080")])
def test_cubes(compare, size):
    missing = scenes.missing_gl(scenes.CUBES_GL)
    if missing:
        pytest.skip(f"raster.gl front end not there yet: no {', '.join(missing)}")
    w, h = size
    ours = scenes.RasterGL(scenes.cubes_frame, scenes.cubes_setup, w, h, (COUNT,))
    compare(f"{COUNT:,} draws of a 12-triangle cube, {w}x{h}", ours.frame,
            dict(scene=scenes.cubes_frame, setup=scenes.cubes_setup, width=w, height=h, args=(COUNT,)),
            rounds=10, group="draws", budget=30.0,
            check=(ours.image, dict(scene=scenes.gl_image, width=w, height=h,
                                    args=(scenes.cubes_frame, scenes.cubes_setup, COUNT))))
