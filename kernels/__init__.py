"""The Numba kernels of raster: plain arrays and scalars in, arrays written in place.

This package never imports ``raster``; ``kernels.key`` is its one contract
with the front end.
"""

import os

# GNU OpenMP (Numba's "omp" threading layer) lets idle worker threads spin
# between parallel regions.  A frame runs several short kernels back to back,
# and on a shared or loaded machine each spinning thread takes a core from the
# thread that has work: a 1k-triangle frame measured 48 ms spinning and 4.4 ms
# with passive waiting (bench/RESULTS.md).  Waking a sleeping thread costs
# microseconds.  A user's own setting wins; it must be made before the first
# parallel kernel runs.
os.environ.setdefault("OMP_WAIT_POLICY", "passive")


def _drop_stale_cache() -> None:
    """Delete the on-disk kernels when any kernel source changed since they were cached.

    Numba checks a cached function against its own file only: a variant of
    ``kernels.raster`` cached before an edit of ``kernels.texture`` (which it
    inlines) would still load, with the old texture code.  One stamp over all
    the package's sources, kept beside the cache, catches that.  A fresh
    install has no cache, so nothing is dropped; a read-only install is left
    alone.
    """
    here = os.path.dirname(os.path.abspath(__file__))
    cache = os.path.join(here, "__pycache__")
    try:
        names = sorted(n for n in os.listdir(here) if n.endswith(".py"))
        stamp = ";".join(f"{n}:{os.stat(os.path.join(here, n)).st_mtime_ns}:{os.stat(os.path.join(here, n)).st_size}"
                         for n in names)
        path = os.path.join(cache, "kernels.stamp")
        with open(path) if os.path.exists(path) else open(os.devnull) as f:
            if f.read() == stamp:
                return
        for n in os.listdir(cache) if os.path.isdir(cache) else ():
            if n.endswith((".nbi", ".nbc")):
                os.remove(os.path.join(cache, n))
        os.makedirs(cache, exist_ok=True)
        with open(path, "w") as f:
            f.write(stamp)
    except OSError:
        pass  # a read-only or vanished cache: Numba's own checks still apply


if not os.environ.get("NUMBA_CACHE_DIR"):
    _drop_stale_cache()
