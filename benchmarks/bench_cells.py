"""Per chapter its execution time and number of cells; the ten slowest cells.

Reads ``_build/execution-times.json``, which tools/execute_chapters.py writes from
nbclient's per-cell timing (``record_timing``: ``iopub.execute_input`` to
``shell.execute_reply``) whenever it executes chapters; bench_book's cold builds run
just before this module in `make bench`, so the figures are those of the last cold
build. Run alone, it first executes every chapter afresh (``--force``) unless the file
already has every chapter.
"""

from __future__ import annotations

import json
import subprocess
import sys

from timing import ROOT

TIMES = ROOT / "_build" / "execution-times.json"
sys.path.insert(0, str(ROOT / "tools"))


def _chapters() -> list[str]:
    from chapter_deps import toc_notebooks

    return [str(p.relative_to(ROOT)) for p in toc_notebooks(ROOT)]


def run() -> dict:
    chapters = _chapters()
    times = json.loads(TIMES.read_text()) if TIMES.is_file() else {}
    if any(c not in times for c in chapters):
        subprocess.run(
            [str(ROOT / ".venv" / "bin" / "python"), "tools/execute_chapters.py", "--force"],
            cwd=ROOT,
            check=True,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        times = json.loads(TIMES.read_text())
    per_chapter = []
    cells = []
    for chapter in chapters:
        info = times.get(chapter)
        if not info:
            continue
        name = chapter.removeprefix("chapters/").removesuffix(".ipynb")
        per_chapter.append(
            {
                "chapter": name,
                "total_s": round(info.get("total_s") or 0.0, 2),
                "cells": len(info.get("cells", [])),
            }
        )
        for cell in info.get("cells", []):
            cells.append(
                {
                    "chapter": name,
                    "cell": cell["cell"],
                    "seconds": round(cell["seconds"], 2),
                    "starts": cell["first_line"][:50],
                }
            )
    cells.sort(key=lambda row: -row["seconds"])
    return {
        "per chapter (total, cells)": per_chapter,
        "ten slowest cells": cells[:10],
        "sum of chapter execution_s": round(sum(r["total_s"] for r in per_chapter), 2),
    }


if __name__ == "__main__":
    for name, value in run().items():
        print(name)
        if isinstance(value, list):
            for row in value:
                print("  ", row)
        else:
            print("  ", value)
