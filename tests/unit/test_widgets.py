"""Tests of the explorer: its model (thandle.explorer_model), its figures
(thandle.plotting.explorer) and the widget (thandle.widgets), without a kernel or a browser."""

from __future__ import annotations

import io
import math

import numpy as np
import pytest
from common import ROOT
from PIL import Image

from thandle import THandle, widgets
from thandle.book import BOOK_HANDLE, STEEL_DENSITY
from thandle.explorer_model import SLIDERS, body_views, explorer_views, summary_lines
from thandle.flip import flip_interval, flip_times, perturbed_spin
from thandle.plotting import explorer as views_plot
from thandle.plotting.style import new_figure

SQRT3 = math.sqrt(3.0)


@pytest.fixture(scope="module")
def ex():
    return widgets.Explorer(dpi=40)


def decode(data: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(data)).convert("RGB"), dtype=float)


# --------------------------------------------------------------------------------------
# the model: physics


@pytest.mark.parametrize("a, b", [(3.0, 4.0), (5.0, 0.8), (2.0, 7.5), (0.5, 0.1)])
def test_moments_and_mass_are_those_of_the_steel_composite_body(a, b):
    """The explorer's R is in centimetres and its handle is steel: kg m^2 and kg, as THandle."""
    for R in (0.5, 1.0, 2.0):
        steel = THandle.from_ratios(a, b, R / 100, density=STEEL_DENSITY)
        body = body_views(a, b, R)
        np.testing.assert_allclose(body.moments, steel.principal_moments(), rtol=1e-12, atol=0.0)
        assert body.mass == pytest.approx(steel.mass, rel=1e-12, abs=0.0)


def test_the_starting_handle_is_the_book_handle_and_the_text_says_so_in_cm_g_and_kg_m2():
    views = explorer_views()  # the sliders' starting values
    np.testing.assert_allclose(views.body.moments, BOOK_HANDLE.principal_moments(), rtol=1e-12, atol=0.0)
    assert views.body.mass == pytest.approx(BOOK_HANDLE.mass, rel=1e-12, abs=0.0)
    handle, moments = summary_lines(views)[:2]
    cm = {name: 100 * getattr(BOOK_HANDLE, name) for name in ("R1", "H1", "H2")}
    assert handle == (
        f"Handle: steel, R1 = R2 = {cm['R1']:.3g} cm, H1 = {cm['H1']:.3g} cm, H2 = {cm['H2']:.3g} cm "
        f"(a = 3, b = 4), mass {1000 * BOOK_HANDLE.mass:.4g} g"
    )
    I1, I2, I3 = BOOK_HANDLE.principal_moments()
    assert moments == f"Moments: I1 = {I1:.4g}, I2 = {I2:.4g}, I3 = {I3:.4g} kg m^2"
    assert handle.startswith("Handle: steel, R1 = R2 = 1 cm, H1 = 3 cm, H2 = 4 cm") and " m," not in handle
    assert f"at {views.motion.spin:.3g} rad/s" in summary_lines(views)[3]


def test_the_radius_changes_moments_and_mass_in_the_text_but_no_time():
    small, large = (summary_lines(explorer_views(3.0, 4.0, R=R)) for R in (1.0, 2.0))
    assert "R1 = R2 = 2 cm, H1 = 6 cm, H2 = 8 cm" in large[0] and small[0] != large[0]
    assert small[1] != large[1]  # the moments grow like R^5 ...
    assert small[2:] == large[2:]  # ... and the flips (times in s, rates) stay


@pytest.mark.parametrize(
    "a, b, axis", [(3.0, 4.0, 2), (3.0, 4.0, 1), (3.0, 4.0, 3), (5.0, 0.8, 1), (2.0, 7.5, 3)]
)
def test_trajectory_lies_on_the_unit_ellipsoid_and_keeps_its_momentum(a, b, axis):
    views = explorer_views(a, b, axis=axis, epsilon=0.05)
    moments, path = np.asarray(views.body.moments), np.asarray(views.motion.trajectory)
    # energy: sum (J_k / sqrt(2T))^2 / I_k = 1 at every time, to rounding of the exact solution
    np.testing.assert_allclose((path**2 / moments).sum(axis=1), 1.0, rtol=1e-10)
    # |J| is conserved too
    norms = np.linalg.norm(path, axis=1)
    np.testing.assert_allclose(norms, norms[0], rtol=1e-10)
    # every curve of the family lies on the same ellipsoid
    family = np.asarray(views.body.family)
    np.testing.assert_allclose((family**2 / moments).sum(axis=-1), 1.0, rtol=1e-10)


def test_flips_agree_with_a_root_search_on_the_exact_solution():
    for a, b in [(3.0, 4.0), (5.0, 0.8), (2.0, 7.5)]:
        views = explorer_views(a, b, axis=explorer_views(a, b).body.intermediate, epsilon=0.02)
        motion = views.motion
        assert motion.kind == "unstable"
        searched = flip_times(views.body.moments, motion.omega0, float(motion.t[-1]))
        np.testing.assert_allclose(motion.flip_times, searched, rtol=1e-9)
        assert motion.flip_interval == pytest.approx(
            flip_interval(views.body.moments, motion.omega0), rel=1e-12
        )
        # the small-epsilon law differs from the exact interval by O(epsilon^2)
        assert abs(motion.predicted_interval / motion.flip_interval - 1) < 10 * 0.02**2
        # omega along the spun axis really changes sign at each flip
        q = motion.axis - 1
        assert motion.flip_times.size == 3  # the window holds three flips
        for time in motion.flip_times:
            before = np.searchsorted(motion.t, time) - 1
            assert np.sign(motion.omega[before, q]) != np.sign(motion.omega[before + 2, q])


def test_spin_about_the_intermediate_axis_is_perturbed_spin():
    views = explorer_views(3.0, 4.0, axis=2, epsilon=0.01)
    np.testing.assert_array_equal(views.motion.omega0, perturbed_spin(views.body.moments, 1.0, 0.01))


@pytest.mark.parametrize("axis", [1, 3])
def test_spin_about_a_stable_axis_never_flips(axis):
    motion = explorer_views(3.0, 4.0, axis=axis, epsilon=0.1).motion
    assert motion.kind == "stable" and motion.flip_times.size == 0 and motion.flip_interval is None
    assert np.all(np.asarray(motion.omega)[:, axis - 1] > 0)  # the spun component keeps its sign
    assert math.isfinite(motion.period) and motion.t[-1] >= motion.period


def test_family_curves_are_coloured_by_the_axis_they_circle():
    body = body_views(3.0, 4.0)
    for pair, encircled in zip(body.family, body.family_axes):
        # along the encircled axis the component keeps one sign on each branch
        for branch in pair:
            component = branch[:, encircled - 1]
            assert np.all(component > 0) or np.all(component < 0)


def test_radius_does_not_change_omega():
    """Euler's equations are homogeneous in the moments, which scale like R^5."""
    small = explorer_views(3.0, 4.0, R=0.5).motion.omega
    large = explorer_views(3.0, 4.0, R=2.0).motion.omega
    np.testing.assert_allclose(small, large, rtol=1e-12, atol=1e-14)


def test_the_views_are_read_only():
    views = explorer_views(3.0, 4.0)
    with pytest.raises(ValueError):
        views.body.moments[0] = 1.0
    with pytest.raises(ValueError):
        views.motion.omega[0, 0] = 1.0


# --------------------------------------------------------------------------------------
# degenerate handles


def test_degenerate_handle_is_explained_not_an_exception():
    views = explorer_views(3.0, SQRT3, axis=2, epsilon=0.01)  # I1 = I2 exactly (b = sqrt 3)
    assert views.body.intermediate is None and views.body.equal_pair == (1, 2)
    assert views.motion.kind == "degenerate" and views.motion.flip_times.size == 0
    text = "\n".join(summary_lines(views))
    assert "No intermediate axis: I1 = I2" in text and "symmetric about x3" in text
    for figure in (views_plot.region_figure, views_plot.polhode_figure, views_plot.omega_figure):
        figure(views, dpi=30)


def test_a_handle_near_a_boundary_is_pointed_out():
    """I1 - I2 = b (b^2 - 3) in units of pi R^5 / 12 (the geometry chapter): tiny just above sqrt 3."""
    moments = THandle.from_ratios(3.0, 1.74).principal_moments()
    gap = abs(moments[0] - moments[1]) / max(moments[0], moments[1])
    assert gap == pytest.approx(1.74 * (1.74**2 - 3) * math.pi / 12 / moments[0], rel=1e-9)
    text = "\n".join(summary_lines(explorer_views(3.0, 1.74)))
    assert f"I1 and I2 differ by only {100 * gap:.2g} %" in text
    assert "Near a boundary" not in "\n".join(summary_lines(explorer_views(3.0, 4.0)))


def test_degenerate_handle_in_the_widget(ex):
    ex.sliders["b"].value = SQRT3
    try:
        assert "No intermediate axis" in ex.summary.value and "Traceback" not in ex.summary.value
        assert ex.views.body.intermediate is None
    finally:
        ex.sliders["b"].value = 4.0


def test_an_error_in_the_update_becomes_text(ex, monkeypatch):
    def broken(*args, **kwargs):
        raise ValueError("b must be fine, got 99")

    monkeypatch.setattr(widgets, "explorer_views", broken)
    ex.sliders["a"].value = 4.0
    assert "cannot be shown" in ex.summary.value and "b must be fine" in ex.summary.value
    monkeypatch.undo()
    ex.sliders["a"].value = 3.0
    assert "Intermediate axis: x2" in ex.summary.value


# --------------------------------------------------------------------------------------
# the widget


def test_widget_builds_and_shows_jpeg_images(ex):
    assert isinstance(ex.widget, widgets.widgets.Box)
    assert set(ex.images) == {"region", "polhode", "omega"}
    for image in ex.images.values():
        assert image.format == "jpeg" and image.value[:2] == b"\xff\xd8"
    bundle = ex._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle


def test_sliders_are_bounded_to_valid_values(ex):
    for name in ("a", "b", "R"):
        slider = ex.sliders[name]
        assert 0 < slider.min < slider.max and slider.continuous_update is False
    assert ex.sliders["a"].max <= 10 and ex.sliders["b"].max <= 10  # the region map's window
    epsilon = ex.sliders["epsilon"]
    assert 0 < 10**epsilon.min < 10**epsilon.max < 1 and epsilon.continuous_update is False
    assert [value for _, value in ex.sliders["axis"].options] == [1, 2, 3]
    # every corner of the ranges gives views without an exception
    for a in SLIDERS["a"][:2]:
        for b in SLIDERS["b"][:2]:
            for axis in (1, 2, 3):
                for log_eps in SLIDERS["log10_epsilon"][:2]:
                    explorer_views(a, b, axis=axis, epsilon=10**log_eps)


def test_changing_b_updates_text_and_figures(ex):
    before = {name: image.value for name, image in ex.images.items()}
    ex.sliders["b"].value = 6.0
    try:
        moments = THandle(R1=0.01, H1=0.03, R2=0.01, H2=0.06, density=STEEL_DENSITY).principal_moments()
        text = ex.summary.value
        for k, moment in enumerate(moments, start=1):
            assert f"I{k} = {moment:.4g}" in text
        # at a = 3, b = 6 the handle is in the green wedge of the map (x3 intermediate): see
        # the geometry chapter; here from the moments themselves
        assert int(np.argsort(moments)[1]) + 1 == 3 and "Intermediate axis: x3" in text
        assert all(ex.images[name].value != before[name] for name in before)
    finally:
        ex.sliders["b"].value = 4.0


def test_changing_epsilon_leaves_the_region_map_alone(ex):
    region, omega = ex.images["region"].value, ex.images["omega"].value
    ex.sliders["epsilon"].value = 1e-3
    try:
        assert ex.images["region"].value == region
        assert ex.images["omega"].value != omega
        assert "epsilon = 0.001" in ex.summary.value
    finally:
        ex.sliders["epsilon"].value = 1e-2


def test_blitted_region_map_matches_a_full_redraw(ex):
    ex.sliders["b"].value = 7.0
    try:
        canvas = ex._canvases["region"]
        blitted = decode(ex.images["region"].value)
        full = decode(canvas.redraw())
        assert blitted.shape == full.shape
        assert np.abs(blitted - full).mean() < 1.0  # JPEG noise only
        # and the marker really moved: the picture differs from the one at b = 4
        ex.sliders["b"].value = 4.0
        assert np.abs(decode(ex.images["region"].value) - full).mean() > 0.5
    finally:
        ex.sliders["b"].value = 4.0


# --------------------------------------------------------------------------------------
# figures


def test_draw_functions_replace_only_their_own_artists():
    fig, ax = new_figure()
    ax.plot([0, 1], [0, 1], gid="mine")
    for b in (4.0, 5.0, 6.0):
        views_plot.draw_omega_view(ax, explorer_views(3.0, b))
    lines = [line for line in ax.get_lines() if views_plot.is_explorer_artist(line)]
    flips = explorer_views(3.0, 6.0).motion.flip_times.size
    assert len(lines) == 3 + flips + 1  # omega components, flips, zero line
    assert any(line.get_gid() == "mine" for line in ax.get_lines())


def test_region_marker_sits_at_a_b():
    fig = views_plot.region_figure(explorer_views(2.5, 7.0), dpi=30)
    (marker,) = [line for line in fig.axes[0].get_lines() if views_plot.is_explorer_artist(line)]
    np.testing.assert_array_equal(marker.get_xydata(), [[2.5, 7.0]])


def test_sweep_animation_has_a_frame_per_b():
    from thandle.plotting.animation import animation_html

    html = animation_html(views_plot.sweep_animation([1.0, 3.0, 5.0], dpi=20), alt="a sweep")
    assert html.count(";base64,") == 3 and 'alt="a sweep"' in html


# --------------------------------------------------------------------------------------
# bad input names the argument


GOOD = explorer_views(3.0, 4.0)

# Bad input to the explorer's functions and widgets is the battery's (tests/unit/test_bad_input.py).


# --------------------------------------------------------------------------------------
# make explorer


def test_make_explorer_serves_the_explorer_chapter_on_loopback_only():
    import subprocess

    done = subprocess.run(
        ["make", "-s", "-n", "explorer", "EXPLORER_PORT=8901"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    )
    command = done.stdout[done.stdout.index("cd chapters") :]
    assert "/voila 18-explorer.ipynb " in command and "--no-browser" in command
    assert "--Voila.ip=127.0.0.1" in command and "--port=8901" in command
    assert "show_tracebacks=False" in command


def test_the_views_records_belong_to_explorer_model_and_pickle():
    """The records are built by the kernel but carry the public module's name: they are
    documented as thandle.explorer_model's and survive a pickle round trip."""
    import pickle

    from thandle import explorer_model

    views = explorer_views(3.0, 4.0, axis=2, epsilon=0.01)
    for record in (views, views.body, views.motion):
        assert type(record).__module__ == "thandle.explorer_model"
        assert getattr(explorer_model, type(record).__name__) is type(record)
    back = pickle.loads(pickle.dumps(views))
    assert type(back) is type(views) and back.motion.flip_interval == views.motion.flip_interval
    assert np.array_equal(back.body.family, views.body.family) and np.array_equal(
        back.motion.omega, views.motion.omega
    )
