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


def audit_page(browser, url: str, screenshot: str | None = None, settle_ms: int = 300) -> Audit:
    """Load ``url``; report untypeset math, broken or unlabelled images, console errors and
    any request that leaves the machine. Saves a full-page screenshot when asked and
    ``THANDLE_SCREENSHOTS=1``."""
    audit = Audit(url)
    page = browser.new_page()
    page.on(
        "console", lambda msg: msg.type == "error" and audit.problems.append(f"console error: {msg.text}")
    )
    page.on("pageerror", lambda error: audit.problems.append(f"page error: {error}"))
    page.on("request", lambda request: audit.requests.append(request.url))
    try:
        page.goto(url, wait_until="load")
        page.wait_for_load_state("networkidle")
        page.wait_for_timeout(settle_ms)
        result = page.evaluate(_AUDIT_JS)
        audit.problems.extend(result["problems"])
        audit.math_count = result["mathCount"]
        audit.image_count = result["imageCount"]
        if screenshot and TAKE_SCREENSHOTS:
            SCREENSHOTS.mkdir(parents=True, exist_ok=True)
            page.screenshot(path=str(SCREENSHOTS / f"{screenshot}.png"), full_page=True)
    finally:
        page.close()
    for request in audit.requests:
        host = urlsplit(request).hostname
        if urlsplit(request).scheme not in ("data", "blob", "about", "file") and host not in (
            "127.0.0.1",
            "localhost",
        ):
            audit.problems.append(f"request leaves the machine: {request}")
    return audit


def assert_page_renders_offline(browser, base_url: str, page: str) -> Audit:
    """Audit ``<base_url>/<page>.html`` (screenshot named after the page) and fail on any problem."""
    audit = audit_page(browser, f"{base_url}/{page}.html", screenshot=page.replace("/", "_"))
    assert not audit.problems, "\n".join(audit.problems)
    return audit
