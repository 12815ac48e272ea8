"""Run one formula over a batch of any size: cache-sized blocks, or plain Python for one element.

Each formula in the package is written once, as a function of components that uses only
arithmetic, so it runs unchanged on Python numbers and on numpy arrays:

- for a batch of one, :func:`apply` calls it on Python floats, which costs a microsecond where
  a numpy expression costs one per operation;
- for a large batch, it calls it on consecutive row blocks that stay in cache, instead of
  making one pass over memory per operation. The loop is over blocks of thousands of rows,
  never over elements.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np

from . import _checks
from ._checks import FloatArray

#: Rows per block: 8192 rows of a few doubles, with the formula's temporaries, stay in a core's
#: L2 cache (the benchmarks' best block size on the development machine).
BLOCK_ROWS = 8192

Formula = Callable[..., tuple[Any, ...]]


class _Operations(NamedTuple):
    """The few functions beyond arithmetic that a formula may call, for one kind of operand:
    ``math``'s on Python numbers, numpy's on arrays. copysign is exact in both; on this
    machine the two libraries' atan2, sqrt, sin, cos, exp and log agree to the bit (10^6
    random arguments each, over their whole ranges); ``hypot`` does not, so no formula uses
    it. (A named tuple: no code of its own that runs at import.)"""

    atan2: Callable[..., Any]
    sqrt: Callable[..., Any]
    sin: Callable[..., Any]
    cos: Callable[..., Any]
    exp: Callable[..., Any]
    log: Callable[..., Any]
    where: Callable[..., Any]
    sinc: Callable[..., Any]
    copysign: Callable[..., Any]


def _array_sinc(x: FloatArray) -> FloatArray:
    return np.where(x == 0.0, 1.0, np.sin(x) / x)  # (0 / 0 where x is 0: apply ignores it)


_ON_NUMBERS = _Operations(atan2=math.atan2, sqrt=math.sqrt, sin=math.sin, cos=math.cos,
                          exp=math.exp, log=math.log, where=lambda c, a, b: a if c else b,
                          sinc=lambda x: 1.0 if x == 0.0 else math.sin(x) / x,
                          copysign=math.copysign)
_ON_ARRAYS = _Operations(atan2=np.arctan2, sqrt=np.sqrt, sin=np.sin, cos=np.cos, exp=np.exp,
                         log=np.log, where=np.where, sinc=_array_sinc, copysign=np.copysign)


def operations(x: object) -> _Operations:
    """Return the functions a formula calls on operands like ``x``: Python numbers for one
    element (:func:`apply`'s scalar path), numpy arrays for blocks of a batch."""
    return _ON_NUMBERS if isinstance(x, float) else _ON_ARRAYS


def length(ops: _Operations, *components: Any) -> Any:
    r"""Return :math:`\sqrt{\sum_i c_i^2}` of ``components`` (of ``ops``' kind) in a formula.

    Where the squares underflow (a length below about :math:`2^{-500}`, such as the vector
    part of a tiny rotation), the components are scaled by :math:`2^{600}` first (exact), so
    that a tiny length keeps every bit. Elsewhere the scaled squares may overflow to inf in the
    branch not taken, as :func:`apply` allows (it ignores floating-point exceptions).

    >>> from rotors import _blocks
    >>> _blocks.length(_blocks.operations(1.0), 3.0e-200, 4.0e-200)
    5e-200
    >>> _blocks.length(_blocks.operations(1.0), 0.6, 0.0, 0.8)
    1.0
    """
    big = 2.0**600
    first, *rest = components
    square, scaled = first * first, (first * big) * (first * big)
    for c in rest:  # over the two or three components, never over elements
        square = square + c * c
        scaled = scaled + (c * big) * (c * big)
    # pragma: no mutate start -- at the bound both are exact
    return ops.where(square < 2.0**-1000, ops.sqrt(scaled) * 2.0**-600, ops.sqrt(square))
    # pragma: no mutate end


def broadcast_rows(arrays: tuple[FloatArray, ...],
                   names: str = ""  # pragma: no mutate -- one array, or shapes checked first
                   ) -> tuple[tuple[int, ...], list[FloatArray]]:
    """Broadcast the leading axes of ``arrays`` together and flatten each to C-contiguous rows.

    ``names`` names the arrays in the message when their shapes do not broadcast (so one
    array needs none).

    Returns the common leading shape and, for each array of shape (..., w), an (n, w) array
    (a view of the input when it already has the full shape and is contiguous, else a copy).
    """
    if all(a.ndim == 1 for a in arrays):  # one element of each: one row, no broadcasting
        return (), [a.reshape(1, -1) for a in arrays]  # pragma: no mutate -- -2 is -1 too
    shapes = [a.shape[:-1] for a in arrays]
    # the common case: no broadcasting
    # pragma: no mutate start -- a shortcut: same rows either way
    same = all(other == shapes[0] for other in shapes[1:])
    # pragma: no mutate end
    # pragma: no mutate start -- equal shapes broadcast to themselves
    shape = shapes[0] if same else _checks.batch_shape(*shapes, names=names)
    # pragma: no mutate end
    rows = []
    for a in arrays:
        # pragma: no mutate start -- any negative size means the rest
        full = a if same else np.broadcast_to(a, shape + a.shape[-1:])
        rows.append(np.ascontiguousarray(full).reshape(-1, a.shape[-1]))
        # pragma: no mutate end
    return shape, rows


def one(formula: Formula, width: int, scalars: list[float]) -> tuple[FloatArray, bool]:
    """Return ``formula`` of one element's components (Python floats) as a (width,) array, and
    whether it is finite.

    Python floats round as numpy does, so this gives the bits of any batch that holds the same
    element. Where ``math`` raises (``math.exp(710.0)``, ``math.log(0.0)``, a division by
    zero) and numpy would give inf or NaN, the whole result is NaN.
    """
    try:
        result = formula(*scalars)
    except (ZeroDivisionError, OverflowError, ValueError):
        result = (np.nan,) * width
    values = np.array(result, dtype=np.float64)  # pragma: no mutate -- the formulas give floats
    return values, sum(result) * 0.0 == 0.0  # False: NaN or inf


def apply(formula: Formula, width: int, rows: list[FloatArray]) -> tuple[FloatArray, bool]:
    """Return the (n, width) float array of ``formula`` applied row by row to ``rows``, and a check.

    The columns of every row array are passed as positional arguments; ``formula`` returns
    the ``width`` output columns. Floating-point exceptions (a division by zero, an overflow)
    are not raised here: they leave inf or NaN in the result, for the caller to check and
    explain. The second value is True when the sum of every block of the result is finite, as
    it is whenever every entry is finite and the entries are not near the float limit: the
    sum is taken while the block is still in cache, so this check costs no pass over memory.
    When it is False, the caller looks at the entries themselves. On Python numbers, where
    ``math`` raises instead (``math.exp(710.0)``, ``math.log(0.0)``), the whole row is NaN: a
    formula must therefore never turn a non-finite intermediate into a finite result.
    """
    n = rows[0].shape[0]
    if n == 1:
        out, finite = one(formula, width, [x for r in rows for x in r[0].tolist()])
        return out.reshape(1, width), finite
    out = np.empty((n, width))
    finite = True
    with np.errstate(all="ignore"):
        for start in range(0, n, BLOCK_ROWS):
            block = slice(start, start + BLOCK_ROWS)
            # each column copied out of its rows once: the formula's dozens of operations then
            # read contiguous memory (1.6 times faster than strided columns for mul at 10^6)
            columns = [c for r in rows for c in np.ascontiguousarray(r[block].T)]
            for j, column in enumerate(formula(*columns)):
                out[block, j] = column
            finite = finite and math.isfinite(np.add.reduce(out[block], axis=None))
    return out, finite
