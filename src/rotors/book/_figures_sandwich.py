r"""Figures of chapters 4 and 5: a guessed rotor on either side, and the sandwich.

Re-exported by :mod:`rotors.book.plotting`. Every function computes what it draws with
:mod:`rotors.quaternion` (products of the guessed rotor :math:`[\cos\theta, \mathbf{u}\sin\theta]`
and pure quaternions) and returns a :class:`matplotlib.figure.Figure`. Each curve or arrow that
carries data is a line whose ``gid`` names what it shows, so the tests read back the numbers
drawn; arrowheads, arcs and guides carry no ``gid``.
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from .. import _checks, quaternion, rodrigues
from . import _style

__all__ = ["fourth_dimension_leak", "left_right_turn", "two_reflections"]

#: A light face colour of its own keeps black text readable on a dark page.
_FACE = "none"  # transparent: the figure sits on the page, light or dark (plotting.py)
_GREY = "0.55"


def _guessed_rotor(k: np.ndarray, theta: np.ndarray) -> np.ndarray:
    r"""Return :math:`[\cos\theta, \mathbf{u}\sin\theta]` for each angle (shape (n, 4))."""
    t = np.asarray(theta, dtype=float)[..., None]
    return np.concatenate([np.cos(t), k * np.sin(t)], axis=-1)


def _degrees_axis(ax: Axes, degrees: np.ndarray, symbol: str = r"\theta") -> None:
    """Label the horizontal axis of a plot against the rotor's angle ``symbol``, in degrees."""
    ax.set_xlabel(rf"angle ${symbol}$ of the rotor (degrees)")
    ax.set_xlim(degrees[0], degrees[-1])
    span = degrees[-1] - degrees[0]
    step = 90.0 if span > 200.0 else 45.0
    ax.set_xticks(np.arange(np.ceil(degrees[0] / step) * step, degrees[-1] + 1e-9, step))
    ax.axhline(0.0, color="0.8", lw=0.8, zorder=0)
    ax.grid(True, color="0.9", lw=0.6)


def _split(v: ArrayLike, axis: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return the unit axis and the parts of ``v`` parallel and perpendicular to it."""
    k = _checks.unit_axis(axis)
    parallel, perpendicular = rodrigues.decompose(v, k)
    return k, parallel, perpendicular


def fourth_dimension_leak(v: ArrayLike = (0.6, 0.0, 0.8), axis: ArrayLike = (0.0, 0.0, 1.0),
                          degrees: ArrayLike | None = None) -> Figure:
    r"""Plot what the left product :math:`q\,[0, \mathbf{v}]` does to each part of ``v``.

    ``v`` is split about the unit ``axis`` :math:`\mathbf{u}` with
    :func:`rotors.rodrigues.decompose`; for every angle :math:`\theta` in ``degrees`` the
    guessed rotor :math:`q = [\cos\theta, \mathbf{u}\sin\theta]` multiplies each part from
    the left (:func:`rotors.quaternion.mul`). The left panel shows the parallel part, the right
    panel the perpendicular part; each draws the real part of the product (gid ``real``), the
    length of its vector part (gid ``length3``) and its length as a quaternion (gid
    ``length4``), against :math:`\theta` in degrees.

    Parameters
    ----------
    v : array_like, shape (3,)
        The vector to split and multiply.
    axis : array_like, shape (3,), nonzero
        The axis :math:`\mathbf{u}` of the rotor; normalised first.
    degrees : array_like, shape (n,), optional
        The angles :math:`\theta` of the rotor, in degrees (default 0 to 360 in steps of 1).

    Returns
    -------
    matplotlib.figure.Figure
        Two axes, parallel part first.

    Raises
    ------
    ValueError
        On a zero axis, NaN or inf, or vectors not of length 3.

    Examples
    --------
    >>> from rotors.book import plotting
    >>> fig = plotting.fourth_dimension_leak()
    >>> [ax.get_title() for ax in fig.axes]
    ['parallel part $\\mathbf{v}_\\parallel$', 'perpendicular part $\\mathbf{v}_\\perp$']
    """
    k, parallel, perpendicular = _split(v, axis)
    deg = np.linspace(0.0, 360.0, 361) if degrees is None else _checks.finite(degrees, "degrees")
    q = _guessed_rotor(k, np.radians(deg))
    fig = Figure(figsize=(6.4, 3.4), layout="constrained", facecolor=_FACE)  # phone: 6.4 in at most
    axes = fig.subplots(1, 2, sharey=True)
    names = (r"parallel part $\mathbf{v}_\parallel$", r"perpendicular part $\mathbf{v}_\perp$")
    for ax, part, name in zip(axes, (parallel, perpendicular), names):
        product = quaternion.mul(q, quaternion.pure(part))
        curves = (
            (product[:, 0], "real", _style.V_PAR, "-", "real part"),
            (np.linalg.norm(product[:, 1:], axis=-1), "length3", _style.V, "-",
             "length of the vector part"),
            (quaternion.norm(product), "length4", _style.AXIS, "--", "length in four dimensions"),
        )
        for data, gid, color, ls, label in curves:
            (line,) = ax.plot(deg, data, color=color, ls=ls, lw=2.0, label=label)
            line.set_gid(gid)
        _degrees_axis(ax, deg)
        ax.set_title(name)
    axes[0].set_ylabel("value (units of length)")
    axes[0].set_ylim(-0.95, 0.95)  # the dashed line at 0.8 clear of the frame
    # one legend for both panels, below them, where it hides no curve
    for ax in axes:  # a name that fits under a half-width panel
        ax.set_xlabel(r"rotor angle $\theta$ (°)")
    fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", ncols=2,
               fontsize=9, frameon=False)
    fig.get_layout_engine().set(wspace=0.08)  # "360" of one panel apart from "0" of the next
    return fig


def _plane_arrow(ax: Axes, tip: np.ndarray, color: str, gid: str, label: str,
                 ls: str = "-") -> None:
    """Draw a 2D arrow from the origin to ``tip``: a line named ``gid`` (dashed if ``ls``
    says so) and a head."""
    (line,) = ax.plot([0.0, tip[0]], [0.0, tip[1]], color=color, lw=2.0, ls=ls, label=label)
    line.set_gid(gid)
    ax.annotate("", xy=(tip[0], tip[1]), xytext=(0.85 * tip[0], 0.85 * tip[1]),
                arrowprops={"arrowstyle": "-|>", "color": color, "lw": 2.0})


def _plane_arc(ax: Axes, start: float, stop: float, radius: float, color: str) -> None:
    """Draw the arc of angles from ``start`` to ``stop`` (radians) at ``radius``, with a head."""
    t = np.linspace(start, stop, 60)
    ax.plot(radius * np.cos(t), radius * np.sin(t), color=color, lw=1.2)
    ax.annotate("", xy=(radius * np.cos(t[-1]), radius * np.sin(t[-1])),
                xytext=(radius * np.cos(t[-4]), radius * np.sin(t[-4])),
                arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.2})


def _plane_frame(ax: Axes, radius: float, first: str, second: str) -> None:
    """Draw the circle of ``radius`` and the two in-plane directions, and fix the view."""
    t = np.linspace(0.0, 2.0 * np.pi, 361)
    ax.plot(radius * np.cos(t), radius * np.sin(t), color=_GREY, lw=0.8, ls=":")
    ax.axhline(0.0, color="0.85", lw=0.8, zorder=0)
    ax.axvline(0.0, color="0.85", lw=0.8, zorder=0)
    ax.set_aspect("equal")
    lim = 1.45 * radius
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_xlabel(first)
    ax.set_ylabel(second)


def left_right_turn(v: ArrayLike = (1.0, 0.0, 0.5), axis: ArrayLike = (0.0, 0.0, 1.0),
                    angle: float = np.pi / 4) -> Figure:
    r"""Draw :math:`\mathbf{v}_\perp` and what the guessed rotor does to it from either side.

    The view looks down the unit ``axis`` :math:`\mathbf{u}` onto the plane perpendicular to
    it, with :math:`\mathbf{e}_1 = \mathbf{v}_\perp/|\mathbf{v}_\perp|` to the right and
    :math:`\mathbf{e}_2 = \mathbf{u}\times\mathbf{e}_1` up. Drawn in these coordinates:
    :math:`\mathbf{v}_\perp` (gid ``v_perp``), the vector part of
    :math:`q\,[0, \mathbf{v}_\perp]` (gid ``left``) and of :math:`[0, \mathbf{v}_\perp]\,q`
    (gid ``right``), with :math:`q = [\cos\theta, \mathbf{u}\sin\theta]`,
    :math:`\theta` = ``angle``. The real parts of both products are printed in the title.

    Parameters
    ----------
    v : array_like, shape (3,)
        The vector whose perpendicular part is turned.
    axis : array_like, shape (3,), nonzero
        The axis :math:`\mathbf{u}`; normalised first.
    angle : float
        The angle :math:`\theta` of the rotor, in radians.

    Returns
    -------
    matplotlib.figure.Figure
        One axes, in the coordinates :math:`(\mathbf{e}_1, \mathbf{e}_2)` of the plane.

    Raises
    ------
    ValueError
        If ``v`` is parallel to ``axis`` (it has no perpendicular part to turn).

    Examples
    --------
    >>> import numpy as np
    >>> from rotors.book import plotting
    >>> ax = plotting.left_right_turn(angle=np.pi / 2).axes[0]
    >>> tips = {line.get_gid(): line.get_xydata()[1] for line in ax.get_lines() if line.get_gid()}
    >>> np.round(tips["left"], 12) + 0.0, np.round(tips["right"], 12) + 0.0
    (array([0., 1.]), array([ 0., -1.]))
    """
    k, _, perpendicular = _split(v, axis)
    theta = float(_checks.finite(angle, "angle"))
    radius = float(np.linalg.norm(perpendicular))
    if radius == 0.0:
        raise ValueError("v is parallel to axis: its perpendicular part is zero")
    e1 = perpendicular / radius
    e2 = np.cross(k, e1)
    q = _guessed_rotor(k, theta)
    left = quaternion.mul(q, quaternion.pure(perpendicular))
    right = quaternion.mul(quaternion.pure(perpendicular), q)
    basis = np.stack([e1, e2])
    fig = Figure(figsize=(5.0, 5.0), layout="constrained", facecolor=_FACE)
    ax = fig.add_subplot()
    _plane_frame(ax, radius, r"along $\mathbf{e}_1 = \mathbf{v}_\perp/|\mathbf{v}_\perp|$",
                 r"along $\mathbf{e}_2 = \mathbf{u}\times\mathbf{e}_1$")
    drawn = (
        (basis @ perpendicular, "v_perp", _style.V_PERP, r"$\mathbf{v}_\perp$"),
        (basis @ left[1:], "left", _style.LEFT["color"], r"vector part of $q\,\mathbf{v}_\perp$"),
        (basis @ right[1:], "right", _style.RIGHT["color"],
         r"vector part of $\mathbf{v}_\perp\,q$"),
    )
    for tip, gid, color, label in drawn:
        _plane_arrow(ax, tip, color, gid, label, _style.RIGHT["ls"] if gid == "right" else "-")
    _plane_arc(ax, 0.0, theta, 0.35 * radius, _style.LEFT["color"])
    _plane_arc(ax, 0.0, -theta, 0.45 * radius, _style.RIGHT["color"])
    ax.text(0.42 * radius * np.cos(theta / 2), 0.42 * radius * np.sin(theta / 2),
            r"$+\theta$", color=_style.LEFT["color"], ha="left", va="bottom", fontsize=11)
    ax.text(0.52 * radius * np.cos(theta / 2), -0.52 * radius * np.sin(theta / 2),
            r"$-\theta$", color=_style.RIGHT["color"], ha="left", va="top", fontsize=11)
    real = np.round([left[0], right[0]], 12) + 0.0  # rounding residue and -0.0 hidden
    # the title states the idea; the numbers it rests on are a read-out in a corner
    ax.set_title(r"From the left $+\theta$, from the right $-\theta$", fontsize=10)
    # (upper left: the legend takes the lower left, the turned vectors the right)
    ax.text(0.02, 0.98, f"real parts of the products: {real[0]:g} and {real[1]:g}",
            transform=ax.transAxes, ha="left", va="top", fontsize=9, color=_style.TEXT,
            gid="read-out")
    ax.legend(loc="lower left", fontsize=8, framealpha=0.9)
    return fig


def two_reflections(angle: float = np.radians(35.0),
                    v: ArrayLike = (np.cos(np.radians(70.0)), np.sin(np.radians(70.0)), 0.0),
                    first_mirror: float = 0.0) -> Figure:
    r"""Draw a vector reflected in two mirrors that meet along :math:`\mathbf{z}` at ``angle``.

    The view looks down the line :math:`\mathbf{z}` where the two mirror planes meet. The first
    plane contains the direction at ``first_mirror`` (radians from :math:`x`) and has the unit
    normal :math:`\mathbf{a}`; the second is turned from it by ``angle`` and has the normal
    :math:`\mathbf{b}`, with :math:`\mathbf{a}\times\mathbf{b}` along :math:`+\mathbf{z}`.
    Computed with :func:`rotors.quaternion.mul` and :func:`rotors.quaternion.pure`, and drawn
    by their :math:`x, y` components: ``v`` (gid ``v``), :math:`\mathbf{a}\mathbf{v}\mathbf{a}`
    (gid ``once``), :math:`\mathbf{b}(\mathbf{a}\mathbf{v}\mathbf{a})\mathbf{b}` (gid
    ``twice``), the normals (gids ``a``, ``b``) and the mirrors (gids ``mirror_a``,
    ``mirror_b``); each normal is drawn at a length proportional to it. The product
    :math:`\mathbf{b}\mathbf{a}` is printed in the title.

    Parameters
    ----------
    angle : float
        The angle :math:`\varphi` between the mirrors, in radians.
    v : array_like, shape (3,)
        The vector to reflect; drawn by its :math:`x, y` components.
    first_mirror : float
        The direction of the first mirror in the :math:`xy` plane, in radians from :math:`x`.

    Returns
    -------
    matplotlib.figure.Figure
        One axes, the view from the tip of :math:`\mathbf{z}`.

    Raises
    ------
    ValueError
        If ``v`` lies along :math:`\mathbf{z}` (it would be drawn as a point).

    Examples
    --------
    >>> import numpy as np
    >>> from rotors.book import plotting
    >>> ax = plotting.two_reflections(np.pi / 4, (1.0, 0.0, 0.0)).axes[0]
    >>> tips = {line.get_gid(): line.get_xydata()[-1] for line in ax.get_lines() if line.get_gid()}
    >>> np.round(tips["twice"], 12) + 0.0   # (1, 0) turned by twice 45 degrees
    array([0., 1.])
    """
    phi = float(_checks.finite(angle, "angle"))
    alpha = float(_checks.finite(first_mirror, "first_mirror"))
    vec = _checks.vector(v, "v")
    a = np.array([-np.sin(alpha), np.cos(alpha), 0.0])
    b = np.array([-np.sin(alpha + phi), np.cos(alpha + phi), 0.0])
    qa, qb = quaternion.pure(a), quaternion.pure(b)
    once = quaternion.mul(quaternion.mul(qa, quaternion.pure(vec)), qa)
    twice = quaternion.mul(quaternion.mul(qb, once), qb)
    ba = quaternion.mul(qb, qa)
    fig = Figure(figsize=(5.4, 5.4), layout="constrained", facecolor=_FACE)
    ax = fig.add_subplot()
    radius = float(np.linalg.norm(vec[:2]))
    if radius == 0.0:
        raise ValueError("v lies along z, the line of the mirrors: nothing to draw in the xy view")
    _plane_frame(ax, radius, r"$x$", r"$y$")
    for direction, gid, name in ((alpha, "mirror_a", r"mirror $\perp\mathbf{a}$"),
                                 (alpha + phi, "mirror_b", r"mirror $\perp\mathbf{b}$")):
        d = 1.4 * radius * np.array([np.cos(direction), np.sin(direction)])
        (line,) = ax.plot([-d[0], d[0]], [-d[1], d[1]], color=_GREY, lw=1.5, ls="--")
        line.set_gid(gid)
        ax.text(0.98 * d[0], 0.98 * d[1], name, color="0.35", fontsize=9, ha="right",
                va="bottom", rotation=np.degrees(direction), rotation_mode="anchor")
    for normal, gid, name in ((a, "a", r"$\mathbf{a}$"), (b, "b", r"$\mathbf{b}$")):
        tip = 0.45 * radius * normal[:2]
        _plane_arrow(ax, tip, _style.AXIS, gid, "_nolegend_")
        ax.text(1.2 * tip[0], 1.2 * tip[1], name, color=_style.AXIS, fontsize=11, ha="center",
                va="center")
    drawn = ((vec, "v", _style.V, r"$\mathbf{v}$"),
             (once[1:], "once", _style.SERIES[4], r"$\mathbf{a}\,\mathbf{v}\,\mathbf{a}$"),
             (twice[1:], "twice", _style.ROTATED,
              r"$\mathbf{b}\,(\mathbf{a}\,\mathbf{v}\,\mathbf{a})\,\mathbf{b}$"))
    for tip, gid, color, label in drawn:
        _plane_arrow(ax, tip[:2], color, gid, label)
    start = float(np.arctan2(vec[1], vec[0]))
    _plane_arc(ax, start, start + 2.0 * phi, 1.1 * radius, _style.ROTATED)
    ax.text(1.22 * radius * np.cos(start + phi), 1.22 * radius * np.sin(start + phi),
            r"$2\varphi$", color=_style.ROTATED, fontsize=11, ha="center", va="center")
    t = np.linspace(alpha, alpha + phi, 40)
    ax.plot(0.7 * radius * np.cos(t), 0.7 * radius * np.sin(t), color="0.35", lw=1.0)
    ax.text(0.78 * radius * np.cos(alpha + phi / 2), 0.78 * radius * np.sin(alpha + phi / 2),
            r"$\varphi$", color="0.35", fontsize=11, ha="center", va="center")
    s, x, y, z = np.round(ba, 3) + 0.0
    ax.set_title("Two mirrors: a turn by twice the angle between them", fontsize=10)
    ax.text(0.98, 0.02, rf"$\mathbf{{b}}\mathbf{{a}}$ = [{s:g}, ({x:g}, {y:g}, {z:g})]"
            "\n" rf"$\varphi$ = {np.degrees(phi):g}°", transform=ax.transAxes, ha="right",
            va="bottom", fontsize=9, color=_style.TEXT, gid="read-out")
    ax.legend(loc="lower left", fontsize=8, framealpha=0.9)
    return fig
