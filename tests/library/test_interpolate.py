"""exp, log, slerp and angle_between against sympy and scipy, and their defining properties."""

from __future__ import annotations

import itertools
import math

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation, Slerp
from sympy.algebras.quaternion import Quaternion

from rotors import quaternion as qt

from .. import oracles

quats = arrays(np.float64, 4, elements=st.floats(-10, 10, allow_nan=False)).filter(
    lambda q: np.linalg.norm(q) > 1e-3
)
small = arrays(np.float64, 4, elements=st.floats(-3, 3, allow_nan=False))
params = st.floats(0, 1, allow_nan=False)
rng = np.random.default_rng(21)


def floats(q: Quaternion) -> np.ndarray:
    return np.array([float(sp.N(c, 30)) for c in (q.a, q.b, q.c, q.d)])


def same_rotation(p, q, atol):
    p, q = np.asarray(p), np.asarray(q)
    return min(np.abs(p - q).max(), np.abs(p + q).max()) <= atol


# --- exp and log -----------------------------------------------------------------------------


@pytest.mark.parametrize("q", [(0.5, 1, -2, 0.25), (0, 0, 0, 1), (-2, 0.1, 0.2, 0.3), (1.5, 0, 0, 0), (0, 3, 4, 0)])
def test_exp_and_log_match_sympy(q):
    exact = Quaternion(*[sp.Rational(str(c)) for c in q])
    if any(q[1:]):
        np.testing.assert_allclose(qt.exp(q), floats(exact.exp()), rtol=1e-15, atol=1e-15)
        np.testing.assert_allclose(qt.log(q), floats(exact.log()), rtol=1e-15, atol=1e-15)
    else:  # sympy's exp and log divide 0 by 0 for a real quaternion (NaN): compare with math
        np.testing.assert_allclose(qt.exp(q), [math.exp(q[0]), 0, 0, 0], rtol=1e-15, atol=0)
        np.testing.assert_allclose(qt.log(q), [math.log(q[0]), 0, 0, 0], rtol=1e-15, atol=0)


@given(quats)
def test_exp_of_log_is_q(q):
    np.testing.assert_allclose(qt.exp(qt.log(q)), q, rtol=0, atol=4e-15 * np.linalg.norm(q))


@given(small)
def test_log_of_exp_is_q_for_vector_parts_shorter_than_pi(q):
    assume(np.linalg.norm(q[1:]) < math.pi - 1e-6)
    np.testing.assert_allclose(qt.log(qt.exp(q)), q, rtol=0, atol=1e-14)


@given(st.floats(-math.pi, math.pi, allow_nan=False), arrays(np.float64, 3, elements=st.floats(-1, 1)))
def test_exp_of_half_angle_is_the_rotor(angle, axis):
    assume(np.linalg.norm(axis) > 1e-3)
    k = axis / np.linalg.norm(axis)
    assert same_rotation(qt.exp(np.r_[0.0, k * angle / 2]), qt.from_axis_angle(k, angle), 1e-15)
    assert abs(qt.norm(qt.exp(np.r_[0.0, k * angle / 2])) - 1) <= 4e-16


@given(quats)
def test_log_of_a_unit_quaternion_is_half_the_rotation_vector(q):
    u = qt.canonical(qt.normalize(q))
    log = qt.log(u)
    assert abs(log[0]) <= 2 * np.finfo(float).eps  # ln|u| for |u| within two ulp of 1
    np.testing.assert_allclose(2 * log[1:], qt.to_rotvec(u), rtol=0, atol=2e-15)


def test_exp_and_log_of_real_quaternions():
    np.testing.assert_array_equal(qt.log([1.0, 0, 0, 0]), [0, 0, 0, 0])
    np.testing.assert_allclose(qt.log([-1.0, 0, 0, 0]), [0, math.pi, 0, 0], rtol=0, atol=0)
    np.testing.assert_allclose(qt.log([-math.e, 0, 0, 0]), [1, math.pi, 0, 0], rtol=2.3e-16)  # 2 ulp
    np.testing.assert_allclose(qt.exp(qt.log([-2.0, 0, 0, 0])), [-2, 0, 0, 0], atol=1e-15)
    np.testing.assert_array_equal(qt.exp([0.0, 0, 0, 0]), [1, 0, 0, 0])
    assert qt.log([1e300, 0, 0, 0])[0] == pytest.approx(300 * math.log(10), rel=1e-15)
    assert qt.log([0, 0, 1e-300, 0])[0] == pytest.approx(-300 * math.log(10), rel=1e-15)


def test_exp_is_not_a_group_homomorphism_for_non_commuting_arguments():
    p, q = np.array([0, 1.0, 0, 0]), np.array([0, 0, 1.0, 0])
    assert not np.allclose(qt.exp(p + q), qt.mul(qt.exp(p), qt.exp(q)))
    np.testing.assert_allclose(qt.exp(2 * p), qt.mul(qt.exp(p), qt.exp(p)), atol=1e-15)


# --- slerp -----------------------------------------------------------------------------------


@given(quats, quats)
def test_slerp_end_points(q0, q1):
    u0, u1 = q0 / np.linalg.norm(q0), q1 / np.linalg.norm(q1)
    np.testing.assert_allclose(qt.slerp(q0, q1, 0.0), u0, rtol=0, atol=2.3e-16)
    end = qt.slerp(q0, q1, 1.0)
    assert same_rotation(end, u1, 2.3e-16)
    assert np.dot(end, u0) >= 0.0  # the short path: the end on u0's side


@given(quats, quats, params, params)
def test_slerp_has_constant_angular_speed(q0, q1, t1, t2):
    total = qt.angle_between(q0, q1)
    a, b = qt.slerp(q0, q1, [t1, t2])
    assert qt.angle_between(a, b) == pytest.approx(abs(t2 - t1) * total, abs=4e-15)
    assert qt.angle_between(q0, a) == pytest.approx(t1 * total, abs=4e-15)


@given(quats, quats, params)
def test_slerp_takes_the_short_path_and_keeps_unit_norm(q0, q1, t):
    q = qt.slerp(q0, q1, t)
    assert abs(np.linalg.norm(q) - 1) <= 3 * 2.3e-16  # 3 ulp, the norm's own rounding included
    np.testing.assert_allclose(qt.slerp(q0, -q1, t), q, rtol=0, atol=1e-15)  # -q1: the same path
    assert qt.angle_between(q0, q1) <= math.pi
    assert qt.angle_between(q0, q) <= qt.angle_between(q0, q1) + 4e-15


@given(quats, quats)
def test_slerp_turns_about_one_fixed_axis(q0, q1):
    u0 = q0 / np.linalg.norm(q0)
    assume(qt.angle_between(q0, q1) > 1e-3)
    steps = qt.slerp(q0, q1, np.linspace(0, 1, 7))
    logs = qt.log(qt.mul(steps[1:], qt.conj(u0)))[:, 1:]  # no canonical sign: a half-turn keeps its axis
    axes = logs / np.linalg.norm(logs, axis=-1, keepdims=True)
    np.testing.assert_allclose(axes, np.broadcast_to(axes[0], axes.shape), atol=1e-12)


def test_slerp_matches_scipy():
    q0, q1 = rng.normal(size=(40, 4)), rng.normal(size=(40, 4))
    t = np.linspace(0, 1, 9)
    for a, b in zip(q0, q1):
        ref = Slerp([0, 1], Rotation.from_quat([a, b], scalar_first=True))(t).as_quat(scalar_first=True)
        got = qt.slerp(a, b, t)
        for g, r in zip(got, ref):
            assert same_rotation(g, r, 1e-14)


def test_slerp_of_nearly_equal_and_nearly_opposite_ends():
    q0 = qt.from_axis_angle([1.0, 2.0, 3.0], 0.7)
    step = qt.from_axis_angle([0.0, 1.0, 0.0], 1e-14)
    for q1 in (qt.mul(q0, step), -qt.mul(q0, step), q0, -q0):
        half = qt.slerp(q0, q1, 0.5)
        assert np.all(np.isfinite(half))
        assert abs(np.linalg.norm(half) - 1) <= 2.3e-16
        assert qt.angle_between(q0, half) == pytest.approx(qt.angle_between(q0, q1) / 2, abs=4.5e-16)
        assert qt.angle_between(half, q1) == pytest.approx(qt.angle_between(q0, q1) / 2, abs=4.5e-16)


def test_slerp_t_broadcasts_against_the_leading_axes():
    q0, q1 = rng.normal(size=(3, 4)), rng.normal(size=(3, 4))
    t = np.linspace(0, 1, 5)[:, None]  # (5, 1) against (3,): (5, 3)
    out = qt.slerp(q0, q1, t)
    assert out.shape == (5, 3, 4)
    for i in range(5):
        for j in range(3):
            np.testing.assert_array_equal(out[i, j], qt.slerp(q0[j], q1[j], t[i, 0]))
    assert qt.slerp(q0[0], q1[0], np.linspace(0, 1, 11)).shape == (11, 4)
    assert qt.slerp(q0[0], q1, 0.5).shape == (3, 4)


# --- angle_between ---------------------------------------------------------------------------


def test_angle_between_matches_scipy():
    p, q = rng.normal(size=(500, 4)), rng.normal(size=(500, 4))
    ref = (Rotation.from_quat(p, scalar_first=True).inv() * Rotation.from_quat(q, scalar_first=True)).magnitude()
    np.testing.assert_allclose(qt.angle_between(p, q), ref, atol=1e-14)


@given(quats, quats)
def test_angle_between_is_symmetric_sign_blind_and_invariant(p, q):
    angle = qt.angle_between(p, q)
    assert 0.0 <= angle <= math.pi
    assert qt.angle_between(q, p) == pytest.approx(angle, abs=1e-15)
    assert qt.angle_between(-p, q) == angle
    r = qt.normalize(p + q[::-1] + 1)
    assert qt.angle_between(qt.mul(r, p), qt.mul(r, q)) == pytest.approx(angle, abs=4e-15)
    assert qt.angle_between(p, p) == 0.0


@given(quats)
def test_angle_between_is_the_angle_of_to_axis_angle(q):
    _, angle = qt.to_axis_angle(q)
    assert qt.angle_between([1.0, 0, 0, 0], q) == pytest.approx(angle, abs=1e-15)


# --- accuracy against mpmath at 50 digits -----------------------------------------------------------


ANGLES = [1e-15, 1e-12, 1e-9, 1e-6, 1e-3, 0.1, 1.0, math.pi / 2, 2.0, 3.0,
          math.pi - 1e-6, math.pi - 1e-12, math.pi]


AXES = [
    [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0],
    [1.0, 1e-9, -1e-12], [1e-14, -1.0, 3e-10], [-2e-16, 1e-16, 1.0],  # near the coordinate axes
    [1.0, 1.0, 1.0], [1.0, 1.0, 1.0 + 1e-15], [-1.0, 1.0, -1.0],      # along (1, 1, 1)
    [0.36, -0.48, 0.8],
]


QUARTERS = [k * math.pi / 2 for k in range(-4, 5)]  # exact multiples of 90 degrees


def unit_axis(axis):
    axis = np.asarray(axis)
    return axis / np.linalg.norm(axis)


def quaternions():
    """Unit quaternions (as floats) of every adversarial axis and angle."""
    for axis, angle in itertools.product(AXES, ANGLES + QUARTERS):
        yield qt.from_axis_angle(axis, angle)


def test_exp_within_4_ulp():
    cases = [np.r_[s, unit_axis(axis) * theta]
             for s in (0.0, -1.5, 2.0, 40.0)
             for axis, theta in itertools.product(AXES[:7], [0.0, 1e-15, 1e-8, 0.5, math.pi, 10.0, 60.0])]
    worst = 0.0
    for q in cases:
        ref = oracles.quaternion_exp(q)
        err = max(abs(mpmath.mpf(float(c)) - r) for c, r in zip(qt.exp(q), ref))
        worst = max(worst, oracles.ulps(err, oracles.norm(ref)))
    assert worst <= 4


def test_log_within_2_ulp():
    cases = [*quaternions(), np.array([-1.0, 0, 0, 0]), np.array([2.0, 0, 0, 0]), np.array([0, 0, 0, 1e-300]),
             np.array([1e300, 1e300, 0, 0]), np.array([-3.0, 1e-20, 0, 0]), np.array([0.3, -0.5, 0.7, 0.4])]
    worst_vec = worst_real = 0.0
    for q in cases:
        ref = oracles.quaternion_log(q)
        got = qt.log(q)
        vec_err = max(abs(mpmath.mpf(float(c)) - r) for c, r in zip(got[1:], ref[1:]))
        worst_vec = max(worst_vec, oracles.ulps(vec_err, max(oracles.norm(ref[1:]), mpmath.mpf(2) ** -1022)))
        worst_real = max(worst_real, oracles.ulps(abs(mpmath.mpf(float(got[0])) - ref[0]), max(1, abs(ref[0]))))
    assert worst_vec <= 2
    assert worst_real <= 2



@pytest.mark.parametrize("s", [-2.0, -1.0, -0.75])
def test_log_near_minus_one_with_a_subnormal_vector_part(s):
    """There the angle is near pi and angle / |u| overflows: the direction u / |u| comes first
    (found by hypothesis in the numpy-only wheel test: log returned inf)."""
    tiny = np.finfo(float).tiny
    q = np.array([s, tiny, tiny, tiny])
    got = qt.log(q)
    ref = oracles.quaternion_log(q)
    assert np.isfinite(got).all()
    np.testing.assert_allclose(got, [float(r) for r in ref], rtol=1e-15, atol=0)


def test_slerp_within_4_ulp_for_nearly_equal_and_nearly_opposite_ends():
    worst = 0.0
    q0 = qt.from_axis_angle([0.36, -0.48, 0.8], 1.2)
    for axis, delta, sign in itertools.product(AXES, [0.0, 1e-15, 1e-12, 1e-6, 0.5, 2.0, math.pi - 1e-9], (1, -1)):
        q1 = sign * qt.mul(q0, qt.from_axis_angle(axis, delta))  # -q1: the same rotation, opposite 4-vector
        for t in (0.0, 1e-3, 0.25, 0.5, 0.9, 1.0):
            ref = oracles.slerp(q0, q1, t)
            got = qt.slerp(q0, q1, t)
            worst = max(worst, oracles.ulps(max(abs(mpmath.mpf(float(c)) - r) for c, r in zip(got, ref))))
    assert worst <= 4


def test_angle_between_within_4_ulp_from_1e_12_to_pi():
    worst = 0.0
    p = qt.from_axis_angle([1.0, 2.0, 2.0], 0.8)
    for axis, angle in itertools.product(AXES, [1e-12, 1e-9, 1e-6, 0.1, 1.0, 3.0, math.pi - 1e-9, math.pi]):
        for q in (qt.mul(p, qt.from_axis_angle(axis, angle)), -qt.mul(qt.from_axis_angle(axis, angle), p)):
            ref = oracles.rotation_angle(p, q)
            err = abs(mpmath.mpf(float(qt.angle_between(p, q))) - ref)
            worst = max(worst, oracles.ulps(err, ref))
    assert worst <= 4


@pytest.mark.parametrize("scale", [0.25, 0.5, 2.0, 4.0, 8.0, 2.0**40])
def test_angle_between_within_4_ulp_when_one_side_is_scaled(scale):
    """Scaling q by a power of two changes the exponents of its rows, never the angle: within
    4 ulp from 1e-12 to 3, for one pair and in a batch alike (where q's largest component is a
    power of two or more above p's, no factor may be applied to q's row)."""
    p = qt.from_axis_angle([1.0, 2.0, 2.0], 0.8)
    angles = [1e-12, 1e-9, 1e-6, 0.1, 3.0]
    qs = np.array([scale * qt.mul(p, qt.from_axis_angle(axis, a)) for axis in AXES for a in angles])
    batch = qt.angle_between(np.broadcast_to(p, qs.shape), qs)
    for q, got in zip(qs, batch):
        ref = oracles.rotation_angle(p, q)
        assert oracles.ulps(abs(mpmath.mpf(float(got)) - ref), ref) <= 4, (scale, q)
        assert qt.angle_between(p, q) == got


def test_angle_between_of_exact_quarter_turns():
    for k in range(5):
        q = qt.from_axis_angle([0.0, 1.0, 0.0], k * math.pi / 2)
        expected = min(k, 4 - k) * math.pi / 2
        assert abs(qt.angle_between([1.0, 0, 0, 0], q) - expected) <= 2 * np.spacing(math.pi)


# --- messages, signed zeros, the short-path flip, scale ---------------------------------------------


ONE = [1.0, 0.0, 0.0, 0.0]


CHORD_ZERO = (r"^lerp\(q0, q1, t\)(\[1\])? is the zero quaternion \(the chord passes through "
              r"zero: q1 is a negative multiple of q0 there\)$")


@pytest.mark.parametrize("f", [qt.lerp, qt.nlerp], ids=["lerp", "nlerp"])
@pytest.mark.parametrize(
    "args, message",
    [
        (([1.0, 0.0, 0.0], ONE, 0.5), r"^q0 must have shape \(\.\.\., 4\), got shape \(3,\)$"),
        ((ONE, [[1.0, 0.0]], 0.5), r"^q1 must have shape \(\.\.\., 4\), got shape \(1, 2\)$"),
        ((ONE, ONE, [0.0, np.nan]), r"^t contains NaN or infinity( \(first at .+\))?$"),
        ((np.ones((2, 4)), np.ones((3, 4)), 0.5),
         r"^the leading shapes of q0, q1 and t do not broadcast: \(2,\), \(3,\), \(\)$"),
    ],
)
def test_chord_errors_name_the_arguments(f, args, message):
    with pytest.raises(ValueError, match=message):
        f(*args)


@pytest.mark.parametrize(
    "q0, q1, t",
    [
        (ONE, [-1.0, 0.0, 0.0, 0.0], 0.5),  # the chord passes through 0 halfway
        ([0.0, 2.0, 0.0, 0.0], [0.0, -6.0, 0.0, 0.0], 0.25),  # q1 = -3 q0: zero at t = 1/4
        ([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]], [[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0]],
         0.5),  # one bad row in a batch
    ],
)
def test_nlerp_through_zero_says_why(q0, q1, t):
    with pytest.raises(ValueError, match=CHORD_ZERO):
        qt.nlerp(q0, q1, t)


def test_chords_have_no_negative_zero():
    """The chord of ends whose zero components are negative zeros (a negated key, say) is +0."""
    q1 = -np.array([0.0, 0.0, 0.0, 1.0])  # all of its zeros are -0.0
    for t in (2.0, [0.5, 2.0]):
        for f in (qt.lerp, qt.nlerp):
            out = f(ONE, q1, t)
            zeros = out == 0.0
            assert zeros.sum() == 2 * np.size(t)
            assert not np.signbit(out[zeros]).any(), (f.__name__, out)
    np.testing.assert_array_equal(qt.lerp(ONE, q1, 2.0), [-1.0, 0.0, 0.0, -2.0])


def test_log_has_no_negative_zero():
    """Zero components given as -0.0 (a negated or conjugated quaternion) come out as +0.0."""
    q = np.array([[1.0, -0.0, 0.0, 0.5], [-2.0, -0.0, -0.0, -0.0], [0.5, -0.0, -1.0, -0.0]])
    out = qt.log(q)
    zeros = out == 0.0
    assert zeros.sum() == 6
    assert not np.signbit(out[zeros]).any(), out
    np.testing.assert_allclose(out[0], [0.5 * np.log(1.25), 0.0, 0.0, np.arctan2(0.5, 1.0)], rtol=1e-15)


@pytest.mark.parametrize(
    "args, message",
    [
        (([0.0, 0.0, 0.0, 0.0], ONE, 0.5), r"^q0 is the zero quaternion, which is not invertible and is no rotation$"),
        ((ONE, [0.0, 0.0, 0.0, 0.0], 0.5), r"^q1 is the zero quaternion, which is not invertible and is no rotation$"),
        (([1.0, 0.0, 0.0], ONE, 0.5), r"^q0 must have shape \(\.\.\., 4\), got shape \(3,\)$"),
        ((ONE, ONE, [0.0, np.nan]), r"^t contains NaN or infinity( \(first at .+\))?$"),
        ((ONE, ONE, "x"), r"^t must be real numbers, got 'x'$"),
        ((np.ones((2, 4)), np.ones((3, 4)), 0.5),
         r"^the leading shapes of q0 and q1 do not broadcast: \(2,\), \(3,\)$"),
        ((np.ones((2, 4)), ONE, np.zeros(3)),
         r"^the leading shapes of q0, q1 and t do not broadcast: \(2,\), \(3,\)$"),
        ((np.ones((2, 1, 4)), ONE, np.zeros(3)), None),  # (2, 1) and (3,) broadcast: no error
    ],
)
def test_slerp_errors_name_the_arguments(args, message):
    if message is None:
        assert qt.slerp(*args).shape == (2, 3, 4)
        return
    with pytest.raises(ValueError, match=message):
        qt.slerp(*args)


@pytest.mark.parametrize(
    "q0, q1, half",
    [
        (ONE, [0.0, 0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 1.0]),  # identity to the half turn about z
        ([0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 1.0, 1.0, 0.0]),  # half turns about x and y
        ([0.0, 0.0, 0.0, -2.0], [3.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, -1.0]),  # unnormalised ends
    ],
)
def test_slerp_keeps_q1_when_the_ends_are_exactly_orthogonal(q0, q1, half):
    """q1 is negated only when q0 . q1 < 0: at q0 . q1 = 0 (a half turn apart, both ways as short)
    the path goes to q1 as given, through the normalised midpoint of q0 and q1."""
    out = qt.slerp(q0, q1, [0.0, 0.5, 1.0])
    np.testing.assert_allclose(out, [_unit(q0), _unit(half), _unit(q1)], rtol=0, atol=1e-15)


def _unit(q):
    return np.asarray(q, dtype=float) / np.linalg.norm(q)


def test_slerp_has_no_negative_zero():
    """Ends given negated (all their zeros are -0.0) still give +0.0 components."""
    q0 = -np.array(ONE)
    q1 = -np.array([np.cos(0.25), 0.0, 0.0, np.sin(0.25)])  # a turn of 0.5 about z, negated
    t = np.array([0.0, 0.5, 1.0, 2.0])
    out = qt.slerp(q0, q1, t)
    expected = np.stack([-np.cos(0.25 * t), 0 * t, 0 * t, -np.sin(0.25 * t)], axis=-1)
    np.testing.assert_allclose(out, expected, rtol=0, atol=1e-15)
    assert (out[:, 1:3] == 0.0).all() and not np.signbit(out[:, 1:3]).any(), out


def test_slerp_replaces_q1_by_its_negative_where_q0_dot_q1_is_negative():
    """Row by row: the path from q0 turns by the rotation angle between the ends (0.5), never by 2 pi - 0.5."""
    q0 = np.array([ONE, ONE])
    q1 = np.array([[np.cos(0.25), 0.0, 0.0, np.sin(0.25)], [-np.cos(0.25), 0.0, 0.0, -np.sin(0.25)]])
    out = qt.slerp(q0, q1, np.array([[0.5], [1.0]]))  # (2, 1) against the rows: t down, rows across
    turn = [np.cos(0.125), 0.0, 0.0, np.sin(0.125)]
    np.testing.assert_allclose(out, [[turn, turn], [q1[0], q1[0]]], rtol=0, atol=1e-15)


EPS = 2.0**-52


@pytest.mark.parametrize("s", [709.5, 709.78, -745.0, 0.0])
def test_exp_of_a_real_quaternion_near_the_float_limit_is_real(s):
    """e^[s, 0] = [e^s, 0]: the vector part is zero, not 0 * inf (NaN), where 2 e^s overflows."""
    out = qt.exp([s, 0.0, 0.0, 0.0])
    ref = float(mpmath.exp(mpmath.mpf(s)))
    assert out[0] == pytest.approx(ref, rel=4 * EPS, abs=2.0**-1074)
    np.testing.assert_array_equal(out[1:], [0.0, 0.0, 0.0])
    batch = qt.exp([[s, 0.0, 0.0, 0.0], [s, -0.0, 0.0, -0.0]])
    np.testing.assert_array_equal(batch, [out, out])


def test_exp_returns_large_finite_rows_whose_sum_overflows():
    """e^[709.7, u] with |u| = pi/3 along (1, 1, 1): each component is e^s / 2 (about 8e307),
    finite, but the four add up beyond float64: the rows are returned as they are, alone and
    in a batch, within 4 ulp of mpmath."""
    theta = math.pi / 3
    q = [709.7, *[theta / math.sqrt(3.0)] * 3]
    with mpmath.workdps(40):
        e = mpmath.exp(mpmath.mpf(709.7))
        u = mpmath.sqrt(3 * mpmath.mpf(q[1]) ** 2)
        ref = [float(e * mpmath.cos(u)), *[float(e * mpmath.sin(u) * mpmath.mpf(q[1]) / u)] * 3]
    for out in (qt.exp(q), *qt.exp([q, q, [0.0, 0.0, 0.0, 0.0]])[:2]):
        assert np.isfinite(out).all() and sum(map(float, out)) == math.inf
        np.testing.assert_allclose(out, ref, rtol=4 * EPS, atol=0.0)


def test_exp_of_a_batch_row_overflowing_to_opposite_infinities_is_refused_with_the_reason():
    """e^[710, u] with |u| near 2 would be [-inf, inf, inf, inf] (cos < 0 < sin): a ValueError
    that says so, in a batch as alone (the row's sum, inf - inf, is no warning)."""
    row = [710.0, 2.0, 1e-3, 1e-3]
    for q in (row, [[0.0, 0.0, 0.0, 0.0], row]):
        with pytest.raises(ValueError, match=r"exp\(q\) overflows"):
            qt.exp(q)


def _relative_error(p, q):
    got = qt.angle_between(p, q)
    ref = oracles.rotation_angle(p, q)  # the angle between the exact directions of the given p, q
    return float(abs(mpmath.mpf(float(got)) - ref) / ref / EPS)


def _straddling_pair(theta, seed):
    """p of length just above 1 with largest component 1 + 2**-40, and q = p d for a turn d by
    ``theta``, whose axis is drawn until the largest component of q is below 1: the same length,
    largest components in the binades [1, 2) and [0.5, 1)."""
    local = np.random.default_rng(seed)
    r = local.normal(size=4)
    p = r / np.abs(r).max() * (1.0 + 2.0**-40)
    for _ in range(200):
        q = qt.mul(p, qt.from_axis_angle(local.normal(size=3), theta))
        if np.abs(q).max() < 1.0:
            return p, q
    raise AssertionError("no axis found")  # pragma: no cover


@pytest.mark.parametrize("theta", [1e-9, 1e-6, 1e-3, 0.5, 2.0, math.pi - 1e-3, math.pi - 1e-9])
def test_equal_lengths_on_either_side_of_a_power_of_two_keep_the_4_ulp_promise(theta):
    p, q = _straddling_pair(theta, 7)
    assert np.abs(p).max() >= 1.0 > np.abs(q).max()
    assert _relative_error(p, q) <= 4
    assert _relative_error(q, p) <= 4


@pytest.mark.parametrize("theta", [1e-9, 1e-6, 1e-3, 0.5, 2.0, math.pi - 1e-9])
@pytest.mark.parametrize("k", [-40, -3, -2, 2, 3, 40])
def test_a_power_of_two_of_at_least_4_on_one_quaternion_changes_no_bit(theta, k):
    """Rows whose scales are 4 or more apart are each taken at their own scale (their mantissas):
    scaling one of them exactly by such a power of two is the same direction and the same bits."""
    local = np.random.default_rng(11)
    p = qt.normalize(local.normal(size=4))
    q = qt.mul(p, qt.from_axis_angle(local.normal(size=3), theta))
    assert _relative_error(p, q) <= 4
    scaled = np.ldexp(q, k)
    assert qt.angle_between(p, scaled) == qt.angle_between(p, q)
    assert qt.angle_between(scaled, p) == qt.angle_between(q, p)


# --- lerp and nlerp ---------------------------------------------------------------------------------


Q_START = qt.from_euler("ZYX", [0.3, -0.2, 0.4])


Q_END = qt.from_euler("ZYX", [2.2, 0.6, -0.9])


T = np.linspace(0.0, 1.0, 11)


def test_lerp_is_the_chord_as_given():
    p, q = np.array([2.0, 0.0, 1.0, 0.0]), np.array([0.0, -1.0, 0.0, 3.0])
    expected = (1.0 - T)[:, None] * p + T[:, None] * q
    np.testing.assert_array_equal(qt.lerp(p, q, T), expected)
    # no sign choice: the chord between q and -q passes through zero
    np.testing.assert_array_equal(qt.lerp(Q_START, -Q_START, 0.5), np.zeros(4))


def test_nlerp_is_the_normalised_chord_and_the_rotations_of_slerp():
    n = qt.nlerp(Q_START, Q_END, T)
    np.testing.assert_allclose(qt.norm(n), 1.0, atol=1e-15)
    chord = qt.lerp(Q_START, Q_END, T)
    np.testing.assert_allclose(n, chord / np.linalg.norm(chord, axis=-1, keepdims=True), atol=1e-15)
    ends = qt.nlerp(Q_START, Q_END, np.array([0.0, 1.0]))
    assert qt.angle_between(ends[0], Q_START) < 1e-7
    assert qt.angle_between(ends[1], Q_END) < 1e-7
    # between the same ends nlerp runs through the same great circle as slerp, at another speed
    s = qt.slerp(Q_START, Q_END, T)
    plane = np.linalg.qr(np.stack([Q_START, Q_END], axis=1))[0]
    np.testing.assert_allclose(n - (n @ plane) @ plane.T, 0.0, atol=1e-15)
    np.testing.assert_allclose(s - (s @ plane) @ plane.T, 0.0, atol=1e-15)
    speed = qt.angle_between(n[:-1], n[1:])
    assert speed.max() / speed.min() > 1.1  # not constant speed


def test_lerp_and_nlerp_broadcast_and_do_not_mutate():
    ends = np.stack([Q_START, Q_END])
    copy = ends.copy()
    assert qt.lerp(ends, Q_END, 0.5).shape == (2, 4)
    assert qt.nlerp(Q_START, Q_END, np.zeros((3, 2))).shape == (3, 2, 4)
    assert qt.nlerp(ends[:, None], Q_END, T).shape == (2, 11, 4)
    np.testing.assert_array_equal(ends, copy)


@pytest.mark.parametrize("method", [qt.lerp, qt.nlerp])
def test_lerp_and_nlerp_refuse_bad_input(method):
    with pytest.raises(ValueError, match="q0"):
        method([1.0, 0.0, 0.0], Q_END, 0.5)
    with pytest.raises(ValueError, match="q1 contains NaN"):
        method(Q_START, [np.nan, 0.0, 0.0, 1.0], 0.5)
    with pytest.raises(ValueError, match="t contains NaN"):
        method(Q_START, Q_END, np.inf)
    with pytest.raises(ValueError, match="do not broadcast"):
        method(np.ones((2, 4)), np.ones((3, 4)), 0.5)


def test_nlerp_refuses_a_chord_through_zero():
    with pytest.raises(ValueError, match="chord"):
        qt.nlerp(Q_START, -Q_START, 0.5)


@pytest.mark.parametrize("scale", [1.0, 2.0**-1060, 2.0**-600, 3e150, 2.0**1020])
def test_one_call_of_slerp_gives_the_bits_of_a_batch_at_any_length(scale):
    ends = scale * rng.normal(size=(2, 4))
    t = float(rng.uniform())
    batch = qt.slerp(ends[0][None], ends[1][None], np.array([t]))[0]
    np.testing.assert_array_equal(qt.slerp(ends[0], ends[1], t), batch)
    np.testing.assert_array_equal(qt.slerp(ends[0], ends[1], np.float64(t)), batch)


@pytest.mark.parametrize("q0, q1, t, message", [
    (np.zeros(4), np.array([1.0, 0, 0, 0]), 0.5, "q0 is the zero quaternion"),
    (np.array([1.0, 0, 0, 0]), np.array([np.nan, 0, 0, 0]), 0.5, "q1 contains NaN"),
    (np.array([1.0, 0, 0, 0]), np.array([np.inf, 0, 0, 0]), 0.5, "q1 contains NaN"),
    (np.array([1.0, 0, 0, 0]), np.array([0.0, 1, 0, 0]), math.inf, "t contains NaN"),
    (np.array([1.0, 0, 0]), np.array([0.0, 1, 0, 0]), 0.5, "q0 must have shape"),
])
def test_one_call_of_slerp_refuses_what_a_batch_refuses(q0, q1, t, message):
    with pytest.raises(ValueError, match=message):
        qt.slerp(q0, q1, t)
    with pytest.raises(ValueError, match=message.replace("q0 is", r"q0\[0\] is")):
        qt.slerp(q0[None], q1[None], np.array([t]))


def test_angle_between_of_quaternions_of_very_different_lengths_gives_no_warning():
    # A subnormal p and a unit q once overflowed 2**(exponent difference): a RuntimeWarning
    # (an error under the tests' filter) although the angle itself is well defined.
    # (small integer components: exact at every scale below, subnormal ones included)
    p, q = np.array([1.0, 2.0, 2.0, 4.0]), np.array([3.0, 0.0, 1.0, 5.0])
    expected = qt.angle_between(p, q)
    for scale_p, scale_q in [(2.0**-1060, 1.0), (1.0, 2.0**-1060), (2.0**1000, 2.0**-1000),
                             (2.0**-1000, 2.0**1000)]:
        single = qt.angle_between(p * scale_p, q * scale_q)
        batch = qt.angle_between(np.stack([p * scale_p, p]), np.stack([q * scale_q, q]))
        assert single == expected
        np.testing.assert_array_equal(batch, [expected, expected])


def test_angle_between_gives_degrees():
    rng = np.random.default_rng(8)
    p, q = rng.normal(size=(5, 4)), rng.normal(size=(5, 4))
    np.testing.assert_array_equal(qt.angle_between(p, q, degrees=True),
                                  np.rad2deg(qt.angle_between(p, q)))
    assert qt.angle_between(p[0], q[0], degrees=True) == np.rad2deg(qt.angle_between(p[0], q[0]))
    assert qt.angle_between(ONE, [0.0, 0.0, 0.0, -2.0], degrees=True) == 180.0


@pytest.mark.parametrize("t", [1.7e308, -1.7e308])
def test_slerp_refuses_a_t_so_large_that_t_omega_overflows(t):
    # sin(t * Omega) of an infinite t * Omega once returned NaN quaternions silently.
    p, q = np.array([0.5, 0.1, -0.2, 0.3]), np.array([1.0, 2.0, 3.0, 4.0])
    for q0, q1 in [(p, q), (np.stack([p, p]), q), (p.tolist(), q.tolist())]:
        with pytest.raises(ValueError, match=r"^slerp\(q0, q1, t\) is not finite: t \* Omega "
                                             r"\(Omega the angle between the ends\) overflows "
                                             r"float64$"):
            qt.slerp(q0, q1, t)
    qt.slerp(p, q, 1e300)  # t * Omega finite: an extrapolation, not an error


@pytest.mark.parametrize("f", [qt.lerp, qt.nlerp])
def test_a_chord_beyond_float64_is_refused_without_a_warning(f):
    # A huge t once gave an overflow RuntimeWarning and inf (lerp) or NaN (nlerp).
    p, q = [0.5, 0.1, -0.2, 0.3], [1.0, 2.0, 3.0, 4.0]
    for t in (1.7e308, -1.7e308, [0.5, 1.7e308]):
        with pytest.raises(ValueError, match=r"^lerp\(q0, q1, t\) overflows float64$"):
            f(p, q, t)
    with pytest.raises(ValueError, match="overflows float64"):
        f([1e308, 0, 0, 0], [-1e308, 0, 0, 0], 2.0)
    with pytest.raises(ValueError, match=r"^lerp\(q0, q1, t\) overflows float64$"):
        f([2.0, 0, 0, 0], [2.0, 0, 0, 0], 1.7e308)  # inf - inf on the way: no warning either


def test_slerp_gives_no_negative_zero():
    """Keys whose components are -0.0 interpolate to +0.0 there (the formula adds 0.0): a -0.0
    would print as -0 and flip the sign that np.copysign or a canonical form reads."""
    a = np.array([-0.0, 1.0, 0.0, -0.0])
    b = np.array([-0.0, 0.0, 1.0, -0.0])
    for t in (0.0, 0.25, 0.5, 1.0):
        got = qt.slerp(a, b, t)
        assert not np.signbit(got).any(), (t, got)
        batch = qt.slerp(np.stack([a, a]), np.stack([b, b]), t)
        assert not np.signbit(batch).any(), (t, batch)


@pytest.mark.parametrize("angle", [1e-140, 1e-160, 1e-200, 1e-300])
def test_a_tiny_angle_between_keeps_its_relative_precision(angle):
    # the vector part of p* (q - p) has squares that underflow: its length is taken of
    # components scaled by 2**600, alone and in a batch
    r = qt.from_axis_angle([1.0, 2.0, 2.0], angle)
    one = qt.identity()
    assert float(qt.angle_between(one, r)) == pytest.approx(angle, rel=4e-16, abs=0.0)
    batch = qt.angle_between(np.stack([one, one]), np.stack([r, one]))
    assert batch[0] == pytest.approx(angle, rel=4e-16, abs=0.0) and batch[1] == 0.0
