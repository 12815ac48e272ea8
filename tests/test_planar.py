"""rotors.planar against numpy's complex exponential and mpmath."""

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
