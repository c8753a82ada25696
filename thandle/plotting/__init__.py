"""Figures of the book: each function draws one figure and returns it.

Functions never call ``show``; a notebook displays the returned
:class:`matplotlib.figure.Figure` as its last expression. Submodules hold one
topic each and are re-exported here.
"""

from .style import AXIS_COLORS, PALETTE, new_figure

__all__ = ["AXIS_COLORS", "PALETTE", "new_figure"]
