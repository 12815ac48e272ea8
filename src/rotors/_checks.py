"""Input checks shared by every module: the bad-input policy of the design.

Every public function converts its array arguments with one of these helpers, so a
wrong shape, a NaN or an infinity is reported as a :class:`ValueError` that names the
argument, never turned into a silent wrong answer. The helpers never modify their input.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


def finite(x: ArrayLike, name: str, *, dtype: type = np.float64) -> NDArray:
    """Return ``x`` as an array of ``dtype``, raising ValueError if any entry is NaN or inf."""
    try:
        arr = np.asarray(x, dtype=dtype)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be numeric, got {x!r}") from exc
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} contains NaN or infinity")
    return arr


def trailing(x: ArrayLike, width: int, name: str) -> FloatArray:
    """Return ``x`` as a finite float array whose last axis has length ``width``."""
    arr = finite(x, name)
    if arr.ndim == 0 or arr.shape[-1] != width:
        raise ValueError(f"{name} must have shape (..., {width}), got shape {arr.shape}")
    return arr


def quaternion(q: ArrayLike, name: str = "q") -> FloatArray:
    """Return ``q`` as a finite (..., 4) float array."""
    return trailing(q, 4, name)


def nonzero_quaternion(q: ArrayLike, name: str = "q") -> tuple[FloatArray, FloatArray]:
    """Return ``q`` as a (..., 4) array and its squared norm, raising ValueError on a zero quaternion."""
    arr = quaternion(q, name)
    norm2 = np.einsum("...i,...i->...", arr, arr)
    if np.any(norm2 == 0.0):
        raise ValueError(f"{name} has a zero quaternion, which is not invertible and is no rotation")
    return arr, norm2


def vector(v: ArrayLike, name: str = "v") -> FloatArray:
    """Return ``v`` as a finite (..., 3) float array."""
    return trailing(v, 3, name)


def unit_axis(axis: ArrayLike, name: str = "axis") -> FloatArray:
    """Return ``axis`` scaled to unit length, raising ValueError on a zero axis."""
    arr = vector(axis, name)
    length = np.sqrt(np.einsum("...i,...i->...", arr, arr))
    if np.any(length == 0.0):
        raise ValueError(f"{name} has a zero vector, which defines no rotation axis")
    return arr / length[..., None]


def batch_shape(*shapes: tuple[int, ...], names: str) -> tuple[int, ...]:
    """Broadcast the leading (batch) shapes, raising ValueError that names the arguments."""
    try:
        return np.broadcast_shapes(*shapes)
    except ValueError as exc:
        pretty = ", ".join(str(s) for s in shapes)
        raise ValueError(f"the leading shapes of {names} do not broadcast: {pretty}") from exc
