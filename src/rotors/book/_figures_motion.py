r"""Figures of chapters 8 and 9 (interpolation, attitude error, kinematics).

Re-exported by :mod:`rotors.book.plotting`. Each function computes what it draws with
:mod:`rotors.quaternion` (or draws exactly the arrays it is given) and returns a
:class:`matplotlib.figure.Figure` on a transparent face, in ink that
reads on the book's light and dark pages alike (:func:`rotors.book._style.for_both_pages`).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from .. import quaternion
from . import _style
from .compare import euler_lerp
from ._tip_labels import label_tips

__all__ = [
    "interpolation_plane", "interpolation_speed", "short_path", "squad_rates", "small_angle_error",
    "gyro_integration", "error_axes",
]

_FACE = "none"  # transparent: the figure sits on the page, light or dark (plotting.py)
_FONT = 10
_GUIDE = "0.6"
_COLORS = _style.METHODS


def _axes(fig: Figure, *args, **kwargs) -> Axes:
    """Add axes with the light face, a faint grid and tick labels sized for a phone."""
    ax = fig.add_subplot(*args, facecolor=_FACE, **kwargs)
    ax.tick_params(labelsize=_FONT - 1)
    ax.grid(True, color="0.9")
    return ax


def interpolation_plane(q0: ArrayLike, q1: ArrayLike, samples: int = 9) -> Figure:
    r"""Draw lerp, nlerp and slerp from ``q0`` to ``q1`` in the plane of the two unit quaternions.

    All three are combinations of :math:`q_0` and :math:`q_1`, so they lie in the plane through
    the origin that contains both; the figure uses the orthonormal basis
    :math:`e_0 = q_0`, :math:`e_1 \propto q_1 - (q_0\cdot q_1)\,q_0` of that plane, in which
    the unit sphere of quaternions cuts the unit circle. Markers: ``samples`` equally spaced
    values of :math:`t` from 0 to 1 for each method. ``q0`` and ``q1`` must be unit and not
    parallel.

    Examples
    --------
    >>> from rotors import quaternion as qt
    >>> from rotors.book import plotting
    >>> fig = plotting.interpolation_plane([1.0, 0, 0, 0], qt.from_axis_angle([0, 0, 1.0], 2.6))
    >>> [line.get_label() for line in fig.axes[0].get_lines()][1:4]
    ['lerp (chord)', 'nlerp', 'slerp']
    """
    a, b = np.asarray(q0, dtype=float), np.asarray(q1, dtype=float)
    e1 = b - (a @ b) * a
    e1 = e1 / np.linalg.norm(e1)
    t = np.linspace(0.0, 1.0, samples)
    fig = Figure(figsize=(5.4, 4.2), layout="constrained", facecolor=_FACE)
    ax = _axes(fig)
    circle = np.linspace(0.0, 2.0 * np.pi, 361)
    ax.plot(np.cos(circle), np.sin(circle), color=_GUIDE, lw=1.0, label="unit circle")
    styles = {"lerp (chord)": (quaternion.lerp, "s", 7, "none"),
              "nlerp": (quaternion.nlerp, "o", 7, "none"),
              "slerp": (quaternion.slerp, "o", 3.5, None)}
    for name, (method, marker, size, face) in styles.items():
        q = method(a, b, t)
        color = _COLORS[name.split()[0]]
        ax.plot(q @ a, q @ e1, marker, ms=size, mfc=face or color, color=color, mew=1.3, label=name)
    ax.plot([1.0, b @ a], [0.0, b @ e1], color=_COLORS["lerp"], lw=0.8, zorder=0)
    ax.annotate("$q_0$", (1.0, 0.0), xytext=(8, -12), textcoords="offset points",
                fontsize=_FONT + 1)
    ax.annotate("$q_1$", (b @ a, b @ e1), xytext=(-6, 8), textcoords="offset points",
                fontsize=_FONT + 1)
    ax.set_aspect("equal")
    ax.set_xlim(min(-0.25, b @ a - 0.25), 1.25)
    ax.set_ylim(-0.25, 1.2)
    ax.set_xlabel(r"component along $q_0$", fontsize=_FONT)
    ax.set_ylabel(r"component along $e_1$", fontsize=_FONT)
    ax.legend(loc="lower left", fontsize=_FONT - 1)
    return fig


def interpolation_speed(q0: ArrayLike, q1: ArrayLike, seq: str = "ZYX",
                        samples: int = 201) -> Figure:
    r"""Plot the angular speed of lerp, nlerp, slerp and Euler-angle interpolation from ``q0`` to
    ``q1``.

    For each method, :func:`rotors.quaternion.angle_between` of successive samples (of
    ``samples`` equally spaced :math:`t` in :math:`[0, 1]`) divided by the step in :math:`t`,
    in degrees per unit of :math:`t`, drawn at the midpoints of the steps. lerp and nlerp give
    the same rotations (one is a positive multiple of the other), so their curves coincide;
    the Euler angles use :func:`rotors.book.compare.euler_lerp` with ``seq``.

    Examples
    --------
    >>> from rotors import quaternion as qt
    >>> from rotors.book import plotting
    >>> q1 = qt.from_euler("ZYX", [2.0, 0.6, -1.0])
    >>> fig = plotting.interpolation_speed([1.0, 0, 0, 0], q1)
    >>> [line.get_label() for line in fig.axes[0].get_lines()]
    ['lerp', 'nlerp', 'slerp', 'Euler angles (ZYX)']
    """
    t = np.linspace(0.0, 1.0, samples)
    mid = (t[:-1] + t[1:]) / 2.0
    methods = {"lerp": quaternion.lerp, "nlerp": quaternion.nlerp, "slerp": quaternion.slerp,
               "Euler angles": lambda a, b, s: euler_lerp(a, b, s, seq)}
    fig = Figure(figsize=(6.4, 3.6), layout="constrained", facecolor=_FACE)
    ax = _axes(fig)
    for name, method in methods.items():
        q = method(q0, q1, t)
        speed = np.degrees(quaternion.angle_between(q[:-1], q[1:])) / np.diff(t)
        style = {"lerp": ("-", 4.0), "nlerp": ("--", 1.6)}.get(name, ("-", 1.8))
        label = f"Euler angles ({seq})" if name == "Euler angles" else name
        ax.plot(mid, speed, style[0], lw=style[1], color=_COLORS[name], label=label)
    ax.set_xlabel("interpolation parameter $t$", fontsize=_FONT)
    ax.set_ylabel("angular speed (° per unit $t$)", fontsize=_FONT)
    ax.set_xlim(0.0, 1.0)
    # the speed axis starts at 0: a truncated axis would make the differences look larger
    # than they are
    ax.set_ylim(0.0, 1.15 * max(line.get_ydata().max() for line in ax.get_lines()))
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=_FONT - 1, frameon=False)
    return fig


def short_path(q0: ArrayLike, q1: ArrayLike, samples: int = 201) -> Figure:
    r"""Plot the angle turned from ``q0`` along the short and the long interpolation to ``q1``.

    Short: :func:`rotors.quaternion.slerp`, which replaces :math:`q_1` by :math:`-q_1` when
    :math:`q_0\cdot q_1 < 0`. Long: the product form :math:`q_0\exp(t\log(q_0^{*}q_1))` with
    ``q1`` as given (meant for :math:`q_0\cdot q_1 < 0`). The curves are the running sum of
    :func:`~rotors.quaternion.angle_between` of successive samples, in degrees: the total
    angle the body has turned by parameter :math:`t`.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> from rotors.book import plotting
    >>> q1 = -qt.from_axis_angle([0.0, 0.0, 1.0], np.radians(100.0))
    >>> fig = plotting.short_path([1.0, 0, 0, 0], q1)
    >>> [round(float(line.get_ydata()[-1]), 6) for line in fig.axes[0].get_lines()]
    [100.0, 260.0]
    """
    a = np.asarray(q0, dtype=float)
    t = np.linspace(0.0, 1.0, samples)
    short = quaternion.slerp(a, q1, t)
    step = quaternion.log(quaternion.mul(quaternion.conj(a), q1))
    long = quaternion.mul(a, quaternion.exp(t[:, None] * step))
    fig = Figure(figsize=(6.4, 3.4), layout="constrained", facecolor=_FACE)
    ax = _axes(fig)
    for q, label, color in ((short, "slerp (short path: $-q_1$)", _style.SERIES[0]),
                            (long, r"$q_0(q_0^{*}q_1)^t$ with $q_0\cdot q_1 < 0$ (long path)",
                             _style.SERIES[1])):
        turned = np.concatenate([[0.0], np.cumsum(np.degrees(quaternion.angle_between(q[:-1],
                                                                                      q[1:])))])
        ax.plot(t, turned, color=color, lw=2.0, label=label)
    ax.set_xlabel("interpolation parameter $t$", fontsize=_FONT)
    ax.set_ylabel("angle turned so far (°)", fontsize=_FONT)
    ax.set_xlim(0.0, 1.0)
    ax.set_yticks(np.arange(0.0, 361.0, 60.0))
    ax.legend(loc="upper left", fontsize=_FONT - 1)
    return fig


def squad_rates(keys: ArrayLike, samples_per_segment: int = 200) -> Figure:
    r"""Plot the body angular velocity of piecewise slerp and of squad through ``keys``.

    Keys sit at :math:`t = 0, 1, \dots, n-1`; the rates are :func:`rotors.quaternion.body_rates` of
    each curve sampled at ``samples_per_segment`` steps per segment, in radians per unit of
    :math:`t`. Top panel: :func:`rotors.quaternion.piecewise_slerp`; bottom:
    :func:`rotors.quaternion.squad`. One line per component :math:`\omega_x, \omega_y, \omega_z`;
    dashed vertical lines at the keys.

    Examples
    --------
    >>> from rotors import quaternion as qt
    >>> from rotors.book import plotting
    >>> keys = qt.from_euler("ZYX", [[0, 0, 0], [1.0, 0.3, 0], [1.5, -0.4, 0.8], [2.5, 0, 0.2]])
    >>> fig = plotting.squad_rates(keys)
    >>> [len(ax.get_lines()) for ax in fig.axes]
    [7, 7]
    """
    n = len(np.asarray(keys))
    t = np.linspace(0.0, n - 1.0, (n - 1) * samples_per_segment + 1)
    dt = t[1] - t[0]
    mid = (t[:-1] + t[1:]) / 2.0
    fig = Figure(figsize=(6.4, 4.8), layout="constrained", facecolor=_FACE)
    top = _axes(fig, 2, 1, 1)
    bottom = _axes(fig, 2, 1, 2, sharex=top)
    for ax, curve, title in ((top, quaternion.piecewise_slerp, "piecewise slerp"),
                             (bottom, quaternion.squad, "squad")):
        omega = quaternion.body_rates(curve(keys, t), dt)
        for n_axis, name in enumerate("xyz"):
            ax.plot(mid, omega[:, n_axis], color=_style.AXES[n_axis], ls=_style.DASHES[n_axis],
                    lw=1.8,
                    label=rf"$\omega_{name}$")
        for key in range(n):
            ax.axvline(key, color=_GUIDE, ls="--", lw=0.9)
        ax.set_title(title, fontsize=_FONT + 1)
        ax.set_ylabel("rad per unit $t$", fontsize=_FONT)
    top.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=_FONT - 1, frameon=False)
    bottom.set_xlabel("parameter $t$ (keys at whole numbers)", fontsize=_FONT)
    bottom.set_xticks(np.arange(n))
    return fig


def small_angle_error(angles: ArrayLike, axis: ArrayLike = (2.0, -3.0, 6.0)) -> Figure:
    r"""Plot how far the small-angle form :math:`[1, \delta\boldsymbol{\theta}/2]` is from the exact
    rotor, on log scales, and each error divided by its leading term.

    For each angle :math:`\theta` and :math:`\delta\boldsymbol{\theta} = \theta\mathbf{u}`
    (``axis`` normalised): the distance :math:`|e^{[0, \delta\boldsymbol{\theta}/2]} -
    [1, \delta\boldsymbol{\theta}/2]|` of the quaternions (circles), and the angle
    :func:`~rotors.quaternion.angle_between` the exact rotor and the (normalised) small-angle
    form (squares), both in radians. The measured errors are drawn as markers over the leading
    terms :math:`\theta^2/8` (dashed) and :math:`\theta^3/12` (dotted), each labelled at its
    end, so that the four are seen apart where they agree; the lower panel draws the ratio of
    each error to its leading term, 1 where the leading term is all there is.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors.book import plotting
    >>> fig = plotting.small_angle_error(np.logspace(-3, 0, 4))
    >>> [line.get_label() for line in fig.axes[0].get_lines()][:2]
    ['quaternion distance', 'rotation angle error']
    """
    theta = np.asarray(angles, dtype=float)
    u = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    half = theta[:, None] * u / 2.0
    exact = quaternion.exp(quaternion.pure(half))
    approx = np.concatenate([np.ones_like(theta)[:, None], half], axis=-1)
    distance = np.linalg.norm(exact - approx, axis=-1)
    angle = quaternion.angle_between(exact, approx)
    fig = Figure(figsize=(6.0, 5.0), layout="constrained", facecolor=_FACE)
    top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=(2.2, 1.0))
    for ax in (top, bottom):
        ax.set_facecolor(_FACE)
        ax.tick_params(labelsize=_FONT - 1)
        ax.grid(True, color="0.9")
    measured = (("quaternion distance", distance, "o", _style.SERIES[0], theta**2 / 8.0,
                 r"$\theta^2/8$", "--"),
                ("rotation angle error", angle, "s", _style.SERIES[1], theta**3 / 12.0,
                 r"$\theta^3/12$", ":"))
    for label, error, marker, colour, *_ in measured:
        # hollow markers: the leading term's line shows through where the two agree
        top.loglog(theta, error, marker, ms=5.0, mfc="none", mew=1.2, color=colour, label=label,
                   gid=label)
    for label, error, marker, colour, guide, guide_label, dash in measured:
        top.loglog(theta, guide, dash, color=_style.TEXT, lw=1.4, zorder=1.5,
                   label=f"leading term {guide_label}", gid=f"guide {guide_label}")
        top.annotate(guide_label, (theta[0], guide[0]), xytext=(-6, 0), ha="right",
                     textcoords="offset points", va="center", fontsize=_FONT,
                     color=_style.TEXT, gid="guide label")
        bottom.semilogx(theta, error / guide, marker + dash, ms=3.0, lw=1.2, color=colour,
                        gid=f"{label} ratio")
    bottom.axhline(1.0, color=_GUIDE, lw=0.8, zorder=0)
    top.set_ylabel("error (rad)", fontsize=_FONT)
    top.legend(loc="lower right", fontsize=_FONT - 1, handles=top.get_lines()[:2])
    top.set_xlim(theta.min() / 12.0, theta.max() * 2.0)  # room for the labels at the left
    bottom.set_ylabel("error / leading\nterm", fontsize=_FONT)
    bottom.set_ylim(0.8, 1.05)
    bottom.set_xlabel(r"rotation angle $\theta = |\delta\boldsymbol{\theta}|$ (rad)",
                      fontsize=_FONT)
    return fig


def gyro_integration(t: ArrayLike, truth: ArrayLike, estimates: Mapping[str, ArrayLike]) -> Figure:
    r"""Plot the norm drift and the attitude error of integrated attitudes against the truth.

    Top panel: :math:`|q_k| - 1` of each estimate over time ``t`` (seconds). Bottom panel: the
    attitude error :func:`~rotors.quaternion.angle_between` ``truth`` and each estimate, in
    degrees, on a log scale (where an error is exactly zero, as at the common start, the line
    has a gap).

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import quaternion as qt
    >>> from rotors.book import plotting
    >>> t = np.linspace(0.0, 1.0, 11)
    >>> truth = qt.from_axis_angle([0.0, 0.0, 1.0], t)
    >>> fig = plotting.gyro_integration(t, truth, {"scaled": 1.5 * truth})
    >>> float(fig.axes[0].get_lines()[0].get_ydata()[-1])
    0.5
    """
    time = np.asarray(t, dtype=float)
    fig = Figure(figsize=(6.4, 5.0), layout="constrained", facecolor=_FACE)
    top = _axes(fig, 2, 1, 1)
    bottom = _axes(fig, 2, 1, 2, sharex=top)
    styles = ("-", "--", "-", ":")
    widths = (3.2, 1.6, 1.8, 1.8)
    for n, (name, q) in enumerate(estimates.items()):
        est = np.asarray(q, dtype=float)
        color = _style.SERIES[n % len(_style.SERIES)]
        top.plot(time, quaternion.norm(est) - 1.0, styles[n % 4], lw=widths[n % 4], color=color,
                 label=name)
        error = np.degrees(quaternion.angle_between(truth, est))
        # an exact zero (the start) has no place on a log axis
        shown = np.where(error > 0.0, error, np.nan)
        bottom.semilogy(time, shown, styles[n % 4], lw=widths[n % 4], color=color, label=name)
    top.set_ylabel("$|q| - 1$", fontsize=_FONT)
    top.set_title("norm drift", fontsize=_FONT + 1)
    bottom.set_ylabel("attitude error (°)", fontsize=_FONT)
    bottom.set_title("angle between estimate and truth", fontsize=_FONT + 1)
    bottom.set_xlabel("time (s)", fontsize=_FONT)
    # below both panels, where it hides no curve (a drift may climb anywhere in either)
    fig.legend(*top.get_legend_handles_labels(), loc="outside lower center", ncols=2,
               fontsize=_FONT - 1, frameon=False)
    return fig


def error_axes(q_ref: ArrayLike, q_est: ArrayLike) -> Figure:
    r"""Draw the axis of the body error and of the world error between two orientations.

    Left panel, in the reference body's coordinates: its axes and the axis of the body (local)
    error :math:`e_b = q_r^{*}q_e`. Right panel, in world coordinates: the world axes (grey), the
    reference body's axes turned by :math:`R(q_r)` (thin, coloured), the axis of the world
    (global) error :math:`e_w = q_e q_r^{*}`, which is :math:`R(q_r)` times the body one, and,
    dotted, the body error's numbers read as world coordinates (the mix-up). Axes of unit length.

    Examples
    --------
    >>> from rotors import quaternion as qt
    >>> from rotors.book import plotting
    >>> fig = plotting.error_axes(qt.from_euler("ZYX", [1.2, 0.4, -0.3]),
    ...                           qt.from_euler("ZYX", [1.25, 0.35, -0.25]))
    >>> [ax.get_title() for ax in fig.axes]
    ['in the reference body', 'in the world']
    """
    ref = quaternion.normalize(np.asarray(q_ref, dtype=float))
    est = quaternion.normalize(np.asarray(q_est, dtype=float))
    body = quaternion.to_rotvec(quaternion.mul(quaternion.conj(ref), est))
    world = quaternion.to_rotvec(quaternion.mul(est, quaternion.conj(ref)))
    u_b, u_w = body / np.linalg.norm(body), world / np.linalg.norm(world)
    fig = Figure(figsize=(6.4, 3.6), layout="constrained", facecolor=_FACE)
    frame = quaternion.to_matrix(ref)
    # the body's axes in the book's x, y, z colours; the body error in pink, the world error
    # in ochre, each one colour wherever it is drawn
    body_colour, world_colour = _style.SERIES[3], _style.SERIES[4]
    names = ("x", "y", "z")
    for n, title in enumerate(("in the reference body", "in the world")):
        ax = fig.add_subplot(1, 2, n + 1, projection="3d", facecolor=_FACE)
        ax.set_title(title, fontsize=_FONT + 1)
        tips, texts, colours = [], [], []
        for j in range(3):
            if n == 0:
                axis, style = np.eye(3)[j], "-"
            else:
                ax.quiver(0, 0, 0, *np.eye(3)[j], color=_GUIDE, lw=1.0, arrow_length_ratio=0.08)
                tips.append(np.eye(3)[j])
                texts.append(f"${names[j].upper()}$")
                colours.append("0.4")
                axis, style = frame[:, j], "--"
            ax.quiver(0, 0, 0, *axis, color=_style.AXES[j], lw=1.2, linestyle=style,
                      arrow_length_ratio=0.08)
            tips.append(axis)
            texts.append(f"${names[j]}_b$")
            colours.append(_style.AXES[j])
        if n == 0:
            ax.quiver(0, 0, 0, *u_b, color=body_colour, lw=2.6, arrow_length_ratio=0.1,
                      gid="body error")
            tips.append(u_b)
            texts.append("axis of $e_b$")
            colours.append(body_colour)
        else:
            ax.quiver(0, 0, 0, *u_w, color=world_colour, lw=2.6, arrow_length_ratio=0.1,
                      gid="world error")
            ax.quiver(0, 0, 0, *u_b, color=body_colour, lw=1.6, linestyle=":",
                      arrow_length_ratio=0.1, gid="mix-up")
            tips += [u_w, u_b]
            texts += ["$e_w = R\\,e_b$", "$e_b$'s numbers"]
            colours += [world_colour, body_colour]
        label_tips(ax, tips, texts, colours, fontsize=_FONT)
        for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
            setter(-1.0, 1.0)
        ax.set_box_aspect((1, 1, 1))
        ax.set_xticklabels([])
        ax.set_yticklabels([])
        ax.set_zticklabels([])
        # look across the world error's axis, so that it is drawn at nearly full length
        ax.view_init(elev=18, azim=float(np.degrees(np.arctan2(u_w[1], u_w[0]))) + 75.0)
    return fig
