r"""Orientation from sampled angular velocity (chapter 9), re-exported by :mod:`rotors.quaternion`.

A body turning with angular velocity :math:`\boldsymbol\omega(t)` measured in its own frame
(a gyroscope's reading) has the orientation :math:`q(t)` with :math:`\dot q = \tfrac12\,q\,
[0, \boldsymbol\omega]`; measured in the fixed (world) frame it is :math:`\dot q = \tfrac12\,
[0, \boldsymbol\omega]\,q`. Given :math:`\boldsymbol\omega_k` sampled at :math:`t_k = k\,\Delta t`,
each scheme here builds one unit *step quaternion* :math:`\Delta_k` per interval, all of them at
once, so that :math:`q_{k+1} = q_k\,\Delta_k` (body) or :math:`\Delta_k\,q_k` (world):

- ``"exponential"``: :math:`\Delta_k = \exp(\tfrac12\boldsymbol\phi_k)` with
  :math:`\boldsymbol\phi_k = \boldsymbol\omega_k\,\Delta t`, the rate at the start held over the
  step (first order);
- ``"trapezoid"``: :math:`\boldsymbol\phi_k = \tfrac12(\boldsymbol\omega_k +
  \boldsymbol\omega_{k+1})\,\Delta t` (second order);
- ``"coning"``: the trapezoid plus the commutator (coning) term of Bortz's equation
  :math:`\dot{\boldsymbol\phi} = \boldsymbol\omega + \tfrac12\boldsymbol\phi\times
  \boldsymbol\omega + \dots`, which for a rate linear over the step integrates to
  :math:`\boldsymbol\phi_k = \tfrac12(\boldsymbol\omega_k + \boldsymbol\omega_{k+1})\,\Delta t
  + \tfrac{\Delta t^2}{12}\,\boldsymbol\omega_k\times\boldsymbol\omega_{k+1}` (the sign for a
  right-multiplied body step; it is the other for the world frame). A rotation about an axis
  that itself turns (coning) is what the plain average gets wrong: the order stays two, the
  error is much smaller;
- ``"rk4"``: the classical Runge-Kutta step, which for this equation linear in :math:`q` is
  one quaternion :math:`\Delta_k` (a polynomial in the rates), normalised. Its middle rate
  :math:`\boldsymbol\omega(t_k + \Delta t/2)` is the cubic through four neighbouring samples,
  so the scheme keeps its fourth order on sampled data (with two or three samples, the mean of
  the step's ends: second order).

The orientations are then the running products :math:`q_0\Delta_0\Delta_1\cdots`, taken by
doubling (:math:`\lceil\log_2 n\rceil` vectorised products) rather than one step at a time:
no Python loop over the samples, and a rounding error that grows with :math:`\log n`, not
:math:`n`. A world-frame motion is the body-frame motion of :math:`q^{*}` with rate
:math:`-\boldsymbol\omega` (conjugating :math:`\dot q = \tfrac12\omega q` gives
:math:`\dot q^{*} = \tfrac12 q^{*}(-\omega)`), so both frames run through one formula.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .. import _checks
from .._checks import FloatArray
from ._algebra import conj, mul
from ._interpolate import exp

__all__ = ["integrate"]

#: The schemes :func:`integrate` offers, from the crudest to the most accurate.
INTEGRATION_METHODS = ("exponential", "trapezoid", "coning", "rk4")


def _pure(v: FloatArray) -> FloatArray:
    """Return the pure quaternions [0, v] of (..., 3) rows ``v`` (no checks)."""
    return np.concatenate([np.zeros(v.shape[:-1] + (1,)), v], axis=-1)


def _midpoints(w: FloatArray) -> FloatArray:
    r"""Return the rates at the middles of the n - 1 steps of n samples ``w`` (time axis first).

    The cubic through four neighbouring samples (error :math:`O(\Delta t^4)`), one-sided at the
    two ends; with fewer than four samples the mean of each step's ends.
    """
    if len(w) < 4:
        return 0.5 * (w[:-1] + w[1:])
    mid = np.empty_like(w[:-1])
    mid[1:-1] = (9.0 * (w[1:-2] + w[2:-1]) - (w[:-3] + w[3:])) / 16.0
    mid[0] = (5.0 * w[0] + 15.0 * w[1] - 5.0 * w[2] + w[3]) / 16.0
    mid[-1] = (5.0 * w[-1] + 15.0 * w[-2] - 5.0 * w[-3] + w[-4]) / 16.0
    return mid


def _body_steps(w: FloatArray, dt: float, method: str) -> FloatArray:
    """Return the n - 1 unit step quaternions of the body-frame scheme ``method``."""
    start, end = w[:-1], w[1:]
    if method == "rk4":
        # The classical Runge-Kutta step of q' = q W(t), W = [0, w/2], written in the turns
        # B = h W at the start, middle and end of the step (h = dt), so that no product of a
        # huge rate and a tiny dt is formed: with K_i = h A_i (k_i = q A_i),
        # K_1 = B_1, K_2 = (1 + K_1/2) B_2, K_3 = (1 + K_2/2) B_2, K_4 = (1 + K_3) B_3, and
        # q_{k+1} = q_k (1 + (K_1 + 2 K_2 + 2 K_3 + K_4) / 6), normalised.
        one = np.zeros(start.shape[:-1] + (4,))
        one[..., 0] = 1.0
        with np.errstate(over="ignore", invalid="ignore"):  # a turn beyond float64: below
            turns = dt * (0.5 * w)  # h w / 2 at every sample
            b1, b2, b3 = _pure(turns[:-1]), _pure(_midpoints(turns)), _pure(turns[1:])
            k2 = _product(one + 0.5 * b1, b2)
            k3 = _product(one + 0.5 * k2, b2)
            k4 = _product(one + k3, b3)
            step = one + (b1 + 2.0 * (k2 + k3) + k4) / 6.0
        step = _checks.finite_result(step, "a step of omega * dt")
        return _checks.unit_rows(_checks.row_scaled(step)[0])
    with np.errstate(over="ignore", invalid="ignore"):  # a turn beyond float64: reported below
        if method == "exponential":
            phi = dt * start
        else:
            phi = (0.5 * dt) * (start + end)
            if method == "coning":
                phi = phi + (dt * dt / 12.0) * np.cross(start, end)
    return exp(_pure(0.5 * _checks.finite_result(phi, "a step of omega * dt")))


def _product(p: FloatArray, q: FloatArray) -> FloatArray:
    """Return :func:`mul` of ``p`` and ``q`` (of one shape), or NaN where it overflows (for the
    caller to report as the step's fault, not as mul's)."""
    try:
        return mul(p, q)
    except ValueError:
        return np.full_like(p, np.nan)  # pragma: no mutate -- None is NaN there too


def _running_products(seq: FloatArray) -> FloatArray:
    """Return the prefix products seq[0] seq[1] ... seq[k] along the first axis, by doubling.

    Each pass multiplies every element by the product ending ``gap`` places before it (on the
    left: the order of the factors is kept); after the passes with gaps 1, 2, 4, ... each
    element holds the product of all its predecessors. The rows are renormalised at the end.
    """
    out = seq
    gap = 1
    while gap < len(out):  # pragma: no mutate -- one more pass changes nothing
        out = np.concatenate([out[:gap], mul(out[:-gap], out[gap:])])
        gap *= 2
    return out / np.linalg.norm(out, axis=-1, keepdims=True)


def integrate(q0: ArrayLike, omega: ArrayLike, dt: float, frame: str = "body",
              method: str = "rk4") -> FloatArray:
    r"""Return the orientations reached from ``q0`` with angular velocity samples ``omega``.

    The rates :math:`\boldsymbol\omega_k` are sampled at :math:`t_k = k\,\Delta t`; the result
    holds :math:`q_k \approx q(t_k)`, one orientation per sample, :math:`q_0` the normalised
    ``q0``. In the body frame (a gyroscope's rates) the motion is
    :math:`\dot q = \tfrac12\,q\,[0, \boldsymbol\omega]`, each step multiplies on the right,
    :math:`q_{k+1} = q_k\,\exp(\tfrac12[0, \boldsymbol\phi_k])`; in the world frame
    :math:`\dot q = \tfrac12\,[0, \boldsymbol\omega]\,q` and the step multiplies on the left.
    The rotation vector of the step is, by ``method``,

    .. math::

        \boldsymbol\phi_k = \begin{cases}
        \boldsymbol\omega_k\,\Delta t & \text{exponential (order 1)}\\
        \tfrac12(\boldsymbol\omega_k + \boldsymbol\omega_{k+1})\,\Delta t
            & \text{trapezoid (order 2)}\\
        \tfrac12(\boldsymbol\omega_k + \boldsymbol\omega_{k+1})\,\Delta t
            \pm \tfrac{\Delta t^2}{12}\,\boldsymbol\omega_k\times\boldsymbol\omega_{k+1}
            & \text{coning (order 2)}
        \end{cases}

    with the coning term's plus sign for body rates and minus for world rates; ``"rk4"`` takes
    the classical Runge-Kutta step of the quaternion equation, normalised, with the middle rate
    from the cubic through four neighbouring samples (order 4). See the module notes. With the
    rates of :func:`~rotors.quaternion.body_rates` (the mean rate of each step) the exponential
    scheme gives back the samples they were measured from.

    Parameters
    ----------
    q0 : array_like, shape (..., 4), nonzero
        The orientation at :math:`t_0` (normalised).
    omega : array_like, shape (n, ..., 3), n >= 1
        Angular velocity samples, radians per unit time, time along the first axis; the
        remaining leading axes broadcast with those of ``q0`` (several motions at once).
    dt : float
        The sampling interval, positive.
    frame : {"body", "world"}, optional
        The frame the rates are measured in (default ``"body"``).
    method : {"exponential", "trapezoid", "coning", "rk4"}, optional
        The scheme (default ``"rk4"``).

    Returns
    -------
    ndarray, shape (n, ..., 4)
        Unit quaternions; signs continue from ``q0`` (no canonical sign).

    Raises
    ------
    ValueError
        If ``q0`` is the zero quaternion (naming its index), ``q0`` or ``omega`` has NaN or
        inf or a wrong trailing shape, ``omega`` has no time axis or no samples, the leading
        shapes do not broadcast, ``dt`` is not one positive finite number, or ``frame`` or
        ``method`` is not one of the names above; if a step's turn :math:`\omega\,\Delta t`
        is beyond float64.

    Examples
    --------
    A constant turn about z at 1 rad per unit time, sampled every 0.25, integrated
    exactly by the exponential scheme (and the trapezoid and coning schemes).

    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> omega = np.tile([0.0, 0.0, 1.0], (5, 1))
    >>> q = qt.integrate(qt.identity(), omega, 0.25, method="exponential")
    >>> np.round(qt.to_rotvec(q)[:, 2], 12)
    array([0.  , 0.25, 0.5 , 0.75, 1.  ])
    >>> q.shape
    (5, 4)
    """
    if frame not in ("body", "world"):
        raise ValueError(f"frame must be 'body' or 'world', got {_checks.describe(frame)}")
    if method not in INTEGRATION_METHODS:
        names = ", ".join(repr(m) for m in INTEGRATION_METHODS)
        raise ValueError(f"method must be one of {names}, got {_checks.describe(method)}")
    start = _checks.unit_rows(_checks.nonzero_quaternion(q0, "q0")[0])
    w = _checks.vector(omega, "omega")
    if w.ndim < 2 or len(w) == 0:
        raise ValueError(f"omega must have shape (n, ..., 3) with n >= 1 samples, got shape "
                         f"{w.shape}")
    step = _checks.finite(dt, "dt")
    if step.ndim != 0 or not step > 0.0:
        raise ValueError(f"dt must be one positive number, got {_checks.describe(dt)}")
    shape = _checks.batch_shape(start.shape[:-1], w.shape[1:-1], names="q0 and omega")
    # the time axis stays first: the batch axes of omega are aligned with those of q0 on the right
    w = w.reshape((len(w),) + (1,) * (len(shape) + 2 - w.ndim) + w.shape[1:])
    w = np.broadcast_to(w, (len(w),) + shape + (3,))
    start = np.broadcast_to(start, (1,) + shape + (4,))
    if frame == "world":  # q* moves in the body frame with rate -omega
        start, w = conj(start), -w
    seq = np.concatenate([start, _body_steps(w, float(step), method)])
    out = _running_products(seq)
    return conj(out) if frame == "world" else out
