"""The figures added so that every chapter shows a picture at least every four screens: what
each draws is the package's numbers."""

import numpy as np
import pytest

from rotors import quaternion, rodrigues
from rotors import quaternion as qt
from rotors.book import plotting


def lines(fig):
    return {line.get_gid(): line for line in fig.axes[0].get_lines() if line.get_gid()}


def test_first_order_spiral_draws_both_products():
    drawn = lines(plotting.first_order_spiral(0.01, 10_000))
    first = drawn["first order"].get_xdata() + 1j * drawn["first order"].get_ydata()
    exact = drawn["exact"].get_xdata() + 1j * drawn["exact"].get_ydata()
    assert len(first) == len(exact) == 10_001 and first[0] == exact[0] == 1
    assert np.isclose(abs(first[-1]), np.sqrt(1 + 0.01**2) ** 10_000, rtol=1e-12)
    assert np.abs(np.abs(exact) - 1).max() < 1e-12
    assert np.all(np.diff(np.abs(first)) > 0)      # the spiral only ever moves outward
    end = drawn["first order end"]
    assert np.isclose(end.get_xdata()[0] + 1j * end.get_ydata()[0], first[-1])
    with pytest.raises(ValueError, match="step must be positive"):
        plotting.first_order_spiral(-0.1)


def test_perpendicular_turn_draws_the_plane_across_the_axis():
    v, axis, angle = np.array([1.0, 0.3, 1.5]), np.array([0.0, 0.0, 1.0]), 2 * np.pi / 3
    drawn = lines(plotting.perpendicular_turn(v, axis, angle))
    tip = {gid: drawn[gid].get_xydata()[-1] for gid in drawn}
    par, perp = rodrigues.decompose(v, axis)
    r = np.linalg.norm(perp)
    assert np.allclose(tip["v_perp"], [r, 0.0])
    assert np.allclose(tip["u_cross_v_perp"], [0.0, r])       # a quarter turn ahead
    assert np.allclose(tip["cos_part"], [r * np.cos(angle), 0.0])
    assert np.allclose(tip["sin_part"], r * np.array([np.cos(angle), np.sin(angle)]))
    turned = rodrigues.rotate(v, axis, angle) - par
    assert np.isclose(np.linalg.norm(tip["v_rot_perp"]), np.linalg.norm(turned))
    assert np.allclose(tip["v_rot_perp"], tip["sin_part"])   # the two terms add up to it
    circle = drawn["circle"].get_xydata()
    assert np.allclose(np.linalg.norm(circle, axis=1), r)
    arc = drawn["arc"].get_xydata()
    assert np.isclose(np.arctan2(arc[-1, 1], arc[-1, 0]), angle)
    with pytest.raises(ValueError, match="lies on the axis"):
        plotting.perpendicular_turn([0.0, 0.0, 2.0], axis)


def test_pure_products_draws_opposite_vector_parts():
    a, b = np.array([1.0, 0.2, 0.0]), np.array([0.3, 1.0, 0.0])
    fig = plotting.pure_products(a, b)
    tips = {gid: np.array(line.get_data_3d())[:, -1] for gid, line in lines(fig).items()}
    assert np.allclose(tips["a"], a) and np.allclose(tips["b"], b)
    assert np.allclose(tips["ab"], np.cross(a, b))
    assert np.allclose(tips["ba"], -np.cross(a, b))
    assert np.allclose(tips["ab"], quaternion.mul(np.r_[0, a], np.r_[0, b])[1:])
    texts = [t.get_text() for t in fig.axes[0].texts]
    assert any("−0.50" in t for t in texts), texts          # the scalar part, −a·b
    styles = {gid: lines(fig)[gid].get_linestyle() for gid in ("ab", "ba")}
    assert styles["ab"] != styles["ba"]                      # apart without their colour


def test_matrix_columns_are_the_turned_axes():
    q = qt.from_axis_angle([0.3, 0.2, 1.0], np.radians(75.0))
    drawn = lines(plotting.matrix_columns(q))
    R = qt.to_matrix(q)
    for j, name in enumerate("xyz"):
        assert np.allclose(np.array(drawn[f"e_{name}"].get_data_3d())[:, -1], np.eye(3)[j])
        tip = np.array(drawn[f"R e_{name}"].get_data_3d())[:, -1]
        assert np.allclose(tip, R[:, j])
        assert np.allclose(tip, qt.rotate(q, np.eye(3)[j]))   # where the sandwich sends e_j
    axis = np.array(drawn["axis"].get_data_3d())[:, -1]
    assert np.allclose(np.cross(axis, [0.3, 0.2, 1.0]), 0.0)


def test_exponential_series_closes_in_on_exp():
    u, angle = np.array([2.0, -3.0, 6.0]) / 7.0, 4.0
    drawn = lines(plotting.exponential_series(u, angle, 12))
    sums = drawn["partial sums"].get_xydata()
    assert len(sums) == 13 and np.allclose(sums[0], [1.0, 0.0])
    assert np.allclose(sums[1], [1.0, angle / 2])             # 1 + p
    assert np.allclose(sums[2], [1.0 - angle**2 / 8, angle / 2])
    limit = qt.exp(qt.pure(angle / 2 * u))
    star = drawn["limit"].get_xydata()[0]
    assert np.allclose(star, [limit[0], limit[1:] @ u])
    assert np.allclose(star, [np.cos(angle / 2), np.sin(angle / 2)])
    gaps = np.linalg.norm(sums - star, axis=1)
    assert gaps[-1] < 1e-4 and gaps[-1] < gaps[6] < gaps[3]   # the sums close in
    arc = drawn["arc"].get_xydata()
    assert np.allclose(arc[-1], star)


def test_constant_rate_trails_circle_the_world_rate():
    q0, w_b = qt.from_euler("ZYX", [0.4, 0.3, -0.2]), np.array([0.2, 0.5, 1.0])
    drawn = lines(plotting.constant_rate_trails(q0, w_b, 2.5))
    w_w = qt.rotate(q0, w_b)
    axis = np.array(drawn["world rate"].get_data_3d())[:, -1]
    assert np.allclose(np.cross(axis, w_w), 0.0, atol=1e-12)
    end = qt.mul(q0, qt.exp(qt.pure(w_b * 2.5 / 2)))
    for j, name in enumerate("xyz"):
        trail = np.array(drawn[f"trail {name}"].get_data_3d()).T
        along = trail @ (w_w / np.linalg.norm(w_w))
        assert np.ptp(along) < 1e-12                     # a circle about the world rate
        assert np.allclose(trail[0], qt.rotate(q0, np.eye(3)[j]))
        assert np.allclose(trail[-1], qt.rotate(end, np.eye(3)[j]))
        assert np.allclose(np.array(drawn[f"end {name}"].get_data_3d())[:, -1], trail[-1])
