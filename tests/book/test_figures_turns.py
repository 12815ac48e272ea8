"""The figures of a turning body (rotors.book._figures_turns): what each draws is the rotation.

Poses are checked against scipy; lines are read back from the figures by their gids.
"""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.spatial.transform import Rotation

from rotors import quaternion
from rotors.book import _style, plotting


def lines(fig, gid):
    return [line for ax in fig.axes for line in ax.get_lines() if line.get_gid() == gid]


def tip(line):
    return np.array([c[-1] for c in line.get_data_3d()])


def test_two_turns_in_both_orders_end_in_different_poses():
    fig = plotting.turns_do_not_commute()
    z90, y90 = Rotation.from_euler("z", 90, degrees=True), Rotation.from_euler("y", 90, degrees=True)
    ends = [(y90 * z90).as_matrix(), (z90 * y90).as_matrix()]  # world turns: the later on the left
    for ax, end in zip(fig.axes, ends):
        for n, name in enumerate("xyz"):
            (line,) = [l for l in ax.get_lines() if l.get_gid() == f"end {name}"]
            assert_allclose(tip(line), 1.05 * end[:, n], atol=1e-15)
            assert line.get_color() == _style.AXES[n]
    assert not np.allclose(ends[0], ends[1])


def test_gimbal_axes_are_the_carried_axes_and_lock_at_ninety():
    fig = plotting.gimbal_axes("ZYX", 0.6, 0.3, (np.pi / 6, np.pi / 2))
    for ax, beta in zip(fig.axes, (np.pi / 6, np.pi / 2)):
        got = {l.get_gid(): tip(l) / 1.25 for l in ax.get_lines() if l.get_gid().startswith("axis")}
        assert_allclose(got["axis 1"], [0, 0, 1], atol=1e-15)
        assert_allclose(got["axis 2"], Rotation.from_euler("Z", 0.6).apply([0, 1, 0]), atol=1e-15)
        assert_allclose(got["axis 3"], Rotation.from_euler("ZYX", [0.6, beta, 0.3]).apply([1, 0, 0]),
                        atol=1e-15)
        assert np.isclose(abs(got["axis 1"] @ got["axis 3"]), np.sin(beta), atol=1e-15)
    assert fig.axes[1].get_title().endswith("axes 1 and 3 on one line")
    with pytest.raises(ValueError, match="intrinsic"):
        plotting.gimbal_axes("zyx")


def test_double_cover_body_q_is_minus_one_when_the_body_is_home():
    fig = plotting.double_cover_body([0.0, 0.0, 1.0])
    circle = fig.axes[0]
    first = [l for l in circle.get_lines() if l.get_gid() == "first turn"][0]
    s, along = first.get_data()
    assert_allclose(s[[0, -1]], [1.0, -1.0], atol=1e-15)  # t = 0 to 2π: half the circle
    assert_allclose(np.hypot(s, along), 1.0, atol=1e-15)
    second = [l for l in circle.get_lines() if l.get_gid() == "second turn"][0]
    assert_allclose(second.get_data()[0][-1], 1.0, atol=1e-12)  # back to 1 at 4π
    home = [l for l in circle.get_lines() if l.get_gid() == "q at 2π"][0]
    assert_allclose([c[0] for c in home.get_data()], [-1.0, 0.0], atol=1e-15)
    body_x = [l for l in fig.axes[1].get_lines() if l.get_gid() == "t = 2π x"][0]
    assert_allclose(tip(body_x), [1.05, 0, 0], atol=1e-14)  # the body itself is home


def test_nose_paths_pass_through_the_keys_on_the_sphere():
    keys = quaternion.from_euler("ZYX", [[0, 0, 0], [1.2, 0.8, 0], [2.4, -0.6, 0.5], [3.2, 0.5, 0]])
    fig = plotting.nose_paths(keys, samples_per_segment=20)
    noses = Rotation.from_quat(keys[:, [1, 2, 3, 0]]).as_matrix()[:, :, 0]
    for gid in ("piecewise slerp", "squad"):
        (line,) = lines(fig, gid)
        path = np.array(line.get_data_3d()).T
        assert_allclose(np.linalg.norm(path, axis=1), 1.0, atol=1e-12)
        assert_allclose(path[::20], noses, atol=1e-12)  # through every key
    slerp = np.array(lines(fig, "piecewise slerp")[0].get_data_3d()).T
    squad = np.array(lines(fig, "squad")[0].get_data_3d()).T
    assert np.abs(slerp - squad).max() > 0.05  # two different paths between the keys
    assert lines(fig, "squad")[0].get_linestyle() == "--"
    with pytest.raises(ValueError, match="three"):
        plotting.nose_paths(keys[:2])


def test_cover_picture_turns_in_equal_steps_about_the_axis():
    axis = np.array([0.3, -0.2, 1.0])
    fig = plotting.cover_picture(axis, 2.2, steps=5)
    ax = fig.axes[0]
    darts = [c for c in ax.collections if (c.get_gid() or "").startswith("step")]
    assert len(darts) == 5
    (path,) = lines(fig, "nose path")
    points = np.array(path.get_data_3d()).T
    k = axis / np.linalg.norm(axis)
    assert_allclose(points @ k, points[0] @ k, atol=1e-12)  # a circle about the axis
    final = Rotation.from_rotvec(2.2 * k).as_matrix()
    assert_allclose(tip(lines(fig, "step 4 x")[0]) - points[-1], 0.7 * 1.05 * final[:, 0], atol=1e-12)


def test_cover_picture_fills_its_box():
    """The landing page's picture: what it draws spans the figure (within a 3% margin on the
    tighter side and no more than 10% on the other), and nothing leaves it."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from mpl_toolkits.mplot3d import proj3d

    fig = plotting.cover_picture()
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    ax = fig.axes[0]
    points = np.concatenate([np.array(line.get_data_3d()).T for line in ax.get_lines()]
                            + [np.asarray(c._faces).reshape(-1, 3) for c in ax.collections])
    x, y, _ = proj3d.proj_transform(*points.T, ax.get_proj())
    pixels = ax.transData.transform(np.column_stack([x, y]))
    size = np.array(canvas.get_width_height(), dtype=float)
    lo, hi = pixels.min(axis=0) / size, pixels.max(axis=0) / size
    assert (lo > -0.005).all() and (hi < 1.005).all(), (lo, hi)
    assert ((hi - lo) > 0.85).all(), f"the drawing spans only {hi - lo} of the figure"
    for artist in (*ax.get_lines(), *ax.collections, *ax.texts):
        assert not artist.get_clip_on()  # the Axes3D square would crop the sides


def test_nose_paths_key_names_do_not_overlap():
    """Each key is named q0, q1, ... near its dot, and no two names overlap as drawn (the
    renderer's boxes of the texts), nor does a name cover another key's dot."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    keys = quaternion.from_euler("ZYX", [[0, 0, 0], [1.2, 0.8, 0], [2.4, -0.6, 0.5],
                                         [3.2, 0.5, 0]])
    fig = plotting.nose_paths(keys)
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    names = [t for t in fig.texts if t.get_gid() == "key name"]
    assert [t.get_text() for t in names] == ["$q_0$", "$q_1$", "$q_2$", "$q_3$"]
    boxes = [t.get_window_extent(renderer) for t in names]
    for i in range(len(boxes)):
        for j in range(i):
            assert not boxes[i].overlaps(boxes[j]), (names[i].get_text(), names[j].get_text())
    (dots,) = lines(fig, "keys")
    ax = fig.axes[0]
    from mpl_toolkits.mplot3d import proj3d

    x, y, _ = proj3d.proj_transform(*np.array(dots.get_data_3d()), ax.get_proj())
    centres = ax.transData.transform(np.column_stack([x, y]))
    for n, box in enumerate(boxes):
        for m, (cx, cy) in enumerate(centres):
            if m != n:
                assert not box.contains(cx, cy), f"q{n}'s name covers the key q{m}"
        near = np.hypot(*(np.array([box.x0 + box.x1, box.y0 + box.y1]) / 2 - centres[n]))
        assert near < 40, f"q{n}'s name is {near:.0f} px from its key"
