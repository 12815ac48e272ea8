r"""The book's animations: figures that move, played in the static page without a kernel.

Each function computes every frame with the package (:mod:`rotors.planar`,
:mod:`rotors.rodrigues`, :mod:`rotors.quaternion`), draws it with matplotlib and renders the
whole motion with :meth:`matplotlib.animation.Animation.to_jshtml`: PNG frames embedded in
the HTML, JavaScript inline, and controls to play, pause, step and scrub with a slider. It
returns an :class:`Animation`, which a notebook (and so the book) displays as that HTML, and
which keeps the numbers of every frame for the tests.

The HTML is made offline: matplotlib's template links a remote icon font for its buttons;
that link is removed and the icons are drawn as inline SVG, so nothing is loaded from the
network. The image carries ``alt`` text, and a still frame is offered as PNG for outputs that
cannot play (PDF). Frames are drawn at 72 dpi on an opaque light face and stored as PNG of
64 colours (one palette for all frames), so that a page stays light and the figure reads on
the dark theme too.
"""

from __future__ import annotations

import base64
import html as _html
import io
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import matplotlib as mpl
import numpy as np
from matplotlib.animation import FuncAnimation
from matplotlib.axes import Axes
from matplotlib.artist import Artist
from matplotlib.backend_bases import FigureCanvasBase
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from numpy.typing import ArrayLike
from PIL import Image

from . import _checks, planar, quaternion, rodrigues
from .plotting import _complex_plane

__all__ = ["Animation", "unit_circle_rotor", "rodrigues_sweep", "left_product_leak",
           "sandwich_double_angle", "double_cover", "gimbal_lock", "interpolation_race", "gyro_drift"]

#: Frames are rendered at this resolution (pixels per inch of the figure size).
DPI = 72
#: Each frame is stored as a PNG of this many colours, one palette for all frames (no flicker).
COLOURS = 64
#: Largest embedded animation, in MB of base64 text (matplotlib's ``animation.embed_limit``).
EMBED_LIMIT_MB = 3.0
_FACE = "#fbfbf8"  # light and opaque: dark text on it stays legible in a dark theme
_FONT = 9
_GUIDE = "0.6"
_FRAME = re.compile(r'frames\[(\d+)\] = "data:image/png;base64,([^"]*)"')

# Matplotlib's buttons use a remote icon font; these inline icons (16 x 16) replace it.
_SHAPES = {
    "minus": '<rect x="3" y="7" width="10" height="2"/>',
    "plus": '<rect x="3" y="7" width="10" height="2"/><rect x="7" y="3" width="2" height="10"/>',
    "play": '<polygon points="4,2 14,8 4,14"/>',
    "play fa-flip-horizontal": '<polygon points="12,2 2,8 12,14"/>',
    "pause": '<rect x="3" y="2" width="3.5" height="12"/><rect x="9.5" y="2" width="3.5" height="12"/>',
    "step-forward": '<polygon points="3,2 11,8 3,14"/><rect x="11" y="2" width="2" height="12"/>',
    "step-backward": '<rect x="3" y="2" width="2" height="12"/><polygon points="13,2 5,8 13,14"/>',
    "fast-forward": ('<polygon points="1,2 7,8 1,14"/><polygon points="7,2 13,8 7,14"/>'
                     '<rect x="13" y="2" width="2" height="12"/>'),
    "fast-backward": ('<rect x="1" y="2" width="2" height="12"/><polygon points="9,2 3,8 9,14"/>'
                      '<polygon points="15,2 9,8 15,14"/>'),
}
_ICON = re.compile(r'<i class="fa fa-([a-z -]+)"></i>')
_REMOTE_FONT = re.compile(r'<link rel="stylesheet"\s+href="https?://[^"]*font-awesome[^"]*">\s*')
_STYLE = """<style>
.animation { max-width: 100%; }
.animation img { max-width: 100%; height: auto; }
input[type=range].anim-slider { max-width: 100%; }
.anim-buttons button svg { width: 14px; height: 14px; vertical-align: middle; fill: currentColor; }
</style>
"""


@dataclass(frozen=True, repr=False)
class Animation:
    """An animation rendered to HTML, with the numbers behind its frames.

    Displayed in a notebook (and in the book) as ``html``, the output of
    :meth:`~matplotlib.animation.Animation.to_jshtml` made offline; as PNG (for PDF) it is
    the still frame ``still``.

    Its fields: ``html``, the self-contained HTML (frames as base64 PNG, the player's
    script and controls); ``frames``, the number of frames; ``data``, what is drawn, by name,
    per frame along the first axis (and fixed values); ``figure``, the figure the frames were
    drawn on; ``draw_frame``, the function that draws frame ``k`` on it (the tests read back
    what it drew); ``still``, the frame shown as PNG where the animation cannot play.

    Examples
    --------
    >>> from rotors import animations
    >>> movie = animations.unit_circle_rotor(frames=3)
    >>> repr(movie).startswith("<Animation: 3 frames, ")
    True
    >>> movie._repr_html_() == movie.html, movie._repr_png_()[:4] == bytes([137]) + b"PNG"
    (True, True)
    """

    html: str
    frames: int
    data: Mapping[str, np.ndarray]
    figure: Figure
    draw_frame: Callable[[int], object]
    still: int = 0
    _png: bytes = field(default=b"", compare=False)

    def _repr_html_(self) -> str:
        return self.html

    def _repr_png_(self) -> bytes:
        return self._png

    def __repr__(self) -> str:
        return f"<Animation: {self.frames} frames, {len(self.html) / 1024:.0f} kB of HTML>"


def _frame_count(frames: int) -> int:
    if isinstance(frames, (bool, np.bool_)) or not isinstance(frames, (int, np.integer)):
        raise ValueError(f"frames must be an integer, got {frames!r}")
    if not 2 <= frames <= 120:
        raise ValueError(f"frames must be between 2 and 120, got {frames}")
    return int(frames)


def _figure(width: float, height: float) -> Figure:
    fig = Figure(figsize=(width, height), dpi=DPI, layout="constrained", facecolor=_FACE)
    return fig


def _axes(fig: Figure, *args, **kwargs) -> Axes:
    ax = fig.add_subplot(*args, facecolor=_FACE, **kwargs)
    ax.tick_params(labelsize=_FONT - 1)
    return ax


def _offline(text: str, alt: str) -> str:
    """Remove the remote icon font, draw the icons inline and give the image its alt text."""
    out, n_links = _REMOTE_FONT.subn("", text)

    def icon(match: re.Match) -> str:
        return (f'<svg viewBox="0 0 16 16" aria-hidden="true" focusable="false">'
                f'{_SHAPES[match.group(1).strip()]}</svg>')

    out = _ICON.sub(icon, out)
    out, n_images = re.subn(r'<img id="_anim_img', f'<img alt="{_html.escape(alt)}" id="_anim_img', out)
    if n_links != 1 or n_images != 1 or re.search(r"https?://|<i class=", out):
        raise RuntimeError("matplotlib's animation template changed: it cannot be made offline")
    return _STYLE + out


class _Background(Artist):
    """A rendered image of the figure's still parts, pasted pixel for pixel under each frame."""

    def __init__(self, rgba: np.ndarray) -> None:
        super().__init__()
        self._rgba = rgba
        self.set_zorder(-10)

    def draw(self, renderer) -> None:
        gc = renderer.new_gc()
        renderer.draw_image(gc, 0, 0, self._rgba[::-1])
        gc.restore()


def _render(fig: Figure, draw: Callable[[int], object], frames: int, fps: float, alt: str,
            data: Mapping[str, np.ndarray], still: int, moving: list) -> Animation:
    """Render ``frames`` frames drawn by ``draw`` into an :class:`Animation`.

    Only the ``moving`` artists change between frames, so everything else (axes, ticks,
    labels, legend, guides) is rendered once into a background image that every frame starts
    from: the frames look the same as full redraws, at a fraction of the cost.
    """
    fig.draw_without_rendering()  # solve the layout once, then keep it for every frame
    fig.set_layout_engine("none")
    canvas = FigureCanvasAgg(fig)
    keep = {id(a) for a in moving}
    for artist in moving:
        artist.set_visible(False)
    canvas.draw()
    background = np.asarray(canvas.buffer_rgba()).copy()
    hidden = [a for ax in fig.axes for a in ax.get_children() if id(a) not in keep and a.get_visible()]
    hidden += [fig.patch]
    axis_on = [ax.axison for ax in fig.axes]
    for artist in hidden:
        artist.set_visible(False)
    for ax in fig.axes:
        ax.set_axis_off()
    for artist in moving:
        artist.set_visible(True)
    FigureCanvasBase(fig)  # no drawing between frames: only the writer's savefig draws
    image = _Background(background)
    fig.add_artist(image)
    try:
        movie = FuncAnimation(fig, draw, frames=frames, interval=1000.0 / fps, repeat=True)
        with mpl.rc_context({"animation.embed_limit": EMBED_LIMIT_MB,
                             "animation.frame_format": "png", "savefig.dpi": "figure",
                             "savefig.bbox": None}):
            raw = movie.to_jshtml(default_mode="loop")
    finally:
        image.remove()
        for artist in hidden:
            artist.set_visible(True)
        for ax, on in zip(fig.axes, axis_on):
            if on:
                ax.set_axis_on()
    found = _FRAME.findall(raw)
    if len(found) != frames:
        raise RuntimeError(f"only {len(found)} of {frames} frames fit in {EMBED_LIMIT_MB} MB: "
                           "use fewer frames")
    images = [Image.open(io.BytesIO(base64.b64decode(data64.replace("\\\n", "")))).convert("RGB")
              for _, data64 in found]
    palette = images[still].quantize(colors=COLOURS, method=Image.Quantize.MEDIANCUT,
                                     dither=Image.Dither.NONE)
    pngs = []
    for image in images:
        buffer = io.BytesIO()
        image.quantize(palette=palette, dither=Image.Dither.NONE).save(buffer, format="png")
        pngs.append(buffer.getvalue())
    encoded = iter(pngs)
    raw = _FRAME.sub(lambda m: f'frames[{m.group(1)}] = "data:image/png;base64,'
                               f'{base64.b64encode(next(encoded)).decode("ascii")}"', raw)
    return Animation(_offline(raw, alt), frames, dict(data), fig, draw, still, pngs[still])


def _dot_line(ax: Axes, color: str, gid: str, label: str | None = None, lw: float = 2.2,
              **kwargs):
    """A line from a point to a tip, the tip marked with a dot (the arrow of a moving vector)."""
    (line,) = ax.plot([], [], *([[]] if ax.name == "3d" else []), color=color, lw=lw, marker="o",
                      markevery=[-1], ms=5, label=label or "_nolegend_", **kwargs)
    line.set_gid(gid)
    return line


# --- chapter 1 -----------------------------------------------------------------------------------


def unit_circle_rotor(start: float = np.pi / 6, frames: int = 30, fps: float = 8.0) -> Animation:
    r"""Animate the rotor of a growing angle :math:`\theta` turning the point :math:`p`.

    The orientation :math:`p` = :func:`rotors.planar.rotor` ``(start)`` stays fixed (blue);
    the rotor :math:`q = e^{i\theta}` (green) and the product :math:`pq` =
    :func:`rotors.planar.rotate` ``(p, theta)`` (red) move round the unit circle as
    :math:`\theta` grows from 0 by equal steps to just short of a full turn, with the arc from
    :math:`p` to :math:`pq`: the angle of the product is always the sum of the two angles
    (:prf:ref:`thm-rotor-product`). One panel, 4.2 x 3.9 inches.

    Parameters
    ----------
    start : float
        The angle of :math:`p`, radians.
    frames : int
        Number of frames, 2 to 120 (frame :math:`k` has :math:`\theta_k = 2\pi k/` ``frames``).
    fps : float
        Frames per second when playing.

    Returns
    -------
    Animation
        ``data``: ``theta`` (frames,), ``q`` and ``z`` (frames,) complex, ``p`` complex.

    Examples
    --------
    >>> from rotors import animations
    >>> movie = animations.unit_circle_rotor(frames=4)
    >>> movie.frames, movie.html.count('data:image/png;base64,')
    (4, 4)
    >>> [label in movie.html for label in ('aria-label="Play"', 'aria-label="Pause"',
    ...                                    'type="range"')]
    [True, True, True]
    """
    n = _frame_count(frames)
    theta = 2.0 * np.pi * np.arange(n) / n
    p = complex(planar.rotor(start))
    q = planar.rotor(theta)
    z = planar.rotate(p, theta)
    fig = _figure(4.2, 3.9)
    ax = _axes(fig)
    _complex_plane(ax, "A rotor turns the point $p$")
    ax.xaxis.label.set_fontsize(_FONT)
    ax.yaxis.label.set_fontsize(_FONT)
    ax.title.set_fontsize(_FONT + 1)
    fixed = _dot_line(ax, "C0", "p", f"$p$ ({np.degrees(start):.4g}°)")
    fixed.set_data([0.0, p.real], [0.0, p.imag])
    rotor_line = _dot_line(ax, "C2", "q", r"rotor $q = e^{i\theta}$")
    product = _dot_line(ax, "C3", "pq", r"$pq$")
    (arc,) = ax.plot([], [], color="C3", lw=1.2, gid="arc")
    label = ax.text(-1.6, 1.3, "", fontsize=_FONT, va="top", color="0.2")
    ax.legend(loc="lower left", fontsize=_FONT - 1, framealpha=0.9)

    def draw(k: int):
        rotor_line.set_data([0.0, q[k].real], [0.0, q[k].imag])
        product.set_data([0.0, z[k].real], [0.0, z[k].imag])
        path = 0.5 * planar.rotor(start + np.linspace(0.0, theta[k], 30))
        arc.set_data(path.real, path.imag)
        total = np.degrees(planar.angle(z[k]))
        label.set_text(f"θ = {np.degrees(theta[k]):.0f}°\nangle of pq = {total:.0f}°".replace("-", "−"))
        return rotor_line, product, arc, label

    alt = ("Animation: on the unit circle a fixed blue point p at "
           f"{np.degrees(start):.0f} degrees, a green rotor and a red product pq that turn "
           "counter-clockwise together through a full turn, the red one always ahead of p by the "
           "rotor's angle.")
    return _render(fig, draw, n, fps, alt, {"theta": theta, "p": np.array(p), "q": q, "z": z},
                   n // 4, [rotor_line, product, arc, label])


# --- chapter 2 -----------------------------------------------------------------------------------


def _space_axes(fig: Figure, position, limit: float, elev: float = 20.0, azim: float = -58.0,
                low: float = -1.0, ticks: bool = True) -> Axes:
    """A 3D axes with equal scales, light panes, no grid and few ticks."""
    ax = _axes(fig, *position, projection="3d")
    ax.view_init(elev=elev, azim=azim)
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
    ax.set_zlim(low * limit, limit)
    ax.set_box_aspect((2.0, 2.0, 1.0 - low))
    ax.grid(False)
    marks = [-1.0, 0.0, 1.0] if ticks else []
    for name in "xyz":
        getattr(ax, f"set_{name}label")(name, fontsize=_FONT, labelpad=-10 if ticks else -14)
        getattr(ax, f"set_{name}ticks")([t for t in marks if low * limit <= t] if name == "z" else marks)
        pane = getattr(ax, f"{name}axis").pane
        pane.set_facecolor(_FACE)
        pane.set_edgecolor("0.8")
    ax.tick_params(labelsize=_FONT - 2, pad=-3)
    return ax


def rodrigues_sweep(v: ArrayLike = (1.0, 0.3, 1.5), axis: ArrayLike = (0.0, 0.0, 1.0),
                    frames: int = 30, fps: float = 8.0) -> Animation:
    r"""Animate Rodrigues' rotation of ``v`` about ``axis`` for :math:`\theta` from 0 to a full turn.

    Drawn in 3D: the axis :math:`\mathbf{k}` (grey), the fixed :math:`\mathbf{v}` (blue) and its
    axial part :math:`\mathbf{v}_\parallel` (green, from :func:`rotors.rodrigues.decompose`),
    the circle of radius :math:`|\mathbf{v}_\perp|` about the axis (dotted) with the part
    already swept (red), the rotated vector :func:`rotors.rodrigues.rotate` ``(v, axis,
    theta)`` from the origin (red) and its perpendicular part from the tip of
    :math:`\mathbf{v}_\parallel` (orange), which turns by :math:`\theta` while the axial part
    stays (:prf:ref:`thm-rodrigues-properties`). One 3D panel, 4.0 x 3.8 inches.

    Parameters
    ----------
    v, axis : array_like, shape (3,)
        The vector turned and the (nonzero) axis.
    frames : int
        Number of frames, 2 to 120 (:math:`\theta_k = 2\pi k/` ``frames``).
    fps : float
        Frames per second when playing.

    Returns
    -------
    Animation
        ``data``: ``theta`` (frames,), ``rotated`` and ``rotated_perp`` (frames, 3), ``v``,
        ``k``, ``parallel``, ``perpendicular`` (3,).

    Examples
    --------
    >>> from rotors import animations
    >>> movie = animations.rodrigues_sweep(frames=3)
    >>> movie.frames, movie.html.count('data:image/png;base64,'), movie.data["rotated"].shape
    (3, 3, (3, 3))
    """
    n = _frame_count(frames)
    vec = _checks.vector(v, "v")
    k = _checks.unit_axis(axis)
    if vec.shape != (3,) or k.shape != (3,):
        raise ValueError("v and axis must each be one 3-vector")
    theta = 2.0 * np.pi * np.arange(n) / n
    parallel, perpendicular = rodrigues.decompose(vec, k)
    rotated = rodrigues.rotate(vec, k, theta)
    rotated_perp = rotated - parallel
    radius = float(np.linalg.norm(perpendicular))
    limit = 1.05 * max(float(np.linalg.norm(vec)), 1.0)
    fig = _figure(4.0, 3.8)
    ax = _space_axes(fig, (), limit, low=-0.3)
    ax.set_title(r"Rodrigues: $\mathbf{v}_\perp$ sweeps its circle", fontsize=_FONT + 1)
    ax.plot(*np.stack([-0.6 * limit * k, 1.0 * limit * k]).T, color=_GUIDE, lw=1.2,
            label=r"axis $\mathbf{k}$")
    ax.plot(*np.stack([np.zeros(3), vec]).T, color="C0", lw=1.8, marker="o", markevery=[-1], ms=4,
            label=r"$\mathbf{v}$")
    ax.plot(*np.stack([np.zeros(3), parallel]).T, color="C2", lw=3.5, label=r"$\mathbf{v}_\parallel$")
    e1, e2 = (perpendicular / radius, np.cross(k, perpendicular) / radius) if radius > 0 else (
        np.zeros(3), np.zeros(3))
    circle = np.linspace(0.0, 2.0 * np.pi, 121)[:, None]
    ring = parallel + radius * (np.cos(circle) * e1 + np.sin(circle) * e2)
    ax.plot(*ring.T, color=_GUIDE, lw=1.0, ls=":")
    (swept,) = ax.plot([], [], [], color="C3", lw=1.6, gid="swept")
    turned = _dot_line(ax, "C3", "rotated", r"$\mathbf{v}_{\mathrm{rot}}$")
    turned_perp = _dot_line(ax, "C1", "rotated_perp", r"$\mathbf{v}_{\mathrm{rot}\perp}$", lw=1.8)
    label = ax.text2D(0.02, 0.9, "", transform=ax.transAxes, fontsize=_FONT, color="0.2")
    ax.legend(loc="upper right", fontsize=_FONT - 1, framealpha=0.9, bbox_to_anchor=(1.08, 1.02))

    def draw(kk: int):
        turned.set_data_3d(*np.stack([np.zeros(3), rotated[kk]]).T)
        turned_perp.set_data_3d(*np.stack([parallel, rotated[kk]]).T)
        path = rotated[: kk + 1]
        swept.set_data_3d(*path.T)
        label.set_text(f"θ = {np.degrees(theta[kk]):.0f}°")
        return turned, turned_perp, swept, label

    alt = ("Animation in 3D: a vertical axis, a fixed vector v and its axial part; the rotated "
           "vector turns about the axis through a full turn, its tip running round a dotted "
           "circle at the height of the axial part, while its perpendicular part turns in "
           "that circle's plane.")
    data = {"theta": theta, "rotated": rotated, "rotated_perp": rotated_perp, "v": vec, "k": k,
            "parallel": parallel, "perpendicular": perpendicular}
    return _render(fig, draw, n, fps, alt, data, n // 3, [turned, turned_perp, swept, label])


# --- chapter 4 -----------------------------------------------------------------------------------


def _guessed_rotor(k: np.ndarray, theta: np.ndarray) -> np.ndarray:
    r"""Return :math:`[\cos\theta, \mathbf{k}\sin\theta]` for each angle (shape (n, 4))."""
    t = np.asarray(theta, dtype=float)[..., None]
    return np.concatenate([np.cos(t), k * np.sin(t)], axis=-1)


def _one_vector_and_axis(v: ArrayLike, axis: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    vec = _checks.vector(v, "v")
    k = _checks.unit_axis(axis)
    if vec.shape != (3,) or k.shape != (3,):
        raise ValueError("v and axis must each be one 3-vector")
    return vec, k


def left_product_leak(v: ArrayLike = (0.6, 0.0, 0.8), axis: ArrayLike = (0.0, 0.0, 1.0),
                      frames: int = 30, fps: float = 8.0) -> Animation:
    r"""Animate the left product :math:`q\,[0, \mathbf{v}]` as the guessed rotor's angle grows.

    For :math:`q = [\cos\theta, \mathbf{k}\sin\theta]` (:math:`\mathbf{k}` the unit ``axis``)
    the product is computed with :func:`rotors.quaternion.mul`. Against :math:`\theta` from
    0° to 360°, the curves of its real part (red, :math:`-\sin\theta\,(\mathbf{k}\cdot
    \mathbf{v})`), the length of its vector part (blue) and its length as a quaternion (green,
    dashed) are drawn in full, and markers move along them with :math:`\theta_k`; the readout
    gives the three numbers. The real part is where :math:`\mathbf{v}_\parallel` leaks
    (:prf:ref:`thm-left-parallel`, :prf:ref:`thm-left-norm`). One panel, 4.8 x 3.0 inches.

    Parameters
    ----------
    v, axis : array_like, shape (3,)
        The vector multiplied and the (nonzero) axis of the rotor.
    frames : int
        Number of frames, 2 to 120 (:math:`\theta_k = 2\pi k/` ``frames``).
    fps : float
        Frames per second when playing.

    Returns
    -------
    Animation
        ``data``: ``theta`` (frames,), ``product`` (frames, 4), ``real``, ``length3`` and
        ``length4`` (frames,).

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import animations
    >>> movie = animations.left_product_leak(frames=4)
    >>> movie.frames, np.round(movie.data["real"], 12) + 0.0
    (4, array([ 0. , -0.8,  0. ,  0.8]))
    """
    n = _frame_count(frames)
    vec, k = _one_vector_and_axis(v, axis)
    theta = 2.0 * np.pi * np.arange(n) / n
    curve = np.linspace(0.0, 2.0 * np.pi, 181)
    product = quaternion.mul(_guessed_rotor(k, theta), quaternion.pure(vec))
    smooth = quaternion.mul(_guessed_rotor(k, curve), quaternion.pure(vec))
    real, length3, length4 = (product[:, 0], np.linalg.norm(product[:, 1:], axis=-1),
                              quaternion.norm(product))
    fig = _figure(4.8, 3.0)
    ax = _axes(fig)
    deg = np.degrees(curve)
    styles = (("real part", smooth[:, 0], "C3", "-"),
              ("|vector part|", np.linalg.norm(smooth[:, 1:], axis=-1), "C0", "-"),
              ("|q v| (4D length)", quaternion.norm(smooth), "C2", "--"))
    for name, values, color, ls in styles:
        ax.plot(deg, values, color=color, ls=ls, lw=1.6, label=name)
    ax.axhline(0.0, color="0.8", lw=0.8, zorder=0)
    ax.set_xlim(0.0, 360.0)
    ax.set_xticks(np.arange(0.0, 361.0, 90.0))
    top = 1.15 * float(np.linalg.norm(vec))
    ax.set_ylim(-top, 1.45 * top)
    ax.set_xlabel(r"angle $\theta$ of the rotor (degrees)", fontsize=_FONT)
    ax.set_title(r"Left product $[\cos\theta, \mathbf{k}\sin\theta]\,[0, \mathbf{v}]$",
                 fontsize=_FONT + 1)
    ax.legend(loc="upper right", fontsize=_FONT - 1, framealpha=0.9, ncol=3, handlelength=1.5,
              columnspacing=0.8)
    (cursor,) = ax.plot([], [], color=_GUIDE, lw=0.8, gid="cursor")
    (dots,) = ax.plot([], [], "o", color="0.2", ms=5, gid="markers")
    label = ax.text(4.0, -0.95 * top, "", fontsize=_FONT, color="0.2", va="bottom")

    def draw(kk: int):
        x = np.degrees(theta[kk])
        cursor.set_data([x, x], [-top, 1.45 * top])
        dots.set_data([x, x, x], [real[kk], length3[kk], length4[kk]])
        label.set_text(f"θ = {x:.0f}°: real {real[kk]:+.2f}, |vector| {length3[kk]:.2f}, "
                       f"4D {length4[kk]:.2f}".replace("-", "−"))
        return cursor, dots, label

    alt = ("Animation: three curves against the rotor angle from 0 to 360 degrees, the real "
           "part of the left product (a sine dipping to minus 0.8 and rising to 0.8), the "
           "length of its vector part (dipping to 0.6 at 90 and 270 degrees) and its 4D "
           "length (flat at 1); a cursor with three dots moves along them as the angle grows.")
    data = {"theta": theta, "product": product, "real": real, "length3": length3,
            "length4": length4}
    return _render(fig, draw, n, fps, alt, data, n // 4, [cursor, dots, label])


# --- chapter 5 -----------------------------------------------------------------------------------


def sandwich_double_angle(v: ArrayLike = (0.6, 0.0, 0.8), axis: ArrayLike = (0.0, 0.0, 1.0),
                          frames: int = 30, fps: float = 8.0) -> Animation:
    r"""Animate the sandwich :math:`q\,\mathbf{v}\,q^{*}` turning ``v`` by twice the rotor's angle.

    With :math:`q = [\cos\theta, \mathbf{k}\sin\theta]` and :math:`\theta` from 0 to just
    short of 180°, the left product :math:`q\,\mathbf{v}` and the sandwich are computed with
    :func:`rotors.quaternion.mul` and :func:`rotors.quaternion.conj`, and their vector parts
    drawn in the plane across :math:`\mathbf{k}` (basis :math:`\mathbf{v}_\perp/|\mathbf{v}_\perp|`
    and :math:`\mathbf{k}\times` it): the fixed :math:`\mathbf{v}_\perp` (grey), the left
    product's component (red, turned by :math:`\theta`) and the sandwich's (blue, turned by
    :math:`2\theta`), with the arcs of both angles; the readout gives :math:`\theta`, the
    sandwich's turn and its real part, zero throughout (:prf:ref:`thm-sandwich`). One
    panel, 3.9 x 3.9 inches.

    Parameters
    ----------
    v, axis : array_like, shape (3,)
        The vector turned (not along the axis) and the (nonzero) axis.
    frames : int
        Number of frames, 2 to 120 (:math:`\theta_k = \pi k/` ``frames``).
    fps : float
        Frames per second when playing.

    Returns
    -------
    Animation
        ``data``: ``theta`` (frames,), ``left`` and ``sandwich`` (frames, 4), ``plane``
        (2, 3), the basis of the plane drawn.

    Examples
    --------
    >>> from rotors import animations
    >>> movie = animations.sandwich_double_angle(frames=6)
    >>> movie.frames, movie.data["sandwich"].shape
    (6, (6, 4))
    """
    n = _frame_count(frames)
    vec, k = _one_vector_and_axis(v, axis)
    parallel, perpendicular = rodrigues.decompose(vec, k)
    radius = float(np.linalg.norm(perpendicular))
    if radius <= 1e-12 * max(float(np.linalg.norm(vec)), 1e-300):
        raise ValueError("v must not lie along the axis: the plane across it shows nothing")
    e1 = perpendicular / radius
    e2 = np.cross(k, e1)
    theta = np.pi * np.arange(n) / n
    q = _guessed_rotor(k, theta)
    left = quaternion.mul(q, quaternion.pure(vec))
    sandwich = quaternion.mul(left, quaternion.conj(q))
    fig = _figure(3.9, 3.9)
    ax = _axes(fig)
    ring = np.linspace(0.0, 2.0 * np.pi, 181)
    ax.plot(radius * np.cos(ring), radius * np.sin(ring), color=_GUIDE, lw=0.8, ls=":")
    ax.axhline(0.0, color="0.85", lw=0.8, zorder=0)
    ax.axvline(0.0, color="0.85", lw=0.8, zorder=0)
    lim = 1.45 * radius
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.set_xlabel(r"along $\mathbf{v}_\perp$", fontsize=_FONT)
    ax.set_ylabel(r"along $\mathbf{k}\times\mathbf{v}_\perp$", fontsize=_FONT)
    ax.set_title("The sandwich turns by twice the angle", fontsize=_FONT + 1)
    ax.plot([0.0, radius], [0.0, 0.0], color=_GUIDE, lw=2.0, marker="o", markevery=[-1], ms=4,
            label=r"$\mathbf{v}_\perp$")
    once = _dot_line(ax, "C3", "left", r"$q\,\mathbf{v}$, turned by $\theta$")
    twice = _dot_line(ax, "C0", "sandwich", r"$q\,\mathbf{v}\,q^{*}$, by $2\theta$")
    (arc1,) = ax.plot([], [], color="C3", lw=1.2, gid="arc theta")
    (arc2,) = ax.plot([], [], color="C0", lw=1.2, gid="arc 2theta")
    label = ax.text(-0.97 * lim, 0.97 * lim, "", fontsize=_FONT, color="0.2", va="top")
    ax.legend(loc="lower left", fontsize=_FONT - 1, framealpha=0.9)
    plane = np.stack([e1, e2])
    in_plane_left = left[:, 1:] @ plane.T
    in_plane_sandwich = sandwich[:, 1:] @ plane.T

    def draw(kk: int):
        once.set_data([0.0, in_plane_left[kk, 0]], [0.0, in_plane_left[kk, 1]])
        twice.set_data([0.0, in_plane_sandwich[kk, 0]], [0.0, in_plane_sandwich[kk, 1]])
        for arc, r, stop in ((arc1, 0.3 * radius, theta[kk]), (arc2, 0.5 * radius, 2 * theta[kk])):
            t = np.linspace(0.0, stop, 40)
            arc.set_data(r * np.cos(t), r * np.sin(t))
        turn = np.degrees(np.arctan2(in_plane_sandwich[kk, 1], in_plane_sandwich[kk, 0]) % (2 * np.pi))
        label.set_text(f"θ = {np.degrees(theta[kk]):.0f}°\nsandwich turned {turn:.0f}°\n"
                       f"real part {sandwich[kk, 0] + 0.0:.2f}")
        return once, twice, arc1, arc2, label

    alt = ("Animation in the plane across the axis: a fixed grey vector, a red vector that "
           "turns by the rotor's angle theta from 0 to 180 degrees, and a blue vector that "
           "turns twice as fast, once round the full circle, with arcs marking theta and "
           "2 theta; the readout shows the sandwich's real part staying 0.")
    data = {"theta": theta, "left": left, "sandwich": sandwich, "plane": plane}
    return _render(fig, draw, n, fps, alt, data, n // 4, [once, twice, arc1, arc2, label])


# --- chapter 6 -----------------------------------------------------------------------------------


def double_cover(axis: ArrayLike = (2.0, 3.0, 6.0), frames: int = 32, fps: float = 8.0) -> Animation:
    r"""Animate :math:`q(t) = [\cos\tfrac{t}{2}, \mathbf{k}\sin\tfrac{t}{2}]` over two full turns.

    Left: the four components of :math:`q(t)` = :func:`rotors.quaternion.exp` of
    :math:`[0, \mathbf{k}t/2]` (no sign chosen) for :math:`0 \le t \le 4\pi`, with a cursor
    and dots at :math:`t_k`. Right, in 3D: the axis :math:`\mathbf{k}` and the body's axes,
    the columns of :func:`rotors.quaternion.to_matrix` of :math:`q(t_k)`. At
    :math:`t = 2\pi` the body is back where it began while :math:`q = -1`; both return only
    at :math:`4\pi` (:prf:ref:`thm-double-cover`). Two panels, 6.2 x 3.0 inches.

    Parameters
    ----------
    axis : array_like, shape (3,)
        The (nonzero) axis of the turn.
    frames : int
        Number of frames, 2 to 120 (:math:`t_k = 4\pi k/` ``frames``).
    fps : float
        Frames per second when playing.

    Returns
    -------
    Animation
        ``data``: ``t`` (frames,), ``q`` (frames, 4), ``matrix`` (frames, 3, 3), ``k`` (3,).

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import animations
    >>> movie = animations.double_cover(frames=4)
    >>> np.round(movie.data["q"][:, 0], 12) + 0.0
    array([ 1.,  0., -1.,  0.])
    """
    n = _frame_count(frames)
    k = _checks.unit_axis(axis)
    if k.shape != (3,):
        raise ValueError("axis must be one 3-vector")
    t = 4.0 * np.pi * np.arange(n) / n
    q = quaternion.exp(quaternion.pure(k * (t / 2.0)[:, None]))
    matrix = quaternion.to_matrix(q)
    fig = _figure(6.2, 3.0)
    ax = _axes(fig, 1, 2, 1)
    curve = np.linspace(0.0, 4.0 * np.pi, 241)
    smooth = quaternion.exp(quaternion.pure(k * (curve / 2.0)[:, None]))
    for i, name in enumerate("sxyz"):
        ax.plot(curve, smooth[:, i], color=f"C{i}", lw=1.5, label=f"${name}$")
    ax.axvline(2.0 * np.pi, color=_GUIDE, lw=0.8, ls="--")
    ticks = np.arange(0.0, 4.0 * np.pi + 1e-9, np.pi)
    ax.set_xticks(ticks, ["0", "π", "2π", "3π", "4π"])
    ax.set_xlim(0.0, 4.0 * np.pi)
    ax.set_ylim(-1.1, 1.1)
    ax.set_xlabel("angle turned $t$", fontsize=_FONT)
    ax.set_title("components of $q(t)$", fontsize=_FONT + 1)
    ax.legend(loc="lower left", fontsize=_FONT - 1, ncol=4, framealpha=0.9, handlelength=1.2,
              columnspacing=0.6)
    (cursor,) = ax.plot([], [], color="0.3", lw=0.9, gid="cursor")
    (dots,) = ax.plot([], [], "o", color="0.2", ms=4, gid="components")
    label = ax.text(0.3, 1.0, "", fontsize=_FONT, color="0.2", va="top")
    body = _space_axes(fig, (1, 2, 2), 1.0, ticks=False)
    body.set_title("the rotation $R(t)$", fontsize=_FONT + 1)
    body.plot(*np.stack([-k, k]).T, color=_GUIDE, lw=1.2, ls="--")
    axes_lines = [_dot_line(body, color, f"body {name}", lw=2.0)
                  for name, color in zip("xyz", ("C3", "C2", "C0"))]

    def draw(kk: int):
        cursor.set_data([t[kk], t[kk]], [-1.1, 1.1])
        dots.set_data(np.full(4, t[kk]), q[kk])
        label.set_text(f"t = {t[kk] / np.pi:.2f}π, s = {q[kk, 0] + 0.0:+.2f}".replace("-", "−"))
        for j, line in enumerate(axes_lines):
            line.set_data_3d(*np.stack([np.zeros(3), matrix[kk][:, j]]).T)
        return [cursor, dots, label, *axes_lines]

    alt = ("Animation over two full turns: on the left the four components of q(t), cosine "
           "and sine waves of half the angle, with a cursor moving from 0 to 4 pi; on the "
           "right a body's three axes turning about a dashed axis. At 2 pi the body is back "
           "where it started while the scalar part is minus 1.")
    data = {"t": t, "q": q, "matrix": matrix, "k": k}
    return _render(fig, draw, n, fps, alt, data, n // 2, [cursor, dots, label, *axes_lines])


# --- chapter 7 -----------------------------------------------------------------------------------


def gimbal_lock(seq: str = "ZYX", first: float = 0.5, third: float = 0.2,
                pitches: tuple[float, float] = (np.pi / 2, np.pi / 3), frames: int = 30,
                fps: float = 8.0) -> Animation:
    r"""Animate a change of the first Euler angle beside the opposite change of the third.

    For each pitch in ``pitches`` (one 3D panel each) two bodies are turned with
    :func:`rotors.quaternion.from_euler` and :func:`rotors.quaternion.to_matrix`: one by the
    angles :math:`(\text{first} + \lambda,\ \beta,\ \text{third})` (solid axes), the other by
    :math:`(\text{first},\ \beta,\ \text{third} - \lambda)` (dashed), for :math:`\lambda`
    round a full turn. At :math:`\beta = 90°` in a Tait–Bryan sequence such as ``"ZYX"`` the
    two motions coincide: two gimbal angles do the same thing and a degree of freedom is lost
    (:prf:ref:`thm-euler-gimbal-lock`); at another pitch they part. The readout gives the
    largest difference of the two matrices. Two panels, 6.2 x 3.2 inches.

    Parameters
    ----------
    seq : str
        Euler sequence, as :func:`rotors.quaternion.from_euler` takes it.
    first, third : float
        The first and third angles at :math:`\lambda = 0`, radians.
    pitches : tuple of two floats
        The middle angle :math:`\beta` of each panel, radians.
    frames : int
        Number of frames, 2 to 120 (:math:`\lambda_k = 2\pi k/` ``frames``).
    fps : float
        Frames per second when playing.

    Returns
    -------
    Animation
        ``data``: ``lam`` (frames,), ``first_moves`` and ``third_moves`` (2, frames, 3, 3),
        the matrices per pitch, and ``gap`` (2, frames), their largest entrywise difference.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import animations
    >>> movie = animations.gimbal_lock(frames=4)
    >>> bool(movie.data["gap"][0].max() < 1e-12), bool(movie.data["gap"][1].max() > 0.5)
    (True, True)
    """
    n = _frame_count(frames)
    if len(pitches) != 2:
        raise ValueError(f"pitches must hold two angles, got {len(pitches)}")
    lam = 2.0 * np.pi * np.arange(n) / n
    first_moves, third_moves = [], []
    for beta in pitches:
        ones = np.ones(n)
        a = quaternion.from_euler(seq, np.stack([first + lam, beta * ones, third * ones], axis=-1))
        b = quaternion.from_euler(seq, np.stack([first * ones, beta * ones, third - lam], axis=-1))
        first_moves.append(quaternion.to_matrix(a))
        third_moves.append(quaternion.to_matrix(b))
    first_moves, third_moves = np.stack(first_moves), np.stack(third_moves)
    gap = np.abs(first_moves - third_moves).max(axis=(-2, -1))
    fig = _figure(6.2, 3.2)
    moving = []
    lines = []
    for p, beta in enumerate(pitches):
        ax = _space_axes(fig, (1, 2, p + 1), 1.0, ticks=False)
        ax.set_title(f"middle angle {np.degrees(beta):.0f}°", fontsize=_FONT + 1)
        pair = []
        for style, name in (("-", "first"), ("--", "third")):
            pair.append([_dot_line(ax, color, f"{name} {axis_name}", lw=2.4 if style == "-" else 1.4,
                                   ls=style, label=(f"{name} angle + λ" if style == "-" else
                                                    f"{name} angle − λ") if axis_name == "x" else None)
                         for axis_name, color in zip("xyz", ("C3", "C2", "C0"))])
        texts = ax.text2D(0.5, 0.0, "", transform=ax.transAxes, ha="center", fontsize=_FONT, color="0.2")
        ax.legend(loc="upper left", fontsize=_FONT - 1, framealpha=0.9, bbox_to_anchor=(-0.05, 1.0))
        lines.append((pair, texts))
        moving += [*pair[0], *pair[1], texts]

    def draw(kk: int):
        for p, (pair, text) in enumerate(lines):
            for matrices, trio in ((first_moves, pair[0]), (third_moves, pair[1])):
                for j, line in enumerate(trio):
                    line.set_data_3d(*np.stack([np.zeros(3), matrices[p, kk][:, j]]).T)
            text.set_text(f"λ = {np.degrees(lam[kk]):.0f}°, largest gap {gap[p, kk]:.1e}")
        return moving

    alt = ("Animation in two 3D panels. In each, two bodies' axes turn as the first Euler angle "
           "grows and, for the other body, the third angle shrinks. In the left panel, at a "
           "middle angle of 90 degrees, the solid and dashed axes move together exactly; in "
           "the right panel, at 60 degrees, they move apart.")
    data = {"lam": lam, "first_moves": first_moves, "third_moves": third_moves, "gap": gap}
    return _render(fig, draw, n, fps, alt, data, n // 8, moving)


# --- chapter 8 -----------------------------------------------------------------------------------


def interpolation_race(q0: ArrayLike, q1: ArrayLike, frames: int = 31, fps: float = 8.0) -> Animation:
    r"""Animate lerp, nlerp and slerp from ``q0`` to ``q1`` as :math:`t` runs from 0 to 1.

    Drawn in the plane of :math:`\mathbb{R}^4` that holds both unit quaternions (basis
    :math:`q_0` and :math:`e_1 \propto q_1 - (q_0\cdot q_1)\,q_0`): the unit circle, the chord,
    and one moving point per method: lerp :math:`(1-t)q_0 + tq_1` on the chord (orange
    square), nlerp, the same point pushed out by :func:`rotors.quaternion.normalize` (green
    circle), and :func:`rotors.quaternion.slerp` (blue dot). The readout gives the angle
    turned so far, :func:`rotors.quaternion.angle_between` ``(q0, .)``: slerp's grows at a
    constant rate, nlerp's (and lerp's, the same rotation) slowly at the ends and fast in the
    middle. One panel, 4.4 x 3.6 inches.

    Parameters
    ----------
    q0, q1 : array_like, shape (4,)
        Unit quaternions, not parallel.
    frames : int
        Number of frames, 2 to 120 (:math:`t_k = k/(` ``frames`` :math:`- 1)`).
    fps : float
        Frames per second when playing.

    Returns
    -------
    Animation
        ``data``: ``t`` (frames,), ``lerp``, ``nlerp`` and ``slerp`` (frames, 4), ``turned``
        (3, frames), the angle from ``q0`` in that order, and ``plane`` (2, 4).

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import animations, quaternion as qt
    >>> movie = animations.interpolation_race([1.0, 0, 0, 0], qt.from_axis_angle([0, 0, 1.0], 2.0),
    ...                                       frames=5)
    >>> np.round(np.degrees(movie.data["turned"]), 3)  # lerp, nlerp, slerp
    array([[  0.   ,  26.74 ,  57.296,  87.851, 114.592],
           [  0.   ,  26.74 ,  57.296,  87.851, 114.592],
           [  0.   ,  28.648,  57.296,  85.944, 114.592]])
    """
    n = _frame_count(frames)
    a = _checks.quaternion(q0, "q0")
    b = _checks.quaternion(q1, "q1")
    if a.shape != (4,) or b.shape != (4,):
        raise ValueError("q0 and q1 must each be one quaternion")
    if abs(np.linalg.norm(a) - 1.0) > 1e-9 or abs(np.linalg.norm(b) - 1.0) > 1e-9:
        raise ValueError("q0 and q1 must be unit quaternions")
    if b @ a < 0.0:
        b = -b  # the short path, as slerp takes it
    e1 = b - (a @ b) * a
    if np.linalg.norm(e1) < 1e-9:
        raise ValueError("q0 and q1 must not be parallel: they span no plane")
    e1 = e1 / np.linalg.norm(e1)
    t = np.linspace(0.0, 1.0, n)
    chord = (1.0 - t)[:, None] * a + t[:, None] * b
    paths = {"lerp": chord, "nlerp": quaternion.normalize(chord), "slerp": quaternion.slerp(a, b, t)}
    turned = np.stack([quaternion.angle_between(a, path) for path in paths.values()])
    plane = np.stack([a, e1])
    fig = _figure(4.4, 3.6)
    ax = _axes(fig)
    ring = np.linspace(0.0, 2.0 * np.pi, 241)
    ax.plot(np.cos(ring), np.sin(ring), color=_GUIDE, lw=1.0)
    ax.plot([1.0, b @ a], [0.0, b @ e1], color="C1", lw=0.8)
    ax.annotate("$q_0$", (1.0, 0.0), xytext=(6, -12), textcoords="offset points", fontsize=_FONT + 1)
    ax.annotate("$q_1$", (b @ a, b @ e1), xytext=(-6, 8), textcoords="offset points", fontsize=_FONT + 1)
    ax.set_aspect("equal")
    ax.set_xlim(min(-0.3, b @ a - 0.3), 1.3)
    ax.set_ylim(-0.6, 1.2)
    ax.set_xlabel(r"component along $q_0$", fontsize=_FONT)
    ax.set_ylabel(r"component along $e_1$", fontsize=_FONT)
    ax.set_title("lerp, nlerp and slerp in step", fontsize=_FONT + 1)
    styles = {"lerp": ("s", "C1", 7, "none"), "nlerp": ("o", "C2", 9, "none"), "slerp": ("o", "C0", 5, None)}
    points = {}
    for name, (marker, color, size, face) in styles.items():
        (points[name],) = ax.plot([], [], marker, color=color, ms=size, mfc=face or color, mew=1.5,
                                  label=name, gid=name)
    label = ax.text(min(-0.3, b @ a - 0.3) + 0.05, -0.55, "", fontsize=_FONT, color="0.2", va="bottom")
    ax.legend(loc="center left", fontsize=_FONT - 1, framealpha=0.9)
    coords = {name: path @ plane.T for name, path in paths.items()}

    def draw(kk: int):
        for name, line in points.items():
            line.set_data([coords[name][kk, 0]], [coords[name][kk, 1]])
        label.set_text(f"t = {t[kk]:.2f}: turned {np.degrees(turned[1, kk]):.0f}° (nlerp),\n"
                       f"{np.degrees(turned[2, kk]):.0f}° (slerp) of {np.degrees(turned[2, -1]):.0f}°")
        return [*points.values(), label]

    alt = ("Animation in the plane of the two keys: an arc of the unit circle and its chord "
           "from q0 to q1; an orange square slides along the chord at constant speed, a green "
           "circle, its projection onto the arc, lags near the ends and hurries in the middle, "
           "and a blue dot moves along the arc at constant speed.")
    data = {"t": t, **paths, "turned": turned, "plane": plane}
    return _render(fig, draw, n, fps, alt, data, n // 3, [*points.values(), label])


# --- chapter 9 -----------------------------------------------------------------------------------


def gyro_drift(rate: ArrayLike = (0.3, 0.2, 1.0), dt: float = 0.2, frames: int = 30,
               fps: float = 8.0) -> Animation:
    r"""Animate a body integrated from a constant gyro reading by Euler and exponential steps.

    From :math:`q_0 = 1`, each frame takes one step of :math:`\dot q = \tfrac12 q\,[0,
    \boldsymbol{\omega}]` with the body rate ``rate`` over ``dt`` seconds: the Euler step
    :math:`q_{k+1} = q_k\,[1, \boldsymbol{\omega}\Delta t/2]` and the exponential step
    :math:`q_{k+1} = q_k\,e^{[0, \boldsymbol{\omega}\Delta t/2]}`, both with
    :func:`rotors.quaternion.mul` (and :func:`rotors.quaternion.exp`), neither renormalised.
    In 3D, the body's axes are drawn as :math:`q\,\mathbf{e}_j\,q^{*}`, the sandwich with the
    conjugate, for both (exponential solid, Euler dashed): the Euler step's :math:`|q|` grows
    by :math:`\sqrt{1 + |\boldsymbol{\omega}\Delta t/2|^2}` a step, so its axes grow by
    :math:`|q|^2`; the readout gives both norms. One 3D panel, 4.0 x 3.8 inches.

    Parameters
    ----------
    rate : array_like, shape (3,)
        The constant body angular velocity, rad/s.
    dt : float
        The step, seconds (positive).
    frames : int
        Number of frames, 2 to 120 (frame :math:`k` shows :math:`q_k`).
    fps : float
        Frames per second when playing.

    Returns
    -------
    Animation
        ``data``: ``euler`` and ``exponential`` (frames, 4), the attitudes, and ``axes_euler``
        and ``axes_exponential`` (frames, 3, 3), the drawn axes :math:`q\,\mathbf{e}_j\,q^{*}`
        as columns.

    Examples
    --------
    >>> import numpy as np
    >>> from rotors import animations, quaternion as qt
    >>> movie = animations.gyro_drift((0.0, 0.0, 1.0), 0.2, frames=3)
    >>> np.round(qt.norm(movie.data["euler"]), 6), np.round(qt.norm(movie.data["exponential"]), 12)
    (array([1.      , 1.004988, 1.01    ]), array([1., 1., 1.]))
    """
    n = _frame_count(frames)
    omega = _checks.vector(rate, "rate")
    if omega.shape != (3,):
        raise ValueError("rate must be one 3-vector")
    step = float(_checks.finite(dt, "dt"))
    if step <= 0.0:
        raise ValueError(f"dt must be positive, got {step}")
    half = omega * step / 2.0
    euler_factor = np.concatenate([[1.0], half])
    exp_factor = quaternion.exp(quaternion.pure(half))
    euler = np.empty((n, 4))
    exponential = np.empty((n, 4))
    euler[0] = exponential[0] = [1.0, 0.0, 0.0, 0.0]
    for k in range(1, n):  # a recurrence: each step starts from the last
        euler[k] = quaternion.mul(euler[k - 1], euler_factor)
        exponential[k] = quaternion.mul(exponential[k - 1], exp_factor)
    basis = quaternion.pure(np.eye(3))

    def sandwich_axes(q: np.ndarray) -> np.ndarray:
        turned = quaternion.mul(quaternion.mul(q[:, None, :], basis), quaternion.conj(q)[:, None, :])
        return np.swapaxes(turned[..., 1:], -1, -2)  # columns: the turned x, y, z

    axes_euler, axes_exponential = sandwich_axes(euler), sandwich_axes(exponential)
    limit = 1.05 * max(1.0, float(np.abs(axes_euler).max()))
    fig = _figure(4.0, 3.8)
    ax = _space_axes(fig, (), limit, ticks=False)
    ax.set_title("Integrating a constant rate, not renormalised", fontsize=_FONT + 1)
    k_axis = omega / np.linalg.norm(omega) if np.linalg.norm(omega) > 0 else np.zeros(3)
    ax.plot(*np.stack([-limit * k_axis, limit * k_axis]).T, color=_GUIDE, lw=1.0, ls=":",
            label=r"rate axis $\boldsymbol{\omega}$")
    colors = ("C3", "C2", "C0")
    solid = [_dot_line(ax, c, f"exponential {a}", "exponential step" if a == "x" else None)
             for a, c in zip("xyz", colors)]
    dashed = [_dot_line(ax, c, f"euler {a}", "Euler step" if a == "x" else None, lw=1.4, ls="--")
              for a, c in zip("xyz", colors)]
    label = ax.text2D(0.5, 0.0, "", transform=ax.transAxes, ha="center", fontsize=_FONT, color="0.2")
    ax.legend(loc="upper left", fontsize=_FONT - 1, framealpha=0.9, bbox_to_anchor=(-0.05, 1.0))

    def draw(kk: int):
        for lines, axes in ((solid, axes_exponential), (dashed, axes_euler)):
            for j, line in enumerate(lines):
                line.set_data_3d(*np.stack([np.zeros(3), axes[kk][:, j]]).T)
        label.set_text(f"step {kk}: |q| = {quaternion.norm(exponential[kk]):.4f} (exponential), "
                       f"{quaternion.norm(euler[kk]):.4f} (Euler)")
        return [*solid, *dashed, label]

    alt = ("Animation in 3D: two copies of a body's three axes turn together about a dotted "
           "rate axis, one step a frame; the solid axes, integrated by exponential steps, keep "
           "their length, while the dashed axes, integrated by Euler steps and not "
           "renormalised, grow longer from frame to frame.")
    data = {"euler": euler, "exponential": exponential, "axes_euler": axes_euler,
            "axes_exponential": axes_exponential}
    return _render(fig, draw, n, fps, alt, data, n - 1, [*solid, *dashed, label])
