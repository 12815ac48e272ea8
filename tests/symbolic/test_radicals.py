"""rotors.symbolic._radicals through :func:`rotors.symbolic.is_identity`: the roots and absolute values that become new variables.

Each identity below reaches a path of ``Radicals._root`` or ``Radicals._absolute`` past its early
returns (a radicand with a denominator, a power ``p/q`` with ``p != 1``, two different roots,
nested roots and absolute values, a declared nonnegative factor split off, a constant that only
the relations reveal), so its proof depends on the exact relation the new variable gets. Every
claim is checked first by mpmath at random points (the oracle); each true one must be proved
and its near miss (one sign or one factor changed) must be refused, by the numbers and, where
noted, by the algebra alone.
"""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
import sympy as sp

from rotors.symbolic import _algebraically_zero, is_identity

x, y, t = sp.symbols("x y theta", real=True)
b = sp.Symbol("b", real=True)
S, C = sp.sin(t), sp.cos(t)
ROOT = sp.sqrt(x**2 + 1)

#: (name, lhs, rhs, nonnegative symbols' expressions): true identities, each through one path.
TRUE = [
    ("radicand with a denominator", (sp.sqrt(x / y) - 1) * (sp.sqrt(x / y) + 1), x / y - 1, ()),
    ("power 3/2", (x**2 + 1) ** sp.Rational(3, 2), x**2 * ROOT + ROOT, ()),
    ("power 3/2 beside an unrelated declaration", (x**2 + 1) ** sp.Rational(3, 2), x**2 * ROOT + ROOT, (y**2 + 1,)),
    ("two roots", (ROOT - 1) * (ROOT + 1) + (sp.sqrt(y**2 + 2) - 1) * (sp.sqrt(y**2 + 2) + 1), x**2 + y**2 + 1, ()),
    ("nested roots", (sp.sqrt(ROOT + 1) - 1) * (sp.sqrt(ROOT + 1) + 1), ROOT, ()),
    ("constant only modulo sin^2 + cos^2 = 1", sp.sqrt(1 / (S**2 + C**2 + 1)), sp.sqrt(2) / 2, ()),
    ("declared root, power 3/2", (1 - S**2) ** sp.Rational(3, 2), C**3, (C,)),
    ("declared root, power -1/2", (1 - S**2) ** sp.Rational(-1, 2), 1 / C, (C,)),
    ("declared root of a quotient", sp.sqrt(1 / (1 - S**2)), 1 / C, (1 / C,)),
    ("declared factor split off", sp.sqrt(x * y), sp.sqrt(x) * sp.sqrt(y), (x,)),
    ("absolute value of a quotient", (sp.Abs(x + 1 / y) - 1) * (sp.Abs(x + 1 / y) + 1), (x + 1 / y) ** 2 - 1, ()),
    ("absolute value of a constant", sp.Abs(1 / (S**2 + C**2 - 3)), sp.Rational(1, 2), ()),
    ("absolute value of a quotient constant modulo the relations", sp.Abs(S**2 + C**2 - 1 + 1 / (S**2 + C**2 + 1)), sp.Rational(1, 2), ()),
    ("|e| and |-e| are one variable", sp.Abs(x - y), sp.Abs(y - x + S**2 + C**2 - 1), ()),
    ("nested absolute values", (sp.Abs(sp.Abs(x) - 1) + 1) * (sp.Abs(sp.Abs(x) - 1) - 1), x**2 - 2 * sp.Abs(x), ()),
]


def _values(lhs, rhs, nonnegative, points=5):
    """Both sides by mpmath at random points where every ``nonnegative`` expression is >= 0."""
    rng = np.random.default_rng(10)
    symbols = sorted((lhs - rhs).free_symbols | set().union(*(sp.sympify(m).free_symbols for m in nonnegative)), key=str)
    f = sp.lambdify(symbols, [lhs, rhs, *nonnegative], "mpmath")
    found = []
    with mpmath.workdps(30):
        while len(found) < points:
            values = f(*(mpmath.mpf(v) for v in rng.uniform(-3, 3, len(symbols))))
            if all(mpmath.re(m) >= 0 for m in values[2:]):
                found.append(values[:2])
    return found


@pytest.mark.parametrize(("name", "lhs", "rhs", "nonnegative"), TRUE, ids=[c[0] for c in TRUE])
def test_true_identity_through_a_new_root_or_absolute_value_is_proved(name, lhs, rhs, nonnegative):
    assert all(mpmath.almosteq(a, b, 1e-25) for a, b in _values(lhs, rhs, nonnegative))
    assert is_identity(lhs, rhs, nonnegative=list(nonnegative))


@pytest.mark.parametrize(("name", "lhs", "rhs", "nonnegative"), TRUE, ids=[c[0] for c in TRUE])
def test_near_miss_is_refused_by_the_algebra_alone(name, lhs, rhs, nonnegative):
    wrong = rhs + 1 if rhs.free_symbols else rhs * 2
    assert not all(mpmath.almosteq(a, b, 1e-10) for a, b in _values(lhs, wrong, nonnegative))
    assert not is_identity(lhs, wrong, nonnegative=list(nonnegative))
    assert not _algebraically_zero(lhs - wrong, [], list(nonnegative))


def test_a_split_needs_the_declaration():
    # sqrt(x y) = sqrt(x) sqrt(y) fails at x = y = -1 (mpmath: -1 against 1)
    assert mpmath.sqrt(1) != mpmath.sqrt(-1) * mpmath.sqrt(-1)
    assert not is_identity(sp.sqrt(x * y), sp.sqrt(x) * sp.sqrt(y))


def test_absolute_value_of_a_complex_number_is_not_its_square_root_of_a_square():
    # the radicand -1/2 becomes a constant only modulo sin^2 + cos^2 = 1: z = x + i/sqrt(2)
    z = x + sp.sqrt(1 / (S**2 + C**2 - 3))
    w = mpmath.mpf("0.7") + 1j / mpmath.sqrt(2)
    assert not mpmath.almosteq(abs(w) ** 2, w**2)  # |z|^2 = z^2 is false, by mpmath
    assert not _algebraically_zero(sp.Abs(z) ** 2 - z**2, [])
    assert is_identity(sp.Abs(z) ** 2, x**2 + sp.Rational(1, 2))


def test_absolute_value_with_an_opaque_function_of_a_complex_number():
    # z = x + i exp(x)/sqrt(2) is not real: |z|^2 = z^2 is false (mpmath at x = 0.7)
    z = x + sp.exp(x) * sp.sqrt(1 / (S**2 + C**2 - 3))
    w = mpmath.mpf("0.7") + 1j * mpmath.exp(mpmath.mpf("0.7")) / mpmath.sqrt(2)
    assert not mpmath.almosteq(abs(w) ** 2, w**2)
    assert not _algebraically_zero(sp.Abs(z) ** 2 - z**2, [])


ZERO = S**2 + C**2 - 1  # zero for every theta


@pytest.mark.parametrize(
    "expr",
    [sp.sqrt(x / ZERO), sp.sqrt(x + 1 / ZERO), sp.Abs(x + x / ZERO), sp.Abs(x + 1 / ZERO)],
    ids=["root of x/0", "root of x + 1/0", "|x + x/0|", "|x + 1/0|"],
)
def test_root_or_absolute_value_of_an_expression_defined_nowhere_proves_nothing(expr):
    # the denominator reduces to 0: the expression is kept as it is, and no claim about it is proved
    assert not _algebraically_zero(expr - 1, [])
    assert not _algebraically_zero(expr - x, [])


def test_absolute_value_next_to_a_complex_cube_root_is_not_real():
    # (-1)**(1/3) is the principal cube root e^{i pi/3}: |x + w|^2 = (x + w)^2 is false (mpmath)
    z = x + (S**2 + C**2 - 2) ** sp.Rational(1, 3)
    w = mpmath.mpf("0.7") + mpmath.cbrt(mpmath.mpc(-1))
    assert mpmath.im(w) > 0.8
    assert not mpmath.almosteq(abs(w) ** 2, w**2)
    assert not _algebraically_zero(sp.Abs(z) ** 2 - z**2, [])


def test_absolute_value_of_a_quotient_that_is_zero_modulo_the_relations_is_zero():
    # |ZERO (1 + 1/x)| = 0 wherever x != 0 (mpmath: below 1e-25 at random points)
    lhs = sp.Abs(ZERO + ZERO / x)
    assert all(abs(a) < 1e-25 for a, _ in _values(lhs, sp.Integer(0), ()))
    assert is_identity(lhs, 0)
    assert is_identity(lhs, 0, nonnegative=[y])
    assert not is_identity(lhs + sp.Abs(ZERO + 1 / x), 0)


# --- declared nonnegative factors split off a root ---------------------------------------------------


def test_a_root_of_a_product_splits_off_a_declared_factor():
    """sqrt(M z) = sqrt(M) sqrt(z) for M >= 0 (principal roots); false for M = z = -1."""
    x, y = sp.symbols("x y", real=True)
    assert is_identity(sp.sqrt(x * y), sp.sqrt(x) * sp.sqrt(y), nonnegative=[x]) is True
    assert is_identity(sp.sqrt(x * y), sp.sqrt(x) * sp.sqrt(y), nonnegative=[y]) is True
    assert is_identity(sp.sqrt(x * y), -sp.sqrt(x) * sp.sqrt(y), nonnegative=[x]) is False
    assert is_identity(sp.sqrt(x * y), sp.sqrt(x) * sp.sqrt(y)) is False
    # the factor split off is kept in the result (not only the rest): one side splits, the
    # other has none to split
    assert is_identity(sp.sqrt(x * y) * sp.sqrt(x), x * sp.sqrt(y), nonnegative=[x]) is True


def test_only_a_declared_factor_is_split_off_a_root():
    """sqrt(x y) = sqrt(x) sqrt(y) is false at x = y = -1: declaring another symbol changes nothing."""
    x, y = sp.symbols("x y", real=True)
    assert _algebraically_zero(sp.sqrt(x * y) - sp.sqrt(x) * sp.sqrt(y), [], [b]) is False
    assert _algebraically_zero(sp.sqrt(x * y) - sp.sqrt(x) * sp.sqrt(y), [], [x]) is True
