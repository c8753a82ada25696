"""Open a page in a real browser and list what a reader would find wrong with it."""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import urlsplit

SCREENSHOTS = Path(__file__).resolve().parents[2] / "_build" / "screenshots"
#: Full-page screenshots are for a person looking at the pages (no test reads them) and
#: cost 1-4 s a page, so they are taken only when THANDLE_SCREENSHOTS=1.
TAKE_SCREENSHOTS = os.environ.get("THANDLE_SCREENSHOTS") == "1"

# Run in the page after load: MathJax finished, then a list of problems.
_AUDIT_JS = """
async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
    await MathJax.startup.promise;
  }
  const problems = [];
  const raw = [...document.querySelectorAll('.math')].filter(
    el => !el.querySelector('mjx-container') && /\\\\\\(|\\\\\\[|\\$\\$/.test(el.textContent));
  if (raw.length) problems.push(`${raw.length} math elements not typeset, e.g. ${raw[0].textContent.slice(0, 60)}`);
  const text = document.body.innerText;
  if (text.includes('\\\\(')) problems.push('raw \\\\( left in the page text');
  for (const img of document.images) {
    const name = img.currentSrc || img.src;
    if (!img.complete || img.naturalWidth === 0) problems.push(`image did not load: ${name.slice(0, 80)}`);
    if (!(img.getAttribute('alt') || '').trim()) problems.push(`image without alt text: ${name.slice(0, 80)}`);
  }
  return {problems, mathCount: document.querySelectorAll('mjx-container').length,
          imageCount: document.images.length};
}
"""


@dataclass
class Audit:
    url: str
    problems: list[str] = field(default_factory=list)
    math_count: int = 0
    image_count: int = 0
    requests: list[str] = field(default_factory=list)


#: The default timeout (ms) of the pages :func:`open_explorer` opens: generous, since the
#: browser tests share two cores with the book's other tests.
LOADED_MS = 120_000

#: Pages loading at once in :func:`audit_pages`. Most of an audit is waiting (for the
#: network to stay idle for 500 ms, then ``settle_ms``), which pages can do together.
CONCURRENT_PAGES = 12


def _open(browser, url: str) -> tuple:
    """A new page of ``browser`` (a Playwright browser or browser context) that records its
    problems and requests, navigating to ``url``."""
    audit = Audit(url)
    page = browser.new_page()
    page.on(
        "console", lambda msg: msg.type == "error" and audit.problems.append(f"console error: {msg.text}")
    )
    page.on("pageerror", lambda error: audit.problems.append(f"page error: {error}"))
    page.on("request", lambda request: audit.requests.append(request.url))
    page.goto(url, wait_until="commit")
    return page, audit


def _wait_until_idle(page) -> None:
    page.wait_for_load_state("load")
    page.wait_for_load_state("networkidle")


def _inspect(page, audit: Audit, screenshot: str | None) -> None:
    """Run the in-page checks (after the page has settled) and judge every request."""
    result = page.evaluate(_AUDIT_JS)
    audit.problems.extend(result["problems"])
    audit.math_count = result["mathCount"]
    audit.image_count = result["imageCount"]
    if screenshot and TAKE_SCREENSHOTS:
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(SCREENSHOTS / f"{screenshot}.png"), full_page=True)
    for request in audit.requests:
        host = urlsplit(request).hostname
        if urlsplit(request).scheme not in ("data", "blob", "about", "file") and host not in (
            "127.0.0.1",
            "localhost",
        ):
            audit.problems.append(f"request leaves the machine: {request}")


def audit_page(browser, url: str, screenshot: str | None = None, settle_ms: int = 300) -> Audit:
    """Load ``url``; report untypeset math, broken or unlabelled images, console errors and
    any request that leaves the machine. Saves a full-page screenshot when asked and
    ``THANDLE_SCREENSHOTS=1``."""
    page, audit = _open(browser, url)
    try:
        _wait_until_idle(page)
        page.wait_for_timeout(settle_ms)
        _inspect(page, audit, screenshot)
    finally:
        page.close()
    return audit


def audit_pages(browser, base_url: str, names: list[str], settle_ms: int = 300) -> dict[str, Audit]:
    """:func:`audit_page` for each page ``<base_url>/<name>.html``, :data:`CONCURRENT_PAGES`
    loading at once; the audits by name.

    Each page of a batch is inspected once every page of the batch has been idle for
    ``settle_ms``; the screenshot (``THANDLE_SCREENSHOTS=1``) is named after the page.
    The pages share one browser context, as a reader's tabs do: the theme's and MathJax's
    scripts (2.7 MB) are then compiled once, not once a page, which halves the audit's
    processor time. Each page still records only its own console, errors and requests.
    """
    audits = {}
    context = browser.new_context()
    try:
        for first in range(0, len(names), CONCURRENT_PAGES):
            batch = names[first : first + CONCURRENT_PAGES]
            opened = {}
            try:
                for name in batch:
                    opened[name] = _open(context, f"{base_url}/{name}.html")
                for page, _ in opened.values():
                    _wait_until_idle(page)
                next(iter(opened.values()))[0].wait_for_timeout(settle_ms)
                for name, (page, audit) in opened.items():
                    _inspect(page, audit, name.replace("/", "_"))
                    audits[name] = audit
            finally:
                for page, _ in opened.values():
                    page.close()
    finally:
        context.close()
    return audits


def assert_renders_offline(audit: Audit) -> None:
    """Fail with every problem the audit found."""
    assert not audit.problems, "\n".join(audit.problems)


class PageWatch:
    """Console errors, page errors and every request of a Playwright page, from now on."""

    def __init__(self, page):
        self.errors, self.requests = [], []
        page.on("console", lambda message: message.type == "error" and self.errors.append(message.text))
        page.on("pageerror", lambda error: self.errors.append(str(error)))
        page.on("request", lambda request: self.requests.append(request.url))

    def outside(self) -> list[str]:
        """The requests that left the machine."""
        return [
            url
            for url in self.requests
            if urlsplit(url).scheme not in ("data", "blob", "about")
            and urlsplit(url).hostname not in ("127.0.0.1", "localhost")
        ]


def open_explorer(browser, url: str) -> tuple:
    """A new page of ``browser`` at ``url``, a page with a static explorer, once the explorer is
    ready and the network idle, and its :class:`PageWatch`; its default timeout is LOADED_MS."""
    page = browser.new_page(viewport={"width": 1200, "height": 1000})
    page.set_default_timeout(LOADED_MS)
    watch = PageWatch(page)
    page.goto(url, wait_until="load")
    page.wait_for_function("() => window.thandleExplorer && window.thandleExplorer.ready")
    page.wait_for_load_state("networkidle")
    return page, watch


def explorer_at_times(page, function: str, cases: list) -> list:
    """``window.thandleExplorer[function](params, times)`` in ``page`` for each case
    (params, times (a numpy array), ...) of ``cases``, in one call into the page."""
    return page.evaluate(
        "([name, cases]) => cases.map(([p, t]) => window.thandleExplorer[name](p, t))",
        [function, [[case[0], case[1].tolist()] for case in cases]],
    )
