"""The figures draw what the package computes."""

import numpy as np
import pytest
from matplotlib.figure import Figure

from rotors import planar, plotting


def arrow_tips(ax):
    return [complex(*a.xy) for a in ax.texts if hasattr(a, "xy") and a.arrow_patch is not None]


def test_unit_circle_marks_the_four_quarter_turns_on_the_circle():
    fig = plotting.unit_circle()
    assert isinstance(fig, Figure)
    ax = fig.axes[0]
    labels = [t.get_text() for t in ax.texts if t.get_text()]
    for text in ("0°: 1 + 0i", "90°: 0 + 1i", "180°: −1 + 0i", "270°: 0 − 1i"):
        assert text in labels
    points = next(line for line in ax.get_lines() if line.get_marker() == "o")
    np.testing.assert_allclose(points.get_xdata() + 1j * points.get_ydata(),
                               planar.rotor(np.radians([0, 90, 180, 270])), atol=1e-15)


@pytest.mark.parametrize("theta1, theta2", [(np.pi / 6, np.pi / 3), (2.5, 1.5), (-0.3, 0.1)])
def test_rotor_product_arrow_lands_at_the_sum_of_the_angles(theta1, theta2):
    ax = plotting.rotor_product(theta1, theta2).axes[0]
    p, q, pq = arrow_tips(ax)
    np.testing.assert_allclose([p, q, pq], planar.rotor([theta1, theta2, theta1 + theta2]), atol=1e-15)


def test_wrapped_angle_shows_the_jump_and_its_repair():
    motion = np.linspace(0, 4 * np.pi, 300)
    ax = plotting.wrapped_angle(motion).axes[0]
    wrapped, unwrapped = ax.get_lines()
    assert np.max(np.abs(np.diff(wrapped.get_ydata()))) > 300
    np.testing.assert_allclose(unwrapped.get_ydata(), np.degrees(motion), atol=1e-10)
