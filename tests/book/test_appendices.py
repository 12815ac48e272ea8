"""The appendices: conventions across libraries, the glossary and the bibliography.

The sources are read as the chapter tests read chapters (the conventions page follows the
proof rules of a chapter); the claims of the conventions page are checked against scipy and
against independent constructions; the built book (fixture ``book``) is checked for the
pages, the glossary's links, its Chinese terms and the rendered references.
"""

from __future__ import annotations

import ast
import codecs
import re
from html.parser import HTMLParser
from pathlib import Path

import latexcodec  # noqa: F401  (registers the "ulatex" codec)
import numpy as np
import pytest
import sympy as sp
import yaml
from hypothesis import given
from hypothesis import strategies as st
from pybtex.database import parse_file
from scipy.spatial.transform import Rotation
from sympy.algebras.quaternion import Quaternion

from rotors import quaternion as qt
from rotors import symbolic

from ..conftest import ROOT, chapter_sources, toc_files
from .test_chapters import check_cell, code_cells, python_source, read_chapter, recorded

APPENDICES = ["chapters/conventions", "chapters/glossary", "chapters/bibliography"]
CONVENTIONS = ROOT / "chapters" / "conventions.md"
GLOSSARY = ROOT / "chapters" / "glossary.md"
BIBFILE = ROOT / "chapters" / "references.bib"
SEED = Path("/work/shared/seed/000_296111feedb1e2c1.txt")
#: A {cite} role (any of its forms) and its comma-separated keys.
CITE = re.compile(r"\{cite(?::[a-z]+)?\}`([^`]+)`")
HAN = re.compile(r"[\u3400-\u9fff]+")
#: Chinese terms the glossary must give (issue 9).
REQUIRED_TERMS = [
    "转子", "四元数", "单位四元数", "纯虚四元数", "共轭", "逆", "罗德里格旋转公式", "欧拉角",
    "万向节死锁", "姿态误差", "叉乘", "点乘", "右手定则", "单位圆", "复平面", "旋转轴", "旋转角",
    "解卷绕", "相位解缠", "插值", "球面线性插值",
]

quaternions = st.lists(st.floats(-1, 1), min_size=4, max_size=4).filter(
    lambda c: np.linalg.norm(c) > 0.1).map(lambda c: np.asarray(c) / np.linalg.norm(c))


# --- the table of contents and the configuration -------------------------------------------


def test_the_appendices_are_in_the_toc_before_the_api_reference():
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    (part,) = [p for p in toc["parts"] if p["caption"] == "Appendices"]
    assert [c["file"] for c in part["chapters"]] == APPENDICES + ["chapters/api"]
    assert not part.get("numbered", False)


def test_the_appendices_are_not_numbered_chapters():
    names = {p.relative_to(ROOT).with_suffix("").as_posix() for p in chapter_sources()}
    assert names.isdisjoint(APPENDICES)
    assert set(APPENDICES) <= set(toc_files())


def test_the_bibliography_is_configured_and_pinned():
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    assert config["bibtex_bibfiles"] == ["chapters/references.bib"]
    assert (ROOT / config["bibtex_bibfiles"][0]).is_file()
    pins = (ROOT / "requirements.txt").read_text()
    assert re.search(r"^sphinxcontrib-bibtex==\d", pins, flags=re.M)
    assert "{bibliography}" in (ROOT / "chapters" / "bibliography.md").read_text()


# --- citations -------------------------------------------------------------------------------


def bib_entries():
    return parse_file(str(BIBFILE)).entries


def citations() -> dict[str, set[str]]:
    """Every cited key, with the pages that cite it."""
    found: dict[str, set[str]] = {}
    for name in toc_files():
        text = (ROOT / f"{name}.md").read_text(encoding="utf-8")
        for match in CITE.finditer(text):
            for key in match.group(1).split(","):
                found.setdefault(key.strip(), set()).add(name)
    return found


def test_every_reference_is_cited_and_every_citation_is_a_reference():
    keys, cited = set(bib_entries()), set(citations())
    assert keys - cited == set(), "references nobody cites"
    assert cited - keys == set(), "citations of unknown keys"


def test_the_chapters_cite_the_works_they_name():
    cited = citations()
    expected = {
        "hamilton1844": "chapters/03_algebra", "euler1748": "chapters/03_algebra",
        "rodrigues1840": "chapters/02_space", "hurwitz1898": "chapters/02_space",
        "legendre1798": "chapters/02_space", "frobenius1878": "chapters/02_space",
        "shepperd1978": "chapters/07_conversions", "shoemake1985": "chapters/08_interpolation",
        "sola2017": "chapters/09_kinematics", "stuelpnagel1964": "chapters/10_choosing",
        "ccrobotics2018": "intro", "zhihu23005815": "intro", "wikipedia-rodrigues": "intro",
        "trawny2005": "chapters/conventions", "bernardes2022": "chapters/conventions",
    }
    for key, page in expected.items():
        assert page in cited.get(key, set()), f"{page} should cite {key}"


def test_every_reference_has_the_fields_a_reader_needs():
    for key, entry in bib_entries().items():
        fields = entry.fields
        assert fields.get("title"), key
        assert entry.persons.get("author") or fields.get("key"), key
        if entry.type == "article":
            assert fields.get("journal") and fields.get("year"), key
        if entry.type == "misc" and "year" not in fields:
            assert fields.get("url"), f"{key}: a page without a date needs its address"


# --- the conventions page: the rules of a chapter --------------------------------------------


def test_the_conventions_page_has_one_imports_cell_first():
    cells = read_chapter(CONVENTIONS).cells
    imports = [i for i, src in enumerate(cells)
               if any(isinstance(node, (ast.Import, ast.ImportFrom))
                      for node in ast.walk(ast.parse(python_source(src))))]
    assert imports == [0]
    first = ast.parse(cells[0]).body
    assert all(isinstance(node, (ast.Import, ast.ImportFrom)) for node in first)


def test_the_conventions_theorems_are_labelled_proved_and_asserted():
    page = read_chapter(CONVENTIONS)
    assert {t.label for t in page.theorems} == {"thm-conventions-mirror", "thm-conventions-jpl"}
    for theorem in page.theorems:
        assert theorem.has_proof, theorem.label
        assert check_cell(page.cells[theorem.cell]).theorem_asserts >= 1, theorem.label
    problems = [p for src in page.cells for p in check_cell(src).problems]
    assert problems == []
    assert sum(check_cell(src).near_misses for src in page.cells) >= 2


def test_the_conventions_code_fits_the_column():
    for src in read_chapter(CONVENTIONS).cells:
        for line in src.splitlines():
            assert len(line) <= 79, line


@pytest.mark.book
@pytest.mark.notebooks
def test_the_conventions_checks_run_on_different_sides(executions):
    page = read_chapter(CONVENTIONS)
    records = recorded(executions, CONVENTIONS)
    assert [r for r in records if r.identical and r.cell in page.proof_cells] == []
    ran = {(r.cell, r.line) for r in records}
    for index, source in enumerate(page.cells):
        for call in check_cell(source).calls:
            assert (index, call.lineno) in ran
    for theorem in page.theorems:
        assert any(r.cell == theorem.cell and r.result for r in records), theorem.label
    assert any(r.cell is not None and not r.result for r in records)


@pytest.mark.book
def test_the_conventions_page_executes_in_a_fresh_kernel(book):
    nb = book.executed(CONVENTIONS)
    outputs = [o for c in code_cells(nb) for o in c.outputs]
    assert all(c.execution_count for c in code_cells(nb) if c.source.strip())
    assert [o for o in outputs if o.output_type == "error"] == []
    assert [o for o in outputs if o.get("name") == "stderr"] == []


# --- the conventions page: its claims, against independent oracles ---------------------------


def jpl_by_table(a, b):
    """JPL's product from its rules on the units (i^2 = j^2 = k^2 = -1, ij = -k, jk = -i,
    ki = -j), for components [x, y, z, w]: a construction independent of the page's."""
    units = {"1": (1, "1"), "ii": (-1, "1"), "jj": (-1, "1"), "kk": (-1, "1"),
             "ij": (-1, "k"), "ji": (1, "k"), "jk": (-1, "i"), "kj": (1, "i"),
             "ki": (-1, "j"), "ik": (1, "j")}
    names = ["i", "j", "k", "1"]
    out = {n: 0 for n in names}
    for u, cu in zip(names, a):
        for v, cv in zip(names, b):
            if u == "1" or v == "1":
                sign, unit = 1, (v if u == "1" else u)
            else:
                sign, unit = units[u + v]
            out[unit] += sign * cu * cv
    return [out[n] for n in names]


def test_the_jpl_product_is_hamiltons_reversed_and_the_near_miss_is_rejected():
    a = sp.symbols("a_x a_y a_z a_w", real=True)
    b = sp.symbols("b_x b_y b_z b_w", real=True)
    jpl = sp.Matrix(jpl_by_table(a, b))
    ham = lambda p, q: Quaternion(p[3], *p[:3]) * Quaternion(q[3], *q[:3])  # noqa: E731
    as_xyzw = lambda h: sp.Matrix([h.b, h.c, h.d, h.a])  # noqa: E731
    assert symbolic.is_identity(jpl, as_xyzw(ham(b, a)))
    assert not symbolic.is_identity(jpl, as_xyzw(ham(a, b)))


def jpl_C(a):
    """Trawny and Roumeliotis's C(q) for [x, y, z, w]."""
    v, w = np.asarray(a[:3]), a[3]
    cross = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return (2 * w**2 - 1) * np.eye(3) - 2 * w * cross + 2 * np.outer(v, v)


@given(quaternions, quaternions)
def test_jpl_matrices_are_transposes_and_compose_in_order(a, b):
    ab = np.array(jpl_by_table(a, b), dtype=float)
    assert np.allclose(jpl_C(a), Rotation.from_quat(a).as_matrix().T)
    assert np.allclose(jpl_C(ab), jpl_C(a) @ jpl_C(b))


@given(quaternions, st.lists(st.floats(-10, 10), min_size=3, max_size=3))
def test_mirroring_z_negates_x_and_y(q, v):
    """Unity: the rotation P R P in mirrored axes has the quaternion [w, -x, -y, z]."""
    P = np.diag([1.0, 1.0, -1.0])
    w, x, y, z = q
    mirrored = np.array([w, -x, -y, z])
    assert np.allclose(P @ Rotation.from_quat(q, scalar_first=True).as_matrix() @ P,
                       qt.to_matrix(mirrored))
    assert np.allclose(P @ qt.rotate(q, v), qt.rotate(mirrored, P @ np.asarray(v)))


@given(st.lists(st.floats(-3, 3), min_size=3, max_size=3))
def test_unity_euler_is_extrinsic_zxy_in_the_order_z_x_y(angles):
    """Quaternion.Euler(x, y, z): about z by z, then about x by x, then about y by y."""
    ex, ey, ez = angles
    recipe = qt.mul(qt.from_axis_angle([0, 1, 0], ey),
                    qt.mul(qt.from_axis_angle([1, 0, 0], ex), qt.from_axis_angle([0, 0, 1], ez)))
    assert np.allclose(qt.canonical(qt.from_euler("zxy", [ez, ex, ey])), qt.canonical(recipe))


# --- the built book --------------------------------------------------------------------------


class Page(HTMLParser):
    """A built page: its ids, its text, and the links inside the glossary's definitions."""

    def __init__(self) -> None:
        super().__init__()
        self.ids: set[str] = set()
        self.text: list[str] = []
        self.links: list[str] = []
        self.glossary_terms = 0
        self._glossary = 0
        self._depth = 0
        self._skip = 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        self._depth += 1
        if "id" in a:
            self.ids.add(a["id"])
        if tag in ("script", "style"):
            self._skip += 1
        classes = (a.get("class") or "").split()
        if tag == "dl" and "glossary" in classes:
            self._glossary = self._depth
        if self._glossary and tag == "dt":
            self.glossary_terms += 1
        if self._glossary and tag == "a" and "internal" in classes and a.get("href"):
            self.links.append(a["href"])

    def handle_endtag(self, tag):
        if tag in ("script", "style"):
            self._skip -= 1
        if tag == "dl" and self._glossary == self._depth:
            self._glossary = 0
        self._depth -= 1

    def handle_data(self, data):
        if not self._skip:
            self.text.append(data)


def parse(path: Path) -> Page:
    page = Page()
    page.feed(path.read_text(encoding="utf-8"))
    return page


@pytest.mark.book
def test_the_appendices_are_built(book):
    assert book.returncode == 0, book.log[-3000:]
    for name in APPENDICES:
        assert (book.html / f"{name}.html").is_file(), name


@pytest.mark.book
def test_every_glossary_link_resolves_to_an_id_on_its_page(book):
    glossary = parse(book.html / "chapters" / "glossary.html")
    source_terms = re.findall(r"^([^\s:`].*)\n  \S", GLOSSARY.read_text(encoding="utf-8"), flags=re.M)
    assert glossary.glossary_terms == len(source_terms) >= 30
    assert len(glossary.links) >= glossary.glossary_terms
    for href in glossary.links:
        target, _, anchor = href.partition("#")
        assert anchor, f"{href}: a link to a page, not to the place that defines the term"
        page = (book.html / "chapters" / target).resolve()
        assert page.is_file(), href
        assert anchor in parse(page).ids, href


@pytest.mark.book
def test_every_chinese_term_appears_in_the_built_glossary(book):
    text = "".join(parse(book.html / "chapters" / "glossary.html").text)
    source = GLOSSARY.read_text(encoding="utf-8")
    for term in set(HAN.findall(source)) | set(REQUIRED_TERMS):
        assert term in source, term
        assert term in text, term


def test_the_words_marked_as_the_articles_are_in_the_article():
    if not SEED.is_file():
        pytest.skip(f"the source article is not at {SEED}")
    article = SEED.read_text(encoding="utf-8")
    marked = re.findall(r"^  ([\u3400-\u9fff]+)[^\n]*\*\*\(article\)\*\*", GLOSSARY.read_text(
        encoding="utf-8"), flags=re.M)
    assert len(marked) >= 20
    for word in marked:
        assert word in article, word
    for word in ("万向节死锁", "插值", "球面线性插值", "解卷绕"):  # not the article's words
        assert word not in article


def plain(latex: str) -> str:
    return re.sub(r"[{}]", "", codecs.decode(latex, "ulatex"))


@pytest.mark.book
def test_every_reference_is_rendered_and_every_citation_links_to_it(book):
    bibliography = book.html / "chapters" / "bibliography.html"
    page = parse(bibliography)
    text = re.sub(r"\s+", " ", "".join(page.text)).lower()  # the style lower-cases titles
    for key, entry in bib_entries().items():
        title = re.sub(r"\s+", " ", plain(entry.fields["title"])).lower()
        assert title in text, f"{key}: {title}"
    links = set()
    for name in toc_files():
        html = (book.html / f"{name}.html").read_text(encoding="utf-8")
        links |= set(re.findall(r'href="(?:\.\./)*(?:chapters/)?bibliography\.html#([^"]+)"', html))
    assert len(links) >= len(bib_entries())
    assert links <= page.ids
    assert "duplicate" not in book.log.lower()


@pytest.mark.book
def test_the_conventions_page_ran_in_the_build(book):
    html = (book.html / "chapters" / "conventions.html").read_text(encoding="utf-8")
    outputs = html.count('class="cell_output')
    printing = sum(1 for src in read_chapter(CONVENTIONS).cells
                   if "print(" in src or src.rstrip().splitlines()[-1] == "M")
    assert outputs >= printing >= 5
    assert "Traceback" not in html and "AssertionError" not in html
