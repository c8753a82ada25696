"""Marks that several figures of the free body share: the fixed points of the principal
axes and the separatrices, drawn on 3-D Axes in the book's colours."""

from __future__ import annotations

from .style import AXIS_COLORS, PALETTE

__all__: list[str] = []  # internal; not part of the public API


def mark_axis_points(ax, points, axis: int, marker: str, label: str) -> None:
    """Scatter the points ``points`` (ndarray, shape (n, 3)) of principal axis ``axis`` on 3-D Axes."""
    ax.scatter(
        *points.T,
        s=60,
        marker=marker,
        color=AXIS_COLORS[axis],
        edgecolor=PALETTE["black"],
        depthshade=False,
        label=label,
        zorder=5,
    )


def draw_separatrices(ax, circles, label: str, linewidth: float = 1.6) -> None:
    """Draw the separatrix curves ``circles`` (each shape (n, 3)) dashed black; only the first is labelled."""
    for index, circle in enumerate(circles):
        ax.plot(
            *circle.T,
            color=PALETTE["black"],
            linewidth=linewidth,
            linestyle="--",
            label=label if index == 0 else None,
        )
