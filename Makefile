# The two set-up commands of the README are `make book` and `make test`; each does
# all its own set-up on a fresh machine with Python 3.11 and make.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
ASSETS := vendor/.fetched
HTML   := _build/html
JOBS   ?= 2

.PHONY: book test lab explorer bench clean venv

venv: $(STAMP)

$(STAMP): requirements.lock pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements.lock
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $@

$(ASSETS): $(STAMP) tools/fetch_assets.py
	$(BIN)/python tools/fetch_assets.py vendor

# Strict: a Sphinx warning is an error, a failing cell fails the build. Executed
# notebooks are cached in _build/.jupyter_cache, so a second run is quick.
book: $(STAMP) $(ASSETS)
	$(BIN)/jupyter-book build --warningiserror --nitpick --keep-going --quiet .
	@echo "The book: $(CURDIR)/$(HTML)/index.html"

# Unit tests and doctests of thandle, nbval on every chapter (each notebook whole on
# one worker), checks of the built HTML and the browser tests.
test: book
	$(BIN)/python -m pytest -n $(JOBS) --dist loadfile \
	    --doctest-modules --nbval-lax --nbval-sanitize-with tests/sanitize.cfg \
	    thandle tests chapters

lab: $(STAMP)
	$(BIN)/jupyter lab --ip=127.0.0.1 --notebook-dir=chapters

explorer: $(STAMP)
	$(BIN)/python tools/serve_explorer.py

bench: $(STAMP) $(ASSETS)
	$(BIN)/python benchmarks/run_all.py

clean:
	rm -rf _build vendor
