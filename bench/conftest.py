"""The benchmark suite: raster and Mesa's llvmpipe side by side, in one run.

Each benchmark times raster with pytest-benchmark and asks Mesa's worker to
time the same scene (``raster.gl.mesa.time_frames``, 2 threads); the medians
and their ratio are collected (``bench.report``) and printed as one table at
the end, and written to ``bench/results/latest.md`` (and to the file named by
``RASTER_BENCH_RESULTS``, which ``python -m bench`` sets to
``bench/RESULTS.md``).  JIT compile time never enters a frame time: every
raster scene draws once before it is timed, and compile times are measured on
their own in fresh processes (``test_compile.py``).

``--quick`` runs only the tests marked ``quick``, with fewer rounds.

The suite is not part of the repository's ``pytest`` run (``testpaths`` is
``tests``): run it with ``python -m bench`` or ``pytest bench``.
"""

from __future__ import annotations

import os
import re
import statistics
from pathlib import Path

import numpy as np
import pytest

os.environ.setdefault("NUMBA_NUM_THREADS", "2")

from bench import report as bench_report  # noqa: E402

_LOAD_BEFORE = None
_ANSI = re.compile(r"\x1b\[[0-9;]*m")


def pytest_addoption(parser):
    parser.addoption("--quick", action="store_true", default=False,
                     help="raster bench: run the quick subset (tests marked `quick`) with fewer rounds")


def pytest_configure(config):
    config.addinivalue_line("markers", "mesa: needs Mesa's OSMesa")
    config.addinivalue_line("markers", "quick: part of the quick subset (python -m bench --quick)")
    bench_report.QUICK = bool(config.getoption("--quick", default=False))


def pytest_sessionstart(session):
    global _LOAD_BEFORE
    _LOAD_BEFORE = os.getloadavg() if hasattr(os, "getloadavg") else None


def pytest_collection_modifyitems(config, items):
    if not bench_report.QUICK:
        return
    keep, drop = [], []
    for item in items:
        (keep if item.get_closest_marker("quick") else drop).append(item)
    if drop:
        config.hook.pytest_deselected(items=drop)
        items[:] = keep


def pytest_runtest_logreport(report):  # pytest names this argument `report`
    if report.skipped:
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        _add_once(bench_report.SKIPPED, (report.nodeid, reason.removeprefix("Skipped: ")))
    elif report.failed:
        crash = getattr(report.longrepr, "reprcrash", None)
        error = crash.message if crash is not None else str(report.longrepr).strip().splitlines()[-1]
        error = " ".join(_ANSI.sub("", error).split())
        _add_once(bench_report.FAILED, (report.nodeid, error[:400] + ("..." if len(error) > 400 else "")))


def _add_once(seq, item):
    if item not in seq:
        seq.append(item)


@pytest.fixture
def compare(benchmark):
    """``compare(name, raster_frame, mesa_kwargs, rounds=15, group="meshes", ...)``.

    Draws ``raster_frame()`` once (compile, warm-up), times it with
    pytest-benchmark, times Mesa with ``time_frames(**mesa_kwargs)`` for as
    many frames, and records the row.  Options:

    - ``budget``: seconds the raster timing may take; fewer rounds (at least
      one) when one frame is slow;
    - ``pixels``: pixels shaded per frame, for the fill rows' pixel rates;
    - ``check``: ``(raster_image, mesa_render_kwargs)``: after timing, both
      images are drawn once and the share of pixels differing by more than
      1 LSB goes in the notes (a benchmark must not get fast by drawing
      something else);
    - ``note``: extra text for the notes column.

    ``raster_frame=None`` records llvmpipe's side alone (a scene raster
    cannot draw yet); the test then skips with its reason.

    Returns (raster median or None, llvmpipe median or None) in seconds.
    """
    from raster.gl import mesa

    def run(name: str, raster_frame, mesa_kwargs: dict | None, rounds: int = 15, *, group: str = "meshes",
            budget: float | None = None, pixels: int | None = None, check=None, note: str = "", **info):
        import time

        n = bench_report.rounds(rounds)
        ours = None
        notes = [note] if note else []
        if raster_frame is None:  # llvmpipe's figure only: raster cannot draw the scene yet
            n = max(n, 3)
        else:
            raster_frame()  # compile and warm up
            warmup = 2
            if budget is not None:
                t0 = time.perf_counter()
                raster_frame()
                one = time.perf_counter() - t0
                n = max(1, min(n, int(budget / max(one, 1e-9))))
                warmup = 0 if n < 5 else 1
            benchmark.pedantic(raster_frame, rounds=n, warmup_rounds=warmup, iterations=1)
            ours = benchmark.stats.stats.median
        theirs = None
        if mesa_kwargs is not None:
            if mesa.available():
                times = mesa.time_frames(frames=max(n, 3), warmup=3 if n > 1 else 1, threads=2, **mesa_kwargs)
                theirs = statistics.median(times)
            else:
                notes.append("llvmpipe unavailable: " + mesa.unavailable_reason())
        if check is not None and raster_frame is not None and mesa.available():
            raster_image, mesa_render = check
            notes.append(image_difference(raster_image(), mesa.render(threads=2, **mesa_render).color))
        bench_report.record(group, name, ours, theirs, pixels=pixels, note="; ".join(notes), **info)
        if raster_frame is not None:
            benchmark.extra_info.update(mesa_median=theirs)
        return ours, theirs

    return run


def image_difference(ours: np.ndarray, theirs: np.ndarray) -> str:
    """'x % of pixels differ from llvmpipe by > 1 LSB' for two (H, W, 4) uint8 images."""
    if ours.shape != theirs.shape:
        return f"image shapes differ: {ours.shape} vs {theirs.shape}"
    diff = np.abs(ours[..., :3].astype(np.int16) - theirs[..., :3].astype(np.int16)).max(axis=-1)
    share = float(np.mean(diff > 1))
    return f"{share:.2%} px differ from llvmpipe by > 1 LSB"


def pytest_terminal_summary(terminalreporter):
    if not bench_report.ROWS and not bench_report.SKIPPED and not bench_report.FAILED:
        return
    terminalreporter.write_sep("=", "raster against Mesa llvmpipe (median frame, 2 threads)")
    terminalreporter.write_line(bench_report.table())
    missing = bench_report.not_measured()
    if missing:
        terminalreporter.write_line("")
        terminalreporter.write_line("Not measured in this run:")
        terminalreporter.write_line(missing)
    command = os.environ.get("RASTER_BENCH_COMMAND") or bench_report.command_line()
    here = Path(__file__).parent
    bench_report.write(here / "results" / "latest.md", command, _LOAD_BEFORE, bench_report.QUICK)
    target = os.environ.get("RASTER_BENCH_RESULTS")
    if target:
        bench_report.write(Path(target), command, _LOAD_BEFORE, bench_report.QUICK)
        terminalreporter.write_line(f"\nwritten to {target}")
