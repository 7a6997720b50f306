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


def _wide_vectors() -> bool:
    """Let LLVM use 512-bit vectors on a CPU with AVX-512; whether it was switched on.

    LLVM's tuning for these CPUs prefers 256-bit vectors even where AVX-512
    is there, to spare the clock drop wide instructions once caused; the
    block loops of the raster kernel run a quarter faster with 512 (1k torus
    at 1920x1080, raster and clear on one thread: 6.1 to 4.4 ms; 32 layers
    back to front at 512x512: 10.5 to 9.2 ms) and give identical images, as
    no loop here reassociates floats and no vector maths library is used.
    ``RASTER_VECTOR_BITS=256`` keeps LLVM's choice; a user's own
    ``NUMBA_CPU_FEATURES`` or ``NUMBA_CPU_NAME`` wins.  It must be set before Numba builds its
    code generator (the first ``@njit`` anywhere in the process), so a
    process that compiled Numba code before importing ``kernels`` keeps
    256-bit vectors.
    """
    import numba
    from numba.core import registry

    if os.environ.get("RASTER_VECTOR_BITS", "512") == "256":
        return False
    if numba.config.CPU_FEATURES is not None or numba.config.CPU_NAME is not None:
        return False  # the user chose the target
    if "_toplevel_target_context" in vars(registry.cpu_target):
        return False  # the code generator exists already, with its features fixed
    from llvmlite import binding

    features = binding.get_host_cpu_features().flatten()
    if "+avx512f" not in features.split(","):
        return False
    numba.config.CPU_FEATURES = features + ",-prefer-256-bit"
    return True


WIDE_VECTORS = _wide_vectors()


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
