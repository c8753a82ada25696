"""Median-of-several timing shared by every benchmark script."""

from __future__ import annotations

import statistics
import subprocess
import time
from collections.abc import Callable, Sequence
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def median_time(function: Callable[[], object], repeat: int = 5, warmup: int = 1) -> dict:
    """Run ``function`` ``warmup`` times untimed, then ``repeat`` times; seconds."""
    for _ in range(warmup):
        function()
    runs = []
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        runs.append(time.perf_counter() - start)
    return {"median_s": statistics.median(runs), "runs_s": runs}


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
