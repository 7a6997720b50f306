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
