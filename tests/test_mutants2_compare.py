"""rotors.compare: what the second mutation run found unpinned.

The two ways Gram-Schmidt can fail are ValueErrors that say which column is at fault, and the
drift experiment runs with the defaults of its signature.
"""

from __future__ import annotations

import numpy as np
import pytest

from rotors import compare


@pytest.mark.parametrize(
    "M, message",
    [
        (np.diag([0.0, 1.0, 1.0]), r"^R has a zero first column: Gram-Schmidt cannot start$"),
        ([np.eye(3), [[0.0, 1.0, 0.0]] * 3], r"^R has a zero first column: Gram-Schmidt cannot start$"),
        ([[2.0, 4.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]],
         r"^R's first two columns are parallel: Gram-Schmidt cannot go on$"),
        ([np.eye(3), [[1.0, -3.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]]],
         r"^R's first two columns are parallel: Gram-Schmidt cannot go on$"),
    ],
)
def test_gram_schmidt_says_which_column_stops_it(M, message):
    with pytest.raises(ValueError, match=message):
        compare.gram_schmidt(M)


def test_drift_experiment_runs_with_the_defaults_of_its_signature():
    # 100_000 steps kept every 100: the default step count must be a multiple of the default
    # every (0.5 s)
    chain = compare.drift_experiment()
    np.testing.assert_array_equal(chain["step"], np.arange(100, 100_001, 100))
    assert all(v.shape == (1000,) for v in chain.values())
    assert all(np.isfinite(v).all() for v in chain.values())
    assert chain["orthogonality"][-1] < 1e-11  # rounding drift, not a broken chain
