"""Local Sphinx extension: the files a page needs besides its source.

- A chapter's execution stamp (``_build/.chapter-stamps/``) is a dependency of its page, so
  Sphinx reads exactly the pages that tools/execute_chapters.py executed again.
- The scripts and styles of the elements a page holds (:data:`ELEMENTS`, found by a marker in
  its HTML); a page whose source holds one depends on its files. The static explorer's ES
  module has a classic-script fallback for pages opened from disk (tools/write_explorer_data.py).
- The 3D view loads three.js when it comes near the screen. An answer box is drawn where an
  exercise's page spec is (thandle/_page_checks.py): last in its cell's output in the HTML
  (:func:`_place_specs`); other builders drop the spec.
"""

from __future__ import annotations

from pathlib import Path

from compat import PARALLEL_SAFE
from docutils import nodes

SPEC_CLASS = "thandle-exercise-spec"  # thandle._page_checks.SPEC_CLASS
EXPLORER = 'class="thandle-static-explorer"'
FLIP3D = 'class="thandle-flip3d"'

#: Per element: the markers of the page body (any one), the scripts (file, attributes), the
#: style sheets, and the word in a page's source with the folder of the files the page then
#: depends on.
ELEMENTS = (
    # before the explorer's module, which uses it
    ((FLIP3D, EXPLORER), (("thandle-flip3d.js", {"defer": "defer"}),), ("thandle-flip3d.css",), None),
    (
        (EXPLORER,),
        (("thandle-explorer.mjs", {"type": "module"}), ("thandle-explorer-fallback.js", {})),
        ("thandle-explorer.css",),
        ("thandle-static-explorer", "_build/explorer-data"),
    ),
    (
        (SPEC_CLASS,),
        (("expr-eval.min.js", {}), ("thandle-exercises.js", {})),
        ("thandle-exercises.css",),
        ("thandle.exercises", "answer-boxes"),
    ),
)


def _add_files(app, pagename, templatename, context, doctree) -> None:
    body = context.get("body", "")
    for markers, scripts, styles, _ in ELEMENTS:
        if any(marker in body for marker in markers):
            # called from html-page-context, these add to this page only
            for filename, attributes in scripts:
                app.add_js_file(filename, **attributes)
            for filename in styles:
                app.add_css_file(filename)


def _note_files(app, docname: str, source: list[str]) -> None:
    srcdir = Path(app.srcdir)
    paths = [srcdir / "_build" / ".chapter-stamps" / (Path(docname).name + ".stamp")]
    for *_, depends in ELEMENTS:
        if depends and depends[0] in source[0] and (srcdir / depends[1]).is_dir():
            paths += sorted((srcdir / depends[1]).iterdir())
    for path in paths:
        if path.is_file():
            app.env.note_dependency(str(path.resolve()))


def ancestors(node):
    """The node, its parent, and so on up to the document."""
    while node is not None:
        yield node
        node = node.parent


def _place_specs(app, doctree, docname) -> None:
    """HTML: each page spec goes last in its cell's output (after the checker's message).
    Any other builder: the spec goes, and the output block that held only it."""
    html = app.builder.format == "html"
    for raw in list(doctree.findall(nodes.raw)):
        if "html" not in raw.get("format", "").split() or SPEC_CLASS not in raw.astext():
            continue
        holder = next((n for n in ancestors(raw) if "cell_output" in n["classes"]), None)
        if html and holder is None:
            continue
        block = raw if holder is None else next(n for n in ancestors(raw) if n.parent is holder)
        block.parent.remove(block)
        if html:
            holder.append(block)


def setup(app):
    app.connect("source-read", _note_files)
    # Before print_fixes' handler (priority 500), which notes every other HTML output.
    app.connect("doctree-resolved", _place_specs, priority=400)
    app.connect("html-page-context", _add_files)
    return PARALLEL_SAFE
