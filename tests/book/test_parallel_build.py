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
