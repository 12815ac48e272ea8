"""Chapter 2, Rotation in space: every theorem stated again, perturbed versions refused, and
the figure checked against what it claims to draw.

The statements here are written independently of the chapter: Rodrigues' formula as the
matrix cos(t) I + sin(t) [k]x + (1 - cos t) k k^T, cross products as explicit components.
"""

from __future__ import annotations

import time

import numpy as np
import pytest
import sympy as sp

from rotors import rodrigues, symbolic
from rotors.book import plotting

from ..oracles import rodrigues as rodrigues_oracle
from ..oracles import to_float

K = symbolic.vector("k")
V = symbolic.vector("v")
A, B, C = symbolic.vector("a"), symbolic.vector("b"), symbolic.vector("c")
T, P = sp.symbols("theta phi", real=True)


def cross(a, b):
    """The cross product written out in components (not sympy's Matrix.cross)."""
    return sp.Matrix([a[1] * b[2] - a[2] * b[1],
                      a[2] * b[0] - a[0] * b[2],
                      a[0] * b[1] - a[1] * b[0]])


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def skew(k):
    return sp.Matrix([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])


def rotation_matrix(k, t):
    """Rodrigues' formula in matrix form, an independent statement of the chapter's formula."""
    return sp.cos(t) * sp.eye(3) + sp.sin(t) * skew(k) + (1 - sp.cos(t)) * k * k.T


PAR = K * dot(K, V)
PERP = V - PAR


def timed(lhs, rhs, **kw):
    """is_identity, with a tripwire on its time (loose: the machine may be shared)."""
    start = time.perf_counter()
    result = symbolic.is_identity(lhs, rhs, **kw)
    assert time.perf_counter() - start < 10.0, "a proof that slow would stall the book"
    return result


# --- thm-space-two-squares -----------------------------------------------------------------

def test_two_squares_and_a_wrong_sign():
    a, b, c, d = sp.symbols("a b c d", real=True)
    lhs = (a**2 + b**2) * (c**2 + d**2)
    assert timed(lhs, (a * c - b * d) ** 2 + (a * d + b * c) ** 2)
    assert not timed(lhs, (a * c + b * d) ** 2 + (a * d + b * c) ** 2)


def test_fifteen_is_not_a_sum_of_three_squares_but_three_and_five_are():
    squares = {a * a + b * b + c * c for a in range(4) for b in range(4) for c in range(4)}
    assert 3 in squares and 5 in squares and 15 not in squares
    # and fifteen is a sum of four squares, as chapter 3's four-square identity promises
    assert 15 == 3**2 + 2**2 + 1**2 + 1**2


# --- thm-space-parallel ----------------------------------------------------------------------

def test_split_parallel_and_perpendicular():
    assert cross(K, PAR) == sp.zeros(3, 1)                  # sympy cancels it as it builds
    assert timed(K * dot(K, PAR), PAR, unit=[K])
    assert timed(dot(K, PERP), 0, unit=[K])
    assert timed(PAR + PERP, V)


def test_split_needs_the_unit_constraint():
    assert not timed(dot(K, PERP), 0)
    assert not timed(K * dot(K, PAR), PAR)
    # and the parallel part without the factor k . v is not parallel to v's projection
    assert not timed(dot(K, V - K), 0, unit=[K])


# --- thm-space-triple-product, thm-space-lagrange --------------------------------------------

def test_triple_product_expansion_and_swapped_terms():
    lhs = cross(A, cross(B, C))
    assert timed(lhs, B * dot(A, C) - C * dot(A, B))
    assert not timed(lhs, C * dot(A, B) - B * dot(A, C))
    assert not timed(cross(cross(A, B), C), B * dot(A, C) - C * dot(A, B))


def test_lagrange_identity_and_a_wrong_sign():
    ab = cross(A, B)
    assert timed(dot(ab, ab), dot(A, A) * dot(B, B) - dot(A, B) ** 2)
    assert not timed(dot(ab, ab), dot(A, A) * dot(B, B) + dot(A, B) ** 2)


# --- thm-space-cross, thm-space-quarter-turn -------------------------------------------------

def test_cross_with_the_axis():
    w = cross(K, PERP)
    assert timed(w, cross(K, V))
    assert timed(dot(w, K), 0) and timed(dot(w, PERP), 0)
    assert timed(dot(w, w), dot(PERP, PERP), unit=[K])


def test_cross_with_the_axis_perturbed():
    w = cross(K, PERP)
    assert not timed(cross(PERP, K), cross(K, V))                   # swapped product
    assert not timed(dot(w, w), dot(PERP, PERP))                    # unit constraint dropped
    assert not timed(dot(w, w), dot(V, V), unit=[K])                # |v| for |v_perp|


def test_quarter_turn():
    w = cross(K, PERP)
    assert timed(cross(K, w), -PERP, unit=[K])
    assert timed(cross(PERP, w), dot(PERP, PERP) * K, unit=[K])
    assert not timed(cross(K, w), PERP, unit=[K])
    assert not timed(cross(K, w), -PERP)
    assert not timed(cross(w, PERP), dot(PERP, PERP) * K, unit=[K])


# --- thm-rodrigues -----------------------------------------------------------------------------

def construction(t):
    return PAR + sp.cos(t) * PERP + sp.sin(t) * cross(K, PERP)


def test_rodrigues_closed_formula_equals_the_construction():
    assert timed(construction(T), rotation_matrix(K, T) * V, unit=[K])


@pytest.mark.parametrize("wrong", [
    lambda: rotation_matrix(K, 2 * T) * V,                                       # 2 theta
    lambda: rotation_matrix(K, -T) * V,                                          # wrong sign
    lambda: (sp.cos(T) * sp.eye(3) + sp.sin(T) * skew(K) + (1 + sp.cos(T)) * K * K.T) * V,
    lambda: (sp.cos(T) * sp.eye(3) + sp.sin(T) * skew(K)) * V,                   # term dropped
])
def test_rodrigues_perturbed(wrong):
    assert not timed(construction(T), wrong(), unit=[K])


def test_rodrigues_matches_the_package_and_an_mpmath_oracle():
    rng = np.random.default_rng(7)
    for _ in range(20):
        v, axis, angle = rng.normal(size=3), rng.normal(size=3), rng.uniform(-7, 7)
        k = axis / np.linalg.norm(axis)
        subs = dict(zip(list(K) + list(V) + [T], list(k) + list(v) + [angle]))
        exact = np.array(construction(T).evalf(30, subs=subs), dtype=float).ravel()
        np.testing.assert_allclose(rodrigues.rotate(v, axis, angle), exact, atol=1e-14)
        np.testing.assert_allclose(to_float(rodrigues_oracle(v, axis, angle)), exact,
                                   atol=1e-14)


# --- thm-rodrigues-properties ----------------------------------------------------------------

ROT = rotation_matrix(K, T) * V
W = ROT - K * dot(K, ROT)


def test_properties_length_axis_angle():
    r2 = dot(PERP, PERP)
    assert timed(dot(ROT, ROT), dot(V, V), unit=[K])
    assert timed(rotation_matrix(K, T) * K, K, unit=[K])
    assert timed(dot(K, ROT), dot(K, V), unit=[K])
    assert timed(dot(PERP, W), r2 * sp.cos(T), unit=[K])
    assert timed(dot(K, cross(PERP, W)), r2 * sp.sin(T), unit=[K])
    assert timed(dot(W, W), r2, unit=[K])


def test_properties_perturbed():
    r2 = dot(PERP, PERP)
    assert not timed(dot(ROT, ROT), dot(V, V))                          # unit dropped
    assert not timed(dot(PERP, W), r2 * sp.cos(2 * T), unit=[K])        # 2 theta
    assert not timed(dot(K, cross(W, PERP)), r2 * sp.sin(T), unit=[K])  # swapped: -theta
    assert not timed(rotation_matrix(K, T) * V, V, unit=[K])           # not the identity


def test_zero_and_full_turn_are_the_identity():
    assert sp.simplify(rotation_matrix(K, 0) - sp.eye(3)) == sp.zeros(3, 3)
    assert sp.simplify(rotation_matrix(K, 2 * sp.pi) - sp.eye(3)) == sp.zeros(3, 3)
    assert rotation_matrix(K, sp.pi) != sp.eye(3)


def test_same_axis_angles_add_and_cyclic_example():
    assert timed(rotation_matrix(K, P) * (rotation_matrix(K, T) * V),
                 rotation_matrix(K, T + P) * V, unit=[K])
    diagonal = sp.Matrix([1, 1, 1]) / sp.sqrt(3)
    assert timed(rotation_matrix(diagonal, 2 * sp.pi / 3) * V, sp.Matrix([V[2], V[0], V[1]]))
    assert not timed(rotation_matrix(diagonal, 2 * sp.pi / 3) * V,
                     sp.Matrix([V[1], V[2], V[0]]))


# --- the figure --------------------------------------------------------------------------------

def lines_by_gid(fig):
    return {line.get_gid(): np.array(line.get_data_3d()).T
            for line in fig.axes[0].get_lines() if line.get_gid()}


@pytest.mark.parametrize("v, axis, angle", [
    ([1.0, 0.3, 1.5], [0.0, 0.0, 1.0], 2 * np.pi / 3),
    ([0.4, -1.2, 0.7], [1.0, 2.0, -0.5], 1.1),
    ([2.0, 0.5, -0.3], [0.0, 3.0, 0.0], -2.5),
])
def test_split_figure_draws_the_split(v, axis, angle):
    fig = plotting.space_split(v, axis, angle)
    drawn = lines_by_gid(fig)
    vec = np.asarray(v)
    k = np.asarray(axis) / np.linalg.norm(axis)
    par = k * (k @ vec)
    perp = vec - par
    turned = rodrigues.rotate(vec, axis, angle)

    def arrow(gid):
        start, stop = drawn[gid]
        return start, stop

    np.testing.assert_allclose(arrow("k"), [np.zeros(3), k], atol=1e-14)
    np.testing.assert_allclose(arrow("v"), [np.zeros(3), vec], atol=1e-14)
    np.testing.assert_allclose(arrow("v_par"), [np.zeros(3), par], atol=1e-14)
    start, stop = arrow("v_perp")
    np.testing.assert_allclose(start, par, atol=1e-14)
    np.testing.assert_allclose(stop - start, vec - k * (k @ vec), atol=1e-14)
    start, stop = arrow("k_cross_v_perp")
    np.testing.assert_allclose(stop - start, np.cross(k, vec), atol=1e-14)
    np.testing.assert_allclose(arrow("v_rot"), [np.zeros(3), turned], atol=1e-14)
    start, stop = arrow("v_rot_perp")
    np.testing.assert_allclose([start, stop], [par, turned], atol=1e-14)

    circle = drawn["circle"]
    radial = circle - par
    np.testing.assert_allclose(radial @ k, 0.0, atol=1e-13)          # in the plane across k
    np.testing.assert_allclose(np.linalg.norm(radial, axis=1), np.linalg.norm(perp),
                               rtol=1e-13)                            # radius |v_perp|
    # the circle passes through the tips of v and of the rotated vector
    assert np.linalg.norm(circle - vec, axis=1).min() < 1e-12
    gaps = np.linalg.norm(circle - turned, axis=1).min()
    assert gaps < 0.04 * np.linalg.norm(perp)
    arc = drawn["arc"]
    e_start = (arc[0] - par) / np.linalg.norm(arc[0] - par)
    e_stop = (arc[-1] - par) / np.linalg.norm(arc[-1] - par)
    turned_perp = turned - par
    np.testing.assert_allclose(e_start, perp / np.linalg.norm(perp), atol=1e-12)
    np.testing.assert_allclose(e_stop, turned_perp / np.linalg.norm(turned_perp), atol=1e-12)


def test_split_figure_labels_and_transparent_face():
    fig = plotting.space_split()
    texts = [t.get_text() for t in fig.axes[0].texts]
    for name in (r"$\mathbf{u}$", r"$\mathbf{v}$", r"$\mathbf{v}_\parallel$",
                 r"$\mathbf{v}_\perp$", r"$\mathbf{u}\times\mathbf{v}_\perp$", r"$\theta$"):
        assert name in texts
    assert fig.get_facecolor()[3] == 0.0  # transparent: the figure sits on the page, light or dark


def test_split_figure_for_a_vector_on_the_axis():
    fig = plotting.space_split([0.0, 0.0, 2.0], [0.0, 0.0, 1.0], 1.0)
    drawn = lines_by_gid(fig)
    np.testing.assert_allclose(drawn["v_rot"][1], [0.0, 0.0, 2.0], atol=1e-15)
    assert np.allclose(drawn["circle"], [0.0, 0.0, 2.0])
