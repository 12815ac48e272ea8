"""Bad input is refused case by case, inputs are never modified, and odd but valid input works."""

from __future__ import annotations

import math
import re
import warnings

import numpy as np
import pytest

import rotors
from rotors import _checks
from rotors import planar, rodrigues
from rotors import quaternion as qt

Q = [0.9, 0.1, -0.3, 0.3]
R = np.eye(3)

BAD = [
    # zero quaternion
    (lambda: qt.to_rotvec([0, 0, 0, 0]), "q is the zero quaternion"),
    (lambda: qt.log(np.zeros((3, 4))), r"q\[0\] is the zero quaternion"),
    (lambda: qt.to_euler([0.0, 0, 0, 0], "xyz"), "q is the zero quaternion"),
    (lambda: qt.slerp([0, 0, 0, 0], Q, 0.5), "q0 is the zero quaternion"),
    (lambda: qt.slerp(Q, [[1, 0, 0, 0], [0, 0, 0, 0]], 0.5), r"q1\[1\] is the zero quaternion"),
    (lambda: qt.angle_between([0, 0, 0, 0], Q), "p is the zero quaternion"),
    (lambda: qt.angle_between(Q, [0, 0, 0, 0]), "q is the zero quaternion"),
    # zero axis
    (lambda: qt.from_axis_angle([0.0, 0.0, 0.0], 0.5), "axis is the zero vector"),
    (lambda: qt.from_axis_angle([[1, 0, 0], [0, 0, 0]], [0.5, 0.5]), r"axis\[1\] is the zero vector"),
    # NaN and inf anywhere
    (lambda: qt.from_rotvec([0, np.nan, 0]), "r contains NaN"),
    (lambda: qt.to_rotvec([1, 0, np.inf, 0]), "q contains NaN"),
    (lambda: qt.from_matrix(np.where(np.eye(3) > 0, np.nan, 0.0)), "R contains NaN"),
    (lambda: qt.from_euler("xyz", [0, np.inf, 0]), "angles contains NaN"),
    (lambda: qt.to_euler([np.nan, 0, 0, 1], "xyz"), "q contains NaN"),
    (lambda: qt.exp([0, 0, -np.inf, 0]), "q contains NaN"),
    (lambda: qt.log([1, 0, np.nan, 0]), "q contains NaN"),
    (lambda: qt.slerp(Q, Q, np.nan), "t contains NaN"),
    (lambda: qt.slerp(Q, [np.inf, 0, 0, 0], 0.5), "q1 contains NaN"),
    (lambda: qt.angle_between([np.nan, 0, 0, 1], Q), "p contains NaN"),
    # wrong trailing shape
    (lambda: qt.from_rotvec([1.0, 2.0]), r"r must have shape \(\.\.\., 3\)"),
    (lambda: qt.from_rotvec(1.0), r"r must have shape \(\.\.\., 3\)"),
    (lambda: qt.to_rotvec([1.0, 0, 0]), r"q must have shape \(\.\.\., 4\)"),
    (lambda: qt.from_matrix(np.eye(4)), r"R must have shape \(\.\.\., 3, 3\)"),
    (lambda: qt.from_matrix(np.ones(9)), r"R must have shape \(\.\.\., 3, 3\)"),
    (lambda: qt.from_matrix(np.ones((3, 4))), r"R must have shape \(\.\.\., 3, 3\)"),
    (lambda: qt.to_euler([1.0, 0, 0], "xyz"), r"q must have shape \(\.\.\., 4\)"),
    (lambda: qt.exp([1.0, 0, 0, 0, 0]), r"q must have shape \(\.\.\., 4\)"),
    (lambda: qt.log(np.ones((4, 3))), r"q must have shape \(\.\.\., 4\)"),
    (lambda: qt.slerp([1.0, 0, 0], Q, 0.5), r"q0 must have shape \(\.\.\., 4\)"),
    (lambda: qt.angle_between(Q, [1.0]), r"q must have shape \(\.\.\., 4\)"),
    # angles of the wrong shape
    (lambda: qt.from_euler("xyz", [0.1, 0.2]), r"angles must have shape \(\.\.\., 3\)"),
    (lambda: qt.from_euler("xyz", 0.5), r"angles must have shape \(\.\.\., 3\)"),
    (lambda: qt.from_euler("xyz", np.zeros((3, 2))), r"angles must have shape \(\.\.\., 3\)"),
    # shapes that do not broadcast, t included
    (lambda: qt.slerp(np.ones((2, 4)), np.ones((3, 4)), 0.5), "leading shapes of q0 and q1 do not broadcast"),
    (lambda: qt.slerp(np.ones((3, 4)), np.ones((3, 4)), np.zeros(2)), "leading shapes of q0, q1 and t do not broadcast"),
    (lambda: qt.slerp(np.ones((2, 4)), Q, np.zeros((3, 1, 5))), "q0, q1 and t do not broadcast"),
    (lambda: qt.angle_between(np.ones((2, 4)), np.ones((5, 4))), "leading shapes of p and q do not broadcast"),
    # matrices that are no rotation
    (lambda: qt.from_matrix(np.diag([1.0, 1.0, -1.0])), r"det\(R\) <= 0"),
    (lambda: qt.from_matrix(-np.eye(3)), r"det\(R\) <= 0"),
    (lambda: qt.from_matrix([[0, 1, 0], [1, 0, 0], [0, 0, 1]]), r"det\(R\) <= 0"),
    (lambda: qt.from_matrix(np.zeros((3, 3))), "differs from the identity"),
    (lambda: qt.from_matrix(2 * np.eye(3)), "differs from the identity"),
    (lambda: qt.from_matrix(np.eye(3) + 1e-4), "differs from the identity"),
    (lambda: qt.from_matrix(np.stack([np.eye(3), 1.001 * np.eye(3)])), "differs from the identity"),
    # overflow of a finite input
    (lambda: qt.exp([710.0, 0, 0, 0]), "exp\\(q\\) overflows"),
    # booleans, strings, complex and object arrays
    (lambda: qt.from_rotvec([True, False, True]), "r must be real numbers"),
    (lambda: qt.to_rotvec(np.ones(4, dtype=bool)), "q must be real numbers"),
    (lambda: qt.from_matrix(np.eye(3, dtype=bool)), "R must be real numbers"),
    (lambda: qt.from_euler("xyz", [True, True, False]), "angles must be real numbers"),
    (lambda: qt.slerp(Q, Q, True), "t must be real numbers"),
    (lambda: qt.mul([True, False, False, False], Q), "p must be real numbers"),
    (lambda: qt.from_rotvec(["1", "2", "3"]), "r must be real numbers"),
    (lambda: qt.from_matrix([["1", "0", "0"]] * 3), "R must be real numbers"),
    (lambda: qt.slerp(Q, Q, "0.5"), "t must be real numbers"),
    (lambda: qt.log("1 0 0 0"), "q must be real numbers"),
    (lambda: qt.exp(np.array([1, 0, 0, 1j])), "q must be real numbers"),
    (lambda: qt.from_matrix(np.eye(3) * (1 + 0j)), "R must be real numbers"),
    (lambda: qt.from_euler("xyz", [0.1j, 0, 0]), "angles must be real numbers"),
    (lambda: qt.angle_between(np.array([1, 0, 0, 0], dtype=object), Q), "p must be real numbers"),
    (lambda: qt.to_euler(np.array([1, 0, 0, 0], dtype=object), "xyz"), "q must be real numbers"),
    (lambda: qt.from_rotvec(np.array([None, 1.0, 2.0])), "r must be real numbers"),
]


@pytest.mark.parametrize("call, message", BAD)
def test_bad_input_raises_a_value_error_that_names_it(call, message):
    with pytest.raises(ValueError, match=message):
        call()


@pytest.mark.parametrize("seq", ["XXY", "xxy", "xYz", "XyZ", "xyzx", "", "abc", "xyw", "XYY", "zzz",
                                 "x y", " xyz", 1, None, ["x", "y", "z"], b"xyz", "xx", "Xy"])
def test_malformed_euler_sequences_are_refused(seq):
    with pytest.raises(ValueError, match=r"seq must be one to three letters from 'xyz' .* got"):
        qt.from_euler(seq, [0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match=r"seq must be three letters"):
        qt.to_euler(Q, seq)


@pytest.mark.parametrize("seq", ["XY", "xy", "z", "Z"])
def test_short_sequences_are_for_from_euler_only(seq):
    with pytest.raises(ValueError, match=r"seq must be three letters"):
        qt.to_euler(Q, seq)


@pytest.mark.parametrize("seq", ["XYX", "xyx", "ZYZ", "xyz", "ZYX", "yzx", "YZY"])
def test_well_formed_sequences_are_accepted(seq):
    assert qt.from_euler(seq, [0.1, 0.2, 0.3]).shape == (4,)


def every_call():
    """One call of every new function on read-only inputs (a batch of 9000 crosses block sizes)."""
    rng = np.random.default_rng(3)
    q, p, r = rng.normal(size=(9000, 4)), rng.normal(size=(9000, 4)), rng.normal(size=(9000, 3))
    angles, t = rng.uniform(-1, 1, size=(9000, 3)), rng.uniform(0, 1, size=9000)
    mats = qt.to_matrix(q)
    for a in (q, p, r, angles, t, mats):
        a.setflags(write=False)
    calls = [
        lambda: qt.from_rotvec(r), lambda: qt.to_rotvec(q), lambda: qt.from_matrix(mats),
        lambda: qt.from_euler("zyx", angles), lambda: qt.to_euler(q, "ZXZ"), lambda: qt.exp(q),
        lambda: qt.log(q), lambda: qt.slerp(p, q, t), lambda: qt.slerp(p[0], q[0], t),
        lambda: qt.angle_between(p, q), lambda: qt.canonical(q), lambda: qt.normalize(q),
    ]
    return calls, (q, p, r, angles, t, mats)


def test_inputs_are_never_modified_even_read_only_ones():
    calls, inputs = every_call()
    copies = [a.copy() for a in inputs]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rotors.GimbalLockWarning)
        for call in calls:
            out = call()
            for arr in out if isinstance(out, tuple) else (out,):
                assert arr.flags.writeable  # results are new arrays, never views of the inputs
    for before, after in zip(copies, inputs):
        np.testing.assert_array_equal(before, after)


def test_integer_and_list_input_work():
    np.testing.assert_array_equal(qt.from_rotvec([0, 0, 0]), [1, 0, 0, 0])
    np.testing.assert_array_equal(qt.from_matrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]]), [1, 0, 0, 0])
    np.testing.assert_allclose(qt.to_rotvec([0, 0, 0, 1]), [0, 0, math.pi])
    np.testing.assert_array_equal(qt.to_euler([1, 2, 3, 4], "xyz"), qt.to_euler([1.0, 2.0, 3.0, 4.0], "xyz"))
    np.testing.assert_array_equal(qt.from_euler("XYZ", [0, 0, 0]), [1, 0, 0, 0])
    np.testing.assert_array_equal(qt.exp([0, 0, 0, 0]), [1, 0, 0, 0])
    np.testing.assert_array_equal(qt.log(np.array([1, 0, 0, 0], dtype=np.int8)), [0, 0, 0, 0])
    np.testing.assert_array_equal(qt.slerp([1, 0, 0, 0], [0, 1, 0, 0], 0), [1, 0, 0, 0])
    assert qt.angle_between([1, 0, 0, 0], [0, 0, 0, 1]) == math.pi
    assert qt.from_rotvec(np.arange(6).reshape(2, 3)).shape == (2, 4)


def test_float32_input_is_computed_and_returned_in_float64():
    """Documented in the module: float32 data gets the float64 accuracy bounds, not float32's."""
    q32 = np.array([0.9, 0.1, -0.3, 0.3], dtype=np.float32)
    for out in (qt.to_rotvec(q32), qt.log(q32), qt.exp(q32), qt.to_euler(q32, "xyz"),
                qt.from_rotvec(q32[1:]), qt.from_matrix(qt.to_matrix(q32).astype(np.float32)),
                qt.slerp(q32, q32, np.float32(0.5)), qt.from_euler("xyz", q32[1:])):
        assert out.dtype == np.float64
    np.testing.assert_array_equal(qt.to_rotvec(q32), qt.to_rotvec(q32.astype(np.float64)))


def test_empty_batches():
    assert qt.from_rotvec(np.zeros((0, 3))).shape == (0, 4)
    assert qt.to_rotvec(np.zeros((0, 4))).shape == (0, 3)
    assert qt.from_matrix(np.zeros((0, 3, 3))).shape == (0, 4)
    assert qt.to_euler(np.zeros((0, 4)), "xyz").shape == (0, 3)
    assert qt.from_euler("xyz", np.zeros((0, 3))).shape == (0, 4)
    assert qt.slerp(np.zeros((0, 4)), np.zeros((0, 4)), 0.5).shape == (0, 4)
    assert qt.angle_between(np.zeros((0, 4)), Q).shape == (0,)


# --- the shared checks, rotors._checks --------------------------------------------------------------


def message(text: str) -> str:
    return f"^{re.escape(text)}$"


@pytest.mark.parametrize(
    "call, text",
    [
        (lambda: _checks.numeric("abc", "alpha"), "alpha must be real numbers, got 'abc'"),
        (lambda: _checks.numeric(1j, "alpha"), "alpha must be real numbers, got 1j"),
        (lambda: _checks.numeric("abc", "alpha", dtype=np.complex128), "alpha must be numbers, got 'abc'"),
        (lambda: _checks.finite([1.0, np.nan], "beta"), "beta contains NaN or infinity (first at beta[1])"),
        (lambda: _checks.finite("x", "beta"), "beta must be real numbers, got 'x'"),
        (lambda: _checks.finite([np.inf], "beta", dtype=np.complex128), "beta contains NaN or infinity (first at beta[0])"),
        (lambda: _checks.trailing([1.0, 2.0], 3, "gamma"), "gamma must have shape (..., 3), got shape (2,)"),
        (lambda: _checks.trailing(2.0, 3, "gamma"), "gamma must have shape (..., 3), got shape ()"),
        (lambda: _checks.trailing([1.0, 2.0, np.nan], 3, "gamma"), "gamma contains NaN or infinity"),
        (lambda: _checks.quaternion([1.0, 2.0]), "q must have shape (..., 4), got shape (2,)"),
        (lambda: _checks.quaternion([1.0, 2.0], "rho"), "rho must have shape (..., 4), got shape (2,)"),
        (lambda: _checks.quaternion([np.nan] * 4), "q contains NaN or infinity"),
        (lambda: _checks.quaternion(["a"] * 4), "q must be real numbers, got ['a', 'a', 'a', 'a']"),
        (lambda: _checks.vector([1.0]), "v must have shape (..., 3), got shape (1,)"),
        (lambda: _checks.vector([1.0], "sigma"), "sigma must have shape (..., 3), got shape (1,)"),
        (lambda: _checks.vector([np.inf, 0.0, 0.0]), "v contains NaN or infinity"),
        (lambda: _checks.vector(["a"] * 3), "v must be real numbers, got ['a', 'a', 'a']"),
        (lambda: _checks.finite_result(np.array([np.inf]), "the thing"), "the thing overflows float64"),
        (lambda: _checks.nonzero_rows(np.zeros((2, 3)), "tau", "row"), "tau[0] is the zero row"),
        (lambda: _checks.nonzero_quaternion([0.0] * 4),
         "q is the zero quaternion, which is not invertible and is no rotation"),
        (lambda: _checks.nonzero_quaternion([0.0] * 4, "p"),
         "p is the zero quaternion, which is not invertible and is no rotation"),
        (lambda: _checks.nonzero_quaternion([1.0, 0.0, 0.0]), "q must have shape (..., 4), got shape (3,)"),
        (lambda: _checks.nonzero_quaternion([1.0, 0.0, 0.0], "p"), "p must have shape (..., 4), got shape (3,)"),
        (lambda: _checks.nonzero_quaternion([np.nan, 0.0, 0.0, 0.0], "p"), "p contains NaN or infinity"),
        (lambda: _checks.unit_axis([0.0, 0.0, 0.0]), "axis is the zero vector, which defines no rotation axis"),
        (lambda: _checks.unit_axis([0.0, 0.0, 0.0], "n"), "n is the zero vector, which defines no rotation axis"),
        (lambda: _checks.unit_axis([1.0, 0.0]), "axis must have shape (..., 3), got shape (2,)"),
        (lambda: _checks.unit_axis([1.0, 0.0], "n"), "n must have shape (..., 3), got shape (2,)"),
        (lambda: _checks.unit_axis([np.nan, 0.0, 1.0], "n"), "n contains NaN or infinity"),
        (lambda: _checks.batch_shape((2,), (3,), names="a and b"), "the leading shapes of a and b do not broadcast: (2,), (3,)"),
    ],
)
def test_messages_name_the_argument_and_the_problem(call, text):
    with pytest.raises(ValueError, match=message(text)):
        call()


def test_checks_return_the_input_converted_and_never_modify_it():
    x = np.array([[1, 2, 3]], dtype=np.int64)
    out = _checks.vector(x)
    assert out.dtype == np.float64 and out.shape == (1, 3)
    np.testing.assert_array_equal(out, x)
    y = np.array([1.0, 2.0, 3.0, 4.0])
    assert _checks.quaternion(y) is y  # already right: no copy
    assert _checks.finite(y, "y") is y
    nan = np.array([np.nan, 0.0, 0.0])
    assert _checks.vector(nan, check_finite=False) is nan  # checked later, through the result


def test_row_scaled_splits_rows_by_powers_of_two():
    arr = np.array([[3.0, -4.0, 0.0], [0.0, 0.0, 0.0], [1e-300, 0.0, 2e-300], [1e300, -1e299, 0.0]])
    mantissa, exponent = _checks.row_scaled(arr)
    np.testing.assert_array_equal(np.ldexp(mantissa, exponent[:, None]), arr)
    top = np.max(np.abs(mantissa), axis=-1)
    assert ((top >= 0.5) & (top < 1.0))[[0, 2, 3]].all()
    assert exponent[1] == 0 and not mantissa[1].any()
    assert mantissa.shape == arr.shape and exponent.shape == (4,)
    empty_m, empty_e = _checks.row_scaled(np.empty((0, 4)))
    assert empty_m.shape == (0, 4) and empty_e.shape == (0,)
    # one row (its own path, on Python numbers): the same split, the exponent of the same dtype
    for row, m, e in zip(arr, mantissa, exponent):
        one_m, one_e = _checks.row_scaled(row)
        np.testing.assert_array_equal(one_m, m)
        assert one_e == e and one_e.shape == () and one_e.dtype == exponent.dtype


@pytest.mark.parametrize("scale", [1e-300, 1e-160, 1.0, 1e160, 1e300])
def test_row_norm_has_no_overflow_or_underflow(scale):
    arr = scale * np.array([[3.0, 4.0, 0.0], [1.0, 1.0, 1.0]])
    np.testing.assert_allclose(_checks.row_norm(arr), scale * np.array([5.0, np.sqrt(3.0)]), rtol=1e-15)


def test_unit_rows_and_unit_axis():
    np.testing.assert_array_equal(_checks.unit_axis([0.0, 3.0, 4.0]), [0.0, 0.6, 0.8])
    np.testing.assert_allclose(_checks.unit_axis([[1e-300, 0.0, 0.0], [0.0, 5e300, 5e300]]),
                               [[1.0, 0.0, 0.0], [0.0, np.sqrt(0.5), np.sqrt(0.5)]], rtol=1e-15)


def test_batch_shape_broadcasts_leading_shapes():
    assert _checks.batch_shape((2, 1), (3,), (), names="x") == (2, 3)
    assert _checks.batch_shape((0,), (1,), names="x") == (0,)
    assert _checks.batch_shape((4, 2), names="x") == (4, 2)  # one shape: itself
    assert _checks.batch_shape((4, 2), (4, 2), names="x") == (4, 2)


def test_complex_numbers_stay_complex_where_asked_for():
    """planar's functions read z as complex128: 1 + 2j keeps its imaginary part, ints become complex."""
    for check in (_checks.numeric, _checks.finite):
        out = check([1 + 2j, 3], "z", dtype=np.complex128)
        assert out.dtype == np.complex128
        np.testing.assert_array_equal(out, [1 + 2j, 3 + 0j])
    with pytest.raises(ValueError, match=message("z must be real numbers, got [(1+2j)]")):
        _checks.finite([1 + 2j], "z")


@pytest.mark.parametrize("check, width", [(_checks.quaternion, 4), (_checks.vector, 3)])
def test_an_unchecked_input_keeps_its_infinities_for_the_caller(check, width):
    bad = np.array([np.inf] + [0.0] * (width - 1))
    assert check(bad, check_finite=False) is bad
    with pytest.raises(ValueError, match="contains NaN or infinity"):
        check(bad)


@pytest.mark.parametrize("scale", [1e-300, 1e-200, 1e-150, 1.0, 1e150, 1e200, 1e300])
def test_lengths_match_hypot_at_every_scale(scale):
    """One sum of squares where it is safe, row_norm where the squares would underflow or overflow."""
    import math

    v = np.array([[3.0, -4.0, 12.0], [1.0, 1.0, 1.0], [0.0, 0.0, 7.0]]) * scale
    expected = [math.hypot(*row) for row in v]
    np.testing.assert_allclose(_checks.lengths(v), expected, rtol=4e-16, atol=0.0)
    assert _checks.lengths(v[0]).shape == ()  # one row: a 0-d array
    np.testing.assert_allclose(_checks.lengths(v[0]), expected[0], rtol=4e-16, atol=0.0)


def test_a_norm_beyond_float64_is_inf_without_a_warning():
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        out = _checks.row_norm(np.array([[1.5e308, 1.5e308, 0.0], [3.0, 4.0, 0.0]]))
    assert np.isinf(out[0]) and out[1] == 5.0


def test_canonical_rows_flip_on_the_first_nonzero_component():
    q = np.array([[0.0, 0.5, -1.0, 0.0], [0.0, -0.5, 1.0, 0.0], [0.0, 0.0, 0.0, -0.25], [-0.5, 0.5, 0.5, 0.5]])
    np.testing.assert_array_equal(
        _checks.canonical_rows(q),
        [[0.0, 0.5, -1.0, 0.0], [0.0, 0.5, -1.0, 0.0], [0.0, 0.0, 0.0, 0.25], [0.5, -0.5, -0.5, -0.5]],
    )


# --- messages that help: short descriptions, ragged lists, the index of a bad element ---------------
# The exact wording of every message of a function is tested with the function; here are the
# three properties that hold across the package.


ONE = [1.0, 0.0, 0.0, 0.0]
BIG_BOOLS = [[True, False, False, False]] * 100_000


# --- no message embeds a large input ----------------------------------------------------------


@pytest.mark.parametrize(
    "call, expected",
    [
        (lambda: qt.to_rotvec(BIG_BOOLS), "q must be real numbers, got booleans of shape (100000, 4)"),
        (lambda: qt.mul(BIG_BOOLS, ONE), "p must be real numbers, got booleans of shape (100000, 4)"),
        (lambda: qt.rotate(ONE, [["1", "2", "3"]] * 50_000),
         "v must be real numbers, got strings of shape (50000, 3)"),
        (lambda: qt.from_matrix(np.ones((1000, 3, 3), dtype=bool)),
         "R must be real numbers, got booleans of shape (1000, 3, 3)"),
        (lambda: planar.rotor(np.zeros(10_000, dtype=complex)),
         "theta must be real numbers, got complex numbers of shape (10000,)"),
        (lambda: qt.from_euler("x" * 100_000, [0.0, 0.0, 0.0]), None),
        (lambda: qt.body_rates([ONE, ONE], np.zeros(100_000)),
         "dt must be positive, one number, got float64 numbers of shape (100000,)"),
    ],
)
def test_a_large_bad_input_is_described_not_printed(call, expected):
    with pytest.raises(ValueError) as caught:
        call()
    text = str(caught.value)
    assert len(text) < 250, len(text)
    if expected is not None:
        assert text == expected


def test_a_small_bad_input_is_still_shown_as_given():
    with pytest.raises(ValueError, match=re.escape("q must be real numbers, got [True, False, False, False]")):
        qt.to_rotvec([True, False, False, False])
    with pytest.raises(ValueError, match=r"got 'x{17}\.\.\.x{18}'$"):  # reprlib's short form
        qt.from_euler("x" * 100_000, [0.0, 0.0, 0.0])


@pytest.mark.parametrize("x, expected", [
    ([1.0] * 8, "[1.0, 1.0, 1.0, 1.0, 1.0, 1.0, ...]"),  # up to 8 entries: shown (reprlib's form)
    ([1.0] * 9, "float64 numbers of shape (9,)"),
    (["a" * 36, "b" * 36], repr(["a" * 36, "b" * 36])),  # 80 characters: shown
    (["a" * 36, "b" * 37], "strings of shape (2,)"),  # 81: described
    ([[1], [1, 2]], "[[1], [1, 2]]"),  # ragged, short: shown
    ([["x" * 30, "x" * 30], "y" * 6], repr([["x" * 30, "x" * 30], "y" * 6])),  # ragged, 80
    ([["x" * 30, "x" * 30], "y" * 7], "a ragged list"),  # ragged, 81 characters
    ((["x" * 30, "x" * 30], "y" * 7), "a ragged tuple"),
])
def test_describe_shows_small_inputs_and_names_large_ones_by_kind_and_shape(x, expected):
    assert _checks.describe(x) == expected


# --- a ragged list names the argument ---------------------------------------------------------

RAGGED_MESSAGE = "{} is a ragged list: its nested sequences have different lengths, so it is no array of numbers"


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: qt.rotate(ONE, [[1.0, 2.0, 3.0], [1.0, 2.0]]), "v"),
        (lambda: qt.rotate([[1.0, 0.0, 0.0, 0.0], [1.0]], [1.0, 2.0, 3.0]), "q"),
        (lambda: qt.mul([[1, 0, 0, 0], [1, 0, 0]], ONE), "p"),
        (lambda: qt.from_matrix([[1, 0, 0], [0, 1], [0, 0, 1]]), "R"),
        (lambda: qt.from_euler("xyz", [[0.1, 0.2, 0.3], [0.1]]), "angles"),
        (lambda: qt.slerp(ONE, ONE, [[0.1, 0.2], [0.3]]), "t"),
        (lambda: qt.from_axis_angle([[0, 0, 1], [0, 1]], 0.5), "axis"),
        (lambda: rodrigues.rotate([1.0, 2.0, 3.0], [0.0, 0.0, 1.0], [[1.0], [1.0, 2.0]]), "angle"),
        (lambda: planar.angle([[1j], [1j, 1]]), "z"),
    ],
)
def test_a_ragged_list_is_named(call, name):
    with pytest.raises(ValueError, match=f"^{re.escape(RAGGED_MESSAGE.format(name))}$") as caught:
        call()
    assert "inhomogeneous" not in str(caught.value)
    assert caught.value.__cause__ is None and caught.value.__suppress_context__


# --- an error about one element of a batch names its index ------------------------------------

ZERO_Q = "is the zero quaternion, which is not invertible and is no rotation"


def _batch_with_zero(shape: tuple[int, ...], index: tuple[int, ...], width: int = 4) -> np.ndarray:
    arr = np.ones(shape + (width,))
    arr[index] = 0.0
    return arr


@pytest.mark.parametrize(
    "call, where",
    [
        (lambda: qt.normalize(_batch_with_zero((5,), (3,))), "q[3]"),
        (lambda: qt.normalize(_batch_with_zero((2, 3), (1, 2))), "q[1, 2]"),
        (lambda: qt.normalize([0.0, 0.0, 0.0, 0.0]), "q"),
        (lambda: qt.inverse(_batch_with_zero((4,), (0,))), "q[0]"),
        (lambda: qt.rotate(_batch_with_zero((6,), (4,)), np.ones((6, 3))), "q[4]"),
        (lambda: qt.rotate(_batch_with_zero((3, 1), (2, 0)), np.ones((3, 5, 3))), "q[2, 0]"),
        (lambda: qt.rotate([0.0] * 4, np.ones((7, 3))), "q"),
        (lambda: qt.to_matrix(_batch_with_zero((9,), (7,))), "q[7]"),
        (lambda: qt.to_matrix(_batch_with_zero((2, 2), (1, 1))), "q[1, 1]"),
        (lambda: qt.to_rotvec(_batch_with_zero((3,), (2,))), "q[2]"),
        (lambda: qt.to_euler(_batch_with_zero((3,), (1,)), "ZYX"), "q[1]"),
        (lambda: qt.log(_batch_with_zero((3,), (1,))), "q[1]"),
        (lambda: qt.slerp(ONE, _batch_with_zero((3,), (2,)), 0.5), "q1[2]"),
        (lambda: qt.angle_between(_batch_with_zero((3,), (1,)), ONE), "p[1]"),
        (lambda: qt.squad(_batch_with_zero((4,), (3,)), 0.5), "keys[3]"),
    ],
)
def test_a_zero_quaternion_in_a_batch_is_named_by_its_index(call, where):
    with pytest.raises(ValueError, match=f"^{re.escape(where)} {ZERO_Q}$"):
        call()


@pytest.mark.parametrize(
    "call, where",
    [
        (lambda: qt.from_axis_angle(_batch_with_zero((4,), (2,), 3), 0.5), "axis[2]"),
        (lambda: qt.from_axis_angle([0.0, 0.0, 0.0], 0.5), "axis"),
        (lambda: rodrigues.rotate(np.ones((3, 3)), _batch_with_zero((3,), (1,), 3), 0.5), "axis[1]"),
        (lambda: rodrigues.decompose(np.ones(3), _batch_with_zero((2, 2), (0, 1), 3)), "axis[0, 1]"),
    ],
)
def test_a_zero_axis_in_a_batch_is_named_by_its_index(call, where):
    with pytest.raises(ValueError, match=f"^{re.escape(where)} is the zero vector, which defines no rotation axis$"):
        call()


def test_a_zero_complex_number_is_named_by_its_index():
    with pytest.raises(ValueError, match=r"^z\[2\] is 0, which has no orientation angle$"):
        planar.angle([1.0, 1j, 0.0, -1.0])


def _layouts(a: np.ndarray) -> list[np.ndarray]:
    """The same values as ``a`` in other memory layouts: Fortran order, and with the
    components of each row apart in memory (a slice of every other column)."""
    spread = np.zeros(a.shape[:-1] + (2 * a.shape[-1],))
    spread[..., ::2] = a
    return [np.asfortranarray(a), spread[..., ::2]]


LAYOUT_CALLS = [
    ("norm", qt.norm, 4), ("normalize", qt.normalize, 4), ("inverse", qt.inverse, 4),
    ("to_axis_angle", qt.to_axis_angle, 4), ("to_rotvec", qt.to_rotvec, 4),
    ("from_rotvec", qt.from_rotvec, 3), ("from_two_vectors", lambda a: qt.from_two_vectors(a, a[::-1]), 3),
    ("decompose", lambda v: rodrigues.decompose(v, v[::-1]), 3),
    ("rodrigues.rotate", lambda v: rodrigues.rotate(v, v[::-1], 0.7), 3),
    ("angle_between", lambda q: qt.angle_between(q, q[::-1]), 4),
    ("to_euler", lambda q: qt.to_euler(q, "ZYX"), 4), ("slerp", lambda q: qt.slerp(q, q[::-1], 0.3), 4),
]


@pytest.mark.parametrize("name, call, width", LAYOUT_CALLS, ids=[c[0] for c in LAYOUT_CALLS])
def test_every_memory_layout_gives_the_bits_of_c_order(name, call, width):
    # numpy's sum over the last axis (einsum) adds in another order when the components of a
    # row are not adjacent: Fortran-order input once gave results 1-2 ulp away from the same
    # rows in C order, and a strided single element differed likewise.
    rng = np.random.default_rng(11)
    for shape in [(7, width), (width,)]:
        for _ in range(50):
            a = rng.normal(size=shape)
            expected = call(a)
            for other in _layouts(a):
                got = call(other)
                for x, y in zip(got if isinstance(got, tuple) else (got,),
                                expected if isinstance(expected, tuple) else (expected,)):
                    np.testing.assert_array_equal(x, y, err_msg=f"{name}, shape {shape}")


@pytest.mark.parametrize("call, message", [
    (lambda bad: qt.mul(bad(4, (5,), 3), np.ones(4)), r"p contains NaN or infinity \(first at p\[3\]\)"),
    (lambda bad: qt.mul(np.ones((5, 4)), bad(4, (5,), 1)), r"q contains NaN or infinity \(first at q\[1\]\)"),
    (lambda bad: qt.rotate(np.array([1.0, 0, 0, 0]), bad(3, (5,), 2)),
     r"v contains NaN or infinity \(first at v\[2\]\)"),
    (lambda bad: qt.rotate(bad(4, (2, 3), 4), np.ones(3)), r"q contains NaN or infinity \(first at q\[1, 1\]\)"),
    (lambda bad: qt.from_matrix(np.where(bad(9, (4,), 2).reshape(4, 3, 3) == 1.0, np.eye(3), np.nan)),
     r"R contains NaN or infinity \(first at R\[2\]\)"),
    (lambda bad: qt.from_mrp(0.1 * bad(3, (2, 5), 7)), r"p contains NaN or infinity \(first at p\[1, 2\]\)"),
    (lambda bad: qt.slerp(np.array([1.0, 0, 0, 0]), np.array([0.0, 1, 0, 0]), bad(1, (6,), 4)[:, 0]),
     r"t contains NaN or infinity \(first at t\[4\]\)"),
    (lambda bad: qt.to_euler(bad(4, (6,), 5), "xyz"), r"q contains NaN or infinity \(first at q\[5\]\)"),
])
def test_a_nan_in_a_batch_is_named_by_its_index(call, message):
    def bad(width, shape, flat):
        """Ones of shape shape + (width,), with a NaN in element number ``flat`` (C order)."""
        arr = np.ones(shape + (width,))
        arr.reshape(-1, width)[flat, -1] = np.nan
        return arr
    with pytest.raises(ValueError, match=f"^{message}$"):
        call(bad)


# --- the lean path of one call: one_scaled_row -------------------------------------------------


LEAN = [np.array([0.3, -0.5, 0.1, 0.8]), np.array([1.0, 0.0, 0.0, 0.0]),
        np.array([0.0, -0.0, 2.0**-900, 0.0]), np.array([3e200, 1e200, 0.0, -2e200])]
DECLINED = [[0.3, -0.5, 0.1, 0.8], np.array([0.3, -0.5, 0.1, 0.8], dtype=np.float32),
            np.array([[0.3, -0.5, 0.1, 0.8]]), np.array([0.3, -0.5, 0.1]),
            np.zeros(4), np.array([np.nan, 0.0, 0.0, 1.0]), np.array([np.inf, 0.0, 0.0, 1.0]),
            np.array([1.7e308, 1.7e308, 0.0, 0.0]), np.array([2.0**-1060, 0.0, 0.0, 0.0])]


@pytest.mark.parametrize("q", LEAN, ids=str)
def test_one_float64_quaternion_of_normal_scale_takes_the_lean_path(q, monkeypatch):
    """slerp and angle_between of one such pair read it as Python floats: the array checks
    are never called, and the result has the bits the array path gives."""
    p = np.array([0.6, 0.0, 0.8, 0.0])
    expected = (qt.slerp(q, p, 0.3), qt.angle_between(q, p), qt.angle_between(p, q))

    def refuse(*args, **kwargs):
        raise AssertionError("the general path ran")

    monkeypatch.setattr(_checks, "nonzero_rows", refuse)
    row, power = _checks.one_scaled_row(q, 4)
    assert 0.5 <= max(map(abs, row)) < 1.0 and [c * 2.0**power for c in row] == q.tolist()
    got = (qt.slerp(q, p, 0.3), qt.angle_between(q, p), qt.angle_between(p, q))
    np.testing.assert_array_equal(got[0], expected[0])
    assert got[1:] == expected[1:]


@pytest.mark.parametrize("q", DECLINED, ids=lambda q: repr(q)[:40])
def test_anything_else_is_left_to_the_general_path(q):
    """A list, another dtype, a batch, a wrong width, a zero row, NaN, inf, a row whose sum
    overflows or whose scale is subnormal: None, for the general path to convert, check and
    report."""
    assert _checks.one_scaled_row(q, 4) is None


@pytest.mark.parametrize("x", [np.array([np.nan, 0.0, 0.0, 1.0]), [[1.0, 0, 0, 0], [np.inf, 0, 0, 0]]],
                         ids=["one row", "a batch"])
def test_trailing_leaves_non_finite_entries_to_the_caller_when_asked(x):
    """check_finite=False: the shape is checked, NaN and inf are not (the caller checks its
    result instead); by default they are refused."""
    out = _checks.trailing(x, 4, "q", check_finite=False)
    assert out.shape == np.shape(x) and not np.isfinite(out).all()
    with pytest.raises(ValueError, match="^q contains NaN or infinity"):
        _checks.trailing(x, 4, "q")
