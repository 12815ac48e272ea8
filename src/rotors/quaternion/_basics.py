r"""The small conveniences a user of another library reaches for first, re-exported by
:mod:`rotors.quaternion`: the identity, uniformly random rotations, scalar-last input and output
(scipy's and ROS's order), and the comparison of rotations up to the sign of :math:`q`.

A uniformly random rotation is a uniformly random point of the unit sphere :math:`S^3` in four
dimensions, up to sign: the sphere is the double cover of the rotations, and its uniform
(Haar) measure is the only one that every fixed rotation, applied on either side, leaves
unchanged. Shoemake's method (*Uniform random rotations*, Graphics Gems III, 1992) draws it
from three uniform numbers :math:`u_1, u_2, u_3 \in [0, 1)`:

.. math::

    q = \big[&\sqrt{1-u_1}\,\sin 2\pi u_2,\; \sqrt{1-u_1}\,\cos 2\pi u_2, \\
             &\sqrt{u_1}\,\sin 2\pi u_3,\; \sqrt{u_1}\,\cos 2\pi u_3\big]:

the pairs :math:`(s, x)` and :math:`(y, z)` lie on circles of radii :math:`\sqrt{1-u_1}` and
:math:`\sqrt{u_1}` at uniform angles, and :math:`u_1 = y^2 + z^2` is uniform on
:math:`[0, 1]`, as it is for a uniform point of :math:`S^3` (the squared length of two of its
coordinates). The rotation angle :math:`\theta` then has the density
:math:`(1 - \cos\theta)/\pi` on :math:`[0, \pi]`, and the rotated image of any fixed vector is
uniform on the sphere.
"""

from __future__ import annotations

import math
import operator
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .. import _checks
from .._checks import FloatArray
from ._interpolate import angle_between

__all__ = ["identity", "random", "from_scalar_last", "to_scalar_last", "same_rotation"]


def _shape(shape: int | tuple[int, ...]) -> tuple[int, ...]:
    """Return ``shape`` as a tuple of non-negative ints, raising ValueError otherwise."""
    given: Any = shape  # an int, or a sequence of ints (anything else is refused below)
    try:
        if np.ndim(given) == 0:
            dims: tuple[int, ...] = (operator.index(given),)
        else:
            dims = tuple(map(operator.index, given))
    except TypeError:
        raise ValueError(
            f"shape must be an int or a tuple of ints, got {_checks.describe(shape)}"
        ) from None
    if any(d < 0 for d in dims):
        raise ValueError(f"shape must not have negative sizes, got {dims}")
    return dims


def identity(shape: int | tuple[int, ...] = ()) -> FloatArray:
    r"""Return identity rotations :math:`[1, 0, 0, 0]`, an array of shape ``shape + (4,)``.

    Parameters
    ----------
    shape : int or tuple of ints, optional
        The leading (batch) shape; the default ``()`` gives one quaternion, shape (4,).

    Returns
    -------
    ndarray, shape shape + (4,)

    Raises
    ------
    ValueError
        If ``shape`` is not an int or a tuple of non-negative ints.

    Examples
    --------
    >>> from rotors import quaternion as qt
    >>> qt.identity()
    array([1., 0., 0., 0.])
    >>> qt.identity(2)
    array([[1., 0., 0., 0.],
           [1., 0., 0., 0.]])
    """
    out = np.zeros(_shape(shape) + (4,))
    out[..., 0] = 1.0
    return out


def random(shape: int | tuple[int, ...] = (),
           rng: np.random.Generator | int | None = None) -> FloatArray:
    r"""Return rotations drawn uniformly (Haar measure), as unit quaternions, canonical sign.

    Shoemake's method (see the module notes): from three uniform numbers
    :math:`u_1, u_2, u_3 \in [0, 1)`,

    .. math::

        q = \pm\big[&\sqrt{1-u_1}\,\sin 2\pi u_2,\; \sqrt{1-u_1}\,\cos 2\pi u_2, \\
                 &\sqrt{u_1}\,\sin 2\pi u_3,\; \sqrt{u_1}\,\cos 2\pi u_3\big],

    the sign chosen so that :math:`s \ge 0` (:func:`~rotors.quaternion.canonical`). The
    rotation angle has the density :math:`(1 - \cos\theta)/\pi` on :math:`[0, \pi]` (so small
    rotations are rare), and the image of any fixed vector is uniform on the sphere. The same
    as ``scipy.spatial.transform.Rotation.random`` in distribution (not draw for draw).

    Parameters
    ----------
    shape : int or tuple of ints, optional
        The leading (batch) shape; the default ``()`` gives one quaternion, shape (4,).
    rng : numpy.random.Generator, int or None, optional
        A generator, or a seed for ``numpy.random.default_rng`` (None: fresh entropy).

    Returns
    -------
    ndarray, shape shape + (4,)
        Unit quaternions, scalar first, :math:`s \ge 0`.

    Raises
    ------
    ValueError
        If ``shape`` is not an int or a tuple of non-negative ints; if ``rng`` is neither a
        generator nor a seed.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> q = qt.random(1000, rng=2018)
    >>> q.shape, bool(np.allclose(qt.norm(q), 1.0)), bool(np.all(q[:, 0] >= 0.0))
    ((1000, 4), True, True)
    >>> bool(np.array_equal(qt.random(3, rng=7), qt.random(3, rng=7)))   # seeded: reproducible
    True
    """
    dims = _shape(shape)
    try:
        generator = np.random.default_rng(rng)
    except (TypeError, ValueError):  # numpy's messages repeat the whole input
        raise ValueError("rng must be a numpy.random.Generator, a seed (an int >= 0) or None, "
                         f"got {_checks.describe(rng)}") from None
    u1, u2, u3 = generator.random((3,) + dims)
    a, b = np.sqrt(1.0 - u1), np.sqrt(u1)
    turn2, turn3 = math.tau * u2, math.tau * u3
    q = np.stack([a * np.sin(turn2), a * np.cos(turn2), b * np.sin(turn3), b * np.cos(turn3)],
                 axis=-1)
    return _checks.canonical_rows(q)


def from_scalar_last(q: ArrayLike) -> FloatArray:
    r"""Return scalar-last quaternion(s) ``[x, y, z, s]`` (scipy's and ROS's order) scalar first.

    A reordering, exact and without normalisation or sign choice: ``[x, y, z, s]`` becomes
    ``[s, x, y, z]``. So ``from_scalar_last(Rotation.as_quat())`` is scipy's quaternion in this
    package's order, and :func:`to_scalar_last` undoes it.

    Parameters
    ----------
    q : array_like, shape (..., 4)

    Returns
    -------
    ndarray, shape (..., 4)
        A new array.

    Raises
    ------
    ValueError
        On NaN or inf, a trailing axis not of length 4, or input that is not real numbers.

    Examples
    --------
    >>> from rotors import quaternion as qt
    >>> qt.from_scalar_last([0.0, 0.0, 0.6, 0.8])
    array([0.8, 0. , 0. , 0.6])
    """
    return np.roll(_checks.quaternion(q), 1, axis=-1)


def to_scalar_last(q: ArrayLike) -> FloatArray:
    r"""Return scalar-first quaternion(s) ``[s, x, y, z]`` in scalar-last order ``[x, y, z, s]``.

    The inverse of :func:`from_scalar_last`: exact, no normalisation or sign choice. So
    ``Rotation.from_quat(to_scalar_last(q))`` reads this package's ``q`` in any scipy version
    (``Rotation.from_quat(q, scalar_first=True)`` from scipy 1.14).

    Parameters
    ----------
    q : array_like, shape (..., 4)

    Returns
    -------
    ndarray, shape (..., 4)
        A new array.

    Raises
    ------
    ValueError
        On NaN or inf, a trailing axis not of length 4, or input that is not real numbers.

    Examples
    --------
    >>> from rotors import quaternion as qt
    >>> qt.to_scalar_last([0.8, 0.0, 0.0, 0.6])
    array([0. , 0. , 0.6, 0.8])
    """
    return np.roll(_checks.quaternion(q), -1, axis=-1)


def same_rotation(p: ArrayLike, q: ArrayLike, atol: float = 1e-8,
                  degrees: bool = False) -> np.ndarray:
    r"""Return whether ``p`` and ``q`` are the same rotation, up to sign and length, within atol.

    True where the angle of the rotation taking ``p`` to ``q``,
    :math:`\theta = 2\operatorname{atan2}(|\operatorname{vec}(p^{*}q)|, |p\cdot q|)` (see
    :func:`~rotors.quaternion.angle_between`), is at most ``atol``: so :math:`q` and
    :math:`-q`, and :math:`q` and :math:`2q`, are the same rotation, which a component-wise
    ``np.allclose`` would deny. Like scipy's ``Rotation.approx_equal(other, atol, degrees)``
    (radians, default 1e-8).

    Parameters
    ----------
    p, q : array_like, shape (..., 4), nonzero
        Leading axes broadcast element-wise.
    atol : float, optional
        The largest angle, in radians, still counted as the same rotation; finite, >= 0.
    degrees : bool, optional
        Whether ``atol`` is in degrees (default: radians).

    Returns
    -------
    ndarray of bool, shape (...)

    Raises
    ------
    ValueError
        If ``p`` or ``q`` is the zero quaternion (naming its index), has NaN or inf, a trailing
        axis not of length 4, leading shapes that do not broadcast; if ``atol`` is not one
        finite number >= 0.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> q = qt.from_axis_angle([0.0, 0.0, 1.0], 0.5)
    >>> qt.same_rotation(q, -q), bool(np.allclose(q, -q))
    (np.True_, False)
    >>> qt.same_rotation(q, [q, 2.0 * q, qt.identity()])
    array([ True,  True, False])
    >>> qt.same_rotation(q, qt.identity(), atol=30.0, degrees=True)   # 0.5 rad is 28.6 degrees
    np.True_
    """
    tol = _checks.finite(atol, "atol")
    if tol.ndim != 0 or not tol >= 0.0:
        unit = "degrees" if degrees else "radians"
        raise ValueError(f"atol must be one number >= 0 ({unit}), got {_checks.describe(atol)}")
    return np.asarray(angle_between(p, q, degrees) <= tol)[()]
