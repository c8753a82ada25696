"""The live explorer: sliders for the T-handle and its spin, and the views they drive.

This is the only module of :mod:`thandle` that imports :mod:`ipywidgets`. It is a
thin layer: the numbers come from :func:`thandle.explorer_model.explorer_views`
and :func:`thandle.explorer_model.summary_lines`, the pictures from the
``draw_*`` functions of :mod:`thandle.plotting.explorer`. Each figure keeps its
own Agg canvas and is shown as an image in an :class:`ipywidgets.Image`; when a
slider is released (``continuous_update=False``) only the views that depend on
it are redrawn, and on the region map only the marker: its background was
rendered once and is restored from a saved copy of the pixels (blitting).

A handle with two equal moments, or any value the views cannot show, gets an
explanation in the text, never a traceback.

Examples
--------
>>> ex = Explorer()
>>> ex.sliders["b"].value = 1.0          # a short crossbar: x3 is no longer the smallest moment
>>> ex.views.body.intermediate
1
>>> "Intermediate axis: x1" in ex.summary.value
True
"""

from __future__ import annotations

import html
import io
import numbers
import tempfile
from pathlib import Path

import ipywidgets as widgets
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from PIL import Image

from ._validation import flag, real_number
from .explorer_model import SLIDERS, explorer_views, summary_lines
from .lab import fit_free_rotation, free_flights, read_phyphox
from .plotting.explorer import (
    draw_omega_view,
    draw_polhode_view,
    draw_region_marker,
    is_explorer_artist,
    omega_figure,
    polhode_figure,
    region_figure,
)
from .plotting.lab import plot_fit

__all__ = ["Explorer", "explorer", "PhoneLab", "phone_lab"]

_AXES = (("x1", 1), ("x2", 2), ("x3", 3))


class _Canvas:
    """A figure with its own Agg canvas, rendered to JPEG bytes."""

    def __init__(self, fig):
        self.fig = fig
        self.canvas = FigureCanvasAgg(fig)
        self.canvas.draw()  # lays the figure out once ...
        fig.set_layout_engine("none")  # ... and keeps that layout, so a redraw does not repeat it
        self.background = None

    def image(self) -> bytes:
        # JPEG: about eight times faster to encode than PNG here, and at this quality
        # the thin lines stay clean; the book's static figures stay PNG
        buffer = io.BytesIO()
        Image.fromarray(np.asarray(self.canvas.buffer_rgba())[..., :3]).save(
            buffer, format="jpeg", quality=92
        )
        return buffer.getvalue()

    def redraw(self) -> bytes:
        self.canvas.draw()
        return self.image()

    def save_background(self, ax) -> None:
        """Keep the pixels of everything but the artists the explorer draws on ``ax``."""
        moving = [artist for artist in ax.get_children() if is_explorer_artist(artist)]
        for artist in moving:
            artist.set_visible(False)
        self.canvas.draw()
        self.background = self.canvas.copy_from_bbox(self.fig.bbox)
        for artist in moving:
            artist.set_visible(True)

    def blit(self, ax) -> bytes:
        """Restore the saved background and draw only the explorer's artists on ``ax``."""
        self.canvas.restore_region(self.background)
        for artist in ax.get_children():
            if is_explorer_artist(artist):
                ax.draw_artist(artist)
        return self.image()


def _check(name: str, value, low: float, high: float) -> float:
    value = real_number(name, value)
    if not low <= value <= high:
        raise ValueError(f"{name} must lie between {low:g} and {high:g} (the slider's range), got {value!r}")
    return value


class Explorer:
    """Sliders for a, b, R, the spin axis and the tip, and the views they update together.

    The handle is of steel (:data:`thandle.book.STEEL_DENSITY`); at the starting values
    it is the book's handle :data:`thandle.book.BOOK_HANDLE`.

    Parameters
    ----------
    a, b : float, optional
        Initial H1 / R and H2 / R, within :data:`thandle.explorer_model.SLIDERS`.
    R : float, optional
        Initial radius of both cylinders (cm).
    axis : {1, 2, 3}, optional
        Initial axis spun about.
    epsilon : float, optional
        Initial tip of the spin, between 1e-4 and 10**-0.5.
    dpi : int, optional
        Resolution of the figures (pixels per inch, 30 to 200).

    Attributes
    ----------
    sliders : dict of str to ipywidgets.Widget
        ``"a"``, ``"b"``, ``"R"``, ``"axis"``, ``"epsilon"``.
    summary : ipywidgets.HTML
        The moments, the intermediate axis and what the motion does.
    images : dict of str to ipywidgets.Image
        ``"region"``, ``"polhode"``, ``"omega"``.
    views : thandle.explorer_model.ExplorerViews
        The data shown now.
    widget : ipywidgets.Box
        Everything, laid out; displaying the Explorer displays this.

    Examples
    --------
    >>> ex = Explorer(axis=1)
    >>> ex.views.motion.kind
    'stable'
    >>> ex.sliders["R"].description, ex.summary.value.count("cm")   # the radius in centimetres
    ('R (cm)', 3)
    >>> Explorer(a=0.0)
    Traceback (most recent call last):
    ...
    ValueError: a must lie between 0.2 and 10 (the slider's range), got 0.0
    """

    def __init__(
        self,
        a=SLIDERS["a"][3],
        b=SLIDERS["b"][3],
        R=SLIDERS["R"][3],
        axis=2,
        epsilon=10 ** SLIDERS["log10_epsilon"][3],
        dpi=80,
    ):
        values = {}
        for name in ("a", "b", "R"):
            low, high, _, _ = SLIDERS[name]
            values[name] = _check(name, {"a": a, "b": b, "R": R}[name], low, high)
        low, high, step, _ = SLIDERS["log10_epsilon"]
        epsilon = _check("epsilon", epsilon, 10**low, 10**high)
        if isinstance(axis, bool) or not isinstance(axis, numbers.Integral) or axis not in (1, 2, 3):
            raise ValueError(f"axis must be 1, 2 or 3, got {axis!r}")
        if isinstance(dpi, bool) or not isinstance(dpi, numbers.Integral) or not 30 <= dpi <= 200:
            raise ValueError(f"dpi must be an integer from 30 to 200, got {dpi!r}")

        style = {"description_width": "initial"}
        labels = {"a": "a = H1/R", "b": "b = H2/R", "R": "R (cm)"}
        self.sliders = {
            name: widgets.FloatSlider(
                value=values[name],
                min=SLIDERS[name][0],
                max=SLIDERS[name][1],
                step=SLIDERS[name][2],
                description=labels[name],
                readout_format=".2f",
                continuous_update=False,
                style=style,
            )
            for name in ("a", "b", "R")
        }
        self.sliders["axis"] = widgets.ToggleButtons(
            options=_AXES, value=int(axis), description="spin about", style=style
        )
        self.sliders["epsilon"] = widgets.FloatLogSlider(
            value=epsilon,
            base=10,
            min=low,
            max=high,
            step=step,
            description="tip \u03b5",
            readout_format=".1e",
            continuous_update=False,
            style=style,
        )
        self.summary = widgets.HTML()
        self.views = explorer_views(values["a"], values["b"], values["R"], int(axis), epsilon)
        self._canvases = {
            "region": _Canvas(region_figure(self.views, dpi=int(dpi))),
            "polhode": _Canvas(polhode_figure(self.views, dpi=int(dpi))),
            "omega": _Canvas(omega_figure(self.views, figsize=(9.0, 2.8), dpi=int(dpi))),
        }
        region = self._canvases["region"]
        region.save_background(region.fig.axes[0])
        self.images = {}
        for name, canvas in self._canvases.items():
            width, height = canvas.canvas.get_width_height()
            # at its own pixel size: a box would otherwise stretch the image to its width
            self.images[name] = widgets.Image(
                value=canvas.redraw(),
                format="jpeg",
                width=str(width),
                height=str(height),
                layout=widgets.Layout(width=f"{width}px", height=f"{height}px"),
            )
        self._show_summary(self.views)
        for slider in self.sliders.values():
            slider.observe(self._on_change, names="value")
        controls = widgets.VBox([self.sliders[name] for name in ("a", "b", "R", "axis", "epsilon")])
        self.widget = widgets.VBox(
            [
                widgets.HBox([controls, self.summary]),
                widgets.HBox([self.images["region"], self.images["polhode"]]),
                self.images["omega"],
            ]
        )
        self.widget.add_class("thandle-explorer")

    # -- the update path -------------------------------------------------------------
    def _show_summary(self, views) -> None:
        lines = summary_lines(views)
        self.summary.value = (
            "<div class='thandle-summary'>" + "<br>".join(html.escape(line) for line in lines) + "</div>"
        )

    def compute(self):
        """The views' data for the sliders' current values (no drawing)."""
        s = self.sliders
        return explorer_views(s["a"].value, s["b"].value, s["R"].value, s["axis"].value, s["epsilon"].value)

    def redraw(self, views, force=False) -> None:
        """Draw ``views`` into the figures and the images; the region map only if (a, b) moved."""
        canvases = self._canvases
        old = self.views
        if force or (views.body.a, views.body.b) != (old.body.a, old.body.b):
            ax = canvases["region"].fig.axes[0]
            draw_region_marker(ax, views)
            self.images["region"].value = canvases["region"].blit(ax)
        draw_polhode_view(canvases["polhode"].fig.axes[0], views)
        self.images["polhode"].value = canvases["polhode"].redraw()
        draw_omega_view(canvases["omega"].fig.axes[0], views)
        self.images["omega"].value = canvases["omega"].redraw()
        self.views = views

    def update(self) -> None:
        """Recompute and redraw everything from the sliders; errors become text, not tracebacks."""
        try:
            views = self.compute()
            self._show_summary(views)
            self.redraw(views)
        except (ValueError, TypeError, ArithmeticError) as error:
            self.summary.value = (
                "<div class='thandle-summary'><b>These values cannot be shown:</b> "
                f"{html.escape(str(error))}</div>"
            )

    def _on_change(self, change) -> None:
        self.update()

    # -- display ---------------------------------------------------------------------
    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)


def explorer(**kwargs) -> Explorer:
    """Build the explorer; the last line of a notebook cell displays it.

    Parameters
    ----------
    **kwargs
        Passed to :class:`Explorer` (``a``, ``b``, ``R``, ``axis``, ``epsilon``, ``dpi``).

    Returns
    -------
    Explorer

    Examples
    --------
    >>> ex = explorer(b=3.0)
    >>> ex.sliders["b"].continuous_update
    False
    """
    return Explorer(**kwargs)


# --------------------------------------------------------------------------------------
# the phone-toss lab: a reader's own recording


class PhoneLab:
    """Upload a phyphox export of the gyroscope (the zip it shares, or its CSV) and see the fit.

    A thin layer over :func:`thandle.lab.read_phyphox`, :func:`thandle.lab.free_flights`,
    :func:`thandle.lab.fit_free_rotation` and :func:`thandle.plotting.lab.plot_fit`: the
    upload is written to a temporary file and read as a path would be. A file that cannot
    be read, or a recording without a free flight, gets the reader's explanation in the
    text, never a traceback.

    Parameters
    ----------
    fit_bias : bool, optional
        Fit a constant gyroscope bias as well.

    Examples
    --------
    >>> lab = PhoneLab()
    >>> lab.load("notes.csv", b"hello")
    False
    >>> "it is not a phyphox CSV export" in lab.summary.value
    True
    """

    def __init__(self, fit_bias=True) -> None:
        self.fit_bias = flag("fit_bias", fit_bias)
        self.upload = widgets.FileUpload(accept=".zip,.csv", multiple=False, description="phyphox export")
        self.summary = widgets.HTML(
            "<div class='thandle-summary'>Choose the zip (or the <i>Raw Data.csv</i>) that phyphox "
            "exported from its experiment <i>Gyroscope (rotation rate)</i>.</div>"
        )
        self.image = widgets.Image(format="png")
        self.fit = None
        self.upload.observe(self._on_upload, names="value")
        self.widget = widgets.VBox([self.upload, self.summary, self.image])

    def load(self, name: str, content: bytes) -> bool:
        """Analyse the file ``name`` with the bytes ``content``; True if a fit was shown."""
        with tempfile.TemporaryDirectory() as folder:
            path = Path(folder) / (Path(str(name)).name or "upload.csv")
            path.write_bytes(bytes(content))
            try:
                recording = read_phyphox(path)
                flights = free_flights(recording)
                if flights.shape[0] == 0:
                    raise ValueError(
                        "no free flight found: toss the phone higher or spin it faster "
                        "(each flight needs at least 0.2 s above 3 rad/s)"
                    )
                fit = fit_free_rotation(recording.t, recording.omega, flights, fit_bias=self.fit_bias)
            except (ValueError, TypeError) as error:
                message = str(error).replace(str(path), Path(str(name)).name)
                self.summary.value = (
                    "<div class='thandle-summary'><b>This file cannot be fitted:</b> "
                    f"{html.escape(message)}</div>"
                )
                self.fit = None
                return False
        self.fit = fit
        moments = ", ".join(f"{m:.3f} \u00b1 {s:.3f}" for m, s in zip(fit.moments, fit.moments_std))
        lines = [
            f"{recording.device or 'unknown device'}: {recording.t.size} samples at {recording.rate:.0f} Hz",
            f"{flights.shape[0]} free flight(s), {fit.n_samples} samples fitted",
            f"moments I_x : I_y : I_z = {moments}",
            f"rms residual {fit.residual_rms:.3f} rad/s",
        ]
        self.summary.value = (
            "<div class='thandle-summary'>" + "<br>".join(html.escape(line) for line in lines) + "</div>"
        )
        buffer = io.BytesIO()
        plot_fit(recording, fit).savefig(buffer, format="png", dpi=80)
        self.image.value = buffer.getvalue()
        return True

    def _on_upload(self, change) -> None:
        uploaded = change["new"]
        if uploaded:
            item = uploaded[0]
            self.load(item["name"], item["content"])

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)


def phone_lab(fit_bias=True) -> PhoneLab:
    """Build the upload widget of the phone-toss lab; the last line of a cell displays it.

    Parameters
    ----------
    fit_bias : bool, optional
        Fit a constant gyroscope bias as well.

    Returns
    -------
    PhoneLab

    Examples
    --------
    >>> phone_lab().upload.accept
    '.zip,.csv'
    """
    return PhoneLab(fit_bias=fit_bias)
