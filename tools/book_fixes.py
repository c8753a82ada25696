"""Local Sphinx extension: small fixes so the built pages load cleanly offline, and build fast.

- sphinx-thebe 0.3 registers its inline configuration script twice under Jupyter Book 1
  (the browser reports "Identifier 'THEBE_JS_URL' has already been declared"): the
  duplicate is dropped. pydata-sphinx-theme logs "Got invalid theme mode" unless a default
  colour mode is set: the book uses the reader's ("auto").
- A live ipywidgets explorer's output is hidden in the static page (``remove-output``: a
  slider without a kernel would be a dead control), but myst-nb still embeds the widget
  state and manager; on a page that shows no widget view they are dropped.
- The repository, Binder and live-code buttons are shown only when ``repository.url`` of
  ``_config.yml`` is set (:func:`_repository_buttons`): without it they would lead nowhere.
- myst-parser's ``eval-rst`` block (every API page is one) leaves the nodes below its
  top-level ones pointing at a scratch document, so each pickled doctree carried a second
  copy of the page: :func:`_adopt_stray_nodes` sets every node's ``document`` to the page's.
- Sphinx never deletes the page of a removed or renamed chapter: :func:`_remove_stale_pages`
  deletes each ``.html`` that no source document of the book writes.
- :data:`GC_THRESHOLDS` (``gc.set_threshold``, before Sphinx starts its workers): a build
  makes millions of objects that live until it ends, which the default thresholds of the
  garbage collector walk again and again (the book's Sphinx step: 21.5 s instead of 27.2 s).
"""

from __future__ import annotations

import gc
from pathlib import Path

from compat import parallel_safe, script_identity


def _fix_page(app, pagename, templatename, context, doctree) -> None:
    if not context.get("default_mode"):
        context["default_mode"] = "auto"
    scripts = context.get("script_files")
    if not scripts:
        return
    seen, unique = set(), []
    for script in scripts:
        # The duplicate differs only in filename None versus "" (no file, inline body).
        key = script_identity(script)
        if key not in seen:
            seen.add(key)
            unique.append(script)
    scripts[:] = unique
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
    return parallel_safe()
