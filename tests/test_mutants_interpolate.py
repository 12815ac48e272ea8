"""rotors.quaternion's lerp, nlerp and slerp: the behaviour that mutation testing found unpinned.

Each test states a promise of the public API (the messages of its errors, no negative zeros)
and checks it against the mathematics, however the module is written inside.
"""

from __future__ import annotations

import numpy as np
import pytest

from rotors import quaternion as qt

ONE = [1.0, 0.0, 0.0, 0.0]
CHORD_ZERO = r"^the chord from q0 to q1 has a zero point \(q1 is a negative multiple of q0\)$"


@pytest.mark.parametrize("f", [qt.lerp, qt.nlerp], ids=["lerp", "nlerp"])
@pytest.mark.parametrize(
    "args, message",
    [
        (([1.0, 0.0, 0.0], ONE, 0.5), r"^q0 must have shape \(\.\.\., 4\), got shape \(3,\)$"),
        ((ONE, [[1.0, 0.0]], 0.5), r"^q1 must have shape \(\.\.\., 4\), got shape \(1, 2\)$"),
        ((ONE, ONE, [0.0, np.nan]), r"^t contains NaN or infinity$"),
        ((np.ones((2, 4)), np.ones((3, 4)), 0.5),
         r"^the leading shapes of q0, q1 and t do not broadcast: \(2,\), \(3,\), \(\)$"),
    ],
)
def test_chord_errors_name_the_arguments(f, args, message):
    with pytest.raises(ValueError, match=message):
        f(*args)


@pytest.mark.parametrize(
    "q0, q1, t",
    [
        (ONE, [-1.0, 0.0, 0.0, 0.0], 0.5),  # the chord passes through 0 halfway
        ([0.0, 2.0, 0.0, 0.0], [0.0, -6.0, 0.0, 0.0], 0.25),  # q1 = -3 q0: zero at t = 1/4
        ([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]], [[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0]],
         0.5),  # one bad row in a batch
    ],
)
def test_nlerp_through_zero_says_why(q0, q1, t):
    with pytest.raises(ValueError, match=CHORD_ZERO):
        qt.nlerp(q0, q1, t)


def test_chords_have_no_negative_zero():
    """The chord of ends whose zero components are negative zeros (a negated key, say) is +0."""
    q1 = -np.array([0.0, 0.0, 0.0, 1.0])  # all of its zeros are -0.0
    for t in (2.0, [0.5, 2.0]):
        for f in (qt.lerp, qt.nlerp):
            out = f(ONE, q1, t)
            zeros = out == 0.0
            assert zeros.sum() == 2 * np.size(t)
            assert not np.signbit(out[zeros]).any(), (f.__name__, out)
    np.testing.assert_array_equal(qt.lerp(ONE, q1, 2.0), [-1.0, 0.0, 0.0, -2.0])


def test_log_has_no_negative_zero():
    """Zero components given as -0.0 (a negated or conjugated quaternion) come out as +0.0."""
    q = np.array([[1.0, -0.0, 0.0, 0.5], [-2.0, -0.0, -0.0, -0.0], [0.5, -0.0, -1.0, -0.0]])
    out = qt.log(q)
    zeros = out == 0.0
    assert zeros.sum() == 6
    assert not np.signbit(out[zeros]).any(), out
    np.testing.assert_allclose(out[0], [0.5 * np.log(1.25), 0.0, 0.0, np.arctan2(0.5, 1.0)], rtol=1e-15)


@pytest.mark.parametrize(
    "args, message",
    [
        (([0.0, 0.0, 0.0, 0.0], ONE, 0.5), r"^q0 has a zero quaternion, which is not invertible and is no rotation$"),
        ((ONE, [0.0, 0.0, 0.0, 0.0], 0.5), r"^q1 has a zero quaternion, which is not invertible and is no rotation$"),
        (([1.0, 0.0, 0.0], ONE, 0.5), r"^q0 must have shape \(\.\.\., 4\), got shape \(3,\)$"),
        ((ONE, ONE, [0.0, np.nan]), r"^t contains NaN or infinity$"),
        ((ONE, ONE, "x"), r"^t must be real numbers, got 'x'$"),
        ((np.ones((2, 4)), np.ones((3, 4)), 0.5),
         r"^the leading shapes of q0 and q1 do not broadcast: \(2,\), \(3,\)$"),
        ((np.ones((2, 4)), ONE, np.zeros(3)),
         r"^the leading shapes of q0, q1 and t do not broadcast: \(2,\), \(3,\)$"),
        ((np.ones((2, 1, 4)), ONE, np.zeros(3)), None),  # (2, 1) and (3,) broadcast: no error
    ],
)
def test_slerp_errors_name_the_arguments(args, message):
    if message is None:
        assert qt.slerp(*args).shape == (2, 3, 4)
        return
    with pytest.raises(ValueError, match=message):
        qt.slerp(*args)


@pytest.mark.parametrize(
    "q0, q1, half",
    [
        (ONE, [0.0, 0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 1.0]),  # identity to the half turn about z
        ([0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 1.0, 1.0, 0.0]),  # half turns about x and y
        ([0.0, 0.0, 0.0, -2.0], [3.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, -1.0]),  # unnormalised ends
    ],
)
def test_slerp_keeps_q1_when_the_ends_are_exactly_orthogonal(q0, q1, half):
    """q1 is negated only when q0 . q1 < 0: at q0 . q1 = 0 (a half turn apart, both ways as short)
    the path goes to q1 as given, through the normalised midpoint of q0 and q1."""
    out = qt.slerp(q0, q1, [0.0, 0.5, 1.0])
    np.testing.assert_allclose(out, [_unit(q0), _unit(half), _unit(q1)], rtol=0, atol=1e-15)


def _unit(q):
    return np.asarray(q, dtype=float) / np.linalg.norm(q)


def test_slerp_has_no_negative_zero():
    """Ends given negated (all their zeros are -0.0) still give +0.0 components."""
    q0 = -np.array(ONE)
    q1 = -np.array([np.cos(0.25), 0.0, 0.0, np.sin(0.25)])  # a turn of 0.5 about z, negated
    t = np.array([0.0, 0.5, 1.0, 2.0])
    out = qt.slerp(q0, q1, t)
    expected = np.stack([-np.cos(0.25 * t), 0 * t, 0 * t, -np.sin(0.25 * t)], axis=-1)
    np.testing.assert_allclose(out, expected, rtol=0, atol=1e-15)
    assert (out[:, 1:3] == 0.0).all() and not np.signbit(out[:, 1:3]).any(), out


def test_slerp_replaces_q1_by_its_negative_where_q0_dot_q1_is_negative():
    """Row by row: the path from q0 turns by the rotation angle between the ends (0.5), never by 2 pi - 0.5."""
    q0 = np.array([ONE, ONE])
    q1 = np.array([[np.cos(0.25), 0.0, 0.0, np.sin(0.25)], [-np.cos(0.25), 0.0, 0.0, -np.sin(0.25)]])
    out = qt.slerp(q0, q1, np.array([[0.5], [1.0]]))  # (2, 1) against the rows: t down, rows across
    turn = [np.cos(0.125), 0.0, 0.0, np.sin(0.125)]
    np.testing.assert_allclose(out, [[turn, turn], [q1[0], q1[0]]], rtol=0, atol=1e-15)
