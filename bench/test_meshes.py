"""Gouraud-coloured torus meshes of 1k, 100k and 1M triangles at 512x512 and 1920x1080 (unlit)."""

import pytest

from bench import scenes

SIZES = [(512, 512), (1920, 1080)]
COUNTS = [1_000, 100_000, 1_000_000]
QUICK = {(1_000, (512, 512)), (100_000, (512, 512)), (1_000_000, (1920, 1080))}


def _cases():
    for n in COUNTS:
        for size in SIZES:
            marks = [pytest.mark.quick] if (n, size) in QUICK else []
            yield pytest.param(n, size, marks=marks, id=f"{scenes.count_label(n)}-{size[0]}x{size[1]}")


@pytest.mark.parametrize("triangles, size", list(_cases()))
def test_torus(compare, triangles, size):
    w, h = size
    ours = scenes.RasterMesh(w, h, triangles)
    compare(f"torus {scenes.count_label(triangles)} tris, {w}x{h}", ours.frame,
            dict(scene=scenes.mesh_frame, setup=scenes.mesh_setup, width=w, height=h, args=(triangles,)),
            rounds=10 if triangles >= 1_000_000 else 20,
            check=(ours.image, dict(scene=scenes.mesh_image, width=w, height=h, args=(triangles,))))
