"""Real models: reading a textured GLB of ~100k triangles and converting it (``raster.load``), and one frame of it.

No llvmpipe counterpart: what is timed is trimesh's parser plus
``raster.models``' conversion, and the frame through ``raster.render``.
"""

import numpy as np
import PIL.Image
import pytest
import trimesh
from trimesh.visual import TextureVisuals
from trimesh.visual.material import PBRMaterial

import raster
from bench import report


@pytest.fixture(scope="module")
def glb(tmp_path_factory):
    """A textured torus of 2 x 224 x 224 = 100,352 triangles, in two instances under a parent node."""
    ring = trimesh.creation.torus(1.0, 0.35, 224, 224)
    uv = np.stack([np.arctan2(ring.vertices[:, 1], ring.vertices[:, 0]) / (2 * np.pi) + 0.5,
                   ring.vertices[:, 2] / 0.7 + 0.5], axis=1)
    checker = ((np.indices((256, 256)).sum(axis=0) // 32) % 2 * 200 + 40).astype(np.uint8)
    ring.visual = TextureVisuals(uv=uv, material=PBRMaterial(baseColorTexture=PIL.Image.fromarray(checker),
                                                             metallicFactor=0.0, roughnessFactor=0.5))
    scene = trimesh.Scene()
    scene.add_geometry(ring, node_name="a", transform=trimesh.transformations.translation_matrix([-1.2, 0, 0]))
    scene.add_geometry(ring, node_name="b", parent_node_name="a",
                       transform=trimesh.transformations.translation_matrix([2.4, 0, 0]))
    path = tmp_path_factory.mktemp("models") / "rings.glb"
    scene.export(path)
    return path


def _time_load(benchmark, source, name: str, note: str) -> None:
    """Time ``raster.load(source)`` and record it under ``name`` (with the triangle count)."""
    triangles = sum(len(m.indices) for m in raster.load(source))
    benchmark.pedantic(raster.load, args=(source,), rounds=report.rounds(5), iterations=1)
    report.record("models", name.format(triangles=triangles), benchmark.stats.stats.median, note=note)


def test_load_glb(benchmark, glb):
    _time_load(benchmark, glb, "raster.load of a textured GLB, {triangles:,} triangles in 2 nodes",
               "trimesh's parser and the conversion")


def test_convert_trimesh_scene(benchmark, glb):
    _time_load(benchmark, trimesh.load(glb), "conversion alone (trimesh.Scene to Model), {triangles:,} triangles",
               "raster.models on an already parsed scene")


def test_render_glb(benchmark, glb):
    model = raster.load(glb)
    camera = model.camera(4 / 3)
    raster.render(model, camera, 1024, 768)  # compile
    benchmark.pedantic(raster.render, args=(model, camera, 1024, 768), rounds=report.rounds(5), iterations=1)
    report.record("models", "one frame of that model, 1024x768, its framing camera and default lights",
                  benchmark.stats.stats.median)
