"""Measurements that need a fresh process: compile time and peak memory.

Run by the benchmarks (``test_compile.py``, ``test_memory.py``,
``test_large.py``) as ``python -m bench.probe MODE ...``; prints one JSON
object on its last line of stdout.

``compile``: the time to ``import raster`` and to the first frame of a small
scene (a 1k-triangle Gouraud torus at 512x512, drawn and read back), in this
fresh process.  Run it with ``NUMBA_CACHE_DIR`` pointing at an empty
directory for a cold cache (every kernel compiled) and again with the same
directory for a warm one (every kernel loaded from disk).  The first frame is
split by pipeline stage (``bench.profile_stages.StageTimer``), so the
compile time of each stage's kernels shows; a second frame shows what the
scene costs once compiled.

``memory``: the peak resident set of one scene (a torus of N triangles at
WxH, as the mesh benchmarks draw it): kernels are compiled (or loaded) first
on a 1k-triangle torus with the same state, then the peak is reset
(``/proc/self/clear_refs``), the scene is built and drawn ``--frames`` times,
and ``VmHWM`` is read.  That matches what ``raster.gl.mesa.time_frames``
measures for llvmpipe (reset before its setup).  Where the reset is refused
the peak is the process's whole life (``peak_is_lifetime``).

    python -m bench.probe compile
    python -m bench.probe memory --triangles 1000000 --size 1920x1080 --frames 3 [--budget 60]
"""

from __future__ import annotations

import json
import os
import sys
import time

T_START = time.perf_counter()
os.environ.setdefault("NUMBA_NUM_THREADS", "2")


def _status_bytes(field: str) -> int:
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith(field + ":"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return 0


def _reset_peak() -> bool:
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")
        return True
    except OSError:
        return False


def _peak() -> tuple[int, bool]:
    """(peak resident bytes since the last reset, whether it is the lifetime peak instead)."""
    peak = _status_bytes("VmHWM")
    if peak:
        return peak, False
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024, True


def compile_probe(width: int = 512, height: int = 512, triangles: int = 1000) -> dict:
    t0 = time.perf_counter()
    import raster  # noqa: F401 - the import being timed

    t_import = time.perf_counter() - t0
    from bench import scenes
    from bench.profile_stages import StageTimer

    t1 = time.perf_counter()
    mesh = scenes.RasterMesh(width, height, triangles)
    t_setup = time.perf_counter() - t1
    with StageTimer() as timer:
        t2 = time.perf_counter()
        with timer.frame():
            mesh.frame()
        image = mesh.fb.read_color()
        t_first = time.perf_counter() - t2
        t3 = time.perf_counter()
        with timer.frame():
            mesh.frame()
        mesh.fb.read_color()
        t_second = time.perf_counter() - t3
    stages = {k: v for k, v in timer.first_call().items() if k != "frame"}
    import numba

    return dict(
        import_s=t_import,
        setup_s=t_setup,
        first_frame_s=t_first,
        second_frame_s=t_second,
        since_start_s=time.perf_counter() - T_START,
        first_frame_stages_s=stages,
        covered=float((image[..., :3] != image[0, 0, :3]).any(axis=-1).mean()),
        cache_dir=numba.config.CACHE_DIR,
    )


def memory_probe(width: int, height: int, triangles: int, frames: int, budget: float | None = None) -> dict:
    from bench import scenes

    warm = scenes.RasterMesh(width, height, 1000)
    warm.frame()
    warm.fb.read_color()
    del warm
    import gc

    gc.collect()
    rss_before = _status_bytes("VmRSS")
    resettable = _reset_peak()
    t0 = time.perf_counter()
    mesh = scenes.RasterMesh(width, height, triangles)
    t_setup = time.perf_counter() - t0
    times = []
    for _ in range(frames):
        t = time.perf_counter()
        mesh.frame()
        times.append(time.perf_counter() - t)
        if budget is not None and sum(times) > budget:
            break  # a slow scene: fewer frames rather than a suite that never ends
    peak, lifetime = _peak()
    return dict(rss_before=rss_before, peak_rss=peak, peak_is_lifetime=lifetime or not resettable,
                setup_s=t_setup, frame_s=times, triangles=int(len(mesh.tris)))


# -- the parent side ------------------------------------------------------------


class ProbeFailed(RuntimeError):
    """The probe process failed, was killed (out of memory?) or timed out; the message says which."""


def run(*args: str, env: dict | None = None, timeout: float = 1200.0) -> dict:
    """Run ``python -m bench.probe *args`` in a fresh process and return its JSON result.

    The child gets this process's environment plus ``env`` and
    ``NUMBA_NUM_THREADS=2`` unless set; ``wall_s`` is added: the child's
    whole life from spawn to exit, interpreter start-up included.
    """
    import re
    import subprocess
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    child_env = dict(os.environ)
    child_env.setdefault("NUMBA_NUM_THREADS", "2")
    child_env["PYTHONPATH"] = os.pathsep.join([str(root), *filter(None, [child_env.get("PYTHONPATH")])])
    child_env.update(env or {})
    t0 = time.perf_counter()
    try:
        done = subprocess.run([sys.executable, "-m", "bench.probe", *args], cwd=root, env=child_env,
                              capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise ProbeFailed(f"`bench.probe {' '.join(args)}` took over {timeout:.0f} s and was killed") from None
    wall = time.perf_counter() - t0
    if done.returncode != 0:
        how = (f"was killed by signal {-done.returncode}" + (" (SIGKILL: out of memory?)" if done.returncode == -9 else "")
               if done.returncode < 0 else f"exited with {done.returncode}")
        lines = [re.sub(r"\x1b\[[0-9;]*m", "", ln).strip() for ln in done.stderr.strip().splitlines()]
        errors = [ln for ln in lines if re.match(r"^[\w.]+(Error|Exception|Exit)\b", ln)]
        tail = errors[-1] if errors else " / ".join(lines[-3:])
        raise ProbeFailed(f"`bench.probe {' '.join(args)}` {how} after {wall:.1f} s: {tail}")
    out = json.loads(done.stdout.strip().splitlines()[-1])
    out["wall_s"] = wall
    return out


def main(argv=None):
    import argparse

    p = argparse.ArgumentParser(prog="python -m bench.probe")
    p.add_argument("mode", choices=["compile", "memory"])
    p.add_argument("--triangles", type=int, default=1000)
    p.add_argument("--size", default="512x512")
    p.add_argument("--frames", type=int, default=3)
    p.add_argument("--budget", type=float, default=None, help="memory: stop after the frame that passes this many seconds")
    a = p.parse_args(argv)
    width, height = (int(v) for v in a.size.lower().split("x"))
    if a.mode == "compile":
        out = compile_probe(width, height, a.triangles)
    else:
        out = memory_probe(width, height, a.triangles, a.frames, a.budget)
    sys.stdout.flush()
    print(json.dumps(out))


if __name__ == "__main__":
    main()
