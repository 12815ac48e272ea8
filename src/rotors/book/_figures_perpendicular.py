r"""A figure of chapter 2: the plane across the axis, where the perpendicular part turns.

Re-exported by :mod:`rotors.book.plotting`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from .. import planar, rodrigues
from . import _style

__all__ = ["perpendicular_turn"]


def perpendicular_turn(v: ArrayLike = (1.0, 0.3, 1.5), axis: ArrayLike = (0.0, 0.0, 1.0),
                       angle: float = 2 * np.pi / 3) -> Figure:
    r"""Draw the plane across ``axis``, seen from the tip of the axis, with the turn of the
    perpendicular part of ``v`` by ``angle`` (radians) in it.

    The plane's real direction is :math:`\mathbf{e}_1 = \mathbf{v}_\perp/|\mathbf{v}_\perp|`
    and its imaginary one :math:`\mathbf{e}_2 = \mathbf{u}\times\mathbf{e}_1`. Drawn, in those
    coordinates, as arrows from the axis (lines with a ``gid``): ``"v_perp"``
    (:math:`\mathbf{v}_\perp`), ``"u_cross_v_perp"`` (:math:`\mathbf{u}\times\mathbf{v}_\perp`),
    the two terms ``"cos_part"`` (:math:`\cos\theta\,\mathbf{v}_\perp`) and ``"sin_part"``
    (:math:`\sin\theta\,\mathbf{u}\times\mathbf{v}_\perp`, from the tip of the first) and their
    sum ``"v_rot_perp"``, the perpendicular part of :func:`rotors.rodrigues.rotate`'s result;
    the circle of radius :math:`|\mathbf{v}_\perp|` (``"circle"``) and the arc of
    :math:`\theta` (``"arc"``).

    Examples
    --------
    >>> fig = perpendicular_turn((1.0, 0.0, 1.0), (0.0, 0.0, 1.0), np.pi / 2)
    >>> lines = {l.get_gid(): l for l in fig.axes[0].get_lines()}
    >>> [float(c) for c in lines["v_rot_perp"].get_xydata()[-1].round(12)]
    [0.0, 1.0]
    >>> perpendicular_turn((0.0, 0.0, 2.0))
    Traceback (most recent call last):
    ...
    ValueError: v lies on the axis: its perpendicular part is zero and has no plane to turn in
    """
    u = np.asarray(axis, dtype=float)
    u = u / np.linalg.norm(u)
    par, perp = rodrigues.decompose(v, u)
    radius = float(np.linalg.norm(perp))
    if radius < 1e-12:
        raise ValueError("v lies on the axis: its perpendicular part is zero and has no "
                         "plane to turn in")
    e1 = perp / radius
    e2 = np.cross(u, e1)
    turned = rodrigues.rotate(v, u, angle) - par       # the package's perpendicular part

    def flat(w: np.ndarray) -> np.ndarray:
        return np.array([w @ e1, w @ e2])

    cos_part = flat(np.cos(angle) * perp)
    sin_part = flat(np.sin(angle) * np.cross(u, perp))
    fig = Figure(figsize=(5.6, 4.0), layout="constrained", facecolor="white")
    ax = fig.add_subplot()
    ax.set_facecolor("white")
    circle = radius * planar.rotor(np.linspace(0.0, 2 * np.pi, 241))
    ax.plot(circle.real, circle.imag, color=_style.GUIDE, lw=1.0, ls="--", gid="circle")
    arc = 0.3 * radius * planar.rotor(np.linspace(0.0, angle, 60))
    ax.plot(arc.real, arc.imag, color=_style.ROTATED, lw=1.4, gid="arc")
    tip = complex(0.42 * radius * planar.rotor(angle / 2))
    ax.text(tip.real, tip.imag, r"$\theta$", color=_style.ROTATED, fontsize=13,
            ha="center", va="center")
    # (start, stop, colour, gid, label, line style, width, where the label sits: a fraction
    # along the arrow, a shift in units of the radius, and its alignment)
    arrows = [
        ((0, 0), flat(perp), _style.V_PERP, "v_perp", r"$\mathbf{v}_\perp$", "-", 2.2,
         0.75, (0.0, 0.08), "center"),
        ((0, 0), flat(np.cross(u, perp)), _style.AXIS, "u_cross_v_perp",
         r"$\mathbf{u}\times\mathbf{v}_\perp$", ":", 1.8, 1.0, (0.05, 0.0), "left"),
        ((0, 0), cos_part, _style.V_PERP, "cos_part", r"$\cos\theta\,\mathbf{v}_\perp$",
         "--", 1.4, 0.5, (0.0, -0.09), "center"),
        (cos_part, cos_part + sin_part, _style.AXIS, "sin_part",
         r"$\sin\theta\,\mathbf{u}\times\mathbf{v}_\perp$", "--", 1.4, 0.5, (-0.05, 0.0),
         "right"),
        ((0, 0), flat(turned), _style.ROTATED, "v_rot_perp",
         r"$\mathbf{v}_{\mathrm{rot}\perp}$", "-", 2.4, 0.6, (0.07, 0.05), "left"),
    ]
    for start, stop, color, gid, text, ls, lw, at, shift, align in arrows:
        a, b = np.asarray(start, dtype=float), np.asarray(stop, dtype=float)
        ax.plot(*np.stack([a, b]).T, color=color, ls=ls, lw=lw, gid=gid)
        ax.annotate("", xy=tuple(b), xytext=tuple(a),
                    arrowprops={"arrowstyle": "-|>", "color": color, "lw": lw,
                                "shrinkA": 0, "shrinkB": 0, "linestyle": "-"})
        x, y = a + at * (b - a) + radius * np.asarray(shift)
        ax.text(x, y, text, color=color, fontsize=12, ha=align, va="center")
    ax.plot(0, 0, "o", color=_style.AXIS, ms=5)
    ax.text(0.06 * radius, -0.1 * radius, r"$\mathbf{u}$ (towards you)", color=_style.AXIS,
            fontsize=10, ha="left", va="top")
    ax.set_aspect("equal")
    ax.set_xlim(-1.3 * radius, 1.3 * radius)
    ax.set_ylim(-0.45 * radius, 1.3 * radius)
    ax.set_xlabel(r"along $\mathbf{e}_1 = \mathbf{v}_\perp / |\mathbf{v}_\perp|$", fontsize=11)
    ax.set_ylabel(r"along $\mathbf{e}_2 = \mathbf{u}\times\mathbf{e}_1$", fontsize=11)
    ax.tick_params(labelsize=10)
    return fig
