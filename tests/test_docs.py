"""The usage examples in README.md and the preface are doctests, and give the outputs they show."""

from __future__ import annotations

import doctest

import pytest

from .conftest import ROOT


@pytest.mark.parametrize("name", ["README.md", "intro.md"])
def test_examples_give_the_outputs_they_show(name):
    text = (ROOT / name).read_text(encoding="utf-8")
    test = doctest.DocTestParser().get_doctest(text, {}, name, name, 0)
    assert test.examples, f"{name} has no example"
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    runner.run(test)
    assert runner.summarize(verbose=False).failed == 0
