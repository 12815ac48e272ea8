"""rotors.compare's chains of products: what the second mutation run found unpinned.

Factors of a wrong shape are refused with the shape expected and the shape given, and factors
given wider than float64 (``numpy.longdouble``) are taken at their float64 values, as the
docstrings promise: the chain is composed in float64, the reference from exact float64 factors.
"""

from __future__ import annotations

import numpy as np
import pytest

from rotors import compare
from rotors import quaternion as qt


@pytest.mark.parametrize(
    "factors, kind, message",
    [
        (np.ones((3, 5)), "quaternion", r"^factors must have shape \(n, 4\), got \(3, 5\)$"),
        (np.ones(4), "quaternion", r"^factors must have shape \(n, 4\), got \(4,\)$"),
        (np.ones((2, 1, 4)), "quaternion", r"^factors must have shape \(n, 4\), got \(2, 1, 4\)$"),
        (np.ones((2, 3, 4)), "matrix", r"^factors must have shape \(n, 3, 3\), got \(2, 3, 4\)$"),
        (np.ones((2, 9)), "matrix", r"^factors must have shape \(n, 3, 3\), got \(2, 9\)$"),
        (np.ones((3, 3)), "matrix", r"^factors must have shape \(n, 3, 3\), got \(3, 3\)$"),
    ],
)
@pytest.mark.parametrize("chain", [compare.compose_chain, compare.reference_chain])
def test_chains_refuse_factors_of_the_wrong_shape(chain, factors, kind, message):
    with pytest.raises(ValueError, match=message):
        chain(factors, kind)


def _wide_factors(kind: str) -> np.ndarray:
    """Factors in longdouble with bits below float64's last (where longdouble is wider)."""
    if np.finfo(np.longdouble).eps >= np.finfo(np.float64).eps:
        pytest.skip("numpy.longdouble is float64 here: no wider input to round")
    q = qt.from_rotvec(np.random.default_rng(3).normal(scale=0.3, size=(8, 3)))
    f = q if kind == "quaternion" else qt.to_matrix(q)
    wide = f.astype(np.longdouble) * (1 + np.longdouble(2.0) ** -60)
    assert not np.array_equal(wide, wide.astype(np.float64))
    return wide


@pytest.mark.parametrize("kind", ["quaternion", "matrix"])
def test_compose_chain_of_wider_factors_is_the_float64_chain_of_their_float64_values(kind):
    wide = _wide_factors(kind)
    got = compare.compose_chain(wide, kind, 2)
    assert got.dtype == np.float64
    np.testing.assert_array_equal(got, compare.compose_chain(wide.astype(np.float64), kind, 2))


@pytest.mark.parametrize("kind", ["quaternion", "matrix"])
def test_reference_chain_of_wider_factors_takes_their_float64_values(kind):
    wide = _wide_factors(kind)
    got = compare.reference_chain(wide, kind, 2)
    assert got.dtype == np.float64
    np.testing.assert_array_equal(got, compare.reference_chain(wide.astype(np.float64), kind, 2))
