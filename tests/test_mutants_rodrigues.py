"""rotors.rodrigues near the float64 limit: behaviour the mutation runs found untested.

Components near 1e308 make k . v, or a sum in the formula, overflow although the answer may
not. Where the answer fits it is returned (checked against mpmath at 50 digits); where a part
of it is beyond float64 a ValueError names that part. Either way numpy's RuntimeWarnings about
the intermediate overflow never reach the caller.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from rotors import rodrigues

from . import oracles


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
