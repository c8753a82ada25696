"""Figures of the Lagrangian-mechanics chapters: varied paths, actions, convergence, time series.

Each function builds a figure with :func:`thandle.plotting.style.new_figure`
and returns it.

Examples
--------
>>> import numpy as np
>>> t = np.linspace(0.0, 1.0, 11)
>>> fig = plot_time_series(t, {"q": t**2}, ylabel="q (m)")
>>> type(fig).__name__
'Figure'
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from .._validation import positive_array, real_array, real_number
from .style import PALETTE, new_figure

__all__ = ["plot_path_family", "plot_action_curve", "plot_convergence", "plot_time_series", "plot_orbits"]

_CYCLE = [PALETTE[k] for k in ("blue", "vermillion", "green", "orange", "purple", "sky", "black")]
_STYLES = ("-", "--", ":", "-.")


def plot_path_family(t, true_path, family, epsilons, ylabel="q (m)"):
    """A family of paths q* + eps eta with common end points, the true path in bold.

    Like the source's Fig. 2.1.

    Parameters
    ----------
    t : array_like, shape (N,)
        Times (s).
    true_path : array_like, shape (N,)
        q*(t).
    family : array_like, shape (m, N)
        The varied paths.
    epsilons : array_like, shape (m,)
        Their parameters, used in the legend.
    ylabel : str
        Label of the vertical axis, with units.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 1, 5)
    >>> fig = plot_path_family(t, t, [t + 0.1 * np.sin(np.pi * t)], [0.1])
    >>> len(fig.axes[0].lines)   # one varied path, the true path, the end points
    3
    """
    t = real_array("t", t, shape=(None,))
    true_path = real_array("true_path", true_path, shape=(t.size,))
    family = real_array("family", family, shape=(None, t.size))
    epsilons = real_array("epsilons", epsilons, shape=(family.shape[0],))
    fig, ax = new_figure()
    for i, (eps, path) in enumerate(zip(epsilons, family)):
        ax.plot(
            t,
            path,
            color=_CYCLE[(i + 1) % len(_CYCLE)],
            lw=1.2,
            ls="--",
            label=f"$\\varepsilon = {eps:+.2f}$",
        )
    ax.plot(t, true_path, color=PALETTE["black"], lw=2.5, label="true path, $\\varepsilon = 0$")
    ax.plot([t[0], t[-1]], [true_path[0], true_path[-1]], "o", color=PALETTE["black"], ms=7)
    ax.set_xlabel("t (s)")
    ax.set_ylabel(ylabel)
    ax.legend(fontsize="small")
    return fig


def plot_action_curve(epsilons, actions, ylabel="S (J s)", xlabel="$\\varepsilon$"):
    r"""S(eps) against eps along one or several families of varied paths, the true path (eps = 0) marked.

    Parameters
    ----------
    epsilons : array_like, shape (n,)
        Amplitudes of the variation, at least two; the true path is the one nearest 0.
    actions : array_like, shape (n,), or dict of str -> array_like, shape (n,)
        The action along one family, or several families by label (drawn solid,
        dashed, dotted, ... in the book's palette, with a legend).
    ylabel : str, optional
        Label of the vertical axis, with units.
    xlabel : str, optional
        Label of the horizontal axis.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np
    >>> e = np.linspace(-1, 1, 5)
    >>> fig = plot_action_curve(e, e**2)
    >>> fig.axes[0].get_xlabel()
    '$\\varepsilon$'
    >>> fig = plot_action_curve(e, {"lowest mode": -e**2, "second mode": e**2})
    >>> len(fig.axes[0].lines)   # two curves and the true path
    3
    >>> plot_action_curve([0, 1], {"a": [0]})
    Traceback (most recent call last):
    ...
    ValueError: actions['a'] must have shape (2,), got shape (1,): [0]
    """
    epsilons = real_array("epsilons", epsilons, shape=(None,))
    if epsilons.size < 2:
        raise ValueError(f"epsilons must hold at least two amplitudes, got {epsilons!r}")
    if isinstance(actions, Mapping):
        if not actions:
            raise ValueError(f"actions must hold at least one curve, got {actions!r}")
        curves = {}
        for label, values in actions.items():
            curves[label] = real_array(f"actions[{label!r}]", values, shape=(epsilons.size,))
    else:
        curves = {None: real_array("actions", actions, shape=(epsilons.size,))}
    fig, ax = new_figure()
    for i, (label, values) in enumerate(curves.items()):
        ax.plot(
            epsilons, values, color=_CYCLE[i % len(_CYCLE)], lw=2, ls=_STYLES[i % len(_STYLES)], label=label
        )
    zero = np.argmin(np.abs(epsilons))
    first = next(iter(curves.values()))
    ax.plot(
        epsilons[zero],
        first[zero],
        "o",
        color=PALETTE["black"] if len(curves) > 1 else PALETTE["vermillion"],
        label="true path",
    )
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(**({} if len(curves) == 1 else {"frameon": False}))
    return fig


def plot_convergence(steps, errors, order=None, xlabel="time step h (s)", ylabel="max error (m)"):
    """Log-log plot of the error against the step, with a reference slope.

    Parameters
    ----------
    steps, errors : array_like, shape (k,)
        Positive step sizes and errors.
    order : float, optional
        Draw a line of this slope through the finest point.

    Examples
    --------
    >>> fig = plot_convergence([0.1, 0.05], [1e-2, 2.5e-3], order=2)
    >>> fig.axes[0].get_xscale()
    'log'
    """
    steps = positive_array("steps", steps, shape=(None,))
    errors = positive_array("errors", errors, shape=steps.shape)  # positive: a log-log plot
    order = None if order is None else real_number("order", order)
    fig, ax = new_figure()
    ax.loglog(steps, errors, "o-", color=PALETTE["blue"], label="measured")
    if order is not None:
        ref = errors[-1] * (steps / steps[-1]) ** order
        ax.loglog(steps, ref, "--", color=PALETTE["black"], label=f"slope {order:g}")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend()
    return fig


def plot_time_series(t, series, ylabel, title=None, logy=False, xlabel="t (s)"):
    """Several quantities against time on one axes.

    Parameters
    ----------
    t : array_like, shape (N,)
        Times (s).
    series : dict of str -> array_like, shape (N,)
        Label and values of each curve.
    ylabel : str
        Vertical axis label, with units.
    title : str, optional
    logy : bool, optional
        Logarithmic vertical axis (values must be positive).
    xlabel : str, optional
        Horizontal axis label (the first argument need not be a time).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 1, 3)
    >>> fig = plot_time_series(t, {"a": t + 1, "b": 2 * t + 1}, "value (1)", logy=True)
    >>> fig.axes[0].get_yscale()
    'log'
    """
    t = real_array("t", t, shape=(None,))
    if not isinstance(series, Mapping) or not series:
        raise TypeError(f"series must be a non-empty dict of label -> values, got {series!r}")
    fig, ax = new_figure()
    for i, (label, values) in enumerate(series.items()):
        values = real_array(f"series[{label!r}]", values, shape=(t.size,))
        if logy and np.any(values <= 0):
            raise ValueError(f"series[{label!r}] must be positive on a logarithmic axis")
        ax.plot(t, values, color=_CYCLE[i % len(_CYCLE)], lw=1.6, label=label)
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.legend(fontsize="small")
    return fig


def plot_orbits(orbits, xlabel="x (m)", ylabel="y (m)"):
    """Planar trajectories, equal aspect.

    Parameters
    ----------
    orbits : dict of str -> array_like, shape (N, 2)
        Label and (x, y) samples of each trajectory.

    Examples
    --------
    >>> import numpy as np
    >>> s = np.linspace(0, 2 * np.pi, 50)
    >>> fig = plot_orbits({"circle": np.c_[np.cos(s), np.sin(s)]})
    >>> fig.axes[0].get_aspect()
    1.0
    """
    if not isinstance(orbits, Mapping) or not orbits:
        raise TypeError(f"orbits must be a non-empty dict of label -> (N, 2) array, got {orbits!r}")
    fig, ax = new_figure()
    for i, (label, xy) in enumerate(orbits.items()):
        xy = real_array(f"orbits[{label!r}]", xy, shape=(None, 2))
        ax.plot(
            xy[:, 0], xy[:, 1], color=_CYCLE[i % len(_CYCLE)], lw=1.4, ls="-" if i == 0 else "--", label=label
        )
    ax.plot([0], [0], "+", color=PALETTE["black"], ms=10)
    ax.set_aspect("equal")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize="small")
    return fig
