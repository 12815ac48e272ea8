"""rotors.book.compare, the measurements of chapter 10: the operation counter against instrumented
arithmetic; the repairs against scipy and numpy; the chains against mpmath; the Jacobians
against closed forms; the read-back against the conversions it is made of. No timing is
asserted: only how the timer runs the cases."""

from __future__ import annotations

import time
import warnings

import mpmath
import numpy as np
import pytest
import scipy.linalg
import sympy as sp
from scipy.spatial.transform import Rotation
from sympy.algebras.quaternion import Quaternion

from rotors import quaternion as qt
from rotors.book import _chains, compare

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
    count = compare.operation_count(formula(*symbols))
    assert {k: count[k] for k in ("mul", "add", "div")} == _instrumented(formula, n_args)
    assert count["func"] == 0


def test_operation_count_known_values():
    p, q = Quaternion(*sp.symbols("p0:4", real=True)), Quaternion(*sp.symbols("q0:4", real=True))
    pq = p * q
    assert compare.operation_count([pq.a, pq.b, pq.c, pq.d]) == {"mul": 16, "add": 12, "div": 0, "func": 0}
    A = sp.Matrix(3, 3, sp.symbols("a0:9", real=True))
    B = sp.Matrix(3, 3, sp.symbols("b0:9", real=True))
    assert compare.operation_count(list(A * B)) == {"mul": 27, "add": 18, "div": 0, "func": 0}
    assert compare.operation_count(list(A * sp.Matrix(sp.symbols("v0:3")))) == {
        "mul": 9, "add": 6, "div": 0, "func": 0}


def test_operation_count_rules():
    a, b, c = sp.symbols("a b c", real=True)
    assert compare.operation_count([-a]) == {"mul": 0, "add": 0, "div": 0, "func": 0}
    assert compare.operation_count([a**3]) == {"mul": 2, "add": 0, "div": 0, "func": 0}
    assert compare.operation_count([a / (b * c)]) == {"mul": 1, "add": 0, "div": 1, "func": 0}
    assert compare.operation_count([sp.sin(a * b) + sp.sqrt(c)]) == {
        "mul": 1, "add": 1, "div": 0, "func": 2}
    assert compare.operation_count([3 * a * b]) == {"mul": 2, "add": 0, "div": 0, "func": 0}
    with pytest.raises(ValueError, match="cannot count"):
        compare.operation_count([sp.Integral(a, a)])


# --- best_times -------------------------------------------------------------------------------

def test_best_times_alternates_and_keeps_the_minimum():
    log = []
    cases = {"a": lambda: log.append("a"), "b": lambda: log.append("b")}
    times = compare.best_times(cases, repeat=3, number=2)
    assert log == ["a", "a", "b", "b"] * 3
    assert set(times) == {"a", "b"} and all(t > 0 for t in times.values())
    with pytest.raises(ValueError, match="at least 1"):
        compare.best_times(cases, repeat=0)


# --- repairs ----------------------------------------------------------------------------------

def _drifted(n=50, size=1e-3, seed=4):
    rng = np.random.default_rng(seed)
    return qt.to_matrix(rng.normal(size=(n, 4))) + size * rng.normal(size=(n, 3, 3))


def test_nearest_rotation_against_scipy_polar():
    M = _drifted()
    expected = np.array([scipy.linalg.polar(m)[0] for m in M])
    assert np.abs(qt.nearest_rotation(M) - expected).max() < 1e-13


def test_nearest_rotation_of_a_reflection_is_a_rotation():
    R = qt.nearest_rotation(np.diag([1.0, 1.0, -0.5]))
    assert np.isclose(np.linalg.det(R), 1.0)
    assert compare.orthogonality_error(R) < 1e-15


def test_gram_schmidt_against_qr():
    M = _drifted()
    Q, Rq = np.linalg.qr(M)
    Q = Q * np.sign(np.diagonal(Rq, axis1=-2, axis2=-1))[:, None, :]  # positive diagonal
    G = qt.gram_schmidt(M)
    assert np.abs(G - Q).max() < 1e-13
    assert np.allclose(np.linalg.det(G), 1.0)
    first = M[:, :, 0] / np.linalg.norm(M[:, :, 0], axis=1, keepdims=True)
    assert np.abs(G[:, :, 0] - first).max() < 1e-15


def test_inputs_not_modified():
    M = _drifted()
    before = M.copy()
    qt.gram_schmidt(M)
    qt.nearest_rotation(M)
    compare.orthogonality_error(M)
    assert np.array_equal(M, before)


def test_orthogonality_error():
    assert compare.orthogonality_error(np.eye(3)) == 0.0
    assert np.isclose(compare.orthogonality_error(2 * np.eye(3)), 3 * np.sqrt(3))


def test_repair_errors():
    sizes = np.logspace(-10, -2, 5)
    r = compare.repair_errors(sizes, samples=50)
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
    assert np.abs(compare.compose_chain(q, "quaternion", 10) - np.array(pq[10::10])).max() < 1e-15
    assert np.abs(compare.compose_chain(R, "matrix", 10) - np.array(pR[10::10])).max() < 1e-15


def _mpmath_chain(f, kind, every):
    # 40 digits here only: a global mp.dps = 40 left the 50-digit oracles of later tests at 40
    with mpmath.workdps(40):
        return _mpmath_products(f, kind, every)


def _mpmath_products(f, kind, every):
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
    assert np.abs(compare.reference_chain(f, kind, 50) - exact).max() <= 2.3e-16
    assert np.abs(_chains._decimal_chain(f, kind, 50) - exact).max() <= 2.3e-16


def test_chain_arguments_checked():
    q, R = _factors(10)
    with pytest.raises(ValueError, match="kind"):
        compare.compose_chain(q, "euler")
    with pytest.raises(ValueError, match="shape"):
        compare.compose_chain(R, "quaternion")
    with pytest.raises(ValueError, match="divide"):
        compare.reference_chain(q, "quaternion", 3)


def test_drift_experiment_small():
    chain = compare.drift_experiment(steps=2000, every=100)
    assert np.array_equal(chain["step"], np.arange(100, 2001, 100))
    for key, values in chain.items():
        assert values.shape == (20,)
        if key != "step":
            assert np.all(values >= 0) and values.max() < 1e-13, key


# --- jacobians --------------------------------------------------------------------------------

def test_jacobian_euler_against_rate_matrix():
    rng = np.random.default_rng(6)
    for yaw, pitch, roll in rng.uniform(-1.2, 1.2, size=(5, 3)):
        sv = compare.jacobian_singular_values(
            lambda p: qt.to_matrix(qt.from_euler("ZYX", p)), [yaw, pitch, roll])
        E = np.array([[-np.sin(pitch), 0.0, 1.0],
                      [np.cos(pitch) * np.sin(roll), np.cos(roll), 0.0],
                      [np.cos(pitch) * np.cos(roll), -np.sin(roll), 0.0]])
        expected = np.sqrt(2) * np.linalg.svd(E, compute_uv=False)
        assert np.allclose(sv, expected, rtol=1e-7, atol=1e-8)
    locked = compare.jacobian_singular_values(lambda p: qt.to_matrix(qt.from_euler("ZYX", p)),
                                               [0.4, np.pi / 2, 0.3])
    assert locked[-1] < 1e-8 < locked[-2]


@pytest.mark.parametrize("length", [0.5, 2.0, np.pi, 5.0])
def test_jacobian_rotvec_against_closed_form(length):
    direction = np.array([2.0, 3.0, 6.0]) / 7.0
    sv = compare.jacobian_singular_values(lambda p: qt.to_matrix(qt.from_rotvec(p)),
                                           length * direction)
    side = 2 * np.sin(length / 2) / length
    assert np.allclose(sv, np.sqrt(2) * np.array([1.0, side, side]), rtol=1e-7, atol=1e-8)


def test_jacobian_quaternion_has_one_null_direction():
    q = qt.from_rotvec([0.3, -0.2, 0.5])
    sv = compare.jacobian_singular_values(qt.to_matrix, q)
    assert np.allclose(sv[:3], 2 * np.sqrt(2)) and sv[3] < 1e-8


def test_jacobian_arguments_checked():
    with pytest.raises(ValueError, match="1-d"):
        compare.jacobian_singular_values(lambda p: p, np.zeros((2, 2)))


# --- readback ---------------------------------------------------------------------------------

ANGLES = np.linspace(0.0, 2 * np.pi, 361)


def test_readback_values_and_jumps():
    values = compare.readback(ANGLES)
    q = qt.from_axis_angle([0.0, 1.0, 0.0], ANGLES)
    assert np.array_equal(values["quaternion"], q)
    assert np.abs(values["matrix"] - qt.to_matrix(q).reshape(-1, 9)).max() == 0
    steps = compare.largest_steps(values)
    assert steps["matrix"][0] < np.radians(1.0) * 1.0001
    assert steps["quaternion"] == (pytest.approx(1 + np.cos(np.radians(0.5)), abs=1e-12), 181)
    assert steps["rotation vector"][1] == 181
    assert steps["rotation vector"][0] == pytest.approx(2 * np.pi - np.radians(1.0), abs=1e-9)
    euler_step = np.abs(np.diff(values["Euler angles"], axis=0)).max(axis=1)
    # the locks at 90° and 270° are sampled exactly; there to_euler sets the roll to zero
    assert set(np.flatnonzero(euler_step > 1.0) + 1) == {91, 181, 270}


# --- euler_lerp -------------------------------------------------------------------------------

Q_START = qt.from_euler("ZYX", [0.3, -0.2, 0.4])
Q_END = qt.from_euler("ZYX", [2.2, 0.6, -0.9])


def test_euler_lerp_ends_at_the_keys_and_interpolates_the_angles():
    ends = compare.euler_lerp(Q_START, Q_END, np.array([0.0, 1.0]))
    assert qt.angle_between(ends[0], Q_START) < 1e-7
    assert qt.angle_between(ends[1], Q_END) < 1e-7
    t = np.linspace(0.0, 1.0, 5)
    angles = (1 - t)[:, None] * [0.3, -0.2, 0.4] + t[:, None] * [2.2, 0.6, -0.9]
    np.testing.assert_allclose(qt.to_euler(compare.euler_lerp(Q_START, Q_END, t), "ZYX"), angles,
                               atol=1e-12)
    xyz = compare.euler_lerp(Q_START, Q_END, 0.5, seq="XYZ")
    assert qt.angle_between(xyz, compare.euler_lerp(Q_START, Q_END, 0.5)) > 1e-3


def test_euler_lerp_refuses_bad_input():
    with pytest.raises(ValueError, match="t contains NaN"):
        compare.euler_lerp(Q_START, Q_END, np.nan)
    with pytest.raises(ValueError):
        compare.euler_lerp(Q_START, Q_END, 0.5, seq="ZZY")


# --- readback, operation_count, bad matrices --------------------------------------------------------


def test_readback_of_one_angle():
    values = compare.readback(0.5)
    assert values["matrix"].shape == (9,)
    np.testing.assert_allclose(values["matrix"], qt.to_matrix(values["quaternion"]).ravel())


@pytest.mark.parametrize("f", [compare.orthogonality_error, qt.gram_schmidt, qt.nearest_rotation])
def test_matrix_repairs_refuse_nan_with_a_value_error_that_names_it(f):
    with pytest.raises(ValueError, match="NaN"):
        f(np.full((3, 3), np.nan))


def test_readback_keeps_the_shape_of_the_angles():
    values = compare.readback(np.radians([[10.0, 20.0, 30.0], [40.0, 50.0, 60.0]]))
    assert values["matrix"].shape == (2, 3, 9) and values["quaternion"].shape == (2, 3, 4)
    np.testing.assert_allclose(values["matrix"][1, 2].reshape(3, 3),
                               Rotation.from_rotvec(np.radians(60.0) * np.array([0.0, 1.0, 0.0])).as_matrix(),
                               atol=1e-15)


@pytest.mark.parametrize("f", [compare.orthogonality_error, qt.gram_schmidt, qt.nearest_rotation])
@pytest.mark.parametrize("shape", [(3,), (3, 4), (2, 3), ()])
def test_matrix_repairs_refuse_a_shape_that_is_not_3_by_3(f, shape):
    with pytest.raises(ValueError, match=r"^R must have shape \(\.\.\., 3, 3\)"):
        f(np.ones(shape))


def test_operation_count_counts_a_powers_exponent_and_not_a_zeroth_power():
    import sympy as sp

    a, b, c = sp.symbols("a b c", real=True)
    # a**(b*c): one power (a function) and the product in its exponent
    assert compare.operation_count([a ** (b * c)]) == {"add": 0, "mul": 1, "div": 0, "func": 1}
    # an unevaluated a**0 is no operation; a**3 is two products
    assert compare.operation_count([sp.Pow(a, 0, evaluate=False)])["div"] == 0
    assert compare.operation_count([sp.Pow(a, 3, evaluate=False)])["mul"] == 2


# --- operation counts, timings, jacobians, readback, drift: arguments and defaults ------------------


class Counting:
    """A number that counts the arithmetic done with it; ``x**m`` is m - 1 products of one x."""

    def __init__(self, tally: dict[str, int]):
        self.tally = tally

    def _op(self, kind: str) -> Counting:
        self.tally[kind] += 1
        return self

    def __add__(self, other):
        return self._op("add")

    __radd__ = __sub__ = __rsub__ = __add__

    def __mul__(self, other):
        return self._op("mul")

    __rmul__ = __mul__

    def __truediv__(self, other):
        return self._op("div")

    __rtruediv__ = __truediv__

    def __pow__(self, m: int):
        assert isinstance(m, int) and m >= 1
        for _ in range(m - 1):
            self._op("mul")
        return self


FORMULAS = [
    lambda a, b, c: [a * (b + c)],  # a sum inside a product
    lambda a, b, c: [a / (b + c)],  # a sum in a denominator
    lambda a, b, c: [a / b**2],  # a power in a denominator: one product and one quotient
    lambda a, b, c: [a / (b + c) ** 3],
    lambda a, b, c: [1 / b],  # a reciprocal alone
    lambda a, b, c: [1 / a, 1 / b, 1 / c],
    lambda a, b, c: [1 / (a + b) ** 2],
    lambda a, b, c: [c**3, a * b, c**2],  # powers after other products: the counts add up
    lambda a, b, c: [(a + b / c**2) / (a - c) ** 3 + 1 / (b * c)],
]


@pytest.mark.parametrize("formula", FORMULAS, ids=range(len(FORMULAS)))
def test_operation_count_of_quotients_and_powers_against_counting_arithmetic(formula):
    tally = {"mul": 0, "add": 0, "div": 0}
    formula(*(Counting(tally) for _ in range(3)))
    count = compare.operation_count(formula(*sp.symbols("a b c", real=True)))
    assert count == dict(tally, func=0)


def test_operation_count_names_what_it_cannot_count():
    a = sp.Symbol("a")
    with pytest.raises(ValueError, match=r"^operation_count cannot count Integral: Integral\(a, a\)$"):
        compare.operation_count([1 + sp.Integral(a, a)])


def test_best_times_runs_its_documented_default_rounds():
    """``repeat=7`` rounds of ``number=10`` calls by default (its signature), and one of each is allowed."""
    calls = []
    compare.best_times({"a": lambda: calls.append(1)})
    assert len(calls) == 7 * 10
    calls.clear()
    assert set(compare.best_times({"a": lambda: calls.append(1)}, repeat=1, number=1)) == {"a"}
    assert len(calls) == 1


@pytest.mark.parametrize("repeat, number", [(0, 1), (1, 0), (-2, 5)])
def test_best_times_rejects_fewer_than_one(repeat, number):
    with pytest.raises(ValueError, match=rf"^repeat and number must be at least 1, got {repeat} and {number}$"):
        compare.best_times({"a": lambda: None}, repeat=repeat, number=number)


def test_best_times_is_the_time_of_one_call():
    """A case that sleeps 2 ms takes at least 2 ms a call, and not the time of all 4 calls."""
    t = compare.best_times({"sleep": lambda: time.sleep(0.002)}, repeat=2, number=4)["sleep"]
    assert 0.002 <= t < 0.008


def test_jacobian_singular_values_of_integer_parameters():
    """Integer parameters are a point like any other: the step is not truncated to 0."""
    f = lambda p: [p[0] + p[1], 2 * p[2], p[0] + p[1]]  # noqa: E731
    np.testing.assert_allclose(compare.jacobian_singular_values(f, [1, 2, 3]), [2.0, 2.0, 0.0], atol=1e-8)


def test_operation_count_of_a_first_power_written_out():
    """x**m costs m - 1 products: nothing for an unevaluated x**1 (sympy keeps it as written)."""
    a, b = sp.symbols("a b", real=True)
    first = sp.Pow(a, 1, evaluate=False)
    assert compare.operation_count([first]) == {"mul": 0, "add": 0, "div": 0, "func": 0}
    assert compare.operation_count([sp.Mul(first, b, evaluate=False)]) == {"mul": 1, "add": 0, "div": 0, "func": 0}


def test_jacobian_singular_values_rejects_a_step_of_zero():
    f = lambda p: p  # noqa: E731
    with pytest.raises(ValueError, match=r"^x must be a 1-d parameter vector and step positive, got \(2,\), 0\.0$"):
        compare.jacobian_singular_values(f, [1.0, 2.0], step=0.0)
    with pytest.raises(ValueError, match=r"got \(2, 1\), 1e-06$"):
        compare.jacobian_singular_values(f, [[1.0], [2.0]])


def test_repair_errors_norm_error_is_the_size():
    """(1 + delta) q of a unit q has norm error delta exactly, for every size (|1 - delta| would not)."""
    sizes = [1e-6, 0.5, 3.0]
    r = compare.repair_errors(sizes, samples=5)
    np.testing.assert_allclose(r["norm error"], sizes, rtol=1e-9)
    assert np.all(r["normalise"] < 1e-15)


def test_repair_errors_defaults_are_those_of_its_signature():
    """200 samples and seed 11 by default: chapter 10 prints these numbers."""
    r = compare.repair_errors([1e-3])
    for key, value in compare.repair_errors([1e-3], samples=200, seed=11).items():
        np.testing.assert_array_equal(r[key], value)
    assert not np.array_equal(compare.repair_errors([1e-3], samples=201)["Gram-Schmidt"], r["Gram-Schmidt"])


def test_readback_against_scipy():
    """The default sequence is intrinsic ZYX (scipy's upper case), the quaternion canonical."""
    from scipy.spatial.transform import Rotation

    axis = np.array([1.0, 2.0, 3.0]) / np.sqrt(14.0)
    angles = np.radians([10.0, 50.0, 120.0])
    values = compare.readback(angles, axis=[1.0, 2.0, 3.0])
    r = Rotation.from_rotvec(axis * angles[:, None])
    np.testing.assert_allclose(values["Euler angles"], r.as_euler("ZYX"), atol=1e-14)
    np.testing.assert_allclose(values["rotation vector"], r.as_rotvec(), atol=1e-14)
    np.testing.assert_allclose(values["quaternion"], r.as_quat(scalar_first=True, canonical=True), atol=1e-15)
    np.testing.assert_allclose(values["matrix"], r.as_matrix().reshape(3, 9), atol=1e-15)
    xyz = compare.readback(angles, axis=[1.0, 2.0, 3.0], seq="xyz")["Euler angles"]
    np.testing.assert_allclose(xyz, r.as_euler("xyz"), atol=1e-14)


def test_readback_silences_only_the_gimbal_lock(monkeypatch):
    """The lock is expected and caught; any other warning on the way still reaches the caller."""
    from rotors import quaternion as qt

    real = qt.to_euler

    def to_euler_that_also_warns(q, seq):
        warnings.warn("something else", UserWarning, stacklevel=2)
        return real(q, seq)

    monkeypatch.setattr(compare.quaternion, "to_euler", to_euler_that_also_warns)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        compare.readback(np.radians([0.0, 90.0]))  # through the lock of ZYX
    assert [w.category for w in caught] == [UserWarning]


def test_drift_experiment_returns_what_it_documents():
    """Every documented key; the references are the exact products rounded once, so their
    constraint errors stay at rounding level; one kept row per step when every = 1."""
    chain = compare.drift_experiment(steps=30, every=1, seed=5)
    assert set(chain) == {"step", "orthogonality", "norm", "reference orthogonality", "reference norm",
                          "quaternion, normalised", "matrix, Gram-Schmidt", "matrix, SVD"}
    np.testing.assert_array_equal(chain["step"], np.arange(1, 31))
    assert all(v.shape == (30,) for v in chain.values())
    assert chain["reference norm"].max() <= 2.3e-16
    assert chain["reference orthogonality"].max() <= 1e-15


def test_drift_experiment_is_reproducible_from_its_seed():
    a = compare.drift_experiment(steps=20, every=10, seed=3)
    b = compare.drift_experiment(steps=20, every=10, seed=3)
    c = compare.drift_experiment(steps=20, every=10, seed=4)
    for key in a:
        np.testing.assert_array_equal(a[key], b[key])
    assert not np.array_equal(a["matrix, SVD"], c["matrix, SVD"])


def test_drift_experiment_defaults_are_those_of_its_signature():
    """every = 100 and seed = 10 by default (chapter 10 relies on the seed for its numbers)."""
    a = compare.drift_experiment(steps=200)
    np.testing.assert_array_equal(a["step"], [100, 200])
    b = compare.drift_experiment(steps=200, every=100, seed=10, scale=0.01)
    for key in a:
        np.testing.assert_array_equal(a[key], b[key])


def test_matrix_measures_and_repairs_work_in_float64_whatever_the_input_type():
    """A float32 matrix (stored single precision, say) is measured and repaired at its exact
    values in float64: the answers are those for the same numbers given as float64."""
    rng = np.random.default_rng(7)
    from rotors import quaternion as qt

    M32 = (qt.to_matrix(qt.normalize(rng.normal(size=(4, 4)))) + 1e-3 * rng.normal(size=(4, 3, 3))).astype(np.float32)
    M64 = M32.astype(np.float64)
    np.testing.assert_array_equal(compare.orthogonality_error(M32), compare.orthogonality_error(M64))
    R = qt.nearest_rotation(M32)
    assert R.dtype == np.float64
    np.testing.assert_array_equal(R, qt.nearest_rotation(M64))
    np.testing.assert_allclose(compare.orthogonality_error(R), 0.0, atol=2e-15)
    G = qt.gram_schmidt(M32)
    assert G.dtype == np.float64
    np.testing.assert_array_equal(G, qt.gram_schmidt(M64))


@pytest.mark.parametrize("f", [compare.orthogonality_error, qt.gram_schmidt, qt.nearest_rotation],
                         ids=["orthogonality_error", "gram_schmidt", "nearest_rotation"])
@pytest.mark.parametrize(
    "R, message",
    [
        (np.where(np.eye(3) > 0, np.nan, 0.0), r"^R contains NaN or infinity( \(first at .+\))?$"),
        (np.stack([np.eye(3), np.full((3, 3), -np.inf)]), r"^R contains NaN or infinity( \(first at .+\))?$"),
        ([["1", "0", "0"]] * 3, r"^R must be real numbers, got strings of shape \(3, 3\)$"),
        (np.eye(4), r"^R must have shape \(\.\.\., 3, 3\), got shape \(4, 4\)$"),
    ],
)
def test_matrix_measures_and_repairs_name_R_in_their_errors(f, R, message):
    with pytest.raises(ValueError, match=message):
        f(R)


def test_drift_experiment_runs_with_the_defaults_of_its_signature():
    # 100_000 steps kept every 100: the default step count must be a multiple of the default
    # every (0.5 s)
    chain = compare.drift_experiment()
    np.testing.assert_array_equal(chain["step"], np.arange(100, 100_001, 100))
    assert all(v.shape == (1000,) for v in chain.values())
    assert all(np.isfinite(v).all() for v in chain.values())
    assert chain["orthogonality"][-1] < 1e-11  # rounding drift, not a broken chain
