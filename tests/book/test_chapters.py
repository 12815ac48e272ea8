"""Each chapter follows the book's chapter rules, and every theorem in it is really proved.

The rules (see the chapter rules of the project): a labelled title, learning objectives, an
overview, one imports cell, exercises last with hidden solutions; every ``{prf:theorem}`` has a
label and a ``{prf:proof}``, and the first code cell after it asserts the theorem with
``symbolic.is_identity`` on two different sides; every ``is_identity`` call is asserted (or is
the displayed last expression of its cell, after an assert of the same call); each chapter
shows at least one near miss rejected; each exercise has one hidden solution, an exercise that
asks for a computation is answered by an executed code cell, and every code cell of a solution
asserts something that can fail (:func:`solution_problems`).

The cells are read with :mod:`ast`, never with regular expressions, so a commented-out assert,
an assert under ``if False:`` or a call whose result is thrown away is seen for what it is. What
parsing cannot see, SymPy's automatic rewriting while the sides are built (``cos(-t)`` becomes
``cos(t)``), and whether a call site runs at all, is checked by executing each chapter once in
this process with ``is_identity`` wrapped to record its calls.
"""

from __future__ import annotations

import ast
import inspect
import io
import re
import subprocess
import tokenize
from dataclasses import dataclass, field
from pathlib import Path

import jupytext
import pytest
from matplotlib.figure import Figure

from rotors.book import plotting

from ..conftest import ROOT, chapter_sources

CHAPTERS = chapter_sources()
IDS = [p.stem for p in CHAPTERS]
CHECKER = "is_identity"

#: Theorems about constant objects, checked by exact comparison rather than by the checker:
#: Hamilton's table is derived by rewriting products of non-commuting symbols and verified in
#: a model of constant matrices. SymPy computes both sides of each ``==`` exactly, so the
#: comparison is a complete proof, and it can fail; their check cell asserts ``a == b`` on two
#: different expressions instead of calling ``is_identity``.
EXACT = {"thm-hamilton-table"}

#: An opening directive fence, ```{name} or :::{name}, with its argument.
DIRECTIVE = re.compile(r"^(`{3,}|:{3,})\{([\w:-]+)\}[^\n]*$", flags=re.M)


def code_cells(nb):
    return [c for c in nb.cells if c.cell_type == "code"]


# --- reading a chapter -------------------------------------------------------------------------


@dataclass
class Theorem:
    label: str | None
    has_proof: bool = False
    cell: int | None = None  # index (among code cells) of the first code cell after it


@dataclass
class Chapter:
    path: Path
    cells: list[str]  # sources of the code cells, in order
    theorems: list[Theorem] = field(default_factory=list)
    solution_cells: set[int] = field(default_factory=set)
    exercises: int = 0
    dropdown_solutions: int = 0

    @property
    def proof_cells(self) -> set[int]:
        return {t.cell for t in self.theorems if t.cell is not None}


def directive_label(text: str, start: int) -> str | None:
    """The ``:label:`` option of the directive whose opening line starts at ``start``."""
    for line in text[start:].splitlines()[1:]:
        if not line.startswith(":"):
            return None
        match = re.match(r":label:\s*(\S+)", line)
        if match:
            return match.group(1)
    return None


def read_chapter(path: Path) -> Chapter:
    """The code cells of a chapter and where its theorems, proofs and solutions are."""
    nb = jupytext.read(path)
    chapter = Chapter(path, [c.source for c in code_cells(nb)])
    n_code = 0
    in_solution = False
    open_theorems: list[Theorem] = []  # stated, waiting for their first code cell
    for cell in nb.cells:
        if cell.cell_type == "code":
            for theorem in open_theorems:
                theorem.cell = n_code
            open_theorems = []
            if in_solution:
                chapter.solution_cells.add(n_code)
            n_code += 1
            continue
        text = cell.source
        for match in DIRECTIVE.finditer(text):
            name = match.group(2)
            if name == "prf:theorem":
                theorem = Theorem(directive_label(text, match.start()))
                chapter.theorems.append(theorem)
                open_theorems.append(theorem)
            elif name == "prf:proof":
                for theorem in open_theorems:
                    theorem.has_proof = True
            elif name == "exercise":
                chapter.exercises += 1
            elif name in ("solution", "solution-start"):
                options = text[match.end():].split("\n\n", 1)[0]
                chapter.dropdown_solutions += bool(re.search(r"^:class:\s*dropdown\s*$", options, flags=re.M))
                in_solution = name == "solution-start"
            elif name == "solution-end":
                in_solution = False
    return chapter


def python_source(cell: str) -> str:
    """The cell as plain Python: IPython magics and shell escapes become ``pass`` (same lines)."""
    lines = cell.splitlines()
    if lines and lines[0].startswith("%%"):
        lines[0] = "pass"
    out = []
    for line in lines:
        stripped = line.lstrip()
        indent = line[: len(line) - len(stripped)]
        out.append(indent + "pass" if stripped.startswith(("%", "!")) else line)
    return "\n".join(out)


def is_checker_call(node: ast.AST) -> bool:
    if not isinstance(node, ast.Call):
        return False
    func = node.func
    return (isinstance(func, ast.Attribute) and func.attr == CHECKER) or (
        isinstance(func, ast.Name) and func.id == CHECKER
    )


def sides(call: ast.Call) -> tuple[ast.AST, ast.AST] | None:
    """The two side expressions of an ``is_identity`` call, positional or by keyword."""
    args = list(call.args[:2])
    keywords = {k.arg: k.value for k in call.keywords}
    for name in ("lhs", "rhs")[len(args):]:
        if name in keywords:
            args.append(keywords[name])
    return tuple(args) if len(args) == 2 else None


def asserted_call(test: ast.AST) -> tuple[ast.Call, bool] | None:
    """``(call, positive)`` if an assert's test is ``is_identity(...)`` or ``not is_identity(...)``."""
    positive = True
    if isinstance(test, ast.UnaryOp) and isinstance(test.op, ast.Not):
        test, positive = test.operand, False
    return (test, positive) if is_checker_call(test) else None


def asserted_calls(test: ast.AST) -> list[tuple[ast.Call, bool]]:
    """The checker calls an assert statement's test really asserts: the call itself, its
    negation, or every element of ``all(... for ...)`` / ``all([...])``."""
    direct = asserted_call(test)
    if direct:
        return [direct]
    if (isinstance(test, ast.Call) and isinstance(test.func, ast.Name) and test.func.id == "all"
            and len(test.args) == 1 and not test.keywords):
        arg = test.args[0]
        elements = [arg.elt] if isinstance(arg, (ast.GeneratorExp, ast.ListComp)) else (
            arg.elts if isinstance(arg, (ast.List, ast.Tuple)) else [])
        found = [asserted_call(e) for e in elements]
        if found and all(found):
            return found
    return []


def asserting_statements(body: list[ast.stmt]) -> list[ast.Assert]:
    """Assert statements that run whenever the cell runs: at top level, or in for/with bodies."""
    found = []
    for stmt in body:
        if isinstance(stmt, ast.Assert):
            found.append(stmt)
        elif isinstance(stmt, (ast.For, ast.With)):
            found += asserting_statements(stmt.body)
    return found


@dataclass
class CellReport:
    calls: list[ast.Call]  # every is_identity call in the cell
    problems: list[str]
    theorem_asserts: int  # top-level positive asserts on two different side expressions
    near_misses: int  # top-level `assert not is_identity(...)`
    exact_asserts: int = 0  # asserts (top level or in loops) of `a == b`, a and b different


def check_cell(source: str) -> CellReport:
    """Apply the assert rules to one code cell."""
    code = python_source(source)
    tree = ast.parse(code)
    problems = []
    calls = [n for n in ast.walk(tree) if is_checker_call(n)]
    called = {id(n.func) for n in calls}
    for node in ast.walk(tree):
        name = node.attr if isinstance(node, ast.Attribute) else node.id if isinstance(node, ast.Name) else None
        if name == CHECKER and id(node) not in called and not isinstance(getattr(node, "ctx", None), ast.Store):
            problems.append(f"line {node.lineno}: {CHECKER} is used other than by calling it")
    for tok in tokenize.generate_tokens(io.StringIO(code).readline):
        if tok.type == tokenize.COMMENT and re.search(rf"{CHECKER}\s*\(", tok.string):
            problems.append(f"line {tok.start[0]}: a call of {CHECKER} in a comment: {tok.string.strip()}")

    covered: set[int] = set()
    asserted_dumps: set[str] = set()
    for stmt in asserting_statements(tree.body):
        for call, _ in asserted_calls(stmt.test):
            covered.add(id(call))
            asserted_dumps.add(ast.dump(call))
    theorem_asserts = near_misses = 0
    for stmt in tree.body:
        if isinstance(stmt, ast.Assert) and asserted_call(stmt.test):
            call, positive = asserted_call(stmt.test)
            pair = sides(call)
            if positive and pair and ast.dump(pair[0]) != ast.dump(pair[1]):
                theorem_asserts += 1
            near_misses += not positive
    exact_asserts = sum(
        1 for stmt in asserting_statements(tree.body)
        if isinstance(stmt.test, ast.Compare) and len(stmt.test.ops) == 1
        and isinstance(stmt.test.ops[0], ast.Eq)
        and ast.dump(stmt.test.left) != ast.dump(stmt.test.comparators[0]))
    last = tree.body[-1] if tree.body else None
    if isinstance(last, ast.Expr):
        shown = last.value.elts if isinstance(last.value, ast.Tuple) else [last.value]
        for value in shown:
            if is_checker_call(value) and ast.dump(value) in asserted_dumps:
                covered.add(id(value))
    for call in calls:
        if id(call) not in covered:
            problems.append(f"line {call.lineno}: {ast.unparse(call)} is not asserted")
    return CellReport(calls, problems, theorem_asserts, near_misses, exact_asserts)


# --- the layout --------------------------------------------------------------------------------


@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_no_display_line_starts_with_a_bracket_that_tex_would_read_as_an_option(path):
    """In TeX, ``\\begin{aligned}`` and ``\\\\`` take an optional argument in brackets: a
    line of a display that starts with ``[0, v]`` right after either loses that bracket (the
    left side of an equation vanished that way). Such a line starts ``{}[``."""
    text = path.read_text(encoding="utf-8")
    swallowed = re.findall(
        r"(?:\\begin\{(?:aligned|alignedat|gathered|split)\}|\\\\)[ \t]*\n?[ \t]*\[[^\]\n]*",
        text)
    assert swallowed == []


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
    assert any("Summary" in h for h in headings)
    assert "Exercises" in headings[-1], "exercises close the chapter"


@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_one_imports_cell(path):
    cells = read_chapter(path).cells
    importing = []
    for i, source in enumerate(cells):
        tree = ast.parse(python_source(source))
        if any(isinstance(node, (ast.Import, ast.ImportFrom)) for node in ast.walk(tree)):
            importing.append(i)
    assert importing == [0], "all imports live in the first code cell"


@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_exercises_come_with_hidden_solutions(path):
    chapter = read_chapter(path)
    assert chapter.exercises >= 4, "a chapter has at least four exercises"
    assert chapter.dropdown_solutions == chapter.exercises, "each exercise has a solution with :class: dropdown"


# --- exercises and their solutions -------------------------------------------------------------

#: Words by which an exercise asks the reader to compute something (compute, measure, plot,
#: verify, check, compare, find, "how far", ...): its solution must compute it too. A backticked
#: name from the package or from NumPy/SymPy (`quaternion.mul`, `np.unwrap`) asks for the same.
#: Matched on the exercise's own text, case-insensitively, as whole words. A pure proof or
#: "why" exercise matches none of them and may be answered in prose.
COMPUTATIONAL = re.compile(
    r"\b(comput(?:e|es|ed|ing)|measur(?:e|es|ed|ing)|plot|count|verify|check|confirm|"
    r"predict|list|simulate|integrate|compare|find|recover|"
    r"how\s+(?:much|far|many|accurate|large|fast))\b"
    r"|`(?:symbolic|quaternion|qt|rodrigues|planar|compare|plotting|np|sp)\.\w+",
    flags=re.I)


@dataclass
class Exercise:
    label: str | None
    text: str  # the exercise's body, without its options
    solutions: int = 0  # solution directives that name this exercise
    cells: list[tuple[str, dict]] = field(default_factory=list)  # (source, metadata) of its code cells


def directive_body(text: str, match: re.Match) -> str:
    """The body of the directive opened by ``match``: up to its closing fence, options dropped."""
    fence = match.group(1)
    rest = text[match.end():]
    close = re.search(rf"^{re.escape(fence)}\s*$", rest, flags=re.M)
    body = rest[: close.start()] if close else rest
    return re.sub(r"\A(\s*\n)?(:[\w-]+:[^\n]*\n)*", "", body).strip()


def read_exercises(path: Path) -> list[Exercise]:
    """Every ``{exercise}`` of a chapter, with the code cells of its solution.

    A ``{solution}`` directive is one closed block of Markdown (no code); a ``{solution-start}``
    ... ``{solution-end}`` pair takes every code cell between them. The solution is matched to
    its exercise by the label it names.
    """
    nb = jupytext.read(path)
    exercises: dict[str, Exercise] = {}
    unlabelled: list[Exercise] = []
    current: Exercise | None = None  # the exercise whose solution-start is open
    for cell in nb.cells:
        if cell.cell_type == "code":
            if current is not None:
                current.cells.append((cell.source, dict(cell.metadata)))
            continue
        text = cell.source
        for match in DIRECTIVE.finditer(text):
            name = match.group(2)
            argument = match.group(0)[len(match.group(1)) + len(name) + 2:].strip()
            if name == "exercise":
                exercise = Exercise(directive_label(text, match.start()), directive_body(text, match))
                if exercise.label:
                    exercises[exercise.label] = exercise
                else:
                    unlabelled.append(exercise)
            elif name in ("solution", "solution-start"):
                target = exercises.get(argument)
                if target is not None:
                    target.solutions += 1
                current = target if name == "solution-start" else None
            elif name == "solution-end":
                current = None
    return unlabelled + list(exercises.values())


def is_vacuous(test: ast.expr) -> bool:
    """An assert test that cannot fail whatever the cell computed: a constant or a non-empty
    tuple (``assert (x, "msg")``), an expression without a single name or call, or a comparison
    of an expression with itself (``x == x``)."""
    if isinstance(test, (ast.Constant, ast.Tuple)):
        return True
    if not any(isinstance(node, (ast.Name, ast.Call)) for node in ast.walk(test)):
        return True
    if isinstance(test, ast.Compare) and len(test.comparators) == 1:
        return ast.dump(test.left) == ast.dump(test.comparators[0])
    return False


def solution_problems(exercise: Exercise) -> list[str]:
    """What is missing from one exercise's solution, by the exercise rules (empty: none).

    1. Exactly one solution names the exercise.
    2. An exercise whose text asks for a computation (:data:`COMPUTATIONAL`) has a code cell in
       its solution that is executed (not tagged ``skip-execution``).
    3. Every code cell of a solution asserts something that can fail: at least one assert that
       runs whenever the cell runs (top level, or in a ``for``/``with`` body) and is not
       vacuous (:func:`is_vacuous`), and is not tagged ``skip-execution``. A cell that only
       prints or displays does not count, so a wrong answer in it would not fail the build.

    Whether an assert compares with an *independent* result (a closed form, a second method)
    rather than with a number typed from the output is a matter for review: no parser can
    tell ``assert x == 2`` written from a derivation from one written from a printout.
    """
    name = exercise.label or "(unlabelled exercise)"
    problems = []
    if not exercise.label:
        problems.append(f"{name}: an exercise needs a :label: for its solution to name")
    if exercise.solutions != 1:
        problems.append(f"{name}: {exercise.solutions} solutions name it, not one")
    executed = [src for src, meta in exercise.cells
                if "skip-execution" not in meta.get("tags", [])]
    asks = COMPUTATIONAL.search(exercise.text)
    if asks and not executed:
        problems.append(f"{name}: the exercise asks to {asks.group(0)!r}, "
                        "but its solution has no executed code cell")
    for index, (source, meta) in enumerate(exercise.cells):
        if "skip-execution" in meta.get("tags", []):
            problems.append(f"{name}, solution cell {index}: tagged skip-execution, so a wrong "
                            "answer in it would not fail the build")
        tree = ast.parse(python_source(source))
        real = [stmt for stmt in asserting_statements(tree.body) if not is_vacuous(stmt.test)]
        if not real:
            problems.append(f"{name}, solution cell {index}: no assert that can fail "
                            f"(top level or in a for/with body):\n{source}")
    return problems


@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_computational_solutions_are_executed_and_asserted(path):
    """Each exercise has one solution; one that asks for a computation is answered by an executed
    code cell; every code cell in a solution asserts its answer (see :func:`solution_problems`)."""
    exercises = read_exercises(path)
    assert len(exercises) == read_chapter(path).exercises
    problems = [p for exercise in exercises for p in solution_problems(exercise)]
    assert problems == [], "\n".join(problems)


SYNTHETIC = """---
jupytext:
  text_representation:
    extension: .md
    format_name: myst
kernelspec:
  display_name: Python 3
  language: python
  name: python3
---

## Exercises

```{exercise}
:label: ex-two

Compute $1 + 1$ with NumPy.
```

```{solution-start} ex-two
:class: dropdown
```

The sum of two ones.

```{code-cell} ipython3
total = np.add(1, 1)
CHECK
print(total)
```

```{solution-end}
```

```{exercise}
:label: ex-why

Why is the sum of two odd numbers even?
```

```{solution} ex-why
:class: dropdown

Write them $2a + 1$ and $2b + 1$; the sum is $2(a + b + 1)$.
```
"""


@pytest.mark.parametrize("check, complaint", [
    ("assert total == 2", None),
    ("for _ in range(2):\n    assert total == 1 + 1", None),
    ("", "no assert that can fail"),
    ("# assert total == 2", "no assert that can fail"),
    ("if False:\n    assert total == 2", "no assert that can fail"),
    ("assert True", "no assert that can fail"),
    ("assert (total == 3, 'a tuple is always true')", "no assert that can fail"),
    ("assert total == total", "no assert that can fail"),
    ("assert 1 + 1 == 2", "no assert that can fail"),
])
def test_the_solution_rule_fails_a_mutated_chapter(tmp_path, check, complaint):
    """The rule on a small chapter: a solution cell whose assert is removed, commented out,
    made unreachable or vacuous is reported; the proof exercise needs no code."""
    path = tmp_path / "synthetic.md"
    path.write_text(SYNTHETIC.replace("CHECK", check), encoding="utf-8")
    exercises = read_exercises(path)
    assert [e.label for e in exercises] == ["ex-two", "ex-why"]
    assert [len(e.cells) for e in exercises] == [1, 0]
    problems = [p for e in exercises for p in solution_problems(e)]
    if complaint is None:
        assert problems == []
    else:
        assert len(problems) == 1 and problems[0].startswith("ex-two, solution cell 0")
        assert complaint in problems[0]


def test_a_computational_exercise_without_code_fails(tmp_path):
    """Moving the code out of the solution, skipping its execution, or answering a computing
    exercise in prose only is reported; a second solution for one exercise too."""
    text = SYNTHETIC.replace("CHECK", "assert total == 2")
    outside = text.replace("```{solution-end}\n```\n", "").replace(
        "The sum of two ones.\n", "The sum of two ones.\n\n```{solution-end}\n```\n")
    skipped = text.replace("```{code-cell} ipython3\n", "```{code-cell} ipython3\n:tags: [skip-execution]\n\n")
    prose = text.replace("Why is the sum", "Compute why the sum")
    twice = text + "\n```{solution} ex-why\n:class: dropdown\n\nAgain.\n```\n"
    expected = {outside: "ex-two: the exercise asks to 'Compute'",
                skipped: "ex-two, solution cell 0: tagged skip-execution",
                prose: "ex-why: the exercise asks to 'Compute'",
                twice: "ex-why: 2 solutions name it"}
    for variant, complaint in expected.items():
        assert variant != text
        path = tmp_path / "synthetic.md"
        path.write_text(variant, encoding="utf-8")
        problems = [p for e in read_exercises(path) for p in solution_problems(e)]
        assert any(p.startswith(complaint) for p in problems), (complaint, problems)


def test_no_chapter_is_a_stored_notebook():
    """Chapters are MyST Markdown (no outputs); an .ipynb beside them would be built instead or stale."""
    assert not list((ROOT / "chapters").glob("*.ipynb")), "a notebook in chapters/"
    try:
        tracked = subprocess.run(["git", "ls-files", "*.ipynb"], cwd=ROOT, capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    assert tracked.stdout.split() == [], "no .ipynb is tracked: chapters are MyST Markdown"
    for path in CHAPTERS:
        assert path.is_file(), f"the toc lists {path.relative_to(ROOT)}, which does not exist"


def is_plotting_call(node: ast.AST) -> bool:
    """A call ``plotting.f(...)`` of a function that draws (returns a matplotlib Figure)."""
    if not (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
            and isinstance(node.func.value, ast.Name) and node.func.value.id == "plotting"):
        return False
    function = getattr(plotting, node.func.attr, None)
    return function is None or inspect.signature(function).return_annotation in (Figure, "Figure")


@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_figures_are_named_captioned_described_and_drawn_by_one_call(path):
    """A figure cell is one call of a rotors.book.plotting function, with a fig- name, a caption and
    alt text in its mystnb metadata; no plotting call draws an unnamed figure."""
    for cell in code_cells(jupytext.read(path)):
        tree = ast.parse(python_source(cell.source))
        draws = any(is_plotting_call(n) for n in ast.walk(tree))
        meta = cell.metadata.get("mystnb", {})
        figure = meta.get("figure")
        if not figure:
            assert not draws, f"an unnamed figure: {cell.source.strip()}"
            continue
        name = figure.get("name", "")
        assert re.fullmatch(r"fig-[a-z0-9-]+", name), f"figure name {name!r} must be fig-..."
        assert str(figure.get("caption", "")).strip(), f"figure {name} has no caption"
        assert str(meta.get("image", {}).get("alt", "")).strip(), f"figure {name} has no image: alt: text"
        assert len(tree.body) == 1 and isinstance(tree.body[0], ast.Expr) and is_plotting_call(tree.body[0].value), (
            f"figure {name}: the cell must be one call of a rotors.book.plotting function")


# --- theorems and asserts ----------------------------------------------------------------------


@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_every_theorem_is_labelled_proved_and_asserted(path):
    chapter = read_chapter(path)
    assert chapter.theorems, "a chapter states at least one theorem"
    by_cell: dict[int, list[str]] = {}
    for theorem in chapter.theorems:
        name = theorem.label or "(unlabelled)"
        assert theorem.label, "every theorem has a :label:"
        assert theorem.has_proof, f"theorem {name} has no {{prf:proof}} before its code cell"
        assert theorem.cell is not None, f"no code cell after theorem {name}"
        by_cell.setdefault(theorem.cell, []).append(name)
    for index, names in by_cell.items():
        report = check_cell(chapter.cells[index])
        exact = [n for n in names if n in EXACT]
        if exact:
            assert len(names) == 1 and report.exact_asserts >= 1, (
                f"{names}: a theorem checked by exact comparison has a cell of its own with "
                f"`assert lhs == rhs` on two different expressions:\n{chapter.cells[index]}")
            continue
        assert report.theorem_asserts >= len(names), (
            f"the first code cell after {', '.join(names)} needs a top-level "
            f"`assert symbolic.{CHECKER}(lhs, rhs)` on two different sides for each theorem:\n"
            f"{chapter.cells[index]}")


#: The one visible line of a folded check cell names its theorem by number: ``checked("5.2",
#: ...)`` or a literal "Theorem 5.2".
THEOREM_NUMBER = re.compile(r"""checked\(\s*["'](\d+)\.(\d+)["']|Theorem (\d+)\.(\d+)""")


@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_check_cells_name_their_own_theorem(path):
    """A check cell that prints "Theorem N.M" names the theorem it follows, numbered as the
    book numbers it (chapter N, the M-th theorem of the chapter); in a chapter whose check
    cells print such lines, every theorem's cell does."""
    chapter = read_chapter(path)
    match = re.match(r"(\d+)_", path.stem)
    if not match:
        return
    number = int(match.group(1))
    named = []
    for m, theorem in enumerate(chapter.theorems, start=1):
        found = THEOREM_NUMBER.search(chapter.cells[theorem.cell]) if theorem.cell is not None else None
        if found:
            groups = [g for g in found.groups() if g is not None]
            assert (int(groups[0]), int(groups[1])) == (number, m), (
                f"{theorem.label} is Theorem {number}.{m}, its cell says {found.group(0)}")
        named.append(bool(found))
    assert all(named) or not any(named), (
        "some check cells name their theorem and some do not: "
        + ", ".join(t.label for t, n in zip(chapter.theorems, named) if not n))


@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_every_identity_check_is_asserted(path):
    problems = []
    for index, source in enumerate(read_chapter(path).cells):
        problems += [f"code cell {index}, {p}" for p in check_cell(source).problems]
    assert problems == []


@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_a_near_miss_is_shown_rejected(path):
    assert sum(check_cell(source).near_misses for source in read_chapter(path).cells) >= 1, (
        f"a chapter shows at least one `assert not symbolic.{CHECKER}(...)`")


# --- running the chapter -----------------------------------------------------------------------


@dataclass
class Recorded:
    cell: int | None  # code cell of the call site (None: called from package code)
    line: int
    identical: bool
    result: bool


def recorded(executions: dict, path: Path) -> list[Recorded]:
    """Every is_identity call of the chapter's one recorded execution (fixture ``executions``:
    the archive's notebook run in a fresh kernel with the checker wrapped, ``tests/executions.py``)."""
    run = executions["chapters"][path.stem]
    assert run["failure"] is None, f"{path.stem} failed to execute:\n{run['failure']}"
    return [Recorded(**record) for record in run["records"]]


@pytest.mark.book
@pytest.mark.notebooks
@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_no_proof_compares_a_side_with_itself_and_every_check_runs(path, executions):
    """Executed: no proof or solution cell checks two sides SymPy has already made identical
    (such a check proves nothing), and every is_identity call site in the chapter runs."""
    chapter = read_chapter(path)
    records = recorded(executions, path)
    checked = chapter.proof_cells | chapter.solution_cells
    trivial = [r for r in records if r.identical and r.cell in checked]
    assert trivial == [], (
        "these calls compare two sides that are the same SymPy expression once built:\n"
        + "\n".join(f"code cell {r.cell}, line {r.line}: {chapter.cells[r.cell].splitlines()[r.line - 1].strip()}"
                    for r in trivial))
    ran = {(r.cell, r.line) for r in records}
    for index, source in enumerate(chapter.cells):
        for call in check_cell(source).calls:
            assert (index, call.lineno) in ran, f"code cell {index}, line {call.lineno}: never runs"
    for theorem in chapter.theorems:
        if theorem.label in EXACT:
            continue  # its `==` asserts ran with the cell (a failing one stops the run)
        assert any(r.cell == theorem.cell and r.result for r in records), theorem.label


@pytest.mark.book
@pytest.mark.parametrize("path", CHAPTERS, ids=IDS)
def test_chapter_executes_in_a_fresh_kernel(book, path):
    """The book build ran the chapter top to bottom in a kernel of its own (and the build fails
    on a cell that raises or warns): its executed notebook, from the build's cache, has every
    code cell executed, no error and nothing on stderr."""
    nb = book.executed(path)
    cells = [c for c in code_cells(nb) if c.source.strip()]
    assert cells and all(c.execution_count for c in cells), "a code cell was not executed"
    errors = [o for c in code_cells(nb) for o in c.outputs if o.output_type == "error"]
    assert errors == []
    stderr = [o for c in code_cells(nb) for o in c.outputs if o.get("name") == "stderr"]
    assert stderr == [], "cells must not write warnings or errors to stderr"
