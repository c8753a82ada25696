"""The explorer's model behind :mod:`thandle.explorer_model`, on checked arguments.

The constants are the model's (the static explorer's JavaScript shares them through
:func:`thandle.explorer_model.model_constants`); the result records belong to
:mod:`thandle.explorer_model`, which returns them (their ``__module__`` says so).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .._moments import EQUAL_MOMENTS_RTOL
from ..book import STEEL_DENSITY
from .bodies import moments_from_ratios
from .euler import polhode_period, torque_free_exact
from .flip import flip_interval_estimate, perturbed_spin
from .polhode import fixed_points, polhode_family, separatrices
from .stability import axis_stability, intermediate_axis_map

__all__: list[str] = []  # internal; not part of the public API

#: Two moments closer than this, relative to the largest, count as equal.
RTOL = EQUAL_MOMENTS_RTOL
DENSITY = STEEL_DENSITY  # kg/m^3: the explorer's handle is of steel
MATERIAL = "steel"
CM = 0.01  # m per cm: the radius slider is in centimetres
SPIN = 1.0  # rad/s: Euler's equations are homogeneous, so time simply scales as 1/spin
PER_REGIME = 3
CURVE_POINTS = 120
TIME_POINTS = 500
WINDOW = 2.8  # omega(t) is shown over this many flip intervals (or wobble periods): three flips
MAX_WINDOW = 1e6  # rad: the longest window times the spin
NEAR = 0.01  # two moments closer than this (relative) are pointed out as nearly equal


def frozen(array: np.ndarray) -> np.ndarray:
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


# The records are returned by thandle.explorer_model, and documented and pickled as its own
# (inspect.getsource, which looks for them in that module's file, does not find them).
for _record in (BodyViews, MotionViews, ExplorerViews):
    _record.__module__ = "thandle.explorer_model"


@lru_cache(maxsize=512)
def body_views(a: float, b: float, R: float) -> BodyViews:
    """:func:`thandle.explorer_model.body_views` on checked arguments; cached."""
    r = R * CM  # m
    # moments_from_ratios is in units of pi mu R^5 / 12; products, not powers, so that the
    # JavaScript port (explorer/thandle-explorer-model.mjs) rounds the same way
    scale = DENSITY * math.pi * (r * r * r * r * r) / 12
    ratios = np.asarray(a, dtype=float), np.asarray(b, dtype=float)  # as thandle.bodies passes them
    moments = moments_from_ratios(*ratios) * scale
    mass = DENSITY * math.pi * (r * r * r) * (a + b)  # mu pi R^2 (H1 + H2)
    code = int(intermediate_axis_map(*ratios, rtol=RTOL))
    equal_pair = None
    if code == 0:
        order = np.argsort(moments)
        gaps = np.diff(moments[order])
        low = int(np.argmin(gaps))
        equal_pair = tuple(sorted((int(order[low]) + 1, int(order[low + 1]) + 1)))
    # Energy T = 1/2: the ellipsoid sum J_k^2 / I_k = 1, i.e. coordinates J / sqrt(2T).
    J_values, family = polhode_family(moments, 0.5, PER_REGIME, CURVE_POINTS)
    ordered = np.sort(moments)
    family_axes = tuple(
        int(np.argmax(moments)) + 1 if value**2 > ordered[1] else int(np.argmin(moments)) + 1
        for value in J_values
    )
    if ordered[2] - ordered[0] > RTOL * ordered[2]:
        seps = separatrices(moments, 0.5, CURVE_POINTS)
    else:  # pragma: no cover - a T-handle never has three equal moments
        seps = np.empty((0, CURVE_POINTS, 3))
    return BodyViews(
        a=a,
        b=b,
        R=R,
        mass=mass,
        moments=frozen(moments),
        intermediate=code or None,
        equal_pair=equal_pair,
        family=frozen(family),
        family_axes=family_axes,
        separatrices=frozen(seps),
        fixed_points=frozen(fixed_points(moments, 0.5)),
    )


def motion_views(body: BodyViews, k: int, eps: float, spin: float) -> MotionViews:
    """:func:`thandle.explorer_model.motion_views` on checked arguments."""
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
        window = WINDOW * flip_interval
    elif math.isfinite(period):
        window = WINDOW * period
    else:  # steady spin: omega never moves
        window = 20.0 * 2 * math.pi / abs(spin)
    window = min(window, MAX_WINDOW / abs(spin))
    t = np.linspace(0.0, window, TIME_POINTS)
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
        omega0=frozen(omega0),
        period=float(period),
        flip_interval=flip_interval,
        predicted_interval=predicted,
        growth_rate=rate,
        flip_times=frozen(flips),
        t=frozen(t),
        omega=frozen(omega),
        trajectory=frozen(trajectory),
    )


def explorer_views(a: float, b: float, R: float, k: int, eps: float, spin: float) -> ExplorerViews:
    """:func:`thandle.explorer_model.explorer_views` on checked arguments."""
    body = body_views(a, b, R)
    return ExplorerViews(body, motion_views(body, k, eps, spin))
