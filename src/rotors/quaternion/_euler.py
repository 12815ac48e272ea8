r"""Euler angles for all twelve axis sequences (chapter 7), re-exported by :mod:`rotors.quaternion`.

Sequences are scipy's strings: three letters from ``xyz``, lower case for **extrinsic**
rotations (about the fixed axes), upper case for **intrinsic** ones (about the axes of the
turning body), no two consecutive letters equal. With angles :math:`(\alpha, \beta, \gamma)`
in the order of the string and :math:`q_a(\theta)` the quaternion of a turn about axis ``a``,

- extrinsic ``"abc"``: :math:`q = q_c(\gamma)\,q_b(\beta)\,q_a(\alpha)` (first about fixed a);
- intrinsic ``"ABC"``: :math:`q = q_A(\alpha)\,q_B(\beta)\,q_C(\gamma)`, which is the extrinsic
  sequence ``"cba"`` with the angles reversed.

Six sequences are proper Euler angles (first and last axis equal, ``"zxz"``) and six are
Tait-Bryan angles (three different axes, ``"xyz"``, roll-pitch-yaw).

Reading angles back (:func:`~rotors.quaternion.to_euler`) follows Bernardes and Viollet (2022,
"Quaternion to Euler angles conversion: a direct, general and computationally efficient method",
PLoS ONE 17(11): e0276302). For the proper extrinsic sequence ``i, j, i`` with :math:`k` the third
axis and :math:`\epsilon = \pm 1` the sign of the permutation :math:`(i, j, k)`, multiplying out the
three factors gives, with :math:`\Sigma = (\alpha+\gamma)/2` and
:math:`\Delta = (\gamma-\alpha)/2`,

.. math::

    q = \big[\cos\tfrac{\beta}{2}\cos\Sigma,\;
             q_i = \cos\tfrac{\beta}{2}\sin\Sigma,\;
             q_j = \sin\tfrac{\beta}{2}\cos\Delta,\;
             q_k = \epsilon\sin\tfrac{\beta}{2}\sin\Delta\big],

so :math:`\beta = 2\operatorname{atan2}(\sqrt{q_j^2+q_k^2}, \sqrt{s^2+q_i^2}) \in [0, \pi]`,
:math:`\Sigma = \operatorname{atan2}(q_i, s)` and :math:`\Delta = \operatorname{atan2}(\epsilon
q_k, q_j)`: three atan2 of exact components, accurate at every angle. A Tait-Bryan sequence
``i, j, k`` becomes a proper one: a quarter-turn :math:`r` about :math:`j` takes the axis
:math:`i` to :math:`\epsilon k`, so :math:`p = q_j(\tfrac{\pi}{2})\,q` is the proper sequence
``i, j, i`` with angles :math:`(\alpha, \beta + \tfrac{\pi}{2}, \epsilon\gamma)`, and
:math:`\sqrt2\,p = [s - q_j,\; q_i + \epsilon q_k,\; q_j + s,\; q_k - \epsilon q_i]` in the
components :math:`(s, i, j, k)`.
"""

from __future__ import annotations

import functools
import math
import warnings
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .. import _blocks, _checks
from .._checks import FloatArray
from ._algebra import _hamilton

__all__ = ["from_euler", "to_euler", "GimbalLockWarning"]

#: Where the half middle angle is within this ratio of the lock (tan(beta/2) or its inverse
#: below 2**-51), the first and third angles can no longer be told apart in float64: the third
#: is set to zero, which moves the rotation by at most 2**-50 (4 ulp).
_SNAP = 2.0**-51

_AXES = "xyz"


class GimbalLockWarning(UserWarning):
    """Warning of :func:`~rotors.quaternion.to_euler` at or near gimbal lock.

    There the first and third axes of the sequence (nearly) coincide, so only the sum or the
    difference of the first and third angles is determined by the rotation. Filter it with
    ``warnings.simplefilter("ignore", rotors.GimbalLockWarning)`` or catch it with
    ``warnings.catch_warnings``.

    Examples
    --------
    >>> import warnings
    >>> import numpy as np
    >>> import rotors
    >>> from rotors import quaternion as qt
    >>> q = qt.from_euler("ZYX", [0.3, np.pi / 2, 0.1])   # pitch exactly 90 degrees
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always", rotors.GimbalLockWarning)
    ...     angles = qt.to_euler(q, "ZYX")
    >>> [w.category.__name__ for w in caught]
    ['GimbalLockWarning']
    >>> bool(np.allclose(qt.to_matrix(qt.from_euler("ZYX", angles)), qt.to_matrix(q)))
    True
    """

    __module__ = "rotors"  # its public name: rotors.GimbalLockWarning


def _sequence(seq: str, sizes: tuple[int, ...] = (3,)) -> tuple[tuple[int, ...], bool]:
    """Return the axis indices (0, 1, 2 for x, y, z) of ``seq`` and whether it is intrinsic.

    ``sizes`` are the numbers of letters allowed: three for :func:`to_euler`, one to three for
    :func:`from_euler`.
    """
    # the few valid strings are parsed once (a single call's largest cost)
    cacheable = type(seq) is str  # pragma: no mutate -- a cache: the same result
    if cacheable:
        return _parsed(seq, sizes)
    return _parse(seq, sizes)


def _parse(seq: str, sizes: tuple[int, ...]) -> tuple[tuple[int, ...], bool]:
    ok = (
        isinstance(seq, str) and len(seq) in sizes
        and (seq.islower() or seq.isupper())
        and all(ch in _AXES for ch in seq.lower())
        and all(a != b for a, b in zip(seq, seq[1:]))
    )
    if not ok:
        count = "three letters" if sizes == (3,) else "one to three letters"
        examples = "'xyz', 'ZYX', 'zxz'" if sizes == (3,) else "'xyz', 'ZYX', 'zxz', 'xy', 'Z'"
        raise ValueError(
            f"seq must be {count} from 'xyz' (extrinsic) or 'XYZ' (intrinsic), one case, "
            f"no two consecutive letters equal (such as {examples}), got "
            f"{_checks.describe(seq)}"
        )
    # pragma: no mutate start -- distinct letters: rindex is index
    axes = tuple(_AXES.index(ch) for ch in seq.lower())
    # pragma: no mutate end
    return axes, seq.isupper()


# The caches wrap plain functions, not decorated ones: mutmut mutates only plain functions.
# (An invalid string raises, and is not cached.)
_parsed = functools.lru_cache(maxsize=64)(_parse)


class _Zero:
    """A component known to be zero: adding or multiplying it costs nothing, so the one
    Hamilton product multiplies single-axis quaternions at the cost of their nonzero terms."""

    __array_ufunc__ = None  # numpy arrays and scalars defer to the methods below

    def __mul__(self, other: Any) -> _Zero:
        return self

    __rmul__ = __mul__

    def __add__(self, other: Any) -> Any:
        return other

    __radd__ = __add__

    def __sub__(self, other: Any) -> Any:
        return -other

    def __rsub__(self, other: Any) -> Any:
        return other

    def __neg__(self) -> _Zero:
        return self


_ZERO = _Zero()


def _single_axis(axis: int, half: FloatArray) -> tuple[Any, Any, Any, Any]:
    q: list[Any] = [np.cos(half), _ZERO, _ZERO, _ZERO]
    q[1 + axis] = np.sin(half)
    return q[0], q[1], q[2], q[3]


def from_euler(seq: str, angles: ArrayLike, degrees: bool = False) -> FloatArray:
    r"""Return the unit quaternion (canonical sign) of Euler ``angles`` about the axes of ``seq``.

    ``seq`` is one of scipy's twelve sequences in either case (see the module notes), or one
    or two axes of them (``"z"``, ``"XY"``: scipy's shorter sequences):
    extrinsic ``"abc"`` gives :math:`q = q_c(\gamma)\,q_b(\beta)\,q_a(\alpha)` (first
    :math:`\alpha` about the fixed axis a, then :math:`\beta` about the fixed b, then
    :math:`\gamma` about the fixed c); intrinsic ``"ABC"`` gives
    :math:`q = q_A(\alpha)\,q_B(\beta)\,q_C(\gamma)` (about the body's axes, each turned by
    the rotations before it). Each factor is :math:`[\cos\tfrac{\theta}{2},
    \mathbf{e}\sin\tfrac{\theta}{2}]` for a coordinate axis :math:`\mathbf{e}`, and only the
    nonzero terms of the two Hamilton products are computed. Same convention as
    ``scipy.spatial.transform.Rotation.from_euler(seq, angles)``, whose quaternion is the
    scalar-last ``[x, y, z, s]``.

    Parameters
    ----------
    seq : str
        One to three letters from ``"xyz"`` (extrinsic) or ``"XYZ"`` (intrinsic), no two
        consecutive letters equal: ``"xyz"``, ``"ZYX"``, ``"zxz"``, ``"YXY"``, ``"xy"``,
        ``"z"``, ...
    angles : array_like, shape (..., len(seq))
        In the order of ``seq``; for a single axis also one number (one rotation), as in
        scipy.
    degrees : bool, optional
        Whether ``angles`` are in degrees (default: radians).

    Returns
    -------
    ndarray, shape (..., 4)

    Raises
    ------
    ValueError
        If ``seq`` is not such a string (``"XXY"``, ``"xYz"``, ``"xyzx"``, ``"abc"``), or
        ``angles`` has a trailing axis not of the length of ``seq``, NaN or inf, or is not
        real numbers.

    Notes
    -----
    Accuracy: within 3 ulp (normwise) of the exact product of the three single-axis
    quaternions of the given angles, for all twelve sequences and angles up to :math:`2\pi`;
    tested against mpmath at 50 digits.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> np.round(qt.from_euler("ZYX", [np.pi / 2, 0.0, 0.0]), 6)   # yaw 90 degrees
    array([0.707107, 0.      , 0.      , 0.707107])
    >>> np.round(qt.from_euler("xyz", [np.pi / 2, np.pi / 2, 0.0]), 6)
    array([ 0.5,  0.5,  0.5, -0.5])
    >>> np.round(qt.from_euler("xy", [90.0, 90.0], degrees=True), 6)   # the same, two axes
    array([ 0.5,  0.5,  0.5, -0.5])
    >>> np.round(qt.from_euler("z", [[0.0], [180.0]], degrees=True), 6)   # one axis, twice
    array([[1., 0., 0., 0.],
           [0., 0., 0., 1.]])
    """
    axes, intrinsic = _sequence(seq, (1, 2, 3))
    arr = _checks.numeric(angles, "angles")
    if len(axes) == 1 and arr.ndim == 0:  # one axis: a bare number is one rotation
        arr = arr[None]
    arr = _checks.trailing(arr, len(axes), "angles")
    half = 0.5 * (np.deg2rad(arr) if degrees else arr)
    factors = [_single_axis(a, half[..., n]) for n, a in enumerate(axes)]
    q = factors[0]
    for factor in factors[1:]:  # (over the one to three axes, not over elements)
        # intrinsic q_A q_B q_C from the left; extrinsic q_c (q_b q_a), each new on the left
        q = _hamilton(*q, *factor) if intrinsic else _hamilton(*factor, *q)
    # two turns about different axes have four nonzero components; one keeps three _ZERO
    zero = np.zeros_like(half[..., 0])
    return _checks.canonical_rows(np.stack([zero if c is _ZERO else c for c in q], axis=-1))


def _lock_band(lock_atol: float) -> float:
    """Return ``lock_atol`` as a float, raising ValueError unless it is one number >= 0."""
    # pragma: no mutate start -- a shortcut, same band
    common = type(lock_atol) is float and 0.0 <= lock_atol < math.inf
    # pragma: no mutate end
    if common:  # the common case, at once
        return lock_atol
    band = _checks.finite(lock_atol, "lock_atol")
    if band.ndim != 0 or not band >= 0.0:
        raise ValueError(f"lock_atol must be one number >= 0, got {_checks.describe(lock_atol)}")
    return float(band)


def _wrap(ops: Any, angle: Any) -> Any:
    """Bring angles in [-2 pi, 2 pi] into [-pi, pi]."""
    return ops.where(angle > math.pi, angle - 2.0 * math.pi,
                     ops.where(angle < -math.pi, angle + 2.0 * math.pi, angle))


def to_euler(q: ArrayLike, seq: str, degrees: bool = False,
             lock_atol: float = 1e-7) -> FloatArray:
    r"""Return the Euler angles, in the order of ``seq``, of the rotation(s) of nonzero ``q``.

    The inverse of :func:`from_euler`: ``from_euler(seq, to_euler(q, seq))`` is ``q`` up to
    sign and rounding. The angles come straight from the components of ``q`` by three atan2
    (Bernardes and Viollet, 2022; derived in the module notes), never by an arcsine or an
    arccos of a matrix entry, so they are accurate at every angle. The ranges are scipy's
    (``Rotation.as_euler``): the first and third angles in :math:`[-\pi, \pi]`, the middle one
    in :math:`[0, \pi]` for proper sequences (``"zxz"``) and in :math:`[-\pi/2, \pi/2]` for
    Tait-Bryan ones (``"xyz"``).

    At gimbal lock the middle angle is 0 or :math:`\pi` (proper) or :math:`\pm\pi/2`
    (Tait-Bryan): the first and third axes coincide, and only the sum or the difference of
    the first and third angles is defined. Within ``lock_atol`` rad of it (by default
    :math:`10^{-7}`, the band in which scipy warns) a :class:`~rotors.GimbalLockWarning` is
    issued. The angles returned still reproduce the rotation to rounding: near the lock they
    are the exact (ill-conditioned) split, and where the split can no longer be resolved in
    float64 (the middle angle within about :math:`10^{-15}` of the lock) the third angle is
    set to zero, as scipy does, and the first carries the rest. (scipy zeroes the third angle
    throughout its band of :math:`10^{-7}`, which moves the rotation by up to about
    :math:`10^{-7}`.)

    Parameters
    ----------
    q : array_like, shape (..., 4), nonzero
        Any length: the rotation of :math:`q/|q|`; ``q`` and ``-q`` give the same angles.
    seq : str
        As for :func:`from_euler`, three letters.
    degrees : bool, optional
        Whether to return the angles in degrees (default: radians).
    lock_atol : float, optional
        The width, in radians whatever ``degrees`` says, of the band around a gimbal lock in
        which the warning is issued (default 1e-7); 0 warns only exactly at the lock. It
        changes no angle.

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If ``seq`` is not a valid sequence; if ``q`` is the zero quaternion, has NaN or inf,
        a trailing axis not of length 4, or is not real numbers; if ``lock_atol`` is not one
        number >= 0.

    Warns
    -----
    GimbalLockWarning
        When the middle angle of any element is within ``lock_atol`` of the lock.

    Notes
    -----
    Accuracy: the angles reproduce ``q`` within 8 ulp (normwise) at every rotation, gimbal
    lock included; and every angle is within 2 ulp of :math:`\pi` (an absolute bound,
    :math:`2^{-51}\pi` rad) of the exact angles of the given ``q``, for all twelve sequences,
    down to :math:`10^{-9}` rad from the lock: the four sums :math:`s - q_j, \dots` of a
    Tait-Bryan sequence are exact where they are small (Sterbenz's lemma), so nothing
    amplifies rounding there. Both tested against mpmath at 50 digits (exact angles by
    Newton's method on the definition).

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> q = qt.from_euler("ZYX", [0.3, -0.2, 0.1])
    >>> np.round(qt.to_euler(q, "ZYX"), 12)
    array([ 0.3, -0.2,  0.1])
    >>> q = qt.from_euler("zxz", [10, 20, 30], degrees=True)
    >>> np.round(qt.to_euler(q, "zxz", degrees=True), 9)
    array([10., 20., 30.])
    >>> import warnings, rotors
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     angles = qt.to_euler(qt.from_euler("xyz", [0.3, np.pi / 2, 0.5]), "xyz")
    >>> caught[0].category is rotors.GimbalLockWarning
    True
    >>> np.round(angles, 12) + 0.0   # only 0.3 - 0.5 is defined; the third angle is 0
    array([-0.2       ,  1.57079633,  0.        ])
    >>> q = qt.from_euler("xyz", [0.3, np.pi / 2 - 1e-4, 0.5])   # 1e-4 rad from the lock
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     angles = qt.to_euler(q, "xyz", lock_atol=1e-3)      # a wider band: warns
    >>> [w.category.__name__ for w in caught]
    ['GimbalLockWarning']
    """
    axes, intrinsic = _sequence(seq)
    band = _lock_band(lock_atol)
    arr = _checks.quaternion(q)
    # The angles do not depend on |q|: rows of a normal length are used as they are, the others
    # (zero, tiny, huge) scaled by a power of two first (exact), which names a zero q.
    if arr.ndim == 1:  # one quaternion: the same test on Python numbers
        # pragma: no mutate start -- scaling bound, same bits
        odd = not 2.0**-200 <= sum(c * c for c in arr.tolist()) <= 2.0**200
        # pragma: no mutate end
        if odd:
            arr = _checks.nonzero_quaternion(arr)[0]
    else:
        # pragma: no mutate start -- einsum takes any letter
        length2 = np.einsum("...i,...i->...", arr, arr)
        # pragma: no mutate end
        # pragma: no mutate start -- scaling bound, same bits
        normal = (length2 >= 2.0**-200) & (length2 <= 2.0**200)
        # pragma: no mutate end
        if not normal.all():
            # pragma: no mutate start -- scaling every row: same bits
            arr = np.where(normal[..., None], arr, _checks.nonzero_quaternion(arr)[0])
            # pragma: no mutate end
    rows = _checks.canonical_rows(arr)  # q and -q: the same bits
    shape = rows.shape[:-1]
    # pragma: no mutate start -- any negative size means the rest
    out, _ = _blocks.apply(_cached_angles_formula(axes, intrinsic, band), 4, [rows.reshape(-1, 4)])
    # pragma: no mutate end
    if out[:, 3].any():
        warnings.warn(
            f"gimbal lock in to_euler(q, {seq!r}): the middle angle is within "
            f"{band:g} rad of a value where the first and third axes coincide; "
            "the angles reproduce the rotation, but the first and third are not determined "
            "separately",
            GimbalLockWarning, stacklevel=2,  # pragma: no mutate -- mutmut's trampoline adds frames
        )
    angles = out[:, :3].reshape(shape + (3,))
    return np.rad2deg(angles) if degrees else angles


def _angles_formula(axes: tuple[int, ...], intrinsic: bool, band: float) -> _blocks.Formula:
    """Return the angles of sequence ``axes`` as a formula of the components (s, x, y, z) of a
    canonical quaternion of normal length (see :mod:`rotors._blocks`): the three angles in the
    order of the sequence, and 1.0 where the middle angle is within ``band`` of a lock."""
    ext = axes[::-1] if intrinsic else axes  # the extrinsic sequence of the same rotation
    i, j = ext[0], ext[1]
    k = 3 - i - j
    eps = 1.0 if (j - i) % 3 == 1 else -1.0  # the sign of the permutation (i, j, k)
    proper = ext[2] == i
    # At the lock, give the whole of the defined sum (or difference) to the first angle of the
    # sequence: zero = +1 makes the extrinsic first angle zero, -1 the extrinsic third.
    zero = 1.0 if intrinsic else -1.0

    def formula(*components: Any) -> tuple[Any, ...]:
        ops = _blocks.operations(components[0])  # pragma: no mutate -- one type for all four
        s, qi, qj, qk = (components[n] for n in (0, 1 + i, 1 + j, 1 + k))
        if proper:
            a, b, c, d = s, qi, qj, qk
        else:  # sqrt(2) q_j(pi/2) q: the proper sequence i, j, i
            a, b, c, d = s - qj, qi + eps * qk, qj + s, qk - eps * qi
        outer, inner = _blocks.length(ops, a, b), _blocks.length(ops, c, d)
        middle = 2.0 * ops.atan2(inner, outer)
        total, half_diff = ops.atan2(b, a), ops.atan2(eps * d, c)
        half_diff = ops.where(inner <= _SNAP * outer, zero * total, half_diff)
        total = ops.where(outer <= _SNAP * inner, zero * half_diff, total)
        first, third = _wrap(ops, total - half_diff), _wrap(ops, total + half_diff)
        # pragma: no mutate start -- a flag, read as nonzero
        near = ops.where((middle <= band) | (middle >= math.pi - band), 1.0, 0.0)
        # pragma: no mutate end
        if not proper:
            middle = middle - 0.5 * math.pi
            third = eps * third
        ordered = (third, middle, first) if intrinsic else (first, middle, third)
        # + 0.0 turns a -0.0 angle into 0.0; the middle angle is never -0.0 (2 atan2 of a
        # length is >= 0, and x - pi/2 rounds to +0.0 where it is zero)
        return (ordered[0] + 0.0, ordered[1], ordered[2] + 0.0, near)

    return formula


_cached_angles_formula = functools.lru_cache(maxsize=256)(_angles_formula)
