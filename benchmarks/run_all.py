"""`make bench`: run every benchmarks/bench_*.py, print one table, write _build/bench.json.

Each bench module has ``run()`` returning a dict: timings as ``{"median_s": ..., "runs_s": [...]}``
(medians of several runs) or floats named ``*_s``, tables as lists of row dicts, and
plain values (which body, how many periods) printed as they are.
"""

from __future__ import annotations

import importlib
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from timing import ROOT  # noqa: E402


def format_seconds(seconds: float) -> str:
    return f"{seconds * 1e3:10.2f} ms" if seconds < 1 else f"{seconds:10.2f} s "


def print_table(title: str, rows: list[dict]) -> None:
    print(f"\n{title}")
    columns = list(rows[0])
    widths = [
        max(len(c), *(len(f"{v:.3g}" if isinstance(v, float) else str(v)) for v in (r[c] for r in rows)))
        for c in columns
    ]
    print("  " + "  ".join(f"{c:>{w}s}" for c, w in zip(columns, widths)))
    for row in rows:
        cells = [
            f"{v:>{w}.3g}" if isinstance(v, float) else f"{str(v):>{w}s}"
            for v, w in zip(row.values(), widths)
        ]
        print("  " + "  ".join(cells))
    print()


def print_results(group: str, results: dict) -> None:
    """Timings ({"median_s": ...} or a float named *_s) as rows; lists of dicts as tables."""
    for name, value in results.items():
        label = f"{group}: {name}"
        if isinstance(value, dict) and "median_s" in value:
            extra = ""
            if "cpu_median_s" in value:  # a command timed by bench_book.timed_command
                loads = ", ".join(f"{load:.1f}" for load in value["load_1min"])
                probes = ", ".join(f"{p:.2f}" for p in value["machine_probe_s"])
                extra = f"  (cpu {value['cpu_median_s']:.1f} s; load {loads}; machine probe {probes} s)"
            print(f"{label:70s} {format_seconds(value['median_s'])}{extra}")
        elif isinstance(value, list) and value and isinstance(value[0], dict):
            print_table(label, value)
        elif isinstance(value, float) and name.endswith("_s"):
            print(f"{label:70s} {format_seconds(value)}")
        else:
            print(f"{label:70s} {value}")


def main() -> None:
    report = {}
    for script in sorted(HERE.glob("bench_*.py")):
        module = importlib.import_module(script.stem)
        print(f"running {script.name} ...", flush=True)
        report[script.stem] = module.run()
    print()
    for group, results in report.items():
        print_results(group, results)
    out = ROOT / "_build" / "bench.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(report, indent=2))
    print(f"\nwritten {out}")


if __name__ == "__main__":
    main()
