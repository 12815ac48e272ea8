"""Chapter 10, choosing a representation: its theorems stated on their own and perturbed versions
rejected; the figures against the numbers they claim to draw. The measurements themselves
(rotors.book.compare) are tested in tests/book/test_compare.py."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from matplotlib.colors import to_rgba
from sympy.algebras.quaternion import Quaternion

from rotors import symbolic
from rotors.book import compare, plotting
from rotors import quaternion as qt

S, X, Y, Z, LAM, AL, BE = sp.symbols("s x y z lambda alpha beta", real=True)
U, V, W = symbolic.vector("u"), symbolic.vector("v"), symbolic.vector("w")


# --- thm-choosing-rotate ----------------------------------------------------------------------

def _sandwich():
    q = symbolic.quaternion(S, U)
    return q * symbolic.quaternion(0, V) * q.conjugate()


def _short(t_factor=2, s_sign=1):
    t = t_factor * U.cross(V)
    return symbolic.quaternion(0, V + s_sign * S * t + U.cross(t))


def test_rotate_formula():
    assert symbolic.is_identity(_sandwich(), _short(), unit=[Quaternion(S, *U)])


@pytest.mark.parametrize("wrong", ["no unit", "t without 2", "s sign"])
def test_rotate_formula_perturbed(wrong):
    unit = [Quaternion(S, *U)]
    if wrong == "no unit":
        assert not symbolic.is_identity(_sandwich(), _short())
    elif wrong == "t without 2":
        assert not symbolic.is_identity(_sandwich(), _short(t_factor=1), unit=unit)
    else:
        assert not symbolic.is_identity(_sandwich(), _short(s_sign=-1), unit=unit)


def test_rotate_formula_matches_package():
    rng = np.random.default_rng(1)
    q, v = qt.normalize(rng.normal(size=(50, 4))), rng.normal(size=(50, 3))
    t = 2 * np.cross(q[:, 1:], v)
    short = v + q[:, :1] * t + np.cross(q[:, 1:], t)
    assert np.abs(short - qt.rotate(q, v)).max() < 1e-14


# --- thm-choosing-gibbs -----------------------------------------------------------------------

def _rotor(angle, axis):
    return symbolic.quaternion(sp.cos(angle / 2), axis * sp.sin(angle / 2))


def _gibbs(q):
    return sp.Matrix([q.b, q.c, q.d]) / q.a


def test_gibbs_rule():
    g, h = sp.tan(AL / 2) * U, sp.tan(BE / 2) * W
    rule = (g + h + g.cross(h)) / (1 - g.dot(h))
    assert symbolic.is_identity(_gibbs(_rotor(AL, U) * _rotor(BE, W)), rule, unit=[U, W])
    assert symbolic.is_identity(_gibbs(_rotor(AL, U) * _rotor(BE, U)), sp.tan((AL + BE) / 2) * U,
                                unit=[U])


@pytest.mark.parametrize("wrong", ["sum", "cross reversed", "dot sign", "different axes add"])
def test_gibbs_rule_perturbed(wrong):
    g, h = sp.tan(AL / 2) * U, sp.tan(BE / 2) * W
    lhs = _gibbs(_rotor(AL, U) * _rotor(BE, W))
    rhs = {
        "sum": (g + h) / (1 - g.dot(h)),
        "cross reversed": (g + h - g.cross(h)) / (1 - g.dot(h)),
        "dot sign": (g + h + g.cross(h)) / (1 + g.dot(h)),
        "different axes add": sp.tan((AL + BE) / 2) * U,
    }[wrong]
    assert not symbolic.is_identity(lhs, rhs, unit=[U, W])


def test_gibbs_rule_numerically_with_package():
    rng = np.random.default_rng(2)
    q1, q2 = qt.from_rotvec(rng.normal(size=(2, 100, 3)))
    g, h = q1[:, 1:] / q1[:, :1], q2[:, 1:] / q2[:, :1]
    rule = (g + h + np.cross(g, h)) / (1 - np.sum(g * h, axis=1, keepdims=True))
    p = qt.mul(q1, q2)
    assert np.allclose(p[:, 1:] / p[:, :1], rule, rtol=1e-10, atol=1e-12)


# --- thm-choosing-scale -----------------------------------------------------------------------

def _matrix(s, x, y, z, f):
    return sp.Matrix([[1 - f * (y**2 + z**2), f * (x * y - s * z), f * (x * z + s * y)],
                      [f * (x * y + s * z), 1 - f * (x**2 + z**2), f * (y * z - s * x)],
                      [f * (x * z - s * y), f * (y * z + s * x), 1 - f * (x**2 + y**2)]])


def _M(s, x, y, z, numerator=2):
    return _matrix(s, x, y, z, numerator / (s**2 + x**2 + y**2 + z**2))


def _P(s, x, y, z):
    return _matrix(s, x, y, z, 2)


def test_scale_invariance():
    plain, scaled = (S, X, Y, Z), (LAM * S, LAM * X, LAM * Y, LAM * Z)
    assert symbolic.is_identity(_M(*scaled), _M(*plain))
    assert symbolic.is_identity(_M(*plain), _P(*plain), unit=[Quaternion(*plain)])
    assert symbolic.is_identity(_P(*scaled), sp.eye(3) + LAM**2 * (_P(*plain) - sp.eye(3)))


@pytest.mark.parametrize("wrong", ["P invariant", "f = 1/|q|^2", "P without unit", "lambda not squared"])
def test_scale_invariance_perturbed(wrong):
    plain, scaled = (S, X, Y, Z), (LAM * S, LAM * X, LAM * Y, LAM * Z)
    unit = [Quaternion(*plain)]
    if wrong == "P invariant":
        assert not symbolic.is_identity(_P(*scaled), _P(*plain), unit=unit)
    elif wrong == "f = 1/|q|^2":
        assert not symbolic.is_identity(_M(*plain, numerator=1), _P(*plain), unit=unit)
    elif wrong == "P without unit":
        assert not symbolic.is_identity(_M(*plain), _P(*plain))
    else:
        assert not symbolic.is_identity(_P(*scaled), sp.eye(3) + LAM * (_P(*plain) - sp.eye(3)))


def test_to_matrix_is_scale_invariant_numerically():
    rng = np.random.default_rng(3)
    q = rng.normal(size=(100, 4))
    lam = rng.uniform(0.1, 10.0, size=(100, 1)) * rng.choice([-1.0, 1.0], size=(100, 1))
    assert np.abs(qt.to_matrix(lam * q) - qt.to_matrix(q)).max() < 1e-14
    assert np.abs(qt.to_matrix(q) - qt.to_matrix(qt.normalize(q))).max() < 1e-14


# --- the figures of the measurements (the measurements: tests/book/test_compare.py) -----------

ANGLES = np.linspace(0.0, 2 * np.pi, 361)


def test_readback_figure_draws_the_readback():
    fig = plotting.readback_figure()
    values = compare.readback(ANGLES)
    assert to_rgba(fig.get_facecolor())[3] == 0.0  # transparent: on the page, light or dark
    axes = fig.axes
    assert len(axes) == 4
    for ax, (name, v) in zip(axes, values.items()):
        lines = [line for line in ax.get_lines() if line.get_gid() == name]
        assert len(lines) == v.shape[1], name
        assert to_rgba(ax.get_facecolor())[3] == 0.0
        scale = np.degrees(1.0) if name == "Euler angles" else 1.0
        for line, column in zip(lines, v.T):
            y = line.get_ydata()
            assert np.allclose(y[~np.isnan(y)], scale * column)
        gaps = sum(int(np.isnan(line.get_ydata()).sum()) for line in lines)
        assert (gaps == 0) == (name == "matrix"), name
    assert list(axes[-1].get_xticks()) == [0, 90, 180, 270, 360]


def test_drift_figure_draws_its_data():
    chain = compare.drift_experiment(steps=2000, every=100)
    repair = compare.repair_errors(np.logspace(-8, -2, 4), samples=20)
    fig = plotting.drift_figure(chain, repair)
    top, middle, bottom = fig.axes
    assert to_rgba(fig.get_facecolor())[3] == 0.0  # transparent: on the page, light or dark
    ortho = next(line for line in top.get_lines() if line.get_gid() == "orthogonality")
    assert np.array_equal(ortho.get_xdata(), chain["step"])
    assert np.array_equal(ortho.get_ydata(), chain["orthogonality"])
    for name in ("matrix, Gram-Schmidt", "matrix, SVD", "quaternion, normalised"):
        line = next(line for line in middle.get_lines() if line.get_gid() == name)
        assert np.array_equal(line.get_ydata(), np.maximum(chain[name], 1e-17))
    gs = next(line for line in bottom.get_lines() if line.get_gid() == "Gram-Schmidt")
    assert np.array_equal(gs.get_xdata(), repair["matrix error"])
    assert np.array_equal(gs.get_ydata(), repair["Gram-Schmidt"])
