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
    """Run the command line.

    Parameters
    ----------
    argv : list of str, optional
        The arguments after ``python -m thandle`` (default: ``sys.argv[1:]``).

    Returns
    -------
    pathlib.Path
        The file or folder written. A bad argument (an unknown setting, a seed below 1)
        ends the program with a usage message and exit status 2.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     written = main(["simulate-phyphox", str(Path(folder) / "toss.csv"), "--layout", "csv"])
    ...     print(written.name, written.stat().st_size > 10_000)
    written ...toss.csv
    toss.csv True
    """
    parser = argparse.ArgumentParser(prog="python -m thandle", description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    simulate = commands.add_parser("simulate-phyphox", help="write a simulated phone-toss recording")
    simulate.add_argument("out", type=Path, help="the zip, folder or CSV file to write")
    simulate.add_argument("--export", default="CSV (Comma, decimal point)", choices=sorted(EXPORT_SETTINGS))
    simulate.add_argument("--layout", default="zip", choices=("zip", "folder", "csv"))
    simulate.add_argument("--seed", type=int, default=1, help="seed of the noise (positive)")
    args = parser.parse_args(argv)
    try:
        written = write_phyphox(example_tosses(seed=args.seed).recording, args.out, args.export, args.layout)
    except ValueError as bad:  # a seed below 1, an output path of the wrong kind
        parser.error(str(bad))
    print(f"written {written}")
    return written


if __name__ == "__main__":
    main()
