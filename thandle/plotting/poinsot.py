r"""Figures of the motion in space.

T on the momentum sphere, the herpolhode, the twist, Poinsot's rolling ellipsoid.

Examples
--------
>>> fig = plot_energy_on_sphere([62.98, 49.37, 24.61], levels=3, n=40)
>>> type(fig).__name__
'Figure'
"""

from __future__ import annotations

import math

import numpy as np

from .._kernels.poinsot import herpolhode, rotations, space_frame
from .._kernels.polhode import ellipsoid_mesh, polhode
from .._validation import (
    count,
    positive_number,
    principal_moments_array,
    real_array,
    text,
)
from ..poinsot import check_free_motion
from ..polhode import separatrices
from ..stability import classify_axes
from ._frames import FrameCanvas
from ._marks import draw_separatrices, mark_axis_points
from .animation import animation_html
from .style import AXIS_COLORS, PALETTE, new_figure

__all__ = [
    "plot_energy_on_sphere",
    "plot_herpolhode",
    "plot_twist",
    "rolling_funcanimation",
    "rolling_animation",
]


def plot_energy_on_sphere(I, J=1.0, levels=7, n=200, elev=22.0, azim=35.0):
    r"""The kinetic energy :math:`T = \sum_k J_k^2/(2I_k)` on the momentum sphere :math:`|\mathbf J| = J`.

    The sphere is coloured by T; its level curves are the polhodes (solid, coloured by
    the axis they encircle), the level :math:`T = J^2/(2I_\mathrm{mid})` is the pair of
    separatrices (dashed black). T has its maximum at :math:`\pm J\mathbf e_\mathrm{min}`,
    its minimum at :math:`\pm J\mathbf e_\mathrm{max}` (circles: stable) and saddles at
    :math:`\pm J\mathbf e_\mathrm{mid}` (crosses: unstable).

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order, distinct.
    J : float, optional
        Radius of the sphere, :math:`|\mathbf J|` (kg m^2/s).
    levels : int, optional
        Level curves on each side of the separatrix.
    n : int, optional
        Points per level curve.
    elev, azim : float, optional
        Viewing angles (degrees).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = plot_energy_on_sphere([1.0, 2.0, 3.0], J=2.0, levels=2, n=30)
    >>> len(fig.axes)   # the sphere and its colour bar
    2
    """
    from matplotlib import cm
    from matplotlib.colors import Normalize

    moments = principal_moments_array("I", I)
    if len(set(moments.tolist())) < 3:
        raise ValueError(f"I must hold three distinct moments (a middle axis and its separatrix), got {I!r}")
    J = positive_number("J", J)
    levels = count("levels", levels)
    n = count("n", n, 8)
    order = np.argsort(moments)
    T_low, T_mid, T_high = (J**2 / (2 * moments[k]) for k in order[::-1])
    fig, ax = new_figure(figsize=(6.4, 5.6), projection="3d")
    X, Y, Z = ellipsoid_mesh((J, J, J), 37, 73)
    energy = 0.5 * (X**2 / moments[0] + Y**2 / moments[1] + Z**2 / moments[2])
    norm = Normalize(T_low, T_high)
    ax.plot_surface(
        X,
        Y,
        Z,
        facecolors=cm.viridis(norm(energy)),
        alpha=0.55,
        linewidth=0,
        shade=False,
        rstride=1,
        cstride=1,
    )
    fractions = (np.arange(1, levels + 1) - 0.5) / levels
    for T in np.concatenate([T_low + fractions * (T_mid - T_low), T_mid + fractions * (T_high - T_mid)]):
        J_T = J  # the level curve T on the sphere |J| = J is the polhode (T, J)
        curves = polhode(moments, T, J_T, n)  # checked: T strictly inside the range of J
        encircled = order[2] if J**2 > 2 * T * moments[order[1]] else order[0]
        for branch in curves:
            ax.plot(*branch.T, color=AXIS_COLORS[int(encircled) + 1], linewidth=1.3)
    draw_separatrices(ax, separatrices(moments, T_mid, n), r"separatrix $T = J^2/2I_\mathrm{mid}$")
    for status in classify_axes(moments):
        k = status.axis
        marker = {"stable": "o", "unstable": "X", "degenerate": "s"}[status.kind]
        point = J * np.eye(3)[k - 1]
        mark_axis_points(ax, np.stack([point, -point]), k, marker, f"axis {k}: {status.kind}")
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-1.05 * J, 1.05 * J)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel(r"$J_1$ (kg m$^2$/s)")
    ax.set_ylabel(r"$J_2$ (kg m$^2$/s)")
    ax.set_zlabel(r"$J_3$ (kg m$^2$/s)")
    ax.view_init(elev=elev, azim=azim)
    ax.legend(loc="upper left", fontsize="small")
    bar = fig.colorbar(cm.ScalarMappable(norm=norm, cmap="viridis"), ax=ax, shrink=0.6, pad=0.08)
    bar.set_label("kinetic energy T (J)")
    ax.set_title(f"T on the momentum sphere |J| = {J:g} kg m$^2$/s")
    return fig


def plot_herpolhode(I, omega0, duration, n=3000, figsize=(5.2, 5.0)):
    r"""The herpolhode on the invariable plane, with the annulus it stays in.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s); not a steady spin, not on a separatrix.
    duration : float
        Time traced (s), positive.
    n : int, optional
        Points on the curve.
    figsize : (float, float), optional

    Returns
    -------
    matplotlib.figure.Figure
        The curve (vermillion), its start (dot), the foot of J (black cross) and the
        two circles bounding it (dashed), in the in-plane axes of
        :func:`thandle.poinsot.herpolhode`.

    Examples
    --------
    >>> fig = plot_herpolhode([1.0, 2.0, 3.0], [0.2, 1.0, 0.6], 30.0, n=200)
    >>> fig.axes[0].get_aspect()
    1.0
    """
    free = check_free_motion(I, omega0)
    duration = positive_number("duration", duration)
    n = count("n", n, 2)
    t = np.linspace(0.0, duration, n)
    points = herpolhode(free, t)
    period = free.period
    radius = np.hypot(points[:, 0], points[:, 1])
    one_period = np.hypot(*herpolhode(free, np.linspace(0.0, period, 2001)).T)
    fig, ax = new_figure(figsize=figsize)
    angle = np.linspace(0.0, 2 * np.pi, 400)
    for index, r in enumerate((one_period.min(), one_period.max())):
        ax.plot(
            r * np.cos(angle),
            r * np.sin(angle),
            color=PALETTE["black"],
            lw=0.8,
            ls="--",
            label="bounds of the annulus" if index == 0 else None,
        )
    ax.plot(points[:, 0], points[:, 1], color=PALETTE["vermillion"], lw=1.1, label="herpolhode")
    ax.plot(points[0, 0], points[0, 1], "o", color=PALETTE["vermillion"], label="t = 0")
    ax.plot(0.0, 0.0, "x", color=PALETTE["black"], markersize=8, label="foot of J")
    ax.set_aspect("equal")
    limit = 1.15 * float(max(radius.max(), one_period.max()))
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
    ax.set_xlabel(r"$X$ on the invariable plane (rad/s)")
    ax.set_ylabel(r"$Y$ (rad/s)")
    ax.legend(loc="upper right", fontsize="small")
    ax.set_title(f"{duration / period:.1f} polhode periods")
    return fig


def plot_twist(t, psi, tips, measured, predicted, figsize=(9.0, 3.6)):
    r"""The twist about the handle: the angle psi(t), and pi minus the twist against the tip.

    Parameters
    ----------
    t, psi : array_like, shape (n,)
        Times (s) and the body's angle about its handle (rad, unwrapped) for one motion.
    tips : array_like, shape (k,)
        Sizes of the initial tip (rad/s), positive.
    measured, predicted : array_like, shape (k,)
        Twist per flip (rad) measured from the integrated orientation, and from
        :func:`thandle.poinsot.twist_angle`.
    figsize : (float, float), optional

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = plot_twist([0.0, 1.0], [0.0, 3.0], [0.1, 0.01], [2.9, 3.12], [2.9, 3.12])
    >>> len(fig.axes)
    2
    """
    t = real_array("t", t, shape=(None,))
    psi = real_array("psi", psi, shape=(t.size,))
    tips = real_array("tips", tips, shape=(None,))
    if np.any(tips <= 0):
        raise ValueError(f"tips must be positive, got {tips!r}")
    measured = real_array("measured", measured, shape=(tips.size,))
    predicted = real_array("predicted", predicted, shape=(tips.size,))
    fig, (left, right) = new_figure(1, 2, figsize=figsize)
    left.plot(t, psi / math.pi, color=PALETTE["green"], lw=1.4)
    left.set_xlabel("t (s)")
    left.set_ylabel(r"angle about the handle $\psi/\pi$")
    left.grid(True, alpha=0.3)
    left.set_title("steps of about one half-turn per flip")
    right.loglog(
        tips, np.abs(math.pi - predicted), color=PALETTE["blue"], lw=1.2, label="twist_angle (closed form)"
    )
    right.loglog(
        tips, np.abs(math.pi - measured), "o", color=PALETTE["vermillion"], label="measured (integrated)"
    )
    right.set_xlabel("tip (rad/s)")
    right.set_ylabel(r"$\pi - $ twist per flip (rad)")
    right.legend(fontsize="small")
    right.set_title("the twist tends to a half-turn")
    return fig


# --------------------------------------------------------------------------------------
# Poinsot's construction, animated


def rolling_funcanimation(
    I, omega0, duration, frames=36, fps=8, dpi=60, figsize=(4.8, 4.2), elev=18.0, azim=-60.0
):
    r"""The energy ellipsoid rolling on the invariable plane, as a FuncAnimation.

    In a space frame with :math:`\mathbf J` up (black arrow), the ellipsoid
    :math:`\boldsymbol\omega\cdot\mathbf I\boldsymbol\omega = 2T` (grey wireframe) turns with
    the body and touches the invariable plane (pale square, at height :math:`2T/|\mathbf J|`)
    at the tip of :math:`\boldsymbol\omega` (black dot). The polhode (blue, fixed on the
    ellipsoid) is the contact's path on the body, the herpolhode (vermillion, growing
    on the plane) its path in space.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s); not a steady spin, not on a separatrix.
    duration : float
        Simulated time (s), positive.
    frames : int, optional
        Number of frames, at least 2.
    fps, dpi : int, optional
        Playback frames per second, resolution.
    figsize : (float, float), optional
    elev, azim : float, optional
        Viewing angles (degrees).

    Returns
    -------
    matplotlib.animation.FuncAnimation
        Its figure is a plain :class:`matplotlib.figure.Figure`, on an Agg canvas that draws
        when a frame is saved (``draw_idle`` draws nothing).

    Examples
    --------
    >>> anim = rolling_funcanimation([1.0, 2.0, 3.0], [0.2, 1.0, 0.6], 5.0, frames=2, dpi=20)
    >>> anim.rolling_times
    array([0., 5.])
    """
    from matplotlib.animation import FuncAnimation
    from matplotlib.figure import Figure
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    free = check_free_motion(I, omega0)
    duration = positive_number("duration", duration)
    frames = count("frames", frames, 2)
    fps = count("fps", fps, 1)

    t = np.linspace(0.0, duration, frames)
    fine = np.union1d(t, np.linspace(0.0, duration, max(600, 10 * frames)))
    rotation, _, omega = rotations(free, fine)
    display = space_frame(free)  # space -> display (X, Y, J-hat)
    matrices = display @ rotation.as_matrix()  # body -> display, one per time
    tip = np.einsum("nij,nj->ni", matrices, omega)  # omega in the display frame
    index = np.searchsorted(fine, t)
    height = 2 * free.T / free.J
    semi = np.sqrt(2 * free.T / free.moments)
    extent = 1.1 * float(semi.max())
    polhode_body = rotations(free, np.linspace(0.0, free.period, 300))[2]

    fig = Figure(figsize=figsize, dpi=dpi)
    FrameCanvas(fig)  # each frame drawn once, with the text layouts of the last
    ax = fig.add_axes((0.0, 0.0, 1.0, 0.92), projection="3d")
    ax.set_proj_type("ortho")
    ax.view_init(elev=elev, azim=azim)
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-extent, extent)
    ax.set_box_aspect((1, 1, 1), zoom=1.45)
    ax.set_axis_off()
    ax.computed_zorder = False
    square = np.array([[-extent, -extent], [extent, -extent], [extent, extent], [-extent, extent]])
    plane = Poly3DCollection(
        [np.column_stack([square, np.full(4, height)])],
        facecolor=PALETTE["sky"],
        alpha=0.18,
        edgecolor=PALETTE["sky"],
        zorder=0,
    )
    ax.add_collection3d(plane)
    ax.plot([0, 0], [0, 0], [0, extent], color=PALETTE["black"], lw=1.8, zorder=4)
    ax.text(0.05 * extent, 0.0, extent, "J", color=PALETTE["black"], fontweight="bold", zorder=5)
    # the wireframe of the ellipsoid in body coordinates: meridians and parallels
    s = np.linspace(0.0, 2 * np.pi, 49)
    wires = []
    for angle in np.linspace(0.0, np.pi, 7)[:-1]:  # meridians
        wires.append(
            np.column_stack([np.cos(angle) * np.sin(s), np.sin(angle) * np.sin(s), np.cos(s)]) * semi
        )
    for polar in np.linspace(0.0, np.pi, 7)[1:-1]:  # parallels
        wires.append(
            np.column_stack(
                [np.sin(polar) * np.cos(s), np.sin(polar) * np.sin(s), np.full_like(s, np.cos(polar))]
            )
            * semi
        )
    wire_lines = [ax.plot([], [], [], color="#888888", lw=0.6, zorder=1)[0] for _ in wires]
    (pol_line,) = ax.plot([], [], [], color=PALETTE["blue"], lw=1.6, zorder=2, label="polhode (on the body)")
    (her_line,) = ax.plot(
        [], [], [], color=PALETTE["vermillion"], lw=1.6, zorder=3, label="herpolhode (in space)"
    )
    (contact,) = ax.plot([], [], [], "o", color=PALETTE["black"], markersize=4, zorder=6)
    (omega_line,) = ax.plot([], [], [], color=PALETTE["black"], lw=0.9, ls=":", zorder=5)
    ax.legend(loc="lower left", bbox_to_anchor=(0.0, 0.0), fontsize="small", frameon=False)
    title = fig.text(0.5, 0.97, "", ha="center", va="top")

    def draw(i: int):
        row = index[i]
        matrix = matrices[row]
        for line, wire in zip(wire_lines, wires):
            placed = wire @ matrix.T
            line.set_data_3d(placed[:, 0], placed[:, 1], placed[:, 2])
        placed = polhode_body @ matrix.T
        pol_line.set_data_3d(placed[:, 0], placed[:, 1], placed[:, 2])
        trace = tip[: row + 1]
        her_line.set_data_3d(trace[:, 0], trace[:, 1], np.full(row + 1, height))
        contact.set_data_3d([tip[row, 0]], [tip[row, 1]], [tip[row, 2]])
        omega_line.set_data_3d([0.0, tip[row, 0]], [0.0, tip[row, 1]], [0.0, tip[row, 2]])
        title.set_text(f"t = {t[i]:5.1f} s")
        return [*wire_lines, pol_line, her_line, contact, omega_line, title]

    anim = FuncAnimation(fig, draw, frames=frames, interval=1000.0 / fps, blit=False, repeat=True)
    anim.rolling_times = t
    return anim


def rolling_animation(I, omega0, duration, frames=36, fps=8, dpi=60, figsize=(4.8, 4.2), alt=None) -> str:
    """Poinsot's rolling ellipsoid as self-contained offline HTML.

    See :func:`~thandle.plotting.poinsot.rolling_funcanimation`.

    Parameters
    ----------
    I, omega0, duration, frames, fps, dpi, figsize
        As in :func:`rolling_funcanimation`.
    alt : str, optional
        Text alternative for the frame image; a default description otherwise.

    Returns
    -------
    str
        HTML (jshtml player, JPEG frames) at most 2 MB long, from
        :func:`thandle.plotting.animation.animation_html`.

    Examples
    --------
    >>> html = rolling_animation([1.0, 2.0, 3.0], [0.2, 1.0, 0.6], 5.0, frames=2, dpi=20)
    >>> html.count("data:image/jpeg"), "http" in html
    (2, False)
    """

    alt = text("alt", alt, allow_none=True)
    anim = rolling_funcanimation(I, omega0, duration, frames=frames, fps=fps, dpi=dpi, figsize=figsize)
    if alt is None:
        alt = (
            "Animation of Poinsot's construction: the energy ellipsoid of a free body rolls without slipping "
            "on the invariable plane perpendicular to the fixed angular momentum; the contact point traces "
            "the polhode on the ellipsoid and the herpolhode on the plane."
        )
    return animation_html(anim, alt=alt, fps=fps)
