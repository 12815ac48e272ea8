"""rotors.rodrigues against scipy's Rotation and an mpmath Rodrigues formula."""

import re
import warnings

import mpmath
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation

from rotors import rodrigues

from .. import oracles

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


# --- the messages name the argument and the problem -------------------------------------------


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: rodrigues.rotate([1, 2], [0, 0, 1], 1.0), "v must have shape (..., 3), got shape (2,)"),
        (lambda: rodrigues.rotate([1, 2, np.nan], [0, 0, 1], 1.0), "v contains NaN or infinity"),
        (lambda: rodrigues.rotate(["1", "2", "3"], [0, 0, 1], 1.0), "v must be real numbers, got ['1', '2', '3']"),
        (lambda: rodrigues.rotate([1, 2, 3], [0, 0, 1, 0], 1.0), "axis must have shape (..., 3), got shape (4,)"),
        (lambda: rodrigues.rotate([1, 2, 3], [0, np.inf, 1], 1.0), "axis contains NaN or infinity"),
        (lambda: rodrigues.rotate([1, 2, 3], [0, 0, 0], 1.0), "axis is the zero vector, which defines no rotation axis"),
        (lambda: rodrigues.rotate([1, 2, 3], [0, 0, 1], np.nan), "angle contains NaN or infinity"),
        (lambda: rodrigues.rotate([1, 2, 3], [0, 0, 1], "1"), "angle must be real numbers, got '1'"),
        (lambda: rodrigues.rotate(np.ones((2, 3)), np.ones((3, 3)), 1.0),
         "the leading shapes of v, axis and angle do not broadcast: (2,), (3,), ()"),
        (lambda: rodrigues.rotate(np.ones((2, 3)), [0, 0, 1], np.ones(3)),
         "the leading shapes of v, axis and angle do not broadcast: (2,), (), (3,)"),
        (lambda: rodrigues.decompose([1, 2], [0, 0, 1]), "v must have shape (..., 3), got shape (2,)"),
        (lambda: rodrigues.decompose([1, 2, np.inf], [0, 0, 1]), "v contains NaN or infinity"),
        (lambda: rodrigues.decompose([1, 2, 3], [[0, 0, 1], [0, 0, 0]]), "axis[1] is the zero vector, which defines no rotation axis"),
        (lambda: rodrigues.decompose([1, 2, 3], 5.0), "axis must have shape (..., 3), got shape ()"),
        (lambda: rodrigues.decompose(np.ones((2, 3)), np.ones((3, 3))),
         "the leading shapes of v and axis do not broadcast: (2,), (3,)"),
    ],
)
def test_error_messages_name_the_argument(call, message):
    with pytest.raises(ValueError, match=f"^{re.escape(message)}$"):
        call()


# --- the parallel part at tiny angles ----------------------------------------------------------


@pytest.mark.parametrize("angle", [1e-8, 3e-8, 1e-5, 1e-3, 0.1])
def test_the_parallel_term_keeps_its_relative_precision_at_tiny_angles(angle):
    """Rotating x about (1, 1, 0): the y component is k_y (k.v)(1 - cos angle) alone, sin^2(angle/2).

    1 - cos(1e-8) is 0 in float64 (cos rounds to 1), 2 sin^2(angle/2) keeps every digit.
    """
    out = rodrigues.rotate([1.0, 0.0, 0.0], [1.0, 1.0, 0.0], angle)
    ref = oracles.rodrigues([1.0, 0.0, 0.0], [1.0, 1.0, 0.0], angle)
    assert float(ref[1]) == pytest.approx(float(mpmath.sin(mpmath.mpf(angle) / 2) ** 2), rel=1e-15, abs=0)
    assert out[1] == pytest.approx(float(ref[1]), rel=16e-16, abs=0)
    assert oracles.ulp_error(out, ref, 1.0) <= 2


@pytest.mark.parametrize("angle", [1e-8, 1e-6])
def test_the_parallel_part_of_a_general_vector_at_tiny_angles(angle):
    """Every component that the parallel term alone decides is exact to a few ulp of itself."""
    k = np.array([0.0, 0.6, 0.8])
    v = np.array([0.0, 0.8, -0.6]) * 3.0  # perpendicular to k
    out = rodrigues.rotate(v, k, angle)
    ref = oracles.rodrigues(v, k, angle)
    # along k, the result is v.k = 0 turned by nothing: what is left is rounding
    assert abs(out @ k) <= 4e-16 * 3.0
    np.testing.assert_allclose(out, oracles.to_float(ref), rtol=0, atol=4e-16 * 3.0)


# --- shapes ------------------------------------------------------------------------------------


def test_empty_batches():
    e3 = np.empty((0, 3))
    assert rodrigues.rotate(e3, [0.0, 0.0, 1.0], np.empty(0)).shape == (0, 3)
    assert rodrigues.rotate(e3, e3, 1.0).shape == (0, 3)
    par, perp = rodrigues.decompose(e3, [0.0, 0.0, 1.0])
    assert par.shape == perp.shape == (0, 3)


def test_decompose_broadcasts_leading_axes():
    v = np.arange(18.0).reshape(2, 3, 3)
    axes = np.array([[0.0, 0.0, 2.0], [0.0, 3.0, 0.0], [4.0, 0.0, 0.0]])
    par, perp = rodrigues.decompose(v, axes)
    assert par.shape == perp.shape == (2, 3, 3)
    unit = axes / np.linalg.norm(axes, axis=-1, keepdims=True)
    np.testing.assert_allclose(par, unit * np.einsum("...i,...i->...", unit, v)[..., None], rtol=1e-15)
    np.testing.assert_allclose(par + perp, v, rtol=1e-15)
    assert rodrigues.rotate(v, axes, np.zeros(3)).shape == (2, 3, 3)
    np.testing.assert_allclose(rodrigues.rotate(v, axes, np.zeros((2, 1))), v, rtol=1e-15)


# --- near the float limit ---------------------------------------------------------------------------


def _exact_parts(v, axis):
    k = oracles.unit(oracles.mp(axis))
    dot = sum(a * b for a, b in zip(k, oracles.mp(v)))
    parallel = [c * dot for c in k]
    return parallel, [a - b for a, b in zip(oracles.mp(v), parallel)]


@pytest.mark.parametrize(
    "v, axis",
    [
        # |v| = 2.9e308: k . v overflows to inf, and 0 * inf in k (k . v) is NaN ("invalid")
        *[([1.7e308, 1.7e308, 1.7e308], k) for k in ([1.0, 1.0, 0.0], [0.0, 1.0, 1.0], [1.0, 0.0, 0.0], [0.0, 0.0, -2.0])],
        # a parallel part that fits and a perpendicular part of 1.6e308
        ([1.5e308, -1.1e308, 0.0], [0.3, 0.95, 0.0]),
    ],
)
def test_decompose_near_the_float_limit_is_exact_to_rounding(v, axis):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        parallel, perpendicular = rodrigues.decompose(v, axis)
    expected_parallel, expected_perpendicular = _exact_parts(v, axis)
    scale = oracles.norm(oracles.mp(v))
    assert oracles.ulp_error(parallel, expected_parallel, scale) <= 4
    assert oracles.ulp_error(perpendicular, expected_perpendicular, scale) <= 4


def test_decompose_names_the_parallel_part_beyond_float64():
    # k nearly along x: the parallel part's x component is 1.85e308
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ValueError, match="^the parallel part overflows float64$"):
            rodrigues.decompose([1.7e308, 1.7e308, 1.7e308], [1.0, 0.1, 0.0])


@pytest.mark.parametrize(
    "v, axis",
    [
        ([1.7e308, -1.7e308, 0.0], [0.3, 0.95, 0.0]),  # k . v fits: the difference v - parallel overflows
        ([[1.0, 2.0, 3.0], [1.7e308, -1.7e308, 0.0]], [0.3, 0.95, 0.0]),
        ([1.7e308, -1.7e308, 1.7e308], [0.3, 0.95, 1e-3]),
        ([1.7e308, 1.7e308, -1.7e308], [0.16, -0.82, 0.55]),  # k . v = -2.1e308 overflows too: the rescaled path
    ],
)
def test_decompose_names_the_perpendicular_part_beyond_float64(v, axis):
    # the perpendicular part's x component is 2.0e308: it was returned as inf, silently
    expected = _exact_parts(np.reshape(v, (-1, 3))[-1], axis)[1]
    assert abs(expected[0]) > np.finfo(np.float64).max
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ValueError, match="^the perpendicular part overflows float64$"):
            rodrigues.decompose(v, axis)


@pytest.mark.parametrize("v", [[1.7e308, -1.7e308, 0.0], [[1.0, 0.0, 0.0], [1.7e308, -1.7e308, 0.0]]])
def test_rotate_names_the_rotated_vector_beyond_float64(v):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ValueError, match="^the rotated vector overflows float64$"):
            rodrigues.rotate(v, [0.0, 0.0, 1.0], np.pi / 4)


@pytest.mark.parametrize("angle", [0.0, 1.0, np.pi])
def test_rodrigues_rotate_near_the_float_limit(angle):
    # v along the axis, |v| = 2.9e308 > the largest float in no component: k . v overflowed,
    # and the formula returned [inf, inf, inf] for a vector that stays where it is
    v, axis = [1.7e308, 1.7e308, 1.7e308], [1.0, 1.0, 1.0]
    expected = oracles.rodrigues(v, axis, angle)
    got = rodrigues.rotate(v, axis, angle)
    assert oracles.ulp_error(got, expected, oracles.norm(oracles.mp(v))) <= 4
    w = [1.0e308, -1.5e308, 0.5e308]
    got = rodrigues.rotate(w, [0.0, 0.0, 1.0], 0.7)
    assert oracles.ulp_error(got, oracles.rodrigues(w, [0.0, 0.0, 1.0], 0.7), oracles.norm(oracles.mp(w))) <= 4


def test_rodrigues_decompose_near_the_float_limit():
    v, axis = [1.7e308, 1.7e308, 1.7e308], [1.0, 1.0, 1.0]
    parallel, perpendicular = rodrigues.decompose(v, axis)
    k = oracles.unit(oracles.mp(axis))
    dot = sum(a * b for a, b in zip(k, oracles.mp(v)))
    expected = [c * dot for c in k]
    scale = oracles.norm(oracles.mp(v))
    assert oracles.ulp_error(parallel, expected, scale) <= 4
    assert oracles.ulp_error(perpendicular, [a - b for a, b in zip(oracles.mp(v), expected)], scale) <= 4


def test_rodrigues_rotate_reports_a_result_beyond_float64():
    # [1.7e308, 1.7e308, 0] turned by 45 degrees about z: its x component would be 2.4e308
    with pytest.raises(ValueError, match="overflows"):
        rodrigues.rotate([1.7e308, -1.7e308, 0.0], [0.0, 0.0, 1.0], np.pi / 4)


def test_rotate_takes_degrees():
    rng = np.random.default_rng(5)
    v, axis, angle = rng.normal(size=(6, 3)), rng.normal(size=(6, 3)), rng.uniform(-360, 360, 6)
    np.testing.assert_array_equal(rodrigues.rotate(v, axis, angle, degrees=True),
                                  rodrigues.rotate(v, axis, np.deg2rad(angle)))
    np.testing.assert_allclose(rodrigues.rotate([1.0, 0, 0], [0, 0, 1.0], 90.0, degrees=True),
                               [0.0, 1.0, 0.0], atol=1e-15)
