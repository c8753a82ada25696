r"""The body spinning in space, as HTML animations that play without a kernel.

:func:`spin_funcanimation` draws the handle (its faces from
:func:`thandle.animation.handle_faces`) frame by frame in the display frame of
:func:`thandle.animation.space_motion`, next to a trace of the body-frame
omega(t); :func:`spin_animation` renders it to a self-contained piece of HTML
with matplotlib's ``to_jshtml``, made to work offline: the font-awesome
stylesheet matplotlib links from a CDN is removed (the buttons get plain text
symbols), the frame image gets alt text, and the element ids are derived from
the content, so the same call gives the same HTML.

Examples
--------
>>> from thandle import THandle
>>> html = spin_animation(THandle(1, 3, 1, 4), [0.05, 1.0, 0.0], duration=4.0, frames=3, dpi=30)
>>> html.count("data:image/jpeg;base64"), "http" in html
(3, False)
"""

from __future__ import annotations

import hashlib
import html as html_lib
import math
import re
import tempfile
from pathlib import Path

import matplotlib
import numpy as np
from matplotlib.animation import Animation, FuncAnimation, HTMLWriter
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import to_rgba
from matplotlib.figure import Figure
from matplotlib.image import FigureImage
from matplotlib.transforms import IdentityTransform
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from .._kernels.animation import handle_faces, space_motion
from .._validation import body_axis, choice, count, nonzero_vector3, positive_number, text
from ..animation import SpaceMotion
from ..bodies import THandle, check_handle
from ._frames import FrameCanvas
from .style import AXIS_COLORS, PALETTE

__all__ = ["spin_funcanimation", "animation_html", "spin_animation"]

#: Largest size of one animation's HTML, bytes (the book's budget).
MAX_HTML_BYTES = 2_000_000
_JPEG_QUALITY = 75

_GLYPHS = {  # font-awesome icon -> plain text, so the controls need no web font
    "fa-minus": "\u2212",
    "fa-fast-backward": "|\u25c0",
    "fa-step-backward": "\u25c0|",
    "fa-play fa-flip-horizontal": "\u25c0",
    "fa-pause": "||",
    "fa-play": "\u25b6",
    "fa-step-forward": "|\u25b6",
    "fa-fast-forward": "\u25b6|",
    "fa-plus": "+",
}


# --------------------------------------------------------------------------------------
# drawing helpers (module-private)


def _shade(corners: np.ndarray, colors: np.ndarray, light: np.ndarray) -> np.ndarray:
    """Lambert shading: each face's colour scaled by how much its outer normal faces the light.

    ``corners`` (shape (faces, 3, 3)) holds the first three vertices of each face, in order.
    """
    normal = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    norm = np.linalg.norm(normal, axis=1)
    lit = np.zeros(len(normal))
    np.divide(np.abs(np.vecdot(normal, light)), norm, out=lit, where=norm > 0)
    out = np.ones((len(normal), 4))
    out[:, :3] = colors[:, :3] * (0.45 + 0.55 * lit)[:, None]
    return out


def _padded(faces: list[np.ndarray]) -> np.ma.MaskedArray:
    """The polygons ``faces`` (each shape (n_k, 3)) as one array (faces, max n_k, 3), the padding masked.

    :class:`~mpl_toolkits.mplot3d.art3d.Poly3DCollection` pads a list of polygons with
    different numbers of vertices itself, with uninitialised memory, and projects the
    padding too: huge garbage values there make numpy warn "overflow encountered in dot"
    (matplotlib issue #32272). Handed an array, it uses this one, with finite (zero) padding
    and the same mask, so it draws the same polygons.
    """
    size = max(len(face) for face in faces)
    data = np.zeros((len(faces), size, 3))
    mask = np.ones(data.shape, dtype=bool)
    for index, face in enumerate(faces):
        data[index, : len(face)] = face
        mask[index, : len(face)] = False
    return np.ma.MaskedArray(data, mask=mask)


class _Backdrop(FigureImage):
    """A :class:`~matplotlib.image.FigureImage` that never changes.

    What it hands the renderer (the image resampled to the output's pixels) is computed
    once for each resolution it is drawn at, not again at every frame.
    """

    _made = None

    def make_image(self, renderer, magnification=1.0, unsampled=False):
        key = (renderer.dpi, renderer.get_canvas_width_height(), magnification, unsampled)
        if self._made is None or self._made[0] != key:
            self._made = (key, super().make_image(renderer, magnification, unsampled))
        return self._made[1]


def spin_funcanimation(
    handle,
    omega0,
    duration,
    frames=80,
    fps=12,
    dpi=80,
    figsize=(6.4, 3.0),
    elev=12.0,
    azim=-60.0,
    mark_axis=None,
):
    r"""The handle spinning in space, as a :class:`matplotlib.animation.FuncAnimation`.

    Left: the two cylinders in the display frame of :func:`thandle.animation.space_motion`, with the
    angular momentum :math:`\mathbf J` as a fixed black arrow (up), the body axis
    x2 as a vermillion arrow and the crossbar's +x2 end disc in the same colour.
    Right: the body components of omega(t) over the whole duration, with a marker
    at the current time; each sign change of :math:`\omega_2` is a flip.

    Parameters
    ----------
    handle : thandle.THandle
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s), not zero.
    duration : float
        Simulated time shown (s), positive.
    frames : int, optional
        Number of frames (at least 2), equally spaced from 0 to ``duration``.
    fps : int, optional
        Frames per second when played (at least 1).
    dpi : int, optional
        Resolution of each frame (at least 10).
    figsize : (float, float), optional
        Width and height in inches.
    elev, azim : float, optional
        Viewing angles of the 3D panel (degrees).
    mark_axis : {None, 1, 3}, optional
        Also draw this body axis, a line through the centre of mass in its colour
        with a dot at its + end (x3, along the stem, is the handle about which the
        tennis-racket twist turns the body).

    Returns
    -------
    matplotlib.animation.FuncAnimation
        Its figure is a plain :class:`matplotlib.figure.Figure` (not pyplot's), on an Agg
        canvas that draws when a frame is saved (``draw_idle`` draws nothing).

    Examples
    --------
    >>> anim = spin_funcanimation(THandle(1, 3, 1, 4), [0.05, 1.0, 0.0], 4.0, frames=3, dpi=30)
    >>> anim.spin_times
    array([0., 2., 4.])
    >>> animation_html(anim, alt="A T-handle spinning.").count("data:image/jpeg")
    3
    """
    handle = check_handle("handle", handle)
    w0 = nonzero_vector3("omega0", omega0)
    duration = positive_number("duration", duration)
    frames = count("frames", frames, 2)
    fps = count("fps", fps, 1)
    if mark_axis is not None:
        mark_axis = body_axis("mark_axis", mark_axis)
    return _spin_funcanimation(handle, w0, duration, frames, fps, dpi, figsize, elev, azim, mark_axis)


def _spin_funcanimation(handle: THandle, w0, duration, frames, fps, dpi, size, elev, azim, mark_axis=None):
    t = np.linspace(0.0, duration, frames)
    trace_t = np.linspace(0.0, duration, max(400, 4 * frames))
    times = np.union1d(t, trace_t)
    motion = SpaceMotion(times, *space_motion(handle, w0, times))
    frame_index = np.searchsorted(motion.t, t)
    faces, labels = handle_faces(handle, 20)
    faces = _padded(faces)
    vertices = faces.data.reshape(-1, 3)  # every face's vertices, the padding included
    grey, x2_colour = np.array(to_rgba("#BBBBBB")), np.array(to_rgba(AXIS_COLORS[2]))
    base = np.array([x2_colour if label == "crossbar +x2" else grey for label in labels])
    extent = 0.6 * handle.extent

    # The omega(t) panel does not change: it is drawn once, on a figure of its own, and
    # pasted in as an image, so that each frame redraws only what moves (the text of
    # its ticks and legend would otherwise dominate the rendering time).
    trace_rect = (0.62, 0.2, 0.36, 0.64)
    static = Figure(figsize=size, dpi=dpi)
    ax = static.add_axes(trace_rect)
    for k in (1, 2, 3):
        ax.plot(
            motion.t, motion.omega[:, k - 1], color=AXIS_COLORS[k], lw=1.2, label=f"\u03c9{chr(0x2080 + k)}"
        )
    ax.axhline(0.0, color=PALETTE["black"], lw=0.5)
    ax.set_xlim(0.0, duration)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("body \u03c9\u2096 (rad/s)")
    ax.tick_params(labelsize="small")
    ax.legend(
        loc="upper center",
        bbox_to_anchor=(0.5, 1.25),
        ncols=3,
        fontsize="small",
        frameon=False,
        handlelength=1.2,
        columnspacing=1.0,
    )
    canvas = FigureCanvasAgg(static)
    canvas.draw()
    background = np.asarray(canvas.buffer_rgba()).copy()

    fig = Figure(figsize=size, dpi=dpi)
    FrameCanvas(fig)
    backdrop = _Backdrop(fig, origin="upper", zorder=-1)  # what fig.figimage(background) adds
    backdrop.set_data(background)
    backdrop.set_transform(IdentityTransform())
    fig.add_artist(backdrop)
    overlay = fig.add_axes(trace_rect, xlim=ax.get_xlim(), ylim=ax.get_ylim())
    overlay.set_axis_off()
    overlay.patch.set_alpha(0.0)
    ax3d = fig.add_axes((0.0, 0.0, 0.5, 0.92), projection="3d")
    ax3d.patch.set_alpha(0.0)
    ax3d.computed_zorder = False  # J and x2 arrows stay in front of the body
    ax3d.set_proj_type("ortho")
    ax3d.view_init(elev=elev, azim=azim)
    ax3d.set_xlim(-extent, extent)
    ax3d.set_ylim(-extent, extent)
    ax3d.set_zlim(-extent, extent)
    ax3d.set_box_aspect((1, 1, 1), zoom=1.15)
    ax3d.set_axis_off()
    view = np.array(
        [
            math.cos(math.radians(elev)) * math.cos(math.radians(azim)),
            math.cos(math.radians(elev)) * math.sin(math.radians(azim)),
            math.sin(math.radians(elev)),
        ]
    )
    light = view + np.array([0.0, 0.0, 0.6])
    light /= np.linalg.norm(light)
    body = Poly3DCollection([], edgecolor="none", linewidth=0.0, zorder=1)
    ax3d.add_collection3d(body)
    ax3d.plot([0, 0], [0, 0], [0, 1.05 * extent], color=PALETTE["black"], lw=2.0, zorder=3)
    ax3d.plot([0], [0], [1.05 * extent], marker="^", color=PALETTE["black"], markersize=7, zorder=3)
    ax3d.text(0.08 * extent, 0.0, 1.05 * extent, "J", color=PALETTE["black"], fontweight="bold", zorder=4)
    (x2_line,) = ax3d.plot([], [], [], color=AXIS_COLORS[2], lw=2.0, zorder=2)
    (x2_tip,) = ax3d.plot([], [], [], marker="o", color=AXIS_COLORS[2], markersize=4, zorder=2)
    marked = None
    if mark_axis is not None and mark_axis != 2:
        marked = ax3d.plot([], [], [], color=AXIS_COLORS[mark_axis], lw=2.0, zorder=2)[0]
        marked_tip = ax3d.plot([], [], [], marker="o", color=AXIS_COLORS[mark_axis], markersize=4, zorder=2)[
            0
        ]
        marked_length = 0.5 * handle.H1 + 0.5 * extent
    title = fig.text(0.25, 0.97, "", ha="center", va="top")
    cursor = overlay.axvline(0.0, color=PALETTE["black"], lw=0.8)
    (dot,) = overlay.plot([], [], "o", color=AXIS_COLORS[2], markersize=4)

    def draw(i: int):
        row = frame_index[i]
        rotation = motion.rotation[row]
        placed = rotation.apply(vertices).reshape(faces.shape)
        body.set_verts(np.ma.MaskedArray(placed, mask=faces.mask))
        body.set_facecolor(_shade(placed[:, :3], base, light))
        tip = rotation.apply([0.0, 0.6 * handle.H2 + 0.4 * extent, 0.0])
        x2_line.set_data_3d([0.0, tip[0]], [0.0, tip[1]], [0.0, tip[2]])
        x2_tip.set_data_3d([tip[0]], [tip[1]], [tip[2]])
        cursor.set_xdata([t[i], t[i]])
        dot.set_data([t[i]], [motion.omega[row, 1]])
        title.set_text(f"t = {t[i]:5.1f} s   (J fixed, up)")
        if marked is not None:
            end = rotation.apply(marked_length * np.eye(3)[mark_axis - 1])
            marked.set_data_3d([-end[0], end[0]], [-end[1], end[1]], [-end[2], end[2]])
            marked_tip.set_data_3d([end[0]], [end[1]], [end[2]])
            return body, x2_line, x2_tip, marked, marked_tip, cursor, dot, title
        return body, x2_line, x2_tip, cursor, dot, title

    anim = FuncAnimation(fig, draw, frames=frames, interval=1000.0 / fps, blit=False, repeat=True)
    anim.spin_times = t  # the simulated time of each frame (s)
    anim.spin_fps = fps
    anim.spin_motion = motion
    return anim


def animation_html(anim, alt, fps=12, frame_format="jpeg") -> str:
    """Render an animation to self-contained HTML that plays offline, with alt text.

    Writes the animation with matplotlib's :class:`~matplotlib.animation.HTMLWriter`
    (what :meth:`~matplotlib.animation.Animation.to_jshtml` uses: frames embedded as
    base64 images, a JavaScript player with a frame slider and buttons), then

    * removes the ``<link>`` to the font-awesome stylesheet on a CDN and gives the
      buttons plain text symbols (their ``title`` and ``aria-label`` stay);
    * puts ``alt`` on the frame image;
    * replaces matplotlib's random element id by a hash of the content.

    Parameters
    ----------
    anim : matplotlib.animation.Animation
    alt : str
        Text alternative for the animation: what it shows, in words.
    fps : int, optional
        Playback frames per second.
    frame_format : {"jpeg", "png"}, optional
        Image format of the frames: JPEG (quality 75) is about half the size of PNG.

    Returns
    -------
    str
        HTML, at most :data:`MAX_HTML_BYTES` long.

    Raises
    ------
    ValueError
        If the HTML would exceed :data:`MAX_HTML_BYTES`.

    Examples
    --------
    >>> anim = spin_funcanimation(THandle(1, 3, 1, 4), [0.05, 1.0, 0.0], 4.0, frames=2, dpi=30)
    >>> html = animation_html(anim, alt="A T-handle spinning.")
    >>> 'alt="A T-handle spinning."' in html, "font-awesome" in html, html.count("data:image/jpeg")
    (True, False, 2)
    """
    if not isinstance(anim, Animation):
        raise TypeError(f"anim must be a matplotlib Animation, got {anim!r}")
    alt = text("alt", alt)
    fps = count("fps", fps, 1)
    frame_format = choice("frame_format", frame_format, ("jpeg", "png"))
    # matplotlib silently drops the frames beyond embed_limit (MB): set it high and
    # check the size of the result instead
    writer = HTMLWriter(fps=fps, embed_frames=True, default_mode="loop", embed_limit=1000.0)
    writer.frame_format = frame_format
    options = {"pil_kwargs": {"quality": _JPEG_QUALITY}} if frame_format == "jpeg" else {}
    with tempfile.TemporaryDirectory() as folder, matplotlib.rc_context({"savefig.dpi": "figure"}):
        path = Path(folder) / "animation.html"
        anim.save(str(path), writer=writer, savefig_kwargs=options)
        raw = path.read_text(encoding="utf-8")
    out = re.sub(r"<link[^>]*font-awesome[^>]*>\s*", "", raw)
    for icon, glyph in sorted(_GLYPHS.items(), key=lambda item: -len(item[0])):
        out = out.replace(f'<i class="fa {icon}"></i>', f'<span aria-hidden="true">{glyph}</span>')
    match = re.search(r'<img id="_anim_img([0-9a-f]+)">', out)
    if match is None:  # pragma: no cover - matplotlib's template changed
        raise RuntimeError("unexpected HTMLWriter output: no frame image found")
    out = out.replace(match.group(1), "{id}")  # the random id is not part of the content
    new_id = "th" + hashlib.sha1(out.encode("utf-8")).hexdigest()[:16]
    out = out.replace("{id}", new_id)
    out = out.replace(
        f'<img id="_anim_img{new_id}">',
        f'<img id="_anim_img{new_id}" alt="{html_lib.escape(alt, quote=True)}">',
    )
    size = len(out.encode("utf-8"))
    if size > MAX_HTML_BYTES:
        raise ValueError(
            f"the animation has {size} bytes of HTML, more than {MAX_HTML_BYTES}; "
            "use fewer frames, a smaller figsize or a lower dpi"
        )
    return out


def spin_animation(
    handle,
    omega0,
    duration,
    frames=80,
    fps=12,
    dpi=80,
    figsize=(6.4, 3.0),
    alt=None,
    frame_format="jpeg",
    mark_axis=None,
) -> str:
    """The handle spinning in space, as self-contained HTML.

    See :func:`~thandle.plotting.animation.spin_funcanimation`.

    Parameters
    ----------
    handle : thandle.THandle
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s), not zero.
    duration : float
        Simulated time shown (s), positive.
    frames, fps, dpi, figsize
        As in :func:`spin_funcanimation`.
    alt : str, optional
        Text alternative for the frame image; a default description otherwise.
    frame_format : {"jpeg", "png"}, optional
        Image format of the frames.
    mark_axis : {None, 1, 3}, optional
        As in :func:`spin_funcanimation`.

    Returns
    -------
    str
        HTML with the frames embedded, at most :data:`MAX_HTML_BYTES` long; display it
        with ``IPython.display.HTML``.

    Examples
    --------
    >>> html = spin_animation(THandle(1, 3, 1, 4), [0.05, 1.0, 0.0], 4.0, frames=2, dpi=30)
    >>> html.count("<img"), len(html) < MAX_HTML_BYTES
    (1, True)
    """
    alt = text("alt", alt, allow_none=True)
    anim = spin_funcanimation(
        handle, omega0, duration, frames=frames, fps=fps, dpi=dpi, figsize=figsize, mark_axis=mark_axis
    )
    if alt is None:
        alt = (
            "Animation of a T-handle spinning freely in space, with its angular momentum J drawn as a "
            "fixed arrow pointing up; next to it the body components of the angular velocity against time."
        )
    return animation_html(anim, alt=alt, fps=fps, frame_format=frame_format)
