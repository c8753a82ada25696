"""The linear stability of steady spin and the map of intermediate axes behind
:mod:`thandle.stability`, on checked arguments."""

from __future__ import annotations

import numpy as np

from .._moments import EQUAL_MOMENTS_RTOL, middle_axes
from .bodies import moments_from_ratios

__all__: list[str] = []  # internal; not part of the public API


def intermediate_axis_map(a, b, rtol: float = EQUAL_MOMENTS_RTOL) -> np.ndarray:
    """:func:`thandle.stability.intermediate_axis_map` on checked arguments (positive, broadcasting
    a and b)."""
    return middle_axes(moments_from_ratios(a, b), rtol) + 1


def axis_stability(moments: np.ndarray, k: int, omega0: float, rtol: float) -> tuple[str, float, float]:
    """The fields ``kind, rate, lambda_squared`` of :func:`thandle.stability.axis_stability`, on
    checked arguments (k is 1, 2 or 3)."""
    i, j = (m for m in range(3) if m != k - 1)
    Ik, Ii, Ij = moments[k - 1], moments[i], moments[j]
    lambda_squared = omega0**2 * (Ik - Ii) * (Ij - Ik) / (Ii * Ij)
    spread = rtol * moments.max()
    if abs(Ik - Ii) <= spread or abs(Ik - Ij) <= spread:
        return "degenerate", 0.0, 0.0
    kind = "unstable" if lambda_squared > 0 else "stable"
    return kind, float(np.sqrt(abs(lambda_squared))), float(lambda_squared)
