r"""What the explorer shows, computed from its slider values (no matplotlib, no widgets).

The explorer of :mod:`thandle.widgets` lets a reader choose a steel T-handle with
equal radii, ``R1 = R2 = R``, stem height ``H1 = a R`` and crossbar length ``H2 = b R``
(:meth:`thandle.THandle.from_ratios() <thandle.bodies.THandle.from_ratios>` with the density
:data:`thandle.book.STEEL_DENSITY`), the body axis it is spun about, and a small
tip :math:`\varepsilon` of the initial spin towards a second axis. Its sliders are
the ratios ``a`` and ``b`` and the radius ``R`` in centimetres; at the starting
values it is the book's handle :data:`thandle.book.BOOK_HANDLE`.
:func:`explorer_views` turns those values into the data of every view, and
:func:`summary_lines` into the text beside them:

* the three principal moments and which axis is intermediate
  (:func:`thandle.bodies.moments_from_ratios`, :func:`thandle.stability.intermediate_axis_map`);
* the point (a, b) on the region map;
* polhodes on the energy ellipsoid (:mod:`thandle.polhode`) with the current
  trajectory :math:`\mathbf J(t)` among them;
* omega(t) from the exact solution (:func:`thandle.euler.torque_free_exact`), with
  the flips and the time between them (:mod:`thandle.flip`).

The initial angular velocity is :math:`\boldsymbol\omega_0 = \Omega(\mathbf e_k + \varepsilon\,\mathbf e_j)`:
spin :math:`\Omega` about the chosen axis ``k``, tipped towards the other axis ``j``
with the larger moment (for the intermediate axis this is
:func:`thandle.flip.perturbed_spin`). Then :math:`\omega_k` is extreme at
``t = 0``, so when ``k`` is the intermediate axis the flips (sign changes of
:math:`\omega_k`) come at half-integer multiples of the flip interval.

The motion depends only on the ratios and on the spin: the radius and the density
multiply all three moments by one factor, which cancels from Euler's equations,
so moving ``R`` changes the moments and the mass but no time.

The ellipsoid view is drawn in the scale-free coordinates
:math:`\mathbf J / \sqrt{2T}`, in which the energy ellipsoid is
:math:`\sum_k J_k^2 / I_k = 1` for every initial spin: the polhode family depends
only on the body and is cached, so changing the axis or the tip recomputes only
the motion. Units: the radius R in cm (the slider's unit), everything else in SI:
mass in kg (the text says g), moments in kg m^2, time in s, omega in rad/s.

Examples
--------
>>> views = explorer_views(a=3.0, b=4.0, R=1.0, axis=2, epsilon=0.01)   # R in cm
>>> round(views.body.mass, 4)                                           # kg
0.1726
>>> views.body.intermediate, views.motion.kind
(2, 'unstable')
>>> round(views.motion.flip_interval, 4), views.motion.flip_times[:2].round(4)
(24.2333, array([12.1166, 36.3499]))
"""

from __future__ import annotations

import math

import numpy as np

from ._kernels import explorer_model as kernel
from ._kernels.explorer_model import BodyViews, ExplorerViews, MotionViews
from ._validation import body_axis, fraction, nonzero_number, positive_number

# BodyViews, MotionViews and ExplorerViews are the return types (built in
# thandle._kernels.explorer_model, not by callers), so they are not part of __all__.
__all__ = [
    "SLIDERS",
    "body_views",
    "motion_views",
    "explorer_views",
    "summary_lines",
    "model_constants",
]

#: Slider ranges of the explorer, each (min, max, step, initial value). a and b span the
#: window of the region map; R is in centimetres; epsilon is set by its base-10 logarithm.
SLIDERS = {
    "a": (0.2, 10.0, 0.05, 3.0),
    "b": (0.2, 10.0, 0.05, 4.0),
    "R": (0.5, 2.0, 0.05, 1.0),
    "log10_epsilon": (-4.0, -0.5, 0.1, -2.0),
}

#: Two moments closer than this, relative to the largest, count as equal (as in
#: :func:`thandle.stability.intermediate_axis_map`, so the marker and the map agree).
RTOL = kernel.RTOL


def body_views(a, b, R=1.0) -> BodyViews:
    """The body's part of the views for the steel handle of ratios ``a``, ``b`` and radius ``R`` cm; cached.

    Parameters
    ----------
    a, b : float
        H1 / R and H2 / R, positive.
    R : float, optional
        Radius of both cylinders (cm), positive.

    Returns
    -------
    BodyViews

    Examples
    --------
    >>> from thandle.book import BOOK_HANDLE
    >>> body = body_views(3, 4)                     # R = 1 cm: the book's steel handle
    >>> bool(np.allclose(body.moments, BOOK_HANDLE.principal_moments(), rtol=1e-12, atol=0.0))
    True
    >>> body_views(3, 3**0.5).equal_pair    # b = sqrt(3): I1 = I2
    (1, 2)
    """
    return kernel.body_views(positive_number("a", a), positive_number("b", b), positive_number("R", R))


def motion_views(body, axis=2, epsilon=0.01, spin=kernel.SPIN) -> MotionViews:
    """The motion after spinning ``body`` about ``axis`` with a tip ``epsilon``.

    Parameters
    ----------
    body : BodyViews
        From :func:`body_views`.
    axis : {1, 2, 3}, optional
        The body axis spun about.
    epsilon : float, optional
        The tip towards the other axis with the larger moment, ``0 < epsilon < 1``.
    spin : float, optional
        Spin rate :math:`\\Omega` (rad/s), nonzero.

    Returns
    -------
    MotionViews

    Examples
    --------
    >>> m = motion_views(body_views(3, 4), axis=1, epsilon=0.05)
    >>> m.kind, m.toward, m.flip_times.size
    ('stable', 2, 0)
    """
    if not isinstance(body, BodyViews):
        raise TypeError(f"body must be a BodyViews from body_views(), got {body!r}")
    return kernel.motion_views(body, *check_spin(axis, epsilon, spin))


def check_spin(axis, epsilon, spin) -> tuple[int, float, float]:
    """The checked axis, tip and spin rate of :func:`motion_views` (for the modules that
    compute the explorer's views themselves; not in ``__all__``)."""
    return body_axis("axis", axis), fraction("epsilon", epsilon), nonzero_number("spin", spin)


def explorer_views(
    a=SLIDERS["a"][3], b=SLIDERS["b"][3], R=SLIDERS["R"][3], axis=2, epsilon=0.01, spin=kernel.SPIN
) -> ExplorerViews:
    """The data of every view of the explorer, from the slider values.

    Parameters
    ----------
    a, b : float, optional
        H1 / R and H2 / R, positive.
    R : float, optional
        Radius of both cylinders (cm), positive.
    axis : {1, 2, 3}, optional
        The body axis spun about.
    epsilon : float, optional
        The tip of the initial spin, ``0 < epsilon < 1``.
    spin : float, optional
        Spin rate (rad/s), nonzero.

    Returns
    -------
    ExplorerViews

    Examples
    --------
    >>> v = explorer_views(3, 3**0.5, axis=3)      # I1 = I2: symmetric about x3
    >>> v.body.intermediate, v.motion.kind, v.motion.flip_times.size
    (None, 'stable', 0)
    >>> print(summary_lines(explorer_views(3, 1.74))[3])
    Near a boundary of the map: I1 and I2 differ by only 0.037 %, so any wobble grows slowly and flips
    are far apart.
    """
    a, b, R = positive_number("a", a), positive_number("b", b), positive_number("R", R)
    return kernel.explorer_views(a, b, R, *check_spin(axis, epsilon, spin))


def model_constants() -> dict:
    """The constants of the model that another implementation of it must share.

    The book's static explorer computes the same views in the page, in JavaScript
    (``explorer/thandle-explorer-model.mjs``); the build writes this dictionary into its
    data file, so that no constant is typed in twice.

    Returns
    -------
    dict
        ``sliders`` (:data:`SLIDERS`, as lists), ``rtol`` (:data:`RTOL`), ``material`` and
        ``density`` (kg/m^3) of the handle, ``length_unit`` (m per unit of the R slider),
        ``spin`` (rad/s), ``per_regime`` (polhodes drawn per regime), ``curve_points``
        (points per polhode), ``time_points`` (samples of omega(t)), ``window`` (flip
        intervals or wobble periods shown), ``max_window`` (rad: the longest window times
        the spin) and ``near`` (the relative gap of two moments called nearly equal).

    Examples
    --------
    >>> constants = model_constants()
    >>> constants["material"], constants["length_unit"], constants["spin"]
    ('steel', 0.01, 1.0)
    """
    return {
        "sliders": {name: list(values) for name, values in SLIDERS.items()},
        "rtol": RTOL,
        "material": kernel.MATERIAL,
        "density": kernel.DENSITY,
        "length_unit": kernel.CM,
        "spin": kernel.SPIN,
        "per_regime": kernel.PER_REGIME,
        "curve_points": kernel.CURVE_POINTS,
        "time_points": kernel.TIME_POINTS,
        "window": kernel.WINDOW,
        "max_window": kernel.MAX_WINDOW,
        "near": kernel.NEAR,
    }


def _time(seconds: float) -> str:
    return "never (infinite)" if not math.isfinite(seconds) else f"{seconds:.4g} s"


def summary_lines(views) -> list[str]:
    """The explorer's text: the handle, its moments, the intermediate axis and what the motion does.

    The handle is given as the reader set it, in centimetres and grams (its moments in
    kg m^2); the spin rate is stated, since the times scale as 1/spin. A handle with two
    equal moments gets an explanation instead of a flip time.

    Parameters
    ----------
    views : ExplorerViews

    Returns
    -------
    list of str

    Examples
    --------
    >>> for line in summary_lines(explorer_views(3, 4, axis=2, epsilon=0.01)):
    ...     print(line)
    Handle: steel, R1 = R2 = 1 cm, H1 = 3 cm, H2 = 4 cm (a = 3, b = 4), mass 172.6 g
    Moments: I1 = 4.944e-05, I2 = 3.875e-05, I3 = 1.932e-05 kg m^2
    Intermediate axis: x2
    Spin about x2 at 1 rad/s, tipped by epsilon = 0.01 towards x1: unstable, the tip grows at 0.4663 1/s.
    It flips: omega_2 changes sign every 24.23 s (exact); predicted (2/lambda) ln(C/epsilon) = 24.23 s.

    Twice the radius: 32 times the moments, eight times the mass, the same flips.

    >>> for line in summary_lines(explorer_views(3, 4, R=2.0, axis=2, epsilon=0.01)):
    ...     print(line)
    Handle: steel, R1 = R2 = 2 cm, H1 = 6 cm, H2 = 8 cm (a = 3, b = 4), mass 1381 g
    Moments: I1 = 0.001582, I2 = 0.00124, I3 = 0.0006182 kg m^2
    Intermediate axis: x2
    Spin about x2 at 1 rad/s, tipped by epsilon = 0.01 towards x1: unstable, the tip grows at 0.4663 1/s.
    It flips: omega_2 changes sign every 24.23 s (exact); predicted (2/lambda) ln(C/epsilon) = 24.23 s.
    """
    if not isinstance(views, ExplorerViews):
        raise TypeError(f"views must be an ExplorerViews from explorer_views(), got {views!r}")
    body, motion = views.body, views.motion
    I1, I2, I3 = body.moments
    lines = [
        f"Handle: {kernel.MATERIAL}, R1 = R2 = {body.R:.3g} cm, H1 = {body.a * body.R:.3g} cm, "
        f"H2 = {body.b * body.R:.3g} cm (a = {body.a:.3g}, b = {body.b:.3g}), mass {1000 * body.mass:.4g} g",
        f"Moments: I1 = {I1:.4g}, I2 = {I2:.4g}, I3 = {I3:.4g} kg m^2",
    ]
    if body.intermediate is None:
        i, j = body.equal_pair
        third = 6 - i - j
        lines.append(
            f"No intermediate axis: I{i} = I{j}, so this handle is symmetric about x{third} as far as "
            f"rotation goes. Every axis in the x{i}-x{j} plane is principal; the separatrices "
            "merge and nothing can flip."
        )
    else:
        lines.append(f"Intermediate axis: x{body.intermediate}")
        order = np.argsort(body.moments)
        ordered = np.asarray(body.moments)[order]
        gaps = np.diff(ordered) / ordered[1:]
        close = int(np.argmin(gaps))
        if gaps[close] < kernel.NEAR:
            i, j = sorted((int(order[close]) + 1, int(order[close + 1]) + 1))
            lines.append(
                f"Near a boundary of the map: I{i} and I{j} differ by only {100 * gaps[close]:.2g} %, "
                "so any wobble grows slowly and flips are far apart."
            )
    head = (
        f"Spin about x{motion.axis} at {motion.spin:.3g} rad/s, tipped by epsilon = {motion.epsilon:.3g} "
        f"towards x{motion.toward}: "
    )
    if motion.kind == "unstable":
        lines.append(head + f"unstable, the tip grows at {motion.growth_rate:.4g} 1/s.")
        lines.append(
            f"It flips: omega_{motion.axis} changes sign every {motion.flip_interval:.4g} s (exact); "
            f"predicted (2/lambda) ln(C/epsilon) = {motion.predicted_interval:.4g} s."
        )
    elif motion.kind == "stable":
        lines.append(
            head + f"stable, it wobbles at {motion.growth_rate:.4g} rad/s and never flips "
            f"(omega repeats every {_time(motion.period)})."
        )
    else:
        lines.append(
            head + f"degenerate: I{motion.axis} equals another moment, so the linear "
            "growth rate is zero and there is no flip "
            f"(omega repeats every {_time(motion.period)})."
        )
    return lines
