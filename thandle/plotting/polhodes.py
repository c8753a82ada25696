"""Figures of the torque-free rigid body: J and omega, polhodes, the flip, drift of the invariants.

Each function builds one :class:`matplotlib.figure.Figure` with
:func:`thandle.plotting.style.new_figure` and returns it.

Examples
--------
>>> fig = plot_polhodes([62.98, 49.37, 24.61], T=1.0, per_regime=2, n=50)
>>> type(fig).__name__
'Figure'
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from .._kernels.polhode import ellipsoid_mesh, encircled_axis
from .._validation import positive_number, principal_moments_array, real_array
from ..polhode import (
    energy_ellipsoid_surface,
    fixed_points,
    polhode,
    polhode_family,
    separatrices,
)
from ..stability import classify_axes
from ._marks import draw_separatrices, mark_axis_points
from .style import AXIS_COLORS, PALETTE, new_figure

__all__ = [
    "plot_polhodes",
    "plot_sphere_meets_ellipsoid",
    "plot_omega_components",
    "plot_invariant_drift",
    "plot_momentum_and_velocity",
    "plot_perturbation_growth",
]

_UNITS_J = r"(kg m$^2$/s)"


def _label_J(ax) -> None:
    ax.set_xlabel(rf"$J_1$ {_UNITS_J}")
    ax.set_ylabel(rf"$J_2$ {_UNITS_J}")
    ax.set_zlabel(rf"$J_3$ {_UNITS_J}")
    ax.set_box_aspect((1, 1, 1))


def _equal_limits(ax, radius: float) -> None:
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-radius, radius)


def _draw_fixed_points(ax, I, T) -> None:
    points = fixed_points(I, T)
    for status in classify_axes(I):
        k = status.axis
        marker = {"stable": "o", "unstable": "X", "degenerate": "s"}[status.kind]
        mark_axis_points(ax, points[k - 1], k, marker, f"axis {k}: {status.kind}")


def plot_polhodes(I, T, per_regime: int = 4, n: int = 200, elev: float = 22.0, azim: float = 35.0):
    """The energy ellipsoid with polhodes, separatrices and fixed points (like the source's Fig. 3.2).

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (any order), kg m^2.
    T : float
        Kinetic energy, J.
    per_regime : int, optional
        Polhodes on each side of the separatrix.
    n : int, optional
        Points per curve.
    elev, azim : float, optional
        Viewing angles, degrees.

    Returns
    -------
    matplotlib.figure.Figure
        Polhodes are coloured by the axis they encircle; the separatrices are
        black; stable fixed points are circles, unstable ones crosses.
    """
    moments, energy = principal_moments_array("I", I), positive_number("T", T)
    J_values, curves = polhode_family(moments, energy, per_regime, n)
    seps = separatrices(moments, energy, n)
    fig, ax = new_figure(figsize=(6.4, 6.0), projection="3d")
    X, Y, Z = energy_ellipsoid_surface(moments, energy, 40)
    ax.plot_surface(X, Y, Z, color=PALETTE["sky"], alpha=0.12, linewidth=0, shade=False)
    for value, pair in zip(J_values, curves):
        colour = AXIS_COLORS[encircled_axis(moments, energy, value)]  # J of the family: in range
        for branch in pair:
            ax.plot(*branch.T, color=colour, linewidth=1.4)
    draw_separatrices(ax, seps, "separatrix $J^2 = 2TI_\\mathrm{mid}$")
    _draw_fixed_points(ax, moments, energy)
    _equal_limits(ax, float(max(np.abs(X).max(), np.abs(Y).max(), np.abs(Z).max())) * 1.05)
    _label_J(ax)
    ax.view_init(elev=elev, azim=azim)
    ax.legend(loc="upper left", fontsize="small")
    ax.set_title(f"Polhodes on the energy ellipsoid, T = {T:g} J")
    return fig


def plot_sphere_meets_ellipsoid(I, T, J, n: int = 200, elev: float = 22.0, azim: float = 35.0):
    """The momentum sphere ``|J| = J`` cutting the energy ellipsoid (like the source's Fig. 3.1).

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (any order), kg m^2.
    T : float
        Kinetic energy, J.
    J : float
        Radius of the momentum sphere, kg m^2/s, within :func:`thandle.polhode.momentum_bounds`
        and off the separatrix.
    n : int, optional
        Points per curve.
    elev, azim : float, optional
        Viewing angles, degrees.

    Returns
    -------
    matplotlib.figure.Figure
    """
    curves = polhode(I, T, J, n)
    J = positive_number("J", J)
    fig, ax = new_figure(figsize=(6.4, 6.0), projection="3d")
    X, Y, Z = energy_ellipsoid_surface(I, T, 40)
    ax.plot_surface(X, Y, Z, color=PALETTE["sky"], alpha=0.18, linewidth=0, shade=False)
    ax.plot_wireframe(
        *ellipsoid_mesh((J, J, J), 30, 30),
        color=PALETTE["orange"],
        linewidth=0.4,
        alpha=0.6,
    )
    for index, branch in enumerate(curves):
        ax.plot(
            *branch.T,
            color=PALETTE["vermillion"],
            linewidth=2.5,
            label="intersection (polhode)" if index == 0 else None,
        )
    ax.plot([], [], color=PALETTE["sky"], label="energy ellipsoid")
    ax.plot([], [], color=PALETTE["orange"], label=f"momentum sphere |J| = {J:.3g}")
    _equal_limits(ax, float(max(np.abs(X).max(), np.abs(Y).max(), np.abs(Z).max())) * 1.05)
    _label_J(ax)
    ax.view_init(elev=elev, azim=azim)
    ax.legend(loc="upper left", fontsize="small")
    return fig


def plot_omega_components(t, omega, title: str | None = None):
    """The body-frame components of omega against time.

    Parameters
    ----------
    t : array_like, shape (n,)
        Times, s.
    omega : array_like, shape (n, 3)
        Angular velocity in the body frame, rad/s.
    title : str, optional
        Axes title.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> t = np.linspace(0, 1, 5)
    >>> fig = plot_omega_components(t, np.ones((5, 3)))
    >>> fig.axes[0].get_xlabel()
    't (s)'
    """
    t = real_array("t", t, shape=(None,))
    omega = real_array("omega", omega, shape=(len(t), 3))
    fig, ax = new_figure(figsize=(6.4, 3.4))
    for k in (1, 2, 3):
        ax.plot(t, omega[:, k - 1], color=AXIS_COLORS[k], label=rf"$\omega_{k}$")
    ax.axhline(0.0, color=PALETTE["black"], linewidth=0.5)
    ax.set_xlabel("t (s)")
    ax.set_ylabel(r"$\omega_k$ (rad/s)")
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize="small")
    if title:
        ax.set_title(title)
    return fig


def plot_invariant_drift(t, drifts):
    """Relative errors of energy and ``|J|`` against time, one line per method, log scale.

    Parameters
    ----------
    t : array_like, shape (n,)
        Times, s.
    drifts : mapping of str to (array_like, array_like)
        For each method, the relative energy error and the relative ``|J|`` error
        at the times ``t`` (dimensionless). Their absolute values are drawn,
        floored at 1e-17 so that exact zeros still show on the log scale.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> t = np.linspace(0, 1, 3)
    >>> fig = plot_invariant_drift(t, {"a": (1e-9 * t, 1e-12 * t)})
    >>> len(fig.axes)
    2
    """
    t = real_array("t", t, shape=(None,))
    if not isinstance(drifts, Mapping) or not drifts:
        raise TypeError(
            f"drifts must be a non-empty mapping of label to (energy error, |J| error), got {drifts!r}"
        )
    colours = [PALETTE[c] for c in ("vermillion", "blue", "green", "orange", "purple", "sky", "black")]
    fig, axes = new_figure(1, 2, figsize=(7.6, 3.4))
    for index, (label, pair) in enumerate(drifts.items()):
        if not isinstance(pair, (tuple, list)) or len(pair) != 2:
            raise ValueError(f"drifts[{label!r}] must be a pair (energy error, |J| error), got {pair!r}")
        for ax, series, name in zip(axes, pair, ("energy", "|J|")):
            values = real_array(f"drifts[{label!r}] {name} error", series, shape=(len(t),))
            ax.semilogy(
                t, np.maximum(np.abs(values), 1e-17), color=colours[index % len(colours)], label=label
            )
    axes[0].set_ylabel(r"$|T(t) - T(0)|\,/\,T(0)$")
    axes[1].set_ylabel(r"$||J(t)| - |J(0)||\,/\,|J(0)|$")
    for ax in axes:
        ax.set_xlabel("t (s)")
    axes[0].legend(fontsize="small")
    return fig


def plot_momentum_and_velocity(inertia, omega):
    """omega, J = I omega and the principal axes of a symmetric inertia tensor, in 3D.

    Parameters
    ----------
    inertia : array_like, shape (3, 3)
        Symmetric positive-definite inertia tensor, kg m^2, in any frame.
    omega : array_like, shape (3,)
        Angular velocity in that frame, rad/s; nonzero.

    Returns
    -------
    matplotlib.figure.Figure
        Arrows for omega and J (each scaled to unit length, since their units
        differ) and the three principal axes as lines in the axis colours
        (sorted by moment, largest first).

    Examples
    --------
    >>> fig = plot_momentum_and_velocity(np.diag([3.0, 2.0, 1.0]), [1.0, 1.0, 1.0])
    >>> type(fig).__name__
    'Figure'
    """
    inertia = real_array("inertia", inertia, shape=(3, 3))
    omega = real_array("omega", omega, shape=(3,))
    if not np.allclose(inertia, inertia.T, rtol=1e-10, atol=1e-12 * np.abs(inertia).max()):
        raise ValueError(f"inertia must be symmetric, got {inertia!r}")
    moments, axes_ = np.linalg.eigh(inertia)
    if not np.all(moments > 0):
        raise ValueError(f"inertia must be positive definite, got {inertia!r}")
    if not np.any(omega):
        raise ValueError(f"omega must be nonzero, got {omega!r}")
    J = inertia @ omega
    fig, ax = new_figure(figsize=(6.0, 5.6), projection="3d")
    for rank, column in enumerate(axes_.T[::-1]):
        ends = np.array([-column, column]) * 1.2
        ax.plot(
            *ends.T,
            color=AXIS_COLORS[rank + 1],
            linewidth=1.2,
            linestyle="--",
            label=f"principal axis, I = {moments[2 - rank]:.3g}",
        )
    for vector, colour, label in (
        (omega, PALETTE["black"], r"$\omega$ (direction)"),
        (J, PALETTE["vermillion"], r"$J = \mathbf{I}\omega$ (direction)"),
    ):
        unit = vector / np.linalg.norm(vector)
        ax.quiver(0, 0, 0, *unit, color=colour, linewidth=2.4, arrow_length_ratio=0.12, label=label)
    angle = np.degrees(np.arccos(np.clip(J @ omega / np.linalg.norm(J) / np.linalg.norm(omega), -1, 1)))
    _equal_limits(ax, 1.2)
    ax.set_xlabel("x (unit)")
    ax.set_ylabel("y (unit)")
    ax.set_zlabel("z (unit)")
    ax.set_box_aspect((1, 1, 1))
    ax.set_title(f"angle between $\\omega$ and $J$: {angle:.1f}°")
    ax.legend(loc="upper left", fontsize="small")
    return fig


def plot_perturbation_growth(t, x, rate, fitted_rate, lower, upper):
    """A perturbation ``|x(t)|`` on a log scale, with the linear-theory and fitted exponentials.

    Parameters
    ----------
    t : array_like, shape (n,)
        Times, s.
    x : array_like, shape (n,)
        The perturbation, for example omega_1(t) in rad/s.
    rate : float
        Growth rate predicted by the linearization, 1/s.
    fitted_rate : float
        Growth rate fitted to the simulation, 1/s.
    lower, upper : float
        The window on ``|x|`` used for the fit (shaded), same units as x.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> t = np.linspace(0, 5, 51)
    >>> fig = plot_perturbation_growth(t, 1e-6 * np.exp(t), 1.0, 1.0, 1e-5, 1e-3)
    >>> fig.axes[0].get_yscale()
    'log'
    """
    t = real_array("t", t, shape=(None,))
    x = real_array("x", x, shape=(len(t),))
    rate = positive_number("rate", rate)
    fitted_rate = positive_number("fitted_rate", fitted_rate)
    lower = positive_number("lower", lower)
    upper = positive_number("upper", upper)
    if not lower < upper:
        raise ValueError(f"upper must exceed lower = {lower!r}, got {upper!r}")
    size = np.maximum(np.abs(x), 1e-300)
    inside = (size >= lower) & (size <= upper)
    anchor = int(np.argmax(inside)) if inside.any() else 0
    fig, ax = new_figure(figsize=(6.4, 3.6))
    ax.axhspan(lower, upper, color=PALETTE["sky"], alpha=0.2, label="fit window")
    ax.semilogy(t, size, color=PALETTE["black"], linewidth=1.6, label="simulation")
    for value, colour, style, label in (
        (rate, PALETTE["vermillion"], "--", "linear theory"),
        (fitted_rate, PALETTE["blue"], ":", "fit"),
    ):
        ax.semilogy(
            t,
            size[anchor] * np.exp(value * (t - t[anchor])),
            color=colour,
            linestyle=style,
            label=f"{label}: rate {value:.4f} 1/s",
        )
    ax.set_ylim(size.min() * 0.5, size.max() * 3)
    ax.set_xlabel("t (s)")
    ax.set_ylabel(r"$|\omega_i|$ (rad/s)")
    ax.legend(fontsize="small", loc="lower right")
    return fig
