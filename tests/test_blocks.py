"""The block machinery behind mul, rotate and to_matrix: twins agree bit for bit, blocks join.

Each formula of :mod:`rotors.quaternion` is written twice: on stacked numpy blocks, and as a twin
on Python floats that computes a batch of one. The two must make the same floating-point
operations in the same order; these tests compare their bits (signs of zeros included) on
random, special and extreme rows, and check that results do not depend on where a row falls
in the blocks. (Speed is measured by ``benchmarks/speed.py``, never asserted.)
"""

from __future__ import annotations

import numpy as np
import pytest

from rotors import _blocks
from rotors import quaternion as qt

rng = np.random.default_rng(20181)


def special_rows(width: int) -> np.ndarray:
    """Random rows, rows with exact zeros and ones, signed zeros, and scales far from 1."""
    rows = [rng.normal(size=(300, width)),
            rng.integers(-2, 3, size=(60, width)).astype(float),
            np.where(rng.random((60, width)) < 0.5, -0.0, 0.0) + np.eye(width)[rng.integers(0, width, 60)],
            rng.normal(size=(40, width)) * 10.0 ** rng.integers(-3, 4, size=(40, 1))]
    return np.concatenate(rows)


def bits(x: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(x, dtype=np.float64).view(np.int64)


@pytest.mark.parametrize("formula, one, widths", [
    (qt._product, qt._product_one, (4, 4)),
    (qt._rotated, qt._rotated_one, (4, 3)),
    (qt._matrix, qt._matrix_one, (4,)),
])
def test_twin_on_python_floats_gives_the_bits_of_the_stacked_formula(formula, one, widths):
    inputs = [special_rows(w) for w in widths]
    n = min(len(x) for x in inputs)
    inputs = [x[:n] for x in inputs]
    stacks = [x.T[_blocks.STACKS[x.shape[1]]] for x in inputs]
    with np.errstate(all="ignore"):
        stacked = formula(*stacks).T
    for i in range(n):
        try:
            twin = np.array(one(*(c for x in inputs for c in x[i].tolist())))
        except ZeroDivisionError:
            assert not np.isfinite(stacked[i]).all()
            continue
        np.testing.assert_array_equal(bits(twin), bits(stacked[i]), err_msg=f"row {i}")


@pytest.mark.parametrize("call, widths", [
    (qt.mul, (4, 4)),
    (qt.rotate, (4, 3)),
    (qt.to_matrix, (4,)),
])
def test_every_row_of_a_multi_block_batch_equals_the_row_alone(call, widths):
    n = 2 * _blocks.BLOCK_ROWS + 5
    inputs = [rng.normal(size=(n, w)) for w in widths]
    batch = call(*inputs)
    for i in [0, 1, _blocks.BLOCK_ROWS - 1, _blocks.BLOCK_ROWS, _blocks.BLOCK_ROWS + 1, n - 1,
              *rng.integers(0, n, 40)]:
        np.testing.assert_array_equal(bits(call(*(x[i] for x in inputs))), bits(batch[i]))


def test_one_rotation_on_many_vectors_blocks_join_and_stay_c_ordered():
    n = 3 * qt._MATRIX_BLOCK_ROWS + 7
    q, v = rng.normal(size=4), rng.normal(size=(n, 3))
    out = qt.rotate(q, v)
    assert out.flags.c_contiguous
    np.testing.assert_allclose(out, v @ qt.to_matrix(q).T, rtol=0, atol=1e-14)
    grid = qt.rotate(q, v[: 6 * 5].reshape(2, 3, 5, 3))
    assert grid.shape == (2, 3, 5, 3)
    np.testing.assert_array_equal(grid.reshape(-1, 3), out[:30])


def test_results_are_c_ordered_for_any_input_layout():
    q = np.asfortranarray(rng.normal(size=(50, 4)))
    v = rng.normal(size=(3, 50)).T  # a transposed view
    for out in (qt.mul(q, q), qt.rotate(q, v), qt.to_matrix(q)):
        assert out.flags.c_contiguous
    np.testing.assert_array_equal(qt.rotate(q, v), qt.rotate(np.ascontiguousarray(q), np.ascontiguousarray(v)))
