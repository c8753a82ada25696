"""Figures of the book: each function draws one figure and returns it.

Functions never call ``show``; a notebook displays the returned
:class:`matplotlib.figure.Figure` as its last expression. Submodules hold one
topic each and are re-exported here.
"""

from .style import AXIS_COLORS, PALETTE, new_figure
from .paths import plot_action_curve, plot_convergence, plot_orbits, plot_path_family, plot_time_series

__all__ = ["AXIS_COLORS", "PALETTE", "new_figure"]
__all__ += ["plot_path_family", "plot_action_curve", "plot_convergence", "plot_time_series", "plot_orbits"]
