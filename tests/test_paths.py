"""The interpolations and rates that chapter 8 compares with slerp and squad, now in
rotors.quaternion: lerp and nlerp against their formulas and slerp, piecewise slerp against
slerp on each segment, body rates against constant-rate turns; shapes, bad input, no mutation."""

from __future__ import annotations

import numpy as np
import pytest

from rotors import quaternion as qt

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


def _keys(n, seed):
    return qt.normalize(np.random.default_rng(seed).normal(size=(n, 4)))


def test_piecewise_slerp_is_slerp_of_the_aligned_keys_on_each_segment():
    keys = _keys(5, 1)
    aligned, _ = qt.squad_controls(keys)
    for i in range(4):
        h = np.linspace(0.0, 1.0, 7)
        np.testing.assert_allclose(qt.piecewise_slerp(keys, i + h),
                                   qt.slerp(aligned[i], aligned[i + 1], h), atol=1e-15)
    np.testing.assert_allclose(qt.piecewise_slerp(keys, np.arange(5.0)), aligned, atol=1e-15)
    assert qt.piecewise_slerp(keys, np.zeros((2, 3))).shape == (2, 3, 4)


def test_piecewise_slerp_refuses_bad_input():
    keys = _keys(3, 2)
    with pytest.raises(ValueError, match=r"t must lie in \[0, 2\]"):
        qt.piecewise_slerp(keys, 2.5)
    with pytest.raises(ValueError, match="t must lie"):
        qt.piecewise_slerp(keys, -0.1)
    with pytest.raises(ValueError, match="shape"):
        qt.piecewise_slerp(keys[0], 0.5)
    with pytest.raises(ValueError, match="zero quaternion"):
        qt.piecewise_slerp(np.zeros((3, 4)), 0.5)


def test_body_rates_of_a_constant_turn():
    omega = np.array([0.3, -0.4, 1.2])
    t = np.linspace(0.0, 2.0, 21)
    q = qt.mul(qt.from_euler("ZYX", [0.1, 0.2, 0.3]), qt.exp(qt.pure(t[:, None] * omega / 2)))
    np.testing.assert_allclose(qt.body_rates(q, 0.1), np.broadcast_to(omega, (20, 3)), atol=1e-13)
    # the sign and the length of the samples do not matter
    scaled = q * np.where(np.arange(21) % 2, -3.0, 0.5)[:, None]
    copy = scaled.copy()
    np.testing.assert_allclose(qt.body_rates(scaled, 0.1), np.broadcast_to(omega, (20, 3)), atol=1e-13)
    np.testing.assert_array_equal(scaled, copy)


def test_body_rates_refuse_bad_input():
    q = _keys(4, 3)
    with pytest.raises(ValueError, match="dt must be positive"):
        qt.body_rates(q, 0.0)
    with pytest.raises(ValueError, match="dt contains NaN"):
        qt.body_rates(q, np.nan)
    with pytest.raises(ValueError, match=r"shape \(n, 4\)"):
        qt.body_rates(q[:1], 0.1)
    with pytest.raises(ValueError, match="zero quaternion"):
        qt.body_rates(np.vstack([q, np.zeros(4)]), 0.1)
