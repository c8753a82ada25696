"""pytest plugin: reuse nbval's run of each chapter instead of running it again.

Loaded by the repository's root ``conftest.py``. Under nbval (``--nbval-lax``) each
chapter runs once in a kernel held by its ``IPyNbFile`` collector. nbval has no public
API for code of ours to run in that kernel: this plugin reads nbval's cell items and their
notebook's kernel only through the functions of ``tools/compat.py``, verified for the nbval
version it guards (checked when the plugin loads). The plugin:

0. starts the chapters' kernels from a fork server (``tools/kernel_forkserver.py``), as the
   book's build does; ``THANDLE_FRESH_KERNELS=1`` starts them from nothing;

1. logs that run in ``_build/executions.log`` (one ``nbval`` line per notebook), so
   `make test` can print how many times each chapter executed;
2. records the fresh text outputs of every code cell into
   ``_build/nbval-outputs/<chapter>.json`` once the notebook's last cell ran::

       {"chapter": "chapters/05-noether.ipynb",
        "cells": [{"index": 3, "id": "a1b2", "tags": ["nbval-check-output"],
                   "text": "True\\n", "error": null}, ...]}

   ``index`` is the cell's position in ``notebook.cells`` (markdown included),
   ``text`` the concatenated stream and ``text/plain`` outputs, ``error``
   ``"EName: value"`` if the cell raised;
3. runs *probes* in the live kernel after a given cell (default: the last): extra
   pytest items inserted among the notebook's own items (same worker under ``--dist loadfile``, same kernel,
   before nbval stops it). Any plugin or conftest provides them by implementing the
   hook ``pytest_nbval_probes(path, notebook)`` which returns a list of
   :class:`Probe`; each probe's ``code`` is executed in the kernel and its
   ``check(text, fresh)`` is called with the probe's text output and the fresh outputs
   of item 2 (raise ``AssertionError`` to fail). A probe that raises in the kernel
   fails with the traceback.

A harness that executes a chapter some other way should log it with
:func:`log_execution` (``from execute_chapters import log_execution``) so the count
stays honest.
"""

from __future__ import annotations

import json
import os
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TOOLS = ROOT / "tools"
sys.path.insert(0, str(TOOLS))

from compat import nbval_cell, nbval_notebook, nbval_outputs, run_in_nbval_kernel  # noqa: E402
from execute_chapters import BUILD, log_execution  # noqa: E402

OUTPUTS = BUILD / "nbval-outputs"


@dataclass
class Probe:
    """Code run in a chapter's kernel after its last cell, and a check of its output."""

    name: str
    code: str
    check: Callable[[str, dict], None] | None = None
    timeout: float = 120.0
    #: Run right after the code cell at this index of ``notebook.cells`` (markdown
    #: cells counted); None: after the last cell.
    after_cell: int | None = None
    meta: dict = field(default_factory=dict)


class _Hooks:
    @pytest.hookspec
    def pytest_nbval_probes(self, path, notebook):
        """Return a list of Probe to run in the kernel of notebook ``path`` after its last cell."""


def pytest_addhooks(pluginmanager) -> None:
    pluginmanager.add_hookspecs(_Hooks)


_SERVER = []


def pytest_configure(config) -> None:
    """Under nbval, fork the chapters' kernels from a server that has imported the libraries.

    One server for the run, started by the main process (pytest-xdist's workers inherit its
    address). A forked kernel could hide one thing a fresh one shows: a submodule used as an
    attribute that only the server imported; ``tests/book/test_chapter_imports.py`` checks
    every chapter for that.
    """
    nbval = config.getoption("nbval", False) or config.getoption("nbval_lax", False)
    if not nbval:
        return
    from compat import check_versions

    check_versions(("nbval", "jupyter_client"))
    if os.environ.get("THANDLE_FRESH_KERNELS") == "1" or hasattr(config, "workerinput"):
        return
    from kernel_forkserver import ForkServer, use_forked_kernels

    use_forked_kernels()
    _SERVER.append(ForkServer())


def pytest_unconfigure(config) -> None:
    while _SERVER:
        _SERVER.pop().close()


#: Per nbval notebook collector (``IPyNbFile``): the fresh outputs of its cells so far, and
#: its last cell item. Kept here, not as attributes of nbval's objects.
_FRESH: dict = {}
_LAST_CELL: dict = {}


def _chapter(file_node) -> str:
    path = Path(str(file_node.fspath)).resolve()
    try:
        return str(path.relative_to(ROOT))
    except ValueError:
        return str(path)


#: Metadata keys of outputs that only the book's run displays: myst-nb glue (moved out of
#: the page) and the exercises' page specs (thandle/_page_checks.py, for the answer boxes).
BOOK_ONLY_OUTPUTS = ("scrapbook", "thandle-exercise-spec")


def _text_of(outputs) -> tuple[str, str | None]:
    """Printed stdout and plain-text results (stderr, where warnings go, and the outputs of
    :data:`BOOK_ONLY_OUTPUTS` left out), and the error."""
    text, error = [], None
    for out in outputs or ():
        kind = out.get("output_type")
        if kind == "stream" and out.get("name", "stdout") == "stdout":
            text.append(out.get("text", ""))
        elif kind in ("execute_result", "display_data"):
            if any(key in (out.get("metadata") or {}) for key in BOOK_ONLY_OUTPUTS):
                continue
            text.append(out.get("data", {}).get("text/plain", "") + "\n")
        elif kind == "error":
            error = f"{out.get('ename')}: {out.get('evalue')}"
    return "".join(text), error


def _cell_index(notebook, cell) -> int:
    for index, candidate in enumerate(notebook.cells):
        if candidate is cell:
            return index
    return -1


class ProbeItem(pytest.Item):
    """Runs one probe's code in the notebook's still-running nbval kernel."""

    def __init__(self, *, probe: Probe, **kwargs):
        super().__init__(**kwargs)
        self.probe = probe

    def runtest(self) -> None:
        try:
            outputs, raised = run_in_nbval_kernel(self.parent, self.probe.code, self.probe.timeout)
        except RuntimeError as stopped:
            raise RuntimeError(f"kernel of {_chapter(self.parent)} is not running") from stopped
        if raised is not None:
            raise AssertionError(f"probe {self.probe.name} raised in the kernel:\n{raised}")
        self._check(outputs)

    def _check(self, outputs) -> None:
        text, _ = _text_of(outputs)
        if self.probe.check is not None:
            self.probe.check(text, _FRESH.get(self.parent, {}))

    def reportinfo(self):
        return self.parent.fspath, 0, f"{_chapter(self.parent)}::probe {self.probe.name}"


@pytest.hookimpl(trylast=True)
def pytest_collection_modifyitems(session, config, items) -> None:
    """Mark each notebook's last cell and put its probes after their cells."""
    by_file: dict = {}
    for item in items:
        if nbval_cell(item) is not None:
            by_file.setdefault(item.parent, []).append(item)
    after: dict = {}  # nbval cell item -> probe items to run right after it
    for parent, cells in by_file.items():
        _LAST_CELL[parent] = cells[-1]
        notebook = nbval_notebook(parent)
        probes = [
            p
            for group in config.hook.pytest_nbval_probes(path=Path(str(parent.fspath)), notebook=notebook)
            for p in (group or [])
        ]
        index_of = {_cell_index(notebook, nbval_cell(c)): c for c in cells}
        for probe in probes:
            anchor = index_of.get(probe.after_cell, cells[-1]) if probe.after_cell is not None else cells[-1]
            after.setdefault(anchor, []).append(
                ProbeItem.from_parent(parent, name=f"probe {probe.name}", probe=probe)
            )
    result = []
    for item in items:
        result.append(item)
        result.extend(after.get(item, ()))
    items[:] = result


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_call(item):
    if nbval_cell(item) is None:
        yield
        return
    parent = item.parent
    if parent not in _FRESH:
        _FRESH[parent] = {"chapter": _chapter(parent), "cells": []}
        log_execution(_chapter(parent), "nbval")
    yield
    text, error = _text_of(nbval_outputs(item))
    cell = nbval_cell(item)
    _FRESH[parent]["cells"].append(
        {
            "index": _cell_index(nbval_notebook(parent), cell),
            "id": cell.get("id", ""),
            "tags": list(cell.get("metadata", {}).get("tags", [])),
            "text": text,
            "error": error,
        }
    )
    if _LAST_CELL.get(parent) is item:
        OUTPUTS.mkdir(parents=True, exist_ok=True)
        (OUTPUTS / (Path(_chapter(parent)).stem + ".json")).write_text(json.dumps(_FRESH[parent], indent=1))


def book_outputs(path: Path) -> list[dict]:
    """Text outputs of the book's run of notebook ``path``, from the execution cache.

    Same shape as the ``cells`` of ``_build/nbval-outputs/<chapter>.json``. Raises
    KeyError if the cache holds no run of the notebook as it is now (run `make book`).
    """
    import nbformat
    from execute_chapters import book_config
    from jupyter_cache import get_cache

    cache = get_cache(str(book_config()["cache"]))
    notebook = nbformat.read(str(path), as_version=4)
    _, merged = cache.merge_match_into_notebook(notebook)
    rows = []
    for index, cell in enumerate(merged.cells):
        if cell.cell_type == "code":
            text, error = _text_of(cell.get("outputs", []))
            rows.append(
                {
                    "index": index,
                    "id": cell.get("id", ""),
                    "tags": list(cell.get("metadata", {}).get("tags", [])),
                    "text": text,
                    "error": error,
                }
            )
    return rows


def determinism_probe(path: Path, tag: str = "nbval-check-output") -> Probe:
    """A probe that compares the text of the cells tagged ``tag`` between nbval's run
    and the book's run (the execution cache): two runs, no third one."""

    def check(_text: str, fresh: dict) -> None:
        try:
            rows = book_outputs(path)
        except KeyError:
            raise AssertionError(
                f"the execution cache holds no run of {path.name} as it is now: run `make book` first"
            ) from None
        book = {row["index"]: row["text"] for row in rows if tag in row["tags"]}
        now = {row["index"]: row["text"] for row in fresh.get("cells", []) if tag in row["tags"]}
        different = [i for i in book if book[i] != now.get(i)]
        assert not different, "\n".join(
            f"cell {i} differs between the book's run and nbval's run:\n"
            f"  book:  {book[i]!r}\n  nbval: {now.get(i)!r}"
            for i in different
        )

    return Probe("determinism", "", check)
