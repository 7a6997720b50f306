"""The depth comparison, one of GL's eight functions, chosen at compile time."""

from numba import njit

from .key import ALWAYS, EQUAL, GEQUAL, GREATER, LEQUAL, LESS, NEVER, NOTEQUAL


@njit(forceinline=True, error_model="numpy")
def depth_pass(func, z, stored):
    """Whether a fragment at depth ``z`` passes against ``stored``; ``func`` is a literal."""
    if func == NEVER:
        return False
    elif func == LESS:
        return z < stored
    elif func == EQUAL:
        return z == stored
    elif func == LEQUAL:
        return z <= stored
    elif func == GREATER:
        return z > stored
    elif func == NOTEQUAL:
        return z != stored
    elif func == GEQUAL:
        return z >= stored
    else:
        return True
