"""rotors.rodrigues against scipy's Rotation and an mpmath Rodrigues formula."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation

from rotors import rodrigues

from . import oracles

vec3 = arrays(np.float64, 3, elements=st.floats(-10, 10, allow_nan=False))
axes = vec3.filter(lambda a: np.linalg.norm(a) > 1e-3)
angles = st.floats(-2 * np.pi, 2 * np.pi, allow_nan=False)


@given(vec3, axes)
def test_decompose_splits_into_parallel_and_perpendicular(v, axis):
    par, perp = rodrigues.decompose(v, axis)
    k = axis / np.linalg.norm(axis)
    np.testing.assert_allclose(par + perp, v, atol=1e-12)
    assert abs(perp @ k) <= 1e-12 * (1 + np.linalg.norm(v))
    assert np.linalg.norm(np.cross(par, k)) <= 1e-12 * (1 + np.linalg.norm(v))


@given(vec3, axes, angles)
def test_rotate_matches_scipy(v, axis, angle):
    ref = Rotation.from_rotvec(axis / np.linalg.norm(axis) * angle).apply(v)
    np.testing.assert_allclose(rodrigues.rotate(v, axis, angle), ref, atol=1e-12 * (1 + np.linalg.norm(v)))


@given(vec3, axes, angles)
def test_rotation_keeps_length_and_the_parallel_part(v, axis, angle):
    out = rodrigues.rotate(v, axis, angle)
    assert np.linalg.norm(out) == pytest.approx(np.linalg.norm(v), rel=1e-12, abs=1e-12)
    par_before, _ = rodrigues.decompose(v, axis)
    par_after, _ = rodrigues.decompose(out, axis)
    np.testing.assert_allclose(par_after, par_before, atol=1e-11)


@pytest.mark.parametrize("angle", [1e-12, 1e-8, 1e-3, 1.0, np.pi - 1e-9, np.pi])
def test_accuracy_near_zero_and_half_turn_against_mpmath(angle):
    v, axis = np.array([0.3, -1.2, 2.5]), np.array([1.0, 2.0, -0.5])
    out = rodrigues.rotate(v, axis, angle)
    ref = oracles.rodrigues(v, axis, angle)
    assert oracles.ulp_error(out, ref, np.linalg.norm(v)) <= 4


def test_quarter_turn_about_z():
    np.testing.assert_allclose(rodrigues.rotate([1.0, 0.0, 0.0], [0, 0, 5], np.pi / 2), [0, 1, 0], atol=1e-16)


def test_broadcasting_is_elementwise_not_outer():
    v = np.eye(3)
    axes = np.array([[0, 0, 1.0], [1.0, 0, 0], [0, 1.0, 0]])
    out = rodrigues.rotate(v, axes, np.array([np.pi / 2, np.pi / 2, np.pi / 2]))
    assert out.shape == (3, 3)
    np.testing.assert_allclose(out, [[0, 1, 0], [0, 0, 1], [1, 0, 0]], atol=1e-15)  # x->y, y->z, z->x
    assert rodrigues.rotate(np.ones((4, 1, 3)), [0, 0, 1.0], np.zeros(5)).shape == (4, 5, 3)


def test_inputs_are_not_modified():
    v, axis, angle = np.array([1.0, 2.0, 3.0]), np.array([0.0, 0.0, 2.0]), np.array(0.5)
    rodrigues.rotate(v, axis, angle)
    rodrigues.decompose(v, axis)
    np.testing.assert_array_equal(v, [1, 2, 3])
    np.testing.assert_array_equal(axis, [0, 0, 2])


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: rodrigues.rotate([1, 2, 3], [0, 0, 0], 1.0), "zero vector"),
        (lambda: rodrigues.decompose([1, 2, 3], [[0, 0, 1], [0, 0, 0]]), "zero vector"),
        (lambda: rodrigues.rotate([1, 2], [0, 0, 1], 1.0), r"shape \(\.\.\., 3\)"),
        (lambda: rodrigues.rotate([1, 2, np.nan], [0, 0, 1], 1.0), "NaN"),
        (lambda: rodrigues.rotate([1, 2, 3], [0, 0, 1], np.inf), "NaN"),
        (lambda: rodrigues.rotate(np.ones((2, 3)), np.ones((3, 3)), 1.0), "do not broadcast"),
    ],
)
def test_bad_input_raises_value_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()


@pytest.mark.parametrize("scale", [1e-300, 1e-200, 1e200, 1e300])
def test_axis_length_does_not_matter_even_at_extreme_scales(scale):
    v = np.array([1.0, 2.0, 3.0])
    np.testing.assert_allclose(rodrigues.rotate([0.0, 1.0, 0.0], [scale, 0.0, 0.0], np.pi / 2), [0, 0, 1], atol=1e-15)
    par, perp = rodrigues.decompose(v, [0.0, 0.0, scale])
    np.testing.assert_array_equal(par, [0, 0, 3])
    np.testing.assert_array_equal(perp, [1, 2, 0])


def test_string_angles_are_refused():
    with pytest.raises(ValueError, match="real numbers"):
        rodrigues.rotate([1.0, 0, 0], [0, 0, 1.0], "1")
