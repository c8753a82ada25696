"""Median-of-several timing shared by every benchmark script."""

from __future__ import annotations

import statistics
import subprocess
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def median_time(
    function: Callable[[], object],
    repeat: int = 5,
    warmup: int = 1,
    clock: Callable[[], float] = time.perf_counter,
) -> dict:
    """Run ``function`` ``warmup`` times untimed, then ``repeat`` times; seconds of ``clock``
    (wall time by default; ``time.process_time`` gives this process's CPU time)."""
    for _ in range(warmup):
        function()
    runs = []
    for _ in range(repeat):
        start = clock()
        function()
        runs.append(clock() - start)
    return {"median_s": statistics.median(runs), "runs_s": runs}


def from_milliseconds(runs_ms: Sequence[float]) -> dict:
    """A timing as :func:`median_time` gives it, of runs measured in milliseconds (in a page).

    Examples
    --------
    >>> from_milliseconds([2.0, 1.0, 4.0])
    {'median_s': 0.002, 'runs_s': [0.002, 0.001, 0.004]}
    """
    return {"median_s": statistics.median(runs_ms) / 1e3, "runs_s": [m / 1e3 for m in runs_ms]}


def print_results(results: Mapping[str, object], decimals: int = 2) -> None:
    """One line per result: a timing of :func:`median_time` in ms, anything else (a skip) as it is."""
    for name, value in results.items():
        if isinstance(value, dict):
            print(f"{name:60s} {value['median_s'] * 1e3:9.{decimals}f} ms")
        else:
            print(f"{name:60s} {value}")


def machine_probe_s(additions: int = 5_000_000) -> float:
    """Wall seconds of a fixed pure-Python loop: how fast the machine is at this moment.

    The shared machine's speed drifts by the hour (cold builds of the same code took
    38.6 s in one hour and 54.2 s in another), so each timed build records the probe
    beside its own time: a slow build with a slow probe is the machine, not the code.

    Examples
    --------
    >>> 0 < machine_probe_s(1000) < 1
    True
    """
    start = time.perf_counter()
    total = 0
    for i in range(additions):
        total += i
    return time.perf_counter() - start


def median_command(command: Sequence[str], repeat: int = 3, before: Callable[[], None] | None = None) -> dict:
    """Wall time of a shell command, median of ``repeat`` runs; ``before`` runs untimed first."""
    runs = []
    for _ in range(repeat):
        if before:
            before()
        start = time.perf_counter()
        subprocess.run(command, cwd=ROOT, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        runs.append(time.perf_counter() - start)
    return {"median_s": statistics.median(runs), "runs_s": runs}
