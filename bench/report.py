"""The suite's one table: rows recorded by the benchmarks, rendered at the end.

Every benchmark records its figures here (``record``), raster's and
llvmpipe's from the same run; ``conftest.py`` prints the table when pytest
finishes and writes it to ``bench/results/latest.md`` (and, when the run was
started by ``python -m bench``, to ``bench/RESULTS.md`` with the machine it
ran on).  Rows are grouped in a fixed order whatever order the tests ran in.

A row holds one quantity in one unit for both sides:

- ``"s"``: seconds (frame times, compile times); ratio raster / llvmpipe,
  below 1 means raster is faster;
- ``"bytes"``: peak resident memory; ratio raster / llvmpipe;
- ``"pix/s"``: a throughput with no llvmpipe counterpart (the plain fill).

Fill rows carry ``pixels`` (pixels shaded per frame), and their notes get
both sides' pixel rates and the fraction of the machine's measured limit.
"""

from __future__ import annotations

import datetime as _dt
import os
import platform
import subprocess
import sys
from pathlib import Path

GROUPS = {
    "meshes": "Gouraud meshes (unlit, per-vertex colours, depth test)",
    "lit": "Lit Gouraud meshes",
    "fill": "Fill",
    "textured": "Textured, lit, trilinear",
    "draws": "Many small draws through raster.gl",
    "large": "Large mesh",
    "models": "Real models (trimesh files to raster.models.Model)",
    "specialised": "Specialised against generic kernel",
    "antialias": "Anti-aliasing (samples per pixel, multisampling against supersampling)",
    "outputs": "Outputs beside colour (raster.render outputs=...)",
    "antialias": "Anti-aliasing (raster.render samples=, antialias=)",
    "compile": "Compile time (fresh process)",
    "memory": "Peak memory (resident set, fresh process)",
}

ROWS: list[dict] = []
SKIPPED: list[tuple[str, str]] = []  # (test id, reason)
FAILED: list[tuple[str, str]] = []  # (test id, first line of the error)

#: Set by conftest from ``--quick``: fewer rounds, the quick subset only.
QUICK = False


def record(group: str, name: str, raster=None, mesa=None, unit: str = "s", note: str = "", **info) -> dict:
    """Add one row; ``raster``/``mesa`` in ``unit`` (None where not measured)."""
    if group not in GROUPS:
        raise ValueError(f"unknown group {group!r}; one of {list(GROUPS)}")
    row = dict(group=group, name=name, raster=raster, mesa=mesa, unit=unit, note=note, **info)
    ROWS.append(row)
    return row


def rounds(n: int) -> int:
    """Rounds to time: ``n``, or at most 5 in the quick run."""
    return min(n, 5) if QUICK else n


# -- formatting ------------------------------------------------------------------


def fmt(value, unit: str) -> str:
    if value is None:
        return "-"
    if unit == "s":
        return f"{value * 1e3:.2f} ms" if value < 1.0 else f"{value:.2f} s"
    if unit == "bytes":
        return f"{value / 2**20:,.0f} MiB"
    if unit == "pix/s":
        return f"{value / 1e9:.2f} Gpix/s"
    return f"{value:.4g} {unit}"


def rate(pixels: float, seconds: float | None) -> str:
    if not seconds:
        return "-"
    r = pixels / seconds
    return f"{r / 1e9:.2f} Gpix/s" if r >= 1e9 else f"{r / 1e6:.0f} Mpix/s"


def fill_limit() -> float | None:
    for r in ROWS:
        if r.get("limit"):
            return r["raster"]
    return None


def _notes(row: dict) -> str:
    notes = []
    pixels = row.get("pixels")
    if pixels:
        sides = [f"{who} {rate(pixels, row[key])}" for who, key in (("raster", "raster"), ("llvmpipe", "mesa"))
                 if row[key]]
        if sides:
            notes.append(", ".join(sides))
        limit = fill_limit()
        if limit and row["raster"]:
            notes.append(f"{pixels / row['raster'] / limit:.0%} of the plain fill limit")
    if row.get("note"):
        notes.append(row["note"])
    return "; ".join(notes)


def table() -> str:
    lines = ["| scene | raster | llvmpipe | raster / llvmpipe | notes |", "|---|---:|---:|---:|---|"]
    order = {g: i for i, g in enumerate(GROUPS)}
    rows = sorted(ROWS, key=lambda r: order[r["group"]])  # stable: test order within a group
    group = None
    for r in rows:
        if r["group"] != group:
            group = r["group"]
            lines.append(f"| **{GROUPS[group]}** | | | | |")
        ratio = "-"
        if r["raster"] is not None and r["mesa"] and r["unit"] in ("s", "bytes"):
            ratio = f"{r['raster'] / r['mesa']:.2f}"
        lines.append(f"| {r['name']} | {fmt(r['raster'], r['unit'])} | {fmt(r['mesa'], r['unit'])} "
                     f"| {ratio} | {_notes(r)} |")
    return "\n".join(lines)


def not_measured() -> str:
    lines = []
    for nodeid, reason in SKIPPED:
        lines.append(f"- skipped `{nodeid}`: {reason}")
    for nodeid, error in FAILED:
        lines.append(f"- FAILED `{nodeid}`: {error}")
    return "\n".join(lines)


# -- the machine ----------------------------------------------------------------


def _cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            info = f.read()
    except OSError:
        return platform.processor() or platform.machine()
    model = next((ln.split(":", 1)[1].strip() for ln in info.splitlines() if ln.startswith("model name")),
                 platform.machine())
    flags = next((ln.split(":", 1)[1].split() for ln in info.splitlines() if ln.startswith("flags")), [])
    simd = [f for f in ("avx2", "avx512f") if f in flags]
    return model + (f" ({', '.join(simd)})" if simd else "")


def _memory_total() -> str:
    try:
        with open("/proc/meminfo") as f:
            kb = int(next(ln for ln in f if ln.startswith("MemTotal")).split()[1])
        return f"{kb / 2**20:.1f} GiB"
    except (OSError, StopIteration, ValueError):
        return "?"


def _git() -> str:
    root = Path(__file__).resolve().parent.parent
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=root, capture_output=True,
                              text=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--", "raster", "kernels"], cwd=root,
                               capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "?"
    return head + (" (raster/ or kernels/ with uncommitted changes)" if dirty else "")


def machine(load_before=None) -> list[str]:
    """Lines describing the machine and the software, for RESULTS.md."""
    import numpy

    try:
        import numba

        numba_version = numba.__version__
        try:
            layer = numba.threading_layer()
        except ValueError:  # no parallel kernel ran in this process
            layer = "not initialised in the pytest process"
        threads = numba.config.NUMBA_NUM_THREADS
    except ImportError:
        numba_version, layer, threads = "not installed", "-", "-"
    try:
        from raster.gl import mesa

        renderer = mesa.renderer() if mesa.available() else "unavailable: " + mesa.unavailable_reason()
    except Exception as e:  # noqa: BLE001 - the report must still be written
        renderer = f"unavailable ({type(e).__name__}: {e})"
    try:
        affinity = len(os.sched_getaffinity(0))
    except AttributeError:
        affinity = os.cpu_count()
    load_after = os.getloadavg() if hasattr(os, "getloadavg") else None
    load = ""
    if load_before is not None and load_after is not None:
        load = (f"load average {load_before[0]:.2f} at the start, {load_after[0]:.2f} at the end "
                f"(on {os.cpu_count()} logical CPUs; other work on the machine makes figures noisy)")
    knobs = ", ".join(f"{k}={os.environ[k]}" for k in ("OMP_WAIT_POLICY", "NUMBA_THREADING_LAYER",
                                                       "NUMBA_CPU_FEATURES", "NUMBA_CPU_NAME", "NUMBA_CACHE_DIR",
                                                       "RASTER_VECTOR_BITS") if k in os.environ)
    import kernels

    vectors = "512-bit vectors" if kernels.WIDE_VECTORS else "LLVM's default vector width"
    return [
        f"- CPU: {_cpu_model()}, {os.cpu_count()} logical CPUs ({affinity} usable), {_memory_total()} RAM",
        f"- Python {platform.python_version()}, numpy {numpy.__version__}, numba {numba_version} "
        f"(threading layer {layer}, NUMBA_NUM_THREADS={threads}, {vectors}{', ' + knobs if knobs else ''})",
        f"- Mesa: {renderer}, LP_NUM_THREADS=2",
        f"- raster at git {_git()}",
        *([f"- {load}"] if load else []),
    ]


def document(command: str, load_before=None, quick: bool = False) -> str:
    now = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    parts = [
        "# Benchmark results" + (" (quick subset)" if quick else ""),
        "",
        f"Measured {now} with `{command}`; every row's two sides come from the same run. "
        "Times are medians of the frames (clear + draw, no read-back), 2 threads each; "
        "ratio below 1 means raster is faster. See `docs/benchmarks.md` for what each scene is.",
        "",
        "Machine:",
        "",
        *machine(load_before),
        "",
        table(),
        "",
    ]
    missing = not_measured()
    if missing:
        parts += ["Not measured in this run:", "", missing, ""]
    return "\n".join(parts)


def write(path: Path, command: str, load_before=None, quick: bool = False) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(document(command, load_before, quick))


def command_line() -> str:
    return " ".join([Path(sys.executable).name, *sys.argv])
