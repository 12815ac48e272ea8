r"""Measuring representations against each other (chapter 10).

Chapter 10 compares Euler angles, matrices, rotation vectors and quaternions by what they cost
and how they fail, and every number it prints is measured here:

- cost: :func:`operation_count` counts the arithmetic of a formula as written, and
  :func:`best_times` times several operations against each other, as ratios;
- singularities: :func:`jacobian_singular_values` counts the directions in which a
  parametrisation moves the rotation, and :func:`readback` with :func:`largest_steps` reads one
  motion back in four representations and finds where each jumps;
- drift: :func:`compose_chain` composes long chains one product at a time, as an integrator
  does, :func:`reference_chain` gives the same products in extended precision, and
  :func:`drift_experiment` compares the two;
- repair: :func:`orthogonality_error` measures how far a matrix is from a rotation,
  :func:`rotors.quaternion.gram_schmidt` and :func:`rotors.quaternion.nearest_rotation` repair it,
  and :func:`repair_errors` measures what each repair does to the rotation;
- interpolation in another representation: :func:`euler_lerp`, the linear interpolation of
  Euler angles that chapter 8 shows to be the wrong way to interpolate a rotation.

The quaternion operations themselves are in :mod:`rotors.quaternion`; the figures that draw
these measurements are in :mod:`rotors.book.plotting`.
"""

from __future__ import annotations

import timeit
import warnings
from collections.abc import Callable, Iterable, Mapping
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from .. import _checks, quaternion
from ._chains import compose_chain, reference_chain
from ..quaternion import GimbalLockWarning

if TYPE_CHECKING:
    import sympy as sp

__all__ = [
    "operation_count", "best_times", "jacobian_singular_values", "orthogonality_error",
    "compose_chain", "reference_chain", "drift_experiment",
    "repair_errors", "readback", "largest_steps", "euler_lerp",
]

# --------------------------------------------------------------------------------------------
# Counting and timing


def _count(expr: sp.Expr, tally: dict[str, int]) -> None:
    import sympy as sp  # imported here, so that importing rotors.book.compare does not load sympy

    if isinstance(expr, (sp.Symbol, sp.Number)):
        return
    if isinstance(expr, sp.Add):
        tally["add"] += len(expr.args) - 1
    elif isinstance(expr, sp.Mul):
        coeff, factors = expr.as_coeff_mul()
        top = [f for f in factors if not (f.is_Pow and f.exp.is_negative)]
        bottom = [f for f in factors if f.is_Pow and f.exp.is_negative]
        tally["mul"] += max(len(top) - 1, 0) + max(len(bottom) - 1, 0)
        tally["mul"] += coeff not in (1, -1)
        tally["div"] += bool(bottom)
        for f in top:
            _count(f, tally)
        for f in bottom:
            # pragma: no mutate start -- sp.Pow(b, 1) is b
            _count(f.base if f.exp == -1 else sp.Pow(f.base, -f.exp), tally)
            # pragma: no mutate end
        return
    elif isinstance(expr, sp.Pow) and expr.exp.is_Integer:
        if expr.exp >= 0:  # an unevaluated x**0 costs nothing, x**n costs n - 1 products
            tally["mul"] += max(int(expr.exp) - 1, 0)
        else:
            tally["div"] += 1
            # pragma: no mutate start -- sp.Pow(b, 1) is b
            _count(sp.Pow(expr.base, -expr.exp) if expr.exp != -1 else expr.base, tally)
            # pragma: no mutate end
            return
    elif isinstance(expr, (sp.Pow, sp.Function)):
        tally["func"] += 1
        for arg in expr.args:  # a power's base and exponent, a function's arguments
            _count(arg, tally)
        return
    else:
        raise ValueError(f"operation_count cannot count {type(expr).__name__}: {expr}")
    for arg in expr.args:
        _count(arg, tally)


def operation_count(exprs: Iterable[sp.Expr]) -> dict[str, int]:
    r"""Count the arithmetic in a list of formulas, as written (no simplification).

    Each expression is read as a tree. An addition or subtraction of :math:`n` terms costs
    :math:`n - 1` additions; a product of :math:`n` factors :math:`n - 1` multiplications, plus
    one for a numerical coefficient other than :math:`\pm 1` (a sign folds into the addition);
    :math:`x^m` for a positive integer :math:`m` costs :math:`m - 1` multiplications; a quotient
    one division; any other power or function (``sqrt``, ``sin``, ``atan2``) one function call.
    A formula that reuses an intermediate result should name it by a symbol and list its
    defining expression separately, so that it is counted once.

    Parameters
    ----------
    exprs : iterable of sympy expressions

    Returns
    -------
    dict
        ``{"mul": ..., "add": ..., "div": ..., "func": ...}``.

    Raises
    ------
    ValueError
        For a node that is not a symbol, number, sum, product, power or function.

    Examples
    --------
    >>> import sympy as sp
    >>> from rotors.book import compare
    >>> a, b, c, d = sp.symbols("a b c d", real=True)
    >>> compare.operation_count([a * b - c * d, 2 * a + b / c])
    {'mul': 3, 'add': 2, 'div': 1, 'func': 0}
    """
    import sympy as sp

    tally = {"mul": 0, "add": 0, "div": 0, "func": 0}
    for expr in exprs:
        _count(sp.sympify(expr), tally)
    return tally


def best_times(cases: Mapping[str, Callable[[], object]], repeat: int = 7,
               number: int = 10) -> dict[str, float]:
    """Return the best time per call of each case, in seconds, from alternating rounds.

    Every round runs each case ``number`` times, one case after the other, and there are
    ``repeat`` rounds; the minimum over the rounds is kept. Alternating spreads a slow spell of
    a shared machine over all cases, and the minimum is the run least disturbed by it. Absolute
    times depend on the machine: compare the cases with each other, as ratios.

    Examples
    --------
    >>> from rotors.book import compare
    >>> times = compare.best_times({"sum": lambda: sum(range(100))}, repeat=2, number=5)
    >>> list(times), times["sum"] > 0
    (['sum'], True)
    """
    if repeat < 1 or number < 1:
        raise ValueError(f"repeat and number must be at least 1, got {repeat} and {number}")
    best = {name: np.inf for name in cases}
    timers = {name: timeit.Timer(case) for name, case in cases.items()}
    for _ in range(repeat):
        for name, timer in timers.items():
            best[name] = min(best[name], timer.timeit(number) / number)
    return best


def jacobian_singular_values(f: Callable[[np.ndarray], ArrayLike], x: ArrayLike,
                             step: float = 1e-6) -> np.ndarray:
    r"""Singular values, largest first, of the Jacobian of ``f`` at ``x`` by central differences.

    ``f`` maps a parameter vector (n,) to any array, which is flattened; column :math:`j` of
    the Jacobian is :math:`(f(x + h e_j) - f(x - h e_j))/2h`, accurate to :math:`O(h^2)`. The
    number of singular values that are not (nearly) zero is the number of independent
    directions in which the parameters move the result: 3 for any description of a rotation
    away from its singular points, fewer at them.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors.book import compare
    >>> f = lambda p: [p[0] + p[1], 2 * p[2], p[0] + p[1]]   # p[0] - p[1] changes nothing
    >>> np.round(compare.jacobian_singular_values(f, [0.0, 0.0, 0.0]), 6) + 0.0
    array([2., 2., 0.])
    """
    x = np.asarray(x, dtype=float)
    if x.ndim != 1 or step <= 0:
        raise ValueError("x must be a 1-d parameter vector and step positive, "
                         f"got {x.shape}, {step}")
    columns = []
    for j in range(len(x)):
        e = np.zeros_like(x)
        e[j] = step
        columns.append((np.ravel(f(x + e)) - np.ravel(f(x - e))) / (2.0 * step))
    # pragma: no mutate start -- J and J.T: same singular values
    return np.linalg.svd(np.stack(columns, axis=1), compute_uv=False)
    # pragma: no mutate end


# --------------------------------------------------------------------------------------------
# Matrices: the constraint error and two repairs


def orthogonality_error(R: ArrayLike) -> np.ndarray:
    r"""Return the Frobenius norm :math:`\|R^{\mathsf T}R - I\|` of each matrix (..., 3, 3).

    Zero for a rotation (or a reflection); the constraint error that drift adds to a matrix
    and that :func:`rotors.quaternion.gram_schmidt` and
    :func:`rotors.quaternion.nearest_rotation` remove.

    Raises
    ------
    ValueError
        On NaN or inf in ``R``, or a shape that is not (..., 3, 3).

    Examples
    --------
    >>> import numpy as np
    >>> from rotors.book import compare
    >>> np.round(compare.orthogonality_error([np.eye(3), 2.0 * np.eye(3)]), 6)   # 0 and 3 sqrt 3
    array([0.      , 5.196152])
    """
    M = _checks.matrices(R)
    gram = np.swapaxes(M, -1, -2) @ M
    return np.linalg.norm(gram - np.eye(3), axis=(-2, -1))


# --------------------------------------------------------------------------------------------
# The experiments: long chains of products, and what each repair does


def _matrix_angle(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """Angle of the rotation between two (nearly exact) rotation matrices, accurate near 0."""
    return quaternion.angle_between(quaternion.from_matrix(A), quaternion.from_matrix(B))


def drift_experiment(steps: int = 100_000, every: int = 100, scale: float = 0.01,
                     seed: int = 10) -> dict[str, np.ndarray]:
    r"""Compose ``steps`` small random rotations as quaternions and as matrices, and measure.

    The rotation vectors are normal with standard deviation ``scale`` radians per component;
    the quaternion factors are ``from_rotvec`` of them and the matrix factors ``to_matrix`` of
    those quaternions. Each chain is composed by :func:`compose_chain` and compared with its
    own :func:`reference_chain`, the exact product of the same stored factors.

    Returns
    -------
    dict of ndarray, one value per kept step
        ``"step"``; ``"orthogonality"`` :math:`\|R^{\mathsf T}R - I\|` of the matrix chain;
        ``"norm"`` :math:`||q| - 1|` of the quaternion chain, and the same two for the
        references (``"reference orthogonality"``, ``"reference norm"``); the angle errors,
        against the reference, of the quaternion chain after one normalisation
        (``"quaternion, normalised"``), and of the matrix chain after Gram-Schmidt and after
        the SVD (``"matrix, Gram-Schmidt"``, ``"matrix, SVD"``).

    Examples
    --------
    >>> from rotors.book import compare
    >>> chain = compare.drift_experiment(steps=1000, every=500)
    >>> chain["step"], bool(chain["orthogonality"].max() < 1e-13)
    (array([ 500, 1000]), True)
    """
    rng = np.random.default_rng(seed)
    q_factors = quaternion.from_rotvec(rng.normal(scale=scale, size=(steps, 3)))
    m_factors = quaternion.to_matrix(q_factors)
    q_chain = compose_chain(q_factors, "quaternion", every)
    m_chain = compose_chain(m_factors, "matrix", every)
    q_ref = reference_chain(q_factors, "quaternion", every)
    m_exact = reference_chain(m_factors, "matrix", every)
    m_ref = quaternion.nearest_rotation(m_exact)
    return {
        "step": np.arange(every, steps + 1, every),
        "orthogonality": orthogonality_error(m_chain),
        "norm": np.abs(quaternion.norm(q_chain) - 1.0),
        "reference orthogonality": orthogonality_error(m_exact),
        "reference norm": np.abs(quaternion.norm(q_ref) - 1.0),
        "quaternion, normalised": quaternion.angle_between(quaternion.normalize(q_chain),
                                                           quaternion.normalize(q_ref)),
        "matrix, Gram-Schmidt": _matrix_angle(quaternion.gram_schmidt(m_chain), m_ref),
        "matrix, SVD": _matrix_angle(quaternion.nearest_rotation(m_chain), m_ref),
    }


def repair_errors(sizes: ArrayLike, samples: int = 200, seed: int = 11) -> dict[str, np.ndarray]:
    r"""The rotation each repair adds, for constraint errors of known size and a known answer.

    For each size :math:`\delta`, ``samples`` random rotations :math:`R` are stretched to
    :math:`R(I + \delta S)` with :math:`S` symmetric of Frobenius norm one (a stretch changes
    lengths, not the rotation: the nearest rotation is still :math:`R`), and random unit
    quaternions :math:`q` are scaled to :math:`(1 + \delta)q`. Each is repaired, and the angle
    between the repaired rotation and :math:`R` (or :math:`q`) is measured.

    Returns
    -------
    dict of ndarray, shape (len(sizes),)
        ``"matrix error"`` and ``"norm error"``: the median :math:`\|M^{\mathsf T}M - I\|` and
        :math:`||q| - 1|` before the repair; ``"Gram-Schmidt"``, ``"SVD"`` and ``"normalise"``:
        the median angle (radians) left by each repair.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors.book import compare
    >>> r = compare.repair_errors([1e-6], samples=20)
    >>> np.round(r["matrix error"], 9), np.round(r["Gram-Schmidt"], 9), bool(r["SVD"][0] < 1e-14)
    (array([2.e-06]), array([4.75e-07]), True)
    """
    rng = np.random.default_rng(seed)
    sizes = np.asarray(sizes, dtype=float)  # pragma: no mutate -- sizes convert alike
    q = quaternion.normalize(rng.normal(size=(samples, 4)))
    R = quaternion.to_matrix(q)
    A = rng.normal(size=(samples, 3, 3))
    S = A + np.swapaxes(A, -1, -2)
    S /= np.linalg.norm(S, axis=(-2, -1), keepdims=True)
    out: dict[str, list[float]] = {k: [] for k in ("matrix error", "norm error", "Gram-Schmidt",
                                                   "SVD", "normalise")}
    for delta in sizes:
        M = R @ (np.eye(3) + delta * S)  # pragma: no mutate -- S and -S are drawn alike
        scaled = (1.0 + delta) * q
        out["matrix error"].append(np.median(orthogonality_error(M)))
        out["norm error"].append(np.median(np.abs(quaternion.norm(scaled) - 1.0)))
        out["Gram-Schmidt"].append(np.median(_matrix_angle(quaternion.gram_schmidt(M), R)))
        out["SVD"].append(np.median(_matrix_angle(quaternion.nearest_rotation(M), R)))
        out["normalise"].append(np.median(quaternion.angle_between(quaternion.normalize(scaled),
                                                                   q)))
    return {k: np.array(v) for k, v in out.items()}


# --------------------------------------------------------------------------------------------
# One motion, read back in four representations


def readback(angles: ArrayLike, axis: ArrayLike = (0.0, 1.0, 0.0),
             seq: str = "ZYX") -> dict[str, np.ndarray]:
    r"""Read the turn by ``angles`` about ``axis`` back as Euler angles, rotation vector,
    quaternion and matrix.

    The quaternions are ``from_axis_angle`` (canonical sign, :math:`s \ge 0`); the Euler angles
    are ``to_euler(q, seq)``. A path through a gimbal lock makes ``to_euler`` warn; here the
    lock is expected, so :class:`~rotors.GimbalLockWarning` is caught (and only it).

    Returns
    -------
    dict of ndarray
        ``"Euler angles"`` (n, 3), ``"rotation vector"`` (n, 3), ``"quaternion"`` (n, 4),
        ``"matrix"`` (n, 9), row-major.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors.book import compare
    >>> values = compare.readback(np.radians([0.0, 90.0, 180.0]))
    >>> {name: v.shape for name, v in values.items()}
    {'Euler angles': (3, 3), 'rotation vector': (3, 3), 'quaternion': (3, 4), 'matrix': (3, 9)}
    """
    # pragma: no mutate start -- from_axis_angle checks angles
    q = quaternion.from_axis_angle(axis, np.asarray(angles, dtype=float))
    # pragma: no mutate end
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        euler = quaternion.to_euler(q, seq)
    return {"Euler angles": euler, "rotation vector": quaternion.to_rotvec(q),
            "quaternion": q, "matrix": quaternion.to_matrix(q).reshape(q.shape[:-1] + (9,))}


def largest_steps(values: Mapping[str, np.ndarray]) -> dict[str, tuple[float, int]]:
    """For each representation, the largest change between successive samples (the largest
    absolute change of any component) and the index of the sample after it.

    ``values`` maps a name to samples of shape (n, m), as :func:`readback` returns them.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors.book import compare
    >>> compare.largest_steps({"a": np.array([[0.0, 0.0], [0.1, -0.5], [0.2, -0.4]])})
    {'a': (0.5, 1)}
    """
    result = {}
    for name, v in values.items():
        step = np.abs(np.diff(v, axis=0)).max(axis=1)
        result[name] = (float(step.max()), int(step.argmax()) + 1)
    return result


# --------------------------------------------------------------------------------------------
# Interpolating in another representation


def euler_lerp(q0: ArrayLike, q1: ArrayLike, t: ArrayLike, seq: str = "ZYX") -> np.ndarray:
    r"""Interpolate the Euler angles of ``q0`` and ``q1`` (sequence ``seq``) linearly, then convert
    back.

    The angles are :math:`e_0, e_1` = :func:`~rotors.quaternion.to_euler` of the ends, and the
    result is :func:`~rotors.quaternion.from_euler` of :math:`(1-t)\,e_0 + t\,e_1`. It starts
    and ends at the right rotations, but in between it neither follows the shortest path nor
    turns at constant speed, unlike :func:`rotors.quaternion.slerp`: the comparison chapters 8
    and 10 draw. Near a gimbal lock of either end ``to_euler`` warns.

    Parameters
    ----------
    q0, q1 : array_like, shape (..., 4), nonzero
    t : array_like, shape (...)
    seq : str
        An Euler sequence, as for :func:`~rotors.quaternion.to_euler`.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions, canonical sign.

    Raises
    ------
    ValueError
        As :func:`~rotors.quaternion.to_euler` for ``q0``, ``q1`` and ``seq``; if ``t`` is not
        finite real numbers.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> from rotors.book import compare
    >>> q1 = qt.from_axis_angle([0.0, 0.0, 1.0], 1.0)
    >>> np.round(compare.euler_lerp([1.0, 0.0, 0.0, 0.0], q1, 0.5), 6)
    array([0.968912, 0.      , 0.      , 0.247404])
    """
    e0 = quaternion.to_euler(q0, seq)
    e1 = quaternion.to_euler(q1, seq)
    tt = np.asarray(_checks.finite(t, "t"))[..., None]
    return quaternion.from_euler(seq, (1.0 - tt) * e0 + tt * e1)
