"""tools/book_fixes.py: the pages' doctrees carry no second copy of a scratch document."""

from __future__ import annotations

import pickle
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))

import book_fixes  # noqa: E402


def _parsed(text: str):
    from docutils.frontend import get_default_settings
    from docutils.parsers.rst import Parser
    from docutils.utils import new_document

    document = new_document("<test>", get_default_settings(Parser))
    Parser().parse(text, document)
    return document


def test_nodes_parsed_in_a_scratch_document_are_adopted_by_the_page():
    """myst-parser's eval-rst parses into a scratch document and moves its top nodes over;
    the nodes below still name the scratch document, so the pickled page carries a copy of
    it. After the fix every node names the page's own document, and the pickle shrinks."""
    page = _parsed("A page.")
    scratch = _parsed("* a *list* with **marks**\n* and ``code`` in it\n\nA paragraph with *emphasis*.\n")
    page.extend(scratch.children)  # what myst-parser's render_restructuredtext does
    assert any(node.document is scratch for node in page.findall())
    before = len(pickle.dumps(page))
    book_fixes._adopt_stray_nodes(None, page)
    assert all(node.document is page for node in page.findall())
    assert len(pickle.dumps(page)) < before
    assert page.astext().startswith("A page.") and "emphasis" in page.astext()


def test_pages_of_removed_chapters_are_deleted_and_no_other(tmp_path):
    from types import SimpleNamespace

    kept = ["index.html", "genindex.html", "chapters/01-intro.html", "api/thandle.euler.html"]
    stale = ["chapters/12-old-name.html", "api/thandle.gone.html"]
    for name in kept + stale + ["_static/page.html"]:
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text("<html></html>")
    app = SimpleNamespace(
        outdir=str(tmp_path),
        builder=SimpleNamespace(format="html", get_target_uri=lambda docname: docname + ".html"),
        env=SimpleNamespace(found_docs={"index", "chapters/01-intro", "api/thandle.euler"}),
    )
    book_fixes._remove_stale_pages(app, None)
    left = sorted(p.relative_to(tmp_path).as_posix() for p in tmp_path.rglob("*.html"))
    assert left == sorted(kept + ["_static/page.html"])
    (tmp_path / stale[0]).write_text("<html></html>")
    book_fixes._remove_stale_pages(app, RuntimeError("the build failed"))
    assert (tmp_path / stale[0]).is_file()
