"""mean (Markley), from_two_vectors (shortest arc) and align_vectors (Davenport's q-method),
against scipy's Rotation.mean and Rotation.align_vectors, with the hard cases: signs flipped,
half-turns, nearly opposite and exactly opposite vectors, extreme lengths."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rotors import quaternion as qt

RNG = np.random.default_rng(1896)


def up_to_sign(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Component error of a against b or -b, whichever is nearer, row by row."""
    a, b = np.asarray(a), np.asarray(b)
    return np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))


def scipy_quat(r: Rotation) -> np.ndarray:
    return r.as_quat(scalar_first=True)


# --- mean -------------------------------------------------------------------------------------


@pytest.mark.parametrize("spread", [1e-9, 0.1, 1.0, 3.0])
def test_mean_agrees_with_scipy(spread):
    centre = qt.random(rng=RNG)
    q = qt.mul(centre, qt.from_rotvec(spread * RNG.normal(size=(40, 3))))
    q *= RNG.choice([-1.0, 1.0], size=(40, 1)) * RNG.uniform(0.5, 2.0, size=(40, 1))
    w = RNG.uniform(0.0, 3.0, size=40)
    for weights in (None, w):
        ours = qt.mean(q, weights=weights)
        theirs = scipy_quat(Rotation.from_quat(q, scalar_first=True).mean(weights=weights))
        assert up_to_sign(ours, theirs) < 1e-12
        assert ours[0] >= 0.0 and abs(np.linalg.norm(ours) - 1.0) < 4e-16


def test_mean_is_invariant_under_sign_flips_and_order():
    q = qt.random(25, rng=RNG)
    flips = RNG.choice([-1.0, 1.0], size=(25, 1))
    np.testing.assert_allclose(qt.mean(q * flips), qt.mean(q), rtol=0, atol=1e-14)
    np.testing.assert_allclose(qt.mean(q[::-1]), qt.mean(q), rtol=0, atol=1e-14)
    # q and -q average to q, where the component-wise mean would be zero
    p = qt.from_axis_angle([1.0, 2.0, 3.0], 3.1)
    assert up_to_sign(qt.mean([p, -p]), p) < 1e-15


def test_mean_of_half_turns_and_weights():
    # two half-turns about the same axis, signs opposite, and the identity given no weight
    half = qt.from_axis_angle([0.0, 1.0, 0.0], np.pi)
    m = qt.mean([half, -half, qt.identity()], weights=[1.0, 2.0, 0.0])
    assert up_to_sign(m, half) < 1e-15
    # weights scale-free; a single rotation is its own mean
    q = qt.random(6, rng=RNG)
    w = RNG.uniform(0.1, 1.0, size=6)
    np.testing.assert_allclose(qt.mean(q, w), qt.mean(q, 1e6 * w), rtol=0, atol=1e-13)
    assert up_to_sign(qt.mean(q[:1]), q[0]) < 1e-15


def test_mean_maximises_the_summed_squared_dot_products():
    q = qt.mul(qt.random(rng=RNG), qt.from_rotvec(0.7 * RNG.normal(size=(30, 3))))
    m = qt.mean(q)
    best = np.sum((q @ m) ** 2)
    trials = qt.normalize(m + 1e-3 * RNG.normal(size=(200, 4)))
    assert np.all(np.sum((trials @ q.T) ** 2, axis=-1) <= best)


def test_mean_does_not_depend_on_the_lengths_of_the_quaternions():
    # rows whose squares under- or overflow are scaled first (the components stay normal
    # floats, so every row keeps its digits)
    q = qt.random(6, rng=RNG)
    lengths = np.array([1e-300, 1e-170, 1e-150, 1.0, 1e150, 1e300])
    w = np.array([1.0, 2.0, 0.5, 1.0, 3.0, 1.5])
    expected = qt.mean(q, weights=w)
    scaled = qt.mean(q * lengths[:, None], weights=w)
    assert up_to_sign(scaled, expected) < 1e-15
    # each row alone as long as any other: the same as a unit row
    for k in range(6):
        alone = q.copy()
        alone[k] *= lengths[(k + 2) % 6]
        assert up_to_sign(qt.mean(alone, weights=w), expected) < 1e-15
    assert not np.shares_memory(scaled, q)


def test_mean_batches():
    q = qt.random((3, 10), rng=RNG)
    w = RNG.uniform(0.0, 1.0, size=(3, 10))
    batch = qt.mean(q, w)
    assert batch.shape == (3, 4)
    for k in range(3):
        np.testing.assert_allclose(batch[k], qt.mean(q[k], w[k]), rtol=0, atol=1e-15)
    assert qt.mean(q, w[0]).shape == (3, 4)  # weights broadcast


@pytest.mark.parametrize("q, weights, message", [
    ([1.0, 0.0, 0.0, 0.0], None, r"^q must have shape \(\.\.\., n, 4\) with n >= 1"),
    (np.zeros((0, 4)), None, r"^q must have shape \(\.\.\., n, 4\) with n >= 1"),
    ([[1.0, 0, 0, 0], [0.0, 0, 0, 0]], None, r"^q\[1\] is the zero quaternion"),
    ([[1.0, 0, 0, np.nan]], None, r"^q contains NaN or infinity( \(first at .+\))?$"),
    ([[1.0, 0, 0, 0]] * 2, [1.0, -1.0], r"^weights must not be negative$"),
    ([[1.0, 0, 0, 0]] * 2, [0.0, 0.0], r"^weights must not all be zero$"),
    ([[1.0, 0, 0, 0]] * 2, [1.0, 1.0, 1.0],
     r"^weights must have the shape \(2,\) of the rotations q \(or broadcast to it\), got shape "
     r"\(3,\)$"),
    ([[1.0, 0, 0, 0]] * 2, [1.0, np.inf], r"^weights contains NaN or infinity( \(first at .+\))?$"),
])
def test_mean_refuses_bad_input(q, weights, message):
    with pytest.raises(ValueError, match=message):
        qt.mean(q, weights)


# --- from_two_vectors -------------------------------------------------------------------------


def test_from_two_vectors_agrees_with_scipy_and_maps_a_onto_b():
    a = RNG.normal(size=(300, 3))
    b = RNG.normal(size=(300, 3)) * RNG.uniform(0.1, 10.0, size=(300, 1))
    q = qt.from_two_vectors(a, b)
    for k in range(300):
        theirs = scipy_quat(Rotation.align_vectors(b[k:k + 1], a[k:k + 1])[0])
        assert up_to_sign(q[k], theirs) < 1e-14
    image = qt.rotate(q, a / np.linalg.norm(a, axis=-1, keepdims=True))
    np.testing.assert_allclose(image, b / np.linalg.norm(b, axis=-1, keepdims=True),
                               rtol=0, atol=1e-15)
    # the shortest arc: the angle is the angle between the vectors, the axis perpendicular
    cos = np.sum(a * b, axis=-1) / np.linalg.norm(a, axis=-1) / np.linalg.norm(b, axis=-1)
    axis, angle = qt.to_axis_angle(q)
    np.testing.assert_allclose(angle, np.arccos(cos), rtol=0, atol=1e-7)  # arccos: a 1e-8 sqrt
    np.testing.assert_allclose(np.sum(axis * a, axis=-1), 0.0, atol=1e-14)


@pytest.mark.parametrize("gap", [1e-3, 1e-8, 1e-12, 1e-15])
def test_from_two_vectors_nearly_opposite_still_maps_a_onto_b(gap):
    a = RNG.normal(size=3)
    a /= np.linalg.norm(a)
    side = np.cross(a, [0.3, -0.4, 0.5])
    side /= np.linalg.norm(side)
    b = -a * np.cos(gap) + side * np.sin(gap)  # the angle between a and b is pi - gap
    q = qt.from_two_vectors(a, b)
    assert np.max(np.abs(qt.rotate(q, a) - b)) < 4e-16
    # 1 + a.b would have cancelled (an error of eps / sin(gap / 2)): the scalar part
    # sin(gap / 2) keeps an absolute accuracy of a few eps, all that the rounded b allows
    assert abs(q[0] - np.sin(gap / 2)) <= 4e-16


def test_from_two_vectors_at_exactly_opposite_vectors_is_the_documented_half_turn():
    for a, axis in [([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]), ([0.0, 0.0, 2.0], [0.0, -1.0, 0.0]),
                    ([0.0, 3.0, 0.0], [0.0, 0.0, -1.0]), ([1.0, 1.0, 1.0], [0.0, 1.0, -1.0]),
                    ([0.3, -0.2, 0.9], [-0.9, 0.0, 0.3])]:
        a = np.array(a)
        for b in (-a, -4.0 * a):  # directions exactly opposite
            q = qt.from_two_vectors(a, b)
            assert q[0] == 0.0
            np.testing.assert_allclose(qt.rotate(q, a), -a, rtol=0, atol=1e-15)
            # the axis a x e, e the axis of a's smallest component (the first of equal ones)
            assert up_to_sign(q[1:], np.array(axis) / np.linalg.norm(axis)) < 3e-16
        # opposite up to the rounding of b's direction: a half-turn still, not a tiny turn
        q = qt.from_two_vectors(a, -5.0 * a)
        np.testing.assert_allclose(qt.rotate(q, a), -a, rtol=0, atol=1e-15)


def test_from_two_vectors_equal_directions_and_extreme_lengths():
    v = RNG.normal(size=(5, 3))
    np.testing.assert_allclose(qt.from_two_vectors(v, 3.0 * v), qt.identity(5), rtol=0, atol=4e-16)
    a, b = RNG.normal(size=3), RNG.normal(size=3)
    q = qt.from_two_vectors(a, b)
    for scale_a, scale_b in [(1e-300, 1e300), (2.0**-1020, 1.0), (1e307, 1e-305)]:
        np.testing.assert_allclose(qt.from_two_vectors(scale_a * a, scale_b * b), q,
                                   rtol=0, atol=4e-16)


def test_from_two_vectors_broadcasts_and_refuses_bad_input():
    a = RNG.normal(size=(4, 1, 3))
    b = RNG.normal(size=(5, 3))
    assert qt.from_two_vectors(a, b).shape == (4, 5, 4)
    with pytest.raises(ValueError, match=r"^b\[2\] is the zero vector"):
        qt.from_two_vectors([1.0, 0.0, 0.0], [[1.0, 0, 0], [0, 1.0, 0], [0.0, 0, 0]])
    with pytest.raises(ValueError, match=r"^a must have shape \(\.\.\., 3\)"):
        qt.from_two_vectors([1.0, 0.0], [1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"^the leading shapes of a and b do not broadcast"):
        qt.from_two_vectors(np.ones((2, 3)), np.ones((3, 3)))
    with pytest.raises(ValueError, match=r"^b contains NaN or infinity( \(first at .+\))?$"):
        qt.from_two_vectors([1.0, 0.0, 0.0], [np.inf, 0.0, 0.0])


# --- align_vectors ----------------------------------------------------------------------------


@pytest.mark.parametrize("angle", [0.0, 1e-9, 1.0, np.pi - 1e-9, np.pi])
def test_align_vectors_recovers_an_exact_rotation_and_agrees_with_scipy(angle):
    q = qt.from_axis_angle(RNG.normal(size=3), angle)
    a = RNG.normal(size=(8, 3))
    b = qt.rotate(q, a)
    ours = qt.align_vectors(a, b)
    assert float(qt.angle_between(ours, q)) < 1e-14
    theirs = scipy_quat(Rotation.align_vectors(b, a)[0])
    assert float(qt.angle_between(ours, theirs)) < 1e-14


def test_align_vectors_with_noise_and_weights_agrees_with_scipy():
    for _ in range(20):
        n = int(RNG.integers(2, 30))
        q = qt.random(rng=RNG)
        a = RNG.normal(size=(n, 3))
        b = qt.rotate(q, a) + 0.2 * RNG.normal(size=(n, 3))
        w = RNG.uniform(0.0, 2.0, size=n)
        for weights in (None, w):
            ours = qt.align_vectors(a, b, weights=weights)
            theirs = scipy_quat(Rotation.align_vectors(b, a, weights=weights)[0])
            assert float(qt.angle_between(ours, theirs)) < 1e-12
            assert ours[0] >= 0.0


def test_align_vectors_minimises_wahbas_loss():
    a = RNG.normal(size=(10, 3))
    b = qt.rotate(qt.random(rng=RNG), a) + 0.5 * RNG.normal(size=(10, 3))
    q = qt.align_vectors(a, b)

    def loss(p: np.ndarray) -> np.ndarray:
        return np.sum((b - qt.rotate(p[..., None, :], a)) ** 2, axis=(-1, -2))

    trials = qt.mul(q, qt.from_rotvec(1e-3 * RNG.normal(size=(300, 3))))
    assert np.all(loss(trials) >= loss(q))


def test_align_vectors_with_one_pair_is_the_shortest_arc_and_batches():
    a, b = RNG.normal(size=(1, 3)), RNG.normal(size=(1, 3))
    np.testing.assert_array_equal(qt.align_vectors(a, b), qt.from_two_vectors(a[0], b[0]))
    theirs = scipy_quat(Rotation.align_vectors(b, a)[0])
    assert up_to_sign(qt.align_vectors(a, b), theirs) < 1e-14
    q = qt.random(4, rng=RNG)
    a = RNG.normal(size=(4, 6, 3))
    batch = qt.align_vectors(a, qt.rotate(q[:, None, :], a))
    assert batch.shape == (4, 4)
    assert np.max(qt.angle_between(batch, q)) < 1e-14


def test_fitting_never_modifies_inputs():
    a, b = RNG.normal(size=(5, 3)), RNG.normal(size=(5, 3))
    q, w = qt.random(5, rng=RNG), np.ones(5)
    before = [x.copy() for x in (a, b, q, w)]
    qt.align_vectors(a, b, w), qt.from_two_vectors(a, -a), qt.mean(q, w)
    for x, y in zip((a, b, q, w), before):
        np.testing.assert_array_equal(x, y)


@pytest.mark.parametrize("a, b, weights, message", [
    ([1.0, 0.0, 0.0], [1.0, 0.0, 0.0], None, r"^a must have shape \(\.\.\., n, 3\) with n >= 1"),
    (np.zeros((0, 3)), np.zeros((0, 3)), None, r"^a must have shape \(\.\.\., n, 3\)"),
    (np.eye(3), np.eye(2), None, r"^b must have shape \(\.\.\., 3\)"),
    (np.eye(2), np.eye(3), None, r"^a must have shape \(\.\.\., 3\), got shape \(2, 2\)$"),
    (np.eye(3), [1.0, 0.0, 0.0], None, r"^b must have shape \(\.\.\., n, 3\) with n >= 1 pairs"),
    (np.eye(3) + np.inf, np.eye(3), None, r"^a contains NaN or infinity( \(first at .+\))?$"),
    (np.eye(3), np.eye(3)[:2], None, r"^the leading shapes of a and b do not broadcast"),
    (np.eye(3), np.eye(3), [1.0, 1.0], r"^weights must have the shape \(3,\) of the pairs"),
    (np.eye(3), np.eye(3), [1.0, -1.0, 1.0], r"^weights must not be negative$"),
    (np.eye(3), np.eye(3), [0.0, 0.0, 0.0], r"^weights must not all be zero$"),
    ([np.eye(3)] * 2, np.eye(3), [[1.0, 0.0, 0.0], [0.0, 0.0, 0.0]], r"^weights must not all be zero$"),
    ([[0.0, 0.0, 0.0]], [[1.0, 0.0, 0.0]], None, r"^a is the zero vector"),
    (np.eye(3), np.eye(3) * np.nan, None, r"^b contains NaN or infinity( \(first at .+\))?$"),
])
def test_align_vectors_refuses_bad_input(a, b, weights, message):
    with pytest.raises(ValueError, match=message):
        qt.align_vectors(a, b, weights)


@pytest.mark.parametrize("scale", [1e-320, 1e-300, 1e300, 4e307])
def test_mean_does_not_depend_on_the_scale_of_the_weights(scale):
    # Weights near 1e308 once overflowed M to inf, and the mean came out as [0, 0, 0, 1].
    q = qt.from_axis_angle([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]], [0.2, 0.4, 0.3])
    weights = np.array([1.0, 2.0, 4.0])  # (powers of two: exact at every scale above)
    expected = qt.mean(q, weights=weights)
    np.testing.assert_allclose(qt.mean(q, weights=weights * scale), expected, rtol=0, atol=1e-15)


@pytest.mark.parametrize("scale_a, scale_b", [(1e-200, 1e-200), (1e300, 1e300), (1e-300, 1e300),
                                              (1.0, 1e-250)])
def test_align_vectors_does_not_depend_on_the_scale_of_the_vectors(scale_a, scale_b):
    # Vectors near 1e300 once overflowed B ("Eigenvalues did not converge"); near 1e-200 it
    # underflowed to zero and any rotation came back.
    q = qt.from_axis_angle([1.0, 2.0, 2.0], 2.5)
    a = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 0.0]])
    b = qt.rotate(q, a)
    expected = qt.align_vectors(a, b)
    got = qt.align_vectors(a * scale_a, b * scale_b)
    assert qt.same_rotation(got, q)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-14)
    batch = qt.align_vectors(np.stack([a * scale_a, a]), np.stack([b * scale_b, b]))
    np.testing.assert_allclose(batch, [expected, expected], rtol=0, atol=1e-14)
    got_w = qt.align_vectors(a, b, weights=np.full(4, scale_a))
    np.testing.assert_allclose(got_w, expected, rtol=0, atol=1e-14)


def test_each_problem_of_a_batch_is_scaled_alone():
    # vectors and weights near the ends of float64 are scaled problem by problem: a problem
    # of huge vectors beside one of tiny vectors (or weights) gives what each gives alone
    q = qt.from_axis_angle([1.0, 2.0, 2.0], 2.5)
    a = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 1.0]])
    b = qt.rotate(q, a)
    for scales in ([1e300, 1e-300], [1e-300, 1.0]):
        batch_a = np.stack([a * scales[0], a * scales[1]])
        batch_b = np.stack([b * scales[0], b * scales[1]])
        fitted = qt.align_vectors(batch_a, batch_b)
        for k in range(2):
            np.testing.assert_array_equal(fitted[k], qt.align_vectors(batch_a[k], batch_b[k]))
            assert qt.same_rotation(fitted[k], q, atol=1e-12)
        w = np.array([[1.0, 2.0, 4.0]]) * np.array(scales)[:, None]
        r = qt.from_axis_angle([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]],
                               [0.2, 0.4, 0.3])
        means = qt.mean(np.stack([r, r]), weights=w)
        for k in range(2):
            np.testing.assert_array_equal(means[k], qt.mean(r, weights=w[k]))
        np.testing.assert_allclose(means[0], means[1], rtol=0, atol=1e-15)
