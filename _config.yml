# Jupyter Book 1.x configuration: https://jupyterbook.org/en/stable/customize/config.html
title: "Chaotic bouncing, reproduced"
author: "The bouncing-book project, rebuilding a thesis on chaotic bouncing spring-mass systems"
copyright: "2026"
logo: ""

# Only pages listed in _toc.yml are built (keeps README, tests and stray notebooks out).
only_build_toc_files: true
exclude_patterns: [".venv/*", "_build/*", "_vendor/*", ".pytest_cache/*", ".ruff_cache/*", ".ci/*", "book/_ext/*", "tests/*", "benchmarks/*", "README.md", "**.ipynb_checkpoints"]

execute:
  # Cached execution for quick local rebuilds; `make book` clears the cache
  # whenever bouncing/ or requirements.txt change, since jupyter-cache only
  # watches the notebooks themselves. CI builds from a clean cache.
  execute_notebooks: cache
  cache: "_build/.jupyter_cache"
  timeout: 900
  allow_errors: false
  raise_on_error: true

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist

bibtex_bibfiles:
  - book/references.bib

html:
  favicon: book/favicon.png
  use_issues_button: false
  use_repository_button: false
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: jupyterlab
  thebe: false

sphinx:
  local_extensions:
    unique_scripts: book/_ext
    thesis_numbers: book/_ext
    reveal_anchor: book/_ext
    thesis_search: book/_ext
    status_words: book/_ext
    pdf_link: book/_ext
  extra_extensions:
    - sphinx.ext.autodoc
    - sphinx.ext.napoleon   # renders the package's numpydoc docstrings
    - sphinx.ext.viewcode   # source links from the API reference
    - sphinx_design
  config:
    # A figure's or table's identity is the thesis number it rebuilds, which
    # its caption leads with; the book does not number them again.
    numfig: false
    autodoc_member_order: bysource
    autodoc_typehints: none
    autodoc_default_options:
      members: true
      show-inheritance: false
    napoleon_google_docstring: false
    napoleon_numpy_docstring: true
    napoleon_use_param: false
    napoleon_use_rtype: false
    napoleon_preprocess_types: false
    napoleon_use_ivar: true
    # Parameter types are descriptions ("ndarray", "array_like", "float or
    # None", {"rk4", "exact"}), not references; every py: reference in prose
    # must still resolve.
    nitpick_ignore_regex:
      - ["py:class", "([a-z_][a-z0-9_ ]*|None|Path|matplotlib\\..*|xarray\\..*|\\{.*|.*\\}|\".*|.*\"|\\(.*|.*\\))"]
    # text/markdown outputs (the comparison tables) are parsed as MyST, so they
    # can be numbered {list-table}s
    nb_render_markdown_format: myst
    # warnings a library prints on stderr are for the build log, not the reader
    nb_output_stderr: remove
    # the explorer's sliders live only in a running notebook; the static site
    # loads no widget scripts (and nothing from a CDN)
    nb_ipywidgets_js: {}
    bibtex_reference_style: author_year
    bibtex_default_style: plain
    html_show_copyright: false
    html_context:
      default_mode: light
    # MathJax served from the site itself (fetched by `make book`), not a CDN
    html_extra_path: ["_vendor"]
    mathjax_path: ../mathjax/tex-chtml.js
    suppress_warnings: []
