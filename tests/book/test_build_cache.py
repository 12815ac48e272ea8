"""The book's execution cache (``_ext/rotors_cache.py``) never serves an output that the current
package would not produce, and a prose edit executes nothing.

A one-chapter book with the real ``_config.yml`` and ``_ext/`` is built three times against a
copy of the package (``PYTHONPATH``): from clean, after an edit of the chapter's prose, and
after a change to what a package function returns.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from ..conftest import ROOT, makefile_build_flags

pytestmark = pytest.mark.book

CELL = 'from rotors import planar\n\nprint("the angle of i:", float(planar.angle(1j)))'


def write_chapter(book: Path, prose: str) -> None:
    header = (ROOT / "chapters" / "01_plane.md").read_text(encoding="utf-8").split("---\n", 2)[1]
    (book / "chapter.md").write_text(
        f"---\n{header}---\n\n# Chapter\n\n{prose}\n\n```{{code-cell}} ipython3\n{CELL}\n```\n",
        encoding="utf-8")


def build(book: Path, package: Path) -> tuple[str, str]:
    """Build the little book as `make book` builds the real one: (the chapter's HTML, the log)."""
    jupyter_book = str(Path(sys.executable).with_name("jupyter-book"))
    env = {**os.environ, "PYTHONPATH": str(package)}
    proc = subprocess.run([jupyter_book, "build", str(book), *makefile_build_flags()],
                          capture_output=True, text=True, env=env, cwd=book)
    log = proc.stdout + proc.stderr
    assert proc.returncode == 0, log[-3000:]
    return (book / "_build" / "html" / "chapter.html").read_text(encoding="utf-8"), log


def executed(log: str) -> int:
    """How many notebooks the build executed (0 when every one came from the cache)."""
    found = re.search(r"rotors_cache: executing (\d+) notebooks", log)
    return int(found.group(1)) if found else 0


def test_a_prose_edit_executes_nothing_and_a_package_change_executes_again(tmp_path):
    package = tmp_path / "src"
    shutil.copytree(ROOT / "src" / "rotors", package / "rotors",
                    ignore=shutil.ignore_patterns("__pycache__"))
    book = tmp_path / "book"
    book.mkdir()
    shutil.copy(ROOT / "_config.yml", book / "_config.yml")
    shutil.copytree(ROOT / "_ext", book / "_ext", ignore=shutil.ignore_patterns("__pycache__"))
    (book / "_toc.yml").write_text("format: jb-book\nroot: intro\nchapters:\n  - file: chapter\n")
    (book / "intro.md").write_text("# Intro\n")
    (book / "chapters").mkdir()
    shutil.copy(ROOT / "chapters" / "references.bib", book / "chapters")  # _config.yml names it

    write_chapter(book, "The first wording.")
    html, log = build(book, package)
    assert executed(log) == 1
    assert "the angle of i: 1.5707963267948966" in html

    write_chapter(book, "The second wording.")
    html, log = build(book, package)
    assert executed(log) == 0, "a prose edit must not execute the chapter again"
    assert "The second wording." in html and "the angle of i: 1.5707963267948966" in html

    planar = package / "rotors" / "planar.py"
    source = planar.read_text(encoding="utf-8")
    changed = source.replace("return (np.rad2deg(theta) if degrees else theta)[()]",
                             "return (np.rad2deg(theta) if degrees else theta)[()] + 1.0")
    assert changed != source, "the line this test changes is no longer in planar.angle"
    planar.write_text(changed, encoding="utf-8")
    html, log = build(book, package)
    assert executed(log) == 1, "a change to the package must execute the chapter again"
    assert "the angle of i: 2.5707963267948966" in html
    assert "1.5707963267948966" not in html
