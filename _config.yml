# Jupyter Book 1 configuration for Rotors (see ../shared/design.md).
title: "Rotors: 3D rotation, from complex numbers to quaternions"
author: The Rotors developers
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns:
  - _build
  - .venv
  - ".*"
  - "**/.*"
  - "**.ipynb_checkpoints"
  - notebooks
  - mutants
  - README.md
  - tests
  - benchmarks
  - src

execute:
  execute_notebooks: force   # every build runs every chapter
  timeout: 120
  allow_errors: false
  stderr_output: error       # anything a cell writes to stderr (warnings) fails the build
  run_in_temp: false

# The bibliography (chapters/bibliography.md): Jupyter Book loads sphinxcontrib-bibtex when
# this key is present; the path is relative to the book's root.
bibtex_bibfiles:
  - chapters/references.bib

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - dollarmath
    - substitution

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: true
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: ""
  colab_url: ""
  thebe: false

repository:
  url: ""

sphinx:
  extra_extensions:
    - sphinx_proof
    - sphinx_exercise
    - sphinx_togglebutton
    - sphinx-mathjax-offline
    - sphinx.ext.autodoc
    - sphinx.ext.napoleon
  config:
    # The API appendix (chapters/api.md): numpydoc sections by napoleon; no type hints in the
    # signatures and plain-text types in the fields, since ArrayLike and friends have no target
    # without intersphinx (the book loads nothing from the internet).
    autodoc_typehints: none
    autodoc_member_order: bysource
    napoleon_google_docstring: false
    napoleon_numpy_docstring: true
    napoleon_use_param: false
    napoleon_use_rtype: false
    napoleon_use_ivar: true
    # Docstrings name numpy and matplotlib objects (numpy.unwrap, matplotlib.figure.Figure);
    # without intersphinx they have no target, and are shown as plain names.
    nitpick_ignore_regex:
      - ["py:.*", "(numpy|matplotlib|scipy|sympy)(\\..*)?"]
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    nb_merge_streams: true
    numfig: true
    html_show_sourcelink: false
    html_theme_options:
      search_bar_text: "Search the book…"
      use_download_button: true
      use_fullscreen_button: true
    suppress_warnings: []
