r"""A figure of chapter 6: the columns of a rotation matrix are the turned coordinate axes.

Re-exported by :mod:`rotors.book.plotting`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from .. import quaternion
from . import _style
from ._figures_space import _arrow3d
from ._tip_labels import label_tips

__all__ = ["matrix_columns"]


def matrix_columns(q: ArrayLike) -> Figure:
    r"""Draw the coordinate axes :math:`\mathbf{e}_x, \mathbf{e}_y, \mathbf{e}_z` (thin,
    dashed) and the columns of :math:`R(q)` = :func:`rotors.quaternion.to_matrix` (thick,
    solid), each column in its axis's colour: column :math:`j` is where the sandwich with the
    unit quaternion ``q`` sends :math:`\mathbf{e}_j`.

    The lines carry ``gid`` ``"e_x"``, ``"e_y"``, ``"e_z"`` and ``"R e_x"``, ``"R e_y"``,
    ``"R e_z"``; the rotation axis of ``q`` is ``"axis"`` (dash-dotted).

    Examples
    --------
    >>> q = quaternion.from_axis_angle([0.0, 0.0, 1.0], np.pi / 2)
    >>> lines = {l.get_gid(): l for l in matrix_columns(q).axes[0].get_lines()}
    >>> [round(float(c), 12) + 0.0 for c in np.array(lines["R e_x"].get_data_3d())[:, -1]]
    [0.0, 1.0, 0.0]
    """
    R = quaternion.to_matrix(np.asarray(q, dtype=float))
    axis, angle = quaternion.to_axis_angle(q)
    fig = Figure(figsize=(5.2, 4.6), layout="constrained", facecolor="white")
    ax = fig.add_subplot(projection="3d", computed_zorder=False)
    ax.set_facecolor("white")
    (line,) = ax.plot(*np.stack([-1.2 * axis, 1.2 * axis]).T, color=_style.AXIS,
                      ls=_style.AXIS_DASH, lw=1.2)
    line.set_gid("axis")
    tips, texts, colours = [1.2 * axis], [f"axis, {np.degrees(angle):.0f}°"], [_style.AXIS]
    for j, (name, colour) in enumerate(zip("xyz", _style.AXES)):
        e = np.eye(3)[j]
        _arrow3d(ax, np.zeros(3), e, colour, f"e_{name}", lw=1.2, ls="--")
        _arrow3d(ax, np.zeros(3), R[:, j], colour, f"R e_{name}", lw=2.6)
        tips += [R[:, j], e]
        texts += [f"$R\\,\\mathbf{{e}}_{name}$", f"$\\mathbf{{e}}_{name}$"]
        colours += [colour, colour]
    label_tips(ax, tips, texts, colours, fontsize=12)
    ax.set(xlim=(-1, 1), ylim=(-1, 1), zlim=(-1, 1))
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x", fontsize=11)
    ax.set_ylabel("y", fontsize=11)
    ax.set_zlabel("z", fontsize=11)
    ax.tick_params(labelsize=10)
    for ticks in (ax.set_xticks, ax.set_yticks, ax.set_zticks):
        ticks([-1.0, 0.0, 1.0])
    ax.view_init(elev=20, azim=-55)
    return fig
