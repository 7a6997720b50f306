"""A 10M-triangle mesh at 3840x2160: frame time and peak memory.

Run in a fresh process (``bench.probe memory``), so that running out of
memory or a very slow frame is a finding in the table rather than the end
of the suite: a few frames at most (``BUDGET_S`` of drawing), and the median
of those.  llvmpipe draws the same scene in its worker.
"""

import pytest

from bench import probe, report, scenes
from bench.test_memory import mesa_memory, record_memory

W, H, N = 3840, 2160, 10_000_000
BUDGET_S = 60.0


def test_10m_triangles_4k():
    name = f"torus {scenes.count_label(N)} tris, {W}x{H}"
    try:
        ours = probe.run("memory", "--triangles", str(N), "--size", f"{W}x{H}", "--frames", "3",
                         "--budget", str(BUDGET_S), timeout=1800)
    except probe.ProbeFailed as e:
        report.record("large", name, None, None, note=f"raster did not finish: {e}")
        ours = None
    peak, before, mesa_frame = mesa_memory(W, H, N, frames=3)
    if ours is None:
        report.record("memory", f"peak RSS, {name}", None, peak, unit="bytes", note="raster did not finish")
        pytest.fail("the 10M-triangle scene did not finish (see the table)")
    import statistics

    frames = ours["frame_s"]
    slow = max(frames) > BUDGET_S
    report.record("large", name, statistics.median(frames), mesa_frame,
                  note=f"median of {len(frames)} frame(s) in a fresh process ({ours['triangles']:,} triangles, "
                       f"scene built in {report.fmt(ours['setup_s'], 's')})"
                       + ("; over the 60 s-per-frame budget" if slow else ""))
    record_memory(f"peak RSS, {name}", ours, peak, before)
