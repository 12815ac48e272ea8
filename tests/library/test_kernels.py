"""The block machinery behind mul, rotate and to_matrix: blocks join, checks see every row.

:mod:`rotors._blocks` runs each formula on Python floats for one element and on cache-sized
blocks of rows for a batch, and checks a batch's result by one sum per block. These tests
check that a row's result does not depend on where it falls in the blocks, that a bad entry in
any block is still reported, and that the cheap sum check falls back to the entries when
large finite results make the sum overflow. (Speed is measured by ``benchmarks/speed.py``,
never asserted.)
"""

from __future__ import annotations

import re
import tracemalloc

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rotors import _blocks
from rotors import quaternion as qt
from rotors.quaternion import _algebra

rng = np.random.default_rng(20181)
N = 2 * _blocks.BLOCK_ROWS + 5
EDGES = [0, 1, _blocks.BLOCK_ROWS - 1, _blocks.BLOCK_ROWS, _blocks.BLOCK_ROWS + 1, N - 1]


def bits(x: np.ndarray) -> np.ndarray:
    """The float64 bit patterns (signs of zeros included)."""
    return np.ascontiguousarray(x, dtype=np.float64).view(np.int64)


@pytest.mark.parametrize("call, widths", [(qt.mul, (4, 4)), (qt.rotate, (4, 3)), (qt.to_matrix, (4,))])
def test_every_row_of_a_multi_block_batch_has_the_bits_of_the_row_alone(call, widths):
    inputs = [rng.normal(size=(N, w)) for w in widths]
    batch = call(*inputs)
    for i in [*EDGES, *rng.integers(0, N, 30)]:
        np.testing.assert_array_equal(bits(call(*(x[i] for x in inputs))), bits(batch[i]))


@pytest.mark.parametrize("row", EDGES)
@pytest.mark.parametrize("call, widths, bad, message", [
    (qt.mul, (4, 4), 1, "q contains NaN"),
    (qt.rotate, (4, 3), 1, "v contains NaN"),
    (qt.rotate, (4, 3), 0, "q contains NaN"),
    (qt.to_matrix, (4,), 0, "q contains NaN"),
])
def test_a_bad_entry_in_any_block_is_named(call, widths, bad, message, row):
    inputs = [rng.normal(size=(N, w)) for w in widths]
    inputs[bad][row, -1] = np.inf
    with pytest.raises(ValueError, match=message):
        call(*inputs)


def test_one_rotation_of_many_vectors_reports_a_bad_vector_anywhere():
    v = rng.normal(size=(N, 3))
    v[N // 2, 1] = np.nan
    with pytest.raises(ValueError, match="v contains NaN"):
        qt.rotate([1.0, 2.0, 3.0, 4.0], v)


def test_finite_results_whose_block_sum_overflows_are_returned_exactly():
    # Every entry is finite, but their sum is not: the cheap check must fall back, not raise.
    p = np.tile([1e154, 0.0, 0.0, 0.0], (N, 1))
    q = np.tile([1e154, 0.0, 0.0, 0.0], (N, 1))
    np.testing.assert_array_equal(qt.mul(p, q)[:, 0], np.full(N, 1e154 * 1e154))
    v = np.tile([1e307, 1e307, 1e307], (N, 1))
    half_turn_z = [0.0, 0.0, 0.0, 1.0]
    expected = np.tile([-1e307, -1e307, 1e307], (N, 1))
    np.testing.assert_array_equal(qt.rotate(half_turn_z, v), expected)            # one q, many v
    np.testing.assert_array_equal(qt.rotate(np.tile(half_turn_z, (N, 1)), v), expected)  # paired


def test_one_rotation_of_a_grid_of_vectors_keeps_the_grid():
    q, v = rng.normal(size=4), rng.normal(size=(2, 3, 5, 3))
    out = qt.rotate(q, v)
    assert out.shape == (2, 3, 5, 3)
    np.testing.assert_allclose(out, v @ qt.to_matrix(q).T, rtol=0, atol=1e-14)


# --- memory: a few blocks long, whatever the batch ------------------------------------------
# rotate on a batch runs its formula block by block: its temporaries are block-long arrays, a
# fixed number of them however long the batch. to_matrix runs its kernel, which writes every
# value through out= into _SCRATCH scratch rows one block long and a 9-row block buffer. One
# quaternion on many vectors is one BLAS product a block, checked by a sum.


SLACK = 16 * 1024  # the Python objects of a call; a block-long temporary is 4 times this


BLOCK_BYTES = 8 * _blocks.BLOCK_ROWS
# the formula's block-long temporaries alive at once (15 measured), and the 7 input columns
# (q's 4 and v's 3) copied out of each block so that the formula reads contiguous memory
ROTATE_TEMPORARIES = 16 + 7


def _allocated_beyond_the_result(call):
    """Return the result of ``call()`` and the most bytes it held at once besides the result."""
    call()  # a first call may fill numpy's caches
    tracing = tracemalloc.is_tracing()
    if not tracing:
        tracemalloc.start()
    try:
        tracemalloc.reset_peak()
        before, _ = tracemalloc.get_traced_memory()
        out = call()
        _, peak = tracemalloc.get_traced_memory()
    finally:
        if not tracing:
            tracemalloc.stop()
    return out, peak - before - out.nbytes


@pytest.mark.parametrize("blocks", [2, 8])
def test_a_batch_of_rotations_allocates_the_same_few_blocks_at_any_length(blocks):
    n = blocks * _blocks.BLOCK_ROWS + 5  # full blocks and a short one
    local = np.random.default_rng(20)
    q, v = local.normal(size=(n, 4)), local.normal(size=(n, 3))
    out, extra = _allocated_beyond_the_result(lambda: qt.rotate(q, v))
    assert extra <= ROTATE_TEMPORARIES * BLOCK_BYTES + SLACK, extra / BLOCK_BYTES
    ref = Rotation.from_quat(q[:, [1, 2, 3, 0]]).apply(v)
    np.testing.assert_allclose(out, ref, rtol=0, atol=1e-14 * np.abs(v).max())


def test_a_batch_of_matrices_allocates_only_its_result_the_scratch_and_one_block_buffer():
    n = 2 * _blocks.BLOCK_ROWS + 5
    q = np.random.default_rng(21).normal(size=(n, 4))
    out, extra = _allocated_beyond_the_result(lambda: qt.to_matrix(q))
    assert extra <= (_algebra._SCRATCH + 9) * BLOCK_BYTES + SLACK, extra / BLOCK_BYTES
    np.testing.assert_allclose(out, Rotation.from_quat(q[:, [1, 2, 3, 0]]).as_matrix(), rtol=0, atol=1e-15)


def test_one_quaternion_on_many_vectors_allocates_only_the_result():
    """The product's finiteness is read from one sum a block, not from an array of n flags."""
    n = 2 * _algebra._PRODUCT_COLUMNS + 5
    local = np.random.default_rng(22)
    q, v = local.normal(size=4), local.normal(size=(n, 3))
    out, extra = _allocated_beyond_the_result(lambda: qt.rotate(q, v))
    assert extra <= SLACK, extra
    np.testing.assert_allclose(out, Rotation.from_quat(q[[1, 2, 3, 0]]).apply(v), rtol=0, atol=1e-14 * np.abs(v).max())


# --- the block runner, rotors._blocks ---------------------------------------------------------------


def message(text: str) -> str:
    return f"^{re.escape(text)}$"


def test_broadcast_rows_flattens_to_contiguous_rows():
    a = np.arange(8.0).reshape(2, 1, 4)
    b = np.arange(12.0).reshape(3, 4)
    shape, (ra, rb) = _blocks.broadcast_rows((a, b), "a and b")
    assert shape == (2, 3)
    assert ra.shape == rb.shape == (6, 4)
    assert ra.flags.c_contiguous and rb.flags.c_contiguous
    np.testing.assert_array_equal(ra.reshape(2, 3, 4), np.broadcast_to(a, (2, 3, 4)))
    np.testing.assert_array_equal(rb.reshape(2, 3, 4), np.broadcast_to(b, (2, 3, 4)))
    with pytest.raises(ValueError, match=message("the leading shapes of a and b do not broadcast: (2, 1), (3,), (5,)")):
        _blocks.broadcast_rows((a, b, np.ones((5, 4))), "a and b")


@pytest.mark.parametrize("n", [2, 5, _blocks.BLOCK_ROWS, _blocks.BLOCK_ROWS + 1, 2 * _blocks.BLOCK_ROWS + 7])
def test_apply_runs_consecutive_cache_sized_blocks(n):
    """The formula sees each row once, in order, in blocks of at most BLOCK_ROWS rows."""
    seen: list[np.ndarray] = []

    def formula(x, y):
        seen.append(np.array(x))
        return x + y, x * y

    rows = [np.arange(2.0 * n).reshape(n, 2)]
    out, finite = _blocks.apply(formula, 2, rows)
    assert finite
    sizes = [len(block) for block in seen]
    expected = [_blocks.BLOCK_ROWS] * (n // _blocks.BLOCK_ROWS) + ([n % _blocks.BLOCK_ROWS] if n % _blocks.BLOCK_ROWS else [])
    assert sizes == expected
    np.testing.assert_array_equal(np.concatenate(seen), rows[0][:, 0])
    np.testing.assert_array_equal(out, np.stack([rows[0].sum(1), rows[0].prod(1)], axis=1))


def test_apply_on_one_row_calls_the_formula_on_python_floats():
    calls = []

    def formula(x, y, z):
        calls.append((type(x), type(z)))
        return (x - y, y * z)

    out, finite = _blocks.apply(formula, 2, [np.array([[1.5, 2.0]]), np.array([[4.0]])])
    assert finite
    assert calls == [(float, float)]
    assert out.shape == (1, 2) and out.dtype == np.float64
    np.testing.assert_array_equal(out, [[-0.5, 8.0]])


def test_apply_on_one_row_turns_a_division_by_zero_into_nan():
    out, finite = _blocks.apply(lambda x: (1.0 / x, x), 2, [np.array([[0.0]])])
    assert np.isnan(out).all() and out.shape == (1, 2)
    assert not finite


def test_apply_on_an_empty_batch():
    out, finite = _blocks.apply(lambda x, y: (x, y), 2, [np.empty((0, 2))])
    assert out.shape == (0, 2) and finite


def test_broadcast_rows_reuses_contiguous_inputs_of_the_full_shape():
    """No copy when nothing is broadcast: the rows are views of the inputs themselves."""
    a, b = np.ones((5, 2, 4)), np.zeros((5, 2, 3))
    shape, rows = _blocks.broadcast_rows((a, b), "a and b")
    assert shape == (5, 2)
    assert np.shares_memory(rows[0], a) and np.shares_memory(rows[1], b)
    shape, rows = _blocks.broadcast_rows((a, np.zeros((1, 2, 3))), "a and b")
    assert shape == (5, 2) and rows[1].shape == (10, 3)


def test_apply_on_a_batch_leaves_inf_for_the_caller_without_a_warning():
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        out, finite = _blocks.apply(lambda x: (1.0 / x,), 1, [np.array([[0.0], [2.0]])])
    assert not finite
    np.testing.assert_array_equal(out, [[np.inf], [0.5]])


@pytest.mark.parametrize("exponent", [0, -100, -499, -500, -501, -520, -700, -1000, -1070])
def test_length_is_correctly_rounded_at_every_scale_alone_and_in_a_batch(exponent):
    """The formulas' length (the vector part of a tiny rotation, a tiny Euler middle angle)
    against mpmath at 60 digits: correctly rounded (within half an ulp, plus the last bit of the
    sum of squares) where the squares underflow as where they do not, on Python floats and on
    arrays alike, to the bit."""
    import mpmath

    comps = rng.uniform(-1.0, 1.0, size=(40, 3)) * 2.0**exponent
    numbers = [_blocks.length(_blocks.operations(1.0), *map(float, row)) for row in comps]
    with np.errstate(over="ignore"):  # as under apply: the branch not taken may overflow
        arrays = _blocks.length(_blocks.operations(comps), *comps.T)
    np.testing.assert_array_equal(bits(np.array(numbers)), bits(arrays))
    with mpmath.workdps(60):
        exact = [float(mpmath.sqrt(sum(mpmath.mpf(float(c)) ** 2 for c in row))) for row in comps]
    np.testing.assert_allclose(arrays, exact, rtol=2 * 2.0**-52, atol=0.0)
    assert (arrays > 0.0).all()


@pytest.mark.parametrize("n", [1, _blocks.BLOCK_ROWS, 2 * _blocks.BLOCK_ROWS + 5])
def test_kernel_rows_runs_consecutive_blocks_and_trusts_a_certain_kernel(n):
    """A preallocating kernel (to_matrix's) sees each row once, in order, in blocks of at most
    BLOCK_ROWS rows, writing into one reused buffer. A block the kernel calls certain is finite
    unchecked; any other block is finite only if its sum is (large finite entries whose sum
    overflows read as 'look at the entries', for the caller)."""
    seen: list[np.ndarray] = []

    def kernel(certain, value):
        def run(buffer, scratch, x):
            seen.append(np.array(x))
            buffer[0] = x
            buffer[1:] = value
            return certain
        return run

    rows = [np.arange(float(n)).reshape(n, 1)]
    out, finite = _algebra._kernel_rows(kernel(False, 1.0), 3, rows)
    sizes = [len(block) for block in seen]
    assert sizes == [min(_blocks.BLOCK_ROWS, n - start) for start in range(0, n, _blocks.BLOCK_ROWS)]
    np.testing.assert_array_equal(np.concatenate(seen), rows[0][:, 0])
    np.testing.assert_array_equal(out, np.stack([rows[0][:, 0], np.ones(n), np.ones(n)], axis=1))
    assert finite
    assert _algebra._kernel_rows(kernel(True, 1e308), 3, rows)[1]  # 2e308 and more: inf
    assert not _algebra._kernel_rows(kernel(False, 1e308), 3, rows)[1]
