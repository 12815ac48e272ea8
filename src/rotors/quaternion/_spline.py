r"""Smooth interpolation through several key orientations (chapter 8), re-exported by
:mod:`rotors.quaternion`.

Piecewise :func:`~rotors.quaternion.slerp` through keys :math:`q_0, q_1, \dots` turns about a
fixed axis at constant speed on each segment, so its angular velocity jumps at every key.
Shoemake's *squad* (spherical quadrangle) interpolation replaces each segment by a spherical
cubic built from three slerps, with inner control points

.. math::

    a_i = q_i \exp\!\Big(-\tfrac14\big(\log(q_i^{*}q_{i+1}) + \log(q_i^{*}q_{i-1})\big)\Big),

chosen so that the curve passes through every key with the same tangent on both sides (it is
:math:`C^1`), and

.. math::

    \operatorname{squad}(h) &= \operatorname{slerp}\big(\operatorname{slerp}(q_i, q_{i+1}, h),\;
    \operatorname{slerp}(a_i, a_{i+1}, h),\; 2h(1-h)\big), \\
    &\qquad 0 \le h \le 1 .

:func:`~rotors.quaternion.piecewise_slerp` is the curve squad improves on, and
:func:`~rotors.quaternion.body_rates` measures the angular velocity of any sampled path, so
that the jumps of the one and the smoothness of the other can be seen.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .. import _checks
from .._checks import FloatArray, IntArray
from ._algebra import conj, mul
from ._interpolate import _slerp, exp, log
from ._rotvec import to_rotvec

__all__ = ["squad", "squad_controls", "piecewise_slerp", "body_rates"]


def _aligned_keys(keys: ArrayLike) -> FloatArray:
    """Return the keys as unit rows, each sign chosen so that its dot product with the previous is
    >= 0."""
    arr = _checks.quaternion(keys, "keys")
    if arr.ndim != 2 or arr.shape[0] < 2:
        raise ValueError(f"keys must have shape (n, 4) with n >= 2, got shape {arr.shape}")
    unit = _checks.unit_rows(_checks.nonzero_quaternion(arr, "keys")[0])
    # pragma: no mutate start -- einsum takes any letter
    steps = np.where(np.einsum("ij,ij->i", unit[:-1], unit[1:]) < 0.0, -1.0, 1.0)
    # pragma: no mutate end
    signs = np.concatenate([[1.0], np.cumprod(steps)])
    return unit * signs[:, None]  # pragma: no mutate -- dividing by +-1 is multiplying by it


def _segments(count: int, t: ArrayLike,
              times: ArrayLike | None) -> tuple[IntArray, FloatArray, FloatArray | None]:
    """Return, for each ``t``, the segment index i and the fraction h of the way through it,
    and the checked ``times`` (None if None).

    Key i is at ``times[i]`` (at i when ``times`` is None); segment i runs from key i to key
    i + 1, and ``t`` at a key starts the next segment (the last key ends the last one).
    """
    tt = _checks.finite(t, "t")
    last = count - 1
    if times is None:
        if np.any((tt < 0.0) | (tt > last)):
            raise ValueError(f"t must lie in [0, {last}] (one unit per segment between "
                             f"{last + 1} keys)")
        i = np.minimum(np.floor(tt).astype(np.intp), last - 1)
        return i, tt - i, None
    knots = _checks.finite(times, "times")
    if knots.shape != (count,):
        raise ValueError(f"times must have shape ({count},), one time a key, got shape "
                         f"{knots.shape}")
    if not np.all(np.diff(knots) > 0.0):
        raise ValueError("times must be strictly increasing")
    if np.any((tt < knots[0]) | (tt > knots[-1])):
        raise ValueError(
            f"t must lie in [times[0], times[-1]] = [{knots[0]:g}, {knots[-1]:g}]")
    # times[i] <= t < times[i + 1] (t >= times[0]: no index below 0)
    i = np.minimum(np.digitize(tt, knots) - 1, last - 1)
    return i, (tt - knots[i]) / (knots[i + 1] - knots[i]), knots


def _controls(q: FloatArray, times: FloatArray | None) -> tuple[FloatArray, FloatArray]:
    r"""Return squad's control points leaving each key and reaching the next, per segment.

    For segment i (keys :math:`q_i, q_{i+1}`, :math:`\Delta_i = t_{i+1} - t_i`,
    :math:`L_i = \log(q_i^{*}q_{i+1})`): :math:`A_i = q_i\exp(\tfrac14(L_{i-1}\Delta_i/
    \Delta_{i-1} - L_i))` and :math:`B_{i+1} = q_{i+1}\exp(\tfrac14(L_i - L_{i+1}
    \Delta_i/\Delta_{i+1}))`, with :math:`A_0 = q_0` and :math:`B_{n-1} = q_{n-1}`: the
    tangents of the two segments at a key scaled by their durations, so that the curve is
    :math:`C^1` in time (numpy-quaternion's ``squad``). At equal spacing
    :math:`A_i = B_i = a_i` of :func:`squad_controls`.
    """
    n = len(q)
    steps = np.ones(n - 1) if times is None else np.diff(times)
    tangent = log(mul(conj(q[:-1]), q[1:]))  # L_i, pure: [0, half the turn of segment i]
    leave, reach = q[:-1].copy(), q[1:].copy()
    if n > 2:  # pragma: no mutate -- the blocks are then empty
        # L_{i-1} Delta_i / Delta_{i-1}
        back = tangent[:-1] * (steps[1:] / steps[:-1])[:, None]
        leave[1:] = mul(q[1:-1], exp(0.25 * (back - tangent[1:])))
        # L_{i+1} Delta_i / Delta_{i+1}
        ahead = tangent[1:] * (steps[:-1] / steps[1:])[:, None]
        reach[:-1] = mul(q[1:-1], exp(0.25 * (tangent[:-1] - ahead)))
    return leave, reach


def squad_controls(keys: ArrayLike) -> tuple[FloatArray, FloatArray]:
    r"""Return the sign-aligned unit keys and squad's inner control points.

    Each key is normalised and, where its dot product with the previous (aligned) key is
    negative, replaced by its negative (the same rotation), so that every segment takes the
    short path. The control points are
    :math:`a_i = q_i \exp(-\tfrac14(\log(q_i^{*}q_{i+1}) + \log(q_i^{*}q_{i-1})))` for the
    inner keys and :math:`a_0 = q_0`, :math:`a_{n-1} = q_{n-1}` at the two ends.

    Parameters
    ----------
    keys : array_like, shape (n, 4), n >= 2, nonzero

    Returns
    -------
    (keys, controls) : two ndarrays of shape (n, 4)

    Raises
    ------
    ValueError
        If ``keys`` does not have shape (n, 4) with n >= 2, has a zero row, NaN or inf.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> keys = qt.from_axis_angle([0.0, 0.0, 1.0], [0.0, 0.5, 1.0])
    >>> aligned, controls = qt.squad_controls(keys)
    >>> bool(np.allclose(controls, aligned))   # keys on one great circle, evenly spaced
    True
    """
    q = _aligned_keys(keys)
    leave, _ = _controls(q, None)  # at equal spacing the controls leaving and reaching agree
    return q, np.concatenate([leave, q[-1:]])


def squad(keys: ArrayLike, t: ArrayLike, times: ArrayLike | None = None) -> FloatArray:
    r"""Interpolate smoothly through key orientations: Shoemake's squad, keys at ``times``.

    Key :math:`q_i` is reached at :math:`t = t_i` (``times[i]``; by default :math:`t_i = i`).
    On the segment :math:`t_i \le t \le t_{i+1}`, with :math:`h = (t - t_i)/(t_{i+1} - t_i)`,

    .. math::

        q(t) = \operatorname{slerp}\big(\operatorname{slerp}(q_i, q_{i+1}, h),\;
        \operatorname{slerp}(A_i, B_{i+1}, h),\; 2h(1-h)\big),

    where, at equal spacing, :math:`A_i = B_i = a_i` are the control points of
    :func:`squad_controls`; at other spacings each tangent is scaled by the durations of the
    two segments it joins, :math:`A_i = q_i\exp(\tfrac14(L_{i-1}\Delta_i/\Delta_{i-1} -
    L_i))`, :math:`B_{i+1} = q_{i+1}\exp(\tfrac14(L_i - L_{i+1}\Delta_i/\Delta_{i+1}))` with
    :math:`L_i = \log(q_i^{*}q_{i+1})` and :math:`\Delta_i = t_{i+1} - t_i` (as
    numpy-quaternion's ``squad(R_in, t_in, t_out)``), so that the angular velocity is
    continuous in time. (numpy-quaternion's slerps take the short path, so on a segment whose
    controls :math:`A_i, B_{i+1}` have a negative dot product its curve turns the other way
    and loses the continuity of the rate; elsewhere the two agree to rounding.) The curve
    consists of unit quaternions, passes through every (sign-aligned) key, and has the same
    derivative on both sides of each inner key (it is :math:`C^1`), so the angular velocity
    has no jumps there, unlike piecewise slerp. Between the keys it turns about a varying
    axis. With only two keys it is the slerp of the two.

    Parameters
    ----------
    keys : array_like, shape (n, 4), n >= 2, nonzero
        Key orientations; normalised, and each sign chosen to continue the short path from
        the previous key.
    t : array_like, shape (...)
        Times in :math:`[t_0, t_{n-1}]` (:math:`[0, n-1]` by default).
    times : array_like, shape (n,), optional
        The strictly increasing times of the keys (default ``0, 1, ..., n-1``).

    Returns
    -------
    ndarray, shape t.shape + (4,)
        Unit quaternions; at ``t = times[i]`` the aligned key :math:`\pm q_i / |q_i|`.

    Raises
    ------
    ValueError
        If ``keys`` does not have shape (n, 4) with n >= 2, has a zero row, NaN or inf; if
        ``times`` is not n finite, strictly increasing numbers; if ``t`` is not finite or lies
        outside the times of the keys.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> keys = qt.from_axis_angle([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], 1.0)
    >>> q = qt.squad(keys, [0.0, 1.0, 2.0])
    >>> bool(np.allclose(q, keys))   # through every key
    True
    >>> np.round(qt.norm(qt.squad(keys, [0.3, 1.6])), 12)
    array([1., 1.])
    >>> times = [0.0, 0.5, 2.0]                    # keys at uneven times
    >>> bool(np.allclose(qt.squad(keys, times, times=times), keys))
    True
    """
    q = _aligned_keys(keys)
    i, h, knots = _segments(len(q), t, times)
    leave, reach = _controls(q, knots)
    # Shoemake's slerps are great circles between the points as given, with no sign choice of
    # their own: a short-path flip, decided afresh at each t, would make the curve jump by
    # nearly a full turn wherever a control point's dot product with the next, or that of the
    # two inner curves, changes sign. The keys are aligned already, so q_i -> q_{i+1} is short.
    outer = _slerp(q[i], q[i + 1], h, short=False)  # pragma: no mutate -- short=None is False too
    inner = _slerp(leave[i], reach[i], h, short=False)  # pragma: no mutate -- None is False too
    # pragma: no mutate start -- None is False; no flip for True
    return _slerp(outer, inner, 2.0 * h * (1.0 - h), short=False)
    # pragma: no mutate end


def piecewise_slerp(keys: ArrayLike, t: ArrayLike,
                    times: ArrayLike | None = None) -> FloatArray:
    r"""Slerp between successive keys, :math:`q_i` to :math:`q_{i+1}` on :math:`[t_i, t_{i+1}]`.

    Key :math:`q_i` is reached at :math:`t_i` (``times[i]``; by default :math:`t_i = i`). The
    keys are normalised and sign-aligned as in :func:`squad_controls`, so each segment is
    the short-path :func:`~rotors.quaternion.slerp` of two successive keys, at
    :math:`h = (t - t_i)/(t_{i+1} - t_i)`: scipy's ``Slerp(times, rotations)(t)``. The curve
    is continuous and passes through every key, but turns at a constant rate about a fixed
    axis on each segment, so its angular velocity jumps at every inner key (compare
    :func:`squad`).

    Parameters
    ----------
    keys : array_like, shape (n, 4), n >= 2, nonzero
    t : array_like, shape (...)
        Times in :math:`[t_0, t_{n-1}]` (:math:`[0, n-1]` by default).
    times : array_like, shape (n,), optional
        The strictly increasing times of the keys (default ``0, 1, ..., n-1``).

    Returns
    -------
    ndarray, shape t.shape + (4,)
        Unit quaternions; at ``t = times[i]`` the aligned key :math:`\pm q_i / |q_i|`.

    Raises
    ------
    ValueError
        If ``keys`` does not have shape (n, 4) with n >= 2, has a zero row, NaN or inf; if
        ``times`` is not n finite, strictly increasing numbers; if ``t`` is not finite or lies
        outside the times of the keys.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> keys = qt.from_axis_angle([0.0, 0.0, 1.0], [0.0, 1.0, 3.0])
    >>> np.round(qt.to_axis_angle(qt.piecewise_slerp(keys, [0.5, 1.5]))[1], 12)
    array([0.5, 2. ])
    >>> q = qt.piecewise_slerp(keys, 4.0, times=[0.0, 2.0, 6.0])   # half-way from 1 to 3
    >>> round(float(qt.to_axis_angle(q)[1]), 12)
    2.0
    """
    q = _aligned_keys(keys)
    i, h, _ = _segments(len(q), t, times)
    # aligned keys: already the short path
    # pragma: no mutate start -- short=None is falsy, the same as False
    return _slerp(q[i], q[i + 1], h, short=False)
    # pragma: no mutate end


def body_rates(q: ArrayLike, dt: float) -> FloatArray:
    r"""Return the body angular velocity between successive samples,
    :math:`2\log(q_k^{*}q_{k+1})/\Delta t`.

    The vector part of the result, one row fewer than ``q``: the rotation vector
    (:func:`~rotors.quaternion.to_rotvec`, so the short way, at most :math:`\pi`) of the step
    from :math:`q_k` to :math:`q_{k+1}`, measured in the body frame of :math:`q_k`, divided by
    the time step. It is the exact rate of a constant-rate turn, and the average rate of any
    other motion over the step (to second order). The samples need not be unit.

    Parameters
    ----------
    q : array_like, shape (n, 4), n >= 2, nonzero
        Samples of a path at equal time steps.
    dt : float
        The time step, positive.

    Returns
    -------
    ndarray, shape (n - 1, 3)

    Raises
    ------
    ValueError
        If ``q`` does not have shape (n, 4) with n >= 2, has a zero row, NaN or inf; if ``dt``
        is not one positive finite number; if a rate is beyond float64 (a tiny ``dt``).

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> q = qt.from_axis_angle([0.0, 0.0, 1.0], [0.0, 0.1, 0.2])
    >>> np.round(qt.body_rates(q, 0.1), 12) + 0.0
    array([[0., 0., 1.],
           [0., 0., 1.]])
    """
    arr = _checks.quaternion(q, "q")  # pragma: no mutate -- "q" is the default name
    if arr.ndim != 2 or arr.shape[0] < 2:
        raise ValueError(f"q must have shape (n, 4) with n >= 2, got shape {arr.shape}")
    # Rows scaled by powers of two (exact, and the same rotations), so that the products below
    # neither overflow nor underflow for samples of any length.
    # pragma: no mutate start -- "q" is the default name
    mantissa, _ = _checks.nonzero_quaternion(arr, "q")
    # pragma: no mutate end
    step = _checks.finite(dt, "dt")
    if step.ndim != 0 or not step > 0.0:
        raise ValueError(f"dt must be positive, one number, got {_checks.describe(dt)}")
    with np.errstate(over="ignore"):  # a tiny dt: reported just below
        rates = to_rotvec(mul(conj(mantissa[:-1]), mantissa[1:])) / float(step)
    return _checks.finite_result(rates, "the body rate")
