"""rotors.quaternion's squad, piecewise_slerp and body_rates: messages and smallest inputs.

The messages of their errors (each names the argument and says what is wrong, with the counts
of the caller's own keys), and the smallest valid input of each function.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from rotors import quaternion as qt
from rotors.quaternion._spline import _controls

from .. import oracles

KEYS3 = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]])
ZERO_Q = r"^q\[1\] is the zero quaternion, which is not invertible and is no rotation$"


@pytest.mark.parametrize("f", [qt.squad, qt.piecewise_slerp], ids=["squad", "piecewise_slerp"])
@pytest.mark.parametrize(
    "keys, t, message",
    [
        (KEYS3, 2.5, r"^t must lie in \[0, 2\] \(one unit per segment between 3 keys\)$"),
        (KEYS3[:2], -0.1, r"^t must lie in \[0, 1\] \(one unit per segment between 2 keys\)$"),
        (np.tile(KEYS3, (2, 1)), [0.0, 5.5], r"^t must lie in \[0, 5\] \(one unit per segment between 6 keys\)$"),
        (KEYS3, [0.5, np.nan], r"^t contains NaN or infinity( \(first at .+\))?$"),
        (KEYS3, "x", r"^t must be real numbers, got 'x'$"),
    ],
)
def test_key_curve_errors_name_t_and_the_keys(f, keys, t, message):
    with pytest.raises(ValueError, match=message):
        f(keys, t)


@pytest.mark.parametrize(
    "q, dt, message",
    [
        ([1.0, 0.0, 0.0], 0.1, r"^q must have shape \(\.\.\., 4\), got shape \(3,\)$"),
        ([[1.0, 0.0, 0.0, 0.0], [np.nan, 0.0, 0.0, 0.0]], 0.1, r"^q contains NaN or infinity( \(first at .+\))?$"),
        ([[1.0, 0.0, 0.0, 0.0]], 0.1, r"^q must have shape \(n, 4\) with n >= 2, got shape \(1, 4\)$"),
        ([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]], 0.1, ZERO_Q),
        (KEYS3, 0.0, r"^dt must be positive, one number, got 0\.0$"),
        (KEYS3, np.inf, r"^dt contains NaN or infinity( \(first at .+\))?$"),
    ],
)
def test_body_rates_errors_name_the_argument(q, dt, message):
    with pytest.raises(ValueError, match=message):
        qt.body_rates(q, dt)


def test_body_rates_of_two_samples_is_the_one_step_rate():
    """n = 2 is the smallest valid path: one step, whose rate is angle / dt about its axis."""
    axis = np.array([2.0, -1.0, 2.0]) / 3.0
    q = qt.from_axis_angle(axis, [0.25, 0.25 + 0.6])
    rates = qt.body_rates(q, 0.2)
    assert rates.shape == (1, 3)
    np.testing.assert_allclose(rates[0], axis * 0.6 / 0.2, rtol=1e-14)
    # samples that are not unit, and the second one negated (the same rotation): the same rate
    np.testing.assert_allclose(qt.body_rates(q * [[3.0], [-0.5]], 0.2), rates, rtol=1e-14)


@pytest.mark.parametrize("f", [lambda k: qt.squad(k, 0.5), lambda k: qt.piecewise_slerp(k, 0.5), qt.squad_controls],
                         ids=["squad", "piecewise_slerp", "squad_controls"])
@pytest.mark.parametrize(
    "keys, message",
    [
        ([1.0, 0.0, 0.0], r"^keys must have shape \(\.\.\., 4\), got shape \(3,\)$"),
        (np.ones((3, 2)), r"^keys must have shape \(\.\.\., 4\), got shape \(3, 2\)$"),
        ([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]],
         r"^keys\[1\] is the zero quaternion, which is not invertible and is no rotation$"),
        ([[1.0, 0.0, 0.0, 0.0], [np.inf, 0.0, 0.0, 0.0]], r"^keys contains NaN or infinity( \(first at .+\))?$"),
        (np.ones((4, 1, 4)), r"^keys must have shape \(n, 4\) with n >= 2, got shape \(4, 1, 4\)$"),
    ],
)
def test_key_errors_name_the_keys(f, keys, message):
    with pytest.raises(ValueError, match=message):
        f(keys)


def test_keys_at_right_angles_keep_their_sign():
    """A key whose dot product with the previous one is 0 is not negative: it is kept as given,
    so the path from 1 to k is the quarter-turn pair about +z (the rotation by pi about +z)."""
    keys = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, -1.0, 0.0]])
    aligned, _ = qt.squad_controls(keys)
    np.testing.assert_array_equal(aligned, keys)
    half = np.sqrt(0.5)
    np.testing.assert_allclose(qt.piecewise_slerp(keys, [0.5, 1.5]),
                               [[half, 0.0, 0.0, half], [0.0, 0.0, -half, half]], atol=1e-16)


def test_three_keys_have_shoemakes_inner_control_point():
    """a_1 = q_1 exp(-(log(q_1* q_2) + log(q_1* q_0)) / 4), from its definition in mpmath."""
    keys = np.random.default_rng(12).normal(size=(3, 4))
    aligned, controls = qt.squad_controls(keys)
    q = [oracles.unit(k) for k in aligned]
    back = oracles.conj(q[1])
    la = oracles.quaternion_log(oracles.to_float(oracles.hamilton(back, q[2])))
    lb = oracles.quaternion_log(oracles.to_float(oracles.hamilton(back, q[0])))
    tangent = [-(x + y) / 4 for x, y in zip(la, lb)]
    a1 = oracles.to_float(oracles.hamilton(q[1], oracles.quaternion_exp(oracles.to_float(tangent))))
    np.testing.assert_allclose(controls[1], a1, atol=1e-15)
    np.testing.assert_array_equal(controls[[0, 2]], aligned[[0, 2]])
    assert np.abs(controls[1] - aligned[1]).max() > 0.01  # a real control point, not the key


def test_piecewise_slerp_is_continuous_at_keys_a_half_turn_apart():
    """Successive keys orthogonal to rounding (q_i . q_(i+1) about +-1e-17, ends a half turn apart):
    each segment runs between the keys as aligned, whatever sign a second dot product of them
    rounds to, so the curve arrives at every key where the next segment leaves from."""
    local = np.random.default_rng(7)
    keys = [local.normal(size=4)]
    for _ in range(199):
        u = keys[-1] / np.linalg.norm(keys[-1])
        nxt = local.normal(size=4)
        keys.append(nxt - (nxt @ u) * u)  # orthogonal to the previous key, to rounding
    keys = np.array(keys)
    inner = np.arange(1.0, len(keys) - 1)
    arrive = qt.piecewise_slerp(keys, inner - 1e-9)
    leave = qt.piecewise_slerp(keys, inner)
    assert np.abs(arrive - leave).max() < 1e-8
    # and the last segment ends on the last key as aligned: +-, continuing the curve
    np.testing.assert_allclose(qt.piecewise_slerp(keys, len(keys) - 1 - 1e-9), qt.piecewise_slerp(keys, len(keys) - 1),
                               rtol=0, atol=1e-8)


# --- rotors.quaternion.squad between keys at right angles: found untested by the 2026-12-15 mutation run ---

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


# --- squad is continuous; body_rates of samples of any length ---------------------------------------


@pytest.mark.parametrize("seed", [0, 2, 3, 11])
def test_squad_has_no_jumps_between_dense_samples(seed):
    # Random keys far apart: the controls of neighbouring keys, or the two inner curves, then
    # cross a zero dot product inside a segment, where a short-path flip made squad jump by
    # nearly a full turn (245 of 300 random key sets of 3 to 6 keys did).
    keys = np.random.default_rng(seed).normal(size=(5, 4))
    t = np.linspace(0.0, 4.0, 40001)
    steps = qt.angle_between(*(lambda q: (q[:-1], q[1:]))(qt.squad(keys, t)))
    assert steps.max() < 2e-3  # 1e-4 apart in t: a jump is a step of order 1 rad


def test_squad_is_shoemakes_curve_between_far_apart_keys():
    keys = np.random.default_rng(11).normal(size=(5, 4))
    t = np.array([0.0, 0.25, 1.0, 1.6, 2.5, 3.0, 3.9, 4.0])
    expected = np.array([oracles.squad(keys, x) for x in t])
    np.testing.assert_allclose(qt.squad(keys, t), expected, atol=1e-13)


@pytest.mark.parametrize("scale", [1e-200, 1e-160, 1e160, 1e200])
def test_body_rates_of_samples_of_any_length(scale):
    q = qt.from_axis_angle([1.0, -2.0, 0.5], [0.0, 0.1, 0.25])
    expected = [
        [float(c) / 0.1 for c in oracles.rotvec_of(oracles.to_float(oracles.hamilton(oracles.conj(oracles.mp(a)), oracles.mp(b)))
                                                   )]
        for a, b in zip(q[:-1], q[1:])
    ]
    np.testing.assert_allclose(qt.body_rates(q * scale, 0.1), expected, rtol=0, atol=1e-13)


def test_body_rates_refuse_a_time_step_array_with_a_value_error():
    with pytest.raises(ValueError, match="dt"):
        qt.body_rates(qt.from_axis_angle([0.0, 0.0, 1.0], [0.0, 0.1, 0.2]), [0.1, 0.1])


# --- piecewise_slerp and body_rates -----------------------------------------------------------------


def _keys(n, seed):
    return qt.normalize(np.random.default_rng(seed).normal(size=(n, 4)))


def test_piecewise_slerp_is_slerp_of_the_aligned_keys_on_each_segment():
    keys = _keys(5, 1)
    aligned, _ = qt.squad_controls(keys)
    for i in range(4):
        h = np.linspace(0.0, 1.0, 7)
        np.testing.assert_allclose(qt.piecewise_slerp(keys, i + h),
                                   qt.slerp(aligned[i], aligned[i + 1], h), atol=1e-15)
    np.testing.assert_allclose(qt.piecewise_slerp(keys, np.arange(5.0)), aligned, atol=1e-15)
    assert qt.piecewise_slerp(keys, np.zeros((2, 3))).shape == (2, 3, 4)


def test_piecewise_slerp_refuses_bad_input():
    keys = _keys(3, 2)
    with pytest.raises(ValueError, match=r"t must lie in \[0, 2\]"):
        qt.piecewise_slerp(keys, 2.5)
    with pytest.raises(ValueError, match="t must lie"):
        qt.piecewise_slerp(keys, -0.1)
    with pytest.raises(ValueError, match="shape"):
        qt.piecewise_slerp(keys[0], 0.5)
    with pytest.raises(ValueError, match="zero quaternion"):
        qt.piecewise_slerp(np.zeros((3, 4)), 0.5)


def test_body_rates_of_a_constant_turn():
    omega = np.array([0.3, -0.4, 1.2])
    t = np.linspace(0.0, 2.0, 21)
    q = qt.mul(qt.from_euler("ZYX", [0.1, 0.2, 0.3]), qt.exp(qt.pure(t[:, None] * omega / 2)))
    np.testing.assert_allclose(qt.body_rates(q, 0.1), np.broadcast_to(omega, (20, 3)), atol=1e-13)
    # the sign and the length of the samples do not matter
    scaled = q * np.where(np.arange(21) % 2, -3.0, 0.5)[:, None]
    copy = scaled.copy()
    np.testing.assert_allclose(qt.body_rates(scaled, 0.1), np.broadcast_to(omega, (20, 3)), atol=1e-13)
    np.testing.assert_array_equal(scaled, copy)


def test_body_rates_refuse_bad_input():
    q = _keys(4, 3)
    with pytest.raises(ValueError, match="dt must be positive"):
        qt.body_rates(q, 0.0)
    with pytest.raises(ValueError, match="dt contains NaN"):
        qt.body_rates(q, np.nan)
    with pytest.raises(ValueError, match=r"shape \(n, 4\)"):
        qt.body_rates(q[:1], 0.1)
    with pytest.raises(ValueError, match="zero quaternion"):
        qt.body_rates(np.vstack([q, np.zeros(4)]), 0.1)


# --- keys at given increasing times -----------------------------------------------------------------
# Interpolation through keys at given increasing times: piecewise_slerp against scipy's
# Slerp(times, rotations), squad against numpy-quaternion's squad(R_in, t_in, t_out), the unit
# spacing as the default, and squad's angular velocity continuous in time at uneven keys.


RNG = np.random.default_rng(1985)


def keys_and_times(n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    q = qt.mul(qt.random(rng=rng), qt.from_rotvec(np.cumsum(rng.normal(size=(n, 3)), axis=0)))
    q *= rng.choice([-1.0, 1.0], size=(n, 1))  # signs mixed: the keys are aligned inside
    times = np.cumsum(rng.uniform(0.1, 3.0, size=n)) - 1.0
    return q, times


def up_to_sign(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    a, b = np.asarray(a), np.asarray(b)
    return np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))


@pytest.mark.parametrize("seed", range(4))
def test_piecewise_slerp_at_knot_times_is_scipys_slerp(seed):
    q, times = keys_and_times(7, seed)
    t = np.concatenate([np.linspace(times[0], times[-1], 201), times])
    ours = qt.piecewise_slerp(q, t, times=times)
    theirs = Slerp(times, Rotation.from_quat(q, scalar_first=True))(t).as_quat(scalar_first=True)
    assert np.max(up_to_sign(ours, theirs)) < 1e-14
    assert np.max(up_to_sign(qt.piecewise_slerp(q, times, times=times), qt.normalize(q))) < 1e-15


@pytest.mark.parametrize("seed", range(4))
def test_squad_at_knot_times_agrees_with_numpy_quaternion(seed):
    quaternion = pytest.importorskip("quaternion")
    q, times = keys_and_times(6, seed)
    aligned, _ = qt.squad_controls(q)
    t = np.linspace(times[0], times[-1], 157)
    ours = qt.squad(q, t, times=times)
    theirs = quaternion.squad(quaternion.as_quat_array(aligned), times, t)
    theirs = quaternion.as_float_array(theirs)
    # numpy-quaternion's slerps take the short path, so on a segment whose two controls have
    # a negative dot product its inner slerp turns the other way (and its curve is not C1
    # there); elsewhere the two agree to rounding
    leave, reach = _controls(aligned, times)
    same_side = np.einsum("ij,ij->i", leave, reach) > 0.0
    segment = np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2)
    compared = same_side[segment]
    assert compared.sum() > 50
    assert np.max(up_to_sign(ours[compared], theirs[compared])) < 1e-13
    # and at unit spacing, with the default times (the same proviso)
    t = np.linspace(0.0, 5.0, 101)
    theirs = quaternion.as_float_array(quaternion.squad(quaternion.as_quat_array(aligned),
                                                        np.arange(6.0), t))
    leave, reach = _controls(aligned, None)
    compared = (np.einsum("ij,ij->i", leave, reach) > 0.0)[np.minimum(t.astype(int), 4)]
    assert compared.sum() > 30
    assert np.max(up_to_sign(qt.squad(q, t)[compared], theirs[compared])) < 1e-13


def test_unit_spacing_is_the_default():
    q, _ = keys_and_times(5, 9)
    t = np.linspace(0.0, 4.0, 41)
    unit = np.arange(5.0)
    np.testing.assert_allclose(qt.squad(q, t, times=unit), qt.squad(q, t), rtol=0, atol=1e-16)
    np.testing.assert_array_equal(qt.piecewise_slerp(q, t, times=unit), qt.piecewise_slerp(q, t))
    # shifting and scaling all times together only re-labels t
    np.testing.assert_allclose(qt.squad(q, 3.0 * t - 2.0, times=3.0 * unit - 2.0),
                               qt.squad(q, t), rtol=0, atol=1e-15)


def test_squad_at_uneven_times_has_a_continuous_rate_and_passes_the_keys():
    q, times = keys_and_times(5, 3)
    aligned, _ = qt.squad_controls(q)
    np.testing.assert_allclose(qt.squad(q, times, times=times), aligned, rtol=0, atol=1e-15)
    for h in (1e-4, 1e-5):
        jumps, corners = [], []
        for key in times[1:-1]:
            for curve, out in ((qt.squad, jumps), (qt.piecewise_slerp, corners)):
                r = curve(q, np.array([key - h, key, key + h]), times=times)
                left, right = (r[1] - r[0]) / h, (r[2] - r[1]) / h
                out.append(np.linalg.norm(right - left))
        assert max(jumps) < 50 * h  # C1 in time: a difference of O(h)
        assert min(corners) > 1e-3
    # with the unit-spacing controls at these uneven times the rate would jump
    naive = []
    for k, key in enumerate(times[1:-1], start=1):
        local = lambda x: qt.squad(q, x)  # noqa: E731  (keys at 0, 1, 2, ...)
        # the same curve re-timed segment by segment: the slope ratio is the duration ratio
        left = (local(k) - local(k - 1e-5)) / 1e-5 / (times[k] - times[k - 1])
        right = (local(k + 1e-5) - local(k)) / 1e-5 / (times[k + 1] - times[k])
        naive.append(np.linalg.norm(right - left))
    assert max(naive) > 1e-2


@pytest.mark.parametrize("call", [qt.squad, qt.piecewise_slerp])
@pytest.mark.parametrize("times, t, message", [
    ([0.0, 1.0], 0.5, r"^times must have shape \(3,\), one time a key, got shape \(2,\)$"),
    ([0.0, 1.0, 1.0], 0.5, r"^times must be strictly increasing$"),
    ([0.0, 2.0, 1.0], 0.5, r"^times must be strictly increasing$"),
    ([0.0, 1.0, np.inf], 0.5, r"^times contains NaN or infinity( \(first at .+\))?$"),
    ([0.0, 1.0, 2.5], 2.6, r"^t must lie in \[times\[0\], times\[-1\]\] = \[0, 2\.5\]$"),
    ([-1.0, 1.0, 2.5], -1.5, r"^t must lie in \[times\[0\], times\[-1\]\] = \[-1, 2\.5\]$"),
])
def test_knot_times_refuse_bad_input(call, times, t, message):
    keys = qt.random(3, rng=RNG)
    with pytest.raises(ValueError, match=message):
        call(keys, t, times=times)


def test_knot_times_never_modify_inputs():
    q, times = keys_and_times(4, 1)
    t = np.linspace(times[0], times[-1], 9)
    before = q.copy(), times.copy(), t.copy()
    qt.squad(q, t, times=times), qt.piecewise_slerp(q, t, times=times)
    for x, y in zip((q, times, t), before):
        np.testing.assert_array_equal(x, y)


def test_body_rates_beyond_float64_are_refused():
    # A tiny dt once gave infinite rates silently (and an overflow RuntimeWarning).
    q = qt.from_axis_angle([0.0, 0.0, 1.0], [0.0, 0.1, 0.2])
    with pytest.raises(ValueError, match="^the body rate overflows float64$"):
        qt.body_rates(q, 1e-320)
    assert np.isfinite(qt.body_rates(q, 1e-300)).all()
