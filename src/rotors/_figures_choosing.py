r"""Measurements and figures of chapter 10 (choosing a representation).

Re-exported by :mod:`rotors.plotting`. The helpers count the arithmetic of a formula, time
several operations against each other, repair drifted matrices and quaternions, compose long
chains of rotations one product at a time with a high-precision reference, and read one motion
back in four representations. The figures draw what these helpers compute, on an opaque light
face, so that they read the same in the book's light and dark themes.
"""

from __future__ import annotations

import timeit
import warnings
from collections.abc import Callable, Iterable, Mapping
from typing import TYPE_CHECKING

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from . import quaternion
from ._euler import GimbalLockWarning

if TYPE_CHECKING:
    import sympy as sp

__all__ = [
    "operation_count", "best_times", "orthogonality_error", "gram_schmidt", "nearest_rotation",
    "compose_chain", "reference_chain", "drift_experiment", "repair_errors", "readback",
    "largest_steps", "readback_figure", "drift_figure", "jacobian_singular_values",
]

_FACE = "#fbfbf8"  # light and opaque: dark text on it stays legible in a dark theme
_FONT = 10
_KINDS = ("quaternion", "matrix")


def _axes(fig: Figure, *args, **kwargs) -> Axes:
    """Add axes with the light face, a faint grid and tick labels sized for a phone."""
    ax = fig.add_subplot(*args, facecolor=_FACE, **kwargs)
    ax.tick_params(labelsize=_FONT - 1)
    ax.grid(True, color="0.9")
    return ax


# --------------------------------------------------------------------------------------------
# Counting and timing


def _count(expr: sp.Expr, tally: dict[str, int]) -> None:
    import sympy as sp  # imported here, so that importing rotors.plotting does not load sympy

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
            _count(f.base if f.exp == -1 else sp.Pow(f.base, -f.exp), tally)
        return
    elif isinstance(expr, sp.Pow) and expr.exp.is_Integer:
        if expr.exp > 0:
            tally["mul"] += int(expr.exp) - 1
        else:
            tally["div"] += 1
            _count(sp.Pow(expr.base, -expr.exp) if expr.exp != -1 else expr.base, tally)
            return
    elif isinstance(expr, (sp.Pow, sp.Function)):
        tally["func"] += 1
        args = (expr.base,) if isinstance(expr, sp.Pow) else expr.args
        for arg in args:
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
    >>> from rotors import plotting
    >>> a, b, c, d = sp.symbols("a b c d", real=True)
    >>> plotting.operation_count([a * b - c * d, 2 * a + b / c])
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
    >>> from rotors import plotting
    >>> times = plotting.best_times({"sum": lambda: sum(range(100))}, repeat=2, number=5)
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
    >>> from rotors import plotting
    >>> f = lambda p: [p[0] + p[1], 2 * p[2], p[0] + p[1]]   # p[0] - p[1] changes nothing
    >>> np.round(plotting.jacobian_singular_values(f, [0.0, 0.0, 0.0]), 6) + 0.0
    array([2., 2., 0.])
    """
    x = np.asarray(x, dtype=float)
    if x.ndim != 1 or step <= 0:
        raise ValueError(f"x must be a 1-d parameter vector and step positive, got {x.shape}, {step}")
    columns = []
    for j in range(len(x)):
        e = np.zeros_like(x)
        e[j] = step
        columns.append((np.ravel(f(x + e)) - np.ravel(f(x - e))) / (2.0 * step))
    return np.linalg.svd(np.stack(columns, axis=1), compute_uv=False)


# --------------------------------------------------------------------------------------------
# Matrices: the constraint error and two repairs


def orthogonality_error(R: ArrayLike) -> np.ndarray:
    r"""Return the Frobenius norm :math:`\|R^{\mathsf T}R - I\|` of each matrix (..., 3, 3)."""
    M = np.asarray(R, dtype=float)
    gram = np.swapaxes(M, -1, -2) @ M
    return np.linalg.norm(gram - np.eye(3), axis=(-2, -1))


def gram_schmidt(R: ArrayLike) -> np.ndarray:
    r"""Re-orthonormalise the columns of each matrix by Gram-Schmidt, in order.

    The first column is normalised, the second made orthogonal to it and normalised, and the
    third is their cross product (so the determinant is :math:`+1`): 18 multiplications, 12
    additions, 6 divisions and 2 square roots, cheap, but the first column is kept and the
    others bend to it.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import plotting
    >>> M = np.array([[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 2.0]])
    >>> np.round(plotting.gram_schmidt(M), 12) + 0.0
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    M = np.asarray(R, dtype=float)
    a, b = M[..., :, 0], M[..., :, 1]
    e1 = a / np.linalg.norm(a, axis=-1, keepdims=True)
    b = b - np.sum(e1 * b, axis=-1, keepdims=True) * e1
    e2 = b / np.linalg.norm(b, axis=-1, keepdims=True)
    return np.stack([e1, e2, np.cross(e1, e2)], axis=-1)


def nearest_rotation(R: ArrayLike) -> np.ndarray:
    r"""Return the rotation nearest to each matrix in the Frobenius norm, from its SVD.

    With :math:`M = U\Sigma V^{\mathsf T}` the answer is :math:`U D V^{\mathsf T}`,
    :math:`D = \operatorname{diag}(1, 1, \det UV^{\mathsf T})`; for a matrix close to a rotation
    this is the orthogonal factor of its polar decomposition.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import plotting
    >>> np.round(plotting.nearest_rotation(np.diag([1.0, 2.0, 3.0])), 12) + 0.0
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    U, _, Vt = np.linalg.svd(np.asarray(R, dtype=float))
    d = np.sign(np.linalg.det(U @ Vt))
    return (U * np.stack([np.ones_like(d), np.ones_like(d), d], axis=-1)[..., None, :]) @ Vt


# --------------------------------------------------------------------------------------------
# Long chains, one product at a time


def _factors(factors: ArrayLike, kind: str, every: int) -> np.ndarray:
    if kind not in _KINDS:
        raise ValueError(f"kind must be 'quaternion' or 'matrix', got {kind!r}")
    f = np.asarray(factors, dtype=float)
    shape = (4,) if kind == "quaternion" else (3, 3)
    if f.ndim != len(shape) + 1 or f.shape[1:] != shape:
        raise ValueError(f"factors must have shape (n, {', '.join(map(str, shape))}), got {f.shape}")
    if every < 1 or len(f) % every:
        raise ValueError(f"every must divide the number of factors {len(f)}, got {every}")
    return f


def compose_chain(factors: ArrayLike, kind: str, every: int = 1) -> np.ndarray:
    r"""Compose ``factors`` left to right, one product at a time, in float64.

    :math:`P_k = P_{k-1} F_k` with :math:`P_0` the identity, by the textbook formulas: the
    Hamilton product (16 multiplications, 12 additions) for ``kind="quaternion"``, the
    :math:`3\times 3` product (27 and 18) for ``kind="matrix"``. This is what an integrator does
    step by step, and it is written as a loop over Python floats because the package's batched
    functions are built for many products per call, not for a chain of single ones.

    Parameters
    ----------
    factors : array_like, shape (n, 4) or (n, 3, 3)
    kind : {"quaternion", "matrix"}
    every : int
        Keep :math:`P_k` for :math:`k =` ``every``, 2 ``every``, ..., n (it must divide n).

    Returns
    -------
    ndarray, shape (n // every, 4) or (n // every, 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import plotting
    >>> i = [0.0, 1.0, 0.0, 0.0]
    >>> plotting.compose_chain([i, i], "quaternion")   # i, then i i = -1
    array([[ 0.,  1.,  0.,  0.],
           [-1.,  0.,  0.,  0.]])
    """
    f = _factors(factors, kind, every)
    kept = []
    if kind == "quaternion":
        a, b, c, d = 1.0, 0.0, 0.0, 0.0
        for k, (s, x, y, z) in enumerate(f.tolist(), start=1):
            a, b, c, d = (a * s - b * x - c * y - d * z, a * x + b * s + c * z - d * y,
                          a * y - b * z + c * s + d * x, a * z + b * y - c * x + d * s)
            if k % every == 0:
                kept.append((a, b, c, d))
        return np.array(kept)
    p = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
    for k, m in enumerate(f.reshape(len(f), 9).tolist(), start=1):
        p00, p01, p02, p10, p11, p12, p20, p21, p22 = p
        m00, m01, m02, m10, m11, m12, m20, m21, m22 = m
        p = (p00 * m00 + p01 * m10 + p02 * m20, p00 * m01 + p01 * m11 + p02 * m21,
             p00 * m02 + p01 * m12 + p02 * m22,
             p10 * m00 + p11 * m10 + p12 * m20, p10 * m01 + p11 * m11 + p12 * m21,
             p10 * m02 + p11 * m12 + p12 * m22,
             p20 * m00 + p21 * m10 + p22 * m20, p20 * m01 + p21 * m11 + p22 * m21,
             p20 * m02 + p21 * m12 + p22 * m22)
        if k % every == 0:
            kept.append(p)
    return np.array(kept).reshape(-1, 3, 3)


def _wide_mul(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    a, b, c, d = np.moveaxis(p, -1, 0)
    s, x, y, z = np.moveaxis(q, -1, 0)
    return np.stack([a * s - b * x - c * y - d * z, a * x + b * s + c * z - d * y,
                     a * y - b * z + c * s + d * x, a * z + b * y - c * x + d * s], axis=-1)


def _tree_product(block: np.ndarray, mul: Callable) -> np.ndarray:
    """Multiply along axis 1 by halving (the order of the factors is kept)."""
    while block.shape[1] > 1:
        if block.shape[1] % 2:
            last = block[:, -1:]
            block = np.concatenate([mul(block[:, 0:-1:2], block[:, 1:-1:2]), last], axis=1)
        else:
            block = mul(block[:, 0::2], block[:, 1::2])
    return block[:, 0]


def reference_chain(factors: ArrayLike, kind: str, every: int = 1) -> np.ndarray:
    r"""The same partial products as :func:`compose_chain`, in extended precision.

    The factors are taken at their exact float64 values. Each block of ``every`` factors is
    multiplied by halving in ``numpy.longdouble`` (64-bit significands on x86, rounding error
    about :math:`10^{-19}` per operation, so the order of the products no longer matters), and
    the block products are chained; the result is rounded to float64 at the end. Where
    ``longdouble`` is no wider than float64 the products are computed with
    ``decimal`` at 40 digits instead (slower, the same answer).

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import plotting, quaternion as qt
    >>> f = qt.from_rotvec(np.full((8, 3), 0.1))
    >>> gap = plotting.reference_chain(f, "quaternion", 4) - plotting.compose_chain(f, "quaternion", 4)
    >>> bool(np.abs(gap).max() < 1e-15)
    True
    """
    f = _factors(factors, kind, every)
    if np.finfo(np.longdouble).eps > 1e-18:  # no extended type on this platform
        return _decimal_chain(f, kind, every)
    wide = f.astype(np.longdouble)
    blocks = wide.reshape((len(f) // every, every) + wide.shape[1:])
    mul = _wide_mul if kind == "quaternion" else np.matmul
    products = _tree_product(blocks, mul)
    kept = [products[0]]
    for block in products[1:]:
        kept.append(mul(kept[-1], block))
    return np.array(kept).astype(float)


def _decimal_chain(f: np.ndarray, kind: str, every: int) -> np.ndarray:
    import decimal

    D = decimal.Decimal
    with decimal.localcontext(decimal.Context(prec=40)):
        if kind == "quaternion":
            rows = [[D(v) for v in row] for row in f.tolist()]
            p = [D(1), D(0), D(0), D(0)]
            kept = []
            for k, (s, x, y, z) in enumerate(rows, start=1):
                a, b, c, d = p
                p = [a * s - b * x - c * y - d * z, a * x + b * s + c * z - d * y,
                     a * y - b * z + c * s + d * x, a * z + b * y - c * x + d * s]
                if k % every == 0:
                    kept.append([float(v) for v in p])
            return np.array(kept)
        P = [[D(int(i == j)) for j in range(3)] for i in range(3)]
        kept = []
        for k, m in enumerate(f.tolist(), start=1):
            B = [[D(v) for v in row] for row in m]
            P = [[sum(P[i][n] * B[n][j] for n in range(3)) for j in range(3)] for i in range(3)]
            if k % every == 0:
                kept.append([[float(v) for v in row] for row in P])
        return np.array(kept)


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
    """
    rng = np.random.default_rng(seed)
    q_factors = quaternion.from_rotvec(rng.normal(scale=scale, size=(steps, 3)))
    m_factors = quaternion.to_matrix(q_factors)
    q_chain = compose_chain(q_factors, "quaternion", every)
    m_chain = compose_chain(m_factors, "matrix", every)
    q_ref = reference_chain(q_factors, "quaternion", every)
    m_exact = reference_chain(m_factors, "matrix", every)
    m_ref = nearest_rotation(m_exact)
    return {
        "step": np.arange(every, steps + 1, every),
        "orthogonality": orthogonality_error(m_chain),
        "norm": np.abs(quaternion.norm(q_chain) - 1.0),
        "reference orthogonality": orthogonality_error(m_exact),
        "reference norm": np.abs(quaternion.norm(q_ref) - 1.0),
        "quaternion, normalised": quaternion.angle_between(quaternion.normalize(q_chain),
                                                           quaternion.normalize(q_ref)),
        "matrix, Gram-Schmidt": _matrix_angle(gram_schmidt(m_chain), m_ref),
        "matrix, SVD": _matrix_angle(nearest_rotation(m_chain), m_ref),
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
    """
    rng = np.random.default_rng(seed)
    sizes = np.asarray(sizes, dtype=float)
    q = quaternion.normalize(rng.normal(size=(samples, 4)))
    R = quaternion.to_matrix(q)
    A = rng.normal(size=(samples, 3, 3))
    S = A + np.swapaxes(A, -1, -2)
    S /= np.linalg.norm(S, axis=(-2, -1), keepdims=True)
    out: dict[str, list[float]] = {k: [] for k in ("matrix error", "norm error", "Gram-Schmidt",
                                                   "SVD", "normalise")}
    for delta in sizes:
        M = R @ (np.eye(3) + delta * S)
        scaled = (1.0 + delta) * q
        out["matrix error"].append(np.median(orthogonality_error(M)))
        out["norm error"].append(np.median(np.abs(quaternion.norm(scaled) - 1.0)))
        out["Gram-Schmidt"].append(np.median(_matrix_angle(gram_schmidt(M), R)))
        out["SVD"].append(np.median(_matrix_angle(nearest_rotation(M), R)))
        out["normalise"].append(np.median(quaternion.angle_between(quaternion.normalize(scaled), q)))
    return {k: np.array(v) for k, v in out.items()}


# --------------------------------------------------------------------------------------------
# One motion, read back in four representations


def readback(angles: ArrayLike, axis: ArrayLike = (0.0, 1.0, 0.0), seq: str = "ZYX") -> dict[str, np.ndarray]:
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
    """
    q = quaternion.from_axis_angle(axis, np.asarray(angles, dtype=float))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        euler = quaternion.to_euler(q, seq)
    return {"Euler angles": euler, "rotation vector": quaternion.to_rotvec(q),
            "quaternion": q, "matrix": quaternion.to_matrix(q).reshape(len(q), 9)}


def largest_steps(values: Mapping[str, np.ndarray]) -> dict[str, tuple[float, int]]:
    """For each representation, the largest change between successive samples (the largest
    absolute change of any component) and the index of the sample after it."""
    result = {}
    for name, v in values.items():
        step = np.abs(np.diff(v, axis=0)).max(axis=1)
        result[name] = (float(step.max()), int(step.argmax()) + 1)
    return result


def _broken(x: np.ndarray, y: np.ndarray, jump: float) -> tuple[np.ndarray, np.ndarray]:
    """Insert NaN between samples whose values differ by more than ``jump`` (no vertical lines)."""
    cut = np.flatnonzero(np.abs(np.diff(y)) > jump) + 1
    return np.insert(x.astype(float), cut, np.nan), np.insert(y.astype(float), cut, np.nan)


def readback_figure(axis: ArrayLike = (0.0, 1.0, 0.0), samples: int = 361) -> Figure:
    r"""Draw one full turn about ``axis`` as read back by :func:`readback`, four panels.

    Each panel plots the components of one representation against the turn angle (degrees);
    lines are broken where a component jumps between two samples by more than ten times the
    largest step of the matrix entries, so a jump shows as a gap, not a steep line.
    """
    angles = np.linspace(0.0, 2.0 * np.pi, samples)
    values = readback(angles, axis)
    degrees = np.degrees(angles)
    jump = 10.0 * np.abs(np.diff(values["matrix"], axis=0)).max()
    fig = Figure(figsize=(6.4, 6.2), facecolor=_FACE)  # fixed margins: a layout engine is slow
    fig.subplots_adjust(left=0.12, right=0.83, top=0.98, bottom=0.08, hspace=0.12)
    panels = [("Euler angles", "ZYX angles (°)", np.degrees(values["Euler angles"]),
               ["yaw", "pitch", "roll"], np.degrees(jump)),
              ("rotation vector", "rotation vector (rad)", values["rotation vector"],
               ["$r_x$", "$r_y$", "$r_z$"], jump),
              ("quaternion", "quaternion, $s \\geq 0$", values["quaternion"],
               ["$s$", "$x$", "$y$", "$z$"], jump),
              ("matrix", "matrix entries", values["matrix"], None, jump)]
    dashes = ["-", "--", ":", "-."]
    for i, (name, ylabel, v, labels, gap) in enumerate(panels):
        ax = _axes(fig, 4, 1, i + 1)
        for j in range(v.shape[1]):
            x, y = _broken(degrees, v[:, j], gap)
            if labels is not None:
                style = {"lw": 2.6 - 0.5 * j, "color": f"C{j}", "ls": dashes[j]}
            else:
                style = {"lw": 1.0, "color": "0.45"}
            ax.plot(x, y, label=None if labels is None else labels[j], gid=name, **style)
        ax.set_ylabel(ylabel, fontsize=_FONT - 1)
        if name == "Euler angles":
            ax.set_yticks([-180, -90, 0, 90, 180])
        ax.set_xticks([0, 90, 180, 270, 360])
        ax.set_xlim(0, 360)
        if labels is not None:
            ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=_FONT - 1,
                      framealpha=0.9)
        if i < 3:
            ax.tick_params(labelbottom=False)
    ax.set_xlabel("turn angle about the axis (°)", fontsize=_FONT)
    return fig


def _decades(ax: Axes, ylim: tuple[float, float], step: int = 1) -> None:
    """Log axes with major ticks every ``step`` decades and no minor ticks (fast to draw)."""
    from matplotlib.ticker import LogLocator, NullLocator

    ax.set_ylim(*ylim)
    low, high = np.log10(ylim)
    ax.set_yticks(10.0 ** np.arange(np.ceil(low), high + 0.5, step))
    ax.yaxis.set_minor_locator(NullLocator())
    ax.xaxis.set_major_locator(LogLocator(numticks=8))
    ax.xaxis.set_minor_locator(NullLocator())


def drift_figure(chain: Mapping[str, np.ndarray], repair: Mapping[str, np.ndarray]) -> Figure:
    """Draw the results of :func:`drift_experiment` (two panels) and :func:`repair_errors` (one)."""
    fig = Figure(figsize=(6.4, 7.4), facecolor=_FACE)  # fixed margins: a layout engine is slow
    fig.subplots_adjust(left=0.13, right=0.97, top=0.96, bottom=0.07, hspace=0.55)
    step = chain["step"]
    ax = _axes(fig, 3, 1, 1)
    ax.loglog(step, chain["orthogonality"], color="C3", lw=1.5,
              label=r"matrix, $\|R^{\mathsf{T}}R - I\|$", gid="orthogonality")
    ax.loglog(step, np.maximum(chain["norm"], 1e-17), color="C0", lw=1.5,
              label=r"quaternion, $||q| - 1|$", gid="norm")
    _decades(ax, (1e-17, 1e-12))
    ax.set_ylabel("constraint error", fontsize=_FONT)
    ax.set_title("Composing small random rotations, one product at a time", fontsize=_FONT + 1)
    ax.legend(loc="upper left", fontsize=_FONT - 1, framealpha=0.9)
    ax = _axes(fig, 3, 1, 2)
    for name, color, style in (("matrix, Gram-Schmidt", "C1", "-"), ("matrix, SVD", "C3", "--"),
                               ("quaternion, normalised", "C0", "-")):
        ax.loglog(step, np.maximum(chain[name], 1e-17), color=color, ls=style, lw=1.5, label=name,
                  gid=name)
    _decades(ax, (1e-17, 1e-12))
    ax.set_xlabel("number of products", fontsize=_FONT)
    ax.set_ylabel("angle error (rad)", fontsize=_FONT)
    ax.legend(loc="upper left", fontsize=_FONT - 1, framealpha=0.9)
    ax = _axes(fig, 3, 1, 3)
    ax.loglog(repair["matrix error"], repair["Gram-Schmidt"], "o-", color="C1", lw=1.5,
              label="Gram-Schmidt", gid="Gram-Schmidt")
    ax.loglog(repair["matrix error"], np.maximum(repair["SVD"], 1e-17), "s--", color="C3",
              lw=1.5, label="SVD", gid="SVD")
    ax.loglog(repair["norm error"], np.maximum(repair["normalise"], 1e-17), "^-", color="C0",
              lw=1.5, label="normalise (quaternion)", gid="normalise")
    _decades(ax, (1e-17, 1.0), step=3)
    ax.set_xlabel(r"constraint error before the repair", fontsize=_FONT)
    ax.set_ylabel("angle added (rad)", fontsize=_FONT)
    ax.set_title("What a repair does to a stretched rotation", fontsize=_FONT + 1)
    ax.legend(loc="upper left", fontsize=_FONT - 1, framealpha=0.9)
    return fig
