"""Benchmarks of the explorer's update path (thandle.explorer_model, thandle.widgets).

Run ``python benchmarks/bench_widgets.py``. Targets: from a slider change to the
recomputed views' data at most 5 ms; to the redrawn figures (the images the
widget sends) at most 100 ms.

Measured, each the median of several runs:

* ``views: change b`` - :func:`thandle.explorer_model.explorer_views` for a new
  body (its cache cleared first, so the body part is recomputed too);
* ``views: change epsilon`` - the same call when only the spin changed (the body
  part comes from the cache);
* ``widget: change b`` / ``widget: change epsilon`` / ``widget: change axis`` - setting the
  slider's value on an :class:`thandle.widgets.Explorer`: recompute, redraw the
  figures and encode the images, as when a reader releases the slider;
* ``widget: redraw after b`` - that minus the recomputation, for the figures alone.

Each is timed twice: wall-clock time (``timing.median_time``) and, in the entries
marked ``[cpu]``, the CPU time of this process (``time.process_time``), which is what
the wall time is on an idle machine: on a shared machine with other jobs running the
wall time grows with the load, the CPU time does not.

``run()`` returns ``{name: {"median_s": ..., "runs_s": [...]}}``.
"""

from __future__ import annotations

import itertools
import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from timing import median_time  # noqa: E402

from thandle._kernels import explorer_model as explorer_kernel  # noqa: E402
from thandle.explorer_model import explorer_views  # noqa: E402

TARGET_VIEWS_S = 5e-3
TARGET_REDRAW_S = 100e-3
REPEAT = 15


def _both(results: dict, name: str, function) -> None:
    results[name] = median_time(function, repeat=REPEAT, warmup=2)
    results[name + " [cpu]"] = median_time(function, repeat=REPEAT, warmup=2, clock=time.process_time)


def _cycling(values):
    cycle = itertools.cycle(values)
    return lambda: next(cycle)


def run() -> dict:
    """Measure the update path; return the timings (seconds)."""
    from thandle.widgets import Explorer

    results = {}
    next_b = _cycling([4.0, 4.5, 5.0, 5.5, 6.0, 3.5])

    def views_new_body():
        explorer_kernel.body_views.cache_clear()
        explorer_views(3.0, next_b(), axis=2, epsilon=0.01)

    _both(results, "views: change b (body recomputed)", views_new_body)
    next_eps = _cycling([0.01, 0.002, 0.05, 0.0005])
    _both(
        results,
        "views: change epsilon (body cached)",
        lambda: explorer_views(3.0, 4.0, axis=2, epsilon=next_eps()),
    )

    ex = Explorer()
    b_values = _cycling([4.5, 5.0, 5.5, 6.0, 3.5, 4.0])

    def widget_b():
        explorer_kernel.body_views.cache_clear()
        ex.sliders["b"].value = b_values()

    _both(results, "widget: change b (recompute + redraw + encode)", widget_b)
    eps_values = _cycling([0.002, 0.01, 0.05, 0.001])
    _both(results, "widget: change epsilon", lambda: setattr(ex.sliders["epsilon"], "value", eps_values()))
    axes = _cycling([1, 3, 2])
    _both(results, "widget: change axis", lambda: setattr(ex.sliders["axis"], "value", axes()))
    precomputed = [explorer_views(3.0, b, axis=2, epsilon=0.01) for b in (4.5, 5.0, 5.5, 6.0)]
    frames = _cycling(precomputed)
    _both(results, "widget: redraw after b (figures only)", lambda: ex.redraw(frames()))
    return results


def main() -> None:
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    results = run()
    print(f"1-minute load average at start: {load:.2f} (on {os.cpu_count()} cores)")
    for name, result in results.items():
        target = TARGET_VIEWS_S if name.startswith("views") else TARGET_REDRAW_S
        verdict = "ok" if result["median_s"] <= target else "OVER"
        print(
            f"{name:52s} {1e3 * result['median_s']:8.2f} ms  (target {1e3 * target:g} ms: {verdict}; "
            f"min {1e3 * min(result['runs_s']):.2f} ms)"
        )


if __name__ == "__main__":
    main()
