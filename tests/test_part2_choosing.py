"""Chapter 10, choosing a representation: its theorems stated on their own and perturbed versions
rejected; the operation counter against instrumented arithmetic; the repairs against scipy and
numpy; the chains against mpmath; the Jacobians against closed forms; the figures against the
numbers they claim to draw. No timing is asserted: only how the timer runs the cases."""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
import scipy.linalg
import sympy as sp
from matplotlib.colors import to_rgba
from sympy.algebras.quaternion import Quaternion

from rotors import plotting, symbolic
from rotors import quaternion as qt
from rotors import _figures_choosing

S, X, Y, Z, LAM, AL, BE = sp.symbols("s x y z lambda alpha beta", real=True)
U, V, W = symbolic.vector("u"), symbolic.vector("v"), symbolic.vector("w")


# --- thm-choosing-rotate ----------------------------------------------------------------------

def _sandwich():
    q = symbolic.quaternion(S, U)
    return q * symbolic.quaternion(0, V) * q.conjugate()


def _short(t_factor=2, s_sign=1):
    t = t_factor * U.cross(V)
    return symbolic.quaternion(0, V + s_sign * S * t + U.cross(t))


def test_rotate_formula():
    assert symbolic.is_identity(_sandwich(), _short(), unit=[Quaternion(S, *U)])


@pytest.mark.parametrize("wrong", ["no unit", "t without 2", "s sign"])
def test_rotate_formula_perturbed(wrong):
    unit = [Quaternion(S, *U)]
    if wrong == "no unit":
        assert not symbolic.is_identity(_sandwich(), _short())
    elif wrong == "t without 2":
        assert not symbolic.is_identity(_sandwich(), _short(t_factor=1), unit=unit)
    else:
        assert not symbolic.is_identity(_sandwich(), _short(s_sign=-1), unit=unit)


def test_rotate_formula_matches_package():
    rng = np.random.default_rng(1)
    q, v = qt.normalize(rng.normal(size=(50, 4))), rng.normal(size=(50, 3))
    t = 2 * np.cross(q[:, 1:], v)
    short = v + q[:, :1] * t + np.cross(q[:, 1:], t)
    assert np.abs(short - qt.rotate(q, v)).max() < 1e-14


# --- thm-choosing-gibbs -----------------------------------------------------------------------

def _rotor(angle, axis):
    return symbolic.quaternion(sp.cos(angle / 2), axis * sp.sin(angle / 2))


def _gibbs(q):
    return sp.Matrix([q.b, q.c, q.d]) / q.a


def test_gibbs_rule():
    g, h = sp.tan(AL / 2) * U, sp.tan(BE / 2) * W
    rule = (g + h + g.cross(h)) / (1 - g.dot(h))
    assert symbolic.is_identity(_gibbs(_rotor(AL, U) * _rotor(BE, W)), rule, unit=[U, W])
    assert symbolic.is_identity(_gibbs(_rotor(AL, U) * _rotor(BE, U)), sp.tan((AL + BE) / 2) * U,
                                unit=[U])


@pytest.mark.parametrize("wrong", ["sum", "cross reversed", "dot sign", "different axes add"])
def test_gibbs_rule_perturbed(wrong):
    g, h = sp.tan(AL / 2) * U, sp.tan(BE / 2) * W
    lhs = _gibbs(_rotor(AL, U) * _rotor(BE, W))
    rhs = {
        "sum": (g + h) / (1 - g.dot(h)),
        "cross reversed": (g + h - g.cross(h)) / (1 - g.dot(h)),
        "dot sign": (g + h + g.cross(h)) / (1 + g.dot(h)),
        "different axes add": sp.tan((AL + BE) / 2) * U,
    }[wrong]
    assert not symbolic.is_identity(lhs, rhs, unit=[U, W])


def test_gibbs_rule_numerically_with_package():
    rng = np.random.default_rng(2)
    q1, q2 = qt.from_rotvec(rng.normal(size=(2, 100, 3)))
    g, h = q1[:, 1:] / q1[:, :1], q2[:, 1:] / q2[:, :1]
    rule = (g + h + np.cross(g, h)) / (1 - np.sum(g * h, axis=1, keepdims=True))
    p = qt.mul(q1, q2)
    assert np.allclose(p[:, 1:] / p[:, :1], rule, rtol=1e-10, atol=1e-12)


# --- thm-choosing-scale -----------------------------------------------------------------------

def _matrix(s, x, y, z, f):
    return sp.Matrix([[1 - f * (y**2 + z**2), f * (x * y - s * z), f * (x * z + s * y)],
                      [f * (x * y + s * z), 1 - f * (x**2 + z**2), f * (y * z - s * x)],
                      [f * (x * z - s * y), f * (y * z + s * x), 1 - f * (x**2 + y**2)]])


def _M(s, x, y, z, numerator=2):
    return _matrix(s, x, y, z, numerator / (s**2 + x**2 + y**2 + z**2))


def _P(s, x, y, z):
    return _matrix(s, x, y, z, 2)


def test_scale_invariance():
    plain, scaled = (S, X, Y, Z), (LAM * S, LAM * X, LAM * Y, LAM * Z)
    assert symbolic.is_identity(_M(*scaled), _M(*plain))
    assert symbolic.is_identity(_M(*plain), _P(*plain), unit=[Quaternion(*plain)])
    assert symbolic.is_identity(_P(*scaled), sp.eye(3) + LAM**2 * (_P(*plain) - sp.eye(3)))


@pytest.mark.parametrize("wrong", ["P invariant", "f = 1/|q|^2", "P without unit", "lambda not squared"])
def test_scale_invariance_perturbed(wrong):
    plain, scaled = (S, X, Y, Z), (LAM * S, LAM * X, LAM * Y, LAM * Z)
    unit = [Quaternion(*plain)]
    if wrong == "P invariant":
        assert not symbolic.is_identity(_P(*scaled), _P(*plain), unit=unit)
    elif wrong == "f = 1/|q|^2":
        assert not symbolic.is_identity(_M(*plain, numerator=1), _P(*plain), unit=unit)
    elif wrong == "P without unit":
        assert not symbolic.is_identity(_M(*plain), _P(*plain))
    else:
        assert not symbolic.is_identity(_P(*scaled), sp.eye(3) + LAM * (_P(*plain) - sp.eye(3)))


def test_to_matrix_is_scale_invariant_numerically():
    rng = np.random.default_rng(3)
    q = rng.normal(size=(100, 4))
    lam = rng.uniform(0.1, 10.0, size=(100, 1)) * rng.choice([-1.0, 1.0], size=(100, 1))
    assert np.abs(qt.to_matrix(lam * q) - qt.to_matrix(q)).max() < 1e-14
    assert np.abs(qt.to_matrix(q) - qt.to_matrix(qt.normalize(q))).max() < 1e-14


# --- operation_count --------------------------------------------------------------------------

class Counted:
    """A number that counts the arithmetic done with it (the oracle for operation_count)."""

    tally = {"mul": 0, "add": 0, "div": 0}

    def __init__(self, value=0.0):
        self.value = value

    def _op(self, kind, other, f):
        Counted.tally[kind] += 1
        other = other.value if isinstance(other, Counted) else other
        return Counted(f(self.value, other))

    def __add__(self, o):
        return self._op("add", o, lambda a, b: a + b)

    def __sub__(self, o):
        return self._op("add", o, lambda a, b: a - b)

    def __mul__(self, o):
        return self._op("mul", o, lambda a, b: a * b)

    def __truediv__(self, o):
        return self._op("div", o, lambda a, b: a / b)

    __radd__ = __add__
    __rmul__ = __mul__


def _hamilton(p, q):
    a, b, c, d = p
    s, x, y, z = q
    return [a * s - b * x - c * y - d * z, a * x + b * s + c * z - d * y,
            a * y - b * z + c * s + d * x, a * z + b * y - c * x + d * s]


def _matmul(A, B):
    return [A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j]
            for i in range(3) for j in range(3)]


def _instrumented(f, n_args):
    Counted.tally = {"mul": 0, "add": 0, "div": 0}
    f(*[[Counted(1.0) for _ in range(k)] for k in n_args])
    return dict(Counted.tally)


@pytest.mark.parametrize("formula, n_args", [(_hamilton, (4, 4)), (_matmul, (9, 9))])
def test_operation_count_against_instrumented_arithmetic(formula, n_args):
    symbols = [list(sp.symbols(f"a{i}_0:{k}", real=True)) for i, k in enumerate(n_args)]
    count = plotting.operation_count(formula(*symbols))
    assert {k: count[k] for k in ("mul", "add", "div")} == _instrumented(formula, n_args)
    assert count["func"] == 0


def test_operation_count_known_values():
    p, q = Quaternion(*sp.symbols("p0:4", real=True)), Quaternion(*sp.symbols("q0:4", real=True))
    pq = p * q
    assert plotting.operation_count([pq.a, pq.b, pq.c, pq.d]) == {"mul": 16, "add": 12, "div": 0, "func": 0}
    A = sp.Matrix(3, 3, sp.symbols("a0:9", real=True))
    B = sp.Matrix(3, 3, sp.symbols("b0:9", real=True))
    assert plotting.operation_count(list(A * B)) == {"mul": 27, "add": 18, "div": 0, "func": 0}
    assert plotting.operation_count(list(A * sp.Matrix(sp.symbols("v0:3")))) == {
        "mul": 9, "add": 6, "div": 0, "func": 0}


def test_operation_count_rules():
    a, b, c = sp.symbols("a b c", real=True)
    assert plotting.operation_count([-a]) == {"mul": 0, "add": 0, "div": 0, "func": 0}
    assert plotting.operation_count([a**3]) == {"mul": 2, "add": 0, "div": 0, "func": 0}
    assert plotting.operation_count([a / (b * c)]) == {"mul": 1, "add": 0, "div": 1, "func": 0}
    assert plotting.operation_count([sp.sin(a * b) + sp.sqrt(c)]) == {
        "mul": 1, "add": 1, "div": 0, "func": 2}
    assert plotting.operation_count([3 * a * b]) == {"mul": 2, "add": 0, "div": 0, "func": 0}
    with pytest.raises(ValueError, match="cannot count"):
        plotting.operation_count([sp.Integral(a, a)])


# --- best_times -------------------------------------------------------------------------------

def test_best_times_alternates_and_keeps_the_minimum():
    log = []
    cases = {"a": lambda: log.append("a"), "b": lambda: log.append("b")}
    times = plotting.best_times(cases, repeat=3, number=2)
    assert log == ["a", "a", "b", "b"] * 3
    assert set(times) == {"a", "b"} and all(t > 0 for t in times.values())
    with pytest.raises(ValueError, match="at least 1"):
        plotting.best_times(cases, repeat=0)


# --- repairs ----------------------------------------------------------------------------------

def _drifted(n=50, size=1e-3, seed=4):
    rng = np.random.default_rng(seed)
    return qt.to_matrix(rng.normal(size=(n, 4))) + size * rng.normal(size=(n, 3, 3))


def test_nearest_rotation_against_scipy_polar():
    M = _drifted()
    expected = np.array([scipy.linalg.polar(m)[0] for m in M])
    assert np.abs(plotting.nearest_rotation(M) - expected).max() < 1e-13


def test_nearest_rotation_of_a_reflection_is_a_rotation():
    R = plotting.nearest_rotation(np.diag([1.0, 1.0, -0.5]))
    assert np.isclose(np.linalg.det(R), 1.0)
    assert plotting.orthogonality_error(R) < 1e-15


def test_gram_schmidt_against_qr():
    M = _drifted()
    Q, Rq = np.linalg.qr(M)
    Q = Q * np.sign(np.diagonal(Rq, axis1=-2, axis2=-1))[:, None, :]  # positive diagonal
    G = plotting.gram_schmidt(M)
    assert np.abs(G - Q).max() < 1e-13
    assert np.allclose(np.linalg.det(G), 1.0)
    first = M[:, :, 0] / np.linalg.norm(M[:, :, 0], axis=1, keepdims=True)
    assert np.abs(G[:, :, 0] - first).max() < 1e-15


def test_inputs_not_modified():
    M = _drifted()
    before = M.copy()
    plotting.gram_schmidt(M)
    plotting.nearest_rotation(M)
    plotting.orthogonality_error(M)
    assert np.array_equal(M, before)


def test_orthogonality_error():
    assert plotting.orthogonality_error(np.eye(3)) == 0.0
    assert np.isclose(plotting.orthogonality_error(2 * np.eye(3)), 3 * np.sqrt(3))


def test_repair_errors():
    sizes = np.logspace(-10, -2, 5)
    r = plotting.repair_errors(sizes, samples=50)
    assert np.allclose(r["matrix error"] / sizes, 2.0, rtol=0.02)
    assert np.allclose(r["norm error"] / sizes, 1.0, rtol=1e-4)
    slope = np.polyfit(np.log(sizes), np.log(r["Gram-Schmidt"]), 1)[0]
    assert 0.95 < slope < 1.05
    assert r["SVD"].max() < 1e-14
    assert r["normalise"].max() < 1e-15


# --- chains -----------------------------------------------------------------------------------

def _factors(n, seed=5):
    q = qt.from_rotvec(np.random.default_rng(seed).normal(scale=0.05, size=(n, 3)))
    return q, qt.to_matrix(q)


def test_compose_chain_against_package_loop():
    q, R = _factors(40)
    pq, pR = [np.array([1.0, 0, 0, 0])], [np.eye(3)]
    for qi, Ri in zip(q, R):
        pq.append(qt.mul(pq[-1], qi))
        pR.append(pR[-1] @ Ri)
    assert np.abs(plotting.compose_chain(q, "quaternion", 10) - np.array(pq[10::10])).max() < 1e-15
    assert np.abs(plotting.compose_chain(R, "matrix", 10) - np.array(pR[10::10])).max() < 1e-15


def _mpmath_chain(f, kind, every):
    mpmath.mp.dps = 40
    kept = []
    if kind == "quaternion":
        p = [mpmath.mpf(1), mpmath.mpf(0), mpmath.mpf(0), mpmath.mpf(0)]
        for k, row in enumerate(f.tolist(), start=1):
            s, x, y, z = (mpmath.mpf(v) for v in row)
            a, b, c, d = p
            p = [a * s - b * x - c * y - d * z, a * x + b * s + c * z - d * y,
                 a * y - b * z + c * s + d * x, a * z + b * y - c * x + d * s]
            if k % every == 0:
                kept.append([float(v) for v in p])
    else:
        P = mpmath.eye(3)
        for k, m in enumerate(f.tolist(), start=1):
            P = P * mpmath.matrix(m)
            if k % every == 0:
                kept.append([[float(P[i, j]) for j in range(3)] for i in range(3)])
    return np.array(kept)


@pytest.mark.parametrize("kind", ["quaternion", "matrix"])
def test_reference_chain_against_mpmath(kind):
    q, R = _factors(300)
    f = q if kind == "quaternion" else R
    exact = _mpmath_chain(f, kind, 50)
    assert np.abs(plotting.reference_chain(f, kind, 50) - exact).max() <= 2.3e-16
    assert np.abs(_figures_choosing._decimal_chain(f, kind, 50) - exact).max() <= 2.3e-16


def test_chain_arguments_checked():
    q, R = _factors(10)
    with pytest.raises(ValueError, match="kind"):
        plotting.compose_chain(q, "euler")
    with pytest.raises(ValueError, match="shape"):
        plotting.compose_chain(R, "quaternion")
    with pytest.raises(ValueError, match="divide"):
        plotting.reference_chain(q, "quaternion", 3)


def test_drift_experiment_small():
    chain = plotting.drift_experiment(steps=2000, every=100)
    assert np.array_equal(chain["step"], np.arange(100, 2001, 100))
    for key, values in chain.items():
        assert values.shape == (20,)
        if key != "step":
            assert np.all(values >= 0) and values.max() < 1e-13, key


# --- jacobians --------------------------------------------------------------------------------

def test_jacobian_euler_against_rate_matrix():
    rng = np.random.default_rng(6)
    for yaw, pitch, roll in rng.uniform(-1.2, 1.2, size=(5, 3)):
        sv = plotting.jacobian_singular_values(
            lambda p: qt.to_matrix(qt.from_euler("ZYX", p)), [yaw, pitch, roll])
        E = np.array([[-np.sin(pitch), 0.0, 1.0],
                      [np.cos(pitch) * np.sin(roll), np.cos(roll), 0.0],
                      [np.cos(pitch) * np.cos(roll), -np.sin(roll), 0.0]])
        expected = np.sqrt(2) * np.linalg.svd(E, compute_uv=False)
        assert np.allclose(sv, expected, rtol=1e-7, atol=1e-8)
    locked = plotting.jacobian_singular_values(lambda p: qt.to_matrix(qt.from_euler("ZYX", p)),
                                               [0.4, np.pi / 2, 0.3])
    assert locked[-1] < 1e-8 < locked[-2]


@pytest.mark.parametrize("length", [0.5, 2.0, np.pi, 5.0])
def test_jacobian_rotvec_against_closed_form(length):
    direction = np.array([2.0, 3.0, 6.0]) / 7.0
    sv = plotting.jacobian_singular_values(lambda p: qt.to_matrix(qt.from_rotvec(p)),
                                           length * direction)
    side = 2 * np.sin(length / 2) / length
    assert np.allclose(sv, np.sqrt(2) * np.array([1.0, side, side]), rtol=1e-7, atol=1e-8)


def test_jacobian_quaternion_has_one_null_direction():
    q = qt.from_rotvec([0.3, -0.2, 0.5])
    sv = plotting.jacobian_singular_values(qt.to_matrix, q)
    assert np.allclose(sv[:3], 2 * np.sqrt(2)) and sv[3] < 1e-8


def test_jacobian_arguments_checked():
    with pytest.raises(ValueError, match="1-d"):
        plotting.jacobian_singular_values(lambda p: p, np.zeros((2, 2)))


# --- readback and its figure ------------------------------------------------------------------

ANGLES = np.linspace(0.0, 2 * np.pi, 361)


def test_readback_values_and_jumps():
    values = plotting.readback(ANGLES)
    q = qt.from_axis_angle([0.0, 1.0, 0.0], ANGLES)
    assert np.array_equal(values["quaternion"], q)
    assert np.abs(values["matrix"] - qt.to_matrix(q).reshape(-1, 9)).max() == 0
    steps = plotting.largest_steps(values)
    assert steps["matrix"][0] < np.radians(1.0) * 1.0001
    assert steps["quaternion"] == (pytest.approx(1 + np.cos(np.radians(0.5)), abs=1e-12), 181)
    assert steps["rotation vector"][1] == 181
    assert steps["rotation vector"][0] == pytest.approx(2 * np.pi - np.radians(1.0), abs=1e-9)
    euler_step = np.abs(np.diff(values["Euler angles"], axis=0)).max(axis=1)
    # the locks at 90° and 270° are sampled exactly; there to_euler sets the roll to zero
    assert set(np.flatnonzero(euler_step > 1.0) + 1) == {91, 181, 270}


def test_readback_figure_draws_the_readback():
    fig = plotting.readback_figure()
    values = plotting.readback(ANGLES)
    assert to_rgba(fig.get_facecolor())[3] == 1.0
    axes = fig.axes
    assert len(axes) == 4
    for ax, (name, v) in zip(axes, values.items()):
        lines = [line for line in ax.get_lines() if line.get_gid() == name]
        assert len(lines) == v.shape[1], name
        assert to_rgba(ax.get_facecolor())[3] == 1.0
        scale = np.degrees(1.0) if name == "Euler angles" else 1.0
        for line, column in zip(lines, v.T):
            y = line.get_ydata()
            assert np.allclose(y[~np.isnan(y)], scale * column)
        gaps = sum(int(np.isnan(line.get_ydata()).sum()) for line in lines)
        assert (gaps == 0) == (name == "matrix"), name
    assert list(axes[-1].get_xticks()) == [0, 90, 180, 270, 360]


def test_drift_figure_draws_its_data():
    chain = plotting.drift_experiment(steps=2000, every=100)
    repair = plotting.repair_errors(np.logspace(-8, -2, 4), samples=20)
    fig = plotting.drift_figure(chain, repair)
    top, middle, bottom = fig.axes
    assert to_rgba(fig.get_facecolor())[3] == 1.0
    ortho = next(line for line in top.get_lines() if line.get_gid() == "orthogonality")
    assert np.array_equal(ortho.get_xdata(), chain["step"])
    assert np.array_equal(ortho.get_ydata(), chain["orthogonality"])
    for name in ("matrix, Gram-Schmidt", "matrix, SVD", "quaternion, normalised"):
        line = next(line for line in middle.get_lines() if line.get_gid() == name)
        assert np.array_equal(line.get_ydata(), np.maximum(chain[name], 1e-17))
    gs = next(line for line in bottom.get_lines() if line.get_gid() == "Gram-Schmidt")
    assert np.array_equal(gs.get_xdata(), repair["matrix error"])
    assert np.array_equal(gs.get_ydata(), repair["Gram-Schmidt"])
