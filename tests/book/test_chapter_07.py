"""Chapter 7, conversions and Euler angles: every theorem stated on its own, perturbations
rejected, the chapter's numerical claims re-measured, and its figures checked against the
numbers they claim to draw."""

from __future__ import annotations

import warnings

import mpmath
import numpy as np
import pytest
import sympy as sp
from scipy.spatial.transform import Rotation
from sympy.algebras.quaternion import Quaternion

import rotors
from rotors import symbolic
from rotors.book import plotting
from rotors.book._figures_matrix import _naive_from_matrix
from rotors import quaternion as qt

S, X, Y, Z = sp.symbols("s x y z", real=True)
Q = Quaternion(S, X, Y, Z)
K = symbolic.vector("k")
THETA, ALPHA, BETA, GAMMA = sp.symbols("theta alpha beta gamma", real=True)
E = {"x": sp.Matrix([1, 0, 0]), "y": sp.Matrix([0, 1, 0]), "z": sp.Matrix([0, 0, 1])}


def rotation_matrix(p):
    a, b, c, d = p.a, p.b, p.c, p.d
    return sp.Matrix([
        [1 - 2 * (c**2 + d**2), 2 * (b * c - a * d), 2 * (b * d + a * c)],
        [2 * (b * c + a * d), 1 - 2 * (b**2 + d**2), 2 * (c * d - a * b)],
        [2 * (b * d - a * c), 2 * (c * d + a * b), 1 - 2 * (b**2 + c**2)],
    ])


def sandwich_matrix(p):
    a, b, c, d = p.a, p.b, p.c, p.d
    return sp.Matrix([
        [a**2 + b**2 - c**2 - d**2, 2 * (b * c - a * d), 2 * (b * d + a * c)],
        [2 * (b * c + a * d), a**2 - b**2 + c**2 - d**2, 2 * (c * d - a * b)],
        [2 * (b * d - a * c), 2 * (c * d + a * b), a**2 - b**2 - c**2 + d**2],
    ])


def turn(axis, angle):
    return Quaternion(sp.cos(angle / 2), *(axis * sp.sin(angle / 2)))


def cross_matrix(k):
    return sp.Matrix([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])


# --- thm-axis-angle-matrix -----------------------------------------------------------------------


def rodrigues(sign=1):
    Km = cross_matrix(K)
    return sp.eye(3) + sign * sp.sin(THETA) * Km + (1 - sp.cos(THETA)) * Km**2


def test_axis_angle_quaternion_has_rodrigues_matrix():
    assert symbolic.is_identity(rotation_matrix(turn(K, THETA)), rodrigues(), unit=[K])
    # the sandwich itself, with the homogeneous matrix: needs |k| = 1
    assert symbolic.is_identity(sandwich_matrix(turn(K, THETA)), rodrigues(), unit=[K])


def test_rodrigues_matrix_with_a_wrong_sign_or_without_unit_axis_is_rejected():
    assert not symbolic.is_identity(rotation_matrix(turn(K, THETA)), rodrigues(-1), unit=[K])
    assert not symbolic.is_identity(sandwich_matrix(turn(K, THETA)), rodrigues())
    assert not symbolic.is_identity(rotation_matrix(turn(K, THETA)), rodrigues().T, unit=[K])


def test_rodrigues_matrix_matches_the_package_rodrigues_rotation():
    rng = np.random.default_rng(70)
    k = rng.normal(size=3)
    k /= np.linalg.norm(k)
    theta = 2.3
    Km = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    R = np.eye(3) + np.sin(theta) * Km + (1 - np.cos(theta)) * Km @ Km
    v = rng.normal(size=(50, 3))
    np.testing.assert_allclose(v @ R.T, rotors.rodrigues.rotate(v, k, theta), atol=1e-14)
    np.testing.assert_allclose(qt.to_matrix(qt.from_axis_angle(k, theta)), R, atol=1e-15)


# --- thm-trace, thm-matrix-to-quaternion -------------------------------------------------------


def four_q_q(R):
    t = R.trace()
    return sp.Matrix([
        [1 + t, R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]],
        [R[2, 1] - R[1, 2], 1 + 2 * R[0, 0] - t, R[0, 1] + R[1, 0], R[0, 2] + R[2, 0]],
        [R[0, 2] - R[2, 0], R[0, 1] + R[1, 0], 1 + 2 * R[1, 1] - t, R[1, 2] + R[2, 1]],
        [R[1, 0] - R[0, 1], R[0, 2] + R[2, 0], R[1, 2] + R[2, 1], 1 + 2 * R[2, 2] - t],
    ])


COLUMN = sp.Matrix([S, X, Y, Z])


def test_trace_and_diagonal_relations():
    R = rotation_matrix(Q)
    t = R.trace()
    assert symbolic.is_identity(t, 4 * S**2 - 1, unit=[Q])
    for n, c in enumerate((X, Y, Z)):
        assert symbolic.is_identity(1 + 2 * R[n, n] - t, 4 * c**2, unit=[Q])
    # the cosine of the angle, from the trace
    assert symbolic.is_identity((rotation_matrix(turn(K, THETA)).trace() - 1) / 2, sp.cos(THETA), unit=[K])


def test_trace_relations_perturbed_are_rejected():
    R = rotation_matrix(Q)
    t = R.trace()
    assert not symbolic.is_identity(t, 4 * S**2 + 1, unit=[Q])
    assert not symbolic.is_identity(1 + 2 * R[0, 0] - t, 4 * Y**2, unit=[Q])
    # the homogeneous matrix's trace is 4s^2 - |q|^2: equal to 4s^2 - 1 only on the sphere
    assert not symbolic.is_identity(sandwich_matrix(Q).trace(), 4 * S**2 - 1)


def test_matrix_gives_four_q_q_transpose():
    assert symbolic.is_identity(four_q_q(rotation_matrix(Q)), 4 * COLUMN * COLUMN.T, unit=[Q])
    assert symbolic.is_identity(four_q_q(sandwich_matrix(Q)), 4 * COLUMN * COLUMN.T, unit=[Q])


def test_matrix_to_quaternion_perturbed_are_rejected():
    # a transposed matrix is the inverse rotation: the first row and column change sign
    assert not symbolic.is_identity(four_q_q(rotation_matrix(Q).T), 4 * COLUMN * COLUMN.T, unit=[Q])
    conj = sp.Matrix([S, -X, -Y, -Z])
    assert symbolic.is_identity(four_q_q(rotation_matrix(Q).T), 4 * conj * conj.T, unit=[Q])
    # without the unit constraint the unit form does not give 4 q q^T
    assert not symbolic.is_identity(four_q_q(rotation_matrix(Q)), 4 * COLUMN * COLUMN.T)


def test_naive_formula_is_the_first_row_and_agrees_away_from_half_turns():
    rng = np.random.default_rng(71)
    q = qt.canonical(qt.normalize(rng.normal(size=(500, 4))))
    q = q[q[:, 0] > 0.3]
    np.testing.assert_allclose(_naive_from_matrix(qt.to_matrix(q)), q, atol=1e-13)


def test_naive_formula_fails_near_a_half_turn_and_from_matrix_does_not():
    axis = np.array([2.0, 3.0, 6.0]) / 7.0
    delta = np.logspace(-12, 0, 49)
    q = qt.from_axis_angle(axis, np.pi - delta)
    R = qt.to_matrix(q)

    def dist(p):
        return np.minimum(np.linalg.norm(p - q, axis=-1), np.linalg.norm(p + q, axis=-1))

    naive, robust = dist(_naive_from_matrix(R)), dist(qt.from_matrix(R))
    assert robust.max() < 1e-15
    assert np.nanmax(naive) > 0.5  # order one, near the half-turn
    usable = (delta >= 1e-7) & (delta <= 1e-2)
    slope = np.polyfit(np.log10(delta[usable]), np.log10(naive[usable]), 1)[0]
    assert -2.5 < slope < -1.5
    # the exact half-turn: 0 / 0
    assert np.isnan(_naive_from_matrix(np.diag([1.0, -1.0, -1.0]))).any()


def test_naive_error_figure_draws_the_measured_errors():
    axis = (2.0, 3.0, 6.0)
    fig = plotting.matrix_to_quaternion_error(axis)
    ax = fig.axes[0]
    lines = {line.get_label(): line for line in ax.get_lines()}
    robust = lines["quaternion.from_matrix"]
    delta = robust.get_xdata()
    q = qt.from_axis_angle(axis, np.pi - delta)
    expected = np.minimum(np.linalg.norm(qt.from_matrix(qt.to_matrix(q)) - q, axis=-1),
                          np.linalg.norm(qt.from_matrix(qt.to_matrix(q)) + q, axis=-1))
    np.testing.assert_allclose(robust.get_ydata(), np.maximum(expected, 2.0**-60))
    naive = next(line for name, line in lines.items() if name.startswith("naive: $s"))
    assert naive.get_ydata()[np.argmin(naive.get_xdata())] > 0.5
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    # an axis where rounding gives 1 + tr R < 0: marked as inf or NaN
    fig = plotting.matrix_to_quaternion_error((1.0, 2.0, 2.0))
    assert "naive: inf or NaN" in [line.get_label() for line in fig.axes[0].get_lines()]


def test_naive_error_figure_draws_the_formula_it_is_given():
    """Chapter 7 passes its own naive formula: the figure draws that function's errors."""
    axis, delta = (2.0, 3.0, 6.0), np.logspace(-8, 0, 9)
    q = qt.from_axis_angle(axis, np.pi - delta)
    given = lambda R: _naive_from_matrix(R) * np.array([1.0, 1.0, 1.0, 1.0 + 1e-3])  # noqa: E731
    drawn = plotting.matrix_to_quaternion_error(axis, delta, naive=given).axes[0].get_lines()[0]
    error = np.minimum(np.linalg.norm(given(qt.to_matrix(q)) - q, axis=-1),
                       np.linalg.norm(given(qt.to_matrix(q)) + q, axis=-1))
    np.testing.assert_allclose(drawn.get_ydata(), np.maximum(error, 2.0**-60))
    default = plotting.matrix_to_quaternion_error(axis, delta).axes[0].get_lines()[0]
    assert not np.allclose(default.get_ydata(), drawn.get_ydata())
    with pytest.raises(ValueError, match="naive must return"):
        plotting.matrix_to_quaternion_error(axis, delta, naive=lambda R: R)


# --- angle extraction ----------------------------------------------------------------------------


def test_atan2_keeps_tiny_angles_and_acos_loses_them():
    mpmath.mp.dps = 50
    axis = np.array([2.0, 3.0, 6.0]) / 7.0
    theta = 10.0 ** np.arange(-12, 1, 2)
    q = qt.from_axis_angle(axis, theta)
    ref = np.array([float(2 * mpmath.atan2(mpmath.sqrt(sum(mpmath.mpf(float(c)) ** 2 for c in p[1:])),
                                           mpmath.mpf(float(p[0])))) for p in q])
    _, by_package = qt.to_axis_angle(q)
    assert np.all(np.abs(by_package - ref) <= 2 * np.spacing(ref))
    by_acos = 2 * np.arccos(q[:, 0])
    assert np.all(by_acos[theta <= 1e-8] == 0.0)
    assert abs(by_acos[theta == 1e-6][0] - 1e-6) / 1e-6 > 1e-6


# --- thm-intrinsic-extrinsic ---------------------------------------------------------------------


def body_turns(sequence, angles):
    orientation = Quaternion(1, 0, 0, 0)
    for letter, angle in zip(sequence, angles):
        orientation = turn(rotation_matrix(orientation) * E[letter], angle) * orientation
    return orientation


def world_turns(sequence, angles):
    orientation = Quaternion(1, 0, 0, 0)
    for letter, angle in zip(sequence, angles):
        orientation = turn(E[letter], angle) * orientation
    return orientation


@pytest.mark.parametrize("seq", ["zyx", "xzx"])
def test_intrinsic_is_reversed_extrinsic(seq):
    angles = (ALPHA, BETA, GAMMA)
    assert symbolic.is_identity(body_turns(seq, angles), world_turns(seq[::-1], angles[::-1]))


def test_intrinsic_read_as_extrinsic_or_with_angles_unreversed_is_rejected():
    angles = (ALPHA, BETA, GAMMA)
    intrinsic = body_turns("zyx", angles)
    assert not symbolic.is_identity(intrinsic, world_turns("zyx", angles))
    assert not symbolic.is_identity(intrinsic, world_turns("xyz", angles))


SEQUENCES = [a + b + c for a in "xyz" for b in "xyz" for c in "xyz" if a != b and b != c]


@pytest.mark.parametrize("seq", SEQUENCES)
def test_all_twelve_sequences_reversed_round_trip_and_scipy(seq):
    rng = np.random.default_rng(72)
    angles = rng.uniform(-1.5, 1.5, size=(200, 3))
    q_int = qt.from_euler(seq.upper(), angles)
    q_ext = qt.from_euler(seq[::-1], angles[:, ::-1])
    np.testing.assert_allclose(q_int, q_ext, atol=1e-15)
    scipy_q = np.roll(Rotation.from_euler(seq.upper(), angles).as_quat(), 1, axis=-1)
    np.testing.assert_allclose(np.abs(np.einsum("ni,ni->n", q_int, scipy_q)), 1.0, atol=1e-14)
    assert not np.allclose(np.abs(np.einsum("ni,ni->n", q_int, qt.from_euler(seq, angles))), 1.0)


# --- thm-euler-gimbal-lock -----------------------------------------------------------------------


def test_gimbal_lock_leaves_only_the_difference():
    locked = turn(E["z"], ALPHA) * turn(E["y"], sp.pi / 2) * turn(E["x"], GAMMA)
    assert symbolic.is_identity(locked, turn(E["z"], ALPHA - GAMMA) * turn(E["y"], sp.pi / 2))
    minus = turn(E["z"], ALPHA) * turn(E["y"], -sp.pi / 2) * turn(E["x"], GAMMA)
    assert symbolic.is_identity(minus, turn(E["z"], ALPHA + GAMMA) * turn(E["y"], -sp.pi / 2))


def test_gimbal_lock_with_the_wrong_combination_is_rejected():
    locked = turn(E["z"], ALPHA) * turn(E["y"], sp.pi / 2) * turn(E["x"], GAMMA)
    assert not symbolic.is_identity(locked, turn(E["z"], ALPHA + GAMMA) * turn(E["y"], sp.pi / 2))
    assert not symbolic.is_identity(locked, turn(E["y"], sp.pi / 2) * turn(E["z"], ALPHA - GAMMA))
    near = turn(E["z"], ALPHA) * turn(E["y"], sp.pi / 3) * turn(E["x"], GAMMA)
    assert not symbolic.is_identity(near, turn(E["z"], ALPHA - GAMMA) * turn(E["y"], sp.pi / 3))


def test_to_euler_warns_at_the_lock_and_reproduces_the_rotation():
    q = qt.from_euler("ZYX", [0.5, np.pi / 2, 0.2])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        angles = qt.to_euler(q, "ZYX")
    assert [w.category for w in caught] == [rotors.GimbalLockWarning]
    assert angles[0] - angles[2] == pytest.approx(0.3, abs=1e-12)
    back = qt.from_euler("ZYX", angles)
    assert abs(abs(back @ q) - 1.0) < 1e-15


def test_gimbal_figure_draws_constant_entries_only_at_the_lock():
    fig = plotting.gimbal_lock("ZYX", 0.5, 0.2, (np.pi / 2, np.pi / 3), np.pi / 2)
    locked_ax, free_ax = fig.axes[:2]
    for ax, beta in ((locked_ax, np.pi / 2), (free_ax, np.pi / 3)):
        entries = [line for line in ax.get_lines() if line.get_label().startswith("$R_")]
        assert len(entries) == 9
        lam = np.radians(entries[0].get_xdata())
        angles = np.stack([0.5 + lam, np.full_like(lam, beta), 0.2 + lam], axis=-1)
        expected = qt.to_matrix(qt.from_euler("ZYX", angles)).reshape(-1, 9)
        drawn = np.stack([line.get_ydata() for line in entries], axis=-1)
        np.testing.assert_allclose(drawn, expected, atol=1e-15)
        spread = drawn.max(axis=0) - drawn.min(axis=0)
        if beta == np.pi / 2:
            assert spread.max() < 1e-14
        else:
            assert np.count_nonzero(spread < 1e-14) == 1  # only R31 = -sin(beta)
            assert spread[6] < 1e-14
    assert fig.get_facecolor()[3] == 0.0  # transparent: the figure sits on the page, light or dark


# --- thm-euler-composition -----------------------------------------------------------------------


def test_angles_about_one_axis_add():
    assert symbolic.is_identity(turn(K, ALPHA) * turn(K, BETA), turn(K, ALPHA + BETA), unit=[K])


def test_angles_about_one_axis_perturbed_are_rejected():
    assert not symbolic.is_identity(turn(K, ALPHA) * turn(K, BETA), turn(K, ALPHA + BETA))
    assert not symbolic.is_identity(turn(K, ALPHA) * turn(K, BETA), turn(K, ALPHA - BETA), unit=[K])
    assert not symbolic.is_identity(turn(E["z"], ALPHA) * turn(E["x"], BETA), turn(E["x"], BETA) * turn(E["z"], ALPHA))


def test_euler_angles_of_a_composition_are_not_the_sums():
    start, step = np.radians([30.0, 20.0, 10.0]), np.radians([10.0, 15.0, 5.0])
    summed = qt.from_euler("ZYX", start + step)
    for composed in (qt.mul(qt.from_euler("ZYX", start), qt.from_euler("ZYX", step)),
                     qt.mul(qt.from_euler("ZYX", step), qt.from_euler("ZYX", start))):
        assert np.degrees(qt.angle_between(composed, summed)) > 4.0
    # but a world yaw and a body roll do add
    q0 = qt.from_euler("ZYX", start)
    world_yaw = qt.mul(qt.from_euler("ZYX", [0.1, 0, 0]), q0)
    body_roll = qt.mul(q0, qt.from_euler("ZYX", [0, 0, 0.1]))
    np.testing.assert_allclose(qt.to_euler(world_yaw, "ZYX"), start + [0.1, 0, 0], atol=1e-14)
    np.testing.assert_allclose(qt.to_euler(body_roll, "ZYX"), start + [0, 0, 0.1], atol=1e-14)
