"""Local Sphinx extension: small fixes so the built pages load cleanly offline, and build fast.

- :func:`_fix_page`: sphinx-thebe 0.3 registers its inline script twice under Jupyter Book 1
  (the browser: "Identifier 'THEBE_JS_URL' has already been declared"); pydata-sphinx-theme
  logs "Got invalid theme mode" without a default mode (the reader's, "auto"); a page that
  shows no widget view (a live explorer's output is removed: it would be a dead control) loses
  the widget state and manager myst-nb still embeds.
- :func:`_repository_buttons`: the repository, Binder and live-code buttons only when
  ``repository.url`` of ``_config.yml`` is set; without it they would lead nowhere.
- :func:`_adopt_stray_nodes`: myst-parser's ``eval-rst`` block (every API page) leaves nodes
  pointing at a scratch document, so each pickled doctree carried a second copy of the page.
- :func:`_remove_stale_pages`: Sphinx never deletes the page of a removed or renamed chapter.
- :data:`GC_THRESHOLDS`: a build makes millions of objects that live until it ends, which the
  default thresholds walk again and again (the book's Sphinx step: 21.5 s instead of 27.2 s).
"""

from __future__ import annotations

import gc
from pathlib import Path

from compat import PARALLEL_SAFE, script_identity


def _fix_page(app, pagename, templatename, context, doctree) -> None:
    if not context.get("default_mode"):
        context["default_mode"] = "auto"
    scripts = context.get("script_files")
    if not scripts:
        return
    unique = {}  # the duplicate differs only in filename None versus "" (no file, inline body)
    for script in scripts:
        unique.setdefault(script_identity(script), script)
    scripts[:] = unique.values()
    if WIDGET_VIEW not in context.get("body", ""):
        scripts[:] = [s for s in scripts if not _is_widget_script(s)]


WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
WIDGET_FILES = ("require.js", "embed-amd.js")
WIDGET_STATE = "application/vnd.jupyter.widget-state+json"


def _is_widget_script(script) -> bool:
    filename, _, attributes = script_identity(script)
    return filename.rsplit("/", 1)[-1] in WIDGET_FILES or ("type", WIDGET_STATE) in attributes


def _adopt_stray_nodes(app, doctree) -> None:
    for node in doctree.findall():
        node.document = doctree


def _repository_buttons(app, config) -> None:
    options = config.html_theme_options
    if options.get("repository_url"):
        options["use_repository_button"] = True
    else:
        options["launch_buttons"] = {}


def _remove_stale_pages(app, exception) -> None:
    if exception is not None or app.builder.format != "html":
        return
    pages = {app.builder.get_target_uri(docname) for docname in app.env.found_docs}
    outdir = Path(app.outdir)
    for folder in {Path(page).parent for page in pages} - {Path(".")}:
        for written in (outdir / folder).glob("*.html"):
            if written.relative_to(outdir).as_posix() not in pages:
                written.unlink()


#: Collection thresholds of the build (Python's defaults: 700, 10, 10).
GC_THRESHOLDS = (100_000, 50, 100)


def setup(app):
    gc.set_threshold(*GC_THRESHOLDS)
    app.connect("build-finished", _remove_stale_pages)
    app.connect("config-inited", _repository_buttons)
    # After myst-nb's own html-page-context handler, which adds the per-page scripts.
    app.connect("html-page-context", _fix_page, priority=900)
    # Last of the doctree-read handlers, just before Sphinx pickles the doctree.
    app.connect("doctree-read", _adopt_stray_nodes, priority=900)
    return PARALLEL_SAFE
