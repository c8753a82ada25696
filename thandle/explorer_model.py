r"""What the explorer shows, computed from its slider values (no matplotlib, no widgets).

The explorer of :mod:`thandle.widgets` lets a reader choose a steel T-handle with
equal radii, ``R1 = R2 = R``, stem height ``H1 = a R`` and crossbar length ``H2 = b R``
(:meth:`thandle.THandle.from_ratios` with the density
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
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ._kernels.bodies import moments_from_ratios
from ._kernels.euler import polhode_period, torque_free_exact
from ._kernels.flip import flip_interval_estimate, perturbed_spin
from ._kernels.polhode import fixed_points, polhode_family, separatrices
from ._kernels.stability import axis_stability, intermediate_axis_map
from ._moments import EQUAL_MOMENTS_RTOL
from ._validation import body_axis, fraction, nonzero_number, positive_number
from .book import STEEL_DENSITY

# BodyViews, MotionViews and ExplorerViews are the return types; they are built by
# the functions below, not by callers, so they are not part of __all__.
__all__ = [
    "SLIDERS",
    "body_views",
    "motion_views",
    "explorer_views",
    "summary_lines",
]

#: Slider ranges of the explorer: (min, max, step, initial value). a and b span the
#: window of the region map; R is in centimetres; epsilon is set by its base-10 logarithm.
SLIDERS = {
    "a": (0.2, 10.0, 0.05, 3.0),
    "b": (0.2, 10.0, 0.05, 4.0),
    "R": (0.5, 2.0, 0.05, 1.0),
    "log10_epsilon": (-4.0, -0.5, 0.1, -2.0),
}

#: Two moments closer than this, relative to the largest, count as equal (as in
#: :func:`thandle.stability.intermediate_axis_map`, so the marker and the map agree).
RTOL = EQUAL_MOMENTS_RTOL

_DENSITY = STEEL_DENSITY  # kg/m^3: the explorer's handle is of steel
_MATERIAL = "steel"
_CM = 0.01  # m per cm: the radius slider is in centimetres
_SPIN = 1.0  # rad/s: Euler's equations are homogeneous, so time simply scales as 1/spin
_PER_REGIME = 3
_CURVE_POINTS = 120
_TIME_POINTS = 500
_WINDOW = 2.8  # omega(t) is shown over this many flip intervals (or wobble periods): three flips
_MAX_WINDOW = 1e6
_NEAR = 0.01  # two moments closer than this (relative) are pointed out as nearly equal


def _frozen(array: np.ndarray) -> np.ndarray:
    array = np.ascontiguousarray(array, dtype=float)
    array.flags.writeable = False
    return array


@dataclass(frozen=True)
class BodyViews:
    """Everything the explorer shows that depends on the body alone.

    Attributes
    ----------
    a, b, R : float
        H1 / R, H2 / R and the radius R (cm).
    mass : float
        Mass of the steel handle (kg).
    moments : ndarray, shape (3,)
        Principal moments I1, I2, I3 about the centre of mass (kg m^2).
    intermediate : int or None
        The axis of the middle moment; None when two moments are equal.
    equal_pair : tuple of int or None
        The two axes with equal moments when ``intermediate`` is None.
    family : ndarray, shape (m, 2, n, 3)
        Polhodes of :math:`\\mathbf J/\\sqrt{2T}` on the unit-energy ellipsoid.
    family_axes : tuple of int
        For each polhode, the axis it encircles.
    separatrices : ndarray, shape (2, n, 3)
        The two separatrices in the same coordinates.
    fixed_points : ndarray, shape (3, 2, 3)
        :math:`\\pm\\sqrt{I_k}\\,\\mathbf e_k`, the fixed points.
    """

    a: float
    b: float
    R: float
    mass: float
    moments: np.ndarray
    intermediate: int | None
    equal_pair: tuple[int, int] | None
    family: np.ndarray
    family_axes: tuple[int, ...]
    separatrices: np.ndarray
    fixed_points: np.ndarray


@dataclass(frozen=True)
class MotionViews:
    """The motion started by the chosen spin, for the omega(t) and trajectory views.

    Attributes
    ----------
    axis : int
        The axis spun about.
    toward : int
        The axis the spin is tipped towards.
    epsilon, spin : float
        The tip (dimensionless) and the spin rate (rad/s).
    kind : str
        ``"unstable"`` (the intermediate axis: it flips), ``"stable"`` (it
        wobbles) or ``"degenerate"`` (the spun axis has the same moment as another).
    omega0 : ndarray, shape (3,)
        Initial body-frame angular velocity (rad/s).
    period : float
        Period of omega(t) (s), :func:`thandle.euler.polhode_period`; may be inf.
    flip_interval : float or None
        Exact time between flips (s), half the period; None unless ``kind == "unstable"``.
    predicted_interval : float or None
        Small-epsilon prediction :math:`(2/\\lambda)\\ln(C/\\varepsilon)` (s),
        :func:`thandle.flip.flip_interval_estimate`; None unless unstable.
    growth_rate : float
        Linear growth rate (unstable) or wobble frequency (stable) of the
        perturbation (1/s); 0 when degenerate.
    flip_times : ndarray
        The flips inside the time window (s).
    t : ndarray, shape (n,)
        Times of the omega(t) view (s).
    omega : ndarray, shape (n, 3)
        Exact body-frame omega at those times (rad/s).
    trajectory : ndarray, shape (n, 3)
        :math:`\\mathbf J(t)/\\sqrt{2T}` at those times: the current polhode.
    """

    axis: int
    toward: int
    epsilon: float
    spin: float
    kind: str
    omega0: np.ndarray
    period: float
    flip_interval: float | None
    predicted_interval: float | None
    growth_rate: float
    flip_times: np.ndarray
    t: np.ndarray
    omega: np.ndarray
    trajectory: np.ndarray


@dataclass(frozen=True)
class ExplorerViews:
    """The data of every view of the explorer: the body and the motion."""

    body: BodyViews
    motion: MotionViews


@lru_cache(maxsize=512)
def _body_views(a: float, b: float, R: float) -> BodyViews:
    r = R * _CM  # m
    # moments_from_ratios is in units of pi mu R^5 / 12; products, not powers, so that the
    # JavaScript port (explorer/thandle-explorer-model.mjs) rounds the same way
    scale = _DENSITY * math.pi * (r * r * r * r * r) / 12
    ratios = np.asarray(a, dtype=float), np.asarray(b, dtype=float)  # as thandle.bodies passes them
    moments = moments_from_ratios(*ratios) * scale
    mass = _DENSITY * math.pi * (r * r * r) * (a + b)  # mu pi R^2 (H1 + H2)
    code = int(intermediate_axis_map(*ratios, rtol=RTOL))
    equal_pair = None
    if code == 0:
        order = np.argsort(moments)
        gaps = np.diff(moments[order])
        low = int(np.argmin(gaps))
        equal_pair = tuple(sorted((int(order[low]) + 1, int(order[low + 1]) + 1)))
    # Energy T = 1/2: the ellipsoid sum J_k^2 / I_k = 1, i.e. coordinates J / sqrt(2T).
    J_values, family = polhode_family(moments, 0.5, _PER_REGIME, _CURVE_POINTS)
    ordered = np.sort(moments)
    family_axes = tuple(
        int(np.argmax(moments)) + 1 if value**2 > ordered[1] else int(np.argmin(moments)) + 1
        for value in J_values
    )
    if ordered[2] - ordered[0] > RTOL * ordered[2]:
        seps = separatrices(moments, 0.5, _CURVE_POINTS)
    else:  # pragma: no cover - a T-handle never has three equal moments
        seps = np.empty((0, _CURVE_POINTS, 3))
    return BodyViews(
        a=a,
        b=b,
        R=R,
        mass=mass,
        moments=_frozen(moments),
        intermediate=code or None,
        equal_pair=equal_pair,
        family=_frozen(family),
        family_axes=family_axes,
        separatrices=_frozen(seps),
        fixed_points=_frozen(fixed_points(moments, 0.5)),
    )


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
    return _body_views(positive_number("a", a), positive_number("b", b), positive_number("R", R))


def motion_views(body, axis=2, epsilon=0.01, spin=_SPIN) -> MotionViews:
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
    return _motion_views(body, *_check_spin(axis, epsilon, spin))


def _check_spin(axis, epsilon, spin) -> tuple[int, float, float]:
    """The checked axis, tip and spin rate of :func:`motion_views`."""
    return body_axis("axis", axis), fraction("epsilon", epsilon), nonzero_number("spin", spin)


def _motion_views(body: BodyViews, k: int, eps: float, spin: float) -> MotionViews:
    """:func:`motion_views` on checked arguments."""
    moments = np.asarray(body.moments)
    others = [j for j in (1, 2, 3) if j != k]
    toward = max(others, key=lambda j: moments[j - 1])
    omega0 = perturbed_spin(k, toward, spin, eps)  # the same tip for every axis spun about
    kind, rate, _ = axis_stability(moments, k, spin, RTOL)
    period = polhode_period(moments, omega0)
    flip_interval = predicted = None
    if kind == "unstable":
        flip_interval = 0.5 * period
        predicted = flip_interval_estimate(moments, k, toward, spin, eps)
        window = _WINDOW * flip_interval
    elif math.isfinite(period):
        window = _WINDOW * period
    else:  # steady spin: omega never moves
        window = 20.0 * 2 * math.pi / abs(spin)
    window = min(window, _MAX_WINDOW / abs(spin))
    t = np.linspace(0.0, window, _TIME_POINTS)
    omega = torque_free_exact(moments, omega0, t)
    J = moments * omega
    trajectory = J / np.sqrt(np.sum(J[0] * omega[0]))  # J / sqrt(2T)
    if flip_interval is not None:
        flips = (np.arange(int(window / flip_interval + 0.5)) + 0.5) * flip_interval
        flips = flips[flips <= window]
    else:
        flips = np.empty(0)
    return MotionViews(
        axis=k,
        toward=toward,
        epsilon=eps,
        spin=spin,
        kind=kind,
        omega0=_frozen(omega0),
        period=float(period),
        flip_interval=flip_interval,
        predicted_interval=predicted,
        growth_rate=rate,
        flip_times=_frozen(flips),
        t=_frozen(t),
        omega=_frozen(omega),
        trajectory=_frozen(trajectory),
    )


def explorer_views(
    a=SLIDERS["a"][3], b=SLIDERS["b"][3], R=SLIDERS["R"][3], axis=2, epsilon=0.01, spin=_SPIN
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
    return _explorer_views(a, b, R, *_check_spin(axis, epsilon, spin))


def _explorer_views(a: float, b: float, R: float, k: int, eps: float, spin: float) -> ExplorerViews:
    """:func:`explorer_views` on checked arguments."""
    body = _body_views(a, b, R)
    return ExplorerViews(body, _motion_views(body, k, eps, spin))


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
        f"Handle: {_MATERIAL}, R1 = R2 = {body.R:.3g} cm, H1 = {body.a * body.R:.3g} cm, "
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
        if gaps[close] < _NEAR:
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
