"""Figures of the flip: exact against numerical omega(t), and the time between flips.

Examples
--------
>>> import numpy as np
>>> t = np.linspace(0.0, 1.0, 5)
>>> fig = plot_exact_vs_numeric(t, np.ones((5, 3)), np.ones((5, 3)) + 1e-9)
>>> [ax.get_ylabel() for ax in fig.axes]
['$\\\\omega_k$ (rad/s)', '|exact - numeric| (rad/s)']
"""

from __future__ import annotations

import numpy as np

from .._validation import real_array, real_number
from .style import AXIS_COLORS, PALETTE, new_figure

__all__ = ["plot_exact_vs_numeric", "plot_flip_scaling"]


def plot_exact_vs_numeric(t, exact, numeric, title=None):
    """Body-frame omega(t): the exact solution as lines, the numerical one as dots, and their difference.

    Parameters
    ----------
    t : array_like, shape (n,)
        Times (s).
    exact, numeric : array_like, shape (n, 3)
        Angular velocity (rad/s) from the elliptic solution and from an integrator.
    title : str, optional
        Title of the upper panel.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels sharing the time axis: the components, and
        ``|exact - numeric|`` per component on a logarithmic scale.

    Examples
    --------
    >>> t = np.linspace(0.0, 1.0, 5)
    >>> fig = plot_exact_vs_numeric(t, np.zeros((5, 3)), np.zeros((5, 3)), title="rest")
    >>> fig.axes[1].get_yscale(), fig.axes[1].get_xlabel()
    ('log', 't (s)')
    """
    t = real_array("t", t, shape=(None,))
    exact = real_array("exact", exact, shape=(t.size, 3))
    numeric = real_array("numeric", numeric, shape=(t.size, 3))
    fig, (top, bottom) = new_figure(2, 1, figsize=(6.4, 5.0))
    step = max(1, t.size // 60)
    difference = np.abs(exact - numeric)
    floor = np.finfo(float).eps * max(1.0, float(np.max(np.abs(exact))))
    for k in (1, 2, 3):
        colour = AXIS_COLORS[k]
        top.plot(t, exact[:, k - 1], color=colour, lw=1.4, label=rf"$\omega_{k}$ exact")
        top.plot(
            t[::step],
            numeric[::step, k - 1],
            "o",
            color=colour,
            markersize=3.5,
            markerfacecolor="none",
            label=rf"$\omega_{k}$ numeric",
        )
        bottom.semilogy(
            t, np.maximum(difference[:, k - 1], floor), color=colour, lw=1.0, label=rf"$\omega_{k}$"
        )
    top.axhline(0.0, color=PALETTE["black"], lw=0.5)
    top.set_ylabel(r"$\omega_k$ (rad/s)")
    top.legend(loc="lower left", ncols=3, fontsize="x-small")
    if title:
        top.set_title(title)
    bottom.set_xlabel("t (s)")
    bottom.set_ylabel("|exact - numeric| (rad/s)")
    bottom.legend(loc="upper left", ncols=3, fontsize="x-small")
    bottom.sharex(top)
    return fig


def plot_flip_scaling(I, epsilon, spins, spin=1.0, spin_epsilons=(1e-2, 1e-4, 1e-6)):
    r"""How the time between flips depends on the perturbation and on the spin rate.

    Left: for the spin :math:`\Omega(\mathbf e_q + \varepsilon\mathbf e_j)` of
    :func:`thandle.flip.perturbed_spin`, the exact flip interval
    (:func:`thandle.flip.flip_interval`) and the time of the first flip
    (:func:`thandle.flip.flip_times`) against :math:`\ln(1/\varepsilon)`, with the
    straight lines :math:`(2/\lambda)\ln(C/\varepsilon)` and
    :math:`(1/\lambda)\ln(C/\varepsilon)` of :func:`thandle.flip.flip_interval_estimate`.
    Right: the flip interval against :math:`\Omega` on logarithmic axes, for a few
    values of :math:`\varepsilon`; every curve has slope -1 (:math:`T \propto 1/\Omega`).

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), three different values.
    epsilon : array_like, shape (n,)
        Perturbations for the left panel, each in (0, 1).
    spins : array_like, shape (m,)
        Spin rates for the right panel (rad/s), positive.
    spin : float, optional
        Spin rate of the left panel (rad/s), positive.
    spin_epsilons : array_like, shape (k,), optional
        The perturbations of the right panel's curves, each in (0, 1).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = plot_flip_scaling([1.0, 2.0, 3.0], [1e-2, 1e-3], [1.0, 2.0], spin_epsilons=[1e-2])
    >>> fig.axes[0].get_xlabel(), fig.axes[1].get_xscale()
    ('$\\ln(1/\\varepsilon)$', 'log')
    """
    from .._kernels.flip import flip_interval, flip_interval_estimate, flip_times, perturbed_spin
    from .._kernels.stability import axis_stability
    from .._moments import EQUAL_MOMENTS_RTOL
    from ..flip import check_distinct_moments, check_toward

    moments, middle = check_distinct_moments(I)
    eps = real_array("epsilon", epsilon, shape=(None,))
    rates = real_array("spins", spins, shape=(None,))
    spin = real_number("spin", spin)
    curves = real_array("spin_epsilons", spin_epsilons, shape=(None,))
    for name, values in (("epsilon", eps), ("spin_epsilons", curves)):
        if values.size == 0 or np.any(values <= 0) or np.any(values >= 1):
            raise ValueError(f"{name} must be a non-empty array of numbers in (0, 1), got {values!r}")
    if rates.size == 0 or np.any(rates <= 0):
        raise ValueError(f"spins must be a non-empty array of positive spin rates, got {spins!r}")
    if spin <= 0:
        raise ValueError(f"spin must be a positive spin rate, got {spin!r}")

    # checked once above; the kernels of thandle.flip do the work (q, j: 1-based axes)
    q = middle + 1
    j = check_toward(moments, q, None)
    starts = [perturbed_spin(q, j, spin, e) for e in eps]
    intervals = np.array([flip_interval(moments, w0) for w0 in starts])
    firsts = np.array([flip_times(moments, middle, w0, 2 * T)[0] for w0, T in zip(starts, intervals)])
    fine = np.geomspace(eps.min(), eps.max(), 50)
    estimate = np.array([flip_interval_estimate(moments, q, j, spin, e) for e in fine])
    _, rate, _ = axis_stability(moments, q, spin, EQUAL_MOMENTS_RTOL)

    fig, (left, right) = new_figure(1, 2, figsize=(7.2, 3.4))
    x = np.log(1.0 / eps)
    left.plot(x, intervals, "o", color=AXIS_COLORS[2], label="between flips (exact)")
    left.plot(
        np.log(1.0 / fine), estimate, color=AXIS_COLORS[2], lw=1.0, label=r"$(2/\lambda)\ln(C/\varepsilon)$"
    )
    left.plot(x, firsts, "s", color=AXIS_COLORS[1], markersize=4, label="first flip (exact)")
    left.plot(
        np.log(1.0 / fine),
        0.5 * estimate,
        color=AXIS_COLORS[1],
        lw=1.0,
        ls="--",
        label=r"$(1/\lambda)\ln(C/\varepsilon)$",
    )
    left.set_xlabel(r"$\ln(1/\varepsilon)$")
    left.set_ylabel("time (s)")
    left.set_title(rf"$\Omega$ = {spin:g} rad/s, $\lambda$ = {rate:.3f} 1/s", fontsize="small")
    left.legend(fontsize="x-small", loc="upper left")

    styles = ("-", "--", ":", "-.")
    for index, e in enumerate(curves):
        T = np.array([flip_interval(moments, perturbed_spin(q, j, w, e)) for w in rates])
        right.loglog(
            rates,
            T,
            styles[index % len(styles)],
            color=PALETTE["black"],
            marker="o",
            markersize=3,
            label=rf"$\varepsilon$ = {e:g}",
        )
    right.set_xlabel(r"spin rate $\Omega$ (rad/s)")
    right.set_ylabel("time between flips (s)")
    right.legend(fontsize="x-small")
    return fig
