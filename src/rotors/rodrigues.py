r"""Rotation of 3-vectors about an axis: Rodrigues' formula (chapter 2).

For a unit axis :math:`\mathbf{k}` and an angle :math:`\theta` (radians, right-handed: counter-
clockwise when :math:`\mathbf{k}` points at the viewer), split
:math:`\mathbf{v} = \mathbf{v}_\parallel + \mathbf{v}_\perp` with
:math:`\mathbf{v}_\parallel = \mathbf{k}(\mathbf{k}\cdot\mathbf{v})`. The parallel part stays, the
perpendicular part turns in its plane, and together

.. math::

    \mathbf{v}_{\mathrm{rot}} = \mathbf{v}\cos\theta + (\mathbf{k}\times\mathbf{v})\sin\theta
        + \mathbf{k}(\mathbf{k}\cdot\mathbf{v})(1-\cos\theta).

Axes need not be given with unit length: they are normalised first. Leading axes of all
arguments broadcast element-wise.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _checks
from ._checks import FloatArray

__all__ = ["decompose", "rotate"]


def decompose(v: ArrayLike, axis: ArrayLike) -> tuple[FloatArray, FloatArray]:
    r"""Split ``v`` into its parts parallel and perpendicular to ``axis``.

    :math:`\mathbf{v}_\parallel = \mathbf{k}(\mathbf{k}\cdot\mathbf{v})` and
    :math:`\mathbf{v}_\perp = \mathbf{v} - \mathbf{v}_\parallel`, with :math:`\mathbf{k}` the
    unit vector along ``axis``.

    Parameters
    ----------
    v : array_like, shape (..., 3)
    axis : array_like, shape (..., 3), nonzero

    Returns
    -------
    (parallel, perpendicular) : tuple of ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        On a zero axis, NaN or inf, a trailing axis not of length 3, shapes that do not
        broadcast, or a part beyond float64 (``v`` with components near 1e308).

    Examples
    --------
    >>> from rotors import rodrigues
    >>> par, perp = rodrigues.decompose([1.0, 2.0, 3.0], [0.0, 0.0, 2.0])
    >>> par, perp
    (array([0., 0., 3.]), array([1., 2., 0.]))
    """
    vec = _checks.vector(v, "v")  # pragma: no mutate -- "v" is the default name
    k = _checks.unit_axis(axis)
    _checks.batch_shape(vec.shape[:-1], k.shape[:-1], names="v and axis")
    with np.errstate(over="ignore", invalid="ignore"):  # k . v beyond float64: redone below
        parallel = _parallel(vec, k)
        if np.isfinite(parallel).all():
            return parallel, _checks.finite_result(vec - parallel, "the perpendicular part")
    # Components near 1e308, whose dot product with k overflows although the parts do not: the
    # same on v scaled by a power of two per row (exact), scaled back.
    mantissa, exponent = _checks.row_scaled(vec)
    part = _parallel(mantissa, k)
    with np.errstate(over="ignore"):
        parallel = np.ldexp(part, exponent[..., None])
        perpendicular = np.ldexp(mantissa - part, exponent[..., None])
    return (_checks.finite_result(parallel, "the parallel part"),
            _checks.finite_result(perpendicular, "the perpendicular part"))


def _parallel(vec: FloatArray, k: FloatArray) -> FloatArray:
    # pragma: no mutate start -- einsum takes any letter
    return k * np.einsum("...i,...i->...", k, vec)[..., None]
    # pragma: no mutate end


def _rodrigues(vec: FloatArray, k: FloatArray, theta: FloatArray) -> FloatArray:
    c = np.cos(theta)[..., None]
    s = np.sin(theta)[..., None]
    # pragma: no mutate start -- einsum takes any letter
    k_dot_v = np.einsum("...i,...i->...", k, vec)[..., None]
    # pragma: no mutate end
    # 1 - cos(theta) = 2 sin^2(theta/2) keeps full relative precision for tiny angles
    one_minus_c = 2.0 * np.sin(theta / 2.0)[..., None] ** 2
    return vec * c + np.cross(k, vec) * s + k * (k_dot_v * one_minus_c)


def rotate(v: ArrayLike, axis: ArrayLike, angle: ArrayLike, degrees: bool = False) -> FloatArray:
    r"""Rotate ``v`` by ``angle`` about ``axis`` with Rodrigues' formula.

    .. math::

        \begin{aligned}
        \mathbf{v}' &= \mathbf{v}\cos\theta + (\mathbf{k}\times\mathbf{v})\sin\theta \\
        &\quad {} + \mathbf{k}(\mathbf{k}\cdot\mathbf{v})(1-\cos\theta),
        \end{aligned}

    where :math:`\mathbf{k}` is the unit vector along ``axis`` and :math:`\theta` is ``angle``;
    positive angles turn counter-clockwise seen from the tip of the axis.

    Parameters
    ----------
    v : array_like, shape (..., 3)
    axis : array_like, shape (..., 3), nonzero
    angle : array_like, shape (...), radians
    degrees : bool, optional
        Whether ``angle`` is in degrees (default: radians).

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        On a zero axis, NaN or inf, a trailing axis not of length 3, shapes that do not
        broadcast, or a rotated vector beyond float64 (components near 1e308).

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import rodrigues
    >>> np.round(rodrigues.rotate([1.0, 0.0, 0.0], [0.0, 0.0, 1.0], np.pi / 2), 12) + 0.0
    array([0., 1., 0.])
    >>> np.round(rodrigues.rotate([1.0, 0.0, 0.0], [0.0, 0.0, 1.0], 90.0, degrees=True), 12) + 0.0
    array([0., 1., 0.])
    """
    vec = _checks.vector(v, "v")  # pragma: no mutate -- "v" is the default name
    k = _checks.unit_axis(axis)
    theta = _checks.finite(angle, "angle")
    if degrees:
        theta = np.deg2rad(theta)
    _checks.batch_shape(vec.shape[:-1], k.shape[:-1], theta.shape, names="v, axis and angle")
    with np.errstate(over="ignore", invalid="ignore"):  # an overflow is redone below
        out = _rodrigues(vec, k, theta)
    if np.isfinite(out).all():
        return out
    # Components near 1e308, where a sum of terms overflows although the rotated vector may
    # not: the formula is linear in v, so it runs on v scaled by a power of two per row
    # (exact), and the result is scaled back; one still beyond float64 is reported.
    mantissa, exponent = _checks.row_scaled(vec)
    with np.errstate(over="ignore"):
        out = np.ldexp(_rodrigues(mantissa, k, theta), exponent[..., None])
    return _checks.finite_result(out, "the rotated vector")
