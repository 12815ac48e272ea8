"""Chapter 9, attitude error and kinematics: every theorem stated on its own and perturbed
versions rejected; the numerical claims of the chapter (small-angle slopes, integrator
behaviour) measured independently; the chapter's figures checked against what they draw."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from sympy.algebras.quaternion import Quaternion

from rotors import symbolic
from rotors.book import plotting
from rotors import quaternion as qt

from .. import oracles

REF = Quaternion(*sp.symbols("s_r x_r y_r z_r", real=True))
EST = Quaternion(*sp.symbols("s_e x_e y_e z_e", real=True))
TH, T, OM = sp.symbols("theta t Omega", real=True)
U, V = symbolic.vector("u"), symbolic.vector("v")
Q0 = Quaternion(*sp.symbols("a b c d", real=True))
HALF = sp.Rational(1, 2)


def vec(q):
    return sp.Matrix([q.b, q.c, q.d])


# --- thm-error-local-global -------------------------------------------------------------------

def test_local_and_global_error_differ_by_a_conjugation():
    body, world = REF.conjugate() * EST, EST * REF.conjugate()
    assert symbolic.is_identity(REF * body * REF.conjugate(), world, unit=[REF])
    assert body.a == world.a
    assert symbolic.is_identity(vec(body).dot(vec(body)), vec(world).dot(vec(world)), unit=[REF])
    # the vector part of the world error is the body error's rotated by R(q_ref)
    R = sp.Matrix(3, 3, lambda i, j: vec(REF * Quaternion(0, *sp.eye(3)[:, j]) * REF.conjugate())[i])
    assert symbolic.is_identity(R * vec(body), vec(world), unit=[REF])


@pytest.mark.parametrize("wrong", ["other conjugation", "no unit", "body for world", "vector parts equal"])
def test_local_global_perturbed(wrong):
    body, world = REF.conjugate() * EST, EST * REF.conjugate()
    if wrong == "other conjugation":
        assert not symbolic.is_identity(REF.conjugate() * body * REF, world, unit=[REF])
    elif wrong == "no unit":
        assert not symbolic.is_identity(REF * body * REF.conjugate(), world)
    elif wrong == "body for world":
        assert not symbolic.is_identity(body, world, unit=[REF])
    else:
        assert not symbolic.is_identity(vec(body), vec(world), unit=[REF])


def test_error_angle_and_rotation_vectors_numerically():
    rng = np.random.default_rng(9)
    refs = qt.normalize(rng.normal(size=(200, 4)))
    errors = rng.normal(scale=0.3, size=(200, 3))
    ests = qt.mul(refs, qt.from_rotvec(errors)) * rng.choice([-1.0, 1.0], size=(200, 1))
    body = qt.mul(qt.conj(refs), ests)
    world = qt.mul(ests, qt.conj(refs))
    np.testing.assert_allclose(qt.to_rotvec(body), errors, atol=1e-14)
    np.testing.assert_allclose(qt.to_rotvec(world), qt.rotate(refs, errors), atol=1e-14)
    np.testing.assert_allclose(qt.angle_between(refs, ests), np.linalg.norm(errors, axis=1), atol=1e-14)
    for r, e in zip(refs[:10], ests[:10]):
        assert abs(float(oracles.rotation_angle(r, e)) - qt.angle_between(r, e)) < 1e-7


# --- thm-small-angle ----------------------------------------------------------------------------

COS_PHI = (1 - TH**2 / 4) / (1 + TH**2 / 4)
SIN_PHI = TH / (1 + TH**2 / 4)


def small_angle_image(scalar=1):
    q = symbolic.quaternion(scalar, U * TH / 2)
    image = q * symbolic.quaternion(0, V) * q.conjugate()
    return vec(image) / (scalar**2 + TH**2 / 4)


def rodrigues(c, s):
    return V * c + U.cross(V) * s + U * U.dot(V) * (1 - c)


def test_small_angle_form_is_the_rotation_by_twice_arctan_half_theta():
    assert symbolic.is_identity(small_angle_image(), rodrigues(COS_PHI, SIN_PHI), unit=[U])
    assert symbolic.is_identity(SIN_PHI / (1 + COS_PHI), TH / 2)
    series = sp.series(TH - 2 * sp.atan(TH / 2), TH, 0, 7).removeO()
    assert sp.expand(series - (TH**3 / 12 - TH**5 / 80)) == 0


@pytest.mark.parametrize("wrong", ["exact angle", "sine sign", "no unit", "full theta in form"])
def test_small_angle_perturbed(wrong):
    if wrong == "exact angle":
        lhs, rhs, unit = small_angle_image(), rodrigues(sp.cos(TH), sp.sin(TH)), [U]
    elif wrong == "sine sign":
        lhs, rhs, unit = small_angle_image(), rodrigues(COS_PHI, -SIN_PHI), [U]
    elif wrong == "no unit":
        lhs, rhs, unit = small_angle_image(), rodrigues(COS_PHI, SIN_PHI), []
    else:
        q = symbolic.quaternion(1, U * TH)
        lhs = vec(q * symbolic.quaternion(0, V) * q.conjugate()) / (1 + TH**2)
        rhs, unit = rodrigues(COS_PHI, SIN_PHI), [U]
    assert not symbolic.is_identity(lhs, rhs, unit=unit)


def test_small_angle_errors_have_slopes_two_and_three():
    angles = np.logspace(-3, -1, 21)
    axis = np.array([2.0, -3.0, 6.0]) / 7.0
    half = angles[:, None] * axis / 2
    exact = qt.exp(qt.pure(half))
    approx = np.concatenate([np.ones((21, 1)), half], axis=1)
    distance = np.linalg.norm(exact - approx, axis=1)
    angle = qt.angle_between(exact, approx)
    np.testing.assert_allclose(angle, angles - 2 * np.arctan(angles / 2), rtol=1e-6)
    np.testing.assert_allclose(distance, angles**2 / 8, rtol=1e-2)
    assert abs(np.polyfit(np.log(angles), np.log(distance), 1)[0] - 2) < 1e-3
    assert abs(np.polyfit(np.log(angles), np.log(angle), 1)[0] - 3) < 1e-3


def test_small_angle_figure_draws_those_errors():
    angles = np.logspace(-4, 0, 9)
    fig = plotting.small_angle_error(angles, axis=(1.0, 1.0, 0.0))
    lines = {line.get_label(): line for line in fig.axes[0].get_lines()}
    half = angles[:, None] * np.array([1.0, 1.0, 0.0]) / np.sqrt(2) / 2
    exact = qt.exp(qt.pure(half))
    approx = np.concatenate([np.ones((9, 1)), half], axis=1)
    np.testing.assert_allclose(lines["quaternion distance"].get_ydata(), np.linalg.norm(exact - approx, axis=1))
    np.testing.assert_allclose(lines["rotation angle error"].get_ydata(), qt.angle_between(exact, approx))
    assert fig.get_facecolor()[3] == 0.0  # transparent: the figure sits on the page, light or dark


# --- thm-kinematics-body / thm-kinematics-world -----------------------------------------------------

E = symbolic.quaternion(sp.cos(OM * T / 2), U * sp.sin(OM * T / 2))
OMEGA = symbolic.quaternion(0, OM * U)


def test_kinematics_body():
    assert symbolic.is_identity(sp.Derivative(Q0 * E, T), HALF * (Q0 * E) * OMEGA, unit=[U], differentiate=True)


def test_kinematics_world_and_the_rate_relation():
    assert symbolic.is_identity(sp.Derivative(E * Q0, T), HALF * OMEGA * (E * Q0), unit=[U], differentiate=True)
    p = Quaternion(*sp.symbols("p_0 p_1 p_2 p_3", real=True))
    w = symbolic.vector("w")
    assert symbolic.is_identity(p * symbolic.quaternion(0, w), (p * symbolic.quaternion(0, w) * p.conjugate()) * p,
                                unit=[p])


@pytest.mark.parametrize("wrong", ["body rate on the left", "world rate on the right", "no half", "full angle"])
def test_kinematics_perturbed(wrong):
    body, world = Q0 * E, E * Q0
    lhs, rhs = {
        "body rate on the left": (sp.Derivative(body, T), HALF * OMEGA * body),
        "world rate on the right": (sp.Derivative(world, T), HALF * world * OMEGA),
        "no half": (sp.Derivative(body, T), body * OMEGA),
        "full angle": (sp.Derivative(Q0 * symbolic.quaternion(sp.cos(OM * T), U * sp.sin(OM * T)), T),
                       HALF * (Q0 * symbolic.quaternion(sp.cos(OM * T), U * sp.sin(OM * T))) * OMEGA),
    }[wrong]
    assert not symbolic.is_identity(lhs, rhs, unit=[U], differentiate=True)


def test_kinematics_numerically_by_finite_differences():
    rng = np.random.default_rng(4)
    q0 = qt.normalize(rng.normal(size=4))
    omega = np.array([0.4, -1.1, 0.7])
    h = 1e-6
    for t in (0.0, 0.8, 2.5):
        def body(tt):
            return qt.mul(q0, qt.exp(qt.pure(omega * tt / 2)))

        def world(tt):
            return qt.mul(qt.exp(qt.pure(omega * tt / 2)), q0)

        np.testing.assert_allclose((body(t + h) - body(t - h)) / (2 * h), 0.5 * qt.mul(body(t), qt.pure(omega)),
                                   atol=1e-9)
        np.testing.assert_allclose((world(t + h) - world(t - h)) / (2 * h), 0.5 * qt.mul(qt.pure(omega), world(t)),
                                   atol=1e-9)


# --- integration: the chapter's claims measured independently, with a plain loop ---------------

def loop_integrate(q0, rates, dt, rule, renormalise=False):
    q = [np.asarray(q0, dtype=float)]
    for w in rates:
        if rule == "euler":
            nxt = q[-1] + 0.5 * dt * qt.mul(q[-1], qt.pure(w))
        else:
            nxt = qt.mul(q[-1], qt.exp(qt.pure(0.5 * dt * w)))
        q.append(qt.normalize(nxt) if renormalise else nxt)
    return np.array(q)


def test_euler_norm_grows_exactly_by_the_predicted_factor_and_exp_keeps_it():
    rng = np.random.default_rng(12)
    rates = rng.normal(scale=1.0, size=(400, 3))
    dt = 0.01
    q0 = qt.from_euler("ZYX", [0.2, 0.1, -0.3])
    euler = loop_integrate(q0, rates, dt, "euler")
    growth = np.cumprod(np.sqrt(1 + np.sum(rates**2, axis=1) * dt**2 / 4))
    np.testing.assert_allclose(qt.norm(euler[1:]), growth, rtol=1e-13)
    assert growth[-1] - 1 > 1e-3
    exp = loop_integrate(q0, rates, dt, "exp")
    assert np.abs(qt.norm(exp) - 1).max() < 1e-13


def test_renormalising_the_euler_step_leaves_its_attitude_unchanged():
    rng = np.random.default_rng(13)
    rates = rng.normal(size=(300, 3))
    q0 = qt.from_euler("ZYX", [0.2, 0.1, -0.3])
    raw = loop_integrate(q0, rates, 0.02, "euler")
    renormalised = loop_integrate(q0, rates, 0.02, "euler", renormalise=True)
    np.testing.assert_allclose(qt.normalize(raw), renormalised, atol=1e-14)
    assert np.abs(qt.norm(renormalised) - 1).max() < 1e-15


def test_constant_rate_exp_step_exact_and_euler_short_by_the_cubic_deficit():
    spin = np.array([0.3, -0.8, 0.5])
    dt, steps = 0.01, 1000
    q0 = qt.from_euler("ZYX", [1.0, -0.2, 0.5])
    rates = np.broadcast_to(spin, (steps, 3))
    exact = qt.mul(q0, qt.exp(qt.pure(spin * steps * dt / 2)))
    assert qt.angle_between(loop_integrate(q0, rates, dt, "exp")[-1], exact) < 1e-13
    euler_error = qt.angle_between(loop_integrate(q0, rates, dt, "euler")[-1], exact)
    step = np.linalg.norm(spin) * dt
    np.testing.assert_allclose(euler_error, steps * (step - 2 * np.arctan(step / 2)), rtol=1e-6)


def test_sampling_order_start_rate_first_order_mid_rate_second_order():
    def rate(t):
        return np.stack([0.8 * np.cos(0.9 * t), 0.5 + 0.3 * np.sin(1.7 * t), 0.4 * np.ones_like(t)], axis=-1)

    # truth by the exponential step with the mid-step rate and a step 16 times finer
    def run(dt, at, rule, total=4.0):
        t = np.arange(0.0, total, dt)
        return loop_integrate([1.0, 0.0, 0.0, 0.0], rate(t + at * dt), dt, rule)[-1]

    truth = run(0.05 / 16, 0.5, "exp")
    err = {(dt, at): qt.angle_between(run(dt, at, "exp"), truth) for dt in (0.05, 0.025) for at in (0.0, 0.5)}
    assert 1.7 < err[(0.05, 0.0)] / err[(0.025, 0.0)] < 2.3
    assert 3.3 < err[(0.05, 0.5)] / err[(0.025, 0.5)] < 4.7
    assert err[(0.05, 0.5)] < err[(0.05, 0.0)] / 10


def test_gyro_figure_draws_norms_and_errors():
    t = np.linspace(0.0, 2.0, 21)
    truth = qt.from_axis_angle([0.0, 0.0, 1.0], t)
    est = {"a": truth * 1.01, "b": qt.from_axis_angle([0.0, 0.0, 1.0], 1.1 * t)}
    fig = plotting.gyro_integration(t, truth, est)
    top, bottom = fig.axes
    np.testing.assert_allclose(top.get_lines()[0].get_ydata(), 0.01, rtol=1e-12)
    np.testing.assert_allclose(top.get_lines()[1].get_ydata(), 0.0, atol=1e-15)
    np.testing.assert_allclose(bottom.get_lines()[1].get_ydata()[1:], np.degrees(0.1 * t[1:]), rtol=1e-9)
    assert np.isnan(bottom.get_lines()[1].get_ydata()[0])  # zero error at t = 0: no point on a log axis
    assert bottom.get_yscale() == "log"
    assert [line.get_label() for line in top.get_lines()] == ["a", "b"]


def test_error_axes_figure_draws_the_body_axis_and_its_rotation():
    q_ref = qt.from_euler("ZYX", [1.2, 0.4, -0.3])
    q_est = qt.mul(q_ref, qt.from_rotvec([0.02, -0.05, 0.03]))
    fig = plotting.error_axes(q_ref, q_est)
    left, right = fig.axes
    arrows = {c.get_gid(): c for ax in (left, right) for c in ax.collections if c.get_gid()}
    assert set(arrows) == {"body error", "world error", "mix-up"}
    u_b = qt.to_rotvec(qt.mul(qt.conj(q_ref), q_est))
    u_b /= np.linalg.norm(u_b)
    u_w = qt.rotate(q_ref, u_b)
    # the world error's axis is R(q_ref) times the body error's: the solid arrow's direction
    shaft = np.asarray(arrows["world error"]._segments3d)[0]  # 3D segments, before projection
    direction = shaft[1] - shaft[0]
    assert abs(abs(direction @ u_w) / np.linalg.norm(direction) - 1) < 1e-9
    assert fig.get_facecolor()[3] == 0.0  # transparent: the figure sits on the page, light or dark
