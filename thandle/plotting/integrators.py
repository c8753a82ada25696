"""Figures of the integrators chapter: the drifting polhode, work against precision, flip errors.

Each function builds one :class:`matplotlib.figure.Figure` with
:func:`thandle.plotting.style.new_figure` and returns it.

Examples
--------
>>> import numpy as np
>>> fig = plot_work_precision({"rk4": ([1e-3, 1e-2], [1e-6, 1e-10])})
>>> fig.axes[0].get_xscale(), fig.axes[0].get_yscale()
('log', 'log')
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from .._validation import body_axis, positive_array, real_array
from .style import PALETTE, new_figure

__all__ = ["plot_polhode_drift", "plot_work_precision", "plot_flip_time_errors"]

_COLOURS = [PALETTE[c] for c in ("black", "vermillion", "blue", "green", "orange", "purple", "sky")]
_MARKERS = ["o", "s", "^", "v", "D", "P", "X"]


def _mapping(name: str, value, what: str) -> Mapping:
    if not isinstance(value, Mapping) or not value:
        raise TypeError(f"{name} must be a non-empty mapping of label to {what}, got {value!r}")
    return value


def plot_polhode_drift(paths, axis):
    """Body-frame paths of J seen along a body axis: a closed polhode, or a spiral off it.

    Parameters
    ----------
    paths : mapping of str to array_like, shape (n, 3)
        For each method, the body-frame angular momentum J (kg m^2/s) at its times; the
        first is drawn as a thick grey line under the others (the exact solution).
    axis : int
        The body axis (1, 2 or 3) to look along: usually the one the polhode encircles.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np
    >>> angle = np.linspace(0, 2 * np.pi, 50)
    >>> circle = np.column_stack([np.ones(50), np.cos(angle), np.sin(angle)])
    >>> fig = plot_polhode_drift({"exact": circle, "spiral": circle * [1, 0.9, 0.9]}, axis=1)
    >>> len(fig.axes[0].lines)
    2
    """
    paths = _mapping("paths", paths, "an (n, 3) array of J")
    axis = body_axis("axis", axis)
    first, second = (k for k in range(3) if k != axis - 1)
    fig, ax = new_figure(figsize=(5.0, 4.6))
    for index, (label, path) in enumerate(paths.items()):
        J = real_array(f"paths[{label!r}]", path, shape=(None, 3))
        style = (
            dict(color="0.65", linewidth=5.0, zorder=1)
            if index == 0
            else dict(color=_COLOURS[index % len(_COLOURS)], linewidth=0.7, zorder=2)
        )
        ax.plot(J[:, first], J[:, second], label=label, **style)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(rf"$J_{first + 1}$ (kg m$^2$/s)")
    ax.set_ylabel(rf"$J_{second + 1}$ (kg m$^2$/s)")
    ax.legend(fontsize="small", loc="upper right")
    return fig


def plot_work_precision(results, cost_label="CPU time (s)"):
    """Error against cost, one line of markers per method, both axes logarithmic.

    Parameters
    ----------
    results : mapping of str to (array_like, array_like)
        For each method, the costs (positive: seconds, steps or evaluations) and the errors
        (positive, dimensionless) of its runs, in the same order.
    cost_label : str, optional
        Label of the horizontal axis.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = plot_work_precision({"a": ([1.0, 2.0], [1e-3, 1e-4])}, cost_label="steps")
    >>> fig.axes[0].get_xlabel()
    'steps'
    """
    results = _mapping("results", results, "(costs, errors)")
    fig, ax = new_figure(figsize=(6.4, 4.4))
    for index, (label, pair) in enumerate(results.items()):
        if not isinstance(pair, (tuple, list)) or len(pair) != 2:
            raise ValueError(f"results[{label!r}] must be a pair (costs, errors), got {pair!r}")
        cost = positive_array(f"results[{label!r}] costs", pair[0], shape=(None,))
        error = positive_array(f"results[{label!r}] errors", pair[1], shape=(cost.size,))
        ax.loglog(
            cost,
            error,
            marker=_MARKERS[index % len(_MARKERS)],
            color=_COLOURS[index % len(_COLOURS)],
            label=label,
        )
    ax.set_xlabel(cost_label)
    ax.set_ylabel(r"error of $\omega$ at the final time, relative to $|\omega_0|$")
    ax.legend(fontsize="small")
    return fig


def plot_flip_time_errors(errors):
    """Error of each flip time, against the flip's number, one line per method (log scale).

    Parameters
    ----------
    errors : mapping of str to array_like, shape (k,)
        For each method, ``|t_numerical - t_exact|`` (s) of its first k flips.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = plot_flip_time_errors({"a": [1e-3, 2e-3, 3e-3]})
    >>> fig.axes[0].get_yscale()
    'log'
    """
    errors = _mapping("errors", errors, "an array of flip-time errors")
    fig, ax = new_figure(figsize=(6.4, 3.8))
    for index, (label, values) in enumerate(errors.items()):
        error = real_array(f"errors[{label!r}]", values, shape=(None,))
        number = np.arange(1, error.size + 1)
        ax.semilogy(
            number,
            np.maximum(np.abs(error), 1e-17),
            marker=_MARKERS[index % len(_MARKERS)],
            color=_COLOURS[index % len(_COLOURS)],
            label=label,
        )
    ax.set_xlabel("flip number")
    ax.set_ylabel(r"$|t_\mathrm{numerical} - t_\mathrm{exact}|$ (s)")
    ax.legend(fontsize="small")
    return fig
