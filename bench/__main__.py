"""``python -m bench``: run the whole benchmark suite and print one table.

    python -m bench              # every scene; writes bench/RESULTS.md
    python -m bench --quick      # a subset in about 2 minutes; writes bench/results/quick.md
    python -m bench -k fill      # extra arguments go to pytest (a partial run writes results/latest.md only)

Runs pytest on ``bench/`` in a child process with ``NUMBA_NUM_THREADS=2``
(Mesa's side always uses ``LP_NUM_THREADS=2``), pytest-benchmark's garbage
collector off during timings and no pytest cache.  The table (raster's and
llvmpipe's medians and their ratio, from the same run) is printed at the end
and written, with the machine it ran on, to ``bench/RESULTS.md`` (full run),
``bench/results/quick.md`` (``--quick``) and always ``bench/results/latest.md``.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench", description="raster against Mesa llvmpipe, one table.")
    p.add_argument("--quick", action="store_true", help="the quick subset (about 2 minutes), fewer rounds")
    p.add_argument("--output", type=Path, default=None,
                   help="where to write the results (default bench/RESULTS.md, or bench/results/quick.md with --quick)")
    a, extra = p.parse_known_args(argv)

    partial = any(arg == "-k" or arg.startswith("-k") or arg.endswith(".py") or "::" in arg for arg in extra)
    if a.output is not None:
        output = a.output.resolve()
    elif a.quick:
        output = HERE / "results" / "quick.md"
    elif partial:
        output = None  # a selection is not "the latest table"
    else:
        output = HERE / "RESULTS.md"

    env = dict(os.environ)
    env.setdefault("NUMBA_NUM_THREADS", "2")
    env["RASTER_BENCH_COMMAND"] = " ".join(["python -m bench", *(argv if argv is not None else sys.argv[1:])])
    if output is not None:
        env["RASTER_BENCH_RESULTS"] = str(output)
    else:
        env.pop("RASTER_BENCH_RESULTS", None)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), *filter(None, [env.get("PYTHONPATH")])])
    cmd = [
        sys.executable, "-m", "pytest", str(HERE) if not any(x.endswith(".py") or "::" in x for x in extra) else "",
        "-p", "no:cacheprovider",
        "--benchmark-disable-gc",
        "--benchmark-columns=min,median,iqr,rounds",
        "--benchmark-sort=name",
        "-q", "-rs",
        *(["--quick"] if a.quick else []),
        *extra,
    ]
    cmd = [c for c in cmd if c]
    return subprocess.call(cmd, cwd=ROOT, env=env)


if __name__ == "__main__":
    sys.exit(main())
