# Book configuration (Jupyter Book 1). `make book` builds it strictly: every Sphinx
# warning is an error and a failing cell fails the build.
title: "The Spinning T-Handle: Lagrangian Mechanics and Rigid-Body Motion"
author: The thandle developers
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [".*", "**/.*", _build, vendor, tests, benchmarks, binder, tools, thandle, README.md, CONTRIBUTING.md, CHANGELOG.md]

execute:
  execute_notebooks: cache
  cache: _build/.jupyter_cache
  timeout: 300
  allow_errors: false
  stderr_output: remove

parse:
  myst_enable_extensions: [amsmath, dollarmath, colon_fence, deflist, substitution]

bibtex_bibfiles:
  - chapters/references.bib

# The repository that holds the book, set here and nowhere else by whoever publishes it
# (README, "Publishing the book"): the Binder and live-code launch buttons and the
# repository button derive from it. While it is empty the pages show none of them
# (tools/book_fixes.py turns the repository button on once it is set).
repository:
  url: ""
  branch: main

launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: https://mybinder.org
  thebe: true

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  home_page_in_navbar: true
  favicon: chapters/images/favicon.svg
  # The licences (LICENSE has both texts).
  extra_footer: |
    <p>Text and figures: <a href="https://creativecommons.org/licenses/by/4.0/">CC BY 4.0</a>.
    Code (the thandle package and the code cells): MIT licence.
    To cite it, use the file CITATION.cff that comes with its source.</p>

# The PDF (`make pdf`): Sphinx's LaTeX writer with XeLaTeX, so the Unicode of the
# chapters (arrows, Greek letters in code) needs no special handling.
latex:
  latex_engine: xelatex
  use_jupyterbook_latex: true
  latex_documents:
    targetname: thandle-book.tex

sphinx:
  local_extensions:
    compat: tools/
    book_fixes: tools/
    page_files: tools/
    api_reference: tools/
    print_fixes: tools/
  extra_extensions:
    - sphinx-mathjax-offline
    - sphinx_exercise
    - sphinx_proof
    - sphinx.ext.autodoc
    - sphinx.ext.autosummary
    - sphinx.ext.napoleon
  config:
    nitpicky: true
    # The API pages' primary sidebar: the theme's, drawn without copying every page's
    # table of contents (_templates/sbt-sidebar-nav-api.html says why it is the same).
    templates_path: [_templates]
    html_sidebars:
      "api/*": [navbar-logo.html, icon-links.html, search-button-field.html, sbt-sidebar-nav-api.html]
    # The one list of references that cannot resolve: the docstrings of thandle name
    # objects of numpy, scipy, sympy, mpmath, matplotlib, ipywidgets and IPython, whose
    # inventories would come from their websites (intersphinx); the build is offline.
    nitpick_ignore_regex:
      - [ "py:.*", "~?(numpy|scipy|sympy|mpmath|matplotlib|ipywidgets|IPython)(\\..*)?" ]
    # MathJax 3 ships with sphinx-mathjax-offline; the widget manager and RequireJS
    # are fetched from the npm registry by `make book` into vendor/ (never a CDN).
    # The static explorer's modules (explorer/) and the data thandle writes for them
    # at build time (_build/explorer-data) are served from _static/ too.
    mathjax_path: mathjax/tex-chtml.js
    # The exercises' answer boxes (answer-boxes/, tools/page_files.py) too.
    html_static_path: [vendor, explorer, _build/explorer-data, answer-boxes]
    nb_ipywidgets_js:
      require.js: {}
      embed-amd.js: {}
    html_show_sourcelink: false
    latex_additional_files: [tools/latex/bbm.sty]
    # The index is made by makeindex (TeX Live's own); Debian's xindy lacks the language
    # modules Sphinx asks it for ("LANG/GENERAL/LATIN9-LANG.XDY has no value").
    latex_use_xindy: false
    # No domain indices in the PDF: sphinx-proof's index links its entries to labels it
    # writes under the document name "None" (one undefined reference per theorem).
    latex_domain_indices: false
    # The PDF: an animation cell's output is HTML only; the LaTeX builder takes it (after
    # every image and text format) so that tools/print_fixes.py can print its first frame.
    nb_mime_priority_overrides:
      - [latex, text/html, 55]
    # One block per stream: how a kernel splits stdout into chunks depends on timing.
    nb_merge_streams: true
    bibtex_reference_style: author_year
    # API reference (tools/api_reference.py writes the pages): numpydoc sections read by
    # napoleon. Parameter and return types stay text (use_param/use_rtype off): they are
    # shapes and units such as "ndarray (3,)" or "float, s", not cross-reference targets.
    napoleon_google_docstring: false
    napoleon_numpy_docstring: true
    napoleon_use_param: false
    napoleon_use_rtype: false
    napoleon_custom_sections: [[Attributes, params_style]]
    autodoc_typehints: none
    autodoc_member_order: bysource
    autodoc_preserve_defaults: true
    autosummary_generate: false
