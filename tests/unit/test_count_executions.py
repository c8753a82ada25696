"""The execution counter behind `make test`'s "executions per chapter" line."""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(ROOT / "tests" / "book"))

import count_executions  # noqa: E402
from execute_chapters import log_execution  # noqa: E402


def test_counts_per_chapter_and_fails_above_the_limit(tmp_path, capsys):
    log = tmp_path / "executions.log"
    log_execution("chapters/01-intro.ipynb", "book", log)
    log_execution("chapters/01-intro.ipynb", "nbval", log)
    log_execution("chapters/05-noether.ipynb", "nbval", log)
    assert count_executions.counts(log) == {"01-intro": {"book": 1, "nbval": 1}, "05-noether": {"nbval": 1}}
    assert count_executions.main(["--max", "2", "--log", str(log)]) == 0
    log_execution("chapters/01-intro.ipynb", "harness", log)
    assert count_executions.main(["--max", "2", "--log", str(log)]) == 1
    out = capsys.readouterr().out
    assert "01-intro" in out and "harness 1" in out
