"""The API reference and the instructor's guide in a real browser: every generated
module page renders offline (math typeset by the local MathJax, no console error, no
request that leaves the machine), like the chapters in test_browser.py."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path[:0] = [str(ROOT / "tests"), str(ROOT / "tests" / "book")]

from browser_audit import assert_renders_offline, audit_page, audit_pages  # noqa: E402

pytestmark = pytest.mark.browser

_spec = importlib.util.spec_from_file_location("api_reference", ROOT / "tools" / "api_reference.py")
api_reference = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(api_reference)

PAGES = ["api/index", "chapters/appendix-instructors-guide"] + [
    f"api/{name}" for name in api_reference.public_modules()
]


@pytest.fixture(scope="module")
def audits(browser, serve_html):
    """Every reference page, audited a few at a time."""
    return audit_pages(browser, serve_html, PAGES)


@pytest.mark.parametrize("page", PAGES)
def test_reference_page_renders_offline(audits, page):
    assert_renders_offline(audits[page])


def test_math_is_typeset_in_the_reference(browser, serve_html):
    audit = audit_page(browser, f"{serve_html}/api/thandle.euler.html")
    assert audit.math_count > 0, "MathJax typeset nothing on the page of thandle.euler"
