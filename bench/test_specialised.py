"""Specialised against generic kernel: the cost of features a scene does not use.

The same scene drawn by the raster-kernel variant compiled for its feature
set (``kernels.key``, the key a compile-time literal) and by the one with
every feature compiled in and the key tested at run time
(``pipeline.draw(..., specialised=False)``); the images are identical.
"""

import numpy as np
import pytest

from bench import scenes
from raster import pipeline


def _frame(mesh, specialised):
    def frame():
        mesh.fb.clear(color=(0.1, 0.1, 0.1, 1.0), depth=1.0)
        pipeline.draw(mesh.fb, mesh.state, mesh.pos, mesh.tris, mesh.colors, specialised=specialised)
    return frame


@pytest.mark.quick
@pytest.mark.parametrize("specialised", [True, False], ids=["specialised", "generic"])
def test_specialised_vs_generic(compare, specialised):
    mesh = scenes.RasterMesh(512, 512, 100_000)
    frame = _frame(mesh, specialised)
    frame()
    image = mesh.fb.read_color()
    reference = scenes.RasterMesh(512, 512, 100_000)
    _frame(reference, True)()
    assert np.array_equal(image, reference.fb.read_color())  # the same picture either way
    kind = "specialised kernel" if specialised else "generic kernel (key tested at run time)"
    compare(f"torus 100k tris, 512x512, {kind}", frame, None, group="specialised", rounds=15)
