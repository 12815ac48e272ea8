"""from_matrix, from_rotvec and to_rotvec against scipy, sympy and published cases; round trips."""

from __future__ import annotations

import itertools
import math
import re

import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation
from sympy.algebras.quaternion import Quaternion

from rotors import _blocks
from rotors import quaternion as qt

from .. import oracles

quats = arrays(np.float64, 4, elements=st.floats(-10, 10, allow_nan=False)).filter(
    lambda q: np.linalg.norm(q) > 1e-3
)
rotvecs = arrays(np.float64, 3, elements=st.floats(-3, 3, allow_nan=False)).filter(
    lambda r: np.linalg.norm(r) < math.pi - 1e-6
)
rng = np.random.default_rng(7)


def scalar_first(scipy_quat):
    """scipy's quaternions are scalar last, [x, y, z, s]; ours are [s, x, y, z]."""
    return np.roll(scipy_quat, 1, axis=-1)


def assert_same_rotation(p, q, atol=1e-15):
    p, q = np.asarray(p), np.asarray(q)
    assert min(np.abs(p - q).max(), np.abs(p + q).max()) <= atol


# --- from_matrix -----------------------------------------------------------------------------


@pytest.mark.parametrize("n", [1, 6, _blocks.BLOCK_ROWS + 3])
def test_from_matrix_matches_scipy(n):
    R = Rotation.random(n, random_state=3).as_matrix()
    ref = Rotation.from_matrix(R).as_quat(canonical=True)
    np.testing.assert_allclose(qt.from_matrix(R), scalar_first(ref), atol=2e-16 * 4)


@pytest.mark.parametrize(
    "R, q",
    [
        (np.eye(3), [1, 0, 0, 0]),
        ([[0, -1, 0], [1, 0, 0], [0, 0, 1]], [math.sqrt(0.5), 0, 0, math.sqrt(0.5)]),  # 90 deg about z
        ([[0, 0, 1], [1, 0, 0], [0, 1, 0]], [0.5, 0.5, 0.5, 0.5]),   # 120 deg about (1, 1, 1)
        (np.diag([1.0, -1, -1]), [0, 1, 0, 0]),                        # half-turns: s = 0
        (np.diag([-1.0, 1, -1]), [0, 0, 1, 0]),
        (np.diag([-1.0, -1, 1]), [0, 0, 0, 1]),
        ([[0, 1, 0], [1, 0, 0], [0, 0, -1]], [0, math.sqrt(0.5), math.sqrt(0.5), 0]),
        ([[-1 / 3, 2 / 3, 2 / 3], [2 / 3, -1 / 3, 2 / 3], [2 / 3, 2 / 3, -1 / 3]],
         [0, 1 / math.sqrt(3), 1 / math.sqrt(3), 1 / math.sqrt(3)]),  # half-turn about (1, 1, 1)
    ],
)
def test_from_matrix_published_cases(R, q):
    np.testing.assert_allclose(qt.from_matrix(R), q, atol=4e-16)


@pytest.mark.parametrize("q", [(1, 2, 3, 4), (2, -1, 0, 3), (5, 0, 0, 0), (1, -3, 1, 7)])
def test_from_matrix_matches_sympy_from_rotation_matrix(q):
    """sympy's Quaternion.from_rotation_matrix on the exact (rational) matrix of q.

    (sympy takes the signs of x, y, z from differences of entries, which vanish at half-turns,
    s = 0: it returns the zero quaternion there, so half-turns are checked against the
    published cases above instead.)
    """
    exact = Quaternion(*q)
    M = exact.to_rotation_matrix()
    ref = Quaternion.from_rotation_matrix(M)
    ref = np.array([float(sp.N(c, 30)) for c in (ref.a, ref.b, ref.c, ref.d)])
    R = np.array(M.evalf(30).tolist(), dtype=float)
    assert_same_rotation(qt.from_matrix(R), ref, atol=1e-15)
    assert_same_rotation(qt.from_matrix(R), np.array(q) / np.linalg.norm(q), atol=1e-15)


@given(quats)
def test_from_matrix_of_to_matrix_is_q_up_to_sign_with_s_nonnegative(q):
    back = qt.from_matrix(qt.to_matrix(q))
    assert back[0] >= 0.0
    assert_same_rotation(back, q / np.linalg.norm(q), atol=1e-15)
    np.testing.assert_allclose(qt.to_matrix(back), qt.to_matrix(q), atol=1e-15)


def test_from_matrix_accepts_a_rotation_printed_to_seven_digits():
    for R in Rotation.random(200, random_state=5).as_matrix():
        printed = np.array([[float(f"{x:.7g}") for x in row] for row in R])
        q = qt.from_matrix(printed)
        np.testing.assert_allclose(qt.to_matrix(q), R, atol=3e-7)


@pytest.mark.parametrize(
    "perturb",
    [
        lambda R: R * (1 + 1e-4),                               # scaled: not orthonormal
        lambda R: R + np.array([[1e-4, 0, 0], [0, 0, 0], [0, 0, 0]]) * np.sign(R[0, 0]),
        lambda R: R @ np.array([[1, 1e-4, 0], [0, 1, 0], [0, 0, 1]]),  # sheared
        lambda R: R + 1e-4 * np.eye(3) * np.sign(np.diag(R)),
    ],
)
def test_from_matrix_refuses_a_matrix_1e_4_from_orthonormal(perturb):
    for R in Rotation.random(20, random_state=9).as_matrix():
        with pytest.raises(ValueError, match=r"R is not a rotation: R\^T R differs from the identity"):
            qt.from_matrix(perturb(R))


def test_from_matrix_refuses_one_bad_matrix_in_a_batch():
    R = Rotation.random(50, random_state=2).as_matrix()
    R[17, 2] *= -1  # a reflection
    with pytest.raises(ValueError, match=r"det\(R\) <= 0"):
        qt.from_matrix(R)


def test_from_matrix_within_tolerance_is_the_normalised_branch_row():
    """A matrix slightly off (2e-7) is accepted and gives a unit quaternion near the rotation."""
    R = Rotation.random(random_state=4).as_matrix()
    off = R + 1e-7 * np.array([[1, -1, 0], [0, 1, 1], [1, 0, -1]])
    q = qt.from_matrix(off)
    assert abs(np.linalg.norm(q) - 1) <= 4e-16
    np.testing.assert_allclose(qt.to_matrix(q), R, atol=5e-7)


# --- rotation vectors ------------------------------------------------------------------------


@pytest.mark.parametrize("n", [1, 9, _blocks.BLOCK_ROWS + 1])
def test_rotvec_matches_scipy(n):
    r = rng.normal(size=(n, 3))
    ref = scalar_first(Rotation.from_rotvec(r).as_quat(canonical=True))
    np.testing.assert_allclose(qt.from_rotvec(r), ref, atol=1e-15)
    q = rng.normal(size=(n, 4))
    np.testing.assert_allclose(qt.to_rotvec(q), Rotation.from_quat(q, scalar_first=True).as_rotvec(), atol=4e-15)


@pytest.mark.parametrize("q", [(1, 2, 3, 4), (3, 0, 0, 4), (0, 1, 1, 1), (7, -1, 0, 0)])
def test_to_rotvec_matches_sympy_to_axis_angle(q):
    (x, y, z), angle = Quaternion(*q).to_axis_angle()
    ref = np.array([float(c) for c in (x, y, z)]) * float(angle)
    if float(angle) > math.pi:  # sympy's angle lies in [0, 2 pi)
        ref = ref / float(angle) * (float(angle) - 2 * math.pi)
    np.testing.assert_allclose(qt.to_rotvec(q), ref, atol=1e-15)


@given(rotvecs)
def test_to_rotvec_of_from_rotvec_is_r(r):
    np.testing.assert_allclose(qt.to_rotvec(qt.from_rotvec(r)), r, atol=2e-15)


@given(quats)
def test_from_rotvec_of_to_rotvec_is_q_up_to_sign(q):
    r = qt.to_rotvec(q)
    assert np.linalg.norm(r) <= math.pi * (1 + 2**-52)
    assert_same_rotation(qt.from_rotvec(r), q / np.linalg.norm(q), atol=2e-15)
    np.testing.assert_array_equal(qt.to_rotvec(-q), r)


@pytest.mark.parametrize("angle", [1e-300, 1e-15, 1e-8, 1.0, math.pi - 1e-12, math.pi])
def test_rotvec_agrees_with_axis_angle(angle):
    axis = np.array([0.36, -0.48, 0.8])
    q = qt.from_axis_angle(axis, angle)
    np.testing.assert_allclose(qt.from_rotvec(axis * angle), q, rtol=0, atol=2.3e-16)
    np.testing.assert_allclose(qt.to_rotvec(q), axis * angle, rtol=4e-16, atol=0)


def test_long_rotation_vectors_give_the_canonical_quaternion():
    q = qt.from_rotvec([0.0, 0.0, 1.5 * math.pi])  # three quarters one way = a quarter the other
    np.testing.assert_allclose(q, [math.sqrt(0.5), 0, 0, -math.sqrt(0.5)], atol=4e-16)
    np.testing.assert_allclose(qt.to_rotvec(q), [0, 0, -math.pi / 2], atol=1e-15)
    np.testing.assert_allclose(qt.from_rotvec([2 * math.pi, 0, 0]), [1, 0, 0, 0], atol=4e-16)


def test_identity_rotation_vector_is_zero():
    np.testing.assert_array_equal(qt.to_rotvec([3.0, 0, 0, 0]), [0, 0, 0])
    np.testing.assert_array_equal(qt.to_rotvec([-3.0, 0, 0, 0]), [0, 0, 0])
    assert not np.signbit(qt.to_rotvec([-3.0, 0, 0, 0])).any()


# --- accuracy against mpmath at 50 digits -----------------------------------------------------------


ANGLES = [1e-15, 1e-12, 1e-9, 1e-6, 1e-3, 0.1, 1.0, math.pi / 2, 2.0, 3.0,
          math.pi - 1e-6, math.pi - 1e-12, math.pi]


AXES = [
    [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0],
    [1.0, 1e-9, -1e-12], [1e-14, -1.0, 3e-10], [-2e-16, 1e-16, 1.0],  # near the coordinate axes
    [1.0, 1.0, 1.0], [1.0, 1.0, 1.0 + 1e-15], [-1.0, 1.0, -1.0],      # along (1, 1, 1)
    [0.36, -0.48, 0.8],
]


QUARTERS = [k * math.pi / 2 for k in range(-4, 5)]  # exact multiples of 90 degrees


def quaternions():
    """Unit quaternions (as floats) of every adversarial axis and angle."""
    for axis, angle in itertools.product(AXES, ANGLES + QUARTERS):
        yield qt.from_axis_angle(axis, angle)


def test_from_matrix_of_rounded_rotation_matrices_within_4_ulp():
    worst = 0.0
    for q in quaternions():
        R = oracles.to_float(sum(oracles.matrix(q), [])).reshape(3, 3)  # the exact matrix, rounded
        ref = oracles.quaternion_of_matrix(R)
        worst = max(worst, oracles.ulps(oracles.distance_up_to_sign(qt.from_matrix(R), ref)))
    assert worst <= 4


def test_from_matrix_after_a_long_chain_of_products_within_4_ulp():
    rng = np.random.default_rng(1)
    steps = qt.to_matrix(rng.normal(size=(2000, 4)))
    R = np.eye(3)
    for step in steps:  # rounding errors accumulate: R drifts away from orthonormal
        R = step @ R
    drift = np.abs(R.T @ R - np.eye(3)).max()
    assert 1e-15 < drift < 1e-6  # from_matrix's default atol
    ref = oracles.quaternion_of_matrix(R)
    assert oracles.ulps(oracles.distance_up_to_sign(qt.from_matrix(R), ref), 1 + drift / 2**-52) <= 4


# --- gram_schmidt and nearest_rotation --------------------------------------------------------------


def test_gram_schmidt_refuses_columns_it_cannot_orthonormalise():
    with pytest.raises(ValueError, match="zero first column"):
        qt.gram_schmidt(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="parallel"):
        qt.gram_schmidt(np.array([[1.0, 3.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]]))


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
        qt.gram_schmidt(M)


# --- from_matrix's keywords: atol, orthonormalize, and the refusals that name them ------------------
# from_matrix(R, atol=, orthonormalize=): the tolerance is a keyword, the refusal names it and
# the matrix, and orthonormalize=True gives the nearest rotation's quaternion (oracle: the SVD
# polar factor of nearest_rotation, and scipy's from_matrix near orthonormal).


RNG = np.random.default_rng(2007)


def up_to_sign(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    a, b = np.asarray(a), np.asarray(b)
    return np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))


def test_atol_is_a_keyword_that_loosens_and_tightens_the_check():
    R = Rotation.random(10, rng=1).as_matrix() * (1 + 1e-4)  # R^T R - I about 2e-4
    with pytest.raises(ValueError, match=r"^R\[0\] is not a rotation: R\^T R differs from the "
                                         r"identity by 0\.0002 \(atol 1e-06\); pass a larger "
                                         r"atol, or orthonormalize=True"):
        qt.from_matrix(R)
    q = qt.from_matrix(R, atol=1e-3)  # accepted: a rotation within about atol of R
    np.testing.assert_allclose(qt.to_matrix(q), R / (1 + 1e-4), rtol=0, atol=1e-4)
    exact = Rotation.random(rng=2).as_matrix()
    qt.from_matrix(exact, atol=1e-14)  # a rotation in floats passes a tight tolerance
    with pytest.raises(ValueError, match=r"\(atol 0\)"):
        qt.from_matrix(exact @ np.diag([1.0, 1.0, 1.0 + 1e-9]), atol=0.0)


def test_the_module_constant_trap_is_gone():
    assert not hasattr(qt, "ORTHONORMAL_TOLERANCE")
    assert "ORTHONORMAL_TOLERANCE" not in qt.__all__


def test_the_refusal_names_the_bad_matrix_of_a_batch():
    R = Rotation.random(6, rng=3).as_matrix().reshape(2, 3, 3, 3)
    R[1, 2] *= 1.01
    with pytest.raises(ValueError, match=re.escape("R[1, 2] is not a rotation: R^T R")):
        qt.from_matrix(R)
    R[1, 2] /= 1.01
    R[0, 1, :, 0] *= -1.0
    with pytest.raises(ValueError, match=re.escape("R[0, 1] is not a rotation: det(R) <= 0")):
        qt.from_matrix(R)
    with pytest.raises(ValueError, match=re.escape("R[0, 1] is not a rotation: det(R) <= 0")):
        qt.from_matrix(R, orthonormalize=True)


@pytest.mark.parametrize("noise", [0.0, 1e-8, 1e-3, 0.1, 0.5])
def test_orthonormalize_gives_the_nearest_rotation(noise):
    R = Rotation.random(200, rng=4).as_matrix()
    M = R + noise * RNG.normal(size=R.shape)
    M = M[np.linalg.det(M) > 0]
    q = qt.from_matrix(M, orthonormalize=True)
    nearest = qt.nearest_rotation(M)  # the SVD polar factor
    np.testing.assert_allclose(qt.to_matrix(q), nearest, rtol=0, atol=1e-13)
    assert np.all(q[:, 0] >= 0.0)
    np.testing.assert_allclose(np.linalg.norm(q, axis=-1), 1.0, rtol=0, atol=4e-16)
    if noise <= 1e-8:  # near orthonormal: near the plain conversion and scipy's (noise apart)
        np.testing.assert_allclose(q, qt.from_matrix(M), rtol=0, atol=1e-15 + 10 * noise)
        theirs = Rotation.from_matrix(M).as_quat(scalar_first=True)
        assert np.max(up_to_sign(q, theirs)) < 1e-8


def test_orthonormalize_at_half_turns_scales_and_shears():
    for q in (qt.from_axis_angle(RNG.normal(size=(20, 3)), np.pi), qt.random(20, rng=RNG)):
        R = qt.to_matrix(q)
        for M in (1e-200 * R, 1e200 * R, R @ np.diag([1.0, 2.0, 3.0]) @ np.swapaxes(R, -1, -2) @ R):
            got = qt.from_matrix(M, orthonormalize=True)
            np.testing.assert_allclose(qt.to_matrix(got), qt.nearest_rotation(M), rtol=0,
                                       atol=1e-13)
        # a symmetric positive factor on the right leaves the rotation as it is (polar form)
        S = np.diag([1.0, 2.0, 3.0])
        assert np.max(up_to_sign(qt.from_matrix(R @ S, orthonormalize=True), q)) < 1e-14


def test_orthonormalize_refuses_what_has_no_rotation():
    for M in (np.zeros((3, 3)), np.diag([1.0, 1.0, -1.0]), np.diag([1.0, 0.0, 0.0])):
        with pytest.raises(ValueError, match=r"^R is not a rotation: det\(R\) <= 0"):
            qt.from_matrix(M, orthonormalize=True)
    for bad in (-1.0, np.nan, [1e-6, 1e-6], "x"):
        with pytest.raises(ValueError, match=r"^atol "):
            qt.from_matrix(np.eye(3), atol=bad)
    with pytest.raises(ValueError, match=r"^atol must be one number >= 0, got \[0\.1, 0\.1\]$"):
        qt.from_matrix(np.eye(3), atol=[0.1, 0.1])
    # a singular matrix within a loose tolerance is still refused, by its determinant
    with pytest.raises(ValueError, match=r"^R is not a rotation: det\(R\) <= 0"):
        qt.from_matrix(np.diag([1.0, 1.0, 0.0]), atol=10.0)
    with pytest.raises(ValueError, match=r"^R\[1\] is not a rotation: det\(R\) <= 0"):
        qt.from_matrix([np.eye(3), np.diag([1.0, 1.0, 0.0])], atol=10.0)
    # in a batch the first matrix without a rotation is named: a singular one (det 0) before
    # a reflection, after rotations (det exactly 1)
    batch = np.stack([np.eye(3), np.diag([2.0, 1.0, 0.5]), np.diag([1.0, 0.0, 0.0]),
                      np.diag([1.0, 1.0, -1.0])])
    with pytest.raises(ValueError, match=r"^R\[2\] is not a rotation: det\(R\) <= 0"):
        qt.from_matrix(batch, orthonormalize=True)


def test_from_matrix_never_modifies_its_input():
    M = Rotation.random(5, rng=5).as_matrix() * 1.5
    before = M.copy()
    qt.from_matrix(M, orthonormalize=True)
    qt.from_matrix(M, atol=2.0)
    np.testing.assert_array_equal(M, before)


@pytest.mark.parametrize("scale", [1e-200, 1e-160, 1e160, 1e308])
def test_gram_schmidt_does_not_depend_on_the_scale(scale):
    # Columns near 1e308 once overflowed their norms, and gram_schmidt returned zeros; near
    # 1e-200 the norms underflowed, and a valid matrix was refused as having a zero column.
    M = np.array([[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.2, 0.0, 0.5]])
    expected = qt.gram_schmidt(M)
    np.testing.assert_allclose(qt.gram_schmidt(M * scale), expected, rtol=0, atol=1e-15)
    np.testing.assert_allclose(qt.gram_schmidt(np.stack([M * scale, M])), [expected, expected],
                               rtol=0, atol=1e-15)


def test_the_tolerance_is_inclusive_and_the_refusal_names_the_matrix_and_its_deviation():
    # an exact rotation passes atol=0 (deviation 0 <= 0); the refusal names the first matrix
    # beyond the tolerance, with its own deviation, not another's
    np.testing.assert_array_equal(qt.from_matrix(np.eye(3), atol=0.0), [1.0, 0.0, 0.0, 0.0])
    sheared = np.eye(3)
    sheared[0, 1] = 0.25  # R^T R - I has 0.25 off the diagonal, 0.0625 on it
    with pytest.raises(ValueError, match=r"^R\[1\] is not a rotation: R\^T R differs from the "
                                         r"identity by 0\.25 \(atol 0\)"):
        qt.from_matrix(np.stack([np.eye(3), sheared, sheared]), atol=0.0)
    reflection = np.diag([1.0, 1.0, -1.0])
    with pytest.raises(ValueError, match=r"^R\[1\] is not a rotation: det\(R\) <= 0"):
        qt.from_matrix(np.stack([np.eye(3), reflection]))
