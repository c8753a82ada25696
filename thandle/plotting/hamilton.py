r"""Figures of the Hamiltonian view: phase portraits and relaxation to the major axis.

Each function builds one :class:`matplotlib.figure.Figure` and returns it.

Examples
--------
>>> fig = plot_pendulum_phase_portrait(omega0=1.0, n=60)
>>> fig.axes[0].get_xlabel()
'$\\theta$ (rad)'
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from .._kernels.polhode import ellipsoid_mesh, encircled_axis, polhode
from .._validation import count, positive_number, principal_moments_array, real_array
from ..polhode import separatrices
from ..stability import classify_axes
from ._marks import draw_separatrices, mark_axis_points
from .style import AXIS_COLORS, PALETTE, new_figure

__all__ = ["plot_pendulum_phase_portrait", "plot_momentum_sphere_portrait", "plot_relaxation"]


def plot_pendulum_phase_portrait(omega0: float = 1.0, levels: int = 9, n: int = 400):
    r"""Level curves of the pendulum's Hamiltonian in the phase plane, with the separatrix.

    With the momentum measured in units of :math:`m\ell^2` (so :math:`p = \dot\theta`
    in rad/s), :math:`H/(m\ell^2) = p^2/2 - \omega_0^2\cos\theta`. Curves below the
    separatrix :math:`H = m\ell^2\omega_0^2` are oscillations (closed around
    :math:`\theta = 0`), curves above it rotations; the separatrix joins the saddles
    at :math:`\theta = \pm\pi` (the inverted pendulum).

    Parameters
    ----------
    omega0 : float, optional
        Small-oscillation frequency :math:`\sqrt{g/\ell}`, rad/s; positive.
    levels : int, optional
        Number of level curves on each side of the separatrix.
    n : int, optional
        Grid points along each axis.

    Returns
    -------
    matplotlib.figure.Figure
        Oscillations in blue, rotations in orange, the separatrix black; fixed
        points marked (circle: centre, cross: saddle).

    Examples
    --------
    >>> fig = plot_pendulum_phase_portrait(2.0, levels=3, n=50)
    >>> fig.axes[0].get_ylabel()
    '$p/(m\\ell^2)$ (rad/s)'
    """
    omega0 = positive_number("omega0", omega0)
    levels = count("levels", levels)
    n = count("n", n, minimum=10)
    w2 = omega0**2
    theta = np.linspace(-2 * np.pi, 2 * np.pi, 2 * n)
    p_max = 2.6 * omega0
    p = np.linspace(-p_max, p_max, n)
    TH, P = np.meshgrid(theta, p)
    H = 0.5 * P**2 - w2 * np.cos(TH)
    fig, ax = new_figure(figsize=(7.0, 3.8))
    inside = w2 * np.linspace(-1.0, 1.0, levels + 2)[1:-1]
    outside = w2 * (1.0 + np.linspace(0.0, 0.5 * (p_max / omega0) ** 2 - 1.0, levels + 2)[1:-1])
    ax.contour(TH, P, H, levels=inside, colors=PALETTE["blue"], linewidths=1.0, linestyles="solid")
    ax.contour(TH, P, H, levels=outside, colors=PALETTE["orange"], linewidths=1.0, linestyles="solid")
    # the separatrix in closed form: p = +-2 omega0 cos(theta/2)
    for sign in (1.0, -1.0):
        ax.plot(
            theta,
            sign * 2 * omega0 * np.abs(np.cos(theta / 2)),
            color=PALETTE["black"],
            linewidth=2.0,
            label=r"separatrix $H = m\ell^2\omega_0^2$" if sign > 0 else None,
        )
    ax.plot(
        [-2 * np.pi, 0.0, 2 * np.pi], [0.0, 0.0, 0.0], "o", color=PALETTE["blue"], label="centre (hanging)"
    )
    ax.plot(
        [-np.pi, np.pi], [0.0, 0.0], "X", color=PALETTE["vermillion"], markersize=9, label="saddle (inverted)"
    )
    ax.plot([], [], color=PALETTE["blue"], label="oscillation")
    ax.plot([], [], color=PALETTE["orange"], label="rotation")
    ax.set_xlabel(r"$\theta$ (rad)")
    ax.set_ylabel(r"$p/(m\ell^2)$ (rad/s)")
    ax.set_xticks(np.pi * np.arange(-2, 3), [r"$-2\pi$", r"$-\pi$", "0", r"$\pi$", r"$2\pi$"])
    ax.set_xlim(theta[0], theta[-1])
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize="small")
    return fig


def _sphere(ax, radius: float) -> None:
    ax.plot_surface(
        *ellipsoid_mesh((radius, radius, radius), 25, 37),
        color=PALETTE["sky"],
        alpha=0.12,
        linewidth=0,
        shade=False,
    )
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-radius, radius)
    ax.set_box_aspect((1, 1, 1))


def plot_momentum_sphere_portrait(
    I, J: float = 1.0, per_regime: int = 4, n: int = 200, elev: float = 22.0, azim: float = 35.0
):
    r"""The phase portrait of the free rigid body on the momentum sphere :math:`|\mathbf J| = J`.

    The orbits are the level curves of :math:`H = \sum_k J_k^2/(2I_k)` on the sphere,
    for energies evenly spaced between :math:`J^2/(2I_\mathrm{max})` and
    :math:`J^2/(2I_\mathrm{min})`. The separatrix :math:`H = J^2/(2I_\mathrm{mid})`
    is made of four heteroclinic orbits joining the two saddles
    :math:`\pm J\,\mathbf e_\mathrm{mid}`.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (any order, distinct), kg m^2.
    J : float, optional
        Radius of the sphere, kg m^2/s.
    per_regime : int, optional
        Orbits on each side of the separatrix.
    n : int, optional
        Points per orbit.
    elev, azim : float, optional
        Viewing angles, degrees.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = plot_momentum_sphere_portrait([1.0, 2.0, 3.0], per_regime=1, n=20)
    >>> fig.axes[0].get_zlabel()
    '$J_3$ (kg m$^2$/s)'
    """
    moments = principal_moments_array("I", I)
    J = positive_number("J", J)
    per_regime = count("per_regime", per_regime)
    n = count("n", n, minimum=2)
    small, middle, large = np.sort(moments)
    if middle - small <= 1e-12 * large or large - middle <= 1e-12 * large:
        raise ValueError(f"I must have three distinct moments for a separatrix between saddles, got {I!r}")
    fig, ax = new_figure(figsize=(6.0, 5.6), projection="3d")
    _sphere(ax, J)
    T_low, T_mid, T_high = J**2 / (2 * large), J**2 / (2 * middle), J**2 / (2 * small)
    fractions = np.linspace(0.0, 1.0, per_regime + 2)[1:-1]
    energies = list(T_low + (T_mid - T_low) * fractions) + list(T_mid + (T_high - T_mid) * fractions)
    for T in energies:
        colour = AXIS_COLORS[encircled_axis(moments, T, J)]  # checked: T between the bounds of J
        for branch in polhode(moments, T, J, n):
            ax.plot(*branch.T, color=colour, linewidth=1.3)
    draw_separatrices(ax, separatrices(moments, T_mid, n), "separatrix: heteroclinic orbits", linewidth=1.8)
    for status in classify_axes(moments):
        k = status.axis
        marker = "X" if status.kind == "unstable" else "o"
        points = J * np.array([np.eye(3)[k - 1], -np.eye(3)[k - 1]])
        mark_axis_points(ax, points, k, marker, f"axis {k}: {'saddle' if marker == 'X' else 'centre'}")
    ax.set_xlabel(r"$J_1$ (kg m$^2$/s)")
    ax.set_ylabel(r"$J_2$ (kg m$^2$/s)")
    ax.set_zlabel(r"$J_3$ (kg m$^2$/s)")
    ax.view_init(elev=elev, azim=azim)
    ax.legend(loc="upper left", fontsize="small")
    return fig


def plot_relaxation(I, t, omegas, figsize=(11.0, 3.8), manifolds=None):
    r"""Relaxation to the major axis: tracks of ``J/|J|`` on the sphere, the angle to the axis, and T.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (any order), kg m^2.
    t : array_like, shape (n,)
        Times, s.
    omegas : array_like, shape (m, n, 3)
        Body-frame omega(t) of m motions (for example from :func:`thandle.dissipation.relax`), rad/s.
    figsize : tuple of float, optional
        Width and height, inches.
    manifolds : array_like, shape (k, m, 3), optional
        Curves of body-frame J (kg m^2/s, nonzero) to draw on the sphere as dashed black
        lines, for example the stable curves of the middle axis from
        :func:`thandle.dissipation.middle_axis_stable_manifolds`.

    Returns
    -------
    matplotlib.figure.Figure
        Left: the tracks of :math:`\mathbf J/|\mathbf J|` on the unit sphere (dots at the
        starts; the major axis as a black line; the ``manifolds``, scaled to the unit
        sphere, dashed). Middle: the angle between J and the axis of
        the largest moment, log scale. Right: :math:`2TI_\mathrm{max}/|\mathbf J|^2`, which is 1 only for spin
        about that axis.

    Examples
    --------
    >>> t = np.linspace(0.0, 1.0, 3)
    >>> fig = plot_relaxation([1.0, 2.0, 3.0], t, np.ones((2, 3, 3)))
    >>> len(fig.axes)
    3
    """
    moments = principal_moments_array("I", I)
    t = real_array("t", t, shape=(None,))
    omegas = real_array("omegas", omegas, shape=(None, len(t), 3))
    if omegas.shape[0] == 0:
        raise ValueError("omegas must hold at least one motion, got shape (0, n, 3)")
    if manifolds is not None:
        manifolds = real_array("manifolds", manifolds, shape=(None, None, 3))
        manifold_size = np.linalg.norm(manifolds, axis=-1)
        if np.any(manifold_size == 0):
            raise ValueError("manifolds must not contain a zero J (J/|J| is undefined there)")
        manifolds = manifolds / manifold_size[..., None]
    J = moments * omegas
    size = np.linalg.norm(J, axis=-1)
    if np.any(size == 0):
        raise ValueError("omegas must not contain a zero angular velocity (J/|J| is undefined there)")
    major = int(np.argmax(moments))
    unit = J / size[..., None]
    angle = np.arccos(np.clip(np.abs(unit[..., major]), 0.0, 1.0))
    # arccos loses accuracy near 1: use the other components there
    angle = np.where(
        angle < 1e-3,
        np.arcsin(np.clip(np.linalg.norm(np.delete(unit, major, axis=-1), axis=-1), 0, 1)),
        angle,
    )
    energy_ratio = np.sum(J * omegas, axis=-1) * moments[major] / size**2
    fig = Figure(figsize=figsize, layout="constrained")
    grid = fig.add_gridspec(1, 3, width_ratios=(1.3, 1.0, 1.0))
    ax3 = fig.add_subplot(grid[0, 0], projection="3d")
    ax_angle = fig.add_subplot(grid[0, 1])
    ax_energy = fig.add_subplot(grid[0, 2])
    _sphere(ax3, 1.0)
    colours = [PALETTE[c] for c in ("blue", "vermillion", "green", "orange", "purple", "sky")]
    for index, track in enumerate(unit):
        colour = colours[index % len(colours)]
        ax3.plot(*track.T, color=colour, linewidth=0.9)
        ax3.scatter(*track[0], s=12, color=colour, depthshade=False)
        ax_angle.semilogy(t, np.maximum(angle[index], 1e-16), color=colour, linewidth=0.9)
        ax_energy.plot(t, energy_ratio[index], color=colour, linewidth=0.9)
    axis_line = 1.15 * np.array([-np.eye(3)[major], np.eye(3)[major]])
    ax3.plot(*axis_line.T, color=PALETTE["black"], linewidth=2.0)
    for curve in [] if manifolds is None else manifolds:
        ax3.plot(*curve.T, color=PALETTE["black"], linewidth=1.1, linestyle="--")
    for k, label in enumerate(("$J_1/|J|$", "$J_2/|J|$", "$J_3/|J|$")):
        (ax3.set_xlabel, ax3.set_ylabel, ax3.set_zlabel)[k](label)
    ax3.set_title(f"J/|J| in the body (major axis {major + 1})", fontsize="medium")
    ax_angle.set_xlabel("t (s)")
    ax_angle.set_ylabel("angle of J to the major axis (rad)")
    ax_energy.set_xlabel("t (s)")
    ax_energy.set_ylabel(r"$2TI_\mathrm{max}/|J|^2$")
    ax_energy.axhline(1.0, color=PALETTE["black"], linewidth=0.6)
    return fig
