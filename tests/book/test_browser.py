"""The built book in a real browser (Debian's chromium): math typeset by the local
MathJax, every image loaded and described, no console errors, no request that leaves
the machine. With THANDLE_SCREENSHOTS=1 a screenshot of each page goes to _build/screenshots/."""

from __future__ import annotations

import pytest
from browser_audit import assert_renders_offline, audit_page, audit_pages
from pages import toc_files

pytestmark = pytest.mark.browser

PAGES = toc_files()


@pytest.fixture(scope="module")
def audits(browser, serve_html):
    """Every page of the table of contents, audited a few at a time."""
    return audit_pages(browser, serve_html, PAGES)


@pytest.mark.parametrize("page", PAGES)
def test_page_renders_offline(audits, page):
    assert_renders_offline(audits[page])


def test_math_is_typeset_on_the_intro(browser, serve_html):
    audit = audit_page(browser, f"{serve_html}/{PAGES[0]}.html")
    assert audit.math_count > 0, "MathJax typeset nothing on the intro page"


BAD_PAGE = """<!doctype html><html><head><title>bad</title></head><body>
<p>Inline math that never gets typeset: <span class="math">\\(x^2\\)</span></p>
<img src="missing.png" alt="">
<img src="https://example.invalid/remote.png" alt="a remote picture">
<script>console.error("boom")</script>
</body></html>"""


def test_audit_catches_a_bad_page(browser, tmp_path):
    """The checks above can fail: a page with each fault is reported for each."""
    page = tmp_path / "bad.html"
    page.write_text(BAD_PAGE)
    problems = "\n".join(audit_page(browser, page.as_uri(), settle_ms=0).problems)
    assert "not typeset" in problems
    assert "image without alt text" in problems
    assert "image did not load" in problems
    assert "console error: boom" in problems
    assert "request leaves the machine: https://example.invalid/remote.png" in problems


def test_audits_of_pages_loading_together_stay_apart(browser, tmp_path):
    """Audited side by side, each page keeps its own problems: the bad one fails, the good one passes."""
    for name, html in (("bad", BAD_PAGE), ("good", GOOD_PAGE), ("bad-again", BAD_PAGE)):
        (tmp_path / f"{name}.html").write_text(html)
    audits = audit_pages(browser, tmp_path.as_uri(), ["bad", "good", "bad-again"], settle_ms=0)
    assert audits["good"].problems == []
    for name in ("bad", "bad-again"):
        problems = "\n".join(audits[name].problems)
        assert "console error: boom" in problems and "image did not load" in problems
        with pytest.raises(AssertionError, match="not typeset"):
            assert_renders_offline(audits[name])


GOOD_PAGE = """<!doctype html><html><head><title>good</title></head><body>
<p>Nothing to typeset and nothing to fetch.</p>
</body></html>"""
