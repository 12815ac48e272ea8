r"""A figure of chapter 3: the product of two pure quaternions, in both orders.

Re-exported by :mod:`rotors.book.plotting`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from .. import quaternion
from . import _style
from ._figures_space import _arrow3d

__all__ = ["pure_products"]


def pure_products(a: ArrayLike = (1.0, 0.2, 0.0), b: ArrayLike = (0.3, 1.0, 0.0)) -> Figure:
    r"""Draw the vectors ``a`` and ``b`` and the vector parts of the quaternion products
    :math:`\mathbf{a}\mathbf{b}` and :math:`\mathbf{b}\mathbf{a}` of their pure quaternions,
    as :func:`rotors.quaternion.mul` computes them.

    The vector parts are :math:`\pm\,\mathbf{a}\times\mathbf{b}`, one up and one down the
    normal of the plane of ``a`` and ``b``; the scalar part, :math:`-\mathbf{a}\cdot\mathbf{b}`
    in both orders, is written beside them. Lines carry ``gid`` ``"a"``, ``"b"``, ``"ab"`` and
    ``"ba"`` (from the origin to the tip); the plane of ``a`` and ``b`` is ``"plane"``.

    Examples
    --------
    >>> fig = pure_products((1.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    >>> tips = {l.get_gid(): l.get_data_3d() for l in fig.axes[0].get_lines()}
    >>> [float(tips["ab"][2][-1]), float(tips["ba"][2][-1])]
    [1.0, -1.0]
    """
    av, bv = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    ab = quaternion.mul(np.r_[0.0, av], np.r_[0.0, bv])
    ba = quaternion.mul(np.r_[0.0, bv], np.r_[0.0, av])
    fig = Figure(figsize=(5.4, 4.6), layout="constrained", facecolor="white")
    ax = fig.add_subplot(projection="3d", computed_zorder=False)
    ax.set_facecolor("white")
    s, t = np.meshgrid(np.linspace(-0.3, 1.2, 2), np.linspace(-0.3, 1.2, 2))
    corners = s[..., None] * av + t[..., None] * bv
    ax.plot_surface(corners[..., 0], corners[..., 1], corners[..., 2], color=_style.GUIDE,
                    alpha=0.15, linewidth=0, gid="plane")
    for vec, color, gid, text, ls, lw in (
            (av, _style.V, "a", r"$\mathbf{a}$", "-", 2.2),
            (bv, _style.V_PERP, "b", r"$\mathbf{b}$", "-", 2.2),
            (ab[1:], _style.LEFT["color"], "ab", r"vector part of $\mathbf{a}\mathbf{b}$",
             _style.LEFT["ls"], 2.4),
            (ba[1:], _style.RIGHT["color"], "ba", r"vector part of $\mathbf{b}\mathbf{a}$",
             _style.RIGHT["ls"], 2.4)):
        _arrow3d(ax, np.zeros(3), vec, color, gid, lw=lw, ls=ls)
        where = vec * 1.12 + (np.array([0.0, 0.0, 0.12]) if gid != "ba" else 0.0)
        ax.text(*where, text, color=color, fontsize=12, ha="center", va="center")
    scalar = f"{ab[0]:.2f}".replace("-", "−")     # the same in both orders
    ax.text2D(0.02, 0.98, f"scalar part of both: $-\\mathbf{{a}}\\cdot\\mathbf{{b}}$ = {scalar}",
              transform=ax.transAxes, fontsize=11, color=_style.TEXT, va="top")
    reach = 1.1 * max(np.abs(np.stack([av, bv, ab[1:]])).max(), 1.0)
    ax.set(xlim=(-0.3, reach), ylim=(-0.3, reach), zlim=(-reach, reach))
    ax.set_box_aspect((reach + 0.3, reach + 0.3, 2 * reach), zoom=0.95)
    ax.set_xlabel("x", fontsize=11, labelpad=-4)
    ax.set_ylabel("y", fontsize=11)
    ax.set_zlabel("z", fontsize=11)
    ax.tick_params(labelsize=9)
    ax.set_xticks([0.0, 1.0])
    ax.set_yticks([0.0, 1.0])
    ax.set_zticks([-1.0, 0.0, 1.0])
    ax.view_init(elev=18, azim=-58)
    return fig
