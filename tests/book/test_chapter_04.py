"""Chapter 4: the guessed rotor on either side of a vector, stated independently of the chapter.

Each theorem is checked as stated, and perturbed versions (a wrong sign, a doubled angle, a
dropped unit constraint, a swapped product) must be rejected. The figure tests read back the
data drawn and compare them with the theorems' closed forms.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from rotors import quaternion, rodrigues, symbolic
from rotors.book import plotting

THETA = sp.symbols("theta", real=True)
A = sp.symbols("a", real=True)
K = symbolic.vector("k")
V = symbolic.vector("v")
V_PERP = V - K * K.dot(V)
V_PAR = A * K


def rotor(angle=THETA, axis=K):
    return symbolic.quaternion(sp.cos(angle), sp.sin(angle) * axis)


def pure(vec):
    return symbolic.quaternion(0, vec)


def rodrigues_formula(vec, axis, angle):
    return (vec * sp.cos(angle) + axis.cross(vec) * sp.sin(angle)
            + axis * axis.dot(vec) * (1 - sp.cos(angle)))


def norm2(q):
    return q.a**2 + q.b**2 + q.c**2 + q.d**2


# --- thm-sides-unit-guess -----------------------------------------------------------------

def test_guessed_rotor_is_a_unit_quaternion():
    assert symbolic.is_identity(norm2(rotor()), 1, unit=[K])


def test_guessed_rotor_unit_length_needs_a_unit_axis():
    assert not symbolic.is_identity(norm2(rotor()), 1)


# --- thm-sides-left-product ---------------------------------------------------------------

LEFT_FORMULA = symbolic.quaternion(-sp.sin(THETA) * K.dot(V),
                                   sp.cos(THETA) * V + sp.sin(THETA) * K.cross(V))


def test_left_product_formula_for_any_axis():
    assert symbolic.is_identity(rotor() * pure(V), LEFT_FORMULA)


@pytest.mark.parametrize("wrong", [
    symbolic.quaternion(sp.sin(THETA) * K.dot(V), sp.cos(THETA) * V + sp.sin(THETA) * K.cross(V)),
    symbolic.quaternion(-sp.sin(THETA) * K.dot(V), sp.cos(THETA) * V - sp.sin(THETA) * K.cross(V)),
], ids=["real-sign", "cross-sign"])
def test_left_product_formula_with_a_wrong_sign_is_rejected(wrong):
    assert not symbolic.is_identity(rotor() * pure(V), wrong)


def test_left_product_is_not_the_right_product():
    assert not symbolic.is_identity(pure(V) * rotor(), LEFT_FORMULA)


# --- thm-left-perp ------------------------------------------------------------------------

def test_left_product_turns_the_perpendicular_part_by_theta():
    lhs = rotor() * pure(V_PERP)
    rhs = pure(sp.cos(THETA) * V_PERP + sp.sin(THETA) * K.cross(V_PERP))
    assert symbolic.is_identity(lhs, rhs, unit=[K])
    assert symbolic.is_identity(lhs, pure(rodrigues_formula(V_PERP, K, THETA)), unit=[K])


@pytest.mark.parametrize("rhs, unit", [
    (pure(rodrigues_formula(V_PERP, K, THETA)), []),                  # dropped unit constraint
    (pure(rodrigues_formula(V_PERP, K, -THETA)), [K]),                # wrong sign of the turn
    (pure(rodrigues_formula(V_PERP, K, 2 * THETA)), [K]),             # 2 theta for theta
    (pure(rodrigues_formula(V, K, THETA)), [K]),                      # v for v_perp
], ids=["no-unit", "minus-theta", "two-theta", "whole-v"])
def test_left_perp_perturbed_is_rejected(rhs, unit):
    assert not symbolic.is_identity(rotor() * pure(V_PERP), rhs, unit=unit)


def test_left_perp_numerically_matches_rodrigues():
    rng = np.random.default_rng(7)
    k = rng.normal(size=(500, 3))
    k /= np.linalg.norm(k, axis=1, keepdims=True)
    v = rng.normal(size=(500, 3))
    t = rng.uniform(-np.pi, np.pi, size=500)
    perp = rodrigues.decompose(v, k)[1]
    q = np.concatenate([np.cos(t)[:, None], np.sin(t)[:, None] * k], axis=1)
    out = quaternion.mul(q, quaternion.pure(perp))
    assert np.abs(out[:, 0]).max() < 1e-14
    np.testing.assert_allclose(out[:, 1:], rodrigues.rotate(perp, k, t), atol=1e-14)


# --- thm-left-parallel --------------------------------------------------------------------

PUSHED = symbolic.quaternion(-A * sp.sin(THETA), A * sp.cos(THETA) * K)


def test_left_product_pushes_the_parallel_part_out_of_space():
    assert symbolic.is_identity(rotor() * pure(V_PAR), PUSHED, unit=[K])
    first_form = symbolic.quaternion(-sp.sin(THETA) * K.dot(V_PAR), sp.cos(THETA) * V_PAR)
    assert symbolic.is_identity(rotor() * pure(V_PAR), first_form)


@pytest.mark.parametrize("rhs, unit", [
    (PUSHED, []),                                                          # dropped unit
    (symbolic.quaternion(A * sp.sin(THETA), A * sp.cos(THETA) * K), [K]),  # wrong sign
    (symbolic.quaternion(-A * sp.sin(2 * THETA), A * sp.cos(2 * THETA) * K), [K]),
    (pure(V_PAR), [K]),                                                    # "the axis stays"
], ids=["no-unit", "sign", "two-theta", "unchanged"])
def test_left_parallel_perturbed_is_rejected(rhs, unit):
    assert not symbolic.is_identity(rotor() * pure(V_PAR), rhs, unit=unit)


# --- thm-left-norm ------------------------------------------------------------------------

def test_left_product_keeps_the_four_dimensional_length():
    assert symbolic.is_identity(norm2(rotor() * pure(V)), V.dot(V), unit=[K])


def test_left_norm_perturbed_is_rejected():
    product = rotor() * pure(V)
    assert not symbolic.is_identity(norm2(product), V.dot(V))                 # no unit axis
    three_d = product.b**2 + product.c**2 + product.d**2
    assert not symbolic.is_identity(three_d, V.dot(V), unit=[K])            # 3D length
    assert symbolic.is_identity(three_d, V.dot(V) - sp.sin(THETA)**2 * K.dot(V)**2, unit=[K])
    assert not symbolic.is_identity(three_d, V.dot(V) - sp.cos(THETA)**2 * K.dot(V)**2,
                                    unit=[K])


# --- thm-right-perp -----------------------------------------------------------------------

def test_right_product_turns_the_perpendicular_part_by_minus_theta():
    lhs = pure(V_PERP) * rotor()
    rhs = pure(sp.cos(THETA) * V_PERP - sp.sin(THETA) * K.cross(V_PERP))
    assert symbolic.is_identity(lhs, rhs, unit=[K])
    assert symbolic.is_identity(lhs, pure(rodrigues_formula(V_PERP, K, -THETA)), unit=[K])


@pytest.mark.parametrize("rhs, unit", [
    (pure(rodrigues_formula(V_PERP, K, -THETA)), []),
    (pure(rodrigues_formula(V_PERP, K, THETA)), [K]),
    (pure(rodrigues_formula(V_PERP, K, -2 * THETA)), [K]),
], ids=["no-unit", "plus-theta", "two-theta"])
def test_right_perp_perturbed_is_rejected(rhs, unit):
    assert not symbolic.is_identity(pure(V_PERP) * rotor(), rhs, unit=unit)


def test_right_perp_is_not_the_left_perp():
    assert not symbolic.is_identity(pure(V_PERP) * rotor(), rotor() * pure(V_PERP), unit=[K])


# --- thm-right-parallel -------------------------------------------------------------------

def test_right_product_treats_the_parallel_part_as_the_left_does():
    assert symbolic.is_identity(pure(V_PAR) * rotor(), PUSHED, unit=[K])
    assert symbolic.is_identity(pure(V_PAR) * rotor(), rotor() * pure(V_PAR))


def test_right_parallel_perturbed_is_rejected():
    flipped = symbolic.quaternion(A * sp.sin(THETA), A * sp.cos(THETA) * K)
    assert not symbolic.is_identity(pure(V_PAR) * rotor(), flipped, unit=[K])
    assert not symbolic.is_identity(pure(V_PAR) * rotor(), PUSHED)
    # a general v does not commute with the rotor: only its parallel part does
    assert not symbolic.is_identity(pure(V) * rotor(), rotor() * pure(V), unit=[K])


# --- the closing idea: q v q_minus versus q v q -------------------------------------------

def test_rotor_of_minus_theta_on_the_right_cancels_the_real_part():
    product = rotor() * pure(V) * rotor(-THETA)
    assert symbolic.is_identity(product.a, 0, unit=[K])
    assert not symbolic.is_identity((rotor() * pure(V) * rotor()).a, 0, unit=[K])
    assert symbolic.is_identity((rotor() * pure(V) * rotor()).a,
                                -sp.sin(2 * THETA) * K.dot(V), unit=[K])


# --- figures: the data drawn --------------------------------------------------------------

def lines_by_gid(ax):
    return {line.get_gid(): line for line in ax.get_lines() if line.get_gid()}


@pytest.mark.parametrize("v, axis", [((0.6, 0.0, 0.8), (0.0, 0.0, 1.0)),
                                     ((1.0, -2.0, 0.5), (1.0, 1.0, 1.0))])
def test_leak_figure_draws_the_theorems(v, axis):
    fig = plotting.fourth_dimension_leak(v, axis)
    k = np.asarray(axis) / np.linalg.norm(axis)
    par, perp = rodrigues.decompose(v, k)
    a = float(k @ par)
    (left, right) = fig.axes
    deg = lines_by_gid(left)["real"].get_xdata()
    np.testing.assert_allclose(deg, np.linspace(0, 360, 361))
    t = np.radians(deg)
    drawn = lines_by_gid(left)
    np.testing.assert_allclose(drawn["real"].get_ydata(), -a * np.sin(t), atol=1e-14)
    np.testing.assert_allclose(drawn["length3"].get_ydata(), abs(a * np.cos(t)), atol=1e-14)
    np.testing.assert_allclose(drawn["length4"].get_ydata(), abs(a), atol=1e-14)
    drawn = lines_by_gid(right)
    np.testing.assert_allclose(drawn["real"].get_ydata(), 0.0, atol=1e-14)
    np.testing.assert_allclose(drawn["length3"].get_ydata(), np.linalg.norm(perp), atol=1e-14)
    np.testing.assert_allclose(drawn["length4"].get_ydata(), np.linalg.norm(perp), atol=1e-14)


@pytest.mark.parametrize("angle", [np.pi / 4, 2.0, -1.0])
def test_left_right_figure_draws_plus_and_minus_theta(angle):
    v, axis = np.array([1.0, 2.0, 0.5]), np.array([0.0, 1.0, 1.0])
    ax = plotting.left_right_turn(v, axis, angle).axes[0]
    tips = {gid: line.get_xydata()[1] for gid, line in lines_by_gid(ax).items()}
    r = np.linalg.norm(rodrigues.decompose(v, axis)[1])
    np.testing.assert_allclose(tips["v_perp"], [r, 0.0], atol=1e-14)
    np.testing.assert_allclose(tips["left"], r * np.array([np.cos(angle), np.sin(angle)]),
                               atol=1e-14)
    np.testing.assert_allclose(tips["right"], r * np.array([np.cos(angle), -np.sin(angle)]),
                               atol=1e-14)
    # the title states the idea; the numbers are a read-out in a corner, not the title
    assert not any(c.isdigit() for c in ax.get_title())
    (readout,) = [t for t in ax.texts if t.get_gid() == "read-out"]
    assert readout.get_text() == "real parts of the products: 0 and 0"


def test_left_right_figure_refuses_a_vector_along_the_axis():
    with pytest.raises(ValueError, match="parallel"):
        plotting.left_right_turn((0.0, 0.0, 2.0), (0.0, 0.0, 1.0))


def test_figures_have_a_transparent_face_for_either_page():
    for fig in (plotting.fourth_dimension_leak(), plotting.left_right_turn()):
        assert fig.get_facecolor()[3] == 0.0


def test_each_proof_of_the_chapter_takes_under_two_cpu_seconds():
    import time
    cases = [
        (rotor() * pure(V_PERP), pure(rodrigues_formula(V_PERP, K, THETA)), [K]),
        (rotor() * pure(V_PAR), PUSHED, [K]),
        (norm2(rotor() * pure(V)), V.dot(V), [K]),
        (pure(V_PERP) * rotor(), pure(rodrigues_formula(V_PERP, K, -THETA)), [K]),
    ]
    for lhs, rhs, unit in cases:
        start = time.process_time()
        assert symbolic.is_identity(lhs, rhs, unit=unit)
        assert time.process_time() - start < 2.0
