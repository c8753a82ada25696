# The two set-up commands of the README are `make book` and `make test`; each does
# all its own set-up on a fresh machine with Python 3.11 and make.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
ASSETS := vendor/.fetched
EXPLORER_DATA := _build/explorer-data/thandle-explorer-data.mjs
HTML   := _build/html
JOBS   ?= 2
# Processes of `make book` (kernels filling the execution cache, then Sphinx workers):
# one more than JOBS, the cores, since each kernel and Sphinx's main process leave a core
# idle part of the time.
BUILD_JOBS ?= $(shell expr $(JOBS) + 1)
# Python keeps the bytecode of thandle, tools and tests in __pycache__ (ignored by git)
# even where the environment asks it not to, so that no process compiles them again.
unexport PYTHONDONTWRITEBYTECODE

.PHONY: book fill check lint pdf test lab explorer bench compare binder-check clean venv

venv: $(STAMP)

$(STAMP): requirements.lock pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements.lock
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $@

$(ASSETS): $(STAMP) tools/fetch_assets.py
	$(BIN)/python tools/fetch_assets.py vendor

# The static explorer's constants and region map, written from thandle itself (the pages
# that hold an explorer note these files as dependencies: tools/page_files.py).
$(EXPLORER_DATA): $(STAMP) tools/write_explorer_data.py tools/print_fixes.py $(wildcard explorer/*.mjs thandle/*.py thandle/plotting/*.py)
	$(BIN)/python tools/write_explorer_data.py $(dir $@)

# Jupyter Book's Sphinx configuration, written from _config.yml by `jupyter-book config
# sphinx` (conf.py is not tracked: .gitignore).
conf.py: _config.yml $(STAMP)
	$(BIN)/jupyter-book config sphinx . > /dev/null

# Sphinx as `make book` and `make pdf` run it: strict (a warning is an error), the local
# extensions of tools/ importable, and no kernel allowed (THANDLE_REFUSE_KERNELS): every
# chapter comes from the execution cache that tools/execute_chapters.py filled, else the
# build fails (see tools/kernel_forkserver.py).
SPHINX_ENV := PYTHONPATH=$(CURDIR)/tools$(if $(PYTHONPATH),:$(PYTHONPATH)) JUPYTER_PATH=$(CURDIR)/tools/jupyter THANDLE_REFUSE_KERNELS=1

# The book. tools/execute_chapters.py executes every stale chapter ($(BUILD_JOBS) at a time)
# into the execution cache (_build/.jupyter_cache); a chapter is stale when its source, a
# thandle module it imports or a data file of that module's package changed
# (tools/chapter_deps.py). The explorer's data is written meanwhile, on the core that the fill
# leaves idle while its kernel server imports the libraries. Then Sphinx reads and writes the
# pages with $(BUILD_JOBS) processes.
book: $(STAMP) $(ASSETS) conf.py
	@$(MAKE) --no-print-directory -j2 fill $(EXPLORER_DATA)
	$(SPHINX_ENV) $(BIN)/sphinx-build -b html -j $(BUILD_JOBS) -W --keep-going -q -d _build/.doctrees . $(HTML)
	@echo "The book: $(CURDIR)/$(HTML)/index.html"

fill: $(STAMP) conf.py
	$(BIN)/python tools/execute_chapters.py --jobs $(BUILD_JOBS)

# The whole book as one PDF (Jupyter Book's LaTeX builder, XeLaTeX; needs Debian's TeX
# Live, see README), strict like the HTML, with its own output and doctree folders
# (_build/pdf). The PDF is copied to _build/latex and into the HTML site, where every
# page's download button links it (from the next `make book` on). LATEXMKOPTS=-xelatex:
# latexmk's XeLaTeX passes write .xdv files and xdvipdfmx makes the PDF once, at the end.
pdf: $(STAMP) $(ASSETS) $(EXPLORER_DATA) fill
	@mkdir -p _build/latex $(HTML)
	$(SPHINX_ENV) LATEXMKOPTS=-xelatex $(BIN)/jupyter-book build --builder pdflatex --path-output _build/pdf \
	    --warningiserror --nitpick --keep-going --quiet .
	cp _build/pdf/_build/latex/thandle-book.pdf _build/latex/thandle-book.pdf
	cp _build/latex/thandle-book.pdf $(HTML)/thandle-book.pdf
	@echo "The PDF: $(CURDIR)/$(HTML)/thandle-book.pdf"

# The fast loop while editing the package: its doctests and tests/unit. Needs only
# the venv (no book build, no browser), under a minute. Without nbval (-p no:nbval): no
# test here runs a notebook, and importing it (nbformat, jsonschema) costs each process a second.
check: $(STAMP)
	$(BIN)/python -m pytest -q -n $(JOBS) -p no:nbval --doctest-modules thandle tests/unit

# ruff: lint and format check of the Python code (configured in pyproject.toml).
lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

# Everything: lint, the strict build, then one pytest run of what `make check` runs (the
# doctests of thandle, tests/unit), nbval on every chapter (each notebook whole on one
# worker), checks of the built HTML and the browser tests (tests/book): in one run, the
# package's CPU-bound tests fill the time the book's tests spend waiting. When TeX Live
# is there, the PDF is built while the tests run (it keeps one core busy, the tests
# leave it idle while browsers and kernels wait): the HTML pages link it
# (THANDLE_PDF_COMING=1), and the tests that need it wait for _build/pdf.status; its
# log is _build/pdf.log. Without TeX Live the PDF tests skip (CI installs it and sets
# THANDLE_REQUIRE_PDF=1). Every execution of a chapter (book, nbval) is logged in
# _build/executions.log; the harness's checks of the exercises and of determinism run
# as probes in nbval's kernel (tests/book/exercise_probes.py), so a chapter runs twice;
# the last step prints the counts and fails above two.
HAVE_TEX := $(shell command -v xelatex)
PDF_COMING := $(if $(HAVE_TEX),1,0)

test: lint
	@mkdir -p _build && rm -f _build/executions.log _build/pdf.status
	THANDLE_PDF_COMING=$(PDF_COMING) $(MAKE) --no-print-directory book
	@if [ "$(PDF_COMING)" = 1 ]; then \
	    echo "make test: building the PDF beside the tests (log: _build/pdf.log)"; \
	    ( $(MAKE) --no-print-directory pdf > _build/pdf.log 2>&1; echo $$? > _build/pdf.status ) & \
	fi; \
	THANDLE_PDF_COMING=$(PDF_COMING) $(BIN)/python -m pytest -n $(JOBS) --dist loadfile \
	    --doctest-modules --nbval-lax --nbval-sanitize-with tests/sanitize.cfg \
	    thandle tests/unit tests/book chapters; status=$$?; \
	wait; \
	if [ "$(PDF_COMING)" = 1 ] && [ "$$(cat _build/pdf.status)" != 0 ]; then \
	    echo "make test: the PDF build failed; the end of _build/pdf.log:"; tail -n 40 _build/pdf.log; status=1; \
	fi; \
	$(BIN)/python tests/book/count_executions.py --max 2 || status=1; \
	exit $$status

# Jupyter refuses to run as root (containers, CI) unless told it may.
ALLOW_ROOT := $(if $(filter 0,$(shell id -u)),--allow-root)

lab: $(STAMP)
	$(BIN)/jupyter lab --ip=127.0.0.1 --notebook-dir=chapters $(ALLOW_ROOT)

# The explorer chapter as a Voila app on 127.0.0.1 (Voila prints the URL; EXPLORER_PORT, or
# the next free port after it). Only cell outputs are shown (Voila strips the code), the
# kernel runs in chapters/ like every chapter's, images are the only files served, and a
# failing cell shows no traceback. Outputs appear as their cells finish.
EXPLORER_PORT ?= 8866
explorer: $(STAMP)
	cd chapters && $(abspath $(BIN))/voila 18-explorer.ipynb --no-browser --port=$(EXPLORER_PORT) \
	    --Voila.ip=127.0.0.1 --Voila.root_dir=$(CURDIR)/chapters \
	    '--VoilaConfiguration.file_allowlist=.*\.(png|jpg|gif|svg)' \
	    --VoilaConfiguration.show_tracebacks=False --VoilaConfiguration.progressive_rendering=True

# What Binder does, here: a fresh venv from binder/ alone executes every chapter.
# (CI also runs it inside `make test`, via THANDLE_BINDER_CHECK=1.)
binder-check:
	$(PYTHON) tests/book/check_binder.py

bench: $(STAMP) $(ASSETS)
	$(BIN)/python benchmarks/run_all.py

# Cold `make book` and `make check` of BASE against HEAD, alternated (benchmarks/compare.py);
# COMPARE="--test --parts" adds one `make test` each and the speed-only parts.
compare: $(STAMP) $(ASSETS)
	$(BIN)/python benchmarks/compare.py $(BASE) $(COMPARE)

clean:
	rm -rf _build vendor conf.py
