"""The figures and animations of thandle.plotting.poinsot draw what the package computes."""

from __future__ import annotations

import numpy as np
import pytest

from thandle import THandle
from thandle.euler import polhode_period
from thandle.plotting.animation import MAX_HTML_BYTES, spin_funcanimation
from thandle.plotting.poinsot import (
    plot_energy_on_sphere,
    plot_herpolhode,
    rolling_animation,
    rolling_funcanimation,
)
from thandle.poinsot import herpolhode, invariable_plane

I = THandle(1.0, 3.0, 1.0, 4.0).principal_moments()


def lines3d(ax):
    return [line for line in ax.get_lines() if len(line.get_data_3d()[0]) > 2]


def test_level_curves_on_the_sphere_are_level_sets_of_T():
    fig = plot_energy_on_sphere(I, J=1.5, levels=3, n=60)
    curves = lines3d(fig.axes[0])
    assert len(curves) == 2 * 2 * 3 + 2  # two branches per level, 3 levels a side, two separatrices
    for line in curves:
        J = np.column_stack(line.get_data_3d())
        assert np.allclose(np.linalg.norm(J, axis=1), 1.5, atol=1e-10)
        T = 0.5 * np.sum(J**2 / I, axis=1)
        assert np.ptp(T) < 1e-10 * T.max()


def test_herpolhode_figure_draws_the_curve_inside_its_bounds():
    w0 = [0.6, 0.3, 0.9]
    duration = 3 * polhode_period(I, w0)
    fig = plot_herpolhode(I, w0, duration, n=500)
    ax = fig.axes[0]
    curve = next(line for line in ax.get_lines() if line.get_label() == "herpolhode")
    drawn = np.column_stack(curve.get_data())
    assert np.allclose(drawn, herpolhode(I, w0, np.linspace(0.0, duration, 500)), atol=1e-12)
    radii = [np.hypot(*line.get_data()).mean() for line in ax.get_lines() if line.get_linestyle() == "--"]
    r = np.hypot(*drawn.T)
    assert min(radii) - 1e-9 <= r.min() and r.max() <= max(radii) + 1e-9


def test_rolling_ellipsoid_touches_the_plane_at_omega():
    w0 = [0.02, 1.0, 0.0]
    P = polhode_period(I, w0)
    anim = rolling_funcanimation(I, w0, P, frames=5, dpi=20)
    _, height = invariable_plane(I, w0)
    for i in range(5):
        artists = anim._func(i)
        contact = next(a for a in artists if getattr(a, "get_marker", lambda: None)() == "o")
        x, y, z = (float(v[0]) for v in contact.get_data_3d())
        assert abs(z - height) < 1e-12 * height
        assert np.allclose([x, y], herpolhode(I, w0, [anim.rolling_times[i]])[0], atol=1e-12)


@pytest.mark.parametrize("w0", [[1.0, 0.35, 0.35], [0.02, 1.0, 0.0]])
def test_rolling_animation_at_the_chapter_settings_fits_the_budget(w0):
    html = rolling_animation(I, w0, polhode_period(I, w0), frames=36)
    assert html.count("data:image/jpeg") == 36 and len(html) <= MAX_HTML_BYTES and "http" not in html


def test_marked_axis_follows_the_body():
    handle = THandle(1.0, 3.0, 1.0, 4.0)
    anim = spin_funcanimation(handle, [0.05, 1.0, 0.0], 30.0, frames=4, dpi=20, mark_axis=3)
    motion = anim.spin_motion
    index = np.searchsorted(motion.t, anim.spin_times)
    for i in range(4):
        artists = anim._func(i)
        marked = artists[3]  # body, x2 line, x2 tip, then the marked axis
        ends = np.column_stack(marked.get_data_3d())
        direction = (ends[1] - ends[0]) / np.linalg.norm(ends[1] - ends[0])
        assert np.allclose(direction, motion.rotation[index[i]].apply([0.0, 0.0, 1.0]), atol=1e-12)


def test_rolling_frames_are_drawn_once():
    from thandle.plotting.animation import animation_html

    anim = rolling_funcanimation([1.0, 2.0, 3.0], [0.2, 1.0, 0.6], 5.0, frames=3, dpi=20)
    draws = []
    anim._fig.canvas.mpl_connect("draw_event", draws.append)
    assert animation_html(anim, alt="rolling").count("data:image/jpeg") == 3
    assert len(draws) == 3
