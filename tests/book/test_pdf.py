"""The book as one PDF (``make pdf``): every chapter, its math, its figures, its animations' frames.

The single-page HTML is built from the session's book build (``book`` fixture: the environment is
reused, so the chapters are not executed a second time) and printed by ``_ext/book_pdf.py``, the
script ``make pdf`` runs. The PDF is read back with poppler-utils (``pdftotext``, ``pdftoppm``,
``pdfimages``). Skipped with the command that enables it where Chromium or poppler-utils is
missing; a failure instead under ``ROTORS_REQUIRE_BROWSER=1`` (``.ci/run``).
"""

from __future__ import annotations

import importlib.util
import io
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from ..conftest import ROOT, toc_files
from .test_browser import CHROMIUM, require_browser

pytestmark = pytest.mark.book

REQUIRED = os.environ.get("ROTORS_REQUIRE_BROWSER") == "1"
FIGURE = re.compile(r"^\s*:?name:\s*fig-", flags=re.M)


def load_printer():
    spec = importlib.util.spec_from_file_location("book_pdf", ROOT / "_ext" / "book_pdf.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def need(tool: str, package: str) -> None:
    if shutil.which(tool) is None:
        message = f"{tool} is not installed: apt-get install {package} to test the PDF"
        if REQUIRED:
            pytest.fail(f"{message} (ROTORS_REQUIRE_BROWSER=1)")
        pytest.skip(message)


def title_of(name: str) -> str:
    source = (ROOT / f"{name}.md").read_text(encoding="utf-8")
    return re.search(r"^# (.+)$", source, flags=re.M).group(1).strip()


def numbered_chapters() -> list[str]:
    """The files of the numbered parts of _toc.yml, in order: chapter 1, 2, ..."""
    import yaml

    toc = yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf-8"))
    return [c["file"] for part in toc.get("parts", []) if part.get("numbered")
            for c in part["chapters"]]


def flat(text: str) -> str:
    return re.sub(r"\s+", " ", text)


@pytest.fixture(scope="module")
def pdf(book) -> Path:
    require_browser()  # Chromium and playwright, or the skip (the failure in CI) that says so
    need("pdftotext", "poppler-utils")
    assert book.returncode == 0, book.log[-3000:]
    out = book.html.parent.parent  # the folder the session's build used as --path-output
    jupyter_book = Path(sys.executable).with_name("jupyter-book")
    proc = subprocess.run([str(jupyter_book), "build", str(ROOT), "--path-output", str(out), "-W",
                           "-n", "--keep-going", "--builder", "singlehtml"],
                          capture_output=True, text=True, cwd=ROOT)
    log = proc.stdout + proc.stderr
    assert proc.returncode == 0, log[-3000:]
    assert not re.search(r"WARNING|ERROR|CRITICAL", log), log[-3000:]
    target = out / "_build" / "pdf" / "rotors.pdf"
    os.environ.setdefault("ROTORS_CHROMIUM", CHROMIUM)
    load_printer().print_book(out / "_build" / "singlehtml", target, ROOT)
    return target


def pages_text(pdf: Path) -> list[str]:
    text = subprocess.run(["pdftotext", "-layout", str(pdf), "-"], capture_output=True,
                          text=True, check=True).stdout
    return text.split("\f")


def test_the_pdf_has_every_chapter_in_order(pdf):
    pages = [flat(page) for page in pages_text(pdf)]
    assert len(pages) > 5
    assert "Rotors" in pages[0]
    # the title page and its contents run until the first chapter's body begins
    body_start = next(i for i, page in enumerate(pages) if "Learning objectives" in page)
    cover = " ".join(pages[:body_start])
    where = []
    for name in toc_files()[1:]:
        title = title_of(name)
        assert title in cover, f"{title!r} missing from the contents"
        starts = [i for i, page in enumerate(pages[body_start:], body_start) if title in page]
        assert starts, f"{title!r} is not in the PDF"
        where.append(starts[0])
    assert where == sorted(where), "chapters out of order"
    body = " ".join(pages)
    assert not re.search(r"\\\(|\\\[|\$\$|\\frac|\\begin\{", body), "raw TeX in the PDF"
    for caption in ("Theorem", "Proof", "Exercise"):
        assert caption in body


def test_every_figure_is_drawn(pdf):
    """Each caption "Fig. N.k" is in the PDF with its figure above it: a band with ink and no
    text (matplotlib draws its labels as paths), which a mere mention of the figure lacks."""
    from PIL import Image

    pages = pages_text(pdf)
    numbered = numbered_chapters()
    expected = []
    for number, name in enumerate(numbered, 1):
        source = (ROOT / f"{name}.md").read_text(encoding="utf-8")
        expected += [f"Fig. {number}.{k}" for k in range(1, len(FIGURE.findall(source)) + 1)]
    assert expected, "no chapter has figures"
    band = 100  # points above the caption
    for label in expected:
        found = [i + 1 for i, page in enumerate(pages) if label + " " in flat(page)]
        assert found, f"{label} is not in the PDF"
        drawn = False
        for page in found:
            layout = subprocess.run(["pdftotext", "-f", str(page), "-l", str(page), "-bbox",
                                     str(pdf), "-"], capture_output=True, text=True,
                                    check=True).stdout
            words = [(float(y0), float(y1), w) for y0, y1, w in re.findall(
                r'<word xMin="[\d.]+" yMin="([\d.]+)" xMax="[\d.]+" yMax="([\d.]+)">([^<]*)'
                r'</word>', layout)]
            tops = [y0 for (y0, _, w), nxt in zip(words, words[1:] + [(0, 0, "")])
                    if w == "Fig." and nxt[2].startswith(label.split()[1])]
            if not tops:
                continue
            png = subprocess.run(["pdftoppm", "-f", str(page), "-l", str(page), "-r", "72",
                                  "-gray", "-png", str(pdf)], capture_output=True,
                                 check=True).stdout
            image = Image.open(io.BytesIO(png))
            for top in tops:
                low, high = top - band, top - 4
                if low < 0 or any(low < y1 and y0 < high for y0, y1, _ in words):
                    continue
                region = image.convert("L").crop((0, int(low), image.width, int(high)))
                # pixels with any ink: a figure of faint lines (a sphere's wireframe) is drawn too
                inked = sum(region.histogram()[:240])
                drawn = drawn or inked > 0.01 * region.width * region.height
        assert drawn, f"{label}: no figure drawn above its caption"


def test_animations_print_a_still_frame(pdf, book):
    """Each animation leaves one raster frame in the PDF (the figures are vector graphics)."""
    html = (book.html.parent / "singlehtml").glob("*.html")
    animations = sum(page.read_text(encoding="utf-8").count('class="animation rotors-player"') for page in html)
    listing = subprocess.run(["pdfimages", "-list", str(pdf)], capture_output=True, text=True,
                             check=True).stdout.splitlines()[2:]
    colour = [line for line in listing if line.split()[5] in ("rgb", "icc")]
    assert len(colour) >= animations
