r"""Figures of chapter 1 (the plane), re-exported by :mod:`rotors.book.plotting`."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from .. import planar
from . import _style


_CIRCLE = planar.rotor(np.linspace(0.0, 2.0 * np.pi, 361))

_FACE = "none"  # transparent: the figure sits on the page, light or dark (plotting.py)
_FONT = 11  # points; the figures are at most 6.4 in wide, so this stays legible on a phone
_GUIDE = "0.6"  # circle, axes and annotations: a mid grey, visible on white and on dark


def _figure(width: float, height: float) -> tuple[Figure, Axes]:
    """A figure with the book's light face and one axes, fonts sized for a phone."""
    fig = Figure(figsize=(width, height), layout="constrained", facecolor=_FACE)
    ax = fig.add_subplot()
    ax.set_facecolor(_FACE)
    ax.tick_params(labelsize=_FONT - 1)
    return fig, ax


def _complex_plane(ax: Axes, title: str) -> None:
    """Draw the unit circle and the real and imaginary axes on ``ax``."""
    ax.plot(_CIRCLE.real, _CIRCLE.imag, color=_GUIDE, lw=1.2, gid="unit circle")
    ax.axhline(0.0, color="0.8", lw=0.8, zorder=0)
    ax.axvline(0.0, color="0.8", lw=0.8, zorder=0)
    ax.set_aspect("equal")
    ax.set_xlim(-1.65, 1.65)
    ax.set_ylim(-1.35, 1.35)
    ax.set_xticks([-1.0, 0.0, 1.0])
    ax.set_yticks([-1.0, 0.0, 1.0])
    ax.set_xlabel("real part", fontsize=_FONT)
    ax.set_ylabel("imaginary part", fontsize=_FONT)
    ax.set_title(title, fontsize=_FONT + 1)


def _arrow(ax: Axes, z: complex, color: str, label: str) -> None:
    """Draw the unit complex number ``z`` as an arrow from the origin."""
    ax.annotate(
        "", xy=(z.real, z.imag), xytext=(0.0, 0.0),
        arrowprops={"arrowstyle": "-|>", "color": color, "lw": 2.0, "shrinkA": 0, "shrinkB": 0},
    )
    ax.plot([], [], color=color, lw=2.0, label=label)


def _arc(ax: Axes, start: float, stop: float, radius: float, color: str, label: str = "",
         at: float = 0.5, offset: float = 0.17) -> None:
    """Draw the arc of angles from ``start`` to ``stop`` at ``radius``, ``label`` outside it.

    The label sits at the fraction ``at`` of the way along the arc (0.5: its middle), ``offset``
    beyond the arc's radius.

    The arc's line carries ``gid="arc"`` and the label text ``gid="arc label"``, so a test
    can find what was drawn.
    """
    arc = radius * planar.rotor(np.linspace(start, stop, 60))
    ax.plot(arc.real, arc.imag, color=color, lw=1.4, gid="arc")
    if label:
        middle = complex((radius + offset) * planar.rotor(start + at * (stop - start)))
        ax.text(middle.real, middle.imag, label, color=color, fontsize=_FONT, ha="center",
                va="center",
                gid="arc label")


def unit_circle(marked_degrees: ArrayLike = (0, 90, 180, 270),
                example_degrees: float = 35.0) -> Figure:
    r"""Draw orientations as points of the unit circle of the complex plane.

    Each angle in ``marked_degrees`` is drawn as a dot at :func:`rotors.planar.rotor` of it and
    labelled with the angle and the complex number, beside the dot and off the axes. The angle
    ``example_degrees`` (counter-clockwise, so a positive angle points above the real axis) is
    drawn as an arrow with an arc labelled :math:`\theta`, and the right triangle of its parts:
    a leg of length :math:`\cos\theta` along the real axis and a vertical leg of length
    :math:`\sin\theta` up to the tip.

    Examples
    --------
    >>> from rotors.book import plotting
    >>> fig = plotting.unit_circle()
    >>> [t.get_text().split(":")[0] for t in fig.axes[0].texts[:4]]
    ['0°', '90°', '180°', '270°']
    """
    marks = np.asarray(marked_degrees, dtype=float)
    fig, ax = _figure(5.0, 4.6)
    _complex_plane(ax, "Orientations as unit complex numbers")
    points = np.atleast_1d(planar.rotor(np.radians(marks)))
    ax.plot(points.real, points.imag, "o", color=_style.SERIES[0], ms=7, zorder=3, gid="marks")
    for deg, z in zip(np.atleast_1d(marks), points):
        re, im = np.round(z.real, 12) + 0.0, np.round(z.imag, 12) + 0.0
        text = f"{deg:g}°: {re:g} {'+' if im >= 0 else '−'} {abs(im):g}i".replace("-", "−")
        # beside the dot, diagonally off both axes, and inside the frame: right of the dot except
        # on the far left, where the label goes inside the circle; below the dot on the lower half
        ha = "left"
        va = "top" if im < -0.5 else "bottom"
        dx = 0.07
        dy = -0.07 if va == "top" else 0.07
        ax.text(z.real + dx, z.imag + dy, text, ha=ha, va=va, fontsize=_FONT - 1,
                color=_style.SERIES[0])
    theta = np.radians(example_degrees)
    z = complex(planar.rotor(theta))
    _arrow(ax, z, _style.V, rf"$\cos\theta + i\sin\theta$, $\theta = {example_degrees:g}°$")
    ax.plot([0.0, z.real], [0.0, 0.0], color=_style.X, lw=3.0, label=r"$\cos\theta$ (real part)",
            solid_capstyle="butt", gid="cos leg")
    ax.plot([z.real, z.real], [0.0, z.imag], color=_style.Y, lw=3.0,
            label=r"$\sin\theta$ (imaginary part)",
            solid_capstyle="butt", gid="sin leg")
    _arc(ax, 0.0, theta, 0.3, _style.V, r"$\theta$")
    start = complex(1.12 * planar.rotor(np.radians(110)))
    stop = complex(1.12 * planar.rotor(np.radians(155)))
    ax.annotate("", xy=(stop.real, stop.imag), xytext=(start.real, start.imag),
                arrowprops={"arrowstyle": "-|>", "color": _GUIDE,
                            "connectionstyle": "arc3,rad=0.2"})
    ax.text(-1.62, 1.33, "positive:\ncounter-clockwise", fontsize=_FONT - 2, color="0.45",
            ha="left",
            va="top")
    ax.legend(loc="lower left", fontsize=_FONT - 2, framealpha=0.9)
    return fig


def rotor_product(theta1: float, theta2: float) -> Figure:
    r"""Draw :math:`p` at ``theta1``, the rotor :math:`q` at ``theta2`` and their product
    :math:`pq`.

    The product is computed with :func:`rotors.planar.rotate`, so the figure shows what the
    package returns: an arrow at angle ``theta1 + theta2``. An arc from 0 to ``theta1`` is
    labelled with the angle of :math:`p`, and a second arc, from ``theta1`` to
    ``theta1 + theta2``, with the turn ``+theta2`` that :math:`q` adds.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors.book import plotting
    >>> fig = plotting.rotor_product(np.pi / 6, np.pi / 3)
    >>> [line.get_label() for line in fig.axes[0].get_lines() if line.get_label()[0] != "_"]
    ['p (30°)', 'q (60°)', 'pq (90°)']
    >>> [t.get_text() for t in fig.axes[0].texts if t.get_gid() == "arc label"]
    ['30°', '+60°']
    """
    p = complex(planar.rotor(theta1))
    q = complex(planar.rotor(theta2))
    pq = complex(planar.rotate(p, theta2))
    fig, ax = _figure(5.0, 4.6)
    _complex_plane(ax, "Multiplying rotors adds angles")
    for z, color, name in ((p, _style.V, "p"), (q, _style.ROTOR, "q"), (pq, _style.ROTATED, "pq")):
        deg = np.degrees(planar.angle(z))
        _arrow(ax, z, color, f"{name} ({deg:.4g}°)")
        ax.text(1.14 * z.real, 1.14 * z.imag, f"${name}$", color=color, ha="center", va="center",
                fontsize=_FONT + 2)
    _arc(ax, 0.0, theta1, 0.3, _style.V, f"{np.degrees(theta1):.4g}°".replace("-", "−"))
    # the label three quarters along, clear of the arrow q (which may point at the middle)
    _arc(ax, theta1, theta1 + theta2, 0.55, _style.ROTOR,
         f"{np.degrees(theta2):+.4g}°".replace("-", "−"), at=0.75, offset=0.3)
    ax.legend(loc="lower left", fontsize=_FONT - 1, framealpha=0.9)
    return fig


def wrapped_angle(theta: ArrayLike) -> Figure:
    r"""Plot a continuous motion ``theta`` read back as an angle, wrapped and unwrapped.

    The orientation :func:`rotors.planar.rotor` of ``theta`` is read back with
    :func:`rotors.planar.angle`, which lies in :math:`(-\pi, \pi]` and so jumps by
    :math:`2\pi`. The reading is drawn as a solid line that is broken at each jump (no vertical
    connector), :func:`numpy.unwrap` of the reading as a thicker line beneath it; the edges
    :math:`\pm 180°` of the interval are dashed, and the angle axis is ticked at multiples of
    :math:`180°`. The unwrapped line is what the readings give, which equals ``theta`` only up
    to a multiple of :math:`2\pi` fixed by the first sample.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors.book import plotting
    >>> fig = plotting.wrapped_angle(np.linspace(0, 6 * np.pi, 200))
    >>> [line.get_gid() for line in fig.axes[0].get_lines()]
    ['unwrapped', 'reading', 'edge', 'edge']
    """
    motion = np.asarray(theta, dtype=float)
    reading = np.degrees(planar.angle(planar.rotor(motion)))
    unwrapped = np.degrees(np.unwrap(np.radians(reading)))
    broken = reading.copy()
    jumps = np.flatnonzero(np.abs(np.diff(reading)) > 180.0)
    broken = np.insert(broken, jumps + 1, np.nan)  # a gap instead of a vertical connector
    step = np.insert(np.arange(motion.size, dtype=float), jumps + 1, np.nan)
    fig, ax = _figure(5.4, 3.3)
    ax.plot(np.arange(motion.size), unwrapped, color=_style.SERIES[0], lw=3.5, alpha=0.55,
            gid="unwrapped",
            label="np.unwrap(reading)")
    ax.plot(step, broken, color=_style.SERIES[1], lw=1.6, gid="reading",
            label="reading, in (−180°, 180°]")
    for edge in (-180.0, 180.0):
        ax.axhline(edge, color=_GUIDE, lw=1.0, ls="--", zorder=0, gid="edge")
    low = 180.0 * np.floor(min(np.nanmin(unwrapped), -180.0) / 180.0)
    high = 180.0 * np.ceil(max(np.nanmax(unwrapped), 180.0) / 180.0)
    ticks = np.arange(low, high + 1.0, 180.0)
    ax.set_yticks(ticks, [f"{t:g}°".replace("-", "−") for t in ticks])
    ax.set_ylim(low - 40.0, high + 40.0)
    ax.set_xlabel("sample", fontsize=_FONT)
    ax.set_ylabel("angle", fontsize=_FONT)
    ax.set_title("One steady motion, read back as an angle", fontsize=_FONT + 1)
    ax.legend(loc="upper left", fontsize=_FONT - 1, framealpha=0.9)
    return fig
