"""Software prefetch of an array's row, for gathers whose order no hardware prefetcher can guess.

The raster kernel reads each triangle's row (its box, edges, planes and
vertex numbers, in several arrays) as it meets the triangle in a tile's
list.  A tile lists every triangle that touches it, so consecutive entries
are rows that are near one another but not adjacent, and each read of a new
row waits for memory: perf showed the first load of a row as the kernel's
hottest instruction.  ``prefetch(a, i)`` asks for row ``i`` of ``a`` (the
cache line holding its first element) without waiting for it, so a loop can
ask for the rows it will need a few iterations ahead.

A prefetch has no effect on results and never faults, but the address is
still computed from ``i``: callers keep ``i`` within the array.
"""

from llvmlite import ir
from numba import types
from numba.core import cgutils
from numba.extending import intrinsic, overload

# llvm.prefetch's arguments: a read, kept in every cache level (locality 3), of data.
_READ, _KEEP_EVERYWHERE, _DATA = 0, 3, 1


@intrinsic
def _prefetch_row(typingctx, arr, i):
    if not (isinstance(arr, types.Array) and isinstance(i, types.Integer)):
        return None

    def codegen(context, builder, sig, args):
        ary = context.make_array(sig.args[0])(context, builder, value=args[0])
        stride = cgutils.unpack_tuple(builder, ary.strides, sig.args[0].ndim)[0]
        index = context.cast(builder, args[1], sig.args[1], types.intp)
        base = builder.ptrtoint(ary.data, cgutils.intp_t)
        addr = builder.add(base, builder.mul(index, stride))
        i8p = ir.IntType(8).as_pointer()
        i32 = ir.IntType(32)
        fnty = ir.FunctionType(ir.VoidType(), [i8p, i32, i32, i32])
        fn = cgutils.get_or_insert_function(builder.module, fnty, "llvm.prefetch.p0")
        builder.call(fn, [builder.inttoptr(addr, i8p), ir.Constant(i32, _READ),
                          ir.Constant(i32, _KEEP_EVERYWHERE), ir.Constant(i32, _DATA)])
        return context.get_dummy_value()

    return types.none(arr, i), codegen


def prefetch(arr, i):
    """Ask the caches for row ``i`` of ``arr`` (0 <= i < len(arr)); does nothing outside jitted code."""
    return None


@overload(prefetch, jit_options=dict(forceinline=True))
def _prefetch(arr, i):
    if isinstance(arr, types.Array) and isinstance(i, types.Integer):
        return lambda arr, i: _prefetch_row(arr, i)
    return None
