r"""Exponential, logarithm and interpolation of quaternions (chapter 8), re-exported by
:mod:`rotors.quaternion`.

The unit quaternion of a turn by :math:`\theta` about :math:`\mathbf{k}` is the exponential
:math:`e^{[0, \mathbf{k}\theta/2]} = [\cos\tfrac{\theta}{2}, \mathbf{k}\sin\tfrac{\theta}{2}]`,
just as :math:`e^{i\theta}` is the rotor of the plane, and :func:`~rotors.quaternion.log`
undoes it. Spherical linear interpolation walks from :math:`q_0` to :math:`q_1` along the
great circle of the unit sphere in four dimensions, :math:`q(t) = q_0\,(q_0^{*}q_1)^{t}`: a
turn about one fixed axis at constant angular speed. The two simpler interpolations that
chapter 8 compares with it are here too: :func:`~rotors.quaternion.lerp`, the straight chord
of 4-vectors, and :func:`~rotors.quaternion.nlerp`, the chord pushed out to the unit sphere,
which passes through the same rotations as slerp but not at constant speed.

Every angle here is an :math:`\operatorname{atan2}` of two lengths, never an arccos, and every
quotient :math:`\sin(x)/x` is evaluated as written (it has no cancellation) with its limit 1 at
:math:`x = 0`; so the functions keep their relative accuracy down to the tiniest angles.
"""

from __future__ import annotations

import functools

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .. import _blocks, _checks
from .._checks import FloatArray
from ._algebra import _conjugate, _hamilton, _named

__all__ = ["exp", "log", "lerp", "nlerp", "slerp", "angle_between"]

_LN2 = float(np.log(2.0))

def exp(q: ArrayLike) -> FloatArray:
    r"""Return the exponential :math:`e^{q}` of quaternion(s) ``q`` (any, not only pure or unit
    ones).

    For :math:`q = [s, \mathbf{u}]` with :math:`\theta = |\mathbf{u}|`,

    .. math::

        e^{q} = e^{s}\,\Big[\cos\theta,\; \mathbf{u}\,\frac{\sin\theta}{\theta}\Big],

    the series :math:`\sum_n q^n/n!` summed in closed form (the real part commutes with
    everything, and :math:`[0,\mathbf{u}]^2 = -\theta^2`). The factor
    :math:`\sin\theta/\theta` is 1 at :math:`\theta = 0`. For a pure quaternion
    :math:`[0, \mathbf{k}\theta/2]` the result is the unit quaternion of a turn by
    :math:`\theta` about :math:`\mathbf{k}`. The sign is not canonicalised: ``exp`` is a
    function of quaternions, not of rotations.

    Parameters
    ----------
    q : array_like, shape (..., 4)

    Returns
    -------
    ndarray, shape (..., 4)

    Raises
    ------
    ValueError
        If ``q`` has NaN or inf, a trailing axis not of length 4, or is not made of real
        numbers; if :math:`e^{s}` overflows float64 (:math:`s > 709.78`), or the length of
        :math:`\mathbf{u}` does (components near 1e308: its cosine is then undefined).

    Notes
    -----
    Accuracy: within 4 ulp of :math:`|e^{q}| = e^{s}` (normwise) of the exact exponential of
    the given ``q``, for :math:`|\mathbf{u}|` from 0 to :math:`10^{3}` and :math:`|s| \le 700`;
    tested against mpmath at 50 digits.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> qt.exp([0.0, 0.0, 0.0, np.pi / 4])   # a quarter-turn about z
    array([0.70710678, 0.        , 0.        , 0.70710678])
    >>> qt.exp([1.0, 0.0, 0.0, 0.0])
    array([2.71828183, 0.        , 0.        , 0.        ])
    """
    arr = _checks.quaternion(q)  # finite: a real part of -inf would give a finite 0
    shape, rows = _blocks.broadcast_rows((arr,))
    out, finite = _blocks.apply(_exp, 4, rows)
    if not (finite or np.isfinite(out).all()):  # |u|^2 or e^s beyond float64
        with np.errstate(invalid="ignore"):  # row sums by BLAS: non-finite where a row is
            bad = ~np.isfinite(out @ np.ones(4))
        given = rows[0][bad]
        theta = _checks.finite_result(_checks.row_norm(given[:, 1:]),
                                      "the length of the vector part of q")
        again, _ = _blocks.apply(_exp, 4, [given, theta[:, None]])
        out[bad] = _checks.finite_result(again, "exp(q)")
    return out.reshape(shape + (4,))


def _exp(s: Any, x: Any, y: Any, z: Any, theta: Any = None) -> tuple[Any, ...]:
    r""":func:`exp` as a formula of components (see :mod:`rotors._blocks`), given
    :math:`\theta = |\mathbf{u}|` where its square would overflow."""
    ops = _blocks.operations(s)
    if theta is None:
        theta = ops.sqrt(x * x + y * y + z * z)  # a square that underflows leaves sinc = 1
    scale = ops.exp(s)
    factor = scale * ops.sinc(theta)
    return scale * ops.cos(theta), x * factor, y * factor, z * factor


def log(q: ArrayLike) -> FloatArray:
    r"""Return the natural logarithm of nonzero quaternion(s) ``q`` (any length), the inverse of
    :func:`~rotors.quaternion.exp`.

    For :math:`q = [s, \mathbf{u}]`,

    .. math::

        \log q = \Big[\ln|q|,\;
        \frac{\mathbf{u}}{|\mathbf{u}|}\operatorname{atan2}(|\mathbf{u}|, s)\Big],

    the principal value: the vector part has length in :math:`[0, \pi]`. So for a unit
    quaternion of a turn by :math:`\theta \le \pi` about :math:`\mathbf{k}` (with :math:`s \ge 0`),
    :math:`\log q = [0, \mathbf{k}\theta/2]`. On the negative real axis (:math:`\mathbf{u} = 0`,
    :math:`s < 0`) the direction is undefined; the x axis is used, as everywhere in the package:
    :math:`\log[-1, \mathbf{0}] = [0, \pi, 0, 0]`. The angle is an atan2 of two lengths (never
    :math:`\arccos(s/|q|)`), and :math:`\ln|q|` is taken from a power-of-two scaling of ``q``, so
    neither overflows nor underflows for any float64 ``q``.

    Parameters
    ----------
    q : array_like, shape (..., 4), nonzero

    Returns
    -------
    ndarray, shape (..., 4)

    Raises
    ------
    ValueError
        If ``q`` is the zero quaternion (:math:`\ln 0` is undefined), has NaN or inf, a trailing
        axis not of length 4, or is not made of real numbers.

    Notes
    -----
    Accuracy: the vector part within 2 ulp of its length, the real part within 2 ulp of
    :math:`\max(1, |\ln|q||)` (an absolute bound near :math:`|q| = 1`, where :math:`\ln|q|`
    is tiny), for every angle from :math:`10^{-15}` to :math:`\pi`; tested against mpmath at 50
    digits.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> np.round(qt.log(qt.from_axis_angle([0.0, 0.0, 1.0], 1.0)), 12) + 0.0
    array([0. , 0. , 0. , 0.5])
    >>> np.round(qt.log([-1.0, 0.0, 0.0, 0.0]), 12)   # the x axis by convention
    array([0.        , 3.14159265, 0.        , 0.        ])
    """
    # NaN or inf: refused through the result, with the same message
    arr = _checks.quaternion(q, check_finite=False)  # pragma: no mutate -- a pass fewer
    shape, rows = _blocks.broadcast_rows((arr,))
    out, finite = _blocks.apply(_log, 4, rows)
    if not finite:  # rows whose squares under- or overflow (or a zero, NaN or inf)
        bad = np.isnan(out[:, 0])
        out[bad] = _named(arr, lambda: _log_scaled(rows[0][bad]))
    return out.reshape(shape + (4,))


#: The sums of squares inside which :func:`_log` takes a row as given: |u| at least 2**-480
#: (so that its length keeps every bit), |q| at most 2**480.
_LOW, _HIGH = 2.0**-960, 2.0**960  # pragma: no mutate -- a bound with margin: the rest is redone


def _log(s: Any, x: Any, y: Any, z: Any, a: Any = None, b: Any = None, c: Any = None,
         shrink: Any = None) -> tuple[Any, ...]:
    r""":func:`log` as a formula of components (see :mod:`rotors._blocks`).

    Given only ``q = [s, x, y, z]``, its real part is NaN where :math:`|\mathbf{u}|^2`
    underflows or :math:`|q|^2` overflows, for :func:`_log_scaled` to redo. That passes a
    mantissa of ``q``, the direction source ``[a, b, c]``: :math:`\mathbf{u}` scaled by a
    power of two of its own, and ``shrink`` :math:`= |\mathbf{u}| / |[a, b, c]| \le 1`.
    """
    ops = _blocks.operations(s)
    n2 = x * x + y * y + z * z
    r2 = s * s + n2
    if a is None:  # the rows as given
        a, b, c, m = x, y, z, ops.sqrt(n2)
        angle = ops.atan2(m, s)
        inside = (n2 >= _LOW) & (r2 <= _HIGH)  # pragma: no mutate -- both paths exact at a bound
        real = ops.where(inside, 0.5 * ops.log(r2), np.nan)  # pragma: no mutate -- redone alike
    else:  # a mantissa of q (|q| in [0.5, 2)) and the direction from u scaled apart
        m = ops.sqrt(a * a + b * b + c * c)
        angle = ops.atan2(m * shrink, s)  # shrink <= 1: may underflow, never overflow
        real = 0.5 * ops.log(r2)
    # u / |u| times the angle, in one division
    factor = angle / ops.where(m > 0.0, m, 1.0)  # pragma: no mutate -- any nonzero divisor
    # on the real axis (u = 0) the angle is 0 or pi, along x
    # (ln|q| is never -0.0: no + 0.0 for it)
    return (real, ops.where(m > 0.0, a * factor, angle) + 0.0, b * factor + 0.0,
            c * factor + 0.0)


def _log_scaled(rows: FloatArray) -> FloatArray:
    """Return :func:`log` of the (n, 4) ``rows`` by powers of two: ``log(2**k q) = log(q) +
    [k ln 2, 0, 0, 0]``, and the direction of the vector part scaled apart (exact)."""
    mantissa, exponent = _checks.nonzero_quaternion(rows)  # refuses NaN, inf and zero rows
    direction, power = _checks.row_scaled(mantissa[:, 1:])
    out, _ = _blocks.apply(_log, 4, [mantissa, direction, np.exp2(power)[:, None]])
    out[:, 0] += exponent * _LN2
    return out


def _chord(q0: ArrayLike, q1: ArrayLike, t: ArrayLike) -> FloatArray:
    """Return (1 - t) q0 + t q1 for checked arguments, broadcast element-wise."""
    a = _checks.quaternion(q0, "q0")
    b = _checks.quaternion(q1, "q1")
    tt = _checks.finite(t, "t")
    shape = _checks.batch_shape(a.shape[:-1], b.shape[:-1], tt.shape, names="q0, q1 and t")
    with np.errstate(over="ignore", invalid="ignore"):  # a huge t or huge ends: reported below
        out = (1.0 - tt)[..., None] * a + tt[..., None] * b
    return _checks.finite_result(np.broadcast_to(out, shape + (4,)) + 0.0, "lerp(q0, q1, t)")


def lerp(q0: ArrayLike, q1: ArrayLike, t: ArrayLike) -> FloatArray:
    r"""Return the straight chord :math:`(1-t)\,q_0 + t\,q_1` of 4-vectors (not unit length in
    between).

    The ends are used as given: no normalisation and no choice of sign, so for unit ends with
    :math:`q_0\cdot q_1 < 0` the chord takes the long way round. In the middle of the chord
    between unit ends at angle :math:`\Omega` apart on the sphere the length is
    :math:`\cos(\Omega/2)`; as a rotation, ``lerp`` is the same as :func:`nlerp` (a positive
    multiple of it), which is what a reader of the sandwich :math:`q\,\mathbf{v}\,q^{-1}`
    sees.

    Parameters
    ----------
    q0, q1 : array_like, shape (..., 4)
    t : array_like, shape (...)
        The leading shapes of ``q0``, ``q1`` and the shape of ``t`` broadcast element-wise.

    Returns
    -------
    ndarray, shape (..., 4)

    Raises
    ------
    ValueError
        On NaN or inf in any argument, a trailing axis not of length 4, shapes that do not
        broadcast, or input that is not real numbers; if the chord is beyond float64.

    Examples
    --------
    >>> from rotors import quaternion as qt
    >>> qt.lerp([1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], 0.5)
    array([0.5, 0.5, 0. , 0. ])
    """
    return _chord(q0, q1, t)


def nlerp(q0: ArrayLike, q1: ArrayLike, t: ArrayLike) -> FloatArray:
    r"""Return the chord :func:`lerp` pushed out to the unit sphere,
    :math:`\mathrm{lerp}/|\mathrm{lerp}|`.

    The ends are used as given (no sign choice, unlike :func:`slerp`). The path runs through
    the same rotations as slerp between the same ends, but its angular speed is not constant:
    faster in the middle, slower near the ends.

    Parameters
    ----------
    q0, q1 : array_like, shape (..., 4)
    t : array_like, shape (...)
        The leading shapes of ``q0``, ``q1`` and the shape of ``t`` broadcast element-wise.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions.

    Raises
    ------
    ValueError
        Where the chord passes through zero (``q1`` a negative multiple of ``q0``); on NaN or
        inf in any argument, a trailing axis not of length 4, shapes that do not broadcast, or
        input that is not real numbers.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> np.round(qt.nlerp([1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], 0.5), 6)
    array([0.707107, 0.707107, 0.      , 0.      ])
    """
    chord = _chord(q0, q1, t)
    mantissa, _ = _checks.nonzero_rows(
        chord, "lerp(q0, q1, t)",
        "quaternion (the chord passes through zero: q1 is a negative multiple of q0 there)")
    return _checks.unit_rows(mantissa)


def slerp(q0: ArrayLike, q1: ArrayLike, t: ArrayLike) -> FloatArray:
    r"""Interpolate from rotation ``q0`` (at ``t = 0``) to rotation ``q1`` (at ``t = 1``) along the
    short path.

    Both ends are normalised, and ``q1`` is replaced by :math:`-q_1` (the same rotation) when
    :math:`q_0\cdot q_1 < 0`, so that the path turns by at most :math:`\pi`. With
    :math:`\Omega \in [0, \tfrac{\pi}{2}]` the angle between the two unit 4-vectors,

    .. math::

        q(t) = \frac{\sin((1-t)\Omega)}{\sin\Omega}\,q_0 + \frac{\sin(t\Omega)}{\sin\Omega}\,q_1
             = q_0\,(q_0^{*}q_1)^{t},

    a turn about one fixed axis at constant angular speed: the rotation angle between
    :math:`q(t_1)` and :math:`q(t_2)` is :math:`|t_2 - t_1|` times that between the ends.
    :math:`\Omega = 2\operatorname{atan2}(|q_1 - q_0|, |q_1 + q_0|)`, accurate for nearly equal
    ends, and each coefficient is evaluated as :math:`(1-t)\,\mathrm{sinc}((1-t)\Omega) /
    \mathrm{sinc}\,\Omega` with :math:`\mathrm{sinc}\,x = \sin(x)/x`, which has no division by a
    vanishing :math:`\sin\Omega`: equal ends give :math:`q_0` for every ``t``. Nearly opposite
    ends (:math:`q_1 \approx -q_0`, the same rotation) are nearly equal after the sign flip.
    ``t`` outside :math:`[0, 1]` extrapolates along the same great circle.

    Parameters
    ----------
    q0, q1 : array_like, shape (..., 4), nonzero
    t : array_like, shape (...)
        Interpolation parameters. The leading shapes of ``q0``, ``q1`` and the shape of ``t``
        broadcast together element-wise: one pair of ends with ``t`` of shape (n,) gives n
        quaternions, shape (n, 4).

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions: ``q0 / |q0|`` at ``t = 0`` and :math:`\pm` ``q1 / |q1|`` at ``t = 1``
        (the sign that continues the path from ``q0``).

    Raises
    ------
    ValueError
        If ``q0`` or ``q1`` is the zero quaternion; on NaN or inf in any argument, a trailing
        axis not of length 4, shapes that do not broadcast, or input that is not real numbers;
        if :math:`t\,\Omega` overflows float64 (:math:`|t|` near 1e308).

    Notes
    -----
    Accuracy: within 4 ulp (normwise) of the exact slerp of the normalised ends, for end
    points from nearly equal (:math:`\Omega = 10^{-15}`) to nearly opposite, and
    :math:`t \in [0, 1]`; tested against mpmath at 50 digits. Outside :math:`[0, 1]` the
    coefficients :math:`1 - t` and :math:`t` carry an absolute error of about
    :math:`|t|\,\varepsilon`, so an extrapolation far beyond the ends (:math:`|t|` near
    :math:`10^{16}`) is not a unit quaternion.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> q0 = [1.0, 0.0, 0.0, 0.0]
    >>> q1 = qt.from_axis_angle([0.0, 0.0, 1.0], np.pi / 2)
    >>> q = qt.slerp(q0, q1, [0.0, 0.5, 1.0])
    >>> np.round(q, 6)
    array([[1.      , 0.      , 0.      , 0.      ],
           [0.92388 , 0.      , 0.      , 0.382683],
           [0.707107, 0.      , 0.      , 0.707107]])
    >>> np.round(qt.angle_between(q0, q), 12).tolist()   # 0, 45 and 90 degrees
    [0.0, 0.785398163397, 1.570796326795]
    """
    return _slerp(q0, q1, t, short=True)


def _slerp(q0: ArrayLike, q1: ArrayLike, t: ArrayLike, *, short: bool) -> FloatArray:
    r""":func:`slerp` of the normalised ends; along the short path only if ``short``.

    With ``short=False`` the great circle from ``q0`` to ``q1`` as given, the long way round
    where :math:`q_0\cdot q_1 < 0`: the form squad's inner interpolations need, because a sign
    choice made separately at every ``t`` would make the curve jump where the dot product of
    the two ends changes sign. The formula has no division by a small number unless the ends
    are nearly opposite (:math:`\Omega` near :math:`\pi`).
    """
    formula = _cached_slerp_formula(short)
    # pragma: no mutate start -- lean path, same bits
    one_a, one_b = _checks.one_scaled_row(q0, 4), _checks.one_scaled_row(q1, 4)
    # pragma: no mutate end
    if one_a and one_b and isinstance(t, float) and math.isfinite(t):  # one element: lean
        # pragma: no mutate start -- NaN result refused alike
        out, finite = _blocks.one(formula, 4, [*one_a[0], *one_b[0], float(t)])
        # pragma: no mutate end
        return out if finite else _beyond_float64(out)  # pragma: no mutate -- a shortcut, as below
    a, _ = _checks.nonzero_quaternion(q0, "q0")  # rows scaled by powers of two, normalised
    b, _ = _checks.nonzero_quaternion(q1, "q1")  # by the formula
    tt = _checks.finite(t, "t")
    ends = _checks.batch_shape(a.shape[:-1], b.shape[:-1], names="q0 and q1")
    _checks.batch_shape(ends, tt.shape, names="q0, q1 and t")
    shape, rows = _blocks.broadcast_rows((a, b, tt[..., None]))  # (checked above)
    out, finite = _blocks.apply(formula, 4, rows)
    # pragma: no mutate start -- a shortcut, same result
    return (out if finite else _beyond_float64(out)).reshape(shape + (4,))
    # pragma: no mutate end


def _beyond_float64(out: FloatArray) -> FloatArray:
    r"""Return slerp's ``out`` if every entry is finite, else raise: only a ``t`` so large that
    :math:`t\,\Omega` overflows (:math:`|t|` near 1e308) makes the formula NaN."""
    if not np.isfinite(out).all():
        raise ValueError("slerp(q0, q1, t) is not finite: t * Omega (Omega the angle between "
                         "the ends) overflows float64")
    return out


def _slerp_formula(short: bool) -> _blocks.Formula:
    """Return slerp as a formula of components (see :mod:`rotors._blocks`): one formula for
    one element (on Python numbers) and for a batch (on blocks of columns)."""

    def formula(a0: Any, a1: Any, a2: Any, a3: Any, b0: Any, b1: Any, b2: Any, b3: Any,
                t: Any) -> tuple[Any, ...]:
        # (a and b are the ends scaled by powers of two, t the parameter)
        ops = _blocks.operations(t)
        # the ends normalised (their largest components are in [0.5, 1): no under- or overflow)
        na = ops.sqrt((a0 * a0 + a2 * a2) + (a1 * a1 + a3 * a3))
        nb = ops.sqrt((b0 * b0 + b2 * b2) + (b1 * b1 + b3 * b3))
        a0, a1, a2, a3 = a0 / na, a1 / na, a2 / na, a3 / na
        b0, b1, b2, b3 = b0 / nb, b1 / nb, b2 / nb, b3 / nb
        if short:  # the other sign of q1 where q0 . q1 < 0: the same rotation, the short way
            sign = ops.where(a0 * b0 + a1 * b1 + a2 * b2 + a3 * b3 < 0.0, -1.0, 1.0)
            b0, b1, b2, b3 = sign * b0, sign * b1, sign * b2, sign * b3
        d0, d1, d2, d3 = b0 - a0, b1 - a1, b2 - a2, b3 - a3
        e0, e1, e2, e3 = b0 + a0, b1 + a1, b2 + a2, b3 + a3
        # Omega = 2 atan2(|q1 - q0|, |q1 + q0|), accurate for nearly equal ends; a |q1 - q0|
        # whose square underflows makes Omega 0, where slerp and lerp agree to the last bit
        omega = 2.0 * ops.atan2(ops.sqrt((d0 * d0 + d1 * d1) + (d2 * d2 + d3 * d3)),
                                ops.sqrt((e0 * e0 + e1 * e1) + (e2 * e2 + e3 * e3)))
        rest = 1.0 - t
        base = ops.sinc(omega)  # >= 2 / pi where Omega <= pi / 2 (after the flip)
        c0 = rest * (ops.sinc(rest * omega) / base)  # exactly 1 at t = 0, and 0 at t = 1
        c1 = t * (ops.sinc(t * omega) / base)
        return (c0 * a0 + c1 * b0 + 0.0, c0 * a1 + c1 * b1 + 0.0, c0 * a2 + c1 * b2 + 0.0,
                c0 * a3 + c1 * b3 + 0.0)

    return formula


# built on first use, not at import: mutmut selects a mutant of a function when it is called
_cached_slerp_formula = functools.lru_cache(maxsize=2)(_slerp_formula)


def angle_between(p: ArrayLike, q: ArrayLike, degrees: bool = False) -> FloatArray:
    r"""Return the angle in :math:`[0, \pi]` of the rotation that takes rotation ``p`` to rotation
    ``q``.

    That rotation is :math:`d = p^{*}q` (so :math:`q = p\,d`; :math:`q\,p^{*}`, which gives
    :math:`q = (q p^{*})\,p`, has the same angle), and its angle is

    .. math::

        \theta = 2\operatorname{atan2}\big(|\operatorname{vec}(p^{*}q)|,\; |p\cdot q|\big),

    where :math:`p\cdot q` is the scalar part of :math:`p^{*}q`. The absolute value makes
    ``q`` and ``-q`` (one rotation) give one angle, at most :math:`\pi`. The vector part is
    computed as :math:`\operatorname{vec}(p^{*}(q \mp p))` (equal, because
    :math:`\operatorname{vec}(p^{*}p) = 0`, with the sign of :math:`p\cdot q`): for nearly equal
    rotations the difference :math:`q \mp p` is exact, so the small angle keeps its relative
    accuracy instead of being the rounding noise of a difference of products. Neither ``p``
    nor ``q`` need be unit: the angle depends only on their directions.

    Parameters
    ----------
    p, q : array_like, shape (..., 4), nonzero
        Leading axes broadcast element-wise.
    degrees : bool, optional
        Whether to return the angle in degrees, in [0, 180] (default: radians).

    Returns
    -------
    ndarray, shape (...)

    Raises
    ------
    ValueError
        If ``p`` or ``q`` is the zero quaternion; on NaN or inf, a trailing axis not of length
        4, leading shapes that do not broadcast, or input that is not real numbers.

    Notes
    -----
    Accuracy: for ``p`` and ``q`` of equal length (unit quaternions in particular) within 4
    ulp of the exact angle between the given quaternions for every angle from :math:`10^{-12}` to
    :math:`\pi`; for other lengths, an absolute error of a few :math:`\varepsilon` (their directions
    then carry the rounding of the scale). Tested against mpmath at 50 digits.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> p = qt.from_axis_angle([1.0, 0.0, 0.0], 0.25)
    >>> q = qt.from_axis_angle([1.0, 0.0, 0.0], 1.75)
    >>> float(np.round(qt.angle_between(p, q), 12))
    1.5
    >>> float(qt.angle_between([1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, -2.0]))   # a half-turn
    3.141592653589793
    >>> float(qt.angle_between([1.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 1.0], degrees=True))
    90.0
    """
    angle = _angle_between_radians(p, q)
    return np.rad2deg(angle) if degrees else angle


def _angle_between_radians(p: ArrayLike, q: ArrayLike) -> FloatArray:
    """:func:`angle_between` in radians."""
    # pragma: no mutate start -- lean path, same bits
    one_p, one_q = _checks.one_scaled_row(p, 4), _checks.one_scaled_row(q, 4)
    # pragma: no mutate end
    if one_p and one_q:  # one pair: lean checks on Python floats, the same formula and bits
        # pragma: no mutate start -- math never raises here: width unused
        return _blocks.one(_angle_between, 1, [*one_p[0], *one_q[0]])[0][0]
        # pragma: no mutate end
    a, _ = _checks.nonzero_quaternion(p, "p")
    b, _ = _checks.nonzero_quaternion(q, "q")  # pragma: no mutate -- "q" is the default name
    _checks.batch_shape(a.shape[:-1], b.shape[:-1], names="p and q")
    shape, rows = _blocks.broadcast_rows((a, b))  # (checked above)
    return _blocks.apply(_angle_between, 1, rows)[0].reshape(shape)[()]


def _angle_between(sa: Any, xa: Any, ya: Any, za: Any,
                   sb: Any, xb: Any, yb: Any, zb: Any) -> tuple[Any]:
    """The angle between the rotations of scaled rows p and q, as a formula of components (see
    :mod:`rotors._blocks`)."""
    ops = _blocks.operations(sa)
    # The angle does not depend on the lengths. Rows of nearly equal rotations are nearly
    # proportional, by about 1, 2 or 1/2 (each row's largest component is in [0.5, 1)): q's row
    # is brought to p's scale (times 2 or 1/2, exact), so that q - p is exact and small.
    na, nb = sa * sa + xa * xa + ya * ya + za * za, sb * sb + xb * xb + yb * yb + zb * zb
    # pragma: no mutate start -- at a tie either scale serves
    factor = ops.where(nb + nb < na, 2.0, ops.where(nb > na + na, 0.5, 1.0))
    # pragma: no mutate end
    sb, xb, yb, zb = sb * factor, xb * factor, yb * factor, zb * factor
    dot = sa * sb + xa * xb + ya * yb + za * zb
    # q -+ p: exact for nearly equal rotations
    sign = ops.where(dot < 0.0, -1.0, 1.0)  # pragma: no mutate -- at dot 0 either sign
    _, wx, wy, wz = _hamilton(*_conjugate(sa, xa, ya, za),
                              sb - sign * sa, xb - sign * xa, yb - sign * ya, zb - sign * za)
    w = _blocks.length(ops, wx, wy, wz)  # |vec(p* (q -+ p))|, every bit kept for a tiny angle
    return (2.0 * ops.atan2(w, abs(dot)),)
