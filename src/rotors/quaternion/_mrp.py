r"""Modified Rodrigues parameters (MRPs), re-exported by :mod:`rotors.quaternion`.

The MRP vector of a turn by :math:`\theta` about the unit axis :math:`\mathbf{k}` is
:math:`\mathbf{p} = \mathbf{k}\tan\tfrac{\theta}{4}`: the stereographic projection of the unit
quaternion :math:`[s, \mathbf{u}]` from the point :math:`[-1, \mathbf{0}]` onto the 3-space
:math:`s = 0`, :math:`\mathbf{p} = \mathbf{u}/(1 + s)`. Three numbers, rational in the
quaternion both ways, and singular only at :math:`\theta = 2\pi` (the identity seen the long
way round). Since :math:`q` and :math:`-q` are one rotation, every rotation has two MRP
vectors, :math:`\mathbf{p}` and its *shadow* :math:`-\mathbf{p}/|\mathbf{p}|^2` (the
projection of :math:`-q`); the one with :math:`|\mathbf{p}| \le 1` (angle at most
:math:`\pi`) is the one returned, and at exactly :math:`\pi` (:math:`|\mathbf{p}| = 1`) the two
are :math:`\pm\mathbf{k}`, settled by the canonical sign of the quaternion.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .. import _blocks, _checks
from .._checks import FloatArray
from ._algebra import _named

__all__ = ["from_mrp", "to_mrp"]

#: Squares inside which the formulas take a row as given (no under- or overflow, and no
#: subnormal factor); the rows outside are redone by powers of two or through the shadow.
_LOW, _HIGH = 2.0**-960, 2.0**960  # pragma: no mutate -- a bound with margin: the rest is redone


def from_mrp(p: ArrayLike) -> FloatArray:
    r"""Return the unit quaternion (canonical sign) of modified Rodrigues parameters ``p``.

    The inverse stereographic projection

    .. math::

        q = \frac{\big[1 - |\mathbf p|^2,\; 2\mathbf p\big]}{1 + |\mathbf p|^2},

    a turn by :math:`4\arctan|\mathbf p|` about :math:`\mathbf p`. A vector longer than 1 (an
    angle beyond :math:`\pi`) is first replaced by its shadow
    :math:`-\mathbf p/|\mathbf p|^2`, the same rotation, so that the result has
    :math:`s \ge 0` and very long vectors (angles near :math:`2\pi`) neither overflow nor lose
    digits. The same rotations as scipy's ``Rotation.from_mrp``.

    Parameters
    ----------
    p : array_like, shape (..., 3)

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions, scalar first, canonical sign.

    Raises
    ------
    ValueError
        On NaN or inf, a trailing axis not of length 3, or input that is not real numbers.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> qt.from_mrp([0.0, 0.0, np.tan(np.pi / 8)])   # a quarter-turn about z
    array([0.70710678, 0.        , 0.        , 0.70710678])
    >>> qt.from_mrp([0.0, 0.0, 1.0])                 # a half-turn
    array([0., 0., 0., 1.])
    """
    # NaN or inf: refused through the result, with the same message
    arr = _checks.vector(p, "p", check_finite=False)  # pragma: no mutate -- a pass fewer
    shape, rows = _blocks.broadcast_rows((arr,))
    q, finite = _blocks.apply(_from_mrp, 4, rows)
    if not finite:  # |p|^2 beyond 2**960 (or NaN, inf): p replaced by its shadow first
        bad = np.isnan(q[:, 0])
        _checks.require_finite(arr, "p", 1)  # a NaN or an inf, by its index in p as given
        given = rows[0][bad]
        n = _checks.row_norm(given)[:, None]
        q[bad] = _blocks.apply(_from_mrp, 4, [-(given / n) / n])[0]  # -p / |p|^2, tiny
    tie = q[:, 0] == 0.0  # |v| = 1, a half-turn: the sign of the first nonzero of v decides
    if tie.any():
        q[tie] = _checks.canonical_rows(q[tie])
    return q.reshape(shape + (4,))


def _from_mrp(x: Any, y: Any, z: Any) -> tuple[Any, ...]:
    # v = f p, the shadow -p / |p|^2 where |p| > 1 (f = -1 / |p|^2), so that |v| <= 1; then
    # q = [1 - |v|^2, 2 v] / (1 + |v|^2) with |v|^2 = f^2 |p|^2: s >= 0, canonical but at s = 0.
    # NaN where |p|^2 > 2**960 (f would be subnormal), for from_mrp to redo.
    ops = _blocks.operations(x)
    n2 = x * x + y * y + z * z
    f = 1.0 / ops.where(n2 > 1.0, -n2, 1.0)  # pragma: no mutate -- |p| = 1: the tie rule signs it
    m2 = n2 * (f * f)
    denominator = 1.0 + m2
    g = 2.0 * f / denominator
    inside = n2 <= _HIGH  # pragma: no mutate -- both paths exact at the bound
    s = ops.where(inside, (1.0 - m2) / denominator, np.nan)
    return s, x * g + 0.0, y * g + 0.0, z * g + 0.0  # (1 - m2 is never -0.0)


def to_mrp(q: ArrayLike) -> FloatArray:
    r"""Return the modified Rodrigues parameters :math:`\mathbf k\tan\tfrac{\theta}{4}` of nonzero
    ``q``.

    With ``q`` of the canonical sign (:math:`s \ge 0`, so :math:`\theta \le \pi`) and any length,

    .. math::

        \mathbf p = \frac{\mathbf u}{|q| + s},

    which is :math:`\mathbf u/(1 + s)` for a unit quaternion and has no cancellation
    (:math:`|q| + s \ge |q|`): :math:`|\mathbf p| \le 1`, the set of the two (the other is its
    shadow :math:`-\mathbf p/|\mathbf p|^2`) that turns by at most :math:`\pi`. ``q`` and
    ``-q`` give the same vector. At a half-turn (:math:`s = 0`) :math:`\mathbf p` is the unit
    axis, signed by the canonical sign of :func:`~rotors.quaternion.canonical`. The same as
    scipy's ``Rotation.as_mrp`` (except at an exact half-turn, where scipy keeps the sign of
    the quaternion it stores).

    Parameters
    ----------
    q : array_like, shape (..., 4), nonzero

    Returns
    -------
    ndarray, shape (..., 3)
        :math:`|\mathbf p| \le 1`.

    Raises
    ------
    ValueError
        If ``q`` is the zero quaternion (naming its index), has NaN or inf, a trailing axis
        not of length 4, or is not made of real numbers.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> q = qt.from_axis_angle([0.0, 0.0, 1.0], np.pi / 2)
    >>> qt.to_mrp(q), round(float(np.tan(np.pi / 8)), 8)
    (array([0.        , 0.        , 0.41421356]), 0.41421356)
    >>> qt.to_mrp(-2.0 * q)   # any length, either sign
    array([0.        , 0.        , 0.41421356])
    """
    # NaN or inf: refused through the result, with the same message
    arr = _checks.quaternion(q, check_finite=False)  # pragma: no mutate -- a pass fewer
    shape, rows = _blocks.broadcast_rows((arr,))
    out, finite = _blocks.apply(_to_mrp, 3, rows)
    if not finite:  # half-turns, and rows whose squares under- or overflow, zero, NaN or inf
        bad = np.isnan(out[:, 0])
        mantissa = _named(arr, lambda: _checks.nonzero_quaternion(rows[0][bad])[0])
        again = _blocks.apply(_to_mrp_scaled, 3, [mantissa])[0]  # powers of two: exact
        tie = mantissa[:, 0] == 0.0  # a half-turn: the sign of the first nonzero of u decides
        again[tie] = _checks.canonical_rows(again[tie])
        out[bad] = again
    return out.reshape(shape + (3,))


def _to_mrp(s: Any, x: Any, y: Any, z: Any, given: bool = True) -> tuple[Any, ...]:
    # u / (|q| + s) with the canonical sign: -u / (|q| + |s|) where s < 0. For the rows as
    # given, NaN where |q|^2 under- or overflows or s = 0 (a half-turn, signed by to_mrp), for
    # to_mrp to redo.
    ops = _blocks.operations(s)
    n2 = s * s + x * x + y * y + z * z
    factor = ops.copysign(1.0 / (ops.sqrt(n2) + abs(s)), s)
    first = x * factor
    if given:
        inside = (n2 > _LOW) & (n2 < _HIGH)  # pragma: no mutate -- both paths exact at a bound
        # pragma: no mutate start -- redoing any row gives the same bits
        first = ops.where(inside & (s != 0.0), first, np.nan)
        # pragma: no mutate end
    return first + 0.0, y * factor + 0.0, z * factor + 0.0


def _to_mrp_scaled(s: Any, x: Any, y: Any, z: Any) -> tuple[Any, ...]:
    # rows scaled by powers of two: no NaN needed
    return _to_mrp(s, x, y, z, given=False)  # pragma: no mutate -- None reads as False
