"""The exact attitude and the 3D view of the tumbling handle, in a real browser on the built book.

``window.thandleExplorer.attitude`` (explorer/thandle-explorer-model.mjs) is checked against
:func:`thandle.poinsot.orientation_exact` for 100 random handles in the sliders' ranges, a
third of them next to a boundary of the region map (two moments 1e-3 apart, relative to the
largest), and the same handles' Python attitude against a numerical integration.
"""

from __future__ import annotations

import numpy as np
import pytest
from browser_audit import LOADED_MS, PageWatch, explorer_at_times, open_explorer
from scipy.optimize import brentq
from slider_params import random_params

from thandle.bodies import moments_from_ratios
from thandle.euler import orientation, torque_free_exact
from thandle.explorer_model import SLIDERS, explorer_views
from thandle.poinsot import orientation_exact

EXPLORER = "chapters/18-explorer.html"
BOUNDARY_GAP = 1e-3  # two moments this far apart, relative to the largest


def _gap(a: float, b: float, i: int, j: int) -> float:
    moments = moments_from_ratios(a, b)
    return float((moments[i] - moments[j]) / np.max(moments))


def _offset(b: float, a: float, i: int, j: int, target: float) -> float:
    return _gap(a, b, i, j) - target


def near_boundary_params(count: int, seed: int = 33) -> list[dict]:
    """Handles in the sliders' ranges whose two nearest moments differ by BOUNDARY_GAP of the
    largest, on either side of a boundary (found by scanning b, then solving for the gap)."""
    rng = np.random.default_rng(seed)
    b_low, b_high = SLIDERS["b"][:2]
    out = []
    while len(out) < count:
        a = float(rng.uniform(*SLIDERS["a"][:2]))
        grid = np.linspace(b_low, b_high, 400)
        found = []
        for i, j in ((0, 1), (0, 2), (1, 2)):
            values = np.array([_gap(a, b, i, j) for b in grid])
            for k in np.flatnonzero(np.sign(values[:-1]) != np.sign(values[1:])):
                for target in (BOUNDARY_GAP, -BOUNDARY_GAP):
                    lo, hi = grid[max(k - 3, 0)], grid[min(k + 4, grid.size - 1)]
                    args = (a, i, j, target)
                    if _offset(lo, *args) * _offset(hi, *args) < 0:
                        found.append(brentq(_offset, lo, hi, args=args, xtol=1e-14))
        if not found:
            continue
        b = float(found[rng.integers(len(found))])
        epsilon = float(10 ** rng.uniform(*SLIDERS["log10_epsilon"][:2]))
        R = float(rng.uniform(*SLIDERS["R"][:2]))
        out.append({"a": a, "b": b, "R": R, "axis": int(rng.integers(1, 4)), "epsilon": epsilon})
    return out


def two_flips(views) -> float:
    """Two flip intervals, or two periods of the wobble where nothing flips (s)."""
    motion = views.motion
    return 2 * motion.flip_interval if motion.flip_interval else 2 * motion.period


HANDLES = random_params(66, seed=1833) + near_boundary_params(34)


def test_the_handles_cover_both_regimes_and_the_boundaries():
    kinds = {explorer_views(**p).motion.kind for p in HANDLES}
    assert kinds >= {"stable", "unstable"}, kinds
    gaps = []
    for p in HANDLES[66:]:
        moments = np.sort(explorer_views(**p).body.moments)
        gaps.append(np.min(np.diff(moments)) / moments[-1])
    assert np.allclose(gaps, BOUNDARY_GAP, rtol=1e-6), gaps


def test_python_attitude_of_the_handles_agrees_with_integration():
    """orientation_exact against thandle.euler.orientation, piece by piece over two flips
    (each of 8 pieces integrated from the exact omega at its start, rtol 1e-13), to 1e-8 in
    the largest entry as in the browser, for every near-boundary handle and 10 of the others."""
    worst = 0.0
    for p in HANDLES[:10] + HANDLES[66:]:
        views = explorer_views(**p)
        moments, omega0 = views.body.moments, views.motion.omega0
        t = np.linspace(0.0, two_flips(views), 9)
        exact, omega = orientation_exact(moments, omega0, t), torque_free_exact(moments, omega0, t)
        for k in range(t.size - 1):
            local, _ = orientation(moments, omega[k], [0.0, t[k + 1] - t[k]], rtol=1e-13, atol=1e-15)
            step = exact[k] * local[-1]
            error = float(np.max(np.abs(step.as_matrix() - exact[k + 1].as_matrix())))
            worst = max(worst, error)
            assert error < 1e-8, f"{p}, piece {k}: {error:.3g}"
    assert worst > 0.0


@pytest.fixture(scope="module")
def explorer_page(browser, serve_html):
    page, watch = open_explorer(browser, f"{serve_html}/{EXPLORER}")
    yield page, watch
    page.close()


@pytest.mark.browser
def test_attitude_agrees_with_orientation_exact_for_100_handles(explorer_page):
    """Largest entry difference of the 3x3 matrices at 100 times over two flips, <= 1e-8."""
    page, watch = explorer_page
    cases = []
    for p in HANDLES:
        views = explorer_views(**p)
        cases.append((p, np.linspace(0.0, two_flips(views), 100), views))
    got = explorer_at_times(page, "attitude", cases)
    worst = 0.0
    for (p, t, views), matrices in zip(cases, got):
        assert isinstance(matrices, list), f"{p}: {matrices}"
        expected = orientation_exact(views.body.moments, views.motion.omega0, t).as_matrix()
        error = float(np.max(np.abs(np.asarray(matrices) - expected)))
        worst = max(worst, error)
        assert error <= 1e-8, f"{p}: the attitude differs by {error:.3g}"
    assert np.allclose(np.asarray(got[0][0]), np.eye(3), atol=1e-11), "R(0) is not the identity"
    assert worst < 1e-8
    assert not watch.errors, watch.errors


@pytest.mark.browser
def test_attitude_refuses_bad_input_with_an_error(explorer_page):
    page, watch = explorer_page
    results = page.evaluate("""() => [
        window.thandleExplorer.attitude({a: -1, b: 4, R: 1, axis: 2, epsilon: 0.01}, [0]),
        window.thandleExplorer.attitude({a: 3, b: 4, R: 1, axis: 5, epsilon: 0.01}, [0]),
        window.thandleExplorer.attitude({a: 3, b: 4, R: 1, axis: 2, epsilon: 0.01}, [0, NaN]),
        window.thandleExplorer.attitude({a: 3, b: 4, R: 1, axis: 2, epsilon: 0.01}, 'soon'),
        window.thandleExplorer.attitude(null, [0]),
    ]""")
    assert all(set(r) == {"error"} and r["error"] for r in results), results
    assert "a must be positive" in results[0]["error"] and "axis must be 1, 2 or 3" in results[1]["error"]
    assert not watch.errors, watch.errors


# --------------------------------------------------------------------------------------
# the 3D view (explorer/thandle-flip3d.mjs) on the pages that show it

INTRO = "chapters/01-intro.html"
FLIP3D_PAGES = [INTRO, "chapters/12-motion-in-space.html", EXPLORER, "chapters/15-thandle-geometry.html"]
DEFAULT = {"a": 3.0, "b": 4.0, "R": 1.0, "axis": 2, "epsilon": 0.01}
VERMILLION_HUE = 26.0  # AXIS_COLORS[2], #D55E00


def _open(browser, url, **context):
    page = browser.new_context(viewport={"width": 1100, "height": 900}, **context).new_page()
    page.set_default_timeout(LOADED_MS)
    watch = PageWatch(page)
    page.goto(url, wait_until="load")
    page.wait_for_function("() => window.thandleFlip3d && window.thandleFlip3d.ready")
    # a view starts (loads three.js, builds its scene, plays) when it first comes into sight
    page.locator(".thandle-flip3d, .tx-flip3d").first.scroll_into_view_if_needed()
    page.wait_for_function("() => window.thandleFlip3d.instances.length")
    page.locator(".tf-canvas, .tf-nowebgl").first.scroll_into_view_if_needed()
    return page, watch


@pytest.fixture(scope="module")
def intro_page(browser, serve_html):
    page, watch = _open(browser, f"{serve_html}/{INTRO}")
    yield page, watch
    page.context.close()


def _state(page, index=0):
    return page.evaluate("i => window.thandleFlip3d.instances[i].state()", index)


def _show(page, t, index=0):
    """Pause the view at time t and let the browser draw it."""
    page.evaluate(
        "([i, t]) => { const v = window.thandleFlip3d.instances[i]; v.pause(); v.setTime(t); }", [index, t]
    )
    page.evaluate(
        "() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)))"
    )
    return _state(page, index)


@pytest.mark.browser
def test_the_intro_opens_with_the_handle_flipping(intro_page):
    page, watch = intro_page
    page.wait_for_function("() => window.thandleFlip3d.instances[0].state().playing")
    first = _state(page)
    assert first["webgl"] and first["playing"], first
    assert first["values"] == DEFAULT
    page.wait_for_timeout(700)
    assert _state(page)["t"] > first["t"], "the clock does not advance"
    # the view comes before the first equation of the chapter
    order = page.evaluate("""() => {
        const view = document.querySelector('.thandle-flip3d');
        const math = document.querySelector('.math, mjx-container');
        return math ? (view.compareDocumentPosition(math) & Node.DOCUMENT_POSITION_FOLLOWING) !== 0 : true;
    }""")
    assert order, "an equation comes before the 3D view"
    assert not watch.errors, watch.errors
    assert not watch.outside(), watch.outside()


@pytest.mark.browser
def test_the_rendered_orientation_is_the_attitude(intro_page):
    """The body's matrix read back from the three.js scene equals attitude(t), and Python's."""
    page, watch = intro_page
    views = explorer_views(**DEFAULT)
    times = [0.0, 3.7, 0.5 * views.motion.flip_interval, 29.0, 61.5]
    expected = orientation_exact(views.body.moments, views.motion.omega0, times).as_matrix()
    for t, python in zip(times, expected):
        state = _show(page, t)
        assert state["t"] == pytest.approx(t, abs=1e-12)
        page_attitude = page.evaluate("([p, t]) => window.thandleFlip3d.attitude(p, [t])[0]", [DEFAULT, t])
        scene = np.reshape(state["matrix"], (3, 3))
        assert np.max(np.abs(scene - np.asarray(page_attitude))) < 1e-14, t
        assert np.max(np.abs(scene - python)) < 1e-8, t
    assert not watch.errors, watch.errors


def _vermillion_centroid(png: bytes) -> tuple[float, float, int]:
    """Mean (x, y) in CSS pixels of the pixels in the colour of x2 (the crossbar's end disc and
    its arrow), and how many there are."""
    import colorsys
    import io

    from PIL import Image

    image = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=float) / 255.0
    flat = image.reshape(-1, 3)
    hsv = np.array([colorsys.rgb_to_hsv(*rgb) for rgb in flat[::1]])
    hue = 360.0 * hsv[:, 0]
    mask = (np.abs(hue - VERMILLION_HUE) < 12.0) & (hsv[:, 1] > 0.6) & (hsv[:, 2] > 0.35)
    ys, xs = np.divmod(np.flatnonzero(mask), image.shape[1])
    return float(xs.mean()), float(ys.mean()), int(mask.sum())


@pytest.mark.browser
def test_a_screenshot_shows_the_crossbar_turned_over(intro_page):
    """Read back from the pixels: at t = 0 the vermillion +x2 end (disc and arrow) is above the
    centre of mass, along J (up on the screen); half a flip interval later, at the flip, the
    crossbar lies across; one flip interval later it is below: turned over. A view that renders
    but does not move fails."""
    page, watch = intro_page
    interval = explorer_views(**DEFAULT).motion.flip_interval
    canvas = page.locator(".thandle-flip3d canvas.tf-canvas").first
    canvas.scroll_into_view_if_needed()
    seen = {}
    for label, t in (("start", 0.0), ("half", 0.5 * interval), ("over", interval)):
        state = _show(page, t)
        ratio = page.evaluate("() => window.devicePixelRatio")
        x, y, count = _vermillion_centroid(canvas.screenshot())
        assert count > 30, f"{label}: no vermillion pixels on the canvas"
        centre_y = state["centre"][1]
        seen[label] = (y / ratio - centre_y, state["ends"])
    height = page.evaluate("() => document.querySelector('.thandle-flip3d canvas').clientHeight")
    start, half, over = (seen[k][0] for k in ("start", "half", "over"))
    assert start < -0.1 * height, f"at t = 0 the crossbar's +x2 end is not up: {start:.1f} px"
    assert over > 0.1 * height, f"after one flip interval the +x2 end is not down: {over:.1f} px"
    assert abs(half) < 0.5 * abs(start), f"at the flip the crossbar does not lie across: {half:.1f} px"
    # the projected end points say the same
    (plus0, minus0), (plus1, minus1) = seen["start"][1], seen["over"][1]
    assert plus0[1] < minus0[1] and plus1[1] > minus1[1]
    assert not watch.errors, watch.errors


_FOCUS_JS = """() => {
  const style = getComputedStyle(document.activeElement);
  return [style.outlineStyle, parseFloat(style.outlineWidth)];
}"""


@pytest.mark.browser
def test_keyboard_alone_plays_pauses_sets_the_speed_and_the_time(intro_page):
    page, watch = intro_page
    page.evaluate("() => { const v = window.thandleFlip3d.instances[0]; v.play(); }")
    canvas = page.locator(".thandle-flip3d canvas.tf-canvas").first
    canvas.focus()
    outline = lambda: page.evaluate(_FOCUS_JS)  # noqa: E731
    page.keyboard.press("Tab")  # the play / pause button
    assert page.evaluate("() => document.activeElement.className") == "tf-play"
    style, width = outline()
    assert style != "none" and width >= 2, (style, width)
    page.keyboard.press("Space")
    assert not _state(page)["playing"], "Space on the button did not pause"
    paused = _state(page)["t"]
    page.wait_for_timeout(300)
    assert _state(page)["t"] == paused
    page.keyboard.press("Enter")
    assert _state(page)["playing"], "Enter on the button did not play"
    page.keyboard.press("Space")
    page.keyboard.press("Tab")  # the speed menu
    assert page.evaluate("() => document.activeElement.className") == "tf-speed"
    page.keyboard.press("Home")
    assert _state(page)["speed"] == "0.25" and _state(page)["rate"] == 0.25
    page.keyboard.press("ArrowDown")
    assert _state(page)["speed"] == "0.5"
    page.keyboard.press("Tab")  # the time slider
    assert page.evaluate("() => document.activeElement.className") == "tf-time"
    style, width = outline()
    assert style != "none" and width >= 2
    page.keyboard.press("End")
    state = _state(page)
    assert state["t"] == pytest.approx(state["window"], rel=1e-3), state
    page.keyboard.press("Home")
    for _ in range(5):
        page.keyboard.press("ArrowRight")
    moved = _state(page)
    assert 0.0 < moved["t"] < 0.1 * moved["window"], moved["t"]
    page.keyboard.press("Tab")  # reset
    page.keyboard.press("Enter")
    assert _state(page)["t"] == 0.0
    # the canvas turns and zooms from the keyboard too
    canvas.focus()
    before = page.evaluate("() => window.thandleFlip3d.instances[0].camera.position.toArray()")
    page.keyboard.press("ArrowLeft")
    page.keyboard.press("+")
    after = page.evaluate("() => window.thandleFlip3d.instances[0].camera.position.toArray()")
    assert np.linalg.norm(np.subtract(after, before)) > 1e-3
    assert np.linalg.norm(after) < np.linalg.norm(before), "+ did not zoom in"
    assert not watch.errors, watch.errors


@pytest.mark.browser
def test_reduced_motion_starts_paused(browser, serve_html):
    page, watch = _open(browser, f"{serve_html}/{INTRO}", reduced_motion="reduce")
    try:
        first = _state(page)
        page.wait_for_timeout(500)
        assert not first["playing"] and _state(page)["t"] == 0.0
        assert page.locator(".tf-play").first.inner_text() == "Play"
        assert not watch.errors, watch.errors
    finally:
        page.context.close()


_NO_WEBGL = """
const original = HTMLCanvasElement.prototype.getContext;
HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
  return /webgl/i.test(String(kind)) ? null : original.call(this, kind, ...rest);
};
"""


@pytest.mark.browser
def test_without_webgl_the_view_says_so_and_shows_a_still(browser, serve_html):
    context = browser.new_context(viewport={"width": 1100, "height": 900})
    context.add_init_script(_NO_WEBGL)
    page = context.new_page()
    page.set_default_timeout(LOADED_MS)
    watch = PageWatch(page)
    try:
        page.goto(f"{serve_html}/{INTRO}", wait_until="load")
        page.wait_for_function("() => window.thandleFlip3d && window.thandleFlip3d.ready")
        page.locator(".thandle-flip3d").first.scroll_into_view_if_needed()
        page.wait_for_function("() => window.thandleFlip3d.instances.length")
        page.wait_for_load_state("networkidle")
        note = page.locator(".thandle-flip3d .tf-nowebgl").first
        assert note.is_visible() and "WebGL is not available" in note.inner_text()
        still = page.locator(".thandle-flip3d img.tf-still").first
        assert still.is_visible() and page.evaluate("img => img.naturalWidth", still.element_handle()) > 100
        assert still.get_attribute("alt")
        assert page.locator(".thandle-flip3d canvas, .thandle-flip3d button").count() == 0, "dead controls"
        assert not watch.errors, watch.errors
    finally:
        context.close()


@pytest.mark.browser
@pytest.mark.parametrize("chapter", FLIP3D_PAGES)
def test_every_page_with_a_view_plays_it_with_no_error_and_no_outside_request(browser, serve_html, chapter):
    page, watch = _open(browser, f"{serve_html}/{chapter}")
    try:
        page.wait_for_load_state("networkidle")
        page.wait_for_function("() => window.thandleFlip3d.instances[0].state().playing")
        first = _state(page)
        page.wait_for_timeout(600)
        assert first["webgl"] and _state(page)["t"] > first["t"], f"{chapter}: the view does not play"
        assert not watch.errors, watch.errors
        assert not watch.outside(), watch.outside()
    finally:
        page.context.close()


@pytest.mark.browser
def test_the_explorer_reshapes_and_restarts_its_view_and_marks_its_time(explorer_page):
    page, watch = explorer_page
    page.wait_for_function("() => window.thandleFlip3d && window.thandleFlip3d.ready")
    assert page.evaluate("() => window.thandleFlip3d.instances.length") == 0, "a view out of sight started"
    assert not page.evaluate("() => Boolean(window.thandleThree)"), "three.js loaded for a view out of sight"
    page.locator(".tx-flip3d").first.scroll_into_view_if_needed()
    page.wait_for_function("() => window.thandleFlip3d.instances.length")
    page.locator(".tx-flip3d canvas").first.scroll_into_view_if_needed()
    page.wait_for_function("() => window.thandleFlip3d.instances[0].state().t > 0")
    values = {"a": 2.5, "b": 6.0, "R": 1.2, "axis": 3, "epsilon": 0.003}
    state = page.evaluate(
        "v => { const x = window.thandleExplorer.instances[0]; x.set(v);"
        " const s = window.thandleFlip3d.instances[0].state(); return s; }",
        values,
    )
    assert state["values"] == values and state["t"] < 0.1, state
    views = explorer_views(**values)
    assert state["window"] == pytest.approx(float(views.motion.t[-1]), rel=1e-12)
    state = _show(page, 7.5)
    expected = orientation_exact(views.body.moments, views.motion.omega0, [7.5]).as_matrix()[0]
    assert np.max(np.abs(np.reshape(state["matrix"], (3, 3)) - expected)) < 1e-8
    # the time is marked on omega(t): the overlay's line sits at t = 7.5 s
    marked = page.evaluate("""() => {
        const x = window.thandleExplorer.instances[0];
        const layer = x.omegaLayer.canvas, ctx = layer.getContext('2d');
        const ratio = layer.width / 680;
        const column = Math.round(x.omegaAxes.X(7.5) * ratio);
        const middle = Math.round(0.5 * (x.omegaAxes.top + x.omegaAxes.bottom) * ratio);
        const alpha = (x) => ctx.getImageData(x, middle, 1, 1).data[3];
        return [alpha(column), alpha(column + 40)];
    }""")
    assert marked[0] > 0 and marked[1] == 0, marked
    page.evaluate("() => window.thandleExplorer.instances[0].set({a: 3, b: 4, R: 1, axis: 2, epsilon: 0.01})")
    assert not watch.errors, watch.errors


@pytest.mark.browser
def test_a_book_opened_from_disk_shows_the_view(browser, built_html):
    page, watch = _open(browser, (built_html / INTRO).as_uri())
    try:
        assert _state(page)["webgl"]
        assert not watch.errors, watch.errors
    finally:
        page.context.close()
