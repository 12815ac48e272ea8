"""rotors._interpolate: the behaviour that the third mutation run found unpinned.

``exp`` of a real quaternion near the float limit (its vector part stays zero), and the
accuracy of ``angle_between`` for quaternions of equal length whose largest components lie on
either side of a power of two, and for lengths a power of two (at least 4) apart. The reference
is the angle of the exact rotation between the given quaternions, in mpmath at 50 digits.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

from rotors import quaternion as qt

from . import oracles

EPS = 2.0**-52


@pytest.mark.parametrize("s", [709.5, 709.78, -745.0, 0.0])
def test_exp_of_a_real_quaternion_near_the_float_limit_is_real(s):
    """e^[s, 0] = [e^s, 0]: the vector part is zero, not 0 * inf (NaN), where 2 e^s overflows."""
    out = qt.exp([s, 0.0, 0.0, 0.0])
    ref = float(mpmath.exp(mpmath.mpf(s)))
    assert out[0] == pytest.approx(ref, rel=4 * EPS, abs=2.0**-1074)
    np.testing.assert_array_equal(out[1:], [0.0, 0.0, 0.0])
    batch = qt.exp([[s, 0.0, 0.0, 0.0], [s, -0.0, 0.0, -0.0]])
    np.testing.assert_array_equal(batch, [out, out])


def _relative_error(p, q):
    got = qt.angle_between(p, q)
    ref = oracles.rotation_angle(p, q)  # the angle between the exact directions of the given p, q
    return float(abs(mpmath.mpf(float(got)) - ref) / ref / EPS)


def _straddling_pair(theta, seed):
    """p of length just above 1 with largest component 1 + 2**-40, and q = p d for a turn d by
    ``theta``, whose axis is drawn until the largest component of q is below 1: the same length,
    largest components in the binades [1, 2) and [0.5, 1)."""
    local = np.random.default_rng(seed)
    r = local.normal(size=4)
    p = r / np.abs(r).max() * (1.0 + 2.0**-40)
    for _ in range(200):
        q = qt.mul(p, qt.from_axis_angle(local.normal(size=3), theta))
        if np.abs(q).max() < 1.0:
            return p, q
    raise AssertionError("no axis found")  # pragma: no cover


@pytest.mark.parametrize("theta", [1e-9, 1e-6, 1e-3, 0.5, 2.0, math.pi - 1e-3, math.pi - 1e-9])
def test_equal_lengths_on_either_side_of_a_power_of_two_keep_the_4_ulp_promise(theta):
    p, q = _straddling_pair(theta, 7)
    assert np.abs(p).max() >= 1.0 > np.abs(q).max()
    assert _relative_error(p, q) <= 4
    assert _relative_error(q, p) <= 4


@pytest.mark.parametrize("theta", [1e-9, 1e-6, 1e-3, 0.5, 2.0, math.pi - 1e-9])
@pytest.mark.parametrize("k", [-40, -3, -2, 2, 3, 40])
def test_a_power_of_two_of_at_least_4_on_one_quaternion_changes_no_bit(theta, k):
    """Rows whose scales are 4 or more apart are each taken at their own scale (their mantissas):
    scaling one of them exactly by such a power of two is the same direction and the same bits."""
    local = np.random.default_rng(11)
    p = qt.normalize(local.normal(size=4))
    q = qt.mul(p, qt.from_axis_angle(local.normal(size=3), theta))
    assert _relative_error(p, q) <= 4
    scaled = np.ldexp(q, k)
    assert qt.angle_between(p, scaled) == qt.angle_between(p, q)
    assert qt.angle_between(scaled, p) == qt.angle_between(q, p)
