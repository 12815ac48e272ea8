r"""The book's colour vocabulary, defined once: every figure, animation and scene draws with it.

- the axes :math:`x, y, z` (a body's axes, coordinate axes, the vector components
  :math:`x, y, z` of a quaternion or a rate): :data:`X`, :data:`Y`, :data:`Z`, red, green and
  blue (Okabe and Ito's vermilion, bluish green and blue);
- a vector :math:`\mathbf{v}`: :data:`V` (reddish purple); its part along the axis
  :math:`\mathbf{v}_\parallel`: :data:`V_PAR` (ochre); its part across the axis
  :math:`\mathbf{v}_\perp`: :data:`V_PERP` (sky blue); the axis :math:`\mathbf{k}` or
  :math:`\mathbf{u}`: :data:`AXIS` (dark grey, dash-dotted); the rotated result:
  :data:`ROTATED` (dark purple, the darker :math:`\mathbf{v}`);
- the left product :math:`q\,\mathbf{v}` and the right product :math:`\mathbf{v}\,q`:
  :data:`LEFT` (olive, solid) and :data:`RIGHT` (indigo, dashed): hue *and* line style;
- the scalar part :math:`s` of a quaternion: :data:`SCALAR` (grey); a rotor that multiplies:
  :data:`ROTOR` (olive, as the left factor);
- anything else that is compared (methods, integrators, representations): :data:`SERIES`, with
  a line style each (:data:`DASHES`);
- guides (circles, cursors, grid): :data:`GUIDE`; text on a transparent face: :data:`TEXT`.

Every figure, animation and orbit scene is drawn on a transparent face (the static figures by
:func:`for_both_pages`, which greys their text and guides with :func:`page_grey` and makes each
text at least 9 px on a phone). Every colour drawn there has a relative
luminance between 0.126 and 0.30, so that it keeps a contrast of at least 3:1 (WCAG's
non-text contrast) against the book's white page and against its dark page (#14181e);
``tests/test_colours.py`` measures this, and that the series of each figure stay apart under
simulated deuteranopia and protanopia.

Examples
--------
>>> from rotors.book import _style
>>> _style.AXES
('#D55E00', '#009E73', '#0072B2')
>>> _style.LEFT["ls"] != _style.RIGHT["ls"]
True
"""

from __future__ import annotations

X = "#D55E00"
Y = "#009E73"
Z = "#0072B2"
#: The colours of the x, y and z axes, in that order.
AXES = (X, Y, Z)
#: The colours of a quaternion's components s, x, y, z.
SCALAR = "#8A8A8A"
COMPONENTS = (SCALAR, X, Y, Z)

V = "#CC79A7"
V_PAR = "#B87800"
V_PERP = "#2A8FC7"
ROTATED = "#A0459B"
AXIS = "#6E6E6E"
AXIS_DASH = "-."

#: The left and the right product: a colour and a line style each.
LEFT = {"color": "#8C8C1A", "ls": "-"}
RIGHT = {"color": "#7459B0", "ls": "--"}

#: A rotor or quaternion that multiplies (a factor, in the plane or from the left).
ROTOR = LEFT["color"]

#: Colours for compared series that are not axes, parts of a vector or products.
SERIES = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#B87800", "#7459B0")
#: A line style each, so that series stay apart without their colour.
DASHES = ("-", "--", ":", "-.", (0, (5, 1, 1, 1, 1, 1)), (0, (1, 3)))

#: The interpolation methods of chapter 8, a colour each (with :data:`DASHES` where they overlap).
METHODS = {"lerp": "#B87800", "nlerp": "#8C8C1A", "slerp": "#2A8FC7", "Euler angles": "#A0459B"}

GUIDE = "#9A9A9A"
#: Text and ticks on a transparent face: a mid grey with a contrast of about 4.2:1 on white and
#: on the dark page alike.
TEXT = "#7B7B7B"
#: The dark theme's page colour (pydata-sphinx-theme), against which the contrasts are measured.
DARK_PAGE = "#14181E"


def luminance(colour: str) -> float:
    """The relative luminance (WCAG 2) of a colour matplotlib understands.

    Examples
    --------
    >>> round(luminance("white"), 6), round(luminance("black"), 6)
    (1.0, 0.0)
    """
    from matplotlib.colors import to_rgb

    linear = [c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4 for c in to_rgb(colour)]
    return 0.2126 * linear[0] + 0.7152 * linear[1] + 0.0722 * linear[2]


def contrast(a: str, b: str) -> float:
    """The WCAG contrast ratio of two colours, from 1 to 21.

    Examples
    --------
    >>> round(contrast("white", "black"), 1)
    21.0
    """
    la, lb = sorted((luminance(a), luminance(b)))
    return (lb + 0.05) / (la + 0.05)


#: Machado, Oliveira and Fernandes (2009), "A physiologically-based model for simulation of
#: color vision deficiency", the matrices of severity 1.0, applied to linear RGB.
MACHADO_2009 = {
    "protanopia": (
        (0.152286, 1.052583, -0.204868),
        (0.114503, 0.786281, 0.099216),
        (-0.003882, -0.048116, 1.051998),
    ),
    "deuteranopia": (
        (0.367322, 0.860646, -0.227968),
        (0.280085, 0.672501, 0.047413),
        (-0.011820, 0.042940, 0.968881),
    ),
}


def _linear(rgb):
    import numpy as np

    c = np.asarray(rgb, dtype=float)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def simulated(colour: str, deficiency: str) -> tuple[float, float, float]:
    """The sRGB colour a viewer with ``deficiency`` (``"protanopia"`` or ``"deuteranopia"``,
    :data:`MACHADO_2009`) sees for ``colour``; ``"none"`` returns it unchanged.

    Examples
    --------
    >>> [round(c, 3) for c in simulated("white", "deuteranopia")]
    [1.0, 1.0, 1.0]
    >>> simulated("red", "tritanopia")
    Traceback (most recent call last):
    ...
    ValueError: deficiency must be one of ['deuteranopia', 'none', 'protanopia'], got 'tritanopia'
    """
    import numpy as np
    from matplotlib.colors import to_rgb

    if deficiency != "none" and deficiency not in MACHADO_2009:
        raise ValueError(
            f"deficiency must be one of {sorted([*MACHADO_2009, 'none'])}, got {deficiency!r}"
        )
    linear = _linear(to_rgb(colour))
    if deficiency != "none":
        linear = np.clip(np.asarray(MACHADO_2009[deficiency]) @ linear, 0.0, 1.0)
    encoded = np.where(linear <= 0.0031308, 12.92 * linear, 1.055 * linear ** (1 / 2.4) - 0.055)
    r, g, b = (float(c) for c in encoded)
    return r, g, b


def _lab(rgb) -> "tuple[float, float, float]":
    import numpy as np

    xyz = np.array(
        [[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]]
    ) @ _linear(rgb)
    f = np.cbrt(xyz / np.array([0.9505, 1.0, 1.089]))
    f = np.where(
        f > 6 / 29, f, (xyz / np.array([0.9505, 1.0, 1.089])) / (3 * (6 / 29) ** 2) + 4 / 29
    )
    return 116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])


def difference(a: str, b: str, deficiency: str = "none") -> float:
    r"""How far apart two colours look, CIE 1976 :math:`\Delta E^*_{ab}` in CIELAB, as seen with
    ``deficiency`` (:func:`simulated`); about 2 is just noticeable, 10 and more tells two lines
    apart at a glance.

    Examples
    --------
    >>> round(difference("black", "white"))
    100
    >>> difference(X, Y, "deuteranopia") > 10
    True
    """
    import numpy as np

    la, lb = (np.array(_lab(simulated(c, deficiency))) for c in (a, b))
    return float(np.linalg.norm(la - lb))


# --- figures on either page -----------------------------------------------------------------------
#: Every static figure is drawn on a transparent face, like the animations: a grey of a
#: figure (text, ticks, frames, guides, grids) becomes one of three greys that read on the
#: white page and on the dark one alike; a colour (the vocabulary above) stays as it is.
FAINT = (0.5, 0.5, 0.5, 0.22)
#: The face of a legend: a light veil over the lines behind it, on either page.
LEGEND_FACE = (0.5, 0.5, 0.5, 0.12)
#: The panes of a 3D panel: a trace of grey, so the box reads as a box without a pale slab.
PANE = (0.5, 0.5, 0.5, 0.06)


def page_grey(rgba) -> tuple[float, float, float, float]:
    """The colour that stands for ``rgba`` on a transparent face: a grey (r, g and b within
    0.02 of each other) becomes :data:`TEXT` if dark (sRGB value up to 0.55: black text,
    ticks, frames, dark guides), :data:`GUIDE` if middling (up to 0.8) and :data:`FAINT` if
    light (grids, pale guides; near-white faces become transparent); a colour is returned
    unchanged. Alpha is kept (multiplied, for :data:`FAINT`).

    Examples
    --------
    >>> from matplotlib.colors import to_hex
    >>> to_hex(page_grey((0.0, 0.0, 0.0, 1.0))) == TEXT.lower()
    True
    >>> page_grey((0.9, 0.9, 0.9, 1.0)) == FAINT
    True
    >>> page_grey((1.0, 1.0, 1.0, 1.0))[3]
    0.0
    >>> page_grey((0.835, 0.369, 0.0, 1.0))   # the x axis's vermilion stays
    (0.835, 0.369, 0.0, 1.0)
    """
    from matplotlib.colors import to_rgba

    r, g, b, a = (float(c) for c in to_rgba(rgba))
    if max(r, g, b) - min(r, g, b) >= 0.02 or a == 0.0:
        return r, g, b, a
    value = (r + g + b) / 3.0
    if value > 0.97:
        return r, g, b, 0.0
    if value <= 0.55:
        return (*to_rgba(TEXT)[:3], a)
    if value <= 0.8:
        return (*to_rgba(GUIDE)[:3], a)
    return (*FAINT[:3], FAINT[3] * a)


def _restyle(fig):
    """Put ``fig`` (just drawn, owned by the caller) on a transparent face with
    :func:`page_grey` inks; return it."""
    import numpy as np
    from matplotlib.collections import Collection
    from matplotlib.colors import to_rgba
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    from matplotlib.text import Text

    def greys(colours):
        array = np.atleast_2d(colours)
        return [page_grey(c) for c in array] if array.size else colours

    def recolour(get, put):
        """Set the page grey of a colour only where it differs: a colour stays as it was
        written (a name or hex), so that what a figure drew can be read back."""
        colour = get()
        if isinstance(colour, str) and colour in ("none", "None", "auto"):
            return
        grey = page_grey(colour)
        if not np.allclose(grey, to_rgba(colour)):
            put(grey)

    fig.set_facecolor("none")
    legends = [*fig.legends, *(ax.get_legend() for ax in fig.axes)]
    frames = {id(lg.get_frame()) for lg in legends if lg is not None}
    for ax in fig.axes:
        ax.set_facecolor("none")
        if hasattr(ax, "zaxis"):  # a 3D panel: its panes
            for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
                axis.set_pane_color(PANE)
        ax.tick_params(which="both", color=TEXT, labelcolor=TEXT)
    for artist in fig.findobj():
        if isinstance(artist, (Text, Line2D)):
            recolour(artist.get_color, artist.set_color)
        if isinstance(artist, Line2D):
            recolour(artist.get_markerfacecolor, artist.set_markerfacecolor)
            recolour(artist.get_markeredgecolor, artist.set_markeredgecolor)
        elif isinstance(artist, Text):
            continue
        elif id(artist) in frames:
            artist.set_alpha(None)  # a legend's framealpha would override the veil's alpha
            artist.set_facecolor(LEGEND_FACE)
            artist.set_edgecolor(FAINT)
        elif isinstance(artist, Patch) and artist is not fig.patch:
            if to_rgba(artist.get_facecolor())[3] > 0:
                artist.set_facecolor(page_grey(artist.get_facecolor()))
            artist.set_edgecolor(page_grey(artist.get_edgecolor()))
        elif isinstance(artist, Collection) and not hasattr(artist, "_facecolor3d"):
            artist.set_edgecolor(greys(artist.get_edgecolor()))
            artist.set_facecolor(greys(artist.get_facecolor()))
    for ax in fig.axes:
        ax.patch.set_facecolor("none")
    return _legible_on_a_phone(fig)


#: The width a figure is shown at on a phone 390 px wide, in CSS pixels (measured in the built
#: book: the column less the output's padding), and the smallest text a figure may show there
#: (the book shows a figure at most that wide, scaled down with it).
PHONE_COLUMN_PX = 340
SMALLEST_TEXT_PX = 9.0


def smallest_text_pt(width_in: float) -> float:
    """The smallest font size, in points, that a figure ``width_in`` inches wide may use so
    that its text stays :data:`SMALLEST_TEXT_PX` high on a phone (a point is 4/3 CSS px, an
    inch 96 px; a figure wider than the phone's column is scaled down to it).

    Examples
    --------
    >>> round(smallest_text_pt(6.4), 2), smallest_text_pt(3.0)
    (12.2, 6.75)
    """
    scale = min(1.0, PHONE_COLUMN_PX / (96.0 * width_in))
    return SMALLEST_TEXT_PX * 0.75 / scale


def _legible_on_a_phone(fig):
    """Enlarge the texts of ``fig``, if need be, so that the smallest reaches
    :func:`smallest_text_pt` for the width it is saved at; the layout engine makes room."""
    from matplotlib.text import Text

    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = FigureCanvasAgg(fig)
    for _ in range(4):  # enlarged text can widen the picture a little: measure again
        texts = [t for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip()]
        if not texts:
            return fig
        canvas.draw()
        # the book saves the picture cropped to what it draws, with 0.1 in round it
        # (bbox_inches="tight"): that is the width the phone scales down
        shown = max(fig.get_figwidth(), fig.get_tightbbox(canvas.get_renderer()).width + 0.2)
        least = smallest_text_pt(shown) * 1.01
        factor = least / min(t.get_fontsize() for t in texts)
        if factor <= 1.0 + 1e-9:
            return fig
        # the smallest texts grow to the least size, larger ones (titles) by less, so that a
        # title keeps within the width it was written for
        for text in fig.findobj(Text):
            text.set_fontsize(max(least, text.get_fontsize() * factor**0.5))
        for ax in fig.axes:  # tick labels made later (at draw) take the axis's size
            for axis in ax._axis_map.values():
                size = axis.get_ticklabels()[0].get_fontsize() if axis.get_ticklabels() else None
                if size:
                    ax.tick_params(axis=axis.axis_name, which="both", labelsize=size)
    return fig


def for_both_pages(function):
    """Wrap a figure function so that its figure is drawn for the light and the dark page at
    once (:func:`page_grey`): a transparent face, grey ink that reads on both, the colours of
    the vocabulary unchanged. The wrapped function keeps its name, signature and docstring.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> def blank() -> Figure:
    ...     fig = Figure()
    ...     fig.add_subplot().set_title("a title")
    ...     return fig
    >>> from matplotlib.colors import to_hex
    >>> fig = for_both_pages(blank)()
    >>> fig.get_facecolor()[3], to_hex(fig.axes[0].title.get_color()) == TEXT.lower()
    (0.0, True)
    """
    import functools

    @functools.wraps(function)
    def drawn(*args, **kwargs):
        return _restyle(function(*args, **kwargs))

    return drawn
