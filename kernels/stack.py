"""Small arrays on the stack, for per-block scratch that LLVM can prove private.

A loop that gathers from an array of unknown bounds (texels) and stores into
another heap array is not vectorised: LLVM cannot rule out that the two
overlap.  An ``alloca`` never escapes the function, so stores into it alias
nothing, and the same loop vectorises (PERF.md: texture loops, 5.5x).  Numba
has no stack arrays; ``stack_empty(64, np.float32)`` makes one: an ``alloca``
in the function's entry block (so a loop calling it allocates nothing),
wrapped as a 1-D C-contiguous array that lives until the function returns.
The size must be a literal integer; the array must not be returned.
``borrowed(a)`` is the same idea for an argument: a view of ``a`` without a
reference count, which the pieces of a kernel can be passed for free.
"""

import numpy as np
from llvmlite import ir
from numba import carray, njit, types
from numba.extending import intrinsic, overload

ALIGN = 64  # one cache line, a 512-bit vector


@intrinsic
def _alloca(typingctx, count, dtype):
    if not isinstance(count, types.IntegerLiteral):
        return None
    if isinstance(dtype, types.DType):
        element = dtype.dtype
    elif isinstance(dtype, types.NumberClass):
        element = dtype.instance_type
    else:
        return None
    n = count.literal_value

    def codegen(context, builder, sig, args):
        lty = context.get_data_type(element)
        with builder.goto_entry_block():
            ptr = builder.alloca(lty, size=ir.Constant(ir.IntType(64), n))
            ptr.align = ALIGN
        return ptr

    return types.CPointer(element)(count, dtype), codegen


def stack_empty(count, dtype):
    """An uninitialised (count,) array of ``dtype``; plain NumPy outside jitted code."""
    return np.empty(count, dtype=dtype)


@overload(stack_empty, prefer_literal=True, jit_options=dict(forceinline=True))
def _stack_empty(count, dtype):
    if not isinstance(count, types.IntegerLiteral):
        return None
    n = count.literal_value

    def impl(count, dtype):
        return carray(_alloca(n, dtype), n)

    return impl


def stack_empty_2d(rows, cols, dtype):
    """An uninitialised (rows, cols) C-contiguous array of ``dtype`` on the stack (``stack_empty``)."""
    return np.empty((rows, cols), dtype=dtype)


@overload(stack_empty_2d, prefer_literal=True, jit_options=dict(forceinline=True))
def _stack_empty_2d(rows, cols, dtype):
    if not (isinstance(rows, types.IntegerLiteral) and isinstance(cols, types.IntegerLiteral)):
        return None
    shape = (rows.literal_value, cols.literal_value)
    n = shape[0] * shape[1]

    def impl(rows, cols, dtype):
        return carray(_alloca(n, dtype), shape)

    return impl


@intrinsic
def _without_meminfo(typingctx, arr):
    if not isinstance(arr, types.Array):
        return None

    def codegen(context, builder, sig, args):
        ary = context.make_array(sig.args[0])(context, builder, value=args[0])
        out = context.make_array(sig.return_type)(context, builder, value=ary._getvalue())
        out.meminfo = context.get_constant_null(types.MemInfoPointer(sig.args[0].dtype))
        return out._getvalue()

    return arr(arr), codegen


def borrowed(arr):
    """A view of ``arr`` that holds no reference (a null meminfo), for a kernel's inner pieces;
    outside jitted code, ``arr`` itself.

    Numba increfs and decrefs an array for each jitted function it is passed
    to, an atomic operation each, and after LLVM's inlining many of the pairs
    stay (Numba's reference-count pruning gives up in a large function); on a
    null meminfo they return at once.  Only for arrays that outlive every use
    of the view: a kernel's arguments, used inside the call, never stored.
    """
    return arr


@overload(borrowed, jit_options=dict(forceinline=True))
def _borrowed(arr):
    if isinstance(arr, types.Array):
        return lambda arr: _without_meminfo(arr)
    return None
