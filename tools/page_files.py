"""Local Sphinx extension: the files a page needs besides its source.

- The chapter's execution stamp, ``_build/.chapter-stamps/<chapter>.stamp``, noted as a
  dependency of its page (``env.note_dependency``): Sphinx reads exactly the pages that
  tools/execute_chapters.py executed again, from the cache.
- The scripts and styles of the elements a page holds (:data:`ELEMENTS`, found by a marker in
  its HTML), from the book's ``_static/``; a page whose source holds one depends on its files.
  The static explorer (``<div class="thandle-static-explorer">``) is an ES module with its
  data; browsers refuse ES modules on a page opened from disk, where its fallback script then
  loads the same code as a classic script (tools/write_explorer_data.py). The 3D view
  (``<div class="thandle-flip3d">``, and in every explorer) loads three.js when it comes near
  the screen. An answer box goes where an exercise's page spec is (thandle/_page_checks.py):
  last in its cell's output in the HTML (:func:`_place_specs`); other builders drop the spec.
"""

from __future__ import annotations

from pathlib import Path

from compat import parallel_safe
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


def _place_specs(app, doctree, docname) -> None:
    """HTML: each page spec goes last in its cell's output (after the checker's message).
    Any other builder: the spec goes, and the output block that held only it."""
    for raw in list(doctree.findall(nodes.raw)):
        if "html" not in raw.get("format", "").split() or SPEC_CLASS not in raw.astext():
            continue
        holder = raw.parent
        while holder is not None and not (
            isinstance(holder, nodes.container) and "cell_output" in holder.get("classes", [])
        ):
            holder = holder.parent
        html = app.builder.format == "html"
        if html and holder is None:
            continue
        block = raw
        while holder is not None and block.parent is not holder:
            block = block.parent
        block.parent.remove(block)
        if html:
            holder.append(block)


def setup(app):
    app.connect("source-read", _note_files)
    # Before print_fixes' handler (priority 500), which notes every other HTML output.
    app.connect("doctree-resolved", _place_specs, priority=400)
    app.connect("html-page-context", _add_files)
    return parallel_safe()
