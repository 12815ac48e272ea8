"""Chapter 3, Quaternion algebra: every theorem stated again, perturbed versions refused, the
package's product checked against both proven forms, and the cycle figure's data.

The independent model here is the 4 x 4 real matrix of left multiplication (the chapter uses
2 x 2 complex matrices), and the reference product is mpmath's, from ``tests/oracles.py``.
"""

from __future__ import annotations

import time

import numpy as np
import pytest
import sympy as sp
from sympy.algebras.quaternion import Quaternion

from rotors import quaternion, symbolic
from rotors.book import plotting

from ..oracles import hamilton, to_float

S1, S2, S3 = sp.symbols("s_1 s_2 s_3", real=True)
U1, U2, U3 = (symbolic.vector(f"u{n}") for n in (1, 2, 3))
P = symbolic.quaternion(S1, U1)
Q = symbolic.quaternion(S2, U2)
R = symbolic.quaternion(S3, U3)


def timed(lhs, rhs, **kw):
    """is_identity, with a tripwire on its time (loose: the machine may be shared)."""
    start = time.perf_counter()
    result = symbolic.is_identity(lhs, rhs, **kw)
    assert time.perf_counter() - start < 10.0, "a proof that slow would stall the book"
    return result


def left(q):
    """4 x 4 real matrix L(q) with L(q) [s, x, y, z]^T = q times that quaternion."""
    s, x, y, z = q.a, q.b, q.c, q.d
    return sp.Matrix([[s, -x, -y, -z], [x, s, -z, y], [y, z, s, -x], [z, -y, x, s]])


def components(q):
    return sp.Matrix([q.a, q.b, q.c, q.d])


def cross(a, b):
    return sp.Matrix([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                      a[0] * b[1] - a[1] * b[0]])


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def norm2(q):
    return q.a**2 + q.b**2 + q.c**2 + q.d**2


# --- thm-hamilton-table -----------------------------------------------------------------------

UNITS = {name: Quaternion(*row) for name, row in zip("1ijk", np.eye(4, dtype=int).tolist())}


def test_table_in_the_four_by_four_model():
    L = {name: left(u) for name, u in UNITS.items()}
    minus_one = -sp.eye(4)
    assert L["i"] ** 2 == L["j"] ** 2 == L["k"] ** 2 == L["i"] * L["j"] * L["k"] == minus_one
    for a, b, c in ("ijk", "jki", "kij"):
        assert L[a] * L[b] == L[c]
        assert L[b] * L[a] == -L[c]


def test_table_follows_from_the_rules_by_rewriting():
    i, j, k = sp.symbols("i j k", commutative=False)
    squares = {i**2: -1, j**2: -1, k**2: -1}
    # ijk = -1 times k on the right: ij k^2 = -k, so ij = k; times i on the left: jk = i
    assert ((i * j * k) * k).subs(squares) == -(i * j)
    assert (i * (i * j * k)).subs(squares) == -(j * k)
    # kj = -i times k on the left: -j = -ki
    assert (k * (k * j)).subs(squares) == -j


@pytest.mark.parametrize("perturb, rule", [
    (lambda J: J, "JJ"),                       # w instead of conj(w) in the lower corner
    (lambda J: J.T, "IJ"),                     # transposed j: IJ is then not K
])
def test_two_by_two_model_and_perturbed(perturb, rule):
    phi = sp.symbols("phi", real=True)
    w = sp.cos(phi) + sp.I * sp.sin(phi)
    w_bar = sp.cos(phi) - sp.I * sp.sin(phi)
    I_ = sp.Matrix([[sp.I, 0], [0, -sp.I]])
    J_ = sp.Matrix([[0, w], [-w_bar, 0]])
    K_ = sp.Matrix([[0, sp.I * w], [sp.I * w_bar, 0]])
    assert timed(J_ * J_, -sp.eye(2)) and timed(J_ * K_, I_) and timed(K_ * J_, -I_)
    assert timed(I_ * J_ * K_, -sp.eye(2)) and timed(J_ * I_, -K_)
    if rule == "JJ":
        wrong = sp.Matrix([[0, w], [-w, 0]])
        assert not timed(wrong * wrong, -sp.eye(2))
    else:
        assert not timed(I_ * perturb(J_), K_)


# --- thm-algebra-model, thm-quaternion-product, thm-pure-product -------------------------------

def formula(s1, u1, s2, u2):
    return symbolic.quaternion(s1 * s2 - dot(u1, u2), s1 * u2 + s2 * u1 + cross(u1, u2))


def test_left_matrices_multiply_like_quaternions():
    assert timed(left(P) * left(Q), left(formula(S1, U1, S2, U2)))
    assert timed(left(P) * components(Q), components(formula(S1, U1, S2, U2)))


@pytest.mark.parametrize("wrong", [
    lambda: formula(S1, U1, S2, U2) - symbolic.quaternion(0, 2 * cross(U1, U2)),  # u2 x u1
    lambda: symbolic.quaternion(S1 * S2 + dot(U1, U2), S1 * U2 + S2 * U1 + cross(U1, U2)),
    lambda: symbolic.quaternion(S1 * S2 - dot(U1, U2), S1 * U1 + S2 * U2 + cross(U1, U2)),
])
def test_general_product_perturbed(wrong):
    assert not timed(left(P) * components(Q), components(wrong()))


def test_pure_product_and_swapped_order():
    a, b = symbolic.vector("a"), symbolic.vector("b")
    product = left(symbolic.quaternion(0, a)) * components(symbolic.quaternion(0, b))
    assert timed(product, components(symbolic.quaternion(-dot(a, b), cross(a, b))))
    assert not timed(product, components(symbolic.quaternion(-dot(a, b), cross(b, a))))
    assert not timed(product, components(symbolic.quaternion(dot(a, b), cross(a, b))))


# --- thm-algebra-commutator, thm-associative ---------------------------------------------------

def test_commutator_and_non_commutativity():
    lhs = left(P) * components(Q) - left(Q) * components(P)
    assert timed(lhs, components(symbolic.quaternion(0, 2 * cross(U1, U2))))
    assert not timed(lhs, components(symbolic.quaternion(0, cross(U1, U2))))
    assert not timed(left(P) * components(Q), left(Q) * components(P))


def test_associativity_in_both_groupings():
    assert timed(left(P * Q) * components(R), left(P) * components(Q * R))
    assert timed((P * Q) * R, P * (Q * R))
    # a swapped product inside one grouping breaks it
    assert not timed((P * Q) * R, P * (R * Q))


# --- thm-conjugate-product, thm-norm-product ----------------------------------------------------

def conj(q):
    return Quaternion(q.a, -q.b, -q.c, -q.d)


def test_conjugate_of_a_product_reverses_the_order():
    lhs = components(conj(P * Q))
    assert timed(lhs, left(conj(Q)) * components(conj(P)))
    assert not timed(lhs, left(conj(P)) * components(conj(Q)))


def test_norm_product_and_euler_four_squares():
    assert timed(norm2(P * Q), norm2(P) * norm2(Q))
    a = sp.symbols("a_1:5", real=True)
    b = sp.symbols("b_1:5", real=True)
    product = left(Quaternion(*a)) * sp.Matrix(b)
    lhs = sum(x**2 for x in a) * sum(x**2 for x in b)
    assert timed(lhs, sum(x**2 for x in product))
    # the norm of a sum is not the sum of norms; and three of the four squares do not do
    assert not timed(norm2(P + Q), norm2(P) + norm2(Q))
    assert not timed(lhs, sum(x**2 for x in product[:3]))


def test_three_squares_have_no_such_identity_at_fifteen():
    # a bilinear formula with integer coefficients would map (1,1,1), (2,1,0) to an
    # integer vector of squared length 15; there is none
    found = [(a, b, c) for a in range(4) for b in range(4) for c in range(4)
             if a * a + b * b + c * c == 15]
    assert found == []
    fifteen = quaternion.mul([1.0, 1.0, 1.0, 0.0], [2.0, 1.0, 0.0, 0.0])
    assert np.sum(fifteen**2) == 15.0 and np.all(fifteen == np.round(fifteen))


# --- thm-complex-pairs ----------------------------------------------------------------------------

def pair(q):
    return q.a + sp.I * q.b, q.c + sp.I * q.d


def test_complex_pairs_formula_and_a_forgotten_conjugate():
    al, be = pair(P)
    ga, de = pair(Q)
    expected = sp.Matrix(pair(Quaternion(*(left(P) * components(Q)))))
    good = sp.Matrix([al * ga - be * sp.conjugate(de), al * de + be * sp.conjugate(ga)])
    assert timed(good, expected)
    assert not timed(sp.Matrix([al * ga - be * de, al * de + be * ga]), expected)
    assert not timed(sp.Matrix([al * ga - sp.conjugate(be) * de,
                                al * de + be * sp.conjugate(ga)]), expected)


def test_j_conjugates_what_it_passes():
    c, d = sp.symbols("c d", real=True)
    j = Quaternion(0, 0, 1, 0)
    z = Quaternion(c, d, 0, 0)
    z_bar = Quaternion(c, -d, 0, 0)
    assert components(j * z) == components(z_bar * j)
    assert components(j * z) != components(z * j)


# --- the package against both forms and an mpmath oracle ---------------------------------------

def test_mul_agrees_with_both_proven_forms_and_mpmath():
    rng = np.random.default_rng(11)
    ps, qs = rng.normal(size=(2, 2000, 4))
    got = quaternion.mul(ps, qs)
    pa, pb = ps[:, 0] + 1j * ps[:, 1], ps[:, 2] + 1j * ps[:, 3]
    qa, qb = qs[:, 0] + 1j * qs[:, 1], qs[:, 2] + 1j * qs[:, 3]
    first, second = pa * qa - pb * np.conj(qb), pa * qb + pb * np.conj(qa)
    pairs = np.stack([first.real, first.imag, second.real, second.imag], axis=1)
    vectors = np.concatenate((
        (ps[:, 0] * qs[:, 0] - np.einsum("ij,ij->i", ps[:, 1:], qs[:, 1:]))[:, None],
        ps[:, :1] * qs[:, 1:] + qs[:, :1] * ps[:, 1:] + np.cross(ps[:, 1:], qs[:, 1:])), axis=1)
    scale = (np.linalg.norm(ps, axis=1) * np.linalg.norm(qs, axis=1))[:, None]
    assert np.max(np.abs(got - pairs) / scale) < 1e-15
    assert np.max(np.abs(got - vectors) / scale) < 1e-15
    for n in range(0, 2000, 97):
        exact = to_float(hamilton(ps[n], qs[n]))
        assert np.max(np.abs(got[n] - exact)) <= 4 * np.finfo(float).eps * scale[n, 0]


def test_unit_group_has_forty_commuting_pairs():
    units = np.concatenate([np.eye(4), -np.eye(4)])
    products = quaternion.mul(units[:, None, :], units[None, :, :])
    members = {tuple(u) for u in units}
    assert all(tuple(x) in members for x in products.reshape(-1, 4))
    assert np.all(products == products.transpose(1, 0, 2), axis=-1).sum() == 40


# --- the cycle figure ---------------------------------------------------------------------------

def test_cycle_figure_draws_units_at_the_cross_products():
    fig = plotting.hamilton_cycle()
    space, cycle = fig.axes
    drawn = {line.get_gid(): np.array(line.get_data_3d()).T
             for line in space.get_lines() if line.get_gid()}
    e = dict(zip("ijk", np.eye(3)))
    for a, b, c in ("ijk", "jki", "kij"):
        start, stop = drawn[a + b]
        np.testing.assert_array_equal(start, np.zeros(3))
        np.testing.assert_array_equal(stop, np.cross(e[a], e[b]))
        np.testing.assert_array_equal(stop, e[c])
    labels = [t.get_text() for t in space.texts]
    assert any(t.startswith("$k = ij$") for t in labels)
    assert any(t.startswith("$i = jk$") for t in labels)
    assert fig.get_facecolor()[3] == 0.0  # transparent: the figure sits on the page, light or dark


def test_cycle_figure_arrows_run_i_to_j_to_k():
    cycle = plotting.hamilton_cycle().axes[1]
    places = {t.get_text().strip("$"): np.array(t.get_position())
              for t in cycle.texts if t.get_text() in ("$i$", "$j$", "$k$")}
    arrows = [t for t in cycle.texts if getattr(t, "arrow_patch", None) is not None]
    assert len(arrows) == 3
    order = []
    for arrow in arrows:
        tail, head = np.array(arrow.xyann), np.array(arrow.xy)
        nearest = lambda p: min(places, key=lambda n: np.linalg.norm(places[n] - p))
        order.append((nearest(tail), nearest(head)))
    assert sorted(order) == [("i", "j"), ("j", "k"), ("k", "i")]
    products = {t.get_text() for t in cycle.texts}
    assert {"$ij = k$", "$jk = i$", "$ki = j$"} <= products
