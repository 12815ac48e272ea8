"""Chapter 5: the sandwich, stated independently of the chapter.

Each theorem is checked as stated, and perturbed versions (a wrong sign, theta for 2 theta, a
dropped unit constraint, a swapped product) must be rejected. Numerical tests compare the package
with the theorems, and the figure tests read back the data drawn.
"""

from __future__ import annotations

import time

import numpy as np
import pytest
import sympy as sp

from rotors import quaternion, rodrigues, symbolic
from rotors.book import plotting

THETA = sp.symbols("theta", real=True)
R = sp.symbols("r", real=True)
K, V, U = symbolic.vector("k"), symbolic.vector("v"), symbolic.vector("u")
A, B = symbolic.vector("a"), symbolic.vector("b")
PV = symbolic.quaternion(0, V)
C, S = sp.cos(THETA), sp.sin(THETA)
Q = symbolic.quaternion(C, S * K)
Q_CONJ = symbolic.quaternion(C, -S * K)


def rodrigues_formula(vec, axis, angle):
    return (vec * sp.cos(angle) + axis.cross(vec) * sp.sin(angle)
            + axis * axis.dot(vec) * (1 - sp.cos(angle)))


def general(name):
    return symbolic.quaternion(sp.Symbol(f"{name}_s", real=True), symbolic.vector(name))


def timed_is_identity(*args, **kwargs):
    """Return the answer and the CPU seconds it took (CPU time: other loads do not count)."""
    start = time.process_time()
    result = symbolic.is_identity(*args, **kwargs)
    return result, time.process_time() - start


# --- the two vector facts -----------------------------------------------------------------

def test_cross_product_is_perpendicular_to_its_factor():
    assert symbolic.is_identity(K.cross(V).dot(K), 0)
    assert symbolic.is_identity(K.cross(V).dot(V), 0)
    assert not symbolic.is_identity(K.cross(V).dot(U), 0)


def test_crossing_back_with_a_unit_axis_gives_the_perpendicular_part():
    lhs = K.cross(V).cross(K)
    assert symbolic.is_identity(lhs, V - K * K.dot(V), unit=[K])
    assert not symbolic.is_identity(lhs, V - K * K.dot(V))                       # no unit
    assert not symbolic.is_identity(lhs, K * K.dot(V) - V, unit=[K])             # sign
    assert not symbolic.is_identity(K.cross(K.cross(V)), V - K * K.dot(V), unit=[K])  # order


# --- thm-sandwich -------------------------------------------------------------------------

def test_sandwich_is_rodrigues_with_twice_the_angle_and_under_two_seconds():
    ok, seconds = timed_is_identity(Q * PV * Q_CONJ,
                                    symbolic.quaternion(0, rodrigues_formula(V, K, 2 * THETA)),
                                    unit=[K])
    assert ok
    assert seconds < 2.0, f"the proof took {seconds:.2f} s of CPU time"


@pytest.mark.parametrize("lhs, rhs, unit", [
    (Q * PV * Q_CONJ, symbolic.quaternion(0, rodrigues_formula(V, K, THETA)), [K]),
    (Q * PV * Q_CONJ, symbolic.quaternion(0, rodrigues_formula(V, K, 2 * THETA)), []),
    (Q * PV * Q, symbolic.quaternion(0, rodrigues_formula(V, K, 2 * THETA)), [K]),
    (Q_CONJ * PV * Q, symbolic.quaternion(0, rodrigues_formula(V, K, 2 * THETA)), [K]),
    (Q * PV * Q_CONJ, symbolic.quaternion(0, rodrigues_formula(V, K, -2 * THETA)), [K]),
], ids=["theta-for-2theta", "no-unit", "q-for-qstar", "swapped-sides", "wrong-sign"])
def test_sandwich_perturbed_is_rejected(lhs, rhs, unit):
    assert not symbolic.is_identity(lhs, rhs, unit=unit)


def test_sandwich_real_part_is_zero_only_with_the_unit_axis():
    assert symbolic.is_identity((Q * PV * Q_CONJ).a, 0)  # holds even without |k| = 1
    assert not symbolic.is_identity((Q * PV * Q).a, 0, unit=[K])


# --- thm-half-angle -----------------------------------------------------------------------

Q_HALF = symbolic.quaternion(sp.cos(THETA / 2), sp.sin(THETA / 2) * U)


def test_half_angle_rotor_rotates_by_theta():
    assert symbolic.is_identity(Q_HALF * PV * Q_HALF.conjugate(),
                                symbolic.quaternion(0, rodrigues_formula(V, U, THETA)), unit=[U])


@pytest.mark.parametrize("rhs_angle, unit", [(2 * THETA, [U]), (THETA / 2, [U]), (THETA, [])],
                         ids=["2theta", "theta/2", "no-unit"])
def test_half_angle_perturbed_is_rejected(rhs_angle, unit):
    assert not symbolic.is_identity(Q_HALF * PV * Q_HALF.conjugate(),
                                    symbolic.quaternion(0, rodrigues_formula(V, U, rhs_angle)),
                                    unit=unit)


def test_from_axis_angle_is_the_half_angle_rotor():
    rng = np.random.default_rng(1)
    axis = rng.normal(size=(200, 3))
    angle = rng.uniform(-np.pi, np.pi, size=200)
    unit_axis = axis / np.linalg.norm(axis, axis=1, keepdims=True)
    expected = np.concatenate([np.cos(angle / 2)[:, None],
                               np.sin(angle / 2)[:, None] * unit_axis], axis=1)
    np.testing.assert_allclose(quaternion.from_axis_angle(axis, angle), expected, atol=1e-15)


def test_rotate_agrees_with_rodrigues_to_a_few_ulp():
    rng = np.random.default_rng(5)
    n = 100_000
    axes = rng.normal(size=(n, 3))
    angles = rng.uniform(-np.pi, np.pi, size=n)
    vectors = rng.normal(size=(n, 3))
    by_rotor = quaternion.rotate(quaternion.from_axis_angle(axes, angles), vectors)
    by_formula = rodrigues.rotate(vectors, axes, angles)
    ulp = np.abs(by_rotor - by_formula).max(axis=1) / np.spacing(np.linalg.norm(vectors, axis=1))
    assert ulp.max() <= 16


# --- thm-unit-inverse ---------------------------------------------------------------------

ONE = symbolic.quaternion(1, sp.zeros(3, 1))


def test_conjugate_is_the_inverse_of_a_unit_quaternion():
    q = general("m")
    assert symbolic.is_identity(q * q.conjugate(), ONE, unit=[q])
    assert symbolic.is_identity(q.conjugate() * q, ONE, unit=[q])
    norm2 = q.a**2 + q.b**2 + q.c**2 + q.d**2
    assert symbolic.is_identity(q * q.conjugate(), symbolic.quaternion(norm2, sp.zeros(3, 1)))


def test_conjugate_is_not_the_inverse_without_unit_length():
    q = general("m")
    assert not symbolic.is_identity(q * q.conjugate(), ONE)
    minus_one = symbolic.quaternion(-1, sp.zeros(3, 1))
    assert not symbolic.is_identity(q * q.conjugate(), minus_one, unit=[q])   # wrong sign
    assert not symbolic.is_identity(q * q, ONE, unit=[q])                     # q is not q*


# --- thm-sandwich-scale -------------------------------------------------------------------

Q_BIG = symbolic.quaternion(R * C, R * S * K)
Q_BIG_INV = symbolic.quaternion(C / R, -S * K / R)
V2 = rodrigues_formula(V, K, 2 * THETA)


def test_non_unit_rotor_scales_with_the_conjugate_and_rotates_with_the_inverse():
    assert symbolic.is_identity(Q_BIG * Q_BIG_INV, ONE, unit=[K])
    assert symbolic.is_identity(Q_BIG * PV * Q_BIG.conjugate(),
                                symbolic.quaternion(0, R**2 * V2), unit=[K])
    assert symbolic.is_identity(Q_BIG * PV * Q_BIG_INV, symbolic.quaternion(0, V2), unit=[K])


@pytest.mark.parametrize("lhs, rhs", [
    (Q_BIG * PV * Q_BIG.conjugate(), symbolic.quaternion(0, V2)),            # scale dropped
    (Q_BIG * PV * Q_BIG.conjugate(), symbolic.quaternion(0, R * V2)),        # |q| for |q|^2
    (Q_BIG * PV * Q_BIG_INV, symbolic.quaternion(0, R**2 * V2)),             # inverse scales
], ids=["no-scale", "r-for-r2", "inverse-scales"])
def test_sandwich_scale_perturbed_is_rejected(lhs, rhs):
    assert not symbolic.is_identity(lhs, rhs, unit=[K])


def test_general_sandwich_scales_lengths_by_the_squared_norm():
    q = general("m")
    out = q * PV * q.conjugate()
    norm2 = q.a**2 + q.b**2 + q.c**2 + q.d**2
    assert symbolic.is_identity(out.a, 0)
    assert symbolic.is_identity(out.b**2 + out.c**2 + out.d**2, norm2**2 * V.dot(V))
    assert not symbolic.is_identity(out.b**2 + out.c**2 + out.d**2, norm2 * V.dot(V))


def test_package_rotate_uses_the_inverse_for_non_unit_rotors():
    rng = np.random.default_rng(3)
    q = rng.normal(size=(100, 4)) * rng.uniform(0.1, 10.0, size=(100, 1))
    v = rng.normal(size=(100, 3))
    unit = q / np.linalg.norm(q, axis=1, keepdims=True)
    np.testing.assert_allclose(quaternion.rotate(q, v), quaternion.rotate(unit, v), atol=1e-13)
    with_conj = quaternion.mul(quaternion.mul(q, quaternion.pure(v)), quaternion.conj(q))[:, 1:]
    np.testing.assert_allclose(np.linalg.norm(with_conj, axis=1),
                               np.sum(q * q, axis=1) * np.linalg.norm(v, axis=1), rtol=1e-12)


# --- thm-composition ----------------------------------------------------------------------

def test_composition_is_the_sandwich_of_pq():
    p, q = general("p"), general("q")
    lhs = p * (q * PV * q.conjugate()) * p.conjugate()
    ok, seconds = timed_is_identity(lhs, (p * q) * PV * (p * q).conjugate())
    assert ok
    assert seconds < 2.0, f"the proof took {seconds:.2f} s of CPU time"


def test_composition_is_not_the_sandwich_of_qp():
    p, q = general("p"), general("q")
    lhs = p * (q * PV * q.conjugate()) * p.conjugate()
    assert not symbolic.is_identity(lhs, (q * p) * PV * (q * p).conjugate())
    assert not symbolic.is_identity(lhs, (p * q) * PV * (q * p).conjugate())


def test_composition_numerically_with_the_package():
    rng = np.random.default_rng(11)
    p = quaternion.from_axis_angle(rng.normal(size=(300, 3)), rng.uniform(-3, 3, size=300))
    q = quaternion.from_axis_angle(rng.normal(size=(300, 3)), rng.uniform(-3, 3, size=300))
    v = rng.normal(size=(300, 3))
    stepwise = quaternion.rotate(p, quaternion.rotate(q, v))
    np.testing.assert_allclose(quaternion.rotate(quaternion.mul(p, q), v), stepwise, atol=1e-13)
    assert np.abs(quaternion.rotate(quaternion.mul(q, p), v) - stepwise).max() > 0.1


# --- thm-reflection -----------------------------------------------------------------------

QA, QB = symbolic.quaternion(0, A), symbolic.quaternion(0, B)
MIRRORED = symbolic.quaternion(0, V - 2 * A * A.dot(V))


def test_unit_pure_quaternion_reflects():
    assert symbolic.is_identity(QA * PV * QA, MIRRORED, unit=[A])


@pytest.mark.parametrize("lhs, rhs, unit", [
    (QA * PV * QA, MIRRORED, []),                                            # no unit
    (QA * PV * QA.conjugate(), MIRRORED, [A]),                               # the sandwich
    (QA * PV * QA, symbolic.quaternion(0, V - A * A.dot(V)), [A]),          # projection
    (QA * PV * QA, symbolic.quaternion(0, 2 * A * A.dot(V) - V), [A]),      # sign
], ids=["no-unit", "conjugate", "factor-one", "sign"])
def test_reflection_perturbed_is_rejected(lhs, rhs, unit):
    assert not symbolic.is_identity(lhs, rhs, unit=unit)


def test_mirror_is_minus_a_half_turn():
    half_turn = symbolic.quaternion(0, rodrigues_formula(V, A, sp.pi))
    assert symbolic.is_identity(QA * PV * QA.conjugate(), half_turn, unit=[A])
    assert symbolic.is_identity(QA * PV * QA, -1 * half_turn, unit=[A])


# --- thm-two-reflections ------------------------------------------------------------------

COS_PHI, N_SIN_PHI = A.dot(B), A.cross(B)
TURNED = (V * (2 * COS_PHI**2 - 1) + 2 * COS_PHI * N_SIN_PHI.cross(V)
          + 2 * N_SIN_PHI * N_SIN_PHI.dot(V))


def test_two_reflections_are_one_sandwich_and_a_rotation_by_twice_the_angle():
    two = QB * (QA * PV * QA) * QB
    assert symbolic.is_identity(two, (QB * QA) * PV * (QB * QA).conjugate(), unit=[A, B])
    assert symbolic.is_identity(two, symbolic.quaternion(0, TURNED), unit=[A, B])
    assert symbolic.is_identity(QB * QA, symbolic.quaternion(-COS_PHI, -N_SIN_PHI))


def test_two_reflections_with_explicit_angles_give_the_half_angle_rotor():
    alpha, phi = sp.symbols("alpha phi", real=True)
    a = sp.Matrix([-sp.sin(alpha), sp.cos(alpha), 0])
    b = sp.Matrix([-sp.sin(alpha + phi), sp.cos(alpha + phi), 0])
    z = sp.Matrix([0, 0, 1])
    ba = symbolic.quaternion(0, b) * symbolic.quaternion(0, a)
    rotor = symbolic.quaternion(sp.cos(phi + sp.pi), sp.sin(phi + sp.pi) * z)
    assert symbolic.is_identity(ba, rotor)
    assert not symbolic.is_identity(ba, symbolic.quaternion(sp.cos(phi), sp.sin(phi) * z))
    two = symbolic.quaternion(0, b) * (symbolic.quaternion(0, a) * PV
                                       * symbolic.quaternion(0, a)) * symbolic.quaternion(0, b)
    assert symbolic.is_identity(two, symbolic.quaternion(0, rodrigues_formula(V, z, 2 * phi)))
    assert not symbolic.is_identity(two, symbolic.quaternion(0, rodrigues_formula(V, z, phi)))


@pytest.mark.parametrize("lhs, rhs, unit", [
    (QA * (QB * PV * QB) * QA, symbolic.quaternion(0, TURNED), [A, B]),      # swapped mirrors
    (QB * (QA * PV * QA) * QB, symbolic.quaternion(0, TURNED), []),          # no unit
    (QB * QA, symbolic.quaternion(COS_PHI, N_SIN_PHI), []),                   # sign of ba
    (QB * (QA * PV * QA) * QB, symbolic.quaternion(
        0, V * COS_PHI + N_SIN_PHI.cross(V) + N_SIN_PHI * N_SIN_PHI.dot(V)), [A, B]),  # phi
], ids=["swapped", "no-unit", "sign", "phi-for-2phi"])
def test_two_reflections_perturbed_is_rejected(lhs, rhs, unit):
    assert not symbolic.is_identity(lhs, rhs, unit=unit)


# --- the Euler-angle counterexample -------------------------------------------------------

def euler_zyx(yaw, pitch, roll):
    qz = quaternion.from_axis_angle([0, 0, 1], np.radians(yaw))
    qy = quaternion.from_axis_angle([0, 1, 0], np.radians(pitch))
    qx = quaternion.from_axis_angle([1, 0, 0], np.radians(roll))
    return quaternion.mul(quaternion.mul(qz, qy), qx)


def apart_degrees(p, q):
    return float(np.degrees(quaternion.to_axis_angle(quaternion.mul(quaternion.conj(p), q))[1]))


def test_euler_angles_do_not_add_in_either_frame():
    start, turn, summed = euler_zyx(30, 20, 10), euler_zyx(10, 20, 30), euler_zyx(40, 40, 40)
    assert apart_degrees(quaternion.mul(turn, start), summed) > 20
    assert apart_degrees(quaternion.mul(start, turn), summed) > 5
    assert apart_degrees(quaternion.mul(euler_zyx(10, 0, 0), euler_zyx(30, 0, 0)),
                         euler_zyx(40, 0, 0)) < 1e-12


# --- figures: the data drawn --------------------------------------------------------------

def lines_by_gid(ax):
    return {line.get_gid(): line for line in ax.get_lines() if line.get_gid()}


@pytest.mark.parametrize("phi, first", [(np.radians(35.0), 0.0), (1.2, 0.4), (2.5, -1.0)])
def test_two_reflections_figure_draws_the_mirrors_and_the_rotation(phi, first):
    v = np.array([0.3, 0.9, 0.0])
    ax = plotting.two_reflections(phi, v, first).axes[0]
    tips = {gid: line.get_xydata()[-1] for gid, line in lines_by_gid(ax).items()}
    a = np.array([-np.sin(first), np.cos(first), 0.0])
    np.testing.assert_allclose(tips["v"], v[:2], atol=1e-15)
    np.testing.assert_allclose(tips["once"], (v - 2 * a * (a @ v))[:2], atol=1e-14)
    np.testing.assert_allclose(tips["twice"], rodrigues.rotate(v, [0, 0, 1], 2 * phi)[:2],
                               atol=1e-14)
    for gid, direction in (("a", first), ("b", first + phi)):
        tip = tips[gid]
        np.testing.assert_allclose(tip / np.linalg.norm(tip),
                                   [-np.sin(direction), np.cos(direction)], atol=1e-14)
    mirror = lines_by_gid(ax)["mirror_b"].get_xydata()
    along = mirror[1] - mirror[0]
    np.testing.assert_allclose(along / np.linalg.norm(along),
                               [np.cos(first + phi), np.sin(first + phi)], atol=1e-14)
    s, x, y, z = np.round([-np.cos(phi), 0.0, 0.0, -np.sin(phi)], 3) + 0.0
    assert not any(c.isdigit() for c in ax.get_title())  # the idea; the numbers in a corner
    (readout,) = [t for t in ax.texts if t.get_gid() == "read-out"]
    assert readout.get_text().startswith(
        rf"$\mathbf{{b}}\mathbf{{a}}$ = [{s:g}, ({x:g}, {y:g}, {z:g})]")


@pytest.mark.parametrize("phi, v, axis", [(np.radians(40.0), (0.6, 0.0, 0.8), (0.0, 0.0, 1.0)),
                                          (2.0, (1.0, -2.0, 0.5), (1.0, 1.0, 1.0))])
def test_two_planes_figure_turns_one_plane_back_and_the_other_twice(phi, v, axis):
    """Left multiplication turns both planes by phi; the sandwich turns the plane of 1 and u
    back and the plane across u by 2 phi (the four-dimensional picture of chapter 5)."""
    along, across = plotting.two_planes(phi, v, axis).axes
    u = np.asarray(axis) / np.linalg.norm(axis)
    a = float(np.dot(v, u))
    radius = np.linalg.norm(np.asarray(v) - a * u)
    tips = {gid: line.get_xydata()[-1] for gid, line in lines_by_gid(along).items()}
    np.testing.assert_allclose(tips["start"], [0.0, a], atol=1e-15)
    np.testing.assert_allclose(tips["left"], a * np.array([-np.sin(phi), np.cos(phi)]), atol=1e-15)
    np.testing.assert_allclose(tips["sandwich"], [0.0, a], atol=1e-15)
    tips = {gid: line.get_xydata()[-1] for gid, line in lines_by_gid(across).items()}
    for gid, turn in (("start", 0.0), ("left", phi), ("sandwich", 2 * phi)):
        np.testing.assert_allclose(tips[gid], radius * np.array([np.cos(turn), np.sin(turn)]),
                                   atol=1e-14)


def test_two_planes_refuses_a_vector_without_both_parts():
    for v in ((0.0, 0.0, 1.0), (1.0, 0.0, 0.0)):
        with pytest.raises(ValueError, match="along the axis and across"):
            plotting.two_planes(0.5, v)


def test_figures_refuse_degenerate_vectors():
    with pytest.raises(ValueError, match="along z"):
        plotting.two_reflections(0.5, (0.0, 0.0, 1.0))


def test_figures_have_a_transparent_face_for_either_page():
    for fig in (plotting.two_reflections(), plotting.two_planes()):
        assert fig.get_facecolor()[3] == 0.0
