"""Local Sphinx extension of the Rotors book (registered in ``_config.yml``), and the notebook export.

Two repairs of what Jupyter Book 1 writes into every page:

1. Every inline script is written once. Sphinx 7.4 hands an inline script registered after the
   HTML builder started (``app.add_js_file(None, body=...)``) to the builder at once with the file
   name ``None``, and ``StandaloneHTMLBuilder.prepare_writing`` adds every registered asset again
   with the file name ``''``; the two compare unequal, so the page gets the script twice.
   Jupyter Book 1 always loads sphinx-thebe, whose ``init_thebe_core`` (``env-before-read-docs``)
   registers ``const THEBE_JS_URL = ...``: written twice, it threw "Identifier 'THEBE_JS_URL' has
   already been declared" on every page; sphinx-togglebutton's selector script was doubled too.
   After the sources are read (``env-updated``: every extension has registered its assets, and
   ``prepare_writing`` has not run) the builder's inline scripts get the file name ``''``, so the
   second registration is recognised as the same asset. Each script is still written, once.

2. Each chapter offers its notebook in the download menu, beside the Markdown source, and the
   archive of every notebook with the package (``rotors-notebooks.zip``). sphinx-book-theme
   lists an ``.ipynb`` only when the page context names one (``ipynb_source``), and it sets that
   only when a launch service (Binder, JupyterHub, Colab, thebe) is configured; this book is
   offline and has none. So, for every page that is a notebook, the chapter is exported
   (:func:`notebook_export.export_notebook`: its MyST converted to plain Jupyter Markdown with
   the numbers of this build, a note and a guard cell on top, the code cells as they are) into
   ``_sources/<page>.ipynb`` and named in the context before the theme builds its buttons
   (priority 500 < 501); the archive joins the menu after (502). When the build has written
   every page, the archive is written at the top of the book (:mod:`notebook_bundle`), and
   ``make notebooks`` copies the built notebooks: one converter, one set of files.

3. The single-page build (``make pdf``) renders theorem boxes. Sphinx looks a node's HTML
   visitor up under the builder's name and falls back to its format (``html``) only when no
   extension registered a visitor for that name at all; sphinx-exercise registers ``singlehtml``
   visitors, so sphinx-proof's ``html``-only visitors were not found ("unknown node type:
   theorem_node"). For the single-page builder every ``html`` visitor that has no
   ``singlehtml`` counterpart is registered under ``singlehtml`` too.

4. The 3D scenes (:mod:`rotors.book.scenes`) are drawn by plotly.js, which is not written into
   each scene: :func:`rotors.book.scenes.library_file` (plotly.js's 3D bundle, pinned in
   ``package.json`` and installed by ``make venv``; MIT licence) is copied into the book's
   ``_static`` folder when the build starts, and a page loads it only when its body holds a
   scene (``class="rotors-scene"``): once per page, from the book itself, never from the
   network.

5. The landing page's picture is drawn by the package when the build starts:
   :func:`rotors.book.plotting.cover_picture` is written to ``_static/generated/cover.svg``
   (not kept in git), which ``intro.md`` shows.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from myst_to_jupyter import MystError
from notebook_bundle import build_wheel, bundle_requirements, write_bundle
from notebook_export import BUNDLE, export_notebook, imported_modules, install_line
from sphinx.util import logging

logger = logging.getLogger(__name__)


def unify_inline_scripts(app: Any, env: Any) -> None:
    assets = getattr(app.builder, "_js_files", None)
    if assets is None:  # a builder that writes no HTML
        return
    unique: list[Any] = []
    for asset in assets:
        if asset.filename is None:
            asset = type(asset)("", priority=asset.priority, **asset.attributes)
        if asset not in unique:
            unique.append(asset)
    assets[:] = unique


def notebook_pages(app: Any) -> list[str]:
    """The pages that are notebooks: MyST files whose front matter names a kernel."""
    return sorted(name for name in app.env.found_docs
                  if "kernelspec" in app.env.metadata.get(name, {})
                  and Path(app.env.doc2path(name)).suffix == ".md")


def prepare_wheel(app: Any) -> None:
    """Start building (or finding, when the package has not changed) the wheel the notebooks
    install, in a thread: ``pip wheel`` takes a few seconds, which it now spends while the
    kernels execute the chapters, not before they start (``wheel_of`` waits for it).

    A book without the package beside it (a test's one-page book) offers no notebooks."""
    import concurrent.futures

    app.rotors_wheel = None
    if app.builder.name == "html" and Path(app.srcdir, "pyproject.toml").is_file():
        pool = concurrent.futures.ThreadPoolExecutor(max_workers=1)
        app.rotors_wheel = pool.submit(build_wheel, Path(app.srcdir))
        pool.shutdown(wait=False)


def wheel_of(app: Any) -> Path:
    """The wheel ``prepare_wheel`` built (its error, if the build failed)."""
    return app.rotors_wheel.result()


def offer_notebook(app: Any, pagename: str, templatename: str, context: dict, doctree: Any) -> None:
    if doctree is None or app.builder.name != "html" or app.rotors_wheel is None:
        return
    if pagename not in notebook_pages(app):
        return
    target = Path(app.outdir, "_sources", pagename + ".ipynb")
    try:
        text = export_notebook(app, pagename, wheel_of(app).name)
    except MystError as error:
        logger.warning(f"the exported notebook: {error}", location=pagename)
        target.unlink(missing_ok=True)  # no stale download, in the menu or the archive
        return
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_text(text, encoding="utf-8")
    context["ipynb_source"] = pagename + ".ipynb"


def offer_bundle(app: Any, pagename: str, templatename: str, context: dict, doctree: Any) -> None:
    """Add the archive of every notebook to the page's download menu (after the theme)."""
    if app.builder.name != "html" or app.rotors_wheel is None:
        return
    for group in context.get("header_buttons", []):
        if group.get("label") == "download-buttons":
            group["buttons"].insert(-1, {
                "type": "link", "url": context["pathto"](BUNDLE, 1), "text": ".zip",
                "icon": "fas fa-file-archive", "label": "download-bundle-button",
                "tooltip": "Download every chapter's notebook with the package",
            })


def write_notebook_bundle(app: Any, exception: Exception | None) -> None:
    """Write ``rotors-notebooks.zip`` once every page (and so every notebook) is written."""
    if exception is not None or app.builder.name != "html" or app.rotors_wheel is None:
        return
    import nbformat

    # every notebook page's export (one that failed has warned, and left no file)
    notebooks = [path for name in notebook_pages(app)
                 if (path := Path(app.outdir, "_sources", name + ".ipynb")).is_file()]
    modules: list[str] = []
    for path in notebooks:
        modules += imported_modules(nbformat.read(str(path), as_version=4))
    requirements = bundle_requirements(Path(app.srcdir), sorted(set(modules)))
    write_bundle(Path(app.outdir, BUNDLE), notebooks, wheel_of(app), requirements,
                 install_line(wheel_of(app).name))


def share_html_visitors(app: Any) -> None:
    if app.builder.name != "singlehtml":
        return
    handlers = app.registry.translation_handlers
    single = handlers.setdefault("singlehtml", {})
    for node, visitors in handlers.get("html", {}).items():
        single.setdefault(node, visitors)


def copy_scene_library(app: Any) -> None:
    """Put plotly.js among the book's static files (for the pages with a scene)."""
    from rotors.book import scenes

    if app.builder.format != "html":
        return
    folder = Path(app.doctreedir) / "rotors-static"
    folder.mkdir(parents=True, exist_ok=True)
    target = folder / scenes.LIBRARY
    source = scenes.library_file(Path(app.srcdir))
    if not target.exists() or target.stat().st_size != source.stat().st_size:
        target.write_bytes(source.read_bytes())
    if str(folder) not in app.config.html_static_path:
        app.config.html_static_path.append(str(folder))


def load_scene_library(app: Any, pagename: str, templatename: str, context: dict,
                       doctree: Any) -> None:
    """Load plotly.js on a page whose body shows a 3D scene, and on no other."""
    from rotors.book import scenes

    if 'class="rotors-scene"' in context.get("body", ""):
        app.add_js_file(scenes.LIBRARY)


COVER = Path("_static") / "generated" / "cover.svg"


def draw_cover(app: Any) -> None:
    """Draw the landing page's picture with the package, before the sources are read."""
    from rotors.book import plotting

    target = Path(app.srcdir) / COVER
    target.parent.mkdir(parents=True, exist_ok=True)
    figure = plotting.cover_picture()
    # no bbox_inches="tight": the picture is cropped to what it draws already, and matplotlib's
    # tight box of a 3D panel is its square, which would cut the picture's sides off
    figure.savefig(target, format="svg", metadata={"Date": None})


def setup(app: Any) -> dict[str, Any]:
    app.connect("builder-inited", draw_cover)
    app.connect("builder-inited", share_html_visitors)
    app.connect("builder-inited", prepare_wheel)
    app.connect("builder-inited", copy_scene_library)
    app.connect("html-page-context", load_scene_library)
    app.connect("env-updated", unify_inline_scripts)
    app.connect("html-page-context", offer_notebook, priority=500)
    app.connect("html-page-context", offer_bundle, priority=502)
    app.connect("build-finished", write_notebook_bundle)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

