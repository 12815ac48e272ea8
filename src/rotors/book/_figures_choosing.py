r"""Figures of chapter 10 (choosing a representation).

Re-exported by :mod:`rotors.book.plotting`. The figures draw what the measurements of
:mod:`rotors.book.compare` return (one motion read back in four representations; long chains of
products, their drift and its repair), on a transparent face in ink that reads on the book's
light and dark pages alike (:func:`rotors.book._style.for_both_pages`).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from . import _style
from .compare import readback

__all__ = ["readback_figure", "drift_figure"]

_FACE = "none"  # transparent: the figure sits on the page, light or dark (plotting.py)
_FONT = 10


def _axes(fig: Figure, *args, **kwargs) -> Axes:
    """Add axes with the light face, a faint grid and tick labels sized for a phone."""
    ax = fig.add_subplot(*args, facecolor=_FACE, **kwargs)
    ax.tick_params(labelsize=_FONT - 1)
    ax.grid(True, color="0.9")
    return ax


def _broken(x: np.ndarray, y: np.ndarray, jump: float) -> tuple[np.ndarray, np.ndarray]:
    """Insert NaN between samples whose values differ by more than ``jump`` (no vertical lines)."""
    cut = np.flatnonzero(np.abs(np.diff(y)) > jump) + 1
    return np.insert(x.astype(float), cut, np.nan), np.insert(y.astype(float), cut, np.nan)


def readback_figure(axis: ArrayLike = (0.0, 1.0, 0.0), samples: int = 361) -> Figure:
    r"""Draw one full turn about ``axis`` as read back by :func:`rotors.book.compare.readback`, four
    panels.

    Each panel plots the components of one representation against the turn angle (degrees);
    lines are broken where a component jumps between two samples by more than ten times the
    largest step of the matrix entries, so a jump shows as a gap, not a steep line.
    """
    angles = np.linspace(0.0, 2.0 * np.pi, samples)
    values = readback(angles, axis)
    degrees = np.degrees(angles)
    jump = 10.0 * np.abs(np.diff(values["matrix"], axis=0)).max()
    fig = Figure(figsize=(6.4, 6.2), facecolor=_FACE)  # fixed margins: a layout engine is slow
    fig.subplots_adjust(left=0.17, right=0.83, top=0.98, bottom=0.09, hspace=0.12)
    panels = [("Euler angles", "ZYX\nangles (°)", np.degrees(values["Euler angles"]),
               ["yaw", "pitch", "roll"], np.degrees(jump)),
              ("rotation vector", "rotation\nvector (rad)", values["rotation vector"],
               ["$r_x$", "$r_y$", "$r_z$"], jump),
              ("quaternion", "quaternion\n($s \\geq 0$)", values["quaternion"],
               ["$s$", "$x$", "$y$", "$z$"], jump),
              ("matrix", "matrix\nentries", values["matrix"], None, jump)]
    dashes = ["-", "--", ":", "-."]
    # yaw, pitch and roll turn about z, y and x: each drawn in its axis's colour
    colours = {"Euler angles": (_style.Z, _style.Y, _style.X), "rotation vector": _style.AXES,
               "quaternion": _style.COMPONENTS}
    for i, (name, ylabel, v, labels, gap) in enumerate(panels):
        ax = _axes(fig, 4, 1, i + 1)
        for j in range(v.shape[1]):
            x, y = _broken(degrees, v[:, j], gap)
            if labels is not None:
                style = {"lw": 2.6 - 0.5 * j, "color": colours[name][j], "ls": dashes[j]}
            else:
                style = {"lw": 1.0, "color": "0.45"}
            ax.plot(x, y, label=None if labels is None else labels[j], gid=name, **style)
        ax.set_ylabel(ylabel, fontsize=_FONT - 1)
        if name == "Euler angles":
            ax.set_yticks([-180, -90, 0, 90, 180])
        ax.set_xticks([0, 90, 180, 270, 360])
        ax.set_xlim(0, 360)
        if labels is not None:
            ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=_FONT - 1,
                      framealpha=0.9)
        if i < 3:
            ax.tick_params(labelbottom=False)
    ax.set_xlabel("turn angle about the axis (°)", fontsize=_FONT)
    fig.align_ylabels()
    return fig


def _decades(ax: Axes, ylim: tuple[float, float], step: int = 1) -> None:
    """Log axes with major ticks every ``step`` decades and no minor ticks (fast to draw)."""
    from matplotlib.ticker import LogLocator, NullLocator

    ax.set_ylim(*ylim)
    low, high = np.log10(ylim)
    ax.set_yticks(10.0 ** np.arange(np.ceil(low), high + 0.5, step))
    ax.yaxis.set_minor_locator(NullLocator())
    ax.xaxis.set_major_locator(LogLocator(numticks=8))
    ax.xaxis.set_minor_locator(NullLocator())


def drift_figure(chain: Mapping[str, np.ndarray], repair: Mapping[str, np.ndarray]) -> Figure:
    """Draw the results of :func:`rotors.book.compare.drift_experiment` (two panels) and
    :func:`rotors.book.compare.repair_errors` (one)."""
    fig = Figure(figsize=(6.4, 7.4), facecolor=_FACE)  # fixed margins: a layout engine is slow
    fig.subplots_adjust(left=0.13, right=0.97, top=0.96, bottom=0.085, hspace=0.55)
    step = chain["step"]
    ax = _axes(fig, 3, 1, 1)
    ax.loglog(step, chain["orthogonality"], color=_style.SERIES[1], lw=1.5,
              label=r"matrix, $\|R^{\mathsf{T}}R - I\|$", gid="orthogonality")
    ax.loglog(step, np.maximum(chain["norm"], 1e-17), color=_style.SERIES[0], lw=1.5,
              label=r"quaternion, $||q| - 1|$", gid="norm")
    _decades(ax, (1e-17, 1e-10))  # the decades above the curves hold the legend
    ax.set_ylabel("constraint error", fontsize=_FONT)
    ax.set_title("Composing small random rotations, one product at a time", fontsize=_FONT + 1)
    ax.legend(loc="upper left", fontsize=_FONT - 1, framealpha=0.9)
    ax = _axes(fig, 3, 1, 2)
    for name, color, style in (("matrix, Gram-Schmidt", _style.SERIES[2], "-"),
                               ("matrix, SVD", _style.SERIES[1], "--"),
                               ("quaternion, normalised", _style.SERIES[0], "-")):
        ax.loglog(step, np.maximum(chain[name], 1e-17), color=color, ls=style, lw=1.5, label=name,
                  gid=name)
    _decades(ax, (1e-17, 1e-10))  # the decades above the curves hold the legend
    ax.set_xlabel("number of products", fontsize=_FONT)
    ax.set_ylabel("angle error (rad)", fontsize=_FONT)
    ax.legend(loc="upper left", fontsize=_FONT - 1, framealpha=0.9)
    ax = _axes(fig, 3, 1, 3)
    ax.loglog(repair["matrix error"], repair["Gram-Schmidt"], "o-", color=_style.SERIES[2], lw=1.5,
              label="Gram-Schmidt", gid="Gram-Schmidt")
    ax.loglog(repair["matrix error"], np.maximum(repair["SVD"], 1e-17), "s--",
              color=_style.SERIES[1],
              lw=1.5, label="SVD", gid="SVD")
    ax.loglog(repair["norm error"], np.maximum(repair["normalise"], 1e-17), "^-",
              color=_style.SERIES[0],
              lw=1.5, label="normalise (quaternion)", gid="normalise",
              clip_on=False)  # its exact zeros sit on the bottom edge: whole markers, not halves
    _decades(ax, (1e-17, 1.0), step=3)
    ax.set_xlabel(r"constraint error before the repair", fontsize=_FONT)
    ax.set_ylabel("angle added (rad)", fontsize=_FONT)
    ax.set_title("What a repair does to a stretched rotation", fontsize=_FONT + 1)
    # the legend between the Gram-Schmidt line (above) and the other two (below)
    ax.legend(loc="lower right", bbox_to_anchor=(1.0, 0.12), fontsize=_FONT - 1, framealpha=0.9)
    return fig
