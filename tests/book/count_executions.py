"""Print how many times each chapter was executed, from ``_build/executions.log``.

Every execution of a chapter appends a line ``<UTC time> <by> <chapter>``: ``book``
(tools/execute_chapters.py), ``nbval`` (the pytest plugin tests/book/nbval_reuse.py, once
per notebook run under nbval) and anything else that runs a chapter afresh (a test
harness calls ``log_execution(chapter, "harness")``). `make test` empties the log
first, runs, then calls this; with ``--max N`` it exits 1 if a chapter ran more than
N times.
"""

from __future__ import annotations

import argparse
import collections
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
LOG = ROOT / "_build" / "executions.log"


def counts(log: Path = LOG) -> dict[str, collections.Counter]:
    """Per chapter: a Counter of who executed it."""
    table: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
    if log.is_file():
        for line in log.read_text(encoding="utf-8").splitlines():
            parts = line.split()
            if len(parts) == 3:
                _, by, chapter = parts
                table[Path(chapter).stem].update([by])
    return dict(table)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max", type=int, default=None, help="fail if a chapter ran more often")
    parser.add_argument("--log", type=Path, default=LOG)
    args = parser.parse_args(argv)
    table = counts(args.log)
    print("\nexecutions per chapter in this run (book = cache fill, nbval = under pytest):")
    too_many = []
    for chapter in sorted(table):
        total = sum(table[chapter].values())
        detail = ", ".join(f"{by} {n}" for by, n in sorted(table[chapter].items()))
        flag = ""
        if args.max is not None and total > args.max:
            too_many.append(chapter)
            flag = f"  <-- more than {args.max}"
        print(f"  {chapter:32s} {total:2d}  ({detail}){flag}")
    if not table:
        print("  (none logged)")
    if too_many:
        print(
            f"{len(too_many)} chapter(s) executed more than {args.max} times: {', '.join(too_many)}",
            file=sys.stderr,
        )
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
