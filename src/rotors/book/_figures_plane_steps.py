r"""A figure of chapter 1: first-order steps leave the unit circle, rotor steps stay on it.

Re-exported by :mod:`rotors.book.plotting`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from .. import planar
from . import _style

__all__ = ["first_order_spiral"]


def first_order_spiral(step: float = 0.01, steps: int = 10_000) -> Figure:
    r"""Draw, in the complex plane, the orientation integrated with ``steps`` first-order
    factors :math:`1 + i\,\omega\Delta t` (``step`` :math:`= \omega\Delta t`, in radians)
    beside the same number of exact rotor factors :math:`e^{i\omega\Delta t}`.

    The first-order path (line ``gid="first order"``) spirals outward to the modulus
    :math:`(1 + \omega^2\Delta t^2)^{n/2}`; the exact path (``gid="exact"``) stays on the unit
    circle. Both start at 1; their end points carry ``gid="first order end"`` and
    ``gid="exact end"``.

    Examples
    --------
    >>> fig = first_order_spiral(0.01, 10_000)
    >>> spiral = [l for l in fig.axes[0].get_lines() if l.get_gid() == "first order"][0]
    >>> z = spiral.get_xdata() + 1j * spiral.get_ydata()
    >>> round(float(abs(z[-1])), 2)
    1.65
    >>> first_order_spiral(0.0)
    Traceback (most recent call last):
    ...
    ValueError: step must be positive and steps at least 1, got 0.0 and 10000
    """
    if not step > 0.0 or steps < 1:
        raise ValueError(f"step must be positive and steps at least 1, got {step} and {steps}")
    first = np.concatenate([[1.0 + 0j], np.cumprod(np.full(steps, 1.0 + 1j * step))])
    exact = np.concatenate([[1.0 + 0j], np.cumprod(np.full(steps, planar.rotor(step)))])
    fig = Figure(figsize=(5.2, 5.0), layout="constrained", facecolor="white")
    ax = fig.add_subplot()
    ax.set_facecolor("white")
    reach = 1.08 * float(np.abs(first).max())
    ax.plot(first.real, first.imag, color=_style.SERIES[1], lw=0.6, gid="first order",
            label=r"first-order factors $1 + i\,\omega\,\mathrm{d}t$")
    # solid, with a diamond every 500th step (dashes would fill in lap after lap: its
    # sixteen laps lie on one another); the diamonds tell it from the spiral without colour
    ax.plot(exact.real, exact.imag, color=_style.ROTOR, lw=2.2, gid="exact", marker="D",
            ms=4.5, markevery=500, label=r"rotor factors $e^{i\omega\,\mathrm{d}t}$")
    ax.plot(first[-1].real, first[-1].imag, "o", color=_style.SERIES[1], ms=6,
            gid="first order end")
    ax.plot(exact[-1].real, exact[-1].imag, "s", color=_style.ROTOR, ms=6, gid="exact end")
    ax.annotate(f"$|z| = {abs(first[-1]):.2f}$\nafter {steps:,} steps",
                xy=(first[-1].real, first[-1].imag), xytext=(0.98 * reach, -0.98 * reach),
                ha="right", va="bottom", fontsize=11, color=_style.SERIES[1],
                arrowprops={"arrowstyle": "-|>", "color": _style.SERIES[1], "lw": 1.0})
    ax.axhline(0.0, color="0.85", lw=0.8, zorder=0)
    ax.axvline(0.0, color="0.85", lw=0.8, zorder=0)
    ax.set_xlim(-reach, reach)
    ax.set_ylim(-reach, reach)
    ax.set_aspect("equal")
    ax.set_xlabel("real part", fontsize=11)
    ax.set_ylabel("imaginary part", fontsize=11)
    ax.tick_params(labelsize=10)
    fig.legend(loc="outside lower center", fontsize=10, frameon=False, ncols=2)
    return fig
