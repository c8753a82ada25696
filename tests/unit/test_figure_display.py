"""Figures that draw artists over a cached image look the same on every display path.

The explorer's region map is a cached image of the map with only the marker drawn live on
a transparent Axes laid over it. The book shows figures through IPython's inline
``print_figure(fig, "png", bbox_inches="tight")`` (what myst-nb and the inline backend
do), the Voila explorer through a plain canvas draw, and a saved file through
``savefig``. Each path must put the marker on the map point (a, b).

The checks work in pixels of the picture a reader sees:

* where the map is: the cached background image is found in the rendered picture by
  cross-correlation (it must appear whole and unaltered, else the map's legend or title
  was cut off); the map point (a, b) lies at the background's own pixel of (a, b) plus
  that offset;
* where the marker is: the picture is rendered twice, with and without the marker (the
  annotation hidden in both), and the centroid of the pixels that differ is the
  marker's centre.
"""

from __future__ import annotations

import io

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from PIL import Image

from thandle.explorer_model import explorer_views
from thandle.plotting import explorer as views_plot

pytest.importorskip("IPython")
from IPython.core.pylabtools import print_figure  # noqa: E402


def _inline(fig) -> np.ndarray:
    """The figure as the book's inline display shows it (tight bounding box)."""
    data = print_figure(fig, "png", bbox_inches="tight")
    return np.asarray(Image.open(io.BytesIO(data)).convert("RGB"), dtype=float)


def _saved(fig) -> np.ndarray:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=fig.dpi)
    return np.asarray(Image.open(io.BytesIO(buffer.getvalue())).convert("RGB"), dtype=float)


def _canvas(fig) -> np.ndarray:
    """What the widget shows: a plain Agg canvas draw of the figure."""
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())[..., :3].astype(float)


def _widget(fig) -> np.ndarray:
    """What the Voila explorer shows after a slider move: the saved background with the
    explorer's artists blitted over it (:class:`thandle.widgets._Canvas`)."""
    from thandle.widgets import _Canvas

    shown = {artist: artist.get_visible() for artist in _overlay_artists(fig)}
    canvas = _Canvas(fig)
    canvas.save_background(fig.axes[0])  # shows every explorer artist again afterwards ...
    for artist, visible in shown.items():  # ... so hide again what the test hid
        artist.set_visible(visible)
    canvas.blit(fig.axes[0])
    return np.asarray(canvas.canvas.buffer_rgba())[..., :3].astype(float)


RENDER = {"inline": _inline, "savefig": _saved, "canvas": _canvas}


def _overlay_artists(fig):
    children = (artist for ax in fig.axes for artist in ax.get_children())
    return [artist for artist in children if views_plot.is_explorer_artist(artist)]


def _marker_centre(fig, render) -> np.ndarray:
    """(column, row) of the marker's centre in the rendered picture, from the picture's pixels."""
    artists = _overlay_artists(fig)
    (marker,) = [a for a in artists if a.__class__.__name__ == "Line2D"]
    for artist in artists:
        if artist is not marker:
            artist.set_visible(False)
    with_marker = render(fig)
    marker.set_visible(False)
    without = render(fig)
    for artist in artists:
        artist.set_visible(True)
    assert with_marker.shape == without.shape, "hiding the marker changed the picture's size"
    changed = np.abs(with_marker - without).sum(axis=2) > 30
    rows, cols = np.nonzero(changed)
    assert rows.size > 20, "no marker pixels found in the picture"
    return np.array([cols.mean(), rows.mean()]), without


def _find(background: np.ndarray, picture: np.ndarray) -> tuple[int, int]:
    """Offset (column, row) at which ``background`` appears in ``picture`` (cross-correlation)."""
    grey_b = background.mean(axis=2)
    grey_p = picture.mean(axis=2)
    grey_b = grey_b - grey_b.mean()
    grey_p = grey_p - grey_p.mean()
    shape = (grey_p.shape[0] + grey_b.shape[0], grey_p.shape[1] + grey_b.shape[1])
    corr = np.fft.irfft2(np.fft.rfft2(grey_p, shape) * np.conj(np.fft.rfft2(grey_b, shape)), shape)
    row, col = np.unravel_index(np.argmax(corr), corr.shape)
    row = row - shape[0] if row > shape[0] // 2 else row
    col = col - shape[1] if col > shape[1] // 2 else col
    return int(col), int(row)


def _map_point(background, bounds, a, b) -> np.ndarray:
    """(column, row) of the map point (a, b) in the background image's own pixels."""
    height, width = background.shape[:2]
    left, bottom, w, h = bounds
    column = (left + w * a / views_plot.A_MAX) * width - 0.5
    row = height - (bottom + h * b / views_plot.B_MAX) * height - 0.5
    return np.array([column, row])


def _check_marker_on_map(fig, background, bounds, a, b, render):
    found, picture = _marker_centre(fig, render)
    col, row = _find(background, picture)
    height, width = background.shape[:2]
    inside = 0 <= row and row + height <= picture.shape[0] and 0 <= col and col + width <= picture.shape[1]
    assert inside, (
        f"the map image is cut off: it sits at offset (col {col}, row {row}) in a picture of "
        f"{picture.shape[1]} x {picture.shape[0]} px but is {width} x {height} px"
    )
    shown = picture[row : row + height, col : col + width]
    # The background shows unaltered (to antialiasing of a sub-pixel shift), so its legend and
    # title are there.
    assert np.mean(np.abs(shown - background[..., :3])) < 8.0, "the map image is not shown as rendered"
    expected = _map_point(background, bounds, a, b) + [col, row]
    error = np.abs(found - expected)
    where = f"marker at {found.round(2)} px, map point ({a}, {b}) at {expected.round(2)} px"
    assert np.all(error <= 1.0), where


POINTS = [(3.0, 4.0), (1.5, 8.0), (7.5, 2.0)]


@pytest.mark.parametrize("path", sorted(RENDER) + ["widget"])
@pytest.mark.parametrize("a, b", POINTS)
def test_region_figure_marker_lands_on_the_map_point(path, a, b):
    views = explorer_views(a, b)
    fig = views_plot.region_figure(views, figsize=(6.4, 4.2), dpi=100)
    background, bounds = views_plot.region_background(figsize=(6.4, 4.2), dpi=100, n=200)
    _check_marker_on_map(fig, background.astype(float), bounds, a, b, {**RENDER, "widget": _widget}[path])


@pytest.mark.parametrize("path", sorted(RENDER))
def test_region_figure_at_another_resolution(path):
    fig = views_plot.region_figure(explorer_views(3.0, 4.0), figsize=(5.0, 3.5), dpi=72)
    background, bounds = views_plot.region_background(figsize=(5.0, 3.5), dpi=72, n=200)
    _check_marker_on_map(fig, background.astype(float), bounds, 3.0, 4.0, RENDER[path])


@pytest.mark.parametrize("path", sorted(RENDER))
@pytest.mark.parametrize("a", [3.0, 6.0])
def test_sweep_animation_frame_marker_lands_on_the_map_point(path, a):
    """The sweep animation overlays the marker on the same kind of cached map, beside a 3D view."""
    anim = views_plot.sweep_animation([4.0, 6.0], a=a, figsize=(8.0, 3.6), dpi=72)
    fig = anim._fig
    # The animation draws its first frame again on the figure's first draw event, which would
    # undo the hiding of artists below; the book's writer draws frames itself, so disconnect it.
    fig.canvas.mpl_disconnect(anim._first_draw_id)
    background, bounds = views_plot.region_background(figsize=(0.56 * 8.0, 3.6), dpi=72, n=160)
    _check_marker_on_map(fig, background.astype(float), bounds, a, 4.0, RENDER[path])
