"""Shared fixtures: the book is built once per session, into a temporary folder."""

from __future__ import annotations

import json
import os
import re
import shlex
import subprocess
import sys
import time
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, settings

# The same result every run: `make test`, CI and a plain `pytest` draw the same examples every
# time (derandomize: a seed from each test's name) and replay no example saved by an earlier run
# (no database), so a run cannot fail by the luck of the draw; 200 examples a property. The
# fast loop (`make quick`, the package alone) draws fewer of the same kind. `make fuzz` draws
# fresh examples, many more, and keeps what it finds in .hypothesis/ (see FUZZ_HINT). No
# per-example deadline anywhere: a loaded 2-core machine must not turn slowness into failures.
settings.register_profile("repeatable", deadline=None, derandomize=True, database=None,
                          max_examples=200)
settings.register_profile("quick", deadline=None, derandomize=True, database=None,
                          max_examples=50)
settings.register_profile("fuzz", deadline=None, max_examples=1000,
                          suppress_health_check=[HealthCheck.too_slow])
# `make mutants`: the same examples for every mutant, and no example database carried between
# mutants, so a mutant's verdict does not depend on the order in which they ran.
settings.register_profile("mutants", deadline=None, derandomize=True, database=None)
PROFILE = os.environ.get("HYPOTHESIS_PROFILE") or "repeatable"
settings.load_profile(PROFILE)

FUZZ_HINT = """\
make fuzz found a failing example: Hypothesis printed it above ("Failing test case:
test_name(arg=...)"). To keep it in the suite for good, add it above the test's @given,
  from hypothesis import example
  @example(arg=...)    # the values exactly as printed
  @given(...)
  def test_name(arg): ...
(or apply the patch Hypothesis wrote, `git apply .hypothesis/patches/<file>.patch`, which adds
the same line), run the test alone (pytest tests/<folder>/<file>.py::test_name) to see it fail,
fix the code, and run `make fuzz` again. Until then Hypothesis keeps the example in
.hypothesis/ and replays it first in every `make fuzz`."""

ROOT = Path(__file__).resolve().parents[1]
ARCHIVE = "rotors-notebooks.zip"  # the book's archive of every notebook, the wheel and the pins


@dataclass(frozen=True)
class Book:
    html: Path
    log: str
    returncode: int
    seconds: float

    @property
    def cache(self) -> Path:
        """The jupyter-cache the build executed the chapters into (see ``_ext/rotors_cache.py``)."""
        folders = sorted((self.html.parent / ".jupyter_cache").glob("rotors-*/"))
        if len(folders) != 1:
            raise RuntimeError(f"expected one keyed jupyter-cache, found {folders}")
        return folders[0]

    def executed(self, source: Path):
        """The notebook the build executed for a page's source, with its outputs."""
        from jupyter_cache import get_cache

        cache = get_cache(str(self.cache))
        for record in cache.list_cache_records():
            if Path(record.uri).resolve() == source.resolve():
                return cache.get_cache_bundle(record.pk).nb
        raise LookupError(f"the book build executed no notebook for {source}")


@pytest.fixture(autouse=True)
def caches_emptied_under_mutmut():
    """Under mutmut (which sets MUTANT_UNDER_TEST) the package's caches (of built formulas, of
    parsed sequences) start empty for each test: mutmut maps each function to the tests that
    call it, and a hit in a cache filled by an earlier test would hide the call."""
    if "MUTANT_UNDER_TEST" in os.environ:
        for name, module in list(sys.modules.items()):
            if name == "rotors" or name.startswith("rotors."):
                for value in list(vars(module).values()):
                    if callable(getattr(value, "cache_clear", None)) and str(
                            getattr(value, "__module__", "")).startswith("rotors"):
                        value.cache_clear()
    yield


@pytest.fixture(autouse=True)
def random_draws_of_the_test_alone(request):
    """A test module's ``RNG`` starts afresh for each test, from a seed made of the test's name:
    a test draws the same numbers whichever tests ran before it, alone, in any order or in any
    subset (mutmut runs only the tests that reach a mutant)."""
    module = request.module
    if isinstance(getattr(module, "RNG", None), np.random.Generator):
        name = f"{module.__name__.rsplit('.', 1)[-1]}::{request.node.name}"
        module.RNG = np.random.default_rng(zlib.crc32(name.encode()))
    yield


@pytest.fixture(autouse=True)
def oracle_digits_kept():
    """A test that changes mpmath's working precision must restore it (``mpmath.workdps``): the
    oracles' digits would otherwise depend on which tests ran before, and a run that reuses the
    imported modules (mutmut runs pytest twice in one process) would see fewer of them."""
    mpmath = sys.modules.get("mpmath")
    before = mpmath.mp.dps if mpmath is not None else None
    yield
    if mpmath is not None and mpmath.mp.dps != before:
        after, mpmath.mp.dps = mpmath.mp.dps, before
        pytest.fail(f"the test left mpmath.mp.dps at {after} (it was {before}): use mpmath.workdps")


def toc_files() -> list[str]:
    """Every document in _toc.yml, root first, as paths without suffix."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [toc["root"]]
    for part in toc.get("parts", []):
        files += [chapter["file"] for chapter in part["chapters"]]
    files += [chapter["file"] for chapter in toc.get("chapters", [])]
    return files


def chapter_sources() -> list[Path]:
    return [ROOT / f"{name}.md" for name in toc_files() if re.match(r"chapters/\d\d_", name)]


def makefile_build_flags() -> list[str]:
    """The flags `make book` passes to jupyter-book: the Makefile's JB_FLAGS line, the one source."""
    text = (ROOT / "Makefile").read_text(encoding="utf-8")
    lines = re.findall(r"^JB_FLAGS\s*:?=(.*)$", text, flags=re.M)
    if len(lines) != 1:
        raise RuntimeError(f"the Makefile must define JB_FLAGS exactly once, found {len(lines)}")
    return shlex.split(lines[0])


def shared_once(tmp_path_factory: pytest.TempPathFactory, name: str, compute) -> dict:
    """``compute(folder)`` (a JSON-able dict) once per test run, shared by every xdist worker.

    Each worker's session fixture calls this; the first to take the lock computes into a folder
    of the run's temporary root (the parent of the workers' own folders under xdist), the others
    wait for it and read the stored result. So the book is built once however many workers ask.
    A computation that raises stores nothing, and the next worker tries again.
    """
    import fcntl

    root = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        root = root.parent
    folder = root / name
    with open(root / f"{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        done = folder / "result.json"
        if done.is_file():
            return json.loads(done.read_text(encoding="utf-8"))
        folder.mkdir(exist_ok=True)
        result = compute(folder)
        done.write_text(json.dumps(result), encoding="utf-8")
        return result


def build_book(out: Path) -> dict:
    """Build the whole book into ``out`` as `make book` does: the return code, log and seconds."""
    jupyter_book = Path(sys.executable).with_name("jupyter-book")
    cmd = [str(jupyter_book), "build", str(ROOT), "--path-output", str(out), *makefile_build_flags()]
    start = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    return {"html": str(out / "_build" / "html"), "log": proc.stdout + proc.stderr,
            "returncode": proc.returncode, "seconds": time.perf_counter() - start}


@pytest.fixture(scope="session")
def book(tmp_path_factory: pytest.TempPathFactory) -> Book:
    """The whole book, built once per test run as `make book` does, every chapter executed (in
    a fresh kernel each, into a new jupyter-cache: nothing is reused from an earlier run).

    ``ROTORS_BUILT_BOOK=<folder>`` reuses a book already built there (``<folder>/_build/html``,
    its log in ``<folder>/build.log`` if any), so that one test can be rerun without a build."""
    if os.environ.get("ROTORS_BUILT_BOOK"):
        folder = Path(os.environ["ROTORS_BUILT_BOOK"])
        log = folder / "build.log"
        return Book(folder / "_build" / "html", log.read_text() if log.is_file() else "", 0, 0.0)
    built = shared_once(tmp_path_factory, "book", build_book)
    print(f"\nbook built in {built['seconds']:.1f} s")
    return Book(Path(built["html"]), built["log"], built["returncode"], built["seconds"])


@pytest.fixture(scope="session")
def executions(book: Book, tmp_path_factory: pytest.TempPathFactory) -> dict:
    """Every notebook of the book's archive executed once per test run, from the unpacked
    archive outside the repository, each in a fresh kernel with the proof recorder installed
    (``tests/executions.py``): the proof-recorder tests and the archive test read this one run."""
    from .executions import execute_chapters

    def compute(folder: Path) -> dict:
        import zipfile

        with zipfile.ZipFile(book.html / ARCHIVE) as archive:
            archive.extractall(folder / "bundle")
        return {"unpacked": str(folder / "bundle" / "rotors-notebooks"),
                "chapters": execute_chapters(folder, folder / "bundle" / "rotors-notebooks")}

    return shared_once(tmp_path_factory, "executions", compute)


def pytest_terminal_summary(terminalreporter, exitstatus, config) -> None:
    """Under `make fuzz`, a failure comes with how to keep its example in the suite."""
    if PROFILE == "fuzz" and terminalreporter.stats.get("failed"):
        terminalreporter.write_line("")
        terminalreporter.write_line(FUZZ_HINT)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Under mutmut (`make mutants`), leave out the chapter-rule tests: they read the chapters'
    text and never call the package, so they cannot kill a mutant, and a chapter being written
    on another branch must not stop the mutation run.

    mutmut's copies of a mutated function (``x_f__mutmut_1``, ..., ``x_f__mutmut_orig``) carry
    its docstring, and pytest would collect each as one more doctest of ``f`` (run through the
    trampoline, they test the same thing as ``f``'s own): those copies are left out always (the
    names exist only in mutmut's tree), which makes a checker mutant's tests 20 s shorter."""
    items[:] = [item for item in items if not is_mutant_copy(item.name)]
    if "MUTANT_UNDER_TEST" in os.environ:
        items[:] = [item for item in items if item.path.name != "test_chapters.py"]


def is_mutant_copy(name: str) -> bool:
    """Whether a test or doctest name is that of one of mutmut's copies of a function."""
    return "__mutmut_" in name
