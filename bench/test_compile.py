"""Compile time apart from frame time: a fresh process with an empty Numba cache, then with it warm.

Each probe is a new interpreter (``bench.probe compile``) with
``NUMBA_CACHE_DIR`` set to a directory of this test's own: empty for the
cold run, so every kernel variant compiles, and the same directory again for
the warm run, so every variant loads from disk.  Measured in the child:
``import raster``, then the first frame of a 1k-triangle Gouraud torus at
512x512 (draw + read-back), split by pipeline stage.  llvmpipe's first frame
(its shader compilation) is measured likewise in a fresh Mesa worker with an
empty and then a warm shader cache.
"""

import os

import pytest

from bench import probe, report, scenes

SCENE = "1k-triangle torus 512x512"
TARGET_WARM_S = 1.0  # issue 6: a warm first frame within 1 s of import


def _stages(result) -> str:
    """The slowest stages of the first frame, e.g. 'raster.rasterize 9.3 s, setup.setup 5.2 s'."""
    stages = {k: v for k, v in result["first_frame_stages_s"].items() if k.startswith("kernels.")}
    top = sorted(stages.items(), key=lambda kv: -kv[1])[:5]
    return ", ".join(f"{k.removeprefix('kernels.')} {report.fmt(v, 's')}" for k, v in top)


def _mesa_first_frame(cache_dir) -> float | None:
    """llvmpipe's first frame of the scene in a fresh worker whose shader cache is ``cache_dir``."""
    from raster.gl import mesa

    if not mesa.available():
        return None
    saved = os.environ.get("MESA_SHADER_CACHE_DIR")
    os.environ["MESA_SHADER_CACHE_DIR"] = str(cache_dir)
    try:
        mesa.shutdown()  # a fresh worker reads the variable; later tests get a new pool
        return mesa.time_frames(scenes.mesh_frame, 512, 512, frames=1, warmup=0, threads=2, args=(1000,),
                                setup=scenes.mesh_setup)[0]
    finally:
        mesa.shutdown()
        if saved is None:
            os.environ.pop("MESA_SHADER_CACHE_DIR", None)
        else:
            os.environ["MESA_SHADER_CACHE_DIR"] = saved


@pytest.mark.quick
def test_compile_cold_and_warm(tmp_path):
    cache = tmp_path / "numba-cache"
    cache.mkdir()
    env = {"NUMBA_CACHE_DIR": str(cache)}
    cold = probe.run("compile", env=env)
    warm = probe.run("compile", env=env)
    mesa_cache = tmp_path / "mesa-cache"
    mesa_cold = _mesa_first_frame(mesa_cache)
    mesa_warm = _mesa_first_frame(mesa_cache)

    for label, r, theirs in (("cold", cold, mesa_cold), ("warm", warm, mesa_warm)):
        report.record("compile", f"import raster, {label} cache", r["import_s"],
                      note="in a fresh interpreter, start-up excluded")
        note = (f"{SCENE}, draw + read-back; a compiled frame takes {report.fmt(r['second_frame_s'], 's')}; "
                f"{report.fmt(r['since_start_s'], 's')} from interpreter ready to first frame, "
                f"{report.fmt(r['wall_s'], 's')} for the whole process; "
                f"slowest stages: {_stages(r)}")
        if label == "warm":
            verdict = "meets" if r["first_frame_s"] <= TARGET_WARM_S else "misses"
            note += f"; {verdict} the {TARGET_WARM_S:.0f} s target"
        report.record("compile", f"first frame, {label} cache", r["first_frame_s"], theirs,
                      note=note + "; llvmpipe: first frame in a fresh context, "
                                  f"{'empty' if label == 'cold' else 'warm'} shader cache")
    assert cold["covered"] > 0.05 and warm["covered"] > 0.05, "the compile probe's torus drew nothing"
