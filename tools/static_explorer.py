"""Local Sphinx extension: load the static explorer on the pages that hold one.

A chapter places the no-kernel explorer with a plain HTML block in a markdown cell,
``<div class="thandle-static-explorer" data-a="3" data-b="4" ...>`` (in Jupyter that block
shows only its fallback text). On exactly those pages this adds the explorer's ES module
and style sheet, served from the book's own ``_static/`` folder (``html_static_path`` in
_config.yml: the modules from ``explorer/``, their data from ``_build/explorer-data``,
written by tools/write_explorer_data.py). Other pages load nothing of it.

Browsers refuse ES modules on a page opened from disk (``file://``), so a small inline
script loads ``thandle-explorer-classic.js``, the same code as one classic script, when the
module has not run by the time the page has loaded.

The 3D view of the tumbling handle goes on the pages that hold a
``<div class="thandle-flip3d">`` and on those with an explorer (which embeds one):
``thandle-flip3d.js`` (tools/write_explorer_data.py), a classic deferred script, so it runs
from disk too, before the explorer's module. It loads three.js's bundle
``thandle-three.js`` (tools/fetch_assets.py) only when a view comes near the screen.
Sphinx copies static files only when it writes some page, so each page that holds an
explorer notes the data files as a dependency (``env.note_dependency``): new data rewrites
those pages, and the new files reach ``_build/html/_static``.
"""

from __future__ import annotations

from pathlib import Path

from compat import parallel_safe
from execution_stamps import note_folder

MARKER = 'class="thandle-static-explorer"'
MODULE = "thandle-explorer.mjs"
STYLE = "thandle-explorer.css"
FLIP3D_MARKER = 'class="thandle-flip3d"'
FLIP3D_SCRIPTS = ("thandle-flip3d.js",)  # it loads thandle-three.js itself, when a view comes into sight
FLIP3D_STYLE = "thandle-flip3d.css"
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


def _add_flip3d(app, pagename, templatename, context, doctree) -> None:
    body = context.get("body", "")
    if FLIP3D_MARKER in body or MARKER in body:
        for script in FLIP3D_SCRIPTS:
            app.add_js_file(script, defer="defer")
        app.add_css_file(FLIP3D_STYLE)


def _add_explorer(app, pagename, templatename, context, doctree) -> None:
    if MARKER in context.get("body", ""):
        # called from html-page-context, these add to this page only
        app.add_js_file(MODULE, type="module")
        # the id keeps it apart from other inline scripts (book_fixes drops duplicates)
        app.add_js_file(None, body=FALLBACK, id="thandle-explorer-fallback")
        app.add_css_file(STYLE)


#: Written by tools/write_explorer_data.py (`make book`), relative to the book's folder.
DATA = "_build/explorer-data"


def _note_data(app, docname: str, source: list[str]) -> None:
    if "thandle-static-explorer" in source[0]:
        note_folder(app, Path(app.srcdir) / DATA)


def setup(app):
    app.connect("html-page-context", _add_flip3d)
    app.connect("source-read", _note_data)
    app.connect("html-page-context", _add_explorer)
    return parallel_safe()
