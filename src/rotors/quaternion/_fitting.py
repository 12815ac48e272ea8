r"""Rotations fitted to data, re-exported by :mod:`rotors.quaternion`: the shortest arc between
two directions, the rotation that best aligns two sets of vectors (Wahba's problem), and the
average of several rotations.

Two of them come down to one 4×4 symmetric matrix :math:`K` whose quadratic form
:math:`q^{\mathsf T} K q` is the quantity to maximise over unit quaternions, so the answer is
the eigenvector of :math:`K`'s largest eigenvalue:

- the mean (Markley, Cheng, Crassidis and Oshman, *Averaging quaternions*, 2007):
  :math:`K = \sum_i w_i\,q_i q_i^{\mathsf T}` of the unit :math:`q_i`. Since
  :math:`(q_i\cdot q)^2 = 1 - \tfrac18\|R(q_i) - R(q)\|_F^2` for unit quaternions, it is the
  rotation nearest to all :math:`R(q_i)` in the summed squared Frobenius (chordal) distance,
  and :math:`q_i q_i^{\mathsf T}` does not change when :math:`q_i \to -q_i`: the mean ignores the
  signs of the samples, as a mean of rotations must.
- Wahba's problem (Davenport's q-method): the rotation :math:`R` minimising
  :math:`\sum_i w_i\|\mathbf{b}_i - R\mathbf{a}_i\|^2` maximises :math:`\operatorname{tr}(R^{\mathsf
  T}B)` with :math:`B = \sum_i w_i\,\mathbf{b}_i\mathbf{a}_i^{\mathsf T}`, and writing :math:`R`
  in the components of :math:`q = [s, \mathbf{u}]` (see
  :func:`~rotors.quaternion.to_matrix`) turns the trace into :math:`q^{\mathsf T}Kq` with

  .. math::

      K = \begin{pmatrix} \sigma & \mathbf{z}^{\mathsf T} \\
                          \mathbf{z} & B + B^{\mathsf T} - \sigma I \end{pmatrix},
      \qquad \sigma = \operatorname{tr} B,\quad
      \mathbf{z} = \sum_i w_i\,\mathbf{a}_i\times\mathbf{b}_i .
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .. import _checks
from .._checks import FloatArray

__all__ = ["mean", "from_two_vectors", "align_vectors"]


def _dominant(K: FloatArray) -> FloatArray:
    """Return the unit eigenvector (canonical sign) of the largest eigenvalue of symmetric ``K``.

    ``numpy.linalg.eigh`` sorts the eigenvalues in ascending order, so it is the last column.
    """
    return _checks.canonical_rows(_checks.unit_rows(np.linalg.eigh(K)[1][..., :, -1]))


def _davenport(B: FloatArray) -> FloatArray:
    r"""Return the symmetric 4×4 :math:`K` with
    :math:`q^{\mathsf T}Kq = \operatorname{tr}(R(q)^{\mathsf T}B)`.

    For unit :math:`q`: :math:`K = \begin{pmatrix}\sigma & \mathbf z^{\mathsf T}\\ \mathbf z &
    B + B^{\mathsf T} - \sigma I\end{pmatrix}` with :math:`\sigma = \operatorname{tr}B` and
    :math:`\mathbf z = (B_{21} - B_{12},\, B_{02} - B_{20},\, B_{10} - B_{01})`, which for
    :math:`B = \sum w_i\mathbf b_i\mathbf a_i^{\mathsf T}` is :math:`\sum w_i\,\mathbf a_i\times
    \mathbf b_i` (Davenport), and for a matrix :math:`B` near a rotation is Bar-Itzhack's matrix.
    """
    sigma = np.trace(B, axis1=-2, axis2=-1)
    K = np.empty(B.shape[:-2] + (4, 4))
    K[..., 0, 0] = sigma
    z = np.stack([B[..., 2, 1] - B[..., 1, 2], B[..., 0, 2] - B[..., 2, 0],
                  B[..., 1, 0] - B[..., 0, 1]], axis=-1)
    K[..., 0, 1:] = z  # pragma: no mutate -- eigh reads the lower triangle only
    K[..., 1:, 0] = z
    K[..., 1:, 1:] = B + np.swapaxes(B, -1, -2) - sigma[..., None, None] * np.eye(3)
    return K


def _weights(weights: ArrayLike | None, shape: tuple[int, ...], name: str) -> FloatArray:
    """Return the finite non-negative ``weights`` broadcast to ``shape`` (ones if None)."""
    if weights is None:
        return np.ones(shape)
    w = _checks.finite(weights, "weights")
    try:
        w = np.broadcast_to(w, shape)
    except ValueError:
        raise ValueError(
            f"weights must have the shape {shape} of the {name} (or broadcast to it), "
            f"got shape {w.shape}"
        ) from None
    if np.any(w < 0.0):
        raise ValueError("weights must not be negative")
    if shape[-1] and not np.all(np.any(w > 0.0, axis=-1)):
        raise ValueError("weights must not all be zero")
    return _tamed(w, (-1,))


def _tamed(x: FloatArray, axes: tuple[int, ...]) -> FloatArray:
    """Return ``x``, or, where the largest absolute entry of a problem (over ``axes``) is
    outside [2**-300, 2**300], that problem's entries scaled by a power of two (exact).

    The weights and the vectors of a fit set its answer only up to a positive factor, but
    their products overflow (weights near 1e308 gave inf, hence a wrong eigenvector) or
    underflow to zero (vectors near 1e-200) outside that range. Problems inside it keep
    their bits."""
    largest = np.max(np.abs(x), axis=axes, keepdims=True)
    # pragma: no mutate start -- a shortcut, same answer
    tame = np.all(((largest >= 2.0**-300) & (largest <= 2.0**300)) | (largest == 0.0))
    # pragma: no mutate end
    if tame:
        return x
    return np.ldexp(x, -np.frexp(largest)[1])  # (a zero problem stays zero)


def mean(q: ArrayLike, weights: ArrayLike | None = None) -> FloatArray:
    r"""Return the (weighted) average rotation of the rotations ``q``, Markley's quaternion mean.

    The unit quaternion :math:`\bar q` maximising :math:`\sum_i w_i\,(q_i\cdot\bar q)^2`: the
    eigenvector of the largest eigenvalue of

    .. math::

        M = \sum_i w_i\,\hat q_i\,\hat q_i^{\mathsf T}, \qquad \hat q_i = q_i / |q_i|,

    which is the rotation nearest to the given ones in the summed squared chordal (Frobenius)
    distance of their matrices. Each :math:`q_i` may have either sign (and any length): the
    mean of :math:`q` and :math:`-q` is :math:`\pm q`, where a component-wise average would give
    zero. The same as ``scipy.spatial.transform.Rotation.mean``. Where the largest eigenvalue
    is not simple (two half-turns about perpendicular axes, say), the mean is not unique and
    one of the maximisers is returned.

    Parameters
    ----------
    q : array_like, shape (..., n, 4), nonzero, n >= 1
        The rotations to average, along the second-to-last axis; any leading axes are
        separate averages.
    weights : array_like, shape (..., n), optional
        Non-negative weights, not all zero (default: equal weights); broadcast against the
        leading axes of ``q``.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions, canonical sign (:math:`s \ge 0`).

    Raises
    ------
    ValueError
        If a ``q`` is the zero quaternion (naming its index), has NaN or inf, a trailing axis
        not of length 4 or no axis of samples, no samples; if ``weights`` does not broadcast
        to the samples' shape, is negative, all zero, NaN or inf.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> q = qt.from_axis_angle([0.0, 0.0, 1.0], [0.2, 0.4])
    >>> np.round(qt.to_rotvec(qt.mean([q[0], -q[1]])), 12) + 0.0   # signs do not matter
    array([0. , 0. , 0.3])
    >>> np.round(qt.to_rotvec(qt.mean(q, weights=[3.0, 1.0])), 3) + 0.0   # (chordal, not 0.25)
    array([0.  , 0.  , 0.25])
    """
    arr = _checks.quaternion(q)
    if arr.ndim < 2 or arr.shape[-2] == 0:
        raise ValueError(f"q must have shape (..., n, 4) with n >= 1 rotations to average, got "
                         f"shape {arr.shape}")
    w = _weights(weights, arr.shape[:-1], "rotations q")
    # q q^T / |q|^2 is the same for q scaled by any power of two: rows whose square would
    # under- or overflow are scaled first (a zero row is refused, by its index)
    n2 = np.einsum("...i,...i->...", arr, arr)  # pragma: no mutate -- einsum letters
    odd = ~((n2 > 2.0**-960) & (n2 < 2.0**960))  # pragma: no mutate -- both paths exact there
    if odd.any():
        _checks.nonzero_quaternion(arr)
        arr = arr.copy()
        arr[odd] = _checks.row_scaled(arr[odd])[0]
        n2[odd] = np.einsum("...i,...i->...", arr[odd], arr[odd])  # pragma: no mutate -- letters
    # sum_i w_i q_i q_i^T / |q_i|^2, the normalisation folded into the weights: one BLAS product
    M = np.swapaxes(arr * (w / n2)[..., None], -1, -2) @ arr
    return _dominant(M)


def _directions(v: ArrayLike, name: str) -> FloatArray:
    """Return the nonzero 3-vectors ``v`` scaled to unit length (by powers of two first)."""
    arr = _checks.vector(v, name)
    return _checks.unit_rows(_checks.nonzero_rows(arr, name, "vector, which has no direction")[0])


def from_two_vectors(a: ArrayLike, b: ArrayLike) -> FloatArray:
    r"""Return the shortest-arc rotation that turns the direction of ``a`` into that of ``b``.

    The turn about :math:`\hat{\mathbf a}\times\hat{\mathbf b}` by the angle between them
    (:math:`\hat{\mathbf a} = \mathbf a/|\mathbf a|`), :math:`\theta`. With
    :math:`\mathbf h = \hat{\mathbf a} + \hat{\mathbf b}` and
    :math:`\mathbf d = \hat{\mathbf a} - \hat{\mathbf b}`, of lengths
    :math:`2\cos\tfrac{\theta}{2}` and :math:`2\sin\tfrac{\theta}{2}`,

    .. math::

        q = \tfrac12\Big[|\mathbf h|,\;
            \frac{\hat{\mathbf a}\times\mathbf h}{|\hat{\mathbf a}\times\mathbf h|}\,
            |\mathbf d|\Big]
          \;\propto\; \big[1 + \hat{\mathbf a}\cdot\hat{\mathbf b},\;
            \hat{\mathbf a}\times\hat{\mathbf b}\big]

    (:math:`\hat{\mathbf a}\times\mathbf h = \hat{\mathbf a}\times\hat{\mathbf b}`).
    The first form keeps its accuracy for nearly opposite vectors, where
    :math:`1 + \hat{\mathbf a}\cdot\hat{\mathbf b}` cancels and a rounding error of
    :math:`\hat{\mathbf b}` along :math:`\hat{\mathbf a}` would leave a tiny turn
    instead of a half-turn.
    For :math:`\mathbf b` exactly opposite to :math:`\mathbf a` every half-turn about an
    axis perpendicular to :math:`\mathbf a` is a shortest arc; the one returned is about
    :math:`\hat{\mathbf a}\times\mathbf e` normalised, where :math:`\mathbf e` is the
    coordinate axis of the smallest component of :math:`|\hat{\mathbf a}|` (the first of
    equal ones), so the answer depends on :math:`\mathbf a` alone. The lengths of ``a`` and
    ``b`` do not matter. The same as scipy's ``Rotation.align_vectors(b, a)`` for one pair
    (note the order: scipy's rotation turns its second argument into its first).

    Parameters
    ----------
    a, b : array_like, shape (..., 3), nonzero
        Leading axes broadcast element-wise.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions, canonical sign; ``rotate(q, a)`` is parallel to ``b``.

    Raises
    ------
    ValueError
        If ``a`` or ``b`` is the zero vector (naming its index), has NaN or inf, a trailing
        axis not of length 3, or leading shapes that do not broadcast.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> q = qt.from_two_vectors([1.0, 0.0, 0.0], [0.0, 2.0, 0.0])   # a quarter-turn about z
    >>> np.round(q, 6)
    array([0.707107, 0.      , 0.      , 0.707107])
    >>> qt.from_two_vectors([1.0, 0.0, 0.0], [-1.0, 0.0, 0.0])   # opposite: about x × y = z
    array([0., 0., 0., 1.])
    """
    ua = _directions(a, "a")
    ub = _directions(b, "b")
    shape = _checks.batch_shape(ua.shape[:-1], ub.shape[:-1], names="a and b")
    ua = np.broadcast_to(ua, shape + (3,))
    h, d = ua + ub, ua - ub  # |h| = 2 cos(theta / 2), |d| = 2 sin(theta / 2)
    cross = np.cross(ua, h)  # = a x b, without the cancellation of a x b near b = -a
    length = _checks.lengths(cross)
    # pragma: no mutate start -- zero cross, any divisor
    axis = cross / np.where(length > 0.0, length, 1.0)[..., None]
    # pragma: no mutate end
    # No axis: b along a (a turn by 0, or by a rounding error), or exactly opposite to it.
    # pragma: no mutate start -- |h| and |d| never equal
    opposite = (length == 0.0) & (_checks.lengths(h) < _checks.lengths(d))
    # pragma: no mutate end
    if opposite.any():
        side = ua[opposite]
        e = np.zeros_like(side)
        # pragma: no mutate start -- 2-D; e normalised after
        e[np.arange(len(side)), np.argmin(np.abs(side), axis=-1)] = 1.0
        # pragma: no mutate end
        axis[opposite] = _checks.unit_rows(np.cross(side, e))
    q = np.concatenate([_checks.lengths(h)[..., None], axis * _checks.lengths(d)[..., None]],
                       axis=-1)
    return _checks.canonical_rows(_checks.unit_rows(q))


def align_vectors(a: ArrayLike, b: ArrayLike, weights: ArrayLike | None = None) -> FloatArray:
    r"""Return the rotation that best turns the vectors ``a`` into the vectors ``b`` (Wahba).

    The unit quaternion :math:`q` whose rotation :math:`R` minimises

    .. math::

        L(R) = \tfrac12\sum_i w_i\,\|\mathbf b_i - R\,\mathbf a_i\|^2,

    found by Davenport's q-method: the eigenvector of the largest eigenvalue of

    .. math::

        K &= \begin{pmatrix} \sigma & \mathbf z^{\mathsf T} \\
                             \mathbf z & B + B^{\mathsf T} - \sigma I \end{pmatrix}, \\
        B &= \sum_i w_i\,\mathbf b_i\mathbf a_i^{\mathsf T},\quad \sigma = \operatorname{tr}B,
        \quad \mathbf z = \sum_i w_i\,\mathbf a_i\times\mathbf b_i

    (see the module notes). The vectors' lengths act as weights, as in scipy; normalise them
    first to weigh directions alike. With a single pair the rotation is not unique (any
    further turn about ``b`` fits as well) and the shortest arc of
    :func:`from_two_vectors` is returned. The rotation maps ``a`` to ``b``, so
    ``align_vectors(a, b)`` is scipy's ``Rotation.align_vectors(b, a)``, whose rotation turns
    its *second* argument into its first. Where the largest eigenvalue of :math:`K` is not
    simple (all vectors parallel, for instance), the best rotation is not unique and one of
    them is returned.

    Parameters
    ----------
    a, b : array_like, shape (..., n, 3), n >= 1
        Corresponding vectors along the second-to-last axis (``b_i`` is ``a_i`` observed after
        the rotation); the leading axes broadcast, one problem each.
    weights : array_like, shape (..., n), optional
        Non-negative weights, not all zero (default: equal weights).

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions, canonical sign.

    Raises
    ------
    ValueError
        On NaN or inf, a trailing axis not of length 3, no axis of pairs or no pairs, shapes
        of ``a`` and ``b`` that do not broadcast; on ``weights`` that do not broadcast to the
        pairs, are negative or all zero; with a single pair, on a zero vector.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> q = qt.from_axis_angle([1.0, 2.0, 2.0], 2.5)
    >>> a = np.eye(3)
    >>> b = qt.rotate(q, a)
    >>> bool(qt.same_rotation(qt.align_vectors(a, b), q))
    True
    """
    va = _checks.vector(a, "a")
    vb = _checks.vector(b, "b")
    for v, name in ((va, "a"), (vb, "b")):
        if v.ndim < 2 or v.shape[-2] == 0:
            raise ValueError(f"{name} must have shape (..., n, 3) with n >= 1 pairs of vectors, "
                             f"got shape {v.shape}")
    shape = _checks.batch_shape(va.shape[:-1], vb.shape[:-1], names="a and b")
    w = _weights(weights, shape, "pairs a, b")
    if shape[-1] == 1:
        return from_two_vectors(va[..., 0, :], vb[..., 0, :])
    va, vb = _tamed(va, (-2, -1)), _tamed(vb, (-2, -1))  # (the lengths act as weights)
    B = np.swapaxes(vb * w[..., None], -1, -2) @ va  # sum_i w_i b_i a_i^T, one BLAS product
    return _dominant(_davenport(B))
