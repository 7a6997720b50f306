"""The benchmark suite: raster and Mesa's llvmpipe side by side, in one run.

Each benchmark times raster with pytest-benchmark and asks Mesa's worker to
time the same scene (``raster.gl.mesa.time_frames``, 2 threads); the medians
and their ratio are collected and printed as one table at the end, and
written to ``bench/results/latest.md``.  JIT compile time never enters a
frame time: every raster scene draws once before it is timed, and compile
times are measured on their own (``test_compile.py``).
"""

from __future__ import annotations

import os
import platform
import statistics
from pathlib import Path

import pytest

os.environ.setdefault("NUMBA_NUM_THREADS", "2")

ROWS: list[dict] = []


def pytest_configure(config):
    config.addinivalue_line("markers", "mesa: needs Mesa's OSMesa")


@pytest.fixture
def compare(benchmark):
    """``compare(name, raster_frame, mesa_kwargs)``: time both and record the row."""
    from raster.gl import mesa

    def run(name: str, raster_frame, mesa_kwargs: dict | None, rounds: int = 15, **info):
        raster_frame()  # compile and warm up
        benchmark.pedantic(raster_frame, rounds=rounds, warmup_rounds=2, iterations=1)
        ours = benchmark.stats.stats.median
        theirs = None
        if mesa_kwargs is not None and mesa.available():
            times = mesa.time_frames(frames=rounds, warmup=3, threads=2, **mesa_kwargs)
            theirs = statistics.median(times)
        ROWS.append(dict(name=name, raster=ours, mesa=theirs, **info))
        benchmark.extra_info.update(mesa_median=theirs)
        return ours, theirs

    return run


def _table() -> str:
    lines = ["| scene | raster (ms) | llvmpipe (ms) | ratio |", "|---|---:|---:|---:|"]
    for r in ROWS:
        mesa = f"{r['mesa'] * 1e3:.2f}" if r["mesa"] else "-"
        ratio = f"{r['raster'] / r['mesa']:.2f}" if r["mesa"] else "-"
        lines.append(f"| {r['name']} | {r['raster'] * 1e3:.2f} | {mesa} | {ratio} |")
    return "\n".join(lines)


def pytest_terminal_summary(terminalreporter):
    if not ROWS:
        return
    table = _table()
    terminalreporter.write_sep("=", "raster against Mesa llvmpipe (median frame, 2 threads)")
    terminalreporter.write_line(table)
    out = Path(__file__).parent / "results"
    out.mkdir(exist_ok=True)
    machine = f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}"
    (out / "latest.md").write_text(f"Machine: {machine}\n\n{table}\n")
