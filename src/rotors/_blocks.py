"""Run one formula over a batch of any size, in cache-sized blocks of transposed rows.

Each formula in the package is written once, on *stacked components*: for an input of shape
(n, w) it receives a (w + k, m) array whose row ``i`` is the contiguous column ``i`` of a block
of m rows, followed by copies of k of those rows (so that, for instance, ``u[1:4]`` and
``u[2:5]`` are the components of a 3-vector turned cyclically, which a cross product needs).
One numpy operation then handles three components at once on contiguous memory, where a
formula on separate strided columns would need three operations on strided memory.

:func:`apply` calls the formula on consecutive blocks of rows that stay in cache, instead of
making one pass over memory per operation. The loop is over blocks of thousands of rows, never
over elements. A batch of one element takes the same code (a block of one row), so a single
element and the same element inside any batch go through the same floating-point operations
and give the same bits.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from . import _checks
from ._checks import FloatArray

#: Rows per block: 8192 rows of a few doubles, with the formula's temporaries, stay in a core's
#: L2 cache (the benchmarks' best block size on the development machine).
BLOCK_ROWS = 8192

Formula = Callable[..., FloatArray]
Twin = Callable[..., tuple[float, ...]]


def broadcast_rows(arrays: tuple[FloatArray, ...], names: str) -> tuple[tuple[int, ...], list[FloatArray]]:
    """Broadcast the leading axes of ``arrays`` together and flatten each to (n, w) rows.

    Returns the common leading shape and, for each array of shape (..., w), an (n, w) array: a
    view of the input when it already has the full shape (any memory layout; :func:`apply`
    copies each block anyway), else a broadcast copy.
    """
    shape = _checks.batch_shape(*(a.shape[:-1] for a in arrays), names=names)
    rows = []
    for a in arrays:
        if a.shape[:-1] != shape:
            a = np.broadcast_to(a, shape + a.shape[-1:])
        rows.append(a.reshape(-1, a.shape[-1]))
    return shape, rows


#: The rows of each input's stack, by input width: a quaternion's stack is [s, x, y, z, x, y],
#: so that its rows 1:4, 2:5 and 3:6 are (x, y, z), (y, z, x) and (z, x, y); a vector's stack
#: is [a, b, c, a, b], with rows 0:3, 1:4 and 2:5 (a, b, c), (b, c, a) and (c, a, b).
STACKS = {4: np.array([0, 1, 2, 3, 1, 2]), 3: np.array([0, 1, 2, 0, 1])}


def apply(formula: Formula, width: int, rows: list[FloatArray],
          one: Twin | None = None) -> tuple[FloatArray, bool]:
    """Return the (n, width) float array of ``formula`` applied to blocks of ``rows``, and its check.

    For each (n, w) array of ``rows`` the formula receives the block's transposed stack, of
    w + 2 rows for a quaternion or a vector (see :data:`STACKS`); it returns the
    (width, m) stack of the output's columns. Floating-point exceptions (a division by zero,
    an overflow) are not raised here: they leave inf or NaN in the result, for the caller to
    check and explain. The second value is True when the sum of every block of the result is
    finite, which it is whenever every entry is finite and the entries are not near the float
    limit (the sum is computed while the block is still in cache, so the check costs no pass
    over memory). When it is False, the caller looks at the entries themselves.

    ``one``, the formula's twin on Python floats (the components of one row of each input, in
    order, returning the ``width`` output components), computes a batch of one: numpy calls on
    one-element arrays would cost a microsecond each. The twin must make the same operations in
    the same order as ``formula``, so that a single element and the same element in a batch
    give the same bits; a division by zero there gives NaN, as it would in numpy.
    """
    n = rows[0].shape[0]
    if n == 1 and one is not None:
        try:
            result = one(*(x for r in rows for x in r[0].tolist()))
        except ZeroDivisionError:
            result = (math.nan,) * width
        return np.array([result]), all(map(math.isfinite, result))
    out = np.empty((n, width))
    finite = True
    with np.errstate(all="ignore"):
        for start in range(0, n, BLOCK_ROWS):
            stop = min(start + BLOCK_ROWS, n)
            stacks = [r[start:stop].T[STACKS[r.shape[1]]] for r in rows]  # contiguous rows
            result = formula(*stacks)
            finite = finite and math.isfinite(np.add.reduce(result, axis=None))
            out[start:stop] = result.T
    return out, finite
