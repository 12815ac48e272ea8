"""rotors.quaternion: the behaviour that the third mutation run found unpinned.

A batch of huge vectors whose row sums overflow float64 although every component is finite: the
result is then checked entry by entry and kept as computed, so a small component next to two near
the float limit keeps its relative accuracy instead of being recomputed on vectors scaled down by
2**-1024 (where it would fall into the subnormals and be lost).
"""

from __future__ import annotations

import mpmath
import numpy as np
import pytest

from rotors import quaternion as qt

from . import oracles

BIG = 1e308  # two of them sum beyond float64 (1.8e308)


@pytest.mark.parametrize("small", [1.0 / 3.0, 1e-300, 2.0**-1060])
def test_a_small_component_beside_two_huge_ones_keeps_its_relative_accuracy(small):
    # the identity, a half-turn about z (x, y -> -x, -y) and a quarter-turn about z (x, y -> -y, x):
    # each keeps z, and neither the result nor a product on the way overflows
    h = np.sqrt(0.5)
    q = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0], [h, 0.0, 0.0, h]])
    v = np.array([[BIG, BIG, small], [-BIG, -BIG, small], [BIG, -BIG, small]])
    out = qt.rotate(q, v)
    for row, qr, vr in zip(out, q, v):
        ref = oracles.sandwich(qr, vr)
        assert abs(ref[2] - small) <= mpmath.mpf(small) * 2.0**-100  # the oracle: z is kept
        for got, exact in zip(row, ref):
            assert abs(mpmath.mpf(float(got)) - exact) <= abs(exact) * 2.0**-50, (row, qr)  # 4 ulp
    with np.errstate(over="ignore"):
        assert not np.isfinite(out.sum(axis=1)).any()  # the case meant: every row's sum overflows
