"""Fragment colour: interpolation of vertex attributes and packing to RGBA8."""

import numpy as np
from numba import njit


@njit(forceinline=True, error_model="numpy")
def to_unorm8(c):
    """GL's conversion of a colour channel to 8 bits: round(clamp(c) * 255)."""
    return np.uint32(min(max(c, np.float32(0.0)), np.float32(1.0)) * np.float32(255.0) + np.float32(0.5))


@njit(forceinline=True, error_model="numpy")
def pack(r, g, b, a):
    return to_unorm8(r) | (to_unorm8(g) << 8) | (to_unorm8(b) << 16) | (to_unorm8(a) << 24)
