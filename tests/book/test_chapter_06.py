"""Chapter 6, the matrix of a rotation: every theorem stated on its own, perturbations rejected,
and the chapter's figure checked against the numbers it claims to draw."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from sympy.algebras.quaternion import Quaternion

from rotors import symbolic
from rotors.book import plotting
from rotors import quaternion as qt

S, X, Y, Z = sp.symbols("s x y z", real=True)
Q = Quaternion(S, X, Y, Z)
P = Quaternion(*sp.symbols("a b c d", real=True))
V = symbolic.vector("v")
NORM2 = S**2 + X**2 + Y**2 + Z**2


def pure(w):
    return Quaternion(0, *w)


def sandwich_matrix(q):
    """M(q), the matrix of v -> q v q* for any q (homogeneous quadratic form)."""
    s, x, y, z = q.a, q.b, q.c, q.d
    return sp.Matrix([
        [s**2 + x**2 - y**2 - z**2, 2 * (x * y - s * z), 2 * (x * z + s * y)],
        [2 * (x * y + s * z), s**2 - x**2 + y**2 - z**2, 2 * (y * z - s * x)],
        [2 * (x * z - s * y), 2 * (y * z + s * x), s**2 - x**2 - y**2 + z**2],
    ])


def rotation_matrix(q):
    """R(q), the unit-quaternion form with diagonal 1 - 2(y^2 + z^2), ..."""
    s, x, y, z = q.a, q.b, q.c, q.d
    return sp.Matrix([
        [1 - 2 * (y**2 + z**2), 2 * (x * y - s * z), 2 * (x * z + s * y)],
        [2 * (x * y + s * z), 1 - 2 * (x**2 + z**2), 2 * (y * z - s * x)],
        [2 * (x * z - s * y), 2 * (y * z + s * x), 1 - 2 * (x**2 + y**2)],
    ])


def left(p):
    a, b, c, d = p.a, p.b, p.c, p.d
    return sp.Matrix([[a, -b, -c, -d], [b, a, -d, c], [c, d, a, -b], [d, -c, b, a]])


def right(p):
    a, b, c, d = p.a, p.b, p.c, p.d
    return sp.Matrix([[a, -b, -c, -d], [b, a, d, -c], [c, -d, a, b], [d, c, -b, a]])


def column(p):
    return sp.Matrix([p.a, p.b, p.c, p.d])


# --- thm-matrix-of-sandwich ------------------------------------------------------------------


def test_sandwich_matrix_equals_the_product_for_every_quaternion():
    assert symbolic.is_identity(Q * pure(V) * Q.conjugate(), pure(sandwich_matrix(Q) * V))


def test_unit_form_equals_sympys_rotation_matrix():
    # sympy's own to_rotation_matrix (which divides by |q|^2) is an independent oracle
    assert symbolic.is_identity(rotation_matrix(Q), Q.to_rotation_matrix(), unit=[Q])


@pytest.mark.parametrize("entry", [(0, 1), (1, 0), (0, 2), (2, 1)])
def test_sandwich_matrix_with_one_wrong_sign_is_rejected(entry):
    wrong = sandwich_matrix(Q)
    i, j = entry
    s_term = wrong[i, j].coeff(S)
    wrong[i, j] = wrong[i, j] - 2 * s_term * S  # flip the sign of the s-term
    assert not symbolic.is_identity(Q * pure(V) * Q.conjugate(), pure(wrong * V))


def test_transposed_matrix_is_the_inverse_rotation_not_the_rotation():
    assert not symbolic.is_identity(Q * pure(V) * Q.conjugate(), pure(sandwich_matrix(Q).T * V))
    assert symbolic.is_identity(Q.conjugate() * pure(V) * Q, pure(sandwich_matrix(Q).T * V))


def test_unit_form_without_the_unit_constraint_is_rejected():
    assert not symbolic.is_identity(sandwich_matrix(Q), rotation_matrix(Q))


def test_package_matrix_matches_the_theorem_numerically():
    rng = np.random.default_rng(60)
    q = rng.normal(size=(2000, 4))
    func = sp.lambdify((S, X, Y, Z), sandwich_matrix(Q) / NORM2, modules="numpy")
    expected = np.moveaxis(np.asarray(func(*q.T)), -1, 0)
    np.testing.assert_allclose(qt.to_matrix(q), expected, rtol=0, atol=1e-14)


# --- thm-matrix-orthogonal, thm-matrix-det ------------------------------------------------------


def test_rotation_matrix_is_orthogonal_for_unit_quaternions():
    R = rotation_matrix(Q)
    assert symbolic.is_identity(R.T * R, sp.eye(3), unit=[Q])
    assert symbolic.is_identity(R * R.T, sp.eye(3), unit=[Q])


def test_orthogonality_without_the_unit_constraint_is_rejected():
    R = rotation_matrix(Q)
    assert not symbolic.is_identity(R.T * R, sp.eye(3))


def test_homogeneous_matrix_scales_by_the_fourth_power_of_the_norm():
    M = sandwich_matrix(Q)
    assert symbolic.is_identity(M.T * M, NORM2**2 * sp.eye(3))
    assert not symbolic.is_identity(M.T * M, NORM2 * sp.eye(3))


def test_determinant_is_one_for_unit_quaternions():
    assert symbolic.is_identity(rotation_matrix(Q).det(), 1, unit=[Q])
    assert symbolic.is_identity(sandwich_matrix(Q).det(), NORM2**3)


@pytest.mark.parametrize("wrong", [-1, 0, 2])
def test_wrong_determinant_is_rejected(wrong):
    assert not symbolic.is_identity(rotation_matrix(Q).det(), wrong, unit=[Q])


def test_determinant_without_the_unit_constraint_is_rejected():
    assert not symbolic.is_identity(rotation_matrix(Q).det(), 1)
    assert not symbolic.is_identity(sandwich_matrix(Q).det(), NORM2**2)


def test_reflection_is_orthogonal_with_determinant_minus_one_and_refused():
    a = np.array([2.0, 3.0, 6.0]) / 7.0
    mirror = np.eye(3) - 2 * np.outer(a, a)
    np.testing.assert_allclose(mirror.T @ mirror, np.eye(3), atol=1e-15)
    assert np.linalg.det(mirror) == pytest.approx(-1.0)
    with pytest.raises(ValueError, match="det"):
        qt.from_matrix(mirror)


# --- thm-product-matrices ------------------------------------------------------------------------


def pair(c):
    return sp.Matrix([c[0] + sp.I * c[1], c[2] + sp.I * c[3]])


def pair_product(first, second):
    (a, b), (c, d) = first, second
    return sp.Matrix([a * c - b * sp.conjugate(d), a * d + b * sp.conjugate(c)])


def test_left_and_right_product_matrices():
    pq = pair_product(pair(column(P)), pair(column(Q)))
    assert symbolic.is_identity(pq, pair(left(P) * column(Q)))
    assert symbolic.is_identity(pq, pair(right(Q) * column(P)))
    # and against sympy's product
    assert symbolic.is_identity(P * Q, Quaternion(*(right(Q) * column(P))))


def test_swapped_product_matrices_are_rejected():
    pq = pair_product(pair(column(P)), pair(column(Q)))
    assert not symbolic.is_identity(pq, pair(left(Q) * column(P)))
    assert not symbolic.is_identity(pq, pair(right(P) * column(Q)))
    assert not symbolic.is_identity(pq, pair(left(P).T * column(Q)))


def test_product_matrices_agree_with_the_package():
    rng = np.random.default_rng(61)
    p, q = rng.normal(size=(2, 4))
    L = np.asarray(left(Quaternion(*p)), dtype=float)
    Rm = np.asarray(right(Quaternion(*q)), dtype=float)
    np.testing.assert_allclose(L @ q, qt.mul(p, q), atol=1e-14)
    np.testing.assert_allclose(Rm @ p, qt.mul(p, q), atol=1e-14)


def test_sandwich_as_four_by_four_block():
    assert symbolic.is_identity(left(Q) * right(Q.conjugate()), sp.diag(1, rotation_matrix(Q)), unit=[Q])
    assert not symbolic.is_identity(left(Q) * right(Q), sp.diag(1, rotation_matrix(Q)), unit=[Q])


# --- thm-matrix-composition -----------------------------------------------------------------------


def test_matrix_of_a_product_is_the_product_of_the_matrices():
    assert symbolic.is_identity(sandwich_matrix(P * Q), sandwich_matrix(P) * sandwich_matrix(Q))


def test_swapped_composition_is_rejected():
    assert not symbolic.is_identity(sandwich_matrix(Q * P), sandwich_matrix(P) * sandwich_matrix(Q))


def test_composition_numerically_for_unit_quaternions():
    rng = np.random.default_rng(62)
    p, q = qt.normalize(rng.normal(size=(2, 500, 4)))
    np.testing.assert_allclose(qt.to_matrix(qt.mul(p, q)), qt.to_matrix(p) @ qt.to_matrix(q), atol=1e-14)


# --- thm-matrix-turned-axis -----------------------------------------------------------------------


def test_turn_about_a_turned_axis_is_the_conjugated_quaternion():
    t = sp.Symbol("theta", real=True)
    k = symbolic.vector("k")
    r = Quaternion(sp.cos(t / 2), *(k * sp.sin(t / 2)))
    turned = Quaternion(sp.cos(t / 2), *(rotation_matrix(Q) * k * sp.sin(t / 2)))
    # linear in k: the algebra needs only |q| = 1
    assert symbolic.is_identity(turned, Q * r * Q.conjugate(), unit=[Q])
    assert not symbolic.is_identity(turned, Q.conjugate() * r * Q, unit=[Q, k])
    assert not symbolic.is_identity(turned, Q * r * Q.conjugate(), unit=[k])


def test_body_turn_multiplies_on_the_right():
    rng = np.random.default_rng(63)
    q = qt.normalize(rng.normal(size=4))
    k = rng.normal(size=3)
    k /= np.linalg.norm(k)
    r = qt.from_axis_angle(k, 0.7)
    body_axis = qt.to_matrix(q) @ k
    about_body_axis = qt.mul(qt.from_axis_angle(body_axis, 0.7), q)
    np.testing.assert_allclose(qt.canonical(about_body_axis), qt.canonical(qt.mul(q, r)), atol=1e-15)
    assert not np.allclose(qt.canonical(about_body_axis), qt.canonical(qt.mul(r, q)))


# --- thm-double-cover ---------------------------------------------------------------------------


def test_minus_q_gives_the_same_rotation():
    minus = Quaternion(-S, -X, -Y, -Z)
    assert symbolic.is_identity(minus * pure(V) * minus.conjugate(), pure(rotation_matrix(Q) * V), unit=[Q])


def test_other_sign_changes_are_different_rotations():
    # flipping only the scalar (q -> -q*) is the inverse rotation, not the same one
    flipped = Quaternion(-S, X, Y, Z)
    assert not symbolic.is_identity(flipped * pure(V) * flipped.conjugate(), pure(rotation_matrix(Q) * V), unit=[Q])


def test_fixed_vector_forces_a_zero_cross_product_and_the_bare_commutator_is_one_tree():
    w = Quaternion(S, X, Y, Z)
    d = sp.Matrix([X, Y, Z])
    # SymPy expands the commutator into the tree of the right-hand side: nothing to decide
    assert w * pure(V) - pure(V) * w == pure(2 * d.cross(V))
    gap = (w * pure(V) * w.conjugate() - pure(V)) * w
    assert gap != pure(2 * d.cross(V))
    assert symbolic.is_identity(gap, pure(2 * d.cross(V)), unit=[w])
    assert not symbolic.is_identity(gap, pure(2 * d.cross(V)))
    assert not symbolic.is_identity(gap, pure(2 * V.cross(d)), unit=[w])


def test_sign_repair_follows_the_motion_and_aliases_beyond_a_half_turn():
    axis = np.array([2.0, 3.0, 6.0]) / 7.0

    def repaired(angles):
        samples = qt.from_axis_angle(axis, angles)
        flips = np.sign(np.einsum("ni,ni->n", samples[1:], samples[:-1]))
        return samples * np.concatenate([[1.0], np.cumprod(flips)])[:, None]

    angles = np.linspace(0.0, 3 * np.pi, 301)
    expected = np.concatenate([np.cos(angles / 2)[:, None], np.outer(np.sin(angles / 2), axis)], axis=1)
    np.testing.assert_allclose(repaired(angles), expected, atol=1e-14)
    spun = repaired(np.radians(250.0) * np.arange(12))
    steps = qt.mul(qt.conj(spun[:-1]), spun[1:])
    np.testing.assert_allclose(np.degrees(2 * np.arctan2(steps[:, 1:] @ axis, steps[:, 0])), -110.0)


def test_only_plus_or_minus_q_give_the_same_matrix_numerically():
    rng = np.random.default_rng(64)
    q = qt.normalize(rng.normal(size=(1000, 4)))
    np.testing.assert_array_equal(qt.to_matrix(-q), qt.to_matrix(q))
    back = qt.from_matrix(qt.to_matrix(q))
    np.testing.assert_allclose(np.abs(np.einsum("ni,ni->n", back, q)), 1.0, atol=1e-14)


def test_double_cover_figure_draws_the_half_angle_path_and_its_matrix():
    axis = np.array([2.0, 3.0, 6.0]) / 7.0
    fig = plotting.double_cover((2.0, 3.0, 6.0), samples=401)
    top, bottom = fig.axes
    components = [line for line in top.get_lines() if line.get_label() in ("$s$", "$x$", "$y$", "$z$")]
    assert [line.get_label() for line in components] == ["$s$", "$x$", "$y$", "$z$"]
    t = components[0].get_xdata()
    np.testing.assert_allclose([t[0], t[-1]], [0.0, 4.0 * np.pi])
    drawn_q = np.stack([line.get_ydata() for line in components], axis=-1)
    expected = np.concatenate([np.cos(t / 2)[:, None], np.outer(np.sin(t / 2), axis)], axis=1)
    np.testing.assert_allclose(drawn_q, expected, atol=1e-15)
    # q is -q(0) half way (t = 2 pi) and back at the end (t = 4 pi)
    middle = len(t) // 2
    assert t[middle] == pytest.approx(2.0 * np.pi)
    np.testing.assert_allclose(drawn_q[middle], -drawn_q[0], atol=1e-15)
    np.testing.assert_allclose(drawn_q[-1], drawn_q[0], atol=1e-15)
    # the bottom panel: the distances of q from q(0) and of its matrix from I
    (R_far,) = [line for line in bottom.get_lines() if line.get_gid() == "matrix distance"]
    drawn_R = R_far.get_ydata()
    np.testing.assert_allclose(drawn_R, np.linalg.norm(qt.to_matrix(expected) - np.eye(3),
                                                       axis=(1, 2)), atol=1e-14)
    assert drawn_R[middle] < 1e-14
    # the 2 pi mark is drawn in both panels
    for ax in (top, bottom):
        assert any(np.allclose(line.get_xdata(), 2.0 * np.pi) for line in ax.get_lines())
    assert fig.get_facecolor()[3] == 0.0  # transparent: the figure sits on the page, light or dark
