"""Drawings of the T-handle and maps of its intermediate axis over the ratios (a, b).

:func:`handle_cylinders` gives the two cylinders as arrays (centre, axis,
radius, length), :func:`handle_outline` their outlines in a side view, and
:func:`draw_handle` draws those outlines with the body axes and the centre of
mass on a given Axes. :func:`handle_views_figure` shows a handle from the front
and the side; :func:`intermediate_axis_figure` colours the (a, b) plane by the
intermediate axis, draws the exact boundaries where two moments are equal, and
places a small drawing of the handle in each region.

Examples
--------
>>> from thandle import THandle
>>> fig = handle_views_figure(THandle(1, 3, 1, 4))
>>> len(fig.axes)
2
"""

from __future__ import annotations

import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Polygon

from .._validation import choice, count, fraction, positive_array, positive_number, real_array
from ..bodies import THandle, check_handle
from .style import AXIS_COLORS, PALETTE, new_figure

__all__ = [
    "handle_cylinders",
    "handle_outline",
    "draw_handle",
    "handle_views_figure",
    "intermediate_axis_figure",
    "region_handles_figure",
]

#: The three side views, each (horizontal body axis, vertical body axis), both 1-based.
VIEWS = {"front": (2, 3), "side": (1, 3), "top": (1, 2)}


def handle_cylinders(handle):
    """The handle's two cylinders as arrays, in body coordinates (origin at the stem's foot).

    Parameters
    ----------
    handle : thandle.THandle

    Returns
    -------
    tuple of dict
        ``(stem, crossbar)``, each with ``center`` (3,), unit ``axis`` (3,),
        ``radius`` and ``length`` (length units). Apply a rotation to these to
        draw the body in space.

    Examples
    --------
    >>> stem, bar = handle_cylinders(THandle(1, 3, 1, 4))
    >>> stem["center"], bar["axis"], bar["length"]
    (array([0. , 0. , 1.5]), array([0., 1., 0.]), 4.0)
    """
    return _cylinders(check_handle("handle", handle))


def _cylinders(handle):
    """The dicts of :func:`handle_cylinders`, from the handle's own :attr:`THandle.cylinders`."""
    return tuple(
        {"center": np.array(c.center), "axis": c.direction, "radius": c.radius, "length": c.height}
        for c in handle.cylinders
    )


def _cylinder_silhouette(cylinder, horizontal, vertical, n=64):
    """Outline of a cylinder seen along the third axis: a rectangle, or a circle when seen end on."""
    center = cylinder["center"][[horizontal, vertical]]
    axis = cylinder["axis"][[horizontal, vertical]]
    if np.allclose(axis, 0):  # axis along the line of sight
        angle = np.linspace(0, 2 * np.pi, n)
        return center + cylinder["radius"] * np.column_stack([np.cos(angle), np.sin(angle)])
    across = np.array([-axis[1], axis[0]])
    half_length, radius = cylinder["length"] / 2, cylinder["radius"]
    corners = [(-1, -1), (1, -1), (1, 1), (-1, 1), (-1, -1)]
    return np.array([center + s * half_length * axis + t * radius * across for s, t in corners])


def handle_outline(handle, view="front"):
    """Outlines of the stem and the crossbar, and the centre of mass, in one side view.

    Parameters
    ----------
    handle : thandle.THandle
    view : {"front", "side", "top"}
        ``"front"`` looks along x1 (x2 across, x3 up; x1 points at the
        viewer), ``"side"`` along x2 (x1 across, x3 up; x2 points away from
        the viewer), ``"top"`` down along x3 (x1 across, x2 up; x3 points at the viewer).

    Returns
    -------
    dict
        ``stem`` and ``crossbar``: closed polygons, arrays (n, 2) (length units);
        ``center_of_mass``: array (2,); ``axes``: the (horizontal, vertical) body axes.

    Examples
    --------
    >>> outline = handle_outline(THandle(1, 3, 1, 4), "front")
    >>> outline["crossbar"][:4]
    array([[-2.,  3.],
           [ 2.,  3.],
           [ 2.,  5.],
           [-2.,  5.]])
    >>> outline["center_of_mass"].round(4)
    array([0.    , 2.9286])
    """
    handle = check_handle("handle", handle)
    return _outline(handle, choice("view", view, tuple(VIEWS)))


def _outline(handle, view):
    horizontal, vertical = (axis - 1 for axis in VIEWS[view])
    stem, crossbar = _cylinders(handle)
    return {
        "stem": _cylinder_silhouette(stem, horizontal, vertical),
        "crossbar": _cylinder_silhouette(crossbar, horizontal, vertical),
        "center_of_mass": handle.center_of_mass[[horizontal, vertical]],
        "axes": VIEWS[view],
    }


def draw_handle(
    ax,
    handle,
    view="front",
    origin=(0.0, 0.0),
    scale=1.0,
    body_axes=True,
    center_of_mass=True,
    labels=True,
    color=None,
):
    """Draw a handle in a side view on ``ax``, with its body axes through the centre of mass.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    handle : thandle.THandle
    view : {"front", "side", "top"}
        See :func:`handle_outline`.
    origin : (float, float)
        Where the centre of mass is drawn, in the data coordinates of ``ax``.
    scale : float
        Data units per length unit of the handle.
    body_axes, center_of_mass, labels : bool
        Draw the two body axes in the view plane (coloured as in every figure),
        the centre of mass, and the axis labels.
    color : str, optional
        Fill colour of the cylinders; grey by default.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> from thandle.plotting.style import new_figure
    >>> fig, ax = new_figure()
    >>> ax = draw_handle(ax, THandle(1, 3, 1, 4), view="side")
    >>> len(ax.patches)
    2
    """
    if not hasattr(ax, "add_patch") or not hasattr(ax, "annotate"):
        raise TypeError(f"ax must be a matplotlib Axes, got {ax!r}")
    handle = check_handle("handle", handle)
    view = choice("view", view, tuple(VIEWS))
    origin = real_array("origin", origin, shape=(2,))
    scale = positive_number("scale", scale)
    return _draw_handle(ax, handle, view, origin, scale, body_axes, center_of_mass, labels, color)


def _draw_handle(ax, handle, view, origin, scale, body_axes, center_of_mass, labels, color):
    """:func:`draw_handle` on checked arguments (the figures below call it)."""
    origin = np.asarray(origin, dtype=float)
    fill = color or "#BBBBBB"
    outline = _outline(handle, view)
    com = outline["center_of_mass"]

    def place(points):
        return origin + scale * (np.asarray(points) - com)

    # Draw the part nearer the viewer last: in the top view the crossbar hides the stem.
    order = ("stem", "crossbar")
    for part in order:
        ax.add_patch(
            Polygon(
                place(outline[part]),
                closed=True,
                facecolor=fill,
                edgecolor=PALETTE["black"],
                linewidth=1.0,
                zorder=2,
            )
        )
    if body_axes:
        extent = scale * 0.6 * handle.extent
        for number, direction in zip(outline["axes"], ((1, 0), (0, 1))):
            tip = origin + extent * np.asarray(direction, dtype=float)
            ax.annotate(
                "",
                xy=tip,
                xytext=origin,
                arrowprops={"arrowstyle": "-|>", "color": AXIS_COLORS[number], "lw": 1.5},
                zorder=3,
            )
            if labels:
                ax.annotate(
                    f"$x_{number}$",
                    xy=tip,
                    xytext=(4, 4),
                    textcoords="offset points",
                    color=AXIS_COLORS[number],
                    zorder=3,
                )
        if labels:
            hidden = ({1, 2, 3} - set(outline["axes"])).pop()
            unit = np.eye(3)
            toward_viewer = (
                np.cross(unit[outline["axes"][0] - 1], unit[outline["axes"][1] - 1])[hidden - 1] > 0
            )
            where = "out of page" if toward_viewer else "into page"
            ax.annotate(
                f"$x_{hidden}$ {where}",
                xy=origin,
                xytext=(-6, -14),
                textcoords="offset points",
                color=AXIS_COLORS[hidden],
                ha="right",
                fontsize="small",
                zorder=3,
            )
    if center_of_mass:
        ax.plot(
            *origin,
            marker="o",
            markersize=6,
            markerfacecolor="white",
            markeredgecolor=PALETTE["black"],
            zorder=4,
            linestyle="none",
        )
    return ax


def handle_views_figure(handle, figsize=(7.0, 4.0)):
    """A handle seen from the front (along x1) and from the side (along x2).

    The origin of each panel's coordinates is the foot of the stem, as in the
    source's frame; the open circle marks the centre of mass (0, 0, C3).

    Parameters
    ----------
    handle : thandle.THandle
    figsize : (float, float)
        Width and height in inches.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = handle_views_figure(THandle(1, 3, 1, 4))
    >>> [ax.get_xlabel() for ax in fig.axes]
    ['$x_2$ (length units)', '$x_1$ (length units)']
    """
    handle = check_handle("handle", handle)
    fig, axes = new_figure(1, 2, figsize=figsize)
    c3 = float(handle.center_of_mass[2])
    titles = {"front": "front view (along $x_1$)", "side": "side view (along $x_2$)"}
    for ax, view in zip(axes, ("front", "side")):
        _draw_handle(ax, handle, view, (0.0, c3), 1.0, True, True, True, None)
        horizontal, vertical = VIEWS[view]
        ax.set_xlabel(f"$x_{horizontal}$ (length units)")
        ax.set_ylabel(f"$x_{vertical}$ (length units)")
        ax.set_title(titles[view])
        ax.set_aspect("equal")
        span = 0.75 * handle.extent + 0.5
        ax.set_xlim(-span, span)
        ax.set_ylim(-0.5, handle.H1 + 2 * handle.R2 + 0.2 * span + 0.5)
        ax.annotate(
            f"$C_3$ = {c3:.3f}", xy=(0, c3), xytext=(8, -14), textcoords="offset points", fontsize="small"
        )
    return fig


def _boundary_functions():
    """The polynomials whose zero sets are the boundaries Ii = Ij, as numpy functions of (a, b)."""
    import sympy as sp

    from ..boundaries import equal_moment_conditions
    from ..symbolic import symbols

    s = symbols()
    return {name: sp.lambdify((s.a, s.b), poly, "numpy") for name, poly in equal_moment_conditions().items()}


_BOUNDARY_STYLES = {
    "I1-I2": {"color": PALETTE["black"], "linestyles": "solid", "label": "$I_1 = I_2$ ($b = \\sqrt{3}$)"},
    "I1-I3": {"color": PALETTE["black"], "linestyles": "dashed", "label": "$I_1 = I_3$"},
    "I2-I3": {"color": PALETTE["black"], "linestyles": "dotted", "label": "$I_2 = I_3$"},
}


def intermediate_axis_figure(
    a_max=10.0,
    b_max=10.0,
    n=400,
    boundaries=True,
    sketch_points=None,
    sketch_size=0.22,
    asymptote=False,
    figsize=(6.4, 5.0),
):
    """Which axis is intermediate for handles with R1 = R2, over 0 < a < a_max, 0 < b < b_max.

    Each pixel is coloured by :func:`thandle.stability.intermediate_axis_map`
    (x1 blue, x2 vermillion, x3 green). The boundaries are the zero sets of the
    exact polynomials of :func:`thandle.boundaries.equal_moment_conditions`,
    contoured on a grid four times finer than the colours.

    Parameters
    ----------
    a_max, b_max : float
        The window (a = H1/R, b = H2/R).
    n : int
        Pixels along each side (at least 10).
    boundaries : bool
        Draw the curves I1 = I2, I1 = I3, I2 = I3.
    sketch_points : array_like (k, 2), optional
        Points (a, b) at which to place a small front view of that handle;
        None for none.
    sketch_size : float
        Size of each sketch as a fraction of the window (0 < size < 1).
    asymptote : bool
        Also draw the straight line b = c a + d that the I2 = I3 boundary
        approaches for large a (:func:`thandle.boundaries.boundary_asymptote`).
    figsize : (float, float)
        Width and height in inches.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = intermediate_axis_figure(a_max=2, b_max=0.1, n=50)
    >>> fig.axes[0].get_xlabel()
    '$a = H_1/R$'
    """
    from .._kernels.stability import intermediate_axis_map

    a_max = positive_number("a_max", a_max)
    b_max = positive_number("b_max", b_max)
    n = count("n", n, 10)
    points = (
        np.empty((0, 2))
        if sketch_points is None
        else positive_array("sketch_points", sketch_points, (None, 2))
    )
    sketch_size = fraction("sketch_size", sketch_size)

    fig, ax = new_figure(figsize=figsize)
    a = (np.arange(n) + 0.5) * a_max / n
    b = (np.arange(n) + 0.5) * b_max / n
    regions = intermediate_axis_map(a[None, :], b[:, None])  # positive: from a_max, b_max
    cmap = ListedColormap(["white", AXIS_COLORS[1], AXIS_COLORS[2], AXIS_COLORS[3]])
    ax.imshow(
        regions,
        origin="lower",
        extent=(0, a_max, 0, b_max),
        cmap=cmap,
        vmin=-0.5,
        vmax=3.5,
        aspect="auto",
        alpha=0.45,
        interpolation="nearest",
    )
    handles = [Patch(facecolor=AXIS_COLORS[k], alpha=0.45, label=f"$x_{k}$ intermediate") for k in (1, 2, 3)]
    if boundaries:
        fine_a = np.linspace(a_max * 1e-4, a_max, 4 * n)
        fine_b = np.linspace(b_max * 1e-4, b_max, 4 * n)
        grid_a, grid_b = np.meshgrid(fine_a, fine_b)
        for name, function in _boundary_functions().items():
            values = np.broadcast_to(function(grid_a, grid_b), grid_a.shape)
            if values.min() < 0 < values.max():
                style = _BOUNDARY_STYLES[name]
                ax.contour(
                    grid_a,
                    grid_b,
                    values,
                    levels=[0.0],
                    colors=style["color"],
                    linestyles=style["linestyles"],
                    linewidths=1.2,
                )
                handles.append(
                    Line2D([], [], color=style["color"], linestyle=style["linestyles"], label=style["label"])
                )
    if asymptote:
        from ..boundaries import boundary_asymptote

        line = boundary_asymptote()
        slope, intercept = float(line["slope"]), float(line["intercept"])
        ends = np.array([0.0, a_max])
        ax.plot(ends, slope * ends + intercept, color=PALETTE["purple"], linewidth=1.5, linestyle="dashdot")
        handles.append(
            Line2D(
                [],
                [],
                color=PALETTE["purple"],
                linestyle="dashdot",
                label=f"asymptote $b = {slope:.3f}\\,a + {intercept:.3f}$",
            )
        )
    for (a_point, b_point), axis in zip(points, intermediate_axis_map(*points.T).tolist()):
        width, height = sketch_size * a_max, sketch_size * b_max
        inset = ax.inset_axes(
            (a_point - width / 2, b_point - height / 2, width, height), transform=ax.transData
        )
        sketch = THandle.from_ratios(float(a_point), float(b_point))
        colour = AXIS_COLORS.get(axis, "#BBBBBB")
        _draw_handle(inset, sketch, "front", (0.0, 0.0), 1.0, False, True, False, colour)
        extent = 0.6 * sketch.extent
        inset.set_xlim(-extent, extent)
        inset.set_ylim(-extent, extent)
        inset.set_aspect("equal")
        inset.set_xticks([])
        inset.set_yticks([])
        inset.patch.set_alpha(0.85)
        inset.set_title(f"a={a_point:g}, b={b_point:g}", fontsize="x-small", pad=1)
    ax.set_xlim(0, a_max)
    ax.set_ylim(0, b_max)
    ax.set_xlabel("$a = H_1/R$")
    ax.set_ylabel("$b = H_2/R$")
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small", frameon=False)
    return fig


def region_handles_figure(points, figsize=None):
    r"""Front views of handles with R1 = R2 = 1 at given ratios (a, b), one panel each.

    Each panel is titled with (a, b) and the intermediate axis there, and the
    handle is filled with that axis's colour. All panels share one length scale.

    Parameters
    ----------
    points : array_like (k, 2)
        Ratios (a, b), positive.
    figsize : (float, float), optional
        Width and height in inches; by default 2 inches per panel.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = region_handles_figure([(5, 0.8), (7, 4)])
    >>> [ax.get_title() for ax in fig.axes]
    ['a = 5, b = 0.8\n$x_1$ intermediate', 'a = 7, b = 4\n$x_2$ intermediate']
    """
    from .._kernels.stability import intermediate_axis_map

    points = positive_array("points", points, shape=(None, 2))
    if len(points) == 0:
        raise ValueError(f"points must be a non-empty list of positive (a, b), got {points!r}")
    if figsize is None:
        figsize = (2.0 * len(points), 2.8)
    fig, axes = new_figure(1, len(points), figsize=figsize)
    axes = np.atleast_1d(axes)
    handles = [THandle.from_ratios(float(a), float(b)) for a, b in points]
    reach = max(0.55 * h.extent for h in handles)
    for ax, handle, (a, b), axis in zip(axes, handles, points, intermediate_axis_map(*points.T).tolist()):
        colour = AXIS_COLORS.get(axis, "#BBBBBB")
        _draw_handle(ax, handle, "front", (0.0, 0.0), 1.0, False, True, False, colour)
        name = f"$x_{axis}$ intermediate" if axis else "degenerate"
        ax.set_title(f"a = {a:g}, b = {b:g}\n{name}", fontsize="small")
        ax.set_xlim(-reach, reach)
        ax.set_ylim(-reach, reach)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    return fig
