"""Determinism: the same scene gives bit-identical colour and depth

- from run to run in one process;
- with 1 and with 2 Numba threads (each in a subprocess of its own: Numba fixes the thread count
  when it is imported), against this process;
- with the raster kernel specialised to the scene's feature key (the default) and with the generic
  kernel that tests the key at run time (``pipeline.draw(..., specialised=False)``), the one
  code-path option the project offers;
- with the kernels compiled for a generic x86-64 CPU (``NUMBA_CPU_NAME=generic``: SSE2, no AVX or
  FMA), for this machine's own with LLVM's preferred 256-bit vectors (``RASTER_VECTOR_BITS=256``)
  and with the 512-bit vectors ``kernels`` asks for on AVX-512 (the default): vector width does not
  change a bit.

The scenes (tests/determinism_scenes.py): Gouraud, lit Gouraud and Phong, textured trilinear with
Phong lighting, a textured die, a 40k-triangle lit torus, triangles clipped by the near plane and the
guard band.  The project has no fast-math option (no ``fastmath`` in the kernels); its one
vector-width knob, ``RASTER_VECTOR_BITS``, and Numba's NUMBA_CPU_NAME are tested above.  Why the images are the same
whatever the thread count: each tile is drawn by one thread, in submission order (kernels.binning),
and every per-pixel value depends only on its triangle's setup row.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import determinism_scenes as D
from raster import pipeline, shapes, transform
from raster.framebuffer import Framebuffer
from raster.state import DrawState, LightingState, LightSource, MaterialState

HERE = Path(__file__).resolve().parent


@pytest.fixture(scope="module")
def frames():
    return D.render_all()


def _assert_identical(a, b, what):
    for name in a:
        for k, part in enumerate(("color", "depth")):
            x, y = a[name][k], b[name][k]
            same = np.array_equal(x.view(np.uint8), y.view(np.uint8))  # bits, so NaN or -0 cannot hide
            assert same, f"{name} {part} differs {what} at {int((x != y).any(-1).sum() if x.ndim == 3 else (x != y).sum())} pixels"


def test_scenes_draw_something(frames):
    for name, (color, depth) in frames.items():
        assert (depth < 1.0).mean() > 0.1, name
        assert np.isfinite(depth).all(), name


def test_run_to_run(frames):
    pipeline.workspace.release()  # also with setup's reused arrays made anew
    _assert_identical(frames, D.render_all(), "from run to run")


def _render_in_subprocess(tmp_path, env, names=()):
    """determinism_scenes rendered by a new interpreter with ``env`` added; (frames, its stdout)."""
    out = tmp_path / "frames.npz"
    script = str(HERE / "determinism_scenes.py")
    code = (f"import runpy, sys, numba; sys.argv = [{script!r}] + sys.argv[1:]; "
            f"runpy.run_path({script!r}, run_name='__main__'); import kernels; "
            f"print(numba.get_num_threads(), numba.config.CPU_NAME, kernels.WIDE_VECTORS)")
    done = subprocess.run([sys.executable, "-c", code, str(out), *names], env=dict(os.environ, **env),
                          capture_output=True, text=True, timeout=1800)
    assert done.returncode == 0, done.stderr[-2000:]
    got = np.load(out)
    names = names or [k[:-len("_color")] for k in got.files if k.endswith("_color")]
    return {name: (got[f"{name}_color"], got[f"{name}_depth"]) for name in names}, done.stdout.split()


@pytest.mark.slow
@pytest.mark.parametrize("threads", [1, 2])
def test_thread_counts(frames, threads, tmp_path):
    other, said = _render_in_subprocess(tmp_path, dict(NUMBA_NUM_THREADS=str(threads)))
    assert said[-3] == str(threads)
    assert set(other) == set(frames)
    _assert_identical(frames, other, f"with NUMBA_NUM_THREADS={threads}")


@pytest.mark.slow
def test_vector_width(frames, tmp_path):
    """Kernels compiled for a generic x86-64 CPU (SSE2 only: no AVX, no FMA) give the bits this
    machine's native build gives (measured here on AVX-512: identical).  Two scenes only, in a cache
    of its own, since every kernel is compiled anew (about 85 s here)."""
    names = ["lit_gouraud", "textured_die"]
    other, said = _render_in_subprocess(tmp_path, dict(NUMBA_CPU_NAME="generic", NUMBA_CACHE_DIR=str(tmp_path)),
                                        names)
    assert said[-2] == "generic" and said[-1] == "False"
    _assert_identical({k: frames[k] for k in names}, other, "between generic and native CPU code")


@pytest.mark.slow
def test_256_bit_vectors(frames, tmp_path):
    """``RASTER_VECTOR_BITS=256`` (LLVM's own preference on AVX-512) gives the bits of the 512-bit
    vectors this process uses: every scene, so every kernel family is compared."""
    import kernels

    if not kernels.WIDE_VECTORS:
        pytest.skip("this process has no 512-bit vectors to compare with (no AVX-512, or a NUMBA_CPU_* setting)")
    other, said = _render_in_subprocess(tmp_path, dict(RASTER_VECTOR_BITS="256"))
    assert said[-1] == "False"
    _assert_identical(frames, other, "between 256-bit and 512-bit vectors")


def _lit_torus_state(per_pixel):
    light = LightSource(position=(2.0, 3.0, 4.0, 1.0), diffuse=(1.0, 1.0, 1.0, 1.0), specular=(1.0, 1.0, 1.0, 1.0))
    lighting = LightingState(lights=[light], front=MaterialState(diffuse=(0.7, 0.5, 0.3, 1.0),
                                                                 specular=(0.8, 0.8, 0.8, 1.0), shininess=40.0),
                             normals="normalize", per_pixel=per_pixel)
    return DrawState(eye_from_object=transform.look_at((0.0, 1.5, 2.6), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
                     clip_from_eye=transform.perspective(45.0, 4 / 3, 0.5, 30.0), viewport=(0, 0, 160, 120),
                     depth_test=True, lighting=lighting)


@pytest.mark.slow
@pytest.mark.parametrize("per_pixel", [False, True], ids=["gouraud", "phong"])
def test_generic_kernel_draws_the_same_bits(per_pixel):
    pos, tris, n = shapes.torus_with_triangles(20000)
    pos4 = np.concatenate([pos, np.ones((len(pos), 1))], axis=1)
    images = []
    for specialised in (True, False):
        fb = Framebuffer(160, 120)
        fb.clear(color=(0.0, 0.0, 0.0, 1.0), depth=1.0)
        pipeline.draw(fb, _lit_torus_state(per_pixel), pos4, tris, None, n, specialised=specialised)
        images.append((fb.read_color(), fb.read_depth()))
    assert (images[0][1] < 1.0).mean() > 0.2
    _assert_identical({"torus": images[0]}, {"torus": images[1]}, "between the specialised and generic kernels")
