"""Input checks shared by every module: the bad-input policy of the design.

Every public function converts its array arguments with one of these helpers, so a
wrong shape, a NaN or an infinity is reported as a :class:`ValueError` that names the
argument, never turned into a silent wrong answer. The helpers never modify their input.

Lengths are computed on rows scaled by a power of two (:func:`row_scaled`), so that squaring
neither overflows for components near 1e200 nor underflows near 1e-200.
"""

from __future__ import annotations

import math
import reprlib
from typing import Any, TypeVar, cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

#: The array types every function of the library returns (the one place they are named).
FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
ComplexArray = NDArray[np.complex128]

_Array = TypeVar("_Array", bound=NDArray[Any])


#: The short form of an input shown in a message: at most 6 items a list, 3 levels deep, 40
#: characters a string, so that a message never embeds a large input.
_SHORT = reprlib.Repr()  # (keywords only from Python 3.12)
_SHORT.maxlevel, _SHORT.maxlist, _SHORT.maxtuple = 3, 6, 6
_SHORT.maxstring, _SHORT.maxother = 40, 40

#: The largest input (in entries) a message shows as it was given; larger ones are described.
_SHOWN_SIZE = 8

_KINDS = {"b": "booleans", "U": "strings", "S": "bytes", "O": "Python objects",
          "c": "complex numbers", "M": "dates", "m": "time spans", "V": "structured records"}


def describe(x: object, arr: NDArray[Any] | None = None) -> str:
    """Return a short description of input ``x`` (as array ``arr``) for an error message.

    A small input is shown as given (``'abc'``, ``[1j, 0, 0, 0]``); a larger one by its kind
    and shape (``booleans of shape (100000, 4)``), so that a message stays one line long.

    Examples
    --------
    >>> from rotors._checks import describe
    >>> describe([True] * 100_000)
    'booleans of shape (100000,)'
    >>> describe("abc")
    "'abc'"
    """
    short = _SHORT.repr(x)
    try:
        raw = np.asarray(x) if arr is None else arr  # pragma: no mutate -- arr is asarray(x)
    except ValueError:  # a ragged list: no shape to give
        return short if len(short) <= 80 else f"a ragged {type(x).__name__}"
    if raw.size <= _SHOWN_SIZE and len(short) <= 80:
        return short
    kind = _KINDS.get(raw.dtype.kind, f"{raw.dtype} numbers")
    return f"{kind} of shape {raw.shape}"


def as_array(x: ArrayLike, name: str) -> NDArray[Any]:
    """Return ``np.asarray(x)``, raising a ValueError that names ``x`` if it is a ragged list."""
    try:
        return np.asarray(x)
    except ValueError:  # numpy's "inhomogeneous shape": nested sequences of unequal lengths
        raise ValueError(
            f"{name} is a ragged list: its nested sequences have different lengths, so it is no "
            "array of numbers"
        ) from None


def numeric(x: ArrayLike, name: str, *, dtype: type = np.float64) -> NDArray[Any]:
    """Return ``x`` as an array of ``dtype``, raising ValueError if it is not made of numbers.

    Strings are refused (numpy would parse them), and so are booleans (a mask passed by mistake
    is no coordinate), object arrays, ragged lists, and complex numbers where ``dtype`` is real.
    """
    raw = as_array(x, name)
    is_complex = np.dtype(dtype).kind == "c"
    kinds = "iufc" if is_complex else "iuf"  # pragma: no mutate -- no dtype kind is "X"
    if raw.dtype.kind not in kinds:
        what = "numbers" if is_complex else "real numbers"
        # pragma: no mutate start -- describe(x) converts x alike
        raise ValueError(f"{name} must be {what}, got {describe(x, raw)}")
        # pragma: no mutate end
    return raw.astype(dtype, copy=False)  # pragma: no mutate -- copy=None is copy=False here


def element(name: str, bad: NDArray[Any]) -> str:
    """Return ``name`` for a single element, else ``name[i]`` for the first True entry of ``bad``.

    ``bad`` is a boolean array over the batch (leading) axes of argument ``name``.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors._checks import element
    >>> element("q", np.array([False, False, False, True]))
    'q[3]'
    >>> element("R", np.array([[False, False], [True, False]]))
    'R[1, 0]'
    >>> element("q", np.array(True))
    'q'
    """
    if bad.ndim == 0:
        return name
    index = np.unravel_index(int(np.argmax(bad)), bad.shape)
    return f"{name}[{', '.join(str(int(i)) for i in index)}]"


def require_finite(arr: _Array, name: str, element_ndim: int = 0) -> _Array:
    """Return ``arr``, raising ValueError if any entry is NaN or infinite.

    The message names the first such element of a batch by its index, ``q contains NaN or
    infinity (first at q[3])``, where an element is made of the last ``element_ndim`` axes (1
    for rows of components, 2 for matrices, 0 for arrays of numbers).
    """
    finite = np.isfinite(arr)
    if not finite.all():  # (the method: no Python-level wrapper, as np.all has)
        axes = tuple(range(finite.ndim - element_ndim, finite.ndim))
        where = element(name, ~finite.all(axis=axes))
        at = "" if where == name else f" (first at {where})"
        raise ValueError(f"{name} contains NaN or infinity{at}")
    return arr


def finite(x: ArrayLike, name: str, *, dtype: type = np.float64) -> NDArray[Any]:
    """Return ``x`` as a finite array of ``dtype``, raising ValueError otherwise."""
    # pragma: no mutate start -- lean path, same array
    lean = type(x) is float and dtype is np.float64 and math.isfinite(x)  # one number
    # pragma: no mutate end
    if lean:
        return np.asarray(x)
    return require_finite(numeric(x, name, dtype=dtype), name)


def trailing(x: ArrayLike, width: int, name: str, *, check_finite: bool = True) -> FloatArray:
    """Return ``x`` as a float array whose last axis has length ``width`` (and finite, by default).

    Functions whose result is never finite when an input is not (every formula multiplies each
    input entry into the result) pass ``check_finite=False`` and check the result instead: one
    pass over memory instead of two. They report the input's fault, if it is one, afterwards.
    """
    # pragma: no mutate start -- lean path, same array
    lean = (type(x) is np.ndarray and x.shape == (width,) and x.dtype == np.float64
            and x.strides == (8,))
    # pragma: no mutate end
    if lean and isinstance(x, np.ndarray):  # (isinstance: for the type checker)
        # The lean path of a single element: the checks below, minus the conversions.
        # pragma: no mutate start -- the general path gives the same
        done = not check_finite or all(map(math.isfinite, x.tolist()))
        # pragma: no mutate end
        if done:
            return x
    arr = numeric(x, name)
    if arr.ndim == 0 or arr.shape[-1] != width:
        raise ValueError(f"{name} must have shape (..., {width}), got shape {arr.shape}")
    if arr.strides[-1] != arr.itemsize:
        # Components not adjacent in memory (Fortran order, a column slice): numpy's sums
        # over the last axis (einsum) then add in another order, so a copy gives the bits
        # of the same rows stored in C order.
        arr = np.ascontiguousarray(arr)
    return require_finite(arr, name, 1) if check_finite else arr


def quaternion(q: ArrayLike, name: str = "q", *, check_finite: bool = True) -> FloatArray:
    """Return ``q`` as a (..., 4) float array, finite unless ``check_finite`` is false."""
    return trailing(q, 4, name, check_finite=check_finite)


def vector(v: ArrayLike, name: str = "v", *, check_finite: bool = True) -> FloatArray:
    """Return ``v`` as a (..., 3) float array, finite unless ``check_finite`` is false."""
    return trailing(v, 3, name, check_finite=check_finite)


def matrices(R: ArrayLike, name: str = "R") -> FloatArray:
    """Return ``R`` as finite float64 matrices of shape (..., 3, 3), or raise ValueError."""
    M = finite(R, name)
    if M.shape[-2:] != (3, 3):
        raise ValueError(f"{name} must have shape (..., 3, 3), got shape {M.shape}")
    return M


def _largest(arr: FloatArray) -> FloatArray:
    """Return the largest absolute component of each row (last axis) of ``arr``.

    Taken column by column: numpy's reduction along a short last axis is several times slower
    than three or four element-wise maxima (66 ms against 11 ms for 10^6 quaternions).
    """
    if arr.ndim == 1:  # one row (finite): a Python maximum, no array passes
        # pragma: no mutate start -- cast does nothing at run time
        return cast(FloatArray, np.float64(max(map(abs, arr.tolist()))))
        # pragma: no mutate end
    columns = np.moveaxis(arr, -1, 0)
    largest = np.abs(columns[0])
    for column in columns[1:]:
        largest = np.maximum(largest, np.abs(column))
    return largest


def _scaled(arr: FloatArray, largest: FloatArray | float) -> tuple[FloatArray, IntArray]:
    """Return :func:`row_scaled` of ``arr``, given the largest absolute component of each row."""
    if arr.ndim == 1:  # one row: the same scaling by a power of two, without array reductions
        power = math.frexp(float(largest))[1]
        if -1000 < power < 1000:  # pragma: no mutate -- both paths round alike
            return arr * 2.0**-power, np.array(power, dtype=np.intc)
    _, exponent = np.frexp(largest)
    # pragma: no mutate start -- both paths round alike
    normal = exponent.size and -1000 < exponent.min() and exponent.max() < 1000
    # pragma: no mutate end
    if normal:
        # 2**-exponent is then a normal float, and multiplying by it rounds exactly as
        # np.ldexp does, at a third of the cost.
        return arr * np.ldexp(1.0, -exponent)[..., None], exponent
    return np.ldexp(arr, -exponent[..., None]), exponent


def row_scaled(arr: FloatArray) -> tuple[FloatArray, IntArray]:
    """Split each row (last axis) as ``mantissa * 2**exponent`` with max |mantissa| in [0.5, 1).

    The scaling is by a power of two, so the mantissa has the same direction, exactly unless a
    component is so much smaller than the largest that it falls into the subnormal range; a zero
    row stays zero with exponent 0.
    """
    return _scaled(arr, _largest(arr))


def row_norm(arr: FloatArray) -> FloatArray:
    """Return the Euclidean length of each row: no intermediate overflow or underflow."""
    mantissa, exponent = row_scaled(arr)
    with np.errstate(over="ignore"):  # a norm beyond float64 is inf, for the caller to report
        # pragma: no mutate start -- einsum takes any letter
        return np.ldexp(np.sqrt(np.einsum("...i,...i->...", mantissa, mantissa)), exponent)
        # pragma: no mutate end


def finite_result(out: _Array, what: str) -> _Array:
    """Return ``out``, raising ValueError if the (finite) inputs gave a result beyond float64."""
    if not np.all(np.isfinite(out)):
        raise ValueError(f"{what} overflows float64")
    return out


def nonzero_rows(arr: FloatArray, name: str, what: str) -> tuple[FloatArray, IntArray]:
    """Return :func:`row_scaled` of ``arr``, raising ValueError if a row is zero.

    The message names the first zero row by its index: ``q[3] is the zero quaternion``.
    """
    if arr.ndim == 1:  # one row: Python numbers, no array reductions
        largest = max(map(abs, arr.tolist()))
        if largest == 0.0:
            raise ValueError(f"{name} is the zero {what}")
        return _scaled(arr, largest)
    largest = _largest(arr)
    if not largest.all():
        raise ValueError(f"{element(name, largest == 0.0)} is the zero {what}")
    return _scaled(arr, largest)


def one_scaled_row(x: object, width: int) -> tuple[list[float], int] | None:
    """Return :func:`row_scaled` of one finite, nonzero element, the mantissa as Python floats,
    when ``x`` is a float64 array of shape (width,) with normal scale; else None.

    The lean path of a single call: the same checks and the same bits as :func:`nonzero_rows`
    on one row, without array operations. Every other input (a list, a batch, a zero row, NaN
    or a scale near the float limits) returns None, for the general path to convert, check
    and report.
    """
    if type(x) is not np.ndarray or x.shape != (width,) or x.dtype != np.float64:
        return None
    row = x.tolist()
    if sum(row) * 0.0 != 0.0:  # NaN or inf in the row (or a sum that overflows)
        return None
    largest = max(map(abs, row))
    if largest == 0.0:
        return None
    power = math.frexp(largest)[1]
    if not -1000 < power < 1000:  # pragma: no mutate -- the general path scales alike
        return None
    if power == 0:  # largest in [0.5, 1), as for most unit quaternions: the row itself
        return row, 0
    scale = 2.0**-power
    return [c * scale for c in row], power


def nonzero_quaternion(q: ArrayLike, name: str = "q") -> tuple[FloatArray, IntArray]:
    """Return a finite (..., 4) ``q`` as (mantissa, exponent) rows; ValueError on a zero
    quaternion."""
    return nonzero_rows(quaternion(q, name), name,
                        "quaternion, which is not invertible and is no rotation")


def unit_rows(mantissa: FloatArray) -> FloatArray:
    """Return the nonzero rows of a :func:`row_scaled` mantissa divided by their lengths."""
    # pragma: no mutate start -- einsum takes any letter
    return mantissa / np.sqrt(np.einsum("...i,...i->...", mantissa, mantissa))[..., None]
    # pragma: no mutate end


def unit_axis(axis: ArrayLike, name: str = "axis") -> FloatArray:
    """Return ``axis`` scaled to unit length, raising ValueError on a zero axis."""
    return unit_rows(nonzero_rows(vector(axis, name), name,
                                  "vector, which defines no rotation axis")[0])


def batch_shape(*shapes: tuple[int, ...], names: str) -> tuple[int, ...]:
    """Broadcast the leading (batch) shapes, raising ValueError that names the arguments."""
    if all(shape == shapes[0] for shape in shapes[1:]):  # the common case, spared the call
        return shapes[0]
    try:
        return np.broadcast_shapes(*shapes)
    except ValueError as exc:
        pretty = ", ".join(str(s) for s in shapes)
        raise ValueError(f"the leading shapes of {names} do not broadcast: {pretty}") from exc


def canonical_rows(q: FloatArray) -> FloatArray:
    """Return a new array of the rows of finite (..., 4) ``q`` or their negatives, whichever
    has its first nonzero component positive (no negative zeros): the sign rule of
    :func:`rotors.quaternion.canonical`, in two passes where the scalar part decides."""
    if q.ndim == 1:  # one quaternion: the same rule on Python numbers
        first = next((c for c in q.tolist() if c != 0.0), 0.0)  # pragma: no mutate -- zero row
        return (-q if first < 0.0 else q) + 0.0  # pragma: no mutate -- zero row: -q + 0 = q + 0
    s = q[..., 0]
    # an array also for one quaternion, to be patched below
    flip = np.asarray(s < 0.0)  # pragma: no mutate -- rows with s == 0 are decided below
    tie = s == 0.0  # half-turns (and zero rows): decided by x, then y, then z
    if tie.any():
        rest = q[tie][:, 1:]
        # pragma: no mutate start -- rest is 2-D: axis 1 is axis -1
        first = np.take_along_axis(rest, np.argmax(rest != 0.0, axis=-1)[:, None], axis=-1)[:, 0]
        # pragma: no mutate end
        flip[tie] = first < 0.0  # pragma: no mutate -- first is 0 only for a zero row
    return np.where(flip[..., None], -q, q) + 0.0  # + 0.0 turns -0.0 into +0.0


def lengths(v: FloatArray) -> FloatArray:
    """Row lengths of finite ``v``: one sum of squares, redone by :func:`row_norm` only for
    the rows whose squares underflow or overflow (lengths below 2**-480 or above 2**480)."""
    n2 = np.einsum("...i,...i->...", v, v)  # pragma: no mutate -- einsum letters
    # (either way of every bound gives the same bits: see tests/mutation_notes.md)
    # pragma: no mutate start -- a shortcut: the general path is the same
    shortcut = v.ndim == 1 and 2.0**-960 <= n2 <= 2.0**960  # one row, no under- or overflow
    # pragma: no mutate end
    if shortcut:
        return np.sqrt(n2)
    length = np.asarray(np.sqrt(n2))  # an array also for one row, to be patched below
    odd = (n2 < 2.0**-960) | (n2 > 2.0**960)  # pragma: no mutate -- both ways exact here
    if odd.any():
        length[odd] = row_norm(v[odd])
    return length
