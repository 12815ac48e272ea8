# Rotors: two commands do everything on a fresh machine (see README.md).
#   make book   build the HTML book into _build/html, every chapter executed
#   make test   lint (ruff, mypy), then the whole test suite on every core (wheel tests
#               included; the same examples every run)
#   make quick  the fast loop while changing the package: its tests and doctests, no book
#   make fuzz   the property tests with fresh random examples and a larger budget
#   make bundle-check  the book's notebook archive, set up in a fresh venv and run, as a reader would
#   make mutants  mutation testing of src/rotors against the fast tests; prints the score
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
# The build flags: tests/conftest.py reads this line, so the tests build the book exactly so.
# No --all: a build reads and writes only the pages that changed, their outputs from the
# execution cache (_ext/rotors_cache.py: keyed on the package; after a build that warned, every
# page again). `make clean book` builds from scratch.
JB_FLAGS := -W -n --keep-going --builder html

.PHONY: book test quick fuzz lint notebooks bundle-check pdf lab lab-check bench mutants clean venv

venv: $(STAMP)

$(STAMP): requirements.txt pyproject.toml package.json package-lock.json
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements.txt
	npm ci --no-audit --no-fund --ignore-scripts --loglevel=error  # plotly.js's 3D bundle
	touch $(STAMP)

book: $(STAMP)
	$(BIN)/jupyter-book build . $(JB_FLAGS)
	@echo "Open _build/html/index.html in a browser."

# ruff (pycodestyle and pyflakes, lines of at most 100 in src/) and mypy (strict on the
# library), configured in pyproject.toml
lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/mypy

# pytest-xdist, one worker per core; a module's tests stay on one worker (its module fixtures,
# the PDF for one, are built once), but for the browser checks, one class per page, so the
# pages are shared out (one Chromium a worker); the session's book build and the one chapter
# execution are shared by the workers (tests/conftest.py: shared_once).
TEST_JOBS ?= logical
FAST_TESTS := -m "not book and not notebooks and not browser and not wheel"

test: lint
	$(BIN)/python -m pytest -n $(TEST_JOBS) --dist loadscope

quick: $(STAMP)
	HYPOTHESIS_PROFILE=quick $(BIN)/python -m pytest -n $(TEST_JOBS) $(FAST_TESTS)

# Fresh random examples (hypothesis profile "fuzz", tests/conftest.py): a failure prints how to
# add the example it found to the tests with @example(...).
FUZZ_TESTS = $(shell grep -rl --include='test_*.py' '@given' tests)

fuzz: $(STAMP)
	HYPOTHESIS_PROFILE=fuzz $(BIN)/python -m pytest -n $(TEST_JOBS) $(FAST_TESTS) $(FUZZ_TESTS)

# The notebooks are exported by the book build (_ext/notebook_export.py: plain Jupyter Markdown,
# numbered as the book), so this target copies the files the download menus offer.
notebooks: book
	rm -rf notebooks && mkdir notebooks
	cp _build/html/_sources/chapters/*.ipynb notebooks/
	@echo "Notebooks (inputs only, the files the book's download menu offers) written to notebooks/."

# The archive the book offers (rotors-notebooks.zip: every notebook, the wheel, the pins, a README),
# unpacked in a temporary folder, installed in a fresh venv from its own files, every notebook run.
bundle-check: book
	$(BIN)/python _ext/bundle_check.py _build/html/rotors-notebooks.zip

# The whole book as one PDF: the single-page HTML build, printed by Debian's Chromium once
# MathJax has typeset every formula (see _ext/book_pdf.py for why not LaTeX).
pdf: $(STAMP)
	$(BIN)/jupyter-book build . $(filter-out --builder html,$(JB_FLAGS)) --builder singlehtml
	$(BIN)/python _ext/book_pdf.py _build/singlehtml _build/pdf/rotors.pdf .

# JupyterLab opens the MyST chapters as notebooks (jupytext) and renders their theorem boxes,
# exercises and references (jupyterlab-myst, pinned in requirements.txt).
lab: lab-check
	$(BIN)/jupyter lab chapters

# (labextension list marks jupyterlab-myst 2.7.0 "X" against JupyterLab 4.6 for a package its
# bundle does not share; it loads and renders: tests/test_notebooks_export.py opens a chapter.)
lab-check: $(STAMP)
	$(BIN)/jupyter labextension list 2>&1 | sed "s/\x1b\[[0-9;]*m//g" | grep -E "jupyterlab-myst v[0-9.]+ enabled"

bench: $(STAMP)
	$(BIN)/python benchmarks/speed.py
	$(BIN)/python benchmarks/proofs.py
	$(BIN)/python benchmarks/build_time.py

# mutmut keeps its results in mutants/ and re-tests only what changed since the last run;
# `rm -rf mutants` for a run from scratch (about 4,700 mutants at 40-65 a minute on 2 cores,
# so one to two hours; a re-run after new tests takes 10-15 minutes, most of it mapping tests). The score is printed per module; below
# MUTANT_MIN percent killed the target fails.
mutants: $(STAMP)
	$(BIN)/python tests/mutation_score.py --retest
	HYPOTHESIS_PROFILE=mutants $(BIN)/mutmut run --max-children $(MUTANT_JOBS) > mutants.log 2>&1 \
		|| { tail -30 mutants.log; exit 1; }
	$(BIN)/python tests/mutation_score.py --min $(MUTANT_MIN)

MUTANT_JOBS ?= 2
MUTANT_MIN  ?= 95

clean:
	rm -rf _build notebooks .pytest_cache mutants mutants.log
