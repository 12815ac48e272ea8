"""One colour vocabulary (rotors.book._style), kept apart under colour-blindness.

Each figure and animation of the book is drawn; in each panel the series a reader must tell
apart (every line with a legend entry or a name, and every body axis) are compared pairwise:
two series with the same line style and marker must differ by a CIELAB distance of at least
:data:`APART` as seen with normal vision and under simulated deuteranopia and protanopia
(Machado et al. 2009, severity 1). The vocabulary itself is checked against the dark page.
The figures' check runs in test_figures.py, on the copy of each figure its other checks share.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from matplotlib.colors import to_hex, to_rgb
from matplotlib.lines import Line2D

from rotors import quaternion
from rotors.book import _style, animations

APART = 12.0  # CIE76 Delta E: two lines told apart at a glance
VISIONS = ("none", "deuteranopia", "protanopia")


def grey(colour) -> bool:
    r, g, b = to_rgb(colour)
    return max(r, g, b) - min(r, g, b) < 0.02


def series(ax) -> list[Line2D]:
    """The lines of a panel a reader tells apart: named in the legend, or named by a gid and
    drawn in a colour (grey lines with a gid are guides: circles, cursors, axis lines)."""
    found = []
    for line in ax.get_lines():
        label, gid = line.get_label(), line.get_gid() or ""
        if (label and not label.startswith("_")) or (gid and not grey(line.get_color())):
            found.append(line)
    return found


def look(line: Line2D) -> tuple:
    """What tells a line apart without its colour: its dash pattern and its marker."""
    offset, dashes = line._unscaled_dash_pattern  # matplotlib names every custom dash "--"
    marker = line.get_marker()
    return (line.get_linestyle() if dashes is None else tuple(dashes),
            "none" if marker in (None, "None", "", " ") else marker)


def clashes(fig) -> list[str]:
    """Pairs of series in one panel that share a look and whose colours merge for some vision."""
    found = []
    for ax in fig.axes:
        for a, b in itertools.combinations(series(ax), 2):
            ca, cb = to_hex(a.get_color()), to_hex(b.get_color())
            if look(a) != look(b) or ca == cb:
                continue  # a line style tells them apart, or they are one series in parts
            for vision in VISIONS:
                d = _style.difference(ca, cb, vision)
                if d < APART:
                    found.append(f"{a.get_label() or a.get_gid()} {ca} / {b.get_label() or b.get_gid()} "
                                 f"{cb}: {d:.1f} ({vision})")
    return found


Q0 = quaternion.from_euler("ZYX", [0.3, -0.2, 0.4])
Q1 = quaternion.from_euler("ZYX", [2.2, 0.6, -0.9])
MOVIES = {
    "unit_circle_rotor": lambda: animations.unit_circle_rotor(np.pi / 6, frames=2),
    "rodrigues_sweep": lambda: animations.rodrigues_sweep([1.0, 0.3, 1.5], [0, 0, 1.0], frames=2),
    "left_product_leak": lambda: animations.left_product_leak((0.6, 0, 0.8), (0, 0, 1.0), frames=2),
    "sandwich_double_angle": lambda: animations.sandwich_double_angle((0.6, 0, 0.8), (0, 0, 1.0),
                                                                      frames=2),
    "double_cover": lambda: animations.double_cover((2.0, 3.0, 6.0), frames=2),
    "gimbal_lock": lambda: animations.gimbal_lock(frames=2),
    "interpolation_race": lambda: animations.interpolation_race(Q0, Q1, frames=3),
    "gyro_drift": lambda: animations.gyro_drift(frames=2),
    "readback_near_lock": lambda: animations.readback_near_lock((0.1, 1.0, 0.0), frames=2),
}


def test_every_animation_is_checked_here():
    assert sorted(MOVIES) == sorted(set(animations.__all__) - {"Animation"})


@pytest.mark.parametrize("name", sorted(MOVIES))
def test_the_series_of_each_animation_stay_apart_for_colour_blind_readers(name):
    movie = MOVIES[name]()
    movie.draw_frame(movie.still)
    assert clashes(movie.figure) == []


def test_the_axes_are_red_green_blue_and_the_products_differ_in_hue_and_line_style():
    assert _style.AXES == (_style.X, _style.Y, _style.Z)
    for colour, hue in zip(_style.AXES, (0, 1, 2)):  # the largest channel: red, green, blue
        rgb = np.array(_style.simulated(colour, "none"))
        assert rgb.argmax() == hue, colour
    assert _style.LEFT["ls"] != _style.RIGHT["ls"]
    for vision in VISIONS:
        assert _style.difference(_style.LEFT["color"], _style.RIGHT["color"], vision) > 20, vision
        for a, b in itertools.combinations(_style.AXES, 2):
            assert _style.difference(a, b, vision) > APART, (a, b, vision)
        parts = (_style.V, _style.V_PAR, _style.V_PERP, _style.ROTATED)
        for a, b in itertools.combinations(parts, 2):
            assert _style.difference(a, b, vision) > APART, (a, b, vision)


def test_what_is_drawn_on_a_transparent_face_reads_on_both_pages():
    """Non-text contrast (WCAG, 3:1) against the white page and the dark one."""
    drawn = [*_style.AXES, _style.V, _style.V_PAR, _style.V_PERP, _style.ROTATED, _style.AXIS,
             _style.LEFT["color"], _style.RIGHT["color"], *_style.SERIES, _style.TEXT]
    for colour in drawn:
        assert _style.contrast(colour, "white") >= 3.0, colour
        assert _style.contrast(colour, _style.DARK_PAGE) >= 3.0, colour


def test_the_machado_matrices_keep_white_and_grey():
    for vision in ("deuteranopia", "protanopia"):
        assert np.allclose(_style.simulated("white", vision), 1.0, atol=2e-3)
        assert np.allclose(np.array(_style.MACHADO_2009[vision]).sum(axis=1), 1.0, atol=1e-3)
    assert _style.difference("#D55E00", "#009E73", "none") > 50
    # red and green of matplotlib's default cycle merge for a deuteranope: the test can fail
    assert _style.difference("#d62728", "#2ca02c", "deuteranopia") < APART
