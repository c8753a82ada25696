"""`make bench`: run every benchmarks/bench_*.py, print one table, write _build/bench.json.

Each bench module has ``run()`` returning ``{name: {"median_s": ..., "runs_s": [...]}}``
or, for tables, ``{name: {"table": [row dicts]}}``.
"""

from __future__ import annotations

import importlib
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from timing import ROOT  # noqa: E402


def format_value(result: dict) -> str:
    seconds = result["median_s"]
    return f"{seconds * 1e3:10.2f} ms" if seconds < 1 else f"{seconds:10.2f} s "


def main() -> None:
    report = {}
    for script in sorted(HERE.glob("bench_*.py")):
        module = importlib.import_module(script.stem)
        print(f"running {script.name} ...", flush=True)
        report[script.stem] = module.run()
    print()
    print(f"{'benchmark':60s} {'median':>13s}")
    for group, results in report.items():
        for name, result in results.items():
            if "table" in result:
                rows = result["table"]
                print(f"\n{name}")
                columns = list(rows[0])
                print("  " + "  ".join(f"{c:>16s}" for c in columns))
                for row in rows:
                    print("  " + "  ".join(f"{v:>16.3g}" if isinstance(v, float) else f"{str(v):>16s}" for v in row.values()))
                print()
            else:
                print(f"{group + ': ' + name:60s} {format_value(result)}")
    out = ROOT / "_build" / "bench.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(report, indent=2))
    print(f"\nwritten {out}")


if __name__ == "__main__":
    main()
