"""rotors.quaternion.squad between keys at right angles: what the second mutation run found unpinned.

Keys whose dot product is zero to rounding (rotations a half-turn apart) are the tie of the
short-path rule: either sign of the second key is as short. Whichever sign the alignment
takes, squad between two keys must stay one slerp: a great circle through both keys at
constant angular speed, as the docstring promises. (These key pairs were found by search: their
dot product, about 1e-17, is positive exactly but negative once the pair is normalised again.)
"""

from __future__ import annotations

import numpy as np
import pytest

from rotors import quaternion as qt

KEYS_AT_RIGHT_ANGLES = [
    [[0.3194142202523809, -0.35891330853862047, -1.9016352983759945, -0.10891472790742324],
     [-0.795092716779643, 1.070455956953643, -0.3401996508725505, 0.08052956151405907]],
    [[-0.47258767675848407, 0.5863372815313004, -0.663535198304047, -0.6134178486140281],
     [-1.2828932665398272, 0.3295277567005166, 1.2586020355361822, -0.05808894198275982]],
    [[-0.29776047979893233, -0.34497334609531666, -2.506069837315632, -0.857926385962197],
     [-0.275479506902374, 1.4175208014496103, -0.5577699014796025, 1.154913007208103]],
]


@pytest.mark.parametrize("keys", KEYS_AT_RIGHT_ANGLES)
def test_squad_of_two_keys_at_right_angles_is_one_slerp(keys):
    t = np.linspace(0.0, 1.0, 11)
    q = qt.squad(keys, t)
    ends = qt.normalize(keys)
    # a half-turn between the keys, covered at constant speed: pi / 10 per step of 0.1
    steps = qt.angle_between(q[:-1], q[1:])
    np.testing.assert_allclose(steps, np.pi / 10, atol=1e-12)
    np.testing.assert_allclose(qt.angle_between(q, ends[0]), np.pi * t, atol=1e-12)
    np.testing.assert_allclose(qt.angle_between(q, ends[1]), np.pi * (1.0 - t), atol=1e-12)
