r"""The figure of chapter 5's four-dimensional picture: the two planes a unit rotor turns.

Re-exported by :mod:`rotors.book.plotting`. For a unit axis :math:`\mathbf{u}`, the space
:math:`\mathbb{R}^4` of quaternions splits into two perpendicular planes: the plane spanned by
:math:`1` and :math:`\mathbf{u}`, and the plane of the vectors perpendicular to
:math:`\mathbf{u}`. Left multiplication by :math:`p = [\cos\varphi, \mathbf{u}\sin\varphi]`
turns each of them by :math:`\varphi`; right multiplication by :math:`p^*` turns the first
back and the second on. The function is standalone (no shared helpers); its colours are the
book's (:mod:`rotors.book._style`): the vector, the left product and the rotated result.
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from .. import _checks, quaternion, rodrigues
from . import _style

__all__ = ["two_planes"]

_FACE = "none"  # transparent: the figure sits on the page, light or dark (plotting.py)
_GUIDE = "0.6"
_COLOURS = {"start": _style.V, "left": _style.LEFT["color"], "sandwich": _style.ROTATED}
_LABELS = {"start": r"the part of $\mathbf{v}$", "left": r"$p\,$ times it",
           "sandwich": r"$p\,$ times it times $p^*$"}
#: The start is drawn wide and pale and the sandwich dashed, so that both show where they meet.
_STROKES = {"start": (5.0, "-", 0.45), "left": (2.2, "-", 1.0), "sandwich": (2.2, "--", 1.0)}


def _panel(ax: Axes, points: dict[str, np.ndarray], xlabel: str, ylabel: str,
           title: str) -> None:
    """Draw the unit circle of one plane, its axes and one arrow per stage (``gid`` = stage)."""
    t = np.linspace(0.0, 2.0 * np.pi, 241)
    radius = max(float(np.linalg.norm(p)) for p in points.values())
    ax.plot(radius * np.cos(t), radius * np.sin(t), color=_GUIDE, lw=1.0, ls=":")
    ax.axhline(0.0, color="0.85", lw=0.8, zorder=0)
    ax.axvline(0.0, color="0.85", lw=0.8, zorder=0)
    for stage, tip in points.items():
        colour = _COLOURS[stage]
        width, style, alpha = _STROKES[stage]
        ax.plot([0.0, tip[0]], [0.0, tip[1]], color=colour, lw=width, ls=style, alpha=alpha,
                gid=stage, label=_LABELS[stage], solid_capstyle="round")
        ax.plot([tip[0]], [tip[1]], "o", color=colour, ms=5)
    ax.set_aspect("equal")
    lim = 1.3 * radius
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_xlabel(xlabel, fontsize=9.5)
    ax.set_ylabel(ylabel, fontsize=9.5)
    ax.set_title(title, fontsize=10)
    ax.tick_params(labelsize=9)


def two_planes(angle: float = np.radians(40.0), v: ArrayLike = (0.6, 0.0, 0.8),
               axis: ArrayLike = (0.0, 0.0, 1.0)) -> Figure:
    r"""Draw the two planes of :math:`\mathbb{R}^4` that a rotor turns, and the sandwich's turns.

    ``v`` is split about the unit ``axis`` :math:`\mathbf{u}` into
    :math:`\mathbf{v}_\parallel = a\mathbf{u}` and :math:`\mathbf{v}_\perp`
    (:func:`rotors.rodrigues.decompose`), and each part is multiplied by
    :math:`p = [\cos\varphi, \mathbf{u}\sin\varphi]`, :math:`\varphi` = ``angle``, first from
    the left and then by :math:`p^*` from the right (:func:`rotors.quaternion.mul`). Left
    panel: the plane of :math:`1` and :math:`\mathbf{u}`, with the real part across and the
    component along :math:`\mathbf{u}` up, showing :math:`\mathbf{v}_\parallel`,
    :math:`p\,\mathbf{v}_\parallel` and :math:`p\,\mathbf{v}_\parallel\,p^*`. Right panel: the
    plane perpendicular to :math:`\mathbf{u}`, in the coordinates
    :math:`\mathbf{e}_1 = \mathbf{v}_\perp/|\mathbf{v}_\perp|` and
    :math:`\mathbf{e}_2 = \mathbf{u}\times\mathbf{e}_1`, showing the same three stages of
    :math:`\mathbf{v}_\perp`. Each stage is a line from the origin whose ``gid`` is
    ``start``, ``left`` or ``sandwich``.

    Parameters
    ----------
    angle : float
        The angle :math:`\varphi` of the rotor, in radians.
    v : array_like, shape (3,)
        The vector to split; it needs a nonzero part along and across the axis.
    axis : array_like, shape (3,), nonzero
        The axis :math:`\mathbf{u}`; normalised first.

    Returns
    -------
    matplotlib.figure.Figure
        Two axes: the plane of :math:`1` and :math:`\mathbf{u}`, then the plane across
        :math:`\mathbf{u}`.

    Raises
    ------
    ValueError
        On a zero axis, a non-finite angle, or a ``v`` with no part along or across the axis.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors.book import plotting
    >>> fig = plotting.two_planes(np.pi / 4, (1.0, 0.0, 1.0))
    >>> tips = [{line.get_gid(): line.get_xydata()[1] for line in ax.get_lines()
    ...          if line.get_gid()} for ax in fig.axes]
    >>> np.round(tips[0]["sandwich"], 12) + 0.0   # along u: back where it started
    array([0., 1.])
    >>> np.round(tips[1]["sandwich"], 12) + 0.0   # across u: turned by 2 x 45°
    array([0., 1.])
    """
    phi = float(_checks.finite(angle, "angle"))
    u = _checks.unit_axis(axis)
    parallel, perpendicular = rodrigues.decompose(v, u)
    a = float(parallel @ u)
    radius = float(np.linalg.norm(perpendicular))
    if a == 0.0 or radius == 0.0:
        raise ValueError("v needs a nonzero part along the axis and across it")
    p = np.concatenate([[np.cos(phi)], np.sin(phi) * u])
    p_conj = quaternion.conj(p)
    e1 = perpendicular / radius
    e2 = np.cross(u, e1)

    def stages(part: np.ndarray) -> dict[str, np.ndarray]:
        start = quaternion.pure(part)
        left = quaternion.mul(p, start)
        return {"start": start, "left": left, "sandwich": quaternion.mul(left, p_conj)}

    along = {k: np.array([x[0], x[1:] @ u]) for k, x in stages(parallel).items()}
    across = {k: np.array([x[1:] @ e1, x[1:] @ e2]) for k, x in stages(perpendicular).items()}
    fig = Figure(figsize=(6.4, 3.6), layout="constrained", facecolor=_FACE)  # phone: 6.4 in
    first, second = fig.subplots(1, 2)
    _panel(first, along, "real part", r"along $\mathbf{u}$",
           "plane of $1$ and $\\mathbf{u}$:\n$+\\varphi$, then $-\\varphi$")
    _panel(second, across, r"along $\mathbf{e}_1$",
           r"along $\mathbf{e}_2 = \mathbf{u}\times\mathbf{e}_1$",
           "plane across $\\mathbf{u}$:\n$+\\varphi$, then $+\\varphi$")
    # one legend for both planes, below them, where it hides no arrow and no circle
    fig.legend(*first.get_legend_handles_labels(), loc="outside lower center", ncols=3,
               fontsize=9, frameon=False)
    return fig
