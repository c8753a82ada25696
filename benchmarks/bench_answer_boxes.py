"""What the exercises' answer boxes add to the pages: bytes of JavaScript and CSS, and of specs.

A page with an auto-checked exercise loads the expression parser (expr-eval), the answer
boxes' script and their style sheet (tools/page_files.py); each exercise's page spec is
inline JSON in the page. Sizes are of the built book (`make book`), as served and gzipped
(level 9, what a server's compression would send at best). The goal: at most 150 KB of
added JavaScript and CSS. (Whether the boxes check correctly is tested in
tests/book/test_answer_boxes.py; this only measures.)
"""

from __future__ import annotations

import gzip
import re

from timing import ROOT, print_results

HTML = ROOT / "_build" / "html"
FILES = ("expr-eval.min.js", "thandle-exercises.js", "thandle-exercises.css")
GOAL_BYTES = 150 * 1024
_SPEC = re.compile(r'<script type="application/json" class="thandle-exercise-spec">(.*?)</script>', re.S)


def measure() -> dict:
    rows = []
    for name in FILES:
        data = (HTML / "_static" / name).read_bytes()
        rows.append({"file": name, "bytes": len(data), "gzip bytes": len(gzip.compress(data, 9))})
    total = sum(r["bytes"] for r in rows)
    zipped = sum(r["gzip bytes"] for r in rows)
    specs, pages = [], 0
    for page in HTML.rglob("*.html"):
        found = _SPEC.findall(page.read_text(encoding="utf-8"))
        pages += bool(found)
        specs += found
    inline = sum(len(s.encode()) for s in specs)
    largest = max((len(s.encode()) for s in specs), default=0)
    return {
        "added files per page with an exercise": rows,
        "added JavaScript and CSS, bytes (gzip)": f"{total} ({zipped})",
        f"within the goal of {GOAL_BYTES // 1024} KB": total <= GOAL_BYTES,
        "pages with answer boxes, exercises": f"{pages}, {len(specs)}",
        "inline specs, bytes per exercise (largest)": f"{inline // max(1, len(specs))} ({largest})",
    }


def run() -> dict:
    if not all((HTML / "_static" / name).is_file() for name in FILES):
        return {"answer boxes": f"skipped: no built book with answer boxes at {HTML} (make book)"}
    return measure()


if __name__ == "__main__":
    print_results(run())
