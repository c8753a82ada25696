"""Local Sphinx extension: an answer box under every auto-checked exercise of the HTML pages.

In the book's build each checker of :mod:`thandle.exercises` displays, in its cell's
output, the exercise's check as data (``thandle/_page_checks.py``: a JSON *page spec* in
a ``<script type="application/json" class="thandle-exercise-spec">``, shown by nothing).
No chapter lists its exercises: every check call the book runs brings its own spec, with
the reference, tolerances and random points the Python check itself was given, so the
page and the Python check cannot disagree about what is right.

- On the pages that hold a spec this adds the answer boxes' script and style sheet
  (``answer-boxes/``, served from ``_static/``) and the expression parser they use
  (expr-eval, fetched from the npm registry by tools/fetch_assets.py into vendor/).
  The script builds each box (a labelled text field, a Check button, Enter works too, a
  Clear button, and a message announced to screen readers) in place of the spec, and
  offers ``window.thandleExercises.list()`` and ``.check(label, answer)``. Other pages
  load nothing of it. Without JavaScript nothing shows (no dead control).
- Every other builder (the PDF) drops the spec: the printed book has no answer boxes.
  This runs before tools/print_fixes.py, which would otherwise print a note for it.
- The kernels of the build are told to display the specs (``THANDLE_PAGE_EXERCISES=1``)
  by tools/execute_chapters.py, which fills the execution cache before Sphinx reads a page.
  (tests/book/test_answer_boxes.py fails if an exercise of the book has no spec.)
"""

from __future__ import annotations

from pathlib import Path

from compat import parallel_safe
from docutils import nodes
from execution_stamps import note_folder

PAGE_ENV = "THANDLE_PAGE_EXERCISES"  # thandle._page_checks.PAGE_ENV
SPEC_CLASS = "thandle-exercise-spec"  # thandle._page_checks.SPEC_CLASS
PARSER = "expr-eval.min.js"
SCRIPT = "thandle-exercises.js"
STYLE = "thandle-exercises.css"


def _is_spec(node) -> bool:
    return "html" in node.get("format", "").split() and SPEC_CLASS in node.astext()


def _place_specs(app, doctree, docname) -> None:
    """HTML: the spec goes last in its cell's output (after the checker's message).
    Any other builder: the spec goes, and the output block that held only it."""
    for raw in list(doctree.findall(nodes.raw)):
        if not _is_spec(raw):
            continue
        holder = raw.parent
        while holder is not None and not (
            isinstance(holder, nodes.container) and "cell_output" in holder.get("classes", [])
        ):
            holder = holder.parent
        if app.builder.format == "html":
            if holder is not None:
                block = _block_in(holder, raw)
                holder.remove(block)
                holder.append(block)
            continue
        block = _block_in(holder, raw) if holder is not None else raw
        block.parent.remove(block)


def _block_in(holder, node):
    """The child of ``holder`` that contains ``node``."""
    while node.parent is not holder:
        node = node.parent
    return node


def _add_scripts(app, pagename, templatename, context, doctree) -> None:
    if SPEC_CLASS in context.get("body", ""):
        # called from html-page-context, these add to this page only
        app.add_js_file(PARSER)
        app.add_js_file(SCRIPT)
        app.add_css_file(STYLE)


#: The answer boxes' script and style sheet, relative to the book's folder.
FILES = "answer-boxes"


def _note_files(app, docname: str, source: list[str]) -> None:
    """A page with an auto-checked exercise depends on the answer boxes' files, so that an
    edit of them rewrites the page (and Sphinx copies the new files into _static)."""
    if "thandle.exercises" in source[0]:
        note_folder(app, Path(app.srcdir) / FILES)


def setup(app):
    app.connect("source-read", _note_files)
    # Before print_fixes' handler (priority 500), which notes every other HTML output.
    app.connect("doctree-resolved", _place_specs, priority=400)
    app.connect("html-page-context", _add_scripts)
    return parallel_safe()
