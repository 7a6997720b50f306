"""Anti-aliasing: the 100k-triangle Gouraud torus at 512x512 with 1, 4, 8 and 16 samples, MSAA and SSAA.

raster's side is one ``raster.render(..., samples=N, antialias=...)`` call
(resolve and read-back included).  llvmpipe's side draws the same torus into
a multisample framebuffer object and blits it to the window (OSMesa has no
multisample visual); llvmpipe offers at most 4 samples and no supersampling
mode, so its figure stands beside the MSAA rows with 1 and 4 samples only.
"""

import numpy as np
import pytest

import raster
from bench import scenes
from raster.gl import mesa

W = H = 512
TRIANGLES = 100_000


def _torus_scene():
    pos, tris, colors = scenes.torus_arrays(TRIANGLES)
    eye_from_world, clip_from_eye = scenes.matrices(W, H)
    mesh = raster.Mesh(pos.astype(np.float64), tris.astype(np.int64), colors=colors)
    return raster.Scene([mesh], lit=False), raster.Camera(eye_from_world, clip_from_eye)


def msaa_setup(GL, GLU, width, height, triangles, samples):
    """The torus arrays and, for samples > 1, a multisample framebuffer object (colour and depth)."""
    prepared = scenes.mesh_setup(GL, GLU, width, height, triangles)
    target = mesa.multisample_target(GL, width, height, samples) if samples > 1 else None
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    return prepared, target


def msaa_frame(GL, GLU, width, height, triangles, samples, prepared):
    arrays, target = prepared
    if target is not None:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, target)
    scenes.mesh_frame(GL, GLU, width, height, triangles, arrays)
    mesa.resolve_target(GL, target, width, height)


def _cases():
    for mode in ("msaa", "ssaa"):
        for n in (1, 4, 8, 16):
            if mode == "ssaa" and n == 1:
                continue  # the same frame as msaa with one sample
            marks = [pytest.mark.quick] if n in (1, 4) else []
            yield pytest.param(mode, n, marks=marks, id=f"{mode}{n}")


@pytest.mark.parametrize("antialias, samples", list(_cases()))
def test_antialias_torus(compare, antialias, samples):
    scene, camera = _torus_scene()

    def frame():
        raster.render(scene, camera, W, H, background=scenes.CLEAR, samples=samples, antialias=antialias)

    mesa_kwargs = None
    note = ""
    if antialias == "msaa" and samples <= 4:
        mesa_kwargs = dict(scene=msaa_frame, setup=msaa_setup, width=W, height=H, args=(TRIANGLES, samples))
        note = "llvmpipe: multisample framebuffer object, blitted" if samples > 1 else ""
    elif antialias == "msaa":
        note = "llvmpipe: at most 4 samples (GL_MAX_SAMPLES), no figure"
    else:
        note = "llvmpipe: no supersampling mode, no figure"
    compare(f"torus 100k tris, 512x512, {antialias} {samples} sample{'s' if samples > 1 else ''}", frame,
            mesa_kwargs, rounds=10, group="antialias", budget=30.0, note=note)
