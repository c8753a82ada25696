"""The static explorer in a real browser (Debian's chromium) on the built book, with no kernel.

Its numbers are checked against thandle for 200 random handles (moments, period and
time between flips to 1e-9 relative, intermediate axis and kind identical, omega(t) to
1e-8 of |omega0| at 100 times over two flips), and its controls as a reader uses them:
a slider dragged with the mouse, a value typed, a slider moved with the keyboard, the
ellipsoid dragged round; every view changes (the text, the marker on the map, each
canvas), bad values get a visible message, and nothing errs or leaves the machine.
(How long an update takes is measured by `make bench`, benchmarks/bench_static_explorer.py.)
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from browser_audit import PageWatch, explorer_at_times, open_explorer
from slider_params import random_params

from thandle.euler import torque_free_exact
from thandle.explorer_model import SLIDERS, explorer_views, summary_lines
from thandle.plotting.style import AXIS_COLORS

CHAPTER = "chapters/18-explorer.html"
GEOMETRY = "chapters/15-thandle-geometry.html"
SIZE_LIMIT = 300 * 1024  # bytes: the explorer's JavaScript and data, uncompressed
EXPLORER_FILES = (
    "thandle-explorer.mjs",
    "thandle-explorer-model.mjs",
    "thandle-explorer-data.mjs",
    "thandle-explorer-map.png",
    "thandle-explorer.css",
    "thandle-explorer-classic.js",
)


def _relative(actual, expected, rtol: float) -> bool:
    if expected is None or actual is None:
        return actual is expected
    if not math.isfinite(expected):
        return actual == expected
    return abs(actual - expected) <= rtol * abs(expected)


def test_explorer_files_are_small_and_in_the_book(built_html):
    sizes = {}
    for name in EXPLORER_FILES:
        path = built_html / "_static" / name
        assert path.is_file(), f"{name} is not in the built book's _static/"
        sizes[name] = path.stat().st_size
    assert sum(sizes.values()) <= SIZE_LIMIT, sizes
    page = (built_html / CHAPTER).read_text()
    assert 'class="thandle-static-explorer"' in page
    assert 'type="module"' in page and "thandle-explorer.mjs" in page


@pytest.fixture(scope="module")
def explorer_page(browser, serve_html):
    page, watch = open_explorer(browser, f"{serve_html}/{CHAPTER}")
    yield page, watch
    page.close()


pytestmark = pytest.mark.browser


def test_views_agree_with_explorer_views_for_200_random_handles(explorer_page):
    page, watch = explorer_page
    params = random_params(200, seed=2016)
    got = page.evaluate("params => params.map(p => window.thandleExplorer.views(p))", params)
    problems = []
    for p, js in zip(params, got):
        views = explorer_views(**p)
        body, motion = views.body, views.motion
        if "error" in js:
            problems.append(f"{p}: {js['error']}")
            continue
        if not all(_relative(x, y, 1e-9) for x, y in zip(js["moments"], body.moments.tolist())):
            problems.append(f"{p}: moments {js['moments']} != {body.moments.tolist()}")
        if not _relative(js["mass"], body.mass, 1e-9):
            problems.append(f"{p}: mass {js['mass']} != {body.mass}")
        # the steel handle in cm and g, its moments in kg m^2: the density and the unit of R
        # come from the data the book was built with
        if js["summary"][:2] != summary_lines(views)[:2]:
            problems.append(f"{p}: text {js['summary'][:2]} != {summary_lines(views)[:2]}")
        if js["intermediate"] != (body.intermediate or 0):
            problems.append(f"{p}: intermediate {js['intermediate']} != {body.intermediate}")
        if js["kind"] != motion.kind:
            problems.append(f"{p}: kind {js['kind']} != {motion.kind}")
        if not _relative(js["period"], motion.period, 1e-9):
            problems.append(f"{p}: period {js['period']} != {motion.period}")
        if not _relative(js["flipInterval"], motion.flip_interval, 1e-9):
            problems.append(f"{p}: flip interval {js['flipInterval']} != {motion.flip_interval}")
    assert not problems, "\n".join(problems[:20])
    kinds = {js["kind"] for js in got}
    assert kinds >= {"stable", "unstable"}, kinds
    assert not watch.errors, watch.errors


def test_omega_agrees_with_torque_free_exact_over_two_flips(explorer_page):
    page, watch = explorer_page
    cases = []
    for p in random_params(200, seed=2016):
        views = explorer_views(**p)
        motion = views.motion
        # two flips, or two periods of the wobble when nothing flips
        span = (
            2 * motion.flip_interval
            if motion.flip_interval
            else (2 * motion.period if math.isfinite(motion.period) else 40 * math.pi)
        )
        cases.append((p, np.linspace(0.0, span, 100), views))
    got = explorer_at_times(page, "omega", cases)
    worst = 0.0
    for (p, t, views), rows in zip(cases, got):
        assert isinstance(rows, list), f"{p}: {rows}"
        motion = views.motion
        expected = torque_free_exact(views.body.moments, motion.omega0, t)
        error = float(np.max(np.abs(np.asarray(rows) - expected))) / float(np.linalg.norm(motion.omega0))
        worst = max(worst, error)
        assert error <= 1e-8, f"{p}: omega differs by {error:.3g} |omega0|"
    assert worst < 1e-8
    assert not watch.errors, watch.errors


_STATE_JS = """
() => {
  const x = window.thandleExplorer.instances[0];
  const root = x.root;
  return {
    summary: root.querySelector('.tx-summary').innerText,
    message: root.querySelector('.tx-message').hidden ? '' : root.querySelector('.tx-message').innerText,
    marker: [Number(x.mapCanvas.dataset.markerX), Number(x.mapCanvas.dataset.markerY)],
    map: x.mapCanvas.toDataURL(), polhode: x.polhodeCanvas.toDataURL(), omega: x.omegaCanvas.toDataURL(),
    values: {...x.values},
    boxes: Object.fromEntries(Object.entries(x.inputs).map(([k, v]) => [k, v.box.value])),
  };
}
"""

_PIXEL_JS = """
() => {
  const x = window.thandleExplorer.instances[0];
  const canvas = x.mapCanvas;
  const [mx, my] = [Number(canvas.dataset.markerX), Number(canvas.dataset.markerY)];
  const ratio = canvas.width / parseFloat(canvas.style.width);
  const context = canvas.getContext('2d');
  const data = context.getImageData(Math.round(mx * ratio), Math.round(my * ratio), 1, 1).data;
  return [data[0], data[1], data[2], x.views.body.intermediate];
}
"""


def _hex(rgb) -> str:
    return "#" + "".join(f"{v:02X}" for v in rgb)


def _changed(before: dict, after: dict) -> list[str]:
    """The views that did NOT change between two states."""
    same = [name for name in ("summary", "map", "polhode", "omega") if before[name] == after[name]]
    if before["marker"] == after["marker"]:
        same.append("marker")
    return same


def test_drag_a_slider_and_type_a_value_and_every_view_changes(explorer_page):
    page, watch = explorer_page
    root = page.locator(".thandle-static-explorer").first
    start = page.evaluate(_STATE_JS)
    assert "Intermediate axis: x2" in start["summary"] and start["values"]["b"] == 4
    # the starting handle is the book's steel handle, in centimetres, at 1 rad/s
    book = summary_lines(explorer_views(3.0, 4.0, R=1.0, axis=2, epsilon=0.01))
    assert book[0].startswith("Handle: steel, R1 = R2 = 1 cm, H1 = 3 cm, H2 = 4 cm")
    assert book[0] in start["summary"] and book[1] in start["summary"], start["summary"]
    assert root.get_by_label("R (cm)", exact=True).count() == 1, "the radius slider is not labelled in cm"
    # the marker sits where the map puts b = 4, in the colour of x2
    r, g, b, axis = page.evaluate(_PIXEL_JS)
    assert axis == 2 and _hex((r, g, b)) == AXIS_COLORS[2].upper(), (r, g, b)

    # drag the b slider with the mouse, to the left: a short crossbar, x1 intermediate
    slider = root.get_by_label("b = H2/R", exact=True)
    slider.scroll_into_view_if_needed()
    box = slider.bounding_box()
    page.mouse.move(box["x"] + box["width"] * 0.39, box["y"] + box["height"] / 2)
    page.mouse.down()
    page.mouse.move(box["x"] + box["width"] * 0.05, box["y"] + box["height"] / 2, steps=8)
    page.mouse.up()
    dragged = page.evaluate(_STATE_JS)
    assert dragged["values"]["b"] < 1.0, dragged["values"]
    assert not _changed(start, dragged), f"not redrawn after dragging b: {_changed(start, dragged)}"
    assert "Intermediate axis: x1" in dragged["summary"]
    assert float(dragged["boxes"]["b"]) == pytest.approx(dragged["values"]["b"]), (
        "the value shown is not the slider's"
    )
    assert dragged["marker"][1] > start["marker"][1], "the marker did not move down the map"
    r, g, b, axis = page.evaluate(_PIXEL_JS)
    assert axis == 1 and _hex((r, g, b)) == AXIS_COLORS[1].upper()

    # type a value for a
    field = root.get_by_label("a = H1/R, typed value")
    field.fill("7.5")
    field.press("Enter")
    typed = page.evaluate(_STATE_JS)
    assert typed["values"]["a"] == 7.5 and "a = 7.5" in typed["summary"]
    assert not _changed(dragged, typed), f"not redrawn after typing a: {_changed(dragged, typed)}"
    assert typed["marker"][0] > dragged["marker"][0]

    # the spin axis and the tip
    root.get_by_label("x3", exact=True).check()
    spun = page.evaluate(_STATE_JS)
    assert "Spin about x3 at 1 rad/s" in spun["summary"] and spun["omega"] != typed["omega"]
    eps = root.get_by_label("tip \u03b5", exact=True)
    eps.focus()
    eps.press("ArrowRight")  # the keyboard moves a slider too
    tipped = page.evaluate(_STATE_JS)
    assert tipped["values"]["epsilon"] > spun["values"]["epsilon"]
    assert tipped["summary"] != spun["summary"] and tipped["omega"] != spun["omega"]

    # turn the ellipsoid by dragging it, and with the arrow keys
    canvas = root.locator("canvas.tx-polhode")
    canvas.scroll_into_view_if_needed()
    area = canvas.bounding_box()
    page.mouse.move(area["x"] + area["width"] / 2, area["y"] + area["height"] / 2)
    page.mouse.down()
    page.mouse.move(area["x"] + area["width"] / 2 + 60, area["y"] + area["height"] / 2 + 20, steps=5)
    page.mouse.up()
    turned = page.evaluate(_STATE_JS)
    assert turned["polhode"] != tipped["polhode"], "dragging did not turn the ellipsoid"
    canvas.focus()
    canvas.press("ArrowLeft")
    assert page.evaluate(_STATE_JS)["polhode"] != turned["polhode"], "the arrow keys did not turn it"

    assert not watch.errors, watch.errors
    assert not watch.outside(), watch.outside()


@pytest.mark.parametrize(
    "typed, shown, message",
    [
        ("-3", 0.2, "must be positive"),
        ("0", 0.2, "must be positive"),
        ("25", 10.0, "above the slider's range"),
        ("0.1", 0.2, "below the slider's range"),
        ("abc", None, "is not a number"),
        ("NaN", None, "is not a number"),
        ("", None, "is not a number"),
    ],
)
def test_bad_typed_values_are_clamped_or_refused_with_a_message(explorer_page, typed, shown, message):
    page, watch = explorer_page
    root = page.locator(".thandle-static-explorer").first
    before = page.evaluate(_STATE_JS)
    field = root.get_by_label("b = H2/R, typed value")
    field.fill(typed)
    field.press("Enter")
    after = page.evaluate(_STATE_JS)
    assert message in after["message"], after["message"]
    assert page.locator(".thandle-static-explorer .tx-message").first.is_visible()
    expected = before["values"]["b"] if shown is None else shown
    assert after["values"]["b"] == expected
    assert float(after["boxes"]["b"]) == pytest.approx(expected), "the box does not show the value in use"
    assert not watch.errors, watch.errors


def test_bad_values_passed_to_the_api_are_refused_without_throwing(explorer_page):
    page, watch = explorer_page
    results = page.evaluate("""() => [
        window.thandleExplorer.views({a: -1, b: 4, R: 1, axis: 2, epsilon: 0.01}),
        window.thandleExplorer.views({a: 3, b: NaN, R: 1, axis: 2, epsilon: 0.01}),
        window.thandleExplorer.views({a: 3, b: 4, R: 0, axis: 2, epsilon: 0.01}),
        window.thandleExplorer.views({a: 3, b: 40, R: 1, axis: 2, epsilon: 0.01}),
        window.thandleExplorer.views({a: 3, b: 4, R: 1, axis: 7, epsilon: 0.01}),
        window.thandleExplorer.views(undefined),
        window.thandleExplorer.omega({a: 3, b: 4, R: 1, axis: 2, epsilon: 2}, [0, 1]),
        window.thandleExplorer.omega({a: 3, b: 4, R: 1, axis: 2, epsilon: 0.01}, 'later'),
    ]""")
    assert all(set(r) == {"error"} and r["error"] for r in results), results
    instance = page.evaluate(
        "() => { const x = window.thandleExplorer.instances[0];"
        " x.set({a: -5, R: 'wide'}); return [x.values.a, x.values.R,"
        " x.root.querySelector('.tx-message').innerText]; }"
    )
    assert (
        instance[0] == SLIDERS["a"][0] and "must be positive" in instance[2] and "not a number" in instance[2]
    )
    assert not watch.errors, watch.errors


def test_the_geometry_chapter_has_its_own_explorer(browser, serve_html):
    page = browser.new_page()
    watch = PageWatch(page)
    try:
        page.goto(f"{serve_html}/{GEOMETRY}", wait_until="load")
        page.wait_for_function("() => window.thandleExplorer && window.thandleExplorer.ready", timeout=15000)
        page.wait_for_load_state("networkidle")
        state = page.evaluate(
            "() => window.thandleExplorer.instances.map(x => [x.values.a, x.values.b,"
            " x.root.querySelector('.tx-summary').innerText])"
        )
        assert len(state) == 1 and state[0][:2] == [4, 4] and "Intermediate axis: x2" in state[0][2]
        assert not page.locator(".thandle-explorer-fallback").count(), "the fallback text is still shown"
    finally:
        page.close()
    assert not watch.errors, watch.errors
    assert not watch.outside(), watch.outside()


_UNDER_MARKER_JS = """
(values) => {
  const x = window.thandleExplorer.instances[0];
  x.set(values);
  const canvas = x.mapCanvas;
  const [mx, my] = [Number(canvas.dataset.markerX), Number(canvas.dataset.markerY)];
  // the map image thandle rendered at build time, without the marker, at the marker's place
  const probe = document.createElement('canvas');
  const map = new Image();
  return new Promise((resolve) => {
    map.onload = () => {
      probe.width = map.naturalWidth; probe.height = map.naturalHeight;
      const ctx = probe.getContext('2d');
      ctx.drawImage(map, 0, 0);
      const d = ctx.getImageData(Math.round(mx), Math.round(my), 1, 1).data;
      resolve([d[0], d[1], d[2], x.views.body.intermediate]);
    };
    map.src = new URL('../_static/thandle-explorer-map.png', location.href).href;
  });
}
"""


def _hue(rgb) -> float:
    import colorsys

    return 360.0 * colorsys.rgb_to_hsv(*(v / 255 for v in rgb))[0]


@pytest.mark.parametrize("a, b", [(3.0, 4.0), (3.0, 1.0), (2.0, 8.0), (9.0, 9.0), (6.0, 0.5)])
def test_the_marker_sits_in_the_region_of_its_intermediate_axis(explorer_page, a, b):
    """Read back in pixels: under the marker, the map thandle drew has the colour of the
    intermediate axis that the explorer reports (and Python computes) for that handle."""
    page, watch = explorer_page
    r, g, bl, axis = page.evaluate(_UNDER_MARKER_JS, {"a": a, "b": b, "R": 1.0})
    assert axis == explorer_views(a, b).body.intermediate
    hues = {k: _hue(tuple(int(AXIS_COLORS[k][i : i + 2], 16) for i in (1, 3, 5))) for k in (1, 2, 3)}
    seen = _hue((r, g, bl))
    nearest = min(hues, key=lambda k: min(abs(seen - hues[k]), 360 - abs(seen - hues[k])))
    assert nearest == axis, f"under the marker at a = {a}, b = {b}: colour {(r, g, bl)}, hue {seen:.0f}"
    assert not watch.errors, watch.errors


def test_a_book_opened_from_disk_gets_the_classic_copy(browser, built_html):
    """On file:// the browser refuses the ES module; the page then loads the classic copy
    that tools/write_explorer_data.py joins from the same modules, and the explorer works."""
    page = browser.new_page()
    errors = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    try:
        page.goto((built_html / CHAPTER).as_uri(), wait_until="load")
        page.wait_for_function("() => window.thandleExplorer && window.thandleExplorer.ready", timeout=15000)
        params = {"a": 2.5, "b": 6.0, "R": 1.2, "axis": 3, "epsilon": 0.003}
        got = page.evaluate("p => window.thandleExplorer.views(p)", params)
        views = explorer_views(**params)
        assert got["kind"] == views.motion.kind and got["intermediate"] == views.body.intermediate
        assert _relative(got["period"], views.motion.period, 1e-9)
        assert got["summary"][:2] == summary_lines(views)[:2], got["summary"]  # the classic copy's data
        assert page.evaluate("() => window.thandleExplorer.instances.length") == 1
        assert not page.locator(".thandle-explorer-fallback").count()
    finally:
        page.close()
    assert not errors, errors
