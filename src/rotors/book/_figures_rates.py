r"""A figure of chapter 9: a constant body rate turns the body about a fixed world axis.

Re-exported by :mod:`rotors.book.plotting`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from .. import quaternion
from . import _style
from ._figures_space import _arrow3d

__all__ = ["constant_rate_trails"]


def constant_rate_trails(q0: ArrayLike, body_rate: ArrayLike, duration: float,
                         samples: int = 121) -> Figure:
    r"""Draw the motion :math:`q(t) = q_0\,e^{[0, \boldsymbol{\omega}_b t/2]}` for
    :math:`0 \le t \le` ``duration`` with the constant body rate ``body_rate``
    :math:`\boldsymbol{\omega}_b` (rad/s): the paths of the tips of the body's
    :math:`x, y, z` axes (thin, ``gid`` ``"trail x"`` ...), the axes at the start (dashed,
    ``"start x"`` ...) and at the end (thick, ``"end x"`` ...), and the world rate
    :math:`\boldsymbol{\omega}_w = R(q_0)\,\boldsymbol{\omega}_b` (``"world rate"``, scaled to
    length 1.2), which every path circles.

    The motion is computed with :func:`rotors.quaternion.exp`, :func:`~rotors.quaternion.mul`
    and :func:`~rotors.quaternion.rotate`.

    Examples
    --------
    >>> q0 = quaternion.from_axis_angle([1.0, 0.0, 0.0], 0.5)
    >>> fig = constant_rate_trails(q0, [0.0, 0.0, 1.0], 2.0)
    >>> lines = {l.get_gid(): l for l in fig.axes[0].get_lines()}
    >>> len(lines["trail x"].get_data_3d()[0])
    121
    >>> constant_rate_trails(q0, [0.0, 0.0, 0.0], 2.0)
    Traceback (most recent call last):
    ...
    ValueError: the body rate must not be zero
    """
    w = np.asarray(body_rate, dtype=float)
    if not np.linalg.norm(w) > 0.0:
        raise ValueError("the body rate must not be zero")
    t = np.linspace(0.0, duration, samples)
    q = quaternion.mul(np.asarray(q0, dtype=float), quaternion.exp(
        quaternion.pure(w * t[:, None] / 2)))
    w_world = quaternion.rotate(q0, w)
    fig = Figure(figsize=(5.4, 4.8), layout="constrained", facecolor="white")
    ax = fig.add_subplot(projection="3d", computed_zorder=False)
    ax.set_facecolor("white")
    direction = w_world / np.linalg.norm(w_world)
    _arrow3d(ax, -1.2 * direction, 1.2 * direction, _style.AXIS, "world rate", lw=1.6,
             ls=_style.AXIS_DASH)
    ax.text(*(-1.3 * direction), r"$\boldsymbol{\omega}_w = R(q_0)\,\boldsymbol{\omega}_b$",
            color=_style.AXIS, fontsize=12, ha="center")
    for j, (name, colour) in enumerate(zip("xyz", _style.AXES)):
        tips = quaternion.rotate(q, np.eye(3)[j])
        (line,) = ax.plot(*tips.T, color=colour, lw=1.0, alpha=0.8)
        line.set_gid(f"trail {name}")
        _arrow3d(ax, np.zeros(3), tips[0], colour, f"start {name}", lw=1.2, ls="--")
        _arrow3d(ax, np.zeros(3), tips[-1], colour, f"end {name}", lw=2.6)
        ax.text(*(1.15 * tips[-1]), name, color=colour, fontsize=12, ha="center",
                va="center")
    ax.set(xlim=(-1, 1), ylim=(-1, 1), zlim=(-1, 1))
    ax.set_box_aspect((1, 1, 1))
    for ticks in (ax.set_xticks, ax.set_yticks, ax.set_zticks):
        ticks([-1.0, 0.0, 1.0])
    ax.set_xlabel("x (world)", fontsize=10, labelpad=8)
    ax.set_ylabel("y (world)", fontsize=10, labelpad=14)
    ax.set_zlabel("z (world)", fontsize=10)
    ax.tick_params(labelsize=9)
    ax.view_init(elev=22, azim=-60)
    return fig
