r"""Scenes the reader turns: 3D pictures drawn in the page by plotly.js, offline, with no kernel.

Each scene function computes what it shows with the package (:mod:`rotors.rodrigues`,
:mod:`rotors.quaternion`) when the chapter runs, and returns a :class:`Scene`: the data as
plotly figure JSON (built and checked with plotly's Python package, pinned in
``requirements.txt``) and a little HTML that draws it with plotly.js. The reader drags to orbit
the camera, scrolls to zoom, and where a scene has a slider moves it to step through an angle.

plotly.js itself (MIT licence) is not in the scene's HTML: the book's Sphinx extension
(``_ext/rotors_book.py``) copies the file ``library_file()`` names into the built book's
``_static`` folder as ``LIBRARY`` and loads it once, on the pages that show a scene: the
3D bundle of plotly.js (``plotly.js-gl3d-dist-min``, pinned in ``package.json`` and installed
by ``make venv``, 1.8 MB), or, where it is not installed, the full bundle that the plotly
package ships (4.6 MB). So a page with two scenes loads the library once, and nothing comes
from the network. Where plotly.js is
absent (a notebook outside the book) the scene says so in words.

The colours are the book's vocabulary (``rotors/book/_style.py``), every object is named at its
tip (direct labels), and lines that must be told apart without colour differ in dash too. The
helpers :func:`scene`, :func:`arrow`, :func:`disc`, :func:`circle`, :func:`label` and
:func:`body` are public so that any chapter can build a scene of its own.

Examples
--------
>>> from rotors.book import scenes
>>> s = scenes.split_scene([1.0, 0.3, 1.5], [0.0, 0.0, 1.0], 2.0)
>>> s
<Scene: 3D, 20 traces, drag to turn>
>>> 'class="rotors-scene"' in s.html and "https://" not in s.html
True
"""

from __future__ import annotations

import hashlib
import html as _html
import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .. import _checks, quaternion, rodrigues
from . import _style

__all__ = [
    "Scene",
    "scene",
    "arrow",
    "disc",
    "circle",
    "label",
    "body",
    "split_scene",
    "sandwich_scene",
    "gimbal_lock_scene",
    "turn_order_scene",
    "slerp_scene",
]

#: The file name of plotly.js in the built book's ``_static`` folder.
LIBRARY = "plotly-3d.min.js"
#: Where ``npm ci`` puts plotly.js's 3D bundle, under the book's root.
BUNDLE_3D = ("node_modules", "plotly.js-gl3d-dist-min", "plotly-gl3d.min.js")
#: Height of a scene in CSS pixels (its width is the column's).
HEIGHT = 460
_FONT = {"family": "DejaVu Sans, Helvetica, Arial, sans-serif", "size": 14, "color": _style.TEXT}


def library_file(root: str | None = None):
    """The plotly.js file the scenes are drawn with: the 3D bundle installed under ``root``
    (the book's folder) or a folder above it when there is one, else the plotly package's
    full bundle.

    Examples
    --------
    >>> library_file("/nonexistent").name
    'plotly.min.js'
    """
    from pathlib import Path

    if root is not None:
        for folder in (Path(root).resolve(), *Path(root).resolve().parents):
            bundle = folder.joinpath(*BUNDLE_3D)
            if bundle.is_file():
                return bundle
    import plotly

    return Path(plotly.__file__).parent / "package_data" / "plotly.min.js"


@dataclass(frozen=True, repr=False)
class Scene:
    """A 3D scene: the plotly figure (``figure``, a dict of ``data``, ``layout`` and
    ``frames``), the HTML that draws it (``html``) and the numbers it shows (``data``, by name).

    Displayed in a notebook (and in the book) as its HTML.
    """

    html: str
    figure: dict
    data: dict = field(default_factory=dict)

    def _repr_html_(self) -> str:
        return self.html

    def _repr_latex_(self) -> str:
        """For the PDF, where nothing turns: the scene described in words."""
        alt = self.html.split('aria-label="', 1)[1].split('"', 1)[0]
        text = _html.unescape(alt)
        for char, escaped in (
            ("\\", r"\textbackslash{}"),
            ("&", r"\&"),
            ("%", r"\%"),
            ("$", r"\$"),
            ("#", r"\#"),
            ("_", r"\_"),
            ("{", r"\{"),
            ("}", r"\}"),
            ("~", r"\textasciitilde{}"),
            ("^", r"\textasciicircum{}"),
        ):
            text = text.replace(char, escaped)
        return (
            r"\begin{quote}\itshape "
            + text
            + r" (In the web edition the reader turns it.)\end{quote}"
        )

    def __repr__(self) -> str:
        slider = ", a slider" if self.figure["layout"].get("sliders") else ""
        return f"<Scene: 3D, {len(self.figure['data'])} traces{slider}, drag to turn>"


def _vector(p: ArrayLike, name: str = "point") -> np.ndarray:
    a = np.asarray(p, dtype=float)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be one finite 3-vector, got shape {a.shape}")
    return a


def _unit_quaternion(q: ArrayLike, name: str) -> np.ndarray:
    a = _checks.quaternion(q, name)
    if a.shape != (4,):
        raise ValueError(f"{name} must be one quaternion, got shape {a.shape}")
    if abs(float(np.linalg.norm(a)) - 1.0) > 1e-9:
        raise ValueError(f"{name} must be a unit quaternion, its norm is {np.linalg.norm(a):.6g}")
    return a


def _perpendicular_basis(normal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors that with the unit ``normal`` make a right-handed orthonormal frame."""
    n = normal / np.linalg.norm(normal)
    helper = np.eye(3)[int(np.argmin(np.abs(n)))]
    e1 = np.cross(n, helper)
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(n, e1)


def _line(
    points: np.ndarray,
    colour: str,
    name: str,
    width: float = 5.0,
    dash: str = "solid",
    legend: bool = False,
) -> dict:
    x, y, z = np.asarray(points, dtype=float).T
    return {
        "type": "scatter3d",
        "mode": "lines",
        "x": x.tolist(),
        "y": y.tolist(),
        "z": z.tolist(),
        "name": name,
        "showlegend": legend,
        "hoverinfo": "name",
        "line": {"color": colour, "width": width, "dash": dash},
    }


def label(at: ArrayLike, text: str, colour: str, size: int = 15) -> dict:
    """A text trace: ``text`` (plotly's HTML subset: ``<b>``, ``<sub>``) placed at ``at``.

    Examples
    --------
    >>> label([0, 0, 1], "k", "#6E6E6E")["text"]
    ['k']
    """
    x, y, z = (float(c) for c in _vector(at, "at"))
    return {
        "type": "scatter3d",
        "mode": "text",
        "x": [x],
        "y": [y],
        "z": [z],
        "text": [text],
        "textfont": {"color": colour, "size": size, "family": _FONT["family"]},
        "showlegend": False,
        "hoverinfo": "skip",
        "name": text,
    }


def arrow(
    start: ArrayLike,
    stop: ArrayLike,
    colour: str,
    name: str,
    width: float = 6.0,
    dash: str = "solid",
    tip_label: str | None = None,
    head: float = 0.12,
) -> list[dict]:
    """An arrow from ``start`` to ``stop``: a line, a cone for its head and its name at the tip.

    ``tip_label`` (default ``name``) is written just beyond the tip; ``""`` writes none.

    Examples
    --------
    >>> parts = arrow([0, 0, 0], [1, 0, 0], "#D55E00", "x")
    >>> [p["type"] for p in parts]
    ['scatter3d', 'cone', 'scatter3d']
    >>> parts[1]["u"], [round(float(x), 6) for x in parts[2]["x"]]
    ([1.0], [1.12])
    """
    a, b = _vector(start, "start"), _vector(stop, "stop")
    d = b - a
    length = float(np.linalg.norm(d))
    traces = [
        _line(
            np.stack([a, b - 0.6 * head * d / length if length > 0 else b]),
            colour,
            name,
            width,
            dash,
        )
    ]
    if length > 0:
        unit = d / length
        tip = b - 0.5 * head * unit
        traces.append(
            {
                "type": "cone",
                "x": [tip[0]],
                "y": [tip[1]],
                "z": [tip[2]],
                "u": [float(unit[0])],
                "v": [float(unit[1])],
                "w": [float(unit[2])],
                "sizemode": "absolute",
                "sizeref": head,
                "anchor": "center",
                "colorscale": [[0, colour], [1, colour]],
                "showscale": False,
                "hoverinfo": "skip",
                "name": name,
            }
        )
        text = name if tip_label is None else tip_label
        if text:
            traces.append(label(b + head * unit, text, colour))
    return traces


def circle(
    centre: ArrayLike,
    normal: ArrayLike,
    radius: float,
    colour: str,
    name: str,
    dash: str = "dot",
    width: float = 3.0,
    start: float = 0.0,
    stop: float = 2 * np.pi,
    towards: ArrayLike | None = None,
) -> dict:
    r"""The circle (or the arc from angle ``start`` to ``stop``) of ``radius`` about ``centre``
    in the plane across ``normal``; angles are measured from ``towards`` (projected into the
    plane) counter-clockwise about ``normal``.

    Examples
    --------
    >>> c = circle([0, 0, 0], [0, 0, 1], 1.0, "#9A9A9A", "ring")
    >>> round(max(c["y"]), 3), round(max(c["z"]), 6)
    (1.0, 0.0)
    """
    c, n = _vector(centre, "centre"), _vector(normal, "normal")
    n = n / np.linalg.norm(n)
    if towards is None:
        e1, e2 = _perpendicular_basis(n)
    else:
        t = _vector(towards, "towards")
        e1 = t - (t @ n) * n
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(n, e1)
    s = np.linspace(start, stop, max(8, int(abs(stop - start) / (2 * np.pi) * 96)))[:, None]
    return _line(c + radius * (np.cos(s) * e1 + np.sin(s) * e2), colour, name, width, dash)


def disc(
    centre: ArrayLike,
    normal: ArrayLike,
    radius: float,
    colour: str,
    name: str,
    opacity: float = 0.18,
) -> dict:
    """A translucent disc: the plane across ``normal`` through ``centre``, cut to ``radius``.

    Examples
    --------
    >>> d = disc([0, 0, 0.5], [0, 0, 1], 1.0, "#2A8FC7", "plane")
    >>> d["type"], set(d["z"])
    ('mesh3d', {0.5})
    """
    c, n = _vector(centre, "centre"), _vector(normal, "normal")
    e1, e2 = _perpendicular_basis(n)
    s = np.linspace(0.0, 2 * np.pi, 49)[:-1, None]
    rim = c + radius * (np.cos(s) * e1 + np.sin(s) * e2)
    points = np.vstack([c, rim])
    m = len(rim)
    i = np.zeros(m, dtype=int)
    j = np.arange(1, m + 1)
    k = np.roll(j, -1)
    return {
        "type": "mesh3d",
        "x": points[:, 0].tolist(),
        "y": points[:, 1].tolist(),
        "z": points[:, 2].tolist(),
        "i": i.tolist(),
        "j": j.tolist(),
        "k": k.tolist(),
        "color": colour,
        "opacity": opacity,
        "name": name,
        "hoverinfo": "name",
        "flatshading": True,
        "showscale": False,
    }


# A paper dart: nose along the body's x axis, wings along y, a fin along z.
_DART = np.array(
    [[0.9, 0.0, 0.0], [-0.45, 0.55, 0.0], [-0.45, -0.55, 0.0], [-0.2, 0.0, 0.0], [-0.45, 0.0, 0.35]]
)
_DART_FACES = np.array([[0, 1, 3], [0, 3, 2], [0, 3, 4]])


def body(
    orientation: ArrayLike,
    name: str,
    at: ArrayLike = (0.0, 0.0, 0.0),
    scale: float = 1.0,
    colour: str = _style.GUIDE,
    axes: bool = True,
    opacity: float = 0.55,
) -> list[dict]:
    """A body turned by the unit quaternion ``orientation``: a paper dart (nose along its x axis,
    wings along y, fin along z) and, when ``axes``, its x, y and z axes in red, green and blue,
    named at their tips.

    Examples
    --------
    >>> parts = body([1.0, 0.0, 0.0, 0.0], "drone")
    >>> parts[0]["type"], len(parts)
    ('mesh3d', 10)
    """
    q = _unit_quaternion(orientation, "orientation")
    matrix = quaternion.to_matrix(q)
    origin = _vector(at, "at")
    points = origin + scale * _DART @ matrix.T
    traces = [
        {
            "type": "mesh3d",
            "x": points[:, 0].tolist(),
            "y": points[:, 1].tolist(),
            "z": points[:, 2].tolist(),
            "i": _DART_FACES[:, 0].tolist(),
            "j": _DART_FACES[:, 1].tolist(),
            "k": _DART_FACES[:, 2].tolist(),
            "color": colour,
            "opacity": opacity,
            "name": name,
            "hoverinfo": "name",
            "flatshading": True,
            "showscale": False,
        }
    ]
    if axes:
        for column, axis_name, colour_ in zip(matrix.T, "xyz", _style.AXES):
            traces += arrow(
                origin,
                origin + 1.1 * scale * column,
                colour_,
                f"{name} {axis_name}",
                width=5.0,
                tip_label=f"<b>{axis_name}</b>",
                head=0.1 * scale,
            )
    return traces


def _camera(eye: np.ndarray, aim: np.ndarray | None = None, limit: float = 1.0,
            up: np.ndarray | None = None) -> dict:
    """A plotly camera at ``eye`` (in units of the box) looking at the scene point ``aim``
    (plotly's centre is in units of the box, which spans -0.5 to 0.5 for a range of
    ``-limit`` to ``limit``), with ``up`` on the screen's vertical."""
    camera = {"eye": dict(zip("xyz", np.asarray(eye, dtype=float).tolist()))}
    if aim is not None:
        camera["center"] = dict(zip("xyz", (np.asarray(aim) / (2.0 * limit)).tolist()))
    if up is not None:
        camera["up"] = dict(zip("xyz", np.asarray(up, dtype=float).tolist()))
    return camera


def _layout(limit: float | Sequence[float], camera: dict | None, title: str | None) -> dict:
    limits = np.broadcast_to(np.asarray(limit, dtype=float), (3,))
    # no grid (WebGL draws its lines opaque, too bright on the dark page): the box's three
    # edges through the far corner, the axis names and the drawn objects give the depth
    axis = {
        "showbackground": False,
        "showspikes": False,
        "showticklabels": False,
        "showgrid": False,
        "zeroline": False,
        "showline": True,
        "linecolor": _style.GUIDE,
        "color": _style.TEXT,
    }
    scene_axes = {
        f"{a}axis": {
            **axis,
            "range": [-float(m), float(m)],
            "title": {"text": a, "font": {"color": c, "size": 15}},
        }
        for a, c, m in zip("xyz", _style.AXES, limits)
    }
    ratio = limits / limits.max()
    return {
        "scene": {
            **scene_axes,
            "aspectmode": "manual",
            "dragmode": "turntable",
            "aspectratio": dict(zip("xyz", ratio.tolist())),
            "camera": camera or {"eye": {"x": 1.25, "y": -1.14, "z": 0.62}},
        },
        "paper_bgcolor": "rgba(0,0,0,0)",
        "plot_bgcolor": "rgba(0,0,0,0)",
        "margin": {"l": 0, "r": 0, "t": 36 if title else 4, "b": 0},
        "showlegend": False,
        "font": _FONT,
        "height": HEIGHT,
        "autosize": True,
        **({"title": {"text": title, "x": 0.5, "font": {"size": 15}}} if title else {}),
    }


def _validated(figure: dict) -> dict:
    """The figure as plotly's Python package validates and serialises it (a plain dict)."""
    import plotly.graph_objects as go

    return json.loads(go.Figure(figure).to_json())


def scene(
    traces: Sequence[dict],
    alt: str,
    limit: float | Sequence[float] = 1.5,
    camera: dict | None = None,
    title: str | None = None,
    steps: Sequence[tuple[str, Sequence[dict]]] = (),
    step: int = 0,
    slider_prefix: str = "",
    data: dict | None = None,
) -> Scene:
    """A :class:`Scene` of ``traces`` in a box of half-widths ``limit`` (one for all three axes,
    or one each), described by ``alt`` for screen readers.

    With ``steps`` (pairs of a label and the traces for that step, each list as long as
    ``traces``) the scene gets a slider that shows one step at a time, opening on ``step``;
    ``traces`` are then the traces of that step.

    Examples
    --------
    >>> s = scene(arrow([0, 0, 0], [1, 0, 0], "#D55E00", "x"),
    ...           "An arrow along the x axis, named x at its tip.")
    >>> s.figure["layout"]["scene"]["dragmode"]
    'turntable'
    """
    if len(alt) < 40:
        raise ValueError("alt must describe the scene in words (at least 40 characters)")
    figure: dict[str, Any] = {"data": list(traces), "layout": _layout(limit, camera, title)}
    if steps:
        if any(len(t) != len(traces) for _, t in steps):
            raise ValueError("every step must have as many traces as the scene")
        if not 0 <= step < len(steps):
            raise ValueError(f"step must be 0 to {len(steps) - 1}, got {step}")
        figure["frames"] = [{"name": str(i), "data": list(t)} for i, (_, t) in enumerate(steps)]
        figure["layout"]["sliders"] = [
            {
                "active": step,
                "currentvalue": {"prefix": slider_prefix, "font": {"size": 14}},
                "pad": {"t": 4, "b": 4},
                "len": 0.94,
                "x": 0.02,
                "font": {"color": _style.TEXT},
                "bgcolor": "rgba(154,154,154,0.5)",
                "bordercolor": _style.GUIDE,
                "steps": [
                    {
                        "label": name,
                        "method": "animate",
                        "args": [
                            [str(i)],
                            {
                                "mode": "immediate",
                                "frame": {"duration": 0, "redraw": True},
                                "transition": {"duration": 0},
                            },
                        ],
                    }
                    for i, (name, _) in enumerate(steps)
                ],
            }
        ]
        figure["layout"]["margin"]["b"] = 60
        figure["layout"]["height"] = HEIGHT + 60
    figure = _validated(figure)
    return Scene(_html_for(figure, alt), figure, dict(data or {}))


def _html_for(figure: dict, alt: str) -> str:
    text = json.dumps(figure, separators=(",", ":"), sort_keys=True)
    uid = "rotors-scene-" + hashlib.sha1(text.encode()).hexdigest()[:10]
    height = figure["layout"]["height"]
    payload = text.replace("</", "<\\/")
    return (
        f'<div class="rotors-scene" id="{uid}" role="img" aria-label="{_html.escape(alt)}" '
        f'style="width: 100%; height: {height}px"></div>'
        f'<p class="rotors-scene-hint">Drag to turn the scene, scroll or pinch to zoom'
        f'{", move the slider to step" if "sliders" in figure["layout"] else ""}.</p>'
        f'<script type="application/json" id="{uid}-figure">{payload}</script>'
        f'<script>(function () {{\n'
        f'  var box = document.getElementById("{uid}"), tries = 0;\n'
        f'  var figure = JSON.parse(document.getElementById("{uid}-figure").textContent);\n'
        f'  function draw() {{\n'
        f'    if (!window.Plotly) {{\n'
        f'      if (tries++ < 200) {{ setTimeout(draw, 50); return; }}\n'
        f'      box.style.height = "auto";\n'
        f'      box.textContent = "This 3D scene is drawn by plotly.js, which the book loads '
        f'with the page; here it is missing. " + box.getAttribute("aria-label");\n'
        f'      return;\n'
        f'    }}\n'
        f'    figure.layout.autosize = true; delete figure.layout.width;\n'
        f'    Plotly.newPlot(box, figure.data, figure.layout, {{responsive: true, '
        f'displaylogo: false, displayModeBar: false}}).then(function () {{\n'
        f'      if (figure.frames) {{ Plotly.addFrames(box, figure.frames); }}\n'
        f'      box.dataset.ready = "1";\n'
        f'    }});\n'
        f'  }}\n'
        f'  draw();\n'
        f'}})();</script>'
    )


# --- the book's scenes ----------------------------------------------------------------------


def _axis_line(k: np.ndarray, reach: float) -> dict:
    return _line(np.stack([-reach * k, reach * k]), _style.AXIS, "axis", 3.0, "dashdot")


def split_scene(v: ArrayLike, axis: ArrayLike, angle: float) -> Scene:
    r"""The split of ``v`` about the unit axis :math:`\mathbf{u}` of ``axis``, and its turn by
    ``angle``, to orbit.

    :func:`rotors.rodrigues.decompose` gives :math:`\mathbf{v}_\parallel` along the axis and
    :math:`\mathbf{v}_\perp` across it; the plane across :math:`\mathbf{u}` through the tip of
    :math:`\mathbf{v}_\parallel` is drawn as a translucent disc with the circle that
    :math:`\mathbf{v}_\perp` sweeps; :func:`rotors.rodrigues.rotate` gives the turned vector,
    whose perpendicular part has turned by ``angle`` in that plane (the arc) while the axial
    part stayed.

    Examples
    --------
    >>> import numpy as np
    >>> s = split_scene([1.0, 0.3, 1.5], [0.0, 0.0, 2.0], np.pi / 2)
    >>> s.data["parallel"].tolist(), s.data["perpendicular"].tolist()
    ([0.0, 0.0, 1.5], [1.0, 0.3, 0.0])
    >>> np.round(s.data["rotated"], 12).tolist()
    [-0.3, 1.0, 1.5]
    """
    vec = _vector(v, "v")
    k = _checks.unit_axis(axis)
    if k.shape != (3,):
        raise ValueError("axis must be one 3-vector")
    parallel, perpendicular = rodrigues.decompose(vec, k)
    radius = float(np.linalg.norm(perpendicular))
    if radius == 0:
        raise ValueError("v lies along the axis: it has no part across it to turn")
    rotated = rodrigues.rotate(vec, k, angle)
    turned_perp = rotated - parallel
    origin = np.zeros(3)
    limit = 1.15 * max(float(np.linalg.norm(vec)), 1.0)
    traces = [
        disc(parallel, k, 1.25 * radius, _style.V_PERP, "plane across u"),
        circle(parallel, k, radius, _style.GUIDE, "circle of v⊥", towards=perpendicular),
        circle(
            parallel,
            k,
            0.4 * radius,
            _style.ROTATED,
            "angle θ",
            dash="solid",
            width=4,
            stop=float(angle),
            towards=perpendicular,
        ),
        *arrow(
            -limit * k,
            limit * k,
            _style.AXIS,
            "axis u",
            width=3,
            dash="dashdot",
            tip_label="axis <b>u</b>",
        ),
        # v's name beside its middle: its tip is v-perpendicular's tip too
        *arrow(origin, vec, _style.V, "v", tip_label=""),
        label(0.55 * vec + 0.2 * perpendicular / radius, "<b>v</b>", _style.V),
    ]
    traces += arrow(origin, parallel, _style.V_PAR, "v∥", width=9, tip_label="") + [
        label(0.5 * parallel + 0.18 * perpendicular / radius, "<b>v</b><sub>∥</sub>",
              _style.V_PAR)
    ]
    traces += arrow(parallel, vec, _style.V_PERP, "v⊥", tip_label="<b>v</b><sub>⊥</sub>")
    traces += arrow(parallel, rotated, _style.ROTATED, "turned v⊥", dash="dash", tip_label="")
    traces += arrow(origin, rotated, _style.ROTATED, "R v", tip_label="<b>R v</b>")
    alt = (
        f"A 3D scene to turn: the axis u (grey, dash-dotted, with its arrowhead), "
        f"the vector v (pink) split "
        f"into v-parallel along the axis (ochre, thick) and v-perpendicular across it (sky "
        f"blue), which starts at the tip of v-parallel and lies in the translucent plane "
        f"across u; turned by {np.degrees(angle):.0f} degrees, v-perpendicular sweeps part of "
        f"the dotted circle in that plane (the arc) and the turned vector R v (purple) "
        f"keeps the same v-parallel."
    )
    data = {
        "v": vec,
        "k": k,
        "parallel": parallel,
        "perpendicular": perpendicular,
        "rotated": rotated,
        "turned_perpendicular": turned_perp,
    }
    # The camera looks down on the plane across u (u up), from the side away from the middle of
    # the arc, so that the circle opens up and neither v-perpendicular nor its turned copy
    # points at the viewer; it aims at the middle of v-parallel.
    middle = perpendicular / radius + turned_perp / radius
    if np.linalg.norm(middle) < 1e-9:  # a half turn: the arc's middle is across both
        middle = np.cross(k, perpendicular) / radius
    middle = middle / np.linalg.norm(middle)
    camera = _camera(-1.05 * middle + 0.95 * k, 0.5 * parallel, limit, up=k)
    return scene(traces, alt, limit=limit, camera=camera, data=data)


def sandwich_scene(
    v: ArrayLike = (0.6, 0.0, 0.8),
    axis: ArrayLike = (0.0, 0.0, 1.0),
    steps: int = 13,
    opening: int = 4,
) -> Scene:
    r"""The left product and the sandwich of the rotor p, for angles :math:`\varphi` from 0 to
    180° on a slider.

    For :math:`p = [\cos\varphi, \mathbf{u}\sin\varphi]` the left product
    :math:`p\,\mathbf{v}` (:func:`rotors.quaternion.mul`) does two things at once, in two planes:
    in the plane of 1 and :math:`\mathbf{u}` it turns :math:`\mathbf{v}_\parallel` towards the
    real axis, so the 3D vector part keeps only :math:`\cos\varphi\,\mathbf{v}_\parallel` and the
    rest, :math:`-\sin\varphi\,(\mathbf{u}\cdot\mathbf{v})`, leaks into the real part (the bar
    beside the scene's origin); in the plane across :math:`\mathbf{u}` it turns
    :math:`\mathbf{v}_\perp` by :math:`\varphi`. The right factor :math:`p^*` of the sandwich
    turns the first back and the second on: the real part cancels, the axial part is whole
    again and the perpendicular part has turned by :math:`2\varphi`. Drawn: the axis, the plane
    across it, :math:`\mathbf{v}`, the vector part of :math:`p\,\mathbf{v}` (olive, as the left
    product everywhere) and of :math:`p\,\mathbf{v}\,p^*` (purple, the rotated result),
    each with its perpendicular part in the plane.

    Examples
    --------
    >>> import numpy as np
    >>> s = sandwich_scene(steps=3)
    >>> np.degrees(s.data["theta"]).tolist()
    [0.0, 90.0, 180.0]
    >>> np.round(s.data["left"][1], 12).tolist()   # [cos, k sin] [0, v] at 90 degrees
    [-0.8, 0.0, 0.6, 0.0]
    >>> np.round(s.data["sandwich"][1], 12).tolist()
    [0.0, -0.6, 0.0, 0.8]
    """
    vec = _vector(v, "v")
    k = _checks.unit_axis(axis)
    if k.shape != (3,):
        raise ValueError("axis must be one 3-vector")
    if not 2 <= steps <= 37:
        raise ValueError(f"steps must be 2 to 37, got {steps}")
    parallel, perpendicular = rodrigues.decompose(vec, k)
    if np.linalg.norm(perpendicular) == 0:
        raise ValueError("v lies along the axis: it has no part across it to turn")
    theta = np.linspace(0.0, np.pi, steps)
    q = np.concatenate([np.cos(theta)[:, None], np.sin(theta)[:, None] * k], axis=-1)
    pure = quaternion.pure(vec)
    left = quaternion.mul(q, pure)
    sandwich = quaternion.mul(left, quaternion.conj(q))
    radius = float(np.linalg.norm(perpendicular))
    limit = 1.25 * max(float(np.linalg.norm(vec)), 1.0)
    origin = np.zeros(3)
    side = perpendicular / radius
    bar_at = -0.85 * limit * side  # the real part, drawn as a bar along k beside the origin

    def at(i: int) -> list[dict]:
        lv, sv = left[i, 1:], sandwich[i, 1:]
        lpar, spar = (lv @ k) * k, (sv @ k) * k
        real = float(left[i, 0])
        traces = [
            *arrow(
                origin,
                lv,
                _style.LEFT["color"],
                "vector part of p v",
                dash="solid",
                tip_label="<b>p v</b>",
            ),
            *arrow(
                lpar, lv, _style.LEFT["color"], "p v, across u", width=4, dash="dash", tip_label=""
            ),
            *arrow(origin, sv, _style.ROTATED, "vector part of p v p*", tip_label="<b>p v p*</b>"),
            *arrow(
                spar, sv, _style.ROTATED, "p v p*, across u", width=4, dash="dash", tip_label=""
            ),
            _line(np.stack([bar_at, bar_at + real * k]), _style.V_PAR, "real part of p v", 14),
            label(
                bar_at + (real + 0.16 * np.sign(real or 1.0)) * k,  # past the end of the bar
                f"real part {real:+.2f}".replace("-", "−"),
                _style.V_PAR,
                13,
            ),
        ]
        return traces

    fixed = [
        disc(parallel, k, 1.2 * radius, _style.V_PERP, "plane across u"),
        _axis_line(k, limit),
        circle(parallel, k, radius, _style.GUIDE, "circle of v⊥", towards=perpendicular),
        _line(
            np.stack([bar_at - 1.1 * k, bar_at + 1.1 * k]),
            _style.GUIDE,
            "scale of the real part",
            2,
            "dot",
        ),
        *arrow(origin, vec, _style.V, "v", tip_label="<b>v</b>"),
        *arrow(origin, parallel, _style.V_PAR, "v∥", width=9, tip_label=""),
    ]
    # the fixed traces come first in every step, so that a step replaces the moving ones only
    steps_ = [(f"{np.degrees(t):.0f}°", [*fixed, *at(i)]) for i, t in enumerate(theta)]
    alt = (
        "A 3D scene to turn, with a slider for the angle phi of p = [cos phi, u sin "
        "phi]: the axis u, the plane across it, v (pink) with its part along u (ochre); "
        "the vector part of the left product p v (olive) has its part across u turned by "
        "phi and its part along u shrunk, the rest leaking into the real part drawn as an "
        "ochre bar beside the origin; the sandwich p v p* (purple) has its part across "
        "u turned by twice phi, its part along u whole again and a real part of zero."
    )
    data = {"theta": theta, "q": q, "left": left, "sandwich": sandwich, "v": vec, "k": k}
    # looking down on the plane across u (u up), from the side, so that v-perpendicular and
    # the bar of the real part stand left and right; aimed at the middle of v-parallel
    camera = _camera(-1.1 * np.cross(k, side) + 0.85 * k, 0.5 * parallel, limit, up=k)
    return scene(
        steps_[opening][1] if 0 <= opening < steps else steps_[0][1],
        alt,
        limit=limit,
        camera=camera,
        steps=steps_,
        step=min(max(opening, 0), steps - 1),
        slider_prefix="φ = ",
        data=data,
    )


def gimbal_lock_scene(
    seq: str = "ZYX",
    first: float = 0.6,
    third: float = 0.3,
    pitches_deg: Sequence[float] = (0, 15, 30, 45, 60, 75, 85, 90),
    opening: int = -1,
) -> Scene:
    r"""A three-gimbal mount at middle angles ``pitches_deg`` on a slider, to orbit.

    For an intrinsic Tait–Bryan ``seq`` such as ``"ZYX"`` the body is turned by
    :func:`rotors.quaternion.from_euler` ``(seq, (first, beta, third))``. The three gimbal axes
    are drawn where they point: the first (yaw, fixed in the world), the second (pitch, turned
    by the first angle) and the third (roll, the body's own axis, turned by all three), each
    with its ring, a circle across it. As the middle angle reaches 90° the first and the third
    axis become collinear: both turn the body about one line, and a direction of turning is
    lost (:prf:ref:`thm-euler-gimbal-lock`). ``data["alignment"]`` is
    :math:`|\mathbf{a}_1\cdot\mathbf{a}_3|` for each step, 1 at the lock.

    Examples
    --------
    >>> s = gimbal_lock_scene(pitches_deg=(0, 90))
    >>> [round(float(a), 12) for a in s.data["alignment"]]
    [0.0, 1.0]
    """
    seq_ = seq
    if len(seq_) != 3 or len(set(seq_)) != 3 or set(seq_) - set("XYZ"):
        raise ValueError(
            "seq must be an intrinsic Tait–Bryan sequence, three different axes "
            f"in capitals such as 'ZYX', got {seq!r}"
        )
    basis = {"X": np.eye(3)[0], "Y": np.eye(3)[1], "Z": np.eye(3)[2]}
    pitches = np.radians(np.asarray(pitches_deg, dtype=float))
    if pitches.ndim != 1 or len(pitches) < 2:
        raise ValueError("pitches_deg must hold at least two angles")
    names = [
        f"{'yaw' if i == 0 else 'pitch' if i == 1 else 'roll'} axis ({seq_[i].lower()})"
        for i in range(3)
    ]
    colours = [_style.AXES["XYZ".index(a)] for a in seq_]
    dashes = ["solid", "dash", "dot"]
    alignment, gimbal_axes, orientations = [], [], []

    def at(beta: float) -> list[dict]:
        angles = (first, beta, third)
        q = quaternion.from_euler(seq, np.array(angles))
        partial = [
            np.array([1.0, 0.0, 0.0, 0.0]),
            quaternion.from_axis_angle(basis[seq_[0]], angles[0]),
        ]
        partial.append(
            quaternion.mul(partial[1], quaternion.from_axis_angle(basis[seq_[1]], angles[1]))
        )
        axes_ = [quaternion.rotate(p, basis[a]) for p, a in zip(partial, seq_)]
        alignment.append(abs(float(axes_[0] @ axes_[2])))
        gimbal_axes.append(np.stack(axes_))
        orientations.append(q)
        traces = []
        for n, (a, radius) in enumerate(zip(axes_, (1.35, 1.15, 0.95))):
            traces.append(
                circle(
                    np.zeros(3),
                    a,
                    radius,
                    colours[n],
                    f"{names[n]} ring",
                    dash=dashes[n],
                    width=7 - 1.5 * n,
                )
            )
            traces += arrow(
                -1.5 * a,
                1.5 * a,
                colours[n],
                names[n],
                width=4,
                dash=dashes[n],
                tip_label=f"{n + 1}",
                head=0.1,
            )
        traces += body(q, "body", scale=0.8, axes=False, opacity=0.7)
        locked = alignment[-1] > 1 - 1e-9
        traces.append(
            label(
                # below the rings and to the right of the axes' tips, as the camera sees it
                [1.1, 1.45, -1.75],
                "axes 1 and 3 coincide: locked"
                if locked
                else f"|axis 1 · axis 3| = {alignment[-1]:.2f}",
                _style.TEXT,
                14,
            )
        )
        return traces

    steps_ = [(f"{np.degrees(b):.0f}°", at(b)) for b in pitches]
    step = opening % len(steps_)
    alt = (
        f"A 3D scene to turn, with a slider for the middle angle of the {seq} Euler angles: "
        "a paper-dart body inside three gimbal rings, each drawn across its axis; axis 1 "
        "(yaw, solid), axis 2 (pitch, dashed) and axis 3 (roll, dotted, the body's own "
        "nose axis). At a middle angle of 90 degrees axes 1 and 3 lie along one line: two "
        "rings turn the body the same way and one way of turning is lost."
    )
    data = {
        "pitches": pitches,
        "alignment": np.array(alignment),
        "axes": np.stack(gimbal_axes),
        "orientations": np.stack(orientations),
    }
    camera = {"eye": {"x": 1.30, "y": -0.98, "z": 0.52}}
    return scene(
        steps_[step][1],
        alt,
        limit=1.9,
        camera=camera,
        steps=steps_,
        step=step,
        slider_prefix="middle angle ",
        data=data,
    )


def turn_order_scene(
    first: ArrayLike | None = None,
    second: ArrayLike | None = None,
    gap: float = 3.2,
    names: tuple[str, str] = ("r₁", "r₂"),
) -> Scene:
    r"""Two turns in both orders, or one turn about a world axis and about a body axis.

    Two bodies start level, facing along :math:`x`. The left body is turned by ``first`` and
    then by ``second`` about the world's axes, :math:`q = r_2\,r_1`; the right body by the same
    two turns with the second about the body's own axis, :math:`q = r_1\,r_2`
    (:func:`rotors.quaternion.mul`). Defaults: the chapter's drone, a yaw of 90° about
    :math:`z`, then a turn of 60° about :math:`y`. The two end poses differ: turns do not
    commute, and a turn about a world axis multiplies on the left. Faint: the pose after the
    first turn, which both share. ``names`` names the two turns in the labels (the chapter
    calls them q and r).

    Examples
    --------
    >>> import numpy as np
    >>> s = turn_order_scene()
    >>> bool(np.allclose(s.data["world"], s.data["body"]))
    False
    >>> np.round(s.data["nose_world"], 6).tolist()[:2]   # a world-y turn of a nose along y: a roll
    [0.0, 1.0]
    """
    from .. import quaternion as qt

    r1 = (
        qt.from_axis_angle([0.0, 0.0, 1.0], np.pi / 2)
        if first is None
        else _unit_quaternion(first, "first")
    )
    r2 = (
        qt.from_axis_angle([0.0, 1.0, 0.0], np.pi / 3)
        if second is None
        else _unit_quaternion(second, "second")
    )
    world = qt.mul(r2, r1)
    body_ = qt.mul(r1, r2)
    left, right = np.array([0.0, -gap / 2, 0.0]), np.array([0.0, gap / 2, 0.0])
    traces = []
    one, two = names
    for at_, q, title in (
        (left, world, f"second turn about a world axis: {two} {one}"),
        (right, body_, f"about the body's own axis: {one} {two}"),
    ):
        traces += body(r1, "after the first turn", at=at_, axes=False, opacity=0.15)
        traces += body(q, title, at=at_, opacity=0.7)
        traces.append(label(at_ + np.array([0.0, 0.0, -1.25]), title, _style.TEXT, 14))
    alt = (
        "A 3D scene to turn: two paper-dart bodies side by side with their x, y and z axes. "
        "Both were first yawed by the same turn (a faint dart shows that pose); then the "
        "left one was turned about the world's y axis and the right one about its own y "
        "axis, by the same angle: they end in different poses, so the order of the factors "
        "matters."
    )
    data = {
        "world": world,
        "body": body_,
        "first": r1,
        "second": r2,
        "nose_world": qt.to_matrix(world)[:, 0],
        "nose_body": qt.to_matrix(body_)[:, 0],
    }
    camera = {"eye": {"x": 1.05, "y": -0.38, "z": 0.47}}  # close in: the darts fill the width
    return scene(traces, alt, limit=(1.3, gap / 2 + 1.3, 1.3), camera=camera, data=data)


def slerp_scene(
    q0: ArrayLike | None = None, q1: ArrayLike | None = None, samples: int = 41, marks: int = 9
) -> Scene:
    r"""The nose's path on the unit sphere under slerp and under Euler-angle interpolation.

    Between the keys ``q0`` and ``q1``, :func:`rotors.quaternion.slerp` at equal steps of
    :math:`t` turns the nose (the body's x axis) along a great circle at constant speed; the
    Euler angles ``"ZYX"`` of the keys (:func:`rotors.quaternion.to_euler`), interpolated
    linearly and turned back (:func:`rotors.quaternion.from_euler`), move it along a longer,
    bent path with unequal steps. Dots mark ``marks`` equal steps of :math:`t` on each; the
    bodies at the keys are drawn. Default keys: the ZYX angles (−80°, 60°, 30°) and
    (80°, 60°, −30°), where the two paths part by up to 46°.

    Examples
    --------
    >>> import numpy as np
    >>> s = slerp_scene()
    >>> round(float(np.degrees(s.data["apart"].max())))   # the two noses, at one t
    46
    >>> [round(float(np.degrees(s.data[k].sum()))) for k in ("slerp_steps", "euler_steps")]
    [76, 80]
    """
    a = _unit_quaternion(
        quaternion.from_euler("ZYX", np.radians([-80.0, 60.0, 30.0])) if q0 is None else q0, "q0"
    )
    b = _unit_quaternion(
        quaternion.from_euler("ZYX", np.radians([80.0, 60.0, -30.0])) if q1 is None else q1, "q1"
    )
    if a @ b < 0:
        b = -b  # the short path, as slerp takes it
    t = np.linspace(0.0, 1.0, samples)
    tm = np.linspace(0.0, 1.0, marks)

    def euler_path(s: np.ndarray) -> np.ndarray:
        e0, e1 = quaternion.to_euler(a, "ZYX"), quaternion.to_euler(b, "ZYX")
        return quaternion.from_euler("ZYX", e0 + s[:, None] * (e1 - e0))

    def noses(q: np.ndarray) -> np.ndarray:
        return quaternion.to_matrix(q)[..., :, 0]

    slerp_q, euler_q = quaternion.slerp(a, b, t), euler_path(t)
    slerp_marks, euler_marks = noses(quaternion.slerp(a, b, tm)), noses(euler_path(tm))

    def step_angles(p: np.ndarray) -> np.ndarray:
        return np.arccos(np.clip(np.sum(p[1:] * p[:-1], axis=-1), -1.0, 1.0))

    u, w = np.mgrid[0 : 2 * np.pi : 25j, 0 : np.pi : 13j]
    sphere = {
        "type": "surface",
        "x": (np.cos(u) * np.sin(w)).tolist(),
        "y": (np.sin(u) * np.sin(w)).tolist(),
        "z": np.cos(w).tolist(),
        "opacity": 0.08,
        "showscale": False,
        "colorscale": [[0, _style.GUIDE], [1, _style.GUIDE]],
        "hoverinfo": "skip",
        "name": "unit sphere",
    }
    traces = [sphere]
    for path, points, colour, dash, name in (
        (noses(slerp_q), slerp_marks, _style.METHODS["slerp"], "solid", "slerp"),
        (noses(euler_q), euler_marks, _style.METHODS["Euler angles"], "dash", "Euler angles"),
    ):
        traces.append(_line(path, colour, f"nose under {name}", 7, dash))
        traces.append(
            {
                "type": "scatter3d",
                "mode": "markers",
                "x": points[:, 0].tolist(),
                "y": points[:, 1].tolist(),
                "z": points[:, 2].tolist(),
                "marker": {
                    "size": 4,
                    "color": colour,
                    "symbol": "circle" if name == "slerp" else "diamond",
                },
                "name": f"{name}, equal steps of t",
                "showlegend": False,
                "hoverinfo": "name",
            }
        )
    # each path named beyond its middle, on the side away from the other path
    middles = [noses(slerp_q)[len(t) // 2], noses(euler_q)[len(t) // 2]]
    apart_ = middles[1] - middles[0]
    apart_ = apart_ / max(float(np.linalg.norm(apart_)), 1e-9)
    for middle, away, (name, colour) in zip(
        middles,
        (-apart_, apart_),
        (("slerp", _style.METHODS["slerp"]), ("Euler angles", _style.METHODS["Euler angles"])),
    ):
        traces.append(label(1.1 * middle + 0.28 * away, name, colour, 15))
    for q, name in ((a, "q₀"), (b, "q₁")):
        traces += body(q, name, scale=0.6, opacity=0.3)  # small: the paths are the subject
        traces.append(label(1.3 * noses(q), name, _style.TEXT, 15))
    alt = (
        "A 3D scene to turn: a faint unit sphere, two paper-dart bodies at the key "
        "orientations q0 and q1, and the path of the nose between them: under slerp "
        "(sky blue, solid) a great-circle arc with equally spaced dots, under linear "
        "interpolation of the Euler angles (purple, dashed) a longer bent path whose dots "
        "bunch and spread."
    )
    data = {
        "t": t,
        "slerp": slerp_q,
        "euler": euler_q,
        "slerp_marks": slerp_marks,
        "euler_marks": euler_marks,
        "slerp_steps": step_angles(slerp_marks),
        "euler_steps": step_angles(euler_marks),
        "apart": np.arccos(np.clip(np.sum(noses(slerp_q) * noses(euler_q), axis=-1), -1, 1)),
    }
    # the camera faces the two paths from outside the sphere, turned halfway to the horizon
    # (z stays up), so that the paths open up in front of the bodies instead of edge-on
    towards = middles[0] + middles[1]
    towards = towards / max(float(np.linalg.norm(towards)), 1e-9)
    level = towards * np.array([1.0, 1.0, 0.0])
    if np.linalg.norm(level) > 1e-6:
        towards = towards + 0.8 * level / np.linalg.norm(level)
    camera = _camera(1.55 * towards / np.linalg.norm(towards))
    return scene(traces, alt, limit=1.4, camera=camera, data=data)
