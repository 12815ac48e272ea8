r"""Figures of chapters 6 and 7 (rotation matrices, conversions, Euler angles).

Re-exported by :mod:`rotors.book.plotting`. Each function computes what it draws with
:mod:`rotors.quaternion` and returns a :class:`matplotlib.figure.Figure` on a transparent
face, in ink that reads on the book's light and dark pages alike
(:func:`rotors.book._style.for_both_pages`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from .. import quaternion
from . import _style

__all__ = ["double_cover", "matrix_to_quaternion_error", "gimbal_lock"]

_FACE = "none"  # transparent: the figure sits on the page, light or dark (plotting.py)
_COMPONENTS = ("$s$", "$x$", "$y$", "$z$")
# The nine entries of a rotation matrix, told apart by two cues: the row by the hue (x, y, z:
# vermilion, bluish green, blue, the book's axis colours), the column by the lightness and the
# dash (darker solid, middle dashed, lighter dotted; relative luminance 0.135, 0.19 and 0.265).
# Any two entries differ in hue or in lightness and dash, every colour keeps a contrast of at
# least 3:1 against the white page and the dark one (tests/book/test_figures.py), and two
# entries of one column stay apart for colour-blind readers (tests/book/test_colours.py).
_ENTRY_COLORS = (("#b73e0a", "#d6490c", "#f35b19"),
                 ("#007658", "#008a67", "#00a178"),
                 ("#1762d1", "#2976e7", "#4d8deb"))
_ENTRY_DASHES = ("-", (0, (5.0, 1.8)), (0, (1.2, 1.4)))
_ENTRY_WIDTHS = (1.5, 1.6, 2.1)  # a dotted line needs more ink to read as a line


def _entry_style(n: int) -> dict:
    """Line properties of matrix entry ``n`` (0 to 8, row by row): colour, dash, width, label."""
    row, col = divmod(n, 3)
    return {"color": _ENTRY_COLORS[row][col], "ls": _ENTRY_DASHES[col], "lw": _ENTRY_WIDTHS[col],
            "label": f"$R_{{{row + 1}{col + 1}}}$"}


def _entry_legend(fig: Figure, ax, **kwargs) -> None:
    """The entries' legend laid out as the matrix: three rows of three, under the figure."""
    handles, labels = ax.get_legend_handles_labels()
    entries = [(h, lab) for h, lab in zip(handles, labels) if lab.startswith("$R_")]
    # a legend with three columns fills column by column: hand it the matrix by columns
    order = [entries[3 * row + col] for col in range(3) for row in range(3)]
    fig.legend(*zip(*order), ncols=3, loc="outside lower center", handlelength=2.6,
               columnspacing=1.6, **kwargs)


def _half_turn_path(axis: ArrayLike, angles: np.ndarray) -> np.ndarray:
    """Return :math:`[\\cos\\tfrac{t}{2}, \\mathbf{k}\\sin\\tfrac{t}{2}]` along ``angles``, no sign
    choice."""
    k = np.asarray(axis, dtype=float)
    k = k / np.linalg.norm(k)
    half = angles[:, None] / 2.0
    return np.concatenate([np.cos(half), k * np.sin(half)], axis=-1)


def _pi_ticks(ax, stop: float) -> None:
    """Put ticks at multiples of pi up to ``stop``, labelled 0, π, 2π, ..."""
    ticks = np.arange(0.0, stop + 1e-9, np.pi)
    labels = ["0", "π"] + [f"{n}π" for n in range(2, len(ticks))]
    ax.set_xticks(ticks, labels[: len(ticks)])


def double_cover(axis: ArrayLike = (2.0, 3.0, 6.0), samples: int = 401) -> Figure:
    r"""Plot :math:`q(t) = [\cos\tfrac{t}{2}, \mathbf{k}\sin\tfrac{t}{2}]` and how far
    :math:`q(t)` and its matrix are from where they started, over :math:`0 \le t \le 4\pi`.

    The top panel draws the four components of :math:`q(t)`, followed continuously (no
    canonical sign is chosen). The bottom panel draws two distances against the same
    :math:`t`: the quaternion's, :math:`\lVert q(t) - q(0) \rVert`, and the matrix's,
    :math:`\lVert R(t) - I \rVert` (Frobenius norm) with :math:`R(t)` from
    :func:`rotors.quaternion.to_matrix`. Dashed lines mark :math:`t = 2\pi`, where the matrix is
    back at :math:`I` (distance 0) while the quaternion is as far from :math:`q(0)` as a unit
    quaternion can be (distance 2: :math:`q = -q(0)`); dots mark the two values there.

    Parameters
    ----------
    axis : array_like, shape (3,)
        The axis :math:`\mathbf{k}` (normalised here).
    samples : int
        Number of angles from 0 to :math:`4\pi`.

    Examples
    --------
    >>> from rotors.book import plotting
    >>> fig = plotting.double_cover()
    >>> [line.get_gid() for line in fig.axes[1].get_lines()][:2]
    ['quaternion distance', 'matrix distance']
    """
    t = np.linspace(0.0, 4.0 * np.pi, samples)
    q = _half_turn_path(axis, t)
    matrices = quaternion.to_matrix(q)
    q_far = np.linalg.norm(q - q[0], axis=-1)
    R_far = np.linalg.norm(matrices - np.eye(3), axis=(-2, -1))
    fig = Figure(figsize=(6.4, 5.6), layout="constrained", facecolor=_FACE)  # phone: 6.4 in at most
    top, bottom = fig.subplots(2, 1, sharex=True)
    for n, name in enumerate(_COMPONENTS):
        top.plot(t, q[:, n], color=_style.COMPONENTS[n], ls=_style.DASHES[n], lw=1.8, label=name)
    # one colour per object, hues apart from the components' above: the quaternion in the
    # rotor's olive, solid; the matrix in indigo, dashed
    quat, mat = {"color": _style.ROTOR, "ls": "-"}, {"color": _style.SERIES[5], "ls": "--"}
    bottom.plot(t, q_far, lw=2.0, gid="quaternion distance", **quat)
    bottom.plot(t, R_far, lw=2.0, gid="matrix distance", **mat)
    at = 2.0 * np.pi
    q_at = float(np.linalg.norm(_half_turn_path(axis, np.array([at]))[0] - q[0]))
    R_at = float(np.linalg.norm(quaternion.to_matrix(_half_turn_path(axis, np.array([at]))[0])
                                - np.eye(3)))
    bottom.plot([at, at], [q_at, R_at], "o", color="0.3", ms=5, gid="at 2π", zorder=3)
    # direct labels on the curves: no legend to look up
    bottom.annotate(f"$\\Vert q(t) - q(0)\\Vert = {q_at:.0f}$\n$q = -q(0)$", (at, q_at),
                    xytext=(0, 9), textcoords="offset points", color=quat["color"],
                    fontsize=10, ha="center", va="bottom", gid="quaternion label")
    bottom.annotate(f"$\\Vert R(t) - I\\Vert = {abs(R_at):.0f}$: $R = I$", (at, R_at),
                    xytext=(22, 5), textcoords="offset points", color=mat["color"],
                    fontsize=10, va="bottom", gid="matrix label",
                    arrowprops={"arrowstyle": "-", "color": mat["color"], "lw": 0.8})
    for ax in (top, bottom):
        ax.set_facecolor(_FACE)
        ax.axvline(at, color="0.45", ls="--", lw=1.0)
        ax.grid(True, color="0.9")
    top.axhline(0.0, color="0.8", lw=0.8, zorder=0)
    top.set_ylim(-1.15, 1.15)
    top.set_title(r"the quaternion $q(t)$: back to itself only at $t = 4\pi$")
    top.set_ylabel("component")
    # the legend below its panel, in a row: on a phone a legend beside a panel would take
    # a sixth of the width from the curves
    top.legend(loc="upper center", bbox_to_anchor=(0.5, -0.04), ncols=4, fontsize=9,
               frameon=False, handlelength=2.6, columnspacing=1.6)
    bottom.set_title("distance from the start:\nthe matrix is home at $2\\pi$, $q$ is not")
    bottom.set_ylabel("distance")
    bottom.set_ylim(0.0, 3.15)
    bottom.set_xlabel(r"rotation angle $t$ about $\mathbf{k}$ (radians)")
    _pi_ticks(bottom, 4.0 * np.pi)
    return fig


def _naive_from_matrix(R: ArrayLike) -> np.ndarray:
    r"""Return the textbook quaternion of ``R``: :math:`s = \tfrac12\sqrt{1 + \operatorname{tr} R}`,
    :math:`\mathbf{u} = (R_{32} - R_{23}, R_{13} - R_{31}, R_{21} - R_{12})/(4s)`.

    Chapter 7's counter-example, defined there, and drawn (by default) for contrast with
    :func:`rotors.quaternion.from_matrix`: this formula divides by :math:`s`, which vanishes
    at a half-turn, so it loses accuracy near one and returns inf or NaN where rounding makes
    :math:`1 + \operatorname{tr} R \le 0`. Not for use.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors.book._figures_matrix import _naive_from_matrix
    >>> _naive_from_matrix(np.eye(3))
    array([1., 0., 0., 0.])
    """
    m = np.asarray(R, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        s = np.sqrt(1.0 + np.trace(m, axis1=-2, axis2=-1)) / 2.0
        u = np.stack([m[..., 2, 1] - m[..., 1, 2], m[..., 0, 2] - m[..., 2, 0],
                      m[..., 1, 0] - m[..., 0, 1]], axis=-1)
        return np.concatenate([s[..., None], u / (4.0 * s[..., None])], axis=-1)


def matrix_to_quaternion_error(axis: ArrayLike = (2.0, 3.0, 6.0),
                               distances: ArrayLike | None = None,
                               naive: Callable[[np.ndarray], ArrayLike] | None = None) -> Figure:
    r"""Plot the error of two matrix-to-quaternion methods for turns by :math:`\pi - \delta`.

    For each distance :math:`\delta` from a half-turn, :math:`q` is
    :func:`rotors.quaternion.from_axis_angle` of ``axis`` and :math:`\pi - \delta`, and
    :math:`R` its :func:`~rotors.quaternion.to_matrix`. Drawn on log scales: the distance
    :math:`|\hat q - q|` (the smaller of :math:`\hat q \mp q`) for the naive formula
    ``naive`` (a function of the matrices (n, 3, 3); by default the textbook formula
    :math:`s = \tfrac12\sqrt{1 + \operatorname{tr} R}`,
    :math:`\mathbf{u} = (R_{32} - R_{23}, R_{13} - R_{31}, R_{21} - R_{12})/(4s)`, as chapter 7
    writes it) and for :func:`rotors.quaternion.from_matrix`. Distances where the naive formula
    returns inf or NaN (where rounding makes :math:`1 + \operatorname{tr} R \le 0`), if any, are
    marked with crosses at 1.

    Examples
    --------
    >>> from rotors.book import plotting
    >>> fig = plotting.matrix_to_quaternion_error((1.0, 2.0, 2.0))
    >>> [line.get_label() for line in fig.axes[0].get_lines()]
    ['naive: $s = \\sqrt{1 + \\mathrm{tr}\\,R}\\,/\\,2$', 'naive: inf or NaN',
    'quaternion.from_matrix']
    """
    delta = np.logspace(-12.0, 0.0, 49) if distances is None else np.asarray(distances, dtype=float)
    q = quaternion.from_axis_angle(axis, np.pi - delta)
    R = quaternion.to_matrix(q)

    def error(estimate: np.ndarray) -> np.ndarray:
        return np.minimum(np.linalg.norm(estimate - q, axis=-1),
                          np.linalg.norm(estimate + q, axis=-1))

    formula = _naive_from_matrix if naive is None else naive
    naive_q = np.asarray(formula(R), dtype=float)
    if naive_q.shape != q.shape:
        raise ValueError(f"naive must return quaternions of shape {q.shape}, got {naive_q.shape}")
    naive, robust = error(naive_q), error(quaternion.from_matrix(R))
    floor = 2.0**-60  # an exact answer is drawn at the bottom of the log axis
    finite = np.isfinite(naive)
    fig = Figure(figsize=(6.4, 3.8), layout="constrained", facecolor=_FACE)
    ax = fig.add_subplot(facecolor=_FACE)
    ax.loglog(delta[finite], np.maximum(naive[finite], floor), "o-", color=_style.SERIES[1],
              ms=3.5, lw=1.4,
              label=r"naive: $s = \sqrt{1 + \mathrm{tr}\,R}\,/\,2$")
    if not finite.all():
        ax.loglog(delta[~finite], np.full(np.count_nonzero(~finite), 1.0), "x",
                  color=_style.SERIES[1], ms=7,
                  label="naive: inf or NaN")
    ax.loglog(delta, np.maximum(robust, floor), "s-", color=_style.SERIES[0], ms=3.0, lw=1.4,
              label="quaternion.from_matrix")
    ax.set_xlabel(r"distance from a half-turn, $\delta = \pi - \theta$ (radians)")
    ax.set_ylabel(r"error $|\hat q - q|$")
    ax.set_title("Matrix to quaternion near a half-turn")
    ax.set_ylim(1e-19, 10.0)
    ax.grid(True, which="major", color="0.88")
    ax.legend(loc="upper right", fontsize=9, framealpha=0.9)
    return fig


def gimbal_lock(seq: str = "ZYX", first: float = 0.5, third: float = 0.2,
                middles: ArrayLike = (np.pi / 2, np.pi / 3), trade: float = np.pi / 2) -> Figure:
    r"""Plot the matrix of Euler angles :math:`(\alpha_0 + \lambda, \beta, \gamma_0 + \lambda)`
    against :math:`\lambda`.

    One panel for each middle angle :math:`\beta` in ``middles``; each draws the nine entries
    of :func:`rotors.quaternion.to_matrix` of :func:`rotors.quaternion.from_euler` for
    :math:`\lambda` from ``-trade`` to ``trade``, where the first and third angles grow
    together. At gimbal lock (:math:`\beta = \pm\pi/2` for a Tait-Bryan ``seq``) the entries
    stay constant, for :math:`\beta = \pi/2` in ``"ZYX"`` because only
    :math:`\alpha - \gamma` matters there. Dots mark :math:`\lambda = 0` and
    :math:`\lambda = \tfrac12` ``trade``: two different angle triples.

    Examples
    --------
    >>> from rotors.book import plotting
    >>> fig = plotting.gimbal_lock()
    >>> len(fig.axes), [len(ax.get_lines()) for ax in fig.axes]
    (2, [10, 10])
    """
    lam = np.linspace(-trade, trade, 181)
    marks = np.array([0.0, 0.5 * trade])
    betas = np.atleast_1d(np.asarray(middles, dtype=float))
    fig = Figure(figsize=(6.4, 4.0), layout="constrained", facecolor=_FACE)  # phone: 6.4 in at most
    axes = fig.subplots(1, betas.size, sharey=True, squeeze=False)[0]
    for ax, beta in zip(axes, betas):
        ax.set_facecolor(_FACE)
        angles = np.stack([first + lam, np.full_like(lam, beta), third + lam], axis=-1)
        entries = quaternion.to_matrix(quaternion.from_euler(seq, angles)).reshape(-1, 9)
        for n in range(9):
            ax.plot(np.degrees(lam), entries[:, n], **_entry_style(n))
        at_marks = np.stack([first + marks, np.full_like(marks, beta), third + marks], axis=-1)
        marked = quaternion.to_matrix(quaternion.from_euler(seq, at_marks)).reshape(-1, 9)
        ax.plot(np.repeat(np.degrees(marks), 9), marked.ravel(), "o", color="0.3", ms=3.5)
        # the idea of the panel, read off what it draws: one rotation, or a turning body
        still = np.ptp(entries, axis=0).max() < 1e-9
        ax.set_title(rf"$\beta = {np.degrees(beta):.4g}°$: "
                     + ("one rotation" if still else "the body turns"))
        ax.set_xlabel(r"$\lambda$ (degrees)", fontsize=9)
        ax.set_xticks(np.degrees([-trade, -0.5 * trade, 0.0, 0.5 * trade, trade]))
        ax.set_ylim(-1.1, 1.1)
        ax.grid(True, color="0.9")
    axes[0].set_ylabel(f"entry of the matrix of {seq!r}")
    _entry_legend(fig, axes[0], fontsize=9, frameon=False)
    return fig
