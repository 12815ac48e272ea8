"""The chapters as plain Jupyter notebooks, converted inside the Sphinx build.

:class:`SphinxBook` answers the converter's questions (:mod:`myst_to_jupyter`) from the build
environment: the number sphinx-proof, sphinx-exercise and ``numfig`` gave each box, figure and
section, the titles, the page each label lives on, and the bibliography. So the notebook numbers
every theorem exactly as the book page does. :func:`export_notebook` writes a chapter's
notebook: a note on how to run it and a guard cell, then the chapter's cells with their Markdown
converted and every code cell unchanged.
"""

from __future__ import annotations

import ast
import sys
import weakref
from pathlib import Path
from typing import Any
from urllib.parse import urljoin

import nbformat
from docutils import nodes
from myst_to_jupyter import Box, Citation, Converter, Link, MystError, convert_notebook, headed
from notebook_bundle import extra_modules

#: The archive the book offers with every notebook (written by notebook_bundle).
BUNDLE = "rotors-notebooks.zip"

#: The doctrees the exports have read, per build environment: every page's export looks up
#: the titles and numbers of the pages it links to, and Sphinx unpickles a page's whole
#: doctree (figures and animations included) on every request. Read-only, and the pages are
#: all read before any is written, so one copy a page serves the whole build.
_DOCTREES: weakref.WeakKeyDictionary[Any, dict[str, Any]] = weakref.WeakKeyDictionary()


class SphinxBook:
    """The numbers, titles and links of the built book, as seen from the page ``pagename``."""

    def __init__(self, app: Any, pagename: str) -> None:
        self.app, self.env, self.pagename = app, app.env, pagename

    # Boxes ---------------------------------------------------------------------------------

    def box(self, directive: str, label: str, title: str) -> Box:
        if not label:
            raise MystError(f"an unlabelled {{{directive}}} has no number the notebook can "
                            "show: give it a :label:")
        if label in getattr(self.env, "sphinx_exercise_registry", {}):
            return self.exercise(label, title)
        if label in getattr(self.env, "proof_list", {}):
            return self.proof(label, title)
        raise MystError(f"the {{{directive}}} label {label!r} is not in the book")

    def proof(self, label: str, title: str | None = None) -> Box:
        """A sphinx-proof box; its title read from its page when not given."""
        entry = self.env.proof_list[label]
        number = "" if entry["nonumber"] else self.number(entry["docname"],
                                                           entry["countertype"], label)
        if title is None:
            title = self.proof_title(entry["docname"], label)
        return Box(entry["realtype"].title(), number, title)

    def exercise(self, label: str, title: str = "") -> Box:
        docname = self.env.sphinx_exercise_registry[label]["docname"]
        return Box("Exercise", self.number(docname, "exercise", label), title)

    def number(self, docname: str, figtype: str, label: str) -> str:
        """``"5.2"``: the number ``numfig`` gave ``label`` on its page."""
        numbers = self.env.toc_fignumbers.get(docname, {}).get(figtype, {})
        if label not in numbers:
            raise MystError(f"{label!r} has no {figtype} number in the book")
        return ".".join(map(str, numbers[label]))

    def proof_title(self, docname: str, label: str) -> str:
        """The title of the box ``label`` as its directive wrote it (math kept as ``$...$``)."""
        prefix, suffix = self.app.config.proof_title_format.split("%t")
        for node in self.doctree(docname).findall(nodes.Element):
            if node.get("label") != label or "realtype" not in node:
                continue
            title = node.get("title", "")
            return title[len(prefix):len(title) - len(suffix)] if title else ""
        return ""

    def doctree(self, docname: str) -> Any:
        cache = _DOCTREES.setdefault(self.env, {})
        if docname not in cache:
            cache[docname] = self.env.get_doctree(docname)
        return cache[docname]

    # References ----------------------------------------------------------------------------

    def reference(self, role: str, target: str) -> Link:
        label = target if role == "prf:ref" else target.lower()
        if role in ("prf:ref", "ref") and label in getattr(self.env, "proof_list", {}):
            entry = self.env.proof_list[label]
            return Link(self.proof(label).heading, self.url(entry["docname"], label))
        if role == "prf:ref":
            raise MystError(f"the {{prf:ref}} target {target!r} is not in the book")
        if role in ("ref", "numref") and label in getattr(self.env, "sphinx_exercise_registry",
                                                           {}):
            docname = self.env.sphinx_exercise_registry[label]["docname"]
            return Link(self.exercise(label).heading, self.url(docname, label))
        if role == "ref":
            return self.section(label)
        if role == "numref":
            return self.numbered(label)
        if role == "doc":
            return self.document(target)
        if role == "eq":
            docname, number = self.env.get_domain("math").data["objects"][target]
            return Link(f"({number})", self.url(docname, f"equation-{target}"))
        if role == "term":
            docname, anchor = self.std("objects").get(("term", label), (None, None))
            if docname is None:
                raise MystError(f"the glossary has no term {target!r}")
            return Link(target, self.url(docname, anchor))
        raise MystError(f"no reference of kind {{{role}}}")

    def std(self, key: str) -> dict:
        return self.env.get_domain("std").data[key]

    def section(self, label: str) -> Link:
        """A labelled section as the book's contents name it: ``3.3. Hamilton’s rules``; a label
        with no title (on a box: ``{ref}`text <label>``` only) links with the label as text."""
        if label not in self.std("labels") and label in self.std("anonlabels"):
            docname, anchor = self.std("anonlabels")[label]
            return Link(label, self.url(docname, anchor))
        if label not in self.std("labels"):
            raise MystError(f"the label {label!r} is not in the book")
        docname, anchor, title = self.std("labels")[label]
        number = self.section_number(docname, anchor)
        suffix = self.app.config.html_secnumber_suffix
        return Link(f"{number}{suffix}{title}" if number else title, self.url(docname, anchor))

    def section_number(self, docname: str, anchor: str) -> str:
        numbers = self.env.toc_secnumbers.get(docname, {})
        for section in self.doctree(docname).findall(nodes.section):
            if anchor not in section["ids"]:
                continue
            top = section.parent is self.doctree(docname)
            key = "" if top else "#" + section["ids"][0]
            return ".".join(map(str, numbers.get(key, ())))
        return ""

    def numbered(self, label: str) -> Link:
        """A figure (table, listing) as ``{numref}`` shows it: ``Fig. 3.1``."""
        if label not in self.std("labels"):
            raise MystError(f"the label {label!r} is not in the book")
        docname, anchor, _ = self.std("labels")[label]
        for figtype, numbers in self.env.toc_fignumbers.get(docname, {}).items():
            if anchor in numbers:
                number = ".".join(map(str, numbers[anchor]))
                text = self.app.config.numfig_format.get(figtype, "%s") % number
                return Link(text, self.url(docname, anchor))
        raise MystError(f"{label!r} has no number in the book")

    def document(self, target: str) -> Link:
        from sphinx.util.docutils import docname_join

        docname = docname_join(self.pagename, target)
        if docname not in self.env.titles:
            raise MystError(f"the book has no page {target!r}")
        number = ".".join(map(str, self.env.toc_secnumbers.get(docname, {}).get("", ())))
        title = self.env.titles[docname].astext()
        suffix = self.app.config.html_secnumber_suffix
        return Link(f"{number}{suffix}{title}" if number else title, self.url(docname, ""))

    def url(self, docname: str, anchor: str) -> str:
        """The book page of ``docname`` at ``anchor``: absolute when the book has a base URL
        (``html_baseurl``), else relative to the page the notebook belongs to."""
        builder = self.app.builder
        base = getattr(self.app.config, "html_baseurl", "")
        if base:
            page = urljoin(base.rstrip("/") + "/", builder.get_target_uri(docname))
        else:
            page = builder.get_relative_uri(self.pagename, docname) or Path(
                builder.get_target_uri(docname)).name
        return f"{page}#{anchor}" if anchor else page

    def file_url(self, name: str) -> str:
        """A file at the top of the built book (the bundle), linked as :meth:`url` links pages."""
        base = getattr(self.app.config, "html_baseurl", "")
        if base:
            return urljoin(base.rstrip("/") + "/", name)
        return "../" * self.pagename.count("/") + name

    # Citations and images ------------------------------------------------------------------

    def citation(self, key: str) -> Citation:
        for cited in self.env.get_domain("cite").citations:
            if cited.key == key:
                docname = cited.bibliography_key.docname
                return Citation(authors(cited.entry), cited.entry.fields.get("year", ""),
                                self.url(docname, cited.citation_id))
        raise MystError(f"the bibliography has no entry {key!r}")

    def image(self, path: str) -> Path:
        source = Path(self.env.doc2path(self.pagename))
        file = (Path(self.env.srcdir) / path.lstrip("/")) if path.startswith("/") else (
            source.parent / path)
        if not file.is_file():
            raise MystError(f"the image {path!r} does not exist")
        return file


def authors(entry: Any) -> str:
    """``Shoemake``, ``Bernardes and Viollet``, ``Trawny et al.``; the ``key`` field (or the
    title) of an entry without authors."""
    from pybtex.richtext import Text

    people = entry.persons.get("author") or entry.persons.get("editor") or []
    names = [Text.from_latex(" ".join(p.prelast_names + p.last_names)).render_as("text")
             for p in people]
    if not names:
        return entry.fields.get("key") or Text.from_latex(entry.fields.get("title", "")).render_as(
            "text")
    if len(names) > 2:
        return f"{names[0]} et al."
    return " and ".join(names)


# The notebook ----------------------------------------------------------------------------------

def imported_modules(notebook: Any) -> list[str]:
    """The third-party top-level modules the code cells import (no standard library), in order."""
    found: list[str] = []
    for cell in notebook.cells:
        if cell.cell_type != "code":
            continue
        code = "\n".join(line for line in cell.source.split("\n")
                         if not line.lstrip().startswith(("%", "!")))
        for node in ast.walk(ast.parse(code)):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import) else
                     [node.module] if isinstance(node, ast.ImportFrom) and node.module
                     and not node.level else [])
            for name in names:
                top = name.split(".")[0]
                if top not in sys.stdlib_module_names and top not in found:
                    found.append(top)
    return found


def install_line(wheel: str) -> str:
    """The one command that installs what every notebook of the bundle needs."""
    return f'python -m pip install -r requirements.txt "./{wheel}[book]"'


def how_to_run(wheel: str, page: str, bundle: str) -> str:
    """The note that opens every exported notebook."""
    return "\n".join([
        "> **How to run this notebook.** It needs Python 3.11 or later and the package "
        "`rotors` with its extras for the proofs and the figures, `rotors[book]` (SymPy and "
        "mpmath check the identities, Matplotlib and Pillow draw the figures). `rotors` comes "
        f"as a wheel in the book's archive [`{BUNDLE}`]({bundle}), beside every chapter's "
        "notebook and a `requirements.txt` of the exact versions the book was built with. "
        "Unpack it and, in its folder (in a fresh virtual environment: its `README.md` says "
        "how), run",
        ">",
        f"> `{install_line(wheel)}`",
        ">",
        "> Theorems, exercises and figures carry the numbers they have in the book, and each "
        "reference links to its target's page and anchor in the book"
        + (f" ([this chapter]({page}))." if "://" in page else
           f", relative to this chapter's page of the built book (`{page}`)."),
    ])


def guard(wheel: str, modules: list[str]) -> str:
    """The first code cell: an ImportError that says the install line when a module is missing."""
    names = ", ".join(f'"{name}"' for name in modules)
    return "\n".join([
        "# Added to the download: what to install when a package is missing (see the note).",
        "import importlib.util",
        "",
        f"INSTALL = {install_line(wheel)!r}",
        f"missing = [name for name in ({names},) if importlib.util.find_spec(name) is None]",
        "if missing:",
        "    raise ImportError(f\"this notebook needs {', '.join(missing)}; in the folder of "
        f"{BUNDLE}, run: {{INSTALL}}\")",
    ])


def figure_caption(book: SphinxBook) -> Any:
    """The converter's ``extra``: below a code cell that draws a captioned figure, a Markdown
    cell with its number and caption (``**Fig. 3.1.** ...``), as the book shows it."""

    def caption_cells(cell: Any, converter: Converter) -> list[Any]:
        figure = cell.get("metadata", {}).get("mystnb", {}).get("figure", {})
        if not figure.get("caption"):
            return []
        caption = converter.markdown(str(figure["caption"]).strip())
        number = book.reference("numref", figure["name"]).text if figure.get("name") else ""
        return [nbformat.v4.new_markdown_cell(headed(number, caption) if number else caption)]

    return caption_cells


def export_notebook(app: Any, pagename: str, wheel: str) -> str:
    """The chapter ``pagename`` as ``.ipynb`` text in plain Jupyter Markdown, without outputs.

    Cell ids are numbered (``cell-0``, ``cell-1``, ...), so the same chapter always gives the
    same bytes.
    """
    import jupytext

    source = Path(app.env.doc2path(pagename))
    notebook = jupytext.read(source)
    book = SphinxBook(app, pagename)
    converted = convert_notebook(notebook, book, extra=figure_caption(book))
    page = book.url(pagename, "")
    if "://" not in page:  # no web address: the page as the built book names it
        page = app.builder.get_target_uri(pagename)
    note = how_to_run(wheel, page, book.file_url(BUNDLE))
    needed = imported_modules(notebook)
    needed += [name for name in extra_modules(Path(app.srcdir)) if name not in needed]
    converted.cells[:0] = [nbformat.v4.new_markdown_cell(note),
                           nbformat.v4.new_code_cell(guard(wheel, needed))]
    for number, cell in enumerate(converted.cells):
        cell["id"] = f"cell-{number}"
    return jupytext.writes(converted, fmt="ipynb")
