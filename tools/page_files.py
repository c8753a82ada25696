"""Local Sphinx extension: the files a page needs besides its source.

Sphinx reads a page again when its source or a file noted as its dependency
(``env.note_dependency``) changed. A chapter that tools/execute_chapters.py executed again
(a module or data file of ``thandle`` changed, not its source) has a new stamp,
``_build/.chapter-stamps/<chapter>.stamp``, which is a dependency of its page: Sphinx reads
exactly the re-executed pages again, from the cache.

Each page loads the scripts and styles of the elements it holds, found by a marker in its
HTML, served from the book's ``_static/`` (``html_static_path`` in _config.yml); other pages
load nothing of them. A page whose source holds an element depends on the element's files,
so that an edit of them rewrites the page and Sphinx copies them anew.

- The static explorer, placed by ``<div class="thandle-static-explorer" ...>`` in a markdown
  cell: its ES module (``explorer/``) and its data (``_build/explorer-data``, from
  tools/write_explorer_data.py). Browsers refuse ES modules on a page opened from disk, so an
  inline script loads the same code as a classic script when the module has not run by then.
- The 3D view of the tumbling handle (``<div class="thandle-flip3d">``, and in every
  explorer): a deferred classic script, which loads three.js when a view comes near the screen.
- The answer box of an auto-checked exercise. In the book's build each checker of
  :mod:`thandle.exercises` displays the exercise's check as a JSON *page spec* (a hidden
  ``<script class="thandle-exercise-spec">``; the fill's kernels run with
  ``THANDLE_PAGE_EXERCISES=1``), and the answer boxes' script (``answer-boxes/``, with the
  expression parser expr-eval from ``vendor/``) builds the box in its place. In the HTML
  the spec goes last in its cell's output; every other builder (the PDF) drops it.
"""

from __future__ import annotations

from pathlib import Path

from compat import parallel_safe
from docutils import nodes

SPEC_CLASS = "thandle-exercise-spec"  # thandle._page_checks.SPEC_CLASS
EXPLORER = 'class="thandle-static-explorer"'
FLIP3D = 'class="thandle-flip3d"'
FALLBACK = """
window.addEventListener("load", function () {
  if (window.thandleExplorer) return;
  var module = document.querySelector('script[type="module"][src*="thandle-explorer.mjs"]');
  if (!module) return;
  var script = document.createElement("script");
  script.src = module.src.replace(/thandle-explorer[.]mjs([?].*)?$/, "thandle-explorer-classic.js");
  document.head.appendChild(script);
});
"""

#: Per element: the markers of the page body (any one), the scripts (file, attributes; None:
#: the inline body), the style sheets, and the word in a page's source with the folder of
#: the files the page then depends on.
ELEMENTS = (
    # before the explorer's module, which uses it
    ((FLIP3D, EXPLORER), (("thandle-flip3d.js", {"defer": "defer"}),), ("thandle-flip3d.css",), None),
    (
        (EXPLORER,),
        (
            ("thandle-explorer.mjs", {"type": "module"}),
            (None, {"body": FALLBACK, "id": "thandle-explorer-fallback"}),
        ),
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
