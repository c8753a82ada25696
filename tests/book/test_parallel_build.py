"""The parallel Sphinx build: tools/jupyter_book_jobs.py and book_fixes' declarations."""

from __future__ import annotations

import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

import book_fixes  # noqa: E402
import jupyter_book_jobs  # noqa: E402


def _app(builder_format):
    extensions = {
        name: SimpleNamespace(parallel_read_safe=None, parallel_write_safe=None)
        for name in book_fixes.UNDECLARED_PARALLEL_SAFE
    }
    return SimpleNamespace(builder=SimpleNamespace(format=builder_format), extensions=extensions)


def test_the_html_build_declares_the_silent_extensions_parallel_safe():
    app = _app("html")
    book_fixes._declare_parallel_safe(app)
    assert all(e.parallel_read_safe and e.parallel_write_safe for e in app.extensions.values())
    from sphinx_proof.domain import ProofDomain

    assert ProofDomain.merge_domaindata(None, {"a"}, {}) is None


def test_other_builders_are_left_as_the_extensions_say():
    app = _app("latex")
    book_fixes._declare_parallel_safe(app)
    assert all(e.parallel_read_safe is None for e in app.extensions.values())


@pytest.mark.parametrize("argv", [[], ["0", "build", "."], ["two", "build", "."]])
def test_jobs_must_come_first_and_be_positive(argv, capsys):
    assert jupyter_book_jobs.main(argv) == 2
    assert "usage: jupyter_book_jobs.py JOBS" in capsys.readouterr().err


def _parsed(text: str):
    from docutils.frontend import get_default_settings
    from docutils.parsers.rst import Parser
    from docutils.utils import new_document

    document = new_document("<test>", get_default_settings(Parser))
    Parser().parse(text, document)
    return document


def _strays(doctree):
    from docutils import nodes

    return [n for n in doctree.findall(nodes.Node) if getattr(n, "_document", None) not in (None, doctree)]


def test_nodes_parsed_in_a_scratch_document_are_adopted_by_the_page():
    """myst-parser's eval-rst parses into a scratch document and moves its top nodes over;
    the nodes below still name the scratch document, so the pickled page carries a copy of
    it. After the fix every node names the page's own document, and the pickle shrinks."""
    import pickle

    page = _parsed("A page.")
    scratch = _parsed("* a *list* with **marks**\n* and ``code`` in it\n\nA paragraph with *emphasis*.\n")
    page.extend(scratch.children)  # what myst-parser's render_restructuredtext does
    assert _strays(page), "the scratch document's nodes should still name it"
    before = len(pickle.dumps(page))
    book_fixes._adopt_stray_nodes(None, page)
    assert _strays(page) == []
    assert len(pickle.dumps(page)) < before
    assert page.astext().startswith("A page.") and "emphasis" in page.astext()
