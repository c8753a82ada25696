"""The static explorer's update time in a real browser, measured in the page.

Opens the built explorer chapter in Debian's headless chromium (Playwright), moves the
crossbar length b through 50 values (and the spin axis through 1, 2, 3), one per frame,
with the explorer's own ``set`` (the path a slider takes: recompute every view, redraw the
text, the map marker, the polhodes and omega(t)), and reports the median of the 50 update times
that the page measured with
``performance.now()``. The budget is one frame, 16 ms. Needs the built book (`make book`).
"""

from __future__ import annotations

import statistics

from book_page import open_page, skip_reason
from timing import from_milliseconds, print_results

PAGE = "chapters/18-explorer.html"
BUDGET_MS = 16.0

# One update per frame, as a dragged slider gives them: the page renders between updates.
_MEASURE_JS = """
async (count) => {
  const x = window.thandleExplorer.instances[0];
  const frame = () => new Promise((resolve) => requestAnimationFrame(() => resolve()));
  const canvases = [x.mapCanvas, x.polhodeCanvas, x.omegaCanvas].map((c) => c.getContext('2d'));
  const update = [], pixels = [];
  for (let i = 0; i < count; i++) {
    await frame();
    const start = performance.now();
    x.set({b: 0.5 + 9.0 * i / (count - 1), axis: 1 + (i % 3)});   // moves the body and the motion
    update.push(x.lastUpdateMs);
    for (const ctx of canvases) ctx.getImageData(0, 0, 1, 1);     // waits for the drawing to be rasterized
    pixels.push(performance.now() - start);
  }
  x.set({b: 4, axis: 2});
  return [update, pixels];
}
"""


def measure(updates: int = 50, rounds: int = 3) -> dict:
    with open_page(PAGE, viewport={"width": 1200, "height": 1000}) as page:
        page.wait_for_function("() => window.thandleExplorer && window.thandleExplorer.ready", timeout=15000)
        page.evaluate(_MEASURE_JS, 10)  # warm up the JIT
        runs = [page.evaluate(_MEASURE_JS, updates) for _ in range(rounds)]
    medians = [statistics.median(update) for update, _ in runs]
    drawn = [statistics.median(pixels) for _, pixels in runs]
    median_ms = statistics.median(medians)
    return {
        f"update in the page, median of {updates} (performance.now)": from_milliseconds(medians),
        f"update within one frame ({BUDGET_MS:g} ms)": median_ms <= BUDGET_MS,
        "update and rasterized canvases (getImageData), median": from_milliseconds(drawn),
    }


def run() -> dict:
    skipped = skip_reason(PAGE)
    return {"static explorer": skipped} if skipped else measure()


if __name__ == "__main__":
    print_results(run())
