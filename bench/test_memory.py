"""Peak memory (resident set) of the 1M-triangle scene beside llvmpipe's (the 10M one is in test_large.py).

raster: a fresh process (``bench.probe memory``) compiles on a small torus,
resets its peak, builds the scene and draws it, and reports ``VmHWM``.
llvmpipe: ``time_frames``'s ``peak_rss`` from a fresh Mesa worker, reset
before the same setup.  Both include their process's baseline (interpreter, numpy,
numba or PyOpenGL), given in the notes.
"""

import pytest

from bench import probe, report, scenes


def mesa_memory(width, height, triangles, frames=2):
    """(llvmpipe's peak RSS, its baseline, median frame) or Nones if Mesa is unavailable."""
    from raster.gl import mesa

    if not mesa.available():
        return None, None, None
    import statistics

    # A fresh worker: one that drew a bigger scene before keeps that memory (the
    # allocator does not return it), which would inflate this scene's baseline.
    mesa.shutdown()
    t = mesa.time_frames(scenes.mesh_frame, width, height, frames=frames, warmup=1, threads=2,
                         args=(triangles,), setup=scenes.mesh_setup)
    return t.peak_rss, t.rss_before, statistics.median(t)


def record_memory(name, ours: dict, mesa_peak, mesa_before):
    mib = lambda b: f"{b / 2**20:,.0f} MiB"  # noqa: E731
    note = f"raster {mib(ours['peak_rss'] - ours['rss_before'])} above its baseline of {mib(ours['rss_before'])}"
    if ours.get("peak_is_lifetime"):
        note += " (lifetime peak: /proc/self/clear_refs refused)"
    if mesa_peak:
        note += f", llvmpipe {mib(mesa_peak - mesa_before)} above {mib(mesa_before)}"
    report.record("memory", name, ours["peak_rss"], mesa_peak, unit="bytes", note=note)


@pytest.mark.quick
def test_peak_rss_1m():
    w, h, n = 1920, 1080, 1_000_000
    ours = probe.run("memory", "--triangles", str(n), "--size", f"{w}x{h}", "--frames", "3")
    peak, before, _ = mesa_memory(w, h, n)
    record_memory(f"peak RSS, torus {scenes.count_label(n)} tris, {w}x{h}", ours, peak, before)
