"""rotors.planar against numpy's complex exponential and mpmath."""

import re
import warnings

import mpmath
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from rotors import planar

angles = st.floats(min_value=-50.0, max_value=50.0, allow_nan=False)


@given(angles)
def test_rotor_is_the_unit_complex_number_at_theta(theta):
    z = planar.rotor(theta)
    ref = mpmath.expj(mpmath.mpf(theta))
    assert abs(z.real - float(ref.real)) <= 2e-16 and abs(z.imag - float(ref.imag)) <= 2e-16
    assert abs(abs(z) - 1.0) <= 4e-16


@given(angles, angles)
def test_multiplying_rotors_adds_angles(a, b):
    np.testing.assert_allclose(planar.rotor(a) * planar.rotor(b), planar.rotor(a + b), atol=1e-13)
    np.testing.assert_allclose(planar.rotate(planar.rotor(a), b), planar.rotor(a + b), atol=1e-13)


def test_the_articles_example_30_plus_60_is_90_degrees():
    z = planar.rotate(planar.rotor(np.pi / 6), np.pi / 3)
    assert abs(z - 1j) < 1e-15
    assert np.degrees(planar.angle(z)) == pytest.approx(90.0, abs=1e-13)


def test_angle_quadrants_and_branch():
    zs = np.array([1, 1j, -1, -1j, 1 + 1j, -1 - 1j])
    expected = np.array([0, np.pi / 2, np.pi, -np.pi / 2, np.pi / 4, -3 * np.pi / 4])
    np.testing.assert_allclose(planar.angle(zs), expected, rtol=0, atol=1e-15)
    assert planar.angle(-1 + 0j) == np.pi  # (-pi, pi]: the negative real axis is +pi


@pytest.mark.parametrize("theta", [1e-300, 1e-12, 1e-6, 0.5, 3.0, np.pi - 1e-12])
def test_angle_is_exact_for_tiny_and_near_half_turn_angles(theta):
    z = planar.rotor(theta)
    ref = float(mpmath.atan2(mpmath.mpf(z.imag), mpmath.mpf(z.real)))
    assert abs(planar.angle(z) - ref) <= np.spacing(ref)


def test_angle_ignores_magnitude():
    assert planar.angle(1e-300 * (1 + 1j)) == pytest.approx(np.pi / 4, rel=1e-15)
    assert planar.angle(1e300 * (1 + 1j)) == pytest.approx(np.pi / 4, rel=1e-15)


def test_wraparound_is_repaired_by_unwrap():
    motion = np.linspace(0.0, 5 * np.pi, 400)
    wrapped = planar.angle(planar.rotor(motion))
    assert np.max(np.abs(np.diff(wrapped))) > 6.0
    np.testing.assert_allclose(np.unwrap(wrapped), motion, atol=1e-12)


def test_broadcasting_is_elementwise():
    z = planar.rotor(np.zeros((3, 1)))
    out = planar.rotate(z, np.array([0.0, np.pi / 2]))
    assert out.shape == (3, 2)
    np.testing.assert_allclose(out[:, 1], 1j, atol=1e-15)


def test_inputs_are_not_modified():
    theta = np.array([0.1, 0.2])
    z = np.array([1 + 0j, 1j])
    planar.rotate(z, theta)
    planar.angle(z)
    np.testing.assert_array_equal(theta, [0.1, 0.2])
    np.testing.assert_array_equal(z, [1 + 0j, 1j])


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: planar.rotor(np.nan), "NaN or infinity"),
        (lambda: planar.rotor([0.0, np.inf]), "NaN or infinity"),
        (lambda: planar.angle(0j), "no orientation"),
        (lambda: planar.angle([1, 0]), "no orientation"),
        (lambda: planar.angle(complex(np.nan, 1)), "NaN or infinity"),
        (lambda: planar.rotate([1, 1j, -1], [0.0, 1.0]), "do not broadcast"),
        (lambda: planar.rotor("ten degrees"), "real numbers"),
        (lambda: planar.rotor(1j), "real numbers"),
        (lambda: planar.angle("1+1j"), "numbers"),
    ],
)
def test_bad_input_raises_value_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_negative_zero_imaginary_part_still_reads_pi():
    assert planar.angle(complex(-1.0, -0.0)) == np.pi


# --- the messages name the argument and the problem -------------------------------------------


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: planar.rotor(np.nan), "theta contains NaN or infinity"),
        (lambda: planar.rotor("ten degrees"), "theta must be real numbers, got 'ten degrees'"),
        (lambda: planar.rotor(1j), "theta must be real numbers, got 1j"),
        (lambda: planar.angle([1, 0]), "z[1] is 0, which has no orientation angle"),
        (lambda: planar.angle(complex(np.inf, 0)), "z contains NaN or infinity"),
        (lambda: planar.angle("1+1j"), "z must be numbers, got '1+1j'"),
        (lambda: planar.rotate(np.nan, 1.0), "z contains NaN or infinity"),
        (lambda: planar.rotate("i", 1.0), "z must be numbers, got 'i'"),
        (lambda: planar.rotate(1j, np.inf), "theta contains NaN or infinity"),
        (lambda: planar.rotate([1, 1j, -1], [0.0, 1.0]), "the leading shapes of z and theta do not broadcast: (3,), (2,)"),
    ],
)
def test_error_messages_name_the_argument(call, message):
    with pytest.raises(ValueError, match=f"^{re.escape(message)}$"):
        call()


# --- rotate keeps any modulus ------------------------------------------------------------------


@pytest.mark.parametrize("modulus", [1e-300, 1e-5, 0.5, 2.0, 5.0, 1e5, 1e300])
def test_rotate_keeps_a_modulus_other_than_one(modulus):
    z = modulus * np.exp(0.3j)
    out = planar.rotate(z, 1.1)
    assert abs(out) == pytest.approx(modulus, rel=1e-15, abs=0)
    assert planar.angle(out) == pytest.approx(1.4, rel=1e-15, abs=0)
    assert out == pytest.approx(modulus * np.exp(1.4j), rel=1e-15, abs=0)


def test_rotate_scales_nothing_a_batch_of_moduli():
    z = np.array([2.0 + 0j, 3 - 4j, -0.5j])
    out = planar.rotate(z, np.pi / 2)
    np.testing.assert_allclose(out, 1j * z, rtol=0, atol=1e-15 * 5)
    np.testing.assert_allclose(np.abs(out), [2.0, 5.0, 0.5], rtol=1e-15)


# --- the branch of angle: (-pi, pi], never -pi -------------------------------------------------


@pytest.mark.parametrize(
    "z, expected",
    [
        (complex(-1.0, -0.0), np.pi),
        (complex(-1.0, 0.0), np.pi),
        (complex(-1.0, 1e-300), np.pi),
        (complex(-1.0, -1e-300), np.pi),  # -pi + 1e-300 rounds to -pi: read as pi
        (complex(-1.0, 1e-17), np.pi),
        (complex(-1.0, -1e-17), np.pi),
        (complex(-3e200, -0.0), np.pi),
        (complex(-5e-300, 0.0), np.pi),
        (complex(-1.0, -1e-10), -np.pi + 1e-10),  # far enough from -pi to stay negative
        (complex(-1.0, 1e-10), np.pi - 1e-10),
    ],
)
def test_angle_on_the_negative_real_axis_is_pi(z, expected):
    assert planar.angle(z) == pytest.approx(expected, rel=1e-15, abs=0)
    assert planar.angle(z) > -np.pi


def test_angle_branch_in_a_batch():
    z = np.array([[complex(-1, -0.0), complex(-1, 0.0), 1j],
                  [complex(-2, -1e-300), complex(-1, -1e-10), -1j]])
    out = planar.angle(z)
    assert out.shape == (2, 3)
    assert out[0, 0] == out[0, 1] == out[1, 0] == np.pi  # exactly: never -pi
    np.testing.assert_allclose(out, [[np.pi, np.pi, np.pi / 2], [np.pi, -np.pi + 1e-10, -np.pi / 2]], rtol=1e-15)
    assert (out > -np.pi).all() and (out <= np.pi).all()


@given(st.complex_numbers(max_magnitude=1e300, allow_nan=False, allow_infinity=False).filter(lambda z: z != 0))
def test_angle_is_in_the_half_open_branch_and_agrees_with_atan2(z):
    theta = planar.angle(z)
    assert -np.pi < theta <= np.pi
    ref = float(mpmath.atan2(mpmath.mpf(z.imag), mpmath.mpf(z.real)))
    # numpy's arctan2 may be one ulp off; a result of -pi (so also -pi + 1 ulp, one ulp off) is
    # read as pi, the one place where the branch moves a value
    if ref <= -np.pi + np.spacing(np.pi):
        assert theta == np.pi or abs(theta - ref) <= np.spacing(np.pi)
    else:
        assert abs(theta - ref) <= np.spacing(abs(ref))


# --- shapes ------------------------------------------------------------------------------------


def test_empty_batches():
    assert planar.rotor(np.empty(0)).shape == (0,)
    assert planar.angle(np.empty((0, 2), dtype=complex)).shape == (0, 2)
    assert planar.rotate(np.empty(0, dtype=complex), np.empty(0)).shape == (0,)
    assert planar.rotate(np.empty((0, 1), dtype=complex), np.zeros(3)).shape == (0, 3)


def test_scalars_in_scalars_out():
    assert isinstance(planar.rotor(0.5), np.complex128)
    assert isinstance(planar.angle(1j), np.float64)
    assert isinstance(planar.rotate(1j, 0.5), np.complex128)
    assert planar.rotor([0.5]).shape == (1,)


# --- near the float limit ---------------------------------------------------------------------------


mpmath.mp.dps = 50


@pytest.mark.parametrize(
    "z, theta",
    [
        (1.7e308 + 1.7e308j, np.pi / 4),  # |z| = 2.4e308 turned onto the imaginary axis
        (-1.7e308 + 1.7e308j, -np.pi / 4),
        ([1.0 + 0.0j, 1.7e308 - 1.7e308j], np.pi / 4),
        (1.7e308 + 1.7e308j, [0.0, -np.pi / 4]),
    ],
)
def test_rotate_names_the_rotated_number_beyond_float64(z, theta):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ValueError, match="^the rotated number overflows float64$"):
            planar.rotate(z, theta)


def test_rotate_keeps_a_rotated_number_near_the_float_limit():
    theta = np.array([0.0, 1e-300, np.pi / 4, 2.0, -3.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got = planar.rotate(1.7e308, theta)
    for value, t in zip(got, theta):
        expected = mpmath.mpf(1.7e308) * mpmath.expj(mpmath.mpf(float(t)))
        assert abs(mpmath.mpc(complex(value)) - expected) <= 1.7e308 * 2.0**-52


EPS = np.finfo(np.float64).eps


def test_planar_rotate_reports_a_result_beyond_float64_and_keeps_one_within():
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # was: RuntimeWarning and an inf, silently
        with pytest.raises(ValueError, match="overflows"):
            planar.rotate(1.7e308 + 1.7e308j, np.pi / 4)
    got = planar.rotate(1.7e308, np.pi / 2)
    expected = mpmath.mpf(1.7e308) * mpmath.expj(mpmath.mpf(np.pi / 2))
    assert abs(got.real - expected.real) <= 1.7e308 * EPS and abs(got.imag - expected.imag) <= 1.7e308 * EPS


def test_degrees_wherever_an_angle_goes_in_or_out():
    # Like from_axis_angle, to_euler and the rotation vectors: degrees=True on every angle.
    theta = np.array([-135.0, -30.0, 0.0, 45.0, 90.0, 180.0])
    z = np.array([1 + 2j, -3 + 0.5j, -1 - 0j, 2j])
    np.testing.assert_array_equal(planar.rotor(theta, degrees=True), planar.rotor(np.deg2rad(theta)))
    np.testing.assert_array_equal(planar.angle(z, degrees=True), np.rad2deg(planar.angle(z)))
    assert planar.angle(-1 - 0j, degrees=True) == 180.0  # the branch (-180, 180]
    np.testing.assert_array_equal(planar.rotate(z[:, None], theta, degrees=True),
                                  planar.rotate(z[:, None], np.deg2rad(theta)))
