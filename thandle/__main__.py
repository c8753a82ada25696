"""The package's command line: ``python -m thandle simulate-phyphox OUT``.

``simulate-phyphox`` writes a simulated phone-toss recording as phyphox exports it: the
recording of :func:`thandle.lab.example_tosses`, the one the phone-lab chapter analyses,
three tosses of a phone-sized body simulated from the exact solution of Euler's equations
with the noise, bias, clock jitter and slowly decaying spin of a real gyroscope, and the
throws and catches around them. :func:`thandle.lab.write_phyphox` writes it in one of
phyphox's CSV export settings, as the zip phyphox shares, the folder it unpacks to, or the
CSV file alone, for trying the chapter's upload widget or one's own analysis::

    python -m thandle simulate-phyphox OUT [--export "CSV (Comma, decimal point)"]
        [--layout zip|folder|csv] [--seed 1]

The same seed writes the same file, byte for byte.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from thandle.lab import EXPORT_SETTINGS, example_tosses, write_phyphox


def main(argv: list[str] | None = None) -> Path:
    """Run the command line with the arguments ``argv`` (default: ``sys.argv[1:]``); return what it wrote."""
    parser = argparse.ArgumentParser(prog="python -m thandle", description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    simulate = commands.add_parser("simulate-phyphox", help="write a simulated phone-toss recording")
    simulate.add_argument("out", type=Path, help="the zip, folder or CSV file to write")
    simulate.add_argument("--export", default="CSV (Comma, decimal point)", choices=sorted(EXPORT_SETTINGS))
    simulate.add_argument("--layout", default="zip", choices=("zip", "folder", "csv"))
    simulate.add_argument("--seed", type=int, default=1, help="seed of the noise (positive)")
    args = parser.parse_args(argv)
    written = write_phyphox(example_tosses(seed=args.seed).recording, args.out, args.export, args.layout)
    print(f"written {written}")
    return written


if __name__ == "__main__":
    main()
