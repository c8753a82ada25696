"""The heavy symmetric top as an HTML animation that plays without a kernel.

The top is drawn as its figure axis (from the fixed tip at the origin) carrying a
disc, with a vermillion spoke along the body axis x1 so that the spin can be seen,
and the green trace of the axis's end: the curve of
:func:`thandle.plotting.top.plot_figure_axis_paths`. The motion comes from
:func:`thandle.top.solve_heavy_top`; the HTML from :func:`thandle.plotting.animation.animation_html`
(offline, alt text, stable ids).

Examples
--------
>>> html = heavy_top_animation(1.0, 0.5, 1.0, 0.5, 0.0, 10.0, 0.0, duration=1.0, frames=2, dpi=20)
>>> html.count("data:image/jpeg;base64"), "http" in html
(2, False)
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from .._kernels.top import solve
from .._validation import count, positive_number, text
from ..top import check_top_arguments, solve_heavy_top
from .animation import animation_html
from .style import AXIS_COLORS, PALETTE

__all__ = ["heavy_top_funcanimation", "heavy_top_animation"]


def heavy_top_funcanimation(
    I1, I3, mgl, theta0, phidot0, psidot0, thetadot0, duration, frames=40, fps=10, dpi=60, figsize=(3.6, 3.6)
):
    """The heavy top on its tip, as a :class:`matplotlib.animation.FuncAnimation`.

    Parameters
    ----------
    I1, I3, mgl, theta0, phidot0, psidot0, thetadot0
        As in :func:`thandle.top.solve_heavy_top` (kg m^2, N m, rad, rad/s).
    duration : float
        Simulated time shown (s), positive.
    frames : int, optional
        Number of frames (at least 2).
    fps : int, optional
        Frames per second when played.
    dpi : int, optional
        Resolution (at least 10).
    figsize : (float, float), optional
        Inches.

    Returns
    -------
    matplotlib.animation.FuncAnimation
        With ``top_times`` (s) and ``top_angles`` (rad) of its frames.

    Examples
    --------
    >>> anim = heavy_top_funcanimation(1.0, 0.5, 1.0, 0.5, 0.0, 10.0, 0.0, 2.0, frames=3, dpi=20)
    >>> anim.top_times
    array([0., 1., 2.])
    """
    from matplotlib.animation import FuncAnimation
    from matplotlib.figure import Figure

    args = check_top_arguments(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0)
    duration = positive_number("duration", duration)
    frames = count("frames", frames, 2)
    fps = count("fps", fps, 1)
    size = figsize
    t = np.linspace(0.0, duration, frames)
    trace_t = np.union1d(t, np.linspace(0.0, duration, max(400, 8 * frames)))
    solve_heavy_top(*args, [0.0, duration])  # refuses motions through the poles
    angles = solve(*args, trace_t, False)
    index = np.searchsorted(trace_t, t)
    rotation = Rotation.from_euler("ZXZ", angles)
    axis = rotation.apply([0.0, 0.0, 1.0])
    ring = np.linspace(0.0, 2.0 * np.pi, 25)
    disc = np.column_stack([0.3 * np.cos(ring), 0.3 * np.sin(ring), 0.7 + 0.0 * ring])

    fig = Figure(figsize=size, dpi=dpi)
    ax = fig.add_axes((0.0, 0.0, 1.0, 0.92), projection="3d")
    ax.set_proj_type("ortho")
    ax.view_init(elev=18.0, azim=-60.0)
    for setter in (ax.set_xlim, ax.set_ylim):
        setter(-0.95, 0.95)
    ax.set_zlim(-0.1, 1.05)
    ax.set_box_aspect((1, 1, 0.6), zoom=1.4)
    ax.set_axis_off()
    ax.plot([-0.6, 0.6], [0, 0], [0, 0], color="#BBBBBB", lw=0.8)
    ax.plot([0, 0], [-0.6, 0.6], [0, 0], color="#BBBBBB", lw=0.8)
    ax.plot([0], [0], [0], "^", color=PALETTE["black"], markersize=6)
    (trace,) = ax.plot([], [], [], color=AXIS_COLORS[3], lw=1.0)
    (stem,) = ax.plot([], [], [], color=PALETTE["black"], lw=2.0)
    (rim,) = ax.plot([], [], [], color=AXIS_COLORS[1], lw=2.0)
    (spoke,) = ax.plot([], [], [], color=AXIS_COLORS[2], lw=2.0)
    title = fig.text(0.5, 0.97, "", ha="center", va="top")

    def draw(i: int):
        row = index[i]
        R = rotation[row]
        tip = axis[row]
        stem.set_data_3d([0.0, tip[0]], [0.0, tip[1]], [0.0, tip[2]])
        placed = R.apply(disc)
        rim.set_data_3d(placed[:, 0], placed[:, 1], placed[:, 2])
        centre, end = R.apply([0.0, 0.0, 0.7]), R.apply([0.3, 0.0, 0.7])
        spoke.set_data_3d([centre[0], end[0]], [centre[1], end[1]], [centre[2], end[2]])
        trace.set_data_3d(axis[: row + 1, 0], axis[: row + 1, 1], axis[: row + 1, 2])
        title.set_text(f"t = {t[i]:4.1f} s   θ = {angles[row, 1]:.2f} rad")
        return stem, rim, spoke, trace, title

    anim = FuncAnimation(fig, draw, frames=frames, interval=1000.0 / fps, blit=False, repeat=True)
    anim.top_times = t
    anim.top_angles = angles[index]
    return anim


def heavy_top_animation(
    I1,
    I3,
    mgl,
    theta0,
    phidot0,
    psidot0,
    thetadot0,
    duration,
    frames=40,
    fps=10,
    dpi=60,
    figsize=(3.6, 3.6),
    alt=None,
):
    """The heavy top on its tip as self-contained HTML (jshtml, JPEG frames), at most 2 MB.

    Parameters
    ----------
    I1, I3, mgl, theta0, phidot0, psidot0, thetadot0, duration, frames, fps, dpi, figsize
        As in :func:`heavy_top_funcanimation`.
    alt : str, optional
        Text alternative; by default a sentence built from the parameters.

    Returns
    -------
    str
        HTML.

    Examples
    --------
    >>> html = heavy_top_animation(1.0, 0.5, 1.0, 0.5, 0.0, 10.0, 0.0, 1.0, frames=2, dpi=20, alt="A top.")
    >>> 'alt="A top."' in html
    True
    """
    alt = text("alt", alt, allow_none=True)
    anim = heavy_top_funcanimation(
        I1, I3, mgl, theta0, phidot0, psidot0, thetadot0, duration, frames, fps, dpi, figsize
    )
    if alt is None:
        alt = (
            f"A symmetric top on a fixed tip, started at theta = {float(theta0):.2f} rad, spinning and "
            f"precessing for {float(duration):.1f} s; the end of its axis traces a green curve."
        )
    return animation_html(anim, alt=alt, fps=fps, frame_format="jpeg")
