r"""A figure of chapter 8: the exponential series of a pure quaternion, term by term.

Re-exported by :mod:`rotors.book.plotting`.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from .. import quaternion
from . import _style

__all__ = ["exponential_series"]


def exponential_series(axis: ArrayLike = (0.0, 0.0, 1.0), angle: float = 4.0,
                       terms: int = 12) -> Figure:
    r"""Draw the partial sums :math:`\sum_{n \le m} p^n/n!` of the exponential series of the
    pure quaternion :math:`p = [0, \tfrac{\theta}{2}\mathbf{u}]` (``angle`` :math:`= \theta`,
    ``axis`` :math:`\mathbf{u}`, normalised), in the plane of :math:`1` and
    :math:`[0, \mathbf{u}]`, where every partial sum lies.

    The powers are computed with :func:`rotors.quaternion.mul`; the limit is
    :func:`rotors.quaternion.exp` of :math:`p`, on the unit circle of that plane. Lines carry
    ``gid`` ``"partial sums"`` (the polygon of ``terms`` + 1 sums, from :math:`1`),
    ``"circle"`` (the unit circle) and ``"arc"`` (:math:`e^{[0, t\mathbf{u}]}` for :math:`t`
    from 0 to :math:`\theta/2`); the limit is the point ``"limit"``.

    Examples
    --------
    >>> fig = exponential_series((0.0, 0.0, 2.0), 4.0, 20)
    >>> lines = {l.get_gid(): l for l in fig.axes[0].get_lines()}
    >>> end = lines["partial sums"].get_xydata()[-1]
    >>> bool(np.allclose(end, [np.cos(2.0), np.sin(2.0)], atol=1e-9))
    True
    >>> exponential_series(terms=0)
    Traceback (most recent call last):
    ...
    ValueError: terms must be at least 1, got 0
    """
    if terms < 1:
        raise ValueError(f"terms must be at least 1, got {terms}")
    u = np.asarray(axis, dtype=float)
    u = u / np.linalg.norm(u)
    p = quaternion.pure(angle / 2 * u)
    power, sums = np.array([1.0, 0.0, 0.0, 0.0]), [np.array([1.0, 0.0, 0.0, 0.0])]
    for n in range(1, terms + 1):
        power = quaternion.mul(power, p)
        sums.append(sums[-1] + power / math.factorial(n))
    flat = np.array([[s[0], s[1:] @ u] for s in sums])   # coordinates along 1 and u
    limit = quaternion.exp(p)
    fig = Figure(figsize=(5.2, 4.4), layout="constrained", facecolor="white")
    ax = fig.add_subplot()
    ax.set_facecolor("white")
    t = np.linspace(0.0, 2 * np.pi, 241)
    ax.plot(np.cos(t), np.sin(t), color=_style.GUIDE, lw=1.0, gid="circle")
    t = np.linspace(0.0, angle / 2, 80)
    ax.plot(np.cos(t), np.sin(t), color=_style.ROTOR, lw=3.0, alpha=0.6, gid="arc")
    ax.plot(*flat.T, color=_style.SERIES[0], lw=1.4, marker="o", ms=4, gid="partial sums")
    for n in range(min(terms, 5) + 1):
        ax.annotate(f"{n}", flat[n], xytext=(6, 6), textcoords="offset points",
                    fontsize=10, color=_style.SERIES[0])
    ax.plot(limit[0], limit[1:] @ u, "*", color=_style.ROTATED, ms=14, gid="limit")
    ax.annotate(r"$e^{p} = [\cos\frac{\theta}{2},\ \mathbf{u}\sin\frac{\theta}{2}]$",
                (limit[0], limit[1:] @ u), xytext=(-0.2, -0.75), fontsize=12,
                color=_style.ROTATED, ha="center",
                arrowprops={"arrowstyle": "-|>", "color": _style.ROTATED, "lw": 1.0})
    ax.axhline(0.0, color="0.85", lw=0.8, zorder=0)
    ax.axvline(0.0, color="0.85", lw=0.8, zorder=0)
    ax.set_aspect("equal")
    ax.set_xlim(min(-1.3, flat[:, 0].min() - 0.2), max(1.3, flat[:, 0].max() + 0.2))
    ax.set_ylim(-1.2, max(1.3, flat[:, 1].max() + 0.25))
    ax.set_xlabel("scalar part", fontsize=11)
    ax.set_ylabel(r"component along $\mathbf{u}$", fontsize=11)
    ax.tick_params(labelsize=10)
    return fig
