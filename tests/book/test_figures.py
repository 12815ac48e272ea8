"""The figures draw what the package computes, and what the chapter says they draw."""

import functools

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import to_rgba
from matplotlib.figure import Figure

from rotors import planar
from rotors.book import plotting

FIGURES = {
    "wrapped_angle": lambda: plotting.wrapped_angle(np.linspace(0, 6 * np.pi, 400)),
    "unit_circle": plotting.unit_circle,
    "rotor_product": lambda: plotting.rotor_product(np.pi / 6, np.pi / 3),
}


def arrow_tips(ax):
    return [complex(*a.xy) for a in ax.texts if hasattr(a, "xy") and a.arrow_patch is not None]


def line(ax, gid):
    (found,) = [ln for ln in ax.get_lines() if ln.get_gid() == gid]
    return found


def labels(ax):
    return [t for t in ax.texts if t.get_text() and getattr(t, "arrow_patch", None) is None]


def extents(fig, artists):
    FigureCanvasAgg(fig).draw()
    renderer = fig.canvas.get_renderer()
    return [a.get_window_extent(renderer) for a in artists]


# --- every figure --------------------------------------------------------------------------------


@pytest.mark.parametrize("name", plotting.__all__)
def test_plotting_exports_only_functions_that_return_a_figure(name):
    """Computations live in rotors.quaternion and rotors.book.compare; plotting only draws."""
    import inspect
    import typing

    function = getattr(plotting, name)
    assert inspect.isfunction(function), name
    assert typing.get_type_hints(function)["return"] is Figure, name


@pytest.mark.parametrize("name", FIGURES)
def test_labels_stay_inside_the_axes_and_do_not_overlap(name):
    fig = FIGURES[name]()
    ax = fig.axes[0]
    texts = labels(ax)
    boxes = extents(fig, texts + [ax])
    frame = boxes.pop()
    for text, box in zip(texts, boxes):
        assert frame.x0 <= box.x0 and box.x1 <= frame.x1, f"{text.get_text()!r} leaves the axes"
        assert frame.y0 <= box.y0 and box.y1 <= frame.y1, f"{text.get_text()!r} leaves the axes"
    for i in range(len(boxes)):
        for j in range(i):
            assert not boxes[i].overlaps(boxes[j]), (texts[i].get_text(), texts[j].get_text())


# --- figure 1.1: the wrapped reading and np.unwrap of it -------------------------------------------


def test_wrapped_reading_is_planar_angle_broken_at_every_jump():
    motion = np.linspace(0, 4 * np.pi, 300)
    ax = plotting.wrapped_angle(motion).axes[0]
    reading = line(ax, "reading").get_ydata()
    shown = reading[~np.isnan(reading)]
    np.testing.assert_array_equal(shown, np.degrees(planar.angle(planar.rotor(motion))))
    assert shown.min() > -180 and shown.max() <= 180
    # a solid line, broken (NaN) at each of the two jumps, never joined across one
    assert np.count_nonzero(np.isnan(reading)) == 2
    steps = np.diff(reading)
    assert np.nanmax(np.abs(steps)) < 5
    assert line(ax, "reading").get_marker() in ("None", "", None)


def test_unwrapped_line_is_np_unwrap_of_the_reading_not_the_true_motion():
    # a motion that starts at three half turns: the first reading is 180 degrees, and unwrap
    # starts there, a full turn below the truth
    motion = np.linspace(3 * np.pi, 7 * np.pi, 300)
    ax = plotting.wrapped_angle(motion).axes[0]
    unwrapped = line(ax, "unwrapped").get_ydata()
    expected = np.degrees(np.unwrap(planar.angle(planar.rotor(motion))))
    np.testing.assert_allclose(unwrapped, expected, atol=1e-9)
    np.testing.assert_allclose(np.degrees(motion) - unwrapped, 360.0, atol=1e-9)


def test_angle_axis_is_ticked_at_multiples_of_180_with_dashed_edges():
    ax = plotting.wrapped_angle(np.linspace(0, 6 * np.pi, 400)).axes[0]
    ticks = ax.get_yticks()
    np.testing.assert_array_equal(ticks, 180.0 * np.arange(-1, 7))
    assert [t.get_text() for t in ax.get_yticklabels()][:3] == ["−180°", "0°", "180°"]
    edges = [ln for ln in ax.get_lines() if ln.get_gid() == "edge"]
    assert sorted(ln.get_ydata()[0] for ln in edges) == [-180.0, 180.0]
    assert all(ln.get_linestyle() == "--" for ln in edges)


# --- figure 1.2: the unit circle ------------------------------------------------------------------


def test_unit_circle_marks_the_four_quarter_turns_on_the_circle():
    ax = plotting.unit_circle().axes[0]
    texts = [t.get_text() for t in labels(ax)]
    for text in ("0°: 1 + 0i", "90°: 0 + 1i", "180°: −1 + 0i", "270°: 0 − 1i"):
        assert text in texts
    points = line(ax, "marks")
    np.testing.assert_allclose(points.get_xdata() + 1j * points.get_ydata(),
                               planar.rotor(np.radians([0, 90, 180, 270])), atol=1e-15)


@pytest.mark.parametrize("degrees", [35.0, 120.0, -50.0])
def test_example_arrow_is_at_plus_theta_with_its_legs_and_arc(degrees):
    theta = np.radians(degrees)
    ax = plotting.unit_circle(example_degrees=degrees).axes[0]
    (tip,) = [t for t in arrow_tips(ax) if abs(abs(t) - 1) < 1e-12]
    np.testing.assert_allclose(tip, np.cos(theta) + 1j * np.sin(theta), atol=1e-15)
    cos_leg, sin_leg = line(ax, "cos leg"), line(ax, "sin leg")
    # the cosine leg lies on the real axis, from 0, with (signed) length cos(theta)
    np.testing.assert_allclose(cos_leg.get_ydata(), [0.0, 0.0], atol=0)
    np.testing.assert_allclose(cos_leg.get_xdata(), [0.0, np.cos(theta)], atol=1e-15)
    # the sine leg is vertical, from the end of the cosine leg up (or down) to the tip
    np.testing.assert_allclose(sin_leg.get_xdata(), [np.cos(theta)] * 2, atol=1e-15)
    np.testing.assert_allclose(sin_leg.get_ydata(), [0.0, np.sin(theta)], atol=1e-15)
    arc = line(ax, "arc")
    z = arc.get_xdata() + 1j * arc.get_ydata()
    np.testing.assert_allclose(np.angle(z[[0, -1]]), [0.0, theta], atol=1e-12)
    assert [t.get_text() for t in labels(ax) if t.get_gid() == "arc label"] == [r"$\theta$"]


def test_no_line_is_hidden_under_a_leg():
    ax = plotting.unit_circle().axes[0]
    legs = {"cos leg", "sin leg"}
    paths = [(tuple(ln.get_xdata()), tuple(ln.get_ydata())) for ln in ax.get_lines() if len(ln.get_xdata())]
    for gid in legs:
        leg = line(ax, gid)
        assert paths.count((tuple(leg.get_xdata()), tuple(leg.get_ydata()))) == 1


def test_quarter_turn_labels_do_not_sit_on_the_axes():
    fig = plotting.unit_circle()
    ax = fig.axes[0]
    texts = [t for t in labels(ax) if "°:" in t.get_text()]
    boxes = extents(fig, texts)
    origin = ax.transData.transform((0.0, 0.0))
    for text, box in zip(texts, boxes):
        assert not box.y0 < origin[1] < box.y1, f"{text.get_text()!r} sits on the real axis"
        assert not box.x0 < origin[0] < box.x1, f"{text.get_text()!r} sits on the imaginary axis"


# --- figure 1.3: the product of two rotors --------------------------------------------------------


@pytest.mark.parametrize("theta1, theta2", [(np.pi / 6, np.pi / 3), (2.5, 1.5), (-0.3, 0.1)])
def test_rotor_product_arrow_lands_at_the_sum_of_the_angles(theta1, theta2):
    ax = plotting.rotor_product(theta1, theta2).axes[0]
    p, q, pq = arrow_tips(ax)
    np.testing.assert_allclose([p, q, pq], planar.rotor([theta1, theta2, theta1 + theta2]), atol=1e-15)


@pytest.mark.parametrize("theta1, theta2", [(np.pi / 6, np.pi / 3), (2.5, 1.5), (-0.3, 0.1)])
def test_the_second_arc_runs_from_theta1_to_theta1_plus_theta2(theta1, theta2):
    ax = plotting.rotor_product(theta1, theta2).axes[0]
    first, second = [ln for ln in ax.get_lines() if ln.get_gid() == "arc"]
    for arc, (start, stop) in ((first, (0.0, theta1)), (second, (theta1, theta1 + theta2))):
        z = arc.get_xdata() + 1j * arc.get_ydata()
        angles = np.unwrap(np.angle(z))
        np.testing.assert_allclose(angles[[0, -1]] - angles[0] + start, [start, stop], atol=1e-12)
        assert abs(np.angle(z[0] / planar.rotor(start))) < 1e-12
    assert abs(second.get_xdata()[0] + 1j * second.get_ydata()[0]) > abs(first.get_xdata()[0])


def test_the_arcs_are_labelled_with_the_angle_of_p_and_the_turn_of_q():
    ax = plotting.rotor_product(np.pi / 6, np.pi / 3).axes[0]
    assert [t.get_text() for t in labels(ax) if t.get_gid() == "arc label"] == ["30°", "+60°"]
    ax = plotting.rotor_product(np.radians(100), np.radians(-40)).axes[0]
    assert [t.get_text() for t in labels(ax) if t.get_gid() == "arc label"] == ["100°", "−40°"]


# --- every figure of the book, as a reader sees it: on a phone and on either theme ----------------
# One call of each plotting function, with arguments like the chapter's.


def _every_figure():
    from rotors import quaternion as qt
    from rotors.book import compare

    z = [0.0, 0.0, 1.0]
    q0, q1 = qt.from_euler("ZYX", [0.3, -0.2, 0.4]), qt.from_euler("ZYX", [2.2, 0.6, -0.9])
    t = np.linspace(0.0, 2.0, 21)
    truth = qt.from_axis_angle(z, t)
    keys = qt.from_euler("ZYX", [[0, 0, 0], [1.0, 0.3, 0], [1.5, -0.4, 0.8], [2.5, 0, 0.2]])
    return {
        "unit_circle": plotting.unit_circle,
        "rotor_product": lambda: plotting.rotor_product(np.pi / 6, np.pi / 3),
        "wrapped_angle": lambda: plotting.wrapped_angle(np.linspace(0, 6 * np.pi, 400)),
        "space_split": lambda: plotting.space_split([1.0, 0.3, 1.5], z, 2 * np.pi / 3),
        "hamilton_cycle": plotting.hamilton_cycle,
        "fourth_dimension_leak": lambda: plotting.fourth_dimension_leak((0.6, 0.0, 0.8), z),
        "left_right_turn": lambda: plotting.left_right_turn((1.0, 0.0, 0.5), z, np.pi / 4),
        "two_reflections": lambda: plotting.two_reflections(np.radians(35.0)),
        "two_planes": lambda: plotting.two_planes(np.radians(40.0)),
        "double_cover": lambda: plotting.double_cover((2.0, 3.0, 6.0)),
        "matrix_to_quaternion_error": lambda: plotting.matrix_to_quaternion_error((2.0, 3.0, 6.0)),
        "gimbal_lock": plotting.gimbal_lock,
        "interpolation_plane": lambda: plotting.interpolation_plane(q0, q1),
        "interpolation_speed": lambda: plotting.interpolation_speed(q0, q1),
        "short_path": lambda: plotting.short_path(qt.from_axis_angle(z, np.radians(170.0)),
                                                  qt.from_axis_angle(z, np.radians(190.0))),
        "squad_rates": lambda: plotting.squad_rates(keys, samples_per_segment=50),
        "small_angle_error": lambda: plotting.small_angle_error(np.logspace(-4, 0, 33)),
        "gyro_integration": lambda: plotting.gyro_integration(
            t, truth, {"a": truth * 1.01, "b": qt.from_axis_angle(z, 1.1 * t)}),
        "readback_figure": plotting.readback_figure,
        "error_axes": lambda: plotting.error_axes(qt.from_euler("ZYX", [1.2, 0.4, -0.3]),
                                                  qt.from_euler("ZYX", [1.25, 0.37, -0.28])),
        "turns_do_not_commute": plotting.turns_do_not_commute,
        "double_cover_body": plotting.double_cover_body,
        "gimbal_axes": plotting.gimbal_axes,
        "nose_paths": lambda: plotting.nose_paths(keys),
        "cover_picture": plotting.cover_picture,
        "first_order_spiral": plotting.first_order_spiral,
        "perpendicular_turn": plotting.perpendicular_turn,
        "pure_products": plotting.pure_products,
        "exponential_series": plotting.exponential_series,
        "constant_rate_trails": lambda: plotting.constant_rate_trails(q0, [0.2, 0.5, 1.0], 2.5),
        "matrix_columns": lambda: plotting.matrix_columns(qt.from_axis_angle(z, 1.3)),
        "drift_figure": lambda: plotting.drift_figure(
            compare.drift_experiment(steps=2000, every=100),
            compare.repair_errors(np.logspace(-8, -2, 4), samples=20)),
    }


EVERY_FIGURE = _every_figure()


@functools.lru_cache(maxsize=None)
def shared_figure(name: str) -> Figure:
    """``EVERY_FIGURE[name]()``, drawn once in a test process: the checks of every figure below
    only read it (and render it on a canvas of their own), so they share one copy."""
    return EVERY_FIGURE[name]()
PHONE_COLUMN_PX = 340  # the width of a figure on a 390 px wide phone (as _style measured it)
SMALLEST_TEXT_PX = 9.0  # the smallest text a figure may show there, in CSS pixels


def relative_luminance(color) -> float:
    rgb = np.array(to_rgba(color)[:3])
    linear = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    return float(linear @ [0.2126, 0.7152, 0.0722])


def contrast(a, b) -> float:
    """The WCAG contrast ratio of two colours, from 1 (the same) to 21 (black on white)."""
    dark, light = sorted([relative_luminance(a), relative_luminance(b)])
    return (light + 0.05) / (dark + 0.05)


def test_every_plotting_function_is_checked_here():
    assert sorted(EVERY_FIGURE) == sorted(plotting.__all__)


def drawn_text_boxes(fig) -> list[tuple[str, object]]:
    """(text, box in pixels) of every text a draw of ``fig`` puts on the canvas: tick labels
    outside the view, texts clipped away and empty strings are left out; an annotation's box
    is its text's alone, without the arrow."""
    import matplotlib.text as mtext

    drawn = []
    draw = mtext.Text.draw

    def record(text, renderer):
        draw(text, renderer)
        if text.get_visible() and text.get_text().strip():
            box = mtext.Text.get_window_extent(text, renderer)
            clip = text.get_clip_box() if text.get_clip_on() else None
            if clip is None or box.overlaps(clip):
                drawn.append((text.get_text(), box))

    mtext.Text.draw = record
    try:
        FigureCanvasAgg(fig).draw()
    finally:
        mtext.Text.draw = draw
    return drawn


@pytest.mark.parametrize("name", sorted(EVERY_FIGURE))
def test_no_two_texts_of_a_figure_overlap_and_none_leaves_it(name):
    """Tick labels, axis labels, titles, legends and the labels at arrow tips, as drawn: no two
    share a pixel (1 px of their boxes' edges aside), and every one lies on the figure."""
    fig = shared_figure(name)
    drawn = drawn_text_boxes(fig)
    width, height = fig.bbox.width, fig.bbox.height
    for text, box in drawn:
        assert box.x0 >= -0.5 and box.y0 >= -0.5, f"{text!r} leaves the figure"
        assert box.x1 <= width + 0.5 and box.y1 <= height + 0.5, f"{text!r} leaves the figure"
    for i, (text, box) in enumerate(drawn):
        for other, other_box in drawn[:i]:
            assert not box.padded(-1).overlaps(other_box.padded(-1)), (text, other)


@pytest.mark.parametrize("name", sorted(EVERY_FIGURE))
def test_figure_text_is_legible_on_a_phone(name):
    """The book shows a figure at the column's width: on a phone (340 px) its smallest text,
    scaled down with it, must stay at least 9 px high (the browser test measures the same on
    the built pages)."""
    fig = shared_figure(name)
    FigureCanvasAgg(fig).draw()
    # the SVG's width at 96 CSS px per inch, as saved: cropped to what it draws, 0.1 in round it
    shown = max(fig.get_figwidth(), fig.get_tightbbox(fig.canvas.get_renderer()).width + 0.2)
    natural_px = shown * 96.0
    scale = min(1.0, PHONE_COLUMN_PX / natural_px)
    from matplotlib.text import Text
    hidden = {id(label) for ax in fig.axes if not ax.axison  # tick labels of an axes turned off
              for axis in ax._axis_map.values() for label in axis.get_ticklabels()}
    small = sorted({(round(t.get_fontsize() * 96.0 / 72.0 * scale, 1), t.get_text()[:30])
                    for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip()
                    and id(t) not in hidden
                    and t.get_fontsize() * 96.0 / 72.0 * scale < SMALLEST_TEXT_PX})
    assert small == [], f"{fig.get_figwidth():.1f} in wide: text below {SMALLEST_TEXT_PX} px"


@pytest.mark.parametrize("name", sorted(EVERY_FIGURE))
def test_figures_are_drawn_on_a_transparent_face_in_ink_for_both_pages(name):
    """Every figure sits on the page itself, light or dark (no pale slab in the dark theme):
    its face and its panels' faces are transparent, every text is grey or a colour of the
    vocabulary, and every line that stands for data (a legend entry or a gid) keeps a contrast
    of at least 2.4:1 against the white page and against the dark one."""
    from rotors.book import _style

    fig = shared_figure(name)
    assert to_rgba(fig.get_facecolor())[3] == 0.0
    pages = ("white", _style.DARK_PAGE)
    faint = []
    for ax in fig.axes:
        assert to_rgba(ax.get_facecolor())[3] == 0.0 or not ax.patch.get_visible()
        for ln in ax.get_lines():
            if ln.get_label().startswith("_") and not ln.get_gid():
                continue  # guides: grids, zero lines, marks
            if ln.get_zorder() <= 0:
                continue  # drawn beneath the data on purpose (pale guides)
            for page in pages:
                ratio = contrast(ln.get_color(), page)
                if ratio < 2.4:
                    faint.append((ln.get_label(), ln.get_gid(), ln.get_color(), page,
                                  round(ratio, 2)))
    from matplotlib.text import Text
    for text in fig.findobj(Text):
        if text.get_visible() and text.get_text().strip():
            for page in pages:
                if contrast(text.get_color(), page) < 2.4:
                    faint.append((text.get_text()[:20], text.get_color(), page))
    assert faint == []


@pytest.mark.parametrize("name", ["gimbal_lock"])
def test_the_nine_matrix_entries_differ_in_hue_or_in_lightness_and_dash(name):
    """Figure 7.2: nine curves in a panel; the row of an entry is its hue, the column
    its lightness and dash, each colour at least 3:1 against the face."""
    import colorsys

    fig = shared_figure(name)
    ax = fig.axes[-1]
    entries = {ln.get_label(): ln for ln in ax.get_lines() if ln.get_label().startswith("$R_")}
    assert len(entries) == 9
    from rotors.book import _style

    for label, ln in entries.items():
        for page in ("white", _style.DARK_PAGE):  # the figure's face is transparent
            assert contrast(ln.get_color(), page) >= 3.0, label
    for a, la in entries.items():
        for b, lb in entries.items():
            if a >= b:
                continue
            ha, lum_a, _ = colorsys.rgb_to_hls(*to_rgba(la.get_color())[:3])
            hb, lum_b, _ = colorsys.rgb_to_hls(*to_rgba(lb.get_color())[:3])
            hue_gap = min(abs(ha - hb), 1 - abs(ha - hb)) * 360
            if a[4] != b[4]:  # different rows ($R_{rc}$): different hues (bluish green and
                assert hue_gap > 45, (a, b)  # blue are 52° apart; test_colours checks CVD)
            else:  # one row: lighter along the row, another dash
                assert abs(relative_luminance(la.get_color())
                           - relative_luminance(lb.get_color())) > 0.04, (a, b)
                assert la._unscaled_dash_pattern != lb._unscaled_dash_pattern, (a, b)
    # the legend reads as the matrix: R11 R12 R13 on its first row
    legend = fig.legends[0] if fig.legends else ax.get_legend()
    texts = [t.get_text() for t in legend.get_texts()]
    assert texts[:3] == ["$R_{11}$", "$R_{21}$", "$R_{31}$"]  # filled column by column
    assert legend._ncols == 3


# --- figure 6.1: the double cover, as two distances -----------------------------------------------


def test_double_cover_shows_the_matrix_home_while_q_is_at_minus_q0():
    """The bottom panel: |q(t) - q(0)| and |R(t) - I| against t; at 2 pi the first is 2 (q is
    -q(0)) and the second 0, at 4 pi both are 0; the two curves are labelled on the panel."""
    from rotors import quaternion as qt

    fig = plotting.double_cover((2.0, 3.0, 6.0))
    bottom = fig.axes[1]
    t, q_far = line(bottom, "quaternion distance").get_data()
    t2, R_far = line(bottom, "matrix distance").get_data()
    np.testing.assert_array_equal(t, t2)
    k = np.array([2.0, 3.0, 6.0]) / 7.0
    q = np.concatenate([np.cos(t / 2)[:, None], k * np.sin(t / 2)[:, None]], axis=1)
    np.testing.assert_allclose(q_far, np.linalg.norm(q - q[0], axis=1), atol=1e-15)
    np.testing.assert_allclose(R_far, np.linalg.norm(qt.to_matrix(q) - np.eye(3), axis=(1, 2)),
                               atol=1e-14)
    np.testing.assert_allclose(q_far, 2 * np.abs(np.sin(t / 4)), atol=1e-14)
    np.testing.assert_allclose(R_far, 2 * np.sqrt(2) * np.abs(np.sin(t / 2)), atol=1e-14)
    at = np.argmin(np.abs(t - 2 * np.pi))
    assert abs(q_far[at] - 2.0) < 1e-12 and R_far[at] < 1e-12
    assert q_far[-1] < 1e-12 and R_far[-1] < 1e-12
    dots = line(bottom, "at 2π")
    np.testing.assert_allclose(dots.get_xdata(), [2 * np.pi] * 2)
    np.testing.assert_allclose(dots.get_ydata(), [2.0, 0.0], atol=1e-12)
    # two curves, told apart by colour and line style, each labelled where it makes the point
    assert line(bottom, "quaternion distance").get_linestyle() != line(
        bottom, "matrix distance").get_linestyle()
    texts = [t for t in bottom.texts if t.get_gid() in ("quaternion label", "matrix label")]
    assert len(texts) == 2 and "q = -q(0)" in texts[0].get_text()
    assert "R = I" in texts[1].get_text()
    a, b = extents(fig, texts)
    assert not a.overlaps(b)
    assert bottom.get_ylim()[0] == 0.0
    assert len(bottom.get_lines()) < 6, "no longer nine overlapping entries"


# --- figure 9.2: the small-angle form's two errors and their leading terms ------------------------


def test_small_angle_error_draws_four_curves_that_are_seen_apart():
    """Measured errors as hollow markers, leading terms as lines of two dashes, labelled at
    their ends; the lower panel divides each error by its leading term."""
    theta = np.logspace(-4, 0, 33)
    fig = plotting.small_angle_error(theta)
    top, bottom = fig.axes
    distance, angle = line(top, "quaternion distance"), line(top, "rotation angle error")
    square, cube = line(top, r"guide $\theta^2/8$"), line(top, r"guide $\theta^3/12$")
    np.testing.assert_allclose(square.get_ydata(), theta**2 / 8)
    np.testing.assert_allclose(cube.get_ydata(), theta**3 / 12)
    for measured in (distance, angle):
        assert measured.get_linestyle() == "None" and measured.get_markerfacecolor() == "none"
    assert square.get_linestyle() != cube.get_linestyle()
    assert distance.get_marker() != angle.get_marker()
    # the ratios: 1 for small angles, the angle's falls away near 1 rad
    ratio_q = line(bottom, "quaternion distance ratio").get_ydata()
    ratio_a = line(bottom, "rotation angle error ratio").get_ydata()
    np.testing.assert_allclose(ratio_q, distance.get_ydata() / (theta**2 / 8))
    np.testing.assert_allclose([ratio_q[:10], ratio_a[:10]], 1.0, atol=1e-6)
    assert ratio_a[-1] < 0.9 < ratio_q[-1]
    guide_labels = [t for t in top.texts if t.get_gid() == "guide label"]
    assert [t.get_text() for t in guide_labels] == [r"$\theta^2/8$", r"$\theta^3/12$"]
    a, b = extents(fig, guide_labels)
    assert not a.overlaps(b)


# --- figure 8.2: angular speed along the interpolations --------------------------------------------


def test_interpolation_speed_axis_starts_at_zero_and_shows_every_curve():
    fig = EVERY_FIGURE["interpolation_speed"]()
    ax = fig.axes[0]
    bottom, top = ax.get_ylim()
    assert bottom == 0.0, "a truncated speed axis exaggerates the differences"
    assert all(0.0 < ln.get_ydata().max() < top for ln in ax.get_lines())


@pytest.mark.parametrize("name", sorted(EVERY_FIGURE))
def test_the_series_of_each_figure_stay_apart_for_colour_blind_readers(name):
    """The series a reader must tell apart, as test_colours.py defines them and the colour
    vocabulary promises."""
    from .test_colours import clashes

    assert clashes(shared_figure(name)) == []


@pytest.mark.parametrize("name", sorted(EVERY_FIGURE))
def test_titles_state_an_idea_not_a_read_out(name):
    """A title says what the picture shows; measured numbers (decimals, exponents) belong to
    the caption, printed by the cell, or to a note on the picture."""
    import re

    fig = shared_figure(name)
    titles = [ax.get_title(loc) for ax in fig.axes for loc in ("left", "center", "right")]
    titles += [fig._suptitle.get_text()] if fig._suptitle is not None else []
    read_outs = [t for t in titles if re.search(r"\d\.\d|\d[eE][-+]?\d|err", t)]
    assert read_outs == []


def test_labels_of_tips_that_meet_on_the_screen_are_drawn_apart_and_near_them():
    from rotors.book._tip_labels import label_tips

    fig = Figure(figsize=(4, 4))
    ax = fig.add_subplot(projection="3d")
    tips = np.array([[1.0, 0.0, 0.0], [1.0, 0.0, 0.02], [1.0, 0.02, 0.0], [0.0, 0.0, 1.0]])
    label_tips(ax, tips, ["first", "second", "third", "up"], ["C0", "C1", "C2", "C3"])
    drawn = drawn_text_boxes(fig)
    boxes = {text: box for text, box in drawn if text in ("first", "second", "third", "up")}
    assert len(boxes) == 4
    names = list(boxes)
    for i in range(4):
        for j in range(i):
            assert not boxes[names[i]].overlaps(boxes[names[j]]), (names[i], names[j])
    from mpl_toolkits.mplot3d import proj3d

    x, y, _ = proj3d.proj_transform(*tips.T, ax.get_proj())
    screen = ax.transData.transform(np.column_stack([x, y]))
    for name, tip in zip(["first", "second", "third", "up"], screen):
        box = boxes[name]
        gap = np.hypot(max(box.x0 - tip[0], 0, tip[0] - box.x1), max(box.y0 - tip[1], 0, tip[1] - box.y1))
        assert gap < 60, (name, gap)  # next to its tip, not thrown across the figure
