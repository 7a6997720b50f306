"""The outputs beside colour (``render(..., outputs=...)``): what each costs over a plain render.

The lit 100k-triangle torus at 512x512 through ``raster.render``, plain and
with the id pass and its attributes (``raster.outputs``); raster's side only
(Mesa has no such outputs).
"""

import numpy as np
import pytest

import raster
from bench import scenes
from raster import shapes

CASES = {
    "plain": (),
    "ids": ("object_id", "triangle_id"),
    "ids, linear depth, normals": ("linear_depth", "normal", "object_id", "triangle_id"),
}


def _scene(width, height):
    pos, tris, normals = shapes.torus_with_triangles(100_000, 1.0, 0.4)
    torus = raster.Mesh(pos, tris, normals=normals,
                        material=raster.Material(diffuse=(0.8, 0.5, 0.2), specular=(1, 1, 1), shininess=40))
    eye_from_world, clip_from_eye = scenes.matrices(width, height)
    return raster.Scene([torus], lights=[raster.Light()]), raster.Camera(eye_from_world, clip_from_eye)


@pytest.mark.quick
@pytest.mark.parametrize("case", list(CASES), ids=[c.replace(", ", "+").replace(" ", "_") for c in CASES])
def test_outputs_cost(compare, case):
    scene, camera = _scene(512, 512)
    wanted = CASES[case]

    def frame():
        return raster.render(scene, camera, 512, 512, outputs=wanted)

    first = frame()
    assert all(getattr(first, name) is not None for name in wanted)
    assert (first.object_id is None) == ("object_id" not in wanted)
    compare(f"lit torus 100k tris, 512x512, outputs: {case}", frame, None, group="outputs", rounds=10)
