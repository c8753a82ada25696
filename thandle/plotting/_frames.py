"""The canvas the animations of :mod:`thandle.plotting` draw their frames on."""

from __future__ import annotations

from matplotlib.backends.backend_agg import FigureCanvasAgg

__all__: list[str] = []  # internal; not part of the public API


class FrameCanvas(FigureCanvasAgg):
    """The Agg canvas of an animation's figure, kept for all its frames.

    Writing a frame draws the figure (``savefig``); :class:`~matplotlib.animation.FuncAnimation`
    also asks for a screen update (``draw_idle``) after each frame's artists change, which
    a canvas without a screen need not honour: here it draws nothing, so every frame is
    drawn once. Keeping one canvas keeps its renderer, with the text layouts matplotlib
    caches for it, from one frame to the next.
    """

    def draw_idle(self, *args, **kwargs):
        """Nothing to update on a screen: the next ``draw`` or ``savefig`` renders the figure."""
