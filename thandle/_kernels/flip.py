"""The flips of the intermediate axis behind :mod:`thandle.flip`, on checked arguments.

Axes ``q`` (the middle one) and ``j`` are 1-based where the docstring says so, as in
:mod:`thandle.flip`.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from .._moments import EQUAL_MOMENTS_RTOL, is_steady_spin
from .euler import polhode_period, torque_free_exact
from .stability import axis_stability

__all__: list[str] = []  # internal; not part of the public API


def perturbed_spin(q: int, j: int, omega: float, eps: float) -> np.ndarray:
    """:func:`thandle.flip.perturbed_spin` on checked arguments (q the middle axis, j another, 1-based)."""
    w0 = np.zeros(3)
    w0[q - 1] = omega
    w0[j - 1] = eps * omega
    return w0


def flip_interval(moments: np.ndarray, w0: np.ndarray) -> float:
    """:func:`thandle.flip.flip_interval` on checked arguments: inf for steady spin (nothing flips)."""
    if is_steady_spin(moments, w0):
        return math.inf
    return 0.5 * polhode_period(moments, w0)


def flip_times(moments: np.ndarray, q: int, w0: np.ndarray, t_max: float) -> np.ndarray:
    """:func:`thandle.flip.flip_times` on checked arguments (q the index 0, 1, 2 of the middle axis)."""
    interval = flip_interval(moments, w0)
    if not math.isfinite(interval):
        return np.empty(0)

    def component(time: float) -> float:
        return float(torque_free_exact(moments, w0, np.array([time]))[0, q])

    # exactly one zero of omega_q in every interval of length `interval`; the grid
    # reaches a little beyond one interval so rounding cannot push the zero outside
    grid = np.linspace(0.0, 1.05 * interval, 211)
    values = torque_free_exact(moments, w0, grid)[:, q]
    start = 1 if values[0] == 0.0 else 0  # a zero at t = 0 is not a flip after t = 0
    first = None
    for index in range(start + 1, grid.size):
        if values[index] == 0.0:
            first = float(grid[index])
            break
        if values[index - 1] != 0.0 and np.sign(values[index]) != np.sign(values[index - 1]):
            first = brentq(component, grid[index - 1], grid[index], xtol=1e-13 * interval, rtol=1e-15)
            break
    if first is None:  # pragma: no cover - the grid always brackets the zero
        raise RuntimeError("no sign change of omega_q found within one flip interval")
    count = int(math.floor((t_max - first) / interval)) + 1 if first <= t_max else 0
    return first + interval * np.arange(count)


def flip_interval_estimate(moments: np.ndarray, q: int, j: int, omega: float, eps: float) -> float:
    """:func:`thandle.flip.flip_interval_estimate` on checked arguments (q the middle axis, j
    another, 1-based)."""
    k = 6 - q - j
    Iq, Ij, Ik = moments[q - 1], moments[j - 1], moments[k - 1]
    _, rate, _ = axis_stability(moments, q, omega, EQUAL_MOMENTS_RTOL)
    C = 4.0 * math.sqrt(Iq * (Iq - Ik) / (Ij * (Ij - Ik)))
    return 2.0 / rate * math.log(C / eps)
