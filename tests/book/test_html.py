"""Build the book once (fixture `book`) and inspect the HTML."""

from __future__ import annotations

import functools
import re
import shutil
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import pytest

from ..conftest import ROOT, chapter_sources, toc_files

pytestmark = pytest.mark.book


class Resources(HTMLParser):
    """Collect what a page loads (scripts, stylesheets, images, frames) and its element ids."""

    def __init__(self) -> None:
        super().__init__()
        self.loads: list[str] = []
        self.ids: set[str] = set()
        self.classes: list[str] = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if "class" in a and a["class"]:
            self.classes.extend(a["class"].split())
        if tag in ("script", "img", "iframe", "source", "audio", "video", "embed") and a.get("src"):
            self.loads.append(a["src"])
        if tag == "link" and a.get("href") and set((a.get("rel") or "").split()) & {
            "stylesheet", "preload", "modulepreload", "icon", "prefetch", "manifest"
        }:
            self.loads.append(a["href"])


VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source", "track", "wbr"}


class Figures(HTMLParser):
    """Each <figure id=...> of a page: the images inside it (src, alt) and its caption text."""

    def __init__(self) -> None:
        super().__init__()
        self.figures: dict[str, dict] = {}
        self._open: list[tuple[str, int]] = []  # (figure id, depth at which it opened)
        self._depth = 0
        self._in_caption = 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        self._depth += 1
        if tag == "figure" and a.get("id"):
            self.figures[a["id"]] = {"images": [], "caption": ""}
            self._open.append((a["id"], self._depth))
        elif self._open and tag == "img":
            self.figures[self._open[-1][0]]["images"].append((a.get("src", ""), a.get("alt", "")))
        elif self._open and tag == "svg":
            self.figures[self._open[-1][0]]["images"].append(("inline svg", ""))
        elif self._open and tag == "figcaption":
            self._in_caption += 1
        if tag in VOID:  # void elements never close
            self._depth -= 1

    def handle_endtag(self, tag):
        if tag in VOID:  # (<img/> calls this too)
            return
        if tag == "figcaption" and self._in_caption:
            self._in_caption -= 1
        if self._open and tag == "figure" and self._open[-1][1] == self._depth:
            self._open.pop()
        self._depth -= 1

    def handle_data(self, data):
        if self._open and self._in_caption:
            self.figures[self._open[-1][0]]["caption"] += data


def named_figures(path: Path) -> dict[str, dict]:
    """The figures a chapter source names in its cells' mystnb metadata: name -> metadata."""
    import jupytext

    found = {}
    for cell in jupytext.read(path).cells:
        figure = cell.metadata.get("mystnb", {}).get("figure")
        if cell.cell_type == "code" and figure and figure.get("name"):
            found[figure["name"]] = cell.metadata["mystnb"]
    return found


def parse(path) -> Resources:
    parser = Resources()
    parser.feed(path.read_text(encoding="utf-8"))
    return parser


def is_remote(url: str) -> bool:
    return bool(re.match(r"^(https?:)?//", url.strip()))


def test_build_succeeds_with_zero_warnings(book):
    assert book.returncode == 0, book.log[-5000:]
    problems = [line for line in book.log.splitlines() if re.search(r"WARNING|ERROR|CRITICAL", line)]
    assert problems == []


def test_every_toc_page_exists(book):
    for name in toc_files():
        page = book.html / f"{name}.html"
        assert page.is_file(), name
    assert (book.html / "index.html").is_file()


def test_no_page_loads_anything_remote(book):
    pages = list(book.html.rglob("*.html"))
    assert len(pages) >= len(toc_files())
    for page in pages:
        remote = [url for url in parse(page).loads if is_remote(url)]
        assert remote == [], f"{page.name} loads {remote}"
    for css in book.html.rglob("*.css"):
        text = css.read_text(encoding="utf-8", errors="replace")
        assert not re.search(r"(@import|url\()\s*['\"]?(https?:)?//", text), css.name


@functools.lru_cache(maxsize=1)
def parsed_pages(html: Path) -> dict[str, object]:
    """Every built page, parsed once for the tests that read the page's text."""
    from bs4 import BeautifulSoup

    return {str(page.relative_to(html)): BeautifulSoup(page.read_text(encoding="utf-8"),
                                                        "html.parser")
            for page in sorted(html.rglob("*.html"))}


def test_no_link_or_reference_shows_raw_tex(book):
    """A cross-reference takes its text from the heading it names, and a bibliography entry
    from the .bib file: TeX in either (a heading with math, \\emph in a field) would show as
    raw backslashes, since neither is typeset."""
    raw = []
    for page, soup in parsed_pages(book.html).items():
        for node in soup.select("a.reference span.std-ref, div.citation, dl.citation"):
            text = node.get_text(" ", strip=True)
            if re.search(r"\\[A-Za-z]+", text):
                raw.append(f"{page}: {text[:80]}")
    assert raw == []


def test_no_reference_repeats_the_word_before_it(book):
    """A reference to an exercise, a theorem or a figure renders with its own word ("Exercise
    6.5"): prose that names the kind first reads "exercise Exercise 6.5"."""
    doubled = []
    for page, soup in parsed_pages(book.html).items():
        text = soup.get_text(" ")
        for m in re.finditer(r"\b(exercise|theorem|corollary|figure|fig\.|section|chapter|"
                             r"table|equation)\s+\1(?=\s)", text, re.IGNORECASE):
            doubled.append(f"{page}: ...{text[m.start() - 30:m.end() + 8]}")
    assert doubled == []


def test_mathjax_is_served_from_the_book(book):
    page = book.html / "chapters" / "01_plane.html"
    scripts = [u for u in parse(page).loads if "mathjax" in u.lower()]
    assert scripts, "no MathJax script on the chapter page"
    for src in scripts:
        assert not is_remote(src)
        assert (page.parent / src.split("?")[0]).resolve().is_file(), src
    fonts = list((book.html / "_static" / "mathjax").rglob("*.woff"))
    assert fonts, "MathJax fonts are not bundled"


def test_chapter_one_has_its_theorem_figures_and_hidden_solutions(book):
    page = book.html / "chapters" / "01_plane.html"
    html = page.read_text(encoding="utf-8")
    res = parse(page)
    assert "thm-rotor-product" in res.ids
    assert "theorem" in res.classes
    figures = [u for u in res.loads if u.endswith((".svg", ".png"))] + re.findall(r"<svg[^>]*>", html)
    assert len(figures) >= 3, "expected the wrapped-angle, unit-circle and rotor-product figures"
    assert "dropdown" in res.classes and "solution" in " ".join(res.classes)
    assert "Traceback" not in html
    assert not re.search(r'class="[^"]*\b(traceback|stderr)\b', html)


@pytest.mark.parametrize("path", chapter_sources(), ids=[p.stem for p in chapter_sources()])
def test_every_named_figure_appears_with_its_image_and_caption(book, path):
    """Each figure a chapter names is on its page: its image (a file that exists), the alt text
    the chapter gives, and a caption."""
    names = named_figures(path)
    assert names, f"{path.stem} names no figure"
    page = book.html / path.relative_to(ROOT).with_suffix(".html")
    parser = Figures()
    parser.feed(page.read_text(encoding="utf-8"))
    for name, meta in names.items():
        assert name in parser.figures, f"figure {name} is not on {page.name}"
        figure = parser.figures[name]
        assert len(figure["images"]) == 1, f"figure {name} shows {len(figure['images'])} images"
        src, alt = figure["images"][0]
        if src != "inline svg":
            assert (page.parent / src).resolve().is_file(), f"figure {name}: {src} does not exist"
        want_alt = meta.get("image", {}).get("alt")
        if want_alt:
            assert " ".join(alt.split()) == " ".join(str(want_alt).split()), f"figure {name}: alt text"
        assert figure["caption"].strip(), f"figure {name} has no caption"


def test_preface_credits_the_source_article_and_states_the_conventions(book):
    html = (book.html / "intro.html").read_text(encoding="utf-8")
    assert "CC Robotics" in html or "CC ROBOTICS" in html
    assert "<table" in html and "Hamilton" in html


@pytest.mark.parametrize(
    "cell, evidence",
    [("assert 1 == 2", "ExecutionError"), ("import warnings\nwarnings.warn('drift')", "stderr")],
    ids=["failing cell", "warning on stderr"],
)
def test_the_configuration_fails_a_build_whose_cell_fails_or_warns(tmp_path, cell, evidence):
    """The real _config.yml, on a one-chapter book whose only cell raises or warns."""
    shutil.copy(ROOT / "_config.yml", tmp_path / "_config.yml")
    shutil.copytree(ROOT / "_ext", tmp_path / "_ext")  # the local extension _config.yml loads
    (tmp_path / "_toc.yml").write_text("format: jb-book\nroot: intro\nchapters:\n  - file: chapter\n")
    (tmp_path / "intro.md").write_text("# Intro\n")
    header = (ROOT / "chapters" / "01_plane.md").read_text().split("---\n", 2)[1]
    (tmp_path / "chapter.md").write_text(f"---\n{header}---\n\n# Chapter\n\n```{{code-cell}} ipython3\n{cell}\n```\n")
    jupyter_book = str(Path(sys.executable).with_name("jupyter-book"))
    proc = subprocess.run([jupyter_book, "build", str(tmp_path), "--all", "-W", "-n", "--keep-going"],
                          capture_output=True, text=True)
    assert proc.returncode != 0
    assert evidence in proc.stdout + proc.stderr
