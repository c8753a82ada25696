"""The 3D view of the tumbling handle in a real browser: frame cost and the page's added bytes.

Opens the built chapter 01 in Debian's headless chromium (Playwright) and measures, in the
page with ``performance.now()``:

- the JavaScript part of a frame: the exact attitude at the frame's time and the scene's
  update (``FlipView.update``, the work between two renders), the mean over 600 frames spread
  over the whole motion (timed as one batch: the page's clock is coarsened to 0.1 ms), the
  median of three such rounds; the goal is at most 2 ms;
- the whole frame while it plays (update and three.js's render, which here is software
  WebGL, so only indicative), and the interval between animation frames;
- the JavaScript the view adds to a page (three.js's bundle and the view's classic script,
  which carries its own copy of the model), uncompressed and gzipped; the budget is 700 KB.

Needs the built book (`make book`).
"""

from __future__ import annotations

import gzip
import statistics

from book_page import HTML, open_page, skip_reason
from timing import from_milliseconds, print_results

PAGE = "chapters/01-intro.html"
FRAME_GOAL_MS = 2.0
BYTES_BUDGET = 700 * 1024
ADDED_FILES = ("thandle-three.js", "thandle-flip3d.js", "thandle-flip3d.css")

_UPDATES_JS = """
(count) => {
  const view = window.thandleFlip3d.instances[0];
  view.pause();
  // one clock reading around the whole batch: performance.now() is coarsened to 0.1 ms
  const start = performance.now();
  for (let i = 0; i < count; i++) view.update((i * view.window) / count);
  return (performance.now() - start) / count;
}
"""

_PLAYING_JS = """
async (milliseconds) => {
  const view = window.thandleFlip3d.instances[0];
  view.frameTimes.length = 0;
  const whole = [];
  view.play();
  const started = performance.now();
  while (performance.now() - started < milliseconds) {
    await new Promise((resolve) => requestAnimationFrame(() => resolve()));
    if (view.wholeFrame !== undefined) whole.push(view.wholeFrame);
  }
  view.pause();
  return [whole, [...view.frameTimes]];
}
"""


def added_bytes() -> dict:
    raw = {name: (HTML / "_static" / name).read_bytes() for name in ADDED_FILES}
    total = sum(len(data) for data in raw.values())
    zipped = sum(len(gzip.compress(data, 9)) for data in raw.values())
    return {
        "added JavaScript and CSS (bytes)": total,
        "the same, gzipped (bytes)": zipped,
        f"within {BYTES_BUDGET // 1024} KB": total <= BYTES_BUDGET,
    }


def measure(frames: int = 600, rounds: int = 3, play_ms: int = 3000) -> dict:
    with open_page(PAGE, viewport={"width": 1100, "height": 900}, timeout_ms=120_000) as page:
        page.wait_for_function("() => window.thandleFlip3d && window.thandleFlip3d.ready")
        page.locator(".thandle-flip3d").first.scroll_into_view_if_needed()  # a view starts in sight
        page.wait_for_function("() => window.thandleFlip3d.instances.length")
        page.locator(".thandle-flip3d canvas").first.scroll_into_view_if_needed()
        page.evaluate(_UPDATES_JS, 100)  # warm up the JIT
        runs = [page.evaluate(_UPDATES_JS, frames) for _ in range(rounds)]
        whole, intervals = page.evaluate(_PLAYING_JS, play_ms)
    update = from_milliseconds(runs)
    median_ms = statistics.median(runs)
    return {
        f"attitude + scene update per frame, mean of {frames}, median of {rounds} rounds": update,
        f"frame's JavaScript within {FRAME_GOAL_MS:g} ms": median_ms <= FRAME_GOAL_MS,
        "whole frame while playing (update + software WebGL render), median": {
            "median_s": statistics.median(whole) / 1e3 if whole else float("nan"),
            "runs_s": [],
        },
        "interval between animation frames while playing, median": {
            "median_s": statistics.median(intervals) / 1e3 if intervals else float("nan"),
            "runs_s": [],
        },
        **added_bytes(),
    }


def run() -> dict:
    skipped = skip_reason(PAGE)
    return {"3D view": skipped} if skipped else measure()


if __name__ == "__main__":
    print_results(run())
