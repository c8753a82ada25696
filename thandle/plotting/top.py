"""Figures of the spinning-top chapter: the figure axis on the unit sphere, the effective potential.

Examples
--------
>>> import numpy as np
>>> from thandle.top import solve_heavy_top
>>> angles = solve_heavy_top(1.0, 0.5, 1.0, 0.5, 0.0, 10.0, 0.0, np.linspace(0.0, 3.0, 50))
>>> fig = plot_figure_axis_paths([angles], titles=["wavy"])
>>> type(fig).__name__, len(fig.axes)
('Figure', 1)
"""

from __future__ import annotations

import math

import numpy as np

from .._kernels.top import bounds_u, cubic
from .._validation import real_array, text
from ..top import check_top_arguments
from .style import AXIS_COLORS, PALETTE, new_figure

__all__ = ["figure_axis", "plot_figure_axis_paths", "plot_effective_potential"]


def figure_axis(angles) -> np.ndarray:
    """Space components of the figure axis x3, ``R e3 = (sin th sin ph, -sin th cos ph, cos th)``.

    Parameters
    ----------
    angles : array_like, shape (n, 3) or (n, 2)
        Columns ``phi, theta`` (and ``psi``, unused) in rad, as :func:`thandle.top.solve_heavy_top` returns.

    Returns
    -------
    ndarray, shape (n, 3)
        Unit vectors.

    Examples
    --------
    >>> figure_axis([[0.0, np.pi / 2, 0.0]]).round(12) + 0.0
    array([[ 0., -1.,  0.]])
    """
    array = real_array("angles", angles)
    if array.ndim != 2 or array.shape[1] not in (2, 3, 6):
        raise ValueError(f"angles must have shape (n, 3) (columns phi, theta, psi), got shape {array.shape}")
    return _axis(array)


def _axis(array: np.ndarray) -> np.ndarray:
    phi, theta = array[:, 0], array[:, 1]
    return np.column_stack([np.sin(theta) * np.sin(phi), -np.sin(theta) * np.cos(phi), np.cos(theta)])


def plot_figure_axis_paths(paths, titles=None, figsize=None):
    """The path of the figure axis's tip on the unit sphere, one 3D panel per motion.

    The sphere is drawn as a light wireframe; the two circles of latitude at the
    smallest and largest theta of the path are dashed (the turning circles of the
    nutation); the start is a dot.

    Parameters
    ----------
    paths : list of array_like, each shape (n, 3)
        Euler angles ``phi, theta, psi`` (rad) along each motion.
    titles : list of str, optional
        One title per panel (for example "wavy", "looping", "cusped").
    figsize : (float, float), optional
        Inches; by default 2.6 wide per panel.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = plot_figure_axis_paths([[[0, 0.5, 0], [0.5, 0.6, 1.0]], [[0, 0.5, 0], [1.0, 0.5, 0]]])
    >>> len(fig.axes)
    2
    """
    if isinstance(paths, (str, bytes)) or not hasattr(paths, "__len__") or len(paths) == 0:
        raise TypeError(f"paths must be a non-empty list of (n, 3) arrays of Euler angles, got {paths!r}")
    arrays = []
    for index, path in enumerate(paths):
        array = real_array(f"paths[{index}]", path)
        if array.ndim != 2 or array.shape[1] < 2 or array.shape[0] < 2:
            raise ValueError(f"paths[{index}] must have shape (n, 3) with n >= 2, got shape {array.shape}")
        arrays.append(array)
    if titles is not None:
        if isinstance(titles, str) or not hasattr(titles, "__len__") or len(titles) != len(arrays):
            raise TypeError(f"titles must be a list of {len(arrays)} strings, got {titles!r}")
        titles = [text(f"titles[{i}]", title) for i, title in enumerate(titles)]
    size = (2.6 * len(arrays), 2.8) if figsize is None else figsize
    fig, axes = new_figure(1, len(arrays), figsize=size, projection="3d")
    axes = np.atleast_1d(axes)
    u = np.linspace(0.0, 2.0 * np.pi, 37)
    for index, (ax, array) in enumerate(zip(axes, arrays)):
        tip = _axis(array)
        top = max(0.0, float(np.min(array[:, 1])) - 0.15)
        bottom = min(math.pi, float(np.max(array[:, 1])) + 0.15)
        for th in np.linspace(top, bottom, 5):
            ax.plot(
                np.sin(th) * np.cos(u), np.sin(th) * np.sin(u), np.cos(th) + 0 * u, color="#DDDDDD", lw=0.6
            )
        for ph in np.linspace(0.0, 2.0 * np.pi, 12, endpoint=False):
            th = np.linspace(top, bottom, 20)
            ax.plot(np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th), color="#DDDDDD", lw=0.6)
        for th in (float(np.min(array[:, 1])), float(np.max(array[:, 1]))):
            ax.plot(
                np.sin(th) * np.cos(u),
                np.sin(th) * np.sin(u),
                np.cos(th) + 0 * u,
                color=PALETTE["black"],
                lw=0.8,
                ls="--",
            )
        ax.plot(tip[:, 0], tip[:, 1], tip[:, 2], color=AXIS_COLORS[3], lw=1.4)
        ax.plot([tip[0, 0]], [tip[0, 1]], [tip[0, 2]], "o", color=PALETTE["vermillion"], markersize=4)
        ax.set_box_aspect((1, 1, 0.6))
        ax.view_init(elev=35.0, azim=-60.0)
        ax.set_axis_off()
        if titles is not None:
            ax.set_title(titles[index])
    return fig


def plot_effective_potential(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0=0.0, figsize=(7.5, 3.0)):
    r"""The heavy top's effective potential in theta and its cubic in u = cos(theta).

    Left: :math:`V_\mathrm{eff}(\theta) = \frac{(p_\phi - p_\psi\cos\theta)^2}{2I_1\sin^2\theta}
    + mgl\cos\theta` (the constant :math:`p_\psi^2/2I_3` left out) and the energy
    ``E'`` as a horizontal line; theta moves where ``V_eff <= E'``. Right: the cubic
    ``f(u) = udot^2``, positive between the turning points (marked).

    Parameters
    ----------
    I1, I3, mgl, theta0, phidot0, psidot0, thetadot0
        As in :func:`thandle.top.nutation_bounds`.
    figsize : (float, float), optional

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = plot_effective_potential(1.0, 0.5, 1.0, 0.5, 0.0, 10.0)
    >>> [ax.get_xlabel() for ax in fig.axes]
    ['θ (rad)', 'u = cos θ']
    """
    args = check_top_arguments(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0)
    size = figsize
    I1, I3, mgl, theta0, phidot0, psidot0, thetadot0 = args
    c3, c2, c1, c0 = cubic(*args)
    low, high = bounds_u(*args)
    p_psi = I3 * (psidot0 + phidot0 * math.cos(theta0))
    p_phi = I1 * phidot0 * math.sin(theta0) ** 2 + p_psi * math.cos(theta0)
    energy = 0.5 * I1 * (thetadot0**2 + (phidot0 * math.sin(theta0)) ** 2) + mgl * math.cos(theta0)
    theta = np.linspace(0.02, math.pi - 0.02, 600)
    v_eff = (p_phi - p_psi * np.cos(theta)) ** 2 / (2 * I1 * np.sin(theta) ** 2) + mgl * np.cos(theta)
    fig, (left, right) = new_figure(1, 2, figsize=size)
    left.plot(theta, v_eff, color=AXIS_COLORS[1], label="V_eff(θ)")
    left.axhline(energy, color=PALETTE["vermillion"], lw=1.0, label="E′")
    for u in (low, high):
        left.axvline(math.acos(u), color=PALETTE["black"], lw=0.8, ls="--")
    span = max(abs(energy), 1e-12)
    left.set_ylim(min(v_eff.min(), energy) - 0.5 * span, energy + 1.5 * span + 1e-12)
    left.set_xlabel("θ (rad)")
    left.set_ylabel("energy (J)")
    left.legend(fontsize="small")
    u = np.linspace(-1.0, 1.0, 801)
    f = ((c3 * u + c2) * u + c1) * u + c0
    right.plot(u, f, color=AXIS_COLORS[3], label="f(u) = u̇²")
    inside = f[(u >= low) & (u <= high)]
    top = float(inside.max()) if inside.size else 0.0
    if top > 0:  # zoom in on the hump where the motion is
        right.set_ylim(-4.0 * top, 2.0 * top)
    right.axhline(0.0, color=PALETTE["black"], lw=0.6)
    right.plot([low, high], [0.0, 0.0], "o", color=PALETTE["vermillion"], label="turning points")
    right.set_xlabel("u = cos θ")
    right.set_ylabel("f(u) (1/s²)")
    right.legend(fontsize="small")
    return fig
