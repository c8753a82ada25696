"""The book's colours and figure defaults.

The palette is Okabe and Ito's, which stays distinguishable under the common
forms of colour blindness. Figures are built with :class:`matplotlib.figure.Figure`
directly, not with pyplot, so that a function can return one without a second
copy appearing in a notebook and without global state.

Examples
--------
>>> fig, ax = new_figure()
>>> type(fig).__name__
'Figure'
>>> PALETTE["blue"]
'#0072B2'
"""

from __future__ import annotations

from matplotlib.figure import Figure

__all__ = ["PALETTE", "AXIS_COLORS", "new_figure"]

PALETTE = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky": "#56B4E9",
    "green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "purple": "#CC79A7",
}

#: One colour per body axis x1, x2, x3, used in every figure of the book.
AXIS_COLORS = {1: PALETTE["blue"], 2: PALETTE["vermillion"], 3: PALETTE["green"]}


def new_figure(nrows: int = 1, ncols: int = 1, figsize: tuple[float, float] = (6.4, 4.0), **subplot_kw):
    """A figure and its axes, not registered with pyplot.

    Parameters
    ----------
    nrows, ncols : int
        Grid of axes.
    figsize : tuple of float
        Width and height in inches.
    **subplot_kw
        Passed to :meth:`matplotlib.figure.Figure.subplots` as ``subplot_kw``
        (for example ``projection="3d"``).

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : Axes or ndarray of Axes
    """
    fig = Figure(figsize=figsize, layout="constrained")
    axes = fig.subplots(nrows, ncols, subplot_kw=subplot_kw or None)
    return fig, axes


def _display_figures_in_notebooks() -> None:
    """Let a notebook show a returned Figure as an image.

    IPython registers its PNG formatter for figures only once pyplot is imported, and
    this package never imports pyplot. In a plain Python session this does nothing.
    """
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython comes with matplotlib-inline
        return
    shell = get_ipython()
    if shell is not None and hasattr(shell, "display_formatter"):
        from IPython.core.pylabtools import select_figure_formats

        select_figure_formats(shell, {"png"}, bbox_inches="tight")


_display_figures_in_notebooks()
