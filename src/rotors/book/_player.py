r"""The player behind :mod:`rotors.book.animations`: frames rendered by matplotlib, played offline.

:func:`_render` draws the still parts of a figure once, renders every frame, stores the frames
as PNG of at most :data:`COLOURS` colours with one palette and a transparent face, and wraps
them in a small player of its own: the image, one play/pause button, previous and next, and a
slider as wide as the image, in inline HTML and JavaScript (nothing is loaded from the
network). The player opens on the frame that shows the point (``start``, chosen by each
animation), and 3D panels orbit slowly (:data:`ORBIT_DEGREES`), so that depth reads. The
drawing helpers, shared by the animations of every chapter, use the book's colour vocabulary
(:mod:`rotors.book._style`).
"""

from __future__ import annotations

import base64
import html as _html
import io
import json
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np
from matplotlib.axes import Axes
from matplotlib.artist import Artist
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import to_rgba
from matplotlib.figure import Figure
from matplotlib.text import Text
from numpy.typing import ArrayLike
from PIL import Image

from .. import _checks
from . import _style

#: The width of every animation, in inches: at :data:`DPI` it is the book's content column
#: (about 735 pixels), so that a frame is shown at its own size, text as large as the figures'.
WIDTH = 7.0
#: The tallest an animation may be, in inches (a square panel is drawn narrower than the column).
HEIGHT = 4.6
#: Frames are rendered at this resolution (pixels per inch of the figure size).
DPI = 105
#: At most this many colours in a frame, one palette (with transparency) for all frames.
COLOURS = 64
#: Largest embedded animation, in MB of base64 text.
EMBED_LIMIT_MB = 3.0
#: A 3D panel's camera swings this many degrees either side of its view over one loop.
ORBIT_DEGREES = 24.0
_FONT = 11
_GUIDE = _style.GUIDE
_TEXT = _style.TEXT

_ICONS = {
    "play": '<polygon points="4,2 14,8 4,14"/>',
    "pause": ('<rect x="3" y="2" width="3.5" height="12"/>'
              '<rect x="9.5" y="2" width="3.5" height="12"/>'),
    "previous": '<rect x="3" y="2" width="2" height="12"/><polygon points="13,2 5,8 13,14"/>',
    "next": '<polygon points="3,2 11,8 3,14"/><rect x="11" y="2" width="2" height="12"/>',
}
_STYLE = """<style>
.rotors-player { max-width: 100%; margin: 0 auto 0.5em; }
.rotors-player img { display: block; width: 100%; height: auto; }
.rotors-player .anim-controls { display: flex; flex-wrap: wrap; align-items: center;
  gap: 0.4em; }
.rotors-player .anim-controls button { color: inherit; background: transparent; padding: 2px 6px;
  border: 1px solid #7b7b7b; border-radius: 4px; line-height: 0; cursor: pointer; }
.rotors-player .anim-controls svg { width: 14px; height: 14px; fill: currentColor; }
.rotors-player input[type=range] { flex: 1 0 100%; order: -1; min-width: 0; margin: 0; }
</style>
"""
_SCRIPT = """<script>(function () {
  var box = document.currentScript.parentNode;
  var data = JSON.parse(box.querySelector('script[type="application/json"]').textContent);
  var img = box.querySelector('img'), slider = box.querySelector('input');
  var play = box.querySelector('button.anim-play'), icons = data.icons;
  var frames = data.frames.map(function (b64) {
    var f = new Image(); f.src = 'data:image/png;base64,' + b64; return f; });
  var k = data.start, timer = null;
  function show(i) { k = (i + frames.length) % frames.length; img.src = frames[k].src;
    slider.value = k; slider.setAttribute('aria-valuetext', 'frame ' + (k + 1) + ' of ' +
    frames.length); }
  function setButton(name, label) { play.innerHTML = icons[name]; play.title = label;
    play.setAttribute('aria-label', label); }
  function stop() { if (timer) { clearInterval(timer); timer = null; } setButton('play', 'Play'); }
  function start() { stop(); timer = setInterval(function () { show(k + 1); }, 1000 / data.fps);
    setButton('pause', 'Pause'); }
  play.addEventListener('click', function () { if (timer) { stop(); } else { start(); } });
  box.querySelector('button.anim-previous').addEventListener('click', function () { stop(); show(k
  - 1); });
  box.querySelector('button.anim-next').addEventListener('click', function () { stop(); show(k +
  1); });
  slider.addEventListener('input', function () { stop(); show(+slider.value); });
  box.rotorsPlayer = { frames: frames, show: show, play: start, pause: stop,
                       frame: function () { return k; } };
})();</script>"""


@dataclass(frozen=True, repr=False)
class Animation:
    """An animation rendered to HTML, with the numbers behind its frames.

    Displayed in a notebook (and in the book) as ``html``: the frames as base64 PNG and a
    small offline player that opens on frame ``still``; as PNG (for PDF) it is that frame.

    Its fields: ``html``, the self-contained HTML (frames, the player's script and controls);
    ``frames``, the number of frames; ``data``, what is drawn, by name, per frame along the
    first axis (and fixed values); ``figure``, the figure the frames were drawn on;
    ``draw_frame``, the function that draws frame ``k`` on it (the tests read back what it
    drew); ``still``, the frame the player opens on, the one that shows the point, and the
    frame shown as PNG where the animation cannot play; ``pngs``, every frame's PNG bytes.

    Examples
    --------
    >>> from rotors.book import animations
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
    pngs: tuple[bytes, ...] = field(default=(), compare=False)

    def _repr_html_(self) -> str:
        return self.html

    def _repr_png_(self) -> bytes:
        return self.pngs[self.still]

    def __repr__(self) -> str:
        return f"<Animation: {self.frames} frames, {len(self.html) / 1024:.0f} kB of HTML>"


def _frame_count(frames: int) -> int:
    if isinstance(frames, (bool, np.bool_)) or not isinstance(frames, (int, np.integer)):
        raise ValueError(f"frames must be an integer, got {frames!r}")
    if not 2 <= frames <= 120:
        raise ValueError(f"frames must be between 2 and 120, got {frames}")
    return int(frames)


def _figure(width: float, height: float) -> Figure:
    """A transparent figure of the proportions ``width`` x ``height``, as wide as the column.

    The figure is scaled to :data:`WIDTH` inches wide, or to :data:`HEIGHT` inches tall when
    that is smaller; the fonts keep their size in points, so text stays as large as in the
    static figures.
    """
    scale = min(WIDTH / width, HEIGHT / height)
    return Figure(figsize=(width * scale, height * scale), dpi=DPI, layout="constrained",
                  facecolor="none")


def _axes(fig: Figure, *args, **kwargs) -> Axes:
    ax = fig.add_subplot(*args, facecolor="none", **kwargs)
    ax.tick_params(labelsize=_FONT - 1)
    return ax


def _theme(fig: Figure) -> None:
    """Make every face transparent and every dark text, tick and frame the mid grey
    :data:`rotors.book._style.TEXT`, legible on the book's light page and on its dark page."""
    fig.patch.set_facecolor("none")
    for ax in fig.axes:
        ax.set_facecolor("none")
        ax.tick_params(colors=_TEXT, which="both")
        for spine in ax.spines.values():
            spine.set_edgecolor(_TEXT)
        if ax.name == "3d":
            for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
                axis.set_pane_color((0.0, 0.0, 0.0, 0.0))
                axis.pane.set_edgecolor(_GUIDE)
                axis.line.set_color(_TEXT)
        legend = ax.get_legend()
        if legend is not None:
            legend.get_frame().set_facecolor("none")
            legend.get_frame().set_edgecolor(_GUIDE)
    for text in fig.findobj(Text):
        r, g, b, _ = to_rgba(text.get_color())
        if 0.2126 * r + 0.7152 * g + 0.0722 * b < 0.35:  # black and dark greys
            text.set_color(_TEXT)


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


def _palette(frames: list[np.ndarray], colours: int) -> np.ndarray:
    """One palette of at most ``colours`` RGBA entries for all frames, the first transparent."""
    sample = np.concatenate([f.reshape(-1, 4)[:: max(1, len(frames))] for f in frames])
    sample = sample[sample[:, 3] > 0]
    image = Image.fromarray(sample.reshape(1, -1, 4), "RGBA")
    quantized = image.quantize(colors=colours - 1, method=Image.Quantize.FASTOCTREE)
    entries = np.array(quantized.getpalette("RGBA"), dtype=np.uint8).reshape(-1, 4)
    used = np.unique(np.asarray(quantized))
    return np.concatenate([[[0, 0, 0, 0]], entries[used]]).astype(np.uint8)


def _indexed_png(rgba: np.ndarray, palette: np.ndarray) -> bytes:
    """The frame ``rgba`` as a palette PNG: each pixel the nearest entry (premultiplied)."""
    def premultiplied(c: np.ndarray) -> np.ndarray:
        c = c.astype(np.float32)
        return np.concatenate([c[..., :3] * c[..., 3:] / 255.0, c[..., 3:]], axis=-1)

    # one uint32 per pixel: np.unique on a flat array is far faster than on rows of four
    packed = np.ascontiguousarray(rgba).view(np.uint32).ravel()
    keys, inverse = np.unique(packed, return_inverse=True)
    unique = keys.view(np.uint8).reshape(-1, 4)
    distance = ((premultiplied(unique)[:, None, :] - premultiplied(palette)[None]) ** 2).sum(-1)
    index = distance.argmin(axis=1).astype(np.uint8)[inverse.ravel()]
    image = Image.fromarray(index.reshape(rgba.shape[:2]), "P")
    image.putpalette(palette.ravel().tolist(), "RGBA")
    buffer = io.BytesIO()
    image.save(buffer, format="png", optimize=True)
    return buffer.getvalue()


def _player_html(pngs: list[bytes], start: int, fps: float, alt: str, width: int) -> str:
    icon = {name: f'<svg viewBox="0 0 16 16" aria-hidden="true" focusable="false">{shape}</svg>'
            for name, shape in _ICONS.items()}
    frames = [base64.b64encode(png).decode("ascii") for png in pngs]
    data = json.dumps({"frames": frames, "start": start, "fps": fps, "icons": icon},
                      separators=(",", ":")).replace("</", "<\\/")
    n = len(pngs)
    return (f'{_STYLE}<div class="animation rotors-player" style="width: {width}px">'
            f'<img class="dark-light" alt="{_html.escape(alt)}" '  # the theme's opt-out of its
            f'src="data:image/png;base64,{frames[start]}">'  # white backing in dark mode
            f'<div class="anim-controls">'
            f'<button type="button" class="anim-previous" title="Previous frame" '
            f'aria-label="Previous frame">{icon["previous"]}</button>'
            f'<button type="button" class="anim-play" title="Play" aria-label="Play">'
            f'{icon["play"]}</button>'
            f'<button type="button" class="anim-next" title="Next frame" '
            f'aria-label="Next frame">{icon["next"]}</button>'
            f'<input type="range" class="anim-slider" min="0" max="{n - 1}" value="{start}" '
            f'step="1" aria-label="Frame"></div>'
            f'<script type="application/json">{data}</script>{_SCRIPT}</div>')


def _orbit(ax: Axes, k: int, frames: int, elev: float, azim: float) -> None:
    """Swing the camera of a 3D panel: azimuth ``azim`` at frame 0, at most
    :data:`ORBIT_DEGREES` either side, a few degrees a frame, back where it began at the loop."""
    ax.view_init(elev=elev, azim=azim + ORBIT_DEGREES * np.sin(2.0 * np.pi * k / frames))


def _render(fig: Figure, draw: Callable[[int], object], frames: int, fps: float, alt: str,
            data: Mapping[str, np.ndarray], still: int, moving: list,
            orbit: bool = True) -> Animation:
    """Render ``frames`` frames drawn by ``draw`` into an :class:`Animation` opening on ``still``.

    Only the ``moving`` artists (and, when ``orbit``, the 3D panels, whose camera turns) change
    between frames, so everything else (axes, ticks, labels, legend, guides) is rendered once
    into a background image that every frame starts from: the frames look the same as full
    redraws, at a fraction of the cost.
    """
    if not 0 <= still < frames:
        raise ValueError(f"still must be a frame, 0 to {frames - 1}, got {still}")
    _theme(fig)
    moving = list(moving)
    moving += [t for a in moving for t in getattr(a, "_rotors_labels", ())]
    fig.draw_without_rendering()  # solve the layout once, then keep it for every frame
    fig.set_layout_engine("none")
    canvas = FigureCanvasAgg(fig)
    turning = [ax for ax in fig.axes if orbit and ax.name == "3d"]
    views = {id(ax): (ax.elev, ax.azim) for ax in turning}
    keep = {id(a) for a in moving}
    for artist in moving:
        artist.set_visible(False)
    for ax in turning:
        ax.set_visible(False)
    canvas.draw()
    background = np.asarray(canvas.buffer_rgba()).copy()
    hidden = [a for ax in fig.axes if ax not in turning for a in ax.get_children()
              if id(a) not in keep and a.get_visible()]
    hidden += [fig.patch, *(t for t in fig.texts if t.get_visible())]
    axis_on = [ax.axison for ax in fig.axes]
    for artist in hidden:
        artist.set_visible(False)
    for ax in fig.axes:
        if ax not in turning:
            ax.set_axis_off()
    for ax in turning:
        ax.set_visible(True)
    for artist in moving:
        artist.set_visible(True)
    image = _Background(background)
    fig.add_artist(image)
    rendered = []
    try:
        for k in range(frames):
            draw(k)
            for ax in turning:
                _orbit(ax, k, frames, *views[id(ax)])
            canvas.draw()
            rendered.append(np.asarray(canvas.buffer_rgba()).copy())
    finally:
        image.remove()
        for artist in hidden:
            artist.set_visible(True)
        for ax, on in zip(fig.axes, axis_on):
            if on:
                ax.set_axis_on()
        for ax in turning:
            ax.view_init(*views[id(ax)])
        draw(still)
    palette = _palette(rendered, COLOURS)
    pngs = [_indexed_png(frame, palette) for frame in rendered]
    size = sum(4 * len(png) / 3 for png in pngs) / 1e6
    if size > EMBED_LIMIT_MB:
        raise RuntimeError(f"{frames} frames take {size:.1f} MB, more than {EMBED_LIMIT_MB} MB: "
                           "use fewer frames")
    width = rendered[0].shape[1]
    html = _player_html(pngs, still, fps, alt, width)
    return Animation(html, frames, dict(data), fig, draw, still, tuple(pngs))


def _dot_line(ax: Axes, color: str, gid: str, label: str | None = None, lw: float = 2.2,
              **kwargs):
    """A line from a point to a tip, the tip marked with a dot (the arrow of a moving vector)."""
    (line,) = ax.plot([], [], *([[]] if ax.name == "3d" else []), color=color, lw=lw, marker="o",
                      markevery=[-1], ms=5, label=label or "_nolegend_", **kwargs)
    line.set_gid(gid)
    return line


def _body_axes(ax: Axes, prefix: str, legend: str | None = None, tips: bool = True,
               **style) -> list:
    """Three moving lines for a body's x, y and z axes (red, green, blue), with gids
    ``"{prefix} x"`` and so on, each named at its tip when ``tips``.

    Only the x axis carries the ``legend`` label (one legend entry for the body). The names
    move with the tips (:func:`_show_columns`); :func:`_render` draws them as moving artists.
    """
    lines = [_dot_line(ax, colour, f"{prefix} {name}", legend if name == "x" else None, **style)
             for name, colour in zip("xyz", _style.AXES)]
    for line, name, colour in zip(lines, "xyz", _style.AXES):
        label = ax.text(0.0, 0.0, 0.0, name, color=colour, fontsize=_FONT, ha="center",
                        va="center", fontweight="bold", gid=f"{prefix} {name} label")
        label.set_visible(tips)
        line._rotors_labels = (label,) if tips else ()
    return lines


def _show_columns(lines: list, matrix: np.ndarray) -> None:
    """Draw column ``j`` of the 3 x 3 ``matrix`` from the origin as ``lines[j]`` (a body's axes),
    its name just beyond the tip."""
    for line, column in zip(lines, np.swapaxes(matrix, -1, -2)):
        line.set_data_3d(*np.stack([np.zeros(3), column]).T)
        for label in getattr(line, "_rotors_labels", ()):
            label.set_position_3d(1.18 * column)


def _space_axes(fig: Figure, position, limit: float, elev: float = 20.0, azim: float = -58.0,
                low: float = -1.0, ticks: bool = True) -> Axes:
    """A 3D axes with equal scales, transparent panes, no grid and few ticks; the axis names
    in the axes' colours. Without ``ticks`` no box either: no edges, no names (the bodies
    name their own axes at the tips), so that nothing crosses a read-out or a legend."""
    ax = _axes(fig, *position, projection="3d")
    ax.view_init(elev=elev, azim=azim)
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
    ax.set_zlim(low * limit, limit)
    ax.set_box_aspect((2.0, 2.0, 1.0 - low), zoom=1.2)  # the scene fills its panel
    ax.grid(False)
    marks = [-1.0, 0.0, 1.0] if ticks else []
    for name, colour in zip("xyz", _style.AXES):
        getattr(ax, f"set_{name}label")(name, fontsize=_FONT, labelpad=-10 if ticks else -14,
                                        color=colour)
        shown = [t for t in marks if low * limit <= t] if name == "z" else marks
        getattr(ax, f"set_{name}ticks")(shown)
    ax.tick_params(labelsize=_FONT - 2, pad=-3)
    if not ticks:
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.line.set_visible(False)
            axis.label.set_visible(False)
    return ax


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


