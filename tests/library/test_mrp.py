"""from_mrp / to_mrp against scipy's Rotation.from_mrp / as_mrp, with the shadow set at pi,
tiny and huge vectors, and either sign of q."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rotors import quaternion as qt

RNG = np.random.default_rng(1987)


def up_to_sign(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    a, b = np.asarray(a), np.asarray(b)
    return np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))


def axes(n: int) -> np.ndarray:
    k = RNG.normal(size=(n, 3))
    return k / np.linalg.norm(k, axis=-1, keepdims=True)


ANGLES = np.concatenate([[0.0, 1e-300, 1e-12, 1e-6], np.linspace(0.1, 3.1, 30),
                         [np.pi - 1e-6, np.pi - 1e-12]])


def test_to_mrp_agrees_with_scipy_for_either_sign_and_any_length():
    q = qt.from_axis_angle(axes(len(ANGLES)), ANGLES)
    theirs = Rotation.from_quat(q, scalar_first=True).as_mrp()
    for sign_scale in (1.0, -1.0, 3.0, -1e-200, 1e250):
        np.testing.assert_allclose(qt.to_mrp(sign_scale * q), theirs, rtol=1e-15, atol=1e-300)
    p = qt.to_mrp(q)
    big = np.abs(p).max(axis=-1, keepdims=True)
    length = big[:, 0] * np.linalg.norm(p / np.where(big > 0, big, 1.0), axis=-1)  # no underflow
    # the axis's normalisation, cos and sin of the half angle, the division and the norm here:
    # a few roundings (2.5 eps at most over 300 random axes)
    np.testing.assert_allclose(length, np.tan(ANGLES / 4), rtol=8e-16)


def test_from_mrp_agrees_with_scipy_inside_and_beyond_the_unit_ball():
    # (scipy's from_mrp overflows at 1e300: see the mpmath test below for huge vectors)
    lengths = np.concatenate([[0.0, 1e-300, 1e-12], np.geomspace(1e-3, 1e3, 40), [1e12, 1e100]])
    p = axes(len(lengths)) * lengths[:, None]
    ours = qt.from_mrp(p)
    theirs = Rotation.from_mrp(p).as_quat(scalar_first=True)
    assert np.max(up_to_sign(ours, theirs)) < 4e-16
    assert np.all(ours[:, 0] >= 0.0)
    np.testing.assert_allclose(np.linalg.norm(ours, axis=-1), 1.0, rtol=0, atol=4e-16)


def test_round_trips_and_the_shadow_set():
    q = qt.random(500, rng=RNG)
    p = qt.to_mrp(q)
    assert np.all(np.linalg.norm(p, axis=-1) <= 1.0)
    np.testing.assert_allclose(qt.from_mrp(p), q, rtol=0, atol=4e-16)
    # the shadow -p / |p|^2 is the same rotation; from_mrp returns the same quaternion
    shadow = -p / np.sum(p * p, axis=-1, keepdims=True)
    np.testing.assert_allclose(qt.from_mrp(shadow), q, rtol=0, atol=8e-16)
    np.testing.assert_allclose(qt.to_mrp(qt.from_mrp(shadow)), p, rtol=0, atol=1e-15)


def test_half_turns_are_unit_vectors_signed_canonically():
    k = axes(20)
    q = qt.from_axis_angle(k, np.pi)
    p = qt.to_mrp(q)
    np.testing.assert_allclose(np.linalg.norm(p, axis=-1), 1.0, rtol=0, atol=4e-16)
    np.testing.assert_allclose(p, qt.canonical(q)[:, 1:], rtol=0, atol=4e-16)
    np.testing.assert_array_equal(qt.to_mrp(-q), p)
    # both unit vectors +k and -k are the half-turn about k
    for signed in (k, -k):
        assert np.max(up_to_sign(qt.from_mrp(signed), q)) < 4e-16
    np.testing.assert_array_equal(qt.to_mrp([0.0, 0.0, -1.0, 0.0]), [0.0, 1.0, 0.0])
    # the first nonzero component of u decides, whichever it is
    np.testing.assert_array_equal(qt.to_mrp([0.0, -1.0, 0.0, 0.0]), [1.0, 0.0, 0.0])
    np.testing.assert_array_equal(qt.to_mrp([[0.0, -0.6, 0.8, 0.0], [0.5, 0.0, 0.5, 0.0]])[0],
                                  [0.6, -0.8, 0.0])


def test_from_mrp_signs_half_turns_canonically():
    # |p| = 1 gives s = 0: the first nonzero component of the vector part is made positive
    for p, expected in [([-1.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]),
                        ([0.0, -1.0, 0.0], [0.0, 0.0, 1.0, 0.0]),
                        ([0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0])]:
        np.testing.assert_array_equal(qt.from_mrp(p), expected)
        np.testing.assert_array_equal(qt.from_mrp([p, [0.1, 0.0, 0.0]])[0], expected)


def test_no_negative_zeros():
    signed_zeros = [[-0.0, -0.0, -0.0], [0.0, -0.0, 0.0]]
    for p in (signed_zeros[0], signed_zeros):
        assert not np.signbit(qt.from_mrp(p)).any()
    for q in ([1.0, -0.0, -0.0, -0.0], [-1.0, 0.0, 0.0, 0.0], [[-2.0, 0.0, -0.0, 0.0]] * 2):
        assert not np.signbit(qt.to_mrp(q)).any()


def test_half_turns_of_any_length_are_unit_vectors():
    # (to_mrp once returned the vector part itself for a half-turn not of unit length)
    np.testing.assert_array_equal(qt.to_mrp([0.0, 0.0, 0.0, 2.0]), [0.0, 0.0, 1.0])
    np.testing.assert_array_equal(qt.to_mrp([-0.0, 0.0, -1.0, 0.0]), [0.0, 1.0, 0.0])
    np.testing.assert_array_equal(qt.to_mrp([[-0.0, -0.0, 0.0, -4.0], [0.5, 0.5, 0.5, 0.5]])[0],
                                  [0.0, 0.0, 1.0])
    np.testing.assert_allclose(qt.to_mrp([[0.0, 0.0, -3.0, 4.0], [0.0, 0.0, 0.0, -1e300]]),
                               [[0.0, 0.6, -0.8], [0.0, 0.0, 1.0]], rtol=0, atol=3e-16)


EXTREMES = [[0.3, -0.1, 0.2, 0.9], [1e-300, 1e-301, 0.0, 0.0], [0.0, 1e300, -1e300, 0.0],
            [-2e-320, 0.0, 5e-324, 0.0], [1e200, 1e-200, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0]]


def test_one_element_and_a_batch_give_the_same_bits_at_extreme_lengths():
    # rows redone by powers of two (to_mrp) or through the shadow (from_mrp): alone on Python
    # numbers, in a batch on arrays, the same bits
    q = np.array(EXTREMES)
    np.testing.assert_array_equal(qt.to_mrp(q), np.array([qt.to_mrp(row) for row in q]))
    p = np.array([[0.1, 0.2, -0.3], [1e300, 0.0, -1e299], [0.0, 3e160, 0.0], [1e-320, 0.0, 0.0],
                  [0.0, 0.0, 1.0], [2.0, 0.0, 0.0]])
    np.testing.assert_array_equal(qt.from_mrp(p), np.array([qt.from_mrp(row) for row in p]))
    r = RNG.normal(size=(300, 3)) * np.exp(RNG.uniform(-3, 3, size=(300, 1)))
    q = qt.from_mrp(r)
    for i in range(0, 300, 11):
        np.testing.assert_array_equal(qt.from_mrp(r[i]), q[i])
        np.testing.assert_array_equal(qt.to_mrp(q[i]), qt.to_mrp(q)[i])


def test_tiny_and_huge_vectors_keep_their_digits():
    import mpmath

    with mpmath.workdps(40):
        # 1e150: |p|^2 is finite but beyond 2**960, where the shadow's factor would be
        # subnormal (only s is NaN on the first pass); 1e160: |p|^2 overflows
        for length in (1e-300, 1e-160, 1e-8, 1e8, 1e150, 1e160, 1e300):
            p = np.array([0.6, 0.0, -0.8]) * length
            q = qt.from_mrp(p)
            n2 = mpmath.mpf(length) ** 2
            s = (1 - n2) / (1 + n2)
            u = [2 * mpmath.mpf(c) / (1 + n2) for c in p]
            exact = np.array([float(x) for x in (s, *u)])
            exact = -exact if exact[0] < 0 else exact
            np.testing.assert_allclose(q, exact, rtol=4e-16, atol=0)


def test_shapes_and_inputs_are_kept():
    p = RNG.normal(size=(2, 3, 3))
    before = p.copy()
    assert qt.from_mrp(p).shape == (2, 3, 4)
    assert qt.to_mrp(qt.from_mrp(p)).shape == (2, 3, 3)
    np.testing.assert_array_equal(p, before)
    assert qt.to_mrp([1.0, 0.0, 0.0, 0.0]).tolist() == [0.0, 0.0, 0.0]


@pytest.mark.parametrize("call, arg, message", [
    (qt.from_mrp, [1.0, 0.0], r"^p must have shape \(\.\.\., 3\), got shape \(2,\)$"),
    (qt.from_mrp, [1.0, np.nan, 0.0], r"^p contains NaN or infinity( \(first at .+\))?$"),
    (qt.from_mrp, [[1.0, 0.0, 0.0], [np.inf, 0.0, 0.0]], r"^p contains NaN or infinity( \(first at .+\))?$"),
    (qt.to_mrp, [[1.0, 0, 0, 0], [np.nan, 0, 0, 0]], r"^q contains NaN or infinity( \(first at .+\))?$"),
    (qt.from_mrp, ["a", "b", "c"], r"^p must be real numbers"),
    (qt.to_mrp, [[1.0, 0, 0, 0], [0.0, 0, 0, 0]], r"^q\[1\] is the zero quaternion"),
    (qt.to_mrp, [1.0, 0.0, 0.0], r"^q must have shape \(\.\.\., 4\)"),
])
def test_mrp_refuses_bad_input(call, arg, message):
    with pytest.raises(ValueError, match=message):
        call(arg)
