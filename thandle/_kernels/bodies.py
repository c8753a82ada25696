"""The mass properties behind :mod:`thandle.bodies`, on checked arguments."""

from __future__ import annotations

import numpy as np

__all__: list[str] = []  # internal; not part of the public API


def moments_from_ratios(a, b) -> np.ndarray:
    """:func:`thandle.bodies.moments_from_ratios` on checked arguments (positive arrays of one
    shape)."""
    common = a**4 + 4 * a**3 * b + 3 * a**2 * (4 * b + 1)
    i1 = (common + a * b * (b**2 + 18) + b**2 * (b**2 + 3)) / (a + b)
    i2 = (common + 21 * a * b + 6 * b**2) / (a + b)
    i3 = 6 * a + b**3 + 3 * b
    return np.stack([i1, i2, i3])
