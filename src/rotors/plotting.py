r"""The book's figures, drawn from the package's own numbers.

Each function computes what it shows with :mod:`rotors` and returns a
:class:`matplotlib.figure.Figure` (no global pyplot state), so a chapter draws a figure in one
line and the tests can call the same function and inspect what it drew.
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from . import planar

__all__ = ["unit_circle", "rotor_product", "wrapped_angle"]

_CIRCLE = planar.rotor(np.linspace(0.0, 2.0 * np.pi, 361))


def _complex_plane(ax: Axes, title: str) -> None:
    """Draw the unit circle and the real and imaginary axes on ``ax``."""
    ax.plot(_CIRCLE.real, _CIRCLE.imag, color="0.55", lw=1.2)
    ax.axhline(0.0, color="0.8", lw=0.8, zorder=0)
    ax.axvline(0.0, color="0.8", lw=0.8, zorder=0)
    ax.set_aspect("equal")
    ax.set_xlim(-1.75, 1.75)
    ax.set_ylim(-1.4, 1.4)
    ax.set_xlabel("real part")
    ax.set_ylabel("imaginary part")
    ax.set_title(title)


def _arrow(ax: Axes, z: complex, color: str, label: str) -> None:
    """Draw the unit complex number ``z`` as an arrow from the origin."""
    ax.annotate(
        "", xy=(z.real, z.imag), xytext=(0.0, 0.0),
        arrowprops={"arrowstyle": "-|>", "color": color, "lw": 2.0},
    )
    ax.plot([], [], color=color, lw=2.0, label=label)


def _arc(ax: Axes, start: float, stop: float, radius: float, color: str) -> None:
    """Draw the arc of angles from ``start`` to ``stop`` at ``radius``."""
    arc = radius * planar.rotor(np.linspace(start, stop, 60))
    ax.plot(arc.real, arc.imag, color=color, lw=1.2)


def unit_circle(marked_degrees: ArrayLike = (0, 90, 180, 270), example_degrees: float = 35.0) -> Figure:
    r"""Draw orientations as points of the unit circle of the complex plane.

    Each angle in ``marked_degrees`` is drawn at :func:`rotors.planar.rotor` of it and labelled
    with the angle and the complex number; the angle ``example_degrees`` is drawn with its
    projections :math:`\cos\theta` and :math:`\sin\theta` on the axes.

    Examples
    --------
    >>> from rotors import plotting
    >>> fig = plotting.unit_circle()
    >>> [t.get_text().split(":")[0] for t in fig.axes[0].texts[:4]]
    ['0°', '90°', '180°', '270°']
    """
    marks = np.asarray(marked_degrees, dtype=float)
    fig = Figure(figsize=(5.2, 5.2), layout="constrained")
    ax = fig.add_subplot()
    _complex_plane(ax, "Orientations as unit complex numbers")
    points = planar.rotor(np.radians(marks))
    ax.plot(points.real, points.imag, "o", color="C0", ms=7, zorder=3)
    for deg, z in zip(marks, np.atleast_1d(points)):
        re, im = np.round(z.real, 12) + 0.0, np.round(z.imag, 12) + 0.0
        text = f"{deg:g}°: {re:g} {'+' if im >= 0 else '−'} {abs(im):g}i".replace("-", "−")
        ha = "left" if re > 0.5 else "right" if re < -0.5 else "center"
        va = "bottom" if im > 0.5 else "top" if im < -0.5 else "center"
        ax.text(1.08 * z.real, 1.08 * z.imag, text, ha=ha, va=va, fontsize=9, color="C0")
    theta = np.radians(example_degrees)
    z = complex(planar.rotor(theta))
    _arrow(ax, z, "C3", rf"$\cos\theta + i\sin\theta$, $\theta = {example_degrees:g}°$")
    ax.plot([z.real, z.real], [0.0, z.imag], ls="--", color="C3", lw=1.0)
    ax.plot([0.0, z.real], [0.0, 0.0], color="C2", lw=3.0, label=r"$\cos\theta$")
    ax.plot([z.real, z.real], [0.0, z.imag], color="C1", lw=3.0, label=r"$\sin\theta$")
    _arc(ax, 0.0, theta, 0.3, "C3")
    ax.annotate("", xy=(-0.75, 0.95), xytext=(-0.2, 1.25),
                arrowprops={"arrowstyle": "-|>", "color": "0.4", "connectionstyle": "arc3,rad=0.25"})
    ax.text(-0.9, 1.2, "positive:\ncounter-clockwise", fontsize=8, color="0.4", ha="center")
    ax.legend(loc="lower left", fontsize=8)
    return fig


def rotor_product(theta1: float, theta2: float) -> Figure:
    r"""Draw :math:`p` at ``theta1``, the rotor :math:`q` at ``theta2`` and their product :math:`pq`.

    The product is computed with :func:`rotors.planar.rotate`, so the figure shows what the
    package returns: an arrow at angle ``theta1 + theta2``.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import plotting
    >>> fig = plotting.rotor_product(np.pi / 6, np.pi / 3)
    >>> [line.get_label() for line in fig.axes[0].get_lines() if line.get_label()[0] != "_"]
    ['p (30°)', 'q (60°)', 'pq (90°)']
    """
    p = complex(planar.rotor(theta1))
    q = complex(planar.rotor(theta2))
    pq = complex(planar.rotate(p, theta2))
    fig = Figure(figsize=(5.2, 5.2), layout="constrained")
    ax = fig.add_subplot()
    _complex_plane(ax, "Multiplying rotors adds angles")
    for z, color, name in ((p, "C0", "p"), (q, "C2", "q"), (pq, "C3", "pq")):
        deg = np.degrees(planar.angle(z))
        _arrow(ax, z, color, f"{name} ({deg:.4g}°)")
        ax.text(1.12 * z.real, 1.12 * z.imag, f"${name}$", color=color, ha="center", va="center", fontsize=12)
    _arc(ax, 0.0, theta1, 0.25, "C0")
    _arc(ax, theta1, theta1 + theta2, 0.4, "C2")
    ax.legend(loc="lower left", fontsize=9)
    return fig


def wrapped_angle(theta: ArrayLike) -> Figure:
    r"""Plot a continuous motion ``theta`` read back as an angle, wrapped and unwrapped.

    The orientation :func:`rotors.planar.rotor` of ``theta`` is read back with
    :func:`rotors.planar.angle`, which lies in :math:`(-\pi, \pi]` and so jumps by
    :math:`2\pi`; :func:`numpy.unwrap` of that reading recovers the motion.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import plotting
    >>> fig = plotting.wrapped_angle(np.linspace(0, 6 * np.pi, 200))
    >>> len(fig.axes[0].get_lines())
    2
    """
    motion = np.asarray(theta, dtype=float)
    wrapped = planar.angle(planar.rotor(motion))
    fig = Figure(figsize=(7.0, 3.4), layout="constrained")
    ax = fig.add_subplot()
    step = np.arange(motion.size)
    ax.plot(step, np.degrees(wrapped), ".", ms=3, color="C3", label="planar.angle (wrapped)")
    ax.plot(step, np.degrees(np.unwrap(wrapped)), color="C0", lw=1.5, label="numpy.unwrap of it")
    ax.set_xlabel("sample")
    ax.set_ylabel("angle (degrees)")
    ax.set_title("The same motion, read as an angle")
    ax.legend(loc="upper left", fontsize=9)
    return fig


# Figures of Part II, one module per group of chapters (re-exported here under the book's names).
from ._figures_matrix import double_cover, gimbal_lock, matrix_to_quaternion_error, naive_from_matrix  # noqa: E402

__all__ += ["double_cover", "naive_from_matrix", "matrix_to_quaternion_error", "gimbal_lock"]
from ._figures_motion import (body_rates, euler_lerp, gyro_integration, interpolation_plane,  # noqa: E402
                              interpolation_speed, lerp, nlerp, piecewise_slerp, short_path,
                              small_angle_error, squad_rates)

__all__ += ["lerp", "nlerp", "euler_lerp", "piecewise_slerp", "body_rates", "interpolation_plane",
            "interpolation_speed", "short_path", "squad_rates", "small_angle_error", "gyro_integration"]
