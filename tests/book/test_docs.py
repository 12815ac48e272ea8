"""The examples in the docstrings, README.md and the preface give exactly the outputs they show,
and the documented commands build the book as strictly as they promise."""

from __future__ import annotations

import doctest
import importlib
import pkgutil
import re
import tomllib
from pathlib import Path

import pytest
import yaml

import rotors

from ..conftest import ROOT, is_mutant_copy, makefile_build_flags

#: The only doctest option anywhere: line breaks in long arrays may differ. No NUMBER (it lets
#: wrong digits, -0. and errors of a few percent pass) and no ELLIPSIS (it hides output).
EXACT = doctest.NORMALIZE_WHITESPACE

MODULES = sorted(m.name for m in pkgutil.walk_packages(rotors.__path__, "rotors."))


def failures(test: doctest.DocTest) -> list[str]:
    runner = doctest.DocTestRunner(optionflags=EXACT, verbose=False)
    out: list[str] = []
    runner.run(test, out=out.append)
    return out


@pytest.mark.parametrize("name", ["README.md", "src/README.md", "intro.md"])
def test_examples_give_the_outputs_they_show(name):
    text = (ROOT / name).read_text(encoding="utf-8")
    test = doctest.DocTestParser().get_doctest(text, {}, name, name, 0)
    assert test.examples, f"{name} has no example"
    assert failures(test) == []


def test_every_module_with_examples_is_where_pytest_collects_doctests():
    """Every module of the package that has examples lies under ``src/rotors`` (a testpath,
    where ``--doctest-modules`` collects them); mutmut's copies of a function are left out
    (see conftest.py)."""
    documented = []
    for module in MODULES:
        mod = importlib.import_module(module)
        tests = [t for t in doctest.DocTestFinder().find(mod)
                 if t.examples and not is_mutant_copy(t.name)]
        if tests:
            documented.append(module)
            assert Path(mod.__file__).resolve().is_relative_to(ROOT / "src" / "rotors"), module
    assert "rotors.book._player" in documented and "rotors.planar" in documented


def test_public_functions_have_examples():
    for module in ("rotors.planar", "rotors.rodrigues", "rotors.quaternion", "rotors.book.compare",
                   "rotors.symbolic"):
        mod = importlib.import_module(module)
        for name in mod.__all__:
            obj = getattr(mod, name)
            if not callable(obj):  # a documented constant (none is exported today)
                continue
            assert ">>> " in (obj.__doc__ or ""), f"{module}.{name} has no example"


def test_pytest_runs_doctests_exactly():
    """The docstring examples run once, as pytest's own doctest items (``--doctest-modules`` on
    ``src/rotors``, every module of the package, the book's included), with no option beyond
    whitespace: no NUMBER (it lets wrong digits, -0. and errors of a few percent pass), no
    ELLIPSIS (it hides output)."""
    config = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["pytest"]["ini_options"]
    assert config["doctest_optionflags"].split() == ["NORMALIZE_WHITESPACE"]
    assert "--doctest-modules" in config["addopts"].split()
    assert "src/rotors" in config["testpaths"]


def test_make_book_builds_with_every_strict_flag():
    """`make book` and the tests' build share the Makefile's JB_FLAGS; those must stay strict.
    They read only the changed pages (no --all): the outputs come from the execution cache,
    which is keyed on the package and fails a cell's error as a fresh execution would."""
    flags = makefile_build_flags()
    for flag in ("-W", "-n", "--keep-going"):
        assert flag in flags, f"JB_FLAGS lacks {flag}"
    config = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))
    assert config["execute"]["execute_notebooks"] == "cache"
    assert config["execute"]["allow_errors"] is False
    assert config["sphinx"]["local_extensions"]["rotors_cache"] == "_ext"
    assert config["sphinx"]["config"]["nb_execution_raise_on_error"] is True
    assert flags[flags.index("--builder") + 1] == "html"
    makefile = (ROOT / "Makefile").read_text(encoding="utf-8")
    recipe = re.search(r"^book:.*\n((?:\t.*\n)+)", makefile, flags=re.M).group(1)
    assert re.search(r"jupyter-book build \. \$\(JB_FLAGS\)\s*$", recipe, flags=re.M), recipe
