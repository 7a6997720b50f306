"""raster: the OpenGL fixed-function pipeline on the CPU, in NumPy and Numba."""
