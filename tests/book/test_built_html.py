"""The built book: every page of the table of contents is there, nothing loads from
outside the machine, and internal links and anchors resolve."""

from __future__ import annotations

from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest
from pages import is_external, parse, toc_files


def html_pages(root: Path) -> list[Path]:
    return sorted(p for p in root.rglob("*.html") if "_static" not in p.parts and "_sources" not in p.parts)


def test_every_toc_page_is_built(built_html):
    missing = [f for f in toc_files() if not (built_html / f"{f}.html").is_file()]
    assert not missing, f"pages of _toc.yml missing from the build: {missing}"
    assert (built_html / "index.html").is_file()


def test_no_page_loads_anything_from_outside(built_html):
    offenders = {}
    for page in html_pages(built_html):
        external = [f"<{tag}> {url}" for tag, url in parse(page).loads if is_external(url)]
        if external:
            offenders[str(page.relative_to(built_html))] = external
    assert not offenders, f"pages that load from outside the machine: {offenders}"


def test_internal_links_and_anchors_resolve(built_html, finished_pdf):
    parsed = {page: parse(page) for page in html_pages(built_html)}
    broken = []
    for page, parser in parsed.items():
        for href in parser.links:
            parts = urlsplit(href)
            if parts.scheme or href.startswith(("//", "mailto:", "javascript:")):
                continue
            target = (page.parent / unquote(parts.path)).resolve() if parts.path else page
            if target.is_dir():
                target = target / "index.html"
            if not target.exists():
                broken.append(f"{page.relative_to(built_html)} -> {href} (no file)")
                continue
            if parts.fragment and target.suffix == ".html":
                ids = parsed[target].ids if target in parsed else parse(target).ids
                if unquote(parts.fragment) not in ids:
                    broken.append(f"{page.relative_to(built_html)} -> {href} (no anchor)")
    assert not broken, "broken internal links:\n" + "\n".join(broken)


@pytest.mark.parametrize(
    "url, external",
    [
        ("https://cdn.jsdelivr.net/npm/x.js", True),
        ("//unpkg.com/x.js", True),
        ("http://127.0.0.1:8000/x.js", False),
        ("_static/require.js", False),
        ("../_static/mathjax/tex-chtml.js", False),
    ],
)
def test_is_external_tells_local_from_remote(url, external):
    assert is_external(url) is external


def test_no_page_shows_a_control_that_needs_a_kernel(built_html):
    """A live ipywidgets view in the static book would be a dead control: its slider moves
    and nothing happens. Chapters hide their explorer's output (cell tag remove-output), and
    pages without a widget view do not load the widget manager either."""
    dead = []
    for page in html_pages(built_html):
        text = page.read_text(encoding="utf-8")
        if "application/vnd.jupyter.widget-view+json" in text:
            dead.append(f"{page.relative_to(built_html)}: embeds a widget view")
        elif "embed-amd.js" in text or "application/vnd.jupyter.widget-state+json" in text:
            dead.append(f"{page.relative_to(built_html)}: loads the widget manager for no view")
    assert not dead, "\n".join(dead)
