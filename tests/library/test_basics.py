"""rotors.quaternion._basics: identity, random (uniform, tested statistically and seeded),
scalar-last order, and same_rotation, against scipy's Rotation and scipy.stats."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats
from scipy.spatial.transform import Rotation

from rotors import quaternion as qt

RNG = np.random.default_rng(20180)


def unit(n: int, rng: np.random.Generator = RNG) -> np.ndarray:
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def up_to_sign(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Component error of a against b or -b, whichever is nearer, row by row."""
    a, b = np.asarray(a), np.asarray(b)
    return np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))


# --- identity and random ----------------------------------------------------------------------


@pytest.mark.parametrize("shape, expected",
                         [((), (4,)), (3, (3, 4)), ((2, 5), (2, 5, 4)), ((0,), (0, 4))])
def test_identity_is_scipy_identity(shape, expected):
    q = qt.identity(shape)
    assert q.shape == expected
    flat = q.reshape(-1, 4)
    np.testing.assert_array_equal(flat, Rotation.identity(len(flat)).as_quat(scalar_first=True))


@pytest.mark.parametrize("shape, message", [
    (-1, r"^shape must not have negative sizes, got \(-1,\)$"),
    ((2, -3), r"^shape must not have negative sizes, got \(2, -3\)$"),
    (1.5, r"^shape must be an int or a tuple of ints, got 1\.5$"),
    ("3", r"^shape must be an int or a tuple of ints, got '3'$"),
    ((2, None), r"^shape must be an int or a tuple of ints, got \(2, None\)$"),
])
def test_identity_and_random_refuse_bad_shapes(shape, message):
    for call in (qt.identity, qt.random):
        with pytest.raises(ValueError, match=message):
            call(shape)


def test_random_angles_have_the_haar_density():
    # The angle of a uniform rotation has the CDF (theta - sin theta) / pi on [0, pi].
    q = qt.random(20_000, rng=1)
    angle = 2.0 * np.arctan2(np.linalg.norm(q[:, 1:], axis=-1), q[:, 0])
    result = stats.kstest(angle, lambda t: (t - np.sin(t)) / np.pi)
    assert result.pvalue > 1e-3, result
    # and a wrong density (uniform angles) is rejected by the same test: the test can fail
    assert stats.kstest(angle, stats.uniform(0, np.pi).cdf).pvalue < 1e-6


def test_random_rotations_send_a_vector_uniformly_over_the_sphere():
    v = qt.rotate(qt.random(20_000, rng=2), [1.0, 0.0, 0.0])
    # Archimedes: each coordinate of a uniform point of the unit sphere is uniform on [-1, 1],
    # and the azimuth about that coordinate axis is uniform on (-pi, pi].
    for c in range(3):
        assert stats.kstest(v[:, c], stats.uniform(-1, 2).cdf).pvalue > 1e-3
    azimuth = np.arctan2(v[:, 1], v[:, 0])
    assert stats.kstest(azimuth, stats.uniform(-np.pi, 2 * np.pi).cdf).pvalue > 1e-3
    # the naive draw (uniform Euler angles) fails the same test
    angles = np.random.default_rng(2).uniform(-np.pi, np.pi, (20_000, 3))
    naive = Rotation.from_euler("zyx", angles).apply([1, 0, 0])
    assert stats.kstest(naive[:, 2], stats.uniform(-1, 2).cdf).pvalue < 1e-6


def test_random_quaternions_are_uniform_on_the_sphere_of_quaternions():
    # On the unit 3-sphere, the phase of each pair of components, atan2(x, s) and atan2(z, y),
    # is uniform; the canonical sign (q or -q) turns a pair by pi, so modulo pi it still is.
    q = qt.random(20_000, rng=4)
    for i, j in [(0, 1), (2, 3), (0, 2), (1, 3)]:
        phase = np.mod(np.arctan2(q[:, j], q[:, i]), np.pi)
        assert stats.kstest(phase, stats.uniform(0, np.pi).cdf).pvalue > 1e-3, (i, j)
    # the test can fail: the phases of normalised uniform cube points are not uniform
    cube = np.random.default_rng(4).uniform(-1, 1, (20_000, 4))
    phase = np.mod(np.arctan2(cube[:, 1], cube[:, 0]), np.pi)
    assert stats.kstest(phase, stats.uniform(0, np.pi).cdf).pvalue < 1e-6


def test_random_is_unit_canonical_seeded_and_shaped():
    q = qt.random((4, 5), rng=np.random.default_rng(3))
    assert q.shape == (4, 5, 4)
    np.testing.assert_allclose(np.linalg.norm(q, axis=-1), 1.0, rtol=0, atol=4e-16)
    assert np.all(q[..., 0] >= 0.0)
    np.testing.assert_array_equal(qt.random(7, rng=11), qt.random(7, rng=11))
    assert not np.array_equal(qt.random(7, rng=11), qt.random(7, rng=12))
    assert qt.random().shape == (4,)


def test_random_matches_the_distribution_of_scipys_random():
    ours = qt.random(20_000, rng=5)
    theirs = Rotation.random(20_000, rng=6).as_quat(scalar_first=True)
    theirs = np.where(theirs[:, :1] < 0, -theirs, theirs)
    for c in range(4):  # the two-sample KS test, component by component
        assert stats.ks_2samp(ours[:, c], theirs[:, c]).pvalue > 1e-3


# --- scalar-last interop and comparison up to sign --------------------------------------------


def test_scalar_last_round_trips_with_scipy():
    q = unit(50)
    last = qt.to_scalar_last(q)
    # scipy renormalises (a last bit may change): exact against the reordering itself
    scipy_last = Rotation.from_quat(q, scalar_first=True).as_quat(canonical=False)
    np.testing.assert_allclose(last, scipy_last, rtol=0, atol=3e-16)
    np.testing.assert_array_equal(last, q[:, [1, 2, 3, 0]])
    np.testing.assert_array_equal(qt.from_scalar_last(last), q)
    r = Rotation.from_quat(last)
    np.testing.assert_array_equal(qt.from_scalar_last(r.as_quat()), r.as_quat(scalar_first=True))
    assert qt.to_scalar_last([1, 2, 3, 4]).tolist() == [2.0, 3.0, 4.0, 1.0]
    assert qt.from_scalar_last(np.zeros((2, 3, 4))).shape == (2, 3, 4)


def test_scalar_last_never_modifies_its_input():
    q = unit(5)
    before = q.copy()
    qt.to_scalar_last(q)[...] = 0.0
    qt.from_scalar_last(q)[...] = 0.0
    np.testing.assert_array_equal(q, before)


@pytest.mark.parametrize("call", [qt.from_scalar_last, qt.to_scalar_last])
def test_scalar_last_refuses_bad_input(call):
    with pytest.raises(ValueError, match=r"^q must have shape \(\.\.\., 4\), got shape \(3,\)$"):
        call([1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"^q contains NaN or infinity( \(first at .+\))?$"):
        call([1.0, np.nan, 0.0, 0.0])


def test_same_rotation_agrees_with_scipy_approx_equal():
    p = unit(400)
    # pairs at angles spread around the tolerance, signs and lengths mixed
    angles = np.concatenate([np.geomspace(1e-12, 1e-4, 200), np.geomspace(1e-4, 3.0, 200)])
    axes = RNG.normal(size=(400, 3))
    step = qt.from_axis_angle(axes, angles)
    q = qt.mul(p, step) * RNG.choice([-2.0, -1.0, 0.5, 3.0], size=(400, 1))
    atol = 1e-6
    ours = qt.same_rotation(p, q, atol=atol)
    theirs = Rotation.from_quat(p, scalar_first=True).approx_equal(
        Rotation.from_quat(q, scalar_first=True), atol=atol)
    near = np.abs(angles - atol) < 1e-12  # (none here, but a tie may round either way)
    np.testing.assert_array_equal(ours[~near], theirs[~near])
    assert ours.dtype == bool and ours.shape == (400,)
    assert ours.any() and not ours.all()


def test_same_rotation_up_to_sign_broadcasts_and_refuses_bad_input():
    q = unit(3)
    assert qt.same_rotation(q, -q).tolist() == [True] * 3
    assert qt.same_rotation(q[0], -q[0])
    assert qt.same_rotation(q[:, None, :], q[None, :, :]).tolist() == np.eye(3, dtype=bool).tolist()
    assert not qt.same_rotation([1.0, 0, 0, 0], [0.0, 1, 0, 0])
    with pytest.raises(ValueError, match=r"^q\[1\] is the zero quaternion"):
        qt.same_rotation(q[0], [[1.0, 0, 0, 0], [0.0, 0, 0, 0]])
    for bad in (-1e-3, np.nan, [1e-3, 1e-3]):
        with pytest.raises(ValueError, match="^atol "):
            qt.same_rotation(q, q, atol=bad)
    for degrees, measure in [(False, "radians"), (True, "degrees")]:
        with pytest.raises(ValueError, match=rf"^atol must be one number >= 0 \({measure}\), "
                                             r"got -0\.5$"):
            qt.same_rotation(q, q, atol=-0.5, degrees=degrees)


def test_same_rotation_with_no_tolerance_is_exact_equality_up_to_sign():
    q = np.array([0.5, 0.5, -0.5, 0.5])
    assert qt.same_rotation(q, -q, atol=0.0)
    assert qt.same_rotation(q, 2.0 * q, atol=0.0)  # the length is not part of the rotation
    assert not qt.same_rotation(q, qt.from_axis_angle([1.0, 0.0, 0.0], 1e-6) * 1.0, atol=0.0)
    # a turn of exactly the tolerance counts, one just beyond does not
    r = qt.from_axis_angle([0.0, 0.0, 1.0], 0.25)
    angle = float(qt.angle_between(qt.identity(), r))
    assert qt.same_rotation(qt.identity(), r, atol=angle)
    assert not qt.same_rotation(qt.identity(), r, atol=np.nextafter(angle, 0.0))


@pytest.mark.parametrize("rng", ["x" * 100_000, -1, 1.5, [1.5]])
def test_a_bad_rng_is_a_short_value_error_that_names_it(rng):
    # numpy's TypeError once escaped, repeating the whole input (100,000 characters here).
    with pytest.raises(ValueError, match="^rng must be a numpy.random.Generator") as caught:
        qt.random(3, rng=rng)
    assert len(str(caught.value)) < 200


def test_a_bad_rng_is_shown_in_the_message():
    with pytest.raises(ValueError, match=r"^rng must be a numpy.random.Generator, a seed \(an int "
                                         r">= 0\) or None, got 'seed'$"):
        qt.random(3, rng="seed")


def test_same_rotation_takes_its_tolerance_in_degrees():
    # As scipy's Rotation.approx_equal(other, atol, degrees=True).
    q = qt.from_axis_angle([0.0, 0.0, 1.0], [0.5, 0.6])
    assert qt.same_rotation(q, qt.identity(), atol=34.0, degrees=True).tolist() == [True, False]
    np.testing.assert_array_equal(
        qt.same_rotation(q, qt.identity(), atol=34.0, degrees=True),
        Rotation.from_quat(q, scalar_first=True).approx_equal(Rotation.identity(), 34.0, True))
    with pytest.raises(ValueError, match=r"^atol must be one number >= 0 \(degrees\)"):
        qt.same_rotation(q, q, atol=-1.0, degrees=True)
