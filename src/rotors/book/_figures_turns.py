r"""Figures of a body turning, for chapters 6 to 8 and the landing page.

Re-exported by :mod:`rotors.book.plotting`. A body is a paper dart (nose along its x axis,
wings along y, fin along z) with its three axes in the book's red, green and blue, named at
their tips; each pose is computed with :mod:`rotors.quaternion`. Every drawn axis or path is a
line whose ``gid`` names it, so the tests read back what was drawn.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
from numpy.typing import ArrayLike

from .. import _checks, quaternion
from . import _style

__all__ = [
    "turns_do_not_commute",
    "gimbal_axes",
    "double_cover_body",
    "nose_paths",
    "cover_picture",
]

_FACE = "none"  # transparent: the figure sits on the page, light or dark (plotting.py)
_FONT = 11
_DART = np.array(
    [[0.9, 0.0, 0.0], [-0.45, 0.55, 0.0], [-0.45, -0.55, 0.0], [-0.2, 0.0, 0.0], [-0.45, 0.0, 0.35]]
)
_FACES = ((0, 1, 3), (0, 3, 2), (0, 3, 4))


def _unit(q: ArrayLike, name: str) -> np.ndarray:
    a = _checks.quaternion(q, name)
    if a.shape != (4,) or abs(np.linalg.norm(a) - 1.0) > 1e-9:
        raise ValueError(f"{name} must be one unit quaternion")
    return a


def _space(
    fig: Figure, position: tuple, limit: float = 1.1, elev: float = 22.0, azim: float = -60.0
) -> Axes:
    ax = fig.add_subplot(*position, projection="3d", facecolor=_FACE)
    ax.view_init(elev=elev, azim=azim)
    for name, colour in zip("xyz", _style.AXES):
        getattr(ax, f"set_{name}lim")(-limit, limit)
        getattr(ax, f"set_{name}ticks")([])
        getattr(ax, f"set_{name}label")(name, color=colour, fontsize=_FONT, labelpad=-12)
    ax.set_box_aspect((1, 1, 1), zoom=1.0)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_pane_color((0.97, 0.97, 0.96, 1.0))
    ax.grid(False)
    return ax


def _dart(
    ax: Axes,
    q: np.ndarray,
    at: ArrayLike = (0.0, 0.0, 0.0),
    scale: float = 1.0,
    alpha: float = 0.45,
    colour: str = _style.GUIDE,
    gid: str = "dart",
    axes: bool = True,
    names: bool = True,
) -> np.ndarray:
    """Draw the dart turned by ``q`` at ``at``; return its matrix."""
    matrix = quaternion.to_matrix(q)
    origin = np.asarray(at, dtype=float)
    points = origin + scale * _DART @ matrix.T
    faces = Poly3DCollection(
        [points[list(f)] for f in _FACES],
        facecolor=colour,
        alpha=alpha,
        edgecolor=_style.TEXT,
        linewidth=0.4,
    )
    faces.set_gid(gid)
    ax.add_collection3d(faces)
    if axes:
        for column, name, colour_ in zip(matrix.T, "xyz", _style.AXES):
            tip = origin + 1.05 * scale * column
            (line,) = ax.plot(*np.stack([origin, tip]).T, color=colour_, lw=2.0)
            line.set_gid(f"{gid} {name}")
            if names:
                ax.text(
                    *(origin + 1.22 * scale * column),
                    name,
                    color=colour_,
                    fontsize=_FONT,
                    fontweight="bold",
                    ha="center",
                    va="center",
                )
    return matrix


def turns_do_not_commute(
    first: ArrayLike | None = None,
    second: ArrayLike | None = None,
    names: tuple[str, str] = ("90° about z", "90° about y"),
) -> Figure:
    r"""Two turns in both orders, side by side: the end poses differ.

    Left, the body turned by ``first`` and then by ``second`` (both about the world's axes):
    :math:`q = r_2\,r_1`; right, the other order, :math:`q = r_1\,r_2`
    (:func:`rotors.quaternion.mul`). The faint grey dart is the pose after the turn taken
    first, the blue one the end pose, with its axes.
    Defaults: 90° about :math:`z` and 90° about :math:`y`. Two 3D panels, 6.4 x 3.4 inches.

    Examples
    --------
    >>> from rotors.book import plotting
    >>> fig = plotting.turns_do_not_commute()
    >>> [ax.get_title() for ax in fig.axes]
    ['first 90° about z,\nthen 90° about y', 'first 90° about y,\nthen 90° about z']
    """
    r1 = (
        quaternion.from_axis_angle([0.0, 0.0, 1.0], np.pi / 2)
        if first is None
        else _unit(first, "first")
    )
    r2 = (
        quaternion.from_axis_angle([0.0, 1.0, 0.0], np.pi / 2)
        if second is None
        else _unit(second, "second")
    )
    fig = Figure(figsize=(6.4, 3.4), layout="constrained", facecolor=_FACE)
    for n, (a, b, na, nb) in enumerate(((r1, r2, *names), (r2, r1, *names[::-1]))):
        ax = _space(fig, (1, 2, n + 1))
        _dart(ax, a, alpha=0.15, axes=False, gid="after the first turn")
        _dart(ax, quaternion.mul(b, a), gid="end", colour=_style.V_PERP, alpha=0.55)
        ax.set_title(f"first {na},\nthen {nb}", fontsize=_FONT)  # two lines: the titles meet
    return fig


def gimbal_axes(
    seq: str = "ZYX",
    first: float = 0.6,
    third: float = 0.3,
    pitches: Sequence[float] = (np.pi / 6, np.pi / 2),
) -> Figure:
    r"""The three gimbal axes of the intrinsic ``seq`` drawn where they point, at two pitches.

    For the angles :math:`(\text{first}, \beta, \text{third})`
    (:func:`rotors.quaternion.from_euler`), axis 1 is fixed in the world, axis 2 is turned by
    the first angle, axis 3 (the body's own) by the first two; the body is drawn inside. At
    :math:`\beta = 90°` axes 1 and 3 lie along one line. Two 3D panels, 6.4 x 3.5 inches.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors.book import plotting
    >>> fig = plotting.gimbal_axes()
    >>> ax = fig.axes[1]
    >>> a1, a3 = (np.array([c[-1] for c in line.get_data_3d()]) for line in ax.get_lines()
    ...           if line.get_gid() in ("axis 1", "axis 3"))
    >>> round(abs(float(a1 @ a3)) / float(np.linalg.norm(a1) * np.linalg.norm(a3)), 12)
    1.0
    """
    if len(seq) != 3 or len(set(seq)) != 3 or set(seq) - set("XYZ"):
        raise ValueError(
            f"seq must be an intrinsic Tait–Bryan sequence such as 'ZYX', got {seq!r}")
    basis = dict(zip("XYZ", np.eye(3)))
    fig = Figure(figsize=(6.4, 3.5), layout="constrained", facecolor=_FACE)
    dashes = ("-", "--", ":")
    for n, beta in enumerate(pitches):
        angles = (first, float(beta), third)
        q = quaternion.from_euler(seq, np.array(angles))
        carried = [np.array([1.0, 0, 0, 0]), quaternion.from_axis_angle(basis[seq[0]], angles[0])]
        carried.append(
            quaternion.mul(carried[1], quaternion.from_axis_angle(basis[seq[1]], angles[1]))
        )
        ax = _space(fig, (1, 2, n + 1), limit=1.3)
        _dart(ax, q, scale=0.75, alpha=0.35, axes=False, gid="body")
        for i, (c, a) in enumerate(zip(carried, seq)):
            direction = quaternion.rotate(c, basis[a])
            colour = _style.AXES["XYZ".index(a)]
            (line,) = ax.plot(
                *np.stack([-1.25 * direction, 1.25 * direction]).T,
                color=colour,
                lw=2.6 - 0.4 * i,
                ls=dashes[i],
            )
            line.set_gid(f"axis {i + 1}")
            ax.text(
                *(1.42 * direction),
                f"{i + 1}",
                color=colour,
                fontsize=_FONT + 1,
                fontweight="bold",
                ha="center",
                va="center",
            )
        lock = abs(
            float(
                quaternion.rotate(carried[0], basis[seq[0]])
                @ quaternion.rotate(carried[2], basis[seq[2]])
            )
        )
        ax.set_title(
            f"pitch {np.degrees(beta):.0f}°: "
            + ("axes 1 and 3 on one line" if lock > 1 - 1e-12 else "three directions"),
            fontsize=_FONT,
        )
    return fig


def double_cover_body(
    axis: ArrayLike = (0.0, 0.0, 1.0),
    marks: Sequence[float] = (0.0, np.pi / 2, np.pi, 3 * np.pi / 2, 2 * np.pi),
) -> Figure:
    r"""The double cover physically: :math:`q(t)` on its circle beside the body it turns.

    For :math:`q(t) = [\cos\tfrac{t}{2}, \mathbf{k}\sin\tfrac{t}{2}] =
    \exp(\mathbf{k}\,t/2)` (:func:`rotors.quaternion.exp`, which keeps the sign that
    :func:`rotors.quaternion.from_axis_angle` would make positive), left: :math:`q(t)` in the plane
    of 1 and
    :math:`\mathbf{k}` for :math:`t` from 0 to :math:`4\pi`, a full circle, the first turn of
    the body solid and the second dashed, with the ``marks`` labelled; right: the body at each
    mark, turned about :math:`\mathbf{k}`. At :math:`t = 2\pi` the body is home and
    :math:`q = -1`. One panel and one 3D panel, 6.4 x 3.3 inches.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors.book import plotting
    >>> fig = plotting.double_cover_body()
    >>> home = [l for l in fig.axes[0].get_lines() if l.get_gid() == "q at 2π"][0]
    >>> [round(float(c[0]), 12) + 0 for c in home.get_data()]
    [-1.0, 0.0]
    """
    k = _checks.unit_axis(axis)
    fig = Figure(figsize=(6.4, 3.3), layout="constrained", facecolor=_FACE)
    left = fig.add_subplot(1, 2, 1, facecolor=_FACE)

    def q_of(t: np.ndarray) -> np.ndarray:
        return quaternion.exp(quaternion.pure(k * (np.asarray(t, dtype=float)[..., None] / 2.0)))

    t = np.linspace(0.0, 4 * np.pi, 241)
    q = q_of(t)
    along = q[:, 1:] @ k
    half = t <= 2 * np.pi
    left.plot(q[half, 0], along[half], color=_style.ROTOR, lw=2.4, gid="first turn")
    left.plot(q[~half, 0], along[~half], color=_style.ROTOR, lw=1.6, ls="--", gid="second turn")
    # direct labels inside the circle, where no mark or line is
    left.text(0.0, 0.45, "first turn\n$0 \\leq t \\leq 2\\pi$", ha="center", va="center",
              fontsize=_FONT - 2, color=_style.ROTOR, gid="first turn label")
    left.text(0.0, -0.45, "second turn\n(dashed)", ha="center", va="center",
              fontsize=_FONT - 2, color=_style.ROTOR, gid="second turn label")
    right = fig.add_subplot(1, 2, 2, projection="3d", facecolor=_FACE)
    names = {0.0: "0", np.pi / 2: "π/2", np.pi: "π", 3 * np.pi / 2: "3π/2", 2 * np.pi: "2π"}
    for m in marks:
        qm = q_of(m)
        point = np.array([qm[0], qm[1:] @ k])
        name = names.get(float(m), f"{m:.2f}")
        left.plot(*point[:, None], "o", color=_style.TEXT, ms=5, gid=f"q at {name}")
        # the label just outside the circle, along the radius through the mark
        left.annotate(
            f"t = {name}",
            point,
            textcoords="offset points",
            xytext=tuple(7 * point),
            fontsize=_FONT - 1,
            color=_style.TEXT,
            ha="left" if point[0] > 0.3 else "right" if point[0] < -0.3 else "center",
            va="bottom" if point[1] > 0.3 else "top" if point[1] < -0.3 else "center",
        )
    left.set_xlabel("scalar part $s$", fontsize=_FONT)
    left.set_ylabel(r"part along $\mathbf{k}$", fontsize=_FONT)
    left.set_aspect("equal")
    left.set_xlim(-2.0, 2.0)
    left.set_ylim(-1.3, 1.45)
    left.set_xticks([-1, 0, 1])
    left.set_yticks([-1, 0, 1])
    left.axhline(0, color="0.85", lw=0.8, zorder=0)
    left.axvline(0, color="0.85", lw=0.8, zorder=0)
    left.set_title("$q(t)$: back to 1 only at $t = 4\\pi$", fontsize=_FONT)
    right.view_init(elev=25, azim=-60)
    for name_ in "xyz":  # the body's own axes are named at their tips
        getattr(right, f"set_{name_}lim")(-1.1, 1.1)
        getattr(right, f"set_{name_}ticks")([])
    right.set_box_aspect((1, 1, 1), zoom=1.1)
    right.grid(False)
    _dart(right, quaternion.from_axis_angle(k, np.pi / 2), alpha=0.12, axes=False, gid="t = π/2")
    _dart(right, quaternion.from_axis_angle(k, np.pi), alpha=0.12, axes=False, gid="t = π")
    _dart(
        right,
        quaternion.from_axis_angle(k, 2 * np.pi),
        alpha=0.55,
        colour=_style.V_PERP,
        gid="t = 2π",
    )
    right.plot(
        *np.stack([-1.1 * k, 1.1 * k]).T, color=_style.AXIS, ls=_style.AXIS_DASH, lw=1.2, gid="axis"
    )
    right.set_title("the body at $t = 2\\pi$: home", fontsize=_FONT)
    return fig


def nose_paths(keys: ArrayLike, samples_per_segment: int = 30) -> Figure:
    r"""The nose's path through ``keys`` under piecewise slerp and under squad, on the sphere.

    :func:`rotors.quaternion.slerp` between consecutive keys and
    :func:`rotors.quaternion.squad` through them (both with the short path taken) turn the
    body; its nose, the x axis, traces a path on the unit sphere: piecewise slerp bends at each
    key, squad passes through the keys smoothly. One 3D panel, 6.4 x 4.2 inches.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion
    >>> from rotors.book import plotting
    >>> keys = quaternion.from_euler("ZYX", [[0, 0, 0], [1.0, 0.5, 0], [2.0, -0.3, 0.4],
    ...                                      [2.8, 0.4, 0]])
    >>> fig = plotting.nose_paths(keys)
    >>> sorted(l.get_gid() for l in fig.axes[0].get_lines() if l.get_gid())
    ['keys', 'piecewise slerp', 'squad']
    """
    q = np.asarray(keys, dtype=float)
    if q.ndim != 2 or q.shape[1] != 4 or len(q) < 3:
        raise ValueError("keys must be at least three quaternions, shape (n, 4)")
    q = quaternion.normalize(q)
    for i in range(1, len(q)):  # the short path between neighbours, as both methods take it
        if q[i] @ q[i - 1] < 0:
            q[i] = -q[i]
    t = np.linspace(0.0, 1.0, samples_per_segment, endpoint=False)
    piecewise = np.concatenate(
        [quaternion.slerp(q[i], q[i + 1], t) for i in range(len(q) - 1)] + [q[-1:]]
    )
    smooth = quaternion.squad(q, np.linspace(0.0, len(q) - 1.0, len(piecewise)))
    fig = Figure(figsize=(6.4, 4.2), layout="constrained", facecolor=_FACE)
    ax = _space(fig, (1, 1, 1), limit=1.05, elev=28, azim=-40)
    # a sparse, faint sphere: the paths and the names of the keys read over it
    u, w = np.mgrid[0 : 2 * np.pi : 25j, 0 : np.pi : 13j]
    ax.plot_wireframe(np.cos(u) * np.sin(w), np.sin(u) * np.sin(w), np.cos(w), color="0.72",
                      lw=0.4, alpha=0.6)
    nose = lambda r: quaternion.to_matrix(r)[..., :, 0]  # noqa: E731 - one line, one use
    ax.plot(
        *nose(piecewise).T,
        color=_style.METHODS["slerp"],
        lw=2.2,
        gid="piecewise slerp",
        label="piecewise slerp",
    )
    ax.plot(
        *nose(smooth).T,
        color=_style.METHODS["Euler angles"],
        lw=1.8,
        ls="--",
        gid="squad",
        label="squad",
    )
    ax.plot(*nose(q).T, "o", color=_style.TEXT, ms=6, gid="keys", label="keys")
    ax.legend(loc="upper left", fontsize=_FONT - 1, framealpha=0.9)
    _name_keys(fig, ax, nose(q))
    return fig


def _name_keys(fig: Figure, ax: Axes, points: np.ndarray, gap: float = 16.0) -> None:
    r"""Name the keys :math:`q_0, q_1, \dots` at ``points`` (n, 3) on the picture: each name
    ``gap`` pixels from its key, on the side away from the nearest other key as drawn (two keys
    far apart on the sphere can land close together in the view), else away from the middle
    of the sphere; placed in figure coordinates once the layout is settled."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    fig.set_layout_engine("none")  # keep the settled layout: the names are placed on it
    size = np.array(canvas.get_width_height(), dtype=float)
    pixels = _projected(ax, points)
    middle = _projected(ax, np.zeros((1, 3)))[0]
    for n, here in enumerate(pixels):
        others = np.delete(pixels, n, axis=0)
        nearest = others[np.argmin(np.linalg.norm(others - here, axis=1))]
        away = here - nearest if np.linalg.norm(here - nearest) < 4.0 * gap else here - middle
        away = away / max(np.linalg.norm(away), 1e-9)
        at = (here + gap * away) / size
        fig.text(at[0], at[1], f"$q_{n}$", fontsize=_FONT, color=_style.TEXT, ha="center",
                 va="center", gid="key name")


def cover_picture(axis: ArrayLike = (0.3, -0.2, 1.0), angle: float = 2.2, steps: int = 5) -> Figure:
    r"""The landing page's picture: a dart turned about an axis, in ``steps`` equal steps.

    :func:`rotors.quaternion.slerp` from 1 to the turn by ``angle`` about ``axis``
    (:func:`rotors.quaternion.from_axis_angle`) gives equal steps of one turn; the darts grow
    less faint along the way, each carried round the axis by its own turn; the path they ride
    on is drawn, and the axis. One 3D panel, 6.4 inches wide and as high as the picture: the
    view is cropped to what it draws (the limits close round the drawn points, then zoomed and
    centred until they fill the figure), so no part of the box stays empty. Save it without
    ``bbox_inches="tight"``, which would cut it to the 3D panel's square.

    Examples
    --------
    >>> from rotors.book import plotting
    >>> fig = plotting.cover_picture(steps=3)
    >>> sum(1 for c in fig.axes[0].collections if c.get_gid() and c.get_gid().startswith("step"))
    3
    """
    k = _checks.unit_axis(axis)
    if not 2 <= steps <= 12:
        raise ValueError(f"steps must be 2 to 12, got {steps}")
    end = quaternion.from_axis_angle(k, angle)
    start = np.array([1.0, 0.0, 0.0, 0.0])
    fig = Figure(figsize=(6.4, 3.6), facecolor=_FACE)
    ax = _space(fig, (1, 1, 1), limit=2.2, elev=20, azim=-75)
    ax.set_position((0.0, 0.0, 1.0, 1.0))  # the whole figure: no margins to stay empty
    e1 = np.cross(k, [0.0, 0.0, 1.0]) if abs(k[2]) < 0.9 else np.cross(k, [1.0, 0.0, 0.0])
    arm = 1.4 * np.cross(e1, k) / np.linalg.norm(e1)  # each dart rides round the axis
    path = quaternion.slerp(start, end, np.linspace(0.0, 1.0, 60))
    ax.plot(*quaternion.rotate(path, arm).T, color=_style.ROTATED, lw=1.6, ls=":", gid="nose path")
    ax.plot(
        *np.stack([-1.2 * k, 1.2 * k]).T, color=_style.AXIS, ls=_style.AXIS_DASH, lw=1.4, gid="axis"
    )
    drawn = [quaternion.rotate(path, arm), np.stack([-1.2 * k, 1.2 * k])]
    for n, s in enumerate(np.linspace(0.0, 1.0, steps)):
        last = n == steps - 1
        q = quaternion.slerp(start, end, s)
        at = quaternion.rotate(q, arm)
        drawn.append(at + 0.7 * _DART @ quaternion.to_matrix(q).T)
        if last:  # its axes, named at 1.22 of their length
            drawn.append(at + 0.7 * 1.3 * quaternion.to_matrix(q).T)
        _dart(
            ax,
            q,
            at=quaternion.rotate(q, arm),
            scale=0.7,
            alpha=0.15 + 0.45 * s,
            colour=_style.V_PERP if last else _style.GUIDE,
            gid=f"step {n}",
            axes=last,
        )
    ax.set_axis_off()
    _crop(ax, fig, np.concatenate(drawn))
    return fig


def _projected(ax: Axes, points: np.ndarray) -> np.ndarray:
    """Where 3D ``points`` (n, 3) land on ``ax``'s canvas, in pixels (n, 2)."""
    from mpl_toolkits.mplot3d import proj3d

    x, y, _ = proj3d.proj_transform(*points.T, ax.get_proj())
    return ax.transData.transform(np.column_stack([x, y]))


def _crop(ax: Axes, fig: Figure, points: np.ndarray, margin: float = 0.03) -> None:
    """Fit the 3D view to ``points`` (n, 3), everything ``ax`` draws: one scale on every axis,
    the view zoomed until their picture fills the figure up to ``margin`` on its tighter side,
    and moved so that the picture's middle is the figure's."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    lo, hi = points.min(axis=0), points.max(axis=0)
    half = max(float((hi - lo).max()) / 2.0, 1e-9)
    centre = (lo + hi) / 2.0

    def frame(c: np.ndarray, zoom: float) -> np.ndarray:
        for name, middle in zip("xyz", c):
            getattr(ax, f"set_{name}lim")(middle - half, middle + half)
        ax.set_box_aspect((1.0, 1.0, 1.0), zoom=zoom)
        canvas.draw()
        return _projected(ax, points)

    # an Axes3D draws in a square and clips to it: let the picture use the whole figure
    for artist in (*ax.get_lines(), *ax.collections, *ax.texts):
        artist.set_clip_on(False)
    canvas = FigureCanvasAgg(fig)
    pixels = frame(centre, 1.0)
    # the figure takes the picture's shape, at its width
    width = fig.get_figwidth()
    aspect = float(np.ptp(pixels[:, 1]) / np.ptp(pixels[:, 0]))
    fig.set_figheight(float(np.clip(width * aspect, 0.35 * width, 0.8 * width)))
    size = np.array(canvas.get_width_height(), dtype=float)
    pixels = frame(centre, 1.0)
    zoom = float(np.min((1.0 - 2.0 * margin) * size / np.ptp(pixels, axis=0)))
    pixels = frame(centre, zoom)
    # the view's pixels per unit step along x, y and z, measured: move the centre so that the
    # picture's middle lands on the figure's
    here = _projected(ax, centre[None])[0]
    steps = np.array([_projected(ax, (centre + 0.1 * half * e)[None])[0] - here
                      for e in np.eye(3)]).T / (0.1 * half)
    miss = size / 2.0 - (pixels.min(axis=0) + pixels.max(axis=0)) / 2.0
    frame(centre - np.linalg.lstsq(steps, miss, rcond=None)[0], zoom)
