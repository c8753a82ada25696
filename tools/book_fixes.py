"""Local Sphinx extension: small fixes so the built pages load cleanly offline.

- sphinx-thebe 0.3 registers its inline configuration script twice under Jupyter
  Book 1, which makes the browser report "Identifier 'THEBE_JS_URL' has already been
  declared"; the duplicate is dropped from every page.
- pydata-sphinx-theme logs "Got invalid theme mode" on every page unless a default
  colour mode is set; the book uses the reader's system preference ("auto").
"""

from __future__ import annotations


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


def setup(app):
    app.connect("html-page-context", _fix_page)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
