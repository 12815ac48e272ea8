"""Each chapter runs as a notebook in a fresh kernel, and follows the book's chapter layout."""

from __future__ import annotations

import re

import jupytext
import nbclient
import pytest

from .conftest import ROOT, chapter_sources

CHAPTERS = chapter_sources()
IDS = [p.stem for p in CHAPTERS]


def code_cells(nb):
    return [c for c in nb.cells if c.cell_type == "code"]


@pytest.mark.notebooks
@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_chapter_executes_in_a_fresh_kernel(path):
    nb = jupytext.read(path)
    client = nbclient.NotebookClient(nb, kernel_name="python3", timeout=120, resources={"metadata": {"path": str(ROOT)}})
    client.execute()  # raises CellExecutionError on the first failing cell
    errors = [o for c in code_cells(nb) for o in c.outputs if o.output_type == "error"]
    assert errors == []
    stderr = [o for c in code_cells(nb) for o in c.outputs if o.get("name") == "stderr"]
    assert stderr == [], "cells must not write warnings or errors to stderr"


@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_chapter_layout(path):
    text = path.read_text(encoding="utf-8")
    assert text.startswith("---\njupytext:"), "a jupytext header comes first"
    body = text.split("---\n", 2)[2].lstrip()
    body = re.sub(r"^```.*?^```", "", body, flags=re.M | re.S)  # headings only, not code comments
    label, title = [line for line in body.splitlines() if line.strip()][:2]
    assert re.fullmatch(r"\(ch-[a-z0-9-]+\)=", label), "the chapter opens with a (ch-...)= label"
    assert title.startswith("# ")
    assert len(re.findall(r"^# ", body, flags=re.M)) == 1, "one title only"
    headings = re.findall(r"^## (.+)$", body, flags=re.M)
    assert any("Learning objectives" in h for h in headings)
    assert any("Overview" in h for h in headings)
    assert "Exercises" in headings[-1], "exercises close the chapter"


@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_one_imports_cell_and_no_stored_outputs(path):
    nb = jupytext.read(path)
    cells = code_cells(nb)
    importing = [i for i, c in enumerate(cells) if re.search(r"^\s*(import|from)\s", c.source, flags=re.M)]
    assert importing == [0], "all imports live in the first code cell"
    assert all(not c.get("outputs") for c in cells)


@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_every_theorem_is_followed_by_an_asserting_proof_cell(path):
    text = path.read_text(encoding="utf-8")
    theorems = [m.start() for m in re.finditer(r"^```\{prf:theorem\}", text, flags=re.M)]
    assert theorems, "a chapter states at least one theorem"
    for start in theorems:
        label = re.search(r":label:\s*(\S+)", text[start:]).group(1)
        cell = re.search(r"^```\{code-cell\}[^\n]*\n(.*?)^```", text[start:], flags=re.M | re.S)
        assert cell, f"no code cell after theorem {label}"
        assert re.search(r"assert\s+symbolic\.is_identity\(", cell.group(1)), f"theorem {label} is not asserted"


@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_solutions_are_hidden(path):
    text = path.read_text(encoding="utf-8")
    exercises = re.findall(r"^```\{exercise\}", text, flags=re.M)
    solutions = re.findall(r"^```\{solution(?:-start)?\}[^\n]*\n(?::label:[^\n]*\n)?:class: dropdown", text, flags=re.M)
    assert len(exercises) >= 3
    assert len(solutions) == len(exercises)
