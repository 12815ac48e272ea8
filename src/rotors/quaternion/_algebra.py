"""The algebra of chapters 3-7: the Hamilton product, conjugate, norm and inverse, the sandwich
rotation q v q^-1, its matrix, and axis-angle. Re-exported by :mod:`rotors.quaternion`."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .. import _blocks, _checks
from .._checks import FloatArray

__all__ = [
    "mul", "conj", "norm", "normalize", "inverse", "pure", "rotate", "to_matrix",
    "from_axis_angle", "to_axis_angle", "canonical",
]


def _hamilton(s1: Any, x1: Any, y1: Any, z1: Any,
              s2: Any, x2: Any, y2: Any, z2: Any) -> tuple[Any, Any, Any, Any]:
    """The Hamilton product [s1, u1][s2, u2], in the form chapter 3 derives.

    [s1 s2 - u1 . u2, s1 u2 + s2 u1 + u1 x u2]: 16 multiplications and 12 additions on
    components of any kind that has + - * (floats, numpy arrays, longdouble, Decimal).
    """
    return (s1 * s2 - (x1 * x2 + y1 * y2 + z1 * z2),
            s1 * x2 + s2 * x1 + (y1 * z2 - z1 * y2),
            s1 * y2 + s2 * y1 + (z1 * x2 - x1 * z2),
            s1 * z2 + s2 * z1 + (x1 * y2 - y1 * x2))


def _conjugate(s: Any, x: Any, y: Any, z: Any) -> tuple[Any, Any, Any, Any]:
    """The conjugate [s, -u]; + 0.0 and 0.0 - x leave no negative zeros."""
    return s + 0.0, 0.0 - x, 0.0 - y, 0.0 - z


def mul(p: ArrayLike, q: ArrayLike) -> FloatArray:
    r"""Return the Hamilton product :math:`pq`.

    .. math::

        [s_1, \mathbf{u}_1][s_2, \mathbf{u}_2] = [s_1 s_2 - \mathbf{u}_1\cdot\mathbf{u}_2,\;
        s_1\mathbf{u}_2 + s_2\mathbf{u}_1 + \mathbf{u}_1\times\mathbf{u}_2]

    The product is not commutative: :math:`pq \ne qp` in general.

    Parameters
    ----------
    p, q : array_like, shape (..., 4)
        Scalar-first quaternions; leading axes broadcast element-wise.

    Returns
    -------
    ndarray, shape (..., 4)

    Raises
    ------
    ValueError
        On NaN or inf, a trailing axis not of length 4, leading shapes that do not broadcast, or
        a product too large for float64.

    Examples
    --------
    >>> from rotors import quaternion as qt
    >>> i, j = [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]
    >>> qt.mul(i, j)   # ij = k
    array([0., 0., 0., 1.])
    >>> qt.mul(j, i)   # ji = -k
    array([ 0.,  0.,  0., -1.])
    """
    # pragma: no mutate start -- either check names a true fault
    left = _checks.quaternion(p, "p", check_finite=False)
    # pragma: no mutate end
    # pragma: no mutate start -- default name; either check is true
    right = _checks.quaternion(q, "q", check_finite=False)
    # pragma: no mutate end
    shape, rows = _blocks.broadcast_rows((left, right), "p and q")
    out, finite = _blocks.apply(_hamilton, 4, rows)
    # every entry of p and q enters every component
    if not (finite or np.isfinite(out).all()):  # pragma: no mutate -- finite entries pass checks
        _checks.require_finite(left, "p", 1)
        _checks.require_finite(right, "q", 1)
        _checks.finite_result(out, "the product")
    return out.reshape(shape + (4,))


def conj(q: ArrayLike) -> FloatArray:
    r"""Return the conjugate :math:`q^* = [s, -\mathbf{u}]`.

    Raises
    ------
    ValueError
        On NaN or inf, a trailing axis not of length 4, or input that is not real numbers.

    Examples
    --------
    >>> from rotors import quaternion as qt
    >>> qt.conj([1.0, 2.0, 3.0, 4.0])
    array([ 1., -2., -3., -4.])
    """
    shape, rows = _blocks.broadcast_rows((_checks.quaternion(q),))
    return _blocks.apply(_conjugate, 4, rows)[0].reshape(shape + (4,))


def norm(q: ArrayLike) -> FloatArray:
    r"""Return the norm :math:`|q| = \sqrt{s^2 + x^2 + y^2 + z^2}` (shape (...)), without overflow.

    The zero quaternion has norm 0. Squares that would under- or overflow are taken of the
    row scaled by a power of two, so every finite ``q`` whose norm is a float64 gets it.

    Raises
    ------
    ValueError
        On NaN or inf, a trailing axis not of length 4, input that is not real numbers, or a
        norm beyond float64 (components near 1e308).

    Examples
    --------
    >>> from rotors import quaternion as qt
    >>> float(qt.norm([1.0, 1.0, 1.0, 1.0]))
    2.0
    """
    return _checks.finite_result(_checks.lengths(_checks.quaternion(q)), "the norm")[()]


def normalize(q: ArrayLike) -> FloatArray:
    r"""Return the unit quaternion :math:`q / |q|`.

    Raises
    ------
    ValueError
        On a zero quaternion (it has no direction), NaN or inf, or a wrong trailing shape.

    Examples
    --------
    >>> from rotors import quaternion as qt
    >>> qt.normalize([0.0, 0.0, 3.0, 4.0])
    array([0. , 0. , 0.6, 0.8])
    """
    arr = _checks.quaternion(q)
    norm2 = _normal_norm2(arr)  # pragma: no mutate -- a shortcut: the bits of the scaled rows
    if norm2 is None:  # a zero, tiny or huge row: all rows scaled by powers of two first
        return _checks.unit_rows(_checks.nonzero_quaternion(arr)[0])
    return arr / np.sqrt(norm2)[..., None]  # (the bits of the scaled rows: the scale is exact)


def _normal_norm2(arr: FloatArray) -> FloatArray | None:
    """Return :math:`|q|^2` of each row of finite ``arr``, or None unless every one lies in
    [2**-960, 2**960], where neither the squares nor quotients by them lose a bit to the
    float range: there a formula on ``arr`` gives the bits of the same formula on rows scaled
    by a power of two, which every other row needs."""
    # pragma: no mutate start -- einsum takes any letter
    norm2 = np.einsum("...i,...i->...", arr, arr)
    # pragma: no mutate end
    # pragma: no mutate start -- a shortcut, same bits
    return norm2 if ((norm2 >= 2.0**-960) & (norm2 <= 2.0**960)).all() else None
    # pragma: no mutate end


#: The signs of the conjugate [s, -u]; adding 0.0 after them leaves no negative zero.
_CONJUGATE = np.array([1.0, -1.0, -1.0, -1.0])


def inverse(q: ArrayLike) -> FloatArray:
    r"""Return the inverse :math:`q^{-1} = q^* / |q|^2`; for a unit quaternion it is :math:`q^*`.

    Raises
    ------
    ValueError
        On a zero quaternion, NaN or inf, or a wrong trailing shape.

    Examples
    --------
    >>> from rotors import quaternion as qt
    >>> qt.inverse([0.0, 0.0, 2.0, 0.0])
    array([ 0. ,  0. , -0.5,  0. ])
    """
    arr = _checks.quaternion(q)
    # pragma: no mutate start -- a shortcut, same bits
    norm2 = _normal_norm2(arr)
    if norm2 is not None:  # q* / |q|^2 directly
        return (arr * _CONJUGATE + 0.0) / norm2[..., None]
    # pragma: no mutate end
    mantissa, exponent = _checks.nonzero_quaternion(arr)
    # pragma: no mutate start -- einsum takes any letter
    norm2 = np.einsum("...i,...i->...", mantissa, mantissa)
    # pragma: no mutate end
    with np.errstate(over="ignore"):
        inv = np.ldexp(conj(mantissa) / norm2[..., None], -exponent[..., None])
    return _checks.finite_result(inv, "the inverse")


def pure(v: ArrayLike) -> FloatArray:
    r"""Return the pure quaternion :math:`[0, \mathbf{v}]` of 3-vector(s) ``v``.

    Raises
    ------
    ValueError
        On NaN or inf, a trailing axis not of length 3, or input that is not real numbers.

    Examples
    --------
    >>> from rotors import quaternion as qt
    >>> qt.pure([1.0, 2.0, 3.0])
    array([0., 1., 2., 3.])
    """
    vec = _checks.vector(v)
    return np.concatenate([np.zeros(vec.shape[:-1] + (1,)), vec], axis=-1)


#: The formulas run on q as given only while |q|^2 lies in this range, so that their largest
#: intermediate products stay within a factor 2**16 of |v| (of 1, for the matrix); the rows of
#: any other q are first scaled by a power of two.
_SAFE_NORM2 = (2.0**-16, 2.0**16)


def _guarded(norm2: Any) -> Any:
    """Return ``norm2`` inside the safe range, else 0 or NaN: the caller's division then gives inf
    or NaN.

    An array whose entries all lie inside is returned as it is after two reductions, cheaper
    than the four element-wise operations that mark the entries outside.
    """
    low, high = _SAFE_NORM2
    # pragma: no mutate start -- tuning: equal accuracy at the edge
    inside = not isinstance(norm2, float) and low < norm2.min() and norm2.max() < high
    # pragma: no mutate end
    if inside:
        return norm2
    # pragma: no mutate start -- tuning: equal accuracy at the edge
    return norm2 * ((norm2 > low) * (norm2 < high))
    # pragma: no mutate end


def _evaluate(formula: _blocks.Formula, width: int, q: FloatArray, v: FloatArray | None = None,
              kernel: _Kernel | None = None) -> FloatArray:
    """Apply a rotation formula to rows of ``q`` (and ``v``), rescaling only the rows that need it.

    ``formula`` must not depend on the scale of ``q`` and be linear in ``v``. Its division by
    :func:`_guarded` :math:`|q|^2` makes a row's result non-finite wherever |q| is zero or far
    from 1, and a NaN or inf in the inputs does the same, so one check of the result replaces
    checks of the inputs. Only the rows that fail are looked at again: a non-finite input or a
    zero quaternion is reported, the others are recomputed with ``q`` and ``v`` scaled by powers
    of two (exact: the same rotation), and a result still beyond float64 is reported as such.
    A batch of more than one row goes through ``kernel``, the same formula written into
    preallocated arrays (see :func:`_kernel_rows`), when there is one (only :func:`to_matrix`).
    """
    others = [] if v is None else [v]
    if kernel is not None and q.shape[0] > 1:  # pragma: no mutate -- the kernel: the formula's bits
        out, finite = _kernel_rows(kernel, width, [q, *others])
    else:
        out, finite = _blocks.apply(formula, width, [q, *others])
    if finite or np.isfinite(out).all():  # the common case: checked block by block, in cache
        return out
    with np.errstate(all="ignore"):  # row sums by BLAS: non-finite where a row is (or is huge)
        bad = ~np.isfinite(out @ np.ones(width))
    q_mantissa, _ = _checks.nonzero_quaternion(q[bad])  # names a NaN, an inf or a zero q
    if v is None:
        again = _blocks.apply(formula, width, [q_mantissa])[0]
    else:
        # pragma: no mutate start -- _named names it again, by index
        v_mantissa, v_exponent = _checks.row_scaled(_checks.require_finite(v[bad], "v"))
        # pragma: no mutate end
        with np.errstate(over="ignore"):  # an overflow is reported just below
            again = np.ldexp(_blocks.apply(formula, width, [q_mantissa, v_mantissa])[0],
                             v_exponent[:, None])
    out[bad] = _checks.finite_result(again, "the result")
    return out


def _named(q: FloatArray, evaluate: Callable[[], FloatArray],
           v: FloatArray | None = None) -> FloatArray:
    """Return ``evaluate()``; where it refuses a row of the flattened ``q`` (or ``v``), name the
    fault by its index in ``q`` (or ``v``) as given (``q[3] is the zero quaternion``), not in
    the flattened rows."""
    try:
        return evaluate()
    except ValueError:
        _checks.nonzero_quaternion(q)  # a NaN, an inf or a zero quaternion of q, by its index
        if v is not None:
            _checks.require_finite(v, "v", 1)
        raise  # the fault was elsewhere (an overflow): as reported


#: A formula written into preallocated arrays: ``kernel(out, scratch, *columns)`` writes the
#: output columns into the rows of ``out`` and returns True when the result is finite for
#: certain (so that its check can be skipped), False when it must be looked at.
_Kernel = Callable[..., bool]

#: Scratch rows a kernel may use.
_SCRATCH = 8


def _kernel_rows(kernel: _Kernel, width: int, rows: list[FloatArray]) -> tuple[FloatArray, bool]:
    """Return what :func:`rotors._blocks.apply` returns, computed by ``kernel`` block by block.

    The kernel writes through ``out=`` arguments, into a few scratch rows reused for every
    block (no temporary arrays), and assembles the block in one contiguous buffer, copied once
    into the C-ordered (n, width) result. The block's sum is then taken while it is in cache
    (finite only if every entry is), unless the kernel has shown the result finite already.
    """
    n = rows[0].shape[0]
    size = min(n, _blocks.BLOCK_ROWS)
    out = np.empty((n, width))
    buffer = np.empty((width, size))
    scratch = np.empty((_SCRATCH, size))
    finite = True
    with np.errstate(all="ignore"):
        for start in range(0, n, size):
            block = out[start:start + size]
            k = block.shape[0]
            columns = [c for r in rows for c in r[start:start + size].T]
            certain = kernel(buffer[:, :k], scratch[:, :k], *columns)
            block[...] = buffer[:, :k].T
            finite = finite and (certain or math.isfinite(np.add.reduce(block, axis=None)))
    return out, finite


def _rotated(s: Any, x: Any, y: Any, z: Any, a: Any, b: Any, c: Any) -> tuple[Any, Any, Any]:
    # The sandwich q v q^-1 written out for any nonzero q = [s, u]:
    # v' = ((s^2 - u.u) v + 2 (u.v) u + 2 s (u x v)) / |q|^2, the form that rounds least.
    ss = s * s
    uu = x * x + y * y + z * z
    norm2 = _guarded(ss + uu)
    p = ss - uu
    d = 2.0 * (x * a + y * b + z * c)
    t = 2.0 * s
    wx = y * c - z * b
    wy = z * a - x * c
    wz = x * b - y * a
    return ((p * a + d * x + t * wx) / norm2,
            (p * b + d * y + t * wy) / norm2,
            (p * c + d * z + t * wz) / norm2)


#: Vectors per block of the finiteness check of :func:`_matrix_times` (the product itself is one
#: BLAS call, which OpenBLAS runs on both cores beyond 65536 * 4 multiply-adds: in wall time on
#: a quiet machine the bare product of 10^6 vectors took 2.4 ms; rotate, in single-threaded
#: blocks, 6.9 ms).
_PRODUCT_COLUMNS = 16384


def _matrix_times(matrix: FloatArray, rows: FloatArray) -> FloatArray | None:
    r"""Return :math:`R\,v^{\mathsf T}` (shape (3, n)) for the (n, 3) ``rows``, or None if not all
    finite.

    One BLAS product with the long axis last (twice as fast as ``rows @ R.T``), then each
    block of columns checked by one sum, finite only if every entry is (a NaN or an inf in
    ``rows`` reaches every component of its row); a sum that overflows falls back to looking
    at the entries.
    """
    with np.errstate(all="ignore"):  # NaN, inf and overflow are the caller's to explain
        product = matrix @ rows.T  # one BLAS call: both cores for a long batch
        finite = all(math.isfinite(np.add.reduce(product[:, start:start + _PRODUCT_COLUMNS],
                                                 axis=None))
                     for start in range(0, rows.shape[0], _PRODUCT_COLUMNS))
        return product if finite or np.isfinite(product).all() else None


def rotate(q: ArrayLike, v: ArrayLike) -> FloatArray:
    r"""Rotate 3-vector(s) ``v`` by quaternion(s) ``q``: the vector part of
    :math:`q\,[0, \mathbf{v}]\,q^{-1}`.

    ``q`` need not have unit length (any nonzero ``q`` is the rotation of ``q / |q|``).
    Computed without forming products, for :math:`q = [s, \mathbf{u}]`, as

    .. math::

        \begin{aligned}
        \mathbf{v}' = \big(&(s^2 - \mathbf{u}\cdot\mathbf{u})\,\mathbf{v}
        + 2(\mathbf{u}\cdot\mathbf{v})\,\mathbf{u} \\
        &{} + 2s\,\mathbf{u}\times\mathbf{v}\big)\,/\,|q|^2,
        \end{aligned}

    the form of the sandwich that rounds least; a single ``q`` applied to many vectors goes
    through its matrix.

    Parameters
    ----------
    q : array_like, shape (..., 4), nonzero
    v : array_like, shape (..., 3)
        Leading axes broadcast element-wise.

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        On a zero quaternion, NaN or inf, wrong trailing shapes, leading shapes that do not
        broadcast, or vectors so large (near 1e308) that the result overflows.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> q = qt.from_axis_angle([0.0, 0.0, 1.0], np.pi / 2)
    >>> np.round(qt.rotate(q, [1.0, 0.0, 0.0]), 12) + 0.0
    array([0., 1., 0.])
    """
    # checked through the result
    # pragma: no mutate start -- either check names a true fault
    arr = _checks.quaternion(q, check_finite=False)
    # pragma: no mutate end
    # pragma: no mutate start -- either check names a true fault
    vec = _checks.vector(v, check_finite=False)
    # pragma: no mutate end
    if arr.size == 4 and vec.size > 3:  # pragma: no mutate -- v's size is never 4
        # pragma: no mutate start -- the names are never shown
        shape = _checks.batch_shape(arr.shape[:-1], vec.shape[:-1], names="q and v")
        # pragma: no mutate end
        matrix = _named(arr, lambda: _evaluate(_matrix, 9, arr.reshape(1, 4))).reshape(3, 3)
        # pragma: no mutate start -- numpy reads any negative length as -1
        product = _matrix_times(matrix, vec.reshape(-1, 3))
        # pragma: no mutate end
        if product is not None:
            return product.T.reshape(shape + (3,))
        arr = np.broadcast_to(arr, shape + (4,))  # NaN, inf or overflow: let the rows tell
    shape, rows = _blocks.broadcast_rows((arr, vec), "q and v")
    out = _named(arr, lambda: _evaluate(_rotated, 3, rows[0], rows[1]), vec)
    return out.reshape(shape + (3,))


def _matrix(s: Any, x: Any, y: Any, z: Any) -> tuple[Any, ...]:
    # Row-major entries of the matrix of q v q^-1, with f = 2 / |q|^2.
    f = 2.0 / _guarded(s * s + x * x + y * y + z * z)
    fx, fy, fz = f * x, f * y, f * z
    xx, yy, zz = fx * x, fy * y, fz * z
    xy, xz, yz = fx * y, fx * z, fy * z
    sx, sy, sz = fx * s, fy * s, fz * s
    return (1.0 - (yy + zz), xy - sz, xz + sy,
            xy + sz, 1.0 - (xx + zz), yz - sx,
            xz - sy, yz + sx, 1.0 - (xx + yy))


def _matrix_into(out: FloatArray, scratch: FloatArray, s: FloatArray, x: FloatArray, y: FloatArray,
                 z: FloatArray) -> bool:
    # _matrix, operation for operation in the same order (so the same bits), into out: the one
    # formula written twice, as it pays: _matrix run by _blocks.apply takes 1.3-1.4x as long at
    # 10^5-10^6 rows, 1.1x at 10^3 (benchmarks/kernel.py; a kernel for rotate gained 1.04-1.15x).
    mul, add, sub = np.multiply, np.add, np.subtract
    n2, fx, fy, fz, xx, yy, zz, e = scratch[:8]  # pragma: no mutate -- scratch has 8 rows
    mul(s, s, out=n2), mul(x, x, out=e), add(n2, e, out=n2)
    mul(y, y, out=e), add(n2, e, out=n2), mul(z, z, out=e), add(n2, e, out=n2)
    guarded = _guarded(n2)
    f = np.divide(2.0, guarded, out=e)
    mul(f, x, out=fx), mul(f, y, out=fy), mul(f, z, out=fz)
    mul(fx, x, out=xx), mul(fy, y, out=yy), mul(fz, z, out=zz)
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = out
    total = n2  # free once f is made
    sub(1.0, add(yy, zz, out=total), out=r00)
    sub(1.0, add(xx, zz, out=total), out=r11)
    sub(1.0, add(xx, yy, out=total), out=r22)
    xy, xz, yz, sz = mul(fx, y, out=xx), mul(fx, z, out=yy), mul(fy, z, out=zz), mul(fz, s, out=e)
    sub(xy, sz, out=r01), add(xy, sz, out=r10)
    sy = mul(fy, s, out=e)
    add(xz, sy, out=r02), sub(xz, sy, out=r20)
    sx = mul(fx, s, out=e)
    sub(yz, sx, out=r12), add(yz, sx, out=r21)
    # |q|^2 inside the safe range (2**-16, 2**16) bounds every entry: finite for certain.
    return guarded is n2


def to_matrix(q: ArrayLike) -> FloatArray:
    r"""Return the rotation matrix :math:`R` with :math:`R\mathbf{v} = q\,\mathbf{v}\,q^{-1}`
    (column vectors).

    With :math:`f = 2/|q|^2` (so any nonzero ``q`` is accepted):

    .. math::

        R = \begin{pmatrix}
            1 - f(y^2+z^2) & f(xy - sz) & f(xz + sy) \\
            f(xy + sz) & 1 - f(x^2+z^2) & f(yz - sx) \\
            f(xz - sy) & f(yz + sx) & 1 - f(x^2+y^2)
        \end{pmatrix}

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        On a zero quaternion, NaN or inf, or a wrong trailing shape.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> R = qt.to_matrix(qt.from_axis_angle([0.0, 0.0, 1.0], np.pi / 2))
    >>> np.round(R, 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    # checked through the result
    arr = _checks.quaternion(q, check_finite=False)  # pragma: no mutate -- q is the only argument
    shape, rows = _blocks.broadcast_rows((arr,))
    out = _named(arr, lambda: _evaluate(_matrix, 9, rows[0], kernel=_matrix_into))
    return out.reshape(shape + (3, 3))


def canonical(q: ArrayLike) -> FloatArray:
    r"""Return ``q`` or ``-q`` (the same rotation), whichever has its first nonzero component
    positive.

    This makes :math:`s \ge 0`, and settles the tie at :math:`s = 0` (half-turns) by x, then y,
    then z. The zero quaternion is returned unchanged.

    Raises
    ------
    ValueError
        On NaN or inf, a trailing axis not of length 4, or input that is not real numbers.

    Examples
    --------
    >>> from rotors import quaternion as qt
    >>> qt.canonical([-0.5, 0.5, -0.5, 0.5])
    array([ 0.5, -0.5,  0.5, -0.5])
    >>> qt.canonical([0.0, 0.0, -1.0, 0.0])
    array([0., 0., 1., 0.])
    """
    return _checks.canonical_rows(_checks.quaternion(q))  # s decides; x, y, z only where s = 0


def from_axis_angle(axis: ArrayLike, angle: ArrayLike, degrees: bool = False) -> FloatArray:
    r"""Return the unit quaternion :math:`[\cos\tfrac{\theta}{2}, \mathbf{k}\sin\tfrac{\theta}{2}]`
    of a rotation by ``angle`` about ``axis``.

    The half angle is what makes the sandwich :math:`q\,\mathbf{v}\,q^*` turn by the full
    :math:`\theta`. The axis is normalised; the result has the canonical sign (:math:`s \ge 0`),
    so angles beyond :math:`\pi` come back as the equal rotation the other way round.

    Parameters
    ----------
    axis : array_like, shape (..., 3), nonzero
    angle : array_like, shape (...), radians, right-handed
    degrees : bool, optional
        Whether ``angle`` is in degrees (default: radians).

    Returns
    -------
    ndarray, shape (..., 4)

    Raises
    ------
    ValueError
        On a zero axis, NaN or inf, a wrong trailing shape, or shapes that do not broadcast.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> np.round(qt.from_axis_angle([0.0, 0.0, 2.0], np.pi / 2), 6)
    array([0.707107, 0.      , 0.      , 0.707107])
    >>> np.round(qt.from_axis_angle([0.0, 0.0, 2.0], 90.0, degrees=True), 6)
    array([0.707107, 0.      , 0.      , 0.707107])
    """
    k = _checks.unit_axis(axis)
    theta = _checks.finite(angle, "angle")
    half = (np.deg2rad(theta) if degrees else theta)[..., None] / 2.0
    shape = _checks.batch_shape(k.shape[:-1], half.shape[:-1], names="axis and angle")
    scalar = np.broadcast_to(np.cos(half), shape + (1,))
    return _checks.canonical_rows(np.concatenate([scalar, k * np.sin(half)], axis=-1))


def to_axis_angle(q: ArrayLike, degrees: bool = False) -> tuple[FloatArray, FloatArray]:
    r"""Return the unit axis and the angle in :math:`[0, \pi]` of the rotation of nonzero ``q``.

    :math:`\theta = 2\operatorname{atan2}(|\mathbf{u}|, |s|)`, accurate to a few ulp for every
    angle from the tiniest to :math:`\pi` (an arccos of :math:`s` would lose half the digits near
    0). The axis is :math:`\pm\mathbf{u}/|\mathbf{u}|`, signed so that the angle is at most
    :math:`\pi` (for a half-turn, by the canonical sign of :func:`canonical`); ``q`` and ``-q``
    give the same answer. For the identity rotation (angle 0) the
    axis is undefined and ``[1, 0, 0]`` is returned. With ``degrees=True`` the angle is in
    degrees, in :math:`[0, 180]`.

    Returns
    -------
    (axis, angle) : ndarray of shape (..., 3) and ndarray of shape (...)

    Raises
    ------
    ValueError
        On a zero quaternion, NaN or inf, or a wrong trailing shape.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> axis, angle = qt.to_axis_angle(qt.from_axis_angle([0.0, 3.0, 4.0], 2.0))
    >>> axis, float(angle)
    (array([0. , 0.6, 0.8]), 2.0)
    >>> float(qt.to_axis_angle([0.0, 0.0, 0.0, 1.0], degrees=True)[1])
    180.0
    """
    mantissa, _ = _checks.nonzero_quaternion(q)
    arr = _checks.canonical_rows(mantissa)
    u = arr[..., 1:]
    length = _checks.row_norm(u)  # no underflow for angles far below 1e-154
    angle = 2.0 * np.arctan2(length, arr[..., 0])
    safe = np.where(length > 0.0, length, 1.0)  # pragma: no mutate -- any nonzero divisor
    axis = np.where((length > 0.0)[..., None], u / safe[..., None], [1.0, 0.0, 0.0])
    # a subnormal |u| has lost bits: u scaled first
    # pragma: no mutate start -- any such bound, same axis
    tiny = (length > 0.0) & (length < 2.0**-1000)
    # pragma: no mutate end
    if tiny.any():
        axis[tiny] = _checks.unit_rows(_checks.row_scaled(u[tiny])[0])
    return axis, (np.rad2deg(angle) if degrees else angle)[()]
