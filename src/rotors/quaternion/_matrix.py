r"""From a rotation matrix back to a quaternion (chapters 6 and 7), re-exported by
:mod:`rotors.quaternion`.

The matrix of a unit quaternion :math:`q = [s, x, y, z]` (see
:func:`~rotors.quaternion.to_matrix`) holds the ten products :math:`4q_iq_j` in sums and
differences of its entries: with :math:`t = R_{00} + R_{11} + R_{22}`,

.. math::

    4\,q q^{\mathsf T} = \begin{pmatrix}
        1 + t & R_{21} - R_{12} & R_{02} - R_{20} & R_{10} - R_{01} \\
        R_{21} - R_{12} & 1 + 2R_{00} - t & R_{01} + R_{10} & R_{02} + R_{20} \\
        R_{02} - R_{20} & R_{01} + R_{10} & 1 + 2R_{11} - t & R_{12} + R_{21} \\
        R_{10} - R_{01} & R_{02} + R_{20} & R_{12} + R_{21} & 1 + 2R_{22} - t
    \end{pmatrix}.

Any row of it is :math:`4q_i\,q`, so any row divided by its length is :math:`\pm q`; the row
with the largest diagonal entry (Shepperd's choice, the largest of :math:`t, R_{00}, R_{11},
R_{22}`) has :math:`4q_i^2 \ge 1`, so that no rotation ever divides by a small number.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .. import _blocks, _checks
from .._checks import FloatArray
from ._fitting import _davenport, _dominant

__all__ = ["from_matrix", "gram_schmidt", "nearest_rotation"]


def _require_positive_det(entries: FloatArray | tuple[FloatArray, ...],
                          shape: tuple[int, ...]) -> None:
    """Raise ValueError naming the first matrix (flat row-major ``entries``) with det <= 0."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = entries
    det = (r00 * (r11 * r22 - r12 * r21) - r01 * (r10 * r22 - r12 * r20)
           + r02 * (r10 * r21 - r11 * r20))
    if np.any(det <= 0.0):
        raise ValueError(f"{_checks.element('R', (det <= 0.0).reshape(shape))} is not a "
                         "rotation: det(R) <= 0 (a reflection or a singular matrix)")


def from_matrix(R: ArrayLike, atol: float = 1e-6, orthonormalize: bool = False) -> FloatArray:
    r"""Return the unit quaternion (canonical sign, :math:`s \ge 0`) of rotation matrix (matrices)
    ``R``.

    ``R`` acts on column vectors, as the matrix of :func:`~rotors.quaternion.to_matrix`, so
    ``from_matrix(to_matrix(q))`` is ``q`` up to sign. With :math:`t = R_{00} + R_{11} + R_{22}`,
    the entries of :math:`R` give the symmetric matrix

    .. math::

        4\,q q^{\mathsf T} = \begin{pmatrix}
            1 + t & R_{21} - R_{12} & R_{02} - R_{20} & R_{10} - R_{01} \\
            R_{21} - R_{12} & 1 + 2R_{00} - t & R_{01} + R_{10} & R_{02} + R_{20} \\
            R_{02} - R_{20} & R_{01} + R_{10} & 1 + 2R_{11} - t & R_{12} + R_{21} \\
            R_{10} - R_{01} & R_{02} + R_{20} & R_{12} + R_{21} & 1 + 2R_{22} - t
        \end{pmatrix},

    and its row :math:`i` with the largest diagonal entry
    :math:`4q_i^2` (Shepperd's choice: the largest of the trace and the three diagonal entries
    of ``R``) is divided by its length:

    .. math::

        q = \pm\frac{(4 q_i q_s,\, 4 q_i q_x,\, 4 q_i q_y,\, 4 q_i q_z)}
                   {|(4 q_i q_s,\, 4 q_i q_x,\, 4 q_i q_y,\, 4 q_i q_z)|},
        \qquad 4q_i^2 \ge 1,

    so no division is by a small number, for every rotation including half-turns.

    ``R`` must be a rotation: orthonormal within ``atol``, the largest entry of
    :math:`|R^{\mathsf T}R - I|` at most ``atol`` (default :math:`10^{-6}`: a rotation printed
    to seven significant digits passes, a matrix :math:`10^{-4}` from orthonormal does not),
    and :math:`\det R > 0`. A matrix within the tolerance is not orthogonalised first; its
    quaternion is the chosen row normalised to unit length, the rotation of a matrix at most
    about the tolerance away from ``R`` (exactly ``R`` when ``R`` is a rotation). A matrix
    further off is refused, never silently repaired, unless ``orthonormalize=True`` asks for
    the quaternion of the rotation nearest to ``R`` in the Frobenius norm (the orthogonal
    polar factor of ``R``, :func:`nearest_rotation`): by Bar-Itzhack's method, the
    eigenvector of the largest eigenvalue of the symmetric

    .. math::

        K = \begin{pmatrix} t & \mathbf z^{\mathsf T} \\
                            \mathbf z & R + R^{\mathsf T} - t I \end{pmatrix},\qquad
        \mathbf z = (R_{21} - R_{12},\; R_{02} - R_{20},\; R_{10} - R_{01}),

    whose quadratic form :math:`q^{\mathsf T}Kq` is :math:`\operatorname{tr}(R(q)^{\mathsf T}R)`
    for unit :math:`q`; maximising it minimises :math:`\|R(q) - R\|_F`. (For a rotation,
    :math:`K = 4qq^{\mathsf T} - I` up to the factor: the same answer as the row above.)

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices acting on column vectors.
    atol : float, optional
        The largest entry of :math:`|R^{\mathsf T}R - I|` accepted (without
        ``orthonormalize``); a finite number >= 0.
    orthonormalize : bool, optional
        Return the quaternion of the rotation nearest to each ``R`` (any ``R`` with
        :math:`\det R > 0`) instead of refusing one beyond ``atol``.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions, scalar first, canonical sign.

    Raises
    ------
    ValueError
        If ``R`` has a shape other than (..., 3, 3), NaN or inf, or input that is not real
        numbers; without ``orthonormalize``, if :math:`R^{\mathsf T}R` differs from the
        identity by more than ``atol`` (the message names the matrix and the deviation); if
        :math:`\det R \le 0` (a reflection, or a singular matrix), even with
        ``orthonormalize``; if ``atol`` is not one finite number >= 0.

    Notes
    -----
    Accuracy: within 4 ulp (normwise) of the exact quaternion of the rotation matrix that the
    given float matrix rounds, for every rotation, including half-turns and matrices from
    long chains of products; tested against the dominant eigenvector of the 4×4 matrix of
    Bar-Itzhack's method at 50 digits (mpmath).

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> qt.from_matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])   # a quarter-turn about z
    array([0.70710678, 0.        , 0.        , 0.70710678])
    >>> qt.from_matrix(np.diag([-1.0, -1.0, 1.0]))           # a half-turn about z
    array([0., 0., 0., 1.])
    >>> qt.from_matrix(np.diag([1.0, 1.0, -1.0]))
    Traceback (most recent call last):
    ...
    ValueError: R is not a rotation: det(R) <= 0 (a reflection or a singular matrix)
    >>> M = [[1.0, -0.1, 0.0], [0.1, 1.0, 0.0], [0.0, 0.0, 1.0]]   # 0.1 rad about z, not unit
    >>> qt.from_matrix(M)
    Traceback (most recent call last):
    ...
    ValueError: R is not a rotation: R^T R differs from the identity by 0.01 (atol 1e-06);
    pass a larger atol, or orthonormalize=True for the nearest rotation
    >>> np.round(qt.to_rotvec(qt.from_matrix(M, orthonormalize=True)), 12) + 0.0
    array([0.        , 0.        , 0.09966865])
    """
    arr = _checks.numeric(R, "R")
    if arr.ndim < 2 or arr.shape[-2:] != (3, 3):
        raise ValueError(f"R must have shape (..., 3, 3), got shape {arr.shape}")
    _checks.require_finite(arr, "R", 2)
    tol = _checks.finite(atol, "atol")
    if tol.ndim != 0 or not tol >= 0.0:
        raise ValueError(f"atol must be one number >= 0, got {_checks.describe(atol)}")
    shape = arr.shape[:-2]
    if orthonormalize:
        # each matrix scaled by a power of two (exact) so that its determinant neither
        # overflows nor underflows: the nearest rotation does not depend on the scale
        mantissa, _ = _checks.row_scaled(arr.reshape(-1, 9))  # pragma: no mutate -- -2 is -1
        _require_positive_det(mantissa.T, shape)
        return _dominant(_davenport(mantissa.reshape(shape + (3, 3))))
    # pragma: no mutate start -- any negative size means the rest
    out, _ = _blocks.apply(_quaternion_of_matrix, 6, [arr.reshape(-1, 9)])
    # pragma: no mutate end
    deviation, det = out[:, 4], out[:, 5]
    if not np.all(deviation <= tol):
        bad = ~(deviation <= tol)
        worst = float(deviation[np.argmax(bad)])
        raise ValueError(
            f"{_checks.element('R', bad.reshape(shape))} is not a rotation: R^T R differs from "
            f"the identity by {worst:.2g} (atol {float(tol):g}); pass a larger atol, or "
            "orthonormalize=True for the nearest rotation"
        )
    if np.any(det <= 0.0):
        raise ValueError(f"{_checks.element('R', (det <= 0.0).reshape(shape))} is not a "
                         "rotation: det(R) <= 0 (a reflection or a singular matrix)")
    return _checks.canonical_rows(out[:, :4].reshape(shape + (4,)))


def _quaternion_of_matrix(r00: Any, r01: Any, r02: Any, r10: Any, r11: Any, r12: Any,
                          r20: Any, r21: Any, r22: Any) -> tuple[Any, ...]:
    r"""Shepperd's row of :math:`4qq^{\mathsf T}` normalised (:math:`\pm q`), the largest
    entry of :math:`|R^{\mathsf T}R - I|` and :math:`\det R`, as a formula of the entries
    (see :mod:`rotors._blocks`)."""
    ops = _blocks.operations(r00)  # pragma: no mutate -- numpy's (for None) take numbers too
    # Orthonormal columns: the six distinct entries of R^T R - I.
    deviation = abs(r00 * r00 + r10 * r10 + r20 * r20 - 1.0)
    for entry in (r01 * r01 + r11 * r11 + r21 * r21 - 1.0, r02 * r02 + r12 * r12 + r22 * r22 - 1.0,
                  r00 * r01 + r10 * r11 + r20 * r21, r00 * r02 + r10 * r12 + r20 * r22,
                  r01 * r02 + r11 * r12 + r21 * r22):
        # pragma: no mutate start -- the largest either way
        deviation = ops.where(abs(entry) > deviation, abs(entry), deviation)
        # pragma: no mutate end
    det = (r00 * (r11 * r22 - r12 * r21) - r01 * (r10 * r22 - r12 * r20)
           + r02 * (r10 * r21 - r11 * r20))
    trace = r00 + r11 + r22
    a, b, c = r21 - r12, r02 - r20, r10 - r01
    d, e, f = r01 + r10, r02 + r20, r12 + r21
    d0, d1 = 1.0 + trace, 1.0 + 2.0 * r00 - trace
    d2, d3 = 1.0 + 2.0 * r11 - trace, 1.0 + 2.0 * r22 - trace
    # Shepperd's row, the first of the largest diagonal entries (as np.argmax would choose)
    # pragma: no mutate start -- ties: equally accurate
    first = (d0 >= d1) & (d0 >= d2) & (d0 >= d3)
    second = (d1 >= d2) & (d1 >= d3)
    third = d2 >= d3
    # pragma: no mutate end
    # Column j of the chosen row: entry (row, j) of the symmetric 4 q q^T.
    row = [ops.where(first, c0, ops.where(second, c1, ops.where(third, c2, c3)))
           for c0, c1, c2, c3 in ((d0, a, b, c), (a, d1, d, e), (b, d, d2, f), (c, e, f, d3))]
    length = ops.sqrt(row[0] * row[0] + row[1] * row[1] + row[2] * row[2] + row[3] * row[3])
    return (row[0] / length, row[1] / length, row[2] / length, row[3] / length, deviation, det)


def gram_schmidt(R: ArrayLike) -> FloatArray:
    r"""Re-orthonormalise the columns of each matrix by Gram-Schmidt, in order.

    The first column is normalised, the second made orthogonal to it and normalised, and the
    third is their cross product (so the determinant is :math:`+1`): 18 multiplications, 12
    additions, 6 divisions and 2 square roots, cheap, but the first column is kept and the
    others bend to it.

    Raises
    ------
    ValueError
        On NaN or inf in ``R``, or a shape that is not (..., 3, 3).
        Also if a first column is zero or the first two columns are parallel.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> M = np.array([[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 2.0]])
    >>> np.round(qt.gram_schmidt(M), 12) + 0.0
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    M = _checks.matrices(R)
    # each matrix scaled by a power of two (exact, the same columns' directions), so that the
    # column lengths neither overflow (entries near 1e308 gave zero columns) nor underflow
    M = _checks.row_scaled(M.reshape(-1, 9))[0].reshape(M.shape)  # pragma: no mutate -- -2 is -1
    a, b = M[..., :, 0], M[..., :, 1]
    na = np.linalg.norm(a, axis=-1, keepdims=True)
    if not np.all(na > 0.0):
        raise ValueError("R has a zero first column: Gram-Schmidt cannot start")
    e1 = a / na
    b = b - np.sum(e1 * b, axis=-1, keepdims=True) * e1
    nb = np.linalg.norm(b, axis=-1, keepdims=True)
    if not np.all(nb > 0.0):
        raise ValueError("R's first two columns are parallel: Gram-Schmidt cannot go on")
    e2 = b / nb
    return np.stack([e1, e2, np.cross(e1, e2)], axis=-1)


def nearest_rotation(R: ArrayLike) -> FloatArray:
    r"""Return the rotation nearest to each matrix in the Frobenius norm, from its SVD.

    With :math:`M = U\Sigma V^{\mathsf T}` the answer is :math:`U D V^{\mathsf T}`,
    :math:`D = \operatorname{diag}(1, 1, \det UV^{\mathsf T})`; for a matrix close to a rotation
    this is the orthogonal factor of its polar decomposition. The answer is unique unless the
    two smallest singular values are equal with :math:`\det M \le 0`, or :math:`M` has rank
    below 2 (the zero matrix is equally far from every rotation): there one of the nearest
    rotations is returned, without a warning.

    Raises
    ------
    ValueError
        On NaN or inf in ``R``, or a shape that is not (..., 3, 3).

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> np.round(qt.nearest_rotation(np.diag([1.0, 2.0, 3.0])), 12) + 0.0
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    U, _, Vt = np.linalg.svd(_checks.matrices(R))
    d = np.sign(np.linalg.det(U @ Vt))
    # pragma: no mutate start -- dividing by +-1 is multiplying by it
    return (U * np.stack([np.ones_like(d), np.ones_like(d), d], axis=-1)[..., None, :]) @ Vt
    # pragma: no mutate end
