"""Angles divided by lengths at the ends of float64: subnormal and near-overflow vector parts.

A vector part u of length n enters many formulas as u * (angle / n). With a subnormal n the
quotient overflows (the bug `make test` found on a fresh clone: log([-1, 2.2e-313, 2.2e-313,
2.2e-313]) gave inf with a RuntimeWarning; the true answer is about pi (1, 1, 1) / sqrt(3)).
Every function that divides an angle by a length is checked here against mpmath at 50 digits,
with warnings turned into errors.
"""

from __future__ import annotations

import warnings

import mpmath
import numpy as np
import pytest

from rotors import quaternion as qt
from tests import oracles

SUB = 2.2e-313  # subnormal: below 2.2e-308
TINY_CASES = [
    [-1.0, SUB, SUB, SUB],  # the case hypothesis found
    [-1.0, 5e-324, 0.0, 0.0],  # the smallest subnormal
    [-0.5, 1e-310, -3e-311, 2e-312],
    [-1e300, 1e-10, 0.0, 0.0],  # |u| / |q| far below the subnormal range after scaling
    [1.0, SUB, -SUB, SUB],
    [3e-300, 1e-310, 0.0, 4e-311],
    [-1.0, 1e-300, 1e-300, 0.0],
]
HUGE_CASES = [
    [-1e308, 1e308, 1e308, 1e308],
    [1.0, 1.7e308, 0.0, 0.0],
    [-1.7e308, 1e-300, 0.0, 0.0],
    [1e308, -1e308, 5e307, 1.0],
]


def _quiet(call, *args):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a RuntimeWarning (overflow, invalid) fails the test
        return call(*args)


def _error(computed, reference) -> float:
    return max(abs(mpmath.mpf(float(c)) - r) for c, r in zip(np.ravel(computed), reference))


@pytest.mark.parametrize("q", TINY_CASES + HUGE_CASES)
def test_log_at_extreme_lengths_matches_mpmath(q):
    out = _quiet(qt.log, q)
    ref = oracles.quaternion_log(q)
    assert np.all(np.isfinite(out))
    # the vector part within 2 ulp of its length (at most pi), the real part of max(1, |ln|q||)
    assert oracles.ulps(_error(out[1:], ref[1:]), max(1.0, float(oracles.norm(ref[1:])))) <= 2
    assert oracles.ulps(abs(mpmath.mpf(float(out[0])) - ref[0]), max(1.0, abs(float(ref[0])))) <= 2


def test_log_of_the_fresh_clone_case():
    out = _quiet(qt.log, [-1.0, SUB, SUB, SUB])
    np.testing.assert_allclose(out, [0.0, *([np.pi / np.sqrt(3.0)] * 3)], rtol=1e-15, atol=0)


def test_log_in_a_batch_with_subnormal_rows_matches_rows_alone():
    batch = np.array(TINY_CASES + HUGE_CASES + [[0.3, 0.1, -0.2, 0.4]])
    out = _quiet(qt.log, batch)
    np.testing.assert_array_equal(out, np.array([qt.log(row) for row in batch]))


@pytest.mark.parametrize("q", TINY_CASES + HUGE_CASES)
def test_to_rotvec_at_extreme_lengths_matches_mpmath(q):
    out = _quiet(qt.to_rotvec, q)
    ref = oracles.rotvec_of(q)
    assert oracles.ulps(_error(out, ref), max(float(oracles.norm(ref)), 1e-300)) <= 2


@pytest.mark.parametrize("q", TINY_CASES + HUGE_CASES)
def test_to_axis_angle_at_extreme_lengths_matches_mpmath(q):
    axis, angle = _quiet(qt.to_axis_angle, q)
    ref = oracles.rotvec_of(q)
    theta = oracles.norm(ref)
    assert oracles.ulps(abs(mpmath.mpf(float(angle)) - theta), max(float(theta), 1e-300)) <= 2
    if theta > 1e-322:  # (halving 5e-324 for the power-of-two scaling rounds it to 0: identity)
        assert oracles.ulps(_error(axis, [c / theta for c in ref])) <= 2


@pytest.mark.parametrize(
    "q",
    [[0.0, SUB, SUB, SUB], [0.0, 5e-324, 0.0, 0.0], [700.0, SUB, 0.0, 0.0], [-700.0, 0.0, 1e-310, 0.0],
     [0.0, 1e308, 0.0, 0.0], [0.0, 0.0, -1e308, 0.0], [1.0, 0.0, 0.0, 1.7e308]],
)
def test_exp_at_extreme_lengths_matches_mpmath(q):
    out = _quiet(qt.exp, q)
    with mpmath.workdps(400):  # cos and sin of 1e308 need the argument reduced at 360 digits
        s, u = mpmath.mpf(q[0]), oracles.mp(q[1:])
        theta = oracles.norm(u)
        factor = mpmath.sin(theta) / theta if theta != 0 else mpmath.mpf(1)
        ref = [mpmath.exp(s) * mpmath.cos(theta)] + [mpmath.exp(s) * factor * c for c in u]
        scale = mpmath.exp(s)
        assert oracles.ulps(_error(out, ref), scale) <= 4


def test_exp_of_a_huge_oblique_vector_part_is_finite_with_norm_e_to_the_s():
    # |u| = sqrt(2) 1e308 rounds by about 1e292 rad: the angle has no digit left (exp is that
    # ill-conditioned there), but the result is still a finite quaternion of norm e^s.
    out = _quiet(qt.exp, [0.5, 1e308, -1e308, 0.0])
    assert np.isclose(np.linalg.norm(out), np.exp(0.5), rtol=1e-15)


EXP_EXTREMES = [[0.0, SUB, SUB, SUB], [700.0, SUB, 0.0, 0.0], [-700.0, 0.0, 1e-310, 0.0],
                [0.0, 1e308, 0.0, 0.0], [1.0, 0.0, 0.0, 1.7e308], [0.5, 1e308, -1e308, 0.0],
                [0.3, 0.1, -0.2, 0.4]]


def test_exp_in_a_batch_with_extreme_rows_matches_rows_alone():
    # rows whose |u|^2 overflows are redone with |u| scaled: alone (on Python numbers) as in a
    # batch (on arrays), to the bit
    batch = np.array(EXP_EXTREMES)
    out = _quiet(qt.exp, batch)
    np.testing.assert_array_equal(out, np.array([qt.exp(row) for row in batch]))


@pytest.mark.parametrize("q", [[710.0, 0.0, 0.0, 0.0], [710.0, 0.1, 0.0, 0.0]])
def test_exp_refuses_a_real_part_whose_exponential_overflows(q):
    for arg in (q, [[0.0, 0.0, 0.0, 0.0], q]):  # alone (math.exp raises) and in a batch
        with pytest.raises(ValueError, match=r"^exp\(q\) overflows float64$"):
            _quiet(qt.exp, arg)


def test_exp_refuses_a_vector_part_longer_than_float64():
    with pytest.raises(ValueError, match="^the length of the vector part of q overflows float64$"):
        _quiet(qt.exp, [0.0, 1.5e308, 1.5e308, 0.0])


@pytest.mark.parametrize(
    "q0, q1, t",
    [([1.0, 0.0, 0.0, 0.0], [1.0, SUB, 0.0, 0.0], 0.5), ([1.0, 0.0, 0.0, 0.0], [-1.0, 0.0, 5e-324, 0.0], 0.25),
     ([SUB, SUB, 0.0, 0.0], [0.0, SUB, SUB, 0.0], 0.5), ([1e308, 1e308, 0.0, 0.0], [0.0, 1e308, 1e308, 1e308], 0.3),
     ([1e308, 0.0, 0.0, 0.0], [1e308, 1e-300, 0.0, 0.0], 0.7)],
)
def test_slerp_at_extreme_lengths_matches_mpmath(q0, q1, t):
    out = _quiet(qt.slerp, q0, q1, t)
    assert oracles.ulps(_error(out, oracles.slerp(q0, q1, t))) <= 4


def test_log_names_a_refused_row_by_its_index_among_redone_rows():
    # the rows redone by powers of two are a subset: the message still names q's own index
    q = np.tile([0.3, 0.1, -0.2, 0.4], (2, 3, 1))
    q[0, 1] = [-1.0, SUB, SUB, SUB]  # redone, fine
    q[1, 2] = 0.0
    with pytest.raises(ValueError, match=r"^q\[1, 2\] is the zero quaternion"):
        qt.log(q)
    q[1, 2, 3] = np.nan
    with pytest.raises(ValueError, match=r"^q contains NaN or infinity \(first at q\[1, 2\]\)$"):
        qt.log(q)
