"""kernels.prefetch: a hint that changes no result, and is really emitted."""

import numpy as np
import pytest
from numba import njit

from kernels.prefetch import prefetch


@njit
def _gather_prefetched(a, order, ahead):
    """``a[order]`` summed row by row, each row asked for ``ahead`` entries before it is read."""
    total = 0.0
    for k in range(order.shape[0]):
        if k + ahead < order.shape[0]:
            prefetch(a, order[k + ahead])
        for j in range(a.shape[1]):
            total += a[order[k], j]
    return total


@pytest.mark.parametrize("dtype", [np.float64, np.float32, np.int32, np.uint8])
@pytest.mark.parametrize("index_dtype", [np.int64, np.int32, np.uint32])
def test_prefetch_changes_no_result(dtype, index_dtype):
    rng = np.random.default_rng(1)
    a = rng.integers(0, 100, size=(5000, 3)).astype(dtype)
    order = rng.integers(0, len(a), size=20000).astype(index_dtype)
    expected = float(a[order].astype(np.float64).sum())
    for ahead in (1, 8, 64):
        assert _gather_prefetched(a, order, ahead) == expected


def test_prefetch_of_a_strided_view_changes_no_result():
    """Row i of a view is at data + i * strides[0]: a column slice and a reversed view."""
    a = np.arange(4000, dtype=np.float64).reshape(1000, 4)
    order = np.arange(1000)[::-1].copy()
    for view in (a[:, 1:3], a[::-1], a[::2]):
        want = float(view[order[order < len(view)]].sum())
        assert _gather_prefetched(view, order[order < len(view)], 4) == want


def test_prefetch_is_a_prefetch_instruction():
    """The intrinsic emits the CPU's prefetch, not nothing (it is only worth having if it does)."""
    a = np.zeros((16, 2))
    _gather_prefetched(a, np.arange(16), 2)
    asm = _gather_prefetched.inspect_asm(_gather_prefetched.signatures[0])
    assert "prefetch" in asm or "prfm" in asm  # x86, AArch64


def test_prefetch_outside_jitted_code_does_nothing():
    assert prefetch(np.zeros(3), 1) is None
