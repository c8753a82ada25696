r"""The explorer's views as plain figures: the region map with a marker, the polhodes, omega(t).

Each view has a ``draw_*`` function that draws it on a given Axes and can be
called again on the same Axes with new data (it replaces only what it drew
before), and a ``*_figure`` function that builds a figure of that one view. The
widget of :mod:`thandle.widgets` keeps the figures and calls the ``draw_*``
functions when a slider moves; :func:`sweep_animation` uses the same functions
for a no-kernel animation whose frame slider sweeps the crossbar length b.

The data come from :func:`thandle.explorer_model.explorer_views`.

* :func:`region_figure`: the map of :func:`thandle.plotting.regions.intermediate_axis_figure`,
  rendered once into an image and cached (:func:`region_background`); only the
  marker of the current handle is drawn over it.
* :func:`polhode_figure`: the energy ellipsoid in coordinates :math:`\mathbf J/\sqrt{2T}`,
  polhodes coloured by the axis they circle, the separatrices, the fixed
  points, and the current trajectory in black.
* :func:`omega_figure`: the exact body components of omega(t), the flips as
  vertical lines and the time between them.

Examples
--------
>>> from thandle.explorer_model import explorer_views
>>> views = explorer_views(3.0, 4.0, axis=2, epsilon=0.01)
>>> fig = omega_figure(views)
>>> len(fig.axes[0].get_lines()) >= 3
True
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from matplotlib.ticker import MaxNLocator

from .._kernels import explorer_model as model_kernel
from .._validation import count, positive_number, real_array
from ..explorer_model import SLIDERS, ExplorerViews, check_spin
from .regions import intermediate_axis_figure
from .style import AXIS_COLORS, PALETTE, new_figure

__all__ = [
    "region_background",
    "is_explorer_artist",
    "heading",
    "region_figure",
    "draw_region_marker",
    "draw_polhode_view",
    "polhode_figure",
    "draw_omega_view",
    "omega_figure",
    "sweep_animation",
    "A_MAX",
    "B_MAX",
]

_GID = "thandle-explorer"  # artists drawn by this module carry this gid, so a redraw can remove them
#: The largest stem ratio a = H1 / R on the region map, the upper end of the explorer's a slider.
A_MAX = SLIDERS["a"][1]
#: The largest crossbar ratio b = H2 / R on the region map, the upper end of the explorer's b slider.
B_MAX = SLIDERS["b"][1]


def _views(value) -> ExplorerViews:
    if not isinstance(value, ExplorerViews):
        raise TypeError(
            f"views must be an ExplorerViews from thandle.explorer_model.explorer_views(), got {value!r}"
        )
    return value


def _axes(name: str, value, three_d: bool):
    if not hasattr(value, "plot") or not hasattr(value, "figure"):
        raise TypeError(f"{name} must be a matplotlib Axes, got {value!r}")
    if three_d != hasattr(value, "plot_surface"):
        kind = "a 3D Axes (projection='3d')" if three_d else "a 2D Axes"
        raise TypeError(f"{name} must be {kind}, got {value!r}")
    return value


def is_explorer_artist(artist) -> bool:
    """True for an artist drawn by this module's ``draw_*`` functions (they carry a gid).

    Parameters
    ----------
    artist : matplotlib.artist.Artist

    Returns
    -------
    bool

    Examples
    --------
    >>> from thandle.plotting.style import new_figure
    >>> fig, ax = new_figure()
    >>> from thandle.explorer_model import explorer_views
    >>> ax = draw_region_marker(ax, explorer_views(3.0, 4.0))
    >>> [is_explorer_artist(line) for line in ax.get_lines()]
    [True]
    """
    if not hasattr(artist, "get_gid"):
        raise TypeError(f"artist must be a matplotlib Artist, got {artist!r}")
    return _is_explorer_artist(artist)


def _is_explorer_artist(artist) -> bool:
    """:func:`is_explorer_artist` of an artist known to be one (the children of an Axes)."""
    gid = artist.get_gid()
    return isinstance(gid, str) and gid.startswith(_GID)


def _clear(ax) -> None:
    for artist in list(ax.get_children()):
        if _is_explorer_artist(artist):
            artist.remove()


def heading(ax) -> str:
    """The heading a ``draw_*`` function wrote above ``ax`` ('' if none).

    Parameters
    ----------
    ax : matplotlib.axes.Axes

    Returns
    -------
    str

    Examples
    --------
    >>> from thandle.plotting.style import new_figure
    >>> fig, ax = new_figure()
    >>> from thandle.explorer_model import explorer_views
    >>> heading(draw_omega_view(ax, explorer_views(3.0, 4.0, axis=1)))
    'spin about x1 is stable: it wobbles, no flips'
    """
    if not hasattr(ax, "get_children"):
        raise TypeError(f"ax must be a matplotlib Axes, got {ax!r}")
    texts = [artist for artist in ax.get_children() if artist.get_gid() == f"{_GID}:heading"]
    return texts[0].get_text() if texts else ""


def _heading(ax, text: str) -> None:
    """A title above the axes, as a plain Text: unlike ``set_title`` it does not make
    every redraw measure the axes' tight bounding box (costly for 3D axes)."""
    place = getattr(ax, "text2D", ax.text)
    (artist,) = _pool(
        ax,
        "heading",
        1,
        lambda: place(0.5, 1.01, "", transform=ax.transAxes, ha="center", va="bottom", fontsize="small"),
    )
    artist.set_text(text)


def _pool(ax, role: str, count: int, make):
    """``count`` artists of one role on ``ax``, reused from the last draw (new ones from ``make()``).

    Updating the data of existing artists is much faster than removing and adding them.
    """
    gid = f"{_GID}:{role}"
    existing = [artist for artist in ax.get_children() if artist.get_gid() == gid]
    while len(existing) > count:
        existing.pop().remove()
    while len(existing) < count:
        artist = make()
        artist.set_gid(gid)
        existing.append(artist)
    return existing


def _mark(*artists):
    for artist in artists:
        artist.set_gid(_GID)
    return artists


# --------------------------------------------------------------------------------------
# region map


@lru_cache(maxsize=8)
def _background(figsize: tuple[float, float], dpi: int, n: int):
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig = intermediate_axis_figure(a_max=A_MAX, b_max=B_MAX, n=n, figsize=figsize)
    fig.set_dpi(dpi)
    ax = fig.axes[0]
    ax.set_title("intermediate axis over (a, b)", fontsize="small")
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    image = np.asarray(canvas.buffer_rgba()).copy()
    image.flags.writeable = False
    bounds = tuple(ax.get_position().bounds)
    return image, bounds


def _background_fraction(fig, image) -> tuple[float, float]:
    """Width and height of ``image`` (shown at one image pixel per figure pixel) in figure fractions."""
    height, width = image.shape[:2]
    return width / (fig.get_figwidth() * fig.dpi), height / (fig.get_figheight() * fig.dpi)


def _show_background(fig, image):
    """Show the cached ``image`` at the lower left of ``fig``, one image pixel per figure pixel,
    under every other Axes.

    The image lives in an Axes of its own, not in ``Figure.figimage``: a figure image is
    placed in raw pixels, so a tight bounding box (IPython's inline display, myst-nb)
    neither counts it in the crop nor moves it with the crop, and the map and the
    overlay drawn on it came apart. An Axes is laid out, cropped and shifted like
    every other Axes, so savefig, a tight inline display and a canvas draw agree.
    """
    width, height = _background_fraction(fig, image)
    holder = fig.add_axes((0.0, 0.0, width, height), zorder=-10)
    holder.set_axis_off()
    holder.imshow(
        image,
        origin="upper",
        extent=(0.0, 1.0, 0.0, 1.0),
        aspect="auto",
        interpolation="nearest",
        resample=False,
    )
    holder.set_xlim(0.0, 1.0)
    holder.set_ylim(0.0, 1.0)
    return holder


def region_background(figsize=(6.4, 4.2), dpi=72, n=200):
    """The region map without marker, rendered once to an RGBA image and cached.

    Parameters
    ----------
    figsize : (float, float), optional
        Width and height in inches.
    dpi : int, optional
        Pixels per inch (at least 10).
    n : int, optional
        Pixels of the map along each side (at least 10).

    Returns
    -------
    image : ndarray, shape (height, width, 4)
        The rendered map (read-only, uint8).
    bounds : tuple of float
        (left, bottom, width, height) of its axes, in figure fractions, for an
        overlay with the limits 0 <= a <= 10, 0 <= b <= 10.

    Examples
    --------
    >>> image, bounds = region_background(figsize=(4.0, 3.0), dpi=50, n=20)
    >>> image.shape
    (150, 200, 4)
    """
    return _background(tuple(figsize), dpi, count("n", n, minimum=10))


def draw_region_marker(ax, views):
    """Mark the current handle's (a, b) on a region-map Axes (0 <= a, b <= 10).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    views : ExplorerViews

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> from thandle.plotting.style import new_figure
    >>> fig, ax = new_figure()
    >>> from thandle.explorer_model import explorer_views
    >>> ax = draw_region_marker(ax, explorer_views(3.0, 4.0))
    >>> [line.get_xydata()[0].tolist() for line in ax.get_lines()]
    [[3.0, 4.0]]
    """
    return _draw_region_marker(_axes("ax", ax, three_d=False), _views(views))


def _draw_region_marker(ax, views: ExplorerViews):
    """:func:`draw_region_marker` on checked arguments (a 2D Axes, an ExplorerViews)."""
    body = views.body
    _clear(ax)
    colour = AXIS_COLORS.get(body.intermediate, "white")
    label = (
        f"x{body.intermediate} intermediate"
        if body.intermediate
        else f"I{body.equal_pair[0]} = I{body.equal_pair[1]}"
    )
    _mark(
        *ax.plot(
            [body.a],
            [body.b],
            marker="o",
            markersize=11,
            markerfacecolor=colour,
            markeredgecolor=PALETTE["black"],
            markeredgewidth=2.0,
            linestyle="none",
            zorder=6,
        )
    )
    a_text = body.a + (0.3 if body.a < 0.7 * A_MAX else -0.3)
    _mark(
        ax.annotate(
            f"a = {body.a:.3g}, b = {body.b:.3g}\n{label}",
            xy=(body.a, body.b),
            xytext=(a_text, body.b + (0.4 if body.b < 0.85 * B_MAX else -0.9)),
            ha="left" if body.a < 0.7 * A_MAX else "right",
            fontsize="small",
            bbox={"boxstyle": "round", "facecolor": "white", "alpha": 0.85},
            zorder=7,
        )
    )
    return ax


def region_figure(views, figsize=(6.4, 4.2), dpi=72):
    """The (a, b) region map with a marker at the current handle.

    The map itself is the cached image of :func:`region_background`, shown in an
    Axes of its own that fills the figure; the marker is drawn on a transparent
    Axes laid exactly over the map's axes (the figure's first Axes). Both are
    ordinary Axes, so every display path (``savefig``, IPython's inline display
    with its tight bounding box, a canvas draw in the explorer) shows the same
    picture.

    Parameters
    ----------
    views : ExplorerViews
    figsize : (float, float), optional
        Width and height in inches.
    dpi : int, optional
        Pixels per inch.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from thandle.explorer_model import explorer_views
    >>> fig = region_figure(explorer_views(3.0, 4.0), figsize=(4.0, 3.0), dpi=50)
    >>> [float(x) for x in fig.axes[0].get_xlim()]
    [0.0, 10.0]
    """
    from matplotlib.figure import Figure

    views = _views(views)
    size = tuple(figsize)
    image, bounds = _background(size, dpi, 200)
    fig = Figure(figsize=size, dpi=dpi)
    ax = fig.add_axes(bounds, xlim=(0.0, A_MAX), ylim=(0.0, B_MAX))
    ax.set_axis_off()
    ax.patch.set_alpha(0.0)
    _show_background(fig, image)
    _draw_region_marker(ax, views)
    return fig


# --------------------------------------------------------------------------------------
# polhodes on the energy ellipsoid


def draw_polhode_view(ax, views, mesh=True):
    r"""Polhodes, separatrices, fixed points and the current trajectory on a 3D Axes.

    Coordinates are :math:`J_k/\sqrt{2T}` (kg^1/2 m), so the energy ellipsoid is
    :math:`\sum_k J_k^2/I_k = 1` whatever the spin.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
    views : ExplorerViews
    mesh : bool, optional
        Draw the ellipsoid as a light wire mesh.

    Returns
    -------
    Axes3D

    Examples
    --------
    >>> from thandle.plotting.style import new_figure
    >>> fig, ax = new_figure(projection="3d")
    >>> from thandle.explorer_model import explorer_views
    >>> ax = draw_polhode_view(ax, explorer_views(3.0, 4.0))
    >>> heading(ax).splitlines()[0]
    'polhodes; current trajectory in black'
    """
    return _draw_polhode_view(_axes("ax", ax, three_d=True), _views(views), mesh)


def _draw_polhode_view(ax, views: ExplorerViews, mesh: bool = True):
    """:func:`draw_polhode_view` on checked arguments (a 3D Axes, an ExplorerViews)."""
    body, motion = views.body, views.motion
    semi = np.sqrt(np.asarray(body.moments))
    reach = 1.05 * float(semi.max())

    def line(**style):
        return lambda: ax.plot([], [], [], **style)[0]

    angle = np.linspace(0.0, 2 * np.pi, 73)
    for k, artist in enumerate(
        _pool(ax, "ellipse", 3 if mesh else 0, line(color=PALETTE["sky"], linewidth=0.8, alpha=0.8))
    ):
        i, j = (m for m in range(3) if m != k)  # the principal ellipse in the plane of axes i, j
        points = np.zeros((angle.size, 3))
        points[:, i], points[:, j] = semi[i] * np.cos(angle), semi[j] * np.sin(angle)
        artist.set_data_3d(*points.T)
    curves = [
        (branch, encircled) for pair, encircled in zip(body.family, body.family_axes) for branch in pair
    ]
    for artist, (branch, encircled) in zip(
        _pool(ax, "family", len(curves), line(linewidth=1.1, alpha=0.85)), curves
    ):
        artist.set_data_3d(*branch.T)
        artist.set_color(AXIS_COLORS[encircled])
    for artist, circle in zip(
        _pool(
            ax,
            "separatrix",
            len(body.separatrices),
            line(color=PALETTE["black"], linewidth=1.0, linestyle="--", alpha=0.7),
        ),
        body.separatrices,
    ):
        artist.set_data_3d(*circle.T)
    for k, artist in enumerate(
        _pool(
            ax, "fixed", 3, line(marker="o", markersize=5, linestyle="none", markeredgecolor=PALETTE["black"])
        ),
        start=1,
    ):
        artist.set_data_3d(*np.asarray(body.fixed_points)[k - 1].T)
        artist.set_color(AXIS_COLORS[k])
        artist.set_markeredgecolor(PALETTE["black"])
    (path,) = _pool(ax, "trajectory", 1, line(color=PALETTE["black"], linewidth=2.6))
    path.set_data_3d(*np.asarray(motion.trajectory).T)
    (start,) = _pool(ax, "start", 1, line(color=PALETTE["black"], marker="o", markersize=5, linestyle="none"))
    start.set_data_3d(*np.asarray(motion.trajectory)[:1].T)
    texts = _pool(ax, "axis-label", 3, lambda: ax.text(0.0, 0.0, 0.0, "", fontsize="x-small"))
    for k, (artist, text) in enumerate(zip(_pool(ax, "axis", 3, line(linewidth=0.8)), texts), start=1):
        tip = np.zeros(3)  # body axes, labelled at their tips (tick labels would cost redraw time)
        tip[k - 1] = reach
        artist.set_data_3d(*np.array([-tip, tip]).T)
        artist.set_color(AXIS_COLORS[k])
        text.set_position_3d(1.08 * tip)
        text.set_text(f"J{k}/\u221a(2T)")
        text.set_color(AXIS_COLORS[k])
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-reach, reach)
    ax.set_box_aspect((1, 1, 1), zoom=1.4)
    ax.set_axis_off()
    _heading(
        ax, f"polhodes; current trajectory in black\n(semi-axes \u221aI, up to {semi.max():.3g} kg^1/2 m)"
    )
    return ax


def polhode_figure(views, figsize=(4.6, 4.2), dpi=72, elev=22.0, azim=35.0):
    r"""The energy ellipsoid (coordinates :math:`\mathbf J/\sqrt{2T}`, kg^1/2 m) with polhodes
    and the current trajectory.

    Parameters
    ----------
    views : ExplorerViews
    figsize : (float, float), optional
        Width and height in inches.
    dpi : int, optional
        Pixels per inch.
    elev, azim : float, optional
        Viewing angles (degrees).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from thandle.explorer_model import explorer_views
    >>> fig = polhode_figure(explorer_views(3.0, 4.0))
    >>> fig.axes[0].name
    '3d'
    """
    views = _views(views)
    fig, ax = new_figure(figsize=figsize, projection="3d")
    fig.set_dpi(dpi)
    ax.view_init(elev=elev, azim=azim)
    _draw_polhode_view(ax, views)
    return fig


# --------------------------------------------------------------------------------------
# omega(t)


def draw_omega_view(ax, views):
    """The body components of omega(t), the flips (vertical lines) and the time between them.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    views : ExplorerViews

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> from thandle.plotting.style import new_figure
    >>> fig, ax = new_figure()
    >>> from thandle.explorer_model import explorer_views
    >>> ax = draw_omega_view(ax, explorer_views(3.0, 4.0, axis=2, epsilon=0.01))
    >>> heading(ax)
    'flips every 24.23 s (predicted 24.23 s)'
    """
    return _draw_omega_view(_axes("ax", ax, three_d=False), _views(views))


def _draw_omega_view(ax, views: ExplorerViews):
    """:func:`draw_omega_view` on checked arguments (a 2D Axes, an ExplorerViews)."""
    motion = views.motion
    t, omega = np.asarray(motion.t), np.asarray(motion.omega)
    for k, artist in enumerate(_pool(ax, "omega", 3, lambda: ax.plot([], [], linewidth=1.4)[0]), start=1):
        artist.set_data(t, omega[:, k - 1])
        artist.set_color(AXIS_COLORS[k])
    flip_style = {"color": PALETTE["black"], "linewidth": 0.9, "linestyle": ":"}
    for artist, time in zip(
        _pool(ax, "flip", len(motion.flip_times), lambda: ax.axvline(0.0, **flip_style)), motion.flip_times
    ):
        artist.set_xdata([time, time])
    _pool(ax, "zero", 1, lambda: ax.axhline(0.0, color=PALETTE["black"], linewidth=0.5))
    # a key in the corner instead of a legend, which costs more to draw than all the lines
    key = [(f"\u03c9{chr(0x2080 + k)}", AXIS_COLORS[k]) for k in (1, 2, 3)] + [
        ("\u22ee flip", PALETTE["black"])
    ]
    texts = _pool(
        ax,
        "key",
        len(key),
        lambda: ax.text(0.0, 0.03, "", transform=ax.transAxes, fontsize="small", va="bottom", ha="left"),
    )
    for index, (text, (label, colour)) in enumerate(zip(texts, key)):
        text.set_position((0.70 + 0.065 * index, 0.03))
        text.set_text(label)
        text.set_color(colour)
    ax.set_xlim(0.0, float(t[-1]))
    top = 1.1 * max(float(np.abs(omega).max()), 1e-12)
    ax.set_ylim(-top, top)
    ax.xaxis.set_major_locator(MaxNLocator(5))
    ax.yaxis.set_major_locator(MaxNLocator(3))
    ax.set_xlabel("t (s)", fontsize="small")
    ax.set_ylabel("body \u03c9\u2096 (rad/s)", fontsize="small")
    ax.tick_params(labelsize="x-small")
    if motion.kind == "unstable":
        title = f"flips every {motion.flip_interval:.4g} s (predicted {motion.predicted_interval:.4g} s)"
    elif motion.kind == "stable":
        title = f"spin about x{motion.axis} is stable: it wobbles, no flips"
    else:
        title = f"x{motion.axis} has the same moment as another axis: no flips"
    _heading(ax, title)
    return ax


def omega_figure(views, figsize=(6.4, 3.0), dpi=72):
    """omega(t) of the current motion, with the flips and the time between them.

    Parameters
    ----------
    views : ExplorerViews
    figsize : (float, float), optional
        Width and height in inches.
    dpi : int, optional
        Pixels per inch.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from thandle.explorer_model import explorer_views
    >>> fig = omega_figure(explorer_views(3.0, 4.0, axis=1))
    >>> heading(fig.axes[0])
    'spin about x1 is stable: it wobbles, no flips'
    """
    views = _views(views)
    size = tuple(figsize)
    fig, ax = new_figure(figsize=size)
    fig.set_dpi(dpi)
    _draw_omega_view(ax, views)
    return fig


# --------------------------------------------------------------------------------------
# the no-kernel counterpart: an animation that sweeps b


def sweep_animation(b_values, a=3.0, axis=2, epsilon=0.01, figsize=(8.0, 3.6), dpi=60, fps=4):
    """An animation whose frames sweep the crossbar length b: region map and polhodes side by side.

    Each frame is the explorer at ``(a, b)`` for one value of ``b``: the marker
    on the region map moves, and the polhodes and the current trajectory change.
    Render it with :func:`thandle.plotting.animation.animation_html` for a page that
    works without a kernel (its frame slider is the b slider).

    Parameters
    ----------
    b_values : array_like, shape (n,)
        The values of b = H2 / R, positive, at most :data:`B_MAX` (the map's window); n >= 2.
    a : float, optional
        H1 / R, positive, at most :data:`A_MAX`.
    axis : {1, 2, 3}, optional
        The axis spun about.
    epsilon : float, optional
        The tip of the initial spin, ``0 < epsilon < 1``.
    figsize : (float, float), optional
        Width and height in inches.
    dpi : int, optional
        Pixels per inch of each frame.
    fps : int, optional
        Frames per second when played.

    Returns
    -------
    matplotlib.animation.FuncAnimation
        With the attribute ``sweep_b``, the value of b of each frame.

    Examples
    --------
    >>> from thandle.plotting.animation import animation_html
    >>> anim = sweep_animation([1.0, 4.0], dpi=20)
    >>> anim.sweep_b.tolist()
    [1.0, 4.0]
    >>> animation_html(anim, alt="b sweeps from 1 to 4.").count(";base64,")
    2
    """
    from matplotlib.animation import FuncAnimation
    from matplotlib.figure import Figure

    b_values = real_array("b_values", b_values, shape=(None,))
    if b_values.size < 2 or np.any(b_values <= 0) or np.any(b_values > B_MAX):
        raise ValueError(f"b_values must hold at least two values in (0, {B_MAX:g}], got {b_values!r}")
    a = positive_number("a", a)
    if a > A_MAX:
        raise ValueError(f"a must be at most {A_MAX:g} (the map's window), got {a!r}")
    axis, epsilon, spin = check_spin(axis, epsilon, model_kernel.SPIN)
    R = SLIDERS["R"][3]  # the explorer's starting radius, cm
    size = tuple(figsize)
    fps = count("fps", fps)

    width, height = size
    map_size = (0.56 * width, height)
    image, (left, bottom, w, h) = _background(map_size, dpi, 160)
    fig = Figure(figsize=size, dpi=dpi)
    scale_x, scale_y = _background_fraction(fig, image)
    overlay = fig.add_axes(
        (left * scale_x, bottom * scale_y, w * scale_x, h * scale_y), xlim=(0.0, A_MAX), ylim=(0.0, B_MAX)
    )
    overlay.set_axis_off()
    overlay.patch.set_alpha(0.0)
    _show_background(fig, image)
    ax3d = fig.add_axes((0.56, 0.0, 0.44, 0.86), projection="3d")
    ax3d.view_init(elev=22.0, azim=35.0)

    def draw(index):
        views = model_kernel.explorer_views(a, float(b_values[index]), R, axis, epsilon, spin)
        _draw_region_marker(overlay, views)
        _draw_polhode_view(ax3d, views)
        return []

    draw(0)
    anim = FuncAnimation(fig, draw, frames=len(b_values), interval=1000.0 / fps, blit=False, repeat=True)
    anim.sweep_b = b_values
    return anim
