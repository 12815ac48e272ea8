r"""Labels at the tips of 3D arrows that keep clear of each other, for the book's 3D figures.

A label drawn at ``1.1 * tip`` sits on the line of its own arrow and, where two arrows end
close together on the screen, on the other label. :func:`label_tips` places each label just
beyond its tip, along the arrow's direction *as projected on the screen* where that place is
free, else turned round the tip to the nearest place that covers no other label and no arrow:
the places depend on the view, the figure's size and the resolution, so they are found by the
renderer that draws them.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib.artist import Artist
from matplotlib.axes import Axes
from matplotlib.backend_bases import RendererBase
from matplotlib.text import Text
from matplotlib.transforms import Bbox, IdentityTransform
from mpl_toolkits.mplot3d import proj3d
from numpy.typing import ArrayLike

_GAP_PX = 5.0  # between a tip and the nearest edge of its label, at 100 dpi
_TURNS = np.radians([0, 25, -25, 50, -50, 80, -80, 115, -115, 150, -150, 180])


class TipLabels(Artist):
    """The labels of a set of 3D tips, placed and kept apart as they are drawn."""

    def __init__(self, tips: np.ndarray, texts: Sequence[str], colours: Sequence, fontsize: float):
        super().__init__()
        self._tips = tips
        self._texts = [Text(0.0, 0.0, s, color=c, fontsize=fontsize, ha="center", va="center",
                            transform=IdentityTransform()) for s, c in zip(texts, colours)]

    @property
    def texts(self) -> list[Text]:
        return self._texts

    def get_children(self) -> list[Artist]:
        return list(self._texts)

    def _screen(self, points: np.ndarray) -> np.ndarray:
        """Display coordinates (pixels) of 3D points under the axes' current view."""
        ax: Any = self.axes
        x, y, _ = proj3d.proj_transform(*points.T, ax.get_proj())
        return ax.transData.transform(np.column_stack([x, y]))

    def _place(self, renderer: RendererBase) -> None:
        """Put each label, in order, where it covers the fewest placed labels and arrows.

        The candidates lie around the tip: along the arrow's direction on the screen, then
        turned from it by up to 180°, at three distances. The cost of a place counts the labels
        already placed that it overlaps and the arrows (origin to tip) that cross it, then how
        far it turns and stands off from the first choice.
        """
        figure: Any = self.get_figure(root=False)
        scale = figure.dpi / 100.0  # the gaps are given in pixels at 100 dpi
        gap = _GAP_PX * scale
        origin = self._screen(np.zeros((1, 3)))[0]
        tips = self._screen(self._tips)
        along = np.linspace(0.0, 1.0, 40)[:, None]
        arrows = [origin + along * (tip - origin) for tip in tips]
        placed: list[np.ndarray] = []  # [x0, y0, x1, y1] of each label placed so far
        for text, tip in zip(self._texts, tips):
            text.set_figure(figure)
            text.set_position((0.0, 0.0))
            box = text.get_window_extent(renderer)
            half = 0.5 * np.array([box.width, box.height])
            away = tip - origin
            length = np.hypot(*away)
            first = np.arctan2(away[1], away[0]) if length > 1e-9 else np.pi / 2
            best, best_cost = tip, np.inf
            for turn in _TURNS:
                d = np.array([np.cos(first + turn), np.sin(first + turn)])
                # from the tip to the edge of the box along d
                reach = min(half[0] / max(abs(d[0]), 1e-9), half[1] / max(abs(d[1]), 1e-9))
                for extra in (0.0, 6.0 * scale, 12.0 * scale, 24.0 * scale):
                    centre = tip + d * (reach + gap + extra)
                    lo, hi = centre - half - 1.0, centre + half + 1.0
                    labels = sum(bool((lo < b[2:]).all() and (b[:2] < hi).all()) for b in placed)
                    crossed = sum(bool(((a > lo) & (a < hi)).all(axis=1).any()) for a in arrows)
                    cost = 100.0 * labels + 4.0 * crossed + abs(turn) / np.pi + extra / (12 * scale)
                    if cost < best_cost:
                        best, best_cost = centre, cost
            text.set_position(tuple(best))
            placed.append(np.concatenate([best - half, best + half]))

    def draw(self, renderer: RendererBase) -> None:
        if not self.get_visible():
            return
        self._place(renderer)
        for text in self._texts:
            text.draw(renderer)
        self.stale = False

    def get_window_extent(self, renderer: RendererBase | None = None) -> Bbox:
        if renderer is None:
            figure: Any = self.get_figure(root=True)
            renderer = figure._get_renderer()
        self._place(renderer)
        return Bbox.union([text.get_window_extent(renderer) for text in self._texts])


def label_tips(
    ax: Axes, tips: ArrayLike, texts: Sequence[str], colours: Sequence, fontsize: float = 11
) -> TipLabels:
    """Label the 3D points ``tips`` (arrow ends, drawn from the origin) of a 3D ``ax``.

    Each label goes just beyond its tip, away from the origin as seen on the screen, or, where
    that place is taken by an earlier label or crossed by an arrow, to the nearest free place
    round the tip (found when the figure is drawn). Earlier labels are placed first.

    Examples
    --------
    >>> import numpy as np
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().add_subplot(projection="3d")
    >>> labels = label_tips(ax, np.eye(3), ["x", "y", "z"], ["C0", "C1", "C2"])
    >>> [t.get_text() for t in labels.texts]
    ['x', 'y', 'z']
    """
    points = np.asarray(tips, dtype=float).reshape(-1, 3)
    if not len(points) == len(texts) == len(colours):
        raise ValueError("one text and one colour for each tip")
    artist = TipLabels(points, texts, colours, fontsize)
    ax.add_artist(artist)
    return artist
