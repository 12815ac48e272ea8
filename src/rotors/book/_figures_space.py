r"""Figures of chapters 2 and 3: a vector split about an axis, and the cycle i -> j -> k.

Re-exported by :mod:`rotors.book.plotting`. Every arrow is a line (a
:class:`mpl_toolkits.mplot3d.art3d.Line3D`) whose ``gid`` names what it shows, so the tests
can read back the data drawn; arrowheads are drawn separately and carry no data.
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from .. import rodrigues
from . import _style

__all__ = ["space_split", "hamilton_cycle"]

#: A light face colour of its own keeps the text readable on a dark page.
_FACE = "none"  # transparent: the figure sits on the page, light or dark (plotting.py)
_GREY = "0.45"
#: Where the names of the x, y and z units sit, relative to the arrow tips.
_CYCLE_OFFSETS = np.array([[0.2, -0.05, -0.1], [0.0, 0.3, -0.1], [0.0, 0.32, 0.02]])


def _arrow3d(ax: Axes, start: ArrayLike, stop: ArrayLike, color: str, gid: str,
             label: str | None = None, lw: float = 2.0, ls: str = "-") -> None:
    """Draw an arrow from ``start`` to ``stop``: a line named ``gid`` and a head."""
    a = np.asarray(start, dtype=float)
    b = np.asarray(stop, dtype=float)
    (line,) = ax.plot(*np.stack([a, b]).T, color=color, lw=lw, ls=ls,
                      label=label if label is not None else "_nolegend_")
    line.set_gid(gid)
    length = float(np.linalg.norm(b - a))
    if length > 0.0:
        head = min(0.18, 0.5 * length)
        tail = b - head * (b - a) / length
        ax.quiver(*tail, *(b - tail), color=color, arrow_length_ratio=1.0, lw=lw)


def _label3d(ax: Axes, at: ArrayLike, text: str, color: str, offset: ArrayLike) -> None:
    """Write ``text`` near the point ``at``, moved by ``offset``."""
    x, y, z = np.asarray(at, dtype=float) + np.asarray(offset, dtype=float)
    ax.text(x, y, z, text, color=color, fontsize=12, ha="center", va="center")


def _basis(k: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return two orthonormal vectors spanning the plane perpendicular to the unit ``k``.

    The first points along ``u`` (the perpendicular part of a vector) when ``u`` is not zero.
    """
    norm = float(np.linalg.norm(u))
    if norm == 0.0:
        trial = np.eye(3)[int(np.argmin(np.abs(k)))]
        u = trial - k * (k @ trial)
        norm = float(np.linalg.norm(u))
    e1 = u / norm
    return e1, np.cross(k, e1)


def space_split(v: ArrayLike = (1.0, 0.3, 1.5), axis: ArrayLike = (0.0, 0.0, 1.0),
                angle: float = 2.0 * np.pi / 3.0) -> Figure:
    r"""Draw the split of ``v`` about ``axis`` behind Rodrigues' formula.

    With :math:`\mathbf{u}` the unit vector along ``axis`` and the parts
    :math:`\mathbf{v}_\parallel, \mathbf{v}_\perp` from :func:`rotors.rodrigues.decompose`, the
    figure shows :math:`\mathbf{u}`, :math:`\mathbf{v}` and :math:`\mathbf{v}_\parallel` from the
    origin; :math:`\mathbf{v}_\perp`, :math:`\mathbf{u}\times\mathbf{v}_\perp` and the turned
    perpendicular part from the tip of :math:`\mathbf{v}_\parallel`; the rotated vector
    :func:`rotors.rodrigues.rotate` ``(v, axis, angle)`` from the origin; the circle of radius
    :math:`|\mathbf{v}_\perp|` about the axis that the tip of :math:`\mathbf{v}` sweeps, and
    the arc of the turn.

    Lines carry a ``gid``: ``"axis_line"`` (the axis through the origin), ``"k"``, ``"v"``,
    ``"v_par"``, ``"v_perp"``, ``"k_cross_v_perp"``, ``"v_rot_perp"``, ``"v_rot"``, ``"circle"``,
    ``"arc"``.

    Examples
    --------
    >>> from rotors.book import plotting
    >>> fig = plotting.space_split()
    >>> sorted(line.get_gid() for line in fig.axes[0].get_lines())[:4]
    ['arc', 'axis_line', 'circle', 'k']
    """
    vec = np.asarray(v, dtype=float)
    k = np.asarray(axis, dtype=float)
    k = k / np.linalg.norm(k)
    par, perp = rodrigues.decompose(vec, k)
    turned = rodrigues.rotate(vec, k, angle)
    radius = float(np.linalg.norm(perp))
    e1, e2 = _basis(k, perp)
    fig = Figure(figsize=(6.4, 5.6), layout="constrained", facecolor=_FACE)
    ax = fig.add_subplot(projection="3d", facecolor=_FACE)
    t = np.linspace(0.0, 2.0 * np.pi, 241)
    circle = par + radius * (np.cos(t)[:, None] * e1 + np.sin(t)[:, None] * e2)
    (line,) = ax.plot(*circle.T, color=_GREY, lw=1.0, ls="--")
    line.set_gid("circle")
    s = np.linspace(0.0, angle, 60)
    arc = par + 0.35 * radius * (np.cos(s)[:, None] * e1 + np.sin(s)[:, None] * e2)
    (line,) = ax.plot(*arc.T, color=_style.ROTATED, lw=1.2)
    line.set_gid("arc")
    # the axis line through the origin, faint, beyond the unit arrow
    reach = 1.2 * max(1.0, float(np.linalg.norm(vec)))
    (line,) = ax.plot(*np.stack([-0.3 * k, reach * k]).T, color=_style.AXIS, lw=0.8,
                      ls=_style.AXIS_DASH)
    line.set_gid("axis_line")
    origin = np.zeros(3)
    arrows = [
        (origin, k, _style.AXIS, "k", r"$\mathbf{u}$"),
        (origin, vec, _style.V, "v", r"$\mathbf{v}$"),
        (origin, par, _style.V_PAR, "v_par", r"$\mathbf{v}_\parallel$"),
        (par, vec, _style.V_PERP, "v_perp", r"$\mathbf{v}_\perp$"),
        (par, par + np.cross(k, perp), _style.TEXT, "k_cross_v_perp",
         r"$\mathbf{u}\times\mathbf{v}_\perp$"),
        (par, turned, _style.ROTATED, "v_rot_perp", r"$\mathbf{v}_{\mathrm{rot}\perp}$"),
        (origin, turned, _style.ROTATED, "v_rot", r"$\mathbf{v}_{\mathrm{rot}}$"),
    ]
    for start, stop, color, gid, text in arrows:
        dashed = gid in ("v_rot_perp", "k_cross_v_perp")
        width = {"v_par": 4.0, "k": 1.6}.get(gid, 1.4 if dashed else 2.0)
        _arrow3d(ax, start, stop, color, gid, label=None if dashed else text,
                 lw=width, ls=":" if dashed else "-")
    # names at the tips, pushed outwards from the axis so that they do not sit on the lines
    def out(p: np.ndarray) -> np.ndarray:
        side = p - k * (k @ p)
        return 0.22 * side / max(float(np.linalg.norm(side)), 1e-12)

    _label3d(ax, k, r"$\mathbf{u}$", _style.AXIS, -0.2 * e1)
    _label3d(ax, vec, r"$\mathbf{v}$", _style.V, out(vec) + 0.08 * k)
    _label3d(ax, 0.45 * par, r"$\mathbf{v}_\parallel$", _style.V_PAR, 0.22 * e1 - 0.1 * e2)
    _label3d(ax, 0.5 * (par + vec), r"$\mathbf{v}_\perp$", _style.V_PERP, -0.14 * k)
    _label3d(ax, par + np.cross(k, perp), r"$\mathbf{u}\times\mathbf{v}_\perp$", _style.TEXT,
             0.25 * e2 + 0.12 * k)
    _label3d(ax, turned, r"$\mathbf{v}_{\mathrm{rot}}$", _style.ROTATED, out(turned) + 0.08 * k)
    _label3d(ax, par + 0.45 * radius * (np.cos(angle / 2) * e1 + np.sin(angle / 2) * e2),
             r"$\theta$", _style.ROTATED, 0.08 * k)
    points = np.concatenate([circle, [origin, vec, turned, k, reach * k]])
    low, high = points.min(axis=0), points.max(axis=0)
    centre, half = 0.5 * (low + high), 0.55 * float((high - low).max())
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1.0, 1.0, 1.0))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ax.view_init(elev=32.0, azim=-62.0)
    ax.legend(loc="upper left", fontsize=9, framealpha=0.9)
    ax.set_title("The part along the axis stays, the part across it turns")
    return fig


def hamilton_cycle() -> Figure:
    r"""Draw :math:`i, j, k` as the coordinate axes and the cycle :math:`i \to j \to k \to i`.

    Left: the unit vectors of the three axes, each product of two of them drawn at the third
    (the cross products :math:`\mathbf{e}_x \times \mathbf{e}_y = \mathbf{e}_z` and so on, computed
    with :func:`numpy.cross`). Right: the three units on a circle; following an arrow gives a
    product with a plus sign (:math:`ij = k`), going against it a minus sign (:math:`ji = -k`).

    Examples
    --------
    >>> from rotors.book import plotting
    >>> fig = plotting.hamilton_cycle()
    >>> [t.get_text() for t in fig.axes[1].texts][:3]
    ['$i$', '$j$', '$k$']
    """
    fig = Figure(figsize=(6.4, 3.4), layout="constrained", facecolor=_FACE)  # phone: 6.4 in at most
    ax = fig.add_subplot(1, 2, 1, projection="3d", facecolor=_FACE)
    axes = np.eye(3)
    names = ["i", "j", "k"]
    colors = list(_style.AXES)  # i, j, k along x, y, z
    for n in range(3):
        a, b = axes[n], axes[(n + 1) % 3]
        c = np.cross(a, b)
        _arrow3d(ax, np.zeros(3), c, colors[(n + 2) % 3], f"{names[n]}{names[(n + 1) % 3]}")
        _label3d(ax, c, rf"${names[(n + 2) % 3]} = {names[n]}{names[(n + 1) % 3]}$"
                 f"\n({'xyz'[(n + 2) % 3]} axis)",
                 colors[(n + 2) % 3], _CYCLE_OFFSETS[(n + 2) % 3])
    # a curved arrow from i towards j around k, as the right hand curls
    t = np.linspace(0.1, 0.5 * np.pi - 0.15, 40)
    curl = 0.55 * np.stack([np.cos(t), np.sin(t), np.zeros_like(t)], axis=1)
    ax.plot(*curl.T, color=_GREY, lw=1.2)
    ax.quiver(*curl[-2], *(curl[-1] - curl[-2]), color=_GREY, arrow_length_ratio=6.0)
    ax.set_xlim(0, 1.1)
    ax.set_ylim(0, 1.1)
    ax.set_zlim(0, 1.2)
    ax.set_box_aspect((1.0, 1.0, 1.1))
    ax.set_axis_off()
    ax.view_init(elev=24.0, azim=30.0)
    ax.set_title("Units as axes: products\nas cross products", fontsize=11)

    right = fig.add_subplot(1, 2, 2, facecolor=_FACE)
    places = np.exp(1j * (np.pi / 2 - 2 * np.pi * np.arange(3) / 3))
    for name, z, color in zip(names, places, colors):
        right.text(z.real, z.imag, f"${name}$", fontsize=20, color=color,
                   ha="center", va="center")
    for n in range(3):
        a, b = places[n], places[(n + 1) % 3]
        head, tail = 0.8 * b + 0.2 * a, 0.8 * a + 0.2 * b
        right.annotate("", xy=(head.real, head.imag), xytext=(tail.real, tail.imag),
                       arrowprops={"arrowstyle": "-|>", "color": _GREY, "lw": 1.5,
                                   "connectionstyle": "arc3,rad=-0.3"})
        mid = 0.5 * (a + b) * 2.25  # outside the arc, which bulges out to about 0.8
        third = names[(n + 2) % 3]
        right.text(mid.real, mid.imag, f"${names[n]}{names[(n + 1) % 3]} = {third}$",
                   fontsize=11, color=_GREY, ha="center", va="center")
    right.text(0.0, -1.55, "with the arrow: $+$, against it: $-$", fontsize=10,
               color=_GREY, ha="center", va="center")
    right.set_xlim(-1.6, 1.6)
    right.set_ylim(-1.75, 1.5)
    right.set_aspect("equal")
    right.set_axis_off()
    right.set_title("The cycle i → j → k → i", fontsize=11)
    return fig
