"""A page of the built book in Debian's headless chromium, for the benchmarks that measure in a page.

The book (`make book`, in ``_build/html``) is served on a free loopback port for as long as
the page is open; Playwright drives the browser.
"""

from __future__ import annotations

import contextlib
import functools
import http.server
import threading
from collections.abc import Iterator
from pathlib import Path

from timing import ROOT

HTML = ROOT / "_build" / "html"
CHROMIUM = Path("/usr/bin/chromium")


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args) -> None:
        pass


def skip_reason(page: str) -> str | None:
    """Why ``page`` (a path in the built book) cannot be measured here, or None if it can."""
    if not CHROMIUM.exists():
        return f"skipped: {CHROMIUM} not installed (apt-get install chromium)"
    if not (HTML / page).is_file():
        return f"skipped: no built book at {HTML} (make book)"
    return None


@contextlib.contextmanager
def open_page(page: str, viewport: dict, timeout_ms: float | None = None) -> Iterator:
    """The Playwright page of ``page`` (a path in the built book), loaded; ``timeout_ms``, if
    given, is its default timeout (Playwright's is 30 s), from the navigation on."""
    from playwright.sync_api import sync_playwright

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_Quiet, directory=str(HTML)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(
                executable_path=str(CHROMIUM), headless=True, args=["--no-sandbox", "--disable-gpu"]
            )
            try:
                tab = browser.new_page(viewport=viewport)
                if timeout_ms is not None:
                    tab.set_default_timeout(timeout_ms)
                tab.goto(f"http://127.0.0.1:{server.server_address[1]}/{page}", wait_until="load")
                yield tab
            finally:
                browser.close()
    finally:
        server.shutdown()
