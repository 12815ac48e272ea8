"""Euler angles: all twelve sequences, intrinsic and extrinsic, against scipy and published forms."""

from __future__ import annotations

import itertools
import math
import re
import sys
import warnings

import mpmath
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation

import rotors
from rotors import GimbalLockWarning
from rotors import quaternion as qt

from .. import oracles

EXTRINSIC = ["".join(s) for s in itertools.product("xyz", repeat=3) if s[0] != s[1] and s[1] != s[2]]
SEQUENCES = EXTRINSIC + [s.upper() for s in EXTRINSIC]
rng = np.random.default_rng(12)
quats = arrays(np.float64, 4, elements=st.floats(-10, 10, allow_nan=False)).filter(
    lambda q: np.linalg.norm(q) > 1e-3
)


def proper(seq):
    return seq[0].lower() == seq[2].lower()


def scipy_quaternion(seq, angles):
    """scipy stores [x, y, z, s] (scalar last); ours is [s, x, y, z]: roll by one."""
    return np.roll(Rotation.from_euler(seq, angles).as_quat(canonical=True), 1, axis=-1)


def random_angles(seq, n):
    angles = rng.uniform(-math.pi, math.pi, size=(n, 3))
    angles[:, 1] = rng.uniform(0.01, math.pi - 0.01, n) if proper(seq) else rng.uniform(-1.55, 1.55, n)
    return angles


def test_there_are_twelve_sequences_in_two_cases():
    assert len(EXTRINSIC) == 12 and len(set(SEQUENCES)) == 24
    assert sum(proper(s) for s in EXTRINSIC) == 6


@pytest.mark.parametrize("seq", SEQUENCES)
def test_from_euler_matches_scipy(seq):
    angles = random_angles(seq, 500)
    np.testing.assert_allclose(qt.from_euler(seq, angles), scipy_quaternion(seq, angles), atol=1e-15)


@pytest.mark.parametrize("seq", SEQUENCES)
def test_to_euler_matches_scipy_away_from_gimbal_lock(seq):
    q = rng.normal(size=(500, 4))
    ref = Rotation.from_quat(q, scalar_first=True).as_euler(seq)
    middle = ref[:, 1] if proper(seq) else ref[:, 1] + math.pi / 2
    keep = (middle > 1e-3) & (middle < math.pi - 1e-3)
    np.testing.assert_allclose(qt.to_euler(q[keep], seq), ref[keep], atol=2e-14)


@pytest.mark.parametrize("seq", SEQUENCES)
def test_intrinsic_is_extrinsic_reversed(seq):
    angles = random_angles(seq, 50)
    other = seq[::-1].swapcase()
    np.testing.assert_allclose(qt.from_euler(seq, angles), qt.from_euler(other, angles[:, ::-1]), atol=1e-15)


@pytest.mark.parametrize("seq", SEQUENCES)
def test_from_euler_is_the_product_of_single_axis_rotations(seq):
    a, b, c = 0.3, -1.1, 2.5
    axes = [np.eye(3)["xyz".index(letter)] for letter in seq.lower()]
    first, second, third = (qt.from_axis_angle(ax, ang) for ax, ang in zip(axes, (a, b, c)))
    product = qt.mul(qt.mul(first, second), third) if seq.isupper() else qt.mul(qt.mul(third, second), first)
    np.testing.assert_allclose(qt.from_euler(seq, [a, b, c]), qt.canonical(product), atol=1e-15)


def test_aerospace_yaw_pitch_roll_closed_form():
    """The published ZYX (yaw psi, pitch theta, roll phi) quaternion, with half-angle cosines and sines."""
    psi, theta, phi = 0.7, -0.4, 1.9
    cy, sy = math.cos(psi / 2), math.sin(psi / 2)
    cp, sp_ = math.cos(theta / 2), math.sin(theta / 2)
    cr, sr = math.cos(phi / 2), math.sin(phi / 2)
    expected = [cr * cp * cy + sr * sp_ * sy, sr * cp * cy - cr * sp_ * sy,
                cr * sp_ * cy + sr * cp * sy, cr * cp * sy - sr * sp_ * cy]
    np.testing.assert_allclose(qt.from_euler("ZYX", [psi, theta, phi]), expected, atol=1e-16 * 4)
    np.testing.assert_allclose(qt.to_euler(expected, "ZYX"), [psi, theta, phi], atol=1e-15)


@pytest.mark.parametrize("seq", SEQUENCES)
def test_ranges_are_scipys(seq):
    angles = qt.to_euler(rng.normal(size=(2000, 4)), seq)
    assert np.all(np.abs(angles[:, [0, 2]]) <= math.pi)
    if proper(seq):
        assert np.all((angles[:, 1] >= 0) & (angles[:, 1] <= math.pi))
    else:
        assert np.all(np.abs(angles[:, 1]) <= math.pi / 2)


@pytest.mark.parametrize("seq", SEQUENCES)
@given(q=quats)
def test_from_euler_of_to_euler_is_q_up_to_sign(seq, q):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rotors.GimbalLockWarning)
        angles = qt.to_euler(q, seq)
        np.testing.assert_array_equal(qt.to_euler(-q, seq), angles)
    back = qt.from_euler(seq, angles)
    unit = q / np.linalg.norm(q)
    assert min(np.abs(back - unit).max(), np.abs(back + unit).max()) <= 4e-15


@pytest.mark.parametrize("seq", SEQUENCES)
def test_at_exact_gimbal_lock_the_third_angle_is_zero_as_in_scipy(seq):
    locks = [0.0, math.pi] if proper(seq) else [math.pi / 2, -math.pi / 2]
    for lock in locks:
        q = qt.from_euler(seq, [0.4, lock, -1.1])
        with pytest.warns(rotors.GimbalLockWarning):
            ours = qt.to_euler(q, seq)
        with pytest.warns(UserWarning, match="Gimbal lock"):
            ref = Rotation.from_quat(q, scalar_first=True).as_euler(seq)
        assert ours[2] == 0.0
        np.testing.assert_allclose(ours, ref, atol=1e-14)
        np.testing.assert_allclose(qt.from_euler(seq, ours), q, atol=1e-15)


def test_gimbal_lock_warning_is_a_filterable_user_warning():
    assert issubclass(rotors.GimbalLockWarning, UserWarning)
    assert rotors.GimbalLockWarning is qt.GimbalLockWarning
    q = qt.from_euler("zyx", [[0.1, 0.2, 0.3], [0.1, math.pi / 2, 0.3]])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        qt.to_euler(q, "zyx")
    assert [w.category for w in caught] == [rotors.GimbalLockWarning]  # one warning for the batch
    assert "1e-07" in str(caught[0].message)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warnings.simplefilter("ignore", rotors.GimbalLockWarning)
        qt.to_euler(q, "zyx")  # filtered: nothing raised


@pytest.mark.parametrize("offset, warns", [(2e-7, False), (0.9e-7, True), (1e-12, True)])
def test_the_warning_threshold_is_1e_7_rad(offset, warns):
    q = qt.from_euler("XYZ", [0.2, math.pi / 2 - offset, 0.1])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        angles = qt.to_euler(q, "XYZ")
    assert bool(caught) == warns
    np.testing.assert_allclose(qt.from_euler("XYZ", angles), q, atol=2e-16 * 8)
    assert not hasattr(qt, "GIMBAL_LOCK_THRESHOLD")  # a keyword, lock_atol: no module constant


def test_shapes_and_broadcasting():
    angles = rng.uniform(-1, 1, size=(4, 5, 3))
    q = qt.from_euler("zyz", angles)
    assert q.shape == (4, 5, 4)
    assert qt.to_euler(q, "zyz").shape == (4, 5, 3)
    for idx in [(0, 0), (3, 4), (2, 1)]:
        np.testing.assert_array_equal(q[idx], qt.from_euler("zyz", angles[idx]))
        np.testing.assert_array_equal(qt.to_euler(q, "zyz")[idx], qt.to_euler(q[idx], "zyz"))
    assert qt.from_euler("xyz", [0.1, 0.2, 0.3]).shape == (4,)
    assert qt.to_euler([1, 2, 3, 4], "XYX").shape == (3,)


# --- accuracy against mpmath at 50 digits -----------------------------------------------------------


@pytest.mark.parametrize("seq", SEQUENCES)
def test_from_euler_within_3_ulp(seq):
    worst = 0.0
    for angles in itertools.product([1e-15, 1e-9, 0.5, math.pi / 2, 3.0, -math.pi], repeat=3):
        ref = oracles.euler_quaternion(seq, angles)
        worst = max(worst, oracles.ulps(oracles.distance_up_to_sign(qt.from_euler(seq, angles), ref)))
    assert worst <= 3


@pytest.mark.parametrize("seq", SEQUENCES)
def test_to_euler_reproduces_q_within_8_ulp_and_meets_the_angle_bound(seq):
    proper = seq[0].lower() == seq[2].lower()
    if proper:
        middles = [1e-9, 1e-6, 0.3, 1.5, 3.0, math.pi - 1e-6, math.pi - 1e-9]
    else:
        middles = [-math.pi / 2 + 1e-9, -1.5, -1e-9, 0.0, 1e-12, 0.7, 1.5707, 1.5707963, math.pi / 2 - 1e-9]
    angle_err = repro_err = 0.0
    for first, third in [(1e-12, 0.5), (-2.0, 3.0), (1.0, -1e-15), (math.pi / 2, -math.pi / 2)]:
        for middle in middles:
            q = oracles.to_float(oracles.euler_quaternion(seq, (first, middle, third)))
            with warnings.catch_warnings():  # 1e-9 from the lock: inside the warning band
                warnings.simplefilter("ignore", GimbalLockWarning)
                got = qt.to_euler(q, seq)
            repro = oracles.distance_up_to_sign(qt.from_euler(seq, got), oracles.mp(q))
            repro_err = max(repro_err, oracles.ulps(repro))
            exact = oracles.euler_angles(seq, q, got)  # the exact angles of the float q
            err = max(abs(mpmath.mpf(float(g)) - r) for g, r in zip(got, exact))
            angle_err = max(angle_err, oracles.ulps(err, math.pi))
    assert repro_err <= 8
    assert angle_err <= 2


@pytest.mark.parametrize("seq", SEQUENCES)
@pytest.mark.parametrize("offset", [0.0, 1e-16, 1e-13, 1e-9, 5e-8])
def test_to_euler_at_and_near_gimbal_lock_reproduces_the_rotation(seq, offset):
    proper = seq[0].lower() == seq[2].lower()
    for lock in ([0.0, math.pi] if proper else [math.pi / 2, -math.pi / 2]):
        middle = lock + offset if lock < math.pi else lock - offset
        q = oracles.to_float(oracles.euler_quaternion(seq, (0.4, middle, -1.1)))
        with pytest.warns(GimbalLockWarning, match="gimbal lock"):
            got = qt.to_euler(q, seq)
        assert oracles.ulps(oracles.distance_up_to_sign(qt.from_euler(seq, got), oracles.mp(q))) <= 8
        assert abs(got[1] - middle) <= 2e-15 + 2 * offset


def test_no_warning_away_from_gimbal_lock():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        qt.to_euler(qt.from_euler("xyz", [0.1, 1.5707, 0.2]), "xyz")


# --- the warning band's edges, the snap to a zero third angle, messages, signed zeros ---------------


def _scipy(q, seq):
    """scipy's angles of scalar-first ``q`` and how many warnings it gave."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        angles = Rotation.from_quat(q, scalar_first=True).as_euler(seq)
    return angles, len(caught)


def _ours(q, seq):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        angles = qt.to_euler(q, seq)
    return angles, [w.category for w in caught]


@pytest.mark.parametrize("seq", ["XXY", "xYz", "xy", "abc", "xyzx", "", 3, None])
def test_a_bad_sequence_is_refused_with_the_rule_and_the_value(seq):
    message = (
        "seq must be three letters from 'xyz' (extrinsic) or 'XYZ' (intrinsic), one case, "
        f"no two consecutive letters equal (such as 'xyz', 'ZYX', 'zxz'), got {seq!r}"
    )
    if seq != "xy":  # one or two axes are a sequence for from_euler
        short = message.replace("three", "one to three").replace("'zxz')", "'zxz', 'xy', 'Z')")
        with pytest.raises(ValueError, match="^" + re.escape(short) + "$"):
            qt.from_euler(seq, [0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        qt.to_euler([1.0, 0.0, 0.0, 0.0], seq)


@pytest.mark.parametrize("seq", ["xyz", "ZXZ"])
def test_the_gimbal_lock_warning_says_what_is_lost_and_points_at_the_callers_line(seq):
    lock = math.pi / 2 if seq == "xyz" else 0.0
    q = qt.from_euler(seq, [0.3, lock, 0.5])
    message = (
        f"gimbal lock in to_euler(q, {seq!r}): the middle angle is within 1e-07 rad of a value "
        "where the first and third axes coincide; the angles reproduce the rotation, but the "
        "first and third are not determined separately"
    )
    with pytest.warns(rotors.GimbalLockWarning, match="^" + re.escape(message) + "$") as record:
        qt.to_euler(q, seq)
    # the call above, not a line inside rotors; under `make mutants` mutmut's trampoline stands
    # between this file and the function, and is the caller the warning must point at
    trampoline = sys.modules.get("mutmut.mutation.trampoline")
    caller = trampoline.__file__ if trampoline is not None else __file__
    assert [w.filename for w in record] == [caller]


def _on(target, angle_of, start):
    x = start
    for _ in range(1000):
        value = angle_of(x)
        if value == target:
            return x
        x = np.nextafter(x, math.inf if value < target else -math.inf)
    raise AssertionError("no float gives the target")  # pragma: no cover


@pytest.mark.parametrize("seq", ["xyx", "XYX"])
def test_a_middle_angle_exactly_on_the_threshold_warns_as_in_scipy(seq):
    threshold = 1e-7  # to_euler's default lock_atol, scipy's band
    c = math.cos(threshold / 2)
    near_zero = [c, 0.0, _on(threshold, lambda y: 2.0 * math.atan2(y, c), math.sin(threshold / 2)), 0.0]
    near_pi = [_on(math.pi - threshold, lambda s: 2.0 * math.atan2(c, s), math.sin(threshold / 2)), 0.0, c, 0.0]
    for q, middle in ((near_zero, threshold), (near_pi, math.pi - threshold)):
        ref, scipy_warnings = _scipy(q, seq)
        assert ref[1] == middle and scipy_warnings == 1  # on the edge of scipy's band, inside it
        ours, caught = _ours(q, seq)
        assert ours[1] == middle
        assert caught == [rotors.GimbalLockWarning]
        np.testing.assert_allclose(ours, ref, rtol=0, atol=1e-15)


EDGE = 0.625 * 2.0**-51


@pytest.mark.parametrize("seq", ["xyx", "XYX"])
@pytest.mark.parametrize("tiny", [EDGE, EDGE / 2, 0.0])
@pytest.mark.parametrize("at_pi", [False, True])
def test_at_the_snap_edge_the_third_angle_is_zero_as_in_scipy(seq, tiny, at_pi):
    q = np.array([tiny, 0.0, 0.375, 0.5] if at_pi else [0.375, 0.5, tiny, 0.0])
    ref, scipy_warnings = _scipy(q, seq)
    assert scipy_warnings == 1
    ours, caught = _ours(q, seq)
    assert caught == [rotors.GimbalLockWarning]
    assert ours[2] == 0.0
    np.testing.assert_allclose(ours, ref, rtol=0, atol=4e-16)
    back = qt.from_euler(seq, ours)
    unit = q / np.linalg.norm(q)
    assert min(np.abs(back - unit).max(), np.abs(back + unit).max()) <= 8 * np.finfo(float).eps  # the promise


@pytest.mark.parametrize("seq", SEQUENCES)
def test_zero_angles_are_never_negative_zeros(seq):
    """The identity, and half-turns and quarter-turns about the axes: angles 0 come out as +0.0."""
    h = math.sqrt(0.5)
    q = np.array([[1.0, 0.0, 0.0, 0.0], [-1.0, -0.0, -0.0, -0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0],
                  [0.0, 0.0, 0.0, 1.0], [h, h, 0.0, 0.0], [h, 0.0, h, 0.0], [h, 0.0, 0.0, h]])
    ours, _ = _ours(q, seq)
    ref, _ = _scipy(q, seq)
    # an angle of pi and one of -pi are the same turn; compare them as rotations, not as numbers
    np.testing.assert_allclose(qt.to_matrix(qt.from_euler(seq, ours)), Rotation.from_euler(seq, ref).as_matrix(),
                               rtol=0, atol=1e-15)
    zeros = ours == 0.0
    assert zeros.any()
    assert not np.signbit(ours[zeros]).any(), ours


# --- degrees=, and one- and two-axis sequences in from_euler (scipy as the oracle) -----------------


def _up_to_sign(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Component error of a against b or -b, whichever is nearer, row by row."""
    a, b = np.asarray(a), np.asarray(b)
    return np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))


_RNG = np.random.default_rng(20180)


@pytest.mark.parametrize("seq", ["x", "Y", "z", "xy", "XZ", "zx", "YX", "yz", "ZY"])
def test_one_and_two_axis_sequences_agree_with_scipy(seq):
    n = len(seq)
    angles = _RNG.uniform(-2 * np.pi, 2 * np.pi, size=(50, n))
    ours = qt.from_euler(seq, angles)
    theirs = Rotation.from_euler(seq, angles).as_quat(scalar_first=True)
    assert ours.shape == (50, 4)
    assert np.max(_up_to_sign(ours, theirs)) < 1e-15
    assert np.all(ours[:, 0] >= 0.0)
    # the same as the three-axis sequence with a zero third angle
    third = next(a for a in "xyz" if a not in seq.lower()[-1:])
    third = third.upper() if seq.isupper() else third
    full = qt.from_euler(seq + third if n == 2 else seq + third + seq,
                         np.concatenate([angles, np.zeros((50, 3 - n))], axis=-1))
    np.testing.assert_allclose(ours, full, rtol=0, atol=4e-16)


def test_short_sequences_take_angles_of_their_length_as_scipy_does():
    assert qt.from_euler("z", 0.5).shape == (4,)  # one axis: a bare number is one rotation
    assert qt.from_euler("z", [0.5]).shape == (4,)
    assert qt.from_euler("z", np.zeros((2, 3, 1))).shape == (2, 3, 4)
    np.testing.assert_array_equal(qt.from_euler("z", 0.5), qt.from_axis_angle([0, 0, 1.0], 0.5))
    for seq, angles in (("xy", [0.1, 0.2, 0.3]), ("z", [0.1, 0.2])):
        with pytest.raises(ValueError, match=r"^angles must have shape \(\.\.\., \d\), got shape"):
            qt.from_euler(seq, angles)
    with pytest.raises(ValueError, match=r"^angles contains NaN or infinity( \(first at .+\))?$"):
        qt.from_euler("x", [np.nan])
    with pytest.raises(ValueError, match=r"^angles must be real numbers"):
        qt.from_euler("x", "0.1")


@pytest.mark.parametrize("seq", SEQUENCES)
def test_euler_in_degrees_agrees_with_scipy(seq):
    angles = _RNG.uniform(-180.0, 180.0, size=(40, 3))
    angles[:, 1] = _RNG.uniform(5.0, 85.0, size=40)  # no gimbal lock for either kind
    ours = qt.from_euler(seq, angles, degrees=True)
    theirs = Rotation.from_euler(seq, angles, degrees=True)
    assert np.max(_up_to_sign(ours, theirs.as_quat(scalar_first=True))) < 1e-15
    np.testing.assert_allclose(qt.to_euler(ours, seq, degrees=True),
                               theirs.as_euler(seq, degrees=True), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(qt.from_euler(seq, angles, degrees=True),
                                  qt.from_euler(seq, np.deg2rad(angles)))
    np.testing.assert_array_equal(qt.to_euler(ours, seq, degrees=True),
                                  np.rad2deg(qt.to_euler(ours, seq)))


def _caught(q, seq, **keywords):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        angles = qt.to_euler(q, seq, **keywords)
    return angles, [w.category for w in caught]


@pytest.mark.parametrize("seq", ["xyz", "ZXZ"])
def test_lock_atol_sets_the_band_of_the_warning_and_changes_no_angle(seq):
    middle = 0.5 * np.pi if seq == "xyz" else 0.0
    q = qt.from_euler(seq, [0.3, middle + 1e-4, 0.5])  # 1e-4 rad from the lock
    default, warned = _caught(q, seq)
    assert warned == []
    wide, warned = _caught(q, seq, lock_atol=1e-3)
    assert warned == [rotors.GimbalLockWarning]
    np.testing.assert_array_equal(wide, default)
    np.testing.assert_array_equal(_caught(q, seq, lock_atol=np.float64(1e-3))[0], default)
    at_lock = qt.from_euler(seq, [0.3, middle, 0.5])
    assert _caught(at_lock, seq, lock_atol=0.0)[1] == [rotors.GimbalLockWarning]
    assert _caught(q, seq, lock_atol=0)[1] == []
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        qt.to_euler(q, seq, lock_atol=1e-3)
    assert "within 0.001 rad" in str(caught[0].message)


@pytest.mark.parametrize("bad", [-1e-7, np.nan, np.inf, [1e-7, 1e-6], "1e-7", True])
def test_lock_atol_must_be_one_number_at_least_zero(bad):
    with pytest.raises(ValueError, match="^lock_atol (must|contains NaN or infinity)"):
        qt.to_euler([1.0, 0.0, 0.0, 0.0], "xyz", lock_atol=bad)


@pytest.mark.parametrize("beta", [1e-140, 1e-160, 1e-200, 1e-300])
def test_a_tiny_middle_angle_keeps_its_relative_precision(beta):
    # a turn by beta about x, read as the middle angle of "zxz": the squares of its vector
    # part underflow, so the lengths are taken of components scaled by 2**600
    q = np.array([math.cos(beta / 2), math.sin(beta / 2), 0.0, 0.0])
    with pytest.warns(qt.GimbalLockWarning):
        angles = qt.to_euler(q, "zxz")
    assert angles[1] == pytest.approx(beta, rel=4e-16, abs=0.0)
    assert angles[0] + angles[2] == 0.0


@pytest.mark.parametrize("beta", [1e-160, 1e-200, 1e-300])
def test_a_tiny_middle_angle_from_two_components_keeps_its_relative_precision(beta):
    # a turn by beta about (cos 0.6, sin 0.6, 0): both components that set the middle angle
    # of "zxz" are tiny, and both count in their length
    phi = 0.6
    q = np.array([math.cos(beta / 2), math.sin(beta / 2) * math.cos(phi),
                  math.sin(beta / 2) * math.sin(phi), 0.0])
    with pytest.warns(qt.GimbalLockWarning):
        angles = qt.to_euler(q, "zxz")
    assert angles[1] == pytest.approx(beta, rel=4e-16, abs=0.0)


@pytest.mark.parametrize("length", [1e-160, 1e-120, 1e120, 1e160])
def test_the_angles_do_not_depend_on_the_length_of_q(length):
    # tiny and huge quaternions (|q|^2 beyond 2**-200 or 2**200) are scaled first, alone or in
    # a batch beside quaternions of unit length
    q = qt.from_euler("ZYX", [[0.3, -0.2, 0.1], [2.0, 0.7, -1.1]])
    expected = qt.to_euler(q, "ZYX")
    np.testing.assert_allclose(qt.to_euler(length * q[0], "ZYX"), expected[0], rtol=0, atol=1e-15)
    batch = qt.to_euler(np.stack([q[0], length * q[1]]), "ZYX")
    np.testing.assert_allclose(batch, expected, rtol=0, atol=1e-15)


def test_a_bad_lock_atol_is_shown_in_the_message():
    with pytest.raises(ValueError, match=r"^lock_atol must be one number >= 0, got -0\.5$"):
        qt.to_euler([1.0, 0.0, 0.0, 0.0], "xyz", lock_atol=-0.5)
