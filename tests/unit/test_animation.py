"""thandle.animation and thandle.plotting.animation: the handle's surface, its motion in
the display frame (J fixed and up, attitude consistent with omega), and the HTML
animation (frames, size, offline, alt text)."""

from __future__ import annotations

import re
import warnings

import numpy as np
import pytest

import thandle.plotting.animation as animation
from thandle import THandle
from thandle.animation import handle_faces, space_motion
from thandle.book import BOOK_HANDLE
from thandle.euler import torque_free_exact
from thandle.flip import flip_times, perturbed_spin
from thandle.plotting.animation import animation_html, spin_animation, spin_funcanimation

HANDLE = THandle(1.0, 3.0, 1.0, 4.0)
I = HANDLE.principal_moments()
#: The chapter's animation: 1 rad/s about x2, tipped by 5% towards x1, 30 s, 80 frames.
CHAPTER = {"omega0": perturbed_spin(I, 1.0, 0.05), "duration": 30.0, "frames": 80, "fps": 10, "dpi": 80}


@pytest.fixture(scope="module")
def chapter_html():
    return spin_animation(
        HANDLE,
        CHAPTER["omega0"],
        CHAPTER["duration"],
        frames=CHAPTER["frames"],
        fps=CHAPTER["fps"],
        dpi=CHAPTER["dpi"],
        alt='The handle "flips".',
    )


def test_faces_cover_the_two_cylinders():
    faces, labels = handle_faces(HANDLE, n=16)
    assert len(faces) == 2 * (16 + 2)
    points = np.vstack(faces)
    c3 = HANDLE.center_of_mass[2]
    # bounding box about the centre of mass: stem foot to crossbar top, crossbar ends
    assert np.allclose(points.min(axis=0), [-1.0, -2.0, -c3], atol=1e-12)
    assert np.allclose(points.max(axis=0), [1.0, 2.0, 3.0 + 2.0 - c3], atol=1e-12)
    stem = np.vstack([f for f, lab in zip(faces, labels) if lab == "stem"])
    assert np.allclose(np.hypot(stem[:, 0], stem[:, 1]), 1.0)  # on the stem's mantle (radius R1)
    bar = np.vstack([f for f, lab in zip(faces, labels) if lab.startswith("crossbar")])
    assert np.allclose(np.hypot(bar[:, 0], bar[:, 2] - (3.0 + 1.0 - c3)), 1.0)
    (end,) = [f for f, lab in zip(faces, labels) if lab == "crossbar +x2"]
    assert np.allclose(end[:, 1], 2.0)


def test_angular_momentum_is_fixed_and_up():
    t = np.linspace(0.0, 30.0, 61)
    motion = space_motion(HANDLE, CHAPTER["omega0"], t)
    J0 = np.linalg.norm(I * CHAPTER["omega0"])
    assert np.allclose(motion.J, [0.0, 0.0, J0], rtol=0, atol=1e-9 * J0)
    # recomputed from the attitude and omega the animation uses: R(t) I omega(t)
    assert np.allclose(motion.rotation.apply(I * motion.omega), [0.0, 0.0, J0], atol=1e-9 * J0)
    # the attitude is a rotation; omega agrees with the independent elliptic solution
    assert np.allclose(np.linalg.det(motion.rotation.as_matrix()), 1.0)
    assert np.allclose(motion.omega, torque_free_exact(I, CHAPTER["omega0"], t), atol=1e-8)


def test_body_x2_axis_turns_over_at_the_flips():
    """cos(angle between x2 and J) = I2 omega2 / |J|, and it changes sign at each flip."""
    t = np.linspace(0.0, 30.0, 301)
    motion = space_motion(HANDLE, CHAPTER["omega0"], t)
    x2_up = motion.rotation.apply([0.0, 1.0, 0.0])[:, 2]
    J0 = np.linalg.norm(I * CHAPTER["omega0"])
    assert np.allclose(x2_up, I[1] * motion.omega[:, 1] / J0, atol=1e-9)
    flips = flip_times(I, CHAPTER["omega0"], 30.0)
    assert len(flips) == 2
    between = np.searchsorted(t, flips.mean())
    assert x2_up[0] > 0.99 and x2_up[between] < -0.99  # upright, then upside down between the flips
    changes = np.flatnonzero(np.diff(np.sign(x2_up)))
    assert np.allclose(t[changes], flips, atol=0.1)


def test_display_frame_keeps_x1_towards_plus_x():
    motion = space_motion(HANDLE, [0.0, 0.0, 1.0], [0.0, 1.0])  # J along body x3
    assert np.allclose(motion.rotation[0].apply([0.0, 0.0, 1.0]), [0.0, 0.0, 1.0])
    assert np.allclose(motion.rotation[0].apply([1.0, 0.0, 0.0]), [1.0, 0.0, 0.0])


def test_chapter_animation_html(chapter_html):
    html = chapter_html
    assert len(html) / 1e6 < 2 and len(html.encode()) <= animation.MAX_HTML_BYTES
    frames = re.findall(r'frames\[(\d+)\] = "data:image/jpeg;base64,', html)
    assert [int(i) for i in frames] == list(range(CHAPTER["frames"]))
    # frames differ from each other (the animation moves)
    images = re.findall(r'"data:image/jpeg;base64,([^"]+)"', html)
    assert len(set(images)) == CHAPTER["frames"]
    # plays offline: no CDN stylesheet, no external URL at all, controls present
    assert "font-awesome" not in html and "http://" not in html and "https://" not in html
    for title in ("Play", "Pause", "Next frame", "First frame"):
        assert f'title="{title}"' in html
    assert '<i class="fa' not in html
    # the frame image has the (escaped) alt text; the player starts in loop mode
    assert re.search(r'<img id="_anim_img\w+" alt="The handle &quot;flips&quot;.">', html)
    assert re.search(r'value="loop"[^>]*\n?\s*checked', html)
    assert re.search(r"new Animation\(frames, img_id, slider_id, 100,", html)  # 10 fps: 100 ms


def test_html_is_deterministic_and_ids_are_hashed():
    first = spin_animation(HANDLE, [0.05, 1.0, 0.0], 5.0, frames=3, dpi=30)
    second = spin_animation(HANDLE, [0.05, 1.0, 0.0], 5.0, frames=3, dpi=30)
    assert first == second
    other = spin_animation(HANDLE, [0.05, 1.0, 0.0], 6.0, frames=3, dpi=30)
    ids = [re.search(r'id="_anim_img(\w+)"', h).group(1) for h in (first, other)]
    assert ids[0] != ids[1] and all(i.startswith("th") for i in ids)


def test_png_frames_and_funcanimation():
    anim = spin_funcanimation(HANDLE, [0.05, 1.0, 0.0], 5.0, frames=4, dpi=30)
    assert np.allclose(anim.spin_times, np.linspace(0.0, 5.0, 4))
    html = animation_html(anim, alt="spin", fps=5, frame_format="png")
    assert html.count("data:image/png;base64") == 4


def test_size_budget_is_enforced(monkeypatch):
    monkeypatch.setattr(animation, "MAX_HTML_BYTES", 20_000)
    with pytest.raises(ValueError, match="bytes of HTML"):
        spin_animation(HANDLE, [0.05, 1.0, 0.0], 5.0, frames=6, dpi=40)


def test_no_overflow_warning_from_the_ragged_faces(monkeypatch):
    """The handle's faces have 4 or 20 vertices; the padding matplotlib adds to a list of such
    polygons is uninitialised memory, which numpy warns about when it holds huge values
    (matplotlib issue #32272). Filled with huge values here, every time: no warning."""
    empty = np.empty

    def poisoned(shape, *args, **kwargs):
        out = empty(shape, *args, **kwargs)
        if out.dtype.kind == "f":
            out.fill(np.finfo(out.dtype).max)
        return out

    anim = spin_funcanimation(BOOK_HANDLE, [0.05, 1.0, 0.0], 5.0, frames=3, dpi=30)  # sizes in m
    monkeypatch.setattr(np, "empty", poisoned)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        html = animation_html(anim, alt="spin")
    assert html.count("data:image/jpeg") == 3


def test_each_frame_is_drawn_once():
    anim = spin_funcanimation(HANDLE, [0.05, 1.0, 0.0], 5.0, frames=4, dpi=30)
    draws = []
    anim._fig.canvas.mpl_connect("draw_event", draws.append)
    animation_html(anim, alt="spin")
    assert len(draws) == 4
