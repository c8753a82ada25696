"""Stability of steady spin about each principal axis, and maps of the intermediate axis.

Spin about the axis of the largest or the smallest moment is stable; spin about
the axis of the middle moment is not (the intermediate axis theorem).
"""

from __future__ import annotations

import numpy as np

from ._validation import real_number
from .bodies import moments_from_ratios

__all__ = ["intermediate_axis_map"]


def intermediate_axis_map(a, b, rtol: float = 1e-9) -> np.ndarray:
    """Which body axis is intermediate for a handle with R1 = R2 and ratios a, b.

    Parameters
    ----------
    a, b : array_like
        H1 / R and H2 / R, positive; they broadcast against each other.
    rtol : float, optional
        Two moments closer than ``rtol`` times the largest count as equal.

    Returns
    -------
    ndarray of int
        1, 2 or 3 for the intermediate axis x1, x2 or x3; 0 where two moments are equal.

    Examples
    --------
    >>> intermediate_axis_map([3, 3], [4, 3**0.5])
    array([2, 0])
    """
    rtol = real_number("rtol", rtol)
    if rtol < 0:
        raise ValueError(f"rtol must be non-negative, got {rtol!r}")
    moments = moments_from_ratios(a, b)
    order = np.argsort(moments, axis=0)
    ordered = np.take_along_axis(moments, order, axis=0)
    spread = rtol * ordered[2]
    degenerate = (ordered[1] - ordered[0] <= spread) | (ordered[2] - ordered[1] <= spread)
    return np.where(degenerate, 0, order[1] + 1).astype(int)
