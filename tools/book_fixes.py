"""Local Sphinx extension: small fixes so the built pages load cleanly offline.

- sphinx-thebe 0.3 registers its inline configuration script twice under Jupyter
  Book 1, which makes the browser report "Identifier 'THEBE_JS_URL' has already been
  declared"; the duplicate is dropped from every page.
- pydata-sphinx-theme logs "Got invalid theme mode" on every page unless a default
  colour mode is set; the book uses the reader's system preference ("auto").
- A chapter that builds a live ipywidgets explorer hides its output in the static page
  (cell tag ``remove-output``: a slider without a kernel would be a dead control), but
  myst-nb still embeds the widget state and the widget manager. On a page that shows
  no widget view they do nothing except fetch the manager's fonts, so they are dropped.
- Three extensions say nothing about parallel builds and sphinx-proof's domain cannot
  merge, so ``sphinx-build -j`` (``tools/jupyter_book_jobs.py``) would read serially or
  fail; for the HTML builder they are declared safe and the merge does nothing (see
  :data:`UNDECLARED_PARALLEL_SAFE`). The pages are byte for byte those of a serial build.
- myst-parser 3.0's ``eval-rst`` block (every API page is one) parses into a scratch
  document and moves the top-level nodes over, but the nodes below them still name the
  scratch document as theirs. Each pickled doctree then carries a second copy of the page:
  the API doctrees were 42.6 MB instead of 15.2 MB and took 2.7 s instead of 0.1 s to
  unpickle, which Sphinx does several times per page. :func:`_adopt_stray_nodes` points
  them back at the page's own document.
- pybtex looks its plugins up by scanning the entry points of every installed
  distribution, once per lookup: sphinxcontrib-bibtex makes 66 lookups per build, 0.7 s
  of the main process. :func:`_remember_pybtex_plugins` scans once per (group, name).
- autodoc reads each documented function's source (``inspect.getsource``, then parses it)
  to look for PEP 484 type comments, for autodoc and again for autosummary. The package
  has no type comments and the pages show no annotations (``autodoc_typehints: none``),
  so :func:`_skip_type_comments` disconnects that reader; the pages are byte for byte
  the same.
- Every page's sidebar is a titles-only table of contents of the whole book, which
  Sphinx makes by copying each document's entire table of contents (every section, and
  on the API pages every function) and then deleting all but the title and the
  toctrees in it, once per page: about a tenth of a build's processor time.
  :func:`_titles_only_from_cut_tocs` gives that step tables of contents already cut to
  what it keeps; the pages are byte for byte the same.
- sphinx-exercise keeps every exercise and solution node in the environment (its
  registry, for numbering and the solutions' titles): each exercise as a deep copy that
  still names its page's document as its own, each solution as the node in the page
  itself. Pickling the environment, which every read worker does to send it back and the
  build does to save it, then pickled each such page whole: 13.5 of the environment's
  14.8 MB. :func:`_detach_exercise_copies` keeps copies that belong to no document;
  nothing reads their document or parent, and the pages are byte for byte the same.
"""

from __future__ import annotations

import functools


def _fix_page(app, pagename, templatename, context, doctree) -> None:
    if not context.get("default_mode"):
        context["default_mode"] = "auto"
    scripts = context.get("script_files")
    if not scripts:
        return
    seen, unique = set(), []
    for script in scripts:
        # The duplicate differs only in filename None versus "" (no file, inline body).
        key = (script.filename or "", script.priority, tuple(sorted(script.attributes.items())))
        if key not in seen:
            seen.add(key)
            unique.append(script)
    scripts[:] = unique
    if WIDGET_VIEW not in context.get("body", ""):
        scripts[:] = [s for s in scripts if not _is_widget_script(s)]


WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
WIDGET_FILES = ("require.js", "embed-amd.js")


def _is_widget_script(script) -> bool:
    filename = (script.filename or "").rsplit("/", 1)[-1]
    return (
        filename in WIDGET_FILES
        or script.attributes.get("type") == "application/vnd.jupyter.widget-state+json"
    )


#: Extensions that declare nothing about parallel builds, so Sphinx falls back to a serial
#: read of the whole book. For the HTML builder each is safe: sphinx-multitoc-numbering
#: swaps ``TocTreeCollector.assign_section_numbers`` (run in the main process after the
#: read), sphinx-mathjax-offline only copies MathJax, and sphinx-jupyterbook-latex acts
#: for the LaTeX builder only.
UNDECLARED_PARALLEL_SAFE = ("sphinx_multitoc_numbering", "sphinx-mathjax-offline", "sphinx_jupyterbook_latex")


def _merge_nothing(domain, docnames, otherdata) -> None:
    return None


def _declare_parallel_safe(app) -> None:
    if app.builder.format != "html":
        return
    from sphinx_proof.domain import ProofDomain

    # sphinx-proof 0.2 declares parallel reading safe but its domain keeps no data of its
    # own (the proofs live in env.proof_list, merged by its env-merge-info handler), and
    # Sphinx's base class refuses to merge: nothing to merge is the right answer.
    ProofDomain.merge_domaindata = _merge_nothing
    for name in UNDECLARED_PARALLEL_SAFE:
        extension = app.extensions.get(name)
        if extension is not None:
            extension.parallel_read_safe = True
            extension.parallel_write_safe = True


def _adopt_stray_nodes(app, doctree) -> None:
    from docutils import nodes

    for node in doctree.findall(nodes.Node):
        if getattr(node, "_document", None) not in (None, doctree):
            node._document = doctree


def _detach_exercise_copies(app, doctree) -> None:
    registry = getattr(app.env, "sphinx_exercise_registry", {})
    for entry in registry.values():
        if entry["docname"] == app.env.docname:
            entry["node"] = copy = entry["node"].deepcopy()
            for node in copy.findall():
                node._document = None


def _remember_pybtex_plugins() -> None:
    import functools

    import pybtex.plugin

    scan = pybtex.plugin.entry_points
    if hasattr(scan, "remembered"):  # done already in this process
        return

    @functools.cache
    def remembered(group, name):
        return tuple(scan(group=group) if name is None else scan(group=group, name=name))

    def entry_points(*, group, name=None):
        return remembered(group, name)

    entry_points.remembered = remembered
    pybtex.plugin.entry_points = entry_points


#: The listener of sphinx.ext.autodoc.type_comment (Sphinx 7.4), which autodoc always loads.
TYPE_COMMENT_READER = ("autodoc-before-process-signature", "sphinx.ext.autodoc.type_comment")


def _skip_type_comments(app) -> None:
    event, module = TYPE_COMMENT_READER
    if getattr(app.config, "autodoc_typehints", None) != "none":
        return  # no autodoc, or annotations are shown: a type comment may be what they show
    for listener in list(app.events.listeners.get(event, [])):
        if getattr(listener.handler, "__module__", "") == module:
            app.disconnect(listener.id)


def _cut_to_toctrees(node):
    """A copy of ``node`` (part of a table of contents) with only the branches that hold a
    toctree, or None if it holds none."""
    from sphinx import addnodes

    if isinstance(node, addnodes.toctree):
        return node.deepcopy()
    kept = [cut for child in node.children if (cut := _cut_to_toctrees(child)) is not None]
    if not kept:
        return None
    copy = node.copy()
    copy.extend(kept)
    return copy


def _cut_toc(toc):
    """``toc`` with each top-level entry cut to its title and the branches to its toctrees:
    all that a titles-only toctree keeps of it."""
    copy = toc.copy()
    for entry in toc.children:
        cut = entry.copy()
        cut.extend(child.deepcopy() for child in entry.children[:1])
        cut.extend(kept for child in entry.children[1:] if (kept := _cut_to_toctrees(child)) is not None)
        copy.append(cut)
    return copy


#: Cut tables of contents per environment (a build's :class:`BuildEnvironment`), made
#: once after reading, before the pages are written (and inherited by the writers).
_CUT_TOCS: dict[int, dict] = {}


def _cut_every_toc(app, env) -> None:
    _CUT_TOCS.clear()
    _CUT_TOCS[id(env)] = {name: _cut_toc(toc) for name, toc in env.tocs.items()}


def _titles_only_from_cut_tocs() -> None:
    """Wrap Sphinx's ``_entries_from_toctree`` so that a titles-only call reads the cut tables
    of contents: what it deletes from each copy is then not copied at all."""
    from sphinx.environment.adapters import toctree

    original = toctree._entries_from_toctree
    if getattr(original, "reads_cut_tocs", False):
        return

    @functools.wraps(original)
    def entries(env, prune, titles_only, *args, **kwargs):
        cut = _CUT_TOCS.get(id(env))
        if not titles_only or cut is None:
            return original(env, prune, titles_only, *args, **kwargs)
        full, env.tocs = env.tocs, cut
        try:
            return original(env, prune, titles_only, *args, **kwargs)
        finally:
            env.tocs = full

    entries.reads_cut_tocs = True
    toctree._entries_from_toctree = entries


def setup(app):
    _remember_pybtex_plugins()
    _titles_only_from_cut_tocs()
    app.connect("env-updated", _cut_every_toc)
    app.connect("builder-inited", _skip_type_comments)
    # After myst-nb's own html-page-context handler, which adds the per-page scripts.
    app.connect("html-page-context", _fix_page, priority=900)
    app.connect("builder-inited", _declare_parallel_safe)
    # Last of the doctree-read handlers, just before Sphinx pickles the doctree.
    app.connect("doctree-read", _adopt_stray_nodes, priority=900)
    app.connect("doctree-read", _detach_exercise_copies)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
