r"""Orientation in the plane: unit complex numbers as rotors (chapter 1).

An orientation in the plane at angle :math:`\theta` (radians, counter-clockwise from the
real axis) is the unit complex number :math:`z = \cos\theta + i\sin\theta`. Rotating by
:math:`\Delta\theta` is multiplication by the rotor :math:`\cos\Delta\theta + i\sin\Delta\theta`,
and multiplying two rotors adds their angles.

All functions broadcast over array arguments and never modify them.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _checks
from ._checks import ComplexArray, FloatArray

__all__ = ["rotor", "angle", "rotate"]


def rotor(theta: ArrayLike, degrees: bool = False) -> ComplexArray:
    r"""Return the unit complex number :math:`\cos\theta + i\sin\theta` for angle(s) ``theta``.

    Parameters
    ----------
    theta : array_like
        Angle(s) in radians, counter-clockwise (from the real axis towards the imaginary axis).
    degrees : bool, optional
        Whether ``theta`` is in degrees (default: radians).

    Returns
    -------
    numpy.ndarray of complex128
        Same shape as ``theta``; every entry has modulus 1.

    Raises
    ------
    ValueError
        If ``theta`` contains NaN or infinity.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import planar
    >>> np.round(planar.rotor(np.pi / 2), 12)
    np.complex128(1j)
    >>> np.round(planar.rotor([0.0, np.pi]), 12)
    array([ 1.+0.j, -1.+0.j])
    >>> np.round(planar.rotor(90.0, degrees=True), 12)
    np.complex128(1j)
    """
    t = _checks.finite(theta, "theta")
    if degrees:
        t = np.deg2rad(t)
    return (np.cos(t) + 1j * np.sin(t))[()]


def angle(z: ArrayLike, degrees: bool = False) -> FloatArray:
    r"""Return the orientation angle of nonzero complex number(s) ``z``, in :math:`(-\pi, \pi]`
    (in :math:`(-180, 180]` with ``degrees=True``).

    The angle is :math:`\operatorname{atan2}(\operatorname{Im} z, \operatorname{Re} z)`, so it is
    exact to rounding for every magnitude of ``z``. The result jumps by :math:`2\pi` when ``z``
    crosses the negative real axis; use :func:`numpy.unwrap` to follow a continuous motion.

    Parameters
    ----------
    z : array_like of complex (or real) numbers, nonzero
    degrees : bool, optional
        Whether to return the angle in degrees (default: radians).

    Returns
    -------
    numpy.ndarray of float64
        Same shape as ``z``.

    Raises
    ------
    ValueError
        If ``z`` contains zero (which has no orientation), NaN or infinity.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import planar
    >>> float(np.degrees(planar.angle(1j)))
    90.0
    >>> float(planar.angle(-1 + 0j)) == np.pi
    True
    >>> float(planar.angle(1j, degrees=True))
    90.0
    """
    w = _checks.finite(z, "z", dtype=np.complex128)
    if np.any(w == 0):
        raise ValueError(f"{_checks.element('z', w == 0)} is 0, which has no orientation angle")
    theta = np.arctan2(w.imag, w.real)
    # z = -1 - 0i gives -pi: the branch is (-pi, pi]
    theta = np.where(theta == -np.pi, np.pi, theta)
    return (np.rad2deg(theta) if degrees else theta)[()]


def rotate(z: ArrayLike, theta: ArrayLike, degrees: bool = False) -> ComplexArray:
    r"""Rotate complex number(s) ``z`` counter-clockwise by ``theta``:
    :math:`z\,(\cos\theta + i\sin\theta)`.

    ``z`` and ``theta`` broadcast against each other element-wise. The modulus of ``z`` is
    kept; only its angle changes. ``theta`` is in radians, or in degrees with ``degrees=True``.

    Raises
    ------
    ValueError
        If an argument contains NaN or infinity, their shapes do not broadcast, or a rotated
        number is beyond float64 (a real or imaginary part above 1.8e308).

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import planar
    >>> p = planar.rotor(np.radians(30))
    >>> z = planar.rotate(p, np.radians(60))
    >>> round(float(np.degrees(planar.angle(z))), 9)
    90.0
    >>> np.round(planar.rotate(1.0, 90.0, degrees=True), 12)
    np.complex128(1j)
    """
    w = _checks.finite(z, "z", dtype=np.complex128)
    r = rotor(theta, degrees)
    _checks.batch_shape(w.shape, np.shape(r), names="z and theta")
    # |z| near 1e308: reported just below
    with np.errstate(over="ignore", invalid="ignore"):  # pragma: no mutate -- invalid never occurs
        out = w * r
    return _checks.finite_result(np.asarray(out), "the rotated number")[()]
