"""The chapters as notebooks: offered for download in the book, and in one archive with the package.

The book build exports each chapter (``_ext/notebook_export.py``) with its MyST converted to plain
Jupyter Markdown (``_ext/myst_to_jupyter.py``); the downloads are checked on the built book
(``book`` fixture): no raw MyST, every theorem, exercise and solution numbered as the page shows
it, the chapter's code cells unchanged. The archive ``rotors-notebooks.zip`` is checked for its
contents, and its notebooks are run once, from the unpacked archive in a fresh kernel (marked
``notebooks``: slow); ``make bundle-check`` runs them in a fresh virtual environment too.
"""

from __future__ import annotations

import base64
import json
import os
import re
import subprocess
import sys
import zipfile
from html.parser import HTMLParser
from pathlib import Path

import nbformat
import pytest

from ..conftest import ROOT, toc_files

sys.path.insert(0, str(ROOT / "_ext"))
import myst_to_jupyter as m2j  # noqa: E402  (book tooling, not a package)

BUNDLE = "rotors-notebooks.zip"
#: Raw MyST in a notebook's Markdown: a directive fence, a role, a target line.
RAW_MYST = {
    "directive": re.compile(r"^ {0,3}(`{3,}|:{3,})\{[^}]*\}", re.M),
    "role": re.compile(r"\{[A-Za-z][\w:+-]*\}`"),
    "label": re.compile(r"^\([^)\s]+\)=\s*$", re.M),
}


def is_notebook(name: str) -> bool:
    """A page written as a notebook: its front matter names a kernel."""
    text = (ROOT / f"{name}.md").read_text(encoding="utf-8")
    return text.startswith("---\n") and "kernelspec:" in text.split("\n---\n", 1)[0]


NOTEBOOKS = [name for name in toc_files() if name.startswith("chapters/") and is_notebook(name)]


class DownloadLinks(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs):
        href = dict(attrs).get("href") or ""
        if tag == "a" and ("_sources/" in href or href.endswith(".zip")):
            self.links.append(href)


def raw_myst(notebook) -> dict[str, list[str]]:
    """The raw MyST left in a notebook's Markdown cells (code fences and code spans excluded)."""
    text = "\n\n".join(cell.source for cell in notebook.cells if cell.cell_type == "markdown")
    text = re.sub(r"^ {0,3}(`{3,}|~{3,})(?![`~{])[^\n]*\n.*?^ {0,3}\1[ \t]*$", "", text,
                  flags=re.M | re.S)
    text = re.sub(r"(?<![}`])(`+)(?!`).+?(?<!`)\1(?!`)", "", text, flags=re.S)
    return {kind: pattern.findall(text) for kind, pattern in RAW_MYST.items()
            if pattern.findall(text)}


def code_of(notebook) -> list[str]:
    return [cell.source for cell in notebook.cells if cell.cell_type == "code"]


def markdown_of(notebook) -> str:
    return "\n\n".join(cell.source for cell in notebook.cells if cell.cell_type == "markdown")


def chapter_code(path) -> list[str]:
    """The code cells of a MyST chapter, read directly from its fences."""
    text = path.read_text(encoding="utf-8")
    cells = re.findall(r"^```\{code-cell\}[^\n]*\n(.*?)^```", text, flags=re.M | re.S)
    return [re.sub(r"\A(---\n.*?\n---\n|(:[\w-]+:[^\n]*\n)+)", "", c, flags=re.S).strip("\n")
            for c in cells]


def offered(book, name: str):
    """The notebook the page ``name`` offers in its download menu."""
    page = book.html / f"{name}.html"
    parser = DownloadLinks()
    parser.feed(page.read_text(encoding="utf-8"))
    link = next(link for link in parser.links if link.endswith(".ipynb"))
    return nbformat.read((page.parent / link).resolve(), as_version=4)


def normal(text: str) -> str:
    """Text as the page and the notebook both spell it: ``$`` math, straight quotes, one space."""
    text = text.replace("\\(", "$").replace("\\)", "$").replace("\u2019", "'")
    return " ".join(text.split())


class Boxes(HTMLParser):
    """The heading of every sphinx-proof and sphinx-exercise box of a page, by its id."""

    def __init__(self) -> None:
        super().__init__()
        self.titles: dict[str, str] = {}
        self.box = ""
        self.depth = 0
        self.title: list[str] | None = None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        classes = (attrs.get("class") or "").split()
        if tag == "div" and "admonition" in classes and attrs.get("id"):
            self.box = attrs["id"]
        if tag == "p" and "admonition-title" in classes and self.box:
            self.title = []
        elif self.title is not None:
            self.depth += 1

    def handle_endtag(self, tag):
        if self.title is None:
            return
        if self.depth:
            self.depth -= 1
            return
        self.titles[self.box] = " ".join("".join(self.title).split())
        self.title, self.box = None, ""

    def handle_data(self, data):
        if self.title is not None:
            self.title.append(data)


def directives(path: Path) -> list[tuple[str, str]]:
    """(name, label or target) of every directive of a chapter with a label or an argument."""
    text = path.read_text(encoding="utf-8")
    found = []
    for match in re.finditer(r"^(`{3,}|:{3,})\{([\w:-]+)\}[ \t]*(.*)\n((?::[\w-]+:.*\n)*)",
                             text, flags=re.M):
        label = re.search(r"^:label:\s*(\S+)", match.group(4), flags=re.M)
        found.append((match.group(2), label.group(1) if label else match.group(3).strip()))
    return found


@pytest.mark.book
@pytest.mark.parametrize("name", NOTEBOOKS)
def test_each_chapter_offers_its_notebook_and_the_archive(book, name):
    page = book.html / f"{name}.html"
    parser = DownloadLinks()
    parser.feed(page.read_text(encoding="utf-8"))
    suffixes = {link.rsplit(".", 1)[-1] for link in parser.links}
    assert {"md", "ipynb", "zip"} <= suffixes, parser.links
    archive = next(link for link in parser.links if link.endswith(".zip"))
    assert (page.parent / archive).resolve() == (book.html / BUNDLE).resolve()
    notebook = offered(book, name)
    nbformat.validate(notebook)
    assert notebook.metadata["kernelspec"]["name"] == "python3"
    assert all(cell.get("outputs", []) == [] for cell in notebook.cells)


@pytest.mark.book
def test_the_preface_offers_the_archive(book):
    parser = DownloadLinks()
    parser.feed((book.html / "intro.html").read_text(encoding="utf-8"))
    archives = [link for link in parser.links if link.endswith(".zip")]
    assert archives and all((book.html / link).resolve() == (book.html / BUNDLE).resolve()
                            for link in archives), parser.links
    assert (book.html / BUNDLE).is_file()


@pytest.mark.book
@pytest.mark.parametrize("name", NOTEBOOKS)
def test_the_notebook_keeps_the_chapters_code_cells_after_a_guard(book, name):
    code = code_of(offered(book, name))
    assert code[1:] == chapter_code(ROOT / f"{name}.md")
    assert "raise ImportError" in code[0] and "find_spec" in code[0]


@pytest.mark.book
@pytest.mark.parametrize("name", NOTEBOOKS)
def test_no_raw_myst_is_left_in_the_notebook(book, name):
    assert raw_myst(offered(book, name)) == {}


@pytest.mark.book
@pytest.mark.parametrize("name", NOTEBOOKS)
def test_every_box_is_in_the_notebook_numbered_as_on_the_page(book, name):
    """Each labelled theorem (any prf directive) and exercise, with the number and title of
    the page; each solution after its exercise; as many proofs as the chapter has."""
    boxes = Boxes()
    boxes.feed((book.html / f"{name}.html").read_text(encoding="utf-8"))
    markdown = normal(markdown_of(offered(book, name)))
    found = directives(ROOT / f"{name}.md")
    for directive, label in found:
        if directive == "exercise" or (directive.startswith("prf:") and directive != "prf:proof"):
            heading = normal(boxes.titles[label])
            assert f"**{heading}.**" in markdown, (label, heading)
        if directive in ("solution", "solution-start"):
            exercise = normal(boxes.titles[label])
            solution = markdown.find(f"**Solution to {exercise}.**")
            assert solution > markdown.find(f"**{exercise}.**") >= 0, label
    proofs = sum(directive == "prf:proof" for directive, _ in found)
    assert markdown.count("*Proof.*") == proofs
    assert markdown.count("∎") >= proofs


@pytest.mark.book
@pytest.mark.parametrize("name", NOTEBOOKS)
def test_references_and_citations_link_to_the_book(book, name):
    """Every link in the notebook opens an existing page of the built book, at an existing id."""
    page = book.html / f"{name}.html"
    links = re.findall(r"\]\(([^)\s]+)\)", markdown_of(offered(book, name)))
    assert links
    for link in links:
        file, _, anchor = link.partition("#")
        target = (page.parent / file).resolve()
        assert target.is_file(), link
        if anchor:
            assert f'id="{anchor}"' in target.read_text(encoding="utf-8"), link


@pytest.mark.book
def test_citations_are_author_and_year(book):
    markdown = markdown_of(offered(book, "chapters/08_interpolation"))
    assert "[Shoemake (1985)](bibliography.html#" in markdown


@pytest.fixture(scope="session")
def unpacked(book, tmp_path_factory) -> Path:
    """The book's archive unpacked once, in a temporary folder outside the repository."""
    folder = tmp_path_factory.mktemp("bundle")
    with zipfile.ZipFile(book.html / BUNDLE) as archive:
        archive.extractall(folder)
    return folder / "rotors-notebooks"


@pytest.mark.book
def test_the_archive_holds_the_notebooks_the_wheel_the_pins_and_a_readme(book, unpacked):
    folder = unpacked
    for name in NOTEBOOKS:
        download = book.html / "_sources" / f"{name}.ipynb"
        assert (folder / download.name).read_bytes() == download.read_bytes(), name
    assert len(list(folder.glob("*.ipynb"))) == len(NOTEBOOKS)
    (wheel,) = folder.glob("rotors-*-py3-none-any.whl")
    with zipfile.ZipFile(wheel) as archive:
        names = set(archive.namelist())
        metadata = next(archive.read(n).decode() for n in names if n.endswith("/METADATA"))
    for module in ("rotors/__init__.py", "rotors/quaternion/__init__.py",
                   "rotors/symbolic/__init__.py", "rotors/book/plotting.py"):
        assert module in names
    assert "Provides-Extra: book" in metadata
    repository = set((ROOT / "requirements.txt").read_text().splitlines())
    pinned = (folder / "requirements.txt").read_text().splitlines()
    assert set(pinned) <= repository
    for needed in ("numpy", "sympy", "mpmath", "matplotlib", "pillow", "scipy", "jupyterlab",
                   "ipykernel", "nbconvert"):
        assert any(line.lower().startswith(f"{needed}==") for line in pinned), needed
    readme = (folder / "README.md").read_text()
    install = f'python -m pip install -r requirements.txt "./{wheel.name}[book]"'
    assert f"python3 -m venv .venv\n.venv/bin/{install}\n" in readme
    for path in folder.glob("*.ipynb"):
        notebook = nbformat.read(path, as_version=4)
        assert install in notebook.cells[0].source and install in notebook.cells[1].source
        for cell in notebook.cells:
            for image in re.findall(r"!\[[^\]]*\]\(([^)]+)\)", cell.source):
                name = image.removeprefix("attachment:")
                assert image.startswith("attachment:") and name in cell.get("attachments", {})


def test_the_guard_cell_names_the_install_line_when_rotors_is_missing(tmp_path):
    """Run where nothing is installed (``python -I -S``: no site-packages, so no rotors)."""
    from notebook_export import guard

    code = guard("rotors-0.1.0-py3-none-any.whl", ["numpy", "rotors"])
    proc = subprocess.run([sys.executable, "-I", "-S", "-c", code], cwd=tmp_path,
                          capture_output=True, text=True)
    assert proc.returncode == 1
    assert "ImportError: this notebook needs numpy, rotors" in proc.stderr
    assert 'pip install -r requirements.txt "./rotors-0.1.0-py3-none-any.whl[book]"' in proc.stderr
    assert "ModuleNotFoundError" not in proc.stderr
    ok = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr


def test_the_archive_pins_what_the_extras_asked_for_need_too():
    """jupyter-events needs ``jsonschema[format-nongpl]``: that extra's packages are pinned (a
    fresh venv installed eight of them unpinned before); the repository's tools are not."""
    from notebook_bundle import bundle_requirements

    names = {line.split("==")[0].lower() for line in bundle_requirements(ROOT, ["numpy"])}
    assert {"fqdn", "isoduration", "uri-template", "webcolors", "jupyterlab"} <= names
    assert not names & {"rotors", "pytest", "jupyter-book", "mutmut", "hypothesis"}


@pytest.mark.book
@pytest.mark.parametrize("name", NOTEBOOKS)
def test_the_first_code_cell_says_the_install_line_when_rotors_is_missing(book, name, tmp_path):
    """The downloaded notebook's own first code cell, run where no package is installed
    (``python -I -S``: no site-packages, no PYTHONPATH, so no rotors), stops with the install
    line of its first Markdown cell, and runs quietly where everything is installed."""
    notebook = offered(book, name)
    install = re.search(r"^> `(python -m pip install [^`]+)`$", notebook.cells[0].source,
                        flags=re.M).group(1)
    code = notebook.cells[1].source
    proc = subprocess.run([sys.executable, "-I", "-S", "-c", code], cwd=tmp_path,
                          capture_output=True, text=True)
    assert proc.returncode == 1
    last = proc.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: this notebook needs ") and "rotors" in last, last
    assert last.endswith(f"run: {install}"), last
    assert "ModuleNotFoundError" not in proc.stderr
    ok = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True,
                        text=True)
    assert (ok.returncode, ok.stdout, ok.stderr) == (0, "", "")


@pytest.mark.book
@pytest.mark.notebooks
@pytest.mark.parametrize("name", NOTEBOOKS)
def test_the_notebook_runs_from_the_unpacked_archive(executions, name):
    """The archive's notebook executes top to bottom in a fresh kernel, from the unpacked
    folder outside the repository, with the installed package (no path tricks): the one
    execution of the exported notebooks in ``make test``, shared with the proof recorder
    (fixture ``executions``, ``tests/executions.py``)."""
    unpacked = Path(executions["unpacked"])
    run = executions["chapters"][Path(name).name]
    assert run["failure"] is None, f"{name} failed to execute:\n{run['failure']}"
    assert not Path(run["rotors"]).is_relative_to(unpacked)  # installed, not the cwd's
    assert run["errors"] == [], f"{name}: {json.dumps(run['errors'])[:2000]}"
    assert len(executions["chapters"]) == len(NOTEBOOKS)


# The converter on a synthetic page ---------------------------------------------------------------

PNG = base64.b64decode("iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNk+M9QDwADhgG"
                       "AWjR9awAAAABJRU5ErkJggg==")


class FakeBook:
    """A book of one page, ``chapters/05_sandwich``, with one theorem, one exercise, one figure."""

    def __init__(self, image: Path) -> None:
        self.image_file = image

    def box(self, directive, label, title):
        if label == "thm-sandwich":
            return m2j.Box("Theorem", "5.2", title)
        if label == "ex-sandwich":
            return m2j.Box("Exercise", "5.1", title)
        raise m2j.MystError(label)

    def reference(self, role, target):
        known = {"thm-sandwich": "Theorem 5.2 (The sandwich)", "fig-turn": "Fig. 5.1",
                 "sec-half": "5.3. The half angle"}
        if target not in known:
            raise m2j.MystError(target)
        return m2j.Link(known[target], f"05_sandwich.html#{target}")

    def citation(self, key):
        return m2j.Citation("Shoemake", "1985", "bibliography.html#id3")

    def image(self, path):
        return self.image_file


SNIPPET = """(sec-half)=
## The half angle

% a MyST comment
By {prf:ref}`thm-sandwich` and {ref}`the section <sec-half>` ({cite}`shoemake1985`,
{cite:p}`shoemake1985`), see {numref}`fig-turn` and `{not-a-role}` in code.

```{prf:theorem} The sandwich
:label: thm-sandwich

$q v q^*$ rotates $v$ by $2\\theta$; {math}`|q| = 1`.
```

```{prf:proof}
Expand the product.

$$
q v q^* = v'
$$
```

````{exercise}
:label: ex-sandwich

Compute it.

```python
x = 1  # {ref}`inside a code block stays`
```
````

```{solution-start} ex-sandwich
:class: dropdown
```

Use {prf:ref}`thm-sandwich`.

```{solution-end}
```

:::{note}
Mind the order.
:::

```{figure} turn.png
:name: fig-turn
:alt: A turn

The turn.
```
"""


def test_the_converter_writes_plain_markdown_numbered_as_the_book(tmp_path):
    (tmp_path / "turn.png").write_bytes(PNG)
    converter = m2j.Converter(FakeBook(tmp_path / "turn.png"))
    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell(SNIPPET)])
    assert set(raw_myst(notebook)) == {"directive", "role", "label"}  # the check sees raw MyST
    text = converter.markdown(SNIPPET)
    assert raw_myst(nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell(text)])) == {}
    assert text.startswith("## The half angle\n\nBy [Theorem 5.2 (The sandwich)]"
                           "(05_sandwich.html#thm-sandwich) and [the section]"
                           "(05_sandwich.html#sec-half) ([Shoemake (1985)](bibliography.html#id3),")
    assert "([Shoemake 1985](bibliography.html#id3))" in text
    assert "see [Fig. 5.1](05_sandwich.html#fig-turn) and `{not-a-role}` in code" in text
    assert "**Theorem 5.2 (The sandwich).** $q v q^*$ rotates $v$ by $2\\theta$; $|q| = 1$." in text
    assert "*Proof.* Expand the product.\n\n$$\nq v q^* = v'\n$$\n\n∎" in text
    assert "**Exercise 5.1.** Compute it.\n\n```python\nx = 1  # {ref}`inside a code block stays`"\
           in text
    assert "**Solution to Exercise 5.1.**\n\nUse [Theorem 5.2 (The sandwich)]" in text
    assert "> **Note.** Mind the order." in text
    assert "![A turn](attachment:turn.png)\n\n**Fig. 5.1.** The turn." in text
    assert converter.attachments == {"turn.png": {"image/png": base64.b64encode(PNG).decode()}}
    assert "%" not in text and "(sec-half)=" not in text


@pytest.mark.parametrize("snippet", ["```{glossary}\nterm\n```", "A {kbdx}`role`.",
                                     "```{prf:theorem} Unlabelled\ntext\n```",
                                     "```{prf:theorem} Open\n:label: thm-sandwich\n"])
def test_the_converter_refuses_what_it_cannot_convert(tmp_path, snippet):
    with pytest.raises(m2j.MystError):
        m2j.Converter(FakeBook(tmp_path / "x.png")).markdown(snippet)


def test_a_notebook_without_markdown_left_loses_the_empty_cell(tmp_path):
    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("(sec-half)="),
                                               nbformat.v4.new_code_cell("x = 1")])
    converted = m2j.convert_notebook(notebook, FakeBook(tmp_path / "x.png"))
    assert [cell.cell_type for cell in converted.cells] == ["code"]
    assert notebook.cells[0].source == "(sec-half)="  # the input is not modified


@pytest.mark.notebooks  # JupyterLab's environment, not the package: left out of `make quick`
def test_jupyterlab_has_the_myst_renderer_enabled():
    """``make lab``: jupyterlab-myst is installed, at the pinned version, and enabled.

    ``jupyter labextension list`` marks it ``X`` (its package.json asks for @jupyter/ydoc 3,
    JupyterLab 4.6 ships 4), but its bundle does not share that package, and JupyterLab loads
    it: the next test sees it render a chapter's theorem."""
    jupyter = Path(sys.executable).with_name("jupyter")
    listing = subprocess.run([str(jupyter), "labextension", "list"], capture_output=True,
                             text=True, check=True)
    text = re.sub(r"\x1b\[[0-9;]*m", "", listing.stdout + listing.stderr)
    pinned = re.search(r"^jupyterlab[-_]myst==([\d.]+)$", (ROOT / "requirements.txt").read_text(),
                       flags=re.M)
    assert pinned, "requirements.txt pins jupyterlab-myst"
    assert re.search(rf"jupyterlab-myst v{re.escape(pinned.group(1))} enabled", text), text


def free_port() -> int:
    import socket

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


@pytest.mark.browser
def test_jupyterlab_renders_a_chapters_theorem_boxes_and_references(tmp_path):
    """A chapter opened in JupyterLab as a notebook (jupytext's conversion, what *Open With →
    Jupytext Notebook* shows) renders its first theorem as a box headed "Theorem N (title)"
    and its {prf:ref} as a link, not as raw MyST."""
    import socket
    import time

    import jupytext

    from .test_browser import ARGS, CHROMIUM, require_browser

    require_browser()
    from playwright.sync_api import sync_playwright

    chapter = ROOT / "chapters" / "05_sandwich.md"
    title = re.search(r"^```\{prf:theorem\} (.+)$", chapter.read_text(encoding="utf-8"),
                      flags=re.M).group(1)
    notebook = jupytext.read(chapter)
    notebook.cells = [cell for cell in notebook.cells if cell.cell_type == "markdown"]
    nbformat.write(notebook, tmp_path / "chapter.ipynb")
    port, home = free_port(), tmp_path / "home"
    env = {key: value for key, value in os.environ.items() if not key.startswith("JUPYTER")}
    env |= {"HOME": str(home), "JUPYTER_CONFIG_DIR": str(home / "config"),
            "JUPYTER_RUNTIME_DIR": str(home / "runtime")}
    # every cell rendered at once (by default JupyterLab renders the cells near the viewport)
    settings = home / "config" / "lab" / "user-settings" / "@jupyterlab" / "notebook-extension"
    settings.mkdir(parents=True)
    (settings / "tracker.jupyterlab-settings").write_text('{"windowingMode": "none"}')
    lab = subprocess.Popen(
        [str(Path(sys.executable).with_name("jupyter")), "lab", "--no-browser", "--allow-root",
         f"--port={port}", "--ServerApp.ip=127.0.0.1", "--IdentityProvider.token=",
         f"--ServerApp.root_dir={tmp_path}", "--LabApp.news_url=",
         "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate"],
        env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(240):
            try:
                socket.create_connection(("127.0.0.1", port), timeout=1).close()
                break
            except OSError:
                time.sleep(0.5)
        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=CHROMIUM, args=ARGS)
            page = browser.new_page()
            page.goto(f"http://127.0.0.1:{port}/lab/tree/chapter.ipynb")
            page.wait_for_selector(".jp-MarkdownCell .myst", timeout=120_000)
            heading = page.get_by_text(re.compile(rf"^Theorem \d+ \({re.escape(title)}\)"))
            heading.first.wait_for(timeout=60_000)
            text = page.inner_text(".jp-Notebook")
            browser.close()
    finally:
        lab.terminate()
        lab.wait(30)
    assert "{prf:" not in text and "```" not in text
