"""rotors.quaternion against numpy-quaternion, scipy's Rotation and mpmath."""

import math

import mpmath
import numpy as np
import pytest
import quaternion as npq
from hypothesis import example, given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation

from rotors import _blocks
from rotors import quaternion as qt
from rotors.quaternion import _algebra

from .. import oracles

quats = arrays(np.float64, 4, elements=st.floats(-10, 10, allow_nan=False)).filter(
    lambda q: np.linalg.norm(q) > 1e-3
)
vec3 = arrays(np.float64, 3, elements=st.floats(-10, 10, allow_nan=False))
axes = vec3.filter(lambda a: np.linalg.norm(a) > 1e-3)
rng = np.random.default_rng(2018)
E = np.eye(4)
ONE, I, J, K = E


def scipy_rotation(q):
    return Rotation.from_quat(q, scalar_first=True)


# --- algebra ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "a, b, product",
    [(I, I, -ONE), (J, J, -ONE), (K, K, -ONE), (I, J, K), (J, K, I), (K, I, J), (J, I, -K), (K, J, -I), (I, K, -J)],
)
def test_hamiltons_multiplication_table(a, b, product):
    np.testing.assert_array_equal(qt.mul(a, b), product)


def test_ijk_is_minus_one():
    np.testing.assert_array_equal(qt.mul(qt.mul(I, J), K), -ONE)


@pytest.mark.parametrize("n", [1, 2, 7, _blocks.BLOCK_ROWS - 1, _blocks.BLOCK_ROWS, _blocks.BLOCK_ROWS + 1, 20000])
def test_mul_matches_numpy_quaternion_for_every_batch_size(n):
    p, q = rng.normal(size=(n, 4)), rng.normal(size=(n, 4))
    ref = npq.as_float_array(npq.as_quat_array(p) * npq.as_quat_array(q))
    np.testing.assert_allclose(qt.mul(p, q), ref, rtol=1e-14, atol=1e-14)


@given(quats)
def test_one_quaternion_on_many_vectors_is_the_sandwich_within_4_ulp(q):
    v = np.random.default_rng(7).uniform(-10, 10, size=(40, 3))
    out = qt.rotate(q, v)  # the matrix path
    for row, vec in zip(out, v):
        assert oracles.ulp_error(row, oracles.sandwich(q, vec), math.hypot(*vec)) <= 4


@given(quats, quats)
def test_mul_matches_the_mpmath_table_to_rounding(p, q):
    ref = oracles.hamilton(p, q)
    scale = np.linalg.norm(p) * np.linalg.norm(q)
    assert oracles.ulp_error(qt.mul(p, q), ref, scale) <= 4


@given(quats, quats, quats)
def test_mul_is_associative_and_norm_is_multiplicative(p, q, r):
    scale = np.linalg.norm(p) * np.linalg.norm(q) * np.linalg.norm(r)
    np.testing.assert_allclose(qt.mul(qt.mul(p, q), r), qt.mul(p, qt.mul(q, r)), atol=1e-13 * scale)
    assert qt.norm(qt.mul(p, q)) == pytest.approx(qt.norm(p) * qt.norm(q), rel=1e-13)


def test_mul_is_not_commutative():
    assert not np.allclose(qt.mul(I, J), qt.mul(J, I))


@given(quats)
def test_conj_inverse_normalize(q):
    np.testing.assert_allclose(qt.mul(q, qt.inverse(q)), ONE, atol=1e-14)
    np.testing.assert_allclose(qt.mul(qt.inverse(q), q), ONE, atol=1e-14)
    u = qt.normalize(q)
    assert qt.norm(u) == pytest.approx(1.0, abs=4e-16)
    np.testing.assert_allclose(qt.inverse(u), qt.conj(u), atol=1e-15)
    np.testing.assert_allclose(qt.conj(qt.mul(q, u)), qt.mul(qt.conj(u), qt.conj(q)), atol=1e-13 * qt.norm(q))


def test_pure():
    np.testing.assert_array_equal(qt.pure([[1, 2, 3], [4, 5, 6]]), [[0, 1, 2, 3], [0, 4, 5, 6]])


# --- rotation --------------------------------------------------------------------------------


@pytest.mark.parametrize("n", [1, 3, _blocks.BLOCK_ROWS + 1])
def test_rotate_matches_scipy_paired(n):
    q, v = rng.normal(size=(n, 4)), rng.normal(size=(n, 3))
    np.testing.assert_allclose(qt.rotate(q, v), scipy_rotation(q).apply(v), atol=1e-13)


def test_rotate_one_quaternion_many_vectors_matches_scipy():
    q, v = rng.normal(size=4), rng.normal(size=(5, 7, 3))
    out = qt.rotate(q, v)
    assert out.shape == (5, 7, 3)
    np.testing.assert_allclose(out, scipy_rotation(q).apply(v.reshape(-1, 3)).reshape(5, 7, 3), atol=1e-13)
    np.testing.assert_allclose(out, qt.rotate(np.broadcast_to(q, (5, 7, 4)), v), atol=1e-14)


@given(quats, vec3)
@example(q=np.array([1.0, 0.0, 1.0, 1.0]), v=np.full(3, 8.3e-170))  # tiny vectors do not underflow
@example(q=np.array([1.0, 1e-9, 0.0, 0.0]), v=np.array([0.0, 1.0, 1.0]))  # a tiny angle
@example(q=np.array([1e-12, 1.0, 1.0, 0.0]), v=np.array([1.0, 0.0, 2.0]))  # nearly a half-turn
def test_rotate_is_the_sandwich_within_4_ulp(q, v):
    ref = oracles.sandwich(q, v)
    scale = math.hypot(*v)  # no underflow for tiny vectors, unlike np.linalg.norm
    assert oracles.ulp_error(qt.rotate(q, v), ref, scale) <= 4


@given(quats, vec3)
def test_q_and_minus_q_are_the_same_rotation(q, v):
    np.testing.assert_allclose(qt.rotate(q, v), qt.rotate(-q, v), atol=1e-13 * (1 + np.linalg.norm(v)))
    np.testing.assert_allclose(qt.to_matrix(q), qt.to_matrix(-q), atol=1e-14)


@given(quats, quats, vec3)
def test_composition_order_p_after_q(p, q, v):
    both = qt.rotate(qt.mul(p, q), v)
    np.testing.assert_allclose(both, qt.rotate(p, qt.rotate(q, v)), atol=1e-12 * (1 + np.linalg.norm(v)))


@pytest.mark.parametrize("n", [1, 5, _blocks.BLOCK_ROWS + 3])
def test_to_matrix_matches_scipy_and_is_a_rotation(n):
    q = rng.normal(size=(n, 4))
    R = qt.to_matrix(q)
    np.testing.assert_allclose(R, scipy_rotation(q).as_matrix(), atol=1e-14)
    np.testing.assert_allclose(R @ np.swapaxes(R, -1, -2), np.broadcast_to(np.eye(3), R.shape), atol=1e-14)
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-14)


def test_to_matrix_acts_like_rotate():
    q, v = rng.normal(size=(10, 4)), rng.normal(size=(10, 3))
    np.testing.assert_allclose(np.einsum("nij,nj->ni", qt.to_matrix(q), v), qt.rotate(q, v), atol=1e-13)


# --- axis and angle --------------------------------------------------------------------------


@given(axes, st.floats(-3 * np.pi, 3 * np.pi, allow_nan=False))
def test_from_axis_angle_matches_scipy_up_to_sign_and_is_canonical(axis, angle):
    q = qt.from_axis_angle(axis, angle)
    ref = Rotation.from_rotvec(axis / np.linalg.norm(axis) * angle)
    ref_q = ref.as_quat(canonical=True, scalar_first=True)
    assert q[0] >= 0.0
    assert min(np.abs(q - ref_q).max(), np.abs(q + ref_q).max()) <= 1e-14
    if q[0] > 1e-12:
        np.testing.assert_allclose(q, ref_q, atol=1e-14)


def test_canonical_sign_rules():
    np.testing.assert_array_equal(qt.canonical([[-1, 2, 0, 0], [0, -1, 2, 0], [0, 0, 0, -3]]),
                                  [[1, -2, 0, 0], [0, 1, -2, 0], [0, 0, 0, 3]])
    np.testing.assert_array_equal(qt.canonical([0.0, 0, 0, 0]), [0, 0, 0, 0])


@pytest.mark.parametrize("angle", [1e-12, 1e-9, 1e-6, 1e-3, 0.5, 2.0, np.pi - 1e-6, np.pi - 1e-12, np.pi])
def test_to_axis_angle_is_exact_from_tiny_angles_to_half_turns(angle):
    axis = np.array([2.0, -1.0, 0.5]) / np.linalg.norm([2.0, -1.0, 0.5])
    q = qt.from_axis_angle(axis, angle)
    got_axis, got_angle = qt.to_axis_angle(q)
    s, u = mpmath.mpf(float(q[0])), [mpmath.mpf(float(c)) for c in q[1:]]
    ref = 2 * mpmath.atan2(mpmath.sqrt(sum(c * c for c in u)), abs(s))  # the angle of the stored q
    assert abs(got_angle - float(ref)) <= 2 * np.spacing(float(ref))
    assert abs(got_angle - angle) <= 4 * np.spacing(angle)
    np.testing.assert_allclose(got_axis, axis, atol=1e-15)


@given(quats)
def test_to_axis_angle_round_trip_and_q_minus_q(q):
    axis, angle = qt.to_axis_angle(q)
    assert 0.0 <= angle <= np.pi
    axis2, angle2 = qt.to_axis_angle(-q)
    assert angle2 == angle
    np.testing.assert_array_equal(axis2, axis)
    back = qt.from_axis_angle(axis, angle)
    np.testing.assert_allclose(qt.to_matrix(back), qt.to_matrix(q), atol=1e-13)


@pytest.mark.parametrize("angle", [np.pi - 1e-6, np.pi - 1e-12, np.pi])
def test_near_half_turns_q_and_minus_q_give_the_same_axis_and_angle(angle):
    axis = np.array([0.6, -0.8, 0.0])
    q = qt.from_axis_angle(axis, angle)
    for sign in (1.0, -1.0):
        got_axis, got_angle = qt.to_axis_angle(sign * q)
        assert abs(got_angle - angle) <= 4 * np.spacing(np.pi)
        np.testing.assert_allclose(got_axis, axis, atol=1e-15)
    assert not np.signbit(qt.to_axis_angle([0.0, 0.0, -1.0, 0.0])[0]).any()


def test_identity_axis_is_x_by_convention():
    axis, angle = qt.to_axis_angle([2.0, 0.0, 0.0, 0.0])
    np.testing.assert_array_equal(axis, [1.0, 0.0, 0.0])
    assert angle == 0.0


# --- shapes, mutation, bad input -------------------------------------------------------------


def test_broadcasting_is_elementwise_not_outer():
    p = rng.normal(size=(3, 1, 4))
    q = rng.normal(size=(1, 5, 4))
    out = qt.mul(p, q)
    assert out.shape == (3, 5, 4)
    np.testing.assert_allclose(out[2, 4], qt.mul(p[2, 0], q[0, 4]), atol=1e-14)
    assert qt.rotate(rng.normal(size=(6, 4)), rng.normal(size=(6, 3))).shape == (6, 3)
    assert qt.from_axis_angle([0, 0, 1.0], np.zeros((2, 3))).shape == (2, 3, 4)
    axis, angle = qt.to_axis_angle(np.ones((2, 3, 4)))
    assert axis.shape == (2, 3, 3) and angle.shape == (2, 3)


def test_inputs_are_never_modified():
    p, q, v = rng.normal(size=(9000, 4)), rng.normal(size=(9000, 4)), rng.normal(size=(9000, 3))
    copies = p.copy(), q.copy(), v.copy()
    for f in (qt.conj, qt.norm, qt.normalize, qt.inverse, qt.to_matrix, qt.to_axis_angle, qt.canonical):
        f(q)
    qt.mul(p, q)
    qt.rotate(q, v)
    qt.rotate(q[0], v)
    qt.pure(v)
    qt.from_axis_angle(v, p[:, 0])
    for before, after in zip(copies, (p, q, v)):
        np.testing.assert_array_equal(before, after)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: qt.normalize([0, 0, 0, 0]), "zero quaternion"),
        (lambda: qt.inverse([[1, 0, 0, 0], [0, 0, 0, 0]]), "zero quaternion"),
        (lambda: qt.rotate([0, 0, 0, 0], [1, 2, 3]), "zero quaternion"),
        (lambda: qt.rotate(np.zeros((2, 4)), np.ones((2, 3))), "zero quaternion"),
        (lambda: qt.rotate([0, 0, 0, 0], np.ones((5, 3))), "zero quaternion"),
        (lambda: qt.to_matrix([[1, 0, 0, 0]] * 3 + [[0, 0, 0, 0]]), "zero quaternion"),
        (lambda: qt.to_axis_angle([0, 0, 0, 0]), "zero quaternion"),
        (lambda: qt.mul([1, 0, 0], [1, 0, 0, 0]), r"p must have shape \(\.\.\., 4\)"),
        (lambda: qt.mul([1, 0, 0, np.nan], [1, 0, 0, 0]), "NaN"),
        (lambda: qt.mul(np.ones((2, 4)), np.ones((3, 4))), "do not broadcast"),
        (lambda: qt.rotate([1, 0, 0, 0], [np.inf, 0, 0]), "NaN"),
        (lambda: qt.rotate([1, 0, 0, 0], [1, 0]), r"shape \(\.\.\., 3\)"),
        (lambda: qt.rotate(np.ones((2, 4)), np.ones((3, 3))), "do not broadcast"),
        (lambda: qt.from_axis_angle([0, 0, 0], 1.0), "zero vector"),
        (lambda: qt.from_axis_angle([0, 0, 1], np.nan), "NaN"),
        (lambda: qt.conj(5.0), r"shape \(\.\.\., 4\)"),
        (lambda: qt.rotate([0.92, 0, 0, 0.38], [1.7e308, 1.7e308, 0]), "overflows"),
        (lambda: qt.rotate([[0.92, 0, 0, 0.38]] * 2, [[1.7e308, 1.7e308, 0]] * 2), "overflow"),
        (lambda: qt.mul([1e200, 0, 0, 0], [1e200, 0, 0, 0]), "overflow"),
        (lambda: qt.rotate([1, 0, 0, 0], ["1", "2", "3"]), "real numbers"),
    ],
)
def test_bad_input_raises_value_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()


# --- extreme magnitudes: a rotation does not depend on |q| -----------------------------------

SCALES = [1e-300, 1e-200, 1e-160, 1e-20, 1e20, 1e160, 1e200, 1e300]


@pytest.mark.parametrize("scale", SCALES)
def test_scale_of_q_changes_no_rotation(scale):
    q = np.array([0.3, -0.5, 0.7, 0.4])
    v = np.random.default_rng(3).normal(size=(3, 3))
    # each result is within 4 ulp of the exact rotation, so two may differ by 8 ulp of |v|
    tol = 8 * np.finfo(float).eps * np.linalg.norm(v, axis=-1, keepdims=True)
    assert np.all(np.abs(qt.rotate(scale * q, v) - qt.rotate(q, v)) <= tol)
    assert np.all(np.abs(qt.rotate(scale * q, v[0]) - qt.rotate(q, v[0])) <= tol[0])
    np.testing.assert_allclose(qt.to_matrix(scale * q), qt.to_matrix(q), rtol=0, atol=1e-15)
    np.testing.assert_allclose(qt.normalize(scale * q), qt.normalize(q), rtol=1e-15)
    axis, angle = qt.to_axis_angle(scale * q)
    ref_axis, ref_angle = qt.to_axis_angle(q)
    np.testing.assert_allclose(axis, ref_axis, rtol=1e-15)
    assert angle == pytest.approx(ref_angle, rel=1e-15)


@pytest.mark.parametrize("scale", SCALES)
def test_norm_and_inverse_do_not_overflow_or_underflow(scale):
    q = scale * np.array([1.0, 1.0, 0.0, 0.0])
    assert qt.norm(q) == pytest.approx(np.sqrt(2.0) * scale, rel=1e-15)
    np.testing.assert_allclose(qt.inverse(q), np.array([1.0, -1.0, 0, 0]) / (2 * scale), rtol=1e-15)


@pytest.mark.parametrize("scale", SCALES)
def test_huge_and_tiny_axes_are_normalised(scale):
    np.testing.assert_allclose(qt.from_axis_angle([scale, scale, 0.0], np.pi / 2),
                               qt.from_axis_angle([1.0, 1.0, 0.0], np.pi / 2), rtol=1e-15)


def test_tiny_angles_below_the_squaring_underflow():
    axis, angle = qt.to_axis_angle([1.0, 0.0, 1e-170, 0.0])
    assert angle == pytest.approx(2e-170, rel=1e-15)
    np.testing.assert_array_equal(axis, [0.0, 1.0, 0.0])


@given(axes, st.floats(-10, 10, allow_nan=False))
def test_from_axis_angle_is_a_unit_quaternion(axis, angle):
    assert qt.norm(qt.from_axis_angle(axis, angle)) == pytest.approx(1.0, abs=4e-16)


@pytest.mark.parametrize("q_scale", [1e-200, 1e-30, 1.0, 1e30, 1e200])
@pytest.mark.parametrize("v_scale", [1e-300, 1e-250, 1.0, 1e250, 1e307])
def test_extreme_vectors_and_quaternions_together(q_scale, v_scale):
    q = np.array([0.5, 0.5, 0.5, 0.5])  # a third of a turn about (1, 1, 1): x -> y -> z -> x
    v = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.5]]) * v_scale
    expected = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.5, 0.0, 0.0]]) * v_scale
    for out in (qt.rotate(q_scale * q, v),                       # one q, many v: the matrix path
                qt.rotate(np.tile(q_scale * q, (3, 1)), v),      # paired rows
                np.array([qt.rotate(q_scale * q, row) for row in v])):  # one pair at a time
        np.testing.assert_allclose(out, expected, rtol=0, atol=1e-15 * v_scale)


def test_a_batch_mixing_scales_rescales_only_what_it_must():
    q = np.array([[1.0, 0, 0, 1.0], [1e-200, 0, 0, 1e-200], [1e200, 0, 0, 1e200], [3.0, 0, 0, 3.0]])
    v = np.array([[1.0, 0, 0], [1e-300, 0, 0], [1e300, 0, 0], [2.0, 0, 0]])
    np.testing.assert_allclose(qt.rotate(q, v), [[0, 1, 0], [0, 1e-300, 0], [0, 1e300, 0], [0, 2, 0]], atol=1e-15)
    with pytest.raises(ValueError, match="zero quaternion"):
        qt.rotate(np.vstack([q, np.zeros(4)]), np.vstack([v, np.ones(3)]))
    with pytest.raises(ValueError, match="v contains NaN"):
        qt.rotate(q, np.vstack([v[:3], [np.nan, 0, 0]]))


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: qt.rotate([0.92, 0, 0, 0.38], [[1.7e308, 1.7e308, 0]] * 2), "overflows"),
        (lambda: qt.inverse([1e-310, 0, 0, 0]), "overflows"),
        (lambda: qt.norm([1e308] * 4), "overflows"),
        (lambda: qt.rotate([np.nan, 0, 0, 1], np.ones((4, 3))), "q contains NaN"),
        (lambda: qt.to_matrix([[1, 0, 0, 0], [np.inf, 0, 0, 0]]), "q contains NaN"),
        (lambda: qt.mul([1, 0, 0, 0], [[1, 0, 0, 0], [0, np.nan, 0, 0]]), "q contains NaN"),
    ],
)
def test_results_beyond_float64_and_bad_entries_are_named(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_a_vector_near_the_float_limit_rotates_when_its_image_fits():
    np.testing.assert_allclose(qt.rotate([0.9] * 4, [1e308, 0, 0]), [0, 1e308, 0], rtol=1e-15, atol=1e293)
    np.testing.assert_allclose(qt.rotate([0.9] * 4, [[1e308, 0, 0]] * 2), [[0, 1e308, 0]] * 2, rtol=1e-15, atol=1e293)


def test_one_element_and_a_batch_give_the_same_bits():
    q, p, v = rng.normal(size=(500, 4)), rng.normal(size=(500, 4)), rng.normal(size=(500, 3))
    batch_mul, batch_rot, batch_mat = qt.mul(p, q), qt.rotate(q, v), qt.to_matrix(q)
    for i in range(0, 500, 7):
        np.testing.assert_array_equal(qt.mul(p[i], q[i]), batch_mul[i])
        np.testing.assert_array_equal(qt.rotate(q[i], v[i]), batch_rot[i])
        np.testing.assert_array_equal(qt.to_matrix(q[i]), batch_mat[i])


# --- the batch kernels and the blocked one-rotation product ----------------------------------

KERNEL_SIZES = [2, 3, _blocks.BLOCK_ROWS, _blocks.BLOCK_ROWS + 1, 2 * _blocks.BLOCK_ROWS + 5]


def awkward_rows(n, width):
    """Random rows with zeros, negative zeros, ties and tiny and large entries mixed in."""
    rows = rng.normal(size=(n, width))
    rows[::5, 0] = 0.0
    rows[1::7, -1] = -0.0
    rows[2::11] = -0.75  # all components equal
    rows[3::13] *= 1e-5  # |q|^2 below the safe range: the formula gives inf or NaN, to be redone
    rows[4::17] *= 1e5
    rows[6::19] = 0.0  # a zero quaternion (or vector)
    rows[8::23, 1] = np.nan
    rows[9::29, 2] = -np.inf
    return rows


@pytest.mark.parametrize("n", KERNEL_SIZES)
def test_the_matrix_kernel_is_its_formula_bit_for_bit(n):
    """The out= kernel of a batch of matrices makes the operations of the formula, in its order,
    and gives the same inf and NaN where the formula does (the rows that are then looked at again)."""
    q = awkward_rows(n, 4)
    out, finite = _algebra._kernel_rows(_algebra._matrix_into, 9, [q])
    expected, expected_finite = _blocks.apply(_algebra._matrix, 9, [q])
    np.testing.assert_array_equal(out, expected)
    assert finite == expected_finite == bool(np.isfinite(expected).all())
    largest = np.abs(q).max(axis=1)  # |q|^2 in the safe range, every entry finite:
    good = (0.1 < largest) & (largest < 100.0) & np.isfinite(q).all(axis=1)
    out, finite = _algebra._kernel_rows(_algebra._matrix_into, 9, [q[good]])
    np.testing.assert_array_equal(out, _blocks.apply(_algebra._matrix, 9, [q[good]])[0])
    assert finite
    v = awkward_rows(n, 3)[good]
    assert qt.rotate(q[good], v).flags.c_contiguous and qt.to_matrix(q[good]).flags.c_contiguous


def variants(arr):
    """Inputs of every kind: strided, Fortran-ordered, read-only, float32, int and list (the
    reference is each one converted to a fresh float64 array; int rows are never zero)."""
    strided = np.repeat(arr, 2, axis=0)[::2]
    fortran = np.asfortranarray(arr)
    frozen = arr.copy()
    frozen.setflags(write=False)
    return {"strided": strided, "fortran": fortran, "read-only": frozen,
            "float32": arr.astype(np.float32), "int": np.rint(arr * 4 + np.copysign(1.0, arr)).astype(np.int64),
            "list": arr.tolist()}


@pytest.mark.parametrize("n", [2, _blocks.BLOCK_ROWS + 1])
def test_every_kind_of_input_gives_the_answer_of_a_fresh_float64_array(n):
    q, v = rng.normal(size=(n, 4)), rng.normal(size=(n, 3))
    many = rng.normal(size=(_algebra._PRODUCT_COLUMNS + 3, 3))
    kinds = variants(q), variants(v), variants(many)
    for name in kinds[0]:
        qq, vv, mm = (kind[name] for kind in kinds)
        fresh_q, fresh_v, fresh_m = (np.array(x, dtype=np.float64) for x in (qq, vv, mm))
        np.testing.assert_array_equal(qt.rotate(qq, vv), qt.rotate(fresh_q, fresh_v), err_msg=name)
        np.testing.assert_array_equal(qt.to_matrix(qq), qt.to_matrix(fresh_q), err_msg=name)
        np.testing.assert_array_equal(qt.rotate(qq[0], mm), qt.rotate(fresh_q[0], fresh_m), err_msg=name)


def test_broadcast_batches_are_the_rows_one_by_one():
    q, v = rng.normal(size=(40, 1, 4)), rng.normal(size=(1, 300, 3))
    out = qt.rotate(q, v)
    assert out.shape == (40, 300, 3)
    for i, j in [(0, 0), (39, 299), (17, 123)]:
        np.testing.assert_array_equal(out[i, j], qt.rotate(q[i, 0], v[0, j]))
    one = qt.rotate(q[5, 0], v)  # one q, broadcast against every vector: the matrix path
    assert one.shape == (1, 300, 3)
    np.testing.assert_allclose(one[0], out[5], rtol=0, atol=1e-14)


def test_one_rotation_on_many_vectors_across_product_blocks():
    n = 2 * _algebra._PRODUCT_COLUMNS + 7
    q, v = rng.normal(size=4), rng.normal(size=(n, 3))
    out = qt.rotate(q, v)
    R = qt.to_matrix(q)
    for i in [0, _algebra._PRODUCT_COLUMNS - 1, _algebra._PRODUCT_COLUMNS, n - 1]:
        np.testing.assert_allclose(out[i], R @ v[i], rtol=0, atol=1e-15 * np.abs(v[i]).sum())
    np.testing.assert_allclose(out, scipy_rotation(q).apply(v), rtol=0, atol=1e-14)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("where", [0, 1, _algebra._PRODUCT_COLUMNS - 1, _algebra._PRODUCT_COLUMNS, 2 * _algebra._PRODUCT_COLUMNS + 6])
def test_a_bad_vector_anywhere_in_a_long_batch_is_named(bad, where):
    n = 2 * _algebra._PRODUCT_COLUMNS + 7
    q, v = rng.normal(size=4), rng.normal(size=(n, 3))
    for column in range(3):
        w = v.copy()
        w[where, column] = bad
        with pytest.raises(ValueError, match="v contains NaN"):
            qt.rotate(q, w)  # one q, many v
        with pytest.raises(ValueError, match="v contains NaN"):
            qt.rotate(np.broadcast_to(q, (n, 4)), w)  # paired rows


@pytest.mark.parametrize("where", [1, _blocks.BLOCK_ROWS, 2 * _blocks.BLOCK_ROWS + 4])
def test_a_bad_or_rescaled_quaternion_anywhere_in_a_long_batch(where):
    n = 2 * _blocks.BLOCK_ROWS + 5
    q, v = rng.normal(size=(n, 4)), rng.normal(size=(n, 3))
    for bad in (np.nan, np.inf):
        w = q.copy()
        w[where, 2] = bad
        for call in (lambda: qt.to_matrix(w), lambda: qt.rotate(w, v)):
            with pytest.raises(ValueError, match="q contains NaN"):
                call()
    w = q.copy()
    w[where] = 0.0
    with pytest.raises(ValueError, match="zero quaternion"):
        qt.to_matrix(w)
    for scale in (1e-200, 1e200):  # outside the safe range of |q|^2: rescaled rows, same rotation
        w = q.copy()
        w[where] *= scale
        np.testing.assert_allclose(qt.to_matrix(w), qt.to_matrix(q), rtol=0, atol=1e-15)
        np.testing.assert_allclose(qt.rotate(w, v), qt.rotate(q, v), rtol=0, atol=1e-14)


def test_an_overflow_in_a_later_product_block_is_named():
    v = rng.normal(size=(_algebra._PRODUCT_COLUMNS + 10, 3))
    v[_algebra._PRODUCT_COLUMNS + 3] = [1.7e308, 1.7e308, 0.0]
    with pytest.raises(ValueError, match="overflows"):
        qt.rotate([0.92, 0, 0, 0.38], v)


def test_read_only_and_shared_inputs_are_never_modified():
    n = _algebra._PRODUCT_COLUMNS + 3
    q, v = rng.normal(size=(n, 4)), rng.normal(size=(n, 3))
    copies = q.copy(), v.copy()
    for arr in (q, v):
        arr.setflags(write=False)
    qt.rotate(q, v), qt.rotate(q[0], v), qt.to_matrix(q), qt.rotate(q[:, None], v[None, :5])
    np.testing.assert_array_equal(q, copies[0])
    np.testing.assert_array_equal(v, copies[1])


# --- error messages, signed zeros, batches, and accuracy at every scale of q and v ------------------


batch_rng = np.random.default_rng(1843)


NAN_Q = [1.0, np.nan, 0.0, 0.0]


SHAPE4 = r"must have shape \(\.\.\., 4\), got shape "


SHAPE3 = r"must have shape \(\.\.\., 3\), got shape "


ZERO_Q = r"^q is the zero quaternion, which is not invertible and is no rotation$"


NOT_FINITE = r" contains NaN or infinity( \(first at .+\))?$"


@pytest.mark.parametrize(
    "call, message",
    [
        # mul
        (lambda: qt.mul([1, 0, 0], [1, 0, 0, 0]), rf"^p {SHAPE4}\(3,\)$"),
        (lambda: qt.mul([1, 0, 0, 0], [[1, 0, 0]]), rf"^q {SHAPE4}\(1, 3\)$"),
        (lambda: qt.mul("abcd", [1, 0, 0, 0]), r"^p must be real numbers, got 'abcd'$"),
        (lambda: qt.mul([1, 0, 0, 0], [1j, 0, 0, 0]), r"^q must be real numbers, got \[1j, 0, 0, 0\]$"),
        (lambda: qt.mul(NAN_Q, [1, 0, 0, 0]), "^p" + NOT_FINITE),
        (lambda: qt.mul([1, 0, 0, 0], NAN_Q), "^q" + NOT_FINITE),
        (lambda: qt.mul([[1, 0, 0, 0]] * 2, [[1, 0, 0, np.inf]] * 2), "^q" + NOT_FINITE),
        (lambda: qt.mul(np.ones((2, 4)), np.ones((3, 4))),
         r"^the leading shapes of p and q do not broadcast: \(2,\), \(3,\)$"),
        (lambda: qt.mul([1e200, 0, 0, 0], [1e200, 0, 0, 0]), "^the product overflows float64$"),
        (lambda: qt.mul([[1e200, 0, 0, 0]] * 3, [1e200, 0, 0, 0]), "^the product overflows float64$"),
        # conj, norm, normalize, inverse, pure, canonical
        (lambda: qt.conj(5.0), rf"^q {SHAPE4}\(\)$"),
        (lambda: qt.conj(NAN_Q), "^q" + NOT_FINITE),
        (lambda: qt.norm([1, 2, 3]), rf"^q {SHAPE4}\(3,\)$"),
        (lambda: qt.norm(NAN_Q), "^q" + NOT_FINITE),
        (lambda: qt.norm([1e308] * 4), "^the norm overflows float64$"),
        (lambda: qt.normalize([0, 0, 0, 0]), ZERO_Q),
        (lambda: qt.normalize(NAN_Q), "^q" + NOT_FINITE),
        (lambda: qt.normalize(np.ones(5)), rf"^q {SHAPE4}\(5,\)$"),
        (lambda: qt.inverse([[1, 0, 0, 0], [0, 0, 0, 0]]), ZERO_Q.replace('q is', r'q\[1\] is')),
        (lambda: qt.inverse(NAN_Q), "^q" + NOT_FINITE),
        (lambda: qt.inverse([1e-310, 0, 0, 0]), "^the inverse overflows float64$"),
        (lambda: qt.pure([1, 2, 3, 4]), rf"^v {SHAPE3}\(4,\)$"),
        (lambda: qt.pure([np.nan, 0, 0]), "^v" + NOT_FINITE),
        (lambda: qt.canonical([1, 0, 0]), rf"^q {SHAPE4}\(3,\)$"),
        (lambda: qt.canonical([np.inf, 0, 0, 0]), "^q" + NOT_FINITE),
        # rotate: paired rows, one pair, and one q on many vectors
        (lambda: qt.rotate([1, 0, 0], [1, 0, 0]), rf"^q {SHAPE4}\(3,\)$"),
        (lambda: qt.rotate([1, 0, 0], np.ones((3, 3))), rf"^q {SHAPE4}\(3,\)$"),
        (lambda: qt.rotate([1, 0, 0, 0], [1, 0]), rf"^v {SHAPE3}\(2,\)$"),
        (lambda: qt.rotate("q", [1, 0, 0]), r"^q must be real numbers, got 'q'$"),
        (lambda: qt.rotate([1, 0, 0, 0], ["1", "2", "3"]), r"^v must be real numbers, got \['1', '2', '3'\]$"),
        (lambda: qt.rotate(NAN_Q, [1, 0, 0]), "^q" + NOT_FINITE),
        (lambda: qt.rotate(NAN_Q, np.ones((4, 3))), "^q" + NOT_FINITE),
        (lambda: qt.rotate([[1, 0, 0, 0], NAN_Q], np.ones((2, 3))), "^q" + NOT_FINITE),
        (lambda: qt.rotate([1, 0, 0, 0], [0, np.nan, 0]), "^v" + NOT_FINITE),
        (lambda: qt.rotate([1, 0, 0, 0], [[0, np.nan, 0]] * 3), "^v" + NOT_FINITE),
        (lambda: qt.rotate([[1, 0, 0, 0]] * 2, [[1, 0, 0], [np.inf, 0, 0]]), "^v" + NOT_FINITE),
        (lambda: qt.rotate([0, 0, 0, 0], [1, 2, 3]), ZERO_Q),
        (lambda: qt.rotate([0, 0, 0, 0], np.ones((5, 3))), ZERO_Q),
        (lambda: qt.rotate(np.ones((2, 4)), np.ones((3, 3))),
         r"^the leading shapes of q and v do not broadcast: \(2,\), \(3,\)$"),
        (lambda: qt.rotate([0.92, 0, 0, 0.38], [1.7e308, 1.7e308, 0]), "^the result overflows float64$"),
        (lambda: qt.rotate([0.92, 0, 0, 0.38], [[1.7e308, 1.7e308, 0]] * 2), "^the result overflows float64$"),
        (lambda: qt.rotate([[0.92, 0, 0, 0.38]] * 2, [[1.7e308, 1.7e308, 0]] * 2), "^the result overflows float64$"),
        # to_matrix
        (lambda: qt.to_matrix([1, 0, 0]), rf"^q {SHAPE4}\(3,\)$"),
        (lambda: qt.to_matrix([[1, 0, 0, 0]] * 3 + [[0, 0, 0, 0]]), ZERO_Q.replace('q is', r'q\[3\] is')),
        (lambda: qt.to_matrix([0, 0, 0, 0]), ZERO_Q),
        (lambda: qt.to_matrix([np.nan, 0, 0, 0]), "^q" + NOT_FINITE),
        (lambda: qt.to_matrix([[1, 0, 0, 0], [np.inf, 0, 0, 0]]), "^q" + NOT_FINITE),
        # from_axis_angle, to_axis_angle
        (lambda: qt.from_axis_angle([0, 0, 0], 1.0), r"^axis is the zero vector, which defines no rotation axis$"),
        (lambda: qt.from_axis_angle([1, 0, 0, 0], 1.0), rf"^axis {SHAPE3}\(4,\)$"),
        (lambda: qt.from_axis_angle([np.nan, 0, 1], 1.0), "^axis" + NOT_FINITE),
        (lambda: qt.from_axis_angle([0, 0, 1], np.nan), "^angle" + NOT_FINITE),
        (lambda: qt.from_axis_angle([0, 0, 1], "1"), r"^angle must be real numbers, got '1'$"),
        (lambda: qt.from_axis_angle(np.ones((2, 3)), np.ones(3)),
         r"^the leading shapes of axis and angle do not broadcast: \(2,\), \(3,\)$"),
        (lambda: qt.to_axis_angle([0, 0, 0, 0]), ZERO_Q),
        (lambda: qt.to_axis_angle(NAN_Q), "^q" + NOT_FINITE),
        (lambda: qt.to_axis_angle([1, 0]), rf"^q {SHAPE4}\(2,\)$"),
    ],
)
def test_error_messages_name_the_argument_and_the_problem(call, message):
    with pytest.raises(ValueError, match=message):
        call()


SIGNED_ZEROS = np.array([[1.0, 0.0, -0.0, 2.0], [-0.0, 0.0, 0.0, -3.0], [0.5, -0.0, -0.0, -0.0],
                         [-2.0, 4.0, 0.0, -0.0]])


def negative_zeros(arr: np.ndarray) -> int:
    return int(np.count_nonzero((arr == 0) & np.signbit(arr)))


@pytest.mark.parametrize("f", [qt.conj, qt.inverse, qt.canonical], ids=["conj", "inverse", "canonical"])
def test_no_negative_zero_in_results(f):
    for q in (SIGNED_ZEROS, SIGNED_ZEROS[0], -SIGNED_ZEROS):
        assert negative_zeros(f(q)) == 0
    assert negative_zeros(qt.conj([0.0, 0.0, 0.0, 0.0])) == 0


def test_conj_and_inverse_values_with_signed_zeros():
    np.testing.assert_array_equal(qt.conj(SIGNED_ZEROS), SIGNED_ZEROS * [1, -1, -1, -1])
    norm2 = np.sum(SIGNED_ZEROS**2, axis=-1, keepdims=True)
    np.testing.assert_allclose(qt.inverse(SIGNED_ZEROS), SIGNED_ZEROS * [1, -1, -1, -1] / norm2, rtol=1e-15)


def test_empty_batches():
    e4, e3 = np.empty((0, 4)), np.empty((0, 3))
    assert qt.mul(e4, e4).shape == (0, 4)
    assert qt.mul([1.0, 0, 0, 0], e4).shape == (0, 4)
    for f in (qt.conj, qt.normalize, qt.inverse, qt.canonical):
        assert f(e4).shape == (0, 4)
    assert qt.norm(e4).shape == (0,)
    assert qt.pure(e3).shape == (0, 4)
    assert qt.rotate(e4, e3).shape == (0, 3)
    assert qt.rotate([1.0, 0, 0, 0], e3).shape == (0, 3)
    assert qt.rotate(e4, [1.0, 0, 0]).shape == (0, 3)
    assert qt.to_matrix(e4).shape == (0, 3, 3)
    assert qt.from_axis_angle(e3, np.empty(0)).shape == (0, 4)
    assert qt.from_axis_angle([0.0, 0, 1], np.empty((0, 2))).shape == (0, 2, 4)
    axis, angle = qt.to_axis_angle(e4)
    assert axis.shape == (0, 3) and angle.shape == (0,)


def test_every_function_works_on_batches():
    q = batch_rng.normal(size=(2, 3, 4))
    for f in (qt.conj, qt.normalize, qt.inverse, qt.canonical):
        out = f(q)
        assert out.shape == (2, 3, 4)
        for idx in np.ndindex(2, 3):
            np.testing.assert_array_equal(out[idx], f(q[idx]))
    norms = qt.norm(q)
    assert norms.shape == (2, 3)
    np.testing.assert_allclose(norms, np.linalg.norm(q, axis=-1), rtol=1e-15)
    np.testing.assert_array_equal(qt.pure(q[..., 1:]), np.concatenate([np.zeros((2, 3, 1)), q[..., 1:]], axis=-1))


def test_scalar_results_of_single_quaternions():
    assert isinstance(qt.norm([3.0, 0, 4.0, 0]), np.float64)
    assert qt.norm([3.0, 0, 4.0, 0]) == 5.0
    assert qt.conj([1.0, 2, 3, 4]).shape == (4,)
    axis, angle = qt.to_axis_angle([1.0, 1.0, 0, 0])
    assert isinstance(angle, np.float64) and angle == pytest.approx(np.pi / 2, rel=1e-15, abs=0)


def test_one_quaternion_on_many_vectors_is_its_matrix_applied():
    """A single q on a batch of vectors goes through its matrix, as documented: the same bits."""
    q = np.array([0.3, -0.5, 0.7, 0.4])
    v = batch_rng.normal(size=(7, 3))
    np.testing.assert_array_equal(qt.rotate(q, v), (qt.to_matrix(q) @ v.T).T)
    np.testing.assert_array_equal(qt.rotate(q[None, None], v), (qt.to_matrix(q) @ v.T).T[None])


def test_one_quaternion_on_huge_vectors_is_still_its_matrix_applied():
    """Every rotated component is finite although their sum overflows float64: still the matrix."""
    q = np.array([0.3, -0.5, 0.7, 0.4])
    v = np.array([[1.5e308, 1.2e308, 0.0], [-1.6e308, 0.5e308, 1.0e308], [1.7e308, 0.0, -1.1e308]]) / 1.2
    expected = (qt.to_matrix(q) @ v.T).T
    with np.errstate(over="ignore"):
        assert np.isfinite(expected).all() and not np.isfinite(np.abs(expected).sum())
    np.testing.assert_array_equal(qt.rotate(q, v), expected)


Q = np.array([0.3, -0.5, 0.7, 0.4])


V = np.array([[1.0, 2.0, -0.5], [-0.3, 0.2, 0.9], [2.5, -1.0, 0.25]])


@pytest.mark.parametrize("q_scale", [1e-8, 1e-5, 1e-3, 2.0**-8, 0.1, 10.0, 2.0**8, 1e3, 1e5, 1e8])
@pytest.mark.parametrize("v_scale", [1e-305, 1e-300, 1.0, 1e300, 1e305])
def test_rotate_is_the_sandwich_within_4_ulp_at_every_scale(q_scale, v_scale):
    q = q_scale * Q
    v = v_scale * V
    for out in (qt.rotate(q, v), qt.rotate(np.tile(q, (3, 1)), v), np.array([qt.rotate(q, row) for row in v])):
        for row, vec in zip(out, v):
            assert oracles.ulp_error(row, oracles.sandwich(q, vec), math.hypot(*vec)) <= 4


@pytest.mark.parametrize("scale", [1e-8, 1e-5, 1e-3, 2.0**-8, 2.0**8, 1e3, 1e5, 1e8])
def test_to_matrix_is_exact_at_every_scale(scale):
    q = scale * Q
    ref = np.array([oracles.to_float(oracles.sandwich(q, e)) for e in np.eye(3)]).T
    R = qt.to_matrix(q)
    np.testing.assert_allclose(R, ref, rtol=0, atol=4 * np.finfo(float).eps)
    np.testing.assert_allclose(qt.to_matrix(np.tile(q, (2, 1))), [ref, ref], rtol=0, atol=4 * np.finfo(float).eps)


@pytest.mark.parametrize("k", [-900, -500, -200, -64, -30, -9, -8, -7, -1, 0, 1, 7, 8, 9, 30, 64, 200, 500, 900])
def test_scaling_q_by_a_power_of_two_changes_no_bit(k):
    """A power of two scales every product exactly, so the rotation is bit for bit the same."""
    q = np.array([0.75, -0.5, 0.25, 0.125])  # largest component in [0.5, 1): a rescaled q is q itself
    v = V
    scaled = np.ldexp(q, k)
    np.testing.assert_array_equal(qt.rotate(scaled, v), qt.rotate(q, v))
    np.testing.assert_array_equal(qt.rotate(np.tile(scaled, (3, 1)), v), qt.rotate(np.tile(q, (3, 1)), v))
    np.testing.assert_array_equal(qt.rotate(scaled, v[0]), qt.rotate(q, v[0]))
    np.testing.assert_array_equal(qt.to_matrix(scaled), qt.to_matrix(q))


@pytest.mark.parametrize("v_scale", [1e-306, 1e-303, 1e-300])
def test_the_edge_of_the_safe_range_keeps_tiny_vectors_exact(v_scale):
    """|q|^2 exactly at the edges 2**-16 and 2**16 of the range the formulas run in unscaled."""
    v = v_scale * np.array([1.0 + 2.0**-40, -(1.0 + 2.0**-30), 1.0 - 2.0**-45])
    for q in ([2.0**-8, 0.0, 0.0, 0.0], [2.0**8, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 2.0**-8]):
        ref = oracles.sandwich(q, v)
        for out in (qt.rotate(q, v), qt.rotate([q, q], [v, v])[0], qt.rotate(q, [v, v])[0]):
            assert oracles.ulp_error(out, ref, math.hypot(*v)) <= 4, (q, out)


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
