"""Gouraud-coloured torus meshes of 1k, 100k and 1M triangles at 512x512 and 1920x1080."""

import pytest

from bench import scenes

SIZES = [(512, 512), (1920, 1080)]
COUNTS = [1_000, 100_000, 1_000_000]


@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
@pytest.mark.parametrize("triangles", COUNTS, ids=lambda n: f"{n // 1000}k")
def test_torus(compare, triangles, size):
    w, h = size
    ours = scenes.RasterMesh(w, h, triangles)
    compare(f"torus {triangles // 1000}k tris, {w}x{h}", ours.frame,
            dict(scene=scenes.mesh_frame, setup=scenes.mesh_setup, width=w, height=h, args=(triangles,)),
            rounds=10 if triangles >= 1_000_000 else 20)
