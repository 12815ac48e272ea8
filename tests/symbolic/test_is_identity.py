"""rotors.symbolic.is_identity: true identities are proved, false ones are rejected.

Both of its gates are tested on their own as well, because each hides the other: a false
identity is normally stopped by the numerical gate before the algebra ever sees it. Matrices
and quaternions are decided entry by entry, so one false entry in any position makes the answer
False, whether the numbers see it or only the algebra does. Also here: the helpers ``vector``
and ``quaternion``, constants that only simplify to zero, symbols only one side or an
assumption mentions, and sides whose denominator is zero wherever the constraints hold.
"""

import re

import numpy as np
import pytest
import sympy as sp
from sympy.algebras.quaternion import Quaternion

from rotors import symbolic
from rotors.symbolic import _algebraically_zero, is_identity, quaternion, vector
from rotors.symbolic._sampling import _numerically_equal
from rotors.symbolic import _sampling
from rotors.symbolic import _sides

a, b, t = sp.symbols("a b theta", real=True)
k, v, w = vector("k"), vector("v"), vector("w")


def match(text: str) -> str:
    """A pattern matching exactly ``text``."""
    return f"^{re.escape(text)}$"


def z(angle):
    return sp.cos(angle) + sp.I * sp.sin(angle)


def rodrigues(vec, axis, angle):
    return vec * sp.cos(angle) + axis.cross(vec) * sp.sin(angle) + axis * axis.dot(vec) * (1 - sp.cos(angle))


def sandwich(angle):
    q = quaternion(sp.cos(angle), k * sp.sin(angle))
    return q * quaternion(0, v) * quaternion(sp.cos(angle), -k * sp.sin(angle))


TRUE = [
    ("rotors add angles", z(a) * z(b), z(a + b), ()),
    ("30 + 60 = 90 degrees", z(sp.pi / 6) * z(sp.pi / 3), z(sp.pi / 2), ()),
    ("de Moivre, n = 5", z(a) ** 5, z(5 * a), ()),
    ("inverse rotor is the conjugate", 1 / z(a), z(-a), ()),
    ("Euler's formula", sp.exp(sp.I * a), z(a), ()),
    ("double angle", sp.sin(2 * a), 2 * sp.sin(a) * sp.cos(a), ()),
    ("half angle", sp.sin(a / 2) ** 2, (1 - sp.cos(a)) / 2, ()),
    ("thirds", sp.cos(a), 4 * sp.cos(a / 3) ** 3 - 3 * sp.cos(a / 3), ()),
    ("tangent", sp.tan(a) * sp.cos(a), sp.sin(a), ()),
    ("polynomial times trig", a * sp.sin(2 * a), 2 * a * sp.sin(a) * sp.cos(a), ()),
    ("nonlinear argument", sp.sin(a * b) ** 2 + sp.cos(a * b) ** 2, 1, ()),
    ("ij = k", quaternion(0, sp.Matrix([1, 0, 0])) * quaternion(0, sp.Matrix([0, 1, 0])), quaternion(0, sp.Matrix([0, 0, 1])), ()),
    ("pure product", quaternion(0, v) * quaternion(0, w), quaternion(-v.dot(w), v.cross(w)), ()),
    ("unit length", k.dot(k), 1, (k,)),
    ("Lagrange identity", v.cross(w).dot(v.cross(w)), v.dot(v) * w.dot(w) - v.dot(w) ** 2, ()),
    ("Rodrigues keeps length", rodrigues(v, k, t).dot(rodrigues(v, k, t)), v.dot(v), (k,)),
    ("sandwich is Rodrigues at twice the angle", sandwich(t / 2), quaternion(0, rodrigues(v, k, t)), (k,)),
    ("sympy's from_axis_angle normalises a unit axis to itself",
     Quaternion.from_axis_angle(tuple(k), t) * quaternion(0, v) * Quaternion.from_axis_angle(tuple(k), t).conjugate(),
     quaternion(0, rodrigues(v, k, t)), (k,)),
    ("unit quaternion: q q* = 1", quaternion(a, v) * quaternion(a, -v), quaternion(1, sp.zeros(3, 1)), (sp.Matrix([a, *v]),)),
    ("q times its inverse is 1", Quaternion(a, *v) * Quaternion(a, *v).inverse(), Quaternion(1, 0, 0, 0), ()),
    ("hyperbolic Pythagoras", sp.cosh(a) ** 2 - sp.sinh(a) ** 2, 1, ()),
    ("constant trigonometry", a * (sp.sin(1) ** 2 + sp.cos(1) ** 2), a, ()),
    ("cancellation beyond 40 digits", (a + 10**30) ** 2 - 10**60 - 2 * 10**30 * a, a**2, ()),
    ("a huge multiple", sp.sin(200 * a) ** 2 + sp.cos(200 * a) ** 2, 1, ()),
    ("an unevaluated constant angle", sp.sin(a + sp.pi / 7), sp.sin(a) * sp.cos(sp.pi / 7) + sp.cos(a) * sp.sin(sp.pi / 7), ()),
    ("mixed rational multiples", sp.cos(a / 3 + b / 2), sp.cos(a / 3) * sp.cos(b / 2) - sp.sin(a / 3) * sp.sin(b / 2), ()),
    ("floats are their exact values", 0.5 * a + 0.25, (2 * a + 1) / 4, ()),
]

FALSE = [
    ("angle difference for sum", z(a) * z(b), z(a - b), ()),
    ("wrong sign in the sum rule", sp.sin(a + b), sp.sin(a) * sp.cos(b) - sp.cos(a) * sp.sin(b), ()),
    ("30 + 60 = 60", z(sp.pi / 6) * z(sp.pi / 3), z(sp.pi / 3), ()),
    ("ji = k", quaternion(0, sp.Matrix([0, 1, 0])) * quaternion(0, sp.Matrix([1, 0, 0])), quaternion(0, sp.Matrix([0, 0, 1])), ()),
    ("commuting quaternions", quaternion(0, v) * quaternion(0, w), quaternion(0, w) * quaternion(0, v), ()),
    ("unit length without the constraint", k.dot(k), 1, ()),
    ("sandwich without unit axis", sandwich(t / 2), quaternion(0, rodrigues(v, k, t)), ()),
    ("theta in place of 2 theta", sandwich(t), quaternion(0, rodrigues(v, k, t)), (k,)),
    ("sign of the cross term", sandwich(t / 2), quaternion(0, rodrigues(v, -k, t)), (k,)),
    ("a tiny constant", a, a + sp.Rational(1, 10**30), ()),
    ("unit quaternion needs its constraint", quaternion(a, v) * quaternion(a, -v), quaternion(1, sp.zeros(3, 1)), ()),
    ("half angle sign", sp.sin(a / 2) ** 2, (1 + sp.cos(a)) / 2, ()),
]


# Differences below the 60-digit numeric tolerance: only the exact algebra can reject these.
BEYOND_DIGITS = [
    ("a constant below the numeric tolerance", a, a + sp.Rational(1, 10**45), ()),
    ("arctangent of a huge number is not pi/2", sp.atan(10**150), sp.pi / 2, ()),
    ("arctangent plus a symbol", a + sp.atan(10**150), a + sp.pi / 2, ()),
    ("pi is not its 150-digit value", sp.pi, sp.N(sp.pi, 150), ()),
    ("a coefficient equal to 1/2 only after simplification",
     a + sp.Rational(1, 10**50) * sp.sin(a * sp.sin(2) / (sp.sin(1) * sp.cos(1)) / 2), a, ()),
    ("a float below the tolerance", (a + 1) * (a + 1e-45), a**2 + a + 1e-45, ()),
]


@pytest.mark.parametrize("name, lhs, rhs, unit", BEYOND_DIGITS, ids=[c[0] for c in BEYOND_DIGITS])
def test_differences_beyond_60_digits_are_rejected_by_the_algebra(name, lhs, rhs, unit):
    assert _numerically_equal(_pairs(lhs, rhs), _units(unit))  # the numbers cannot tell...
    assert is_identity(lhs, rhs, unit=unit) is False  # ...so the exact step must


@pytest.mark.parametrize("name, lhs, rhs, unit", TRUE, ids=[c[0] for c in TRUE])
def test_true_identities_are_proved(name, lhs, rhs, unit):
    assert is_identity(lhs, rhs, unit=unit) is True


@pytest.mark.parametrize("name, lhs, rhs, unit", FALSE, ids=[c[0] for c in FALSE])
def test_false_identities_are_rejected(name, lhs, rhs, unit):
    assert is_identity(lhs, rhs, unit=unit) is False


def _pairs(lhs, rhs):
    return list(zip(_sides._as_matrix(lhs, "lhs"), _sides._as_matrix(rhs, "rhs")))


def _units(unit):
    return [tuple(u) for u in unit]


@pytest.mark.parametrize("name, lhs, rhs, unit", FALSE, ids=[c[0] for c in FALSE])
def test_the_algebra_alone_rejects_false_identities(name, lhs, rhs, unit):
    assert not all(_algebraically_zero(l - r, _units(unit)) for l, r in _pairs(lhs, rhs))


@pytest.mark.parametrize("name, lhs, rhs, unit", FALSE, ids=[c[0] for c in FALSE])
def test_the_numbers_alone_reject_false_identities(name, lhs, rhs, unit):
    assert not _numerically_equal(_pairs(lhs, rhs), _units(unit))


@pytest.mark.parametrize("name, lhs, rhs, unit", TRUE, ids=[c[0] for c in TRUE])
def test_the_algebra_alone_proves_true_identities(name, lhs, rhs, unit):
    assert all(_algebraically_zero(l - r, _units(unit)) for l, r in _pairs(lhs, rhs))


def test_symbols_are_taken_real_even_when_not_declared_so():
    x = sp.Symbol("x")
    assert is_identity(sp.conjugate(z(x)) * z(x), 1)


def test_unknown_functions_are_not_assumed_to_cancel_wrongly():
    x = sp.Symbol("x", real=True)
    assert is_identity(sp.exp(x) * sp.exp(-x), 1)
    assert not is_identity(sp.exp(x), 1 + x)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: is_identity(sp.Matrix([a, b]), sp.Matrix([a, b, 0])), "different shapes"),
        (lambda: is_identity(a, a, unit=[sp.Matrix([a])]), "distinct symbols"),
        (lambda: is_identity(a, a, unit=[sp.Matrix([a, a, b])]), "distinct"),
        (lambda: is_identity(a, a, unit=[sp.Matrix([a, 1, b])]), "distinct symbols"),
        (lambda: is_identity(sp.Piecewise((0, a < 5), (1, True)), 0), "condition"),
        (lambda: is_identity(sp.Eq(a, b), sp.Eq(a, b)), "not a sympy expression"),
        (lambda: is_identity([a, b], [a, b]), "not a sympy expression"),
        (lambda: is_identity(sp.Function("f")(a) * (a + 1), sp.Function("f")(a) * a + sp.Function("f")(a)), "undefined functions"),
        (lambda: is_identity(sp.zoo * a, 0), "undefined or infinite"),
        (lambda: is_identity(sp.nan, 0), "undefined or infinite"),
        (lambda: is_identity(sp.oo, sp.oo), "undefined or infinite"),
        (lambda: is_identity(sp.sqrt(sp.Symbol("p", positive=True) ** 2), sp.Symbol("p", positive=True)), "assumptions"),
        (lambda: is_identity(sp.Derivative(sp.sin(a / 2), a), sp.cos(a / 2) / 2), "Derivative"),
        (lambda: is_identity(sp.Sum(sp.sin(b), (b, 1, 3)), 0), "Sum"),
        (lambda: is_identity(sp.Subs(sp.sin(b), b, a), sp.sin(a)), "Subs"),
        (lambda: is_identity(sp.CRootOf(b**5 - b - 1, 0) * a, a), "RootOf"),
        (lambda: is_identity(a, a, unit=[k, sp.Matrix([k[0], a, b])]), "more than one unit vector"),
        (lambda: is_identity(object(), a), "not a sympy expression"),
    ],
)
def test_bad_input_raises_value_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_a_unit_quaternion_can_be_named_as_the_constraint():
    s0 = sp.Symbol("s", real=True)
    q = Quaternion(s0, *v)
    assert is_identity(q * q.conjugate(), Quaternion(1, 0, 0, 0), unit=[q])
    assert not is_identity(q * q.conjugate(), Quaternion(1, 0, 0, 0))


# --- sides that are defined nowhere are refused -------------------------------------------------

x = sp.Symbol("x", real=True)
ZERO_ON_THE_CIRCLE = sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1


@pytest.mark.parametrize(
    "lhs, rhs, unit, side",
    [
        ((1 - sp.cos(x) ** 2 - sp.sin(x) ** 2) / ZERO_ON_THE_CIRCLE, -1, (), "lhs"),
        (-1, (1 - sp.cos(x) ** 2 - sp.sin(x) ** 2) / ZERO_ON_THE_CIRCLE, (), "rhs"),
        (sp.sin(x) + 1 / ZERO_ON_THE_CIRCLE, sp.sin(x) + 1 / ZERO_ON_THE_CIRCLE, (), "lhs"),
        (x / sp.sqrt(ZERO_ON_THE_CIRCLE), 0, (), "lhs"),
        (sp.Matrix([x, 1 / (sp.cos(2 * x) - 2 * sp.cos(x) ** 2 + 1)]), sp.Matrix([x, 0]), (), "lhs"),
        (1 / (k.dot(k) - 1), 0, (k,), "lhs"),
        (sp.tan(x), sp.sin(x) / (sp.cos(x) ** 2 + sp.sin(x) ** 2 - 1), (), "rhs"),
        (1 / (sp.exp(sp.I * x) - sp.cos(x) - sp.I * sp.sin(x)), 0, (), "lhs"),
    ],
    ids=["lhs", "rhs", "both", "under a root", "matrix entry", "unit vector", "quotient of sin", "exp(ix)"],
)
def test_a_side_with_a_denominator_that_is_zero_everywhere_is_refused(lhs, rhs, unit, side):
    with pytest.raises(ValueError, match=rf"^{side} is undefined everywhere"):
        is_identity(lhs, rhs, unit=unit)


def test_the_refusal_names_the_denominator_in_the_callers_symbols():
    with pytest.raises(ValueError, match=r"denominator sin\(x\)\*\*2 \+ cos\(x\)\*\*2 - 1 is zero"):
        is_identity((1 - sp.cos(x) ** 2 - sp.sin(x) ** 2) / ZERO_ON_THE_CIRCLE, -1)


def test_a_constraint_that_is_zero_everywhere_adds_nothing():
    """0 = 0 (or x - x, or a numerator that expands to 0) holds at every point: it is no contradiction."""
    assert is_identity(x, x, constraints=[0])
    assert is_identity(x**2, x, constraints=[sp.Integer(0), x - 1])
    assert is_identity(x**2, x, constraints=[(x + 1) ** 2 - x**2 - 2 * x - 1, x - 1])
    assert not is_identity(x**2, x, constraints=[0])
    with pytest.raises(ValueError, match="contradict"):
        is_identity(x, x, constraints=[0, 1])


def test_the_denominator_is_zero_only_with_the_constraint():
    """1/(k.k - 1) is defined for a free k: then it is an ordinary rational function."""
    assert is_identity(1 / (k.dot(k) - 1), (k.dot(k) + 1) / (k.dot(k) ** 2 - 1))
    with pytest.raises(ValueError, match="undefined everywhere"):
        is_identity(1 / (k.dot(k) - 1), (k.dot(k) + 1) / (k.dot(k) ** 2 - 1), unit=[k])


@pytest.mark.parametrize(
    "lhs, rhs, expected",
    [
        ((1 - sp.cos(x)) / sp.sin(x), sp.sin(x) / (1 + sp.cos(x)), True),  # tan(x/2) twice
        ((1 - sp.cos(x)) / sp.sin(x), sp.sin(x) / (1 - sp.cos(x)), False),
        (sp.tan(x) * sp.cos(x), sp.sin(x), True),  # undefined at pi/2 only
        (1 / (1 + sp.cos(x)), (1 - sp.cos(x)) / sp.sin(x) ** 2, True),
        (sp.sin(2 * x) / sp.sin(x), 2 * sp.cos(x), True),
        (sp.sin(2 * x) / sp.sin(x), 2 * sp.cos(x) + sp.Rational(1, 10**45), False),
    ],
)
def test_denominators_that_vanish_only_somewhere_are_still_decided(lhs, rhs, expected):
    assert is_identity(lhs, rhs) is expected


# --- what True and False mean ----------------------------------------------------------------------


def _values_at(expr, point, digits=50):
    import mpmath
    with mpmath.workdps(digits):
        return sp.lambdify(x, expr, modules="mpmath")(mpmath.mpf(point))


def test_true_means_equal_wherever_both_sides_are_defined():
    import mpmath
    lhs, rhs = (1 - sp.cos(x)) / sp.sin(x), sp.sin(x) / (1 + sp.cos(x))
    assert is_identity(lhs, rhs)
    for point in mpmath.linspace(-3.1, 3.1, 40):  # no multiple of pi, where both are 0/0
        assert abs(_values_at(lhs, point) - _values_at(rhs, point)) < mpmath.mpf(10) ** -45


def test_false_inside_the_decided_class_means_there_is_a_point_where_the_sides_differ():
    lhs, rhs = sp.sin(x) ** 2, sp.sin(x) ** 2 + sp.Rational(1, 10**45) * sp.cos(x)
    assert is_identity(lhs, rhs) is False
    assert (rhs - lhs).subs(x, 0) == sp.Rational(1, 10**45)  # they differ at x = 0, exactly


def test_false_outside_the_decided_class_only_means_not_proved():
    """sqrt(1 - sin^2 x) = |cos x| holds for every real x, yet the algebra cannot prove it."""
    import mpmath
    lhs, rhs = sp.sqrt(1 - sp.sin(x) ** 2), sp.Abs(sp.cos(x))
    for point in mpmath.linspace(-10, 10, 101):
        assert abs(_values_at(lhs, point) - _values_at(rhs, point)) < mpmath.mpf(10) ** -45
    assert is_identity(lhs, rhs) is False


def test_the_numerical_gate_runs_first_and_a_mismatch_skips_the_algebra(monkeypatch):
    calls = []
    original = symbolic._algebraically_zero_all
    monkeypatch.setattr(symbolic, "_algebraically_zero_all", lambda p, u: calls.append(p) or original(p, u))
    assert is_identity(z(a) * z(b), z(a - b)) is False  # wrong by O(1): the numbers say no
    assert calls == []
    assert is_identity(z(a) * z(b), z(a + b) + sp.Rational(1, 10**45) * sp.sin(a)) is False
    assert len(calls) == 1  # agrees to 45 digits: only the algebra could say no
    assert is_identity(z(a) * z(b), z(a + b)) is True
    assert len(calls) == 2


def test_the_sample_points_are_fixed():
    """The same call gives the same numbers: the points come from a fixed seed."""
    seen = []
    original = sp.lambdify

    def spy(*args, **kwargs):
        func = original(*args, **kwargs)
        return lambda *values: seen.append(values) or func(*values)

    import unittest.mock
    with unittest.mock.patch.object(symbolic.sp, "lambdify", spy):
        is_identity(sp.sin(a) ** 2, 1 - sp.cos(a) ** 2)
        first = list(seen)
        seen.clear()
        is_identity(sp.sin(a) ** 2, 1 - sp.cos(a) ** 2)
    assert len(first) == _sampling._SAMPLES
    assert seen == first


# --- matrices and quaternions are decided entry by entry: one false entry anywhere is found ----------


#: Entries that are true identities, one per kind of reasoning the checker does.
TRUE_ENTRIES = [
    (sp.sin(2 * a), 2 * sp.sin(a) * sp.cos(a)),
    (sp.cos(a + b), sp.cos(a) * sp.cos(b) - sp.sin(a) * sp.sin(b)),
    ((a + b) ** 2, a**2 + 2 * a * b + b**2),
    (sp.exp(sp.I * t), sp.cos(t) + sp.I * sp.sin(t)),
]


#: Beyond 40 digits: each entry cancels 10**60, so only the 400-digit look sees it agree.
HEAVY = ((a + 10**30) ** 2 - 10**60 - 2 * 10**30 * a, a**2)


def false_entry(rhs):
    """A false version of an entry: wrong by a sign the numbers see at once."""
    return rhs + sp.sin(a) * b + 1


def tiny_false_entry(rhs):
    """A false version of an entry that agrees with it to 45 digits: only the algebra sees it."""
    return rhs + sp.Rational(1, 10**45)


SHAPES = [(2, 2), (3, 1), (1, 3), (2, 3)]


def true_matrices(shape):
    n = shape[0] * shape[1]
    entries = [TRUE_ENTRIES[i % len(TRUE_ENTRIES)] for i in range(n)]
    lhs = sp.Matrix(shape[0], shape[1], [e[0] for e in entries])
    rhs = sp.Matrix(shape[0], shape[1], [e[1] for e in entries])
    return lhs, rhs


@pytest.mark.parametrize("shape", SHAPES, ids=str)
def test_a_true_matrix_identity_is_proved(shape):
    lhs, rhs = true_matrices(shape)
    assert is_identity(lhs, rhs) is True


@pytest.mark.parametrize("shape", SHAPES, ids=str)
@pytest.mark.parametrize("wrong", [false_entry, tiny_false_entry], ids=["visible", "beyond 40 digits"])
def test_one_false_entry_in_any_position_is_rejected(shape, wrong):
    lhs, rhs = true_matrices(shape)
    for i in range(shape[0]):
        for j in range(shape[1]):
            bad = rhs.copy()
            bad[i, j] = wrong(rhs[i, j])
            assert is_identity(lhs, bad) is False, (i, j)
            assert is_identity(bad, lhs) is False, (i, j)


@pytest.mark.parametrize("position", range(4))
@pytest.mark.parametrize("wrong", [false_entry, tiny_false_entry], ids=["visible", "beyond 40 digits"])
def test_one_false_component_of_a_quaternion_is_rejected(position, wrong):
    lhs = Quaternion(*(e[0] for e in TRUE_ENTRIES))
    good = [e[1] for e in TRUE_ENTRIES]
    assert is_identity(lhs, Quaternion(*good)) is True
    bad = list(good)
    bad[position] = wrong(bad[position])
    assert is_identity(lhs, Quaternion(*bad)) is False
    assert is_identity(Quaternion(*bad), lhs) is False


@pytest.mark.parametrize("position", range(4))
def test_heavy_cancellation_in_any_entry_of_a_matrix(position):
    """Entries that agree only at 400 digits, in a 2x2 matrix: proved, and a false one beside
    them still rejected."""
    lhs = sp.Matrix(2, 2, [e[0] for e in TRUE_ENTRIES])
    rhs = sp.Matrix(2, 2, [e[1] for e in TRUE_ENTRIES])
    lhs[position], rhs[position] = HEAVY
    assert is_identity(lhs, rhs) is True
    other = (position + 1) % 4
    for wrong in (false_entry, tiny_false_entry):
        bad = rhs.copy()
        bad[other] = wrong(rhs[other])
        assert is_identity(lhs, bad) is False
    heavy_but_wrong = rhs.copy()
    heavy_but_wrong[position] = a**2 + sp.Rational(1, 10**45)
    assert is_identity(lhs, heavy_but_wrong) is False


def test_the_numbers_alone_see_a_false_entry_in_every_position():
    lhs, rhs = true_matrices((2, 2))
    pairs = list(zip(lhs, rhs))
    assert _numerically_equal(pairs, [])
    for i in range(4):
        bad = list(pairs)
        bad[i] = (pairs[i][0], false_entry(pairs[i][1]))
        assert not _numerically_equal(bad, []), i


# --- vector and quaternion, the helpers the chapters use ---------------------------------------------


def test_vector_is_three_real_symbols():
    w = vector("w")
    assert w.shape == (3, 1)
    assert [str(s) for s in w] == ["w_x", "w_y", "w_z"]
    assert all(s.is_real for s in w)
    assert sp.conjugate(w[0]) == w[0]


def test_quaternion_keeps_every_component():
    q = symbolic.quaternion(a, sp.Matrix([1, 2, 3]))
    assert (q.a, q.b, q.c, q.d) == (a, 1, 2, 3)
    q = symbolic.quaternion(0, v)
    assert (q.b, q.c, q.d) == tuple(v)


@pytest.mark.parametrize("angle", [0.3, 2.0, -1.2, 3.0])
def test_rodrigues_turns_a_vector_as_scipy_does(angle):
    from scipy.spatial.transform import Rotation

    axis = np.array([2.0, -1.0, 2.0]) / 3.0
    vec = np.array([0.5, 1.5, -2.0])  # neither along the axis nor across it
    turned = symbolic.rodrigues(sp.Matrix(vec), sp.Matrix(axis), sp.Float(angle))
    expected = Rotation.from_rotvec(angle * axis).apply(vec)
    np.testing.assert_allclose(np.array(turned, dtype=float).ravel(), expected, rtol=0, atol=1e-14)


# --- constants, other functions, and symbols only one side or an assumption mentions -----------------


def test_constants_that_only_simplify_to_zero():
    """A remainder free of the variables is a number: sympy's simplify decides it."""
    assert is_identity(sp.log(6), sp.log(2) + sp.log(3)) is True
    assert is_identity(k.dot(k) + sp.log(6), 1 + sp.log(2) + sp.log(3), unit=[k]) is True
    assert is_identity(sp.log(6), sp.log(2) + sp.log(4)) is False


def test_other_functions_are_independent_unknowns():
    """As documented: log of a symbol, exp of a real argument, ... are unknowns, so an identity
    that needs their own rules is not proved (False means "not provable this way")."""
    assert is_identity(a * sp.log(6), a * (sp.log(2) + sp.log(3))) is False
    assert is_identity(sp.log(a**2 + 1) * 2, 2 * sp.log(a**2 + 1)) is True


def test_with_constraints_the_algebra_alone_rejects_a_false_constant():
    """The numbers are skipped under constraints, so the algebra must see log(6) != log(8) itself."""
    x = sp.Symbol("x", real=True)
    assert is_identity(sp.log(6) + x, sp.log(8) + 1, constraints=[sp.Eq(x, 1)]) is False
    assert is_identity(sp.log(6) + x, sp.log(2) + sp.log(3) + 1, constraints=[sp.Eq(x, 1)]) is True


def test_symbols_only_one_side_mentions_are_real():
    """im(y) is 0 for a real y: also when y is undeclared and appears on one side only."""
    y = sp.Symbol("y")
    assert is_identity(sp.im(y), 0) is True
    assert is_identity(0, sp.im(y)) is True
    assert is_identity(a + sp.im(y), a) is True
    assert is_identity(a, a + sp.re(y) - y) is True


def test_symbols_only_the_assumptions_mention_are_real():
    z = sp.Symbol("z")
    # nonnegative: x + im(z) is x, so sqrt(x**2) = x under it
    x = sp.Symbol("x", real=True)
    assert is_identity(sp.sqrt(x**2), x, nonnegative=[x + sp.im(z)]) is True
    # constraints: im(z) = 1 has no real solution
    with pytest.raises(ValueError, match=match("the constraints contradict each other: no point satisfies them all")):
        is_identity(x, x + 1, constraints=[sp.Eq(sp.im(z), 1)])


def test_a_radicand_is_reduced_modulo_the_unit_relations_before_the_angles_are_read():
    """|k| = 1 for a unit k, so sin(|k| t) is sin(t), as in sympy's from_axis_angle."""
    assert is_identity(sp.sin(sp.sqrt(k.dot(k)) * t), sp.sin(t), unit=[k]) is True
    assert is_identity(sp.cos(sp.sqrt(k.dot(k)) * t / 2) ** 2, (1 + sp.cos(t)) / 2, unit=[k]) is True
    assert is_identity(sp.sin(sp.sqrt(k.dot(k)) * t), sp.sin(t)) is False


# --- denominators that are zero only under the constraints or the assumptions ------------------------


@pytest.mark.parametrize("side", ["lhs", "rhs"])
def test_a_denominator_that_is_zero_only_under_the_constraint_is_refused_on_either_side(side):
    x, y = sp.symbols("x y", real=True)
    undefined = 1 / (x**2 - y)
    args = (undefined, x) if side == "lhs" else (x, undefined)
    assert is_identity(*args) is False  # without the constraint x**2 - y is no zero denominator
    with pytest.raises(ValueError, match=match(
        f"{side} is undefined everywhere: its denominator x**2 - y is zero for all values satisfying the constraints"
    )):
        is_identity(*args, constraints=[sp.Eq(y, x**2)], nonnegative=[y])


@pytest.mark.parametrize("side", ["lhs", "rhs"])
def test_a_denominator_that_is_zero_only_under_the_assumption_is_refused_on_either_side(side):
    """|x| - x is zero wherever x >= 0: a side that divides by it is defined nowhere there."""
    x = sp.Symbol("x", real=True)
    undefined = 1 / (sp.Abs(x) - x)
    args = (undefined, x) if side == "lhs" else (x, undefined)
    with pytest.raises(ValueError, match=rf"^{side} is undefined everywhere: its denominator"):
        is_identity(*args, nonnegative=[x])


@pytest.mark.parametrize("side", ["lhs", "rhs"])
def test_a_quotient_that_becomes_zero_over_zero_on_rewriting_is_refused(side):
    """e^{2ix} - cos 2x - i sin 2x over e^{ix} - cos x - i sin x is 0/0 (NaN) once exp(ix) is rewritten."""
    x = sp.Symbol("x", real=True)
    zero_over_zero = (sp.exp(2 * sp.I * x) - sp.cos(2 * x) - sp.I * sp.sin(2 * x)) / (
        sp.exp(sp.I * x) - sp.cos(x) - sp.I * sp.sin(x)
    )
    args = (zero_over_zero, 1) if side == "lhs" else (1, zero_over_zero)
    with pytest.raises(ValueError, match=rf"^{side} is undefined everywhere: it divides by zero \("):
        is_identity(*args)
