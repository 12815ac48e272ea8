"""rotors.planar.rotate at the float64 limit: behaviour the mutation runs found untested.

A rotated number beyond float64 is a ValueError that names it (with no RuntimeWarning from the
multiplication that overflowed); one within float64 is returned, exact to rounding (mpmath).
"""

from __future__ import annotations

import warnings

import mpmath
import numpy as np
import pytest

from rotors import planar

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
