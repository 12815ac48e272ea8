"""rotors.symbolic: the behaviour that mutation testing found unpinned.

Matrix and quaternion identities are decided entry by entry, so a single false entry, wherever
it sits, must make the answer False, both when the numbers can see it and when only the exact
algebra can (differences beyond 60 digits). Error messages name the side they are about. The
smaller promises of the checker (units of two components, constant angles, constants that only
simplify to zero) are pinned one by one.
"""

from __future__ import annotations

import re

import pytest
import sympy as sp
from sympy.algebras.quaternion import Quaternion

from rotors import symbolic
from rotors.symbolic import _algebraically_zero, _numerically_equal, is_identity, vector

a, b, c, t = sp.symbols("a b c theta", real=True)
k, v = vector("k"), vector("v")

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


# --- matrices: one false entry in each position ------------------------------------------------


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


def test_the_numeric_tolerance_is_10_to_the_minus_40_at_60_digits():
    """Differences below 10**-(digits - 20) (relative to 1 + the size) pass, larger ones do not."""
    for digits, tolerance in ((60, 40), (400, 380)):
        zero = sp.Integer(0)
        assert _numerically_equal([(zero, 5 * sp.Rational(1, 10 ** tolerance))], [], digits=digits) is False
        assert _numerically_equal([(zero, sp.Rational(1, 10 ** (tolerance + 1)))], [], digits=digits) is True
        assert _numerically_equal([(a, a + 5 * sp.Rational(1, 10 ** (tolerance - 1)))], [], digits=digits) is False


# --- messages name the side ---------------------------------------------------------------------


def match(text: str) -> str:
    return f"^{re.escape(text)}$"


@pytest.mark.parametrize("side", ["lhs", "rhs"])
@pytest.mark.parametrize(
    "bad, text",
    [
        ([a, b], "{side} is not a sympy expression, matrix or quaternion: [a, b]"),
        (sp.Eq(a, b), "{side} is not a sympy expression, matrix or quaternion: Eq(a, b)"),
        ("a + b", "{side} is not a sympy expression, matrix or quaternion: 'a + b'"),
        (sp.Matrix([[sp.oo]]), "{side} contains an undefined or infinite value: oo"),
        (sp.zoo * a, "{side} contains an undefined or infinite value: zoo*a"),
        (sp.Piecewise((0, a < 5), (1, True)), "{side} contains a condition (Piecewise or a relation), which is not supported"),
        (sp.Derivative(sp.sin(a), a), "{side} contains ['Derivative']: evaluate it first (doit())"),
        (sp.Integral(a, (a, 0, 1)) + sp.Sum(b, (b, 1, 3)), "{side} contains ['Integral', 'Sum']: evaluate it first (doit())"),
        (sp.Function("f")(a) + sp.Function("g")(b), "{side} contains undefined functions ['f(a)', 'g(b)']"),
        (sp.Symbol("n", integer=True), "symbol n carries assumptions beyond 'real'; declare it real=True only"),
    ],
)
def test_messages_name_the_side(side, bad, text):
    good = sp.Integer(0) if not isinstance(bad, sp.MatrixBase) else sp.zeros(*bad.shape)
    args = (bad, good) if side == "lhs" else (good, bad)
    with pytest.raises(ValueError, match=match(text.format(side=side))):
        is_identity(*args)


@pytest.mark.parametrize(
    "call, text",
    [
        (lambda: is_identity(sp.Matrix([a, b]), sp.Matrix([a, b, c])),
         "the two sides have different shapes: (2, 1) and (3, 1)"),
        (lambda: is_identity(sp.Matrix([[a, b]]), Quaternion(a, b, c, 0)),
         "the two sides have different shapes: (1, 2) and (4, 1)"),
        (lambda: is_identity(a, a, unit=[a]),
         "unit vectors must be sympy matrices or quaternions of distinct symbols (3-component vectors, say), got a"),
        (lambda: is_identity(a, a, unit=[[a, b]]),
         "unit vectors must be sympy matrices or quaternions of distinct symbols (3-component vectors, say), got [a, b]"),
        (lambda: is_identity(a, a, unit=[sp.Matrix([a])]),
         "unit vectors must be sympy matrices or quaternions of distinct symbols (3-component vectors, say), got Matrix([[a]])"),
        (lambda: is_identity(a, a, unit=[k, sp.Matrix([k[0], a, b])]), "a symbol appears in more than one unit vector"),
        (lambda: is_identity(sp.DiracDelta(a), 0), "the identity cannot be evaluated numerically: name 'DiracDelta' is not defined"),
    ],
)
def test_messages_of_the_identity_as_a_whole(call, text):
    with pytest.raises(ValueError, match=match(text)):
        call()


# --- the helpers and the smaller promises ------------------------------------------------------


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


def test_a_unit_vector_of_two_components():
    circle = sp.Matrix([a, b])
    assert is_identity(a**2 + b**2, 1, unit=[circle]) is True
    assert is_identity((a**2 + b**2) ** 2, a**2 + b**2, unit=[circle]) is True
    assert is_identity(a**2, 1 - b**2, unit=[circle]) is True
    assert is_identity(a**2, 1 - b**2) is False


def test_a_unit_vector_that_neither_side_mentions():
    assert is_identity(sp.sin(a) ** 2 + sp.cos(a) ** 2, 1, unit=[k]) is True
    assert is_identity(a, a + 1, unit=[k]) is False


@pytest.mark.parametrize(
    "lhs, rhs",
    [
        (sp.sin(a + sp.pi / 3), sp.sin(a) / 2 + sp.sqrt(3) / 2 * sp.cos(a)),
        (sp.cos(a - sp.pi / 4), (sp.cos(a) + sp.sin(a)) / sp.sqrt(2)),
        (sp.sin(2 * a + sp.pi / 6), sp.sin(2 * a) * sp.sqrt(3) / 2 + sp.cos(2 * a) / 2),
    ],
)
def test_constant_angles_are_expanded_with_their_sign(lhs, rhs):
    assert is_identity(lhs, rhs) is True
    assert _algebraically_zero(lhs - rhs, []) is True


def test_every_constant_term_of_an_angle_counts():
    """sin(a + 1 + pi/3) is neither sin(a + pi/3) nor sin(a + 1), even to the algebra alone."""
    lhs = sp.sin(a + 1 + sp.pi / 3)
    assert _algebraically_zero(lhs - sp.sin(a + sp.pi / 3), []) is False
    assert _algebraically_zero(lhs - sp.sin(a + 1), []) is False
    assert _algebraically_zero(lhs - sp.sin(a + 1 + sp.pi / 3), []) is True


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


REWRITTEN = [
    ("cot", sp.cot(a) * sp.sin(a), sp.cos(a), sp.tan(a) * sp.sin(a)),
    ("sec", sp.sec(a) * sp.cos(a), sp.Integer(1), sp.cos(a) ** 2),
    ("csc", sp.csc(a) * sp.sin(a) ** 2, sp.sin(a), sp.Integer(2)),
    ("tanh", sp.tanh(a) * sp.cosh(a), sp.sinh(a), sp.cosh(a)),
    ("tanh squared", 1 - sp.tanh(a) ** 2, 1 / sp.cosh(a) ** 2, 1 + sp.tanh(a) ** 2),
    ("sec and tan", sp.sec(a) ** 2 - sp.tan(a) ** 2, sp.Integer(1), sp.Integer(2)),
    ("csc and cot", sp.csc(2 * a) - sp.cot(2 * a), sp.tan(a), sp.cot(a)),
]


@pytest.mark.parametrize("name, lhs, rhs, wrong", REWRITTEN, ids=[r[0] for r in REWRITTEN])
def test_tan_cot_sec_csc_and_hyperbolic_functions_are_rewritten_exactly(name, lhs, rhs, wrong):
    assert is_identity(lhs, rhs) is True
    assert _algebraically_zero(lhs - rhs, []) is True
    assert is_identity(lhs, wrong) is False
    assert _algebraically_zero(lhs - wrong, []) is False


def test_the_tolerance_is_relative_to_one_plus_the_size():
    big = 10**10 * a
    assert _numerically_equal([(big, big + sp.Rational(1, 10**32))], []) is True  # 1e-40 * 1e10 > 1e-32
    assert _numerically_equal([(big, big + sp.Rational(1, 10**28))], []) is False
    assert _numerically_equal([(sp.Integer(0), sp.Rational(15, 10**41))], []) is False  # 1.5e-40 > 1e-40


def test_a_point_at_a_pole_says_nothing_and_the_others_still_decide():
    """The first sample point (a = 1.48...) is a pole of a / floor(a/10); the next ones are not."""
    pole = a / sp.floor(a / 10)
    assert _numerically_equal([(pole, -a)], []) is True
    assert _numerically_equal([(pole, a)], []) is False


@pytest.mark.parametrize(
    "lhs, rhs",
    [
        (sp.sin(64 * a), 2 * sp.sin(32 * a) * sp.cos(32 * a)),  # the largest multiple expanded
        (sp.sin(40 * a), 2 * sp.sin(20 * a) * sp.cos(20 * a)),
        (sp.sin(a - b), sp.sin(a) * sp.cos(b) - sp.cos(a) * sp.sin(b)),  # a negative multiple
        (sp.cos(a / 2 - 3 * b), sp.cos(a / 2) * sp.cos(3 * b) + sp.sin(a / 2) * sp.sin(3 * b)),
    ],
)
def test_multiples_up_to_64_and_negative_multiples_are_expanded(lhs, rhs):
    assert _algebraically_zero(lhs - rhs, []) is True


@pytest.mark.parametrize(
    "lhs, rhs",
    [
        (sp.sin(a * b), sp.sin(a * c)),  # two opaque angles are two unknowns
        (sp.sin(a + 1), sp.sin(a)),  # a constant 1 in the angle counts
        (sp.sin(a + 1), sp.sin(a + 2)),  # the unknowns sin(1) and sin(2) are not the same
        (sp.cos(a + sp.pi / 7), sp.cos(a + sp.pi / 9)),
    ],
)
def test_the_algebra_alone_keeps_distinct_angles_apart(lhs, rhs):
    assert _algebraically_zero(lhs - rhs, []) is False


def test_conditions_without_relations_and_negative_infinity_are_refused():
    with pytest.raises(ValueError, match=match("lhs contains a condition (Piecewise or a relation), which is not supported")):
        is_identity(sp.Piecewise((a, sp.Symbol("p")), (0, True)), 0)
    with pytest.raises(ValueError, match=match("rhs contains an undefined or infinite value: -oo")):
        is_identity(a, -sp.oo)
    with pytest.raises(ValueError, match=match("lhs contains an undefined or infinite value: -oo*a")):
        is_identity(-sp.oo * a, a)


def test_an_entry_that_is_not_an_expression_is_named():
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # sympy deprecates booleans in a Matrix; the checker refuses them
        side = sp.Matrix([[a, sp.true]])
        with pytest.raises(ValueError, match=match("rhs has an entry that is not an expression: True")):
            is_identity(sp.Matrix([[a, b]]), side)
