"""The explorer in a real browser (Debian's chromium).

* Live: Voila serves chapters/18-explorer.ipynb on a free loopback port; the test
  waits for the explorer, types a new value into the b slider's readout and checks
  that the text and the figures change.
* Static: the no-kernel counterpart, the animation whose frame slider sweeps b. It
  is checked in a standalone page written from the same ``sweep_animation`` (always)
  and in the built chapters 12 (explorer) and 10 (geometry) under ``_build/html``:
  moving the frame slider, or pressing play, changes the displayed frame.
"""

from __future__ import annotations

import importlib.util
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from check_binder import reader_environment
from common import REQUIRE_BROWSER, ROOT

pytestmark = pytest.mark.browser

from thandle.explorer_model import explorer_views, summary_lines  # noqa: E402

STARTUP_S = 45.0


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listens on right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def explorer_command(port: int) -> str:
    """The shell command of `make explorer` on ``port``."""
    done = subprocess.run(
        ["make", "-s", "-n", "explorer", f"EXPLORER_PORT={port}"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    )
    return done.stdout[done.stdout.index("cd chapters") :]


FRAME_IMAGE = "img[id^='_anim_img']"
FRAME_SLIDER = "input[type='range'][id^='_anim_slider']"


@pytest.fixture(scope="module")
def voila_url(tmp_path_factory):
    """Voila serving the explorer chapter on 127.0.0.1; yields its URL."""
    if importlib.util.find_spec("voila") is None:
        message = f"voila is not installed for {sys.executable}"
        if REQUIRE_BROWSER:
            pytest.fail(message)
        pytest.skip(message)
    port = free_port()
    log = tmp_path_factory.mktemp("voila") / "voila.log"
    with open(log, "wb") as sink:
        process = subprocess.Popen(
            explorer_command(port),
            shell=True,
            cwd=ROOT,
            stdout=sink,
            stderr=subprocess.STDOUT,
            start_new_session=True,
            env=reader_environment(),  # a reader's Voila starts its kernels the ordinary way
        )
    address = f"http://127.0.0.1:{port}/"
    deadline = time.monotonic() + STARTUP_S
    try:
        while True:
            if process.poll() is not None:
                pytest.fail(f"voila exited with {process.returncode}:\n{log.read_text()[-3000:]}")
            try:  # listening? (a GET of the page itself would start a kernel)
                socket.create_connection(("127.0.0.1", port), timeout=2).close()
                break
            except OSError:
                pass
            if time.monotonic() > deadline:
                pytest.fail(
                    f"voila did not answer at {address} within {STARTUP_S} s:\n{log.read_text()[-3000:]}"
                )
            time.sleep(0.3)
        yield address
    finally:
        os.killpg(process.pid, signal.SIGTERM)  # voila and its kernel, started in their own session
        try:
            process.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()


def _sources(images) -> list[str]:
    return [images.nth(index).get_attribute("src") or "" for index in range(images.count())]


def test_voila_explorer_reacts_to_a_slider(browser, voila_url):
    page = browser.new_page()
    try:
        # Voila executes the whole explorer notebook before the widgets appear; beside the other
        # test worker's build of the book that can take minutes on two cores.
        page.goto(voila_url, timeout=180_000)
        page.wait_for_selector(".thandle-explorer .thandle-summary", timeout=180_000)
        images = page.locator(".thandle-explorer img")
        page.wait_for_function(
            "() => [...document.querySelectorAll('.thandle-explorer img')].filter(i => i.src).length === 3",
            timeout=30_000,
        )
        summary = page.locator(".thandle-summary")
        assert "b = 4" in summary.inner_text() and "Intermediate axis: x2" in summary.inner_text()
        # the book's steel handle, in cm and g, as thandle.explorer_model writes it
        handle = summary_lines(explorer_views(3.0, 4.0, R=1.0, axis=2, epsilon=0.01))[0]
        assert handle.startswith("Handle: steel, R1 = R2 = 1 cm") and handle in summary.inner_text()
        before = _sources(images)

        # the readouts are a, b, R, epsilon: type a new b and press Enter, as a reader would
        readout = page.locator(".thandle-explorer .widget-readout").nth(1)
        readout.click()
        page.keyboard.press("Control+A")
        page.keyboard.type("6")
        page.keyboard.press("Enter")

        # b = 6 at a = 3 lies in the green wedge of the map: x3 becomes intermediate and the
        # spin about x2 is stable (an independent reading of the region map; the numbers are
        # checked in tests/unit/test_widgets.py)
        page.wait_for_function(
            "() => document.querySelector('.thandle-summary').innerText.includes('b = 6')", timeout=30_000
        )
        assert "Intermediate axis: x3" in summary.inner_text()
        page.wait_for_function(
            """(before) => {
                const now = [...document.querySelectorAll('.thandle-explorer img')].map(i => i.src);
                return now.length === before.length && now.every((src, k) => src && src !== before[k]);
            }""",
            arg=before,
            timeout=30_000,
        )
        after = _sources(images)
        assert all(new != old for new, old in zip(after, before)), (before, after)
    finally:
        page.close()


# --------------------------------------------------------------------------------------
# the static counterpart


def _frame_responds(page) -> None:
    """The frame image changes when the frame slider moves, and again when play runs."""
    image = page.locator(FRAME_IMAGE).first
    slider = page.locator(FRAME_SLIDER).first
    image.wait_for(timeout=15_000)
    first = image.get_attribute("src")
    assert first and first.startswith("data:image/")
    assert image.get_attribute("alt"), "the animation frame has no alt text"
    count = int(slider.get_attribute("max")) + 1
    assert count >= 2
    slider.fill(str(count - 1))  # sets the value and fires the slider's input event
    page.wait_for_function(
        "([sel, old]) => document.querySelector(sel).src !== old", arg=[FRAME_IMAGE, first], timeout=10_000
    )
    last = image.get_attribute("src")
    assert last != first
    page.locator("button[title='Play']").first.click()  # loops: the frame moves on from the last
    page.wait_for_function(
        "([sel, old]) => document.querySelector(sel).src !== old", arg=[FRAME_IMAGE, last], timeout=10_000
    )


def test_standalone_sweep_animation_responds(browser, tmp_path):
    from thandle.plotting.animation import animation_html
    from thandle.plotting.explorer import sweep_animation

    html = animation_html(sweep_animation([1.0, 4.0, 7.0], a=3.0, dpi=30), alt="b sweeps from 1 to 7.")
    page_path = tmp_path / "sweep.html"
    page_path.write_text(
        f"<!doctype html><html><head><meta charset='utf-8'><title>sweep</title></head>"
        f"<body>{html}</body></html>"
    )
    page = browser.new_page()
    try:
        page.goto(page_path.as_uri())
        _frame_responds(page)
    finally:
        page.close()


@pytest.mark.parametrize("chapter", ["chapters/18-explorer", "chapters/15-thandle-geometry"])
def test_built_page_animation_responds(browser, serve_html, built_html, chapter):
    page_file = Path(built_html) / f"{chapter}.html"
    assert page_file.is_file(), f"{page_file} was not built: is {chapter} in _toc.yml?"
    page = browser.new_page()
    try:
        page.goto(f"{serve_html}/{chapter}.html")
        _frame_responds(page)
        # no live control in the static page: the widget's output is removed
        assert page.locator(".widget-slider, .jupyter-widgets").count() == 0
    finally:
        page.close()
